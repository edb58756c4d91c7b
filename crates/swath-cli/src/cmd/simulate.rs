//! `swath simulate`: record a capture of the digital twin to an MCAP session.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath::jobs::steel_node_scan::{PreparedScene, ScanJob};
use swath::jobs::twin_calibration_capture::{record_calibration_session, CalibrationCapture};
use swath::jobs::twin_tcp_marker_capture::{record_tcp_marker_session, TcpMarkerCapture};
use swath::replay::{build_session_cloud, record_session, BuildOverrides};
use swath_acquire::session::write_session;
use swath_io::WriteOptions;

use crate::cmd::inputs::{load_cell, load_scene, parse_xyz};
use crate::output::{print_json, Table};

/// Arguments of `swath simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The session file to write (.mcap).
    #[arg(long)]
    out: PathBuf,
    /// A built-in scene name, or a mesh file in robot-base coordinates, mm.
    #[arg(long, default_value = "steel-node")]
    scene: String,
    /// Centre the sweeps look at, "X,Y,Z" mm, base frame (default: the scene's scan centre).
    #[arg(long, allow_hyphen_values = true)]
    center: Option<String>,
    /// Which of the six steel-node sweeps to record, e.g. "0,3" (default: all six).
    #[arg(long, value_delimiter = ',')]
    sweeps: Vec<usize>,
    /// Cell configuration (TOML); default: the built-in simulated cell.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Seed of all simulated noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// What to capture: the steel-node job's six sweeps, or the calibration plan (six passes
    /// over the built-in cuboid, opposite directions, two tilts; the session's cell then holds a
    /// deliberately wrong mount and no time offset, for `swath calibrate time|scene`), or the
    /// TCP plan (six short passes over the reflective marker of the built-in `tcp-marker`, the
    /// session's mount rotated by about a degree, for `swath calibrate tcp`).
    #[arg(long, value_enum, default_value = "steel-node")]
    plan: Plan,
    /// Profile spacing along each sweep, mm (default 0.1; 0.8 for the calibration plan).
    #[arg(long)]
    spacing_mm: Option<f64>,
    /// Samples per profile (default 3200; 400 for the calibration plan, 800 for tcp-marker).
    #[arg(long)]
    samples: Option<usize>,
    /// Robot speed along the sweeps, mm/s.
    #[arg(long, default_value_t = 100.0)]
    speed_mm_s: f64,
    /// Transport latency of the robot's pose stream, ms (the true time offset).
    #[arg(long, default_value_t = 12.0, allow_hyphen_values = true)]
    latency_ms: f64,
    /// Time offset the recorded cell claims, ms (default: the true latency, i.e. a calibrated
    /// cell; give 0 to record an uncalibrated one for `swath calibrate time`).
    #[arg(long, allow_hyphen_values = true)]
    record_offset_ms: Option<f64>,
    /// Also write the cloud built straight from the simulation (before recording), to compare
    /// with `swath build` of the session.
    #[arg(long)]
    cloud_out: Option<PathBuf>,
}

/// Which capture `swath simulate` records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Plan {
    /// The steel-node job's six sweeps about the part centre.
    SteelNode,
    /// Six calibration passes over the cuboid.
    Calibration,
    /// Six touches of the reflective TCP marker, 10 mm/s.
    TcpMarker,
}

/// Runs `swath simulate`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    if !(args.latency_ms.is_finite() && args.speed_mm_s.is_finite() && args.speed_mm_s > 0.0) {
        bail!("--latency-ms must be finite and --speed-mm-s finite and > 0");
    }
    let cell = load_cell(args.cell.as_deref())?;
    if args.plan == Plan::Calibration {
        return run_calibration_plan(args, &cell, json);
    }
    if args.plan == Plan::TcpMarker {
        return run_tcp_marker_plan(args, &cell, json);
    }
    let scene = load_scene(&args.scene)?;
    let center = args.center.as_deref().map(|c| parse_xyz(c, "--center")).transpose()?;
    let mut job = ScanJob::steel_node(scene, center, &cell, args.seed)?;
    job.sweep.profile_spacing_mm = args.spacing_mm.unwrap_or(0.1);
    job.sweep.speed_mm_s = args.speed_mm_s;
    job.profiler.samples = args.samples.unwrap_or(3200);
    job.sweep.robot.latency_nanos = (args.latency_ms * 1e6).round() as i64;
    job.acquire.time_offset_nanos = (args.record_offset_ms.unwrap_or(args.latency_ms) * 1e6).round() as i64;
    let sweeps: Vec<usize> = if args.sweeps.is_empty() { (0..job.paths.len()).collect() } else { args.sweeps.clone() };
    if let Some(bad) = sweeps.iter().find(|&&i| i >= job.paths.len()) {
        bail!("--sweeps: there is no sweep {bad} (the job has {})", job.paths.len());
    }

    let prepared = PreparedScene::new(&job.scene)?;
    let session = record_session(&job, &prepared, &sweeps, &cell)?;
    write_session(&args.out, &session).with_context(|| format!("writing {}", args.out.display()))?;
    if let Some(path) = &args.cloud_out {
        let (cloud, _, _) = build_session_cloud(&session, &BuildOverrides::default())?;
        swath_io::write_cloud_file(path, &cloud.compacted(), &WriteOptions::default())?;
    }
    let summary = serde_json::json!({
        "session": args.out.display().to_string(),
        "scene": job.scene.name,
        "sweeps": sweeps,
        "profiles": session.profiles.len(),
        "poses": session.poses.len(),
        "latency_ms": args.latency_ms,
        "recorded_time_offset_ms": job.acquire.time_offset_nanos as f64 * 1e-6,
    });
    if json {
        print_json(&summary);
    } else {
        let mut t = Table::new(&["", "value"]);
        for key in ["session", "scene", "profiles", "poses", "latency_ms", "recorded_time_offset_ms"] {
            t.row(&[key.to_string(), summary[key].to_string().trim_matches('"').to_string()]);
        }
        t.print();
    }
    Ok(())
}

