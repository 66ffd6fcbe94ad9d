//! Manifold extraction (paper II-C): relabel tetrahedra until the inside is a single solid
//! whose boundary is a closed 2-manifold.
//!
//! The boundary of a set of tetrahedra is always closed and consistently oriented; what can go
//! wrong is at a vertex where the inside tetrahedra around it (or the outside ones) fall into
//! more than one group, linked only through an edge or the vertex itself. A vertex is manifold
//! exactly when, among its incident tetrahedra, the inside ones are face-connected and the
//! outside ones are face-connected: the link sphere is then split into two discs, and the
//! surface near the vertex is a single disc. Every defect is repaired by flipping the smaller
//! groups — whichever of filling (outside → inside) and carving (inside → outside) flips fewer
//! tetrahedra — and the repair is repeated at the vertices of the flipped tetrahedra. Stray
//! pieces are removed first: inside components much smaller than the largest, and outside
//! cavities sealed off from the shield.

use std::collections::VecDeque;

use super::labelling::{Label, Side};
use crate::geometry::{Delaunay3, NO_TET};

/// After this many fills at a vertex, only carving is allowed there. Carving only shrinks the
/// inside, so the repair always ends; and a budget per vertex, not a shared one, keeps two
/// neighbours that undo each other's repair (one carves what the other fills, over and over)
/// from using up the fills of every other vertex, which would then be carved instead.
const MAX_FILLS_PER_VERTEX: u8 = 4;
/// Inside components smaller than this fraction of the largest are stray pieces and removed;
/// larger ones are kept. An object of two lumps whose neck the sampling does not resolve is
/// then two solids, not one lump (an 800-point sample of the dev random_946, a union of convex
/// pieces, lost a fifth of its volume and 28 % of its points to keeping the largest only).
const MIN_SOLID_FRACTION: f64 = 0.1;
/// Rounds of mixed repair before carving only, and the limit on all rounds.
const MIXED_ROUNDS: usize = 6;
const MAX_ROUNDS: usize = 64;

/// Relabels `labels` in place until the inside is one face-connected solid with a manifold
/// boundary. `is_sample` tells the cloud's points from the shield's.
pub fn make_manifold(delaunay: &Delaunay3, labels: &mut [Label], is_sample: impl Fn(u32) -> bool) {
    let n_points = delaunay.points.len();
    // Vertex → incident tetrahedra, as compressed rows.
    let mut start = vec![0u32; n_points + 1];
    for tet in &delaunay.tets {
        for &v in &tet.vertices {
            start[v as usize + 1] += 1;
        }
    }
    for i in 0..n_points {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut star = vec![0u32; start[n_points] as usize];
    for (t, tet) in delaunay.tets.iter().enumerate() {
        for &v in &tet.vertices {
            star[fill[v as usize] as usize] = t as u32;
            fill[v as usize] += 1;
        }
    }
    let star_of = |v: u32| &star[start[v as usize] as usize..start[v as usize + 1] as usize];

    let mut fills = vec![0u8; n_points];
    // Mixed repairs for a few rounds, then carving only (which can only shrink the inside,
    // so it ends), without refilling bubbles.
    // The first round checks every sample; later ones only the vertices of the tetrahedra
    // that the component filter flipped, since every repair re-checks its own neighbourhood.
    let mut queue: VecDeque<u32> = (0..n_points as u32).filter(|&v| is_sample(v)).collect();
    let mut queued = vec![false; n_points];
    for round in 0..MAX_ROUNDS {
        let carve_only = round >= MIXED_ROUNDS;
        let filtered = keep_largest_solid(delaunay, labels, !carve_only);
        if round > 0 && filtered.is_empty() {
            break;
        }
        for &t in &filtered {
            for &w in &delaunay.tets[t as usize].vertices {
                queue.push_back(w);
            }
        }
        queue.retain(|&v| is_sample(v) && !std::mem::replace(&mut queued[v as usize], true));
        let mut mark = vec![u32::MAX; delaunay.tets.len()];
        let mut stamp = 0u32;
        while let Some(v) = queue.pop_front() {
            queued[v as usize] = false;
            let tets = star_of(v);
            stamp += 1;
            let inside = groups(delaunay, labels, v, tets, Side::Inside, &mut mark, stamp);
            stamp += 1;
            let outside = groups(delaunay, labels, v, tets, Side::Outside, &mut mark, stamp);
            if inside.len() <= 1 && outside.len() <= 1 {
                continue;
            }
            // Cost of each repair: the tetrahedra it flips (all groups but the largest).
            let flips = |g: &[Vec<u32>]| -> usize {
                g.iter().map(Vec::len).sum::<usize>() - g.iter().map(Vec::len).max().unwrap_or(0)
            };
            let fixed_outside = |g: &Vec<u32>| g.iter().any(|&t| labels[t as usize].fixed);
            // Filling may not touch the fixed outside: keep a fixed group, fill the others.
            let keep_out = outside.iter().position(fixed_outside).unwrap_or_else(|| {
                (0..outside.len())
                    .max_by_key(|&i| outside[i].len())
                    .unwrap_or(0)
            });
            let fillable = outside
                .iter()
                .enumerate()
                .filter(|&(i, g)| i != keep_out && !fixed_outside(g))
                .count()
                == outside.len().saturating_sub(1);
            let fill_cost = outside
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != keep_out)
                .map(|(_, g)| g.len())
                .sum::<usize>();
            let carve = carve_only
                || !(fillable
                    && fills[v as usize] < MAX_FILLS_PER_VERTEX
                    && outside.len() > 1
                    && (inside.len() <= 1 || fill_cost <= flips(&inside)));
            let flipped: Vec<u32> = if carve {
                // With one inside group (the outside is what is split), carving all of it takes
                // the vertex off the surface.
                let keep = match inside.len() {
                    1 => usize::MAX,
                    _ => (0..inside.len())
                        .max_by_key(|&i| inside[i].len())
                        .unwrap_or(0),
                };
                inside
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != keep)
                    .flat_map(|(_, g)| g.iter().copied())
                    .collect()
            } else {
                fills[v as usize] += 1;
                outside
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != keep_out)
                    .flat_map(|(_, g)| g.iter().copied())
                    .collect()
            };
            let side = if carve { Side::Outside } else { Side::Inside };
            for &t in &flipped {
                labels[t as usize].side = side;
                for &w in &delaunay.tets[t as usize].vertices {
                    if is_sample(w) && !queued[w as usize] {
                        queued[w as usize] = true;
                        queue.push_back(w);
                    }
                }
            }
        }
    }
}

