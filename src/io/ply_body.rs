//! The body of a PLY file: vertex positions (and normals) and face index lists, every other
//! property and element skipped, in any of the three encodings.

use crate::geometry::{Point, Vector};

use super::ReadError;
use super::ply_header::{Element, PlyEncoding, PlyHeader, Property, Scalar};
use super::text_lines::{TextLines, count_message, parse_number};

/// What a PLY body holds for graspd.
#[derive(Debug, Default)]
pub(crate) struct PlyBody {
    /// `x y z` of every vertex, as stored (possibly non-finite).
    pub(crate) points: Vec<Point>,
    /// `nx ny nz` of every vertex, when the vertex element has all three.
    pub(crate) normals: Option<Vec<Vector>>,
    /// Polygons fan-triangulated, indices checked against the vertex count. Empty unless
    /// asked for.
    pub(crate) faces: Vec<[u32; 3]>,
}

/// Where the wanted columns of the vertex element are.
struct VertexColumns {
    xyz: [usize; 3],
    normals: Option<[usize; 3]>,
}

/// Reads the vertices (and, with `faces`, the `face` element) of a PLY file.
///
/// Reading stops once everything wanted is read, so a cloud whose faces are cut off still
/// reads. Nothing is allocated from a count in the header before the data for it is known to
/// be there.
pub(crate) fn read_ply_body(bytes: &[u8], faces: bool) -> Result<PlyBody, ReadError> {
    let header = PlyHeader::parse(bytes)?;
    let (vertex_index, vertex) = header
        .element("vertex")
        .ok_or_else(|| ReadError::header("no vertex element"))?;
    let column = |name: &str| vertex.scalar(name);
    let missing = |name: &str| ReadError::header(format!("missing property {name}"));
    let columns = VertexColumns {
        xyz: [
            column("x").ok_or_else(|| missing("x"))?,
            column("y").ok_or_else(|| missing("y"))?,
            column("z").ok_or_else(|| missing("z"))?,
        ],
        normals: match (column("nx"), column("ny"), column("nz")) {
            (Some(a), Some(b), Some(c)) => Some([a, b, c]),
            _ => None,
        },
    };
    let face = if faces {
        let (index, element) = header.element("face").ok_or(ReadError::NoFaces)?;
        let list = face_list_property(element)?;
        Some((index, list))
    } else {
        None
    };
    let last_needed = face.map_or(vertex_index, |(index, _)| index.max(vertex_index));
    let n_vertices = vertex.count;

    let mut body = PlyBody::default();
    let mut reader = BodyReader::new(bytes, &header);
    for (index, element) in header.elements.iter().enumerate().take(last_needed + 1) {
        if index == vertex_index {
            reader.vertices(element, &columns, &mut body)?;
        } else if let Some((_, list)) = face.filter(|(face_index, _)| *face_index == index) {
            reader.faces(element, list, n_vertices, &mut body.faces)?;
        } else {
            reader.skip(element)?;
        }
    }
    Ok(body)
}

/// The property holding a face's vertex indices: `vertex_indices`, `vertex_index`, or the
/// only list property.
fn face_list_property(face: &Element) -> Result<usize, ReadError> {
    let is_list = |p: &Property| matches!(p, Property::List { .. });
    let named = face
        .properties
        .iter()
        .position(|p| is_list(p) && matches!(p.name(), "vertex_indices" | "vertex_index"));
    named
        .or_else(|| face.properties.iter().position(is_list))
        .ok_or_else(|| ReadError::header("element face has no list property vertex_indices"))
}

/// A cursor over the body in its encoding.
struct BodyReader<'a> {
    encoding: PlyEncoding,
    /// The body bytes (binary encodings).
    bytes: &'a [u8],
    /// Offset of the next unread byte in `bytes`.
    pos: usize,
    /// The body lines (ASCII encoding).
    lines: TextLines<'a>,
    /// The number of the last line read, for "file ends" messages.
    last_line: usize,
    /// Offset in `bytes` where the current element's data starts, for "file ends" messages.
    element_start: usize,
}

/// One record's scalar values, in property order, lists left out.
type Values = Vec<f64>;

impl<'a> BodyReader<'a> {
    fn new(bytes: &'a [u8], header: &PlyHeader) -> Self {
        let body = bytes.get(header.body_start..).unwrap_or(&[]);
        Self {
            encoding: header.encoding,
            bytes: body,
            pos: 0,
            lines: TextLines::new(body, header.lines + 1),
            last_line: header.lines,
            element_start: 0,
        }
    }

    fn big_endian(&self) -> bool {
        self.encoding == PlyEncoding::BinaryBigEndian
    }

    fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// An upper bound on the records that can follow, so that a header claiming 10¹² points
    /// does not reserve memory for them: every record takes at least one byte.
    fn capacity_for(&self, count: u64) -> usize {
        let left = match self.encoding {
            PlyEncoding::Ascii => self.bytes.len() - self.lines.consumed(),
            _ => self.remaining(),
        };
        usize::try_from(count).unwrap_or(usize::MAX).min(left)
    }

    fn vertices(
        &mut self,
        element: &Element,
        columns: &VertexColumns,
        body: &mut PlyBody,
    ) -> Result<(), ReadError> {
        self.element_start = self.pos;
        let capacity = self.capacity_for(element.count);
        let mut points = Vec::with_capacity(capacity);
        let mut normals = columns.normals.map(|_| Vec::with_capacity(capacity));
        match (self.encoding, element.fixed_stride()) {
            // The fast path: fixed-size binary records, checked for length once, and only
            // the wanted columns decoded.
            (PlyEncoding::BinaryLittleEndian | PlyEncoding::BinaryBigEndian, Some(stride)) => {
                let data = self.fixed_records(element, stride)?;
                let big = self.big_endian();
                let layout = scalar_layout(element);
                let xyz = columns.xyz.map(|c| layout[c]);
                let normal = columns.normals.map(|n| n.map(|c| layout[c]));
                let value = |record: &[u8], (offset, ty): (usize, Scalar)| {
                    ty.decode(&record[offset..], big)
                };
                for record in data.chunks_exact(stride.max(1)) {
                    points.push(Point::from(xyz.map(|c| value(record, c))));
                    if let (Some(normals), Some(n)) = (&mut normals, normal) {
                        normals.push(Vector::from(n.map(|c| value(record, c))));
                    }
                }
            }
            _ => {
                let mut values = Values::new();
                for i in 0..element.count {
                    self.record(element, i, &mut values, |_, _| Ok(()))?;
                    points.push(Point::from(columns.xyz.map(|c| values[c])));
                    if let (Some(normals), Some(n)) = (&mut normals, columns.normals) {
                        normals.push(Vector::from(n.map(|c| values[c])));
                    }
                }
            }
        }
        body.points = points;
        body.normals = normals;
        Ok(())
    }

    fn faces(
        &mut self,
        element: &Element,
        list: usize,
        n_vertices: u64,
        faces: &mut Vec<[u32; 3]>,
    ) -> Result<(), ReadError> {
        self.element_start = self.pos;
        faces.reserve(self.capacity_for(element.count));
        let mut values = Values::new();
        let mut polygon: Vec<u32> = Vec::new();
        for i in 0..element.count {
            polygon.clear();
            self.record(element, i, &mut values, |property, items| {
                if property != list {
                    return Ok(());
                }
                for &v in items {
                    if !(v >= 0.0 && v.fract() == 0.0 && v < n_vertices as f64) {
                        return Err(format!(
                            "vertex index {v} out of range for {n_vertices} vertices"
                        ));
                    }
                    polygon.push(v as u32);
                }
                Ok(())
            })?;
            if polygon.len() < 3 {
                return Err(ReadError::record(
                    format!("face {i}"),
                    format!("{} vertices, a face needs at least 3", polygon.len()),
                ));
            }
            // Fan triangulation keeps the polygon's winding, hence its outward normal.
            for k in 1..polygon.len() - 1 {
                faces.push([polygon[0], polygon[k], polygon[k + 1]]);
            }
        }
        Ok(())
    }

    fn skip(&mut self, element: &Element) -> Result<(), ReadError> {
        self.element_start = self.pos;
        match (self.encoding, element.fixed_stride()) {
            (PlyEncoding::BinaryLittleEndian | PlyEncoding::BinaryBigEndian, Some(stride)) => {
                self.fixed_records(element, stride).map(|_| ())
            }
            _ => {
                let mut values = Values::new();
                for i in 0..element.count {
                    self.record(element, i, &mut values, |_, _| Ok(()))?;
                }
                Ok(())
            }
        }
    }

