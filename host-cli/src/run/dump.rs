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
use swirl_kernel::{BeadState, Observables, Resolved, StepError};

/// The `Properties` value of every frame.
pub const PROPERTIES: &str = "species:S:1:pos:R:3:radius:R:1:velo:R:3";

/// Writes one frame of `beads` at `time` in a plate of radius `plate_radius`.
pub fn write_frame(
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

/// Parses an extended XYZ file written by [`write_frame`]; the message
/// names the line at fault.
pub fn parse(text: &str) -> Result<Vec<Frame>, String> {
    let mut lines = text.lines().enumerate();
    let mut frames = Vec::new();
    while let Some((i, count)) = lines.next() {
        if count.trim().is_empty() {
            continue;
        }
        let n: usize = count
            .trim()
            .parse()
            .map_err(|_| format!("line {}: expected a bead count", i + 1))?;
        let (j, comment) = lines
            .next()
            .ok_or_else(|| format!("line {}: missing comment line", i + 2))?;
        if !comment.contains(&format!("Properties={PROPERTIES}")) {
            return Err(format!("line {}: unexpected Properties", j + 1));
        }
        let time = comment
            .split_whitespace()
            .find_map(|w| w.strip_prefix("Time="))
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| format!("line {}: no Time=", j + 1))?;
        let mut beads = Vec::with_capacity(n);
        for _ in 0..n {
            let (k, line) = lines
                .next()
                .ok_or_else(|| "file ends inside a frame".to_owned())?;
            let f: Vec<&str> = line.split_whitespace().collect();
            let num = |c: usize| -> Result<f64, String> {
                f.get(c)
                    .and_then(|s| s.parse().ok())
                    .ok_or_else(|| format!("line {}: column {} is not a number", k + 1, c + 1))
            };
            let species = f
                .first()
                .and_then(|s| s.chars().next())
                .ok_or_else(|| format!("line {}: empty", k + 1))?;
            if f.len() != 8 {
                return Err(format!("line {}: expected 8 columns", k + 1));
            }
            beads.push((species, num(1)?, num(2)?, num(4)?, num(5)?, num(6)?));
        }
        frames.push(Frame { time, beads });
    }
    Ok(frames)
}

/// A [`Simulation`] that writes a frame at step 0 and every `every` steps
/// while it is stepped (wrap a world in it and run it as usual). The first
/// write error stops further frames and is kept for [`Dumping::finish`].
pub struct Dumping<'a, W: Write> {
    sim: &'a mut dyn Simulation,
    out: W,
    every: u64,
    plate_radius: f64,
    error: Option<io::Error>,
}

impl<'a, W: Write> Dumping<'a, W> {
    /// Wraps `sim`, writing its current state as the first frame; `every`
    /// is at least 1 step.
    pub fn new(sim: &'a mut dyn Simulation, out: W, every: u64) -> Self {
        let plate_radius = sim.resolved().params.plate_radius;
        let mut d = Self {
            sim,
            out,
            every: every.max(1),
            plate_radius,
            error: None,
        };
        d.frame();
        d
    }

    fn frame(&mut self) {
        if self.error.is_some() {
            return;
        }
        let beads: Vec<BeadState> = (0..self.sim.len())
            .filter_map(|i| self.sim.bead(i))
            .collect();
        if let Err(e) = write_frame(&mut self.out, self.sim.time(), self.plate_radius, &beads) {
            self.error = Some(e);
        }
    }

    /// Flushes the output; the first write error, if any.
    pub fn finish(mut self) -> io::Result<()> {
        match self.error.take() {
            Some(e) => Err(e),
            None => self.out.flush(),
        }
    }
}

impl<W: Write> Simulation for Dumping<'_, W> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        let mut left = steps;
        while left > 0 {
            let to_frame = self.every - self.sim.steps() % self.every;
            let n = left.min(to_frame);
            self.sim.run_steps(n)?;
            left -= n;
            if self.sim.steps().is_multiple_of(self.every) {
                self.frame();
            }
        }
        Ok(())
    }
    fn observe(&self) -> Observables {
        self.sim.observe()
    }
    fn intruder_distances(&self, obs: &Observables) -> Vec<f64> {
        self.sim.intruder_distances(obs)
    }
    fn resolved(&self) -> Resolved {
        self.sim.resolved()
    }
    fn steps(&self) -> u64 {
        self.sim.steps()
    }
    fn time(&self) -> f64 {
        self.sim.time()
    }
    fn len(&self) -> usize {
        self.sim.len()
    }
    fn capacity(&self) -> usize {
        self.sim.capacity()
    }
    fn scalar_name(&self) -> &'static str {
        self.sim.scalar_name()
    }
    fn state_digest(&self) -> u64 {
        self.sim.state_digest()
    }
    fn bead(&self, i: usize) -> Option<BeadState> {
        self.sim.bead(i)
    }
}

/// Steps of a dump interval of `periods` drive periods (at least 1).
pub fn dump_steps(periods: f64, period: f64, dt: f64) -> u64 {
    ((periods * period / dt).round() as u64).max(1)
}

/// The trajectory file name in a run's output directory.
pub const TRAJECTORY: &str = "trajectory.xyz";
