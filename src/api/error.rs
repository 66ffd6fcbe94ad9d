//! The one error type of the HTTP API and the only place where errors become statuses.
//!
//! Every error answer has the body `{"error": {"code": "...", "message": "..."}}` (and
//! `"parameter"` for a bad query parameter); `code` is stable and machine-readable, `message`
//! is lowercase prose for the operator.

use axum::Json;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::experience::StoreError;
use crate::geometry::CloudError;
use crate::io::ReadError;
use crate::planner::PlanError;
use crate::service::{PoolError, ServiceError};
use crate::trust::{AuthError, TrustError};

/// Why a request got no regular answer.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// `Content-Type` missing or not a cloud format graspd reads.
    #[error("{}", match .content_type {
        Some(ct) => format!("unsupported content type '{ct}': send application/json, application/x-ply, model/ply, application/x-pcd or text/plain"),
        None => "missing content type: send application/json, application/x-ply, model/ply, application/x-pcd or text/plain".to_string(),
    })]
    UnsupportedMediaType { content_type: Option<String> },
    /// A data route's `Content-Type` is missing or not one it takes.
    #[error("{}", match .content_type {
        Some(ct) => format!("unsupported content type '{ct}': send {expected}"),
        None => format!("missing content type: send {expected}"),
    })]
    UnsupportedMediaTypeFor {
        content_type: Option<String>,
        expected: String,
    },
    /// A JSON body that is not what the route takes.
    #[error("invalid body: {0}")]
    InvalidBody(String),
    /// A query parameter that is unknown, repeated or out of range.
    #[error("query parameter '{name}': {message}")]
    InvalidParameter { name: String, message: String },
    /// The body is larger than `--max-body-mb`.
    #[error("request body is larger than the limit of {limit} bytes")]
    BodyTooLarge { limit: usize },
    /// The body did not arrive within the deadline.
    #[error("the request body did not arrive within {} ms", patience.as_millis())]
    BodyTimeout { patience: std::time::Duration },
    /// The body could not be received (the client stopped sending).
    #[error("reading the request body: {0}")]
    BodyRead(String),
    /// A use case failed.
    #[error(transparent)]
    Service(#[from] ServiceError),
    /// `GET /readyz` while the database does not answer.
    #[error("not ready: {0}")]
    NotReady(ServiceError),
    /// No such route.
    #[error("no route for {0}")]
    NotFound(String),
    /// The request's key is missing, not valid, lacks the scope, or is over its rate.
    #[error(transparent)]
    Auth(#[from] AuthError),
    /// The route exists, the method does not.
    #[error("method {method} not allowed for {path}")]
    MethodNotAllowed { method: String, path: String },
}

/// The `Retry-After` of a 503 while the database is down: a reconnection is tried every
/// quarter second, a PostgreSQL restart takes about a second.
const DATABASE_RETRY_AFTER: std::time::Duration = std::time::Duration::from_secs(1);

#[derive(Serialize)]
struct ErrorBody<'a> {
    error: ErrorDetail<'a>,
}

#[derive(Serialize)]
struct ErrorDetail<'a> {
    code: &'static str,
    message: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    parameter: Option<&'a str>,
}

impl ApiError {
    /// A bad query parameter.
    pub fn parameter(name: impl Into<String>, message: impl Into<String>) -> Self {
        Self::InvalidParameter {
            name: name.into(),
            message: message.into(),
        }
    }

