//! The body of a `POST /v1/analyze` answer: the `object` fields of the contract, the stage
//! timings, and what `include` asked for.

use serde::Serialize;

use super::MeshJson;
use crate::geometry::Real;
use crate::planner::{Analysis, ObjectReport, Timings};
use crate::service::AnalyzeRequest;

/// `AnalyzeResponse` of `openapi.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AnalyzeResponse {
    #[serde(flatten)]
    pub object: ObjectReport,
    pub timings_ms: Timings,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshJson>,
    /// The part of every face; all 0 while the object is one part.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part_of_face: Option<Vec<u32>>,
    /// The 49 Zernike norms.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub descriptor: Option<Vec<Real>>,
}

impl AnalyzeResponse {
    /// Packs `analysis` with the extras `request` asked for.
    pub fn new(analysis: Analysis, request: &AnalyzeRequest) -> Self {
        Self {
            mesh: request.include_mesh.then(|| MeshJson::from(&analysis.mesh)),
            part_of_face: request
                .include_parts
                .then(|| vec![0; analysis.mesh.faces.len()]),
            descriptor: analysis.descriptor.map(|d| d.values),
            object: analysis.object,
            timings_ms: analysis.timings,
        }
    }
}
