//! A whole world from arbitrary parameters, beads and states, stepped in
//! every scalar type.
//!
//! Invariants: building never panics — an invalid parameter set is an
//! error, and the same error from `Params::validate` and `World::new`; a
//! bead is added or refused with an error; a step that returns `Ok` leaves
//! every position and velocity finite and below the runaway bound; the
//! observables of a finite state are finite (where the unit conversion
//! itself is); a snapshot of a finite state written mid-run
//! reads back, and the copy continues bit for bit as the original (same
//! digests, same errors).
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::finite;
use swirl_fuzz::setup::{RawBead, RawParams};
use swirl_kernel::{Q16_48, Q32_32, RUNAWAY_DISPLACEMENT, Scalar, World};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    params: RawParams,
    beads: Vec<RawBead>,
    steps: u8,
    snapshot_at: u8,
}

const N: usize = 16;

fn check<S: Scalar>(inp: &Input) {
    let params = inp.params.params();
    let mut world = match World::<S, N>::new(&params) {
        Ok(w) => w,
        Err(e) => {
            // The same verdict as validation alone (unless only the scalar
            // cannot hold the plate).
            if let Err(v) = params.validate() {
                assert_eq!(format!("{v:?}"), format!("{e:?}")); // NaN != NaN
            }
            return;
        }
    };
    assert!(params.validate().is_ok());
    for b in &inp.beads {
        let before = world.len();
        match world.add_bead(b.bead(&params)) {
            Ok(i) => assert_eq!(i, before),
            Err(_) => assert_eq!(world.len(), before),
        }
    }
    let steps = u32::from(inp.steps % 64);
    let snap_at = u32::from(inp.snapshot_at) % (steps + 1);
    let mut copy: Option<World<S, N>> = None;
    let limit = S::from_f64(RUNAWAY_DISPLACEMENT);
    for t in 0..steps {
        if t == snap_at && finite(&world) {
            let mut buf = vec![0u8; World::<S, N>::MAX_STATE_LEN];
            let n = world.write_state(&mut buf).expect("MAX_STATE_LEN suffices");
            assert_eq!(n, world.state_len());
            let back = World::<S, N>::read_state(&buf[..n]).expect("a written state reads back");
            assert_eq!(back.state_digest(), world.state_digest());
            copy = Some(back);
        }
        let result = world.step();
        if let Some(c) = copy.as_mut() {
            assert_eq!(c.step(), result, "copy diverged in its verdict");
            assert_eq!(c.state_digest(), world.state_digest(), "copy diverged");
        }
        if result.is_err() {
            return;
        }
        for (p, v) in world.positions().zip(world.velocities()) {
            assert!(p.is_finite() && v.is_finite(), "Ok step left {p:?} {v:?}");
            assert!(
                v.x.abs() <= limit && v.y.abs() <= limit,
                "Ok step with runaway {v:?}"
            );
        }
        // The observables convert to physical units: with extreme (valid)
        // units, `m d² / dt²` itself overflows or vanishes.
        let u = world.units();
        let scale = u.mass * u.length * u.length / (u.time * u.time);
        if !(scale.is_normal() && (u.length / u.time).is_normal()) {
            continue;
        }
        let o = world.observe();
        // (An intruder of mass 1e300 g may overflow the kinetic energy: inf,
        // but never NaN.)
        assert!(
            !o.kinetic_energy.is_nan() && o.r_cm.is_finite() && o.spin.is_finite(),
            "{o:?}"
        );
    }
}

fuzz_target!(|inp: Input| {
    match inp.scalar % 4 {
        0 => check::<f32>(&inp),
        1 => check::<f64>(&inp),
        2 => check::<Q16_48>(&inp),
        _ => check::<Q32_32>(&inp),
    }
});
