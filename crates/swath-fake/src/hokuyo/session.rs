//! One connection's SCIP 2.0 session, sans-IO: a request line in, the reply bytes out; and the
//! streamed scans of `MD`/`ME` when they fall due.
//!
//! States as the SCIP 2.0 specification and hokuyolx name them: standby (laser off),
//! measurement (laser on: `GD`/`GE` answer), multi-scan (an `MD`/`ME` stream runs), time
//! adjustment (`TM0` … `TM2`), sleep. Every request gets an answer: success, or the status code
//! the device gives for it (`0E` unknown command, `01`–`07` bad scan parameters, `10` laser
//! off, `02`/`03`/`04` for time commands in the wrong state).
//!
//! Time: scan `k` is exposed at `k × period` ms of the device clock (`period = 60 000 / SCAN`),
//! and stamped with the 24-bit counter at that time. A stream sends the scans after its request,
//! `skips` skipped between two sent.

use swath_devices::hokuyo::encoding::encode;
use swath_devices::hokuyo::frame::Reply;
use swath_devices::hokuyo::params::{key_value_line, SensorParameters};
use swath_devices::hokuyo::request::{parse, Refusal, Request, StepRange};
use swath_devices::hokuyo::scan::{encode_scan, Scan};
use swath_devices::hokuyo::status::Status;

use crate::clock::DeviceClock;

/// One measured scan of every step `AMIN..=AMAX`: ranges (mm, or an error code below `DMIN`)
/// and intensities (counts).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Measured {
    /// Range per step, mm.
    pub ranges_mm: Vec<u32>,
    /// Intensity per step, counts.
    pub intensity: Vec<u32>,
}

/// Where a fake's scans come from: scan number `index` (0, 1, … since the clock's zero).
pub trait Scans: Send + Sync {
    /// The scan exposed at `index × period` of the device clock.
    fn scan(&self, index: u64) -> Measured;
}

/// The sensor's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// Laser off.
    Standby,
    /// Laser on, single scans answered.
    Measuring,
    /// Time adjustment (`TM0` entered).
    TimeSync,
    /// Asleep (`%SL`).
    Sleep,
}

#[derive(Debug, Clone)]
struct Stream {
    /// `MDsssseeeeggs` — what every scan reply's echo starts with, before the remaining count.
    prefix: Vec<u8>,
    /// `;string` as the request carried it, or empty.
    string: Vec<u8>,
    range: StepRange,
    intensity: bool,
    skips: u8,
    /// Scans still to send; `None` for an endless stream.
    remaining: Option<u8>,
    next_index: u64,
}

/// A SCIP 2.0 session.
#[derive(Debug, Clone)]
pub struct Session {
    params: SensorParameters,
    state: State,
    stream: Option<Stream>,
}

impl Session {
    /// A session of a sensor with these parameters, in standby.
    pub fn new(params: SensorParameters) -> Self {
        Self { params, state: State::Standby, stream: None }
    }

    /// The state now.
    pub fn state(&self) -> State {
        self.state
    }

    /// Scan period, ms.
    pub fn period_ms(&self) -> f64 {
        self.params.scan_period_ms()
    }

    /// The reply to one request line received when the device clock read `clock` (continuous
    /// ms, see [`DeviceClock::elapsed_ms`]).
    pub fn handle(&mut self, line: &[u8], clock: &mut DeviceClock, scans: &dyn Scans) -> Vec<u8> {
        let parsed = parse(line);
        let now_ms = clock.elapsed_ms();
        let reply = match parsed.request {
            Err(Refusal(status)) => Reply::status_only(&parsed.echo, status.code()),
            Ok(request) => self.answer(request, &parsed.echo, &parsed.command, now_ms, clock, scans),
        };
        reply.to_bytes()
    }

