//! The twin's scans for a fake Hokuyo: the twin's LiDAR model (swath-twin's
//! [`LidarModel::hokuyo_uhg08lx`]: 751 steps of 0.36°, 100–8000 mm, σ 10 mm) ray cast into a
//! built-in scene from a fixed sensor pose.
//!
//! Steps and beams are the same: step `i`'s angle `(i − AFRT) · 2π / ARES` equals the twin's
//! beam `i` (`−135° + 0.36° · i`), and the SCIP profile frame is the twin's sensor frame (Z ahead,
//! X left, Y up; see swath-devices' `hokuyo::scan`). A range is the twin's sample's distance
//! from the sensor origin, rounded to the millimetre; a beam the twin reports invalid (no hit,
//! out of range, too steep, too dark, dropped) is sent as error code 1, below `DMIN`.

use swath_devices::hokuyo::params::SensorParameters;
use swath_geom::Iso3;
use swath_twin::{LidarModel, Raycaster, Scene, SimulatedSensor, Surface};

use crate::hokuyo::session::{Measured, Scans};
use crate::Result;

/// The value sent for a beam without a valid return (below every Hokuyo's `DMIN`; the URG
/// series' error table gives 1 for "no object in range / too dark", not verified for the UHG).
pub const NO_RETURN: u32 = 1;

/// A fake's view of a twin scene.
pub struct TwinScans {
    scene: Scene,
    raycaster: Raycaster,
    lidar: LidarModel,
    base_from_sensor: Iso3,
}

impl TwinScans {
    /// The scans of `lidar` standing at `base_from_sensor` (mm) in `scene`.
    pub fn new(scene: Scene, lidar: LidarModel, base_from_sensor: Iso3) -> Result<Self> {
        let raycaster = scene.raycaster()?;
        lidar.validate()?;
        Ok(Self { scene, raycaster, lidar, base_from_sensor })
    }

    /// The SCIP parameters of the twin's LiDAR: `MODL` its name, `DMIN`/`DMAX` its range, `ARES`
    /// from its step, `AMIN` 0, `AMAX` the last beam, `AFRT` the beam nearest straight ahead,
    /// `SCAN` from its scan period.
    pub fn parameters(&self) -> SensorParameters {
        let l = &self.lidar;
        let steps_per_turn = (std::f64::consts::TAU / l.step_rad).round() as u32;
        SensorParameters {
            model: l.name.replace(" (simulated)", "").replace("Hokuyo ", ""),
            dmin_mm: l.min_range_mm.round() as u32,
            dmax_mm: l.max_range_mm.round() as u32,
            steps_per_turn,
            first_step: 0,
            last_step: l.beams as u32 - 1,
            front_step: (-l.first_angle_rad / l.step_rad).round() as u32,
            scan_rpm: (60e9 / l.scan_period_nanos as f64).round() as u32,
        }
    }

    /// The sensor's pose in the scene, mm.
    pub fn base_from_sensor(&self) -> &Iso3 {
        &self.base_from_sensor
    }
}

impl Scans for TwinScans {
    fn scan(&self, index: u64) -> Measured {
        let n = self.lidar.beams;
        let surface = Surface::from_scene(&self.raycaster, &self.scene);
        let profile = surface.and_then(|s| self.lidar.measure(&s, &self.base_from_sensor, 0, index));
        let Ok(profile) = profile else {
            return Measured { ranges_mm: vec![NO_RETURN; n], intensity: vec![0; n] };
        };
        let ranges_mm = profile
            .x_mm
            .iter()
            .zip(&profile.z_mm)
            .map(|(&x, &z)| if x.is_finite() && z.is_finite() { (x as f64).hypot(z as f64).round() as u32 } else { NO_RETURN })
            .collect();
        let intensity = profile.intensity.map(|i| i.into_iter().map(u32::from).collect()).unwrap_or_else(|| vec![0; n]);
        Measured { ranges_mm, intensity }
    }
}
