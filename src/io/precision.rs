//! The scalar type a writer stores coordinates as.

/// The scalar type a writer stores coordinates as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precision {
    /// 32-bit floats (`float` in PLY, `F 4` in PCD): what sensors produce, half the size.
    Single,
    /// 64-bit floats: round-trips a [`crate::geometry::Real`] exactly.
    Double,
}
