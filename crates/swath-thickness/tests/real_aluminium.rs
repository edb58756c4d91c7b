//! The real 64 pulse-echo A-scans through a 40 mm aluminium block (arim's example data):
//! at 6320 m/s every trace in 39.30–39.46 mm with σ ≤ 0.03 mm; calibrated on trace 1, every
//! trace within 0.06 mm of 40 mm.

use swath_thickness::{calibrate_velocity, thickness_mm, Gauge, Record};

fn record() -> Record {
    let path = swath_testdata::real_data("ut-aluminium-40mm").join("ascans_pulse_echo.csv");
    let scans = swath_io::ascan::read_ascan_csv_file(&path).expect("the real A-scans");
    Record::new(&scans.time_us, scans.names, scans.traces).expect("a uniform record")
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    (mean, (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt())
}

#[test]
fn the_sampling_rate_is_read_from_the_time_column() {
    let r = record();
    assert!((r.sampling_mhz() - 25.0).abs() < 1e-6, "{}", r.sampling_mhz());
    assert_eq!(r.traces.len(), 64);
}

#[test]
fn every_trace_reads_39_3_to_39_46_mm_at_6320_m_s() {
    let readings = Gauge::default().read_all(&record()).expect("two echoes on every trace");
    assert!(readings.iter().all(|r| r.pair == [1, 2] && r.echoes_found == 2), "the record holds two echoes");
    let d: Vec<f64> = readings.iter().map(|r| thickness_mm(r.delay_us, 6320.0)).collect();
    let (mean, sd) = mean_sd(&d);
    let (lo, hi) = d.iter().fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    eprintln!("mean {mean:.4} mm, σ {sd:.4} mm, range {lo:.4}–{hi:.4} mm");
    assert!(lo >= 39.30 && hi <= 39.46, "range {lo:.4}–{hi:.4}");
    assert!(sd <= 0.03, "σ {sd:.4}");
    // pinned near the measured values
    assert!((mean - MEAN_MM).abs() < 0.01, "mean {mean:.4}");
    assert!(sd < SD_MM + 0.002, "σ {sd:.4}");
}

#[test]
fn calibrated_on_trace_1_every_trace_is_within_0_06_mm_of_40() {
    let readings = Gauge::default().read_all(&record()).expect("two echoes on every trace");
    let c = calibrate_velocity(readings[0].delay_us, 40.0).expect("a speed");
    let worst = readings.iter().map(|r| (thickness_mm(r.delay_us, c) - 40.0).abs()).fold(0.0, f64::max);
    eprintln!("calibrated speed {c:.1} m/s, worst |d − 40| {worst:.4} mm");
    assert!(worst <= 0.06, "{worst:.4}");
    assert!(worst < WORST_CALIBRATED_MM + 0.005, "{worst:.4}");
    assert!((c - 6320.0 * 40.0 / MEAN_MM).abs() < 10.0, "{c}");
}

/// Measured: mean thickness at 6320 m/s (mm).
const MEAN_MM: f64 = 39.380;
/// Measured: spread (mm).
const SD_MM: f64 = 0.0173;
/// Measured: worst deviation from 40 mm after calibration on trace 1 (mm).
const WORST_CALIBRATED_MM: f64 = 0.0507;
