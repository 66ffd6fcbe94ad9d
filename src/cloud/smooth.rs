//! Smoothing of noisy clouds: [`is_noisy`] tells a noisy cloud from a clean one, and
//! [`smooth`] projects each point onto the surface fitted to its nearest neighbours (a quadric
//! height field over their principal plane, the moving least squares of degree 2).
//!
//! Not in the paper, whose clouds came from meshes. A depth sensor's noise scatters the points
//! into a layer as thick as a fraction of their spacing, and the crust then finds no surface
//! in it. The layer's thickness relative to the spacing tells noise from clean sampling: on a
//! clean surface the neighbours of a point are nearly coplanar (except at edges), in a noisy
//! one they are not. Without normals, a wall thinner than the sampling puts its other face
//! among a point's neighbours too, but as a second sheet, which noise does not make: there the
//! point's own sheet is measured (see [`noise_probe`]).
//!
//! A cloud much denser than the 2,000 samples it is decimated to (the holdout's 10,000 noisy
//! points) has its samples smoothed on all its points ([`smooth_at`]): their neighbours then
//! lie closer, and a wall or a bar three to six noise deviations thick is no longer narrower
//! than them. Smoothed among the samples, such walls came out 5–15 % too thick or too thin on
//! most noisy copies of the dev set's three thin-walled objects; on all the points, within 5 %
//! on nearly all (see `REORIENTATIONS` in `planner::analyze`).

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{Matrix3, Matrix6, SymmetricEigen, Vector6};
use rayon::prelude::*;

use crate::geometry::{Point, PointCloud, Real, Vector, kd_tree};

use super::layers::{WallFace, WallOptions, two_means, wall_faces_at};

/// Parameters of the smoothing.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothOptions {
    /// Neighbours (the point included) that tell noise from clean sampling (default 4: few
    /// enough that they rarely reach across a thin wall sampled on both sides).
    pub probe_neighbours: usize,
    /// The cloud is noisy when the median over points of (thickness / spread) of their
    /// neighbourhoods, √(λ₀/λ₁) of the local covariance, exceeds this (default 0.2: samples of
    /// the dev meshes with normals stay at or below 0.04 at 2,000 points and 0.08 at 800;
    /// without normals, measured on the points' own sheets, at or below 0.05 at 2,000 and 0.15
    /// at 800 (the servo horn; on both sheets of thin walls, up to 0.23, the shape sorter's); a
    /// noise of 0.5 % of the object's size gives 0.22–0.29 at 2,000 points and 0.27 or more at
    /// 10,000).
    pub noise_threshold: Real,
    /// Neighbours of the quadric each point of a noisy cloud is projected on (default 16: on
    /// noisy copies of the dev clouds, 12 leaves more noise and 20 reaches across more thin
    /// walls; a quadric has six coefficients, so fewer than 10 fall back to the plane).
    pub fit_neighbours: usize,
    /// The search for walls thinner than the neighbourhoods, whose faces are smoothed apart.
    pub walls: WallOptions,
    /// A cloud without normals whose coordinates lie on a grid coarser than this fraction of
    /// the decimation radius is smoothed as a noisy one (default 0.25; see
    /// [`is_coarsely_quantized`](super::is_coarsely_quantized))...
    pub max_clean_grid: Real,
    /// ... and a cloud with normals, on a grid coarser than this (default 0.65).
    pub max_clean_grid_with_normals: Real,
    /// A noisy cloud with this many times the points it is decimated to is smoothed on all
    /// of them ([`smooth_at`]), and its samples oriented as if clean (default 3).
    pub min_density_gain: Real,
    /// Such a cloud's samples are smoothed again on more neighbours when the noise the
    /// smoothing measures exceeds this fraction of their spacing ([`smooth_at_spacing`];
    /// default 0.5: the dev set's noise, 0.5 % of the diagonal, measures 0.34–0.52 of it on
    /// 10,000-point copies of the dev objects, 0.75 % measures 0.51–0.69, 1 % 0.51–0.74)...
    pub heavy_noise: Real,
    /// ... on at most this many (default 48).
    pub max_fit_neighbours: usize,
}

impl Default for SmoothOptions {
    fn default() -> Self {
        Self {
            probe_neighbours: 4,
            noise_threshold: 0.2,
            fit_neighbours: 16,
            walls: WallOptions::default(),
            max_clean_grid: 0.25,
            max_clean_grid_with_normals: 0.65,
            min_density_gain: 3.0,
            heavy_noise: 0.5,
            max_fit_neighbours: 48,
        }
    }
}

