//! One view's measured points moved onto the surface their neighbours outline: the depth noise
//! averaged out and the flying pixels dropped (`docs/method.md`, section "Completion of the
//! unseen side", *Smoothing*).

use std::num::NonZero;

use kiddo::SquaredEuclidean;
use rayon::prelude::*;

use crate::geometry::{Point, Real, fit_plane, kd_tree};

/// The points of one view, smoothed, with how many were dropped as flying pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Smoothed {
    pub points: Vec<Point>,
    pub dropped: usize,
}

/// Each point of `view` projected on the least-squares plane of its `k` nearest neighbours
/// (itself left out); a point farther from that plane than `outlier` metres is a flying pixel
/// and dropped. Fewer than `k + 1` points are returned as they are.
pub fn smooth_surface(view: &[Point], k: usize, outlier: Real) -> Smoothed {
    let Some(count) = NonZero::new(k + 1).filter(|_| k >= 3 && view.len() > k) else {
        return Smoothed {
            points: view.to_vec(),
            dropped: 0,
        };
    };
    let tree = kd_tree(view);
    let moved: Vec<Option<Point>> = view
        .par_iter()
        .map(|p| {
            let found = (tree.query(&[p.x, p.y, p.z]))
                .nearest_n::<SquaredEuclidean<f64>>(count)
                .execute();
            let neighbours: Vec<Point> = (found.iter())
                .map(|n| view[n.item as usize])
                .filter(|q| q != p)
                .collect();
            let fit = fit_plane(&neighbours)?;
            let offset = (p - fit.centroid).dot(&fit.normal);
            (offset.abs() <= outlier).then(|| p - fit.normal * offset)
        })
        .collect();
    let points: Vec<Point> = moved.iter().flatten().copied().collect();
    Smoothed {
        dropped: view.len() - points.len(),
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, Normal};

    fn rms_height(points: &[Point]) -> Real {
        let n = points.len() as Real;
        (points.iter().map(|p| p.z * p.z).sum::<Real>() / n).sqrt()
    }

    #[test]
    fn noise_on_a_plane_is_averaged_and_a_flying_pixel_dropped() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let normal = Normal::new(0.0, 0.0015).expect("a deviation");
        let mut points: Vec<Point> = (0..50)
            .flat_map(|i| (0..50).map(move |j| (i, j)))
            .map(|(i, j)| {
                Point::new(
                    i as Real * 0.002,
                    j as Real * 0.002,
                    normal.sample(&mut rng),
                )
            })
            .collect();
        let before = rms_height(&points);
        points.push(Point::new(0.05, 0.05, -0.03));
        let smoothed = smooth_surface(&points, 20, 0.006);
        assert_eq!(smoothed.dropped, 1);
        let after = rms_height(&smoothed.points);
        assert!(after < 0.35 * before, "rms {before} → {after}");
    }

    #[test]
    fn too_few_points_are_kept_as_they_are() {
        let points = [Point::origin(), Point::new(0.01, 0.0, 0.0)];
        let smoothed = smooth_surface(&points, 20, 0.006);
        assert_eq!(smoothed.points, points);
    }
}
