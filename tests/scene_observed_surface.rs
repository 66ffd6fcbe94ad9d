//! Issue 25: where the camera saw the object, the mesh planned on lies on the true surface.
//! A depth camera's noise (σ 1.4–2 mm at the dev scenes' ranges) is averaged out before the
//! mesh is built: the mesh's vertices within 2 mm of a measured point lie, at the 90th
//! percentile, within 1.2 mm of the true mesh on the median dev object, from one view.

mod common;

use graspd::geometry::{Point, SurfaceRays, kd_tree};
use graspd::io::read_mesh_file;
use kiddo::SquaredEuclidean;
use rayon::prelude::*;
use serde_json::Value;

/// The `q`-quantile of `values` (reordered).
fn quantile(values: &mut [f64], q: f64) -> f64 {
    values.sort_by(f64::total_cmp);
    values[((values.len() - 1) as f64 * q).round() as usize]
}

/// The 90th percentile, millimetres, of the true-surface distance of the mesh's vertices
/// near a measured point, for object `id` seen from view a; `None` when the analysis refuses
/// the mesh (its confidence too low), which is an answer, not an error.
fn observed_error(id: &str) -> Option<f64> {
    let dir = common::data_dir().join(format!("scenes/{id}"));
    let truth = read_mesh_file(dir.join("mesh.ply"), None).expect("mesh.ply");
    let rays = SurfaceRays::new(&truth).expect("a mesh with faces");
    let (views, analyzed) = common::analyze_dev_scene(id, &["a"]);
    let analyzed = analyzed.ok()?;
    let measured: Vec<Point> = (views[0].cloud.points().iter())
        .filter(|p| p.z > 0.004 && rays.distance(p) < 0.01)
        .copied()
        .collect();
    let tree = kd_tree(&measured);
    let near = |p: &Point| {
        let found = tree
            .query(&[p.x, p.y, p.z])
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute();
        found.distance < 0.002 * 0.002
    };
    let mut errors: Vec<f64> = (analyzed.analysis.mesh.vertices.iter())
        .filter(|p| near(p))
        .map(|p| 1e3 * rays.distance(p))
        .collect();
    Some(quantile(&mut errors, 0.9))
}

#[test]
fn the_mesh_lies_on_the_true_surface_where_the_camera_saw_it() {
    let text = std::fs::read_to_string(common::data_dir().join("scenes/index.json")).unwrap();
    let index: Value = serde_json::from_str(&text).unwrap();
    let ids: Vec<&str> = (index["objects"].as_array().unwrap().iter())
        .map(|o| o["id"].as_str().unwrap())
        .collect();
    let measured: Vec<Option<f64>> = ids.par_iter().map(|id| observed_error(id)).collect();
    for (id, e) in ids.iter().zip(&measured) {
        match e {
            Some(e) => eprintln!("{id:20} p90 {e:.2} mm"),
            None => eprintln!("{id:20} refused"),
        }
    }
    let mut errors: Vec<f64> = measured.iter().flatten().copied().collect();
    assert!(errors.len() >= 27, "{} of 30 analysed", errors.len());
    let median = quantile(&mut errors, 0.5);
    eprintln!("median over the objects: {median:.2} mm");
    assert!(median <= 1.2, "median p90 error {median:.2} mm");
}
