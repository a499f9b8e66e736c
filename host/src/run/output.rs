//! Run outputs: `timeseries.csv`, `summary.json` and the `scenario.toml`
//! that was run (written into a [`super::staging::Staging`] directory and
//! renamed into place at the end), and the time means of the summary.

use super::driver::Sample;
use crate::stats::mean::{CircularSum, Weights};
use serde::Serialize;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use swirl_kernel::Observables;

/// The time-series file name.
pub const TIMESERIES: &str = "timeseries.csv";
/// The summary file name.
pub const SUMMARY: &str = "summary.json";
/// The scenario file name (the scenario as run, overrides applied).
pub const SCENARIO: &str = "scenario.toml";

/// The columns of `timeseries.csv` for `intruders` intruders: `time`
/// first, `r_intruder_K` last.
pub(crate) fn csv_columns(intruders: usize) -> Vec<String> {
    let fixed = [
        "time",
        "cm_x",
        "cm_y",
        "r_cm",
        "theta_deg",
        "w_s",
        "e_cm",
        "v_r",
        "kinetic_energy",
    ];
    fixed
        .iter()
        .map(|s| (*s).to_owned())
        .chain((0..intruders).map(|k| format!("r_intruder_{k}")))
        .collect()
}

/// `v` in its shortest round-trip form, in exponent notation when it is
/// tiny or huge (`1.5e-31`, not 31 zeros).
///
/// ```
/// use swirl_host::run::output::number;
/// assert_eq!(number(0.25), "0.25");
/// assert_eq!(number(-2.5e-31), "-2.5e-31");
/// assert_eq!(number(0.0), "0");
/// ```
pub fn number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

/// The observables every table starts with, in `csv_columns`' order:
/// time, CM position, `r_cm`, `theta`, `w_s`, `E_CM`, `<v_r>`.
pub fn observable_row(o: &Observables) -> [f64; 8] {
    [
        o.time,
        o.cm[0],
        o.cm[1],
        o.r_cm,
        o.theta_deg,
        o.spin,
        o.e_cm,
        o.v_r_mean,
    ]
}

/// A sample's `timeseries.csv` row, in [`csv_columns`]' order (full `f64`
/// precision, shortest round-trip form, see [`number`]).
pub(crate) fn sample_row(s: &Sample) -> Vec<String> {
    let mut row = observable_row(&s.obs).map(number).to_vec();
    row.push(number(s.obs.kinetic_energy));
    row.extend(s.intruders.iter().copied().map(number));
    row
}

/// One CSV record (the csv crate's quoting and line end).
pub(crate) fn record<I: AsRef<[u8]>>(fields: impl IntoIterator<Item = I>) -> io::Result<Vec<u8>> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(fields)?;
    w.into_inner().map_err(|e| e.into_error())
}

/// A CSV table as text, one record per row (the header first), with the
/// csv crate's quoting: a field is quoted only if it holds a comma, a
/// quote or a line break; `\n` line ends. The tables' columns depend on
/// the grid, the observables and the intruders, so rows are lists of
/// fields rather than serde structs.
///
/// ```
/// let t = swirl_host::run::output::csv_table([vec!["a", "b"], vec!["1", "x,y"]]).unwrap();
/// assert_eq!(t, "a,b\n1,\"x,y\"\n");
/// ```
pub fn csv_table<R, I>(rows: R) -> Result<String, TableError>
where
    R: IntoIterator<Item = I>,
    I: IntoIterator,
    I::Item: AsRef<[u8]>,
{
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    for r in rows {
        w.write_record(r)?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8(bytes)?)
}

/// A CSV table that could not be formatted ([`csv_table`]).
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// A record was refused.
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// The buffer could not be flushed.
    #[error(transparent)]
    Io(#[from] io::Error),
    /// A field was not UTF-8.
    #[error(transparent)]
    Utf8(#[from] std::string::FromUtf8Error),
}

/// A `timeseries.csv` that could not be read back ([`read_timeseries`]).
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be opened.
    #[error("cannot read {}: {source}", path.display())]
    Open {
        /// The file.
        path: PathBuf,
        /// The reader's error.
        source: csv::Error,
    },
    /// A row is not a row of numbers.
    #[error("{}: {source}", path.display())]
    Row {
        /// The file.
        path: PathBuf,
        /// The reader's error.
        source: csv::Error,
    },
}

/// `timeseries.csv` written as the run goes, a record at a time straight
/// to the underlying writer (so a counting writer knows each row's end).
pub(crate) struct Timeseries<W: Write> {
    out: W,
}

