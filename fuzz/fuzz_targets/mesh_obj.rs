//! An OBJ (and a PLY) mesh file: a mesh or a typed error, never a panic.
#![no_main]

use graspd::io::{MeshFormat, read_mesh};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = read_mesh(data, MeshFormat::Obj);
    let _ = read_mesh(data, MeshFormat::Ply);
});
