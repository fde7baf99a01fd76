//! CdprPlant: the cable robot's rigid-body dynamics as an FMI 2.0 FMU (Co-Simulation and
//! Model Exchange in one): the declaration of its variables (one statement each) on
//! [`cdpr_core::plant::Plant`]; everything FMI-specific is the shared layer `fmi2-export`.
//!
//! - inputs: `tension[1..m]` [N] (m = 8 cables for the paper's FMU, the robot's number for
//!   an FMU packed for a robot), `wrench_ext[1..6]` [N, N m]
//! - continuous states: `pose[1..6]` (z1 = x, y, z, φ, θ, ψ) and `pose_dot[1..6]` (z2)
//! - outputs: the states, `omega[1..3]`, `pose_meas`, `pose_dot_meas` (noisy, one noise
//!   sample per communication step in CS; noise-free in ME), `cable_length`, `cable_speed`,
//!   `cable_length_meas`, `cable_speed_meas` (the winch encoders: noise and quantisation)
//! - parameters: the robot (paper robot, true parameters, by default; an FMU packed for a
//!   robot starts from its resources, [`cdpr_fmu_common::Setup`]), start state, noise,
//!   `max_step` (largest internal RK4 step in CS)

// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr_core::drive::{motor_torque, Drive, DrivePlant};
use cdpr_core::dynamics::{inverse, Inertial};
use cdpr_core::kinematics::CableState;
use cdpr_core::nalgebra::Vector6;
use cdpr_core::plant::{
    CableNoise, IntegrationStep, Noise, NoiseError, Plant, PlantError, MIN_INTEGRATION_STEP,
};
use cdpr_core::robot::{Robot, RobotParams};
use cdpr_core::scenario::Scenario;
use cdpr_core::tension::TensionSolver;
use cdpr_fmu_common::{
    accel_unit, build_robot, cdpr_vars, declare_robot, pose_unit, rate_unit, wrench_unit, HasRobot,
    Setup, AXES, WRENCH,
};
use fmi2_export::declare::Vars;
use fmi2_export::{
    Causality, Initial, InstanceContext, Interface, Log, Model, ModelError, ModelResult, ValueRef,
};
use serde::{Deserialize, Serialize};

/// The start values: the paper's (the paper robot with its true parameters, the paper
/// scenario) or those of the robot and scenario an FMU was packed for.
struct Starts {
    robot: Robot,
    pose: [f64; 6],
    pose_dot: [f64; 6],
    noise_pose: [f64; 6],
    noise_pose_dot: [f64; 6],
    noise_seed: i32,
    max_step: f64,
    cable_noise: CableNoise,
    /// Where the start state comes from, for the descriptions.
    origin: &'static str,
    /// The robot's drives (its `[drive]`; None: the ideal plant).
    drive: Option<Drive>,
    /// With drives: the tensions [N] the cables are stretched to at the start, the rigid
    /// tension distribution of the true model at the start state (as `cdpr simulate`).
    tension_start: Vec<f64>,
    /// With drives: the motor torques [N m] that hold `tension_start` at the start.
    torque_start: Vec<f64>,
}

impl Starts {
    fn of(setup: Option<&Setup>) -> ModelResult<Starts> {
        let (robot, s) = match setup {
            None => (Robot::paper(40.0, 40.0), Scenario::paper()),
            Some(c) => (c.scenario.plant.clone(), c.scenario.clone()),
        };
        let r0 = s.reference.eval(0.0);
        let (noise_pose, noise_pose_dot, seed, cable_noise) = match &s.noise {
            Some(n) => (n.pose_std, n.pose_dot_std, n.seed, n.cables()),
            None => ([0.0; 6], [0.0; 6], 0, CableNoise::default()),
        };
        let noise_seed = i32::try_from(seed).map_err(|_| {
            ModelError::error(format!(
                "noise.seed = {seed} does not fit the FMU's Integer noise_seed (0 to {})",
                i32::MAX
            ))
        })?;
        let pose = s.initial_pose.unwrap_or(r0.pose);
        let pose_dot = s.initial_pose_dot.unwrap_or(r0.pose_dot);
        let (drive, tension_start, torque_start) = match robot.drive {
            None => (None, Vec::new(), Vec::new()),
            Some(d) => {
                let t = start_tensions(&robot, &s, &pose, &pose_dot)?;
                let (mut tau, speed) = (vec![0.0; t.len()], vec![0.0; t.len()]);
                motor_torque(&d, &t, &speed, &speed, &mut tau);
                (Some(d), t, tau)
            }
        };
        Ok(Starts {
            robot,
            pose: pose.into(),
            pose_dot: pose_dot.into(),
            noise_pose,
            noise_pose_dot,
            noise_seed,
            max_step: s.plant_step,
            cable_noise,
            origin: if setup.is_some() {
                "the scenario's reference at t = 0"
            } else {
                "the paper reference at t = 0"
            },
            drive,
            tension_start,
            torque_start,
        })
    }
}

