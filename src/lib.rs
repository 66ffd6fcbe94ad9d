//! graspd: grasp planning from point clouds.
//!
//! The modules follow the pipeline of Huebner et al., "Representations for Object Grasping and
//! Learning from Experience" (see `SPEC.md`):
//! - [`descriptor`]: the 3-D Zernike shape descriptor (section V-C).
//! - [`geometry`]: the base every stage uses (clouds, meshes, hulls, mass properties, Delaunay).

pub mod descriptor;
pub mod geometry;
