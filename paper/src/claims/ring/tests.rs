//! The ring criterion, the onset, and the analysis on synthetic runs.

use super::*;

#[test]
fn the_criterion_needs_both_starts_to_meet_away_from_the_cm() {
    let half = [4.2, 4.4, 4.3, 4.35];
    let rim = [4.25, 4.45, 4.3, 4.2];
    let Ring::At(m, h) = Ring::of(&half, &rim) else {
        panic!("{:?}", Ring::of(&half, &rim));
    };
    assert!((m - 4.309).abs() < 0.01 && h > 0.0 && h < 0.2, "{m} ± {h}");
    // Ends 1.5 cm apart with a scatter of 0.1: apart.
    assert_eq!(Ring::of(&half, &[5.8, 5.9, 5.7, 5.85]), Ring::Apart);
    // Met at the CM.
    assert_eq!(Ring::of(&[0.5, 0.7, 0.6], &[0.6, 0.8, 0.5]), Ring::Centre);
    // Too few runs, or a scatter too wide to place a ring.
    assert_eq!(Ring::of(&[4.3], &rim), Ring::Unresolved);
    assert_eq!(
        Ring::of(&[2.0, 6.0, 3.0], &[5.5, 2.5, 4.0]),
        Ring::Unresolved
    );
}

#[test]
fn the_onset_is_where_the_ring_run_from_the_top_ends() {
    let at = Ring::At(4.3, 0.2);
    assert_eq!(
        onset(&[
            (0.4, Ring::Apart),
            (0.5, Ring::Apart),
            (0.55, at),
            (0.6, at)
        ]),
        Onset::Between {
            below: 0.5,
            above: 0.55
        }
    );
    assert_eq!(onset(&[(0.4, at), (0.5, at)]), Onset::AtOrBelow(0.4));
    assert_eq!(onset(&[(0.4, at), (0.5, Ring::Centre)]), Onset::Absent);
    assert_eq!(
        onset(&[(0.4, Ring::Apart), (0.5, Ring::Unresolved), (0.6, at)]),
        Onset::Unresolved(0.5)
    );
    assert_eq!(onset(&[]), Onset::Absent);
}

/// Synthetic runs: from both starts towards 4.3 cm at coverage >= 0.55
/// (and at every p), else towards the CM at 0.05 cm/s from R/2 and
/// staying at the rim.
fn synthetic(sizes: &Sizes) -> Vec<JobResult> {
    jobs(sizes, 1)
        .into_iter()
        .map(|job| {
            let JobKey::Ring(k) = job.key else {
                panic!("not a ring job: {}", job.label());
            };
            let period = job.scenario().unwrap().period();
            let r0 = k.start.r0();
            let ring = k.coverage >= 0.55 || k.p != SCAN_P;
            let wobble = 0.05 * (k.run as f64 - 1.5);
            let rows = (0..=160)
                .map(|i| {
                    let t = 0.1 * f64::from(i) * period;
                    let r = if ring {
                        4.3 + (r0 - 4.3) * (-t / 3.0).exp()
                    } else if k.start == Start::Half {
                        (r0 - 0.3 * t).max(0.5)
                    } else {
                        r0
                    };
                    vec![t, r + wobble]
                })
                .collect();
            JobResult::synthetic(job, vec!["t".into(), "dist_0".into()], rows)
        })
        .collect()
}

#[test]
fn analysis_places_the_ring_and_writes_its_files() {
    let sizes = Sizes {
        quick: false,
        runs: Some(4),
        periods: Some(16.0),
    };
    let a = analyse(&synthetic(&sizes), &sizes).unwrap();
    assert_eq!(a.by_p.len(), 2);
    assert_eq!(a.by_coverage.len(), 7);
    assert_eq!(
        a.onset,
        Onset::Between {
            below: 0.5,
            above: 0.55
        }
    );
    for pt in a.by_p.iter().chain(&a.by_coverage[3..]) {
        let Ring::At(m, _) = pt.ring else {
            panic!("p {} coverage {}: {:?}", pt.p, pt.coverage, pt.ring);
        };
        assert!((m - 4.3).abs() < 0.05, "{m}");
        assert!(pt.gap.0.abs() < 0.05, "{:?}", pt.gap);
    }
    for pt in &a.by_coverage[..3] {
        assert_eq!(pt.ring, Ring::Apart, "coverage {}", pt.coverage);
        let half = pt.half.as_ref().unwrap();
        assert_eq!(half.runs, 4);
        assert_eq!(half.direction(), large::Direction::Inward);
    }
    let dir = std::env::temp_dir().join(format!("swirl-ring-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    render::render(&a, &sizes, &dir).unwrap();
    for f in ["ring.csv", "ring.units.json", "repro-ring-coverage.svg"] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn quick_jobs_are_few_and_short() {
    let sizes = Sizes {
        quick: true,
        runs: None,
        periods: None,
    };
    let jobs = jobs(&sizes, 1);
    assert_eq!(jobs.len(), 3 * 2 * 2);
    assert!(jobs.iter().all(|j| j.periods == 1.5));
}
