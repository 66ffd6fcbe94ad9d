//! The completion of procedural objects the dev set does not have (boxes, cylinders standing
//! and lying, an L-bracket, a tray, a mug with a handle, asymmetric blobs), seen by the
//! synthetic depth camera of `tests/common/depth_camera.rs`, and of inputs it must refuse or
//! answer without a viewpoint.

mod common;

use common::depth_camera::{CameraPose, DepthView, blob, joined, render, resting, revolved};
use graspd::completion::{
    CompletionError, CompletionKind, CompletionOptions, ObservedView, complete, observed_fraction,
};
use graspd::geometry::{MassProperties, Plane, Point, Real, SurfaceRays, TriMesh, Vector};
use graspd::planner::{AnalyzeOptions, Cancel, analyze_shape};
use rayon::prelude::*;

fn table() -> Plane {
    Plane::through(&Point::origin(), &Vector::z()).expect("the plane z = 0")
}

fn cuboid(lo: [Real; 3], hi: [Real; 3]) -> TriMesh {
    TriMesh::cuboid(Point::from(lo), Point::from(hi))
}

/// The procedural objects, each resting on z = 0.
fn objects() -> Vec<(&'static str, TriMesh)> {
    let cylinder = |r: Real, h: Real| revolved(&[(1e-4, 0.0), (r, 0.0), (r, h), (1e-4, h)], 48);
    let mug = joined(&[
        revolved(
            &[
                (1e-4, 0.0),
                (0.04, 0.0),
                (0.04, 0.09),
                (0.035, 0.09),
                (0.035, 0.008),
                (1e-4, 0.008),
            ],
            48,
        ),
        cuboid([0.04, -0.006, 0.06], [0.065, 0.006, 0.07]),
        cuboid([0.04, -0.006, 0.02], [0.065, 0.006, 0.03]),
        cuboid([0.055, -0.006, 0.03], [0.065, 0.006, 0.06]),
    ]);
    let tray = joined(&[
        cuboid([-0.075, -0.05, 0.0], [0.075, 0.05, 0.008]),
        cuboid([-0.075, -0.05, 0.008], [0.075, -0.044, 0.035]),
        cuboid([-0.075, 0.044, 0.008], [0.075, 0.05, 0.035]),
        cuboid([-0.075, -0.044, 0.008], [-0.069, 0.044, 0.035]),
        cuboid([0.069, -0.044, 0.008], [0.075, 0.044, 0.035]),
    ]);
    let bracket = joined(&[
        cuboid([-0.06, -0.025, 0.0], [0.06, 0.025, 0.015]),
        cuboid([-0.06, -0.025, 0.015], [-0.045, 0.025, 0.08]),
    ]);
    vec![
        ("box", cuboid([-0.06, -0.04, 0.0], [0.06, 0.04, 0.06])),
        ("cylinder standing", cylinder(0.04, 0.1)),
        (
            "cylinder lying",
            resting(&cylinder(0.03, 0.14), std::f64::consts::FRAC_PI_2),
        ),
        ("l-bracket", bracket),
        ("tray", tray),
        ("mug with a handle", mug),
        ("blob 3", blob(0.04, 3)),
        ("blob 8", blob(0.05, 8)),
    ]
}

/// Two cameras by the dev scenes' recipe: 0.55-0.85 m plus twice the object's radius away,
/// 35-65° above the table, the second 110-160° around from the first.
fn poses(mesh: &TriMesh, k: usize) -> [CameraPose; 2] {
    let radius = 0.5 * mesh.bounding_box_diagonal();
    let spread = k as Real / 8.0;
    let first = CameraPose {
        distance: 0.55 + 0.3 * spread + 2.0 * radius,
        elevation: (35.0 + 30.0 * spread).to_radians(),
        azimuth: 0.4 + 0.9 * k as Real,
        pixels: 92,
    };
    let second = CameraPose {
        distance: 0.85 - 0.3 * spread + 2.0 * radius,
        elevation: (65.0 - 30.0 * spread).to_radians(),
        azimuth: first.azimuth + (110.0 + 50.0 * spread).to_radians(),
        pixels: 92,
    };
    [first, second]
}

/// The object's returns, isolated with the truth as a test fixture.
fn object_returns(view: &DepthView, rays: &SurfaceRays) -> Vec<Point> {
    (view.returns.iter())
        .filter(|p| p.z > 0.002 && rays.distance(p) < 0.005)
        .copied()
        .collect()
}

