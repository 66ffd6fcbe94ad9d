//! The body of a `POST /v1/grasp` answer.

use serde::Serialize;

use super::Extras;
use crate::grasp::Grasp;
use crate::planner::{Case, ObjectReport, Timings};
use crate::service::{GraspRequest, Planned};

/// `GraspResponse` of `openapi.yaml`.
#[derive(Debug, Clone, Serialize)]
pub struct GraspResponse {
    pub case: Case,
    /// `experience` for a known object, else `search`.
    pub source: &'static str,
    /// The entry the grasp was adapted from, or the entry this search is stored as.
    pub experience_id: Option<i64>,
    /// Whether this request added the entry `experience_id` to the table.
    pub stored: bool,
    pub grasp: Grasp,
    pub object: ObjectReport,
    pub timings_ms: Timings,
    #[serde(flatten)]
    pub extras: Extras,
}

impl GraspResponse {
    /// Packs `planned` with the extras `request` asked for.
    pub fn new(planned: Planned, request: &GraspRequest) -> Self {
        let Planned {
            plan,
            experience_id,
            stored,
        } = planned;
        Self {
            extras: Extras::new(&plan.analysis, request.include),
            case: plan.case,
            source: match plan.case {
                Case::Known => "experience",
                _ => "search",
            },
            experience_id,
            stored,
            grasp: plan.grasp.grasp,
            object: plan.analysis.object,
            timings_ms: plan.analysis.timings,
        }
    }
}
