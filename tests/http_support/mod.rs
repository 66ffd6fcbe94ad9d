//! The real server on 127.0.0.1:0 with a temporary SQLite file, a client for it, and
//! `openapi.yaml`'s schemas for checking its answers.
#![allow(dead_code)] // each test binary uses its own part of this module

use std::net::SocketAddr;
use std::sync::OnceLock;
use std::time::Duration;

use graspd::app::{Application, ServeConfig};
use serde_json::Value;
use tempfile::TempDir;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

/// A running server and what it needs to be stopped cleanly.
pub struct TestServer {
    pub address: SocketAddr,
    pub client: reqwest::Client,
    pub dir: TempDir,
    shutdown: Option<oneshot::Sender<()>>,
    handle: JoinHandle<std::io::Result<()>>,
}

impl TestServer {
    /// Starts a server on a free loopback port with a fresh database; `configure` may change
    /// the settings (workers, queue, deadline, body limit).
    pub async fn start(configure: impl FnOnce(&mut ServeConfig)) -> Self {
        Self::start_in(tempfile::tempdir().expect("temporary directory"), configure).await
    }

    /// As [`TestServer::start`], with the database `graspd.db` in `dir` (which may hold one
    /// already, with keys in it).
    pub async fn start_in(dir: TempDir, configure: impl FnOnce(&mut ServeConfig)) -> Self {
        if std::env::var_os("RUST_LOG").is_some() {
            graspd::telemetry::init_logging(graspd::telemetry::LogFormat::Human);
        }
        let mut config = ServeConfig::new(
            SocketAddr::from(([127, 0, 0, 1], 0)),
            dir.path().join("graspd.db"),
        );
        config.workers = 2;
        config.queue = 4;
        configure(&mut config);
        let app = Application::build(config).await.expect("server starts");
        let address = app.address();
        let (shutdown, stopped) = oneshot::channel::<()>();
        let handle = tokio::spawn(app.run_until(async {
            let _ = stopped.await;
        }));
        let client = reqwest::Client::builder()
            .timeout(Duration::from_secs(120))
            .build()
            .expect("client");
        Self {
            address,
            client,
            dir,
            shutdown: Some(shutdown),
            handle,
        }
    }

    /// `http://127.0.0.1:PORT` + `path`.
    pub fn url(&self, path: &str) -> String {
        format!("http://{}{path}", self.address)
    }

    /// POSTs `body` with `content_type` to `path` (query included).
    pub async fn post(&self, path: &str, content_type: &str, body: Vec<u8>) -> reqwest::Response {
        self.client
            .post(self.url(path))
            .header(reqwest::header::CONTENT_TYPE, content_type)
            .body(body)
            .send()
            .await
            .expect("request answered")
    }

    /// GETs `path`.
    pub async fn get(&self, path: &str) -> reqwest::Response {
        self.client
            .get(self.url(path))
            .send()
            .await
            .expect("request answered")
    }

    /// The value of an unlabelled series of `/metrics`, or of the first series whose line
    /// starts with `series` (name and labels).
    pub async fn metric(&self, series: &str) -> f64 {
        let text = self
            .get("/metrics")
            .await
            .text()
            .await
            .expect("metrics text");
        metric_value(&text, series).unwrap_or_else(|| panic!("no series {series} in\n{text}"))
    }

    /// Polls the `graspd_in_flight` gauge until it is 0; returns how long that took.
    pub async fn wait_until_idle(&self, patience: Duration) -> Duration {
        let started = std::time::Instant::now();
        while self.metric("graspd_in_flight").await > 0.0 {
            assert!(
                started.elapsed() < patience,
                "jobs still running after {patience:?}"
            );
            tokio::time::sleep(Duration::from_millis(2)).await;
        }
        started.elapsed()
    }

    /// Stops the server as SIGTERM would, and waits until it has.
    pub async fn stop(mut self) {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(());
        }
        let result = tokio::time::timeout(Duration::from_secs(30), &mut self.handle).await;
        result
            .expect("server stops")
            .expect("server task")
            .expect("server ran");
    }

    /// Sends the shutdown signal without waiting.
    pub fn signal_shutdown(&mut self) {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(());
        }
    }

    /// Waits for a server told to shut down to finish.
    pub async fn stopped(self) -> std::io::Result<()> {
        self.handle.await.expect("server task")
    }
}

/// The value of the first line of a Prometheus text that starts with `series `.
pub fn metric_value(text: &str, series: &str) -> Option<f64> {
    text.lines()
        .find(|line| line.starts_with(series) && line[series.len()..].starts_with(' '))
        .and_then(|line| line.rsplit(' ').next())
        .and_then(|v| v.parse().ok())
}

/// `openapi.yaml`, as JSON.
pub fn openapi() -> &'static Value {
    static DOCUMENT: OnceLock<Value> = OnceLock::new();
    DOCUMENT.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");
        let text = std::fs::read_to_string(path).expect("openapi.yaml");
        serde_norway::from_str(&text).expect("openapi.yaml is YAML")
    })
}

