//! The coarse-grained fields (`swirl_host::fields`, docs/fields.md) on
//! exact cases, with the beads read back from a kernel world in every
//! scalar (plate frame):
//!
//! - a hexagonal lattice of equal disks (spacing `s = 2a (1 + 1e-5)`,
//!   nearly touching: f32 positions need the gap) gives its packing fraction `pi a² / (sqrt(3)/2 s²)`
//!   (`pi / (2 sqrt 3)` = 0.9069 touching) wherever the kernel lies inside
//!   the lattice;
//! - a solid-body rotation `v = Omega × x` gives `V = Omega × x` at every
//!   interior field point, `v_r = 0`, `v_theta = Omega r` within the ring's
//!   half-width, and `T = 0` to rounding;
//! - the number density integrates to the number of beads.
//!
//! The tolerances are derived. A kernel sum over a lattice equals the mean
//! density times `sum_G W^(G) e^{iG.x}` over the reciprocal lattice
//! (Poisson summation), so its relative error is at most `sum_{G != 0}
//! |W^(G)|`; the same holds for the midpoint rule of the density's
//! integral over the square grid of field points (reciprocal lattice
//! `2 pi / h`). [`aliasing_bound`] computes that sum from Lucy's Fourier
//! transform. The velocity estimate is exact for a linear flow, so its
//! error is the read-back's deviation `delta` from `Omega × x` (measured)
//! passed through the local-linear weights (measured: at most 0.55 delta
//! in f32 and fixed point; allowed 10 delta), plus the fit's own f64
//! rounding (measured 7e-15 cm/s at `Omega R` = 13.8 cm/s; allowed 1e-14
//! `Omega R`); `T` is a least-squares residual, so at most `delta² / 2`,
//! plus the rounding of sums of `m |v|²` (measured 4.5e-14 cm²/s²;
//! allowed 5e-15 `(Omega R)²` = 9.5e-13).

use std::collections::BTreeMap;
use std::f64::consts::PI;
use swirl_host::fields::{Fields, Spec};
use swirl_kernel::scenes::FIG1_PLATE;
use swirl_kernel::{Bead, BeadState, Fixed, Q32_32, Scalar, World};

/// The rotation rate of the solid-body case (rad/s).
const OMEGA: f64 = 2.0;

/// Lucy's 2D Fourier transform at wavenumber `k`: `2 pi int_0^c W(r)
/// J0(k r) r dr`, both integrals by the midpoint rule (J0 from its
/// integral `(1/pi) int_0^pi cos(z sin t) dt`; 400 × 400 points resolve
/// `k c` up to 100 to better than 1e-8 of W^(0) = 1).
fn lucy_transform(k: f64, c: f64) -> f64 {
    let n = 400;
    let j0 = |z: f64| {
        (0..n)
            .map(|i| (z * ((f64::from(i) + 0.5) * PI / f64::from(n)).sin()).cos())
            .sum::<f64>()
            / f64::from(n)
    };
    let dr = c / f64::from(n);
    (0..n)
        .map(|i| {
            let r = (f64::from(i) + 0.5) * dr;
            let s = r / c;
            let w = 5.0 / (PI * c * c) * (1.0 + 3.0 * s) * (1.0 - s).powi(3);
            2.0 * PI * w * j0(k * r) * r * dr
        })
        .sum()
}

/// `sum_{G != 0} |W^(G)|` over the reciprocal lattice with basis `b1`,
/// `b2`, out to `|G| c <= 100`; the tail beyond decays as `(G c)^-4.5`
/// (Lucy's third derivative jumps at `c`) and adds under 1 % of the sum.
fn aliasing_bound(b1: [f64; 2], b2: [f64; 2], c: f64) -> f64 {
    let mut by_length: BTreeMap<u64, (f64, u32)> = BTreeMap::new();
    for m in -40i32..=40 {
        for n in -40i32..=40 {
            let g = [
                f64::from(m) * b1[0] + f64::from(n) * b2[0],
                f64::from(m) * b1[1] + f64::from(n) * b2[1],
            ];
            let k = g[0].hypot(g[1]);
            if (m, n) == (0, 0) || k * c > 100.0 {
                continue;
            }
            let e = by_length.entry((k * 1e6).round() as u64).or_insert((k, 0));
            e.1 += 1;
        }
    }
    by_length
        .values()
        .map(|&(k, count)| f64::from(count) * lucy_transform(k, c).abs())
        .sum::<f64>()
        * 1.01
}

/// The lattice's beads within `R - a` of the centre in a world of scalar
/// `S`, each moving as the solid-body rotation; read back.
fn lattice<S: Scalar>(spacing: f64) -> Vec<BeadState> {
    let p = FIG1_PLATE;
    let mut w = World::<S, 512>::new(&p).unwrap();
    let reach = p.plate_radius - p.bead_radius - 1e-6;
    let rows = (reach / (spacing * 0.75f64.sqrt())).ceil() as i32;
    for j in -rows..=rows {
        let y = f64::from(j) * spacing * 0.75f64.sqrt();
        let shift = if j % 2 == 0 { 0.0 } else { 0.5 * spacing };
        for i in -rows - 1..=rows + 1 {
            let x = f64::from(i) * spacing + shift;
            if x.hypot(y) <= reach {
                w.add_bead(Bead::background(x, y).moving(-OMEGA * y, OMEGA * x))
                    .unwrap();
            }
        }
    }
    (0..w.len()).filter_map(|i| w.bead(i)).collect()
}

