//! Snapshots (`World::read_state`) from damaged bytes: a state written by a
//! small world, then bits flipped, bytes cut or appended, and (so that the
//! parser behind the checksum is reached) the checksum recomputed or not.
//!
//! Invariants: reading never panics; damage with the old checksum is
//! refused; a state that reads back writes back to the same bytes, and
//! steps without panicking.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::finite;
use swirl_fuzz::setup::{RawBead, RawParams};
use swirl_kernel::snapshot::fnv1a;
use swirl_kernel::{Q16_48, Q32_32, Scalar, World};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    params: RawParams,
    beads: Vec<RawBead>,
    steps: u8,
    flips: Vec<(u16, u8)>,
    cut: Option<u16>,
    append: Vec<u8>,
    fix_checksum: bool,
}

const N: usize = 8;

fn check<S: Scalar>(inp: &Input) {
    let params = inp.params.params();
    let Ok(mut world) = World::<S, N>::new(&params) else {
        return;
    };
    for b in &inp.beads {
        let _ = world.add_bead(b.bead(&params));
    }
    let _ = world.run(u64::from(inp.steps % 16));
    let mut bytes = vec![0u8; World::<S, N>::MAX_STATE_LEN];
    let written = world.write_state(&mut bytes);
    if !finite(&world) {
        assert!(written.is_err(), "a blown-up state was written");
        return;
    }
    let n = written.expect("MAX_STATE_LEN suffices for a finite state");
    bytes.truncate(n);
    let original = bytes.clone();
    for &(at, mask) in &inp.flips {
        let i = at as usize % n;
        bytes[i] ^= mask;
    }
    if let Some(cut) = inp.cut {
        bytes.truncate(cut as usize % (n + 1));
    }
    bytes.extend_from_slice(&inp.append);
    if inp.fix_checksum && bytes.len() >= 8 {
        let body = bytes.len() - 8;
        let sum = fnv1a(&bytes[..body]);
        bytes[body..].copy_from_slice(&sum.to_le_bytes());
    }
    let result = World::<S, N>::read_state(&bytes);
    if bytes == original {
        assert!(result.is_ok(), "an undamaged state was refused: {result:?}");
    } else if !inp.fix_checksum {
        assert!(result.is_err(), "damage passed the checksum");
    }
    let Ok(mut back) = result else { return };
    let mut again = vec![0u8; World::<S, N>::MAX_STATE_LEN];
    let m = back
        .write_state(&mut again)
        .expect("MAX_STATE_LEN suffices");
    assert_eq!(
        &again[..m],
        &bytes[..],
        "state read back writes different bytes"
    );
    let _ = back.run(4);
    let _ = back.observe();
}

fuzz_target!(|inp: Input| {
    match inp.scalar % 4 {
        0 => check::<f32>(&inp),
        1 => check::<f64>(&inp),
        2 => check::<Q16_48>(&inp),
        _ => check::<Q32_32>(&inp),
    }
});
