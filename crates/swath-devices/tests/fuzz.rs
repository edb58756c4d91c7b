//! Property-based fuzzing of every SCIP parser under stable `cargo test` (proptest): arbitrary
//! bytes, and valid telegrams with bytes flipped, cut or inserted, never panic; a parse either
//! fails with an error or yields what a correct telegram holds. The `#[ignore]`d variants run
//! 100 000 cases per parser in release (`./scripts/test` runs every ignored test in release).
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use swath_devices::hokuyo::frame::{take_request_line, Reply, ReplyReader};
use swath_devices::hokuyo::params::{key_values, SensorParameters};
use swath_devices::hokuyo::request::parse;
use swath_devices::hokuyo::scan::{decode_scan, encode_scan, Scan};

fn params() -> SensorParameters {
    SensorParameters {
        model: "UHG-08LX".into(),
        dmin_mm: 100,
        dmax_mm: 8000,
        steps_per_turn: 1000,
        first_step: 0,
        last_step: 750,
        front_step: 375,
        scan_rpm: 896,
    }
}

/// A valid streamed scan reply with 751 values (and intensities).
fn valid_scan_reply(intensity: bool, seed: u32) -> Vec<u8> {
    let scan = Scan {
        device_ms: seed & 0xFF_FFFF,
        ranges_mm: (0..751).map(|i| (seed.wrapping_mul(31).wrapping_add(i * 7919)) % 9000).collect(),
        intensity: intensity.then(|| (0..751).map(|i| (seed ^ i) % 5000).collect()),
    };
    Reply::with_data(b"MD0000075000000", *b"99", &encode_scan(&scan)).to_bytes()
}

/// A mutation of a valid telegram: flip, cut or insert bytes at random places.
fn mutated(valid: Vec<u8>) -> impl Strategy<Value = Vec<u8>> {
    let len = valid.len();
    prop::collection::vec((0..len.max(1), any::<u8>(), 0u8..3), 1..6).prop_map(move |edits| {
        let mut bytes = valid.clone();
        for (at, byte, kind) in edits {
            let at = at.min(bytes.len().saturating_sub(1));
            match kind {
                0 if !bytes.is_empty() => bytes[at] ^= byte | 1,
                1 => bytes.truncate(at),
                _ => bytes.insert(at.min(bytes.len()), byte),
            }
        }
        bytes
    })
}

/// Feeds `bytes` in chunks of `chunk` to a reader and takes every reply out; each reply that
/// parses is checked as a scan of 751 values.
fn read_all(bytes: &[u8], chunk: usize) {
    let mut reader = ReplyReader::new();
    for piece in bytes.chunks(chunk.max(1)) {
        reader.feed(piece);
        loop {
            match reader.next_reply() {
                Ok(None) => break,
                Err(_) => continue, // a malformed reply is consumed; the stream goes on
                Ok(Some(reply)) => {
                    if let Ok(scan) = reply.data_lines().and_then(|lines| decode_scan(&lines, 751, false)) {
                        assert_eq!(scan.ranges_mm.len(), 751);
                        assert!(scan.ranges_mm.iter().all(|&r| r < 1 << 18));
                    }
                }
            }
        }
    }
}

/// Runs every parser's property over `cases` cases each; returns how many cases ran in all.
fn run(cases: u32) -> u32 {
    let ran = std::sync::atomic::AtomicU32::new(0);
    let count = || ran.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    // A fresh runner per property: one runner counts its cases across runs.
    let runner = || TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
    // Requests: any bytes parse to a request or a refusal, and the echo is the line itself.
    runner()
        .run(&prop::collection::vec(any::<u8>(), 0..40), |line| {
            count();
            let p = parse(&line);
            prop_assert_eq!(p.echo, line);
            Ok(())
        })
        .unwrap();
    // Request lines out of a stream of arbitrary bytes: never more than was given.
    runner()
        .run(&prop::collection::vec(any::<u8>(), 0..200), |mut bytes| {
            count();
            let total = bytes.len();
            let mut taken = 0;
            while let Some(line) = take_request_line(&mut bytes) {
                taken += line.len() + 1;
            }
            prop_assert!(taken + bytes.len() <= total + 1 && taken <= total);
            Ok(())
        })
        .unwrap();
    // Replies: arbitrary bytes, and valid scan replies mutated, fed in arbitrary chunks.
    runner()
        .run(&(prop::collection::vec(any::<u8>(), 0..400), 1usize..64), |(bytes, chunk)| {
            count();
            read_all(&bytes, chunk);
            Ok(())
        })
        .unwrap();
    for intensity in [false, true] {
        runner()
            .run(&(any::<u32>().prop_flat_map(move |seed| mutated(valid_scan_reply(intensity, seed))), 1usize..512), |(bytes, chunk)| {
                count();
                read_all(&bytes, chunk);
                Ok(())
            })
            .unwrap();
    }
    // PP lines: valid ones mutated parse to parameters or to an error.
    let valid_pp: Vec<u8> = params().to_lines().join(&b'\n');
    runner()
        .run(&mutated(valid_pp), |bytes| {
            count();
            let lines: Vec<Vec<u8>> = bytes.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
            if let Ok(pairs) = key_values(&lines) {
                let _ = SensorParameters::from_pairs(&pairs);
            }
            Ok(())
        })
        .unwrap();
    ran.load(std::sync::atomic::Ordering::Relaxed)
}

/// The six properties above.
const PROPERTIES: u32 = 6;

#[test]
fn parsers_survive_two_thousand_mutations_each() {
    assert_eq!(run(2_000), PROPERTIES * 2_000);
}

#[test]
#[ignore = "100 000 cases per parser: run in release by ./scripts/test"]
fn parsers_survive_a_hundred_thousand_mutations_each() {
    assert_eq!(run(100_000), PROPERTIES * 100_000);
}

#[test]
fn an_unmutated_reply_decodes_to_its_scan() {
    // The control case of the mutation fuzzing: the valid telegram itself is read back whole.
    let bytes = valid_scan_reply(true, 12345);
    let mut reader = ReplyReader::new();
    reader.feed(&bytes);
    let reply = reader.next_reply().unwrap().unwrap();
    let scan = decode_scan(&reply.data_lines().unwrap(), 751, true).unwrap();
    assert_eq!(scan.device_ms, 12345);
    assert_eq!(scan.ranges_mm[1], (12345u32 * 31 + 7919) % 9000);
}
