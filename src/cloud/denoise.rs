//! Denoising (paper II-A, `SPEC.md` step 3).
//!
//! Before meshing: dᵢ is the sum of the distances from point i to its 10 nearest neighbours;
//! points with dᵢ > 3·mean(d) are isolated, and they are removed unless nearly every point is
//! (r = n_iso / n ≥ 0.99, where "isolated" means nothing). After meshing: faces whose perimeter
//! exceeds twice the mean are the long faces that link residual noise to the surface.

use std::num::NonZero;

use kiddo::SquaredEuclidean;
use rayon::prelude::*;

use crate::geometry::{PointCloud, Real, TriMesh, kd_tree};

/// Parameters of the denoising; the defaults are the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct DenoiseOptions {
    /// Neighbours whose distances are summed (default 10).
    pub neighbours: usize,
    /// A point is isolated when its sum exceeds this multiple of the mean (default 3).
    pub isolation_factor: Real,
    /// Isolated points are removed only while they are fewer than this fraction (default 0.99).
    pub max_isolated_ratio: Real,
}

impl Default for DenoiseOptions {
    fn default() -> Self {
        Self {
            neighbours: 10,
            isolation_factor: 3.0,
            max_isolated_ratio: 0.99,
        }
    }
}

/// The cloud without its isolated points, and how many were removed.
pub fn denoise(cloud: &PointCloud, options: &DenoiseOptions) -> (PointCloud, usize) {
    let k = options.neighbours.min(cloud.len().saturating_sub(1));
    let Some(k) = NonZero::new(k) else {
        return (cloud.clone(), 0);
    };
    let tree = kd_tree(cloud.points());
    let with_self = k.saturating_add(1);
    // Each point's query is independent: in parallel (the order of the answers is kept).
    let sums: Vec<Real> = cloud
        .points()
        .par_iter()
        .map(|p| {
            tree.query(&[p.x, p.y, p.z])
                .nearest_n::<SquaredEuclidean<f64>>(with_self)
                .execute()
                .iter()
                .map(|n| n.distance.sqrt())
                .sum()
        })
        .collect();
    let mean = sums.iter().sum::<Real>() / sums.len() as Real;
    let keep: Vec<usize> = (0..sums.len())
        .filter(|&i| sums[i] <= options.isolation_factor * mean)
        .collect();
    let isolated = sums.len() - keep.len();
    let ratio = isolated as Real / sums.len() as Real;
    if isolated == 0 || ratio >= options.max_isolated_ratio || keep.is_empty() {
        return (cloud.clone(), 0);
    }
    (cloud.select(&keep), isolated)
}

/// The vertices of `mesh` all of whose faces are long (perimeter over twice the mean): points
/// that residual noise linked to the surface by long edges, to be removed before the mesh is
/// built again (paper II-A: delete the long faces, then re-close).
pub fn long_face_vertices(mesh: &TriMesh) -> Vec<u32> {
    if mesh.faces.is_empty() {
        return Vec::new();
    }
    let perimeters: Vec<Real> = (0..mesh.faces.len())
        .map(|f| mesh.face_perimeter(f))
        .collect();
    let mean = perimeters.iter().sum::<Real>() / perimeters.len() as Real;
    let mut short = vec![false; mesh.vertices.len()];
    let mut used = vec![false; mesh.vertices.len()];
    for (face, &perimeter) in mesh.faces.iter().zip(&perimeters) {
        for &v in face {
            used[v as usize] = true;
            short[v as usize] |= perimeter <= 2.0 * mean;
        }
    }
    (0..mesh.vertices.len() as u32)
        .filter(|&v| used[v as usize] && !short[v as usize])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point;

    #[test]
    fn far_outliers_are_removed_and_the_surface_kept() {
        let mut points: Vec<Point> = (0..400)
            .map(|i| Point::new((i % 20) as Real, (i / 20) as Real, 0.0))
            .collect();
        points.push(Point::new(100.0, 100.0, 100.0));
        points.push(Point::new(-80.0, 50.0, 30.0));
        let cloud = PointCloud::new(points, None).unwrap();
        let (clean, removed) = denoise(&cloud, &DenoiseOptions::default());
        assert_eq!(removed, 2);
        assert_eq!(clean.len(), 400);
        assert!(clean.points().iter().all(|p| p.z == 0.0));
    }

    #[test]
    fn a_cloud_of_one_point_is_left_alone() {
        let cloud = PointCloud::new(vec![Point::origin()], None).unwrap();
        assert_eq!(denoise(&cloud, &DenoiseOptions::default()).1, 0);
    }
}
