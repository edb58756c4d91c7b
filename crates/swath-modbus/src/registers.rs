//! The register image and the new-part handshake (docs/modbus.md):
//!
//! 1. a measurement read from the file counts in `sequence`; when no job is waiting for the
//!    robot it is published at once: `ready` → 0, the part's registers written, `job` + 1,
//!    `ready` → 1 — all inside one lock, so no request ever sees it half done;
//! 2. while a job is unacknowledged (`ready` = 1) its registers never change: a newer measurement
//!    waits (`pending` = 1; a still newer one replaces it, so `sequence` − `job` counts the ones
//!    the robot skipped or has yet to get);
//! 3. the robot reads `ready`, `job` and the part (as many reads as it likes), then writes the
//!    job number to `ack`: `ready` → 0, and a pending measurement is published as the next job.

use tokio_modbus::ExceptionCode;

use crate::map::{self, map_len, u32_words, words_u32, MAP_VERSION, MAX_READ, MAX_WRITE};

/// The holding registers of the map and the handshake's state.
#[derive(Debug, Clone)]
pub struct Registers {
    words: Vec<u16>,
    job: u32,
    sequence: u32,
    ready: bool,
    pending: Option<Vec<u16>>,
}

impl Registers {
    /// An empty map of `rim_count` rim points: no job, not ready.
    pub fn new(rim_count: usize) -> Registers {
        let mut words = vec![0_u16; map_len(rim_count)];
        words[usize::from(map::VERSION)] = MAP_VERSION;
        words[usize::from(map::RIM_COUNT)] = u16::try_from(rim_count).unwrap_or(u16::MAX);
        Registers { words, job: 0, sequence: 0, ready: false, pending: None }
    }

    /// A new measurement, its registers from [`map::CENTER_X`] on ([`map::encode_part`]):
    /// published now, or pending while the current job is unacknowledged.
    pub fn offer(&mut self, part: Vec<u16>) {
        self.sequence = self.sequence.wrapping_add(1);
        if self.ready {
            self.pending = Some(part);
        } else {
            self.publish(part);
        }
        self.refresh_header();
    }

    /// The job counter (0 before the first job).
    pub fn job(&self) -> u32 {
        self.job
    }

    /// The measurements offered so far.
    pub fn sequence(&self) -> u32 {
        self.sequence
    }

    /// Whether a job waits for the robot's acknowledgement.
    pub fn ready(&self) -> bool {
        self.ready
    }

    /// Whether a newer measurement waits for the acknowledgement.
    pub fn pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Function 3: `quantity` registers from `address`.
    ///
    /// # Errors
    /// Illegal data value for a quantity of 0 or over 125; illegal data address past the map.
    pub fn read(&self, address: u16, quantity: u16) -> Result<Vec<u16>, ExceptionCode> {
        if quantity == 0 || quantity > MAX_READ {
            return Err(ExceptionCode::IllegalDataValue);
        }
        let (start, end) = (usize::from(address), usize::from(address) + usize::from(quantity));
        self.words.get(start..end).map(<[u16]>::to_vec).ok_or(ExceptionCode::IllegalDataAddress)
    }

    /// Functions 6 and 16: `values` from `address`; only the two `ack` registers are writable.
    /// Writing the current job's number there acknowledges it.
    ///
    /// # Errors
    /// Illegal data value for no value or over 123; illegal data address for any register
    /// outside `ack` (read-only or past the map), the write then not applied at all.
    pub fn write(&mut self, address: u16, values: &[u16]) -> Result<(), ExceptionCode> {
        if values.is_empty() || values.len() > usize::from(MAX_WRITE) {
            return Err(ExceptionCode::IllegalDataValue);
        }
        let (start, end) = (usize::from(address), usize::from(address) + values.len());
        let ack = usize::from(map::ACK);
        if start < ack || end > ack + 2 {
            return Err(ExceptionCode::IllegalDataAddress);
        }
        self.words[start..end].copy_from_slice(values);
        let acked = words_u32(self.words[ack], self.words[ack + 1]);
        if self.ready && acked == self.job {
            self.ready = false;
            if let Some(part) = self.pending.take() {
                self.publish(part);
            }
        }
        self.refresh_header();
        Ok(())
    }

    fn publish(&mut self, part: Vec<u16>) {
        self.ready = false;
        let from = usize::from(map::CENTER_X);
        let n = part.len().min(self.words.len() - from);
        self.words[from..from + n].copy_from_slice(&part[..n]);
        self.job = self.job.wrapping_add(1);
        self.ready = true;
    }

