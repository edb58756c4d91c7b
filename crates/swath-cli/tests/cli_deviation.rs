//! `swath register cad` and `swath deviation` end to end on a box whose geometry is known:
//! a scan of three faces moved by a known transform is fitted back; the deviation of a scan
//! with a 0.5 mm bump shows the bump outside; a mesh as input gives its vertices' deviation;
//! bad input gets a clear error.

mod common;

use std::path::{Path, PathBuf};

use common::{failure, run_json, s};

/// The box [0, 40] × [0, 30] × [0, 20] mm as an ASCII STL, triangles counter-clockwise seen
/// from outside.
fn write_box_stl(path: &Path) {
    let size = [40.0f64, 30.0, 20.0];
    let centre = size.map(|x| x / 2.0);
    let mut text = String::from("solid box\n");
    for axis in 0..3 {
        for high in [false, true] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |a: f64, b: f64| {
                let mut p = [0.0; 3];
                p[axis] = if high { size[axis] } else { 0.0 };
                p[u] = a * size[u];
                p[v] = b * size[v];
                p
            };
            let quad = [corner(0.0, 0.0), corner(1.0, 0.0), corner(1.0, 1.0), corner(0.0, 1.0)];
            for tri in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                let (e1, e2) = ([0, 1, 2].map(|k| tri[1][k] - tri[0][k]), [0, 1, 2].map(|k| tri[2][k] - tri[0][k]));
                let n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
                let outward = (0..3).map(|k| n[k] * (tri[0][k] - centre[k])).sum::<f64>() > 0.0;
                let tri = if outward { tri } else { [tri[0], tri[2], tri[1]] };
                text += "facet normal 0 0 0\nouter loop\n";
                for p in tri {
                    text += &format!("vertex {} {} {}\n", p[0], p[1], p[2]);
                }
                text += "endloop\nendfacet\n";
            }
        }
    }
    text += "endsolid box\n";
    std::fs::write(path, text).expect("write stl");
}

/// Points on the box's top (z = 20), x = 40 and y = 30 faces every 0.5 mm (1 mm in from the
/// edges), the top raised by `bump_mm` within 5 mm of (20, 15).
fn box_scan(bump_mm: f64) -> Vec<[f64; 3]> {
    let mut points = Vec::new();
    let steps = |from: f64, to: f64| (0..).map(move |i| from + 0.5 * f64::from(i)).take_while(move |x| *x <= to);
    for x in steps(1.0, 39.0) {
        for y in steps(1.0, 29.0) {
            let bump = if (x - 20.0).abs() <= 5.0 && (y - 15.0).abs() <= 5.0 { bump_mm } else { 0.0 };
            points.push([x, y, 20.0 + bump]);
        }
    }
    for a in steps(1.0, 19.0) {
        for y in steps(1.0, 29.0) {
            points.push([40.0, y, a]);
        }
        for x in steps(1.0, 39.0) {
            points.push([x, 30.0, a]);
        }
    }
    points
}

/// `points` mapped by a rotation of `deg` about z through (20, 15, 10), then shifted by `shift`.
fn moved(points: &[[f64; 3]], deg: f64, shift: [f64; 3]) -> Vec<[f64; 3]> {
    let (s, c) = deg.to_radians().sin_cos();
    points
        .iter()
        .map(|p| {
            [
                c * (p[0] - 20.0) - s * (p[1] - 15.0) + 20.0 + shift[0],
                s * (p[0] - 20.0) + c * (p[1] - 15.0) + 15.0 + shift[1],
                p[2] + shift[2],
            ]
        })
        .collect()
}

fn write_ply(path: &Path, points: &[[f64; 3]]) {
    let mut text = format!("ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty ushort intensity\nend_header\n", points.len());
    for p in points {
        text += &format!("{} {} {} 7\n", p[0], p[1], p[2]);
    }
    std::fs::write(path, text).expect("write ply");
}

struct Files {
    _dir: tempfile::TempDir,
    root: PathBuf,
    reference: PathBuf,
}

fn files() -> Files {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = dir.path().to_path_buf();
    let reference = root.join("box.stl");
    write_box_stl(&reference);
    Files { _dir: dir, root, reference }
}

