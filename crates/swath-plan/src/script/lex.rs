//! Splitting a script into lines of words: `#` starts a comment that runs to the end of the
//! line, words are separated by white space, and every word keeps its 1-based column
//! (characters) so that errors can point at it.

/// One word of a script line and where it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Word<'a> {
    /// The word's text.
    pub text: &'a str,
    /// Column of its first character, from 1 (characters, not bytes).
    pub column: usize,
}

/// A line of a script that holds at least one word.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScriptLine<'a> {
    /// Line number, from 1.
    pub line: usize,
    /// The words, in order; never empty.
    pub words: Vec<Word<'a>>,
}

/// The non-empty lines of `text` (blank and comment-only lines are dropped).
pub fn script_lines(text: &str) -> Vec<ScriptLine<'_>> {
    text.lines()
        .enumerate()
        .filter_map(|(i, raw)| {
            let code = raw.split('#').next().unwrap_or("");
            let words = words(code);
            (!words.is_empty()).then_some(ScriptLine { line: i + 1, words })
        })
        .collect()
}

/// The white-space separated words of `code` with their columns.
fn words(code: &str) -> Vec<Word<'_>> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None; // (byte offset, column)
    let mut column = 0;
    for (byte, ch) in code.char_indices() {
        column += 1;
        match (ch.is_whitespace(), start) {
            (false, None) => start = Some((byte, column)),
            (true, Some((b, c))) => {
                out.push(Word { text: &code[b..byte], column: c });
                start = None;
            }
            _ => {}
        }
    }
    if let Some((b, c)) = start {
        out.push(Word { text: &code[b..], column: c });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_keep_their_columns_and_comments_are_dropped() {
        let lines = script_lines("# head\n\n  speed\t100 # mm/s\nline a,b  c\n");
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].line, 3);
        assert_eq!(lines[0].words, vec![Word { text: "speed", column: 3 }, Word { text: "100", column: 9 }]);
        assert_eq!(lines[1].words[2], Word { text: "c", column: 11 });
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        let lines = script_lines("φφ x");
        assert_eq!(lines[0].words[1].column, 4);
    }
}
