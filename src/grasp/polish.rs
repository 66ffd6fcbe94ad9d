//! The last step of the search (issue 30): the best force-closure samples Algorithm 1 found
//! are climbed on the surface ([`refine_contacts`]) and ranked by how well their force
//! closure survives small errors ([`robustness`]), then by eps_L1.
//!
//! Why: the sampler's triplets are good starts, not good grasps. Its rays through the
//! middle of the object give T-shaped triplets on round objects (two opposite fingers, a
//! thumb at 90°), and stopping at the first triplet over the threshold takes one just over
//! it. A few hundred eps_L1 evaluations per triplet move it to the nearby optimum. A grasp
//! whose closure is lost when a contact moves 2 mm or a normal turns 5° drops on a real
//! robot, whatever its eps: such grasps come last.

use rayon::prelude::*;

use super::contact::Contact;
use super::contact_surface::ContactSurface;
use super::eps_l1::Quality;
use super::options::GraspOptions;
use super::refine_contacts::refine_contacts;
use super::robustness::{Robustness, robustness};
use crate::geometry::SurfaceRays;

/// A force-closure sample of the search (2 or 3 contacts), on part `part`.
#[derive(Debug, Clone)]
pub(super) struct Candidate {
    /// The sample it came from.
    pub sample: usize,
    pub part: usize,
    pub contacts: Vec<Contact>,
    pub quality: Quality,
}

/// A candidate after refinement, with its robustness.
#[derive(Debug, Clone)]
pub(super) struct Polished {
    pub sample: usize,
    pub part: usize,
    pub contacts: Vec<Contact>,
    pub quality: Quality,
    pub robustness: Robustness,
    /// The states the refinement climbed through, the start first, `contacts` last.
    pub path: Vec<(Vec<Contact>, Quality)>,
}

/// How many states of a climb, its end included, a hand that cannot take the end is tried
/// at (evenly spaced back to the start).
const RETREATS: usize = 6;

impl Polished {
    /// The end of the climb, then up to [`RETREATS`] − 1 earlier states evenly spaced back
    /// to its start (the start last): where the hand may go when it cannot take the end.
    pub fn retreats(&self) -> impl Iterator<Item = &(Vec<Contact>, Quality)> {
        let last = self.path.len().saturating_sub(1);
        let tries = RETREATS.min(self.path.len());
        let mut at: Vec<usize> = (0..tries)
            .map(|k| last - (k * last).div_ceil((tries - 1).max(1)))
            .collect();
        at.dedup();
        at.into_iter().map(|i| &self.path[i])
    }
}

/// Refines every candidate (in parallel) with `quality_of` the search's scoring, and ranks
/// them: force closure kept under the perturbations first, then eps_L1, then the order given.
pub(super) fn polish(
    candidates: &[Candidate],
    part_rays: &[SurfaceRays],
    surfaces: &[ContactSurface],
    quality_of: &(dyn Fn(&[Contact]) -> Quality + Sync),
    options: &GraspOptions,
) -> Vec<Polished> {
    let mut polished: Vec<(usize, Polished)> = candidates
        .par_iter()
        .enumerate()
        .map(|(order, c)| {
            let refined = refine_contacts(
                &c.contacts,
                c.quality,
                &part_rays[c.part],
                &surfaces[c.part],
                quality_of,
                &options.refine,
            );
            let robustness = robustness(&refined.contacts, quality_of, &options.robustness);
            (
                order,
                Polished {
                    sample: c.sample,
                    part: c.part,
                    contacts: refined.contacts,
                    quality: refined.quality,
                    robustness,
                    path: refined.path,
                },
            )
        })
        .collect();
    polished.sort_by(|(i, a), (j, b)| {
        b.robustness
            .force_closure_kept
            .cmp(&a.robustness.force_closure_kept)
            .then(b.quality.eps.total_cmp(&a.quality.eps))
            .then(i.cmp(j))
    });
    polished.into_iter().map(|(_, p)| p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Point, Vector};

    /// A polished candidate whose climb went through `states` states, state k of eps k.
    fn climbed(states: usize) -> Polished {
        let path: Vec<(Vec<Contact>, Quality)> = (0..states)
            .map(|k| {
                let contact = Contact::new(Point::new(k as f64, 0.0, 0.0), Vector::x());
                let quality = Quality {
                    eps: k as f64,
                    ..Quality::NONE
                };
                (vec![contact], quality)
            })
            .collect();
        let (contacts, quality) = path[states - 1].clone();
        Polished {
            sample: 0,
            part: 0,
            contacts,
            quality,
            robustness: Robustness {
                min_quality: 0.0,
                force_closure_kept: true,
                displacement: 0.002,
                normal_tilt: 0.0,
                trials: 0,
            },
            path,
        }
    }

    fn retreat_eps(p: &Polished) -> Vec<f64> {
        p.retreats().map(|(_, q)| q.eps).collect()
    }

    #[test]
    fn the_retreats_run_from_the_end_back_to_the_start_evenly() {
        assert_eq!(retreat_eps(&climbed(1)), [0.0]);
        assert_eq!(retreat_eps(&climbed(3)), [2.0, 1.0, 0.0]);
        assert_eq!(retreat_eps(&climbed(11)), [10.0, 8.0, 6.0, 4.0, 2.0, 0.0]);
        let long = retreat_eps(&climbed(40));
        assert_eq!(long.len(), RETREATS);
        assert_eq!((long[0], long[RETREATS - 1]), (39.0, 0.0));
    }
}