/// The rigid tension distribution [N] of the true model `robot` at the start state of the
/// scenario `s` (inverse dynamics of the reference's acceleration at t = 0, ζ(0) included):
/// what `cdpr simulate` stretches the cables of a plant with drives to.
fn start_tensions(
    robot: &Robot,
    s: &Scenario,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
) -> ModelResult<Vec<f64>> {
    let mut cables = CableState::new(robot);
    cables
        .update(robot, pose)
        .map_err(|e| ModelError::error(format!("start state: {e}")))?;
    let r0 = s.reference.eval(0.0);
    let u0 = inverse(&Inertial::of(robot), pose, pose_dot, &r0.accel) - s.disturbance.eval(0.0);
    let mut t = vec![0.0; robot.cables()];
    TensionSolver::new(robot).solve(&cables.structure, &u0, &mut t);
    Ok(t)
}

/// The variables: one statement each (name, size, causality, unit, start, min, description
/// and the field or getter/setter), value references in this order: the inputs, states and
/// outputs of the motion, the parameters, then the cable sensors.
fn declare(v: &mut Vars<CdprPlant>, st: &Starts) {
    let (pose, states) = declare_motion(v, st);
    declare_parameters(v, st);
    declare_cable_sensors(v, st, &pose, &states);
    if st.drive.is_some() {
        declare_drives(v, st, &states);
    }
}

/// The inputs, the continuous states and the outputs of the motion; returns the value
/// references of the pose and of all states (pose, then pose_dot).
#[rustfmt::skip] // a table: one variable per statement
fn declare_motion(v: &mut Vars<CdprPlant>, st: &Starts) -> (Vec<ValueRef>, Vec<ValueRef>) {
    let m = st.robot.cables();
    // a negative tension is refused by the layer, not clamped (docs/choices.md); stored as
    // it is, so a set of tensions is not walked by the guard (docs/fmu.md)
    let drives = st.drive.is_some();
    let tension = v.real("tension").array(m).input().unit("N").start(0.0).min(0.0)
        .refuse_outside_because("a cable can only pull")
        .about_each(|i| if drives {
            format!("tension set point of drive {} for the drive's own tension loop (tension_kp, tension_kd of the robot's [drive]; ignored when both are 0), held over a communication step; >= 0", i + 1)
        } else {
            format!("tension of cable {} (held over a communication step; >= 0, a cable can only pull)", i + 1)
        })
        .fields(|m| &mut m.tension[..]);
    let wrench = v.real("wrench_ext").array(6).input().unit_each(wrench_unit).start(0.0)
        .about_each(|j| format!("external wrench on the platform, {} (force in the world frame, torque about the platform origin in the world frame)", WRENCH[j]))
        .fields(|m| &mut m.wrench_ext[..]);
    // the continuous states z1, z2; a state that is an output depends on itself only
    let pose = v.real("pose").array(6).output().initial(Initial::Calculated).unit_each(pose_unit).state()
        .about_each(|j| format!("pose z1, {} (continuous state; starts at pose_start)", AXES[j]))
        .depends_on_itself()
        .get(|m, j| Ok(m.motion()?.pose()[j]));
    let pose_dot = v.real("pose_dot").array(6).output().initial(Initial::Calculated).unit_each(rate_unit).state()
        .derivative_of(&pose)
        .about_each(|j| format!("rate z2 = d(pose)/dt, {} (continuous state; starts at pose_dot_start)", AXES[j]))
        .depends_on_itself()
        .get(|m, j| Ok(m.motion()?.pose_dot()[j]));
    let states: Vec<ValueRef> = pose.iter().chain(&pose_dot).copied().collect();
    let all: Vec<ValueRef> = states.iter().chain(&tension).chain(&wrench).copied().collect();
    let acc = v.real("der(pose_dot)").array(6).unit_each(accel_unit).derivative_of(&pose_dot)
        .named_each(|j| format!("der(pose_dot[{}])", j + 1))
        .about_each(|j| format!("d(pose_dot)/dt, {}", AXES[j]));
    // with drives it depends on every state and input (the FMI default)
    let acc = if drives { acc } else { acc.depends(|_| all.clone()) };
    acc.get(|m, j| Ok(m.derived()?.0[j]));
    v.real("omega").array(3).output().unit("rad/s")
        .about_each(|k| format!("angular velocity ω = E(ν) ν̇, {} component in the world frame", AXES[k]))
        .depends(|_| [&pose[3..], &pose_dot[3..]].concat())
        .get(|m, k| Ok(m.motion()?.omega()[k]));
    v.real("pose_meas").array(6).output().unit_each(pose_unit)
        .about_each(|j| format!("measured pose, {}: pose plus Gaussian noise of noise_std_pose (CS: a new sample per communication step; ME: noise-free)", AXES[j]))
        .depends(|j| vec![pose[j]])
        .get(|m, j| {
            let me = m.model_exchange;
            let p = m.motion()?;
            Ok(if me { p.pose()[j] } else { p.measurement().pose[j] })
        });
    v.real("pose_dot_meas").array(6).output().unit_each(rate_unit)
        .about_each(|j| format!("measured rate, {}: pose_dot plus Gaussian noise of noise_std_pose_dot", AXES[j]))
        .depends(|j| vec![pose_dot[j]])
        .get(|m, j| {
            let me = m.model_exchange;
            let p = m.motion()?;
            Ok(if me { p.pose_dot()[j] } else { p.measurement().pose_dot[j] })
        });
    v.real("cable_length").array(m).output().unit("m")
        .about_each(|i| format!("length ρ_{i} of cable {i} = |a_i − p − R b_i|", i = i + 1))
        .depends(|_| pose.clone())
        .get(|m, i| Ok(m.motion()?.cables().length[i]));
    v.real("cable_speed").array(m).output().unit("m/s")
        .about_each(|i| format!("speed dρ_{i}/dt of cable {i}", i = i + 1))
        .depends(|_| states.clone())
        .get(|m, i| Ok(m.derived()?.1[i]));
    (pose, states)
}

