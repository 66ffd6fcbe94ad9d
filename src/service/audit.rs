//! The audit trail: recording an event (logged, then kept) and reading it page by page.

use crate::trust::{AuditEvent, AuditPage};

use super::{Service, ServiceError};

/// Most events one page may ask for.
pub const MAX_AUDIT_PAGE: usize = 1000;

impl Service {
    /// Logs and keeps `event`. The change it describes has been made already: a failing
    /// audit table is reported (500), and the log line stands.
    pub async fn audit(&self, event: AuditEvent) -> Result<(), ServiceError> {
        Ok(self.trust.record(event).await?)
    }

    /// Up to `limit` events after `after`, oldest first.
    pub async fn audit_page(
        &self,
        after: Option<i64>,
        limit: usize,
    ) -> Result<AuditPage, ServiceError> {
        Ok(self.trust.audit_page(after, limit).await?)
    }
}
