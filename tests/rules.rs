//! The library's rules for restored states and bounded work: a controller,
//! sampled controller or plant edited after construction (as a hand-made serialized state
//! would be) is refused by `validate()`; integration steps, noise and step lengths are bounded.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use cdpr::control::sampled::SampledController;
use cdpr::control::{Controller, Gains, Law};
use cdpr::nalgebra::Vector6;
use cdpr::plant::{IntegrationStep, Noise, Plant, MAX_SUBSTEPS};
use cdpr::robot::Robot;
use serde_json::Value;

/// An edit of a serialized state (its JSON form).
type Edit = fn(&mut Value);

/// `value` after `edit` on its JSON form.
fn edited<T: serde::Serialize + serde::de::DeserializeOwned>(
    value: &T,
    edit: impl FnOnce(&mut Value),
) -> T {
    let mut v = serde_json::to_value(value).unwrap();
    edit(&mut v);
    serde_json::from_value(v).unwrap()
}

fn controller() -> Controller {
    Controller::new(
        Law::AstcFf,
        &Robot::paper(50.0, 50.0),
        &Gains::default(),
        1e-3,
    )
    .unwrap()
}

#[test]
fn a_controller_with_bad_content_is_refused() {
    let c = controller();
    c.validate().unwrap();
    edited(&c, |_| {}).validate().unwrap();
    let cases: [(Edit, &str); 4] = [
        // tension_max < tension_min in the nominal robot, or in the solver only
        (|v| v["robot"]["tension_max"] = 5.0.into(), "tension.max"),
        (|v| v["solver"]["t_max"] = 5.0.into(), "tension limits"),
        // a gain the constructor refuses
        (
            |v| v["gains"]["astc"]["omega_alpha"] = (-1.0).into(),
            "omega_alpha",
        ),
        // a last command outside the tension limits
        (|v| v["command"]["tension"][3] = 1e9.into(), "within"),
    ];
    for (edit, want) in cases {
        let e = edited(&c, edit).validate().unwrap_err().to_string();
        assert!(e.contains(want), "{e}");
    }
    // a sampling period so small a step would take unbounded samples
    let s = SampledController::new(c, 0.0).unwrap();
    s.validate().unwrap();
    let e = edited(&s, |v| v["controller"]["te"] = 1e-300.into())
        .validate()
        .unwrap_err();
    assert!(e.to_string().contains("sample_period"), "{e}");
}

fn plant() -> Plant {
    let robot = Robot::paper(40.0, 40.0);
    let pose = Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0);
    Plant::new(&robot, 0.0, pose, Vector6::zeros(), Noise::none()).unwrap()
}

#[test]
fn a_plant_with_bad_content_is_refused() {
    let p = plant();
    p.validate().unwrap();
    let cases: [(Edit, &str); 4] = [
        (
            |v| v["pose"][4] = std::f64::consts::FRAC_PI_2.into(),
            "gimbal",
        ),
        (|v| v["noise"]["pose_std"][2] = (-1.0).into(), "[3]"),
        (|v| v["robot"]["mass"] = 0.0.into(), "mass"),
        (|v| v["inertial"]["mass"] = (-2.0).into(), "inertial"),
    ];
    for (edit, want) in cases {
        let e = edited(&p, edit).validate().unwrap_err().to_string();
        assert!(e.contains(want), "{e}");
    }
}

#[test]
fn integration_steps_noise_and_step_lengths_are_bounded() {
    for bad in [0.0, -1e-4, 1e-300, f64::NAN, f64::INFINITY] {
        let e = IntegrationStep::new(bad).unwrap_err();
        assert!(e.to_string().contains("max_step"), "{e}");
    }
    assert_eq!(IntegrationStep::new(1e-4).unwrap().get(), 1e-4);
    let e = Noise::checked(1, [0.0, 0.0, -1.0, 0.0, 0.0, 0.0], [0.0; 6]).unwrap_err();
    assert_eq!((e.pose_dot, e.index), (false, 3));
    let e = Noise::checked(1, [0.0; 6], [0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]).unwrap_err();
    assert_eq!((e.pose_dot, e.index), (true, 2));
    assert!(Noise::checked(1, [1e-3; 6], [1e-3; 6]).is_ok());
    // a step needing more than MAX_SUBSTEPS substeps is refused and changes nothing
    let mut p = plant();
    let before = p.clone();
    let t = [5000.0; 8];
    let e = p
        .step(1.0, 1e-4 / MAX_SUBSTEPS as f64, &t, &|_| Vector6::zeros())
        .unwrap_err();
    assert!(e.to_string().contains("at most 1000000"), "{e}");
    assert_eq!(p, before);
    p.step(1e-3, 1e-4, &t, &|_| Vector6::zeros()).unwrap();
}
