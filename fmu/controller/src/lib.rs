//! CdprController: the ASTC+FF, ASTC and ATSMC controllers with the tension distribution,
//! as an FMI 2.0 Co-Simulation FMU sampled at `sample_period`: the declaration of its
//! variables (one statement each) on [`cdpr_core::control::sampled::SampledController`].
//!
//! Timing (docs/model.md §5, [`cdpr_core::control::sampled`]): the controller samples on its own grid
//! t_k = t0 + k·`sample_period` and accepts any communication step. At a communication point
//! on the grid, reading an output returns the command u_k computed once from the inputs just
//! set (direct feedthrough); fmi2DoStep(t, h) takes the samples in [t, t + h), those inside
//! the step from the inputs held; between grid points the outputs hold the last command.

// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr_core::control::astc::{AlphaLaw, AstcGains, MuLaw, VInit, WrenchSaturation};
use cdpr_core::control::atsmc::N_PARAMS;
use cdpr_core::control::sampled::{SampledController, SampledError, MIN_SAMPLE_PERIOD};
use cdpr_core::control::{GainUnits, Gains, Law, Measurement};
use cdpr_core::drive::{cable_accelerations, cable_lengths, motor_torque_damped, Drive};
use cdpr_core::forward::{CableSensing, FkCertificate};
use cdpr_core::kinematics::{twist_from_pose_dot, CableState};
use cdpr_core::nalgebra::Vector6;
use cdpr_core::reference::RefPoint;
use cdpr_core::robot::{Robot, RobotParams};
use cdpr_core::scenario::Sensing;
use cdpr_fmu_common::{
    accel_unit, build_robot, cdpr_vars, declare_robot, pose_unit, rate_unit, wrench_unit, HasRobot,
    Setup, AXES, LONGEST_DRIVE_EXACT_STEP, LONGEST_DRIVE_TRACKING_STEP, WRENCH,
};
use fmi2_export::declare::{Code, Vars};
use fmi2_export::{Causality, InstanceContext, Log, Model, ModelError, ModelResult};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The codes of the Integer parameter `law` (an Integer: masters such as libcosim and Ecos
/// drop FMI 2.0 Enumerations), with what each selects.
pub const LAWS: &[Code<Law>] = &[
    Code::new(
        Law::AstcFf,
        "astc_ff",
        "adaptive super-twisting + feedforward dynamic inversion (the paper's controller)",
    ),
    Code::new(Law::Astc, "astc", "adaptive super-twisting alone"),
    Code::new(
        Law::Atsmc,
        "atsmc",
        "adaptive terminal sliding mode (the paper's baseline, ref. [2])",
    ),
];

/// The codes of the Integer parameter `measurement`.
pub const MEASUREMENTS: &[Code<Sensing>] = &[
    Code::new(
        Sensing::Pose,
        "pose",
        "pose_meas and pose_dot_meas (default)",
    ),
    Code::new(
        Sensing::CableLengths,
        "cable_lengths",
        "cable_length_meas and cable_speed_meas: the pose by forward kinematics warm-started from the last sample's (from fk_home at the first), the rates by least squares through the Jacobian; pose_meas and pose_dot_meas are ignored",
    ),
];

/// What the controller commands the plant with (the Integer parameter `actuation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Actuation {
    /// Cable tensions (`tension`; `motor_torque` is 0).
    #[default]
    Tensions,
    /// Motor torques of the drives (`motor_torque`, from the tension command on the nominal
    /// drive data); `tension` stays the command (the drives' tension set point).
    MotorTorques,
}

/// The codes of the Integer parameter `actuation`.
pub const ACTUATIONS: &[Code<Actuation>] = &[
    Code::new(
        Actuation::Tensions,
        "tensions",
        "the plant takes the cable tensions (tension); motor_torque is 0 (default for a robot without drives)",
    ),
    Code::new(
        Actuation::MotorTorques,
        "motor_torques",
        "the plant takes motor torques (motor_torque): the tension command mapped through the nominal robot's [drive] (drum radius, gear ratio, winch inertia, friction; torque limit), with the measured winch_speed and the cable accelerations the reference asks for; needs a nominal robot with a [drive] (default for an FMU packed for a robot with drives)",
    ),
];

/// The codes of the Integer parameter `astc_mu_law`.
pub const MU_LAWS: &[Code<MuLaw>] = &[
    Code::new(
        MuLaw::Constant,
        "constant",
        "μ = astc_mu (default; works at Te = 1 ms)",
    ),
    Code::new(
        MuLaw::Proportional,
        "proportional",
        "μ = astc_mu_factor · α · Te (paper eq. 26; for fast sampling)",
    ),
];

/// The codes of the Integer parameter `astc_alpha_law`.
pub const ALPHA_LAWS: &[Code<AlphaLaw>] = &[
    Code::new(
        AlphaLaw::Floor,
        "floor",
        "α ← max(α_min, α + Te α̇) (default)",
    ),
    Code::new(
        AlphaLaw::Literal,
        "literal",
        "paper eq. 24b: α̇ = η while α <= α_min (overshoots below zero at Te = 1 ms)",
    ),
];

/// The start values: the paper's (its nominal robot and gains, at rest at the home pose
/// (0, 0, 5.5)) or those of the robot and scenario an FMU was packed for (its nominal
/// robot, gains and sample period; the inputs at the scenario's start).
struct Starts {
    nominal: Robot,
    gains: Gains,
    sample_period: f64,
    meas: Measurement,
    reference: RefPoint,
    sensing: Sensing,
    /// The cable lengths and speeds at the measured start.
    cable_length: Vec<f64>,
    cable_speed: Vec<f64>,
    /// The nominal robot's drives (its `[drive]`).
    drive: Option<Drive>,
    /// The start of `actuation`: motor torques for a nominal robot with drives.
    actuation: Actuation,
    /// The drum speeds at the measured start, −l̇/r (0 without drives).
    winch_speed: Vec<f64>,
}

