//! What every handler can reach.

use crate::service::Service;

/// The router's state: the use cases and the body limit.
#[derive(Debug, Clone)]
pub struct AppState {
    pub service: Service,
    /// Largest request body accepted, bytes.
    pub max_body_bytes: usize,
}
