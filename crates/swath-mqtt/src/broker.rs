//! [`EmbeddedBroker`]: rumqttd inside the process, so one machine needs nothing else.
//!
//! rumqttd has no shutdown: the broker lives as long as the process (tests use a fresh port
//! each). It speaks MQTT 3.1.1 on one TCP listener, 127.0.0.1 unless told otherwise, keeps
//! retained messages, and accepts any client unless users are given.

use crate::error::{Error, Result};
use crate::protocol::MAX_PAYLOAD_BYTES;
use rumqttd::{Broker, Config, ConnectionSettings, RouterConfig, ServerSettings};
use std::collections::HashMap;
use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr, TcpListener, TcpStream};
use std::time::{Duration, Instant};

/// How long [`EmbeddedBroker::start`] waits for the port to accept connections.
pub const START_TIMEOUT: Duration = Duration::from_secs(10);

/// Bytes of one segment of rumqttd's in-memory log of a subscription filter. rumqttd keeps
/// every message published on a filter in that log until [`LOG_SEGMENTS`] segments are full,
/// then drops the oldest segment: the log is all the broker's memory per filter, so it is
/// kept small (with 100 MB × 10 segments, the setting before, `swath serve`'s RSS grew by the
/// robot's 50 Hz states, ~0.8 MB every 30 s, for hours). 256 KiB × 4 is over a minute of
/// 50 Hz robot states; a subscriber that falls further behind than that skips to the oldest
/// message kept (rumqttd warns "jumping to head").
pub const LOG_SEGMENT_BYTES: usize = 256 * 1024;

/// Segments in a filter's log (the active one included): a filter's log holds at most
/// `LOG_SEGMENTS × (LOG_SEGMENT_BYTES + one message)` bytes.
pub const LOG_SEGMENTS: usize = 4;

/// A running embedded broker.
#[derive(Debug)]
pub struct EmbeddedBroker {
    addr: SocketAddr,
}

impl EmbeddedBroker {
    /// Starts a broker listening on `addr` (port 0: a free port the OS picks) that accepts any
    /// client, and returns once the port accepts connections.
    ///
    /// # Errors
    /// [`Error::Broker`] when the address is in use or cannot be bound, or the broker does not
    /// accept connections within [`START_TIMEOUT`].
    pub fn start(addr: SocketAddr) -> Result<EmbeddedBroker> {
        EmbeddedBroker::start_with_users(addr, &[])
    }

    /// As [`EmbeddedBroker::start`], accepting only the given `(user, password)` pairs (none:
    /// anyone).
    ///
    /// # Errors
    /// As [`EmbeddedBroker::start`].
    pub fn start_with_users(addr: SocketAddr, users: &[(String, String)]) -> Result<EmbeddedBroker> {
        let broker_error = |reason: String| Error::Broker { addr, reason };
        // rumqttd reports a failed bind only in its log: bind here first (and learn port 0's port).
        let probe = TcpListener::bind(addr).map_err(|e| broker_error(format!("cannot listen: {e}")))?;
        let addr = probe.local_addr()?;
        drop(probe);
        let auth = (!users.is_empty()).then(|| users.iter().cloned().collect::<HashMap<_, _>>());
        let mut broker = Broker::new(config(addr, auth));
        let thread =
            std::thread::Builder::new().name(format!("mqtt-broker-{addr}")).spawn(move || broker.start().map_err(|e| e.to_string()))?;
        let target = reachable(addr);
        let deadline = Instant::now() + START_TIMEOUT;
        loop {
            if TcpStream::connect_timeout(&target, Duration::from_millis(200)).is_ok() {
                return Ok(EmbeddedBroker { addr });
            }
            if thread.is_finished() {
                let reason = match thread.join() {
                    Ok(Err(e)) => format!("the broker stopped: {e}"),
                    _ => "the broker stopped (address in use?)".to_string(),
                };
                return Err(Error::Broker { addr, reason });
            }
            if Instant::now() > deadline {
                return Err(Error::Broker { addr, reason: format!("not accepting connections after {START_TIMEOUT:?}") });
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    /// The address it listens on (with the real port when started on port 0).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// `mqtt://HOST:PORT` of this broker, for [`crate::BrokerUrl::parse`] (a wildcard listen
    /// address gives the loopback address).
    pub fn url(&self) -> String {
        match reachable(self.addr) {
            SocketAddr::V4(a) => format!("mqtt://{a}"),
            SocketAddr::V6(a) => format!("mqtt://[{}]:{}", a.ip(), a.port()),
        }
    }
}

/// Where to connect to reach a listener on `addr` (0.0.0.0 / :: → loopback).
fn reachable(addr: SocketAddr) -> SocketAddr {
    match addr.ip() {
        IpAddr::V4(ip) if ip.is_unspecified() => SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), addr.port()),
        IpAddr::V6(ip) if ip.is_unspecified() => SocketAddr::new(IpAddr::V6(Ipv6Addr::LOCALHOST), addr.port()),
        _ => addr,
    }
}

/// The broker configuration; every field set (rumqttd's `RouterConfig::default()` is all zeros).
fn config(addr: SocketAddr, auth: Option<HashMap<String, String>>) -> Config {
    let router = RouterConfig {
        max_connections: 10_010,
        max_outgoing_packet_count: 200,
        max_segment_size: LOG_SEGMENT_BYTES,
        max_segment_count: LOG_SEGMENTS,
        custom_segment: None,
        initialized_filters: None,
        shared_subscriptions_strategy: Default::default(),
    };
    let connections = ConnectionSettings {
        connection_timeout_ms: 60_000,
        max_payload_size: MAX_PAYLOAD_BYTES + 4096,
        max_inflight_count: 100,
        auth,
        external_auth: None,
        dynamic_filters: true,
    };
    let server = ServerSettings { name: "v4-embedded".to_string(), listen: addr, tls: None, next_connection_delay_ms: 1, connections };
    Config {
        id: 0,
        router,
        v4: Some(HashMap::from([("1".to_string(), server)])),
        v5: None,
        ws: None,
        cluster: None,
        console: None,
        bridge: None,
        prometheus: None,
        metrics: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_a_free_port_and_refuses_a_taken_one() {
        let broker = EmbeddedBroker::start("127.0.0.1:0".parse().unwrap()).unwrap();
        assert_ne!(broker.addr().port(), 0);
        assert!(TcpStream::connect(broker.addr()).is_ok());
        assert_eq!(broker.url(), format!("mqtt://127.0.0.1:{}", broker.addr().port()));
        let again = EmbeddedBroker::start(broker.addr()).unwrap_err();
        assert!(again.to_string().contains("cannot listen"), "{again}");
    }
}
