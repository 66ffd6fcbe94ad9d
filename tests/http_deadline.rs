//! Deadlines and cancellation over HTTP: planning past the deadline gets 503 within
//! deadline + 100 ms and frees its worker; a client that goes away cancels its work.
//!
//! Alone in its binary so that no other test's work competes for the two cores while the
//! times are measured.

mod http_support;

use std::time::{Duration, Instant};

use http_support::{TestServer, dense_torus, error_code};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn planning_past_the_deadline_gets_503_in_time_and_frees_the_pool() {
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

    let deadline = Duration::from_millis(40);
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
    for _ in 0..3 {
        let started = Instant::now();
        let response = server
            .post("/v1/analyze", "application/x-ply", torus.clone())
            .await;
        let answered = started.elapsed();
        let (code, _) = error_code("POST", "/v1/analyze", response, 503).await;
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
        let response = server
            .post(
                "/v1/analyze",
                "application/json",
                br#"{"points": []}"#.to_vec(),
            )
            .await;
        assert_eq!(
            error_code("POST", "/v1/analyze", response, 422).await.0,
            "empty_cloud"
        );
    }
    assert_eq!(
        server
            .metric("graspd_rejections_total{reason=\"deadline\"}")
            .await,
        3.0
    );
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_goes_away_cancels_its_work() {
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
