//! Why a descriptor could not be computed.

/// Why [`describe`](super::describe) (or one of its stages) failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DescriptorError {
    /// The grid size is not an even number in `8..=512`.
    #[error("descriptor grid {grid} is not an even size in 8..=512")]
    InvalidGrid { grid: usize },
    /// The Zernike order is outside `1..=25`.
    #[error("zernike order {order} is outside 1..=25")]
    InvalidOrder { order: usize },
    /// The mesh encloses no positive volume (empty, open or inverted), so it has no centre of
    /// mass to put the grid on.
    #[error("the mesh encloses no volume ({vertices} vertices, {faces} faces)")]
    NoVolume { vertices: usize, faces: usize },
    /// Every vertex sits at the centre of mass, so there is no size to scale the grid by.
    #[error("the mesh has no extent around its centre of mass")]
    NoExtent,
    /// No voxel centre (or only one) of the `grid`³ voxelisation lies inside the mesh: the
    /// object is thinner than the voxels.
    #[error("fewer than two voxels of the {grid}^3 grid are inside the mesh")]
    NoInsideVoxels { grid: usize },
}
