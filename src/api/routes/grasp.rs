//! `POST /v1/grasp`: a force-closure grasp for the object in a cloud.

use axum::Json;
use axum::extract::State;

use crate::api::{ApiError, AppState, GraspQuery, GraspResponse, PlanningRequest};

pub async fn grasp(
    State(state): State<AppState>,
    request: PlanningRequest<GraspQuery>,
) -> Result<Json<GraspResponse>, ApiError> {
    let PlanningRequest {
        query: GraspQuery(query),
        format,
        admission,
        body,
    } = request;
    let planned = state
        .service
        .plan_grasp(admission, body, format, &query)
        .await?;
    Ok(Json(GraspResponse::new(planned, &query)))
}
