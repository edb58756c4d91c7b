//! SCIP 2.0 reply frames, and the incremental reader that cuts them out of a byte stream.
//!
//! A reply is lines ended by a line feed (LF), the whole reply by an empty line:
//!
//! ```text
//! GD0000075000     echo of the request, as received (no checksum)
//! 00P              status: two characters and their checksum
//! 0Dh9             data lines: up to 64 characters, each with its checksum …
//!                  an empty line ends the reply
//! ```
//!
//! A request is one line, ended by LF, CR or CR LF.

use crate::error::{Error, Result};
use crate::hokuyo::encoding::{strip_checksum, with_checksum};

/// The longest data block of one line, characters (the checksum comes after it).
pub const BLOCK_CHARS: usize = 64;

/// One reply: the echo, the two-character status and the data lines as received.
///
/// Data lines keep their checksum character: most are `data` + checksum of `data` (scan
/// blocks, time stamps, `%ST`), but the key–value lines of `PP`/`VV`/`II` are `KEY:VALUE;` +
/// checksum of `KEY:VALUE` — so each reader verifies its own kind ([`Reply::data_lines`],
/// [`crate::hokuyo::params::key_values`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reply {
    /// The request as the device received it (without its line end).
    pub echo: Vec<u8>,
    /// The status code, e.g. `*b"00"` (success) or `*b"99"` (streamed scan data).
    pub status: [u8; 2],
    /// The data lines as on the wire, each with its checksum character, without line feeds.
    pub raw_lines: Vec<Vec<u8>>,
}

impl Reply {
    /// A reply with no data lines.
    pub fn status_only(echo: &[u8], status: [u8; 2]) -> Self {
        Self { echo: echo.to_vec(), status, raw_lines: Vec::new() }
    }

    /// A reply whose data lines are `data` + checksum (each of `lines` gets its checksum).
    pub fn with_data(echo: &[u8], status: [u8; 2], lines: &[Vec<u8>]) -> Self {
        Self { echo: echo.to_vec(), status, raw_lines: lines.iter().map(|l| with_checksum(l)).collect() }
    }

    /// The reply as it goes on the wire: echo, status with checksum, each data line, the empty
    /// line.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(8 + self.echo.len() + self.raw_lines.iter().map(|l| l.len() + 1).sum::<usize>());
        out.extend_from_slice(&self.echo);
        out.push(b'\n');
        out.extend_from_slice(&with_checksum(&self.status));
        out.push(b'\n');
        for line in &self.raw_lines {
            out.extend_from_slice(line);
            out.push(b'\n');
        }
        out.push(b'\n');
        out
    }

    /// A reply from its bytes without the final empty line (`echo LF status LF data LF …`), the
    /// status's checksum verified.
    pub fn parse(frame: &[u8]) -> Result<Self> {
        let mut lines = frame.split(|&b| b == b'\n');
        let echo = lines.next().unwrap_or_default().to_vec();
        let what = format!("status line of the reply to '{}'", String::from_utf8_lossy(&echo));
        let status_line = lines.next().ok_or_else(|| Error::malformed(&what, "the reply ends after its echo"))?;
        let status = strip_checksum(status_line, &what)?;
        let status: [u8; 2] =
            status.try_into().map_err(|_| Error::malformed(&what, format!("{} status characters, not 2", status.len())))?;
        Ok(Self { echo, status, raw_lines: lines.map(<[u8]>::to_vec).collect() })
    }

    /// The data lines without their checksums, each verified (`data` + checksum of `data`).
    pub fn data_lines(&self) -> Result<Vec<&[u8]>> {
        let echo = String::from_utf8_lossy(&self.echo);
        self.raw_lines
            .iter()
            .enumerate()
            .map(|(i, line)| strip_checksum(line, &format!("data line {} of the reply to '{echo}'", i + 1)))
            .collect()
    }
}

/// Cuts replies out of a byte stream as it arrives (sans-IO: feed it what the socket gave).
#[derive(Debug, Default)]
pub struct ReplyReader {
    buffer: Vec<u8>,
}

