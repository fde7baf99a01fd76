//! Controllers: the adaptive super-twisting controller with and without feedforward
//! (ASTC+FF, ASTC) and the adaptive terminal sliding-mode baseline (ATSMC), each followed
//! by the tension distribution.
//!
//! A [`Controller`] is a plain value (parameters plus state), so it can be cloned and
//! serialized. It runs at the sampling period Te in two calls per sample:
//! [`Controller::command`] computes the command u_k from the inputs at t_k without changing
//! the state (it may be called again with other inputs at the same sample), and
//! [`Controller::advance`] moves the internal states (v, α, θ̂) to t_k + Te using the inputs
//! of the last `command`. This is the timing the controller FMU exposes.

pub mod astc;
pub mod atsmc;
pub mod feedforward;
pub mod sampled;

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::dynamics::{regular_form, Inertial};
use crate::kinematics::{check_pitch, pose_error, CableState, KinematicsError};
use crate::reference::RefPoint;
use crate::robot::{Problem, Robot};
use crate::tension::{TensionOutcome, TensionSolver, TensionStatus};
use astc::{stability_limit, AlphaBound, AstcGains, AstcState, VInit, WrenchSaturation};
use atsmc::{AtsmcGains, AtsmcState};

/// The control law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// Adaptive super-twisting plus feedforward dynamic inversion (the paper's controller).
    AstcFf,
    /// Adaptive super-twisting alone.
    Astc,
    /// Adaptive terminal sliding mode (the paper's baseline, ref. [2]).
    Atsmc,
}

impl Law {
    /// All laws, in the order the study reports them.
    pub const ALL: [Law; 3] = [Law::AstcFf, Law::Astc, Law::Atsmc];

    /// The identifier used in files and on the command line.
    pub fn id(self) -> &'static str {
        match self {
            Law::AstcFf => "astc_ff",
            Law::Astc => "astc",
            Law::Atsmc => "atsmc",
        }
    }

    /// The name used in figures and tables.
    pub fn label(self) -> &'static str {
        match self {
            Law::AstcFf => "ASTC+FF",
            Law::Astc => "ASTC",
            Law::Atsmc => "ATSMC",
        }
    }

    /// Parse an identifier (`astc_ff`, `astc`, `atsmc`).
    pub fn parse(s: &str) -> Option<Law> {
        Law::ALL.into_iter().find(|l| l.id() == s)
    }
}

impl std::fmt::Display for Law {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.id())
    }
}

/// The measured state the controller sees.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Measurement {
    /// Measured pose z1 = [x, y, z, φ, θ, ψ] [m, rad].
    pub pose: Vector6<f64>,
    /// Measured rates z2 = [ẋ, ẏ, ż, φ̇, θ̇, ψ̇] [m/s, rad/s].
    pub pose_dot: Vector6<f64>,
}

/// The units of the sized gains (the ASTC's α_min, α(0), ū, ω_α, η, k_μ; the ATSMC's K1,
/// K2, Λ), docs/choices.md, "gains in acceleration units".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GainUnits {
    /// Per unit of the nominal inertia: the sliding-mode terms are accelerations, mapped to a
    /// wrench by the constant per-axis scale S of the nominal model ([`GainScale::of`]), so
    /// that the same numbers give the same closed-loop error dynamics on any robot (the
    /// default).
    #[default]
    Acceleration,
    /// Wrench-sized, as in the paper's Tables II and III (N, N m): right for a platform of
    /// the paper's size only.
    Wrench,
}

impl GainUnits {
    /// The identifier used in files (`acceleration`, `wrench`).
    pub fn id(self) -> &'static str {
        match self {
            GainUnits::Acceleration => "acceleration",
            GainUnits::Wrench => "wrench",
        }
    }
}

/// The factors from the gains' units to the paper's: per axis (ASTC's sized gains, the
/// ATSMC's K1, K2) and per inertial parameter (the ATSMC's Λ). All ones for wrench-sized
/// gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GainScale {
    /// S_j, the nominal inertia of axis j: 1 / (B̂⁻¹)_jj of the nominal mass matrix at zero
    /// orientation [kg, kg m²].
    pub axis: [f64; 6],
    /// The nominal scale of each of the 10 inertial parameters ([`atsmc::param_scale`]).
    pub params: [f64; atsmc::N_PARAMS],
}

impl GainScale {
    /// No scaling (wrench-sized gains).
    pub const ONE: GainScale = GainScale {
        axis: [1.0; 6],
        params: [1.0; atsmc::N_PARAMS],
    };

    /// The scale of gains in acceleration units on the nominal model `nominal`: S =
    /// [`axis_inertia`] and the parameters' [`atsmc::param_scale`].
    pub fn of(nominal: &Inertial) -> GainScale {
        GainScale {
            axis: axis_inertia(nominal),
            params: atsmc::param_scale(nominal),
        }
    }

    /// The scale for gains in `units` on `nominal`.
    pub fn for_units(units: GainUnits, nominal: &Inertial) -> GainScale {
        match units {
            GainUnits::Acceleration => GainScale::of(nominal),
            GainUnits::Wrench => GainScale::ONE,
        }
    }
}

