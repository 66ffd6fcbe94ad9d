//! The body of a `POST /v1/grasp` answer.

use serde::Serialize;

use super::Extras;
use crate::gripper::{MoveitGrasp, Solid, collision_solids, moveit_grasp};
use crate::planner::{Case, ObjectReport, SceneReport, Timings, grasp_json, grasps_json};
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
    /// `grasps[0]`; a scene's contacts each say whether they are `observed`.
    pub grasp: serde_json::Value,
    /// Up to `candidates` distinct grasps, `grasp` first.
    pub grasps: Vec<serde_json::Value>,
    /// How many candidates were asked for and found (fewer when the search had no more
    /// distinct force-closure grasps with a feasible hand).
    pub candidates: Candidates,
    /// The gripper planned for.
    pub gripper: String,
    /// With `include=moveit`: every candidate with a hand as `moveit_msgs/Grasp`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moveit: Option<Vec<MoveitGrasp>>,
    /// With `include=hand_solids`: each candidate's hand as the collision check's solids
    /// (`null` for a candidate without a hand), in the order of `grasps`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hand_solids: Option<Vec<Option<Vec<Solid>>>>,
    pub object: ObjectReport,
    pub timings_ms: Timings,
    /// The scene, when the cloud was one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scene: Option<SceneReport>,
    #[serde(flatten)]
    pub extras: Extras,
}

/// `candidates` of the answer.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Candidates {
    pub requested: usize,
    pub found: usize,
}

impl GraspResponse {
    /// Packs `planned` with the extras `request` asked for.
    pub fn new(planned: Planned, request: &GraspRequest) -> Self {
        let Planned {
            plan,
            experience_id,
            stored,
            gripper,
            scene,
            observed,
        } = planned;
        let moveit = request.include.moveit.then(|| {
            plan.grasp
                .grasps
                .iter()
                .enumerate()
                .filter_map(|(i, g)| moveit_grasp(g, i, &gripper, &request.frame_id))
                .collect()
        });
        let hand_solids = request.include.hand_solids.then(|| {
            (plan.grasp.grasps.iter())
                .map(|g| collision_solids(g, &gripper))
                .collect()
        });
        Self {
            candidates: Candidates {
                requested: request.candidates,
                found: plan.grasp.grasps.len(),
            },
            grasp: grasp_json(&plan.grasp.grasp, observed.as_deref()),
            grasps: grasps_json(&plan.grasp.grasps, observed.as_deref()),
            gripper: gripper.name.clone(),
            moveit,
            hand_solids,
            extras: Extras::new(&plan.analysis, request.include),
            case: plan.case,
            source: match plan.case {
                Case::Known => "experience",
                _ => "search",
            },
            experience_id,
            stored,
            object: plan.analysis.object,
            timings_ms: plan.analysis.timings,
            scene,
        }
    }
}
