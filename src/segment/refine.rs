//! Cut refinement (paper III-4): parts that are not graspable merge into their closest
//! neighbour, one at a time, until every part is graspable.

use super::{FaceAdjacency, SegmentOptions, close_part, curvature};
use crate::geometry::{MassProperties, Point, Real, TriMesh, Vector};

/// What refinement needs to know of a part.
struct Measure {
    volume: Real,
    center: Point,
    curvature: Real,
}

fn measure(mesh: &TriMesh, faces: &[u32]) -> Measure {
    let closed = close_part(mesh, faces);
    let curvature = curvature(mesh, faces);
    match MassProperties::of(&closed) {
        Some(m) => Measure {
            volume: m.volume,
            center: m.center_of_mass,
            curvature,
        },
        None => {
            let n = closed.vertices.len().max(1) as Real;
            let c = closed
                .vertices
                .iter()
                .fold(Vector::zeros(), |s, v| s + v.coords)
                / n;
            Measure {
                volume: 0.0,
                center: Point::from(c),
                curvature,
            }
        }
    }
}

/// Merges the non-graspable parts of the labelling `part_of_face` (labels `0..parts`) and
/// returns the faces of each remaining part.
///
/// A part is graspable when its volume exceeds `min_part_fraction` of `object_volume` and its
/// curvature is at least `min_curvature`. The smallest non-graspable part goes first, into the
/// neighbour (a part across one of its cut edges) whose centre of mass is closest to its own;
/// a part with no neighbour goes into the closest part. Stops at one part.
pub fn refine(
    mesh: &TriMesh,
    adjacency: &FaceAdjacency,
    part_of_face: &[u32],
    parts: usize,
    object_volume: Real,
    options: &SegmentOptions,
) -> Vec<Vec<u32>> {
    let mut groups: Vec<Vec<u32>> = vec![Vec::new(); parts];
    for (f, &p) in part_of_face.iter().enumerate() {
        groups[p as usize].push(f as u32);
    }
    groups.retain(|g| !g.is_empty());
    let mut label: Vec<u32> = vec![0; part_of_face.len()];
    for (p, g) in groups.iter().enumerate() {
        for &f in g {
            label[f as usize] = p as u32;
        }
    }
    let mut measures: Vec<Measure> = groups.iter().map(|g| measure(mesh, g)).collect();
    let graspable = |m: &Measure| {
        m.volume > options.min_part_fraction * object_volume && m.curvature >= options.min_curvature
    };
    while groups.len() > 1 {
        let Some(worst) = (0..groups.len())
            .filter(|&p| !graspable(&measures[p]))
            .min_by(|&a, &b| measures[a].volume.total_cmp(&measures[b].volume))
        else {
            break;
        };
        let mut neighbours: Vec<usize> = groups[worst]
            .iter()
            .flat_map(|&f| adjacency.neighbours[f as usize])
            .filter(|&g| g != u32::MAX)
            .map(|g| label[g as usize] as usize)
            .filter(|&p| p != worst)
            .collect();
        neighbours.sort_unstable();
        neighbours.dedup();
        if neighbours.is_empty() {
            neighbours = (0..groups.len()).filter(|&p| p != worst).collect();
        }
        let here = measures[worst].center;
        let Some(into) = neighbours.into_iter().min_by(|&a, &b| {
            (measures[a].center - here)
                .norm()
                .total_cmp(&(measures[b].center - here).norm())
        }) else {
            break;
        };
        let moved = std::mem::take(&mut groups[worst]);
        groups[into].extend(moved);
        groups[into].sort_unstable();
        measures[into] = measure(mesh, &groups[into]);
        groups.swap_remove(worst);
        measures.swap_remove(worst);
        for (p, g) in groups.iter().enumerate() {
            for &f in g {
                label[f as usize] = p as u32;
            }
        }
    }
    groups
}
