//! Interpolation of sparse clouds (paper II-B2, `SPEC.md` step 5): new points on the mesh of
//! the sparse cloud, by triangle edge bisection, which the decimation then evens out.

use std::collections::HashMap;

use crate::geometry::{Point, PointCloud, Real, TriMesh};

/// Parameters of the interpolation; the defaults are the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct InterpolateOptions {
    /// Subdivide every triangle until the mesh has more vertices than this (default 2000).
    pub target: usize,
    /// Then subdivide the triangles whose perimeter exceeds this multiple of the mean
    /// (default 1.2).
    pub long_factor: Real,
}

impl Default for InterpolateOptions {
    fn default() -> Self {
        Self {
            target: 2000,
            long_factor: 1.2,
        }
    }
}

/// The vertices of `mesh` after (i) subdividing all triangles 1 → 4 until there are more than
/// `target` vertices and (ii) subdividing the triangles longer than `long_factor` × the mean
/// perimeter once more, as a cloud to decimate.
pub fn interpolate(mesh: &TriMesh, options: &InterpolateOptions) -> Option<PointCloud> {
    let mut mesh = mesh.clone();
    while mesh.vertices.len() <= options.target && !mesh.faces.is_empty() {
        mesh = subdivide(&mesh, |_| true);
    }
    let perimeters: Vec<Real> = (0..mesh.faces.len())
        .map(|f| mesh.face_perimeter(f))
        .collect();
    let mean = perimeters.iter().sum::<Real>() / perimeters.len().max(1) as Real;
    let long: Vec<bool> = perimeters
        .iter()
        .map(|&p| p > options.long_factor * mean)
        .collect();
    let mesh = subdivide(&mesh, |f| long[f]);
    PointCloud::new(mesh.vertices, None).ok()
}

/// Splits each selected triangle into four by its edge midpoints (shared between neighbours).
fn subdivide(mesh: &TriMesh, selected: impl Fn(usize) -> bool) -> TriMesh {
    let mut vertices = mesh.vertices.clone();
    let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
    let mut midpoint = |a: u32, b: u32, vertices: &mut Vec<Point>| -> u32 {
        let key = (a.min(b), a.max(b));
        *midpoints.entry(key).or_insert_with(|| {
            vertices.push(Point::from(
                (vertices[a as usize].coords + vertices[b as usize].coords) / 2.0,
            ));
            (vertices.len() - 1) as u32
        })
    };
    let mut faces = Vec::with_capacity(mesh.faces.len() * 4);
    for (f, &[a, b, c]) in mesh.faces.iter().enumerate() {
        if !selected(f) {
            faces.push([a, b, c]);
            continue;
        }
        let (ab, bc, ca) = (
            midpoint(a, b, &mut vertices),
            midpoint(b, c, &mut vertices),
            midpoint(c, a, &mut vertices),
        );
        faces.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    TriMesh::new(vertices, faces)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tetrahedron_is_subdivided_past_the_target() {
        let mesh = TriMesh::unit_tetrahedron();
        let cloud = interpolate(
            &mesh,
            &InterpolateOptions {
                target: 100,
                long_factor: 1.2,
            },
        )
        .unwrap();
        // 4 → 10 → 34 → 130 vertices (no face of this one is 1.2 × longer than the mean).
        assert!(cloud.len() >= 130);
    }
}
