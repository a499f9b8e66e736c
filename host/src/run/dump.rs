//! Extended XYZ trajectory dumps (one frame per `--dump-every`), readable
//! by OVITO and ParaView.
//!
//! Each frame is `N`, a comment line
//! `Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3 Time=t pbc="F F F"
//! Lattice="..."`, then one line per bead: `B` (background) or `I`
//! (intruder), `x y 0`, radius, `vx vy 0`. Positions and velocities are in
//! the plate frame (origin at the plate centre, axes not rotating), in the
//! scenario's units; `Lattice` is a box of side `2R` (+1 in z) that holds
//! the plate, with `Origin` at its corner.

use super::world::Simulation;
use std::io::{self, Write};
use swirl_kernel::BeadState;

/// The `Properties` value of every frame.
pub(crate) const PROPERTIES: &str = "species:S:1:pos:R:3:radius:R:1:velo:R:3";

/// Writes one frame of `beads` at `time` in a plate of radius `plate_radius`.
pub(crate) fn write_frame(
    out: &mut impl Write,
    time: f64,
    plate_radius: f64,
    beads: &[BeadState],
) -> io::Result<()> {
    let side = 2.0 * plate_radius;
    writeln!(out, "{}", beads.len())?;
    writeln!(
        out,
        "Lattice=\"{side:e} 0 0 0 {side:e} 0 0 0 1\" Origin=\"{o:e} {o:e} -0.5\" Properties={PROPERTIES} Time={time:e} pbc=\"F F F\"",
        o = -plate_radius
    )?;
    for b in beads {
        writeln!(
            out,
            "{} {:e} {:e} 0 {:e} {:e} {:e} 0",
            if b.intruder { 'I' } else { 'B' },
            b.position[0],
            b.position[1],
            b.radius,
            b.velocity[0],
            b.velocity[1]
        )?;
    }
    Ok(())
}

/// One frame read back: time and `(species, x, y, radius, vx, vy)` per bead.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The `Time=` value.
    pub time: f64,
    /// The beads, in file order.
    pub beads: Vec<(char, f64, f64, f64, f64, f64)>,
}

/// Why a trajectory file could not be parsed; `line` counts from 1.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseError {
    /// A frame's first line is not a bead count.
    #[error("line {line}: expected a bead count")]
    Count {
        /// The line.
        line: usize,
    },
    /// The file ends after a bead count.
    #[error("line {line}: missing comment line")]
    NoComment {
        /// The line.
        line: usize,
    },
    /// The comment line has other columns.
    #[error("line {line}: unexpected Properties")]
    Properties {
        /// The line.
        line: usize,
    },
    /// The comment line has no time.
    #[error("line {line}: no Time=")]
    NoTime {
        /// The line.
        line: usize,
    },
    /// Fewer bead lines than the count.
    #[error("file ends inside a frame")]
    Truncated,
    /// A bead line is blank.
    #[error("line {line}: empty")]
    Empty {
        /// The line.
        line: usize,
    },
    /// A bead line has another number of columns.
    #[error("line {line}: expected 8 columns")]
    Columns {
        /// The line.
        line: usize,
    },
    /// A column is not a number.
    #[error("line {line}: column {column} is not a number")]
    Number {
        /// The line.
        line: usize,
        /// The column, from 1.
        column: usize,
    },
}

/// Parses an extended XYZ file written by `write_frame`; the error
/// names the line at fault.
pub fn parse(text: &str) -> Result<Vec<Frame>, ParseError> {
    let mut lines = text.lines().enumerate();
    let mut frames = Vec::new();
    while let Some((i, count)) = lines.next() {
        if count.trim().is_empty() {
            continue;
        }
        let n: usize = count
            .trim()
            .parse()
            .map_err(|_| ParseError::Count { line: i + 1 })?;
        let (j, comment) = lines.next().ok_or(ParseError::NoComment { line: i + 2 })?;
        if !comment.contains(&format!("Properties={PROPERTIES}")) {
            return Err(ParseError::Properties { line: j + 1 });
        }
        let time = comment
            .split_whitespace()
            .find_map(|w| w.strip_prefix("Time="))
            .and_then(|t| t.parse().ok())
            .ok_or(ParseError::NoTime { line: j + 1 })?;
        let mut beads = Vec::with_capacity(n);
        for _ in 0..n {
            let (k, line) = lines.next().ok_or(ParseError::Truncated)?;
            let f: Vec<&str> = line.split_whitespace().collect();
            let num = |c: usize| -> Result<f64, ParseError> {
                f.get(c)
                    .and_then(|s| s.parse().ok())
                    .ok_or(ParseError::Number {
                        line: k + 1,
                        column: c + 1,
                    })
            };
            let species = f
                .first()
                .and_then(|s| s.chars().next())
                .ok_or(ParseError::Empty { line: k + 1 })?;
            if f.len() != 8 {
                return Err(ParseError::Columns { line: k + 1 });
            }
            beads.push((species, num(1)?, num(2)?, num(4)?, num(5)?, num(6)?));
        }
        frames.push(Frame { time, beads });
    }
    Ok(frames)
}

/// Writes `sim`'s current state as one frame.
pub fn write_state(out: &mut impl Write, sim: &dyn Simulation) -> io::Result<()> {
    let beads: Vec<BeadState> = (0..sim.len()).filter_map(|i| sim.bead(i)).collect();
    write_frame(out, sim.time(), sim.resolved().params.plate_radius, &beads)
}

/// Steps of a dump interval of `periods` drive periods (at least 1).
pub fn dump_steps(periods: f64, period: f64, dt: f64) -> u64 {
    ((periods * period / dt).round() as u64).max(1)
}

/// The trajectory file name in a run's output directory.
pub const TRAJECTORY: &str = "trajectory.xyz";
