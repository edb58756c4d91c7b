//! `swath modbus serve --measurement M.json [--port 5020] [--bind 127.0.0.1]`: the latest part
//! measurement as a Modbus TCP server for the ceramic cell's robot (swath-modbus,
//! docs/modbus.md). Glue only.

use std::net::{IpAddr, SocketAddr};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{bail, Result};
use swath_modbus::map::DEFAULT_RIM_POINTS;
use swath_modbus::{Event, ServeOptions};

/// The Modbus commands.
#[derive(Debug, clap::Subcommand)]
pub enum ModbusCommand {
    /// Serve the latest part measurement (centre, rim, rim height) in holding registers, with a
    /// job counter and a new-part handshake; the file is re-read when it changes.
    Serve(ServeArgs),
}

/// Arguments of `swath modbus serve`.
#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// What `swath measure part --json` printed: one part, or `{"parts": [...]}`.
    #[arg(long)]
    pub measurement: PathBuf,
    /// TCP port (502 is Modbus's own; 0 = any free port, printed at start).
    #[arg(long, default_value_t = 5020)]
    pub port: u16,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Which part of a `{"parts": [...]}` file, from 1 (default: the first that is not the board).
    #[arg(long)]
    pub part: Option<usize>,
    /// Rim points in the map: the border resampled by arc length to this count.
    #[arg(long, default_value_t = DEFAULT_RIM_POINTS)]
    pub rim_points: usize,
    /// How often the file is looked at for a new measurement, ms.
    #[arg(long, default_value_t = 200)]
    pub watch_ms: u64,
}

/// Runs a Modbus command.
pub fn run(command: &ModbusCommand, json: bool) -> Result<()> {
    match command {
        ModbusCommand::Serve(args) => serve(args, json),
    }
}

fn serve(args: &ServeArgs, json: bool) -> Result<()> {
    if args.watch_ms == 0 {
        bail!("--watch-ms must be ≥ 1");
    }
    let options = ServeOptions {
        bind: SocketAddr::new(args.bind, args.port),
        measurement: args.measurement.clone(),
        part: args.part,
        rim_points: args.rim_points,
        poll: Duration::from_millis(args.watch_ms),
    };
    Ok(swath_modbus::serve(&options, Arc::new(move |event: &Event| report(event, json)))?)
}

/// One line per event, flushed so a parent process sees it at once: JSON with `--json`.
fn report(event: &Event, json: bool) {
    let line = match (event, json) {
        (Event::Listening { addr, rim_points }, true) => {
            serde_json::json!({ "event": "listening", "addr": addr.to_string(), "port": addr.port(), "rim_points": rim_points, "job": 1 })
                .to_string()
        }
        (Event::Listening { addr, rim_points }, false) => {
            format!("swath modbus: listening on {addr} ({rim_points} rim points), job 1 published")
        }
        (Event::Measurement { sequence, job, pending }, true) => {
            serde_json::json!({ "event": "measurement", "sequence": sequence, "job": job, "pending": pending }).to_string()
        }
        (Event::Measurement { sequence, job, pending: true }, false) => {
            format!("swath modbus: measurement {sequence} waits for the robot to acknowledge job {job}")
        }
        (Event::Measurement { sequence, job, pending: false }, false) => {
            format!("swath modbus: measurement {sequence} published as job {job}")
        }
        (Event::ConnectionError { error }, true) => serde_json::json!({ "event": "connection_error", "error": error }).to_string(),
        (Event::ConnectionError { error }, false) => format!("swath modbus: {error}"),
        (Event::Rejected { error }, true) => serde_json::json!({ "event": "rejected", "error": error }).to_string(),
        (Event::Rejected { error }, false) => format!("swath modbus: measurement ignored, the last good one stays: {error}"),
    };
    crate::output::emit(&format!("{line}\n"));
}
