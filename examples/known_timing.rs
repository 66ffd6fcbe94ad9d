#[path = "../tests/common/mod.rs"]
mod common;
use graspd::experience::{ExperienceIndex, StoredExperience};
use graspd::geometry::surface_sample;
use graspd::planner::*;
fn main() {
    let mesh = common::true_mesh(&std::env::args().nth(1).unwrap_or("duck".into()));
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let first = plan(
        &surface_sample(&mesh, 10_000, 1).unwrap(),
        &options,
        &Cancel::new(),
    )
    .unwrap();
    println!("search: {:?}", first.analysis.timings);
    let e = experience_of(&first, 1.0).unwrap();
    let index = ExperienceIndex::new([StoredExperience {
        id: 1,
        content_hash: String::new(),
        robot_id: None,
        created_at: String::new(),
        successes: 0,
        failures: 0,
        experience: e,
    }]);
    for s in 2..6 {
        let cloud = surface_sample(&mesh, 10_000, s).unwrap();
        let t = std::time::Instant::now();
        let p = plan_with_experience(
            &cloud,
            &options,
            &index,
            &RecallOptions::default(),
            &Cancel::new(),
        )
        .unwrap();
        println!(
            "{:?} {:.1} ms {:?}",
            p.case,
            t.elapsed().as_secs_f64() * 1e3,
            p.analysis.timings
        );
    }
}
