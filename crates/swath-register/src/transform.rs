//! Moving a cloud by a registration's pose, every attribute kept.

use nalgebra::{Isometry3, Point3};
use rayon::prelude::*;
use swath_cloud::PointCloud;

/// `cloud` expressed in the target frame: positions and sensor positions moved by
/// `target_from_source` (mm), normals rotated; NaN points stay NaN, other attributes are kept.
pub fn transformed(cloud: &PointCloud, target_from_source: &Isometry3<f64>) -> PointCloud {
    let mut out = cloud.clone();
    let move_point = |p: &mut [f32; 3]| {
        let q = target_from_source * Point3::from(p.map(f64::from));
        *p = [q.x as f32, q.y as f32, q.z as f32];
    };
    out.positions.par_iter_mut().for_each(move_point);
    if let Some(s) = out.sensor_position.as_mut() {
        s.par_iter_mut().for_each(move_point);
    }
    if let Some(n) = out.normals.as_mut() {
        n.par_iter_mut().for_each(|v| {
            let r = target_from_source.rotation * nalgebra::Vector3::from(v.map(f64::from));
            *v = [r.x as f32, r.y as f32, r.z as f32];
        });
    }
    out
}
