//! Benchmarks of the grasp stage (issue #5): one scored triplet (Algorithm 1 + eps_L1), the
//! eps_L1 of a triplet alone, and the whole search on a convex and a complex true mesh, with
//! and without its refinement and with the paper's stopping rule.
//!
//! Run: `cargo bench --bench grasp`. Figures are in docs/benchmarks.md.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use graspd::geometry::{MassProperties, TriMesh};
use graspd::grasp::{
    ContactSurface, GraspOptions, HandKind, ObjectFrame, StopRule, SurfaceRays, plan_grasp,
    sample_triplet, score_contacts,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn scored_triplet(c: &mut Criterion) {
    for id in ["prim_sphere", "duck"] {
        let mesh = common::true_mesh(id);
        let frame = ObjectFrame::of(&mesh).unwrap();
        let rays = SurfaceRays::new(&mesh).unwrap();
        let surface = ContactSurface::of_parts(&[&mesh], &mesh).remove(0);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut scratch = Vec::new();
        c.bench_function(&format!("scored_triplet/{id}"), |b| {
            b.iter(|| {
                if let Ok(t) = sample_triplet(&mesh, &rays, &surface, 1.0, &mut rng, &mut scratch) {
                    black_box(score_contacts(&t, &frame.center_of_mass, frame.rho, 1.0).unwrap());
                }
            })
        });
        // eps_L1 alone, over a fixed set of 64 sampled triplets.
        let triplets: Vec<_> = (0..64)
            .filter_map(|_| {
                sample_triplet(&mesh, &rays, &surface, 1.0, &mut rng, &mut scratch).ok()
            })
            .collect();
        let mut k = 0;
        c.bench_function(&format!("eps_l1/{id}"), |b| {
            b.iter(|| {
                k = (k + 1) % triplets.len();
                black_box(
                    score_contacts(&triplets[k], &frame.center_of_mass, frame.rho, 1.0).unwrap(),
                )
            })
        });
    }
}

fn whole_search(c: &mut Criterion) {
    let mut group = c.benchmark_group("whole_search");
    group.sample_size(10);
    // Convex: the 2,048-face capsule. Complex: the bunny (convexity 0.61) and the servo horn
    // (0.11), searched as one part (segmentation is another stage's).
    for id in ["prim_capsule", "bunny", "servo_horn"] {
        let mesh: TriMesh = common::true_mesh(id);
        for (name, options) in [
            ("default", GraspOptions::default()),
            (
                // The paper's stop at the first grasp over the threshold.
                "paper_stop",
                GraspOptions {
                    stop: StopRule::Threshold,
                    ..GraspOptions::default()
                },
            ),
            (
                // The sampler alone: the difference to `default` is the refinement's cost.
                "no_refinement",
                GraspOptions {
                    polish: 0,
                    ..GraspOptions::default()
                },
            ),
            (
                "no_hand",
                GraspOptions {
                    hand: HandKind::None,
                    ..GraspOptions::default()
                },
            ),
        ] {
            group.bench_function(format!("{id}/{name}"), |b| {
                b.iter(|| {
                    // Everything the planner does from a mesh: mass properties, BVH, search.
                    let mass = MassProperties::of(&mesh).unwrap();
                    let frame = ObjectFrame::with_center(&mesh, mass.center_of_mass);
                    black_box(plan_grasp(&[&mesh], &frame, &options, &|| false).unwrap())
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, scored_triplet, whole_search);
criterion_main!(benches);