/// The true robot, the initial state, the noise and the integration step.
#[rustfmt::skip] // a table: one variable per statement
fn declare_parameters(v: &mut Vars<CdprPlant>, st: &Starts) {
    declare_robot(v, &st.robot, false, "true");
    v.real("pose_start").array(6).parameter().unit_each(pose_unit).starts(&st.pose)
        .about_each(|j| format!("initial pose, {} (default: {})", AXES[j], st.origin))
        .fields(|m| &mut m.pose_start[..]);
    v.real("pose_dot_start").array(6).parameter().unit_each(rate_unit).starts(&st.pose_dot)
        .about_each(|j| format!("initial rate, {} (default: {})", AXES[j], st.origin))
        .fields(|m| &mut m.pose_dot_start[..]);
    v.real("noise_std_pose").array(6).parameter().unit_each(pose_unit).starts(&st.noise_pose).min(0.0)
        .about_each(|j| format!("standard deviation of the noise on pose_meas, {} (>= 0; 0 = none)", AXES[j]))
        .fields(|m| &mut m.noise_pose[..]);
    v.real("noise_std_pose_dot").array(6).parameter().unit_each(rate_unit).starts(&st.noise_pose_dot).min(0.0)
        .about_each(|j| format!("standard deviation of the noise on pose_dot_meas, {} (>= 0; 0 = none)", AXES[j]))
        .fields(|m| &mut m.noise_pose_dot[..]);
    v.real("max_step").parameter().unit("s").start(st.max_step).min(MIN_INTEGRATION_STEP)
        .about("largest internal RK4 step in Co-Simulation (>= 1e-9 s); a communication step h is split into ceil(h / max_step) equal steps")
        .field(|m| &mut m.max_step);
    v.integer("noise_seed").parameter().start(st.noise_seed).min(0)
        .about("seed of the noise generator (Xoshiro256++, >= 0); equal seeds give identical noise")
        .access(|m, _| Ok(m.noise_seed), |m, _, x| {
            if x < 0 {
                return Err(ModelError::rejected(format!(
                    "noise_seed must be >= 0 (the native seed of the same value gives the same noise), got {x}; the value was not set"
                )));
            }
            m.noise_seed = x;
            Ok(())
        });
}

/// The cable sensors and their noise (declared last, so that the value references above
/// stay); `pose` and `states` as [`declare_motion`] returns them.
#[rustfmt::skip] // a table: one variable per statement
fn declare_cable_sensors(v: &mut Vars<CdprPlant>, st: &Starts, pose: &[ValueRef], states: &[ValueRef]) {
    let m = st.robot.cables();
    // the cable sensors (declared last, so that the value references above stay)
    v.real("cable_length_meas").array(m).output().unit("m")
        .about_each(|i| format!("measured length of cable {}: cable_length plus white noise of noise_std_cable_length, quantised to noise_cable_length_resolution (CS: a new sample per communication step; ME: noise-free)", i + 1))
        .depends(|_| pose.to_vec())
        .get(|m, i| {
            if m.model_exchange {
                return Ok(m.motion()?.cables().length[i]);
            }
            Ok(m.motion()?.cable_measurement().length[i])
        });
    v.real("cable_speed_meas").array(m).output().unit("m/s")
        .about_each(|i| format!("measured speed of cable {}: cable_speed plus white noise of noise_std_cable_speed, quantised to noise_cable_speed_resolution (CS: a new sample per communication step; ME: noise-free)", i + 1))
        .depends(|_| states.to_vec())
        .get(|m, i| {
            if m.model_exchange {
                return Ok(m.derived()?.1[i]);
            }
            Ok(m.motion()?.cable_measurement().speed[i])
        });
    let c = &st.cable_noise;
    v.real("noise_cable_length_resolution").parameter().unit("m").start(c.length_resolution).min(0.0)
        .about("encoder resolution of cable_length_meas (quantisation step; >= 0, 0 = none)")
        .field(|m| &mut m.cable_noise.length_resolution);
    v.real("noise_std_cable_length").parameter().unit("m").start(c.length_std).min(0.0)
        .about("standard deviation of the white noise on cable_length_meas, added before the quantisation (>= 0; 0 = none)")
        .field(|m| &mut m.cable_noise.length_std);
    v.real("noise_cable_speed_resolution").parameter().unit("m/s").start(c.speed_resolution).min(0.0)
        .about("resolution of cable_speed_meas (quantisation step; >= 0, 0 = none)")
        .field(|m| &mut m.cable_noise.speed_resolution);
    v.real("noise_std_cable_speed").parameter().unit("m/s").start(c.speed_std).min(0.0)
        .about("standard deviation of the white noise on cable_speed_meas, added before the quantisation (>= 0; 0 = none)")
        .field(|m| &mut m.cable_noise.speed_std);
}

