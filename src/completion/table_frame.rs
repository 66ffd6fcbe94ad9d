//! Coordinates on the support plane: two axes in it and the height above it.

use crate::geometry::{Plane, Point, Real, Vector, perpendicular};

/// An orthonormal frame whose third axis is the support plane's normal (toward the object)
/// and whose origin lies on the plane.
#[derive(Debug, Clone, Copy)]
pub struct TableFrame {
    pub origin: Point,
    pub u: Vector,
    pub v: Vector,
    pub normal: Vector,
}

impl TableFrame {
    /// The frame of `support` with its origin below `centre`.
    pub fn new(support: &Plane, centre: &Point) -> Self {
        let normal = support.normal();
        let u = perpendicular(&normal);
        let v = normal.cross(&u);
        Self {
            origin: support.project(centre),
            u,
            v,
            normal,
        }
    }

    /// `p`'s coordinates on the table and its height above it.
    pub fn local(&self, p: &Point) -> [Real; 3] {
        let d = p - self.origin;
        [d.dot(&self.u), d.dot(&self.v), d.dot(&self.normal)]
    }

    /// The point at table coordinates (x, y) and height h.
    pub fn point(&self, [x, y, h]: [Real; 3]) -> Point {
        self.origin + self.u * x + self.v * y + self.normal * h
    }

    /// The direction at angle `phi` (radians) from `u` in the table.
    pub fn direction(&self, phi: Real) -> Vector {
        self.u * phi.cos() + self.v * phi.sin()
    }
}
