//! The body of a `POST /v1/grasp` answer.

use serde::Serialize;

use super::Extras;
use crate::grasp::Grasp;
use crate::planner::{Case, ObjectReport, Plan, Timings};
use crate::service::GraspRequest;

/// `GraspResponse` of `openapi.yaml` (without the experience table: always a search).
#[derive(Debug, Clone, Serialize)]
pub struct GraspResponse {
    pub case: Case,
    pub source: &'static str,
    pub experience_id: Option<i64>,
    pub grasp: Grasp,
    pub object: ObjectReport,
    pub timings_ms: Timings,
    #[serde(flatten)]
    pub extras: Extras,
}

impl GraspResponse {
    /// Packs `plan` with the extras `request` asked for.
    pub fn new(plan: Plan, request: &GraspRequest) -> Self {
        Self {
            extras: Extras::new(&plan.analysis, request.include_mesh, request.include_parts),
            case: plan.case,
            source: "search",
            experience_id: None,
            grasp: plan.grasp.grasp,
            object: plan.analysis.object,
            timings_ms: plan.analysis.timings,
        }
    }
}
