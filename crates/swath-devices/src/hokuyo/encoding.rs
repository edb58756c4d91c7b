//! SCIP 2.0's character encoding: every value is sent as printable characters carrying six bits
//! each (`char = bits + 0x30`, most significant first), and every line ends with a checksum
//! character, `(sum of the line's bytes & 0x3F) + 0x30`.
//!
//! Widths used by the protocol: 2 characters (12 bits) for the older range format, 3 (18 bits,
//! up to 262 143) for ranges and intensities, 4 (24 bits) for the millisecond time stamp.

use crate::error::{Error, Result};

/// The SCIP checksum of `bytes`: the low six bits of their sum, plus 0x30.
pub fn checksum(bytes: &[u8]) -> u8 {
    let sum: u32 = bytes.iter().map(|&b| b as u32).sum();
    (sum & 0x3F) as u8 + 0x30
}

/// `bytes` followed by their checksum (one SCIP line without its line feed).
pub fn with_checksum(bytes: &[u8]) -> Vec<u8> {
    let mut line = bytes.to_vec();
    line.push(checksum(bytes));
    line
}

/// A line's content once its last byte, the checksum, is verified; `what` names the line in
/// the error.
pub fn strip_checksum<'a>(line: &'a [u8], what: &str) -> Result<&'a [u8]> {
    let Some((&received, content)) = line.split_last() else {
        return Err(Error::malformed(what, "an empty line where a checksum was expected"));
    };
    let computed = checksum(content);
    if computed != received {
        return Err(Error::Checksum { what: what.to_string(), computed: computed as char, received: received as char });
    }
    Ok(content)
}

/// `value` as `width` SCIP characters; `None` when it does not fit in `6 × width` bits.
pub fn encode(value: u32, width: usize) -> Option<Vec<u8>> {
    if width == 0 || width > 5 || (width < 5 && value >> (6 * width) != 0) {
        return None;
    }
    Some((0..width).rev().map(|k| ((value >> (6 * k)) & 0x3F) as u8 + 0x30).collect())
}

/// The value of SCIP characters (any width up to 5); an error for a character outside
/// 0x30..=0x6F.
pub fn decode(chars: &[u8], what: &str) -> Result<u32> {
    if chars.is_empty() || chars.len() > 5 {
        return Err(Error::malformed(what, format!("{} characters where 1 to 5 were expected", chars.len())));
    }
    chars.iter().try_fold(0u32, |value, &c| match c {
        0x30..=0x6F => Ok((value << 6) | (c - 0x30) as u32),
        _ => Err(Error::malformed(what, format!("byte 0x{c:02X} is not a SCIP data character (0x30..0x6F)"))),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_00_has_the_checksum_p_as_in_every_scip_listing() {
        // "00P" and "99b" are the status lines printed throughout the SCIP 2.0 specification.
        assert_eq!(checksum(b"00"), b'P');
        assert_eq!(checksum(b"99"), b'b');
    }

    #[test]
    fn encodes_the_specifications_worked_example() {
        // SCIP 2.0 specification, "data encoding": 1234 (0b010011_010010) → "CB".
        assert_eq!(encode(1234, 2).as_deref(), Some(&b"CB"[..]));
        assert_eq!(decode(b"CB", "t").unwrap(), 1234);
        // 5432 → 3 characters "1Dh" (000001 010100 111000).
        assert_eq!(encode(5432, 3).as_deref(), Some(&b"1Dh"[..]));
    }

    #[test]
    fn values_that_do_not_fit_are_refused() {
        assert_eq!(encode(1 << 18, 3), None);
        assert_eq!(encode((1 << 18) - 1, 3).as_deref(), Some(&b"ooo"[..]));
        assert!(decode(b"0p", "range").is_err());
        assert!(decode(b"", "range").is_err());
    }

    #[test]
    fn a_wrong_checksum_names_both_characters() {
        let err = strip_checksum(b"00Q", "status").unwrap_err().to_string();
        assert!(err.contains("computed 'P', received 'Q'"), "{err}");
        assert_eq!(strip_checksum(b"00P", "status").unwrap(), b"00");
    }
}
