//! Empty, tiny, NaN-laden and flat clouds and bad parameters get a clear error.

use swath_measure::{measure_parts, Error, MeasureOptions};

/// A 40 × 40 mm belt at z = 0 sampled every 0.5 mm with a 10 × 10 × 12 mm block in the middle.
fn belt_with_block() -> Vec<[f32; 3]> {
    let mut v = Vec::new();
    for i in 0..80 {
        for j in 0..80 {
            let (x, y) = (i as f32 * 0.5, j as f32 * 0.5);
            let z = if (15.0..25.0).contains(&x) && (15.0..25.0).contains(&y) { 12.0 } else { 0.0 };
            v.push([x, y, z]);
        }
    }
    v
}

#[test]
fn a_block_on_a_belt_is_measured() {
    let parts = measure_parts(&belt_with_block(), &MeasureOptions::default()).expect("one part");
    assert_eq!(parts.len(), 1);
    let p = &parts[0];
    // true border at 14.75 … 24.75 in x (midway between samples), the points' own y in y
    assert!((p.center[0] - 19.75).abs() < 0.3 && (p.center[1] - 19.75).abs() < 0.3, "{:?}", p.center);
    assert!((p.border_height_mm - 12.0).abs() < 1e-6);
}

#[test]
fn empty_tiny_nan_and_flat_clouds_are_refused() {
    let o = MeasureOptions::default();
    assert!(matches!(measure_parts(&[], &o), Err(Error::BadCloud(m)) if m.contains("empty")));
    assert!(matches!(measure_parts(&[[0.0, 0.0, 10.0]; 2], &o), Err(Error::BadCloud(_))));
    let nan = vec![[f32::NAN, 0.0, 1.0]; 100];
    assert!(matches!(measure_parts(&nan, &o), Err(Error::BadCloud(m)) if m.contains("0 finite")));
    let mut laden = belt_with_block();
    for p in laden.iter_mut().step_by(7) {
        p[2] = f32::NAN;
    }
    assert_eq!(measure_parts(&laden, &o).expect("NaN points are skipped").len(), 1);
    let flat: Vec<[f32; 3]> = belt_with_block().into_iter().map(|p| [p[0], p[1], 0.0]).collect();
    let err = measure_parts(&flat, &o).expect_err("nothing above 9 mm");
    assert!(matches!(err, Error::NoPart(ref m) if m.contains("9 mm")), "{err}");
    let line: Vec<[f32; 3]> = (0..50).map(|i| [i as f32, 0.0, 10.0]).collect();
    assert!(matches!(measure_parts(&line, &o), Err(Error::BadCloud(m)) if m.contains("no area")));
}

#[test]
fn bad_parameters_are_refused() {
    let cloud = belt_with_block();
    for cell in [0.0, -1.0, f64::NAN] {
        let o = MeasureOptions { cell_mm: Some(cell), ..MeasureOptions::default() };
        assert!(matches!(measure_parts(&cloud, &o), Err(Error::BadParameter(_))), "cell {cell}");
    }
    let o = MeasureOptions { cell_mm: Some(1e-6), ..MeasureOptions::default() };
    assert!(matches!(measure_parts(&cloud, &o), Err(Error::BadParameter(m)) if m.contains("larger --cell")));
    let o = MeasureOptions { threshold_mm: f64::NAN, ..MeasureOptions::default() };
    assert!(matches!(measure_parts(&cloud, &o), Err(Error::BadParameter(_))));
}
