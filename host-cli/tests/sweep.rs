//! `swirl sweep`: tables, aggregates and plots of a small grid; a run of
//! the sweep equals `swirl run` of the same point and seed; sharded and
//! merged equals unsharded byte for byte; a missing shard is named and
//! rerunning it completes the sweep; bad input is one line and exit 2;
//! `swirl run` of a file with a `[sweep]` table names `swirl sweep`.

mod common;

use common::{scratch, swirl_in};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A small plate with one intruder, short enough for tests (about 0.02 s
/// per run of 0.5 periods).
const SCENARIO: &str = "\
N = 12
d = 0.3
m = 0.39
R = 2.0
A = 1.0
w = 7.54
periods = 0.5
sample_every = 0.05
seed = 5

[[intruder]]
D = 0.45
M = 0.5
r0 = 1.0
";

fn scenario(dir: &Path, extra: &str) -> PathBuf {
    let p = dir.join("plate.toml");
    std::fs::write(&p, format!("{SCENARIO}{extra}")).unwrap();
    p
}

fn ok(args: &[&str]) {
    let (code, err) = swirl_in(None, args);
    assert_eq!(code, 0, "swirl {args:?}: {err}");
}

/// Every file under `dir`, by relative path, with its bytes.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.insert(
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    out
}

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    (header, rows)
}