/// The drives of a robot with a `[drive]` (declared after every variable of the ideal
/// plant, so that their value references stay): the motor torques in, the drum angles and
/// speeds as continuous states and outputs, the measured cable tensions, the start stretch,
/// and one event indicator per cable (slack ↔ taut). `motion` = the pose and pose_dot states.
#[rustfmt::skip] // a table: one variable per statement
fn declare_drives(v: &mut Vars<CdprPlant>, st: &Starts, motion: &[ValueRef]) {
    let m = st.robot.cables();
    v.real("motor_torque").array(m).input().unit("N.m").starts(&st.torque_start)
        .about_each(|i| format!("motor torque of drive {} at the motor side of the gear (held over a communication step; saturated at the drive's ±torque_max; > 0 winds the cable in; default: the torques that hold cable_tension_start)", i + 1))
        .fields(|m| &mut m.motor_torque[..]);
    let angle = v.real("winch_angle").array(m).output().initial(Initial::Calculated).unit("rad").state()
        .about_each(|i| format!("drum angle θ_{i} of drive {i} (continuous state; > 0 wound in, 0 at the start: free length l0 = l0_home − r θ)", i = i + 1))
        .depends_on_itself()
        .get(|m, i| Ok(m.drives()?.winch_angle()[i]));
    let speed = v.real("winch_speed").array(m).output().initial(Initial::Calculated).unit("rad/s").state()
        .derivative_of(&angle)
        .about_each(|i| format!("drum speed dθ_{i}/dt of drive {i} (continuous state; starts turning with the cable, −l̇/r)", i = i + 1))
        .depends_on_itself()
        .get(|m, i| Ok(m.drives()?.winch_speed()[i]));
    let states: Vec<ValueRef> = motion.iter().chain(&angle).chain(&speed).copied().collect();
    // depends on every state and input (the FMI default)
    v.real("der(winch_speed)").array(m).unit("rad/s2").derivative_of(&speed)
        .named_each(|i| format!("der(winch_speed[{}])", i + 1))
        .about_each(|i| format!("drum acceleration of drive {}: (i τ_m − r T − b θ̇ − τ_c tanh(θ̇/ω_c)) / J", i + 1))
        .get(|md, i| {
            let m = md.tension.len();
            Ok(md.drive_derivative()?[12 + m + i])
        });
    v.real("cable_tension").array(m).output().unit("N")
        .about_each(|i| format!("measured tension of cable {}: k (l − l0) + c (l̇ − l̇0) when taut (clipped at 0), 0 when slack; never negative", i + 1))
        .depends(|_| states.clone())
        .get(|m, i| Ok(m.drives()?.tension()[i]));
    v.real("cable_tension_start").array(m).parameter().unit("N").starts(&st.tension_start).min(0.0)
        .about_each(|i| format!("tension cable {} is stretched to at the start, l0_home = EA l / (EA + T) (>= 0; default: the rigid tension distribution of the start state, as cdpr simulate)", i + 1))
        .fields(|m| &mut m.tension_start[..]);
    v.info_mut().event_indicators = m;
}

/// The declaration for the paper (`None`) or for the robot an FMU was packed for.
fn declare_for(setup: Option<&Setup>) -> ModelResult<Vars<CdprPlant>> {
    let st = Starts::of(setup)?;
    let description = if st.drive.is_some() {
        format!(
            "Cable-driven parallel robot (6 DoF, {} cables) with drives: rigid-body dynamics in regular-form coordinates on elastic cables that can go slack, paid out by winches (motor, gear, drum) under motor torques and an external wrench, with seeded measurement noise (docs/model.md §6)",
            st.robot.cables()
        )
    } else {
        format!(
            "Cable-driven parallel robot (6 DoF, {} cables): rigid-body dynamics in regular-form coordinates under cable tensions and an external wrench, with seeded measurement noise (Schenk et al., ICSTCC 2015)",
            st.robot.cables()
        )
    };
    Ok(cdpr_vars("CdprPlant", &description, setup, |v| {
        declare(v, &st)
    }))
}

