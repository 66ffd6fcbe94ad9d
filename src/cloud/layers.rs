//! The two faces of a thin wall in a noisy cloud, told apart.
//!
//! Not in the paper, whose clouds came from meshes. Where a wall is thinner than a point's
//! neighbourhood, both its faces lie in it; noise blurs them into one layer as thick as the
//! wall, and a surface fitted to the whole neighbourhood runs down the wall's middle, so the
//! smoothing folded both faces onto it: the noisy dev mug lost 26 % of its volume and the
//! shape sorter's hollow box filled in (+313 %). Two parallel layers fit such a neighbourhood
//! far better than one, and [`wall_faces_at`] finds the points where they do.
//!
//! The fit, for each point: the heights of its neighbours above their principal plane split
//! into two clusters (1-D two-means); then, alternately, the normal refitted to the scatter
//! of each layer about its own centroid (the whole neighbourhood's plane tilts toward the
//! wall's thickness), one shared quadric height field with an offset for the second layer
//! fitted, and each point reassigned to the nearer layer. The layers' offset over the
//! residual spread is the separation: for ideal fits (simulated on 32 points), splitting a
//! single noisy layer gives about 3, a wall 4.3 noise deviations thick (the shape sorter's)
//! about 4.7, eight about 8.3. Single fits scatter too much to tell these apart one by one,
//! so a point is on a wall when the separation averaged over a wider region clears the
//! threshold.
//!
//! The neighbours are the points nearest along the tangent plane, not in space: a ball
//! centred on one face holds the other face's points only where noise brought them closer,
//! and the fit bent toward them (on a noisy plate eight deviations thick, the faces came out
//! 0.12 deviations inward; picked along the plane, 0.01).

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{Matrix3, SMatrix, SVector};
use rayon::prelude::*;

use crate::geometry::{Point, Real, Vector};

use super::smooth::PrincipalFrame;

/// Parameters of the search for thin walls in a noisy cloud.
#[derive(Debug, Clone, PartialEq)]
pub struct WallOptions {
    /// Points of each two-layer fit (default 40), the nearest along the tangent plane among
    /// half as many again nearest in space.
    pub neighbours: usize,
    /// Points over which the separations are averaged (default 64).
    pub region: usize,
    /// A point is on a wall when that average exceeds this (default 3.5).
    pub min_separation: Real,
    /// Points a layer of the fit needs to count as a face (default 8).
    pub min_layer: usize,
}

impl Default for WallOptions {
    fn default() -> Self {
        // Chosen on noisy copies of the dev objects: three holdout-sized (10,000-point) draws
        // of each, with three seeds (10 of 270 outside 6 %, 34 without walls), and the dev
        // set's own noisy clouds and copies. Averaging over fewer points or a threshold of
        // 3.7 leaves walls half found, the worst case, and below 3.4 noise is taken for
        // walls on solid objects.
        Self {
            neighbours: 40,
            region: 64,
            min_separation: 3.5,
            min_layer: 8,
        }
    }
}

/// A point found on one face of a thin wall.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct WallFace {
    /// The point projected onto its face.
    pub(super) on_face: Point,
    /// The face's normal, pointing away from the wall's other face.
    pub(super) outward: Vector,
}

/// For each of `points` (indexed by `tree`), its face when it lies on a wall thinner than its
/// neighbourhood (see the module's notes), else `None`.
#[cfg(test)]
fn wall_faces(
    points: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    options: &WallOptions,
) -> Vec<Option<WallFace>> {
    let every: Vec<usize> = (0..points.len()).collect();
    wall_faces_at(points, tree, &every, options)
}

/// The separations of a point among samples are averaged over at least this many fits.
const MIN_SAMPLED_REGION: usize = 8;