    fn answer(&mut self, request: Request, echo: &[u8], command: &[u8], now_ms: f64, clock: &mut DeviceClock, scans: &dyn Scans) -> Reply {
        let ok = |lines: &[Vec<u8>]| Reply::with_data(echo, *b"00", lines);
        let code = |c: &[u8; 2]| Reply::status_only(echo, *c);
        match request {
            Request::State => ok(&[self.state_code().to_vec()]),
            Request::Parameters => Reply { raw_lines: self.params.to_lines(), ..ok(&[]) },
            Request::Version => Reply { raw_lines: self.version_lines(), ..ok(&[]) },
            Request::Information => Reply { raw_lines: self.information_lines(now_ms), ..ok(&[]) },
            Request::LaserOn => match self.state {
                State::Measuring => code(b"02"),
                State::TimeSync => code(b"01"),
                State::Standby | State::Sleep => {
                    self.state = State::Measuring;
                    ok(&[])
                }
            },
            Request::Quit => {
                self.stop();
                ok(&[])
            }
            Request::Reset => {
                self.stop();
                clock.reset();
                ok(&[])
            }
            Request::Sleep => {
                self.stop();
                self.state = State::Sleep;
                ok(&[])
            }
            Request::Time(op) => self.time(op, now_ms, echo),
            Request::Single { intensity, range } => self.single(intensity, range, now_ms, echo, scans),
            Request::Multi { intensity, range, skips, scans: count } => self.multi(intensity, range, skips, count, now_ms, echo, command),
        }
    }

    fn stop(&mut self) {
        self.stream = None;
        self.state = State::Standby;
    }

