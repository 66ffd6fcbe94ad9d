//! The circumscribed ball of every tetrahedron: its centre is a Voronoi vertex.

use crate::geometry::{Delaunay3, Point, Real};

/// A tetrahedron's circumscribed ball.
#[derive(Debug, Clone, Copy)]
pub struct Ball {
    pub center: Point,
    pub radius: Real,
}

/// The circumscribed balls of all tetrahedra of `delaunay`, indexed like its `tets`.
///
/// Flat tetrahedra (slivers) have very far centres; their balls are still finite and are
/// compared through [`intersection_cosine`], which stays accurate for them.
pub fn circumspheres(delaunay: &Delaunay3) -> Vec<Ball> {
    (0..delaunay.tets.len())
        .map(|t| {
            let [a, b, c, d] = delaunay.corners(t);
            let (u, v, w) = (b - a, c - a, d - a);
            let denominator = 2.0 * u.dot(&v.cross(&w));
            let offset = (u.norm_squared() * v.cross(&w)
                + v.norm_squared() * w.cross(&u)
                + w.norm_squared() * u.cross(&v))
                / denominator;
            let radius = offset.norm();
            if radius.is_finite() {
                Ball {
                    center: a + offset,
                    radius,
                }
            } else {
                // Exactly flat in floating point: a ball "at infinity" on neither side.
                Ball {
                    center: a,
                    radius: Real::INFINITY,
                }
            }
        })
        .collect()
}

/// The cosine of the angle at which two balls through the same face `[p, q, r]` meet:
/// near 1 when they overlap deeply (the same side of the surface), near −1 when they just
/// touch (a surface face between them).
///
/// Both centres lie on the line through the face's circumcentre `o` along its normal `n`, at
/// signed heights h₁, h₂, and rᵢ² = ρ² + hᵢ² with ρ the face's circumradius, so
/// cos = (ρ² + h₁h₂) / (r₁r₂): no cancellation even for the huge balls of slivers.
pub fn intersection_cosine(face: [Point; 3], a: &Ball, b: &Ball) -> Real {
    let [p, q, r] = face;
    let (u, v) = (q - p, r - p);
    let n = u.cross(&v);
    let n2 = n.norm_squared();
    if n2 == 0.0 {
        return 0.0;
    }
    let o = p + (u.norm_squared() * v.cross(&n) + v.norm_squared() * n.cross(&u)) / (2.0 * n2);
    let rho2 = (p - o).norm_squared();
    let unit = n / n2.sqrt();
    let height = |ball: &Ball| {
        if ball.radius.is_finite() {
            (ball.center - o).dot(&unit)
        } else {
            Real::INFINITY
        }
    };
    let (h1, h2) = (height(a), height(b));
    match (h1.is_finite(), h2.is_finite()) {
        (true, true) => (rho2 + h1 * h2) / ((rho2 + h1 * h1).sqrt() * (rho2 + h2 * h2).sqrt()),
        (true, false) => h1.signum() * h1.abs() / (rho2 + h1 * h1).sqrt(),
        (false, true) => h2.signum() * h2.abs() / (rho2 + h2 * h2).sqrt(),
        (false, false) => 0.0,
    }
}
