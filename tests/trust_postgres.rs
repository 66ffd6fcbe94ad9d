//! Issue 27 on PostgreSQL: keys, scopes, robot identity, outcome attribution and the audit
//! trail, with two replicas sharing one real server (`pg_support`) and auth on: what one
//! replica records, the other enforces and shows.

mod http_support;
mod pg_support;

use std::time::{Duration, Instant};

use graspd::app::open_postgres;
use graspd::experience::Database;
use graspd::trust::{AuthMode, CreatedKey, NewKey, Scopes, trust_store};
use http_support::{TestServer, assert_documented, error_code};
use pg_support::PgCluster;
use reqwest::Method;
use serde_json::{Value, json};

fn key(scopes: &str, robot: Option<&str>) -> NewKey {
    NewKey {
        name: Some(format!("test {scopes}")),
        scopes: Scopes::parse(scopes).unwrap(),
        robot_id: robot.map(str::to_string),
        expires_at: None,
        rate: None,
        burst: None,
    }
}

async fn replica(url: &str) -> TestServer {
    let url = url.to_string();
    TestServer::start(move |config| {
        config.database = url.into();
        config.workers = 1;
        config.auth = AuthMode::On;
    })
    .await
}

async fn send(
    server: &TestServer,
    method: Method,
    path: &str,
    token: Option<&str>,
    robot: Option<&str>,
    body: Option<(&str, Vec<u8>)>,
) -> reqwest::Response {
    let mut request = server.client.request(method, server.url(path));
    if let Some(token) = token {
        request = request.bearer_auth(token);
    }
    if let Some(robot) = robot {
        request = request.header("x-robot-id", robot);
    }
    if let Some((content_type, bytes)) = body {
        request = request.header("content-type", content_type).body(bytes);
    }
    request.send().await.expect("answered")
}

/// One valid export line of a made-up entry.
fn entry_line() -> String {
    let contact = |x: f64| json!({"position": [x, 0.0, 0.0], "normal": [1.0, 0.0, 0.0]});
    json!({
        "descriptor": vec![0.01; 49],
        "volume": 1.0,
        "center_of_mass": [0.0, 0.0, 0.0],
        "principal_axes": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "contacts": [contact(0.5), contact(-0.5), contact(0.1)],
        "quality": 0.2,
        "mu": 1.0,
        "planned_as": "unknown_simple",
    })
    .to_string()
}

