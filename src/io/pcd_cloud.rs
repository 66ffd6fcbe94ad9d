//! Point clouds as PCD (PCL's format): `x y z` and `normal_x normal_y normal_z` read from
//! ASCII, binary or binary_compressed data, every other field skipped; written with the same.

use std::fmt::Write as _;

use crate::geometry::{Point, PointCloud, Real, Vector};

use super::pcd_header::{PcdField, PcdHeader};
use super::text_lines::{TextLines, count_message, parse_number};
use super::{PcdEncoding, Precision, ReadError, lzf};

/// Where a wanted value sits: its byte offset in a binary record (or, for the compressed
/// layout, the offset of its column per point), its token in an ASCII line, and its size.
#[derive(Clone, Copy)]
struct Column {
    offset: usize,
    token: usize,
    size: usize,
}

/// Reads a PCD cloud. An organised cloud (`HEIGHT` > 1) reads as its `WIDTH × HEIGHT` points
/// with the NaN of missing returns dropped and counted.
pub(crate) fn read_pcd_cloud(bytes: &[u8]) -> Result<PointCloud, ReadError> {
    let header = PcdHeader::parse(bytes)?;
    let column = |name: &str| -> Result<Option<Column>, ReadError> {
        let Some(index) = header.field(name) else {
            return Ok(None);
        };
        let field = &header.fields[index];
        if field.ty != 'F' || field.count != 1 {
            return Err(ReadError::header(format!(
                "field {name} is {} {} × {}, expected one F 4 or F 8",
                field.ty, field.size, field.count
            )));
        }
        let before = &header.fields[..index];
        Ok(Some(Column {
            offset: before.iter().map(PcdField::bytes).sum(),
            token: before.iter().map(|f| f.count).sum(),
            size: field.size,
        }))
    };
    let required = |name: &str| {
        column(name)?.ok_or_else(|| ReadError::header(format!("missing field {name}")))
    };
    let xyz = [required("x")?, required("y")?, required("z")?];
    let normals = match [
        column("normal_x")?,
        column("normal_y")?,
        column("normal_z")?,
    ] {
        [Some(a), Some(b), Some(c)] => Some([a, b, c]),
        _ => None,
    };
    let mut wanted: Vec<Column> = xyz.to_vec();
    wanted.extend(normals.iter().flatten());

    let data = bytes.get(header.body_start..).unwrap_or(&[]);
    let mut rows = Rows {
        points: Vec::new(),
        normals: normals.map(|_| Vec::new()),
    };
    match header.encoding {
        PcdEncoding::Ascii => ascii_rows(data, &header, &wanted, &mut rows)?,
        PcdEncoding::Binary => binary_rows(data, &header, &wanted, &mut rows)?,
        PcdEncoding::BinaryCompressed => compressed_rows(data, &header, &wanted, &mut rows)?,
    };
    Ok(PointCloud::new(rows.points, rows.normals)?)
}

/// The wanted values of one point, `[x, y, z, nx, ny, nz]` (the last three zero when the
/// file has no normals).
type Row = [Real; 6];

/// The points (and normals) read so far.
struct Rows {
    points: Vec<Point>,
    normals: Option<Vec<Vector>>,
}

impl Rows {
    fn reserve(&mut self, n: usize) {
        self.points.reserve(n);
        if let Some(normals) = &mut self.normals {
            normals.reserve(n);
        }
    }

    fn push(&mut self, r: &Row) {
        self.points.push(Point::new(r[0], r[1], r[2]));
        if let Some(normals) = &mut self.normals {
            normals.push(Vector::new(r[3], r[4], r[5]));
        }
    }

    fn len(&self) -> usize {
        self.points.len()
    }
}

fn ascii_rows(
    data: &[u8],
    header: &PcdHeader,
    wanted: &[Column],
    rows: &mut Rows,
) -> Result<(), ReadError> {
    let tokens_per_line: usize = header.fields.iter().map(|f| f.count).sum();
    // Each point takes at least two bytes ("0\n"): a bound that a lying POINTS cannot inflate.
    let capacity = usize::try_from(header.points)
        .unwrap_or(usize::MAX)
        .min(data.len() / 2);
    rows.reserve(capacity);
    let mut tokens: Vec<&str> = Vec::with_capacity(tokens_per_line);
    let mut last_line = header.lines;
    for line in TextLines::new(data, header.lines + 1) {
        if rows.len() as u64 == header.points {
            break;
        }
        let (number, text) = line?;
        last_line = number;
        tokens.clear();
        tokens.extend(text.split_whitespace());
        if tokens.is_empty() {
            continue;
        }
        if tokens.len() != tokens_per_line {
            return Err(ReadError::line(
                number,
                count_message(&tokens_per_line.to_string(), tokens.len()),
            ));
        }
        let mut row = [0.0; 6];
        for (value, column) in row.iter_mut().zip(wanted) {
            *value = parse_number(tokens[column.token], number)?;
        }
        rows.push(&row);
    }
    if (rows.len() as u64) < header.points {
        return Err(ReadError::line(
            last_line + 1,
            format!("file ends after {} of {} points", rows.len(), header.points),
        ));
    }
    Ok(())
}

fn binary_rows(
    data: &[u8],
    header: &PcdHeader,
    wanted: &[Column],
    rows: &mut Rows,
) -> Result<(), ReadError> {
    let stride = header.stride();
    let got = data.len() as u64;
    let need = header.points.saturating_mul(stride as u64);
    if need > got {
        let what = format!("point {}", got / stride.max(1) as u64);
        return Err(ReadError::Truncated { what, got, need });
    }
    let n = header.points as usize; // need ≤ got, so this fits in memory
    rows.reserve(n);
    for record in data[..need as usize].chunks_exact(stride.max(1)) {
        let mut row = [0.0; 6];
        for (value, column) in row.iter_mut().zip(wanted) {
            *value = float(&record[column.offset..], column.size);
        }
        rows.push(&row);
    }
    Ok(())
}