    fn refresh_header(&mut self) {
        let w = &mut self.words;
        w[usize::from(map::READY)] = u16::from(self.ready);
        w[usize::from(map::JOB)..usize::from(map::JOB) + 2].copy_from_slice(&u32_words(self.job));
        w[usize::from(map::SEQUENCE)..usize::from(map::SEQUENCE) + 2].copy_from_slice(&u32_words(self.sequence));
        w[usize::from(map::PENDING)] = u16::from(self.pending.is_some());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(fill: u16) -> Vec<u16> {
        vec![fill; map_len(2) - usize::from(map::CENTER_X)]
    }

    #[test]
    fn handshake_holds_a_job_until_acknowledged() {
        let mut r = Registers::new(2);
        assert_eq!(r.read(0, 10).expect("header"), vec![1, 0, 0, 0, 0, 0, 0, 2, 0, 0]);
        r.offer(part(7));
        assert_eq!(r.read(0, 8).expect("header"), vec![1, 1, 0, 1, 0, 1, 0, 2]);
        r.offer(part(8)); // arrives while job 1 is unacknowledged: waits
        assert_eq!(r.read(10, 1).expect("part"), vec![7]);
        assert_eq!(r.read(0, 8).expect("header"), vec![1, 1, 0, 1, 0, 2, 1, 2]);
        assert_eq!(r.write(8, &[0, 5]), Ok(())); // a wrong job number acknowledges nothing
        assert!(r.ready() && r.job() == 1);
        assert_eq!(r.write(9, &[1]), Ok(())); // job 1 acknowledged: job 2 published
        assert_eq!(r.read(0, 8).expect("header"), vec![1, 1, 0, 2, 0, 2, 0, 2]);
        assert_eq!(r.read(10, 1).expect("part"), vec![8]);
        r.write(8, &[0, 2]).expect("ack");
        assert!(!r.ready() && !r.pending());
    }

    #[test]
    fn the_worked_example_of_docs_modbus_md() {
        // The 25 mm square of docs/modbus.md; words computed there by hand (two's complement).
        let m = crate::Measurement {
            center: [412.5, -87.5],
            border: vec![[400.0, -100.0], [400.0, -75.0], [425.0, -75.0], [425.0, -100.0]],
            border_height_mm: 10.4321,
            top_height_mm: 12.8071,
        };
        let mut r = Registers::new(8);
        r.offer(map::encode_part(&m, 8).expect("fits"));
        assert_eq!(r.read(0, 18).expect("header"), vec![1, 1, 0, 1, 0, 1, 0, 8, 0, 0, 6, 19284, 65534, 43572, 0, 10432, 0, 12807]);
        assert_eq!(r.read(18, 82).expect("reserved"), vec![0; 82]);
        let rim = r.read(100, 32).expect("rim");
        let want: [[u16; 4]; 8] = [
            [6, 6784, 65534, 31072],
            [6, 6784, 65534, 43572],
            [6, 6784, 65534, 56072],
            [6, 19284, 65534, 56072],
            [6, 31784, 65534, 56072],
            [6, 31784, 65534, 43572],
            [6, 31784, 65534, 31072],
            [6, 19284, 65534, 31072],
        ];
        assert_eq!(rim, want.concat());
        assert_eq!(r.read(132, 1), Err(ExceptionCode::IllegalDataAddress));
    }

    #[test]
    fn bad_requests_are_exceptions() {
        let mut r = Registers::new(2);
        let len = map_len(2) as u16;
        assert_eq!(r.read(len - 1, 1).map(|v| v.len()), Ok(1));
        assert_eq!(r.read(len - 1, 2), Err(ExceptionCode::IllegalDataAddress));
        assert_eq!(r.read(u16::MAX, 125), Err(ExceptionCode::IllegalDataAddress));
        assert_eq!(r.read(0, 0), Err(ExceptionCode::IllegalDataValue));
        assert_eq!(r.read(0, 126), Err(ExceptionCode::IllegalDataValue));
        assert_eq!(r.write(1, &[1]), Err(ExceptionCode::IllegalDataAddress));
        assert_eq!(r.write(7, &[1, 0]), Err(ExceptionCode::IllegalDataAddress)); // straddles rim_count
        assert_eq!(r.write(9, &[1, 0]), Err(ExceptionCode::IllegalDataAddress));
        assert_eq!(r.write(8, &[]), Err(ExceptionCode::IllegalDataValue));
        assert_eq!(r.read(7, 1), Ok(vec![2])); // nothing was changed by the refused writes
    }
}
