//! A scene request body of depth views (JSON `{"views": [...]}`, or one cloud of any format):
//! views or a typed error, never a panic.
#![no_main]

use graspd::io::{CloudFormat, read_views};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = read_views(data, CloudFormat::Json);
});
