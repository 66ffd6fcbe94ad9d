//! Why a use case did not produce its answer. The API's error type maps each to a status.

use crate::experience::StoreError;
use crate::gripper::ChoiceError;
use crate::io::ReadError;
use crate::planner::PlanError;
use crate::trust::TrustError;

use super::{ImportError, PoolError};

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
    /// The experience table refused a change or could not be read.
    #[error("experience table: {0}")]
    Store(#[from] StoreError),
    /// No experience entry with this id.
    #[error("no experience entry {0}")]
    ExperienceNotFound(i64),
    /// The hand and gripper asked for do not go together, or the gripper is unknown.
    #[error("query parameter '{}': {}", .0.parameter, .0.message)]
    Gripper(#[from] ChoiceError),
    /// An import line that is not an entry.
    #[error("import: {0}")]
    Import(#[from] ImportError),
    /// The key store or the audit trail did not answer.
    #[error("trust: {0}")]
    Trust(#[from] TrustError),
}
