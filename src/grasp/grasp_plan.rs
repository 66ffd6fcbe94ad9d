//! What a grasp search answers: the `grasp` object of the HTTP contract (openapi.yaml) and the
//! search statistics the service reports as metrics.

use serde::{Deserialize, Serialize};

use nalgebra::{Quaternion, UnitQuaternion};

use super::contact::Contact;
use super::eps_l1::Quality;
use super::options::{GraspOptions, HandKind};
use super::robustness::{Robustness, WEAK_QUALITY};
use super::soft_contact::ContactModel;
use crate::geometry::{Real, Vector};

/// The hand configuration of the HTTP contract's `grasp.hand`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandConfig {
    /// [`HandKind::Barrett`] or [`HandKind::Parallel`].
    pub kind: HandKind,
    /// Centre of the palm surface, metres, cloud frame.
    pub position: [Real; 3],
    /// Palm frame as a unit quaternion `[w, x, y, z]`: z = approach towards the object;
    /// Barrett: x = towards the thumb; parallel: y = the closing direction (finger 1 to
    /// finger 2).
    pub orientation: [Real; 4],
    /// Spread Θ, radians (Barrett only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<Real>,
    /// Extension e, metres (Barrett only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extension: Option<Real>,
    /// No solid of the hand model intersects the object.
    pub collision_free: bool,
}

impl HandConfig {
    /// The palm frame's z axis: the unit direction the hand moves along to reach the grasp.
    pub fn approach(&self) -> Vector {
        let [w, x, y, z] = self.orientation;
        UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)) * Vector::z()
    }
}

/// The HTTP contract's `grasp` object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Grasp {
    /// Three contacts, finger 0 = thumb (three-finger hands), or two (parallel: finger 1,
    /// finger 2 along the closing direction); outward normals.
    pub contacts: Vec<Contact>,
    /// eps_L1 (0 without force closure).
    pub quality: Real,
    pub force_closure: bool,
    /// The centre of mass c used for torques, metres.
    pub center_of_mass: [Real; 3],
    /// ρ, the torque radius, metres.
    pub torque_radius: Real,
    /// `null` when the request asked for `hand=none`, or when the triplet is collinear (it
    /// then has no force closure either), or a pair is wider than the jaws open.
    pub hand: Option<HandConfig>,
    /// Unit vector the hand moves along to reach the grasp (the palm's z); `null` without a
    /// hand.
    #[serde(default)]
    pub approach: Option<[Real; 3]>,
    /// Standoff along `approach` before closing, metres; `null` without a hand.
    #[serde(default)]
    pub pre_grasp_distance: Option<Real>,
    /// Distance between the two contacts, metres (parallel grippers).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<Real>,
    /// How `quality` models the fingers: `point` or `soft`.
    #[serde(default)]
    pub contact_model: ContactModel,
    /// Pad radius r of the soft-contact model, metres (also the distance within which two
    /// candidates' contacts count as the same).
    #[serde(default)]
    pub pad_radius: Real,
    /// How well the force closure survives contacts moved by 2 mm and normals turned by 5°
    /// (docs/method.md, *Robustness*); `null` only where no search or adaptation scored it.
    #[serde(default)]
    pub robustness: Option<Robustness>,
}

impl Grasp {
    /// What may make this grasp fail, for the answer's `grasp.warnings`: force closure lost
    /// under the robustness perturbations ("may slip"), and a weak grasp (eps_L1 under
    /// [`WEAK_QUALITY`], with the total finger force it needs in multiples of the object's
    /// weight; docs/method.md, *Robustness*).
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = Vec::new();
        if let Some(r) = self
            .robustness
            .filter(|r| r.trials > 0 && !r.force_closure_kept)
        {
            warnings.push(format!(
                "the grasp loses force closure when a contact moves {:.0} mm or its normal \
                 turns {:.0}°: it may slip",
                1e3 * r.displacement,
                r.normal_tilt.to_degrees()
            ));
        }
        if self.force_closure && self.quality < WEAK_QUALITY {
            warnings.push(format!(
                "the grasp is weak (eps_L1 {:.3}): to hold the object against its weight in \
                 every direction the fingers must press with {:.0} times that weight in all",
                self.quality,
                1.0 / self.quality
            ));
        }
        warnings
    }

    /// The answer for `contacts` scored `quality` with `hand` under `options`: the approach
    /// and standoff from the hand, the width of a pair, the contact model used.
    pub fn scored(
        contacts: Vec<Contact>,
        quality: Quality,
        center_of_mass: [Real; 3],
        torque_radius: Real,
        hand: Option<HandConfig>,
        options: &GraspOptions,
    ) -> Self {
        let width = match contacts.as_slice() {
            [a, b] => Some((b.position - a.position).norm()),
            _ => None,
        };
        Self {
            quality: quality.eps,
            force_closure: quality.force_closure,
            center_of_mass,
            torque_radius,
            approach: hand.map(|h| h.approach().into()),
            pre_grasp_distance: hand.map(|_| options.pre_grasp_distance),
            width,
            contact_model: options.contact_model(),
            pad_radius: options.pad_radius,
            hand,
            contacts,
            robustness: None,
        }
    }
}

/// Counts of one search, for metrics and the per-object report.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SearchStats {
    /// N asked for.
    pub samples_planned: usize,
    /// Samples that count: up to and including the one chosen when the search stopped at the
    /// threshold, else all N. (In parallel a few more may have been computed and dropped.)
    pub samples_used: usize,
    /// Of those, samples that formed three contacts.
    pub triplets: usize,
    /// Of those, triplets with force closure.
    pub force_closure: usize,
    /// Hand configurations rejected for collision before the answer was chosen.
    pub collision_rejections: usize,
    /// Hand configurations computed.
    pub hand_checks: usize,
    /// Index (0-based) of the chosen sample.
    pub chosen_sample: usize,
    /// Part the chosen triplet lies on (index into the `parts` given).
    pub chosen_part: usize,
    /// The sample whose triplet, refined, is the answer: the chosen one, or another of the
    /// best that refined to a more robust or better grasp (see `GraspOptions::polish`).
    pub answered_sample: usize,
    /// Part the answered triplet lies on.
    pub answered_part: usize,
    /// Whether the search stopped at a grasp reaching the threshold.
    pub reached_threshold: bool,
    /// Samples given to each part (in proportion to its surface area).
    pub samples_per_part: Vec<usize>,
}

impl SearchStats {
    /// Force-closure triplets per sample used (the paper: 75–80 % of 400, section V-E).
    pub fn force_closure_rate(&self) -> Real {
        if self.samples_used == 0 {
            0.0
        } else {
            self.force_closure as Real / self.samples_used as Real
        }
    }
}

/// A planned grasp and how it was found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GraspPlan {
    /// The answer: `grasps[0]`.
    pub grasp: Grasp,
    /// Up to [`GraspOptions::candidates`] distinct grasps: `grasp` first, then the others
    /// by eps_L1, best first.
    pub grasps: Vec<Grasp>,
    pub stats: SearchStats,
}
