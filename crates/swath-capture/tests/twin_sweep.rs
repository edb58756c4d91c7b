//! Ground truth from swath-twin: a simulated sweep of the steel node (true poses, a pose
//! stream 8 ms late with 0.1 ms jitter) pushed into a capture, exported, recorded and rebuilt.

use std::path::Path;

use swath::jobs::steel_node_scan::{simulate, stamped_poses, PreparedScene, ScanJob};
use swath::replay::{build_session_cloud, BuildOverrides};
use swath_acquire::build_cloud;
use swath_capture::{Capture, CaptureConfig, ExportFormat, PoseSample, PoseTime};
use swath_cell::CellConfig;
use swath_cloud::PointCloud;
use swath_twin::distance::{distances_to_surface, stats};
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::SweepRecording;

/// The steel-node job at 2 mm profile spacing and 400 samples (fast), no range noise.
fn job() -> ScanJob {
    let scene = builtin_scene("steel-node").expect("scene");
    let mut job = ScanJob::steel_node(scene, None, &CellConfig::default(), 7).expect("job");
    job.sweep.profile_spacing_mm = 2.0;
    job.profiler.samples = 400;
    job.profiler.range_noise_mm = 0.0;
    job
}

/// The cell the job's acquisition believes, with δ = 0: the latency is taken off the pose
/// stamps by the capture (arrival − latency) instead.
fn cell(job: &ScanJob) -> CellConfig {
    CellConfig { flange_from_sensor: job.acquire.flange_from_sensor, flange_from_tcp: job.acquire.flange_from_tcp, ..CellConfig::default() }
}

fn config(job: &ScanJob, spill: &Path) -> CaptureConfig {
    CaptureConfig {
        cell: cell(job),
        time: PoseTime::Arrival { latency_ns: job.sweep.robot.latency_nanos },
        spill_dir: spill.to_path_buf(),
        ..CaptureConfig::default()
    }
}

/// The twin's poses as arrivals (their stamps are true time + latency + jitter), seq = index.
fn samples(recording: &SweepRecording) -> Vec<PoseSample> {
    recording
        .poses
        .iter()
        .enumerate()
        .map(|(k, p)| PoseSample { base_from_tcp: p.base_from_tcp, source_nanos: None, seq: Some(k as u64), arrival_nanos: p.stamp_nanos })
        .collect()
}

fn bits(cloud: &PointCloud) -> Vec<[u32; 3]> {
    cloud.positions.iter().map(|p| p.map(f32::to_bits)).collect()
}

fn read(path: &Path) -> PointCloud {
    swath_io::read_cloud_file(path).expect("read back")
}

struct Fixture {
    job: ScanJob,
    prepared: PreparedScene,
    recording: SweepRecording,
}

fn fixture() -> Fixture {
    let job = job();
    let prepared = PreparedScene::new(&job.scene).expect("bvh");
    let recording = simulate(&job, &prepared, 0).expect("simulate");
    Fixture { job, prepared, recording }
}

fn capture_all(f: &Fixture, config: CaptureConfig, poses: &[PoseSample]) -> Capture {
    let mut capture = Capture::new(config).expect("capture");
    for p in poses {
        capture.push_pose(*p).expect("pose");
    }
    for p in &f.recording.profiles {
        capture.push_profile(p).expect("profile");
    }
    capture
}

