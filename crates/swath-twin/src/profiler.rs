//! Simulated laser triangulation line profiler (Keyence LJ-X8400 class).
//!
//! ## Geometry (sensor frame, mm)
//! The laser is a fan from the sensor origin in the X–Z plane: sample `i` of `n` travels along
//! the unit vector through `(x_i, 0, reference_mm)` with `x_i = −w/2 + w·i/(n−1)`
//! (`w = line_width_mm`), so at the reference distance the samples are evenly spaced across the
//! line. A sample is measured where the ray first hits the surface; its Z (the distance along
//! the measuring axis) must lie in `reference_mm ± range_half_mm`, otherwise it is invalid. An
//! object nearer than the range blocks the laser and also gives an invalid sample.
//!
//! The receiving camera sits at `camera_in_sensor` — by default `(0, −b, 0)` with
//! `b = 380 mm · tan 25°` ≈ 177.2 mm, a 25° triangulation angle at the reference distance. The
//! lit point is invalid when the camera cannot see it: the surface faces away from the camera,
//! or the segment point → camera is blocked (receiver occlusion, [`Raycaster::segment_blocked`]).
//! Incidence steeper than `max_incidence_rad` (default 80°) is invalid too.
//!
//! ## Signal
//! * Range noise: Gaussian, σ = `range_noise_mm`, along the ray (x and z move together).
//! * Dropouts: each otherwise valid sample is lost with `dropout_probability`.
//! * Intensity (u16, counts): `intensity_gain · reflectance · cos θ · (reference_mm / d)²`
//!   (Lambertian; θ = incidence angle, d = range along the ray), saturating at
//!   `intensity_max`; below `min_intensity` the sample is too dark and invalid.
//! * Width (u16, µm): reflection width on the surface, `spot_width_um · (d / reference_mm) / cos θ`.
//!
//! Invalid samples are NaN with intensity and width 0. All randomness comes from
//! [`crate::noise::chunk_rng`] seeded with (`seed`, profile `seq`, sample chunk), so a profile is
//! identical bit for bit however many threads compute it.

use rayon::prelude::*;
use swath_cloud::Profile;
use swath_geom::{Iso3, Point3, Vector3};

use crate::error::{Error, Result};
use crate::noise::{chance, chunk_rng, gauss, CHUNK_SAMPLES};
use crate::scanner::{SimulatedSensor, Surface};
use swath_acquire::{ScannerInfo, ScannerKind};
use swath_mesh::{Hit, Raycaster};

/// Parameters of a simulated line profiler (see the module docs for the model).
#[derive(Debug, Clone, PartialEq)]
pub struct ProfilerModel {
    /// Model name.
    pub name: String,
    /// Samples per profile.
    pub samples: usize,
    /// Length of the laser line at the reference distance, mm.
    pub line_width_mm: f64,
    /// Reference (middle of range) distance along Z, mm.
    pub reference_mm: f64,
    /// Half the measuring range along Z, mm: valid Z is `reference_mm ± range_half_mm`.
    pub range_half_mm: f64,
    /// Highest profile rate, Hz.
    pub max_rate_hz: f64,
    /// σ of the Gaussian range noise along the ray, mm.
    pub range_noise_mm: f64,
    /// Probability that a valid sample is lost, 0…1.
    pub dropout_probability: f64,
    /// Position of the receiving camera's projection centre, sensor frame, mm.
    pub camera_in_sensor: [f64; 3],
    /// Steepest measurable incidence angle (ray vs surface normal), radians.
    pub max_incidence_rad: f64,
    /// Intensity of a white (reflectance 1) surface at normal incidence and reference distance, counts.
    pub intensity_gain: f64,
    /// Saturation intensity, counts.
    pub intensity_max: u16,
    /// Darkest detectable intensity, counts; darker samples are invalid.
    pub min_intensity: u16,
    /// Reflection width at normal incidence and reference distance, µm.
    pub spot_width_um: f64,
    /// Hits within this distance of the lit point or the camera do not occlude, mm.
    pub occlusion_eps_mm: f64,
    /// Seed of all noise.
    pub seed: u64,
}

impl Default for ProfilerModel {
    fn default() -> Self {
        Self::lj_x8400()
    }
}

