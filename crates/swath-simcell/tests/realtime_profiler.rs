//! The real-time simulated profiler against ground truth: the twin's scene mesh and the true
//! plan the test itself gives the robot.

use std::sync::mpsc::{sync_channel, Receiver};
use std::time::{Duration, Instant};

use swath_cloud::Profile;
use swath_geom::{Iso3, Point3};
use swath_simcell::{steel_node_cell, steel_node_scene, MotionPlan, ProfilerConfig, RealTimeProfiler, RobotEngine, SharedPlan};

/// Every profile that arrives within `for_how_long` (the test's own timeout).
fn collect(rx: &Receiver<Profile>, for_how_long: Duration, per_profile: Duration) -> Vec<Profile> {
    let end = Instant::now() + for_how_long;
    let mut out = Vec::new();
    while let Some(left) = end.checked_duration_since(Instant::now()) {
        match rx.recv_timeout(left) {
            Ok(p) => {
                out.push(p);
                std::thread::sleep(per_profile);
            }
            Err(_) => break,
        }
    }
    out
}

fn base_points(cell: &swath_cell::CellConfig, base_from_tcp: &Iso3, p: &Profile) -> Vec<Point3> {
    let sensor = cell.base_from_sensor(base_from_tcp);
    (0..p.len()).filter(|&i| p.is_valid(i)).map(|i| sensor * Point3::new(f64::from(p.x_mm[i]), 0.0, f64::from(p.z_mm[i]))).collect()
}

#[test]
fn profiles_arrive_at_the_rate_and_lie_on_the_scene_at_the_true_pose() {
    let cell = steel_node_cell().unwrap();
    let scene = steel_node_scene(&cell).unwrap();
    let caster = scene.raycaster().unwrap();
    let home = cell.home_base_from_tcp;
    let truth = SharedPlan::new(MotionPlan::standstill(home, 0).unwrap());
    let (tx, rx) = sync_channel(1000);
    let started = Instant::now();
    let profiler = RealTimeProfiler::spawn(ProfilerConfig::new(scene, cell.clone()), truth.clone(), tx).unwrap();
    // The robot moves +60 mm in X and −20 mm in Z, starting 100 ms from now: the plan is
    // replaced while the profiler runs, and Z motion makes any timing error a range error.
    let mut robot = RobotEngine::new(home).unwrap();
    let target = Iso3::translation(60.0, 0.0, -20.0) * home;
    let plan = robot.move_linear(target, 100.0, swath_simcell::now_nanos() + 100_000_000).unwrap();
    truth.replace(plan.clone());
    let profiles = collect(&rx, Duration::from_millis(1200), Duration::ZERO);
    let elapsed = started.elapsed().as_secs_f64();
    let (delivered, dropped) = (profiler.delivered(), profiler.dropped());
    drop(profiler);

    // Rate: every exposure is delivered or counted as dropped; the schedule keeps 200 Hz.
    let exposures = (delivered + dropped) as f64;
    assert!((exposures / elapsed - 200.0).abs() < 40.0, "{exposures} exposures in {elapsed:.2} s");
    assert!(profiles.len() as f64 > 0.5 * exposures, "{} of {exposures} delivered", profiles.len());
    for w in profiles.windows(2) {
        assert!(w[1].seq > w[0].seq);
        let gap = (w[1].stamp_nanos - w[0].stamp_nanos) as f64 / (w[1].seq - w[0].seq) as f64;
        assert!((gap - 5e6).abs() < 1.0, "stamps {gap} ns apart per exposure");
    }
    // Ground truth: points mapped with the TRUE pose at their stamp lie on the mesh within the
    // profiler's noise (σ 0.02 mm along the ray; 0.1 mm = 5σ); one 10 ms late is visibly off.
    let (mut worst, mut worst_late, mut moving, mut points) = (0.0f64, 0.0f64, 0, 0);
    for p in &profiles {
        let on_true = base_points(&cell, &plan.pose_at(p.stamp_nanos), p);
        assert!(on_true.len() * 2 > p.len(), "profile {} has {} valid samples", p.seq, on_true.len());
        points += on_true.len();
        for q in &on_true {
            worst = worst.max(caster.closest_point(q.coords.into()).unwrap().distance_mm);
        }
        if plan.is_moving_at(p.stamp_nanos) && plan.is_moving_at(p.stamp_nanos - 10_000_000) {
            moving += 1;
            for q in base_points(&cell, &plan.pose_at(p.stamp_nanos - 10_000_000), p) {
                worst_late = worst_late.max(caster.closest_point(q.coords.into()).unwrap().distance_mm);
            }
        }
    }
    assert!(moving > 20, "{moving} profiles during the move");
    assert!(worst < 0.1, "worst distance to the mesh at the true pose {worst} mm over {points} points");
    assert!(worst_late > 0.2, "a 10 ms late pose should be off by ~0.3 mm, was {worst_late}");
}