/// The plant FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CdprPlant {
    model_exchange: bool,
    robot: RobotParams,
    pose_start: [f64; 6],
    pose_dot_start: [f64; 6],
    noise_pose: [f64; 6],
    noise_pose_dot: [f64; 6],
    noise_seed: i32,
    max_step: f64,
    /// The cable sensors' noise.
    #[serde(default)]
    cable_noise: CableNoise,
    /// One per cable of the declaration (m).
    tension: Vec<f64>,
    wrench_ext: [f64; 6],
    start_time: f64,
    plant: Option<Plant>,
    /// der(pose_dot) at the current state and inputs, computed once with the cable speeds
    /// (derived data: cleared by every change of state, input or parameter).
    #[serde(skip)]
    derived: Option<[f64; 6]>,
    /// The cable speeds of `derived` (valid while it is `Some`; sized m on first use).
    #[serde(skip)]
    speeds: Vec<f64>,
    /// The true drives (robot.toml's `[drive]`, fixed by the configuration; None: the ideal
    /// plant, tensions in).
    drive: Option<Drive>,
    /// With drives: the inputs `motor_torque` (m).
    motor_torque: Vec<f64>,
    /// With drives: the parameters `cable_tension_start` (m).
    tension_start: Vec<f64>,
    /// With drives: the plant (instead of `plant`), built from the parameters on first use.
    drives: Option<DrivePlant>,
    /// With drives: the derivative of the whole state at the current state and inputs
    /// (derived data, cleared with `derived`).
    #[serde(skip)]
    drive_derived: Option<Vec<f64>>,
}

/// A noise deviation error, named by its FMU variable.
fn noise_error(e: NoiseError) -> ModelError {
    let name = if e.pose_dot {
        "noise_std_pose_dot"
    } else {
        "noise_std_pose"
    };
    ModelError::error(format!(
        "{name}[{}] must be finite and >= 0, got {}",
        e.index, e.value
    ))
}

impl CdprPlant {
    /// The robot and the noise of the parameters, checked.
    fn checked(&self) -> ModelResult<(Robot, Noise)> {
        let robot = build_robot(&self.robot)?;
        IntegrationStep::new(self.max_step).map_err(|e| ModelError::error(e.to_string()))?;
        Noise::checked(0, self.noise_pose, self.noise_pose_dot).map_err(noise_error)?;
        if let Some((what, x)) = self.cable_noise.invalid() {
            let name = match what {
                "cable_length_resolution" => "noise_cable_length_resolution",
                "cable_length_std" => "noise_std_cable_length",
                "cable_speed_resolution" => "noise_cable_speed_resolution",
                _ => "noise_std_cable_speed",
            };
            return Err(ModelError::error(format!(
                "{name} must be finite and >= 0, got {x}"
            )));
        }
        let (np, nr, nc) = if self.model_exchange {
            ([0.0; 6], [0.0; 6], CableNoise::default())
        } else {
            (self.noise_pose, self.noise_pose_dot, self.cable_noise)
        };
        let noise = Noise::new(self.noise_seed as u64, np, nr).with_cables(nc);
        Ok((robot, noise))
    }

    /// The plant, built from the parameters on first use (parameters cannot change after).
    fn plant(&mut self) -> ModelResult<&mut Plant> {
        if self.plant.is_none() {
            let (robot, noise) = self.checked()?;
            let p = Plant::new(
                &robot,
                self.start_time,
                Vector6::from(self.pose_start),
                Vector6::from(self.pose_dot_start),
                noise,
            )
            .map_err(|e| ModelError::error(format!("start state: {e}")))?;
            self.plant = Some(p);
        }
        Ok(self.plant.as_mut().expect("just built"))
    }

    /// The plant with drives, built from the parameters on first use.
    fn drives(&mut self) -> ModelResult<&mut DrivePlant> {
        if self.drives.is_none() {
            let (mut robot, noise) = self.checked()?;
            robot.drive = self.drive;
            if let Some((i, t)) = (self.tension_start.iter().enumerate())
                .find(|(_, t)| !(t.is_finite() && **t >= 0.0))
            {
                return Err(ModelError::error(format!(
                    "cable_tension_start[{}] must be finite and >= 0 N, got {t}",
                    i + 1
                )));
            }
            let p = DrivePlant::new(
                &robot,
                self.start_time,
                Vector6::from(self.pose_start),
                Vector6::from(self.pose_dot_start),
                noise,
                &self.tension_start,
            )
            .map_err(|e| ModelError::error(format!("start state: {e}")))?;
            self.drives = Some(p);
        }
        Ok(self.drives.as_mut().expect("just built"))
    }

    /// Build the plant of this robot (with or without drives).
    fn build(&mut self) -> ModelResult<()> {
        if self.drive.is_some() {
            self.drives().map(|_| ())
        } else {
            self.plant().map(|_| ())
        }
    }

    /// The platform's plant (the ideal one, or the one inside the drive plant), built.
    fn motion(&mut self) -> ModelResult<&Plant> {
        if self.drive.is_some() {
            Ok(self.drives()?.plant())
        } else {
            Ok(self.plant()?)
        }
    }

