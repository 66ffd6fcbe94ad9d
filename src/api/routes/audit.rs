//! `GET /v1/audit`: the audit trail, oldest first, page by page (admin).

use axum::Json;
use axum::extract::State;
use axum::http::Uri;

use crate::api::query_params::audit_page;
use crate::api::{ApiError, AppState};
use crate::trust::AuditPage;

pub async fn audit(State(state): State<AppState>, uri: Uri) -> Result<Json<AuditPage>, ApiError> {
    let (after, limit) = audit_page(&uri)?;
    Ok(Json(state.service.audit_page(after, limit).await?))
}
