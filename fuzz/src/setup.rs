//! Parameter sets and beads from raw fuzzer input: mostly near the paper's
//! values (so that most inputs build a world), sometimes arbitrary bits
//! (NaN, infinities, negatives, zero) so that every validation path runs.

use arbitrary::Arbitrary;
use swirl_kernel::{Bead, Params, Stiffness, TimeStep};

use crate::{real, unit};

/// Eleven raw parameter values and how to read them.
#[derive(Arbitrary, Debug, Clone)]
pub struct RawParams {
    /// Bit `i` set: field `i` takes the raw bits as an `f64`, whatever
    /// they are.
    pub wild: u16,
    /// Raw bits per field.
    pub raw: [u64; 11],
    /// Otherwise: the default times `2^(f % 13 - 6)`, nudged (for `mu_b`,
    /// whose default is 0: zero when `f % 3 == 0`, else 10 1/s so scaled).
    pub factor: [u16; 11],
    /// `k` given directly instead of by maximum overlap.
    pub direct_k: bool,
    /// `dt` given directly instead of per contact.
    pub direct_dt: bool,
}

impl RawParams {
    fn value(&self, i: usize, default: f64) -> f64 {
        if self.wild >> i & 1 == 1 {
            f64::from_bits(self.raw[i])
        } else {
            let f = self.factor[i];
            let e = i32::from(f % 13) - 6;
            default * 2f64.powi(e) * (1.0 + f64::from(f >> 4) / 8192.0)
        }
    }

    /// The parameter set.
    pub fn params(&self) -> Params {
        let p = Params::default();
        let r = p.validate().map(|r| r.stiffness).unwrap_or(1e7);
        Params {
            bead_radius: self.value(0, p.bead_radius),
            bead_mass: self.value(1, p.bead_mass),
            plate_radius: self.value(2, p.plate_radius),
            amplitude: self.value(3, p.amplitude),
            omega: self.value(4, p.omega),
            eps: if self.wild >> 5 & 1 == 1 {
                f64::from_bits(self.raw[5])
            } else {
                1.0 - unit(self.factor[5] as u32 * 65537)
            },
            mu_k: self.value(6, p.mu_k),
            mu_c: self.value(7, p.mu_c),
            mu_b: if self.wild >> 10 & 1 == 0 && self.factor[10] % 3 == 0 {
                0.0
            } else {
                self.value(10, 10.0)
            },
            stiffness: if self.direct_k {
                Stiffness::Direct(self.value(8, r))
            } else {
                Stiffness::MaxOverlap(self.value(8, 0.01))
            },
            time_step: if self.direct_dt {
                TimeStep::Direct(self.value(9, 9e-6))
            } else {
                TimeStep::PerContact(self.value(9, 50.0))
            },
        }
    }
}

/// A bead to add: where in the plate (or outside), how fast, which kind.
#[derive(Arbitrary, Debug, Clone)]
pub struct RawBead {
    /// 0: background; 1..=3: one of three intruder kinds; 4: arbitrary
    /// intruder.
    pub kind: u8,
    /// Polar position: fraction of the plate radius (up to 1.1) and angle.
    pub r: u32,
    pub angle: u32,
    /// Velocity components (physical units, log-uniform magnitudes).
    pub v: [u64; 2],
    /// Radius and mass of an arbitrary intruder, as raw bits.
    pub raw: [u64; 2],
}

/// Radius and mass factors (of `d`, `m`) of the three fixed intruder kinds.
const INTRUDERS: [(f64, f64); 3] = [(2.2, 25.0), (0.5, 0.3), (1.0, 3.0)];

impl RawBead {
    /// The bead in `params`' units.
    pub fn bead(&self, params: &Params) -> Bead {
        let (d, m) = (params.bead_radius, params.bead_mass);
        let rho = 1.1 * unit(self.r) * params.plate_radius;
        let a = unit(self.angle) * core::f64::consts::TAU;
        let (x, y) = (rho * a.cos(), rho * a.sin());
        let speed = params.amplitude * params.omega;
        let (vx, vy) = (
            speed * real(self.v[0], -20, 3),
            speed * real(self.v[1], -20, 3),
        );
        let b = match self.kind % 5 {
            0 => Bead::background(x, y),
            k @ 1..=3 => {
                let (fr, fm) = INTRUDERS[k as usize - 1];
                Bead::intruder(x, y, fr * d, fm * m)
            }
            _ => Bead::intruder(
                x,
                y,
                f64::from_bits(self.raw[0]),
                f64::from_bits(self.raw[1]),
            ),
        };
        b.moving(vx, vy)
    }
}
