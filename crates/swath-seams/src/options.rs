//! [`SeamOptions`]: what [`crate::detect_seams`] looks for and how finely; every length in mm,
//! every default scaled from the voxel size.

use crate::error::{Error, Result};

/// Options of [`crate::detect_seams`]. Lengths in mm, in the cloud's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SeamOptions {
    /// Voxel size (mm, > 0): the cloud is voxelled at it first (with `downsample`), and the
    /// DBSCAN radius is `eps_factor × voxel_mm`.
    pub voxel_mm: f64,
    /// Voxel the cloud at `voxel_mm` before anything else (merged multi-sweep clouds have
    /// uneven density); `false` when it already is.
    pub downsample: bool,
    /// Neighbours (k nearest, ≥ 3) of the covariance eigenvalues per point.
    pub k: usize,
    /// A point is an edge candidate when its surface variation `λ0/(λ0+λ1+λ2)` exceeds this
    /// (0 on a plane, about 0.1 on a right-angled corner); points under half of it are surface.
    pub variation_threshold: f32,
    /// DBSCAN radius as a multiple of `voxel_mm` (2.1 by default).
    pub eps_factor: f64,
    /// DBSCAN core points have at least this many candidates (themselves included) within eps.
    pub min_neighbours: usize,
    /// Clusters of fewer candidates are dropped.
    pub min_cluster_points: usize,
    /// Radius of the surface patches fitted on either side of the edge, mm.
    pub patch_radius_mm: f64,
    /// Half-width of the patch strip across the edge (along its tangent), mm.
    pub strip_half_width_mm: f64,
    /// The two fitted surfaces must differ in normal by at least this, rad.
    pub min_angle_rad: f64,
    /// Sharpness: some point of the cloud must lie within this of the fitted intersection
    /// line (a rounded corner of radius r misses it by r·(√2 − 1) at 90°), mm.
    pub max_gap_to_line_mm: f64,
    /// Orientation fallback when the cloud has no sensor positions: normals point toward
    /// this point (mm); `None` = far above the cloud (+z).
    pub viewpoint: Option<[f64; 3]>,
    /// Also report the convex edges (rims, outer corners) in [`crate::Seams::edges`].
    pub all_edges: bool,
    /// Spacing of the seam path's resampled points, mm.
    pub step_mm: f64,
    /// Ordered points farther apart than this start a new path (or are bridged and flagged
    /// `extrapolated` when shorter than it), mm.
    pub max_bridge_mm: f64,
    /// Paths shorter than this are dropped, mm.
    pub min_length_mm: f64,
    /// Open paths are completed beyond their ends from the two fitted surfaces (where one was
    /// not seen) by at most this at each end, the points flagged `extrapolated`; 0 = never, mm.
    pub max_extrapolation_mm: f64,
}

impl Default for SeamOptions {
    fn default() -> Self {
        Self::for_voxel(0.5)
    }
}

impl SeamOptions {
    /// Defaults for a cloud voxelled at `voxel_mm` (the steel-node system's 0.5 mm).
    pub fn for_voxel(voxel_mm: f64) -> Self {
        Self {
            voxel_mm,
            downsample: true,
            k: 20,
            variation_threshold: 0.01,
            eps_factor: 2.1,
            min_neighbours: 4,
            min_cluster_points: 12,
            patch_radius_mm: (12.0 * voxel_mm).max(5.0),
            strip_half_width_mm: (2.0 * voxel_mm).max(1.0),
            min_angle_rad: 30f64.to_radians(),
            max_gap_to_line_mm: voxel_mm.max(0.5),
            viewpoint: None,
            all_edges: false,
            step_mm: (2.0 * voxel_mm).max(0.5),
            max_bridge_mm: (20.0 * voxel_mm).max(8.0),
            min_length_mm: (20.0 * voxel_mm).max(5.0),
            max_extrapolation_mm: (60.0 * voxel_mm).max(20.0),
        }
    }

    /// Checks every option (positive, finite lengths; k ≥ 3; threshold in (0, 1/3)).
    pub fn validate(&self) -> Result<()> {
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::InvalidOption { name, value: v.to_string(), rule: "must be a finite length > 0" })
            }
        };
        positive("voxel_mm", self.voxel_mm)?;
        positive("eps_factor", self.eps_factor)?;
        positive("patch_radius_mm", self.patch_radius_mm)?;
        positive("strip_half_width_mm", self.strip_half_width_mm)?;
        positive("max_gap_to_line_mm", self.max_gap_to_line_mm)?;
        positive("step_mm", self.step_mm)?;
        positive("max_bridge_mm", self.max_bridge_mm)?;
        positive("min_length_mm", self.min_length_mm)?;
        let e = self.max_extrapolation_mm;
        if !(e.is_finite() && e >= 0.0) {
            return Err(Error::InvalidOption { name: "max_extrapolation_mm", value: e.to_string(), rule: "must be a finite length ≥ 0" });
        }
        if self.k < 3 {
            return Err(Error::InvalidOption { name: "k", value: self.k.to_string(), rule: "must be at least 3" });
        }
        let t = self.variation_threshold;
        if !(t.is_finite() && t > 0.0 && t < 1.0 / 3.0) {
            return Err(Error::InvalidOption { name: "variation_threshold", value: t.to_string(), rule: "must lie in (0, 1/3)" });
        }
        let a = self.min_angle_rad;
        if !(a.is_finite() && a > 0.0 && a < std::f64::consts::FRAC_PI_2) {
            return Err(Error::InvalidOption { name: "min_angle_rad", value: a.to_string(), rule: "must lie in (0, π/2)" });
        }
        if let Some(v) = self.viewpoint.filter(|v| !v.iter().all(|c| c.is_finite())) {
            return Err(Error::InvalidOption { name: "viewpoint", value: format!("{v:?}"), rule: "must be finite" });
        }
        if self.step_mm >= self.max_bridge_mm {
            return Err(Error::InvalidOption { name: "step_mm", value: self.step_mm.to_string(), rule: "must be below max_bridge_mm" });
        }
        Ok(())
    }
}
