//! The unknown mount `flange_from_sensor` as 6 step parameters, and the posed input points.
//!
//! Parametrisation (a small-angle update around the current estimate, re-linearised every
//! iteration): `δ = (δt, δφ)` moves the mount to
//! `t ← t + δt`, `R ← Exp(δφ)·R`, where `t` is the sensor origin in the flange frame (mm) and
//! `δφ` is a rotation vector (rad) about flange-frame axes through the SENSOR ORIGIN (the
//! rotation does not move the origin). So at the solution the six parameters read directly as
//! `tx, ty, tz` (mm, flange frame) and `rx, ry, rz` (rad, about flange axes) — the units of
//! the reported uncertainty.
//!
//! For a sample `s = (x, 0, z)` in the sensor frame, with `q = R·s` and the pose
//! `base_from_flange = (R_B, t_B)`, the point in base is `p = R_B (q + t) + t_B`, and for a
//! residual with gradient `g = ∂r/∂p`: `∂r/∂δt = R_Bᵀ g`, `∂r/∂δφ = q × (R_Bᵀ g)`.

use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion};
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};

/// Names of the six mount parameters in step order.
pub const MOUNT_PARAMETER_NAMES: [&str; 6] = ["tx", "ty", "tz", "rx", "ry", "rz"];

/// The mount moved by the first six values of `delta` (see the module doc).
pub fn retract_mount(flange_from_sensor: &Iso3, delta: &[f64]) -> Iso3 {
    let t = flange_from_sensor.translation.vector + Vector3::new(delta[0], delta[1], delta[2]);
    let turn = UnitQuaternion::from_scaled_axis(Vector3::new(delta[3], delta[4], delta[5]));
    Iso3::from_parts(Translation3::from(t), turn * flange_from_sensor.rotation)
}

/// Difference of two mounts in the step parameters: `(t_a − t_b, log(R_a·R_bᵀ))`, mm and rad.
pub fn mount_difference(a: &Iso3, b: &Iso3) -> [f64; 6] {
    let dt = a.translation.vector - b.translation.vector;
    let dr = (a.rotation * b.rotation.inverse()).scaled_axis();
    [dt.x, dt.y, dt.z, dr.x, dr.y, dr.z]
}

/// A robot pose as the pieces the residual loops use.
#[derive(Debug, Clone, Copy)]
pub struct PoseParts {
    /// Rotation of base_from_flange.
    pub rotation: Matrix3<f64>,
    /// Translation of base_from_flange, mm.
    pub translation: Vector3,
}

impl PoseParts {
    /// Splits `base_from_flange`.
    pub fn new(base_from_flange: &Iso3) -> Self {
        Self { rotation: *base_from_flange.rotation.to_rotation_matrix().matrix(), translation: base_from_flange.translation.vector }
    }
}

/// The valid samples of all profiles, in profile order, with the pose each belongs to.
#[derive(Debug, Clone, Default)]
pub struct PosedPoints {
    /// Samples (x, z) in the sensor frame, mm.
    pub samples: Vec<[f64; 2]>,
    /// Index (into the poses) of each sample's profile.
    pub pose_of: Vec<usize>,
    /// `ranges[i]` are the sample indices of profile `i`.
    pub ranges: Vec<std::ops::Range<usize>>,
    /// The poses, split.
    pub poses: Vec<PoseParts>,
}

impl PosedPoints {
    /// Number of poses.
    pub fn pose_count(&self) -> usize {
        self.poses.len()
    }

    /// The same data without pose `left_out`.
    pub fn without_pose(&self, left_out: usize) -> Self {
        let mut out = Self::default();
        for (i, range) in self.ranges.iter().enumerate().filter(|(i, _)| *i != left_out) {
            let start = out.samples.len();
            out.samples.extend_from_slice(&self.samples[range.clone()]);
            out.pose_of.extend(std::iter::repeat_n(out.poses.len(), range.len()));
            out.ranges.push(start..out.samples.len());
            out.poses.push(self.poses[i]);
        }
        out
    }

    /// Point `k` mapped into base through `flange_from_sensor` (mm).
    pub fn point_in_base(&self, k: usize, rotation: &Matrix3<f64>, translation: &Vector3) -> Vector3 {
        let [x, z] = self.samples[k];
        let pose = &self.poses[self.pose_of[k]];
        pose.rotation * (rotation * Vector3::new(x, 0.0, z) + translation) + pose.translation
    }
}

/// Checks the inputs every calibration shares and collects the valid samples.
///
/// Errors: fewer than `min_poses` poses, unequal counts, a non-finite pose, a profile with
/// fewer than `min_samples` valid samples (names the index).
pub fn collect_points(
    method: &'static str,
    profiles: &[Profile],
    base_from_flange: &[Iso3],
    min_poses: usize,
    min_samples: usize,
) -> Result<PosedPoints> {
    if profiles.len() != base_from_flange.len() {
        return Err(Error::CountMismatch { profiles: profiles.len(), poses: base_from_flange.len() });
    }
    if profiles.len() < min_poses {
        return Err(Error::TooFewPoses { method, needed: min_poses, got: profiles.len() });
    }
    let mut out = PosedPoints::default();
    for (index, (profile, pose)) in profiles.iter().zip(base_from_flange).enumerate() {
        if !swath_geom::pose_is_finite(pose) {
            return Err(Error::NonFinitePose { index });
        }
        let start = out.samples.len();
        let count = profile.x_mm.len().min(profile.z_mm.len());
        let valid = (0..count).filter(|&k| profile.x_mm[k].is_finite() && profile.z_mm[k].is_finite());
        out.samples.extend(valid.map(|k| [f64::from(profile.x_mm[k]), f64::from(profile.z_mm[k])]));
        let got = out.samples.len() - start;
        if got < min_samples {
            return Err(Error::TooFewSamples { index, valid: got, needed: min_samples });
        }
        out.pose_of.extend(std::iter::repeat_n(index, got));
        out.ranges.push(start..out.samples.len());
        out.poses.push(PoseParts::new(pose));
    }
    Ok(out)
}

/// Nearest rotation (Frobenius) to a 3×3 matrix, through its SVD; `None` when degenerate.
pub fn nearest_rotation(m: &Matrix3<f64>) -> Option<Rotation3<f64>> {
    let svd = m.svd(true, true);
    let (u, v_t) = (svd.u?, svd.v_t?);
    let mut fix = Matrix3::identity();
    if (u * v_t).determinant() < 0.0 {
        fix[(2, 2)] = -1.0;
    }
    Some(Rotation3::from_matrix_unchecked(u * fix * v_t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn retract_then_difference_returns_the_step() {
        let base = Iso3::new(Vector3::new(10.0, -5.0, 300.0), Vector3::new(0.3, -1.2, 2.0));
        let step = [0.5, -0.25, 1.0, 0.01, -0.02, 0.03];
        let moved = retract_mount(&base, &step);
        let back = mount_difference(&moved, &base);
        for k in 0..6 {
            assert!((back[k] - step[k]).abs() < 1e-12, "{k}: {back:?}");
        }
        // The rotation step does not move the sensor origin.
        let turned = retract_mount(&base, &[0.0, 0.0, 0.0, 0.1, 0.2, 0.3]);
        assert!((turned.translation.vector - base.translation.vector).norm() < 1e-12);
    }

    #[test]
    fn nearest_rotation_of_a_scaled_rotation_is_the_rotation() {
        let r = Rotation3::from_euler_angles(0.2, -0.4, 1.1);
        let got = nearest_rotation(&(r.matrix() * 3.0)).unwrap();
        assert!((got.matrix() - r.matrix()).norm() < 1e-12);
    }
}
