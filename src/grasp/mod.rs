//! Grasp planning (paper sections IV-A, IV-C, V-E; docs/method.md, *Triplets*): contact triplets by
//! Algorithm 1, eps_L1 over the 6-D wrench hull, the Barrett hand by Algorithm 2 with a
//! collision check, and the search that answers the robot.
//!
//! Entry points: [`plan_grasp`] (the whole search; takes the reconstructed mesh or its parts)
//! and [`score_contacts`] (the quality of any 2 to 5 contacts, for tests and experience
//! transfer).

mod barrett;
mod contact;
mod contact_surface;
mod distinct_grasps;
mod eps_l1;
mod error;
mod force_closure_precheck;
mod grasp_plan;
mod hand_model;
mod jaw_boxes;
mod jaw_geometry;
mod object_frame;
mod options;
mod parallel_jaw;
mod polish;
mod refine_contacts;
mod robustness;
mod search;
mod soft_contact;
mod triplet_sampling;
mod workspace;
mod wrench_hull;

pub use crate::geometry::{Crossing, SurfaceRays};
pub use barrett::{
    BarrettPose, PALM_DISTANCE_AT_ZERO, PALM_DISTANCE_SLOPE, barrett_pose, circumcircle,
};
pub use contact::Contact;
pub use contact_surface::ContactSurface;
pub use distinct_grasps::same_grasp;
pub(crate) use eps_l1::score_unit_contacts_as;
pub use eps_l1::{
    CONE_EDGES, Quality, eps_of_wrenches, push_primitive_wrenches, score_contacts,
    score_contacts_as, tangent_basis,
};
pub use error::GraspError;
pub use force_closure_precheck::certainly_not_force_closure;
pub use grasp_plan::{Grasp, GraspPlan, HandConfig, SearchStats};
pub use hand_model::{
    A1, A2, A3, AW, DW, HandSolids, LINK_RADIUS, PALM_RADIUS, barrett_config, collides, hand_solids,
};
pub use jaw_boxes::{HandFrame, PlacedBox, jaw_boxes};
pub use jaw_geometry::{FRANKA_FINGER_BOXES, FingerBox, JawGeometry, MAX_FINGER_BOXES};
pub use object_frame::ObjectFrame;
pub use options::{GraspOptions, HandKind, MAX_CANDIDATES, StopRule};
pub use parallel_jaw::{APPROACH_STEP, APPROACHES, CLEARANCE, parallel_config};
pub use refine_contacts::{RefineOptions, Refined, refine_contacts};
pub use robustness::{Robustness, RobustnessOptions, WEAK_QUALITY, robustness};
pub use search::{BLOCK, plan_grasp, plan_grasp_in};
pub use soft_contact::{ContactModel, DEFAULT_PAD_RADIUS, push_torsion_wrenches, torsion_limit};
pub use triplet_sampling::{SampleFailure, sample_pair, sample_triplet};
pub use workspace::{Workspace, WorkspaceOptions};
pub use wrench_hull::{
    HullDistance, MAX_POINTS, OriginDepth, Wrench, origin_depth, origin_facet_distance,
};
