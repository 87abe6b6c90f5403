//! Axis arithmetic: "nice" steps (1, 2 or 5 × 10^k), tick positions and their labels.

/// The nice step (1, 2 or 5 × 10^k) nearest (by ratio) to `span / target`, or `None` if the
/// span is not positive and finite.
pub(crate) fn nice_step(span: f64, target: f64) -> Option<f64> {
    if !(span.is_finite() && span > 0.0 && target.is_finite() && target >= 1.0) {
        return None;
    }
    let raw = span / target;
    let exp = raw.log10().floor();
    let base = 10f64.powf(exp);
    let ratio = |s: f64| (s / raw).ln().abs();
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * base)
        .min_by(|a, b| ratio(*a).total_cmp(&ratio(*b)))
        .unwrap_or(base);
    (step.is_finite() && step > 0.0).then_some(step)
}

/// The multiples of `step` in `[lo, hi]`, at most `max` of them.
pub(crate) fn ticks(lo: f64, hi: f64, step: f64, max: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0 && lo <= hi) {
        return Vec::new();
    }
    let first = (lo / step).ceil();
    let mut out = Vec::new();
    for k in 0..max {
        let v = (first + k as f64) * step;
        if v > hi + step * 1e-9 {
            break;
        }
        out.push(v);
    }
    out
}

/// Decimals that show multiples of `step` exactly (for 1/2/5 × 10^k steps).
pub(crate) fn decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    let d = -(step.log10() + 1e-9).floor();
    if d <= 0.0 { 0 } else { (d as usize).min(12) }
}

/// `v` with `decimals` decimals, never `-0`, with a true minus sign.
pub(crate) fn label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_owned()
    } else if let Some(rest) = s.strip_prefix('-') {
        format!("\u{2212}{rest}")
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(10.0, 5.0), Some(2.0));
        assert_eq!(nice_step(4.4, 6.0), Some(1.0));
        assert_eq!(nice_step(0.9, 6.0), Some(0.2));
        assert_eq!(nice_step(3.0, 6.0), Some(0.5));
        assert_eq!(nice_step(2.04, 9.0), Some(0.2));
        assert_eq!(nice_step(8.0, 9.0), Some(1.0));
        assert_eq!(nice_step(0.0, 6.0), None);
        assert_eq!(nice_step(f64::NAN, 6.0), None);
    }

    #[test]
    fn ticks_and_labels() {
        let t = ticks(-1.3, 2.1, 0.5, 100);
        assert_eq!(t, vec![-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]);
        assert_eq!(decimals(0.5), 1);
        assert_eq!(decimals(2.0), 0);
        assert_eq!(decimals(0.01), 2);
        assert_eq!(label(-0.0, 1), "0.0");
        assert_eq!(label(-0.5, 1), "\u{2212}0.5");
        assert_eq!(label(1.0, 0), "1");
        assert!(ticks(0.0, 1.0, 1e-300, 10).len() == 10);
    }
}
