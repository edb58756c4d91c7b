//! Bad records and parameters get a clear error, never a panic.

use swath_thickness::{calibrate_velocity, check_velocity, Error, Gauge, Record};

fn times(n: usize) -> Vec<f64> {
    (0..n).map(|i| i as f64 * 0.04).collect()
}

#[test]
fn short_ragged_non_uniform_and_nan_records_are_refused() {
    let short = Record::new(&times(5), vec!["a".into()], vec![vec![0.0; 5]]);
    assert!(matches!(short, Err(Error::BadRecord(ref m)) if m.contains("at least 16")), "{short:?}");
    let ragged = Record::new(&times(32), vec!["a".into()], vec![vec![0.0; 31]]);
    assert!(matches!(ragged, Err(Error::BadRecord(ref m)) if m.contains("31 samples")), "{ragged:?}");
    let mut t = times(32);
    t[10] += 0.02;
    let uneven = Record::new(&t, vec!["a".into()], vec![vec![0.0; 32]]);
    assert!(matches!(uneven, Err(Error::BadRecord(ref m)) if m.contains("non-uniform")), "{uneven:?}");
    let mut x = vec![0.0_f32; 32];
    x[3] = f32::NAN;
    let nan = Record::new(&times(32), vec!["el07".into()], vec![x]);
    assert!(matches!(nan, Err(Error::BadRecord(ref m)) if m.contains("el07")), "{nan:?}");
    let none = Record::new(&times(32), vec![], vec![]);
    assert!(none.is_err());
    let backwards: Vec<f64> = times(32).into_iter().rev().collect();
    assert!(Record::new(&backwards, vec!["a".into()], vec![vec![0.0; 32]]).is_err());
}

#[test]
fn a_flat_trace_has_no_echoes() {
    let r = Record::new(&times(64), vec!["flat".into()], vec![vec![0.0; 64]]).expect("a record");
    let err = Gauge::default().read(&r, 0).expect_err("no echoes");
    assert!(matches!(err, Error::NoEchoes { ref trace, .. } if trace == "flat"), "{err:?}");
    assert!(Gauge::default().read(&r, 5).is_err(), "no trace 6");
}

#[test]
fn bad_speeds_and_references_are_refused() {
    assert!(check_velocity(0.0).is_err() && check_velocity(f64::NAN).is_err() && check_velocity(-6320.0).is_err());
    assert!(check_velocity(6320.0).is_ok());
    assert!(calibrate_velocity(12.5, 0.0).is_err());
    assert!(calibrate_velocity(f64::NAN, 40.0).is_err());
    let c = calibrate_velocity(12.5, 40.0).expect("a speed");
    assert!((c - 6400.0).abs() < 1e-9, "{c}");
    let g = Gauge { reach_us: 0.0, ..Gauge::default() };
    let r = Record::new(&times(64), vec!["a".into()], vec![vec![0.0; 64]]).expect("a record");
    assert!(matches!(g.read(&r, 0), Err(Error::BadParameter(_))));
}
