//! The planner: runs the stages in the order of the paper and passes results between them
//! (the stages never call each other). [`analyze`] is the object analysis shared by every case
//! of Table I; [`plan`] adds the grasp search for unknown objects.

mod analyze;
mod cancel;
mod error;
mod plan;
mod timings;

pub use analyze::{Analysis, AnalyzeOptions, ObjectReport, analyze};
pub use cancel::Cancel;
pub use error::PlanError;
pub use plan::{Case, Plan, PlanOptions, plan};
pub use timings::Timings;
