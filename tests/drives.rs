//! The paper study on the plant with drives (scenarios/paper-drives.toml: motors, winches,
//! elastic cables; core/src/drive.rs, docs/model.md §6) against the ideal plant
//! (scenarios/paper.toml, which has none and runs as before).
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::path::PathBuf;

use cdpr::control::Law;
use cdpr::metrics::Metrics;
use cdpr::scenario::Scenario;
use cdpr::sim::{simulate, RunOptions};

fn scenario(name: &str) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.toml"));
    Scenario::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn rms(s: &Scenario, law: Law) -> Metrics {
    let t = simulate(s, law, RunOptions::default(), &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{} {law:?}: {e}", s.name));
    Metrics::of(&t)
}

/// The drive scenario is the paper's with drives: the same study, its robots the paper's
/// with a `[drive]` (the ideal scenario's robots have none).
#[test]
fn the_drive_scenario_is_the_paper_study_with_drives() {
    let (ideal, drives) = (scenario("paper"), scenario("paper-drives"));
    assert!(ideal.plant.drive.is_none() && ideal.nominal.drive.is_none());
    assert!(drives.plant.drive.is_some() && drives.nominal.drive.is_some());
    let strip = |r: &cdpr::robot::Robot| cdpr::robot::Robot {
        drive: None,
        name: String::new(),
        ..r.clone()
    };
    assert_eq!(strip(&drives.plant), strip(&ideal.plant));
    assert_eq!(strip(&drives.nominal), strip(&ideal.nominal));
    assert_eq!(drives.reference, ideal.reference);
    assert_eq!(drives.gains, ideal.gains);
}

/// The scenario with `edit` applied to the true and the nominal drive.
fn with_drive(s: &Scenario, edit: &dyn Fn(&mut cdpr::drive::Drive)) -> Scenario {
    let mut t = s.clone();
    for r in [&mut t.plant, &mut t.nominal] {
        edit(r.drive.as_mut().unwrap());
    }
    t
}

/// The drives' own tension loop open (K_p = K_d = 0): torques from the mapping alone.
fn open_loop(d: &mut cdpr::drive::Drive) {
    d.tension_kp = 0.0;
    d.tension_kd = 0.0;
}

/// The torque mapping without its stretch damping (motor_torque as it was).
fn undamped(d: &mut cdpr::drive::Drive) {
    d.torque_damping = 0.0;
}

/// The three laws on the drive plant of robots/paper-drives.toml (published winch and
/// Dyneema data, the drive's tension loop, the damped torque mapping) against the ideal
/// plant: each law within 3× its ideal-plant RMS position error (ASTC+FF's is the target,
/// [`cdpr::drive_study::TARGET_FACTOR`]; docs/model.md §6 quotes the printed numbers).
#[test]
fn the_laws_on_the_drive_plant_against_the_ideal_plant() {
    let (ideal, drives) = (scenario("paper"), scenario("paper-drives"));
    for law in [Law::AstcFf, Law::Astc, Law::Atsmc] {
        let (a, b) = (rms(&ideal, law), rms(&drives, law));
        eprintln!(
            "{law:?}: RMS position error ideal {:.4} mm, drives {:.4} mm; orientation {:.4} / {:.4} mrad; chattering {:.0} / {:.0} N/s; drives' tensions [{:.1}, {:.1}] N",
            a.rms_e_pos * 1e3,
            b.rms_e_pos * 1e3,
            a.rms_e_rot * 1e3,
            b.rms_e_rot * 1e3,
            a.chattering,
            b.chattering,
            b.tension_min,
            b.tension_max,
        );
        assert!(a.rms_e_pos < 5e-3, "{law:?} on the ideal plant: {a:?}");
        assert!(b.rms_e_pos < 3.0 * a.rms_e_pos, "{law:?}: {b:?}");
        assert_eq!(b.saturated_steps, 0, "{law:?}");
    }
}

/// What the torque mapping's stretch damping does (docs/model.md §6, docs/choices.md):
/// without it, ASTC is lost even with the drive's tension loop closed, and open loop in the
/// tension (the torque mapping alone) every law is lost; with it, the torque mapping alone
/// holds the platform, ATSMC within 2× and ASTC+FF within 10 mm RMS (not within 3×: the
/// drive's tension loop is needed for that).
#[test]
fn the_torque_mapping_holds_the_platform_only_with_the_stretch_damped() {
    let (ideal, drives) = (scenario("paper"), scenario("paper-drives"));
    let lost = 0.1; // m RMS: the platform is gone
    let loop_undamped = with_drive(&drives, &undamped);
    let b = rms(&loop_undamped, Law::Astc);
    eprintln!("ASTC, loop closed, undamped: {:.1} mm", b.rms_e_pos * 1e3);
    assert!(b.rms_e_pos > lost, "{b:?}");
    let open = with_drive(&drives, &open_loop);
    let open_undamped = with_drive(&open, &undamped);
    for law in [Law::AstcFf, Law::Atsmc] {
        let (a, d, u) = (rms(&ideal, law), rms(&open, law), rms(&open_undamped, law));
        eprintln!(
            "{law:?}: ideal {:.3} mm, torque only {:.3} mm, torque only undamped {:.1} mm",
            a.rms_e_pos * 1e3,
            d.rms_e_pos * 1e3,
            u.rms_e_pos * 1e3
        );
        assert!(u.rms_e_pos > lost, "{law:?} undamped: {u:?}");
        match law {
            Law::Atsmc => assert!(d.rms_e_pos < 2.0 * a.rms_e_pos, "{d:?}"),
            _ => assert!(
                d.rms_e_pos < 10e-3 && d.rms_e_pos > 3.0 * a.rms_e_pos,
                "{d:?}"
            ),
        }
    }
}

/// The substep bound of robots/paper-drives.toml at the scenario's start (docs/model.md §6
/// quotes it): 0.5/Λ above the scenario's 0.1 ms plant step, which then governs.
#[test]
fn the_published_drive_keeps_the_scenarios_substep() {
    let s = scenario("paper-drives");
    let r0 = s.reference.eval(0.0);
    let m = s.plant.cables();
    let mut c = cdpr::kinematics::CableState::new(&s.plant);
    c.update(&s.plant, &r0.pose).unwrap();
    let u = cdpr::dynamics::inverse(
        &cdpr::dynamics::Inertial::of(&s.plant),
        &r0.pose,
        &r0.pose_dot,
        &r0.accel,
    );
    let mut t = vec![0.0; m];
    cdpr::tension::TensionSolver::new(&s.plant).solve(&c.structure, &u, &mut t);
    let p = cdpr::drive::DrivePlant::new(
        &s.plant,
        0.0,
        r0.pose,
        r0.pose_dot,
        cdpr::plant::Noise::none(),
        &t,
    )
    .unwrap();
    let d = s.plant.drive.unwrap();
    let mode = (d.stiffness(p.free_length()[0]) * d.drum_radius.powi(2) / d.inertia()).sqrt();
    eprintln!(
        "Λ = {:.0} 1/s, 0.5/Λ = {:.3e} s; drum-cable mode of cable 1 sqrt(k r²/J) = {mode:.0} rad/s",
        p.stiffness_rate(),
        p.stable_step()
    );
    assert!(p.stable_step() > s.plant_step, "{}", p.stable_step());
}
