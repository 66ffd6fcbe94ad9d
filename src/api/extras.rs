//! What `include` may add to an answer: the mesh, the parts, the descriptor.

use serde::Serialize;

use super::{MeshJson, PartMeasures};
use crate::geometry::Real;
use crate::planner::Analysis;
use crate::service::Include;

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
    /// What `include` asked for of `analysis`. An object that was not segmented (a known
    /// one) has every face in part 0 and no part measures.
    pub fn new(analysis: &Analysis, include: Include) -> Self {
        let segmentation = analysis.segmentation.as_ref();
        Self {
            mesh: include.mesh.then(|| MeshJson::from(&analysis.mesh)),
            part_measures: include.parts.then(|| {
                segmentation.map_or_else(Vec::new, |s| {
                    s.parts.iter().map(PartMeasures::from).collect()
                })
            }),
            part_of_face: include.parts.then(|| {
                segmentation.map_or_else(
                    || vec![0; analysis.mesh.faces.len()],
                    |s| s.part_of_face.clone(),
                )
            }),
            descriptor: include
                .descriptor
                .then(|| analysis.descriptor.as_ref().map(|d| d.values.clone()))
                .flatten(),
        }
    }
}
