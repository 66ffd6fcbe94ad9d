//! Issue 2: `analyze` over every dev cloud, held to the bounds of the issue against the ground
//! truth in `tests/data/index.json`. Each test prints its table (`--nocapture`).

mod common;

use std::collections::BTreeSet;

use graspd::geometry::{
    MassProperties, NormalHullOptions, Point, PointCloud, Vector, convex_hull_with_sources,
    normal_hull, surface_sample,
};
use graspd::planner::{Analysis, AnalyzeOptions, Cancel, analyze};
use graspd::reconstruct::ReconstructOptions;
use serde_json::Value;

/// One object's measures against the truth.
struct Row {
    id: String,
    closed: bool,
    confidence: f64,
    volume: f64,
    com: f64,
    hull: f64,
    convexity: f64,
}

impl Row {
    fn new(id: &str, analysis: &Analysis, truth: &Value) -> Self {
        let o = &analysis.object;
        let diagonal = truth["bounding_box"]["diagonal"].as_f64().unwrap();
        Self {
            id: id.to_string(),
            closed: analysis.mesh.topology().is_closed_manifold() && o.volume > 0.0,
            confidence: o.mesh_confidence,
            volume: o.volume / truth["volume"].as_f64().unwrap() - 1.0,
            com: (Point::from(o.center_of_mass) - common::point(&truth["center_of_mass"])).norm()
                / diagonal,
            hull: o.hull_volume / truth["convex_hull_volume"].as_f64().unwrap() - 1.0,
            convexity: o.convexity - truth["convexity_ratio"].as_f64().unwrap(),
        }
    }

    /// Within all the bounds that issue 2 sets for `full` clouds.
    fn within_full_bounds(&self) -> bool {
        self.closed
            && self.confidence >= 0.95
            && self.volume.abs() <= 0.03
            && self.com <= 0.01
            && self.hull.abs() <= 0.02
            && self.convexity.abs() <= 0.03
    }
}

/// Analyses `objects/<id>/<kind>.ply` of every dev object, accepting any confidence so that
/// the table shows it.
fn table(kind: &str) -> Vec<Row> {
    let options = AnalyzeOptions {
        reconstruct: ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        },
        ..Default::default()
    };
    let rows: Vec<Row> = common::objects()
        .iter()
        .map(|object| {
            let id = object["id"].as_str().unwrap();
            let cloud = common::cloud(&format!("objects/{id}/{kind}.ply"));
            let analysis = analyze(&cloud, &options, &Cancel::new())
                .unwrap_or_else(|e| panic!("{kind} {id}: {e}"));
            Row::new(id, &analysis, object)
        })
        .collect();
    eprintln!(
        "{kind}: id, closed, confidence, volume error, centre-of-mass error / diagonal, hull error, convexity error"
    );
    for r in &rows {
        eprintln!(
            "{:18} {:5} {:.3} {:+.4} {:.4} {:+.4} {:+.4}",
            r.id, r.closed, r.confidence, r.volume, r.com, r.hull, r.convexity
        );
    }
    rows
}

#[test]
fn full_clouds_give_closed_meshes_within_the_bounds() {
    let rows = table("full");
    for r in &rows {
        assert!(r.closed, "{}: not a closed, outward 2-manifold", r.id);
    }
    let within: Vec<&str> = rows
        .iter()
        .filter(|r| r.within_full_bounds())
        .map(|r| r.id.as_str())
        .collect();
    let outside: Vec<&str> = rows
        .iter()
        .filter(|r| !r.within_full_bounds())
        .map(|r| r.id.as_str())
        .collect();
    eprintln!(
        "within all bounds: {} of {}; outside: {outside:?}",
        within.len(),
        rows.len()
    );
    // Issue 2's bounds hold for all 30 objects. The hull is within its 2 %: the samples'
    // normals give back the corners and caps that the hull of 2,000 samples cut off by 2–4 %
    // (`normal_hull`). The volume is within its 3 % since the normals outweigh the balls in
    // the labelling (`ReconstructOptions::guide_weight`): before, the shape sorter's thin walls
    // swelled by 3.4 % and the differential carrier's shrank by 3.3 %, and the median was
    // 1.3 %.
    let hull_outside: Vec<&str> = rows
        .iter()
        .filter(|r| r.hull.abs() > 0.02)
        .map(|r| r.id.as_str())
        .collect();
    assert!(
        hull_outside.is_empty(),
        "hull off by over 2 %: {hull_outside:?}"
    );
    assert!(outside.is_empty(), "outside the bounds: {outside:?}");
    let median_volume = common::median(rows.iter().map(|r| r.volume.abs()).collect());
    eprintln!("median volume error {median_volume:.4}");
    assert!(median_volume <= 0.01);
}

