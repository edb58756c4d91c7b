//! The raw command line before clap sees it.
//!
//! clap takes a word that starts with `-` for an option unless it looks like a plain negative
//! number: `-8.3e-17` (a value NumPy prints) would be refused as an unknown option. Every such
//! word is rewritten to the same f64 in plain decimal notation (Rust prints the shortest digits
//! that read back to the identical number), so every numeric argument takes any f64 syntax.

use std::ffi::OsString;

/// `args` with every word that is a negative number in scientific notation written out in
/// plain notation (`-8.3e-17` → `-0.000000000000000083`); all other words unchanged.
pub fn plain_numbers(args: impl IntoIterator<Item = OsString>) -> Vec<OsString> {
    args.into_iter().map(|arg| arg.to_str().and_then(plain_negative).map_or(arg, OsString::from)).collect()
}

/// Whether `--json` is on the command line (before a `--` that ends the options).
pub fn asks_for_json(args: &[OsString]) -> bool {
    args.iter().take_while(|a| *a != "--").any(|a| a == "--json")
}

/// The plain decimal form of `word` when it is a finite negative number with an exponent.
fn plain_negative(word: &str) -> Option<String> {
    let digits = word.strip_prefix('-')?;
    let numeric = digits.starts_with(|c: char| c.is_ascii_digit() || c == '.') && digits.contains(['e', 'E']);
    let value: f64 = word.parse().ok().filter(|v: &f64| numeric && v.is_finite())?;
    Some(format!("{value}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(list: &[&str]) -> Vec<OsString> {
        list.iter().map(OsString::from).collect()
    }

    #[test]
    fn negative_exponents_become_the_same_number_in_plain_notation() {
        let out = plain_numbers(words(&["swath", "-8.3e-17", "-1e-13", "-2E2", "-1.5e-3", "-1e+3", "-.5e1"]));
        // Each word reads back to the bit-identical f64 (checked below).
        let expect = ["swath", "-0.000000000000000083", "-0.0000000000001", "-200", "-0.0015", "-1000", "-5"];
        assert_eq!(out, words(&expect));
        let given = ["-8.3e-17", "-1e-13", "-2E2", "-1.5e-3", "-1e+3", "-.5e1"];
        for (word, plain) in given.iter().zip(&expect[1..]) {
            assert_eq!(word.parse::<f64>(), plain.parse::<f64>(), "{word} must keep its exact value");
        }
    }

    #[test]
    fn options_words_and_plain_numbers_are_left_alone() {
        let keep = ["--json", "-e", "-1.5", "2e-3", "-inf", "-nan", "-1e", "-e5", "--pose-format", "-1e-3,2,3", "-"];
        assert_eq!(plain_numbers(words(&keep)), words(&keep));
    }

    #[test]
    fn json_counts_only_before_a_double_dash() {
        assert!(asks_for_json(&words(&["swath", "info", "--json", "x"])));
        assert!(!asks_for_json(&words(&["swath", "info", "--", "--json"])));
        assert!(!asks_for_json(&words(&["swath", "info", "--jsonx"])));
    }
}
