//! The paper's claims that no figure shows, each a section of the
//! reproduction with its own job group: [`omega`] (the drive frequency
//! changes the energy, not N_c), [`wall`] (wall friction does not move
//! the intruder) and [`bottom`] (bottom friction up to a certain value
//! changes nothing); [`rim`] measures an intruder's arrival at the rim
//! (time to it, last distance) for the wall claim; [`ring`] places Fig.
//! 6's large intruder's ring against p and coverage.
//!
//! Every verdict compares ensembles through intervals (95 %); where no
//! difference is found the section says how large a difference the runs
//! could have found.

pub mod bottom;
pub mod omega;
pub mod rim;
pub mod ring;
pub mod wall;
mod wall_data;

/// A verdict on one half of a claim, in words for the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The measurement supports the claim beyond its interval.
    Agrees,
    /// The measurement contradicts the claim beyond its interval.
    Disagrees,
    /// The intervals cannot tell.
    Undecided,
}

impl Verdict {
    /// The word used in the reports.
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Disagrees => "disagrees",
            Verdict::Undecided => "undecided",
        }
    }
}

#[cfg(test)]
mod tests {
    //! The analyses on synthetic runs: each writes its files, and its
    //! verdict turns when the data contradict the claim.

    use super::{Verdict, bottom, omega, wall};
    use crate::ensemble::{COLUMNS, Job, JobResult};
    use crate::{JobKey, Sizes};
    use std::path::PathBuf;

    const QUICK: Sizes = Sizes {
        quick: true,
        runs: Some(3),
        periods: None,
    };

