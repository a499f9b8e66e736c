//! Both half kicks of every bead in plain integer arithmetic, for
//! [`Scalar::kick_and_drift_all`] and [`Scalar::kick_all_within`].
//!
//! A first pass ORs together every input component lifted by `2^61`: if the
//! result is below `2^62`, every position, velocity, force and drive
//! component lies in `[-2^61, 2^61)` bits. Then for a bead of unit mass
//! `f + g` fits `[-2^62, 2^62)`, its half (ties to even) `[-2^61, 2^61)`,
//! the kicked velocity `[-2^62, 2^62)` and the drifted position `i64`: no
//! operation can saturate, none of the operators' tests can fire, and
//! wrapping integer arithmetic gives their bits exactly (the same bits as
//! [`Scalar::kicked`]'s own fast path, `+`, `abs`, `max` and `within`).
//! In a world of background beads only (`unit`), one loop does every bead
//! so; otherwise beads of another mass take the operators' path inside it.
//! Otherwise (a saturated or huge value anywhere) nothing is changed and
//! the world runs its generic loop.

use super::Fx;
use crate::scalar::Hooks;
use crate::{MAX_SPECIES, Scalar, Vec2};
use fixed::types::{I16F48, I32F32};

/// The raw bits of a 64-bit type of the `fixed` crate.
pub(super) trait Bits: Copy {
    /// The bits as `i64`.
    fn bits(self) -> i64;
    /// The value of the bits.
    fn of_bits(bits: i64) -> Self;
}

macro_rules! bits_of {
    ($($F:ty),*) => {$(
        impl Bits for $F {
            #[inline(always)]
            fn bits(self) -> i64 {
                self.to_bits()
            }
            #[inline(always)]
            fn of_bits(bits: i64) -> Self {
                Self::from_bits(bits)
            }
        }
    )*};
}

bits_of!(I16F48, I32F32);

/// The lift of the test: `2^61`.
const OFFSET: u64 = 1 << 61;

#[inline(always)]
fn bits<F: Bits>(x: Fx<F>) -> i64 {
    x.0.bits()
}

#[inline(always)]
fn of<F: Bits>(bits: i64) -> Fx<F> {
    Fx(F::of_bits(bits))
}

/// `true` if every component of `g` and of every vector in `groups` lies in
/// `[-2^61, 2^61)` bits (one OR per component; the compiler vectorizes it).
fn all_small<F: Bits>(groups: [&[Vec2<Fx<F>>]; 3], g: Vec2<Fx<F>>) -> bool {
    let lift = |x: Fx<F>| (bits(x) as u64).wrapping_add(OFFSET);
    let mut acc = lift(g.x) | lift(g.y);
    for group in groups {
        acc |= group.iter().fold(0, |a, v| a | lift(v.x) | lift(v.y));
    }
    acc < 2 * OFFSET
}

/// One component of a half kick of unit mass, `v + (f + g) / 2` with the
/// half rounded to nearest, ties to even (all three in `[-2^61, 2^61)`).
#[inline(always)]
fn kicked(v: i64, f: i64, g: i64) -> i64 {
    let a = f.wrapping_add(g);
    v.wrapping_add(a.wrapping_add((a >> 1) & 1) >> 1)
}

/// The unit-mass half kick of one bead on the bits (inputs as for
/// [`kicked`]): stores the new velocity and returns its bits.
#[inline(always)]
fn kick_unit<F: Bits>(v: &mut Vec2<Fx<F>>, f: &Vec2<Fx<F>>, (gx, gy): (i64, i64)) -> (i64, i64)
where
    Fx<F>: Scalar,
{
    let vx = kicked(bits(v.x), bits(f.x), gx);
    let vy = kicked(bits(v.y), bits(f.y), gy);
    *v = Vec2::new(of(vx), of(vy));
    (vx, vy)
}

/// The drift `p + v` on the bits, `p` in `[-2^61, 2^61)` and `v` a kicked
/// velocity, in `(-2^62, 2^62)`: the sum fits `i64` with room to spare, so
/// it is exact and never the saturated `MIN` or `MAX`.
#[inline(always)]
fn drift<F: Bits>(p: &mut Vec2<Fx<F>>, (vx, vy): (i64, i64))
where
    Fx<F>: Scalar,
{
    *p = Vec2::new(
        of(bits(p.x).wrapping_add(vx)),
        of(bits(p.y).wrapping_add(vy)),
    );
}

/// The inverse mass of species `s`, looked up as the world does.
#[inline(always)]
fn inverse<S: Scalar>(inv_mass: &[S; MAX_SPECIES], s: u8) -> S {
    inv_mass
        .get(s as usize & (MAX_SPECIES - 1))
        .copied()
        .unwrap_or(S::ZERO)
}