impl Starts {
    fn of(setup: Option<&Setup>) -> Starts {
        let mut st = Self::without_cables(setup);
        let mut cables = CableState::new(&st.nominal);
        if cables.update(&st.nominal, &st.meas.pose).is_ok() {
            let twist = twist_from_pose_dot(&st.meas.pose, &st.meas.pose_dot);
            let mut speed = vec![0.0; st.nominal.cables()];
            cables.speeds(&twist, &mut speed);
            st.cable_length = cables.length.clone();
            st.cable_speed = speed;
            if let Some(d) = &st.drive {
                st.winch_speed = st.cable_speed.iter().map(|v| -v / d.drum_radius).collect();
            }
        } else {
            st.cable_length = vec![1.0; st.nominal.cables()];
            st.cable_speed = vec![0.0; st.nominal.cables()];
        }
        if st.winch_speed.len() != st.nominal.cables() {
            st.winch_speed = vec![0.0; st.nominal.cables()];
        }
        st
    }

    fn without_cables(setup: Option<&Setup>) -> Starts {
        match setup {
            None => {
                let mut reference = RefPoint::default();
                reference.pose[2] = 5.5;
                Starts {
                    nominal: Robot::paper(50.0, 50.0),
                    gains: explicit_gains(Gains::default()),
                    sample_period: 1e-3,
                    meas: Measurement {
                        pose: reference.pose,
                        pose_dot: Vector6::zeros(),
                    },
                    reference,
                    sensing: Sensing::Pose,
                    cable_length: Vec::new(),
                    cable_speed: Vec::new(),
                    drive: None,
                    actuation: Actuation::Tensions,
                    winch_speed: Vec::new(),
                }
            }
            Some(c) => {
                let s = &c.scenario;
                let reference = s.reference.eval(0.0);
                Starts {
                    nominal: s.nominal.clone(),
                    gains: explicit_gains(s.gains.clone()),
                    sample_period: s.sample_period,
                    meas: Measurement {
                        pose: s.initial_pose.unwrap_or(reference.pose),
                        pose_dot: s.initial_pose_dot.unwrap_or(reference.pose_dot),
                    },
                    reference,
                    sensing: s.measurement,
                    cable_length: Vec::new(),
                    cable_speed: Vec::new(),
                    drive: s.nominal.drive,
                    actuation: if s.nominal.drive.is_some() {
                        Actuation::MotorTorques
                    } else {
                        Actuation::Tensions
                    },
                    winch_speed: Vec::new(),
                }
            }
        }
    }
}

/// The declaration for the paper (`None`) or for the robot an FMU was packed for.
fn declare_for(setup: Option<&Setup>) -> Vars<CdprController> {
    let st = Starts::of(setup);
    cdpr_vars(
        "CdprController",
        "Cable-robot controller: adaptive super-twisting with feedforward (ASTC+FF), ASTC, or adaptive terminal sliding mode (ATSMC), followed by the tension distribution; sampled at sample_period (Schenk et al., ICSTCC 2015)",
        setup,
        |v| declare(v, &st),
    )
}

/// The codes of the Integer parameter `gain_units` (docs/choices.md, "gains in acceleration
/// units").
pub const GAIN_UNITS: &[Code<GainUnits>] = &[
    Code::new(
        GainUnits::Acceleration,
        "acceleration",
        "the sized gains (astc_alpha_min, astc_alpha_init, astc_u_bar, astc_omega_alpha, astc_eta, astc_mu_factor, atsmc_k1, atsmc_k2, atsmc_adaptation) per unit of the nominal inertia: accelerations, the same numbers for any robot (default)",
    ),
    Code::new(
        GainUnits::Wrench,
        "wrench",
        "the sized gains wrench-sized (N, N.m), as the paper's Tables II and III",
    ),
];

/// The codes of the Integer parameter `astc_v_init` (docs/choices.md, "bumpless start").
pub const V_INITS: &[Code<VInit>] = &[
    Code::new(
        VInit::Auto,
        "auto",
        "ASTC without FF starts at the nominal static wrench when the cables cannot give the zero wrench with every cable taut (a suspended robot), else at 0 (default)",
    ),
    Code::new(
        VInit::Static,
        "static",
        "ASTC without FF always starts at the nominal static wrench",
    ),
    Code::new(VInit::Zero, "zero", "v(0) = 0 (the paper)"),
];

/// The codes of the Integer parameter `astc_wrench_saturation`.
pub const WRENCH_SATURATIONS: &[Code<WrenchSaturation>] = &[
    Code::new(
        WrenchSaturation::Scale,
        "scale",
        "an infeasible demand is scaled back to the cables' limits, with anti-windup (default)",
    ),
    Code::new(
        WrenchSaturation::None,
        "none",
        "the infeasible demand goes to the tension solver (nearest feasible tensions)",
    ),
];

/// The variables: one statement each (name, size, causality, unit, start, min, description
/// and the field or getter/setter), value references in this order: the signals, the law
/// and its gains, then the variables appended after the paper FMU's.
fn declare(v: &mut Vars<CdprController>, st: &Starts) {
    declare_signals(v, st);
    declare_gains(v, st);
    declare_appended(v, st);
}

