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

/// The longest quoted value a message shows whole, characters.
const QUOTED_WHOLE: usize = 64;
/// How much of a longer one it shows.
const QUOTED_SHOWN: usize = 40;

/// `message` with every quoted value (`'…'`) longer than 64 characters cut to its first 40 and
/// the count of the rest: an error line stays readable whatever the input was (a 128 KiB value
/// gave a 262 KB line).
pub fn readable(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(1024));
    let mut rest = message;
    while let Some(open) = rest.find('\'') {
        out.push_str(&rest[..=open]);
        let after = &rest[open + 1..];
        let Some(close) = after.find('\'') else {
            rest = after;
            break;
        };
        let quoted = &after[..close];
        let n = quoted.chars().count();
        if n > QUOTED_WHOLE {
            let shown: String = quoted.chars().take(QUOTED_SHOWN).collect();
            out.push_str(&format!("{shown}… ({} more characters)", n - QUOTED_SHOWN));
        } else {
            out.push_str(quoted);
        }
        out.push('\'');
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The result of a command.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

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
