//! The ring section's files (`ring.csv`, the final-distance chart) and
//! its markdown, from its [`Analysis`].

use super::{Analysis, CENTRE, Onset, P_COVERAGE, Point, RESOLUTION, Ring, SCAN_P};
use crate::PaperError;
use crate::Sizes;
use crate::columns;
use crate::large::Outcome;
use crate::report::{col, count, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};

/// The verdict's code in `ring.csv`.
fn code(r: Ring) -> f64 {
    match r {
        Ring::Unresolved => 0.0,
        Ring::Apart => 1.0,
        Ring::Centre => 2.0,
        Ring::At(..) => 3.0,
    }
}

/// Mean and half-width of an outcome's field, NaN without runs.
fn of(o: &Option<Outcome>, f: impl Fn(&Outcome) -> (f64, f64)) -> (f64, f64) {
    o.as_ref().map_or((f64::NAN, f64::NAN), f)
}

fn row(scan: f64, pt: &Point) -> Vec<f64> {
    let runs = |o: &Option<Outcome>| o.as_ref().map_or(0.0, |o| o.runs as f64);
    let n = super::case(pt.p, pt.coverage, super::Start::Half).beads() as f64;
    let (ring, ring_ci) = match pt.ring {
        Ring::At(m, h) => (m, h),
        _ => (f64::NAN, f64::NAN),
    };
    let mut r = vec![scan, pt.p, pt.coverage, n, runs(&pt.half), runs(&pt.rim)];
    for x in [
        of(&pt.half, |o| o.drift),
        of(&pt.rim, |o| o.drift),
        of(&pt.half, |o| o.end),
        of(&pt.rim, |o| o.end),
        pt.gap,
    ] {
        r.extend([x.0, x.1]);
    }
    r.extend([code(pt.ring), ring, ring_ci]);
    r
}

fn header() -> Vec<swirl_host::units::Column> {
    let mut h = vec![
        col(
            "scan",
            "1",
            "0: the p scan at 70 % coverage, 1: the coverage scan at p = 0.5",
        ),
        col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
        col(
            "coverage",
            "1",
            "area fraction of the plate covered by beads",
        ),
        columns::beads(),
        col("runs_half", "1", "finished runs started at R/2"),
        col("runs_rim", "1", "finished runs started at the rim"),
    ];
    for (name, unit, what) in [
        ("drift_half", "cm/period", "drift of |r_i - r_cm| from R/2"),
        (
            "drift_rim",
            "cm/period",
            "drift of |r_i - r_cm| from the rim",
        ),
        ("end_half_cm", "cm", "final distance to the CM from R/2"),
        ("end_rim_cm", "cm", "final distance to the CM from the rim"),
        (
            "gap_cm",
            "cm",
            "final distance from the rim minus from R/2 (Welch)",
        ),
    ] {
        h.push(col(name, unit, format!("mean {what}")));
        h.push(col(
            format!("{name}_ci95"),
            unit,
            format!("95 % interval half-width of {name}"),
        ));
    }
    h.push(col(
        "verdict",
        "1",
        "ring criterion: 0 unresolved, 1 apart, 2 centre, 3 ring",
    ));
    h.push(col(
        "ring_cm",
        "cm",
        "the ring's distance to the CM (both starts pooled)",
    ));
    h.push(col(
        "ring_ci95",
        "cm",
        "95 % interval half-width of ring_cm",
    ));
    h
}

/// A table row of markdown cells.
fn cells(first: String, pt: &Point) -> Vec<String> {
    let both = |f: &dyn Fn(&Outcome) -> (f64, f64)| {
        let (h, r) = (of(&pt.half, f), of(&pt.rim, f));
        format!("{}; {}", pm(h.0, h.1), pm(r.0, r.1))
    };
    let runs = |o: &Option<Outcome>| o.as_ref().map_or(0, |o| o.runs);
    vec![
        first,
        format!("{}; {}", runs(&pt.half), runs(&pt.rim)),
        both(&|o| o.drift),
        both(&|o| o.end),
        pm(pt.gap.0, pt.gap.1),
        match pt.ring {
            Ring::At(m, h) => format!("**ring at {}**", pm(m, h)),
            r => r.name().to_owned(),
        },
    ]
}

