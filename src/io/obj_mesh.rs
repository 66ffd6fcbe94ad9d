//! Triangle meshes as Wavefront OBJ: `v` and `f` lines read (polygons fan-triangulated,
//! `f 1/2/3` forms, negative indices), everything else (normals, texture, groups) skipped.

use std::fmt::Write as _;

use crate::geometry::{Point, TriMesh};

use super::ReadError;
use super::text_lines::{TextLines, count_message, parse_number};

/// Reads an OBJ mesh.
pub(crate) fn read_obj_mesh(bytes: &[u8]) -> Result<TriMesh, ReadError> {
    let mut vertices: Vec<Point> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut polygon: Vec<u32> = Vec::new();
    for line in TextLines::new(bytes, 1) {
        let (number, text) = line?;
        let mut words = text.split_whitespace();
        match words.next() {
            Some("v") => {
                // `v x y z [w]` or `v x y z r g b` (vertex colours): the first three count.
                let values: Vec<&str> = words.collect();
                if values.len() < 3 {
                    return Err(ReadError::line(number, count_message("3", values.len())));
                }
                let mut xyz = [0.0; 3];
                for (c, token) in xyz.iter_mut().zip(&values) {
                    *c = parse_number(token, number)?;
                }
                vertices.push(Point::from(xyz));
            }
            Some("f") => {
                polygon.clear();
                for word in words {
                    polygon.push(vertex_index(word, vertices.len(), number)?);
                }
                if polygon.len() < 3 {
                    let message = format!("{} vertices, a face needs at least 3", polygon.len());
                    return Err(ReadError::line(number, message));
                }
                // Fan triangulation keeps the polygon's winding, hence its outward normal.
                for k in 1..polygon.len() - 1 {
                    faces.push([polygon[0], polygon[k], polygon[k + 1]]);
                }
            }
            _ => {}
        }
    }
    super::read_mesh::checked_mesh(vertices, faces)
}

/// The 0-based vertex of an `f` entry (`7`, `7/1`, `7//3`, `7/1/3`, or `-1` for the latest
/// vertex), among the `defined` vertices so far.
fn vertex_index(word: &str, defined: usize, line: usize) -> Result<u32, ReadError> {
    let first = word.split('/').next().unwrap_or("");
    let index: i64 = first.parse().map_err(|_| {
        ReadError::line(
            line,
            format!(
                "'{}' is not a vertex index",
                super::text_lines::shorten(word)
            ),
        )
    })?;
    let resolved = match index {
        i if i > 0 => (i - 1) as u64,
        i if i < 0 => (defined as i64 + i) as u64, // wraps to huge when out of range
        _ => u64::MAX,
    };
    if resolved >= defined as u64 || resolved > u32::MAX as u64 {
        return Err(ReadError::line(
            line,
            format!("vertex index {index} out of range for {defined} vertices"),
        ));
    }
    Ok(resolved as u32)
}

/// Writes `mesh` as OBJ (`v` then `f` lines, 1-based). Coordinates are printed in the
/// shortest form that reads back to the same `f64`.
pub fn write_mesh_obj(mesh: &TriMesh) -> Vec<u8> {
    let mut out = String::from("# written by graspd\n");
    for v in &mesh.vertices {
        let _ = writeln!(out, "v {} {} {}", v.x, v.y, v.z);
    }
    for [a, b, c] in &mesh.faces {
        let _ = writeln!(out, "f {} {} {}", a + 1, b + 1, c + 1);
    }
    out.into_bytes()
}
