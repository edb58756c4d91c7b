//! The keyword clauses that follow a command's positional words, in any order:
//! `profiles N` / `profiles step S`, `radius R`, `sweep L`, `segments K`, `mass KG` and the
//! angle families `phi A..B count N|step S`, `theta …`.

use super::lex::Word;
use super::range::range_values;
use super::values::{count, positive};
use crate::error::{Error, Result};

/// How many profiles a sweep takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ProfileCount {
    /// Exactly N profiles.
    Count(u64),
    /// One profile every S mm along the path (rounded to a whole number, at least 1).
    Step(f64),
}

impl ProfileCount {
    /// The number of profiles over a path `length_mm` long.
    pub fn over(self, length_mm: f64) -> u64 {
        match self {
            ProfileCount::Count(n) => n,
            ProfileCount::Step(s) => ((length_mm / s).round() as u64).max(1),
        }
    }
}

/// The value a clause carries.
#[derive(Debug, Clone, PartialEq)]
pub enum ClauseValue {
    /// `profiles …`.
    Profiles(ProfileCount),
    /// A positive length (mm) or mass (kg).
    Positive(f64),
    /// A whole number ≥ 1.
    Count(u64),
    /// An angle family, degrees.
    Angles(Vec<f64>),
}

/// The clauses of one command line.
#[derive(Debug, Clone, Default)]
pub struct Clauses {
    found: Vec<(&'static str, usize, ClauseValue)>,
}

/// Clause names and the unit of their value, for messages.
const KINDS: [(&str, &str); 7] = [
    ("profiles", "a count N or `step S` (mm)"),
    ("radius", "mm"),
    ("sweep", "mm"),
    ("segments", "a count"),
    ("mass", "kg"),
    ("phi", "deg, `A..B count N` or `A..B step S`"),
    ("theta", "deg, `A..B count N` or `A..B step S`"),
];

impl Clauses {
    /// Reads `words` as clauses, allowing only the names in `allowed`.
    pub fn parse(words: &[Word], line: usize, allowed: &[&'static str]) -> Result<Self> {
        let mut clauses = Clauses::default();
        let mut i = 0;
        while i < words.len() {
            let key = words[i];
            let Some(&name) = allowed.iter().find(|n| **n == key.text) else {
                let list = allowed.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
                return Err(Error::script(line, key.column, format!("unexpected '{}': expected {list}", key.text)));
            };
            if clauses.found.iter().any(|(n, _, _)| *n == name) {
                return Err(Error::script(line, key.column, format!("`{name}` is given twice")));
            }
            let (value, used) = clause_value(name, &words[i + 1..], key, line)?;
            clauses.found.push((name, key.column, value));
            i += 1 + used;
        }
        Ok(clauses)
    }

    /// The value of clause `name`, if given.
    pub fn get(&self, name: &str) -> Option<&ClauseValue> {
        self.found.iter().find(|(n, _, _)| *n == name).map(|(_, _, v)| v)
    }

    /// The value of clause `name`, or an error at `column` (the command's) saying it is needed.
    pub fn require(&self, name: &str, line: usize, column: usize, command: &str) -> Result<&ClauseValue> {
        self.get(name).ok_or_else(|| {
            let unit = KINDS.iter().find(|(n, _)| *n == name).map_or("", |(_, u)| *u);
            Error::script(line, column, format!("`{command}` needs `{name}` ({unit})"))
        })
    }
}

/// The value of clause `name` from the words after it, and how many words it took.
fn clause_value(name: &str, rest: &[Word], key: Word, line: usize) -> Result<(ClauseValue, usize)> {
    let arg = |k: usize| {
        rest.get(k).copied().ok_or_else(|| {
            let unit = KINDS.iter().find(|(n, _)| *n == name).map_or("", |(_, u)| *u);
            Error::script(line, key.column, format!("`{name}` needs a value ({unit})"))
        })
    };
    match name {
        "profiles" => {
            let first = arg(0)?;
            if first.text == "step" {
                let s = positive(&arg(1)?, line, "profile step (mm)")?;
                Ok((ClauseValue::Profiles(ProfileCount::Step(s)), 2))
            } else {
                Ok((ClauseValue::Profiles(ProfileCount::Count(count(&first, line, "profiles", 1)?)), 1))
            }
        }
        "segments" => Ok((ClauseValue::Count(count(&arg(0)?, line, "segments", 1)?), 1)),
        "phi" | "theta" => Ok((ClauseValue::Angles(range_values(&arg(0)?, &arg(1)?, &arg(2)?, line, name)?), 3)),
        _ => {
            let unit = KINDS.iter().find(|(n, _)| *n == name).map_or("", |(_, u)| *u);
            Ok((ClauseValue::Positive(positive(&arg(0)?, line, &format!("{name} ({unit})"))?), 1))
        }
    }
}
