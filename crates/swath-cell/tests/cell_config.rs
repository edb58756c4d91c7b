//! Cell configuration: TOML forms, defaults, round trips and rejected input.

use approx::assert_relative_eq;
use swath_cell::{Calibration, CalibrationSigma, CellConfig, Error, ResidualStats};
use swath_geom::Iso3;

fn assert_iso_close(a: &Iso3, b: &Iso3, what: &str) {
    let d = a.to_homogeneous() - b.to_homogeneous();
    assert!(d.abs().max() < 1e-9, "{what}: {a} vs {b}");
}

fn assert_cells_close(a: &CellConfig, b: &CellConfig) {
    assert_eq!(a.name, b.name);
    assert_eq!(a.robot_convention, b.robot_convention);
    assert_eq!(a.sensor_model, b.sensor_model);
    assert_eq!(a.pose_rate_hz, b.pose_rate_hz);
    assert_eq!(a.time_offset_ms, b.time_offset_ms);
    assert_iso_close(&a.world_from_base, &b.world_from_base, "world_from_base");
    assert_iso_close(&a.base_from_robot, &b.base_from_robot, "base_from_robot");
    assert_iso_close(&a.flange_from_tcp, &b.flange_from_tcp, "flange_from_tcp");
    assert_iso_close(&a.flange_from_sensor, &b.flange_from_sensor, "flange_from_sensor");
    assert_iso_close(&a.home_base_from_tcp, &b.home_base_from_tcp, "home");
    assert_eq!(a.parts.len(), b.parts.len());
    for (p, q) in a.parts.iter().zip(&b.parts) {
        assert_eq!(p.name, q.name);
        assert_iso_close(&p.base_from_part, &q.base_from_part, &p.name);
    }
}

#[test]
fn default_cell_survives_a_toml_round_trip() {
    let d = CellConfig::default();
    let text = d.to_toml_string().unwrap();
    let back = CellConfig::from_toml_str(&text, "round-trip").unwrap();
    assert_cells_close(&d, &back);
}

#[test]
fn empty_file_is_the_default_cell() {
    let c = CellConfig::from_toml_str("", "empty").unwrap();
    assert_cells_close(&c, &CellConfig::default());
}

#[test]
fn default_sensor_sits_100_mm_along_flange_z_and_looks_along_it() {
    let c = CellConfig::default();
    // Home: TCP at (1000, 0, 600) mm rotated 180° about base X, so flange Z points down (−Z).
    let base_from_sensor = c.base_from_sensor(&c.home_base_from_tcp);
    let origin = base_from_sensor.translation.vector;
    assert_relative_eq!(origin.x, 1000.0, epsilon = 1e-9); // mm
    assert_relative_eq!(origin.y, 0.0, epsilon = 1e-9); // mm
    assert_relative_eq!(origin.z, 500.0, epsilon = 1e-9); // mm
    let look = base_from_sensor.rotation * nalgebra::Vector3::z();
    assert_relative_eq!(look.z, -1.0, epsilon = 1e-12);
}

#[test]
fn the_three_transform_forms_agree_with_a_hand_written_matrix() {
    // 90° about Z then translation (10, 20, 30) mm: x→y, y→−x.
    let text = r#"
        world_from_base = { xyz_mm = [10, 20, 30], rpy_deg = [0, 0, 90] }
        flange_from_tcp = { kuka = [10, 20, 30, 90, 0, 0] }
        flange_from_sensor = { matrix = [[0, -1, 0, 10], [1, 0, 0, 20], [0, 0, 1, 30], [0, 0, 0, 1]] }
    "#;
    let c = CellConfig::from_toml_str(text, "forms").unwrap();
    let p = c.flange_from_sensor * nalgebra::Point3::new(1.0, 0.0, 0.0);
    assert_relative_eq!(p.coords, nalgebra::Vector3::new(10.0, 21.0, 30.0), epsilon = 1e-12);
    assert_iso_close(&c.world_from_base, &c.flange_from_sensor, "rpy vs matrix");
    assert_iso_close(&c.flange_from_tcp, &c.flange_from_sensor, "kuka vs matrix");
}

#[test]
fn kuka_abc_is_rz_ry_rx_in_degrees() {
    // A = 0, B = 90, C = 0: Ry(90°) maps x → −z.
    let c = CellConfig::from_toml_str("flange_from_tcp = { kuka = [0, 0, 0, 0, 90, 0] }", "k").unwrap();
    let v = c.flange_from_tcp.rotation * nalgebra::Vector3::x();
    assert_relative_eq!(v, nalgebra::Vector3::new(0.0, 0.0, -1.0), epsilon = 1e-12);
}

