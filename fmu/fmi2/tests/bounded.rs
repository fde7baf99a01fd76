//! What the libraries keep and say when an importer is hostile. The cache of
//! configurations is bounded; an fmi2Instantiate refusal says why the resource location was
//! refused whatever loggingOn says; a location that is not UTF-8 is refused; a panic is
//! logged, never printed to the host's stderr. Through the C API of the built libraries.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

mod common;

use common::fmu::Fmu;
use common::*;
use fmi_rs::fmi2::types::*;

/// Resident memory of this process in bytes (/proc/self/statm).
fn rss() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

/// 200 configurations of the controller (hall12's under 200 names: 200 texts;
/// `CDPR_CACHE_CONFIGURATIONS` changes the count) declared one after the other through
/// fmi2_export_describe: the library keeps the last MAX_CONFIGURATIONS (16), so its memory
/// stops growing. It grew by about 330 kB per configuration (+57 MB for 200) when every one
/// was kept until unload.
#[test]
fn the_cache_of_configurations_is_bounded() {
    let fmu = Fmu::load(&workspace_library(
        "cdpr-fmu-controller",
        "cdpr_fmu_controller",
    ));
    // CDPR_CACHE_CONFIGURATIONS=200 for the figure of docs/fmu.md
    let n: usize = std::env::var("CDPR_CACHE_CONFIGURATIONS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200)
        .max(40);
    let dirs: Vec<_> = (0..n)
        .map(|k| packed_resources("hall12", &format!("cache-{k}")).0)
        .collect();
    // the first 20 fill the cache and the allocator's pools
    for d in &dirs[..20] {
        fmu.guid_for(d).unwrap();
    }
    let before = rss();
    for d in &dirs[20..] {
        fmu.guid_for(d).unwrap();
    }
    let grown = rss().saturating_sub(before);
    println!(
        "RSS over {} more configurations: +{:.1} MB",
        n - 20,
        grown as f64 / 1e6
    );
    // unbounded, 40 configurations took +13 MB
    assert!(
        grown < 5_000_000,
        "+{grown} bytes over {} configurations: the cache is not bounded",
        n - 20
    );
    // a configuration evicted is declared again, to the same GUID
    let g = fmu.guid_for(&dirs[0]).unwrap();
    assert_eq!(g, fmu.guid_for(&dirs[0]).unwrap());
}

/// An instantiation refused because the resource location was unusable says why, in the
/// error it logs whatever loggingOn says (the warning about the location is only delivered
/// with logging on).
#[test]
fn a_refused_instantiation_says_why_the_resource_location_was_refused() {
    let fmu = Fmu::load(&workspace_library("cdpr-fmu-plant", "cdpr_fmu_plant"));
    let (dir, _) = packed_resources("hall12", "uri-hall12");
    let guid = fmu.guid_for(&dir).unwrap();
    let cases: [(&[u8], &str); 3] = [
        (
            b"http://example.com/resources",
            "the fmuResourceLocation was refused: 'http://example.com/resources' is not a file: URI",
        ),
        (
            b"file://remote/resources",
            "the fmuResourceLocation was refused: 'file://remote/resources' names the remote host 'remote'",
        ),
        // raw bytes that are not UTF-8: refused, not read as U+FFFD
        (
            b"file:///tmp/caf\xe9/resources",
            "the fmuResourceLocation was refused: it is not UTF-8 (byte 15 of 26 is invalid)",
        ),
    ];
    for (uri, why) in cases {
        let log = match fmu.instantiate_at("uri", 1, &guid, Some(uri), false) {
            Ok(c) => panic!("instantiated: {}", c.text()),
            Err(log) => log,
        };
        let errors: Vec<_> = log
            .iter()
            .filter(|m| m.status == fmi2Status::Error)
            .collect();
        assert!(
            errors
                .iter()
                .any(|m| m.message.starts_with("fmi2Instantiate: wrong GUID")
                    && m.message.contains(why)),
            "{:?}: {log:?}",
            String::from_utf8_lossy(uri)
        );
        assert!(
            !log.iter().any(|m| m.message.contains('\u{fffd}')),
            "{log:?}"
        );
    }
    // the paper's FMU (no configuration needed) is instantiated, with the warning when
    // logging is on
    let c = fmu
        .instantiate_at(
            "uri",
            1,
            &fmu.guid,
            Some(b"file:///tmp/caf\xe9/resources"),
            true,
        )
        .unwrap();
    assert!(
        c.has("fmuResourceLocation ignored: it is not UTF-8"),
        "{}",
        c.text()
    );
}

/// The child of [`a_panic_is_logged_not_printed_to_stderr`]: a deliberate panic in the
/// example's fmi2DoStep (does nothing unless run as that child).
#[test]
fn panic_child() {
    if std::env::var_os("FMI2_PANIC_CHILD").is_none() {
        return;
    }
    let i = instantiate(CS);
    i.init();
    assert_eq!(i.set_boolean(PANIC, true), fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Fatal);
    assert_logged(
        i.log,
        "panic in fmi2DoStep: deliberate test panic in do_step",
    );
    eprintln!("child done");
}

/// A panic inside an FMI call is logged through the importer's logger and not printed to
/// the host's stderr (Rust's default panic hook printed "thread ... panicked at ...").
#[test]
fn a_panic_is_logged_not_printed_to_stderr() {
    cargo::assert_panic_child_quiet("FMI2_PANIC_CHILD");
}

/// A measurement far outside the robot (the fuzzer's pose_meas = (-10, -1000, 10, 0, 1.4,
/// -0.5), where fmi2DoStep(0, 20 s) took 216 s) takes the cheap tension distribution: the
/// step returns fmi2OK and the log says why the tensions are what they are. (How long the
/// step takes is measured by `cargo bench --bench hot_paths`, not here.)
#[test]
fn an_absurd_measurement_takes_the_cheap_path_and_says_why() {
    let fmu = Fmu::load(&workspace_library(
        "cdpr-fmu-controller",
        "cdpr_fmu_controller",
    ));
    let c = fmu
        .instantiate_at("absurd", 1, &fmu.guid, None, true)
        .unwrap();
    assert_eq!(c.init(), fmi2Status::Ok);
    for (k, x) in [-10.0, -1000.0, 10.0, 0.0, 1.4, -0.5].iter().enumerate() {
        assert_eq!(c.set(&format!("pose_meas[{}]", k + 1), *x), fmi2Status::Ok);
    }
    assert_eq!(c.do_step(0.0, 0.1), fmi2Status::Ok, "{}", c.text());
    assert!(
        c.has("the measured position (-10, -1000, 10) m is outside the robot's frame"),
        "{}",
        c.text()
    );
    let (s, code) = {
        let vr = fmu.vr("tension_status");
        let mut v = 0;
        // SAFETY: live instance, one value
        let s = unsafe { (c.api().fmi2GetInteger)(c.c, &vr, 1, &mut v) };
        (s, v)
    };
    assert_eq!((s, code), (fmi2Status::Ok, 3), "closed form clamped");
}
