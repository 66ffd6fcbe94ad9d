//! Use cases of the `/v1/experiences` routes: reading, deleting and exporting entries,
//! recording the outcomes robots report, and importing another site's export.

use crate::experience::{ImportReport, Page, StoredExperience};

use super::{Service, ServiceError};

/// Most entries one page may ask for.
pub const MAX_PAGE: usize = 1000;

/// What `GET /v1/experiences` asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExperiencePage {
    /// Entries per page, 1..=[`MAX_PAGE`]. Default 100.
    pub limit: usize,
    /// Only entries with a larger id (the previous page's `next_after`).
    pub after: Option<i64>,
    /// Only the entries this robot stored.
    pub robot_id: Option<String>,
}

impl Default for ExperiencePage {
    fn default() -> Self {
        Self {
            limit: 100,
            after: None,
            robot_id: None,
        }
    }
}

/// A line of an import that is not an entry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct ImportError {
    pub line: usize,
    pub message: String,
}

/// Entries exported per read of the table.
const EXPORT_CHUNK: usize = 500;

impl Service {
    pub async fn experiences(&self, request: &ExperiencePage) -> Result<Page, ServiceError> {
        Ok(self
            .experience
            .page(request.after, request.limit, request.robot_id.as_deref())
            .await?)
    }

    pub async fn experience(&self, id: i64) -> Result<StoredExperience, ServiceError> {
        self.experience
            .get(id)
            .await?
            .ok_or(ServiceError::ExperienceNotFound(id))
    }

    pub async fn delete_experience(&self, id: i64) -> Result<(), ServiceError> {
        match self.experience.delete(id).await? {
            true => Ok(()),
            false => Err(ServiceError::ExperienceNotFound(id)),
        }
    }

    /// Counts a robot's report on entry `id`'s grasp; the entry as it is now.
    pub async fn record_outcome(
        &self,
        id: i64,
        success: bool,
    ) -> Result<StoredExperience, ServiceError> {
        self.experience
            .record_outcome(id, success)
            .await?
            .ok_or(ServiceError::ExperienceNotFound(id))
    }

    /// The next chunk of the export after entry `after`, as NDJSON lines; empty at the end.
    pub async fn export_chunk(
        &self,
        after: Option<i64>,
    ) -> Result<(String, Option<i64>), ServiceError> {
        let page = self.experience.page(after, EXPORT_CHUNK, None).await?;
        let mut text = String::new();
        for e in &page.experiences {
            text.push_str(&serde_json::to_string(e).expect("an entry serialises"));
            text.push('\n');
        }
        Ok((text, page.next_after))
    }

    /// Stores every entry of an NDJSON export that is not here yet, all or nothing. Ids,
    /// when given, are the other site's and are not kept; a given `content_hash` must match
    /// the content.
    pub async fn import_experiences(&self, body: &[u8]) -> Result<ImportReport, ServiceError> {
        let text = std::str::from_utf8(body).map_err(|e| ImportError {
            line: 1 + body[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count(),
            message: "not UTF-8".into(),
        })?;
        let mut entries = Vec::new();
        for (i, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let located = |message: String| ImportError {
                line: i + 1,
                message,
            };
            let entry: ImportedEntry =
                serde_json::from_str(line).map_err(|e| located(e.to_string()))?;
            let stored = entry.into_stored();
            stored
                .experience
                .validate()
                .map_err(|e| located(e.to_string()))?;
            let hash = stored.experience.content_hash();
            if !stored.content_hash.is_empty() && stored.content_hash != hash {
                return Err(located(format!(
                    "content_hash {} does not match the content ({hash})",
                    stored.content_hash
                ))
                .into());
            }
            entries.push(StoredExperience {
                content_hash: hash,
                ..stored
            });
        }
        Ok(self.experience.import(entries).await?)
    }
}

/// An export line: an entry, with the table's fields optional (the other site's `id` and
/// `reliability` are ignored, as any unknown field).
#[derive(serde::Deserialize)]
struct ImportedEntry {
    #[serde(default)]
    content_hash: String,
    #[serde(default)]
    robot_id: Option<String>,
    #[serde(default)]
    created_at: Option<String>,
    #[serde(default)]
    successes: u32,
    #[serde(default)]
    failures: u32,
    #[serde(flatten)]
    experience: crate::experience::Experience,
}

impl ImportedEntry {
    fn into_stored(self) -> StoredExperience {
        StoredExperience {
            id: 0,
            content_hash: self.content_hash,
            robot_id: self.robot_id,
            created_at: self.created_at.unwrap_or_default(),
            successes: self.successes,
            failures: self.failures,
            experience: self.experience,
        }
    }
}
