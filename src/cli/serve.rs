//! `graspd serve`: settings from flags, `GRASPD_*` variables and `--config FILE` (TOML), then
//! the server until SIGINT or SIGTERM.

use std::net::SocketAddr;
use std::path::PathBuf;

use clap::Args;

use crate::app::{Application, ConfigLayer};
use crate::telemetry::{LogFormat, init_logging};
use crate::trust::AuthMode;

/// Flags of `graspd serve`; each has a `GRASPD_*` variable and a config-file key, and wins
/// over both.
#[derive(Debug, Args)]
pub struct ServeArgs {
    /// Address to listen on [default: 127.0.0.1:8080]
    #[arg(long, env = "GRASPD_LISTEN")]
    listen: Option<SocketAddr>,
    /// SQLite database file (or sqlite://PATH), created and migrated on first start, or a
    /// PostgreSQL URL (postgres://USER@HOST/DB) that several replicas share [default: graspd.db]
    #[arg(long, env = "GRASPD_DB")]
    db: Option<PathBuf>,
    /// Planning jobs at once [default: number of cores]
    #[arg(long, env = "GRASPD_WORKERS")]
    workers: Option<usize>,
    /// Requests that may wait for a worker; beyond, or when one could not run within the
    /// deadline at the measured service time, 503 at once [default: workers x deadline / 0.5 s]
    #[arg(long, env = "GRASPD_QUEUE")]
    queue: Option<usize>,
    /// Deadline of a planning request, milliseconds [default: 30000]
    #[arg(long, env = "GRASPD_DEADLINE_MS")]
    deadline_ms: Option<u64>,
    /// Largest request body, MiB [default: 64]
    #[arg(long, env = "GRASPD_MAX_BODY_MB")]
    max_body_mb: Option<usize>,
    /// Log format: human or json [default: human]
    #[arg(long, env = "GRASPD_LOG_FORMAT")]
    log_format: Option<LogFormat>,
    /// Largest Zernike-descriptor distance at which a stored object counts as known
    /// [default: 0.025]
    #[arg(long, env = "GRASPD_SIMILARITY")]
    similarity: Option<f64>,
    /// Whether requests need a key (`graspd keys create`): on, off, or auto (on unless
    /// listening on loopback only) [default: auto]
    #[arg(long, env = "GRASPD_AUTH")]
    auth: Option<AuthMode>,
    /// PEM certificate chain: serve HTTPS (rustls) instead of HTTP; needs --tls-key
    #[arg(long, env = "GRASPD_TLS_CERT")]
    tls_cert: Option<PathBuf>,
    /// PEM private key of --tls-cert
    #[arg(long, env = "GRASPD_TLS_KEY")]
    tls_key: Option<PathBuf>,
    /// TOML file with any of the settings above (keys as the flags, with underscores)
    #[arg(long, env = "GRASPD_CONFIG")]
    config: Option<PathBuf>,
}

/// Runs the server on a multi-threaded runtime until it is stopped.
pub fn run(args: ServeArgs) -> Result<(), String> {
    let file = match &args.config {
        Some(path) => ConfigLayer::from_file(path).map_err(|e| e.to_string())?,
        None => ConfigLayer::default(),
    };
    let given = ConfigLayer {
        listen: args.listen,
        db: args.db,
        workers: args.workers,
        queue: args.queue,
        deadline_ms: args.deadline_ms,
        max_body_mb: args.max_body_mb,
        log_format: args.log_format,
        similarity: args.similarity,
        grippers: None,
        auth: args.auth,
        tls_cert: args.tls_cert,
        tls_key: args.tls_key,
    };
    let config = given.over(file).resolve().map_err(|e| e.to_string())?;
    init_logging(config.log_format);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("graspd-async")
        .build()
        .map_err(|e| format!("starting the runtime: {e}"))?;
    runtime.block_on(async {
        let app = Application::build(config)
            .await
            .map_err(|e| e.to_string())?;
        app.run_until_stopped()
            .await
            .map_err(|e| format!("serving: {e}"))
    })
}
