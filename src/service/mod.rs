//! The use cases behind the HTTP routes: analyse an object, plan a grasp, tell whether the
//! service is ready. Everything here is free of HTTP; planning runs on the bounded
//! [`WorkerPool`].

mod analyze_object;
mod plan_grasp;
mod read_body;
mod readiness;
mod service_error;
mod worker_pool;

use std::sync::Arc;

use sqlx::SqlitePool;

use crate::telemetry::Metrics;
use read_body::read_body;

pub use analyze_object::AnalyzeRequest;
pub use plan_grasp::GraspRequest;
pub use readiness::Readiness;
pub use service_error::ServiceError;
pub use worker_pool::{Admission, PoolConfig, PoolError, RETRY_AFTER, WorkerPool};

/// What the use cases share: the worker pool, the database and the metrics.
#[derive(Debug, Clone)]
pub struct Service {
    pool: WorkerPool,
    database: SqlitePool,
    metrics: Arc<Metrics>,
}

impl Service {
    pub fn new(pool: WorkerPool, database: SqlitePool, metrics: Arc<Metrics>) -> Self {
        Self {
            pool,
            database,
            metrics,
        }
    }

    /// Takes a place on the worker pool for one planning request, or says the server is busy.
    pub fn admit(&self) -> Result<Admission, ServiceError> {
        Ok(self.pool.admit()?)
    }

    /// The worker pool (its size, and draining it at shutdown).
    pub fn pool(&self) -> &WorkerPool {
        &self.pool
    }

    /// The metrics every layer records into.
    pub fn metrics(&self) -> &Arc<Metrics> {
        &self.metrics
    }

    /// Closes the database (at shutdown, after the last request).
    pub async fn close(&self) {
        self.database.close().await;
    }
}
