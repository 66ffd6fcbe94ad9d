//! The spacing of a cloud's points: the median distance from a point to its nearest other.

use std::num::NonZero;

use kiddo::SquaredEuclidean;

use super::{Point, Real, kd_tree};

const TWO: NonZero<usize> = NonZero::<usize>::MIN.saturating_add(1);

/// Median nearest-neighbour distance of `points` (0 for fewer than two), metres; computed on
/// at most 2,000 evenly strided points (all of them query the whole cloud).
pub fn point_spacing(points: &[Point]) -> Real {
    if points.len() < 2 {
        return 0.0;
    }
    let tree = kd_tree(points);
    let stride = points.len().div_ceil(2_000).max(1);
    let mut distances: Vec<Real> = points
        .iter()
        .step_by(stride)
        .filter_map(|p| {
            let at = [p.x, p.y, p.z];
            let near = tree
                .query(&at)
                .nearest_n::<SquaredEuclidean<f64>>(TWO)
                .execute();
            near.get(1).map(|n| n.distance.sqrt())
        })
        .collect();
    distances.sort_by(Real::total_cmp);
    distances.get(distances.len() / 2).copied().unwrap_or(0.0)
}
