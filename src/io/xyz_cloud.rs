//! Point clouds as XYZ text: one `x y z [nx ny nz]` per line, separated by spaces, tabs or commas.

use std::fmt::Write as _;

use crate::geometry::{Point, PointCloud, Vector};

use super::ReadError;
use super::text_lines::{TextLines, count_message, parse_number};

/// Reads an XYZ cloud. Blank lines and comments (`#`, and `//` as CloudCompare writes its
/// column names) are skipped. The first point's line fixes whether every line has normals.
pub(crate) fn read_xyz_cloud(bytes: &[u8]) -> Result<PointCloud, ReadError> {
    let mut points = Vec::new();
    let mut normals = Vec::new();
    let mut columns: Option<usize> = None;
    let mut values = [0.0; 6];
    for line in TextLines::new(bytes, 1) {
        let (number, text) = line?;
        let text = text.trim();
        if text.is_empty() || text.starts_with('#') || text.starts_with("//") {
            continue;
        }
        let mut found = 0;
        for token in text
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
        {
            if found < values.len() {
                values[found] = parse_number(token, number)?;
            }
            found += 1;
        }
        let expected = *columns.get_or_insert(found);
        if found != expected || !(found == 3 || found == 6) {
            let expected = if points.is_empty() {
                "3 or 6".to_string()
            } else {
                expected.to_string()
            };
            return Err(ReadError::line(number, count_message(&expected, found)));
        }
        points.push(Point::new(values[0], values[1], values[2]));
        if found == 6 {
            normals.push(Vector::new(values[3], values[4], values[5]));
        }
    }
    let normals = (columns == Some(6)).then_some(normals);
    Ok(PointCloud::new(points, normals)?)
}

/// Writes `cloud` as XYZ text, six columns when it has normals. Values are printed in the
/// shortest form that reads back to the same `f64`, so the round trip is exact.
pub fn write_cloud_xyz(cloud: &PointCloud) -> Vec<u8> {
    let mut out = String::new();
    for (i, p) in cloud.points().iter().enumerate() {
        let _ = write!(out, "{} {} {}", p.x, p.y, p.z);
        if let Some(normals) = cloud.normals() {
            let n = normals[i];
            let _ = write!(out, " {} {} {}", n.x, n.y, n.z);
        }
        out.push('\n');
    }
    out.into_bytes()
}
