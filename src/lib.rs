//! graspd: grasp planning from point clouds.
//!
//! The modules follow the pipeline of Huebner et al., "Representations for Object Grasping and
//! Learning from Experience" (see `SPEC.md`):
//! - [`geometry`]: the base every stage uses (clouds, meshes, hulls, mass properties, Delaunay);
//! - [`io`]: reading clouds (JSON, PLY, PCD, XYZ) and reading and writing meshes;
//! - [`cloud`]: preprocessing: reduction, denoising, decimation, interpolation (paper II-A, II-B);
//! - [`reconstruct`]: the closed mesh through the points (paper II-C);
//! - [`descriptor`]: the 3-D Zernike shape descriptor (paper V-C);
//! - [`grasp`]: triplet search, eps_L1 quality and the Barrett hand (paper IV-A, IV-C, V-E);
//! - [`planner`]: runs the stages in order for each case of the paper's Table I.

pub mod cli;
pub mod cloud;
pub mod descriptor;
pub mod geometry;
pub mod grasp;
pub mod io;
pub mod planner;
pub mod reconstruct;
