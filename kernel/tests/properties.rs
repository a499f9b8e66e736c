//! Property tests (proptest) for the invariants the fuzz targets check
//! (`fuzz/`, `docs/robustness.md`), small enough for the ordinary test
//! suite, and regression tests for what the fuzzers found.
//!
//! - Contact laws (docs/physics.md §1, `F = k xi + gamma xi_dot`): Newton's third
//!   law bit for bit, no force apart, a force when overlapping, finite.
//! - Wall friction `min(mu_k m |v_t|, mu_C |F_n|)`: opposes `v_t`, never
//!   reverses it within one step.
//! - Cell list: exactly the brute-force contact set.
//! - A completed two-body collision never gains kinetic energy of relative
//!   motion when the step resolves its dissipation
//!   (`params::collisions_dissipate`), and gains at most
//!   `DISCRETE_COLLISION_GAIN / n²` when it does not (continuous time:
//!   `dE/dt = -gamma xi_dot²`; see below).
//! - Invalid parameters are errors, never panics; snapshots continue bit for
//!   bit.

use proptest::prelude::*;
use swirl_kernel::contact::{NormalLaw, WallLaw, bead_bead, bead_wall};
use swirl_kernel::grid::{BACKGROUND, Grid};
use swirl_kernel::params::{
    DISCRETE_COLLISION_GAIN, MU_K_DT_LIMIT, collision_rounding_gain, collisions_dissipate,
};
use swirl_kernel::{Bead, Error, Params, Scalar, Stiffness, TimeStep, Vec2, World};

/// Bit patterns, `-0` read as `+0` (`x - x` is `+0` both ways round).
fn bits<S: Scalar>(v: Vec2<S>) -> [u64; 2] {
    let b = |c: S| if c == S::ZERO { 0 } else { c.to_bits_u64() };
    [b(v.x), b(v.y)]
}

fn v2<S: Scalar>(x: f64, y: f64) -> Vec2<S> {
    Vec2::new(S::from_f64(x), S::from_f64(y))
}

