//! Smoothing of noisy clouds: each point is projected onto the plane fitted to its nearest
//! neighbours (principal component analysis), but only when the cloud is noisy.
//!
//! Not in the paper, whose clouds came from meshes. A depth sensor's noise scatters the points
//! into a layer as thick as a fraction of their spacing, and the crust then finds no surface
//! in it. The layer's thickness relative to the spacing tells noise from clean sampling: on a
//! clean surface the neighbours of a point are nearly coplanar (except at edges), in a noisy
//! one they are not.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{Matrix3, SymmetricEigen};
use rayon::prelude::*;

use crate::geometry::{Point, PointCloud, Real, Vector, kd_tree};

/// Parameters of the smoothing.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothOptions {
    /// Neighbours (the point included) that tell noise from clean sampling (default 4: few
    /// enough that they rarely reach across a thin wall sampled on both sides).
    pub probe_neighbours: usize,
    /// The cloud is noisy when the median over points of (thickness / spread) of their
    /// neighbourhoods, √(λ₀/λ₁) of the local covariance, exceeds this (default 0.2: on the
    /// dev set, clean clouds of 2,000 points stay at or below 0.11 and of 800 points at or
    /// below 0.21, thin walls included, while a noise of 0.5 % of the object's size gives
    /// 0.23–0.29; denser clouds move both further apart).
    pub noise_threshold: Real,
    /// Neighbours of the plane each point of a noisy cloud is projected on (default 10, as
    /// the denoising).
    pub plane_neighbours: usize,
}

impl Default for SmoothOptions {
    fn default() -> Self {
        Self {
            probe_neighbours: 4,
            noise_threshold: 0.2,
            plane_neighbours: 10,
        }
    }
}

/// Points whose neighbourhoods the noise probe measures, at most.
const PROBE_POINTS: usize = 2_000;

/// The plane fitted to the `k` nearest neighbours in `points` (indexed by `tree`) of each of
/// `at`: (centroid, unit normal, thickness / spread).
fn local_planes_of(
    at: &[Point],
    points: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    k: NonZero<usize>,
) -> Vec<(Point, Vector, Real)> {
    at.par_iter()
        .map(|p| {
            let neighbours = tree
                .query(&[p.x, p.y, p.z])
                .nearest_n::<SquaredEuclidean<f64>>(k)
                .execute();
            let centroid = neighbours
                .iter()
                .fold(Vector::zeros(), |s, n| s + points[n.item as usize].coords)
                / neighbours.len() as Real;
            let covariance = neighbours.iter().fold(Matrix3::zeros(), |c, n| {
                let d = points[n.item as usize].coords - centroid;
                c + d * d.transpose()
            });
            let eigen = SymmetricEigen::new(covariance);
            let mut order = [0, 1, 2];
            order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
            let (l0, l1) = (
                eigen.eigenvalues[order[0]].max(0.0),
                eigen.eigenvalues[order[1]],
            );
            let ratio = if l1 > 0.0 { (l0 / l1).sqrt() } else { 0.0 };
            (
                Point::from(centroid),
                eigen.eigenvectors.column(order[0]).into_owned(),
                ratio,
            )
        })
        .collect()
}

/// The cloud with every point projected onto its local plane when the cloud is noisy, and
/// whether it was.
pub fn smooth(cloud: &PointCloud, options: &SmoothOptions) -> (PointCloud, bool) {
    let clamp = |k: usize| NonZero::new(k.min(cloud.len()));
    let (Some(probe), Some(plane)) = (
        clamp(options.probe_neighbours),
        clamp(options.plane_neighbours),
    ) else {
        return (cloud.clone(), false);
    };
    if cloud.len() < 4 {
        return (cloud.clone(), false);
    }
    let points = cloud.points();
    let tree = kd_tree(points);
    // The median is estimated on every k-th point, at most PROBE_POINTS of them (its
    // standard error on 2,000 points is far below the margin around the threshold), with the
    // neighbourhoods taken in the whole cloud.
    let stride = points.len().div_ceil(PROBE_POINTS);
    let probed: Vec<Point> = points.iter().step_by(stride).copied().collect();
    let mut ratios: Vec<Real> = local_planes_of(&probed, points, &tree, probe)
        .iter()
        .map(|&(_, _, r)| r)
        .collect();
    let middle = ratios.len() / 2;
    let median = *ratios.select_nth_unstable_by(middle, Real::total_cmp).1;
    if median <= options.noise_threshold {
        return (cloud.clone(), false);
    }
    let planes = local_planes_of(points, points, &tree, plane);
    let projected = points
        .iter()
        .zip(&planes)
        .map(|(p, (c, n, _))| p - n * n.dot(&(p - c)))
        .collect();
    let normals = cloud.normals().map(<[Vector]>::to_vec);
    match PointCloud::new(projected, normals) {
        Ok(smoothed) => (smoothed, true),
        Err(_) => (cloud.clone(), false),
    }
}
