//! The query string of the planning routes: a validated request or a 422, never a panic.
#![no_main]

use axum::http::Request;
use graspd::api::{AnalyzeQuery, GraspQuery, PlanningQuery};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(query) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(request) = Request::builder()
        .uri(format!("/v1/grasp?{query}"))
        .header("x-robot-id", query)
        .body(())
    else {
        return;
    };
    let (parts, ()) = request.into_parts();
    let _ = GraspQuery::from_parts(&parts);
    let _ = AnalyzeQuery::from_parts(&parts);
});
