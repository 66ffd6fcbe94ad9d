//! Completion of the unseen side of one or a few depth views of an object on a table: a mirror
//! plane perpendicular to the table scored by the free space each view saw (Bohg et al., ICRA
//! 2011, "Mind the gap"), the shadow volume where no mirror plane is consistent, and several
//! views merged. Pure computation; the procedure and its constants are in `docs/method.md`,
//! section "Completion of the unseen side".

mod complete;
mod error;
mod mirror_plane;
mod observed_fraction;
mod options;
mod point_noise;
mod round_sections;
mod shadow_volume;
mod surface_smoothing;
mod table_footprint;
mod table_frame;

pub use complete::complete;
pub use error::CompletionError;
pub use observed_fraction::observed_fraction;
pub use options::CompletionOptions;
pub use point_noise::{PointNoise, point_noise};

use crate::cloud::OutwardHint;
use crate::geometry::{Plane, Point, PointCloud, Real};
use crate::reconstruct::FreeSpace;

/// One depth view of the scene, in the cloud's frame.
#[derive(Debug, Clone, Copy)]
pub struct ObservedView<'a> {
    /// The sensor's origin (None: unknown, and the view's free space with it).
    pub viewpoint: Option<Point>,
    /// Every return of this view (table, object, other objects): the space between the sensor
    /// and each of them was seen to be free.
    pub returns: &'a [Point],
    /// The target cluster's returns from this view.
    pub object: &'a [Point],
}

/// What was done to complete the object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CompletionKind {
    /// Nothing added but the object's footprint on the table: no mirror plane had evidence
    /// and no viewpoint was known to extrude along.
    None,
    /// The observed points mirrored in a plane perpendicular to the table.
    Symmetry,
    /// The shadow volume of the one view: the observed surface extruded along the view rays
    /// to the table.
    Extrusion,
    /// Several views merged: mirrored in a plane their free space allows, else closed by the
    /// mesh alone (with the footprint).
    Views,
}

/// An object's observed points and the points completing its unseen side.
#[derive(Debug, Clone)]
pub struct Completion {
    /// The observed object points first, then the completed points; no normals.
    pub cloud: PointCloud,
    /// Per point of `cloud`: measured (true) or completed (false).
    pub observed: Vec<bool>,
    pub kind: CompletionKind,
    /// The mirror plane used, when a symmetry completed the object (its normal points away
    /// from the first viewer, when there is one).
    pub mirror: Option<Plane>,
    /// The measured points' noise: the median RMS distance of a point's neighbours to their
    /// fitted plane, metres.
    pub noise: Real,
    /// The measured points' median nearest-neighbour distance, metres: the completed points
    /// are laid at about this spacing, and `spacing + 2 noise` is a fair tolerance for
    /// [`observed_fraction`].
    pub spacing: Real,
    /// The space the views with a viewpoint saw empty (through it by more than the free
    /// margin), for the mesh to leave outside; none without a viewpoint.
    pub free_space: Option<FreeSpace>,
    /// Which way the surface faces near each point where the completion tells: an observed
    /// point toward its camera (when its view has a viewpoint), a mirrored one the mirror
    /// image of that, the footprint down; none when nothing is told.
    pub outward: Option<OutwardHint>,
}