    /// `%ST`'s three-digit state as hokuyolx lists them (000 standby, 002 time adjustment, 003
    /// single scan, 004 multi scan, 005 sleep).
    fn state_code(&self) -> &'static [u8; 3] {
        match (self.state, self.stream.is_some()) {
            (State::Standby, _) => b"000",
            (State::TimeSync, _) => b"002",
            (State::Measuring, false) => b"003",
            (State::Measuring, true) => b"004",
            (State::Sleep, _) => b"005",
        }
    }

    fn time(&mut self, op: u8, now_ms: f64, echo: &[u8]) -> Reply {
        let code = |c: &[u8; 2]| Reply::status_only(echo, *c);
        match (op, self.state) {
            (0, State::TimeSync) => code(b"02"),
            (0, _) => {
                self.stream = None;
                self.state = State::TimeSync;
                code(b"00")
            }
            (1, State::TimeSync) => {
                let stamp = encode(DeviceClock::counter(now_ms), 4).unwrap_or_default();
                Reply::with_data(echo, *b"00", &[stamp])
            }
            (1, _) => code(b"04"),
            (2, State::TimeSync) => {
                self.state = State::Standby;
                code(b"00")
            }
            _ => code(b"03"),
        }
    }

    fn check_range(&self, range: &StepRange) -> Option<[u8; 2]> {
        if (range.start as u32) < self.params.first_step || range.end as u32 > self.params.last_step {
            return Some(*b"04");
        }
        None
    }

    fn single(&mut self, intensity: bool, range: StepRange, now_ms: f64, echo: &[u8], scans: &dyn Scans) -> Reply {
        if let Some(c) = self.check_range(&range) {
            return Reply::status_only(echo, c);
        }
        if self.state != State::Measuring {
            return Reply::status_only(echo, *b"10");
        }
        let index = (now_ms / self.period_ms()).floor().max(0.0) as u64;
        let scan = self.select(&scans.scan(index), &range, intensity, index);
        Reply::with_data(echo, *b"00", &encode_scan(&scan))
    }

    #[allow(clippy::too_many_arguments)]
    fn multi(&mut self, intensity: bool, range: StepRange, skips: u8, count: u8, now_ms: f64, echo: &[u8], command: &[u8]) -> Reply {
        if let Some(c) = self.check_range(&range) {
            return Reply::status_only(echo, c);
        }
        if self.state == State::TimeSync {
            return Reply::status_only(echo, *b"10");
        }
        self.state = State::Measuring; // MD/ME light the laser themselves
        let next_index = (now_ms / self.period_ms()).ceil().max(0.0) as u64;
        let string = echo[command.len()..].to_vec();
        let prefix = command[..command.len() - 2].to_vec();
        self.stream = Some(Stream { prefix, string, range, intensity, skips, remaining: (count > 0).then_some(count), next_index });
        Reply::status_only(echo, *b"00")
    }

    /// When the next streamed scan is exposed, continuous device ms; `None` without a stream.
    pub fn next_stream_ms(&self) -> Option<f64> {
        self.stream.as_ref().map(|s| s.next_index as f64 * self.period_ms())
    }

    /// The next streamed scan's reply bytes (call once [`Session::next_stream_ms`] has passed),
    /// and the stream advanced; `None` without a stream.
    pub fn stream_reply(&mut self, scans: &dyn Scans) -> Option<Vec<u8>> {
        let stream = self.stream.as_mut()?;
        let index = stream.next_index;
        let remaining = match stream.remaining.as_mut() {
            Some(r) => {
                *r -= 1;
                *r
            }
            None => 0,
        };
        stream.next_index += 1 + stream.skips as u64;
        let (range, intensity) = (stream.range, stream.intensity);
        let mut echo = stream.prefix.clone();
        echo.extend(format!("{remaining:02}").bytes());
        echo.extend_from_slice(&stream.string);
        if stream.remaining == Some(0) {
            self.stream = None; // the laser stays on
        }
        let scan = self.select(&scans.scan(index), &range, intensity, index);
        Some(Reply::with_data(&echo, Status::Streaming.code(), &encode_scan(&scan)).to_bytes())
    }

    /// The requested steps of a full scan, grouped: each group reports its nearest valid range
    /// (an error code when none is valid) and that step's intensity.
    fn select(&self, measured: &Measured, range: &StepRange, intensity: bool, index: u64) -> Scan {
        let first = self.params.first_step as usize;
        let group = range.group();
        let dmin = self.params.dmin_mm;
        let (mut ranges, mut intensities) = (Vec::with_capacity(range.values()), Vec::with_capacity(range.values()));
        for k in 0..range.values() {
            let steps = (range.start as usize + k * group)..=(range.start as usize + k * group + group - 1).min(range.end as usize);
            let pick = steps
                .clone()
                .filter(|&s| measured.ranges_mm.get(s - first).is_some_and(|&r| r >= dmin))
                .min_by_key(|&s| measured.ranges_mm[s - first])
                .unwrap_or(*steps.start());
            ranges.push(measured.ranges_mm.get(pick - first).copied().unwrap_or(1));
            intensities.push(measured.intensity.get(pick - first).copied().unwrap_or(0));
        }
        let device_ms = DeviceClock::counter(index as f64 * self.period_ms());
        Scan { device_ms, ranges_mm: ranges, intensity: intensity.then_some(intensities) }
    }

    fn version_lines(&self) -> Vec<Vec<u8>> {
        [
            ("VEND", "Hokuyo Automatic Co., Ltd. (Swath fake)".to_string()),
            ("PROD", format!("{} (Swath fake, the twin's measurements)", self.params.model)),
            ("FIRM", format!("swath-fake {}", env!("CARGO_PKG_VERSION"))),
            ("PROT", "SCIP 2.0".to_string()),
            ("SERI", "SWATH000".to_string()),
        ]
        .iter()
        .map(|(k, v)| key_value_line(k, v))
        .collect()
    }

    fn information_lines(&self, now_ms: f64) -> Vec<Vec<u8>> {
        // The clock as six hex digits (the SCIP characters may contain ':' and ';').
        let time = format!("{:06X}", DeviceClock::counter(now_ms));
        [
            ("MODL", self.params.model.clone()),
            ("LASR", if matches!(self.state, State::Measuring) { "ON" } else { "OFF" }.to_string()),
            ("SCSP", format!("Initial({}[rpm])", self.params.scan_rpm)),
            ("MESM", if self.stream.is_some() { "Measuring by Multi scan" } else { "Idle" }.to_string()),
            ("SBPS", "Ethernet 100 [Mbps]".to_string()),
            ("TIME", time),
            ("STAT", "Sensor works well.".to_string()),
        ]
        .iter()
        .map(|(k, v)| key_value_line(k, v))
        .collect()
    }
}
