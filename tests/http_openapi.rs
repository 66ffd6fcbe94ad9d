//! `openapi.yaml` is true: it lists exactly the routes the server serves, every reference in
//! it resolves, and real answers validate against its schemas.

mod http_support;

use std::collections::BTreeSet;

use graspd::api::{Endpoint, OPENAPI_YAML};
use http_support::{TestServer, assert_documented, data_file, openapi, resolve};
use serde_json::Value;

const METHODS: [&str; 5] = ["get", "post", "put", "delete", "patch"];

fn documented_operations() -> BTreeSet<(String, String)> {
    let mut operations = BTreeSet::new();
    for (path, item) in openapi()["paths"].as_object().expect("paths") {
        for method in METHODS {
            if item.get(method).is_some() {
                operations.insert((method.to_ascii_uppercase(), path.clone()));
            }
        }
    }
    operations
}

#[test]
fn the_document_lists_exactly_the_served_routes() {
    let served: BTreeSet<(String, String)> = Endpoint::ALL
        .iter()
        .map(|e| (e.method().to_string(), e.path().to_string()))
        .collect();
    let documented = documented_operations();
    let undocumented: Vec<_> = served.difference(&documented).collect();
    let unserved: Vec<_> = documented.difference(&served).collect();
    assert!(
        undocumented.is_empty(),
        "served but not in openapi.yaml: {undocumented:?}"
    );
    assert!(
        unserved.is_empty(),
        "in openapi.yaml but not served: {unserved:?}"
    );
}

#[test]
fn every_reference_resolves_and_every_operation_documents_its_answers() {
    fn walk(value: &Value, found: &mut Vec<String>) {
        match value {
            Value::Object(map) => {
                if let Some(Value::String(reference)) = map.get("$ref") {
                    found.push(reference.clone());
                }
                map.values().for_each(|v| walk(v, found));
            }
            Value::Array(items) => items.iter().for_each(|v| walk(v, found)),
            _ => {}
        }
    }
    let mut references = Vec::new();
    walk(openapi(), &mut references);
    assert!(references.len() > 30);
    for reference in &references {
        resolve(reference);
    }
    for (method, path) in documented_operations() {
        let operation = &openapi()["paths"][&path][method.to_ascii_lowercase()];
        assert!(
            operation["operationId"].is_string(),
            "{method} {path}: operationId"
        );
        let success = if method == "DELETE" { "204" } else { "200" };
        assert!(
            operation["responses"][success].is_object(),
            "{method} {path}: {success}"
        );
        if method == "POST" {
            assert!(
                operation["requestBody"].is_object(),
                "{method} {path}: requestBody"
            );
            for status in ["400", "413", "415", "422", "503"] {
                assert!(
                    operation["responses"][status].is_object(),
                    "{method} {path}: {status}"
                );
            }
        }
    }
    // Every schema compiles on its own.
    for (name, schema) in openapi()["components"]["schemas"].as_object().unwrap() {
        http_support::assert_valid(schema, &schema_example(name), name);
    }
}

#[test]
fn the_schemas_refuse_what_they_do_not_describe() {
    let schema = |name: &str| serde_json::json!({"$ref": format!("#/components/schemas/{name}")});
    let mut answer = schema_example("AnalyzeResponse");
    assert!(http_support::violations(&schema("AnalyzeResponse"), &answer).is_empty());
    answer["undocumented"] = serde_json::json!(1);
    assert!(!http_support::violations(&schema("AnalyzeResponse"), &answer).is_empty());
    let mut answer = schema_example("AnalyzeResponse");
    answer["convexity"] = serde_json::json!(1.5);
    assert!(!http_support::violations(&schema("AnalyzeResponse"), &answer).is_empty());
    let error = serde_json::json!({"error": {"code": "no_such_code", "message": "m"}});
    assert!(!http_support::violations(&schema("Error"), &error).is_empty());
}

/// An experience entry as `GET /v1/experiences/{id}` shows it.
fn experience_example() -> Value {
    let v3 = serde_json::json!([0.0, 0.0, 1.0]);
    let contact = serde_json::json!({"position": v3, "normal": v3});
    serde_json::json!({"id": 1, "content_hash": "0".repeat(64), "robot_id": null,
        "created_at": "2026-12-12T12:00:00.000Z", "successes": 0, "failures": 0,
        "descriptor": vec![0.1; 49], "volume": 1e-4, "center_of_mass": v3,
        "principal_axes": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "contacts": [contact, contact, contact], "quality": 0.15, "mu": 1.0,
        "planned_as": "unknown_complex", "gripper": "barrett_bh8",
        "reliability": {"success_probability": 0.667, "passed_over": false}})
}