/// Points whose neighbourhoods the noise probe measures, at most.
const PROBE_POINTS: usize = 2_000;

/// The `k` nearest neighbours of point `i` of `cloud` (indexed by `tree`), itself included.
/// When the cloud has normals, only the points facing the same way (normals less than 90°
/// apart) count: the others are the far side of a wall thinner than the sampling, not noise,
/// and they are looked for among the 3k nearest.
fn neighbourhood(
    cloud: &PointCloud,
    i: usize,
    tree: &ImmutableKdTree<f64, 3>,
    k: NonZero<usize>,
) -> Vec<Point> {
    let points = cloud.points();
    let at = [points[i].x, points[i].y, points[i].z];
    let query = tree.query(&at);
    let Some(normals) = cloud.normals() else {
        return query
            .nearest_n::<SquaredEuclidean<f64>>(k)
            .execute()
            .iter()
            .map(|n| points[n.item as usize])
            .collect();
    };
    let wider = NonZero::new((3 * k.get()).min(points.len())).unwrap_or(k);
    query
        .nearest_n::<SquaredEuclidean<f64>>(wider)
        .execute()
        .iter()
        .filter(|n| normals[n.item as usize].dot(&normals[i]) > 0.0)
        .take(k.get())
        .map(|n| points[n.item as usize])
        .collect()
}

/// The principal frame of a neighbourhood: its centroid, and the eigenvalues (ascending) and
/// unit eigenvectors of its scatter matrix; the first axis is the normal of the fitted plane.
pub(super) struct PrincipalFrame {
    pub(super) centroid: Point,
    scatter: [Real; 3],
    pub(super) axes: [Vector; 3],
}

impl PrincipalFrame {
    pub(super) fn of(neighbours: &[Point]) -> Self {
        let centroid =
            neighbours.iter().fold(Vector::zeros(), |s, q| s + q.coords) / neighbours.len() as Real;
        let scatter = neighbours.iter().fold(Matrix3::zeros(), |c, q| {
            let d = q.coords - centroid;
            c + d * d.transpose()
        });
        Self::of_scatter(Point::from(centroid), scatter)
    }

    /// The frame of a scatter matrix about `centroid`.
    pub(super) fn of_scatter(centroid: Point, scatter: Matrix3<Real>) -> Self {
        let eigen = SymmetricEigen::new(scatter);
        let mut order = [0, 1, 2];
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        Self {
            centroid,
            scatter: order.map(|i| eigen.eigenvalues[i]),
            axes: order.map(|i| eigen.eigenvectors.column(i).into_owned()),
        }
    }

    /// The neighbourhood's thickness over its spread, √(λ₀/λ₁).
    pub(super) fn flatness(&self) -> Real {
        let [l0, l1, _] = self.scatter;
        if l1 > 0.0 {
            (l0.max(0.0) / l1).sqrt()
        } else {
            0.0
        }
    }
}

/// Neighbourhoods smaller than this are projected on their plane: a quadric has six
/// coefficients.
const QUADRIC_MIN_NEIGHBOURS: usize = 10;

/// `p` projected onto the quadric height field fitted (least squares) to its neighbours over
/// their principal plane, or onto that plane when the fit is degenerate.
///
/// The plane alone passes through the neighbours' centroid, which lies on the concave side
/// of a curved surface: on a sphere of radius R whose neighbourhoods have radius r, every
/// point would move inward by about r²/(4R), and the volume shrink by 3r²/(4R²) (2 % on a
/// 2,000-point sphere, more on thin limbs). The quadric follows the curvature.
fn project_on_quadric(p: &Point, neighbours: &[Point]) -> Point {
    let frame = PrincipalFrame::of(neighbours);
    let [normal, t1, t2] = frame.axes;
    let on_plane = p - normal * normal.dot(&(p - frame.centroid));
    // Tangent coordinates scaled by the neighbourhood's radius, for a well-conditioned fit.
    let radius = neighbours
        .iter()
        .map(|q| (q - frame.centroid).norm())
        .fold(0.0, Real::max);
    if neighbours.len() < QUADRIC_MIN_NEIGHBOURS || radius <= 0.0 {
        return on_plane;
    }
    let monomials = |d: Vector| {
        let (u, v) = (d.dot(&t1) / radius, d.dot(&t2) / radius);
        Vector6::new(1.0, u, v, u * u, u * v, v * v)
    };
    let (mut normal_matrix, mut rhs) = (Matrix6::zeros(), Vector6::zeros());
    for q in neighbours {
        let d = q - frame.centroid;
        let m = monomials(d);
        normal_matrix += m * m.transpose();
        rhs += m * d.dot(&normal);
    }
    let Some(coefficients) = normal_matrix.cholesky().map(|c| c.solve(&rhs)) else {
        return on_plane;
    };
    let height = monomials(p - frame.centroid).dot(&coefficients);
    // A fit that leaves the neighbourhood (a fold) is no better than the plane.
    if !height.is_finite() || height.abs() > radius {
        return on_plane;
    }
    on_plane + normal * height
}

