//! An oriented plane in the cloud's frame: the support plane of a scene, a mirror plane of a
//! completion.

use super::{Point, Real, Vector};

/// The plane `normal · x + offset = 0`, with `normal` a unit vector; its positive side is the
/// one `normal` points to (for a support plane, the object's side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    normal: Vector,
    offset: Real,
}

impl Plane {
    /// The plane `a x + b y + c z + d = 0`, scaled so that (a, b, c) is a unit vector; `None`
    /// when a coefficient is not finite or (a, b, c) is (near) zero.
    pub fn from_coefficients([a, b, c, d]: [Real; 4]) -> Option<Self> {
        let normal = Vector::new(a, b, c);
        let length = normal.norm();
        let finite = [a, b, c, d].iter().all(|v| v.is_finite());
        (finite && length > 1e-12).then(|| Self {
            normal: normal / length,
            offset: d / length,
        })
    }

    /// The plane through `point` with the (not necessarily unit) `normal`; `None` when the
    /// normal is (near) zero or not finite.
    pub fn through(point: &Point, normal: &Vector) -> Option<Self> {
        let n = normal.try_normalize(1e-12)?;
        Self::from_coefficients([n.x, n.y, n.z, -n.dot(&point.coords)])
    }

    /// The unit normal, pointing to the positive side.
    pub fn normal(&self) -> Vector {
        self.normal
    }

    /// `d` of `n · x + d = 0`.
    pub fn offset(&self) -> Real {
        self.offset
    }

    /// `[a, b, c, d]` with (a, b, c) the unit normal, as the HTTP contract writes a plane.
    pub fn coefficients(&self) -> [Real; 4] {
        [self.normal.x, self.normal.y, self.normal.z, self.offset]
    }

    /// Signed distance of `p` from the plane, positive on the normal's side.
    pub fn signed_distance(&self, p: &Point) -> Real {
        self.normal.dot(&p.coords) + self.offset
    }

    /// The foot of the perpendicular from `p` on the plane.
    pub fn project(&self, p: &Point) -> Point {
        p - self.normal * self.signed_distance(p)
    }

    /// The mirror image of `p` in the plane.
    pub fn reflect(&self, p: &Point) -> Point {
        p - self.normal * (2.0 * self.signed_distance(p))
    }

    /// The mirror image of the direction `v` in the plane.
    pub fn reflect_vector(&self, v: &Vector) -> Vector {
        v - self.normal * (2.0 * self.normal.dot(v))
    }

    /// The plane moved by `distance` along its normal; `None` when `distance` is not finite.
    pub fn shifted(&self, distance: Real) -> Option<Self> {
        distance.is_finite().then_some(Self {
            normal: self.normal,
            offset: self.offset - distance,
        })
    }

    /// The same plane with its sides swapped.
    pub fn flipped(&self) -> Self {
        Self {
            normal: -self.normal,
            offset: -self.offset,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_are_normalised_and_distances_signed() {
        let plane = Plane::from_coefficients([0.0, 0.0, 2.0, -1.0]).expect("a plane");
        assert_eq!(plane.coefficients(), [0.0, 0.0, 1.0, -0.5]);
        assert!((plane.signed_distance(&Point::new(3.0, 1.0, 2.0)) - 1.5).abs() < 1e-12);
        assert!((plane.flipped().signed_distance(&Point::new(0.0, 0.0, 0.0)) - 0.5).abs() < 1e-12);
        let mirrored = plane.reflect(&Point::new(1.0, 2.0, 1.0));
        assert!((mirrored - Point::new(1.0, 2.0, 0.0)).norm() < 1e-12);
        assert!(
            (plane.project(&Point::new(1.0, 2.0, 4.0)) - Point::new(1.0, 2.0, 0.5)).norm() < 1e-12
        );
    }

    #[test]
    fn a_degenerate_normal_is_no_plane() {
        assert!(Plane::from_coefficients([0.0, 0.0, 0.0, 1.0]).is_none());
        assert!(Plane::from_coefficients([Real::NAN, 0.0, 1.0, 0.0]).is_none());
        assert!(Plane::through(&Point::origin(), &Vector::zeros()).is_none());
    }
}