    /// A finished job whose table is `row(t)` at 41 samples over 4 s,
    /// columns [`COLUMNS`] then `dist_0`.
    fn fake(job: Job, row: impl Fn(f64) -> [f64; 13]) -> JobResult {
        let mut columns: Vec<String> = COLUMNS.iter().map(|c| (*c).to_owned()).collect();
        columns.push("dist_0".into());
        let rows = (0..=40).map(|i| row(0.1 * f64::from(i)).to_vec()).collect();
        JobResult::synthetic(job, columns, rows)
    }

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("swirl-claims-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// `(w, N, run)` of an omega job.
    fn omega_key(j: &Job) -> (f64, f64, f64) {
        let JobKey::Omega(k) = j.key else {
            panic!("not an omega job: {}", j.label());
        };
        (k.w, k.n as f64, k.run as f64)
    }

    /// Omega runs: locked (theta steady) unless `unlocked(w, N)`, `E_CM =
    /// N w^x` with a per-run scatter of 1 %, the CM at rest radially.
    fn omega_runs(x: f64, unlocked: impl Fn(f64, f64) -> bool) -> Vec<JobResult> {
        omega::jobs(&QUICK, 1)
            .into_iter()
            .map(|j| {
                let (w, n, run) = omega_key(&j);
                let spin = unlocked(w, n);
                let e = n * w.powf(x) * (1.0 + 0.01 * (run - 1.0));
                fake(j, move |t| {
                    let theta = if spin { 137.0 * t * 10.0 } else { 90.0 };
                    [t, 0., 0., 1., theta, 0., e, 0., 1., 1., 0.01 * run, 1., 0.]
                })
            })
            .collect()
    }

    #[test]
    fn omega_writes_its_files_and_its_verdicts_turn() {
        let dir = scratch("omega");
        let good = omega::analyse(&omega_runs(2.0, |_, _| false)).unwrap();
        assert_eq!(good.lock_verdict, Verdict::Agrees);
        assert_eq!(good.energy_verdict, Verdict::Agrees);
        assert_eq!(good.locked_from, Some(20));
        // E_CM = N w^2 exactly (the scatter is a factor per run): x = 2.
        assert_eq!(good.exponents.len(), 2);
        for (_, (x, _, runs)) in &good.exponents {
            assert!((x - 2.0).abs() < 1e-9 && *runs == 6, "{x} {runs}");
        }
        omega::report(&omega_runs(2.0, |_, _| false), &QUICK, &dir).unwrap();
        for f in [
            "omega.csv",
            "omega_nc.csv",
            "omega_energy.csv",
            "repro-omega-energy.svg",
            "repro-omega-lock.svg",
            "repro-omega-cm.svg",
        ] {
            assert!(dir.join(f).is_file(), "{f}");
        }
        // Unlocked at N = 20 for the faster drive only, and the energy
        // falling with w: both halves fail.
        let bad = omega::analyse(&omega_runs(-1.0, |w, n| w > 10.0 && n < 30.0)).unwrap();
        assert_eq!(bad.lock_verdict, Verdict::Disagrees);
        assert_eq!(bad.energy_verdict, Verdict::Disagrees);
        assert_eq!(bad.lock[1].at, Some(60));
        let _ = std::fs::remove_dir_all(dir);
    }

    /// Wall runs: the intruder's distance `3 + v t` with `v` from
    /// `drift(friction off, intruder p)` and a per-run scatter.
    fn wall_runs(drift: impl Fn(bool, f64) -> f64) -> Vec<JobResult> {
        let jobs = wall::jobs(&QUICK, 1);
        let ps: Vec<f64> = wall::intruders(&QUICK).iter().map(|b| b.p()).collect();
        let per = jobs.len() / ps.len();
        jobs.into_iter()
            .enumerate()
            .map(|(i, j)| {
                let off = matches!(&j.key, JobKey::Wall(k) if !k.wall_friction);
                let v = drift(off, ps[i / per]) + 0.01 * (i % 3) as f64;
                fake(j, move |t| {
                    [
                        t,
                        0.,
                        0.,
                        1.,
                        90.,
                        -0.2,
                        1.,
                        0.,
                        1.,
                        1.,
                        0.,
                        1.,
                        3.0 + v * t,
                    ]
                })
            })
            .collect()
    }

    #[test]
    fn wall_writes_its_files_and_its_verdict_turns() {
        let dir = scratch("wall");
        let sign = |p: f64| if p < 1.0 { -0.1 } else { 0.1 };
        let same = wall::analyse(&wall_runs(|_, p| sign(p)), &QUICK).unwrap();
        assert_eq!(same.verdict, Verdict::Agrees);
        assert_eq!(same.measured.len(), 2);
        for m in &same.measured {
            let (on, off) = (&m.drifts[0], &m.drifts[1]);
            assert_eq!((on.len(), off.len()), (3, 3));
            let mean = |x: &[f64]| crate::report::interval(x).0;
            assert!((mean(on) - mean(off)).abs() < 1e-9, "{on:?} {off:?}");
        }
        wall::render(&same, &QUICK, &dir).unwrap();
        for f in [
            "wall.csv",
            "wall_delta.csv",
            "wall_rim.csv",
            "repro-wall.svg",
        ] {
            assert!(dir.join(f).is_file(), "{f}");
        }
        // The same drifts with and without friction: no change, in the file.
        let delta = std::fs::read_to_string(dir.join("wall_delta.csv")).unwrap();
        for row in delta.lines().skip(1) {
            let v: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
            assert!(v[1].abs() < 1e-9 && v[3] == 0.0, "{row}");
        }
        // Without friction the outward intruder stops: a contribution.
        let stops = |off: bool, p: f64| if off && p > 1.0 { 0.0 } else { sign(p) };
        let stopped = wall::analyse(&wall_runs(stops), &QUICK).unwrap();
        assert_eq!(stopped.verdict, Verdict::Disagrees);
        // Thrown out at 1.00-1.02 cm/s without friction: every run reaches
        // R - D - 2 d = 5.85 cm (the D = 1.5 d intruder) at 2.8-2.9 s, 3.3-3.5
        // periods of 0.833 s; the last period (3.2-4 s) averages 3 + 1.01 * 3.6 cm.
        let thrown =
            wall::analyse(&wall_runs(|off, _| if off { 1.0 } else { -0.1 }), &QUICK).unwrap();
        let rim = thrown.measured[0].rim;
        assert_eq!((rim[0].reached, rim[1].reached, rim[1].runs), (0, 3, 3));
        assert!((3.3..3.5).contains(&rim[1].periods_to_rim.0), "{rim:?}");
        assert!((rim[1].last.0 - (3.0 + 1.01 * 3.6)).abs() < 1e-6, "{rim:?}");
        wall::render(&thrown, &QUICK, &dir).unwrap();
        let _ = std::fs::remove_dir_all(dir);
    }

    /// Bottom runs: swirl with `w_s = 0.5`, theta 85° (steady), the
    /// intruder drifting at -0.1 cm/s, each with a per-run scatter; from
    /// `mu_b >= from` on the drift is 0.
    fn bottom_runs(from: f64) -> Vec<JobResult> {
        bottom::jobs(&QUICK, 1)
            .into_iter()
            .enumerate()
            .map(|(i, j)| {
                let JobKey::Bottom(key) = j.key else {
                    panic!("not a bottom job: {}", j.label());
                };
                let mu = key.mu_b;
                let e = 0.01 * (i % 3) as f64;
                let v = if mu >= from { 0.0 } else { -0.1 } + e;
                fake(j, move |t| {
                    [
                        t,
                        0.,
                        0.,
                        1.,
                        85. + e,
                        0.5 + e,
                        1.,
                        0.,
                        1.,
                        1.,
                        0.,
                        1.,
                        3.0 + v * t,
                    ]
                })
            })
            .collect()
    }

    #[test]
    fn bottom_writes_its_files_and_brackets_the_change() {
        let dir = scratch("bottom");
        let same = bottom::analyse(&bottom_runs(f64::MAX), &QUICK).unwrap();
        assert_eq!(same.bracket, bottom::Bracket::Above(3.0));
        assert_eq!(same.runs, 3);
        assert!(same.unlocked.is_empty(), "{:?}", same.unlocked);
        bottom::render::render(&same, &QUICK, &dir).unwrap();
        for f in [
            "bottom.csv",
            "repro-bottom-drift.svg",
            "repro-bottom-ws.svg",
        ] {
            assert!(dir.join(f).is_file(), "{f}");
        }
        let changed = bottom::analyse(&bottom_runs(3.0), &QUICK).unwrap();
        assert_eq!(
            changed.bracket,
            bottom::Bracket::Between {
                below: 0.0,
                above: 3.0
            }
        );
        // The drift at mu_b = 3 is 0 + scatter, at 0 it is -0.1 + scatter.
        let drift = |k: usize| crate::report::interval(&changed.measured[k].drift).0;
        assert!((drift(0) + 0.09).abs() < 0.01 && drift(1).abs() < 0.02);
        let _ = std::fs::remove_dir_all(dir);
    }
}