#[test]
fn the_export_lies_on_the_twin_surface_and_equals_swath_acquire() {
    let f = fixture();
    let spill = tempfile::tempdir().expect("spill");
    let capture = capture_all(&f, config(&f.job, spill.path()), &samples(&f.recording));
    let out = tempfile::tempdir().expect("out");
    let report = capture.export(out.path(), &ExportFormat::ALL).expect("export");
    let n = f.recording.profiles.len();
    assert!(n > 50, "{n} profiles");
    assert_eq!((report.profiles, report.unposed_profiles, report.seq_gaps, report.columns), (n, 0, 0, 400));
    for name in ["cloud.ply", "cloud.pcd", "cloud.txt", "mesh.stl"] {
        assert!(out.path().join(name).is_file(), "{name} written");
    }
    let cloud = read(&out.path().join("cloud.ply"));
    assert_eq!(cloud.grid.map(|g| (g.rows, g.cols)), Some((n, 400)));
    assert_eq!(cloud.valid_count(), report.points);
    assert!(cloud.sensor_position.is_some(), "PLY carries the sensor position");

    // Against the twin's truth: the scene surface. Pose error = jitter (σ 0.1 ms) × 100 mm/s
    // = 0.01 mm σ, interpolation of a straight line is exact; measured max 0.0145 mm, RMS
    // 0.0027 mm (pinned at about twice that).
    let d = stats(&distances_to_surface(f.prepared.raycaster(), &cloud.compacted().positions));
    println!("{n} profiles, {} points: distance to the twin surface max {} mm, rms {} mm", d.count, d.max_mm, d.rms_mm);
    assert!(d.count > 14_000, "the sweep sees the part: {} points", d.count);
    assert!(d.max_mm < 0.03 && d.rms_mm < 0.006, "distance to the true surface: max {} rms {} mm", d.max_mm, d.rms_mm);

    // Against the same sweep built by swath-acquire directly (δ = latency on the raw stamps):
    // the fraction of every interpolation is the same integer ratio, so the points agree bit
    // for bit (measured: no difference at all).
    let (direct, direct_report) = build_cloud(&f.recording.profiles, &stamped_poses(&f.recording), &f.job.acquire).expect("build");
    assert_eq!(direct_report.points_valid, report.points);
    let worst = cloud
        .positions
        .iter()
        .zip(&direct.positions)
        .filter(|(a, _)| a[0].is_finite())
        .map(|(a, b)| (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0f32, f32::max))
        .fold(0.0f32, f32::max);
    println!("export vs swath-acquire directly: largest difference {worst} mm");
    assert_eq!(bits(&cloud), bits(&direct), "export vs swath-acquire: largest difference {worst} mm");

    // The STL is swath-reconstruct's grid mesh of that cloud (one export chunk here).
    let mesh = swath_reconstruct::mesh_grid(&cloud, &Default::default()).expect("mesh");
    let stl = std::fs::read(out.path().join("mesh.stl")).expect("stl");
    assert_eq!(stl, swath_io::stl::stl_bytes(&mesh.mesh, false).expect("bytes"));
    assert_eq!(report.triangles, Some(mesh.mesh.triangle_count() as u64));
    println!("{} triangles", mesh.mesh.triangle_count());
    assert!(mesh.mesh.triangle_count() > 28_000, "measured 31 009");
}

