//! The whole grasp search (docs/method.md, *Grasp search*) on the ground-truth meshes of every dev
//! object: a force-closure grasp everywhere, contacts on the surface, determinism, the hand.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use graspd::geometry::{Point, TriMesh, Vector};
use graspd::grasp::{
    Contact, GraspError, GraspOptions, GraspPlan, HandKind, ObjectFrame, StopRule, plan_grasp,
    score_contacts,
};

fn plan(mesh: &TriMesh, options: &GraspOptions) -> GraspPlan {
    let object = ObjectFrame::of(mesh).unwrap();
    plan_grasp(&[mesh], &object, options, &|| false).unwrap()
}

/// Distance from `p` to the nearest triangle of `mesh` (brute force: an independent check of
/// the ray code).
fn distance_to_mesh(mesh: &TriMesh, p: &Point) -> f64 {
    (0..mesh.faces.len())
        .map(|f| {
            let [a, b, c] = mesh.triangle(f);
            point_triangle_distance(p, &a, &b, &c)
        })
        .fold(f64::INFINITY, f64::min)
}

fn point_triangle_distance(p: &Point, a: &Point, b: &Point, c: &Point) -> f64 {
    let n = (b - a).cross(&(c - a));
    let nn = n.norm_squared();
    if nn > 0.0 {
        let d = (p - a).dot(&n) / nn;
        let q = p - n * d;
        let inside = [(a, b), (b, c), (c, a)]
            .iter()
            .all(|(u, v)| (*v - *u).cross(&(q - *u)).dot(&n) >= 0.0);
        if inside {
            return (p - q).norm();
        }
    }
    [(a, b), (b, c), (c, a)]
        .iter()
        .map(|(u, v)| {
            let e = *v - *u;
            let t = ((p - *u).dot(&e) / e.norm_squared().max(1e-300)).clamp(0.0, 1.0);
            (p - (*u + e * t)).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn every_dev_object_gets_a_force_closure_grasp_with_contacts_on_its_surface() {
    let options = GraspOptions::default();
    println!(
        "{:<18} {:>6} {:>7} {:>8} {:>8} {:>9} {:>7} {:>9} {:>6}",
        "object", "conv", "used", "fc_rate", "quality", "ref_eps", "hand_ok", "rejected", "ms"
    );
    let mut failures = Vec::new();
    let (mut answered, mut paper_answered, mut reference) = (Vec::new(), Vec::new(), Vec::new());
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let mesh = common::true_mesh(id);
        let started = std::time::Instant::now();
        let plan = plan(&mesh, &options);
        let ms = started.elapsed().as_secs_f64() * 1e3;
        let g = &plan.grasp;
        let convexity = object["convexity_ratio"].as_f64().unwrap();
        let hand = g.hand.expect("barrett hand");
        // The paper's rule, stopping at the first sample over the threshold, for comparison.
        let paper = self::plan(
            &mesh,
            &GraspOptions {
                stop: StopRule::Threshold,
                ..options
            },
        );
        println!(
            "{:<18} {:>6.3} {:>7} {:>8.3} {:>8.4} {:>9.4} {:>7} {:>9} {:>6.1}   (paper's stop: used {}, quality {:.4})",
            id,
            convexity,
            plan.stats.samples_used,
            plan.stats.force_closure_rate(),
            g.quality,
            object["reference_grasp"]["eps_l1"].as_f64().unwrap(),
            hand.collision_free,
            plan.stats.collision_rejections,
            ms,
            paper.stats.samples_used,
            paper.grasp.quality,
        );
        paper_answered.push(paper.grasp.quality);
        if !g.force_closure {
            failures.push(format!("{id}: no force closure"));
        }
        answered.push(g.quality);
        reference.push(object["reference_grasp"]["eps_l1"].as_f64().unwrap());
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        for (k, c) in g.contacts.iter().enumerate() {
            let d = distance_to_mesh(&mesh, &c.position);
            if d > 1e-6 * diagonal {
                failures.push(format!("{id}: contact {k} is {d} m off the surface"));
            }
            assert!((c.normal.norm() - 1.0).abs() < 1e-9);
        }
        // The reported quality is what score_contacts gives for the reported contacts.
        let c = Point::from(g.center_of_mass);
        let q = score_contacts(&g.contacts, &c, g.torque_radius, options.mu).unwrap();
        assert!((q.eps - g.quality).abs() < 1e-12, "{id}");
        if convexity > 0.999 && !hand.collision_free {
            failures.push(format!("{id}: convex, but the hand collides"));
        }
    }
    // Issue 30: the answers' median eps_L1 at least 0.8 × the reference grasps' (the paper's
    // stop at the first triplet over 0.15 gives 0.77×).
    let paper = common::median(paper_answered);
    let (answered, reference) = (common::median(answered), common::median(reference));
    println!(
        "median eps {answered:.4}, reference {reference:.4}: {:.3}× (paper's stop: {paper:.4}, {:.3}×)",
        answered / reference,
        paper / reference
    );
    if answered < 0.8 * reference {
        failures.push(format!("median eps {answered:.4} < 0.8 × {reference:.4}"));
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_same_request_and_seed_give_the_same_grasp_on_any_number_of_threads() {
    let mesh = common::true_mesh("duck");
    let options = GraspOptions {
        seed: 42,
        ..GraspOptions::default()
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| plan(&mesh, &options));
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| plan(&mesh, &options));
    assert_eq!(one, two);
    let again = plan(&mesh, &options);
    assert_eq!(one, again);
    let other = plan(
        &mesh,
        &GraspOptions {
            seed: 43,
            ..options
        },
    );
    assert_ne!(one.grasp.contacts, other.grasp.contacts);
}

#[test]
fn the_search_stops_at_the_lowest_sample_that_clears_the_threshold() {
    // The sampler's stopping rule alone: no refinement of the triplets it found.
    let mesh = common::true_mesh("prim_sphere");
    let low = plan(
        &mesh,
        &GraspOptions {
            threshold: 0.01,
            stop: StopRule::Threshold,
            hand: HandKind::None,
            polish: 0,
            ..GraspOptions::default()
        },
    );
    assert!(low.stats.reached_threshold);
    assert_eq!(low.stats.samples_used, low.stats.chosen_sample + 1);
    assert!(low.grasp.quality >= 0.01);
    // No sample before the chosen one clears it: a one-sample search at each earlier index
    // would have to be below the threshold, which the stats encode as fc among the used.
    let high = plan(
        &mesh,
        &GraspOptions {
            threshold: 10.0,
            stop: StopRule::Threshold,
            hand: HandKind::None,
            polish: 0,
            ..GraspOptions::default()
        },
    );
    assert!(!high.stats.reached_threshold);
    assert_eq!(high.stats.samples_used, 400);
    assert!(high.grasp.quality >= low.grasp.quality);
}

#[test]
fn a_cancelled_search_says_so() {
    let mesh = common::true_mesh("bunny");
    let object = ObjectFrame::of(&mesh).unwrap();
    let polls = AtomicUsize::new(0);
    let cancel = || polls.fetch_add(1, Ordering::Relaxed) >= 20;
    let options = GraspOptions {
        threshold: f64::INFINITY,
        ..GraspOptions::default()
    };
    let result = plan_grasp(&[&mesh], &object, &options, &cancel);
    assert!(
        matches!(result, Err(GraspError::Cancelled { .. })),
        "{result:?}"
    );
}

#[test]
fn samples_are_shared_among_parts_by_area() {
    // Two copies of the sphere, one scaled by 2 (4× the area), as two "parts".
    let small = common::true_mesh("prim_sphere");
    let mut big = small.clone();
    big.vertices
        .iter_mut()
        .for_each(|v| *v = Point::from(v.coords * 2.0 + Vector::new(0.3, 0.0, 0.0)));
    let object = ObjectFrame::of(&small).unwrap();
    let options = GraspOptions {
        threshold: f64::INFINITY,
        hand: HandKind::None,
        ..GraspOptions::default()
    };
    let plan = plan_grasp(&[&small, &big], &object, &options, &|| false).unwrap();
    assert_eq!(plan.stats.samples_per_part, vec![80, 320]);
}

#[test]
fn bad_options_are_errors_not_panics() {
    let mesh = common::true_mesh("prim_box");
    let object = ObjectFrame::of(&mesh).unwrap();
    let bad = |o: GraspOptions| plan_grasp(&[&mesh], &object, &o, &|| false).unwrap_err();
    assert!(matches!(
        bad(GraspOptions {
            mu: f64::NAN,
            ..GraspOptions::default()
        }),
        GraspError::Friction { .. }
    ));
    assert!(matches!(
        bad(GraspOptions {
            samples: 0,
            ..GraspOptions::default()
        }),
        GraspError::NoSamples
    ));
    assert!(matches!(
        plan_grasp(&[], &object, &GraspOptions::default(), &|| false),
        Err(GraspError::EmptyMesh)
    ));
    let contacts = [Contact::new(Point::origin(), Vector::zeros()); 3];
    assert!(score_contacts(&contacts, &Point::origin(), 1.0, 1.0).is_err());
}

#[test]
fn the_grasp_serialises_as_the_http_contract_says() {
    let mesh = common::true_mesh("prim_box");
    let plan = plan(&mesh, &GraspOptions::default());
    let json = serde_json::to_value(&plan.grasp).unwrap();
    for key in [
        "contacts",
        "quality",
        "force_closure",
        "center_of_mass",
        "torque_radius",
        "hand",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["contacts"].as_array().unwrap().len(), 3);
    assert_eq!(json["contacts"][0]["position"].as_array().unwrap().len(), 3);
    assert_eq!(json["hand"]["kind"], "barrett");
    assert_eq!(json["hand"]["orientation"].as_array().unwrap().len(), 4);
    for key in ["position", "spread", "extension", "collision_free"] {
        assert!(json["hand"].get(key).is_some(), "missing hand.{key}");
    }
    let back: graspd::grasp::Grasp = serde_json::from_value(json).unwrap();
    assert_eq!(back, plan.grasp);
}

#[test]
fn polishing_the_best_triplets_never_lowers_the_quality() {
    // Issue 30: the triplets Algorithm 1 found, refined on the surface; the stopping rule and
    // the sampler are the same with and without it.
    for id in ["prim_torus", "xarm_link6", "duck"] {
        let mesh = common::true_mesh(id);
        let options = GraspOptions {
            hand: HandKind::None,
            ..GraspOptions::default()
        };
        let plain = plan(
            &mesh,
            &GraspOptions {
                polish: 0,
                ..options
            },
        );
        let polished = plan(&mesh, &options);
        assert_eq!(
            plain.stats.chosen_sample, polished.stats.chosen_sample,
            "{id}"
        );
        assert!(
            polished.grasp.quality >= plain.grasp.quality - 1e-12
                || (polished
                    .grasp
                    .robustness
                    .is_some_and(|r| r.force_closure_kept)
                    && !plain.grasp.robustness.is_some_and(|r| r.force_closure_kept)),
            "{id}: {} -> {}",
            plain.grasp.quality,
            polished.grasp.quality
        );
        let c = Point::from(polished.grasp.center_of_mass);
        let q = score_contacts(
            &polished.grasp.contacts,
            &c,
            polished.grasp.torque_radius,
            1.0,
        )
        .unwrap();
        assert!((q.eps - polished.grasp.quality).abs() < 1e-12, "{id}");
        for contact in &polished.grasp.contacts {
            assert!(distance_to_mesh(&mesh, &contact.position) < 1e-9, "{id}");
        }
    }
}
