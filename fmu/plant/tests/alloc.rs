//! fmi2SetReal, fmi2GetReal and fmi2DoStep of the plant allocate nothing (once warm),
//! through the C ABI: the plant FMU in the paper's closed loop, the controller native; the
//! drive plant's step (robots/paper-drives.toml) allocates nothing either.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use fmi2_export::testing as abi;

fmi2_export::count_allocations!();

use cdpr_core::control::{Controller, Law, Measurement};
use cdpr_core::nalgebra::Vector6;
use cdpr_core::scenario::Scenario;
use cdpr_fmu_plant::CdprPlant;

#[test]
fn the_plant_steps_without_allocating() {
    let s = Scenario::paper();
    let plant = abi::Instance::<CdprPlant>::new();
    let tension_vr = abi::vrs::<CdprPlant>("tension", s.plant.cables());
    let wrench_vr = abi::vrs::<CdprPlant>("wrench_ext", 6);
    let meas_vr = abi::vrs_all::<CdprPlant>(&["pose_meas", "pose_dot_meas"], 6);
    let mut ctrl = Controller::new(Law::AstcFf, &s.nominal, &s.gains, s.sample_period).unwrap();
    let mut y = [0.0; 12];
    let te = s.sample_period;
    abi::assert_steps_allocate_nothing("plant", 200, te, |t| {
        plant.get(&meas_vr, &mut y);
        let meas = Measurement {
            pose: Vector6::from_column_slice(&y[..6]),
            pose_dot: Vector6::from_column_slice(&y[6..]),
        };
        ctrl.command(&meas, &s.reference.eval(t)).unwrap();
        ctrl.advance();
        plant.set(&tension_vr, &ctrl.last().tension);
        plant.set(&wrench_vr, s.disturbance.eval(t).as_slice());
        plant.step(t, te);
    });
}

/// A log that drops what the model logs (nothing on the counted path).
struct Quiet;

impl fmi2_export::Log for Quiet {
    fn log(&mut self, _warning: bool, _category: &str, _message: &str) {}
}

/// The plant declared for scenarios/paper-drives.toml (drives, the drives' own tension
/// loop closed: `DrivePlant::step_tension`) steps without allocating once warm, across
/// slack and taut crossings.
#[test]
fn the_drive_plant_steps_without_allocating() {
    drive_plant_steps_without_allocating("alloc-paper-drives", false);
}

/// As [`the_drive_plant_steps_without_allocating`] with the drives' own loop open
/// (tension_kp = tension_kd = 0: `DrivePlant::step`, the torques alone).
#[test]
fn the_open_loop_drive_plant_steps_without_allocating() {
    drive_plant_steps_without_allocating("alloc-paper-drives-open", true);
}

