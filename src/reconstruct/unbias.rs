//! A noisy cloud's mesh moved onto its points (our step after the paper's II-C).
//!
//! The mesh of a noisy cloud interpolates the smoothed samples, and smoothing on quadrics of
//! a few neighbours pulls them inward by about a tenth of the noise: the measured points,
//! whose noise has zero mean about the true surface, lie on average 0.01–0.2 of their
//! deviation outside the mesh of every noisy dev object. That is 1–3 % of most objects'
//! volume, and more on thin walls (the noisy differential carrier lost 6.3 %, its surface
//! 0.17 σ inside its points). The mean signed distance of the points to the mesh measures the
//! offset directly, and the mesh is moved along its normals by it: on the dev noisy clouds,
//! the median volume error went from 1.9 % to 1.2 %, on 10,000-point noisy copies from 1.1 %
//! to 0.2 %.
//!
//! Only where the mesh is thicker than its points' spread is the offset measured and applied:
//! across a thinner wall, a point of one face may lie nearest to the other, and a vertex
//! moved there could cross it. What the offset cannot mend is surface the noise hides: the
//! holes of a plate a few deviations thick come out filled (the servo horn's 35: +5.7 %).

use rayon::prelude::*;

use crate::geometry::{Point, Real, SurfaceRays, TriMesh, Vector};

/// Parameters of [`unbias`].
#[derive(Debug, Clone, PartialEq)]
pub struct UnbiasOptions {
    /// Points farther than this many noise deviations from the mesh are left out of the mean
    /// (default 3: the noise's own tail stays, outliers and missed features do not).
    pub trim: Real,
    /// The offset is measured and applied only where the mesh, behind a point's nearest face
    /// or under a vertex, is at least this many noise deviations thick (default 8: with the
    /// trim of 3, a point of the opposite face is counted only when its noise reaches 5
    /// deviations, once in three million points. At 6 and 4 the dev servo horn's plate, 3
    /// thick, was thickened in more places: +6.6 % and +8.1 %, against +5.7 % at 8 and +5.2 %
    /// unmoved).
    pub min_thickness: Real,
    /// The offset is measured on at most this many points, evenly taken (default 2,000: its
    /// standard error is then about a fiftieth of the noise).
    pub max_points: usize,
}

impl Default for UnbiasOptions {
    fn default() -> Self {
        Self {
            trim: 3.0,
            min_thickness: 8.0,
            max_points: 2_000,
        }
    }
}

/// Moves `mesh`'s vertices along their normals by the mean signed distance of `points`
/// (measured, noise `noise`) to it, where it is thick enough (see the module's text), and
/// returns that offset: positive when the points lay outside. Nothing moves when no point
/// is measured, or when `noise` is not positive.
pub fn unbias(mesh: &mut TriMesh, points: &[Point], noise: Real, options: &UnbiasOptions) -> Real {
    if noise <= 0.0 || points.is_empty() {
        return 0.0;
    }
    let Ok(rays) = SurfaceRays::new(mesh) else {
        return 0.0;
    };
    let reach = options.min_thickness * noise;
    let thick = |at: &Point, normal: &Vector| !rays.blocked(at, &(at - normal * reach));
    let step = points.len().div_ceil(options.max_points.max(1));
    let offsets: Vec<Real> = (points.par_iter().step_by(step))
        .filter_map(|p| {
            let (q, face) = rays.nearest(p);
            let normal = rays.normal(face);
            let offset = (p - q).dot(&normal);
            (offset.abs() <= options.trim * noise && thick(&q, &normal)).then_some(offset)
        })
        .collect();
    if offsets.is_empty() {
        return 0.0;
    }
    let offset = offsets.iter().sum::<Real>() / offsets.len() as Real;
    let normals = mesh.vertex_normals();
    (mesh.vertices.par_iter_mut().zip(&normals)).for_each(|(v, n)| {
        if let Some(n) = n.try_normalize(0.0)
            && thick(v, &n)
        {
            *v += n * offset;
        }
    });
    offset
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cloud::testing::jittered;
    use crate::geometry::{MassProperties, convex_hull, surface_sample};

    /// A closed mesh of the unit sphere: the hull of 400 points spread over it.
    fn sphere() -> TriMesh {
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let points: Vec<Point> = (0..400)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as Real + 0.5) / 400.0;
                let r = (1.0 - z * z).sqrt();
                let phi = golden * i as Real;
                Point::new(r * phi.cos(), r * phi.sin(), z)
            })
            .collect();
        convex_hull(&points).unwrap()
    }

    /// Points on `mesh`, `offset` outside it along the faces' normals, with noise `sigma` on
    /// every coordinate.
    fn measured(mesh: &TriMesh, offset: Real, sigma: Real) -> Vec<Point> {
        let sample = surface_sample(mesh, 4_000, 1).unwrap();
        let normals = sample.normals().unwrap();
        let lifted: Vec<Point> = (sample.points().iter().zip(normals))
            .map(|(p, n)| p + n * offset)
            .collect();
        jittered(&lifted, sigma, 2)
    }

    #[test]
    fn a_mesh_inside_its_noisy_points_is_moved_out_onto_them() {
        let sigma = 0.01;
        let mut mesh = sphere();
        let volume = MassProperties::of(&mesh).unwrap().volume;
        let area = mesh.surface_area();
        let points = measured(&mesh, 0.2 * sigma, sigma);
        let offset = unbias(&mut mesh, &points, sigma, &UnbiasOptions::default());
        // The mean of 2,000 of the points: its standard error is 0.02 σ.
        assert!(
            (offset / sigma - 0.2).abs() < 0.06,
            "offset {:.3} σ",
            offset / sigma
        );
        let grown = MassProperties::of(&mesh).unwrap().volume - volume;
        assert!(
            (grown / (area * offset) - 1.0).abs() < 0.05,
            "{grown} vs {}",
            area * offset
        );

        // Points on the mesh leave it where it is, give or take the mean's error.
        let mut mesh = sphere();
        let points = measured(&mesh, 0.0, sigma);
        let offset = unbias(&mut mesh, &points, sigma, &UnbiasOptions::default());
        assert!(
            offset.abs() < 0.06 * sigma,
            "offset {:.3} σ",
            offset / sigma
        );
    }

    #[test]
    fn walls_thinner_than_the_noise_spread_are_left_alone() {
        // A plate five deviations thick: its faces' points meet within it.
        let sigma = 0.01;
        let plate = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 5.0 * sigma));
        let mut mesh = plate.clone();
        let points = measured(&mesh, 0.5 * sigma, sigma);
        unbias(&mut mesh, &points, sigma, &UnbiasOptions::default());
        assert_eq!(mesh, plate);
        // Nothing is measured without noise, or without points.
        let mut ball = sphere();
        assert_eq!(
            unbias(&mut ball, &points, 0.0, &UnbiasOptions::default()),
            0.0
        );
        assert_eq!(
            unbias(&mut ball, &[], sigma, &UnbiasOptions::default()),
            0.0
        );
        assert_eq!(ball, sphere());
    }
}
