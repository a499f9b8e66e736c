//! The energy section's files (`energy.csv`, two charts) and its markdown,
//! from its [`Analysis`].

use super::{Analysis, DISSIPATION, EXPLAINED, Verdict};
use crate::PaperError;
use crate::Sizes;
use crate::ensemble::JobResult;
use crate::fig45::{AMPLITUDES, LOCKED};
use crate::report::{col, pm, significant, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, PALETTE, Series, Style, colour};

/// Channel names for people.
const NAMES: [&str; 4] = [
    "bead-bead dashpot",
    "wall dashpot",
    "wall friction",
    "bottom friction",
];

/// Writes `energy.csv` and the charts into `dir`; returns the section.
pub fn render(
    a: &Analysis,
    sizes: &Sizes,
    results: &[JobResult],
    dir: &Path,
) -> Result<String, PaperError> {
    let mut header = vec![
        col("A", "cm", "drive amplitude"),
        col("N", "1", "background beads"),
        col("runs", "1", "runs in the ensemble"),
        col(
            "p_drive",
            "erg/s",
            "injected power, second half of each run",
        ),
        col("p_drive_ci", "erg/s", "95 % interval half-width of p_drive"),
    ];
    for (name, human) in DISSIPATION.iter().zip(NAMES) {
        let p = name.replacen("w_", "d_", 1);
        header.push(col(
            p.clone(),
            "erg/s",
            format!("power dissipated by the {human}"),
        ));
        header.push(col(
            format!("{p}_ci"),
            "erg/s",
            format!("95 % half-width of {p}"),
        ));
    }
    header.extend([
        col("imbalance", "1", "(p_drive - dissipation) / p_drive"),
        col("theta_resultant", "1", "resultant length of e^(i theta)"),
        col("e_cm", "erg", "kinetic energy of the CM motion"),
        col("e_paper", "erg", "1/2 N m (R - rho)^2 w^2"),
        col(
            "e_balance_over_e_cm",
            "1",
            "D^2 / (2 M A^2 w^4 sin^2 theta) / E_CM",
        ),
        col("d_over_d_paper", "1", "D / (M A w^3 (R - rho) sin theta)"),
    ]);
    let rows: Vec<Vec<f64>> = a
        .points
        .iter()
        .map(|p| {
            let mut r = vec![p.a, p.n as f64, p.runs as f64, p.drive.0, p.drive.1];
            for d in p.dissipated {
                r.extend([d.0, d.1]);
            }
            r.extend([
                p.imbalance.0,
                p.resultant,
                p.e_cm.0,
                p.e_paper,
                p.balance_ratio.0,
                p.d_over_paper.0,
            ]);
            r
        })
        .collect();
    write_csv(dir, "energy.csv", &header, &rows)?;
    summary(a, dir)?;

    let mut power = Chart::new("Injected power against N", "N", "P_drive (erg/s)").log_y();
    let mut ratio = Chart::new(
        "E_CM from the power balance, and the paper's, over the measured E_CM",
        "N",
        "ratio",
    );
    for (k, amp) in AMPLITUDES.iter().enumerate() {
        let mine: Vec<_> = a.points.iter().filter(|p| p.a == *amp).collect();
        let at = |f: &dyn Fn(&super::Point) -> f64| -> Vec<(f64, f64)> {
            mine.iter().map(|p| (p.n as f64, f(p))).collect()
        };
        power.add(Series::new(
            &format!("A = {amp} cm"),
            at(&|p: &super::Point| p.drive.0),
            PALETTE[k],
            Style::Markers(4),
        ));
        ratio.add(
            Series::new(
                &format!("E_balance / E_CM, A = {amp} cm"),
                at(&|p: &super::Point| p.balance_ratio.0),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.balance_ratio.1).collect()),
        );
        ratio.add(Series::new(
            &format!("E_paper / E_CM, A = {amp} cm"),
            at(&|p: &super::Point| p.e_paper / p.e_cm.0),
            PALETTE[k],
            Style::Dashed,
        ));
    }
    let nmax = a.points.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    ratio.add(Series::new(
        "1",
        vec![(0.0, 1.0), (nmax, 1.0)],
        colour::GREY,
        Style::Line(1),
    ));
    power.save(dir, "repro-energy-power")?;
    ratio.save(dir, "repro-energy-ecm")?;

    let runs = a.points.first().map_or(0, |p| p.runs);
    let periods = results.first().map_or(0.0, |r| r.job.periods);
    let mut md = String::from("## Energy: where the drive's power goes (Fig. 4's sweep)\n\n");
    let _ = writeln!(
        md,
        "Set-up: Fig. 4's sweep (preset `fig45`, its N and A) run with the energy ledger (`swirl run --ledger`, docs/physics.md 4b), {runs} run{} per point, {periods} periods each; powers are the ledger's work over the second half divided by its length. {}. The drive's power in the plate frame is `M A w² u · v_cm`; a CM locked `theta` behind the drive on a circle of radius r_cm takes `P = M A w³ r_cm sin theta`, and in steady state P is what the cluster dissipates, D. So `E_CM = ½ M w² r_cm² = D² / (2 M A² w⁴ sin² theta)` (E_balance). The paper's formula puts the CM at R - rho, which needs D_paper = M A w³ (R - rho) sin theta.\n",
        if runs == 1 { "" } else { "s" },
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![Injected power against N for three amplitudes, log scale](energy/repro-energy-power.png) ![E_balance / E_CM and E_paper / E_CM against N](energy/repro-energy-ecm.png)\n"
    );
    let cells: Vec<Vec<String>> = a
        .points
        .iter()
        .map(|p| {
            let total: f64 = p.dissipated.iter().map(|d| d.0).sum();
            let mut c = vec![
                format!("{}", p.a),
                p.n.to_string(),
                pm(p.drive.0, p.drive.1),
            ];
            c.extend(
                p.dissipated
                    .iter()
                    .map(|d| format!("{:.1}", 100.0 * d.0 / total)),
            );
            c.extend([
                format!("{:+.3}", p.imbalance.0),
                format!("{:.2}", p.resultant),
                significant(p.e_cm.0, 3),
                format!("{:.2}", p.e_cm.0 / p.e_paper),
                pm(p.balance_ratio.0, p.balance_ratio.1),
                format!("{:.2}", p.d_over_paper.0),
            ]);
            c
        })
        .collect();
    md += &table(
        &[
            "A (cm)",
            "N",
            "P_drive (erg/s)",
            "bead dashpot %",
            "wall dashpot %",
            "wall friction %",
            "bottom %",
            "(P - D) / P",
            "theta resultant",
            "E_CM (erg)",
            "E_CM / E_paper",
            "E_balance / E_CM",
            "D / D_paper",
        ],
        &cells,
    );
    let (top, at) = a.dominant;
    let _ = writeln!(
        md,
        "\n- **Dominant channel: the {}**, the largest share of the dissipation summed over the sweep, and the largest at {at} of {} points.",
        NAMES[top],
        a.points.len()
    );
    let _ = writeln!(
        md,
        "- **Steady state.** Injected and dissipated power agree to {:.1} % at worst (what is left goes into kinetic and elastic energy, and the ledger's own closing is at rounding).",
        100.0 * a.worst_imbalance
    );
    let ns: Vec<String> = a
        .n_exponent
        .iter()
        .map(|(amp, e)| match e {
            Some((x, se)) => format!("A = {amp} cm: N^{x:.2} ± {:.2}", 2.0 * se),
            None => format!("A = {amp} cm: too few locked points"),
        })
        .collect();
    let (alo, ahi) = a.a_exponent_range();
    let _ = writeln!(
        md,
        "- **Scaling.** Over the phase-locked points (resultant ≥ {LOCKED}) the injected power goes as {}; at fixed N it goes as A^{alo:.2} to A^{ahi:.2} (three amplitudes per N).",
        ns.join("; ")
    );
    let (plo, phi) = a.paper_ratio;
    let verdict = match a.verdict {
        Verdict::NoLockedPoint => {
            "no point is phase-locked, so the balance is not tested".to_owned()
        }
        Verdict::Explained { lo, hi } => format!(
            "**the power balance explains E_CM**: at every phase-locked point E_balance / E_CM is {lo:.2} to {hi:.2}, within {EXPLAINED} of 1 (or its interval)"
        ),
        Verdict::NotExplained { lo, hi } => format!(
            "**the power balance does not explain E_CM**: at the phase-locked points E_balance / E_CM is {lo:.2} to {hi:.2}, beyond {EXPLAINED} of 1 at some"
        ),
    };
    let _ = writeln!(
        md,
        "- **E_CM.** The measured E_CM is {plo:.2} to {phi:.2} of the paper's ½ N m (R - rho)² w². From the ledger, {verdict}. The paper's formula would need the cluster to dissipate D_paper; it dissipates D / D_paper of that (last column), and E_CM / E_paper ≈ (D / D_paper)² where the balance holds: the CM sits where the power it takes from the drive at its lag equals what its contacts and frictions dissipate, not at R - rho."
    );
    Ok(md)
}

