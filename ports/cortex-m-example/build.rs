//! Picks the `memory.x` of the QEMU board that matches the target, and
//! links defmt's section script when the `defmt` feature is on.

use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let board = match target.as_str() {
        "thumbv7em-none-eabihf" => "mps2-an386",
        "thumbv7m-none-eabi" => "lm3s6965evb",
        other => panic!("no QEMU board for target {other:?} (add its memory.x)"),
    };
    let out = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    let memory = fs::read(format!("memory/{board}.x")).expect("memory file");
    fs::write(out.join("memory.x"), memory).expect("write memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg=-Tlink.x");
    if env::var_os("CARGO_FEATURE_DEFMT").is_some() {
        println!("cargo:rustc-link-arg=-Tdefmt.x");
    }
    println!("cargo:rustc-env=SWIRL_BOARD={board}");
    println!("cargo:rerun-if-changed=memory");
    println!("cargo:rerun-if-changed=build.rs");
}
