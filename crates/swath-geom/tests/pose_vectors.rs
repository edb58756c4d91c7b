//! Robot pose conventions checked against independent test vectors computed with SciPy
//! (`testdata/poses/generate_vectors.py` → `vectors.json`). Rotations are rebuilt here from
//! the returned values with hand-written formulas (elementary rotations, quaternion matrix,
//! Rodrigues), not with the code under test.

use std::collections::BTreeMap;

use nalgebra::Matrix3;
use swath_geom::pose::{iso_from_matrix, iso_from_values, values_from_iso, Convention};
use swath_geom::{matrix_rows, Iso3, Matrix4};

const VECTORS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/poses/vectors.json");

#[derive(serde::Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}

#[derive(serde::Deserialize)]
struct Case {
    name: String,
    source: String,
    source_values: Vec<f64>,
    matrix: [[f64; 4]; 4],
    values: BTreeMap<String, Vec<f64>>,
}

fn load() -> Vec<Case> {
    let text = std::fs::read_to_string(VECTORS).expect("read testdata/poses/vectors.json");
    let vectors: Vectors = serde_json::from_str(&text).expect("parse vectors.json");
    assert!(vectors.cases.len() >= 100, "expected the full vector table");
    vectors.cases
}

fn convention(name: &str) -> Convention {
    name.parse().expect("known convention")
}

fn rotation_of(rows: &[[f64; 4]; 4]) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| rows[r][c])
}

fn translation_of(rows: &[[f64; 4]; 4]) -> [f64; 3] {
    [rows[0][3], rows[1][3], rows[2][3]]
}

fn max_abs_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).abs().max()
}

