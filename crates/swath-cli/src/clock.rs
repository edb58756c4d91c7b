//! Wall-clock stamps for the files the CLI writes.

/// The current UTC time as RFC 3339 to the second, e.g. `2026-12-12T11:00:00Z`.
pub fn now_rfc3339() -> String {
    format!("{:.0}", jiff::Timestamp::now())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamp_is_rfc3339_to_the_second_and_parses_back_as_now() {
        let stamp = now_rfc3339();
        assert_eq!(stamp.len(), "2026-12-12T11:00:00Z".len(), "{stamp}");
        assert!(stamp.ends_with('Z'), "{stamp}");
        let parsed: jiff::Timestamp = stamp.parse().expect("RFC 3339");
        let age = jiff::Timestamp::now().as_second() - parsed.as_second();
        assert!((0..=2).contains(&age), "{stamp} is {age} s from now");
    }
}
