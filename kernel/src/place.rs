//! Initial placement: intruders where asked, background beads on a random
//! subset of a jittered hexagonal lattice.
//!
//! Random sequential insertion jams near 55 % coverage; a lattice reaches
//! the paper's ~70 % easily (a hexagonal packing of spacing `2 d (1 + g)`
//! covers `pi / (2 sqrt 3 (1 + g)²)`, 87 % at `g = 2 %`). The subset is drawn
//! by selection sampling (Knuth's Algorithm S) over the lattice sites in a
//! fixed order, so no site list is stored. Each chosen site is jittered by
//! at most `0.9 g d`, which cannot make two beads overlap.

use crate::{Bead, Error, IntruderAt, Params, Scalar, World};
use rand_core::Rng;

/// Lattice gaps tried in turn, as fractions of `2 d`.
const GAPS: [f64; 5] = [0.02, 0.01, 0.005, 0.002, 0.0005];

/// Uniform in `[0, 1)` from 53 random bits.
fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The hexagonal lattice of spacing `2 d (1 + gap)` around the plate
/// centre, restricted to sites where a bead jittered by up to `0.9 gap d`
/// stays inside the plate and clear of every intruder.
struct Lattice<'a> {
    spacing: f64,
    jitter: f64,
    free: f64,
    d: f64,
    intruders: &'a [IntruderAt],
    rows: i64,
    cols: i64,
}

impl<'a> Lattice<'a> {
    fn new(p: &Params, gap: f64, intruders: &'a [IntruderAt]) -> Self {
        let d = p.bead_radius;
        let spacing = 2.0 * d * (1.0 + gap);
        let row = spacing * libm::sqrt(3.0) / 2.0;
        let jitter = 0.9 * gap * d;
        Self {
            spacing,
            jitter,
            free: p.plate_radius - d - jitter,
            d,
            intruders,
            rows: libm::ceil(p.plate_radius / row) as i64 + 1,
            cols: libm::ceil(p.plate_radius / spacing) as i64 + 1,
        }
    }

    /// Calls `visit(x, y)` for each usable site, in a fixed order.
    fn for_each_site(&self, mut visit: impl FnMut(f64, f64)) {
        let row = self.spacing * libm::sqrt(3.0) / 2.0;
        for j in -self.rows..=self.rows {
            let shift = if j % 2 == 0 { 0.0 } else { 0.5 };
            for i in -self.cols..=self.cols {
                let (x, y) = ((i as f64 + shift) * self.spacing, j as f64 * row);
                if libm::sqrt(x * x + y * y) > self.free {
                    continue;
                }
                let clear = self.intruders.iter().all(|b| {
                    let (bx, by) = (
                        b.distance * libm::cos(b.angle),
                        b.distance * libm::sin(b.angle),
                    );
                    let (dx, dy) = (x - bx, y - by);
                    libm::sqrt(dx * dx + dy * dy) > b.radius + self.d + self.jitter
                });
                if clear {
                    visit(x, y);
                }
            }
        }
    }

    fn count(&self) -> usize {
        let mut n = 0;
        self.for_each_site(|_, _| n += 1);
        n
    }
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// A world with `intruders` placed as asked (at rest) and `background`
    /// beads at rest on a random subset of a jittered hexagonal lattice, by
    /// value (for the host; on a microcontroller prefer
    /// [`place_into`](Self::place_into)). The intruders come first (indices
    /// `0..intruders.len()`).
    ///
    /// Errors: as [`place_into`](Self::place_into).
    ///
    /// ```
    /// use swirl_kernel::{IntruderAt, Params, World};
    /// # struct Lcg(u64);
    /// # impl rand_core::TryRng for Lcg {
    /// #     type Error = core::convert::Infallible;
    /// #     fn try_next_u32(&mut self) -> Result<u32, Self::Error> { Ok((self.try_next_u64()? >> 32) as u32) }
    /// #     fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
    /// #         self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); Ok(self.0)
    /// #     }
    /// #     fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
    /// #         for b in dst { *b = self.try_next_u64()? as u8; } Ok(())
    /// #     }
    /// # }
    /// let steel = IntruderAt { distance: 5.9, angle: 0.0, ..swirl_kernel::scenes::STEEL };
    /// let w = World::<f32, 400>::place(&Params::default(), 375, &[steel], &mut Lcg(1))?;
    /// assert_eq!(w.len(), 376);
    /// assert!(w.bead(0).unwrap().intruder);
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn place<R: Rng + ?Sized>(
        params: &Params,
        background: usize,
        intruders: &[IntruderAt],
        rng: &mut R,
    ) -> Result<Self, Error> {
        let mut world = Self::empty();
        world.place_into(params, background, intruders, rng)?;
        Ok(world)
    }

