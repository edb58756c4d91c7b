//! [`Link`]: an MQTT client on its own thread that stays connected.
//!
//! * It reconnects forever (until the [`Link`] is dropped), waiting 100 ms after the first
//!   failure and doubling up to 1 s, so a broker that comes back is rejoined within ~1 s.
//! * On every ConnAck it subscribes to all of [`LinkConfig::subscriptions`] again (the broker may
//!   keep no session: the link connects with `clean_session`), and reports
//!   [`LinkEvent::Connected`] once the broker has acknowledged them.
//! * [`Link::publish`] never blocks: the message goes into a queue of [`LinkConfig::queue_capacity`]
//!   messages. While offline the queue keeps filling; after the reconnect it is sent in order.
//!   Publishes that were in flight when the connection dropped (sent but not acknowledged, QoS 1)
//!   are sent again first, so a QoS 1 stream arrives complete and in order across an outage (a
//!   message may arrive twice if its ack was lost — QoS 1 is "at least once"). rumqttc itself
//!   discards its unacknowledged publishes when the broker has no session for it; the link takes
//!   them out of rumqttc before that and puts them back after the re-subscription.
//! * A full queue refuses the publish with [`Error::QueueFull`] and counts it
//!   ([`LinkStats::dropped_full`]); nothing is dropped silently.
//! * Every incoming message carries its arrival stamp (Unix-epoch ns, system clock).

use crate::error::{Error, Result};
use crate::now_nanos;
use crate::protocol::MAX_PAYLOAD_BYTES;
use crate::url::{BrokerUrl, Scheme};
use rumqttc::{
    Client, ClientError, Connection, ConnectionError, Event, Incoming, MqttOptions, NetworkOptions, Outgoing, QoS, Request, Subscribe,
    SubscribeFilter, SubscribeReasonCode, TlsConfiguration, Transport,
};
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TrySendError};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// The first wait after a failed connection; it doubles up to [`MAX_BACKOFF`].
pub const MIN_BACKOFF: Duration = Duration::from_millis(100);
/// The longest wait between two connection attempts.
pub const MAX_BACKOFF: Duration = Duration::from_secs(1);
/// How long a dropped [`Link`] goes on sending what it had queued (when connected).
pub const DRAIN_TIMEOUT: Duration = Duration::from_secs(5);
/// QoS 1 publishes sent and not yet acknowledged at most (rumqttc's `inflight`).
pub const INFLIGHT: u16 = 100;

/// How to connect.
#[derive(Debug, Clone)]
pub struct LinkConfig {
    /// The broker (user and password in the URL are used unless `username` is set).
    pub url: BrokerUrl,
    /// The MQTT client id; unique per broker (a second client with the same id pushes the first off).
    pub client_id: String,
    /// Topic filters and their QoS, subscribed on every connection.
    pub subscriptions: Vec<(String, QoS)>,
    /// Keep-alive interval; a silent broker is noticed after ~1.5 of these (default 5 s).
    pub keep_alive: Duration,
    /// Outgoing messages that may wait (offline, or the broker slow), default 10 000; the
    /// publishes in flight at a disconnect (≤ 100) come on top.
    pub queue_capacity: usize,
    /// Incoming messages that may wait for the receiver, default 65 536; beyond that they are
    /// dropped and counted ([`LinkStats::dropped_incoming`]).
    pub incoming_capacity: usize,
    /// CA certificates (PEM) to trust for `mqtts://`; overrides the URL's `?ca=`; without either
    /// the system's roots are used.
    pub tls_ca: Option<PathBuf>,
    /// User name; overrides the URL's.
    pub username: Option<String>,
    /// Password; overrides the URL's.
    pub password: Option<String>,
    /// Largest packet sent or received, bytes (default 1 MiB + 4 kB: a payload of
    /// [`MAX_PAYLOAD_BYTES`] with its topic).
    pub max_packet_bytes: usize,
    /// How long one connection attempt may take (TCP, TLS, ConnAck), default 3 s.
    pub connect_timeout: Duration,
}