#[test]
fn full_clouds_without_normals_keep_the_volume() {
    // The full clouds as a scanner that estimates no normals gives them. Their normals are
    // estimated (`cloud/orient.rs`); where a wall is thinner than the sampling, its faces are
    // told apart by the points' tangent planes. Before that, the shape sorter, the
    // differential carrier and the servo horn swelled by 10–14 %.
    let mut outside = Vec::new();
    let mut errors = Vec::new();
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let full = common::cloud(&format!("objects/{id}/full.ply"));
        let cloud = PointCloud::new(full.points().to_vec(), None).unwrap();
        let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new())
            .unwrap_or_else(|e| panic!("{id} without normals: {e}"));
        let row = Row::new(id, &analysis, object);
        assert!(row.closed, "{id}");
        if row.volume.abs() > 0.03 {
            outside.push(format!("{id} {:+.4}", row.volume));
        }
        errors.push(row.volume.abs());
    }
    let median_error = common::median(errors.clone());
    let over_six = errors.iter().filter(|e| **e > 0.06).count();
    eprintln!(
        "full without normals: outside 3 %: {outside:?}; over 6 %: {over_six}; median volume error {median_error:.4}"
    );
    // The servo horn, a plate with holes 0.8 of the sampling thick, is still +7 %. The
    // estimated normals outweigh the balls in the labelling as measured ones do
    // (`ReconstructOptions::guide_weight`); at equal weight the shape sorter was +4.3 %, the
    // differential carrier -3.3 %, the servo horn +8.1 %, and the median 1.2 %.
    assert!(outside.len() <= 1 && over_six <= 1, "{outside:?}");
    assert!(median_error <= 0.01);
}

#[test]
fn noisy_clouds_keep_the_volume_within_six_percent() {
    let rows = table("noisy");
    let outside: Vec<&str> = rows
        .iter()
        .filter(|r| !(r.closed && r.confidence >= 0.90 && r.volume.abs() <= 0.06))
        .map(|r| r.id.as_str())
        .collect();
    eprintln!(
        "noisy outside the bounds: {outside:?}; median volume error {:.4}",
        common::median(rows.iter().map(|r| r.volume.abs()).collect())
    );
    assert!(rows.iter().all(|r| r.closed));
    // The walls of the shape sorter and the servo horn are 4 noise deviations thick (0.5 % of
    // the object's size), the mug's and the differential carrier's 8: their two faces' noise
    // layers meet. The smoothing tells them apart (it merged them, and the four were 26 % to
    // 313 % off). It also left every mesh 0.01–0.2 deviations inside its points, which is
    // 1–3 % of most objects' volume, and the carrier's walls lost 6.3 %, until the meshes were
    // moved onto their points (`reconstruct::unbias`): median 1.9 % -> 1.2 %, the carrier
    // -3.9 %, the servo horn, whose 35 holes the noise fills, +5.7 %.
    assert!(outside.is_empty(), "{outside:?}");
    assert!(common::median(rows.iter().map(|r| r.volume.abs()).collect()) <= 0.015);
}

#[test]
fn noisy_copies_drawn_anew_keep_the_volume_within_six_percent() {
    // The method, not the one noisy draw of the dev set: two more noisy copies of every
    // object by the same recipe, one of its 2,000-point full cloud and one of 10,000 points
    // drawn from its true mesh (the holdout's full clouds have 10,000 points).
    let mut errors = Vec::new();
    let mut outside = Vec::new();
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        let dev_full = common::cloud(&format!("objects/{id}/full.ply"));
        let dense = surface_sample(&common::true_mesh(id), 10_000, 7).unwrap();
        for (full, seed) in [(&dev_full, 1000), (&dense, 1001)] {
            let n = full.len();
            let cloud = common::noisy_copy(full, diagonal, seed);
            let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new())
                .unwrap_or_else(|e| panic!("noisy copy of {n} points of {id}: {e}"));
            let row = Row::new(id, &analysis, object);
            assert!(row.closed, "noisy copy of {n} points of {id}");
            if !(row.confidence >= 0.90 && row.volume.abs() <= 0.06) {
                outside.push(format!("{id}/{n} {:+.3}", row.volume));
            }
            errors.push(row.volume.abs());
        }
    }
    let median_error = common::median(errors);
    eprintln!(
        "noisy copies outside the bounds: {} of 60 {outside:?}; median volume error {median_error:.4}",
        outside.len()
    );
    // Outside: copies of the objects whose walls are 4–8 noise deviations thick (see the test
    // above); before their faces were told apart, both copies of all four (8 of 60). The
    // median fell from 1.5 % to 0.5 % when the meshes were moved onto their points.
    assert!(outside.len() <= 2, "{outside:?}");
    assert!(median_error <= 0.01);
}