/// The most a reply may hold before the reader gives up on finding its end, bytes (a full
/// 1081-step scan with intensities is about 6.7 kB).
pub const MAX_REPLY_BYTES: usize = 1 << 20;

impl ReplyReader {
    /// An empty reader.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends bytes received from the device.
    pub fn feed(&mut self, bytes: &[u8]) {
        self.buffer.extend_from_slice(bytes);
    }

    /// The next complete reply, if one has arrived: `Ok(None)` while it is incomplete; an
    /// error for a malformed reply (which is consumed, so the stream can go on) or for more than
    /// [`MAX_REPLY_BYTES`] without an end.
    pub fn next_reply(&mut self) -> Result<Option<Reply>> {
        let Some(end) = self.buffer.windows(2).position(|w| w == b"\n\n") else {
            if self.buffer.len() > MAX_REPLY_BYTES {
                self.buffer.clear();
                return Err(Error::malformed(
                    "SCIP reply",
                    format!("more than {MAX_REPLY_BYTES} bytes without the empty line that ends a reply"),
                ));
            }
            return Ok(None);
        };
        let frame: Vec<u8> = self.buffer.drain(..end + 2).collect();
        Reply::parse(&frame[..end]).map(Some)
    }
}

/// Splits one request line out of `buffer` (ended by LF, CR or CR LF), removing it and its line
/// end; `None` when no complete line is there yet.
pub fn take_request_line(buffer: &mut Vec<u8>) -> Option<Vec<u8>> {
    let end = buffer.iter().position(|&b| b == b'\n' || b == b'\r')?;
    let mut consumed = end + 1;
    if buffer[end] == b'\r' && buffer.get(end + 1) == Some(&b'\n') {
        consumed += 1;
    }
    let line = buffer[..end].to_vec();
    buffer.drain(..consumed);
    Some(line)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reply_survives_the_wire_in_pieces() {
        let reply = Reply::with_data(b"TM1", *b"00", &[b"0Dh9".to_vec()]);
        let bytes = reply.to_bytes();
        // checksum("0Dh9") = (48 + 68 + 104 + 57) & 0x3F + 0x30 = 'E'
        assert_eq!(bytes, b"TM1\n00P\n0Dh9E\n\n");
        let mut reader = ReplyReader::new();
        for chunk in bytes.chunks(3) {
            assert!(reader.buffer.len() < bytes.len());
            reader.feed(chunk);
        }
        let got = reader.next_reply().unwrap().unwrap();
        assert_eq!(got.data_lines().unwrap(), vec![&b"0Dh9"[..]]);
        assert_eq!(got, reply);
        assert_eq!(reader.next_reply().unwrap(), None);
    }

    #[test]
    fn a_corrupted_line_is_an_error_and_the_stream_goes_on() {
        let mut reader = ReplyReader::new();
        reader.feed(b"BM\n00Q\n\nTM1\n00P\n0Dh9F\n\nQT\n00P\n\n");
        assert!(reader.next_reply().unwrap_err().to_string().contains("checksum"));
        let bad_data = reader.next_reply().unwrap().unwrap();
        assert!(bad_data.data_lines().unwrap_err().to_string().contains("computed 'E', received 'F'"));
        assert_eq!(reader.next_reply().unwrap().unwrap().echo, b"QT");
    }

    #[test]
    fn requests_end_with_lf_cr_or_crlf() {
        let mut buffer = b"BM\r\nQT\rTM0\nGD".to_vec();
        assert_eq!(take_request_line(&mut buffer).as_deref(), Some(&b"BM"[..]));
        assert_eq!(take_request_line(&mut buffer).as_deref(), Some(&b"QT"[..]));
        assert_eq!(take_request_line(&mut buffer).as_deref(), Some(&b"TM0"[..]));
        assert_eq!(take_request_line(&mut buffer), None);
        assert_eq!(buffer, b"GD");
    }
}
