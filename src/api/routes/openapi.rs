//! `GET /openapi.yaml`: the API's description, the file at the crate root as built in.

use axum::http::header;
use axum::response::IntoResponse;

/// `openapi.yaml`, checked against the served routes and real responses by `tests/http_openapi.rs`.
pub const OPENAPI_YAML: &str = include_str!("../../../openapi.yaml");

pub async fn openapi() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "application/yaml")], OPENAPI_YAML)
}