impl ProfilerModel {
    /// Keyence LJ-X8400 class: 3200 samples over 210 mm at 380 mm, range 380 ± 60 mm, up to
    /// 16 kHz, σ 0.02 mm, camera at 25° triangulation angle, no dropouts, seed 0.
    pub fn lj_x8400() -> Self {
        let reference_mm = 380.0;
        Self {
            name: "Keyence LJ-X8400 (simulated)".into(),
            samples: 3200,
            line_width_mm: 210.0,
            reference_mm,
            range_half_mm: 60.0,
            max_rate_hz: 16_000.0,
            range_noise_mm: 0.02,
            dropout_probability: 0.0,
            camera_in_sensor: [0.0, -reference_mm * 25f64.to_radians().tan(), 0.0],
            max_incidence_rad: 80f64.to_radians(),
            intensity_gain: 1000.0,
            intensity_max: 4095,
            min_intensity: 1,
            spot_width_um: 60.0,
            occlusion_eps_mm: 1e-3,
            seed: 0,
        }
    }

    /// The same model with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Nearest valid Z, mm.
    pub fn min_range_mm(&self) -> f64 {
        self.reference_mm - self.range_half_mm
    }

    /// Farthest valid Z, mm.
    pub fn max_range_mm(&self) -> f64 {
        self.reference_mm + self.range_half_mm
    }

    /// X of sample `i` at the reference distance, mm.
    pub fn x_at_reference_mm(&self, i: usize) -> f64 {
        if self.samples <= 1 {
            return 0.0;
        }
        self.line_width_mm * (i as f64 / (self.samples - 1) as f64 - 0.5)
    }

    /// Unit direction of sample `i`'s ray, sensor frame.
    pub fn ray_direction(&self, i: usize) -> Vector3 {
        Vector3::new(self.x_at_reference_mm(i), 0.0, self.reference_mm).normalize()
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str, value: f64, why: &str| Err(Error::BadParameter { what: what.into(), value, why: why.into() });
        if self.samples == 0 {
            return bad("profiler samples per profile", 0.0, "must be ≥ 1");
        }
        for (what, v) in [
            ("profiler line width (mm)", self.line_width_mm),
            ("profiler reference distance (mm)", self.reference_mm),
            ("profiler half range (mm)", self.range_half_mm),
            ("profiler max rate (Hz)", self.max_rate_hz),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(what, v, "must be finite and > 0");
            }
        }
        if self.range_half_mm >= self.reference_mm {
            return bad("profiler half range (mm)", self.range_half_mm, "must be below the reference distance");
        }
        for (what, v) in [
            ("profiler range noise σ (mm)", self.range_noise_mm),
            ("profiler intensity gain (counts)", self.intensity_gain),
            ("profiler spot width (µm)", self.spot_width_um),
            ("profiler occlusion epsilon (mm)", self.occlusion_eps_mm),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(what, v, "must be finite and ≥ 0");
            }
        }
        if !(0.0..=1.0).contains(&self.dropout_probability) {
            return bad("profiler dropout probability", self.dropout_probability, "must be within [0, 1]");
        }
        if !(self.max_incidence_rad > 0.0 && self.max_incidence_rad <= std::f64::consts::FRAC_PI_2) {
            return bad("profiler max incidence (rad)", self.max_incidence_rad, "must be within (0, π/2]");
        }
        if !self.camera_in_sensor.iter().all(|c| c.is_finite()) {
            return bad("profiler camera position (mm)", f64::NAN, "must be finite");
        }
        Ok(())
    }
}

/// One sample's outputs.
#[derive(Clone, Copy)]
struct Sample {
    x_mm: f32,
    z_mm: f32,
    intensity: u16,
    width: u16,
}

const INVALID: Sample = Sample { x_mm: f32::NAN, z_mm: f32::NAN, intensity: 0, width: 0 };

/// What stays the same for every sample of one profile: the pose, the camera, the limits.
struct Exposure<'s> {
    model: &'s ProfilerModel,
    raycaster: &'s Raycaster,
    surface: &'s Surface<'s>,
    world_from_sensor: Iso3,
    origin: [f64; 3],
    camera: Point3,
    cos_max_incidence: f64,
}

