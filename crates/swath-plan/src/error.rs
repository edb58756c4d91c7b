//! Errors of planning: a script line that cannot be read or expanded (line and column), a
//! PLAN.json that is malformed, a plan a robot program cannot be written from.

/// Result with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Why a script, a plan or a program failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A trajectory script error at a place in the script (1-based line and column, columns
    /// counted in characters).
    #[error("line {line}, column {column}: {message}")]
    Script {
        /// Line, from 1.
        line: usize,
        /// Column of the offending word, from 1 (characters).
        column: usize,
        /// What is wrong and what was expected.
        message: String,
    },
    /// PLAN.json is not valid JSON or not the plan's shape (serde's message has the line and
    /// column).
    #[error("PLAN.json: {0}")]
    PlanJson(#[from] serde_json::Error),
    /// A field of PLAN.json that parses but cannot be used, e.g. `targets[3].pose`.
    #[error("PLAN.json: {field}: {message}")]
    PlanField {
        /// The field's JSON path, e.g. `targets[3].speed_mm_s`.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A raster setting that cannot be used (`spacing`, `plane`, `direction`, …).
    #[error("raster {field}: {message}")]
    Raster {
        /// The setting, as the CLI flag names it (without `--`).
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The plan lacks what a robot program needs (a speed, a tool, a tool mass).
    #[error("{robot} program: {message}")]
    Export {
        /// The robot language, e.g. `RAPID`.
        robot: &'static str,
        /// What is missing and how to give it.
        message: String,
    },
    /// A field of a tool-path input (seams.json, a part measurement) or an option that cannot
    /// be used, e.g. `seams[0].normals[3]`.
    #[error("{input}: {field}: {message}")]
    Input {
        /// Which input: `seams.json`, `measurement`, `options`.
        input: &'static str,
        /// The field's JSON path or the option's name.
        field: String,
        /// What is wrong.
        message: String,
    },
}

impl Error {
    /// A script error at `line`, `column` (both from 1).
    pub fn script(line: usize, column: usize, message: impl Into<String>) -> Self {
        Error::Script { line, column, message: message.into() }
    }

    /// A raster setting error naming `field`.
    pub fn raster(field: &str, message: impl Into<String>) -> Self {
        Error::Raster { field: field.to_string(), message: message.into() }
    }
}
