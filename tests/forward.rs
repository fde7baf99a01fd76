//! Forward kinematics (cdpr::forward): the IK → FK round trip on every robot in robots/ over
//! its scenario's workspace, warm and cold (from the home), the rates from the cable
//! speeds, and each failure: inconsistent lengths, an ambiguous pose, no convergence within
//! the iterations, bad input.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

mod common;

use cdpr::forward::{FkError, FkOptions, ForwardKinematics};
use cdpr::kinematics::{pose_error, rates_from_twist, CableState};
use cdpr::nalgebra::{Vector3, Vector6};
use cdpr::robot::Robot;
use cdpr::scenario::Scenario;
use common::Rng;

/// Every robot in robots/ with its scenario (a plant or a nominal model of
/// scenarios/*.toml: the nominal model shares its plant's geometry).
fn robots() -> Vec<(Robot, Scenario)> {
    let mut out = Vec::new();
    for path in common::toml_files("scenarios") {
        let s = Scenario::load(&path).unwrap();
        out.push((s.plant.clone(), s.clone()));
        out.push((s.nominal.clone(), s));
    }
    let files = common::toml_files("robots").len();
    assert_eq!(out.len(), files, "a robot file without its scenario here");
    out
}

/// The home of a scenario: the reference at t = 0 (where the robot starts).
fn home(s: &Scenario) -> Vector6<f64> {
    s.reference.eval(0.0).pose
}

/// `n` poses of the scenario's workspace: the reference at `n` instants over the run, each
/// moved by up to 5 cm and 0.03 rad per coordinate.
fn workspace_poses(s: &Scenario, n: usize, rng: &mut Rng) -> Vec<Vector6<f64>> {
    (0..n)
        .map(|k| {
            let t = s.duration * k as f64 / n as f64;
            let mut p = s.reference.eval(t).pose;
            for j in 0..6 {
                p[j] += rng.uniform(-1.0, 1.0) * if j < 3 { 0.05 } else { 0.03 };
            }
            p
        })
        .collect()
}

fn lengths(robot: &Robot, pose: &Vector6<f64>) -> Vec<f64> {
    let mut c = CableState::new(robot);
    c.update(robot, pose).unwrap();
    c.length.clone()
}

fn max_err(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    pose_error(a, b).amax()
}

#[test]
fn ik_then_fk_returns_the_pose_on_every_robot_over_its_workspace() {
    let mut rng = Rng::new(19);
    for (robot, sc) in robots() {
        let mut fk = ForwardKinematics::new(&robot);
        let (mut worst_warm, mut worst_cold, mut worst_cond) = (0.0f64, 0.0f64, 0.0f64);
        let mut most_iterations = 0;
        for pose in workspace_poses(&sc, 300, &mut rng) {
            let l = lengths(&robot, &pose);
            // warm: from 1 cm and 0.01 rad away (far more than a sample's motion)
            let start = pose + rng.vec6(0.01);
            let s = fk.solve(&robot, &l, &start).unwrap();
            let e = max_err(&s.pose, &pose);
            assert!(e <= 1e-9, "{}: warm FK error {e:e} at {pose:?}", robot.name);
            assert!(s.certificate.residual <= 1e-10, "{:?}", s.certificate);
            worst_warm = worst_warm.max(e);
            worst_cond = worst_cond.max(s.certificate.condition);
            most_iterations = most_iterations.max(s.certificate.iterations);
            // cold: from the home
            let s = fk.solve(&robot, &l, &home(&sc)).unwrap();
            let e = max_err(&s.pose, &pose);
            assert!(e <= 1e-9, "{}: cold FK error {e:e} at {pose:?}", robot.name);
            worst_cold = worst_cold.max(e);
        }
        println!(
            "{}: worst warm {worst_warm:.2e}, cold {worst_cold:.2e}, condition <= {worst_cond:.1}, iterations <= {most_iterations}",
            robot.name
        );
        assert!(worst_cond < 1e4, "{}: {worst_cond}", robot.name);
    }
}

#[test]
fn the_home_start_converges_at_the_home() {
    for (robot, sc) in robots() {
        let h = home(&sc);
        let l = lengths(&robot, &h);
        let mut fk = ForwardKinematics::new(&robot);
        // from the home itself: no step needed
        let s = fk.solve(&robot, &l, &h).unwrap();
        assert!(max_err(&s.pose, &h) <= 1e-12, "{}", robot.name);
        // and to the home from 20 cm and 0.1 rad away
        let start = h + Vector6::new(0.2, -0.2, 0.2, 0.1, -0.1, 0.1);
        let s = fk.solve(&robot, &l, &start).unwrap();
        let e = max_err(&s.pose, &h);
        if robot.cables() == 6 && e > 1e-9 {
            // a robot of 6 cables has several poses with the same lengths (assembly
            // modes); FAST's lies 0.6 rad from the home, within reach of this start: the
            // solver must still return an exact one, and the warm start (above) the near one
            let back = lengths(&robot, &s.pose);
            let miss = l
                .iter()
                .zip(&back)
                .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
            assert!(miss <= 1e-9, "{}: {e:e} {miss:e}", robot.name);
        } else {
            assert!(e <= 1e-9, "{}: {e:e} {:?}", robot.name, s.certificate);
        }
    }
}

