//! Issue 7's benchmarks: the nearest-descriptor lookup at 100,000 entries (≤ 1 ms), and a
//! known object's answer through HTTP for a 10,000-point cloud (p50 ≤ 50 ms).
//!
//! `cargo bench --bench experience`.
//!
//! The 100,000 descriptors are drawn around the 30 dev objects' real descriptors: each a
//! random mix of two of them, (1 − t)·a + t·b with t uniform in [0, 1], plus Gaussian noise of
//! 0.005 / √49 per value, a noise of norm about 0.005 (a dev rescan lies a median 0.004 from its
//! own object). A table of many objects is a continuum of shapes between those it has seen,
//! not uniform noise in 49 dimensions, where no kd-tree beats a scan.
//!
//! The known answers: a 10,000-point cloud sampled from the dev duck's true mesh is planned
//! and stored once; then fresh 10,000-point samples of the same mesh, rotated and moved, are
//! posted, one at a time, and answered from the table.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::net::SocketAddr;

use criterion::{Criterion, criterion_group, criterion_main};
use graspd::app::{Application, ServeConfig};
use graspd::experience::{ExperienceIndex, StoredExperience};
use graspd::geometry::{Point, PointCloud, surface_sample};
use graspd::io::{PlyEncoding, Precision, write_cloud_ply};
use graspd::planner::{Cancel, PlanOptions, SIMILARITY_THRESHOLD, experience_of, plan};
use nalgebra::{Rotation3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

fn lookup(c: &mut Criterion) {
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let planned: Vec<_> = common::objects()
        .iter()
        .filter_map(|o| {
            let id = o["id"].as_str()?;
            let cloud = common::cloud(&format!("objects/{id}/full.ply"));
            plan(&cloud, &options, &Cancel::new()).ok()
        })
        .collect();
    let entries: Vec<_> = planned
        .iter()
        .filter_map(|p| experience_of(p, 1.0))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let noise = Normal::new(0.0, 0.005 / 7.0).unwrap();
    let table = (0..100_000).map(|i| {
        let a = &entries[rng.random_range(0..entries.len())];
        let b = &entries[rng.random_range(0..entries.len())];
        let t: f64 = rng.random();
        let mut experience = a.clone();
        for (k, x) in experience.descriptor.iter_mut().enumerate() {
            *x = (1.0 - t) * a.descriptor[k] + t * b.descriptor[k] + noise.sample(&mut rng);
        }
        StoredExperience {
            id: i + 1,
            content_hash: String::new(),
            robot_id: None,
            created_at: String::new(),
            successes: 0,
            failures: 0,
            failure_reporters: 0,
            experience,
        }
    });
    let index = ExperienceIndex::new(table);
    let queries: Vec<Vec<f64>> = common::rescans()
        .iter()
        .filter_map(|r| {
            let cloud = common::cloud(r["ply"].as_str()?);
            let plan = plan(&cloud, &options, &Cancel::new()).ok()?;
            Some(plan.analysis.descriptor?.values)
        })
        .collect();
    let mut k = 0;
    c.bench_function("experience/nearest 5 of 100000 (49-D)", |b| {
        b.iter(|| {
            k = (k + 1) % queries.len();
            black_box(index.nearest(&queries[k], 5, SIMILARITY_THRESHOLD))
        })
    });
}

/// A 10,000-point sample of `mesh`, rotated about a random axis and moved.
fn rescan(mesh: &graspd::geometry::TriMesh, seed: u64) -> Vec<u8> {
    let cloud = surface_sample(mesh, 10_000, seed).expect("a mesh with area");
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let axis = Vector3::new(rng.random(), rng.random(), rng.random::<f64>() + 0.1).normalize();
    let rotation = Rotation3::from_axis_angle(
        &nalgebra::Unit::new_normalize(axis),
        rng.random::<f64>() * 6.0,
    );
    let shift = Vector3::new(0.1, -0.2, 0.05);
    let points: Vec<Point> = cloud
        .points()
        .iter()
        .map(|p| rotation * p + shift)
        .collect();
    let cloud = PointCloud::new(points, None).expect("finite");
    write_cloud_ply(&cloud, PlyEncoding::BinaryLittleEndian, Precision::Single)
}

fn known_over_http(c: &mut Criterion) {
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (address, client) = runtime.block_on(async {
        let config = ServeConfig::new(
            SocketAddr::from(([127, 0, 0, 1], 0)),
            dir.path().join("bench.db"),
        );
        let app = Application::build(config).await.expect("server starts");
        let address = app.address();
        tokio::spawn(app.run_until(std::future::pending()));
        (address, reqwest::Client::new())
    });
    let mesh = common::true_mesh("duck");
    let url = format!("http://{address}/v1/grasp");
    let post = |body: Vec<u8>, query: &str| {
        let request = client
            .post(format!("{url}?{query}"))
            .header("content-type", "application/x-ply")
            .body(body);
        runtime.block_on(async {
            let answer: serde_json::Value = request.send().await.unwrap().json().await.unwrap();
            answer
        })
    };
    let first = post(rescan(&mesh, 1), "");
    assert_eq!(first["stored"], true, "the first search is stored");
    let bodies: Vec<Vec<u8>> = (2..22).map(|s| rescan(&mesh, s)).collect();
    for body in &bodies {
        let answer = post(body.clone(), "learn=false");
        assert_eq!(answer["case"], "known", "a rescan of the stored duck");
    }
    let mut k = 0;
    c.bench_function("experience/known answer over HTTP, 10000 points", |b| {
        b.iter(|| {
            k = (k + 1) % bodies.len();
            black_box(post(bodies[k].clone(), "learn=false"))
        })
    });
}

criterion_group! {
    name = experience;
    config = Criterion::default().sample_size(30);
    targets = lookup, known_over_http
}
criterion_main!(experience);
