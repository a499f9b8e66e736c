//! Fig. 5's files (`fig5.csv` and the tables of [`super::data`], two
//! charts) and its markdown, from its [`Analysis`].

use super::{AT_THRESHOLD_DEG, Agreement, Analysis, Downward, FAR_N, Fits, ThetaCheck};
use crate::columns;
use crate::fig45::Point;
use crate::fig45::crossing::Crossing;
use crate::report::{col, pm, table, write_csv};
use crate::{PaperError, Sizes};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, PALETTE, Series, Style};

/// Writes `fig5.csv`, the other tables and the charts into `dir`;
/// returns the section.
pub fn render(an: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let pts: Vec<&Point> = an.rows.iter().map(|x| &x.point).collect();
    let rows: Vec<Vec<f64>> = an
        .rows
        .iter()
        .map(|x| {
            let p = &x.point;
            vec![
                p.a,
                p.n as f64,
                p.theta.0,
                p.theta.1,
                x.eq4.unwrap_or(f64::NAN),
                p.w_s.0,
                p.w_s.1,
                x.paper.unwrap_or(f64::NAN),
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig5.csv",
        &[
            vec![columns::amplitude(), columns::beads()],
            vec![
                col(
                    "theta_deg",
                    "deg",
                    "mean phase lag of the CM behind the drive",
                ),
                col("theta_ci", "deg", "95 % interval half-width of theta_deg"),
                col(
                    "theta_eq4_deg",
                    "deg",
                    "the paper's Eq. (4); NaN below its threshold",
                ),
            ],
            columns::spin().into(),
            vec![col(
                "w_s_eq3_5_paper",
                "1/s",
                "spin of the paper's Eqs. (3)-(5)",
            )],
        ]
        .concat(),
        &rows,
    )?;
    super::data::write(an, dir)?;
    let mut th = Chart::new("Fig. 5: phase lag theta against N", "N", "theta (deg)");
    let mut ws = Chart::new(
        "Fig. 5: spin w_s against N (model curves cut at the frame)",
        "N",
        "w_s (1/s)",
    )
    .y_limits(an.w_s_limits.0, an.w_s_limits.1);
    for (k, curves) in an.curves.iter().enumerate() {
        let a = &curves.a;
        let mine: Vec<&Point> = pts.iter().copied().filter(|p| p.a == *a).collect();
        th.add(
            Series::new(
                &format!("measured, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.theta.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.theta.1).collect()),
        );
        th.add(Series::new(
            &format!("Eq. (4), A = {a} cm"),
            curves.theta.clone(),
            PALETTE[k],
            Style::Line(2),
        ));
        ws.add(
            Series::new(
                &format!("measured, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.w_s.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.w_s.1).collect()),
        );
        ws.add(Series::new(
            &format!("Eqs. (3)+(5), paper c, A = {a} cm"),
            curves.paper.clone(),
            PALETTE[k],
            Style::Line(2),
        ));
        if let Some(fitted) = &curves.fitted {
            ws.add(Series::new(
                &format!("Eqs. (3)+(5), fitted c, A = {a} cm"),
                fitted.clone(),
                PALETTE[k],
                Style::Dashed,
            ));
        }
    }
    th.save(dir, "repro-fig5-theta")?;
    ws.save(dir, "repro-fig5-ws")?;

    let mut md = String::from("## Fig. 5: phase lag and spin against N\n\n");
    let _ = writeln!(
        md,
        "Same sweep as Fig. 4. {}. Solid curves: Eq. (4) for theta, and Eqs. (3) + (5) for w_s with the paper's c1 = 0.228, c2 = 0.024 and theta from Eq. (4); dashed: Eqs. (3) + (5) with our fitted c1, c2 (theta from Eq. 4).\n",
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![theta against N, measured and Eq. (4), three amplitudes](fig5/repro-fig5-theta.png) ![w_s against N, measured and Eqs. (3)+(5)](fig5/repro-fig5-ws.png)\n"
    );
    let mut cells = Vec::new();
    for x in &an.rows {
        let p = &x.point;
        cells.push(vec![
            format!("{}", p.a),
            p.n.to_string(),
            pm(p.theta.0, p.theta.1),
            x.eq4.map_or("no solution".into(), |t| format!("{t:.1}")),
            pm(p.w_s.0, p.w_s.1),
            x.paper.map_or("-".into(), |w| format!("{w:.3}")),
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "N",
            "theta (deg)",
            "Eq. (4) (deg)",
            "w_s (1/s)",
            "Eqs. (3)+(5), paper c (1/s)",
        ],
        &cells,
    );
    md += &theta_verdict(&an.theta);
    md += &fit_section(&an.fits);
    md += &crossing_section(an);
    Ok(md)
}

/// theta against Eq. (4), over the phase-locked points where it is defined.
fn theta_verdict(t: &ThetaCheck) -> String {
    let mut md = String::from("\n### theta against Eq. (4)\n\n");
    for s in &t.spans {
        let a = s.a;
        let Some(((mlo, mhi), (n0, n1))) = s.measured else {
            let _ = writeln!(md, "- A = {a} cm: no phase-locked point.");
            continue;
        };
        let _ = writeln!(
            md,
            "- A = {a} cm: measured theta {mlo:.0}-{mhi:.0}° over the phase-locked N = {n0}-{n1}; Eq. (4) {}.",
            match s.eq4 {
                None => "has no solution there".to_owned(),
                Some(((elo, ehi), (e0, e1))) =>
                    format!("falls from {ehi:.0}° to {elo:.0}° over N = {e0}-{e1}"),
            }
        );
    }
    let (flat, steep, off, both, worst) = (t.flat, t.steep, t.off, t.both, t.worst);
    let _ = writeln!(
        md,
        "\nVerdict: **{}**. The measured lag changes by at most {flat:.0}° over the whole phase-locked range of an amplitude, while Eq. (4) falls by {steep:.0}° or more over the part of it where it has a solution, from near 180° at its threshold; the two cross once, at large N. {off} of {both} points where both exist differ by more than the measured interval, by up to {worst:.0}°.",
        match t.verdict {
            Agreement::Disagrees => "disagrees",
            Agreement::AgreesAtMost => "agrees at most points",
        }
    );
    md
}

/// The `c1`, `c2` fits.
fn fit_section(fits: &Fits) -> String {
    let at_threshold = fits.at_threshold;
    let mut md = String::from("\n### c1, c2 of Eq. (5)\n\n");
    let _ = writeln!(
        md,
        "Least squares over the w_s of the {} phase-locked points with Eq. (4) defined and below {AT_THRESHOLD_DEG:.0}° (all amplitudes together; standard errors scaled by the residual variance). {at_threshold} phase-locked point{} with Eq. (4) above {AT_THRESHOLD_DEG:.0}° stay out: at its threshold sin(theta) → 0, theta changes without bound with N, and Eqs. (3) + (5) hardly depend on c1, c2 there.\n",
        fits.points,
        if at_threshold == 1 { "" } else { "s" }
    );
    let _ = writeln!(
        md,
        "| fit | c1 | c2 | RMS residual (1/s) |\n|---|---|---|---|\n| paper | 0.228 | 0.024 | - |"
    );
    let far_name = format!("ours, theta from Eq. (4), N >= {FAR_N} only");
    for (name, f) in [
        ("ours, theta from Eq. (4)", &fits.own),
        ("ours, measured theta", &fits.own_measured),
        (far_name.as_str(), &fits.own_far),
    ] {
        match f {
            Some(f) => {
                let _ = writeln!(
                    md,
                    "| {name} | {} | {} | {:.3} |",
                    pm(f.params[0], f.se[0]),
                    pm(f.params[1], f.se[1]),
                    (f.chi2 / (f.dof + 2.0)).sqrt()
                );
            }
            None => {
                let _ = writeln!(md, "| {name} | - | - | too few points |");
            }
        }
    }
    md
}

/// Every sign change of the model and the measured downward one.
fn crossing_section(an: &Analysis) -> String {
    let mut md = String::from("\n### Where w_s changes sign\n\n");
    let _ = writeln!(
        md,
        "The paper gives no N for the sign change. Its introduction says (of its Ref. [18]) that the spin \"decreases with increasing packing density\" and that \"at a certain critical packing density, the angular velocity becomes negative, i.e., the cluster and the plate rotate in opposite directions\": the **downward** crossing. Eqs. (3) + (5) with theta from Eq. (4) also change sign upward just above Eq. (4)'s threshold, where theta comes down from 180° and sin(theta) from 0 (an artefact of the threshold, not the effect), and upward again near rho = R (N ≈ {:.0}), beyond the ~170 beads that fit. Measured: the downward crossing is the zero of a straight line through every run's w_s at the two swept N either side of the last positive-to-negative change of the point means (95 % interval by the delta method); the raw sign changes of the means are listed too.\n",
        an.n_full
    );
    let mut cells = Vec::new();
    for x in &an.crossings {
        let (a, model, measured) = (x.a, &x.model, &x.measured);
        let verdict = match x.verdict {
            Downward::Agrees { diff, half_width } => {
                format!("{diff:+.0} ± {half_width:.0}: agrees")
            }
            Downward::Disagrees { diff, half_width } => {
                format!("{diff:+.0} ± {half_width:.0}: **disagrees**")
            }
            Downward::Undecided => "measured slope not significant: undecided".into(),
            Downward::Nothing => "no downward crossing to compare".into(),
        };
        cells.push(vec![
            format!("{a}"),
            x.threshold.map_or("-".into(), |n| format!("{n:.0}")),
            model
                .iter()
                .map(|c: &Crossing| {
                    format!(
                        "{} at {:.0} (θ = {:.0}°)",
                        c.direction.name(),
                        c.n,
                        c.theta_deg
                    )
                })
                .collect::<Vec<_>>()
                .join("; "),
            measured.as_ref().map_or("none in the sweep".into(), |m| {
                m.raw
                    .iter()
                    .map(|(n, dir)| format!("{} near {n:.0}", dir.name()))
                    .collect::<Vec<_>>()
                    .join("; ")
            }),
            measured.as_ref().map_or("-".into(), |m| {
                format!(
                    "{} (line over N = {})",
                    pm(m.n, m.half_width),
                    m.window
                        .iter()
                        .map(|n| n.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }),
            verdict,
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "Eq. (4) threshold N",
            "model crossings (paper c)",
            "measured sign changes of the means",
            "measured downward crossing N",
            "measured - model (downward)",
        ],
        &cells,
    );
    md
}
