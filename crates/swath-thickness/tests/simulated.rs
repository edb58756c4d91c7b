//! Simulated A-scans with a known thickness (2 MHz tone burst, 20 MHz sampling, echo train,
//! noise, averaging over n shots): the second truth beside the real aluminium block.

use swath_thickness::{simulate_ascan, thickness_mm, AScanSim, Gauge, Record};

fn gauge(sim: &AScanSim) -> (f64, [usize; 2]) {
    let (t, x) = simulate_ascan(sim).expect("a simulated A-scan");
    let record = Record::new(&t, vec!["sim".into()], vec![x]).expect("a record");
    assert!((record.sampling_mhz() - sim.sampling_mhz).abs() < 1e-9);
    let r = Gauge::default().read(&record, 0).expect("a reading");
    (thickness_mm(r.delay_us, sim.velocity_m_s), r.pair)
}

#[test]
fn thickness_is_recovered_within_a_hundredth_of_a_millimetre() {
    let mut worst = 0.0_f64;
    for (k, d) in [6.0, 7.3, 10.0, 12.77, 25.0].into_iter().enumerate() {
        let sim = AScanSim { thickness_mm: d, seed: k as u64, duration_us: 4.0 * 2.0 * d / 5.92 + 3.0, ..AScanSim::default() };
        let (got, pair) = gauge(&sim);
        assert_eq!(pair, [2, 3], "{d} mm: the record holds a 3rd echo");
        worst = worst.max((got - d).abs());
    }
    eprintln!("worst |error| {worst:.5} mm");
    assert!(worst < 0.01, "{worst}");
    assert!(worst < WORST_MM + 0.002, "{worst} (pinned near {WORST_MM})");
}

#[test]
fn with_two_echoes_only_the_first_pair_is_timed() {
    let sim = AScanSim { thickness_mm: 20.0, duration_us: 16.0, ..AScanSim::default() };
    let (got, pair) = gauge(&sim);
    assert_eq!(pair, [1, 2]);
    assert!((got - 20.0).abs() < 0.01, "{got}");
}

#[test]
fn averaging_shots_brings_the_noisy_reading_in() {
    let spread = |shots: u32| {
        let d: Vec<f64> = (0..12).map(|seed| gauge(&AScanSim { noise_sigma: 0.03, shots, seed, ..AScanSim::default() }).0 - 10.0).collect();
        (d.iter().map(|e| e * e).sum::<f64>() / d.len() as f64).sqrt()
    };
    let (one, many) = (spread(1), spread(64));
    eprintln!("RMS error: 1 shot {one:.5} mm, 64 shots {many:.5} mm");
    assert!(many < one / 3.0, "{one} → {many}");
    assert!(many < 0.01, "{many}");
}

#[test]
fn a_trace_of_noise_alone_is_refused_with_the_trace_named() {
    let sim = AScanSim { echo_amplitude: 0.0, ..AScanSim::default() };
    let (t, x) = simulate_ascan(&sim).expect("a simulated A-scan");
    let record = Record::new(&t, vec!["quiet".into()], vec![x]).expect("a record");
    let err = Gauge::default().read(&record, 0).expect_err("no echoes");
    assert!(err.to_string().contains("quiet"), "{err}");
}

/// Measured worst error over the five thicknesses (mm).
const WORST_MM: f64 = 0.0021;
