//! graspd: grasp planning from point clouds.
//!
//! The modules follow the pipeline of Huebner et al., "Representations for Object Grasping and
//! Learning from Experience" (see `docs/method.md`):
//! - [`geometry`]: the base every stage uses (clouds, meshes, hulls, mass properties, Delaunay);
//! - [`io`]: reading clouds (JSON, PLY, PCD, XYZ) and reading and writing meshes;
//! - [`cloud`]: preprocessing: reduction, denoising, decimation, interpolation (paper II-A, II-B);
//! - [`completion`]: the unseen side of one or a few depth views of an object on a table
//!   (Bohg et al., ICRA 2011);
//! - [`reconstruct`]: the closed mesh through the points (paper II-C);
//! - [`scene`]: depth-camera views: the support plane, clusters and the target object;
//! - [`segment`]: splitting complex objects into graspable parts (paper III);
//! - [`descriptor`]: the 3-D Zernike shape descriptor (paper V-C);
//! - [`grasp`]: triplet search, eps_L1 quality and the Barrett hand (paper IV-A, IV-C, V-E);
//! - [`experience`]: the shared object–grasp table and adapting stored grasps (paper IV-B, VI);
//! - [`planner`]: runs the stages in order for each case of the paper's Table I.
//!
//! The service on top: [`service`] (use cases on a bounded worker pool), [`api`] (axum routes),
//! [`app`] (building and running the server), [`telemetry`] (logs and metrics), [`viewer`] (the browser page of `GET /viewer`),
//! [`cli`].

pub mod cli;
pub mod cloud;
pub mod completion;
pub mod descriptor;
pub mod experience;
pub mod geometry;
pub mod grasp;
pub mod gripper;
pub mod io;
pub mod planner;
pub mod reconstruct;
pub mod scene;
pub mod segment;

pub mod api;
pub mod app;
pub mod service;
pub mod telemetry;
pub mod trust;
pub mod viewer;
