//! A grid point's profiles over its seeds, ring by ring: per quantity the
//! mean over the runs that define it (every run for `phi` and `n`; the
//! runs with mass within reach of the ring for `v_r`, `v_theta`, `T`) and
//! the two-sided Student-t interval of that mean at [`LEVEL`], cut to the
//! quantity's range ([`range`]: `phi` in [0, 1], `n` and `T` at 0). With
//! fewer than two such runs the interval is undefined (NaN, an empty
//! cell), never made up.

use super::{QUANTITIES, Row};
use crate::stats::bounded::{Interval, Range};
use crate::sweep::runs::{Definition, RunResult};
use crate::sweep::tables::LEVEL;

/// The range of ring quantity `q` of [`QUANTITIES`], which picks its
/// interval.
pub(crate) fn range(q: &str) -> Range {
    match q {
        "phi" => Range::Unit,
        "n" | "T" => Range::NonNegative,
        _ => Range::Real,
    }
}

/// Which interval [`range`] gives quantity `q`, for the files.
pub(crate) fn describe(q: &str) -> String {
    match range(q) {
        Range::Unit => format!(
            "{} % Student-t interval of the mean over the seeds, cut to [0, 1] (a packing fraction)",
            LEVEL * 100.0
        ),
        r => r.describe(LEVEL),
    }
}

/// One ring of a point's profile over its seeds.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RingMean {
    /// Ring centre (length).
    pub(crate) r: f64,
    /// Runs averaged for `phi` and `n`.
    pub(crate) runs: usize,
    /// Runs with mass within reach of the ring: averaged for `v_r`,
    /// `v_theta` and `T`.
    pub(crate) with_mass: usize,
    /// Per quantity of [`QUANTITIES`]: mean and interval.
    pub(crate) q: [Interval; 5],
}

/// A grid point's two profiles ([`super::CENTRES`]) over its seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct PointProfiles {
    /// Value index on each axis.
    pub(crate) indices: Vec<usize>,
    /// Runs with fields (the point's finished runs).
    pub(crate) runs: usize,
    /// Per centre of [`super::CENTRES`], its rings.
    pub(crate) profiles: [Vec<RingMean>; 2],
}

/// The rings of `runs` (each a profile of the same rings), averaged.
pub(crate) fn rings(runs: &[&[Row]]) -> Vec<RingMean> {
    let count = runs.iter().map(|p| p.len()).min().unwrap_or(0);
    (0..count)
        .map(|k| {
            let at: Vec<&Row> = runs.iter().map(|p| &p[k]).collect();
            let q = std::array::from_fn(|j| {
                let xs: Vec<f64> = at
                    .iter()
                    .map(|row| row[j + 1])
                    .filter(|x| !x.is_nan())
                    .collect();
                range(QUANTITIES[j]).interval(&xs, LEVEL)
            });
            RingMean {
                r: at[0][0],
                runs: at.len(),
                with_mass: at.iter().filter(|row| !row[5].is_nan()).count(),
                q,
            }
        })
        .collect()
}

