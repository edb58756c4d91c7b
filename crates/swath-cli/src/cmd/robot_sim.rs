//! `swath robot-sim`: a simulated robot on an MQTT broker. Glue only: the flags become
//! [`swath_serve::process::RobotSimOptions`]; the device lives in swath-serve.

use std::path::PathBuf;

use anyhow::{bail, Result};
use swath_serve::process::RobotSimOptions;

use crate::cmd::serve::BrokerAuth;

use crate::cmd::inputs::load_cell;

/// Arguments of `swath robot-sim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The broker (mqtt://[user:pass@]HOST:PORT or mqtts://…).
    #[arg(long, default_value = "mqtt://127.0.0.1:1883")]
    broker: String,
    /// The robot's id: its topics are `<RID>/cmd`, `<RID>/reply`, `<RID>/state`, `<RID>/sim/motion`.
    #[arg(long, default_value = "robot1")]
    robot_id: String,
    /// Cell configuration (TOML, docs/cell.md): the home pose; default cells/steel-node.toml.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Robot states per second on `<RID>/state`.
    #[arg(long, default_value_t = 50.0)]
    rate_hz: f64,
    /// Latency of the state stream (publish time − sample time), ms.
    #[arg(long, default_value_t = 8.0)]
    latency_ms: f64,
    /// Jitter added to the latency (uniform 0..J), ms.
    #[arg(long, default_value_t = 2.0)]
    jitter_ms: f64,
    /// Leave `t` out of the states (the scanner then times them by arrival − its --latency-ms).
    #[arg(long)]
    no_source_time: bool,
    /// Credentials toward the broker.
    #[command(flatten)]
    auth: BrokerAuth,
    /// Seed of the jitter.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Runs `swath robot-sim` until the process is stopped.
pub fn run(args: &Args, json: bool) -> Result<()> {
    if !(args.rate_hz > 0.0 && args.rate_hz <= 1000.0) {
        bail!("--rate-hz must be in (0, 1000], got {}", args.rate_hz);
    }
    if !(args.latency_ms >= 0.0 && args.jitter_ms >= 0.0 && args.latency_ms.is_finite() && args.jitter_ms.is_finite()) {
        bail!("--latency-ms and --jitter-ms must be ≥ 0 (got {} and {})", args.latency_ms, args.jitter_ms);
    }
    let cell = match &args.cell {
        Some(path) => Some(load_cell(Some(path))?),
        None => None,
    };
    let options = RobotSimOptions {
        url: args.broker.clone(),
        credentials: args.auth.credentials(),
        robot_id: args.robot_id.clone(),
        cell,
        rate_hz: args.rate_hz,
        latency_ms: args.latency_ms,
        jitter_ms: args.jitter_ms,
        source_time: !args.no_source_time,
        seed: args.seed,
    };
    Ok(swath_serve::process::robot_sim(&options, &mut |line| crate::cmd::serve::announce(line, json))?)
}
