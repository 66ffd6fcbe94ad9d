//! A `POST /v1/experiences/import` body: entries or the line that is not one, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = graspd::service::parse_import(data);
});
