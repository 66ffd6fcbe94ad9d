//! Space a camera saw empty, as evidence for the labelling (docs/method.md, section
//! "Completion of the unseen side", *Free space*): a tetrahedron whose centroid a view saw
//! through is outside, whatever its balls say. The crust alone closes what its balls cannot
//! tell apart from the object: the table between a horn's arms, a carrier's windows, the
//! holes of a shape sorter.

use std::fmt;
use std::sync::Arc;

use rayon::prelude::*;

use crate::geometry::{Delaunay3, Point};

/// Whether a point lies in space some view saw empty (through it, farther than a margin).
#[derive(Clone)]
pub struct FreeSpace(Arc<dyn Fn(&Point) -> bool + Send + Sync>);

impl FreeSpace {
    /// The free space `seen_through` tells.
    pub fn new(seen_through: impl Fn(&Point) -> bool + Send + Sync + 'static) -> Self {
        Self(Arc::new(seen_through))
    }

    /// Whether some view saw through `p`.
    pub fn contains(&self, p: &Point) -> bool {
        (self.0)(p)
    }
}

impl fmt::Debug for FreeSpace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("FreeSpace")
    }
}

/// Two free spaces are equal when they are the same one.
impl PartialEq for FreeSpace {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Per tetrahedron of `delaunay`: whether its centroid lies in `free`. Tetrahedra with a
/// corner at or above `n_samples` (the shield's) are outside already and are not asked.
pub fn free_tetrahedra(delaunay: &Delaunay3, n_samples: usize, free: &FreeSpace) -> Vec<bool> {
    (0..delaunay.tets.len())
        .into_par_iter()
        .map(|t| {
            let tet = &delaunay.tets[t];
            if tet.vertices.iter().any(|&v| v as usize >= n_samples) {
                return false;
            }
            free.contains(&delaunay.centroid(t))
        })
        .collect()
}
