//! The request of a planning route, taken apart in the order that keeps the server cheap to
//! refuse: query (422), `Content-Type` (415), a place on the worker pool (503), and only then
//! the body, read frame by frame up to the body limit (413 past it, without reading on) and
//! within the server's deadline (408 past it: a slow sender does not keep its place).
//!
//! The body is read here rather than by axum's `Bytes` extractor so that a declared
//! `Content-Length` over the limit is refused before a byte is read and a chunked body is
//! cut off at the limit; axum's `DefaultBodyLimit` does not apply to a body read this way.
//!
//! A request refused before its body is read still has its body discarded (read and
//! dropped, never buffered, up to the limit) by a task of its own while the answer goes
//! out: an HTTP/1 client that is still sending would otherwise see its connection reset
//! instead of the answer.

use std::time::Duration;

use axum::body::Body;
use axum::extract::{FromRequest, Request};
use axum::http::header::{CONTENT_LENGTH, CONTENT_TYPE};
use axum::http::request::Parts;
use bytes::{Bytes, BytesMut};
use http_body_util::BodyExt;

use super::{ApiError, AppState};
use crate::io::CloudFormat;
use crate::service::Admission;

/// How long a refused request's body is read and discarded at most.
const DISCARD_PATIENCE: Duration = Duration::from_secs(10);
/// The same for a body declared a little over the limit (it is refused by its headers).
const OVERSIZE_PATIENCE: Duration = Duration::from_secs(1);

/// Query parameters of a planning route, validated from the request line.
pub trait PlanningQuery: Sized + Send {
    fn from_parts(parts: &Parts) -> Result<Self, ApiError>;
}

/// A planning request, checked and admitted, with its whole body.
#[derive(Debug)]
pub struct PlanningRequest<Q> {
    pub query: Q,
    pub format: CloudFormat,
    pub admission: Admission,
    pub body: Bytes,
}

impl<Q: PlanningQuery> FromRequest<AppState> for PlanningRequest<Q> {
    type Rejection = ApiError;

    async fn from_request(request: Request, state: &AppState) -> Result<Self, ApiError> {
        let limit = state.max_body_bytes;
        let (parts, body) = request.into_parts();
        let declared = declared_length(&parts);
        if declared.is_some_and(|length| length > limit as u64) {
            refuse_oversized(body, declared, limit);
            return Err(ApiError::BodyTooLarge { limit });
        }
        let checked = Q::from_parts(&parts).and_then(|query| {
            let format = cloud_format(&parts)?;
            Ok((query, format, state.service.admit()?))
        });
        let (query, format, admission) = match checked {
            Ok(checked) => checked,
            Err(error) => {
                tokio::spawn(discard(body, limit, DISCARD_PATIENCE));
                return Err(error);
            }
        };
        let patience = state.service.pool().config().deadline;
        let expected = declared.unwrap_or(0) as usize;
        let body = read_limited(body, limit, expected, patience).await?;
        Ok(Self {
            query,
            format,
            admission,
            body,
        })
    }
}

/// The whole body of a data route (not a planning one): its `Content-Type` one of
/// `accepted` (415 otherwise), read up to the body limit (413 past it) within the deadline
/// (408 past it).
pub async fn read_data_body(
    request: Request,
    state: &AppState,
    accepted: &[&str],
) -> Result<Bytes, ApiError> {
    let limit = state.max_body_bytes;
    let (parts, body) = request.into_parts();
    let content_type = parts
        .headers
        .get(CONTENT_TYPE)
        .map(|v| String::from_utf8_lossy(v.as_bytes()).into_owned());
    let essence = content_type.as_deref().map(|ct| {
        ct.split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_ascii_lowercase()
    });
    if !essence.is_some_and(|e| accepted.contains(&e.as_str())) {
        tokio::spawn(discard(body, limit, DISCARD_PATIENCE));
        return Err(ApiError::UnsupportedMediaTypeFor {
            content_type,
            expected: accepted.join(", "),
        });
    }
    let declared = declared_length(&parts);
    if declared.is_some_and(|length| length > limit as u64) {
        refuse_oversized(body, declared, limit);
        return Err(ApiError::BodyTooLarge { limit });
    }
    let patience = state.service.pool().config().deadline;
    read_limited(body, limit, declared.unwrap_or(0) as usize, patience).await
}

/// The request's `Content-Length`, when it declares one.
fn declared_length(parts: &Parts) -> Option<u64> {
    parts
        .headers
        .get(CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok())
}

/// The cloud format named by the request's `Content-Type`.
fn cloud_format(parts: &Parts) -> Result<CloudFormat, ApiError> {
    let content_type = parts
        .headers
        .get(CONTENT_TYPE)
        .map(|v| String::from_utf8_lossy(v.as_bytes()).into_owned());
    content_type
        .as_deref()
        .and_then(CloudFormat::from_content_type)
        .ok_or(ApiError::UnsupportedMediaType { content_type })
}

/// Reads `body` to its end or until it passes `limit` bytes, within `patience`: a client that
/// sends too slowly gives its place up (408) instead of holding it.
async fn read_limited(
    mut body: Body,
    limit: usize,
    expected: usize,
    patience: Duration,
) -> Result<Bytes, ApiError> {
    let read = async {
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
    };
    tokio::time::timeout(patience, read)
        .await
        .map_err(|_| ApiError::BodyTimeout { patience })?
}

/// The body of a request refused for its declared length: one a little over the limit is
/// drained (for a second) so that its client, still sending, gets the answer rather than a
/// reset; a far larger one is not read at all.
fn refuse_oversized(body: Body, declared: Option<u64>, limit: usize) {
    if declared.is_some_and(|length| length <= 2 * limit as u64) {
        tokio::spawn(discard(body, 2 * limit, OVERSIZE_PATIENCE));
    }
}

/// Discards the body of a request refused before it was read, on a task of its own.
pub(super) fn discard_refused(body: Body, limit: usize) {
    tokio::spawn(discard(body, limit, DISCARD_PATIENCE));
}

/// Reads and drops `body`, at most `limit` bytes and `patience`.
async fn discard(mut body: Body, limit: usize, patience: Duration) {
    let drain = async {
        let mut seen = 0usize;
        while let Some(Ok(frame)) = body.frame().await {
            seen += frame.data_ref().map_or(0, Bytes::len);
            if seen > limit {
                break;
            }
        }
    };
    let _ = tokio::time::timeout(patience, drain).await;
}
