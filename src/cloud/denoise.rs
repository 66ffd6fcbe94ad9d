//! Denoising (paper II-A, `SPEC.md` step 3).
//!
//! Before meshing: dᵢ is the sum of the distances from point i to its 10 nearest neighbours;
//! points with dᵢ > 3·mean(d) are isolated, and they are removed unless nearly every point is
//! (r = n_iso / n ≥ 0.99, where "isolated" means nothing). After meshing: faces whose perimeter
//! exceeds twice the mean are the long faces that link residual noise to the surface.
//!
//! The rule's mean is the whole cloud's, so a region sampled more sparsely than the rest (a
//! merged scan, one view from farther away) is taken for isolated too. Such a region is still
//! a surface: a point of it lies on a flat sheet with its neighbours, whose sums are like its
//! own. Outliers are neither: a lone one's neighbours are surface points with far smaller
//! sums, and a cluster of them scatters in space. So a point the rule isolates is kept when
//! it is on such a sheet ([`DenoiseOptions::sheet_flatness`], [`DenoiseOptions::sheet_spread`]).
//! On clean 20,000-point samples of dev objects with half the surface kept at 1 point in 20
//! (scratch `density_probe`), the rule alone left the duck, mug, box and random_352 at −7.6,
//! −21, −24 and −20 % (with normals); with the sheets kept, at −2.6, −4.7, −4.2 and −3.9 %.
//! The bunny went from −7.3 to −9.9 %. With outliers uniform in the enlarged bounding box, as
//! the dev set's noisy clouds have them, the dev and holdout-sized figures are unchanged, and
//! with 5 % of them the duck goes from −13.1 to −4.1 %.

use std::num::NonZero;

use kiddo::SquaredEuclidean;
use rayon::prelude::*;

use super::smooth::{PrincipalFrame, median};
use crate::geometry::{Point, PointCloud, Real, TriMesh, kd_tree};

/// Parameters of the denoising; the defaults are the paper's, but for the sheets kept (see the
/// module's notes).
#[derive(Debug, Clone, PartialEq)]
pub struct DenoiseOptions {
    /// Neighbours whose distances are summed (default 10).
    pub neighbours: usize,
    /// A point is isolated when its sum exceeds this multiple of the mean (default 3).
    pub isolation_factor: Real,
    /// Isolated points are removed only while they are fewer than this fraction (default 0.99).
    pub max_isolated_ratio: Real,
    /// An isolated point is kept when it and its neighbours lie on a sheet flatter than this
    /// (thickness over spread, √(λ₀/λ₁); default 0.2; 0 keeps none, the paper's rule)...
    pub sheet_flatness: Real,
    /// ... and its sum is at most this multiple of the median of its neighbours' sums
    /// (default 2).
    pub sheet_spread: Real,
}

impl Default for DenoiseOptions {
    fn default() -> Self {
        Self {
            neighbours: 10,
            isolation_factor: 3.0,
            max_isolated_ratio: 0.99,
            sheet_flatness: 0.2,
            sheet_spread: 2.0,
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
    let nearest = |p: &Point| {
        tree.query(&[p.x, p.y, p.z])
            .nearest_n::<SquaredEuclidean<f64>>(with_self)
            .execute()
    };
    let sums: Vec<Real> = (cloud.points().par_iter())
        .map(|p| nearest(p).iter().map(|n| n.distance.sqrt()).sum())
        .collect();
    let mean = sums.iter().sum::<Real>() / sums.len() as Real;
    // Asked again only of the points the rule isolates, a few.
    let sparse_sheet = |i: usize| {
        let around: Vec<u32> = nearest(&cloud.points()[i])
            .iter()
            .skip(1)
            .map(|n| n.item)
            .collect();
        on_a_sheet(cloud.points(), &sums, i, &around, options)
    };
    let keep: Vec<usize> = (0..sums.len())
        .filter(|&i| sums[i] <= options.isolation_factor * mean || sparse_sheet(i))
        .collect();
    let isolated = sums.len() - keep.len();
    let ratio = isolated as Real / sums.len() as Real;
    if isolated == 0 || ratio >= options.max_isolated_ratio || keep.is_empty() {
        return (cloud.clone(), 0);
    }
    (cloud.select(&keep), isolated)
}

/// Whether point `i`, whose neighbours are `nearest` and whose sum is `sums[i]`, lies on a
/// sparsely sampled sheet of the surface (see the module's notes).
fn on_a_sheet(
    points: &[Point],
    sums: &[Real],
    i: usize,
    nearest: &[u32],
    options: &DenoiseOptions,
) -> bool {
    let around: Vec<Real> = nearest.iter().map(|&j| sums[j as usize]).collect();
    if around.is_empty() || sums[i] > options.sheet_spread * median(&around) {
        return false;
    }
    let mut sheet: Vec<Point> = nearest.iter().map(|&j| points[j as usize]).collect();
    sheet.push(points[i]);
    PrincipalFrame::of(&sheet).flatness() < options.sheet_flatness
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
    fn a_sparser_part_of_the_surface_is_kept() {
        // A plane sampled at spacing 1 on one side and 4 on the other: the rule alone takes
        // the sparse side for isolated (its sums are 4 times the dense side's).
        let mut points: Vec<Point> = (0..400)
            .map(|i| Point::new((i % 20) as Real, (i / 20) as Real, 0.0))
            .collect();
        let sparse: Vec<Point> = (0..25)
            .map(|i| Point::new(24.0 + 4.0 * (i % 5) as Real, 4.0 * (i / 5) as Real, 0.0))
            .collect();
        points.extend(&sparse);
        points.push(Point::new(100.0, 100.0, 100.0));
        points.push(Point::new(30.0, 8.0, 40.0));
        let cloud = PointCloud::new(points, None).unwrap();
        let paper = DenoiseOptions {
            sheet_flatness: 0.0,
            ..DenoiseOptions::default()
        };
        assert!(
            denoise(&cloud, &paper).1 > 2,
            "the rule alone removes the sparse side"
        );
        let (clean, removed) = denoise(&cloud, &DenoiseOptions::default());
        assert_eq!(removed, 2, "the two outliers only");
        assert!(sparse.iter().all(|p| clean.points().contains(p)));
    }

    #[test]
    fn a_cloud_of_one_point_is_left_alone() {
        let cloud = PointCloud::new(vec![Point::origin()], None).unwrap();
        assert_eq!(denoise(&cloud, &DenoiseOptions::default()).1, 0);
    }
}