/// The nominal inertia of each axis, S_j = 1 / (B̂⁻¹)_jj of the nominal mass matrix at zero
/// orientation (mass for translations, the inertia about the platform origin, coupling
/// included, for rotations): the wrench per unit acceleration of that axis alone, the same
/// inertia the α stability bound uses. The nominal mass and the diagonal of the inertia when
/// the mass matrix cannot be inverted (never for a valid robot).
pub fn axis_inertia(nominal: &Inertial) -> [f64; 6] {
    match regular_form(nominal, &Vector6::zeros(), &Vector6::zeros()) {
        Ok((_, h)) => std::array::from_fn(|j| 1.0 / h[(j, j)]),
        Err(_) => {
            let i = nominal.inertia;
            let m = nominal.mass;
            [m, m, m, i[(0, 0)], i[(1, 1)], i[(2, 2)]]
        }
    }
}

/// Gains of every law (each law uses its own part).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gains {
    /// The units of the sized gains of both laws (default: acceleration).
    pub units: GainUnits,
    /// ASTC (+FF) gains.
    pub astc: AstcGains,
    /// ATSMC gains.
    pub atsmc: AtsmcGains,
}

impl Gains {
    /// The paper's Tables II and III as they stand (wrench-sized).
    pub fn paper_wrench() -> Gains {
        Gains {
            units: GainUnits::Wrench,
            astc: AstcGains::paper_wrench(),
            atsmc: AtsmcGains::paper_wrench(),
        }
    }

    /// The same gains in `units` for the nominal model `nominal` (the same controller:
    /// the law multiplies gains in acceleration units by [`GainScale::of`]). ω_α and η, one
    /// number for every axis, are converted with S_1 (exact when S is the same on every axis,
    /// as for the paper's robot).
    pub fn in_units(&self, units: GainUnits, nominal: &Inertial) -> Gains {
        if units == self.units {
            return self.clone();
        }
        let s = GainScale::of(nominal);
        let (f, p): ([f64; 6], [f64; atsmc::N_PARAMS]) = match units {
            GainUnits::Wrench => (s.axis, s.params),
            GainUnits::Acceleration => (
                s.axis.map(|x| 1.0 / x),
                s.params.map(|x| if x > 0.0 { 1.0 / x } else { 1.0 }),
            ),
        };
        Gains {
            units,
            astc: self.astc.rescaled(&f, f[0]),
            atsmc: self.atsmc.rescaled(&f, &p),
        }
    }
}

/// Errors of a control step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControlError {
    /// An input is NaN or infinite.
    #[error("non-finite input {what}[{index}] = {value}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// 1-based component.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The measured pose is kinematically singular.
    #[error("measured pose: {0}")]
    Kinematics(#[from] KinematicsError),
    /// Bad configuration: every problem found, each with its key (`sample_period`,
    /// `astc.lambda[1]`, `atsmc.k1[3]`, …), like a robot file's problems.
    #[error("controller configuration: {}", join_problems(problems))]
    Config {
        /// The problems.
        problems: Vec<Problem>,
    },
}

/// Consecutive infeasible wrenches from which the guard warns (10 ms at Te = 1 ms).
pub const INFEASIBLE_RUN_WARNING: u32 = 10;

/// What the guard sees at one sample: the limits the controller is at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GuardFlags {
    /// Axes whose α is at its upper bound α_max (ASTC).
    pub alpha_at_bound: [bool; 6],
    /// Axes whose σ changes sign at every sample outside the boundary layer (the back-off
    /// is lowering α; ASTC).
    pub oscillating: [bool; 6],
    /// Consecutive samples, this one included, whose wrench the tensions cannot give.
    pub infeasible_run: u32,
    /// Consecutive samples, this one included, whose demanded wrench was infeasible and was
    /// scaled back to the cables' limits ([`astc::WrenchSaturation::Scale`]).
    #[serde(default)]
    pub saturated_run: u32,
}

impl GuardFlags {
    /// Whether any axis has α at its bound.
    pub fn any_alpha_at_bound(&self) -> bool {
        self.alpha_at_bound.iter().any(|&b| b)
    }
    /// Whether any axis oscillates at the sample rate.
    pub fn any_oscillating(&self) -> bool {
        self.oscillating.iter().any(|&b| b)
    }
    /// Whether the demanded wrench was saturated at this sample.
    pub fn saturated(&self) -> bool {
        self.saturated_run > 0
    }
}

/// The guard's account of an episode (since [`Controller::new`]): how often the controller
/// was at a limit. [`GuardReport::warning`] says it in words, for a log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GuardReport {
    /// Samples with α at its bound on some axis.
    pub alpha_at_bound_samples: u64,
    /// Samples with a sample-rate oscillation of σ on some axis.
    pub oscillation_samples: u64,
    /// Longest run of consecutive infeasible wrenches [samples].
    pub longest_infeasible_run: u32,
    /// Samples whose demanded wrench was saturated to the cables' limits.
    #[serde(default)]
    pub saturated_samples: u64,
    /// Longest run of consecutive saturated samples.
    #[serde(default)]
    pub longest_saturated_run: u32,
}

impl GuardReport {
    /// Add one committed sample.
    pub fn add(&mut self, f: &GuardFlags) {
        self.alpha_at_bound_samples += u64::from(f.any_alpha_at_bound());
        self.oscillation_samples += u64::from(f.any_oscillating());
        self.longest_infeasible_run = self.longest_infeasible_run.max(f.infeasible_run);
        self.saturated_samples += u64::from(f.saturated());
        self.longest_saturated_run = self.longest_saturated_run.max(f.saturated_run);
    }

