//! The object–grasp experience table (paper sections IV-B and VI; docs/method.md, *Experience*):
//! what is kept of every planned grasp, how a stored triplet is carried over to a new object, how
//! the robots' reports weigh an entry, the nearest-descriptor index and the store (SQLite or
//! PostgreSQL) with its one writer.
//!
//! - [`Experience`]: an entry's content, D(O), T(O), Q(O) of the paper: descriptor, volume,
//!   principal axes, centre of mass, the triplet in the object's normalised frame, quality.
//!   Hand-independent: no hand configuration is stored.
//! - [`ShapeFrame`]: that normalised frame (centre of mass, principal axes, volume^⅓).
//! - [`adapt`]: a stored triplet read in a new object's frame under each reading of its axes
//!   (signs, and the order of axes whose moments tie), snapped to the new surface and
//!   re-scored.
//! - [`Reliability`]: a Beta posterior on the outcomes robots report; unreliable entries are
//!   passed over.
//! - [`ExperienceIndex`]: the kd-tree (kiddo) over the descriptors; lookups never wait for
//!   the database.
//! - [`ExperienceStore`]: the table, in SQLite or shared by several replicas in PostgreSQL,
//!   and the one writer task every change of this process goes through.

mod adapt;
mod entry;
mod index;
mod reliability;
mod shape_frame;
mod store;

pub use adapt::{AdaptTarget, RETAINED_QUALITY, acceptance, accepted, adapt};
pub use entry::{DESCRIPTOR_LEN, EntryError, Experience, StoredExperience};
pub use index::{Candidate, ExperienceIndex, Indexed};
pub use reliability::{CORROBORATING_REPORTERS, PRIOR_FAILURES, PRIOR_SUCCESSES, Reliability};
pub use shape_frame::{AXIS_SIGNS, MOMENT_TIE, ShapeFrame};
pub use store::{
    Database, ExperienceStore, ImportReport, Inserted, OutcomeCounts, Page, ReplicationStatus,
    StoreError, is_unavailable,
};
