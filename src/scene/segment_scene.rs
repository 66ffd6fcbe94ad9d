//! A scene taken apart: the support plane (found or given), its points and everything below
//! it removed, the rest clustered, the target chosen and checked against the crop.

use super::{
    OcclusionGap, PlaneFrame, SceneError, SceneOptions, SupportFit, convex_polygon,
    euclidean_clusters, fit_support_plane, is_real_support, join_low_returns,
    merge_across_occlusions, merge_over_footprint, refit_support_plane,
};
use crate::geometry::{Plane, Point, RangeImage, Real, Vector, View, bounding_box, point_spacing};

/// What a request says of its scene.
#[derive(Debug, Clone, Copy, Default)]
pub struct SceneInput<'a> {
    /// Every view, in one frame.
    pub views: &'a [View],
    /// The support plane, when the request gives it (normal toward the object).
    pub plane: Option<Plane>,
    /// A point near the object to grasp, when the request gives it.
    pub target: Option<Point>,
}

/// One cluster of the points above the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Cluster {
    /// Indices into [`Scene::points`].
    pub indices: Vec<usize>,
    /// Mean of its points.
    pub center: Point,
    /// Size of its axis-aligned bounding box, metres.
    pub extent: Vector,
}

/// A scene: every return, the support plane, and the clusters above it.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Every return of every view, in view order.
    pub points: Vec<Point>,
    /// The view each point came from.
    pub view_of: Vec<usize>,
    /// The support plane (normal toward the object), its noise and band.
    pub support: SupportFit,
    /// Whether the request gave the plane (it was refitted only to measure the noise).
    pub plane_given: bool,
    /// Returns within the plane's band.
    pub points_on_plane: usize,
    /// Median nearest-neighbour distance of the points above the plane, metres.
    pub spacing: Real,
    /// Clusters kept, largest first; flying pixels' tiny clusters dropped.
    pub clusters: Vec<Cluster>,
    /// Index of the target in `clusters`.
    pub target: usize,
}

impl Scene {
    /// The target cluster's points, all views.
    pub fn object_points(&self) -> Vec<Point> {
        self.clusters[self.target]
            .indices
            .iter()
            .map(|&i| self.points[i])
            .collect()
    }

    /// The target cluster's points seen by view `view`.
    pub fn object_points_of_view(&self, view: usize) -> Vec<Point> {
        self.clusters[self.target]
            .indices
            .iter()
            .filter(|&&i| self.view_of[i] == view)
            .map(|&i| self.points[i])
            .collect()
    }

    /// Every return of view `view`.
    pub fn returns_of_view(&self, view: usize) -> Vec<Point> {
        (self.points.iter().zip(&self.view_of))
            .filter(|(_, v)| **v == view)
            .map(|(p, _)| *p)
            .collect()
    }

    /// The other clusters' points: obstacles for the hand.
    pub fn obstacle_points(&self) -> Vec<Point> {
        (self.clusters.iter().enumerate())
            .filter(|(k, _)| *k != self.target)
            .flat_map(|(_, c)| c.indices.iter().map(|&i| self.points[i]))
            .collect()
    }
}