    /// The status and stable code of this error.
    pub fn status_and_code(&self) -> (StatusCode, &'static str) {
        use StatusCode as S;
        match self {
            Self::UnsupportedMediaType { .. } => {
                (S::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type")
            }
            Self::UnsupportedMediaTypeFor { .. } => {
                (S::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type")
            }
            Self::InvalidBody(_) => (S::UNPROCESSABLE_ENTITY, "invalid_body"),
            Self::InvalidParameter { .. } => (S::UNPROCESSABLE_ENTITY, "invalid_parameter"),
            Self::BodyTooLarge { .. } => (S::PAYLOAD_TOO_LARGE, "body_too_large"),
            Self::BodyRead(_) => (S::BAD_REQUEST, "body_read_failed"),
            Self::BodyTimeout { .. } => (S::REQUEST_TIMEOUT, "body_timeout"),
            Self::NotReady(_) => (S::SERVICE_UNAVAILABLE, "not_ready"),
            Self::NotFound(_) => (S::NOT_FOUND, "not_found"),
            Self::MethodNotAllowed { .. } => (S::METHOD_NOT_ALLOWED, "method_not_allowed"),
            Self::Auth(error) => match error {
                AuthError::MissingToken => (S::UNAUTHORIZED, "missing_token"),
                AuthError::MalformedToken => (S::UNAUTHORIZED, "malformed_token"),
                AuthError::UnknownToken => (S::UNAUTHORIZED, "unknown_token"),
                AuthError::Revoked(_) => (S::UNAUTHORIZED, "revoked_key"),
                AuthError::Expired(_) => (S::UNAUTHORIZED, "expired_key"),
                AuthError::MissingScope { .. } => (S::FORBIDDEN, "missing_scope"),
                AuthError::RobotMismatch { .. } => (S::FORBIDDEN, "robot_mismatch"),
                AuthError::RateLimited { .. } => (S::TOO_MANY_REQUESTS, "rate_limited"),
                AuthError::Unavailable(_) => (S::SERVICE_UNAVAILABLE, "key_store_unavailable"),
            },
            Self::Service(error) => match error {
                ServiceError::Read(error) => match error.innermost() {
                    ReadError::Cloud(CloudError::Empty { .. }) => {
                        (S::UNPROCESSABLE_ENTITY, "empty_cloud")
                    }
                    ReadError::Cloud(CloudError::NormalCountMismatch { .. }) => {
                        (S::UNPROCESSABLE_ENTITY, "invalid_cloud")
                    }
                    ReadError::Views(_) => (S::UNPROCESSABLE_ENTITY, "invalid_views"),
                    ReadError::UnknownFormat(_) => {
                        (S::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type")
                    }
                    _ => (S::BAD_REQUEST, "malformed_cloud"),
                },
                ServiceError::Plan(error) => match error {
                    PlanError::Cancelled => (S::SERVICE_UNAVAILABLE, error.code()),
                    // Every other planner error is about the cloud.
                    _ => (S::UNPROCESSABLE_ENTITY, error.code()),
                },
                ServiceError::Pool(error) => match error {
                    PoolError::Busy { .. } => (S::SERVICE_UNAVAILABLE, "overloaded"),
                    PoolError::DeadlineExceeded { .. } => {
                        (S::SERVICE_UNAVAILABLE, "deadline_exceeded")
                    }
                    PoolError::Closed => (S::SERVICE_UNAVAILABLE, "shutting_down"),
                    PoolError::JobPanicked => (S::INTERNAL_SERVER_ERROR, "internal"),
                },
                ServiceError::Database(_) => (S::INTERNAL_SERVER_ERROR, "internal"),
                ServiceError::ExperienceNotFound(_) => (S::NOT_FOUND, "experience_not_found"),
                ServiceError::Import(_) => (S::UNPROCESSABLE_ENTITY, "invalid_import"),
                ServiceError::Gripper(_) => (S::UNPROCESSABLE_ENTITY, "invalid_parameter"),
                ServiceError::Trust(TrustError::Unavailable(_)) => {
                    (S::SERVICE_UNAVAILABLE, "database_unavailable")
                }
                ServiceError::Trust(_) => (S::INTERNAL_SERVER_ERROR, "internal"),
                ServiceError::Store(error) => match error {
                    StoreError::Entry(_) => (S::UNPROCESSABLE_ENTITY, "invalid_import"),
                    StoreError::WriterGone => (S::SERVICE_UNAVAILABLE, "shutting_down"),
                    StoreError::Unavailable(_) => (S::SERVICE_UNAVAILABLE, "database_unavailable"),
                    StoreError::Database(_) | StoreError::Corrupt { .. } => {
                        (S::INTERNAL_SERVER_ERROR, "internal")
                    }
                },
            },
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (status, code) = self.status_and_code();
        let message = self.to_string();
        if status.is_server_error() {
            tracing::warn!(status = status.as_u16(), code, "{message}");
        } else {
            tracing::info!(status = status.as_u16(), code, "{message}");
        }
        let parameter = match &self {
            Self::InvalidParameter { name, .. } => Some(name.as_str()),
            Self::Service(ServiceError::Gripper(e)) => Some(e.parameter),
            _ => None,
        };
        let body = ErrorBody {
            error: ErrorDetail {
                code,
                message,
                parameter,
            },
        };
        let mut response = (status, Json(body)).into_response();
        let retry_after = match &self {
            Self::Service(ServiceError::Pool(PoolError::Busy { retry_after, .. }))
            | Self::Auth(AuthError::RateLimited { retry_after, .. }) => Some(*retry_after),
            Self::Service(ServiceError::Store(StoreError::Unavailable(_)))
            | Self::Service(ServiceError::Trust(TrustError::Unavailable(_)))
            | Self::NotReady(ServiceError::Store(StoreError::Unavailable(_))) => {
                Some(DATABASE_RETRY_AFTER)
            }
            _ => None,
        };
        let headers = response.headers_mut();
        if let Some(retry_after) = retry_after {
            // Whole seconds (RFC 9110), rounded up: a client that waits this long finds room.
            let seconds = retry_after.as_secs_f64().ceil().max(1.0) as u64;
            headers.insert(header::RETRY_AFTER, HeaderValue::from(seconds));
        }
        if let Self::Auth(error) = &self
            && status == StatusCode::UNAUTHORIZED
        {
            // RFC 6750: a missing token gets the bare challenge, a bad one says so.
            let challenge = match error {
                AuthError::MissingToken => r#"Bearer realm="graspd""#,
                _ => r#"Bearer realm="graspd", error="invalid_token""#,
            };
            headers.insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static(challenge),
            );
        }
        response
    }
}
