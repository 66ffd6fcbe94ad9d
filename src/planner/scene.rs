//! The scene pipeline: views → scene (support plane, clusters, target) → completion of the
//! unseen side → the object analysis on the completed cloud → the grasp, in the scene's
//! workspace (`docs/method.md`, section "Scenes: support plane, clusters and table-safe
//! grasps"). A cloud that is no scene goes through the analysis exactly as before.

use serde::Serialize;

use super::{Analysis, AnalyzeOptions, Cancel, Plan, PlanError, PlanOptions, analyze_shape};
use super::{RecallOptions, plan_with_experience, search_in, segment_analysis};
use crate::completion::{
    self, Completion, CompletionError, CompletionKind, CompletionOptions, ObservedView,
};
use crate::experience::ExperienceIndex;
use crate::geometry::{Point, PointCloud, Real, View};
use crate::grasp::{Grasp, Workspace, WorkspaceOptions};
use crate::reconstruct::ReconstructError;
use crate::scene::{Scene, SceneInput, SceneOptions, segment_scene};

/// The `scene` of an answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneReport {
    /// `[a, b, c, d]`, unit normal toward the object.
    pub support_plane: [Real; 4],
    /// Whether the request gave the plane.
    pub plane_given: bool,
    /// Returns within the plane's band.
    pub points_on_plane: usize,
    /// The plane's measured noise (deviation of its points' residuals), metres.
    pub noise: Real,
    /// Clusters above the plane, largest first.
    pub clusters: Vec<ClusterReport>,
    /// Index of the object grasped in `clusters`.
    pub target_cluster: usize,
    /// Whether every view came with its sensor origin.
    pub viewpoints_known: bool,
    /// What the answer rests on that the camera did not see.
    pub warnings: Vec<String>,
}

/// One cluster of a [`SceneReport`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClusterReport {
    pub points: usize,
    pub center: [Real; 3],
    /// Axis-aligned size, metres.
    pub extent: [Real; 3],
}

/// An analysis that may come from a scene.
#[derive(Debug)]
pub struct SceneAnalysis {
    pub analysis: Analysis,
    /// `None` for a whole object.
    pub scene: Option<SceneReport>,
    /// Where the hand may go (free for a whole object).
    pub workspace: Workspace,
}

/// A plan that may come from a scene.
#[derive(Debug)]
pub struct ScenePlan {
    pub plan: Plan,
    pub scene: Option<SceneReport>,
    /// Per contact (thumb first): whether it lies on observed surface; `None` for a whole
    /// object.
    pub observed: Option<Vec<bool>>,
}

/// Analyses the object of `input`: the scene's target when it is a scene, else the views'
/// points as one whole object (a single view exactly as [`analyze_shape`] does).
pub fn analyze_views(
    input: &SceneInput,
    options: &AnalyzeOptions,
    scene_options: &SceneOptions,
    cancel: &Cancel,
) -> Result<SceneAnalysis, PlanError> {
    let mut timings = super::Timings::default();
    let scene = timings.time("scene", || segment_scene(input, scene_options))?;
    let Some(scene) = scene else {
        let cloud = merged(input.views);
        let analysis = analyze_shape(&cloud, options, cancel)?;
        return Ok(SceneAnalysis {
            analysis,
            scene: None,
            workspace: Workspace::default(),
        });
    };
    analyze_scene(&scene, input.views, options, timings, cancel)
}

/// The analysis of `scene`'s target, completed, with the scene's report and workspace;
/// `timings` holds the stages so far.
fn analyze_scene(
    scene: &Scene,
    views: &[View],
    options: &AnalyzeOptions,
    mut timings: super::Timings,
    cancel: &Cancel,
) -> Result<SceneAnalysis, PlanError> {
    cancel.check()?;
    let measured = scene.object_points();
    let too_few = |_| PlanError::TooFewPoints {
        found: measured.len(),
        needed: options.min_points,
    };
    let defaults = CompletionOptions::default();
    let completed = timings.time("complete", || complete(scene, views, &defaults));
    let mut completed = completed.map_err(too_few)?;
    let analysed = analyze_shape(
        &completed.cloud,
        &options.for_completion(&completed),
        cancel,
    );
    let (mut analysis, whole_shadow) = match analysed {
        // The mesh of a shadow volume cut at its back plane can leave out too many of its
        // completed points (docs/method.md, "Shadow volume"): then the whole shadow, down
        // to the table.
        Err(PlanError::Mesh(ReconstructError::LowConfidence { .. }))
            if completed.kind == CompletionKind::Extrusion =>
        {
            let whole = CompletionOptions {
                shadow_back_plane: false,
                ..defaults
            };
            completed = timings
                .time("complete", || complete(scene, views, &whole))
                .map_err(too_few)?;
            let analysis = analyze_shape(
                &completed.cloud,
                &options.for_completion(&completed),
                cancel,
            )?;
            (analysis, true)
        }
        analysed => (analysed?, false),
    };
    let completion = completion_name(completed.kind);
    timings.extend(&analysis.timings);
    let tolerance = completed.spacing + 2.0 * completed.noise;
    let observed_fraction = timings.time("measure", || {
        completion::observed_fraction(&analysis.mesh, &measured, tolerance)
    });
    analysis.object.completion = Some(completion);
    analysis.object.observed_fraction = Some(observed_fraction);
    analysis.timings = timings;
    let mut report = scene_report(scene, views);
    if observed_fraction < 0.999 {
        report.warnings.push(format!(
            "{:.0} % of the object's surface was not seen: the mesh closes it ({} completion)",
            100.0 * (1.0 - observed_fraction),
            completion
        ));
    }
    if whole_shadow {
        report.warnings.push(WHOLE_SHADOW_WARNING.to_string());
    }
    let smoothed: Vec<Point> = (completed.cloud.points().iter().zip(&completed.observed))
        .filter(|(_, seen)| **seen)
        .map(|(p, _)| *p)
        .collect();
    let workspace = Workspace::new(
        Some(scene.support.plane),
        scene.obstacle_points(),
        &smoothed,
        tolerance,
        WorkspaceOptions::default(),
    )
    .seen_from(viewpoints(views).unwrap_or_default());
    Ok(SceneAnalysis {
        analysis,
        scene: Some(report),
        workspace,
    })
}

