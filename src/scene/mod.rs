//! Scenes: what a depth camera sends (one or a few views of an object on a table). The
//! support plane, the points on and below it removed, the rest clustered and the target
//! chosen; the plane and the other clusters stay as obstacles for the hand. Pure computation:
//! see `docs/method.md`, section "Scenes: support plane, clusters and table-safe grasps".

mod convex_hull_2d;
mod euclidean_clusters;
mod footprint_merge;
mod low_returns;
mod occlusion_merge;
mod options;
mod plane_frame;
mod real_support;
mod scene_error;
mod segment_scene;
mod support_plane;

pub use convex_hull_2d::{ConvexPolygon, convex_polygon};
pub use euclidean_clusters::euclidean_clusters;
pub use footprint_merge::merge_over_footprint;
pub use low_returns::join_low_returns;
pub use occlusion_merge::{OcclusionGap, merge_across_occlusions};
pub use options::SceneOptions;
pub use plane_frame::PlaneFrame;
pub use real_support::{SupportShape, is_real_support};
pub use scene_error::SceneError;
pub use segment_scene::{Cluster, Scene, SceneInput, segment_scene};
pub use support_plane::{SupportFit, fit_support_plane, refit_support_plane};
