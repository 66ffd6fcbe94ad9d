//! The settings of `graspd serve`, from flags, `GRASPD_*` variables, a TOML file and the
//! defaults, in that order of precedence.

use std::collections::BTreeMap;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::time::Duration;

use serde::Deserialize;

use crate::geometry::Real;
use crate::gripper::{GripperTable, GripperToml};
use crate::planner::SIMILARITY_THRESHOLD;
use crate::service::default_queue;
use crate::telemetry::LogFormat;
use crate::trust::AuthMode;

use super::TlsFiles;

/// Default body limit: a binary PLY of 2,000,000 points with normals in single precision
/// (24 bytes a point, 48 MB), or without normals in double precision, fits with room.
pub const DEFAULT_MAX_BODY_MB: usize = 64;

/// Default deadline per planning request.
pub const DEFAULT_DEADLINE_MS: u64 = 30_000;

/// The validated settings of the server.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeConfig {
    /// Address to listen on; port 0 picks a free one. Default `127.0.0.1:8080`.
    pub listen: SocketAddr,
    /// The SQLite file (or `sqlite://PATH`), created and migrated on first start, or a
    /// `postgres://` URL (see [`super::DatabaseLocation`]). Default `graspd.db`.
    pub database: PathBuf,
    /// Planning jobs at once. Default: the number of cores.
    pub workers: usize,
    /// Requests that may wait for a worker, at most; more get 503 at once, and so does one
    /// that could not run within the deadline at the measured service time. Default
    /// [`default_queue`]: workers × deadline / 0.5 s.
    pub queue: usize,
    /// Longest a planning request may wait and run before its 503. Default 30 s.
    pub deadline: Duration,
    /// Largest request body, bytes. Default 64 MiB.
    pub max_body_bytes: usize,
    /// Human lines (default) or JSON.
    pub log_format: LogFormat,
    /// Largest descriptor distance at which a stored object counts as the same or a similar
    /// one. Default [`SIMILARITY_THRESHOLD`].
    pub similarity: Real,
    /// The grippers requests may name: the built-in ones and the config file's
    /// `[grippers.NAME]` tables.
    pub grippers: GripperTable,
    /// Whether requests need a key. Default `auto`: on unless listening on loopback only.
    pub auth: AuthMode,
    /// HTTPS with these files; `None` (the default): plain HTTP.
    pub tls: Option<TlsFiles>,
}

impl ServeConfig {
    /// The defaults, listening on `listen` with the database at `database`.
    pub fn new(listen: SocketAddr, database: impl Into<PathBuf>) -> Self {
        let workers = default_workers();
        let deadline = Duration::from_millis(DEFAULT_DEADLINE_MS);
        Self {
            listen,
            database: database.into(),
            workers,
            queue: default_queue(workers, deadline),
            deadline,
            max_body_bytes: DEFAULT_MAX_BODY_MB << 20,
            log_format: LogFormat::Human,
            similarity: SIMILARITY_THRESHOLD,
            grippers: GripperTable::default(),
            auth: AuthMode::Auto,
            tls: None,
        }
    }
}

impl Default for ServeConfig {
    fn default() -> Self {
        Self::new(SocketAddr::from(([127, 0, 0, 1], 8080)), "graspd.db")
    }
}

fn default_workers() -> usize {
    std::thread::available_parallelism().map_or(2, usize::from)
}

/// Settings as given by flags and environment (`None` = not given), or by the config file.
/// The file uses the flags' names: `listen`, `db`, `workers`, `queue`, `deadline_ms`,
/// `max_body_mb`, `log_format`, `similarity`, `auth`, `tls_cert`, `tls_key`; and
/// `[grippers.NAME]` tables (file only).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigLayer {
    pub listen: Option<SocketAddr>,
    pub db: Option<PathBuf>,
    pub workers: Option<usize>,
    pub queue: Option<usize>,
    pub deadline_ms: Option<u64>,
    pub max_body_mb: Option<usize>,
    pub log_format: Option<LogFormat>,
    pub similarity: Option<Real>,
    pub grippers: Option<BTreeMap<String, GripperToml>>,
    pub auth: Option<AuthMode>,
    pub tls_cert: Option<PathBuf>,
    pub tls_key: Option<PathBuf>,
}

/// Why the settings are not usable.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("reading config file {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("config file {path}: {message}")]
    Parse { path: String, message: String },
    #[error("config key {key}: {message}")]
    Gripper { key: String, message: String },
    #[error("similarity must be a finite number >= 0, got {0}")]
    Similarity(Real),
    #[error("tls-cert and tls-key go together: {0} is given without the other")]
    TlsHalf(&'static str),
    #[error("{name} must be at least {min}, got {value}")]
    TooSmall {
        name: &'static str,
        min: u64,
        value: u64,
    },
}

