//! The mirror plane perpendicular to the table that best explains the observed points, scored
//! by the free space the views saw (Bohg et al. 2011, section III).

use kiddo::ImmutableKdTree;
use rayon::prelude::*;

use super::table_frame::TableFrame;
use crate::geometry::{Plane, Point, RangeImage, Real, Vector, nearest_within};

/// What the search needs to know of the points besides their positions.
#[derive(Debug, Clone, Copy)]
pub struct MirrorSearch<'a> {
    pub frame: &'a TableFrame,
    /// One per view with a known viewpoint.
    pub images: &'a [RangeImage],
    /// Where the first viewer stands, in table coordinates (the normals are turned away from
    /// it), when known.
    pub viewer: Option<[Real; 2]>,
    /// Margin of the free-space test, metres.
    pub free_margin: Real,
    /// A mirrored point within this distance of an observed one lands on it, metres.
    pub overlap_radius: Real,
    /// The least overlap that is evidence of a symmetry.
    pub min_overlap: Real,
    pub angle_range: Real,
    pub angle_step: Real,
    pub offsets: usize,
    pub score_points: usize,
    pub max_violation: Real,
    /// Whether the best plane's offset is then fitted to where the mirrored points land
    /// ([`fitted_offset`]): only for the points of one view, since two views' points of one
    /// surface lie up to their noise apart, and the landing distances would measure that as
    /// much as the plane.
    pub fit_offset: bool,
}

/// The offset fit tries the offsets within a quarter of an offset step either side of the
/// refined plane's, in this many steps each way.
const FIT_STEPS: i64 = 8;

/// A scored mirror plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorPlane {
    pub plane: Plane,
    /// Fraction of the scored points whose mirror image lands on an observed point.
    pub overlap: Real,
    /// Fraction of the scored points whose mirror image lies where a view saw free space.
    pub violation: Real,
    /// Over the scored points that move more than twice the overlap radius r and not into
    /// free space, the mean of min(d², r²), d the distance from a point's image to the
    /// nearest observed point (infinite when there are none): how near the images land.
    landing: Real,
    /// Angle of the plane's normal from the frame's `u`, radians, and its offset along it.
    angle: Real,
    offset: Real,
}

/// The consistent mirror plane (violation at most `max_violation`) on which the most mirrored
/// points land on observed ones (at least `min_overlap`; ties: the smaller violation),
/// searched over angles around the direction from the first viewer and the principal axes of
/// the points' projection on the table that face it within 45° (both axes without a viewer),
/// and offsets across the points' extent, then refined around the best, and its offset
/// fitted when `search.fit_offset`; `None` when no hypothesis qualifies or the points are too
/// few.
pub fn mirror_plane(
    points: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    search: &MirrorSearch,
) -> Option<MirrorPlane> {
    if points.len() < 3 {
        return None;
    }
    let local: Vec<[Real; 3]> = points.iter().map(|p| search.frame.local(p)).collect();
    let n = local.len() as Real;
    let mean = local
        .iter()
        .fold([0.0; 2], |m, l| [m[0] + l[0] / n, m[1] + l[1] / n]);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for l in &local {
        let (dx, dy) = (l[0] - mean[0], l[1] - mean[1]);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    let principal = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let stride = points.len().div_ceil(search.score_points.max(1));
    let scored: Vec<Point> = points.iter().step_by(stride).copied().collect();
    let steps = (search.angle_range / search.angle_step.max(1e-6)).round() as i64;
    // With a viewer, a plane must face it within 45° (one containing the view direction maps
    // the seen side onto itself and completes nothing): the direction from the viewer, and the
    // principal axes that face it.
    let axes = [principal, principal + std::f64::consts::FRAC_PI_2];
    let bases: Vec<Real> = match search.viewer {
        None => axes.to_vec(),
        Some(viewer) => {
            let toward = (mean[1] - viewer[1]).atan2(mean[0] - viewer[0]);
            let facing = |a: &Real| {
                let off = (a - toward).rem_euclid(std::f64::consts::PI);
                off.min(std::f64::consts::PI - off) <= std::f64::consts::FRAC_PI_4
            };
            std::iter::once(toward)
                .chain(axes.iter().copied().filter(facing))
                .collect()
        }
    };
    let angles: Vec<Real> = bases
        .iter()
        .flat_map(|&base| (-steps..=steps).map(move |k| base + k as Real * search.angle_step))
        .collect();
    let hypotheses: Vec<(Real, Real)> = angles
        .iter()
        .flat_map(|&angle| {
            let angle = facing_away(angle, mean, search.viewer);
            let (lo, hi) = extent(&local, angle);
            let count = search.offsets.max(1);
            (0..count).map(move |j| (angle, lo + (j as Real + 0.5) / count as Real * (hi - lo)))
        })
        .collect();
    let offset_step = hypotheses
        .first()
        .map(|&(angle, _)| {
            let (lo, hi) = extent(&local, angle);
            (hi - lo) / search.offsets.max(1) as Real
        })
        .unwrap_or(0.0);
    let coarse = best(&hypotheses, &scored, tree, search)?;
    let refined: Vec<(Real, Real)> = (-2..=2)
        .flat_map(|a| {
            (-2..=2).map(move |o| {
                (
                    coarse.angle + a as Real * search.angle_step / 4.0,
                    coarse.offset + o as Real * offset_step / 4.0,
                )
            })
        })
        .collect();
    let refined = best(&refined, &scored, tree, search).unwrap_or(coarse);
    if !search.fit_offset {
        return Some(refined);
    }
    Some(fitted_offset(&refined, offset_step, &scored, tree, search).unwrap_or(refined))
}

/// The qualifying plane at `refined`'s angle and an offset within a quarter of `offset_step`
/// of its own on which the mirrored points land nearest observed ones (the least
/// [`MirrorPlane::landing`]). The count of images within the overlap radius changes little as
/// a plane slides along a curved surface; the distances do.
fn fitted_offset(
    refined: &MirrorPlane,
    offset_step: Real,
    scored: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    search: &MirrorSearch,
) -> Option<MirrorPlane> {
    let step = offset_step / (4 * FIT_STEPS) as Real;
    (-FIT_STEPS..=FIT_STEPS)
        .into_par_iter()
        .filter_map(|j| {
            score(
                refined.angle,
                refined.offset + j as Real * step,
                scored,
                tree,
                search,
            )
        })
        .filter(|m| m.violation <= search.max_violation && m.overlap >= search.min_overlap)
        .filter(|m| m.landing.is_finite())
        .min_by(|a, b| a.landing.total_cmp(&b.landing))
}

/// `angle`, or its opposite, so that the direction points away from the viewer.
fn facing_away(angle: Real, mean: [Real; 2], viewer: Option<[Real; 2]>) -> Real {
    let Some(viewer) = viewer else {
        return angle;
    };
    let (c, s) = (angle.cos(), angle.sin());
    let away = c * (mean[0] - viewer[0]) + s * (mean[1] - viewer[1]);
    if away < 0.0 {
        angle + std::f64::consts::PI
    } else {
        angle
    }
}

/// The points' extent along the table direction at `angle`.
fn extent(local: &[[Real; 3]], angle: Real) -> (Real, Real) {
    let (c, s) = (angle.cos(), angle.sin());
    local
        .iter()
        .fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), l| {
            let t = c * l[0] + s * l[1];
            (lo.min(t), hi.max(t))
        })
}

