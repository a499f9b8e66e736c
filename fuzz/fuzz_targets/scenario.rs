//! The host's scenario parser (`swirl_host::scenario`) on arbitrary text
//! and `--set` overrides.
//!
//! Invariants: parsing never panics; an accepted scenario writes back
//! (`to_toml`) to text that parses to the same scenario; an accepted
//! scenario's kernel parameters validate (the parser ran the kernel's
//! checks).
#![no_main]

use libfuzzer_sys::fuzz_target;
use swirl_host::scenario::{Scenario, apply_override, parse_table};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // Lines starting with `--set ` are overrides, the rest scenario text.
    let (sets, body): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with("--set "));
    let body = body.join("\n");
    let Ok(mut table) = parse_table(&body) else {
        return;
    };
    for s in &sets {
        let _ = apply_override(&mut table, &s["--set ".len()..]);
    }
    let Ok(scenario) = Scenario::from_table(table) else {
        return;
    };
    let written = scenario.to_toml();
    let again = Scenario::from_toml_str(&written)
        .unwrap_or_else(|e| panic!("written scenario does not parse: {e}\n{written}"));
    assert_eq!(
        again, scenario,
        "round trip changed the scenario:\n{written}"
    );
    assert!(scenario.params().validate().is_ok());
});
