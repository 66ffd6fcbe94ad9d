//! Spherical mirroring of the mesh vertices (paper III-2, eqs. (6)–(7)).

use crate::geometry::{Point, Real};

/// Mirrors every vertex on the minimal bounding sphere about `center` (the centre of mass).
///
/// eq. (7): d(v) = ‖v − c‖, r = max d(v); eq. (6): v' = v + 2 (r − d)/d (v − c), so that
/// ‖v' − c‖ = 2r − d: the vertices nearest the centre (the core) end up outermost.
/// A vertex exactly at the centre has no direction; it stays where it is (it cannot be on the
/// hull of the mirror images, which all lie at distance ≥ r).
/// Returns one mirror image per vertex, in the same order.
pub fn spherical_mirroring(vertices: &[Point], center: &Point) -> Vec<Point> {
    let r: Real = vertices
        .iter()
        .map(|v| (v - center).norm())
        .fold(0.0, Real::max); // eq. (7)
    vertices
        .iter()
        .map(|v| {
            let d = (v - center).norm();
            if d > 0.0 {
                v + (v - center) * (2.0 * (r - d) / d) // eq. (6)
            } else {
                *v
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_images_lie_at_twice_the_radius_less_the_distance() {
        let c = Point::new(1.0, 2.0, 3.0);
        let vertices = [
            Point::new(1.0, 2.0, 5.0),
            Point::new(1.5, 2.0, 3.0),
            Point::new(1.0, 1.0, 3.0),
        ];
        let mirrored = spherical_mirroring(&vertices, &c);
        for (v, m) in vertices.iter().zip(&mirrored) {
            let d = (v - c).norm();
            assert!(((m - c).norm() - (4.0 - d)).abs() < 1e-12); // r = 2
            assert!((m - c).normalize().dot(&(v - c).normalize()) > 1.0 - 1e-12);
        }
    }
}