/// The inputs and the outputs of the command.
#[rustfmt::skip] // a table: one variable per statement
fn declare_signals(v: &mut Vars<CdprController>, st: &Starts) {
    let m = st.nominal.cables();
    let (meas, r) = (&st.meas, &st.reference);
    // Inputs. Outputs declare no dependency list: they depend on every input (direct
    // feedthrough) and, during initialization, on the parameters too (the FMI default).
    v.real("pose_meas").array(6).input().discrete().unit_each(pose_unit).starts(meas.pose.as_slice())
        .about_each(|j| format!("measured pose z1, {}", AXES[j]))
        .fields(|m| m.meas.pose.as_mut_slice());
    v.real("pose_dot_meas").array(6).input().discrete().unit_each(rate_unit).starts(meas.pose_dot.as_slice())
        .about_each(|j| format!("measured rate z2, {}", AXES[j]))
        .fields(|m| m.meas.pose_dot.as_mut_slice());
    v.real("pose_ref").array(6).input().discrete().unit_each(pose_unit).starts(r.pose.as_slice())
        .about_each(|j| format!("reference pose z1,d, {}", AXES[j]))
        .fields(|m| m.reference.pose.as_mut_slice());
    v.real("pose_dot_ref").array(6).input().discrete().unit_each(rate_unit).starts(r.pose_dot.as_slice())
        .about_each(|j| format!("reference rate z2,d, {}", AXES[j]))
        .fields(|m| m.reference.pose_dot.as_mut_slice());
    v.real("pose_ddot_ref").array(6).input().discrete().unit_each(accel_unit).starts(r.accel.as_slice())
        .about_each(|j| format!("reference acceleration ż2,d, {}", AXES[j]))
        .fields(|m| m.reference.accel.as_mut_slice());
    // Outputs
    v.real("tension").array(m).output().discrete().unit("N")
        .about_each(|i| format!("commanded tension of cable {}, within [tension_min, tension_max]", i + 1))
        .get(|m, i| Ok(m.command()?.tension[i]));
    v.real("wrench").array(6).output().discrete().unit_each(wrench_unit)
        .about_each(|j| format!("commanded wrench u = u_SM + u_FF, {}", WRENCH[j]))
        .get(|m, j| Ok(m.command()?.wrench[j]));
    v.real("wrench_ff").array(6).output().discrete().unit_each(wrench_unit)
        .about_each(|j| format!("feedforward (ASTC+FF) or model-based Y θ̂ (ATSMC) part of u, {}", WRENCH[j]))
        .get(|m, j| Ok(m.command()?.wrench_ff[j]));
    v.real("wrench_sm").array(6).output().discrete().unit_each(wrench_unit)
        .about_each(|j| format!("sliding-mode (ASTC) or robust (ATSMC) part of u, {}", WRENCH[j]))
        .get(|m, j| Ok(m.command()?.wrench_sm[j]));
    v.real("sigma").array(6).output().discrete().unit_each(rate_unit)
        .about_each(|j| format!("sliding variable, {} (ASTC: σ = ė + Λ e; ATSMC: s = e + |ė|^γ sign(ė)/β, in the units of e)", AXES[j]))
        .get(|m, j| Ok(m.command()?.sigma[j]));
    v.real("alpha").array(6).output().discrete()
        .about_each(|j| format!("adaptive super-twisting gain α, {} (0 for ATSMC)", AXES[j]))
        .get(|m, j| Ok(m.command()?.alpha[j]));
    v.integer("tension_status").output().discrete()
        .about("tension solver: 0 = exact closed form, 1 = QP within bounds, 2 = infeasible wrench (nearest feasible tensions), 3 = solver failure (closed form clamped)")
        .get(|m, _| Ok(m.command()?.tension_status.code()));
}

/// The parameters: the law, the sample period, the nominal robot and both laws' gains.
#[rustfmt::skip] // a table: one variable per statement
fn declare_gains(v: &mut Vars<CdprController>, st: &Starts) {
    let (a, b) = (&st.gains.astc, &st.gains.atsmc);
    // the sized gains in the start values' units (gain_units)
    let accel = st.gains.units == GainUnits::Acceleration;
    let sized_unit = move |j: usize| if accel { accel_unit(j) } else { wrench_unit(j) };
    // Parameters
    v.integer("law").parameter().codes(LAWS).start(Code::of(LAWS, Law::AstcFf))
        .about("control law")
        .access(|m, _| Ok(Code::of(LAWS, m.law)), |m, _, c| { m.law = Code::at(LAWS, c); Ok(()) });
    v.real("sample_period").parameter().unit("s").start(st.sample_period).min(MIN_SAMPLE_PERIOD)
        .about("sampling period Te of the controller's own grid t0 + k Te (>= 1e-9 s); any communication step is accepted, the outputs hold the last command between grid points")
        .field(|m| &mut m.sample_period);
    declare_robot(v, &st.nominal, true, "nominal");
    v.real("astc_lambda").array(6).parameter().unit("1/s").starts(&a.lambda)
        .about_each(|j| format!("ASTC Λ, sliding surface σ = ė + Λ e, component {}", j + 1))
        .fields(|m| &mut m.gains.astc.lambda[..]);
    v.real("astc_omega_alpha").parameter().start(a.omega_alpha)
        .about("ASTC ω_α, gain adaptation rate (Table II; in the units of gain_units)")
        .field(|m| &mut m.gains.astc.omega_alpha);
    v.real("astc_gamma").parameter().start(a.gamma)
        .about("ASTC γ of the adaptation law (Table II)")
        .field(|m| &mut m.gains.astc.gamma);
    v.real("astc_alpha_min").array(6).parameter().starts(&a.alpha_min)
        .about_each(|j| format!("ASTC α_min (Table II; in the units of gain_units), component {}", j + 1))
        .fields(|m| &mut m.gains.astc.alpha_min[..]);
    v.real("astc_alpha_init").array(6).parameter().starts(&a.alpha_init.unwrap_or(a.alpha_min))
        .about_each(|j| format!("ASTC α(0) (in the units of gain_units), component {}", j + 1))
        .fields(|m| m.gains.astc.alpha_init.get_or_insert(AstcGains::default().alpha_min));
    v.real("astc_u_bar").array(6).parameter().unit_each(sized_unit).starts(&a.u_bar)
        .about_each(|j| format!("ASTC ū, bound of |u_SM| above which v leaks (in the units of gain_units), component {}", j + 1))
        .fields(|m| &mut m.gains.astc.u_bar[..]);
    v.real("astc_beta_factor").parameter().start(a.beta_factor)
        .about("ASTC k_β in β = k_β α (eq. 25: 2)")
        .field(|m| &mut m.gains.astc.beta_factor);
    v.integer("astc_mu_law").parameter().codes(MU_LAWS).start(Code::of(MU_LAWS, a.mu_law))
        .about("ASTC boundary-layer law")
        .access(|m, _| Ok(Code::of(MU_LAWS, m.gains.astc.mu_law)), |m, _, c| { m.gains.astc.mu_law = Code::at(MU_LAWS, c); Ok(()) });
    v.real("astc_mu").array(6).parameter().unit_each(rate_unit).starts(&a.mu)
        .about_each(|j| format!("ASTC μ for the constant law, component {}", j + 1))
        .fields(|m| &mut m.gains.astc.mu[..]);
    v.real("astc_mu_factor").parameter().start(a.mu_factor)
        .about("ASTC k_μ for the proportional law (eq. 26: 4 wrench-sized, 4 times the nominal inertia in acceleration units)")
        .field(|m| &mut m.gains.astc.mu_factor);
    v.integer("astc_alpha_law").parameter().codes(ALPHA_LAWS).start(Code::of(ALPHA_LAWS, a.alpha_law))
        .about("ASTC lower branch of the gain adaptation")
        .access(|m, _| Ok(Code::of(ALPHA_LAWS, m.gains.astc.alpha_law)), |m, _, c| { m.gains.astc.alpha_law = Code::at(ALPHA_LAWS, c); Ok(()) });
    v.real("astc_eta").parameter().start(a.eta)
        .about("ASTC η for the literal law (in the units of gain_units)")
        .field(|m| &mut m.gains.astc.eta);
    v.real("atsmc_k1").array(6).parameter().starts(&b.k1)
        .about_each(|j| format!("ATSMC K1 (Table III; in the units of gain_units), component {}", j + 1))
        .fields(|m| &mut m.gains.atsmc.k1[..]);
    v.real("atsmc_k2").array(6).parameter().starts(&b.k2)
        .about_each(|j| format!("ATSMC K2 (Table III; in the units of gain_units), component {}", j + 1))
        .fields(|m| &mut m.gains.atsmc.k2[..]);
    v.real("atsmc_beta").parameter().start(b.beta)
        .about("ATSMC β (Table III)")
        .field(|m| &mut m.gains.atsmc.beta);
    v.real("atsmc_gamma").parameter().start(b.gamma)
        .about("ATSMC γ (Table III)")
        .field(|m| &mut m.gains.atsmc.gamma);
    v.real("atsmc_rho").parameter().start(b.rho)
        .about("ATSMC ρ (Table III)")
        .field(|m| &mut m.gains.atsmc.rho);
    v.real("atsmc_adaptation").array(N_PARAMS).parameter().starts(&b.adaptation)
        .about_each(|j| format!("ATSMC Λ, adaptation rate of (m, m c_E, I_O) (in the units of gain_units), component {}", j + 1))
        .fields(|m| &mut m.gains.atsmc.adaptation[..]);
}

