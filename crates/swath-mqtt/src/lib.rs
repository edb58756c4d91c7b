//! swath-mqtt: the MQTT layer of the networked cell (docs/mqtt.md).
//!
//! * [`protocol`] — the JSON payloads: robot state, commands, replies, device state.
//! * [`BrokerUrl`] — `mqtt://[user:pass@]host[:port]` and `mqtts://…`.
//! * [`Link`] — a client on its own thread that reconnects forever, re-subscribes on every
//!   connection, queues publishes while offline and stamps every message's arrival.
//! * [`EmbeddedBroker`] — rumqttd in the process, on localhost by default.
//! * [`topics`] — topic names and their QoS / retain choices.
//!
//! Stamps are Unix-epoch nanoseconds from the system clock ([`now_nanos`]).

pub mod broker;
pub mod error;
pub mod link;
pub mod protocol;
pub mod topics;
pub mod url;

pub use broker::EmbeddedBroker;
pub use error::{Error, PayloadError, Result};
pub use link::{Link, LinkConfig, LinkEvent, LinkStats, Ready};
pub use rumqttc::QoS;
pub use url::{BrokerUrl, Scheme};

/// The system clock as Unix-epoch nanoseconds (0 if the clock is before 1970).
pub fn now_nanos() -> i64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| i64::try_from(d.as_nanos()).unwrap_or(i64::MAX))
}
