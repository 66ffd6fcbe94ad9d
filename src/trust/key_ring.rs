//! The keys in memory, so that checking a token costs a hash and a map lookup, not a query.
//!
//! Keys are made and revoked by `graspd keys` (another process, the same database), so the
//! ring re-reads the table when it is older than [`REFRESH`]: a revocation takes effect within
//! that time. A token naming a key the ring does not hold makes it re-read at once, at most
//! every [`MISS_REFRESH`] (a new key works at once; a flood of made-up ids costs one query
//! per interval).

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, RwLock};
use std::time::{Duration, Instant};

use super::timestamp::unix_now;
use super::token::{digests_equal, hash_token, parse_token};
use super::{ApiKey, AuthError, KeyState, TrustError, TrustStore};

/// Longest a revocation or expiry of the table may go unseen.
pub const REFRESH: Duration = Duration::from_secs(1);
/// Shortest interval between re-reads caused by unknown key ids.
pub const MISS_REFRESH: Duration = Duration::from_millis(100);

type Keys = Arc<HashMap<i64, Arc<ApiKey>>>;

/// The key table, cached.
#[derive(Debug)]
pub struct KeyRing {
    store: Arc<dyn TrustStore>,
    keys: RwLock<Keys>,
    epoch: Instant,
    /// When the table was last read, microseconds after `epoch`.
    loaded_us: AtomicU64,
    reload: tokio::sync::Mutex<()>,
}

impl KeyRing {
    /// Reads the table once.
    pub async fn load(store: Arc<dyn TrustStore>) -> Result<Self, TrustError> {
        let ring = Self {
            store,
            keys: RwLock::new(Arc::default()),
            epoch: Instant::now(),
            loaded_us: AtomicU64::new(0),
            reload: tokio::sync::Mutex::new(()),
        };
        ring.reload().await?;
        Ok(ring)
    }

    /// Whether some key may authenticate now (neither revoked nor expired).
    pub fn has_active_key(&self) -> bool {
        let now = unix_now();
        self.snapshot()
            .values()
            .any(|k| k.state(now) == KeyState::Active)
    }

    /// The key a presented token belongs to, if it is valid now.
    pub async fn authenticate(&self, token: &str) -> Result<Arc<ApiKey>, AuthError> {
        let presented = parse_token(token).map_err(|_| AuthError::MalformedToken)?;
        if self.age() > REFRESH {
            self.refresh_older_than(REFRESH).await?;
        }
        let mut key = self.snapshot().get(&presented.key_id).cloned();
        if key.is_none() && self.age() > MISS_REFRESH {
            self.refresh_older_than(MISS_REFRESH).await?;
            key = self.snapshot().get(&presented.key_id).cloned();
        }
        let key = key.ok_or(AuthError::UnknownToken)?;
        if !digests_equal(&hash_token(presented.text), &key.token_hash) {
            return Err(AuthError::UnknownToken);
        }
        match key.state(unix_now()) {
            KeyState::Active => Ok(key),
            KeyState::Revoked => Err(AuthError::Revoked(key.id)),
            KeyState::Expired => Err(AuthError::Expired(key.id)),
        }
    }

    fn snapshot(&self) -> Keys {
        self.keys
            .read()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .clone()
    }

    fn age(&self) -> Duration {
        let loaded = Duration::from_micros(self.loaded_us.load(Ordering::Acquire));
        self.epoch.elapsed().saturating_sub(loaded)
    }

    /// Re-reads the table unless another request did so within `patience` while this one
    /// waited for the lock.
    async fn refresh_older_than(&self, patience: Duration) -> Result<(), AuthError> {
        let _one_at_a_time = self.reload.lock().await;
        if self.age() <= patience {
            return Ok(());
        }
        self.reload()
            .await
            .map_err(|e| AuthError::Unavailable(e.to_string()))
    }

    async fn reload(&self) -> Result<(), TrustError> {
        let keys: HashMap<i64, Arc<ApiKey>> = self
            .store
            .keys()
            .await?
            .into_iter()
            .map(|k| (k.id, Arc::new(k)))
            .collect();
        *self
            .keys
            .write()
            .unwrap_or_else(|poisoned| poisoned.into_inner()) = Arc::new(keys);
        let now = self.epoch.elapsed().as_micros() as u64;
        self.loaded_us.store(now.max(1), Ordering::Release);
        Ok(())
    }
}
