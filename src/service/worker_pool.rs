//! The bounded pool planning runs on, off the async executor threads (docs/architecture.md,
//! *Service*).
//!
//! Two semaphores: *admission* holds `workers + queue` permits and is only ever
//! try-acquired, so a full server says 503 at once instead of queueing without limit; *workers*
//! holds `workers` permits and is awaited, so at most that many jobs run at a time, each on
//! tokio's blocking pool. A job keeps both permits until its closure really returns, so the
//! pool's accounting never counts a thread as free while it still computes.
//!
//! Admission also looks ahead: a request that would have to wait for a worker is refused at
//! once when the jobs ahead of it, at the measured service time, leave no time to run it
//! within its deadline (docs/method.md, "Trust": the queue sizing rule). Its `Retry-After`
//! is the expected wait. So the queue's length adapts to what the deadline can absorb, and
//! `queue` is only a hard cap on memory.
//!
//! A request's deadline covers its wait for a worker and its work. When it passes, or when
//! the request's future is dropped (the client went away), the job's [`Cancel`] flag is set;
//! the planner polls it between stages and inside the triplet loop and returns early.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::{OwnedSemaphorePermit, Semaphore, TryAcquireError};
use tracing::Instrument;

use crate::planner::Cancel;
use crate::telemetry::{Metrics, Rejection};

/// The `Retry-After` a busy server suggests at least (whole seconds in the header).
pub const RETRY_AFTER: Duration = Duration::from_secs(1);

/// The service time assumed before any job has been measured (a plan of a few thousand
/// points on one core), and the unit of the default queue: `workers × deadline / this`.
pub const ASSUMED_SERVICE_TIME: Duration = Duration::from_millis(500);

/// Weight of the latest job in the service-time average.
const SERVICE_TIME_WEIGHT: f64 = 0.2;

/// The default hard cap on waiting requests: as many as `workers` can serve within
/// `deadline` at [`ASSUMED_SERVICE_TIME`] each (at least 2 × workers).
pub fn default_queue(workers: usize, deadline: Duration) -> usize {
    let per_worker = deadline.as_secs_f64() / ASSUMED_SERVICE_TIME.as_secs_f64();
    (workers as f64 * per_worker)
        .floor()
        .max(2.0 * workers as f64) as usize
}

/// Size and deadline of a [`WorkerPool`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PoolConfig {
    /// Jobs running at once (≥ 1).
    pub workers: usize,
    /// Requests that may wait for a worker beyond those running (≥ 0).
    pub queue: usize,
    /// Longest a request may wait and run.
    pub deadline: Duration,
}

/// Why the pool did not return a job's result.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PoolError {
    /// Every worker is busy and the queue is full.
    #[error("the server is busy: all {capacity} planning slots are taken; retry in {} s", retry_after.as_secs())]
    Busy {
        capacity: usize,
        retry_after: Duration,
    },
    /// The request waited and ran longer than its deadline; its work was cancelled.
    #[error("planning did not finish within the deadline of {} ms", deadline.as_millis())]
    DeadlineExceeded { deadline: Duration },
    /// The job panicked; a bug, reported as such.
    #[error("the planning job failed unexpectedly")]
    JobPanicked,
    /// The pool is shutting down.
    #[error("the server is shutting down")]
    Closed,
}

/// The bounded pool. Cheap to clone (shared state behind `Arc`s).
#[derive(Debug, Clone)]
pub struct WorkerPool {
    admission: Arc<Semaphore>,
    workers: Arc<Semaphore>,
    config: PoolConfig,
    metrics: Arc<Metrics>,
    /// Moving average of a job's run time, microseconds.
    service_us: Arc<AtomicU64>,
}

/// A request's place in the pool, taken before its body is read (so a busy server reads no
/// bodies it cannot serve, and memory stays bounded by `(workers + queue) × body limit`).
#[derive(Debug)]
pub struct Admission {
    permit: OwnedSemaphorePermit,
    pool: WorkerPool,
}

impl WorkerPool {
    /// A pool of `config.workers` workers and `config.queue` waiting places.
    pub fn new(config: PoolConfig, metrics: Arc<Metrics>) -> Self {
        let workers = config.workers.max(1);
        let config = PoolConfig { workers, ..config };
        metrics.set_capacity(workers, config.queue);
        Self {
            admission: Arc::new(Semaphore::new(workers + config.queue)),
            workers: Arc::new(Semaphore::new(workers)),
            config,
            metrics,
            service_us: Arc::new(AtomicU64::new(ASSUMED_SERVICE_TIME.as_micros() as u64)),
        }
    }

    /// The measured time one job takes (moving average), or the assumed one before any.
    pub fn service_time(&self) -> Duration {
        Duration::from_micros(self.service_us.load(Ordering::Relaxed))
    }

