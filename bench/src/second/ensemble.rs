//! The same observables from both codes' bead states (`docs/physics.md`
//! §4: `r_cm`, `theta`, `w_s`, `E_CM`, the first intruder's distance to the
//! CM), one summary per run, and the ensemble comparison with Welch's
//! intervals.

use swirl_host::stats::mean::{circular_time_mean_deg, time_mean};
use swirl_host::stats::{line_fit, welch};
use swirl_kernel::BeadState;

/// One sample: time (s), `r_cm` (cm), `theta` (degrees), `w_s` (1/s),
/// `E_CM` (erg), the first intruder's distance to the CM (cm), if any.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub time: f64,
    pub r_cm: f64,
    pub theta: f64,
    pub spin: f64,
    pub e_cm: f64,
    pub intruder: Option<f64>,
}

/// The observables of `beads` at `time` under a drive of angular frequency
/// `omega` (direction `(cos wt, sin wt)`), the kernel's definitions.
pub fn observe(time: f64, omega: f64, beads: &[BeadState]) -> Point {
    let background: Vec<&BeadState> = beads.iter().filter(|b| !b.intruder).collect();
    let n = background.len().max(1) as f64;
    let sum = |f: &dyn Fn(&BeadState) -> f64| background.iter().map(|b| f(b)).sum::<f64>() / n;
    let (cx, cy) = (sum(&|b| b.position[0]), sum(&|b| b.position[1]));
    let (vx, vy) = (sum(&|b| b.velocity[0]), sum(&|b| b.velocity[1]));
    let (mut l, mut inertia) = (0.0, 0.0);
    for b in &background {
        let (rx, ry) = (b.position[0] - cx, b.position[1] - cy);
        let (ux, uy) = (b.velocity[0] - vx, b.velocity[1] - vy);
        l += rx * uy - ry * ux;
        inertia += rx * rx + ry * ry;
    }
    let (ux, uy) = ((omega * time).cos(), (omega * time).sin());
    let mut theta = (cx * uy - cy * ux).atan2(cx * ux + cy * uy).to_degrees();
    if theta <= -180.0 {
        theta = 180.0;
    }
    let mass: f64 = background.iter().map(|b| b.mass).sum();
    Point {
        time,
        r_cm: cx.hypot(cy),
        theta,
        spin: if inertia > 0.0 { l / inertia } else { 0.0 },
        e_cm: 0.5 * mass * (vx * vx + vy * vy),
        intruder: beads
            .iter()
            .find(|b| b.intruder)
            .map(|b| (b.position[0] - cx).hypot(b.position[1] - cy)),
    }
}

/// The quantities compared, per run.
pub const QUANTITIES: [(&str, &str); 7] = [
    ("r_cm", "cm"),
    ("theta", "deg"),
    ("w_s", "1/s"),
    ("E_CM", "erg"),
    ("intruder drift", "cm/s"),
    ("intruder final distance", "cm"),
    ("intruder time to rim", "s"),
];

/// One run's summary, in the order of [`QUANTITIES`]: the time means from
/// `from` of `r_cm`, `theta` (circular), `w_s` and `E_CM`; the intruder's
/// least-squares drift over the whole run, its final distance (the mean
/// over the last tenth of the run) and its time to the rim (the first time
/// its distance to the CM reaches 90 % of that final distance). `None`
/// where there is no intruder.
pub fn summary(points: &[Point], from: f64) -> [Option<f64>; 7] {
    let t: Vec<f64> = points.iter().map(|p| p.time).collect();
    let col = |f: fn(&Point) -> f64| points.iter().map(f).collect::<Vec<f64>>();
    let intruder: Option<Vec<f64>> = points.iter().map(|p| p.intruder).collect();
    let end = t.last().copied().unwrap_or(0.0);
    let (drift, last, reach) = match &intruder {
        Some(d) if d.len() > 1 => {
            let last = time_mean(&t, d, 0.9 * end);
            let reach = last.and_then(|l| {
                t.iter()
                    .zip(d)
                    .find(|&(_, &x)| x >= 0.9 * l)
                    .map(|(&t, _)| t)
            });
            (Some(line_fit(&t, d).1), last, reach)
        }
        _ => (None, None, None),
    };
    [
        time_mean(&t, &col(|p| p.r_cm), from),
        circular_time_mean_deg(&t, &col(|p| p.theta), from).map(|(m, _)| m),
        time_mean(&t, &col(|p| p.spin), from),
        time_mean(&t, &col(|p| p.e_cm), from),
        drift,
        last,
        reach,
    ]
}

