//! How a replica's index follows every replica's commits on one PostgreSQL
//! (docs/method.md, "Fleet store on PostgreSQL").
//!
//! The change log (`experience_change`) numbers every insert, update and delete of the table
//! in commit order. A replica remembers the last number it applied (its *position*) and
//! catches up with one query, the changes after it joined with the entries as they are now;
//! applying "the entry as it is now" is idempotent, so a change read twice does no harm.
//! It catches up after each of its own commits, on every NOTIFY (which only wakes it: the
//! log is the truth), and after every (re)connection of its listener, since notifications
//! sent while the listener was down are lost. It is *caught up* while its listener is
//! connected and the last catch-up since the connection succeeded.

use std::sync::atomic::{AtomicBool, AtomicI64, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde::Serialize;
use sqlx::postgres::{PgListener, PgRow};
use sqlx::{PgPool, Row};

use super::StoreError;
use super::entry_row::from_row;
use super::postgres::store_error;
use crate::experience::ExperienceIndex;
use crate::experience::index::Change;

/// The channel the change log's trigger notifies.
pub(super) const CHANNEL: &str = "graspd_experience";

/// Changes read by one catch-up query, at most (the catch-up repeats until it is through).
const CATCH_UP_PAGE: i64 = 1000;

/// Wait before reconnecting a lost listener.
const RECONNECT_PAUSE: Duration = Duration::from_millis(250);

/// Where a replica stands, for `/readyz` and `/metrics`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReplicationStatus {
    /// The listener is connected and the index holds every change committed before its last
    /// catch-up.
    pub caught_up: bool,
    /// The last change-log number applied to the index.
    pub position: i64,
    /// Seconds: while caught up, the largest delay between a change's commit (database
    /// clock) and its application here in the last catch-up that applied any; while not,
    /// the time since the listener was lost (a lower bound of the delay of anything
    /// committed meanwhile).
    pub lag_seconds: f64,
}

/// A replica's place in the change log and its index.
#[derive(Debug)]
pub(super) struct Replication {
    pool: PgPool,
    index: Arc<ExperienceIndex>,
    /// The position; held through a catch-up so that catch-ups apply in log order.
    cursor: tokio::sync::Mutex<i64>,
    position: AtomicI64,
    caught_up: AtomicBool,
    /// `f64` bits of the last catch-up's largest delay.
    lag: AtomicU64,
    behind_since: Mutex<Option<Instant>>,
}

impl Replication {
    /// A replica whose index holds every change up to `position`.
    pub(super) fn new(pool: PgPool, index: Arc<ExperienceIndex>, position: i64) -> Arc<Self> {
        Arc::new(Self {
            pool,
            index,
            cursor: tokio::sync::Mutex::new(position),
            position: AtomicI64::new(position),
            caught_up: AtomicBool::new(false),
            lag: AtomicU64::new(0f64.to_bits()),
            behind_since: Mutex::new(Some(Instant::now())),
        })
    }

    /// The last change-log number, before the table is read at start.
    pub(super) async fn head(pool: &PgPool) -> Result<i64, StoreError> {
        sqlx::query_scalar("SELECT coalesce(max(seq), 0) FROM experience_change")
            .fetch_one(pool)
            .await
            .map_err(store_error)
    }

    pub(super) fn status(&self) -> ReplicationStatus {
        let caught_up = self.caught_up.load(Ordering::Acquire);
        let behind = self
            .behind_since
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .map_or(0.0, |since| since.elapsed().as_secs_f64());
        let lag = f64::from_bits(self.lag.load(Ordering::Relaxed));
        ReplicationStatus {
            caught_up,
            position: self.position.load(Ordering::Acquire),
            lag_seconds: if caught_up { lag } else { lag.max(behind) },
        }
    }

