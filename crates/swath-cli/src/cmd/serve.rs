//! `swath serve`: the scanner device on an MQTT broker (embedded by default). Glue only: the
//! flags become [`swath_serve::process::ServeOptions`]; the device lives in swath-serve.

use std::net::SocketAddr;
use std::path::PathBuf;

use anyhow::{bail, Result};
use swath_serve::process::{BrokerChoice, Credentials, ServeOptions, SourceChoice};

use crate::cmd::inputs::load_cell;

/// Arguments of `swath serve`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Join this broker (mqtt://[user:pass@]HOST:PORT or mqtts://…) instead of starting the
    /// embedded one.
    #[arg(long, conflicts_with = "listen")]
    broker: Option<String>,
    /// Address of the embedded broker (localhost unless told otherwise; port 0 = any free port,
    /// printed at start).
    #[arg(long, default_value = "127.0.0.1:1883")]
    listen: SocketAddr,
    /// The scanner's id: its topics are `<ID>/cmd`, `<ID>/reply`, `<ID>/state`.
    #[arg(long, default_value = "scanner1")]
    scanner_id: String,
    /// The robot whose `<RID>/state` poses the profiles (and, simulated, whose
    /// `<RID>/sim/motion` the simulated profiler sees).
    #[arg(long, default_value = "robot1")]
    robot_id: String,
    /// The simulated profiler's scene: `steel-node` (ray cast, the part where the cell file puts
    /// it) or `synthetic` (no ray casting; for load tests).
    #[arg(long, default_value = "steel-node")]
    scene: String,
    /// Cell configuration (TOML, docs/cell.md); default for the steel node: cells/steel-node.toml.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Profiles per second of the simulated profiler.
    #[arg(long, default_value_t = 200.0)]
    profile_rate: f64,
    /// Samples per profile of the simulated profiler.
    #[arg(long, default_value_t = 800)]
    samples: usize,
    /// Latency of the robot states taken off their arrival time when they carry no `t`, ms.
    #[arg(long, default_value_t = 0.0)]
    latency_ms: f64,
    /// Serve the profiles of a recorded session instead of simulating them.
    #[arg(long)]
    replay: Option<PathBuf>,
    /// Save each capture as an MCAP session in this directory (`swath build` rebuilds it).
    #[arg(long)]
    record: Option<PathBuf>,
    /// Where captures that outgrow memory spill (default: a temporary directory).
    #[arg(long)]
    spill_dir: Option<PathBuf>,
    /// Cap of the spilled profiles, GB; reaching it stops the capture with an error.
    #[arg(long, default_value_t = 4.0)]
    disk_cap_gb: f64,
    /// Credentials toward the broker.
    #[command(flatten)]
    auth: BrokerAuth,
    /// Seed of the simulated profiler's noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Username, password and CA toward a broker (`swath serve` and `swath robot-sim`).
#[derive(Debug, clap::Args)]
pub struct BrokerAuth {
    /// Username toward the broker.
    #[arg(long)]
    username: Option<String>,
    /// Password toward the broker.
    #[arg(long)]
    password: Option<String>,
    /// CA certificate (PEM) of an mqtts:// broker.
    #[arg(long)]
    ca: Option<PathBuf>,
}

impl BrokerAuth {
    /// The credentials the device's link uses.
    pub fn credentials(&self) -> Credentials {
        Credentials { username: self.username.clone(), password: self.password.clone(), ca: self.ca.clone() }
    }
}

/// Runs `swath serve` until the process is stopped.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let broker = match &args.broker {
        Some(url) => BrokerChoice::External { url: url.clone() },
        None => BrokerChoice::Embedded { listen: args.listen },
    };
    let source = match (&args.replay, args.scene.as_str()) {
        (Some(path), _) => SourceChoice::Replay(path.clone()),
        (None, "synthetic") => SourceChoice::Synthetic,
        (None, "steel-node") => SourceChoice::SteelNode,
        (None, other) => bail!("--scene {other}: the simulated profiler knows steel-node and synthetic"),
    };
    if !(args.profile_rate > 0.0 && args.profile_rate.is_finite()) || args.samples == 0 {
        bail!("--profile-rate must be > 0 and --samples ≥ 1 (got {} and {})", args.profile_rate, args.samples);
    }
    if !(args.disk_cap_gb.is_finite() && args.disk_cap_gb > 0.0 && args.latency_ms.is_finite()) {
        bail!("--disk-cap-gb must be > 0 and --latency-ms finite");
    }
    let cell = match &args.cell {
        Some(path) => Some(load_cell(Some(path))?),
        None => None,
    };
    let options = ServeOptions {
        broker,
        credentials: args.auth.credentials(),
        scanner_id: args.scanner_id.clone(),
        robot_id: args.robot_id.clone(),
        source,
        cell,
        profile_rate_hz: args.profile_rate,
        samples: args.samples,
        latency_ms: args.latency_ms,
        record_dir: args.record.clone(),
        spill_dir: args.spill_dir.clone(),
        disk_cap_bytes: (args.disk_cap_gb * 1e9) as u64,
        seed: args.seed,
    };
    Ok(swath_serve::process::serve(&options, &mut |line| announce(line, json))?)
}

/// Prints the process's start-up line (human or JSON), flushed so a parent sees it at once.
pub fn announce(line: &swath_serve::process::Announcement, json: bool) {
    let text = if json { format!("{}\n", line.json()) } else { format!("{}\n", line.human()) };
    crate::output::emit(&text);
}