#[test]
fn dense_noisy_clouds_of_thin_walls_keep_the_volume_within_six_percent() {
    // The holdout's noisy clouds have 10,000 points: smoothed on all of them, the 2,000
    // samples' walls come out as thin as they are. Three fresh copies of each of the three
    // thin-walled objects (walls and bars 3 to 6 noise deviations thick), here within 2.0 %
    // (5.4 % before the meshes were moved onto their points).
    // Smoothed among the samples, as the dev set's 2,000-point clouds are, about half of such
    // copies were outside 6 %, here 7 of 9: carrier -11.2 / -8.0 / -8.1 %, servo horn
    // +14.9 / +8.1 / +12.0 %, shape sorter +3.0 / +6.3 / +5.3 %.
    let mut outside = Vec::new();
    for id in ["diff_carrier", "servo_horn", "shape_sorter"] {
        let object = common::object(id);
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        let mesh = common::true_mesh(id);
        for copy in 0..3 {
            let full = surface_sample(&mesh, 10_000, 60 + copy).unwrap();
            let cloud = common::noisy_copy(&full, diagonal, 70 + copy);
            let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
            let row = Row::new(id, &analysis, object);
            eprintln!("{id}/{copy}: volume {:+.4}", row.volume);
            assert!(row.closed, "{id}/{copy}");
            if !(row.confidence >= 0.90 && row.volume.abs() <= 0.06) {
                outside.push(format!("{id}/{copy} {:+.3}", row.volume));
            }
        }
    }
    assert!(outside.is_empty(), "{outside:?}");
}

#[test]
fn heavier_noise_is_smoothed_on_more_neighbours() {
    // Noise of 0.75 % of the diagonal, half again the dev set's, on 10,000-point samples (and
    // 2 % outliers): the samples' sixteen neighbours left a residual the crust took for the
    // surface, and these five lost 20-73 % of their volume (teddy -35.5 %, domino -19.9 %,
    // traffic cone -37.7 %, random_521 -36.8 %, random_639 -72.6 %). Smoothed again on more
    // neighbours, as the noise the smoothing measures asks (`cloud::smooth_at_spacing`), all
    // 30 objects are within 6 % (`cargo run --release --example noise_levels`).
    for id in [
        "teddy",
        "domino",
        "traffic_cone",
        "random_521",
        "random_639",
    ] {
        let object = common::object(id);
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        let sample = surface_sample(&common::true_mesh(id), 10_000, 200).unwrap();
        let noisy = common::with_noise(&sample, 0.0075 * diagonal, 3);
        let cloud = common::with_outliers(&noisy, 0.02, 5);
        let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
        let row = Row::new(id, &analysis, object);
        eprintln!(
            "{id}, noise 0.75 % of the diagonal: volume {:+.4}",
            row.volume
        );
        assert!(
            row.closed && row.volume.abs() <= 0.06,
            "{id}: {:+.4}",
            row.volume
        );
    }
}

#[test]
fn sparse_clouds_give_closed_meshes_within_ten_percent() {
    let rows = table("sparse");
    let outside: Vec<&str> = rows
        .iter()
        .filter(|r| !(r.closed && r.volume.abs() <= 0.10))
        .map(|r| r.id.as_str())
        .collect();
    eprintln!("sparse outside the bounds: {outside:?}");
    assert!(rows.iter().all(|r| r.closed));
    // Every object within 10 % since the normals outweigh the balls in the labelling: the
    // thin walls of the shape sorter and the servo horn, which balls reach through, swelled by
    // 10–15 % on most 800-point samples before (`cargo run --release --example holdout_sizes
    // sparse`: 5 of 90 outside, now 1) and swell by 8–9 % here.
    assert!(outside.is_empty(), "{outside:?}");
}

