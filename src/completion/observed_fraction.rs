//! How much of a mesh was measured: its area near the measured points.

use rayon::prelude::*;

use crate::geometry::{Point, Real, TriMesh, kd_tree, nearest_within};

/// Mesh area within `tolerance` of a measured point, over all mesh area (0 for a mesh
/// without area or no measured points). Each face is judged at four points (its centroid
/// and the midpoints between it and the corners), each standing for a quarter of its area.
pub fn observed_fraction(mesh: &TriMesh, observed: &[Point], tolerance: Real) -> Real {
    if observed.is_empty() || mesh.faces.is_empty() {
        return 0.0;
    }
    let tree = kd_tree(observed);
    let limit = tolerance * tolerance;
    let (seen, total) = (0..mesh.faces.len())
        .into_par_iter()
        .map(|f| {
            let [a, b, c] = mesh.triangle(f);
            let area = 0.5 * (b - a).cross(&(c - a)).norm();
            let centroid = Point::from((a.coords + b.coords + c.coords) / 3.0);
            let near = [centroid, a, b, c]
                .iter()
                .map(|corner| Point::from((centroid.coords + corner.coords) / 2.0))
                .filter(|q| nearest_within(&tree, q, limit).is_some())
                .count();
            (area * near as Real / 4.0, area)
        })
        .reduce(|| (0.0, 0.0), |x, y| (x.0 + y.0, x.1 + y.1));
    if total > 0.0 { seen / total } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cube_measured_on_its_top_face_is_one_sixth_observed() {
        let cube = TriMesh::cuboid(Point::new(0.0, 0.0, 0.0), Point::new(1.0, 1.0, 1.0));
        let top: Vec<Point> = (0..=50)
            .flat_map(|i| {
                (0..=50).map(move |j| Point::new(i as Real / 50.0, j as Real / 50.0, 1.0))
            })
            .collect();
        let fraction = observed_fraction(&cube, &top, 0.03);
        assert!((fraction - 1.0 / 6.0).abs() < 0.02, "fraction {fraction}");
        assert_eq!(observed_fraction(&cube, &[], 0.03), 0.0);
    }
}