/// Takes `input` apart. `Ok(None)`: not a scene (nothing declares one, or the dominant plane
/// is no real support, see [`is_real_support`]): the cloud is one whole object, as before.
pub fn segment_scene(
    input: &SceneInput,
    options: &SceneOptions,
) -> Result<Option<Scene>, SceneError> {
    let mut points = Vec::new();
    let mut view_of = Vec::new();
    for (v, view) in input.views.iter().enumerate() {
        points.extend_from_slice(view.cloud.points());
        view_of.extend(std::iter::repeat_n(v, view.cloud.len()));
    }
    let viewpoints: Vec<Point> = input.views.iter().filter_map(|v| v.viewpoint).collect();
    // Only a request that declares a scene (a plane, a viewpoint, several views) is one: on
    // the dev set, two whole-object clouds (a traffic cone on its base plate, a sparse
    // cloud) pass every test of a support below, and whole objects must stay as they were.
    if input.plane.is_none() && viewpoints.is_empty() && input.views.len() < 2 {
        return Ok(None);
    }
    let support = match input.plane {
        Some(plane) => {
            // Measure the noise about the given plane; keep the plane itself.
            let (lo, hi) = bounding_box(&points);
            let threshold = options.initial_threshold * (hi - lo).norm();
            let measured = refit_support_plane(&points, plane, threshold, options);
            measured.map(|fit| SupportFit { plane, ..fit })
        }
        None => fit_support_plane(&points, options).filter(|fit| {
            // A plane that surrounds what stands on it is a table; with viewpoints, a plane
            // that every camera sees from the object's side is one too (the crop may cut the
            // table short behind the object, and flying pixels widen the footprint). A face of an object seen alone has
            // the rest of the object behind it, on the far side from the camera.
            let shape = is_real_support(&points, fit, options);
            let seen_from_above = !viewpoints.is_empty()
                && viewpoints
                    .iter()
                    .all(|eye| fit.plane.signed_distance(eye) > fit.band);
            shape.holds_enough
                && shape.few_below
                && ((shape.wide && shape.surrounds) || seen_from_above)
        }),
    };
    let Some(support) = support else {
        return Ok(None);
    };
    let plane = support.plane;
    for (v, view) in input.views.iter().enumerate() {
        let Some(eye) = view.viewpoint else {
            continue;
        };
        if plane.signed_distance(&eye) <= support.band {
            return Err(SceneError::ViewpointBehind {
                view: v,
                x: eye.x,
                y: eye.y,
                z: eye.z,
                why: "it lies on the far side of the support plane from the object",
            });
        }
    }
    let above: Vec<usize> = (0..points.len())
        .filter(|&i| plane.signed_distance(&points[i]) >= support.band)
        .collect();
    let points_on_plane = points
        .iter()
        .filter(|p| plane.signed_distance(p).abs() < support.band)
        .count();
    let above_points: Vec<Point> = above.iter().map(|&i| points[i]).collect();
    let spacing = point_spacing(&above_points);
    let radius = options.cluster_spacings * spacing;
    let needed = options
        .min_cluster_points
        .max((options.min_cluster_fraction * above.len() as Real).ceil() as usize);
    let pieces: Vec<Vec<usize>> = euclidean_clusters(&above_points, radius)
        .into_iter()
        .filter(|c| c.len() >= needed)
        .map(|c| c.iter().map(|&k| above[k]).collect())
        .collect();
    if pieces.is_empty() {
        return Err(SceneError::NoObject {
            above: above.len(),
            needed,
        });
    }
    let chosen = match input.target {
        Some(t) => nearest_piece(&points, &pieces, &t),
        None => 0,
    };
    // The pieces over the chosen one's footprint are the same object.
    let frame = PlaneFrame::of(&plane);
    let (object, others) = merge_over_footprint(&points, pieces, chosen, &frame, radius);
    // And those only an occlusion keeps apart from it (the views' images are needed only
    // when there are others).
    let images: Vec<RangeImage> = (input.views.iter().enumerate())
        .filter(|_| !others.is_empty())
        .filter_map(|(v, view)| {
            let seen: Vec<Point> = (above.iter())
                .filter(|&&i| view_of[i] == v)
                .map(|&i| points[i])
                .collect();
            RangeImage::new(view.viewpoint?, view.cloud.points(), &seen)
        })
        .collect();
    let gap = OcclusionGap {
        max_gap: options.occlusion_gap_radii * radius,
        step: spacing,
        margin: support.band,
    };
    let (object, others) = merge_across_occlusions(&points, object, others, &images, &plane, &gap);
    // And its lowest returns, which the band took for the table's.
    let low = options.low_return_band * support.band;
    let object = join_low_returns(&points, object, &plane, (low, support.band), radius);
    let first = object[0];
    let mut clusters: Vec<Cluster> = std::iter::once(object)
        .chain(others)
        .map(|indices| cluster(&points, indices))
        .collect();
    clusters.sort_by_key(|c| std::cmp::Reverse(c.indices.len()));
    let target = (clusters.iter())
        .position(|c| c.indices.first() == Some(&first))
        .unwrap_or(0);
    let scene = Scene {
        points,
        view_of,
        support,
        plane_given: input.plane.is_some(),
        points_on_plane,
        spacing,
        clusters,
        target,
    };
    let margin = options.border_spacings * spacing;
    for v in 0..input.views.len() {
        let on_border = points_on_border(&scene, v, margin);
        if on_border >= options.border_points {
            return Err(SceneError::ObjectTruncated { points: on_border });
        }
    }
    Ok(Some(scene))
}

/// A cluster of `indices` with its centre and extent.
fn cluster(points: &[Point], indices: Vec<usize>) -> Cluster {
    let members: Vec<Point> = indices.iter().map(|&i| points[i]).collect();
    let (lo, hi) = bounding_box(&members);
    let n = members.len() as Real;
    let center = members
        .iter()
        .fold(Point::origin(), |acc, p| acc + p.coords / n);
    Cluster {
        indices,
        center,
        extent: hi - lo,
    }
}

/// The piece (indices into `points`) with the point nearest `target`.
fn nearest_piece(points: &[Point], pieces: &[Vec<usize>], target: &Point) -> usize {
    let distance = |c: &Vec<usize>| {
        c.iter()
            .map(|&i| (points[i] - target).norm_squared())
            .fold(Real::INFINITY, Real::min)
    };
    (0..pieces.len())
        .min_by(|&a, &b| distance(&pieces[a]).total_cmp(&distance(&pieces[b])))
        .unwrap_or(0)
}

/// How many of the target's points of view `view` lie within `margin` of the border of that
/// view's returns, both projected on the support plane: the crop's edge.
fn points_on_border(scene: &Scene, view: usize, margin: Real) -> usize {
    let frame = PlaneFrame::of(&scene.support.plane);
    let returns: Vec<[f64; 2]> = (scene.points.iter().zip(&scene.view_of))
        .filter(|(_, v)| **v == view)
        .map(|(p, _)| frame.coordinates(p))
        .collect();
    let border = convex_polygon(&returns);
    scene.clusters[scene.target]
        .indices
        .iter()
        .filter(|&&i| scene.view_of[i] == view)
        .filter(|&&i| border.depth(&frame.coordinates(&scene.points[i])) < margin)
        .count()
}
