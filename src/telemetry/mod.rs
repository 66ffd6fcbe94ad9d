//! Logs and metrics of the service: `tracing` output (human or JSON lines) and the Prometheus
//! series of `GET /metrics`.

mod logging;
mod metrics;

pub use logging::{LogFormat, init_logging};
pub use metrics::{GaugeGuard, Metrics, Rejection};
