//! What a scene segmentation may be asked to do, with documented defaults.

use crate::geometry::Real;

/// Options of [`super::segment_scene`]; `docs/method.md`, section "Scenes: support plane,
/// clusters and table-safe grasps", gives the reasons for each default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneOptions {
    /// Seed of the RANSAC draws. Default 0.
    pub seed: u64,
    /// RANSAC hypotheses (three points each). Default 300.
    pub iterations: usize,
    /// Points the hypotheses are scored on, at most (a random subset). Default 3,000.
    pub scored_points: usize,
    /// First inlier threshold, as a fraction of the cloud's bounding-box diagonal. Default 0.01.
    pub initial_threshold: Real,
    /// Least-squares refits on the inliers, each with the band set by the residuals'
    /// measured deviation. Default 4.
    pub refits: usize,
    /// The plane's band, in measured deviations (1.4826 × the residuals' median absolute
    /// deviation): points closer than this above the plane, and all below it, are the
    /// plane's. Default 3.
    pub band_deviations: Real,
    /// Smallest band, metres (a noise-free plane's residuals measure nothing). Default 0.0005.
    pub min_band: Real,
    /// Cluster radius, in point spacings (median nearest-neighbour distance of the points
    /// above the plane). Default 3.
    pub cluster_spacings: Real,
    /// A cluster this many cluster radii or less from the target joins it when no view saw
    /// the table between them (an occlusion split one object). Default 4.
    pub occlusion_gap_radii: Real,
    /// Returns higher over the plane than this fraction of its band, within a cluster
    /// radius of the target, are the target's (its bottom rim). Default 0.5.
    pub low_return_band: Real,
    /// Clusters with fewer points than this are flying pixels and dropped. Default 10.
    pub min_cluster_points: usize,
    /// ... nor fewer than this fraction of the points above the plane. Default 0.005.
    pub min_cluster_fraction: Real,
    /// A found plane is a real support (a table) when the area its points cover is at least
    /// this many times the footprint of what lies above it. Default 1.6 (a box's bottom face
    /// covers its footprint once).
    pub support_area_ratio: Real,
    /// The plane holds at least this fraction of the points to be a support. Default 0.15.
    pub support_fraction: Real,
    /// A support found without a viewpoint must reach beyond every corner of the footprint
    /// of what lies above it by this fraction of the footprint's size (√area). Default 0.1.
    pub surround_margin: Real,
    /// A support has at most this fraction of the points below its band. Default 0.05.
    pub max_below_fraction: Real,
    /// The outlines of the plane's points and of the footprint leave out this fraction of
    /// their points, the farthest from their centroid. Default 0.02.
    pub outline_trim: Real,
    /// The target touches the crop when at least this many of its points lie within
    /// `border_spacings` point spacings of the border of all returns. Default 3.
    pub border_points: usize,
    /// See `border_points`. Default 1.5.
    pub border_spacings: Real,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            iterations: 300,
            scored_points: 3_000,
            initial_threshold: 0.01,
            refits: 4,
            band_deviations: 3.0,
            min_band: 0.0005,
            cluster_spacings: 3.0,
            occlusion_gap_radii: 4.0,
            low_return_band: 0.5,
            min_cluster_points: 10,
            min_cluster_fraction: 0.005,
            support_area_ratio: 1.6,
            support_fraction: 0.15,
            surround_margin: 0.1,
            max_below_fraction: 0.05,
            outline_trim: 0.02,
            border_points: 3,
            border_spacings: 1.5,
        }
    }
}
