//! SCIP 2.0 requests: the commands a host sends, parsed (by a device) and written (by a host).
//!
//! A request is a command code (`BM`, `GD`, `%ST`, …), fixed-width decimal parameters, and an
//! optional `;string` of up to 16 characters that the device echoes back. A request the device
//! cannot act on gets a status code instead ([`Refusal`]), never a dropped line.

use crate::hokuyo::status::Status;

/// The steps and grouping of a scan request: steps `start..=end`, `grouping` neighbouring steps
/// reported as one value (0 and 1 both mean none).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepRange {
    /// First step.
    pub start: u16,
    /// Last step (inclusive).
    pub end: u16,
    /// Steps per reported value (cluster count), 0..=99.
    pub grouping: u8,
}

impl StepRange {
    /// Steps per reported value (at least 1).
    pub fn group(&self) -> usize {
        self.grouping.max(1) as usize
    }

    /// Number of values one scan of this range reports.
    pub fn values(&self) -> usize {
        (self.end as usize - self.start as usize) / self.group() + 1
    }
}

/// What a request asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Request {
    /// `%ST`: the sensor's state.
    State,
    /// `TM0` enter time synchronisation, `TM1` read the time, `TM2` leave it.
    Time(u8),
    /// `PP`: sensor parameters.
    Parameters,
    /// `VV`: version information.
    Version,
    /// `II`: status information.
    Information,
    /// `BM`: light the laser (enter the measurement state).
    LaserOn,
    /// `QT`: stop streaming, laser off (standby).
    Quit,
    /// `RS` (full) or `RT` (partial) reset: standby, timer to zero.
    Reset,
    /// `%SL`: sleep.
    Sleep,
    /// `GD` (ranges) or `GE` (ranges and intensities): one scan.
    Single {
        /// Whether intensities are interleaved with the ranges (`GE`).
        intensity: bool,
        /// Steps and grouping.
        range: StepRange,
    },
    /// `MD` / `ME`: stream scans.
    Multi {
        /// Whether intensities are interleaved with the ranges (`ME`).
        intensity: bool,
        /// Steps and grouping.
        range: StepRange,
        /// Scans skipped between two sent, 0..=9.
        skips: u8,
        /// Scans to send, 0 = until `QT`.
        scans: u8,
    },
}

/// A request the device refuses, with the status code it answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Refusal(pub Status);

/// A request line as the device received it: the echo it must send back, and what it asks
/// (or the status with which it is refused).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Parsed {
    /// The line to echo (the whole request, string included).
    pub echo: Vec<u8>,
    /// The echo's command part and parameters without the string: what a stream's later replies
    /// start with.
    pub command: Vec<u8>,
    /// What was asked, or why not.
    pub request: Result<Request, Refusal>,
}

/// The longest `;string` a request may carry, characters.
pub const MAX_STRING: usize = 16;

/// Parses one request line (without its line end).
pub fn parse(line: &[u8]) -> Parsed {
    let (command, string) = match line.iter().position(|&b| b == b';') {
        Some(i) => (&line[..i], Some(&line[i + 1..])),
        None => (line, None),
    };
    let request = match string {
        Some(s) if s.len() > MAX_STRING => Err(Refusal(Status::StringTooLong)),
        _ => parse_command(command),
    };
    Parsed { echo: line.to_vec(), command: command.to_vec(), request }
}

fn parse_command(command: &[u8]) -> Result<Request, Refusal> {
    let (code, params) =
        if command.first() == Some(&b'%') { command.split_at(command.len().min(3)) } else { command.split_at(command.len().min(2)) };
    let simple = |request: Request| if params.is_empty() { Ok(request) } else { Err(Refusal(Status::CommandTooLong)) };
    match code {
        b"%ST" => simple(Request::State),
        b"%SL" => simple(Request::Sleep),
        b"PP" => simple(Request::Parameters),
        b"VV" => simple(Request::Version),
        b"II" => simple(Request::Information),
        b"BM" => simple(Request::LaserOn),
        b"QT" => simple(Request::Quit),
        b"RS" | b"RT" => simple(Request::Reset),
        b"TM" => match params {
            [c @ b'0'..=b'2'] => Ok(Request::Time(c - b'0')),
            [] => Err(Refusal(Status::CommandTooShort)),
            [_] => Err(Refusal(Status::Code(*b"01"))),
            _ => Err(Refusal(Status::CommandTooLong)),
        },
        b"GD" | b"GE" => single(code == b"GE", params),
        b"MD" | b"ME" => multi(code == b"ME", params),
        _ if code.len() < 2 => Err(Refusal(Status::CommandTooShort)),
        _ => Err(Refusal(Status::Undefined)),
    }
}

fn length_check(params: &[u8], want: usize) -> Result<(), Refusal> {
    match params.len().cmp(&want) {
        std::cmp::Ordering::Less => Err(Refusal(Status::CommandTooShort)),
        std::cmp::Ordering::Greater => Err(Refusal(Status::CommandTooLong)),
        std::cmp::Ordering::Equal => Ok(()),
    }
}

