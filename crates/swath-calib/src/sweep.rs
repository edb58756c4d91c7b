//! The inputs of the consistency calibrations: sweeps of a static scene with the robot's pose
//! stream, and that stream as a flange trajectory with its rate of change (equation (2) of
//! [`crate::consistency`]).

use nalgebra::Matrix3;
use swath_cloud::Profile;
use swath_geom::{Iso3, PoseBuffer, PoseBufferConfig, Segment, Vector3};

use crate::error::{Error, Result};

/// One sweep of a static scene: the profiles (stamped on the profiler clock), the robot's pose
/// stream and the TCP that stream reports.
#[derive(Debug, Clone, Default)]
pub struct SweepData {
    /// Profiles in exposure order, samples in the sensor X–Z plane (mm); NaN samples are skipped.
    pub profiles: Vec<Profile>,
    /// The robot's pose stream: `(stamp_robot_nanos, base_from_tcp)`, stamps strictly increasing, mm.
    pub base_from_tcp: Vec<(i64, Iso3)>,
    /// The TCP the stream reports, in the flange frame (mm): `base_from_flange = base_from_tcp · tcp_from_flange`.
    pub flange_from_tcp: Iso3,
}

/// The flange pose at an instant, with its rate of change (equation (2) of [`crate::consistency`]).
#[derive(Debug, Clone, Copy)]
pub struct FlangeMotion {
    /// Rotation of `base_from_flange`.
    pub rotation: Matrix3<f64>,
    /// Translation of `base_from_flange`, mm.
    pub translation: Vector3,
    /// `∂T/∂δ`, mm per ms.
    pub velocity_mm_per_ms: Vector3,
    /// Angular velocity ω in the base frame, rad per ms (`∂R/∂δ = [ω]× R`).
    pub angular_rad_per_ms: Vector3,
}

/// A robot pose stream converted to `base_from_flange`, held in swath-geom's [`PoseBuffer`] and
/// interpolated by it (linear + SLERP), extrapolating without limit from the end segments.
#[derive(Debug, Clone)]
pub struct FlangeTrajectory {
    base_from_flange: PoseBuffer,
    /// The first segment: what a query falls back to should the buffer refuse one, which
    /// [`FlangeTrajectory::new`] rules out (two or more poses, no gap or extrapolation limit).
    first: Segment,
}

impl FlangeTrajectory {
    /// The stream `(stamp_robot_nanos, base_from_tcp)` mapped to `base_from_flange`.
    ///
    /// Errors: fewer than 2 samples, stamps not strictly increasing, non-finite poses.
    pub fn new(base_from_tcp: &[(i64, Iso3)], flange_from_tcp: &Iso3) -> Result<Self> {
        if base_from_tcp.len() < 2 {
            return Err(Error::TooFewPoses { method: "pose-stream interpolation", needed: 2, got: base_from_tcp.len() });
        }
        let config = PoseBufferConfig { max_gap_nanos: i64::MAX, max_extrapolation_nanos: i64::MAX, capacity: base_from_tcp.len() };
        let mut base_from_flange = PoseBuffer::new(config);
        for (index, (stamp, pose)) in base_from_tcp.iter().enumerate() {
            if base_from_flange.last_stamp().is_some_and(|last| *stamp <= last) {
                return Err(Error::BadOption {
                    name: "pose stream stamp (ns)",
                    value: *stamp as f64,
                    expected: "strictly increasing stamps",
                });
            }
            if !swath_geom::pose_is_finite(pose) {
                return Err(Error::NonFinitePose { index });
            }
            base_from_flange.insert(*stamp, swath_cell::base_from_flange(pose, flange_from_tcp));
        }
        let first = base_from_flange.segment(base_from_tcp[0].0).map_err(|_| Error::TooFewPoses {
            method: "pose-stream interpolation",
            needed: 2,
            got: base_from_flange.len(),
        })?;
        Ok(Self { base_from_flange, first })
    }

    /// First and last stamp of the stream, ns (robot clock).
    pub fn span_nanos(&self) -> (i64, i64) {
        let first = self.base_from_flange.first_stamp().unwrap_or(self.first.start.0);
        let last = self.base_from_flange.last_stamp().unwrap_or(self.first.end.0);
        (first, last)
    }

