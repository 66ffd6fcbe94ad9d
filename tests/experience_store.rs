//! Issue 7: the experience table under load and failure — 32 concurrent clients, a restart
//! on the same file, a server killed with SIGKILL in a burst of inserts — and the outcomes
//! robots report.

mod http_support;

use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use graspd::planner::{Cancel, PlanOptions, experience_of, plan};
use http_support::{TestServer, assert_documented, data_file, object_ids};
use serde_json::{Value, json};

/// Every id in the table, through the paged listing.
async fn listed_ids(server: &TestServer) -> Vec<i64> {
    let mut ids = Vec::new();
    let mut after: Option<i64> = None;
    loop {
        let path = match after {
            Some(a) => format!("/v1/experiences?limit=7&after={a}"),
            None => "/v1/experiences?limit=7".to_string(),
        };
        let page = assert_documented("GET", "/v1/experiences", server.get(&path).await).await;
        ids.extend(
            page["experiences"]
                .as_array()
                .unwrap()
                .iter()
                .map(|e| e["id"].as_i64().unwrap()),
        );
        match page["next_after"].as_i64() {
            Some(next) => after = Some(next),
            None => return ids,
        }
    }
}

fn rescan_paths() -> Vec<String> {
    let text = std::fs::read_to_string(http_support::data_dir().join("index.json")).unwrap();
    let index: Value = serde_json::from_str(&text).unwrap();
    let rescans = index["rescans"].as_array().unwrap();
    rescans
        .iter()
        .map(|r| r["ply"].as_str().unwrap().to_string())
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn concurrent_clients_lose_and_duplicate_nothing_and_a_restart_keeps_everything() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("shared.db");
    let on_file = |config: &mut graspd::app::ServeConfig| {
        config.database = db.clone();
        config.queue = 32;
    };
    let server = TestServer::start(on_file).await;
    // Half new objects (every kind of cloud of every object, each seed a new search), half
    // rescans, interleaved.
    let objects = object_ids();
    let rescans = rescan_paths();
    let kinds = ["full", "noisy", "sparse", "view"];
    let requests: Vec<(String, u64)> = (0..300)
        .map(|i| match i % 2 {
            0 => {
                let k = i / 2;
                let id = &objects[k % objects.len()];
                (
                    format!(
                        "objects/{id}/{}.ply",
                        kinds[(k / objects.len()) % kinds.len()]
                    ),
                    k as u64,
                )
            }
            _ => (rescans[(i / 2) % rescans.len()].clone(), 0),
        })
        .collect();
    let queue = std::sync::Arc::new(std::sync::Mutex::new(requests));
    let server = std::sync::Arc::new(server);
    let clients: Vec<_> = (0..32)
        .map(|c| {
            let (queue, server) = (queue.clone(), server.clone());
            tokio::spawn(async move {
                let mut answers = Vec::new();
                loop {
                    let Some((path, seed)) = queue.lock().unwrap().pop() else {
                        return answers;
                    };
                    let response = server
                        .client
                        .post(server.url(&format!("/v1/grasp?seed={seed}")))
                        .header("content-type", "application/x-ply")
                        .header("x-robot-id", format!("robot-{c}"))
                        .body(data_file(&path))
                        .send()
                        .await
                        .expect("answered");
                    let status = response.status().as_u16();
                    let body: Value = response.json().await.expect("JSON");
                    assert!(status == 200 || status == 422, "{path}: {status} {body}");
                    answers.push((status, body));
                }
            })
        })
        .collect();
    let mut stored_ids = Vec::new();
    let (mut ok, mut known) = (0, 0);
    for client in clients {
        for (status, body) in client.await.unwrap() {
            if status != 200 {
                continue;
            }
            ok += 1;
            known += (body["case"] == "known") as usize;
            if body["stored"] == true {
                stored_ids.push(body["experience_id"].as_i64().unwrap());
            }
        }
    }
    let listed = listed_ids(&server).await;
    println!(
        "300 requests: {ok} answered 200, {known} known, {} stored, {} rows",
        stored_ids.len(),
        listed.len()
    );
    let distinct: BTreeSet<i64> = stored_ids.iter().copied().collect();
    assert_eq!(
        distinct.len(),
        stored_ids.len(),
        "two answers claim one new row"
    );
    assert_eq!(
        listed,
        distinct.iter().copied().collect::<Vec<_>>(),
        "one row per stored answer"
    );
    let Ok(server) = std::sync::Arc::try_unwrap(server) else {
        panic!("clients done")
    };
    server.stop().await;

    // Restart on the same file: every entry is there and the index finds them.
    let server = TestServer::start(on_file).await;
    assert_eq!(listed_ids(&server).await, listed);
    assert_eq!(
        server.metric("graspd_experience_entries").await as usize,
        listed.len()
    );
    let response = server
        .post(
            "/v1/grasp?learn=false",
            "application/x-ply",
            data_file("rescans/duck_r0.ply"),
        )
        .await;
    let answer = assert_documented("POST", "/v1/grasp", response).await;
    assert_eq!(answer["case"], "known", "after a restart");
    assert!(distinct.contains(&answer["experience_id"].as_i64().unwrap()));
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn outcomes_pass_a_failing_entry_over() {
    let server = TestServer::start(|_| {}).await;
    let post = |path: &'static str, query: &'static str| {
        let server = &server;
        async move {
            let response = server
                .post(
                    &format!("/v1/grasp?{query}"),
                    "application/x-ply",
                    data_file(path),
                )
                .await;
            assert_documented("POST", "/v1/grasp", response).await
        }
    };
    let first = post("objects/duck/full.ply", "").await;
    let entry = first["experience_id"].as_i64().unwrap();
    let again = post("rescans/duck_r0.ply", "learn=false").await;
    assert_eq!(
        (again["case"].as_str(), again["experience_id"].as_i64()),
        (Some("known"), Some(entry))
    );

    let outcome = |id: i64, body: Value| {
        let server = &server;
        async move {
            server
                .post(
                    &format!("/v1/experiences/{id}/outcome"),
                    "application/json",
                    body.to_string().into_bytes(),
                )
                .await
        }
    };
    for (success, passed_over) in [(true, false), (false, false), (false, false), (false, true)] {
        let response = outcome(entry, json!({ "success": success })).await;
        let e = assert_documented("POST", "/v1/experiences/{id}/outcome", response).await;
        assert_eq!(e["reliability"]["passed_over"], passed_over, "{e}");
    }
    // 1 success, 3 failures: passed over; the rescan is searched afresh and stored anew.
    let fresh = post("rescans/duck_r0.ply", "").await;
    assert_ne!(fresh["case"], "known");
    assert_eq!(fresh["stored"], true);
    let new_entry = fresh["experience_id"].as_i64().unwrap();
    assert_ne!(new_entry, entry);
    let known = post("rescans/duck_r1.ply", "learn=false").await;
    assert_eq!(
        (known["case"].as_str(), known["experience_id"].as_i64()),
        (Some("known"), Some(new_entry))
    );

    // Bad reports change nothing.
    assert_eq!(
        outcome(9999, json!({ "success": true })).await.status(),
        404
    );
    assert_eq!(
        outcome(entry, json!({ "succes": true })).await.status(),
        422
    );
    let text = server
        .post(
            &format!("/v1/experiences/{entry}/outcome"),
            "text/plain",
            b"yes".to_vec(),
        )
        .await;
    assert_eq!(text.status(), 415);
    assert_eq!(server.get("/v1/experiences/abc").await.status(), 422);
    let e = assert_documented(
        "GET",
        "/v1/experiences/{id}",
        server.get(&format!("/v1/experiences/{entry}")).await,
    )
    .await;
    assert_eq!(
        (e["successes"].as_i64(), e["failures"].as_i64()),
        (Some(1), Some(3))
    );
    server.stop().await;
}

/// A free loopback port (bound, read and released).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// `graspd serve` on `db` as a child process, once it answers `/readyz`.
async fn spawn_server(db: &Path, port: u16) -> std::process::Child {
    let child = Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args([
            "serve",
            "--listen",
            &format!("127.0.0.1:{port}"),
            "--db",
            &db.display().to_string(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("graspd starts");
    let client = reqwest::Client::new();
    let started = Instant::now();
    while client
        .get(format!("http://127.0.0.1:{port}/readyz"))
        .send()
        .await
        .map_or(true, |r| !r.status().is_success())
    {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "server did not get ready"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    child
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn a_killed_server_keeps_every_insert_it_answered() {
    // Real entries: the duck's planned grasp, its quality nudged so each line has its own
    // content hash.
    let cloud =
        graspd::io::read_cloud_file(http_support::data_dir().join("objects/duck/full.ply"), None)
            .unwrap();
    let mut options = PlanOptions::default();
    options.analyze.descriptor = Some(Default::default());
    let planned = plan(&cloud, &options, &Cancel::new()).unwrap();
    let entry = experience_of(&planned, 1.0).expect("a force-closure grasp");
    let lines: Vec<String> = (0..4000)
        .map(|i| {
            let mut e = entry.clone();
            e.quality += i as f64 * 1e-9;
            serde_json::to_string(&e).unwrap()
        })
        .collect();

    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("killed.db");
    let port = free_port();
    let mut child = spawn_server(&db, port).await;
    let lines = std::sync::Arc::new(lines);
    let answered = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let clients: Vec<_> = (0..8)
        .map(|c| {
            let (lines, answered) = (lines.clone(), answered.clone());
            tokio::spawn(async move {
                let client = reqwest::Client::new();
                for line in lines.iter().skip(c).step_by(8) {
                    let sent = client
                        .post(format!("http://127.0.0.1:{port}/v1/experiences/import"))
                        .header("content-type", "application/x-ndjson")
                        .body(line.clone())
                        .send()
                        .await;
                    let Ok(response) = sent else { return };
                    if response.status() != 200 {
                        return;
                    }
                    let Ok(report) = response.json::<Value>().await else {
                        return;
                    };
                    answered
                        .lock()
                        .unwrap()
                        .push((report["ids"][0].as_i64().unwrap(), line.clone()));
                }
            })
        })
        .collect();
    // Kill in the middle of the burst.
    while answered.lock().unwrap().len() < 200 {
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    child.kill().expect("SIGKILL");
    child.wait().unwrap();
    for client in clients {
        client.await.unwrap();
    }
    let answered = answered.lock().unwrap().clone();
    assert!(answered.len() < lines.len(), "killed during the burst");

    // Restarted on the same file: it opens, and every answered insert is there, unchanged.
    let port = free_port();
    let mut child = spawn_server(&db, port).await;
    let client = reqwest::Client::new();
    for (id, line) in &answered {
        let sent: Value = serde_json::from_str(line).unwrap();
        let stored: Value = client
            .get(format!("http://127.0.0.1:{port}/v1/experiences/{id}"))
            .send()
            .await
            .unwrap()
            .json()
            .await
            .unwrap();
        assert_eq!(stored["quality"], sent["quality"], "entry {id}");
    }
    println!(
        "{} inserts answered before SIGKILL, all present after restart",
        answered.len()
    );
    child.kill().unwrap();
    child.wait().unwrap();
}