    fn record_service_time(&self, took: Duration) {
        let old = self.service_us.load(Ordering::Relaxed) as f64;
        let new = old + SERVICE_TIME_WEIGHT * (took.as_micros() as f64 - old);
        self.service_us
            .store(new.max(1.0) as u64, Ordering::Relaxed);
    }

    /// How long a request admitted now would wait for a worker: the requests ahead of it
    /// beyond the workers, shared by the workers, at the measured service time.
    fn expected_wait(&self) -> Duration {
        let capacity = self.config.workers + self.config.queue;
        let in_flight = capacity - self.admission.available_permits().min(capacity);
        let ahead = (in_flight + 1).saturating_sub(self.config.workers);
        self.service_time()
            .mul_f64(ahead as f64 / self.config.workers as f64)
    }

    /// The pool's size and deadline.
    pub fn config(&self) -> PoolConfig {
        self.config
    }

    /// Takes a place for one request, or says at once that there is none: the queue is full,
    /// or the request would wait so long that it could not run within its deadline.
    pub fn admit(&self) -> Result<Admission, PoolError> {
        let wait = self.expected_wait();
        let busy = || PoolError::Busy {
            capacity: self.config.workers + self.config.queue,
            retry_after: wait.max(RETRY_AFTER),
        };
        if !wait.is_zero() && wait + self.service_time() > self.config.deadline {
            self.metrics.record_rejection(Rejection::Busy);
            return Err(busy());
        }
        match Arc::clone(&self.admission).try_acquire_owned() {
            Ok(permit) => Ok(Admission {
                permit,
                pool: self.clone(),
            }),
            Err(TryAcquireError::NoPermits) => {
                self.metrics.record_rejection(Rejection::Busy);
                Err(busy())
            }
            Err(TryAcquireError::Closed) => Err(PoolError::Closed),
        }
    }

    /// Waits until no job runs or waits any more (at shutdown, so that cancelled jobs have
    /// stopped before the process exits), at most `patience`. Returns whether it drained.
    pub async fn drain(&self, patience: Duration) -> bool {
        let all = (self.config.workers + self.config.queue) as u32;
        let drained = tokio::time::timeout(patience, self.admission.acquire_many(all)).await;
        self.admission.close();
        matches!(drained, Ok(Ok(_)))
    }
}

impl Admission {
    /// Runs `job` on a worker and returns its result, within the pool's deadline.
    ///
    /// The job receives the request's [`Cancel`]; it is set when the deadline passes or
    /// when this future is dropped, and the job should then return soon (its result is
    /// discarded). The current tracing span is carried over to the worker thread.
    pub async fn run<T, F>(self, job: F) -> Result<T, PoolError>
    where
        F: FnOnce(&Cancel) -> T + Send + 'static,
        T: Send + 'static,
    {
        let Admission {
            permit: admission,
            pool,
        } = self;
        let cancel = Cancel::new();
        let deadline = pool.config.deadline;
        let metrics = Arc::clone(&pool.metrics);
        let span = tracing::Span::current();
        let work = {
            let cancel = cancel.clone();
            let metrics = Arc::clone(&metrics);
            async move {
                let queued = metrics.queued();
                let worker = Arc::clone(&pool.workers)
                    .acquire_owned()
                    .await
                    .map_err(|_| PoolError::Closed)?;
                drop(queued);
                let running = metrics.running();
                let task = tokio::task::spawn_blocking(move || {
                    // Both permits live as long as the computation, not the request.
                    let _permits = (admission, worker, running);
                    let _entered = span.enter();
                    let started = Instant::now();
                    let result = job(&cancel);
                    // A cancelled job stopped early: its time says nothing of the service time.
                    if !cancel.is_cancelled() {
                        pool.record_service_time(started.elapsed());
                    }
                    result
                });
                task.await.map_err(|_| PoolError::JobPanicked)
            }
            .instrument(tracing::debug_span!("worker_pool"))
        };
        let mut watch = RequestWatch {
            _cancel: CancelOnDrop(cancel.clone()),
            metrics: Arc::clone(&metrics),
            answered: false,
        };
        let result = match tokio::time::timeout(deadline, work).await {
            Ok(result) => result,
            Err(_) => {
                cancel.cancel();
                metrics.record_rejection(Rejection::Deadline);
                tracing::warn!(
                    deadline_ms = deadline.as_millis() as u64,
                    "deadline exceeded: planning cancelled"
                );
                Err(PoolError::DeadlineExceeded { deadline })
            }
        };
        watch.answered = true;
        result
    }
}

/// Sets its flag when dropped: owned by the request's future, so a client that disconnects
/// (hyper drops the handler future) stops its work too.
struct CancelOnDrop(Cancel);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.cancel();
    }
}

/// Lives as long as a request waits for its job. Dropped before the answer (the client went
/// away and hyper dropped the handler's future) it counts the request as abandoned; dropped
/// at any time it sets the job's cancel flag, harmless once the job is done.
struct RequestWatch {
    _cancel: CancelOnDrop,
    metrics: Arc<Metrics>,
    answered: bool,
}