fn compressed_rows(
    data: &[u8],
    header: &PcdHeader,
    wanted: &[Column],
    rows: &mut Rows,
) -> Result<(), ReadError> {
    let what = "binary_compressed data";
    let sizes = data.get(..8).ok_or_else(|| ReadError::Truncated {
        what: what.into(),
        got: data.len() as u64,
        need: 8,
    })?;
    let compressed = u32::from_le_bytes([sizes[0], sizes[1], sizes[2], sizes[3]]) as usize;
    let uncompressed = u32::from_le_bytes([sizes[4], sizes[5], sizes[6], sizes[7]]) as usize;
    let stride = header.stride();
    let n = header.points;
    let expected = n
        .checked_mul(stride as u64)
        .filter(|&e| e == uncompressed as u64)
        .ok_or_else(|| {
            ReadError::record(
                what,
                format!(
                    "holds {uncompressed} bytes, {n} points of {stride} bytes need more or less"
                ),
            )
        })?;
    let stream = data
        .get(8..8 + compressed)
        .ok_or_else(|| ReadError::Truncated {
            what: what.into(),
            got: data.len() as u64,
            need: 8 + compressed as u64,
        })?;
    // Refused before allocating: a 50-byte file must not make us reserve 4 GB.
    if uncompressed > lzf::max_expansion(compressed) {
        return Err(ReadError::record(
            what,
            format!("{compressed} bytes cannot expand to {uncompressed}"),
        ));
    }
    let columns =
        lzf::decompress(stream, expected as usize).map_err(|m| ReadError::record(what, m))?;
    let n = n as usize;
    // Field f's values for all points lie together, starting at n × (f's offset in a record).
    rows.reserve(n);
    for i in 0..n {
        let mut row = [0.0; 6];
        for (value, column) in row.iter_mut().zip(wanted) {
            *value = float(&columns[n * column.offset + i * column.size..], column.size);
        }
        rows.push(&row);
    }
    Ok(())
}

/// A little-endian `F 4` or `F 8` value at the start of `bytes`.
#[inline]
fn float(bytes: &[u8], size: usize) -> Real {
    if size == 8 {
        let mut raw = [0u8; 8];
        raw.copy_from_slice(&bytes[..8]);
        f64::from_le_bytes(raw)
    } else {
        let mut raw = [0u8; 4];
        raw.copy_from_slice(&bytes[..4]);
        f32::from_le_bytes(raw) as Real
    }
}

/// Writes `cloud` as a PCD v0.7 file (`HEIGHT 1`): `x y z` and, when the cloud has them,
/// `normal_x normal_y normal_z`, as `F 4` or `F 8` by `precision`.
pub fn write_cloud_pcd(cloud: &PointCloud, encoding: PcdEncoding, precision: Precision) -> Vec<u8> {
    let names: &[&str] = if cloud.normals().is_some() {
        &["x", "y", "z", "normal_x", "normal_y", "normal_z"]
    } else {
        &["x", "y", "z"]
    };
    let size = match precision {
        Precision::Single => 4,
        Precision::Double => 8,
    };
    let repeat = |word: &str| vec![word; names.len()].join(" ");
    let n = cloud.len();
    let mut out = String::from("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n");
    let _ = writeln!(out, "FIELDS {}", names.join(" "));
    let _ = writeln!(
        out,
        "SIZE {}\nTYPE {}\nCOUNT {}",
        repeat(&size.to_string()),
        repeat("F"),
        repeat("1")
    );
    let _ = writeln!(
        out,
        "WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {}",
        encoding.name()
    );
    let value = |i: usize, k: usize| -> Real {
        match (k, cloud.normals()) {
            (0..3, _) => cloud.points()[i][k],
            (_, Some(normals)) => normals[i][k - 3],
            _ => 0.0,
        }
    };
    let push = |bytes: &mut Vec<u8>, v: Real| match precision {
        Precision::Single => bytes.extend_from_slice(&(v as f32).to_le_bytes()),
        Precision::Double => bytes.extend_from_slice(&v.to_le_bytes()),
    };
    match encoding {
        PcdEncoding::Ascii => {
            for i in 0..n {
                for k in 0..names.len() {
                    let sep = if k == 0 { "" } else { " " };
                    let _ = match precision {
                        Precision::Single => write!(out, "{sep}{}", value(i, k) as f32),
                        Precision::Double => write!(out, "{sep}{}", value(i, k)),
                    };
                }
                out.push('\n');
            }
            out.into_bytes()
        }
        PcdEncoding::Binary => {
            let mut bytes = out.into_bytes();
            for i in 0..n {
                for k in 0..names.len() {
                    push(&mut bytes, value(i, k));
                }
            }
            bytes
        }
        PcdEncoding::BinaryCompressed => {
            let mut columns = Vec::with_capacity(n * names.len() * size);
            for k in 0..names.len() {
                for i in 0..n {
                    push(&mut columns, value(i, k));
                }
            }
            let packed = lzf::compress(&columns);
            let mut bytes = out.into_bytes();
            bytes.extend_from_slice(&(packed.len() as u32).to_le_bytes());
            bytes.extend_from_slice(&(columns.len() as u32).to_le_bytes());
            bytes.extend_from_slice(&packed);
            bytes
        }
    }
}