impl<W: Write> Timeseries<W> {
    /// Rows into `out`, after the header line if `header`.
    pub(crate) fn new(mut out: W, intruders: usize, header: bool) -> io::Result<Self> {
        if header {
            out.write_all(&record(csv_columns(intruders))?)?;
        }
        Ok(Self { out })
    }

    /// Writes the row of `s`.
    pub(crate) fn row(&mut self, s: &Sample) -> io::Result<()> {
        self.out.write_all(&record(sample_row(s))?)
    }

    /// Flushes the underlying writer.
    pub(crate) fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }

    /// The underlying writer.
    pub(crate) fn get_ref(&self) -> &W {
        &self.out
    }
}

/// Writes the samples as CSV: header line, then one row per sample.
pub fn write_timeseries(
    out: &mut impl Write,
    samples: &[Sample],
    intruders: usize,
) -> io::Result<()> {
    let mut t = Timeseries::new(out, intruders, true)?;
    samples.iter().try_for_each(|s| t.row(s))?;
    t.flush()
}

/// Time means over `(from, end]` of a run's samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Means {
    /// `r_cm`.
    pub r_cm: f64,
    /// Circular mean of `theta` (degrees).
    pub theta_deg: f64,
    /// Length of the mean of `e^{i theta}` (1: steady phase lag).
    pub theta_resultant: f64,
    /// `w_s`.
    pub w_s: f64,
    /// `E_CM`.
    pub e_cm: f64,
    /// `<v_r>`.
    pub v_r_mean: f64,
    /// Total kinetic energy.
    pub kinetic_energy: f64,
}

/// A run's time means accumulated one sample at a time (the sums of
/// [`crate::stats::mean`], in the same order, so the same bits as the
/// means of the whole series), with the first and last intruder
/// distances and the sample count.
#[derive(Clone, Debug, PartialEq)]
pub struct MeanSums {
    weights: Weights,
    total: f64,
    /// `r_cm`, `w_s`, `E_CM`, `<v_r>`, kinetic energy.
    sums: [f64; 5],
    theta: CircularSum,
    /// Samples added.
    pub samples: usize,
    /// The first sample's intruder distances.
    pub first_intruders: Vec<f64>,
    /// The last sample's intruder distances.
    pub last_intruders: Vec<f64>,
}

impl MeanSums {
    /// Means over `(from, end]`.
    pub(crate) fn new(from: f64) -> Self {
        Self {
            weights: Weights::new(from),
            total: 0.0,
            sums: [0.0; 5],
            theta: CircularSum::default(),
            samples: 0,
            first_intruders: Vec::new(),
            last_intruders: Vec::new(),
        }
    }

    /// Adds a row in [`csv_columns`]' order.
    pub(crate) fn add_row(&mut self, row: &[f64]) {
        let at = |k: usize| row.get(k).copied().unwrap_or(f64::NAN);
        let w = self.weights.next(at(0));
        for (sum, k) in self.sums.iter_mut().zip([3, 5, 6, 7, 8]) {
            *sum += w * at(k);
        }
        self.total += w;
        self.theta.add(w, at(4));
        let intruders = row.get(9..).unwrap_or_default();
        if self.samples == 0 {
            self.first_intruders = intruders.to_vec();
        }
        self.last_intruders.clear();
        self.last_intruders.extend_from_slice(intruders);
        self.samples += 1;
    }

    /// Adds a sample.
    pub(crate) fn add(&mut self, s: &Sample) {
        let mut row = observable_row(&s.obs).to_vec();
        row.push(s.obs.kinetic_energy);
        row.extend_from_slice(&s.intruders);
        self.add_row(&row);
    }

    /// The means; `None` if no sample lies after `from`.
    pub fn means(&self) -> Option<Means> {
        if self.total <= 0.0 {
            return None;
        }
        let [r_cm, w_s, e_cm, v_r_mean, kinetic_energy] = self.sums.map(|s| s / self.total);
        let (theta_deg, theta_resultant) = self.theta.mean().unwrap_or((0.0, 0.0));
        Some(Means {
            r_cm,
            theta_deg,
            theta_resultant,
            w_s,
            e_cm,
            v_r_mean,
            kinetic_energy,
        })
    }
}

/// The sums of a `timeseries.csv` read back row by row (memory does not
/// grow with its length; the rows' shortest round-trip numbers parse to
/// the very bits that were written).
pub fn read_timeseries(path: &Path, from: f64) -> Result<MeanSums, ReadError> {
    let path_buf = || path.to_path_buf();
    let mut csv = csv::Reader::from_path(path).map_err(|source| ReadError::Open {
        path: path_buf(),
        source,
    })?;
    let mut sums = MeanSums::new(from);
    for row in csv.deserialize::<Vec<f64>>() {
        sums.add_row(&row.map_err(|source| ReadError::Row {
            path: path_buf(),
            source,
        })?);
    }
    Ok(sums)
}

