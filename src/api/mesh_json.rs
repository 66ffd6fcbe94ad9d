//! A mesh as the JSON of `include=mesh`: `{"vertices": [[x, y, z], …], "faces": [[a, b, c], …]}`.

use serde::Serialize;

use crate::geometry::{Real, TriMesh};

/// The `mesh` of a response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshJson {
    /// Metres, in the cloud's frame.
    pub vertices: Vec<[Real; 3]>,
    /// Vertex indices, counter-clockwise seen from outside.
    pub faces: Vec<[u32; 3]>,
}

impl From<&TriMesh> for MeshJson {
    fn from(mesh: &TriMesh) -> Self {
        Self {
            vertices: mesh.vertices.iter().map(|v| [v.x, v.y, v.z]).collect(),
            faces: mesh.faces.clone(),
        }
    }
}
