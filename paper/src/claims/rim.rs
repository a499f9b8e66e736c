//! The intruder's arrival at the rim, from one run's distance to the
//! background CM `|r_i - r_cm|(t)`: when it first comes within two bead
//! radii of the wall's reach, how far out it gets, and where it is at the
//! end of the run. Without wall friction the heavy intruders of the wall
//! claim are thrown to the rim within a few periods and then stay there or
//! slide back a little; a straight line through the whole run (the drift
//! of [`crate::fig6::drift`]) averages that jump over the run's length, so
//! it is a window slope, not a migration speed.

use crate::report::{interval, pm, table};

/// The distance to the CM (cm) from which an intruder of radius `radius`
/// counts as at the rim of a plate of radius `plate`: two bead radii
/// `bead` short of touching the wall, seen from a CM at the plate centre
/// (the CM wanders by up to about a bead diameter, which this allows for).
pub fn rim_distance(plate: f64, radius: f64, bead: f64) -> f64 {
    plate - radius - 2.0 * bead
}

/// One run's arrival at the rim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrival {
    /// Distance to the CM at the first sample (cm).
    pub start: f64,
    /// Time of the first sample at or beyond the rim distance (s);
    /// `None` if the intruder never gets there.
    pub time_to_rim: Option<f64>,
    /// Largest distance over the run (cm).
    pub peak: f64,
    /// Mean distance over the run's last drive period (cm).
    pub last: f64,
}

/// The arrival of one run: samples `t` (s) and `dist` (cm), the rim
/// distance `rim` (cm, [`rim_distance`]) and the drive period (s). `None`
/// for an empty or mismatched series.
pub fn arrival(t: &[f64], dist: &[f64], rim: f64, period: f64) -> Option<Arrival> {
    if t.len() != dist.len() {
        return None;
    }
    let end = *t.last()?;
    let tail: Vec<f64> = t
        .iter()
        .zip(dist)
        .filter(|(ti, _)| **ti >= end - period)
        .map(|(_, d)| *d)
        .collect();
    Some(Arrival {
        start: dist[0],
        time_to_rim: t
            .iter()
            .zip(dist)
            .find(|(_, d)| **d >= rim)
            .map(|(ti, _)| *ti),
        peak: dist.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        last: tail.iter().sum::<f64>() / tail.len() as f64,
    })
}

/// An ensemble's arrivals in numbers: each a mean with its 95 % t
/// interval over runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Runs.
    pub runs: usize,
    /// Runs that reach the rim.
    pub reached: usize,
    /// Time to the rim over the runs that reach it (drive periods).
    pub periods_to_rim: (f64, f64),
    /// Distance at the start (cm).
    pub start: (f64, f64),
    /// Largest distance (cm).
    pub peak: (f64, f64),
    /// Distance over the last period (cm).
    pub last: (f64, f64),
    /// How far it slides back from its largest distance, `peak - last` (cm).
    pub slide_back: (f64, f64),
}

/// The ensemble's summary; `period` is the drive period (s).
pub fn summarise(runs: &[Arrival], period: f64) -> Summary {
    let of = |f: &dyn Fn(&Arrival) -> f64| interval(&runs.iter().map(f).collect::<Vec<_>>());
    let times: Vec<f64> = runs
        .iter()
        .filter_map(|a| a.time_to_rim)
        .map(|t| t / period)
        .collect();
    Summary {
        runs: runs.len(),
        reached: times.len(),
        periods_to_rim: interval(&times),
        start: of(&|a: &Arrival| a.start),
        peak: of(&|a: &Arrival| a.peak),
        last: of(&|a: &Arrival| a.last),
        slide_back: of(&|a: &Arrival| a.peak - a.last),
    }
}

/// The section's table: one row per (intruder, wall setting, summary).
pub fn render(rows: &[(String, String, Summary)]) -> String {
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|(name, wall, s)| {
            vec![
                name.clone(),
                wall.clone(),
                format!("{} of {}", s.reached, s.runs),
                if s.reached == 0 {
                    "never".to_owned()
                } else {
                    pm(s.periods_to_rim.0, s.periods_to_rim.1)
                },
                format!("{} → {}", pm(s.start.0, s.start.1), pm(s.last.0, s.last.1)),
                pm(s.peak.0, s.peak.1),
                pm(s.slide_back.0, s.slide_back.1),
            ]
        })
        .collect();
    table(
        &[
            "intruder",
            "wall",
            "runs at the rim",
            "time to the rim (periods)",
            "distance to the CM (cm), start → last period",
            "largest distance (cm)",
            "slides back (cm)",
        ],
        &cells,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `3.5 cm`, out at `1.5 cm/s` from `t0` to the peak `6.5 cm`, then
    /// back at `0.05 cm/s`: sampled every 0.05 s over 10 s.
    fn thrown(t0: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..=200).map(|i| 0.05 * f64::from(i)).collect();
        let t_peak = t0 + 3.0 / 1.5;
        let d = t
            .iter()
            .map(|&t| {
                if t < t0 {
                    3.5
                } else if t < t_peak {
                    3.5 + 1.5 * (t - t0)
                } else {
                    6.5 - 0.05 * (t - t_peak)
                }
            })
            .collect();
        (t, d)
    }

    #[test]
    fn a_thrown_intruder_arrives_when_it_crosses_the_rim_distance_and_slides_back() {
        let rim = rim_distance(6.9, 0.45, 0.3);
        assert!((rim - 5.85).abs() < 1e-12);
        let (t, d) = thrown(1.0);
        let a = arrival(&t, &d, rim, 0.81).unwrap();
        // 3.5 + 1.5 (t - 1) = 5.85 at t = 2.5667 s: the next sample, 2.6 s.
        assert!((a.time_to_rim.unwrap() - 2.6).abs() < 1e-9, "{a:?}");
        assert_eq!(a.start, 3.5);
        assert!((a.peak - 6.5).abs() < 1e-9, "{a:?}");
        // Last period (0.81 s, off the sample grid) 9.2-10 s: 6.5 - 0.05 (t - 3), mean at t = 9.6 s.
        assert!((a.last - (6.5 - 0.05 * 6.6)).abs() < 1e-9, "{a:?}");
    }

    #[test]
    fn one_that_stays_inside_never_arrives_and_the_ensemble_counts_it() {
        let t: Vec<f64> = (0..=100).map(|i| 0.1 * f64::from(i)).collect();
        let inside: Vec<f64> = t.iter().map(|t| 3.5 - 0.1 * t).collect();
        let stay = arrival(&t, &inside, 5.85, 0.8).unwrap();
        assert_eq!(stay.time_to_rim, None);
        assert!(arrival(&t, &inside[1..], 5.85, 0.8).is_none());
        let (t1, d1) = thrown(1.0);
        let (t2, d2) = thrown(2.0);
        let runs = [
            arrival(&t1, &d1, 5.85, 0.8).unwrap(),
            arrival(&t2, &d2, 5.85, 0.8).unwrap(),
            stay,
        ];
        let s = summarise(&runs, 0.8);
        assert_eq!((s.runs, s.reached), (3, 2));
        // Arrivals at 2.6 and 3.6 s: 3.25 and 4.5 periods.
        assert!((s.periods_to_rim.0 - 3.875).abs() < 1e-9, "{s:?}");
        assert!(s.periods_to_rim.1 > 0.0);
    }
}
