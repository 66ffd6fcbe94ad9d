//! One cut trial (paper III-3): the faces inside the scaled core hull form the core part, the
//! connected components of the faces outside it form the other parts.

use super::FaceAdjacency;
use crate::geometry::{MassProperties, Point, Real, TriMesh, convex_hull};

/// A labelling of the object's faces into parts.
#[derive(Debug, Clone)]
pub struct Cut {
    /// Part of each face, `0..parts` (part 0 is the core part when any face is inside).
    pub part_of_face: Vec<u32>,
    /// Number of parts.
    pub parts: usize,
    /// Sum over the parts of the volume of the convex hull of the part's vertices, m³ (the
    /// caps that close a part are fans from points inside its hull, so they do not change it).
    pub hull_volume_sum: Real,
}

/// Cuts `mesh` with a core hull scaled by `scale`; `reach[f]` is the scale at which that hull
/// holds face f's centroid ([`CoreHull::reach`](super::CoreHull::reach)).
///
/// A face goes to the core part when its centroid is inside the scaled hull; the remaining
/// faces are split into connected components over `adjacency` (the connectivity filter).
pub fn cut(mesh: &TriMesh, adjacency: &FaceAdjacency, reach: &[Real], scale: Real) -> Cut {
    let n = mesh.faces.len();
    let inside: Vec<bool> = reach.iter().map(|&r| r <= scale).collect();
    const UNSET: u32 = u32::MAX;
    let mut part_of_face = vec![UNSET; n];
    let mut parts = 0u32;
    if inside.iter().any(|&i| i) {
        for (f, &i) in inside.iter().enumerate() {
            if i {
                part_of_face[f] = 0;
            }
        }
        parts = 1;
    }
    let mut stack = Vec::new();
    for seed in 0..n {
        if part_of_face[seed] != UNSET {
            continue;
        }
        part_of_face[seed] = parts;
        stack.push(seed as u32);
        while let Some(f) = stack.pop() {
            for &g in &adjacency.neighbours[f as usize] {
                if g != UNSET && !inside[g as usize] && part_of_face[g as usize] == UNSET {
                    part_of_face[g as usize] = parts;
                    stack.push(g);
                }
            }
        }
        parts += 1;
    }
    let hull_volume_sum = (0..parts)
        .map(|p| part_hull_volume(mesh, &part_of_face, p))
        .sum();
    Cut {
        part_of_face,
        parts: parts as usize,
        hull_volume_sum,
    }
}

/// The volume of the convex hull of the vertices of the faces labelled `part` (0 when they
/// span no volume).
pub(super) fn part_hull_volume(mesh: &TriMesh, part_of_face: &[u32], part: u32) -> Real {
    let mut used = vec![false; mesh.vertices.len()];
    let mut points: Vec<Point> = Vec::new();
    for (t, _) in mesh
        .faces
        .iter()
        .zip(part_of_face)
        .filter(|(_, l)| **l == part)
    {
        for &v in t {
            if !std::mem::replace(&mut used[v as usize], true) {
                points.push(mesh.vertices[v as usize]);
            }
        }
    }
    convex_hull(&points)
        .ok()
        .and_then(|h| MassProperties::of(&h))
        .map_or(0.0, |m| m.volume)
}
