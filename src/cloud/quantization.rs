//! Clouds whose coordinates lie on a grid: a file written with few decimals (`%.3f` metres is
//! a 1 mm grid), or a sensor's fixed-point output.
//!
//! Not in the paper. Rounding moves each point by up to half the grid step, in terraces the
//! noise probe does not see: a point's few nearest neighbours lie on one terrace, flat, so the
//! cloud passes for clean, and the crust, which takes the points as lying on the surface,
//! meshes the staircase. On the dev objects' 10,000-point samples without normals, rounded to
//! a step of 0.7 of the decimation radius (eq. (1); 1.4 mm on the 10 cm duck), 22 of 30
//! fell outside 3 % of their volume, down to -30 % (at a step of one radius, 28); smoothed
//! as noisy clouds, 3 (the three whose walls are thinner than the grid). Objects outside 3 %
//! by the grid's step (`cargo run --release --example quantized_clouds [normals]`):
//!
//! | step / radius | 0.1 | 0.2 | 0.25 | 0.3 | 0.4 | 0.5 | 0.7 | 1.0 |
//! |---|---|---|---|---|---|---|---|---|
//! | without normals, as clean | 0 | 2 | 2 | 4 | 5 | 6 | 22 | 28 |
//! | without normals, smoothed | 1 | 1 | 1 | 2 | 1 | 2 | 2 | 3 |
//! | with normals, as clean | 0 | 0 | 0 | 0 | 0 | 2 | 5 | 10 |
//! | with normals, smoothed | 0 | 0 | 1 | 0 | 0 | 0 | 0 | 1 |
//!
//! So a cloud is smoothed beyond a step of 0.25 of the radius without normals, 0.65 with:
//! normals, which rounding leaves alone, carry the clean path further. (The limits were
//! chosen before such 10,000-point clouds had their samples smoothed on all their points,
//! when the smoothed rows read 2 2 3 3 3 4 3 2 and 3 3 2 3 3 3 3 3; and before a smoothed
//! cloud's mesh was moved onto its points, 1 0 1 2 1 2 3 3 and 0 0 0 0 0 0 1 1.)

use super::decimate::decimation_radius;
use super::smooth::median;
use super::{DecimateOptions, SmoothOptions};
use crate::geometry::{PointCloud, Real};

/// Points whose coordinates [`grid_step`] looks at, at most.
const SAMPLE_POINTS: usize = 2_000;

/// The step of the grid the cloud's coordinates lie on: along each axis whose values the
/// points share (at least two points a value, on average), the median gap between
/// consecutive distinct values; the largest over those axes (a sensor may round one axis
/// only); 0 when the points lie on no grid.
pub fn grid_step(cloud: &PointCloud) -> Real {
    // Every k-th point, at most SAMPLE_POINTS of them: a grid coarse enough to matter has
    // fewer values than that along each axis, so the sample still shares them.
    let stride = cloud.len().div_ceil(SAMPLE_POINTS).max(1);
    let points: Vec<_> = cloud.points().iter().step_by(stride).collect();
    (0..3)
        .map(|axis| {
            let mut values: Vec<Real> = points.iter().map(|p| p[axis]).collect();
            values.sort_unstable_by(Real::total_cmp);
            values.dedup();
            let gaps: Vec<Real> = values.windows(2).map(|w| w[1] - w[0]).collect();
            match gaps.is_empty() || 2 * values.len() > points.len() {
                true => 0.0,
                false => median(&gaps),
            }
        })
        .fold(0.0, Real::max)
}

/// Whether `cloud`, whose convex hull has area `hull_area`, lies on a grid coarser than the
/// limit of `smooth` ([`SmoothOptions::max_clean_grid`]) times the decimation radius.
pub fn is_coarsely_quantized(
    cloud: &PointCloud,
    hull_area: Real,
    decimate: &DecimateOptions,
    smooth: &SmoothOptions,
) -> bool {
    let limit = match cloud.normals() {
        Some(_) => smooth.max_clean_grid_with_normals,
        None => smooth.max_clean_grid,
    };
    grid_step(cloud) > limit * decimation_radius(hull_area, decimate)
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::Point;

    fn random_cloud(n: usize, step: Option<Real>) -> PointCloud {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let points = (0..n)
            .map(|_| {
                let p = Point::new(rng.random(), rng.random(), rng.random()) * 0.1;
                match step {
                    Some(q) => p.map(|x| (x / q).round() * q),
                    None => p,
                }
            })
            .collect();
        PointCloud::new(points, None).unwrap()
    }

    #[test]
    fn the_grid_step_is_found() {
        for q in [0.0005, 0.001, 0.003] {
            let step = grid_step(&random_cloud(10_000, Some(q)));
            assert!((step / q - 1.0).abs() < 1e-9, "{step} for {q}");
        }
    }

    #[test]
    fn a_cloud_on_no_grid_has_none() {
        let (decimate, smooth) = (DecimateOptions::default(), SmoothOptions::default());
        for n in [100, 10_000] {
            let cloud = random_cloud(n, None);
            assert_eq!(grid_step(&cloud), 0.0);
            assert!(!is_coarsely_quantized(&cloud, 0.06, &decimate, &smooth));
        }
    }

    #[test]
    fn a_grid_finer_than_the_sampling_is_left_to_the_noise_probe() {
        // 10,000 points in a 10 cm cube (decimation radius 3.5 mm by its hull's area) on a
        // 0.1 mm grid, and on a 1 mm one.
        let (decimate, smooth) = (DecimateOptions::default(), SmoothOptions::default());
        let on_coarse_grid = |step| {
            let cloud = random_cloud(10_000, Some(step));
            is_coarsely_quantized(&cloud, 0.06, &decimate, &smooth)
        };
        assert!(!on_coarse_grid(0.0001));
        assert!(on_coarse_grid(0.001));
    }

    #[test]
    fn one_rounded_axis_is_enough() {
        let cloud = random_cloud(10_000, None);
        let points = (cloud.points().iter())
            .map(|p| Point::new(p.x, p.y, (p.z / 0.002).round() * 0.002))
            .collect();
        let step = grid_step(&PointCloud::new(points, None).unwrap());
        assert!((step / 0.002 - 1.0).abs() < 1e-9, "{step}");
    }
}