impl LinkConfig {
    /// A configuration with the defaults above and no subscriptions.
    pub fn new(url: BrokerUrl, client_id: impl Into<String>) -> LinkConfig {
        LinkConfig {
            url,
            client_id: client_id.into(),
            subscriptions: Vec::new(),
            keep_alive: Duration::from_secs(5),
            queue_capacity: 10_000,
            incoming_capacity: 65_536,
            tls_ca: None,
            username: None,
            password: None,
            max_packet_bytes: MAX_PAYLOAD_BYTES + 4096,
            connect_timeout: Duration::from_secs(3),
        }
    }

    /// Adds a subscription.
    pub fn subscribe(mut self, filter: impl Into<String>, qos: QoS) -> LinkConfig {
        self.subscriptions.push((filter.into(), qos));
        self
    }
}

/// What happens on the link, in order.
#[derive(Debug, Clone, PartialEq)]
pub enum LinkEvent {
    /// Connected and every subscription acknowledged (after every reconnect too).
    Connected,
    /// The connection was lost (or an attempt failed for a new reason); the link keeps trying.
    Disconnected {
        /// Why, as a sentence.
        reason: String,
    },
    /// A message on a subscribed topic.
    Message {
        /// Its topic.
        topic: String,
        /// Its payload.
        payload: Vec<u8>,
        /// When the link read it, Unix-epoch ns (system clock).
        arrival_nanos: i64,
    },
}

/// Counters of a link since it was made.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LinkStats {
    /// Connected now (subscriptions acknowledged).
    pub connected: bool,
    /// Successful connections after the first one.
    pub reconnects: u64,
    /// Publishes accepted by [`Link::publish`].
    pub published: u64,
    /// Of those, publishes accepted while offline (queued for the reconnect).
    pub queued_offline: u64,
    /// Publishes refused because the queue was full (and, if a connection keeps dropping before
    /// it can send them, the oldest kept publishes beyond `queue_capacity` + [`INFLIGHT`]).
    pub dropped_full: u64,
    /// QoS 1 publishes acknowledged by the broker.
    pub acked: u64,
    /// Publishes sent again after a reconnect (in flight when the connection dropped).
    pub resent: u64,
    /// Messages received.
    pub received: u64,
    /// Messages dropped because the receiver did not keep up.
    pub dropped_incoming: u64,
    /// Subscriptions the broker refused (e.g. by its ACL).
    pub refused_subscriptions: u64,
    /// The last connection error, as a sentence.
    pub last_error: Option<String>,
}

#[derive(Default)]
struct Counters {
    reconnects: AtomicU64,
    published: AtomicU64,
    queued_offline: AtomicU64,
    dropped_full: AtomicU64,
    acked: AtomicU64,
    resent: AtomicU64,
    received: AtomicU64,
    dropped_incoming: AtomicU64,
    refused_subscriptions: AtomicU64,
}

#[derive(Default)]
struct Shared {
    stop: AtomicBool,
    /// Set when the DISCONNECT could not be queued: stop without draining.
    abandon: AtomicBool,
    connected: Mutex<bool>,
    changed: Condvar,
    counters: Counters,
    last_error: Mutex<Option<String>>,
    /// Why the last attempt was refused for good (a ConnAck saying no, an untrusted
    /// certificate); cleared by the next ConnAck.
    refused: Mutex<Option<String>>,
}

/// What [`Link::wait_ready`] saw.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Ready {
    /// Connected, every subscription acknowledged.
    Connected,
    /// The broker answered and said no (bad user name or password, not authorised), or its
    /// certificate is not trusted: trying again will not help. The reason as a sentence.
    Refused(String),
    /// Neither within the timeout (no broker there yet, or no answer).
    TimedOut,
}