/// For each of the points `at` (indices into `points`, indexed by `tree`), its face when it
/// lies on a wall thinner than its neighbourhood among all `points` (see the module's notes),
/// else `None`. When `at` is not every point, the separations are averaged over the fits of
/// the nearest points `at`, as many as cover the area of [`WallOptions::region`] of `points`.
pub(super) fn wall_faces_at(
    points: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    at: &[usize],
    options: &WallOptions,
) -> Vec<Option<WallFace>> {
    let every = at.len() == points.len();
    let candidates = options.neighbours * 3 / 2;
    // For every point, one query serves both: the fit's candidates are the nearest of the
    // region.
    let k = match every {
        true => candidates.max(options.region),
        false => candidates,
    };
    let Some(k) = NonZero::new(k.min(points.len())) else {
        return vec![None; at.len()];
    };
    let (regions, fits): (Vec<Vec<u32>>, Vec<Option<TwoLayers>>) = (at.par_iter())
        .map(|&i| {
            let p = points[i];
            let mut region: Vec<u32> = (tree.query(&[p.x, p.y, p.z]))
                .nearest_n::<SquaredEuclidean<f64>>(k)
                .execute()
                .iter()
                .map(|n| n.item)
                .collect();
            let candidates = &region[..candidates.min(region.len())];
            let candidates: Vec<Point> = candidates.iter().map(|&j| points[j as usize]).collect();
            let normal = PrincipalFrame::of(&candidates).axes[0];
            let mut along_plane: Vec<(Real, usize)> = (candidates.iter().enumerate())
                .map(|(j, q)| {
                    let d = q - p;
                    ((d - normal * d.dot(&normal)).norm_squared(), j)
                })
                .collect();
            let keep = options.neighbours.min(along_plane.len());
            if keep < along_plane.len() {
                along_plane.select_nth_unstable_by(keep, |a, b| a.0.total_cmp(&b.0));
            }
            let neighbours: Vec<Point> = along_plane[..keep]
                .iter()
                .map(|&(_, j)| candidates[j])
                .collect();
            let fit = (neighbours.iter().position(|q| *q == p))
                .and_then(|me| fit_two_layers(me, &neighbours))
                .filter(|fit| fit.smaller >= options.min_layer);
            region.truncate(options.region);
            (region, fit)
        })
        .unzip();
    let regions = match every {
        true => regions,
        false => sampled_regions(points, at, options.region),
    };
    (regions.par_iter().zip(&fits))
        .map(|(region, fit)| {
            let fit = fit.as_ref()?;
            let separations = region.iter().map(|&j| {
                let fit = fits[j as usize].as_ref();
                fit.map_or(0.0, |f| f.separation)
            });
            let mean = separations.sum::<Real>() / region.len() as Real;
            (mean > options.min_separation).then_some(WallFace {
                on_face: fit.on_layer,
                outward: fit.outward,
            })
        })
        .collect()
}

/// For each point `at`, the nearest points `at` (indices into `at`) that cover the area of
/// `region` of all `points`.
fn sampled_regions(points: &[Point], at: &[usize], region: usize) -> Vec<Vec<u32>> {
    let sampled: Vec<Point> = at.iter().map(|&i| points[i]).collect();
    let tree = crate::geometry::kd_tree(&sampled);
    let size = (region * at.len()).div_ceil(points.len().max(1));
    let Some(size) = NonZero::new(size.max(MIN_SAMPLED_REGION).min(at.len())) else {
        return vec![Vec::new(); at.len()];
    };
    (sampled.par_iter())
        .map(|p| {
            (tree.query(&[p.x, p.y, p.z]))
                .nearest_n::<SquaredEuclidean<f64>>(size)
                .execute()
                .iter()
                .map(|n| n.item)
                .collect()
        })
        .collect()
}

/// A neighbourhood fitted by two parallel layers.
struct TwoLayers {
    /// The layers' offset over the spread of the points about them.
    separation: Real,
    /// The point the fit was made for, projected onto its own layer.
    on_layer: Point,
    /// Its layer's normal, pointing away from the other layer.
    outward: Vector,
    /// The points in the smaller layer.
    smaller: usize,
}

/// Alternations of fit and reassignment, at most (a wall's fits settle in two or three; with
/// four, 9 of 270 holdout-size noisy copies were outside 6 %, with three 10, and smoothing
/// the noisy dev duck took 18 ms, not 20).
const ROUNDS: usize = 3;

/// Coefficients of the shared quadric, and the second layer's offset.
type Coefficients = SVector<Real, 7>;