/// The median thickness over spread of the points' smallest neighbourhoods
/// ([`SmoothOptions::probe_neighbours`]); `None` for fewer than four points. In a cloud
/// without normals, where a point's wider neighbourhood ([`SmoothOptions::fit_neighbours`])
/// lies on two sheets, the smallest neighbourhood is taken on the point's own sheet when that
/// is flatter (see `own_sheet`).
pub fn noise_probe(cloud: &PointCloud, options: &SmoothOptions) -> Option<Real> {
    let tree = kd_tree(cloud.points());
    let (probed, plain) = probe_flatness(cloud, &tree, options)?;
    Some(match cloud.normals() {
        Some(_) => median(&plain),
        None => median(&on_own_sheets(cloud, &tree, options, &probed, &plain)),
    })
}

/// The points probed (`cloud` indexed by `tree`) and the flatness of their smallest
/// neighbourhoods; `None` for fewer than four points.
fn probe_flatness(
    cloud: &PointCloud,
    tree: &ImmutableKdTree<f64, 3>,
    options: &SmoothOptions,
) -> Option<(Vec<usize>, Vec<Real>)> {
    let probe = NonZero::new(options.probe_neighbours.min(cloud.len()))?;
    if cloud.len() < 4 {
        return None;
    }
    // The median is estimated on every k-th point, at most PROBE_POINTS of them (its
    // standard error on 2,000 points is far below the margin around the threshold), with the
    // neighbourhoods taken in the whole cloud.
    let stride = cloud.len().div_ceil(PROBE_POINTS);
    let probed: Vec<usize> = (0..cloud.len()).step_by(stride).collect();
    let flatness = (probed.par_iter())
        .map(|&i| PrincipalFrame::of(&neighbourhood(cloud, i, tree, probe)).flatness())
        .collect();
    Some((probed, flatness))
}

/// Each `probed` point's `plain` flatness, or its own sheet's where that is flatter (see
/// `own_sheet`).
fn on_own_sheets(
    cloud: &PointCloud,
    tree: &ImmutableKdTree<f64, 3>,
    options: &SmoothOptions,
    probed: &[usize],
    plain: &[Real],
) -> Vec<Real> {
    let probe =
        NonZero::new(options.probe_neighbours.min(cloud.len())).unwrap_or(NonZero::<usize>::MIN);
    (probed.par_iter().zip(plain))
        .map(|(&i, &flatness)| {
            let own = own_sheet(cloud.points(), i, tree, probe, options.fit_neighbours);
            own.map_or(flatness, |own| own.flatness().min(flatness))
        })
        .collect()
}

/// The median of `values` (not empty).
pub(super) fn median(values: &[Real]) -> Real {
    let mut values = values.to_vec();
    let middle = values.len() / 2;
    *values.select_nth_unstable_by(middle, Real::total_cmp).1
}

/// A split of heights is two sheets when the sum of squares about the two means is at most
/// this fraction of the sum about the one (a Gaussian layer of noise splits at 0.36; two clean
/// sheets at about 0)...
const SHEETS_MAX_WITHIN: Real = 0.1;
/// ... and each sheet holds at least this many points.
const SHEET_MIN_POINTS: usize = 3;

