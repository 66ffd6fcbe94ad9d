//! The body of a `POST /v1/analyze` answer: the `object` fields of the contract, the stage
//! timings, and what `include` asked for.

use serde::Serialize;

use super::{MeshJson, PartMeasures};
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

impl AnalyzeResponse {
    /// Packs `analysis` with the extras `request` asked for.
    pub fn new(analysis: Analysis, request: &AnalyzeRequest) -> Self {
        Self {
            mesh: request.include_mesh.then(|| MeshJson::from(&analysis.mesh)),
            part_measures: request.include_parts.then(|| {
                analysis
                    .segmentation
                    .parts
                    .iter()
                    .map(PartMeasures::from)
                    .collect()
            }),
            part_of_face: request
                .include_parts
                .then_some(analysis.segmentation.part_of_face),
            descriptor: analysis.descriptor.map(|d| d.values),
            object: analysis.object,
            timings_ms: analysis.timings,
        }
    }
}