/// `mean ± t-interval half width` of `xs` (95 %), the half width at most
/// `bound` (an angle's 180°).
fn estimate(xs: &[f64], bound: f64) -> String {
    if xs.len() < 2 {
        return xs.first().map_or("-".into(), |x| format!("{x:.4}"));
    }
    let e = swirl_host::stats::estimate(xs, 0.95);
    format!("{:.4} ± {:.4}", e.mean, e.half_width.min(bound))
}

/// The comparison table (markdown) of the swirl runs `a` and the LAMMPS
/// runs `b` and whether every quantity agrees: Welch's 95 % interval of the
/// difference of the means contains zero.
pub fn compare(a: &[[Option<f64>; 7]], b: &[[Option<f64>; 7]]) -> (String, bool) {
    let mut out = String::from(
        "| quantity | swirl (mean ± 95 %) | LAMMPS (mean ± 95 %) | difference (Welch 95 %) | verdict |\n| --- | --- | --- | --- | --- |\n",
    );
    let mut all = true;
    for (q, (name, unit)) in QUANTITIES.iter().enumerate() {
        let pick = |runs: &[[Option<f64>; 7]]| -> Option<Vec<f64>> {
            runs.iter().map(|r| r.get(q).copied().flatten()).collect()
        };
        let (Some(xa), Some(xb)) = (pick(a), pick(b)) else {
            continue;
        };
        let bound = if *name == "theta" {
            180.0
        } else {
            f64::INFINITY
        };
        let (verdict, diff) = if xa.len() < 2 || xb.len() < 2 {
            ("too few runs".to_string(), "-".to_string())
        } else {
            let mut d = welch(&xa, &xb, 0.95);
            if *name == "theta" {
                d.diff = swirl_host::stats::wrap(d.diff.to_radians()).to_degrees();
            }
            let ok = d.consistent();
            all &= ok;
            (
                if ok { "agree" } else { "differ" }.to_string(),
                format!("{:+.4} ± {:.4}", d.diff, d.half_width.min(bound)),
            )
        };
        out.push_str(&format!(
            "| {name} ({unit}) | {} | {} | {diff} | {verdict} |\n",
            estimate(&xa, bound),
            estimate(&xb, bound)
        ));
    }
    (out, all)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bead(x: f64, y: f64, vx: f64, vy: f64, intruder: bool) -> BeadState {
        BeadState {
            position: [x, y],
            velocity: [vx, vy],
            radius: 0.3,
            mass: 0.39,
            intruder,
        }
    }

    #[test]
    fn observables_of_a_rotating_pair_and_an_intruder() {
        let beads = [
            bead(1.0, 0.0, 0.0, 2.0, false),
            bead(-1.0, 0.0, 0.0, -2.0, false),
            bead(3.0, 4.0, 0.0, 0.0, true),
        ];
        let p = observe(0.0, 1.0, &beads);
        assert_eq!((p.r_cm, p.spin, p.e_cm), (0.0, 2.0, 0.0));
        assert_eq!(p.intruder, Some(5.0));
    }

    #[test]
    fn the_verdict_can_fail() {
        let a = [[Some(1.0); 7], [Some(1.1); 7], [Some(0.9); 7]];
        let b = [[Some(2.0); 7], [Some(2.1); 7], [Some(1.9); 7]];
        assert!(!compare(&a, &b).1);
        assert!(compare(&a, &a).1);
    }
}
