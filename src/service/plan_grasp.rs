//! Use case of `POST /v1/grasp`: a cloud's bytes in, a force-closure grasp out. The object is
//! looked up in the experience table first (a known object gets a stored grasp, adapted);
//! otherwise it is searched, and what was found is stored when the request lets it learn.

use std::sync::Arc;

use crate::experience::Inserted;
use crate::grasp::{ContactModel, GraspOptions, HandKind, StopRule};
use crate::gripper::{GripperDescription, choose_gripper, with_gripper};
use crate::io::CloudFormat;
use crate::planner::Plan;
use crate::planner::{
    AnalyzeOptions, Cancel, PlanOptions, ScenePlan, SceneReport, experience_of,
    plan_views_with_experience,
};
use crate::scene::{SceneInput, SceneOptions};

use super::{Admission, Include, SceneQuery, Service, ServiceError, read_views_body};

/// What `POST /v1/grasp` asks for, validated; every default is the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspRequest {
    /// `hand=`; when not given, the gripper's kind (Barrett without a gripper either).
    pub hand: Option<HandKind>,
    /// `gripper=`, a name of the server's gripper table; default by the hand (`barrett_bh8`,
    /// or `franka_hand` for `hand=parallel`).
    pub gripper: Option<String>,
    /// `contact=point|soft` for three-finger grasps (parallel ones are always soft).
    /// Default point.
    pub contact: ContactModel,
    /// Distinct grasps to answer with, 1 to 50. Default 1.
    pub candidates: usize,
    /// The frame named in the MoveIt shape's headers. Default `object`.
    pub frame_id: String,
    /// Coulomb friction μ, finite and ≥ 0. Default 1.
    pub mu: f64,
    /// Triplets sampled at most, N ≥ 1. Default 400.
    pub samples: usize,
    /// The quality a grasp is held to (≥ 0, may be +∞): where the threshold rule stops, and
    /// what an adapted grasp must reach. Default 0.15.
    pub threshold: f64,
    /// When the search stops. Default after all samples.
    pub stop: StopRule,
    /// Seed of the random reduction and of the sampler. Default 0.
    pub seed: u64,
    /// Store what a search found in the experience table. Default true.
    pub learn: bool,
    /// The `X-Robot-Id` of the request, stored with a new entry.
    pub robot_id: Option<String>,
    /// What the answer adds.
    pub include: Include,
    /// Viewpoint, support plane and target of a scene.
    pub scene: SceneQuery,
}

impl Default for GraspRequest {
    fn default() -> Self {
        Self {
            hand: None,
            gripper: None,
            contact: ContactModel::Point,
            candidates: 1,
            frame_id: "object".into(),
            mu: 1.0,
            samples: 400,
            threshold: 0.15,
            stop: StopRule::Samples,
            seed: 0,
            learn: true,
            robot_id: None,
            include: Include::default(),
            scene: SceneQuery::default(),
        }
    }
}

/// A plan and what the experience table made of it.
#[derive(Debug, Clone)]
pub struct Planned {
    pub plan: Plan,
    /// The entry a known object's grasp came from, or the one this search stored (or found
    /// already there with the same content).
    pub experience_id: Option<i64>,
    /// Whether this request added an entry to the table.
    pub stored: bool,
    /// The gripper planned for.
    pub gripper: Arc<GripperDescription>,
    /// The scene, when the cloud was one.
    pub scene: Option<SceneReport>,
    /// Per contact: on observed surface (a scene's grasp only).
    pub observed: Option<Vec<bool>>,
}

impl Service {
    /// Parses `body` as a cloud and plans a grasp on it (on the pool, within the deadline),
    /// then stores a searched grasp when `request.learn`.
    pub async fn plan_grasp(
        &self,
        admission: Admission,
        body: bytes::Bytes,
        format: CloudFormat,
        request: &GraspRequest,
    ) -> Result<Planned, ServiceError> {
        let (hand, gripper) =
            choose_gripper(request.hand, request.gripper.as_deref(), &self.grippers)?;
        let grasp = GraspOptions {
            mu: request.mu,
            samples: request.samples,
            threshold: request.threshold,
            stop: request.stop,
            seed: request.seed,
            contact: request.contact,
            candidates: request.candidates,
            ..GraspOptions::default()
        };
        let options = PlanOptions {
            analyze: AnalyzeOptions {
                seed: request.seed,
                ..AnalyzeOptions::default()
            },
            grasp: with_gripper(grasp, hand, &gripper),
        };
        let memory = self.experience.index().clone();
        let recall = self.recall;
        let scene = request.scene;
        let scene_options = SceneOptions {
            seed: request.seed,
            ..SceneOptions::default()
        };
        let job = move |cancel: &Cancel| -> Result<ScenePlan, ServiceError> {
            let views = read_views_body(body, format, &scene)?;
            let input = SceneInput {
                views: &views,
                plane: scene.plane,
                target: scene.target,
            };
            Ok(plan_views_with_experience(
                &input,
                &options,
                &scene_options,
                &memory,
                &recall,
                cancel,
            )?)
        };
        let ScenePlan {
            plan,
            scene,
            observed,
        } = admission.run(job).await??;
        for (stage, ms) in plan.analysis.timings.stages() {
            self.metrics.record_stage(stage, *ms);
        }
        self.metrics.record_lookup(plan.recalled.is_some());
        if let Some(recalled) = plan.recalled {
            return Ok(Planned {
                plan,
                experience_id: Some(recalled.id),
                stored: false,
                gripper,
                scene,
                observed,
            });
        }
        let stats = &plan.grasp.stats;
        self.metrics.record_search(
            stats.triplets as u64,
            stats.force_closure as u64,
            stats.collision_rejections as u64,
        );
        // A scene's grasp rests on the table and on completed surface: it is not stored.
        let entry = (request.learn && scene.is_none())
            .then(|| experience_of(&plan, request.mu))
            .flatten();
        let Some(entry) = entry else {
            return Ok(Planned {
                plan,
                experience_id: None,
                stored: false,
                gripper,
                scene,
                observed,
            });
        };
        let Inserted { id, created } = self
            .experience
            .insert(entry, request.robot_id.clone())
            .await?;
        if created {
            self.metrics.record_stored();
        }
        Ok(Planned {
            plan,
            experience_id: Some(id),
            stored: created,
            gripper,
            scene,
            observed,
        })
    }
}