impl Shared {
    fn is_connected(&self) -> bool {
        self.connected.lock().map(|c| *c).unwrap_or(false)
    }

    fn set_connected(&self, value: bool) {
        if let Ok(mut c) = self.connected.lock() {
            *c = value;
        }
        self.changed.notify_all();
    }

    fn set_refused(&self, reason: Option<String>) {
        if let Ok(mut r) = self.refused.lock() {
            *r = reason;
        }
        self.changed.notify_all();
    }

    fn refused(&self) -> Option<String> {
        self.refused.lock().ok().and_then(|r| r.clone())
    }

    fn set_error(&self, error: String) {
        if let Ok(mut e) = self.last_error.lock() {
            *e = Some(error);
        }
    }
}

/// A connection to a broker that survives the broker going away (see the module docs).
/// Dropping it returns at once; its thread sends what is queued and a DISCONNECT when
/// connected (for up to [`DRAIN_TIMEOUT`]) and then stops; what is queued while offline is lost.
pub struct Link {
    client: Client,
    shared: Arc<Shared>,
    queue_capacity: usize,
}

impl Link {
    /// Starts the link's thread and returns at once; [`LinkEvent::Connected`] comes on the
    /// receiver when the broker has accepted it ([`Link::wait_connected`] waits for it).
    ///
    /// # Errors
    /// [`Error::BadConfig`] for an empty client id or a zero capacity, [`Error::CaFile`] /
    /// [`Error::Tls`] when TLS cannot be set up, [`Error::Io`] when the thread cannot start.
    /// An unreachable broker is not an error: the link keeps trying.
    pub fn connect(config: LinkConfig) -> Result<(Link, Receiver<LinkEvent>)> {
        if config.client_id.is_empty() {
            return Err(Error::BadConfig("the client id is empty".into()));
        }
        if config.queue_capacity == 0 || config.incoming_capacity == 0 {
            return Err(Error::BadConfig("queue capacities must be at least 1".into()));
        }
        let options = mqtt_options(&config)?;
        let (client, mut connection) = Client::new(options, config.queue_capacity);
        let mut network = NetworkOptions::new();
        network.set_connection_timeout(config.connect_timeout.as_secs().max(1));
        // Small messages at once: without it Nagle and delayed ACKs add ~40 ms a hop to a command's round trip.
        network.set_tcp_nodelay(true);
        connection.eventloop.set_network_options(network);
        let (events, receiver) = sync_channel(config.incoming_capacity);
        let shared = Arc::new(Shared::default());
        let driver = Driver {
            connection,
            shared: Arc::clone(&shared),
            events,
            subscriptions: config.subscriptions.clone(),
            authority: config.url.authority(),
            max_unacked: config.queue_capacity + usize::from(INFLIGHT),
        };
        std::thread::Builder::new().name(format!("mqtt-link-{}", config.client_id)).spawn(move || driver.run())?;
        Ok((Link { client, shared, queue_capacity: config.queue_capacity }, receiver))
    }

    /// Queues a message; it goes out in order, now or after the reconnect. Never blocks.
    ///
    /// # Errors
    /// [`Error::QueueFull`] when [`LinkConfig::queue_capacity`] messages are waiting (the message
    /// is dropped and counted), [`Error::Closed`] when the link's thread has stopped.
    pub fn publish(&self, topic: &str, payload: impl Into<Vec<u8>>, qos: QoS, retain: bool) -> Result<()> {
        let counters = &self.shared.counters;
        match self.client.try_publish(topic, qos, retain, payload.into()) {
            Ok(()) => {
                counters.published.fetch_add(1, Ordering::Relaxed);
                if !self.shared.is_connected() {
                    counters.queued_offline.fetch_add(1, Ordering::Relaxed);
                }
                Ok(())
            }
            Err(ClientError::TryRequest(Request::Publish(_)) | ClientError::Request(Request::Publish(_)))
                if !self.shared.stop.load(Ordering::Relaxed) =>
            {
                counters.dropped_full.fetch_add(1, Ordering::Relaxed);
                Err(Error::QueueFull { topic: topic.to_string(), capacity: self.queue_capacity })
            }
            Err(_) => Err(Error::Closed),
        }
    }

