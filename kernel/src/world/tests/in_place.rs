//! Tests of the worlds set up in place: the same bits as the by-value
//! constructors, from any earlier state, and what an error leaves behind.

use crate::World;
use crate::golden::SplitMix64;
use crate::snapshot::SnapshotError;
use crate::{Bead, Error, IntruderAt, Params, Scalar};

const N: usize = 128;
const STEEL: IntruderAt = IntruderAt {
    radius: 0.67,
    mass: 10.04,
    distance: 2.0,
    angle: 0.5,
};

fn params() -> Params {
    Params {
        plate_radius: 4.0,
        ..Params::default()
    }
}

/// The state bytes of `w`.
fn state<S: Scalar>(w: &World<S, N>) -> ([u8; World::<f64, N>::MAX_STATE_LEN], usize) {
    let mut buf = [0u8; World::<f64, N>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    (buf, n)
}

/// A world that has been used: other parameters, beads, steps, a fault of
/// the contact search if compiled in.
fn used<S: Scalar>() -> World<S, N> {
    let mut w = World::<S, N>::new(&Params::default()).unwrap();
    w.add_bead(Bead::intruder(1.0, 0.0, 0.5, 3.0)).unwrap();
    w.add_bead(Bead::background(-1.0, 0.0).moving(5.0, 0.0))
        .unwrap();
    w.run(100).unwrap();
    w
}

fn same_as_by_value<S: Scalar>() {
    let p = params();
    let by_value = World::<S, N>::place(&p, 60, &[STEEL], &mut SplitMix64::new(3)).unwrap();
    for mut w in [World::<S, N>::empty(), used::<S>()] {
        w.place_into(&p, 60, &[STEEL], &mut SplitMix64::new(3))
            .unwrap();
        let (a, b) = (state(&w), state(&by_value));
        assert_eq!(a.0[..a.1], b.0[..b.1], "{}", S::NAME);
        let mut reference = by_value.clone();
        w.run(300).unwrap();
        reference.run(300).unwrap();
        assert_eq!(w.state_digest(), reference.state_digest(), "{}", S::NAME);
        // Restored in place over a used world: the same continuation.
        let (bytes, n) = state(&w);
        let mut back = used::<S>();
        back.read_state_into(&bytes[..n]).unwrap();
        back.run(50).unwrap();
        w.run(50).unwrap();
        assert_eq!(back.state_digest(), w.state_digest(), "{}", S::NAME);
    }
}

#[test]
fn in_place_set_up_gives_the_bits_of_the_by_value_constructors() {
    same_as_by_value::<f32>();
    same_as_by_value::<f64>();
    #[cfg(feature = "fixed")]
    {
        same_as_by_value::<crate::Q16_48>();
        same_as_by_value::<crate::Q32_32>();
    }
}

#[test]
fn an_unconfigured_world_refuses_beads_and_steps_as_an_empty_one() {
    let mut w = World::<f32, N>::empty();
    assert_eq!(
        w.add_bead(Bead::background(0.0, 0.0)),
        Err(Error::Unconfigured)
    );
    assert!(w.is_empty() && w.bead(0).is_none());
    w.run(10).unwrap();
    let obs = w.observe();
    assert_eq!(obs.kinetic_energy, 0.0);
    let (bytes, n) = state(&w);
    assert!(n > 0);
    // What it writes is no state a world can be restored from.
    assert!(World::<f32, N>::read_state(&bytes[..n]).is_err());
}

#[test]
fn errors_leave_the_world_unchanged_or_empty_for_the_parameters() {
    let p = params();
    let before = used::<f64>();
    // Refused before anything is written: unchanged.
    let mut w = before.clone();
    assert!(matches!(
        w.place_into(&p, N, &[STEEL], &mut SplitMix64::new(1)),
        Err(Error::CapacityExceeded { .. })
    ));
    let bad = Params { eps: 0.0, ..p };
    assert!(
        w.place_into(&bad, 10, &[], &mut SplitMix64::new(1))
            .is_err()
    );
    assert!(w.init(&bad).is_err());
    assert_eq!(state(&w).0, state(&before).0);
    // An intruder outside the plate, or too many beads for the plate:
    // empty for the parameters.
    let outside = IntruderAt {
        distance: 3.9,
        ..STEEL
    };
    let small = Params {
        plate_radius: 3.0,
        ..p
    };
    // 120 beads of radius 0.3 cover more than a plate of 3 (100 radii²).
    for (p, background, intruders) in [(p, 10, [outside]), (small, 120, [STEEL])] {
        let mut w = before.clone();
        assert!(
            w.place_into(&p, background, &intruders, &mut SplitMix64::new(1))
                .is_err()
        );
        assert!(w.is_empty() && w.steps() == 0);
        assert_eq!(*w.params(), p);
    }
    // A state refused in its header: unchanged. One refused in a bead
    // (a species index out of range, checksum made to match): empty for
    // the stored parameters.
    let mut src = World::<f64, N>::new(&p).unwrap();
    src.add_bead(Bead::background(0.0, 0.0)).unwrap();
    let (mut bytes, n) = state(&src);
    let mut w = before.clone();
    assert_eq!(
        w.read_state_into(&bytes[..n - 1]),
        Err(SnapshotError::Checksum)
    );
    assert_eq!(state(&w).0, state(&before).0);
    // The last bead's species byte, before its bucket and the checksum.
    bytes[n - 8 - 3] = 7;
    let sum = crate::snapshot::fnv1a(&bytes[..n - 8]).to_le_bytes();
    bytes[n - 8..n].copy_from_slice(&sum);
    assert_eq!(
        w.read_state_into(&bytes[..n]),
        Err(SnapshotError::Invalid { field: "species" })
    );
    assert!(w.is_empty() && w.steps() == 0);
    assert_eq!(*w.params(), p);
}
