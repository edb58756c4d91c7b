//! `swath` — glue that brings the Swath crates together: argument parsing, human tables and
//! `--json` output, progress bars, and exit codes decided in one place.

mod argv;
mod clock;
mod cmd;
mod output;
mod picture;
mod preflight;

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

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
    /// Draw a cloud (by height, intensity, width or scan) or a mesh (shaded) as a PNG or JPEG picture.
    Render(cmd::render::Args),
    /// Surfaces from clouds: `grid` meshes one sweep in profile order, `tsdf` fuses sweeps into one surface.
    #[command(subcommand)]
    Mesh(cmd::mesh::MeshCommand),
    /// Smooth a mesh: `taubin` (λ/μ, without shrinkage).
    #[command(subcommand)]
    Smooth(cmd::smooth::SmoothCommand),
    /// Robot pose conventions.
    #[command(subcommand)]
    Pose(cmd::pose::PoseCommand),
    /// Planning: `script` expands a trajectory script into targets, `export` writes a plan as a
    /// robot program (KRL, RAPID, URScript, FANUC TP, CSV), `raster` a tool path over a surface.
    #[command(subcommand)]
    Plan(cmd::plan::PlanCommand),
    /// Filter a cloud: voxel downsampling, outlier removal, crop box.
    #[command(subcommand)]
    Filter(cmd::filter::FilterCommand),
    /// Estimate normals (PCA), oriented toward each point's sensor position.
    Normals(cmd::normals::Args),
    /// Register clouds into one frame: `icp` aligns one cloud onto another, `multiway` N scans,
    /// `cad` a scan onto a reference mesh.
    #[command(subcommand)]
    Register(cmd::register::RegisterCommand),
    /// Signed deviation of a scan (or a mesh's vertices) from a reference mesh, after a best fit.
    Deviation(cmd::deviation::Args),
    /// Planes, cylinders or spheres in a cloud (RANSAC + least squares), largest first.
    Shapes(cmd::shapes::Args),
    /// Obstacles in a double hull from a 360° LiDAR cloud: block frame, stiffeners excluded, boxes.
    Obstacles(cmd::obstacles::Args),
    /// Weld seams: concave junctions of two surfaces as paths with tangents and torch normals.
    Seams(cmd::seams::Args),
    /// Part measurement: `part` — centre, clockwise border distances, border height.
    #[command(subcommand)]
    Measure(cmd::measure::MeasureCommand),
    /// Ultrasonic thickness: `ascan` per trace of a pulse-echo A-scan record.
    #[command(subcommand)]
    Thickness(cmd::thickness::ThicknessCommand),
    /// The scanner as an MQTT device (embedded broker by default): capture, export, state.
    Serve(cmd::serve::Args),
    /// A simulated robot on an MQTT broker: MoveLinear, RunPath, its state at 50 Hz.
    RobotSim(cmd::robot_sim::Args),
    /// Modbus TCP for the ceramic cell: `serve` the latest part measurement to the robot.
    #[command(subcommand)]
    Modbus(cmd::modbus::ModbusCommand),
    /// Look at clouds, meshes, seams, boxes and plans in the browser (a local page).
    View(cmd::view::Args),
    /// Fake sensors on their own protocols, backed by the twin: `hokuyo` (SCIP 2.0 over TCP).
    #[command(subcommand)]
    Fake(cmd::fake::FakeCommand),
}

fn main() -> ExitCode {
    let args = argv::plain_numbers(std::env::args_os());
    let json = argv::asks_for_json(&args);
    let parsed = Cli::command().try_get_matches_from(args).and_then(|m| Cli::from_arg_matches(&m).map(|cli| (cli, m)));
    let (cli, matches) = match parsed {
        Ok(parsed) => parsed,
        Err(err) => return usage_error(&err, json),
    };
    let json = cli.json;
    match preflight::check_outputs(&matches).and_then(|()| run(cli.command, json)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            let message = output::error_message(&err);
            if json {
                output::emit(&format!("{}\n", serde_json::json!({ "error": message, "kind": "failure" })));
            }
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
    }
}

/// Runs one command.
fn run(command: Command, json: bool) -> anyhow::Result<()> {
    match command {
        Command::Info(args) => cmd::info::run(&args, json),
        Command::Convert(args) => cmd::convert::run(&args, json),
        Command::Pose(command) => cmd::pose::run(&command, json),
        Command::Plan(command) => cmd::plan::run(&command, json),
        Command::Demo(args) => cmd::demo::run(&args, json),
        Command::Simulate(args) => cmd::simulate::run(&args, json),
        Command::Build(args) => cmd::build::run(&args, json),
        Command::Cell(command) => cmd::cell::run(&command, json),
        Command::Calibrate(command) => cmd::calibrate::run(&command, json),
        Command::Render(args) => cmd::render::run(&args, json),
        Command::Mesh(command) => cmd::mesh::run(&command, json),
        Command::Smooth(command) => cmd::smooth::run(&command, json),
        Command::Filter(command) => cmd::filter::run(&command, json),
        Command::Normals(args) => cmd::normals::run(&args, json),
        Command::Register(command) => cmd::register::run(&command, json),
        Command::Deviation(args) => cmd::deviation::run(&args, json),
        Command::Shapes(args) => cmd::shapes::run(&args, json),
        Command::Obstacles(args) => cmd::obstacles::run(&args, json),
        Command::Seams(args) => cmd::seams::run(&args, json),
        Command::Measure(command) => cmd::measure::run(&command, json),
        Command::Thickness(command) => cmd::thickness::run(&command, json),
        Command::Serve(args) => cmd::serve::run(&args, json),
        Command::RobotSim(args) => cmd::robot_sim::run(&args, json),
        Command::Modbus(command) => cmd::modbus::run(&command, json),
        Command::View(args) => cmd::view::run(&args, json),
        Command::Fake(command) => cmd::fake::run(&command, json),
    }
}

/// A command line clap could not parse: its message on stderr, and with `--json` also a JSON
/// object `{"error": …, "kind": "usage"}` on stdout; exit 2. Help and version print as usual.
fn usage_error(err: &clap::Error, json: bool) -> ExitCode {
    if !err.use_stderr() {
        let _ = err.print();
        return ExitCode::SUCCESS;
    }
    if json {
        let message = output::usage_message(&err.to_string());
        output::emit(&format!("{}\n", serde_json::json!({ "error": message, "kind": "usage" })));
    }
    let _ = err.print();
    ExitCode::from(2)
}
