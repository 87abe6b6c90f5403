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
/// most [`MAX_ERROR_CHARS`] characters. `context` says where it came from; `inputs` are the
/// texts the user gave.
///
/// Finding F1 (fuzz/RESULTS.md): a value or name with a line break in it is echoed into the
/// message as it is. Until that is fixed, a line break is let pass when the input has the same
/// character, unless [`strict`].
pub fn check_error_line(context: &str, message: &str, inputs: &[&str]) {
    let shown = handsynth_commands::readable(message);
    assert!(
        !shown.trim().is_empty(),
        "{context}: an empty error message"
    );
    let echoed = |c: char| !strict() && inputs.iter().any(|i| i.contains(c));
    assert!(
        !shown.contains(|c| LINE_BREAKS.contains(&c) && !echoed(c)),
        "{context}: the error is more than one line: {shown:?}"
    );
    let n = if strict() {
        shown.chars().count()
    } else {
        without_long_echoes(&cut_double_quoted(&shown), inputs)
            .chars()
            .count()
    };
    assert!(
        n <= MAX_ERROR_CHARS,
        "{context}: the error line is {n} characters, more than {MAX_ERROR_CHARS}: {:?}…",
        shown.chars().take(300).collect::<String>()
    );
}

/// `message` with every run of more than 64 characters that it repeats from an input cut to
/// 40 characters: what `readable` would make of a value quoted properly.
///
/// Finding F4 (fuzz/RESULTS.md): the value parsers repeat a value outside quotes (`{t} is too
/// large for this tool`, `{t} is negative`, `{t} is not finite`), where `readable` does not cut
/// it; finding F6: a value with an apostrophe in it ends `readable`'s quoted value early, and
/// the rest is not cut. Either way the error line grows with the value. Until they are fixed,
/// the length is checked without those repetitions (unless [`strict`]).
fn without_long_echoes(message: &str, inputs: &[&str]) -> String {
    const LONG: usize = 64;
    let chars: Vec<char> = message.chars().collect();
    let echoed = |piece: &[char]| {
        let piece: String = piece.iter().collect();
        inputs.iter().any(|i| i.contains(&piece))
    };
    let mut out = String::with_capacity(message.len());
    let mut i = 0;
    while i < chars.len() {
        let most = chars.len() - i;
        if most > LONG && echoed(&chars[i..i + LONG + 1]) {
            // The longest echo from here: a prefix of an echo is an echo, so bisect.
            let (mut lo, mut hi) = (LONG + 1, most);
            while lo < hi {
                let mid = (lo + hi).div_ceil(2);
                if echoed(&chars[i..i + mid]) {
                    lo = mid;
                } else {
                    hi = mid - 1;
                }
            }
            out.extend(&chars[i..i + 40]);
            out.push('…');
            i += lo;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// `message` with every double-quoted run (`"…"`) of more than 64 characters cut to 40.
///
/// Finding F9 (fuzz/RESULTS.md): a hand file's string where a number or list belongs is
/// repeated whole by TOML's message (`invalid type: string "…"`), in double quotes, which
/// `readable` does not cut. Until that is fixed, such runs are cut before the length is checked
/// (unless [`strict`]).
fn cut_double_quoted(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut parts = message.split('"');
    if let Some(first) = parts.next() {
        out.push_str(first);
    }
    for (k, part) in parts.enumerate() {
        out.push('"');
        if k % 2 == 0 && part.chars().count() > 64 {
            out.extend(part.chars().take(40));
            out.push('…');
        } else {
            out.push_str(part);
        }
    }
    out
}

/// Whether the findings not yet fixed (fuzz/RESULTS.md: F1, F3 to F10) count as crashes too: set
/// `FUZZ_STRICT` in the environment. By default the targets let those classes of input pass,
/// so that fuzzing (and CI) goes on looking for new ones.
pub fn strict() -> bool {
    static STRICT: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *STRICT.get_or_init(|| std::env::var_os("FUZZ_STRICT").is_some())
}

/// `text` percent-decoded (`+` as a space), invalid UTF-8 replaced: what a server sees of a
/// query string or a path.
pub fn percent_decoded(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b'+', _) => {
                out.push(b' ');
                i += 1;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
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