#[test]
fn register_cad_recovers_a_known_motion_and_writes_the_aligned_scan() {
    let f = files();
    let scan = f.root.join("scan.ply");
    // 0.3° about z and (0.4, −0.3, 0.2) mm: the fit must undo it.
    write_ply(&scan, &moved(&box_scan(0.0), 0.3, [0.4, -0.3, 0.2]));
    let out = f.root.join("aligned.ply");
    let r = run_json(&["register", "cad", s(&scan), s(&f.reference), "--out", s(&out)]);
    let m = &r["cad_from_scan"];
    let (s_, c) = (-0.3f64).to_radians().sin_cos();
    // The inverse: rotate back by −0.3° about (20, 15, 10) after removing the shift.
    let expected_tx = 20.0 - c * (20.0 + 0.4) + s_ * (15.0 - 0.3);
    assert!((m[0][0].as_f64().expect("m00") - c).abs() < 1e-6, "{m}");
    assert!((m[1][0].as_f64().expect("m10") - s_).abs() < 1e-6, "{m}");
    assert!((m[0][3].as_f64().expect("tx") - expected_tx).abs() < 1e-3, "{m} vs tx {expected_tx}");
    assert!((m[2][3].as_f64().expect("tz") + 0.2).abs() < 1e-3, "{m}");
    assert!(r["rms_mm"].as_f64().expect("rms") < 1e-3, "{r}");
    assert!(r["inlier_share"].as_f64().expect("share") > 0.99, "{r}");
    for name in ["rx_rad", "ry_rad", "rz_rad", "tx_mm", "ty_mm", "tz_mm"] {
        assert!(r["sigma"][name].as_f64().is_some(), "{name}: {r}");
    }
    assert!(r["seconds"].as_f64().is_some());
    // The aligned scan lies on the box: its deviation as given is ≈ 0, and the result can be
    // fed back as --init.
    let init = f.root.join("fit.json");
    std::fs::write(&init, r.to_string()).expect("init");
    let d = run_json(&["deviation", s(&scan), s(&f.reference), "--no-fit", "--init", s(&init)]);
    assert!(d["max_mm"].as_f64().expect("max") < 1e-3, "{d}");
    let d = run_json(&["deviation", s(&out), s(&f.reference), "--no-fit"]);
    assert!(d["max_mm"].as_f64().expect("max") < 1e-3, "{d}");
}

#[test]
fn deviation_shows_a_bump_outside_and_writes_colours_and_a_report() {
    let f = files();
    let scan = f.root.join("bump.ply");
    write_ply(&scan, &moved(&box_scan(0.5), 0.2, [0.3, 0.0, -0.2]));
    let (out, report) = (f.root.join("coloured.ply"), f.root.join("report.md"));
    let r = run_json(&["deviation", s(&scan), s(&f.reference), "--tolerance", "0.1", "--out", s(&out), "--report", s(&report)]);
    println!("{r}");
    let get = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k}: {r}"));
    // The bump (21 × 21 of 4131 points) sits 0.5 mm outside; the robust fit keeps to the rest.
    assert!((get("max_mm") - 0.5).abs() < 0.01, "{r}");
    assert!((get("max_signed_mm") - 0.5).abs() < 0.01, "{r}");
    let n = box_scan(0.0).len() as f64;
    let bump_share = 441.0 / n;
    assert!((get("within_tolerance_share") - (1.0 - bump_share)).abs() < 0.005, "{r}");
    assert!(r["fit"]["rms_mm"].as_f64().is_some(), "{r}");
    for key in ["mean_mm", "rms_mm", "p95_mm"] {
        assert!(r[key].as_f64().is_some(), "{key}");
    }
    let header = std::fs::read(&out).expect("coloured");
    let text = String::from_utf8_lossy(&header[..400.min(header.len())]).into_owned();
    assert!(text.starts_with("ply\nformat binary_little_endian 1.0\n"), "{text}");
    for p in ["intensity", "deviation_mm", "red", "green", "blue"] {
        assert!(text.contains(&format!(" {p}\n")), "{p} missing: {text}");
    }
    let md = std::fs::read_to_string(&report).expect("report");
    assert!(md.contains("| max of abs(d) |") && md.contains("best fit"), "{md}");
}

#[test]
fn a_mesh_as_input_gives_its_vertices_deviation() {
    let f = files();
    let r = run_json(&["deviation", s(&f.reference), s(&f.reference), "--no-fit"]);
    assert_eq!(r["count"].as_u64(), Some(8), "{r}"); // the STL's corners, welded on reading
    assert!(r["max_mm"].as_f64().expect("max") < 1e-6, "{r}");
}

#[test]
fn bad_input_gets_a_clear_error() {
    let f = files();
    let scan = f.root.join("scan.ply");
    write_ply(&scan, &box_scan(0.0));
    let reference = s(&f.reference);
    let e = failure(&["deviation", s(&scan), s(&scan)]);
    assert!(e.contains("has no triangles"), "{e}");
    let e = failure(&["deviation", s(&scan), reference, "--tolerance", "0"]);
    assert!(e.contains("tolerance"), "{e}");
    let empty = f.root.join("empty.ply");
    write_ply(&empty, &[[f64::NAN; 3]]);
    let e = failure(&["register", "cad", s(&empty), reference]);
    assert!(e.contains("no finite point"), "{e}");
    let bad = f.root.join("bad.json");
    std::fs::write(&bad, "[[1,0,0],[0,1,0]]").expect("bad init");
    let e = failure(&["register", "cad", s(&scan), reference, "--init", s(&bad)]);
    assert!(e.contains("--init") && e.contains("4×4"), "{e}");
    let far = f.root.join("far.json");
    std::fs::write(&far, "[[1,0,0,0],[0,1,0,0],[0,0,1,50],[0,0,0,1]]").expect("far init");
    let e = failure(&["register", "cad", s(&scan), reference, "--init", s(&far)]);
    assert!(e.contains("too far off"), "{e}");
    let e = failure(&["deviation", s(&scan), reference, "--out", "/nonexistent/dir/x.ply"]);
    assert!(e.contains("--out"), "{e}");
}
