//! The grasp search of paper section IV-A (docs/method.md, *Grasp search*): up to N triplets by
//! Algorithm 1, shared among the parts in proportion to their size, each scored by eps_L1;
//! by default all N are scored and the best with a feasible hand is taken; with
//! [`StopRule::Threshold`] (the paper's) the search stops at the first that reaches the
//! threshold (and whose hand is feasible), else takes the best.
//!
//! *Determinism.* Sample i draws from its own ChaCha8 stream (seed = the request's seed,
//! stream = i), so a sample's triplet does not depend on which thread runs it or on what ran
//! before. Samples are evaluated in parallel in fixed blocks of [`BLOCK`]; under the
//! threshold rule, after each block the lowest index that clears the threshold wins —
//! exactly what a sequential loop would pick — and statistics are counted up to it. The same
//! request and seed give the same grasp on any number of threads.
//!
//! *Hand.* With [`HandKind::Barrett`], Algorithm 2 and the collision check run only for
//! candidates that could be chosen: a candidate that collides is skipped (counted in
//! `collision_rejections`), so a colliding grasp is returned only when no force-closure
//! triplet of the search has a collision-free hand; it then says `collision_free: false`.
//! With [`HandKind::Parallel`] a sample is an antipodal pair (Algorithm 1's first two
//! fingers), scored with soft contacts, and its hand is the parallel-jaw configuration of
//! [`super::parallel_jaw`]. Whether a candidate's hand is feasible is asked in one place,
//! `feasible`.
//!
//! *Candidates.* With `candidates` K > 1 the answer is the same first grasp as with K = 1,
//! then every sample the threshold rule left is scored and the best others (force closure,
//! a feasible hand, by eps_L1) are added while they are distinct from those already taken
//! (see [`super::distinct_grasps`]), up to K.
//!
//! *Polish.* The chosen sample and the best other force-closure samples computed are refined
//! on the surface and ranked by robustness ([`super::polish`]) before the first is answered;
//! the sampler is unchanged.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::contact::Contact;
use super::contact_surface::ContactSurface;
use super::distinct_grasps::same_grasp;
use super::eps_l1::{Quality, score_unit_contacts_as};
use super::error::GraspError;
use super::grasp_plan::{Grasp, GraspPlan, HandConfig, SearchStats};
use super::hand_model::barrett_config;
use super::object_frame::ObjectFrame;
use super::options::{GraspOptions, HandKind, MAX_CANDIDATES, StopRule};
use super::parallel_jaw::{CLEARANCE, parallel_config};
use super::polish::{Candidate, polish};
use super::robustness::{WEAK_QUALITY, robustness};
use super::triplet_sampling::{sample_pair, sample_triplet};
use super::workspace::Workspace;
use crate::geometry::SurfaceRays;
use crate::geometry::{Real, TriMesh};

/// Samples evaluated in parallel between two threshold checks. Fixed (not the thread
/// count) so that the work done never changes the answer.
pub const BLOCK: usize = 16;

/// The contacts of one sample: a triplet (thumb first) or a pair.
#[derive(Debug, Clone, Copy)]
enum Fingers {
    Three([Contact; 3]),
    Two([Contact; 2]),
}

impl Fingers {
    /// Two or three contacts as fingers.
    fn from_slice(contacts: &[Contact]) -> Option<Self> {
        match *contacts {
            [a, b] => Some(Self::Two([a, b])),
            [a, b, c] => Some(Self::Three([a, b, c])),
            _ => None,
        }
    }

    fn as_slice(&self) -> &[Contact] {
        match self {
            Self::Three(c) => c,
            Self::Two(c) => c,
        }
    }
}

/// One scored sample.
#[derive(Debug, Clone, Copy)]
struct Sample {
    part: usize,
    contacts: Option<Fingers>,
    quality: Quality,
}

