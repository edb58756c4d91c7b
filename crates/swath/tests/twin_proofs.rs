//! The acquisition proofs of the twin issue, end to end through the steel-node job: simulated
//! profiles + the robot's pose stream → interpolated poses → cloud, against the ground truth.

use swath::jobs::steel_node_scan::{simulate, stamped_poses, PreparedScene, ScanJob};
use swath_acquire::{build_cloud, AcquireConfig};
use swath_cell::CellConfig;
use swath_twin::distance::{distances_to_surface, stats};
use swath_twin::scene::builtin_scene;

/// A small steel-node job: coarse spacing and few samples, so it runs in the test profile.
fn small_job(noise_mm: f64, jitter_nanos: f64) -> ScanJob {
    let scene = builtin_scene("steel-node").expect("scene");
    let mut job = ScanJob::steel_node(scene, None, &CellConfig::default(), 7).expect("job");
    job.sweep.profile_spacing_mm = 2.0;
    job.profiler.samples = 400;
    job.profiler.range_noise_mm = noise_mm;
    job.sweep.robot.jitter_nanos = jitter_nanos;
    job
}

#[test]
fn zero_noise_exact_timing_points_lie_on_the_true_surface() {
    let job = small_job(0.0, 0.0);
    let prepared = PreparedScene::new(&job.scene).expect("bvh");
    for index in [0, 5] {
        let recording = simulate(&job, &prepared, index).expect("simulate");
        let (cloud, report) = build_cloud(&recording.profiles, &stamped_poses(&recording), &job.acquire).expect("build");
        assert!(report.unposed.is_empty());
        let d = stats(&distances_to_surface(prepared.raycaster(), &cloud.positions));
        assert!(d.count > 2000, "sweep {index} sees the part: {} points", d.count);
        assert!(d.max_mm < 1e-3, "sweep {index}: max distance to the true surface {} mm", d.max_mm);
    }
}

#[test]
fn an_uncorrected_20_ms_latency_moves_every_row_by_speed_times_latency() {
    let mut job = small_job(0.0, 0.0);
    job.sweep.robot.latency_nanos = 20_000_000;
    let prepared = PreparedScene::new(&job.scene).expect("bvh");
    let recording = simulate(&job, &prepared, 2).expect("simulate");
    let poses = stamped_poses(&recording);
    let corrected = AcquireConfig { time_offset_nanos: 20_000_000, ..job.acquire.clone() };
    let uncorrected = AcquireConfig { time_offset_nanos: 0, ..job.acquire.clone() };
    let (good, _) = build_cloud(&recording.profiles, &poses, &corrected).expect("build");
    let (bad, report) = build_cloud(&recording.profiles, &poses, &uncorrected).expect("build");
    assert!(report.unposed.is_empty());

    // Analytic: the sensor is placed where the robot was 20 ms earlier, v·δ = 100 mm/s × 20 ms.
    let expected_mm = job.sweep.speed_mm_s * 0.020;
    let (sp_good, sp_bad) = (good.sensor_position.as_ref().expect("sensor"), bad.sensor_position.as_ref().expect("sensor"));
    let cols = good.grid.expect("organised").cols;
    // Rows within the first 20 ms look up poses from before the move, where the robot stood
    // still at the start pose; every later row must be shifted by exactly v·δ.
    let first_moving_row =
        recording.true_exposure_nanos.iter().position(|&t| t >= recording.true_exposure_nanos[0] + 20_000_000).expect("long sweep");
    for row in first_moving_row..good.grid.expect("organised").rows {
        let (a, b) = (sp_good[row * cols], sp_bad[row * cols]);
        let shift = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt() as f64;
        assert!((shift - expected_mm).abs() < 1e-3, "row {row}: sensor shifted {shift} mm, expected {expected_mm}");
    }
    // With the offset, the truth; without it, the error shows on every slanted surface.
    let good_d = stats(&distances_to_surface(prepared.raycaster(), &good.positions));
    let bad_d = stats(&distances_to_surface(prepared.raycaster(), &bad.positions));
    assert!(good_d.max_mm < 1e-3, "corrected: {} mm", good_d.max_mm);
    assert!(bad_d.max_mm > 0.5, "uncorrected: {} mm", bad_d.max_mm);
}

#[test]
fn noisy_sweeps_report_the_noise_they_were_given() {
    // σ = 0.02 mm along the ray; the RMS distance to the surface is that σ times the mean
    // |cos| between ray and normal, so it must lie between 0.5σ and σ.
    let job = small_job(0.02, 0.0);
    let prepared = PreparedScene::new(&job.scene).expect("bvh");
    let recording = simulate(&job, &prepared, 1).expect("simulate");
    let (cloud, _) = build_cloud(&recording.profiles, &stamped_poses(&recording), &job.acquire).expect("build");
    let d = stats(&distances_to_surface(prepared.raycaster(), &cloud.positions));
    assert!(d.rms_mm > 0.01 && d.rms_mm < 0.0205, "RMS {} mm", d.rms_mm);
}

#[test]
fn a_recorded_session_is_a_scanner_like_the_simulated_ones() {
    use swath::replay::record_session;
    use swath_acquire::{RecordedScanner, Scanner, ScannerKind};
    let job = small_job(0.02, 0.0);
    let prepared = PreparedScene::new(&job.scene).expect("bvh");
    let session = record_session(&job, &prepared, &[0], &CellConfig::default()).expect("session");
    let mut scanner = RecordedScanner::new(&session, ScannerKind::Triangulation);
    assert_eq!(scanner.info().samples_per_profile, 400);
    let rate = scanner.info().max_rate_hz;
    assert!((rate - job.sweep.speed_mm_s / job.sweep.profile_spacing_mm).abs() < 1.0, "profile rate {rate} Hz");
    for expected in &session.profiles {
        let got = scanner.next_profile().expect("infallible").expect("profile");
        // Bit for bit (NaN ≠ NaN under ==, so compare the bits).
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!((got.stamp_nanos, got.seq), (expected.stamp_nanos, expected.seq));
        assert_eq!(bits(&got.x_mm), bits(&expected.x_mm));
        assert_eq!(bits(&got.z_mm), bits(&expected.z_mm));
        assert_eq!(got.intensity, expected.intensity);
    }
    assert!(scanner.next_profile().expect("infallible").is_none(), "exhausted");
    assert_eq!(scanner.remaining(), 0);
}
