//! The command line: `graspd analyze`, and the commands of the later stages. Arguments are
//! parsed into validated types here, once; errors go to stderr as one line.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use serde_json::{Value, json};

use crate::descriptor::DescriptorOptions;
use crate::io::{CloudFormat, MeshFormat, read_cloud_file, write_mesh};
use crate::planner::{AnalyzeOptions, Cancel, analyze};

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
}

/// What `--include` may add to the output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Include {
    Mesh,
    Parts,
    Descriptor,
}

#[derive(Debug, clap::Args)]
struct AnalyzeArgs {
    /// The cloud: .json, .ply, .pcd, .xyz or .txt.
    file: PathBuf,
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
        Command::Analyze(args) => run_analyze(args),
    };
    match result {
        Ok(output) => {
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
    let cloud = read_cloud_file(&args.file, args.format).map_err(|e| e.to_string())?;
    let options = AnalyzeOptions {
        seed: args.seed,
        descriptor: args
            .include
            .contains(&Include::Descriptor)
            .then(DescriptorOptions::default),
        ..AnalyzeOptions::default()
    };
    let analysis = analyze(&cloud, &options, &Cancel::new())
        .map_err(|e| format!("{}: {e}", args.file.display()))?;
    if let (Some(path), Some(format)) = (&args.mesh_out, mesh_format) {
        std::fs::write(path, write_mesh(&analysis.mesh, format))
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    let mut output = serde_json::to_value(&analysis.object).map_err(|e| e.to_string())?;
    output["timings_ms"] = serde_json::to_value(&analysis.timings).map_err(|e| e.to_string())?;
    if let Some(descriptor) = &analysis.descriptor {
        output["descriptor"] = json!(descriptor.values);
    }
    if args.include.contains(&Include::Mesh) {
        let vertices: Vec<[f64; 3]> = analysis
            .mesh
            .vertices
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect();
        output["mesh"] = json!({ "vertices": vertices, "faces": analysis.mesh.faces });
    }
    Ok(output)
}
