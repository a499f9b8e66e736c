//! The numbers `docs/reproduction.md` quotes are those of the files the
//! full runs wrote (`docs/data/reproduce/`, refreshed by
//! `scripts/refresh-reproduce-data.sh`): each check names an anchor in the
//! doc and the values, from a table's row and column, that the numbers
//! right after it must equal at the precision they are printed with.
//! A number changed in the doc but not in its file, or the other way
//! round, fails here.

use std::path::PathBuf;
use swirl_tests::quoted::{self, Table, as_written, block, numbers_as_written as numbers};
use swirl_tests::tree;

/// The doc's text.
fn doc() -> String {
    quoted::read("docs/reproduction.md")
}

/// `docs/data/reproduce/NAME`.
fn data(name: &str) -> PathBuf {
    tree::root().join("docs/data/reproduce").join(name)
}

/// A number of `summary.json`-like JSON: the value after `"key":`.
fn json_number(name: &str, key: &str) -> f64 {
    let text = std::fs::read_to_string(data(name)).unwrap();
    let at = text
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("{name}: no {key}"));
    let rest = text[at + key.len() + 3..].trim_start();
    let end = rest.find([',', '\n', '}']).unwrap();
    rest[..end].trim().parse().unwrap()
}

/// `docs/data/reproduce/NAME.csv`.
fn table(name: &str) -> Table {
    quoted::table(&format!("docs/data/reproduce/{name}.csv"))
}

/// Where a quoted value comes from.
enum Source {
    /// Table, the row whose columns equal these values (to 0.005), a
    /// column, and a factor the doc applies (1 mostly).
    Cell(&'static str, Vec<(&'static str, f64)>, &'static str, f64),
    /// Table, the row whose `key` column reads `name`, a column.
    Named(&'static str, &'static str, &'static str, &'static str),
    /// A JSON file and key.
    Json(&'static str, &'static str),
    /// The smallest (`false`) or largest (`true`) value of a column over
    /// the rows whose `filter` column lies in `[lo, hi]`.
    Extreme(
        &'static str,
        &'static str,
        Option<(&'static str, f64, f64)>,
        bool,
    ),
    /// The same for the ratio of two columns.
    RatioExtreme(&'static str, &'static str, &'static str, bool),
    /// A value computed from a table's rows (a count, a share, the N of
    /// a maximum), rounded to `digits` significant digits when given (an
    /// alt text's `120` for 118.3).
    Calc(&'static str, RowsFn, Option<i32>),
    /// A number of the text that is no measurement (a label, a window's
    /// bounds): passed over.
    Skip,
}
use Source::{Calc, Cell, Extreme, Json, Named, RatioExtreme, Skip};

/// The index of `file`'s column `c`.
fn column_index(t: &Table, file: &str, c: &str) -> usize {
    let i = t.head.iter().position(|h| h == c);
    i.unwrap_or_else(|| panic!("{file}: no column {c}"))
}

/// The largest (`max`) or smallest of `values`.
fn extreme(values: impl Iterator<Item = f64>, max: bool) -> f64 {
    if max {
        values.fold(f64::NEG_INFINITY, f64::max)
    } else {
        values.fold(f64::INFINITY, f64::min)
    }
}

/// A value of a table's rows.
type RowsFn = Box<dyn Fn(&[Row]) -> f64>;

/// One row of a table, its cells by column name.
struct Row<'a> {
    head: &'a [String],
    cells: &'a [f64],
}

impl Row<'_> {
    fn get(&self, column: &str) -> f64 {
        let i = self.head.iter().position(|h| h == column);
        self.cells[i.unwrap_or_else(|| panic!("no column {column}"))]
    }
}

/// `f` of `file`'s rows.
fn calc(file: &'static str, f: impl Fn(&[Row]) -> f64 + 'static) -> Source {
    Calc(file, Box::new(f), None)
}

/// The same, rounded to `digits` significant digits.
fn approx(file: &'static str, digits: i32, f: impl Fn(&[Row]) -> f64 + 'static) -> Source {
    Calc(file, Box::new(f), Some(digits))
}

/// How many of `rows` satisfy `keep`.
fn count(rows: &[Row], keep: impl Fn(&Row) -> bool) -> f64 {
    rows.iter().filter(|r| keep(r)).count() as f64
}

/// The smallest and largest of `f` over the rows that `keep`.
fn range(rows: &[Row], keep: impl Fn(&Row) -> bool, f: impl Fn(&Row) -> f64) -> (f64, f64) {
    rows.iter()
        .filter(|r| keep(r))
        .map(f)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
            (l.min(x), h.max(x))
        })
}

/// `column` at the row that `keep`s where `by` is largest.
fn at_max(
    rows: &[Row],
    keep: impl Fn(&Row) -> bool,
    by: impl Fn(&Row) -> f64,
    column: &str,
) -> f64 {
    let best = rows
        .iter()
        .filter(|r| keep(r))
        .max_by(|a, b| by(a).total_cmp(&by(b)));
    best.map_or(f64::NAN, |r| r.get(column))
}

/// The smallest and the largest of `f` over the rows of `file` that
/// `keep`, each to `digits` significant digits when given.
fn span<K, F>(file: &'static str, digits: Option<i32>, keep: K, f: F) -> [Source; 2]
where
    K: Fn(&Row) -> bool + Clone + 'static,
    F: Fn(&Row) -> f64 + Clone + 'static,
{
    let (k, g) = (keep.clone(), f.clone());
    [
        Calc(file, Box::new(move |r| range(r, &keep, &f).0), digits),
        Calc(file, Box::new(move |r| range(r, &k, &g).1), digits),
    ]
}

/// `x` to `digits` significant digits.
fn round_to(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// A value in the file's own unit.
fn cell(file: &'static str, at: &[(&'static str, f64)], column: &'static str) -> Source {
    Cell(file, at.to_vec(), column, 1.0)
}

impl Source {
    fn value(&self) -> Option<f64> {
        match self {
            Skip => None,
            Calc(file, f, digits) => {
                let t = table(file);
                let rows: Vec<Row> = t
                    .rows
                    .iter()
                    .map(|r| Row {
                        head: &t.head,
                        cells: r,
                    })
                    .collect();
                let x = f(&rows);
                Some(digits.map_or(x, |d| round_to(x, d)))
            }
            Json(file, key) => Some(json_number(file, key)),
            RatioExtreme(file, num, den, max) => {
                let t = table(file);
                let index = |c: &str| column_index(&t, file, c);
                let (n, d) = (index(num), index(den));
                let values = t.rows.iter().map(|r| r[n] / r[d]);
                Some(extreme(values, *max))
            }
            Named(file, key, name, column) => {
                let t = table(file);
                let index = |c: &str| column_index(&t, file, c);
                let (k, c) = (index(key), index(column));
                let row = t.text.iter().position(|r| r[k] == *name);
                let row = row.unwrap_or_else(|| panic!("{file}: no {key} {name}"));
                Some(t.rows[row][c])
            }
            Extreme(file, column, filter, max) => {
                let t = table(file);
                let index = |c: &str| column_index(&t, file, c);
                let c = index(column);
                let values = t
                    .rows
                    .iter()
                    .filter(|r| filter.is_none_or(|(f, lo, hi)| (lo..=hi).contains(&r[index(f)])));
                let values = values.map(|r| r[c]);
                Some(extreme(values, *max))
            }
            Cell(file, at, column, factor) => {
                let t = table(file);
                let index = |c: &str| column_index(&t, file, c);
                let keys: Vec<(usize, f64)> = at.iter().map(|(c, v)| (index(c), *v)).collect();
                let rows: Vec<&Vec<f64>> = t
                    .rows
                    .iter()
                    // Keys as the doc labels them (p = 0.12 for 0.1209):
                    // the labels of a table differ by 0.05 at least.
                    .filter(|r| keys.iter().all(|(i, v)| (r[*i] - v).abs() < 0.005))
                    .collect();
                assert_eq!(rows.len(), 1, "{file}: rows at {at:?}");
                Some(rows[0][index(column)] * factor)
            }
        }
    }
}