    /// True when `stamp_nanos + offset_nanos` lies within the stream.
    pub fn covers(&self, stamp_nanos: i64, offset_nanos: f64) -> bool {
        let (first, last) = self.span_nanos();
        let at = stamp_nanos as f64 + offset_nanos;
        at >= first as f64 && at <= last as f64
    }

    /// The buffer's segment for `stamp_nanos + offset_nanos`, and the fraction along it with the
    /// sub-nanosecond part of the offset kept (the clock-offset fit moves δ continuously).
    fn segment(&self, stamp_nanos: i64, offset_nanos: f64) -> (Segment, f64) {
        let whole = offset_nanos.floor();
        let target = stamp_nanos.saturating_add(whole as i64);
        let segment = self.base_from_flange.segment(target).unwrap_or(self.first);
        let (s0, s1) = (segment.start.0, segment.end.0);
        (segment, ((target - s0) as f64 + (offset_nanos - whole)) / (s1 - s0) as f64)
    }

    /// `base_from_flange` at robot-clock time `stamp_nanos + offset_nanos` (mm).
    pub fn base_from_flange_at(&self, stamp_nanos: i64, offset_nanos: f64) -> Iso3 {
        let (segment, f) = self.segment(stamp_nanos, offset_nanos);
        swath_geom::interpolate::interpolate(&segment.start.1, &segment.end.1, f)
    }

    /// Pose and rate of change at `stamp_nanos + offset_nanos` (equation (2) of [`crate::consistency`]).
    pub fn motion_at(&self, stamp_nanos: i64, offset_nanos: f64) -> FlangeMotion {
        let (segment, f) = self.segment(stamp_nanos, offset_nanos);
        let (a, b) = (&segment.start.1, &segment.end.1);
        let pose = swath_geom::interpolate::interpolate(a, b, f);
        let dt_ms = (segment.end.0 - segment.start.0) as f64 * 1e-6;
        let mut relative = a.rotation.inverse() * b.rotation;
        if relative.quaternion().w < 0.0 {
            relative = nalgebra::UnitQuaternion::new_unchecked(-relative.into_inner());
        }
        FlangeMotion {
            rotation: *pose.rotation.to_rotation_matrix().matrix(),
            translation: pose.translation.vector,
            velocity_mm_per_ms: (b.translation.vector - a.translation.vector) / dt_ms,
            angular_rad_per_ms: a.rotation * relative.scaled_axis() / dt_ms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motion_of_a_constant_screw_matches_finite_differences() {
        // A stream turning 0.2 rad/s about z while moving 100 mm/s along x, sampled at 100 Hz.
        let stream: Vec<(i64, Iso3)> = (0..20)
            .map(|k| {
                let t_s = k as f64 * 0.01;
                (k * 10_000_000, Iso3::new(Vector3::new(100.0 * t_s, 5.0, 300.0), Vector3::new(0.0, 0.0, 0.2 * t_s)))
            })
            .collect();
        let traj = FlangeTrajectory::new(&stream, &Iso3::identity()).unwrap();
        let m = traj.motion_at(55_000_000, 250_000.0);
        assert!((m.velocity_mm_per_ms - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-9);
        assert!((m.angular_rad_per_ms - Vector3::new(0.0, 0.0, 2e-4)).norm() < 1e-12);
        // Pose at 55.25 ms: x = 5.525 mm, angle 0.01105 rad.
        assert!((m.translation.x - 5.525).abs() < 1e-9);
        let pose = traj.base_from_flange_at(55_000_000, 250_000.0);
        assert!((pose.rotation.angle() - 0.01105).abs() < 1e-12);
    }

    #[test]
    fn unsorted_or_short_streams_are_rejected() {
        let p = Iso3::identity();
        assert!(FlangeTrajectory::new(&[(0, p)], &p).is_err());
        assert!(FlangeTrajectory::new(&[(5, p), (5, p)], &p).is_err());
        assert!(FlangeTrajectory::new(&[(0, p), (10, p)], &p).is_ok());
    }
}
