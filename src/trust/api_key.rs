//! An API key as stored (never its token), and what making one takes.

use serde::Serialize;

use super::timestamp::rfc3339;
use super::{Scopes, TokenHash};

/// A key's row.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiKey {
    pub id: i64,
    pub name: Option<String>,
    pub token_hash: TokenHash,
    pub scopes: Scopes,
    /// The robot the key speaks for: stamped on what it stores and reports.
    pub robot_id: Option<String>,
    /// Requests per second, on average; `None`: no limit.
    pub rate: Option<f64>,
    /// Requests at once above the rate; default `max(1, ceil(rate))`.
    pub burst: Option<u32>,
    /// Unix seconds.
    pub created_at: i64,
    pub expires_at: Option<i64>,
    pub revoked_at: Option<i64>,
}

/// Why a key does not authenticate now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyState {
    Active,
    Expired,
    Revoked,
}

impl ApiKey {
    pub fn state(&self, now: i64) -> KeyState {
        if self.revoked_at.is_some() {
            KeyState::Revoked
        } else if self.expires_at.is_some_and(|at| at <= now) {
            KeyState::Expired
        } else {
            KeyState::Active
        }
    }

    /// The token bucket's size: `burst`, else one second's worth of the rate (at least 1).
    pub fn bucket_size(&self) -> Option<(f64, f64)> {
        let rate = self.rate?;
        let burst = self.burst.map_or_else(|| rate.ceil().max(1.0), f64::from);
        Some((rate, burst))
    }

    /// The key as `graspd keys list` shows it (no token, no hash).
    pub fn listing(&self, now: i64) -> KeyListing {
        KeyListing {
            id: self.id,
            name: self.name.clone(),
            scopes: self.scopes.names(),
            robot_id: self.robot_id.clone(),
            rate: self.rate,
            burst: self.bucket_size().map(|(_, b)| b as u32),
            created_at: rfc3339(self.created_at),
            expires_at: self.expires_at.map(rfc3339),
            revoked_at: self.revoked_at.map(rfc3339),
            state: match self.state(now) {
                KeyState::Active => "active",
                KeyState::Expired => "expired",
                KeyState::Revoked => "revoked",
            },
        }
    }
}

/// What `graspd keys create` asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct NewKey {
    pub name: Option<String>,
    pub scopes: Scopes,
    pub robot_id: Option<String>,
    pub expires_at: Option<i64>,
    pub rate: Option<f64>,
    pub burst: Option<u32>,
}

/// A key just made: the only time its token is known.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CreatedKey {
    pub id: i64,
    pub token: String,
    pub scopes: Vec<&'static str>,
    pub robot_id: Option<String>,
    pub expires_at: Option<String>,
    pub rate: Option<f64>,
    pub burst: Option<u32>,
    pub name: Option<String>,
}

impl CreatedKey {
    /// Key `id`, just stored as `key`, with its `token`.
    pub fn of(id: i64, token: String, key: NewKey) -> Self {
        Self {
            id,
            token,
            scopes: key.scopes.names(),
            robot_id: key.robot_id,
            expires_at: key.expires_at.map(rfc3339),
            rate: key.rate,
            burst: key.burst,
            name: key.name,
        }
    }
}

/// A line of `graspd keys list`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KeyListing {
    pub id: i64,
    pub name: Option<String>,
    pub scopes: Vec<&'static str>,
    pub robot_id: Option<String>,
    pub rate: Option<f64>,
    pub burst: Option<u32>,
    pub created_at: String,
    pub expires_at: Option<String>,
    pub revoked_at: Option<String>,
    pub state: &'static str,
}
