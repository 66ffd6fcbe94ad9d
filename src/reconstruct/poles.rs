//! Poles (Amenta, Choi & Kolluri, "The Power Crust"): for each sample, the farthest vertex of
//! its Voronoi cell, and the farthest on the other side of the sample. They approximate the
//! medial axis on both sides of the surface, so the two poles of a sample are one inside and
//! one outside the object.

use super::circumspheres::Ball;
use crate::geometry::{Delaunay3, Real};

/// The two pole tetrahedra of a sample (indices into the Delaunay `tets`).
#[derive(Debug, Clone, Copy)]
pub struct Poles {
    pub first: u32,
    pub second: Option<u32>,
}

/// The poles of the first `n_samples` points of `delaunay`.
pub fn poles(delaunay: &Delaunay3, balls: &[Ball], n_samples: usize) -> Vec<Option<Poles>> {
    // The Voronoi cell of a sample has a vertex at the circumcentre of every incident tet.
    let mut first: Vec<Option<(u32, Real)>> = vec![None; n_samples];
    for (t, tet) in delaunay.tets.iter().enumerate() {
        for &v in &tet.vertices {
            let v = v as usize;
            if v >= n_samples || !balls[t].radius.is_finite() {
                continue;
            }
            let d = (balls[t].center - delaunay.points[v]).norm();
            if first[v].is_none_or(|(_, best)| d > best) {
                first[v] = Some((t as u32, d));
            }
        }
    }
    let mut second: Vec<Option<(u32, Real)>> = vec![None; n_samples];
    for (t, tet) in delaunay.tets.iter().enumerate() {
        for &v in &tet.vertices {
            let v = v as usize;
            let Some((p, _)) = first.get(v).copied().flatten() else {
                continue;
            };
            if !balls[t].radius.is_finite() {
                continue;
            }
            let s = delaunay.points[v];
            let to_first = balls[p as usize].center - s;
            let to_this = balls[t].center - s;
            if to_first.dot(&to_this) >= 0.0 {
                continue;
            }
            let d = to_this.norm();
            if second[v].is_none_or(|(_, best)| d > best) {
                second[v] = Some((t as u32, d));
            }
        }
    }
    first
        .iter()
        .zip(&second)
        .map(|(f, s)| {
            f.map(|(first, _)| Poles {
                first,
                second: s.map(|(t, _)| t),
            })
        })
        .collect()
}
