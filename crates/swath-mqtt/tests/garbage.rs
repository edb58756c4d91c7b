//! Seeded mutations of valid payloads through every parser: errors, never a panic.

use swath_mqtt::protocol::{parse_command, DeviceState, Reply, RobotState};

const SEEDS: [&str; 4] = [
    r#"{"X":100.5,"Y":-20,"Z":380,"A":90,"B":0,"C":180,"t":1765780000123456789,"seq":42}"#,
    r#"{"command":"MoveLinear","id":"m1","args":{"target":{"X":1,"Y":2,"Z":3,"A":0,"B":0,"C":180},"speed_mm_s":30}}"#,
    r#"{"id":"c-18","ok":false,"error":{"code":"wrong_state","message":"stop before start"}}"#,
    r#"{"t_nanos":1,"mode":"capturing","profiles":3,"points":9,"sync":{"source":"arrival","latency_ms":8,"sigma_ms":null}}"#,
];

/// xorshift64*: a fixed, dependency-free sequence.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[test]
fn mutated_payloads_never_panic() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let interesting = [b'{', b'}', b'[', b']', b'"', b':', b',', b'-', b'.', b'e', b'0', b'9', b'n', 0xff, 0x00, b'\\'];
    let mut parsed = [0usize; 4];
    for round in 0..20_000 {
        let mut bytes = SEEDS[round % SEEDS.len()].as_bytes().to_vec();
        for _ in 0..1 + rng.below(4) {
            let at = rng.below(bytes.len().max(1));
            match rng.below(4) {
                0 if !bytes.is_empty() => {
                    bytes.remove(at);
                }
                1 => bytes.insert(at, interesting[rng.below(interesting.len())]),
                2 if !bytes.is_empty() => bytes[at] = interesting[rng.below(interesting.len())],
                _ => bytes.truncate(at),
            }
        }
        parsed[0] += usize::from(RobotState::parse(&bytes).is_ok());
        parsed[1] += usize::from(parse_command(&bytes).is_ok());
        parsed[2] += usize::from(Reply::parse(&bytes).is_ok());
        parsed[3] += usize::from(DeviceState::parse(&bytes).is_ok());
        if let Err(reply) = parse_command(&bytes) {
            assert!(!reply.is_ok());
            assert!(Reply::parse(&reply.to_json()).is_ok(), "the error reply is itself a valid reply");
        }
    }
    // Some mutations stay valid (a digit changed), most do not.
    assert!(parsed.iter().all(|&n| n > 0 && n < 20_000), "{parsed:?}");
}