/// [`analyze_views`] and the segmentation, as [`super::analyze`] does for a cloud.
pub fn analyze_views_segmented(
    input: &SceneInput,
    options: &AnalyzeOptions,
    scene_options: &SceneOptions,
    cancel: &Cancel,
) -> Result<SceneAnalysis, PlanError> {
    let mut analyzed = analyze_views(input, options, scene_options, cancel)?;
    cancel.check()?;
    segment_analysis(&mut analyzed.analysis, &options.segment);
    Ok(analyzed)
}

/// Analyses `input` and searches a grasp on it in the scene's workspace: every contact a
/// fingertip radius above the plane, the hand clear of the plane and the other clusters,
/// contacts on measured surface preferred. A whole object is planned as [`super::plan`] does.
pub fn plan_views(
    input: &SceneInput,
    options: &PlanOptions,
    scene_options: &SceneOptions,
    cancel: &Cancel,
) -> Result<ScenePlan, PlanError> {
    let SceneAnalysis {
        analysis,
        scene,
        workspace,
    } = analyze_views(input, &options.analyze, scene_options, cancel)?;
    let workspace = workspace.for_grasp(&options.grasp);
    let plan = match scene {
        Some(_) => search_in(analysis, &in_scene(options), &workspace, cancel)?,
        None => search_in(analysis, options, &workspace, cancel)?,
    };
    Ok(scene_plan(plan, scene, &workspace))
}

/// [`plan_views`] for the service: a whole object goes through the experience table as
/// [`plan_with_experience`] does; a scene's object is searched (a grasp planned on a table,
/// on partly completed surface, is not recalled or stored).
pub fn plan_views_with_experience(
    input: &SceneInput,
    options: &PlanOptions,
    scene_options: &SceneOptions,
    memory: &ExperienceIndex,
    recall: &RecallOptions,
    cancel: &Cancel,
) -> Result<ScenePlan, PlanError> {
    let mut timings = super::Timings::default();
    let scene = timings.time("scene", || segment_scene(input, scene_options))?;
    let Some(scene) = scene else {
        let cloud = merged(input.views);
        let plan = plan_with_experience(&cloud, options, memory, recall, cancel)?;
        return Ok(ScenePlan {
            plan,
            scene: None,
            observed: None,
        });
    };
    let SceneAnalysis {
        analysis,
        scene,
        workspace,
    } = analyze_scene(&scene, input.views, &options.analyze, timings, cancel)?;
    let workspace = workspace.for_grasp(&options.grasp);
    let plan = search_in(analysis, &in_scene(options), &workspace, cancel)?;
    Ok(scene_plan(plan, scene, &workspace))
}

/// How many more samples a scene's search draws than a whole object's: it looks for a grasp
/// whose every contact is on observed surface, which few of Algorithm 1's samples are (its
/// second finger is cast through the object, to the side the camera did not see).
const SCENE_SAMPLES: usize = 4;

/// `options` for the search in a scene: [`SCENE_SAMPLES`] times the samples.
fn in_scene(options: &PlanOptions) -> PlanOptions {
    let mut options = options.clone();
    options.grasp.samples = options.grasp.samples.saturating_mul(SCENE_SAMPLES);
    options
}

