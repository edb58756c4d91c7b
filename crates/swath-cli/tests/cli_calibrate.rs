//! `swath calibrate sphere|plane` end to end: the real sphere capture, a plate generated here
//! from independent maths, and the bad-input paths.

mod common;
use common::{json, s, swath};

use std::path::{Path, PathBuf};

/// The real capture beside the project (a failure with the reason when it is missing).
fn real_sphere_dir() -> PathBuf {
    swath_testdata::real_data("sphere-r40-15poses")
}

#[test]
fn real_sphere_capture_calibrates_to_at_most_0_125_mm() {
    let dir = real_sphere_dir();
    let tmp = tempfile::tempdir().expect("tempdir");
    let calib = tmp.path().join("calib.toml");
    let svg = tmp.path().join("residuals.svg");
    let lines = format!("{}/line_*.yml", dir.display());
    let poses = dir.join("poses_xyzwpr.txt");
    let (ok, stdout, stderr) = swath(&[
        "calibrate",
        "sphere",
        "--lines",
        &lines,
        "--poses",
        s(&poses),
        "--pose-format",
        "fanuc",
        "--radius",
        "40",
        "--out",
        s(&calib),
        "--svg",
        s(&svg),
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let result = json(&stdout);
    let rms = result["rms_mm"].as_f64().expect("rms_mm");
    assert!(rms <= 0.125, "point-to-sphere RMS {rms} mm");
    assert!((rms - 0.12156).abs() < 0.0005, "RMS {rms} mm moved from the measured 0.12156 mm");
    let m = &result["flange_from_sensor"];
    assert_eq!(m.as_array().map(Vec::len), Some(4));
    assert_eq!(m[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    assert_eq!(result["per_pose"].as_array().map(Vec::len), Some(15));
    assert!(std::fs::read_to_string(&svg).expect("svg").contains("<svg"));

    // The calibration file feeds `swath build --calib`: the mapped points lie on one sphere of
    // radius 40 mm (checked here by an independent least-squares sphere fit).
    let cloud = tmp.path().join("sphere.xyz");
    let (ok, _, stderr) =
        swath(&["build", "--lines", &lines, "--poses", s(&poses), "--pose-format", "fanuc", "--calib", s(&calib), "--out", s(&cloud)]);
    assert!(ok, "{stderr}");
    let points = read_xyz(&cloud);
    assert!(points.len() > 30_000);
    let (center, radius) = fit_sphere(&points);
    assert!((radius - 40.0).abs() < 0.1, "radius {radius} mm, centre {center:?}");
}

#[test]
fn plate_scans_recover_the_mount_that_generated_them() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let mount = Pose { xyz: [12.0, -7.0, 95.0], wpr: [3.0, -2.0, 88.0] };
    let flange_poses: Vec<Pose> = [
        ([600.0, 0.0, 520.0], [180.0, 0.0, 0.0]),
        ([640.0, 30.0, 540.0], [165.0, 10.0, 20.0]),
        ([560.0, -40.0, 500.0], [195.0, -12.0, -35.0]),
        ([620.0, 50.0, 560.0], [170.0, -15.0, 60.0]),
        ([580.0, -20.0, 530.0], [188.0, 14.0, -80.0]),
        ([610.0, 10.0, 510.0], [176.0, 8.0, 120.0]),
        ([590.0, 25.0, 550.0], [184.0, -6.0, -150.0]),
    ]
    .iter()
    .map(|&(xyz, wpr)| Pose { xyz, wpr })
    .collect();
    let poses = write_plate_capture(tmp.path(), &mount, &flange_poses);
    let start = Pose { xyz: [10.0, -5.0, 100.0], wpr: [0.0, 0.0, 90.0] }.matrix();
    let mut args: Vec<String> = ["calibrate", "plane", "--lines"].iter().map(|v| v.to_string()).collect();
    args.push(format!("{}/plate_*.yml", tmp.path().display()));
    args.extend([
        "--poses".to_string(),
        poses.display().to_string(),
        "--pose-format".into(),
        "fanuc".into(),
        "--json".into(),
        "--initial".into(),
    ]);
    args.extend(start.iter().flatten().map(|v| v.to_string()));
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (ok, stdout, stderr) = swath(&refs);
    assert!(ok, "{stderr}");
    let result = json(&stdout);
    let truth = mount.matrix();
    for r in 0..3 {
        for c in 0..4 {
            let got = result["flange_from_sensor"][r][c].as_f64().expect("number");
            let tol = if c == 3 { 1e-3 } else { 1e-6 }; // mm; rotation entries
            assert!((got - truth[r][c]).abs() < tol, "entry ({r},{c}): {got} vs {}", truth[r][c]);
        }
    }
    assert!(result["rms_mm"].as_f64().expect("rms") < 1e-3);
}

#[test]
fn bad_inputs_fail_with_clear_messages() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let a = tmp.path().join("line_1.yml");
    let b = tmp.path().join("line_2.yml");
    std::fs::write(&a, "%YAML:1.0\n---\nscan_line: [ 1., 0., 380., 2., 0., 381. ]\n").expect("write");
    std::fs::write(&b, "%YAML:1.0\n---\nscan_line: [ .Nan, 0., .Nan, .Nan, 0., .Nan ]\n").expect("write");
    let poses = tmp.path().join("poses.txt");
    std::fs::write(&poses, "0 0 500 180 0 0\n").expect("write");
    let lines = format!("{}/line_*.yml", tmp.path().display());
    // two profiles, one pose row
    let (ok, _, stderr) =
        swath(&["calibrate", "sphere", "--lines", &lines, "--poses", s(&poses), "--pose-format", "fanuc", "--radius", "40"]);
    assert!(!ok);
    assert!(stderr.contains("2 profile files but 1 pose rows"), "{stderr}");
    // too few poses
    std::fs::write(&poses, "0 0 500 180 0 0\n1 0 500 180 0 0\n").expect("write");
    let (ok, _, stderr) =
        swath(&["calibrate", "sphere", "--lines", &lines, "--poses", s(&poses), "--pose-format", "fanuc", "--radius", "40"]);
    assert!(!ok);
    assert!(stderr.contains("at least 3 poses, got 2"), "{stderr}");
    // a NaN-only profile among good ones is named by its file, counted from 1 as the files are
    let arc: Vec<String> = (0..20).map(|k| format!("{}., 0., {}", k, 380 + k % 3)).collect();
    std::fs::write(&a, format!("%YAML:1.0\n---\nscan_line: [ {} ]\n", arc.join(", "))).expect("write");
    std::fs::write(tmp.path().join("line_3.yml"), format!("%YAML:1.0\n---\nscan_line: [ {} ]\n", arc.join(", "))).expect("write");
    std::fs::write(&poses, "0 0 500 180 0 0\n1 0 500 180 0 0\n2 0 500 180 0 0\n").expect("write");
    let (ok, _, stderr) =
        swath(&["calibrate", "sphere", "--lines", &lines, "--poses", s(&poses), "--pose-format", "fanuc", "--radius", "40"]);
    assert!(!ok);
    assert!(stderr.contains("line_2.yml: profile 2 has 0 valid samples") && stderr.contains("NaN"), "{stderr}");
    // unreadable pose file
    let (ok, _, stderr) = swath(&["calibrate", "plane", "--lines", &lines, "--poses", "/no/such/file.txt", "--pose-format", "fanuc"]);
    assert!(!ok);
    assert!(stderr.contains("/no/such/file.txt"), "{stderr}");
    // no file matches
    let (ok, _, stderr) = swath(&["calibrate", "sphere", "--lines", "/no/such/dir/*.yml", "--poses", s(&poses), "--pose-format", "fanuc"]);
    assert!(!ok);
    assert!(stderr.contains("no file matches"), "{stderr}");
}

/// A pose as FANUC numbers: mm and degrees, R = Rz(r)·Ry(p)·Rx(w).
#[derive(Clone, Copy)]
struct Pose {
    xyz: [f64; 3],
    wpr: [f64; 3],
}

impl Pose {
    /// The 4×4 matrix, multiplied out by hand here (independent of Swath's pose code).
    fn matrix(&self) -> [[f64; 4]; 4] {
        let [w, p, r] = self.wpr.map(f64::to_radians);
        let rx = [[1.0, 0.0, 0.0], [0.0, w.cos(), -w.sin()], [0.0, w.sin(), w.cos()]];
        let ry = [[p.cos(), 0.0, p.sin()], [0.0, 1.0, 0.0], [-p.sin(), 0.0, p.cos()]];
        let rz = [[r.cos(), -r.sin(), 0.0], [r.sin(), r.cos(), 0.0], [0.0, 0.0, 1.0]];
        let m = mul3(&mul3(&rz, &ry), &rx);
        let mut out = [[0.0; 4]; 4];
        for i in 0..3 {
            out[i][..3].copy_from_slice(&m[i]);
            out[i][3] = self.xyz[i];
        }
        out[3][3] = 1.0;
        out
    }
}

fn mul3(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn mul4(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Writes one YAML profile per flange pose: where the sensor's laser plane cuts the floor
/// z = 0 (base), for x from −40 to 40 mm along the line; returns the pose file.
fn write_plate_capture(dir: &Path, mount: &Pose, flange_poses: &[Pose]) -> PathBuf {
    let mut pose_text = String::new();
    for (i, pose) in flange_poses.iter().enumerate() {
        let base_from_sensor = mul4(&pose.matrix(), &mount.matrix());
        let mut values = Vec::new();
        for k in 0..81 {
            let x = -40.0 + k as f64;
            // p = o + x·X + z·Z with p_z = 0  ⇒  z = −(o_z + x·X_z) / Z_z
            let z = -(base_from_sensor[2][3] + x * base_from_sensor[2][0]) / base_from_sensor[2][2];
            values.push(format!("{x:e}, 0., {z:e}"));
        }
        std::fs::write(dir.join(format!("plate_{:02}.yml", i + 1)), format!("%YAML:1.0\n---\nscan_line: [ {} ]\n", values.join(", ")))
            .expect("write yml");
        pose_text.push_str(&format!("{} {} {} {} {} {}\n", pose.xyz[0], pose.xyz[1], pose.xyz[2], pose.wpr[0], pose.wpr[1], pose.wpr[2]));
    }
    let path = dir.join("plate_poses.txt");
    std::fs::write(&path, pose_text).expect("write poses");
    path
}

fn read_xyz(path: &Path) -> Vec<[f64; 3]> {
    std::fs::read_to_string(path)
        .expect("read")
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> =
                l.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).take(3).map_while(|t| t.parse().ok()).collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect()
}

/// Algebraic least-squares sphere: |p|² = 2c·p + (r² − |c|²), solved by normal equations.
fn fit_sphere(points: &[[f64; 3]]) -> ([f64; 3], f64) {
    let mut ata = [[0.0f64; 4]; 4];
    let mut atb = [0.0f64; 4];
    for p in points {
        let row = [2.0 * p[0], 2.0 * p[1], 2.0 * p[2], 1.0];
        let b = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        for i in 0..4 {
            atb[i] += row[i] * b;
            for j in 0..4 {
                ata[i][j] += row[i] * row[j];
            }
        }
    }
    let x = solve4(ata, atb);
    let c = [x[0], x[1], x[2]];
    (c, (x[3] + c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt())
}

fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> [f64; 4] {
    for col in 0..4 {
        let pivot = (col..4).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs())).expect("rows");
        a.swap(col, pivot);
        b.swap(col, pivot);
        for row in col + 1..4 {
            let f = a[row][col] / a[col][col];
            let pivot_row = a[col];
            for (k, value) in a[row].iter_mut().enumerate().skip(col) {
                *value -= f * pivot_row[k];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..4).rev() {
        x[row] = (b[row] - (row + 1..4).map(|k| a[row][k] * x[k]).sum::<f64>()) / a[row][row];
    }
    x
}
