//! `POST /v1/grasp`: a force-closure grasp for the object in a cloud.

use axum::Json;
use axum::extract::State;

use crate::api::{Admitted, ApiError, AppState, CloudBody, CloudType, GraspQuery};

pub async fn grasp(
    State(state): State<AppState>,
    GraspQuery(request): GraspQuery,
    CloudType(format): CloudType,
    Admitted(admission): Admitted,
    CloudBody(body): CloudBody,
) -> Result<Json<serde_json::Value>, ApiError> {
    Ok(Json(
        state
            .service
            .plan_grasp(admission, body, format, request)
            .await?,
    ))
}
