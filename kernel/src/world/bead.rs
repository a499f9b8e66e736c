//! The beads as an embedder gives and reads them: physical units, plate
//! frame.

/// What a bead is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A background bead: radius `d`, mass `m` of the [`Params`](crate::Params).
    Background,
    /// An intruder with its own radius and mass (physical units).
    Intruder {
        /// Radius `D`.
        radius: f64,
        /// Mass `M`.
        mass: f64,
    },
}

/// A bead to add, in physical units, plate frame (origin at the plate
/// centre).
///
/// ```
/// use swirl_kernel::{Bead, Kind, scenes::STEEL};
/// let b = Bead::intruder(1.0, 0.0, STEEL.radius, STEEL.mass).moving(0.0, 2.0);
/// assert_eq!(b.kind, Kind::Intruder { radius: STEEL.radius, mass: STEEL.mass });
/// assert_eq!(b.velocity, [0.0, 2.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bead {
    /// Position `(x, y)`.
    pub position: [f64; 2],
    /// Velocity `(v_x, v_y)`.
    pub velocity: [f64; 2],
    /// Background or intruder.
    pub kind: Kind,
}

impl Bead {
    /// A background bead at rest at `(x, y)`.
    pub fn background(x: f64, y: f64) -> Self {
        Self {
            position: [x, y],
            velocity: [0.0, 0.0],
            kind: Kind::Background,
        }
    }
    /// An intruder of radius `radius` and mass `mass` at rest at `(x, y)`.
    pub fn intruder(x: f64, y: f64, radius: f64, mass: f64) -> Self {
        Self {
            position: [x, y],
            velocity: [0.0, 0.0],
            kind: Kind::Intruder { radius, mass },
        }
    }
    /// The same bead with velocity `(vx, vy)`.
    pub fn moving(self, vx: f64, vy: f64) -> Self {
        Self {
            velocity: [vx, vy],
            ..self
        }
    }
}

/// A bead's state read back, physical units, plate frame, from
/// [`World::bead`](crate::World::bead).
///
/// ```
/// use swirl_kernel::{Bead, Params, World};
/// let mut w = World::<f64, 4>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(1.0, 2.0)).unwrap();
/// let b = w.bead(0).unwrap();
/// assert_eq!((b.position, b.radius, b.mass, b.intruder), ([1.0, 2.0], 0.3, 0.39, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeadState {
    /// Position.
    pub position: [f64; 2],
    /// Velocity.
    pub velocity: [f64; 2],
    /// Radius.
    pub radius: f64,
    /// Mass.
    pub mass: f64,
    /// `true` for intruders.
    pub intruder: bool,
}

/// The unit system of the scaled state: one length, time and mass unit in
/// physical units, from [`World::units`](crate::World::units).
///
/// ```
/// use swirl_kernel::{Params, Vec2, World, Bead};
/// let mut w = World::<f64, 4>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(0.0, 0.0).moving(3.0, 0.0)).unwrap();
/// // A scaled velocity (d per step) back to cm/s.
/// let u = w.units();
/// let v: Vec2<f64> = w.velocity(0).unwrap();
/// assert!((v.x * u.length / u.time - 3.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Units {
    /// `d`.
    pub length: f64,
    /// `dt`.
    pub time: f64,
    /// `m`.
    pub mass: f64,
}
