//! `swath fake hokuyo [--host ADDR] [--port P] [--scene NAME] [--pose X,Y,Z,A,B,C]`: a fake
//! sensor on its own protocol, backed by the twin (swath-fake, docs/devices.md). Glue only.

use std::net::{IpAddr, SocketAddr};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use swath_fake::clock::DeviceClock;
use swath_fake::hokuyo::{FakeHokuyo, TwinScans};
use swath_twin::{builtin_scene, nominal_base_from_lidar, LidarModel};

/// The fakes.
#[derive(Debug, clap::Subcommand)]
pub enum FakeCommand {
    /// A Hokuyo UHG-08LX-class range finder speaking SCIP 2.0 over TCP; its scans are the twin's.
    Hokuyo(HokuyoArgs),
}

/// Arguments of `swath fake hokuyo`.
#[derive(Debug, clap::Args)]
pub struct HokuyoArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: IpAddr,
    /// TCP port (10940 is Hokuyo's own; 0 = any free port, printed at start).
    #[arg(long, default_value_t = swath_devices::hokuyo::DEFAULT_PORT)]
    pub port: u16,
    /// The twin scene the fake looks at.
    #[arg(long, default_value = "double-hull")]
    pub scene: String,
    /// The sensor's pose in the scene, `base_from_sensor` as KUKA X,Y,Z,A,B,C (mm, degrees;
    /// sensor Z straight ahead, X left, Y up). Default on the double hull: its centre, 800 mm
    /// above the floor, the scan plane vertical across the block.
    #[arg(long, allow_hyphen_values = true)]
    pub pose: Option<String>,
    /// σ of the range noise, mm (the UHG-08LX model's 10 mm by default; 0 for exact ranges).
    #[arg(long, allow_hyphen_values = true)]
    pub noise_mm: Option<f64>,
    /// Seed of every random draw of the twin.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The device clock's reading at start, ms (to test the 24-bit wrap, e.g. 16777000).
    #[arg(long, default_value_t = 0)]
    pub clock_start_ms: u64,
}

/// Runs a fake.
pub fn run(command: &FakeCommand, json: bool) -> Result<()> {
    match command {
        FakeCommand::Hokuyo(args) => hokuyo(args, json),
    }
}

fn hokuyo(args: &HokuyoArgs, json: bool) -> Result<()> {
    let scene = builtin_scene(&args.scene).with_context(|| format!("scene '{}'", args.scene))?;
    let base_from_sensor = match (&args.pose, args.scene.as_str()) {
        (Some(text), _) => super::plan_gate::kuka_pose(text).context("--pose")?,
        (None, "double-hull") => nominal_base_from_lidar(),
        (None, other) => bail!("scene '{other}' has no default sensor pose: give --pose X,Y,Z,A,B,C (mm, degrees)"),
    };
    let mut lidar = LidarModel::hokuyo_uhg08lx().with_seed(args.seed);
    if let Some(noise) = args.noise_mm {
        if !(noise.is_finite() && noise >= 0.0) {
            bail!("--noise-mm must be a finite number ≥ 0, got {noise}");
        }
        lidar.range_noise_mm = noise;
    }
    let scans = TwinScans::new(scene, lidar, base_from_sensor)?;
    let params = scans.parameters();
    let listener = swath_fake::hokuyo::bind(SocketAddr::new(args.host, args.port))?;
    let addr = listener.local_addr().context("the listening address")?;
    let line = if json {
        serde_json::json!({"event": "listening", "device": "hokuyo", "addr": addr.to_string(), "port": addr.port(), "model": params.model, "steps": params.last_step - params.first_step + 1}).to_string()
    } else {
        format!(
            "swath fake hokuyo: SCIP 2.0 on {addr} ({}, {} steps, scene {})",
            params.model,
            params.last_step - params.first_step + 1,
            args.scene
        )
    };
    crate::output::emit(&format!("{line}\n"));
    let fake = FakeHokuyo { params, scans: Arc::new(scans), clock: DeviceClock::new(args.clock_start_ms) };
    Ok(swath_fake::hokuyo::serve(listener, Arc::new(fake), Arc::new(AtomicBool::new(false)))?)
}
