//! A bearer token and a `--scopes` list: parsed or refused, never a panic.
#![no_main]

use graspd::trust::{Scopes, parse_token};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = parse_token(text);
    let _ = Scopes::parse(text);
});
