//! The robot controller's pose stream: what a scanning application receives from the robot.
//!
//! [`RobotStreamModel::stream`] samples a trajectory (`base_from_tcp` as a function of TRUE
//! time, ns) at `rate_hz` and stamps every sample on the robot's clock as received.
//!
//! **Sign convention.** The sample that describes the robot at true time τ is stamped
//! `τ + latency_nanos + clock_offset_nanos (+ jitter)`. With the time offset
//! `δ = latency + clock_offset` ([`RobotStreamModel::offset_nanos`]) a profile exposed at true
//! time `t` must therefore look up the pose stream at stamp `t + δ`: positive δ means the pose
//! stamps lag the motion.
//!
//! Jitter is Gaussian (σ = `jitter_nanos`) and never reorders samples: a stamp is forced to
//! be at least 1 ns after the previous one. Dropped samples are simply missing. Pose noise
//! (robot repeatability) perturbs the REPORTED pose only: translation by N(0, σ_mm) per axis,
//! rotation by a rotation vector with N(0, σ_deg) per axis.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use swath_geom::{Iso3, UnitQuat, Vector3};

use crate::error::{Error, Result};

/// Timing and accuracy of a robot controller's pose stream.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotStreamModel {
    /// Samples per second, Hz (default 50).
    pub rate_hz: f64,
    /// Transport latency added to every stamp, ns (default 0).
    pub latency_nanos: i64,
    /// Standard deviation of the Gaussian stamp jitter, ns (default 0).
    pub jitter_nanos: f64,
    /// Offset of the robot clock from true time, ns (default 0).
    pub clock_offset_nanos: i64,
    /// Probability that a sample is lost, 0…1 (default 0).
    pub drop_probability: f64,
    /// Repeatability: σ of the reported position per axis, mm (default 0).
    pub pose_noise_mm: f64,
    /// Repeatability: σ of the reported orientation per axis, degrees (default 0).
    pub pose_noise_deg: f64,
}

impl Default for RobotStreamModel {
    fn default() -> Self {
        Self {
            rate_hz: 50.0,
            latency_nanos: 0,
            jitter_nanos: 0.0,
            clock_offset_nanos: 0,
            drop_probability: 0.0,
            pose_noise_mm: 0.0,
            pose_noise_deg: 0.0,
        }
    }
}

/// One pose as received from the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseSample {
    /// Stamp on the robot clock as received, ns (see the module's sign convention).
    pub stamp_nanos: i64,
    /// Reported `base_from_tcp`, mm.
    pub base_from_tcp: Iso3,
    /// The same pose in KUKA convention: X, Y, Z in mm and A, B, C in degrees with
    /// `R = Rz(A)·Ry(B)·Rx(C)`.
    pub kuka_xyzabc: [f64; 6],
}

/// KUKA `X Y Z A B C` (mm, degrees; `R = Rz(A)·Ry(B)·Rx(C)`) of a pose, canonical form of
/// [`swath_geom::pose::kuka_from_iso`].
pub fn kuka_xyzabc(pose: &Iso3) -> [f64; 6] {
    swath_geom::pose::kuka_from_iso(pose)
}

fn check(what: &str, value: f64, ok: bool, why: &str) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(Error::BadParameter { what: what.into(), value, why: why.into() })
    }
}

impl RobotStreamModel {
    /// `δ = latency + clock_offset`, ns: a profile exposed at true time `t` needs the pose
    /// stamped `t + δ`.
    pub fn offset_nanos(&self) -> i64 {
        self.latency_nanos + self.clock_offset_nanos
    }

    /// Sample period, ns.
    pub fn period_nanos(&self) -> f64 {
        1e9 / self.rate_hz
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        let r = self.rate_hz;
        check("robot pose rate (Hz)", r, r.is_finite() && r > 0.0 && r <= 1e6, "must be in (0, 1e6]")?;
        let j = self.jitter_nanos;
        check("robot stamp jitter σ (ns)", j, j.is_finite() && j >= 0.0, "must be finite and ≥ 0")?;
        let p = self.drop_probability;
        check("robot pose drop probability", p, (0.0..=1.0).contains(&p), "must be within [0, 1]")?;
        let n = self.pose_noise_mm;
        check("robot pose noise σ (mm)", n, n.is_finite() && n >= 0.0, "must be finite and ≥ 0")?;
        let d = self.pose_noise_deg;
        check("robot pose noise σ (deg)", d, d.is_finite() && d >= 0.0, "must be finite and ≥ 0")
    }

