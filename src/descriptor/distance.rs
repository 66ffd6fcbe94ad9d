//! Distances between descriptors, for the experience lookup.

use super::Descriptor;
use crate::geometry::Real;

/// The Euclidean distance ‖a − b‖ between two descriptors of the same order.
///
/// Euclidean because the F_nl are norms of orthonormal-basis coefficients: by Parseval,
/// Σ F_nl² is the L² energy of the shape's expansion, so ‖a − b‖ is a lower bound on the L²
/// distance between the two (best-aligned) voxel functions, which is what Novotni & Klein
/// (section 5) and the paper compare shapes by; it is also what the kd-tree (kiddo,
/// `SquaredEuclidean`) indexes. Extra trailing values of a longer descriptor count as
/// differences from 0.
pub fn distance(a: &Descriptor, b: &Descriptor) -> Real {
    let (long, short) = if a.values.len() >= b.values.len() {
        (a, b)
    } else {
        (b, a)
    };
    long.values
        .iter()
        .enumerate()
        .map(|(i, x)| (x - short.values.get(i).copied().unwrap_or(0.0)).powi(2))
        .sum::<Real>()
        .sqrt()
}

/// ‖a − b‖ / ‖b‖: the relative error of `a` against the reference `b` (∞ when `b` is zero
/// and `a` is not, 0 when both are).
pub fn relative_distance(a: &Descriptor, b: &Descriptor) -> Real {
    let d = distance(a, b);
    let scale = b.values.iter().map(|x| x * x).sum::<Real>().sqrt();
    if d == 0.0 { 0.0 } else { d / scale }
}
