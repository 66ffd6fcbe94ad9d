//! One handler per route; each unpacks the request, calls one use case and packs the answer.
//! [`Endpoint`] is the route table: the router is built from it and the OpenAPI test compares
//! it with `openapi.yaml` both ways.

mod analyze;
pub mod fallback;
mod grasp;
mod health;
mod metrics;
pub mod openapi;

use axum::routing::{MethodRouter, get, post};

use super::AppState;

/// Every route the service serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    Grasp,
    Analyze,
    Healthz,
    Readyz,
    Metrics,
    OpenApi,
}

impl Endpoint {
    /// All routes, in the order of the document.
    pub const ALL: [Endpoint; 6] = [
        Self::Grasp,
        Self::Analyze,
        Self::Healthz,
        Self::Readyz,
        Self::Metrics,
        Self::OpenApi,
    ];

    /// The HTTP method, upper case.
    pub fn method(self) -> &'static str {
        match self {
            Self::Grasp | Self::Analyze => "POST",
            Self::Healthz | Self::Readyz | Self::Metrics | Self::OpenApi => "GET",
        }
    }

    /// The path pattern.
    pub fn path(self) -> &'static str {
        match self {
            Self::Grasp => "/v1/grasp",
            Self::Analyze => "/v1/analyze",
            Self::Healthz => "/healthz",
            Self::Readyz => "/readyz",
            Self::Metrics => "/metrics",
            Self::OpenApi => "/openapi.yaml",
        }
    }

    /// The handler.
    pub(crate) fn handler(self) -> MethodRouter<AppState> {
        match self {
            Self::Grasp => post(grasp::grasp),
            Self::Analyze => post(analyze::analyze),
            Self::Healthz => get(health::healthz),
            Self::Readyz => get(health::readyz),
            Self::Metrics => get(metrics::metrics),
            Self::OpenApi => get(openapi::openapi),
        }
    }
}