#[test]
fn unknown_keys_are_rejected_with_their_name() {
    let err = CellConfig::from_toml_str("pose_rate = 250.0", "typo.toml").unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, Error::Parse { .. }));
    assert!(msg.contains("pose_rate") && msg.contains("typo.toml"), "{msg}");
    let err = CellConfig::from_toml_str("world_from_base = { xyz = [0, 0, 0] }", "t").unwrap_err();
    assert!(err.to_string().contains("xyz"), "{err}");
}

#[test]
fn non_rigid_matrices_and_double_forms_are_rejected() {
    let scaled = "flange_from_sensor = { matrix = [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] }";
    let err = CellConfig::from_toml_str(scaled, "s").unwrap_err();
    assert!(matches!(&err, Error::BadTransform { key, .. } if key == "flange_from_sensor"), "{err}");
    let mirror = "flange_from_sensor = { matrix = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] }";
    assert!(CellConfig::from_toml_str(mirror, "m").unwrap_err().to_string().contains("reflection"));
    let both = "flange_from_sensor = { xyz_mm = [0, 0, 0], kuka = [0, 0, 0, 0, 0, 0] }";
    assert!(matches!(CellConfig::from_toml_str(both, "b"), Err(Error::BadTransform { .. })));
}

#[test]
fn bad_scalars_are_rejected() {
    assert!(CellConfig::from_toml_str("robot_convention = \"kawasaki\"", "c").unwrap_err().to_string().contains("kawasaki"));
    assert!(matches!(CellConfig::from_toml_str("pose_rate_hz = -5.0", "r"), Err(Error::BadValue { .. })));
    assert!(matches!(CellConfig::from_toml_str("pose_rate_hz = nan", "r"), Err(Error::BadValue { .. })));
}

#[test]
fn parts_are_read_in_order() {
    let text = r#"
        [[parts]]
        name = "node"
        base_from_part = { xyz_mm = [1200, -50, 10] }
        [[parts]]
        name = "plate"
        base_from_part = { kuka = [900, 300, 0, 45, 0, 0] }
    "#;
    let c = CellConfig::from_toml_str(text, "parts").unwrap();
    assert_eq!(c.parts.len(), 2);
    assert_eq!(c.part("node").unwrap().base_from_part.translation.vector, nalgebra::Vector3::new(1200.0, -50.0, 10.0));
    assert_relative_eq!(c.part("plate").unwrap().base_from_part.rotation.angle(), std::f64::consts::FRAC_PI_4, epsilon = 1e-12);
}

fn sample_calibration() -> Calibration {
    Calibration {
        flange_from_sensor: Iso3::new(nalgebra::Vector3::new(1.5, -2.0, 101.25), nalgebra::Vector3::new(0.01, -0.02, 0.005)),
        time_offset_ms: 12.5,
        sigma: CalibrationSigma { translation_mm: [0.01, 0.02, 0.03], rotation_deg: [0.001, 0.002, 0.003], time_offset_ms: 0.1 },
        source: vec!["sphere-sweeps.mcap".into()],
        residuals: ResidualStats { rms_mm: 0.012, max_mm: 0.05, count: 12000 },
        created: "2026-12-12T11:00:00Z".into(),
    }
}

#[test]
fn calibration_file_round_trips_and_applies_to_the_cell() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("calib.toml");
    let cal = sample_calibration();
    cal.save(&path).unwrap();
    let back = Calibration::load(&path).unwrap();
    assert_iso_close(&back.flange_from_sensor, &cal.flange_from_sensor, "flange_from_sensor");
    assert_eq!((back.time_offset_ms, back.sigma, back.residuals), (cal.time_offset_ms, cal.sigma, cal.residuals));
    assert_eq!((&back.source, &back.created), (&cal.source, &cal.created));
    let cell = CellConfig::default().with_calibration(&back);
    assert_iso_close(&cell.flange_from_sensor, &cal.flange_from_sensor, "applied");
    assert_eq!(cell.time_offset_nanos(), 12_500_000);
}