/// Plans a grasp on `parts` (the object itself, or the parts of its segmentation, each a
/// closed mesh) of `object`.
///
/// `cancel` is polled before every sample (from several threads): when it returns true the
/// search stops with [`GraspError::Cancelled`]. Pass `&|| false` to never cancel.
///
/// The answer is always the best the search found: `force_closure` is false only when no
/// sample had force closure. Errors: invalid options, an empty part, cancellation, or no
/// triplet at all.
pub fn plan_grasp(
    parts: &[&TriMesh],
    object: &ObjectFrame,
    options: &GraspOptions,
    cancel: &(dyn Fn() -> bool + Sync),
) -> Result<GraspPlan, GraspError> {
    plan_grasp_in(parts, object, options, &Workspace::default(), cancel)
}

/// [`plan_grasp`] in a scene's `workspace`: a candidate is feasible only when the workspace
/// admits it (see [`Workspace::admits`]); the search stops only at a feasible grasp whose
/// contacts the measurements all support ([`Workspace::unsupported`]), and otherwise takes the
/// best feasible force-closure grasp with the fewest contacts on completed surface.
pub fn plan_grasp_in(
    parts: &[&TriMesh],
    object: &ObjectFrame,
    options: &GraspOptions,
    workspace: &Workspace,
    cancel: &(dyn Fn() -> bool + Sync),
) -> Result<GraspPlan, GraspError> {
    if !(options.mu.is_finite() && options.mu >= 0.0) {
        return Err(GraspError::Friction { mu: options.mu });
    }
    if options.threshold.is_nan() {
        return Err(GraspError::Threshold {
            threshold: options.threshold,
        });
    }
    if options.samples == 0 {
        return Err(GraspError::NoSamples);
    }
    if !(1..=MAX_CANDIDATES).contains(&options.candidates) {
        return Err(GraspError::Candidates {
            given: options.candidates,
            max: MAX_CANDIDATES,
        });
    }
    let contact_model = options.contact_model();
    if !(options.pad_radius.is_finite() && options.pad_radius > 0.0) {
        return Err(GraspError::PadRadius {
            pad_radius: options.pad_radius,
        });
    }
    if options.hand == HandKind::Parallel {
        let jaw = &options.jaw;
        let sizes = [
            jaw.finger_width,
            jaw.finger_depth,
            jaw.finger_thickness,
            jaw.palm_depth,
            jaw.palm_half_extents[0],
            jaw.palm_half_extents[1],
            jaw.palm_half_extents[2],
        ];
        let standoff = options.pre_grasp_distance;
        let valid = jaw.opening_min >= 0.0
            && jaw.opening_min < jaw.opening_max
            && sizes.iter().all(|s| s.is_finite() && *s > 0.0)
            && standoff.is_finite()
            && standoff >= 0.0;
        if !valid {
            return Err(GraspError::Jaw(format!("{jaw:?}")));
        }
    }
    if !(object.rho.is_finite() && object.rho > 0.0) {
        return Err(GraspError::TorqueRadius { rho: object.rho });
    }
    if parts.is_empty() {
        return Err(GraspError::EmptyMesh);
    }
    let part_rays = parts
        .iter()
        .map(|p| SurfaceRays::new(p))
        .collect::<Result<Vec<_>, _>>()?;
    let object_rays = match (options.hand, parts) {
        (HandKind::None, _) => None,
        (_, [only]) if std::ptr::eq(*only, object.mesh) => None, // reuse part 0
        (_, _) => Some(SurfaceRays::new(object.mesh)?),
    };
    let collision_rays = object_rays.as_ref().unwrap_or(&part_rays[0]);
    let surfaces = ContactSurface::of_parts(parts, object.mesh);

    let areas: Vec<Real> = parts.iter().map(|p| p.surface_area()).collect();
    let samples_per_part = share(options.samples, &areas);
    let schedule = schedule(&samples_per_part);

    let score = |i: usize| -> Option<Sample> {
        if cancel() {
            return None;
        }
        let part = schedule[i];
        let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
        rng.set_stream(i as u64);
        let mut scratch = Vec::new();
        let (mesh, rays, surface) = (parts[part], &part_rays[part], &surfaces[part]);
        let contacts = match options.hand {
            HandKind::Parallel => {
                sample_pair(mesh, rays, surface, options.mu, &mut rng, &mut scratch)
                    .map(Fingers::Two)
            }
            _ => sample_triplet(mesh, rays, surface, options.mu, &mut rng, &mut scratch)
                .map(Fingers::Three),
        }
        .ok();
        let quality = contacts.map_or(Quality::NONE, |c| {
            score_unit_contacts_as(
                c.as_slice(),
                &object.center_of_mass,
                object.rho,
                options.mu,
                contact_model,
                options.pad_radius,
            )
        });
        Some(Sample {
            part,
            contacts,
            quality,
        })
    };

    // Hand configuration of a sample: (config, collision free), cached by sample index.
    let mut hands: Vec<Option<Option<HandConfig>>> = vec![None; options.samples];
    let mut stats = SearchStats {
        samples_planned: options.samples,
        samples_per_part,
        ..SearchStats::default()
    };
    let configure = |contacts: &Fingers, stats: &mut SearchStats| -> Option<HandConfig> {
        if options.hand == HandKind::None {
            return None;
        }
        stats.hand_checks += 1;
        let mut scratch = Vec::new();
        let config = match contacts {
            Fingers::Three(triplet) if options.hand == HandKind::Barrett => {
                barrett_config(triplet, collision_rays, &mut scratch)
            }
            Fingers::Two(pair) if options.hand == HandKind::Parallel => parallel_config(
                pair,
                &options.jaw,
                &object.center_of_mass,
                options.pre_grasp_distance,
                collision_rays,
                |frame| workspace.admits_jaws_at(frame),
                &mut scratch,
            ),
            _ => None,
        };
        if !config.is_some_and(|c| c.collision_free) {
            stats.collision_rejections += 1;
        }
        config
    };
    let mut hand_of =
        |i: usize, contacts: &Fingers, stats: &mut SearchStats| -> Option<HandConfig> {
            if options.hand == HandKind::None {
                return None;
            }
            if let Some(cached) = hands[i] {
                return cached;
            }
            let config = configure(contacts, stats);
            hands[i] = Some(config);
            config
        };
    // Every feasibility test is asked here: the hand clear of the object, and in a scene the
    // workspace (table, other objects).
    let feasible = |contacts: &Fingers, hand: &Option<HandConfig>| {
        (options.hand == HandKind::None || hand.is_some_and(|h| h.collision_free))
            && workspace.admits(contacts.as_slice(), hand.as_ref())
    };

    let mut samples: Vec<Sample> = Vec::with_capacity(options.samples);
    let run_block = |start: usize, samples: &mut Vec<Sample>| -> Result<(), GraspError> {
        let end = (start + BLOCK).min(options.samples);
        let block: Vec<Option<Sample>> = (start..end).into_par_iter().map(score).collect();
        for s in block {
            let Some(s) = s else {
                return Err(GraspError::Cancelled {
                    sampled: samples.len(),
                });
            };
            samples.push(s);
        }
        Ok(())
    };
    let mut chosen: Option<(usize, Option<HandConfig>)> = None;
    'blocks: for start in (0..options.samples).step_by(BLOCK) {
        run_block(start, &mut samples)?;
        if options.stop == StopRule::Samples {
            continue;
        }
        for (i, &s) in samples.iter().enumerate().skip(start) {
            if let (Some(contacts), true) = (
                s.contacts,
                s.quality.force_closure && s.quality.eps >= options.threshold,
            ) {
                let hand = hand_of(i, &contacts, &mut stats);
                if feasible(&contacts, &hand) && workspace.unsupported(contacts.as_slice()) == 0 {
                    chosen = Some((i, hand));
                    stats.reached_threshold = true;
                    break 'blocks;
                }
            }
        }
    }

    let mut used = chosen.map_or(options.samples, |(i, _)| i + 1);
    if chosen.is_none() {
        // Best force-closure sample with a feasible hand; else the best overall.
        let mut order: Vec<usize> = (0..used)
            .filter(|&i| samples[i].quality.force_closure)
            .collect();
        sort_best_first(&mut order, &samples);
        // In a scene, grasps on measured surface first: fewest contacts on completed surface,
        // then the least reach of the completion to place them, then the best eps (a stable
        // sort keeps the eps order within each).
        let mut preferred = order.clone();
        if !workspace.is_free() {
            preferred.sort_by_cached_key(|&i| {
                (samples[i].contacts).map_or((3, 0), |c| workspace.reliance(c.as_slice()))
            });
        }
        for &i in &preferred {
            let Some(contacts) = samples[i].contacts else {
                continue;
            };
            let hand = hand_of(i, &contacts, &mut stats);
            if feasible(&contacts, &hand) {
                chosen = Some((i, hand));
                break;
            }
        }
        if chosen.is_none() && options.hand == HandKind::Parallel {
            // Say why when no pair fits between the jaws at all.
            let widths = samples[..used].iter().filter_map(|s| match s.contacts {
                Some(Fingers::Two([a, b])) => Some((b.position - a.position).norm()),
                _ => None,
            });
            let (pairs, narrowest) =
                widths.fold((0, Real::INFINITY), |(n, m), w| (n + 1, m.min(w)));
            if pairs > 0 && narrowest + 2.0 * CLEARANCE > options.jaw.opening_max {
                return Err(GraspError::TooWide {
                    pairs,
                    narrowest_mm: narrowest * 1e3,
                    opening_mm: options.jaw.opening_max * 1e3,
                });
            }
        }
        if chosen.is_none() {
            let best = order
                .first()
                .copied()
                .or_else(|| (0..used).find(|&i| samples[i].contacts.is_some()));
            let Some(i) = best else {
                return Err(GraspError::NoTriplet { sampled: used });
            };
            let contacts = samples[i]
                .contacts
                .ok_or(GraspError::NoTriplet { sampled: used })?;
            chosen = Some((i, hand_of(i, &contacts, &mut stats)));
        }
    }
    let (index, hand) = chosen.ok_or(GraspError::NoTriplet { sampled: used })?;
    let s = samples[index];
    let contacts = s.contacts.ok_or(GraspError::NoTriplet { sampled: used })?;
    let quality_of = |contacts: &[Contact]| {
        score_unit_contacts_as(
            contacts,
            &object.center_of_mass,
            object.rho,
            options.mu,
            contact_model,
            options.pad_radius,
        )
    };
    let grasp_of = |fingers: &Fingers, quality: Quality, hand: Option<HandConfig>| {
        let mut grasp = Grasp::scored(
            fingers.as_slice().to_vec(),
            quality,
            object.center_of_mass.coords.into(),
            object.rho,
            hand,
            options,
        );
        grasp.robustness = Some(robustness(
            fingers.as_slice(),
            &quality_of,
            &options.robustness,
        ));
        grasp
    };
    let mut answer = (index, s.part, contacts, s.quality, hand);
    if options.polish > 0 && s.quality.force_closure {
        // The chosen sample and the best other force-closure ones the blocks computed,
        // refined and ranked by robustness (issue 30; docs/method.md, *Grasp search*); the
        // first whose hand is feasible is the answer, or a state on a climb the hand could
        // not follow to its end.
        let mut others: Vec<usize> = (0..samples.len())
            .filter(|&i| i != index && samples[i].quality.force_closure)
            .collect();
        sort_best_first(&mut others, &samples);
        if !workspace.is_free() {
            // In a scene, the samples relying least on the completion first (a stable sort).
            others.sort_by_cached_key(|&i| {
                (samples[i].contacts).map_or((3, 0), |c| workspace.reliance(c.as_slice()))
            });
        }
        // In a scene, also the best samples with one contact more on completed surface than
        // the chosen one, in case no grasp at its count keeps its closure under the
        // perturbations (outside a scene every count is 0, and there are none).
        let floor = workspace.unsupported(contacts.as_slice());
        let ceiling = floor + 1;
        let mut wider: Vec<usize> = (others.iter().copied())
            .filter(|&i| {
                (samples[i].contacts)
                    .is_some_and(|c| workspace.unsupported(c.as_slice()) == ceiling)
            })
            .collect();
        wider.truncate(options.polish);
        others.truncate(options.polish - 1);
        others.retain(|i| !wider.contains(i));
        let candidates: Vec<Candidate> = std::iter::once(index)
            .chain(others)
            .chain(wider)
            .filter_map(|i| {
                Some(Candidate {
                    sample: i,
                    part: samples[i].part,
                    contacts: samples[i].contacts?.as_slice().to_vec(),
                    quality: samples[i].quality,
                })
            })
            .collect();
        let mut polished = polish(&candidates, &part_rays, &surfaces, &quality_of, options);
        if !workspace.is_free() {
            // In a scene, grasps whose closure survives the perturbations first, then those
            // that are not weak, then those relying least on the completion (a stable sort
            // keeps the ranking), and none that refinement moved onto more completed surface
            // than allowed.
            polished.sort_by_cached_key(|p| {
                (
                    !p.robustness.force_closure_kept,
                    p.quality.eps < WEAK_QUALITY,
                    workspace.reliance(&p.contacts),
                )
            });
            polished.retain(|p| workspace.unsupported(&p.contacts) <= ceiling);
        }
        // Each candidate in rank order: the end of its climb if the hand takes it, else the
        // latest earlier state the hand takes. The first end taken stops the walk; the best
        // state taken (closure kept under the perturbations, then not weak, then the least
        // reliance on the completion, then eps) is the answer.
        let mut best = None;
        for p in polished {
            let reached = p
                .retreats()
                .enumerate()
                .find_map(|(k, (contacts, quality))| {
                    let fingers = Fingers::from_slice(contacts)?;
                    let hand = configure(&fingers, &mut stats);
                    let admitted = workspace.unsupported(contacts) <= ceiling;
                    (admitted && feasible(&fingers, &hand)).then_some((k, fingers, *quality, hand))
                });
            let Some((k, fingers, quality, hand)) = reached else {
                continue;
            };
            let kept = match k {
                0 => p.robustness.force_closure_kept,
                _ => {
                    robustness(fingers.as_slice(), &quality_of, &options.robustness)
                        .force_closure_kept
                }
            };
            let rank = (
                kept,
                quality.eps >= WEAK_QUALITY,
                std::cmp::Reverse(workspace.reliance(fingers.as_slice())),
                quality.eps,
            );
            if best.as_ref().is_none_or(|(r, _)| rank > *r) {
                best = Some((rank, (p.sample, p.part, fingers, quality, hand)));
            }
            if k == 0 {
                break;
            }
        }
        if let Some((_, taken)) = best {
            answer = taken;
        }
    }
    let first = grasp_of(&answer.2, answer.3, answer.4);
    let mut grasps = vec![first.clone()];
    if options.candidates > 1 {
        // Score the samples the threshold stop skipped, then take the best distinct others.
        let done = samples.len();
        for start in (done..options.samples).step_by(BLOCK) {
            run_block(start, &mut samples)?;
        }
        used = samples.len();
        let mut order: Vec<usize> = (0..used)
            .filter(|&i| i != index && samples[i].quality.force_closure)
            .collect();
        sort_best_first(&mut order, &samples);
        for i in order {
            if grasps.len() == options.candidates {
                break;
            }
            let Some(fingers) = samples[i].contacts else {
                continue;
            };
            let repeats = grasps
                .iter()
                .any(|g| same_grasp(&g.contacts, fingers.as_slice(), options.pad_radius));
            if repeats {
                continue;
            }
            let hand = hand_of(i, &fingers, &mut stats);
            if feasible(&fingers, &hand) {
                grasps.push(grasp_of(&fingers, samples[i].quality, hand));
            }
        }
    }

    stats.samples_used = used;
    stats.triplets = samples[..used]
        .iter()
        .filter(|s| s.contacts.is_some())
        .count();
    stats.force_closure = samples[..used]
        .iter()
        .filter(|s| s.quality.force_closure)
        .count();
    stats.chosen_sample = index;
    stats.chosen_part = s.part;
    stats.answered_sample = answer.0;
    stats.answered_part = answer.1;
    Ok(GraspPlan {
        grasp: first,
        grasps,
        stats,
    })
}

