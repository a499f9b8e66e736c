//! # swirl-kernel
//!
//! A `#![no_std]`, allocation-free discrete-element kernel of the
//! *horizontal Brazil nut effect*: 2D beads in a circular plate whose centre
//! moves on a circle (a swirling drive), with linear spring-dashpot contacts
//! and wall friction `min(mu_k m |v_t|, mu_C |F_n|)`.
//!
//! - [`Params`] holds the physics in physical units and validates it.
//! - [`World<S, N>`] holds up to `N` beads in scalar type `S` ([`Scalar`]:
//!   `f32`, `f64`, and with feature `fixed` the fixed-point `Fixed` =
//!   `Q16_48` and `Q32_32`), steps them ([`World::step`]) and measures them
//!   ([`World::observe`]).
//! - [`golden`] is the golden-digest scene that proves the step gives the
//!   same bits on every target.
//! - [`contact`] has the contact laws as pure functions.
//!
//! ```
//! use swirl_kernel::{Bead, Params, World};
//! let mut world = World::<f32, 64>::new(&Params::default())?;
//! world.add_bead(Bead::background(0.0, 0.0))?;
//! world.run(1000).map_err(|_| swirl_kernel::Error::OutsidePlate { bead: 0 })?;
//! let obs = world.observe();
//! assert!(obs.r_cm > 0.0); // the drive pushed it off centre
//! # Ok::<(), swirl_kernel::Error>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod contact;
pub mod drive;
mod error;
#[cfg(feature = "fault-injection")]
pub mod fault;
#[cfg(feature = "fixed")]
mod fixed;
pub mod golden;
pub mod grid;
mod observe;
mod overlap;
pub mod params;
mod place;
mod scalar;
pub mod snapshot;
mod vec2;
mod world;

#[cfg(feature = "fixed")]
pub use self::fixed::{Fixed, Fx, Q16_48, Q32_32};
pub use error::{Error, StepError};
pub use observe::Observables;
pub use params::{MAX_SPECIES, Params, Resolved, Stiffness, TimeStep};
pub use place::IntruderAt;
pub use scalar::Scalar;
pub use vec2::Vec2;
pub use world::{Bead, BeadState, Kind, RUNAWAY_DISPLACEMENT, Units, World};

/// With feature `defmt`, the types a firmware logs implement
/// `defmt::Format` (checked at compile time).
#[cfg(feature = "defmt")]
const _: () = {
    const fn format<T: defmt::Format>() {}
    format::<Error>();
    format::<StepError>();
    format::<snapshot::SnapshotError>();
    format::<Params>();
    format::<Resolved>();
    format::<Observables>();
};

/// The README's code examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;

/// The crate README's code examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct CrateReadmeDoctests;
