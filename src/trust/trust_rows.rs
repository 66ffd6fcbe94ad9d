//! Keys and audit events read from rows of either database: the columns hold the same text
//! and numbers in SQLite and in PostgreSQL (`migrations/`, `migrations/postgres/`), read as
//! plain tuples, so one reading serves both stores.

use super::timestamp::rfc3339_ms;
use super::token::parse_hash;
use super::{ApiKey, AuditPage, AuditRecord, Scopes, TrustError};

/// Every key, in id order.
pub(super) const SELECT_KEYS: &str = "SELECT id, name, token_hash, scopes, robot_id, rate, \
                                      burst, created_at, expires_at, revoked_at \
                                      FROM api_key ORDER BY id";

/// The columns of [`SELECT_KEYS`].
pub(super) type KeyColumns = (
    i64,
    Option<String>,
    String,
    String,
    Option<String>,
    Option<f64>,
    Option<i64>,
    i64,
    Option<i64>,
    Option<i64>,
);

/// The columns of an audit page's query (`id, at_ms, action, key_id, robot_id, target,
/// detail`).
pub(super) type AuditColumns = (
    i64,
    i64,
    String,
    Option<i64>,
    Option<String>,
    Option<String>,
    String,
);

/// The key a row of [`SELECT_KEYS`] holds.
pub(super) fn key_of(columns: KeyColumns) -> Result<ApiKey, TrustError> {
    let (id, name, hash, scopes, robot_id, rate, burst, created_at, expires_at, revoked_at) =
        columns;
    let corrupt = |message: String| TrustError::Corrupt { id, message };
    Ok(ApiKey {
        id,
        name,
        token_hash: parse_hash(&hash).ok_or_else(|| corrupt("token_hash".into()))?,
        scopes: Scopes::parse(&scopes).map_err(|e| corrupt(e.to_string()))?,
        robot_id,
        rate,
        burst: burst
            .map(u32::try_from)
            .transpose()
            .map_err(|_| corrupt("burst".into()))?,
        created_at,
        expires_at,
        revoked_at,
    })
}

/// The page of `limit` events out of `rows`, read with one more to tell a last page.
pub(super) fn audit_page_of(rows: Vec<AuditColumns>, limit: usize) -> AuditPage {
    let mut events: Vec<AuditRecord> = rows
        .into_iter()
        .map(
            |(id, at_ms, action, key_id, robot_id, target, detail)| AuditRecord {
                id,
                at: rfc3339_ms(at_ms),
                action,
                key_id,
                robot_id,
                target,
                // Written by the store as a JSON object; a row edited by hand into something
                // else shows as `null` rather than failing the page.
                detail: serde_json::from_str(&detail).unwrap_or_default(),
            },
        )
        .collect();
    let more = events.len() > limit;
    events.truncate(limit);
    let next_after = more.then(|| events.last().map(|e| e.id)).flatten();
    AuditPage { events, next_after }
}