fn view_of<'a>(v: &'a DepthView, object: &'a [Point]) -> ObservedView<'a> {
    ObservedView {
        viewpoint: Some(v.viewpoint),
        returns: &v.returns,
        object,
    }
}

/// The completed volume's signed relative error, and the completion's kind; an error that
/// stopped the completion or the analysis counts as an infinite error.
fn volume_error(views: &[ObservedView], truth: Real) -> (Real, CompletionKind) {
    let Ok(completion) = complete(views, &table(), &CompletionOptions::default()) else {
        return (Real::INFINITY, CompletionKind::None);
    };
    match analyze_shape(
        &completion.cloud,
        &AnalyzeOptions::default().for_completion(&completion),
        &Cancel::new(),
    ) {
        Ok(analysis) => (analysis.object.volume / truth - 1.0, completion.kind),
        Err(e) => {
            println!("analysis failed: {e}");
            (Real::INFINITY, completion.kind)
        }
    }
}

#[test]
fn procedural_objects_are_completed_to_their_volume_from_one_view_and_from_two() {
    let rows: Vec<(&str, Real, CompletionKind, Real, CompletionKind)> = objects()
        .into_par_iter()
        .enumerate()
        .map(|(k, (name, mesh))| {
            let truth = MassProperties::of(&mesh).expect("a closed mesh").volume;
            let rays = SurfaceRays::new(&mesh).expect("faces");
            let [pa, pb] = poses(&mesh, k);
            let (a, b) = (
                render(&mesh, pa, k as u64),
                render(&mesh, pb, 100 + k as u64),
            );
            let (oa, ob) = (object_returns(&a, &rays), object_returns(&b, &rays));
            let view = view_of;
            let (one, one_kind) = volume_error(&[view(&a, &oa)], truth);
            let (two, two_kind) = volume_error(&[view(&a, &oa), view(&b, &ob)], truth);
            (name, one, one_kind, two, two_kind)
        })
        .collect();
    for (name, one, one_kind, two, two_kind) in &rows {
        println!(
            "{name:20} {:+7.1} % {one_kind:?}  {:+7.1} % {two_kind:?}",
            100.0 * one,
            100.0 * two
        );
    }
    // A regression guard at the level measured when the module was committed (medians of
    // the absolute errors 19.3 % and 21.5 %); the dev set's bounds are not met on these yet.
    let median = |k: fn(&(&str, Real, CompletionKind, Real, CompletionKind)) -> Real| {
        let mut values: Vec<Real> = rows.iter().map(|r| k(r).abs()).collect();
        values.sort_by(Real::total_cmp);
        values[values.len() / 2]
    };
    let (one, two) = (median(|r| r.1), median(|r| r.3));
    assert!(one <= 0.25, "one view: median {:.1} %", 100.0 * one);
    assert!(two <= 0.25, "two views: median {:.1} %", 100.0 * two);
}

#[test]
fn a_view_without_a_viewpoint_is_completed_from_the_table_and_symmetry_alone() {
    let mesh = cuboid([-0.06, -0.04, 0.0], [0.06, 0.04, 0.06]);
    let rays = SurfaceRays::new(&mesh).expect("faces");
    let [pose, _] = poses(&mesh, 2);
    let view = render(&mesh, pose, 5);
    let object = object_returns(&view, &rays);
    let unknown = ObservedView {
        viewpoint: None,
        returns: &view.returns,
        object: &object,
    };
    let completion =
        complete(&[unknown], &table(), &CompletionOptions::default()).expect("completed");
    assert!(matches!(
        completion.kind,
        CompletionKind::Symmetry | CompletionKind::None
    ));
    assert!(completion.observed.iter().filter(|o| **o).count() == object.len());
    assert_eq!(completion.observed.len(), completion.cloud.len());
}

#[test]
fn views_without_object_points_are_refused() {
    let empty = ObservedView {
        viewpoint: Some(Point::new(0.0, 0.0, 1.0)),
        returns: &[],
        object: &[],
    };
    let options = CompletionOptions::default();
    assert_eq!(
        complete(&[], &table(), &options).unwrap_err(),
        CompletionError::NoViews
    );
    assert!(matches!(
        complete(&[empty], &table(), &options),
        Err(CompletionError::TooFewPoints { found: 0, .. })
    ));
    let below = [Point::new(0.0, 0.0, -0.01); 50];
    let under_the_table = ObservedView {
        viewpoint: None,
        returns: &below,
        object: &below,
    };
    assert!(matches!(
        complete(&[under_the_table], &table(), &options),
        Err(CompletionError::TooFewPoints { found: 0, .. })
    ));
}