#[test]
fn a_spilled_chunked_capture_records_a_session_swath_build_rebuilds_bit_for_bit() {
    let f = fixture();
    let spill = tempfile::tempdir().expect("spill");
    // 64 KiB of memory (≈ 6 profiles), 9-profile export chunks: spilled and chunked.
    let config = CaptureConfig { memory_limit_bytes: 64 << 10, export_chunk_bytes: 9 * (16 + 400 * 12), ..config(&f.job, spill.path()) };
    let capture = capture_all(&f, config, &samples(&f.recording));
    assert!(capture.stats().bytes_on_disk > 0, "spilled");
    let out = tempfile::tempdir().expect("out");
    capture.export(out.path(), &[ExportFormat::Ply, ExportFormat::Pcd, ExportFormat::Txt, ExportFormat::Stl]).expect("export");
    let session_path = out.path().join("capture.mcap");
    capture.record(&session_path).expect("record");

    // What `swath build S.mcap --organised -o X` does: read, build_session_cloud, write_cloud_file.
    let session = swath_acquire::session::read_session(&session_path).expect("read session");
    let (built, _, _) = build_session_cloud(&session, &BuildOverrides::default()).expect("build");
    let rebuilt = tempfile::tempdir().expect("rebuilt");
    for name in ["cloud.ply", "cloud.pcd", "cloud.txt"] {
        let path = rebuilt.path().join(name);
        swath_io::write_cloud_file(&path, &built, &swath_io::WriteOptions::default()).expect("write");
        let (a, b) = (std::fs::read(out.path().join(name)).expect("export"), std::fs::read(&path).expect("built"));
        assert!(
            a == b,
            "{name}: exported {} bytes, built {} bytes, first difference at {:?}",
            a.len(),
            b.len(),
            a.iter().zip(&b).position(|(x, y)| x != y)
        );
    }
    assert_eq!(bits(&read(&out.path().join("cloud.ply"))), bits(&built));
    // The in-memory posed cloud (the same chunked mapping) is the rebuilt session's too.
    let (posed, summary) = capture.posed_cloud().expect("posed cloud");
    assert_eq!(bits(&posed), bits(&built));
    assert_eq!(posed.sensor_position, built.sensor_position);
    assert_eq!((summary.points, summary.columns), (built.valid_count(), 400));
    // The chunked grid mesh (9-row chunks, one row of overlap) against the whole cloud's.
    let chunked = std::fs::read(out.path().join("mesh.stl")).expect("stl");
    let whole_mesh = swath_reconstruct::mesh_grid(&built, &Default::default()).expect("mesh").mesh;
    let whole = whole_mesh.triangle_count();
    // On this sweep the edge limit of the first chunk keeps the same triangles as the whole
    // cloud's, and the row overlap leaves no seam: the file is the whole mesh's, byte for byte
    // (in general only the edge limit may differ, see the export module docs).
    assert!(chunked == swath_io::stl::stl_bytes(&whole_mesh, false).expect("stl"), "chunked STL = the whole cloud's");
    let count = u32::from_le_bytes([chunked[80], chunked[81], chunked[82], chunked[83]]) as usize;
    assert_eq!(chunked.len(), 84 + 50 * count, "a well-formed binary STL");
    assert_eq!(count, whole);
}

#[test]
fn poses_withheld_in_an_outage_and_delivered_late_lose_nothing() {
    let f = fixture();
    let spill = tempfile::tempdir().expect("spill");
    let all = samples(&f.recording);
    let reference = capture_all(&f, config(&f.job, spill.path()), &all);
    // The robot keeps moving offline: poses 40..80 arrive after the outage, newest first.
    let mut late: Vec<PoseSample> = all[40..80].to_vec();
    late.reverse();
    let order: Vec<PoseSample> = all[..40].iter().chain(&all[80..]).chain(&late).copied().collect();
    let mut capture = Capture::new(config(&f.job, spill.path())).expect("capture");
    for (k, p) in f.recording.profiles.iter().enumerate() {
        capture.push_profile(p).expect("profile");
        if k == f.recording.profiles.len() / 2 {
            for s in &order {
                capture.push_pose(*s).expect("pose");
            }
        }
    }
    let before_late = capture.stats();
    assert_eq!((before_late.seq_gaps, before_late.unposed_profiles), (0, 0));
    let (out_a, out_b) = (tempfile::tempdir().expect("a"), tempfile::tempdir().expect("b"));
    let a = capture.export(out_a.path(), &[ExportFormat::Ply]).expect("export");
    let b = reference.export(out_b.path(), &[ExportFormat::Ply]).expect("export");
    assert_eq!((a.unposed_profiles, a.seq_gaps, a.missing_poses), (0, 0, 0));
    let bytes = |d: &Path| std::fs::read(d.join("cloud.ply")).expect("ply");
    assert!(bytes(out_a.path()) == bytes(out_b.path()), "the late poses give the in-order cloud");
    assert_eq!(a, swath_capture::ExportReport { files: a.files.clone(), ..b });
}

