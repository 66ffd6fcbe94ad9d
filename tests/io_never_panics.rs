//! No reader panics, whatever the bytes: random bytes and random mutations of valid files of
//! every format go through every reader, which must answer `Ok` or `Err`.

mod common;

use std::sync::OnceLock;

use graspd::geometry::{PointCloud, TriMesh};
use graspd::io::{
    CloudFormat, MeshFormat, PcdEncoding, PlyEncoding, Precision, read_cloud, read_mesh,
    write_cloud_json, write_cloud_pcd, write_cloud_ply, write_cloud_xyz, write_mesh_obj,
    write_mesh_ply,
};
use proptest::prelude::*;

/// Valid files of every format and encoding, small enough to mutate quickly.
fn valid_files() -> &'static [Vec<u8>] {
    static FILES: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    FILES.get_or_init(|| {
        let full = graspd::io::read_cloud_file(
            common::data_dir().join("objects/prim_box/sparse.ply"),
            None,
        )
        .unwrap();
        let cloud: PointCloud = full.select(&(0..12).collect::<Vec<_>>());
        let mesh: TriMesh = common::true_mesh("prim_box");
        let mut files = vec![
            write_cloud_json(&cloud),
            write_cloud_xyz(&cloud),
            write_mesh_obj(&mesh),
        ];
        for encoding in [
            PlyEncoding::Ascii,
            PlyEncoding::BinaryLittleEndian,
            PlyEncoding::BinaryBigEndian,
        ] {
            files.push(write_cloud_ply(&cloud, encoding, Precision::Single));
            files.push(write_mesh_ply(&mesh, encoding));
        }
        for encoding in [
            PcdEncoding::Ascii,
            PcdEncoding::Binary,
            PcdEncoding::BinaryCompressed,
        ] {
            files.push(write_cloud_pcd(&cloud, encoding, Precision::Double));
        }
        files
    })
}

/// Feeds `bytes` to every reader; a panic fails the property.
fn read_with_everything(bytes: &[u8]) {
    for format in CloudFormat::ALL {
        let _ = read_cloud(bytes, format);
    }
    for format in [MeshFormat::Ply, MeshFormat::Obj] {
        let _ = read_mesh(bytes, format);
    }
}

/// One way to damage a file.
#[derive(Debug, Clone)]
enum Mutation {
    SetByte {
        at: usize,
        value: u8,
    },
    Truncate {
        at: usize,
    },
    Insert {
        at: usize,
        bytes: Vec<u8>,
    },
    Delete {
        at: usize,
        len: usize,
    },
    /// Replaces the digits at the `nth` run of digits (a count, a size) by `number`.
    Number {
        nth: usize,
        number: u64,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(at, value)| Mutation::SetByte { at, value }),
        any::<usize>().prop_map(|at| Mutation::Truncate { at }),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        (any::<usize>(), 1..64usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (
            0..40usize,
            prop_oneof![0..20u64, any::<u64>(), Just(u32::MAX as u64), Just(1 << 40)]
        )
            .prop_map(|(nth, number)| Mutation::Number { nth, number }),
    ]
}

fn apply(bytes: &mut Vec<u8>, mutation: &Mutation) {
    let at = |i: usize, len: usize| if len == 0 { 0 } else { i % len };
    match mutation {
        Mutation::SetByte { at: i, value } => {
            if !bytes.is_empty() {
                let i = at(*i, bytes.len());
                bytes[i] = *value;
            }
        }
        Mutation::Truncate { at: i } => bytes.truncate(at(*i, bytes.len() + 1)),
        Mutation::Insert { at: i, bytes: new } => {
            let i = at(*i, bytes.len() + 1);
            bytes.splice(i..i, new.iter().copied());
        }
        Mutation::Delete { at: i, len } => {
            let i = at(*i, bytes.len() + 1);
            let end = (i + len).min(bytes.len());
            bytes.drain(i..end);
        }
        Mutation::Number { nth, number } => {
            let mut runs = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit() {
                    let start = i;
                    while i < bytes.len() && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                    runs.push(start..i);
                } else {
                    i += 1;
                }
            }
            if let Some(run) = runs.get(*nth).cloned() {
                bytes.splice(run, number.to_string().into_bytes());
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2048, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_make_a_reader_panic(bytes in prop::collection::vec(any::<u8>(), 0..2048)) {
        read_with_everything(&bytes);
    }

    #[test]
    fn random_text_never_makes_a_reader_panic(text in "(ply|VERSION|FIELDS x y z|SIZE 4|TYPE F|DATA|element vertex|property|end_header|v|f|[0-9 .,/-]|\n){0,80}") {
        read_with_everything(text.as_bytes());
    }

    #[test]
    fn damaged_valid_files_never_make_a_reader_panic(
        file in 0..valid_files().len(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut bytes = valid_files()[file].clone();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        read_with_everything(&bytes);
    }
}

#[test]
fn every_valid_file_reads() {
    for (i, bytes) in valid_files().iter().enumerate() {
        let read = CloudFormat::ALL
            .iter()
            .any(|&f| read_cloud(bytes, f).is_ok())
            || [MeshFormat::Ply, MeshFormat::Obj]
                .iter()
                .any(|&f| read_mesh(bytes, f).is_ok());
        assert!(read, "valid file {i} reads in no format");
    }
}
