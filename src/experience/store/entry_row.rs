//! An entry read from a row of either database: the same columns hold the same text and
//! numbers in SQLite and in PostgreSQL (`migrations/`, `migrations/postgres/`), so one
//! reading serves both.

use sqlx::Row;
use sqlx::postgres::PgRow;
use sqlx::sqlite::SqliteRow;

use super::StoreError;
use crate::experience::{Experience, StoredExperience};
use crate::geometry::Real;
use crate::planner::Case;

/// `SELECT` of every column of an entry, for the queries of both stores to complete.
macro_rules! select_entries {
    ($rest:literal) => {
        concat!(
            "SELECT id, content_hash, descriptor, volume, center_of_mass, principal_axes, ",
            "contacts, quality, mu, planned_as, robot_id, created_at, successes, failures, ",
            "failure_reporters, gripper ",
            "FROM experience ",
            $rest
        )
    };
}
pub(super) use select_entries;

/// The column types an entry is made of, as each database's row gives them.
pub(super) trait EntryRow {
    fn integer(&self, column: &str) -> Result<i64, sqlx::Error>;
    fn real(&self, column: &str) -> Result<Real, sqlx::Error>;
    fn text(&self, column: &str) -> Result<String, sqlx::Error>;
    fn optional_text(&self, column: &str) -> Result<Option<String>, sqlx::Error>;
    fn bytes(&self, column: &str) -> Result<Vec<u8>, sqlx::Error>;
}

macro_rules! entry_row {
    ($row:ty) => {
        impl EntryRow for $row {
            fn integer(&self, column: &str) -> Result<i64, sqlx::Error> {
                self.try_get(column)
            }
            fn real(&self, column: &str) -> Result<Real, sqlx::Error> {
                self.try_get(column)
            }
            fn text(&self, column: &str) -> Result<String, sqlx::Error> {
                self.try_get(column)
            }
            fn optional_text(&self, column: &str) -> Result<Option<String>, sqlx::Error> {
                self.try_get(column)
            }
            fn bytes(&self, column: &str) -> Result<Vec<u8>, sqlx::Error> {
                self.try_get(column)
            }
        }
    };
}
entry_row!(SqliteRow);
entry_row!(PgRow);

/// The descriptor as stored: little-endian f64s.
pub(super) fn descriptor_blob(values: &[Real]) -> Vec<u8> {
    values.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// A value as the JSON text of its column.
pub(super) fn json_text<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string(value).expect("plain numbers serialise")
}

fn json<T: serde::de::DeserializeOwned>(
    row: &impl EntryRow,
    id: i64,
    column: &str,
) -> Result<T, StoreError> {
    let text = row.text(column)?;
    serde_json::from_str(&text).map_err(|e| StoreError::Corrupt {
        id,
        message: format!("{column}: {e}"),
    })
}

fn count(row: &impl EntryRow, id: i64, column: &str) -> Result<u32, StoreError> {
    let value = row.integer(column)?;
    u32::try_from(value).map_err(|_| StoreError::Corrupt {
        id,
        message: format!("{column} {value}"),
    })
}

/// The entry a row of [`select_entries`] holds.
pub(super) fn from_row(row: &impl EntryRow) -> Result<StoredExperience, StoreError> {
    let id = row.integer("id")?;
    let descriptor = row
        .bytes("descriptor")?
        .chunks_exact(8)
        .map(|b| Real::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect();
    let planned_as = row.text("planned_as")?;
    let planned_as = Case::from_name(&planned_as).ok_or_else(|| StoreError::Corrupt {
        id,
        message: format!("planned_as '{planned_as}'"),
    })?;
    Ok(StoredExperience {
        id,
        content_hash: row.text("content_hash")?,
        robot_id: row.optional_text("robot_id")?,
        created_at: row.text("created_at")?,
        successes: count(row, id, "successes")?,
        failures: count(row, id, "failures")?,
        failure_reporters: count(row, id, "failure_reporters")?,
        experience: Experience {
            descriptor,
            volume: row.real("volume")?,
            center_of_mass: json(row, id, "center_of_mass")?,
            principal_axes: json(row, id, "principal_axes")?,
            contacts: json(row, id, "contacts")?,
            quality: row.real("quality")?,
            mu: row.real("mu")?,
            planned_as,
            gripper: row.text("gripper")?,
        },
    })
}