#[test]
fn poses_lost_for_good_leave_their_profiles_unposed_and_flagged_and_the_rest_posed() {
    let f = fixture();
    let spill = tempfile::tempdir().expect("spill");
    let all = samples(&f.recording);
    let kept: Vec<PoseSample> = all[..40].iter().chain(&all[60..]).copied().collect();
    // Seq 40..60 withheld first, then only 40..50 arrive: one hole (50..60) is left.
    let mut capture = capture_all(&f, config(&f.job, spill.path()), &kept);
    assert_eq!(capture.stats().seq_gaps, 1);
    for p in &all[40..50] {
        capture.push_pose(*p).expect("late pose");
    }
    let out = tempfile::tempdir().expect("out");
    let report = capture.export(out.path(), &[ExportFormat::Ply]).expect("export");
    assert_eq!((report.seq_gaps, report.missing_poses), (1, 10));

    // Independently: a profile is unposed when its t (δ = 0) falls between two held pose
    // times (arrival − latency) more than 100 ms apart.
    let latency = f.job.sweep.robot.latency_nanos;
    let mut held: Vec<i64> = all[..50].iter().chain(&all[60..]).map(|p| p.arrival_nanos - latency).collect();
    held.sort_unstable();
    let expected: Vec<usize> = f
        .recording
        .profiles
        .iter()
        .enumerate()
        .filter(|(_, p)| {
            let i = held.partition_point(|&s| s < p.stamp_nanos);
            i > 0 && i < held.len() && held[i] != p.stamp_nanos && held[i] - held[i - 1] > 100_000_000
        })
        .map(|(k, _)| k)
        .collect();
    assert!(expected.len() > 5, "the hole (10 poses at 50 Hz = 0.22 s) covers profiles: {expected:?}");
    assert_eq!(report.unposed_rows, expected);
    assert_eq!(capture.stats().unposed_profiles, expected.len());

    let cloud = read(&out.path().join("cloud.ply"));
    let full = capture_all(&f, config(&f.job, spill.path()), &all);
    let full_dir = tempfile::tempdir().expect("full");
    full.export(full_dir.path(), &[ExportFormat::Ply]).expect("export");
    let reference = read(&full_dir.path().join("cloud.ply"));
    assert_eq!(cloud.grid.map(|g| g.rows), Some(f.recording.profiles.len()), "unposed rows are kept");
    for row in 0..f.recording.profiles.len() {
        let r = row * 400..(row + 1) * 400;
        if expected.contains(&row) {
            assert!(cloud.positions[r].iter().all(|p| p[0].is_nan()), "row {row} is flagged NaN");
        } else {
            let same =
                cloud.positions[r.clone()].iter().zip(&reference.positions[r]).all(|(a, b)| a.map(f32::to_bits) == b.map(f32::to_bits));
            assert!(same, "row {row} posed as with every pose");
        }
    }
}

#[test]
fn source_stamps_pose_the_sweep_like_arrival_minus_latency_and_give_the_latency_estimate() {
    let f = fixture();
    let spill = tempfile::tempdir().expect("spill");
    let latency = f.job.sweep.robot.latency_nanos;
    // A robot that stamps its states: t = the twin's stamp − latency; they arrive 8 ms later
    // ± 1 ms (alternating), so arrival time alone would be off by the ±1 ms.
    let stamped: Vec<PoseSample> = samples(&f.recording)
        .into_iter()
        .enumerate()
        .map(|(k, s)| {
            let t = s.arrival_nanos - latency;
            PoseSample { source_nanos: Some(t), arrival_nanos: t + latency + if k % 2 == 0 { 1_000_000 } else { -1_000_000 }, ..s }
        })
        .collect();
    let by_source = capture_all(&f, CaptureConfig { time: PoseTime::Source, ..config(&f.job, spill.path()) }, &stamped);
    let by_arrival = capture_all(&f, config(&f.job, spill.path()), &samples(&f.recording));
    let (a, b) = (tempfile::tempdir().expect("a"), tempfile::tempdir().expect("b"));
    by_source.export(a.path(), &[ExportFormat::Ply]).expect("export");
    by_arrival.export(b.path(), &[ExportFormat::Ply]).expect("export");
    let bytes = |d: &Path| std::fs::read(d.join("cloud.ply")).expect("ply");
    assert!(bytes(a.path()) == bytes(b.path()), "source time = the exact pose time");
    let stats = by_source.stats();
    let (mean, sigma) = (stats.latency_mean_ms.expect("mean"), stats.latency_sigma_ms.expect("sigma"));
    assert!((mean - latency as f64 * 1e-6).abs() < 0.02 && (sigma - 1.0).abs() < 0.02, "latency {mean} ± {sigma} ms");
    assert_eq!(by_arrival.stats().latency_mean_ms, None, "no source stamps, no estimate");
}
