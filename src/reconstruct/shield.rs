//! Shield points: a sphere of points around the cloud (Robust Crust's bounding "shield").
//!
//! With them every sample's Voronoi cell is bounded, so each sample has finite poles, and every
//! tetrahedron that uses a shield point lies outside the object.

use crate::geometry::{Point, Real, Vector};

/// `count` points spread evenly (a Fibonacci lattice) on a sphere about the centre of the
/// cloud's bounding box, with twice the radius of the box's circumsphere.
pub fn shield(samples: &[Point], count: usize) -> Vec<Point> {
    let (lo, hi) = crate::geometry::bounding_box(samples);
    let center = Point::from((lo.coords + hi.coords) / 2.0);
    let radius = (hi - lo).norm().max(1e-9); // twice the half-diagonal
    let golden = std::f64::consts::PI * (3.0 - (5.0 as Real).sqrt());
    (0..count)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as Real + 0.5) / count as Real;
            let r = (1.0 - z * z).sqrt();
            let phi = golden * i as Real;
            center + radius * Vector::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect()
}
