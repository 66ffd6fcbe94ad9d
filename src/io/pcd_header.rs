//! The header of a PCD file (PCL's format, v0.5–0.7): fields, their layout, the point count
//! and how the data is stored.

use super::ReadError;
use super::text_lines::TextLines;

/// How the data of a PCD file is stored (its `DATA` line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PcdEncoding {
    /// One point per line of text.
    Ascii,
    /// Points as packed little-endian records, one after the other.
    Binary,
    /// The binary fields one column after another, LZF-compressed (PCL's default for large
    /// clouds).
    BinaryCompressed,
}

impl PcdEncoding {
    /// The word of the `DATA` line.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Self::Ascii => "ascii",
            Self::Binary => "binary",
            Self::BinaryCompressed => "binary_compressed",
        }
    }
}

/// One field (`FIELDS` entry) with its `SIZE`, `TYPE` and `COUNT`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PcdField {
    pub(crate) name: String,
    /// Bytes per value: 1, 2, 4 or 8.
    pub(crate) size: usize,
    /// `I` (signed), `U` (unsigned) or `F` (float).
    pub(crate) ty: char,
    /// Values per point (an array field such as a 33-bin histogram has more than one).
    pub(crate) count: usize,
}

impl PcdField {
    /// Bytes the field takes in one binary record.
    pub(crate) fn bytes(&self) -> usize {
        self.size * self.count
    }
}

/// A parsed PCD header.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PcdHeader {
    pub(crate) fields: Vec<PcdField>,
    /// Points in the file, `WIDTH × HEIGHT` for an organised cloud.
    pub(crate) points: u64,
    pub(crate) encoding: PcdEncoding,
    /// Byte offset of the data (just after the `DATA` line).
    pub(crate) body_start: usize,
    /// Number of header lines, the `DATA` line included.
    pub(crate) lines: usize,
}

impl PcdHeader {
    /// Parses the header at the start of `bytes`.
    pub(crate) fn parse(bytes: &[u8]) -> Result<Self, ReadError> {
        let mut names: Option<Vec<String>> = None;
        let mut sizes: Option<Vec<usize>> = None;
        let mut types: Option<Vec<char>> = None;
        let mut counts: Option<Vec<usize>> = None;
        let (mut width, mut height, mut points): (Option<u64>, Option<u64>, Option<u64>) =
            (None, None, None);
        let mut lines = TextLines::new(bytes, 1);
        for line in lines.by_ref() {
            let (number, text) =
                line.map_err(|_| ReadError::header("not a PCD file (not text before DATA)"))?;
            let at = |message: String| ReadError::header(format!("line {number}: {message}"));
            let mut words = text.split_whitespace();
            let Some(keyword) = words.next() else {
                continue;
            };
            if keyword.starts_with('#') {
                continue;
            }
            let values: Vec<&str> = words.collect();
            let number_of = |value: &str| {
                value
                    .parse::<u64>()
                    .map_err(|_| at(format!("'{value}' is not a count")))
            };
            let counts_of = |values: &[&str]| -> Result<Vec<usize>, ReadError> {
                values
                    .iter()
                    .map(|v| number_of(v).map(|n| n as usize))
                    .collect()
            };
            let single = || match values.as_slice() {
                [value] => number_of(value),
                _ => Err(at(format!("{keyword} takes one value"))),
            };
            match keyword.to_ascii_uppercase().as_str() {
                "VERSION" | "VIEWPOINT" => {}
                "FIELDS" | "COLUMNS" => {
                    names = Some(values.iter().map(|s| s.to_string()).collect())
                }
                "SIZE" => sizes = Some(counts_of(&values)?),
                "TYPE" => {
                    let parsed = values.iter().map(|v| match *v {
                        "I" | "U" | "F" => Ok(v.chars().next().unwrap_or('F')),
                        other => Err(at(format!("unknown type '{other}'"))),
                    });
                    types = Some(parsed.collect::<Result<_, _>>()?);
                }
                "COUNT" => counts = Some(counts_of(&values)?),
                "WIDTH" => width = Some(single()?),
                "HEIGHT" => height = Some(single()?),
                "POINTS" => points = Some(single()?),
                "DATA" => {
                    let encoding = match values.as_slice() {
                        ["ascii"] => PcdEncoding::Ascii,
                        ["binary"] => PcdEncoding::Binary,
                        ["binary_compressed"] => PcdEncoding::BinaryCompressed,
                        _ => return Err(at(format!("unknown DATA '{}'", values.join(" ")))),
                    };
                    let fields = fields(names, sizes, types, counts)?;
                    let points = match (points, width) {
                        (Some(points), _) => points,
                        (None, Some(width)) => width
                            .checked_mul(height.unwrap_or(1))
                            .ok_or_else(|| ReadError::header("WIDTH × HEIGHT overflows"))?,
                        (None, None) => return Err(ReadError::header("missing POINTS and WIDTH")),
                    };
                    return Ok(Self {
                        fields,
                        points,
                        encoding,
                        body_start: lines.consumed(),
                        lines: number,
                    });
                }
                _ if number == 1 => return Err(ReadError::header("not a PCD file")),
                // Like PCL, skip entries it does not know (SENSOR_ORIGIN, vendor keys).
                _ => {}
            }
        }
        Err(ReadError::header("no DATA line"))
    }

    /// The index of the field `name`.
    pub(crate) fn field(&self, name: &str) -> Option<usize> {
        self.fields.iter().position(|f| f.name == name)
    }

    /// Bytes per binary record.
    pub(crate) fn stride(&self) -> usize {
        self.fields.iter().map(PcdField::bytes).sum()
    }
}

/// Zips `FIELDS`, `SIZE`, `TYPE` and `COUNT` (default 1 each) into fields.
fn fields(
    names: Option<Vec<String>>,
    sizes: Option<Vec<usize>>,
    types: Option<Vec<char>>,
    counts: Option<Vec<usize>>,
) -> Result<Vec<PcdField>, ReadError> {
    let names = names.ok_or_else(|| ReadError::header("missing FIELDS"))?;
    let sizes = sizes.ok_or_else(|| ReadError::header("missing SIZE"))?;
    let types = types.ok_or_else(|| ReadError::header("missing TYPE"))?;
    let counts = counts.unwrap_or_else(|| vec![1; names.len()]);
    let n = names.len();
    if sizes.len() != n || types.len() != n || counts.len() != n {
        return Err(ReadError::header(format!(
            "{n} FIELDS but {} SIZE, {} TYPE and {} COUNT values",
            sizes.len(),
            types.len(),
            counts.len()
        )));
    }
    let mut fields = Vec::with_capacity(n);
    for (((name, size), ty), count) in names.into_iter().zip(sizes).zip(types).zip(counts) {
        let valid = match ty {
            'F' => matches!(size, 4 | 8),
            _ => matches!(size, 1 | 2 | 4 | 8),
        };
        if !valid {
            return Err(ReadError::header(format!(
                "field {name} has TYPE {ty} with SIZE {size}"
            )));
        }
        // A field's bytes per record stay far below usize::MAX: counts above 2³² are refused.
        if count == 0 || count > u32::MAX as usize {
            return Err(ReadError::header(format!("field {name} has COUNT {count}")));
        }
        fields.push(PcdField {
            name,
            size,
            ty,
            count,
        });
    }
    Ok(fields)
}
