//! Issue 2's benchmarks: `analyze` of a 10,000-point cloud end to end (≤ 100 ms median; the
//! paper needed about 4.3 s for these stages), and meshing 2,000 points (≤ 30 ms), with the
//! Delaunay tetrahedralization alone, five points removed from it in place (with the rebuild it
//! replaced beside it), and the convex hull of 10,000 points (with parry's, which ours
//! replaced, beside it, and the widening by the normals), a noisy mesh moved onto its points,
//! the mesh's supported area and the points on thin walls, and meshing with creases put back
//! and inflated as thin solids (issue 30); and issue 5's whole
//! grasp for 10,000-point clouds.
//! Run with `cargo bench --bench analyze`.
//!
//! The clouds are drawn uniformly from the dev duck's and the dev mug's true meshes
//! (`tests/data/objects/*/mesh.ply`), with normals, as the holdout's 10,000-point clouds are;
//! also without them, and with noise (`tests/common::noisy_copy`).

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use graspd::cloud::{
    SmoothOptions, THIN_WALL_QUERIES, THIN_WALL_REACH, smooth, thin_wall_fraction,
};
use graspd::geometry::{
    Delaunay3, NormalHullOptions, Point, PointCloud, convex_hull, convex_hull_with_sources,
    normal_hull, point_spacing, surface_sample,
};
use graspd::planner::{AnalyzeOptions, Cancel, PlanOptions, analyze, plan};
use graspd::reconstruct::{
    ReconstructOptions, SUPPORT_REACH, Tetrahedralization, UnbiasOptions, reconstruct,
    supported_area, unbias,
};

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("analyze");
    group.sample_size(30);
    for id in ["duck", "mug"] {
        let mesh = common::true_mesh(id);
        let dense = surface_sample(&mesh, 10_000, 1).expect("a mesh with area");
        // The cloud's hull (docs/method.md, *Hull, convexity and mass properties*): ours, and
        // parry's Quickhull it replaced.
        group.bench_function(format!("hull {id}, 10000 points"), |b| {
            b.iter(|| convex_hull(black_box(dense.points())))
        });
        let parry_points: Vec<parry3d_f64::math::Vector> = dense
            .points()
            .iter()
            .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
            .collect();
        group.bench_function(format!("parry hull {id}, 10000 points"), |b| {
            b.iter(|| parry3d_f64::transformation::try_convex_hull(black_box(&parry_points)))
        });
        // The widening by the samples' tangent planes, on top of the plain hull.
        let (plain, sources) = convex_hull_with_sources(dense.points()).expect("a solid");
        group.bench_function(format!("widened hull {id}, 10000 points"), |b| {
            b.iter(|| {
                normal_hull(
                    black_box(&dense),
                    &plain,
                    &sources,
                    &NormalHullOptions::default(),
                )
            })
        });
        // Without normals (a scan without normal estimation): a first labelling, estimated
        // normals oriented by it, and a second labelling guided by them.
        let bare = PointCloud::new(dense.points().to_vec(), None).expect("a cloud");
        // A depth sensor's noise (the dev set's recipe): smoothed, with the faces of thin walls
        // (the mug's) told apart, before a first labelling and a guided second.
        let diagonal = common::object(id)["bounding_box"]["diagonal"]
            .as_f64()
            .expect("a diagonal");
        let noisy = common::noisy_copy(&dense, diagonal, 1);
        for (cloud, kind) in [
            (&dense, "points"),
            (&bare, "points without normals"),
            (&noisy, "noisy points"),
        ] {
            group.bench_function(format!("analyze {id}, 10000 {kind}"), |b| {
                b.iter(|| analyze(black_box(cloud), &AnalyzeOptions::default(), &Cancel::new()))
            });
        }
        // The noisy mesh moved onto the 10,000 noisy points (within the analysis above).
        let analysis = analyze(&noisy, &AnalyzeOptions::default(), &Cancel::new());
        let mesh = analysis.expect("a noisy mesh").mesh;
        group.bench_function(format!("unbias {id}, 10000 noisy points"), |b| {
            b.iter_batched(
                || mesh.clone(),
                |mut mesh| {
                    let sigma = 0.005 * diagonal;
                    unbias(
                        &mut mesh,
                        black_box(noisy.points()),
                        sigma,
                        &UnbiasOptions::default(),
                    )
                },
                BatchSize::SmallInput,
            )
        });
        // The two checks of a mesh against its points (docs/method.md, *Mesh*): the area near
        // a point, and the points on walls thinner than the samples' spacing.
        let cloud = common::cloud(&format!("objects/{id}/full.ply"));
        let spacing = point_spacing(cloud.points());
        let clean = analyze(&dense, &AnalyzeOptions::default(), &Cancel::new());
        let clean = clean.expect("a mesh").mesh;
        group.bench_function(format!("supported area {id}, 10000 points"), |b| {
            b.iter(|| supported_area(&clean, black_box(dense.points()), SUPPORT_REACH * spacing))
        });
        let normals = dense.normals().expect("samples have normals");
        group.bench_function(format!("thin walls {id}, 10000 points"), |b| {
            b.iter(|| {
                thin_wall_fraction(
                    black_box(dense.points()),
                    normals,
                    THIN_WALL_REACH * spacing,
                    THIN_WALL_QUERIES,
                )
            })
        });
        let noisy = common::cloud(&format!("objects/{id}/noisy.ply"));
        group.bench_function(format!("smooth {id}, 2000 noisy points"), |b| {
            b.iter(|| smooth(black_box(&noisy), &SmoothOptions::default()))
        });
        group.bench_function(format!("mesh {id}, 2000 points"), |b| {
            b.iter(|| reconstruct(black_box(&cloud), &ReconstructOptions::default()))
        });
        let bare = PointCloud::new(cloud.points().to_vec(), None).expect("a cloud");
        group.bench_function(format!("mesh {id}, 2000 points without normals"), |b| {
            b.iter(|| reconstruct(black_box(&bare), &ReconstructOptions::default()))
        });
        // Issue 30's meshings of a cloud with measured normals (docs/method.md, *Mesh*): with
        // its creases put back, and inflated as thin solids (the planner builds the latter
        // beside the former when the walls are thin, on the other core).
        let options = ReconstructOptions::default();
        let measured = cloud.normals().expect("the dev full clouds have normals");
        group.bench_function(format!("mesh {id}, 2000 points, creases put back"), |b| {
            b.iter(|| {
                Tetrahedralization::new(black_box(cloud.points()), &options)
                    .and_then(|t| t.with_creases(measured).surface(Some(measured), &options))
            })
        });
        let offset = THIN_WALL_REACH * spacing / 2.0;
        group.bench_function(
            format!("mesh {id}, 2000 points, inflated as thin solids"),
            |b| {
                b.iter(|| {
                    Tetrahedralization::inflated(
                        black_box(cloud.points()),
                        measured,
                        offset,
                        &options,
                    )
                    .and_then(|t| t.with_creases(measured).surface(Some(measured), &options))
                })
            },
        );
        group.bench_function(format!("delaunay {id}, 2000 points"), |b| {
            b.iter(|| Delaunay3::new(black_box(cloud.points())))
        });
        // Re-closing without five points (as long-face spikes are removed): in place, and
        // rebuilt from the rest as before.
        let tetrahedra = Tetrahedralization::new(cloud.points(), &options).expect("a solid");
        let removed = [100, 500, 900, 1300, 1700];
        let kept: Vec<Point> = (cloud.points().iter().enumerate())
            .filter(|(i, _)| !removed.contains(&(*i as u32)))
            .map(|(_, p)| *p)
            .collect();
        group.bench_function(format!("without 5 of {id}'s 2000 points, in place"), |b| {
            b.iter(|| tetrahedra.without(black_box(&removed)))
        });
        group.bench_function(format!("without 5 of {id}'s 2000 points, rebuilt"), |b| {
            b.iter(|| Tetrahedralization::new(black_box(&kept), &options))
        });
    }
    // Issue 5: the whole grasp (analysis, segmentation, triplet search, hand) for a
    // 10,000-point convex object (≤ 150 ms) and a complex one (≤ 400 ms).
    for id in ["prim_capsule", "duck"] {
        let dense = surface_sample(&common::true_mesh(id), 10_000, 1).expect("a mesh with area");
        group.bench_function(format!("grasp {id}, 10000 points"), |b| {
            b.iter(|| plan(black_box(&dense), &PlanOptions::default(), &Cancel::new()))
        });
    }
    group.finish();
}

criterion_group!(analyze_benches, benches);
criterion_main!(analyze_benches);
