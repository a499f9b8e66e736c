//! The two half kicks of velocity Verlet (and the drift between them).
//! Every bead's arithmetic is that of [`Scalar::kicked`]; the loops are
//! shaped for the compiler: the same operation on `x` and on `y` (two
//! running maxima, two bounds), and a species lookup without a failure
//! branch. A scalar type may take all beads at once its own way
//! ([`Scalar::kick_and_drift_all`], [`Scalar::kick_all_within`]: fixed
//! point does), with the same bits. Measured in `docs/performance.md`.

use crate::{MAX_SPECIES, Scalar, Vec2};

/// Whether the generic loops get a copy for a background-only world: where
/// the target has vector registers, that copy (no lookup, no product) packs
/// two beads into one register (x86_64: 199 -> 190 instructions per
/// bead-step in `f32`); elsewhere it only adds code (Cortex-M4F: 328 -> 336
/// instructions per bead-step, wasm32 without `simd128`: +5 KB).
const SPLIT_UNIT: bool = cfg!(any(
    target_feature = "sse2",
    target_feature = "neon",
    target_feature = "simd128"
));

/// Inverse masses by species, looked up without a failure path: species
/// indices are below [`MAX_SPECIES`], a power of two, and the mask keeps any
/// other value in the table too.
#[derive(Clone, Copy, Debug)]
pub(super) struct InverseMasses<S>(pub(super) [S; MAX_SPECIES]);

const _: () = assert!(MAX_SPECIES.is_power_of_two());

impl<S: Scalar> InverseMasses<S> {
    #[inline(always)]
    fn of(&self, species: u8) -> S {
        let k = species as usize & (MAX_SPECIES - 1);
        self.0.get(k).copied().unwrap_or(S::ZERO)
    }

    /// `true` if every bead of `species` is of species 0 and that species
    /// has inverse mass one: a world of background beads, whose kicks need
    /// no lookup and no product (`f * 1 = f` exactly).
    #[inline]
    fn all_unit(&self, species: &[u8]) -> bool {
        self.of(0) == S::ONE && species.iter().fold(0, |a, &s| a | s) == 0
    }
}

/// First half kick and drift of every bead: `v <- kicked(v, f, 1 / m, g)`,
/// `p <- p + v`, and `f <- 0`, ready for the next force evaluation to add
/// into (the clearing pass folded into this one). Returns the largest
/// `|v_x|` or `|v_y|` after the kick, NaN dropped (the running maxima
/// start at zero and `max` keeps them against NaN, so splitting them into
/// lanes changes nothing).
#[inline]
pub(super) fn kick_and_drift<S: Scalar>(
    pos: &mut [Vec2<S>],
    vel: &mut [Vec2<S>],
    force: &mut [Vec2<S>],
    species: &[u8],
    inv_mass: &InverseMasses<S>,
    g: Vec2<S>,
) -> S {
    let unit = inv_mass.all_unit(species);
    if let Some(fastest) = S::kick_and_drift_all(pos, vel, force, species, &inv_mass.0, g, unit) {
        super::step::clear(force);
        return fastest;
    }
    if SPLIT_UNIT && unit {
        drift_with(pos, vel, force, species, g, |_| S::ONE)
    } else {
        drift_with(pos, vel, force, species, g, |s| inv_mass.of(s))
    }
}

