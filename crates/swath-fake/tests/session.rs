//! The SCIP session, sans-IO: what a host sends, byte for byte what comes back.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use swath_devices::hokuyo::frame::{Reply, ReplyReader};
use swath_devices::hokuyo::params::{key_values, SensorParameters};
use swath_devices::hokuyo::scan::decode_scan;
use swath_fake::clock::DeviceClock;
use swath_fake::hokuyo::{Measured, Scans, Session, State};

/// Scan `k`: step `i` at `1000 + 10·k + i` mm, intensity `i`; step 5 without a return.
struct Ramp;

impl Scans for Ramp {
    fn scan(&self, index: u64) -> Measured {
        let mut ranges_mm: Vec<u32> = (0..751).map(|i| 1000 + 10 * index as u32 + i).collect();
        ranges_mm[5] = 1;
        Measured { ranges_mm, intensity: (0..751).collect() }
    }
}

fn params() -> SensorParameters {
    SensorParameters {
        model: "UHG-08LX".into(),
        dmin_mm: 100,
        dmax_mm: 8000,
        steps_per_turn: 1000,
        first_step: 0,
        last_step: 750,
        front_step: 375,
        scan_rpm: 900,
    }
}

fn ask(session: &mut Session, clock: &mut DeviceClock, line: &str) -> Reply {
    let bytes = session.handle(line.as_bytes(), clock, &Ramp);
    assert!(bytes.ends_with(b"\n\n"), "{line}: a reply ends with an empty line");
    let mut reader = ReplyReader::new();
    reader.feed(&bytes);
    let reply = reader.next_reply().unwrap().unwrap();
    assert_eq!(reply.echo, line.as_bytes(), "the echo is the request as sent");
    reply
}

#[test]
fn hokuyolx_connect_sequence_is_answered() {
    let (mut s, mut c) = (Session::new(params()), DeviceClock::new(0));
    assert_eq!(ask(&mut s, &mut c, "%ST").raw_lines, vec![b"000@".to_vec()], "standby; the checksum of 000 is @");
    assert_eq!(ask(&mut s, &mut c, "TM0").status, *b"00");
    assert_eq!(ask(&mut s, &mut c, "TM0").status, *b"02", "already in time adjustment");
    let tm1 = ask(&mut s, &mut c, "TM1");
    assert_eq!(tm1.data_lines().unwrap()[0].len(), 4);
    assert_eq!(ask(&mut s, &mut c, "TM2").status, *b"00");
    assert_eq!(ask(&mut s, &mut c, "TM1").status, *b"04", "TM1 outside time adjustment");
    assert_eq!(ask(&mut s, &mut c, "TM2").status, *b"03");
    let pp = ask(&mut s, &mut c, "PP");
    assert_eq!(String::from_utf8_lossy(&pp.raw_lines[4]), "AMIN:0;?", "the checksum of AMIN:0 is ?");
    assert_eq!(SensorParameters::from_pairs(&key_values(&pp.raw_lines).unwrap()).unwrap(), params());
    assert_eq!(ask(&mut s, &mut c, "BM").status, *b"00");
    assert_eq!(ask(&mut s, &mut c, "BM").status, *b"02", "already lit");
    assert_eq!(s.state(), State::Measuring);
    assert_eq!(ask(&mut s, &mut c, "QT").status, *b"00");
    assert_eq!(s.state(), State::Standby);
}

