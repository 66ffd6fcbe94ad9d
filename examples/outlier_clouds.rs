//! Clean clouds with outliers (`src/cloud/denoise.rs`): each dev object's 10,000-point sample
//! from its true mesh, with 2, 5 and 10 % of outliers uniform in its bounding box enlarged by a
//! quarter on every side (random normals for a cloud with normals), analysed with the paper's
//! denoising rule alone and with the points isolated by their neighbours' sums too; prints how
//! many objects fall outside 3 % of their volume.
//!
//! `cargo run --release --example outlier_clouds [normals]`

#[path = "../tests/common/mod.rs"]
mod common;

use graspd::cloud::DenoiseOptions;
use graspd::geometry::{PointCloud, surface_sample};
use graspd::planner::{AnalyzeOptions, Cancel, analyze};

/// Outliers, as fractions of the sample's points.
const FRACTIONS: [f64; 3] = [0.02, 0.05, 0.10];

fn main() {
    let with_normals = std::env::args().nth(1).is_some_and(|a| a == "normals");
    let ways = [
        (
            "paper's rule",
            AnalyzeOptions {
                denoise: DenoiseOptions {
                    local_isolation: f64::INFINITY,
                    ..Default::default()
                },
                ..Default::default()
            },
        ),
        ("graspd", AnalyzeOptions::default()),
    ];
    let normals = if with_normals { "with" } else { "without" };
    println!("30 objects {normals} normals, outside 3 % of their volume:");
    for fraction in FRACTIONS {
        for (way, options) in &ways {
            let mut outside = Vec::new();
            for object in common::objects() {
                let id = object["id"].as_str().unwrap();
                let volume = object["volume"].as_f64().unwrap();
                let sample = surface_sample(&common::true_mesh(id), 10_000, 100).unwrap();
                let sample = match with_normals {
                    true => sample,
                    false => PointCloud::new(sample.points().to_vec(), None).unwrap(),
                };
                let cloud = common::with_outliers(&sample, fraction, 7);
                let error = analyze(&cloud, options, &Cancel::new())
                    .map_or(f64::NAN, |a| a.object.volume / volume - 1.0);
                if error.is_nan() || error.abs() > 0.03 {
                    outside.push(format!("{id} {error:+.3}"));
                }
            }
            println!(
                "{:.0} % outliers, {way}: {} {outside:?}",
                100.0 * fraction,
                outside.len()
            );
        }
    }
}
