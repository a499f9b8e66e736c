//! `swirl sweep --fields-every`: every run's profiles and their
//! aggregate per grid point in `fields/` (recomputed here from the runs'
//! own rows: the mean and the t interval), intervals inside the
//! quantities' ranges, no interval for one seed, shards merged to the
//! same bytes, and bad values refused before anything is written.

mod common;

use common::{scratch, swirl_in};
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

const SMALL: [&str; 8] = [
    "sweep",
    "--preset",
    "fig45",
    "--periods",
    "0.2",
    "--fields-every",
    "0.05",
    "-q",
];

fn ok(dir: &Path, args: &[&str]) {
    let (code, err) = swirl_in(Some(dir), args);
    assert_eq!(code, 0, "swirl {args:?}: {err}");
}

/// Header and rows of a CSV without quoted fields.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect());
    (lines.next().unwrap(), lines.collect())
}

fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.insert(p.strip_prefix(dir).unwrap().into(), fs::read(&p).unwrap());
            }
        }
    }
    out
}

#[test]
fn profiles_averaged_over_the_seeds_with_t_intervals_in_range() {
    let dir = scratch("sweep-fields", "mean");
    let args = [
        &SMALL[..],
        &["--grid", "N=40", "--seeds", "2", "--out", "s"],
    ]
    .concat();
    ok(&dir, &args);
    let f = dir.join("s/fields");
    for name in ["radial_plate", "radial_cm"] {
        for file in [format!("{name}.csv"), format!("runs_{name}.csv")] {
            let units: serde_json::Value = serde_json::from_str(
                &fs::read_to_string(f.join(file.replace(".csv", ".units.json"))).unwrap(),
            )
            .unwrap();
            let named: Vec<&str> = units["columns"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c["name"].as_str().unwrap())
                .collect();
            assert_eq!(named, csv(&f.join(&file)).0, "{file}");
        }
        assert!(f.join(format!("plots/{name}_phi.svg")).is_file());
        assert!(f.join(format!("plots/{name}_T.svg")).is_file());
        let (head, rows) = csv(&f.join(format!("{name}.csv")));
        let at = |c: &str| head.iter().position(|h| h == c).unwrap();
        let (_, runs) = csv(&f.join(format!("runs_{name}.csv")));
        // runs_*.csv: run, N, seed, samples, r, phi, n, v_r, v_theta, T;
        // rows of run 0, then of run 1.
        assert_eq!(runs.len(), 2 * rows.len());
        let t2 = 12.706_204_736_174_7; // t_{0.975, 1}
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row[at("runs")], "2");
            let (a, b) = (&runs[k], &runs[rows.len() + k]);
            assert_eq!((a[0].as_str(), b[0].as_str()), ("0", "1"));
            // 0.05 periods are 3535 steps; the window starts at step 7071
            // (0.1 periods are 7070.5 steps): samples at 10605 and 14140.
            assert_eq!((a[3].as_str(), b[3].as_str()), ("2", "2"));
            assert_eq!(row[at("r")], a[4]);
            for (j, q) in ["phi", "n", "v_r", "v_theta", "T"].iter().enumerate() {
                let (x, y) = (a[5 + j].parse::<f64>(), b[5 + j].parse::<f64>());
                let cell = |c: &str| row[at(&format!("{q}_{c}"))].parse::<f64>();
                let (Ok(x), Ok(y)) = (x, y) else {
                    continue;
                };
                let mean = cell("mean").unwrap();
                assert!((mean - (x + y) / 2.0).abs() <= 1e-12 * mean.abs().max(1e-12));
                // Two values: s = |x - y| / sqrt 2, half-width t s / sqrt 2.
                let h = t2 * (x - y).abs() / 2.0;
                let (lo, hi) = (cell("lo").unwrap(), cell("hi").unwrap());
                let (min, max) = match *q {
                    "phi" => (0.0, 1.0),
                    "n" | "T" => (0.0, f64::INFINITY),
                    _ => (f64::NEG_INFINITY, f64::INFINITY),
                };
                let tol = 1e-9 * (h + mean.abs());
                assert!(
                    (lo - (mean - h).clamp(min, max)).abs() <= tol,
                    "{q} {row:?}"
                );
                assert!(
                    (hi - (mean + h).clamp(min, max)).abs() <= tol,
                    "{q} {row:?}"
                );
                assert!(min <= lo && hi <= max, "{q} {row:?}");
            }
        }
    }
    // Run 0 is `swirl run` of its point and seed: the same profile.
    let (head, runs) = csv(&f.join("runs_radial_plate.csv"));
    let seed = head.iter().position(|h| h == "seed").unwrap();
    let seed_of = |run: &str| runs.iter().find(|r| r[0] == run).unwrap()[seed].clone();
    let own_run = |seed: &str, out: &str| {
        ok(
            &dir,
            &[
                &["run"][..],
                &SMALL[1..],
                &["--set", "N=40", "--seed", seed, "--out", out],
            ]
            .concat(),
        )
    };
    own_run(&seed_of("0"), "run");
    for name in ["radial_plate", "radial_cm"] {
        let (_, own) = csv(&dir.join(format!("run/fields/{name}.csv")));
        let (_, runs) = csv(&f.join(format!("runs_{name}.csv")));
        let value = |t: &str| t.parse::<f64>().unwrap_or(f64::NAN);
        for (mine, theirs) in own.iter().zip(&runs) {
            for (x, y) in mine.iter().zip(&theirs[4..]) {
                let (x, y) = (value(x), value(y));
                assert!(
                    x == y || (x.is_nan() && y.is_nan()),
                    "{name}: {mine:?} {theirs:?}"
                );
            }
        }
        assert_eq!(own.len() * 2, runs.len());
    }
    // The map of point 0: cell by cell the mean of its two runs' own maps
    // (`swirl run` of each seed), `T` over the runs with mass only.
    own_run(&seed_of("1"), "run1");
    let (head, means) = csv(&f.join("maps/point_0.csv"));
    let units: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(f.join("maps/point_0.units.json")).unwrap())
            .unwrap();
    let named: Vec<&str> = units["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(named, head);
    let at = |c: &str| head.iter().position(|h| h == c).unwrap();
    let (own, a) = csv(&dir.join("run/fields/map.csv"));
    let (_, b) = csv(&dir.join("run1/fields/map.csv"));
    let of = |c: &str| own.iter().position(|h| h == c).unwrap();
    let value = |t: &str| t.parse::<f64>().unwrap_or(f64::NAN);
    assert_eq!((means.len(), a.len()), (b.len(), b.len()));
    let mut with_mass = 0;
    for ((m, x), y) in means.iter().zip(&a).zip(&b) {
        assert_eq!((&m[at("x")], &m[at("y")]), (&x[of("x")], &x[of("y")]));
        assert_eq!((m[at("N")].as_str(), m[at("runs")].as_str()), ("40", "2"));
        let phi = value(&m[at("phi_mean")]);
        let want = (value(&x[of("phi")]) + value(&y[of("phi")])) / 2.0;
        assert!((phi - want).abs() <= 1e-15, "{m:?} {x:?} {y:?}");
        assert!((0.0..=1.0).contains(&phi), "{m:?}");
        let ts: Vec<f64> = [value(&x[of("T")]), value(&y[of("T")])]
            .into_iter()
            .filter(|t| !t.is_nan())
            .collect();
        assert_eq!(m[at("with_mass")], ts.len().to_string(), "{m:?}");
        let t = value(&m[at("T_mean")]);
        if ts.is_empty() {
            assert!(m[at("T_mean")].is_empty(), "{m:?}");
        } else {
            let want = ts.iter().sum::<f64>() / ts.len() as f64;
            assert!((t - want).abs() <= 1e-12 * want.abs().max(1e-30), "{m:?}");
            with_mass += 1;
        }
    }
    assert!(with_mass > 0);
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("s/summary.json")).unwrap()).unwrap();
    assert_eq!(summary["fields"]["maps"][0], "fields/maps/point_0.csv");
    assert_eq!(summary["fields"]["files"][0], "fields/radial_plate.csv");
    let again = fs::read_to_string(dir.join("s/sweep.toml")).unwrap();
    assert!(
        again.ends_with("seeds = 2\nfields_every = 0.05\n"),
        "{again}"
    );
    // One seed: means, no interval (empty cells).
    ok(
        &dir,
        &[&SMALL[..], &["--grid", "N=40", "--out", "one"]].concat(),
    );
    let (head, rows) = csv(&dir.join("one/fields/radial_plate.csv"));
    let lo = head.iter().position(|h| h == "phi_lo").unwrap();
    assert!(
        rows.iter()
            .all(|r| r[lo].is_empty() && r[lo + 1].is_empty())
    );
    assert!(rows.iter().all(|r| !r[lo - 1].is_empty()));
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn shards_merge_to_the_same_fields_and_bad_values_are_refused() {
    let dir = scratch("sweep-fields", "shards");
    let grid = ["--grid", "N=30,40", "--seeds", "2"];
    ok(&dir, &[&SMALL[..], &grid, &["--out", "whole"]].concat());
    for k in ["1/3", "2/3", "3/3"] {
        ok(
            &dir,
            &[&SMALL[..], &grid, &["--shard", k, "--out", "shards"]].concat(),
        );
    }
    ok(&dir, &["merge", "shards", "--out", "merged"]);
    let (a, b) = (tree(&dir.join("whole")), tree(&dir.join("merged")));
    assert!(a.keys().any(|k| k.starts_with("fields")));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (k, v) in &a {
        assert!(b[k] == *v, "{} differs", k.display());
    }
    // Run again from its own sweep.toml: the same fields.
    ok(&dir, &["sweep", "whole/sweep.toml", "--out", "again", "-q"]);
    assert_eq!(tree(&dir.join("again")), a);
    for (extra, message) in [
        (&["--fields-every", "0"][..], "--fields-every"),
        (
            &["--fields-every", "1"],
            "takes none in the averaging window",
        ),
        (
            &["--fields-every", "0.05", "--fields-width", "0"],
            "must be a positive length",
        ),
    ] {
        let args = [
            &["sweep", "--preset", "fig45", "--periods", "0.2", "-q"][..],
            &grid,
            extra,
            &["--out", "bad"],
        ]
        .concat();
        let (code, err) = swirl_in(Some(&dir), &args);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(message), "{extra:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(!dir.join("bad").exists());
    }
    let _ = fs::remove_dir_all(&dir);
}