impl ConfigLayer {
    /// Reads a TOML config file.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: shown.clone(),
            source,
        })?;
        Self::from_toml(&text, &shown)
    }

    /// Parses a config file's text; `shown` names it in errors.
    pub fn from_toml(text: &str, shown: &str) -> Result<Self, ConfigError> {
        toml::from_str(text).map_err(|e| ConfigError::Parse {
            path: shown.to_string(),
            message: e.message().to_string(),
        })
    }

    /// This layer over `lower`: what this one gives wins.
    pub fn over(self, lower: ConfigLayer) -> ConfigLayer {
        ConfigLayer {
            listen: self.listen.or(lower.listen),
            db: self.db.or(lower.db),
            workers: self.workers.or(lower.workers),
            queue: self.queue.or(lower.queue),
            deadline_ms: self.deadline_ms.or(lower.deadline_ms),
            max_body_mb: self.max_body_mb.or(lower.max_body_mb),
            log_format: self.log_format.or(lower.log_format),
            similarity: self.similarity.or(lower.similarity),
            grippers: self.grippers.or(lower.grippers),
            auth: self.auth.or(lower.auth),
            tls_cert: self.tls_cert.or(lower.tls_cert),
            tls_key: self.tls_key.or(lower.tls_key),
        }
    }

    /// The settings, defaults filled in and ranges checked.
    pub fn resolve(self) -> Result<ServeConfig, ConfigError> {
        let defaults = ServeConfig::default();
        let at_least = |name, min: u64, value: u64| {
            if value < min {
                Err(ConfigError::TooSmall { name, min, value })
            } else {
                Ok(value)
            }
        };
        let workers = at_least(
            "workers",
            1,
            self.workers.unwrap_or(defaults.workers) as u64,
        )? as usize;
        let deadline_ms = at_least(
            "deadline-ms",
            1,
            self.deadline_ms.unwrap_or(DEFAULT_DEADLINE_MS),
        )?;
        let max_body_mb = at_least(
            "max-body-mb",
            1,
            self.max_body_mb.unwrap_or(DEFAULT_MAX_BODY_MB) as u64,
        )? as usize;
        let similarity = self.similarity.unwrap_or(SIMILARITY_THRESHOLD);
        if !(similarity.is_finite() && similarity >= 0.0) {
            return Err(ConfigError::Similarity(similarity));
        }
        let grippers = match &self.grippers {
            None => GripperTable::default(),
            Some(configured) => {
                GripperTable::with_configured(configured).map_err(|e| ConfigError::Gripper {
                    key: e.field,
                    message: e.message,
                })?
            }
        };
        let tls = match (self.tls_cert, self.tls_key) {
            (Some(cert), Some(key)) => Some(TlsFiles { cert, key }),
            (None, None) => None,
            (Some(_), None) => return Err(ConfigError::TlsHalf("tls-cert")),
            (None, Some(_)) => return Err(ConfigError::TlsHalf("tls-key")),
        };
        Ok(ServeConfig {
            grippers,
            tls,
            listen: self.listen.unwrap_or(defaults.listen),
            database: self.db.unwrap_or(defaults.database),
            workers,
            queue: self
                .queue
                .unwrap_or_else(|| default_queue(workers, Duration::from_millis(deadline_ms))),
            deadline: Duration::from_millis(deadline_ms),
            max_body_bytes: max_body_mb << 20,
            log_format: self.log_format.unwrap_or_default(),
            similarity,
            auth: self.auth.unwrap_or_default(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_win_over_the_file_and_the_file_over_defaults() {
        let file: ConfigLayer =
            toml::from_str("workers = 3\nqueue = 5\nlog_format = \"json\"\n").unwrap();
        let flags = ConfigLayer {
            queue: Some(1),
            ..Default::default()
        };
        let config = flags.over(file).resolve().unwrap();
        assert_eq!(
            (config.workers, config.queue, config.log_format),
            (3, 1, LogFormat::Json)
        );
        assert_eq!(config.listen, "127.0.0.1:8080".parse().unwrap());
        assert_eq!(config.max_body_bytes, 64 << 20);
    }

    #[test]
    fn the_queue_defaults_to_what_the_deadline_absorbs() {
        let config = ConfigLayer {
            workers: Some(4),
            ..Default::default()
        }
        .resolve()
        .unwrap();
        // 4 workers × 30 s / 0.5 s a job (issue 27: 2 × workers refused what 30 s could serve).
        assert_eq!(config.queue, 240);
        let short = ConfigLayer {
            workers: Some(4),
            deadline_ms: Some(1_000),
            ..Default::default()
        }
        .resolve()
        .unwrap();
        assert_eq!(short.queue, 8);
    }

    #[test]
    fn zero_workers_and_unknown_keys_are_refused() {
        let error = ConfigLayer {
            workers: Some(0),
            ..Default::default()
        }
        .resolve()
        .unwrap_err();
        assert_eq!(error.to_string(), "workers must be at least 1, got 0");
        assert!(toml::from_str::<ConfigLayer>("wokers = 2").is_err());
    }

    #[test]
    fn a_bad_gripper_in_the_file_is_refused_naming_its_key() {
        let file: ConfigLayer = toml::from_str(
            "[grippers.tiny]\nkind = \"parallel\"\nopening_max = 0.0\nfinger_width = 0.02\n\
             finger_depth = 0.02\nfinger_thickness = 0.01\npalm_depth = 0.05\n\
             palm_half_extents = [0.03, 0.05, 0.03]\njoint_names = [\"j\"]\n",
        )
        .unwrap();
        let error = file.resolve().unwrap_err().to_string();
        assert!(
            error.starts_with("config key grippers.tiny.opening_max:"),
            "{error}"
        );
    }
}
