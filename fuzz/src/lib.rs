//! What the fuzz targets share: the one-line error check and the numbers they build inputs from.

use arbitrary::{Arbitrary, Unstructured};

/// The longest error line accepted, in characters, after the command layer's
/// [`readable`](handsynth_commands::readable) cut (which the command line and the web apply):
/// the longest fixed wording (an option list, a contact list) is about 300 characters, and
/// every value a user typed is cut to 40 when it is quoted.
pub const MAX_ERROR_CHARS: usize = 1024;

/// The characters that end a line somewhere (Unicode's mandatory breaks).
const LINE_BREAKS: [char; 7] = [
    '\n', '\r', '\u{0b}', '\u{0c}', '\u{85}', '\u{2028}', '\u{2029}',
];

/// Panics unless `message`, as the user sees it (after `readable`), is one non-empty line of at
/// most [`MAX_ERROR_CHARS`] characters. `context` says where it came from.
///
/// Findings F1, F4 to F7 and F9 (fuzz/RESULTS.md: line breaks echoed, values repeated outside
/// quotes or in double quotes, an apostrophe ending a quoted value, the 404's path) were let
/// pass here until `20eee6b` fixed them; since then every message is held to this strictly.
pub fn check_error_line(context: &str, message: &str) {
    let shown = handsynth_commands::readable(message);
    assert!(
        !shown.trim().is_empty(),
        "{context}: an empty error message"
    );
    assert!(
        !shown.contains(|c| LINE_BREAKS.contains(&c)),
        "{context}: the error is more than one line: {shown:?}"
    );
    let n = shown.chars().count();
    assert!(
        n <= MAX_ERROR_CHARS,
        "{context}: the error line is {n} characters, more than {MAX_ERROR_CHARS}: {:?}…",
        shown.chars().take(300).collect::<String>()
    );
}

/// A number as a fuzzer should try it: small decimals, values in a range, powers of ten, the
/// edges of f64, and any bit pattern.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Num {
    /// `k / 100`.
    Hundredths(i16),
    /// `k / 8`: exact binary fractions, where ties and tangencies are exact.
    Eighths(i8),
    /// `m · 10^e`.
    Scaled(i16, i8),
    /// Any bit pattern (NaN, infinities, subnormals included).
    Bits(u64),
    /// One of the values that break things.
    Special(u8),
}

impl Num {
    /// Its value.
    pub fn value(self) -> f64 {
        match self {
            Num::Hundredths(k) => f64::from(k) / 100.0,
            Num::Eighths(k) => f64::from(k) / 8.0,
            Num::Scaled(m, e) => f64::from(m) * 10f64.powi(i32::from(e)),
            Num::Bits(b) => f64::from_bits(b),
            Num::Special(k) => SPECIAL[usize::from(k) % SPECIAL.len()],
        }
    }
}

/// Edges: zero of both signs, the range bounds of a hand (1e±100), the f64 limits, non-finite.
const SPECIAL: [f64; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e100,
    1e-100,
    1.0000000000000002e100,
    9.999999999999999e-101,
    f64::MAX,
    f64::MIN_POSITIVE,
    5e-324,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    f64::EPSILON,
    std::f64::consts::PI,
];

/// A value in `[lo, hi]` from the fuzzer's bytes (`lo` if they run out).
pub fn in_range(u: &mut Unstructured, lo: f64, hi: f64) -> arbitrary::Result<f64> {
    let k: u32 = u.arbitrary()?;
    Ok(lo + (hi - lo) * (f64::from(k) / f64::from(u32::MAX)))
}
