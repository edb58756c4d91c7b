//! `swath calibrate`: the profiler's mount (and clock offset) from target scans, with a
//! residual table per pose, a residual plot, σ that can be trusted, and the calibration file
//! `swath build --calib` reads.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath::jobs::session_sweeps::sweeps_of_session;
use swath::jobs::twin_tcp_marker_capture::marker_passes_of_session;
use swath_calib::{
    calibrate_plane, calibrate_scene_consistency, calibrate_sphere, calibrate_tcp_from_marker, calibrate_time_and_mount, residual_svg,
    CenterSide, ConsistencyOptions, ConsistencyStats, FitVerdict, MarkerOptions, MountCalibration, ParameterSigma, PlaneOptions,
    PlaneProblem, PoseResidual, SphereOptions, SphereProblem, SweepData, TimeMountOptions,
};
use swath_cell::{Calibration, CalibrationSigma, CellConfig, ResidualStats};
use swath_cloud::Profile;
use swath_geom::pose::Convention;
use swath_geom::Iso3;

use crate::clock::now_rfc3339;
use crate::cmd::inputs::{expand_files, load_cell, parse_xyz, pose_convention, read_pose_rows, read_scan_lines};
use crate::output::{emit, print_json, Table};

/// Calibration subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum CalibrateCommand {
    /// Mount from profiles of a fixed sphere (radius known or estimated).
    Sphere(SphereArgs),
    /// Mount from profiles of a flat plate of unknown position; names unobservable directions.
    Plane(PlaneArgs),
    /// Clock offset jointly with the mount, from sweeps of a static scene in opposite
    /// directions at ≥ 100 mm/s (sessions: `swath simulate --plan calibration`, or recorded).
    Time(SessionArgs),
    /// Mount from the consistency of two or more scans of any static scene (point-to-plane).
    Scene(SessionArgs),
    /// TCP (the line middle at 380 mm) in the flange from passes over a reflective marker
    /// (sessions: `swath simulate --plan tcp-marker`, or recorded touches).
    Tcp(TcpArgs),
}

/// Arguments of `swath calibrate tcp`.
#[derive(Debug, clap::Args)]
pub struct TcpArgs {
    /// Session file (.mcap); each sweep (cut at pauses of the pose stream) is one pass.
    session: PathBuf,
    /// Marker centre in base, "X,Y,Z" mm, when known (e.g. located by a scan); else estimated.
    #[arg(long, allow_hyphen_values = true)]
    marker: Option<String>,
    /// Write the session's cell (TOML, `--cell` of the other commands) here with its
    /// `flange_from_tcp` replaced by the TCP frame found; a comment header carries σ and RMS.
    #[arg(long)]
    out: Option<PathBuf>,
    #[command(flatten)]
    acceptance: Acceptance,
}

/// Arguments of `swath calibrate time|scene`.
#[derive(Debug, clap::Args)]
pub struct SessionArgs {
    /// Session files (.mcap); each is cut into sweeps at pauses of its pose stream.
    #[arg(required = true)]
    sessions: Vec<PathBuf>,
    /// Write the calibration file (TOML) here, for `swath build --calib`.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Clock offset, ms: the start value (time) or the value held fixed (scene); default: the cell's.
    #[arg(long, allow_hyphen_values = true)]
    time_offset_ms: Option<f64>,
    #[command(flatten)]
    acceptance: Acceptance,
}

/// Profiles and the robot poses they were taken at.
#[derive(Debug, clap::Args)]
pub struct TargetInputs {
    /// Profile files: a quoted glob or a list (YAML scan lines), paired with the pose rows in
    /// natural sort order.
    #[arg(long, num_args = 1.., required = true)]
    lines: Vec<String>,
    /// Pose file: one `base_from_flange` per row, in --pose-format.
    #[arg(long)]
    poses: PathBuf,
    /// Convention of the pose rows (kuka, fanuc, abb, ur, urdf, matrix); needed unless the
    /// --cell file states its robot_convention.
    #[arg(long)]
    pose_format: Option<String>,
    /// Cell configuration (TOML): its robot_convention reads --poses when --pose-format is not
    /// given; for `plane` its mount is also the starting guess.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Write the calibration file (TOML) here, for `swath build --calib`.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write the residual-per-pose plot (SVG) here.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Skip the leave-one-pose-out jackknife (faster; σ from the Jacobian only).
    #[arg(long)]
    no_jackknife: bool,
    #[command(flatten)]
    acceptance: Acceptance,
}

