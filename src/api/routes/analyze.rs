//! `POST /v1/analyze`: the object analysis of a cloud; nothing stored.

use axum::Json;
use axum::extract::State;

use crate::api::{AnalyzeQuery, ApiError, AppState, Admitted, CloudBody, CloudType};
use crate::service::Analysis;

pub async fn analyze(
    State(state): State<AppState>,
    AnalyzeQuery(request): AnalyzeQuery,
    CloudType(format): CloudType,
    Admitted(admission): Admitted,
    CloudBody(body): CloudBody,
) -> Result<Json<Analysis>, ApiError> {
    Ok(Json(state.service.analyze_object(admission, body, format, request).await?))
}
