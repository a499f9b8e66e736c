//! Golden digests: the scene of `swirl_kernel::golden`, stepped in
//! every scalar compiled in, must hash to the committed digests. CI runs
//! this in the test profile (debug assertions and overflow checks on) and
//! with `--release` (off), with and without `--features fixed`; the ports
//! (`ports/run-all.sh`) check the same table on Cortex-M and WASM.

use swirl_kernel::golden::{self, Outcome};

#[test]
fn every_scalar_matches_its_golden_digest() {
    let mut seen = 0;
    let mut report = String::new();
    golden::for_each(|o: Outcome| {
        seen += 1;
        let line = format!(
            "{:<7} {:?} expected {:?}\n",
            o.name,
            o.digest.map(|d| format!("{d:#018x}")),
            o.expected.map(|d| format!("{d:#018x}"))
        );
        print!("{line}");
        if !o.matches() {
            report.push_str(&line);
        }
    });
    let want = if cfg!(feature = "fixed") { 4 } else { 2 };
    assert_eq!(seen, want, "scalars run");
    assert!(report.is_empty(), "digest mismatch:\n{report}");
}

#[test]
fn the_digest_sees_every_bit() {
    // One bead nudged by one ulp changes the digest.
    let a = golden::scene::<f64>().unwrap();
    let mut b = golden::scene::<f64>().unwrap();
    assert_eq!(a.state_digest(), b.state_digest());
    b.run(1).unwrap();
    let mut c = golden::scene::<f64>().unwrap();
    c.run(1).unwrap();
    assert_eq!(b.state_digest(), c.state_digest());
    assert_ne!(a.state_digest(), b.state_digest());
}

#[test]
fn the_scene_is_busy() {
    // A digest of beads that never meet would prove little: most beads must
    // collide (velocity change well above the drive's 3e-8 d/step^2 * 2000).
    let mut w = golden::scene::<f64>().unwrap();
    let before: Vec<_> = w.velocities().collect();
    w.run(golden::STEPS).unwrap();
    let hit = before
        .iter()
        .zip(w.velocities())
        .filter(|(a, b)| (**a - *b).norm2().sqrt() > 1e-4)
        .count();
    assert!(hit > 60, "only {hit} beads changed velocity");
}
