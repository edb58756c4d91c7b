//! `swath demo`: the steel-node job of the first published system on the digital twin, honest
//! end to end — calibrate the twin's cell (its true mount and latency stay inside the twin),
//! scan the part with the calibrated cell streaming each sweep to disk, and report the
//! calibration's error and the cloud's accuracy against the twin's truth (and the accuracy the
//! nominal cell would have given), then find the weld seams and turn them into a
//! reachability-checked KUKA KRL program (demo_weld.rs).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use swath::jobs::steel_node_reconstruct::{reconstruct, ReconstructOptions, Reconstruction, RegistrationOutcome, CREASE_MARGIN_MM};
use swath::jobs::steel_node_scan::{PreparedScene, Reference, ScanJob, SweepResult};
use swath::jobs::steel_node_seams::{node_seams, true_junctions, SeamReport};
use swath::jobs::streamed_scan::{scan_to_files, StreamedScan, SweepSummary};
use swath::jobs::twin_calibration::{calibrate_on_twin, TwinCalibration};
use swath::jobs::twin_calibration_capture::CalibrationCapture;
use swath::jobs::twin_cell::{CalibrationError, TwinCell};
use swath::render::{render_mesh_coloured, Colouring, Ramp, View};
use swath_cell::CellConfig;
use swath_cloud::PointCloud;
use swath_io::WriteOptions;
use swath_twin::distance::DistanceStats;

use crate::cmd::demo_seams::{print_seams, seams_summary, write_seams};
use crate::cmd::demo_weld::{print_weld, weld_program, weld_summary};
use crate::cmd::inputs::{load_scene, parse_xyz};
use crate::output::{count_bar, print_json, Table};

/// The nominal-cell comparison acquires every this-many-th profile (enough for its mm-level RMS).
const NOMINAL_PROFILE_STEP: usize = 10;

/// `cloud.png` draws every this-many-th valid point (millions of points still, a few MB).
const PICTURE_POINT_STEP: usize = 4;

/// Each sweep is voxelled at this size as it streams in, for registration and fusion (mm; the
/// steel-node system's 0.5 mm).
const VOXEL_MM: f64 = 0.5;

/// Arguments of `swath demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder for the outputs (created if missing).
    #[arg(long, default_value = "swath-out")]
    out: PathBuf,
    /// A built-in scene name, or a mesh file (.stl/.ply/.obj) in robot-base coordinates, mm.
    #[arg(long, default_value = "steel-node")]
    scene: String,
    /// Centre the sweeps look at, "X,Y,Z" in mm, base frame (default: the scene's scan centre).
    #[arg(long, allow_hyphen_values = true)]
    center: Option<String>,
    /// The nominal (CAD) cell (TOML); default: the built-in simulated cell. The twin installs
    /// its sensor 1.1 mm / 0.5° off this mount, with a 12 ms pose-stream latency.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Seed of all simulated noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Profile spacing along each sweep, mm (0.1 gives 1500 profiles per 150 mm sweep).
    #[arg(long, default_value_t = 0.1)]
    spacing_mm: f64,
    /// Samples per profile (the LJ-X8400 class has 3200).
    #[arg(long, default_value_t = 3200)]
    samples: usize,
}

