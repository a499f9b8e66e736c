//! The numbers a doc quotes and the data files they come from, for the
//! tests that check a doc against the files the tools wrote
//! (`embedded_numbers.rs`, `reproduction_numbers.rs`,
//! `performance_numbers.rs`, `integrator_numbers.rs`): reading the files of the tree (text, JSON,
//! CSV), finding an anchor in a doc, and reading the numbers after it as
//! printed, each with the precision it is printed at.

use crate::tree;
use serde_json::Value;

/// The text of the file at `path` (from the repository root).
pub fn read(path: &str) -> String {
    std::fs::read_to_string(tree::root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The JSON file at `path` (from the repository root).
pub fn json(path: &str) -> Value {
    serde_json::from_str(&read(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The number at `at` of a JSON file (a `/`-separated path of keys).
pub fn at(data: &Value, path: &str) -> f64 {
    data.pointer(&format!("/{path}"))
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("no number at {path}"))
}

/// The text of `doc` after `anchor`, which must be in it exactly once.
pub fn after_once<'a>(doc: &'a str, anchor: &str) -> Result<&'a str, String> {
    match doc.matches(anchor).count() {
        1 => Ok(&doc[doc.find(anchor).expect("found") + anchor.len()..]),
        found => Err(format!("{anchor:?} is in the doc {found} times, not once")),
    }
}

/// `doc` with the digit right after `anchor` (its first occurrence) one
/// more, modulo 10: a planted wrong number for a checker's own test.
pub fn planted(doc: &str, anchor: &str) -> String {
    let at = doc.find(anchor).unwrap_or_else(|| panic!("{anchor:?}")) + anchor.len();
    let lead = doc[at..]
        .chars()
        .next()
        .and_then(|c| c.to_digit(10))
        .expect("a digit");
    format!("{}{}{}", &doc[..at], (lead + 1) % 10, &doc[at + 1..])
}

/// `true` when the doc's `quoted` number, printed to within `half` (half
/// the unit of its last digit, from [`numbers`]), is `value` rounded to
/// that digit.
pub fn rounds_to(quoted: f64, half: f64, value: f64) -> bool {
    (quoted - value).abs() <= half * (1.0 + 1e-9)
}

/// The first `count` numbers of `text`, each with half the unit of its
/// last printed digit: digits in groups of three separated by single
/// spaces (`1 048`), an optional decimal part. An integer's last printed
/// digit is its last non-zero one (`104 000`: the thousands).
pub fn numbers(text: &str, count: usize) -> Vec<(f64, f64)> {
    let b = text.as_bytes();
    let digits = |i: usize| b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
    let (mut out, mut i) = (Vec::new(), 0);
    while out.len() < count && i < b.len() {
        let word_start = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if !b[i].is_ascii_digit() || !word_start {
            i += 1;
            continue;
        }
        let mut whole = String::new();
        let mut n = digits(i);
        loop {
            whole.push_str(&text[i..i + n]);
            i += n;
            // A further group: a space and exactly three digits.
            if b.get(i) == Some(&b' ') && i + 1 < b.len() && digits(i + 1) == 3 {
                let end = i + 4;
                if b.get(end)
                    .is_none_or(|c| !c.is_ascii_alphanumeric() && *c != b'.')
                {
                    i += 1;
                    n = 3;
                    continue;
                }
            }
            break;
        }
        let mut half = 0.5 * 10f64.powi((whole.len() - whole.trim_end_matches('0').len()) as i32);
        if b.get(i) == Some(&b'.') && i + 1 < b.len() && digits(i + 1) > 0 {
            let d = digits(i + 1);
            whole.push_str(&text[i..i + 1 + d]);
            i += 1 + d;
            half = 0.5 * 10f64.powi(-(d as i32));
        }
        // Letters and underscores glued on make it a name (`Q16_48`, `M3`).
        if b.get(i)
            .is_some_and(|c| c.is_ascii_alphabetic() || *c == b'_')
        {
            i += digits(i).max(1);
            continue;
        }
        out.push((whole.parse().expect("digits"), half));
    }
    out
}

/// The numbers in `text` in order, as written (`−` as `-`, no `+`).
pub fn numbers_as_written(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let signed = matches!(chars[i], '-' | '−' | '+')
            && chars.get(i + 1).is_some_and(char::is_ascii_digit)
            && (i == 0 || !chars[i - 1].is_alphanumeric());
        if !(signed || chars[i].is_ascii_digit()) {
            i += 1;
            continue;
        }
        // Digits inside a word (w1, a2, fig45) are no numbers.
        if !signed && i > 0 && (chars[i - 1].is_alphabetic() || chars[i - 1] == '_') {
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            continue;
        }
        let mut s = String::new();
        if signed {
            if chars[i] != '+' {
                s.push('-');
            }
            i += 1;
        }
        while i < chars.len()
            && (chars[i].is_ascii_digit()
                || (chars[i] == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)))
        {
            s.push(chars[i]);
            i += 1;
        }
        // An exponent: 1.05e10, 2e-3.
        let exp_digit = |j: usize| chars.get(j).is_some_and(char::is_ascii_digit);
        if chars.get(i) == Some(&'e')
            && (exp_digit(i + 1) || (chars.get(i + 1) == Some(&'-') && exp_digit(i + 2)))
        {
            s.push('e');
            i += 1;
            if chars[i] == '-' {
                s.push('-');
                i += 1;
            }
            while i < chars.len() && chars[i].is_ascii_digit() {
                s.push(chars[i]);
                i += 1;
            }
        }
        // A unit's numerator (1/s, 1/period) is no number.
        if s == "1"
            && chars.get(i) == Some(&'/')
            && chars.get(i + 1).is_some_and(|c| c.is_alphabetic())
        {
            continue;
        }
        out.push(s);
    }
    out
}

