//! The f64 reference stepper: the oracle the kernel is validated against.
//!
//! Written apart from the kernel on purpose: it reads the same [`Params`]
//! values and the same initial beads, and nothing else of the kernel (no
//! contact law, no scalar trait, no cell list, no damping helper). Every
//! formula is taken from `docs/physics.md`:
//!
//! - §1, unclamped linear spring-dashpot: `F = k xi + gamma xi_dot`, overlap
//!   `xi > 0`, `gamma = -2 ln(eps) sqrt(m_eff k) / sqrt(pi² + ln² eps)`,
//!   contact time `t_c = sqrt(m_eff / k) sqrt(pi² + ln² eps)`.
//! - Wall friction `f = min(mu_k m |v_t|, mu_C |F_n|)` against `v_t`.
//! - Bottom friction (§6): the drag `-mu_b m (v_lab - v_plate)` of the
//!   plate bottom, from the lab-frame velocity and the plate centre's
//!   velocity `A w (-sin w t, cos w t)`.
//! - Plate frame (docs/architecture.md): static wall, body force
//!   `m A w² (cos w t, sin w t)` with the exact `cos`/`sin` of `w t`.
//! - §4 observables.
//!
//! Physical units throughout, brute-force O(N²) pairs, velocity Verlet with
//! the dashpot and both frictions seeing the half-step velocity. Its own
//! energy ledger ([`ledger`]) accounts the same channels as the kernel's,
//! from these forces.

pub(crate) mod ledger;

pub(crate) use ledger::CHANNEL_NAMES;
use std::f64::consts::PI;
use swirl_kernel::{Params, Stiffness, TimeStep};

/// One bead of the reference: physical units, plate frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Body {
    /// Position.
    pub(crate) pos: [f64; 2],
    /// Velocity.
    pub(crate) vel: [f64; 2],
    /// Radius.
    pub(crate) radius: f64,
    /// Mass.
    pub(crate) mass: f64,
    /// `true` for intruders (excluded from the cluster observables).
    pub(crate) intruder: bool,
}

/// The constants of the model, resolved from [`Params`] by the formulas of
/// docs/physics.md §1 (not by the kernel's `Params::validate`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Constants {
    /// Normal stiffness `k`.
    pub(crate) k: f64,
    /// Time step `dt`.
    pub(crate) dt: f64,
    /// `-2 ln(eps) / sqrt(pi² + ln² eps)`: `gamma = this * sqrt(m_eff k)`.
    pub(crate) damping: f64,
    /// Viscous wall friction `mu_k` (1/time).
    pub(crate) mu_k: f64,
    /// Coulomb wall friction `mu_C`.
    pub(crate) mu_c: f64,
    /// Bottom friction `mu_b` (1/time).
    pub(crate) mu_b: f64,
    /// Plate radius `R`.
    pub(crate) plate_radius: f64,
    /// Drive amplitude `A`.
    pub(crate) amplitude: f64,
    /// Drive angular frequency `w`.
    pub(crate) omega: f64,
}

impl Constants {
    /// `k` from the stiffness choice (`k = m (A w / (frac d))²` for a
    /// maximum overlap), `dt` from the time-step choice (`t_c / n` with the
    /// contact time of two background beads, `m_eff = m / 2`).
    pub(crate) fn new(p: &Params) -> Self {
        let k = match p.stiffness {
            Stiffness::Direct(k) => k,
            Stiffness::MaxOverlap(frac) => {
                let v = p.amplitude * p.omega / (frac * p.bead_radius);
                p.bead_mass * v * v
            }
        };
        let ln = p.eps.ln();
        let root = (PI * PI + ln * ln).sqrt();
        let dt = match p.time_step {
            TimeStep::Direct(dt) => dt,
            TimeStep::PerContact(n) => (0.5 * p.bead_mass / k).sqrt() * root / n,
        };
        Self {
            k,
            dt,
            damping: -2.0 * ln / root,
            mu_k: p.mu_k,
            mu_c: p.mu_c,
            mu_b: p.mu_b,
            plate_radius: p.plate_radius,
            amplitude: p.amplitude,
            omega: p.omega,
        }
    }

    /// Dashpot coefficient for reduced mass `m_eff`.
    pub(crate) fn gamma(&self, m_eff: f64) -> f64 {
        self.damping * (m_eff * self.k).sqrt()
    }
}

/// What a contact is with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Partner {
    /// Another bead.
    Bead(usize),
    /// The plate wall.
    Wall,
}