impl Drop for RequestWatch {
    fn drop(&mut self) {
        if !self.answered {
            self.metrics.record_rejection(Rejection::ClientGone);
            tracing::info!("client went away: planning cancelled");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicBool;

    fn pool(workers: usize, queue: usize, deadline_ms: u64) -> WorkerPool {
        let config = PoolConfig {
            workers,
            queue,
            deadline: Duration::from_millis(deadline_ms),
        };
        WorkerPool::new(config, Metrics::new())
    }

    /// Real work that stops when told: counts until cancelled or `limit` passes.
    fn spin_until_cancelled(cancel: &Cancel, limit: Duration) -> bool {
        let started = Instant::now();
        let mut x = 0u64;
        while !cancel.is_cancelled() && started.elapsed() < limit {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
            std::hint::black_box(x);
        }
        cancel.is_cancelled()
    }

    #[tokio::test]
    async fn a_full_pool_refuses_at_once() {
        let pool = pool(1, 1, 10_000);
        let a = pool.admit().unwrap();
        let b = pool.admit().unwrap();
        let started = Instant::now();
        assert!(matches!(
            pool.admit(),
            Err(PoolError::Busy { capacity: 2, .. })
        ));
        assert!(started.elapsed() < Duration::from_millis(10));
        drop((a, b));
        assert!(pool.admit().is_ok());
    }

    #[tokio::test]
    async fn a_request_that_could_not_run_within_the_deadline_is_refused_with_the_expected_wait() {
        // One worker, room for 10 waiting, 2.5 s deadline, 0.9 s a job: the first runs, the
        // second would wait 0.9 s (1.8 s in all), the third would wait 1.8 s and end at 2.7 s.
        let pool = pool(1, 10, 2_500);
        for _ in 0..60 {
            pool.record_service_time(Duration::from_millis(900));
        }
        let held = [pool.admit().unwrap(), pool.admit().unwrap()];
        match pool.admit() {
            Err(PoolError::Busy { retry_after, .. }) => {
                let expected = 2.0 * pool.service_time().as_secs_f64();
                assert!(
                    (retry_after.as_secs_f64() - expected).abs() < 1e-3,
                    "{retry_after:?}"
                );
                assert!((expected - 1.8).abs() < 1e-3);
            }
            other => panic!("{other:?}"),
        }
        drop(held);
        assert!(pool.admit().is_ok());
    }

    #[test]
    fn the_default_queue_is_what_the_deadline_absorbs_at_the_assumed_service_time() {
        assert_eq!(default_queue(2, Duration::from_secs(30)), 120);
        assert_eq!(default_queue(4, Duration::from_millis(100)), 8);
    }

    #[tokio::test]
    async fn a_job_past_its_deadline_is_cancelled_and_frees_its_worker() {
        let pool = pool(1, 0, 50);
        let stopped = Arc::new(AtomicBool::new(false));
        let seen = Arc::clone(&stopped);
        let started = Instant::now();
        let result = pool
            .admit()
            .unwrap()
            .run(move |cancel| {
                seen.store(
                    spin_until_cancelled(cancel, Duration::from_secs(5)),
                    Ordering::SeqCst,
                )
            })
            .await;
        assert!(matches!(result, Err(PoolError::DeadlineExceeded { .. })));
        assert!(started.elapsed() < Duration::from_millis(150));
        // The worker notices the flag within microseconds and gives its permits back.
        tokio::time::sleep(Duration::from_millis(20)).await;
        assert!(stopped.load(Ordering::SeqCst));
        assert_eq!(pool.metrics.in_flight(), 0);
        assert_eq!(pool.admit().unwrap().run(|_| 7).await, Ok(7));
    }

    #[tokio::test]
    async fn dropping_the_request_cancels_its_job() {
        let pool = pool(1, 0, 10_000);
        let stopped = Arc::new(AtomicBool::new(false));
        let seen = Arc::clone(&stopped);
        let request = pool.admit().unwrap().run(move |cancel| {
            seen.store(
                spin_until_cancelled(cancel, Duration::from_secs(5)),
                Ordering::SeqCst,
            )
        });
        let _ = tokio::time::timeout(Duration::from_millis(30), request).await;
        tokio::time::sleep(Duration::from_millis(20)).await;
        assert!(stopped.load(Ordering::SeqCst));
        assert_eq!(pool.metrics.in_flight(), 0);
        assert!(
            pool.metrics
                .render()
                .contains("graspd_rejections_total{reason=\"client_gone\"} 1")
        );
    }

    #[tokio::test]
    async fn a_panicking_job_is_an_error_not_a_lost_worker() {
        let pool = pool(1, 0, 10_000);
        let result: Result<(), _> = pool.admit().unwrap().run(|_| panic!("boom")).await;
        assert_eq!(result, Err(PoolError::JobPanicked));
        assert_eq!(pool.admit().unwrap().run(|_| 1).await, Ok(1));
    }
}
