//! Do two runs simulate the same physics? Per-bead distance between two
//! end states, and relative differences of collective quantities.

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::fs;
use std::path::Path;

/// The check's start: the placed beads, each given a random velocity
/// uniform in the disc of radius `speed` (cm/s), so that bead-bead
/// contacts start within a few hundred steps everywhere. Rows are
/// `[x, y, vx, vy]` (CGS, plate frame).
pub fn kicked(positions: &[[f64; 2]], speed: f64, seed: u64) -> Vec<[f64; 4]> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut uniform = move || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    positions
        .iter()
        .map(|p| {
            let angle = 2.0 * core::f64::consts::PI * uniform();
            let s = speed * uniform().sqrt();
            [p[0], p[1], s * angle.cos(), s * angle.sin()]
        })
        .collect()
}

/// Writes `x y vx vy` rows, full precision (Rust's shortest round-trip
/// form, so reading gives the same `f64`s back).
pub fn write_state(path: &Path, state: &[[f64; 4]]) -> Result<(), String> {
    let mut text = String::with_capacity(state.len() * 80);
    for s in state {
        text.push_str(&format!("{} {} {} {}\n", s[0], s[1], s[2], s[3]));
    }
    fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// How far two end states of the same beads are apart, in bead radii `d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviation {
    /// Largest bead displacement between the two states.
    pub max: f64,
    /// Root mean square displacement.
    pub rms: f64,
}

/// Bead-by-bead position distance of `a` and `b` (`[x, y, vx, vy]` rows,
/// cm) in units of `d`.
pub fn deviation(a: &[[f64; 4]], b: &[[f64; 4]], d: f64) -> Result<Deviation, String> {
    if a.len() != b.len() || a.is_empty() {
        return Err(format!(
            "check: end states have {} and {} beads",
            a.len(),
            b.len()
        ));
    }
    let (mut max, mut sum2) = (0.0f64, 0.0);
    for (p, q) in a.iter().zip(b) {
        let r2 = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)) / (d * d);
        max = max.max(r2.sqrt());
        sum2 += r2;
    }
    Ok(Deviation {
        max,
        rms: (sum2 / a.len() as f64).sqrt(),
    })
}

/// Reads a worker's state dump (`x y vx vy` per line).
pub fn read_state(path: &Path) -> Result<Vec<[f64; 4]>, String> {
    let text = fs::read_to_string(path)
        .map_err(|e| format!("check: cannot read {}: {e}", path.display()))?;
    text.lines()
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect();
            match v.as_slice() {
                [x, y, vx, vy] => Ok([*x, *y, *vx, *vy]),
                _ => Err(format!("check: bad state line `{l}`")),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kicked_state_round_trips_and_stays_in_the_disc() {
        let pos = [[0.1, 0.2], [1.0 / 3.0, -2.0]];
        let rows = kicked(&pos, 5.0, 7);
        assert_eq!(rows, kicked(&pos, 5.0, 7));
        assert!(rows.iter().all(|r| r[2].hypot(r[3]) <= 5.0));
        let path =
            std::env::temp_dir().join(format!("swirl-bench-test-{}.state", std::process::id()));
        write_state(&path, &rows).unwrap();
        let back = read_state(&path).unwrap();
        let _ = fs::remove_file(&path);
        assert_eq!(back, rows);
    }

    #[test]
    fn deviation_in_bead_radii() {
        let a = [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0]];
        let b = [[0.3, 0.4, 9.0, 9.0], [1.0, 1.0, 0.0, 0.0]];
        let d = deviation(&a, &b, 0.5).unwrap();
        assert!((d.max - 1.0).abs() < 1e-12);
        assert!((d.rms - (0.5f64).sqrt()).abs() < 1e-12);
        assert!(deviation(&a, &b[..1], 0.5).is_err());
    }
}
