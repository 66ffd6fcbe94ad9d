//! What a grasp search may be asked to do, with the paper's defaults.

use serde::{Deserialize, Serialize};

use super::jaw_geometry::JawGeometry;
use super::refine_contacts::RefineOptions;
use super::robustness::RobustnessOptions;
use super::soft_contact::{ContactModel, DEFAULT_PAD_RADIUS};
use crate::geometry::Real;

/// Which hand to configure for the chosen triplet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HandKind {
    /// The BarrettHand BH8 (paper section IV-C, Algorithm 2) with a collision check.
    #[default]
    Barrett,
    /// Contacts only: no hand pose, no collision check.
    None,
    /// A parallel-jaw gripper on an antipodal pair (Algorithm 1's first two fingers), with
    /// the jaws of [`GraspOptions::jaw`].
    Parallel,
}

/// When the sampler stops (docs/method.md, *Grasp search*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StopRule {
    /// After all N samples: the best feasible triplets found are refined and the best
    /// refined grasp is the answer.
    #[default]
    Samples,
    /// The paper's rule (section IV-A): at the first feasible triplet whose eps_L1 reaches
    /// [`GraspOptions::threshold`], else after all N.
    Threshold,
}

/// Options of [`super::plan_grasp`]. Every field's default is the paper's value, except
/// [`Self::stop`] (issue 30).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GraspOptions {
    /// Coulomb friction coefficient μ. Default 1 (section V-E: rubber-coated fingers).
    pub mu: Real,
    /// Triplets sampled at most, N, shared among the parts. Default 400 (section IV-A).
    pub samples: usize,
    /// The quality a grasp is held to: where [`StopRule::Threshold`] stops, and what an
    /// adapted grasp from experience must reach (docs/method.md, *Experience*). Default 0.15
    /// (section V-E); +∞ never stops early.
    pub threshold: Real,
    /// When the sampler stops. Default [`StopRule::Samples`]: on round objects the paper's
    /// first triplet over the threshold is a T-shaped one just over it (docs/method.md,
    /// *Grasp search*).
    pub stop: StopRule,
    /// Seed of the sampler: equal requests and seeds give equal grasps. Default 0.
    pub seed: u64,
    /// Hand to configure. Default [`HandKind::Barrett`].
    pub hand: HandKind,
    /// The best force-closure triplets found that are refined on the surface and ranked by
    /// robustness before the answer is chosen (issue 30). Default 4; 0 answers the sampler's
    /// triplet as it is (the paper's search alone).
    pub polish: usize,
    /// How a triplet is refined. Default: see the type.
    pub refine: RefineOptions,
    /// The perturbations a grasp's robustness is measured under. Default 2 mm, 5°.
    pub robustness: RobustnessOptions,
    /// How fingers touch. Default [`ContactModel::Point`] (the paper's); parallel grippers
    /// are always scored as [`ContactModel::Soft`] (two point contacts never close).
    pub contact: ContactModel,
    /// Pad radius r of soft contacts, and how far apart two candidates' contacts must be to
    /// count as distinct, metres. Default 5 mm.
    pub pad_radius: Real,
    /// Distinct grasps to return, best first, 1 to [`MAX_CANDIDATES`]. Default 1.
    pub candidates: usize,
    /// The jaws of [`HandKind::Parallel`]. Default the Franka Hand's.
    pub jaw: JawGeometry,
    /// Standoff before the grasp, along the approach, metres. Default 0.10.
    pub pre_grasp_distance: Real,
}

/// Most candidates one search returns.
pub const MAX_CANDIDATES: usize = 50;

impl GraspOptions {
    /// The contact model the search scores with: soft for a parallel gripper.
    pub fn contact_model(&self) -> ContactModel {
        match self.hand {
            HandKind::Parallel => ContactModel::Soft,
            _ => self.contact,
        }
    }
}

impl Default for GraspOptions {
    fn default() -> Self {
        Self {
            mu: 1.0,
            samples: 400,
            threshold: 0.15,
            stop: StopRule::Samples,
            seed: 0,
            hand: HandKind::Barrett,
            polish: 4,
            refine: RefineOptions::default(),
            robustness: RobustnessOptions::default(),
            contact: ContactModel::Point,
            pad_radius: DEFAULT_PAD_RADIUS,
            candidates: 1,
            jaw: JawGeometry::default(),
            pre_grasp_distance: 0.10,
        }
    }
}