    /// Applies every change committed after the position; how many it applied.
    pub(super) async fn catch_up(&self) -> Result<usize, StoreError> {
        let mut cursor = self.cursor.lock().await;
        let mut applied = 0;
        let mut largest_delay: Option<f64> = None;
        loop {
            let rows = sqlx::query(
                "SELECT c.seq, c.entry_id, \
                        extract(epoch FROM clock_timestamp() - c.committed_at)::float8 AS delay, \
                        e.id, e.content_hash, e.descriptor, e.volume, e.center_of_mass, \
                        e.principal_axes, e.contacts, e.quality, e.mu, e.planned_as, \
                        e.robot_id, e.created_at, e.successes, e.failures, e.failure_reporters, \
                        e.gripper \
                 FROM experience_change c LEFT JOIN experience e ON e.id = c.entry_id \
                 WHERE c.seq > $1 ORDER BY c.seq LIMIT $2",
            )
            .bind(*cursor)
            .bind(CATCH_UP_PAGE)
            .fetch_all(&self.pool)
            .await
            .map_err(store_error)?;
            let Some(last) = rows.last() else { break };
            let last_seq: i64 = last.try_get("seq").map_err(store_error)?;
            let mut changes = Vec::with_capacity(rows.len());
            for row in &rows {
                changes.push(change_of(row)?);
                let delay: f64 = row.try_get("delay").map_err(store_error)?;
                largest_delay = Some(largest_delay.map_or(delay, |d| d.max(delay)));
            }
            self.index.apply(changes);
            applied += rows.len();
            *cursor = last_seq;
            self.position.store(last_seq, Ordering::Release);
            if (rows.len() as i64) < CATCH_UP_PAGE {
                break;
            }
        }
        if let Some(delay) = largest_delay {
            self.lag.store(delay.max(0.0).to_bits(), Ordering::Relaxed);
        }
        Ok(applied)
    }

    fn set_caught_up(&self, caught_up: bool) {
        let mut since = self.behind_since.lock().unwrap_or_else(|p| p.into_inner());
        match caught_up {
            true => *since = None,
            false => {
                since.get_or_insert_with(Instant::now);
            }
        }
        self.caught_up.store(caught_up, Ordering::Release);
    }

    /// Follows the other replicas until the pool closes: LISTEN, catch up, then catch up on
    /// every notification; on a lost connection, again from the start.
    pub(super) async fn follow(self: Arc<Self>) {
        while !self.pool.is_closed() {
            match self.listen_and_apply().await {
                Ok(()) => {}
                Err(error) if self.pool.is_closed() => {
                    tracing::debug!(%error, "replication stopped: the pool is closed");
                }
                Err(error) => {
                    if self.caught_up.load(Ordering::Acquire) {
                        tracing::warn!(%error, "replication listener lost; reconnecting");
                    }
                    self.set_caught_up(false);
                    tokio::time::sleep(RECONNECT_PAUSE).await;
                }
            }
        }
        self.set_caught_up(false);
    }

    /// One connection's life: returns when it is lost.
    async fn listen_and_apply(&self) -> Result<(), StoreError> {
        let mut listener = PgListener::connect_with(&self.pool)
            .await
            .map_err(store_error)?;
        // A lost connection ends this function (`Ok(None)`) instead of reconnecting inside
        // the listener, so that every reconnection is followed by a catch-up.
        listener.eager_reconnect(false);
        listener.listen(CHANNEL).await.map_err(store_error)?;
        self.catch_up().await?;
        if !self.caught_up.load(Ordering::Acquire) {
            tracing::info!(
                position = self.position.load(Ordering::Acquire),
                "replication caught up"
            );
        }
        self.set_caught_up(true);
        loop {
            match listener.try_recv().await.map_err(store_error)? {
                Some(_) => {
                    // Each notification only says "there is more": drain them, read once.
                    while listener.next_buffered().is_some() {}
                    self.catch_up().await?;
                }
                None => return Err(StoreError::Unavailable("listener connection lost".into())),
            }
        }
    }
}

/// The index change a change-log row asks for: the entry as it is now, or its removal when
/// it is gone (deleted by this change or a later one).
fn change_of(row: &PgRow) -> Result<Change, StoreError> {
    let entry_id: i64 = row.try_get("entry_id").map_err(store_error)?;
    let present: Option<i64> = row.try_get("id").map_err(store_error)?;
    if present.is_none() {
        return Ok(Change::Remove(entry_id));
    }
    Ok(Change::Current(Box::new(from_row(row)?)))
}
