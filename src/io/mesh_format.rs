//! Which mesh format a file is in, from its extension.

use std::fmt;
use std::str::FromStr;

use super::ReadError;

/// A triangle-mesh file format graspd reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeshFormat {
    /// Stanford PLY with a `face` element (read: ASCII or binary; written: binary little-endian).
    Ply,
    /// Wavefront OBJ (`v` and `f` lines).
    Obj,
}

impl MeshFormat {
    /// The format of a file extension (without the dot, any case): `ply` or `obj`.
    pub fn from_extension(extension: &str) -> Option<Self> {
        match extension.to_ascii_lowercase().as_str() {
            "ply" => Some(Self::Ply),
            "obj" => Some(Self::Obj),
            _ => None,
        }
    }

    /// The extension and name of the format.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ply => "ply",
            Self::Obj => "obj",
        }
    }
}

impl FromStr for MeshFormat {
    type Err = ReadError;

    fn from_str(name: &str) -> Result<Self, ReadError> {
        Self::from_extension(name).ok_or_else(|| ReadError::UnknownFormat(name.to_string()))
    }
}

impl fmt::Display for MeshFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
