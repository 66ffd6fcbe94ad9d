//! The header of a PLY file: its encoding and the elements with their properties.

use super::ReadError;
use super::text_lines::TextLines;

/// How the body of a PLY file is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlyEncoding {
    /// `format ascii 1.0`: one record per line.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLittleEndian,
    /// `format binary_big_endian 1.0`.
    BinaryBigEndian,
}

impl PlyEncoding {
    /// The word of the header's `format` line.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Self::Ascii => "ascii",
            Self::BinaryLittleEndian => "binary_little_endian",
            Self::BinaryBigEndian => "binary_big_endian",
        }
    }
}

/// A PLY scalar type (`char`/`int8` ... `double`/`float64`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(word: &str) -> Option<Self> {
        Some(match word {
            "char" | "int8" => Self::I8,
            "uchar" | "uint8" => Self::U8,
            "short" | "int16" => Self::I16,
            "ushort" | "uint16" => Self::U16,
            "int" | "int32" => Self::I32,
            "uint" | "uint32" => Self::U32,
            "float" | "float32" => Self::F32,
            "double" | "float64" => Self::F64,
            _ => return None,
        })
    }

    /// Size in bytes of one binary value.
    pub(crate) fn size(self) -> usize {
        match self {
            Self::I8 | Self::U8 => 1,
            Self::I16 | Self::U16 => 2,
            Self::I32 | Self::U32 | Self::F32 => 4,
            Self::F64 => 8,
        }
    }

    /// Decodes one value from the start of `bytes` (at least [`Scalar::size`] long).
    #[inline]
    pub(crate) fn decode(self, bytes: &[u8], big_endian: bool) -> f64 {
        macro_rules! num {
            ($t:ty, $n:literal) => {{
                let mut raw = [0u8; $n];
                raw.copy_from_slice(&bytes[..$n]);
                if big_endian {
                    <$t>::from_be_bytes(raw) as f64
                } else {
                    <$t>::from_le_bytes(raw) as f64
                }
            }};
        }
        match self {
            Self::I8 => bytes[0] as i8 as f64,
            Self::U8 => bytes[0] as f64,
            Self::I16 => num!(i16, 2),
            Self::U16 => num!(u16, 2),
            Self::I32 => num!(i32, 4),
            Self::U32 => num!(u32, 4),
            Self::F32 => num!(f32, 4),
            Self::F64 => num!(f64, 8),
        }
    }
}

/// One property of an element.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Property {
    Scalar {
        name: String,
        ty: Scalar,
    },
    /// `property list <count type> <item type> <name>`.
    List {
        name: String,
        count: Scalar,
        item: Scalar,
    },
}

impl Property {
    pub(crate) fn name(&self) -> &str {
        match self {
            Self::Scalar { name, .. } | Self::List { name, .. } => name,
        }
    }
}

/// One `element <name> <count>` with its properties, in file order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Element {
    pub(crate) name: String,
    pub(crate) count: u64,
    pub(crate) properties: Vec<Property>,
}

impl Element {
    /// The position of the scalar property `name` among the element's scalar properties
    /// (lists left out), which is where a record's decoded values hold it.
    pub(crate) fn scalar(&self, name: &str) -> Option<usize> {
        self.properties
            .iter()
            .filter(|p| matches!(p, Property::Scalar { .. }))
            .position(|p| p.name() == name)
    }

    /// Bytes per binary record, when no property is a list.
    pub(crate) fn fixed_stride(&self) -> Option<usize> {
        self.properties
            .iter()
            .map(|p| match p {
                Property::Scalar { ty, .. } => Some(ty.size()),
                Property::List { .. } => None,
            })
            .sum()
    }
}

/// A parsed PLY header.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PlyHeader {
    pub(crate) encoding: PlyEncoding,
    pub(crate) elements: Vec<Element>,
    /// Byte offset of the body (just after the `end_header` line).
    pub(crate) body_start: usize,
    /// Number of header lines, `end_header` included: the body's first line is this + 1.
    pub(crate) lines: usize,
}

