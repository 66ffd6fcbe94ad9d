//! The dev objects at the holdout's cloud sizes (issue 2): the dev set's clouds are smaller
//! than the holdout's (full 10,000 points, sparse 800), so fresh clouds are drawn from each
//! object's true mesh by the data README's recipes, three of each kind, and analysed:
//! `full` (10,000 points with normals; volume within 3 %, and, reported apart, the dev set's
//! other bounds: confidence ≥ 0.95, centre of mass within 1 % of the diagonal, hull volume
//! within 2 %, convexity within 0.03), `noisy` (those points plus N(0, σ²) on every coordinate, σ = 0.5 % of the
//! diagonal, and 2 % outliers in the bounding box enlarged by 25 % on every side; volume
//! within 6 %), `sparse` (800 points with normals; volume within 10 %) and `rescan` (3,000
//! points without normals, as the holdout's rescans; volume within 6 %, the bound of the dev
//! rescans' s³ test); `view` (5,000 points with normals, the holdout's single views: a closed
//! mesh or a typed error).
//!
//! `cargo run --release --example holdout_sizes [full,noisy,sparse,rescan,view] [first copy]`
//! (copies 0–2 by default; another first copy draws three other clouds of each kind).

#[path = "../tests/common/mod.rs"]
mod common;

use graspd::geometry::{Point, PointCloud, surface_sample};
use graspd::planner::{AnalyzeOptions, Cancel, analyze};
use graspd::reconstruct::ReconstructOptions;

/// Copies of each object, of each kind.
const COPIES: u64 = 3;

fn main() {
    let kinds = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "full,noisy,sparse,rescan,view".to_string());
    let first: u64 = std::env::args()
        .nth(2)
        .map_or(0, |a| a.parse().expect("the first copy is a number"));
    let options = AnalyzeOptions {
        reconstruct: ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        },
        ..Default::default()
    };
    for kind in kinds.split(',') {
        if kind == "view" {
            views(first);
            continue;
        }
        let (mut errors, mut outside, mut off_other) = (Vec::new(), Vec::new(), Vec::new());
        for object in common::objects() {
            let id = object["id"].as_str().unwrap();
            let mesh = common::true_mesh(id);
            let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
            let volume = object["volume"].as_f64().unwrap();
            let center_of_mass = common::point(&object["center_of_mass"]);
            let hull_volume = object["convex_hull_volume"].as_f64().unwrap();
            let convexity_ratio = object["convexity_ratio"].as_f64().unwrap();
            for copy in first..first + COPIES {
                let (cloud, bound) = match kind {
                    "full" => (surface_sample(&mesh, 10_000, 100 + copy).unwrap(), 0.03),
                    "noisy" => {
                        let full = surface_sample(&mesh, 10_000, 200 + copy).unwrap();
                        (common::noisy_copy(&full, diagonal, copy), 0.06)
                    }
                    "sparse" => (surface_sample(&mesh, 800, 300 + copy).unwrap(), 0.10),
                    "rescan" => {
                        let points = surface_sample(&mesh, 3_000, 400 + copy).unwrap();
                        (
                            PointCloud::new(points.points().to_vec(), None).unwrap(),
                            0.06,
                        )
                    }
                    _ => panic!("kinds are full, noisy, sparse, rescan and view"),
                };
                let analysis = analyze(&cloud, &options, &Cancel::new());
                let error = analysis
                    .as_ref()
                    .map_or(f64::NAN, |a| a.object.volume / volume - 1.0);
                // A failed analysis (NaN) is outside too.
                let within = error.abs() <= bound;
                if !within {
                    outside.push(format!("{id}/{copy} {error:+.3}"));
                }
                // A full cloud is also held to the dev set's other bounds.
                if let (Ok(a), "full") = (&analysis, kind) {
                    let a = &a.object;
                    let com = (Point::from(a.center_of_mass) - center_of_mass).norm() / diagonal;
                    let hull = a.hull_volume / hull_volume - 1.0;
                    let convexity = a.convexity - convexity_ratio;
                    let others = [
                        (
                            a.mesh_confidence < 0.95,
                            format!("confidence {:.3}", a.mesh_confidence),
                        ),
                        (com > 0.01, format!("centre of mass {com:.4}")),
                        (hull.abs() > 0.02, format!("hull {hull:+.3}")),
                        (convexity.abs() > 0.03, format!("convexity {convexity:+.3}")),
                    ];
                    for (_, what) in others.iter().filter(|(off, _)| *off) {
                        off_other.push(format!("{id}/{copy} {what}"));
                    }
                }
                errors.push(error.abs());
            }
        }
        errors.sort_by(f64::total_cmp);
        println!(
            "{kind}: {} of {} outside; median volume error {:.4}; {outside:?}",
            outside.len(),
            errors.len(),
            errors[errors.len() / 2]
        );
        if kind == "full" {
            println!(
                "full, off the other bounds: {} {off_other:?}",
                off_other.len()
            );
        }
    }
}

/// Single views at the holdout's size (5,000 points with normals): each must give a closed
/// mesh or a typed error. Prints how many gave which, and the median time of an analysis.
fn views(first: u64) {
    let (mut closed, mut open, mut errors, mut times) = (0, Vec::new(), Vec::new(), Vec::new());
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let mesh = common::true_mesh(id);
        for copy in first..first + COPIES {
            let cloud = common::single_view(&mesh, 5_000, 500 + copy);
            let started = std::time::Instant::now();
            let outcome = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new());
            times.push(started.elapsed().as_secs_f64() * 1e3);
            match outcome {
                Ok(a) if a.mesh.topology().is_closed_manifold() => closed += 1,
                Ok(_) => open.push(format!("{id}/{copy}")),
                Err(e) => errors.push(format!("{id}/{copy} {}", e.code())),
            }
        }
    }
    times.sort_by(f64::total_cmp);
    println!(
        "view: {closed} of {} closed, {} typed errors {errors:?}, {} open {open:?}; median {:.0} ms",
        times.len(),
        errors.len(),
        open.len(),
        times[times.len() / 2]
    );
}
