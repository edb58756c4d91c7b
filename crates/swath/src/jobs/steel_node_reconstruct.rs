//! The steel-node job's reconstruction, the first published system's pipeline after the scan:
//! the sweeps voxelled as they stream in → multiway registration (point-to-plane ICP of the
//! overlapping pairs, a pose graph with pruning and a refinement pass) → one fused surface (TSDF
//! along each point's sensor ray) → Taubin smoothing → the mesh's signed deviation from a
//! reference (on the twin: the true scene).
//!
//! Frames: every sweep is in the robot base frame, mm. Multiway maps sweep i into sweep 0's
//! frame; sweep 0 is posed by the calibrated cell like the others, so that frame is the base
//! frame up to sweep 0's own pose error, and the deviation is taken there without a fit.
//! When registration refuses (too little overlap, a start too far off), the sweeps are fused as
//! the cell posed them and the refusal is reported with its figures — never a silent pose.

use std::time::Instant;

use nalgebra::Isometry3;
use swath_cloud::PointCloud;
use swath_deviation::{deviation, deviation_stats, Deviation, DeviationStats};
use swath_mesh::{Creases, SignedMesh, TriMesh};
use swath_reconstruct::{fuse_tsdf, taubin_smooth, TaubinOptions, TsdfOptions};
use swath_register::{multiway, transformed, Multiway, MultiwayOptions};

use crate::error::Result;

/// The deviation tolerance the demo reports against, mm (5 × the profiler's noise σ).
pub const DEVIATION_TOLERANCE_MM: f64 = 0.1;

/// Vertices nearer than this to a crease of the reference are left out of the "away from
/// creases" figures (mm; issue 8's quality measure), where a fused surface rounds corners.
pub const CREASE_MARGIN_MM: f32 = 2.0;

/// An edge of the reference whose faces differ by more than this is a crease (degrees).
pub const CREASE_ANGLE_DEG: f64 = 20.0;

/// Parameters of [`reconstruct`]; the defaults are the steel-node pipeline's.
#[derive(Debug, Clone, Default)]
pub struct ReconstructOptions {
    /// Multiway registration of the voxelled sweeps (it voxels its inputs itself, at its own
    /// size, before registering them).
    pub multiway: MultiwayOptions,
    /// TSDF fusion of the registered voxelled sweeps.
    pub tsdf: TsdfOptions,
    /// Smoothing of the fused mesh.
    pub taubin: TaubinOptions,
}

/// Wall-clock seconds of each stage.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct ReconstructSeconds {
    /// Multiway registration.
    pub register: f64,
    /// TSDF fusion and surface extraction.
    pub fuse: f64,
    /// Taubin smoothing.
    pub smooth: f64,
    /// Signed deviation of the mesh's vertices from the reference.
    pub deviation: f64,
}

/// How the registration went.
#[derive(Debug, Clone)]
pub enum RegistrationOutcome {
    /// Every sweep registered: `reference_from_scan` per sweep, edges, RMS before and after.
    Registered(Multiway),
    /// Registration refused (the message carries its figures); the sweeps keep the cell's poses.
    Refused(String),
}

impl RegistrationOutcome {
    /// `reference_from_scan` of sweep `i` (identity when registration refused).
    pub fn pose(&self, i: usize) -> Isometry3<f64> {
        match self {
            Self::Registered(m) => m.reference_from_scan.get(i).copied().unwrap_or_else(Isometry3::identity),
            Self::Refused(_) => Isometry3::identity(),
        }
    }
}

/// What the reconstruction made.
#[derive(Debug, Clone)]
pub struct Reconstruction {
    /// The registration of the sweeps.
    pub registration: RegistrationOutcome,
    /// The fused, smoothed mesh (the first sweep's frame = base frame, mm).
    pub mesh: TriMesh,
    /// Signed deviation of every mesh vertex from the reference (positive outside), mm, at
    /// [`DEVIATION_TOLERANCE_MM`].
    pub deviation: Deviation,
    /// The statistics of the vertices more than [`CREASE_MARGIN_MM`] from a crease or boundary
    /// of the reference (`None` when no vertex is).
    pub away_from_creases: Option<DeviationStats>,
    /// Seconds per stage.
    pub seconds: ReconstructSeconds,
}

/// Registers the voxelled sweeps, fuses them into one mesh, smooths it and measures its
/// signed deviation from `reference` (a mesh in the base frame, mm).
pub fn reconstruct(voxelled: &[PointCloud], reference: &TriMesh, options: &ReconstructOptions) -> Result<Reconstruction> {
    let mut seconds = ReconstructSeconds::default();
    let t = Instant::now();
    let registration = match multiway(voxelled, &options.multiway) {
        Ok(result) => RegistrationOutcome::Registered(result),
        Err(refused) => RegistrationOutcome::Refused(refused.to_string()),
    };
    seconds.register = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let registered: Vec<PointCloud> = voxelled.iter().enumerate().map(|(i, cloud)| transformed(cloud, &registration.pose(i))).collect();
    let refs: Vec<&PointCloud> = registered.iter().collect();
    let fused = fuse_tsdf(&refs, &options.tsdf, &mut |_, _| {})?;
    seconds.fuse = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let mesh = taubin_smooth(&fused.mesh, &options.taubin)?;
    seconds.smooth = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let signed = SignedMesh::new(reference)?;
    let deviation = deviation(&mesh.vertices, &signed, DEVIATION_TOLERANCE_MM)?;
    let crease_distances = Creases::new(reference, CREASE_ANGLE_DEG)?.distances(&mesh.vertices);
    let away: Vec<f32> =
        deviation.distances.iter().zip(&crease_distances).filter(|(_, &c)| c > CREASE_MARGIN_MM).map(|(&d, _)| d).collect();
    let away_from_creases = deviation_stats(&away, DEVIATION_TOLERANCE_MM).ok();
    seconds.deviation = t.elapsed().as_secs_f64();
    Ok(Reconstruction { registration, mesh, deviation, away_from_creases, seconds })
}
