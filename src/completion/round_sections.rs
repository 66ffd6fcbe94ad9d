//! Where the mirror plane of an object with round sections lies: through the centres of the
//! circles its horizontal sections are arcs of. A perspective view sees a round object only up
//! to its rim, in front of the widest section, and the plane the mirrored points' overlap
//! puts near the rim makes the completion too shallow. `docs/method.md`, "Completion of the
//! unseen side", *Round sections*.

use nalgebra::{Matrix3, Vector3};

use super::table_frame::TableFrame;
use crate::geometry::{Plane, Point, Real};

/// Horizontal slices of the points.
const SLICES: usize = 12;
/// Fewest points a slice's circle is fitted to.
const MIN_SLICE_POINTS: usize = 30;
/// Fewest round slices for a correction, and the least fraction of the fitted slices they
/// must be.
const MIN_ROUND_SLICES: usize = 3;
const MIN_ROUND_FRACTION: Real = 0.5;
/// Gauss–Newton steps of the geometric circle fit.
const FIT_STEPS: usize = 10;
/// Residuals beyond this many RMS are left out of the next step (flying pixels, a handle).
const TRIM_RMS: Real = 3.0;

/// A circle fitted to a section, in (lateral, depth) coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Circle {
    centre: [Real; 2],
    radius: Real,
    /// RMS distance of the kept points from the circle.
    rms: Real,
}

/// How far (metres, along `plane`'s normal) the centres of the object's round sections lie
/// from `plane`: each horizontal slice of `points` fitted with a circle (least squares of the
/// distances); a slice is round when the fit's RMS is at most `max_rms` and its radius at
/// most the slice's width. The median centre depth when at least [`MIN_ROUND_SLICES`] slices,
/// and [`MIN_ROUND_FRACTION`] of those fitted, are round; `None` otherwise.
pub fn round_section_offset(
    points: &[Point],
    frame: &TableFrame,
    plane: &Plane,
    max_rms: Real,
) -> Option<Real> {
    let lateral = frame.normal.cross(&plane.normal());
    let coords: Vec<[Real; 3]> = points
        .iter()
        .map(|p| {
            let d = p - frame.origin;
            [
                d.dot(&lateral),
                plane.signed_distance(p),
                d.dot(&frame.normal),
            ]
        })
        .collect();
    let (lo, hi) = (coords.iter()).fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), c| {
        (lo.min(c[2]), hi.max(c[2]))
    });
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let height = (hi - lo) / SLICES as Real;
    let (mut fitted, mut centres) = (0, Vec::with_capacity(SLICES));
    for k in 0..SLICES {
        let (bottom, top) = (lo + k as Real * height, lo + (k + 1) as Real * height);
        let slice: Vec<[Real; 2]> = (coords.iter())
            .filter(|c| c[2] >= bottom && c[2] < top)
            .map(|c| [c[0], c[1]])
            .collect();
        if slice.len() < MIN_SLICE_POINTS {
            continue;
        }
        fitted += 1;
        let width = (slice.iter()).fold((Real::INFINITY, Real::NEG_INFINITY), |(a, b), c| {
            (a.min(c[0]), b.max(c[0]))
        });
        let width = width.1 - width.0;
        if let Some(circle) = fit_circle(&slice)
            && circle.rms <= max_rms
            && circle.radius <= width
        {
            centres.push(circle.centre[1]);
        }
    }
    let round = centres.len();
    if round < MIN_ROUND_SLICES || (round as Real) < MIN_ROUND_FRACTION * fitted as Real {
        return None;
    }
    centres.sort_by(Real::total_cmp);
    Some(centres[round / 2])
}

