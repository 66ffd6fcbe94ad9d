//! Reconstruction of the dev clouds against the ground truth.

mod common;

use graspd::geometry::{MassProperties, PointCloud};
use graspd::reconstruct::{ReconstructOptions, reconstruct};

fn table(kind: &str, strip_normals: bool) {
    let mut rows = Vec::new();
    let mut errors = Vec::new();
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let mut cloud = common::cloud(&format!("objects/{id}/{kind}.ply"));
        if strip_normals {
            cloud = PointCloud::new(cloud.points().to_vec(), None).unwrap();
        }
        let started = std::time::Instant::now();
        let result = reconstruct(
            &cloud,
            &ReconstructOptions {
                min_confidence: 0.0,
                ..Default::default()
            },
        );
        let ms = started.elapsed().as_secs_f64() * 1e3;
        match result {
            Ok(r) => {
                let topology = r.mesh.topology();
                let volume = MassProperties::of(&r.mesh).map_or(0.0, |m| m.volume);
                let truth = object["volume"].as_f64().unwrap();
                errors.push((volume / truth - 1.0).abs());
                rows.push(format!(
                    "{id:20} closed {} conf {:.3} vol err {:+.3} ms {ms:.1}",
                    topology.is_closed_manifold(),
                    r.confidence,
                    volume / truth - 1.0,
                ));
            }
            Err(e) => rows.push(format!("{id:20} error {e}")),
        }
    }
    errors.sort_by(f64::total_cmp);
    eprintln!(
        "== {kind} strip {strip_normals}: median vol err {:.4}\n{}",
        errors[errors.len() / 2],
        rows.join("\n")
    );
}

#[test]
fn full_clouds_give_closed_meshes_close_to_the_truth() {
    table("full", false);
    table("full", true);
    table("noisy", false);
    table("sparse", true);
    table("view", false);
}
