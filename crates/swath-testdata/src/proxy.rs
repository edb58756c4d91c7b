//! A TCP proxy a test can cut: what a dropped network looks like to one MQTT client while the
//! broker and every other client stay up (the embedded broker lives inside `swath serve`, so a
//! lost connection is the only outage its cell can have).
//!
//! ```no_run
//! # use swath_testdata::proxy::CutProxy;
//! let proxy = CutProxy::start("127.0.0.1:1883".parse().expect("addr")).expect("proxy");
//! // robot-sim --broker mqtt://127.0.0.1:<proxy.port()> …
//! proxy.cut(); // every connection closed, new ones refused
//! proxy.restore(); // connections go through again
//! ```

use std::io::{Read, Write};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::sync::{Arc, Mutex, PoisonError};

use crate::SupportError;

#[derive(Debug, Default)]
struct Links {
    down: bool,
    open: Vec<TcpStream>,
    accepted: usize,
}

/// A proxy on a free port of 127.0.0.1 to `upstream`; its threads end with the process.
#[derive(Debug)]
pub struct CutProxy {
    port: u16,
    links: Arc<Mutex<Links>>,
}

impl CutProxy {
    /// Listens on a free port and forwards every connection to `upstream` (connected when the
    /// client connects, so `upstream` may come up later).
    ///
    /// # Errors
    /// 127.0.0.1 cannot be bound.
    pub fn start(upstream: SocketAddr) -> Result<CutProxy, SupportError> {
        let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| SupportError::new(format!("proxy: cannot bind: {e}")))?;
        let port = listener.local_addr().map_err(|e| SupportError::new(format!("proxy: no address: {e}")))?.port();
        let links = Arc::new(Mutex::new(Links::default()));
        let shared = Arc::clone(&links);
        std::thread::spawn(move || {
            for client in listener.incoming().map_while(Result::ok) {
                let mut links = shared.lock().unwrap_or_else(PoisonError::into_inner);
                if links.down {
                    let _ = client.shutdown(Shutdown::Both);
                    continue;
                }
                let Ok(server) = TcpStream::connect(upstream) else {
                    let _ = client.shutdown(Shutdown::Both);
                    continue;
                };
                let _ = (client.set_nodelay(true), server.set_nodelay(true));
                let (Ok(c2), Ok(s2), Ok(c3), Ok(s3)) = (client.try_clone(), server.try_clone(), client.try_clone(), server.try_clone())
                else {
                    continue;
                };
                links.open.extend([c3, s3]);
                links.accepted += 1;
                forward(client, s2);
                forward(server, c2);
            }
        });
        Ok(CutProxy { port, links })
    }

    /// The port clients connect to.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// `mqtt://127.0.0.1:PORT` of the proxy.
    pub fn url(&self) -> String {
        format!("mqtt://127.0.0.1:{}", self.port)
    }

    /// Connections forwarded so far (a client that reconnected after a cut counts twice).
    pub fn connections(&self) -> usize {
        self.links.lock().unwrap_or_else(PoisonError::into_inner).accepted
    }

    /// Closes every forwarded connection and refuses new ones until [`CutProxy::restore`].
    pub fn cut(&self) {
        let mut links = self.links.lock().unwrap_or_else(PoisonError::into_inner);
        links.down = true;
        for s in links.open.drain(..) {
            let _ = s.shutdown(Shutdown::Both);
        }
    }

    /// Lets new connections through again.
    pub fn restore(&self) {
        self.links.lock().unwrap_or_else(PoisonError::into_inner).down = false;
    }
}

/// Copies `from` into `to` on a thread until either side closes.
fn forward(mut from: TcpStream, mut to: TcpStream) {
    std::thread::spawn(move || {
        let mut chunk = [0u8; 16 * 1024];
        while let Ok(n @ 1..) = from.read(&mut chunk) {
            if to.write_all(&chunk[..n]).is_err() {
                break;
            }
        }
        let _ = (to.shutdown(Shutdown::Both), from.shutdown(Shutdown::Both));
    });
}