impl Exposure<'_> {
    /// The laser ray of sample `i`: its first hit and the cosine of the incidence angle, or
    /// `None` for a miss, a hit outside the measuring range or too steep an incidence.
    fn laser_hit(&self, i: usize) -> Option<(Hit, f64)> {
        let m = self.model;
        let dir_in_sensor = m.ray_direction(i);
        let dir = self.world_from_sensor.rotation * dir_in_sensor;
        let max_mm = m.max_range_mm() / dir_in_sensor.z;
        let hit = self.raycaster.cast(self.origin, dir.into(), max_mm)?;
        if hit.distance_mm * dir_in_sensor.z < m.min_range_mm() {
            return None;
        }
        let cos_incidence = -Vector3::from(hit.normal).dot(&dir);
        (cos_incidence >= self.cos_max_incidence).then_some((hit, cos_incidence))
    }

    /// True when the camera sees the lit point: the surface faces it and nothing is in between.
    fn camera_sees(&self, hit: &Hit) -> bool {
        let to_camera = self.camera - Point3::from(hit.point);
        Vector3::from(hit.normal).dot(&to_camera) > 0.0
            && !self.raycaster.segment_blocked(hit.point, self.camera.into(), self.model.occlusion_eps_mm)
    }

    /// Sample `i` from its laser hit, with its noise draw and dropout decision.
    fn sample(&self, i: usize, lit: Option<(Hit, f64)>, noise: f64, dropped: bool) -> Sample {
        let m = self.model;
        let Some((hit, cos_incidence)) = lit else {
            return INVALID;
        };
        let scale = m.reference_mm / hit.distance_mm;
        let reflectance = self.surface.reflectance(hit.triangle) as f64;
        let intensity = (m.intensity_gain * reflectance * cos_incidence * scale * scale).min(m.intensity_max as f64);
        if dropped || intensity < m.min_intensity as f64 || !self.camera_sees(&hit) {
            return INVALID;
        }
        let measured_mm = hit.distance_mm + m.range_noise_mm * noise;
        let dir = m.ray_direction(i);
        let width_um = (m.spot_width_um / (scale * cos_incidence)).min(u16::MAX as f64);
        Sample {
            x_mm: (measured_mm * dir.x) as f32,
            z_mm: (measured_mm * dir.z) as f32,
            intensity: intensity.round() as u16,
            width: width_um.round() as u16,
        }
    }

    /// Fills one chunk of samples starting at sample `first`: all laser rays first, then the
    /// camera checks (two tight BVH passes instead of alternating ones).
    fn fill_chunk(&self, first: usize, rng: &mut impl rand::Rng, out: ChunkOut<'_>) {
        let n = out.x_mm.len();
        let mut lit = [None; CHUNK_SAMPLES];
        for (k, slot) in lit.iter_mut().enumerate().take(n) {
            *slot = self.laser_hit(first + k);
        }
        for (k, hit) in lit.into_iter().enumerate().take(n) {
            let noise = gauss(rng);
            let dropped = chance(rng, self.model.dropout_probability);
            let s = self.sample(first + k, hit, noise, dropped);
            (out.x_mm[k], out.z_mm[k], out.intensity[k], out.width[k]) = (s.x_mm, s.z_mm, s.intensity, s.width);
        }
    }
}

/// The output columns of one chunk of samples.
struct ChunkOut<'a> {
    x_mm: &'a mut [f32],
    z_mm: &'a mut [f32],
    intensity: &'a mut [u16],
    width: &'a mut [u16],
}

impl SimulatedSensor for ProfilerModel {
    fn info(&self) -> ScannerInfo {
        ScannerInfo {
            model: self.name.clone(),
            kind: ScannerKind::Triangulation,
            samples_per_profile: self.samples,
            max_rate_hz: self.max_rate_hz,
            min_range_mm: self.min_range_mm(),
            max_range_mm: self.max_range_mm(),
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
        let exposure = Exposure {
            model: self,
            raycaster: surface.raycaster(),
            surface,
            world_from_sensor: *world_from_sensor,
            origin: world_from_sensor.translation.vector.into(),
            camera: world_from_sensor * Point3::from(self.camera_in_sensor),
            cos_max_incidence: self.max_incidence_rad.cos(),
        };
        let n = self.samples;
        let (mut x_mm, mut z_mm) = (vec![0f32; n], vec![0f32; n]);
        let (mut intensity, mut width) = (vec![0u16; n], vec![0u16; n]);
        x_mm.par_chunks_mut(CHUNK_SAMPLES)
            .zip(z_mm.par_chunks_mut(CHUNK_SAMPLES))
            .zip(intensity.par_chunks_mut(CHUNK_SAMPLES))
            .zip(width.par_chunks_mut(CHUNK_SAMPLES))
            .enumerate()
            .for_each(|(chunk, (((x_mm, z_mm), intensity), width))| {
                let mut rng = chunk_rng(self.seed, seq, chunk as u64);
                let out = ChunkOut { x_mm, z_mm, intensity, width };
                exposure.fill_chunk(chunk * CHUNK_SAMPLES, &mut rng, out);
            });
        Ok(Profile { stamp_nanos, seq, x_mm, z_mm, intensity: Some(intensity), width: Some(width) })
    }
}
