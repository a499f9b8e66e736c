//! Round trips, and every corruption rejected.

use super::*;
use crate::{Bead, Params, World};

fn world() -> World<f64, 16> {
    let mut w = World::<f64, 16>::new(&Params::default()).unwrap();
    w.add_bead(Bead::intruder(0.0, 0.0, 0.67, 10.04)).unwrap();
    w.add_bead(Bead::background(1.0, 0.0).moving(-20.0, 1.0))
        .unwrap();
    w.add_bead(Bead::background(-1.0, 0.3)).unwrap();
    w.run(300).unwrap();
    w
}

#[test]
fn round_trip_continues_bit_exactly() {
    let mut w = world();
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    assert_eq!(n, w.state_len());
    assert_eq!(n, state_size(3, 2));
    let mut back = World::<f64, 16>::read_state(&buf[..n]).unwrap();
    assert_eq!(back.state_digest(), w.state_digest());
    assert_eq!(back.drive_direction(), w.drive_direction());
    for _ in 0..500 {
        w.step().unwrap();
        back.step().unwrap();
    }
    assert_eq!(back.state_digest(), w.state_digest());
    assert_eq!(back.steps(), w.steps());
    // The written state of the copy is the same bytes.
    let mut again = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let m = back.write_state(&mut again).unwrap();
    let n = w.write_state(&mut buf).unwrap();
    assert_eq!(buf[..n], again[..m]);
}

#[test]
fn every_cut_and_every_flipped_bit_is_rejected() {
    let w = world();
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    for cut in 0..n {
        assert!(
            World::<f64, 16>::read_state(&buf[..cut]).is_err(),
            "cut {cut}"
        );
    }
    for byte in 0..n {
        for bit in 0..8 {
            let mut b = buf;
            b[byte] ^= 1 << bit;
            assert!(
                World::<f64, 16>::read_state(&b[..n]).is_err(),
                "{byte}.{bit}"
            );
        }
    }
}

#[test]
fn a_blown_up_state_is_not_written() {
    let mut w = world();
    w.vel[1].x = f64::NAN;
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    assert_eq!(
        w.write_state(&mut buf),
        Err(SnapshotError::Invalid { field: "velocity" })
    );
}

#[test]
fn wrong_type_capacity_or_buffer() {
    let w = world();
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    assert_eq!(
        w.write_state(&mut buf[..10]),
        Err(SnapshotError::BufferTooSmall {
            needed: w.state_len()
        })
    );
    let n = w.write_state(&mut buf).unwrap();
    assert_eq!(
        World::<f32, 16>::read_state(&buf[..n]).unwrap_err(),
        SnapshotError::ScalarMismatch { expected: "f32" }
    );
    assert_eq!(
        World::<f64, 32>::read_state(&buf[..n]).unwrap_err(),
        SnapshotError::CapacityMismatch {
            found: 16,
            expected: 32
        }
    );
    buf[4] = 9;
    assert_eq!(
        World::<f64, 16>::read_state(&buf[..n]).unwrap_err(),
        SnapshotError::UnsupportedVersion { found: 9 }
    );
    buf[0] = b'X';
    assert_eq!(
        World::<f64, 16>::read_state(&buf[..n]).unwrap_err(),
        SnapshotError::NotAState
    );
}

/// `bytes` of a version-3 state of a world with `mu_b = 0` rewritten as
/// the version-2 layout: without the 8 bytes of `mu_b` (the ninth
/// parameter, after magic, version, name and capacity), checksum redone.
fn as_version_2(bytes: &[u8]) -> ([u8; World::<f64, 16>::MAX_STATE_LEN], usize) {
    let mu_b = 4 + 2 + NAME_LEN + 4 + 8 * 8;
    assert_eq!(bytes[mu_b..mu_b + 8], 0.0f64.to_bits().to_le_bytes());
    let mut old = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let body = bytes.len() - 16;
    old[..mu_b].copy_from_slice(&bytes[..mu_b]);
    old[mu_b..body].copy_from_slice(&bytes[mu_b + 8..bytes.len() - 8]);
    old[4..6].copy_from_slice(&VERSION_WITHOUT_MU_B.to_le_bytes());
    let sum = fnv1a(&old[..body]);
    old[body..body + 8].copy_from_slice(&sum.to_le_bytes());
    (old, body + 8)
}

#[test]
fn version_2_states_read_as_no_bottom_friction_and_continue_bit_exactly() {
    let mut w = world();
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    let (old, len) = as_version_2(&buf[..n]);
    assert_eq!(len, n - 8);
    let mut back = World::<f64, 16>::read_state(&old[..len]).unwrap();
    assert_eq!(back.params(), w.params());
    assert_eq!(back.params().mu_b, 0.0);
    w.run(300).unwrap();
    back.run(300).unwrap();
    assert_eq!(back.state_digest(), w.state_digest());
    // Written again, it is a version-3 state.
    let m = back.write_state(&mut buf).unwrap();
    assert_eq!(u16::from_le_bytes([buf[4], buf[5]]), VERSION);
    assert_eq!(m, len + 8);
}

#[test]
fn bottom_friction_round_trips_bit_exactly() {
    let p = Params {
        mu_b: 7.5,
        ..Params::default()
    };
    let mut w = World::<f64, 16>::new(&p).unwrap();
    w.add_bead(Bead::intruder(0.0, 0.0, 0.67, 10.04).moving(3.0, -1.0))
        .unwrap();
    w.add_bead(Bead::background(1.0, 0.0).moving(-20.0, 1.0))
        .unwrap();
    w.run(300).unwrap();
    let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    let mut back = World::<f64, 16>::read_state(&buf[..n]).unwrap();
    assert_eq!(back.params().mu_b, 7.5);
    w.run(500).unwrap();
    back.run(500).unwrap();
    assert_eq!(back.state_digest(), w.state_digest());
}
