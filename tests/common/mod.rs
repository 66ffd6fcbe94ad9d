//! Access to the dev data set in `tests/data` (a copy of the project's shared data, with its
//! README and licences) for the integration tests.
#![allow(dead_code)] // each test binary uses its own part of this module

pub mod depth_camera;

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

/// The median of `values` (the upper of the two middle ones when their count is even).
pub fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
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
    let outliers = (0.02 * full.len() as f64).round() as usize;
    points.extend(uniform_outliers(full.points(), outliers, &mut rng));
    points.shuffle(&mut rng);
    PointCloud::new(points, None).unwrap()
}

/// `cloud`'s points with N(0, `sigma`²) on every coordinate, without normals.
pub fn with_noise(cloud: &PointCloud, sigma: f64, seed: u64) -> PointCloud {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, sigma).unwrap();
    let points = (cloud.points().iter())
        .map(|p| p + Vector::from_fn(|_, _| noise.sample(&mut rng)))
        .collect();
    PointCloud::new(points, None).unwrap()
}

/// `count` points uniform in the bounding box of `points` enlarged by 25 % of its extent on
/// every side.
fn uniform_outliers(points: &[Point], count: usize, rng: &mut ChaCha8Rng) -> Vec<Point> {
    let (lo, hi) = bounding_box(points);
    let (lo, extent) = (lo - (hi - lo) * 0.25, (hi - lo) * 1.5);
    (0..count)
        .map(|_| lo + extent.component_mul(&Vector::from_fn(|_, _| rng.random::<f64>())))
        .collect()
}

/// `cloud` with round(`fraction` × N) outliers added as [`noisy_copy`] adds them (with random
/// unit normals when the cloud has normals), shuffled: a clean scan's flying pixels and
/// clutter.
pub fn with_outliers(cloud: &PointCloud, fraction: f64, seed: u64) -> PointCloud {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let count = (fraction * cloud.len() as f64).round() as usize;
    let outliers = uniform_outliers(cloud.points(), count, &mut rng);
    let normals = cloud.normals().map(|normals| {
        let random = (0..count).map(|_| Vector::from(rand_distr::UnitSphere.sample(&mut rng)));
        normals.iter().copied().chain(random).collect::<Vec<_>>()
    });
    let mut order: Vec<usize> = (0..cloud.len() + count).collect();
    order.shuffle(&mut rng);
    let points = cloud.points().iter().copied().chain(outliers).collect();
    PointCloud::new(points, normals).unwrap().select(&order)
}

/// A single view of `mesh` drawn by the recipe of the data set's README: a pinhole camera at
/// distance max(0.5 m, 4 r) from the bounding box's centre (r the largest vertex distance
/// from it) in a random direction, looking at the centre; rays uniform over the image square
/// that covers the object, until `n` of them hit; the first hit of each, with the face's
/// outward normal; then a uniform random subset of exactly `n` hits, shuffled.
pub fn single_view(mesh: &TriMesh, n: usize, seed: u64) -> PointCloud {
    let rays = graspd::geometry::SurfaceRays::new(mesh).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (lo, hi) = bounding_box(&mesh.vertices);
    let centre = Point::from((lo.coords + hi.coords) / 2.0);
    let r = (mesh.vertices.iter())
        .map(|v| (v - centre).norm())
        .fold(0.0, f64::max);
    let distance = (4.0 * r).max(0.5);
    let toward: [f64; 3] = rand_distr::UnitSphere.sample(&mut rng);
    let camera = centre + Vector::from(toward) * distance;
    let forward = (centre - camera).normalize();
    let helper = match forward.x.abs() < 0.9 {
        true => Vector::x(),
        false => Vector::y(),
    };
    let right = forward.cross(&helper).normalize();
    let up = right.cross(&forward);
    let half = (r / distance).asin().tan();
    let (mut points, mut normals, mut crossings) = (Vec::new(), Vec::new(), Vec::new());
    while points.len() < n {
        let (x, y) = (rng.random_range(-half..half), rng.random_range(-half..half));
        let direction = (forward + right * x + up * y).normalize();
        crossings.clear();
        rays.crossings(&camera, &direction, &mut crossings);
        let first = crossings.iter().min_by(|a, b| a.t.total_cmp(&b.t));
        if let Some(hit) = first {
            points.push(camera + direction * hit.t);
            normals.push(rays.normal(hit.face));
        }
    }
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.shuffle(&mut rng);
    order.truncate(n);
    let points = order.iter().map(|&i| points[i]).collect();
    let normals = order.iter().map(|&i| normals[i]).collect();
    PointCloud::new(points, Some(normals)).unwrap()
}

/// The views `names` (`"a"`, `"b"`) of the dev scene `id` analysed as a robot sends them:
/// graspd finds the plane, the clusters and the target; the default options. The views are
/// returned with the analysis.
pub fn analyze_dev_scene(
    id: &str,
    names: &[&str],
) -> (
    Vec<graspd::geometry::View>,
    Result<graspd::planner::SceneAnalysis, graspd::planner::PlanError>,
) {
    let dir = data_dir().join("scenes").join(id);
    let views: Vec<_> = (names.iter())
        .flat_map(|n| {
            graspd::io::read_views_file(dir.join(format!("view_{n}.ply")), None).expect("a view")
        })
        .collect();
    let input = graspd::scene::SceneInput {
        views: &views,
        plane: None,
        target: None,
    };
    let analyzed = graspd::planner::analyze_views(
        &input,
        &graspd::planner::AnalyzeOptions::default(),
        &graspd::scene::SceneOptions::default(),
        &graspd::planner::Cancel::new(),
    );
    (views, analyzed)
}
