//! The completion of one object from its views: symmetry, else the shadow volume, else the
//! footprint alone.

use super::mirror_plane::{MirrorSearch, mirror_plane};
use super::point_noise::point_noise;
use super::round_sections::round_section_offset;
use super::shadow_volume::{BackPlane, shadow_volume};
use super::surface_smoothing::smooth_surface;
use super::table_footprint::table_footprint;
use super::table_frame::TableFrame;
use super::{Completion, CompletionError, CompletionKind, CompletionOptions, ObservedView};
use crate::cloud::{OutwardHint, random_reduction};
use crate::geometry::{
    Plane, Point, PointCloud, RangeImage, Real, Vector, bounding_box, kd_tree, nearest_item_within,
    nearest_within,
};
use crate::reconstruct::FreeSpace;

/// Completes the object the views show on `support` (its normal toward the object).
///
/// The object points of every view are merged (those above the support plane). A mirror
/// plane perpendicular to the table is searched (`docs/method.md`, "Completion of the unseen
/// side"): consistent with the free space of every view with a viewpoint, and with enough
/// mirrored points landing on observed ones to be evidence of a symmetry. Found, the mirror
/// images of the observed points are added where no view saw free space and no observed point
/// lies near; otherwise, when one view alone has object points and a viewpoint, its shadow
/// volume; otherwise nothing. Last, the footprint the low points outline is filled on the
/// table.
pub fn complete(
    views: &[ObservedView],
    support: &Plane,
    options: &CompletionOptions,
) -> Result<Completion, CompletionError> {
    if views.is_empty() {
        return Err(CompletionError::NoViews);
    }
    let seen: Vec<Vec<Point>> = views
        .iter()
        .map(|view| {
            (view.object.iter())
                .filter(|p| support.signed_distance(p) > 0.0)
                .copied()
                .collect()
        })
        .collect();
    // A dense view is cut to a random subset first, as the analysis cuts a dense cloud: its
    // noise and spacing are then the subset's, and every later step's cost is bounded. Its
    // range image keeps every return.
    let per_view: Vec<Vec<Point>> = (seen.iter())
        .map(|points| at_most(points, options.max_view_points))
        .collect();
    let raw: Vec<Point> = per_view.iter().flatten().copied().collect();
    if raw.len() < options.min_points.max(4) {
        return Err(CompletionError::TooFewPoints {
            found: raw.len(),
            needed: options.min_points.max(4),
        });
    }
    // Noise and spacing are a view's own: merged views interleave their points, which halves
    // the spacing and adds one view's noise to the other's.
    let measured: Vec<_> = (per_view.iter())
        .filter(|view| view.len() >= options.min_points.max(4))
        .map(|view| point_noise(view, options.noise_neighbours))
        .collect();
    let measured = match measured.is_empty() {
        true => vec![point_noise(&raw, options.noise_neighbours)],
        false => measured,
    };
    let noise = measured.iter().map(|m| m.noise).fold(0.0, Real::max);
    let spacing = measured.iter().map(|m| m.spacing).fold(0.0, Real::max);
    // Each view's depth noise averaged out on its own (two views of a thin wall see its two
    // sides), and its flying pixels dropped.
    let outlier = options.outlier_noise * noise + spacing;
    // Each observed point faces the camera that saw it: its outward hint.
    let (observed, observed_outward): (Vec<Point>, Vec<Option<Vector>>) =
        (per_view.iter().zip(views))
            .flat_map(|(points, view)| {
                let smoothed = smooth_surface(points, options.smoothing_neighbours, outlier);
                (smoothed.points.into_iter()).map(move |p| (p, view.viewpoint.map(|v| v - p)))
            })
            .unzip();
    if observed.len() < options.min_points.max(4) {
        return Err(CompletionError::TooFewPoints {
            found: observed.len(),
            needed: options.min_points.max(4),
        });
    }
    let n = observed.len() as Real;
    let centroid = observed
        .iter()
        .fold(Point::origin(), |c, p| c + p.coords / n);
    let frame = TableFrame::new(support, &centroid);
    // One image per view with a viewpoint in front of its points; the views keep their order.
    let images: Vec<(usize, RangeImage)> = (views.iter().zip(&seen).enumerate())
        .filter_map(|(k, (view, object))| {
            let origin = view.viewpoint?;
            let returns = if view.returns.is_empty() {
                object.as_slice()
            } else {
                view.returns
            };
            RangeImage::new(origin, returns, object).map(|image| (k, image))
        })
        .collect();
    let all_images: Vec<RangeImage> = images.iter().map(|(_, image)| image.clone()).collect();
    let free_margin = options.free_margin_noise * noise + options.free_margin_spacing * spacing;
    let tree = kd_tree(&observed);
    let viewer = (views.iter().find_map(|v| v.viewpoint)).map(|c| {
        let l = frame.local(&c);
        [l[0], l[1]]
    });
    let contributing = per_view.iter().filter(|o| !o.is_empty()).count();
    let search = MirrorSearch {
        frame: &frame,
        images: &all_images,
        viewer,
        free_margin,
        overlap_radius: options.overlap_noise * noise + options.overlap_spacing * spacing,
        min_overlap: options.min_overlap,
        angle_range: options.angle_range_deg.to_radians(),
        angle_step: options.angle_step_deg.to_radians(),
        offsets: options.offsets,
        score_points: options.score_points,
        max_violation: options.max_violation,
        fit_offset: contributing == 1,
    };
    let mut mirror =
        mirror_plane(&observed, &tree, &search).filter(|m| m.overlap >= options.min_overlap);
    // What the views saw empty: checked here, and left outside the mesh.
    let free_space = FreeSpace::new({
        let images = all_images.clone();
        move |q| (images.iter()).any(|image| image.sees_through(q, free_margin))
    });
    let seen_free = |q: &Point| free_space.contains(q);
    // The overlap puts the plane near a round object's rim: it is moved to the centres of the
    // round sections, when the views' free space allows.
    if let Some(m) = mirror.as_mut() {
        let max_shift = options.max_round_shift * extent_along(&observed, &m.plane.normal());
        let shift = round_section_offset(&raw, &frame, &m.plane, options.round_noise * noise)
            .filter(|s| s.abs() <= max_shift);
        if let Some(plane) = shift.and_then(|s| m.plane.shifted(s)) {
            let violating = (observed.iter())
                .filter(|p| seen_free(&plane.reflect(p)))
                .count();
            if violating as Real <= options.max_violation * observed.len() as Real {
                m.plane = plane;
            }
        }
    }
    let keep = options.keep_spacing * spacing;
    let far_from_observed = |q: &Point| nearest_within(&tree, q, keep * keep).is_none();
    // A mirrored point faces the mirror image of its source's way; a shadow is not told.
    let (completed, completed_outward, kind): (Vec<Point>, Vec<Option<Vector>>, _) =
        if let Some(mirror) = &mirror {
            let (mirrored, outward) = (observed.iter().zip(&observed_outward))
                .map(|(p, outward)| {
                    let reflected = outward.map(|v| mirror.plane.reflect_vector(&v));
                    (mirror.plane.reflect(p), reflected)
                })
                .filter(|(q, _)| !seen_free(q) && far_from_observed(q))
                .unzip();
            (mirrored, outward, CompletionKind::Symmetry)
        } else if let ([(k, image)], 1) = (images.as_slice(), contributing) {
            // One view leaves the whole far side unseen, and its shadow volume bounds it.
            // Several views leave gaps that the mesh closes better alone: their shadows, carved
            // by each other, made up most of the cloud and swelled it (docs/method.md).
            let (lo, hi) = bounding_box(&observed);
            let max_length = 2.0 * (hi - lo).norm();
            let back = options
                .shadow_back_plane
                .then(|| back_plane(&observed, &frame, &centroid, &image.origin, spacing));
            let shadows = shadow_volume(
                &per_view[*k],
                image,
                &frame,
                spacing,
                max_length,
                back.as_ref(),
            )
            .into_iter()
            .filter(|q| far_from_observed(q))
            .collect::<Vec<_>>();
            let outward = vec![None; shadows.len()];
            (shadows, outward, CompletionKind::Extrusion)
        } else {
            (Vec::new(), Vec::new(), CompletionKind::None)
        };
    let kind = if contributing > 1 {
        CompletionKind::Views
    } else {
        kind
    };
    let mut points = observed;
    let measured_len = points.len();
    points.extend(completed);
    let low = options.footprint_noise * noise + options.footprint_spacing * spacing;
    let footprint = table_footprint(&points, &frame, low, spacing);
    points.extend(footprint);
    let mut is_observed = vec![true; measured_len];
    is_observed.resize(points.len(), false);
    // The footprint faces the table.
    let mut outward = observed_outward;
    outward.extend(completed_outward);
    outward.resize(points.len(), Some(-frame.normal));
    let outward = outward_hint(&points, outward, 2.0 * spacing + 3.0 * noise);
    let cloud = PointCloud::new(points, None).map_err(|_| CompletionError::TooFewPoints {
        found: 0,
        needed: options.min_points,
    })?;
    let free_space = (!all_images.is_empty()).then_some(free_space);
    Ok(Completion {
        cloud,
        observed: is_observed,
        kind,
        mirror: mirror.map(|m| m.plane),
        noise,
        spacing,
        free_space,
        outward,
    })
}

