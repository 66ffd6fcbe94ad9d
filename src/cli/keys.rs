//! `graspd keys create|list|revoke`: the API keys in the server's database.

use std::path::PathBuf;
use std::sync::Arc;

use clap::{Args, Subcommand};
use serde_json::{Value, json};

use crate::app::{DatabaseLocation, open_database, open_postgres};
use crate::experience::Database;
use crate::trust::timestamp::unix_now;
use crate::trust::{NewKey, Revocation, Scopes, TrustError, TrustStore, trust_store};

#[derive(Debug, Args)]
pub struct KeysArgs {
    #[command(subcommand)]
    command: KeysCommand,
}

#[derive(Debug, Subcommand)]
enum KeysCommand {
    /// Make a key and print it with its token (shown this once).
    Create(CreateArgs),
    /// Print every key, without tokens.
    List(DbArg),
    /// Revoke a key: its token stops working within a second.
    Revoke(RevokeArgs),
}

#[derive(Debug, Args)]
struct DbArg {
    /// The server's database: a SQLite file, or the PostgreSQL URL its replicas share
    /// [default: graspd.db]
    #[arg(long, env = "GRASPD_DB", default_value = "graspd.db")]
    db: PathBuf,
}

#[derive(Debug, Args)]
struct CreateArgs {
    /// Comma list of plan, learn, report, read, admin.
    #[arg(long)]
    scopes: String,
    /// Bind the key to this robot: its id is stamped on what the key stores and reports.
    #[arg(long)]
    robot: Option<String>,
    /// The key stops working after this many days.
    #[arg(long)]
    expires_in_days: Option<u32>,
    /// Requests per second the key may send on average (unlimited when absent).
    #[arg(long)]
    rate: Option<f64>,
    /// Requests the key may send at once above its rate [default: rate rounded up, at least 1]
    #[arg(long, requires = "rate")]
    burst: Option<u32>,
    /// A label for people (who holds the key).
    #[arg(long)]
    name: Option<String>,
    #[command(flatten)]
    db: DbArg,
}

#[derive(Debug, Args)]
struct RevokeArgs {
    /// The key's id (`graspd keys list`).
    id: i64,
    #[command(flatten)]
    db: DbArg,
}

/// Runs a `keys` command; its JSON output.
pub fn run(args: KeysArgs) -> Result<Value, String> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| format!("starting the runtime: {e}"))?;
    runtime.block_on(async move {
        match args.command {
            KeysCommand::Create(args) => {
                let key = new_key(&args)?;
                let store = open(&args.db.db).await?;
                let created = store.create_key(key).await.map_err(|e| e.to_string())?;
                Ok(json!(created))
            }
            KeysCommand::List(db) => {
                let store = open(&db.db).await?;
                let keys = store.keys().await.map_err(|e| e.to_string())?;
                let now = unix_now();
                Ok(json!(
                    keys.iter().map(|k| k.listing(now)).collect::<Vec<_>>()
                ))
            }
            KeysCommand::Revoke(args) => {
                let store = open(&args.db.db).await?;
                match store.revoke_key(args.id).await {
                    Ok(Revocation::Revoked) => Ok(json!({"id": args.id, "revoked": true})),
                    Ok(Revocation::AlreadyRevoked(at)) => Ok(json!({
                        "id": args.id,
                        "revoked": true,
                        "already_revoked_at": crate::trust::timestamp::rfc3339(at),
                    })),
                    Err(TrustError::UnknownKey(id)) => {
                        let shown = DatabaseLocation::of(&args.db.db).shown();
                        Err(format!("no key with id {id} in {shown}"))
                    }
                    Err(e) => Err(e.to_string()),
                }
            }
        }
    })
}

/// The key store of the database at `db` (opened and migrated as `serve` would).
async fn open(db: &std::path::Path) -> Result<Arc<dyn TrustStore>, String> {
    let location = DatabaseLocation::of(db);
    let shown = location.shown();
    let database = match &location {
        DatabaseLocation::Sqlite(path) => open_database(path)
            .await
            .map(Database::Sqlite)
            .map_err(|e| e.to_string()),
        DatabaseLocation::Postgres(url) => open_postgres(url)
            .await
            .map(Database::Postgres)
            .map_err(|e| e.to_string()),
    }
    .map_err(|e| format!("opening database {shown}: {e}"))?;
    Ok(trust_store(&database))
}

/// The flags of `keys create`, checked.
fn new_key(args: &CreateArgs) -> Result<NewKey, String> {
    let scopes = Scopes::parse(&args.scopes).map_err(|e| format!("--scopes: {e}"))?;
    if let Some(robot) = &args.robot {
        let valid = (1..=128).contains(&robot.len()) && robot.bytes().all(|b| b.is_ascii_graphic());
        if !valid {
            return Err("--robot: expected 1 to 128 visible ASCII characters".into());
        }
    }
    if let Some(rate) = args.rate
        && !(rate.is_finite() && rate > 0.0)
    {
        return Err(format!("--rate: expected a number > 0, got {rate}"));
    }
    if args.burst == Some(0) {
        return Err("--burst: expected an integer >= 1, got 0".into());
    }
    let expires_at = match args.expires_in_days {
        Some(0) => return Err("--expires-in-days: expected an integer >= 1, got 0".into()),
        Some(days) => Some(unix_now() + i64::from(days) * 86_400),
        None => None,
    };
    Ok(NewKey {
        name: args.name.clone(),
        scopes,
        robot_id: args.robot.clone(),
        expires_at,
        rate: args.rate,
        burst: args.burst,
    })
}
