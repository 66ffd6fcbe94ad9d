//! The check in front of every route but the open ones: the `Authorization` and `X-Robot-Id`
//! headers go to the [`crate::trust::Gatekeeper`], and the [`Principal`] it answers is put in
//! the request's extensions for the handler. Runs before any body is read.

use axum::extract::{Request, State};
use axum::http::header::AUTHORIZATION;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::cloud_body::discard_refused;
use super::query_params::robot_id;
use super::{ApiError, AppState, Endpoint};
use crate::trust::{AuthError, Credentials, Principal};

/// The middleware of route `endpoint`.
pub async fn authenticate(
    State((state, endpoint)): State<(AppState, Endpoint)>,
    request: Request,
    next: Next,
) -> Response {
    let Some(scope) = endpoint.scope(request.uri()) else {
        return next.run(request).await;
    };
    let (mut parts, body) = request.into_parts();
    let admitted = async {
        let claimed = robot_id(&parts)?;
        let authorization = match parts.headers.get(AUTHORIZATION) {
            Some(value) => Some(value.to_str().map_err(|_| AuthError::MalformedToken)?),
            None => None,
        };
        let credentials = Credentials {
            authorization,
            robot_id: claimed.as_deref(),
        };
        Ok::<Principal, ApiError>(state.gatekeeper.admit(credentials, scope).await?)
    }
    .await;
    match admitted {
        Ok(caller) => {
            parts.extensions.insert(caller);
            next.run(Request::from_parts(parts, body)).await
        }
        Err(error) => {
            discard_refused(body, state.max_body_bytes);
            error.into_response()
        }
    }
}
