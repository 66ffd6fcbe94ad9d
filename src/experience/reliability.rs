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

use crate::geometry::Real;

/// α₀, the prior's pseudo-successes.
pub const PRIOR_SUCCESSES: Real = 2.0;
/// β₀, the prior's pseudo-failures.
pub const PRIOR_FAILURES: Real = 1.0;

/// The outcomes reported for one entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Reliability {
    pub successes: u32,
    pub failures: u32,
}

impl Reliability {
    pub fn new(successes: u32, failures: u32) -> Self {
        Self {
            successes,
            failures,
        }
    }

    /// The posterior mean of the success probability.
    pub fn mean(&self) -> Real {
        let a = PRIOR_SUCCESSES + self.successes as Real;
        let b = PRIOR_FAILURES + self.failures as Real;
        a / (a + b)
    }

    /// Whether lookups skip this entry.
    pub fn passed_over(&self) -> bool {
        self.mean() < 0.5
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
}
