//! Every dev `full` cloud over HTTP as PLY, PCD (converted here) and JSON: a 200 that
//! validates against `openapi.yaml`, with the same object as `graspd analyze` prints
//! (`/v1/analyze`) and the same grasp, case and object as `graspd grasp` prints (`/v1/grasp`,
//! issue 6), for the same file and seed.

mod http_support;

use std::path::{Path, PathBuf};
use std::process::Command;

use graspd::io::{CloudFormat, PcdEncoding, Precision, read_cloud, write_cloud_pcd};
use http_support::{TestServer, assert_documented, data_file, json_cloud, object_ids};
use serde_json::Value;

/// `graspd COMMAND FILE --seed SEED` as the command line prints it, without the timings.
fn cli_answer(command: &str, file: &Path, seed: u64) -> Value {
    let output = Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args([
            command,
            &file.display().to_string(),
            "--seed",
            &seed.to_string(),
        ])
        .output()
        .expect("graspd runs");
    assert!(
        output.status.success(),
        "graspd {command} {}: {}",
        file.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    let mut answer: Value = serde_json::from_slice(&output.stdout).expect("stdout is JSON");
    answer.as_object_mut().expect("object").remove("timings_ms");
    answer
}

/// Every dev object's `full` cloud as the three bodies a robot may send, each also written to
/// a file in `dir` with the extension the command line reads it by: (what, file,
/// `Content-Type`, body).
fn every_full_cloud(dir: &Path) -> Vec<(String, PathBuf, &'static str, Vec<u8>)> {
    let mut cases = Vec::new();
    for id in object_ids() {
        let ply = data_file(&format!("objects/{id}/full.ply"));
        let cloud = read_cloud(&ply, CloudFormat::Ply).expect("dev cloud reads");
        // Double precision, so that the PCD holds exactly the PLY's points.
        let pcd = write_cloud_pcd(&cloud, PcdEncoding::Binary, Precision::Double);
        for (extension, content_type, body) in [
            ("ply", "application/x-ply", ply),
            ("pcd", "application/x-pcd", pcd),
            ("json", "application/json", json_cloud(&id, "full")),
        ] {
            let file = dir.join(format!("{id}.{extension}"));
            std::fs::write(&file, &body).expect("temporary file");
            cases.push((format!("{id} as {extension}"), file, content_type, body));
        }
    }
    cases
}

/// Removes an answer's `timings_ms` and checks that it has a positive total.
fn without_timings(mut answer: Value, what: &str) -> Value {
    let timings = answer
        .as_object_mut()
        .expect("object")
        .remove("timings_ms")
        .unwrap_or_else(|| panic!("{what}: no timings_ms"));
    assert!(
        timings["total"].as_f64().is_some_and(|t| t > 0.0),
        "{what}: timings {timings}"
    );
    answer
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_full_cloud_in_every_format_gets_the_command_lines_analysis() {
    let server = TestServer::start(|_| {}).await;
    let seed = 7;
    let mut checked = 0;
    for (what, file, content_type, body) in every_full_cloud(server.dir.path()) {
        let expected = cli_answer("analyze", &file, seed);
        let path = format!("/v1/analyze?seed={seed}");
        let response = server.post(&path, content_type, body).await;
        assert_eq!(response.status(), 200, "{what}");
        let answer = assert_documented("POST", "/v1/analyze", response).await;
        assert_eq!(
            without_timings(answer, &what),
            expected,
            "{what}: HTTP and command line differ"
        );
        checked += 1;
    }
    assert_eq!(checked, 90);
    server.stop().await;
}

/// Issue 6: `POST /v1/grasp` on every dev `full` cloud in every format plans the grasp that
/// `graspd grasp` plans for the same file and seed. `learn=false` on a fresh database keeps
/// every answer a search (nothing stored, nothing to reuse), which is what the command line
/// does, whatever order the requests come in.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_full_cloud_in_every_format_gets_the_command_lines_grasp() {
    let server = TestServer::start(|_| {}).await;
    let seed = 11;
    let mut checked = 0;
    for (what, file, content_type, body) in every_full_cloud(server.dir.path()) {
        let expected = cli_answer("grasp", &file, seed);
        let path = format!("/v1/grasp?seed={seed}&learn=false");
        let response = server.post(&path, content_type, body).await;
        assert_eq!(response.status(), 200, "{what}");
        let answer = assert_documented("POST", "/v1/grasp", response).await;
        let answer = without_timings(answer, &what);
        assert_eq!(answer["source"], "search", "{what}");
        assert_eq!(answer["experience_id"], Value::Null, "{what}: stored");
        for field in ["grasp", "case", "object"] {
            assert_eq!(
                answer[field], expected[field],
                "{what}: HTTP and command line differ in {field}"
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 90);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ply_and_pcd_of_the_same_points_give_the_same_object_and_model_ply_is_ply() {
    let server = TestServer::start(|_| {}).await;
    let ply = data_file("objects/duck/full.ply");
    let cloud = read_cloud(&ply, CloudFormat::Ply).unwrap();
    let pcd = write_cloud_pcd(&cloud, PcdEncoding::BinaryCompressed, Precision::Double);
    let mut answers = Vec::new();
    for (content_type, body) in [
        ("application/x-ply", ply.clone()),
        ("model/ply", ply),
        ("application/x-pcd", pcd),
    ] {
        let response = server.post("/v1/analyze", content_type, body).await;
        assert_eq!(response.status(), 200, "{content_type}");
        let mut answer: Value = response.json().await.unwrap();
        answer.as_object_mut().unwrap().remove("timings_ms");
        answers.push(answer);
    }
    assert_eq!(answers[0], answers[1]);
    assert_eq!(answers[0], answers[2]);
    server.stop().await;
}

#[test]
fn the_command_line_warns_when_a_cloud_s_normals_are_ignored() {
    // The dev duck as XYZ with normals, every fourth of them zeroed: over 10 % unusable.
    let ply = data_file("objects/duck/full.ply");
    let cloud = read_cloud(&ply, CloudFormat::Ply).expect("dev cloud reads");
    let normals = cloud.normals().expect("the full cloud has normals");
    let mut xyz = String::new();
    for (i, (p, n)) in cloud.points().iter().zip(normals).enumerate() {
        let n = if i % 4 == 0 {
            [0.0; 3]
        } else {
            [n.x, n.y, n.z]
        };
        xyz += &format!("{} {} {} {} {} {}\n", p.x, p.y, p.z, n[0], n[1], n[2]);
    }
    let file =
        std::env::temp_dir().join(format!("graspd-zeroed-normals-{}.xyz", std::process::id()));
    std::fs::write(&file, xyz).expect("temporary file");
    let output = Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args(["analyze", &file.display().to_string()])
        .output()
        .expect("graspd runs");
    std::fs::remove_file(&file).ok();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(stderr.contains("the normals are ignored"), "{stderr}");
    let answer: Value = serde_json::from_slice(&output.stdout).expect("stdout is JSON");
    assert_eq!(answer["points_in"], cloud.len());
}