/// The principal frame of the `probe` nearest of point `i`'s own sheet, when its `around`
/// nearest neighbours' heights over their plane split into two sheets; `None` when they do
/// not. (On the dev objects without normals, the shape sorter's 800 samples probed 0.227 and
/// the servo horn's 0.202, over the threshold, and 0.106 and 0.146 by their own sheets; their
/// noisy clouds, and a noisy copy of 10,000 points of every dev object, probe within 0.001 of
/// the same either way.)
fn own_sheet(
    points: &[Point],
    i: usize,
    tree: &ImmutableKdTree<f64, 3>,
    probe: NonZero<usize>,
    around: usize,
) -> Option<PrincipalFrame> {
    let p = points[i];
    let k = NonZero::new(around.min(points.len()))?;
    let near: Vec<Point> = (tree.query(&[p.x, p.y, p.z]))
        .nearest_n::<SquaredEuclidean<f64>>(k)
        .execute()
        .iter()
        .map(|n| points[n.item as usize])
        .collect();
    let normal = PrincipalFrame::of(&near).axes[0];
    let heights: Vec<Real> = near.iter().map(|q| (q - p).dot(&normal)).collect();
    let upper = two_means(&heights);
    let squares = |sheet: Option<bool>| {
        let chosen =
            || (heights.iter().zip(&upper)).filter(|(_, u)| sheet.is_none_or(|s| **u == s));
        let count = chosen().count();
        let mean = chosen().map(|(h, _)| h).sum::<Real>() / count.max(1) as Real;
        (
            chosen().map(|(h, _)| (h - mean).powi(2)).sum::<Real>(),
            count,
        )
    };
    let ((total, _), (lower, below), (higher, above)) =
        (squares(None), squares(Some(false)), squares(Some(true)));
    let split = below.min(above) >= SHEET_MIN_POINTS && lower + higher <= SHEETS_MAX_WITHIN * total;
    // The point itself, at height 0, is nearest its own sheet.
    let mine = heights
        .iter()
        .zip(&upper)
        .find(|(h, _)| **h == 0.0)
        .map(|(_, u)| *u)?;
    let own: Vec<Point> = (near.iter().zip(&upper))
        .filter(|(_, u)| **u == mine)
        .map(|(q, _)| *q)
        .take(probe.get())
        .collect();
    (split && own.len() >= SHEET_MIN_POINTS).then(|| PrincipalFrame::of(&own))
}

/// Whether the cloud is noisy: its [`noise_probe`] above [`SmoothOptions::noise_threshold`].
/// The own sheets only lower a point's value, so they are looked for only when the plain
/// median is above.
pub fn is_noisy(cloud: &PointCloud, options: &SmoothOptions) -> bool {
    let tree = kd_tree(cloud.points());
    let Some((probed, plain)) = probe_flatness(cloud, &tree, options) else {
        return false;
    };
    let over = |values: &[Real]| median(values) > options.noise_threshold;
    over(&plain)
        && (cloud.normals().is_some()
            || over(&on_own_sheets(cloud, &tree, options, &probed, &plain)))
}

/// A smoothed cloud, and for each of its points found on one face of a thin wall, that
/// face's outward normal (see the `layers` module).
#[derive(Debug, Clone)]
pub struct Smoothed {
    pub cloud: PointCloud,
    pub walls: Vec<Option<Vector>>,
    /// Each point's normal, of either sign, from [`smooth_at`]: its wall face's, else the
    /// plane's of `AXIS_NEIGHBOURS` (2) times its quadric's neighbours (empty from [`smooth`],
    /// whose orientation fits its own, and when not smoothed).
    pub axes: Vec<Vector>,
    /// The noise's deviation, estimated from how far the points moved (0 when not smoothed).
    pub noise: Real,
}

impl Smoothed {
    /// `cloud` as it is, with no wall found.
    pub fn unchanged(cloud: PointCloud) -> Self {
        let walls = vec![None; cloud.len()];
        Self {
            cloud,
            walls,
            axes: Vec::new(),
            noise: 0.0,
        }
    }
}

/// The cloud with every point projected onto its local quadric (of
/// [`SmoothOptions::fit_neighbours`] points), for a cloud found [`is_noisy`]; in a cloud
/// without normals, a point on one face of a thin wall is projected onto that face instead.
pub fn smooth(cloud: &PointCloud, options: &SmoothOptions) -> Smoothed {
    let every: Vec<usize> = (0..cloud.len()).collect();
    smooth_points(cloud, &every, options, false)
}