/// Checks the bead-bead invariants for one input in scalar `S`.
fn bead_bead_holds<S: Scalar>(p: [f64; 4], v: [f64; 4], reach: f64, k: f64, gamma: f64) {
    let (pi, pj) = (v2::<S>(p[0], p[1]), v2::<S>(p[2], p[3]));
    let (vi, vj) = (v2::<S>(v[0], v[1]), v2::<S>(v[2], v[3]));
    let law = NormalLaw {
        k: S::from_f64(k),
        gamma: S::from_f64(gamma),
    };
    let r = S::from_f64(reach);
    let f = bead_bead(pi, pj, vi, vj, r, law);
    let g = bead_bead(pj, pi, vj, vi, r, law);
    assert_eq!(f.is_some(), g.is_some());
    let d = pi - pj;
    let dist = (d.x.to_f64()).hypot(d.y.to_f64());
    if dist > reach * (1.0 + 1e-5) {
        assert_eq!(f, None, "force at {dist} > reach {reach}");
    }
    if dist < reach * (1.0 - 1e-5) {
        assert!(f.is_some(), "no force at {dist} < reach {reach}");
    }
    if let (Some(f), Some(g)) = (f, g) {
        assert!(f.is_finite());
        if pi != pj {
            assert_eq!(bits(f), bits(-g), "third law: {f:?} vs {g:?}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn bead_bead_third_law_and_range(
        p in prop::array::uniform4(-30.0f64..30.0),
        near in prop::array::uniform2(-2.5f64..2.5),
        close in any::<bool>(),
        v in prop::array::uniform4(-1.0f64..1.0),
        reach in 0.1f64..5.0,
        k in 0.0f64..10.0,
        gamma in 0.0f64..10.0,
    ) {
        // Half the cases with the second bead near the first.
        let p = if close { [p[0], p[1], p[0] + near[0], p[1] + near[1]] } else { p };
        bead_bead_holds::<f32>(p, v, reach, k, gamma);
        bead_bead_holds::<f64>(p, v, reach, k, gamma);
        #[cfg(feature = "fixed")]
        {
            bead_bead_holds::<swirl_kernel::Q16_48>(p, v, reach, k, gamma);
            bead_bead_holds::<swirl_kernel::Q32_32>(p, v, reach, k, gamma);
        }
    }

    #[test]
    fn wall_friction_opposes_and_never_reverses_v_t(
        angle in 0.0f64..std::f64::consts::TAU,
        overlap in 0.0f64..0.5,
        v in prop::array::uniform2(-1.0f64..1.0),
        mu_k_dt in 0.0f64..1.0,
        m in 0.05f64..20.0,
        mu_c in 0.0f64..2.0,
        k in 0.0f64..10.0,
        gamma in 0.0f64..10.0,
    ) {
        let mu_k_dt = mu_k_dt * MU_K_DT_LIMIT;
        let (plate, radius) = (20.0, 1.0);
        let r = plate - radius + overlap;
        let p = [r * angle.cos(), r * angle.sin()];
        friction_holds::<f32>(p, v, [plate, radius, k, gamma, mu_k_dt, m, mu_c]);
        friction_holds::<f64>(p, v, [plate, radius, k, gamma, mu_k_dt, m, mu_c]);
    }

    #[test]
    fn cell_list_finds_exactly_the_contacts(
        half in 3.0f64..40.0,
        seed in any::<u64>(),
        big in 0.2f64..6.0,
        n in 2usize..120,
    ) {
        grid_matches_brute_force::<f32>(half, seed, big, n);
        grid_matches_brute_force::<f64>(half, seed, big, n);
    }

    #[test]
    fn resolved_collisions_never_gain_energy(
        eps in 0.05f64..=1.0,
        n_c in 10.0f64..60.0,
        radius in 0.5f64..3.0,
        mass in 0.5f64..16.0,
        impact in 0.0f64..0.95,
        phase in 0.0f64..3.0,
        angle in 0.0f64..std::f64::consts::TAU,
    ) {
        // The pair's steps per contact: t_c scales with sqrt(m_eff), and
        // the time step resolves two background beads (m_eff = m/2).
        let n_pair = n_c * (2.0 * mass / (1.0 + mass)).sqrt();
        let discrete = if collisions_dissipate(eps, n_pair) {
            1.0
        } else {
            1.0 + DISCRETE_COLLISION_GAIN / (n_pair * n_pair)
        };
        // Rounding of f32 positions (the beads stay within 2 reaches of
        // the origin; `collide` runs at the plate speed).
        let p = Params::default();
        let m_eff = p.bead_mass * mass / (1.0 + mass);
        let w = (p.validate().unwrap().stiffness / m_eff).sqrt();
        let extent = 2.0 * (1.0 + radius) * p.bead_radius;
        let u32_ = f64::from(f32::EPSILON) / 2.0;
        let rounding = collision_rounding_gain(u32_, w, extent, p.amplitude * p.omega);
        for (result, allowed) in [
            (collide::<f64>(eps, n_c, radius, mass, impact, phase, angle), discrete),
            (collide::<f32>(eps, n_c, radius, mass, impact, phase, angle), discrete + rounding),
        ] {
            if let Some((before, after)) = result {
                prop_assert!(after <= before * allowed, "gained: {after} > {before} * {allowed}");
            }
        }
    }

    #[test]
    fn any_parameter_set_is_an_error_or_a_world(
        raw in prop::array::uniform11(any::<f64>()),
        scale in prop::array::uniform11(-3i32..3),
        wild in any::<u16>(),
    ) {
        let d = Params::default();
        // mu_b around 10 1/s (its default, 0, scales to nothing).
        let defaults = [d.bead_radius, d.bead_mass, d.plate_radius, d.amplitude, d.omega,
            d.eps, d.mu_k, d.mu_c, 0.01, 50.0, 10.0];
        let x: Vec<f64> = (0..11)
            .map(|i| if wild >> i & 1 == 1 { raw[i] } else { defaults[i] * 2f64.powi(scale[i]) })
            .collect();
        let p = Params {
            bead_radius: x[0], bead_mass: x[1], plate_radius: x[2], amplitude: x[3],
            omega: x[4], eps: x[5].min(1.0), mu_k: x[6], mu_c: x[7], mu_b: x[10],
            stiffness: Stiffness::MaxOverlap(x[8]),
            time_step: TimeStep::PerContact(x[9]),
        };
        // The world agrees with validation, but may also find the plate too
        // large for the scalar.
        let verdict = p.validate().map(|_| ()).map_err(|e| format!("{e:?}"));
        match World::<f32, 8>::new(&p) {
            Err(Error::PlateTooLargeForScalar { .. }) => prop_assert!(verdict.is_ok()),
            world => prop_assert_eq!(verdict, world.map(|_| ()).map_err(|e| format!("{e:?}"))),
        }
    }
}

/// Checks the wall-friction invariants in scalar `S`; `c` is
/// `[plate, radius, k, gamma, mu_k dt, m, mu_C]`.
fn friction_holds<S: Scalar>(p: [f64; 2], v: [f64; 2], c: [f64; 7]) {
    let [plate, radius, k, gamma, mu_k_dt, m, mu_c] = c;
    let law = WallLaw {
        normal: NormalLaw {
            k: S::from_f64(k),
            gamma: S::from_f64(gamma),
        },
        viscous: S::from_f64(mu_k_dt * m),
        coulomb: S::from_f64(mu_c),
    };
    let (ps, vs) = (v2::<S>(p[0], p[1]), v2::<S>(v[0], v[1]));
    let Some(w) = bead_wall(ps, vs, S::from_f64(radius), S::from_f64(plate), law) else {
        return;
    };
    // v_t as the kernel computes it.
    let dist = ps.norm2().sqrt();
    let n = Vec2::new(ps.x / dist, ps.y / dist);
    let vt = vs - n.scale(vs.dot(n));
    let (vtx, vty) = (vt.x.to_f64(), vt.y.to_f64());
    let (fx, fy) = (w.friction.x.to_f64(), w.friction.y.to_f64());
    let speed = vtx.hypot(vty);
    assert!(fx * vtx + fy * vty <= 0.0, "friction along v_t");
    let impulse = fx.hypot(fy) * S::from_f64(1.0 / m).to_f64();
    assert!(
        impulse <= speed,
        "friction reverses v_t: {impulse} > {speed} (mu_k dt {mu_k_dt})"
    );
}

/// A small deterministic generator.
fn lcg(s: &mut u64) -> f64 {
    *s = s
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*s >> 11) as f64 / (1u64 << 53) as f64
}

/// Grid pairs that touch == brute-force pairs that touch, in `S`.
fn grid_matches_brute_force<S: Scalar>(half: f64, seed: u64, big: f64, n: usize) {
    const N: usize = 128;
    let radius = [S::ONE, S::from_f64(big)];
    let mut grid = Grid::<S, N>::new(half, 2.0);
    let r_max = big.max(1.0);
    let reach = [1, grid.cells_for_reach(big + r_max).min(255) as u8];
    let mut s = seed;
    let mut pos = [Vec2::<S>::ZERO; N];
    let mut species = [BACKGROUND; N];
    for i in 0..n {
        // Clustered near the previous bead half of the time, some outside.
        pos[i] = if i > 0 && lcg(&mut s) < 0.5 {
            pos[i - 1] + v2((lcg(&mut s) - 0.5) * 4.5, (lcg(&mut s) - 0.5) * 4.5)
        } else {
            v2(
                (2.0 * lcg(&mut s) - 1.0) * 1.2 * half,
                (2.0 * lcg(&mut s) - 1.0) * 1.2 * half,
            )
        };
        species[i] = u8::from(lcg(&mut s) < 0.1);
    }
    let (pos, species) = (&mut pos[..n], &mut species[..n]);
    // The rebuild stores the beads in slot order: the brute force below
    // runs over the slots too.
    grid.rebuild(pos, species, |_, _| {});
    let (pos, species) = (&*pos, &*species);
    let mut seen = vec![false; n * n];
    grid.for_each_pair(pos, species, &reach, |i, j, _| {
        let (a, b) = (i.min(j), i.max(j));
        assert!(a != b && !seen[a * n + b], "pair ({i}, {j}) twice or self");
        seen[a * n + b] = true;
    });
    for i in 0..n {
        for j in (i + 1)..n {
            let r = radius[species[i] as usize] + radius[species[j] as usize];
            if (pos[i] - pos[j]).norm2() < r * r {
                assert!(seen[i * n + j], "missed ({i}, {j})");
            }
        }
    }
}

/// One two-body collision: a background bead at rest and an intruder of
/// `radius` d and `mass` m coming in at impact parameter `impact` (of the
/// contact distance), `phase` steps from touching, along `angle`. Returns
/// the kinetic energy of relative motion before and after the contact, or
/// `None` if the set-up is refused or the beads did not separate.
fn collide<S: Scalar>(
    eps: f64,
    n_c: f64,
    radius: f64,
    mass: f64,
    impact: f64,
    phase: f64,
    angle: f64,
) -> Option<(f64, f64)> {
    let base = Params::default();
    let k = base.validate().ok()?.stiffness;
    let params = Params {
        plate_radius: 100.0 * base.bead_radius,
        amplitude: 1e-6 * base.bead_radius,
        eps,
        stiffness: Stiffness::Direct(k),
        time_step: TimeStep::PerContact(n_c),
        ..base
    };
    let mut w = World::<S, 2>::new(&params).ok()?;
    let (d, m) = (params.bead_radius, params.bead_mass);
    let (radius, mass) = (radius * d, mass * m);
    let reach = d + radius;
    let b = impact * reach;
    let speed = base.amplitude * base.omega;
    let x = (reach * reach - b * b).sqrt() + speed * w.resolved().dt * phase + 1e-9 * d;
    let (c, s) = (angle.cos(), angle.sin());
    w.add_bead(Bead::background(0.0, 0.0)).ok()?;
    w.add_bead(
        Bead::intruder(c * x - s * b, s * x + c * b, radius, mass).moving(-c * speed, -s * speed),
    )
    .ok()?;
    let m_eff = m * mass / (m + mass);
    let rel = |w: &World<S, 2>| {
        let (p, q) = (w.bead(0)?, w.bead(1)?);
        let dv = [q.velocity[0] - p.velocity[0], q.velocity[1] - p.velocity[1]];
        let dp = [q.position[0] - p.position[0], q.position[1] - p.position[1]];
        Some((
            0.5 * m_eff * (dv[0] * dv[0] + dv[1] * dv[1]),
            dp[0].hypot(dp[1]),
            dp[0] * dv[0] + dp[1] * dv[1],
        ))
    };
    let (before, _, _) = rel(&w)?;
    let mut touched = false;
    for _ in 0..(4.0 * n_c) as usize + 40 {
        w.step().ok()?;
        let (e, dist, closing) = rel(&w)?;
        if dist < reach {
            touched = true;
        } else if touched && closing > 0.0 {
            return Some((before, e));
        }
    }
    None
}

/// Regression (fuzz target `bead_bead`, f32): two centres closer than
/// ~1e-19 d have `|delta|² = 0` after underflow; the fallback normal used to
/// be `+x` for both orders, so `f(i, j) == f(j, i)`, not `-f(j, i)`.
#[test]
fn underflowing_separation_keeps_the_third_law() {
    let law = NormalLaw {
        k: 1.0f32,
        gamma: 0.5,
    };
    for (a, b) in [
        (Vec2::new(1e-25f32, 0.0), Vec2::new(0.0f32, 0.0)),
        (Vec2::new(0.0f32, -3e-30), Vec2::new(0.0f32, 0.0)),
        (Vec2::new(-2e-23f32, 1e-23), Vec2::ZERO),
    ] {
        let f = bead_bead(a, b, Vec2::ZERO, Vec2::ZERO, 2.0, law).unwrap();
        let g = bead_bead(b, a, Vec2::ZERO, Vec2::ZERO, 2.0, law).unwrap();
        assert_eq!(bits(f), bits(-g), "{a:?} {b:?}: {f:?} vs {g:?}");
        // It pushes i away from j along the dominant axis.
        assert!(f.x * (a.x - b.x) + f.y * (a.y - b.y) > 0.0);
    }
    // Coincident centres: defined, +x (the world applies f and -f).
    let f = bead_bead(
        Vec2::ZERO,
        Vec2::<f32>::ZERO,
        Vec2::ZERO,
        Vec2::ZERO,
        2.0,
        law,
    );
    assert_eq!(f, Some(Vec2::new(2.0, 0.0)));
}

/// Regression (fuzz target `bead_wall`, f64): with `mu_k dt` 80 units of
/// the last place below 1, rounding made one step's friction impulse
/// exceed `|v_t|` by a relative 4e-15. Validation now stops at
/// `1 - 2^-20`, and a rate just below that never reverses `v_t`.
#[test]
fn friction_rate_limit_has_a_rounding_margin() {
    let mut p = Params {
        time_step: TimeStep::Direct(1e-6),
        ..Params::default()
    };
    p.mu_k = (1.0 - f64::EPSILON * 80.0) / 1e-6;
    assert!(matches!(
        p.validate(),
        Err(Error::TimeStepTooLargeForFriction { .. })
    ));
    p.mu_k = (MU_K_DT_LIMIT - 1e-9) / 1e-6;
    assert!(p.validate().is_ok());
    // At the limit, across masses and directions, in f32 and f64.
    let mut s = 3u64;
    for _ in 0..20_000 {
        let a = lcg(&mut s) * std::f64::consts::TAU;
        let r = 19.0 + 0.4 * lcg(&mut s);
        let v = [2.0 * lcg(&mut s) - 1.0, 2.0 * lcg(&mut s) - 1.0];
        let m = 0.05 + 20.0 * lcg(&mut s);
        let c = [20.0, 1.0, 0.5, 0.1, MU_K_DT_LIMIT * (1.0 - 1e-12), m, 5.0];
        friction_holds::<f32>([r * a.cos(), r * a.sin()], v, c);
        friction_holds::<f64>([r * a.cos(), r * a.sin()], v, c);
    }
}

/// What is, and is not, exactly true of energy in a collision. Continuous
/// time: every `eps < 1` loses energy. The discrete step starts and ends the
/// contact between steps, which moves the rebound either way: at the
/// coarsest allowed `n = 10`, `eps = 0.999` collisions gain up to 1.9 % of
/// their kinetic energy, and the `collision` fuzz target found `eps =
/// 0.9889` gaining 0.037 % (pinned here). Both are unresolved in the sense
/// of `collisions_dissipate`, and inside its gain bound `6 / n²`; at the
/// default 50 steps per contact, `eps = 0.999` loses energy head-on.
#[test]
fn near_elastic_collisions_at_coarse_steps_can_gain_a_little() {
    let head_on = |n_c: f64| {
        (0..60)
            .filter_map(|i| collide::<f64>(0.999, n_c, 1.0, 1.0, 0.0, f64::from(i) / 20.0, 0.3))
            .map(|(before, after)| (after / before).sqrt())
            .fold(0.0f64, f64::max)
    };
    // Head-on rebound speed ratio: above 1, but by less than 2.5e-3.
    let worst = head_on(10.0);
    assert!(
        worst > 1.0 && worst < 1.0025,
        "worst head-on rebound {worst}"
    );
    assert!(head_on(50.0) < 1.0);
    // The fuzzer's oblique case: a 0.5 d, 1.17 m intruder at impact
    // parameter 0.527, eps 0.9889, 10.01 steps per contact.
    let (before, after) = collide::<f64>(0.98889, 10.0145, 0.5, 1.1722, 0.52733, 0.0, 1.46e-4)
        .expect("the collision completes");
    let gain = after / before;
    assert!(gain > 1.0 && gain < 1.002, "oblique gain {gain}");
    assert!(!collisions_dissipate(
        0.98889,
        10.0145 * (2.0 * 1.1722 / 2.1722f64).sqrt()
    ));
}

/// The measured constant behind `DISCRETE_COLLISION_GAIN`: elastic
/// collisions (`eps = 1`) over sizes, masses, impact parameters and entry
/// phases gain at most ~3.71 / n² of their normal energy, below the bound 6
/// (and the gain is real: above 2 / n² at its worst).
#[test]
fn elastic_gain_is_second_order_and_inside_its_bound() {
    let kinds = [(1.0, 1.0), (0.5, 1.17), (2.0, 8.0), (3.0, 0.5)];
    for n_c in [10.0, 20.0, 40.0, 100.0] {
        let mut worst = 0.0f64;
        for &(radius, mass) in &kinds {
            for i in 0..12 {
                let impact = 0.95 * f64::from(i) / 11.0;
                for j in 0..8 {
                    let phase = f64::from(j) / 8.0;
                    if let Some((before, after)) =
                        collide::<f64>(1.0, n_c, radius, mass, impact, phase, 0.3)
                    {
                        let n_pair = n_c * (2.0 * mass / (1.0 + mass)).sqrt();
                        let normal = before * (1.0 - impact * impact);
                        worst = worst.max((after - before) / normal * n_pair * n_pair);
                    }
                }
            }
        }
        assert!(
            worst > 2.0 && worst < DISCRETE_COLLISION_GAIN,
            "n {n_c}: {worst}"
        );
    }
}

/// A snapshot taken mid-run continues bit for bit (every scalar).
#[test]
fn snapshots_continue_bit_exactly() {
    fn check<S: Scalar>() {
        let rng = &mut Lcg(11);
        let steel = swirl_kernel::IntruderAt {
            radius: 0.67,
            mass: 10.04,
            distance: 5.0,
            angle: 1.0,
        };
        let mut w = World::<S, 128>::place(&Params::default(), 100, &[steel], rng).unwrap();
        w.run(700).unwrap();
        let mut buf = vec![0u8; World::<S, 128>::MAX_STATE_LEN];
        let n = w.write_state(&mut buf).unwrap();
        let mut back = World::<S, 128>::read_state(&buf[..n]).unwrap();
        w.run(900).unwrap();
        back.run(900).unwrap();
        assert_eq!(w.state_digest(), back.state_digest(), "{}", S::NAME);
        assert_eq!(w.drive_direction(), back.drive_direction());
    }
    check::<f32>();
    check::<f64>();
    #[cfg(feature = "fixed")]
    {
        check::<swirl_kernel::Q16_48>();
        check::<swirl_kernel::Q32_32>();
    }
}

/// `rand_core` generator for placement.
struct Lcg(u64);

impl rand_core::TryRng for Lcg {
    type Error = core::convert::Infallible;
    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }
    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        Ok(self.0)
    }
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
        for b in dst {
            *b = self.try_next_u64()? as u8;
        }
        Ok(())
    }
}
