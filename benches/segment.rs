//! Issue 3's benchmark: segmentation of a 2,000-vertex complex mesh (≤ 150 ms median; the
//! paper needed 6.4 s). Run with `cargo bench --bench segment`.
//!
//! The meshes are the dev duck's (2,108 vertices, convexity 0.79) and teddy's (1,808
//! vertices, convexity 0.64) true meshes, `tests/data/objects/*/mesh.ply`; the mass
//! properties and the convexity are computed once, outside the timing, as the planner hands
//! them over.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use graspd::geometry::{MassProperties, convex_hull};
use graspd::segment::{SegmentOptions, segment};

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("segment");
    group.sample_size(30);
    for id in ["duck", "teddy"] {
        let mesh = common::true_mesh(id);
        let mass = MassProperties::of(&mesh).expect("a closed mesh");
        let hull = convex_hull(&mesh.vertices).expect("a solid");
        let convexity = mass.volume / MassProperties::of(&hull).expect("a hull").volume;
        group.bench_function(
            format!("segment {id}, {} vertices", mesh.vertices.len()),
            |b| {
                b.iter(|| {
                    segment(
                        black_box(&mesh),
                        &mass,
                        convexity,
                        &SegmentOptions::default(),
                    )
                })
            },
        );
    }
    group.finish();
}

criterion_group!(segment_benches, benches);
criterion_main!(segment_benches);