/// The points `at` of `cloud` (indices) smoothed as by [`smooth`], but each fitted to its
/// neighbours among all of `cloud`'s points: the samples of a decimated noisy cloud smoothed
/// on the denser cloud they were drawn from; with their axes.
pub fn smooth_at(cloud: &PointCloud, at: &[usize], options: &SmoothOptions) -> Smoothed {
    smooth_points(cloud, at, options, true)
}

/// [`smooth_at`], with more neighbours where the noise is heavy for the samples' `spacing`
/// (the decimation radius): when the noise it measures exceeds
/// [`SmoothOptions::heavy_noise`] × `spacing`, the points are smoothed again (with the same
/// kd-tree and wall faces), each on fit × (noise / (heavy_noise × spacing))² neighbours (a
/// fit's residual falls as the square root of its points), at most
/// [`SmoothOptions::max_fit_neighbours`].
///
/// Sixteen neighbours leave a residual that the crust takes for the surface once the noise
/// nears the spacing: on 10,000-point copies of the 30 dev objects with noise of 0.75 % and
/// 1 % of the diagonal (and 2 % outliers), 13 and 27 were outside 6 % of their volume, many
/// by 30–70 %; smoothed again, 0 and 5 (the three thin-walled objects, whose walls are then
/// one to three noise deviations thick, the mug and random_946;
/// `cargo run --release --example noise_levels`). At the dev set's noise, the few objects
/// whose noise measures over half the spacing are smoothed again on 17 neighbours: its
/// holdout-sized noisy copies are all within 6 % as before, their median error 1.09 → 1.11 %.
pub fn smooth_at_spacing(
    cloud: &PointCloud,
    at: &[usize],
    spacing: Real,
    options: &SmoothOptions,
) -> Smoothed {
    let Some(fits) = Fits::new(cloud, at, options) else {
        return unchanged(cloud, at);
    };
    let first = fits.smoothed(options.fit_neighbours, true);
    let heavy = options.heavy_noise * spacing;
    if first.noise <= heavy {
        return first;
    }
    let more = options.fit_neighbours as Real * (first.noise / heavy).powi(2);
    let fit_neighbours = (more.round() as usize).min(options.max_fit_neighbours);
    if fit_neighbours <= options.fit_neighbours {
        return first;
    }
    fits.smoothed(fit_neighbours, true)
}

/// [`smooth_at`], with the points' axes or without them.
fn smooth_points(
    cloud: &PointCloud,
    at: &[usize],
    options: &SmoothOptions,
    with_axes: bool,
) -> Smoothed {
    match Fits::new(cloud, at, options) {
        Some(fits) => fits.smoothed(options.fit_neighbours, with_axes),
        None => unchanged(cloud, at),
    }
}

/// The points `at` of `cloud`, not smoothed.
fn unchanged(cloud: &PointCloud, at: &[usize]) -> Smoothed {
    match at.len() == cloud.len() {
        true => Smoothed::unchanged(cloud.clone()),
        false => Smoothed::unchanged(cloud.select(at)),
    }
}

/// What smoothing the points `at` of `cloud` needs whatever the quadrics' size: the kd-tree
/// of all the points, and the faces of thin walls found among them.
struct Fits<'a> {
    cloud: &'a PointCloud,
    at: &'a [usize],
    tree: ImmutableKdTree<f64, 3>,
    faces: Vec<Option<WallFace>>,
}

impl<'a> Fits<'a> {
    /// `None` when no quadric can be fitted (no points, or no neighbours asked for).
    fn new(cloud: &'a PointCloud, at: &'a [usize], options: &SmoothOptions) -> Option<Self> {
        if options.fit_neighbours.min(cloud.len()) == 0 {
            return None;
        }
        let points = cloud.points();
        let tree = kd_tree(points);
        // With normals, a point's neighbourhood holds its own face only (see `neighbourhood`).
        let faces = match cloud.normals() {
            Some(_) => vec![None; at.len()],
            None => wall_faces_at(points, &tree, at, &options.walls),
        };
        Some(Self {
            cloud,
            at,
            tree,
            faces,
        })
    }

