//! graspd: grasp planning from point clouds.
//!
//! The modules follow the pipeline of Huebner et al., "Representations for Object Grasping and
//! Learning from Experience" (see `SPEC.md`):
//! - [`geometry`]: the base every stage uses (clouds, meshes, hulls, mass properties, Delaunay).
//! - [`grasp`]: triplet search, eps_L1 quality and the Barrett hand (sections IV-A, IV-C, V-E).

pub mod geometry;
pub mod grasp;