#[test]
fn calibration_with_bad_date_or_negative_sigma_is_rejected() {
    let mut cal = sample_calibration();
    cal.created = "12/12/2026".into();
    let text = cal.to_toml_string().unwrap();
    assert!(Calibration::from_toml_str(&text, "c").unwrap_err().to_string().contains("RFC 3339"));
    let mut cal = sample_calibration();
    cal.sigma.time_offset_ms = -1.0;
    let text = cal.to_toml_string().unwrap();
    assert!(matches!(Calibration::from_toml_str(&text, "c"), Err(Error::BadValue { .. })));
    assert!(matches!(Calibration::load(std::path::Path::new("/nonexistent/c.toml")), Err(Error::Io { .. })));
}

/// The ```toml blocks of docs/cell.md, in order.
fn doc_toml_blocks() -> Vec<String> {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/cell.md")).expect("docs/cell.md is readable");
    doc.split("```toml\n").skip(1).map(|b| b.split("```").next().unwrap_or_default().to_string()).collect()
}

#[test]
fn examples_in_docs_parse() {
    let (collision, blocks): (Vec<String>, Vec<String>) =
        doc_toml_blocks().into_iter().filter(|b| !b.starts_with("[sensor]")).partition(|b| b.starts_with("# Carried boxes"));
    assert_eq!(blocks.len(), 3, "example cell, default cell, calibration");
    let bodies = CellConfig::from_toml_str(&collision[0], "docs collision").unwrap().collision;
    assert_eq!((bodies.carried.len(), bodies.obstacles.len()), (2, 2));
    assert_eq!(bodies.carried, CellConfig::default().collision.carried, "the documented bodies are the defaults");
    let example = CellConfig::from_toml_str(&blocks[0], "docs example").unwrap();
    assert_eq!(example.parts.len(), 2);
    assert_eq!(example.time_offset_nanos(), 4_500_000);
    let documented_default = CellConfig::from_toml_str(&blocks[1], "docs default").unwrap();
    assert_cells_close(&documented_default, &CellConfig::default());
    let cal = Calibration::from_toml_str(&blocks[2], "docs calibration").unwrap();
    assert_eq!(cal.residuals.count, 12000);
}

#[test]
fn the_arm_root_is_600_mm_behind_the_base_by_default_and_may_be_given() {
    assert_iso_close(&CellConfig::default().base_from_robot, &Iso3::translation(-600.0, 0.0, 0.0), "default");
    let c = CellConfig::from_toml_str("base_from_robot = { kuka = [-900, 250, 0, 90, 0, 0] }", "robot.toml").unwrap();
    let p = c.base_from_robot.translation.vector;
    assert!((p.x + 900.0).abs() < 1e-9 && (p.y - 250.0).abs() < 1e-9 && p.z.abs() < 1e-9, "{p}");
    let err = CellConfig::from_toml_str("base_from_robot = { xyz = [0, 0, 0] }", "typo.toml").unwrap_err().to_string();
    assert!(err.contains("base_from_robot"), "{err}");
}

#[test]
fn the_sensor_example_in_docs_parses_its_fan_angle_into_a_line() {
    let block = doc_toml_blocks().into_iter().find(|b| b.starts_with("[sensor]")).expect("docs/cell.md has a [sensor] example");
    let cell = CellConfig::from_toml_str(&block, "docs sensor").unwrap();
    // 30.9° at 380 mm: 2 · 380 · tan 15.45° = 210.0 mm.
    assert!((cell.sensor.line_width_mm - 2.0 * 380.0 * 15.45f64.to_radians().tan()).abs() < 1e-9);
    assert!((cell.sensor.line_width_mm - 210.0).abs() < 0.1, "{}", cell.sensor.line_width_mm);
    assert_eq!(cell.sensor.min_density_per_mm2, 4.0);
    let both = "[sensor]\nline_width_mm = 210\nfan_angle_deg = 30\n";
    assert!(CellConfig::from_toml_str(both, "both").unwrap_err().to_string().contains("not both"));
    let steep = "[sensor]\nmax_incidence_deg = 95\n";
    assert!(CellConfig::from_toml_str(steep, "steep").unwrap_err().to_string().contains("sensor.max_incidence_deg"));
    let typo = "[sensor]\nrefrence_mm = 380\n";
    assert!(CellConfig::from_toml_str(typo, "typo").is_err());
    let round = CellConfig::from_toml_str(&cell.to_toml_string().unwrap(), "round trip").unwrap();
    assert_eq!(round.sensor, cell.sensor);
}
