//! The command line: `graspd analyze`, and the commands of the later stages. Arguments are
//! parsed into validated types here, once; errors go to stderr as one line.

mod healthcheck;
mod keys;
mod pinned_certificate;
mod serve;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use serde_json::{Value, json};

use crate::descriptor::DescriptorOptions;
use crate::geometry::{DISCARDED_NORMALS, Plane, Point, View};
use crate::grasp::{ContactModel, GraspOptions, HandKind, MAX_CANDIDATES, StopRule};
use crate::gripper::{GripperTable, choose_gripper, collision_solids, moveit_grasp, with_gripper};
use crate::io::{CloudFormat, MeshFormat, read_views_file, write_mesh};
use crate::planner::{
    Analysis, AnalyzeOptions, Cancel, PlanOptions, ScenePlan, analyze_views_segmented, grasp_json,
    grasps_json, plan_views,
};
use crate::scene::{SceneInput, SceneOptions};

/// graspd: grasp planning from point clouds.
#[derive(Debug, Parser)]
#[command(name = "graspd", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Reconstruct a closed mesh from a cloud and print its measures as JSON.
    Analyze(AnalyzeArgs),
    /// Analyse a cloud and plan a force-closure grasp on it (no experience table).
    Grasp(GraspArgs),
    /// Run the HTTP service until SIGINT or SIGTERM.
    Serve(serve::ServeArgs),
    /// Make, list and revoke the API keys of a server's database.
    Keys(keys::KeysArgs),
    /// Exit 0 when a server answers `GET /healthz` with 200 (the Docker HEALTHCHECK).
    Healthcheck(healthcheck::HealthcheckArgs),
}

/// What `--include` may add to the output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Include {
    Mesh,
    Parts,
    Descriptor,
    /// `graspd grasp` only: every candidate as `moveit_msgs/Grasp`.
    Moveit,
    /// `graspd grasp` only: every candidate's hand as the collision check's solids.
    #[value(name = "hand_solids")]
    HandSolids,
}

/// The scene arguments shared by `analyze` and `grasp`.
#[derive(Debug, clap::Args)]
struct SceneArgs {
    /// The sensor's origin of each file's view, in file order (one per file, or none).
    #[arg(long, value_parser = triple, allow_hyphen_values = true)]
    viewpoint: Vec<[f64; 3]>,
    /// The support plane a,b,c,d (unit normal toward the object), instead of finding it.
    #[arg(long, value_parser = plane, allow_hyphen_values = true)]
    plane: Option<Plane>,
    /// A point near the object to grasp (else the largest cluster).
    #[arg(long, value_parser = triple, allow_hyphen_values = true)]
    target: Option<[f64; 3]>,
}

/// `X,Y,Z`: three finite numbers.
fn triple(text: &str) -> Result<[f64; 3], String> {
    numbers::<3>(text)
}

/// `A,B,C,D` with a nonzero normal (A, B, C).
fn plane(text: &str) -> Result<Plane, String> {
    Plane::from_coefficients(numbers::<4>(text)?)
        .ok_or_else(|| format!("the normal of '{text}' is zero"))
}

fn numbers<const N: usize>(text: &str) -> Result<[f64; N], String> {
    let values: Option<Vec<f64>> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    values
        .and_then(|v| <[f64; N]>::try_from(v).ok())
        .ok_or_else(|| format!("expected {N} finite numbers separated by commas, got '{text}'"))
}

impl SceneArgs {
    /// Reads `files` as views, each given its `--viewpoint` (in order).
    fn views(&self, files: &[PathBuf], format: Option<CloudFormat>) -> Result<Vec<View>, String> {
        if !self.viewpoint.is_empty() && self.viewpoint.len() != files.len() {
            return Err(format!(
                "{} files but {} --viewpoint: give one per file, in order",
                files.len(),
                self.viewpoint.len()
            ));
        }
        let mut views = Vec::new();
        for (k, file) in files.iter().enumerate() {
            let read = read_views_file(file, format).map_err(|e| e.to_string())?;
            for mut view in read {
                if view.cloud.discarded_normals() {
                    eprintln!("warning: {}: {DISCARDED_NORMALS}", file.display());
                }
                if let Some(&given) = self.viewpoint.get(k) {
                    let given = Point::from(given);
                    if view.viewpoint.is_some_and(|own| own != given) {
                        return Err(format!(
                            "{}: the file gives a viewpoint other than --viewpoint",
                            file.display()
                        ));
                    }
                    view.viewpoint = Some(given);
                }
                views.push(view);
            }
        }
        Ok(views)
    }
}

