//! The least-squares plane of some points: through their centroid, normal along the
//! eigenvector of their covariance with the smallest eigenvalue.

use nalgebra::{Matrix3, SymmetricEigen};

use super::{Point, Real, Vector};

/// A fitted plane and how far the points scatter about it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneFit {
    pub centroid: Point,
    /// Unit normal (its sign is arbitrary).
    pub normal: Vector,
    /// The smallest eigenvalue of the covariance (population normalisation): the mean squared
    /// distance of the points to the plane, m².
    pub variance: Real,
}

/// The least-squares plane of `points`; `None` for fewer than 3.
pub fn fit_plane(points: &[Point]) -> Option<PlaneFit> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as Real;
    let centroid = points.iter().fold(Point::origin(), |c, p| c + p.coords / n);
    let covariance = points.iter().fold(Matrix3::zeros(), |m, p| {
        let d = p - centroid;
        m + d * d.transpose() / n
    });
    let eigen = SymmetricEigen::new(covariance);
    let smallest = (0..3).min_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]))?;
    let normal = eigen.eigenvectors.column(smallest).into_owned();
    (normal.norm() > 0.5).then(|| PlaneFit {
        centroid,
        normal: normal.normalize(),
        variance: eigen.eigenvalues[smallest].max(0.0),
    })
}
