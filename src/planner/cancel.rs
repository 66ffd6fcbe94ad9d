//! Cooperative cancellation: the service sets the flag when a deadline passes or the client
//! goes away, and the planner checks it between stages and inside its loops.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use super::PlanError;

/// A cheap, cloneable cancellation flag shared between a request and its planning work.
#[derive(Debug, Clone, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    /// A flag that is not set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks the work to stop at its next check.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`Cancel::cancel`] has been called.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// `Err(PlanError::Cancelled)` once cancelled.
    pub fn check(&self) -> Result<(), PlanError> {
        if self.is_cancelled() {
            Err(PlanError::Cancelled)
        } else {
            Ok(())
        }
    }
}
