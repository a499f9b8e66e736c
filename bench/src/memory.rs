//! RAM of a `World<S, N>` and of a `PairListWorld<S, N, 4 N>`: `size_of`
//! at a few capacities, and the straight line `overhead + per_bead * N`
//! through them. The worlds hold everything inline (no heap), so this is
//! all the memory the kernel uses. With
//! `--data DIR` the sizes and the fit go to `DIR/bench-memory.csv` (units
//! sidecar beside it).

use crate::table::Table;
use core::mem::size_of;
use swirl_kernel::{PairListWorld, World};

/// Capacities at which the size is taken.
pub const CAPACITIES: [usize; 6] = [64, 185, 375, 1000, 2000, 5000];

/// `size_of::<World<S, N>>()` at each of [`CAPACITIES`].
fn sizes<S>() -> [usize; 6] {
    [
        size_of::<World<S, 64>>(),
        size_of::<World<S, 185>>(),
        size_of::<World<S, 375>>(),
        size_of::<World<S, 1000>>(),
        size_of::<World<S, 2000>>(),
        size_of::<World<S, 5000>>(),
    ]
}

/// `size_of::<PairListWorld<S, N, { 4 * N }>>()` (room for 4 pairs per
/// bead, as the harness and the host) at each of [`CAPACITIES`].
fn pair_sizes<S>() -> [usize; 6] {
    [
        size_of::<PairListWorld<S, 64, 256>>(),
        size_of::<PairListWorld<S, 185, 740>>(),
        size_of::<PairListWorld<S, 375, 1500>>(),
        size_of::<PairListWorld<S, 1000, 4000>>(),
        size_of::<PairListWorld<S, 2000, 8000>>(),
        size_of::<PairListWorld<S, 5000, 20000>>(),
    ]
}

/// How one row of the fits is printed.
type Format = fn(&Fit) -> String;

/// Least-squares line `bytes = overhead + per_bead * N`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    /// Bytes per unit of capacity.
    pub per_bead: f64,
    /// Bytes independent of the capacity.
    pub overhead: f64,
    /// Largest distance of a measured size from the line (bytes; padding).
    pub max_residual: f64,
}

/// Fits the line through `(n, bytes)` points.
pub fn fit(points: &[(usize, usize)]) -> Fit {
    let k = points.len().max(1) as f64;
    let mx = points.iter().map(|p| p.0 as f64).sum::<f64>() / k;
    let my = points.iter().map(|p| p.1 as f64).sum::<f64>() / k;
    let sxy: f64 = points
        .iter()
        .map(|p| (p.0 as f64 - mx) * (p.1 as f64 - my))
        .sum();
    let sxx: f64 = points.iter().map(|p| (p.0 as f64 - mx).powi(2)).sum();
    let per_bead = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let overhead = my - per_bead * mx;
    let max_residual = points
        .iter()
        .map(|p| (p.1 as f64 - overhead - per_bead * p.0 as f64).abs())
        .fold(0.0, f64::max);
    Fit {
        per_bead,
        overhead,
        max_residual,
    }
}

/// Columns of `bench-memory.csv`: name, unit, meaning.
const COLUMNS: [(&str, &str, &str); 5] = [
    (
        "scalar",
        "1",
        "the world's scalar type S; with -pairs: PairListWorld<S, N, 4 N>, else World<S, N>",
    ),
    ("capacity", "1", "bead capacity N of the world"),
    (
        "world_bytes",
        "B",
        "size_of the world on this target (x86_64)",
    ),
    (
        "fit_bytes_per_bead",
        "B",
        "slope of the least-squares line through this scalar's sizes",
    ),
    (
        "fit_fixed_bytes",
        "B",
        "intercept of that line: bytes independent of the capacity",
    ),
];

/// The memory table: size per capacity of both worlds in `f32` and
/// `f64`, and the fit; with `data`, also written to `bench-memory.csv`
/// there.
pub fn table(data: Option<&std::path::Path>) -> Result<String, String> {
    let columns = [
        ("f32", sizes::<f32>()),
        ("f64", sizes::<f64>()),
        ("f32-pairs", pair_sizes::<f32>()),
        ("f64-pairs", pair_sizes::<f64>()),
    ];
    let mut t = Table::new([
        "capacity N",
        "`World<f32, N>` (bytes)",
        "`World<f64, N>` (bytes)",
        "`PairListWorld<f32, N, 4 N>` (bytes)",
        "`PairListWorld<f64, N, 4 N>` (bytes)",
    ]);
    for (i, n) in CAPACITIES.iter().enumerate() {
        let cell = |s: &[usize; 6]| s.get(i).map_or(String::new(), usize::to_string);
        let [a, b, c, d] = &columns;
        t.row([
            n.to_string(),
            cell(&a.1),
            cell(&b.1),
            cell(&c.1),
            cell(&d.1),
        ]);
    }
    let fits: Vec<Fit> = columns
        .iter()
        .map(|(_, s)| {
            fit(&CAPACITIES
                .iter()
                .copied()
                .zip(s.iter().copied())
                .collect::<Vec<_>>())
        })
        .collect();
    if let Some(dir) = data {
        let mut csv = format!("{}\n", COLUMNS.map(|c| c.0).join(","));
        for ((scalar, s), f) in columns.iter().zip(&fits) {
            for (n, bytes) in CAPACITIES.iter().zip(s) {
                csv += &format!("{scalar},{n},{bytes},{:.4},{:.2}\n", f.per_bead, f.overhead);
            }
        }
        crate::cores::write_with_units(dir, "bench-memory.csv", &csv, &COLUMNS)?;
    }
    let cells = |f: fn(&Fit) -> String| fits.iter().map(f).collect::<Vec<_>>();
    let rows: [(&str, Format); 3] = [
        ("**bytes per bead (fit)**", |f| format!("{:.2}", f.per_bead)),
        ("**fixed overhead (fit)**", |f| format!("{:.0}", f.overhead)),
        ("max residual of the fit", |f| {
            format!("{:.1}", f.max_residual)
        }),
    ];
    for (name, format) in rows {
        let c = cells(format);
        let cell = |k: usize| c.get(k).cloned().unwrap_or_default();
        t.row([name.to_string(), cell(0), cell(1), cell(2), cell(3)]);
    }
    Ok(t.render())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_recovers_a_line() {
        let f = fit(&[(10, 130), (20, 230), (40, 430)]);
        assert!((f.per_bead - 10.0).abs() < 1e-12);
        assert!((f.overhead - 30.0).abs() < 1e-9);
        assert!(f.max_residual < 1e-9);
    }

    #[test]
    fn world_grows_with_capacity() {
        let s32 = sizes::<f32>();
        let s64 = sizes::<f64>();
        assert!(s32.windows(2).all(|w| w[0] < w[1]));
        assert!(s32.iter().zip(&s64).all(|(a, b)| a < b));
        // The list adds to the world it wraps.
        assert!(pair_sizes::<f32>().iter().zip(&s32).all(|(p, w)| p > w));
    }
}
