//! Issue 25: the grasp planned on each dev scene (one view, and both views), judged on the
//! object's true mesh: every contact on the true surface (within 1 % of its diagonal) and at
//! least 3 mm above the table, the palm above the table, and force closure when eps_L1 is
//! recomputed independently (Qhull over the primitive wrenches) with the true mesh's normals
//! at the contacts, about the true centre of mass.

mod common;

use graspd::geometry::{Point, Real, SurfaceRays, Vector, View};
use graspd::grasp::{Contact, WEAK_QUALITY, Wrench, push_primitive_wrenches};
use graspd::io::{read_mesh_file, read_views_file};
use graspd::planner::{Cancel, PlanOptions, ScenePlan, WHOLE_SHADOW_WARNING, plan_views};
use graspd::scene::{SceneInput, SceneOptions};
use qhull_enhanced::Qh;
use rayon::prelude::*;
use serde_json::Value;

fn scene_index() -> Value {
    let text = std::fs::read_to_string(common::data_dir().join("scenes/index.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn view(id: &str, name: &str) -> View {
    let path = common::data_dir().join(format!("scenes/{id}/view_{name}.ply"));
    read_views_file(&path, None)
        .unwrap_or_else(|e| panic!("{e}"))
        .remove(0)
}

/// The smallest signed origin-to-facet distance of the wrenches' hull by Qhull; positive when
/// the origin is strictly inside.
fn qhull_eps(wrenches: &[Wrench]) -> Option<Real> {
    let qh = Qh::builder()
        .compute(true)
        .build_from_iter(wrenches.iter().copied())
        .ok()?;
    qh.facets().map(|f| -f.offset()).reduce(Real::min)
}

/// Why the grasp planned with `seed` fails on the true object, or `None` when it holds.
fn judged(id: &str, views: &[View], object: &Value, seed: u64) -> Option<String> {
    let mesh = read_mesh_file(
        common::data_dir().join(format!("scenes/{id}/mesh.ply")),
        None,
    )
    .unwrap();
    let rays = SurfaceRays::new(&mesh).unwrap();
    let input = SceneInput {
        views,
        plane: None,
        target: None,
    };
    let mut options = PlanOptions::default();
    options.analyze.seed = seed;
    options.grasp.seed = seed;
    let ScenePlan {
        plan,
        observed,
        scene: _,
    } = match plan_views(&input, &options, &SceneOptions::default(), &Cancel::new()) {
        Ok(plan) => plan,
        Err(e) => return Some(format!("no plan: {e}")),
    };
    let grasp = &plan.grasp.grasp;
    // A grasp whose closure does not survive the robustness trials says it may slip: on the
    // dev scenes 3 of 17 such grasps held in the physics check (seeds 0–2).
    let fragile = grasp.robustness.is_some_and(|r| !r.force_closure_kept);
    let warned = grasp.warnings().iter().any(|w| w.contains("may slip"));
    assert_eq!(warned, fragile, "{id}: a fragile grasp warns, and only one");
    // A weak one says so too: on the dev scenes 6 of the 21 grasps under eps 0.05 held.
    let weak = grasp.force_closure && grasp.quality < WEAK_QUALITY;
    let warned = grasp.warnings().iter().any(|w| w.contains("is weak"));
    assert_eq!(warned, weak, "{id}: a weak grasp warns, and only one");
    let diagonal = object["diagonal"].as_f64().unwrap();
    let mut true_contacts = Vec::new();
    // Each contact's distance to the true surface, mm, and whether the answer said it was
    // observed (o) or on completed surface (c).
    let seen = observed.unwrap_or_default();
    // No camera sees surface that faces away from it: such a contact is not observed.
    for (c, o) in grasp.contacts.iter().zip(&seen) {
        let faces = |v: &View| {
            v.viewpoint
                .is_some_and(|e| c.normal.dot(&(e - c.position)) > 0.0)
        };
        assert!(
            !*o || views.iter().any(faces),
            "{id}: a contact facing away from every camera is said to be observed"
        );
    }
    let offsets: Vec<String> = (grasp.contacts.iter().zip(&seen))
        .map(|(c, o)| {
            let tag = if *o { "o" } else { "c" };
            format!("{:.1}{tag}", 1e3 * rays.distance(&c.position))
        })
        .collect();
    let offsets = format!("[{}], diagonal {:.0} mm", offsets.join(" "), 1e3 * diagonal);
    for c in &grasp.contacts {
        let off = rays.distance(&c.position);
        if off > 0.01 * diagonal {
            return Some(format!(
                "a contact {:.1} mm off the surface {offsets}",
                1e3 * off
            ));
        }
        if c.position.z < 0.003 {
            return Some(format!(
                "a contact {:.1} mm above the table",
                1e3 * c.position.z
            ));
        }
        let (_, face) = rays.nearest(&c.position);
        true_contacts.push(Contact::new(c.position, rays.normal(face)));
    }
    if let Some(hand) = &grasp.hand {
        let [w, x, y, z] = hand.orientation;
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
        let approach = q * Vector::z();
        let palm = Point::from(hand.position);
        let back = palm - approach * 0.084;
        if palm.z < 0.0 || back.z < 0.0 {
            return Some(format!(
                "the palm reaches {:.1} mm below the table",
                1e3 * palm.z.min(back.z)
            ));
        }
    }
    let com = common::point(&object["center_of_mass"]);
    let rho = mesh
        .vertices
        .iter()
        .map(|v| (v - com).norm())
        .fold(0.0, Real::max);
    let mut wrenches = Vec::new();
    for c in &true_contacts {
        push_primitive_wrenches(c, &com, rho, 1.0, &mut wrenches);
    }
    match qhull_eps(&wrenches) {
        Some(eps) if eps > 0.0 => None,
        Some(eps) => Some(format!(
            "no force closure on the true normals (eps {eps:.4})"
        )),
        None => Some("a flat wrench hull on the true normals".to_string()),
    }
}

/// The seeds each object is planned with: which grasp a search finds changes with its seed
/// and with any change to the mesh, so one seed's count moves by a few objects either way
/// for reasons of chance alone.
const SEEDS: [u64; 3] = [0, 1, 2];

/// Grasps that hold on the true mesh, of all 30 objects × [`SEEDS`], and the failures.
fn held(two_views: bool) -> (usize, usize, Vec<String>) {
    let index = scene_index();
    let objects = index["objects"].as_array().unwrap();
    let runs: Vec<(&Value, u64)> = (objects.iter())
        .flat_map(|o| SEEDS.map(|seed| (o, seed)))
        .collect();
    let failures: Vec<String> = runs
        .par_iter()
        .filter_map(|&(o, seed)| {
            let id = o["id"].as_str().unwrap();
            let views: Vec<View> = match two_views {
                true => vec![view(id, "a"), view(id, "b")],
                false => vec![view(id, "a")],
            };
            judged(id, &views, o, seed).map(|why| format!("{id} (seed {seed}): {why}"))
        })
        .collect();
    (runs.len() - failures.len(), runs.len(), failures)
}

/// Grasps that hold, at least, from view a alone over the [`SEEDS`]: a floor under what the
/// pipeline reaches (49 of 90 measured; 47 before the object's lowest returns joined it, 48
/// before clusters split by an occlusion joined the target, 46 before one view's mirror
/// plane had its offset fitted, 43 before the search weighed how far the completion reaches
/// to place a contact, 42 before the mesh left the cameras' free space outside), far under
/// what issue 25 asks for (27 of 30). The misses are contacts on completed surface that the
/// completion got wrong, observed contacts at the object's edges, and grasps whose closure
/// does not survive the true normals.
const ONE_VIEW_FLOOR: usize = 45;
/// ... and from both views (71 of 90 measured, 75 before the object's lowest returns joined
/// it, 71 before that; the issue asks for 29 of 30).
const TWO_VIEWS_FLOOR: usize = 70;

#[test]
fn grasps_planned_on_the_dev_scenes_hold_on_the_true_objects() {
    for (two, floor) in [(false, ONE_VIEW_FLOOR), (true, TWO_VIEWS_FLOOR)] {
        let (ok, all, failures) = held(two);
        eprintln!("{} view(s): {ok} of {all} hold", if two { 2 } else { 1 });
        for f in &failures {
            eprintln!("  {f}");
        }
        assert!(ok >= floor, "{ok} of {all} grasps hold, fewer than {floor}");
    }
}

/// Issue 26 in a scene: every Franka Hand candidate planned on a depth view keeps the whole
/// hand (its closed fingers, its palm, and both swept back along the approach to the
/// pre-grasp standoff) above the true table, z = 0, unless the answer warns that no grasp
/// found is clear of the table. Measured: the mug gets two such candidates; the duck,
/// the box, the bunny and the domino none (the approaches tried lie around each pair's own
/// direction into the object, and the 63 mm palm does not fit beside a low object), and
/// they say so. Before the hand's boxes were checked, the domino's answers put the palm
/// centre 6 mm above the table.
#[test]
fn parallel_jaw_candidates_in_a_scene_keep_the_hand_and_its_approach_above_the_table() {
    use graspd::grasp::{GraspOptions, HandFrame, HandKind, jaw_boxes};
    use graspd::gripper::{FRANKA_HAND, built_in, with_gripper};

    let gripper = built_in(FRANKA_HAND).unwrap();
    let options = PlanOptions {
        grasp: GraspOptions {
            candidates: 10,
            ..with_gripper(GraspOptions::default(), HandKind::Parallel, &gripper)
        },
        ..PlanOptions::default()
    };
    let jaw = options.grasp.jaw;
    let (mut checked, mut warned) = (0, Vec::new());
    for id in ["mug", "duck", "prim_box", "bunny", "domino"] {
        let views = [view(id, "a")];
        let input = SceneInput {
            views: &views,
            plane: None,
            target: None,
        };
        let ScenePlan { plan, scene, .. } =
            plan_views(&input, &options, &SceneOptions::default(), &Cancel::new())
                .unwrap_or_else(|e| panic!("{id}: {e}"));
        let warnings = scene.map(|s| s.warnings).unwrap_or_default();
        if warnings.iter().any(|w| w.contains("clear of the table")) {
            warned.push(id);
            continue;
        }
        for grasp in &plan.grasp.grasps {
            let (Some(hand), [a, b]) = (&grasp.hand, grasp.contacts.as_slice()) else {
                // No hand configuration was found for it (the answer has none to execute).
                warned.push(id);
                continue;
            };
            let frame = HandFrame::of(hand, &a.position, &b.position);
            let lowest = jaw_boxes(&frame, &jaw, options.grasp.pre_grasp_distance)
                .iter()
                .flat_map(|b| b.corners())
                .map(|c| c.z)
                .fold(Real::INFINITY, Real::min);
            // The plane is found within 0.2 mm of the true table.
            assert!(
                lowest > -0.0005,
                "{id}: the hand reaches {:.1} mm below the table",
                -1e3 * lowest
            );
            checked += 1;
        }
    }
    eprintln!("{checked} candidates checked; no grasp clear of the table on {warned:?}");
    // Every approach is tried against the table: the mug gets clear grasps (the low duck,
    // box, bunny and domino from one view may not).
    assert!(
        checked > 0 && !warned.contains(&"mug"),
        "no grasp clear of the table on {warned:?}"
    );
}

/// One view of the finger base without its lowest returns (the whole band the table's):
/// its shadow volume cut at the back plane meshes below the least confidence (0.88 of
/// 0.90), so the object is completed again with the whole shadow, down to the table, and
/// answered (docs/method.md, "Shadow volume"). Without that second completion the view gets
/// no plan. (With its lowest returns, the cut shadow meshes.)
#[test]
fn a_cut_shadow_that_does_not_mesh_is_completed_again_whole() {
    let views = [view("finger_base", "a")];
    let input = SceneInput {
        views: &views,
        plane: None,
        target: None,
    };
    let without_lowest = SceneOptions {
        low_return_band: 1.0,
        ..SceneOptions::default()
    };
    let ScenePlan { plan, scene, .. } = plan_views(
        &input,
        &PlanOptions::default(),
        &without_lowest,
        &Cancel::new(),
    )
    .unwrap_or_else(|e| panic!("finger_base: {e}"));
    // The whole shadow swells the mesh, and the answer says so.
    let warnings = scene.map(|s| s.warnings).unwrap_or_default();
    assert!(
        warnings.iter().any(|w| w == WHOLE_SHADOW_WARNING),
        "{warnings:?}"
    );
    let object = &plan.analysis.object;
    assert_eq!(object.completion, Some("extrusion"));
    assert!(object.mesh_confidence >= 0.9);
    assert!(plan.grasp.grasp.force_closure);
}
