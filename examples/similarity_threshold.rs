//! How the experience table's similarity threshold was chosen (issue 7): the descriptor
//! distance from every dev rescan to its own object's full cloud, against the distance from
//! every dev object to the nearest other one.
//!
//! `cargo run --release --example similarity_threshold`

#[path = "../tests/common/mod.rs"]
mod common;

use graspd::descriptor::{Descriptor, DescriptorOptions, distance};
use graspd::planner::{AnalyzeOptions, Cancel, analyze};

fn describe(relative: &str) -> Option<(Descriptor, [f64; 3])> {
    let options = AnalyzeOptions {
        descriptor: Some(DescriptorOptions::default()),
        ..AnalyzeOptions::default()
    };
    let analysis = analyze(&common::cloud(relative), &options, &Cancel::new()).ok()?;
    let m = analysis.mass.principal_moments;
    let s = m[0] + m[1] + m[2];
    Some((analysis.descriptor?, [m[0] / s, m[1] / s, m[2] / s]))
}

fn main() {
    let objects: Vec<(String, Descriptor, [f64; 3])> = common::objects()
        .iter()
        .filter_map(|o| {
            let id = o["id"].as_str()?.to_string();
            let (d, m) = describe(&format!("objects/{id}/full.ply"))?;
            Some((id, d, m))
        })
        .collect();
    println!("object             nearest other       distance  moments");
    let mut between = Vec::new();
    for (id, d, m) in &objects {
        let (other, dist) = objects
            .iter()
            .filter(|(o, _, _)| o != id)
            .map(|(o, e, _)| (o, distance(d, e)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("two objects");
        between.push(dist);
        println!(
            "{id:18} {other:18} {dist:9.4}  {:.3} {:.3} {:.3}",
            m[0], m[1], m[2]
        );
    }
    println!("\nrescan             own dist  nearest other      dist     moments diff");
    let mut within = Vec::new();
    for r in common::rescans() {
        let id = r["id"].as_str().expect("id");
        let source = r["source_object"].as_str().expect("source");
        let Some((d, m)) = describe(r["ply"].as_str().expect("ply")) else {
            println!("{id:18} analysis failed");
            continue;
        };
        let Some((_, own, om)) = objects.iter().find(|(o, _, _)| o == source) else {
            continue;
        };
        let own_dist = distance(&d, own);
        let (other, dist) = objects
            .iter()
            .filter(|(o, _, _)| o != source)
            .map(|(o, e, _)| (o, distance(&d, e)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("two objects");
        let dm = (0..3).map(|i| (m[i] - om[i]).abs()).fold(0.0, f64::max);
        within.push(own_dist);
        println!("{id:18} {own_dist:9.4}  {other:18} {dist:8.4}  {dm:.3}");
    }
    within.sort_by(f64::total_cmp);
    between.sort_by(f64::total_cmp);
    let q = |v: &[f64], p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    println!(
        "\nrescan to own object: median {:.4}, 90 % {:.4}, max {:.4}",
        q(&within, 0.5),
        q(&within, 0.9),
        q(&within, 1.0)
    );
    println!(
        "object to nearest other: min {:.4}, 10 % {:.4}, median {:.4}",
        q(&between, 0.0),
        q(&between, 0.1),
        q(&between, 0.5)
    );
}
