//! CdprController: the ASTC+FF, ASTC and ATSMC controllers with the tension distribution,
//! as an FMI 2.0 Co-Simulation FMU sampled at `sample_period`. The variable table and the
//! mapping of value references to [`cdpr::control::Controller`].
//!
//! Timing (docs/model.md §5, [`cdpr::control::sampled`]): the controller samples on its own grid
//! t_k = t0 + k·`sample_period` and accepts any communication step. At a communication point
//! on the grid, reading an output returns the command u_k computed once from the inputs just
//! set (direct feedthrough); fmi2DoStep(t, h) takes the samples in [t, t + h), those inside
//! the step from the inputs held; between grid points the outputs hold the last command.

#![warn(missing_docs)]
// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr::control::astc::{AlphaLaw, AstcGains, MuLaw};
use cdpr::control::atsmc::{AtsmcGains, N_PARAMS};
use cdpr::control::sampled::{SampledController, SampledError};
use cdpr::control::{Gains, Law, Measurement};
use cdpr::nalgebra::Vector6;
use cdpr::reference::RefPoint;
use cdpr::robot::{Robot, RobotParams};
use cdpr_fmi2::{
    Causality, InstanceContext, Log, Model, ModelError, ModelInfo, ModelResult, Start, ValueRef,
    Variability, Variable,
};
use cdpr_fmu_common::{
    accel_unit, build_robot, cdpr_model_info, declare_robot, discrete_output, get_robot, pose_unit,
    rate_unit, set_robot, wrench_unit, Group, RobotKey, Table, AXES, CABLES,
};
use serde::{Deserialize, Serialize};

/// A gain of the controllers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gain {
    /// ASTC Λ_j.
    Lambda(usize),
    /// ASTC ω_α.
    OmegaAlpha,
    /// ASTC γ.
    Gamma,
    /// ASTC α_min,j.
    AlphaMin(usize),
    /// ASTC α_j(0).
    AlphaInit(usize),
    /// ASTC ū_j.
    UBar(usize),
    /// ASTC k_β.
    BetaFactor,
    /// ASTC μ_j (constant law).
    Mu(usize),
    /// ASTC k_μ (proportional law).
    MuFactor,
    /// ASTC η (literal law).
    Eta,
    /// ATSMC K1_j.
    K1(usize),
    /// ATSMC K2_j.
    K2(usize),
    /// ATSMC β.
    Beta,
    /// ATSMC γ.
    AtsmcGamma,
    /// ATSMC ρ.
    Rho,
    /// ATSMC Λ_i.
    Adaptation(usize),
}

/// What a value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// Input: measured pose j.
    PoseMeas(usize),
    /// Input: measured rate j.
    PoseDotMeas(usize),
    /// Input: reference pose j.
    PoseRef(usize),
    /// Input: reference rate j.
    PoseDotRef(usize),
    /// Input: reference acceleration j.
    PoseDdotRef(usize),
    /// Output: tension i.
    Tension(usize),
    /// Output: wrench j.
    Wrench(usize),
    /// Output: feedforward / model part j.
    WrenchFf(usize),
    /// Output: sliding-mode / robust part j.
    WrenchSm(usize),
    /// Output: sliding variable j.
    Sigma(usize),
    /// Output: adaptive gain j.
    Alpha(usize),
    /// Output: tension-solver status (Integer).
    TensionStatus,
    /// Output: the time of the sample the outputs show.
    SampleTime,
    /// Output: the number of samples computed, the one shown included (Integer).
    SampleCount,
    /// Parameter: the law (Integer code, [`LAW_CODES`]).
    Law,
    /// Parameter: the ASTC μ law (Integer code, [`MU_LAW_CODES`]).
    MuLaw,
    /// Parameter: the ASTC α law (Integer code, [`ALPHA_LAW_CODES`]).
    AlphaLaw,
    /// Parameter: sampling period.
    SamplePeriod,
    /// Nominal robot parameter.
    Robot(RobotKey),
    /// A gain.
    Gain(Gain),
}

