//! Point-cloud preprocessing (paper section II-A and II-B; docs/method.md, *Denoising*
//! to *Interpolation*): random
//! reduction of dense clouds, kNN denoising, constant-density decimation, and interpolation of
//! sparse clouds through their mesh; and what tells a noisy cloud (noise, or coordinates on a
//! coarse grid), its smoothing, and the orientation of normals estimated for a cloud without
//! them.

mod decimate;
mod denoise;
mod given_normals;
mod interpolate;
mod layers;
mod orient;
mod outward_hint;
mod quantization;
mod random_reduction;
mod smooth;
mod thin_walls;

pub use decimate::{DecimateOptions, decimate, decimation, decimation_radius};
pub use denoise::{DenoiseOptions, denoise, long_face_vertices};
pub use given_normals::{Normals, outward_normals};
pub use interpolate::{InterpolateOptions, interpolate};
pub use layers::WallOptions;
pub use orient::{Faces, PointAxes, oriented_normals};
pub use outward_hint::OutwardHint;
pub use quantization::{grid_step, is_coarsely_quantized};
pub use random_reduction::random_reduction;
pub use smooth::{
    SmoothOptions, Smoothed, is_noisy, noise_probe, smooth, smooth_at, smooth_at_spacing,
};
pub use thin_walls::{THIN_WALL_QUERIES, THIN_WALL_REACH, THIN_WALL_WARNING, thin_wall_fraction};

/// Helpers for the tests of the cloud stages and of the stages after them.
#[cfg(test)]
pub(crate) mod testing {
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    use crate::geometry::{Point, Real, Vector};

    /// Noise of deviation `sigma` on every coordinate of `points`.
    pub(crate) fn jittered(points: &[Point], sigma: Real, seed: u64) -> Vec<Point> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let noise = Normal::new(0.0, sigma).unwrap();
        (points.iter())
            .map(|p| p + Vector::from_fn(|_, _| noise.sample(&mut rng)))
            .collect()
    }
}
