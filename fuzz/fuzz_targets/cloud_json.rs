//! A request body read as a Json cloud: any bytes give a cloud or a typed error, never a panic.
#![no_main]

use graspd::io::{CloudFormat, read_cloud};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = read_cloud(data, CloudFormat::Json);
});
