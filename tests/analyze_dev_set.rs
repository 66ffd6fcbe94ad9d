//! `analyze` over every dev cloud against the ground truth (issue 2's table).

mod common;

use graspd::planner::{AnalyzeOptions, Cancel, analyze};
use graspd::reconstruct::ReconstructOptions;

fn table(kind: &str) {
    let mut rows = Vec::new();
    let mut errors = Vec::new();
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let cloud = common::cloud(&format!("objects/{id}/{kind}.ply"));
        let options = AnalyzeOptions {
            reconstruct: ReconstructOptions {
                min_confidence: 0.0,
                ..Default::default()
            },
            ..Default::default()
        };
        let started = std::time::Instant::now();
        let result = analyze(&cloud, &options, &Cancel::new());
        let ms = started.elapsed().as_secs_f64() * 1e3;
        match result {
            Ok(a) => {
                let o = &a.object;
                let truth = object["volume"].as_f64().unwrap();
                let hull = object["convex_hull_volume"].as_f64().unwrap();
                let diag = object["bounding_box"]["diagonal"].as_f64().unwrap();
                let com = common::point(&object["center_of_mass"]);
                let com_err = (graspd::geometry::Point::from(o.center_of_mass) - com).norm() / diag;
                errors.push((o.volume / truth - 1.0).abs());
                rows.push(format!(
                    "{id:18} closed {:5} conf {:.3} vol {:+.3} com {:.4} hull {:+.3} conv {:+.3} used {} ms {ms:.0}",
                    a.mesh.topology().is_closed_manifold(),
                    o.mesh_confidence,
                    o.volume / truth - 1.0,
                    com_err,
                    o.hull_volume / hull - 1.0,
                    o.convexity - object["convexity_ratio"].as_f64().unwrap(),
                    o.points_used,
                ));
            }
            Err(e) => rows.push(format!("{id:18} error {e}")),
        }
    }
    errors.sort_by(f64::total_cmp);
    eprintln!(
        "== {kind}: median vol err {:.4}\n{}",
        errors[errors.len() / 2],
        rows.join("\n")
    );
}

#[test]
fn dev_table() {
    for kind in ["full", "noisy", "sparse", "view"] {
        table(kind);
    }
}