/// One contact: the force on bead `i` (physical units) and the overlap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Contact {
    /// The bead the force acts on.
    pub(crate) i: usize,
    /// The other body (the force on a partner bead is the negation).
    pub(crate) partner: Partner,
    /// Overlap `xi > 0`.
    pub(crate) overlap: f64,
    /// Force on `i`.
    pub(crate) force: [f64; 2],
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn scale(a: [f64; 2], s: f64) -> [f64; 2] {
    [a[0] * s, a[1] * s]
}

/// The collective quantities of docs/physics.md §4 (plate frame, physical units;
/// background beads only).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Snapshot {
    /// Distance of the CM from the plate centre.
    pub(crate) r_cm: f64,
    /// Phase lag `w t - atan2(y_cm, x_cm)`, radians, in (-pi, pi].
    pub(crate) theta: f64,
    /// Spin `L / I` about the CM relative to the CM motion.
    pub(crate) spin: f64,
    /// `½ (sum m) |v_cm|²`.
    pub(crate) e_cm: f64,
}

/// The reference system: beads, constants, time.
#[derive(Clone, Debug)]
pub(crate) struct Reference {
    /// Model constants.
    pub(crate) constants: Constants,
    /// The beads.
    pub(crate) beads: Vec<Body>,
    /// Accelerations at the current state.
    acc: Vec<[f64; 2]>,
    /// Steps taken.
    steps: u64,
}

impl Reference {
    /// The reference at time zero with the given beads.
    pub(crate) fn new(params: &Params, beads: Vec<Body>) -> Self {
        let mut r = Self {
            constants: Constants::new(params),
            beads,
            acc: Vec::new(),
            steps: 0,
        };
        r.acc = r.accelerations();
        r
    }

    /// The same system with its clock at `steps` time steps (drive phase
    /// `w steps dt`), e.g. to continue from a kernel state.
    pub(crate) fn at_step(mut self, steps: u64) -> Self {
        self.steps = steps;
        self.acc = self.accelerations();
        self
    }

    /// Simulated time `steps * dt`.
    pub(crate) fn time(&self) -> f64 {
        self.steps as f64 * self.constants.dt
    }

    /// Steps taken.
    pub(crate) fn steps(&self) -> u64 {
        self.steps
    }

    /// Every contact at the current state, brute force over all pairs.
    pub(crate) fn contacts(&self) -> Vec<Contact> {
        let c = &self.constants;
        let mut out = Vec::new();
        for (i, a) in self.beads.iter().enumerate() {
            for (j, b) in self.beads.iter().enumerate().skip(i + 1) {
                let delta = [a.pos[0] - b.pos[0], a.pos[1] - b.pos[1]];
                let reach = a.radius + b.radius;
                let dist2 = dot(delta, delta);
                if dist2 >= reach * reach {
                    continue;
                }
                let dist = dist2.sqrt();
                let overlap = reach - dist;
                let n = if dist > 0.0 {
                    scale(delta, 1.0 / dist)
                } else {
                    [1.0, 0.0]
                };
                let rel = [a.vel[0] - b.vel[0], a.vel[1] - b.vel[1]];
                let rate = -dot(rel, n);
                let m_eff = a.mass * b.mass / (a.mass + b.mass);
                let f = c.k * overlap + c.gamma(m_eff) * rate;
                out.push(Contact {
                    i,
                    partner: Partner::Bead(j),
                    overlap,
                    force: scale(n, f),
                });
            }
            let dist = dot(a.pos, a.pos).sqrt();
            let overlap = dist - (c.plate_radius - a.radius);
            if overlap > 0.0 {
                let n = scale(a.pos, 1.0 / dist);
                let v_n = dot(a.vel, n);
                let f_n = c.k * overlap + c.gamma(a.mass) * v_n;
                let v_t = [a.vel[0] - v_n * n[0], a.vel[1] - v_n * n[1]];
                let speed = dot(v_t, v_t).sqrt();
                let friction = if speed > 0.0 {
                    let f = (c.mu_k * a.mass * speed).min(c.mu_c * f_n.abs());
                    scale(v_t, -f / speed)
                } else {
                    [0.0, 0.0]
                };
                out.push(Contact {
                    i,
                    partner: Partner::Wall,
                    overlap,
                    force: [friction[0] - f_n * n[0], friction[1] - f_n * n[1]],
                });
            }
        }
        out
    }

    /// Body acceleration `A w² (cos w t, sin w t)` at the current time.
    pub(crate) fn drive(&self) -> [f64; 2] {
        let c = &self.constants;
        let phase = c.omega * self.time();
        let g = c.amplitude * c.omega * c.omega;
        [g * phase.cos(), g * phase.sin()]
    }

