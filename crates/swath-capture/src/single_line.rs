//! One profile posed at one pose, for `CaptureSingleLine`.

use swath_cloud::{chain, map_profiles, MapOptions, PointCloud, Profile};
use swath_geom::Iso3;

use crate::capture::Capture;
use crate::error::{CaptureError, Result};

impl Capture {
    /// `profile` posed at `base_from_tcp` (mm) through the cell's frames: an organised cloud of
    /// one row in the world frame (mm), NaN where the profile has no sample, with the sensor
    /// position. Nothing is stored.
    ///
    /// # Errors
    /// [`CaptureError::BadPose`] for a non-finite pose; an inconsistent profile.
    pub fn single_line(&self, profile: &Profile, base_from_tcp: &Iso3) -> Result<PointCloud> {
        if !swath_geom::pose_is_finite(base_from_tcp) {
            return Err(CaptureError::BadPose(format!("non-finite or non-unit base_from_tcp: {base_from_tcp}")));
        }
        let c = &self.acquire;
        let base_from_flange = swath_cell::base_from_flange(base_from_tcp, &c.flange_from_tcp);
        let world_from_sensor = chain(&c.world_from_base, &base_from_flange, &c.flange_from_sensor, c.sensor_from_beam.as_ref());
        let options = MapOptions { with_sensor_position: true, scan_id: None };
        Ok(map_profiles(std::slice::from_ref(profile), &[Some(world_from_sensor)], &options)?.cloud)
    }
}