#[test]
fn one_view_of_a_box_observes_about_the_faces_it_sees() {
    let mesh = cuboid([-0.06, -0.04, 0.0], [0.06, 0.04, 0.06]);
    let rays = SurfaceRays::new(&mesh).expect("faces");
    let [pose, _] = poses(&mesh, 4);
    let view = render(&mesh, pose, 9);
    let object = object_returns(&view, &rays);
    // The camera above sees the top and two side faces: at most 0.0096 + 0.0072 + 0.0048 of
    // the box's 0.0432 m², a half.
    let fraction = observed_fraction(&mesh, &object, 0.006);
    assert!(fraction > 0.3 && fraction < 0.55, "fraction {fraction}");
}

#[test]
fn a_dense_view_is_completed_from_a_random_subset_of_its_points() {
    let mesh = cuboid([-0.06, -0.04, 0.0], [0.06, 0.04, 0.06]);
    let rays = SurfaceRays::new(&mesh).expect("faces");
    let [pose, _] = poses(&mesh, 4);
    let view = render(
        &mesh,
        CameraPose {
            pixels: 300,
            ..pose
        },
        9,
    );
    let object = object_returns(&view, &rays);
    let limit = 3_000;
    assert!(object.len() > 2 * limit, "{} object returns", object.len());
    let volume = |options: &CompletionOptions| {
        let completion = complete(&[view_of(&view, &object)], &table(), options).expect("done");
        let observed = completion.observed.iter().filter(|o| **o).count();
        let analysis = analyze_shape(
            &completion.cloud,
            &AnalyzeOptions::default().for_completion(&completion),
            &Cancel::new(),
        )
        .expect("an analysis");
        (observed, analysis.object.volume)
    };
    let (all, whole) = volume(&CompletionOptions::default());
    let cut = CompletionOptions {
        max_view_points: limit,
        ..CompletionOptions::default()
    };
    let (kept, reduced) = volume(&cut);
    assert!(
        all > 2 * limit && kept <= limit,
        "{all} and {kept} observed points"
    );
    let truth = 0.12 * 0.08 * 0.06;
    println!(
        "{} returns: volume {:+.1} % whole, {:+.1} % from {limit}",
        object.len(),
        100.0 * (whole / truth - 1.0),
        100.0 * (reduced / truth - 1.0)
    );
    assert!(
        (reduced / whole - 1.0).abs() < 0.05,
        "{whole} and {reduced} m³"
    );
}

/// The completion tells which way its points face (docs/method.md, "Completion of the unseen
/// side", *Outward hints*): observed points toward the camera, mirrored points the mirror
/// image of that, the footprint down; against the box's true faces, nearly every told point
/// faces outward.
#[test]
fn the_completion_tells_which_way_a_box_faces() {
    let (lo, hi) = ([-0.06, -0.04, 0.0], [0.06, 0.04, 0.06]);
    let mesh = cuboid(lo, hi);
    let rays = SurfaceRays::new(&mesh).expect("faces");
    let [pose, _] = poses(&mesh, 2);
    let view = render(&mesh, pose, 5);
    let object = object_returns(&view, &rays);
    let completion = complete(
        &[view_of(&view, &object)],
        &table(),
        &CompletionOptions::default(),
    )
    .expect("completed");
    let hint = completion
        .outward
        .as_ref()
        .expect("a hint, with a viewpoint");
    // The outward normal of the box's face nearest to p.
    let face_normal = |p: &Point| {
        (0..3)
            .flat_map(|k| [(p[k] - lo[k], -1.0, k), (hi[k] - p[k], 1.0, k)])
            .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
            .map(|(_, sign, k)| Vector::ith(k, sign))
            .expect("six faces")
    };
    let (mut told, mut outward) = (0, 0);
    for (p, &seen) in completion.cloud.points().iter().zip(&completion.observed) {
        let Some(h) = hint.at(p) else {
            continue;
        };
        if seen {
            assert!(
                h.dot(&(view.viewpoint - p)) > 0.0,
                "{p}: {h} away from the camera"
            );
        }
        if !seen && p.z.abs() < 1e-9 {
            assert!(
                h.normalize().dot(&-Vector::z()) > 0.999,
                "{p}: {h}, not down"
            );
        }
        told += 1;
        outward += usize::from(h.dot(&face_normal(p)) > 0.0);
    }
    assert!(
        told > completion.cloud.len() / 2,
        "{told} of {} told",
        completion.cloud.len()
    );
    assert!(
        outward as Real >= 0.95 * told as Real,
        "{outward} of {told} face outward"
    );
}