    /// The points projected onto their quadrics of `fit_neighbours` (or onto their faces),
    /// with their axes or without them.
    fn smoothed(&self, fit_neighbours: usize, with_axes: bool) -> Smoothed {
        let Self {
            cloud,
            at,
            tree,
            faces,
        } = self;
        let points = cloud.points();
        let fit = NonZero::new(fit_neighbours.min(cloud.len())).unwrap_or(NonZero::<usize>::MIN);
        let axis = match with_axes {
            true => NonZero::new((AXIS_NEIGHBOURS * fit.get()).min(cloud.len())).unwrap_or(fit),
            false => fit,
        };
        let (projected, axes): (Vec<Point>, Vec<Vector>) = (at.par_iter().zip(faces))
            .map(|(&i, face)| match face {
                Some(face) => (face.on_face, face.outward),
                None => {
                    let around = neighbourhood(cloud, i, tree, axis);
                    let fitted = &around[..fit.get().min(around.len())];
                    let axis = match with_axes {
                        true => PrincipalFrame::of(&around).axes[0],
                        false => Vector::zeros(),
                    };
                    (project_on_quadric(&points[i], fitted), axis)
                }
            })
            .unzip();
        let axes = match with_axes {
            true => axes,
            false => Vec::new(),
        };
        // A point moves along its normal by the noise there: |N(0, σ²)|, whose median is
        // 0.674 σ.
        let moved: Vec<Real> = (at.iter().zip(&projected))
            .map(|(&i, q)| (q - points[i]).norm())
            .collect();
        let noise = match moved.is_empty() {
            true => 0.0,
            false => median(&moved) / HALF_NORMAL_MEDIAN,
        };
        let normals = (cloud.normals()).map(|normals| at.iter().map(|&i| normals[i]).collect());
        match PointCloud::new(projected, normals) {
            Ok(smoothed) => Smoothed {
                cloud: smoothed,
                walls: (faces.iter())
                    .map(|f| f.as_ref().map(|f| f.outward))
                    .collect(),
                axes,
                noise,
            },
            Err(_) => unchanged(cloud, at),
        }
    }
}

/// A point's axis is the normal of the plane of this many times the quadric's neighbours: on
/// a noisy sphere of 10,000 points, 1,801 of 2,000 samples' axes within 18° of the normal
/// from the quadric's 16, 1,987 from 24 and 2,000 from 32.
const AXIS_NEIGHBOURS: usize = 2;