    /// True while connected with every subscription acknowledged.
    pub fn is_connected(&self) -> bool {
        self.shared.is_connected()
    }

    /// Waits until connected or `timeout` has passed; returns whether connected.
    pub fn wait_connected(&self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        let Ok(mut connected) = self.shared.connected.lock() else { return false };
        while !*connected {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            match self.shared.changed.wait_timeout(connected, left) {
                Ok((guard, _)) => connected = guard,
                Err(_) => return false,
            }
        }
        true
    }

    /// Waits until connected, refused for good, or `timeout` has passed: a wrong password
    /// ends the wait at the broker's ConnAck instead of at the timeout. The link keeps trying
    /// after a refusal (the broker's users may change) until it is dropped.
    pub fn wait_ready(&self, timeout: Duration) -> Ready {
        let deadline = Instant::now() + timeout;
        let Ok(mut connected) = self.shared.connected.lock() else { return Ready::TimedOut };
        loop {
            if *connected {
                return Ready::Connected;
            }
            if let Some(reason) = self.shared.refused() {
                return Ready::Refused(reason);
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ready::TimedOut;
            }
            match self.shared.changed.wait_timeout(connected, left) {
                Ok((guard, _)) => connected = guard,
                Err(_) => return Ready::TimedOut,
            }
        }
    }

    /// The counters.
    pub fn stats(&self) -> LinkStats {
        let c = &self.shared.counters;
        let get = |a: &AtomicU64| a.load(Ordering::Relaxed);
        LinkStats {
            connected: self.is_connected(),
            reconnects: get(&c.reconnects),
            published: get(&c.published),
            queued_offline: get(&c.queued_offline),
            dropped_full: get(&c.dropped_full),
            acked: get(&c.acked),
            resent: get(&c.resent),
            received: get(&c.received),
            dropped_incoming: get(&c.dropped_incoming),
            refused_subscriptions: get(&c.refused_subscriptions),
            last_error: self.shared.last_error.lock().ok().and_then(|e| e.clone()),
        }
    }
}

impl Drop for Link {
    fn drop(&mut self) {
        // The DISCONNECT goes out after what is already queued; the thread stops once it is sent.
        if self.client.try_disconnect().is_err() {
            self.shared.abandon.store(true, Ordering::Relaxed);
        }
        self.shared.stop.store(true, Ordering::Relaxed);
    }
}

/// The rumqttc options of a configuration.
fn mqtt_options(config: &LinkConfig) -> Result<MqttOptions> {
    let url = &config.url;
    // rumqttc joins host and port as "host:port": an IPv6 address needs its brackets.
    let host = if url.host.contains(':') { format!("[{}]", url.host) } else { url.host.clone() };
    let mut options = MqttOptions::new(config.client_id.clone(), host, url.port);
    options
        .set_keep_alive(config.keep_alive.max(Duration::from_secs(1)))
        .set_clean_session(true)
        .set_max_packet_size(config.max_packet_bytes, config.max_packet_bytes)
        .set_inflight(INFLIGHT)
        .set_pending_throttle(Duration::ZERO);
    let username = config.username.clone().or_else(|| url.username.clone());
    let password = if config.username.is_some() { config.password.clone() } else { url.password.clone() };
    if let Some(user) = username {
        options.set_credentials(user, password.unwrap_or_default());
    }
    if url.scheme == Scheme::Mqtts {
        if url.host.contains(':') {
            return Err(Error::BadConfig(format!(
                "mqtts:// to an IPv6 address ({}) is not supported (TLS needs a host name)",
                url.authority()
            )));
        }
        let ca = config.tls_ca.as_deref().or(url.ca.as_deref());
        options.set_transport(Transport::Tls(TlsConfiguration::Rustls(Arc::new(tls_config(ca)?))));
    }
    Ok(options)
}

