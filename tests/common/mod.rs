//! Access to the dev data set in `tests/data` (a copy of the project's shared data, with its
//! README and licences) for the integration tests.
#![allow(dead_code)] // each test binary uses its own part of this module

use std::path::PathBuf;
use std::sync::OnceLock;

use graspd::geometry::{Point, PointCloud, TriMesh, Vector, bounding_box};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde_json::Value;

/// `tests/data`, wherever the checkout is.
pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// The ground truth, `tests/data/index.json`, parsed once per test binary.
pub fn index() -> &'static Value {
    static INDEX: OnceLock<Value> = OnceLock::new();
    INDEX.get_or_init(|| {
        let text =
            std::fs::read_to_string(data_dir().join("index.json")).expect("tests/data/index.json");
        serde_json::from_str(&text).expect("index.json is JSON")
    })
}

/// Every dev object's ground-truth record.
pub fn objects() -> &'static [Value] {
    index()["objects"].as_array().expect("objects")
}

/// Every rescan's record.
pub fn rescans() -> &'static [Value] {
    index()["rescans"].as_array().expect("rescans")
}

/// The ground-truth record of object `id`.
pub fn object(id: &str) -> &'static Value {
    objects()
        .iter()
        .find(|o| o["id"] == id)
        .unwrap_or_else(|| panic!("no object {id}"))
}

/// A JSON array of numbers as a `Vec<f64>`.
pub fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("array")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect()
}

/// A JSON `[x, y, z]` as a point.
pub fn point(value: &Value) -> Point {
    let v = numbers(value);
    Point::new(v[0], v[1], v[2])
}

/// The ground-truth mesh of object `id` (`objects/<id>/mesh.ply`), read by graspd's own
/// mesh reader.
pub fn true_mesh(id: &str) -> TriMesh {
    let path = data_dir().join(format!("objects/{id}/mesh.ply"));
    graspd::io::read_mesh_file(&path, None).unwrap_or_else(|e| panic!("{e}"))
}

/// A dev cloud (`objects/<id>/<kind>.ply` or `rescans/<id>.ply`), read by graspd's own reader.
pub fn cloud(relative: &str) -> graspd::geometry::PointCloud {
    let path = data_dir().join(relative);
    graspd::io::read_cloud_file(&path, None).unwrap_or_else(|e| panic!("{e}"))
}

/// A noisy copy of `full` drawn by the recipe of the data set's README: N(0, σ²) on every
/// coordinate, σ = 0.005 × `diagonal`, and round(0.02 N) outliers uniform in the bounding box
/// enlarged by 25 % of its extent on every side, shuffled.
pub fn noisy_copy(full: &PointCloud, diagonal: f64, seed: u64) -> PointCloud {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, 0.005 * diagonal).unwrap();
    let mut jitter = |p: &Point| p + Vector::from_fn(|_, _| noise.sample(&mut rng));
    let mut points: Vec<Point> = full.points().iter().map(&mut jitter).collect();
    let (lo, hi) = bounding_box(full.points());
    let (lo, extent) = (lo - (hi - lo) * 0.25, (hi - lo) * 1.5);
    let outliers = (0.02 * full.len() as f64).round() as usize;
    points.extend((0..outliers).map(|_| {
        let uniform = Vector::from_fn(|_, _| rng.random::<f64>());
        lo + extent.component_mul(&uniform)
    }));
    points.shuffle(&mut rng);
    PointCloud::new(points, None).unwrap()
}
