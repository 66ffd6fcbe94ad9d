//! Why planning produced no answer.

use crate::grasp::GraspError;
use crate::reconstruct::ReconstructError;
use crate::scene::SceneError;

/// The planner's errors. All but [`PlanError::Cancelled`] are about the input cloud.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    #[error("too few points: {found} remain after cleaning, at least {needed} are needed")]
    TooFewPoints { found: usize, needed: usize },
    #[error("the points are coplanar or collinear: they enclose no volume")]
    Coplanar,
    #[error(transparent)]
    Mesh(#[from] ReconstructError),
    #[error("no grasp: {0}")]
    Grasp(GraspError),
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("planning was cancelled (deadline passed or client gone)")]
    Cancelled,
}

impl PlanError {
    /// A stable, machine-readable code for the error (used in HTTP error bodies).
    pub fn code(&self) -> &'static str {
        match self {
            Self::TooFewPoints { .. } | Self::Mesh(ReconstructError::TooFewPoints(_)) => {
                "too_few_points"
            }
            Self::Coplanar | Self::Mesh(ReconstructError::Coplanar) => "coplanar_points",
            Self::Mesh(ReconstructError::NoSurface) => "no_surface",
            Self::Mesh(
                ReconstructError::LowConfidence { .. } | ReconstructError::Unsupported { .. },
            ) => "low_mesh_confidence",
            Self::Grasp(GraspError::NoTriplet { .. } | GraspError::TooWide { .. }) => "no_grasp",
            Self::Grasp(_) => "bad_grasp_parameters",
            Self::Scene(error) => error.code(),
            Self::Cancelled => "cancelled",
        }
    }
}
