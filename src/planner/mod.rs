//! The planner: runs the stages in the order of the paper and passes results between them
//! (the stages never call each other). [`analyze`] is the object analysis shared by every case
//! of Table I.

mod analyze;
mod cancel;
mod error;
mod timings;

pub use analyze::{Analysis, AnalyzeOptions, ObjectReport, analyze};
pub use cancel::Cancel;
pub use error::PlanError;
pub use timings::Timings;
