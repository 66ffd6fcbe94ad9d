//! `POST /v1/analyze`: the object analysis of a cloud; nothing stored.

use axum::Json;
use axum::extract::State;

use crate::api::{
    Admitted, AnalyzeQuery, AnalyzeResponse, ApiError, AppState, CloudBody, CloudType,
};

pub async fn analyze(
    State(state): State<AppState>,
    AnalyzeQuery(request): AnalyzeQuery,
    CloudType(format): CloudType,
    Admitted(admission): Admitted,
    CloudBody(body): CloudBody,
) -> Result<Json<AnalyzeResponse>, ApiError> {
    let analysis = state
        .service
        .analyze_object(admission, body, format, &request)
        .await?;
    Ok(Json(AnalyzeResponse::new(analysis, &request)))
}
