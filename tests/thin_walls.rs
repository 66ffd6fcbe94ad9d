//! Issue 30: thin-walled objects the dev set does not have — trays, U-channels, L-brackets,
//! T-unions of plates, spur gears — at wall (or tooth) thicknesses of 2, 4 and 8 mm, in the
//! dev set's cloud recipes (a clean 2,000-point full cloud with normals; the same noisy,
//! σ = 0.005 × the diagonal with 2 % outliers and no normals; 800 points with normals; a
//! rescan of 3,000 points without normals). The bound the issue sets: no
//! volume more than 20 % off unless the answer says the mesh is unsure
//! (`low_mesh_confidence`) or warns of it (`object.warnings`).

mod common;

use common::depth_camera::joined;
use graspd::geometry::{MassProperties, Point, PointCloud, Real, TriMesh};
use graspd::planner::{AnalyzeOptions, Cancel, analyze_shape};
use rayon::prelude::*;

fn cuboid(lo: [Real; 3], hi: [Real; 3]) -> TriMesh {
    TriMesh::cuboid(Point::from(lo), Point::from(hi))
}

/// The prism of height `h` over a polygon star-shaped about the origin (counter-clockwise),
/// its caps fanned from their centres.
fn extruded(polygon: &[(Real, Real)], h: Real) -> TriMesh {
    let n = polygon.len() as u32;
    let mut vertices = vec![Point::new(0.0, 0.0, 0.0), Point::new(0.0, 0.0, h)];
    for &(x, y) in polygon {
        vertices.extend([Point::new(x, y, 0.0), Point::new(x, y, h)]);
    }
    let (bottom, top) = (|i: u32| 2 + 2 * (i % n), |i: u32| 3 + 2 * (i % n));
    let faces = (0..n)
        .flat_map(|i| {
            [
                [0, bottom(i + 1), bottom(i)],
                [1, top(i), top(i + 1)],
                [bottom(i), bottom(i + 1), top(i + 1)],
                [bottom(i), top(i + 1), top(i)],
            ]
        })
        .collect();
    TriMesh::new(vertices, faces)
}

/// A spur gear 10 mm thick with 16 square teeth `t` wide, 10 mm tall, on a hub of radius
/// 30 mm.
fn gear(t: Real) -> TriMesh {
    let (teeth, root, tip) = (16, 0.03, 0.04);
    let pitch = std::f64::consts::TAU / teeth as Real;
    let polygon: Vec<(Real, Real)> = (0..teeth)
        .flat_map(|k| {
            let centre = k as Real * pitch;
            let at = |r: Real, side: Real| {
                let a = centre + side * (t / 2.0 / r).asin();
                (r * a.cos(), r * a.sin())
            };
            [at(root, -1.0), at(tip, -1.0), at(tip, 1.0), at(root, 1.0)]
        })
        .collect();
    extruded(&polygon, 0.01)
}

/// The families at wall thickness `t` (metres), each a union of boxes that touch and do not
/// overlap (so that its volume is the sum of theirs).
fn families(t: Real) -> Vec<(&'static str, TriMesh)> {
    let (l, w, h) = (0.12, 0.08, 0.04);
    let tray = joined(&[
        cuboid([0.0, 0.0, 0.0], [l, w, t]),
        cuboid([0.0, 0.0, t], [l, t, h]),
        cuboid([0.0, w - t, t], [l, w, h]),
        cuboid([0.0, t, t], [t, w - t, h]),
        cuboid([l - t, t, t], [l, w - t, h]),
    ]);
    let channel = joined(&[
        cuboid([0.0, 0.0, 0.0], [l, w, t]),
        cuboid([0.0, 0.0, t], [l, t, h]),
        cuboid([0.0, w - t, t], [l, w, h]),
    ]);
    let bracket = joined(&[
        cuboid([0.0, 0.0, 0.0], [l, w, t]),
        cuboid([0.0, 0.0, t], [t, w, h + 0.02]),
    ]);
    let union = joined(&[
        cuboid([0.0, 0.0, 0.0], [l, w, t]),
        cuboid([0.0, (w - t) / 2.0, t], [l, (w + t) / 2.0, h]),
    ]);
    vec![
        ("tray", tray),
        ("u-channel", channel),
        ("l-bracket", bracket),
        ("t-union", union),
        ("gear", gear(t)),
    ]
}

/// What the camera of a full scan sees: the first hits of many single views (so no point
/// lies on a face where two boxes touch), `n` in all, with the faces' normals.
fn full_cloud(mesh: &TriMesh, n: usize, seed: u64) -> PointCloud {
    let views = 20;
    let mut points = Vec::with_capacity(n);
    let mut normals = Vec::with_capacity(n);
    for k in 0..views {
        let view = common::single_view(mesh, n / views, seed * 100 + k as u64);
        points.extend_from_slice(view.points());
        normals.extend_from_slice(view.normals().expect("a view has normals"));
    }
    PointCloud::new(points, Some(normals)).unwrap()
}

