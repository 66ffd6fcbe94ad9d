//! Issue 2: degenerate clouds get a typed error or a valid answer, never a panic.

use graspd::geometry::{Point, PointCloud};
use graspd::planner::{AnalyzeOptions, Cancel, PlanError, analyze};
use graspd::reconstruct::ReconstructError;
use proptest::prelude::*;

fn cloud(points: Vec<Point>) -> PointCloud {
    PointCloud::new(points, None).unwrap()
}

fn analyze_points(points: Vec<Point>) -> Result<graspd::planner::Analysis, PlanError> {
    analyze(&cloud(points), &AnalyzeOptions::default(), &Cancel::new())
}

/// `n` points on a sphere of radius `r` (a Fibonacci lattice).
fn sphere(n: usize, r: f64) -> Vec<Point> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let s = (1.0 - z * z).sqrt();
            let phi = golden * i as f64;
            Point::new(r * s * phi.cos(), r * s * phi.sin(), r * z)
        })
        .collect()
}

#[test]
fn one_and_three_points_are_too_few() {
    for n in [1, 3] {
        let points = sphere(n, 0.05);
        assert!(matches!(
            analyze_points(points),
            Err(PlanError::TooFewPoints { .. })
        ));
    }
}

#[test]
fn collinear_points_and_flat_sheets_are_coplanar() {
    let line: Vec<Point> = (0..100)
        .map(|i| Point::new(i as f64 * 1e-3, 2.0 * i as f64 * 1e-3, 0.5))
        .collect();
    assert_eq!(analyze_points(line).unwrap_err(), PlanError::Coplanar);
    let sheet: Vec<Point> = (0..900)
        .map(|i| Point::new((i % 30) as f64 * 1e-3, (i / 30) as f64 * 1e-3, 0.1))
        .collect();
    assert_eq!(analyze_points(sheet).unwrap_err().code(), "coplanar_points");
}

#[test]
fn all_duplicates_enclose_no_volume() {
    let same = vec![Point::new(0.1, 0.2, 0.3); 500];
    assert_eq!(analyze_points(same).unwrap_err(), PlanError::Coplanar);
}

#[test]
fn an_all_nan_cloud_is_refused_at_the_edge() {
    let nan = vec![Point::new(f64::NAN, 0.0, 0.0); 50];
    assert!(PointCloud::new(nan, None).is_err());
}

#[test]
fn two_million_points_are_reduced_and_analysed() {
    let points = sphere(2_000_000, 0.05);
    let analysis = analyze_points(points).unwrap();
    assert_eq!(analysis.object.points_in, 2_000_000);
    assert!(analysis.mesh.topology().is_closed_manifold());
    let truth = 4.0 / 3.0 * std::f64::consts::PI * 0.05f64.powi(3);
    assert!(
        (analysis.object.volume / truth - 1.0).abs() < 0.03,
        "{}",
        analysis.object.volume / truth
    );
}

#[test]
fn a_cloud_far_from_the_origin_measures_as_near_it() {
    // A robot's world frame (a site's map, UTM) can put the object kilometres away.
    let near = sphere(2_000, 0.05);
    let at_origin = analyze_points(near.clone()).unwrap().object;
    for shift in [1e4, 1e5, 5e6] {
        let offset = graspd::geometry::Vector::new(shift, -2.0 * shift, 0.3 * shift);
        let far = analyze_points(near.iter().map(|p| p + offset).collect()).unwrap();
        let object = &far.object;
        assert!(far.mesh.topology().is_closed_manifold(), "{shift}");
        for (what, there, here) in [
            ("volume", object.volume, at_origin.volume),
            ("hull volume", object.hull_volume, at_origin.hull_volume),
        ] {
            assert!(
                (there / here - 1.0).abs() < 1e-6,
                "{what} {there} vs {here}"
            );
        }
        let moved = Point::from(object.center_of_mass) - offset;
        let error = (moved - Point::from(at_origin.center_of_mass)).norm();
        assert!(error < 1e-6, "centre of mass off by {error} m at {shift}");
    }
}

#[test]
fn a_cancelled_analysis_stops_with_cancelled() {
    let cancel = Cancel::new();
    cancel.cancel();
    let result = analyze(
        &cloud(sphere(2000, 0.05)),
        &AnalyzeOptions::default(),
        &cancel,
    );
    assert_eq!(result.unwrap_err(), PlanError::Cancelled);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Random clouds, including flat, tiny, huge-coordinate and duplicate-ridden ones.
    #[test]
    fn random_clouds_never_panic(
        raw in prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), 1..300),
        scale in prop::sample::select(vec![1e-6, 1e-3, 1.0, 1e3]),
        flatten in any::<bool>(),
        duplicate in any::<bool>(),
    ) {
        let mut points: Vec<Point> = raw
            .iter()
            .map(|&(x, y, z)| Point::new(x * scale, y * scale, if flatten { 0.0 } else { z * scale }))
            .collect();
        if duplicate {
            let copy = points.clone();
            points.extend(copy);
        }
        if let Ok(analysis) = analyze_points(points) {
            prop_assert!(analysis.object.volume > 0.0);
            prop_assert!(analysis.mesh.topology().is_closed_manifold());
        }
    }
}

/// A sparse cloud (fewer points than the decimation's target) is meshed, interpolated and
/// meshed again; its confidence is then judged on the measured points, and refused under
/// 0.90 like any other. 600 points on a sphere and 120 on a smaller one inside it: the mesh
/// is the outer sphere and represents 600 of the 720 points (0.83).
#[test]
fn a_sparse_cloud_whose_mesh_misses_a_sixth_of_its_points_is_refused() {
    let mut points = sphere(600, 0.05);
    points.extend(sphere(120, 0.03));
    match analyze_points(points) {
        Err(PlanError::Mesh(ReconstructError::LowConfidence { confidence, .. })) => {
            assert!(confidence < 0.90, "{confidence}")
        }
        other => panic!("{:?}", other.map(|a| a.object.mesh_confidence)),
    }
}