/// Runs `swath demo`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    std::fs::create_dir_all(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let nominal = match &args.cell {
        Some(path) => CellConfig::load(path)?,
        None => CellConfig::default(),
    };
    let scene = load_scene(&args.scene)?;
    let center = args.center.as_deref().map(|c| parse_xyz(c, "--center")).transpose()?;
    let base_from_robot = nominal.base_from_robot;
    let twin = TwinCell::demo(nominal);

    let capture = CalibrationCapture { seed: args.seed, ..CalibrationCapture::default() };
    let calibration = calibrate_on_twin(&twin, &capture).context("calibrating the twin's cell")?;
    let error = twin.truth().error_of(&calibration.cell.flange_from_sensor, calibration.cell.time_offset_ms);

    let mut job = ScanJob::on_twin(scene.clone(), center, &twin, &calibration.cell, args.seed)?;
    job.sweep.profile_spacing_mm = args.spacing_mm;
    job.profiler.samples = args.samples;
    let nominal_acquire = ScanJob::on_twin(scene, center, &twin, twin.nominal(), args.seed)?.acquire;
    let reference = Reference { acquire: nominal_acquire, step: NOMINAL_PROFILE_STEP };

    let t = Instant::now();
    swath_io::write_mesh_file(&args.out.join("scene.stl"), &job.scene.mesh, &WriteOptions::default())?;
    let prepared = PreparedScene::new(&job.scene)?;
    let scene_seconds = t.elapsed().as_secs_f64();

    let (scan, picture_points, voxelled) = run_sweeps(&job, &prepared, &reference, &args.out, json)?;
    let t = Instant::now();
    scan.join_into(&args.out.join("cloud.ply"))?;
    let picture = crate::picture::draw(&picture_points, crate::picture::ColourBy::Height, &swath::render::View::default())?;
    crate::picture::write_picture(&args.out.join("cloud.png"), &picture)?;
    let merge_seconds = t.elapsed().as_secs_f64();
    drop(picture_points);

    let reconstruction = reconstruct_with_progress(&voxelled, &job.scene.mesh, json)?;
    write_reconstruction(&reconstruction, &args.out)?;
    let seams = seams_with_progress(&voxelled, &job.scene, json)?;
    write_seams(&seams, &args.out)?;
    let seams_text = std::fs::read_to_string(args.out.join("seams.json")).context("reading back seams.json")?;
    let welds = weld_program(&seams_text, &base_from_robot, &args.out)?;

    let seconds = Seconds { scene: scene_seconds, merge: merge_seconds, total: started.elapsed().as_secs_f64() };
    let mut summary = summarise(args, &job, &calibration, &error, &scan, &seconds);
    add_reconstruction(&mut summary, &reconstruction, &voxelled);
    summary["seams"] = seams_summary(&seams);
    summary["seconds"]["seams"] = (seams.seconds.0 + seams.seconds.1).into();
    summary["weld_program"] = weld_summary(&welds);
    if let (Some(files), Some(weld)) = (summary["files"].as_array().cloned(), summary["weld_program"]["files"].as_array()) {
        summary["files"] = [files, weld.clone()].concat().into();
    }
    summary["seconds"]["weld_program"] = welds.seconds.into();
    std::fs::write(args.out.join("summary.json"), serde_json::to_string_pretty(&summary)?).context("writing summary.json")?;
    if json {
        print_json(&summary);
    } else {
        print_summary(&scan, &summary);
        print_reconstruction(&summary);
        print_seams(&summary["seams"]);
        print_weld(&summary["weld_program"]);
    }
    Ok(())
}

/// Streams the sweeps to their files; returns the scan, every [`PICTURE_POINT_STEP`]-th valid
/// point for the picture, and each sweep voxelled at [`VOXEL_MM`].
fn run_sweeps(
    job: &ScanJob,
    prepared: &PreparedScene,
    reference: &Reference,
    out: &Path,
    json: bool,
) -> Result<(StreamedScan, PointCloud, Vec<PointCloud>)> {
    let bar = count_bar(job.paths.len() as u64, "sweeps", json);
    bar.set_message(format!("sweep 1/{}", job.paths.len()));
    let mut picture = Vec::new();
    let mut voxelled = Vec::new();
    let mut voxel_error = None;
    let mut on_sweep = |r: &SweepResult| {
        let valid = r.cloud.positions.iter().filter(|p| p.iter().all(|v| v.is_finite()));
        picture.extend(valid.step_by(PICTURE_POINT_STEP).copied());
        match swath_filter::voxel_downsample(&r.cloud, VOXEL_MM) {
            Ok(cloud) => voxelled.push(cloud),
            Err(e) => _ = voxel_error.get_or_insert(format!("voxelling sweep {}: {e}", r.index)),
        }
        bar.inc(1);
        bar.set_message(format!("sweep {}/{}", (r.index + 2).min(job.paths.len()), job.paths.len()));
    };
    let scan = scan_to_files(job, prepared, Some(reference), out, &mut on_sweep)?;
    bar.finish_and_clear();
    if let Some(e) = voxel_error {
        anyhow::bail!(e);
    }
    Ok((scan, PointCloud::from_positions(picture), voxelled))
}

/// Registration, fusion, smoothing and deviation of the voxelled sweeps, behind a spinner.
fn reconstruct_with_progress(voxelled: &[PointCloud], truth: &swath_mesh::TriMesh, json: bool) -> Result<Reconstruction> {
    let bar = count_bar(1, "reconstruction", json);
    bar.set_message("multiway registration, TSDF fusion, Taubin, deviation");
    let result = reconstruct(voxelled, truth, &ReconstructOptions::default()).context("reconstructing the sweeps");
    bar.finish_and_clear();
    result
}