/// [`Scalar::kick_and_drift_all`] for `Fx<F>`.
#[inline]
pub(super) fn and_drift<F: Bits>(
    pos: &mut [Vec2<Fx<F>>],
    vel: &mut [Vec2<Fx<F>>],
    force: &[Vec2<Fx<F>>],
    species: &[u8],
    inv_mass: &[Fx<F>; MAX_SPECIES],
    g: Vec2<Fx<F>>,
    unit: bool,
) -> Option<Fx<F>>
where
    Fx<F>: Scalar,
{
    if !all_small([&*pos, &*vel, force], g) {
        return None;
    }
    let (gx, gy) = (bits(g.x), bits(g.y));
    let (mut fastest_x, mut fastest_y) = (0i64, 0i64);
    if unit {
        for ((p, v), f) in pos.iter_mut().zip(vel).zip(force) {
            let (vx, vy) = kick_unit(v, f, (gx, gy));
            drift(p, (vx, vy));
            fastest_x = fastest_x.max(vx.wrapping_abs());
            fastest_y = fastest_y.max(vy.wrapping_abs());
        }
        return Some(of(fastest_x.max(fastest_y)));
    }
    for (((p, v), f), &s) in pos.iter_mut().zip(vel).zip(force).zip(species) {
        let m = inverse(inv_mass, s);
        if m == Fx::<F>::ONE {
            let (vx, vy) = kick_unit(v, f, (gx, gy));
            drift(p, (vx, vy));
            fastest_x = fastest_x.max(vx.wrapping_abs());
            fastest_y = fastest_y.max(vy.wrapping_abs());
        } else {
            *v = Fx::kicked(*v, *f, m, g);
            *p += *v;
            fastest_x = fastest_x.max(bits(v.x.abs()));
            fastest_y = fastest_y.max(bits(v.y.abs()));
        }
    }
    Some(of(fastest_x.max(fastest_y)))
}