#[test]
fn rates_from_cable_speeds_by_least_squares() {
    let mut rng = Rng::new(7);
    for (robot, sc) in robots() {
        let mut fk = ForwardKinematics::new(&robot);
        let mut c = CableState::new(&robot);
        for pose in workspace_poses(&sc, 50, &mut rng) {
            let twist = rng.vec6(0.5);
            c.update(&robot, &pose).unwrap();
            let mut speeds = vec![0.0; robot.cables()];
            c.speeds(&twist, &mut speeds);
            fk.solve(&robot, &c.length, &pose).unwrap();
            let t = fk.twist(&speeds).unwrap();
            assert!((t - twist).amax() <= 1e-9, "{}: {t} vs {twist}", robot.name);
            let z2 = fk.pose_dot(&speeds).unwrap();
            let want = rates_from_twist(&pose, &twist).unwrap();
            assert!((z2 - want).amax() <= 1e-9, "{}", robot.name);
        }
    }
}

#[test]
fn inconsistent_lengths_are_refused_with_the_residual() {
    let robot = Robot::paper(40.0, 40.0);
    let pose = Vector6::new(0.3, -0.2, 5.0, 0.02, -0.03, 0.05);
    let mut l = lengths(&robot, &pose);
    l[2] += 0.05; // a cable 5 cm off: no pose has these lengths
    let mut fk = ForwardKinematics::new(&robot);
    match fk.solve(&robot, &l, &pose) {
        Err(FkError::Inconsistent { certificate, max }) => {
            assert!(certificate.residual > max, "{certificate:?}");
            assert!(certificate.max_residual > 0.01, "{certificate:?}");
            let msg = FkError::Inconsistent { certificate, max }.to_string();
            assert!(msg.contains("RMS residual"), "{msg}");
        }
        other => panic!("{other:?}"),
    }
    assert!(fk.solved().is_none());
    assert!(fk.pose_dot(&[0.0; 8]).is_err());
    // micrometre noise is accepted, its residual reported
    let mut l = lengths(&robot, &pose);
    let mut rng = Rng::new(3);
    for x in &mut l {
        *x += rng.uniform(-1e-5, 1e-5);
    }
    let s = fk.solve(&robot, &l, &pose).unwrap();
    assert!(
        s.certificate.residual > 1e-7 && s.certificate.residual < 1e-5,
        "{:?}",
        s.certificate
    );
    assert!(max_err(&s.pose, &pose) < 1e-4);
}

#[test]
fn an_ambiguous_pose_is_refused() {
    // every cable on one platform point: the lengths fix the position, not the orientation
    let mut robot = Robot::paper(40.0, 40.0);
    for b in &mut robot.platform_anchors {
        *b = Vector3::zeros();
    }
    let pose = Vector6::new(0.3, -0.2, 5.0, 0.0, 0.0, 0.0);
    let l = lengths(&robot, &pose);
    let mut fk = ForwardKinematics::new(&robot);
    match fk.solve(
        &robot,
        &l,
        &(pose + Vector6::new(0.0, 0.0, 0.0, 0.1, 0.1, 0.1)),
    ) {
        Err(e @ FkError::Ambiguous { certificate, max }) => {
            assert!(certificate.condition > max, "{certificate:?}");
            assert!(e.to_string().contains("ambiguous pose"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    // near gimbal lock the parametrisation does not determine φ and ψ apart
    let robot = Robot::paper(40.0, 40.0);
    let pose = Vector6::new(0.0, 0.0, 5.5, 0.1, std::f64::consts::FRAC_PI_2 - 1e-7, 0.2);
    let l = lengths(&robot, &pose);
    assert!(matches!(
        fk.solve(&robot, &l, &pose),
        Err(FkError::Ambiguous { .. }) | Err(FkError::Kinematics(_))
    ));
}

#[test]
fn iterations_are_bounded() {
    let robot = Robot::paper(40.0, 40.0);
    let pose = Vector6::new(1.0, -1.0, 4.5, 0.1, -0.1, 0.1);
    let l = lengths(&robot, &pose);
    let mut fk = ForwardKinematics::with_options(
        &robot,
        FkOptions {
            max_iterations: 1,
            ..FkOptions::default()
        },
    );
    let home = Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0);
    match fk.solve(&robot, &l, &home) {
        Err(FkError::NotConverged { certificate }) => assert_eq!(certificate.iterations, 1),
        other => panic!("{other:?}"),
    }
    // the default bound converges from the same start
    let s = ForwardKinematics::new(&robot)
        .solve(&robot, &l, &home)
        .unwrap();
    assert!(s.certificate.iterations <= 10, "{:?}", s.certificate);
}

#[test]
fn bad_input_is_refused() {
    let robot = Robot::paper(40.0, 40.0);
    let pose = Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0);
    let l = lengths(&robot, &pose);
    let mut fk = ForwardKinematics::new(&robot);
    for (i, v) in [(1, f64::NAN), (4, -1.0), (8, f64::INFINITY), (2, 0.0)] {
        let mut bad = l.clone();
        bad[i - 1] = v;
        match fk.solve(&robot, &bad, &pose) {
            Err(FkError::BadInput { cable, .. }) => assert_eq!(cable, i),
            other => panic!("{other:?}"),
        }
    }
    assert!(matches!(
        fk.solve(&robot, &l[..7], &pose),
        Err(FkError::BadInput { cable: 0, .. })
    ));
    fk.solve(&robot, &l, &pose).unwrap();
    assert!(matches!(
        fk.pose_dot(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]),
        Err(FkError::BadInput { cable: 3, .. })
    ));
}