/// Weld seams of the merged voxelled sweeps, scored against the scene's true junctions when it
/// has them, behind a spinner.
fn seams_with_progress(voxelled: &[PointCloud], scene: &swath_twin::scene::Scene, json: bool) -> Result<SeamReport> {
    let bar = count_bar(1, "seams", json);
    bar.set_message("surface variation, DBSCAN, surface fits, score against the true junctions");
    let truth = true_junctions(scene);
    let result = node_seams(voxelled, truth.as_deref()).context("detecting the weld seams");
    bar.finish_and_clear();
    result
}

/// Writes `mesh.stl`, `mesh.ply` and `deviation.png` (the mesh coloured by |deviation|, green
/// within the tolerance, red beyond twice it).
fn write_reconstruction(r: &Reconstruction, out: &Path) -> Result<()> {
    swath_io::write_mesh_file(&out.join("mesh.stl"), &r.mesh, &WriteOptions::default())?;
    swath_io::write_mesh_file(&out.join("mesh.ply"), &r.mesh, &WriteOptions::default())?;
    let tolerance = r.deviation.stats.tolerance_mm as f32;
    let magnitude: Vec<f32> = r.deviation.distances.iter().map(|d| d.abs()).collect();
    let colouring = Colouring { values: Some(&magnitude), label: "|deviation| mm", range: Some([0.0, 2.0 * tolerance]) };
    let view = View { ramp: Ramp::Traffic, ..View::default() };
    crate::picture::write_picture(&out.join("deviation.png"), &render_mesh_coloured(&r.mesh, &colouring, &view))
}

/// Wall-clock seconds outside the sweeps.
struct Seconds {
    scene: f64,
    merge: f64,
    total: f64,
}

fn accuracy_json(a: &DistanceStats) -> serde_json::Value {
    serde_json::json!({ "points": a.count, "mean_mm": a.mean_mm, "rms_mm": a.rms_mm, "p99_mm": a.p99_mm, "max_mm": a.max_mm })
}

fn sweep_json(s: &SweepSummary) -> serde_json::Value {
    serde_json::json!({
        "index": s.index,
        "profiles": s.profiles,
        "unposed_profiles": s.unposed_profiles,
        "pose_samples": s.pose_samples,
        "points": s.points,
        "valid_points": s.valid_points,
        "accuracy": accuracy_json(&s.accuracy),
        "nominal_accuracy": s.reference_accuracy.as_ref().map(accuracy_json),
        "seconds": s.seconds,
        "write_seconds": s.write_seconds,
        "file": s.file.file_name().map(|n| n.to_string_lossy().into_owned()),
    })
}

fn calibration_json(c: &TwinCalibration, error: &CalibrationError) -> serde_json::Value {
    serde_json::json!({
        "method": "time + mount from six passes over the cuboid (swath calibrate time), from the nominal mount and 0 ms",
        "flange_from_sensor": swath_geom::matrix_rows(&c.cell.flange_from_sensor),
        "time_offset_ms": c.cell.time_offset_ms,
        "mount_error_mm": error.mount_error_mm,
        "mount_error_deg": error.mount_error_deg,
        "time_offset_error_ms": error.time_offset_error_ms,
        "consistency_rms_mm": c.result.rms_mm,
        "sweeps": c.sweeps,
        "profiles_outside_sweeps": c.profiles_outside_sweeps,
        "seconds": { "capture": c.seconds.0, "calibrate": c.seconds.1 },
    })
}

fn summarise(
    args: &Args,
    job: &ScanJob,
    calibration: &TwinCalibration,
    error: &CalibrationError,
    scan: &StreamedScan,
    seconds: &Seconds,
) -> serde_json::Value {
    let sum = |f: fn(&SweepSummary) -> f64| scan.sweeps.iter().map(f).sum::<f64>();
    serde_json::json!({
        "job": "steel-node",
        "scene": job.scene.name,
        "center_mm": [job.center_in_base.x, job.center_in_base.y, job.center_in_base.z],
        "out": args.out.display().to_string(),
        "seed": args.seed,
        "profiler": job.profiler.name,
        "samples_per_profile": job.profiler.samples,
        "profile_spacing_mm": job.sweep.profile_spacing_mm,
        "speed_mm_s": job.sweep.speed_mm_s,
        "pose_rate_hz": job.sweep.robot.rate_hz,
        "time_offset_ms": job.acquire.time_offset_nanos as f64 * 1e-6,
        "flange_from_sensor": swath_geom::matrix_rows(&job.acquire.flange_from_sensor),
        "calibration": calibration_json(calibration, error),
        "sweeps": scan.sweeps.iter().map(sweep_json).collect::<Vec<_>>(),
        "points": scan.sweeps.iter().map(|s| s.points).sum::<usize>(),
        "valid_points": scan.valid_points(),
        "accuracy": accuracy_json(&scan.accuracy),
        "nominal_accuracy": scan.reference_accuracy.as_ref().map(accuracy_json),
        "nominal_profile_step": NOMINAL_PROFILE_STEP,
        "seconds": {
            "calibration": calibration.seconds.0 + calibration.seconds.1,
            "scene": seconds.scene,
            "simulate": sum(|s| s.seconds.simulate),
            "acquire": sum(|s| s.seconds.acquire),
            "accuracy": sum(|s| s.seconds.accuracy),
            "nominal_accuracy": sum(|s| s.seconds.reference),
            "merge_and_write": seconds.merge + sum(|s| s.write_seconds),
            "total": seconds.total,
        },
        "peak_memory_mb": peak_memory_mb(),
        "files": ["scene.stl", "cloud.ply", "cloud.png", "mesh.stl", "mesh.ply", "deviation.png", "seams.json", "seams.ply", "summary.json"],
    })
}