/// Sample indices by decreasing eps_L1, ties by index (the order a sequential search would
/// meet them in).
fn sort_best_first(indices: &mut [usize], samples: &[Sample]) {
    indices.sort_by(|&a, &b| {
        samples[b]
            .quality
            .eps
            .total_cmp(&samples[a].quality.eps)
            .then(a.cmp(&b))
    });
}

/// N shared among parts in proportion to `sizes` (largest remainder; every part with a
/// positive size gets at least one sample when N allows).
fn share(n: usize, sizes: &[Real]) -> Vec<usize> {
    let total: Real = sizes.iter().map(|s| s.max(0.0)).sum();
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        let mut out = vec![0; sizes.len()];
        out[0] = n;
        return out;
    }
    let exact: Vec<Real> = sizes
        .iter()
        .map(|s| n as Real * s.max(0.0) / total)
        .collect();
    let mut out: Vec<usize> = exact.iter().map(|e| e.floor() as usize).collect();
    let mut rest = n - out.iter().sum::<usize>();
    let mut order: Vec<usize> = (0..sizes.len()).collect();
    order.sort_by(|&a, &b| {
        (exact[b] - exact[b].floor())
            .total_cmp(&(exact[a] - exact[a].floor()))
            .then(a.cmp(&b))
    });
    for &i in order.iter().cycle().take(sizes.len() * 2) {
        if rest == 0 {
            break;
        }
        if out[i] == 0 || exact[i] - exact[i].floor() > 0.0 {
            out[i] += 1;
            rest -= 1;
        }
    }
    out[0] += rest;
    out
}

