//! Profiles → 3D points through the frame chain.
//!
//! For a profiler the chain is `world_from_sensor = world_from_base · base_from_flange ·
//! flange_from_sensor`; for a scanner that reports (distance, angle) beams in its own beam
//! frame, append `· sensor_from_beam` (the 3D-modelling system's H0M·HME·HES·HSL). The caller
//! composes the chain once per profile (see [`chain`]) and [`map_profiles`] applies it to every
//! sample: `p_in_world = world_from_sensor · (x, 0, z)`.
//!
//! The inner loop works in f32 on a per-row rotation and translation computed in f64, writes
//! straight into the preallocated organised grid and allocates nothing per point.

use rayon::prelude::*;
use swath_geom::Iso3;

use crate::cloud::{Grid, PointCloud};
use crate::error::{Error, Result};
use crate::profile::Profile;

/// Pose of the profile's own frame (sensor or beam frame) in the output frame, or `None` when
/// no pose could be found for the profile (the row is then kept, all NaN, and reported).
pub type RowPose = Option<Iso3>;

/// What to carry into the mapped cloud.
#[derive(Debug, Clone, Copy, Default)]
pub struct MapOptions {
    /// Store the sensor origin for every point (`PointCloud::sensor_position`).
    pub with_sensor_position: bool,
    /// Tag every point with this scan id.
    pub scan_id: Option<u16>,
}

/// An organised cloud from profiles, and the rows that had no pose.
#[derive(Debug, Clone)]
pub struct MappedRows {
    /// Organised cloud, rows = profiles, columns = samples; invalid samples and unposed rows NaN.
    pub cloud: PointCloud,
    /// Indices of the rows whose pose was `None`.
    pub unposed_rows: Vec<usize>,
}

/// Composes `world_from_base · base_from_flange · flange_from_sensor (· sensor_from_beam)`.
pub fn chain(world_from_base: &Iso3, base_from_flange: &Iso3, flange_from_sensor: &Iso3, sensor_from_beam: Option<&Iso3>) -> Iso3 {
    let world_from_sensor = world_from_base * base_from_flange * flange_from_sensor;
    match sensor_from_beam {
        Some(sensor_from_beam) => world_from_sensor * sensor_from_beam,
        None => world_from_sensor,
    }
}

/// Row transform as f32: columns 0 and 2 of the rotation (the laser plane spans X and Z) and
/// the translation.
#[derive(Clone, Copy)]
struct PlaneMap {
    x_axis: [f32; 3],
    z_axis: [f32; 3],
    origin: [f32; 3],
}

impl PlaneMap {
    fn new(world_from_sensor: &Iso3) -> Self {
        let m = world_from_sensor.to_homogeneous();
        let col = |c: usize| [m[(0, c)] as f32, m[(1, c)] as f32, m[(2, c)] as f32];
        Self { x_axis: col(0), z_axis: col(2), origin: col(3) }
    }

    #[inline(always)]
    fn apply(&self, x: f32, z: f32) -> [f32; 3] {
        [
            self.origin[0] + self.x_axis[0] * x + self.z_axis[0] * z,
            self.origin[1] + self.x_axis[1] * x + self.z_axis[1] * z,
            self.origin[2] + self.x_axis[2] * x + self.z_axis[2] * z,
        ]
    }
}

