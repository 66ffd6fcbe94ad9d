//! Numbered text lines of a byte buffer and the numbers on them, for the text formats.

use super::ReadError;

/// The lines of `bytes[start..]`, numbered from `first_line`, without their `\n` or `\r\n`.
///
/// Yields `(line number, text)`; a line that is not UTF-8 is an error naming it, since every
/// text format graspd reads is ASCII.
pub(crate) struct TextLines<'a> {
    rest: &'a [u8],
    len: usize,
    next_line: usize,
}

impl<'a> TextLines<'a> {
    pub(crate) fn new(bytes: &'a [u8], first_line: usize) -> Self {
        Self {
            rest: bytes,
            len: bytes.len(),
            next_line: first_line,
        }
    }

    /// How many bytes the lines yielded so far took, line ends included.
    pub(crate) fn consumed(&self) -> usize {
        self.len - self.rest.len()
    }
}

impl<'a> Iterator for TextLines<'a> {
    type Item = Result<(usize, &'a str), ReadError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.rest.is_empty() {
            return None;
        }
        let end = memchr::memchr(b'\n', self.rest).unwrap_or(self.rest.len());
        let mut raw = &self.rest[..end];
        self.rest = self.rest.get(end + 1..).unwrap_or(&[]);
        if let [head @ .., b'\r'] = raw {
            raw = head;
        }
        let number = self.next_line;
        self.next_line += 1;
        Some(match std::str::from_utf8(raw) {
            Ok(text) => Ok((number, text)),
            Err(_) => Err(ReadError::line(number, "not text (invalid UTF-8)")),
        })
    }
}

/// Parses one number on line `line`; `nan`, `inf` and `-inf` parse too (as non-finite values
/// that the cloud validation later drops).
pub(crate) fn parse_number(token: &str, line: usize) -> Result<f64, ReadError> {
    token
        .parse::<f64>()
        .map_err(|_| ReadError::line(line, format!("'{}' is not a number", shorten(token))))
}

/// A token cut to a length fit for an error message (garbage input can have megabyte "words").
pub(crate) fn shorten(token: &str) -> String {
    const MAX: usize = 40;
    match token.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}...", &token[..cut]),
        None => token.to_string(),
    }
}

/// `expected N numbers, found M`, the message of a line with the wrong count.
pub(crate) fn count_message(expected: &str, found: usize) -> String {
    format!("expected {expected} numbers, found {found}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_numbered_and_lose_their_line_ends() {
        let lines: Vec<_> = TextLines::new(b"a\r\nb\n\nc", 5)
            .map(Result::unwrap)
            .collect();
        assert_eq!(lines, [(5, "a"), (6, "b"), (7, ""), (8, "c")]);
    }

    #[test]
    fn invalid_utf8_names_its_line() {
        let error = TextLines::new(b"ok\n\xff\xfe\n", 1)
            .nth(1)
            .unwrap()
            .unwrap_err();
        assert_eq!(error.to_string(), "line 2: not text (invalid UTF-8)");
    }
}
