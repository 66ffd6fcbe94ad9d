//! `GET /healthz` (the process answers) and `GET /readyz` (its database answers too).

use axum::Json;
use axum::extract::State;
use serde_json::{Value, json};

use crate::api::{ApiError, AppState};
use crate::service::Readiness;

pub async fn healthz() -> Json<Value> {
    Json(json!({ "status": "ok" }))
}

pub async fn readyz(State(state): State<AppState>) -> Result<Json<Readiness>, ApiError> {
    state
        .service
        .readiness()
        .await
        .map(Json)
        .map_err(ApiError::NotReady)
}
