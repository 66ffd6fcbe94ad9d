//! Why a request was not let through.

use std::time::Duration;

use super::Scope;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AuthError {
    #[error("missing token: send Authorization: Bearer TOKEN (graspd keys create makes one)")]
    MissingToken,
    #[error("malformed token: expected Authorization: Bearer gsk_<id>_<64 hex digits>")]
    MalformedToken,
    #[error("unknown token")]
    UnknownToken,
    #[error("the key {0} was revoked")]
    Revoked(i64),
    #[error("the key {0} has expired")]
    Expired(i64),
    #[error("the key {key_id} lacks the scope '{scope}' this route needs")]
    MissingScope { key_id: i64, scope: Scope },
    #[error("X-Robot-Id '{claimed}' contradicts the key, which is bound to robot '{bound}'")]
    RobotMismatch { bound: String, claimed: String },
    #[error("the key {key_id} is over its rate of {rate} requests/s; retry in {} ms", retry_after.as_millis())]
    RateLimited {
        key_id: i64,
        rate: f64,
        retry_after: Duration,
    },
    #[error("the key store does not answer: {0}")]
    Unavailable(String),
}
