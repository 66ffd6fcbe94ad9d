//! The object analysis of `POST /v1/analyze` from the pipeline pieces on main today: random
//! reduction, reconstruction, mass properties and the hull.
//!
//! INTERIM: this file goes when `planner::analyze` lands on main; the service then calls the
//! planner and serialises its `Analysis` instead. It is kept to the contract's fields so that
//! the HTTP layer, its tests and `openapi.yaml` do not change at the swap.

use std::collections::BTreeMap;
use std::time::Instant;

use rand::SeedableRng;
use rand::seq::index::sample;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::cancel_flag::CancelFlag;
use crate::geometry::{MassProperties, PointCloud, Real, TriMesh};
use crate::reconstruct::{ReconstructError, ReconstructOptions, reconstruct};

/// Clouds over this many points are randomly reduced to it first (paper VI, SPEC step 2).
const MAX_POINTS: usize = 10_000;

/// What the analysis may be asked for.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AnalyzeOptions {
    /// Seed of the random reduction. Default 0.
    pub seed: u64,
    /// Return the mesh (`mesh`, and `part_of_face`: all faces in part 0 until segmentation lands).
    pub include_mesh: bool,
    pub include_parts: bool,
}

/// Why no analysis was made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Reconstruct(#[from] ReconstructError),
    #[error("the mesh encloses no volume")]
    NoVolume,
    #[error("analysis cancelled")]
    Cancelled,
}

/// The `object` of the HTTP contract, with the stage timings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    pub volume: Real,
    pub center_of_mass: [Real; 3],
    pub principal_axes: [[Real; 3]; 3],
    pub surface_area: Real,
    pub hull_volume: Real,
    pub convexity: Real,
    pub mesh_confidence: Real,
    pub parts: usize,
    pub points_in: usize,
    pub points_used: usize,
    pub timings_ms: BTreeMap<&'static str, Real>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part_of_face: Option<Vec<u32>>,
}

/// A mesh as JSON arrays.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshJson {
    pub vertices: Vec<[Real; 3]>,
    pub faces: Vec<[u32; 3]>,
}

/// Analyses `cloud`, checking `cancel` between stages.
pub fn analyze(cloud: &PointCloud, options: &AnalyzeOptions, cancel: &CancelFlag) -> Result<Analysis, AnalysisError> {
    let started = Instant::now();
    let mut timings = BTreeMap::new();
    let check = || if cancel.is_cancelled() { Err(AnalysisError::Cancelled) } else { Ok(()) };
    let points_in = cloud.len() + cloud.dropped_non_finite();

    let stage = Instant::now();
    let reduced;
    let cloud = if cloud.len() > MAX_POINTS {
        let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
        let mut indices = sample(&mut rng, cloud.len(), MAX_POINTS).into_vec();
        indices.sort_unstable();
        reduced = cloud.select(&indices);
        &reduced
    } else {
        cloud
    };
    timings.insert("reduce", ms(stage));
    check()?;

    let stage = Instant::now();
    let reconstruction = tracing::info_span!("reconstruct", points = cloud.len())
        .in_scope(|| reconstruct(cloud, &ReconstructOptions::default()))?;
    timings.insert("mesh", ms(stage));
    check()?;

    let stage = Instant::now();
    let mesh = &reconstruction.mesh;
    let mass = MassProperties::of(mesh).ok_or(AnalysisError::NoVolume)?;
    let hull_volume = hull(mesh).as_ref().and_then(MassProperties::of).map_or(mass.volume, |h| h.volume);
    timings.insert("mass_properties", ms(stage));
    timings.insert("total", ms(started));

    let axes = mass.principal_axes.map(|a| [a.x, a.y, a.z]);
    let c = mass.center_of_mass;
    Ok(Analysis {
        volume: mass.volume,
        center_of_mass: [c.x, c.y, c.z],
        principal_axes: axes,
        surface_area: mesh.surface_area(),
        hull_volume,
        convexity: (mass.volume / hull_volume).clamp(0.0, 1.0),
        mesh_confidence: reconstruction.confidence,
        parts: 1,
        points_in,
        points_used: cloud.len(),
        timings_ms: timings,
        mesh: options.include_mesh.then(|| MeshJson {
            vertices: mesh.vertices.iter().map(|v| [v.x, v.y, v.z]).collect(),
            faces: mesh.faces.clone(),
        }),
        part_of_face: options.include_parts.then(|| vec![0; mesh.faces.len()]),
    })
}

/// The convex hull of the mesh's vertices (Quickhull, parry).
fn hull(mesh: &TriMesh) -> Option<TriMesh> {
    use parry3d_f64::math::Vector3;
    let points: Vec<Vector3> = mesh.vertices.iter().map(|v| Vector3::new(v.x, v.y, v.z)).collect();
    let (vertices, faces) = parry3d_f64::transformation::try_convex_hull(&points).ok()?;
    let vertices = vertices.iter().map(|v| crate::geometry::Point::new(v.x, v.y, v.z)).collect();
    Some(TriMesh::new(vertices, faces))
}

fn ms(since: Instant) -> Real {
    since.elapsed().as_secs_f64() * 1e3
}
