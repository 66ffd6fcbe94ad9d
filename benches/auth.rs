//! What checking a request's key costs (issue 27: at most 20 µs): parsing the bearer token,
//! hashing it, finding its key among 1,000 and comparing digests, the scope, the robot id and
//! the rate limiter, as the middleware runs it on every guarded request.
//!
//! `cargo bench --bench auth`.

use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use graspd::app::open_database;
use graspd::trust::{
    Credentials, Gatekeeper, KeyRing, NewKey, Scope, Scopes, SqliteTrustStore, TrustStore,
};

fn auth(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (gatekeeper, token, limited) = runtime.block_on(async {
        let pool = open_database(&dir.path().join("bench.db")).await.unwrap();
        let store: Arc<dyn TrustStore> = Arc::new(SqliteTrustStore::new(pool));
        let mut tokens = Vec::new();
        for i in 0..1000 {
            let key = NewKey {
                name: None,
                scopes: Scopes::parse("plan,learn,read").unwrap(),
                robot_id: Some(format!("arm-{i}")),
                expires_at: None,
                rate: (i == 1).then_some(1e9),
                burst: None,
            };
            tokens.push(store.create_key(key).await.unwrap().token);
        }
        let ring = KeyRing::load(store).await.unwrap();
        (
            Gatekeeper::on(Arc::new(ring)),
            tokens[500].clone(),
            tokens[1].clone(),
        )
    });
    let header = format!("Bearer {token}");
    c.bench_function("auth/bearer_token_scope_robot", |b| {
        b.iter(|| {
            let credentials = Credentials {
                authorization: Some(&header),
                robot_id: Some("arm-500"),
            };
            runtime
                .block_on(gatekeeper.admit(credentials, Scope::Learn))
                .unwrap()
        })
    });
    let header = format!("Bearer {limited}");
    c.bench_function("auth/with_rate_limit", |b| {
        b.iter(|| {
            let credentials = Credentials {
                authorization: Some(&header),
                robot_id: None,
            };
            runtime
                .block_on(gatekeeper.admit(credentials, Scope::Read))
                .unwrap()
        })
    });
}

criterion_group!(benches, auth);
criterion_main!(benches);