/// The plan with its scene's report, warnings and per-contact observation.
fn scene_plan(plan: Plan, mut scene: Option<SceneReport>, workspace: &Workspace) -> ScenePlan {
    let grasp = &plan.grasp.grasp;
    let observed = scene.as_ref().map(|_| workspace.observed(&grasp.contacts));
    if let (Some(report), Some(observed)) = (scene.as_mut(), observed.as_ref()) {
        if !workspace.admits(&grasp.contacts, grasp.hand.as_ref()) {
            report.warnings.push(
                "no grasp found is clear of the table and the other objects: this one is not"
                    .to_string(),
            );
        }
        let unseen = observed.iter().filter(|o| !**o).count();
        if unseen > 0 {
            let verb = if unseen == 1 { "lies" } else { "lie" };
            report.warnings.push(format!(
                "{unseen} of the {} contacts {verb} on surface no camera saw",
                observed.len()
            ));
        }
    }
    ScenePlan {
        plan,
        scene,
        observed,
    }
}

/// The views' points as one cloud (normals kept only when every view has them).
fn merged(views: &[View]) -> PointCloud {
    if let [only] = views {
        return only.cloud.clone();
    }
    let points: Vec<Point> = views
        .iter()
        .flat_map(|v| v.cloud.points().to_vec())
        .collect();
    let normals = views
        .iter()
        .map(|v| v.cloud.normals().map(<[_]>::to_vec))
        .collect::<Option<Vec<_>>>()
        .map(|n| n.concat());
    PointCloud::new(points, normals).unwrap_or_else(|_| views[0].cloud.clone())
}

/// Said when the shadow volume cut at its back plane did not mesh and the whole shadow
/// completed the object instead.
pub const WHOLE_SHADOW_WARNING: &str = "the unseen side was completed with the whole shadow \
    volume, down to the table behind the object: the mesh, its volume and its centre of mass \
    may reach well beyond the object";

/// The target's cloud completed on its unseen side: each view's returns are its free space.
fn complete(
    scene: &Scene,
    views: &[View],
    options: &CompletionOptions,
) -> Result<Completion, CompletionError> {
    let returns: Vec<Vec<Point>> = (0..views.len()).map(|v| scene.returns_of_view(v)).collect();
    let objects: Vec<Vec<Point>> = (0..views.len())
        .map(|v| scene.object_points_of_view(v))
        .collect();
    let observed: Vec<ObservedView> = (views.iter().enumerate())
        .map(|(v, view)| ObservedView {
            viewpoint: view.viewpoint,
            returns: &returns[v],
            object: &objects[v],
        })
        .collect();
    completion::complete(&observed, &scene.support.plane, options)
}

/// The name of a completion in the answer.
fn completion_name(kind: CompletionKind) -> &'static str {
    match kind {
        CompletionKind::None => "none",
        CompletionKind::Symmetry => "symmetry",
        CompletionKind::Extrusion => "extrusion",
        CompletionKind::Views => "views",
    }
}

/// Every view's viewpoint, when each one's is known.
fn viewpoints(views: &[View]) -> Option<Vec<Point>> {
    views.iter().map(|v| v.viewpoint).collect()
}

/// The `scene` of the answer.
fn scene_report(scene: &Scene, views: &[View]) -> SceneReport {
    let viewpoints_known = viewpoints(views).is_some();
    let mut warnings = Vec::new();
    if !viewpoints_known {
        warnings.push(
            "no viewpoint: the sensor's origin is unknown (the cloud's frame origin is not taken \
             for it); the unseen side is completed from the table alone"
                .to_string(),
        );
    }
    SceneReport {
        support_plane: scene.support.plane.coefficients(),
        plane_given: scene.plane_given,
        points_on_plane: scene.points_on_plane,
        noise: scene.support.noise,
        clusters: scene
            .clusters
            .iter()
            .map(|c| ClusterReport {
                points: c.indices.len(),
                center: c.center.coords.into(),
                extent: c.extent.into(),
            })
            .collect(),
        target_cluster: scene.target,
        viewpoints_known,
        warnings,
    }
}

/// The answer's `grasps` as JSON ([`grasp_json`]), the first with the contacts' `observed`
/// flags when there are some: `grasps[0]` equals `grasp`.
pub fn grasps_json(grasps: &[Grasp], observed: Option<&[bool]>) -> Vec<serde_json::Value> {
    (grasps.iter().enumerate())
        .map(|(i, g)| grasp_json(g, observed.filter(|_| i == 0)))
        .collect()
}

/// `grasp` as JSON with its `warnings`, each contact with its `observed` flag when there is one.
pub fn grasp_json(grasp: &Grasp, observed: Option<&[bool]>) -> serde_json::Value {
    let mut value = serde_json::to_value(grasp).unwrap_or_default();
    value["warnings"] = serde_json::json!(grasp.warnings());
    if let (Some(observed), Some(contacts)) = (
        observed,
        value.get_mut("contacts").and_then(|c| c.as_array_mut()),
    ) {
        for (contact, seen) in contacts.iter_mut().zip(observed) {
            contact["observed"] = serde_json::Value::Bool(*seen);
        }
    }
    value
}