    /// Samples `base_from_tcp_at(τ)` at true times `τ_k = true_start_nanos + round(k · 1e9 /
    /// rate_hz)` for every `τ_k ≤ true_end_nanos` (ns), stamping each as described in the module
    /// docs. All randomness comes from `seed`.
    pub fn stream(
        &self,
        base_from_tcp_at: impl Fn(i64) -> Iso3,
        true_start_nanos: i64,
        true_end_nanos: i64,
        seed: u64,
    ) -> Result<Vec<PoseSample>> {
        self.validate()?;
        if true_end_nanos < true_start_nanos {
            return Err(Error::BadParameter {
                what: "pose stream end − start (ns)".into(),
                value: (true_end_nanos - true_start_nanos) as f64,
                why: "the stream must not end before it starts".into(),
            });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let period = self.period_nanos();
        let count = ((true_end_nanos - true_start_nanos) as f64 / period + 1e-9).floor() as i64 + 1;
        let mut samples = Vec::with_capacity(count.max(0) as usize);
        let mut last_stamp = i64::MIN;
        for k in 0..count {
            let tau = true_start_nanos + (k as f64 * period).round() as i64;
            let jitter = (self.jitter_nanos * rng.sample::<f64, _>(StandardNormal)).round() as i64;
            let stamp_nanos = (tau + self.offset_nanos() + jitter).max(last_stamp.saturating_add(1));
            last_stamp = stamp_nanos;
            let base_from_tcp = self.perturb(&base_from_tcp_at(tau), &mut rng);
            if rng.random::<f64>() < self.drop_probability {
                continue;
            }
            samples.push(PoseSample { stamp_nanos, base_from_tcp, kuka_xyzabc: kuka_xyzabc(&base_from_tcp) });
        }
        Ok(samples)
    }

    fn perturb(&self, pose: &Iso3, rng: &mut ChaCha8Rng) -> Iso3 {
        if self.pose_noise_mm == 0.0 && self.pose_noise_deg == 0.0 {
            return *pose;
        }
        let mut gauss3 = |sigma: f64| Vector3::from_fn(|_, _| sigma * rng.sample::<f64, _>(StandardNormal));
        let dt = gauss3(self.pose_noise_mm);
        let dr = gauss3(self.pose_noise_deg.to_radians());
        let rotation = UnitQuat::from_scaled_axis(dr) * pose.rotation;
        Iso3::from_parts((pose.translation.vector + dt).into(), rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn kuka_angles_rebuild_the_rotation() {
        let (a, b, c) = (30f64.to_radians(), (-20f64).to_radians(), 75f64.to_radians());
        let r = UnitQuat::from_axis_angle(&Vector3::z_axis(), a)
            * UnitQuat::from_axis_angle(&Vector3::y_axis(), b)
            * UnitQuat::from_axis_angle(&Vector3::x_axis(), c);
        let k = kuka_xyzabc(&Iso3::from_parts(Vector3::new(1.0, 2.0, 3.0).into(), r));
        assert_relative_eq!(k[3], 30.0, epsilon = 1e-9); // deg
        assert_relative_eq!(k[4], -20.0, epsilon = 1e-9); // deg
        assert_relative_eq!(k[5], 75.0, epsilon = 1e-9); // deg
        assert_eq!([k[0], k[1], k[2]], [1.0, 2.0, 3.0]);
    }

    #[test]
    fn bad_rate_is_an_error() {
        let m = RobotStreamModel { rate_hz: 0.0, ..Default::default() };
        assert!(m.stream(|_| Iso3::identity(), 0, 1, 0).is_err());
    }
}
