//! `POST /v1/grasp`: a force-closure grasp for the object in a cloud.

use axum::Json;
use axum::extract::State;

use crate::api::{ApiError, AppState, GraspQuery, PlanningRequest};

pub async fn grasp(
    State(state): State<AppState>,
    request: PlanningRequest<GraspQuery>,
) -> Result<Json<serde_json::Value>, ApiError> {
    let PlanningRequest {
        query: GraspQuery(query),
        format,
        admission,
        body,
    } = request;
    Ok(Json(
        state
            .service
            .plan_grasp(admission, body, format, query)
            .await?,
    ))
}
