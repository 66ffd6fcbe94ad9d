//! The first step of every planning job: the request's bytes as a cloud.

use crate::geometry::{DISCARDED_NORMALS, PointCloud};
use crate::io::{CloudFormat, read_cloud};

use super::ServiceError;

/// Parses a request body as a cloud, on the worker, and frees the bytes before planning.
pub fn read_body(body: bytes::Bytes, format: CloudFormat) -> Result<PointCloud, ServiceError> {
    let cloud = tracing::info_span!("read_cloud", format = %format, bytes = body.len())
        .in_scope(|| read_cloud(&body, format))?;
    drop(body);
    if cloud.discarded_normals() {
        tracing::warn!("{DISCARDED_NORMALS}");
    }
    Ok(cloud)
}
