//! A grasp for an unknown object (the last two cases of the paper's Table I): the analysis,
//! then the triplet search on the whole object (simple) or on its parts (complex).

use serde::Serialize;

use super::{Analysis, AnalyzeOptions, Cancel, PlanError, analyze};
use crate::geometry::{PointCloud, TriMesh};
use crate::grasp::{GraspError, GraspOptions, GraspPlan, ObjectFrame, plan_grasp};

/// Which case of Table I a plan took.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Case {
    /// Convexity ≥ 0.85: searched on the whole object.
    UnknownSimple,
    /// Convexity < 0.85: segmented, searched on the parts.
    UnknownComplex,
}

/// Parameters of a plan; every default is the paper's.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlanOptions {
    pub analyze: AnalyzeOptions,
    pub grasp: GraspOptions,
}

/// The analysis and the grasp found on it.
#[derive(Debug, Clone)]
pub struct Plan {
    pub case: Case,
    pub analysis: Analysis,
    pub grasp: GraspPlan,
}

/// Analyses `cloud` and searches a grasp on it (paper IV-A, IV-C).
pub fn plan(cloud: &PointCloud, options: &PlanOptions, cancel: &Cancel) -> Result<Plan, PlanError> {
    let mut analysis = analyze(cloud, &options.analyze, cancel)?;
    let parts: Vec<&TriMesh> = analysis
        .segmentation
        .parts
        .iter()
        .map(|p| &p.mesh)
        .collect();
    // The case is the object's convexity (paper III); a complex object that no cut improved
    // is searched whole.
    let case = match analysis.object.convexity < options.analyze.segment.complexity_threshold {
        true => Case::UnknownComplex,
        false => Case::UnknownSimple,
    };
    let parts = if parts.len() > 1 {
        parts
    } else {
        vec![&analysis.mesh]
    };
    let object = ObjectFrame::with_center(&analysis.mesh, analysis.mass.center_of_mass);
    let stop = || cancel.is_cancelled();
    let mut timings = analysis.timings.clone();
    let grasp = timings.time("grasp", || {
        plan_grasp(&parts, &object, &options.grasp, &stop)
    });
    let grasp = grasp.map_err(|e| match e {
        GraspError::Cancelled { .. } => PlanError::Cancelled,
        other => PlanError::Grasp(other),
    })?;
    analysis.timings = timings;
    Ok(Plan {
        case,
        analysis,
        grasp,
    })
}
