//! The core of an object: the vertices whose spherical mirror image lies on the convex hull of
//! all mirror images (paper III-2).

use super::spherical_mirroring;
use crate::geometry::{HullError, Point, convex_hull_with_sources};

/// Indices (ascending) of the core vertices of a mesh with vertices `vertices` and centre of
/// mass `center`: the vertices of the mirror images' hull (eq. (6)), which Quickhull reports
/// by their input indices (of vertices at one position, one).
pub fn core_vertices(vertices: &[Point], center: &Point) -> Result<Vec<u32>, HullError> {
    let (_, mut core) = convex_hull_with_sources(&spherical_mirroring(vertices, center))?;
    core.sort_unstable();
    Ok(core)
}
