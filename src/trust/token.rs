//! Bearer tokens: `gsk_<key id>_<64 hex digits>`, the hex digits 256 bits from the operating
//! system's random source. Only the token's SHA-256 is stored; a presented token is hashed
//! and its digest compared with the stored one in constant time.

use rand::TryRngCore;
use rand::rngs::OsRng;
use sha2::{Digest, Sha256};

const PREFIX: &str = "gsk_";
/// Random bytes of a token.
const SECRET_BYTES: usize = 32;

/// A SHA-256 digest.
pub type TokenHash = [u8; 32];

/// A token as presented: the key id it names and the whole text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PresentedToken<'a> {
    pub key_id: i64,
    pub text: &'a str,
}

/// A token that does not have the shape of ours.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("malformed token: expected gsk_<id>_<64 hex digits>")]
pub struct MalformedToken;

/// A new token for key `key_id` (a failing OS random source is an error, not a weak token).
pub fn new_token(key_id: i64) -> Result<String, String> {
    let mut secret = [0u8; SECRET_BYTES];
    OsRng
        .try_fill_bytes(&mut secret)
        .map_err(|e| e.to_string())?;
    Ok(format!("{PREFIX}{key_id}_{}", hex(&secret)))
}

/// Reads the shape of a presented token; says nothing of whether it is valid.
pub fn parse_token(text: &str) -> Result<PresentedToken<'_>, MalformedToken> {
    let rest = text.strip_prefix(PREFIX).ok_or(MalformedToken)?;
    let (id, secret) = rest.split_once('_').ok_or(MalformedToken)?;
    let well_formed = secret.len() == 2 * SECRET_BYTES
        && secret.bytes().all(|b| b.is_ascii_hexdigit())
        && (1..=19).contains(&id.len())
        && id.bytes().all(|b| b.is_ascii_digit());
    let key_id = id.parse::<i64>().ok().filter(|_| well_formed);
    key_id
        .map(|key_id| PresentedToken { key_id, text })
        .ok_or(MalformedToken)
}

pub fn hash_token(text: &str) -> TokenHash {
    Sha256::digest(text.as_bytes()).into()
}

/// Lowercase hex, as the table stores digests.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// A stored lowercase-hex digest back to bytes.
pub fn parse_hash(text: &str) -> Option<TokenHash> {
    if text.len() != 64 {
        return None;
    }
    let mut out = [0u8; 32];
    for (i, byte) in out.iter_mut().enumerate() {
        *byte = u8::from_str_radix(text.get(2 * i..2 * i + 2)?, 16).ok()?;
    }
    Some(out)
}

/// Equality of two digests in time independent of where they differ.
pub fn digests_equal(a: &TokenHash, b: &TokenHash) -> bool {
    let difference = a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y));
    std::hint::black_box(difference) == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_token_parses_back_to_its_key_and_hashes_round_trip_through_hex() {
        let token = new_token(42).unwrap();
        assert_eq!(token.len(), 4 + 2 + 1 + 64);
        assert_eq!(parse_token(&token).unwrap().key_id, 42);
        let hash = hash_token(&token);
        assert_eq!(parse_hash(&hex(&hash)), Some(hash));
        assert_ne!(new_token(42).unwrap(), token, "each token is random");
    }

    #[test]
    fn tokens_of_the_wrong_shape_are_malformed() {
        let secret = "a".repeat(64);
        for bad in [
            String::new(),
            "gsk_".into(),
            format!("gsk__{secret}"),
            format!("gsk_1_{}", &secret[1..]),
            format!("gsk_x_{secret}"),
            format!("gsk_1_{}g", &secret[1..]),
            format!("xsk_1_{secret}"),
            format!("gsk_99999999999999999999_{secret}"),
        ] {
            assert_eq!(parse_token(&bad), Err(MalformedToken), "{bad}");
        }
    }

    #[test]
    fn digests_are_equal_only_when_every_byte_is() {
        let a = hash_token("one");
        let mut b = a;
        assert!(digests_equal(&a, &b));
        b[31] ^= 1;
        assert!(!digests_equal(&a, &b));
    }
}
