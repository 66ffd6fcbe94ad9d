//! The kd-tree over a cloud's points that denoising, smoothing, decimation and the widened
//! hull search.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use super::{Point, Real};

/// A kd-tree over `points`; items are indices into the slice.
pub fn kd_tree(points: &[Point]) -> ImmutableKdTree<f64, 3> {
    let entries: Vec<[f64; 3]> = points.iter().map(|p| [p.x, p.y, p.z]).collect();
    // Construction only fails on an empty slice, which a PointCloud never is.
    ImmutableKdTree::new_from_slice(&entries).unwrap_or_default()
}

/// The squared distance from `q` to the nearest point of `tree` when one lies within
/// `radius2` (a squared distance) of it, else `None`. Bounded by the radius, the search
/// prunes what an unbounded nearest-point query visits far from the cloud.
pub fn nearest_within(tree: &ImmutableKdTree<f64, 3>, q: &Point, radius2: Real) -> Option<Real> {
    nearest_item_within(tree, q, radius2).map(|(_, distance)| distance)
}

/// The index of the nearest point of `tree` to `q` and its squared distance, when one lies
/// within `radius2` (a squared distance) of it, else `None` (see [`nearest_within`]).
pub fn nearest_item_within(
    tree: &ImmutableKdTree<f64, 3>,
    q: &Point,
    radius2: Real,
) -> Option<(usize, Real)> {
    tree.query(&[q.x, q.y, q.z])
        .nearest_n::<SquaredEuclidean<f64>>(NonZero::<usize>::MIN)
        .within::<SquaredEuclidean<f64>>(radius2)
        .execute()
        .first()
        .map(|found| (found.item as usize, found.distance))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_point_within_a_radius_is_the_nearest_point_or_none() {
        let points: Vec<Point> = (0..200)
            .map(|i| {
                let t = i as Real * 0.37;
                Point::new(t.sin(), t.cos() * 0.5, (t * 0.11).fract())
            })
            .collect();
        let tree = kd_tree(&points);
        for k in 0..50 {
            let q = Point::new(k as Real * 0.07 - 1.5, 0.3, 0.5);
            let nearest = (points.iter())
                .map(|p| (p - q).norm_squared())
                .fold(Real::INFINITY, Real::min);
            for radius2 in [0.001, 0.05, 0.5, 4.0] {
                let expected = (nearest <= radius2).then_some(nearest);
                let found = nearest_within(&tree, &q, radius2);
                match (expected, found) {
                    (Some(e), Some(f)) => assert!((e - f).abs() < 1e-12, "{e} {f}"),
                    (e, f) => assert_eq!(e, f, "query {k}, radius² {radius2}"),
                }
            }
        }
    }
}