fn check<S: Scalar>() {
    let p = FIG1_PLATE;
    let a = p.bead_radius;
    let s = 2.0 * a * (1.0 + 1e-5);
    let beads = lattice::<S>(s);
    let spec = Spec {
        width: Spec::default_width(a),
        plate_radius: p.plate_radius,
    };
    let c = spec.width;
    let mut f = Fields::new(spec).unwrap();
    let cm = {
        let n = beads.len() as f64;
        let sum = beads.iter().fold([0.0; 2], |m, b| {
            [m[0] + b.position[0], m[1] + b.position[1]]
        });
        [sum[0] / n, sum[1] / n]
    };
    f.add(&beads, cm);
    let name = S::NAME;

    // Packing fraction where the kernel lies inside the lattice.
    let exact = PI * a * a / (0.75f64.sqrt() * s * s);
    let g = 4.0 * PI / (3f64.sqrt() * s);
    let lattice_bound = aliasing_bound([g * 0.75f64.sqrt(), -g * 0.5], [0.0, g], c);
    let edge = p.plate_radius - a - s;
    let rings = f.radial_plate();
    let dr = spec.ring_width();
    let inner: Vec<_> = rings
        .iter()
        .filter(|r| r.r + 0.5 * dr + c <= edge)
        .collect();
    assert!(inner.len() >= 10, "{name}: {} interior rings", inner.len());
    let worst = inner
        .iter()
        .map(|r| (r.phi - exact).abs() / exact)
        .fold(0.0, f64::max);
    println!(
        "{name}: phi exact {exact:.6}, interior rings {:.6}..{:.6}, worst relative error {worst:.2e}, bound {lattice_bound:.2e}",
        inner.iter().map(|r| r.phi).fold(f64::MAX, f64::min),
        inner.iter().map(|r| r.phi).fold(0.0, f64::max)
    );
    assert!(
        worst <= lattice_bound,
        "{name}: {worst:e} > {lattice_bound:e}"
    );

    // The map's interior cells, point by point: phi, V = Omega × x, T.
    let deviation = beads
        .iter()
        .map(|b| {
            let [x, y] = b.position;
            (b.velocity[0] + OMEGA * y).hypot(b.velocity[1] - OMEGA * x)
        })
        .fold(0.0, f64::max);
    let speed = OMEGA * p.plate_radius;
    let v_tol = 10.0 * deviation + 1e-14 * speed;
    let t_tol = 0.5 * deviation * deviation + 5e-15 * speed * speed;
    let (mut cells, mut worst_off, mut worst_t) = (0, 0.0f64, 0.0f64);
    for [x, y, phi, _, vx, vy, t] in f.map() {
        if x.hypot(y) + c > edge {
            continue;
        }
        cells += 1;
        assert!(
            (phi - exact).abs() <= lattice_bound * exact,
            "{name}: phi {phi} at {x}, {y}"
        );
        let off = (vx + OMEGA * y).hypot(vy - OMEGA * x);
        assert!(off <= v_tol, "{name}: V off by {off:e} at {x}, {y}");
        (worst_off, worst_t) = (worst_off.max(off), worst_t.max(t));
        assert!((0.0..=t_tol).contains(&t), "{name}: T = {t:e} at {x}, {y}");
    }
    assert!(cells > 1000, "{name}: {cells} interior cells");
    println!(
        "{name}: read-back deviation from Omega x {deviation:.2e} cm/s; over {cells} interior cells |V - Omega x| <= {worst_off:.2e} (tolerance {v_tol:.2e}), T <= {worst_t:.2e} (tolerance {t_tol:.2e})"
    );

    // The rings: v_r = 0, v_theta = Omega r within the ring's half-width.
    for r in &inner {
        assert!(r.v_r.abs() <= v_tol, "{name}: {r:?}");
        assert!(
            (r.v_theta - OMEGA * r.r).abs() <= OMEGA * 0.5 * dr + v_tol,
            "{name}: {r:?}"
        );
        assert!((0.0..=t_tol).contains(&r.temperature), "{name}: {r:?}");
    }

    // The integral of n over the grid, and over the rings: N.
    let h = f.plate.spacing;
    let grid_bound = aliasing_bound([2.0 * PI / h, 0.0], [0.0, 2.0 * PI / h], c);
    let n = beads.len() as f64;
    let over_grid: f64 = f.map().iter().map(|m| m[3] * h * h).sum();
    let over_rings: f64 = rings.iter().map(|r| r.n * r.area).sum();
    println!(
        "{name}: {n} beads, integral of n {over_grid:.12} (grid), {over_rings:.12} (rings), bound {:.2e}",
        grid_bound * n
    );
    assert!(
        (over_grid - n).abs() <= grid_bound * n + 1e-12 * n,
        "{name}: {over_grid}"
    );
    assert!(
        (over_rings - n).abs() <= grid_bound * n + 1e-12 * n,
        "{name}: {over_rings}"
    );
}

#[test]
fn lattice_rotation_and_mass_f64() {
    check::<f64>();
}

#[test]
fn lattice_rotation_and_mass_f32() {
    check::<f32>();
}

#[test]
fn lattice_rotation_and_mass_fixed() {
    check::<Fixed>();
    check::<Q32_32>();
}
