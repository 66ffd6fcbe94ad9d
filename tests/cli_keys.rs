//! Issue 27: `graspd keys create|list|revoke` on a database, and its refusals.

use std::process::{Command, Output};

use serde_json::Value;

fn graspd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args(args)
        .env_remove("GRASPD_DB")
        .output()
        .expect("graspd runs")
}

fn json(output: &Output) -> Value {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("JSON on stdout")
}

/// A failed command: non-zero, nothing on stdout, one line on stderr.
fn refusal(output: &Output) -> String {
    assert!(!output.status.success());
    assert!(output.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&output.stderr)
        .trim_end()
        .to_string();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    stderr
}

#[test]
fn a_key_is_made_listed_without_its_token_and_revoked() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("keys.db");
    let db = db.to_str().unwrap();
    let created = json(&graspd(&[
        "keys",
        "create",
        "--scopes",
        "plan,report",
        "--robot",
        "arm-3",
        "--expires-in-days",
        "30",
        "--rate",
        "5",
        "--name",
        "arm three",
        "--db",
        db,
    ]));
    let token = created["token"].as_str().unwrap();
    assert!(
        token.starts_with(&format!("gsk_{}_", created["id"])),
        "{created}"
    );
    assert_eq!(created["scopes"], serde_json::json!(["plan", "report"]));
    assert_eq!(created["robot_id"], "arm-3");
    assert_eq!(created["rate"], 5.0);
    assert!(created["expires_at"].as_str().unwrap().ends_with('Z'));

    let listed = graspd(&["keys", "list", "--db", db]);
    let text = String::from_utf8_lossy(&listed.stdout).to_string();
    assert!(
        !text.contains(token) && !text.contains(&token[10..]),
        "the token is shown once"
    );
    let keys = json(&listed);
    assert_eq!(keys[0]["state"], "active");
    assert_eq!(keys[0]["name"], "arm three");

    let id = created["id"].to_string();
    assert_eq!(
        json(&graspd(&["keys", "revoke", &id, "--db", db]))["revoked"],
        true
    );
    assert_eq!(
        json(&graspd(&["keys", "list", "--db", db]))[0]["state"],
        "revoked"
    );
    let again = json(&graspd(&["keys", "revoke", &id, "--db", db]));
    assert!(again["already_revoked_at"].is_string());
}

#[test]
fn unknown_scopes_bad_limits_and_unknown_ids_are_one_line_errors() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("keys.db");
    let db = db.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (
            &["keys", "create", "--scopes", "plan,write", "--db", db],
            "unknown scope 'write'",
        ),
        (
            &[
                "keys", "create", "--scopes", "read", "--rate", "0", "--db", db,
            ],
            "--rate",
        ),
        (
            &[
                "keys",
                "create",
                "--scopes",
                "read",
                "--expires-in-days",
                "0",
                "--db",
                db,
            ],
            "--expires-in-days",
        ),
        (
            &[
                "keys",
                "create",
                "--scopes",
                "read",
                "--robot",
                "has space",
                "--db",
                db,
            ],
            "--robot",
        ),
        (&["keys", "revoke", "99", "--db", db], "no key with id 99"),
    ];
    for (args, expected) in cases {
        let message = refusal(&graspd(args));
        assert!(
            message.starts_with("graspd: ") && message.contains(expected),
            "{args:?}: {message}"
        );
    }
}

#[test]
fn serve_with_auth_on_and_no_key_exits_naming_the_command_that_makes_one() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("empty.db");
    let output = graspd(&[
        "serve",
        "--listen",
        "127.0.0.1:0",
        "--auth",
        "on",
        "--db",
        db.to_str().unwrap(),
    ]);
    assert!(!output.status.success() && output.stdout.is_empty());
    // The log lines of the start come first on stderr; the error is the last line.
    let stderr = String::from_utf8_lossy(&output.stderr);
    let message = stderr.trim_end().lines().last().unwrap_or_default();
    assert!(message.starts_with("graspd: "), "{stderr}");
    assert!(
        message.contains("graspd keys create --scopes admin"),
        "{message}"
    );
}
