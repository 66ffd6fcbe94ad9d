//! One handler per route; each unpacks the request, calls one use case and packs the answer.
//! [`Endpoint`] is the route table: the router is built from it and the OpenAPI test compares
//! it with `openapi.yaml` both ways.

mod analyze;
mod audit;
mod experiences;
pub mod fallback;
mod grasp;
mod health;
mod metrics;
pub mod openapi;
mod viewer;

use axum::http::Uri;
use axum::routing::{MethodRouter, delete, get, post};

use super::AppState;
use super::query_params::grasp_learns;
use crate::trust::Scope;

/// Every route the service serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    Grasp,
    Analyze,
    Experiences,
    ExperienceGet,
    ExperienceDelete,
    ExperienceOutcome,
    ExperiencesExport,
    ExperiencesImport,
    Healthz,
    Readyz,
    Metrics,
    OpenApi,
    Viewer,
    ViewerAsset,
    Audit,
}

impl Endpoint {
    /// All routes, in the order of the document.
    pub const ALL: [Endpoint; 15] = [
        Self::Grasp,
        Self::Analyze,
        Self::Experiences,
        Self::ExperienceGet,
        Self::ExperienceDelete,
        Self::ExperienceOutcome,
        Self::ExperiencesExport,
        Self::ExperiencesImport,
        Self::Healthz,
        Self::Readyz,
        Self::Metrics,
        Self::OpenApi,
        Self::Viewer,
        Self::ViewerAsset,
        Self::Audit,
    ];

    /// The HTTP method, upper case.
    pub fn method(self) -> &'static str {
        match self {
            Self::Grasp | Self::Analyze | Self::ExperienceOutcome | Self::ExperiencesImport => {
                "POST"
            }
            Self::ExperienceDelete => "DELETE",
            Self::Experiences
            | Self::ExperienceGet
            | Self::ExperiencesExport
            | Self::Healthz
            | Self::Readyz
            | Self::Metrics
            | Self::OpenApi
            | Self::Viewer
            | Self::ViewerAsset
            | Self::Audit => "GET",
        }
    }

    /// The path pattern.
    pub fn path(self) -> &'static str {
        match self {
            Self::Grasp => "/v1/grasp",
            Self::Analyze => "/v1/analyze",
            Self::Experiences => "/v1/experiences",
            Self::ExperienceGet | Self::ExperienceDelete => "/v1/experiences/{id}",
            Self::ExperienceOutcome => "/v1/experiences/{id}/outcome",
            Self::ExperiencesExport => "/v1/experiences/export",
            Self::ExperiencesImport => "/v1/experiences/import",
            Self::Healthz => "/healthz",
            Self::Readyz => "/readyz",
            Self::Metrics => "/metrics",
            Self::OpenApi => "/openapi.yaml",
            Self::Viewer => "/viewer",
            Self::ViewerAsset => "/viewer/assets/{name}",
            Self::Audit => "/v1/audit",
        }
    }

    /// The scope a request to this route needs (docs/method.md, "Trust"); `None`: open to
    /// all. `POST /v1/grasp` needs `learn` unless its query says `learn=false`.
    pub fn scope(self, uri: &Uri) -> Option<Scope> {
        match self {
            Self::Grasp if grasp_learns(uri) => Some(Scope::Learn),
            Self::Grasp | Self::Analyze => Some(Scope::Plan),
            Self::ExperienceOutcome => Some(Scope::Report),
            Self::Experiences | Self::ExperienceGet | Self::ExperiencesExport | Self::Metrics => {
                Some(Scope::Read)
            }
            Self::ExperienceDelete | Self::ExperiencesImport | Self::Audit => Some(Scope::Admin),
            Self::Healthz | Self::Readyz | Self::OpenApi | Self::Viewer | Self::ViewerAsset => None,
        }
    }

    /// The handler.
    pub(crate) fn handler(self) -> MethodRouter<AppState> {
        match self {
            Self::Grasp => post(grasp::grasp),
            Self::Analyze => post(analyze::analyze),
            Self::Experiences => get(experiences::list),
            Self::ExperienceGet => get(experiences::get),
            Self::ExperienceDelete => delete(experiences::delete),
            Self::ExperienceOutcome => post(experiences::outcome),
            Self::ExperiencesExport => get(experiences::export),
            Self::ExperiencesImport => post(experiences::import),
            Self::Healthz => get(health::healthz),
            Self::Readyz => get(health::readyz),
            Self::Metrics => get(metrics::metrics),
            Self::OpenApi => get(openapi::openapi),
            Self::Viewer => get(viewer::page),
            Self::ViewerAsset => get(viewer::asset),
            Self::Audit => get(audit::audit),
        }
    }
}
