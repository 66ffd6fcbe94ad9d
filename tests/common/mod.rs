//! Access to the dev data set in `tests/data` (a copy of the project's shared data, with its
//! README and licences) for the integration tests.
#![allow(dead_code)] // each test binary uses its own part of this module

use std::path::PathBuf;
use std::sync::OnceLock;

use graspd::geometry::{Point, TriMesh};
use serde_json::Value;

/// `tests/data`, wherever the checkout is.
pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// The ground truth, `tests/data/index.json`, parsed once per test binary.
pub fn index() -> &'static Value {
    static INDEX: OnceLock<Value> = OnceLock::new();
    INDEX.get_or_init(|| {
        let text =
            std::fs::read_to_string(data_dir().join("index.json")).expect("tests/data/index.json");
        serde_json::from_str(&text).expect("index.json is JSON")
    })
}

/// Every dev object's ground-truth record.
pub fn objects() -> &'static [Value] {
    index()["objects"].as_array().expect("objects")
}

/// Every rescan's record.
pub fn rescans() -> &'static [Value] {
    index()["rescans"].as_array().expect("rescans")
}

/// The ground-truth record of object `id`.
pub fn object(id: &str) -> &'static Value {
    objects()
        .iter()
        .find(|o| o["id"] == id)
        .unwrap_or_else(|| panic!("no object {id}"))
}

/// A JSON array of numbers as a `Vec<f64>`.
pub fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("array")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect()
}

/// A JSON `[x, y, z]` as a point.
pub fn point(value: &Value) -> Point {
    let v = numbers(value);
    Point::new(v[0], v[1], v[2])
}

/// The ground-truth mesh of object `id` (`objects/<id>/mesh.ply`, ASCII PLY as the data
/// README describes it).
pub fn true_mesh(id: &str) -> TriMesh {
    let path = data_dir().join(format!("objects/{id}/mesh.ply"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let (mut n_vertices, mut n_faces) = (0, 0);
    for line in lines.by_ref() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["element", "vertex", n] => n_vertices = n.parse().unwrap(),
            ["element", "face", n] => n_faces = n.parse().unwrap(),
            ["end_header"] => break,
            _ => {}
        }
    }
    let numbers = |line: &str| {
        line.split_whitespace()
            .map(|w| w.parse::<f64>().unwrap())
            .collect::<Vec<_>>()
    };
    let vertices = (0..n_vertices)
        .map(|_| {
            let v = numbers(lines.next().unwrap());
            Point::new(v[0], v[1], v[2])
        })
        .collect();
    let faces = (0..n_faces)
        .map(|_| {
            let f = numbers(lines.next().unwrap());
            assert_eq!(f[0], 3.0, "triangles only");
            [f[1] as u32, f[2] as u32, f[3] as u32]
        })
        .collect();
    TriMesh::new(vertices, faces)
}
