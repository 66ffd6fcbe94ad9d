//! Issue 7: a stored triplet carried over to a rescan of its object (paper IV-B), with the
//! stored contacts knocked a little off their places, as a new sampling of the surface does.

mod common;

use graspd::experience::{AdaptTarget, ShapeFrame, accepted, adapt};
use graspd::grasp::{Contact, ObjectFrame, SurfaceRays, tangent_basis};
use graspd::planner::{Cancel, PlanOptions, experience_of, plan};

#[test]
fn contacts_knocked_off_their_places_are_reseated_to_an_accepted_grasp() {
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let (mut reseated, mut tried) = (0, 0);
    for id in ["duck", "prim_capsule", "toy_prism", "random_227"] {
        let first = plan(
            &common::cloud(&format!("objects/{id}/full.ply")),
            &options,
            &Cancel::new(),
        )
        .unwrap();
        let stored = experience_of(&first, 1.0).expect("a force-closure grasp");
        let rescan = plan(
            &common::cloud(&format!("rescans/{id}_r0.ply")),
            &options,
            &Cancel::new(),
        )
        .unwrap();
        let a = &rescan.analysis;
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