    /// Whether a limit was reached: α at its bound, a sample-rate oscillation, or at least
    /// [`INFEASIBLE_RUN_WARNING`] consecutive infeasible or saturated wrenches.
    pub fn tripped(&self) -> bool {
        self.alpha_at_bound_samples > 0
            || self.oscillation_samples > 0
            || self.longest_infeasible_run >= INFEASIBLE_RUN_WARNING
            || self.longest_saturated_run >= INFEASIBLE_RUN_WARNING
    }

    /// The warning for a log, when a limit was reached.
    pub fn warning(&self) -> Option<String> {
        if !self.tripped() {
            return None;
        }
        let mut parts = Vec::new();
        if self.alpha_at_bound_samples > 0 {
            parts.push(format!(
                "the adaptive gain α was at its stability bound on {} samples",
                self.alpha_at_bound_samples
            ));
        }
        if self.oscillation_samples > 0 {
            parts.push(format!(
                "σ oscillated at the sample rate on {} samples (α backed off)",
                self.oscillation_samples
            ));
        }
        if self.longest_infeasible_run >= INFEASIBLE_RUN_WARNING {
            parts.push(format!(
                "{} consecutive commanded wrenches were infeasible for the cables",
                self.longest_infeasible_run
            ));
        }
        if self.longest_saturated_run >= INFEASIBLE_RUN_WARNING {
            parts.push(format!(
                "{} consecutive demanded wrenches were infeasible and saturated to the cables' limits ({} samples in all)",
                self.longest_saturated_run, self.saturated_samples
            ));
        }
        Some(format!(
            "controller at its limits: {}; the gains may not suit this robot (see docs/divergence.md)",
            parts.join("; ")
        ))
    }
}

fn join_problems(problems: &[Problem]) -> String {
    let all: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    all.join("; ")
}

/// Everything a control step computes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Command {
    /// Tracking error e = z1 − z1d (angles wrapped to (−π, π]).
    pub error: Vector6<f64>,
    /// Rate error ė = z2 − z2d.
    pub error_rate: Vector6<f64>,
    /// Sliding variable (ASTC: σ = ė + Λ e; ATSMC: s = e + β⁻¹|ė|^γ sign ė).
    pub sigma: Vector6<f64>,
    /// Adaptive gain α of the ASTC (zeros for ATSMC).
    pub alpha: Vector6<f64>,
    /// Commanded wrench u = u_SM + u_FF [N, N m], after the saturation (the wrench the
    /// tensions give unless the status says infeasible).
    pub wrench: Vector6<f64>,
    /// The wrench the law demanded before the saturation (equal to `wrench` when it was
    /// feasible or the saturation is off).
    #[serde(default)]
    pub wrench_demand: Vector6<f64>,
    /// The saturation factor λ in [0, 1]: `wrench` = anchor + λ (`wrench_demand` − anchor);
    /// 1 when the demand was not saturated.
    #[serde(default = "one")]
    pub saturation: f64,
    /// Feedforward / model-based part [N, N m].
    pub wrench_ff: Vector6<f64>,
    /// Sliding-mode part [N, N m] (after the saturation: `wrench` − `wrench_ff`).
    pub wrench_sm: Vector6<f64>,
    /// Cable tensions [N].
    pub tension: Vec<f64>,
    /// Tension-solver outcome.
    pub tension_status: TensionStatus,
    /// |W t − u|: how far the tensions miss the wrench.
    pub wrench_error: f64,
    /// The limits the controller is at.
    pub guard: GuardFlags,
}

/// A controller: law, nominal model, gains, state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// The law in use, carrying its own state.
    state: LawState,
    robot: Robot,
    nominal: Inertial,
    te: f64,
    gains: Gains,
    /// The factors from the gains' units to a wrench ([`GainScale::for_units`]).
    scale: GainScale,
    cables: CableState,
    solver: TensionSolver,
    command: Command,
    infeasible_run: u32,
    report: GuardReport,
    /// Whether a sample has been committed (the bumpless start applies before).
    started: bool,
    /// The tensions of the last committed sample (t_mid before the first).
    applied: Vec<f64>,
    /// Tensions of the saturation's line search.
    scratch: Vec<f64>,
    saturated_run: u32,
}

fn one() -> f64 {
    1.0
}

/// The control law in use with its own state: the state at the current sample (`now`) and
/// the update the last [`Controller::command`] computed from its inputs (`next`), which
/// [`Controller::advance`] applies.
// The ASTC variant is the larger (two states of 216 bytes); kept inline, not boxed: the
// control step allocates nothing (tests/alloc.rs).
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
enum LawState {
    /// The ASTC (eqs. 20-25), with the feedforward (ASTC+FF) or without (ASTC).
    Astc {
        /// u_FF of eq. 27 is added (ASTC+FF).
        feedforward: bool,
        /// (v, α, …) at the current sample.
        now: AstcState,
        /// The state after the last command's sample.
        next: AstcState,
    },
    /// The ATSMC baseline (docs/atsmc.md).
    Atsmc {
        /// θ̂ at the current sample.
        now: AtsmcState,
        /// θ̂ after the last command's sample.
        next: AtsmcState,
    },
}

