//! The one error of the command layer: the user's input makes no sense, or something else
//! failed. Its message is one line, the same on the command line, the web page and in Python.

/// Why a command failed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// The input makes no sense: the command line's exit code 2, the web's 400. The message names
    /// the value and what was expected.
    #[error("{0}")]
    BadInput(String),
    /// Anything else (a failure that is not the input's): exit code 1, the web's 500.
    #[error("{0}")]
    Internal(String),
}

impl Error {
    /// Whether the failure is the user's input.
    pub fn is_bad_input(&self) -> bool {
        matches!(self, Error::BadInput(_))
    }

    /// The one-line message.
    pub fn message(&self) -> &str {
        match self {
            Error::BadInput(m) | Error::Internal(m) => m,
        }
    }

    /// A failure that is not the input's, with what was being done: `context: error`.
    pub(crate) fn internal(context: &str, error: impl std::fmt::Display) -> Error {
        Error::Internal(format!("{context}: {error}"))
    }
}

/// `invalid value 'VALUE' for 'FLAG': WHY`, in the command-line parser's own wording, for
/// values checked after parsing.
pub(crate) fn bad_value(
    flag: &str,
    value: impl std::fmt::Display,
    why: impl std::fmt::Display,
) -> Error {
    Error::BadInput(format!("invalid value '{value}' for '{flag}': {why}"))
}

/// Bad input, from any message.
pub(crate) fn bad(message: impl std::fmt::Display) -> Error {
    Error::BadInput(message.to_string())
}

impl From<handsynth_synthesis::Error> for Error {
    fn from(e: handsynth_synthesis::Error) -> Error {
        Error::BadInput(e.to_string())
    }
}

impl From<handsynth_screw::Error> for Error {
    fn from(e: handsynth_screw::Error) -> Error {
        Error::internal("the generic check", e)
    }
}

impl From<handsynth_render::RenderError> for Error {
    fn from(e: handsynth_render::RenderError) -> Error {
        Error::internal("drawing the picture", e)
    }
}

impl From<serde_json::Error> for Error {
    fn from(e: serde_json::Error) -> Error {
        Error::internal("writing JSON", e)
    }
}

impl From<csv::Error> for Error {
    fn from(e: csv::Error) -> Error {
        Error::internal("writing CSV", e)
    }
}

/// The longest quoted value, or run of characters without a space, a message shows whole.
const QUOTED_WHOLE: usize = 64;
/// How much of a longer one it shows.
const QUOTED_SHOWN: usize = 40;
/// The longest message [`readable`] gives, characters (before its note of what it left out).
const LINE_WHOLE: usize = 1000;

/// `message` as one readable line, whatever the input it quotes held:
/// - every quoted value (`'…'`) and every run of characters without a space longer than 64
///   characters cut to its first 40 and the count of the rest (a 128 KiB value gave a 262 KB
///   line; values repeated unquoted, or holding an apostrophe, escaped the quote rule: fuzzing's
///   F4, F6, F7);
/// - line breaks and other control characters written as escapes, `\n`, `\u{7}` (fuzzing's F1:
///   a value holding a line break made a message of two lines);
/// - and at most about 1000 characters in all.
pub fn readable(message: &str) -> String {
    let cut = |piece: &str, out: &mut String| {
        let n = piece.chars().count();
        if n > QUOTED_WHOLE {
            out.extend(piece.chars().take(QUOTED_SHOWN));
            out.push_str(&format!("… ({} more characters)", n - QUOTED_SHOWN));
        } else {
            out.push_str(piece);
        }
    };
    // Quoted values first.
    let mut quoted = String::with_capacity(message.len().min(4096));
    let mut rest = message;
    while let Some(open) = rest.find('\'') {
        quoted.push_str(&rest[..=open]);
        let after = &rest[open + 1..];
        let Some(close) = after.find('\'') else {
            rest = after;
            break;
        };
        cut(&after[..close], &mut quoted);
        quoted.push('\'');
        rest = &after[close + 1..];
    }
    quoted.push_str(rest);
    // Then long runs without a space, and control characters.
    let mut out = String::with_capacity(quoted.len().min(4096));
    for (i, word) in quoted.split(' ').enumerate() {
        if i > 0 {
            out.push(' ');
        }
        let mut escaped = String::with_capacity(word.len());
        for c in word.chars() {
            match c {
                '\n' => escaped.push_str("\\n"),
                '\r' => escaped.push_str("\\r"),
                '\t' => escaped.push_str("\\t"),
                c if c.is_control() => escaped.push_str(&format!("\\u{{{:x}}}", u32::from(c))),
                c => escaped.push(c),
            }
        }
        cut(&escaped, &mut out);
    }
    let n = out.chars().count();
    if n > LINE_WHOLE {
        let mut shown: String = out.chars().take(LINE_WHOLE).collect();
        shown.push_str(&format!("… ({} more characters)", n - LINE_WHOLE));
        return shown;
    }
    out
}

/// The result of a command.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    /// Fuzzing's F1, F4, F6: a line break, a long unquoted repetition, an apostrophe inside a
    /// value.
    #[test]
    fn any_input_gives_one_bounded_line() {
        assert_eq!(
            readable("unknown option '\r' for 'mobility'"),
            "unknown option '\\r' for 'mobility'"
        );
        assert_eq!(
            readable("unknown command 'a\nb\u{7}'"),
            "unknown command 'a\\nb\\u{7}'"
        );
        let long = "9".repeat(2000);
        let line = readable(&format!(
            "invalid value '{long}' for '--trials': {long} is too large"
        ));
        assert!(line.len() < 200, "{line}");
        let quote = format!("1'{}", "x".repeat(3000));
        let line = readable(&format!(
            "invalid value '{quote}' for '--phi': '{quote}' is not a number"
        ));
        assert!(line.len() < 300, "{line}");
        let spaced = "a ".repeat(10_000);
        let line = readable(&format!("no such page: GET /{spaced}"));
        assert!(line.chars().count() < 1100, "{}", line.len());
        assert_eq!(readable("a short message, kept"), "a short message, kept");
    }

    #[test]
    fn long_quoted_values_are_cut_and_short_ones_kept() {
        let long = "9".repeat(100_000);
        let line = readable(&format!(
            "invalid value '{long}' for '--phi': '{long}' is not a number"
        ));
        assert!(line.len() < 300, "{line}");
        assert!(
            line.contains("'9999999999999999999999999999999999999999… (99960 more characters)'")
        );
        assert!(line.contains("for '--phi': "), "{line}");
        assert_eq!(
            readable("a 'short' one, an unclosed 'x"),
            "a 'short' one, an unclosed 'x"
        );
    }
}
