//! The request body of the planning routes: its format from `Content-Type` (415 otherwise)
//! and its bytes, read frame by frame up to the body limit (413 past it, without reading on).
//!
//! The body is read here rather than by axum's `Bytes` extractor so that a declared
//! `Content-Length` over the limit is refused before a byte is read and a chunked body is
//! cut off at the limit; axum's own `DefaultBodyLimit` (2 MB by default) does not apply to
//! a body read this way.

use axum::body::Body;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::header::{CONTENT_LENGTH, CONTENT_TYPE};
use axum::http::request::Parts;
use bytes::{Bytes, BytesMut};
use http_body_util::BodyExt;

use super::{ApiError, AppState};
use crate::io::CloudFormat;

/// The cloud format named by the request's `Content-Type`.
#[derive(Debug, Clone, Copy)]
pub struct CloudType(pub CloudFormat);

impl<S: Send + Sync> FromRequestParts<S> for CloudType {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, ApiError> {
        let content_type = parts
            .headers
            .get(CONTENT_TYPE)
            .map(|v| String::from_utf8_lossy(v.as_bytes()).into_owned());
        content_type
            .as_deref()
            .and_then(CloudFormat::from_content_type)
            .map(CloudType)
            .ok_or(ApiError::UnsupportedMediaType { content_type })
    }
}

/// The whole body, at most `AppState::max_body_bytes` long.
#[derive(Debug, Clone)]
pub struct CloudBody(pub Bytes);

impl FromRequest<AppState> for CloudBody {
    type Rejection = ApiError;

    async fn from_request(request: Request, state: &AppState) -> Result<Self, ApiError> {
        let limit = state.max_body_bytes;
        let declared = request
            .headers()
            .get(CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<u64>().ok());
        if declared.is_some_and(|length| length > limit as u64) {
            return Err(ApiError::BodyTooLarge { limit });
        }
        let bytes =
            read_limited(request.into_body(), limit, declared.unwrap_or(0) as usize).await?;
        Ok(CloudBody(bytes))
    }
}

/// Reads `body` to its end or until it passes `limit` bytes.
async fn read_limited(mut body: Body, limit: usize, expected: usize) -> Result<Bytes, ApiError> {
    let mut buffer = BytesMut::with_capacity(expected.min(limit));
    while let Some(frame) = body.frame().await {
        let frame = frame.map_err(|e| ApiError::BodyRead(e.to_string()))?;
        if let Ok(data) = frame.into_data() {
            if buffer.len() + data.len() > limit {
                return Err(ApiError::BodyTooLarge { limit });
            }
            buffer.extend_from_slice(&data);
        }
    }
    Ok(buffer.freeze())
}
