//! `swath build` of plain-text scan lines goes through acquisition: every frame of the cell,
//! the beam frame included, moves the points as the chain composed by hand says.

mod common;
use common::{s, swath};

use std::path::Path;
use swath_geom::{Iso3, Point3, UnitQuat, Vector3};

/// Two scan lines (x, 0, z samples, sensor / beam frame, mm).
const LINES: [[[f64; 2]; 2]; 2] = [[[-5.0, 300.0], [10.0, 320.0]], [[0.0, 310.0], [5.0, 305.0]]];
/// Two KUKA pose rows: X Y Z (mm), A B C (deg).
const POSES: [[f64; 6]; 2] = [[800.0, 50.0, 600.0, 10.0, 5.0, 175.0], [810.0, 40.0, 590.0, -20.0, 0.0, 178.0]];

/// KUKA X Y Z A B C (mm, deg) → transform, by the published rule R = Rz(A)·Ry(B)·Rx(C).
fn kuka(v: [f64; 6]) -> Iso3 {
    let [a, b, c] = [v[3], v[4], v[5]].map(f64::to_radians);
    Iso3::from_parts(Vector3::new(v[0], v[1], v[2]).into(), UnitQuat::from_euler_angles(c, b, a))
}

const FLANGE_FROM_TCP: [f64; 6] = [0.0, 0.0, 150.0, 0.0, 0.0, 0.0];
const FLANGE_FROM_SENSOR: [f64; 6] = [0.0, 20.0, 90.0, 0.0, 0.0, 5.0];
const SENSOR_FROM_BEAM: [f64; 6] = [3.0, 0.0, 1.0, 0.0, 12.0, 0.0];

fn write_inputs(dir: &Path, with_beam: bool) -> (String, String, String) {
    for (i, line) in LINES.iter().enumerate() {
        let values: Vec<String> = line.iter().flat_map(|[x, z]| [x.to_string(), "0".into(), z.to_string()]).collect();
        std::fs::write(dir.join(format!("line_{}.yml", i + 1)), format!("%YAML:1.0\n---\nscan_line: [ {} ]\n", values.join(", ")))
            .expect("write");
    }
    let rows: Vec<String> = POSES.iter().map(|p| p.map(|v| v.to_string()).join(" ")).collect();
    std::fs::write(dir.join("poses.txt"), rows.join("\n") + "\n").expect("write");
    let t = |v: [f64; 6]| format!("{{ kuka = [{}] }}", v.map(|x| x.to_string()).join(", "));
    let mut cell =
        format!("robot_convention = \"kuka\"\nflange_from_tcp = {}\nflange_from_sensor = {}\n", t(FLANGE_FROM_TCP), t(FLANGE_FROM_SENSOR));
    if with_beam {
        cell += &format!("sensor_from_beam = {}\n", t(SENSOR_FROM_BEAM));
    }
    let cell_path = dir.join(if with_beam { "beam.toml" } else { "plain.toml" });
    std::fs::write(&cell_path, cell).expect("write");
    (format!("{}/line_*.yml", dir.display()), s(&dir.join("poses.txt")).to_string(), s(&cell_path).to_string())
}

fn build(dir: &Path, with_beam: bool) -> Vec<[f64; 3]> {
    let (lines, poses, cell) = write_inputs(dir, with_beam);
    let out = dir.join(if with_beam { "beam.xyz" } else { "plain.xyz" });
    let (ok, _, stderr) =
        swath(&["build", "--lines", &lines, "--poses", &poses, "--pose-format", "kuka", "--cell", &cell, "--out", s(&out)]);
    assert!(ok, "{stderr}");
    std::fs::read_to_string(&out)
        .expect("read")
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l.split_whitespace().take(3).map_while(|t| t.parse().ok()).collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect()
}

/// world_from_beam = base_from_tcp · tcp_from_flange · flange_from_sensor (· sensor_from_beam).
fn expected(with_beam: bool) -> Vec<Point3> {
    let beam = if with_beam { kuka(SENSOR_FROM_BEAM) } else { Iso3::identity() };
    POSES
        .iter()
        .zip(&LINES)
        .flat_map(|(pose, line)| {
            let world_from_beam = kuka(*pose) * kuka(FLANGE_FROM_TCP).inverse() * kuka(FLANGE_FROM_SENSOR) * beam;
            line.iter().map(move |[x, z]| world_from_beam * Point3::new(*x, 0.0, *z))
        })
        .collect()
}

#[test]
fn a_beam_frame_in_the_cell_moves_the_built_scan_lines_as_the_chain_says() {
    let tmp = tempfile::tempdir().expect("tempdir");
    for with_beam in [false, true] {
        let got = build(tmp.path(), with_beam);
        let want = expected(with_beam);
        assert_eq!(got.len(), want.len(), "points written (beam frame: {with_beam})");
        for (g, w) in got.iter().zip(&want) {
            let err = (Vector3::new(g[0], g[1], g[2]) - w.coords).norm();
            assert!(err < 1e-3, "beam frame {with_beam}: {g:?} vs {w}");
        }
    }
    let (plain, beam) = (expected(false), expected(true));
    assert!(plain.iter().zip(&beam).all(|(a, b)| (a - b).norm() > 3.0), "the beam frame must move every point");
}