impl LawState {
    fn law(&self) -> Law {
        match self {
            LawState::Astc {
                feedforward: true, ..
            } => Law::AstcFf,
            LawState::Astc { .. } => Law::Astc,
            LawState::Atsmc { .. } => Law::Atsmc,
        }
    }

    fn advance(&mut self) {
        match self {
            LawState::Astc { now, next, .. } => *now = *next,
            LawState::Atsmc { now, next } => *now = next.clone(),
        }
    }
}

/// What the law computes at one sample, before the tension distribution; `update` is its
/// state after the sample, stored by [`Controller::command`] only once nothing can fail.
struct LawOutput {
    sigma: Vector6<f64>,
    alpha: Vector6<f64>,
    wrench_ff: Vector6<f64>,
    wrench_sm: Vector6<f64>,
    update: LawUpdate,
}

/// The state update of one sample (inline, as [`LawState`]).
#[allow(clippy::large_enum_variant)]
enum LawUpdate {
    /// ASTC: the state the sample started from (after a bumpless start) and the next one.
    Astc { start: AstcState, next: AstcState },
    /// ATSMC: the next θ̂.
    Atsmc(AtsmcState),
}

/// Bisection steps of the saturation's line search (λ to 1e-9).
const SATURATION_STEPS: u32 = 30;

/// Active-set steps the saturation's line search may take per sample, in units of one
/// solve's cap (4 m + 20): where the cables are nearly dependent every solve can run to
/// its cap, and the budget bounds the sample's cost (docs/fmu.md). Past it the search
/// keeps the last feasible point.
const SATURATION_BUDGET: usize = 1;

impl Command {
    /// Hand every `f64` of the command to `f`, as slices, in serialization order (what the
    /// FMI layer's finiteness check walks).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        // every field named: a new one does not compile until it is sorted in here
        let Command {
            error,
            error_rate,
            sigma,
            alpha,
            wrench,
            wrench_demand,
            saturation,
            wrench_ff,
            wrench_sm,
            tension,
            tension_status: _, // an enum without numbers
            wrench_error,
            guard: _, // flags and counts
        } = self;
        for v in [error, error_rate, sigma, alpha, wrench, wrench_demand] {
            f(v.as_slice());
        }
        f(&[*saturation]);
        f(wrench_ff.as_slice());
        f(wrench_sm.as_slice());
        f(tension);
        f(&[*wrench_error]);
    }

    /// Make `self` equal to `other`, reusing the tension buffer (no allocation when both
    /// have the same number of cables).
    pub fn copy_from(&mut self, other: &Command) {
        let mut tension = std::mem::take(&mut self.tension);
        tension.clone_from(&other.tension);
        // every other field is `Copy`: a new one that is not does not compile until it is
        // copied here
        *self = Command { tension, ..*other };
    }
}

/// What a sample changes in a [`Controller`] ([`Controller::sample_state`]): the law's
/// state, the last command, the guard's counts and the tensions applied, and the scratch
/// the sample rewrote (cable geometry, the solver's warm start). Serialized, it is what
/// the FMI layer walks for non-finite numbers after a step.
#[derive(Debug, Serialize)]
pub struct SampleState<'a> {
    state: &'a LawState,
    command: &'a Command,
    applied: &'a [f64],
    cables: &'a CableState,
    solver: &'a TensionSolver,
    scratch: &'a [f64],
}

impl SampleState<'_> {
    /// Hand every `f64` of the sample state to `f`, as slices, in serialization order:
    /// the numbers its serialization holds, without serde (the FMI layer's finiteness check
    /// after a step).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        // every field named: a new one does not compile until it is sorted in here
        let SampleState {
            state,
            command,
            applied,
            cables,
            solver,
            scratch,
        } = self;
        match state {
            LawState::Astc { now, next, .. } => {
                now.visit_numbers(f);
                next.visit_numbers(f);
            }
            LawState::Atsmc { now, next } => {
                now.visit_numbers(f);
                next.visit_numbers(f);
            }
        }
        command.visit_numbers(f);
        f(applied);
        cables.visit_numbers(f);
        solver.visit_numbers(f);
        f(scratch);
    }
}

