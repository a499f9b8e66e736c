//! `swirl validate` bad input: one line naming the problem, exit code 2,
//! no JSON written.

use std::process::Command;

fn swirl(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args(args)
        .output()
        .expect("run swirl");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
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