/// [`kick_and_drift`] with the inverse mass of each species from `inv`.
/// Where the target has vector registers, two beads per iteration with a
/// running maximum per component of each (four lanes): the same operation
/// on four neighbouring scalars, which the compiler packs into one
/// register. The maxima drop NaN, so taking them in lanes and combining
/// them at the end gives the bits of one running maximum.
#[inline(always)]
fn drift_with<S: Scalar>(
    pos: &mut [Vec2<S>],
    vel: &mut [Vec2<S>],
    force: &mut [Vec2<S>],
    species: &[u8],
    g: Vec2<S>,
    inv: impl Fn(u8) -> S,
) -> S {
    let mut lanes = [S::ZERO; 4];
    let bead = |p: &mut Vec2<S>, v: &mut Vec2<S>, f: &mut Vec2<S>, s: u8| {
        *v = S::kicked(*v, *f, inv(s), g);
        *p += *v;
        *f = Vec2::ZERO;
        (v.x.abs(), v.y.abs())
    };
    if !SPLIT_UNIT {
        // No vector registers: one bead per iteration keeps the loop in
        // registers (Cortex-M4F).
        let beads = pos.iter_mut().zip(vel).zip(force).zip(species);
        for (((p, v), f), &s) in beads {
            let (x, y) = bead(p, v, f, s);
            lanes[0] = lanes[0].max(x);
            lanes[1] = lanes[1].max(y);
        }
        return lanes[0].max(lanes[1]);
    }
    let (pos2, pos1) = pos.as_chunks_mut::<2>();
    let (vel2, vel1) = vel.as_chunks_mut::<2>();
    let (force2, force1) = force.as_chunks_mut::<2>();
    let (species2, species1) = species.as_chunks::<2>();
    let pairs = pos2.iter_mut().zip(vel2).zip(force2).zip(species2);
    for (((p, v), f), s) in pairs {
        let [p0, p1] = p;
        let [v0, v1] = v;
        let [f0, f1] = f;
        let (x0, y0) = bead(p0, v0, f0, s[0]);
        let (x1, y1) = bead(p1, v1, f1, s[1]);
        for (lane, c) in lanes.iter_mut().zip([x0, y0, x1, y1]) {
            *lane = lane.max(c);
        }
    }
    let rest = pos1.iter_mut().zip(vel1).zip(force1).zip(species1);
    for (((p, v), f), &s) in rest {
        let (x, y) = bead(p, v, f, s);
        lanes[0] = lanes[0].max(x);
        lanes[1] = lanes[1].max(y);
    }
    let [a, b, c, d] = lanes;
    a.max(b).max(c.max(d))
}

/// Second half kick of every bead: `v <- kicked(v, f, 1 / m, g)`. Returns
/// `true` if every velocity component ends within `limit` in magnitude
/// (`false` for NaN).
#[inline]
pub(super) fn kick_within<S: Scalar>(
    vel: &mut [Vec2<S>],
    force: &[Vec2<S>],
    species: &[u8],
    inv_mass: &InverseMasses<S>,
    g: Vec2<S>,
    limit: S,
) -> bool {
    let unit = inv_mass.all_unit(species);
    if let Some(within) = S::kick_all_within(vel, force, species, &inv_mass.0, g, limit, unit) {
        return within;
    }
    if SPLIT_UNIT && unit {
        within_with(vel, force, species, g, limit, |_| S::ONE)
    } else {
        within_with(vel, force, species, g, limit, |s| inv_mass.of(s))
    }
}

