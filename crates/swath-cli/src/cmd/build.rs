//! `swath build`: a recorded session (MCAP) or a plain-text recording → a cloud file.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath::replay::{acquire_config, build_session_cloud, BuildOverrides};
use swath_acquire::session::Session;
use swath_acquire::{build_cloud, build_cloud_standstill, AcquireReport};
use swath_cell::Calibration;
use swath_cloud::{pad_to_common_width, PointCloud, Profile};
use swath_io::WriteOptions;
use swath_twin::distance::{distances_to_scene, stats};
use swath_twin::scene::{builtin_scene, builtin_scene_names};

use crate::cmd::inputs::{expand_files, load_cell, pose_convention, read_pose_rows, read_scan_lines};
use crate::output::{print_json, Table};

/// Arguments of `swath build`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A session written by `swath simulate` (or a recorder): .mcap.
    session: Option<PathBuf>,
    /// A SICK LMS400 recording (Scandata Recorder .bin): points in the scanner's frame.
    #[arg(long, conflicts_with_all = ["session", "profiles", "lines"])]
    pub lms400: Option<PathBuf>,
    /// LMS400: along-belt millimetres per encoder tick (default 1: y in ticks).
    #[arg(long, requires = "lms400", allow_hyphen_values = true)]
    pub mm_per_tick: Option<f64>,
    /// LMS400: the recording of the scanner with the encoder, for a scanner without one.
    #[arg(long, requires = "lms400")]
    pub encoder_from: Option<PathBuf>,
    /// LMS400 with --encoder-from: match scans by `scan-counter` (default) or `syscount`.
    #[arg(long = "match", requires = "encoder_from", default_value = "scan-counter")]
    pub match_by: String,
    /// The cloud file to write (.ply, .pcd, .xyz, …).
    #[arg(long)]
    pub out: PathBuf,
    /// Calibration file (mount + time offset) to apply instead of the cell's.
    #[arg(long)]
    calib: Option<PathBuf>,
    /// Time offset δ, ms: the profile stamped t takes the pose at t + δ (wins over --calib).
    #[arg(long, allow_hyphen_values = true)]
    time_offset_ms: Option<f64>,
    /// Longest gap between two poses that may be interpolated across, ms (default 100).
    #[arg(long)]
    max_gap_ms: Option<f64>,
    /// Plain-text recording: profiles as CSV (`t_ns, seq, x0, z0, x1, z1, …`).
    #[arg(long, conflicts_with = "session")]
    profiles: Option<PathBuf>,
    /// Plain-text recording: YAML scan lines (quoted glob or files), one profile per file,
    /// paired with the rows of --poses in natural sort order.
    #[arg(long, num_args = 1.., conflicts_with_all = ["session", "profiles"])]
    lines: Vec<String>,
    /// Poses: CSV (`t_ns` + a pose) with --profiles, or one pose per row with --lines.
    #[arg(long)]
    poses: Option<PathBuf>,
    /// Convention of the pose values (kuka, fanuc, abb, ur, urdf, matrix); plain-text poses
    /// need it unless the --cell file states its robot_convention.
    #[arg(long)]
    pose_format: Option<String>,
    /// Cell configuration (TOML) for plain-text recordings (frames, mount; its
    /// robot_convention reads --poses when --pose-format is not given); default: the built-in cell.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Keep the organised grid (rows = profiles, NaN where invalid) instead of valid points only.
    #[arg(long)]
    pub organised: bool,
}

/// Runs `swath build`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    if let Some(path) = &args.lms400 {
        return crate::cmd::build_lms400::run(args, path, json);
    }
    let overrides = BuildOverrides {
        calibration: args.calib.as_ref().map(|p| Calibration::load(p)).transpose().context("--calib")?,
        time_offset_ms: args.time_offset_ms,
        max_gap_ms: args.max_gap_ms,
    };
    let (cloud, report, accuracy) = if let Some(path) = &args.session {
        let session = crate::cmd::inputs::read_session_file(path)?;
        let (cloud, report, _) = build_session_cloud(&session, &overrides)?;
        let accuracy = truth_accuracy(&session, &cloud)?;
        (cloud, report, accuracy)
    } else if let Some(path) = &args.profiles {
        let (cloud, report) = build_csv(args, path, &overrides)?;
        (cloud, report, None)
    } else if !args.lines.is_empty() {
        let (cloud, report) = build_lines(args, &overrides)?;
        (cloud, report, None)
    } else {
        bail!("give a session file, or --profiles with --poses, or --lines with --poses");
    };
    let out_cloud = if args.organised { cloud.clone() } else { cloud.compacted() };
    swath_io::write_cloud_file(&args.out, &out_cloud, &WriteOptions::default())
        .with_context(|| format!("writing {}", args.out.display()))?;
    report_build(args, &report, &out_cloud, accuracy, json);
    Ok(())
}