/// The variables declared after the paper FMU's (so that their value references stay):
/// the sample shown, the saturation, the cable sensors and the gains' units.
#[rustfmt::skip] // a table: one variable per statement
fn declare_appended(v: &mut Vars<CdprController>, st: &Starts) {
    let a = &st.gains.astc;
    let m = st.nominal.cables();
    let r = &st.reference;
    // the sample the outputs show
    v.real("sample_time").output().discrete().unit("s").depends(|_| vec![])
        .about("time t0 + k Te of the sample whose command the outputs show (the grid point at or before the communication point)")
        .get(|m, _| Ok(m.controller()?.sample_time()));
    v.integer("sample_count").output().discrete().depends(|_| vec![])
        .about("number of samples computed so far, the one the outputs show included (k + 1)")
        .get(|m, _| i32::try_from(m.controller()?.sample_count())
            .map_err(|_| ModelError::error("sample_count exceeds the Integer range")));
    // declared after the paper FMU's first variables, so that their value references stay
    v.integer("astc_v_init").parameter().codes(V_INITS).start(Code::of(V_INITS, a.v_init))
        .about("ASTC: initial value of the integral term v (bumpless start on a suspended robot)")
        .access(|m, _| Ok(Code::of(V_INITS, m.gains.astc.v_init)), |m, _, c| { m.gains.astc.v_init = Code::at(V_INITS, c); Ok(()) });
    v.integer("astc_wrench_saturation").parameter().codes(WRENCH_SATURATIONS)
        .start(Code::of(WRENCH_SATURATIONS, a.wrench_saturation))
        .about("ASTC: what the controller does with a demanded wrench no tensions within the limits give")
        .access(|m, _| Ok(Code::of(WRENCH_SATURATIONS, m.gains.astc.wrench_saturation)),
                |m, _, c| { m.gains.astc.wrench_saturation = Code::at(WRENCH_SATURATIONS, c); Ok(()) });
    v.real("wrench_demand").array(6).output().discrete().unit_each(wrench_unit)
        .about_each(|j| format!("the wrench the law demanded before the saturation, {} (= wrench unless saturated)", WRENCH[j]))
        .get(|m, j| Ok(m.command()?.wrench_demand[j]));
    v.real("saturation").output().discrete()
        .about("saturation factor λ in [0, 1]: wrench = W t_(k-1) + λ (wrench_demand - W t_(k-1)); 1 = not scaled back (a feasible demand, or the ATSMC, or astc_wrench_saturation = none: see tension_status)")
        .get(|m, _| Ok(m.command()?.saturation));
    v.integer("saturated_samples").output().discrete().depends(|_| vec![])
        .about("number of samples before the one the outputs show whose demanded wrench was infeasible and scaled back (the guard's count of committed samples, docs/divergence.md; the sample shown counts once the controller steps past it)")
        .get(|m, _| i32::try_from(m.controller()?.controller().guard().saturated_samples)
            .map_err(|_| ModelError::error("saturated_samples exceeds the Integer range")));
    // measurement from the cable sensors (declared last, so that the value references above stay)
    v.integer("measurement").parameter().codes(MEASUREMENTS).start(Code::of(MEASUREMENTS, st.sensing))
        .about("what the controller measures: 1 = the pose (pose_meas, pose_dot_meas), 2 = the cable lengths and speeds (cable_length_meas, cable_speed_meas, forward kinematics)")
        .access(|m, _| Ok(Code::of(MEASUREMENTS, m.sensing)), |m, _, c| { m.sensing = Code::at(MEASUREMENTS, c); Ok(()) });
    v.real("cable_length_meas").array(m).input().discrete().unit("m").starts(&st.cable_length)
        .about_each(|i| format!("measured length of cable {} (used when measurement = 2)", i + 1))
        .fields(|m| &mut m.cable_length[..]);
    v.real("cable_speed_meas").array(m).input().discrete().unit("m/s").starts(&st.cable_speed)
        .about_each(|i| format!("measured speed of cable {} (used when measurement = 2)", i + 1))
        .fields(|m| &mut m.cable_speed[..]);
    v.real("fk_home").array(6).parameter().unit_each(pose_unit).starts(r.pose.as_slice())
        .about_each(|j| format!("measurement = 2: the pose the first forward kinematics starts from (the home; default: the reference at t = 0), {}", AXES[j]))
        .fields(|m| &mut m.fk_home[..]);
    v.real("fk_residual").output().discrete().unit("m")
        .about("measurement = 2: RMS cable-length residual of the forward kinematics of the sample shown (0 with measurement = 1)")
        .get(|m, _| Ok(m.sensed()?.map_or(0.0, |c| c.residual)));
    v.real("fk_condition").output().discrete()
        .about("measurement = 2: condition number of the cable-length Jacobian at the pose of the sample shown (0 with measurement = 1)")
        .get(|m, _| Ok(m.sensed()?.map_or(0.0, |c| c.condition)));
    // appended: the value references above stay
    v.integer("gain_units").parameter().codes(GAIN_UNITS).start(Code::of(GAIN_UNITS, st.gains.units))
        .about("units of the sized gains of both laws: acceleration (per unit of the nominal inertia, the same numbers for any robot) or wrench (N, N.m, the paper's)")
        .access(|m, _| Ok(Code::of(GAIN_UNITS, m.gains.units)), |m, _, c| { m.gains.units = Code::at(GAIN_UNITS, c); Ok(()) });
    // the drives (appended: the value references above stay)
    v.integer("actuation").parameter().codes(ACTUATIONS).start(Code::of(ACTUATIONS, st.actuation))
        .about("what the plant takes: 1 = the cable tensions, 2 = the motor torques of its drives")
        .access(|m, _| Ok(Code::of(ACTUATIONS, m.actuation)), |m, _, c| { m.actuation = Code::at(ACTUATIONS, c); Ok(()) });
    v.real("winch_speed").array(m).input().discrete().unit("rad/s").starts(&st.winch_speed)
        .about_each(|i| format!("measured drum speed of drive {} (used when actuation = 2: the friction compensation)", i + 1))
        .fields(|m| &mut m.winch_speed[..]);
    v.real("motor_torque").array(m).output().discrete().unit("N.m")
        .about_each(|i| format!("motor torque command of drive {} (actuation = 2; 0 with actuation = 1): (r (t − D ṡ) + J θ̈ + b θ̇ + τ_c tanh(θ̇/ω_c)) / i clamped to ±torque_max on the nominal [drive], t = tension, θ̇ = winch_speed, θ̈ = −l̈/r with l̈ the cable acceleration of the reference (pose_ref, pose_dot_ref, pose_ddot_ref), D = the drive's torque_damping, ṡ = l̇ + r θ̇ with l̇ the measured cable speed", i + 1))
        .get(|m, i| Ok(m.torque()?[i]));
}

