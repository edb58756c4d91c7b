//! A simulated pulse-echo A-scan with a known thickness: a Hann-windowed tone burst as the
//! main bang, a train of back-wall echoes every 2d/c, Gaussian noise on each shot, and the
//! average over `shots` shots (noise σ/√shots). Echoes are evaluated in continuous time at the
//! sample instants, so their sub-sample positions are exact.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::error::{Error, Result};

/// Parameters of a simulated A-scan.
#[derive(Debug, Clone, PartialEq)]
pub struct AScanSim {
    /// Centre frequency of the tone burst, MHz.
    pub frequency_mhz: f64,
    /// Cycles in the burst.
    pub cycles: f64,
    /// Sampling rate, MHz.
    pub sampling_mhz: f64,
    /// Record length, µs.
    pub duration_us: f64,
    /// True thickness, mm.
    pub thickness_mm: f64,
    /// Wave speed, m/s.
    pub velocity_m_s: f64,
    /// Probe delay, µs: the 1st back-wall echo is centred one round trip after it.
    pub probe_delay_us: f64,
    /// Peak amplitude of the first back-wall echo.
    pub echo_amplitude: f64,
    /// Ratio of each echo's amplitude to the previous one's (negative: phase inversion).
    pub echo_ratio: f64,
    /// Peak amplitude of the main bang (centred half a burst after the firing at t = 0).
    pub main_bang_amplitude: f64,
    /// Noise standard deviation of one shot.
    pub noise_sigma: f64,
    /// Shots averaged.
    pub shots: u32,
    /// Random seed.
    pub seed: u64,
}

impl Default for AScanSim {
    /// 2 MHz, 3 cycles, 20 MHz sampling, 10 mm of steel (5920 m/s), 30 µs, σ = 0.02 per shot, 16 shots.
    fn default() -> Self {
        Self {
            frequency_mhz: 2.0,
            cycles: 3.0,
            sampling_mhz: 20.0,
            duration_us: 30.0,
            thickness_mm: 10.0,
            velocity_m_s: 5920.0,
            probe_delay_us: 0.5,
            echo_amplitude: 0.6,
            echo_ratio: 0.7,
            main_bang_amplitude: 1.0,
            noise_sigma: 0.02,
            shots: 16,
            seed: 1,
        }
    }
}

impl AScanSim {
    /// Round trip through the plate, µs.
    pub fn round_trip_us(&self) -> f64 {
        2.0 * self.thickness_mm / (self.velocity_m_s * 1e-3)
    }
}

/// The simulated record: sample times (µs) and the averaged trace.
pub fn simulate_ascan(sim: &AScanSim) -> Result<(Vec<f64>, Vec<f32>)> {
    let positive = [sim.frequency_mhz, sim.cycles, sim.sampling_mhz, sim.duration_us, sim.thickness_mm, sim.velocity_m_s];
    if positive.iter().any(|v| !(v.is_finite() && *v > 0.0)) || sim.shots == 0 {
        return Err(Error::BadParameter(
            "simulated A-scan: frequency, cycles, sampling, duration, thickness, speed and shots must be > 0".into(),
        ));
    }
    let noise = Normal::new(0.0, sim.noise_sigma.max(0.0)).map_err(|e| Error::BadParameter(e.to_string()))?;
    let dt = 1.0 / sim.sampling_mhz;
    let n = (sim.duration_us / dt).floor() as usize + 1;
    let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let burst_us = sim.cycles / sim.frequency_mhz;
    let burst = |t: f64, centre: f64| -> f64 {
        let u = (t - centre) / burst_us;
        if u.abs() >= 0.5 {
            return 0.0;
        }
        let window = 0.5 * (1.0 + (2.0 * std::f64::consts::PI * u).cos());
        window * (2.0 * std::f64::consts::PI * sim.frequency_mhz * (t - centre)).cos()
    };
    let round_trip = sim.round_trip_us();
    let clean: Vec<f64> = time
        .iter()
        .map(|&t| {
            let mut v = sim.main_bang_amplitude * burst(t, 0.5 * burst_us);
            let mut amplitude = sim.echo_amplitude;
            let mut centre = sim.probe_delay_us + round_trip;
            while centre - burst_us < sim.duration_us {
                v += amplitude * burst(t, centre);
                amplitude *= sim.echo_ratio;
                centre += round_trip;
            }
            v
        })
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(sim.seed);
    let mut sum = vec![0.0_f64; n];
    for _ in 0..sim.shots {
        for (s, c) in sum.iter_mut().zip(&clean) {
            *s += c + noise.sample(&mut rng);
        }
    }
    let shots = f64::from(sim.shots);
    Ok((time, sum.iter().map(|s| (s / shots) as f32).collect()))
}