#[test]
fn tables_aggregates_and_plots_of_a_small_grid() {
    let dir = scratch("sweep", "grid");
    let file = scenario(&dir, "");
    let out = dir.join("out");
    let f = file.to_str().unwrap();
    let o = out.to_str().unwrap();
    ok(&[
        "sweep",
        f,
        "--grid",
        "N=8:12:4",
        "--grid",
        "A=0.8,1.0",
        "--seeds",
        "3",
        "--out",
        o,
        "--quiet",
    ]);

    let (header, rows) = csv(&out.join("runs.csv"));
    assert_eq!(&header[..4], ["run", "N", "A", "seed"]);
    assert!(header.contains(&"drift_0".to_owned()) && header.contains(&"r_intruder_0".to_owned()));
    assert_eq!(header.last().map(String::as_str), Some("failed"));
    assert_eq!(rows.len(), 12, "2 x 2 points x 3 seeds");
    // First axis slowest; seeds 5, 6, 7 at every point.
    let cells: Vec<(&str, &str, &str)> = rows
        .iter()
        .map(|r| (r[1].as_str(), r[2].as_str(), r[3].as_str()))
        .collect();
    assert_eq!(cells[0], ("8", "0.8", "5"));
    assert_eq!(cells[2], ("8", "0.8", "7"));
    assert_eq!(cells[3], ("8", "1.0", "5"));
    assert_eq!(cells[11], ("12", "1.0", "7"));

    // points.csv: the mean of each point's three runs, and the t interval
    // (t_0.975 with 2 degrees of freedom is 4.3027).
    let (ph, points) = csv(&out.join("points.csv"));
    assert_eq!(points.len(), 4);
    let col = |h: &[String], n: &str| h.iter().position(|x| x == n).unwrap();
    for obs in ["r_cm", "e_cm", "drift_0"] {
        let (c, m, lo) = (
            col(&header, obs),
            col(&ph, &format!("{obs}_mean")),
            col(&ph, &format!("{obs}_lo")),
        );
        for (p, point) in points.iter().enumerate() {
            let xs: Vec<f64> = rows[3 * p..3 * p + 3]
                .iter()
                .map(|r| r[c].parse().unwrap())
                .collect();
            let mean = xs.iter().sum::<f64>() / 3.0;
            let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 2.0).sqrt();
            let got: f64 = point[m].parse().unwrap();
            let lo: f64 = point[lo].parse().unwrap();
            // Sums in a different order: a few ulps.
            assert!(
                (got - mean).abs() <= 1e-12 * mean.abs().max(1e-300),
                "{obs} point {p}: {got} vs {mean}"
            );
            // Distances and energies are not negative: their interval is
            // cut at 0; a drift's is not.
            let half = 4.302_652_729_911_275 * sd / 3f64.sqrt();
            let want = if obs == "drift_0" {
                mean - half
            } else {
                (mean - half).max(0.0)
            };
            assert!(
                (lo - want).abs() <= 1e-9 * half.max(1e-300),
                "{obs} point {p}: {lo} vs {want}"
            );
            assert!(obs == "drift_0" || lo >= 0.0, "{obs}: {lo}");
        }
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("points.json")).unwrap()).unwrap();
    assert_eq!(json["points"].as_array().unwrap().len(), 4);
    assert_eq!(json["points"][3]["at"]["N"], 12);
    assert_eq!(json["points"][3]["at"]["A"], 1.0);
    assert_eq!(json["points"][0]["runs"], 3);
    for obs in ["r_cm", "w_s", "drift_0"] {
        assert!(
            out.join("plots").join(format!("{obs}.svg")).is_file(),
            "plot of {obs}"
        );
    }
    let svg = std::fs::read_to_string(out.join("plots/r_cm.svg")).unwrap();
    assert!(
        svg.contains("A=0.8") && svg.contains("A=1.0"),
        "one line per value of A, with a legend"
    );

    // sweep.toml reruns the same sweep from its [sweep] table.
    let again = dir.join("again");
    ok(&[
        "sweep",
        out.join("sweep.toml").to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(tree(&out), tree(&again));
}

#[test]
fn a_run_of_the_sweep_is_swirl_run_of_its_point_and_seed() {
    let dir = scratch("sweep", "run");
    let file = scenario(&dir, "");
    let out = dir.join("out");
    let f = file.to_str().unwrap();
    ok(&[
        "sweep",
        f,
        "--grid",
        "intruder[0].M=0.5,2",
        "--seeds",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let (header, rows) = csv(&out.join("runs.csv"));
    assert_eq!(header[1], "intruder[0].M");
    // Run 3: M = 2, seed 6.
    assert_eq!((rows[3][1].as_str(), rows[3][2].as_str()), ("2", "6"));
    let single = dir.join("single");
    ok(&[
        "run",
        f,
        "--set",
        "intruder[0].M=2",
        "--seed",
        "6",
        "--out",
        single.to_str().unwrap(),
        "--quiet",
    ]);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(single.join("summary.json")).unwrap())
            .unwrap();
    for (obs, key) in [
        ("r_cm", "r_cm"),
        ("w_s", "w_s"),
        ("e_cm", "e_cm"),
        ("v_r", "v_r_mean"),
        ("theta_deg", "theta_deg"),
    ] {
        let got: f64 = rows[3][header.iter().position(|h| h == obs).unwrap()]
            .parse()
            .unwrap();
        assert_eq!(got, s[key].as_f64().unwrap(), "{obs}: same run, same bits");
    }
    // The drift: the least-squares slope of timeseries.csv's intruder
    // distance over the second half of the run.
    let (th, ts) = csv(&single.join("timeseries.csv"));
    let (ct, cr) = (0, th.iter().position(|h| h == "r_intruder_0").unwrap());
    let from = s["average_from_s"].as_f64().unwrap();
    let pts: Vec<(f64, f64)> = ts
        .iter()
        .map(|r| (r[ct].parse().unwrap(), r[cr].parse().unwrap()))
        .filter(|(t, _)| *t >= from)
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    let got: f64 = rows[3][header.iter().position(|h| h == "drift_0").unwrap()]
        .parse()
        .unwrap();
    assert!(
        (got - slope).abs() <= 1e-9 * slope.abs().max(1e-6),
        "drift {got} vs {slope}"
    );
}

#[test]
fn shards_merge_to_the_unsharded_bytes_and_a_missing_shard_is_named() {
    let dir = scratch("sweep", "shards");
    let file = scenario(
        &dir,
        "\n[sweep]\ngrid = [\"A=0.8:1.2:0.2\", \"eps=0.9,0.96\"]\nseeds = 2\n",
    );
    let f = file.to_str().unwrap();
    let whole = dir.join("whole");
    ok(&[
        "sweep",
        f,
        "--out",
        whole.to_str().unwrap(),
        "--quiet",
        "--jobs",
        "2",
    ]);
    let shards = dir.join("shards");
    let s = shards.to_str().unwrap();
    for k in [1, 3] {
        ok(&[
            "sweep",
            f,
            "--shard",
            &format!("{k}/3"),
            "--out",
            s,
            "--quiet",
            "--jobs",
            "1",
        ]);
    }
    let merged = dir.join("merged");
    let m = merged.to_str().unwrap();
    let (code, err) = swirl_in(None, &["merge", s, "--out", m]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("shard-2-of-3.json") && err.contains("--shard 2/3"),
        "names the missing shard: {err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!merged.exists(), "no output from a failed merge");
    ok(&["sweep", f, "--shard", "2/3", "--out", s, "--quiet"]);
    ok(&["merge", s, "--out", m]);
    let (a, b) = (tree(&whole), tree(&merged));
    assert!(a.len() >= 10, "{:?}", a.keys());
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (k, v) in &a {
        assert!(b[k] == *v, "{} differs", k.display());
    }

    // A shard of another sweep (other seeds) is refused, and so is a run
    // given twice.
    let other = dir.join("other");
    ok(&[
        "sweep",
        f,
        "--seeds",
        "3",
        "--shard",
        "1/3",
        "--out",
        other.to_str().unwrap(),
        "--quiet",
    ]);
    let (code, err) = swirl_in(
        None,
        &["merge", s, other.to_str().unwrap(), "--out", m, "--force"],
    );
    assert_eq!(code, 2);
    assert!(err.contains("different sweep"), "{err}");
    let (code, err) = swirl_in(None, &["merge", s, s, "--out", m, "--force"]);
    assert_eq!(code, 2);
    assert!(err.contains("are both shard 1/3"), "{err}");
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let dir = scratch("sweep", "bad");
    let file = scenario(&dir, "");
    let f = file.to_str().unwrap();
    let o = dir.join("out");
    let o = o.to_str().unwrap();
    for (args, says) in [
        (vec!["--grid", "Nn=1,2"], "Nn"),
        (vec!["--grid", "N=10:5:1"], "STOP >= START"),
        (vec!["--grid", "N=8,9", "--grid", "N=10"], ""),
        (vec!["--grid", "eps=0.5,1.5"], "eps"),
        (vec!["--seeds", "0"], "--seeds"),
        (vec!["--shard", "4/3"], "--shard"),
        (vec!["--grid", "seed=1,2", "--seeds", "2"], "seed"),
    ] {
        let mut a = vec!["sweep", f, "--out", o, "--quiet"];
        a.extend(&args);
        let (code, err) = swirl_in(None, &a);
        if args[..] == ["--grid", "N=8,9", "--grid", "N=10"] {
            // A later --grid of the same key replaces the earlier one.
            assert_eq!(code, 0, "{err}");
            let _ = std::fs::remove_dir_all(o);
            continue;
        }
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!Path::new(o).exists(), "{args:?} wrote output");
    }
}

#[test]
fn help_states_each_default_once() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args(["sweep", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(
        help.contains("--grid") && help.contains("[default: all cores]"),
        "{help}"
    );
    assert!(!help.contains("[default: 0]"), "{help}");
}

#[test]
fn run_of_a_sweep_file_points_to_swirl_sweep() {
    let dir = scratch("sweep", "run-of-sweep");
    let file = scenario(&dir, "\n[sweep]\ngrid = [\"A=0.8,1.2\"]\n");
    let f = file.to_str().unwrap();
    let out = dir.join("out");
    let (code, err) = swirl_in(None, &["run", f, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains(&format!(
            "has a [sweep] table: run the sweep with `swirl sweep {f}`"
        )),
        "{err}"
    );
    assert!(!out.exists(), "no run directory");
}
