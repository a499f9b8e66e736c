//! # swirl-kernel
//!
//! A `#![no_std]`, allocation-free discrete-element kernel of the
//! *horizontal Brazil nut effect*: 2D beads in a circular plate whose centre
//! moves on a circle (a swirling drive), with linear spring-dashpot contacts
//! and wall friction `min(mu_k m |v_t|, mu_C |F_n|)`. The model, its units
//! and the observables are defined in the repository's `docs/physics.md`.
//!
//! ```
//! use swirl_kernel::{Bead, Error, Params, StepError, World};
//!
//! /// A bad set-up or a failed step, each kept as the kernel reported it.
//! #[derive(Debug)]
//! enum Failure {
//!     SetUp(Error),
//!     Step(StepError),
//! }
//!
//! fn drift_of_one_bead() -> Result<f64, Failure> {
//!     let mut world = World::<f32, 64>::new(&Params::default()).map_err(Failure::SetUp)?;
//!     world.add_bead(Bead::background(0.0, 0.0)).map_err(Failure::SetUp)?;
//!     world.run(1000).map_err(Failure::Step)?;
//!     Ok(world.observe().r_cm)
//! }
//!
//! let r_cm = drift_of_one_bead().unwrap();
//! assert!(r_cm > 0.0); // the drive pushed it off centre
//! ```
//!
//! ## The public API
//!
//! Set-up, in physical units:
//! - [`Params`] (with [`Stiffness`], [`TimeStep`]) and
//!   [`Params::validate`] giving [`Resolved`]; [`MAX_SPECIES`] kinds of
//!   bead per world.
//! - [`Bead`] (with [`Kind`]) to add one bead, [`IntruderAt`] to place
//!   intruders among a random packing.
//!
//! The world, [`World<S, N>`]: up to `N` beads in scalar type `S`.
//! - Built in place ([`World::empty`] is `const`, for a `static`):
//!   [`World::init`], [`World::place_into`], [`World::read_state_into`];
//!   or by value: [`World::new`], [`World::place`], [`World::read_state`].
//! - Filled and stepped: [`World::add_bead`], [`World::step`],
//!   [`World::run`].
//! - Read: [`World::observe`] ([`Observables`]), [`World::bead`]
//!   ([`BeadState`]), [`World::positions`], [`World::velocities`],
//!   [`World::state_digest`], [`World::units`] ([`Units`]), and the
//!   validation accessors ([`World::acceleration`],
//!   [`World::for_each_contact`], ...).
//! - Saved and restored bit for bit: [`World::write_state`],
//!   [`World::MAX_STATE_LEN`], [`snapshot`].
//! - With a neighbour list of `P` pairs, stepped to the same bits, faster
//!   in dense scenes: [`PairListWorld<S, N, P>`].
//!
//! Errors, all `Copy`, with a one-line `Display`: [`Error`] (set-up),
//! [`StepError`] (a step), [`snapshot::SnapshotError`] (a state).
//!
//! Scalars, [`Scalar`] (sealed): `f32`, `f64`, and with feature `fixed`
//! `Fixed` = `Q16_48` and `Q32_32` (`Fx`); [`Vec2`] is the step's vector.
//!
//! Modules: [`contact`] (the contact laws as pure functions), [`golden`]
//! (the golden-digest scene every port reproduces, and the portable
//! [`golden::SplitMix64`]), [`params`] (the set-up formulas and bounds),
//! [`scenes`] (the paper's set-ups and the defaults, `const`),
//! [`snapshot`] (the state layout), and with feature `fault-injection`
//! `fault` (deliberate defects, tests only). The module `grid` is exported
//! for the fuzz targets only and is not part of the API.
//!
//! Features: `fixed` (fixed-point scalars), `defmt` (`defmt::Format` for
//! the errors, [`Params`], [`Resolved`] and [`Observables`]),
//! `fault-injection` (tests only). None is on by default.
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod contact;
mod drive;
mod error;
#[cfg(feature = "fault-injection")]
pub mod fault;
#[cfg(feature = "fixed")]
mod fixed;
pub mod golden;
#[doc(hidden)]
pub mod grid;
mod observe;
mod overlap;
pub mod params;
mod place;
mod scalar;
pub mod scenes;
pub mod snapshot;
mod vec2;
mod world;

#[cfg(feature = "fixed")]
pub use self::fixed::{Fixed, Fx, Q16_48, Q32_32};
pub use error::{Error, StepError};
pub use observe::Observables;
pub use params::{IntruderAt, MAX_SPECIES, Params, Resolved, Stiffness, TimeStep};
pub use scalar::Scalar;
pub use vec2::Vec2;
pub use world::{
    ArrayMemory, Bead, BeadState, CHANNELS, Channel, EnergyLedger, EnergyTotals, InOrder, Job,
    Kind, ListMemory, ListParts, PairListWorld, RUNAWAY_DISPLACEMENT, Spread, SpreadWorld, Units,
    World,
};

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

/// The crate README's code examples, compiled and run as doctests (they
/// use `Fixed`, so with the `fixed` feature, as `cargo test --workspace` has it).
#[cfg(all(doctest, feature = "fixed"))]
#[doc = include_str!("../README.md")]
struct CrateReadmeDoctests;
