//! Issue 27: at the default settings a burst the deadline can absorb is served; only what
//! could not be served within the deadline gets 503, with `Retry-After` the expected wait.

mod http_support;

use std::sync::Arc;
use std::time::{Duration, Instant};

use graspd::app::ServeConfig;
use http_support::{TestServer, data_file, error_code};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_burst_of_64_requests_from_32_clients_is_served_within_the_deadline_at_the_defaults() {
    let server = Arc::new(
        TestServer::start(|c| {
            // The defaults, as `graspd serve` with no flags has them.
            let defaults = ServeConfig::new(c.listen, c.database.clone());
            c.workers = defaults.workers;
            c.queue = defaults.queue;
            c.deadline = defaults.deadline;
        })
        .await,
    );
    let deadline = Duration::from_secs(30);
    let cloud = Arc::new(data_file("objects/prim_sphere/full.ply"));
    let started = Instant::now();
    let clients: Vec<_> = (0..32)
        .map(|_| {
            let (server, cloud) = (server.clone(), cloud.clone());
            tokio::spawn(async move {
                let mut answers = Vec::new();
                for _ in 0..2 {
                    let sent = Instant::now();
                    let response = server
                        .post("/v1/analyze", "application/x-ply", cloud.to_vec())
                        .await;
                    let status = response.status().as_u16();
                    let retry = response
                        .headers()
                        .get("retry-after")
                        .map(|v| v.to_str().unwrap().parse::<u64>().unwrap());
                    if status == 503 {
                        let (code, _) = error_code("POST", "/v1/analyze", response, 503).await;
                        assert_eq!(code, "overloaded");
                    }
                    answers.push((status, sent.elapsed(), retry));
                }
                answers
            })
        })
        .collect();
    let mut answers = Vec::new();
    for client in clients {
        answers.extend(client.await.unwrap());
    }
    let served = answers
        .iter()
        .filter(|(status, took, _)| *status == 200 && *took <= deadline)
        .count();
    let slowest = answers.iter().map(|a| a.1).max().unwrap();
    println!(
        "64 requests from 32 clients: {served} answered 200 within the deadline, the slowest after {slowest:?}, all in {:?}",
        started.elapsed()
    );
    assert!(served * 100 >= 95 * answers.len(), "{answers:?}");
    for (status, _, retry) in &answers {
        match status {
            200 => {}
            503 => assert!(retry.is_some_and(|s| s >= 1), "503 without Retry-After"),
            other => panic!("answer {other}"),
        }
    }
    Arc::try_unwrap(server)
        .ok()
        .expect("clients done")
        .stop()
        .await;
}
