//! `POST /v1/analyze`: the object analysis of a cloud; nothing stored.

use axum::Json;
use axum::extract::State;

use crate::api::{AnalyzeQuery, AnalyzeResponse, ApiError, AppState, PlanningRequest};

pub async fn analyze(
    State(state): State<AppState>,
    request: PlanningRequest<AnalyzeQuery>,
) -> Result<Json<AnalyzeResponse>, ApiError> {
    let PlanningRequest {
        query: AnalyzeQuery(query),
        format,
        admission,
        body,
    } = request;
    let analysis = state
        .service
        .analyze_object(admission, body, format, &query)
        .await?;
    Ok(Json(AnalyzeResponse::new(analysis, &query)))
}