#[test]
fn single_scans_need_the_laser_and_group_to_the_nearest() {
    let (mut s, mut c) = (Session::new(params()), DeviceClock::new(0));
    assert_eq!(ask(&mut s, &mut c, "GD0000075000").status, *b"10", "laser off");
    ask(&mut s, &mut c, "BM");
    let gd = ask(&mut s, &mut c, "GD0000075000");
    let scan = decode_scan(&gd.data_lines().unwrap(), 751, false).unwrap();
    assert_eq!(scan.ranges_mm[0], 1000);
    assert_eq!(scan.ranges_mm[5], 1, "no return is sent as error code 1");
    assert_eq!(scan.ranges_mm[750], 1750);
    let ge = ask(&mut s, &mut c, "GE0004001003;grp");
    let scan = decode_scan(&ge.data_lines().unwrap(), 3, true).unwrap();
    // Groups of 3 from step 4: {4, 5, 6} → nearest valid is step 4 (5 has no return), {7,8,9} → 7.
    assert_eq!(scan.ranges_mm, vec![1004, 1007, 1010]);
    assert_eq!(scan.intensity, Some(vec![4, 7, 10]));
    assert_eq!(ask(&mut s, &mut c, "GD0000075100").status, *b"04", "end past AMAX");
    assert_eq!(ask(&mut s, &mut c, "GD0100005000").status, *b"05", "end before start");
    assert_eq!(ask(&mut s, &mut c, "XY").status, *b"0E");
}

#[test]
fn a_counted_stream_sends_its_scans_then_ends() {
    let (mut s, mut c) = (Session::new(params()), DeviceClock::new(1000));
    let before = c.elapsed_ms();
    assert_eq!(ask(&mut s, &mut c, "MD0000075001102;abc").status, *b"00");
    assert_eq!(s.state(), State::Measuring, "MD lights the laser");
    let period = 60_000.0 / 900.0;
    let first_ms = s.next_stream_ms().unwrap();
    let k = first_ms / period;
    assert!(
        (k - k.round()).abs() < 1e-9 && first_ms >= before && first_ms < c.elapsed_ms() + period,
        "the first scan after the request: {first_ms} ms"
    );
    let mut remaining = Vec::new();
    while s.next_stream_ms().is_some() {
        let bytes = s.stream_reply(&Ramp).unwrap();
        let mut reader = ReplyReader::new();
        reader.feed(&bytes);
        let r = reader.next_reply().unwrap().unwrap();
        assert_eq!(r.status, *b"99");
        let echo = String::from_utf8(r.echo.clone()).unwrap();
        assert!(echo.starts_with("MD00000750011") && echo.ends_with(";abc"), "{echo}");
        remaining.push(echo[13..15].to_string());
        let scan = decode_scan(&r.data_lines().unwrap(), 751, false).unwrap();
        assert_eq!(
            scan.device_ms,
            ((first_ms + period * 2.0 * (remaining.len() - 1) as f64) as u64 % (1 << 24)) as u32,
            "one skipped between two sent"
        );
    }
    assert_eq!(remaining, vec!["01", "00"]);
    assert_eq!(s.state(), State::Measuring, "the laser stays on after a counted stream");
}

#[test]
fn stamps_wrap_at_24_bits() {
    let (mut s, mut c) = (Session::new(params()), DeviceClock::new((1 << 24) - 100));
    ask(&mut s, &mut c, "MD0000075000000");
    let mut stamps = Vec::new();
    for _ in 0..3 {
        let bytes = s.stream_reply(&Ramp).unwrap();
        let mut reader = ReplyReader::new();
        reader.feed(&bytes);
        let r = reader.next_reply().unwrap().unwrap();
        stamps.push(decode_scan(&r.data_lines().unwrap(), 751, false).unwrap().device_ms);
    }
    assert!(stamps[0] > (1 << 24) - 100 && stamps[2] < 200, "{stamps:?}");
}

#[test]
fn garbage_gets_a_status_never_a_panic() {
    let (mut s, mut c) = (Session::new(params()), DeviceClock::new(0));
    for line in ["", "%", "G", "GD", "GDxxxxxxxxxx", "MD000007500", "TM9", "BM;01234567890123456789", "\u{7f}\u{0}"] {
        let bytes = s.handle(line.as_bytes(), &mut c, &Ramp);
        let mut reader = ReplyReader::new();
        reader.feed(&bytes);
        let reply = reader.next_reply().unwrap().unwrap();
        assert_ne!(reply.status, *b"00", "{line:?} must be refused");
    }
}
