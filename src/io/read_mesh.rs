//! Reading and writing a triangle mesh in the format its name or caller asks for.

use std::path::Path;

use crate::geometry::{Point, TriMesh};

use super::obj_mesh::read_obj_mesh;
use super::ply_mesh::read_ply_mesh;
use super::read_cloud::{format_of, in_file};
use super::{MeshFormat, PlyEncoding, ReadError, write_mesh_obj, write_mesh_ply};

/// Reads a triangle mesh; polygons are fan-triangulated, so their winding is kept.
///
/// Errors: malformed file, a face index out of range, a non-finite vertex, no faces.
pub fn read_mesh(bytes: &[u8], format: MeshFormat) -> Result<TriMesh, ReadError> {
    match format {
        MeshFormat::Ply => read_ply_mesh(bytes),
        MeshFormat::Obj => read_obj_mesh(bytes),
    }
}

/// Reads the mesh file at `path`, in `format` or else the one its extension names. Errors
/// name the file (`reading bunny.obj: line 3: ...`).
pub fn read_mesh_file(
    path: impl AsRef<Path>,
    format: Option<MeshFormat>,
) -> Result<TriMesh, ReadError> {
    let path = path.as_ref();
    in_file(path, || {
        let format = format_of(path, format, MeshFormat::from_extension)?;
        read_mesh(&std::fs::read(path)?, format)
    })
}

/// Writes `mesh` in `format`: PLY as binary little-endian (exact doubles, compact), OBJ as text.
pub fn write_mesh(mesh: &TriMesh, format: MeshFormat) -> Vec<u8> {
    match format {
        MeshFormat::Ply => write_mesh_ply(mesh, PlyEncoding::BinaryLittleEndian),
        MeshFormat::Obj => write_mesh_obj(mesh),
    }
}

/// A mesh from parsed vertices and in-range faces, checked to have finite vertices and at
/// least one face.
pub(crate) fn checked_mesh(
    vertices: Vec<Point>,
    faces: Vec<[u32; 3]>,
) -> Result<TriMesh, ReadError> {
    if let Some(i) = vertices
        .iter()
        .position(|v| !v.iter().all(|c| c.is_finite()))
    {
        return Err(ReadError::record(
            format!("vertex {i}"),
            "non-finite coordinate",
        ));
    }
    if faces.is_empty() {
        return Err(ReadError::NoFaces);
    }
    Ok(TriMesh::new(vertices, faces))
}
