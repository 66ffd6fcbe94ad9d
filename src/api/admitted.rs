//! A place on the worker pool, taken as an extractor: after the query and content type are
//! checked and before the body is read, so that a busy server answers 503 at once and reads
//! no body it cannot serve.

use axum::extract::FromRequestParts;
use axum::http::request::Parts;

use super::{ApiError, AppState};
use crate::service::Admission;

/// The request's admission to the worker pool.
#[derive(Debug)]
pub struct Admitted(pub Admission);

impl FromRequestParts<AppState> for Admitted {
    type Rejection = ApiError;

    async fn from_request_parts(_: &mut Parts, state: &AppState) -> Result<Self, ApiError> {
        Ok(Admitted(state.service.admit()?))
    }
}
