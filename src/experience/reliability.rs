//! How much the robots' reports trust an entry: a Beta posterior on the probability that its
//! grasp holds.
//!
//! Prior Beta(α₀ = 2, β₀ = 1): a stored grasp had force closure on the mesh, so before any
//! report it is believed to hold more often than not (prior mean ⅔), but one report moves the
//! belief markedly. After s successes and f failures the posterior is Beta(2 + s, 1 + f), mean
//! (2 + s) / (3 + s + f). An entry is passed over (the next candidate or a fresh search is
//! used instead) when that mean falls below ½, that is when its failures outnumber its
//! successes by two or more: one failure is not enough to discard a grasp that held before,
//! two in a row are.
//!
//! Robots share the table, so one robot alone (a broken gripper, a miscalibrated camera, a
//! hostile client) must not pass over what works for the others: the mean rule applies only
//! once failures came from [`CORROBORATING_REPORTERS`] distinct reporters, or from an admin
//! (docs/method.md, "Trust").

use crate::geometry::Real;

/// α₀, the prior's pseudo-successes.
pub const PRIOR_SUCCESSES: Real = 2.0;
/// β₀, the prior's pseudo-failures.
pub const PRIOR_FAILURES: Real = 1.0;

/// Distinct reporters of failures it takes to pass an entry over (an admin counts as this many).
pub const CORROBORATING_REPORTERS: u32 = 2;

/// The outcomes reported for one entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Reliability {
    pub successes: u32,
    pub failures: u32,
    /// Distinct reporters of the failures, at most [`CORROBORATING_REPORTERS`].
    pub failure_reporters: u32,
}

impl Reliability {
    /// Counts whose failures are corroborated (as imported, or reported by an admin).
    pub fn new(successes: u32, failures: u32) -> Self {
        let reporters = if failures > 0 {
            CORROBORATING_REPORTERS
        } else {
            0
        };
        Self::with_reporters(successes, failures, reporters)
    }

    pub fn with_reporters(successes: u32, failures: u32, failure_reporters: u32) -> Self {
        Self {
            successes,
            failures,
            failure_reporters: failure_reporters.min(CORROBORATING_REPORTERS),
        }
    }

    /// The posterior mean of the success probability.
    pub fn mean(&self) -> Real {
        let a = PRIOR_SUCCESSES + self.successes as Real;
        let b = PRIOR_FAILURES + self.failures as Real;
        a / (a + b)
    }

    /// Whether lookups skip this entry: the mean below ½, on corroborated failures.
    pub fn passed_over(&self) -> bool {
        self.mean() < 0.5 && self.failure_reporters >= CORROBORATING_REPORTERS
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_more_failures_than_successes_pass_an_entry_over() {
        assert!(!Reliability::new(0, 0).passed_over());
        assert!(!Reliability::new(0, 1).passed_over());
        assert!(Reliability::new(0, 2).passed_over());
        assert!(!Reliability::new(3, 4).passed_over());
        assert!(Reliability::new(3, 5).passed_over());
        assert!((Reliability::new(0, 0).mean() - 2.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn failures_of_one_reporter_alone_do_not_pass_an_entry_over() {
        assert!(!Reliability::with_reporters(0, 9, 1).passed_over());
        assert!(Reliability::with_reporters(0, 2, 2).passed_over());
        assert_eq!(Reliability::with_reporters(0, 2, 7).failure_reporters, 2);
    }
}