/// Names the files in an error.
fn named(files: &[PathBuf]) -> String {
    files
        .iter()
        .map(|f| f.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

#[derive(Debug, clap::Args)]
struct AnalyzeArgs {
    /// The cloud: .json, .ply, .pcd, .xyz or .txt; several files are views of one scene.
    #[arg(required = true)]
    file: Vec<PathBuf>,
    #[command(flatten)]
    scene: SceneArgs,
    /// The cloud's format, when its extension does not say it.
    #[arg(long)]
    format: Option<CloudFormat>,
    /// Extra output, comma-separated.
    #[arg(long, value_delimiter = ',')]
    include: Vec<Include>,
    /// Also write the mesh to this .ply or .obj file.
    #[arg(long)]
    mesh_out: Option<PathBuf>,
    /// Seed of the random choices.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// Parses the process arguments and runs the command.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Analyze(args) => run_analyze(args).map(Some),
        Command::Grasp(args) => run_grasp(args).map(Some),
        Command::Serve(args) => serve::run(args).map(|()| None),
        Command::Healthcheck(args) => healthcheck::run(args).map(|()| None),
        Command::Keys(args) => keys::run(args).map(Some),
    };
    match result {
        Ok(None) => ExitCode::SUCCESS,
        Ok(Some(output)) => {
            // A closed pipe (`graspd analyze … | head`) is not an error of ours.
            let _ = writeln!(std::io::stdout().lock(), "{output}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("graspd: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run_analyze(args: AnalyzeArgs) -> Result<Value, String> {
    for (item, name) in [
        (Include::Moveit, "moveit"),
        (Include::HandSolids, "hand_solids"),
    ] {
        if args.include.contains(&item) {
            return Err(format!(
                "--include {name}: only graspd grasp answers with grasps"
            ));
        }
    }
    let mesh_format = match &args.mesh_out {
        Some(path) => {
            let extension = path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or_default();
            Some(MeshFormat::from_extension(extension).ok_or_else(|| {
                format!("{}: --mesh-out takes a .ply or .obj file", path.display())
            })?)
        }
        None => None,
    };
    let views = args.scene.views(&args.file, args.format)?;
    let input = SceneInput {
        views: &views,
        plane: args.scene.plane,
        target: args.scene.target.map(Point::from),
    };
    let options = analyze_options(args.seed, &args.include);
    let scene_options = SceneOptions {
        seed: args.seed,
        ..SceneOptions::default()
    };
    let analyzed = analyze_views_segmented(&input, &options, &scene_options, &Cancel::new())
        .map_err(|e| format!("{}: {e}", named(&args.file)))?;
    let analysis = analyzed.analysis;
    if let (Some(path), Some(format)) = (&args.mesh_out, mesh_format) {
        std::fs::write(path, write_mesh(&analysis.mesh, format))
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    let mut output = serde_json::to_value(&analysis.object).map_err(|e| e.to_string())?;
    output["timings_ms"] = serde_json::to_value(&analysis.timings).map_err(|e| e.to_string())?;
    if let Some(scene) = &analyzed.scene {
        output["scene"] = serde_json::to_value(scene).map_err(|e| e.to_string())?;
    }
    add_included(&mut output, &analysis, &args.include);
    Ok(output)
}

/// The paper's analysis with `seed`, computing the descriptor when it is to be printed.
fn analyze_options(seed: u64, include: &[Include]) -> AnalyzeOptions {
    AnalyzeOptions {
        seed,
        descriptor: include
            .contains(&Include::Descriptor)
            .then(DescriptorOptions::default),
        ..AnalyzeOptions::default()
    }
}

/// Adds what `--include` asked for to an analysis's JSON.
fn add_included(output: &mut Value, analysis: &Analysis, include: &[Include]) {
    if let (true, Some(segmentation)) = (include.contains(&Include::Parts), &analysis.segmentation)
    {
        output["part_of_face"] = json!(segmentation.part_of_face);
        let parts: Vec<Value> = segmentation
            .parts
            .iter()
            .map(|p| {
                json!({
                    "volume": p.volume,
                    "center_of_mass": [p.center_of_mass.x, p.center_of_mass.y, p.center_of_mass.z],
                    "hull_volume": p.hull_volume,
                    "convexity": p.convexity,
                    "faces": p.faces.len(),
                })
            })
            .collect();
        output["part_measures"] = json!(parts);
    }
    if let Some(descriptor) = &analysis.descriptor {
        output["descriptor"] = json!(descriptor.values);
    }
    if include.contains(&Include::Mesh) {
        let vertices: Vec<[f64; 3]> = analysis
            .mesh
            .vertices
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect();
        output["mesh"] = json!({ "vertices": vertices, "faces": analysis.mesh.faces });
    }
}

/// Which hand `graspd grasp` configures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Hand {
    Barrett,
    Parallel,
    None,
}

/// How `graspd grasp` scores three-finger contacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Contact {
    Point,
    Soft,
}

/// When `graspd grasp`'s search stops.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Stop {
    /// After all samples, answering the best.
    Samples,
    /// At the first grasp reaching --threshold (the paper's rule).
    Threshold,
}

#[derive(Debug, clap::Args)]
struct GraspArgs {
    /// The cloud: .json, .ply, .pcd, .xyz or .txt; several files are views of one scene.
    #[arg(required = true)]
    file: Vec<PathBuf>,
    #[command(flatten)]
    scene: SceneArgs,
    /// The cloud's format, when its extension does not say it.
    #[arg(long)]
    format: Option<CloudFormat>,
    /// Extra output, comma-separated.
    #[arg(long, value_delimiter = ',')]
    include: Vec<Include>,
    /// Seed of the random choices: the same seed gives the same grasp.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Coulomb friction coefficient.
    #[arg(long, default_value_t = 1.0)]
    mu: f64,
    /// Triplets sampled at most (N).
    #[arg(long, default_value_t = 400)]
    samples: usize,
    /// With --stop threshold, stop at the first grasp whose eps_L1 reaches this.
    #[arg(long, default_value_t = 0.15)]
    threshold: f64,
    /// When the search stops.
    #[arg(long, value_enum, default_value_t = Stop::Samples)]
    stop: Stop,
    /// The hand to configure: barrett (default), parallel (a two-finger gripper), none.
    #[arg(long, value_enum)]
    hand: Option<Hand>,
    /// The gripper: barrett_bh8, franka_hand (default for --hand parallel), robotiq_2f85.
    #[arg(long)]
    gripper: Option<String>,
    /// Contact model of three-finger grasps (parallel grippers are always soft).
    #[arg(long, value_enum, default_value_t = Contact::Point)]
    contact: Contact,
    /// Distinct grasps to answer with, best first (1 to 50).
    #[arg(long, default_value_t = 1)]
    candidates: usize,
    /// The frame named in the MoveIt shape's headers.
    #[arg(long, default_value = "object")]
    frame_id: String,
}

fn run_grasp(args: GraspArgs) -> Result<Value, String> {
    if !(1..=MAX_CANDIDATES).contains(&args.candidates) {
        return Err(format!(
            "--candidates: expected an integer from 1 to {MAX_CANDIDATES}, got {}",
            args.candidates
        ));
    }
    let hand = args.hand.map(|h| match h {
        Hand::Barrett => HandKind::Barrett,
        Hand::Parallel => HandKind::Parallel,
        Hand::None => HandKind::None,
    });
    let table = GripperTable::default();
    let (hand, gripper) = choose_gripper(hand, args.gripper.as_deref(), &table)
        .map_err(|e| format!("--{}: {}", e.parameter, e.message))?;
    let grasp = GraspOptions {
        mu: args.mu,
        samples: args.samples,
        threshold: args.threshold,
        stop: match args.stop {
            Stop::Samples => StopRule::Samples,
            Stop::Threshold => StopRule::Threshold,
        },
        seed: args.seed,
        contact: match args.contact {
            Contact::Point => ContactModel::Point,
            Contact::Soft => ContactModel::Soft,
        },
        candidates: args.candidates,
        ..GraspOptions::default()
    };
    let views = args.scene.views(&args.file, args.format)?;
    let input = SceneInput {
        views: &views,
        plane: args.scene.plane,
        target: args.scene.target.map(Point::from),
    };
    let scene_options = SceneOptions {
        seed: args.seed,
        ..SceneOptions::default()
    };
    let options = PlanOptions {
        analyze: analyze_options(args.seed, &args.include),
        grasp: with_gripper(grasp, hand, &gripper),
    };
    let ScenePlan {
        plan,
        scene,
        observed,
    } = plan_views(&input, &options, &scene_options, &Cancel::new())
        .map_err(|e| format!("{}: {e}", named(&args.file)))?;
    let mut output = json!({
        "case": plan.case,
        "source": "search",
        "experience_id": null,
        "stored": false,
        "grasp": grasp_json(&plan.grasp.grasp, observed.as_deref()),
        "grasps": grasps_json(&plan.grasp.grasps, observed.as_deref()),
        "candidates": {"requested": args.candidates, "found": plan.grasp.grasps.len()},
        "gripper": gripper.name,
        "object": plan.analysis.object,
        "timings_ms": plan.analysis.timings,
    });
    if let Some(scene) = &scene {
        output["scene"] = serde_json::to_value(scene).map_err(|e| e.to_string())?;
    }
    add_included(&mut output, &plan.analysis, &args.include);
    if args.include.contains(&Include::Moveit) {
        let moveit: Vec<_> = plan
            .grasp
            .grasps
            .iter()
            .enumerate()
            .filter_map(|(i, g)| moveit_grasp(g, i, &gripper, &args.frame_id))
            .collect();
        output["moveit"] = json!(moveit);
    }
    if args.include.contains(&Include::HandSolids) {
        let solids: Vec<_> = (plan.grasp.grasps.iter())
            .map(|g| collision_solids(g, &gripper))
            .collect();
        output["hand_solids"] = json!(solids);
    }
    Ok(output)
}
