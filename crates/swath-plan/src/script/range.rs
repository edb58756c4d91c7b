//! An angle family `A..B count N` or `A..B step S` (degrees): N evenly spaced values from A
//! to B inclusive, or A, A + S, …, B where B − A must be a whole number of steps.

use super::lex::Word;
use super::values::{count, number, positive};
use crate::error::{Error, Result};

/// Relative slack allowed when B − A is checked for a whole number of steps.
const STEP_SLACK: f64 = 1e-9;

/// The values of the range in `range` (`A..B`) spaced by the clause `how` (`count` or `step`)
/// and its argument `arg`; `what` names the family in messages (e.g. `phi`).
pub fn range_values(range: &Word, how: &Word, arg: &Word, line: usize, what: &str) -> Result<Vec<f64>> {
    let (a, b) = bounds(range, line, what)?;
    match how.text {
        "count" => {
            let n = count(arg, line, &format!("{what} count"), 1)?;
            if n == 1 && a != b {
                return Err(Error::script(line, arg.column, format!("{what} count 1 needs a range of one value (A..A), got {a}..{b}")));
            }
            Ok(linspace(a, b, n))
        }
        "step" => {
            let s = positive(arg, line, &format!("{what} step (deg)"))?;
            let steps = (b - a) / s;
            let whole = steps.round();
            if (steps - whole).abs() > STEP_SLACK * steps.abs().max(1.0) {
                return Err(Error::script(
                    line,
                    arg.column,
                    format!("{what} {a}..{b} is not a whole number of {s}° steps ({steps:.4} steps)"),
                ));
            }
            Ok(linspace(a, b, whole as u64 + 1))
        }
        other => Err(Error::script(line, how.column, format!("{what} {a}..{b} must be followed by `count N` or `step S`, got '{other}'"))),
    }
}

/// `A..B` with A ≤ B.
fn bounds(range: &Word, line: usize, what: &str) -> Result<(f64, f64)> {
    let Some((a_text, b_text)) = range.text.split_once("..") else {
        return Err(Error::script(line, range.column, format!("{what}: expected a range A..B (deg), got '{}'", range.text)));
    };
    let a = number(&Word { text: a_text, column: range.column }, line, &format!("{what} start (deg)"))?;
    let b_column = range.column + a_text.chars().count() + 2;
    let b = number(&Word { text: b_text, column: b_column }, line, &format!("{what} end (deg)"))?;
    if b < a {
        return Err(Error::script(line, range.column, format!("{what} range {a}..{b} runs backwards; write the smaller bound first")));
    }
    Ok((a, b))
}

/// `n` values from `a` to `b` inclusive (just `a` when n = 1).
fn linspace(a: f64, b: f64, n: u64) -> Vec<f64> {
    if n == 1 {
        return vec![a];
    }
    (0..n).map(|k| a + (b - a) * k as f64 / (n - 1) as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(text: &str, column: usize) -> Word<'_> {
        Word { text, column }
    }

    #[test]
    fn count_and_step_give_the_same_family() {
        let by_count = range_values(&w("-40..40", 5), &w("count", 13), &w("3", 19), 1, "phi").expect("count");
        let by_step = range_values(&w("-40..40", 5), &w("step", 13), &w("40", 18), 1, "phi").expect("step");
        assert_eq!(by_count, vec![-40.0, 0.0, 40.0]);
        assert_eq!(by_step, by_count);
    }

    #[test]
    fn a_step_that_does_not_divide_the_range_names_its_column() {
        let err = range_values(&w("-40..40", 5), &w("step", 13), &w("30", 18), 7, "phi").expect_err("80/30");
        let text = err.to_string();
        assert!(text.starts_with("line 7, column 18:"), "{text}");
    }

    #[test]
    fn a_bad_end_points_at_the_end() {
        let err = range_values(&w("-40..4x", 5), &w("count", 13), &w("3", 19), 2, "phi").expect_err("4x");
        assert!(err.to_string().starts_with("line 2, column 10:"), "{err}");
    }
}