/// Writes `energy_summary.csv`: the sweep-wide numbers of the analysis
/// (one row), which `energy.csv`'s points do not hold.
fn summary(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let mut header = vec![
        col("points", "1", "(A, N) points of the sweep"),
        col(
            "dominant_points",
            "1",
            "points where the channel dominating the summed dissipation dominates",
        ),
        col(
            "worst_imbalance",
            "1",
            "largest |p_drive - dissipation| / p_drive over the sweep",
        ),
        col("a_exponent_min", "1", "smallest y of P ~ A^y at fixed N"),
        col("a_exponent_max", "1", "largest y of P ~ A^y at fixed N"),
    ];
    let mut row = vec![
        a.points.len() as f64,
        a.dominant.1 as f64,
        a.worst_imbalance,
    ];
    let (alo, ahi) = a.a_exponent_range();
    row.extend([alo, ahi]);
    for (amp, e) in &a.n_exponent {
        header.push(col(
            format!("n_exponent_A{amp}"),
            "1",
            format!(
                "x of P ~ N^x over the phase-locked points at A = {amp} cm (log-log least squares)"
            ),
        ));
        header.push(col(
            format!("n_exponent_A{amp}_2se"),
            "1",
            format!("2 standard errors of n_exponent_A{amp}"),
        ));
        let (x, se) = e.unwrap_or((f64::NAN, f64::NAN));
        row.extend([x, 2.0 * se]);
    }
    write_csv(dir, "energy_summary.csv", &header, &[row])
}