/// The circle nearest `points` in the least-squares sense of their distances to it: the
/// algebraic fit, then Gauss–Newton steps, each leaving out points beyond [`TRIM_RMS`] RMS.
fn fit_circle(points: &[[Real; 2]]) -> Option<Circle> {
    let n = points.len() as Real;
    let mean = (points.iter()).fold([0.0, 0.0], |m, p| [m[0] + p[0] / n, m[1] + p[1] / n]);
    let local: Vec<[Real; 2]> = (points.iter())
        .map(|p| [p[0] - mean[0], p[1] - mean[1]])
        .collect();
    // Algebraic: x² + y² + D x + E y + F = 0.
    let (mut ata, mut atb) = (Matrix3::<Real>::zeros(), Vector3::<Real>::zeros());
    for [x, y] in &local {
        let row = Vector3::new(*x, *y, 1.0);
        ata += row * row.transpose();
        atb -= row * (x * x + y * y);
    }
    let algebraic = ata.lu().solve(&atb)?;
    let (mut cx, mut cy) = (-0.5 * algebraic[0], -0.5 * algebraic[1]);
    let mut r = (cx * cx + cy * cy - algebraic[2]).max(0.0).sqrt();
    let mut limit = Real::INFINITY;
    let mut rms = Real::INFINITY;
    for _ in 0..FIT_STEPS {
        let (mut jtj, mut jtr) = (Matrix3::<Real>::zeros(), Vector3::<Real>::zeros());
        let (mut sum, mut kept) = (0.0, 0usize);
        for [x, y] in &local {
            let (dx, dy) = (x - cx, y - cy);
            let d = (dx * dx + dy * dy).sqrt();
            let residual = d - r;
            if d <= 0.0 || residual.abs() > limit {
                continue;
            }
            let row = Vector3::new(-dx / d, -dy / d, -1.0);
            jtj += row * row.transpose();
            jtr += row * residual;
            sum += residual * residual;
            kept += 1;
        }
        if kept < 3 {
            return None;
        }
        rms = (sum / kept as Real).sqrt();
        limit = TRIM_RMS * rms.max(1e-9);
        let step = jtj.lu().solve(&-jtr)?;
        cx += step[0];
        cy += step[1];
        r += step[2];
    }
    (cx.is_finite() && cy.is_finite() && r.is_finite() && r > 0.0).then_some(Circle {
        centre: [cx + mean[0], cy + mean[1]],
        radius: r,
        rms,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Vector;

    /// A frame on z = 0 and the vertical plane x = `x0` facing +x.
    fn setup(x0: Real) -> (TableFrame, Plane) {
        let table = Plane::through(&Point::origin(), &Vector::z()).unwrap();
        let frame = TableFrame::new(&table, &Point::origin());
        let plane = Plane::through(&Point::new(x0, 0.0, 0.0), &Vector::x()).unwrap();
        (frame, plane)
    }

    /// Deterministic noise in [−1, 1].
    fn jitter(i: usize) -> Real {
        ((i as Real * 12.9898).sin() * 43_758.545).fract()
    }

    /// The part of a vertical cylinder (axis through the origin, radius `r`) a camera on the
    /// −x axis at distance `d` sees, up to the tangent rays (which touch at x = −r²/d), with
    /// radial noise of amplitude `noise`.
    fn seen_cylinder(r: Real, d: Real, noise: Real) -> Vec<Point> {
        let rim = -r * r / d;
        let mut points = Vec::new();
        for i in 0..400 {
            let a = std::f64::consts::PI * (0.5 + i as Real / 399.0);
            if r * a.cos() > rim {
                continue;
            }
            for k in 0..20 {
                let rr = r + noise * jitter(20 * i + k);
                points.push(Point::new(rr * a.cos(), rr * a.sin(), 0.005 * k as Real));
            }
        }
        points
    }

    #[test]
    fn a_cylinder_seen_in_perspective_is_centred_behind_its_rim() {
        let (r, d) = (0.04, 0.5);
        let (frame, plane) = setup(-r * r / d);
        let points = seen_cylinder(r, d, 1e-3);
        let shift = round_section_offset(&points, &frame, &plane, 1e-3).unwrap();
        assert!(
            (shift - r * r / d).abs() < 0.3e-3,
            "shift {shift}, expected {}",
            r * r / d
        );
    }

    #[test]
    fn a_box_seen_corner_on_has_no_round_sections() {
        // Two faces meeting at the near corner (0, 0), the edges at (a, ±a)·√½.
        let a = 0.05;
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let mut points = Vec::new();
        for i in 0..200 {
            let t = a * i as Real / 199.0;
            for k in 0..20 {
                let z = 0.005 * k as Real;
                points.push(Point::new(t * s, t * s, z));
                points.push(Point::new(t * s, -t * s, z));
            }
        }
        let (frame, plane) = setup(a * s);
        assert_eq!(round_section_offset(&points, &frame, &plane, 1e-3), None);
    }
}