#[test]
fn a_slow_sink_gets_counted_drops_not_a_stall() {
    let cell = steel_node_cell().unwrap();
    let scene = steel_node_scene(&cell).unwrap();
    let truth = SharedPlan::new(MotionPlan::standstill(cell.home_base_from_tcp, 0).unwrap());
    let (tx, rx) = sync_channel(2);
    let started = Instant::now();
    let profiler = RealTimeProfiler::spawn(ProfilerConfig::new(scene, cell), truth, tx).unwrap();
    // The consumer takes 50 ms per profile: 20/s of the 200/s.
    let profiles = collect(&rx, Duration::from_millis(800), Duration::from_millis(50));
    let elapsed = started.elapsed().as_secs_f64();
    let (delivered, full, late) = (profiler.delivered(), profiler.dropped_full(), profiler.dropped_late());
    let t = Instant::now();
    drop(profiler);
    assert!(t.elapsed() < Duration::from_millis(500), "stopping took {:?}", t.elapsed());
    let exposures = (delivered + full + late) as f64;
    assert!((exposures / elapsed - 200.0).abs() < 40.0, "the schedule stalled: {exposures} exposures in {elapsed:.2} s");
    // On a quiet machine nearly all are dropped on the full sink; on a loaded one some are dropped
    // late instead (not computed in time) — both are counted drops, not a stall.
    assert!((full + late) as f64 > 0.5 * exposures && full > 0, "{full} dropped on a full sink and {late} late of {exposures}");
    assert!(profiles.len() < 40, "{} profiles taken", profiles.len());
    // The drops show as seq gaps too.
    let gaps: u64 = profiles.windows(2).map(|w| w[1].seq - w[0].seq - 1).sum();
    assert!(gaps > 0);
}

#[test]
fn bad_configurations_are_refused_before_a_thread_starts() {
    let cell = steel_node_cell().unwrap();
    let scene = steel_node_scene(&cell).unwrap();
    let truth = SharedPlan::new(MotionPlan::standstill(cell.home_base_from_tcp, 0).unwrap());
    for (rate_hz, samples) in [(0.0, 800), (f64::NAN, 800), (20_000.0, 800), (200.0, 0)] {
        let (tx, _rx) = sync_channel(1);
        let config = ProfilerConfig { rate_hz, samples, ..ProfilerConfig::new(scene.clone(), cell.clone()) };
        assert!(RealTimeProfiler::spawn(config, truth.clone(), tx).is_err(), "{rate_hz} Hz × {samples}");
    }
}

#[test]
fn the_thread_ends_when_the_receiver_is_gone() {
    let cell = steel_node_cell().unwrap();
    let scene = steel_node_scene(&cell).unwrap();
    let truth = SharedPlan::new(MotionPlan::standstill(cell.home_base_from_tcp, 0).unwrap());
    let (tx, rx) = sync_channel(4);
    let profiler = RealTimeProfiler::spawn(ProfilerConfig::new(scene, cell), truth, tx).unwrap();
    assert!(rx.recv_timeout(Duration::from_secs(5)).is_ok());
    drop(rx);
    std::thread::sleep(Duration::from_millis(100));
    let after = profiler.delivered() + profiler.dropped();
    std::thread::sleep(Duration::from_millis(100));
    assert_eq!(profiler.delivered() + profiler.dropped(), after, "still exposing with nobody listening");
}