/// [`Scalar::kick_all_within`] for `Fx<F>`.
#[inline]
pub(super) fn within<F: Bits>(
    vel: &mut [Vec2<Fx<F>>],
    force: &[Vec2<Fx<F>>],
    species: &[u8],
    inv_mass: &[Fx<F>; MAX_SPECIES],
    g: Vec2<Fx<F>>,
    limit: Fx<F>,
    unit: bool,
) -> Option<bool>
where
    Fx<F>: Scalar,
{
    if !all_small([&*vel, force, &[]], g) {
        return None;
    }
    let (gx, gy) = (bits(g.x), bits(g.y));
    // `within` is `-limit <= v <= limit` on the bits.
    let (lo, hi) = (bits(-limit), bits(limit));
    let (mut within_x, mut within_y) = (true, true);
    if unit {
        for (v, f) in vel.iter_mut().zip(force) {
            let (vx, vy) = kick_unit(v, f, (gx, gy));
            within_x &= (lo <= vx) & (vx <= hi);
            within_y &= (lo <= vy) & (vy <= hi);
        }
        return Some(within_x & within_y);
    }
    for ((v, f), &s) in vel.iter_mut().zip(force).zip(species) {
        let m = inverse(inv_mass, s);
        if m == Fx::<F>::ONE {
            let (vx, vy) = kick_unit(v, f, (gx, gy));
            within_x &= (lo <= vx) & (vx <= hi);
            within_y &= (lo <= vy) & (vy <= hi);
        } else {
            *v = Fx::kicked(*v, *f, m, g);
            within_x &= v.x.within(limit);
            within_y &= v.y.within(limit);
        }
    }
    Some(within_x & within_y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Q16_48, Q32_32};

    /// The generic loops of `world::kick`, operator by operator.
    fn reference<S: Scalar>(
        pos: &mut [Vec2<S>],
        vel: &mut [Vec2<S>],
        force: &[Vec2<S>],
        species: &[u8],
        inv: &[S; MAX_SPECIES],
        g: Vec2<S>,
        limit: S,
    ) -> (S, bool) {
        let mut fastest = S::ZERO;
        for (((p, v), f), &s) in pos.iter_mut().zip(vel.iter_mut()).zip(force).zip(species) {
            *v = S::kicked(*v, *f, inverse(inv, s), g);
            *p += *v;
            fastest = fastest.max(v.x.abs()).max(v.y.abs());
        }
        let mut within = true;
        for ((v, f), &s) in vel.iter_mut().zip(force).zip(species) {
            *v = S::kicked(*v, *f, inverse(inv, s), g);
            within &= v.x.within(limit) & v.y.within(limit);
        }
        (fastest, within)
    }

    /// Random states of up to 12 beads, some components at the edges of
    /// the fast path's range or saturated, some beads heavy: the fast kicks
    /// equal the generic ones bit for bit, or decline and change nothing.
    fn check<F: Bits>(scale: f64)
    where
        Fx<F>: Scalar,
    {
        const EDGES: [i64; 9] = [
            (1 << 61) - 1,
            -(1 << 61),
            1 << 61,
            -(1 << 61) - 1,
            i64::MAX,
            i64::MIN,
            -1,
            1,
            3,
        ];
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let (mut fast, mut declined) = (0, 0);
        for round in 0..20_000 {
            let n = (next() % 13) as usize;
            let mut component = |size: f64| -> Fx<F> {
                let r = next();
                if r % 97 == 0 {
                    of(EDGES[(r >> 8) as usize % EDGES.len()])
                } else {
                    let u = (r >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                    Fx::<F>::from_f64(u * size * scale)
                }
            };
            let mut state = [[Vec2::<Fx<F>>::ZERO; 12]; 3];
            for k in 0..n {
                for (a, size) in state.iter_mut().zip([40.0, 0.02, 1e-3]) {
                    a[k] = Vec2::new(component(size), component(size));
                }
            }
            let g = Vec2::new(component(1e-6), component(1e-6));
            let mut species = [0u8; 12];
            for s in species.iter_mut().take(n) {
                *s = if next() % 7 == 0 { 2 } else { 0 };
            }
            let mut inv = [Fx::<F>::ZERO; MAX_SPECIES];
            inv[0] = Fx::<F>::ONE;
            inv[2] = Fx::<F>::from_f64(if round % 2 == 0 { 0.0731 } else { 1.0 });
            let limit = Fx::<F>::from_f64(0.1);
            let [mut p, mut v, f] = state;
            let (mut rp, mut rv) = (p, v);
            let (want_fastest, want_within) = reference(
                &mut rp[..n],
                &mut rv[..n],
                &f[..n],
                &species[..n],
                &inv,
                g,
                limit,
            );
            let before = (p, v);
            // As the world tells it: species 0 has unit mass here.
            let unit = species[..n].iter().all(|&s| s == 0);
            let got = and_drift(
                &mut p[..n],
                &mut v[..n],
                &f[..n],
                &species[..n],
                &inv,
                g,
                unit,
            );
            match got {
                None => {
                    declined += 1;
                    assert_eq!((p, v), before, "declined but changed");
                }
                Some(fastest) => {
                    fast += 1;
                    assert_eq!(fastest, want_fastest, "round {round}");
                    assert_eq!(p, rp, "round {round}");
                    let inside = within(&mut v[..n], &f[..n], &species[..n], &inv, g, limit, unit);
                    if let Some(inside) = inside {
                        assert_eq!((v, inside), (rv, want_within), "round {round}");
                    }
                }
            }
        }
        assert!(fast > 5_000 && declined > 1_000, "{fast} {declined}");
    }

    #[test]
    fn fast_kicks_equal_the_generic_loops_bit_for_bit() {
        check::<I16F48>(1.0);
        check::<I32F32>(1.0);
    }

    #[test]
    fn fast_kicks_decline_saturated_inputs_and_keep_heavy_beads_exact() {
        let q = Q16_48::from_f64;
        let mut pos = [Vec2::new(q(1.0), q(2.0)), Vec2::new(q(-3.0), q(0.5))];
        let mut vel = [
            Vec2::new(q(0.01), q(-0.02)),
            Vec2::new(of(i64::MAX), q(0.0)),
        ];
        let force = [Vec2::new(q(1e-4), q(0.0)); 2];
        let mut inv = [Q16_48::ZERO; MAX_SPECIES];
        inv[0] = Q16_48::ONE;
        let g = Vec2::new(q(1e-6), q(-1e-6));
        let (p0, v0) = (pos, vel);
        let got = Q16_48::kick_and_drift_all(&mut pos, &mut vel, &force, &[0, 0], &inv, g, true);
        assert_eq!((got, pos, vel), (None, p0, v0));
        assert_eq!(
            Q16_48::kick_all_within(&mut vel, &force, &[0, 0], &inv, g, q(0.1), true),
            None
        );
        // A heavy bead beside a light one, in I32F32: the heavy one's kick
        // is the operators', rounded products and all.
        let r = Q32_32::from_f64;
        let mut inv = [Q32_32::ZERO; MAX_SPECIES];
        inv[0] = Q32_32::ONE;
        inv[1] = r(1.0 / 3.0);
        let mut pos = [Vec2::new(r(1.0), r(2.0)); 2];
        let mut vel = [Vec2::new(r(0.01), r(-0.02)); 2];
        let force = [Vec2::new(r(1e-4), r(3e-5)); 2];
        let g = Vec2::new(r(1e-6), r(-1e-6));
        let (mut rp, mut rv) = (pos, vel);
        let want = reference(&mut rp, &mut rv, &force, &[0, 1], &inv, g, r(0.1));
        let s = [0, 1];
        let fastest = Q32_32::kick_and_drift_all(&mut pos, &mut vel, &force, &s, &inv, g, false);
        let inside = Q32_32::kick_all_within(&mut vel, &force, &s, &inv, g, r(0.1), false);
        assert_eq!((fastest, inside), (Some(want.0), Some(want.1)));
        assert_eq!((pos, vel), (rp, rv));
        assert_ne!(vel[0], vel[1]);
    }
}
