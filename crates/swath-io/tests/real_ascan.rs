//! A-scan CSV: the real 64-element aluminium capture, and malformed inputs.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use swath_testdata::real_data;

use swath_io::ascan::{parse_ascan_csv, read_ascan_csv_file};

#[test]
fn real_file_has_750_rows_of_64_traces_at_25_mhz() {
    let dir = real_data("ut-aluminium-40mm");
    let scans = read_ascan_csv_file(&dir.join("ascans_pulse_echo.csv")).unwrap();
    assert_eq!(scans.time_us.len(), 750);
    assert_eq!(scans.names.len(), 64);
    assert_eq!(scans.names[0], "el01");
    assert_eq!(scans.names[63], "el64");
    assert!(scans.traces.iter().all(|t| t.len() == 750));
    // README: 0 … 29.96 µs in 0.04 µs steps.
    assert_eq!(scans.time_us[0], 0.0);
    assert!((scans.time_us[749] - 29.96).abs() < 1e-9);
    assert!(scans.time_us.windows(2).all(|w| (w[1] - w[0] - 0.04).abs() < 1e-6));
    // ±1 full scale.
    assert!(scans.traces.iter().flatten().all(|a| a.abs() <= 1.0));
    // First data row, first trace: "0,-0.0078125,…".
    assert_eq!(scans.traces[0][0], -0.0078125);
}

#[test]
fn malformed_rows_name_their_line() {
    let e = parse_ascan_csv(b"t_us,a,b\n0,1,2\n0.04,1\n", "m").unwrap_err().to_string();
    assert!(e.starts_with("line 3:") && e.contains("3 comma-separated") && e.contains("2 fields"), "{e}");
    let e = parse_ascan_csv(b"t_us,a,b\n0,1,2\n0.04,1,zz\n", "m").unwrap_err().to_string();
    assert!(e.starts_with("line 3:") && e.contains("column 3") && e.contains("'zz'"), "{e}");
    let e = parse_ascan_csv(b"time,a\n0,1\n", "m").unwrap_err().to_string();
    assert!(e.contains("'t_us'"), "{e}");
    assert!(parse_ascan_csv(b"", "m").is_err());
    assert!(parse_ascan_csv(b"t_us,a\n", "m").unwrap_err().to_string().contains("at least one data row"));
}

#[test]
fn small_input_reads_columns_into_traces() {
    let s = parse_ascan_csv("\u{feff}t_us,a,b\r\n0,1,2\r\n\r\n0.5,-1,0.25\r\n".as_bytes(), "m").unwrap();
    assert_eq!(s.time_us, vec![0.0, 0.5]);
    assert_eq!(s.traces, vec![vec![1.0, -1.0], vec![2.0, 0.25]]);
}
