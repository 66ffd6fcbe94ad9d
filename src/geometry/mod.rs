//! The geometry base every stage builds on: validated point clouds, closed triangle meshes,
//! convex hulls (plain, and widened by the samples' normals), mass properties, the 3-D
//! Delaunay tetrahedralization, ray and nearest-point queries on a mesh, and a depth view's
//! range image (what it saw free, occupied or hidden).
//!
//! One scalar type for the whole crate: [`Real`] (`f64`), metres.

mod convex_hull;
mod delaunay3;
mod kd_tree;
mod mass_properties;
mod normal_hull;
mod perpendicular;
mod plane;
mod plane_fit;
mod point_cloud;
mod point_spacing;
mod range_image;
mod surface_rays;
mod surface_sample;
mod tri_mesh;
mod view;

pub use convex_hull::{HullError, convex_hull, convex_hull_with_sources};
pub use delaunay3::{Delaunay3, DelaunayError, NO_TET, Tet};
pub use kd_tree::{kd_tree, nearest_item_within, nearest_within};
pub use mass_properties::{MassProperties, principal_axes};
pub use normal_hull::{NormalHullOptions, normal_hull};
pub use perpendicular::perpendicular;
pub use plane::Plane;
pub use plane_fit::{PlaneFit, fit_plane};
pub use point_cloud::{CloudError, DISCARDED_NORMALS, PointCloud, bounding_box};
pub use point_spacing::point_spacing;
pub use range_image::RangeImage;
pub use surface_rays::{Crossing, SurfaceError, SurfaceRays};
pub use surface_sample::surface_sample;
pub use tri_mesh::{MeshTopology, TriMesh};
pub use view::View;

/// The scalar type of all geometry in graspd.
pub type Real = f64;
/// A point in the frame of the input cloud, metres.
pub type Point = nalgebra::Point3<Real>;
/// A vector in the frame of the input cloud.
pub type Vector = nalgebra::Vector3<Real>;