#[derive(Debug)]
struct Row {
    family: &'static str,
    thickness_mm: Real,
    recipe: &'static str,
    /// The volume's relative error, the mesh confidence and the supported area; the message
    /// when the mesh was refused.
    answered: Result<(Real, Real, Real), String>,
    /// The fraction of points on thin walls (for a cloud with normals), and whether the
    /// answer warned.
    thin: Option<Real>,
    warned: bool,
}

/// Every family at every thickness in every recipe, analysed, printed as a table; the rows
/// whose volume is more than 20 % off and answered without a warning.
fn confident_misses() -> Vec<String> {
    let cases: Vec<(&'static str, Real, TriMesh)> = [0.002, 0.004, 0.008]
        .into_iter()
        .flat_map(|t| families(t).into_iter().map(move |(f, m)| (f, t, m)))
        .collect();
    let rows: Vec<Row> = cases
        .par_iter()
        .flat_map_iter(|(family, t, mesh)| {
            let truth = MassProperties::of(mesh).unwrap().volume;
            let full = full_cloud(mesh, 2_000, 1);
            let diagonal = full.bounding_box_diagonal();
            let sparse = full_cloud(mesh, 800, 2);
            let rescan = PointCloud::new(full_cloud(mesh, 3_000, 4).points().to_vec(), None);
            let recipes = [
                ("full", full.clone()),
                ("noisy", common::noisy_copy(&full, diagonal, 3)),
                ("800", sparse),
                ("rescan", rescan.unwrap()),
            ];
            recipes.into_iter().map(move |(recipe, cloud)| {
                let answer = analyze_shape(&cloud, &AnalyzeOptions::default(), &Cancel::new());
                let (thin, warned) = match &answer {
                    Ok(a) => (a.object.thin_wall_points, !a.object.warnings.is_empty()),
                    Err(_) => (None, false),
                };
                let answered = match answer {
                    Ok(a) => Ok((
                        a.object.volume / truth - 1.0,
                        a.object.mesh_confidence,
                        a.object.supported_area,
                    )),
                    Err(e) if e.code() == "low_mesh_confidence" => Err(e.to_string()),
                    Err(e) => panic!("{family} {t} {recipe}: {e}"),
                };
                Row {
                    family,
                    thickness_mm: t * 1e3,
                    recipe,
                    answered,
                    thin,
                    warned,
                }
            })
        })
        .collect();
    println!("family      wall   recipe  volume error  confidence  supported  thin walls");
    let mut failures = Vec::new();
    for r in &rows {
        let thin = match (r.thin, r.warned) {
            (Some(f), true) => format!("{f:>10.3}  warned"),
            (Some(f), false) => format!("{f:>10.3}"),
            (None, _) => format!("{:>10}", "-"),
        };
        let line = match &r.answered {
            Ok((e, c, s)) => format!("{:>+10.1} %  {c:>10.3}  {s:>9.3}  {thin}", 100.0 * e),
            Err(message) => format!("refused: {message}"),
        };
        println!(
            "{:<11} {:>2.0} mm  {:<6}  {line}",
            r.family, r.thickness_mm, r.recipe
        );
        if let Ok((e, c, _)) = r.answered
            && e.abs() > 0.20
            && !r.warned
        {
            failures.push(format!(
                "{} {} mm {}: {:+.1} % answered with confidence {c:.3}",
                r.family,
                r.thickness_mm,
                r.recipe,
                100.0 * e
            ));
        }
    }
    failures
}

/// Every volume more than 20 % off is refused (the noisy 2 mm walls and the rescanned 2 mm
/// trays and channels, for the area of their meshes that no point supports) or warned of
/// (the clean and 800-point 2 mm walls and 800-point 4 mm ones, for their points on walls
/// thinner than the sampling).
#[test]
fn a_thin_walled_volume_far_off_is_never_answered_without_a_warning() {
    let misses = confident_misses();
    assert!(misses.is_empty(), "{misses:#?}");
}

/// The clean full clouds' 2 mm walls, meshed as thin solids (inflated, then moved back onto
/// their points) with their creases put back, are within 10 % of their volumes; the
/// u-channel was +13.8 % before the thin solids, and the tray +17.2 % before the creases'
/// splits were passed over until none was left (+26.4 % without its creases).
#[test]
fn clean_two_millimetre_walls_are_meshed_as_thin_solids_within_ten_percent() {
    for (family, mesh) in families(0.002) {
        let truth = MassProperties::of(&mesh).unwrap().volume;
        let cloud = full_cloud(&mesh, 2_000, 1);
        let answer = analyze_shape(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
        let error = answer.object.volume / truth - 1.0;
        eprintln!("{family}: {:+.1} %", 100.0 * error);
        assert!(error.abs() <= 0.10, "{family}: {:+.1} %", 100.0 * error);
    }
}