/// The controller FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CdprController {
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
    /// What the controller measures.
    #[serde(default)]
    sensing: Sensing,
    /// The inputs `cable_length_meas`, `cable_speed_meas` (m each).
    #[serde(default)]
    cable_length: Vec<f64>,
    #[serde(default)]
    cable_speed: Vec<f64>,
    /// Where the first forward kinematics starts.
    #[serde(default)]
    fk_home: [f64; 6],
    /// What the plant takes.
    #[serde(default)]
    actuation: Actuation,
    /// The nominal robot's drives (nominal.toml's `[drive]`, fixed by the configuration).
    #[serde(default)]
    drive: Option<Drive>,
    /// The inputs `winch_speed` (m).
    #[serde(default)]
    winch_speed: Vec<f64>,
    /// The motor torques of the last sample taken (what `motor_torque` shows between grid
    /// points; actuation = 2), and the outputs' buffer.
    #[serde(default)]
    held_torque: Vec<f64>,
    #[serde(default)]
    torque_out: Vec<f64>,
    /// The forward kinematics (measurement = 2), built with the controller.
    #[serde(default)]
    fk: Option<FkState>,
    /// The controller's outputs are those of the current inputs, parameters and time
    /// (computed since the last set, step or rollback): a get reads them as they are.
    #[serde(skip)]
    fresh: bool,
    /// `torque_out` holds the on-grid motor torques of the command `fresh` stands for.
    #[serde(skip)]
    torque_fresh: bool,
    /// Buffers of the torque mapping (reused: no allocation once sized).
    #[serde(skip)]
    scratch: TorqueScratch,
    /// In the layer's step backup ([`Model::save_step`]): it holds the controller's
    /// advance state only (the step only advanced past a sample already computed).
    #[serde(skip)]
    advance_backup: bool,
}

/// The buffers of [`CdprController::map_torques`], one value per cable.
#[derive(Debug, Clone, Default)]
struct TorqueScratch {
    tension: Vec<f64>,
    accel: Vec<f64>,
    speed: Vec<f64>,
    length: Vec<f64>,
}

/// The forward kinematics of the controller FMU: the solver with its warm start, and the
/// measurement of the current inputs (computed once per inputs and warm start).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FkState {
    robot: Robot,
    sensing: CableSensing,
    /// The inputs (bits) the cached result is of.
    key: Vec<u64>,
    result: Option<(Measurement, FkCertificate)>,
}

/// The longest communication step (s) at which the paper loop still tracks (RMS |e_pos|
/// < 1 mm over the 10 s scenario) in a Jacobi master such as libcosim; an exact master
/// (docs/fmu.md order) tracks up to [`LONGEST_EXACT_STEP`]. Measured by
/// tests/fmpy/test_masters.py::test_largest_tracking_step, stated in docs/fmu.md.
pub const LONGEST_TRACKING_STEP: f64 = 2e-3;

/// The longest communication step (s) at which the paper loop tracks in an exact master.
pub const LONGEST_EXACT_STEP: f64 = 3e-3;

const _: () = assert!(N_PARAMS == 10);

/// `g` with α(0) explicit (α_min when the gains leave it to α_min: Table II's for the paper),
/// so that setting `astc_alpha_min` does not change `astc_alpha_init`: parameters are
/// independent.
fn explicit_gains(mut g: Gains) -> Gains {
    g.astc.alpha_init.get_or_insert(g.astc.alpha_min);
    g
}

