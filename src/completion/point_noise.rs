//! The measured points' noise and spacing, from local plane fits.

use std::num::NonZero;

use kiddo::SquaredEuclidean;
use rayon::prelude::*;

use crate::geometry::{Point, Real, fit_plane, kd_tree};

/// Local statistics of a set of measured points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointNoise {
    /// Median over the points of the RMS distance of a point's `k` nearest neighbours to
    /// their least-squares plane, corrected for the plane's three fitted degrees of freedom,
    /// metres.
    pub noise: Real,
    /// Median distance of a point to its nearest neighbour, metres.
    pub spacing: Real,
}

/// At most this many points (every n-th) are fitted: the medians settle long before.
const MAX_FITTED: usize = 2000;

/// The noise and spacing of `points` (at least 4 of them; fewer give zeros), with `k`
/// neighbours per fit (at least 4).
pub fn point_noise(points: &[Point], k: usize) -> PointNoise {
    let k = k.clamp(4, points.len().max(4));
    if points.len() < 4 {
        return PointNoise {
            noise: 0.0,
            spacing: 0.0,
        };
    }
    let tree = kd_tree(points);
    let stride = points.len().div_ceil(MAX_FITTED);
    let Some(count) = NonZero::new(k.min(points.len())) else {
        return PointNoise {
            noise: 0.0,
            spacing: 0.0,
        };
    };
    let fits: Vec<(Real, Real)> = (0..points.len())
        .into_par_iter()
        .step_by(stride)
        .map(|i| {
            let p = points[i];
            let found = (tree.query(&[p.x, p.y, p.z]))
                .nearest_n::<SquaredEuclidean<f64>>(count)
                .execute();
            let nearest = found.get(1).map_or(0.0, |n| n.distance.sqrt());
            let neighbours: Vec<Point> = found.iter().map(|n| points[n.item as usize]).collect();
            (plane_rms(&neighbours), nearest)
        })
        .collect();
    let (mut rms, mut nearest): (Vec<Real>, Vec<Real>) = fits.into_iter().unzip();
    PointNoise {
        noise: median(&mut rms),
        spacing: median(&mut nearest),
    }
}

/// RMS distance of `points` to their least-squares plane, times √(n / (n − 3)).
fn plane_rms(points: &[Point]) -> Real {
    let n = points.len() as Real;
    match fit_plane(points) {
        Some(fit) if points.len() >= 4 => (fit.variance * n / (n - 3.0)).sqrt(),
        _ => 0.0,
    }
}

/// The median of `values` (0 when empty); reorders them.
fn median(values: &mut [Real]) -> Real {
    if values.is_empty() {
        return 0.0;
    }
    let middle = values.len() / 2;
    let (_, m, _) = values.select_nth_unstable_by(middle, Real::total_cmp);
    *m
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, Normal};

    #[test]
    fn a_noisy_grid_measures_its_noise_and_spacing() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let normal = Normal::new(0.0, 0.001).expect("a deviation");
        let points: Vec<Point> = (0..60)
            .flat_map(|i| (0..60).map(move |j| (i, j)))
            .map(|(i, j)| {
                Point::new(
                    i as Real * 0.004,
                    j as Real * 0.004,
                    normal.sample(&mut rng),
                )
            })
            .collect();
        let measured = point_noise(&points, 12);
        assert!(
            (measured.noise - 0.001).abs() < 0.0003,
            "noise {}",
            measured.noise
        );
        assert!(
            (measured.spacing - 0.004).abs() < 0.0008,
            "spacing {}",
            measured.spacing
        );
    }
}
