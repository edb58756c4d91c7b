//! The socket edge: a blocking SCIP 2.0 client over TCP, a serial line, or any byte stream.
//!
//! On [`Client::start`] it does what a careful host does on connect: `QT` (leave any stream an
//! earlier host left running), the time synchronisation (`TM0`, several `TM1`, `TM2`; the
//! device clock mapped to host time by [`ClockMap`]), `PP`, `BM`. [`Client::stream`] then
//! starts `MD`/`ME` and [`Client::next_scan`] returns each scan with its host time stamp and
//! whether the device clock jumped.

use std::io::{Read, Write};
use std::net::{TcpStream, ToSocketAddrs};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use crate::clock::{ClockMap, Unwrapper};
use crate::error::{Error, Result};
use crate::hokuyo::frame::{Reply, ReplyReader};
use crate::hokuyo::params::{key_values, SensorParameters};
use crate::hokuyo::request::{format, Request, StepRange};
use crate::hokuyo::scan::{decode_scan, scan_to_profile, Scan};
use crate::hokuyo::status::Status;

/// A byte stream to a device with a settable read timeout.
pub trait Transport: Read + Write {
    /// Sets how long one read may block.
    fn set_timeout(&mut self, timeout: Duration) -> std::io::Result<()>;
}

impl Transport for TcpStream {
    fn set_timeout(&mut self, timeout: Duration) -> std::io::Result<()> {
        self.set_read_timeout(Some(timeout))
    }
}

impl Transport for std::os::unix::net::UnixStream {
    fn set_timeout(&mut self, timeout: Duration) -> std::io::Result<()> {
        self.set_read_timeout(Some(timeout))
    }
}

/// A USB serial line (`/dev/ttyACM0`: USB CDC-ACM needs no baud rate). Reads block without a
/// timeout; an unplugged device ends them with an error.
impl Transport for std::fs::File {
    fn set_timeout(&mut self, _timeout: Duration) -> std::io::Result<()> {
        Ok(())
    }
}

/// One streamed scan with its host time.
#[derive(Debug, Clone, PartialEq)]
pub struct StampedScan {
    /// The scan as the device sent it.
    pub scan: Scan,
    /// The scan's time on the host clock (device stamp mapped), ns since the Unix epoch.
    pub host_ns: i64,
    /// When it arrived, ns since the Unix epoch.
    pub arrival_ns: i64,
    /// The device clock disagreed with the mapping (reset or jump): `host_ns` is the arrival
    /// time instead; the caller resynchronises ([`Client::stop`], [`Client::time_sync`]) when it
    /// sees this.
    pub clock_jump: bool,
    /// Scans the device said remain (0 in an endless stream).
    pub remaining: u8,
}

/// A SCIP 2.0 client.
pub struct Client<T: Transport> {
    transport: T,
    reader: ReplyReader,
    timeout: Duration,
    params: Option<SensorParameters>,
    clock: Option<ClockMap>,
    unwrapper: Unwrapper,
    stream: Option<(Vec<u8>, StepRange, bool)>,
}

/// Host time now, ns since the Unix epoch.
pub fn now_ns() -> i64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_nanos() as i64).unwrap_or(0)
}

impl Client<TcpStream> {
    /// Connects over TCP (`host:port`; Hokuyo's default port is 10940) within `timeout`.
    pub fn connect_tcp(address: &str, timeout: Duration) -> Result<Self> {
        let io = |source| Error::Io { context: format!("connecting to {address}"), source };
        let addr = address
            .to_socket_addrs()
            .map_err(io)?
            .next()
            .ok_or_else(|| Error::malformed("address", format!("'{address}' resolves to nothing")))?;
        let stream = TcpStream::connect_timeout(&addr, timeout).map_err(io)?;
        stream.set_nodelay(true).map_err(io)?;
        Client::new(stream, timeout)
    }
}