/// The process's peak resident memory so far, MB (`VmHWM` of /proc/self/status; `None` where
/// that file does not exist).
pub(crate) fn peak_memory_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

fn print_summary(scan: &StreamedScan, summary: &serde_json::Value) {
    let f = |v: &serde_json::Value| format!("{:.4}", v.as_f64().unwrap_or(f64::NAN));
    let c = &summary["calibration"];
    crate::output::emit(&format!(
        "calibration on the twin (six cuboid passes, from the nominal mount and 0 ms): δ = {:.3} ms; \
         against the twin's truth: mount {} mm, {}°, δ {:+.4} ms\n\n",
        c["time_offset_ms"].as_f64().unwrap_or(f64::NAN),
        f(&c["mount_error_mm"]),
        f(&c["mount_error_deg"]),
        c["time_offset_error_ms"].as_f64().unwrap_or(f64::NAN),
    ));
    let columns = ["sweep", "profiles", "valid points", "unposed", "mean mm", "RMS mm", "P99 mm", "nominal RMS mm", "sim s", "acq s"];
    let mut t = Table::new(&columns);
    for s in &scan.sweeps {
        t.row(&[
            s.index.to_string(),
            s.profiles.to_string(),
            s.valid_points.to_string(),
            s.unposed_profiles.to_string(),
            format!("{:.4}", s.accuracy.mean_mm),
            format!("{:.4}", s.accuracy.rms_mm),
            format!("{:.4}", s.accuracy.p99_mm),
            s.reference_accuracy.map_or(String::new(), |a| format!("{:.3}", a.rms_mm)),
            format!("{:.2}", s.seconds.simulate),
            format!("{:.2}", s.seconds.acquire),
        ]);
    }
    let a = &summary["accuracy"];
    let nominal = summary["nominal_accuracy"]["rms_mm"].as_f64().map_or(String::new(), |v| format!("{v:.3}"));
    let all = [
        "all".to_string(),
        String::new(),
        summary["valid_points"].to_string(),
        String::new(),
        f(&a["mean_mm"]),
        f(&a["rms_mm"]),
        f(&a["p99_mm"]),
    ];
    t.row(&[all.as_slice(), &[nominal, String::new(), String::new()]].concat());
    t.print();
    let s = &summary["seconds"];
    let secs = |k: &str| s[k].as_f64().unwrap_or(0.0);
    crate::output::emit(&format!(
        "\nerrors against the true surface, mm (nominal: the uncalibrated CAD cell, every {}th profile)\n\
         {} samples, {} valid points from {} sweeps in {:.1} s (calibration {:.1} s, simulate {:.1} s, acquire {:.1} s, \
         accuracy {:.1} s + nominal {:.1} s, write {:.1} s), peak memory {} → {}\n",
        NOMINAL_PROFILE_STEP,
        summary["points"],
        summary["valid_points"],
        scan.sweeps.len(),
        secs("total"),
        secs("calibration"),
        secs("simulate"),
        secs("acquire"),
        secs("accuracy"),
        secs("nominal_accuracy"),
        secs("merge_and_write"),
        summary["peak_memory_mb"].as_f64().map_or("unknown".to_string(), |mb| format!("{mb:.0} MB")),
        summary["out"].as_str().unwrap_or(""),
    ));
}

fn deviation_json(s: &swath_deviation::DeviationStats) -> serde_json::Value {
    serde_json::json!({
        "vertices": s.count,
        "mean_mm": s.mean_mm,
        "rms_mm": s.rms_mm,
        "p95_mm": s.p95_abs_mm,
        "max_mm": s.max_abs_mm,
        "tolerance_mm": s.tolerance_mm,
        "within_tolerance_share": s.within_tolerance_share,
    })
}