async fn report(server: &TestServer, token: &CreatedKey, id: i64, success: bool) -> (bool, Value) {
    let body = json!({ "success": success }).to_string().into_bytes();
    let path = format!("/v1/experiences/{id}/outcome");
    let response = send(
        server,
        Method::POST,
        &path,
        Some(&token.token),
        None,
        Some(("application/json", body)),
    )
    .await;
    let entry = assert_documented("POST", "/v1/experiences/{id}/outcome", response).await;
    (
        entry["reliability"]["passed_over"].as_bool().unwrap(),
        entry,
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn keys_scopes_outcomes_and_the_audit_trail_hold_across_two_postgres_replicas() {
    let cluster = PgCluster::start();
    let url = cluster.create_database("trust");
    let pool = open_postgres(&url).await.expect("database migrated");
    let store = trust_store(&Database::Postgres(pool.clone()));
    let admin = store.create_key(key("admin", None)).await.unwrap();
    let arm1 = store
        .create_key(key("report,read", Some("arm-1")))
        .await
        .unwrap();
    let first = replica(&url).await;
    let second = replica(&url).await;

    // 401 with a challenge on both replicas for a missing or an unknown token.
    for server in [&first, &second] {
        let missing = send(server, Method::GET, "/v1/experiences", None, None, None).await;
        assert_eq!(
            missing.headers()["www-authenticate"],
            r#"Bearer realm="graspd""#
        );
        let (code, _) = error_code("GET", "/v1/experiences", missing, 401).await;
        assert_eq!(code, "missing_token");
        let made_up = format!("gsk_{}_{}", admin.id, "0".repeat(64));
        let unknown = send(
            server,
            Method::GET,
            "/v1/experiences",
            Some(&made_up),
            None,
            None,
        )
        .await;
        let (code, _) = error_code("GET", "/v1/experiences", unknown, 401).await;
        assert_eq!(code, "unknown_token");
    }
    // A key made after both started works on either within the ring's re-read on an unknown
    // id (at most every 100 ms), without waiting for the 1 s refresh.
    let arm2 = store
        .create_key(key("report,read", Some("arm-2")))
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(110)).await;
    let listed = send(
        &second,
        Method::GET,
        "/v1/experiences",
        Some(&arm2.token),
        None,
        None,
    )
    .await;
    assert_documented("GET", "/v1/experiences", listed).await;

    // 403: a missing scope, and an X-Robot-Id that contradicts the key's robot.
    let refused = send(
        &second,
        Method::DELETE,
        "/v1/experiences/1",
        Some(&arm1.token),
        None,
        None,
    )
    .await;
    let (code, _) = error_code("DELETE", "/v1/experiences/{id}", refused, 403).await;
    assert_eq!(code, "missing_scope");
    let claimed = send(
        &first,
        Method::GET,
        "/v1/experiences",
        Some(&arm1.token),
        Some("arm-2"),
        None,
    )
    .await;
    let (code, _) = error_code("GET", "/v1/experiences", claimed, 403).await;
    assert_eq!(code, "robot_mismatch");

    // An entry imported through one replica; failures of one robot through both do not pass
    // it over, a second robot's do.
    let imported = send(
        &first,
        Method::POST,
        "/v1/experiences/import",
        Some(&admin.token),
        None,
        Some(("application/x-ndjson", entry_line().into_bytes())),
    )
    .await;
    let imported = assert_documented("POST", "/v1/experiences/import", imported).await;
    let id = imported["ids"][0].as_i64().unwrap();
    for server in [&first, &second, &first, &second] {
        let (passed_over, entry) = report(server, &arm1, id, false).await;
        assert!(
            !passed_over,
            "one robot alone passed the entry over: {entry}"
        );
    }
    let (passed_over, entry) = report(&second, &arm2, id, false).await;
    assert!(passed_over, "{entry}");
    assert_eq!(entry["failures"], 5);
    // The other replica's index follows: its answer of the entry says passed over.
    let started = Instant::now();
    loop {
        let shown = send(
            &first,
            Method::GET,
            &format!("/v1/experiences/{id}"),
            Some(&admin.token),
            None,
            None,
        )
        .await;
        let shown = assert_documented("GET", "/v1/experiences/{id}", shown).await;
        if shown["reliability"]["passed_over"] == true {
            break;
        }
        assert!(started.elapsed() < Duration::from_secs(2), "{shown}");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let failure_rows: i64 =
        sqlx::query_scalar("SELECT count(*) FROM outcome_failure WHERE experience_id = $1")
            .bind(id)
            .fetch_one(&pool)
            .await
            .unwrap();
    assert_eq!(failure_rows, 2, "one row per robot");

    // Deleted through the second replica; the audit trail, read through the first, has it all.
    let deleted = send(
        &second,
        Method::DELETE,
        &format!("/v1/experiences/{id}"),
        Some(&admin.token),
        None,
        None,
    )
    .await;
    assert_eq!(deleted.status(), 204);
    let page = send(
        &first,
        Method::GET,
        "/v1/audit",
        Some(&admin.token),
        None,
        None,
    )
    .await;
    let page = assert_documented("GET", "/v1/audit", page).await;
    let actions: Vec<(&str, Option<&str>, Option<i64>)> = page["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["action"].as_str().unwrap(),
                e["target"].as_str(),
                e["key_id"].as_i64(),
            )
        })
        .collect();
    let target = format!("experience/{id}");
    let (k1, k2, k3) = (
        format!("key/{}", admin.id),
        format!("key/{}", arm1.id),
        format!("key/{}", arm2.id),
    );
    assert_eq!(
        actions,
        vec![
            ("key.create", Some(k1.as_str()), None),
            ("key.create", Some(k2.as_str()), None),
            ("key.create", Some(k3.as_str()), None),
            ("experience.import", Some("experience"), Some(admin.id)),
            (
                "experience.passed_over",
                Some(target.as_str()),
                Some(arm2.id)
            ),
            ("experience.delete", Some(target.as_str()), Some(admin.id)),
        ]
    );
    assert_eq!(page["events"][4]["robot_id"], "arm-2");

    // Revoked in the database: both replicas refuse it within the ring's refresh (1 s).
    store.revoke_key(arm2.id).await.unwrap();
    tokio::time::sleep(Duration::from_millis(1100)).await;
    for server in [&first, &second] {
        let revoked = send(
            server,
            Method::GET,
            "/v1/experiences",
            Some(&arm2.token),
            None,
            None,
        )
        .await;
        assert_eq!(
            revoked.headers()["www-authenticate"],
            r#"Bearer realm="graspd", error="invalid_token""#
        );
        let (code, _) = error_code("GET", "/v1/experiences", revoked, 401).await;
        assert_eq!(code, "revoked_key");
    }
    let rows: i64 =
        sqlx::query_scalar("SELECT count(*) FROM audit_event WHERE action = 'key.revoke'")
            .fetch_one(&pool)
            .await
            .unwrap();
    assert_eq!(rows, 1);
    first.stop().await;
    second.stop().await;
    pool.close().await;
}
