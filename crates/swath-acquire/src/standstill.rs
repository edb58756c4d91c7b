//! Standstill mode: one robot pose per profile (e.g. scan lines taken with the robot stopped),
//! no timing, paired one to one → organised cloud.
//!
//! Each profile i takes pose row i through the same chain as the robot mode:
//! `world_from_sensor = world_from_base · base_from_tcp[i] · tcp_from_flange · flange_from_sensor (· sensor_from_beam)`.

use swath_cloud::{chain, PointCloud, Profile};
use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::sync::{map_rows, AcquireConfig, AcquireReport};

/// Builds the organised cloud (rows = profiles, world frame, mm) from profiles and one
/// `base_from_tcp` (mm) per profile; the clock offset and pose buffer of `config` play no part.
///
/// # Errors
/// Different numbers of profiles and poses, a non-finite pose (its row is named), ragged or
/// inconsistent profiles.
pub fn build_cloud_standstill(profiles: &[Profile], base_from_tcp: &[Iso3], config: &AcquireConfig) -> Result<(PointCloud, AcquireReport)> {
    if profiles.len() != base_from_tcp.len() {
        return Err(Error::BadInput(format!("{} profiles but {} poses: they pair one to one", profiles.len(), base_from_tcp.len())));
    }
    let row_poses = base_from_tcp
        .iter()
        .enumerate()
        .map(|(i, pose)| {
            if !swath_geom::pose_is_finite(pose) {
                return Err(Error::BadInput(format!("pose {i} has a non-finite value: {pose}")));
            }
            let base_from_flange = swath_cell::base_from_flange(pose, &config.flange_from_tcp);
            Ok(Ok(chain(&config.world_from_base, &base_from_flange, &config.flange_from_sensor, config.sensor_from_beam.as_ref())))
        })
        .collect::<Result<Vec<_>>>()?;
    map_rows(profiles, row_poses, config.with_sensor_position, config.scan_id)
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_geom::{Point3, UnitQuat, Vector3};

    fn profile(seq: u64) -> Profile {
        Profile::new(0, seq, vec![-5.0, 10.0], vec![300.0, 320.0]).expect("valid")
    }

    #[test]
    fn every_frame_of_the_chain_moves_the_points_as_composed_by_hand() {
        let rot = |r: f64, p: f64, y: f64| UnitQuat::from_euler_angles(r, p, y);
        let iso = |x: f64, y: f64, z: f64, q: UnitQuat| Iso3::from_parts(Vector3::new(x, y, z).into(), q);
        let config = AcquireConfig {
            world_from_base: iso(100.0, 0.0, 0.0, rot(0.0, 0.0, 0.3)),
            flange_from_tcp: iso(0.0, 0.0, 150.0, rot(0.0, 0.0, 0.0)),
            flange_from_sensor: iso(0.0, 20.0, 90.0, rot(0.1, 0.0, 0.0)),
            sensor_from_beam: Some(iso(3.0, 0.0, 1.0, rot(0.0, 0.2, 0.0))),
            ..AcquireConfig::default()
        };
        let poses = [iso(800.0, 50.0, 600.0, rot(3.0, 0.1, 0.0)), iso(810.0, 40.0, 590.0, rot(3.1, 0.0, 0.2))];
        let (cloud, report) = build_cloud_standstill(&[profile(0), profile(1)], &poses, &config).expect("builds");
        assert_eq!((report.profiles, report.posed, report.points_valid), (2, 2, 4));
        for (row, pose) in poses.iter().enumerate() {
            // By hand: tcp_from_flange = flange_from_tcp⁻¹, beam point (x, 0, z).
            let world_from_beam = config.world_from_base
                * pose
                * config.flange_from_tcp.inverse()
                * config.flange_from_sensor
                * config.sensor_from_beam.expect("set");
            for (col, (x, z)) in [(-5.0, 300.0), (10.0, 320.0)].into_iter().enumerate() {
                let want = world_from_beam * Point3::new(x, 0.0, z);
                let got = cloud.positions[row * 2 + col];
                let err = (Vector3::new(f64::from(got[0]), f64::from(got[1]), f64::from(got[2])) - want.coords).norm();
                assert!(err < 1e-3, "row {row} col {col}: {got:?} vs {want}");
            }
        }
        let without_beam = AcquireConfig { sensor_from_beam: None, ..config.clone() };
        let (plain, _) = build_cloud_standstill(&[profile(0), profile(1)], &poses, &without_beam).expect("builds");
        assert!(plain.positions[0].iter().zip(&cloud.positions[0]).any(|(a, b)| (a - b).abs() > 1.0), "the beam frame moves the points");
    }

    #[test]
    fn mismatched_counts_and_non_finite_poses_are_errors() {
        let config = AcquireConfig::default();
        let err = build_cloud_standstill(&[profile(0), profile(1)], &[Iso3::identity()], &config).expect_err("count");
        assert!(err.to_string().contains("2 profiles but 1 poses"), "{err}");
        let err = build_cloud_standstill(&[profile(0)], &[Iso3::translation(f64::NAN, 0.0, 0.0)], &config).expect_err("NaN");
        assert!(err.to_string().contains("pose 0"), "{err}");
    }
}