/// The two-layer fit of `neighbours` for its point `me` (see the module's notes); `None` when
/// the neighbourhood is too small or degenerate.
fn fit_two_layers(me: usize, neighbours: &[Point]) -> Option<TwoLayers> {
    if neighbours.len() <= Coefficients::zeros().len() {
        return None;
    }
    let frame = PrincipalFrame::of(neighbours);
    let centre = frame.centroid;
    let radius = (neighbours.iter())
        .map(|q| (q - centre).norm())
        .fold(0.0, Real::max);
    if radius <= 0.0 {
        return None;
    }
    let mut normal = frame.axes[0];
    let heights: Vec<Real> = (neighbours.iter())
        .map(|q| (q - centre).dot(&normal))
        .collect();
    let mut second = two_means(&heights);
    let mut result = None;
    for _ in 0..ROUNDS {
        let (n, t1, t2) = pooled_axes(neighbours, &second, normal)?;
        normal = n;
        let monomials = |q: &Point, in_second: bool| {
            let d = q - centre;
            let (u, v) = (d.dot(&t1) / radius, d.dot(&t2) / radius);
            let offset = Real::from(u8::from(in_second));
            Coefficients::from([1.0, u, v, u * u, u * v, v * v, offset])
        };
        let (mut matrix, mut rhs) = (SMatrix::<Real, 7, 7>::zeros(), Coefficients::zeros());
        for (q, &in_second) in neighbours.iter().zip(&second) {
            let m = monomials(q, in_second);
            matrix += m * m.transpose();
            rhs += m * (q - centre).dot(&normal);
        }
        let fit = matrix.cholesky()?.solve(&rhs);
        let offset = fit[6];
        let (mut squares, mut changed, mut my_residual) = (0.0, false, 0.0);
        for (j, q) in neighbours.iter().enumerate() {
            let to_first = (q - centre).dot(&normal) - monomials(q, false).dot(&fit);
            let to_second = to_first - offset;
            let in_second = to_second.abs() < to_first.abs();
            changed |= in_second != second[j];
            second[j] = in_second;
            let residual = if in_second { to_second } else { to_first };
            squares += residual * residual;
            if j == me {
                my_residual = residual;
            }
        }
        let spread = (squares / (neighbours.len() - fit.len()) as Real).sqrt();
        // The second layer lies `offset` along the normal from the first.
        let away = if second[me] {
            offset.signum()
        } else {
            -offset.signum()
        };
        let in_second = second.iter().filter(|&&s| s).count();
        result = Some(TwoLayers {
            separation: offset.abs() / spread.max(Real::MIN_POSITIVE),
            on_layer: neighbours[me] - normal * my_residual,
            outward: normal * away,
            smaller: in_second.min(neighbours.len() - in_second),
        });
        if !changed {
            break;
        }
    }
    result
}

/// Which of `heights` fall in the upper of their two clusters (the split of the sorted
/// values with the least sum of squares about the two means).
pub(super) fn two_means(heights: &[Real]) -> Vec<bool> {
    let mut sorted = heights.to_vec();
    sorted.sort_by(Real::total_cmp);
    let n = sorted.len();
    let (total, total_squares) = (sorted.iter()).fold((0.0, 0.0), |(s, q), h| (s + h, q + h * h));
    let (mut sum, mut squares) = (0.0, 0.0);
    let mut best = (Real::INFINITY, sorted[n / 2]);
    for k in 1..n {
        sum += sorted[k - 1];
        squares += sorted[k - 1] * sorted[k - 1];
        let (below, above) = (k as Real, (n - k) as Real);
        let within = (squares - sum * sum / below)
            + ((total_squares - squares) - (total - sum).powi(2) / above);
        if within < best.0 {
            best = (within, 0.5 * (sorted[k - 1] + sorted[k]));
        }
    }
    heights.iter().map(|&h| h > best.1).collect()
}

