//! The planner: runs the stages in the order of the paper and passes results between them
//! (the stages never call each other). [`analyze`] is the object analysis shared by every case
//! of Table I; [`plan`] adds the grasp search for unknown objects, [`plan_with_experience`]
//! the known case: a stored grasp of a similar object, adapted.

mod analyze;
mod cancel;
mod error;
mod plan;
mod recall;
mod scene;
mod timings;

pub use analyze::{
    Analysis, AnalyzeOptions, ObjectReport, analyze, analyze_shape, segment_analysis,
};
pub use cancel::Cancel;
pub use error::PlanError;
pub use plan::{Case, Plan, PlanOptions, Recalled, plan, search, search_in};
pub use recall::{RecallOptions, SIMILARITY_THRESHOLD, experience_of, plan_with_experience};
pub use scene::{
    ClusterReport, SceneAnalysis, ScenePlan, SceneReport, WHOLE_SHADOW_WARNING, analyze_views,
    analyze_views_segmented, grasp_json, grasps_json, plan_views, plan_views_with_experience,
};
pub use timings::Timings;
