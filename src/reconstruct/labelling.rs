//! Inside/outside labels for the Delaunay tetrahedra, grown greedily from the shield
//! (the labelling step of the Power Crust, applied to all tetrahedra as the Robust Crust does).
//!
//! Evidence is exchanged across shared faces: two balls that overlap deeply
//! ([`intersection_cosine`] near 1) are on the same side of the surface, two that barely touch
//! (near −1) are on opposite sides, and the two poles of one sample are on opposite sides.
//! When the cloud has normals, each tetrahedron also gets a prior: whether its centroid lies
//! behind or in front of its vertices' tangent planes, `weight` times as strong as the cosine
//! of its balls (see [`super::ReconstructOptions::guide_weight`]). The tetrahedron with the
//! clearest evidence is labelled first, so doubtful ones (slivers flat on the surface) are
//! decided last, by their confident neighbours.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::circumspheres::{Ball, intersection_cosine};
use super::poles::Poles;
use crate::geometry::{Delaunay3, NO_TET, Point, Real, Vector};

/// Which side of the surface a tetrahedron is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Inside,
    Outside,
}

/// A tetrahedron's label and whether it may still be changed by the manifold repair.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Label {
    pub side: Side,
    /// Touches the shield or the enclosing tetrahedron: outside for certain.
    pub fixed: bool,
}

/// The outward face opposite each vertex of a positively oriented tetrahedron.
pub const FACES: [[usize; 3]; 4] = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]];

/// The corners of the face of tetrahedron `t` opposite its vertex `i`, wound outward.
pub fn face(delaunay: &Delaunay3, t: usize, i: usize) -> [Point; 3] {
    let v = delaunay.tets[t].vertices;
    FACES[i].map(|k| delaunay.points[v[k] as usize])
}

#[derive(PartialEq)]
struct Entry {
    priority: Real,
    tet: u32,
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        self.priority
            .total_cmp(&other.priority)
            .then(other.tet.cmp(&self.tet))
    }
}

/// Evidence that a tetrahedron a camera saw through is outside ([`super::free_space`]): above
/// every guide's vote and every ball's, below the shield's certainty, so that the manifold
/// step may still fill such a tetrahedron that ends up enclosed.
pub const FREE_SPACE_EVIDENCE: Real = 1e6;

/// Labels every tetrahedron of `delaunay`; vertices at and above `n_samples` are the shield's
/// and the enclosing tetrahedron's. `normals` guide the labels with the `weight` of their
/// votes; the tetrahedra `free` marks are outside by [`FREE_SPACE_EVIDENCE`].
pub fn label(
    delaunay: &Delaunay3,
    balls: &[Ball],
    poles: &[Option<Poles>],
    n_samples: usize,
    normals: Option<&[Vector]>,
    weight: Real,
    free: Option<&[bool]>,
) -> Vec<Label> {
    let n = delaunay.tets.len();
    // Evidence for each side, the strongest single piece (as in the Power Crust).
    let mut inside = vec![0.0; n];
    let mut outside = vec![0.0; n];
    let mut side: Vec<Option<Side>> = vec![None; n];
    let mut fixed = vec![false; n];
    let mut heap = BinaryHeap::new();

    if let Some(normals) = normals {
        for (t, tet) in delaunay.tets.iter().enumerate() {
            if tet.vertices.iter().any(|&v| v as usize >= n_samples) {
                continue;
            }
            let corners = delaunay.corners(t);
            let centroid = delaunay.centroid(t);
            let vote: Real = tet
                .vertices
                .iter()
                .zip(&corners)
                .map(|(&v, p)| {
                    (centroid - p)
                        .try_normalize(0.0)
                        .map_or(0.0, |d| normals[v as usize].dot(&d))
                })
                .sum::<Real>()
                / 4.0;
            // No vote (corners without normals: estimated ones that could not be oriented) is
            // no evidence, so that a zero guide labels as no guide does.
            if vote == 0.0 {
                continue;
            }
            let vote = weight * vote;
            if vote < 0.0 {
                inside[t] = -vote;
            } else {
                outside[t] = vote;
            }
            heap.push(Entry {
                priority: vote.abs(),
                tet: t as u32,
            });
        }
    }

    for t in (free.unwrap_or_default().iter().enumerate()).filter_map(|(t, &f)| f.then_some(t)) {
        outside[t] = FREE_SPACE_EVIDENCE;
        heap.push(Entry {
            priority: FREE_SPACE_EVIDENCE,
            tet: t as u32,
        });
    }

    // Which samples have tetrahedron t as a pole, for the pole-pair rule.
    let mut pole_of: Vec<(u32, u32)> = Vec::new(); // (pole tet, the other pole tet)
    for p in poles.iter().flatten() {
        if let Some(second) = p.second {
            pole_of.push((p.first, second));
            pole_of.push((second, p.first));
        }
    }
    pole_of.sort_unstable();

    for (t, tet) in delaunay.tets.iter().enumerate() {
        if tet.vertices.iter().any(|&v| v as usize >= n_samples) {
            fixed[t] = true;
            outside[t] = Real::INFINITY;
            heap.push(Entry {
                priority: Real::INFINITY,
                tet: t as u32,
            });
        }
    }

    let evidence = |t: usize,
                    s: Side,
                    strength: Real,
                    inside: &mut [Real],
                    outside: &mut [Real]|
     -> Option<Real> {
        let slot = match s {
            Side::Inside => &mut inside[t],
            Side::Outside => &mut outside[t],
        };
        if strength > *slot {
            *slot = strength;
            Some((inside[t] - outside[t]).abs())
        } else {
            None
        }
    };

    while let Some(Entry { tet, .. }) = heap.pop() {
        let t = tet as usize;
        if side[t].is_some() {
            continue;
        }
        let s = if inside[t] > outside[t] {
            Side::Inside
        } else {
            Side::Outside
        };
        side[t] = Some(s);
        let other = match s {
            Side::Inside => Side::Outside,
            Side::Outside => Side::Inside,
        };
        for i in 0..4 {
            let nb = delaunay.tets[t].neighbors[i];
            if nb == NO_TET || side[nb as usize].is_some() {
                continue;
            }
            let cos = intersection_cosine(face(delaunay, t, i), &balls[t], &balls[nb as usize]);
            let (towards, strength) = if cos >= 0.0 { (s, cos) } else { (other, -cos) };
            if let Some(priority) =
                evidence(nb as usize, towards, strength, &mut inside, &mut outside)
            {
                heap.push(Entry { priority, tet: nb });
            }
        }
        let start = pole_of.partition_point(|&(p, _)| p < tet);
        for &(_, partner) in pole_of[start..].iter().take_while(|&&(p, _)| p == tet) {
            if side[partner as usize].is_none()
                && let Some(priority) =
                    evidence(partner as usize, other, 1.0, &mut inside, &mut outside)
            {
                heap.push(Entry {
                    priority,
                    tet: partner,
                });
            }
        }
    }
    side.iter()
        .zip(&fixed)
        .map(|(s, &fixed)| Label {
            side: s.unwrap_or(Side::Outside),
            fixed,
        })
        .collect()
}