/// A rustls client configuration with the ring provider, trusting `ca` (PEM) or the system's roots.
pub fn tls_config(ca: Option<&Path>) -> Result<rustls::ClientConfig> {
    use rustls::pki_types::{pem::PemObject, CertificateDer};
    let mut roots = rustls::RootCertStore::empty();
    match ca {
        Some(path) => {
            let ca_error = |reason: String| Error::CaFile { path: path.to_path_buf(), reason };
            let certs = CertificateDer::pem_file_iter(path).map_err(|e| ca_error(e.to_string()))?;
            for cert in certs {
                let cert = cert.map_err(|e| ca_error(e.to_string()))?;
                roots.add(cert).map_err(|e| ca_error(e.to_string()))?;
            }
            if roots.is_empty() {
                return Err(ca_error("no certificate in the file (PEM expected)".into()));
            }
        }
        None => {
            for cert in rustls_native_certs::load_native_certs().certs {
                let _ = roots.add(cert);
            }
            if roots.is_empty() {
                return Err(Error::Tls("no system CA certificates found: give the CA file (?ca=PATH or --ca)".into()));
            }
        }
    }
    // ring is deprecated in rustls 0.23.48+ only for lacking post-quantum key exchange; the
    // alternative (aws-lc) is a 90 s C build, kept out of the tree on purpose.
    #[allow(deprecated)]
    let provider = Arc::new(rustls::crypto::ring::default_provider());
    let config = rustls::ClientConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .map_err(|e| Error::Tls(e.to_string()))?
        .with_root_certificates(roots)
        .with_no_client_auth();
    Ok(config)
}

/// The link's thread: polls rumqttc, reconnects, re-subscribes, forwards events.
struct Driver {
    connection: Connection,
    shared: Arc<Shared>,
    events: SyncSender<LinkEvent>,
    subscriptions: Vec<(String, QoS)>,
    authority: String,
    /// Most publishes kept across a disconnect (a connection that keeps dropping before it can
    /// send them must not grow them without bound); beyond it the oldest are dropped and counted.
    max_unacked: usize,
}