impl CdprController {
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
                SampledError::Control(cdpr_core::control::ControlError::Config { problems }) => {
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

    /// The measurement the controller uses now: `pose_meas`/`pose_dot_meas`, or (measurement
    /// = 2) the forward kinematics of `cable_length_meas`/`cable_speed_meas` from the warm
    /// start, an error with the residual when it gives no pose.
    fn measured(&mut self) -> ModelResult<Measurement> {
        if self.sensing == Sensing::Pose {
            return Ok(self.meas);
        }
        if self.fk.is_none() {
            let robot = build_robot(&self.robot)?;
            let sensing = CableSensing::new(&robot, &Vector6::from(self.fk_home));
            self.fk = Some(FkState {
                robot,
                sensing,
                key: Vec::new(),
                result: None,
            });
        }
        let fk = self.fk.as_mut().expect("just built");
        let same = fk.result.is_some()
            && fk.key.len() == self.cable_length.len() + self.cable_speed.len()
            && fk
                .key
                .iter()
                .zip(self.cable_length.iter().chain(&self.cable_speed))
                .all(|(k, x)| *k == x.to_bits());
        if !same {
            fk.result = None;
            let s = fk
                .sensing
                .measure(&fk.robot, &self.cable_length, &self.cable_speed)
                .map_err(|e| {
                    ModelError::error(format!(
                        "no pose from cable_length_meas (measurement = 2): {e}; the controller keeps its state"
                    ))
                })?;
            fk.key.clear();
            fk.key.extend(
                self.cable_length
                    .iter()
                    .chain(&self.cable_speed)
                    .map(|x| x.to_bits()),
            );
            fk.result = Some((s.measurement, s.certificate));
        }
        Ok(fk.result.expect("computed").0)
    }

    /// The forward-kinematics certificate of the sample shown (None with measurement = 1).
    fn sensed(&mut self) -> ModelResult<Option<FkCertificate>> {
        if self.sensing == Sensing::Pose {
            return Ok(None);
        }
        if self.controller()?.on_grid() {
            self.measured()?;
        }
        Ok(self.fk.as_ref().and_then(|f| f.result).map(|r| r.1))
    }

    /// The outputs at the current communication point: on the grid the command for the
    /// current inputs (computed once), between grid points the last command.
    fn command(&mut self) -> ModelResult<&cdpr_core::control::Command> {
        if !(self.fresh && self.controller.is_some()) {
            self.controller()?;
            let on_grid = self.controller.as_ref().expect("built").on_grid();
            let meas = if on_grid { self.measured()? } else { self.meas };
            let reference = self.reference;
            self.controller()?
                .outputs(&meas, &reference)
                .map_err(|e| ModelError::error(e.to_string()))?;
            self.fresh = true;
            self.torque_fresh = false;
        }
        Ok(self.controller.as_ref().expect("built").last())
    }
}

impl CdprController {
    /// The nominal drive data, for actuation = 2.
    fn nominal_drive(&self) -> ModelResult<Drive> {
        self.drive.ok_or_else(|| {
            ModelError::error(format!(
                "actuation = 2 (motor torques) needs drive data: the nominal robot '{}' has no [drive] (pack the FMU for a scenario whose nominal robot has one, or use actuation = 1)",
                self.robot.name
            ))
        })
    }

    /// The motor torques [N m] of the nominal drives for the tensions `tension` [N] at the
    /// current `winch_speed`, reference and measurement, into `out`
    /// ([`motor_torque_damped`]: the cable speeds of the stretch damping are those of the
    /// measured pose and rates on the nominal geometry, or the measured cable speeds with
    /// measurement = 2).
    fn map_torques(&mut self, out: &mut [f64]) -> ModelResult<()> {
        let mut b = std::mem::take(&mut self.scratch);
        let r = self.map_torques_with(&mut b, out);
        self.scratch = b;
        r
    }

    /// [`Self::map_torques`] of the tensions `b.tension`, in the buffers `b`.
    fn map_torques_with(&self, b: &mut TorqueScratch, out: &mut [f64]) -> ModelResult<()> {
        let drive = self.nominal_drive()?;
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| ModelError::error("no controller"))?;
        let (robot, r, m) = (c.controller().robot(), &self.reference, b.tension.len());
        for v in [&mut b.accel, &mut b.speed, &mut b.length] {
            v.clear();
            v.resize(m, 0.0);
        }
        cable_accelerations(robot, &r.pose, &r.pose_dot, &r.accel, &mut b.accel).map_err(|e| {
            ModelError::error(format!(
                "motor_torque: the reference's cable accelerations: {e}"
            ))
        })?;
        if drive.torque_damping > 0.0 {
            if self.sensing == Sensing::Pose {
                let (p, v) = (&self.meas.pose, &self.meas.pose_dot);
                cable_lengths(robot, p, v, &mut b.length, &mut b.speed).map_err(|e| {
                    ModelError::error(format!("motor_torque: the measured cable speeds: {e}"))
                })?;
            } else {
                b.speed.copy_from_slice(&self.cable_speed);
            }
        }
        motor_torque_damped(
            &drive,
            &b.tension,
            &self.winch_speed,
            &b.accel,
            &b.speed,
            out,
        );
        Ok(())
    }

    /// The outputs `motor_torque`: 0 with actuation = 1; on the grid the mapping of the
    /// current command and inputs, between grid points the last sample's (held).
    fn torque(&mut self) -> ModelResult<&[f64]> {
        let m = self.winch_speed.len();
        self.torque_out.resize(m, 0.0);
        if self.actuation == Actuation::Tensions {
            self.torque_out.fill(0.0);
            return Ok(&self.torque_out);
        }
        self.nominal_drive()?;
        self.controller()?;
        if self.controller.as_ref().expect("built").on_grid() {
            self.command()?;
            if self.torque_fresh {
                return Ok(&self.torque_out);
            }
            let tension = &self.controller.as_ref().expect("built").last().tension;
            self.scratch.tension.clone_from(tension);
            let mut out = std::mem::take(&mut self.torque_out);
            let r = self.map_torques(&mut out);
            self.torque_out = out;
            r?;
            self.torque_fresh = true;
        } else {
            self.held_torque.resize(m, 0.0);
            self.torque_out.copy_from_slice(&self.held_torque);
        }
        Ok(&self.torque_out)
    }

