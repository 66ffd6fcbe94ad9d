//! The viewer in a real browser (issue 29): the real server on loopback, Debian's Chromium
//! headless over WebDriver. The page is given a dev cloud as a user picks one, and must show
//! the quality the API answers, draw something (the canvas is not blank), open a stored entry
//! by `?experience=ID`, and draw a 10,000-point answer fast enough to use; with auth on it
//! asks for a key and sends it (issue 27).
//!
//! Set `GRASPD_SCREENSHOT_DIR` to keep the screenshots the tests take: `docs/images/` holds
//! those of `GRASPD_SCREENSHOT_DIR=docs/images cargo test --test viewer_browser` (1280 × 800).

mod browser_support;
mod http_support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use browser_support::{Browser, luminance_deviation};
use graspd::app::open_database;
use graspd::experience::Database;
use graspd::geometry::{Point, PointCloud};
use graspd::io::{Precision, write_cloud_ply};
use graspd::trust::{AuthMode, NewKey, Scopes, trust_store};
use http_support::TestServer;
use rand::{Rng, SeedableRng};
use serde_json::Value;

/// One browser at a time: the machine has two cores, and the timing test must not share them.
static ONE_BROWSER: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());

/// A cold debug server plans a dev cloud in seconds; this is far beyond it.
const PATIENCE: Duration = Duration::from_secs(180);

fn data_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(relative)
}

