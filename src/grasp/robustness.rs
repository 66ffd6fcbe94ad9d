//! How well a grasp's force closure survives the errors a real mesh and a real hand make
//! (issue 30; docs/method.md, *Robustness*): each contact moved in its tangent plane by
//! `displacement` and its normal turned by `normal_tilt`, in a fixed set of `trials`
//! patterns, and eps_L1 computed again.
//!
//! *Patterns.* In trial k of K = `trials`, contact i of n moves along the tangent direction
//! at angle a = 2π (k / K + i / n) (the basis of [`tangent_basis`]), and its normal tilts
//! toward the direction at a + π/2, so that the trials cover moves along and across the
//! tilt. The patterns are deterministic: the same grasp always gets the same robustness. A
//! finger that lands 2 mm off and a surface whose normal is 5° off are what a reconstructed
//! mesh and a position-controlled hand give.

use serde::{Deserialize, Serialize};

use super::contact::Contact;
use super::eps_l1::{Quality, tangent_basis};
use crate::geometry::Real;

/// eps_L1 below which a grasp is weak: eps is the wrench the grasp resists per unit of total
/// finger force, so below 0.05 the fingers must press with more than 20 times the object's
/// weight in all to hold it against gravity in every direction (docs/method.md,
/// *Robustness*). In the physics check of the dev scenes, 4 of 20 such answers held (seeds
/// 0–2, one view and two).
pub const WEAK_QUALITY: Real = 0.05;

/// The perturbations [`robustness`] applies; the defaults are issue 30's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobustnessOptions {
    /// How far each contact moves, metres. Default 2 mm.
    pub displacement: Real,
    /// How far each normal turns, radians. Default 5°.
    pub normal_tilt: Real,
    /// Perturbation patterns. Default 12.
    pub trials: usize,
}

impl Default for RobustnessOptions {
    fn default() -> Self {
        Self {
            displacement: 0.002,
            normal_tilt: 5f64.to_radians(),
            trials: 12,
        }
    }
}

/// The answer's `grasp.robustness`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Robustness {
    /// The smallest eps_L1 over the perturbed grasps (0 when one of them loses force closure).
    pub min_quality: Real,
    /// Whether every perturbed grasp keeps force closure.
    pub force_closure_kept: bool,
    /// The displacement applied to each contact, metres.
    pub displacement: Real,
    /// The turn applied to each normal, radians.
    pub normal_tilt: Real,
    /// Perturbation patterns tried.
    pub trials: usize,
}

/// The robustness of the grasp `contacts` (2 or 3) scored by `quality_of` (eps_L1 with the
/// search's centre of mass, ρ, μ and contact model) under the perturbations of `options`.
pub fn robustness(
    contacts: &[Contact],
    quality_of: &dyn Fn(&[Contact]) -> Quality,
    options: &RobustnessOptions,
) -> Robustness {
    let mut min_quality = Real::INFINITY;
    let mut kept = true;
    let n = contacts.len().max(1) as Real;
    let mut perturbed = contacts.to_vec();
    for k in 0..options.trials {
        for (i, (c, p)) in contacts.iter().zip(perturbed.iter_mut()).enumerate() {
            let (t1, t2) = tangent_basis(&c.normal);
            let a = std::f64::consts::TAU * (k as Real / options.trials as Real + i as Real / n);
            let along = a.cos() * t1 + a.sin() * t2;
            let b = a + std::f64::consts::FRAC_PI_2;
            let across = b.cos() * t1 + b.sin() * t2;
            let normal = c.normal * options.normal_tilt.cos() + across * options.normal_tilt.sin();
            *p = Contact::new(c.position + along * options.displacement, normal);
        }
        let q = quality_of(&perturbed);
        kept &= q.force_closure;
        min_quality = min_quality.min(q.eps);
    }
    Robustness {
        min_quality: if min_quality.is_finite() {
            min_quality
        } else {
            0.0
        },
        force_closure_kept: kept && options.trials > 0,
        displacement: options.displacement,
        normal_tilt: options.normal_tilt,
        trials: options.trials,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Point, Vector};
    use crate::grasp::score_contacts;

    fn on_ball(angle: Real) -> Contact {
        let n = Vector::new(angle.cos(), angle.sin(), 0.0);
        Contact::new(Point::from(n * 0.05), n)
    }

    #[test]
    fn an_equilateral_grasp_of_a_ball_keeps_its_closure() {
        let grasp = [0.0, 1.0, 2.0].map(|k: Real| on_ball(k * std::f64::consts::TAU / 3.0));
        let score = |c: &[Contact]| score_contacts(c, &Point::origin(), 0.05, 1.0).unwrap();
        let exact = score(&grasp);
        let r = robustness(&grasp, &score, &RobustnessOptions::default());
        assert!(r.force_closure_kept);
        assert!(r.min_quality > 0.5 * exact.eps && r.min_quality <= exact.eps * 1.2);
    }

    #[test]
    fn a_grasp_on_the_edge_of_closure_loses_it() {
        // Frictionless (μ = 0.05) contacts on a small ball: closure hangs on the exact normals.
        let grasp = [0.0, 1.0, 2.0].map(|k: Real| on_ball(k * std::f64::consts::TAU / 3.0));
        let score = |c: &[Contact]| score_contacts(c, &Point::origin(), 0.05, 0.05).unwrap();
        let exact = score(&grasp);
        let r = robustness(&grasp, &score, &RobustnessOptions::default());
        assert!(!r.force_closure_kept, "exact {exact:?}, perturbed {r:?}");
        assert_eq!(r.min_quality, 0.0);
    }
}
