//! The 3-D Zernike descriptor (issue #4, SPEC step 10) against the reference values in
//! `tests/data/index.json`, under rescan transforms, and checked for exactness.

mod common;

use graspd::descriptor::{
    Complex, Descriptor, DescriptorError, DescriptorOptions, GeometricMoments, UnitBall, VoxelGrid, ZernikeMoments,
    describe, distance, invariant_indices, invariants, relative_distance, voxelize, zernike_polynomial,
};
use graspd::geometry::{MassProperties, Point, Real, TriMesh, Vector};
use nalgebra::{Matrix3, Rotation3};
use serde_json::Value;

fn reference(record: &Value) -> Descriptor {
    Descriptor { values: common::numbers(&record["zernike"]["values"]) }
}

fn median(values: &[Real]) -> Real {
    let mut sorted = values.to_vec();
    sorted.sort_by(Real::total_cmp);
    let n = sorted.len();
    if n % 2 == 1 { sorted[n / 2] } else { 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]) }
}

/// `p ↦ scale · R p + t`, as `rescans[].transform` states it.
fn transformed(mesh: &TriMesh, transform: &Value) -> TriMesh {
    let scale = transform["scale"].as_f64().expect("scale");
    let rows: Vec<Vec<Real>> = transform["rotation"].as_array().expect("rotation").iter().map(common::numbers).collect();
    let rotation = Matrix3::from_fn(|i, j| rows[i][j]);
    let translation = Vector::from_vec(common::numbers(&transform["translation"]));
    let vertices = mesh.vertices.iter().map(|p| Point::from(scale * (rotation * p.coords) + translation)).collect();
    TriMesh::new(vertices, mesh.faces.clone())
}

fn descriptor_of(mesh: &TriMesh) -> Descriptor {
    describe(mesh, &DescriptorOptions::default()).expect("a closed mesh has a descriptor")
}

#[test]
fn true_meshes_match_the_reference_descriptors_within_two_percent() {
    let mut errors = Vec::new();
    println!("{:<18} {:>9}  {:>8} {:>8}", "object", "rel.err", "F00", "ref F00");
    for object in common::objects() {
        let id = object["id"].as_str().expect("id");
        let ours = descriptor_of(&common::true_mesh(id));
        let theirs = reference(object);
        assert_eq!(ours.values.len(), 49);
        let error = relative_distance(&ours, &theirs);
        println!("{id:<18} {:>8.3}%  {:>8.5} {:>8.5}", 100.0 * error, ours.values[0], theirs.values[0]);
        errors.push(error);
    }
    let (median, max) = (median(&errors), errors.iter().copied().fold(0.0, Real::max));
    println!("median {:.3} %, max {:.3} %", 100.0 * median, 100.0 * max);
    assert!(max <= 0.02, "largest relative error {max}");
}