/// The variable table, built once.
pub fn table() -> &'static Table<Key> {
    static T: cdpr_fmi2::UnloadCell<Table<Key>> = cdpr_fmi2::UnloadCell::new();
    T.get_or_init(build_table)
}

fn law_code(l: Law) -> i32 {
    match l {
        Law::AstcFf => 1,
        Law::Astc => 2,
        Law::Atsmc => 3,
    }
}

/// The codes of `law` (an Integer parameter: masters such as libcosim and Ecos drop FMI 2.0
/// Enumerations), with what each selects.
pub const LAW_CODES: &[(i32, &str, &str)] = &[
    (
        1,
        "astc_ff",
        "adaptive super-twisting + feedforward dynamic inversion (the paper's controller)",
    ),
    (2, "astc", "adaptive super-twisting alone"),
    (
        3,
        "atsmc",
        "adaptive terminal sliding mode (the paper's baseline, ref. [2])",
    ),
];

/// The codes of `astc_mu_law`.
pub const MU_LAW_CODES: &[(i32, &str, &str)] = &[
    (1, "constant", "μ = astc_mu (default; works at Te = 1 ms)"),
    (
        2,
        "proportional",
        "μ = astc_mu_factor · α · Te (paper eq. 26; for fast sampling)",
    ),
];

/// The codes of `astc_alpha_law`.
pub const ALPHA_LAW_CODES: &[(i32, &str, &str)] = &[
    (1, "floor", "α ← max(α_min, α + Te α̇) (default)"),
    (
        2,
        "literal",
        "paper eq. 24b: α̇ = η while α <= α_min (overshoots below zero at Te = 1 ms)",
    ),
];

