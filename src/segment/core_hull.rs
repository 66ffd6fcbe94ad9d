//! The convex hull of the core and the test "inside the hull scaled by s".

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
    /// One plane per hull face: outward unit normal n and offset h = n · (p − center) > 0 of
    /// the face plane from the centre.
    planes: Vec<(Vector, Real)>,
}

impl CoreHull {
    /// The hull of `points` (the core vertices).
    pub fn new(points: &[Point]) -> Result<Self, HullError> {
        let mesh = convex_hull(points)?;
        let center = MassProperties::of(&mesh)
            .map(|m| m.center_of_mass)
            .ok_or(HullError::Flat)?;
        let planes = (0..mesh.faces.len())
            .filter_map(|f| {
                let n = mesh.face_normal_scaled(f);
                let len = n.norm();
                (len > 0.0).then(|| {
                    let n = n / len;
                    (n, n.dot(&(mesh.face_center(f) - center)))
                })
            })
            .collect();
        Ok(Self {
            mesh,
            center,
            planes,
        })
    }

    /// Whether `p` is inside the hull scaled by `scale` about [`center`](Self::center): the hull
    /// is convex, so inside means behind every scaled face plane, n · (p − center) ≤ s·h.
    pub fn contains(&self, p: &Point, scale: Real) -> bool {
        let q = p - self.center;
        self.planes.iter().all(|(n, h)| n.dot(&q) <= scale * h)
    }
}
