//! Issue 5 on the reconstructed meshes: every dev `full` cloud gets a force-closure grasp whose
//! contacts lie on the true surface, the same for the same seed.

mod common;

use graspd::planner::{Cancel, PlanOptions, plan};
use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh as ParryMesh;

#[test]
fn every_full_cloud_gets_a_force_closure_grasp_on_the_true_surface() {
    let mut rows = Vec::new();
    let (mut answered, mut reference) = (Vec::new(), Vec::new());
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let cloud = common::cloud(&format!("objects/{id}/full.ply"));
        let planned = plan(&cloud, &PlanOptions::default(), &Cancel::new())
            .unwrap_or_else(|e| panic!("{id}: {e}"));
        let grasp = &planned.grasp.grasp;
        assert!(
            grasp.force_closure && grasp.quality > 0.0,
            "{id}: no force closure"
        );
        let truth = common::true_mesh(id);
        let vertices = truth
            .vertices
            .iter()
            .map(|p| PVector::new(p.x, p.y, p.z))
            .collect();
        let surface = ParryMesh::new(vertices, truth.faces.clone()).unwrap();
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        let worst = grasp
            .contacts
            .iter()
            .map(|c| {
                surface.distance_to_local_point(
                    PVector::new(c.position.x, c.position.y, c.position.z),
                    true,
                )
            })
            .fold(0.0, f64::max);
        assert!(
            worst <= 0.01 * diagonal,
            "{id}: a contact is {:.4} of the diagonal off the true surface",
            worst / diagonal
        );
        // Issue 30: force closure survives the perturbations of docs/method.md, *Robustness*.
        let robustness = grasp.robustness.as_ref().expect("robustness");
        assert!(
            robustness.force_closure_kept,
            "{id}: force closure lost under a perturbation"
        );
        answered.push(grasp.quality);
        reference.push(object["reference_grasp"]["eps_l1"].as_f64().unwrap());
        let stats = &planned.grasp.stats;
        rows.push(format!(
            "{id:18} {:?} quality {:.3} fc rate {:.2} samples {} hand free {:?} off-surface {:.4}",
            planned.case,
            grasp.quality,
            stats.force_closure_rate(),
            stats.samples_used,
            grasp.hand.as_ref().map(|h| h.collision_free),
            worst / diagonal
        ));
    }
    eprintln!("{}", rows.join("\n"));
    // Issue 30: the answers' median eps_L1 at least 0.8 × the reference grasps'.
    let (answered, reference) = (common::median(answered), common::median(reference));
    eprintln!("median eps {answered:.4}, reference {reference:.4}");
    assert!(
        answered >= 0.8 * reference,
        "median eps {answered:.4} < 0.8 × {reference:.4}"
    );
}

#[test]
fn the_same_seed_gives_the_same_grasp() {
    let cloud = common::cloud("objects/duck/full.ply");
    let options = PlanOptions::default();
    let a = plan(&cloud, &options, &Cancel::new()).unwrap();
    let b = plan(&cloud, &options, &Cancel::new()).unwrap();
    assert_eq!(
        serde_json::to_value(&a.grasp.grasp).unwrap(),
        serde_json::to_value(&b.grasp.grasp).unwrap()
    );
}
