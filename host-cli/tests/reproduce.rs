//! `swirl reproduce`: the fits recover known parameters from synthetic
//! data, the XYZ dump reads back, shard + merge equals the unsharded run,
//! and a quick end-to-end run of Figs. 7/8 writes its outputs.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::AtomicBool;
use swirl_host::run::dump::{parse, write_state};
use swirl_host::run::{Hooks, Plan, RunError, Sample, Schedule, Simulation, build, drive};
use swirl_host::scenario::{ScalarKind, Scenario};
use swirl_paper::fit::{Roulette, inverse_sqrt, line, trochoid};

/// Deterministic noise in [-1, 1] (SplitMix64).
fn noise(i: u64) -> f64 {
    let mut z = i
        .wrapping_add(0x9E37_79B9_7F4A_7C15)
        .wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

#[test]
fn line_recovers_slope_and_intercept_within_its_interval() {
    let xs: Vec<f64> = (0..200).map(|i| f64::from(i) * 0.1).collect();
    let ys: Vec<f64> = xs
        .iter()
        .enumerate()
        .map(|(i, x)| 3.0 - 0.7 * x + 0.05 * noise(i as u64))
        .collect();
    let f = line(&xs, &ys, None).unwrap();
    assert!(
        (f.slope + 0.7).abs() < 4.0 * f.se_slope && f.se_slope < 1e-3,
        "{f:?}"
    );
    assert!((f.intercept - 3.0).abs() < 4.0 * f.se_intercept, "{f:?}");
    // Exact data: exact fit.
    let exact: Vec<f64> = xs.iter().map(|x| 1.0 + 2.0 * x).collect();
    let e = line(&xs, &exact, None).unwrap();
    assert!((e.slope - 2.0).abs() < 1e-12 && e.r2 > 1.0 - 1e-12);
}

#[test]
fn inverse_sqrt_recovers_r0_and_negative_beta() {
    // docs/physics.md §3: inward r(t) = r0 / sqrt(1 - beta t) with beta < 0.
    let (r0, beta) = (12.0, -0.08);
    let ts: Vec<f64> = (0..120).map(|i| f64::from(i) * 0.25).collect();
    let rs: Vec<f64> = ts
        .iter()
        .enumerate()
        .map(|(i, t)| r0 / (1.0 - beta * t).sqrt() + 0.02 * noise(i as u64))
        .collect();
    let f = inverse_sqrt(&ts, &rs, None).unwrap();
    assert!(
        (f.beta - beta).abs() < 4.0 * f.se_beta && f.se_beta < 2e-3,
        "{f:?}"
    );
    assert!((f.r0 - r0).abs() < 4.0 * f.se_r0, "{f:?}");
    assert!(f.inverse_square.slope > 0.0, "1/r^2 grows for beta < 0");
    // With stated errors the reduced chi^2 is about 1 (uniform noise: sigma = 0.02/sqrt 3).
    let sigma = vec![0.02 / 3f64.sqrt(); ts.len()];
    let w = inverse_sqrt(&ts, &rs, Some(&sigma)).unwrap();
    let red = w.chi2 / w.dof;
    assert!((0.7..1.3).contains(&red), "chi2/dof {red}");
}

/// docs/physics.md §5 epitrochoid or hypotrochoid, sampled.
fn roulette(epi: bool, r0: f64, r: f64, h: f64) -> (Vec<f64>, Vec<[f64; 2]>) {
    let ts: Vec<f64> = (0..600).map(|i| f64::from(i) * 0.05).collect();
    let z = ts
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let e = 1e-3 * noise(i as u64);
            if epi {
                let k = (r0 + r) / r;
                [
                    (r0 + r) * t.cos() - h * (k * t).cos() + e,
                    (r0 + r) * t.sin() - h * (k * t).sin() - e,
                ]
            } else {
                let k = (r0 - r) / r;
                [
                    (r0 - r) * t.cos() + h * (k * t).cos() + e,
                    (r0 - r) * t.sin() - h * (k * t).sin() + e,
                ]
            }
        })
        .collect();
    (ts, z)
}

