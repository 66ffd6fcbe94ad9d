//! `graspd serve --config FILE`: settings or a one-line error, never a panic.
#![no_main]

use graspd::app::ConfigLayer;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(layer) = ConfigLayer::from_toml(text, "fuzz.toml") {
        let _ = layer.resolve();
    }
});
