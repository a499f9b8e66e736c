//! The bottom-friction claim's files (`bottom.csv`, three charts) and its
//! markdown section, from its [`Analysis`].

use super::{Analysis, Bracket, SWIRL_N, changed, level};
use crate::PaperError;
use crate::Sizes;
use crate::fig45::LOCKED;
use crate::report::{LEVEL, col, count, interval, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};
use swirl_host::stats::welch;

/// Writes `bottom.csv` and the charts into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (mus, measured) = (&a.mus, &a.measured);
    let base = measured.first().cloned().unwrap_or_default();
    let mut rows = Vec::new();
    let mut cells = Vec::new();
    for (mu, m) in mus.iter().zip(measured) {
        let mut row = vec![*mu];
        let mut cell = vec![format!("{mu}")];
        for ((_, _, b), (_, _, x)) in base.quantities().iter().zip(m.quantities()) {
            let (mean, h) = interval(x);
            let d = welch(x, b, LEVEL);
            row.extend([x.len() as f64, mean, h, d.diff, d.half_width]);
            cell.push(pm(mean, h));
            cell.push(if *mu == 0.0 {
                "-".to_owned()
            } else {
                pm(d.diff, d.half_width)
            });
        }
        row.push(m.resultant);
        cell.push(format!("{:.2}", m.resultant));
        cell.push(if *mu == 0.0 {
            "-".to_owned()
        } else if changed(&base, m) {
            "**yes**".to_owned()
        } else {
            "no".to_owned()
        });
        rows.push(row);
        cells.push(cell);
    }
    let mut header = vec![col("mu_b", "1/s", "bottom drag coefficient")];
    for (name, unit, _) in base.quantities() {
        let unit = if unit == "°" { "deg" } else { unit };
        header.push(col(
            format!("{name}_runs"),
            "1",
            format!("runs measuring {name}"),
        ));
        header.push(col(name, unit, format!("mean {name}")));
        header.push(col(
            format!("{name}_ci"),
            unit,
            format!("95 % interval half-width of {name}"),
        ));
        header.push(col(
            format!("{name}_diff"),
            unit,
            format!("{name} minus its value at mu_b = 0 (Welch)"),
        ));
        header.push(col(
            format!("{name}_diff_ci"),
            unit,
            format!("95 % interval half-width of {name}_diff (Welch; the changed verdict uses the Bonferroni level)"),
        ));
    }
    header.push(col(
        "theta_resultant",
        "1",
        "resultant length of e^(i theta), 1 = phase-locked",
    ));
    write_csv(dir, "bottom.csv", &header, &rows)?;

    let titles = [
        "Intruder drift against bottom drag",
        "Cluster spin against bottom drag",
        "Phase lag against bottom drag",
    ];
    let stems = [
        "repro-bottom-drift",
        "repro-bottom-ws",
        "repro-bottom-theta",
    ];
    let labels = ["d|r_i - r_cm|/dt (cm/s)", "w_s (1/s)", "theta (degrees)"];
    for (k, ((title, stem), label)) in titles.iter().zip(stems).zip(labels).enumerate() {
        let mut c = Chart::new(title, "mu_b (1/s)", label);
        let pts: Vec<(f64, f64, f64)> = mus
            .iter()
            .zip(measured)
            .map(|(mu, m)| {
                let (mean, h) = interval(m.quantities()[k].2);
                (*mu, mean, h)
            })
            .collect();
        let (name, colour) = if k == 0 {
            ("Fig. 1 steel intruder (p = 0.12), 95 % CI", colour::RED)
        } else {
            ("fig45 cluster, N = 100, A = 1.5 cm, 95 % CI", colour::BLUE)
        };
        c.add(
            Series::new(
                name,
                pts.iter().map(|p| (p.0, p.1)).collect(),
                colour,
                Style::Markers(4),
            )
            .with_errors(pts.iter().map(|p| p.2).collect()),
        );
        c.save(dir, stem)?;
    }

    let runs = a.runs;
    let mut md = String::from("## Bottom friction\n\n");
    let _ = writeln!(
        md,
        "The paper: \"the friction with the plate bottom is not essential in the sense that for any value of this friction from 0 to a certain value, the general behavior of the beads are qualitatively the same as what we observed in experiments\" (it then neglects it). The model term: a drag -mu_b m v on every bead, v relative to the plate (scenario key `mu_b`, 1/s; the drive is w = 7.54 1/s). Two measurements per mu_b: the swirl of preset `fig45` with N = {SWIRL_N}, A = 1.5 cm (w_s and theta, means over the second half of {} periods), and the drift of Fig. 1's steel intruder (p = 0.12) in the Fig. 6 set-up ({} periods, slope of |r_i - r_cm| after the first period); {} each. Δ = value − value at mu_b = 0, Welch's 95 % interval; \"changed\" uses the Bonferroni level {:.4} over the three quantities. {}.\n",
        sizes.periods(2.0, 12.0),
        sizes.periods(1.5, 12.0),
        count(runs, "run"),
        level(),
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![the steel intruder's drift against mu_b with 95 % intervals](bottom/repro-bottom-drift.png) ![the cluster spin w_s against mu_b with 95 % intervals](bottom/repro-bottom-ws.png) ![the phase lag theta against mu_b with 95 % intervals](bottom/repro-bottom-theta.png)\n"
    );
    md += &table(
        &[
            "mu_b (1/s)",
            "drift (cm/s)",
            "Δ drift",
            "w_s (1/s)",
            "Δ w_s",
            "theta (°)",
            "Δ theta",
            "theta resultant",
            "changed",
        ],
        &cells,
    );
    let lost: Vec<String> = a.unlocked.iter().map(|mu| format!("{mu}")).collect();
    let _ = writeln!(
        md,
        "\nWhere \"a certain value\" is: {}. Phase lock (resultant ≥ {LOCKED}): {}. The paper gives no number for it.",
        match a.bracket {
            Bracket::Undecided => {
                "undecided (fewer than 2 runs per value: no intervals)".to_owned()
            }
            Bracket::Between {
                below: 0.0,
                above: hi,
            } => format!(
                "**between 0 and {hi} 1/s**: at {hi} 1/s, the smallest swept mu_b above 0, at least one quantity changes beyond its interval"
            ),
            Bracket::Between {
                below: ok,
                above: hi,
            } => format!(
                "**between {ok} and {hi} 1/s**: no quantity changes beyond its interval for mu_b ≤ {ok} 1/s, and at {hi} 1/s at least one does"
            ),
            Bracket::Above(ok) => format!(
                "**above {ok} 1/s**: no quantity changes beyond its interval anywhere in the sweep"
            ),
        },
        if lost.is_empty() {
            "kept at every swept mu_b".to_owned()
        } else {
            format!("lost at mu_b = {} 1/s", lost.join(", "))
        },
    );
    Ok(md)
}