#[test]
fn trochoid_fit_recovers_both_angular_velocities_and_names_the_curve() {
    // Epitrochoid: z = (R0 + r) e^{it} - h e^{i (R0+r)/r t}: w1 = 1, w2 = 4 (same sign).
    let (ts, z) = roulette(true, 3.0, 1.0, 0.5);
    let f = trochoid(&ts, &z, 1.05, 6.0).unwrap();
    assert!(
        (f.w1 - 1.0).abs() < 1e-3 && (f.w2 - 4.0).abs() < 1e-3,
        "{f:?}"
    );
    assert_eq!(f.kind, Roulette::Epitrochoid);
    assert!((f.radius1() - 4.0).abs() < 1e-3 && (f.radius2() - 0.5).abs() < 1e-3);
    // Hypotrochoid: (R0 - r) e^{it} + h e^{-i (R0-r)/r t}: w1 = 1, w2 = -2.5.
    let (ts, z) = roulette(false, 3.5, 1.0, 0.8);
    let f = trochoid(&ts, &z, 0.95, 6.0).unwrap();
    assert!(
        (f.w1 - 1.0).abs() < 1e-3 && (f.w2 + 2.5).abs() < 1e-3,
        "{f:?}"
    );
    assert_eq!(f.kind, Roulette::Hypotrochoid);
    assert!((f.radius1() - 2.5).abs() < 1e-3 && (f.radius2() - 0.8).abs() < 1e-3);
    assert!(f.relative_rms < 1e-3);
}

/// The driver's frames into a buffer.
struct Frames(Vec<u8>);

impl Hooks for Frames {
    fn sample(&mut self, _: &dyn Simulation, _: Sample) -> Result<(), RunError> {
        Ok(())
    }
    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), RunError> {
        write_state(&mut self.0, sim).map_err(|source| RunError::Write {
            path: "buffer".into(),
            source,
        })
    }
}

#[test]
fn xyz_dump_reads_back_every_frame() {
    let s = Scenario::from_toml_str(
        "N = 30\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\n[[intruder]]\nD = 0.6\nM = 1.0\nr0 = 2.0\n",
    )
    .unwrap();
    let mut sim = build(&s, 3, ScalarKind::F64).unwrap();
    let plan = Plan {
        total_steps: 1250,
        sample_interval: 1e9,
    };
    let schedule = Schedule {
        dump_every: Some(500),
        ..Schedule::default()
    };
    let mut frames = Frames(Vec::new());
    drive(
        sim.as_mut(),
        &plan,
        schedule,
        &AtomicBool::new(false),
        &mut frames,
    )
    .unwrap();
    let buf = frames.0;
    let frames = parse(std::str::from_utf8(&buf).unwrap()).unwrap();
    assert_eq!(frames.len(), 3, "steps 0, 500, 1000");
    let last = frames.last().unwrap();
    let dt = sim.resolved().dt;
    assert!((last.time - 1000.0 * dt).abs() < 1e-12 * last.time.max(1.0));
    assert_eq!(last.beads.len(), 31);
    assert_eq!(last.beads[0].0, 'I');
    assert!(last.beads[1..].iter().all(|b| b.0 == 'B'));
    assert!((last.beads[0].3 - 0.6).abs() < 1e-12 && (last.beads[5].3 - 0.3).abs() < 1e-12);
    // Frame 0 is the placed state, exactly (round-trip formatting).
    let mut fresh = build(&s, 3, ScalarKind::F64).unwrap();
    fresh.run_steps(0).unwrap();
    for (i, b) in frames[0].beads.iter().enumerate() {
        let st = fresh.bead(i).unwrap();
        assert_eq!(
            [b.1, b.2, b.4, b.5],
            [
                st.position[0],
                st.position[1],
                st.velocity[0],
                st.velocity[1]
            ]
        );
    }
    assert!(parse("2\nno properties\n").is_err());
}

