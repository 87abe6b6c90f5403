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

/// The result of a command.
pub type Result<T, E = Error> = std::result::Result<T, E>;
