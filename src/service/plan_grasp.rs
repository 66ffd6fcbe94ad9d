//! Use case of `POST /v1/grasp`: a cloud's bytes in, a force-closure grasp out (the
//! experience table is not consulted yet: every answer is a search).

use crate::descriptor::DescriptorOptions;
use crate::grasp::{GraspOptions, HandKind};
use crate::io::CloudFormat;
use crate::planner::{AnalyzeOptions, Cancel, Plan, PlanOptions, plan};

use super::{Admission, Service, ServiceError, read_body};

/// What `POST /v1/grasp` asks for, validated; every default is the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspRequest {
    /// Default Barrett.
    pub hand: HandKind,
    /// Coulomb friction μ, finite and ≥ 0. Default 1.
    pub mu: f64,
    /// Triplets sampled at most, N ≥ 1. Default 400.
    pub samples: usize,
    /// Stop at the first grasp with eps_L1 ≥ this (≥ 0, may be +∞). Default 0.15.
    pub threshold: f64,
    /// Seed of the random reduction and of the sampler. Default 0.
    pub seed: u64,
    /// Store what was planned in the experience table. Default true.
    pub learn: bool,
    pub include_mesh: bool,
    pub include_parts: bool,
    pub include_descriptor: bool,
}

impl Default for GraspRequest {
    fn default() -> Self {
        Self {
            hand: HandKind::Barrett,
            mu: 1.0,
            samples: 400,
            threshold: 0.15,
            seed: 0,
            learn: true,
            include_mesh: false,
            include_parts: false,
            include_descriptor: false,
        }
    }
}

impl Service {
    /// Parses `body` as a cloud and plans a grasp on it (on the pool, within the deadline).
    pub async fn plan_grasp(
        &self,
        admission: Admission,
        body: bytes::Bytes,
        format: CloudFormat,
        request: &GraspRequest,
    ) -> Result<Plan, ServiceError> {
        let options = PlanOptions {
            analyze: AnalyzeOptions {
                seed: request.seed,
                descriptor: request.include_descriptor.then(DescriptorOptions::default),
                ..AnalyzeOptions::default()
            },
            grasp: GraspOptions {
                mu: request.mu,
                samples: request.samples,
                threshold: request.threshold,
                seed: request.seed,
                hand: request.hand,
            },
        };
        let job = move |cancel: &Cancel| -> Result<Plan, ServiceError> {
            let cloud = read_body(body, format)?;
            Ok(plan(&cloud, &options, cancel)?)
        };
        let planned = admission.run(job).await??;
        for (stage, ms) in planned.analysis.timings.stages() {
            self.metrics.record_stage(stage, *ms);
        }
        let stats = &planned.grasp.stats;
        self.metrics.record_search(
            stats.triplets as u64,
            stats.force_closure as u64,
            stats.collision_rejections as u64,
        );
        Ok(planned)
    }
}