#[test]
fn single_views_give_a_closed_mesh_or_a_typed_error() {
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        // The dev set's view (1,000 points), and one at the holdout's size (5,000) drawn from
        // the true mesh by the same recipe.
        let dev = common::cloud(&format!("objects/{id}/view.ply"));
        let holdout = common::single_view(&common::true_mesh(id), 5_000, 500);
        for (cloud, size) in [(dev, "dev"), (holdout, "5,000-point")] {
            match analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()) {
                Ok(analysis) => {
                    assert!(analysis.mesh.topology().is_closed_manifold(), "{id} {size}")
                }
                Err(e) => eprintln!("{size} view {id}: {e} ({})", e.code()),
            }
        }
    }
}

#[test]
fn normals_facing_inward_are_turned_and_normals_of_mixed_signs_replaced() {
    // Taken as given, inward normals left these meshes refused (confidence 0.005–0.82), and
    // normals of random sign refused or wrong (the servo horn +267 %).
    for id in ["prim_box", "duck", "bunny", "servo_horn"] {
        let full = common::cloud(&format!("objects/{id}/full.ply"));
        let normals = full.normals().unwrap();
        let inward = normals.iter().map(|n| -n).collect();
        let mixed = (normals.iter().enumerate())
            .map(|(i, n)| if i % 3 == 0 { -n } else { *n })
            .collect();
        let volume = common::object(id)["volume"].as_f64().unwrap();
        for (normals, made) in [(inward, "flipped"), (mixed, "estimated")] {
            let cloud = PointCloud::new(full.points().to_vec(), Some(normals)).unwrap();
            let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
            let object = analysis.object;
            assert_eq!(serde_json::to_value(object.normals).unwrap(), made, "{id}");
            let error = object.volume / volume - 1.0;
            assert!(error.abs() <= 0.03, "{id}, normals {made}: {error:+.4}");
        }
    }
}

#[test]
fn a_part_sampled_more_sparsely_is_not_taken_for_outliers() {
    // 20,000-point samples with the half beyond the median x kept at 1 point in 20 (a merged
    // scan, one view from far away): the paper's denoising rule alone took much of that half
    // for isolated, leaving the duck at -7.6 % and the box at -23.5 %.
    for id in ["duck", "prim_box"] {
        let sample = surface_sample(&common::true_mesh(id), 20_000, 8).unwrap();
        let mut xs: Vec<f64> = sample.points().iter().map(|p| p.x).collect();
        xs.sort_by(f64::total_cmp);
        let median = xs[xs.len() / 2];
        let kept: Vec<usize> = (0..sample.len())
            .filter(|&i| sample.points()[i].x < median || i % 20 == 0)
            .collect();
        let cloud = sample.select(&kept);
        let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
        let error = analysis.object.volume / common::object(id)["volume"].as_f64().unwrap() - 1.0;
        assert!(
            error.abs() <= 0.05,
            "{id}, half sampled at 1 in 20: {error:+.4}"
        );
    }
}

#[test]
fn outliers_among_clean_points_are_isolated_and_the_volume_kept() {
    // The dev set's full clouds with outliers uniform in the bounding box enlarged by a quarter
    // on every side, as its noisy clouds have them: 10 % with (random) normals, 5 % without.
    // The paper's rule alone kept those a few spacings off the surface, and a clean cloud is
    // meshed as it is: 13 and 8 of 30 objects outside 3 % (2 %: 1 and 1; 5 % with normals:
    // 2; 10 % without: 23). Isolated by their neighbours' sums too (`cloud/denoise.rs`): 2
    // and 3 (2 %: 1 and 1; 5 % with normals: 1; 10 % without: 5): the shape sorter and the
    // servo horn (+6.1 and +5.2 %), and the mug, the shape sorter and the xarm link (+3.2,
    // +4.1 and -8.0 %).
    for (fraction, with_normals, bound) in [(0.10, true, 2), (0.05, false, 3)] {
        let mut outside = Vec::new();
        for object in common::objects() {
            let id = object["id"].as_str().unwrap();
            let full = common::cloud(object["clouds"]["full"]["ply"].as_str().unwrap());
            let full = match with_normals {
                true => full,
                false => PointCloud::new(full.points().to_vec(), None).unwrap(),
            };
            let cloud = common::with_outliers(&full, fraction, 80);
            let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new());
            let error = analysis.map_or(f64::NAN, |a| {
                a.object.volume / object["volume"].as_f64().unwrap() - 1.0
            });
            if error.is_nan() || error.abs() > 0.03 {
                outside.push(format!("{id} {error:+.3}"));
            }
        }
        eprintln!("{fraction} outliers, normals {with_normals}: outside 3 % {outside:?}");
        assert!(outside.len() <= bound, "{outside:?}");
    }
}