    /// Is the drives' own tension loop closed (K_p or K_d > 0): `tension` is its set point.
    fn inner_loop(&self) -> bool {
        self.drive
            .is_some_and(|d| d.tension_kp > 0.0 || d.tension_kd > 0.0)
    }

    /// With drives: the derivative of the whole state [pose_dot, der(pose_dot), winch_speed,
    /// der(winch_speed)] at the current state and inputs (computed once).
    fn drive_derivative(&mut self) -> ModelResult<&[f64]> {
        if self.drive_derived.is_none() {
            let wrench = Vector6::from(self.wrench_ext);
            if self.drives.is_none() {
                self.drives()?;
            }
            let set = self.inner_loop().then_some(&self.tension[..]);
            let d = self.drives.as_mut().expect("just built");
            let dy = d
                .derivative(&self.motor_torque, set, &wrench)
                .map_err(|e| {
                    ModelError::discard(format!(
                        "{e}; the state is outside the model's domain, retry with a smaller step"
                    ))
                })?;
            self.drive_derived = Some(dy);
        }
        Ok(self.drive_derived.as_deref().expect("just computed"))
    }

    fn invalidate(&mut self) {
        self.plant = None;
        self.drives = None;
        self.derived = None;
        self.drive_derived = None;
    }

    /// der(pose_dot) and the cable speeds at the current state and inputs.
    fn derived(&mut self) -> ModelResult<([f64; 6], &[f64])> {
        if self.derived.is_none() && self.drive.is_some() {
            let dy = self.drive_derivative()?;
            let acc: [f64; 6] = std::array::from_fn(|j| dy[6 + j]);
            self.speeds.resize(self.tension.len(), 0.0);
            let p = self.drives.as_ref().expect("built").plant();
            p.cable_speeds(&mut self.speeds);
            self.derived = Some(acc);
        }
        if self.derived.is_none() {
            let wrench = Vector6::from(self.wrench_ext);
            self.plant()?;
            let p = self.plant.as_mut().expect("just built");
            let (time, pose, pose_dot) = (p.time(), *p.pose(), *p.pose_dot());
            let acc = p
                .derivative(time, &pose, &pose_dot, &self.tension, &wrench)
                .map_err(|e| {
                    // the state is outside the model's domain (gimbal lock |cos θ| < 1e-4):
                    // fmi2Discard (FMI 2.0 sec. 2.1.3), the integrator may retry a smaller
                    // step; nothing was changed
                    ModelError::discard(format!(
                        "{e}; the state is outside the model's domain, retry with a smaller step"
                    ))
                })?;
            // derivative() refreshed the cable scratch at the current state.
            self.speeds.resize(self.tension.len(), 0.0);
            p.cable_speeds(&mut self.speeds);
            self.derived = Some(acc.into());
        }
        Ok((self.derived.expect("just computed"), &self.speeds))
    }
}

impl HasRobot for CdprPlant {
    fn robot(&mut self) -> &mut RobotParams {
        &mut self.robot
    }
}

impl Model for CdprPlant {
    cdpr_fmu_common::declared_from_setup!(declare_for, "the paper's start values");

    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self> {
        let st = Starts::of(Setup::of(ctx)?.as_ref())?;
        Ok(Self {
            drive: st.drive,
            motor_torque: st.torque_start.clone(),
            tension_start: st.tension_start.clone(),
            drives: None,
            drive_derived: None,
            model_exchange: ctx.interface == Interface::ModelExchange,
            tension: vec![0.0; st.robot.cables()],
            robot: st.robot.to_params(),
            pose_start: st.pose,
            pose_dot_start: st.pose_dot,
            noise_pose: st.noise_pose,
            noise_pose_dot: st.noise_pose_dot,
            noise_seed: st.noise_seed,
            max_step: st.max_step,
            cable_noise: st.cable_noise,
            wrench_ext: [0.0; 6],
            start_time: 0.0,
            plant: None,
            derived: None,
            speeds: Vec::new(),
        })
    }