/// What to do with an implausible fit.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct Acceptance {
    /// Keep a fit that fails the plausibility checks (RMS above max(1 mm, 10 × the noise), or
    /// a jackknife shift above 5 mm / 2°): write its file and exit 0.
    #[arg(long)]
    accept_poor_fit: bool,
}

/// Arguments of `swath calibrate sphere`.
#[derive(Debug, clap::Args)]
pub struct SphereArgs {
    #[command(flatten)]
    inputs: TargetInputs,
    /// Sphere radius, mm (held fixed); estimated when omitted.
    #[arg(long)]
    radius: Option<f64>,
    /// Side of the laser plane the sphere centre lies on, in sensor Y.
    #[arg(long, value_enum, default_value = "negative-y")]
    center_side: Side,
}

/// Arguments of `swath calibrate plane`.
#[derive(Debug, clap::Args)]
pub struct PlaneArgs {
    #[command(flatten)]
    inputs: TargetInputs,
    /// Starting mount: the 16 numbers of its 4×4 matrix, row-major (mm), separated by spaces
    /// or commas; default: the cell's mount.
    #[arg(long, num_args = 1..=16, value_delimiter = ',', allow_negative_numbers = true, value_name = "M")]
    initial: Option<Vec<f64>>,
}

/// Sensor-Y side of the sphere centre.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum Side {
    /// Centre at negative sensor Y.
    NegativeY,
    /// Centre at positive sensor Y.
    PositiveY,
}

/// Runs a calibration subcommand.
pub fn run(command: &CalibrateCommand, json: bool) -> Result<()> {
    match command {
        CalibrateCommand::Sphere(args) => sphere(args, json),
        CalibrateCommand::Plane(args) => plane(args, json),
        CalibrateCommand::Time(args) => from_sessions(args, true, json),
        CalibrateCommand::Scene(args) => from_sessions(args, false, json),
        CalibrateCommand::Tcp(args) => tcp(args, json),
    }
}

/// Profiles and poses, checked to pair one to one.
fn load_inputs(inputs: &TargetInputs) -> Result<(Vec<PathBuf>, Vec<Profile>, Vec<Iso3>)> {
    let convention = pose_convention(inputs.pose_format.as_deref(), inputs.cell.as_deref())?;
    let files = expand_files(&inputs.lines)?;
    let profiles = read_scan_lines(&files)?;
    let poses = read_pose_rows(&inputs.poses, convention)?;
    if poses.len() != profiles.len() {
        bail!(
            "{} profile files but {} pose rows in {}: each profile needs the pose it was taken at",
            profiles.len(),
            poses.len(),
            inputs.poses.display()
        );
    }
    Ok((files, profiles, poses))
}

fn sphere(args: &SphereArgs, json: bool) -> Result<()> {
    let (files, profiles, base_from_flange) = load_inputs(&args.inputs)?;
    if let Some(r) = args.radius {
        if !(r.is_finite() && r > 0.0) {
            bail!("--radius must be a positive number of mm, got {r}");
        }
    }
    let center_side = match args.center_side {
        Side::NegativeY => CenterSide::NegativeY,
        Side::PositiveY => CenterSide::PositiveY,
    };
    let problem = SphereProblem { profiles, base_from_flange, radius_mm: args.radius, center_side };
    let options = SphereOptions { jackknife: !args.inputs.no_jackknife, ..SphereOptions::default() };
    let result = calibrate_sphere(&problem, &options).map_err(|e| name_input(e, &files, &args.inputs.poses))?;
    let mut t = Table::new(&["", "value"]);
    t.row(&["RMS point-to-sphere mm".to_string(), format!("{:.4}", result.mount.rms_mm)]);
    t.row(&["points".to_string(), result.mount.points.to_string()]);
    t.row(&[format!("radius mm{}", if result.radius_estimated { " (estimated)" } else { "" }), format!("{:.4}", result.radius_mm)]);
    t.row(&["sphere centre mm".to_string(), format_xyz(&result.sphere_center_in_base)]);
    report_target(&args.inputs, &files, &result.mount, serde_json::to_value(&result)?, &t, json)
}

