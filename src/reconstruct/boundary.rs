//! The surface: the faces between inside and outside tetrahedra, wound outward.

use super::labelling::{FACES, Label, Side};
use crate::geometry::{Delaunay3, NO_TET, TriMesh};

/// The boundary of the inside tetrahedra as a mesh, and for each mesh vertex the index of the
/// Delaunay vertex (the cloud point) it came from.
pub fn boundary_mesh(delaunay: &Delaunay3, labels: &[Label]) -> (TriMesh, Vec<u32>) {
    let mut index = vec![u32::MAX; delaunay.points.len()];
    let mut vertex_source = Vec::new();
    let mut mesh = TriMesh::default();
    for (t, tet) in delaunay.tets.iter().enumerate() {
        if labels[t].side != Side::Inside {
            continue;
        }
        for (i, &n) in tet.neighbors.iter().enumerate() {
            if n != NO_TET && labels[n as usize].side == Side::Inside {
                continue;
            }
            let face = FACES[i].map(|k| {
                let v = tet.vertices[k];
                if index[v as usize] == u32::MAX {
                    index[v as usize] = mesh.vertices.len() as u32;
                    mesh.vertices.push(delaunay.points[v as usize]);
                    vertex_source.push(v);
                }
                index[v as usize]
            });
            mesh.faces.push(face);
        }
    }
    (mesh, vertex_source)
}
