//! The house rules on the sources that a compiler does not check: no function over 150
//! lines and at most four over 100 in core/src, src and fmu/*/src (`scripts/long-functions`,
//! which lists the longest).
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::process::Command;

#[test]
fn no_function_is_over_150_lines_and_at_most_four_over_100() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("python3")
        .arg(format!("{root}/scripts/long-functions"))
        .args(["--most", "5"])
        .output()
        .expect("python3 runs scripts/long-functions");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "scripts/long-functions:\n{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains(" over 150, of "), "{text}");
}