/// Every grid point's profiles, in grid order, from the finished runs
/// that carry fields.
pub fn points(def: &Definition, results: &[RunResult]) -> Vec<PointProfiles> {
    (0..def.grid.len())
        .map(|p| {
            let mine: Vec<_> = results
                .iter()
                .filter(|r| r.index / def.seeds == p && r.failed.is_none())
                .filter_map(|r| r.fields.as_ref())
                .collect();
            let profiles = std::array::from_fn(|c| {
                let runs: Vec<&[Row]> = mine.iter().map(|f| f.profile(c)).collect();
                rings(&runs)
            });
            PointProfiles {
                indices: def.grid.indices(p),
                runs: mine.len(),
                profiles,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::t_quantile;

    /// Three seeds' rings with known values: the means and the t
    /// intervals by hand, the cuts at the ranges' ends, and a ring with
    /// mass in one run only (its velocities and `T` have no interval).
    #[test]
    fn means_and_t_intervals_by_hand_inside_the_ranges() {
        let nan = f64::NAN;
        let a: Vec<Row> = vec![
            [0.15, 0.98, 1.0, 1.0, 2.0, 0.0],
            [0.45, 0.0, 0.0, nan, nan, nan],
        ];
        let b: Vec<Row> = vec![
            [0.15, 0.90, 2.0, 2.0, 3.0, 0.0],
            [0.45, 0.1, 0.5, 4.0, -1.0, 0.25],
        ];
        let c: Vec<Row> = vec![
            [0.15, 0.94, 6.0, 3.0, 7.0, 0.3],
            [0.45, 0.0, 0.0, nan, nan, nan],
        ];
        let rings = rings(&[&a, &b, &c]);
        // t_{0.975, 2} = 4.302652729749464 (tables give 4.3027).
        let t2 = t_quantile(0.975, 2.0);
        assert!((t2 - 4.302_652_729_749_464).abs() < 1e-9, "{t2}");
        let r = &rings[0];
        assert_eq!((r.r, r.runs, r.with_mass), (0.15, 3, 3));
        // phi: mean 0.94, s = 0.04, half-width t2 * 0.04 / sqrt 3 = 0.0994:
        // the upper end 1.0394 is cut to 1.
        let h = t2 * 0.04 / 3f64.sqrt();
        assert!((r.q[0].mean - 0.94).abs() < 1e-15);
        assert!((r.q[0].lo - (0.94 - h)).abs() < 1e-12, "{:?}", r.q[0]);
        assert_eq!(r.q[0].hi, 1.0);
        // n: 1, 2, 6: mean 3, s^2 = (4 + 1 + 9) / 2 = 7: the lower end
        // 3 - t2 sqrt(7/3) = -3.57 is cut to 0.
        let h = t2 * (7.0f64 / 3.0).sqrt();
        assert_eq!(r.q[1].mean, 3.0);
        assert_eq!(r.q[1].lo, 0.0);
        assert!((r.q[1].hi - (3.0 + h)).abs() < 1e-12);
        // v_r: 1, 2, 3, mean 2, s = 1: an uncut interval 2 -+ t2 / sqrt 3.
        let h = t2 / 3f64.sqrt();
        assert!((r.q[2].lo - (2.0 - h)).abs() < 1e-12 && (r.q[2].hi - (2.0 + h)).abs() < 1e-12);
        // v_theta: 2, 3, 7 (negative lower end stays: a real quantity).
        assert!(r.q[3].lo < 0.0, "{:?}", r.q[3]);
        // T: 0, 0, 0.3: mean 0.1, lower end cut at 0.
        assert!((r.q[4].mean - 0.1).abs() < 1e-15);
        assert_eq!(r.q[4].lo, 0.0);
        // The outer ring: mass in run b only.
        let r = &rings[1];
        assert_eq!((r.runs, r.with_mass), (3, 1));
        assert!((r.q[0].mean - 0.1 / 3.0).abs() < 1e-15);
        assert!(r.q[0].lo >= 0.0 && r.q[0].hi <= 1.0);
        assert_eq!(r.q[2].mean, 4.0);
        assert!(r.q[2].lo.is_nan() && r.q[2].hi.is_nan());
        assert!(r.q[4].lo.is_nan() && r.q[4].hi.is_nan());
    }

    /// One seed: the means are its values, no interval anywhere.
    #[test]
    fn one_seed_has_no_interval() {
        let a: Vec<Row> = vec![[0.15, 0.5, 1.0, 0.1, 0.2, 0.3]];
        let r = &rings(&[&a])[0];
        for (j, q) in r.q.iter().enumerate() {
            assert_eq!(q.mean, a[0][j + 1]);
            assert!(q.lo.is_nan() && q.hi.is_nan());
        }
    }
}
