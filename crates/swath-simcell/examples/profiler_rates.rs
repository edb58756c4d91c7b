//! Throughput of the simulated profilers, the figures in the report:
//! `cargo run --release -p swath-simcell --example profiler_rates`.
//!
//! * the synthetic profiler at 16 kHz × 3200 for 2 s (delivered / scheduled / dropped);
//! * the real-time ray-casting profiler on the steel node at 200 Hz × 800 (the default) and at
//!   2 kHz × 800, standing at home, for 2 s each (delivered, dropped late, dropped full).

use std::sync::mpsc::sync_channel;
use std::time::{Duration, Instant};

use swath_simcell::{
    steel_node_cell, steel_node_scene, MotionPlan, ProfilerConfig, RealTimeProfiler, SharedPlan, SyntheticConfig, SyntheticProfiler,
};

fn drain(rx: &std::sync::mpsc::Receiver<swath_cloud::Profile>, seconds: f64) -> u64 {
    let end = Instant::now() + Duration::from_secs_f64(seconds);
    let mut n = 0;
    while let Some(left) = end.checked_duration_since(Instant::now()) {
        if rx.recv_timeout(left).is_err() {
            break;
        }
        n += 1;
    }
    n
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seconds = 2.0;
    let (tx, rx) = sync_channel(4096);
    let synthetic = SyntheticProfiler::spawn(SyntheticConfig::default(), tx)?;
    let received = drain(&rx, seconds);
    println!(
        "synthetic 16 kHz × 3200: {:.0} profiles/s delivered ({:.0} Msamples/s), {} dropped late, {} dropped full",
        received as f64 / seconds,
        received as f64 * 3200.0 / seconds / 1e6,
        synthetic.dropped_late(),
        synthetic.dropped_full()
    );
    drop(synthetic);

    let cell = steel_node_cell()?;
    let scene = steel_node_scene(&cell)?;
    for rate_hz in [200.0, 2000.0] {
        let truth = SharedPlan::new(MotionPlan::standstill(cell.home_base_from_tcp, 0)?);
        let (tx, rx) = sync_channel(4096);
        let config = ProfilerConfig { rate_hz, ..ProfilerConfig::new(scene.clone(), cell.clone()) };
        let profiler = RealTimeProfiler::spawn(config, truth, tx)?;
        let received = drain(&rx, seconds);
        println!(
            "ray-cast {rate_hz:.0} Hz × 800: {:.0} profiles/s delivered, {} dropped late, {} dropped full",
            received as f64 / seconds,
            profiler.dropped_late(),
            profiler.dropped_full()
        );
    }
    Ok(())
}