/// The best consistent hypothesis of `hypotheses` (angle, offset).
fn best(
    hypotheses: &[(Real, Real)],
    scored: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    search: &MirrorSearch,
) -> Option<MirrorPlane> {
    hypotheses
        .par_iter()
        .filter_map(|&(angle, offset)| score(angle, offset, scored, tree, search))
        .filter(|m| m.violation <= search.max_violation && m.overlap >= search.min_overlap)
        .max_by(|a, b| {
            (a.overlap, -a.violation)
                .partial_cmp(&(b.overlap, -b.violation))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
}

/// Mirrors `scored` in the plane at (`angle`, `offset`) and counts the images in seen free
/// space, and of the others those that land on observed points (after moving more than twice
/// the overlap radius: a point on the plane is no evidence). `None` as soon as more images
/// lie in free space than the plane may have (`search.max_violation`): it cannot qualify.
fn score(
    angle: Real,
    offset: Real,
    scored: &[Point],
    tree: &ImmutableKdTree<f64, 3>,
    search: &MirrorSearch,
) -> Option<MirrorPlane> {
    let normal: Vector = search.frame.direction(angle);
    let plane = Plane::through(&(search.frame.origin + normal * offset), &normal)?;
    let (mut overlap, mut violation, mut moved_far, mut landing) = (0usize, 0usize, 0usize, 0.0);
    let radius2 = search.overlap_radius * search.overlap_radius;
    let n = scored.len().max(1) as Real;
    let most_violating = search.max_violation * n;
    for p in scored {
        let moved = 2.0 * plane.signed_distance(p).abs();
        let q = plane.reflect(p);
        if search
            .images
            .iter()
            .any(|image| image.sees_through(&q, search.free_margin))
        {
            violation += 1;
            if violation as Real > most_violating {
                return None;
            }
            continue;
        }
        if moved > 2.0 * search.overlap_radius {
            moved_far += 1;
            match nearest_within(tree, &q, radius2) {
                Some(distance2) => {
                    landing += distance2;
                    overlap += 1;
                }
                None => landing += radius2,
            }
        }
    }
    Some(MirrorPlane {
        plane,
        overlap: overlap as Real / n,
        violation: violation as Real / n,
        landing: match moved_far {
            0 => Real::INFINITY,
            far => landing / far as Real,
        },
        angle,
        offset,
    })
}