/// The hint that a point near one of `points` (within `reach`) faces the way that point's
/// `outward` tells; none when no point's does.
fn outward_hint(
    points: &[Point],
    outward: Vec<Option<Vector>>,
    reach: Real,
) -> Option<OutwardHint> {
    if outward.iter().all(Option::is_none) {
        return None;
    }
    let tree = kd_tree(points);
    let reach2 = reach * reach;
    Some(OutwardHint::new(move |p| {
        let (nearest, _) = nearest_item_within(&tree, p, reach2)?;
        outward.get(nearest).copied().flatten()
    }))
}

/// A seeded uniform random subset of at most `max` of `points` (all of them when no more).
fn at_most(points: &[Point], max: usize) -> Vec<Point> {
    if points.len() <= max {
        return points.to_vec();
    }
    match PointCloud::new(points.to_vec(), None) {
        Ok(cloud) => random_reduction(&cloud, max, 0).points().to_vec(),
        Err(_) => points.to_vec(),
    }
}

/// The points' extent along `direction`.
fn extent_along(points: &[Point], direction: &Vector) -> Real {
    let (lo, hi) = (points.iter())
        .map(|p| p.coords.dot(direction))
        .fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), t| {
            (lo.min(t), hi.max(t))
        });
    (hi - lo).max(0.0)
}

/// The plane perpendicular to the table whose normal points from `viewpoint` to `centroid`
/// in the table, one `spacing` behind the observed point farthest along that normal.
fn back_plane(
    observed: &[Point],
    frame: &TableFrame,
    centroid: &Point,
    viewpoint: &Point,
    spacing: Real,
) -> BackPlane {
    let away = centroid - viewpoint;
    let away = away - frame.normal * away.dot(&frame.normal);
    let direction = away.try_normalize(1e-9).unwrap_or(frame.u);
    let offset = (observed.iter())
        .map(|p| (p - frame.origin).dot(&direction))
        .fold(Real::NEG_INFINITY, Real::max)
        + spacing;
    BackPlane { direction, offset }
}