fn registration_json(outcome: &RegistrationOutcome, voxelled: &[PointCloud]) -> serde_json::Value {
    let mut json = serde_json::json!({
        "method": "multiway: point-to-plane ICP of the overlapping pairs, pose graph with pruning, refinement passes",
        "voxel_mm": VOXEL_MM,
        "voxelled_points": voxelled.iter().map(PointCloud::len).collect::<Vec<_>>(),
    });
    match outcome {
        RegistrationOutcome::Registered(m) => {
            json["status"] = "registered".into();
            json["poses"] = m.reference_from_scan.iter().map(swath_geom::matrix_rows).collect::<Vec<_>>().into();
            json["rms_before_mm"] = m.rms_before_mm.into();
            json["rms_after_mm"] = m.rms_after_mm.into();
            json["edges"] = m.edges.iter().filter(|e| e.failure.is_none()).count().into();
            json["pruned_edges"] = m.edges.iter().filter(|e| e.pruned).count().into();
            json["failed_pairs"] = m.edges.iter().filter(|e| e.failure.is_some()).count().into();
        }
        RegistrationOutcome::Refused(reason) => {
            json["status"] = "refused".into();
            json["reason"] = reason.as_str().into();
        }
    }
    json
}

/// Adds the reconstruction's figures to the summary (registration, mesh, deviation, seconds).
fn add_reconstruction(summary: &mut serde_json::Value, r: &Reconstruction, voxelled: &[PointCloud]) {
    summary["registration"] = registration_json(&r.registration, voxelled);
    summary["mesh"] = serde_json::json!({
        "method": "TSDF along each point's sensor ray (0.5 mm voxels), marching tetrahedra, Taubin 10 × 0.5 / −0.53",
        "vertices": r.mesh.vertices.len(),
        "triangles": r.mesh.triangles.len(),
        "files": ["mesh.stl", "mesh.ply"],
    });
    let mut deviation = deviation_json(&r.deviation.stats);
    deviation["reference"] = "the twin's true scene (signed, positive outside; every vertex)".into();
    deviation["away_from_creases"] = r.away_from_creases.as_ref().map_or(serde_json::Value::Null, deviation_json);
    deviation["crease_margin_mm"] = f64::from(CREASE_MARGIN_MM).into();
    summary["deviation"] = deviation;
    let s = &r.seconds;
    for (key, value) in [("register", s.register), ("fuse", s.fuse), ("smooth", s.smooth), ("deviation", s.deviation)] {
        summary["seconds"][key] = value.into();
    }
    summary["peak_memory_mb"] = peak_memory_mb().into();
}

fn print_reconstruction(summary: &serde_json::Value) {
    let f = |v: &serde_json::Value| v.as_f64().map_or(String::new(), |v| format!("{v:.4}"));
    let r = &summary["registration"];
    let registration = if r["status"] == "registered" {
        format!(
            "registration: {} sweeps, scan-to-scan RMS {} → {} mm ({} edges, {} pruned)",
            r["poses"].as_array().map_or(0, Vec::len),
            f(&r["rms_before_mm"]),
            f(&r["rms_after_mm"]),
            r["edges"],
            r["pruned_edges"],
        )
    } else {
        let reason = r["reason"].as_str().unwrap_or("");
        let short: String = reason.chars().take(240).collect();
        let more = if short.len() < reason.len() { "… (summary.json has every figure)" } else { "" };
        format!("registration refused, sweeps fused as the cell posed them: {short}{more}")
    };
    crate::output::emit(&format!(
        "\n{registration}\nfused mesh: {} vertices, {} triangles (mesh.stl, mesh.ply, deviation.png)\n\n",
        summary["mesh"]["vertices"], summary["mesh"]["triangles"]
    ));
    let d = &summary["deviation"];
    let mut t = Table::new(&["mesh vs true scene", "vertices", "mean mm", "RMS mm", "P95 mm", "max mm", "within tol."]);
    for (name, s) in [("every vertex".to_string(), d), (format!("> {} mm from a crease", d["crease_margin_mm"]), &d["away_from_creases"])] {
        let share = s["within_tolerance_share"].as_f64().map_or(String::new(), |v| format!("{:.2} %", 100.0 * v));
        t.row(&[name, s["vertices"].to_string(), f(&s["mean_mm"]), f(&s["rms_mm"]), f(&s["p95_mm"]), f(&s["max_mm"]), share]);
    }
    t.print();
}
