//! The convex hull of a point set (Quickhull, paper II-D), through parry.

use parry3d_f64::math::Vector as PVector;

use super::{Point, TriMesh};

/// Why a hull could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum HullError {
    #[error("the points span no volume (fewer than 4, or all in one plane)")]
    Flat,
}

/// The convex hull of `points` as a closed, outward-wound mesh.
pub fn convex_hull(points: &[Point]) -> Result<TriMesh, HullError> {
    if points.len() < 4 {
        return Err(HullError::Flat);
    }
    let input: Vec<PVector> = points.iter().map(|p| PVector::new(p.x, p.y, p.z)).collect();
    let (vertices, faces) =
        parry3d_f64::transformation::try_convex_hull(&input).map_err(|_| HullError::Flat)?;
    let mesh = TriMesh::new(
        vertices.iter().map(|v| Point::new(v.x, v.y, v.z)).collect(),
        faces,
    );
    // A flat input gives a degenerate, two-sided "hull" of no volume.
    let volume: f64 = (0..mesh.faces.len())
        .map(|f| {
            let [a, b, c] = mesh.triangle(f);
            a.coords.dot(&b.coords.cross(&c.coords)) / 6.0
        })
        .sum();
    let diagonal = mesh.bounding_box_diagonal();
    if mesh.faces.len() < 4 || !(volume > 1e-9 * diagonal.powi(3)) {
        return Err(HullError::Flat);
    }
    Ok(mesh)
}
