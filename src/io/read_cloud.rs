//! Reading a point cloud in the format its name or caller asks for, into a validated cloud.

use std::path::Path;

use crate::geometry::PointCloud;

use super::json_cloud::read_json_cloud;
use super::pcd_cloud::read_pcd_cloud;
use super::ply_cloud::read_ply_cloud;
use super::xyz_cloud::read_xyz_cloud;
use super::{CloudFormat, ReadError};

/// Reads a cloud from a request body or file contents.
///
/// Non-finite points (the NaN of organised depth-camera clouds, `null` in JSON) are dropped
/// and counted: the number of points the input held is
/// `cloud.len() + cloud.dropped_non_finite()`. What remains is a validated [`PointCloud`];
/// an input without a finite point is [`crate::geometry::CloudError::Empty`].
pub fn read_cloud(bytes: &[u8], format: CloudFormat) -> Result<PointCloud, ReadError> {
    match format {
        CloudFormat::Json => read_json_cloud(bytes),
        CloudFormat::Ply => read_ply_cloud(bytes),
        CloudFormat::Pcd => read_pcd_cloud(bytes),
        CloudFormat::Xyz => read_xyz_cloud(bytes),
    }
}

/// Reads the cloud file at `path`, in `format` or else the one its extension names
/// (`.json`, `.ply`, `.pcd`, `.xyz`, `.txt`). Errors name the file
/// (`reading cloud.ply: line 12: expected 3 numbers, found 2`).
pub fn read_cloud_file(
    path: impl AsRef<Path>,
    format: Option<CloudFormat>,
) -> Result<PointCloud, ReadError> {
    let path = path.as_ref();
    in_file(path, || {
        let format = format_of(path, format, CloudFormat::from_extension)?;
        read_cloud(&std::fs::read(path)?, format)
    })
}

/// `given`, or else the format `path`'s extension names.
pub(crate) fn format_of<F>(
    path: &Path,
    given: Option<F>,
    from_extension: impl Fn(&str) -> Option<F>,
) -> Result<F, ReadError> {
    match given {
        Some(format) => Ok(format),
        None => {
            let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("");
            from_extension(extension).ok_or_else(|| ReadError::UnknownFormat(extension.to_string()))
        }
    }
}

/// Runs `read`, naming `path` in its error.
pub(crate) fn in_file<T>(
    path: &Path,
    read: impl FnOnce() -> Result<T, ReadError>,
) -> Result<T, ReadError> {
    read().map_err(|source| ReadError::File {
        path: path.display().to_string(),
        source: Box::new(source),
    })
}
