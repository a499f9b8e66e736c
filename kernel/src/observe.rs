//! Observables of docs/physics.md §4, computed from the state without
//! allocation, in `f64` and physical units (plate frame).
//!
//! These are diagnostics, not part of the step: they convert the scaled
//! state to `f64` whatever the scalar type.

use crate::{Scalar, World};

/// One snapshot of the cluster's collective quantities (physical units,
/// plate frame; definitions in `docs/physics.md` §4), from
/// [`World::observe`].
///
/// ```
/// use swirl_kernel::{Bead, Params, World};
/// let mut w = World::<f64, 4>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(2.0, 0.0).moving(0.0, 1.0)).unwrap();
/// let o = w.observe();
/// assert_eq!((o.cm, o.r_cm), ([2.0, 0.0], 2.0));
/// assert_eq!(o.cm_velocity, [0.0, 1.0]);
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Observables {
    /// Simulated time.
    pub time: f64,
    /// Centre of mass of the background beads (intruders excluded).
    pub cm: [f64; 2],
    /// Velocity of that centre of mass.
    pub cm_velocity: [f64; 2],
    /// `|cm|`: distance of the CM from the plate centre.
    pub r_cm: f64,
    /// Phase lag `theta` in degrees, in (-180, 180]: how far the CM
    /// direction lags the drive direction (positive when lagging).
    pub theta_deg: f64,
    /// Cluster spin `w_s = L / I` about the CM relative to the CM motion
    /// (rad per time unit; positive counter-clockwise like the drive).
    pub spin: f64,
    /// `E_CM = ½ (sum m) |v_cm|²`.
    pub e_cm: f64,
    /// `<v_r>`: mean over background beads of `(r . v) / |r|`.
    pub v_r_mean: f64,
    /// Total kinetic energy of all beads, intruders included.
    pub kinetic_energy: f64,
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// The observables of the current state.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f32, 4>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(1.0, 0.0).moving(0.0, 2.0)).unwrap();
    /// w.add_bead(Bead::background(-1.0, 0.0).moving(0.0, -2.0)).unwrap();
    /// let o = w.observe();
    /// assert!(o.r_cm.abs() < 1e-6);
    /// assert!((o.spin - 2.0).abs() < 1e-5); // L / I = (2 m 1 2) / (2 m 1²)
    /// ```
    pub fn observe(&self) -> Observables {
        let m = self.units().mass;
        let (mut n, mut sx, mut sy, mut svx, mut svy, mut vr, mut ke) =
            (0usize, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for b in (0..self.len()).filter_map(|i| self.bead(i)) {
            let [x, y] = b.position;
            let [vx, vy] = b.velocity;
            ke += 0.5 * b.mass * (vx * vx + vy * vy);
            if b.intruder {
                continue;
            }
            n += 1;
            sx += x;
            sy += y;
            svx += vx;
            svy += vy;
            let r = libm::sqrt(x * x + y * y);
            if r > 0.0 {
                vr += (x * vx + y * vy) / r;
            }
        }
        let mut o = Observables {
            time: self.time(),
            kinetic_energy: ke,
            ..Observables::default()
        };
        if n == 0 {
            return o;
        }
        let inv = 1.0 / n as f64;
        let (cx, cy, cvx, cvy) = (sx * inv, sy * inv, svx * inv, svy * inv);
        let (mut l, mut inertia) = (0.0, 0.0);
        for b in (0..self.len()).filter_map(|i| self.bead(i)) {
            if b.intruder {
                continue;
            }
            let (rx, ry) = (b.position[0] - cx, b.position[1] - cy);
            let (ux, uy) = (b.velocity[0] - cvx, b.velocity[1] - cvy);
            l += rx * uy - ry * ux;
            inertia += rx * rx + ry * ry;
        }
        let [ux, uy] = self.drive_direction();
        let mut theta = libm::atan2(cx * uy - cy * ux, cx * ux + cy * uy).to_degrees();
        if theta <= -180.0 {
            theta = 180.0;
        }
        o.cm = [cx, cy];
        o.cm_velocity = [cvx, cvy];
        o.r_cm = libm::sqrt(cx * cx + cy * cy);
        o.theta_deg = theta;
        o.spin = if inertia > 0.0 { l / inertia } else { 0.0 };
        o.e_cm = 0.5 * n as f64 * m * (cvx * cvx + cvy * cvy);
        o.v_r_mean = vr * inv;
        o
    }

    /// `(index, |r_intruder - r_cm|)` for every intruder, with the CM of
    /// `obs` (from [`World::observe`] on the same state).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f64, 4>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(-2.0, 0.0)).unwrap();
    /// w.add_bead(Bead::intruder(3.0, 0.0, swirl_kernel::scenes::STEEL.radius, swirl_kernel::scenes::STEEL.mass)).unwrap();
    /// let obs = w.observe(); // the background beads' CM, at (-2, 0)
    /// let d: Vec<(usize, f64)> = w.intruder_distances(&obs).collect();
    /// assert_eq!(d, [(1, 5.0)]);
    /// ```
    pub fn intruder_distances<'a>(
        &'a self,
        obs: &'a Observables,
    ) -> impl Iterator<Item = (usize, f64)> + 'a {
        (0..self.len()).filter_map(move |i| {
            let b = self.bead(i)?;
            if !b.intruder {
                return None;
            }
            let (dx, dy) = (b.position[0] - obs.cm[0], b.position[1] - obs.cm[1]);
            Some((i, libm::sqrt(dx * dx + dy * dy)))
        })
    }
}
