//! [`TsdfOptions`]: the voxel size, truncation and clean-up limits of TSDF fusion, and their check.

use crate::error::{Error, Result};

/// Parameters of TSDF fusion (mm). The defaults suit the steel-node sweeps, raw or voxelled at
/// 0.5 mm.
#[derive(Debug, Clone, PartialEq)]
pub struct TsdfOptions {
    /// Distance between the volume's samples, mm (> 0).
    pub voxel_mm: f32,
    /// Truncation distance along each ray, mm (> `voxel_mm`); `None` = 3 × `voxel_mm`.
    pub truncation_mm: Option<f32>,
    /// How far from its ray a sample may be and still be updated by it, mm; `None` = `voxel_mm`
    /// (so every sample a ray passes through gets its value, and sparse clouds leave no gaps).
    pub ray_radius_mm: Option<f32>,
    /// Samples with less accumulated weight are treated as unseen (no surface next to them).
    pub min_weight: f32,
    /// Disconnected pieces of the mesh with fewer triangles are dropped.
    pub min_fragment_triangles: usize,
    /// The ray origin for every point of clouds without sensor positions, mm (same frame).
    pub viewpoint: Option<[f32; 3]>,
}

impl Default for TsdfOptions {
    fn default() -> Self {
        Self { voxel_mm: 0.5, truncation_mm: None, ray_radius_mm: None, min_weight: 0.5, min_fragment_triangles: 200, viewpoint: None }
    }
}

/// The options with every default resolved, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Resolved {
    pub voxel: f32,
    pub truncation: f32,
    pub radius: f32,
    pub min_weight: f32,
}

impl TsdfOptions {
    /// The truncation distance used, mm.
    pub fn truncation(&self) -> f32 {
        self.truncation_mm.unwrap_or(3.0 * self.voxel_mm)
    }

    /// Checks every parameter and resolves the defaults.
    pub(crate) fn resolve(&self) -> Result<Resolved> {
        let bad = |what, value: f32, why: &str| Error::BadParameter { what, value: f64::from(value), why: why.into() };
        if !(self.voxel_mm.is_finite() && self.voxel_mm > 0.0) {
            return Err(bad("voxel (mm)", self.voxel_mm, "must be finite and > 0"));
        }
        let truncation = self.truncation();
        if !(truncation.is_finite() && truncation > self.voxel_mm) {
            return Err(bad("truncation (mm)", truncation, &format!("must be finite and > the voxel size {} mm", self.voxel_mm)));
        }
        let radius = self.ray_radius_mm.unwrap_or(self.voxel_mm);
        if !(radius.is_finite() && radius > 0.0) {
            return Err(bad("ray radius (mm)", radius, "must be finite and > 0"));
        }
        if !(self.min_weight.is_finite() && self.min_weight > 0.0) {
            return Err(bad("minimum weight", self.min_weight, "must be finite and > 0"));
        }
        if let Some(v) = self.viewpoint {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(bad("viewpoint", f32::NAN, "must be finite"));
            }
        }
        Ok(Resolved { voxel: self.voxel_mm, truncation, radius, min_weight: self.min_weight })
    }
}
