//! Simulated 2D time-of-flight LiDARs.
//!
//! Beams fan out from the sensor origin in its X–Z plane. Beam `i` leaves at angle
//! `a_i = first_angle_rad + i · step_rad`, measured from the sensor's +Z axis towards +X (the
//! convention of [`Profile::from_polar`]): direction `(sin a_i, 0, cos a_i)`. The first hit
//! within `[min_range_mm, max_range_mm]` along the beam is returned as `(x, z) = r·(sin a, cos a)`
//! with Gaussian range noise (σ = `range_noise_mm`); no hit, a hit outside the range, incidence
//! steeper than `max_incidence_rad`, a dropout or a return darker than `min_intensity` are
//! invalid (NaN, intensity 0).
//!
//! Intensity (u16, counts) is `intensity_gain · reflectance · cos θ · (reference_range_mm / r)²`,
//! saturating at `intensity_max`. Width is not reported by these devices (`None`).
//!
//! All beams of one scan are cast from one pose: the motion of the sensor during a scan
//! (e.g. 67 ms on a rotating stage) is neglected, and the scan is stamped at its exposure.
//! Randomness: [`crate::noise::chunk_rng`] with (`seed`, scan `seq`, beam chunk).

use rayon::prelude::*;
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::noise::{chance, chunk_rng, gauss, CHUNK_SAMPLES};
use crate::scanner::{SimulatedSensor, Surface};
use swath_acquire::{ScannerInfo, ScannerKind};

/// Parameters of a simulated 2D LiDAR (see the module docs for the model).
#[derive(Debug, Clone, PartialEq)]
pub struct LidarModel {
    /// Model name.
    pub name: String,
    /// Number of beams per scan.
    pub beams: usize,
    /// Angle of beam 0 from +Z towards +X, radians.
    pub first_angle_rad: f64,
    /// Angle between neighbouring beams, radians.
    pub step_rad: f64,
    /// Nearest valid range, mm.
    pub min_range_mm: f64,
    /// Farthest valid range, mm.
    pub max_range_mm: f64,
    /// σ of the Gaussian range noise, mm.
    pub range_noise_mm: f64,
    /// Time for one scan, ns.
    pub scan_period_nanos: i64,
    /// Probability that a valid return is lost, 0…1.
    pub dropout_probability: f64,
    /// Steepest measurable incidence angle, radians.
    pub max_incidence_rad: f64,
    /// Intensity of a white surface at normal incidence and `reference_range_mm`, counts.
    pub intensity_gain: f64,
    /// Range at which `intensity_gain` is defined, mm.
    pub reference_range_mm: f64,
    /// Saturation intensity, counts.
    pub intensity_max: u16,
    /// Darkest detectable return, counts.
    pub min_intensity: u16,
    /// Seed of all noise.
    pub seed: u64,
}

impl LidarModel {
    /// Hokuyo UHG-08LX: 270° field in 0.36° steps (751 beams, −135° … +135°), 100–8000 mm,
    /// accuracy ±30 mm modelled as σ = 10 mm, 67 ms per scan, incidence up to 85°.
    pub fn hokuyo_uhg08lx() -> Self {
        Self::fan("Hokuyo UHG-08LX (simulated)", 270.0, 0.36, [100.0, 8000.0], 10.0, 67_000_000)
    }

    /// SICK LMS400 at 0.1° resolution (701 beams over 70°, −35° … +35°), 700–3000 mm, range
    /// noise σ = 4 mm (the LMS400's published statistical error is a few mm at ≤ 3 m; 4 mm is
    /// the conservative figure, not verified against a data sheet here), 250 Hz scan rate (the
    /// device offers roughly 150–500 Hz).
    pub fn sick_lms400() -> Self {
        Self::fan("SICK LMS400 (simulated)", 70.0, 0.1, [700.0, 3000.0], 4.0, 4_000_000)
    }

    /// The LMS400 at another angular resolution, degrees (the device offers 0.1°–1°).
    pub fn sick_lms400_with_resolution(step_deg: f64) -> Result<Self> {
        if !(0.1 - 1e-9..=1.0 + 1e-9).contains(&step_deg) {
            return Err(Error::BadParameter {
                what: "LMS400 angular resolution (deg)".into(),
                value: step_deg,
                why: "the device offers 0.1° to 1°".into(),
            });
        }
        let mut model = Self::sick_lms400();
        model.beams = (70.0 / step_deg).round() as usize + 1;
        model.step_rad = step_deg.to_radians();
        model.first_angle_rad = -((model.beams - 1) as f64) * model.step_rad / 2.0;
        Ok(model)
    }

    fn fan(name: &str, field_deg: f64, step_deg: f64, range_mm: [f64; 2], sigma_mm: f64, period_nanos: i64) -> Self {
        let beams = (field_deg / step_deg).round() as usize + 1;
        Self {
            name: name.into(),
            beams,
            first_angle_rad: -(field_deg / 2.0).to_radians(),
            step_rad: step_deg.to_radians(),
            min_range_mm: range_mm[0],
            max_range_mm: range_mm[1],
            range_noise_mm: sigma_mm,
            scan_period_nanos: period_nanos,
            dropout_probability: 0.0,
            max_incidence_rad: 85f64.to_radians(),
            intensity_gain: 1000.0,
            reference_range_mm: 1000.0,
            intensity_max: 4095,
            min_intensity: 1,
            seed: 0,
        }
    }