impl Driver {
    fn run(mut self) {
        let mut backoff = MIN_BACKOFF;
        // Publishes taken out of rumqttc at a disconnect, to send again after the reconnect.
        let mut unacked: VecDeque<Request> = VecDeque::new();
        let mut connected_once = false;
        let mut awaiting_suback = false;
        let mut last_reported: Option<String> = None;
        let mut stopping_since: Option<Instant> = None;
        loop {
            // Dropped: while connected, go on until the DISCONNECT queued behind the last publish
            // is out (at most `DRAIN_TIMEOUT`); offline, stop at once.
            if self.shared.stop.load(Ordering::Relaxed) {
                let since = *stopping_since.get_or_insert_with(Instant::now);
                if !self.shared.is_connected() || self.shared.abandon.load(Ordering::Relaxed) || since.elapsed() > DRAIN_TIMEOUT {
                    break;
                }
            }
            let Ok(event) = self.connection.recv() else { break };
            match event {
                Ok(Event::Incoming(Incoming::ConnAck(_))) => {
                    backoff = MIN_BACKOFF;
                    self.shared.set_refused(None);
                    if connected_once {
                        self.shared.counters.reconnects.fetch_add(1, Ordering::Relaxed);
                    }
                    connected_once = true;
                    // The link sends unacknowledged publishes itself: after the subscriptions, in order.
                    let pending = &mut self.connection.eventloop.pending;
                    pending.clear();
                    if !self.subscriptions.is_empty() {
                        let filters = self.subscriptions.iter().map(|(f, q)| SubscribeFilter::new(f.clone(), *q));
                        pending.push_back(Request::Subscribe(Subscribe::new_many(filters)));
                        awaiting_suback = true;
                    }
                    self.shared.counters.resent.fetch_add(unacked.len() as u64, Ordering::Relaxed);
                    pending.extend(unacked.drain(..));
                    if !awaiting_suback {
                        self.now_connected(&mut last_reported);
                    }
                }
                Ok(Event::Incoming(Incoming::SubAck(ack))) if awaiting_suback => {
                    awaiting_suback = false;
                    let refused = ack.return_codes.iter().filter(|c| matches!(c, SubscribeReasonCode::Failure)).count();
                    if refused > 0 {
                        self.shared.counters.refused_subscriptions.fetch_add(refused as u64, Ordering::Relaxed);
                        self.shared.set_error(format!("the broker refused {refused} subscription(s)"));
                    }
                    self.now_connected(&mut last_reported);
                }
                Ok(Event::Incoming(Incoming::Publish(publish))) => {
                    let arrival_nanos = now_nanos();
                    self.shared.counters.received.fetch_add(1, Ordering::Relaxed);
                    let message = LinkEvent::Message { topic: publish.topic.clone(), payload: publish.payload.to_vec(), arrival_nanos };
                    if let Err(TrySendError::Full(_)) = self.events.try_send(message) {
                        self.shared.counters.dropped_incoming.fetch_add(1, Ordering::Relaxed);
                    }
                }
                Ok(Event::Incoming(Incoming::PubAck(_))) => {
                    self.shared.counters.acked.fetch_add(1, Ordering::Relaxed);
                }
                // After the DISCONNECT, read until the broker closes: closing a socket with unread
                // acks in it would reset the connection and lose the last publishes at the broker.
                Ok(Event::Outgoing(Outgoing::Disconnect)) => {}
                Ok(_) => {}
                Err(error) => {
                    // rumqttc has moved what was unacknowledged or still queued into `pending`
                    // (when the connection had been up); keep the publishes, in order.
                    let pending = &mut self.connection.eventloop.pending;
                    unacked.extend(pending.drain(..).filter(|r| matches!(r, Request::Publish(_))));
                    if unacked.len() > self.max_unacked {
                        let excess = unacked.len() - self.max_unacked;
                        unacked.drain(..excess);
                        self.shared.counters.dropped_full.fetch_add(excess as u64, Ordering::Relaxed);
                        self.shared.set_error(format!("{excess} queued publishes dropped: the connection keeps dropping"));
                    }
                    awaiting_suback = false;
                    let reason = describe(&error, &self.authority);
                    self.shared.set_error(reason.clone());
                    if is_refusal(&error) {
                        self.shared.set_refused(Some(reason.clone()));
                    }
                    let was_connected = self.shared.is_connected();
                    self.shared.set_connected(false);
                    if was_connected || last_reported.as_ref() != Some(&reason) {
                        let _ = self.events.try_send(LinkEvent::Disconnected { reason: reason.clone() });
                        last_reported = Some(reason);
                    }
                    if self.shared.stop.load(Ordering::Relaxed) {
                        break;
                    }
                    self.sleep(backoff);
                    backoff = (backoff * 2).min(MAX_BACKOFF);
                }
            }
        }
        self.shared.set_connected(false);
    }

    fn now_connected(&self, last_reported: &mut Option<String>) {
        *last_reported = None;
        self.shared.set_connected(true);
        let _ = self.events.try_send(LinkEvent::Connected);
    }

    /// Sleeps, waking early when the link is dropped.
    fn sleep(&self, total: Duration) {
        let end = Instant::now() + total;
        while !self.shared.stop.load(Ordering::Relaxed) {
            let left = end.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            std::thread::sleep(left.min(Duration::from_millis(20)));
        }
    }
}