fn swirl(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args(args)
        .output()
        .unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("swirl-repro-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn csvs(dir: &Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn quick_fig7_end_to_end_and_shards_merge_to_the_same_outputs() {
    let tiny = ["--quick", "--runs", "2", "--periods", "0.5", "-q"];
    let whole = tmp("whole");
    let o = swirl(
        &[
            &["reproduce", "fig7", "--out", whole.to_str().unwrap()],
            &tiny[..],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report = std::fs::read_to_string(whole.join("report.md")).unwrap();
    assert!(
        report.contains("quick mode") && report.contains("Figs. 7 and 8"),
        "{report}"
    );
    for f in [
        "fig7_outward.csv",
        "fig7_inward.csv",
        "fig7_fits.csv",
        "repro-fig7-outward.svg",
        "section.md",
    ] {
        assert!(whole.join("fig7").join(f).is_file(), "{f}");
    }
    let rows = std::fs::read_to_string(whole.join("fig7/fig7_outward.csv")).unwrap();
    assert_eq!(rows.lines().next().unwrap(), "t,mean_d,sem_d,run_0,run_1");
    let shards = tmp("shards");
    for k in ["1/2", "2/2"] {
        let o = swirl(
            &[
                &[
                    "reproduce",
                    "fig7",
                    "--shard",
                    k,
                    "--out",
                    shards.to_str().unwrap(),
                ],
                &tiny[..],
            ]
            .concat(),
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let merged = tmp("merged");
    let o = swirl(&[
        "merge",
        shards.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(csvs(&whole.join("fig7")), csvs(&merged.join("fig7")));
    assert_eq!(
        std::fs::read_to_string(whole.join("fig7/section.md")).unwrap(),
        std::fs::read_to_string(merged.join("fig7/section.md")).unwrap()
    );
    // Bad sets of shards are bad input, one line naming the file at fault
    // (and for a missing one the flag that reruns it); nothing is written.
    let partial = tmp("partial");
    let merge_err = |dirs: &[&Path]| {
        let mut args = vec!["merge"];
        args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
        args.extend(["--out", partial.to_str().unwrap()]);
        let o = swirl(&args);
        assert_eq!(o.status.code(), Some(2));
        assert!(!partial.exists());
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(err.lines().count(), 1, "{err}");
        err
    };
    // A shard of another reproduction (another base seed).
    let foreign = tmp("foreign");
    let o = swirl(
        &[
            &["reproduce", "fig7", "--seed", "5", "--shard", "2/2"][..],
            &["--out", foreign.to_str().unwrap()],
            &tiny[..],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = merge_err(&[&shards, &foreign]);
    let want = format!(
        "swirl: {} is from a different reproduction than {} (figures, sizes or seed differ)",
        foreign.join("shard-2-of-2.json").display(),
        shards.join("shard-1-of-2.json").display()
    );
    assert_eq!(err.trim_end(), want);
    // A sweep's shard among them.
    std::fs::write(
        foreign.join("shard-1-of-9.json"),
        r#"{"format":"swirl-sweep-shard/1"}"#,
    )
    .unwrap();
    let err = merge_err(&[&shards, &foreign]);
    assert!(
        err.contains("shard-1-of-9.json is a `swirl-sweep-shard/1` file, not a reproduction shard"),
        "{err}"
    );
    // A missing shard.
    std::fs::remove_file(shards.join("shard-2-of-2.json")).unwrap();
    let err = merge_err(&[&shards]);
    assert_eq!(
        err.trim_end(),
        "swirl: 2 of 4 jobs missing: shard-2-of-2.json not found (rerun with --shard 2/2)"
    );
    let o = swirl(&["reproduce", "fig9"]);
    assert_eq!(o.status.code(), Some(2));
    for d in [whole, shards, merged, foreign] {
        let _ = std::fs::remove_dir_all(d);
    }
}