    /// The same model with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Angle of beam `i` from +Z towards +X, radians.
    pub fn beam_angle_rad(&self, i: usize) -> f64 {
        self.first_angle_rad + i as f64 * self.step_rad
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str, value: f64, why: &str| Err(Error::BadParameter { what: what.into(), value, why: why.into() });
        if self.beams == 0 {
            return bad("LiDAR beams per scan", 0.0, "must be ≥ 1");
        }
        if !(self.min_range_mm >= 0.0 && self.max_range_mm > self.min_range_mm && self.max_range_mm.is_finite()) {
            return bad("LiDAR max range (mm)", self.max_range_mm, "must be finite and above the min range ≥ 0");
        }
        if self.scan_period_nanos <= 0 {
            return bad("LiDAR scan period (ns)", self.scan_period_nanos as f64, "must be > 0");
        }
        for (what, v) in [
            ("LiDAR range noise σ (mm)", self.range_noise_mm),
            ("LiDAR intensity gain (counts)", self.intensity_gain),
            ("LiDAR first beam angle (rad)", self.first_angle_rad.abs()),
            ("LiDAR beam step (rad)", self.step_rad.abs()),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(what, v, "must be finite and ≥ 0");
            }
        }
        if !(self.reference_range_mm.is_finite() && self.reference_range_mm > 0.0) {
            return bad("LiDAR intensity reference range (mm)", self.reference_range_mm, "must be finite and > 0");
        }
        if !(0.0..=1.0).contains(&self.dropout_probability) {
            return bad("LiDAR dropout probability", self.dropout_probability, "must be within [0, 1]");
        }
        if !(self.max_incidence_rad > 0.0 && self.max_incidence_rad <= std::f64::consts::FRAC_PI_2) {
            return bad("LiDAR max incidence (rad)", self.max_incidence_rad, "must be within (0, π/2]");
        }
        Ok(())
    }

    /// (x, z, intensity) of beam `i`, or `None` when invalid.
    fn beam(&self, surface: &Surface<'_>, world_from_sensor: &Iso3, i: usize, rng: &mut impl rand::Rng) -> Option<(f32, f32, u16)> {
        let noise = gauss(rng);
        let dropped = chance(rng, self.dropout_probability);
        let angle = self.beam_angle_rad(i);
        let dir_in_sensor = Vector3::new(angle.sin(), 0.0, angle.cos());
        let dir = world_from_sensor.rotation * dir_in_sensor;
        let origin = world_from_sensor.translation.vector.into();
        let hit = surface.raycaster().cast(origin, dir.into(), self.max_range_mm)?;
        let cos_incidence = -Vector3::from(hit.normal).dot(&dir);
        if hit.distance_mm < self.min_range_mm || cos_incidence < self.max_incidence_rad.cos() || dropped {
            return None;
        }
        let scale = self.reference_range_mm / hit.distance_mm;
        let reflectance = surface.reflectance(hit.triangle) as f64;
        let intensity = (self.intensity_gain * reflectance * cos_incidence * scale * scale).min(self.intensity_max as f64);
        if intensity < self.min_intensity as f64 {
            return None;
        }
        let range_mm = hit.distance_mm + self.range_noise_mm * noise;
        Some(((range_mm * dir_in_sensor.x) as f32, (range_mm * dir_in_sensor.z) as f32, intensity.round() as u16))
    }
}

impl SimulatedSensor for LidarModel {
    fn info(&self) -> ScannerInfo {
        ScannerInfo {
            model: self.name.clone(),
            kind: ScannerKind::TimeOfFlight,
            samples_per_profile: self.beams,
            max_rate_hz: 1e9 / self.scan_period_nanos.max(1) as f64,
            min_range_mm: self.min_range_mm,
            max_range_mm: self.max_range_mm,
        }
    }

    fn seed(&self) -> u64 {
        self.seed
    }

    fn set_seed(&mut self, seed: u64) {
        self.seed = seed;
    }

    fn measure(&self, surface: &Surface<'_>, world_from_sensor: &Iso3, stamp_nanos: i64, seq: u64) -> Result<Profile> {
        self.validate()?;
        let n = self.beams;
        let (mut x_mm, mut z_mm, mut intensity) = (vec![0f32; n], vec![0f32; n], vec![0u16; n]);
        x_mm.par_chunks_mut(CHUNK_SAMPLES)
            .zip(z_mm.par_chunks_mut(CHUNK_SAMPLES))
            .zip(intensity.par_chunks_mut(CHUNK_SAMPLES))
            .enumerate()
            .for_each(|(chunk, ((xs, zs), is))| {
                let mut rng = chunk_rng(self.seed, seq, chunk as u64);
                for k in 0..xs.len() {
                    let beam = self.beam(surface, world_from_sensor, chunk * CHUNK_SAMPLES + k, &mut rng);
                    (xs[k], zs[k], is[k]) = beam.unwrap_or((f32::NAN, f32::NAN, 0));
                }
            });
        Ok(Profile { stamp_nanos, seq, x_mm, z_mm, intensity: Some(intensity), width: None })
    }
}
