//! Clouds whose coordinates lie on a grid (`src/cloud/quantization.rs`): each dev object's
//! 10,000-point sample from its true mesh, rounded to a grid whose step is a fraction of the
//! decimation radius (eq. (1)), analysed as a clean cloud, smoothed as a noisy one, and as
//! graspd decides; prints how many objects fall outside 3 % of their volume.
//!
//! `cargo run --release --example quantized_clouds [normals]`

#[path = "../tests/common/mod.rs"]
mod common;

use graspd::cloud::SmoothOptions;
use graspd::geometry::{PointCloud, convex_hull, surface_sample};
use graspd::planner::{AnalyzeOptions, Cancel, analyze};

/// Grid steps, as fractions of the decimation radius.
const STEPS: [f64; 8] = [0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.7, 1.0];

fn main() {
    let with_normals = std::env::args().nth(1).is_some_and(|a| a == "normals");
    let options = |limit: Option<f64>| {
        let defaults = SmoothOptions::default();
        AnalyzeOptions {
            smooth: SmoothOptions {
                max_clean_grid: limit.unwrap_or(defaults.max_clean_grid),
                max_clean_grid_with_normals: limit.unwrap_or(defaults.max_clean_grid_with_normals),
                ..defaults
            },
            ..Default::default()
        }
    };
    let ways = [
        ("as clean", options(Some(f64::INFINITY))),
        ("smoothed", options(Some(0.0))),
        ("graspd", options(None)),
    ];
    let mut outside = vec![vec![Vec::new(); STEPS.len()]; ways.len()];
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let volume = object["volume"].as_f64().unwrap();
        let sample = surface_sample(&common::true_mesh(id), 10_000, 3).unwrap();
        let area = convex_hull(sample.points()).unwrap().surface_area();
        let radius = (area / (2.43 * 2000.0)).sqrt();
        for (s, step) in STEPS.iter().map(|f| f * radius).enumerate() {
            let points = (sample.points().iter())
                .map(|p| p.map(|x| (x / step).round() * step))
                .collect();
            let normals = with_normals.then(|| sample.normals().unwrap().to_vec());
            let cloud = PointCloud::new(points, normals).unwrap();
            for (w, (_, options)) in ways.iter().enumerate() {
                let error = analyze(&cloud, options, &Cancel::new())
                    .map_or(f64::NAN, |a| a.object.volume / volume - 1.0);
                // A failed analysis (NaN) is outside too.
                let within = error.abs() <= 0.03;
                if !within {
                    outside[w][s].push(format!("{id} {error:+.3}"));
                }
            }
        }
    }
    let normals = if with_normals { "with" } else { "without" };
    println!("30 objects {normals} normals, outside 3 % of their volume:");
    for (s, fraction) in STEPS.iter().enumerate() {
        let counts: Vec<String> = (ways.iter().zip(&outside))
            .map(|((name, _), rows)| format!("{name} {}", rows[s].len()))
            .collect();
        println!(
            "step {fraction} x radius: {}; graspd's: {:?}",
            counts.join(", "),
            outside[2][s]
        );
    }
}
