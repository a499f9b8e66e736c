//! `swirl validate` bad input: one line naming the problem, exit code 2,
//! no JSON written.

mod common;

fn swirl(args: &[&str]) -> (i32, String) {
    common::swirl_in(None, args)
}

#[test]
fn unknown_preset_is_bad_input() {
    let json = std::env::temp_dir().join("swirl-validate-unknown.json");
    let _ = std::fs::remove_file(&json);
    let (code, err) = swirl(&[
        "validate",
        "--preset",
        "nope",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("nope"), "{err}");
    assert!(!json.exists());
}

#[test]
fn too_few_seeds_names_the_flag() {
    let (code, err) = swirl(&["validate", "--preset", "fig7", "--seeds", "1", "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--seeds"), "{err}");
}

#[test]
fn bad_override_names_the_key() {
    let (code, err) = swirl(&["validate", "--preset", "fig7", "--set", "eps=2", "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("eps"), "{err}");
}

#[test]
fn resolve_outside_the_unit_interval_is_bad_input() {
    for rel in ["0", "1.5", "nan"] {
        let (code, err) = swirl(&["validate", "--preset", "fig7", "--resolve", rel, "--quiet"]);
        assert_eq!(code, 2, "{rel}: {err}");
        assert!(err.contains("--resolve"), "{rel}: {err}");
    }
}

#[test]
fn max_seeds_below_the_pilot_names_the_flag() {
    let (code, err) = swirl(&[
        "validate",
        "--preset",
        "fig7",
        "--resolve",
        "0.1",
        "--seeds",
        "8",
        "--max-seeds",
        "4",
        "--quiet",
    ]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("--max-seeds"), "{err}");
}
