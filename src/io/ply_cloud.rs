//! Point clouds as PLY: read from any PLY with a vertex element, written with `x y z [nx ny nz]`.

use std::fmt::Write as _;

use crate::geometry::{PointCloud, Real};

use super::ply_body::read_ply_body;
use super::{PlyEncoding, Precision, ReadError};

/// Reads the vertex element of a PLY file as a cloud (faces and other elements ignored).
pub(crate) fn read_ply_cloud(bytes: &[u8]) -> Result<PointCloud, ReadError> {
    let body = read_ply_body(bytes, false)?;
    Ok(PointCloud::new(body.points, body.normals)?)
}

/// Writes `cloud` as PLY: `x y z` and, when the cloud has them, `nx ny nz`, as `float` or
/// `double` by `precision`.
pub fn write_cloud_ply(cloud: &PointCloud, encoding: PlyEncoding, precision: Precision) -> Vec<u8> {
    let ty = match precision {
        Precision::Single => "float",
        Precision::Double => "double",
    };
    let mut header = format!(
        "ply\nformat {} 1.0\ncomment written by graspd\n",
        encoding.name()
    );
    let _ = writeln!(header, "element vertex {}", cloud.len());
    let names: &[&str] = if cloud.normals().is_some() {
        &["x", "y", "z", "nx", "ny", "nz"]
    } else {
        &["x", "y", "z"]
    };
    for name in names {
        let _ = writeln!(header, "property {ty} {name}");
    }
    header.push_str("end_header\n");
    let mut out = header.into_bytes();
    let rows = cloud.points().iter().enumerate().map(|(i, p)| {
        let mut row = [p.x, p.y, p.z, 0.0, 0.0, 0.0];
        if let Some(normals) = cloud.normals() {
            row[3..].copy_from_slice(normals[i].as_slice());
        }
        row
    });
    for row in rows {
        write_values(&mut out, &row[..names.len()], encoding, precision);
    }
    out
}

/// Appends one record of values in the given encoding (a line of text for ASCII).
pub(crate) fn write_values(
    out: &mut Vec<u8>,
    values: &[Real],
    encoding: PlyEncoding,
    precision: Precision,
) {
    match encoding {
        PlyEncoding::Ascii => {
            let mut line = String::new();
            for (k, &v) in values.iter().enumerate() {
                let sep = if k == 0 { "" } else { " " };
                // `{}` prints the shortest text that parses back to the same value.
                let _ = match precision {
                    Precision::Single => write!(line, "{sep}{}", v as f32),
                    Precision::Double => write!(line, "{sep}{v}"),
                };
            }
            line.push('\n');
            out.extend_from_slice(line.as_bytes());
        }
        PlyEncoding::BinaryLittleEndian | PlyEncoding::BinaryBigEndian => {
            let big = encoding == PlyEncoding::BinaryBigEndian;
            for &v in values {
                match (precision, big) {
                    (Precision::Single, false) => out.extend_from_slice(&(v as f32).to_le_bytes()),
                    (Precision::Single, true) => out.extend_from_slice(&(v as f32).to_be_bytes()),
                    (Precision::Double, false) => out.extend_from_slice(&v.to_le_bytes()),
                    (Precision::Double, true) => out.extend_from_slice(&v.to_be_bytes()),
                }
            }
        }
    }
}