/// `value` as the doc prints `written`: the same number of decimals (of
/// the mantissa, for `1.05e10`).
pub fn as_written(value: f64, written: &str) -> String {
    if let Some((mantissa, _)) = written.split_once('e') {
        let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
        return format!("{value:.decimals$e}");
    }
    let decimals = written.split_once('.').map_or(0, |(_, f)| f.len());
    let s = format!("{value:.decimals$}");
    // -0.00 prints as 0.00 in the doc.
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_owned()
    } else {
        s
    }
}

/// `true` when the doc's `written` number (as [`numbers_as_written`]
/// gives it) is `value` rounded to its last printed digit (of the
/// mantissa, for `1.8e-10`).
pub fn agrees(written: &str, value: f64) -> bool {
    let Ok(quoted) = written.parse::<f64>() else {
        return false;
    };
    let (mantissa, exponent) = match written.split_once('e') {
        Some((m, e)) => match e.parse::<i32>() {
            Ok(e) => (m, e),
            Err(_) => return false,
        },
        None => (written, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
    rounds_to(quoted, 0.5 * 10f64.powi(exponent - decimals), value)
}

/// Every number after `anchor` (found once), up to the next blank line,
/// as [`numbers_as_written`] reads them, equals its value at the precision
/// it is printed with (`None`: passed over), in order. The mismatches.
pub fn mismatches(doc: &str, anchor: &str, values: &[Option<f64>]) -> Vec<String> {
    let after = match after_once(doc, anchor) {
        Ok(after) => after,
        Err(e) => return vec![e],
    };
    let found = numbers_as_written(after.split("\n\n").next().unwrap_or(""));
    let mut bad = Vec::new();
    for (k, value) in values.iter().enumerate() {
        match (found.get(k), value) {
            (None, _) => bad.push(format!("{anchor:?} #{k}: no number in the doc")),
            (Some(_), None) => {}
            (Some(w), Some(v)) if agrees(w, *v) => {}
            (Some(w), Some(v)) => {
                bad.push(format!("{anchor:?} #{k}: the doc says {w}, the files {v}"))
            }
        }
    }
    bad
}

/// The text after `anchor` (its first occurrence) up to the end of its
/// paragraph or table (the next blank line).
pub fn block<'a>(doc: &'a str, anchor: &str) -> Option<&'a str> {
    let at = doc.find(anchor)?;
    doc[at + anchor.len()..].split("\n\n").next()
}

/// A CSV table: its header and rows, as numbers (text cells, such as a
/// section's name or a date, as NaN) and as written.
pub struct Table {
    pub head: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    pub text: Vec<Vec<String>>,
}

impl Table {
    /// The index of `column`.
    pub fn index(&self, column: &str) -> usize {
        self.head
            .iter()
            .position(|h| h == column)
            .unwrap_or_else(|| panic!("no column {column}"))
    }

