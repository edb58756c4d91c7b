//! The TCP capture on the twin, and a session of it cut back into marker passes.
//!
//! [`record_tcp_marker_session`] touches the reflective marker of the built-in `tcp-marker`
//! from the six views of [`swath_twin::plans::marker_touch_tcp_path`], one short pass along the
//! sensor Y each; the session records the cell with a mount rotated by about a degree (the
//! nominal mount a TCP calibration starts from). [`marker_passes_of_session`] turns such a
//! session back into the passes `swath_calib::calibrate_tcp_from_marker` takes, and refuses a
//! session in which no pass crossed a bright marker.

use swath_acquire::session::{Session, SessionMeta};
use swath_calib::{FlangeTrajectory, MarkerPass};
use swath_cell::CellConfig;
use swath_geom::pose::Convention;
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_twin::plans::{marker_touch_tcp_path, MarkerTouches, MARKER_TOUCH_VIEWS};
use swath_twin::scanner::Surface;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

use crate::error::{Error, Result};
use crate::jobs::capture_setup::{capture_profiler, capture_robot, start_session};
use crate::jobs::session_sweeps::sweeps_of_session;
use crate::replay::append_recording;

/// Settings of a TCP capture by marker touches.
#[derive(Debug, Clone)]
pub struct TcpMarkerCapture {
    /// Samples per profile.
    pub samples: usize,
    /// Profile spacing along each pass, mm.
    pub spacing_mm: f64,
    /// Speed of every pass, mm/s.
    pub speed_mm_s: f64,
    /// Robot repeatability per pose sample, mm and degrees.
    pub robot_noise: (f64, f64),
    /// Range noise of the profiler, mm.
    pub sensor_noise_mm: f64,
    /// Rotation error of the nominal mount the session records, rx, ry, rz (degrees, flange
    /// frame); its translation stays the true one (the marker method does not use it).
    pub mount_rotation_error_deg: [f64; 3],
    /// How the touches are jogged (and the sweep seeds).
    pub touches: MarkerTouches,
    /// Seed of the profiler noise.
    pub seed: u64,
}

impl Default for TcpMarkerCapture {
    /// 800 samples every 0.1 mm at 10 mm/s, robot 0.02 mm / 0.001°, sensor 0.04 mm, a nominal
    /// mount rotated by (0.6, −0.8, 0.5)°, the default touches (the twin test's scenario).
    fn default() -> Self {
        Self {
            samples: 800,
            spacing_mm: 0.1,
            speed_mm_s: 10.0,
            robot_noise: (0.02, 0.001),
            sensor_noise_mm: 0.04,
            mount_rotation_error_deg: [0.6, -0.8, 0.5],
            touches: MarkerTouches::default(),
            seed: 1,
        }
    }
}

/// The nominal mount: the true rotation turned by `error_deg` (rx, ry, rz in the flange
/// frame, degrees), the true translation kept.
pub fn rotated_mount(true_flange_from_sensor: &Iso3, error_deg: &[f64; 3]) -> Iso3 {
    let delta = UnitQuat::from_scaled_axis(Vector3::from(*error_deg).map(f64::to_radians));
    Iso3::from_parts(true_flange_from_sensor.translation, delta * true_flange_from_sensor.rotation)
}

