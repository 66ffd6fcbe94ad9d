//! LZF (Marc Lehmann's liblzf format), the compression of PCD's `binary_compressed` data.
//!
//! Written here rather than taken from a crate: the `lzf` crate (1.0.0) is marked deprecated
//! by its author and `pcd-rs`'s copy is private; the format is two opcodes.

/// Largest distance a back reference reaches.
const MAX_OFFSET: usize = 1 << 13;
/// Longest back reference (7 + 255 + 2 bytes).
const MAX_MATCH: usize = 264;
/// Longest literal run.
const MAX_LITERAL: usize = 32;

/// Decompresses `input`, which must expand to exactly `expected` bytes.
///
/// `expected` comes from a file header and is checked before this is called (an LZF stream
/// expands at most ~88-fold), so the output buffer is never larger than the input warrants.
pub(crate) fn decompress(input: &[u8], expected: usize) -> Result<Vec<u8>, String> {
    let mut out: Vec<u8> = Vec::with_capacity(expected);
    let mut i = 0;
    while i < input.len() {
        let ctrl = input[i] as usize;
        i += 1;
        if ctrl < MAX_LITERAL {
            let run = ctrl + 1;
            let literal = input
                .get(i..i + run)
                .ok_or("literal run past the end of the compressed data")?;
            if out.len() + run > expected {
                return Err(format!(
                    "data expands past the {expected} bytes the header gives"
                ));
            }
            out.extend_from_slice(literal);
            i += run;
        } else {
            let mut len = ctrl >> 5;
            if len == 7 {
                len += *input
                    .get(i)
                    .ok_or("back reference past the end of the compressed data")?
                    as usize;
                i += 1;
            }
            len += 2;
            let low = *input
                .get(i)
                .ok_or("back reference past the end of the compressed data")?
                as usize;
            i += 1;
            let offset = ((ctrl & 0x1f) << 8) + low + 1;
            if offset > out.len() {
                return Err(format!(
                    "back reference {offset} bytes behind the start of the data"
                ));
            }
            if out.len() + len > expected {
                return Err(format!(
                    "data expands past the {expected} bytes the header gives"
                ));
            }
            // Byte by byte: a reference may overlap the bytes it produces (a run).
            let from = out.len() - offset;
            for k in 0..len {
                out.push(out[from + k]);
            }
        }
    }
    if out.len() != expected {
        return Err(format!(
            "data expands to {} bytes, the header gives {expected}",
            out.len()
        ));
    }
    Ok(out)
}

/// The largest size `compressed` bytes of LZF can expand to: a 3-byte back reference yields
/// at most 264 bytes.
pub(crate) fn max_expansion(compressed: usize) -> usize {
    compressed.saturating_mul(MAX_MATCH.div_ceil(3))
}

/// Compresses `input` greedily with a hash table of 3-byte prefixes (liblzf's scheme).
pub(crate) fn compress(input: &[u8]) -> Vec<u8> {
    const HASH_BITS: u32 = 14;
    let mut out = Vec::with_capacity(input.len() + input.len() / MAX_LITERAL + 1);
    let mut table = vec![usize::MAX; 1 << HASH_BITS];
    let literals = |out: &mut Vec<u8>, bytes: &[u8]| {
        for chunk in bytes.chunks(MAX_LITERAL) {
            out.push((chunk.len() - 1) as u8);
            out.extend_from_slice(chunk);
        }
    };
    let mut pending = 0; // start of the literals not yet written
    let mut i = 0;
    while i + 2 < input.len() {
        let key = u32::from_le_bytes([input[i], input[i + 1], input[i + 2], 0]);
        let slot = (key.wrapping_mul(2_654_435_761) >> (32 - HASH_BITS)) as usize;
        let candidate = std::mem::replace(&mut table[slot], i);
        let reachable = candidate < i && i - candidate <= MAX_OFFSET;
        if reachable && input[candidate..candidate + 3] == input[i..i + 3] {
            let longest = MAX_MATCH.min(input.len() - i);
            let mut len = 3;
            while len < longest && input[candidate + len] == input[i + len] {
                len += 1;
            }
            literals(&mut out, &input[pending..i]);
            let offset = i - candidate - 1;
            let code = len - 2;
            if code < 7 {
                out.push(((code << 5) | (offset >> 8)) as u8);
            } else {
                out.push(((7 << 5) | (offset >> 8)) as u8);
                out.push((code - 7) as u8);
            }
            out.push((offset & 0xff) as u8);
            i += len;
            pending = i;
        } else {
            i += 1;
        }
    }
    literals(&mut out, &input[pending..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compressed_data_expands_back_to_itself() {
        let mut data: Vec<u8> = (0..5000u32)
            .flat_map(|i| ((i / 7) as f32).to_le_bytes())
            .collect();
        data.extend(std::iter::repeat_n(0u8, 3000));
        data.extend((0..300u32).map(|i| (i * 7919 % 251) as u8));
        let packed = compress(&data);
        assert!(
            packed.len() < data.len() / 2,
            "{} of {}",
            packed.len(),
            data.len()
        );
        assert_eq!(decompress(&packed, data.len()).unwrap(), data);
        assert_eq!(decompress(&compress(&[]), 0).unwrap(), Vec::<u8>::new());
        assert_eq!(decompress(&compress(b"ab"), 2).unwrap(), b"ab");
    }

    #[test]
    fn a_reference_before_the_start_is_an_error() {
        assert!(
            decompress(&[0x20, 0x05], 3)
                .unwrap_err()
                .contains("behind the start")
        );
        assert!(
            decompress(&[0x05, 1, 2], 6)
                .unwrap_err()
                .contains("past the end")
        );
    }
}
