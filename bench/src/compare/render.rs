//! The markdown of a comparison: the text above the tables, the speed
//! tables on both clocks and every run.

use super::Plan;
use super::measured::{Clock, Measured, Side, ratios, sides};
use crate::harness::Bench;
use crate::table::{Table, sig};
use crate::worker::Precision;

/// The speed table on `clock`: steps per second and ns per bead-step of
/// every side, the fastest LAMMPS deck, then the ratio columns.
pub fn speed_table(plan: &Plan<'_>, measured: &[Measured], clock: Clock) -> String {
    let sides = sides(plan);
    let ratios = ratios(plan);
    let decks = plan.lmp.is_some() && !plan.drives.is_empty();
    let mut header = vec!["case".to_string(), "N".to_string()];
    header.extend(sides.iter().map(|&s| format!("{} steps/s", s.label())));
    header.extend(sides.iter().map(|&s| format!("{} ns/bead-step", s.short())));
    if decks {
        header.push("LAMMPS fastest deck".into());
    }
    header.extend(ratios.iter().map(|r| r.header.clone()));
    let mut t = Table::new(header);
    for m in measured {
        let mut row = vec![m.case.name.clone(), m.case.beads.to_string()];
        row.extend(
            sides
                .iter()
                .map(|&s| sig(m.steps_per_second(s, clock, plan.steps))),
        );
        row.extend(
            sides
                .iter()
                .map(|&s| sig(m.ns_per_bead_step(s, clock, plan.steps))),
        );
        if decks {
            row.push(m.fastest().map_or("none passed".into(), |d| d.fix().into()));
        }
        row.extend(
            ratios
                .iter()
                .map(|r| format!("{:.*}×", r.digits, m.ratio(r, clock, plan.steps))),
        );
        t.row(row);
    }
    t.render()
}

