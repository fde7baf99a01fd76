//! CdprPlant: the cable robot's rigid-body dynamics as an FMI 2.0 FMU (Co-Simulation and
//! Model Exchange in one). The variable table and the mapping of value references to
//! [`cdpr::plant::Plant`]; everything FMI-specific is the shared layer `cdpr-fmi2`.
//!
//! - inputs: `tension[1..8]` [N], `wrench_ext[1..6]` [N, N m]
//! - continuous states: `pose[1..6]` (z1 = x, y, z, φ, θ, ψ) and `pose_dot[1..6]` (z2)
//! - outputs: the states, `omega[1..3]`, `pose_meas`, `pose_dot_meas` (noisy, one noise
//!   sample per communication step in CS; noise-free in ME), `cable_length`, `cable_speed`
//! - parameters: the robot (paper robot, true parameters, by default), start state, noise,
//!   `max_step` (largest internal RK4 step in CS)

#![warn(missing_docs)]
// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr::nalgebra::Vector6;
use cdpr::plant::{IntegrationStep, Noise, NoiseError, Plant, PlantError};
use cdpr::robot::{Robot, RobotParams};
use cdpr::scenario::Scenario;
use cdpr_fmi2::{
    Causality, Initial, InstanceContext, Interface, Log, Model, ModelError, ModelInfo, ModelResult,
    Start, ValueRef, Variability, Variable,
};
use cdpr_fmu_common::{
    accel_unit, build_robot, cdpr_model_info, declare_robot, get_robot, pose_unit, rate_unit,
    set_robot, wrench_unit, RobotKey, Table, AXES, CABLES,
};
use serde::{Deserialize, Serialize};

/// What a value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// Input tension of cable i.
    Tension(usize),
    /// Input external wrench component j.
    WrenchExt(usize),
    /// State / output pose component j.
    Pose(usize),
    /// State / output rate component j (also der(pose[j])).
    PoseDot(usize),
    /// der(pose_dot[j]).
    PoseDdot(usize),
    /// Output angular velocity component k (world frame).
    Omega(usize),
    /// Output measured pose j.
    PoseMeas(usize),
    /// Output measured rate j.
    PoseDotMeas(usize),
    /// Output cable length i.
    CableLength(usize),
    /// Output cable speed i.
    CableSpeed(usize),
    /// Robot parameter.
    Robot(RobotKey),
    /// Parameter: start pose j.
    PoseStart(usize),
    /// Parameter: start rate j.
    PoseDotStart(usize),
    /// Parameter: noise standard deviation on pose j.
    NoisePose(usize),
    /// Parameter: noise standard deviation on rate j.
    NoisePoseDot(usize),
    /// Parameter: noise seed (Integer).
    NoiseSeed,
    /// Parameter: largest internal RK4 step in CS.
    MaxStep,
}

/// The variable table, built once.
pub fn table() -> &'static Table<Key> {
    static T: cdpr_fmi2::UnloadCell<Table<Key>> = cdpr_fmi2::UnloadCell::new();
    T.get_or_init(build_table)
}

fn defaults() -> (Robot, Scenario) {
    (Robot::paper(40.0, 40.0), Scenario::paper())
}

