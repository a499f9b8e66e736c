//! The world exports. Slots are `0..swirl_slots()`; a status is 0 on
//! success, otherwise one of [`SETUP`], [`STEP`], [`USAGE`] with the
//! message (and the key it is about) in [`crate::message`]. No export
//! traps.

use crate::check::{InputError, check, placement_key};
use crate::input::WORLDS as WORLD_NAMES;
use crate::input::{DEFAULTS, INPUT, INTRUDER_OFFSET, INTRUDER_STRIDE, Input, KEYS, VERSION};
use crate::local::Local;
use crate::message;
use crate::slots::{
    AnyWorld, CAPACITY, MAX_INTRUDERS, OBS_LEN, OBSERVABLES, SLOTS, STATE_BYTES, ScalarCode, Slot,
    VIEWS, Views, WORLDS, WorldCode,
};
use core::mem::{offset_of, size_of};
use swirl_kernel::scenes::SCENES;

/// Status: the kernel refused the set-up (parameters, capacity, placement).
pub const SETUP: u32 = 1;
/// Status: a step failed (runaway, non-finite, deep overlap).
pub const STEP: u32 = 2;
/// Status: a call the module cannot serve (no such slot or scalar, an
/// empty slot, another input layout).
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

/// Length of the observables, in `f64`s.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_observables_len() -> u32 {
    OBS_LEN as u32
}

fn usage(what: &str) -> u32 {
    message::set(what);
    USAGE
}

/// Builds a world in `slot` from the parameter input ([`INPUT`], checked
/// by [`check`]) in scalar `scalar`, in place. On a refusal the slot is
/// left empty and the message names the key; other slots are untouched.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_create(slot: u32, scalar: u32) -> u32 {
    let Some(code) = ScalarCode::from_code(scalar) else {
        return usage("this module was built without that scalar");
    };
    let Some(input) = INPUT.with(|i| *i) else {
        return usage("the module is busy");
    };
    let c = match check(&input) {
        Ok(c) => c,
        Err(e) => {
            let (key, intruder) = e.key();
            message::set_at(e, key, intruder);
            let usage = matches!(e, InputError::Version { .. } | InputError::World { .. });
            return if usage { USAGE } else { SETUP };
        }
    };
    // Set up in place in the slot, which JavaScript hands over free: the
    // world it replaces on the page lives in another slot until this one
    // succeeds.
    let placed = WORLDS.with(|worlds| {
        let cell = worlds.get_mut(slot as usize)?;
        *cell = Slot::World(AnyWorld::empty(code), c.world);
        let Slot::World(world, _) = cell else {
            return None;
        };
        let result = world.place(
            &c.params,
            c.background,
            c.at.get(..c.intruders).unwrap_or(&[]),
            c.seed,
        );
        if result.is_err() {
            *cell = Slot::Empty;
        }
        Some(result)
    });
    match placed {
        Some(Some(Ok(()))) => {}
        Some(Some(Err(e))) => {
            let (key, intruder) = placement_key(&e, c.intruders);
            message::set_at(e, key, intruder);
            return SETUP;
        }
        _ => return usage("no such slot"),
    }
    refresh(slot)
}

/// The checkpoint buffer: [`swirl_save`] writes a world's kernel state
/// here, [`swirl_restore`] reads one (all zero at start: `.bss`).
pub static STATE: Local<[u8; STATE_BYTES]> = Local::new([0; STATE_BYTES]);

/// Address of the checkpoint buffer.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_state_ptr() -> u32 {
    STATE.as_ptr() as u32
}

/// Bytes in the checkpoint buffer.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_state_capacity() -> u32 {
    STATE_BYTES as u32
}

/// Writes the kernel state of `slot`'s world (the same bytes whichever
/// world steps it) into the checkpoint buffer; its length, or 0 with the
/// message set.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_save(slot: u32) -> u32 {
    let saved = with_world(slot, |w, _| STATE.with(|buf| w.save(buf)));
    match saved {
        Some(Some(Ok(n))) => n as u32,
        Some(Some(Err(e))) => {
            message::set(e);
            0
        }
        Some(None) => {
            usage("the module is busy");
            0
        }
        None => {
            usage("no world in that slot");
            0
        }
    }
}

/// Builds a world in `slot` in scalar `scalar`, stepped by the world
/// `world` (a code of the input's `world` key), from the first `len`
/// bytes of the checkpoint buffer. On a refusal the slot is left empty.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_restore(slot: u32, scalar: u32, world: u32, len: u32) -> u32 {
    let Some(code) = ScalarCode::from_code(scalar) else {
        return usage("this module was built without that scalar");
    };
    let Some(kind) = WorldCode::from_code(world) else {
        message::set_at(InputError::World { got: world }, "world", None);
        return USAGE;
    };
    let read = STATE.with(|buf| {
        let bytes = buf.get(..len as usize)?;
        WORLDS.with(|worlds| {
            let cell = worlds.get_mut(slot as usize)?;
            *cell = Slot::World(AnyWorld::empty(code), kind);
            let Slot::World(w, _) = cell else {
                return None;
            };
            let result = w.restore(bytes);
            if result.is_err() {
                *cell = Slot::Empty;
            }
            Some(result)
        })
    });
    match read {
        Some(Some(Some(Ok(())))) => refresh(slot),
        Some(Some(Some(Err(e)))) => {
            message::set(e);
            SETUP
        }
        _ => usage("no such slot, or a state longer than the checkpoint buffer"),
    }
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

