//! The LAMMPS input of any scenario's model: `pair_style granular` with a
//! `hooke` normal law and velocity damping per pair of bead kinds (the
//! kernel's `gamma = c(eps) sqrt(m_eff k)` as it is, per pair), one
//! `wall/gran hooke` per kind (its `gamma_n = gamma / m` and the viscous
//! friction `gamma_t = mu_k`, mass-scaled by LAMMPS as `mu_k m`, capped at
//! `mu_C |F_n|`), the drive as `fix gravity` (the body force `m A w² u`)
//! and the bottom friction `-mu_b m v` as `fix viscous` with the drag
//! scaled per kind by its mass.

use swirl_host::scenario::Scenario;
use swirl_kernel::BeadState;
use swirl_kernel::params::damping_factor;

/// The distinct (radius, mass) kinds of `beads`, background first: LAMMPS
/// atom types `1..`.
pub fn kinds(beads: &[BeadState]) -> Vec<(f64, f64)> {
    let mut kinds: Vec<(f64, f64)> = Vec::new();
    let mut by_background: Vec<&BeadState> = beads.iter().filter(|b| !b.intruder).collect();
    by_background.extend(beads.iter().filter(|b| b.intruder));
    for b in by_background {
        if !kinds.contains(&(b.radius, b.mass)) {
            kinds.push((b.radius, b.mass));
        }
    }
    kinds
}

/// The atom type (1-based) of bead `b`.
pub fn type_of(kinds: &[(f64, f64)], b: &BeadState) -> usize {
    kinds
        .iter()
        .position(|&k| k == (b.radius, b.mass))
        .map_or(1, |i| i + 1)
}

/// The data file of `beads` (positions and velocities, cm and cm/s).
pub fn data(scenario: &Scenario, beads: &[BeadState]) -> String {
    let kinds = kinds(beads);
    let half = scenario.plate_radius * 1.2 + 1.0;
    let mut text = format!(
        "swirl-bench second-opinion ({} beads)\n\n{} atoms\n{} atom types\n\n\
         {lo} {half} xlo xhi\n{lo} {half} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n",
        beads.len(),
        beads.len(),
        kinds.len(),
        lo = -half,
    );
    for (i, b) in beads.iter().enumerate() {
        let [x, y] = b.position;
        text.push_str(&format!(
            "{} {} {:e} 1.0 {x:e} {y:e} 0.0\n",
            i + 1,
            type_of(&kinds, b),
            2.0 * b.radius
        ));
    }
    text.push_str("\nVelocities\n\n");
    for (i, b) in beads.iter().enumerate() {
        let [vx, vy] = b.velocity;
        text.push_str(&format!("{} {vx:e} {vy:e} 0.0 0.0 0.0 0.0\n", i + 1));
    }
    text
}

/// The input deck: run `steps` steps from `data_file`, dumping every bead
/// every `every` steps into `dump_file`.
pub fn deck(
    scenario: &Scenario,
    beads: &[BeadState],
    steps: u64,
    every: u64,
    data_file: &str,
    dump_file: &str,
) -> Result<String, String> {
    let r = scenario.resolved().map_err(|e| e.to_string())?;
    let p = r.params;
    let (k, dt) = (r.stiffness, r.dt);
    let c = damping_factor(p.eps);
    let kinds = kinds(beads);
    let mut d = format!(
        "# swirl-bench second-opinion: the scenario's model in LAMMPS (CGS, plate frame).\n\
         dimension 2\nunits cgs\natom_style sphere\nboundary f f p\nread_data {data_file}\n"
    );
    for (t, &(_, mass)) in kinds.iter().enumerate() {
        d.push_str(&format!("set type {} mass {mass:e}\n", t + 1));
    }
    d.push_str("comm_modify vel yes\npair_style granular\n");
    for (i, &(_, mi)) in kinds.iter().enumerate() {
        for (j, &(_, mj)) in kinds.iter().enumerate().skip(i) {
            // The kernel's pair law: gamma = c sqrt(m_eff k), as a damping
            // force -gamma v_n (`damping velocity`); no tangential force.
            let gamma = c * (k * mi * mj / (mi + mj)).sqrt();
            d.push_str(&format!(
                "pair_coeff {} {} hooke {k:e} {gamma:e} tangential linear_nohistory 0.0 0.0 damping velocity\n",
                i + 1,
                j + 1
            ));
        }
    }
    let skin = 0.1 * 2.0 * p.bead_radius;
    d.push_str(&format!(
        "neighbor {skin:e} bin\nneigh_modify delay 0 every 1 check yes\ntimestep {dt:e}\nfix integrate all nve\n"
    ));
    for (t, &(_, mass)) in kinds.iter().enumerate() {
        // wall/gran hooke: F_n = k xi - m gamma_n v_n, F_t = -m gamma_t v_t
        // capped at xmu |F_n| (dampflag 1): gamma_n = gamma / m.
        let gn = c * (k / mass).sqrt();
        d.push_str(&format!(
            "group kind{n} type {n}\nfix wall{n} kind{n} wall/gran hooke {k:e} 0.0 {gn:e} {mu_k:e} {mu_c:e} 1 zcylinder {radius:e}\n",
            n = t + 1,
            mu_k = p.mu_k,
            mu_c = p.mu_c,
            radius = p.plate_radius,
        ));
    }
    d.push_str(&format!(
        "variable ux equal cos({w:e}*step*{dt:e})\nvariable uy equal sin({w:e}*step*{dt:e})\n\
         fix drive all gravity {accel:e} vector v_ux v_uy 0.0\n",
        w = p.omega,
        accel = p.amplitude * p.omega * p.omega,
    ));
    if p.mu_b > 0.0 {
        // fix viscous: F = -gamma_t v with gamma_t = mu_b m_t per type.
        let m = kinds.first().map_or(p.bead_mass, |k| k.1);
        d.push_str(&format!("fix bottom all viscous {:e}", p.mu_b * m));
        for (t, &(_, mass)) in kinds.iter().enumerate().skip(1) {
            d.push_str(&format!(" scale {} {:e}", t + 1, mass / m));
        }
        d.push('\n');
    }
    d.push_str(&format!(
        "fix plane all enforce2d\nthermo 0\n\
         dump snap all custom {every} {dump_file} id type x y vx vy\n\
         dump_modify snap sort id format float %.12g\nrun {steps}\n"
    ));
    Ok(d)
}

/// Bead states (positions, velocities) of every frame of a LAMMPS dump
/// `text` of `ids` beads, in id order; radius, mass and intruder flag from
/// `template`.
pub fn read_frames(text: &str, template: &[BeadState]) -> Result<Vec<Vec<BeadState>>, String> {
    let mut frames = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if !line.starts_with("ITEM: ATOMS") {
            continue;
        }
        let mut frame = template.to_vec();
        for b in frame.iter_mut() {
            let row = lines.next().ok_or("lammps dump: a frame is cut short")?;
            let v: Vec<f64> = row
                .split_whitespace()
                .map(|w| w.parse().map_err(|_| format!("lammps dump: `{row}`")))
                .collect::<Result<_, _>>()?;
            let [_, _, x, y, vx, vy] = v[..] else {
                return Err(format!("lammps dump: `{row}`"));
            };
            b.position = [x, y];
            b.velocity = [vx, vy];
        }
        frames.push(frame);
    }
    Ok(frames)
}