impl PlyHeader {
    /// Parses the header at the start of `bytes`.
    pub(crate) fn parse(bytes: &[u8]) -> Result<Self, ReadError> {
        let is_ply = bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r\n");
        if !is_ply {
            return Err(ReadError::header(
                "not a PLY file (the first line is not 'ply')",
            ));
        }
        let mut lines = TextLines::new(bytes, 1);
        lines.next(); // "ply"
        let mut encoding = None;
        let mut elements: Vec<Element> = Vec::new();
        for line in lines.by_ref() {
            let (number, text) =
                line.map_err(|_| ReadError::header("not text before end_header"))?;
            let words: Vec<&str> = text.split_whitespace().collect();
            let at = |message: String| ReadError::header(format!("line {number}: {message}"));
            match words.as_slice() {
                [] | ["comment", ..] | ["obj_info", ..] => {}
                ["format", name, _version] => {
                    encoding = Some(match *name {
                        "ascii" => PlyEncoding::Ascii,
                        "binary_little_endian" => PlyEncoding::BinaryLittleEndian,
                        "binary_big_endian" => PlyEncoding::BinaryBigEndian,
                        other => return Err(at(format!("unknown format '{other}'"))),
                    })
                }
                ["element", name, count] => {
                    let count = count.parse::<u64>().map_err(|_| {
                        at(format!("element {name} has count '{count}', not a count"))
                    })?;
                    elements.push(Element {
                        name: name.to_string(),
                        count,
                        properties: Vec::new(),
                    });
                }
                ["property", rest @ ..] => {
                    let element = elements
                        .last_mut()
                        .ok_or_else(|| at("property before any element".into()))?;
                    let scalar = |word: &str| {
                        Scalar::parse(word).ok_or_else(|| at(format!("unknown type '{word}'")))
                    };
                    let property = match rest {
                        ["list", count, item, name] => Property::List {
                            name: name.to_string(),
                            count: scalar(count)?,
                            item: scalar(item)?,
                        },
                        [ty, name] => Property::Scalar {
                            name: name.to_string(),
                            ty: scalar(ty)?,
                        },
                        _ => return Err(at(format!("malformed property line '{}'", text.trim()))),
                    };
                    element.properties.push(property);
                }
                ["end_header"] => {
                    let encoding = encoding.ok_or_else(|| ReadError::header("no format line"))?;
                    return Ok(Self {
                        encoding,
                        elements,
                        body_start: lines.consumed(),
                        lines: number,
                    });
                }
                _ => {
                    return Err(at(format!(
                        "unexpected '{}'",
                        super::text_lines::shorten(text.trim())
                    )));
                }
            }
        }
        Err(ReadError::header("no end_header line"))
    }

    /// The element called `name`, with its position among the elements.
    pub(crate) fn element(&self, name: &str) -> Option<(usize, &Element)> {
        self.elements
            .iter()
            .enumerate()
            .find(|(_, e)| e.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_header_lists_its_elements_and_where_the_body_starts() {
        let text = b"ply\nformat binary_big_endian 1.0\ncomment hi\nelement vertex 3\nproperty float x\n\
            property double y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\nBODY";
        let header = PlyHeader::parse(text).unwrap();
        assert_eq!(header.encoding, PlyEncoding::BinaryBigEndian);
        assert_eq!(header.elements.len(), 2);
        assert_eq!(header.elements[0].fixed_stride(), Some(12));
        assert_eq!(header.elements[1].fixed_stride(), None);
        assert_eq!(&text[header.body_start..], b"BODY");
        assert_eq!(header.lines, 9);
    }

    #[test]
    fn an_unknown_type_is_named_with_its_line() {
        let error = PlyHeader::parse(
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
        )
        .unwrap_err();
        assert_eq!(error.to_string(), "header: line 4: unknown type 'float128'");
    }
}
