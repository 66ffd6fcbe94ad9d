//! `graspd grasp --include moveit,hand_solids` on a file, and `analyze` refusing both: the
//! command line gives what the HTTP answer gives. `--stop` chooses the search's stopping rule;
//! `grasp.warnings` says when a grasp is weak or may slip.

use std::process::{Command, Output};

use serde_json::Value;

fn graspd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspd"))
        .args(args)
        .output()
        .expect("graspd runs")
}

fn data(relative: &str) -> String {
    format!("{}/tests/data/{relative}", env!("CARGO_MANIFEST_DIR"))
}

/// `graspd args`, which must succeed, and the JSON it prints.
fn answered(args: &[&str]) -> Value {
    let output = graspd(args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("JSON on stdout")
}

#[test]
fn grasp_includes_each_candidates_moveit_shape_and_hand_solids() {
    let cloud = data("objects/domino/full.ply");
    let answer = answered(&[
        "grasp",
        &cloud,
        "--hand",
        "parallel",
        "--candidates",
        "2",
        "--include",
        "moveit,hand_solids",
    ]);
    let grasps = answer["grasps"].as_array().unwrap();
    let solids = answer["hand_solids"].as_array().unwrap();
    assert_eq!(solids.len(), grasps.len());
    assert_eq!(answer["moveit"].as_array().unwrap().len(), grasps.len());
    for candidate in solids {
        // The Franka Hand: 3 boxes a closed finger and the palm, and the same 7 swept.
        let boxes = candidate.as_array().unwrap();
        assert_eq!(boxes.len(), 14);
        assert!(boxes.iter().all(|b| b["shape"] == "box"));
    }
}

#[test]
fn analyze_refuses_what_only_a_grasp_has() {
    let cloud = data("objects/domino/full.ply");
    for item in ["moveit", "hand_solids"] {
        let output = graspd(&["analyze", &cloud, "--include", item]);
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            stderr.contains(&format!("--include {item}: only graspd grasp")),
            "{stderr}"
        );
    }
}

/// The answer's contacts and quality for `stop` and `threshold` on the box's full cloud.
fn answer_with(stop: &str, threshold: &str) -> Value {
    let cloud = data("objects/prim_box/full.ply");
    let answer = answered(&[
        "grasp",
        &cloud,
        "--hand",
        "none",
        "--samples",
        "64",
        "--stop",
        stop,
        "--threshold",
        threshold,
    ]);
    answer["grasp"].clone()
}

#[test]
fn the_threshold_rule_stops_early_and_never_with_an_unreachable_threshold() {
    let all = answer_with("samples", "0.01");
    // Never stopping early, the paper's rule scores all samples too: the same answer.
    assert_eq!(answer_with("threshold", "inf"), all);
    // A threshold the first block reaches stops there, with another answer.
    assert_ne!(answer_with("threshold", "0.01"), all);
    let output = graspd(&[
        "grasp",
        &data("objects/prim_box/full.ply"),
        "--stop",
        "first",
    ]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("--stop"));
}

#[test]
fn a_weak_or_slipping_grasp_says_so_and_a_sound_one_does_not() {
    let cloud = data("objects/prim_sphere/full.ply");
    for (mu, weak) in [("0.1", true), ("1", false)] {
        let answer = answered(&["grasp", &cloud, "--hand", "none", "--mu", mu]);
        let grasp = &answer["grasp"];
        let said = |what: &str| {
            (grasp["warnings"].as_array().unwrap().iter())
                .any(|w| w.as_str().unwrap().contains(what))
        };
        // Friction 0.1 on a ball: eps_L1 0.045, and 5° tilts leave the narrow cones.
        assert_eq!(grasp["quality"].as_f64().unwrap() < 0.05, weak, "mu {mu}");
        assert_eq!(said("is weak"), weak, "mu {mu}: {grasp}");
        let slips = grasp["robustness"]["force_closure_kept"] == false;
        assert_eq!(said("may slip"), slips, "mu {mu}: {grasp}");
        assert_eq!(answer["grasps"][0], *grasp);
    }
}
