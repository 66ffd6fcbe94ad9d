//! Use case of `GET /readyz`: the service can answer planning requests when its database
//! answers a query on the migrated schema.

use std::time::Duration;

use serde::Serialize;

use super::{Service, ServiceError};

/// How long readiness waits for the database.
const PATIENCE: Duration = Duration::from_secs(2);

/// The body of a ready answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Readiness {
    /// Always `ready`.
    pub status: &'static str,
    /// When the database was created (UTC, `YYYY-MM-DD HH:MM:SS`).
    pub database_created: String,
    /// Migrations applied.
    pub migrations: i64,
}

impl Service {
    /// Queries the database; an error when it does not answer within two seconds.
    pub async fn readiness(&self) -> Result<Readiness, ServiceError> {
        let query = async {
            let created: (String,) = sqlx::query_as("SELECT created_at FROM instance WHERE id = 1")
                .fetch_one(&self.database)
                .await?;
            let migrations: (i64,) =
                sqlx::query_as("SELECT COUNT(*) FROM _sqlx_migrations WHERE success")
                    .fetch_one(&self.database)
                    .await?;
            Ok::<_, sqlx::Error>((created.0, migrations.0))
        };
        let (database_created, migrations) = tokio::time::timeout(PATIENCE, query)
            .await
            .map_err(|_| sqlx::Error::PoolTimedOut)??;
        Ok(Readiness {
            status: "ready",
            database_created,
            migrations,
        })
    }
}