/// Records the calibration plan (see `swath::jobs::twin_calibration_capture`).
fn run_calibration_plan(args: &Args, cell: &swath_cell::CellConfig, json: bool) -> Result<()> {
    let defaults = CalibrationCapture::default();
    let capture = CalibrationCapture {
        latency_nanos: (args.latency_ms * 1e6).round() as i64,
        samples: args.samples.unwrap_or(defaults.samples),
        spacing_mm: args.spacing_mm.unwrap_or(defaults.spacing_mm),
        seed: args.seed,
        ..defaults
    };
    let session = record_calibration_session(cell, &capture)?;
    write_session(&args.out, &session).with_context(|| format!("writing {}", args.out.display()))?;
    let summary = serde_json::json!({
        "session": args.out.display().to_string(),
        "plan": "calibration",
        "scene": "cuboid",
        "passes": 6,
        "profiles": session.profiles.len(),
        "poses": session.poses.len(),
        "latency_ms": args.latency_ms,
        "recorded_time_offset_ms": 0.0,
        "true_flange_from_sensor": swath_geom::matrix_rows(&cell.flange_from_sensor),
    });
    if json {
        print_json(&summary);
    } else {
        let mut t = Table::new(&["", "value"]);
        for key in ["session", "plan", "profiles", "poses", "latency_ms", "recorded_time_offset_ms"] {
            t.row(&[key.to_string(), summary[key].to_string().trim_matches('"').to_string()]);
        }
        t.print();
    }
    Ok(())
}

/// Records the TCP plan: six touches of the reflective marker (see `swath::jobs::twin_tcp_marker_capture`).
/// The plan's own 10 mm/s and synchronised clock hold: `--speed-mm-s` and `--latency-ms` are not used.
fn run_tcp_marker_plan(args: &Args, cell: &swath_cell::CellConfig, json: bool) -> Result<()> {
    let defaults = TcpMarkerCapture::default();
    let capture = TcpMarkerCapture {
        samples: args.samples.unwrap_or(defaults.samples),
        spacing_mm: args.spacing_mm.unwrap_or(defaults.spacing_mm),
        seed: args.seed,
        ..defaults
    };
    let session = record_tcp_marker_session(cell, &capture)?;
    write_session(&args.out, &session).with_context(|| format!("writing {}", args.out.display()))?;
    let true_tcp = cell.flange_from_sensor * swath_geom::Point3::new(0.0, 0.0, swath_twin::plans::MARKER_TCP_DISTANCE_MM);
    let summary = serde_json::json!({
        "session": args.out.display().to_string(),
        "plan": "tcp-marker",
        "scene": "tcp-marker",
        "passes": swath_twin::plans::MARKER_TOUCH_VIEWS.len(),
        "profiles": session.profiles.len(),
        "poses": session.poses.len(),
        "true_tcp_in_flange_mm": [true_tcp.x, true_tcp.y, true_tcp.z],
        "true_flange_from_sensor": swath_geom::matrix_rows(&cell.flange_from_sensor),
    });
    if json {
        print_json(&summary);
    } else {
        let mut t = Table::new(&["", "value"]);
        for key in ["session", "plan", "passes", "profiles", "poses", "true_tcp_in_flange_mm"] {
            t.row(&[key.to_string(), summary[key].to_string().trim_matches('"').to_string()]);
        }
        t.print();
    }
    Ok(())
}
