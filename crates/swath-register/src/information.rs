//! The information matrix of a registered pair, as Open3D's
//! `get_information_matrix_from_point_clouds` computes it.

use nalgebra::{Isometry3, Matrix6, Point3};
use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::error::{Error, Result};
use crate::step::NormalEquations;
use crate::target::PreparedTarget;

/// Σ JᵀJ over the pairs (source point moved by `target_from_source`, its nearest target point)
/// within `max_correspondence_mm`, with the point-to-point Jacobian `[−[q]×, I]` at the target
/// point `q`: order ωx ωy ωz (rad) vx vy vz (mm), about the target frame's origin. A pose graph
/// weighs an edge with it. Errors on an empty cloud or a bad distance.
pub fn information_matrix(
    source: &PointCloud,
    target: &PointCloud,
    target_from_source: &Isometry3<f64>,
    max_correspondence_mm: f64,
) -> Result<Matrix6<f64>> {
    let prepared = PreparedTarget::new(target, false, swath_filter::Neighbourhood::Nearest { k: 3 })?;
    information_matrix_prepared(source, &prepared, target_from_source, max_correspondence_mm)
}

/// [`information_matrix`] onto a prepared target.
pub fn information_matrix_prepared(
    source: &PointCloud,
    target: &PreparedTarget,
    target_from_source: &Isometry3<f64>,
    max_correspondence_mm: f64,
) -> Result<Matrix6<f64>> {
    if !(max_correspondence_mm.is_finite() && max_correspondence_mm > 0.0) {
        return Err(Error::BadParameter {
            what: "max correspondence distance (mm)",
            value: max_correspondence_mm,
            why: "must be finite and > 0".into(),
        });
    }
    if source.valid_count() == 0 {
        return Err(Error::EmptyCloud { which: "source".into() });
    }
    let max_mm = max_correspondence_mm as f32;
    let sums = (0..source.len())
        .into_par_iter()
        .filter(|&i| source.is_valid(i))
        .fold(NormalEquations::zero, |mut sums, i| {
            let s = target_from_source * Point3::from(source.positions[i].map(f64::from));
            if let Some((j, _)) = target.nearest_within(&[s.x as f32, s.y as f32, s.z as f32], max_mm) {
                let q = nalgebra::Vector3::from(target.position(j).map(f64::from));
                sums.add_point_to_point(&q, &q, 1.0);
            }
            sums
        })
        .reduce(NormalEquations::zero, NormalEquations::merge);
    Ok(sums.hessian)
}
