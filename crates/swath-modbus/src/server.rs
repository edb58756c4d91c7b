//! `swath modbus serve`: the measurement file read and watched, the registers served over
//! Modbus TCP until the process is stopped.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use tokio::net::TcpListener;
use tokio_modbus::server::tcp::Server;

use crate::error::{Error, Result};
use crate::map::{check_rim_count, encode_part};
use crate::measurement::parse_measurement;
use crate::registers::Registers;
use crate::service::{RegisterService, Shared};

/// What `serve` needs.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// Address to listen on (port 0: any free port, reported in [`Event::Listening`]).
    pub bind: SocketAddr,
    /// The measurement file (`swath measure part --json`).
    pub measurement: PathBuf,
    /// The part of a `{"parts": [...]}` file, from 1 (`None`: the rule of [`crate::measurement`]).
    pub part: Option<usize>,
    /// Rim points in the map.
    pub rim_points: usize,
    /// How often the file is looked at for a new measurement.
    pub poll: Duration,
}

/// What the server reports as it runs.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// Listening, the first measurement published as job 1.
    Listening {
        /// The bound address.
        addr: SocketAddr,
        /// Rim points in the map.
        rim_points: usize,
    },
    /// A new measurement was read from the file.
    Measurement {
        /// Measurements read so far.
        sequence: u32,
        /// The job in the registers (the new one, unless it is pending).
        job: u32,
        /// Whether it waits for the robot's acknowledgement of the current job.
        pending: bool,
    },
    /// A client's connection was closed on a frame that is not Modbus TCP, or accepting one failed;
    /// the server goes on.
    ConnectionError {
        /// What happened.
        error: String,
    },
    /// The file changed but could not be used; the registers keep the last good measurement.
    Rejected {
        /// Why.
        error: String,
    },
}

/// Reads the measurement (a bad one is an error before anything listens), binds, publishes it
/// as job 1 and serves until the process is stopped, re-reading the file every `poll`. Only the
/// start can fail: once listening, errors are reported as events and serving goes on.
///
/// # Errors
/// The first measurement unreadable or malformed, a bad rim count, the address not bindable.
pub fn serve(options: &ServeOptions, report: Arc<dyn Fn(&Event) + Send + Sync>) -> Result<()> {
    check_rim_count(options.rim_points)?;
    let (bytes, part) = read_part(&options.measurement, options)?;
    let mut registers = Registers::new(options.rim_points);
    registers.offer(part);
    let shared: Shared = Arc::new(Mutex::new(registers));
    let runtime = tokio::runtime::Builder::new_current_thread().enable_all().build().map_err(|e| serve_error(options, e))?;
    let report_watch = report.clone();
    runtime.block_on(async {
        let listener = TcpListener::bind(options.bind).await.map_err(|e| serve_error(options, e))?;
        let addr = listener.local_addr().map_err(|e| serve_error(options, e))?;
        report(&Event::Listening { addr, rim_points: options.rim_points });
        tokio::spawn(watch(options.clone(), bytes, shared.clone(), report_watch));
        accept_forever(listener, shared, report).await
    })
}

/// Serves every connection on `listener` from `shared`. A connection that sends a frame
/// tokio-modbus cannot decode is closed and reported; a failed accept (e.g. out of file
/// descriptors) is reported and listening resumes (tokio-modbus closes the open connections
/// then; clients reconnect).
async fn accept_forever(listener: TcpListener, shared: Shared, report: Arc<dyn Fn(&Event) + Send + Sync>) -> Result<()> {
    let on_connected = |stream, _addr| {
        let service = RegisterService::new(shared.clone());
        async move { Ok::<_, std::io::Error>(Some((service, stream))) }
    };
    let server = Server::new(listener);
    loop {
        let on_error = {
            let report = report.clone();
            move |e: std::io::Error| report(&Event::ConnectionError { error: format!("connection closed: {e}") })
        };
        if let Err(e) = server.serve(&on_connected, on_error).await {
            report(&Event::ConnectionError { error: format!("accept failed: {e}") });
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }
}

/// Polls the file; a changed, well-formed measurement is offered to the registers.
async fn watch(options: ServeOptions, mut last: Vec<u8>, shared: Shared, report: Arc<dyn Fn(&Event) + Send + Sync>) {
    let mut rejected: Option<Vec<u8>> = None;
    let mut tick = tokio::time::interval(options.poll);
    loop {
        tick.tick().await;
        let Ok(bytes) = std::fs::read(&options.measurement) else { continue };
        if bytes == last || rejected.as_ref() == Some(&bytes) {
            continue;
        }
        match part_from_bytes(&bytes, &options) {
            Ok(part) => {
                let mut r = shared.lock().unwrap_or_else(PoisonError::into_inner);
                r.offer(part);
                report(&Event::Measurement { sequence: r.sequence(), job: r.job(), pending: r.pending() });
                last = bytes;
                rejected = None;
            }
            Err(e) => {
                report(&Event::Rejected { error: format!("{}: {e}", options.measurement.display()) });
                rejected = Some(bytes);
            }
        }
    }
}

fn read_part(path: &Path, options: &ServeOptions) -> Result<(Vec<u8>, Vec<u16>)> {
    let bytes = std::fs::read(path).map_err(|source| Error::Read { path: path.to_path_buf(), source })?;
    let part = part_from_bytes(&bytes, options)?;
    Ok((bytes, part))
}

fn part_from_bytes(bytes: &[u8], options: &ServeOptions) -> Result<Vec<u16>> {
    let text = std::str::from_utf8(bytes).map_err(|e| Error::Json(format!("not UTF-8 text: {e}")))?;
    encode_part(&parse_measurement(text, options.part)?, options.rim_points)
}

fn serve_error(options: &ServeOptions, source: std::io::Error) -> Error {
    Error::Serve { addr: options.bind.to_string(), source }
}
