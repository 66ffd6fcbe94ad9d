//! Walls thinner than the sampling (issue 30; `docs/method.md`, *Mesh*, "Thin walls"): the
//! points that face another point's opposite face across less than a reach of a few
//! spacings.
//!
//! The mesh is built from samples about one spacing apart. Where a wall's two faces are
//! closer than that, the labelling cannot tell the wall from the space beside it: it may
//! fill a tray's hollow or erode a channel's wall, and the points still lie on the mesh, so
//! neither the confidence nor the supported area sees it. The points' outward normals do:
//! a point on one face of a thin wall has, within the reach, a point whose normal is
//! opposite and which lies behind it.

use kiddo::SquaredEuclidean;

use crate::geometry::{Point, Real, Vector, kd_tree};

/// How far, in sample spacings, a point looks for the opposite face: walls up to 1.5
/// spacings thick count as thin.
pub const THIN_WALL_REACH: Real = 1.5;

/// The fraction of thin-wall points from which the answer warns that its volume may be
/// off. Measured at a reach of 1.5 spacings on `tests/thin_walls.rs`: the trays, channels,
/// brackets and unions with normals and 2 mm walls, and their 4 mm ones at 800 points, have
/// 0.24–0.53 (among them the four that were 33–113 % off); the 2 mm gear at 800 points
/// 0.12. The dev clouds with normals have at most 0.039 (the 800-point bunny), but for the
/// thin-walled shape sorter, servo horn and traffic cone at 800 points (0.18–0.58, within
/// 10 % of their volumes) and the full shape sorter (0.079).
pub const THIN_WALL_WARNING: Real = 0.1;

/// At most this many of a cloud's points are asked (they search all of them).
pub const THIN_WALL_QUERIES: usize = 2_000;

/// Two normals are opposite when their cosine is at most this (about 135° apart).
const OPPOSITE: Real = -0.7;

/// The fraction of `points` (with their outward `normals`) that have, within `reach`
/// metres, a point whose normal is opposite to theirs and which lies behind them (on the
/// inner side of their tangent plane); 0 without points. At most `max_points` evenly
/// strided points are asked; they search all the points.
pub fn thin_wall_fraction(
    points: &[Point],
    normals: &[Vector],
    reach: Real,
    max_points: usize,
) -> Real {
    if points.is_empty() || normals.len() != points.len() {
        return 0.0;
    }
    let tree = kd_tree(points);
    let stride = points.len().div_ceil(max_points.max(1)).max(1);
    let (mut asked, mut thin) = (0usize, 0usize);
    for (p, n) in points.iter().zip(normals).step_by(stride) {
        asked += 1;
        let near = (tree.query(&[p.x, p.y, p.z]))
            .within::<SquaredEuclidean<f64>>(reach * reach)
            .unsorted()
            .execute();
        let faced = near.iter().any(|m| {
            let j = m.item as usize;
            normals[j].dot(n) <= OPPOSITE && (points[j] - p).dot(n) < 0.0
        });
        thin += usize::from(faced);
    }
    thin as Real / asked as Real
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both faces of a square sheet of side 1 and thickness `t`, on a grid of `step`, with
    /// their outward normals.
    fn sheet(t: Real, step: Real) -> (Vec<Point>, Vec<Vector>) {
        let n = (1.0 / step).round() as usize;
        let mut points = Vec::new();
        let mut normals = Vec::new();
        for i in 0..=n {
            for j in 0..=n {
                let (x, y) = (i as Real * step, j as Real * step);
                points.extend([Point::new(x, y, 0.0), Point::new(x, y, t)]);
                normals.extend([-Vector::z(), Vector::z()]);
            }
        }
        (points, normals)
    }

    #[test]
    fn a_sheet_thinner_than_the_reach_is_thin_and_a_thicker_one_not() {
        let (points, normals) = sheet(0.05, 0.1);
        assert_eq!(thin_wall_fraction(&points, &normals, 0.15, 10_000), 1.0);
        assert_eq!(thin_wall_fraction(&points, &normals, 0.04, 10_000), 0.0);
        // Normals facing inward: the opposite point lies in front, not behind.
        let inward: Vec<Vector> = normals.iter().map(|n| -n).collect();
        assert_eq!(thin_wall_fraction(&points, &inward, 0.15, 10_000), 0.0);
        assert_eq!(thin_wall_fraction(&[], &[], 0.15, 10_000), 0.0);
    }
}
