//! Oriented crop box: keep the points inside a box of any pose.

use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_geom::{Iso3, Point3};

use crate::error::{positive, Error, Result};
use crate::keep::keep_mask;

/// A box of half extents `half_extents_mm` along its own axes, centred on its origin, placed by
/// `cloud_from_box` (the cloud's frame from the box's; mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedBox {
    /// Pose of the box in the cloud's frame (translation = centre, mm).
    pub cloud_from_box: Iso3,
    /// Half the box's edge lengths along its x, y, z, mm, each > 0.
    pub half_extents_mm: [f64; 3],
}

impl OrientedBox {
    /// True when `p` (cloud frame, mm) lies inside or on the box.
    pub fn contains(&self, p: &[f32; 3]) -> bool {
        let local = self.cloud_from_box.inverse_transform_point(&Point3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])));
        (0..3).all(|k| local[k].abs() <= self.half_extents_mm[k])
    }

    fn validate(&self) -> Result<()> {
        for h in self.half_extents_mm {
            positive("half extent", h)?;
        }
        if !swath_geom::pose_is_finite(&self.cloud_from_box) {
            return Err(Error::InvalidParameter { name: "box pose", value: format!("{}", self.cloud_from_box), rule: "must be finite" });
        }
        Ok(())
    }
}

/// Which points lie inside `bounds` (NaN points never do).
pub fn crop_mask(cloud: &PointCloud, bounds: &OrientedBox) -> Result<Vec<bool>> {
    bounds.validate()?;
    cloud.validate()?;
    if cloud.valid_count() == 0 {
        return Err(Error::EmptyCloud { stage: "crop", total: cloud.len() });
    }
    Ok(cloud.positions.par_iter().map(|p| p.iter().all(|v| v.is_finite()) && bounds.contains(p)).collect())
}

/// The points inside `bounds`, every attribute kept; an organised cloud keeps its grid (points
/// outside become NaN), see [`keep_mask`].
pub fn crop(cloud: &PointCloud, bounds: &OrientedBox) -> Result<PointCloud> {
    Ok(keep_mask(cloud, &crop_mask(cloud, bounds)?))
}