fn runs_table(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut t = Table::new([
        "case",
        "side",
        "CPU ns/bead-step, each run",
        "wall ns/bead-step, each run",
    ]);
    for m in measured {
        let per = |s: f64| 1e9 * s / (plan.steps as f64 * m.case.beads as f64);
        let list = |v: Vec<f64>| {
            v.into_iter()
                .map(|s| sig(per(s)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        for side in sides(plan) {
            t.row([
                m.case.name.clone(),
                side.label(),
                list(m.seconds(side, Clock::Cpu)),
                list(m.seconds(side, Clock::Wall)),
            ]);
        }
    }
    t.render()
}

/// What the swirl scalars, decks and ratio columns are, for the text
/// above the tables.
fn legend(plan: &Plan<'_>) -> String {
    let mut out = String::new();
    if plan.scalars.contains(&Precision::Fixed) {
        out.push_str(&format!(
            " `fixed` is the kernel's default fixed-point scalar `Fixed` (`{}`: 48 fraction \
             bits, saturating arithmetic).",
            Precision::Fixed.name()
        ));
    }
    if plan.scalars.iter().any(|p| p.pair_list()) {
        out.push_str(
            " `-pairs`: the same scalar in a `PairListWorld` (a neighbour list with a skin, \
             room for 4 pairs per bead), which steps to the same bits as the plain world.",
        );
    }
    if plan.lmp.is_some() && !plan.drives.is_empty() {
        out.push_str(
            " LAMMPS runs the identical model once per drive deck (`fix addforce` with \
             equal-style variables, `fix gravity` along a variable unit vector: the same \
             force); the ratios against LAMMPS use, per case, the deck of the lower median \
             CPU cost among those that pass the trajectory check below.",
        );
    }
    if !ratios(plan).is_empty() {
        out.push_str(
            " Ratios `a / b` are steps per second of `a` over those of `b` (> 1: `a` is \
             faster); `fixed cost / f32 cost` is fixed's ns per bead-step over f32's \
             (2.00× = fixed takes twice as long).",
        );
    }
    out
}

/// The whole markdown section of the comparison.
pub fn render(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let with_lammps = plan.lmp.is_some();
    let mut names: Vec<String> = plan
        .scalars
        .iter()
        .map(|&p| Side::Swirl(p).label())
        .collect();
    if with_lammps {
        names.extend(
            plan.drives
                .iter()
                .map(|&d| format!("LAMMPS `fix {}`", d.fix())),
        );
    }
    let mut out = format!(
        "### swirl vs LAMMPS, one core\n\n\
         Median of {} interleaved runs ({}), {} timed steps after {} \
         untimed warm-up steps, every run in its own process{}. \
         Same beads (seed {}), `k`, damping, `dt` and drive on both sides. \
         Time on the CPU (swirl: the thread's `schedstat` run time; LAMMPS: its loop time \
         times its `% CPU use`), so that other processes sharing the core do not count.{}\n\n",
        plan.runs,
        names.join(", "),
        plan.steps,
        bench.warmup,
        match bench.pinning {
            crate::pin::Pinning::Taskset => " pinned to core 0 (`taskset -c 0`)",
            crate::pin::Pinning::None => ", **not pinned** (`taskset` not available)",
        },
        bench.seed,
        legend(plan),
    );
    out.push_str(&speed_table(plan, measured, Clock::Cpu));
    if !with_lammps {
        out.push_str(
            "\nLAMMPS column left out: `lmp` is not on PATH. \
             Install it with `apt-get install lammps` (Debian/Ubuntu) and re-run.\n",
        );
    }
    out.push_str("\nThe same runs on the wall clock:\n\n");
    out.push_str(&speed_table(plan, measured, Clock::Wall));
    out.push_str("\nAll runs:\n\n");
    out.push_str(&runs_table(plan, measured));
    out.push_str(&super::render_check::render_check(bench, plan, measured));
    if with_lammps {
        out.push_str(&super::render_check::render_breakdown(plan, measured));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::render_check::{check_header, late_row};
    use super::super::{data, measured::Agreement};
    use super::*;
    use crate::cases::Case;
    use crate::check::Deviation;
    use crate::lammps::{self, Drive};
    use crate::sample::Sample;
    use std::path::{Path, PathBuf};

    /// A timed run of `cpu_seconds` on the CPU (wall time twice that).
    fn sample(cpu_seconds: f64) -> Sample {
        Sample {
            seconds: 2.0 * cpu_seconds,
            cpu_seconds,
            steps: 1000,
            worlds: 1,
            beads: 100,
            kinetic_energy: 1.0,
            r_cm: 0.5,
            contacts_per_bead: 2.0,
        }
    }

    fn outcome(cpu_seconds: f64) -> lammps::Outcome {
        lammps::Outcome {
            seconds: 2.0 * cpu_seconds,
            cpu_seconds,
            kinetic_energy: 1.0,
            r_cm: 0.5,
            sections: Vec::new(),
            neighbor_builds: 0,
        }
    }

    fn plan<'a>(scalars: &'a [Precision], lmp: Option<&'a Path>, drives: &'a [Drive]) -> Plan<'a> {
        Plan {
            cases: &[],
            scalars,
            runs: 3,
            steps: 1000,
            check_steps: 10,
            lmp,
            skin: 0.03,
            drives,
        }
    }

    fn dev(max: f64) -> Deviation {
        Deviation {
            max,
            rms: max / 2.0,
        }
    }

    /// f32 takes 1 s per 1000 steps of 100 beads (10000 ns/bead-step), f64
    /// 2 s, fixed 3 s (the median of 2.5, 3, 10); LAMMPS addforce 5 s and
    /// gravity 4 s, both on the same trajectory.
    fn measured() -> Measured {
        let early = Agreement {
            swirl: Vec::new(),
            lammps: vec![(Drive::Addforce, dev(1e-9)), (Drive::Gravity, dev(2e-9))],
        };
        Measured {
            case: Case {
                beads: 100,
                ..Case::fig7()
            },
            swirl: vec![
                (Precision::F32, vec![sample(1.0)]),
                (Precision::F64, vec![sample(2.0)]),
                (
                    Precision::Fixed,
                    vec![sample(10.0), sample(2.5), sample(3.0)],
                ),
            ],
            lammps: vec![
                (Drive::Addforce, vec![outcome(5.0)]),
                (Drive::Gravity, vec![outcome(4.0)]),
            ],
            late: early.clone(),
            early,
        }
    }

    /// The cells of the table's only data row.
    fn cells(table: &str) -> (Vec<String>, Vec<String>) {
        let split = |line: &str| -> Vec<String> {
            line.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        };
        let lines: Vec<&str> = table.lines().collect();
        (split(lines[0]), split(lines[2]))
    }

    #[test]
    fn speed_table_reports_both_decks_and_ratios_against_the_fastest() {
        let lmp = Path::new("lmp");
        let p = plan(&Precision::ALL, Some(lmp), &Drive::ALL);
        let (header, row) = cells(&speed_table(&p, &[measured()], Clock::Cpu));
        let expected_header = [
            "case",
            "N",
            "swirl f32 steps/s",
            "swirl f64 steps/s",
            "swirl fixed steps/s",
            "LAMMPS addforce steps/s",
            "LAMMPS gravity steps/s",
            "f32 ns/bead-step",
            "f64 ns/bead-step",
            "fixed ns/bead-step",
            "addforce ns/bead-step",
            "gravity ns/bead-step",
            "LAMMPS fastest deck",
            "f32 / LAMMPS",
            "f64 / LAMMPS",
            "f32 / f64",
            "fixed cost / f32 cost",
        ];
        assert_eq!(header, expected_header);
        let expected_row = [
            "fig7", "100", "1000", "500.0", "333.3", "200.0", "250.0", "10000", "20000", "30000",
            "50000", "40000", "gravity", "4.0×", "2.0×", "2.00×", "3.00×",
        ];
        assert_eq!(row, expected_row);
        let (_, wall) = cells(&speed_table(&p, &[measured()], Clock::Wall));
        assert_eq!(wall.get(2).map(String::as_str), Some("500.0"));
    }

    #[test]
    fn a_deck_off_the_trajectory_is_never_the_headline() {
        let lmp = Path::new("lmp");
        let p = plan(&Precision::ALL, Some(lmp), &Drive::ALL);
        let mut m = measured();
        m.early.lammps[1].1 = dev(1e-3);
        assert_eq!(m.fastest(), Some(Drive::Addforce));
        let (_, row) = cells(&speed_table(&p, &[m], Clock::Cpu));
        assert_eq!(row.get(12).map(String::as_str), Some("addforce"));
        assert_eq!(row.get(13).map(String::as_str), Some("5.0×"));
        let mut m = measured();
        m.early.lammps = Vec::new();
        assert_eq!(m.fastest(), None);
    }

    #[test]
    fn speed_table_without_fixed_or_lammps_keeps_the_old_columns() {
        let scalars = [Precision::F32, Precision::F64];
        let p = plan(&scalars, None, &Drive::ALL);
        let (header, row) = cells(&speed_table(&p, &[measured()], Clock::Cpu));
        assert_eq!(
            header,
            [
                "case",
                "N",
                "swirl f32 steps/s",
                "swirl f64 steps/s",
                "f32 ns/bead-step",
                "f64 ns/bead-step",
                "f32 / f64"
            ]
        );
        assert_eq!(row.last().map(String::as_str), Some("2.00×"));
    }

    #[test]
    fn data_files_hold_every_side_and_ratio() {
        let lmp = Path::new("lmp");
        let p = plan(&Precision::ALL, Some(lmp), &Drive::ALL);
        let speed = data::speed_csv(&p, &[measured()]);
        let lines: Vec<&str> = speed.lines().collect();
        assert_eq!(lines.len(), 6, "{speed}");
        assert_eq!(
            lines.get(5).copied(),
            Some("fig7,100,LAMMPS gravity,1000,1,40000.0000,80000.0000,2.0e-9")
        );
        let ratios = data::ratios_csv(&p, &[measured()]);
        assert!(
            ratios.contains("fig7,100,f32 / LAMMPS,gravity,4.0000,4.0000\n"),
            "{ratios}"
        );
        assert!(ratios.contains("fig7,100,f32 / LAMMPS addforce,addforce,5.0000,5.0000\n"));
        assert!(ratios.contains("fig7,100,fixed cost / f32 cost,,3.0000,3.0000\n"));
    }

    #[test]
    fn check_table_lists_every_scalar_and_deck_against_f64() {
        let p = plan(&Precision::ALL, None, &Drive::ALL);
        let header = check_header(&p);
        assert_eq!(
            header.get(2).map(String::as_str),
            Some("f32 vs f64: max Δr (d)")
        );
        assert_eq!(
            header.get(3).map(String::as_str),
            Some("fixed vs f64: max Δr (d)")
        );
        assert!(header.contains(&"KE f32 / f64 / fixed (erg)".to_string()));
        let lmp = Path::new("lmp");
        let with = plan(&Precision::ALL, Some(lmp), &Drive::ALL);
        assert!(check_header(&with).contains(&"LAMMPS gravity vs f64: rms Δr (d)".to_string()));
        let mut m = measured();
        m.late.swirl = vec![(Precision::F32, dev(0.25)), (Precision::Fixed, dev(1e-9))];
        let bench = Bench {
            exe: PathBuf::new(),
            pinning: crate::pin::Pinning::None,
            dir: PathBuf::new(),
            seed: 1,
            warmup: 500,
        };
        let row = late_row(&bench, &with, &m).unwrap_or_default();
        assert_eq!(row.get(1).map(String::as_str), Some("1500 (timed run)"));
        assert_eq!(row.get(2).map(String::as_str), Some("2.5e-1"));
        assert_eq!(row.get(3).map(String::as_str), Some("1.0e-9"));
        assert_eq!(row.get(4).map(String::as_str), Some("1.0e-9"));
        assert_eq!(
            row.get(8).map(String::as_str),
            Some("1.00000e0 / 1.00000e0 / 1.00000e0 / 1.00000e0 / 1.00000e0")
        );
    }
}
