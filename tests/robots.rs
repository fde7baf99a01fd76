//! The robots shipped in robots/: each CASPR-derived file holds the numbers of its source
//! (copied here from CASPR, github darwinlau/CASPR,
//! data/model_config/models/SCDM/spatial_manipulators/…), each nominal file is its plant
//! with mass and inertia +25 %, each robot's scenario loads and keeps its reference in the
//! wrench-feasible workspace, and `cdpr scenario`'s fit (cdpr::fit) gives each robot a
//! scenario its ASTC laws hold on.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};

use cdpr::control::GainUnits;
use cdpr::fit::{fit, holds, rotation_amplitude, ROTATION_TRACKING_LIMIT, TRACKING_LIMIT};
use cdpr::robot::Robot;
use cdpr::scenario::Scenario;
use cdpr::sim::check_workspace;

mod common;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn robot(name: &str) -> Robot {
    let p = root().join("robots").join(format!("{name}.toml"));
    Robot::load(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// A robot's numbers as its source gives them (tests/data/caspr.toml: the units there).
#[derive(serde::Deserialize)]
struct Source {
    name: String,
    source: String,
    /// (world anchor, platform anchor) per cable.
    cables: Vec<[[f64; 3]; 2]>,
    mass: f64,
    com: [f64; 3],
    /// Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
    inertia: [f64; 6],
    /// min, max.
    tension: [f64; 2],
}

/// The CASPR numbers of the robot `name` (tests/data/caspr.toml).
fn caspr(name: &str) -> Source {
    #[derive(serde::Deserialize)]
    struct File {
        robot: Vec<Source>,
    }
    let path = root().join("tests/data/caspr.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let file: File = toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    file.robot
        .into_iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("{}: no robot {name}", path.display()))
}

/// robots/<name>.toml holds the numbers of its CASPR source, its -nominal file those with
/// mass and inertia x 1.25.
fn holds_its_source(name: &str) {
    let s = caspr(name);
    check_against(name, &s, 1.0);
    check_against(&format!("{name}-nominal"), &s, 1.25);
}

#[test]
fn segesta_holds_the_numbers_of_caspr() {
    let segesta = caspr("segesta");
    check_against("segesta", &segesta, 1.0);
    // the controller's tension range: the paper's 10 to 10 000 N times the weight ratio
    // (robots/segesta-nominal.toml's header)
    check_limits_against(
        "segesta-nominal",
        &segesta,
        1.25,
        (10.0 * 0.125 / 40.0, 10_000.0 * 0.125 / 40.0),
    );
}

#[test]
fn fast_holds_the_numbers_of_caspr() {
    holds_its_source("fast");
}

fn check_against(file: &str, s: &Source, scale: f64) {
    check_limits_against(file, s, scale, (s.tension[0], s.tension[1]));
}

/// [`check_against`] with tension limits of the file's own (`tension`, [N]).
fn check_limits_against(file: &str, s: &Source, scale: f64, tension: (f64, f64)) {
    let r = robot(file);
    let what = format!("robots/{file}.toml against CASPR {}", s.source);
    assert_eq!(r.cables(), s.cables.len(), "{what}: cable count");
    assert_eq!(r.mass, s.mass * scale, "{what}: mass");
    assert_eq!(<[f64; 3]>::from(r.com), s.com, "{what}: com");
    let got = r.inertia_vector();
    for (k, (g, want)) in got.iter().zip(s.inertia).enumerate() {
        assert!(
            (g - want * scale).abs() <= 1e-12 * want.abs().max(1.0),
            "{what}: inertia[{k}] = {g}, source {want} x {scale}"
        );
    }
    assert_eq!(r.tension_min, tension.0, "{what}: tension min");
    assert_eq!(r.tension_max, tension.1, "{what}: tension max");
    for (k, [a, b]) in s.cables.iter().enumerate() {
        assert_eq!(
            <[f64; 3]>::from(r.world_anchors[k]),
            *a,
            "{what}: cable {} world anchor",
            k + 1
        );
        assert_eq!(
            <[f64; 3]>::from(r.platform_anchors[k]),
            *b,
            "{what}: cable {} platform anchor",
            k + 1
        );
    }
}

#[test]
fn mpi_cable_robot_simulator_holds_the_numbers_of_caspr() {
    holds_its_source("mpi-crs");
}

#[test]
fn cogiro_holds_the_numbers_of_caspr() {
    holds_its_source("cogiro");
}

#[test]
fn nist_robocrane_holds_the_numbers_of_caspr() {
    holds_its_source("nist-robocrane");
}

#[test]
fn the_synthetic_robot_has_twelve_cables_and_a_nominal_model_25_percent_heavier() {
    let r = robot("hall12");
    let n = robot("hall12-nominal");
    assert_eq!(r.cables(), 12);
    assert_eq!(n.world_anchors, r.world_anchors);
    assert_eq!(n.platform_anchors, r.platform_anchors);
    assert_eq!(n.mass, 1.25 * r.mass);
    assert!((n.inertia - 1.25 * r.inertia).norm() < 1e-12);
}

/// The robots of robots/ (not their `-nominal` files), sorted.
fn robots() -> Vec<String> {
    common::toml_files("robots")
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .filter(|n| !n.ends_with("-nominal"))
        .collect()
}

/// Every robot shipped has a scenario of the same name, whose plant and nominal model are
/// that robot and its `-nominal` file, and whose reference stays in the wrench-feasible
/// workspace with the disturbance included.
#[test]
fn every_robot_has_a_scenario_inside_its_workspace() {
    let robots = robots();
    assert!(robots.len() >= 5, "{robots:?}");
    for name in robots {
        let path = root().join("scenarios").join(format!("{name}.toml"));
        let s = Scenario::load(Path::new(&path)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s.plant, robot(&name), "{name}: plant");
        assert_eq!(
            s.nominal,
            robot(&format!("{name}-nominal")),
            "{name}: nominal"
        );
        assert!(
            s.disturbance.scale > 0.0 && s.disturbance.pulses.len() == 4,
            "{name}: the scenario has the four disturbance pulses"
        );
        check_workspace(&s).unwrap_or_else(|v| panic!("{name}: {v}"));
    }
}

/// `cdpr scenario` for every robot, with the paper's study as the template: the fitted
/// scenario passes the workspace check and the ASTC laws hold on it. The numbers of each
/// fit are pinned (docs/robots.md, "A scenario for your robot"): the home, the factor on
/// the paper's amplitudes, the factor on the weight-scaled pulses.
#[test]
fn every_robot_gets_a_fitted_scenario_its_astc_laws_hold_on() {
    let template = Scenario::load(&root().join("scenarios/paper.toml")).unwrap();
    // robot: (home, amplitude scale, disturbance factor, weight ratio)
    let expected: &[(&str, [f64; 3], f64, f64, f64)] = &[
        ("cogiro", [0.031, -0.029, 4.172], 0.5, 0.5, 91.058 / 40.0),
        ("fast", [0.0, 0.0, 245.0], 0.2, 0.5, 30091.8 / 40.0),
        ("hall12", [0.0, 0.0, 4.25], 1.0, 1.0, 1.5),
        ("mpi-crs", [5.86, 8.9, 4.3], 1.0, 1.0, 2.5),
        ("nist-robocrane", [0.0, 0.0, 2.75], 0.2, 1.0, 1.0 / 40.0),
        ("paper", [0.0, 0.0, 5.5], 1.0, 1.0, 1.0),
        ("segesta", [0.0, 0.0, 0.587], 0.2, 1.0, 0.125 / 40.0),
    ];
    // the robots with drives (docs/robots.md, "Drive trains") are their ideal robot's
    // geometry and inertia with a drive train: the fit is their ideal robot's
    let ideal: Vec<String> = robots()
        .into_iter()
        .filter(|n| !n.ends_with("-drives"))
        .collect();
    assert_eq!(
        ideal,
        expected.iter().map(|e| e.0).collect::<Vec<_>>(),
        "a robot without pinned numbers"
    );
    for &(name, home, a, d, w) in expected {
        let f = fit(
            &template,
            robot(name),
            robot(&format!("{name}-nominal")),
            None,
            name,
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            (f.home - cdpr::nalgebra::Vector3::from(home)).amax() < 5e-4,
            "{name}: {f:?}"
        );
        assert_eq!((f.amplitude_scale, f.disturbance_factor), (a, d), "{name}");
        assert!(
            (f.weight_ratio - w).abs() < 1e-12,
            "{name}: {}",
            f.weight_ratio
        );
        let w = f.weight_ratio;
        assert_eq!(f.scenario.disturbance.scale, w * d, "{name}");
        // the gains in acceleration units are the template's: none scaled by the weight;
        // the translation μ follows the robot's size when it is smaller than the template's
        let l = f.size_ratio;
        assert!(l > 0.0 && l <= 1.0, "{name}: {l}");
        let mut astc = template.gains.astc.clone();
        for k in 0..3 {
            astc.mu[k] *= l;
        }
        assert_eq!(f.scenario.gains.astc, astc, "{name}: ASTC gains kept");
        assert_eq!(f.scenario.gains.atsmc, template.gains.atsmc, "{name}");
        assert_eq!(f.scenario.gains.units, GainUnits::Acceleration, "{name}");
        check_workspace(&f.scenario).unwrap_or_else(|v| panic!("{name}: {v}"));
        let (rms, rot) = holds(&f.scenario).unwrap_or_else(|e| panic!("{name}: {e}"));
        // and ASTC+FF tracks: the RMS errors the fit measured, within their limits
        assert_eq!((rms, rot), (f.rms_e_pos, f.rms_e_rot), "{name}");
        assert!(f.relative_error() <= TRACKING_LIMIT, "{name}: {f:?}");
        assert!(
            rot <= ROTATION_TRACKING_LIMIT * rotation_amplitude(&template.reference),
            "{name}: {f:?}"
        );
        // the weight ratio is the robot's: the same with the robot itself as the nominal
        // model (with the nominal's tension range: SEGESTA's controller has its own)
        let mut own = robot(name);
        let nominal = robot(&format!("{name}-nominal"));
        (own.tension_min, own.tension_max) = (nominal.tension_min, nominal.tension_max);
        let alone = fit(&template, robot(name), own, Some(f.home), name)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(alone.weight_ratio, w, "{name}");
    }
}

/// Why the fit runs the closed loop: on CoGiRo the workspace check passes the paper's half
/// amplitudes with the pulses scaled by the full weight ratio (2.3), and the ASTC then loses
/// the platform (saturated for thousands of samples in a row).
#[test]
fn on_cogiro_the_workspace_check_alone_would_pass_a_scenario_the_astc_loses() {
    let template = Scenario::load(&root().join("scenarios/paper.toml")).unwrap();
    let f = fit(
        &template,
        robot("cogiro"),
        robot("cogiro-nominal"),
        None,
        "c",
    )
    .unwrap();
    let mut s = f.scenario.clone();
    s.disturbance.scale = template.disturbance.scale * f.weight_ratio;
    check_workspace(&s).unwrap();
    let why = holds(&s).unwrap_err();
    assert!(
        matches!(why, cdpr::fit::HoldError::Saturated { .. }),
        "{why}"
    );
    assert!(why.to_string().contains("consecutive samples"), "{why}");
}
