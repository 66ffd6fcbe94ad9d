//! Uniform random points on a mesh's surface, for test clouds and benchmarks.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{PointCloud, TriMesh};

/// `n` points uniform on the surface of `mesh` (area-weighted), with the outward face
/// normals; the same seed gives the same points. `None` for a mesh without area.
pub fn surface_sample(mesh: &TriMesh, n: usize, seed: u64) -> Option<PointCloud> {
    let mut cumulative = Vec::with_capacity(mesh.faces.len());
    let mut total = 0.0;
    for f in 0..mesh.faces.len() {
        total += mesh.face_normal_scaled(f).norm();
        cumulative.push(total);
    }
    if !(total > 0.0) || n == 0 {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut points, mut normals) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        let r = rng.random::<f64>() * total;
        let f = cumulative
            .partition_point(|&c| c < r)
            .min(mesh.faces.len() - 1);
        let [a, b, c] = mesh.triangle(f);
        let (mut u, mut v): (f64, f64) = (rng.random(), rng.random());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        points.push(a + (b - a) * u + (c - a) * v);
        normals.push(mesh.face_normal(f));
    }
    PointCloud::new(points, Some(normals)).ok()
}
