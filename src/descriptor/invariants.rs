//! The rotation-invariant norms F_nl = ‖Ω_nl‖ = (Σ_{m=−l}^{l} |Ω_nlm|²)^½ (Novotni & Klein
//! section 4.3): rotations mix the 2l + 1 moments of one (n, l) by a unitary Wigner matrix, so
//! each (n, l) pair gives one invariant. (The widely copied original code summed all l of one n
//! into a single number; here there is one norm per pair, as the paper defines.)

use super::ZernikeMoments;
use crate::geometry::Real;

/// The (n, l) of each invariant, in descriptor order: n = 0..=order, then l = n mod 2, ..., n
/// step 2 (49 pairs for order 12).
pub fn invariant_indices(order: usize) -> Vec<(usize, usize)> {
    (0..=order)
        .flat_map(|n| (n % 2..=n).step_by(2).map(move |l| (n, l)))
        .collect()
}

/// F_nl for every pair of [`invariant_indices`], in that order.
pub fn invariants(moments: &ZernikeMoments) -> Vec<Real> {
    invariant_indices(moments.order())
        .into_iter()
        .map(|(n, l)| moments.norm_squared(n, l).sqrt())
        .collect()
}