fn rx(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn ry(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

fn rz(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn quaternion_matrix(w: f64, x: f64, y: f64, z: f64) -> Matrix3<f64> {
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

fn rodrigues(v: [f64; 3]) -> Matrix3<f64> {
    let theta = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if theta == 0.0 {
        return Matrix3::identity();
    }
    let k = [v[0] / theta, v[1] / theta, v[2] / theta];
    let kx = Matrix3::new(0.0, -k[2], k[1], k[2], 0.0, -k[0], -k[1], k[0], 0.0);
    Matrix3::identity() + kx * theta.sin() + kx * kx * (1.0 - theta.cos())
}

/// Rotation (independent formulas) and translation (mm) of values in a convention.
fn independent_pose(conv: Convention, v: &[f64]) -> (Matrix3<f64>, [f64; 3]) {
    let t = [v[0], v[1], v[2]];
    let m = [v[0] * 1000.0, v[1] * 1000.0, v[2] * 1000.0];
    match conv {
        Convention::Kuka => (rz(v[3].to_radians()) * ry(v[4].to_radians()) * rx(v[5].to_radians()), t),
        Convention::Fanuc => (rz(v[5].to_radians()) * ry(v[4].to_radians()) * rx(v[3].to_radians()), t),
        Convention::Abb => (quaternion_matrix(v[3], v[4], v[5], v[6]), t),
        Convention::Ur => (rodrigues([v[3], v[4], v[5]]), m),
        Convention::Urdf => (rz(v[5]) * ry(v[4]) * rx(v[3]), m),
        Convention::Matrix => {
            let rows: [[f64; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|c| v[4 * r + c]));
            (rotation_of(&rows), translation_of(&rows))
        }
    }
}

fn assert_translation_close(name: &str, got: [f64; 3], want: [f64; 3], tol_mm: f64) {
    for i in 0..3 {
        assert!((got[i] - want[i]).abs() <= tol_mm, "{name}: translation[{i}] {} vs {} mm", got[i], want[i]);
    }
}

/// (a) Our iso_from_X of SciPy's values gives SciPy's matrix.
#[test]
fn iso_from_values_matches_scipy_matrix() {
    for case in load() {
        let mut inputs: Vec<(String, Vec<f64>)> = case.values.clone().into_iter().collect();
        inputs.push((case.source.clone(), case.source_values.clone()));
        for (conv_name, values) in inputs {
            let pose = iso_from_values(convention(&conv_name), &values).expect("valid pose");
            let rows = matrix_rows(&pose);
            let err = max_abs_diff(&rotation_of(&rows), &rotation_of(&case.matrix));
            assert!(err <= 1e-12, "{} via {conv_name}: rotation off by {err:e}", case.name);
            // 1e-12 mm, plus one ulp of the value for the m→mm scaling.
            let want = translation_of(&case.matrix);
            let tol = want.iter().fold(1e-12_f64, |t, v| t.max(v.abs() * 4.0 * f64::EPSILON));
            assert_translation_close(&case.name, translation_of(&rows), want, tol);
        }
    }
}

fn is_gimbal_locked(case: &Case) -> bool {
    case.values["kuka"][4].abs() > 89.999_999
}

fn check_canonical(name: &str, conv: Convention, v: &[f64]) {
    let in_half_open = |a: f64, half: f64| a > -half && a <= half;
    match conv {
        Convention::Kuka | Convention::Fanuc => {
            assert!(v[4].abs() <= 90.0, "{name} {conv}: middle angle {}", v[4]);
            assert!(in_half_open(v[3], 180.0) && in_half_open(v[5], 180.0), "{name} {conv}: {v:?}");
        }
        Convention::Urdf => {
            let pi = std::f64::consts::PI;
            assert!(v[4].abs() <= pi / 2.0, "{name}: pitch {}", v[4]);
            assert!(in_half_open(v[3], pi) && in_half_open(v[5], pi), "{name}: {v:?}");
        }
        Convention::Abb => {
            assert!(v[3] >= 0.0, "{name}: w = {}", v[3]);
            let norm = v[3..7].iter().map(|q| q * q).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12, "{name}: |q| = {norm}");
        }
        Convention::Ur => {
            let angle = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
            assert!(angle <= std::f64::consts::PI + 1e-15, "{name}: angle {angle}");
        }
        _ => {}
    }
}

fn angle_diff_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// (b) Our X_from_iso of SciPy's matrix reproduces the rotation, lies in the canonical
/// ranges, and away from gimbal lock equals SciPy's own triple.
#[test]
fn values_from_iso_reproduce_scipy_rotation() {
    for case in load() {
        let pose = iso_from_matrix(&Matrix4::from_fn(|r, c| case.matrix[r][c])).expect("rigid");
        let want_r = rotation_of(&case.matrix);
        for conv in Convention::ALL {
            let v = values_from_iso(conv, &pose);
            assert_eq!(v.len(), conv.value_count());
            let (got_r, got_t) = independent_pose(conv, &v);
            let err = max_abs_diff(&got_r, &want_r);
            assert!(err <= 1e-9, "{} {conv}: rotation off by {err:e} ({v:?})", case.name);
            assert_translation_close(&case.name, got_t, translation_of(&case.matrix), 1e-9);
            check_canonical(&case.name, conv, &v);
        }
        if !is_gimbal_locked(&case) {
            let tol = triple_tolerance_deg(case.values["kuka"][4]);
            for conv in [Convention::Kuka, Convention::Fanuc] {
                let ours = values_from_iso(conv, &pose);
                let scipy = &case.values[conv.name()];
                for i in 3..6 {
                    let d = angle_diff_deg(ours[i], scipy[i]);
                    assert!(d < tol, "{} {conv}[{i}]: {} vs scipy {}", case.name, ours[i], scipy[i]);
                }
            }
        }
    }
}

/// Tolerance (deg) for comparing Euler triples: the outer angles are only defined to about
/// ε / cos B rad near the lock, so the bound grows as 1/cos B.
fn triple_tolerance_deg(b_deg: f64) -> f64 {
    1e-9 + 1e-12 / b_deg.to_radians().cos().abs()
}

/// Away from gimbal lock our triple equals the KUKA / FANUC triple the case was made from
/// (the exact ground truth), within the conditioning bound.
#[test]
fn euler_triples_recover_the_source_angles() {
    let mut checked = 0;
    for case in load() {
        let Ok(conv @ (Convention::Kuka | Convention::Fanuc)) = case.source.parse::<Convention>() else {
            continue;
        };
        let src = &case.source_values;
        if src[4].abs() >= 90.0 || src[3].abs() == 180.0 || src[5].abs() == 180.0 {
            continue; // not unique there; covered by the rotation checks
        }
        let pose = iso_from_values(conv, src).expect("valid");
        let ours = values_from_iso(conv, &pose);
        let tol = triple_tolerance_deg(src[4]);
        for i in 3..6 {
            let d = angle_diff_deg(ours[i], src[i]);
            assert!(d < tol, "{} [{i}]: {} vs source {} (tol {tol:e})", case.name, ours[i], src[i]);
        }
        checked += 1;
    }
    assert!(checked >= 18, "only {checked} cases checked");
}

/// (b, detail) At gimbal lock the KUKA C angle is 0 and B is exactly ±90°.
#[test]
fn gimbal_lock_cases_put_rotation_in_a() {
    let cases = load();
    let locked: Vec<&Case> = cases.iter().filter(|c| is_gimbal_locked(c)).collect();
    assert!(locked.len() >= 4, "the table has B = ±90 cases");
    for case in locked {
        let pose = iso_from_matrix(&Matrix4::from_fn(|r, c| case.matrix[r][c])).expect("rigid");
        let kuka = values_from_iso(Convention::Kuka, &pose);
        assert_eq!(kuka[5], 0.0, "{}: C", case.name);
        assert!((kuka[4].abs() - 90.0).abs() < 1e-9, "{}: B = {}", case.name, kuka[4]);
        let fanuc = values_from_iso(Convention::Fanuc, &pose);
        assert_eq!(fanuc[3], 0.0, "{}: W", case.name);
    }
}

fn assert_same_pose(name: &str, a: &Iso3, b: &Iso3) {
    let (ra, rb) = (matrix_rows(a), matrix_rows(b));
    let err = max_abs_diff(&rotation_of(&ra), &rotation_of(&rb));
    assert!(err <= 1e-9, "{name}: rotation off by {err:e}");
    assert_translation_close(name, translation_of(&ra), translation_of(&rb), 1e-9);
}

/// (c) Every pair of conventions round-trips: X → pose → Y → pose gives the same pose.
#[test]
fn every_convention_pair_round_trips() {
    for case in load() {
        let pose = iso_from_matrix(&Matrix4::from_fn(|r, c| case.matrix[r][c])).expect("rigid");
        for from in Convention::ALL {
            let via_from = iso_from_values(from, &values_from_iso(from, &pose)).expect("valid");
            for to in Convention::ALL {
                let via_to = iso_from_values(to, &values_from_iso(to, &via_from)).expect("valid");
                assert_same_pose(&format!("{} {from}→{to}", case.name), &via_to, &pose);
            }
        }
    }
}
