//! Edge adjacency of the faces of a closed mesh (the graph the connectivity filter walks).

use std::collections::HashMap;

use crate::geometry::TriMesh;

/// For each face, the faces across its three edges (`u32::MAX` where an edge has no single
/// opposite face: a boundary or non-manifold edge).
#[derive(Debug, Clone)]
pub struct FaceAdjacency {
    /// `neighbours[f][k]`: the face across edge k of face f, edge k running from corner k to
    /// corner (k + 1) mod 3.
    pub neighbours: Vec<[u32; 3]>,
}

impl FaceAdjacency {
    /// The adjacency of `mesh`'s faces through shared, oppositely directed edges.
    pub fn new(mesh: &TriMesh) -> Self {
        let mut owner: HashMap<(u32, u32), u32> = HashMap::with_capacity(mesh.faces.len() * 3);
        for (f, t) in mesh.faces.iter().enumerate() {
            for k in 0..3 {
                owner.insert((t[k], t[(k + 1) % 3]), f as u32);
            }
        }
        let neighbours = mesh
            .faces
            .iter()
            .map(|t| {
                std::array::from_fn(|k| {
                    owner
                        .get(&(t[(k + 1) % 3], t[k]))
                        .copied()
                        .unwrap_or(u32::MAX)
                })
            })
            .collect();
        Self { neighbours }
    }
}
