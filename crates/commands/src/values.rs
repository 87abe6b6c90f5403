//! The values options take, parsed from text: one parser a kind of value, each failing with a
//! message that says what was expected. The command line's parser (clap) and the web's query
//! parser call the same functions, so a bad value reads the same everywhere.

use handsynth_synthesis::IntRange;

/// `N` or `A..B` (also `A..=B`), non-negative integers, `A ≤ B`.
pub fn parse_range(text: &str) -> Result<IntRange, String> {
    let (a, b) = match text.split_once("..") {
        Some((a, b)) => (a, b.strip_prefix('=').unwrap_or(b)),
        None => (text, text),
    };
    let min = parse_count(a)?;
    let max = parse_count(b)?;
    IntRange::new("range", min, max)
        .map_err(|_| format!("empty range {min}..{max}: expected A..B with A ≤ B"))
}

/// A number of random instances, `1..=MAX_TRIALS`.
pub fn parse_trials(text: &str) -> Result<u32, String> {
    let max = handsynth_screw::MAX_TRIALS;
    match parse_count(text)? {
        n if (1..=max).contains(&n) => Ok(n),
        n => Err(format!("{n} trials: expected 1 to {max}")),
    }
}

/// A seed: a non-negative integer below 2⁶⁴.
pub fn parse_seed(text: &str) -> Result<u64, String> {
    let t = text.trim();
    t.parse::<u64>().map_err(|_| {
        format!(
            "'{t}' is not a seed: expected an integer from 0 to {}",
            u64::MAX
        )
    })
}

/// A non-negative integer.
pub fn parse_count(text: &str) -> Result<u32, String> {
    let t = text.trim();
    if t.is_empty() {
        return Err("expected a non-negative integer, got nothing".to_owned());
    }
    if t.starts_with('-') && t[1..].chars().all(|c| c.is_ascii_digit()) && t.len() > 1 {
        return Err(format!("{t} is negative: expected a non-negative integer"));
    }
    t.parse::<u32>().map_err(|e| match e.kind() {
        std::num::IntErrorKind::PosOverflow => {
            format!("{t} is too large for this tool")
        }
        _ => format!("'{t}' is not a non-negative integer"),
    })
}

/// Comma-separated non-negative integers, at least one.
pub fn parse_list(text: &str) -> Result<Vec<u32>, String> {
    if text.trim().is_empty() {
        return Err(
            "expected a comma-separated list of non-negative integers, got nothing".to_owned(),
        );
    }
    text.split(',').map(parse_count).collect()
}

/// A finite, non-negative length.
pub fn parse_length(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let value: f64 = t
        .parse()
        .map_err(|_| format!("'{t}' is not a number: expected a finite non-negative length"))?;
    if !value.is_finite() {
        return Err(format!(
            "{t} is not finite: expected a finite non-negative length"
        ));
    }
    if value < 0.0 {
        return Err(format!(
            "{t} is negative: expected a finite non-negative length"
        ));
    }
    Ok(value)
}

/// A length above 0, within the lengths the tool takes (1e-100 to 1e100).
pub fn parse_positive_length(text: &str) -> Result<f64, String> {
    let value = parse_length(text)?;
    if !(1e-100..=1e100).contains(&value) {
        return Err(format!(
            "{} is out of range: expected a length from 1e-100 to 1e100",
            text.trim()
        ));
    }
    Ok(value)
}

/// Comma-separated lengths, at least one.
pub fn parse_lengths(text: &str) -> Result<Vec<f64>, String> {
    if text.trim().is_empty() {
        return Err("expected comma-separated lengths, got nothing".to_owned());
    }
    text.split(',').map(parse_length).collect()
}

/// `A..B` (also `A..=B`): two finite non-negative lengths, `A ≤ B`.
pub fn parse_length_range(text: &str) -> Result<(f64, f64), String> {
    let t = text.trim();
    if t.is_empty() {
        return Err("expected a range of lengths A..B, got nothing".to_owned());
    }
    let Some((a, b)) = t.split_once("..") else {
        return Err(format!(
            "'{t}' is not a range: expected A..B, two lengths with A ≤ B"
        ));
    };
    let b = b.strip_prefix('=').unwrap_or(b);
    let side = |v: &str, which: &str| {
        if v.trim().is_empty() {
            Err(format!(
                "'{t}' has no {which} end: expected A..B, two lengths with A ≤ B"
            ))
        } else {
            parse_length(v)
        }
    };
    let (min, max) = (side(a, "lower")?, side(b, "upper")?);
    if min > max {
        return Err(format!(
            "empty range {min}..{max}: expected A..B with A ≤ B"
        ));
    }
    Ok((min, max))
}

/// A length, or `A..B` (two lengths, `A ≤ B`): a dimension that is fixed, or varies between
/// the two; as `(A, B)`, equal when fixed.
pub fn parse_dimension(text: &str) -> Result<(f64, f64), String> {
    if text.contains("..") {
        parse_length_range(text)
    } else {
        parse_length(text).map(|v| (v, v))
    }
}

/// Comma-separated dimensions ([`parse_dimension`]), at least one.
pub fn parse_dimensions(text: &str) -> Result<Vec<(f64, f64)>, String> {
    if text.trim().is_empty() {
        return Err("expected comma-separated lengths or ranges A..B, got nothing".to_owned());
    }
    text.split(',').map(parse_dimension).collect()
}

