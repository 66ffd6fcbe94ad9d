//! The clusters that are one object: a view's occlusions and grazing surfaces split an object
//! into pieces stacked over one footprint (a duck's head over its body), while objects that
//! stand apart on a table have footprints apart. `docs/method.md`, section "Scenes: support
//! plane, clusters and table-safe grasps", *One object, several clusters*.

use super::{PlaneFrame, convex_polygon};
use crate::geometry::{Point, Real};

/// Merges into cluster `target` (indices into `points`) every cluster whose footprint on the
/// table (`frame`) overlaps the target's, grown by `margin` metres, until none does; the other
/// clusters are returned as they were, in their order. Returns the target's indices and the
/// others'.
pub fn merge_over_footprint(
    points: &[Point],
    mut clusters: Vec<Vec<usize>>,
    target: usize,
    frame: &PlaneFrame,
    margin: Real,
) -> (Vec<usize>, Vec<Vec<usize>>) {
    let mut merged = clusters.remove(target);
    loop {
        let outline = |members: &[usize]| {
            let flat: Vec<[f64; 2]> = members
                .iter()
                .map(|&i| frame.coordinates(&points[i]))
                .collect();
            convex_polygon(&flat)
        };
        let footprint = outline(&merged);
        let overlapping = clusters.iter().position(|other| {
            let inside = |i: &usize| footprint.depth(&frame.coordinates(&points[*i])) > -margin;
            let theirs = outline(other);
            let covered = |i: &usize| theirs.depth(&frame.coordinates(&points[*i])) > -margin;
            other.iter().any(inside) || merged.iter().any(covered)
        });
        match overlapping {
            Some(k) => merged.extend(clusters.remove(k)),
            None => return (merged, clusters),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Plane;

    fn column(x: Real, z0: Real, z1: Real) -> Vec<Point> {
        (0..40)
            .map(|k| {
                let t = k as Real / 39.0;
                let a = t * 12.0;
                Point::new(x + 0.02 * a.cos(), 0.02 * a.sin(), z0 + t * (z1 - z0))
            })
            .collect()
    }

    #[test]
    fn a_piece_over_the_target_joins_it_and_a_neighbour_apart_does_not() {
        let mut points = column(0.0, 0.0, 0.05); // the body
        points.extend(column(0.005, 0.08, 0.1)); // its head, seen apart
        points.extend(column(0.2, 0.0, 0.05)); // another object
        let clusters = vec![(0..40).collect(), (40..80).collect(), (80..120).collect()];
        let frame =
            PlaneFrame::of(&Plane::from_coefficients([0.0, 0.0, 1.0, 0.0]).expect("a plane"));
        let (target, others) = merge_over_footprint(&points, clusters, 0, &frame, 0.005);
        assert_eq!(target.len(), 80);
        assert_eq!(others, vec![(80..120).collect::<Vec<_>>()]);
    }
}