    fn changed(&mut self, causality: Causality) {
        match causality {
            // an input changes the derivatives, a parameter the plant
            Causality::Input => {
                self.derived = None;
                self.drive_derived = None;
            }
            _ => self.invalidate(),
        }
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.start_time = start_time;
        self.invalidate();
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()> {
        let noisy = self
            .noise_pose
            .iter()
            .chain(&self.noise_pose_dot)
            .any(|s| *s > 0.0)
            || !self.cable_noise.is_none();
        if self.model_exchange && noisy {
            log.log(
                true,
                "logStatusWarning",
                "Model Exchange has no sample instants: pose_meas, pose_dot_meas, cable_length_meas and cable_speed_meas are noise-free (noise applies in Co-Simulation, one sample per communication step)",
            );
        }
        self.build()
    }

    fn save_step(&self, backup: &mut Self, _t: f64, _h: f64) -> bool {
        // a step changes the plant's step state (and drops `derived` and `drive_derived`,
        // caches); it builds the plant when there is none, which changes more: then the
        // whole model is kept
        if let Some(d) = &self.drives {
            match &mut backup.drives {
                Some(b) => b.copy_step_state_from(d),
                None => backup.drives = Some(d.clone()),
            }
            return true;
        }
        let Some(p) = &self.plant else { return false };
        match &mut backup.plant {
            Some(b) => b.copy_step_state_from(p),
            None => backup.plant = Some(p.clone()),
        }
        true
    }

    fn restore_step(&mut self, backup: &Self) {
        if let (Some(p), Some(b)) = (&mut self.plant, &backup.plant) {
            p.copy_step_state_from(b);
        }
        if let (Some(d), Some(b)) = (&mut self.drives, &backup.drives) {
            d.copy_step_state_from(b);
        }
        self.derived = None;
        self.drive_derived = None;
    }

    fn step_non_finite(&self) -> Option<fmi2_export::guard::NonFinite> {
        #[derive(Serialize)]
        struct Changed<'a> {
            plant: Option<cdpr_core::plant::PlantStepState<'a>>,
            drives: Option<cdpr_core::drive::DriveStepState<'a>>,
        }
        fmi2_export::guard::first_non_finite(&Changed {
            plant: self.plant.as_ref().map(Plant::step_state),
            drives: self.drives.as_ref().map(DrivePlant::step_state),
        })
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        let (wrench, max_step) = (Vector6::from(self.wrench_ext), self.max_step);
        self.derived = None;
        if self.drive.is_some() {
            self.drive_derived = None;
            let inner = self.inner_loop();
            self.drives()?;
            let d = self.drives.as_mut().expect("just built");
            let r = if inner {
                d.step_tension(h, max_step, &self.motor_torque, &self.tension, &|_| wrench)
            } else {
                d.step(h, max_step, &self.motor_torque, &|_| wrench)
            };
            return r
                .map_err(|e| ModelError::error(format!("doStep: {e}; the state is unchanged")));
        }
        self.plant()?;
        let p = self.plant.as_mut().expect("just built");
        p.step(h, max_step, &self.tension, &|_| wrench)
            .map_err(|e| ModelError::error(format!("doStep: {e}; the state is unchanged")))
    }

