//! swath-thickness: ultrasonic pulse-echo thickness.
//!
//! | module | idea |
//! |---|---|
//! | [`record`] | A-scans on one uniform time base; the sampling interval read from the time column |
//! | [`echoes`] | envelope, main-bang gate, back-wall echo detection |
//! | [`timing`] | sub-sample delay between two echoes: cross-correlation + cosine-peak interpolation |
//! | [`gauge`] | thickness per trace (2nd–3rd echo where present, else 1st–2nd), speed calibration |
//! | [`map`] | readings fused with poses along a serpentine raster, Delaunay-meshed, the colour scale |
//! | [`map_stats`] | a map against its nominal thickness: figures, abnormal readings, per-reading colours |
//! | [`simulate`] | a simulated A-scan: tone burst, echo train, noise, averaging over shots |
//!
//! Units: time in microseconds (µs), lengths in millimetres, wave speed in m/s;
//! d = c · Δt / 2 with d [mm] = c [m/s] · Δt [µs] · 10⁻³ / 2.

pub mod echoes;
pub mod error;
pub mod gauge;
pub mod map;
pub mod map_stats;
pub mod record;
pub mod simulate;
pub mod timing;

pub use echoes::{find_echoes, Echo, EchoOptions};
pub use error::{Error, Result};
pub use gauge::{calibrate_velocity, check_velocity, thickness_mm, Gauge, Reading};
pub use map::{colour, fuse, serpentine, MapPoint, ThicknessMap};
pub use map_stats::{map_colours, map_stats, MapStats, Nominal};
pub use record::Record;
pub use simulate::{simulate_ascan, AScanSim};
pub use timing::echo_delay_us;
