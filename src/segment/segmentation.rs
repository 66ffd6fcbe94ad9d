//! The result of a segmentation: closed parts and a part label per face of the object.

use crate::geometry::{Point, Real, TriMesh};

/// One graspable part of an object.
#[derive(Debug, Clone)]
pub struct Part {
    /// The part as a closed, outward mesh: its faces of the object mesh plus the caps over the
    /// loops where it was cut (see [`close_part`](super::close_part)).
    pub mesh: TriMesh,
    /// Volume of the closed part, m³.
    pub volume: Real,
    /// Centre of mass of the closed part (uniform density), object frame, metres.
    pub center_of_mass: Point,
    /// Volume of the part's convex hull, m³.
    pub hull_volume: Real,
    /// `volume / hull_volume`, in [0, 1].
    pub convexity: Real,
    /// The part's own surface curvature (see [`curvature`](super::curvature)).
    pub curvature: Real,
    /// Indices of the object-mesh faces that make up the part, ascending.
    pub faces: Vec<u32>,
}

/// Which core a cut trial scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Core {
    /// The vertices whose mirror image is on the hull of all mirror images (eqs. (6)–(7)).
    Mirrored,
    /// The vertices seen from the mirroring centre (see
    /// [`seen_vertices`](super::seen_vertices)).
    Seen,
}

/// One cut trial, as reported.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trial {
    /// The core whose hull was scaled.
    pub core: Core,
    /// The scale of the core hull.
    pub scale: Real,
    /// Sum over the cut's parts of their hull volumes, m³.
    pub hull_volume_sum: Real,
}

/// An object split into parts (one part, the whole object, when it is simple).
#[derive(Debug, Clone)]
pub struct Segmentation {
    /// The parts, largest volume first.
    pub parts: Vec<Part>,
    /// For each face of the object mesh, the index of its part in `parts`.
    pub part_of_face: Vec<u32>,
    /// The chosen cut trial; `None` when the object was not cut (simple, a core that spans
    /// no volume, or no cut simpler than the whole).
    pub chosen: Option<Trial>,
    /// Every trial made, for each core in order of scale.
    pub trials: Vec<Trial>,
    /// Convexity of the object, as handed to [`segment`](super::segment): volume / hull
    /// volume.
    pub convexity: Real,
    /// Convexity of the decomposition, Σ part volumes / Σ part hull volumes, minus the
    /// object's convexity (0 when it was not cut).
    pub convexity_gain: Real,
}

impl Segmentation {
    /// Σ of the parts' hull volumes, m³.
    pub fn hull_volume_sum(&self) -> Real {
        self.parts.iter().map(|p| p.hull_volume).sum()
    }

    /// Σ of the parts' volumes, m³.
    pub fn volume_sum(&self) -> Real {
        self.parts.iter().map(|p| p.volume).sum()
    }
}
