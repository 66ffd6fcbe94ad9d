//! The kd-tree over a cloud's points that denoising, smoothing, decimation and the widened
//! hull search.

use kiddo::ImmutableKdTree;

use super::Point;

/// A kd-tree over `points`; items are indices into the slice.
pub fn kd_tree(points: &[Point]) -> ImmutableKdTree<f64, 3> {
    let entries: Vec<[f64; 3]> = points.iter().map(|p| [p.x, p.y, p.z]).collect();
    // Construction only fails on an empty slice, which a PointCloud never is.
    ImmutableKdTree::new_from_slice(&entries).unwrap_or_default()
}