fn plane(args: &PlaneArgs, json: bool) -> Result<()> {
    let (files, profiles, base_from_flange) = load_inputs(&args.inputs)?;
    let nominal = match &args.initial {
        Some(values) if values.len() != 16 => bail!("--initial takes the 16 numbers of a 4×4 matrix, got {}", values.len()),
        Some(values) => swath_geom::pose::iso_from_values(Convention::Matrix, values).context("--initial")?,
        None => load_cell(args.inputs.cell.as_deref())?.flange_from_sensor,
    };
    let problem = PlaneProblem { profiles, base_from_flange, nominal_flange_from_sensor: nominal };
    let options = PlaneOptions { jackknife: !args.inputs.no_jackknife, ..PlaneOptions::default() };
    let result = calibrate_plane(&problem, &options).map_err(|e| name_input(e, &files, &args.inputs.poses))?;
    let mut t = Table::new(&["", "value"]);
    t.row(&["RMS point-to-plane mm".to_string(), format!("{:.4}", result.mount.rms_mm)]);
    t.row(&["points".to_string(), result.mount.points.to_string()]);
    let observable = match result.mount.observability.unobservable.len() {
        0 => "all 6 mount parameters".to_string(),
        n => format!("{n} direction(s) NOT observable"),
    };
    t.row(&["observable".to_string(), observable]);
    report_target(&args.inputs, &files, &result.mount, serde_json::to_value(&result)?, &t, json)
}

/// A calibration error about one profile or pose, with the file (or pose row) named and
/// counted from 1 as the files are.
fn name_input(error: swath_calib::Error, files: &[PathBuf], poses: &std::path::Path) -> anyhow::Error {
    if let Some(file) = error.profile_index().and_then(|i| files.get(i)) {
        return anyhow::Error::new(error).context(format!("{}", file.display()));
    }
    if let Some(row) = error.pose_index() {
        return anyhow::Error::new(error).context(format!("{} row {}", poses.display(), row + 1));
    }
    error.into()
}

/// Writes the calibration file (when the fit is plausible or accepted) and the SVG, prints
/// JSON or the tables, then fails an implausible fit unless `--accept-poor-fit`.
fn report_target(
    inputs: &TargetInputs,
    files: &[PathBuf],
    fit: &MountCalibration,
    mut value: serde_json::Value,
    summary: &Table,
    json: bool,
) -> Result<()> {
    if let Some(path) = &inputs.svg {
        std::fs::write(path, residual_svg(&fit.per_pose)).with_context(|| format!("writing {}", path.display()))?;
        value["svg"] = serde_json::json!(path.display().to_string());
    }
    let keep = kept(&fit.verdict, inputs.acceptance);
    if let Some(path) = inputs.out.as_ref().filter(|_| keep) {
        let mut source: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
        source.push(inputs.poses.display().to_string());
        let max_mm = fit.per_pose.iter().map(|p| p.max_mm).fold(0.0, f64::max);
        let calibration = Calibration {
            flange_from_sensor: fit.flange_from_sensor,
            time_offset_ms: 0.0,
            sigma: sigma_of(&fit.uncertainty.parameters),
            source,
            residuals: ResidualStats { rms_mm: fit.rms_mm, max_mm, count: fit.points },
            created: now_rfc3339(),
        };
        calibration.save(path).with_context(|| format!("writing {}", path.display()))?;
        value["calibration_file"] = serde_json::json!(path.display().to_string());
    }
    if json {
        print_json(&value);
    } else {
        summary.print();
        print_human(&fit.flange_from_sensor, &fit.uncertainty.parameters, &fit.per_pose, &fit.notes);
    }
    fail_unless_kept(&fit.verdict, inputs.acceptance, inputs.out.as_ref())
}

/// True when a fit's results may be written: plausible, or accepted with `--accept-poor-fit`.
fn kept(verdict: &FitVerdict, acceptance: Acceptance) -> bool {
    verdict.plausible || acceptance.accept_poor_fit
}

/// The error of an implausible fit that was not accepted (call after the output is printed).
fn fail_unless_kept(verdict: &FitVerdict, acceptance: Acceptance, out: Option<&PathBuf>) -> Result<()> {
    if kept(verdict, acceptance) {
        return Ok(());
    }
    let unwritten = out.map_or(String::new(), |p| format!(" {} was not written;", p.display()));
    bail!("{}{unwritten} --accept-poor-fit keeps the fit anyway.", verdict.message())
}

