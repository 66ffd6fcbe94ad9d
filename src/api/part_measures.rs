//! The measures of one part of a segmented object, as `include=parts` returns them in
//! `part_measures` (the same fields `graspd analyze --include parts` prints).

use serde::Serialize;

use crate::geometry::Real;
use crate::segment::Part;

/// One entry of `part_measures`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartMeasures {
    /// m³, of the closed part.
    pub volume: Real,
    /// Metres, object frame.
    pub center_of_mass: [Real; 3],
    /// m³.
    pub hull_volume: Real,
    /// volume / hull_volume.
    pub convexity: Real,
    /// Faces of the object mesh in the part.
    pub faces: usize,
}

impl From<&Part> for PartMeasures {
    fn from(part: &Part) -> Self {
        let c = part.center_of_mass;
        Self {
            volume: part.volume,
            center_of_mass: [c.x, c.y, c.z],
            hull_volume: part.hull_volume,
            convexity: part.convexity,
            faces: part.faces.len(),
        }
    }
}
