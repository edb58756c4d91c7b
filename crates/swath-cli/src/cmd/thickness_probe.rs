//! The simulated ultrasonic probe of `swath thickness map`: at a probe pose's x, y over a twin
//! scene, the top face and the back wall straight below (ray casts down the base's −z), one
//! simulated A-scan of that wall (swath-thickness), gauged back to a thickness. The same probe
//! reads at the plan's targets in process and at the robot's reported poses on the networked
//! cell (thickness_robot.rs), so the two maps differ only by where the readings were taken.

use anyhow::Result;
use swath_geom::Iso3;
use swath_mesh::Raycaster;
use swath_thickness::{simulate_ascan, thickness_mm, AScanSim, Gauge, Record};

/// One reading: the probe placed on the top face (base frame, mm; the pose's rotation) and
/// the thickness gauged there, mm.
pub struct ProbeReading {
    /// `base_from_probe` with its origin on the scene's top face below the pose.
    pub placed: Iso3,
    /// The thickness gauged from the simulated A-scan, mm.
    pub thickness_mm: f64,
}

/// Reads at `pose` (`base_from_probe`, mm): `None` when nothing of the scene lies below its x,
/// y (or no back wall under the top face). `index` seeds the A-scan's noise; `velocity_m_s` is
/// the material's wave speed.
pub fn read_at(raycaster: &Raycaster, pose: &Iso3, index: usize, velocity_m_s: f64) -> Result<Option<ProbeReading>> {
    let p = pose.translation.vector;
    let from = [p.x, p.y, 1e4];
    let Some(top) = raycaster.cast(from, [0.0, 0.0, -1.0], 2e4) else { return Ok(None) };
    let z_top = from[2] - top.distance_mm;
    let Some(back) = raycaster.cast([p.x, p.y, z_top - 1e-3], [0.0, 0.0, -1.0], 2e4) else { return Ok(None) };
    let sim = AScanSim { thickness_mm: back.distance_mm + 1e-3, velocity_m_s, shots: 4, seed: index as u64, ..AScanSim::default() };
    let sim = AScanSim { duration_us: (3.5 * sim.round_trip_us() + 3.0).max(10.0), ..sim };
    let (t, trace) = simulate_ascan(&sim)?;
    let record = Record::new(&t, vec![format!("reading {}", index + 1)], vec![trace])?;
    let reading = Gauge::default().read(&record, 0)?;
    Ok(Some(ProbeReading {
        placed: Iso3::translation(p.x, p.y, z_top) * pose.rotation,
        thickness_mm: thickness_mm(reading.delay_us, velocity_m_s),
    }))
}
