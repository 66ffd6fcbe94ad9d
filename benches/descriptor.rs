//! Voxelisation plus descriptor of a ~2,000-vertex mesh at 64³ / order 12 (issue #4: ≤ 20 ms
//! median on the project machine; the paper: 0.45 s). Run with `cargo bench --bench descriptor`.
//!
//! The mesh is the dev duck's true mesh (`tests/data/objects/duck/mesh.ply`, 2,108 vertices,
//! 4,212 faces).

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use graspd::descriptor::{
    DescriptorOptions, GeometricMoments, Normalisation, UnitBall, ZernikeMoments, describe,
    invariants, voxelize,
};
use graspd::geometry::{MassProperties, Real};

fn descriptor(c: &mut Criterion) {
    let mesh = common::true_mesh("duck");
    let options = DescriptorOptions::default();
    let mut group = c.benchmark_group("descriptor");
    group.bench_function(
        "voxelize + describe, duck 2108 vertices, 64^3, order 12",
        |b| b.iter(|| describe(std::hint::black_box(&mesh), &options)),
    );

    // The stages alone, to see where the time goes.
    let Some(mass) = MassProperties::of(&mesh) else {
        return;
    };
    let rho = mesh
        .vertices
        .iter()
        .map(|v| (v - mass.center_of_mass).norm())
        .fold(0.0, Real::max);
    let pitch = rho / 30.0;
    group.bench_function("voxelize 64^3", |b| {
        b.iter(|| voxelize(&mesh, mass.center_of_mass, pitch, 64))
    });
    let grid = voxelize(&mesh, mass.center_of_mass, pitch, 64);
    let Ok(ball) = UnitBall::of(&grid, Normalisation::Reference) else {
        return;
    };
    group.bench_function("unit ball + geometric moments order 12", |b| {
        b.iter(|| {
            GeometricMoments::of(
                &grid,
                &UnitBall::of(&grid, Normalisation::Reference).unwrap_or(ball),
                12,
            )
        })
    });
    let moments = GeometricMoments::of(&grid, &ball, 12);
    group.bench_function("zernike moments + invariants order 12", |b| {
        b.iter(|| invariants(&ZernikeMoments::from_geometric(&moments)))
    });
    group.finish();
}

criterion_group!(benches, descriptor);
criterion_main!(benches);
