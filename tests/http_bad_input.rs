//! Every bad input over HTTP gets its 4xx with the JSON error body that `openapi.yaml`
//! describes, never a 500 or a hang; an oversized body gets 413 without being read whole.

mod http_support;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

use graspd::geometry::{Point, PointCloud};
use graspd::io::{PlyEncoding, Precision, write_cloud_json, write_cloud_ply};
use http_support::{TestServer, data_file, error_code};
use rand::{Rng, SeedableRng};

fn json_of(points: Vec<Point>) -> Vec<u8> {
    write_cloud_json(&PointCloud::new(points, None).unwrap())
}

/// A unit sphere shell and, far off, a tiny second cluster: the mesh cannot represent both.
fn two_far_clusters() -> Vec<u8> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let points = (0..3000)
        .map(|i| {
            let v = nalgebra::Vector3::new(
                rng.random::<f64>() - 0.5,
                rng.random::<f64>() - 0.5,
                rng.random::<f64>() - 0.5,
            )
            .normalize();
            if i < 1500 {
                Point::from(v)
            } else {
                Point::from(v * 0.01 + nalgebra::Vector3::new(5.0, 0.0, 0.0))
            }
        })
        .collect();
    json_of(points)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_clouds_get_their_4xx_and_code() {
    let server = TestServer::start(|_| {}).await;
    let ply = data_file("objects/duck/full.ply");
    let binary = write_cloud_ply(
        &graspd::io::read_cloud(&ply, graspd::io::CloudFormat::Ply).unwrap(),
        PlyEncoding::BinaryLittleEndian,
        Precision::Single,
    );
    let truncated = binary[..binary.len() - 100].to_vec();
    let cases: Vec<(&str, &str, Vec<u8>, u16, &str)> = vec![
        (
            "empty JSON cloud",
            "application/json",
            br#"{"points": []}"#.to_vec(),
            422,
            "empty_cloud",
        ),
        (
            "only NaN points",
            "application/json",
            br#"{"points": [[null, null, null], [null, 1, 2]]}"#.to_vec(),
            422,
            "empty_cloud",
        ),
        (
            "NaN in XYZ",
            "text/plain",
            b"nan nan nan\nnan 0 0\n".to_vec(),
            422,
            "empty_cloud",
        ),
        (
            "too few points",
            "application/json",
            br#"{"points": [[0,0,0],[1,0,0],[0,1,0],[0,0,1],[1,1,1]]}"#.to_vec(),
            422,
            "too_few_points",
        ),
        (
            "low mesh confidence",
            "application/json",
            two_far_clusters(),
            422,
            "low_mesh_confidence",
        ),
        (
            "normals do not match points",
            "application/json",
            br#"{"points": [[0,0,0],[1,0,0]], "normals": [[0,0,1]]}"#.to_vec(),
            422,
            "invalid_cloud",
        ),
        (
            "JSON that does not parse",
            "application/json",
            b"{\"points\": [[0,0,".to_vec(),
            400,
            "malformed_cloud",
        ),
        (
            "empty body",
            "application/x-ply",
            Vec::new(),
            400,
            "malformed_cloud",
        ),
        (
            "PLY without a header",
            "application/x-ply",
            b"0 0 0\n1 1 1\n".to_vec(),
            400,
            "malformed_cloud",
        ),
        (
            "truncated binary PLY",
            "application/x-ply",
            truncated,
            400,
            "malformed_cloud",
        ),
        (
            "PCD with a broken header",
            "application/x-pcd",
            b"VERSION .7\nFIELDS x y\nDATA ascii\n0 0\n".to_vec(),
            400,
            "malformed_cloud",
        ),
        (
            "XYZ line with two numbers",
            "text/plain",
            b"0 0 0\n1 1\n".to_vec(),
            400,
            "malformed_cloud",
        ),
        (
            "a PLY sent as PCD",
            "application/x-pcd",
            ply.clone(),
            400,
            "malformed_cloud",
        ),
        (
            "unknown content type",
            "image/png",
            ply.clone(),
            415,
            "unsupported_media_type",
        ),
    ];
    for route in ["/v1/analyze", "/v1/grasp"] {
        for (what, content_type, body, status, code) in &cases {
            let response = server.post(route, content_type, body.clone()).await;
            let (got, body) = error_code("POST", route, response, *status).await;
            assert_eq!(got, *code, "{route}: {what}: {body}");
            assert!(!body["error"]["message"].as_str().unwrap().is_empty());
        }
    }
    // A body without any content type.
    let response = server
        .client
        .post(server.url("/v1/analyze"))
        .body(ply)
        .send()
        .await
        .unwrap();
    let (code, body) = error_code("POST", "/v1/analyze", response, 415).await;
    assert_eq!(code, "unsupported_media_type");
    assert!(
        body["error"]["message"]
            .as_str()
            .unwrap()
            .contains("missing content type")
    );
    // The server is unharmed.
    assert_eq!(server.get("/readyz").await.status(), 200);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn coplanar_points_get_422_coplanar_points() {
    let server = TestServer::start(|_| {}).await;
    let grid: Vec<Point> = (0..400)
        .map(|i| Point::new((i % 20) as f64 * 0.01, (i / 20) as f64 * 0.01, 0.0))
        .collect();
    let response = server
        .post("/v1/analyze", "application/json", json_of(grid))
        .await;
    let (code, body) = error_code("POST", "/v1/analyze", response, 422).await;
    assert_eq!(code, "coplanar_points", "{body}");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_query_parameters_get_422_naming_the_parameter() {
    let server = TestServer::start(|_| {}).await;
    let cloud = data_file("objects/prim_box/full.ply");
    let cases = [
        ("/v1/grasp?mu=-1", "mu"),
        ("/v1/grasp?mu=abc", "mu"),
        ("/v1/grasp?mu=inf", "mu"),
        ("/v1/grasp?samples=0", "samples"),
        ("/v1/grasp?samples=100001", "samples"),
        ("/v1/grasp?samples=1.5", "samples"),
        ("/v1/grasp?threshold=-0.1", "threshold"),
        ("/v1/grasp?threshold=nan", "threshold"),
        ("/v1/grasp?stop=first", "stop"),
        ("/v1/grasp?hand=robotiq", "hand"),
        ("/v1/grasp?learn=maybe", "learn"),
        ("/v1/grasp?seed=-3", "seed"),
        ("/v1/grasp?include=mesh,colour", "include"),
        ("/v1/grasp?sample=10", "sample"),
        ("/v1/grasp?seed=1&seed=2", "seed"),
        ("/v1/analyze?seed=x", "seed"),
        ("/v1/analyze?include=everything", "include"),
        ("/v1/analyze?mu=1", "mu"),
    ];
    for (path, parameter) in cases {
        let response = server.post(path, "application/x-ply", cloud.clone()).await;
        let (code, body) = error_code("POST", path, response, 422).await;
        assert_eq!(code, "invalid_parameter", "{path}");
        assert_eq!(body["error"]["parameter"], parameter, "{path}: {body}");
        assert!(
            body["error"]["message"]
                .as_str()
                .unwrap()
                .contains(&format!("'{parameter}'")),
            "{path}: {body}"
        );
    }
    // Good values pass validation (and reach the planner).
    let response = server
        .post(
            "/v1/analyze?seed=18446744073709551615&include=mesh,parts,descriptor",
            "model/ply",
            cloud.clone(),
        )
        .await;
    assert_eq!(response.status(), 200);
    let response = server
        .post(
            "/v1/grasp?mu=0.5&samples=10&threshold=inf&stop=threshold&hand=none&learn=false&seed=4",
            "model/ply",
            cloud,
        )
        .await;
    assert_ne!(response.status(), 422);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn unknown_routes_and_methods_get_json_errors() {
    let server = TestServer::start(|_| {}).await;
    let error = serde_json::json!({"$ref": "#/components/schemas/Error"});
    for (response, status, code) in [
        (server.get("/nowhere").await, 404, "not_found"),
        (server.get("/v1/analyze").await, 405, "method_not_allowed"),
    ] {
        assert_eq!(response.status(), status);
        let body: serde_json::Value = response.json().await.unwrap();
        http_support::assert_valid(&error, &body, code);
        assert_eq!(body["error"]["code"], code);
    }
    server.stop().await;
}

/// Sends `head` on a fresh connection, then `body` (maybe nothing), and reads the answer.
fn raw_exchange(address: std::net::SocketAddr, head: &str, body: &[u8]) -> (String, Duration) {
    let started = Instant::now();
    let mut stream = TcpStream::connect(address).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_secs(10)))
        .unwrap();
    stream.write_all(head.as_bytes()).unwrap();
    stream.write_all(body).unwrap();
    let mut answer = Vec::new();
    let _ = stream.read_to_end(&mut answer);
    (
        String::from_utf8_lossy(&answer).into_owned(),
        started.elapsed(),
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_oversized_body_gets_413_without_being_read() {
    let server = TestServer::start(|c| c.max_body_bytes = 1 << 20).await;
    let address = server.address;

    // Declared 1 GiB, nothing sent: refused from the headers alone, at once.
    let head = "POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Type: application/x-ply\r\nContent-Length: 1073741824\r\n\r\n";
    let (answer, took) = tokio::task::spawn_blocking(move || raw_exchange(address, head, b""))
        .await
        .unwrap();
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");
    assert!(answer.contains("\"code\":\"body_too_large\""), "{answer}");
    assert!(took < Duration::from_secs(2), "{took:?}");

    // Chunked, no length: cut off once past the limit. The client sends one byte more than
    // the limit and nothing after; the answer comes without the body's end.
    let chunk = vec![b'0'; (1 << 20) + 1];
    let head = "POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Type: text/plain\r\nTransfer-Encoding: chunked\r\n\r\n";
    let mut body = format!("{:x}\r\n", chunk.len()).into_bytes();
    body.extend_from_slice(&chunk);
    body.extend_from_slice(b"\r\n");
    let (answer, _) = tokio::task::spawn_blocking(move || raw_exchange(address, head, &body))
        .await
        .unwrap();
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");

    // Through an ordinary client, a body just over the limit.
    let response = server
        .post("/v1/analyze", "text/plain", vec![b'1'; (1 << 20) + 10])
        .await;
    let (code, _) = error_code("POST", "/v1/analyze", response, 413).await;
    assert_eq!(code, "body_too_large");
    // And one at the limit is read (and refused for what it is, not for its size).
    let response = server
        .post("/v1/analyze", "text/plain", vec![b'1'; 1 << 20])
        .await;
    assert_eq!(response.status(), 400);
    assert_eq!(server.get("/healthz").await.status(), 200);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_default_limit_takes_a_two_million_point_binary_ply() {
    let server = TestServer::start(|_| {}).await;
    // 2,000,000 points with normals, single precision: the header plus 48 MB, not analysed
    // here (a 413 is what is checked against): the first byte past the limit decides.
    let config_limit = graspd::app::DEFAULT_MAX_BODY_MB << 20;
    assert!(2_000_000 * 24 + 200 < config_limit);
    let head = format!(
        "POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Type: application/x-ply\r\nContent-Length: {}\r\n\r\n",
        config_limit + 1
    );
    let address = server.address;
    let (answer, _) = tokio::task::spawn_blocking(move || raw_exchange(address, &head, b""))
        .await
        .unwrap();
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_that_stops_coming_gets_408_and_gives_its_place_up() {
    let deadline = Duration::from_millis(300);
    let server = TestServer::start(|c| {
        c.workers = 1;
        c.queue = 0;
        c.deadline = deadline;
    })
    .await;
    let address = server.address;
    // 1,000 bytes declared, 10 sent, then nothing: the one place on the pool is taken.
    let stalled = tokio::task::spawn_blocking(move || {
        let started = Instant::now();
        let mut stream = TcpStream::connect(address).unwrap();
        stream
            .set_read_timeout(Some(Duration::from_secs(5)))
            .unwrap();
        let head = "POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Type: text/plain\r\nContent-Length: 1000\r\n\r\n0 0 0\n1 0 ";
        stream.write_all(head.as_bytes()).unwrap();
        let mut answer = vec![0; 4096];
        let n = stream.read(&mut answer).unwrap_or(0);
        (
            String::from_utf8_lossy(&answer[..n]).into_owned(),
            started.elapsed(),
        )
    });
    let (answer, took) = stalled.await.unwrap();
    assert!(answer.starts_with("HTTP/1.1 408"), "{answer}");
    assert!(answer.contains("\"code\":\"body_timeout\""), "{answer}");
    assert!(took < deadline + Duration::from_millis(500), "{took:?}");
    // The place is free again: the next request is admitted (and refused for its cloud).
    let response = server
        .post(
            "/v1/analyze",
            "application/json",
            br#"{"points": []}"#.to_vec(),
        )
        .await;
    assert_eq!(
        error_code("POST", "/v1/analyze", response, 422).await.0,
        "empty_cloud"
    );
    server.stop().await;
}
