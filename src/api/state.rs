//! What every handler can reach.

use crate::service::Service;
use crate::trust::Gatekeeper;

/// The router's state: the use cases, the check of every request, and the body limit.
#[derive(Debug, Clone)]
pub struct AppState {
    pub service: Service,
    pub gatekeeper: Gatekeeper,
    /// Largest request body accepted, bytes.
    pub max_body_bytes: usize,
}