/// Simulates the six marker passes on the built-in `tcp-marker` with the cell's TRUE mount and
/// TCP (pass `i` starting at `10 (i + 1)` s, so each is a sweep of its own) and records them as
/// one session whose cell carries the nominal mount of `capture`, ground truth included. The
/// true TCP of the marker method is `flange_from_sensor · (0, 0, 380)` mm.
pub fn record_tcp_marker_session(cell: &CellConfig, capture: &TcpMarkerCapture) -> Result<Session> {
    if !(capture.speed_mm_s.is_finite() && capture.speed_mm_s > 0.0 && capture.spacing_mm.is_finite() && capture.spacing_mm > 0.0) {
        return Err(Error::BadJob(format!(
            "marker passes need a speed and a profile spacing > 0, got {} mm/s and {} mm",
            capture.speed_mm_s, capture.spacing_mm
        )));
    }
    let scene = builtin_scene("tcp-marker")?;
    let raycaster = scene.raycaster()?;
    let surface = Surface::new(&raycaster, scene.triangle_reflectance())?;
    let sensor = capture_profiler(capture.samples, capture.sensor_noise_mm, capture.seed);
    let robot = capture_robot(cell, 0, capture.robot_noise);
    let (mut session, mut truth) =
        start_session(cell, rotated_mount(&cell.flange_from_sensor, &capture.mount_rotation_error_deg), &scene.name)?;
    for i in 0..MARKER_TOUCH_VIEWS.len() {
        let config = SweepConfig {
            speed_mm_s: capture.speed_mm_s,
            profile_spacing_mm: capture.spacing_mm,
            flange_from_sensor: cell.flange_from_sensor,
            flange_from_tcp: cell.flange_from_tcp,
            robot,
            start_time_nanos: 10_000_000_000 * (i as i64 + 1),
            seed: capture.touches.seed_base + i as u64,
            ..SweepConfig::default()
        };
        let path = marker_touch_tcp_path(i, &capture.touches, &cell.flange_from_sensor, &cell.flange_from_tcp)?;
        append_recording(&mut session, &mut truth, simulate_sweep_on(&surface, &sensor, &path, &config)?);
    }
    session.truth = Some(truth);
    session.meta = SessionMeta {
        name: "TCP capture (reflective marker, six touches)".into(),
        created: String::new(),
        robot_convention: Some(Convention::Kuka),
        notes: "simulated by swath: the recorded cell has a nominal mount rotated by about a degree; \
                the true TCP is flange_from_sensor · (0, 0, 380) mm of the true mount"
            .into(),
    };
    Ok(session)
}

/// Fewest times its median intensity the brightest sample of a pass must be for the pass to
/// have crossed a reflective marker (the twin's disc is 19× as reflective as its plate).
pub const MIN_MARKER_CONTRAST: f64 = 3.0;

/// The marker passes of a session: its sweeps ([`sweeps_of_session`]), each profile with the
/// flange pose at its stamp shifted by the cell's clock offset `time_offset_ms` (ms), the
/// poses being `base_from_tcp` of `flange_from_tcp` (mm). The second value counts profiles
/// outside every sweep.
///
/// Errors: a sweep whose pose stream cannot be interpolated, a session without profiles or
/// intensities, or a pass whose brightest sample is not [`MIN_MARKER_CONTRAST`] times its
/// median (it never crossed a marker).
pub fn marker_passes_of_session(session: &Session, flange_from_tcp: &Iso3, time_offset_ms: f64) -> Result<(Vec<MarkerPass>, usize)> {
    let (sweeps, orphans) = sweeps_of_session(session, flange_from_tcp);
    let offset_nanos = time_offset_ms * 1e6;
    let mut passes = Vec::with_capacity(sweeps.len());
    for (i, sweep) in sweeps.iter().enumerate().filter(|(_, s)| !s.profiles.is_empty()) {
        let trajectory = FlangeTrajectory::new(&sweep.base_from_tcp, flange_from_tcp)
            .map_err(|e| Error::BadJob(format!("sweep {i} of the session: {e}")))?;
        let base_from_flange = sweep.profiles.iter().map(|p| trajectory.base_from_flange_at(p.stamp_nanos, offset_nanos)).collect();
        check_marker_contrast(i, &sweep.profiles)?;
        passes.push(MarkerPass { profiles: sweep.profiles.clone(), base_from_flange });
    }
    if passes.is_empty() {
        return Err(Error::BadJob("the session holds no profiles within its pose stream: no marker passes".into()));
    }
    Ok((passes, orphans))
}

