//! A grasp for an unknown object (the last two cases of the paper's Table I): the analysis,
//! then the triplet search on the whole object (simple) or on its parts and the whole
//! (complex).

use serde::{Deserialize, Serialize};

use super::{Analysis, AnalyzeOptions, Cancel, PlanError, analyze_shape, segment_analysis};
use crate::geometry::{PointCloud, Real, TriMesh};
use crate::grasp::{GraspError, GraspOptions, GraspPlan, ObjectFrame, Workspace, plan_grasp_in};

/// Which case of Table I a plan took.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Case {
    /// A stored grasp of a similar object, adapted: no segmentation, no search.
    Known,
    /// Convexity ≥ 0.85: searched on the whole object.
    UnknownSimple,
    /// Convexity < 0.85: segmented, searched on the parts and the whole.
    UnknownComplex,
}

impl Case {
    /// The name in the HTTP contract and the database.
    pub fn name(self) -> &'static str {
        match self {
            Self::Known => "known",
            Self::UnknownSimple => "unknown_simple",
            Self::UnknownComplex => "unknown_complex",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Known, Self::UnknownSimple, Self::UnknownComplex]
            .into_iter()
            .find(|c| c.name() == name)
    }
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
    /// The experience entry a known object's grasp was adapted from.
    pub recalled: Option<Recalled>,
}

/// Which stored entry a known object was recognised as.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Recalled {
    pub id: i64,
    /// Descriptor distance from the object to the entry.
    pub distance: Real,
}

/// Analyses `cloud` and searches a grasp on it (paper IV-A, IV-C).
pub fn plan(cloud: &PointCloud, options: &PlanOptions, cancel: &Cancel) -> Result<Plan, PlanError> {
    let analysis = analyze_shape(cloud, &options.analyze, cancel)?;
    search(analysis, options, cancel)
}

/// The unknown cases of Table I on an analysed object: segmentation when it is complex, then
/// the triplet search on the whole, or on its parts and the whole.
pub fn search(
    analysis: Analysis,
    options: &PlanOptions,
    cancel: &Cancel,
) -> Result<Plan, PlanError> {
    search_in(analysis, options, &Workspace::default(), cancel)
}

/// [`search`] in a scene's `workspace` (see [`plan_grasp_in`]).
pub fn search_in(
    mut analysis: Analysis,
    options: &PlanOptions,
    workspace: &Workspace,
    cancel: &Cancel,
) -> Result<Plan, PlanError> {
    cancel.check()?;
    if analysis.segmentation.is_none() {
        segment_analysis(&mut analysis, &options.analyze.segment);
    }
    let parts: Vec<&TriMesh> = analysis
        .segmentation
        .iter()
        .flat_map(|s| &s.parts)
        .map(|p| &p.mesh)
        .collect();
    // The case is the object's convexity (paper III); a complex object that no cut improved
    // is searched whole. One that was cut is searched on its parts and, beside them, on the
    // whole (not in the paper; docs/method.md, *The three cases*).
    let case = match analysis.object.convexity < options.analyze.segment.complexity_threshold {
        true => Case::UnknownComplex,
        false => Case::UnknownSimple,
    };
    let parts = match parts.len() > 1 {
        true => parts.into_iter().chain([&analysis.mesh]).collect(),
        false => vec![&analysis.mesh],
    };
    let object = ObjectFrame::with_center(&analysis.mesh, analysis.mass.center_of_mass);
    let stop = || cancel.is_cancelled();
    let mut timings = analysis.timings.clone();
    let grasp = timings.time("grasp", || {
        plan_grasp_in(&parts, &object, &options.grasp, workspace, &stop)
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
        recalled: None,
    })
}
