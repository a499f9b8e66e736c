//! The world exports. Slots are `0..swirl_slots()`; a status is 0 on
//! success, otherwise one of [`SETUP`], [`STEP`], [`USAGE`] with the
//! message in [`crate::message`]. No export traps.

use crate::message;
use crate::slots::{
    AnyWorld, CAPACITY, INPUT, INPUT_LEN, MAX_INTRUDERS, OBS_LEN, SLOTS, ScalarCode, Slot, VIEWS,
    Views, WORLDS, decode,
};
use core::mem::{offset_of, size_of};

/// Status: the kernel refused the set-up (parameters, capacity, placement).
pub const SETUP: u32 = 1;
/// Status: a step failed (runaway, non-finite, deep overlap).
pub const STEP: u32 = 2;
/// Status: a call the module cannot serve (no such slot or scalar, an
/// empty slot, too many intruders).
pub const USAGE: u32 = 3;

/// Beads per world.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_capacity() -> u32 {
    CAPACITY as u32
}

/// Worlds that can exist at once.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_slots() -> u32 {
    SLOTS as u32
}

/// Intruders per world.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_max_intruders() -> u32 {
    MAX_INTRUDERS as u32
}

/// 1 if scalar `code` (0 f32, 1 f64, 2 I16F48, 3 I32F32) is compiled in.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_has_scalar(code: u32) -> u32 {
    u32::from(ScalarCode::from_code(code).is_some())
}

/// Address of the parameter input ([`INPUT_LEN`] `f64`s).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_ptr() -> u32 {
    INPUT.as_ptr() as u32
}

/// Length of the parameter input, in `f64`s.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_len() -> u32 {
    INPUT_LEN as u32
}

/// Length of the observables, in `f64`s.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_observables_len() -> u32 {
    OBS_LEN as u32
}

fn usage(what: &str) -> u32 {
    message::set(what);
    USAGE
}

/// Builds a world in `slot` from the parameter input: `background` beads
/// and the first `intruders` intruders, placed from `seed`, in scalar
/// `scalar`, in place. On a set-up error the slot is left empty; other
/// slots are untouched.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_create(
    slot: u32,
    scalar: u32,
    background: u32,
    intruders: u32,
    seed: u64,
) -> u32 {
    let Some(code) = ScalarCode::from_code(scalar) else {
        return usage("this module was built without that scalar");
    };
    let k = intruders as usize;
    if k > MAX_INTRUDERS {
        return usage("more intruders than the module holds (4)");
    }
    let Some(input) = INPUT.with(|i| *i) else {
        return usage("the module is busy");
    };
    let (params, at) = decode(&input, k);
    // Set up in place in the slot, which JavaScript hands over free: the
    // world it replaces on the page lives in another slot until this one
    // succeeds.
    let placed = WORLDS.with(|worlds| {
        let cell = worlds.get_mut(slot as usize)?;
        *cell = Slot::World(AnyWorld::empty(code));
        let Slot::World(world) = cell else {
            return None;
        };
        let result = world.place(
            &params,
            background as usize,
            at.get(..k).unwrap_or(&[]),
            seed,
        );
        if result.is_err() {
            *cell = Slot::Empty;
        }
        Some(result)
    });
    match placed {
        Some(Some(Ok(()))) => {}
        Some(Some(Err(e))) => {
            message::set(e);
            return SETUP;
        }
        _ => return usage("no such slot"),
    }
    refresh(slot)
}

/// Empties `slot`.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_free(slot: u32) {
    WORLDS.with(|worlds| {
        if let Some(cell) = worlds.get_mut(slot as usize) {
            *cell = Slot::Empty;
        }
    });
}

/// Runs `f` on the world in `slot`; `None` if the slot is empty or absent.
fn with_world<R>(slot: u32, f: impl FnOnce(&mut AnyWorld) -> R) -> Option<R> {
    WORLDS
        .with(|worlds| match worlds.get_mut(slot as usize)? {
            Slot::World(w) => Some(f(w)),
            Slot::Empty => None,
        })
        .flatten()
}

/// Rewrites `slot`'s views from its world.
fn refresh(slot: u32) -> u32 {
    let shown = with_world(slot, |w| {
        VIEWS.with(|views| views.get_mut(slot as usize).map(|v| w.show(v)))
    });
    match shown {
        Some(Some(Some(()))) => 0,
        _ => usage("no world in that slot"),
    }
}

/// Steps the world in `slot` `steps` times and updates its views (also
/// after a failed step: they show the state the kernel stopped in).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_step(slot: u32, steps: u32) -> u32 {
    let Some(result) = with_world(slot, |w| w.run(u64::from(steps))) else {
        return usage("no world in that slot");
    };
    let shown = refresh(slot);
    match result {
        Ok(()) => shown,
        Err(e) => {
            message::set(e);
            STEP
        }
    }
}

/// Beads in `slot`'s world (0 if empty).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_len(slot: u32) -> u32 {
    with_world(slot, |w| w.len() as u32).unwrap_or(0)
}

/// State digest of `slot`'s world (0 if empty).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_digest(slot: u32) -> u64 {
    with_world(slot, |w| w.digest()).unwrap_or(0)
}

/// Address of field `offset` of `slot`'s views (0 past the last slot).
fn view(slot: u32, offset: usize) -> u32 {
    if slot as usize >= SLOTS {
        return 0;
    }
    (VIEWS.as_ptr() as usize + slot as usize * size_of::<Views>() + offset) as u32
}

/// Address of `slot`'s positions: `x, y` per bead, `f32`, cm, plate frame.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_positions_ptr(slot: u32) -> u32 {
    view(slot, offset_of!(Views, positions))
}

/// Address of `slot`'s radii: one `f32` per bead, cm.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_radii_ptr(slot: u32) -> u32 {
    view(slot, offset_of!(Views, radii))
}

/// Address of `slot`'s species: one byte per bead, 1 = intruder.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_species_ptr(slot: u32) -> u32 {
    view(slot, offset_of!(Views, species))
}

/// Address of `slot`'s observables ([`OBS_LEN`] `f64`s).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_observables_ptr(slot: u32) -> u32 {
    view(slot, offset_of!(Views, observables))
}
