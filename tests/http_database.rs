//! The database of `graspd serve`: a SQLite file created and migrated on first start, in WAL
//! mode, kept as it is by a restart; `/readyz` reads it.

mod http_support;

use std::str::FromStr;

use http_support::TestServer;
use sqlx::sqlite::SqliteConnectOptions;
use sqlx::{ConnectOptions, Connection};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_database_is_created_migrated_in_wal_mode_and_survives_a_restart() {
    let server = TestServer::start(|_| {}).await;
    let path = server.dir.path().join("graspd.db");
    assert!(path.exists(), "database file created on first start");
    let ready: serde_json::Value = server.get("/readyz").await.json().await.unwrap();
    assert_eq!(
        ready["migrations"], 4,
        "the instance and experience tables, the experience's gripper column, and the keys, \
         audit events and failure reporters"
    );

    let mut connection = SqliteConnectOptions::from_str("sqlite:")
        .unwrap()
        .filename(&path)
        .connect()
        .await
        .unwrap();
    let (mode,): (String,) = sqlx::query_as("PRAGMA journal_mode")
        .fetch_one(&mut connection)
        .await
        .unwrap();
    assert_eq!(mode, "wal");
    connection.close().await.unwrap();

    // A second server on the same file finds it migrated and leaves it as it was.
    let dir = server.dir.path().to_path_buf();
    let config_path = path.clone();
    let second = graspd::app::Application::build({
        let mut config = graspd::app::ServeConfig::new(([127, 0, 0, 1], 0).into(), config_path);
        config.workers = 1;
        config
    })
    .await
    .expect("restart on the same file");
    drop(second);
    let again: serde_json::Value = server.get("/readyz").await.json().await.unwrap();
    assert_eq!(again, ready);
    assert!(dir.join("graspd.db").exists());
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_database_that_cannot_be_opened_is_a_start_error() {
    let dir = tempfile::tempdir().unwrap();
    let config = graspd::app::ServeConfig::new(
        ([127, 0, 0, 1], 0).into(),
        dir.path().join("missing/dir/graspd.db"),
    );
    let error = graspd::app::Application::build(config).await.unwrap_err();
    assert!(
        error.to_string().starts_with("opening database "),
        "{error}"
    );
}