#[test]
fn clouds_on_a_coarse_grid_are_smoothed_and_keep_the_volume() {
    // 10,000-point samples rounded to a grid of 0.7 (without normals) or 1.0 (with) of the
    // decimation radius: taken for clean, the first five lost 8–30 % of their volume, and the
    // two with normals fell outside 3 % (`cargo run --release --example quantized_clouds`).
    let cases = [
        ("prim_box", 0.7, false),
        ("teddy", 0.7, false),
        ("bunny", 0.7, false),
        ("toy_prism", 0.7, false),
        ("random_521", 0.7, false),
        ("prim_capsule", 1.0, true),
        ("prim_torus", 1.0, true),
    ];
    for (id, fraction, with_normals) in cases {
        let sample = surface_sample(&common::true_mesh(id), 10_000, 3).unwrap();
        let area = graspd::geometry::convex_hull(sample.points())
            .unwrap()
            .surface_area();
        let step = fraction * (area / (2.43 * 2000.0)).sqrt();
        let points = (sample.points().iter())
            .map(|p| p.map(|x| (x / step).round() * step))
            .collect();
        let normals = with_normals.then(|| sample.normals().unwrap().to_vec());
        let cloud = PointCloud::new(points, normals).unwrap();
        let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
        let error = analysis.object.volume / common::object(id)["volume"].as_f64().unwrap() - 1.0;
        assert!(error.abs() <= 0.03, "{id} on a grid of {step}: {error:+.4}");
    }
}

/// `p_rescan = s R p_object + t`, from the rescan's record.
fn transform(rescan: &Value) -> (f64, nalgebra::Matrix3<f64>, Vector) {
    let t = &rescan["transform"];
    let rows: Vec<Vec<f64>> = t["rotation"]
        .as_array()
        .unwrap()
        .iter()
        .map(common::numbers)
        .collect();
    let rotation = nalgebra::Matrix3::from_fn(|i, j| rows[i][j]);
    let translation = common::numbers(&t["translation"]);
    (
        t["scale"].as_f64().unwrap(),
        rotation,
        Vector::new(translation[0], translation[1], translation[2]),
    )
}

