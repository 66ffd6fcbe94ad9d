//! The `/v1/experiences` routes: list, read, delete, report an outcome, export and import.

use axum::Json;
use axum::body::Body;
use axum::extract::{Extension, Path, Request, State};
use axum::http::{StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use crate::api::query_params::experience_page;
use crate::api::{ApiError, AppState, read_data_body};
use crate::experience::{ImportReport, Page, Reliability, StoredExperience};
use crate::geometry::Real;
use crate::trust::Principal;

/// An entry as the API shows it: what is stored, and how its outcomes weigh it.
#[derive(Debug, Clone, Serialize)]
pub struct ExperienceJson {
    #[serde(flatten)]
    pub entry: StoredExperience,
    pub reliability: ReliabilityJson,
}

/// The Beta posterior of the entry's outcomes (see `experience::Reliability`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ReliabilityJson {
    /// Posterior mean probability that the grasp holds.
    pub success_probability: Real,
    /// Lookups skip the entry.
    pub passed_over: bool,
}

impl From<StoredExperience> for ExperienceJson {
    fn from(entry: StoredExperience) -> Self {
        let r =
            Reliability::with_reporters(entry.successes, entry.failures, entry.failure_reporters);
        Self {
            entry,
            reliability: ReliabilityJson {
                success_probability: r.mean(),
                passed_over: r.passed_over(),
            },
        }
    }
}

/// `GET /v1/experiences`'s answer.
#[derive(Debug, Clone, Serialize)]
pub struct PageJson {
    pub experiences: Vec<ExperienceJson>,
    pub next_after: Option<i64>,
}

impl From<Page> for PageJson {
    fn from(page: Page) -> Self {
        Self {
            experiences: page.experiences.into_iter().map(Into::into).collect(),
            next_after: page.next_after,
        }
    }
}

/// `POST /v1/experiences/{id}/outcome`'s body.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Outcome {
    success: bool,
}

fn entry_id(text: &str) -> Result<i64, ApiError> {
    text.parse::<i64>()
        .ok()
        .filter(|&id| id > 0)
        .ok_or_else(|| {
            ApiError::parameter(
                "id",
                format!("expected a positive integer entry id, got '{text}'"),
            )
        })
}

pub async fn list(State(state): State<AppState>, uri: Uri) -> Result<Json<PageJson>, ApiError> {
    let request = experience_page(&uri)?;
    Ok(Json(state.service.experiences(&request).await?.into()))
}

pub async fn get(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<ExperienceJson>, ApiError> {
    let id = entry_id(&id)?;
    Ok(Json(state.service.experience(id).await?.into()))
}

pub async fn delete(
    State(state): State<AppState>,
    Extension(caller): Extension<Principal>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let id = entry_id(&id)?;
    state.service.delete_experience(id, &caller).await?;
    Ok(StatusCode::NO_CONTENT)
}

pub async fn outcome(
    State(state): State<AppState>,
    Extension(caller): Extension<Principal>,
    Path(id): Path<String>,
    request: Request,
) -> Result<Json<ExperienceJson>, ApiError> {
    let id = entry_id(&id)?;
    let body = read_data_body(request, &state, &["application/json"]).await?;
    let outcome: Outcome = serde_json::from_slice(&body)
        .map_err(|e| ApiError::InvalidBody(format!("expected {{\"success\": true|false}}: {e}")))?;
    Ok(Json(
        state
            .service
            .record_outcome(id, outcome.success, &caller)
            .await?
            .into(),
    ))
}

/// The whole table as NDJSON, one entry a line in id order, read a chunk at a time.
pub async fn export(State(state): State<AppState>) -> Response {
    let chunks = futures_util::stream::unfold(Some(None), move |after| {
        let service = state.service.clone();
        async move {
            let after = after?;
            match service.export_chunk(after).await {
                Ok((text, _)) if text.is_empty() => None,
                Ok((text, next)) => Some((Ok(text), next.map(Some))),
                Err(error) => {
                    tracing::warn!(%error, "export stopped");
                    Some((Err(std::io::Error::other(error.to_string())), None))
                }
            }
        }
    });
    (
        [(header::CONTENT_TYPE, "application/x-ndjson")],
        Body::from_stream(chunks),
    )
        .into_response()
}

pub async fn import(
    State(state): State<AppState>,
    Extension(caller): Extension<Principal>,
    request: Request,
) -> Result<Json<ImportReport>, ApiError> {
    let ndjson = [
        "application/x-ndjson",
        "application/jsonl",
        "application/json",
    ];
    let body = read_data_body(request, &state, &ndjson).await?;
    Ok(Json(
        state.service.import_experiences(&body, &caller).await?,
    ))
}