/// The part each sample index goes to: parts interleaved evenly (part p's k-th sample at
/// position (k + ½) N / n_p), so that stopping early does not favour the first part.
fn schedule(per_part: &[usize]) -> Vec<usize> {
    let n: usize = per_part.iter().sum();
    let mut slots: Vec<(Real, usize)> = Vec::with_capacity(n);
    for (p, &count) in per_part.iter().enumerate() {
        for k in 0..count {
            slots.push(((k as Real + 0.5) * n as Real / count as Real, p));
        }
    }
    slots.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    slots.into_iter().map(|(_, p)| p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_shared_in_proportion_and_sum_to_n() {
        assert_eq!(share(400, &[1.0]), vec![400]);
        let s = share(400, &[3.0, 1.0]);
        assert_eq!(s, vec![300, 100]);
        let s = share(10, &[1.0, 1.0, 1.0]);
        assert_eq!(s.iter().sum::<usize>(), 10);
        assert!(s.iter().all(|&k| k >= 3));
    }

    #[test]
    fn the_schedule_interleaves_parts() {
        let s = schedule(&[3, 1]);
        assert_eq!(s.len(), 4);
        assert_eq!(s.iter().filter(|&&p| p == 1).count(), 1);
        assert_ne!(s[3], 1, "the small part is not left to the end");
    }
}
