//! Mesh confidence (paper II-C): the fraction of the points the mesh represents.

use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh as ParryMesh;

use kiddo::SquaredEuclidean;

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
    let missing: Vec<usize> = (0..points.len()).filter(|&i| !on_mesh[i]).collect();
    let mut represented = points.len() - missing.len();
    if missing.is_empty() || mesh.faces.is_empty() {
        return represented as Real / points.len() as Real;
    }
    let (lo, hi) = crate::geometry::bounding_box(points);
    let limit = tolerance * (hi - lo).norm();
    // A point within the tolerance of a vertex is within it of the surface: only the others
    // need their distance to the faces, and the faces' bounding-volume tree built for it
    // (2 ms on 4,000 faces, against a tenth of that for the vertices' kd-tree).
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
    represented = points.len() - far.len();
    if far.is_empty() {
        return represented as Real / points.len() as Real;
    }
    let corners = mesh
        .vertices
        .iter()
        .map(|p| PVector::new(p.x, p.y, p.z))
        .collect();
    if let Ok(parry) = ParryMesh::new(corners, mesh.faces.clone()) {
        represented += (far.iter())
            .filter(|&&i| {
                let p = points[i];
                parry.distance_to_local_point(PVector::new(p.x, p.y, p.z), true) <= limit
            })
            .count();
    }
    represented as Real / points.len() as Real
}
