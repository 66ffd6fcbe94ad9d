//! Building and running the server: settings, database, worker pool, router, listener.
//!
//! Tests start it for real: `Application::build(config)` with `listen` on port 0 and a
//! temporary database, then `address()` and `run_until(shutdown)` on a spawned task.

mod config;
mod database;
mod shutdown_signal;
mod tls_files;

use std::future::Future;
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use axum_server::tls_rustls::RustlsConfig;
use tokio::net::TcpListener;

use crate::api::{AppState, router};
use crate::experience::{Database, ExperienceStore, StoreError};
use crate::planner::RecallOptions;
use crate::service::{PoolConfig, Service, WorkerPool};
use crate::telemetry::Metrics;
use crate::trust::{Gatekeeper, KeyRing, TrustError, trust_store};

pub use config::{ConfigError, ConfigLayer, DEFAULT_DEADLINE_MS, DEFAULT_MAX_BODY_MB, ServeConfig};
pub use database::{DatabaseLocation, PostgresError, open_database, open_postgres};
pub use shutdown_signal::shutdown_signal;
pub use tls_files::TlsFiles;

/// How long shutdown waits for cancelled planning jobs to stop after the last response.
const DRAIN_PATIENCE: Duration = Duration::from_secs(10);

/// Why the server did not start.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    #[error("opening database {path}: {source}")]
    Database { path: String, source: sqlx::Error },
    #[error("opening database {path}: {source}")]
    Postgres { path: String, source: PostgresError },
    #[error("reading the experience table of {path}: {source}")]
    Experience { path: String, source: StoreError },
    #[error("reading the keys of {path}: {source}")]
    Keys { path: String, source: TrustError },
    #[error(
        "auth is on and {path} holds no usable key: make one with \
         `graspd keys create --scopes admin --db {path}` (or serve with --auth off on a trusted network)"
    )]
    NoKey { path: String },
    #[error("reading the TLS certificate {cert} and key {key}: {source}")]
    Tls {
        cert: String,
        key: String,
        source: std::io::Error,
    },
    #[error("listening on {address}: {source}")]
    Listen {
        address: SocketAddr,
        source: std::io::Error,
    },
}

/// A server bound to its address, not yet serving.
#[derive(Debug)]
pub struct Application {
    listener: TcpListener,
    address: SocketAddr,
    state: AppState,
    /// `Some`: HTTPS.
    tls: Option<RustlsConfig>,
}

impl Application {
    /// Opens and migrates the database, builds the pool and the router, and binds the listener.
    pub async fn build(config: ServeConfig) -> Result<Self, StartError> {
        let location = DatabaseLocation::of(&config.database);
        let path = location.shown();
        let (database, experience) = match &location {
            DatabaseLocation::Sqlite(file) => {
                let pool = open_database(file)
                    .await
                    .map_err(|source| StartError::Database {
                        path: path.clone(),
                        source,
                    })?;
                let store = ExperienceStore::open(pool.clone()).await;
                (Database::Sqlite(pool), store)
            }
            DatabaseLocation::Postgres(url) => {
                let pool = open_postgres(url)
                    .await
                    .map_err(|source| StartError::Postgres {
                        path: path.clone(),
                        source,
                    })?;
                let store = ExperienceStore::open_postgres(pool.clone()).await;
                (Database::Postgres(pool), store)
            }
        };
        let tls = match &config.tls {
            Some(files) => Some(files.load().await.map_err(|source| StartError::Tls {
                cert: files.cert.display().to_string(),
                key: files.key.display().to_string(),
                source,
            })?),
            None => None,
        };
        let experience = experience.map_err(|source| StartError::Experience {
            path: path.clone(),
            source,
        })?;
        let metrics = Metrics::new();
        let pool_config = PoolConfig {
            workers: config.workers,
            queue: config.queue,
            deadline: config.deadline,
        };
        let pool = WorkerPool::new(pool_config, metrics.clone());
        let recall = RecallOptions {
            max_distance: config.similarity,
            ..RecallOptions::default()
        };
        let trust = trust_store(&database);
        let gatekeeper = match config.auth.required(config.listen) {
            true => {
                let ring =
                    KeyRing::load(trust.clone())
                        .await
                        .map_err(|source| StartError::Keys {
                            path: path.clone(),
                            source,
                        })?;
                if !ring.has_active_key() {
                    return Err(StartError::NoKey { path });
                }
                Gatekeeper::on(Arc::new(ring))
            }
            false => Gatekeeper::off(),
        };
        let service = Service::new(pool, database, experience, recall, metrics, trust)
            .with_grippers(config.grippers.clone());
        let listener =
            TcpListener::bind(config.listen)
                .await
                .map_err(|source| StartError::Listen {
                    address: config.listen,
                    source,
                })?;
        let address = listener.local_addr().map_err(|source| StartError::Listen {
            address: config.listen,
            source,
        })?;
        let state = AppState {
            service,
            gatekeeper,
            max_body_bytes: config.max_body_bytes,
        };
        Ok(Self {
            listener,
            address,
            state,
            tls,
        })
    }

    /// The address the server listens on (the real port when `listen` asked for port 0).
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Serves until SIGINT or SIGTERM, then finishes the requests in flight.
    pub async fn run_until_stopped(self) -> std::io::Result<()> {
        self.run_until(shutdown_signal()).await
    }

    /// Serves until `shutdown` resolves, then stops accepting connections, lets the requests
    /// in flight finish, waits for cancelled jobs to stop and closes the database.
    pub async fn run_until(
        self,
        shutdown: impl Future<Output = ()> + Send + 'static,
    ) -> std::io::Result<()> {
        let Self {
            listener,
            address,
            state,
            tls,
        } = self;
        let config = state.service.pool().config();
        tracing::info!(
            %address,
            workers = config.workers,
            queue = config.queue,
            deadline_ms = config.deadline.as_millis() as u64,
            max_body_bytes = state.max_body_bytes,
            database = state.service.database_kind(),
            auth = state.gatekeeper.is_on(),
            tls = tls.is_some(),
            "graspd listening"
        );
        let app = router(state.clone());
        match tls {
            None => {
                axum::serve(listener, app)
                    .with_graceful_shutdown(shutdown)
                    .await?
            }
            Some(tls) => {
                // The same graceful stop as axum::serve's: no new connections, the requests
                // in flight finish.
                let handle = axum_server::Handle::<SocketAddr>::new();
                let stopper = handle.clone();
                tokio::spawn(async move {
                    shutdown.await;
                    stopper.graceful_shutdown(None);
                });
                axum_server::from_tcp_rustls(listener.into_std()?, tls)?
                    .handle(handle)
                    .serve(app.into_make_service())
                    .await?
            }
        }
        if !state.service.pool().drain(DRAIN_PATIENCE).await {
            tracing::warn!(
                "planning jobs still running after {} s; exiting anyway",
                DRAIN_PATIENCE.as_secs()
            );
        }
        state.service.close().await;
        tracing::info!("graspd stopped");
        Ok(())
    }
}