/// A finite angle in degrees.
pub fn parse_angle(text: &str) -> Result<f64, String> {
    let t = text.trim();
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("{t} is not finite: expected an angle in degrees")),
        Err(_) => Err(format!(
            "'{t}' is not a number: expected an angle in degrees"
        )),
    }
}

/// `A..B` (also `A..=B`): two finite angles in degrees, `A ≤ B`.
pub fn parse_angle_range(text: &str) -> Result<(f64, f64), String> {
    let t = text.trim();
    let expected = "expected A..B, two angles in degrees with A ≤ B";
    if t.is_empty() {
        return Err(format!("got nothing: {expected}"));
    }
    // A number holds no "..", so the first one separates the ends: "-1.5..-0.5".
    let Some((a, b)) = t.split_once("..") else {
        return Err(format!("'{t}' is not a range: {expected}"));
    };
    let b = b.strip_prefix('=').unwrap_or(b);
    let side = |v: &str, which: &str| {
        if v.trim().is_empty() {
            Err(format!("'{t}' has no {which} end: {expected}"))
        } else {
            parse_angle(v)
        }
    };
    let (min, max) = (side(a, "lower")?, side(b, "upper")?);
    if min > max {
        return Err(format!("empty range {min}..{max}: {expected}"));
    }
    Ok((min, max))
}

/// Comma-separated angles in degrees, each as [`parse_angle`].
pub fn parse_angles(text: &str) -> Result<Vec<f64>, String> {
    text.split(',').map(parse_angle).collect()
}

/// `A..B,C..D,…`: comma-separated ranges of angles in degrees, each as [`parse_angle_range`].
pub fn parse_angle_ranges(text: &str) -> Result<Vec<(f64, f64)>, String> {
    text.split(',').map(parse_angle_range).collect()
}

/// One of `words`, exactly as written (as the command line takes it: ` phi` is not `phi`).
pub fn parse_choice(text: &str, words: &[&str]) -> Result<String, String> {
    if words.contains(&text) {
        Ok(text.to_owned())
    } else {
        Err(format!(
            "'{text}' is not known: expected one of {}",
            words.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_ranges_parse_and_refuse_clearly() {
        assert_eq!(parse_angle_range("-30..45"), Ok((-30.0, 45.0)));
        assert_eq!(parse_angle_range("-1.5..-0.5"), Ok((-1.5, -0.5)));
        assert_eq!(parse_angle_range("0..=360"), Ok((0.0, 360.0)));
        assert_eq!(parse_angle_range("10..10"), Ok((10.0, 10.0)));
        let refused = |t: &str| parse_angle_range(t).expect_err("must be refused");
        assert!(refused("45..-30").contains("empty range 45..-30"));
        assert!(refused("a..3").contains("'a' is not a number"));
        assert!(refused("").contains("got nothing"));
        assert!(refused("..2").contains("no lower end"));
        assert!(refused("1..").contains("no upper end"));
        assert!(refused("15").contains("not a range"));
        assert!(refused("0..inf").contains("not finite"));
    }

    #[test]
    fn ranges_parse_and_refuse_clearly() {
        assert_eq!(parse_range("3..6").map(|r| (r.min(), r.max())), Ok((3, 6)));
        assert_eq!(parse_range("4").map(|r| (r.min(), r.max())), Ok((4, 4)));
        assert_eq!(parse_range("2..=5").map(|r| (r.min(), r.max())), Ok((2, 5)));
        assert!(
            parse_range("6..3")
                .expect_err("must be refused")
                .contains("empty range 6..3")
        );
        assert!(
            parse_range("-1..3")
                .expect_err("must be refused")
                .contains("-1 is negative")
        );
        assert!(
            parse_range("x")
                .expect_err("must be refused")
                .contains("'x' is not")
        );
        assert!(
            parse_range("")
                .expect_err("must be refused")
                .contains("got nothing")
        );
        assert!(
            parse_range("3..")
                .expect_err("must be refused")
                .contains("got nothing")
        );
    }

    #[test]
    fn length_ranges_parse_and_refuse_clearly() {
        assert_eq!(parse_length_range("0.1..1.5"), Ok((0.1, 1.5)));
        assert_eq!(parse_length_range(" 1..=2 "), Ok((1.0, 2.0)));
        assert_eq!(parse_length_range("0.5..0.5"), Ok((0.5, 0.5)));
        let refused = |t: &str| parse_length_range(t).expect_err("must be refused");
        assert!(refused("1.5..0.1").contains("empty range 1.5..0.1"));
        assert!(refused("-1..2").contains("-1 is negative"));
        assert!(refused("0.1..x").contains("'x' is not a number"));
        assert!(refused("").contains("got nothing"));
        assert!(refused("..2").contains("no lower end"));
        assert!(refused("1..").contains("no upper end"));
        assert!(refused("1.5").contains("not a range"));
        assert!(refused("0..inf").contains("not finite"));
    }

    #[test]
    fn lists_parse_and_refuse_clearly() {
        assert_eq!(parse_list("3,6,6"), Ok(vec![3, 6, 6]));
        assert!(
            parse_list("3,,6")
                .expect_err("must be refused")
                .contains("got nothing")
        );
        assert!(
            parse_list("3,a")
                .expect_err("must be refused")
                .contains("'a'")
        );
    }
}