fn build_table() -> Table<Key> {
    let (robot, s) = defaults();
    let r0 = s.reference.eval(0.0);
    let noise = s.noise.clone().expect("paper scenario has noise");
    let mut t = Table::new();
    let tension: Vec<ValueRef> = (0..CABLES)
        .map(|i| {
            t.real(Key::Tension(i), |vr| {
                Variable::input(format!("tension[{}]", i + 1), vr, 0.0, Some("N")).describe(
                    format!(
                        "tension of cable {} (held over a communication step)",
                        i + 1
                    ),
                )
            })
        })
        .collect();
    let wrench: Vec<ValueRef> = (0..6)
        .map(|j| {
            t.real(Key::WrenchExt(j), |vr| {
                Variable::input(format!("wrench_ext[{}]", j + 1), vr, 0.0, Some(wrench_unit(j)))
                    .describe(format!(
                        "external wrench on the platform, {} (force in the world frame, torque about the platform origin in the world frame)",
                        ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"][j]
                    ))
            })
        })
        .collect();
    let pose: Vec<ValueRef> = (0..6)
        .map(|j| {
            t.real(Key::Pose(j), |vr| {
                Variable::real(
                    format!("pose[{}]", j + 1),
                    vr,
                    Causality::Output,
                    Variability::Continuous,
                    Some(pose_unit(j)),
                )
                .with_initial(Initial::Calculated)
                .describe(format!(
                    "pose z1, {} (continuous state; starts at pose_start)",
                    AXES[j]
                ))
            })
        })
        .collect();
    let pose_dot: Vec<ValueRef> = (0..6)
        .map(|j| {
            t.real(Key::PoseDot(j), |vr| {
                let mut v = Variable::real(
                    format!("pose_dot[{}]", j + 1),
                    vr,
                    Causality::Output,
                    Variability::Continuous,
                    Some(rate_unit(j)),
                )
                .with_initial(Initial::Calculated)
                .describe(format!(
                    "rate z2 = d(pose)/dt, {} (continuous state; starts at pose_dot_start)",
                    AXES[j]
                ));
                v.ty = cdpr_fmi2::VarType::Real {
                    unit: Some(rate_unit(j).into()),
                    derivative_of: Some(pose[j]),
                };
                v
            })
        })
        .collect();
    let states: Vec<ValueRef> = pose.iter().chain(&pose_dot).copied().collect();
    let inputs: Vec<ValueRef> = tension.iter().chain(&wrench).copied().collect();
    let all: Vec<ValueRef> = states.iter().chain(&inputs).copied().collect();
    for j in 0..6 {
        t.real(Key::PoseDdot(j), |vr| {
            Variable::derivative(
                format!("der(pose_dot[{}])", j + 1),
                vr,
                pose_dot[j],
                Some(accel_unit(j)),
            )
            .describe(format!("d(pose_dot)/dt, {}", AXES[j]))
            .depends_on(all.clone())
        });
    }
    // A state that is an output depends on itself only.
    for v in t.vars.iter_mut() {
        if v.name.starts_with("pose[") || v.name.starts_with("pose_dot[") {
            v.dependencies = Some(vec![v.vr]);
        }
    }
    let rot_states: Vec<ValueRef> = states[3..6].iter().chain(&states[9..12]).copied().collect();
    for k in 0..3 {
        t.real(Key::Omega(k), |vr| {
            Variable::output(format!("omega[{}]", k + 1), vr, Some("rad/s"))
                .describe(format!(
                    "angular velocity ω = E(ν) ν̇, {} component in the world frame",
                    ["x", "y", "z"][k]
                ))
                .depends_on(rot_states.clone())
        });
    }
    for j in 0..6 {
        t.real(Key::PoseMeas(j), |vr| {
            Variable::output(format!("pose_meas[{}]", j + 1), vr, Some(pose_unit(j)))
                .describe(format!("measured pose, {}: pose plus Gaussian noise of noise_std_pose (CS: a new sample per communication step; ME: noise-free)", AXES[j]))
                .depends_on(vec![pose[j]])
        });
    }
    for j in 0..6 {
        t.real(Key::PoseDotMeas(j), |vr| {
            Variable::output(format!("pose_dot_meas[{}]", j + 1), vr, Some(rate_unit(j)))
                .describe(format!(
                    "measured rate, {}: pose_dot plus Gaussian noise of noise_std_pose_dot",
                    AXES[j]
                ))
                .depends_on(vec![pose_dot[j]])
        });
    }
    for i in 0..CABLES {
        t.real(Key::CableLength(i), |vr| {
            Variable::output(format!("cable_length[{}]", i + 1), vr, Some("m"))
                .describe(format!(
                    "length ρ_{} of cable {} = |a_i − p − R b_i|",
                    i + 1,
                    i + 1
                ))
                .depends_on(pose.clone())
        });
    }
    for i in 0..CABLES {
        t.real(Key::CableSpeed(i), |vr| {
            Variable::output(format!("cable_speed[{}]", i + 1), vr, Some("m/s"))
                .describe(format!("speed dρ_{}/dt of cable {}", i + 1, i + 1))
                .depends_on(states.clone())
        });
    }
    declare_robot(&mut t, Key::Robot, &robot, false, "true");
    for j in 0..6 {
        t.real(Key::PoseStart(j), |vr| {
            Variable::parameter(
                format!("pose_start[{}]", j + 1),
                vr,
                r0.pose[j],
                Some(pose_unit(j)),
            )
            .describe(format!(
                "initial pose, {} (default: the paper reference at t = 0)",
                AXES[j]
            ))
        });
    }
    for j in 0..6 {
        t.real(Key::PoseDotStart(j), |vr| {
            Variable::parameter(
                format!("pose_dot_start[{}]", j + 1),
                vr,
                r0.rates[j],
                Some(rate_unit(j)),
            )
            .describe(format!(
                "initial rate, {} (default: the paper reference at t = 0)",
                AXES[j]
            ))
        });
    }
    for j in 0..6 {
        t.real(Key::NoisePose(j), |vr| {
            Variable::parameter(
                format!("noise_std_pose[{}]", j + 1),
                vr,
                noise.pose_std[j],
                Some(pose_unit(j)),
            )
            .describe(format!(
                "standard deviation of the noise on pose_meas, {} (0 = none)",
                AXES[j]
            ))
        });
    }
    for j in 0..6 {
        t.real(Key::NoisePoseDot(j), |vr| {
            Variable::parameter(
                format!("noise_std_pose_dot[{}]", j + 1),
                vr,
                noise.pose_dot_std[j],
                Some(rate_unit(j)),
            )
            .describe(format!(
                "standard deviation of the noise on pose_dot_meas, {} (0 = none)",
                AXES[j]
            ))
        });
    }
    t.real(Key::MaxStep, |vr| {
        Variable::parameter("max_step", vr, s.plant_step, Some("s"))
            .describe("largest internal RK4 step in Co-Simulation; a communication step h is split into ceil(h / max_step) equal steps")
    });
    t.integer(Key::NoiseSeed, |vr| {
        Variable::integer("noise_seed", vr, Causality::Parameter, Variability::Fixed)
            .with_start(Start::Integer(noise.seed as i32))
            .describe(
                "seed of the noise generator (Xoshiro256++); equal seeds give identical noise",
            )
    });
    t
}