#[test]
fn rescans_scale_the_volume_by_the_cube_and_follow_the_rotation() {
    let mut worst_volume: f64 = 0.0;
    let mut worst_com: f64 = 0.0;
    let mut off: Vec<String> = Vec::new();
    for rescan in common::rescans() {
        let id = rescan["id"].as_str().unwrap();
        let object = common::object(rescan["source_object"].as_str().unwrap());
        let (scale, rotation, translation) = transform(rescan);
        let original = analyze(
            &common::cloud(object["clouds"]["full"]["ply"].as_str().unwrap()),
            &AnalyzeOptions::default(),
            &Cancel::new(),
        )
        .unwrap();
        let moved = analyze(
            &common::cloud(rescan["ply"].as_str().unwrap()),
            &AnalyzeOptions::default(),
            &Cancel::new(),
        )
        .unwrap();
        let volume_ratio = moved.object.volume / (original.object.volume * scale.powi(3));
        let expected_com =
            rotation * Vector::from(original.object.center_of_mass) * scale + translation;
        let diagonal = rescan["bounding_box"]["diagonal"].as_f64().unwrap();
        let com_error =
            (Vector::from(moved.object.center_of_mass) - expected_com).norm() / diagonal;
        worst_volume = worst_volume.max((volume_ratio - 1.0).abs());
        worst_com = worst_com.max(com_error);
        if (volume_ratio - 1.0).abs() >= 0.06 {
            off.push(format!("{id} volume ratio {volume_ratio:.3}"));
        }
        // The rescan's own true volume too: a ratio can hide an error the original shares.
        let truth_error = moved.object.volume / rescan["volume"].as_f64().unwrap() - 1.0;
        if truth_error.abs() >= 0.06 {
            off.push(format!("{id} volume against its truth {truth_error:+.3}"));
        }
        if com_error >= 0.01 {
            off.push(format!("{id} centre of mass {com_error:.4}"));
            continue;
        }
        // Principal axes follow the rotation wherever the moment of an axis is set apart from
        // the other two (by 10 %, in both analyses): nearly equal moments leave their axes
        // free to turn.
        let apart = |moments: [f64; 3], k: usize| {
            (0..3)
                .filter(|&j| j != k)
                .all(|j| (moments[k] - moments[j]).abs() > 0.1 * moments[k].max(moments[j]))
        };
        for k in 0..3 {
            if apart(original.mass.principal_moments, k) && apart(moved.mass.principal_moments, k) {
                let expected = rotation * Vector::from(original.object.principal_axes[k]);
                let got = Vector::from(moved.object.principal_axes[k]);
                assert!(
                    expected.dot(&got).abs() > 0.95,
                    "{id}: axis {k} {got:?} vs {expected:?}"
                );
            }
        }
    }
    // Every rescan within both bounds but one. The thin walls at 1,500 points without normals
    // (the shape sorter's, the differential carrier's, the servo horn's) swelled 7 of them by
    // 9–16 % before their faces were told apart by the points' tangent planes
    // (`cloud/orient.rs`). One still swells: servo_horn_r1, by 8.7 % of the truth. Its full
    // cloud's volume, with normals, was 2.9 % too large until the normals outweighed the balls
    // in the labelling (`ReconstructOptions::guide_weight`), which hid the rescan's error.
    let rescans_off: BTreeSet<&str> = off.iter().filter_map(|o| o.split(' ').next()).collect();
    eprintln!("rescans off: {} {off:?}", rescans_off.len());
    assert!(rescans_off.len() <= 1, "{off:?}");
    eprintln!(
        "rescans: worst volume deviation from s³ {worst_volume:.4}, worst centre of mass {worst_com:.4} of the diagonal"
    );
}

#[test]
fn dense_clouds_have_the_true_hull() {
    // The holdout's full clouds have 10,000 points: at that density too the hull is within the
    // issue's 2 % for the shapes whose plain 2,000-point hulls were not (teddy, bunny, the
    // shapes made of convex pieces).
    for id in [
        "teddy",
        "bunny",
        "random_352",
        "random_306",
        "random_582",
        "random_521",
        "random_640",
        "random_946",
        "random_159",
    ] {
        let truth = common::object(id);
        let cloud = graspd::geometry::surface_sample(&common::true_mesh(id), 10_000, 1).unwrap();
        let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
        let row = Row::new(id, &analysis, truth);
        eprintln!(
            "dense {id:12} volume {:+.4} hull {:+.4} convexity {:+.4}",
            row.volume, row.hull, row.convexity
        );
        assert!(
            row.within_full_bounds(),
            "{id}: volume {:+.4} hull {:+.4}",
            row.volume,
            row.hull
        );
    }
}

#[test]
fn the_widened_hull_of_ten_thousand_points_comes_closer_to_the_truth() {
    // At the size `analyze` is given at most (`max_points`), on dev meshes from the coarse
    // shapes made of convex pieces to the finely tessellated smooth ones (the most hull
    // vertices). Its cost is measured by `cargo bench --bench analyze -- hull`.
    eprintln!("10,000 points: id, hull vertices, plain hull error, widened hull error");
    for id in [
        "bunny",
        "teddy",
        "random_640",
        "duck",
        "prim_torus",
        "prim_sphere",
    ] {
        let truth = common::object(id)["convex_hull_volume"].as_f64().unwrap();
        let cloud = surface_sample(&common::true_mesh(id), 10_000, 1).unwrap();
        let error = |mesh| MassProperties::of(mesh).unwrap().volume / truth - 1.0;
        let (plain, sources) = convex_hull_with_sources(cloud.points()).unwrap();
        let widened = normal_hull(&cloud, &plain, &sources, &NormalHullOptions::default());
        eprintln!(
            "{id:12} {:5} {:+.4} {:+.4}",
            plain.vertices.len(),
            error(&plain),
            error(&widened)
        );
        assert!(
            error(&widened).abs() <= 0.005,
            "{id}: {:+.4}",
            error(&widened)
        );
        assert!(error(&widened).abs() <= error(&plain).abs(), "{id}");
    }
}
