//! Deadlines and cancellation over HTTP: planning past the deadline gets 503 within
//! deadline + 100 ms and frees its worker, whether the deadline falls in the analysis or in
//! the triplet search; a client that goes away cancels its work.
//!
//! Alone in its binary, and its tests one at a time, so that no other test's work competes
//! for the two cores while the times are measured.

mod http_support;

use std::time::{Duration, Instant};

use http_support::{TestServer, data_file, dense_torus, error_code};
use tokio::sync::{Mutex, MutexGuard};

/// Taken by every test for its whole run: the times they measure assume the cores are theirs.
async fn alone() -> MutexGuard<'static, ()> {
    static CORES: Mutex<()> = Mutex::const_new(());
    CORES.lock().await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn planning_past_the_deadline_gets_503_in_time_and_frees_the_pool() {
    let _alone = alone().await;
    let torus = dense_torus();
    // How long the work takes without a deadline, for the record.
    let unhurried = TestServer::start(|_| {}).await;
    let started = Instant::now();
    let response = unhurried
        .post("/v1/analyze", "application/x-ply", torus.clone())
        .await;
    let full = started.elapsed();
    let body: serde_json::Value = response.json().await.unwrap();
    eprintln!(
        "dense torus analysis: {full:?}, stages {}",
        body["timings_ms"]
    );
    unhurried.stop().await;

    let deadline = Duration::from_millis(25);
    assert!(
        full > deadline * 3,
        "the work must outlast the deadline: {full:?}"
    );
    let server = TestServer::start(|c| {
        c.workers = 1;
        c.queue = 0;
        c.deadline = deadline;
    })
    .await;
    three_deadline_misses(&server, "/v1/analyze", "/v1/analyze", &torus, deadline).await;
    server.stop().await;
}

/// Issue 6: a deadline that passes while the triplet search runs (100,000 samples with no
/// early stop, on a 2,000-point dev cloud) cancels the search: 503 in time, worker free.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_deadline_that_passes_in_the_triplet_search_gets_503_in_time_and_frees_the_pool() {
    let _alone = alone().await;
    let duck = data_file("objects/duck/full.ply");
    let long_search = "/v1/grasp?samples=100000&threshold=inf&learn=false";
    // How long the request takes to reach the search (the whole analysis, and one sample),
    // and how long 400 samples of the search take, for choosing a deadline in the search. One
    // sample may form no triplet (422 `no_grasp`); it has reached the search all the same.
    let unhurried = TestServer::start(|_| {}).await;
    let mut to_search = Duration::ZERO;
    for _ in 0..3 {
        let started = Instant::now();
        let response = unhurried
            .post(
                "/v1/grasp?samples=1&threshold=inf&learn=false",
                "application/x-ply",
                duck.clone(),
            )
            .await;
        if response.status() != 200 {
            assert_eq!(response.status(), 422);
            let body: serde_json::Value = response.json().await.unwrap();
            assert_eq!(body["error"]["code"], "no_grasp", "{body}");
        }
        to_search = to_search.max(started.elapsed());
    }
    let response = unhurried
        .post(
            "/v1/grasp?samples=400&threshold=inf&learn=false",
            "application/x-ply",
            duck.clone(),
        )
        .await;
    let body: serde_json::Value = response.json().await.unwrap();
    let per_400 = Duration::from_secs_f64(body["timings_ms"]["grasp"].as_f64().unwrap() / 1e3);
    unhurried.stop().await;

    // Half as long again as the slowest way to the search (100 ms more at least), so that the
    // analysis is over when the deadline passes even on a loaded machine; the 100,000 samples
    // (250 × 400) must run on past the deadline by 100 ms at least. The deadline does not
    // depend on the estimate of the search, which overstates a long search's time.
    let search = per_400 * 250;
    let deadline = to_search
        .mul_f64(1.5)
        .max(to_search + Duration::from_millis(100));
    eprintln!(
        "duck: search reached after {to_search:?}, 100,000 samples ≈ {search:?}; deadline {deadline:?}"
    );
    assert!(
        to_search + search > deadline + Duration::from_millis(100),
        "the search must outlast the deadline: {search:?} of search, deadline {deadline:?}"
    );
    let server = TestServer::start(|c| {
        c.workers = 1;
        c.queue = 0;
        c.deadline = deadline;
    })
    .await;
    three_deadline_misses(&server, "/v1/grasp", long_search, &duck, deadline).await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_goes_away_cancels_its_work() {
    let _alone = alone().await;
    let server = TestServer::start(|c| {
        c.workers = 1;
        c.queue = 0;
    })
    .await;
    let request = server
        .client
        .post(server.url("/v1/analyze"))
        .header("content-type", "application/x-ply")
        .body(dense_torus())
        .send();
    let client = tokio::spawn(request);
    let started = Instant::now();
    while server.metric("graspd_in_flight").await < 1.0 {
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "the work never started"
        );
        tokio::time::sleep(Duration::from_millis(2)).await;
    }
    // The client gives up: its connection closes with the work half done.
    client.abort();
    let freed = server.wait_until_idle(Duration::from_secs(2)).await;
    eprintln!("client gone; worker free {freed:?} later");
    assert!(
        freed < Duration::from_millis(300),
        "work went on {freed:?} after the client left"
    );
    assert_eq!(
        server
            .metric("graspd_rejections_total{reason=\"client_gone\"}")
            .await,
        1.0
    );
    assert_eq!(server.get("/healthz").await.status(), 200);
    server.stop().await;
}

/// Three requests of `path` with `body`, each over the `deadline`: each a 503
/// `deadline_exceeded` within deadline + 100 ms, the worker free again right after (a quick
/// request to `route` is admitted), and the three counted.
async fn three_deadline_misses(
    server: &TestServer,
    route: &str,
    path: &str,
    body: &[u8],
    deadline: Duration,
) {
    for _ in 0..3 {
        let started = Instant::now();
        let response = server.post(path, "application/x-ply", body.to_vec()).await;
        let answered = started.elapsed();
        let (code, _) = error_code("POST", route, response, 503).await;
        assert_eq!(code, "deadline_exceeded");
        assert!(
            answered < deadline + Duration::from_millis(100),
            "503 after {answered:?}"
        );
        // The worker stops at the planner's next check and gives its place back.
        let freed = server.wait_until_idle(Duration::from_secs(2)).await;
        eprintln!("503 after {answered:?}; worker free {freed:?} later");
        assert!(
            freed < Duration::from_millis(300),
            "worker still busy {freed:?} after the 503"
        );
        // Free: with one worker and no queue, a quick request is admitted (and refused for
        // what it is, not for a busy server).
        let quick = match route {
            "/v1/grasp" => "/v1/grasp?learn=false",
            other => other,
        };
        let empty = br#"{"points": []}"#.to_vec();
        let response = server.post(quick, "application/json", empty).await;
        assert_eq!(
            error_code("POST", route, response, 422).await.0,
            "empty_cloud"
        );
    }
    assert_eq!(
        server
            .metric("graspd_rejections_total{reason=\"deadline\"}")
            .await,
        3.0
    );
}