/// The plant FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlantFmu {
    model_exchange: bool,
    robot: RobotParams,
    pose_start: [f64; 6],
    pose_dot_start: [f64; 6],
    noise_pose: [f64; 6],
    noise_pose_dot: [f64; 6],
    noise_seed: i32,
    max_step: f64,
    tension: [f64; CABLES],
    wrench_ext: [f64; 6],
    start_time: f64,
    plant: Option<Plant>,
    /// der(pose_dot) and the cable speeds at the current state and inputs, computed once
    /// (derived data: cleared by every change of state, input or parameter).
    #[serde(skip)]
    derived: Option<([f64; 6], [f64; CABLES])>,
}

/// A noise deviation error, named by its FMU variable.
fn noise_error(e: NoiseError) -> ModelError {
    let name = if e.rates {
        "noise_std_pose_dot"
    } else {
        "noise_std_pose"
    };
    ModelError::error(format!(
        "{name}[{}] must be finite and >= 0, got {}",
        e.index, e.value
    ))
}

impl PlantFmu {
    /// The plant, built from the parameters on first use (parameters cannot change after).
    fn plant(&mut self) -> ModelResult<&mut Plant> {
        if self.plant.is_none() {
            let robot = build_robot(&self.robot)?;
            IntegrationStep::new(self.max_step).map_err(|e| ModelError::error(e.to_string()))?;
            Noise::checked(0, self.noise_pose, self.noise_pose_dot).map_err(noise_error)?;
            let (np, nr) = if self.model_exchange {
                ([0.0; 6], [0.0; 6])
            } else {
                (self.noise_pose, self.noise_pose_dot)
            };
            let noise = Noise::new(self.noise_seed as u64, np, nr);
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

    fn invalidate(&mut self) {
        self.plant = None;
        self.derived = None;
    }

    /// der(pose_dot) and the cable speeds at the current state and inputs.
    fn derived(&mut self) -> ModelResult<&([f64; 6], [f64; CABLES])> {
        if self.derived.is_none() {
            let (tension, wrench) = (self.tension, Vector6::from(self.wrench_ext));
            let p = self.plant()?;
            let (time, pose, rates) = (p.time(), *p.pose(), *p.rates());
            let acc = p
                .derivative(time, &pose, &rates, &tension, &wrench)
                .map_err(|e| {
                    // the state is outside the model's domain (gimbal lock |cos θ| < 1e-4):
                    // fmi2Discard (FMI 2.0 sec. 2.1.3), the integrator may retry a smaller
                    // step; nothing was changed
                    ModelError::discard(format!(
                        "{e}; the state is outside the model's domain, retry with a smaller step"
                    ))
                })?;
            // derivative() refreshed the cable scratch at the current state.
            let mut speeds = [0.0; CABLES];
            p.cable_speeds(&mut speeds);
            self.derived = Some((acc.into(), speeds));
        }
        Ok(self.derived.as_ref().expect("just computed"))
    }
}

impl Model for PlantFmu {
    fn info() -> ModelInfo {
        let t = table();
        let states = (0..6)
            .map(|j| t.vr(&format!("pose[{}]", j + 1)).expect("pose"))
            .chain((0..6).map(|j| t.vr(&format!("pose_dot[{}]", j + 1)).expect("pose_dot")))
            .collect();
        cdpr_model_info(
            "CdprPlant",
            "Cable-driven parallel robot (6 DoF, 8 cables): rigid-body dynamics in regular-form coordinates under cable tensions and an external wrench, with seeded measurement noise (Schenk et al., ICSTCC 2015)",
            t.vars.clone(),
            states,
            vec![],
        )
    }

    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self> {
        let (robot, s) = defaults();
        let r0 = s.reference.eval(0.0);
        let noise = s.noise.expect("paper noise");
        Ok(Self {
            model_exchange: ctx.interface == Interface::ModelExchange,
            robot: robot.to_params(),
            pose_start: r0.pose.into(),
            pose_dot_start: r0.rates.into(),
            noise_pose: noise.pose_std,
            noise_pose_dot: noise.pose_dot_std,
            noise_seed: noise.seed as i32,
            max_step: s.plant_step,
            tension: [0.0; CABLES],
            wrench_ext: [0.0; 6],
            start_time: 0.0,
            plant: None,
            derived: None,
        })
    }

    fn get_real(&mut self, vr: ValueRef) -> ModelResult<f64> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        Ok(match key {
            Key::Tension(i) => self.tension[i],
            Key::WrenchExt(j) => self.wrench_ext[j],
            Key::Robot(k) => get_robot(&self.robot, k),
            Key::PoseStart(j) => self.pose_start[j],
            Key::PoseDotStart(j) => self.pose_dot_start[j],
            Key::NoisePose(j) => self.noise_pose[j],
            Key::NoisePoseDot(j) => self.noise_pose_dot[j],
            Key::MaxStep => self.max_step,
            Key::NoiseSeed => return Err(ModelError::error("noise_seed is an Integer")),
            Key::Pose(j) => self.plant()?.pose()[j],
            Key::PoseDot(j) => self.plant()?.rates()[j],
            Key::PoseDdot(j) => self.derived()?.0[j],
            Key::Omega(k) => self.plant()?.omega()[k],
            Key::PoseMeas(j) => {
                let me = self.model_exchange;
                let p = self.plant()?;
                if me {
                    p.pose()[j]
                } else {
                    p.measurement().pose[j]
                }
            }
            Key::PoseDotMeas(j) => {
                let me = self.model_exchange;
                let p = self.plant()?;
                if me {
                    p.rates()[j]
                } else {
                    p.measurement().rates[j]
                }
            }
            Key::CableLength(i) => self.plant()?.cables().length[i],
            Key::CableSpeed(i) => self.derived()?.1[i],
        })
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        match key {
            Key::Tension(i) => {
                if value < 0.0 {
                    // a cable can only pull (docs/choices.md: refused, not clamped)
                    return Err(ModelError::rejected(format!(
                        "tension[{}] = {value} N is negative, a cable can only pull; the value was not set",
                        i + 1
                    )));
                }
                self.tension[i] = value;
                self.derived = None;
            }
            Key::WrenchExt(j) => {
                self.wrench_ext[j] = value;
                self.derived = None;
            }
            Key::Robot(k) => {
                set_robot(&mut self.robot, k, value);
                self.invalidate();
            }
            Key::PoseStart(j) => {
                self.pose_start[j] = value;
                self.invalidate();
            }
            Key::PoseDotStart(j) => {
                self.pose_dot_start[j] = value;
                self.invalidate();
            }
            Key::NoisePose(j) => {
                self.noise_pose[j] = value;
                self.invalidate();
            }
            Key::NoisePoseDot(j) => {
                self.noise_pose_dot[j] = value;
                self.invalidate();
            }
            Key::MaxStep => {
                self.max_step = value;
                self.invalidate();
            }
            _ => return Err(ModelError::error(format!("variable {vr} cannot be set"))),
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: ValueRef) -> ModelResult<i32> {
        match table().integer_key(vr) {
            Some(Key::NoiseSeed) => Ok(self.noise_seed),
            _ => Err(ModelError::error(format!("no Integer {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        match table().integer_key(vr) {
            Some(Key::NoiseSeed) => {
                if value < 0 {
                    return Err(ModelError::rejected(format!(
                        "noise_seed must be >= 0 (the native seed of the same value gives the same noise), got {value}; the value was not set"
                    )));
                }
                self.noise_seed = value;
                self.invalidate();
                Ok(())
            }
            _ => Err(ModelError::error(format!("no Integer {vr}"))),
        }
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.start_time = start_time;
        self.invalidate();
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()> {
        if self.model_exchange
            && self
                .noise_pose
                .iter()
                .chain(&self.noise_pose_dot)
                .any(|s| *s > 0.0)
        {
            log.log(
                true,
                "logStatusWarning",
                "Model Exchange has no sample instants: pose_meas and pose_dot_meas are noise-free (noise applies in Co-Simulation, one sample per communication step)",
            );
        }
        self.plant().map(|_| ())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        let (tension, wrench, max_step) =
            (self.tension, Vector6::from(self.wrench_ext), self.max_step);
        self.derived = None;
        self.plant()?
            .step(h, max_step, &tension, &|_| wrench)
            .map_err(|e| ModelError::error(format!("doStep: {e}; the state is unchanged")))
    }

    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        let mut fresh = self.clone();
        fresh.invalidate();
        fresh.plant()?;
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
        let p = self.plant()?;
        let (pose, rates) = (*p.pose(), *p.rates());
        p.set_state(t, pose, rates)
            .map_err(|e| ModelError::error(e.to_string()))
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> ModelResult<()> {
        let p = self.plant()?;
        x[..6].copy_from_slice(p.pose().as_slice());
        x[6..12].copy_from_slice(p.rates().as_slice());
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult<()> {
        self.derived = None;
        let p = self.plant()?;
        let time = p.time();
        p.set_state(
            time,
            Vector6::from_column_slice(&x[..6]),
            Vector6::from_column_slice(&x[6..12]),
        )
        .map_err(|e| match e {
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
        let rates = *self.plant()?.rates();
        let acc = self.derived()?.0;
        dx[..6].copy_from_slice(rates.as_slice());
        dx[6..12].copy_from_slice(&acc);
        Ok(())
    }

    fn get_nominals(&mut self, x: &mut [f64]) -> ModelResult<()> {
        x.iter_mut().for_each(|v| *v = 1.0);
        Ok(())
    }
}

cdpr_fmi2::export_fmu!(PlantFmu);