/// The sweeps of every session, the first session's cell, and the profiles that fell outside
/// every sweep.
fn load_sweeps(paths: &[PathBuf]) -> Result<(Vec<SweepData>, CellConfig, usize)> {
    let mut sweeps = Vec::new();
    let mut cell = None;
    let mut orphans = 0;
    for path in paths {
        let session = crate::cmd::inputs::read_session_file(path)?;
        let this_cell = if session.cell_toml.trim().is_empty() {
            CellConfig::default()
        } else {
            CellConfig::from_toml_str(&session.cell_toml, &path.display().to_string())?
        };
        let (mut these, lost) = sweeps_of_session(&session, &this_cell.flange_from_tcp);
        sweeps.append(&mut these);
        orphans += lost;
        cell.get_or_insert(this_cell);
    }
    let cell = cell.context("no session given")?;
    if sweeps.len() < 2 {
        bail!("{} sweep(s) found in the sessions: the calibration compares two or more sweeps", sweeps.len());
    }
    Ok((sweeps, cell, orphans))
}

/// What the two session calibrations (time, scene) share in their output.
struct SessionFit {
    mount: Iso3,
    time_offset_ms: f64,
    sigma: Vec<ParameterSigma>,
    before: ConsistencyStats,
    after: ConsistencyStats,
    verdict: FitVerdict,
    notes: Vec<String>,
    value: serde_json::Value,
}

/// Runs the joint time + mount calibration (`with_time`) or the mount-only one at the given
/// offset.
fn session_fit(sweeps: &[SweepData], cell: &CellConfig, offset_ms: f64, with_time: bool) -> Result<SessionFit> {
    if !offset_ms.is_finite() {
        bail!("the clock offset must be a finite number of ms, got {offset_ms}");
    }
    let offset_nanos = (offset_ms * 1e6).round() as i64;
    Ok(if with_time {
        let options = TimeMountOptions { initial_time_offset_nanos: offset_nanos, ..TimeMountOptions::default() };
        let r = calibrate_time_and_mount(sweeps, &cell.flange_from_sensor, &options)?;
        let mut value = serde_json::to_value(&r)?;
        let time_offset_ms = r.time_offset_nanos as f64 * 1e-6;
        let sigma = sigmas_in_ms(r.sigma);
        value["time_offset_ms"] = serde_json::json!(time_offset_ms);
        value["sigma"] = serde_json::to_value(&sigma)?;
        SessionFit {
            mount: r.flange_from_sensor,
            time_offset_ms,
            sigma,
            before: r.before,
            after: r.after,
            verdict: r.verdict,
            notes: r.notes,
            value,
        }
    } else {
        let r = calibrate_scene_consistency(sweeps, &cell.flange_from_sensor, offset_nanos, &ConsistencyOptions::default())?;
        let value = serde_json::to_value(&r)?;
        SessionFit {
            mount: r.flange_from_sensor,
            time_offset_ms: offset_ms,
            sigma: r.sigma,
            before: r.before,
            after: r.after,
            verdict: r.verdict,
            notes: r.notes,
            value,
        }
    })
}

/// The library's σ with a time parameter's (ns) in ms, as the CLI and the files speak.
fn sigmas_in_ms(sigmas: Vec<ParameterSigma>) -> Vec<ParameterSigma> {
    sigmas
        .into_iter()
        .map(|p| match p.unit {
            "ns" => ParameterSigma::new(&p.name, "ms", p.jacobian_sigma * 1e-6, p.jackknife_sigma.map(|s| s * 1e-6)),
            _ => p,
        })
        .collect()
}

