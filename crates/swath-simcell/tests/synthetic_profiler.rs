//! The synthetic profiler keeps 16 kHz × 3200 on one core (the memory-test stream).

use std::sync::mpsc::sync_channel;
use std::time::{Duration, Instant};

use swath_simcell::{SyntheticConfig, SyntheticProfiler};

#[test]
fn sustains_16_khz_by_3200_samples() {
    let config = SyntheticConfig::default();
    assert_eq!((config.rate_hz, config.samples), (16_000.0, 3200));
    let (tx, rx) = sync_channel(4096);
    let started = Instant::now();
    let profiler = SyntheticProfiler::spawn(config, tx).unwrap();
    let (mut received, mut last_seq, mut samples) = (0u64, None, 0usize);
    let end = started + Duration::from_millis(1000);
    while let Some(left) = end.checked_duration_since(Instant::now()) {
        let Ok(p) = rx.recv_timeout(left) else { break };
        assert!(last_seq.is_none_or(|s| p.seq > s));
        last_seq = Some(p.seq);
        samples += p.len();
        received += 1;
    }
    let elapsed = started.elapsed().as_secs_f64();
    let (delivered, dropped) = (profiler.delivered(), profiler.dropped());
    drop(profiler);
    let exposures = (delivered + dropped) as f64;
    let rate = received as f64 / elapsed;
    println!(
        "synthetic profiler: {rate:.0} profiles/s delivered of {:.0}/s scheduled, {dropped} dropped, {samples} samples",
        exposures / elapsed
    );
    assert_eq!(samples, received as usize * 3200);
    assert!((exposures / elapsed - 16_000.0).abs() < 3200.0, "{exposures} exposures in {elapsed:.2} s");
    assert!(rate > 0.8 * 16_000.0, "only {rate:.0} profiles/s delivered");
}

#[test]
fn zero_samples_and_bad_rates_are_refused() {
    for config in [
        SyntheticConfig { samples: 0, ..SyntheticConfig::default() },
        SyntheticConfig { rate_hz: 0.0, ..SyntheticConfig::default() },
        SyntheticConfig { rate_hz: f64::INFINITY, ..SyntheticConfig::default() },
    ] {
        let (tx, _rx) = sync_channel(1);
        assert!(SyntheticProfiler::spawn(config, tx).is_err(), "{config:?}");
    }
}
