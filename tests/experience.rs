//! Issue 7: the shared experience table over HTTP, against the real server and a temporary
//! SQLite file: rescans answered as known objects, unlike objects searched, export and
//! import, outcomes, concurrent clients, restarts and a killed server.

mod http_support;

use std::collections::{BTreeMap, BTreeSet};
use std::time::Instant;

use graspd::planner::SIMILARITY_THRESHOLD;

use http_support::{TestServer, assert_documented, data_file, object_ids};
use serde_json::Value;

/// The dev rescans: (rescan id, source object id, PLY path).
fn rescans() -> Vec<(String, String, String)> {
    let text = std::fs::read_to_string(http_support::data_dir().join("index.json")).unwrap();
    let index: Value = serde_json::from_str(&text).unwrap();
    index["rescans"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let s = |k: &str| r[k].as_str().unwrap().to_string();
            (s("id"), s("source_object"), s("ply"))
        })
        .collect()
}

/// POSTs a PLY cloud to `/v1/grasp` with `query`; the answer (checked against the schema) and
/// its wall time in milliseconds.
async fn grasp(server: &TestServer, ply: &str, query: &str) -> (Value, f64) {
    let started = Instant::now();
    let response = server
        .post(
            &format!("/v1/grasp?{query}"),
            "application/x-ply",
            data_file(ply),
        )
        .await;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    assert_eq!(response.status(), 200, "{ply}");
    (assert_documented("POST", "/v1/grasp", response).await, ms)
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Whether `answer` is a known object's adapted grasp.
fn known(answer: &Value) -> bool {
    answer["case"] == "known"
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rescans_are_known_unlike_objects_are_searched_and_an_export_carries_over() {
    let server = TestServer::start(|_| {}).await;
    let (mut search_ms, mut entry_of, mut descriptor_of) =
        (Vec::new(), BTreeMap::new(), BTreeMap::new());
    for id in object_ids() {
        let path = format!("objects/{id}/full.ply");
        let (answer, ms) = grasp(&server, &path, "include=descriptor").await;
        descriptor_of.insert(id.clone(), numbers(&answer["descriptor"]));
        if known(&answer) {
            // Only an object within the threshold of a stored one; checked below.
            println!("{id} taken as known: entry {}", answer["experience_id"]);
            continue;
        }
        assert_eq!(answer["source"], "search");
        assert_eq!(
            answer["stored"], true,
            "{id}: a force-closure search is stored"
        );
        entry_of.insert(id, answer["experience_id"].as_i64().unwrap());
        search_ms.push(ms);
    }
    let stored = server.metric("graspd_experience_entries").await;
    assert_eq!(stored as usize, entry_of.len());
    // Objects the method itself cannot tell apart: full-cloud descriptors within the
    // similarity threshold of each other.
    let mut twins = BTreeSet::new();
    for (a, da) in &descriptor_of {
        for (b, db) in &descriptor_of {
            let d = da
                .iter()
                .zip(db)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt();
            if a != b && d <= SIMILARITY_THRESHOLD {
                println!("{a} and {b}: descriptor distance {d:.4}, within the threshold");
                twins.insert(a.clone());
            }
        }
    }
    for id in descriptor_of
        .keys()
        .filter(|id| !entry_of.contains_key(*id))
    {
        assert!(
            twins.contains(id),
            "{id} was taken as known but has no twin"
        );
    }

    // Every rescan (rotated, scaled, resampled) after its object.
    let (mut known_ms, mut known_count, mut known_fc, mut rows) = (Vec::new(), 0, 0, Vec::new());
    for (rescan, source, ply) in rescans() {
        let (answer, ms) = grasp(&server, &ply, "learn=false").await;
        let grasp = &answer["grasp"];
        if known(&answer) {
            known_count += 1;
            known_ms.push(ms);
            assert_eq!(answer["source"], "experience");
            assert_eq!(answer["stored"], false);
            known_fc += grasp["force_closure"].as_bool().unwrap() as usize;
        }
        rows.push(format!(
            "{rescan:18} {:15} entry {:>4} (own {:>4}) q {:.3} fc {} {ms:7.1} ms",
            answer["case"].as_str().unwrap(),
            answer["experience_id"],
            entry_of.get(&source).map_or("-".into(), |e| e.to_string()),
            grasp["quality"].as_f64().unwrap(),
            grasp["force_closure"],
        ));
    }
    let total = rows.len();
    println!("{}", rows.join("\n"));
    let (search, recall) = (median(search_ms), median(known_ms.clone()));
    println!(
        "known {known_count}/{total}, force closure {known_fc}/{known_count}; median first search {search:.1} ms, known {recall:.1} ms ({:.1}x)",
        search / recall
    );
    assert!(
        known_count * 10 >= total * 9,
        "known on {known_count} of {total} rescans"
    );
    assert!(
        known_fc * 10 >= known_count * 9,
        "force closure on {known_fc} of {known_count}"
    );

    // Export, import into a second server: the rescans are known there too.
    let export = server.get("/v1/experiences/export").await;
    assert_eq!(export.status(), 200);
    let ndjson = export.bytes().await.unwrap().to_vec();
    assert_eq!(
        ndjson.iter().filter(|&&b| b == b'\n').count(),
        entry_of.len()
    );
    let other = TestServer::start(|_| {}).await;
    for round in 0..2 {
        let response = other
            .post(
                "/v1/experiences/import",
                "application/x-ndjson",
                ndjson.clone(),
            )
            .await;
        let report = assert_documented("POST", "/v1/experiences/import", response).await;
        let (imported, present) = match round {
            0 => (entry_of.len(), 0),
            _ => (0, entry_of.len()),
        };
        assert_eq!(report["imported"], imported, "round {round}: {report}");
        assert_eq!(
            report["already_present"], present,
            "round {round}: idempotent"
        );
    }
    let mut imported_known = 0;
    for (_, _, ply) in rescans() {
        imported_known += known(&grasp(&other, &ply, "learn=false").await.0) as usize;
    }
    println!("after import: known {imported_known}/{total}");
    assert!(imported_known * 10 >= total * 9);
    other.stop().await;

    // An object unlike every stored one: each object, its own entry deleted, is searched,
    // unless it has a twin.
    let lines: Vec<&[u8]> = ndjson
        .split(|&b| b == b'\n')
        .filter(|l| !l.is_empty())
        .collect();
    let mut taken_as_known = Vec::new();
    for (id, entry) in &entry_of {
        let line = lines
            .iter()
            .find(|l| serde_json::from_slice::<Value>(l).unwrap()["id"] == *entry)
            .expect("exported");
        let deleted = server
            .client
            .delete(server.url(&format!("/v1/experiences/{entry}")))
            .send()
            .await
            .unwrap();
        assert_eq!(deleted.status(), 204);
        let (answer, _) = grasp(&server, &format!("objects/{id}/full.ply"), "learn=false").await;
        if known(&answer) {
            println!(
                "{id}, its entry deleted: known as entry {}",
                answer["experience_id"]
            );
            taken_as_known.push(id.clone());
        }
        let restored = server
            .post(
                "/v1/experiences/import",
                "application/x-ndjson",
                line.to_vec(),
            )
            .await;
        let report = assert_documented("POST", "/v1/experiences/import", restored).await;
        assert_eq!(report["imported"], 1);
    }
    let unlike_known: Vec<_> = taken_as_known
        .iter()
        .filter(|id| !twins.contains(*id))
        .collect();
    assert!(
        unlike_known.is_empty(),
        "unlike objects taken as known: {unlike_known:?}"
    );
    server.stop().await;
}