/// Every number after `anchor` (its first occurrence) up to the end of
/// its paragraph or table (the next blank line) equals its source's value
/// at the printed precision, in order. Returns the mismatches.
fn check(doc: &str, anchor: &str, sources: &[Source]) -> Vec<String> {
    let Some(text) = block(doc, anchor) else {
        return vec![format!("anchor not in the doc: {anchor:?}")];
    };
    let found = numbers(text);
    let mut bad = Vec::new();
    for (k, src) in sources.iter().enumerate() {
        let Some(written) = found.get(k) else {
            bad.push(format!("{anchor:?}: number {k} missing"));
            continue;
        };
        let Some(value) = src.value() else { continue };
        let want = as_written(value, written);
        if &want != written {
            bad.push(format!(
                "{anchor:?}: number {k} is {written}, the data file gives {want}"
            ));
        }
    }
    bad
}

/// The values of `columns` at the rows whose `key` column is each of
/// `keys`, row by row (a table with one row per key).
fn rows(
    file: &'static str,
    key: &'static str,
    keys: &[f64],
    columns: &[&'static str],
) -> Vec<Source> {
    keys.iter()
        .flat_map(|&k| columns.iter().map(move |&c| cell(file, &[(key, k)], c)))
        .collect()
}

/// The same, column by column (a table with one column per key): each
/// group of `columns` (a value and its half-width, say) is one row of
/// the doc's table.
fn columns(
    file: &'static str,
    key: &'static str,
    keys: &[f64],
    groups: &[&[&'static str]],
) -> Vec<Source> {
    groups
        .iter()
        .flat_map(|g| {
            keys.iter()
                .flat_map(move |&k| g.iter().map(move |&c| cell(file, &[(key, k)], c)))
        })
        .collect()
}

/// The smallest or largest of a column, over rows with `filter` in range.
fn lo(
    file: &'static str,
    column: &'static str,
    filter: Option<(&'static str, f64, f64)>,
) -> Source {
    Extreme(file, column, filter, false)
}

fn hi(
    file: &'static str,
    column: &'static str,
    filter: Option<(&'static str, f64, f64)>,
) -> Source {
    Extreme(file, column, filter, true)
}

/// Fig. 6's p values below 1 and above.
const HEAVY: [f64; 8] = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];
const LIGHT: [f64; 8] = [1.1, 1.2, 1.35, 1.5, 1.7, 1.9, 2.1, 2.3];

/// The head of the `large` section's table.
const LARGE_TABLE: &str = "| direction |\n|---|---|---|---|---|---|---|---|\n";

/// The headline numbers of every section, each after its anchor.
fn quotes() -> Vec<(&'static str, Vec<Source>)> {
    let mut q: Vec<(&'static str, Vec<Source>)> = Vec::new();
    // The wall times, as `times.csv` has them.
    let mut t = Vec::new();
    for name in table("times").text.iter().map(|r| r[0].clone()) {
        let name: &'static str = name.leak();
        for c in ["runs", "bead_steps", "cpu_s", "wall_s", "jobs"] {
            t.push(Named("times", "section", name, c));
        }
    }
    q.push((
        "| section | runs | bead-steps | CPU (s) | wall (s) | jobs |\n|---|---|---|---|---|---|\n",
        t,
    ));
    // Fig. 1.
    let f1 = |c| cell("fig1_summary", &[], c);
    q.push((
        "The steel intruder (p = ",
        vec![
            f1("p"),
            f1("distance_start_cm"),
            f1("distance_end_cm"),
            f1("drift_cm_per_s"),
            f1("drift_ci95"),
        ],
    ));
    // Fig. 2: every bead's fit, then the text's ranges over the six
    // beads locked on the drive (w1 within 1 % of w = 7.54 1/s).
    let beads = [0.0, 47.0, 94.0, 141.0, 188.0, 235.0, 282.0, 329.0];
    let locked = Some(("w1", 7.54 * 0.99, 7.54 * 1.01));
    let w1_locked = |r: &Row| (r.get("w1") / 7.54 - 1.0).abs() <= 0.01;
    q.push((
        "| bead | w1 | w2 | \\|a1\\| | \\|a2\\| | rel. RMS |",
        rows(
            "fig2_fits",
            "bead",
            &beads,
            &[
                "bead",
                "w1",
                "se_w1",
                "w2",
                "se_w2",
                "R_minus_rho_eff",
                "r_prime",
                "relative_rms",
            ],
        ),
    ));
    let best = |c| cell("fig2_fits", &[("bead", 235.0)], c);
    q.push((
        "Of these beads, ",
        vec![
            calc("fig2_fits", move |r| count(r, w1_locked)),
            calc("fig2_fits", |r| r.len() as f64),
            cell("fig2_summary", &[], "w"),
            Skip,
            hi("fig2_fits", "w2", locked),
            lo("fig2_fits", "w2", locked),
            cell("fig2_summary", &[], "best_bead"),
            best("w1"),
            best("se_w1"),
            best("w2"),
            best("se_w2"),
            cell("fig2_summary", &[], "w_s"),
            lo("fig2_fits", "R_minus_rho_eff", locked),
            hi("fig2_fits", "R_minus_rho_eff", locked),
            calc("fig2_fits", move |r| count(r, w1_locked)),
            cell("fig2_summary", &[], "R_minus_rho"),
        ],
    ));
    // Fig. 4: the CM's and the beads' radial motion at the ends of the
    // sweep, N_c per amplitude, the E_CM ratios.
    let amplitudes = [1.0, 1.5, 2.0];
    let ends = |c: &'static str| {
        let mut v: Vec<Source> = amplitudes
            .iter()
            .map(|&a| cell("fig4", &[("A", a), ("N", 5.0)], c))
            .collect();
        v.push(Skip);
        v.extend(
            amplitudes
                .iter()
                .map(|&a| cell("fig4", &[("A", a), ("N", 160.0)], c)),
        );
        v
    };
    q.push((
        "the RMS radial velocity of the CM about the plate centre falls steadily, from ",
        ends("v_cm_r_rms"),
    ));
    let nc = |a, c| cell("fig4_nc", &[("A", a)], c);
    q.push((
        "| CM radial RMS < 0.1 A w |\n    |---|---|---|---|\n",
        vec![
            nc(1.0, "A"),
            nc(1.0, "nc_lock"),
            nc(1.0, "nc_cm_still_hi"),
            nc(1.5, "A"),
            nc(1.5, "nc_lock"),
            nc(1.5, "nc_cm_still_lo"),
            nc(1.5, "nc_cm_still_hi"),
            nc(2.0, "A"),
            nc(2.0, "nc_lock"),
            nc(2.0, "nc_cm_still_lo"),
            nc(2.0, "nc_cm_still_hi"),
        ],
    ));
    let mut rel = ends("v_rel_abs");
    rel.extend([Skip, cell("fig4_summary", &[], "rel_min")]);
    q.push(("**never goes to zero**: it falls from ", rel));
    let f4 = |c| cell("fig4_summary", &[], c);
    q.push((
        "**E_CM: disagrees, at every N.** E_CM is ",
        vec![
            f4("disk_ratio_min"),
            f4("disk_ratio_max"),
            f4("below"),
            lo("fig4", "r_cm", None),
            hi("fig4", "r_cm", None),
            lo("fig4", "R_minus_rho", None),
            hi("fig4", "R_minus_rho", None),
            f4("inside"),
            f4("points"),
            f4("locked_ring_ratio_min"),
            f4("locked_ring_ratio_max"),
        ],
    ));
    // Fig. 5: theta against Eq. (4), the sign changes, the fits.
    let f5 = |c| cell("fig5_summary", &[], c);
    q.push((
        "it changes by at most ",
        vec![
            f5("flat_deg"),
            Skip,
            Skip,
            f5("steep_deg"),
            f5("off"),
            f5("both"),
            f5("worst_deg"),
        ],
    ));
    let mut t = Vec::new();
    for a in amplitudes {
        let th = |c| cell("fig5_theta", &[("A", a)], c);
        let at = |c| cell("fig5", &[("A", a), ("N", 160.0)], c);
        t.extend([
            th("A"),
            th("theta_min_deg"),
            th("theta_max_deg"),
            th("N_first"),
            th("N_last"),
            th("eq4_min_deg"),
            th("eq4_max_deg"),
            th("eq4_N_first"),
            cell("fig5_crossings", &[("A", a)], "eq4_threshold_N"),
            at("theta_deg"),
            at("theta_ci"),
            at("theta_eq4_deg"),
        ]);
    }
    q.push((
        "| Eq. (4) at N = 160 |\n  |---|---|---|---|---|---|---|---|---|\n",
        t,
    ));
    q.push((
        "| measured − model (N) |\n  |---|---|---|---|\n",
        rows(
            "fig5_crossings",
            "A",
            &amplitudes,
            &[
                "A",
                "model_down_N",
                "measured_down_N",
                "measured_ci95",
                "measured_minus_model",
            ],
        ),
    ));
    let fit = |k: f64, c| cell("fig5_fits", &[("fit", k)], c);
    let mut t = Vec::new();
    for (k, skips) in [(0.0, 1), (1.0, 0), (2.0, 2)] {
        t.extend((0..skips).map(|_| Skip));
        for c in ["c1", "c1_se", "c2", "c2_se", "rms_residual"] {
            t.push(fit(k, c));
        }
    }
    q.push(("| RMS residual of w_s (1/s) |\n  |---|---|---|---|\n", t));
    // The drive frequency: N_c per w, the exponents, the disk ratio.
    let ws = [3.77, 7.54, 11.31, 15.08];
    let mut t: Vec<Source> = ws
        .iter()
        .map(|&w| cell("omega_nc", &[("w", w)], "w"))
        .collect();
    for c in ["lock", "cm0.05", "cm0.1"] {
        t.push(Skip);
        for &w in &ws {
            for end in ["", "_lo", "_hi"] {
                let name: &'static str = format!("nc_{c}{end}").leak();
                t.push(cell("omega_nc", &[("w", w)], name));
            }
        }
    }
    q.push(("| w (1/s) | ", t));
    let ns = [
        20.0, 25.0, 30.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0, 160.0,
    ];
    q.push((
        "\n  | N | ",
        columns(
            "omega_energy",
            "N",
            &ns,
            &[&["N"], &["exponent", "exponent_ci"]],
        ),
    ));
    // "8 of 10 are consistent with 2 (not: N = 20, ..., and N = 120)".
    let off_two = |r: &Row| (r.get("exponent") - 2.0).abs() > r.get("exponent_ci");
    let [first, last] = span("omega_energy", None, off_two, |r| r.get("N"));
    q.push((
        "Every x is above 0 beyond its interval; ",
        vec![
            calc("omega_energy", move |r| count(r, |x| !off_two(x))),
            calc("omega_energy", |r| r.len() as f64),
            Skip,
            first,
            last,
        ],
    ));
    q.push((
        "That curve is ",
        vec![
            RatioExtreme("omega", "e_cm", "e_disk", false),
            RatioExtreme("omega", "e_cm", "e_disk", true),
        ],
    ));
    // Migration speed against p: the table, the trends.
    let all = [0.3, 0.5, 0.75, 1.25, 1.6, 2.0];
    let inward = [0.3, 0.5, 0.75];
    let mut t = columns(
        "speed",
        "p",
        &all,
        &[
            &["p"],
            &["M_over_m"],
            &["speed_cm_per_period", "speed_ci95"],
        ],
    );
    // "mean distance at 24 periods".
    t.push(Skip);
    t.extend(columns(
        "speed",
        "p",
        &all,
        &[&["end_mean_d"], &["line_r2"]],
    ));
    t.extend(columns(
        "speed",
        "p",
        &inward,
        &[
            &["inverse_sqrt_r2"],
            &["beta_jackknife_per_period", "beta_ci95"],
        ],
    ));
    q.push(("`speed_trends.csv`.\n\n", t));
    // The direction against sign(1 - p), by the interval's sign.
    let agrees = |r: &Row| {
        let (v, h) = (r.get("speed_cm_per_period"), r.get("speed_ci95"));
        sign(v, h) == (r.get("p") - 1.0).signum()
    };
    q.push((
        "**Direction: ",
        vec![
            calc("speed", move |r| count(r, agrees)),
            calc("speed", |r| r.len() as f64),
            // "sign(1 − p)".
            Skip,
            calc("speed", move |r| {
                at_max(r, |x| !agrees(x), |x| x.get("p"), "p")
            }),
        ],
    ));
    let tr = |c| cell("speed_trends", &[], c);
    q.push((
        "line through the three points has slope ",
        vec![tr("inward_speed_slope"), tr("inward_speed_slope_ci95")],
    ));
    let sp = |p, c| cell("speed", &[("p", p)], c);
    q.push((
        "and the slope against p,\n  ",
        vec![
            tr("beta_slope"),
            tr("beta_slope_ci95"),
            Skip,
            Skip,
            Skip,
            Skip,
            sp(0.3, "inverse_sqrt_r2"),
            sp(0.5, "inverse_sqrt_r2"),
            sp(0.75, "inverse_sqrt_r2"),
            sp(0.3, "line_r2"),
            sp(0.5, "line_r2"),
            sp(0.75, "line_r2"),
        ],
    ));
    let outward = Some(("p", 1.1, 10.0));
    q.push((
        "The means rise with p, but the trend,\n  ",
        vec![
            tr("outward_speed_slope"),
            tr("outward_speed_slope_ci95"),
            Skip,
            lo("speed", "line_r2", outward),
            hi("speed", "line_r2", outward),
        ],
    ));
    q.push((
        "6 runs per p resolve a speed to ±",
        vec![
            lo("speed", "speed_ci95", None),
            hi("speed", "speed_ci95", None),
        ],
    ));
    // Wall friction: slopes and spins with and without it, Δ, the rim.
    let intruders = [0.12, 0.2, 1.9];
    let mut t = Vec::new();
    for p in intruders {
        let on = [("p", p), ("friction_off", 0.0)];
        let off = [("p", p), ("friction_off", 1.0)];
        t.extend([
            cell("wall_delta", &[("p", p)], "p"),
            cell("wall", &on, "D_over_d"),
            cell("wall", &on, "drift_cm_per_s"),
            cell("wall", &on, "drift_ci"),
            cell("wall", &off, "drift_cm_per_s"),
            cell("wall", &off, "drift_ci"),
            cell("wall_delta", &[("p", p)], "delta_drift"),
            cell("wall_delta", &[("p", p)], "delta_ci95"),
            cell("wall", &on, "w_s"),
            cell("wall", &on, "w_s_ci"),
            cell("wall", &off, "w_s"),
            cell("wall", &off, "w_s_ci"),
        ]);
    }
    q.push(("| w_s none (1/s) |\n|---|---|---|---|---|---|---|\n", t));
    let mut t = Vec::new();
    for p in intruders {
        let off = [("p", p), ("friction_off", 1.0)];
        let c = |name| cell("wall_rim", &off, name);
        t.extend([c("p"), c("reached"), c("runs")]);
        if p < 1.0 {
            t.extend([c("periods_to_rim"), c("periods_to_rim_ci95")]);
        }
        for name in ["start_cm", "last_cm", "peak_cm", "slide_back_cm"] {
            let ci: &'static str = format!("{name}_ci95").leak();
            t.extend([c(name), c(ci)]);
        }
    }
    q.push(("| slides back (cm) |\n|---|---|---|---|---|---|---|\n", t));
    // Fig. 6: the run's size, the drift at every p, heavy intruders and
    // light ones.
    let f6 = "fig6.summary.json";
    q.push((
        "[`fig6.summary.json`](data/reproduce/fig6.summary.json):\n",
        vec![Json(f6, "runs"), Json(f6, "bead_steps")],
    ));
    for (anchor, ps) in [
        ("Heavy intruders (`fig6.csv`):\n\n", &HEAVY),
        ("Light intruders (`fig6.csv`):\n\n", &LIGHT),
    ] {
        q.push((
            anchor,
            columns(
                "fig6",
                "p",
                ps,
                &[&["p"], &["D_over_d"], &["drift_cm_per_s", "ci95"]],
            ),
        ));
    }
    // Fig. 6's large intruders: the run's size, the table row by row (the
    // change each case makes, then its drifts and distances), the text.
    let l = "large.summary.json";
    q.push((
        "[`large.summary.json`](data/reproduce/large.summary.json):\n",
        vec![Json(l, "runs"), Json(l, "bead_steps")],
    ));
    let lc = |k: f64, c| cell("large", &[("case", k)], c);
    let measured = |k: f64| {
        [
            "drift_cm_per_period",
            "drift_ci95",
            "window1_drift",
            "window1_ci95",
            "window2_drift",
            "window2_ci95",
            "window3_drift",
            "window3_ci95",
            "start_dist_cm",
            "start_ci95",
            "end_dist_cm",
            "end_ci95",
        ]
        .map(|c| lc(k, c))
    };
    let mut t = Vec::new();
    t.extend(measured(0.0));
    // "r0 = R − D − 0.1 d".
    t.extend([Skip, lc(1.0, "r0_cm")]);
    t.extend(measured(1.0));
    t.extend([
        Cell("large", vec![("case", 2.0)], "coverage", 100.0),
        lc(2.0, "N"),
    ]);
    t.extend(measured(2.0));
    t.extend([lc(3.0, "D_over_d"), lc(3.0, "M_over_m")]);
    t.extend(measured(3.0));
    q.push((LARGE_TABLE, t));
    // Fig. 6's drift at p = 0.5 in cm/period (one period is 1/1.2 s).
    let f6 = |c| Cell("fig6", vec![("p", 0.5)], c, 1.0 / 1.2);
    q.push((
        "**Base case: not reproduced.** From R/2 the large intruder's drift over periods 1-16,\n  ",
        vec![
            lc(0.0, "drift_cm_per_period"),
            lc(0.0, "drift_ci95"),
            // "Fig. 6's", "p = 0.5".
            Skip,
            Skip,
            f6("drift_cm_per_s"),
            f6("ci95"),
            cell("fig6", &[("p", 0.5)], "drift_cm_per_s"),
            cell("fig6", &[("p", 0.5)], "ci95"),
            lc(0.0, "window1_drift"),
            lc(0.0, "window1_ci95"),
            // "periods 1-6", "Fig. 6", "12 runs".
            Skip,
            Skip,
            Skip,
            Skip,
            lc(0.0, "window3_drift"),
            lc(0.0, "window3_ci95"),
            lc(0.0, "start_dist_cm"),
            lc(0.0, "start_ci95"),
            lc(0.0, "end_dist_cm"),
            lc(0.0, "end_ci95"),
        ],
    ));
    q.push((
        "**Starting radius: inward from the rim.** ",
        vec![
            lc(1.0, "drift_cm_per_period"),
            lc(1.0, "drift_ci95"),
            lc(1.0, "start_dist_cm"),
            lc(1.0, "start_ci95"),
            lc(1.0, "end_dist_cm"),
            lc(1.0, "end_ci95"),
            // "R/2".
            Skip,
            lc(0.0, "end_dist_cm"),
            lc(0.0, "end_ci95"),
        ],
    ));
    q.push((
        "**Coverage: inward.** At 50 % coverage the intruder from R/2 goes inward, ",
        vec![
            lc(2.0, "drift_cm_per_period"),
            lc(2.0, "drift_ci95"),
            lc(2.0, "end_dist_cm"),
            lc(2.0, "end_ci95"),
        ],
    ));
    q.push((
        "the D/d = 1.5 intruder from R/2 stays where it starts\n  (",
        vec![lc(3.0, "drift_cm_per_period"), lc(3.0, "drift_ci95")],
    ));
    q.push((
        "the `large` section's\n  12 runs end at ",
        vec![
            lc(0.0, "end_dist_cm"),
            lc(0.0, "end_ci95"),
            lc(1.0, "end_dist_cm"),
            lc(1.0, "end_ci95"),
        ],
    ));
    // The energy ledger's run.
    let e = "energy.summary.json";
    q.push((
        "[`energy.summary.json`](data/reproduce/energy.summary.json):\n",
        vec![Json(e, "runs"), Json(e, "bead_steps")],
    ));
    q.extend(energy());
    q.extend(alt_texts());
    // Figs. 7 and 8: the fits to both mean paths.
    let o = |c| cell("fig7_fits", &[("case", 0.0)], c);
    q.push((
        "the mean distance grows from ",
        vec![
            o("start_d"),
            o("end_d"),
            o("v_ls"),
            o("v_ls_ci95"),
            o("line_r2"),
            o("line_chi2"),
            Skip,
            o("v_runs_ci95"),
        ],
    ));
    let i = |c| cell("fig7_fits", &[("case", 1.0)], c);
    q.push((
        "from the border): mean ",
        vec![
            i("start_d"),
            i("end_d"),
            Skip,
            i("r0"),
            i("r0_ci95"),
            i("beta"),
            i("beta_ci95"),
            i("beta_jackknife"),
            i("beta_jackknife_ci95"),
            // "beta < 0", "physics.md §3".
            Skip,
            Skip,
            i("law_r2"),
            i("line_r2"),
            i("law_chi2"),
            i("line_chi2"),
            i("inverse_square_r2"),
        ],
    ));
    // Bottom friction (`bottom --runs 23`): the table, row by row.
    let mu = [0.0, 0.3, 1.0, 3.0, 10.0];
    let b = "bottom";
    let mut t: Vec<Source> = mu
        .iter()
        .map(|&m| cell(b, &[("mu_b", m)], "mu_b"))
        .collect();
    for (v, d) in [
        ("drift", "drift_diff"),
        ("w_s", "w_s_diff"),
        ("theta", "theta_diff"),
    ] {
        let (vc, dc) = (format!("{v}_ci"), format!("{d}_ci"));
        let (vc, dc): (&'static str, &'static str) = (vc.leak(), dc.leak());
        t.extend(columns(b, "mu_b", &mu, &[&[v, vc]]));
        t.extend(columns(b, "mu_b", &mu[1..], &[&[d, dc]]));
    }
    t.extend(columns(b, "mu_b", &mu, &[&["theta_resultant"]]));
    q.push(("| mu_b (1/s) |", t));
    // The runs' sizes, from their summaries.
    let b = "bottom.summary.json";
    q.push((
        "`swirl reproduce bottom --runs 23` (seed 1; [`",
        vec![Json(b, "runs"), Skip, Json(b, "bead_steps")],
    ));
    let r = "ring.summary.json";
    q.push((
        "`swirl reproduce ring` (seed 1; [`",
        vec![Json(r, "runs"), Json(r, "bead_steps")],
    ));
    // The ring scan: one row per point.
    let points = [
        (0.0, 0.7, 0.7),
        (0.0, 0.9, 0.7),
        (1.0, 0.5, 0.4),
        (1.0, 0.5, 0.45),
        (1.0, 0.5, 0.5),
        (1.0, 0.5, 0.55),
        (1.0, 0.5, 0.6),
        (1.0, 0.5, 0.65),
        (1.0, 0.5, 0.7),
    ];
    let mut t = Vec::new();
    for (scan, p, c) in points {
        let at = [("scan", scan), ("p", p), ("coverage", c)];
        t.push(cell("ring", &at, "p"));
        t.push(Cell("ring", at.to_vec(), "coverage", 100.0));
        for c in [
            "N",
            "drift_half",
            "drift_half_ci95",
            "drift_rim",
            "drift_rim_ci95",
            "end_half_cm",
            "end_half_cm_ci95",
            "end_rim_cm",
            "end_rim_cm_ci95",
            "gap_cm",
            "gap_cm_ci95",
        ] {
            t.push(cell("ring", &at, c));
        }
    }
    q.push((
        "| rim − R/2 (cm) | verdict |\n|---|---|---|---|---|---|---|---|\n",
        t,
    ));
    q
}

/// The `k`-th value of `column` (from 0) over the rows that `keep`, NaN
/// if there are fewer.
fn nth(
    file: &'static str,
    k: usize,
    keep: impl Fn(&Row) -> bool + 'static,
    column: &'static str,
) -> Source {
    calc(file, move |r| {
        let mut kept = r.iter().filter(|x| keep(x));
        kept.nth(k).map_or(f64::NAN, |x| x.get(column))
    })
}

/// The numbers of the charts' alt texts (those of `energy` are with its
/// section), each from the table the chart draws.
fn alt_texts() -> Vec<(&'static str, Vec<Source>)> {
    let mut q: Vec<(&'static str, Vec<Source>)> = Vec::new();
    // Fig. 1: the distance after the first period and at the end, the
    // fit's slope; Fig. 2: the best bead and its fast circle.
    let f1 = |c| cell("fig1_summary", &[], c);
    q.push((
        "![Fig. 1: the intruder's distance to the centre of mass against time, ",
        vec![
            f1("distance_start_cm"),
            f1("distance_end_cm"),
            f1("drift_cm_per_s"),
        ],
    ));
    // The best bead, as `fig2_summary.csv` names it (235, the table's).
    q.push((
        "![Fig. 2: bead ",
        vec![
            cell("fig2_summary", &[], "best_bead"),
            cell("fig2_fits", &[("bead", 235.0)], "R_minus_rho_eff"),
        ],
    ));
    // Fig. 6: the drift's sign against p.
    let f6 = |p: f64| cell("fig6", &[("p", p)], "drift_cm_per_s");
    let s6 = |r: &Row| sign(r.get("drift_cm_per_s"), r.get("ci95"));
    let heavy = |r: &Row| r.get("p") < 1.0;
    let mut t = vec![f6(0.2), cell("fig6", &[("p", 0.2)], "p")];
    t.extend((0..4).map(|k| nth("fig6", k, move |r| heavy(r) && s6(r) == 0.0, "p")));
    let outward = move |r: &Row| heavy(r) && s6(r) > 0.0;
    t.extend(span("fig6", None, outward, |r| r.get("drift_cm_per_s")));
    t.push(Skip);
    t.extend((0..3).map(|k| nth("fig6", k, outward, "p")));
    t.extend(span(
        "fig6",
        None,
        move |r| !heavy(r),
        |r| r.get("drift_cm_per_s"),
    ));
    q.push((
        "![Fig. 6: the intruder's radial drift against p, ensemble means with 95 % intervals; ",
        t,
    ));
    // Wall friction: the slopes with and without it.
    let w = |p: f64, off: f64| cell("wall", &[("p", p), ("friction_off", off)], "drift_cm_per_s");
    q.push((
        "ensemble means with 95 % intervals: at p = 0.12 and 0.2 the 12-period slope is ",
        vec![
            w(0.12, 0.0),
            w(0.2, 0.0),
            w(0.12, 1.0),
            w(0.2, 1.0),
            Skip,
            w(1.9, 0.0),
            w(1.9, 1.0),
        ],
    ));
    // Migration speed and beta against p.
    let sp = |p: f64, c| cell("speed", &[("p", p)], c);
    let mut t: Vec<Source> = [0.3, 0.5, 0.75]
        .map(|p| sp(p, "speed_cm_per_period"))
        .into();
    t.extend([Skip, Skip, Skip]);
    t.extend([1.25, 1.6, 2.0].map(|p| sp(p, "speed_cm_per_period")));
    // "p = 1.25, 1.6, 2", "p = 1", "(1 - beta t)", "p = 0.3, 0.5, 0.75",
    // "95 %".
    t.extend((0..9).map(|_| Skip));
    let beta = |p: f64, end: f64| {
        calc("speed", move |r| {
            let x = r.iter().find(|x| x.get("p") == p).expect("p in speed.csv");
            x.get("beta_jackknife_per_period") + end * x.get("beta_ci95")
        })
    };
    t.extend([
        beta(0.3, 0.0),
        Skip,
        beta(0.3, -1.0),
        beta(0.3, 1.0),
        beta(0.5, 0.0),
        beta(0.75, 0.0),
    ]);
    q.push((
        "in cm per drive period, ensemble means with 95 % intervals; ",
        t,
    ));
    // Fig. 4: E_CM at the ends of the sweep and at its maximum, to 2
    // significant digits, and the compact disk's maximum.
    let n_is = |n: f64| move |r: &Row| r.get("N") == n;
    let e_cm = |r: &Row| r.get("e_cm");
    let peak = move |max: bool| {
        approx("fig4", 2, move |r| {
            let peaks = [1.0, 1.5, 2.0].map(|a| range(r, |x| x.get("A") == a, e_cm).1);
            extreme(peaks.into_iter(), max)
        })
    };
    let peak_n = calc("fig4", move |r| {
        let ns = [1.0, 1.5, 2.0].map(|a| at_max(r, |x| x.get("A") == a, e_cm, "N"));
        if ns.iter().all(|&n| n == ns[0]) {
            ns[0]
        } else {
            f64::NAN
        }
    });
    let mut t: Vec<Source> = span("fig4", Some(2), n_is(5.0), e_cm).into();
    t.extend([Skip, peak(false), peak(true), peak_n]);
    t.extend(span("fig4", Some(2), n_is(160.0), e_cm));
    t.extend([
        Skip,
        approx("fig4", 2, |r| range(r, |_| true, |x| x.get("e_disk")).1),
        calc("fig4", |r| at_max(r, |_| true, |x| x.get("e_disk"), "N")),
        // "Fig. 4".
        Skip,
    ]);
    // The radial speeds at N = 5 and 160: relative to the CM, of the CM
    // (and where it stays below 0.05 A w), about the plate centre.
    let speed = |c: &'static str| move |r: &Row| r.get(c);
    t.extend(span("fig4", None, n_is(5.0), speed("v_rel_abs")));
    t.push(Skip);
    t.extend(span("fig4", None, n_is(160.0), speed("v_rel_abs")));
    // "N = 160", "0.05 A w".
    t.extend([Skip, Skip]);
    t.extend(span("fig4", None, n_is(5.0), speed("v_cm_r_rms")));
    t.extend(span("fig4", None, n_is(160.0), speed("v_cm_r_rms")));
    t.extend([
        lo("fig4_nc", "nc_cm_still_lo", None),
        hi("fig4_nc", "nc_cm_still_lo", None),
        Skip,
    ]);
    t.extend(span("fig4", None, n_is(5.0), speed("v_r_abs")));
    t.push(Skip);
    t.extend(span("fig4", None, n_is(160.0), speed("v_r_abs")));
    q.push((
        "![Fig. 4: E_CM against N for A = 1, 1.5 and 2 cm; the measured points rise from ",
        t,
    ));
    // The drive frequency: E_CM / w², the lock, the CM's radial motion.
    let om = "omega";
    let per_w2 = |r: &Row| r.get("e_cm_over_w2");
    let peaks = move |max: bool| {
        calc(om, move |r| {
            let ws = [3.77, 7.54, 11.31, 15.08];
            let p = ws.map(|w| range(r, |x| (x.get("w") - w).abs() < 0.005, per_w2).1);
            extreme(p.into_iter(), max)
        })
    };
    let peak_n = calc(om, move |r| {
        let ns = [3.77, 7.54, 11.31, 15.08]
            .map(|w| at_max(r, |x| (x.get("w") - w).abs() < 0.005, per_w2, "N"));
        if ns.iter().all(|&n| n == ns[0]) {
            ns[0]
        } else {
            f64::NAN
        }
    });
    // The same value at every w, NaN otherwise.
    let same = |column: &'static str| {
        calc("omega_nc", move |r| {
            let (lo, hi) = range(r, |_| true, |x| x.get(column));
            if lo == hi { lo } else { f64::NAN }
        })
    };
    let disk = |r: &Row| r.get("e_disk") / (r.get("w") * r.get("w"));
    let mut t: Vec<Source> = (0..4).map(|_| Skip).collect();
    t.extend(span(om, None, |r| r.get("N") == 5.0, per_w2));
    t.extend([Skip, peaks(false), peaks(true), peak_n]);
    t.extend(span(om, None, |r| r.get("N") == 160.0, per_w2));
    t.extend([
        Skip,
        calc(om, move |r| range(r, |_| true, disk).1),
        calc(om, move |r| at_max(r, |_| true, disk, "N")),
        // "below 0.9 at N = 5-15".
        Skip,
        Skip,
        Skip,
        lo("omega_nc", "nc_lock", None),
        hi("omega_nc", "nc_lock", None),
    ]);
    let over_aw = |r: &Row| r.get("v_cm_r_rms_over_Aw");
    t.extend(span(om, None, |r| r.get("N") == 5.0, over_aw));
    let [_, at_160] = span(om, None, |r| r.get("N") == 160.0, over_aw);
    t.extend([
        Skip,
        at_160,
        Skip,
        Skip,
        same("nc_cm0.1"),
        Skip,
        same("nc_cm0.05"),
    ]);
    q.push(("![E_CM divided by w² against N for w = ", t));
    // Fig. 5: theta per amplitude over N = 20-120 and at N = 160, Eq. (4)'s
    // thresholds and values there; w_s at small N and at N = 160, the
    // model's downward zeros.
    let f5 = "fig5";
    let theta = |r: &Row| r.get("theta_deg");
    let mut t = Vec::new();
    for a in [1.0, 1.5, 2.0] {
        let mid = move |r: &Row| r.get("A") == a && (20.0..=120.0).contains(&r.get("N"));
        t.extend(span(f5, None, mid, theta));
        t.push(Skip);
    }
    let at_160 = |r: &Row| r.get("N") == 160.0;
    // "from N = 20 to 120".
    t.extend([Skip, Skip]);
    t.extend(span(f5, None, at_160, theta));
    // "N = 160", "Eq. (4)", "180 degrees".
    t.extend([Skip, Skip, Skip]);
    t.extend([2.0, 1.5, 1.0].map(|a| cell("fig5_crossings", &[("A", a)], "eq4_threshold_N")));
    t.extend([Skip, Skip, Skip]);
    t.extend(span(f5, None, at_160, |r| r.get("theta_eq4_deg")));
    // "N = 160", "N = 110-140", "Fig. 5".
    t.extend([Skip, Skip, Skip, Skip]);
    t.extend(span(f5, None, |r| r.get("N") <= 30.0, |r| r.get("w_s")));
    t.extend([Skip, Skip]);
    let [low, high] = span(f5, None, at_160, |r| r.get("w_s"));
    // "N = 160", "Eqs. 3 and 5", "Eq. (4)", "A = 2 cm".
    t.extend([high, low, Skip, Skip, Skip, Skip, Skip]);
    t.extend(span(
        "fig5_crossings",
        None,
        |_| true,
        |r| r.get("model_down_N"),
    ));
    q.push(("![Fig. 5: the measured phase lag theta against N: ", t));
    // Figs. 7 and 8: each case's mean path and the spread of its runs at
    // the end.
    let mut t = Vec::new();
    for (case, file) in [(0.0, "fig7_outward"), (1.0, "fig7_inward")] {
        let fit = |c| cell("fig7_fits", &[("case", case)], c);
        let last_runs = move |max: bool| {
            calc(file, move |r| {
                let end = r.last().expect("a path");
                let runs = end.head.iter().zip(end.cells);
                let runs = runs.filter(|(h, _)| h.starts_with("run_")).map(|(_, v)| *v);
                extreme(runs, max)
            })
        };
        // "Figs. 7 and 8".
        if case == 1.0 {
            t.extend([Skip, Skip]);
        }
        t.extend([
            fit("p"),
            fit("runs"),
            calc(file, |r| r[0].get("mean_d")),
            last_runs(false),
            last_runs(true),
            calc(file, |r| r[r.len() - 1].get("t")),
            calc(file, |r| r[r.len() - 1].get("mean_d")),
        ]);
    }
    q.push(("![Figs. 7 and 8, outward case (p = ", t));
    // The large intruders: each case's distance at the first window edge
    // and at the end, the base case's and the rim start's drift per third.
    let lc = |k: f64, c| cell("large", &[("case", k)], c);
    q.push((
        "![Large intruders: the mean distance to the CM against time for the four cases; ",
        vec![
            lc(0.0, "start_dist_cm"),
            lc(0.0, "end_dist_cm"),
            lc(1.0, "start_dist_cm"),
            lc(1.0, "end_dist_cm"),
            Cell("large", vec![("case", 2.0)], "coverage", 100.0),
            lc(2.0, "start_dist_cm"),
            lc(2.0, "end_dist_cm"),
            lc(3.0, "start_dist_cm"),
            lc(3.0, "end_dist_cm"),
            // "95 % intervals".
            Skip,
            lc(0.0, "window1_drift"),
            lc(0.0, "window3_drift"),
            lc(1.0, "window1_drift"),
        ],
    ));
    // Bottom friction: drift, spin and lag against mu_b.
    let b = |mu: f64, c| cell("bottom", &[("mu_b", mu)], c);
    let upto3 = |r: &Row| r.get("mu_b") <= 3.0;
    let mut t: Vec<Source> = (0..5).map(|_| Skip).collect();
    t.push(b(0.0, "drift_runs"));
    t.extend(span("bottom", None, upto3, |r| r.get("drift")));
    t.push(approx("bottom", 1, move |r| {
        let kept: Vec<f64> = r
            .iter()
            .filter(|x| upto3(x))
            .map(|x| x.get("drift_ci"))
            .collect();
        kept.iter().sum::<f64>() / kept.len() as f64
    }));
    t.extend([Skip, Skip, b(10.0, "drift"), b(10.0, "drift_ci"), Skip]);
    t.extend([
        b(0.0, "w_s"),
        Skip,
        b(0.3, "w_s"),
        Skip,
        b(1.0, "w_s"),
        Skip,
    ]);
    let [_, still] = span(
        "bottom",
        None,
        |r| r.get("mu_b") >= 3.0,
        |r| r.get("w_s").abs(),
    );
    t.extend([still, Skip, Skip]);
    t.extend([b(0.0, "theta"), Skip]);
    t.extend([0.3, 1.0, 3.0, 10.0].map(|mu| b(mu, "theta")));
    q.push(("![The steel intruder's drift against mu_b = ", t));
    // The ring scan: the final distances against coverage at p = 0.5.
    let r = |c: f64, col| cell("ring", &[("scan", 1.0), ("coverage", c)], col);
    let mut t = vec![
        r(0.4, "end_half_cm"),
        r(0.4, "end_rim_cm"),
        Skip,
        r(0.7, "end_half_cm"),
        r(0.7, "end_rim_cm"),
        // "70 %", "R/2".
        Skip,
        Skip,
    ];
    t.extend(
        span(
            "ring",
            None,
            |r| r.get("scan") == 1.0,
            |r| r.get("end_half_cm_ci95").min(r.get("end_rim_cm_ci95")),
        )
        .into_iter()
        .take(1),
    );
    t.extend(
        span(
            "ring",
            None,
            |r| r.get("scan") == 1.0,
            |r| r.get("end_half_cm_ci95").max(r.get("end_rim_cm_ci95")),
        )
        .into_iter()
        .skip(1),
    );
    q.push(("8 runs each with 95 % intervals: both rise from about ", t));
    q
}

/// The energy section's analysis: its charts' alt texts, the steady
/// state, the channels, the scaling and E_CM, from `energy.csv` (per
/// point) and `energy_summary.csv` (the fits over the sweep).
fn energy() -> Vec<(&'static str, Vec<Source>)> {
    const E: &str = "energy";
    let es = |c| cell("energy_summary", &[], c);
    let n_in = |lo: f64, hi: f64| move |r: &Row| (lo..=hi).contains(&r.get("N"));
    let amp = |a: f64| move |r: &Row| r.get("A") == a;
    // A channel's share of the dissipation, in %.
    let share = |c: &'static str| {
        move |r: &Row| {
            let d: f64 = [
                "bead_dashpot",
                "wall_dashpot",
                "wall_friction",
                "bottom_friction",
            ]
            .iter()
            .map(|k| r.get(&format!("d_{k}")))
            .sum();
            100.0 * r.get(c) / d
        }
    };
    let amplitudes = [1.0, 1.5, 2.0];
    let peak = |a: f64| calc(E, move |r| range(r, amp(a), |x| x.get("p_drive")).1);
    let peak_n = |max: bool| {
        calc(E, move |r| {
            let ns = [1.0, 1.5, 2.0].map(|a| at_max(r, amp(a), |x| x.get("p_drive"), "N"));
            let (lo, hi) = ns
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), &n| (l.min(n), h.max(n)));
            if max { hi } else { lo }
        })
    };
    let balance = |r: &Row| r.get("e_balance_over_e_cm");
    let mut q = Vec::new();
    let mut t: Vec<Source> = span(E, None, n_in(5.0, 5.0), |r| r.get("p_drive")).into();
    t.push(Skip);
    t.extend(amplitudes.map(peak));
    t.extend([peak_n(false), peak_n(true)]);
    t.extend(amplitudes.map(|a| cell(E, &[("A", a), ("N", 160.0)], "p_drive")));
    t.push(Skip);
    t.extend(span(E, None, n_in(40.0, 160.0), balance));
    t.push(Skip);
    t.extend(span(E, None, n_in(5.0, 30.0), balance));
    t.extend([
        RatioExtreme(E, "e_paper", "e_cm", false),
        RatioExtreme(E, "e_paper", "e_cm", true),
    ]);
    q.push((
        "![Injected power against N, log scale, for A = 1, 1.5 and 2 cm: it rises from ",
        t,
    ));
    let imbalance = |r: &Row| r.get("imbalance").abs();
    q.push((
        "**Steady state.** Injected and dissipated power agree to within ",
        vec![
            calc(E, move |r| 100.0 * range(r, n_in(20.0, 160.0), imbalance).1),
            Skip,
            Cell("energy_summary", vec![], "worst_imbalance", 100.0),
            calc(E, move |r| at_max(r, |_| true, imbalance, "N")),
            calc(E, move |r| at_max(r, |_| true, imbalance, "A")),
        ],
    ));
    let mut t = vec![hi(E, "d_bottom_friction", None)];
    t.extend(span(E, None, n_in(5.0, 50.0), share("d_wall_friction")));
    t.extend([Skip, es("dominant_points"), es("points")]);
    t.extend(span(E, None, n_in(120.0, 160.0), share("d_bead_dashpot")));
    t.extend([Skip, Skip]);
    t.extend(span(E, None, n_in(5.0, 5.0), share("d_wall_dashpot")));
    let [_, wall_dashpot_160] = span(E, None, n_in(160.0, 160.0), share("d_wall_dashpot"));
    t.extend([Skip, wall_dashpot_160]);
    q.push(("**Where it goes.** Bottom friction is off (`mu_b = ", t));
    // How far P falls from its maximum to N = 160, over the amplitudes.
    let fall = move |max: bool| {
        calc(E, move |r| {
            let f = [1.0, 1.5, 2.0].map(|a| {
                let end = at_max(r, amp(a), |x| x.get("N"), "p_drive");
                100.0 * (1.0 - end / range(r, amp(a), |x| x.get("p_drive")).1)
            });
            let (lo, hi) = f
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
            if max { hi } else { lo }
        })
    };
    // The N of E_CM's maximum, the same at every amplitude.
    let e_cm_peak = calc(E, move |r| {
        let ns = [1.0, 1.5, 2.0].map(|a| at_max(r, amp(a), |x| x.get("e_cm"), "N"));
        if ns.iter().all(|&n| n == ns[0]) {
            ns[0]
        } else {
            f64::NAN
        }
    });
    let mut t = vec![peak_n(false), peak_n(true)];
    t.extend(amplitudes.map(peak));
    t.extend([Skip, Skip, Skip, fall(false), fall(true), Skip, e_cm_peak]);
    for a in ["1", "1.5", "2"] {
        let x: &'static str = format!("n_exponent_A{a}").leak();
        let se: &'static str = format!("n_exponent_A{a}_2se").leak();
        t.extend([es(x), es(se)]);
    }
    t.extend([es("a_exponent_min"), es("a_exponent_max")]);
    q.push((
        "**Scaling.** P is not a power law in N. It rises to a maximum near N = ",
        t,
    ));
    // The locked points from N = 40 on that are beyond 10 % of 1.
    let beyond = move |r: &Row| r.get("N") >= 40.0 && (balance(r) - 1.0).abs() > 0.1;
    let mut t = vec![
        Skip,
        RatioExtreme(E, "e_cm", "e_paper", false),
        RatioExtreme(E, "e_cm", "e_paper", true),
        Skip,
    ];
    t.extend(span(E, None, n_in(40.0, 160.0), balance));
    let [locked_from_40, _] = span(E, None, n_in(40.0, 160.0), |r| r.get("theta_resultant"));
    t.extend([Skip, locked_from_40, Skip]);
    t.extend(span(E, None, n_in(5.0, 30.0), balance));
    t.extend([Skip, Skip, Skip]);
    t.extend(span(E, None, beyond, balance));
    t.extend(span(E, None, beyond, |r| r.get("N")));
    t.extend(span(E, None, |_| true, |r| r.get("d_over_d_paper")));
    t.extend([
        RatioExtreme(E, "e_cm", "e_paper", false),
        RatioExtreme(E, "e_cm", "e_paper", true),
    ]);
    q.push(("**E_CM: the power balance explains it from N = ", t));
    q
}

#[test]
fn the_doc_quotes_the_data_files() {
    let doc = doc();
    let bad: Vec<String> = quotes()
        .iter()
        .flat_map(|(anchor, sources)| check(&doc, anchor, sources))
        .collect();
    assert!(bad.is_empty(), "docs/reproduction.md:\n{}", bad.join("\n"));
}

/// A drift's sign from its 95 % interval (0 when it contains 0), as
/// `swirl-paper` decides it.
fn sign(mean: f64, half: f64) -> f64 {
    if mean - half <= 0.0 && mean + half >= 0.0 {
        0.0
    } else {
        mean.signum()
    }
}

/// The cells of the first table row in `text` that starts with `label`,
/// after the label, without emphasis.
fn row_cells(text: &str, label: &str) -> Vec<String> {
    let row = text.lines().find(|l| l.starts_with(label));
    let row = row.unwrap_or_else(|| panic!("no row {label:?}"));
    row[label.len()..]
        .split('|')
        .map(|c| c.trim().trim_matches('*').to_owned())
        .filter(|c| !c.is_empty())
        .collect()
}

/// The verdicts in the doc's tables follow from the files' intervals:
/// Fig. 6's per p (the interval's sign against the paper's, inward below
/// p = 1 and outward above), the large intruders' direction per case.
#[test]
fn the_doc_verdicts_follow_the_data_files() {
    let doc = doc();
    let t = table("fig6");
    let index = |c: &str| column_index(&t, "fig6", c);
    let (p, m, h) = (index("p"), index("drift_cm_per_s"), index("ci95"));
    for (anchor, label, ps) in [
        ("Heavy intruders (`fig6.csv`):\n\n", "| vs inward |", &HEAVY),
        (
            "Light intruders (`fig6.csv`):\n\n",
            "| vs outward |",
            &LIGHT,
        ),
    ] {
        let want: Vec<&str> = ps
            .iter()
            .map(|&k| {
                let r = t.rows.iter().find(|r| (r[p] - k).abs() < 0.005).unwrap();
                let s = sign(r[m], r[h]);
                if s == 0.0 {
                    "undecided"
                } else if s == (k - 1.0).signum() {
                    "agrees"
                } else {
                    "disagrees"
                }
            })
            .collect();
        let text = block(&doc, anchor).unwrap_or_else(|| panic!("no {anchor:?}"));
        assert_eq!(row_cells(text, label), want, "{anchor:?}");
    }
    // The large intruders: each case's direction over the whole run.
    let t = table("large");
    let index = |c: &str| column_index(&t, "large", c);
    let (m, h) = (index("drift_cm_per_period"), index("drift_ci95"));
    let want: Vec<&str> = t
        .rows
        .iter()
        .map(|r| match sign(r[m], r[h]) {
            s if s > 0.0 => "outward",
            s if s < 0.0 => "inward",
            _ => "undecided",
        })
        .collect();
    let text = block(&doc, LARGE_TABLE).expect("the large table");
    let found: Vec<String> = text
        .lines()
        .map(|l| row_cells(l, "|").last().cloned().unwrap_or_default())
        .collect();
    assert_eq!(found, want, "the large table's directions");
}

/// The checker itself: a planted wrong number and a missing anchor fail,
/// the true ones pass.
#[test]
fn a_drifted_number_is_caught() {
    assert_eq!(
        numbers("drift −0.129 ± 0.005 cm/s, +1.5 at N = 20-30, 1.05e10 bead-steps, w1 = 7.5 1/s"),
        ["-0.129", "0.005", "1.5", "20", "30", "1.05e10", "7.5"]
    );
    assert_eq!(as_written(1.0498e10, "1.05e10"), "1.05e10");
    assert_eq!(as_written(-0.12876, "-0.129"), "-0.129");
    assert_eq!(as_written(-0.0004, "0.000"), "0.000");
    let doc = doc();
    let (anchor, sources) = &quotes()[0];
    assert!(check(&doc, anchor, sources).is_empty());
    let at = doc.find(anchor).unwrap() + anchor.len();
    let n = numbers(&doc[at..])[0].clone();
    let planted = format!("{}9{}", &doc[..at], &doc[at..]);
    assert!(!check(&planted, anchor, sources).is_empty(), "{n}");
    assert!(!check(&doc, "no such anchor in the doc", sources).is_empty());
}

/// Every table in `docs/data/reproduce/` has its units sidecar, naming
/// each of its columns with a unit.
#[test]
fn every_data_table_has_its_units() {
    let mut seen = 0;
    for entry in std::fs::read_dir(data("")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_owned();
        let Some(stem) = name.strip_suffix(".csv") else {
            continue;
        };
        seen += 1;
        let head = std::fs::read_to_string(&path).unwrap();
        let head = head.lines().next().unwrap_or("");
        let units = std::fs::read_to_string(data(&format!("{stem}.units.json")))
            .unwrap_or_else(|e| panic!("{stem}.units.json: {e}"));
        for column in head.split(',') {
            let at = units
                .find(&format!("\"name\": \"{column}\""))
                .unwrap_or_else(|| panic!("{stem}.units.json: no column {column}"));
            // Each column's object holds its unit (the keys are sorted:
            // meaning, name, unit).
            let rest = &units[at..];
            let end = rest.find('}').unwrap();
            assert!(
                rest[..end].contains("\"unit\""),
                "{stem}: {column} has no unit"
            );
        }
    }
    assert!(seen > 0, "no tables in docs/data/reproduce");
}
