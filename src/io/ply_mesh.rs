//! Triangle meshes as PLY: read with polygons fan-triangulated, written binary little-endian.

use std::fmt::Write as _;

use crate::geometry::TriMesh;

use super::ply_body::read_ply_body;
use super::ply_cloud::write_values;
use super::{PlyEncoding, Precision, ReadError};

/// Reads the vertices and faces of a PLY mesh (any encoding, any list types).
pub(crate) fn read_ply_mesh(bytes: &[u8]) -> Result<TriMesh, ReadError> {
    let body = read_ply_body(bytes, true)?;
    super::read_mesh::checked_mesh(body.points, body.faces)
}

/// Writes `mesh` as PLY: vertices as `double` (exact), faces as `list uchar int vertex_indices`.
///
/// [`super::write_mesh`] picks binary little-endian: a third of the ASCII size, exact, fast to
/// write and read, and read by every mesh tool (MeshLab, Blender, trimesh, Open3D).
pub fn write_mesh_ply(mesh: &TriMesh, encoding: PlyEncoding) -> Vec<u8> {
    let mut header = format!(
        "ply\nformat {} 1.0\ncomment written by graspd\n",
        encoding.name()
    );
    let _ = writeln!(header, "element vertex {}", mesh.vertices.len());
    header.push_str("property double x\nproperty double y\nproperty double z\n");
    let _ = writeln!(header, "element face {}", mesh.faces.len());
    header.push_str("property list uchar int vertex_indices\nend_header\n");
    let mut out = header.into_bytes();
    for v in &mesh.vertices {
        write_values(&mut out, v.coords.as_slice(), encoding, Precision::Double);
    }
    for face in &mesh.faces {
        match encoding {
            PlyEncoding::Ascii => {
                out.extend_from_slice(format!("3 {} {} {}\n", face[0], face[1], face[2]).as_bytes())
            }
            PlyEncoding::BinaryLittleEndian | PlyEncoding::BinaryBigEndian => {
                out.push(3);
                for &v in face {
                    // `int` is signed 32-bit; indices past i32::MAX do not occur in a mesh
                    // that fits in memory as `TriMesh`.
                    let v = v as i32;
                    out.extend_from_slice(&match encoding {
                        PlyEncoding::BinaryBigEndian => v.to_be_bytes(),
                        _ => v.to_le_bytes(),
                    });
                }
            }
        }
    }
    out
}
