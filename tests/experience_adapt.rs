//! Issue 7: a stored triplet carried over to a rescan of its object (paper IV-B), with the
//! stored contacts knocked a little off their places, as a new sampling of the surface does,
//! or with the rescan's principal axes turned, as a new sampling turns them where moments are
//! close.

mod common;

use graspd::experience::{AdaptTarget, Experience, ShapeFrame, accepted, adapt};
use graspd::geometry::{PointCloud, surface_sample};
use graspd::grasp::{Contact, ObjectFrame, SurfaceRays, tangent_basis};
use graspd::planner::{Analysis, Cancel, PlanOptions, analyze_shape, experience_of, plan};

/// Each object's stored experience (from its full cloud) and the analysis of its first rescan.
fn stored_and_rescanned(id: &str, options: &PlanOptions) -> (Experience, Analysis) {
    let first = plan(
        &common::cloud(&format!("objects/{id}/full.ply")),
        options,
        &Cancel::new(),
    )
    .unwrap();
    let stored = experience_of(&first, 1.0).expect("a force-closure grasp");
    let rescan = plan(
        &common::cloud(&format!("rescans/{id}_r0.ply")),
        options,
        &Cancel::new(),
    )
    .unwrap();
    (stored, rescan.analysis)
}

#[test]
fn a_rescan_whose_principal_axes_turned_is_read_turned_back() {
    // The teddy's moments are close: its principal axes move with the sampling. Its grasp
    // stored from 10,000 points, carried to 3,000-point rescans without normals (the holdout's
    // sizes): without the turned readings 6 of these 8 are accepted.
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let mesh = common::true_mesh("teddy");
    let first = plan(
        &surface_sample(&mesh, 10_000, 11).unwrap(),
        &options,
        &Cancel::new(),
    );
    let stored = experience_of(&first.unwrap(), 1.0).expect("a force-closure grasp");
    let mut found = 0;
    for seed in 500..508 {
        let sample = surface_sample(&mesh, 3_000, seed).unwrap();
        let rescan = PointCloud::new(sample.points().to_vec(), None).unwrap();
        let a = analyze_shape(&rescan, &options.analyze, &Cancel::new()).unwrap();
        let surface = SurfaceRays::new(&a.mesh).unwrap();
        let target = AdaptTarget {
            frame: ShapeFrame::of(&a.mass),
            moments: a.mass.principal_moments,
            surface: &surface,
            rho: ObjectFrame::with_center(&a.mesh, a.mass.center_of_mass).rho,
        };
        let grasp = adapt(&stored, &target, &options.grasp).expect("three contacts");
        if accepted(&grasp, &stored, &options.grasp) {
            found += 1;
        }
    }
    eprintln!("teddy rescans accepted: {found} of 8");
    assert_eq!(found, 8);
}

#[test]
fn contacts_knocked_off_their_places_are_reseated_to_an_accepted_grasp() {
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let (mut reseated, mut tried) = (0, 0);
    for id in ["duck", "prim_capsule", "toy_prism", "random_227"] {
        let (stored, a) = stored_and_rescanned(id, &options);
        let surface = SurfaceRays::new(&a.mesh).unwrap();
        let rho = ObjectFrame::with_center(&a.mesh, a.mass.center_of_mass).rho;
        let target = AdaptTarget {
            frame: ShapeFrame::of(&a.mass),
            moments: a.mass.principal_moments,
            surface: &surface,
            rho,
        };
        // Every contact moved by 0.15 of the normalised size (volume^⅓ = 1) along its
        // surface, in each of four directions: without the re-seating 11 of the 16 are accepted.
        for k in 0..4 {
            let mut knocked = stored.clone();
            knocked.contacts = stored.contacts.map(|c| {
                let (t1, t2) = tangent_basis(&c.normal);
                let along = [t1, t2, -t1, -t2][k];
                Contact::new(c.position + along * 0.15, c.normal)
            });
            let grasp = adapt(&knocked, &target, &options.grasp).expect("three contacts");
            tried += 1;
            if accepted(&grasp, &stored, &options.grasp) {
                reseated += 1;
            }
        }
    }
    eprintln!("accepted after knocking off: {reseated} of {tried}");
    assert!(reseated + 1 >= tried, "{reseated} of {tried}");
}
