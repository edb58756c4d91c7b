//! What the processes are told (from the command line), and what they announce at start.

use std::net::SocketAddr;
use std::path::PathBuf;

use serde_json::json;
use swath_cell::CellConfig;

/// Which broker the scanner uses.
#[derive(Debug, Clone, PartialEq)]
pub enum BrokerChoice {
    /// Start the embedded broker on this address (127.0.0.1 unless told otherwise; port 0 =
    /// any free port) and join it.
    Embedded {
        /// Listen address.
        listen: SocketAddr,
    },
    /// Join an external broker, `mqtt://[user:pass@]HOST:PORT` or `mqtts://…`.
    External {
        /// Its URL.
        url: String,
    },
}

/// Credentials toward an external broker.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Credentials {
    /// Username (overrides one in the URL).
    pub username: Option<String>,
    /// Password (overrides one in the URL).
    pub password: Option<String>,
    /// CA certificate (PEM) for `mqtts://`.
    pub ca: Option<PathBuf>,
}

/// Where the scanner's profiles come from.
#[derive(Debug, Clone, PartialEq)]
pub enum SourceChoice {
    /// The simulated profiler over the twin's steel node, seeing the robot's true motion
    /// (`<robot>/sim/motion`).
    SteelNode,
    /// The synthetic profiler (no ray casting; a flat line at the stand-off), for load tests.
    Synthetic,
    /// A recorded session's profiles, restamped to now and served at their recorded pace.
    Replay(PathBuf),
}

/// Settings of `swath serve`.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// The broker.
    pub broker: BrokerChoice,
    /// Credentials toward an external broker.
    pub credentials: Credentials,
    /// Scanner id (topic prefix).
    pub scanner_id: String,
    /// Robot id whose `<robot>/state` poses the profiles.
    pub robot_id: String,
    /// Profile source.
    pub source: SourceChoice,
    /// The cell (default for the steel node: `cells/steel-node.toml` as swath-simcell reads it).
    pub cell: Option<CellConfig>,
    /// Profiles per second of a simulated profiler.
    pub profile_rate_hz: f64,
    /// Samples per profile of a simulated profiler.
    pub samples: usize,
    /// Latency taken off the arrival of robot states without `t`, ms.
    pub latency_ms: f64,
    /// `--record DIR`: each capture saved as an MCAP session.
    pub record_dir: Option<PathBuf>,
    /// Spill directory (default: a temporary one).
    pub spill_dir: Option<PathBuf>,
    /// Cap of the spilled bytes.
    pub disk_cap_bytes: u64,
    /// Seed of the simulated noise.
    pub seed: u64,
}

/// Settings of `swath robot-sim`.
#[derive(Debug, Clone)]
pub struct RobotSimOptions {
    /// The broker's URL.
    pub url: String,
    /// Credentials.
    pub credentials: Credentials,
    /// Robot id (topic prefix).
    pub robot_id: String,
    /// The cell (its home pose; default `cells/steel-node.toml`).
    pub cell: Option<CellConfig>,
    /// States per second.
    pub rate_hz: f64,
    /// Latency of the states, ms.
    pub latency_ms: f64,
    /// Jitter of the latency, ms.
    pub jitter_ms: f64,
    /// Whether states carry `t` (and `seq`).
    pub source_time: bool,
    /// Seed of the jitter.
    pub seed: u64,
}

/// The line a process prints once it is on the broker (tests read the broker's URL from it).
#[derive(Debug, Clone, PartialEq)]
pub struct Announcement {
    /// `"serve"` or `"robot-sim"`.
    pub process: &'static str,
    /// The device id.
    pub id: String,
    /// The broker's URL as joined (with the real port when the embedded one was asked for port 0).
    pub broker: String,
    /// True when the broker is the embedded one.
    pub embedded: bool,
}

impl Announcement {
    /// One human line.
    pub fn human(&self) -> String {
        let kind = if self.embedded { " (embedded broker)" } else { "" };
        format!("swath {}: {} on {}{kind}", self.process, self.id, self.broker)
    }

    /// One JSON line.
    pub fn json(&self) -> serde_json::Value {
        json!({"process": self.process, "id": self.id, "broker": self.broker, "embedded": self.embedded})
    }
}
