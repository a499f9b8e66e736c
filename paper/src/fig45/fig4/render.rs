//! Fig. 4's files (`fig4.csv`, `fig4_nc.csv`, `fig4_summary.csv`, three
//! charts) and its markdown, from its [`Analysis`].

use super::{Analysis, Trend};
use crate::PaperError;
use crate::Sizes;
use crate::columns::{self, with_ci};
use crate::fig45::{AMPLITUDES, LOCKED, Point, STILL};
use crate::report::{col, pm, significant, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, PALETTE, Series, Style, colour};

/// `"A = 1 cm: 20; A = 1.5 cm: none in the sweep; ..."`.
fn per_amplitude(ncs: &[Option<usize>]) -> String {
    AMPLITUDES
        .iter()
        .zip(ncs)
        .map(|(a, n)| {
            format!(
                "A = {a} cm: {}",
                n.map_or("none in the sweep".to_owned(), |n| n.to_string())
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// Whether N_c falls (or stays) with A, in words.
fn trend(ncs: &[Option<usize>]) -> &'static str {
    match Trend::of(ncs) {
        Trend::TooFew => "not enough amplitudes reach it to tell",
        Trend::NotGrowing => {
            "N_c does not grow with A (consistent with the paper, at the sweep's resolution)"
        }
        Trend::NotFalling => {
            "N_c does not fall monotonically with A (disagrees, at the sweep's resolution)"
        }
    }
}

/// Writes `fig4.csv`, `fig4_nc.csv`, `fig4_summary.csv` and the charts
/// into `dir`; returns the section.
pub fn render(an: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (d, r, w, nmax) = (an.d, an.r, an.w, an.nmax);
    let pts: Vec<&Point> = an.rows.iter().map(|x| &x.point).collect();
    let rows: Vec<Vec<f64>> = an
        .rows
        .iter()
        .map(|x| {
            let p = &x.point;
            vec![
                p.a,
                p.n as f64,
                p.runs as f64,
                p.v_r.0,
                p.v_r.1,
                p.v_r_abs.0,
                p.v_r_abs.1,
                p.v_rel.0,
                p.v_rel.1,
                p.v_cm_r.0,
                p.v_cm_r.1,
                p.e_cm.0,
                p.e_cm.1,
                x.e_disk,
                p.resultant,
                p.r_cm.0,
                x.r_minus_rho,
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig4.csv",
        &[
            vec![columns::amplitude(), columns::beads(), columns::runs()],
            with_ci("v_r", "cm/s", "mean radial velocity of the beads").into(),
            with_ci("v_r_abs", "cm/s", "mean |radial velocity| of the beads").into(),
            with_ci(
                "v_rel_abs",
                "cm/s",
                "mean |bead velocity relative to the centre of mass|",
            )
            .into(),
            columns::cm_radial().into(),
            columns::cm_energy().into(),
            vec![columns::disk_energy(), columns::resultant()],
            vec![
                col(
                    "r_cm",
                    "cm",
                    "mean distance of the centre of mass from the plate centre",
                ),
                col(
                    "R_minus_rho",
                    "cm",
                    "plate radius minus the close-packed cluster radius",
                ),
            ],
        ]
        .concat(),
        &rows,
    )?;
    super::data::write(an, dir)?;
    let mut e = Chart::new("Fig. 4: E_CM against N", "N", "E_CM (erg)");
    let mut v = Chart::new(
        "Fig. 4: radial velocities relative to the CM and of the CM",
        "N",
        "velocity (cm/s)",
    );
    let mut c = Chart::new(
        "Fig. 4: radial velocities about the plate centre",
        "N",
        "velocity (cm/s)",
    );
    for (k, a) in AMPLITUDES.iter().enumerate() {
        let mine: Vec<&Point> = pts.iter().copied().filter(|p| p.a == *a).collect();
        let at = |f: &dyn Fn(&Point) -> f64| mine.iter().map(|p| (p.n as f64, f(p))).collect();
        let ci = |f: &dyn Fn(&Point) -> f64| mine.iter().map(|p| f(p)).collect();
        e.add(
            Series::new(
                &format!("A = {a} cm"),
                at(&|p| p.e_cm.0),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.e_cm.1))
            .positive(),
        );
        v.add(
            Series::new(
                &format!("<|v_r'|>, A = {a} cm"),
                at(&|p| p.v_rel.0),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.v_rel.1))
            .positive(),
        );
        v.add(Series::new(
            &format!("CM radial RMS, A = {a} cm"),
            at(&|p| p.v_cm_r.0),
            PALETTE[k],
            Style::Line(2),
        ));
        v.add(Series::new(
            &format!("{} A w, A = {a} cm", STILL[0]),
            vec![(0.0, STILL[0] * a * w), (nmax, STILL[0] * a * w)],
            PALETTE[k],
            Style::Dashed,
        ));
        c.add(
            Series::new(
                &format!("<|v_r|>, A = {a} cm"),
                at(&|p| p.v_r_abs.0),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.v_r_abs.1))
            .positive(),
        );
        c.add(
            Series::new(
                &format!("<v_r> (signed), A = {a} cm"),
                at(&|p| p.v_r.0),
                PALETTE[k],
                Style::Markers(2),
            )
            .alpha(0.5),
        );
    }
    e.add(Series::new(
        "½ N m (R - rho)² w²",
        an.disk_curve.clone(),
        colour::BLACK,
        Style::Dashed,
    ));
    e.save(dir, "repro-fig4-ecm")?;
    v.save(dir, "repro-fig4-vrel")?;
    c.save(dir, "repro-fig4-vr")?;

    let mut md = String::from("## Fig. 4: collective motion above N_c\n\n");
    let runs = an.runs;
    let _ = writeln!(
        md,
        "Set-up: preset `fig45` (R = {r} cm, d = {d} cm, w = {w} 1/s) with N and A swept, {runs} run{} per point, {} periods each, means over the second half. {}. At most about 170 beads of radius 0.3 cm fit in R = 4.5 cm, so the sweep stops at N = {nmax}.\n",
        if runs == 1 { "" } else { "s" },
        an.periods,
        sizes.describe(),
    );
    let _ = writeln!(
        md,
        "Radial velocities. `<v_r>` as the paper writes it (mean over beads of the signed radial velocity about the plate centre) averages to ~0 in any steady state, collective or not, so it cannot mark N_c. The paper's argument (\"the whole group of beads is constantly hit by the border but its CM gains no radial velocity\"; the cluster acts as one disk with restitution 0) needs velocities that vanish for a rigid cluster: `<|v_r'|>`, the mean over beads and time of the radial speed relative to the CM, `|(r - r_cm) . (v - v_cm)| / |r - r_cm|`, and the RMS of the CM's own radial velocity about the plate centre. `<|v_r|>` is the radial speed about the plate centre.\n"
    );
    let _ = writeln!(
        md,
        "![E_CM against N, three amplitudes, with the compact-disk curve](fig4/repro-fig4-ecm.png) ![radial speed of the beads relative to the CM and the CM radial velocity against N](fig4/repro-fig4-vrel.png) ![radial velocities about the plate centre against N](fig4/repro-fig4-vr.png)\n"
    );
    let mut cells = Vec::new();
    for x in &an.rows {
        let (p, ed) = (&x.point, x.e_disk);
        cells.push(vec![
            format!("{}", p.a),
            p.n.to_string(),
            significant(p.v_r.0, 2),
            pm(p.v_r_abs.0, p.v_r_abs.1),
            pm(p.v_rel.0, p.v_rel.1),
            pm(p.v_cm_r.0, p.v_cm_r.1),
            pm(p.e_cm.0, p.e_cm.1),
            significant(ed, 4),
            format!("{:.2}", p.e_cm.0 / ed),
            format!("{:.2}", p.e_cm.0 / x.e_ring),
            format!("{:.2}", p.resultant),
            format!("{:.2}", p.r_cm.0),
            format!("{:.2}", x.r_minus_rho),
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "N",
            "<v_r> (cm/s)",
            "<|v_r|> (cm/s)",
            "<|v_r'|> rel. CM (cm/s)",
            "CM radial RMS (cm/s)",
            "E_CM (erg)",
            "½Nm(R-rho)²w² (erg)",
            "ratio",
            "E_CM / ½Nm r_cm² w²",
            "theta resultant",
            "r_cm (cm)",
            "R - rho (cm)",
        ],
        &cells,
    );
    let (locked, bead_still, rel_min) = (&an.locked, &an.bead_still, an.rel_min);
    let _ = writeln!(
        md,
        "\nN_c, two criteria (the smallest swept N from which on the criterion holds at every larger swept N):\n"
    );
    for (fraction, nc) in STILL.iter().zip(&an.cm_still) {
        let _ = writeln!(
            md,
            "- The paper's, the CM's radial velocity to zero (\"its CM gains no radial velocity\"): its RMS below {fraction} A w (a threshold we choose: it falls steadily with N and is nowhere exactly zero). {}. {}.",
            per_amplitude(nc),
            trend(nc)
        );
    }
    let _ = writeln!(
        md,
        "- The beads' radial speed relative to the CM, `<|v_r'|>`, never goes to zero: it is at least {rel_min:.2} A w everywhere in the sweep, so it never falls below {} A w ({}): the cluster is never rigid.",
        STILL[0],
        per_amplitude(bead_still)
    );
    let _ = writeln!(
        md,
        "- Phase lock: the resultant length of the mean of e^(i theta) ≥ {LOCKED} (theta steady). {}. {}.",
        per_amplitude(locked),
        trend(locked)
    );
    let ((lo, hi), (rlo, rhi), (llo, lhi)) = (an.disk_ratio, an.ring_ratio, an.locked_ring_ratio);
    let (inside, above, below) = (an.inside, an.above, an.below);
    let _ = writeln!(
        md,
        "\nE_CM against the paper's ½ N m (R - rho)² w²: **disagrees**. The ratio is {lo:.2} to {hi:.2} over the whole sweep ({below} of {} points below the formula beyond their interval, {above} above), at every N, collective or not. The formula assumes a compact disk of radius rho pressed to the rim, its CM at R - rho; the simulated cluster is not one: r_cm is below R - rho at {inside} of {} points. With the measured r_cm in place of R - rho, E_CM is {rlo:.2} to {rhi:.2} times ½ N m r_cm² w² over the sweep and {llo:.2} to {lhi:.2} times it at the phase-locked points (column `E_CM / ½Nm r_cm² w²`): above N_c the CM circles at the drive's w on a circle of radius r_cm < R - rho.",
        pts.len(),
        pts.len()
    );
    Ok(md)
}
