//! Noise heavier and lighter than the dev set's (`src/cloud/smooth.rs`): each dev object's
//! 10,000-point sample from its true mesh (the holdout's size), with N(0, σ²) on every
//! coordinate for σ from 0.25 % to 1.5 % of the diagonal (the dev set's is 0.5 %) and 2 %
//! outliers, as the dev set's noisy clouds have them; prints how many objects the noise probe
//! tells noisy and how many fall outside 6 % of their volume.
//!
//! `cargo run --release --example noise_levels [σ as fractions of the diagonal, comma-separated]`

#[path = "../tests/common/mod.rs"]
mod common;

use graspd::cloud::{denoise, is_noisy};
use graspd::geometry::surface_sample;
use graspd::planner::{AnalyzeOptions, Cancel, analyze};

fn main() {
    let levels: Vec<f64> = std::env::args().nth(1).map_or_else(
        || vec![0.0025, 0.005, 0.0075, 0.01, 0.0125, 0.015],
        |a| {
            a.split(',')
                .map(|x| x.parse().expect("σ is a number"))
                .collect()
        },
    );
    for level in levels {
        let (mut told_noisy, mut outside, mut errors) = (0, Vec::new(), Vec::new());
        for object in common::objects() {
            let id = object["id"].as_str().unwrap();
            let volume = object["volume"].as_f64().unwrap();
            let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
            let sample = surface_sample(&common::true_mesh(id), 10_000, 200).unwrap();
            let noisy = common::with_noise(&sample, level * diagonal, 3);
            let cloud = common::with_outliers(&noisy, 0.02, 5);
            let (clean, _) = denoise(&cloud, &Default::default());
            told_noisy += usize::from(is_noisy(&clean, &Default::default()));
            let error = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new())
                .map_or(f64::NAN, |a| a.object.volume / volume - 1.0);
            if error.is_nan() || error.abs() > 0.06 {
                outside.push(format!("{id} {error:+.3}"));
            }
            errors.push(error.abs());
        }
        errors.sort_by(f64::total_cmp);
        println!(
            "σ {:.2} % of the diagonal: told noisy {told_noisy} of 30; outside 6 %: {}, median volume error {:.4}; {outside:?}",
            100.0 * level,
            outside.len(),
            errors[errors.len() / 2]
        );
    }
}