    /// Sets this world up in place for `params` with `intruders` placed as
    /// asked (at rest) and `background` beads at rest on a random subset
    /// of a jittered hexagonal lattice, drawn from `rng`; the intruders
    /// come first (indices `0..intruders.len()`). The same seed gives the
    /// same beads as [`place`](Self::place). Nothing the size of the world
    /// is built on the stack.
    ///
    /// Errors: [`Error::CapacityExceeded`] if `background + intruders`
    /// exceeds `N`, and whatever [`init`](Self::init) reports, with the
    /// world unchanged; [`Error::BeadsDoNotFit`] if even the tightest
    /// lattice has too few free sites, and whatever
    /// [`add_bead`](Self::add_bead) reports for an intruder (outside the
    /// plate, overlapping another, a kind too light for the time step),
    /// with the world left empty for `params`.
    ///
    /// ```
    /// use swirl_kernel::{Error, IntruderAt, Params, World};
    /// # struct Lcg(u64);
    /// # impl rand_core::TryRng for Lcg {
    /// #     type Error = core::convert::Infallible;
    /// #     fn try_next_u32(&mut self) -> Result<u32, Self::Error> { Ok((self.try_next_u64()? >> 32) as u32) }
    /// #     fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
    /// #         self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); Ok(self.0)
    /// #     }
    /// #     fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
    /// #         for b in dst { *b = self.try_next_u64()? as u8; } Ok(())
    /// #     }
    /// # }
    /// let mut w = World::<f32, 400>::empty();
    /// let steel = IntruderAt { distance: 5.9, angle: 0.0, ..swirl_kernel::scenes::STEEL };
    /// w.place_into(&Params::default(), 375, &[steel], &mut Lcg(1))?;
    /// assert_eq!(w.len(), 376);
    /// assert_eq!(
    ///     w.place_into(&Params::default(), 400, &[steel], &mut Lcg(1)),
    ///     Err(Error::CapacityExceeded { requested: 401, capacity: 400 })
    /// );
    /// # Ok::<(), Error>(())
    /// ```
    pub fn place_into<R: Rng + ?Sized>(
        &mut self,
        params: &Params,
        background: usize,
        intruders: &[IntruderAt],
        rng: &mut R,
    ) -> Result<(), Error> {
        let total = background.saturating_add(intruders.len());
        if total > N {
            return Err(Error::CapacityExceeded {
                requested: total,
                capacity: N,
            });
        }
        self.init(params)?;
        let placed = self.place_beads(params, background, intruders, rng);
        if placed.is_err() {
            // Cannot fail: the same parameters were just accepted.
            let _ = self.init(params);
        }
        placed
    }

    /// The beads of [`place_into`](Self::place_into), added to this world
    /// just set up for `params`.
    fn place_beads<R: Rng + ?Sized>(
        &mut self,
        params: &Params,
        background: usize,
        intruders: &[IntruderAt],
        rng: &mut R,
    ) -> Result<(), Error> {
        for b in intruders {
            let (x, y) = (
                b.distance * libm::cos(b.angle),
                b.distance * libm::sin(b.angle),
            );
            self.add_bead(Bead::intruder(x, y, b.radius, b.mass))?;
        }
        let mut best = 0;
        for gap in GAPS {
            let lattice = Lattice::new(params, gap, intruders);
            let sites = lattice.count();
            best = best.max(sites);
            if sites < background {
                continue;
            }
            let (mut needed, mut remaining) = (background, sites);
            let mut result = Ok(());
            lattice.for_each_site(|x, y| {
                if needed == 0 || result.is_err() {
                    return;
                }
                let take = uniform(rng) * (remaining as f64) < needed as f64;
                remaining -= 1;
                if take {
                    needed -= 1;
                    let h = lattice.jitter * core::f64::consts::FRAC_1_SQRT_2;
                    let (jx, jy) = (
                        (2.0 * uniform(rng) - 1.0) * h,
                        (2.0 * uniform(rng) - 1.0) * h,
                    );
                    result = self.add_bead(Bead::background(x + jx, y + jy)).map(|_| ());
                }
            });
            return result;
        }
        Err(Error::BeadsDoNotFit {
            requested: background,
            fit: best,
        })
    }

    /// The same beads at the same positions in a new world, each given the
    /// velocity `velocity()` (cm/s, plate frame), in bead order: placed
    /// beads start at rest, test scenes want them moving (the golden scene
    /// builds the same in place: `golden::scene_into`).
    #[cfg(test)]
    pub(crate) fn launched(&self, mut velocity: impl FnMut() -> [f64; 2]) -> Result<Self, Error> {
        let mut world = Self::new(self.params())?;
        for b in (0..self.len()).filter_map(|i| self.bead(i)) {
            let [x, y] = b.position;
            let bead = if b.intruder {
                Bead::intruder(x, y, b.radius, b.mass)
            } else {
                Bead::background(x, y)
            };
            let [vx, vy] = velocity();
            world.add_bead(bead.moving(vx, vy))?;
        }
        Ok(world)
    }
}
