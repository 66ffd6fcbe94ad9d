//! Why a use case did not produce its answer. The API's error type maps each to a status.

use crate::io::ReadError;
use crate::planner::PlanError;

use super::PoolError;

/// Why a use case failed.
#[derive(Debug, thiserror::Error)]
pub enum ServiceError {
    /// The body is not a cloud in the format its content type names.
    #[error("{0}")]
    Read(#[from] ReadError),
    /// The cloud does not give an object (too few points, coplanar, low mesh confidence…),
    /// or the planning was cancelled.
    #[error("{0}")]
    Plan(#[from] PlanError),
    /// The pool refused, ran out of time, or the job failed.
    #[error("{0}")]
    Pool(#[from] PoolError),
    /// The database did not answer as it should.
    #[error("database: {0}")]
    Database(#[from] sqlx::Error),
}