/// Is `error` a definite no: the broker's ConnAck refusing the client (bad credentials, not
/// authorised, …) or the broker's certificate not trusted? Network errors are not.
fn is_refusal(error: &ConnectionError) -> bool {
    let untrusted = |e: &rustls::Error| matches!(e, rustls::Error::InvalidCertificate(_) | rustls::Error::NoCertificatesPresented);
    match error {
        ConnectionError::ConnectionRefused(_) => true,
        ConnectionError::Tls(rumqttc::TlsError::TLS(e)) => untrusted(e),
        ConnectionError::Tls(rumqttc::TlsError::Io(e)) | ConnectionError::Io(e) => {
            e.get_ref().and_then(|inner| inner.downcast_ref::<rustls::Error>()).is_some_and(untrusted)
        }
        _ => false,
    }
}

/// A connection error as a sentence.
fn describe(error: &ConnectionError, authority: &str) -> String {
    match error {
        ConnectionError::ConnectionRefused(code) => format!("broker {authority} refused the connection: {code:?}"),
        ConnectionError::NetworkTimeout => format!("no answer from broker {authority} (timeout)"),
        other => format!("broker {authority}: {other}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_configurations_are_refused() {
        let url = BrokerUrl::parse("mqtt://127.0.0.1:1").unwrap();
        assert!(matches!(Link::connect(LinkConfig::new(url.clone(), "")), Err(Error::BadConfig(_))));
        let config = LinkConfig { queue_capacity: 0, ..LinkConfig::new(url, "x") };
        assert!(matches!(Link::connect(config), Err(Error::BadConfig(_))));
        let v6 = BrokerUrl::parse("mqtts://[::1]:8883").unwrap();
        assert!(matches!(Link::connect(LinkConfig::new(v6, "x")), Err(Error::BadConfig(_))));
    }

    #[test]
    fn a_missing_or_empty_ca_file_is_a_clear_error() {
        let missing = tls_config(Some(Path::new("/nonexistent/ca.pem"))).unwrap_err();
        assert!(matches!(&missing, Error::CaFile { .. }) && missing.to_string().contains("/nonexistent/ca.pem"), "{missing}");
        let dir = std::env::temp_dir().join(format!("swath-mqtt-ca-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let empty = dir.join("empty.pem");
        std::fs::write(&empty, "not a certificate\n").unwrap();
        let e = tls_config(Some(&empty)).unwrap_err();
        assert!(e.to_string().contains("no certificate"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_full_queue_refuses_and_counts() {
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let url = BrokerUrl::parse(&format!("mqtt://127.0.0.1:{port}")).unwrap();
        let (link, _events) = Link::connect(LinkConfig { queue_capacity: 3, ..LinkConfig::new(url, "full") }).unwrap();
        for i in 0..3 {
            link.publish("a/b", vec![i], QoS::AtLeastOnce, false).unwrap();
        }
        let e = link.publish("a/b", vec![3], QoS::AtLeastOnce, false).unwrap_err();
        assert!(matches!(&e, Error::QueueFull { capacity: 3, topic } if topic == "a/b"), "{e}");
        let stats = link.stats();
        assert_eq!((stats.published, stats.queued_offline, stats.dropped_full), (3, 3, 1));
    }

    #[test]
    fn an_unreachable_broker_is_reported_and_retried() {
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let url = BrokerUrl::parse(&format!("mqtt://127.0.0.1:{port}")).unwrap();
        let (link, events) = Link::connect(LinkConfig::new(url, "unreachable")).unwrap();
        match events.recv_timeout(Duration::from_secs(5)).unwrap() {
            LinkEvent::Disconnected { reason } => assert!(reason.contains(&format!("127.0.0.1:{port}")), "{reason}"),
            other => panic!("{other:?}"),
        }
        assert!(!link.wait_connected(Duration::from_millis(300)));
        link.publish("a/b", b"queued".to_vec(), QoS::AtLeastOnce, false).unwrap();
        let stats = link.stats();
        assert_eq!((stats.published, stats.queued_offline, stats.connected), (1, 1, false));
        assert!(stats.last_error.is_some());
    }
}
