//! SICK LMS400 records: the real conveyor recording (three scanners), and broken files.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use swath_io::lms400::{parse_lms400, read_lms400_file, BEAMS, RECORD_BYTES};
use swath_io::lms400_cloud::{encoder_positions, lms400_cloud, matched_positions, Match};
use swath_testdata::real_data;

fn file(k: usize) -> std::path::PathBuf {
    real_data("sick-lms400-conveyor").join(format!("irreg01_data0{k}.bin"))
}

#[test]
fn real_records_hold_what_the_readme_says() {
    for (k, scans) in [(1, 1318), (2, 1320), (3, 1318)] {
        let r = read_lms400_file(&file(k)).unwrap();
        assert_eq!(r.len(), scans, "scanner {k}");
        for rec in &r {
            assert_eq!(rec.device_id as usize, k);
            assert_eq!(rec.version, 1);
            assert_eq!(rec.serial_number, 12_345_678); // the XML's placeholder
            assert_eq!(rec.scan_frequency_hz, 330);
            assert_eq!(rec.start_angle_1e4_deg, 550_000); // 55°
            assert_eq!(rec.angular_step_1e4_deg, 1250); // 0.125°
            assert_eq!(rec.distances_mm.len(), BEAMS);
            assert!(rec.distances_mm.iter().all(|&d| d == 0 || (1100..=3100).contains(&d)));
        }
        // Telegram counters step by one; scan counters by one, or two over a dropped scan.
        assert!(r.windows(2).all(|w| w[1].telegram_counter == w[0].telegram_counter + 1));
        assert!(r.windows(2).all(|w| matches!(w[1].scan_counter - w[0].scan_counter, 1 | 2)));
        // SyscountScan in µs: about 3030 µs a scan (330 Hz).
        let span = f64::from(r[r.len() - 1].syscount_us - r[0].syscount_us);
        let steps = f64::from(r[r.len() - 1].scan_counter - r[0].scan_counter);
        assert!((span / steps - 1e6 / 330.0).abs() < 10.0, "{}", span / steps);
        let moving = r.iter().any(|x| x.encoder_ticks != r[0].encoder_ticks);
        assert_eq!(moving, k == 1, "only scanner 1 has an encoder");
    }
    let r1 = read_lms400_file(&file(1)).unwrap();
    assert_eq!((r1[0].encoder_ticks, r1[r1.len() - 1].encoder_ticks), (77_607, 84_935));
    assert!((r1[0].beam_angle_rad(559) - (55.0 + 559.0 * 0.125_f64).to_radians()).abs() < 1e-12);
}

#[test]
fn clouds_are_organised_scans_with_no_echo_as_nan() {
    let r = read_lms400_file(&file(1)).unwrap();
    let y = encoder_positions(&r, 0.5, "s1").unwrap();
    assert_eq!(y[0], 0.0);
    assert!((y[y.len() - 1] - 0.5 * (84_935 - 77_607) as f64).abs() < 1e-9);
    let cloud = lms400_cloud(&r, &y).unwrap();
    assert_eq!(cloud.len(), r.len() * BEAMS);
    let zeros = r.iter().flat_map(|x| &x.distances_mm).filter(|&&d| d == 0).count();
    assert_eq!(cloud.len() - cloud.valid_count(), zeros);
    // Beam 280 points at 90°: straight down the z axis.
    let d = f64::from(r[10].distances_mm[280]);
    let p = cloud.positions[10 * BEAMS + 280];
    assert!(f64::from(p[0]).abs() < 1e-3 * d && (f64::from(p[2]) - d).abs() < 1e-3, "{p:?}");
    assert_eq!(p[1] as f64, y[10] as f32 as f64);
}

#[test]
fn scanners_without_encoder_match_by_counter_or_clock_up_to_a_constant() {
    let r1 = read_lms400_file(&file(1)).unwrap();
    for k in [2, 3] {
        let r = read_lms400_file(&file(k)).unwrap();
        assert!(encoder_positions(&r, 1.0, "s").unwrap_err().to_string().contains("no encoder"));
        let by_counter = matched_positions(&r, &r1, Match::ScanCounter, 1.0, "s").unwrap();
        let by_clock = matched_positions(&r, &r1, Match::Syscount, 1.0, "s").unwrap();
        let mut d: Vec<f64> = by_counter.iter().zip(&by_clock).map(|(a, b)| b - a).filter(|v| v.is_finite()).collect();
        assert!(d.len() > 1290, "{k}: {} scans placed by both", d.len());
        d.sort_by(f64::total_cmp);
        let median = d[d.len() / 2];
        // The devices' counters are offset against their clocks by a constant (measured:
        // −15 ticks for scanner 2, +6 for scanner 3); the rest is the clock's 1 ms steps.
        let expected = if k == 2 { -15.0 } else { 6.0 };
        assert!((median - expected).abs() <= 1.0, "{k}: median {median}");
        let within = d.iter().filter(|v| (*v - median).abs() <= 4.0).count();
        // Measured: 95.6 % (scanner 2) and more (scanner 3) within 4 ticks (≈ 0.7 scan).
        assert!(within as f64 >= 0.95 * d.len() as f64, "{k}: {within} of {}", d.len());
    }
}

fn record(length_front: u32, length_back: u32) -> Vec<u8> {
    let mut r = vec![0_u8; RECORD_BYTES];
    r[0..4].copy_from_slice(&length_front.to_le_bytes());
    r[RECORD_BYTES - 4..].copy_from_slice(&length_back.to_le_bytes());
    r[30..32].copy_from_slice(&330_u16.to_le_bytes());
    r[36..38].copy_from_slice(&1250_u16.to_le_bytes());
    r
}

#[test]
fn broken_files_are_clear_errors() {
    let good = record(1166, 1166);
    assert_eq!(parse_lms400(&good, "one").unwrap().len(), 1);
    let e = parse_lms400(&[], "empty").unwrap_err().to_string();
    assert!(e.contains("at least one LMS400 record") && e.contains("empty"), "{e}");
    let mut two = good.clone();
    two.extend_from_slice(&good[..500]);
    let e = parse_lms400(&two, "cut").unwrap_err().to_string();
    assert!(e.contains("byte 1170") && e.contains("record 2") && e.contains("truncated"), "{e}");
    let e = parse_lms400(&record(1000, 1166), "front").unwrap_err().to_string();
    assert!(e.contains("byte 0") && e.contains("length field 1166") && e.contains("1000"), "{e}");
    let mut shifted = good.clone();
    shifted.extend(record(1166, 7));
    let e = parse_lms400(&shifted, "back").unwrap_err().to_string();
    assert!(e.contains(&format!("byte {}", 2 * RECORD_BYTES - 4)) && e.contains("record 2"), "{e}");
    let mut no_freq = good.clone();
    no_freq[30] = 0;
    no_freq[31] = 0;
    assert!(parse_lms400(&no_freq, "f").unwrap_err().to_string().contains("scan frequency"));
    let r = parse_lms400(&good, "one").unwrap();
    assert!(lms400_cloud(&r, &[]).is_err());
    assert!(encoder_positions(&r, f64::NAN, "s").is_err());
    assert!(encoder_positions(&r, -1.0, "s").is_err());
}
