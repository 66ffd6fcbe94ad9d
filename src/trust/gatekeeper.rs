//! One check per request: the token, the scope the route needs, the robot it claims, the
//! key's rate. With auth off every caller passes with every scope.

use std::sync::Arc;
use std::time::Instant;

use super::{AuthError, KeyRing, Principal, RateLimiter, Scope};

/// The request's credentials as the API read them.
#[derive(Debug, Clone, Copy, Default)]
pub struct Credentials<'a> {
    /// The `Authorization` header, when sent.
    pub authorization: Option<&'a str>,
    /// The `X-Robot-Id` header, validated, when sent.
    pub robot_id: Option<&'a str>,
}

/// Lets requests through, or not.
#[derive(Debug, Clone)]
pub struct Gatekeeper {
    /// `None`: auth is off.
    ring: Option<Arc<KeyRing>>,
    limiter: Arc<RateLimiter>,
}

impl Gatekeeper {
    /// Auth on, with these keys.
    pub fn on(ring: Arc<KeyRing>) -> Self {
        Self {
            ring: Some(ring),
            limiter: Arc::default(),
        }
    }

    /// Auth off.
    pub fn off() -> Self {
        Self {
            ring: None,
            limiter: Arc::default(),
        }
    }

    pub fn is_on(&self) -> bool {
        self.ring.is_some()
    }

    /// The caller of a request that needs `scope`.
    pub async fn admit(
        &self,
        credentials: Credentials<'_>,
        scope: Scope,
    ) -> Result<Principal, AuthError> {
        let Some(ring) = &self.ring else {
            return Ok(Principal::open(credentials.robot_id.map(str::to_string)));
        };
        let header = credentials.authorization.ok_or(AuthError::MissingToken)?;
        let token = bearer_token(header).ok_or(AuthError::MalformedToken)?;
        let key = ring.authenticate(token).await?;
        if !key.scopes.allow(scope) {
            return Err(AuthError::MissingScope {
                key_id: key.id,
                scope,
            });
        }
        let robot_id = match (&key.robot_id, credentials.robot_id) {
            (Some(bound), Some(claimed)) if bound != claimed => {
                return Err(AuthError::RobotMismatch {
                    bound: bound.clone(),
                    claimed: claimed.to_string(),
                });
            }
            (Some(bound), _) => Some(bound.clone()),
            (None, claimed) => claimed.map(str::to_string),
        };
        if let Some((rate, burst)) = key.bucket_size() {
            self.limiter
                .take(key.id, rate, burst, Instant::now())
                .map_err(|retry_after| AuthError::RateLimited {
                    key_id: key.id,
                    rate,
                    retry_after,
                })?;
        }
        Ok(Principal {
            key_id: Some(key.id),
            scopes: key.scopes,
            bound_robot: key.robot_id.clone(),
            robot_id,
        })
    }
}

/// The token of `Bearer TOKEN` (the scheme's case does not matter, RFC 7235).
fn bearer_token(header: &str) -> Option<&str> {
    let (scheme, token) = header.trim().split_once(' ')?;
    let token = token.trim();
    (scheme.eq_ignore_ascii_case("bearer") && !token.is_empty()).then_some(token)
}
