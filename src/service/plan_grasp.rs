//! Use case of `POST /v1/grasp`: a cloud's bytes in, a force-closure grasp out.
//!
//! WAITING for `planner::plan_grasp` on main: the request is validated and admitted, its
//! body read and parsed as a cloud on the pool, then the answer is 501 until the planner
//! lands.

use crate::io::{CloudFormat, read_cloud};

use super::{Admission, Service, ServiceError};

/// Which hand to configure for the chosen triplet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Hand {
    /// The BarrettHand BH8 (paper IV-C, Algorithm 2) with a collision check. Default.
    #[default]
    Barrett,
    /// Contacts only.
    None,
}

/// What `POST /v1/grasp` asks for, validated; every default is the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspRequest {
    /// Default Barrett.
    pub hand: Hand,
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
            hand: Hand::Barrett,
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
    /// Plans a grasp on the cloud in `body` (on the pool, within the deadline).
    pub async fn plan_grasp(
        &self,
        admission: Admission,
        body: bytes::Bytes,
        format: CloudFormat,
        _request: GraspRequest,
    ) -> Result<serde_json::Value, ServiceError> {
        admission.run(move |_| read_cloud(&body, format)).await??;
        Err(ServiceError::NotImplemented("grasp planning"))
    }
}