/// Peak and median intensity of the valid samples of `profiles`, counts; `None` without any.
pub fn intensity_peak_and_median(profiles: &[swath_cloud::Profile]) -> Option<(f64, f64)> {
    let mut values: Vec<f64> = profiles
        .iter()
        .filter_map(|p| p.intensity.as_ref().map(|i| (p, i)))
        .flat_map(|(p, i)| (0..p.len().min(i.len())).filter(move |&k| p.is_valid(k)).map(move |k| f64::from(i[k])))
        .collect();
    if values.is_empty() {
        return None;
    }
    let middle = values.len() / 2;
    let (_, median, _) = values.select_nth_unstable_by(middle, f64::total_cmp);
    let median = *median;
    let peak = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some((peak, median))
}

/// Refuses sweep `index` when its brightest sample is not [`MIN_MARKER_CONTRAST`] × its median.
fn check_marker_contrast(index: usize, profiles: &[swath_cloud::Profile]) -> Result<()> {
    let Some((peak, median)) = intensity_peak_and_median(profiles) else {
        return Err(Error::BadJob(format!("sweep {index} has no valid samples with intensity: it cannot have crossed a marker")));
    };
    if peak < MIN_MARKER_CONTRAST * median.max(1.0) {
        return Err(Error::BadJob(format!(
            "sweep {index} never crossed a reflective marker: its brightest sample ({peak:.0} counts) is {:.1}× its median \
             ({median:.0} counts), a marker needs ≥ {MIN_MARKER_CONTRAST}×",
            peak / median.max(1.0)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn small_capture() -> TcpMarkerCapture {
        TcpMarkerCapture { samples: 200, spacing_mm: 0.4, ..TcpMarkerCapture::default() }
    }

    #[test]
    fn marker_session_cuts_into_six_passes_whose_flange_poses_carry_the_true_sensor_poses() {
        let cell = CellConfig::default();
        let session = record_tcp_marker_session(&cell, &small_capture()).unwrap();
        let (passes, orphans) = marker_passes_of_session(&session, &cell.flange_from_tcp, 0.0).unwrap();
        assert_eq!((passes.len(), orphans), (MARKER_TOUCH_VIEWS.len(), 0));
        let truth = session.truth.as_ref().unwrap();
        let poses: Vec<&Iso3> = passes.iter().flat_map(|p| &p.base_from_flange).collect();
        assert_eq!(poses.len(), truth.base_from_sensor.len());
        // Robot noise 0.02 mm / 0.001° per pose sample: the interpolated flange pose times the
        // true mount is the true sensor pose within a few hundredths of a mm.
        for (flange, sensor) in poses.iter().zip(&truth.base_from_sensor) {
            let error = (*flange * cell.flange_from_sensor).inverse() * sensor;
            assert!(error.translation.vector.norm() < 0.1, "{}", error.translation.vector);
        }
        // The recorded cell holds the nominal mount: rotated by |(0.6, −0.8, 0.5)°| = 1.118°.
        let recorded = CellConfig::from_toml_str(&session.cell_toml, "session").unwrap();
        let angle = recorded.flange_from_sensor.rotation.angle_to(&cell.flange_from_sensor.rotation).to_degrees();
        assert!((angle - (0.36f64 + 0.64 + 0.25).sqrt()).abs() < 1e-9, "{angle}°");
        assert_eq!(recorded.flange_from_sensor.translation, cell.flange_from_sensor.translation);
    }

    #[test]
    fn a_pass_without_a_bright_marker_is_refused() {
        let flat = swath_cloud::Profile {
            x_mm: vec![0.0, 1.0, 2.0],
            z_mm: vec![380.0; 3],
            intensity: Some(vec![300, 320, 500]),
            ..swath_cloud::Profile::default()
        };
        assert_eq!(intensity_peak_and_median(std::slice::from_ref(&flat)), Some((500.0, 320.0)));
        assert!(check_marker_contrast(0, std::slice::from_ref(&flat)).is_err());
        let marked = swath_cloud::Profile { intensity: Some(vec![30, 40, 900]), ..flat };
        assert!(check_marker_contrast(0, &[marked]).is_ok());
    }
}