impl Controller {
    /// The part of the controller a sample ([`Controller::command`],
    /// [`Controller::advance`]) changes; the robot, the nominal model, the gains and the
    /// sample period are not in it.
    pub fn sample_state(&self) -> SampleState<'_> {
        SampleState {
            state: &self.state,
            command: &self.command,
            applied: &self.applied,
            cables: &self.cables,
            solver: &self.solver,
            scratch: &self.scratch,
        }
    }

    /// Copy from `other` what a sample changes ([`Controller::sample_state`] and the guard's
    /// counters), reusing the buffers: with `other` a controller of the same robot, law and
    /// gains (a copy of this one), `self` becomes equal to `other`, without an allocation
    /// when they have the same number of cables. The FMU's rollback copy (docs/fmu.md).
    pub fn copy_sample_state_from(&mut self, other: &Controller) {
        self.copy_advance_state_from(other);
        // the fields that copy_advance_state_from marks "a command's"
        self.cables.copy_from(&other.cables);
        self.solver.copy_from(&other.solver);
        self.command.copy_from(&other.command);
        self.scratch.clone_from(&other.scratch);
    }

    /// Copy from `other` what [`Controller::advance`] changes (the law's state, the guard's
    /// counts, the tensions applied), reusing the buffers: with `other` a copy of this
    /// controller that then only advanced, `self` becomes equal to `other`.
    pub fn copy_advance_state_from(&mut self, other: &Controller) {
        // every field named: a new one does not compile until it is sorted in here (a
        // command's fields: copied by copy_sample_state_from)
        let Controller {
            state,
            robot: _,   // set at construction
            nominal: _, // set at construction
            te: _,      // set at construction
            gains: _,   // set at construction
            scale: _,   // set at construction
            cables: _,  // a command's
            solver: _,  // a command's
            command: _, // a command's
            infeasible_run,
            report,
            started,
            applied,
            scratch: _, // a command's
            saturated_run,
        } = other;
        self.state.clone_from(state);
        self.infeasible_run = *infeasible_run;
        self.report = *report;
        self.started = *started;
        self.applied.clone_from(applied);
        self.saturated_run = *saturated_run;
    }

    /// A controller of `law` for the nominal model `robot` (geometry, inertial parameters,
    /// tension limits), sampled at `te` seconds.
    pub fn new(law: Law, robot: &Robot, gains: &Gains, te: f64) -> Result<Self, ControlError> {
        if !(te.is_finite() && te > 0.0) {
            return Err(ControlError::Config {
                problems: vec![Problem {
                    key: "sample_period".into(),
                    message: format!("must be finite and > 0 s, got {te}"),
                }],
            });
        }
        let problems = match law {
            Law::AstcFf | Law::Astc => gains
                .astc
                .problems()
                .into_iter()
                .map(|(k, m)| (format!("astc.{k}"), m))
                .collect::<Vec<_>>(),
            Law::Atsmc => gains
                .atsmc
                .problems()
                .into_iter()
                .map(|(k, m)| (format!("atsmc.{k}"), m))
                .collect(),
        };
        if !problems.is_empty() {
            return Err(config_error(problems));
        }
        let nominal = Inertial::of(robot);
        let scale = GainScale::for_units(gains.units, &nominal);
        let alpha_max = alpha_bound(&gains.astc, &scale, &nominal, te);
        if matches!(law, Law::AstcFf | Law::Astc) {
            let g = &gains.astc;
            let start = g.alpha_init.unwrap_or(g.alpha_min);
            let sc = &scale.axis;
            let (bound, units) = match gains.units {
                GainUnits::Acceleration => ("alpha_bound_factor · 2 √μ / Te, in acceleration units the same on every robot", "acceleration units"),
                GainUnits::Wrench => ("alpha_bound_factor · 2 I √μ / Te for this robot's nominal inertia I; gains in acceleration units (units = \"acceleration\") carry over from robot to robot", "wrench units"),
            };
            let problems: Vec<(String, String)> = (0..6)
                .filter(|&j| {
                    g.alpha_min[j] * sc[j] > alpha_max[j] || start[j] * sc[j] > alpha_max[j]
                })
                .map(|j| {
                    (
                        format!("astc.alpha_min[{}]", j + 1),
                        format!(
                            "α_min = {} and α(0) = {} ({units}) must not exceed the stability bound α_max = {:.4} ({bound})",
                            g.alpha_min[j], start[j], alpha_max[j] / sc[j]
                        ),
                    )
                })
                .collect();
            if !problems.is_empty() {
                return Err(config_error(problems));
            }
        }
        let astc = AstcState::bounded(&gains.astc, &scale.axis, alpha_max);
        let m = robot.cables();
        let state = match law {
            Law::AstcFf | Law::Astc => LawState::Astc {
                feedforward: law == Law::AstcFf,
                now: astc,
                next: astc,
            },
            Law::Atsmc => {
                let atsmc = AtsmcState::initial(&nominal);
                LawState::Atsmc {
                    now: atsmc.clone(),
                    next: atsmc,
                }
            }
        };
        Ok(Self {
            state,
            robot: robot.clone(),
            nominal,
            te,
            gains: gains.clone(),
            scale,
            cables: CableState::new(robot),
            solver: TensionSolver::new(robot),
            command: Command {
                error: Vector6::zeros(),
                error_rate: Vector6::zeros(),
                sigma: Vector6::zeros(),
                alpha: Vector6::from(astc.alpha),
                wrench: Vector6::zeros(),
                wrench_demand: Vector6::zeros(),
                saturation: 1.0,
                wrench_ff: Vector6::zeros(),
                wrench_sm: Vector6::zeros(),
                tension: vec![robot.tension_mid(); m],
                tension_status: TensionStatus::Exact,
                wrench_error: 0.0,
                guard: GuardFlags::default(),
            },
            infeasible_run: 0,
            report: GuardReport::default(),
            started: false,
            applied: vec![robot.tension_mid(); m],
            scratch: vec![robot.tension_mid(); m],
            saturated_run: 0,
        })
    }

    /// The guard's account of the episode so far (the samples committed by
    /// [`Controller::advance`]).
    pub fn guard(&self) -> &GuardReport {
        &self.report
    }

    /// The law.
    pub fn law(&self) -> Law {
        self.state.law()
    }
    /// The sampling period Te [s].
    pub fn sample_period(&self) -> f64 {
        self.te
    }
    /// The nominal robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }
    /// The gains.
    pub fn gains(&self) -> &Gains {
        &self.gains
    }
    /// The last command.
    #[inline]
    pub fn last(&self) -> &Command {
        &self.command
    }
    /// ASTC state (v, α) at the current sample (`None` for the ATSMC).
    pub fn astc_state(&self) -> Option<&AstcState> {
        match &self.state {
            LawState::Astc { now, .. } => Some(now),
            LawState::Atsmc { .. } => None,
        }
    }
    /// ATSMC state (θ̂) at the current sample (`None` for the ASTC laws).
    pub fn atsmc_state(&self) -> Option<&AtsmcState> {
        match &self.state {
            LawState::Atsmc { now, .. } => Some(now),
            LawState::Astc { .. } => None,
        }
    }

    /// Compute the command for the measurement and reference at the current sample. The
    /// internal state is not changed; [`Controller::advance`] applies the update of the
    /// last successful call.
    pub fn command(
        &mut self,
        meas: &Measurement,
        reference: &RefPoint,
    ) -> Result<&Command, ControlError> {
        for (what, v) in [
            ("pose_meas", &meas.pose),
            ("pose_dot_meas", &meas.pose_dot),
            ("pose_ref", &reference.pose),
            ("pose_dot_ref", &reference.pose_dot),
            ("pose_ddot_ref", &reference.accel),
        ] {
            if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(ControlError::NonFinite {
                    what,
                    index: i + 1,
                    value: *x,
                });
            }
        }
        check_pitch(meas.pose[4])?;
        // Everything is computed into locals and committed only once nothing can fail, so
        // a failed call changes nothing (and `advance` applies the last successful one).
        let e = pose_error(&meas.pose, &reference.pose);
        let edot = meas.pose_dot - reference.pose_dot;
        let LawOutput {
            sigma,
            alpha,
            wrench_ff,
            wrench_sm,
            update,
        } = self.law_output(meas, reference, &e, &edot)?;
        let wrench = wrench_sm + wrench_ff;
        if let Some((i, x)) = wrench.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(ControlError::NonFinite {
                what: "commanded wrench",
                index: i + 1,
                value: *x,
            });
        }
        self.cables.update(&self.robot, &meas.pose)?;
        let start = match (&mut self.state, update) {
            (LawState::Astc { next, .. }, LawUpdate::Astc { start, next: n }) => {
                *next = n;
                Some(start)
            }
            (LawState::Atsmc { next, .. }, LawUpdate::Atsmc(n)) => {
                *next = n;
                None
            }
            _ => unreachable!("a law's update is of its own kind"),
        };
        let c = &mut self.command;
        c.error = e;
        c.error_rate = edot;
        c.sigma = sigma;
        c.alpha = alpha;
        c.wrench_ff = wrench_ff;
        c.wrench_sm = wrench_sm;
        c.wrench = wrench;
        c.wrench_demand = wrench;
        c.saturation = 1.0;
        let saturate =
            start.is_some() && self.gains.astc.wrench_saturation == WrenchSaturation::Scale;
        // A measured platform outside the robot's frame is no pose to distribute tensions
        // at: the cheap closed form, clamped (bounded time per sample, docs/fmu.md).
        let frame = self.robot.in_frame(&nalgebra::Vector3::new(
            meas.pose[0],
            meas.pose[1],
            meas.pose[2],
        ));
        let (
            TensionOutcome {
                status,
                wrench_error,
            },
            saturated,
        ) = if frame {
            self.distribute(saturate)
        } else {
            let c = &mut self.command;
            let o = self
                .solver
                .solve_clamped(&self.cables.structure, &c.wrench, &mut c.tension);
            (o, false)
        };
        if let (true, Some(start)) = (saturated, start) {
            self.anti_windup(&start);
        }
        let c = &mut self.command;
        c.tension_status = status;
        c.wrench_error = wrench_error;
        let infeasible = matches!(
            status,
            TensionStatus::Infeasible | TensionStatus::SolverFailed
        );
        let saturated_run = if saturated { self.saturated_run + 1 } else { 0 };
        c.guard = match &self.state {
            LawState::Astc { next: n, .. } => GuardFlags {
                alpha_at_bound: n.at_bound(),
                oscillating: n.oscillating(&self.gains.astc),
                infeasible_run: 0,
                saturated_run,
            },
            LawState::Atsmc { .. } => GuardFlags::default(),
        };
        c.guard.infeasible_run = if infeasible {
            self.infeasible_run + 1
        } else {
            0
        };
        Ok(&self.command)
    }

    /// The tensions of the command's wrench (`self.command`): the tension distribution, and
    /// with `saturate` an infeasible demand scaled back to the cables' limits along the line
    /// from the wrench W t_{k−1} of the last tensions (feasible: t_{k−1} is within the
    /// limits) to the last feasible point, by bisection (the feasible wrenches form a convex
    /// set). Returns the solver's outcome and whether the demand was saturated.
    fn distribute(&mut self, saturate: bool) -> (TensionOutcome, bool) {
        let w = &self.cables.structure;
        let c = &mut self.command;
        let outcome = if saturate {
            self.solver.solve_feasible(w, &c.wrench, &mut c.tension)
        } else {
            None
        };
        let mut saturated = false;
        let outcome = match outcome {
            Some(o) => o,
            None if saturate => {
                // The demand is infeasible: scale it back along the line from the wrench
                // W t_{k−1} (feasible: t_{k−1} is within the limits) to the last feasible
                // point, by bisection (the feasible wrenches form a convex set).
                let mut anchor = Vector6::zeros();
                for (i, t) in self.applied.iter().enumerate() {
                    anchor += w.fixed_view::<6, 1>(0, i) * *t;
                }
                let d = c.wrench_demand - anchor;
                let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
                let mut budget = SATURATION_BUDGET * (4 * w.ncols() + 20);
                for _ in 0..SATURATION_STEPS {
                    if budget == 0 {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    let u = anchor + d * mid;
                    if self
                        .solver
                        .solve_feasible_exact(w, &u, &mut self.scratch, &mut budget)
                        .is_some()
                    {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                saturated = true;
                let mut u = anchor + d * lo;
                let o = match self.solver.solve_feasible(w, &u, &mut c.tension) {
                    Some(o) => o,
                    None => {
                        // λ = 0: the anchor itself (already tried when the search kept it)
                        let retry = lo > 0.0;
                        lo = 0.0;
                        u = anchor;
                        match retry
                            .then(|| self.solver.solve_feasible(w, &u, &mut c.tension))
                            .flatten()
                        {
                            Some(o) => o,
                            None => {
                                c.tension.copy_from_slice(&self.applied);
                                TensionOutcome {
                                    status: TensionStatus::Qp,
                                    wrench_error: crate::tension::residual(w, &c.tension, &u),
                                }
                            }
                        }
                    }
                };
                c.wrench = u;
                c.wrench_sm = u - c.wrench_ff;
                c.saturation = lo;
                o
            }
            None => self.solver.solve(w, &c.wrench, &mut c.tension),
        };
        (outcome, saturated)
    }

    /// Anti-windup after a saturated sample, on the axes where the demand was cut: v does
    /// not integrate further into the cut, α does not rise where its √σ term pushes into the
    /// cut (there the cables, not the gain, limit the correction). `start` is the ASTC state
    /// the sample started from.
    fn anti_windup(&mut self, start: &AstcState) {
        let c = &self.command;
        if let LawState::Astc { next: n, .. } = &mut self.state {
            let cut = c.wrench_demand - c.wrench;
            for j in 0..6 {
                if cut[j] * (n.v[j] - start.v[j]) > 0.0 {
                    n.v[j] = start.v[j];
                }
                // the √σ term −α √|σ| sign σ pushes into the cut: a larger α asks more
                if -astc::sign(c.sigma[j]) * cut[j] > 0.0 {
                    n.alpha[j] = n.alpha[j].min(start.alpha[j]);
                }
            }
        }
    }

    /// The law's part of a sample: σ, α, u_FF and u_SM from the errors, and the law's state
    /// after the sample (not stored here: a failed call changes nothing).
    fn law_output(
        &self,
        meas: &Measurement,
        reference: &RefPoint,
        e: &Vector6<f64>,
        edot: &Vector6<f64>,
    ) -> Result<LawOutput, ControlError> {
        match &self.state {
            LawState::Astc {
                feedforward, now, ..
            } => {
                let g = &self.gains.astc;
                let sigma: [f64; 6] = std::array::from_fn(|j| edot[j] + g.lambda[j] * e[j]);
                let mut state = *now;
                let bumpless = match g.v_init {
                    VInit::Zero => false,
                    VInit::Static => true,
                    VInit::Auto => {
                        // suspended: the cables cannot give u = 0 with every cable taut
                        !feedforward && !self.started && self.zero_wrench_slack(&meas.pose)?
                    }
                };
                if !feedforward && !self.started && bumpless {
                    // bumpless start: v(0) holds the platform at the measured pose
                    let hold = feedforward::feedforward(
                        &self.nominal,
                        &meas.pose,
                        &Vector6::zeros(),
                        &Vector6::zeros(),
                    );
                    state.v = hold.into();
                }
                let (u_sm, next) = state.step(g, &self.scale.axis, &sigma, self.te);
                if let Some((i, x)) = next
                    .v
                    .iter()
                    .chain(&next.alpha)
                    .enumerate()
                    .find(|(_, x)| !x.is_finite())
                {
                    return Err(ControlError::NonFinite {
                        what: "ASTC state (v, α)",
                        index: i + 1,
                        value: *x,
                    });
                }
                let ff = if *feedforward {
                    feedforward::feedforward(
                        &self.nominal,
                        &meas.pose,
                        &meas.pose_dot,
                        &reference.accel,
                    )
                } else {
                    Vector6::zeros()
                };
                Ok(LawOutput {
                    sigma: Vector6::from(sigma),
                    alpha: Vector6::from(now.alpha),
                    wrench_ff: ff,
                    wrench_sm: Vector6::from(u_sm),
                    update: LawUpdate::Astc { start: state, next },
                })
            }
            LawState::Atsmc { now, .. } => {
                let out = now.step(
                    &self.gains.atsmc,
                    &self.scale,
                    &self.nominal,
                    meas,
                    reference,
                    e,
                    edot,
                    self.te,
                )?;
                Ok(LawOutput {
                    sigma: out.surface,
                    alpha: Vector6::zeros(),
                    wrench_ff: out.wrench_model,
                    wrench_sm: out.wrench_robust,
                    update: LawUpdate::Atsmc(out.next),
                })
            }
        }
    }

    /// Whether the cables cannot give the zero wrench at `pose` with every tension above
    /// t_min (infeasible, or a cable at t_min: a suspended robot).
    fn zero_wrench_slack(&self, pose: &Vector6<f64>) -> Result<bool, ControlError> {
        let mut cables = CableState::new(&self.robot);
        cables.update(&self.robot, pose)?;
        let mut solver = self.solver.clone();
        let mut t = vec![0.0; self.robot.cables()];
        let margin = 1e-6 * (self.robot.tension_max - self.robot.tension_min);
        Ok(
            match solver.solve_feasible(&cables.structure, &Vector6::zeros(), &mut t) {
                None => true,
                Some(_) => t.iter().any(|&x| x <= self.robot.tension_min + margin),
            },
        )
    }

    /// Advance the internal states by one sample period with the inputs of the last
    /// [`Controller::command`].
    pub fn advance(&mut self) {
        self.infeasible_run = self.command.guard.infeasible_run;
        self.saturated_run = self.command.guard.saturated_run;
        self.started = true;
        self.applied.copy_from_slice(&self.command.tension);
        self.report.add(&self.command.guard);
        self.state.advance();
    }

    /// Check a controller restored from elsewhere (e.g. a serialized FMU state) with the
    /// rules of [`Controller::new`]: the sampling period and the gains, a valid nominal robot
    /// (tension_min < tension_max, ...) that the nominal model and the tension solver were
    /// built from, and finite states and last command with tensions within the limits.
    pub fn validate(&self) -> Result<(), ControlError> {
        let bad = |key: &str, message: String| config_error(vec![(key.into(), message)]);
        let robot = Robot::from_params(&self.robot.to_params(), "nominal robot")
            .map_err(|e| bad("robot", e.to_string()))?;
        let fresh = Controller::new(self.law(), &robot, &self.gains, self.te)?;
        if fresh.nominal != self.nominal
            || fresh.scale != self.scale
            || self.solver.t_min() != robot.tension_min
            || self.solver.t_max() != robot.tension_max
        {
            return Err(bad(
                "robot",
                "the nominal model or the tension limits are not those of the nominal robot".into(),
            ));
        }
        let c = &self.command;
        let law_states: [(&'static str, &[f64]); 4] = match &self.state {
            LawState::Astc { now, next, .. } => [
                ("ASTC state v", &now.v[..]),
                ("ASTC state α", &now.alpha[..]),
                ("ASTC next v", &next.v[..]),
                ("ASTC next α", &next.alpha[..]),
            ],
            LawState::Atsmc { now, next } => [
                ("ATSMC θ̂", now.theta.as_slice()),
                ("ATSMC next θ̂", next.theta.as_slice()),
                ("ATSMC θ̂", now.theta.as_slice()),
                ("ATSMC next θ̂", next.theta.as_slice()),
            ],
        };
        let states = law_states.into_iter().chain([
            ("error", c.error.as_slice()),
            ("error_rate", c.error_rate.as_slice()),
            ("sigma", c.sigma.as_slice()),
            ("alpha", c.alpha.as_slice()),
            ("wrench", c.wrench.as_slice()),
            ("wrench_ff", c.wrench_ff.as_slice()),
            ("wrench_sm", c.wrench_sm.as_slice()),
            ("tension", &c.tension[..]),
        ]);
        for (what, v) in states {
            if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(ControlError::NonFinite {
                    what,
                    index: i + 1,
                    value: *x,
                });
            }
        }
        let within = |t: &[f64]| {
            t.len() == robot.cables()
                && t.iter()
                    .all(|t| *t >= robot.tension_min && *t <= robot.tension_max)
        };
        if !within(&c.tension) || !within(&self.applied) || self.scratch.len() != robot.cables() {
            return Err(bad(
                "tension",
                format!(
                    "the last command's {} tensions (or the {} applied before) are not {} values within [{}, {}] N",
                    c.tension.len(),
                    self.applied.len(),
                    robot.cables(),
                    robot.tension_min,
                    robot.tension_max
                ),
            ));
        }
        Ok(())
    }
}

fn config_error(problems: Vec<(String, String)>) -> ControlError {
    ControlError::Config {
        problems: problems
            .into_iter()
            .map(|(key, message)| Problem { key, message })
            .collect(),
    }
}

/// α_max per axis (wrench-sized, as the state's α) for the nominal model `nominal` at
/// sample period `te`: `alpha_bound_factor` · [`stability_limit`], with the inertia of axis j
/// taken as [`axis_inertia`] (1 / (B⁻¹)_jj of the nominal mass matrix at zero orientation);
/// `scale` is [`GainScale::for_units`] of the gains' units.
pub fn alpha_bound(g: &AstcGains, scale: &GainScale, nominal: &Inertial, te: f64) -> [f64; 6] {
    match g.alpha_bound {
        AlphaBound::None => [f64::MAX; 6],
        AlphaBound::Stability => {
            let inertia = axis_inertia(nominal);
            std::array::from_fn(|j| {
                g.alpha_bound_factor * stability_limit(g, j, inertia[j], scale.axis[j], te)
            })
        }
    }
}