fn decimal(digits: &[u8], refusal: [u8; 2]) -> Result<u16, Refusal> {
    if digits.is_empty() || !digits.iter().all(u8::is_ascii_digit) {
        return Err(Refusal(Status::Code(refusal)));
    }
    Ok(digits.iter().fold(0u16, |v, &d| v * 10 + (d - b'0') as u16))
}

/// Steps and grouping from `ssss eeee gg`; the range's own limits (end ≥ start, end within the
/// device) are the device's to check.
fn step_range(params: &[u8]) -> Result<StepRange, Refusal> {
    let start = decimal(&params[0..4], *b"01")?;
    let end = decimal(&params[4..8], *b"02")?;
    let grouping = decimal(&params[8..10], *b"03")? as u8;
    if end < start {
        return Err(Refusal(Status::Code(*b"05")));
    }
    Ok(StepRange { start, end, grouping })
}

fn single(intensity: bool, params: &[u8]) -> Result<Request, Refusal> {
    length_check(params, 10)?;
    Ok(Request::Single { intensity, range: step_range(params)? })
}

fn multi(intensity: bool, params: &[u8]) -> Result<Request, Refusal> {
    length_check(params, 13)?;
    let range = step_range(&params[..10])?;
    let skips = decimal(&params[10..11], *b"06")? as u8;
    let scans = decimal(&params[11..13], *b"07")? as u8;
    Ok(Request::Multi { intensity, range, skips, scans })
}

/// The request line a host sends for `request` (without its line end).
pub fn format(request: &Request) -> Vec<u8> {
    let text = match *request {
        Request::State => "%ST".to_string(),
        Request::Sleep => "%SL".to_string(),
        Request::Time(c) => format!("TM{c}"),
        Request::Parameters => "PP".to_string(),
        Request::Version => "VV".to_string(),
        Request::Information => "II".to_string(),
        Request::LaserOn => "BM".to_string(),
        Request::Quit => "QT".to_string(),
        Request::Reset => "RS".to_string(),
        Request::Single { intensity, range } => format!("{}{}", if intensity { "GE" } else { "GD" }, range_text(&range)),
        Request::Multi { intensity, range, skips, scans } => {
            format!("{}{}{}{:02}", if intensity { "ME" } else { "MD" }, range_text(&range), skips.min(9), scans.min(99))
        }
    };
    text.into_bytes()
}

fn range_text(range: &StepRange) -> String {
    format!("{:04}{:04}{:02}", range.start, range.end, range.grouping.min(99))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_requests_hokuyolx_sends_parse() {
        // Exactly the lines hokuyolx 0.9 writes (its `_send_cmd`).
        assert_eq!(parse(b"%ST").request, Ok(Request::State));
        assert_eq!(parse(b"TM1").request, Ok(Request::Time(1)));
        let md = parse(b"MD0000075000000");
        let range = StepRange { start: 0, end: 750, grouping: 0 };
        assert_eq!(md.request, Ok(Request::Multi { intensity: false, range, skips: 0, scans: 0 }));
        assert_eq!(parse(b"GE0000075001").request, Ok(Request::Single { intensity: true, range: StepRange { grouping: 1, ..range } }));
    }

    #[test]
    fn the_string_is_echoed_but_not_part_of_the_command() {
        let p = parse(b"GD0000075000;scan7");
        assert_eq!(p.echo, b"GD0000075000;scan7");
        assert_eq!(p.command, b"GD0000075000");
        assert_eq!(parse(b"BM;0123456789abcdefg").request, Err(Refusal(Status::StringTooLong)));
    }

    #[test]
    fn bad_parameters_get_the_specifications_codes() {
        assert_eq!(parse(b"GD00a0075000").request, Err(Refusal(Status::Code(*b"01"))));
        assert_eq!(parse(b"GD0000x75000").request, Err(Refusal(Status::Code(*b"02"))));
        assert_eq!(parse(b"GD07500000000").request, Err(Refusal(Status::CommandTooLong)));
        assert_eq!(parse(b"GD0750000000").request, Err(Refusal(Status::Code(*b"05"))));
        assert_eq!(parse(b"MD00000750000x0").request, Err(Refusal(Status::Code(*b"07"))));
        assert_eq!(parse(b"XX").request, Err(Refusal(Status::Undefined)));
        assert_eq!(parse(b"B").request, Err(Refusal(Status::CommandTooShort)));
        assert_eq!(parse(b"").request, Err(Refusal(Status::CommandTooShort)));
    }

    #[test]
    fn format_writes_what_parse_reads() {
        let range = StepRange { start: 10, end: 740, grouping: 3 };
        for r in [
            Request::State,
            Request::Time(2),
            Request::Multi { intensity: true, range, skips: 2, scans: 5 },
            Request::Single { intensity: false, range },
        ] {
            assert_eq!(parse(&format(&r)).request, Ok(r));
        }
    }
}
