//! Numbers, counts and echoed input in messages: numbers to 4
//! significant digits (`1e308`, `4.911e-5`), counted words that agree
//! with their count (`1 period`, `2 periods`), and anything the user typed
//! cut to a bounded length.

/// Characters of user text echoed in a message, at most.
pub(crate) const CLIP: usize = 60;

/// Characters of a whole one-line error message, at most.
pub const MESSAGE: usize = 600;

/// `v` to 4 significant digits, trailing zeros dropped: plain between
/// 1e-3 and 1e6, else in exponent form.
///
/// ```
/// use swirl_host::text::short;
/// assert_eq!(short(1e308), "1e308");
/// assert_eq!(short(4.9108782948372115e-5), "4.911e-5");
/// assert_eq!(short(0.25), "0.25");
/// assert_eq!(short(12345.678), "1.235e4");
/// assert_eq!(short(-2.0), "-2");
/// assert_eq!(short(0.0), "0");
/// ```
pub fn short(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    // Round to 4 significant digits first, then choose the form.
    let e = format!("{v:.3e}");
    let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-3..4).contains(&exp) {
        let decimals = usize::try_from(3 - exp).unwrap_or(0);
        let plain = format!("{v:.decimals$}");
        return trim(&plain).to_owned();
    }
    format!("{}e{exp}", trim(mantissa))
}

/// `12.500` → `12.5`, `3.000` → `3`.
fn trim(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// `n` (exactly if a whole number, else to 4 significant digits,
/// [`short`]) and `word`, plural unless `n` is 1: `count(1.0, "period")`
/// is `1 period`.
///
/// ```
/// use swirl_host::text::count;
/// assert_eq!(count(1.0, "run"), "1 run");
/// assert_eq!(count(3.0, "seed"), "3 seeds");
/// assert_eq!(count(2.5, "period"), "2.5 periods");
/// assert_eq!(count(123456.0, "step"), "123456 steps");
/// ```
pub fn count(n: f64, word: &str) -> String {
    let shown = if n.fract() == 0.0 && n.abs() < 1e15 {
        format!("{n:.0}")
    } else {
        short(n)
    };
    if shown == "1" {
        format!("{shown} {word}")
    } else {
        format!("{shown} {word}s")
    }
}

/// `text` as echoed in a message: at most `CLIP` characters, longer
/// text cut with its length noted.
///
/// ```
/// use swirl_host::text::clip;
/// assert_eq!(clip("mu_k"), "mu_k");
/// let long = "x".repeat(1_000_000);
/// assert_eq!(clip(&long), format!("{}... (1000000 characters)", "x".repeat(60)));
/// ```
pub fn clip(text: &str) -> String {
    clip_to(text, CLIP)
}

/// `text` cut to at most `max` characters, its length noted if cut.
pub fn clip_to(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        None => text.to_owned(),
        Some((end, _)) => format!("{}... ({} characters)", &text[..end], text.chars().count()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits_at_every_scale() {
        let cases = [
            (1.0, "1"),
            (999.95, "1000"),
            (9999.7, "1e4"),
            (0.001, "0.001"),
            (0.00099996, "0.001"),
            (0.000123456, "1.235e-4"),
            (123456.0, "1.235e5"),
            (-4.5e-7, "-4.5e-7"),
            (f64::MAX, "1.798e308"),
            (f64::MIN_POSITIVE, "2.225e-308"),
            (2.0 * std::f64::consts::PI, "6.283"),
        ];
        for (v, want) in cases {
            assert_eq!(short(v), want, "{v}");
        }
        assert_eq!(short(f64::NAN), "NaN");
        assert_eq!(short(f64::INFINITY), "inf");
    }

    #[test]
    fn counts_agree_and_clips_are_bounded() {
        assert_eq!(count(1.0, "period"), "1 period");
        assert_eq!(count(0.0, "run"), "0 runs");
        assert_eq!(count(1.00001, "period"), "1 period");
        assert_eq!(count(2.5, "period"), "2.5 periods");
        assert_eq!(clip("é".repeat(61).as_str()).chars().count(), 60 + 19);
    }
}