/// The session's cell, with a plain-text recording's profiles and poses.
fn text_session(args: &Args, profiles: Vec<Profile>, poses: Vec<(i64, swath_geom::Iso3)>) -> Result<Session> {
    let cell = load_cell(args.cell.as_deref())?;
    Ok(Session { cell_toml: cell.to_toml_string()?, profiles, poses, ..Session::default() })
}

fn build_csv(args: &Args, path: &std::path::Path, overrides: &BuildOverrides) -> Result<(PointCloud, AcquireReport)> {
    let poses_path = args.poses.as_ref().context("--profiles needs --poses (CSV: t_ns + pose)")?;
    let convention = pose_convention(args.pose_format.as_deref(), args.cell.as_deref())?;
    let mut profiles = swath_io::recording::read_profile_csv_file(path)?;
    pad_to_common_width(&mut profiles);
    let poses = swath_io::recording::read_pose_csv_file(poses_path, convention)?;
    let session = text_session(args, profiles, poses)?;
    let config = acquire_config(&session, overrides)?;
    Ok(build_cloud(&session.profiles, &session.poses, &config)?)
}

/// YAML scan lines taken at standstill: profile i at pose row i (`base_from_tcp`), no timing.
fn build_lines(args: &Args, overrides: &BuildOverrides) -> Result<(PointCloud, AcquireReport)> {
    let poses_path = args.poses.as_ref().context("--lines needs --poses (one pose per row)")?;
    let convention = pose_convention(args.pose_format.as_deref(), args.cell.as_deref())?;
    let files = expand_files(&args.lines)?;
    let mut profiles = read_scan_lines(&files)?;
    pad_to_common_width(&mut profiles);
    let poses = read_pose_rows(poses_path, convention)?;
    if poses.len() != profiles.len() {
        bail!("{} scan-line files but {} pose rows in {}: they pair one to one", profiles.len(), poses.len(), poses_path.display());
    }
    let session = text_session(args, profiles, Vec::new())?;
    let config = acquire_config(&session, overrides)?;
    Ok(build_cloud_standstill(&session.profiles, &poses, &config)?)
}

/// Accuracy against the truth, when the session was simulated on a built-in scene.
fn truth_accuracy(session: &Session, cloud: &PointCloud) -> Result<Option<serde_json::Value>> {
    let Some(truth) = &session.truth else { return Ok(None) };
    if !builtin_scene_names().contains(&truth.scene.as_str()) {
        return Ok(None);
    }
    let scene = builtin_scene(&truth.scene)?;
    let valid = cloud.compacted();
    let a = stats(&distances_to_scene(&scene, &valid.positions)?);
    Ok(Some(
        serde_json::json!({ "scene": truth.scene, "points": a.count, "mean_mm": a.mean_mm, "rms_mm": a.rms_mm, "p99_mm": a.p99_mm, "max_mm": a.max_mm }),
    ))
}

fn report_build(args: &Args, report: &AcquireReport, cloud: &PointCloud, accuracy: Option<serde_json::Value>, json: bool) {
    let unposed: Vec<serde_json::Value> = report
        .unposed
        .iter()
        .map(|u| serde_json::json!({ "row": u.row, "seq": u.seq, "stamp_nanos": u.stamp_nanos, "reason": u.reason }))
        .collect();
    let summary = serde_json::json!({
        "out": args.out.display().to_string(),
        "profiles": report.profiles,
        "posed": report.posed,
        "unposed": unposed,
        "sequence_gaps": report.sequence_gaps,
        "valid_points": report.points_valid,
        "points_written": cloud.len(),
        "accuracy": accuracy,
    });
    if json {
        print_json(&summary);
        return;
    }
    let mut t = Table::new(&["", "value"]);
    t.row(&["profiles".to_string(), report.profiles.to_string()]);
    t.row(&["posed".to_string(), report.posed.to_string()]);
    t.row(&["unposed".to_string(), report.unposed.len().to_string()]);
    t.row(&["sequence gaps".to_string(), report.sequence_gaps.len().to_string()]);
    t.row(&["valid points".to_string(), report.points_valid.to_string()]);
    t.row(&["points written".to_string(), cloud.len().to_string()]);
    if let Some(a) = &summary["accuracy"].as_object() {
        t.row(&["RMS to truth mm".to_string(), format!("{:.4}", a["rms_mm"].as_f64().unwrap_or(f64::NAN))]);
    }
    t.row(&["written to".to_string(), args.out.display().to_string()]);
    t.print();
    for u in report.unposed.iter().take(5) {
        eprintln!("unposed row {} (seq {}): {}", u.row, u.seq, u.reason);
    }
    if report.unposed.len() > 5 {
        eprintln!("… and {} more unposed rows (see --json)", report.unposed.len() - 5);
    }
}
