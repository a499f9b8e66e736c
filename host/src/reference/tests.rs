//! The reference against the exact cases of docs/physics.md.

use super::*;

fn bead(x: f64, y: f64, vx: f64, vy: f64) -> Body {
    Body {
        pos: [x, y],
        vel: [vx, vy],
        radius: 0.3,
        mass: 0.39,
        intruder: false,
    }
}

/// Params with the drive made negligible (tiny A) but a valid k and dt.
fn still(eps: f64, steps_per_contact: f64) -> Params {
    Params {
        amplitude: 1e-9,
        eps,
        mu_k: 0.0,
        mu_c: 0.0,
        stiffness: Stiffness::Direct(1.0e7),
        time_step: TimeStep::PerContact(steps_per_contact),
        ..Params::default()
    }
}

/// docs/physics.md §1, unclamped convention: head-on rebound of two beads,
/// `v_out / v_in = eps`, contact lasting `t_c = pi / w_d`.
#[test]
fn bead_bead_restitution_matches_physics_md_1() {
    for eps in [0.3, 0.6, 0.9, 0.96, 1.0] {
        let v = 10.0;
        let mut r = Reference::new(
            &still(eps, 500.0),
            vec![bead(-0.31, 0.0, v, 0.0), bead(0.31, 0.0, -v, 0.0)],
        );
        let (mut start, mut end) = (None, None);
        while end.is_none() {
            r.step();
            let touching = !r.contacts().is_empty();
            match (touching, start) {
                (true, None) => start = Some(r.time()),
                (false, Some(_)) => end = Some(r.time()),
                _ => {}
            }
        }
        let out = r.beads[1].vel[0] - r.beads[0].vel[0];
        let measured = out / (2.0 * v);
        assert!((measured / eps - 1.0).abs() < 5e-3, "eps {eps}: {measured}");
        let c = r.constants;
        let t_c = (0.5 * 0.39 / c.k).sqrt() * (PI * PI + eps.ln().powi(2)).sqrt();
        let took = end.unwrap() - start.unwrap();
        eprintln!(
            "bead-bead eps {eps}: measured {measured:.6}, t/t_c {:.5}",
            took / t_c
        );
        assert!(
            (took / t_c - 1.0).abs() < 0.02,
            "eps {eps}: {took} vs {t_c}"
        );
    }
}

/// docs/physics.md §1 against the wall (`m_eff = m`).
#[test]
fn bead_wall_restitution_matches_physics_md_1() {
    for eps in [0.3, 0.6, 0.9, 0.96, 1.0] {
        let v = 10.0;
        let x0 = 6.9 - 0.3 - 0.01;
        let mut r = Reference::new(&still(eps, 500.0), vec![bead(x0, 0.0, v, 0.0)]);
        while r.beads[0].vel[0] > 0.0 || !r.contacts().is_empty() {
            r.step();
        }
        let measured = -r.beads[0].vel[0] / v;
        eprintln!("bead-wall eps {eps}: measured {measured:.6}");
        assert!((measured / eps - 1.0).abs() < 5e-3, "eps {eps}: {measured}");
    }
}

/// docs/physics.md §2(b): the steady lag of a single bead sliding on the
/// wall with Coulomb friction,
/// `theta = atan(mu_C) + asin(mu_C l / (A sqrt(1 + mu_C²)))`, at
/// A = 2.5 cm and 4.0 cm (R = 4.5 cm, a = 0.3 cm, w = 7.54 1/s).
#[test]
fn single_bead_coulomb_lag_matches_physics_md_2b() {
    for a in [2.5, 4.0] {
        let p = Params {
            plate_radius: 4.5,
            amplitude: a,
            omega: 7.54,
            ..Params::default()
        };
        let l = 4.5 - 0.3;
        let mu: f64 = 0.5;
        // On the wall, along the drive direction, moving with speed w l.
        let mut r = Reference::new(&p, vec![bead(l, 0.0, 0.0, 7.54 * l)]);
        let period = 2.0 * PI / 7.54;
        let steps = (period / r.constants.dt).round() as u64;
        for _ in 0..(8 * steps) {
            r.step();
        }
        let (mut sx, mut sy) = (0.0, 0.0);
        for _ in 0..steps {
            r.step();
            let [x, y] = r.beads[0].pos;
            let lag = 7.54 * r.time() - y.atan2(x);
            sx += lag.cos();
            sy += lag.sin();
        }
        let measured = sy.atan2(sx).to_degrees();
        let want = (mu.atan() + (mu * l / (a * (1.0 + mu * mu).sqrt())).asin()).to_degrees();
        eprintln!("Coulomb lag A {a}: measured {measured:.3} deg, formula {want:.3} deg");
        assert!((measured - want).abs() < 0.5, "A {a}: {measured} vs {want}");
    }
}

/// docs/physics.md §2f: a lone bead with bottom friction only, started
/// on its steady orbit (`z0 = C`, `v0 = i w C`, `C = -A w / (w - i
/// mu_b)`: no transient, no drift) stays on it, `z = C e^{iwt}`. At
/// `mu_b = w` the lab lag is 45°. One period; the difference is the
/// integrator's first-order error (kernel's: 2.2e-5 A over three
/// periods, `tests/tests/bottom_friction.rs`), 1e-4 A bounds it.
#[test]
fn lone_bead_with_bottom_friction_keeps_its_steady_orbit_physics_md_2f() {
    let (a, w) = (1.8, 7.54);
    let mu = w;
    let p = Params {
        amplitude: a,
        omega: w,
        mu_b: mu,
        ..Params::default()
    };
    // C = -A w (w + i mu) / (w² + mu²).
    let n = w * w + mu * mu;
    let c = [-a * w * w / n, -a * w * mu / n];
    let mut r = Reference::new(&p, vec![bead(c[0], c[1], -w * c[1], w * c[0])]);
    let steps = (2.0 * PI / w / r.constants.dt).round() as u64;
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        r.step();
        let (cos, sin) = ((w * r.time()).cos(), (w * r.time()).sin());
        let z = [c[0] * cos - c[1] * sin, c[0] * sin + c[1] * cos];
        let [x, y] = r.beads[0].pos;
        worst = worst.max((x - z[0]).hypot(y - z[1]) / a);
    }
    eprintln!("bottom friction, steady orbit: max |z - C e^(iwt)| / A = {worst:.2e}");
    assert!(worst < 1e-4, "{worst}");
    // The lab-frame lag behind the plate: atan(w / mu_b) = 45°.
    let [x, y] = r.beads[0].pos;
    let lab = [x + a * (w * r.time()).cos(), y + a * (w * r.time()).sin()];
    let lag = (w * r.time() - lab[1].atan2(lab[0])).to_degrees();
    let lag = (lag + 180.0).rem_euclid(360.0) - 180.0;
    assert!((lag - 45.0).abs() < 0.01, "lag {lag} deg");
}

#[test]
fn constants_follow_physics_md() {
    let c = Constants::new(&Params::default());
    let v = 1.8 * 2.0 * PI * 1.2 / 0.003;
    assert!((c.k / (0.39 * v * v) - 1.0).abs() < 1e-14);
    // gamma = -2 m_eff ln(eps) / t_c with t_c = 50 dt.
    let m_eff = 0.195;
    let gamma = -2.0 * m_eff * 0.96_f64.ln() / (50.0 * c.dt);
    assert!((c.gamma(m_eff) / gamma - 1.0).abs() < 1e-12);
}