/// Maps `profiles[i]` through `world_from_sensor[i]` into one organised cloud.
///
/// All profiles must have the same number of samples. Intensity and width are carried when
/// every profile has them. Rows whose pose is `None` are kept as NaN and listed in
/// [`MappedRows::unposed_rows`] — never dropped, never guessed.
pub fn map_profiles(profiles: &[Profile], world_from_sensor: &[RowPose], options: &MapOptions) -> Result<MappedRows> {
    let cols = check_shape(profiles, world_from_sensor)?;
    let rows = profiles.len();
    // Zeroed allocations come from calloc (no fill pass); every element is then written once.
    let mut positions = vec![[0.0f32; 3]; rows * cols];
    let mut sensor_position = options.with_sensor_position.then(|| vec![[0.0f32; 3]; rows * cols]);
    let maps: Vec<Option<PlaneMap>> = world_from_sensor.iter().map(|p| p.as_ref().map(PlaneMap::new)).collect();

    positions.par_chunks_mut(cols.max(1)).zip(profiles.par_iter()).zip(maps.par_iter()).for_each(|((out, profile), map)| {
        match map {
            Some(map) => {
                for ((dst, &x), &z) in out.iter_mut().zip(&profile.x_mm).zip(&profile.z_mm) {
                    *dst = map.apply(x, z); // NaN samples stay NaN
                }
            }
            None => out.fill([f32::NAN; 3]),
        }
    });
    if let Some(sp) = sensor_position.as_mut() {
        sp.par_chunks_mut(cols.max(1)).zip(maps.par_iter()).for_each(|(out, map)| out.fill(map.map_or([f32::NAN; 3], |m| m.origin)));
    }

    let cloud = PointCloud {
        positions,
        intensity: gather(profiles, |p| p.intensity.as_deref()),
        width: gather(profiles, |p| p.width.as_deref()),
        scan_id: options.scan_id.map(|id| vec![id; rows * cols]),
        sensor_position,
        grid: Some(Grid { rows, cols }),
        ..PointCloud::default()
    };
    let unposed_rows = world_from_sensor.iter().enumerate().filter(|(_, p)| p.is_none()).map(|(i, _)| i).collect();
    Ok(MappedRows { cloud, unposed_rows })
}

fn check_shape(profiles: &[Profile], poses: &[RowPose]) -> Result<usize> {
    if profiles.len() != poses.len() {
        return Err(Error::BadProfile { seq: 0, what: format!("{} profiles but {} poses", profiles.len(), poses.len()) });
    }
    let cols = profiles.first().map_or(0, Profile::len);
    for p in profiles {
        p.validate()?;
        if p.len() != cols {
            return Err(Error::RaggedProfiles { seq: p.seq, expected: cols, got: p.len() });
        }
    }
    Ok(cols)
}

fn gather(profiles: &[Profile], column: impl Fn(&Profile) -> Option<&[u16]>) -> Option<Vec<u16>> {
    if profiles.is_empty() || !profiles.iter().all(|p| column(p).is_some()) {
        return None;
    }
    Some(profiles.iter().flat_map(|p| column(p).unwrap_or(&[]).iter().copied()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn maps_sensor_plane_through_pose_like_nalgebra() {
        let world_from_sensor = Iso3::from_parts(Translation3::new(100.0, -20.0, 400.0), UnitQuaternion::from_euler_angles(0.3, -0.7, 1.2));
        let p = Profile::new(0, 0, vec![1.5, f32::NAN, -30.0], vec![380.0, 1.0, 420.5]).unwrap();
        let out = map_profiles(
            std::slice::from_ref(&p),
            &[Some(world_from_sensor)],
            &MapOptions { with_sensor_position: true, scan_id: Some(3) },
        )
        .unwrap();
        for i in [0, 2] {
            let expect = world_from_sensor * nalgebra::Point3::new(p.x_mm[i] as f64, 0.0, p.z_mm[i] as f64);
            let got = out.cloud.positions[i];
            for k in 0..3 {
                assert!((got[k] as f64 - expect[k]).abs() < 1e-3, "mm");
            }
        }
        assert!(!out.cloud.is_valid(1), "an invalid sample stays invalid");
        assert_eq!(out.cloud.sensor_position.as_ref().unwrap()[2], [100.0, -20.0, 400.0]);
        assert_eq!(out.cloud.scan_id.as_ref().unwrap(), &vec![3u16; 3]);
    }

    #[test]
    fn unposed_rows_are_kept_and_reported() {
        let p = Profile::new(0, 0, vec![0.0; 4], vec![1.0; 4]).unwrap();
        let out = map_profiles(&[p.clone(), p.clone(), p], &[Some(Iso3::identity()), None, Some(Iso3::identity())], &MapOptions::default())
            .unwrap();
        assert_eq!(out.unposed_rows, vec![1]);
        assert_eq!(out.cloud.len(), 12);
        assert_eq!(out.cloud.valid_count(), 8);
    }

    #[test]
    fn ragged_profiles_are_an_error_not_a_panic() {
        let a = Profile::new(0, 0, vec![0.0; 4], vec![1.0; 4]).unwrap();
        let b = Profile::new(0, 1, vec![0.0; 3], vec![1.0; 3]).unwrap();
        let err = map_profiles(&[a, b], &[None, None], &MapOptions::default()).unwrap_err();
        assert_eq!(err, Error::RaggedProfiles { seq: 1, expected: 4, got: 3 });
    }
}