    /// Log once per instance that a communication step above the longest at which the loop
    /// tracks in a Jacobi master is too long: [`LONGEST_TRACKING_STEP`] for tensions,
    /// [`LONGEST_DRIVE_TRACKING_STEP`] for motor torques (a plant with drives).
    fn warn_long_step(&mut self, h: f64, log: &mut dyn Log) {
        let (what, jacobi, exact) = match self.actuation {
            Actuation::Tensions => ("paper loop", LONGEST_TRACKING_STEP, LONGEST_EXACT_STEP),
            Actuation::MotorTorques => (
                "loop over the drives",
                LONGEST_DRIVE_TRACKING_STEP,
                LONGEST_DRIVE_EXACT_STEP,
            ),
        };
        if h > jacobi * (1.0 + 1e-9) && !self.long_step_warned {
            self.long_step_warned = true;
            log.log(
                true,
                "logStatusWarning",
                &format!(
                    "communication step {h} s is longer than {jacobi} s, the longest at which the {what} tracks (RMS position error < 1 mm) in a Jacobi master ({exact} s in the exact order of docs/fmu.md): the inputs are held over the whole step; expect large errors or divergence (logged once)"
                ),
            );
        }
    }
}

impl HasRobot for CdprController {
    fn robot(&mut self) -> &mut RobotParams {
        &mut self.robot
    }
}

impl Model for CdprController {
    fn declare() -> Vars<Self> {
        declare_for(None)
    }

    fn configuration(resource_dir: &Path) -> ModelResult<Option<String>> {
        cdpr_fmu_common::configuration(resource_dir)
    }

    fn declare_configured(configuration: &str) -> ModelResult<Vars<Self>> {
        Ok(declare_for(Some(&Setup::parse(configuration)?)))
    }

    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self> {
        let st = Starts::of(Setup::of(ctx)?.as_ref());
        Ok(Self {
            law: Law::AstcFf,
            sample_period: st.sample_period,
            robot: st.nominal.to_params(),
            gains: st.gains,
            meas: st.meas,
            reference: st.reference,
            start_time: 0.0,
            controller: None,
            long_step_warned: false,
            sensing: st.sensing,
            cable_length: st.cable_length,
            cable_speed: st.cable_speed,
            fk_home: st.reference.pose.into(),
            fk: None,
            fresh: false,
            torque_fresh: false,
            scratch: TorqueScratch::default(),
            actuation: st.actuation,
            drive: st.drive,
            held_torque: vec![0.0; st.winch_speed.len()],
            torque_out: vec![0.0; st.winch_speed.len()],
            winch_speed: st.winch_speed,
            advance_backup: false,
        })
    }

    fn changed(&mut self, causality: Causality) {
        // a parameter changes the controller; the inputs are read at the next sample
        self.fresh = false;
        if causality == Causality::Parameter {
            self.controller = None;
            self.fk = None;
        }
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.start_time = start_time;
        self.fresh = false;
        self.controller = None;
        self.fk = None;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        if self.actuation == Actuation::MotorTorques {
            self.nominal_drive()?;
        }
        self.controller().map(|_| ())
    }

    fn save_step(&self, backup: &mut Self, t: f64, h: f64) -> bool {
        // a step changes the sampled controller's step state, the warning flag and the
        // forward kinematics (measurement = 2); it builds the controller when there is
        // none, which changes more: then the whole model is kept
        let Some(c) = &self.controller else {
            backup.advance_backup = false;
            return false;
        };
        // a step over a sample whose command a get computed from the inputs set (pose
        // sensing: those inputs are the measurement) only advances the controller: its
        // advance state is all it changes of it
        let advance = self.sensing == Sensing::Pose
            && self.fk.is_none()
            && backup.controller.is_some()
            && c.step_only_advances(t, h, &self.meas, &self.reference);
        match &mut backup.controller {
            Some(b) if advance => b.copy_advance_state_from(c),
            Some(b) => b.copy_step_state_from(c),
            None => backup.controller = Some(c.clone()),
        }
        backup.advance_backup = advance;
        backup.long_step_warned = self.long_step_warned;
        // the forward kinematics' warm start and cached result (measurement = 2)
        backup.fk.clone_from(&self.fk);
        backup.held_torque.clone_from(&self.held_torque);
        true
    }

    fn restore_step(&mut self, backup: &Self) {
        self.fresh = false;
        if let (Some(c), Some(b)) = (&mut self.controller, &backup.controller) {
            if backup.advance_backup {
                c.copy_advance_state_from(b);
            } else {
                c.copy_step_state_from(b);
            }
        }
        self.long_step_warned = backup.long_step_warned;
        self.fk.clone_from(&backup.fk);
        self.held_torque.clone_from(&backup.held_torque);
    }