/// An audit event as `GET /v1/audit` shows it.
fn audit_example() -> Value {
    serde_json::json!({"id": 1, "at": "2026-12-23T11:00:00.250Z", "action": "experience.delete",
        "key_id": 2, "robot_id": "arm-1", "target": "experience/7", "detail": {}})
}

/// A value of each named schema, so that compiling and checking it exercises the schema.
fn robustness_example() -> Value {
    serde_json::json!({"min_quality": 0.05, "force_closure_kept": true, "displacement": 0.002,
                       "normal_tilt": 0.087, "trials": 12})
}

fn schema_example(name: &str) -> Value {
    let v3 = serde_json::json!([0.0, 0.0, 1.0]);
    match name {
        "Vec3" => v3,
        "Quaternion" => serde_json::json!([1.0, 0.0, 0.0, 0.0]),
        "CloudJson" => serde_json::json!({"points": [[0.0, 0.0, 0.0], [null, 1.0, 2.0]]}),
        "ErrorCode" => serde_json::json!("overloaded"),
        "Error" => {
            serde_json::json!({"error": {"code": "invalid_parameter", "message": "m", "parameter": "mu"}})
        }
        "Health" => serde_json::json!({"status": "ok"}),
        "Readiness" => {
            serde_json::json!({"status": "ready", "database_created": "2025-01-01 00:00:00", "migrations": 1})
        }
        "Timings" => serde_json::json!({"mesh": 1.0, "total": 1.0}),
        "Mesh" => serde_json::json!({"vertices": [v3], "faces": [[0, 0, 0]]}),
        "Extras" => serde_json::json!({}),
        "PartMeasures" => {
            serde_json::json!({"volume": 1.0, "center_of_mass": v3, "hull_volume": 1.0, "convexity": 1.0, "faces": 4})
        }
        "Contact" | "ExperienceContact" => serde_json::json!({"position": v3, "normal": v3}),
        "Experience" => experience_example(),
        "ExperiencePage" => {
            serde_json::json!({"experiences": [experience_example()], "next_after": null})
        }
        "ImportReport" => serde_json::json!({"imported": 1, "already_present": 0, "ids": [1]}),
        "AuditEvent" => audit_example(),
        "ImportLine" => {
            let mut line = experience_example();
            for table_field in ["id", "reliability"] {
                line.as_object_mut().unwrap().remove(table_field);
            }
            line
        }
        "AuditPage" => serde_json::json!({"events": [audit_example()], "next_after": null}),
        "Hand" => {
            serde_json::json!({"kind": "barrett", "position": v3, "orientation": [1.0, 0.0, 0.0, 0.0],
                                      "spread": 0.1, "extension": 0.05, "collision_free": true})
        }
        "Grasp" => {
            serde_json::json!({"contacts": [{"position": v3, "normal": v3}, {"position": v3, "normal": v3},
                                      {"position": v3, "normal": v3}], "quality": 0.1, "force_closure": true,
                                      "center_of_mass": v3, "torque_radius": 0.1, "hand": null,
                                      "approach": null, "pre_grasp_distance": null,
                                      "contact_model": "point", "pad_radius": 0.005,
                                      "robustness": robustness_example()})
        }
        "Robustness" => robustness_example(),
        "ViewJson" => serde_json::json!({"points": [[0.0, 0.0, 0.0]], "viewpoint": v3}),
        "Scene" => serde_json::json!({"support_plane": [0.0, 0.0, 1.0, 0.0], "plane_given": false,
            "points_on_plane": 100, "noise": 0.001,
            "clusters": [{"points": 50, "center": v3, "extent": v3}], "target_cluster": 0,
            "viewpoints_known": true, "warnings": []}),
        "HandSolid" => serde_json::json!({"shape": "capsule", "role": "finger", "a": v3, "b": v3,
            "radius": 0.0125}),
        "HandSolidRole" => serde_json::json!("palm"),
        "MoveitHeader" => serde_json::json!({"frame_id": "object"}),
        "MoveitVector3" => serde_json::json!({"x": 0.0, "y": 0.0, "z": 1.0}),
        "MoveitTranslation" => serde_json::json!({"direction": {"header": {"frame_id": "object"},
            "vector": {"x": 0.0, "y": 0.0, "z": 1.0}}, "desired_distance": 0.1, "min_distance": 0.05}),
        "MoveitPosture" => {
            serde_json::json!({"joint_names": ["j"], "points": [{"positions": [0.04]}]})
        }
        "MoveitGrasp" => serde_json::json!({"id": "grasp_0",
            "pre_grasp_posture": schema_example("MoveitPosture"),
            "grasp_posture": schema_example("MoveitPosture"),
            "grasp_pose": {"header": {"frame_id": "object"}, "pose": {"position": {"x": 0.0, "y": 0.0, "z": 1.0},
                "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}},
            "grasp_quality": 0.1, "pre_grasp_approach": schema_example("MoveitTranslation"),
            "post_grasp_retreat": schema_example("MoveitTranslation"), "max_contact_force": 0.0,
            "allowed_touch_objects": []}),
        _ => {
            let object = serde_json::json!({"volume": 1.0, "center_of_mass": v3, "principal_axes": [v3, v3, v3],
                "surface_area": 1.0, "hull_volume": 1.0, "convexity": 1.0, "mesh_confidence": 1.0, "supported_area": 1.0, "warnings": [], "parts": 1, "convexity_gain": 0.0,
                "points_in": 10, "points_used": 10, "normals": "given"});
            match name {
                "ObjectFields" | "Object" => object,
                "AnalyzeResponse" => {
                    let mut answer = object;
                    answer["timings_ms"] = serde_json::json!({"total": 1.0});
                    answer
                }
                "GraspResponse" => {
                    serde_json::json!({"case": "unknown_simple", "source": "search", "experience_id": 1,
                    "stored": true, "grasp": schema_example("Grasp"), "grasps": [schema_example("Grasp")],
                    "candidates": {"requested": 1, "found": 1}, "gripper": "barrett_bh8",
                    "object": object, "timings_ms": {"total": 1.0}})
                }
                other => panic!("no example for schema {other}: add one"),
            }
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_documented_route_is_served_and_its_answers_validate() {
    let server = TestServer::start(|_| {}).await;
    assert_documented("GET", "/healthz", server.get("/healthz").await).await;
    let ready = assert_documented("GET", "/readyz", server.get("/readyz").await).await;
    // Issue 27 added the fourth (keys, audit events, failure reporters).
    assert_eq!(ready["migrations"], 4);

    let served = server.get("/openapi.yaml").await;
    assert_eq!(served.status(), 200);
    assert_eq!(served.headers()["content-type"], "application/yaml");
    assert_eq!(served.text().await.unwrap(), OPENAPI_YAML);
    assert_eq!(
        OPENAPI_YAML,
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap()
    );

    let metrics = server.get("/metrics").await;
    assert_eq!(metrics.status(), 200);
    assert!(
        metrics.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/plain")
    );

    let cloud = data_file("objects/mug/full.ply");
    let path = "/v1/analyze?include=mesh,parts,descriptor&seed=3";
    let response = server.post(path, "application/x-ply", cloud.clone()).await;
    assert_eq!(response.status(), 200);
    let answer = assert_documented("POST", "/v1/analyze", response).await;
    let faces = answer["mesh"]["faces"].as_array().unwrap().len();
    assert!(faces > 100);
    assert_eq!(answer["part_of_face"].as_array().unwrap().len(), faces);
    assert_eq!(answer["descriptor"].as_array().unwrap().len(), 49);
    assert_eq!(
        answer["part_measures"].as_array().unwrap().len() as u64,
        answer["parts"].as_u64().unwrap()
    );

    // A grasp, with the hand and every extra, validates too; and it is the grasp that
    // `graspd grasp` prints for the same seed.
    let response = server
        .post(
            "/v1/grasp?seed=1&include=mesh,parts,descriptor",
            "application/x-ply",
            cloud,
        )
        .await;
    assert_eq!(response.status(), 200);
    let answer = assert_documented("POST", "/v1/grasp", response).await;
    assert_eq!(answer["source"], "search");
    assert_eq!(answer["grasp"]["force_closure"], true);
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args(["grasp", "--seed", "1"])
        .arg(http_support::data_dir().join("objects/mug/full.ply"))
        .output()
        .unwrap();
    assert!(cli.status.success());
    let printed: serde_json::Value = serde_json::from_slice(&cli.stdout).unwrap();
    assert_eq!(printed["grasp"], answer["grasp"]);
    assert_eq!(printed["case"], answer["case"]);

    // Nothing documented is a 404 or 405 on the real server.
    for (method, path) in documented_operations() {
        // A real asset: an unknown one is the route's documented 404.
        let path = path.replace("{name}", "viewer.js");
        let request = match method.as_str() {
            "GET" => server.client.get(server.url(&path)),
            "DELETE" => server.client.delete(server.url(&path)),
            _ => server
                .client
                .post(server.url(&path))
                .header("content-type", "application/json")
                .body("{}"),
        };
        let status = request.send().await.unwrap().status().as_u16();
        assert!(status != 404 && status != 405, "{method} {path}: {status}");
    }
    server.stop().await;
}
