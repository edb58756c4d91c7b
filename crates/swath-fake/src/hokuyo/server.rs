//! The fake's TCP edge: one thread per connection, each with its own [`Session`] over the one
//! device clock and the one source of scans.

use std::io::{ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use swath_devices::hokuyo::frame::take_request_line;
use swath_devices::hokuyo::params::SensorParameters;

use crate::clock::DeviceClock;
use crate::hokuyo::session::{Scans, Session};
use crate::{Error, Result};

/// A fake Hokuyo: its parameters, its scans and its clock.
pub struct FakeHokuyo {
    /// What `PP` reports.
    pub params: SensorParameters,
    /// Where scans come from.
    pub scans: Arc<dyn Scans>,
    /// The device clock (shared by every connection).
    pub clock: DeviceClock,
}

/// The longest request line kept while waiting for its end, bytes (SCIP's longest is ~32).
const MAX_REQUEST_BYTES: usize = 1024;

/// Binds `addr`; the returned listener's `local_addr` is where the fake listens.
pub fn bind(addr: SocketAddr) -> Result<TcpListener> {
    TcpListener::bind(addr).map_err(|source| Error::Io { context: format!("binding {addr}"), source })
}

/// Serves connections on `listener` until `stop` is set (checked every 50 ms).
pub fn serve(listener: TcpListener, fake: Arc<FakeHokuyo>, stop: Arc<AtomicBool>) -> Result<()> {
    listener.set_nonblocking(true).map_err(|source| Error::Io { context: "listening".into(), source })?;
    while !stop.load(Ordering::Relaxed) {
        match listener.accept() {
            Ok((stream, _)) => {
                let (fake, stop) = (fake.clone(), stop.clone());
                std::thread::spawn(move || connection(stream, &fake, &stop));
            }
            Err(e) if e.kind() == ErrorKind::WouldBlock => std::thread::sleep(Duration::from_millis(50)),
            Err(source) => return Err(Error::Io { context: "accepting a connection".into(), source }),
        }
    }
    Ok(())
}

/// One connection: requests answered as they come, streamed scans sent when due; ends when the
/// host closes, a write fails, or `stop` is set.
fn connection(mut stream: TcpStream, fake: &FakeHokuyo, stop: &AtomicBool) {
    let _ = stream.set_nodelay(true);
    if stream.set_read_timeout(Some(Duration::from_millis(2))).is_err() {
        return;
    }
    let mut session = Session::new(fake.params.clone());
    let mut clock = fake.clock;
    let (mut pending, mut buf) = (Vec::new(), [0u8; 1024]);
    while !stop.load(Ordering::Relaxed) {
        match stream.read(&mut buf) {
            Ok(0) => return,
            Ok(n) => pending.extend_from_slice(&buf[..n]),
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut | ErrorKind::Interrupted) => {}
            Err(_) => return,
        }
        while let Some(line) = take_request_line(&mut pending) {
            if stream.write_all(&session.handle(&line, &mut clock, fake.scans.as_ref())).is_err() {
                return;
            }
        }
        if pending.len() > MAX_REQUEST_BYTES {
            pending.clear(); // garbage without a line end: dropped, as a device's input buffer would
        }
        while session.next_stream_ms().is_some_and(|due| clock.elapsed_ms() >= due) {
            let Some(bytes) = session.stream_reply(fake.scans.as_ref()) else { break };
            if stream.write_all(&bytes).is_err() {
                return;
            }
        }
    }
}
