//! The HTTP API (`openapi.yaml`; docs/api.md): routes, request extractors, the one error type.
//! Handlers only unpack the request, call a use case of [`crate::service`] and pack the answer.

mod analyze_response;
mod authenticate;
mod cloud_body;
mod error;
mod extras;
mod grasp_response;
mod mesh_json;
mod part_measures;
pub(crate) mod query_params;
mod request_metrics;
mod routes;
mod state;

use axum::Router;
use axum::extract::{DefaultBodyLimit, MatchedPath, Request};
use axum::middleware;
use tower_http::trace::{DefaultOnResponse, TraceLayer};
use tracing::Level;

pub use analyze_response::AnalyzeResponse;
pub use cloud_body::{PlanningQuery, PlanningRequest, read_data_body};
pub use error::ApiError;
pub use extras::Extras;
pub use grasp_response::GraspResponse;
pub use mesh_json::MeshJson;
pub use part_measures::PartMeasures;
pub use query_params::{AnalyzeQuery, GraspQuery, MAX_SAMPLES};
pub use routes::Endpoint;
pub use routes::openapi::OPENAPI_YAML;
pub use state::AppState;

/// The router of every route, each behind the check of its key, with request metrics and a
/// tracing span per request.
pub fn router(state: AppState) -> Router {
    let trace = TraceLayer::new_for_http()
        .on_response(DefaultOnResponse::new().level(Level::INFO))
        .make_span_with(|request: &Request| {
        let route = request.extensions().get::<MatchedPath>().map(MatchedPath::as_str);
        tracing::info_span!("request", method = %request.method(), path = request.uri().path(), route)
    });
    Endpoint::ALL
        .into_iter()
        .fold(Router::new(), |router, endpoint| {
            let handler = endpoint.handler().layer(middleware::from_fn_with_state(
                (state.clone(), endpoint),
                authenticate::authenticate,
            ));
            router.route(endpoint.path(), handler)
        })
        .fallback(routes::fallback::not_found)
        .method_not_allowed_fallback(routes::fallback::method_not_allowed)
        // The planning routes read their bodies themselves (see `cloud_body`); this keeps any
        // built-in body extractor to the same limit.
        .layer(DefaultBodyLimit::max(state.max_body_bytes))
        .layer(middleware::from_fn_with_state(
            state.clone(),
            request_metrics::record_request,
        ))
        .layer(trace)
        .with_state(state)
}
