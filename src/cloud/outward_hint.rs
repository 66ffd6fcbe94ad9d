//! What a cloud's origin tells of which way its surface faces, before any mesh: a scene's
//! observed points face the camera that saw them, its mirrored points face the mirror image
//! of that, and its footprint faces the table (docs/method.md, section "Completion of the
//! unseen side", *Outward hints*). The orientation of estimated normals turns by it the
//! points of a patch that the first mesh's votes leave undecided
//! ([`super::PointAxes::hinted`]), which a completed cloud's first mesh does over whole
//! regions where the completion left gaps.

use std::fmt;
use std::sync::Arc;

use crate::geometry::{Point, Vector};

/// What tells, for a point, a direction within 90° of its outward normal.
type Outward = dyn Fn(&Point) -> Option<Vector> + Send + Sync;

/// Per point: a direction within 90° of its outward normal, where one is known.
#[derive(Clone)]
pub struct OutwardHint(Arc<Outward>);

impl OutwardHint {
    /// The hint `outward` tells: for a point, a direction its outward normal is known to lie
    /// within 90° of, or none.
    pub fn new(outward: impl Fn(&Point) -> Option<Vector> + Send + Sync + 'static) -> Self {
        Self(Arc::new(outward))
    }

    /// The direction known to lie within 90° of the outward normal at `p`, if any.
    pub fn at(&self, p: &Point) -> Option<Vector> {
        (self.0)(p)
    }
}

impl fmt::Debug for OutwardHint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("OutwardHint")
    }
}

/// Two hints are equal when they are the same one.
impl PartialEq for OutwardHint {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}