    /// The bytes of all records of a fixed-stride binary element, or where they stop.
    fn fixed_records(&mut self, element: &Element, stride: usize) -> Result<&'a [u8], ReadError> {
        let got = self.remaining() as u64;
        let need = element.count.checked_mul(stride as u64).ok_or_else(|| {
            ReadError::header(format!(
                "element {} has too many records ({})",
                element.name, element.count
            ))
        })?;
        if need > got {
            let first_cut = got / (stride.max(1) as u64);
            return Err(ReadError::Truncated {
                what: format!("{} {first_cut}", element.name),
                got,
                need,
            });
        }
        let start = self.pos;
        self.pos += need as usize;
        Ok(&self.bytes[start..self.pos])
    }

    /// Reads record `i` of `element`: its scalar values into `values` (in property order,
    /// lists left out) and each list's items to `on_list(property index, items)`.
    fn record(
        &mut self,
        element: &Element,
        i: u64,
        values: &mut Values,
        mut on_list: impl FnMut(usize, &[f64]) -> Result<(), String>,
    ) -> Result<(), ReadError> {
        values.clear();
        let what = || format!("{} {i}", element.name);
        let mut items = Vec::new();
        if self.encoding == PlyEncoding::Ascii {
            let (line, text) = loop {
                match self.lines.next() {
                    Some(Ok((_, text))) if text.trim().is_empty() => continue,
                    Some(line) => break line?,
                    None => {
                        return Err(ReadError::line(
                            self.last_line + 1,
                            format!(
                                "file ends after {i} of {} {} records",
                                element.count, element.name
                            ),
                        ));
                    }
                }
            };
            self.last_line = line;
            let tokens: Vec<&str> = text.split_whitespace().collect();
            let mut next = 0;
            let mut expected = 0;
            let short = |expected: usize| {
                ReadError::line(line, count_message(&expected.to_string(), tokens.len()))
            };
            for (p, property) in element.properties.iter().enumerate() {
                match property {
                    Property::Scalar { .. } => {
                        expected += 1;
                        let token = tokens.get(next).ok_or_else(|| short(expected))?;
                        values.push(parse_number(token, line)?);
                        next += 1;
                    }
                    Property::List { .. } => {
                        expected += 1;
                        let token = tokens.get(next).ok_or_else(|| short(expected))?;
                        let n = list_length(parse_number(token, line)?)
                            .map_err(|m| ReadError::line(line, m))?;
                        next += 1;
                        expected = expected.saturating_add(n);
                        let end = next
                            .checked_add(n)
                            .filter(|&end| end <= tokens.len())
                            .ok_or_else(|| short(expected))?;
                        items.clear();
                        for token in &tokens[next..end] {
                            items.push(parse_number(token, line)?);
                        }
                        next = end;
                        on_list(p, &items).map_err(|m| ReadError::record(what(), m))?;
                    }
                }
            }
            if next != tokens.len() {
                return Err(ReadError::line(
                    line,
                    count_message(&expected.to_string(), tokens.len()),
                ));
            }
        } else {
            let big = self.big_endian();
            let start = self.element_start;
            for (p, property) in element.properties.iter().enumerate() {
                match *property {
                    Property::Scalar { ty, .. } => {
                        let value = self.take(ty, start, &what)?;
                        values.push(value);
                    }
                    Property::List { count, item, .. } => {
                        let n = list_length(self.take(count, start, &what)?)
                            .map_err(|m| ReadError::record(what(), m))?;
                        let size = n.saturating_mul(item.size());
                        if size > self.remaining() {
                            let got = (self.bytes.len() - start) as u64;
                            let need = (self.pos - start) as u64 + size as u64;
                            return Err(ReadError::Truncated {
                                what: what(),
                                got,
                                need,
                            });
                        }
                        items.clear();
                        let data = &self.bytes[self.pos..self.pos + size];
                        items.extend(data.chunks_exact(item.size()).map(|b| item.decode(b, big)));
                        self.pos += size;
                        on_list(p, &items).map_err(|m| ReadError::record(what(), m))?;
                    }
                }
            }
        }
        Ok(())
    }

    /// Decodes one binary scalar, or says where the record `what` of the element begun at
    /// `start` is cut.
    fn take(
        &mut self,
        ty: Scalar,
        start: usize,
        what: &impl Fn() -> String,
    ) -> Result<f64, ReadError> {
        let size = ty.size();
        if size > self.remaining() {
            let got = (self.bytes.len() - start) as u64;
            let need = (self.pos - start + size) as u64;
            return Err(ReadError::Truncated {
                what: what(),
                got,
                need,
            });
        }
        let value = ty.decode(&self.bytes[self.pos..], self.big_endian());
        self.pos += size;
        Ok(value)
    }
}

/// Offsets and types of the scalar properties of a list-free element.
fn scalar_layout(element: &Element) -> Vec<(usize, Scalar)> {
    let mut offset = 0;
    element
        .properties
        .iter()
        .filter_map(|p| match p {
            Property::Scalar { ty, .. } => {
                let at = offset;
                offset += ty.size();
                Some((at, *ty))
            }
            Property::List { .. } => None,
        })
        .collect()
}

/// A list's length as read: a non-negative integer.
fn list_length(value: f64) -> Result<usize, String> {
    if value >= 0.0 && value.fract() == 0.0 && value <= u32::MAX as f64 {
        Ok(value as usize)
    } else {
        Err(format!("list length {value} is not a count"))
    }
}