fn keep_screenshot(name: &str, png: &[u8]) {
    if let Some(dir) = std::env::var_os("GRASPD_SCREENSHOT_DIR") {
        let path = Path::new(&dir).join(name);
        std::fs::write(&path, png).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

/// The luminance deviation of the canvas in a screenshot of the page.
async fn canvas_deviation(browser: &Browser, png: &[u8]) -> f64 {
    let rect = browser
        .eval(
            "const r = document.getElementById('canvas').getBoundingClientRect(); \
             return [r.x, r.y, r.width, r.height, window.devicePixelRatio || 1];",
        )
        .await;
    let v: Vec<f64> = rect
        .as_array()
        .expect("a rectangle")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect();
    luminance_deviation(png, [v[0], v[1], v[2], v[3]], v[4])
}

/// The API's own answer to what the page sends for `file` with its default settings.
async fn api_answer(server: &TestServer, file: &Path, query: &str) -> Value {
    let answer = server
        .post(
            &format!("/v1/grasp?{query}"),
            "application/x-ply",
            std::fs::read(file).expect("the dev cloud"),
        )
        .await;
    assert_eq!(answer.status(), 200);
    answer.json().await.expect("a JSON answer")
}

/// The page's default query for a grasp: the hand drawn from the answer's `hand_solids`.
const PAGE_QUERY: &str = "include=mesh,parts,hand_solids&seed=1&hand=barrett&mu=1&learn=false";

fn shown_number(text: &str) -> f64 {
    text.trim()
        .parse()
        .unwrap_or_else(|e| panic!("'{text}' is not a number: {e}"))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_picked_cloud_is_drawn_with_the_quality_the_api_answers() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    let browser = Browser::start().await;
    browser.goto(&server.url("/viewer")).await;
    browser.wait_for_state("idle", PATIENCE).await;
    let blank = browser.screenshot().await;
    assert!(
        canvas_deviation(&browser, &blank).await < 1.0,
        "an empty stage is one colour"
    );

    let file = data_path("objects/duck/full.ply");
    browser.pick_file(&file).await;
    browser.wait_for_state("shown", PATIENCE).await;

    let expected = api_answer(&server, &file, PAGE_QUERY).await;
    let quality = expected["grasp"]["quality"].as_f64().expect("quality");
    let shown = shown_number(&browser.text("#n-quality").await);
    assert!(
        (shown - quality).abs() <= 5e-5,
        "the page shows quality {shown}, the API answers {quality}"
    );
    assert_eq!(
        browser.text("#n-case").await,
        expected["case"].as_str().unwrap()
    );
    let confidence = shown_number(&browser.text("#n-mesh_confidence").await);
    let api_confidence = expected["object"]["mesh_confidence"].as_f64().unwrap();
    assert!((confidence - api_confidence).abs() <= 5e-5);
    for layer in ["points", "mesh", "parts", "contacts", "hand"] {
        let found = browser
            .eval(&format!(
                "return !!document.getElementById('layer-{layer}');"
            ))
            .await;
        assert_eq!(found, true, "a switch for the {layer} layer");
    }
    assert_eq!(
        browser
            .eval("return !!document.getElementById('layer-plane');")
            .await,
        expected.get("scene").is_some(),
        "a support-plane switch exactly when the answer has a scene"
    );
    let png = browser.screenshot().await;
    keep_screenshot("viewer_duck.png", &png);
    let deviation = canvas_deviation(&browser, &png).await;
    println!("canvas luminance deviation: {deviation:.1} (of 255)");
    assert!(
        deviation > 8.0,
        "the canvas looks blank (deviation {deviation:.2})"
    );

    browser.stop().await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_experience_query_opens_that_entry() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    let stored = api_answer(
        &server,
        &data_path("objects/mug/full.ply"),
        "seed=1&learn=true",
    )
    .await;
    let id = stored["experience_id"].as_i64().expect("a stored entry");
    let entry: Value = server
        .get(&format!("/v1/experiences/{id}"))
        .await
        .json()
        .await
        .expect("the entry");

    let browser = Browser::start().await;
    browser
        .goto(&server.url(&format!("/viewer?experience={id}")))
        .await;
    browser.wait_for_state("shown", PATIENCE).await;
    assert_eq!(browser.text("#n-experience_id").await, id.to_string());
    let shown = shown_number(&browser.text("#n-quality").await);
    let quality = entry["quality"].as_f64().unwrap();
    assert!(
        (shown - quality).abs() <= 5e-5,
        "shown {shown}, stored {quality}"
    );
    assert_eq!(
        browser.text("#n-planned_as").await,
        entry["planned_as"].as_str().unwrap()
    );
    let png = browser.screenshot().await;
    assert!(
        canvas_deviation(&browser, &png).await > 8.0,
        "the entry is drawn"
    );

    // The table view lists it, with its reliability.
    browser.click("#tab-table").await;
    let started = std::time::Instant::now();
    loop {
        let rows = browser
            .eval("return document.querySelectorAll('#experiences tbody tr').length;")
            .await;
        if rows == 1 {
            break;
        }
        assert!(
            started.elapsed() < PATIENCE,
            "the table shows {rows} rows, not 1"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let row = browser.text("#experiences tbody tr").await;
    assert!(row.starts_with(&format!("#{id}")), "row: {row}");
    browser.stop().await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_auth_on_the_page_asks_for_a_key_and_sends_it_as_a_bearer_token() {
    let _one = ONE_BROWSER.lock().await;
    // Issue 27: an admin key in the database, the server with auth on.
    let dir = tempfile::tempdir().unwrap();
    let pool = open_database(&dir.path().join("graspd.db")).await.unwrap();
    let key = NewKey {
        name: Some("viewer".into()),
        scopes: Scopes::all(),
        robot_id: None,
        expires_at: None,
        rate: None,
        burst: None,
    };
    let token = trust_store(&Database::Sqlite(pool.clone()))
        .create_key(key)
        .await
        .unwrap()
        .token;
    pool.close().await;
    let server = TestServer::start_in(dir, |c| c.auth = AuthMode::On).await;
    let stored = server
        .client
        .post(server.url("/v1/grasp?seed=1&learn=true"))
        .bearer_auth(&token)
        .header("content-type", "application/x-ply")
        .body(std::fs::read(data_path("objects/mug/full.ply")).unwrap())
        .send()
        .await
        .unwrap();
    assert_eq!(stored.status(), 200);
    let id = stored.json::<Value>().await.unwrap()["experience_id"]
        .as_i64()
        .expect("a stored entry");

    let browser = Browser::start().await;
    browser
        .goto(&server.url(&format!("/viewer?experience={id}")))
        .await;
    // The entry's route answers 401: the page opens its key dialog.
    let started = std::time::Instant::now();
    while browser
        .eval("return document.getElementById('key-dialog').open;")
        .await
        != Value::Bool(true)
    {
        assert!(started.elapsed() < PATIENCE, "no key dialog");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    browser
        .eval(&format!(
            "document.getElementById('key-input').value = {};",
            Value::String(token.clone())
        ))
        .await;
    browser.click("#key-ok").await;
    browser.wait_for_state("shown", PATIENCE).await;
    assert_eq!(browser.text("#n-experience_id").await, id.to_string());
    // Kept in memory only: nothing in the page's storage.
    let stored_items = browser
        .eval("return localStorage.length + sessionStorage.length;")
        .await;
    assert_eq!(stored_items, 0);
    browser.stop().await;
    server.stop().await;
}

/// The page at 1280 × 800 with `settings` (a script setting its controls) given `file` as a
/// user picks it, shown; and the API's own answer to the same request (`query`).
async fn shown_as_a_user_would(
    server: &TestServer,
    file: &Path,
    settings: &str,
    query: &str,
) -> (Browser, Value) {
    let browser = Browser::start().await;
    browser.goto(&server.url("/viewer")).await;
    browser.set_viewport(1280, 800).await;
    browser.wait_for_state("idle", PATIENCE).await;
    browser.eval(settings).await;
    browser.pick_file(file).await;
    browser.wait_for_state("shown", PATIENCE).await;
    let viewport = browser
        .eval("return [window.innerWidth, window.innerHeight];")
        .await;
    assert_eq!(viewport, serde_json::json!([1280, 800]), "the page's size");
    (browser, api_answer(server, file, query).await)
}

/// The canvas of `png` is not blank; the PNG is kept as `name` (docs/images/ takes these).
async fn drawn_and_kept(browser: &Browser, name: &str) {
    let png = browser.screenshot().await;
    let deviation = canvas_deviation(browser, &png).await;
    println!(
        "{name}: {} bytes, canvas luminance deviation {deviation:.1}",
        png.len()
    );
    assert!(
        deviation > 8.0,
        "{name}: the canvas looks blank ({deviation:.2})"
    );
    keep_screenshot(name, &png);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_depth_view_on_a_table_is_drawn_with_its_table_points_and_its_completion() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    // The PLY carries its camera in a `comment viewpoint` line: the page sends the bytes.
    let file = data_path("scenes/mug/view_a.ply");
    let (browser, expected) = shown_as_a_user_would(&server, &file, "", PAGE_QUERY).await;
    let completion = expected["object"]["completion"]
        .as_str()
        .expect("a completion");
    assert_ne!(completion, "none", "one view of a mug is completed");
    assert_eq!(browser.text("#n-completion").await, completion);
    assert_eq!(
        browser.text("#n-viewpoints_known").await,
        "yes",
        "the server used the file's viewpoint"
    );
    assert_eq!(
        browser.text("#n-viewpoint").await,
        "[0.427, -0.100, 0.710]",
        "the page read the camera of the file's comment"
    );
    let table = shown_number(&browser.text("#n-drawn_table").await);
    let on_plane = expected["scene"]["points_on_plane"]
        .as_f64()
        .expect("points_on_plane");
    assert!(
        table >= 0.5 * on_plane,
        "{table} points drawn as table; the server found {on_plane} on the plane"
    );
    let observed = shown_number(&browser.text("#n-observed_faces").await);
    let faces = expected["mesh"]["faces"].as_array().expect("faces").len() as f64;
    assert!(
        observed > 0.0 && observed < faces,
        "{observed} of {faces} faces observed: both kinds drawn"
    );
    for layer in ["plane", "contacts", "hand"] {
        let checked = browser
            .eval(&format!(
                "return document.getElementById('layer-{layer}').checked;"
            ))
            .await;
        assert_eq!(checked, true, "the {layer} layer is shown");
    }
    drawn_and_kept(&browser, "viewer_scene_completion.png").await;
    browser.stop().await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_complex_object_shows_the_parts_the_api_cut_it_into() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    let file = data_path("objects/diff_carrier/full.ply");
    let (browser, expected) = shown_as_a_user_would(&server, &file, "", PAGE_QUERY).await;
    assert_eq!(expected["case"], "unknown_complex");
    let parts = expected["object"]["parts"].as_u64().expect("parts");
    assert!(parts > 1, "the carrier is cut into parts");
    assert_eq!(shown_number(&browser.text("#n-parts").await), parts as f64);
    browser.click("#layer-parts").await;
    let label = browser.text("#layers label:has(#layer-parts)").await;
    assert_eq!(label, format!("parts ({parts})"));
    let mesh_shown = browser
        .eval("return document.getElementById('layer-mesh').checked;")
        .await;
    assert_eq!(mesh_shown, false, "parts replace the plain mesh");
    drawn_and_kept(&browser, "viewer_parts.png").await;
    browser.stop().await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_thin_walled_object_shows_the_warning_the_api_gives() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    // 800 points of the shape sorter: its walls are thinner than their spacing.
    let file = data_path("objects/shape_sorter/sparse.ply");
    let (browser, expected) = shown_as_a_user_would(&server, &file, "", PAGE_QUERY).await;
    let object = &expected["object"];
    let fraction = object["thin_wall_points"].as_f64().expect("measured");
    let shown = shown_number(&browser.text("#n-thin_wall_points").await);
    assert!(
        (shown - fraction).abs() <= 5e-4,
        "shown {shown}, answered {fraction}"
    );
    let warning = object["warnings"][0].as_str().expect("a thin-wall warning");
    assert!(warning.contains("thinner than"), "{warning}");
    let listed = browser.text("#warnings").await;
    assert!(listed.contains(warning), "{listed}");
    browser.stop().await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_parallel_gripper_lists_its_candidates_best_first() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    let file = data_path("objects/mug/full.ply");
    let settings = "document.getElementById('hand').value = 'parallel';                     document.getElementById('candidates').value = '10';                     document.getElementById('extra').value = 'gripper=franka_hand';";
    let query = "include=mesh,parts,hand_solids&seed=1&hand=parallel&mu=1&learn=false\
                 &candidates=10&gripper=franka_hand";
    let (browser, expected) = shown_as_a_user_would(&server, &file, settings, query).await;
    assert_eq!(expected["gripper"], "franka_hand");
    let found = expected["candidates"]["found"].as_u64().expect("found");
    assert!(found > 1, "a mug has several grasps for a Franka Hand");
    let listed = browser
        .eval("return document.querySelectorAll('#cand-list li').length;")
        .await;
    assert_eq!(listed, found, "every candidate is listed");
    assert_eq!(browser.text("#n-candidate").await, format!("1 of {found}"));
    let grasps = expected["grasps"].as_array().expect("grasps");
    let qualities: Vec<f64> = grasps
        .iter()
        .map(|g| g["quality"].as_f64().unwrap())
        .collect();
    assert!(
        qualities.windows(2).all(|w| w[0] >= w[1]),
        "best first: {qualities:?}"
    );
    let first = browser.text("#cand-list li").await;
    assert!(
        first.starts_with(&format!("q {:.4}", qualities[0])),
        "the first listed is the best: {first}"
    );
    let label = browser.text("#layers label:has(#layer-hand)").await;
    assert_eq!(label, "hand (franka_hand)");
    let warnings = browser.text("#warnings").await;
    assert!(
        !warnings.contains("hand_solids"),
        "the hand is drawn from the answer's solids: {warnings}"
    );
    // The second candidate, as a user steps to it.
    browser.click("#cand-next").await;
    let shown = shown_number(&browser.text("#n-quality").await);
    assert!(
        (shown - qualities[1]).abs() <= 5e-5,
        "shown {shown}, second {}",
        qualities[1]
    );
    browser.click("#cand-prev").await;
    browser
        .eval("document.getElementById('candidates-box').scrollIntoView();")
        .await;
    drawn_and_kept(&browser, "viewer_parallel_candidates.png").await;
    browser.stop().await;
    server.stop().await;
}

/// `n` points drawn uniformly (by area) on the surface of dev object `id`'s true mesh.
fn surface_sample(id: &str, n: usize, seed: u64) -> PointCloud {
    let mesh = graspd::io::read_mesh_file(data_path(&format!("objects/{id}/mesh.ply")), None)
        .expect("the true mesh");
    let corners = |f: &[u32; 3]| f.map(|i| mesh.vertices[i as usize]);
    let areas: Vec<f64> = mesh
        .faces
        .iter()
        .map(|f| {
            let [a, b, c] = corners(f);
            (b - a).cross(&(c - a)).norm() / 2.0
        })
        .collect();
    let total: f64 = areas.iter().sum();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let points: Vec<Point> = (0..n)
        .map(|_| {
            let mut pick = rng.random::<f64>() * total;
            let face = areas
                .iter()
                .position(|a| {
                    pick -= a;
                    pick <= 0.0
                })
                .unwrap_or(areas.len() - 1);
            let [a, b, c] = corners(&mesh.faces[face]);
            let (mut u, mut v) = (rng.random::<f64>(), rng.random::<f64>());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            a + (b - a) * u + (c - a) * v
        })
        .collect();
    PointCloud::new(points, None).expect("a cloud")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "a timing budget, not reliable on a shared machine: run alone on an idle one \
            (cargo test --test viewer_browser -- --ignored). 2026-12-23 on 2 cores at \
            1280x800: idle, first frame 0.15-0.21 s and orbit 50-59 frames/s (3 of 3 pass); \
            with a fuzzer on one core, 28-42 frames/s; with two builds besides, 15-19"]
async fn a_ten_thousand_point_answer_is_drawn_within_a_second_and_orbits_at_thirty_frames() {
    let _one = ONE_BROWSER.lock().await;
    let server = TestServer::start(|_| {}).await;
    let dir = tempfile::tempdir().expect("a directory");
    let file = dir.path().join("duck_10000.ply");
    let cloud = surface_sample("duck", 10_000, 7);
    let ply = write_cloud_ply(
        &cloud,
        graspd::io::PlyEncoding::BinaryLittleEndian,
        Precision::Single,
    );
    std::fs::write(&file, ply).expect("the cloud written");

    // On the 1280×800 screen the budget is for.
    let browser = Browser::start().await;
    browser.goto(&server.url("/viewer")).await;
    browser.set_viewport(1280, 800).await;
    browser.wait_for_state("idle", PATIENCE).await;
    browser.pick_file(&file).await;
    browser.wait_for_state("shown", PATIENCE).await;
    let render = browser.eval("return window.graspdViewer.lastRender;").await;
    println!("first render of the 10,000-point answer: {render}");
    assert_eq!(render["points"], 10_000);
    let first_frame = render["first_frame_ms"].as_f64().expect("first_frame_ms");
    let orbit = browser
        .eval_async(
            "const done = arguments[arguments.length - 1]; \
             window.graspdViewer.measureOrbit(60).then(done);",
        )
        .await;
    println!("orbit: {orbit}");
    let png = browser.screenshot().await;
    keep_screenshot("viewer_duck_10000.png", &png);
    let fps = orbit["fps"].as_f64().expect("fps");
    assert!(
        first_frame <= 1000.0,
        "first render {first_frame:.0} ms after the API answered (budget 1 s)"
    );
    assert!(fps >= 30.0, "orbit at {fps:.1} frames/s (budget 30)");
    browser.stop().await;
    server.stop().await;
}
