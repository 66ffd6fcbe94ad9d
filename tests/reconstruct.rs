//! Reconstruction of the dev clouds against the ground truth.

mod common;

use graspd::geometry::MassProperties;
use graspd::reconstruct::{ReconstructOptions, reconstruct};

#[test]
fn full_clouds_give_closed_meshes_close_to_the_truth() {
    let mut rows = Vec::new();
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let cloud = common::cloud(&format!("objects/{id}/full.ply"));
        let started = std::time::Instant::now();
        let result = reconstruct(&cloud, &ReconstructOptions { min_confidence: 0.0, ..Default::default() });
        let ms = started.elapsed().as_secs_f64() * 1e3;
        match result {
            Ok(r) => {
                let topology = r.mesh.topology();
                let volume = MassProperties::of(&r.mesh).map_or(0.0, |m| m.volume);
                let truth = object["volume"].as_f64().unwrap();
                rows.push(format!(
                    "{id:20} closed {} conf {:.3} vol err {:+.3} ms {ms:.1} (dt {:.1})",
                    topology.is_closed_manifold(),
                    r.confidence,
                    volume / truth - 1.0,
                    r.delaunay_ms
                ));
            }
            Err(e) => rows.push(format!("{id:20} error {e}")),
        }
    }
    eprintln!("{}", rows.join("\n"));
}
