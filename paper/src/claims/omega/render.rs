//! The frequency claim's files (`omega.csv`, `omega_nc.csv`,
//! `omega_energy.csv`, three charts) and its markdown section, from its
//! [`Analysis`].

use super::{A, Analysis, COLOURS, W_PAPER};
use crate::PaperError;
use crate::Sizes;
use crate::claims::Verdict;
use crate::columns;
use crate::fig45::{LOCKED, Point, STILL, rho};
use crate::report::{col, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};

/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (d, m, r) = a.beads;
    let k = a.stiffness;
    let (pts, ws, nmax) = (&a.points, &a.ws, a.nmax);
    let (lock, still, exps) = (&a.lock, &a.still, &a.exponents);
    let locked_from = a.locked_from.unwrap_or(usize::MAX);
    let of_w = |w: f64| -> Vec<Point> { pts.iter().filter(|p| p.w == w).cloned().collect() };
    let e_disk = |n: f64| 0.5 * n * m * (r - rho(n, d)).powi(2);
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|p| {
            vec![
                p.w,
                p.n as f64,
                p.runs as f64,
                p.resultant,
                p.resultant_ci,
                p.v_cm_r.0,
                p.v_cm_r.1,
                p.v_cm_r.0 / (A * p.w),
                p.e_cm.0,
                p.e_cm.1,
                p.e_cm.0 / (p.w * p.w),
                e_disk(p.n as f64) * p.w * p.w,
            ]
        })
        .collect();
    write_csv(
        dir,
        "omega.csv",
        &[
            vec![
                col("w", "1/s", "drive angular frequency"),
                columns::beads(),
                columns::runs(),
            ],
            columns::with_ci(
                "theta_resultant",
                "1",
                "resultant length of e^(i theta), 1 = phase-locked",
            )
            .into(),
            columns::cm_radial().into(),
            vec![col(
                "v_cm_r_rms_over_Aw",
                "1",
                "v_cm_r_rms over the drive speed A w",
            )],
            columns::cm_energy().into(),
            vec![
                col("e_cm_over_w2", "erg s^2", "e_cm over w^2"),
                columns::disk_energy(),
            ],
        ]
        .concat(),
        &rows,
    )?;
    let num = |x: Option<usize>| x.map_or(f64::NAN, |n| n as f64);
    let nc_rows: Vec<Vec<f64>> = ws
        .iter()
        .enumerate()
        .map(|(i, &w)| {
            let mut row = vec![w];
            for c in std::iter::once(&lock[i]).chain(still.iter().map(|s| &s[i])) {
                row.extend([num(c.at), num(c.lo), num(c.hi)]);
            }
            row
        })
        .collect();
    let mut header = vec![col("w", "1/s", "drive angular frequency")];
    for name in std::iter::once("lock".to_owned()).chain(STILL.iter().map(|f| format!("cm{f}"))) {
        let what = if name == "lock" {
            "the phase lock".to_owned()
        } else {
            format!("the centre of mass at rest (threshold {})", &name[2..])
        };
        for (end, which) in [
            ("", "from the means"),
            ("_lo", "lower end of its interval"),
            ("_hi", "upper end of its interval"),
        ] {
            header.push(col(
                format!("nc_{name}{end}"),
                "1",
                format!("critical bead number N_c of {what}, {which} (NaN if none)"),
            ));
        }
    }
    write_csv(dir, "omega_nc.csv", &header, &nc_rows)?;
    let e_rows: Vec<Vec<f64>> = exps
        .iter()
        .map(|(n, (x, h, runs))| vec![*n as f64, *x, *h, *runs as f64])
        .collect();
    write_csv(
        dir,
        "omega_energy.csv",
        &[
            col("N", "1", "number of background beads"),
            col("exponent", "1", "fitted exponent of e_cm against w"),
            col(
                "exponent_ci",
                "1",
                "95 % interval half-width of the exponent",
            ),
            col("runs", "1", "runs per drive frequency"),
        ],
        &e_rows,
    )?;

    // Charts.
    let mut e = Chart::new(
        "E_CM / w² against N, four drive frequencies",
        "N",
        "E_CM / w² (erg s²)",
    );
    let mut lk = Chart::new(
        "Phase lock against N",
        "N",
        "resultant length of e^(i theta) (1)",
    );
    let mut cm = Chart::new(
        "CM radial velocity against N",
        "N",
        "RMS radial velocity of the CM / (A w) (1)",
    );
    for (i, &w) in ws.iter().enumerate() {
        let mine = of_w(w);
        let colour = COLOURS[i % COLOURS.len()];
        let name = format!("w = {w:.2} 1/s");
        let at = |f: &dyn Fn(&Point) -> f64| mine.iter().map(|p| (p.n as f64, f(p))).collect();
        let ci = |f: &dyn Fn(&Point) -> f64| mine.iter().map(f).collect();
        e.add(
            Series::new(
                &name,
                at(&|p| p.e_cm.0 / (w * w)),
                colour,
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.e_cm.1 / (w * w)))
            .positive(),
        );
        lk.add(
            Series::new(&name, at(&|p| p.resultant), colour, Style::Markers(4))
                .with_errors(ci(&|p| p.resultant_ci)),
        );
        cm.add(
            Series::new(
                &name,
                at(&|p| p.v_cm_r.0 / (A * w)),
                colour,
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.v_cm_r.1 / (A * w)))
            .positive(),
        );
    }
    let span = (0.0, nmax.max(1) as f64);
    e.add(Series::new(
        "½ N m (R - rho)²",
        (1..=100)
            .map(|j| {
                let n = span.1 * f64::from(j) / 100.0;
                (n, e_disk(n))
            })
            .collect(),
        colour::BLACK,
        Style::Dashed,
    ));
    lk.add(Series::new(
        &format!("lock threshold {LOCKED}"),
        vec![(span.0, LOCKED), (span.1, LOCKED)],
        colour::BLACK,
        Style::Dashed,
    ));
    for f in STILL {
        cm.add(Series::new(
            &format!("threshold {f}"),
            vec![(span.0, f), (span.1, f)],
            colour::BLACK,
            Style::Dashed,
        ));
    }
    e.save(dir, "repro-omega-energy")?;
    lk.save(dir, "repro-omega-lock")?;
    cm.save(dir, "repro-omega-cm")?;

    // The section.
    let runs = pts.first().map_or(0, |p| p.runs);
    let periods = a.periods;
    let wlist: Vec<String> = ws.iter().map(|w| format!("{w:.2}")).collect();
    let mut md = String::from("## Drive frequency: energy and N_c\n\n");
    let _ = writeln!(
        md,
        "The paper (on Fig. 4): \"Increasing w_p will increase the energy at equilibrium but will not change N_c.\" Set-up: preset `fig45` (R = {r} cm, d = {d} cm, m = {m} g) at A = {A} cm, w = {} 1/s, the stiffness held at k = {k:.4e} g/s² (the preset's at w = {W_PAPER} 1/s: the same beads at every w), N swept; {runs} run{} per point, {periods} periods each, means over the second half. {}.\n",
        wlist.join(", "),
        if runs == 1 { "" } else { "s" },
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![E_CM divided by w squared against N, one series per drive frequency, with the compact-disk curve ½ N m (R - rho)²](omega/repro-omega-energy.png) ![the resultant length of the phase lag against N per drive frequency, with the lock threshold {LOCKED}](omega/repro-omega-lock.png) ![the CM's RMS radial velocity in units of A w against N per drive frequency, with the thresholds {} and {}](omega/repro-omega-cm.png)\n",
        STILL[0], STILL[1]
    );
    let _ = writeln!(
        md,
        "N_c per w: from the ensemble means, and in brackets the interval from the ends of the points' 95 % intervals (the smallest N from which on the criterion holds for the optimistic and for the pessimistic end; \"> {nmax}\": beyond the sweep).\n"
    );
    let mut cells = Vec::new();
    for (i, w) in ws.iter().enumerate() {
        let mut row = vec![format!("{w:.2}"), lock[i].describe(nmax)];
        row.extend(still.iter().map(|s| s[i].describe(nmax)));
        cells.push(row);
    }
    let mut head = vec![
        "w (1/s)".to_owned(),
        format!("phase lock (resultant ≥ {LOCKED})"),
    ];
    head.extend(STILL.iter().map(|f| format!("CM radial RMS < {f} A w")));
    let head: Vec<&str> = head.iter().map(String::as_str).collect();
    md += &table(&head, &cells);
    let nc_line = |name: &str, v: Verdict| -> String {
        let what = match v {
            Verdict::Agrees => {
                "the intervals of every w share an N: no change of N_c with w detected"
            }
            Verdict::Disagrees => "the intervals of two w are disjoint: N_c changes with w",
            Verdict::Undecided => "no w reaches it in the sweep",
        };
        format!("- {name}: **{}** ({what}).\n", v.word())
    };
    let _ = writeln!(md, "\n\"Will not change N_c\":\n");
    md += &nc_line("phase lock", a.lock_verdict);
    for (f, v) in STILL.iter().zip(&a.still_verdicts) {
        md += &nc_line(&format!("CM radial RMS < {f} A w"), *v);
    }
    let _ = writeln!(
        md,
        "\n\"Will increase the energy at equilibrium\": E_CM ∝ w^x at every N phase-locked at every w (N ≥ {}), x from a straight line through (ln w, ln E_CM) of every run with its 95 % interval (the compact disk's ½ N m (R - rho)² w² has x = 2).\n",
        if locked_from == usize::MAX {
            "none".to_owned()
        } else {
            locked_from.to_string()
        }
    );
    let ecells: Vec<Vec<String>> = exps
        .iter()
        .map(|(n, (x, h, runs))| vec![n.to_string(), runs.to_string(), pm(*x, *h)])
        .collect();
    md += &table(&["N", "runs", "exponent x"], &ecells);
    let just: Vec<(f64, f64, usize)> = exps.iter().map(|e| e.1).collect();
    let two = just
        .iter()
        .filter(|(x, h, _)| (x - 2.0).abs() <= *h)
        .count();
    let (lo, hi) = just
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), e| (l.min(e.0), h.max(e.0)));
    let v = a.energy_verdict;
    let _ = writeln!(
        md,
        "\nVerdict: **{}**{}. {two} of {} exponents are consistent with 2.",
        v.word(),
        if just.is_empty() {
            String::from(" (no N is phase-locked at every w)")
        } else {
            format!(" (x = {lo:.2} to {hi:.2})")
        },
        just.len()
    );
    Ok(md)
}
