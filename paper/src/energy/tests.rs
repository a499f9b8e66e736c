use super::*;

const QUICK: Sizes = Sizes {
    quick: true,
    runs: None,
    periods: None,
};

/// A synthetic run of `job`: the CM locked `theta` behind the drive at
/// radius `r_cm`, taking `P = M A w³ r_cm sin theta` from the drive and
/// dissipating it in the shares `split` (bead dashpot, wall dashpot, wall
/// friction, bottom friction), with `E_CM` `ring` times `½ M w² r_cm²`.
fn synthetic(job: &Job, r_cm: f64, theta: f64, split: [f64; 4], ring: f64) -> JobResult {
    let s = job.scenario().unwrap();
    let (m, a, w) = (
        s.n_beads as f64 * s.bead_mass,
        s.amplitude,
        s.frequency.omega(),
    );
    let p = m * a * w.powi(3) * r_cm * theta.to_radians().sin();
    let e_cm = ring * 0.5 * m * w * w * r_cm * r_cm;
    let mut columns: Vec<String> = ["t", "theta_deg", "e_cm", "r_cm"]
        .map(str::to_owned)
        .to_vec();
    columns.extend(LEDGER_COLUMNS.map(str::to_owned));
    let rows = (0..=40)
        .map(|i| {
            let t = 0.05 * f64::from(i);
            let mut r = vec![t, theta, e_cm, r_cm, p * t, 0.0];
            r.extend(split.map(|f| -f * p * t));
            r.extend([3.0, 0.5]);
            r
        })
        .collect();
    JobResult::synthetic(job.clone(), columns, rows)
}

fn sweep(theta: f64, ring: f64) -> Vec<JobResult> {
    jobs(&QUICK, 1)
        .iter()
        .map(|j| synthetic(j, 0.8, theta, [0.25, 0.1, 0.6, 0.05], ring))
        .collect()
}

/// A run's powers are its works' slopes over the second half.
#[test]
fn run_powers_are_the_ledger_slopes_over_the_second_half() {
    let job = &jobs(&QUICK, 1)[0];
    let r = run_power(&synthetic(job, 0.8, 80.0, [0.25, 0.1, 0.6, 0.05], 1.0)).unwrap();
    let s = job.scenario().unwrap();
    let m = s.n_beads as f64 * s.bead_mass;
    let want = m * s.amplitude * 7.54f64.powi(3) * 0.8 * 80f64.to_radians().sin();
    assert!((r.drive / want - 1.0).abs() < 1e-9, "{r:?} {want}");
    assert!((r.dissipation() / r.drive - 1.0).abs() < 1e-12);
    assert!((r.dissipated[2] / r.drive - 0.6).abs() < 1e-12);
    assert_eq!(r.storage, 0.0);
    assert!((r.theta - 80.0).abs() < 1e-9 && (r.resultant - 1.0).abs() < 1e-12);
}

/// A cluster whose CM circles at the drive's w: the balance gives E_CM
/// back exactly, the wall friction dominates everywhere, P grows as N and
/// as A (r_cm fixed), and E_CM is below the paper's formula as far as
/// r_cm is below R - rho.
#[test]
fn a_locked_circling_cluster_is_explained_by_its_power_balance() {
    let a = analyse(&sweep(80.0, 1.0)).unwrap();
    assert_eq!(a.points.len(), 9);
    assert!(
        matches!(a.verdict, Verdict::Explained { lo, hi } if (lo - 1.0).abs() < 1e-9 && (hi - 1.0).abs() < 1e-9),
        "{:?}",
        a.verdict
    );
    assert_eq!(a.dominant, (2, 9));
    assert!(a.worst_imbalance < 1e-12);
    for (_, e) in &a.n_exponent {
        let (x, _) = e.unwrap();
        assert!((x - 1.0).abs() < 1e-9, "{x}");
    }
    assert_eq!(a.a_exponent.len(), 3);
    assert!(a.a_exponent.iter().all(|(_, y)| (y - 1.0).abs() < 1e-9));
    for p in &a.points {
        let lever = 4.5 - fig45::rho(p.n as f64, 0.3);
        assert!((p.e_cm.0 / p.e_paper - (0.8 / lever).powi(2)).abs() < 1e-9);
        assert!((p.d_over_paper.0 - 0.8 / lever).abs() < 1e-9);
        assert!((p.dominant_share - 0.6).abs() < 1e-12);
    }
}

/// A CM with 30 % more energy than its circle gives: the balance misses
/// it, and the verdict says so with the ratio at its size.
#[test]
fn a_cm_off_its_circle_is_not_explained() {
    let a = analyse(&sweep(80.0, 1.3)).unwrap();
    match a.verdict {
        Verdict::NotExplained { lo, hi } => {
            assert!((lo - 1.0 / 1.3).abs() < 1e-9 && (hi - lo).abs() < 1e-9);
        }
        v => panic!("{v:?}"),
    }
    // Within the allowance it still counts as explained.
    let a = analyse(&sweep(80.0, 1.05)).unwrap();
    assert!(
        matches!(a.verdict, Verdict::Explained { .. }),
        "{:?}",
        a.verdict
    );
}

/// Unlocked runs (theta spread over the circle) are no test of the
/// balance.
#[test]
fn without_a_locked_point_nothing_is_claimed() {
    let mut results = sweep(80.0, 1.0);
    for r in &mut results {
        for (i, row) in r.rows.iter_mut().enumerate() {
            row[1] = 90.0 * i as f64;
        }
    }
    assert_eq!(analyse(&results).unwrap().verdict, Verdict::NoLockedPoint);
}

/// The section writes its table and charts from its analysis.
#[test]
fn the_report_writes_its_files() {
    let dir = tempfile::tempdir().unwrap();
    let results = sweep(80.0, 1.0);
    let a = analyse(&results).unwrap();
    assert!(
        matches!(a.verdict, Verdict::Explained { .. }),
        "{:?}",
        a.verdict
    );
    assert_eq!(DISSIPATION[a.dominant.0], "w_wall_friction");
    render::render(&a, &QUICK, &results, dir.path()).unwrap();
    for f in ["energy.csv", "energy.units.json", "repro-energy-power.svg"] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
}
