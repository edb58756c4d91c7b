//! Test helpers: an embedded broker on a free port, a TCP proxy that can be cut, event waits.
#![allow(dead_code, missing_docs, clippy::unwrap_used)]

use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use swath_mqtt::{BrokerUrl, EmbeddedBroker, Link, LinkConfig, LinkEvent, QoS};

/// A broker on 127.0.0.1 and a free port.
pub fn broker() -> EmbeddedBroker {
    EmbeddedBroker::start("127.0.0.1:0".parse().unwrap()).unwrap()
}

pub fn url_of(addr: SocketAddr) -> BrokerUrl {
    BrokerUrl::parse(&format!("mqtt://{addr}")).unwrap()
}

/// A link to `addr` subscribed to `subs`, connected (panics after 5 s).
pub fn link(addr: SocketAddr, id: &str, subs: &[&str]) -> (Link, std::sync::mpsc::Receiver<LinkEvent>) {
    let mut config = LinkConfig::new(url_of(addr), id);
    for s in subs {
        config = config.subscribe(*s, QoS::AtLeastOnce);
    }
    let (link, events) = Link::connect(config).unwrap();
    assert!(link.wait_connected(Duration::from_secs(5)), "{id} did not connect to {addr}");
    (link, events)
}

/// The next message (skipping connection events) within `timeout`.
pub fn next_message(events: &std::sync::mpsc::Receiver<LinkEvent>, timeout: Duration) -> Option<(String, Vec<u8>, i64)> {
    let deadline = Instant::now() + timeout;
    loop {
        let left = deadline.checked_duration_since(Instant::now())?;
        match events.recv_timeout(left).ok()? {
            LinkEvent::Message { topic, payload, arrival_nanos } => return Some((topic, payload, arrival_nanos)),
            _ => continue,
        }
    }
}

/// Waits for an event matching `want` within `timeout`; the events before it are returned too.
pub fn wait_for(
    events: &std::sync::mpsc::Receiver<LinkEvent>,
    timeout: Duration,
    want: impl Fn(&LinkEvent) -> bool,
) -> Option<(LinkEvent, Vec<LinkEvent>)> {
    let deadline = Instant::now() + timeout;
    let mut before = Vec::new();
    loop {
        let left = deadline.checked_duration_since(Instant::now())?;
        let event = events.recv_timeout(left).ok()?;
        if want(&event) {
            return Some((event, before));
        }
        before.push(event);
    }
}

#[derive(Default)]
struct ProxyState {
    down: bool,
    open: Vec<TcpStream>,
}

/// A TCP proxy to `upstream` on a free port: `cut()` closes every connection and refuses new
/// ones (what a broker restart or a dropped network looks like to a client), `restore()` lets
/// connections through again.
pub struct Proxy {
    pub addr: SocketAddr,
    state: Arc<Mutex<ProxyState>>,
    /// Set while the proxy holds every byte back (a stalled network: nothing is lost yet,
    /// nothing arrives, no acknowledgement comes back).
    stalled: Arc<AtomicBool>,
}

impl Proxy {
    pub fn start(upstream: SocketAddr) -> Proxy {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let addr = listener.local_addr().unwrap();
        let state = Arc::new(Mutex::new(ProxyState::default()));
        let shared = Arc::clone(&state);
        let stalled = Arc::new(AtomicBool::new(false));
        let hold = Arc::clone(&stalled);
        std::thread::spawn(move || {
            for client in listener.incoming() {
                let Ok(client) = client else { continue };
                let mut state = shared.lock().unwrap();
                if state.down {
                    let _ = client.shutdown(Shutdown::Both);
                    continue;
                }
                let Ok(server) = TcpStream::connect(upstream) else { continue };
                let _ = (client.set_nodelay(true), server.set_nodelay(true));
                state.open.push(client.try_clone().unwrap());
                state.open.push(server.try_clone().unwrap());
                pipe(client.try_clone().unwrap(), server.try_clone().unwrap(), Arc::clone(&hold));
                pipe(server, client, Arc::clone(&hold));
            }
        });
        Proxy { addr, state, stalled }
    }

    pub fn cut(&self) {
        let mut state = self.state.lock().unwrap();
        state.down = true;
        for s in state.open.drain(..) {
            let _ = s.shutdown(Shutdown::Both);
        }
    }

    pub fn restore(&self) {
        self.state.lock().unwrap().down = false;
        self.stalled.store(false, Ordering::SeqCst);
    }

    /// Holds every byte back until `restore`.
    pub fn stall(&self) {
        self.stalled.store(true, Ordering::SeqCst);
    }
}

fn pipe(mut from: TcpStream, mut to: TcpStream, stalled: Arc<AtomicBool>) {
    use std::io::{Read, Write};
    std::thread::spawn(move || {
        let mut buffer = [0u8; 16 * 1024];
        loop {
            let n = match from.read(&mut buffer) {
                Ok(0) | Err(_) => break,
                Ok(n) => n,
            };
            // Stalled: the chunk is held (and dropped with the connection when it is cut).
            while stalled.load(Ordering::SeqCst) {
                std::thread::sleep(Duration::from_millis(2));
            }
            if to.write_all(&buffer[..n]).is_err() {
                break;
            }
        }
        let _ = to.shutdown(Shutdown::Both);
        let _ = from.shutdown(Shutdown::Both);
    });
}
