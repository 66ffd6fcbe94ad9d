//! Mesh confidence (paper II-C): the fraction of the points the mesh represents.

use kiddo::SquaredEuclidean;
use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh as ParryMesh;

use crate::geometry::{Point, Real, TriMesh, kd_tree};

/// The fraction of `points` that are vertices of `mesh` (listed in `vertex_source`) or lie
/// within `tolerance` × the bounding-box diagonal of the points from its surface.
pub fn confidence(
    mesh: &TriMesh,
    vertex_source: &[u32],
    points: &[Point],
    tolerance: Real,
) -> Real {
    if points.is_empty() {
        return 0.0;
    }
    let mut on_mesh = vec![false; points.len()];
    for &v in vertex_source {
        if let Some(flag) = on_mesh.get_mut(v as usize) {
            *flag = true;
        }
    }
    let fraction = |represented: usize| represented as Real / points.len() as Real;
    let missing: Vec<usize> = (0..points.len()).filter(|&i| !on_mesh[i]).collect();
    if missing.is_empty() || mesh.faces.is_empty() {
        return fraction(points.len() - missing.len());
    }
    let (lo, hi) = crate::geometry::bounding_box(points);
    let limit = tolerance * (hi - lo).norm();
    // A point within the tolerance of a vertex is within it of the surface: only the others
    // need their distance to the faces, and the faces' bounding-volume tree built for it
    // (about 2 ms for 4,000 faces; the vertices' kd-tree and a query per point, 0.5 ms for
    // 2,000 points).
    let vertices = kd_tree(&mesh.vertices);
    let far: Vec<usize> = (missing.into_iter())
        .filter(|&i| {
            let at = [points[i].x, points[i].y, points[i].z];
            let nearest = (vertices.query(&at))
                .nearest_one::<SquaredEuclidean<f64>>()
                .execute();
            nearest.distance > limit * limit
        })
        .collect();
    let near = points.len() - far.len();
    if far.is_empty() {
        return fraction(near);
    }
    let corners = mesh
        .vertices
        .iter()
        .map(|p| PVector::new(p.x, p.y, p.z))
        .collect();
    let Ok(parry) = ParryMesh::new(corners, mesh.faces.clone()) else {
        return fraction(near);
    };
    let reached = (far.iter())
        .filter(|&&i| {
            let p = points[i];
            parry.distance_to_local_point(PVector::new(p.x, p.y, p.z), true) <= limit
        })
        .count();
    fraction(near + reached)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_on_the_faces_count_and_points_off_them_do_not() {
        // The unit cube's two triangles a face: a face's centre is half an edge from every
        // vertex, far beyond the tolerance (1 % of the points' diagonal), yet on the surface.
        let cube = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 1.0));
        let points = [
            Point::new(0.5, 0.5, 1.0),   // on a face, far from the vertices
            Point::new(0.5, 0.5, 1.005), // just off that face, within the tolerance
            Point::new(1.0, 1.0, 1.004), // near a vertex only
            Point::new(0.5, 0.5, 0.5),   // the centre
            Point::new(2.0, 2.0, 2.0),   // outside, far
        ];
        // The points' diagonal is 2√3, the tolerance 1 % of it: 0.035.
        let represented = confidence(&cube, &[], &points, 0.01);
        assert_eq!(represented, 3.0 / 5.0);
        // A point listed as a vertex counts wherever it is.
        assert_eq!(confidence(&cube, &[3, 4], &points, 0.01), 1.0);
    }
}