/// The plant of paper-drives (with the drives' own loop `open` or closed), resources in
/// the scratch folder `name`, through the calls the layer makes on the model for
/// fmi2SetReal (the accessors, `changed`), a guarded fmi2DoStep (`save_step`, `do_step`,
/// `step_non_finite`) and fmi2GetReal: no allocation once warm, a cable going slack and
/// taut again in each counted pass. (The C ABI itself is counted by the test above;
/// `abi::Instance` instantiates without resources, which the drive plant's declaration
/// needs.)
fn drive_plant_steps_without_allocating(name: &str, open: bool) {
    use fmi2_export::declare::{Access, Accessor};
    use fmi2_export::{Causality, InstanceContext, Interface, Model};
    use std::path::Path;

    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let scenario = repo.join("scenarios/paper-drives.toml");
    cdpr_fmu_common::write_resources(&scenario, "paper-drives", &dir).unwrap();
    if open {
        let file = dir.join(cdpr_fmu_common::ROBOT_FILE);
        let text = std::fs::read_to_string(&file).unwrap();
        let edited = text
            .replace("tension_kp = 300.0", "tension_kp = 0.0")
            .replace("tension_kd = 0.002", "tension_kd = 0.0");
        assert_ne!(edited, text, "robots/paper-drives.toml's loop gains moved");
        std::fs::write(&file, edited).unwrap();
    }
    let text = CdprPlant::configuration(&dir)
        .unwrap()
        .expect("a configuration");
    let (info, access) = CdprPlant::declare_configured(&text).unwrap().into_parts();
    let ctx = InstanceContext {
        instance_name: "alloc".into(),
        interface: Interface::CoSimulation,
        resource_dir: Some(dir.clone()),
        configuration: Some(text.as_str().into()),
    };
    let mut m = CdprPlant::instantiate(&ctx).unwrap();
    m.enter_initialization(0.0, &mut Quiet).unwrap();
    m.exit_initialization(&mut Quiet).unwrap();
    let reals = |name: &str| -> Vec<&Accessor<CdprPlant, f64>> {
        (1..=8)
            .map(|i| {
                let full = format!("{name}[{i}]");
                let k = info.variables.iter().position(|v| v.name == full);
                match k.map(|k| &access[k]) {
                    Some(Access::Real(a)) => a,
                    _ => panic!("no Real {full}"),
                }
            })
            .collect()
    };
    let (torque, set_point) = (reals("motor_torque"), reals("tension"));
    let outputs = [
        reals("cable_tension"),
        reals("winch_angle"),
        reals("winch_speed"),
    ];
    let tension_out = &outputs[0];
    let hold: Vec<f64> = torque.iter().map(|a| a.get(&mut m).unwrap()).collect();
    let start: Vec<f64> = (reals("cable_tension_start").iter())
        .map(|a| a.get(&mut m).unwrap())
        .collect();
    let lower = (0..8)
        .min_by(|&i, &j| start[i].total_cmp(&start[j]))
        .unwrap();
    let tau_max = cdpr_core::scenario::Scenario::load(&scenario)
        .unwrap()
        .plant
        .drive
        .unwrap()
        .torque_max;
    let mut spare = m.clone();
    let (mut slack, mut taut_again) = ([false; 2], [false; 2]);
    let h = 1e-3;
    let mut t = 0.0;
    let mut y = [0.0; 24];
    let allocs = abi::allocations_of(|pass| {
        for k in 0..100 {
            // from 10 ms cable `lower` is paid out at -τ_max with a set point of 0 until it
            // is slack, then wound in at +τ_max until it is taut again
            let out = k >= 10 && !slack[pass];
            let back = slack[pass] && !taut_again[pass];
            for i in 0..8 {
                let (tau, sp) = match (i == lower, out, back) {
                    (true, true, _) => (-tau_max, 0.0),
                    (true, _, true) => (tau_max, start[i]),
                    _ => (hold[i], start[i]),
                };
                torque[i].set(&mut m, tau).unwrap();
                set_point[i].set(&mut m, sp).unwrap();
            }
            m.changed(Causality::Input);
            assert!(
                m.save_step(&mut spare, t, h),
                "the drive plant keeps the whole model"
            );
            m.do_step(t, h, &mut Quiet).unwrap();
            assert!(m.step_non_finite().is_none());
            t += h;
            for (j, a) in outputs.iter().flatten().enumerate() {
                y[j] = a.get(&mut m).unwrap();
            }
            let tension = tension_out[lower].get(&mut m).unwrap();
            slack[pass] |= out && tension == 0.0;
            taut_again[pass] |= slack[pass] && tension > 0.0;
        }
    });
    assert_eq!(allocs, 0, "{allocs} allocations in 100 drive plant steps");
    assert!(y.iter().all(|x| x.is_finite()));
    for pass in 0..2 {
        assert!(
            slack[pass],
            "pass {pass}: cable {} never went slack",
            lower + 1
        );
        assert!(
            taut_again[pass],
            "pass {pass}: cable {} not taut again",
            lower + 1
        );
    }
}