/// The schema that `openapi.yaml` gives for the JSON answer of `method path` with `status`,
/// with `$ref`s to responses resolved; `None` when the document has no such answer.
pub fn response_schema(method: &str, path: &str, status: u16) -> Option<Value> {
    let operation = &openapi()["paths"][path][method.to_ascii_lowercase()];
    let mut response = operation["responses"].get(status.to_string())?.clone();
    if let Some(reference) = response.get("$ref").and_then(Value::as_str) {
        response = resolve(reference).clone();
    }
    response["content"]["application/json"]
        .get("schema")
        .cloned()
}

/// The value a local `$ref` (`#/components/...`) points at.
pub fn resolve(reference: &str) -> &'static Value {
    let pointer = reference.strip_prefix('#').expect("local reference");
    openapi()
        .pointer(pointer)
        .unwrap_or_else(|| panic!("dangling reference {reference}"))
}

/// The violations of `schema` (JSON Schema 2020-12, as OpenAPI 3.1 uses, its references
/// pointing into the document's `components`) by `instance`.
pub fn violations(schema: &Value, instance: &Value) -> Vec<String> {
    let root = serde_json::json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "allOf": [schema],
        "components": openapi()["components"],
    });
    let validator = jsonschema::draft202012::new(&root).expect("schema compiles");
    validator
        .iter_errors(instance)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect()
}

/// Checks `instance` against `schema`; panics with every violation.
pub fn assert_valid(schema: &Value, instance: &Value, what: &str) {
    let errors = violations(schema, instance);
    assert!(
        errors.is_empty(),
        "{what} does not match openapi.yaml:\n{}",
        errors.join("\n")
    );
}

/// Checks a JSON answer of `method path` against the document: its status must be
/// documented, with a schema it validates against.
pub async fn assert_documented(method: &str, path: &str, response: reqwest::Response) -> Value {
    let status = response.status().as_u16();
    let route = path.split('?').next().unwrap_or(path);
    let body: Value = response.json().await.expect("JSON answer");
    let schema = response_schema(method, route, status).unwrap_or_else(|| {
        panic!("{method} {route} answered {status}, which openapi.yaml does not list: {body}")
    });
    assert_valid(&schema, &body, &format!("{method} {route} {status}"));
    body
}

/// The error code of an error answer, after checking status and shape against the document.
pub async fn error_code(
    method: &str,
    path: &str,
    response: reqwest::Response,
    status: u16,
) -> (String, Value) {
    assert_eq!(response.status().as_u16(), status, "{method} {path}");
    let body = assert_documented(method, path, response).await;
    (
        body["error"]["code"].as_str().expect("code").to_string(),
        body,
    )
}

/// `tests/data`.
pub fn data_dir() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// Every dev object id.
pub fn object_ids() -> Vec<String> {
    let text = std::fs::read_to_string(data_dir().join("index.json")).expect("index.json");
    let index: Value = serde_json::from_str(&text).expect("index.json is JSON");
    index["objects"]
        .as_array()
        .expect("objects")
        .iter()
        .map(|o| o["id"].as_str().expect("id").to_string())
        .collect()
}

/// The bytes of a dev file.
pub fn data_file(relative: &str) -> Vec<u8> {
    std::fs::read(data_dir().join(relative)).unwrap_or_else(|e| panic!("{relative}: {e}"))
}

/// A dev cloud's gzip-compressed JSON copy, unpacked.
pub fn json_cloud(id: &str, kind: &str) -> Vec<u8> {
    use std::io::Read;
    let gz = data_file(&format!("objects/{id}/{kind}.json.gz"));
    let mut json = Vec::new();
    flate2::read::GzDecoder::new(&gz[..])
        .read_to_end(&mut json)
        .expect("gzip");
    json
}

/// 10,000 points on a torus (the most the planner takes without reduction): real work of a
/// few hundred milliseconds, cancellable between its stages.
pub fn dense_torus() -> Vec<u8> {
    let (big, small) = (0.05, 0.02);
    let n = 100;
    let mut points = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            // Golden-angle offsets keep the sample irregular, as a scan is.
            let u = (i as f64 + 0.618 * j as f64) / n as f64 * std::f64::consts::TAU;
            let v = j as f64 / n as f64 * std::f64::consts::TAU;
            let r = big + small * v.cos();
            points.push(graspd::geometry::Point::new(
                r * u.cos(),
                r * u.sin(),
                small * v.sin(),
            ));
        }
    }
    graspd::io::write_cloud_ply(
        &graspd::geometry::PointCloud::new(points, None).unwrap(),
        graspd::io::PlyEncoding::BinaryLittleEndian,
        graspd::io::Precision::Single,
    )
}
