//! The convex hull of the core and the scale at which it holds a point.

use crate::geometry::{HullError, MassProperties, Point, Real, TriMesh, Vector, convex_hull};

/// The convex hull of the core vertices as face planes, with the point it is scaled about.
#[derive(Debug, Clone)]
pub struct CoreHull {
    /// The hull as a closed outward mesh, metres.
    pub mesh: TriMesh,
    /// The centre of scaling: the centroid of the hull solid. It is used rather than the
    /// object's centre of mass because it is always inside the hull (the centre of mass of a
    /// mug or a torus need not be), so scaling by s ≥ 1 only ever grows the hull.
    pub center: Point,
    /// One entry per hull face, [n / h, ε / h]: n the face's outward unit normal, h = n · (p −
    /// center) > 0 the offset of its plane from the centre, and ε (1e-9 of the largest
    /// offset) how far outside a face plane a point may be and still count as on it.
    gauge: Vec<[Real; 4]>,
}

impl CoreHull {
    /// The hull of `points` (the core vertices).
    pub fn new(points: &[Point]) -> Result<Self, HullError> {
        let mesh = convex_hull(points)?;
        let center = MassProperties::of(&mesh)
            .map(|m| m.center_of_mass)
            .ok_or(HullError::Flat)?;
        let planes: Vec<(Vector, Real)> = (0..mesh.faces.len())
            .filter_map(|f| {
                let n = mesh.face_normal_scaled(f);
                let len = n.norm();
                (len > 0.0).then(|| {
                    let n = n / len;
                    (n, n.dot(&(mesh.face_center(f) - center)))
                })
            })
            .collect();
        let tolerance = 1e-9 * planes.iter().map(|(_, h)| *h).fold(0.0, Real::max);
        let gauge = planes
            .iter()
            .map(|(n, h)| {
                let m = n / *h;
                [m.x, m.y, m.z, tolerance / h]
            })
            .collect();
        Ok(Self {
            mesh,
            center,
            gauge,
        })
    }

    /// The least scale at which the hull, scaled about [`center`](Self::center), holds `p`:
    /// the hull is convex, so p is inside at scale s when it is behind every scaled face plane,
    /// n · (p − center) ≤ s·h, and the least such s is the largest n · (p − center) / h. A
    /// point on a face plane (the centroid of a mesh face that lies in a hull face) reaches 1,
    /// whichever way it was rounded. Cut trials compare this with their scale, so the planes
    /// are visited once per point, not once per trial.
    ///
    /// Four running maxima, over every fourth plane each, so that the processor overlaps the
    /// comparisons (a single running maximum waits on each one): the segmentation of the dev
    /// duck, whose time this loop dominated, 31 → 23.5 ms.
    pub fn reach(&self, p: &Point) -> Real {
        let q = p - self.center;
        let height = |[x, y, z, e]: &[Real; 4]| x * q.x + y * q.y + z * q.z - e;
        let mut most = [Real::NEG_INFINITY; 4];
        let quads = self.gauge.chunks_exact(4);
        for plane in quads.remainder() {
            most[0] = most[0].max(height(plane));
        }
        for quad in quads {
            for (most, plane) in most.iter_mut().zip(quad) {
                let h = height(plane);
                if h > *most {
                    *most = h;
                }
            }
        }
        most.into_iter().fold(Real::NEG_INFINITY, Real::max)
    }
}

#[cfg(test)]
mod tests {
    use super::super::close_part::tests::cube;
    use super::*;

    #[test]
    fn a_point_twice_as_far_as_a_face_needs_the_hull_doubled() {
        let hull = CoreHull::new(&cube().vertices).unwrap();
        assert!((hull.center - Point::new(0.5, 0.5, 0.5)).norm() < 1e-12);
        let reach = |x, y, z| hull.reach(&Point::new(x, y, z));
        assert!((reach(1.5, 0.5, 0.5) - 2.0).abs() < 1e-8);
        assert!((reach(0.5, -0.25, 0.5) - 1.5).abs() < 1e-8);
        // On a face: inside at scale 1, however it rounds; the centre is inside at any scale.
        assert!(reach(1.0, 0.3, 0.7) <= 1.0);
        assert!(reach(0.5, 0.5, 0.5) <= 0.0);
    }

    #[test]
    fn the_reach_is_the_largest_plane_height() {
        // A hull of many faces (301 points spread on a sphere, all of them its vertices, so
        // 598 faces), against one plain maximum.
        let points: Vec<Point> = (0..301)
            .map(|i| {
                let (t, f) = (i as Real * 2.399_963, (i as Real + 0.5) / 301.0);
                let (z, r) = (1.0 - 2.0 * f, (1.0 - (1.0 - 2.0 * f).powi(2)).sqrt());
                Point::new(r * t.cos(), r * t.sin(), z)
            })
            .collect();
        let hull = CoreHull::new(&points).unwrap();
        assert!(
            !hull.gauge.len().is_multiple_of(4),
            "the remainder is exercised"
        );
        // Points in scattered directions, and one out along each plane's own normal (where
        // that plane is the highest, whichever of the four maxima or the remainder holds it).
        let scattered = (0..200).map(|i| {
            let s = i as Real;
            Point::new((s * 0.37).sin(), (s * 0.71).cos(), (s * 1.13).sin()) * 2.0
        });
        let along_normals = hull.gauge.iter().map(|[x, y, z, _]| {
            let m = Vector::new(*x, *y, *z);
            hull.center + m * (2.0 / m.norm_squared())
        });
        for p in scattered.chain(along_normals) {
            let q = p - hull.center;
            let plain = (hull.gauge.iter())
                .map(|[x, y, z, e]| x * q.x + y * q.y + z * q.z - e)
                .fold(Real::NEG_INFINITY, Real::max);
            assert_eq!(hull.reach(&p), plain);
        }
    }
}
