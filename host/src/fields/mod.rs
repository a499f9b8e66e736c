//! Coarse-grained fields of a run (`swirl run --fields-every`,
//! `docs/fields.md`): Lucy's kernel ([`lucy`]) of cutoff `c` spreads each
//! bead's area, number, mass and momentum over the plane; a square grid
//! of field points about the plate centre and one about the background
//! CM ([`grid`]) sum them over the samples; radial profiles ([`profile`])
//! and a map of the plate come from those sums; [`sampled`] takes the
//! samples as a world steps, [`write`] writes the files, [`heatmap`] the
//! pictures. Everything is in the plate frame (the kernel's frame: it
//! translates with the plate and does not rotate), velocities included.

pub(crate) mod grid;
pub(crate) mod heatmap;
pub(crate) mod lucy;
pub mod plan;
pub(crate) mod profile;
pub mod sampled;
pub mod write;

use grid::Grid;
use lucy::Lucy;
use profile::Ring;
use swirl_kernel::BeadState;

/// Field points per cutoff along a grid's side.
pub(crate) const CELLS_PER_CUTOFF: f64 = 8.0;
/// Rings per cutoff in a radial profile.
pub(crate) const RINGS_PER_CUTOFF: f64 = 4.0;
/// Cells per side at most (a grid of 1024² cells is 200 MB of sums).
pub(crate) const MAX_CELLS: usize = 1024;

/// A field set-up that cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FieldsError {
    /// The kernel's cutoff is not a positive length.
    #[error("--fields-width {0}: must be a positive length")]
    Width(f64),
    /// The grid would be too fine for the plate.
    #[error(
        "--fields-width {width}: {cells} field points per side for a plate of radius {radius} (at most {MAX_CELLS}); give a wider kernel"
    )]
    TooFine {
        /// The cutoff.
        width: f64,
        /// Cells per side it needs.
        cells: usize,
        /// The plate radius.
        radius: f64,
    },
}

/// How the fields are taken: the kernel's cutoff and the plate they cover.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    /// Lucy's cutoff `c` (length).
    pub width: f64,
    /// The plate radius `R` (length): the grids cover `|x|, |y| <= R + c`
    /// about their centres, the rings reach `R + c`.
    pub plate_radius: f64,
}

impl Spec {
    /// The default cutoff for beads of radius `a`: two bead diameters.
    pub fn default_width(a: f64) -> f64 {
        4.0 * a
    }

    /// Half the side of each grid, `R + c`.
    pub(crate) fn reach(&self) -> f64 {
        self.plate_radius + self.width
    }

    /// Ring width `c / 4`.
    pub fn ring_width(&self) -> f64 {
        self.width / RINGS_PER_CUTOFF
    }

    /// Rings of a radial profile: out to [`Spec::reach`].
    pub(crate) fn rings(&self) -> usize {
        (self.reach() / self.ring_width()).ceil() as usize
    }
}

/// The time sums of the fields about the plate centre and about the CM.
#[derive(Clone, Debug)]
pub struct Fields {
    /// The set-up.
    pub(crate) spec: Spec,
    kernel: Lucy,
    /// About the plate centre.
    pub plate: Grid,
    /// About the background beads' centre of mass.
    pub(crate) cm: Grid,
    /// Samples added.
    pub(crate) samples: u64,
}

impl Fields {
    /// Empty sums for `spec`; errors: a cutoff that is not a positive
    /// length, or one so small the grid would exceed [`MAX_CELLS`].
    pub fn new(spec: Spec) -> Result<Self, FieldsError> {
        let c = spec.width;
        if !(c.is_finite() && c > 0.0) {
            return Err(FieldsError::Width(c));
        }
        let cells = (2.0 * spec.reach() / c * CELLS_PER_CUTOFF).ceil();
        if cells.is_nan() || cells > MAX_CELLS as f64 {
            return Err(FieldsError::TooFine {
                width: c,
                cells: cells as usize,
                radius: spec.plate_radius,
            });
        }
        let cells = cells as usize;
        let spacing = 2.0 * spec.reach() / cells as f64;
        Ok(Self {
            spec,
            kernel: Lucy::new(c),
            plate: Grid::new(cells, spacing),
            cm: Grid::new(cells, spacing),
            samples: 0,
        })
    }

    /// The kernel.
    pub(crate) fn kernel(&self) -> Lucy {
        self.kernel
    }

    /// Adds one sample: every bead (intruders included), plate frame, and
    /// the background CM `cm`.
    pub fn add(&mut self, beads: &[BeadState], cm: [f64; 2]) {
        self.plate.add(beads, [0.0, 0.0], &self.kernel);
        self.cm.add(beads, cm, &self.kernel);
        self.samples += 1;
    }

    /// The time-averaged profile about the plate centre.
    pub fn radial_plate(&self) -> Vec<Ring> {
        profile::radial(
            &self.plate,
            self.samples,
            self.spec.ring_width(),
            self.spec.reach(),
        )
    }

    /// The time-averaged profile about the CM (the same rings).
    pub(crate) fn radial_cm(&self) -> Vec<Ring> {
        profile::radial(
            &self.cm,
            self.samples,
            self.spec.ring_width(),
            self.spec.reach(),
        )
    }

    /// The time-averaged map of the plate, cell by cell (`x` fastest):
    /// `(x, y, phi, n, v_x, v_y, T)`, velocities and `T` NaN without mass.
    pub fn map(&self) -> Vec<[f64; 7]> {
        let g = &self.plate;
        let k = self.samples as f64;
        let mut out = Vec::with_capacity(g.cells * g.cells);
        for j in 0..g.cells {
            for i in 0..g.cells {
                let s = g.sums()[j * g.cells + i];
                let [x, y] = g.offset(i, j);
                let per = |v: f64| if s.rho > 0.0 { v / s.rho } else { f64::NAN };
                out.push([
                    x,
                    y,
                    s.phi / k,
                    s.n / k,
                    per(s.momentum[0]),
                    per(s.momentum[1]),
                    per(0.5 * s.fluctuation),
                ]);
            }
        }
        out
    }
}