/// The principal axes of the points' scatter about their own layer's centroid, the normal
/// first (turned to `previous`'s side); `None` when a layer is empty.
fn pooled_axes(
    points: &[Point],
    second: &[bool],
    previous: Vector,
) -> Option<(Vector, Vector, Vector)> {
    let centroid = |layer: bool| {
        let (sum, count) = (points.iter().zip(second))
            .filter(|&(_, &s)| s == layer)
            .fold((Vector::zeros(), 0), |(sum, count), (q, _)| {
                (sum + q.coords, count + 1)
            });
        (count > 0).then(|| sum / count as Real)
    };
    let (first_centroid, second_centroid) = (centroid(false)?, centroid(true)?);
    let scatter = (points.iter().zip(second)).fold(Matrix3::zeros(), |s, (q, &in_second)| {
        let d = q.coords
            - match in_second {
                true => second_centroid,
                false => first_centroid,
            };
        s + d * d.transpose()
    });
    let [axis, t1, _] = PrincipalFrame::of_scatter(Point::origin(), scatter).axes;
    let normal = match axis.dot(&previous) < 0.0 {
        true => -axis,
        false => axis,
    };
    Some((normal, t1, normal.cross(&t1)))
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_distr::{Distribution, UnitSphere};

    use super::*;
    use crate::cloud::testing::jittered;
    use crate::geometry::{TriMesh, kd_tree, surface_sample};

    #[test]
    fn both_faces_of_a_noisy_plate_are_found_and_kept_apart() {
        // A 0.1 × 0.1 plate six noise deviations thick, 2,000 samples about 3 mm apart: each
        // point's 40 neighbours span both faces.
        let (sigma, thickness) = (0.0005, 0.003);
        let plate = TriMesh::cuboid(Point::origin(), Point::new(0.1, 0.1, thickness));
        let truth = surface_sample(&plate, 2000, 1).unwrap();
        let noisy = jittered(truth.points(), sigma, 2);
        let faces = wall_faces(&noisy, &kd_tree(&noisy), &WallOptions::default());
        // Away from the plate's rim, on the two large faces.
        let (mut inner, mut found, mut outward, mut offsets) = (0, 0, 0, Vec::new());
        for (p, face) in truth.points().iter().zip(&faces) {
            if !(0.01..0.09).contains(&p.x) || !(0.01..0.09).contains(&p.y) {
                continue;
            }
            inner += 1;
            let top = p.z > thickness / 2.0;
            let Some(face) = face else { continue };
            found += 1;
            outward += usize::from((face.outward.z > 0.0) == top);
            let out_of_face = match top {
                true => face.on_face.z - thickness,
                false => -face.on_face.z,
            };
            offsets.push(out_of_face / sigma);
        }
        assert!(
            found as Real >= 0.9 * inner as Real,
            "{found} of {inner} on walls"
        );
        assert!(
            outward as Real >= 0.99 * found as Real,
            "{outward} of {found} outward"
        );
        let mean = offsets.iter().sum::<Real>() / offsets.len() as Real;
        let rms = (offsets.iter().map(|d| d * d).sum::<Real>() / offsets.len() as Real).sqrt();
        // Unbiased (a ball of neighbours put them 0.08 deviations inward), and smoothed.
        assert!(mean.abs() < 0.05, "faces {mean:+.3} deviations outward");
        assert!(rms < 0.6, "{rms:.3} deviations off the faces");
    }

    #[test]
    fn a_single_noisy_layer_is_rarely_taken_for_a_wall() {
        // Unit spheres with the dev set's noise (0.5 % of the diagonal), six draws. Noise
        // alone now and then splits a region into two layers (one draw: 53 points); all the
        // six together, under 1 %. (A first version, averaging over 16 points with 32 picked
        // in a ball, put 66 of the dev sphere's 2,014 noisy points on walls.)
        let mut found = 0;
        for seed in 3..9 {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let points: Vec<Point> = (0..2000)
                .map(|_| Point::from(Vector::from(UnitSphere.sample(&mut rng))))
                .collect();
            let noisy = jittered(&points, 0.005 * 2.0 * 3.0_f64.sqrt(), seed + 10);
            let faces = wall_faces(&noisy, &kd_tree(&noisy), &WallOptions::default());
            found += faces.iter().flatten().count();
        }
        assert!(found <= 120, "{found} of 12,000 on walls");
    }
}