/// The face-connected groups of the tetrahedra in `tets` (the star of `vertex`) on `side`.
fn groups(
    delaunay: &Delaunay3,
    labels: &[Label],
    vertex: u32,
    tets: &[u32],
    side: Side,
    mark: &mut [u32],
    stamp: u32,
) -> Vec<Vec<u32>> {
    let mut result = Vec::new();
    for &t in tets {
        if labels[t as usize].side != side || mark[t as usize] == stamp {
            continue;
        }
        let mut group = vec![t];
        mark[t as usize] = stamp;
        let mut next = 0;
        while next < group.len() {
            let u = group[next];
            next += 1;
            let tet = &delaunay.tets[u as usize];
            for (&n, &opposite) in tet.neighbors.iter().zip(&tet.vertices) {
                // The neighbour across a face through the vertex (any face but the one
                // opposite it) is in the same star.
                if n != NO_TET
                    && opposite != vertex
                    && mark[n as usize] != stamp
                    && labels[n as usize].side == side
                {
                    mark[n as usize] = stamp;
                    group.push(n);
                }
            }
        }
        result.push(group);
    }
    result
}

/// Keeps the largest face-connected inside component (by volume) and those of at least
/// [`MIN_SOLID_FRACTION`] of its volume, and, with
/// `fill_bubbles`, fills outside cavities that the shield cannot reach (bubbles in the solid).
/// Returns the tetrahedra it flipped.
fn keep_largest_solid(delaunay: &Delaunay3, labels: &mut [Label], fill_bubbles: bool) -> Vec<u32> {
    let n = delaunay.tets.len();
    let mut flipped = Vec::new();
    let components = components(delaunay, labels, Side::Inside);
    let volume = |group: &Vec<u32>| -> f64 {
        group
            .iter()
            .map(|&t| {
                let [a, b, c, d] = delaunay.corners(t as usize);
                ((b - a).dot(&(c - a).cross(&(d - a))) / 6.0).abs()
            })
            .sum()
    };
    let volumes: Vec<f64> = components.iter().map(volume).collect();
    if let Some(largest) = (0..components.len()).max_by(|&i, &j| volumes[i].total_cmp(&volumes[j]))
    {
        for (i, group) in components.iter().enumerate() {
            if i != largest && volumes[i] < MIN_SOLID_FRACTION * volumes[largest] {
                for &t in group {
                    labels[t as usize].side = Side::Outside;
                }
                flipped.extend_from_slice(group);
            }
        }
    }
    if !fill_bubbles {
        return flipped;
    }
    // Outside tetrahedra reached from the fixed ones through outside faces.
    let mut reached = vec![false; n];
    let mut queue: Vec<u32> = (0..n as u32)
        .filter(|&t| labels[t as usize].fixed)
        .collect();
    for &t in &queue {
        reached[t as usize] = true;
    }
    while let Some(t) = queue.pop() {
        for nb in delaunay.tets[t as usize].neighbors {
            if nb != NO_TET && !reached[nb as usize] && labels[nb as usize].side == Side::Outside {
                reached[nb as usize] = true;
                queue.push(nb);
            }
        }
    }
    for t in 0..n {
        if labels[t].side == Side::Outside && !reached[t] {
            labels[t].side = Side::Inside;
            flipped.push(t as u32);
        }
    }
    flipped
}

/// The face-connected components of the tetrahedra on `side`.
fn components(delaunay: &Delaunay3, labels: &[Label], side: Side) -> Vec<Vec<u32>> {
    let n = delaunay.tets.len();
    let mut seen = vec![false; n];
    let mut result = Vec::new();
    for t in 0..n {
        if seen[t] || labels[t].side != side {
            continue;
        }
        seen[t] = true;
        let mut group = vec![t as u32];
        let mut next = 0;
        while next < group.len() {
            let u = group[next];
            next += 1;
            for nb in delaunay.tets[u as usize].neighbors {
                if nb != NO_TET && !seen[nb as usize] && labels[nb as usize].side == side {
                    seen[nb as usize] = true;
                    group.push(nb);
                }
            }
        }
        result.push(group);
    }
    result
}
