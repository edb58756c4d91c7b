//! `swath` — glue that brings the Swath crates together: argument parsing, human tables and
//! `--json` output, progress bars, and exit codes decided in one place.

mod cmd;
mod output;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Calibrated, registered 3D point clouds from 2D laser line profilers and LiDARs on robots.
#[derive(Debug, Parser)]
#[command(
    name = "swath",
    version,
    propagate_version = true,
    about = "Calibrated, registered 3D point clouds from 2D laser line profilers and LiDARs moved by robots, conveyors and rotary stages."
)]
struct Cli {
    /// Print machine-readable JSON on stdout instead of tables.
    #[arg(long, global = true)]
    json: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Describe a cloud or mesh file: format, counts, bounds, attributes, organised dimensions.
    Info(cmd::info::Args),
    /// Convert between cloud / mesh formats, chosen by file extension.
    Convert(cmd::convert::Args),
    /// The steel-node scan on the built-in simulated cell: six sweeps, clouds, accuracy.
    Demo(cmd::demo::Args),
    /// Simulate a capture on the digital twin and record it as an MCAP session.
    Simulate(cmd::simulate::Args),
    /// Build a cloud from a session or a plain-text recording.
    Build(cmd::build::Args),
    /// The cell configuration: frames, mount, time offset.
    #[command(subcommand)]
    Cell(cmd::cell::CellCommand),
    /// Calibrate the profiler's mount (and clock offset) from target scans.
    #[command(subcommand)]
    Calibrate(cmd::calibrate::CalibrateCommand),
    /// Draw a cloud as a PNG picture (by height, intensity, width or scan; rainbow or grey).
    Render(cmd::render::Args),
    /// Robot pose conventions.
    #[command(subcommand)]
    Pose(cmd::pose::PoseCommand),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let json = cli.json;
    let result = match cli.command {
        Command::Info(args) => cmd::info::run(&args, json),
        Command::Convert(args) => cmd::convert::run(&args, json),
        Command::Pose(command) => cmd::pose::run(&command, json),
        Command::Demo(args) => cmd::demo::run(&args, json),
        Command::Simulate(args) => cmd::simulate::run(&args, json),
        Command::Build(args) => cmd::build::run(&args, json),
        Command::Cell(command) => cmd::cell::run(&command, json),
        Command::Calibrate(command) => cmd::calibrate::run(&command, json),
        Command::Render(args) => cmd::render::run(&args, json),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            if json {
                output::emit(&format!("{}\n", serde_json::json!({ "error": format!("{err:#}") })));
            }
            eprintln!("error: {err:#}");
            ExitCode::from(1)
        }
    }
}
