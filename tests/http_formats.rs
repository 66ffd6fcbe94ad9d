//! Every dev `full` cloud over HTTP as PLY, PCD (converted here) and JSON: a 200 that
//! validates against `openapi.yaml`, and the same object as `graspd analyze` prints for the
//! same file and seed.

mod http_support;

use std::process::Command;

use graspd::io::{CloudFormat, PcdEncoding, Precision, read_cloud, write_cloud_pcd};
use http_support::{TestServer, assert_documented, data_file, json_cloud, object_ids};
use serde_json::Value;

/// `graspd analyze FILE --seed SEED` as the command line prints it, without the timings.
fn cli_object(file: &std::path::Path, seed: u64) -> Value {
    let output = Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args([
            "analyze",
            &file.display().to_string(),
            "--seed",
            &seed.to_string(),
        ])
        .output()
        .expect("graspd runs");
    assert!(
        output.status.success(),
        "graspd analyze {}: {}",
        file.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    let mut object: Value = serde_json::from_slice(&output.stdout).expect("stdout is JSON");
    object.as_object_mut().expect("object").remove("timings_ms");
    object
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_full_cloud_in_every_format_gets_the_command_lines_analysis() {
    let server = TestServer::start(|_| {}).await;
    let seed = 7;
    let mut checked = 0;
    for id in object_ids() {
        let ply = data_file(&format!("objects/{id}/full.ply"));
        let cloud = read_cloud(&ply, CloudFormat::Ply).expect("dev cloud reads");
        // Double precision, so that the PCD holds exactly the PLY's points.
        let pcd = write_cloud_pcd(&cloud, PcdEncoding::Binary, Precision::Double);
        let json = json_cloud(&id, "full");
        for (extension, content_type, body) in [
            ("ply", "application/x-ply", ply),
            ("pcd", "application/x-pcd", pcd),
            ("json", "application/json", json),
        ] {
            let file = server.dir.path().join(format!("{id}.{extension}"));
            std::fs::write(&file, &body).expect("temporary file");
            let expected = cli_object(&file, seed);
            let path = format!("/v1/analyze?seed={seed}");
            let response = server.post(&path, content_type, body).await;
            assert_eq!(response.status(), 200, "{id} as {extension}");
            let mut answer = assert_documented("POST", "/v1/analyze", response).await;
            let timings = answer
                .as_object_mut()
                .unwrap()
                .remove("timings_ms")
                .expect("timings_ms");
            assert!(timings["total"].as_f64().unwrap() > 0.0);
            assert_eq!(
                answer, expected,
                "{id} as {extension}: HTTP and command line differ"
            );
            checked += 1;
        }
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