    fn fits(&self, current: &Self) -> ModelResult<()> {
        let sizes = |m: &Self| {
            (
                m.tension.len(),
                m.robot.world_anchors.len(),
                m.robot.platform_anchors.len(),
                m.motor_torque.len(),
                m.tension_start.len(),
            )
        };
        if sizes(self) != sizes(current) {
            return Err(ModelError::error(format!(
                "(tensions, world anchors, platform anchors, motor torques, start tensions) = {:?}, this FMU has {:?}",
                sizes(self),
                sizes(current)
            )));
        }
        // the robot's name is no variable: a master cannot change it, a state of this
        // FMU has the name this FMU was declared with
        if self.robot.name != current.robot.name {
            return Err(ModelError::error(format!(
                "its robot is '{}', this FMU's is '{}'",
                self.robot.name, current.robot.name
            )));
        }
        // the drive data is no variable: the configuration fixes it
        if self.drive != current.drive {
            return Err(ModelError::error(
                "its drive data ([drive]) is not this FMU's",
            ));
        }
        if let (Some(d), Some(drive)) = (&self.drives, &self.drive) {
            if d.drive() != drive || d.plant().robot().cables() != self.tension.len() {
                return Err(ModelError::error(
                    "its drive plant has drives or cables that are not its own (a spliced state?)",
                ));
            }
        }
        // the plant inside is the one the parameters build (invalid parameters are
        // refused by validate_restored)
        let built = self
            .plant
            .as_ref()
            .or(self.drives.as_ref().map(DrivePlant::plant));
        if let (Some(p), Ok(robot)) = (built, build_robot(&self.robot)) {
            let (np, nr) = if self.model_exchange {
                ([0.0; 6], [0.0; 6])
            } else {
                (self.noise_pose, self.noise_pose_dot)
            };
            let mismatch = if p.robot().to_params() != robot.to_params() {
                Some(format!(
                    "a robot of {} cables, not the one of its parameters",
                    p.robot().cables()
                ))
            } else if *p.inertial() != Inertial::of(&robot) {
                Some("inertial parameters that are not its robot's".into())
            } else if p.noise().pose_std != np || p.noise().pose_dot_std != nr {
                Some("noise deviations that are not noise_std_pose, noise_std_pose_dot".into())
            } else {
                None
            };
            if let Some(m) = mismatch {
                return Err(ModelError::error(format!(
                    "its plant has {m} (a spliced state?)"
                )));
            }
        }
        Ok(())
    }

    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        let mut fresh = self.clone();
        fresh.invalidate();
        fresh.build()?;
        let m = self.robot.world_anchors.len();
        let drives = if self.drive.is_some() { m } else { 0 };
        if self.motor_torque.len() != drives || self.tension_start.len() != drives {
            return Err(ModelError::error(format!(
                "the state has {} motor torques and {} start tensions for {drives} drives",
                self.motor_torque.len(),
                self.tension_start.len()
            )));
        }
        if let Some(x) = self.motor_torque.iter().find(|x| !x.is_finite()) {
            return Err(ModelError::error(format!("motor_torque has {x}")));
        }
        if let Some(d) = &self.drives {
            if let Some(x) = fmi2_export::guard::first_non_finite(d) {
                return Err(ModelError::error(format!("drive plant: {x:?}")));
            }
        }
        if self.tension.len() != self.robot.world_anchors.len() {
            return Err(ModelError::error(format!(
                "the state has {} tensions for {} cables",
                self.tension.len(),
                self.robot.world_anchors.len()
            )));
        }
        let inputs = self.tension.iter().chain(&self.wrench_ext);
        if inputs.chain(&[self.start_time]).any(|x| !x.is_finite()) || self.noise_seed < 0 {
            return Err(ModelError::error(
                "tension, wrench_ext and the start time must be finite, noise_seed >= 0",
            ));
        }
        match &self.plant {
            Some(p) => p
                .validate()
                .map_err(|e| ModelError::error(format!("plant: {e}"))),
            None => Ok(()),
        }
    }

    fn set_time(&mut self, t: f64) -> ModelResult<()> {
        self.derived = None;
        if self.drive.is_some() {
            self.drive_derived = None;
            let d = self.drives()?;
            let p = d.plant();
            let (pose, pose_dot) = (*p.pose(), *p.pose_dot());
            let (th, w) = (d.winch_angle().to_vec(), d.winch_speed().to_vec());
            return d
                .set_state(t, pose, pose_dot, &th, &w)
                .map_err(|e| ModelError::error(e.to_string()));
        }
        let p = self.plant()?;
        let (pose, pose_dot) = (*p.pose(), *p.pose_dot());
        p.set_state(t, pose, pose_dot)
            .map_err(|e| ModelError::error(e.to_string()))
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> ModelResult<()> {
        if self.drive.is_some() {
            let d = self.drives()?;
            let m = d.winch_angle().len();
            x[..6].copy_from_slice(d.plant().pose().as_slice());
            x[6..12].copy_from_slice(d.plant().pose_dot().as_slice());
            x[12..12 + m].copy_from_slice(d.winch_angle());
            x[12 + m..].copy_from_slice(d.winch_speed());
            return Ok(());
        }
        let p = self.plant()?;
        x[..6].copy_from_slice(p.pose().as_slice());
        x[6..12].copy_from_slice(p.pose_dot().as_slice());
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult<()> {
        self.derived = None;
        self.drive_derived = None;
        let (pose, pose_dot) = (
            Vector6::from_column_slice(&x[..6]),
            Vector6::from_column_slice(&x[6..12]),
        );
        let r = if self.drive.is_some() {
            let d = self.drives()?;
            let m = d.winch_angle().len();
            d.set_state(d.time(), pose, pose_dot, &x[12..12 + m], &x[12 + m..])
        } else {
            let p = self.plant()?;
            p.set_state(p.time(), pose, pose_dot)
        };
        r.map_err(|e| match e {
            // a pose outside the model's domain (gimbal lock, a degenerate cable): FMI 2.0
            // sec. 2.1.3 asks for fmi2Discard, so the integrator can retry a smaller step
            PlantError::Dynamics { .. } => ModelError::discard(format!(
                "fmi2SetContinuousStates: {e}; the states are unchanged, retry with a smaller step"
            )),
            PlantError::Argument(_) => {
                ModelError::rejected(format!("fmi2SetContinuousStates: {e}; nothing was set"))
            }
        })
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> ModelResult<()> {
        if self.drive.is_some() {
            dx.copy_from_slice(self.drive_derivative()?);
            return Ok(());
        }
        let pose_dot = *self.plant()?.pose_dot();
        let acc = self.derived()?.0;
        dx[..6].copy_from_slice(pose_dot.as_slice());
        dx[6..12].copy_from_slice(&acc);
        Ok(())
    }

    fn get_nominals(&mut self, x: &mut [f64]) -> ModelResult<()> {
        x.iter_mut().for_each(|v| *v = 1.0);
        Ok(())
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> ModelResult<()> {
        if self.drive.is_none() {
            return if z.is_empty() {
                Ok(())
            } else {
                Err(ModelError::error("the ideal plant has no event indicators"))
            };
        }
        self.drives()?.event_indicators(z);
        Ok(())
    }
}

/// FMI 3.0: the cable families are arrays sized by `cables`; Model Exchange and
/// Co-Simulation.
impl fmi3_export::Export3 for CdprPlant {
    const CABLE_ARRAYS: &'static [&'static str] = &[
        "tension",
        "cable_length",
        "cable_speed",
        "world_anchor",
        "platform_anchor",
        "cable_length_meas",
        "cable_speed_meas",
    ];
    fn cables(info: &fmi2_export::ModelInfo) -> usize {
        cdpr_fmu_common::declared_tensions(info).unwrap_or(0)
    }
}

fmi2_export::export_fmu!(CdprPlant);
fmi3_export::export_fmu3!(CdprPlant);
