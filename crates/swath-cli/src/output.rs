//! Human output (small aligned tables), JSON output, error messages and progress bars.

use indicatif::{ProgressBar, ProgressStyle};

/// A small two-or-more-column table printed with aligned columns.
#[derive(Debug, Default)]
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with the given column headings.
    pub fn new(header: &[&str]) -> Self {
        Self { header: header.iter().map(|s| s.to_string()).collect(), rows: Vec::new() }
    }

    /// Appends one row.
    pub fn row<S: ToString>(&mut self, cells: &[S]) -> &mut Self {
        self.rows.push(cells.iter().map(ToString::to_string).collect());
        self
    }

    /// Renders the table: heading, a rule, the rows; numbers right-aligned.
    pub fn render(&self) -> String {
        let cols = self.header.len().max(self.rows.iter().map(Vec::len).max().unwrap_or(0));
        let width = |c: usize| {
            std::iter::once(&self.header).chain(&self.rows).filter_map(|r| r.get(c)).map(|s| s.chars().count()).max().unwrap_or(0)
        };
        let widths: Vec<usize> = (0..cols).map(width).collect();
        let line = |cells: &[String]| {
            let parts: Vec<String> = (0..cols)
                .map(|c| {
                    let cell = cells.get(c).map(String::as_str).unwrap_or("");
                    if c > 0 && looks_numeric(cell) {
                        format!("{cell:>w$}", w = widths[c])
                    } else {
                        format!("{cell:<w$}", w = widths[c])
                    }
                })
                .collect();
            parts.join("  ").trim_end().to_string()
        };
        let mut out = String::new();
        if !self.header.is_empty() {
            out.push_str(&line(&self.header));
            out.push('\n');
            out.push_str(&widths.iter().map(|w| "─".repeat(*w)).collect::<Vec<_>>().join("  "));
            out.push('\n');
        }
        for r in &self.rows {
            out.push_str(&line(r));
            out.push('\n');
        }
        out
    }

    /// Prints the table on stdout.
    pub fn print(&self) {
        emit(&self.render());
    }
}

fn looks_numeric(s: &str) -> bool {
    !s.is_empty() && s.trim_start_matches(['-', '+']).chars().all(|c| c.is_ascii_digit() || c == '.' || c == 'e' || c == '-')
}

/// Prints a JSON value on stdout, pretty.
pub fn print_json(value: &serde_json::Value) {
    emit(&(serde_json::to_string_pretty(value).unwrap_or_else(|_| value.to_string()) + "\n"));
}

/// Writes `text` to stdout. A closed pipe (`swath … | head`) ends the program quietly, like
/// any Unix tool, instead of panicking.
pub fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// The error and its causes, outermost first, joined by `: `; a cause whose text an outer
/// message already carries (an OS error a library quoted) is said once, not twice.
pub fn error_message(err: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in err.chain() {
        let text = cause.to_string();
        if !parts.iter().any(|p| p.contains(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ")
}

/// The first paragraph of clap's rendered usage error on one line, without `error: `.
pub fn usage_message(rendered: &str) -> String {
    let paragraph: Vec<&str> = rendered.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
    let text = paragraph.join(" ");
    text.strip_prefix("error: ").unwrap_or(&text).to_string()
}

/// A byte-progress bar for reads and writes; hidden for JSON output or when stderr is not a terminal.
pub fn bytes_bar(total: u64, message: &str, json: bool) -> ProgressBar {
    bar(total, message, "{msg:>12} [{bar:32}] {bytes}/{total_bytes} {bytes_per_sec}", json)
}

/// A count-progress bar (profiles, sweeps, …); hidden for JSON output or when stderr is not a terminal.
pub fn count_bar(total: u64, message: &str, json: bool) -> ProgressBar {
    bar(total, message, "{msg:>12} [{bar:32}] {pos}/{len} {per_sec} eta {eta}", json)
}

/// A progress bar drawn with an indicatif `template`, or a hidden one for JSON output.
fn bar(total: u64, message: &str, template: &str, json: bool) -> ProgressBar {
    if json {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    let style = ProgressStyle::with_template(template).unwrap_or_else(|_| ProgressStyle::default_bar()).progress_chars("=> ");
    bar.set_style(style);
    bar.set_message(message.to_string());
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quoted_os_error_is_said_once() {
        let os = std::io::Error::from_raw_os_error(2);
        let quoted = format!("cannot read a.ply: {os}");
        let err = anyhow::Error::new(os).context(quoted).context("reading the cloud");
        let message = error_message(&err);
        assert_eq!(message.matches("os error 2").count(), 1, "{message}");
        assert!(message.starts_with("reading the cloud: cannot read a.ply: "), "{message}");
    }

    #[test]
    fn usage_message_is_the_first_line_without_prefix() {
        assert_eq!(usage_message("error: unexpected argument '-x' found\n\nUsage: swath\n"), "unexpected argument '-x' found");
        let missing = "error: the following required arguments were not provided:\n  --to <TO>\n\nUsage: swath pose\n";
        assert_eq!(usage_message(missing), "the following required arguments were not provided: --to <TO>");
    }

    #[test]
    fn table_aligns_numbers_right() {
        let mut t = Table::new(&["name", "value"]);
        t.row(&["a", "1.5"]).row(&["long name", "10"]);
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[2], "a            1.5");
        assert_eq!(lines[3], "long name     10");
    }
}