    fn step_non_finite(&self) -> Option<fmi2_export::guard::NonFinite> {
        // the common case, all finite, by a plain pass over the numbers; the serde walk
        // below (the same numbers) only to name the one found, or with forward kinematics
        let finite = |s: &[f64]| s.iter().fold(true, |ok, x| ok & x.is_finite());
        if self.fk.is_none()
            && finite(&self.held_torque)
            && self
                .controller
                .as_ref()
                .is_none_or(|c| c.step_state().is_finite())
        {
            return None;
        }
        #[derive(Serialize)]
        struct Changed<'a> {
            controller: Option<cdpr_core::control::sampled::StepState<'a>>,
            fk: &'a Option<FkState>,
            held_torque: &'a [f64],
        }
        fmi2_export::guard::first_non_finite(&Changed {
            controller: self.controller.as_ref().map(SampledController::step_state),
            fk: &self.fk,
            held_torque: &self.held_torque,
        })
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> ModelResult<()> {
        self.fresh = false;
        self.warn_long_step(h, log);
        self.controller()?;
        let meas = self.measured()?;
        let reference = self.reference;
        let c = self.controller()?;
        let tripped = c.controller().guard().tripped();
        let taken = |c: &SampledController| c.sample_count() - u64::from(c.on_grid());
        let before = taken(c);
        c.step(t, h, &meas, &reference).map_err(|e| match e {
            SampledError::Refused(m) => ModelError::rejected(m),
            e => ModelError::error(e.to_string()),
        })?;
        // the motor torques of the last sample taken, from the inputs held over the step
        let stepped = taken(c) > before;
        if self.actuation == Actuation::MotorTorques && stepped {
            let tension = &self.controller.as_ref().expect("built").last().tension;
            self.scratch.tension.clone_from(tension);
            let mut held = std::mem::take(&mut self.held_torque);
            held.resize(self.scratch.tension.len(), 0.0);
            let r = self.map_torques(&mut held);
            self.held_torque = held;
            r?;
        }
        let c = self.controller.as_mut().expect("built");
        // the guard speaks once per episode: when a limit is first reached
        if let (false, Some(w)) = (tripped, c.controller().guard().warning()) {
            let p = &meas.pose;
            let outside = if c
                .controller()
                .robot()
                .in_frame(&cdpr_core::nalgebra::Vector3::new(p[0], p[1], p[2]))
            {
                String::new()
            } else {
                format!(
                    "; the measured position ({}, {}, {}) m is outside the robot's frame (its world anchors' box grown by its largest side): the tensions are the closed form clamped to the limits, no search (docs/fmu.md, sample_period)",
                    p[0], p[1], p[2]
                )
            };
            let (robot, m) = (&self.robot.name, self.robot.world_anchors.len());
            log.log(
                true,
                "logStatusWarning",
                &format!("{w}{outside}; or the plant is not the robot of this controller's model ('{robot}', {m} cables): check that the plant FMU was packed for the same robot (docs/fmu.md)"),
            );
        }
        // the next forward kinematics starts from this step's pose
        if let Some(fk) = &mut self.fk {
            fk.sensing.commit(&meas.pose);
            fk.result = None;
        }
        Ok(())
    }
    fn fits(&self, current: &Self) -> ModelResult<()> {
        let sizes = |m: &Self| {
            (
                m.robot.world_anchors.len(),
                m.robot.platform_anchors.len(),
                m.cable_length.len(),
                m.cable_speed.len(),
                m.winch_speed.len(),
                m.held_torque.len(),
            )
        };
        if sizes(self) != sizes(current) {
            return Err(ModelError::error(format!(
                "(world anchors, platform anchors, cable lengths, cable speeds, winch speeds, held torques) = {:?}, this FMU has {:?}",
                sizes(self),
                sizes(current)
            )));
        }
        // the robot's name is no variable: a master cannot change it, a state of this
        // FMU has the name this FMU was declared with
        if self.robot.name != current.robot.name {
            return Err(ModelError::error(format!(
                "its nominal robot is '{}', this FMU's is '{}'",
                self.robot.name, current.robot.name
            )));
        }
        if self.drive != current.drive {
            return Err(ModelError::error(
                "its nominal drive data ([drive]) is not this FMU's",
            ));
        }
        // the controller inside is the one the parameters build (invalid parameters are
        // refused by validate_restored)
        if let (Some(c), Ok(robot)) = (&self.controller, build_robot(&self.robot)) {
            let k = c.controller();
            let mismatch = if k.robot().to_params() != robot.to_params() {
                Some(format!(
                    "a nominal robot of {} cables, not the one of its parameters",
                    k.robot().cables()
                ))
            } else if k.law() != self.law || k.gains() != &self.gains {
                Some("a law or gains that are not its parameters'".to_string())
            } else if c.sample_period() != self.sample_period || c.start_time() != self.start_time {
                Some(format!(
                    "a sample grid t0 = {} s, Te = {} s that is not its start time and sample_period ({} s, {} s)",
                    c.start_time(),
                    c.sample_period(),
                    self.start_time,
                    self.sample_period
                ))
            } else {
                None
            };
            if let Some(m) = mismatch {
                return Err(ModelError::error(format!(
                    "its controller has {m} (a spliced state?)"
                )));
            }
        }
        Ok(())
    }

    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        let mut fresh = self.clone();
        fresh.controller = None;
        fresh.controller()?;
        for (what, v) in [
            ("pose_meas", &self.meas.pose),
            ("pose_dot_meas", &self.meas.pose_dot),
            ("pose_ref", &self.reference.pose),
            ("pose_dot_ref", &self.reference.pose_dot),
            ("pose_ddot_ref", &self.reference.accel),
        ] {
            if let Some((j, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(ModelError::error(format!("{what}[{}] is {x}", j + 1)));
            }
        }
        let m = self.robot.world_anchors.len();
        if self.actuation == Actuation::MotorTorques {
            self.nominal_drive()?;
        }
        for (what, v) in [
            ("cable_length_meas", &self.cable_length),
            ("cable_speed_meas", &self.cable_speed),
            ("winch_speed", &self.winch_speed),
            ("held motor torques", &self.held_torque),
        ] {
            if v.len() != m {
                return Err(ModelError::error(format!(
                    "{what} has {} values for {m} cables",
                    v.len()
                )));
            }
            if let Some((j, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(ModelError::error(format!("{what}[{}] is {x}", j + 1)));
            }
        }
        if let Some(x) = self.fk_home.iter().find(|x| !x.is_finite()) {
            return Err(ModelError::error(format!("fk_home has {x}")));
        }
        match &self.controller {
            Some(c) => c
                .validate()
                .map_err(|e| ModelError::error(format!("controller: {e}"))),
            None => Ok(()),
        }
    }
}

/// FMI 3.0: the cable families are arrays sized by `cables`; Co-Simulation with event
/// mode, the samples t0 + k·`sample_period` its time events.
impl fmi3_export::Export3 for CdprController {
    const CABLE_ARRAYS: &'static [&'static str] = &[
        "tension",
        "world_anchor",
        "platform_anchor",
        "cable_length_meas",
        "cable_speed_meas",
        "winch_speed",
        "motor_torque",
    ];
    const HAS_EVENT_MODE: bool = true;
    fn cables(info: &fmi2_export::ModelInfo) -> usize {
        cdpr_fmu_common::declared_tensions(info).unwrap_or(0)
    }
    /// The first grid point t0 + k·Te after `time` (beyond the grid tolerance of the
    /// sampled controller), exactly as the controller computes its grid times.
    fn next_event_time(&self, time: f64) -> Option<f64> {
        let (t0, te) = (self.start_time, self.sample_period);
        if !(te >= MIN_SAMPLE_PERIOD && te.is_finite() && t0.is_finite() && time.is_finite()) {
            return None;
        }
        let limit = time + cdpr_core::control::sampled::grid_tolerance(time, te);
        let mut k = ((time - t0) / te).floor().max(0.0) as u64;
        while t0 + k as f64 * te <= limit {
            k += 1;
        }
        Some(t0 + k as f64 * te)
    }
}

fmi2_export::export_fmu!(CdprController);
fmi3_export::export_fmu3!(CdprController);