    /// The value of `column` in the one row whose cells read `keys`
    /// (`(column, cell as written)`).
    pub fn cell(&self, keys: &[(&str, &str)], column: &str) -> f64 {
        let keys: Vec<(usize, &str)> = keys.iter().map(|(c, v)| (self.index(c), *v)).collect();
        let rows: Vec<usize> = (0..self.text.len())
            .filter(|&r| keys.iter().all(|(i, v)| self.text[r][*i] == *v))
            .collect();
        assert_eq!(rows.len(), 1, "rows at {keys:?}");
        self.rows[rows[0]][self.index(column)]
    }

    /// The distinct cells of `column`, in file order, as written.
    pub fn distinct(&self, column: &str) -> Vec<String> {
        let i = self.index(column);
        let mut out: Vec<String> = Vec::new();
        for r in &self.text {
            if !out.contains(&r[i]) {
                out.push(r[i].clone());
            }
        }
        out
    }
}

/// The CSV file at `path` (from the repository root).
pub fn table(path: &str) -> Table {
    let body = read(path);
    let mut lines = body.lines();
    let head = lines
        .next()
        .unwrap_or_else(|| panic!("{path}: empty"))
        .split(',')
        .map(str::to_owned)
        .collect();
    let text: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    let rows = text
        .iter()
        .map(|r| r.iter().map(|v| v.parse().unwrap_or(f64::NAN)).collect())
        .collect();
    Table { head, rows, text }
}

/// Checks that `doc` (read from `doc_path`) names `docs/data/{file}` and
/// follows it with the command that runs the ignored generators of
/// `tests/tests/{test}.rs` (in the next `sh` block), that the generator's
/// source names that command and `name` (the file it writes), and that
/// every column of the file has a unit in its sidecar. Panics naming what
/// is missing.
pub fn assert_generated_by(doc_path: &str, doc: &str, file: &str, test: &str, name: &str) {
    let command = format!("cargo test --release -p swirl-tests --test {test} -- --ignored");
    let at = doc
        .find(&format!("`docs/data/{file}`"))
        .unwrap_or_else(|| panic!("{doc_path} does not name {file}"));
    let next = doc[at..].find("```sh\n").map(|i| at + i + 6);
    assert!(
        next.is_some_and(|i| doc[i..].starts_with(&command)),
        "{doc_path}: {file} is not followed by `{command}`"
    );
    let source = read(&format!("tests/tests/{test}.rs"));
    assert!(
        source.contains(&command) && source.contains(name),
        "tests/tests/{test}.rs does not name `{command}` and {name}"
    );
    let units = read(&format!(
        "docs/data/{}",
        file.replace(".csv", ".units.json")
    ));
    for column in table(&format!("docs/data/{file}")).head {
        assert!(
            units.contains(&format!("\"name\": \"{column}\"")),
            "{file}: no unit for {column}"
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_read_as_printed() {
        let text = "| Cortex-M3, Q16_48 | 104 000 | 1 048 | ≤ 1 610 | 54.6 KiB, 1/63, 2 232 B";
        let got = numbers(text, 7);
        let want = [
            (104_000.0, 500.0),
            (1048.0, 0.5),
            (1610.0, 5.0),
            (54.6, 0.05),
            (1.0, 0.5),
            (63.0, 0.5),
            (2232.0, 0.5),
        ];
        assert_eq!(got.len(), want.len(), "{got:?}");
        for ((g, gh), (w, wh)) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-12 && (gh - wh).abs() < 1e-12, "{got:?}");
        }
        assert_eq!(numbers("1000 steps", 1), [(1000.0, 500.0)]);
    }

    #[test]
    fn agrees_at_the_printed_digit() {
        assert!(agrees("6.57e-4", 6.568e-4));
        assert!(!agrees("6.58e-4", 6.568e-4));
        assert!(agrees("-2.26e-5", -2.259e-5));
        assert!(!agrees("2.26e-5", -2.259e-5));
        assert!(agrees("0.415", 0.4149));
        assert!(agrees("8485", 8485.0) && !agrees("8486", 8485.0));
        let doc = "A | 1.0e-3 | 2 |\n\nB 7";
        assert!(mismatches(doc, "A", &[Some(1.04e-3), Some(2.0)]).is_empty());
        assert_eq!(mismatches(doc, "A", &[Some(1.06e-3), None]).len(), 1);
        // The paragraph ends at the blank line.
        assert_eq!(mismatches(doc, "A", &[None, None, Some(7.0)]).len(), 1);
    }
}