impl<T: Transport> Client<T> {
    /// A client over an open transport; each reply must come within `timeout`.
    pub fn new(mut transport: T, timeout: Duration) -> Result<Self> {
        transport
            .set_timeout(Duration::from_millis(50))
            .map_err(|source| Error::Io { context: "setting the read timeout".into(), source })?;
        Ok(Self { transport, reader: ReplyReader::new(), timeout, params: None, clock: None, unwrapper: Unwrapper::new(24), stream: None })
    }

    /// The sensor parameters once [`Client::start`] has read them.
    pub fn parameters(&self) -> Option<&SensorParameters> {
        self.params.as_ref()
    }

    /// The device clock mapping once [`Client::start`] (or a resync) has fitted it.
    pub fn clock(&self) -> Option<&ClockMap> {
        self.clock.as_ref()
    }

    /// Stops any stream, synchronises the clock from `sync_queries` `TM1` queries, reads `PP`,
    /// lights the laser.
    pub fn start(&mut self, sync_queries: usize) -> Result<&SensorParameters> {
        self.send(&Request::Quit)?;
        self.await_reply(b"QT")?;
        self.time_sync(sync_queries)?;
        let pp = self.ok(&Request::Parameters)?;
        self.params = Some(SensorParameters::from_pairs(&key_values(&pp.raw_lines)?)?);
        let bm = self.request(&Request::LaserOn)?;
        if !matches!(&bm.status, b"00" | b"02") {
            return Err(refused(&bm));
        }
        self.params.as_ref().ok_or_else(|| Error::malformed("PP reply", "missing"))
    }

    /// `TM0`, `queries` × `TM1` (each pair timed by its round trip's midpoint), `TM2`; fits the
    /// clock mapping.
    pub fn time_sync(&mut self, queries: usize) -> Result<ClockMap> {
        let tm0 = self.request(&Request::Time(0))?;
        if !matches!(&tm0.status, b"00" | b"02") {
            return Err(refused(&tm0));
        }
        let mut pairs = Vec::with_capacity(queries);
        let mut unwrapper = Unwrapper::new(24);
        for _ in 0..queries.max(1) {
            let sent = now_ns();
            let reply = self.ok(&Request::Time(1))?;
            let received = now_ns();
            let lines = reply.data_lines()?;
            let stamp = lines.first().filter(|l| l.len() == 4).ok_or_else(|| Error::malformed("TM1 reply", "no 4-character time line"))?;
            let device = unwrapper.unwrap(crate::hokuyo::encoding::decode(stamp, "TM1 time")?);
            pairs.push((device, sent + (received - sent) / 2));
        }
        let tm2 = self.request(&Request::Time(2))?;
        if !matches!(&tm2.status, b"00" | b"03") {
            return Err(refused(&tm2));
        }
        let map = ClockMap::fit(&pairs).ok_or_else(|| Error::malformed("TM1 replies", "none"))?;
        self.unwrapper = unwrapper;
        self.clock = Some(map);
        Ok(map)
    }

    /// Starts an `MD` (or `ME` with intensities) stream of all steps, `scans` scans (0: until
    /// [`Client::stop`]).
    pub fn stream(&mut self, intensity: bool, scans: u8) -> Result<()> {
        let params = self.params.clone().ok_or_else(|| Error::malformed("stream", "start() has not read the parameters"))?;
        let range = StepRange { start: params.first_step as u16, end: params.last_step as u16, grouping: 0 };
        let request = Request::Multi { intensity, range, skips: 0, scans };
        self.ok(&request)?;
        let mut prefix = format(&request);
        prefix.truncate(prefix.len() - 2);
        self.stream = Some((prefix, range, intensity));
        Ok(())
    }

