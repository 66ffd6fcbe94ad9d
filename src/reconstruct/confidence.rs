//! Mesh confidence (paper II-C): the fraction of the points the mesh represents.

use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh as ParryMesh;

use crate::geometry::{Point, Real, TriMesh};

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
    if !missing.is_empty() && !mesh.faces.is_empty() {
        let (lo, hi) = crate::geometry::bounding_box(points);
        let limit = tolerance * (hi - lo).norm();
        let vertices = mesh
            .vertices
            .iter()
            .map(|p| PVector::new(p.x, p.y, p.z))
            .collect();
        if let Ok(parry) = ParryMesh::new(vertices, mesh.faces.clone()) {
            represented += missing
                .iter()
                .filter(|&&i| {
                    let p = points[i];
                    parry.distance_to_local_point(PVector::new(p.x, p.y, p.z), true) <= limit
                })
                .count();
        }
    }
    represented as Real / points.len() as Real
}