fn from_sessions(args: &SessionArgs, with_time: bool, json: bool) -> Result<()> {
    let (sweeps, cell, orphans) = load_sweeps(&args.sessions)?;
    let offset_ms = args.time_offset_ms.unwrap_or(cell.time_offset_ms);
    let fit = session_fit(&sweeps, &cell, offset_ms, with_time)?;
    let mut value = fit.value.clone();
    value["sweeps"] = serde_json::json!(sweeps.len());
    value["profiles_outside_sweeps"] = serde_json::json!(orphans);
    value["rms_mm"] = serde_json::json!(fit.after.rms_mm);
    if let Some(path) = args.out.as_ref().filter(|_| kept(&fit.verdict, args.acceptance)) {
        let mut cal_sigma = sigma_of(&fit.sigma);
        cal_sigma.time_offset_ms = fit.sigma.iter().find(|p| p.name == "dt").map_or(0.0, |p| p.sigma);
        let source = args.sessions.iter().map(|p| p.display().to_string()).collect();
        let residuals = ResidualStats { rms_mm: fit.after.rms_mm, max_mm: 0.0, count: fit.after.pairs };
        let calibration = Calibration {
            flange_from_sensor: fit.mount,
            time_offset_ms: fit.time_offset_ms,
            sigma: cal_sigma,
            source,
            residuals,
            created: now_rfc3339(),
        };
        calibration.save(path).with_context(|| format!("writing {}", path.display()))?;
        value["calibration_file"] = serde_json::json!(path.display().to_string());
    }
    if json {
        print_json(&value);
    } else {
        let mut t = Table::new(&["", "before", "after"]);
        t.row(&["Δabs mm".to_string(), format!("{:.4}", fit.before.mean_abs_mm), format!("{:.4}", fit.after.mean_abs_mm)]);
        t.row(&["Δrms mm".to_string(), format!("{:.4}", fit.before.rms_mm), format!("{:.4}", fit.after.rms_mm)]);
        t.row(&["time offset ms".to_string(), format!("{offset_ms:.3}"), format!("{:.3}", fit.time_offset_ms)]);
        t.print();
        print_human(&fit.mount, &fit.sigma, &[], &fit.notes);
    }
    fail_unless_kept(&fit.verdict, args.acceptance, args.out.as_ref())
}

/// `swath calibrate tcp`: the session's sweeps as marker passes → the TCP in the flange.
fn tcp(args: &TcpArgs, json: bool) -> Result<()> {
    let path = &args.session;
    let session = crate::cmd::inputs::read_session_file(path)?;
    let cell = if session.cell_toml.trim().is_empty() {
        CellConfig::default()
    } else {
        CellConfig::from_toml_str(&session.cell_toml, &path.display().to_string())?
    };
    let marker = args.marker.as_deref().map(|m| parse_xyz(m, "--marker")).transpose()?;
    let (passes, orphans) = marker_passes_of_session(&session, &cell.flange_from_tcp, cell.time_offset_ms)
        .with_context(|| format!("{}: marker passes", path.display()))?;
    let result = calibrate_tcp_from_marker(&passes, &cell.flange_from_sensor, marker, &MarkerOptions::default())
        .with_context(|| format!("{}: TCP from {} marker pass(es)", path.display(), passes.len()))?;
    let mut value = serde_json::to_value(&result)?;
    value["passes"] = serde_json::json!(passes.len());
    value["profiles_outside_sweeps"] = serde_json::json!(orphans);
    value["nominal_flange_from_sensor"] = serde_json::json!(swath_geom::matrix_rows(&cell.flange_from_sensor));
    if let Some(out) = args.out.as_ref().filter(|_| kept(&result.verdict, args.acceptance)) {
        write_tcp_cell(out, &cell, &result, path)?;
        value["cell_file"] = serde_json::json!(out.display().to_string());
    }
    if json {
        print_json(&value);
    } else {
        print_tcp(&result);
    }
    fail_unless_kept(&result.verdict, args.acceptance, args.out.as_ref())
}

/// Writes `cell` with `flange_from_tcp` = the TCP found, under a comment header.
fn write_tcp_cell(out: &PathBuf, cell: &CellConfig, result: &swath_calib::TcpCalibration, source: &std::path::Path) -> Result<()> {
    let tcp_cell = CellConfig { flange_from_tcp: result.flange_from_tcp, ..cell.clone() };
    let [sx, sy, sz] = result.sigma_mm;
    let header = format!(
        "# swath calibrate tcp {} ({}): TCP in the flange σ {sx:.4} {sy:.4} {sz:.4} mm, RMS miss {:.4} mm\n",
        source.display(),
        now_rfc3339(),
        result.rms_mm
    );
    let text = tcp_cell.to_toml_string().map_err(|e| anyhow::anyhow!("{e}"))?;
    std::fs::write(out, header + &text).with_context(|| format!("writing {}", out.display()))
}