const HEADER: [&str; 6] = [
    "",
    "runs (R/2; rim)",
    "drift (cm/period; R/2; rim)",
    "final distance (cm; R/2; rim)",
    "rim − R/2 (cm)",
    "verdict",
];

/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let mut rows: Vec<Vec<f64>> = a.by_p.iter().map(|pt| row(0.0, pt)).collect();
    rows.extend(a.by_coverage.iter().map(|pt| row(1.0, pt)));
    write_csv(dir, "ring.csv", &header(), &rows)?;

    let mut chart = Chart::new(
        "Large intruder, p = 0.5: final distance to the CM against coverage",
        "coverage (%)",
        "final |r_i - r_cm| (cm)",
    );
    for (k, (name, c, pick)) in [
        ("from R/2", colour::BLACK, true),
        ("from the rim", colour::RED, false),
    ]
    .into_iter()
    .enumerate()
    {
        let pts: Vec<(f64, (f64, f64))> = a
            .by_coverage
            .iter()
            .map(|pt| {
                let o = if pick { &pt.half } else { &pt.rim };
                (100.0 * pt.coverage + 0.4 * k as f64, of(o, |o| o.end))
            })
            .filter(|(_, e)| e.0.is_finite())
            .collect();
        chart.add(
            Series::new(
                name,
                pts.iter().map(|(x, e)| (*x, e.0)).collect(),
                c,
                Style::Markers(4),
            )
            .with_errors(pts.iter().map(|(_, e)| e.1).collect()),
        );
    }
    chart.save(dir, "repro-ring-coverage")?;

    let runs = a
        .by_p
        .iter()
        .chain(&a.by_coverage)
        .find_map(|pt| pt.half.as_ref())
        .map_or(0, |o| o.runs);
    let mut md = String::from("## Fig. 6's large intruder: the ring\n\n");
    let _ = writeln!(
        md,
        "Set-up: the `large` section's (Fig. 6 plate, D/d = 2.5, angle 180°), each point run from r0 = R/2 and from the rim (r0 = R − D − 0.1 d); {} per start, {} periods each. Drift = slope of |r_i − r_cm| over periods {:.1}-{:.1} (cm per drive period), final distance = the last sample; means with 95 % t intervals. Ring criterion: the two starts' final distances agree (Welch 95 % interval of the difference contains 0 and is within ±{RESOLUTION} cm) at a distance whose upper 95 % bound is beyond {CENTRE} cm (the intruder's diameter) from the CM. {}.\n",
        count(runs, "run"),
        a.periods,
        super::large::windows(a.periods)[0],
        a.periods,
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![final distance against coverage](ring/repro-ring-coverage.png)\n"
    );
    let _ = writeln!(md, "At {:.0} % coverage:\n", 100.0 * P_COVERAGE);
    let by_p: Vec<Vec<String>> = a
        .by_p
        .iter()
        .map(|pt| cells(format!("p = {}", pt.p), pt))
        .collect();
    md += &table(&HEADER, &by_p);
    let _ = writeln!(md, "\nAt p = {SCAN_P}:\n");
    let by_c: Vec<Vec<String>> = a
        .by_coverage
        .iter()
        .map(|pt| cells(format!("{:.0} %", 100.0 * pt.coverage), pt))
        .collect();
    md += &table(&HEADER, &by_c);
    let pc = |c: f64| format!("{:.0} %", 100.0 * c);
    let onset = match a.onset {
        Onset::Between { below, above } => format!(
            "the ring appears between {} (no ring) and {} (a ring at every scanned coverage from it up)",
            pc(below),
            pc(above)
        ),
        Onset::AtOrBelow(c) => format!("a ring at every scanned coverage, down to {}", pc(c)),
        Onset::Absent => "no ring at the highest scanned coverage".to_owned(),
        Onset::Unresolved(c) => format!(
            "not placed: the scan is unresolved at {} (more runs needed there)",
            pc(c)
        ),
    };
    let _ = writeln!(md, "\nOnset along the coverage scan: {onset}.");
    Ok(md)
}