    /// Velocity of the plate centre, `d/dt A (cos w t, sin w t)`, at the
    /// current time.
    pub(crate) fn plate_velocity(&self) -> [f64; 2] {
        let c = &self.constants;
        let phase = c.omega * self.time();
        let speed = c.amplitude * c.omega;
        [-speed * phase.sin(), speed * phase.cos()]
    }

    /// The bottom friction on every bead, `-mu_b m (v_lab - v_plate)`:
    /// the bead's lab-frame velocity is its plate-frame one plus the
    /// plate's, so the slip on the bottom is what is left after taking the
    /// plate's off again.
    pub(crate) fn bottom_friction(&self) -> Vec<[f64; 2]> {
        let mu_b = self.constants.mu_b;
        let plate = self.plate_velocity();
        self.beads
            .iter()
            .map(|b| {
                let lab = [b.vel[0] + plate[0], b.vel[1] + plate[1]];
                let slip = [lab[0] - plate[0], lab[1] - plate[1]];
                scale(slip, -mu_b * b.mass)
            })
            .collect()
    }

    /// Accelerations (contact forces and bottom friction over mass, plus
    /// the drive) of every bead.
    pub(crate) fn accelerations(&self) -> Vec<[f64; 2]> {
        let mut force = if self.constants.mu_b > 0.0 {
            self.bottom_friction()
        } else {
            vec![[0.0, 0.0]; self.beads.len()]
        };
        for c in self.contacts() {
            force[c.i][0] += c.force[0];
            force[c.i][1] += c.force[1];
            if let Partner::Bead(j) = c.partner {
                force[j][0] -= c.force[0];
                force[j][1] -= c.force[1];
            }
        }
        let g = self.drive();
        force
            .iter()
            .zip(&self.beads)
            .map(|(f, b)| [f[0] / b.mass + g[0], f[1] / b.mass + g[1]])
            .collect()
    }

    /// One velocity-Verlet step: half kick, drift, forces at the new
    /// positions with the half-step velocities, half kick.
    pub(crate) fn step(&mut self) {
        self.step_then(|_| {});
    }

    /// [`step`](Self::step), calling `at_forces` on the state the new
    /// forces are evaluated at (new positions, half-step velocities).
    fn step_then(&mut self, at_forces: impl FnOnce(&Self)) {
        let h = 0.5 * self.constants.dt;
        for (b, a) in self.beads.iter_mut().zip(&self.acc) {
            b.vel = [b.vel[0] + h * a[0], b.vel[1] + h * a[1]];
            b.pos = [b.pos[0] + 2.0 * h * b.vel[0], b.pos[1] + 2.0 * h * b.vel[1]];
        }
        self.steps += 1;
        self.acc = self.accelerations();
        at_forces(self);
        for (b, a) in self.beads.iter_mut().zip(&self.acc) {
            b.vel = [b.vel[0] + h * a[0], b.vel[1] + h * a[1]];
        }
    }

    /// The §4 observables of the background beads.
    pub(crate) fn observe(&self) -> Snapshot {
        let bg: Vec<&Body> = self.beads.iter().filter(|b| !b.intruder).collect();
        if bg.is_empty() {
            return Snapshot::default();
        }
        let mass: f64 = bg.iter().map(|b| b.mass).sum();
        let mean = |f: &dyn Fn(&Body) -> [f64; 2]| {
            let s = bg.iter().fold([0.0, 0.0], |s, b| {
                let v = f(b);
                [s[0] + b.mass * v[0], s[1] + b.mass * v[1]]
            });
            scale(s, 1.0 / mass)
        };
        let cm = mean(&|b| b.pos);
        let v_cm = mean(&|b| b.vel);
        let (mut l, mut inertia) = (0.0, 0.0);
        for b in &bg {
            let r = [b.pos[0] - cm[0], b.pos[1] - cm[1]];
            let u = [b.vel[0] - v_cm[0], b.vel[1] - v_cm[1]];
            l += b.mass * (r[0] * u[1] - r[1] * u[0]);
            inertia += b.mass * dot(r, r);
        }
        let lag = self.constants.omega * self.time() - cm[1].atan2(cm[0]);
        let mut theta = lag.rem_euclid(2.0 * PI);
        if theta > PI {
            theta -= 2.0 * PI;
        }
        Snapshot {
            r_cm: dot(cm, cm).sqrt(),
            theta,
            spin: if inertia > 0.0 { l / inertia } else { 0.0 },
            e_cm: 0.5 * mass * dot(v_cm, v_cm),
        }
    }
}

#[cfg(test)]
mod tests;