/// [`kick_within`] with the inverse mass of each species from `inv`.
#[inline(always)]
fn within_with<S: Scalar>(
    vel: &mut [Vec2<S>],
    force: &[Vec2<S>],
    species: &[u8],
    g: Vec2<S>,
    limit: S,
    inv: impl Fn(u8) -> S,
) -> bool {
    let (mut within_x, mut within_y) = (true, true);
    for ((v, f), &s) in vel.iter_mut().zip(force).zip(species) {
        *v = S::kicked(*v, *f, inv(s), g);
        within_x &= v.x.within(limit);
        within_y &= v.y.within(limit);
    }
    within_x & within_y
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::Hooks;

    /// The plain loop of one running maximum, which the split one must equal
    /// bit for bit.
    fn reference(
        pos: &mut [Vec2<f32>],
        vel: &mut [Vec2<f32>],
        force: &[Vec2<f32>],
        species: &[u8],
        inv: &[f32; MAX_SPECIES],
        g: Vec2<f32>,
    ) -> f32 {
        let mut fastest = 0.0f32;
        for (((p, v), f), &s) in pos.iter_mut().zip(vel).zip(force).zip(species) {
            *v = f32::kicked(*v, *f, inv[s as usize], g);
            *p += *v;
            fastest = fastest.max(v.x.abs()).max(v.y.abs());
        }
        fastest
    }

    /// Positions, velocities, forces and species of up to 11 beads.
    type State = ([Vec2<f32>; 11], [Vec2<f32>; 11], [Vec2<f32>; 11], [u8; 11]);

    fn state(n: usize, seed: u32) -> State {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (x >> 8) as f32 / (1u32 << 24) as f32 - 0.5
        };
        let mut p = [Vec2::ZERO; 11];
        let mut v = [Vec2::ZERO; 11];
        let mut f = [Vec2::ZERO; 11];
        let mut s = [0u8; 11];
        for k in 0..n {
            p[k] = Vec2::new(next() * 40.0, next() * 40.0);
            v[k] = Vec2::new(next() * 0.01, next() * 0.01);
            f[k] = Vec2::new(next() * 1e-4, next() * 1e-4);
            s[k] = u8::from(k % 5 == 3) * 2;
        }
        (p, v, f, s)
    }

    #[test]
    fn split_maxima_equal_the_plain_loop_bit_for_bit() {
        let mut inv = [0.0f32; MAX_SPECIES];
        inv[0] = 1.0;
        inv[2] = 0.0731;
        let g = Vec2::new(3.1e-6, -2.7e-6);
        for n in [0, 1, 3, 4, 5, 8, 11] {
            let (mut p, mut v, f, s) = state(n, n as u32 + 7);
            let (mut pr, mut vr) = (p, v);
            let mut f_cleared = f;
            let fastest = kick_and_drift(
                &mut p[..n],
                &mut v[..n],
                &mut f_cleared[..n],
                &s[..n],
                &InverseMasses(inv),
                g,
            );
            let expected = reference(&mut pr[..n], &mut vr[..n], &f[..n], &s[..n], &inv, g);
            assert_eq!(fastest.to_bits(), expected.to_bits(), "n = {n}");
            assert!(f_cleared.iter().take(n).all(|f| *f == Vec2::ZERO));
            for k in 0..n {
                assert_eq!(p[k].x.to_bits(), pr[k].x.to_bits(), "n = {n}, bead {k}");
                assert_eq!(p[k].y.to_bits(), pr[k].y.to_bits(), "n = {n}, bead {k}");
                assert_eq!(v[k].x.to_bits(), vr[k].x.to_bits(), "n = {n}, bead {k}");
                assert_eq!(v[k].y.to_bits(), vr[k].y.to_bits(), "n = {n}, bead {k}");
            }
        }
    }

    #[test]
    fn the_fastest_component_drops_nan_and_the_bound_catches_it() {
        let mut inv = [0.0f32; MAX_SPECIES];
        inv[0] = 1.0;
        let g = Vec2::ZERO;
        let (mut p, mut v, mut f, s) = state(9, 3);
        v[6] = Vec2::new(0.25, -0.5);
        f[6] = Vec2::ZERO;
        f[2] = Vec2::new(f32::NAN, 0.0);
        let fastest = kick_and_drift(
            &mut p[..9],
            &mut v[..9],
            &mut f[..9],
            &s[..9],
            &InverseMasses(inv),
            g,
        );
        assert_eq!(fastest, 0.5);
        // Zero forces and drive: the second kick leaves `v` as it is.
        let mut v2 = v;
        let within = |v2: &mut [Vec2<f32>; 11], limit: f32| {
            let f = [Vec2::ZERO; 9];
            kick_within(&mut v2[..9], &f, &s[..9], &InverseMasses(inv), g, limit)
        };
        assert!(!within(&mut v2, 1.0));
        // Without the NaN bead every component is within 1 but not 0.4.
        v2[2] = Vec2::ZERO;
        assert!(within(&mut v2, 1.0));
        assert!(!within(&mut v2, 0.4));
        // The last bead is checked too.
        v2[6] = Vec2::ZERO;
        v2[8] = Vec2::new(0.0, -0.45);
        assert!(!within(&mut v2, 0.4));
    }
}