    /// The next scan of the stream [`Client::stream`] started.
    pub fn next_scan(&mut self) -> Result<StampedScan> {
        let (prefix, range, intensity) = self.stream.clone().ok_or_else(|| Error::malformed("next_scan", "no stream was started"))?;
        let reply = self.await_reply(&prefix)?;
        let arrival_ns = now_ns();
        if reply.status != *b"99" {
            return Err(refused(&reply));
        }
        let remaining = reply.echo.get(prefix.len()..prefix.len() + 2).and_then(|d| std::str::from_utf8(d).ok()?.parse().ok()).unwrap_or(0);
        let lines = reply.data_lines()?;
        let scan = decode_scan(&lines, range.values(), intensity)?;
        let device = self.unwrapper.unwrap(scan.device_ms);
        // Without a clock mapping, or with a stamp that disagrees with it, the arrival time stands in.
        let mapped = self.clock.map(|c| (c.host_ns(device), c.is_jump(c.host_ns(device), arrival_ns)));
        let (host_ns, clock_jump) = match mapped {
            Some((host_ns, false)) => (host_ns, false),
            _ => (arrival_ns, true),
        };
        Ok(StampedScan { scan, host_ns, arrival_ns, clock_jump, remaining })
    }

    /// `QT`: ends the stream, laser off.
    pub fn stop(&mut self) -> Result<()> {
        self.stream = None;
        self.send(&Request::Quit)?;
        self.await_reply(b"QT").map(|_| ())
    }

    /// A stamped scan as a profile in the sensor frame (see [`crate::hokuyo::scan`]).
    pub fn to_profile(&self, scan: &StampedScan, seq: u64) -> Result<swath_cloud::Profile> {
        let params = self.params.as_ref().ok_or_else(|| Error::malformed("to_profile", "no parameters"))?;
        let (_, range, _) = self.stream.as_ref().ok_or_else(|| Error::malformed("to_profile", "no stream"))?;
        scan_to_profile(&scan.scan, params, range, scan.host_ns, seq)
    }

    /// Sends `request` and returns its reply (any status).
    pub fn request(&mut self, request: &Request) -> Result<Reply> {
        let line = format(request);
        self.send(request)?;
        self.await_reply(&line)
    }

    fn ok(&mut self, request: &Request) -> Result<Reply> {
        let reply = self.request(request)?;
        if reply.status == Status::Ok.code() {
            Ok(reply)
        } else {
            Err(refused(&reply))
        }
    }

    fn send(&mut self, request: &Request) -> Result<()> {
        let mut line = format(request);
        line.push(b'\n');
        self.transport
            .write_all(&line)
            .map_err(|source| Error::Io { context: format!("sending {}", String::from_utf8_lossy(&line[..line.len() - 1])), source })
    }

    /// The next reply whose echo starts with `prefix`; others (stale stream data) are skipped.
    fn await_reply(&mut self, prefix: &[u8]) -> Result<Reply> {
        let deadline = Instant::now() + self.timeout;
        let mut buf = [0u8; 8192];
        loop {
            while let Some(reply) = self.reader.next_reply()? {
                if reply.echo.starts_with(prefix) {
                    return Ok(reply);
                }
            }
            if Instant::now() > deadline {
                return Err(Error::Timeout {
                    seconds: self.timeout.as_secs_f64(),
                    what: format!("the reply to {}", String::from_utf8_lossy(prefix)),
                });
            }
            match self.transport.read(&mut buf) {
                Ok(0) => {
                    return Err(Error::Io { context: "reading from the device".into(), source: std::io::ErrorKind::UnexpectedEof.into() })
                }
                Ok(n) => self.reader.feed(&buf[..n]),
                Err(e)
                    if matches!(
                        e.kind(),
                        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut | std::io::ErrorKind::Interrupted
                    ) => {}
                Err(source) => return Err(Error::Io { context: "reading from the device".into(), source }),
            }
        }
    }
}

fn refused(reply: &Reply) -> Error {
    let status = Status::from_code(reply.status);
    Error::Status {
        command: String::from_utf8_lossy(&reply.echo).into_owned(),
        status: String::from_utf8_lossy(&reply.status).into_owned(),
        meaning: status.meaning().into(),
    }
}
