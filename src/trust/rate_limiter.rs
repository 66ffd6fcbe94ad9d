//! Per-key token buckets: a key with rate R and burst B may send B requests at once and R a
//! second on average; one more is told how long until its next token.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

#[derive(Debug, Clone, Copy)]
struct Bucket {
    tokens: f64,
    at: Instant,
}

/// The buckets of every key that has a rate.
#[derive(Debug, Default)]
pub struct RateLimiter {
    buckets: Mutex<HashMap<i64, Bucket>>,
}

impl RateLimiter {
    /// Takes a token from key `key_id`'s bucket (`rate` per second, `burst` deep), or says
    /// how long until there is one.
    pub fn take(&self, key_id: i64, rate: f64, burst: f64, now: Instant) -> Result<(), Duration> {
        let mut buckets = self
            .buckets
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        let bucket = buckets.entry(key_id).or_insert(Bucket {
            tokens: burst,
            at: now,
        });
        let elapsed = now.saturating_duration_since(bucket.at).as_secs_f64();
        bucket.tokens = (bucket.tokens + elapsed * rate).min(burst);
        bucket.at = now;
        if bucket.tokens >= 1.0 {
            bucket.tokens -= 1.0;
            Ok(())
        } else {
            Err(Duration::from_secs_f64((1.0 - bucket.tokens) / rate))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_burst_passes_then_the_rate_refills_one_token_at_a_time() {
        let limiter = RateLimiter::default();
        let t0 = Instant::now();
        assert!(limiter.take(1, 2.0, 3.0, t0).is_ok());
        assert!(limiter.take(1, 2.0, 3.0, t0).is_ok());
        assert!(limiter.take(1, 2.0, 3.0, t0).is_ok());
        let wait = limiter.take(1, 2.0, 3.0, t0).unwrap_err();
        assert!((wait.as_secs_f64() - 0.5).abs() < 1e-9, "{wait:?}");
        assert!(
            limiter
                .take(1, 2.0, 3.0, t0 + Duration::from_millis(500))
                .is_ok()
        );
        // Another key has a bucket of its own.
        assert!(limiter.take(2, 2.0, 3.0, t0).is_ok());
    }
}
