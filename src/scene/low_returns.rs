//! The object's lowest returns: a table seen with noise σ leaves its band 3σ thick, and the
//! returns of the object's bottom rim inside the band are the table's, so the target starts
//! a band's height above the table and its completion and mesh lose that slice. The upper
//! part of the band holds few table returns (the table's own above 1.5σ: about 7 %), and
//! those near the target are the object's rim. `docs/method.md`, section "Scenes: support
//! plane, clusters and table-safe grasps", *The lowest returns*.

use crate::geometry::{Plane, Point, Real, kd_tree, nearest_within};

/// Adds to `target` (indices into `points`) every point between `low` and `high` over
/// `table` that lies within `radius` of a point of the target.
pub fn join_low_returns(
    points: &[Point],
    mut target: Vec<usize>,
    table: &Plane,
    (low, high): (Real, Real),
    radius: Real,
) -> Vec<usize> {
    let members: Vec<Point> = target.iter().map(|&i| points[i]).collect();
    if members.is_empty() || radius.is_nan() || radius <= 0.0 {
        return target;
    }
    let tree = kd_tree(&members);
    let radius2 = radius * radius;
    target.extend((0..points.len()).filter(|&i| {
        let height = table.signed_distance(&points[i]);
        (low..high).contains(&height) && nearest_within(&tree, &points[i], radius2).is_some()
    }));
    target
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_returns_near_the_target_join_it_and_others_do_not() {
        let table = Plane::from_coefficients([0.0, 0.0, 1.0, 0.0]).unwrap();
        let points = vec![
            Point::new(0.0, 0.0, 0.010),   // the target
            Point::new(0.003, 0.0, 0.004), // in the upper band, near: joins
            Point::new(0.003, 0.0, 0.001), // in the lower band: stays the table's
            Point::new(0.050, 0.0, 0.004), // in the upper band, far: stays
        ];
        let joined = join_low_returns(&points, vec![0], &table, (0.003, 0.006), 0.008);
        assert_eq!(joined, vec![0, 1]);
    }
}