/// The median of |x| for x ~ N(0, 1).
const HALF_NORMAL_MEDIAN: Real = 0.6745;

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal, UnitSphere};

    use super::*;

    /// `n` points on the unit sphere with N(0, sigma²) noise on every coordinate.
    fn noisy_sphere(n: usize, sigma: Real, seed: u64) -> PointCloud {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let noise = Normal::new(0.0, sigma).unwrap();
        let points = (0..n)
            .map(|_| {
                let [x, y, z]: [Real; 3] = UnitSphere.sample(&mut rng);
                let mut jitter = || noise.sample(&mut rng);
                Point::new(x + jitter(), y + jitter(), z + jitter())
            })
            .collect();
        PointCloud::new(points, None).unwrap()
    }

    /// The mean and the standard deviation of the points' distances from the origin.
    fn radii(cloud: &PointCloud) -> (Real, Real) {
        let r: Vec<Real> = cloud.points().iter().map(|p| p.coords.norm()).collect();
        let mean = r.iter().sum::<Real>() / r.len() as Real;
        let variance = r.iter().map(|x| (x - mean).powi(2)).sum::<Real>() / r.len() as Real;
        (mean, variance.sqrt())
    }

    #[test]
    fn a_noisy_sphere_is_smoothed_without_shrinking() {
        // The dev set's noise: 0.5 % of the bounding-box diagonal (2√3) on every coordinate.
        let sigma = 0.005 * 2.0 * 3.0_f64.sqrt();
        let cloud = noisy_sphere(2_000, sigma, 4);
        assert!(
            is_noisy(&cloud, &SmoothOptions::default()),
            "a noise of {sigma} is detected"
        );
        let smoothed = smooth(&cloud, &SmoothOptions::default()).cloud;
        let (mean, spread) = radii(&smoothed);
        // The plane through the neighbours' centroid would put the points at r ≈ 0.992.
        assert!((mean - 1.0).abs() < 0.002, "mean radius {mean}");
        assert!(
            spread < 0.6 * sigma,
            "radius spread {spread} against a noise {sigma}"
        );
    }

    #[test]
    fn samples_smoothed_on_the_denser_cloud_keep_the_radius_and_measure_the_noise() {
        let sigma = 0.005 * 2.0 * 3.0_f64.sqrt();
        let cloud = noisy_sphere(10_000, sigma, 8);
        let at: Vec<usize> = (0..cloud.len()).step_by(5).collect();
        let smoothed = smooth_at(&cloud, &at, &SmoothOptions::default());
        assert_eq!(smoothed.cloud.len(), at.len());
        let (mean, spread) = radii(&smoothed.cloud);
        assert!((mean - 1.0).abs() < 0.002, "mean radius {mean}");
        assert!(
            spread < 0.6 * sigma,
            "radius spread {spread} against a noise {sigma}"
        );
        // The points move along their normals by the noise there.
        let noise = smoothed.noise / sigma;
        assert!((0.8..1.1).contains(&noise), "noise {noise} σ");
        // The axes are the sphere's normals, of either sign.
        let along = (smoothed.cloud.points().iter().zip(&smoothed.axes))
            .filter(|(p, a)| a.dot(&p.coords).abs() > 0.95 * p.coords.norm())
            .count();
        assert!(along >= 1990, "{along} of 2000 axes along the normal");
    }

    #[test]
    fn heavy_noise_for_the_spacing_is_smoothed_on_more_neighbours() {
        // The unit sphere's 2,000 samples are spaced 0.051 (eq. (1)); noise of 0.04, 0.8 of it.
        let spacing = (4.0 * std::f64::consts::PI / (2.43 * 2000.0)).sqrt();
        let cloud = noisy_sphere(10_000, 0.04, 9);
        let at: Vec<usize> = (0..cloud.len()).step_by(5).collect();
        let options = SmoothOptions::default();
        let once = smooth_at(&cloud, &at, &options);
        assert!(once.noise > options.heavy_noise * spacing, "{}", once.noise);
        let again = smooth_at_spacing(&cloud, &at, spacing, &options);
        let ((mean, spread), (_, spread_once)) = (radii(&again.cloud), radii(&once.cloud));
        assert!((mean - 1.0).abs() < 0.005, "mean radius {mean}");
        // Here 0.0200 against 0.0227, on about 24 neighbours.
        assert!(
            spread < 0.92 * spread_once,
            "{spread} against {spread_once}"
        );
        // The dev set's noise, a third of the spacing here, is smoothed once.
        let light = noisy_sphere(10_000, 0.017, 9);
        assert_eq!(
            smooth_at_spacing(&light, &at, spacing, &options)
                .cloud
                .points(),
            smooth_at(&light, &at, &options).cloud.points()
        );
    }

    #[test]
    fn a_clean_cloud_is_not_taken_for_noisy() {
        let cloud = noisy_sphere(2_000, 0.0, 5);
        assert!(!is_noisy(&cloud, &SmoothOptions::default()));
    }

    #[test]
    fn a_wall_thinner_than_the_sampling_is_not_taken_for_noise() {
        // Both faces of a 1 × 1 wall 0.01 thick, 400 samples each (spacing about 0.05): the
        // nearest neighbours of a sample reach across the wall, but as a second sheet.
        use rand::Rng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let (mut points, mut normals) = (Vec::new(), Vec::new());
        for (z, nz) in [(0.0, -1.0), (0.01, 1.0)] {
            for _ in 0..400 {
                points.push(Point::new(rng.random(), rng.random(), z));
                normals.push(Vector::new(0.0, 0.0, nz));
            }
        }
        let options = SmoothOptions::default();
        let bare = PointCloud::new(points.clone(), None).unwrap();
        let (_, plain) = probe_flatness(&bare, &kd_tree(bare.points()), &options).unwrap();
        let both_sheets = median(&plain);
        assert!(both_sheets > options.noise_threshold, "{both_sheets}");
        assert!(
            !is_noisy(&bare, &options),
            "{:?}",
            noise_probe(&bare, &options)
        );
        let with_normals = PointCloud::new(points.clone(), Some(normals)).unwrap();
        assert!(!is_noisy(&with_normals, &options));
        // The dev set's noise (0.5 % of the diagonal) blurs the two sheets into one layer.
        let noise = Normal::new(0.0, 0.005 * 2.0_f64.sqrt()).unwrap();
        let noisy = (points.iter())
            .map(|p| p + Vector::from_fn(|_, _| noise.sample(&mut rng)))
            .collect();
        assert!(is_noisy(&PointCloud::new(noisy, None).unwrap(), &options));
    }
}
