//! The core of an object: the vertices whose spherical mirror image lies on the convex hull of
//! all mirror images (paper III-2).

use std::collections::HashMap;

use super::spherical_mirroring;
use crate::geometry::{HullError, Point, convex_hull};

/// Indices (ascending) of the core vertices of a mesh with vertices `vertices` and centre of
/// mass `center`.
///
/// The hull of the mirror images (eq. (6)) is built by Quickhull, whose vertices are copies of
/// its input points; they are matched back to the mesh vertices by their exact coordinates.
pub fn core_vertices(vertices: &[Point], center: &Point) -> Result<Vec<u32>, HullError> {
    let mirrored = spherical_mirroring(vertices, center);
    let hull = convex_hull(&mirrored)?;
    let key = |p: &Point| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
    let mut index: HashMap<[u64; 3], Vec<u32>> = HashMap::with_capacity(mirrored.len());
    for (i, p) in mirrored.iter().enumerate() {
        index.entry(key(p)).or_default().push(i as u32);
    }
    let mut core: Vec<u32> = hull
        .vertices
        .iter()
        .filter_map(|p| index.get(&key(p)))
        .flatten()
        .copied()
        .collect();
    core.sort_unstable();
    core.dedup();
    Ok(core)
}