/// Contents of `summary.json`. Quantities are in the scenario's units
/// (CGS for the presets); `*_s` names are times.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The scenario's `name`, or the file stem.
    pub scenario: String,
    /// The preset run, if any.
    pub preset: Option<String>,
    /// The scenario file run, if any.
    pub file: Option<String>,
    /// Background beads `N`.
    pub n_beads: usize,
    /// Intruders.
    pub n_intruders: usize,
    /// Kernel scalar type.
    pub scalar: String,
    /// World capacity used.
    pub capacity: usize,
    /// Placement seed.
    pub seed: u64,
    /// Contact stiffness `k` used.
    pub k: f64,
    /// Time step `dt` used.
    pub dt: f64,
    /// Bead-bead contact duration `t_c`.
    pub contact_time: f64,
    /// Drive period `2 pi / w`.
    pub period_s: f64,
    /// Periods run.
    pub periods: f64,
    /// Steps run.
    pub steps: u64,
    /// Simulated time.
    pub sim_time_s: f64,
    /// Wall-clock time of the stepping from step `timed_from_step` on.
    pub wall_time_s: f64,
    /// Nanoseconds per bead-step over the steps timed.
    pub ns_per_bead_step: f64,
    /// The step the wall time counts from: 0 when it covers the whole run;
    /// else the step where a run from a bare checkpoint began, or where a
    /// run resumed from a version 2 checkpoint (which holds no wall time)
    /// did.
    pub timed_from_step: u64,
    /// Samples in `timeseries.csv`.
    pub samples: usize,
    /// Index of its first sample: 0, or the sample a run started from a
    /// bare checkpoint (`--from-checkpoint`) began with; the means cover
    /// the samples from there.
    pub first_sample: u64,
    /// Start of the time means.
    pub average_from_s: f64,
    /// Mean `r_cm`.
    pub r_cm: f64,
    /// Circular mean of `theta` (degrees).
    pub theta_deg: f64,
    /// Length of the mean of `e^{i theta}` (near 1: a steady lag).
    pub theta_resultant: f64,
    /// Mean spin `w_s`.
    pub w_s: f64,
    /// Mean `E_CM`.
    pub e_cm: f64,
    /// Mean `<v_r>`.
    pub v_r_mean: f64,
    /// Mean total kinetic energy.
    pub kinetic_energy: f64,
    /// Each intruder's migration parameter `p = (1 + D/d) / (1 + M/m)`.
    pub p_intruder: Vec<f64>,
    /// Each intruder's initial distance from the background CM.
    pub r_intruder_initial: Vec<f64>,
    /// Each intruder's final distance from the background CM.
    pub r_intruder_final: Vec<f64>,
    /// FNV-1a digest of the final state.
    pub state_digest: String,
    /// The run's id, also in its checkpoint (ties the two together).
    pub run_id: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_start_with_time_and_end_with_the_intruders() {
        let h = csv_columns(1);
        assert_eq!(h.first().map(String::as_str), Some("time"));
        assert_eq!(h.last().map(String::as_str), Some("r_intruder_0"));
    }
    use swirl_kernel::Observables;

    fn sample(time: f64, theta: f64) -> Sample {
        Sample {
            obs: Observables {
                time,
                theta_deg: theta,
                r_cm: time,
                ..Observables::default()
            },
            intruders: vec![2.0 * time],
        }
    }

    #[test]
    fn csv_has_a_column_per_value() {
        let mut buf = Vec::new();
        write_timeseries(&mut buf, &[sample(0.0, 1.0), sample(0.5, 2.0)], 1).unwrap();
        let text = String::from_utf8(buf).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        for l in &lines {
            assert_eq!(l.split(',').count(), 10);
        }
        assert_eq!(lines[2].split(',').next_back(), Some("1"));
    }

    #[test]
    fn means_use_the_window_and_circular_theta() {
        let s: Vec<Sample> = (0..=4)
            .map(|i| sample(i as f64, if i % 2 == 0 { 179.0 } else { -179.0 }))
            .collect();
        let means = |from| {
            let mut sums = MeanSums::new(from);
            s.iter().for_each(|x| sums.add(x));
            sums.means()
        };
        let m = means(2.0).unwrap();
        assert_eq!(m.r_cm, 3.5);
        assert!((m.theta_deg.abs() - 180.0).abs() < 1e-9, "{}", m.theta_deg);
        assert!(means(4.0).is_none());
    }
}
