//! What `include` may add to an answer: the mesh, the parts, the descriptor.

use serde::Serialize;

use super::{MeshJson, PartMeasures};
use crate::geometry::Real;
use crate::planner::Analysis;

/// What `include` may add to an answer: `Extras` of `openapi.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Extras {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshJson>,
    /// The part of every face (all 0 for a simple object).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part_of_face: Option<Vec<u32>>,
    /// The parts, largest first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part_measures: Option<Vec<PartMeasures>>,
    /// The 49 Zernike norms.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub descriptor: Option<Vec<Real>>,
}

impl Extras {
    /// The mesh and parts of `analysis` when asked for, and its descriptor when computed.
    pub fn new(analysis: &Analysis, include_mesh: bool, include_parts: bool) -> Self {
        let segmentation = &analysis.segmentation;
        Self {
            mesh: include_mesh.then(|| MeshJson::from(&analysis.mesh)),
            part_measures: include_parts
                .then(|| segmentation.parts.iter().map(PartMeasures::from).collect()),
            part_of_face: include_parts.then(|| segmentation.part_of_face.clone()),
            descriptor: analysis.descriptor.as_ref().map(|d| d.values.clone()),
        }
    }
}
