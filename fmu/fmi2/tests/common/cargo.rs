//! Building what the tests load: the example FMU library and workspace cdylibs, with cargo in
//! the profile of the test binary. Shared by the tests of fmi2-export, of cdpr-pack and of
//! the cdpr CLI (which include this file by `#[path]`); it needs only std.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// Build `--example oscillator` of fmi2-export (a no-op when up to date) in the profile of
/// this test binary and return the path of the cdylib.
pub fn example_library() -> PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let profile_dir = cargo_build(&["-p", "fmi2-export", "--example", "oscillator"]);
        library_in(&profile_dir.join("examples"), "oscillator")
    })
    .clone()
}

/// Run `cargo build <args>` in the profile of this test binary (a no-op when up to date:
/// `cargo test` builds with that profile) and return its folder target/<profile>.
pub fn cargo_build(args: &[&str]) -> PathBuf {
    // target/<profile>/deps/<test binary>
    let exe = std::env::current_exe().expect("current_exe");
    let profile_dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>")
        .to_path_buf();
    let release = profile_dir.file_name().is_some_and(|n| n == "release");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.arg("build").args(args);
    if release {
        cmd.arg("--release");
    } else {
        cmd.args(["--profile", "test"]);
    }
    let status = cmd.status().expect("run cargo build");
    assert!(status.success(), "cargo build {} failed", args.join(" "));
    profile_dir
}

/// The shared library `stem` (without the platform's prefix and suffix) in `dir`, which
/// must exist.
pub fn library_in(dir: &std::path::Path, stem: &str) -> PathBuf {
    let lib = dir.join(format!(
        "{}{stem}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    assert!(lib.is_file(), "{} missing", lib.display());
    lib
}

/// Run this test binary's test `panic_child` alone, with the environment variable `env`
/// set (the child of a test that a panic is logged, not printed), and check that it passed,
/// printed "child done" and no "panicked" (Rust's default panic hook prints "thread ...
/// panicked at ...").
pub fn assert_panic_child_quiet(env: &str) {
    let exe = std::env::current_exe().expect("current_exe");
    let out = Command::new(exe)
        .args(["--exact", "panic_child", "--nocapture", "--test-threads=1"])
        .env(env, "1")
        .output()
        .expect("run the panic child");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("child done"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}