fn print_tcp(result: &swath_calib::TcpCalibration) {
    let jack = |k: usize| result.jackknife_sigma_mm.map_or("—".to_string(), |s| format!("{:.4}", s[k]));
    let mut t = Table::new(&["flange axis", "TCP mm", "σ mm", "σ Jacobian mm", "σ jackknife mm"]);
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        t.row(&[
            axis.to_string(),
            format!("{:.4}", result.tcp_in_flange_mm[k]),
            format!("{:.4}", result.sigma_mm[k]),
            format!("{:.4}", result.jacobian_sigma_mm[k]),
            jack(k),
        ]);
    }
    t.print();
    let estimated = if result.marker_estimated { " (estimated)" } else { " (given)" };
    emit(&format!("\nmarker in base{estimated}: {} mm; RMS miss {:.4} mm\n\n", format_xyz(&result.marker_in_base_mm), result.rms_mm));
    let mut t = Table::new(&["pass", "profiles", "crossing index", "offset x mm", "offset z mm", "residual mm"]);
    for (i, (c, r)) in result.crossings.iter().zip(&result.residuals_mm).enumerate() {
        t.row(&[
            i.to_string(),
            c.profiles.to_string(),
            format!("{:.2}", c.crossing_index),
            format!("{:+.4}", c.offset_in_sensor_mm[0]),
            format!("{:+.4}", c.offset_in_sensor_mm[2]),
            format!("{r:.4}"),
        ]);
    }
    t.print();
    emit("\nflange_from_tcp (mm):\n");
    let mut t = Table::new(&[]);
    for row in swath_geom::matrix_rows(&result.flange_from_tcp) {
        t.row(&row.iter().map(|v| format!("{:.6}", v + 0.0)).collect::<Vec<_>>());
    }
    t.print();
    for note in &result.notes {
        emit(&format!("\n• {note}"));
    }
    emit("\n");
}

/// The σ written to the calibration file: each parameter's reported σ (the library's
/// [`ParameterSigma::sigma`], the same the output shows and the coverage test checks).
fn sigma_of(parameters: &[ParameterSigma]) -> CalibrationSigma {
    let pick = |name: &str| parameters.iter().find(|p| p.name == name).map_or(0.0, |p| p.sigma);
    CalibrationSigma {
        translation_mm: [pick("tx"), pick("ty"), pick("tz")],
        rotation_deg: [pick("rx"), pick("ry"), pick("rz")],
        time_offset_ms: 0.0,
    }
}

fn print_human(mount: &Iso3, parameters: &[ParameterSigma], per_pose: &[PoseResidual], notes: &[String]) {
    emit("\nflange_from_sensor (mm):\n");
    let mut t = Table::new(&[]);
    for row in swath_geom::matrix_rows(mount) {
        t.row(&row.iter().map(|v| format!("{:.6}", v + 0.0)).collect::<Vec<_>>());
    }
    t.print();
    emit("\n");
    let mut t = Table::new(&["parameter", "unit", "σ", "σ Jacobian", "σ jackknife"]);
    for p in parameters {
        t.row(&[
            p.name.clone(),
            p.unit.to_string(),
            format!("{:.4}", p.sigma),
            format!("{:.4}", p.jacobian_sigma),
            p.jackknife_sigma.map_or("—".to_string(), |s| format!("{s:.4}")),
        ]);
    }
    t.print();
    emit("\n");
    let mut t = Table::new(&["pose", "points", "RMS mm", "mean mm", "max mm", "own fit mm", "outlier"]);
    if per_pose.is_empty() {
        t = Table::new(&[]);
    }
    for p in per_pose {
        t.row(&[
            (p.index + 1).to_string(),
            p.points.to_string(),
            format!("{:.4}", p.rms_mm),
            format!("{:+.4}", p.mean_mm),
            format!("{:.4}", p.max_mm),
            format!("{:.4}", p.circle_rms_mm),
            if p.outlier { "yes".to_string() } else { String::new() },
        ]);
    }
    t.print();
    for note in notes {
        emit(&format!("\n• {note}"));
    }
    emit("\n");
}

fn format_xyz(v: &[f64; 3]) -> String {
    format!("{:.3} {:.3} {:.3}", v[0], v[1], v[2])
}