/// Runs `f` on the world in `slot` and the kernel world that steps it;
/// `None` if the slot is empty or absent.
fn with_world<R>(slot: u32, f: impl FnOnce(&mut AnyWorld, WorldCode) -> R) -> Option<R> {
    WORLDS
        .with(|worlds| match worlds.get_mut(slot as usize)? {
            Slot::World(w, kind) => Some(f(w, *kind)),
            Slot::Empty => None,
        })
        .flatten()
}

/// Rewrites `slot`'s views from its world.
fn refresh(slot: u32) -> u32 {
    let shown = with_world(slot, |w, _| {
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
    let Some(result) = with_world(slot, |w, kind| w.run(u64::from(steps), kind)) else {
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
    with_world(slot, |w, _| w.len() as u32).unwrap_or(0)
}

/// State digest of `slot`'s world (0 if empty).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_digest(slot: u32) -> u64 {
    with_world(slot, |w, _| w.digest()).unwrap_or(0)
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

/// Address of `slot`'s observables ([`OBS_LEN`] `f64`s, named by
/// `swirl_layout`).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_observables_ptr(slot: u32) -> u32 {
    view(slot, offset_of!(Views, observables))
}

/// Address of the parameter input.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_ptr() -> u32 {
    INPUT.as_ptr() as u32
}

/// The input layout's [`VERSION`].
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_version() -> u32 {
    VERSION
}

/// Input keys, observables, scenes (presets) and the `world` key's names,
/// by `table` 0, 1, 2, 3.
fn names(table: u32) -> &'static [&'static str] {
    const KEY_NAMES: [&str; KEYS.len()] = {
        let mut n = [""; KEYS.len()];
        let mut i = 0;
        while i < KEYS.len() {
            n[i] = KEYS[i].name;
            i += 1;
        }
        n
    };
    const SCENE_NAMES: [&str; SCENES.len()] = {
        let mut n = [""; SCENES.len()];
        let mut i = 0;
        while i < SCENES.len() {
            n[i] = SCENES[i].name;
            i += 1;
        }
        n
    };
    match table {
        0 => &KEY_NAMES,
        1 => &OBSERVABLES,
        2 => &SCENE_NAMES,
        3 => &WORLD_NAMES,
        _ => &[],
    }
}

/// Entries of `table` (0 input keys, 1 observables, 2 scenes, 3 the
/// `world` key's names, by code).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_name_count(table: u32) -> u32 {
    names(table).len() as u32
}

/// Address of the name of entry `i` of `table` (UTF-8).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_name_ptr(table: u32, i: u32) -> u32 {
    names(table)
        .get(i as usize)
        .map_or(0, |n| n.as_ptr() as u32)
}

/// Length in bytes of the name of entry `i` of `table`.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_name_len(table: u32, i: u32) -> u32 {
    names(table).get(i as usize).map_or(0, |n| n.len() as u32)
}

/// Input key `i`: its byte offset (in the input, or in each intruder for
/// the intruder keys) in the low 16 bits, its type in bits 16-17 (0 f64,
/// 1 u32, 2 u64, 3 a name: a `u32` index into table 3) and bit 18 set for
/// an intruder key.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_key(i: u32) -> u32 {
    KEYS.get(i as usize).map_or(u32::MAX, |k| {
        k.offset as u32 | (k.kind as u32) << 16 | u32::from(k.per_intruder) << 18
    })
}

/// Byte offset of the first intruder in the input.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_intruder_offset() -> u32 {
    INTRUDER_OFFSET as u32
}

/// Bytes from one intruder to the next in the input.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_intruder_stride() -> u32 {
    INTRUDER_STRIDE as u32
}

/// Writes the defaults (the Fig. 1 plate without its intruder) into the
/// input.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_defaults() -> u32 {
    set_input(DEFAULTS)
}

/// Writes scene `i` ([`SCENES`], the paper's set-ups) into the input.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_input_scene(i: u32) -> u32 {
    match SCENES.get(i as usize) {
        Some(s) => set_input(Input::of(s)),
        None => usage("no such scene"),
    }
}

fn set_input(value: Input) -> u32 {
    match INPUT.with(|i| *i = value) {
        Some(()) => 0,
        None => usage("the module is busy"),
    }
}
