//! How much of a mesh its points support (issue 30; `docs/method.md`, *Mesh*, "Supported
//! area"): the fraction of its area on faces whose centre lies within a few point spacings
//! of a measured point.
//!
//! Mesh confidence ([`super::confidence`]) asks whether every point lies on the mesh. A mesh
//! can pass that and still be wrong: when a thin wall's two faces are closer than the noise,
//! the labelling can close the wall over the hollow beside it, and every point still lies on
//! some face. The faces of that lid reach across a region where no point was measured. A
//! face of a mesh that follows its points lies within about one sample spacing of a point;
//! a face whose centre is farther than [`SUPPORT_REACH`] spacings from every point is the
//! labelling's guess.

use kiddo::SquaredEuclidean;

use crate::geometry::{Point, Real, TriMesh, kd_tree};

/// How far from a face's centre, in point spacings, a measured point supports it. Measured
/// (`tests/thin_walls.rs`, and the dev set's clouds and rescans): at 5 spacings every dev
/// cloud's mesh has at most 10.8 % of its area unsupported (the noisy differential carrier,
/// whose volume is within 4 %), the next 3.1 %; the noisy thin-walled trays, channels,
/// brackets and unions at 2 mm walls, whose volumes swelled by 200–650 %, have 20–32 %.
pub const SUPPORT_REACH: Real = 5.0;

/// The fraction of `mesh`'s area on faces whose centre lies within `reach` metres of one of
/// `points`; 1 for a mesh without area, 0 without points.
pub fn supported_area(mesh: &TriMesh, points: &[Point], reach: Real) -> Real {
    let total = mesh.surface_area();
    if total.is_nan() || total <= 0.0 {
        return 1.0;
    }
    if points.is_empty() {
        return 0.0;
    }
    let tree = kd_tree(points);
    let unsupported: Real = (0..mesh.faces.len())
        .filter(|&f| {
            let c = mesh.face_center(f);
            let nearest = (tree.query(&[c.x, c.y, c.z]))
                .nearest_one::<SquaredEuclidean<f64>>()
                .execute();
            nearest.distance > reach * reach
        })
        .map(|f| 0.5 * mesh.face_normal_scaled(f).norm())
        .sum();
    (1.0 - unsupported / total).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit cube's surface sampled on a grid of `step`, without the top face when
    /// `open_top`.
    fn cube_samples(step: Real, open_top: bool) -> Vec<Point> {
        let n = (1.0 / step).round() as usize;
        let mut points = Vec::new();
        for i in 0..=n {
            for j in 0..=n {
                let (u, v) = (i as Real * step, j as Real * step);
                points.extend([
                    Point::new(u, v, 0.0),
                    Point::new(u, 0.0, v),
                    Point::new(u, 1.0, v),
                    Point::new(0.0, u, v),
                    Point::new(1.0, u, v),
                ]);
                if !open_top {
                    points.push(Point::new(u, v, 1.0));
                }
            }
        }
        points
    }

    #[test]
    fn a_face_with_no_point_near_its_centre_is_unsupported() {
        // The cube's two triangles a face: each centre lies on the face, a sixth of the
        // diagonal from the corner the two share.
        let cube = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 1.0));
        let reach = 0.05;
        assert_eq!(
            supported_area(&cube, &cube_samples(0.02, false), reach),
            1.0
        );
        // No point on the top: its two triangles, a sixth of the area, are unsupported.
        let open = supported_area(&cube, &cube_samples(0.02, true), reach);
        assert!((open - 5.0 / 6.0).abs() < 1e-9, "{open}");
        assert_eq!(supported_area(&cube, &[], reach), 0.0);
    }
}
