//! The coverage model against independent maths: the point density of a sweep over a sheet
//! (at normal incidence 1 / (point pitch · profile pitch), tilted by α about the motion's
//! normal cos α times that), the stand-off window, the fan, the incidence limit and the camera.

use swath_cell::SensorModel;
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_mesh::{Raycaster, TriMesh};
use swath_plan::coverage::{ScanMove, Stage, Viewer};

/// A 400 × 400 mm sheet through the origin, normal `n` = Ry(α)·z.
fn sheet(alpha: f64) -> TriMesh {
    let r = UnitQuat::from_axis_angle(&Vector3::y_axis(), alpha);
    let corner = |x: f64, y: f64| {
        let p = r * Vector3::new(x, y, 0.0);
        [p.x as f32, p.y as f32, p.z as f32]
    };
    TriMesh {
        vertices: vec![corner(-200.0, -200.0), corner(200.0, -200.0), corner(200.0, 200.0), corner(-200.0, 200.0)],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        vertex_normals: None,
    }
}

/// A sweep looking straight down from `height` mm, line along base x, moving 100 mm along base
/// −y ... +y with `profiles` profiles (the TCP is the sensor).
fn down_sweep(height: f64, profiles: u64) -> ScanMove {
    let down = UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    ScanMove {
        target: 1,
        from_tcp: Iso3::from_parts(Vector3::new(0.0, -50.0, height).into(), down),
        to_tcp: Iso3::from_parts(Vector3::new(0.0, 50.0, height).into(), down),
        tcp_from_sensor: Iso3::identity(),
        profiles,
    }
}

#[test]
fn density_is_one_over_the_two_pitches_times_cos_alpha() {
    let sensor = SensorModel::default();
    let point_pitch = 210.0 / 3199.0; // mm at the reference distance
    let profile_pitch = 100.0 / 1000.0; // 1001 profiles over 100 mm
    for alpha_deg in [0.0f64, 30.0, 60.0] {
        let mesh = sheet(alpha_deg.to_radians());
        let raycaster = Raycaster::new(&mesh).expect("a sheet");
        let viewer = Viewer { sensor: &sensor, raycaster: &raycaster };
        let n = [alpha_deg.to_radians().sin(), 0.0, alpha_deg.to_radians().cos()];
        let v = viewer.judge(&down_sweep(380.0, 1001), &[0.0, 0.3, 0.0], &n);
        let expected = alpha_deg.to_radians().cos() / (point_pitch * profile_pitch);
        assert_eq!(v.stage, Stage::Seen, "α = {alpha_deg}°");
        assert!((v.density / expected - 1.0).abs() < 1e-9, "α = {alpha_deg}°: {} vs {expected}", v.density);
    }
}

#[test]
fn window_fan_incidence_and_camera_limit_what_is_seen() {
    let sensor = SensorModel::default();
    let flat = sheet(0.0);
    let raycaster = Raycaster::new(&flat).expect("a sheet");
    let viewer = Viewer { sensor: &sensor, raycaster: &raycaster };
    let up = [0.0, 0.0, 1.0];
    // 380 ± 60 mm: at 445 mm the sheet is beyond the window, at 435 within it.
    assert_eq!(viewer.judge(&down_sweep(445.0, 101), &[0.0, 0.0, 0.0], &up).stage, Stage::Window);
    assert_eq!(viewer.judge(&down_sweep(435.0, 101), &[0.0, 0.0, 0.0], &up).stage, Stage::Seen);
    // The fan: half the line (105 mm) at 380 mm.
    assert_eq!(viewer.judge(&down_sweep(380.0, 101), &[104.0, 0.0, 0.0], &up).stage, Stage::Seen);
    assert_eq!(viewer.judge(&down_sweep(380.0, 101), &[106.0, 0.0, 0.0], &up).stage, Stage::Window);
    // Not crossed: beyond the sweep's end.
    assert_eq!(viewer.judge(&down_sweep(380.0, 101), &[0.0, 60.0, 0.0], &up).stage, Stage::NotCrossed);
    // Incidence: a sheet tilted 81° is too steep, 79° is not.
    for (deg, stage) in [(81.0f64, Stage::Incidence), (79.0, Stage::Seen)] {
        let mesh = sheet(deg.to_radians());
        let rc = Raycaster::new(&mesh).expect("a sheet");
        let v = Viewer { sensor: &sensor, raycaster: &rc };
        let n = [deg.to_radians().sin(), 0.0, deg.to_radians().cos()];
        assert_eq!(v.judge(&down_sweep(380.0, 101), &[0.0, 0.0, 0.0], &n).stage, stage, "{deg}°");
    }
    // The camera sits at sensor −y, base (0, 177.2, 380) mm looking down: 25° from the vertical
    // seen from the sample, so a surface tilted more than 65° away from it faces away.
    let tilt = |deg: f64| {
        let r = UnitQuat::from_axis_angle(&Vector3::x_axis(), deg.to_radians());
        let n = r * Vector3::z();
        [n.x, n.y, n.z]
    };
    for (deg, stage) in [(70.0, Stage::Camera), (60.0, Stage::Seen), (-70.0, Stage::Seen)] {
        assert_eq!(viewer.judge(&down_sweep(380.0, 101), &[0.0, 0.0, 0.0], &tilt(deg)).stage, stage, "{deg}°");
    }
}