/// "1 = astc_ff, 2 = astc, 3 = atsmc".
fn code_list(codes: &[(i32, &str, &str)]) -> String {
    codes
        .iter()
        .map(|(c, n, _)| format!("{c} = {n}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// An Integer parameter selecting one of `codes` (min and max declared, every code spelled
/// out in the description).
fn code_parameter(name: &str, vr: ValueRef, codes: &[(i32, &str, &str)], what: &str) -> Variable {
    let items: Vec<String> = codes
        .iter()
        .map(|(c, n, d)| format!("{c} = {n}: {d}"))
        .collect();
    Variable::integer(name, vr, Causality::Parameter, Variability::Fixed)
        .with_min_max(codes[0].0, codes[codes.len() - 1].0)
        .with_start(Start::Integer(codes[0].0))
        .describe(format!("{what} (Integer code): {}", items.join("; ")))
}

fn build_table() -> Table<Key> {
    let nominal = Robot::paper(50.0, 50.0);
    let g = Gains::default();
    let mut t = Table::new();
    // Outputs declare no dependency list: they depend on every input (direct feedthrough)
    // and, during initialization, on the parameters too (the FMI default).
    let groups: [Group<Key>; 5] = [
        ("pose_meas", Key::PoseMeas, pose_unit, "measured pose z1"),
        (
            "pose_dot_meas",
            Key::PoseDotMeas,
            rate_unit,
            "measured rate z2",
        ),
        ("pose_ref", Key::PoseRef, pose_unit, "reference pose z1,d"),
        (
            "pose_dot_ref",
            Key::PoseDotRef,
            rate_unit,
            "reference rate z2,d",
        ),
        (
            "pose_ddot_ref",
            Key::PoseDdotRef,
            accel_unit,
            "reference acceleration ż2,d",
        ),
    ];
    for (name, key, unit, what) in groups {
        for j in 0..6 {
            let start = if name == "pose_meas" || name == "pose_ref" {
                if j == 2 {
                    5.5
                } else {
                    0.0
                }
            } else {
                0.0
            };
            t.real(key(j), |vr| {
                Variable::real(
                    format!("{name}[{}]", j + 1),
                    vr,
                    Causality::Input,
                    Variability::Discrete,
                    Some(unit(j)),
                )
                .with_start(Start::Real(start))
                .describe(format!("{what}, {}", AXES[j]))
            });
        }
    }
    for i in 0..CABLES {
        t.real(Key::Tension(i), |vr| {
            discrete_output(format!("tension[{}]", i + 1), vr, Some("N")).describe(format!(
                "commanded tension of cable {}, within [tension_min, tension_max]",
                i + 1
            ))
        });
    }
    let outs: [Group<Key>; 3] = [
        (
            "wrench",
            Key::Wrench,
            wrench_unit,
            "commanded wrench u = u_SM + u_FF",
        ),
        (
            "wrench_ff",
            Key::WrenchFf,
            wrench_unit,
            "feedforward (ASTC+FF) or model-based Y θ̂ (ATSMC) part of u",
        ),
        (
            "wrench_sm",
            Key::WrenchSm,
            wrench_unit,
            "sliding-mode (ASTC) or robust (ATSMC) part of u",
        ),
    ];
    for (name, key, unit, what) in outs {
        for j in 0..6 {
            t.real(key(j), |vr| {
                discrete_output(format!("{name}[{}]", j + 1), vr, Some(unit(j))).describe(format!(
                    "{what}, {}",
                    ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"][j]
                ))
            });
        }
    }
    for j in 0..6 {
        t.real(Key::Sigma(j), |vr| {
            discrete_output(format!("sigma[{}]", j + 1), vr, Some(rate_unit(j)))
                .describe(format!("sliding variable, {} (ASTC: σ = ė + Λ e; ATSMC: s = e + |ė|^γ sign(ė)/β, in the units of e)", AXES[j]))
        });
    }
    for j in 0..6 {
        t.real(Key::Alpha(j), |vr| {
            discrete_output(format!("alpha[{}]", j + 1), vr, None).describe(format!(
                "adaptive super-twisting gain α, {} (0 for ATSMC)",
                AXES[j]
            ))
        });
    }
    t.integer(Key::TensionStatus, |vr| {
        Variable::integer("tension_status", vr, Causality::Output, Variability::Discrete)
            .describe("tension solver: 0 = exact closed form, 1 = QP within bounds, 2 = infeasible wrench (nearest feasible tensions), 3 = solver failure (closed form clamped)")
    });
    t.integer(Key::Law, |vr| {
        code_parameter("law", vr, LAW_CODES, "control law")
    });
    t.real(Key::SamplePeriod, |vr| {
        Variable::parameter("sample_period", vr, 1e-3, Some("s"))
            .describe("sampling period Te of the controller's own grid t0 + k Te; any communication step is accepted, the outputs hold the last command between grid points")
    });
    declare_robot(&mut t, Key::Robot, &nominal, true, "nominal");
    let a = &g.astc;
    let arr = |t: &mut Table<Key>,
               name: &str,
               key: fn(usize) -> Gain,
               vals: &[f64],
               unit: fn(usize) -> Option<&'static str>,
               what: &str| {
        for (j, v) in vals.iter().enumerate() {
            t.real(Key::Gain(key(j)), |vr| {
                Variable::parameter(format!("{name}[{}]", j + 1), vr, *v, unit(j))
                    .describe(format!("{what}, component {}", j + 1))
            });
        }
    };
    let scalar =
        |t: &mut Table<Key>, name: &str, key: Gain, v: f64, unit: Option<&str>, what: &str| {
            t.real(Key::Gain(key), |vr| {
                Variable::parameter(name, vr, v, unit).describe(what)
            });
        };
    arr(
        &mut t,
        "astc_lambda",
        Gain::Lambda,
        &a.lambda,
        |_| Some("1/s"),
        "ASTC Λ, sliding surface σ = ė + Λ e",
    );
    scalar(
        &mut t,
        "astc_omega_alpha",
        Gain::OmegaAlpha,
        a.omega_alpha,
        None,
        "ASTC ω_α, gain adaptation rate (Table II)",
    );
    scalar(
        &mut t,
        "astc_gamma",
        Gain::Gamma,
        a.gamma,
        None,
        "ASTC γ of the adaptation law (Table II)",
    );
    arr(
        &mut t,
        "astc_alpha_min",
        Gain::AlphaMin,
        &a.alpha_min,
        |_| None,
        "ASTC α_min (Table II)",
    );
    arr(
        &mut t,
        "astc_alpha_init",
        Gain::AlphaInit,
        &a.alpha_min,
        |_| None,
        "ASTC α(0)",
    );
    arr(
        &mut t,
        "astc_u_bar",
        Gain::UBar,
        &a.u_bar,
        |j| Some(wrench_unit(j)),
        "ASTC ū, bound of |u_SM| above which v leaks",
    );
    scalar(
        &mut t,
        "astc_beta_factor",
        Gain::BetaFactor,
        a.beta_factor,
        None,
        "ASTC k_β in β = k_β α (eq. 25: 2)",
    );
    t.integer(Key::MuLaw, |vr| {
        code_parameter("astc_mu_law", vr, MU_LAW_CODES, "ASTC boundary-layer law")
    });
    arr(
        &mut t,
        "astc_mu",
        Gain::Mu,
        &a.mu,
        |j| Some(rate_unit(j)),
        "ASTC μ for the constant law",
    );
    scalar(
        &mut t,
        "astc_mu_factor",
        Gain::MuFactor,
        a.mu_factor,
        None,
        "ASTC k_μ for the proportional law (eq. 26: 4)",
    );
    t.integer(Key::AlphaLaw, |vr| {
        code_parameter(
            "astc_alpha_law",
            vr,
            ALPHA_LAW_CODES,
            "ASTC lower branch of the gain adaptation",
        )
    });
    scalar(
        &mut t,
        "astc_eta",
        Gain::Eta,
        a.eta,
        None,
        "ASTC η for the literal law",
    );
    let b = &g.atsmc;
    arr(
        &mut t,
        "atsmc_k1",
        Gain::K1,
        &b.k1,
        |_| None,
        "ATSMC K1 (Table III)",
    );
    arr(
        &mut t,
        "atsmc_k2",
        Gain::K2,
        &b.k2,
        |_| None,
        "ATSMC K2 (Table III)",
    );
    scalar(
        &mut t,
        "atsmc_beta",
        Gain::Beta,
        b.beta,
        None,
        "ATSMC β (Table III)",
    );
    scalar(
        &mut t,
        "atsmc_gamma",
        Gain::AtsmcGamma,
        b.gamma,
        None,
        "ATSMC γ (Table III)",
    );
    scalar(
        &mut t,
        "atsmc_rho",
        Gain::Rho,
        b.rho,
        None,
        "ATSMC ρ (Table III)",
    );
    arr(
        &mut t,
        "atsmc_adaptation",
        Gain::Adaptation,
        &b.adaptation,
        |_| None,
        "ATSMC Λ, adaptation rate of (m, m c_E, I_O)",
    );
    t.real(Key::SampleTime, |vr| {
        discrete_output("sample_time".into(), vr, Some("s"))
            .depends_on(vec![])
            .describe("time t0 + k Te of the sample whose command the outputs show (the grid point at or before the communication point)")
    });
    t.integer(Key::SampleCount, |vr| {
        Variable::integer("sample_count", vr, Causality::Output, Variability::Discrete)
            .depends_on(vec![])
            .describe(
                "number of samples computed so far, the one the outputs show included (k + 1)",
            )
    });
    t
}

/// The controller FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ControllerFmu {
    law: Law,
    sample_period: f64,
    robot: RobotParams,
    gains: Gains,
    meas: Measurement,
    reference: RefPoint,
    /// The first grid point (fmi2SetupExperiment's start time).
    start_time: f64,
    controller: Option<SampledController>,
    /// The warning about a communication step longer than [`LONGEST_TRACKING_STEP`] was
    /// logged (once per instance).
    #[serde(default)]
    long_step_warned: bool,
}

/// The longest communication step (s) at which the paper loop still tracks (RMS |e_pos|
/// < 1 mm over the 10 s scenario) in a Jacobi master such as libcosim; an exact master
/// (docs/fmu.md order) tracks up to [`LONGEST_EXACT_STEP`]. Measured by
/// tests/fmpy/test_masters.py::test_largest_tracking_step, stated in docs/fmu.md.
pub const LONGEST_TRACKING_STEP: f64 = 2e-3;

/// The longest communication step (s) at which the paper loop tracks in an exact master.
pub const LONGEST_EXACT_STEP: f64 = 3e-3;

fn get_gain(g: &Gains, k: Gain) -> f64 {
    let (a, b) = (&g.astc, &g.atsmc);
    match k {
        Gain::Lambda(j) => a.lambda[j],
        Gain::OmegaAlpha => a.omega_alpha,
        Gain::Gamma => a.gamma,
        Gain::AlphaMin(j) => a.alpha_min[j],
        Gain::AlphaInit(j) => a.alpha_init.unwrap_or(AstcGains::default().alpha_min)[j],
        Gain::UBar(j) => a.u_bar[j],
        Gain::BetaFactor => a.beta_factor,
        Gain::Mu(j) => a.mu[j],
        Gain::MuFactor => a.mu_factor,
        Gain::Eta => a.eta,
        Gain::K1(j) => b.k1[j],
        Gain::K2(j) => b.k2[j],
        Gain::Beta => b.beta,
        Gain::AtsmcGamma => b.gamma,
        Gain::Rho => b.rho,
        Gain::Adaptation(i) => b.adaptation[i],
    }
}

fn set_gain(g: &mut Gains, k: Gain, v: f64) {
    let (a, b): (&mut AstcGains, &mut AtsmcGains) = (&mut g.astc, &mut g.atsmc);
    match k {
        Gain::Lambda(j) => a.lambda[j] = v,
        Gain::OmegaAlpha => a.omega_alpha = v,
        Gain::Gamma => a.gamma = v,
        Gain::AlphaMin(j) => a.alpha_min[j] = v,
        Gain::AlphaInit(j) => a.alpha_init.get_or_insert(AstcGains::default().alpha_min)[j] = v,
        Gain::UBar(j) => a.u_bar[j] = v,
        Gain::BetaFactor => a.beta_factor = v,
        Gain::Mu(j) => a.mu[j] = v,
        Gain::MuFactor => a.mu_factor = v,
        Gain::Eta => a.eta = v,
        Gain::K1(j) => b.k1[j] = v,
        Gain::K2(j) => b.k2[j] = v,
        Gain::Beta => b.beta = v,
        Gain::AtsmcGamma => b.gamma = v,
        Gain::Rho => b.rho = v,
        Gain::Adaptation(i) => b.adaptation[i] = v,
    }
}

const _: () = assert!(N_PARAMS == 10);

/// The default gains with α(0) explicit (its start value, α_min of Table II), so that
/// setting `astc_alpha_min` does not change `astc_alpha_init`: parameters are independent.
fn explicit_gains() -> Gains {
    let mut g = Gains::default();
    g.astc.alpha_init = Some(g.astc.alpha_min);
    g
}

impl ControllerFmu {
    fn controller(&mut self) -> ModelResult<&mut SampledController> {
        if self.controller.is_none() {
            let robot = build_robot(&self.robot)?;
            let c = SampledController::build(
                self.law,
                &robot,
                &self.gains,
                self.sample_period,
                self.start_time,
            )
            .map_err(|e| match e {
                // name the FMU variables: astc.lambda[1] is astc_lambda[1]
                SampledError::Control(cdpr::control::ControlError::Config { problems }) => {
                    let named: Vec<String> = problems
                        .iter()
                        .map(|p| format!("{}: {}", p.key.replacen('.', "_", 1), p.message))
                        .collect();
                    ModelError::error(format!(
                        "invalid controller parameters: {}",
                        named.join("; ")
                    ))
                }
                SampledError::Refused(m) => {
                    ModelError::error(format!("invalid controller parameters: {m}"))
                }
                other => ModelError::error(other.to_string()),
            })?;
            self.controller = Some(c);
        }
        Ok(self.controller.as_mut().expect("just built"))
    }

    /// The outputs at the current communication point: on the grid the command for the
    /// current inputs (computed once), between grid points the last command.
    fn command(&mut self) -> ModelResult<&cdpr::control::Command> {
        let (meas, reference) = (self.meas, self.reference);
        self.controller()?
            .outputs(&meas, &reference)
            .map_err(|e| ModelError::error(e.to_string()))
    }
}

impl ControllerFmu {
    /// Log once per instance that a communication step above [`LONGEST_TRACKING_STEP`]
    /// is too long for the paper loop to track.
    fn warn_long_step(&mut self, h: f64, log: &mut dyn Log) {
        if h > LONGEST_TRACKING_STEP * (1.0 + 1e-9) && !self.long_step_warned {
            self.long_step_warned = true;
            log.log(
                true,
                "logStatusWarning",
                &format!(
                    "communication step {h} s is longer than {} s, the longest at which the paper loop tracks (RMS position error < 1 mm) in a Jacobi master ({} s in the exact order of docs/fmu.md): the inputs are held over the whole step; expect large errors or divergence (logged once)",
                    LONGEST_TRACKING_STEP, LONGEST_EXACT_STEP
                ),
            );
        }
    }
}

fn check_code(name: &str, v: i32, codes: &[(i32, &str, &str)]) -> ModelResult<()> {
    if codes.iter().any(|(c, _, _)| *c == v) {
        Ok(())
    } else {
        Err(ModelError::rejected(format!(
            "{name} = {v} is not a valid code (valid: {}); the value was not set",
            code_list(codes)
        )))
    }
}

impl Model for ControllerFmu {
    fn info() -> ModelInfo {
        let t = table();
        cdpr_model_info(
            "CdprController",
            "Cable-robot controller: adaptive super-twisting with feedforward (ASTC+FF), ASTC, or adaptive terminal sliding mode (ATSMC), followed by the tension distribution; sampled at sample_period (Schenk et al., ICSTCC 2015)",
            t.vars.clone(),
            vec![],
            vec![],
        )
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        let mut reference = RefPoint::default();
        reference.pose[2] = 5.5;
        Ok(Self {
            law: Law::AstcFf,
            sample_period: 1e-3,
            robot: Robot::paper(50.0, 50.0).to_params(),
            gains: explicit_gains(),
            meas: Measurement {
                pose: reference.pose,
                rates: Vector6::zeros(),
            },
            reference,
            start_time: 0.0,
            controller: None,
            long_step_warned: false,
        })
    }

    fn get_real(&mut self, vr: ValueRef) -> ModelResult<f64> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        Ok(match key {
            Key::PoseMeas(j) => self.meas.pose[j],
            Key::PoseDotMeas(j) => self.meas.rates[j],
            Key::PoseRef(j) => self.reference.pose[j],
            Key::PoseDotRef(j) => self.reference.rates[j],
            Key::PoseDdotRef(j) => self.reference.accel[j],
            Key::SamplePeriod => self.sample_period,
            Key::Robot(k) => get_robot(&self.robot, k),
            Key::Gain(g) => get_gain(&self.gains, g),
            Key::Tension(i) => self.command()?.tension[i],
            Key::Wrench(j) => self.command()?.wrench[j],
            Key::WrenchFf(j) => self.command()?.wrench_ff[j],
            Key::WrenchSm(j) => self.command()?.wrench_sm[j],
            Key::Sigma(j) => self.command()?.sigma[j],
            Key::Alpha(j) => self.command()?.alpha[j],
            Key::SampleTime => self.controller()?.sample_time(),
            Key::TensionStatus | Key::SampleCount | Key::Law | Key::MuLaw | Key::AlphaLaw => {
                return Err(ModelError::error(format!("variable {vr} is not a Real")))
            }
        })
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        match key {
            Key::PoseMeas(j) => self.meas.pose[j] = value,
            Key::PoseDotMeas(j) => self.meas.rates[j] = value,
            Key::PoseRef(j) => self.reference.pose[j] = value,
            Key::PoseDotRef(j) => self.reference.rates[j] = value,
            Key::PoseDdotRef(j) => self.reference.accel[j] = value,
            Key::SamplePeriod => {
                self.sample_period = value;
                self.controller = None;
            }
            Key::Robot(k) => {
                set_robot(&mut self.robot, k, value);
                self.controller = None;
            }
            Key::Gain(g) => {
                set_gain(&mut self.gains, g, value);
                self.controller = None;
            }
            _ => return Err(ModelError::error(format!("variable {vr} cannot be set"))),
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: ValueRef) -> ModelResult<i32> {
        match table().integer_key(vr) {
            Some(Key::TensionStatus) => Ok(self.command()?.tension_status.code()),
            Some(Key::SampleCount) => i32::try_from(self.controller()?.sample_count())
                .map_err(|_| ModelError::error("sample_count exceeds the Integer range")),
            Some(Key::Law) => Ok(law_code(self.law)),
            Some(Key::MuLaw) => Ok(match self.gains.astc.mu_law {
                MuLaw::Constant => 1,
                MuLaw::Proportional => 2,
            }),
            Some(Key::AlphaLaw) => Ok(match self.gains.astc.alpha_law {
                AlphaLaw::Floor => 1,
                AlphaLaw::Literal => 2,
            }),
            _ => Err(ModelError::error(format!("no Integer {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        match table().integer_key(vr) {
            Some(Key::Law) => {
                check_code("law", value, LAW_CODES)?;
                self.law = [Law::AstcFf, Law::Astc, Law::Atsmc][(value - 1) as usize];
            }
            Some(Key::MuLaw) => {
                check_code("astc_mu_law", value, MU_LAW_CODES)?;
                self.gains.astc.mu_law =
                    [MuLaw::Constant, MuLaw::Proportional][(value - 1) as usize];
            }
            Some(Key::AlphaLaw) => {
                check_code("astc_alpha_law", value, ALPHA_LAW_CODES)?;
                self.gains.astc.alpha_law =
                    [AlphaLaw::Floor, AlphaLaw::Literal][(value - 1) as usize];
            }
            _ => return Err(ModelError::error(format!("no settable Integer {vr}"))),
        }
        self.controller = None;
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.start_time = start_time;
        self.controller = None;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        self.controller().map(|_| ())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> ModelResult<()> {
        self.warn_long_step(h, log);
        let (meas, reference) = (self.meas, self.reference);
        let c = self.controller()?;
        let tripped = c.controller().guard().tripped();
        c.step(t, h, &meas, &reference).map_err(|e| match e {
            SampledError::Refused(m) => ModelError::rejected(m),
            e => ModelError::error(e.to_string()),
        })?;
        // the guard speaks once per episode: when a limit is first reached
        if let (false, Some(w)) = (tripped, c.controller().guard().warning()) {
            log.log(true, "logStatusWarning", &w);
        }
        Ok(())
    }
    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        let mut fresh = self.clone();
        fresh.controller = None;
        fresh.controller()?;
        for (what, v) in [
            ("pose_meas", &self.meas.pose),
            ("pose_dot_meas", &self.meas.rates),
            ("pose_ref", &self.reference.pose),
            ("pose_dot_ref", &self.reference.rates),
            ("pose_ddot_ref", &self.reference.accel),
        ] {
            if let Some((j, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(ModelError::error(format!("{what}[{}] is {x}", j + 1)));
            }
        }
        match &self.controller {
            Some(c) => c
                .validate()
                .map_err(|e| ModelError::error(format!("controller: {e}"))),
            None => Ok(()),
        }
    }
}

cdpr_fmi2::export_fmu!(ControllerFmu);
