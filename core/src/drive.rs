//! The drive train of a real cable robot: per cable a motor, a gear and a drum (the
//! winch), and an elastic cable that can go slack (docs/model.md §6).
//!
//! Conventions (all per cable i, SI units):
//!
//! ```text
//! θ       drum angle [rad], positive WINDS the cable in (θ = 0 at the home length)
//! l0      free (unstretched) length unwound from the drum: l0 = l0_home − r θ   [m]
//! l, l̇    geometric length |a_i − p − R b_i| and its rate (the kinematics)     [m, m/s]
//! s = l − l0,  ṡ = l̇ + r θ̇                       stretch and its rate          [m, m/s]
//! k = EA / l0,  c = c' / l0                        stiffness, damping            [N/m, N s/m]
//! T = k s + c ṡ  clipped to >= 0 when s > 0;  T = 0 when s <= 0 (slack)         [N]
//! τ_m = clamp(τ_cmd, −τ_max, τ_max)               motor torque                  [N m]
//! J θ̈ = i τ_m − r T − b θ̇ − τ_c tanh(θ̇ / ω_c)     drum axis                     [N m]
//! ```
//!
//! J = i² J_motor + J_drum is the inertia at the drum axis (the rotor seen through the gear
//! of ratio i = motor speed / drum speed, as in the ISW winch models), the friction acts at
//! the drum axis, the gear is lossless. A motor torque τ_m > 0 pulls the cable in: holding a
//! tension T takes τ_m = r T / i.
//!
//! [`DrivePlant`] is the plant with these drives: the state is the pose, its rates and
//! (θ, θ̇) per cable, the input is the motor torques ([`DrivePlant::step`]), or the motor
//! torques as a feedforward plus a tension set point for the drive's own tension loop
//! ([`DrivePlant::step_tension`]). [`motor_torque`] maps a tension command to motor torques
//! on the nominal drive data (the controller side).

use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::dynamics::{terms, Inertial};
use crate::kinematics::{rotation, twist_from_pose_dot};
use crate::plant::{
    substeps, Noise, Plant, PlantError, PlantStepState, StepConstants, MAX_SUBSTEPS,
};
use crate::robot::{Problem, Robot};

/// The drive train and cable data of a robot, the same for every cable (the `[drive]`
/// section of a robot file).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Drive {
    /// Rotor inertia of the motor J_motor [kg m^2] (motor side of the gear).
    pub motor_inertia: f64,
    /// Inertia of the drum (and everything on the drum shaft) J_drum [kg m^2].
    pub drum_inertia: f64,
    /// Gear ratio i = motor speed / drum speed [-] (>= 1 for a reduction).
    pub gear_ratio: f64,
    /// Drum radius r [m] (to the cable's axis).
    pub drum_radius: f64,
    /// Viscous friction b at the drum axis [N m s/rad].
    pub viscous: f64,
    /// Coulomb friction τ_c at the drum axis [N m].
    pub coulomb: f64,
    /// Regularisation speed ω_c of the Coulomb friction τ_c tanh(θ̇/ω_c) [rad/s].
    pub coulomb_speed: f64,
    /// Motor torque limit τ_max [N m] (motor side): the input saturates at ±τ_max.
    pub torque_max: f64,
    /// Axial stiffness EA of the cable [N]: k = EA / l0.
    pub ea: f64,
    /// Specific damping c' of the cable [N s]: c = c' / l0 (Kelvin-Voigt).
    pub damping: f64,
    /// Proportional gain K_p [-] of the drive's own tension loop ([`DrivePlant::step_tension`];
    /// K_p = K_d = 0: open loop in the tension). Optional in a file (default 0).
    #[serde(default)]
    pub tension_kp: f64,
    /// Derivative gain K_d [s] of the drive's own tension loop, on the tension's elastic
    /// rate k ṡ (default 0).
    #[serde(default)]
    pub tension_kd: f64,
    /// Active damping D [N s/m] of the cable stretch in the torque mapping (the controller's
    /// side, read from the NOMINAL drive: [`motor_torque_damped`]): the commanded tension less
    /// D times the stretch rate estimated from the measured cable and winch speeds. Optional
    /// in a file (default 0: [`motor_torque`] as it is).
    #[serde(default)]
    pub torque_damping: f64,
}

/// The shortest free length a drive accepts [m]: a cable wound in to nothing is outside the
/// model (k = EA / l0 grows without bound).
pub const MIN_FREE_LENGTH: f64 = 1e-3;

impl Drive {
    /// The inertia at the drum axis J = i² J_motor + J_drum [kg m^2].
    pub fn inertia(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.motor_inertia + self.drum_inertia
    }

    /// Cable stiffness k = EA / l0 [N/m] at free length `l0` [m].
    pub fn stiffness(&self, l0: f64) -> f64 {
        self.ea / l0
    }

    /// Cable damping c = c' / l0 [N s/m] at free length `l0` [m].
    pub fn cable_damping(&self, l0: f64) -> f64 {
        self.damping / l0
    }

    /// The cable tension [N] of geometric length `l` and rate `l_dot` over a free length
    /// `l0` paid out at `l0_dot` [m, m/s]: k s + c ṡ with s = l − l0, ṡ = l̇ − l̇0, when the
    /// cable is taut (s > 0), clipped at 0 (the damping cannot push); 0 when slack (s <= 0).
    /// Never negative.
    pub fn tension(&self, l: f64, l_dot: f64, l0: f64, l0_dot: f64) -> f64 {
        let s = l - l0;
        if s > 0.0 {
            (self.stiffness(l0) * s + self.cable_damping(l0) * (l_dot - l0_dot)).max(0.0)
        } else {
            0.0
        }
    }

    /// The friction torque at the drum axis b θ̇ + τ_c tanh(θ̇ / ω_c) [N m] at drum speed
    /// `theta_dot` [rad/s].
    pub fn friction(&self, theta_dot: f64) -> f64 {
        self.viscous * theta_dot + self.coulomb * (theta_dot / self.coulomb_speed).tanh()
    }

    /// The motor torque the drive applies for a commanded `torque` [N m]: clamped to ±τ_max.
    pub fn saturate(&self, torque: f64) -> f64 {
        torque.clamp(-self.torque_max, self.torque_max)
    }

    /// The drum acceleration θ̈ [rad/s^2] = (i τ_m − r T − friction(θ̇)) / J under the
    /// commanded motor torque `torque` (saturated here) [N m], the cable tension `tension`
    /// [N] at drum speed `theta_dot` [rad/s].
    pub fn acceleration(&self, torque: f64, tension: f64, theta_dot: f64) -> f64 {
        (self.gear_ratio * self.saturate(torque)
            - self.drum_radius * tension
            - self.friction(theta_dot))
            / self.inertia()
    }

    /// The problems of these numbers, keyed `drive.<field>`: every number finite, the
    /// inertias, friction and damping >= 0, the gear ratio, drum radius, regularisation
    /// speed, torque limit, EA and the total inertia > 0.
    pub fn problems(&self) -> Vec<Problem> {
        let mut out = Vec::new();
        let nonneg = [
            ("motor_inertia", self.motor_inertia, "kg m^2"),
            ("drum_inertia", self.drum_inertia, "kg m^2"),
            ("viscous", self.viscous, "N m s/rad"),
            ("coulomb", self.coulomb, "N m"),
            ("damping", self.damping, "N s"),
            ("tension_kp", self.tension_kp, "(-)"),
            ("tension_kd", self.tension_kd, "s"),
            ("torque_damping", self.torque_damping, "N s/m"),
        ];
        for (key, v, unit) in nonneg {
            if !(v.is_finite() && v >= 0.0) {
                out.push(Problem {
                    key: format!("drive.{key}"),
                    message: format!("must be finite and >= 0 {unit}, got {v}"),
                });
            }
        }
        let positive = [
            ("gear_ratio", self.gear_ratio, "(-)"),
            ("drum_radius", self.drum_radius, "m"),
            ("coulomb_speed", self.coulomb_speed, "rad/s"),
            ("torque_max", self.torque_max, "N m"),
            ("ea", self.ea, "N"),
        ];
        for (key, v, unit) in positive {
            if !(v.is_finite() && v > 0.0) {
                out.push(Problem {
                    key: format!("drive.{key}"),
                    message: format!("must be finite and > 0 {unit}, got {v}"),
                });
            }
        }
        if out.is_empty() && self.inertia() <= 0.0 {
            out.push(Problem {
                key: "drive.drum_inertia".into(),
                message: "the inertia at the drum axis i² J_motor + J_drum must be > 0".into(),
            });
        }
        out
    }
}

/// Geometric cable lengths l_i [m] and rates l̇_i [m/s] at `pose`, `pose_dot` (regular-form
/// rates), into `l`, `l_dot`; errors on a degenerate cable as [`crate::kinematics`] does.
pub fn cable_lengths(
    robot: &Robot,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
    l: &mut [f64],
    l_dot: &mut [f64],
) -> Result<(), crate::kinematics::KinematicsError> {
    crate::kinematics::check_finite_pose(pose)?;
    let rot = rotation(pose[3], pose[4], pose[5]);
    let p = Vector3::new(pose[0], pose[1], pose[2]);
    let tw = twist_from_pose_dot(pose, pose_dot);
    let v = Vector3::new(tw[0], tw[1], tw[2]);
    let w = Vector3::new(tw[3], tw[4], tw[5]);
    for i in 0..robot.cables() {
        let rb = rot * robot.platform_anchors[i];
        let lv = robot.world_anchors[i] - p - rb;
        let rho = lv.norm();
        if rho.is_nan() || rho < crate::kinematics::MIN_CABLE_LENGTH {
            return Err(crate::kinematics::KinematicsError::DegenerateCable {
                cable: i + 1,
                length: rho,
            });
        }
        l[i] = rho;
        l_dot[i] = -(lv / rho).dot(&(v + w.cross(&rb)));
    }
    Ok(())
}

/// The cable accelerations l̈_i [m/s^2] a motion through `pose` with rates `pose_dot` and
/// accelerations `pose_ddot` (regular-form coordinates) gives, by a central difference of
/// the lengths along the parabola pose ± δ ż1 + δ²/2 z̈1 (δ = 1 ms; exact for the motion's
/// second-order Taylor expansion up to O(δ²)); into `out`.
pub fn cable_accelerations(
    robot: &Robot,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
    pose_ddot: &Vector6<f64>,
    out: &mut [f64],
) -> Result<(), crate::kinematics::KinematicsError> {
    const DELTA: f64 = 1e-3;
    let m = robot.cables();
    let (mut l0, mut lp, mut lm, mut d) = (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let z = Vector6::zeros();
    let half = pose_ddot * (0.5 * DELTA * DELTA);
    cable_lengths(robot, pose, &z, &mut l0, &mut d)?;
    cable_lengths(
        robot,
        &(pose + pose_dot * DELTA + half),
        &z,
        &mut lp,
        &mut d,
    )?;
    cable_lengths(
        robot,
        &(pose - pose_dot * DELTA + half),
        &z,
        &mut lm,
        &mut d,
    )?;
    for i in 0..m {
        out[i] = (lp[i] - 2.0 * l0[i] + lm[i]) / (DELTA * DELTA);
    }
    Ok(())
}

/// The motor torques [N m] that make the drives of the NOMINAL data `drive` pull the
/// tensions `tension` [N] (the controller's command), into `out`:
///
/// ```text
/// τ_i = clamp((r t_i + J θ̈_i + b θ̇_i + τ_c tanh(θ̇_i / ω_c)) / i, ±τ_max),   θ̈_i = −l̈_i / r
/// ```
///
/// with `theta_dot` the measured drum speeds [rad/s] and `cable_accel` the expected cable
/// accelerations l̈ [m/s^2] (e.g. [`cable_accelerations`] of the reference; zeros neglect
/// the winch inertia). The drum's acceleration is taken as the free length's, −l̈/r: the
/// cable's stretch rate (ṫ / k) is neglected.
pub fn motor_torque(
    drive: &Drive,
    tension: &[f64],
    theta_dot: &[f64],
    cable_accel: &[f64],
    out: &mut [f64],
) {
    let (r, j) = (drive.drum_radius, drive.inertia());
    for i in 0..out.len() {
        let theta_ddot = -cable_accel[i] / r;
        let drum = r * tension[i] + j * theta_ddot + drive.friction(theta_dot[i]);
        out[i] = drive.saturate(drum / drive.gear_ratio);
    }
}

/// [`motor_torque`] with the cable stretch actively damped: the tension asked of the winch
/// is t_i − D ṡ_i, with D = [`Drive::torque_damping`] of the nominal data `drive` and
/// ṡ_i = l̇_i + r θ̇_i the stretch rate estimated from the measured cable speeds `cable_speed`
/// l̇ [m/s] (e.g. [`cable_lengths`] of the measured pose and rates on the nominal geometry)
/// and drum speeds `theta_dot` [rad/s], into `out` [N m]:
///
/// ```text
/// τ_i = clamp((r (t_i − D (l̇_i + r θ̇_i)) + J θ̈_i + b θ̇_i + τ_c tanh(θ̇_i / ω_c)) / i, ±τ_max)
/// ```
///
/// The term is a damper between the drum and the platform's cable end, in parallel with the
/// cable (docs/model.md §6): it damps the drum-cable mode, which the feedforward alone leaves
/// at the cable's own few % of critical. With D = 0 it is [`motor_torque`], bit for bit.
pub fn motor_torque_damped(
    drive: &Drive,
    tension: &[f64],
    theta_dot: &[f64],
    cable_accel: &[f64],
    cable_speed: &[f64],
    out: &mut [f64],
) {
    if drive.torque_damping == 0.0 {
        motor_torque(drive, tension, theta_dot, cable_accel, out);
        return;
    }
    let (r, j, d) = (drive.drum_radius, drive.inertia(), drive.torque_damping);
    for i in 0..out.len() {
        let theta_ddot = -cable_accel[i] / r;
        let stretch_rate = cable_speed[i] + r * theta_dot[i];
        let drum =
            r * (tension[i] - d * stretch_rate) + j * theta_ddot + drive.friction(theta_dot[i]);
        out[i] = drive.saturate(drum / drive.gear_ratio);
    }
}

/// The plant with drives: the rigid platform of [`Plant`] hanging on elastic cables paid out
/// by winches. State: pose z1, rates z2, drum angle θ and speed θ̇ per cable; input: motor
/// torques held over a step; outputs: the platform's measurement (as [`Plant`]), the drum
/// angles and speeds and the measured cable tensions (exact, never negative).
///
/// It wraps a [`Plant`] (robot, inertial parameters, noise, pose measurement) whose state
/// it sets after each step; the ideal plant's own step is not used, so it stays as it is.
/// Serializable (an FMU state holds it). A step works in buffers the plant owns, sized at
/// construction: [`DrivePlant::step`] and [`DrivePlant::step_tension`] allocate nothing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrivePlant {
    plant: Plant,
    drive: Drive,
    home: Vec<f64>,
    theta: Vec<f64>,
    theta_dot: Vec<f64>,
    tension: Vec<f64>,
    events: usize,
    /// The buffers of a step (no state: not serialized, sized again on first use after a
    /// deserialization).
    #[serde(skip)]
    scratch: Scratch,
}

/// The numbers a step ([`DrivePlant::step`]) changes: what the FMI layer walks for
/// non-finite numbers after fmi2DoStep ([`DrivePlant::step_state`]).
#[derive(Debug, Serialize)]
pub struct DriveStepState<'a> {
    plant: PlantStepState<'a>,
    theta: &'a [f64],
    theta_dot: &'a [f64],
    tension: &'a [f64],
}

/// The most slack/taut crossings located inside one RK4 substep (beyond, a crossing is
/// integrated over as the substep lands).
pub const MAX_EVENTS_PER_SUBSTEP: usize = 16;

/// The flat state y = [pose(6), pose_dot(6), θ(m), θ̇(m)] of the integrator.
type State = Vec<f64>;

/// Per cable at one state: the geometric lengths l [m] and rates l̇ [m/s], the stretch
/// s [m], the tension T [N] and the tension's elastic rate k ṡ [N/s] (0 when slack).
#[derive(Debug, Clone, Default)]
struct Cables {
    l: Vec<f64>,
    l_dot: Vec<f64>,
    s: Vec<f64>,
    t: Vec<f64>,
    rate: Vec<f64>,
}

/// The buffers of one RK4 step: the four stages, the stage state and the cables of a stage.
#[derive(Debug, Clone, Default)]
struct Stages {
    k: [State; 4],
    y: State,
    cables: Cables,
}

/// The buffers of [`DrivePlant::step`]: the state, the end of a trial step and of a probe
/// of the bisection, the RK4 stages and the slack/taut patterns (taut = true).
#[derive(Debug, Clone, Default)]
struct Scratch {
    y: State,
    y1: State,
    probe: State,
    stages: Stages,
    before: Vec<bool>,
    after: Vec<bool>,
    now: Vec<bool>,
}

/// Buffers hold no state: any two are equal.
impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Scratch {
    /// Size every buffer for `m` cables (allocates only when a size differs).
    fn size(&mut self, m: usize) {
        let n = 12 + 2 * m;
        let Stages { k, y, cables } = &mut self.stages;
        for v in k
            .iter_mut()
            .chain([&mut self.y, &mut self.y1, &mut self.probe, y])
        {
            v.resize(n, 0.0);
        }
        let Cables {
            l,
            l_dot,
            s,
            t,
            rate,
        } = cables;
        for v in [l, l_dot, s, t, rate] {
            v.resize(m, 0.0);
        }
        for v in [&mut self.before, &mut self.after, &mut self.now] {
            v.resize(m, false);
        }
    }
}

/// The slack/taut pattern of the stretches `s` into `out` (taut: s > 0).
fn taut_into(s: &[f64], out: &mut [bool]) {
    for (o, x) in out.iter_mut().zip(s) {
        *o = *x > 0.0;
    }
}

impl DrivePlant {
    /// A plant of `robot` (which must have a `[drive]`) at state (`pose`, `pose_dot`) at `t0`,
    /// its cables stretched to carry `tension` [N] (e.g. the rigid tension distribution of the
    /// first sample): l0_home = EA l / (EA + T) (so that k (l − l0) = T), θ = 0, and the
    /// drums turning with the cables, θ̇ = −l̇ / r (no stretch rate).
    pub fn new(
        robot: &Robot,
        t0: f64,
        pose: Vector6<f64>,
        pose_dot: Vector6<f64>,
        noise: Noise,
        tension: &[f64],
    ) -> Result<Self, PlantError> {
        let drive = robot.drive.ok_or_else(|| {
            PlantError::Argument(format!("robot {} has no [drive] section", robot.name))
        })?;
        if let Some(p) = drive.problems().first() {
            return Err(PlantError::Argument(p.to_string()));
        }
        let m = robot.cables();
        if tension.len() != m || tension.iter().any(|t| !(t.is_finite() && *t >= 0.0)) {
            return Err(PlantError::Argument(format!(
                "{m} finite tensions >= 0 needed for the initial stretch, got {tension:?}"
            )));
        }
        let plant = Plant::new(robot, t0, pose, pose_dot, noise)?;
        let (mut l, mut ld) = (vec![0.0; m], vec![0.0; m]);
        cable_lengths(robot, &pose, &pose_dot, &mut l, &mut ld).map_err(PlantError::at(t0))?;
        let home: Vec<f64> = (0..m)
            .map(|i| drive.ea * l[i] / (drive.ea + tension[i]))
            .collect();
        let theta_dot: Vec<f64> = ld.iter().map(|v| -v / drive.drum_radius).collect();
        let mut p = Self {
            plant,
            drive,
            home,
            theta: vec![0.0; m],
            theta_dot,
            tension: vec![0.0; m],
            events: 0,
            scratch: Scratch::default(),
        };
        p.scratch.size(m);
        let y = p.state();
        let mut c = std::mem::take(&mut p.scratch.stages.cables);
        let r = p.stretch_and_tension(t0, &y, &mut c);
        p.tension.copy_from_slice(&c.t);
        p.scratch.stages.cables = c;
        r?;
        Ok(p)
    }

    /// The wrapped platform plant (pose, rates, measurement, cable kinematics, noise).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }
    /// The true drive data.
    pub fn drive(&self) -> &Drive {
        &self.drive
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.plant.time()
    }
    /// Drum angles θ [rad] (positive winds in).
    pub fn winch_angle(&self) -> &[f64] {
        &self.theta
    }
    /// Drum speeds θ̇ [rad/s].
    pub fn winch_speed(&self) -> &[f64] {
        &self.theta_dot
    }
    /// The measured cable tensions [N] at the current state (exact, never negative).
    pub fn tension(&self) -> &[f64] {
        &self.tension
    }
    /// The home free lengths l0_home [m] (at θ = 0).
    pub fn home_length(&self) -> &[f64] {
        &self.home
    }
    /// The free lengths l0 = l0_home − r θ [m].
    pub fn free_length(&self) -> Vec<f64> {
        self.free_lengths().collect()
    }
    /// The free lengths l0 = l0_home − r θ [m], cable by cable.
    fn free_lengths(&self) -> impl Iterator<Item = f64> + '_ {
        let r = self.drive.drum_radius;
        self.home
            .iter()
            .zip(&self.theta)
            .map(move |(h, t)| h - r * t)
    }
    /// Slack/taut crossings located inside substeps so far.
    pub fn events_located(&self) -> usize {
        self.events
    }

    /// The numbers a step changes (those of the wrapped plant, the drum angles and speeds
    /// and the tensions; the crossings' count is an integer).
    pub fn step_state(&self) -> DriveStepState<'_> {
        DriveStepState {
            plant: self.plant.step_state(),
            theta: &self.theta,
            theta_dot: &self.theta_dot,
            tension: &self.tension,
        }
    }

    /// Copy from `other` what a step changes, reusing the buffers: with `other` a plant of
    /// the same robot and drive (a copy of this one), `self` becomes equal to `other`
    /// without an allocation. The FMU's rollback copy (docs/fmu.md).
    pub fn copy_step_state_from(&mut self, other: &DrivePlant) {
        // every field named: a new one does not compile until it is sorted in here
        let DrivePlant {
            plant,
            drive: _, // set at construction
            home: _,  // set at construction
            theta,
            theta_dot,
            tension,
            events,
            scratch: _, // no state
        } = other;
        self.plant.copy_step_state_from(plant);
        self.theta.clone_from(theta);
        self.theta_dot.clone_from(theta_dot);
        self.tension.clone_from(tension);
        self.events = *events;
    }

    /// The event indicators k_i (l_i − l0_i) [N] at the current state, into `out`: positive
    /// taut, <= 0 slack; a sign change is a slack↔taut crossing (the Model Exchange event
    /// indicators).
    pub fn event_indicators(&self, out: &mut [f64]) {
        let l = &self.plant.cables().length;
        for (i, l0) in self.free_lengths().enumerate() {
            out[i] = self.drive.stiffness(l0) * (l[i] - l0);
        }
    }

    fn state(&self) -> State {
        let mut y = vec![0.0; 12 + 2 * self.theta.len()];
        self.state_into(&mut y);
        y
    }

    /// The flat state into `y` (12 + 2m long).
    fn state_into(&self, y: &mut [f64]) {
        let m = self.theta.len();
        y[0..6].copy_from_slice(self.plant.pose().as_slice());
        y[6..12].copy_from_slice(self.plant.pose_dot().as_slice());
        y[12..12 + m].copy_from_slice(&self.theta);
        y[12 + m..].copy_from_slice(&self.theta_dot);
    }

    fn split(y: &[f64]) -> (Vector6<f64>, Vector6<f64>) {
        (
            Vector6::from_column_slice(&y[0..6]),
            Vector6::from_column_slice(&y[6..12]),
        )
    }

    /// Lengths, stretches s_i = l_i − l0_i [m], tensions and their elastic rates of state
    /// `y`, into `c`.
    fn stretch_and_tension(&self, time: f64, y: &[f64], c: &mut Cables) -> Result<(), PlantError> {
        let m = self.theta.len();
        let (p, v) = Self::split(y);
        cable_lengths(self.plant.robot(), &p, &v, &mut c.l, &mut c.l_dot)
            .map_err(PlantError::at(time))?;
        let r = self.drive.drum_radius;
        for i in 0..m {
            let l0 = self.home[i] - r * y[12 + i];
            if l0.is_nan() || l0 < MIN_FREE_LENGTH {
                return Err(PlantError::Argument(format!(
                    "at t = {time:.6} s cable {} is wound in to a free length of {l0} m (< {MIN_FREE_LENGTH} m)",
                    i + 1
                )));
            }
            let (l, ld) = (c.l[i], c.l_dot[i]);
            let l0_dot = -r * y[12 + m + i];
            c.s[i] = l - l0;
            c.t[i] = self.drive.tension(l, ld, l0, l0_dot);
            c.rate[i] = if c.s[i] > 0.0 {
                self.drive.stiffness(l0) * (ld - l0_dot)
            } else {
                0.0
            };
        }
        Ok(())
    }

    /// The right-hand side at state `y` into `dy` under the motor torques `torque`, the
    /// drive's tension loop closed on `set_point` when given, with the step's constants
    /// `fixed`; `c` holds the cables of `y` after.
    fn rhs(
        &self,
        fixed: &StepConstants,
        (time, y): (f64, &[f64]),
        (torque, set_point): (&[f64], Option<&[f64]>),
        external: &Vector6<f64>,
        c: &mut Cables,
        dy: &mut [f64],
    ) -> Result<(), PlantError> {
        let m = self.theta.len();
        let (p, v) = Self::split(y);
        self.stretch_and_tension(time, y, c)?;
        let (t, rate) = (&c.t, &c.rate);
        let a = self.plant.rhs_factored(fixed, time, &p, &v, t, external)?;
        let d = &self.drive;
        let scale = d.drum_radius / d.gear_ratio;
        let inner = |i: usize| match set_point {
            Some(sp) => scale * (d.tension_kp * (sp[i] - t[i]) - d.tension_kd * rate[i]),
            None => 0.0,
        };
        dy[0..6].copy_from_slice(v.as_slice());
        dy[6..12].copy_from_slice(a.as_slice());
        for i in 0..m {
            let w = y[12 + m + i];
            dy[12 + i] = w;
            dy[12 + m + i] = self.drive.acceleration(torque[i] + inner(i), t[i], w);
        }
        Ok(())
    }

    /// One RK4 step of `dt` from (`t`, `y`) into `out` under `input` (torques, set point),
    /// in the buffers `st`, with the step's constants `fixed`. Each stage's pose is checked
    /// by [`stays_in_domain`](crate::plant::stays_in_domain) with the bound from the
    /// shortest cable at `y`.
    fn rk4(
        &self,
        fixed: &StepConstants,
        (t, y, dt): (f64, &[f64], f64),
        input: (&[f64], Option<&[f64]>),
        external: &dyn Fn(f64) -> Vector6<f64>,
        st: &mut Stages,
        out: &mut [f64],
    ) -> Result<(), PlantError> {
        let axpy = |to: &mut [f64], a: &[f64], s: f64, b: &[f64]| {
            for ((o, x), d) in to.iter_mut().zip(a).zip(b) {
                *o = x + s * d;
            }
        };
        let robot = self.plant.robot();
        let p0 = Vector6::from_column_slice(&y[0..6]);
        let Stages {
            k: [k1, k2, k3, k4],
            y: ys,
            cables: c,
        } = st;
        self.rhs(fixed, (t, y), input, &external(t), c, k1)?;
        // the lengths at y, each checked > 0 (not NaN) by the stage
        let shortest = c.l.iter().copied().fold(f64::INFINITY, f64::min);
        let bound = Some((shortest, fixed.reach));
        let domain = |z: &[f64]| {
            let b = Vector6::from_column_slice(&z[0..6]);
            crate::plant::stays_in_domain(robot, t, &p0, &b, bound)
        };
        axpy(ys, y, 0.5 * dt, k1);
        domain(ys)?;
        let zm = external(t + 0.5 * dt);
        self.rhs(fixed, (t + 0.5 * dt, ys), input, &zm, c, k2)?;
        axpy(ys, y, 0.5 * dt, k2);
        domain(ys)?;
        self.rhs(fixed, (t + 0.5 * dt, ys), input, &zm, c, k3)?;
        axpy(ys, y, dt, k3);
        domain(ys)?;
        self.rhs(fixed, (t + dt, ys), input, &external(t + dt), c, k4)?;
        for j in 0..y.len() {
            out[j] = y[j] + (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]) * (dt / 6.0);
        }
        domain(out)
    }

    /// A bound Λ [1/s] on the spectral radius of the linearised dynamics at the current
    /// state: with g_i = [w_i; r e_i] (the cable's wrench column and its drum), the
    /// stiffness matrix K = Σ k_i g_i g_iᵀ and the mass matrix M = diag(B, J), the squared
    /// frequencies are the eigenvalues of M⁻¹K, all >= 0, so ω_max² <= tr(M⁻¹K) =
    /// Σ k_i (w_iᵀ B⁻¹ w_i + r²/J); likewise the cable damping's rates are <= D = Σ c_i (…);
    /// the friction adds (b + τ_c/ω_c)/J. Λ = sqrt(ω_max²) + D + (b + τ_c/ω_c)/J. During a
    /// [`DrivePlant::step_tension`] the drive's loop adds K_p k_i r²/J to ω_max² and
    /// (K_p c_i + K_d k_i) r²/J to D per cable.
    pub fn stiffness_rate(&self) -> f64 {
        self.stiffness_rate_of(false)
    }

    /// [`DrivePlant::stiffness_rate`] with the drive's own loop closed (`closed`) or open.
    fn stiffness_rate_of(&self, closed: bool) -> f64 {
        let d = &self.drive;
        let pose = self.plant.pose();
        let rot = rotation(pose[3], pose[4], pose[5]);
        let tw = twist_from_pose_dot(pose, self.plant.pose_dot());
        let omega = Vector3::new(tw[3], tw[4], tw[5]);
        let inertial: &Inertial = self.plant.inertial();
        let b = terms(inertial, &rot, &omega).mass_matrix;
        let Some(chol) = b.cholesky() else {
            return f64::INFINITY;
        };
        let w = &self.plant.cables().structure;
        let drum = d.drum_radius * d.drum_radius / d.inertia();
        // the drive's own loop (when closed) stiffens and damps the drum side: K_p k and
        // K_p c + K_d k more at the drum
        let (kp, kd) = if closed {
            (d.tension_kp, d.tension_kd)
        } else {
            (0.0, 0.0)
        };
        let (mut k2, mut c) = (0.0, 0.0);
        for (i, l0) in self.free_lengths().enumerate() {
            let wi: Vector6<f64> = w.column(i).into();
            let g = wi.dot(&chol.solve(&wi)) + drum;
            let (k, ci) = (d.stiffness(l0), d.cable_damping(l0));
            k2 += k * g + kp * k * drum;
            c += ci * g + (kp * ci + kd * k) * drum;
        }
        k2.sqrt() + c + (d.viscous + d.coulomb / d.coulomb_speed) / d.inertia()
    }

    /// The largest RK4 substep at the current state [s]: 0.5 / Λ ([`DrivePlant::stiffness_rate`]).
    /// RK4 is stable up to |λ dt| ≈ 2.8; at |λ dt| <= 0.5 an undamped mode loses about
    /// 0.5⁶/72 ≈ 2e-4 of its energy per substep.
    pub fn stable_step(&self) -> f64 {
        0.5 / self.stiffness_rate()
    }

    /// Advance by `h` under the motor torques `torque` [N m] (held, saturated by the
    /// drives) and the external wrench `external(t)`, with RK4 substeps of at most
    /// min(`max_step`, [`DrivePlant::stable_step`]). A substep across which a cable goes
    /// slack or taut is split at the crossing, located by bisection (to 1e-12 of the
    /// substep) on a single RK4 step from the substep's start, so each piece integrates a
    /// smooth right-hand side. On error the state is unchanged. Draws the noise of the new
    /// sample on success. Allocates nothing (but the message of an error).
    pub fn step(
        &mut self,
        h: f64,
        max_step: f64,
        torque: &[f64],
        external: &dyn Fn(f64) -> Vector6<f64>,
    ) -> Result<(), PlantError> {
        let mut sc = std::mem::take(&mut self.scratch);
        sc.size(self.theta.len());
        let r = self.advance(h, max_step, (torque, None), external, &mut sc);
        self.scratch = sc;
        r
    }

    /// [`DrivePlant::step`] in the buffers `sc`, the drive's own loop closed on the
    /// input's set point when it has one.
    fn advance(
        &mut self,
        h: f64,
        max_step: f64,
        (torque, set_point): (&[f64], Option<&[f64]>),
        external: &dyn Fn(f64) -> Vector6<f64>,
        sc: &mut Scratch,
    ) -> Result<(), PlantError> {
        let m = self.theta.len();
        if !(h.is_finite() && h > 0.0 && max_step.is_finite() && max_step > 0.0) {
            return Err(PlantError::Argument(format!(
                "step {h} s and max_step {max_step} s must be finite and > 0"
            )));
        }
        if torque.len() != m || torque.iter().any(|t| !t.is_finite()) {
            return Err(PlantError::Argument(format!(
                "{m} finite motor torques needed, got {torque:?}"
            )));
        }
        let dt_max = max_step.min(0.5 / self.stiffness_rate_of(set_point.is_some()));
        let n = (h / dt_max).ceil();
        if n.is_nan() || n > MAX_SUBSTEPS as f64 {
            return Err(PlantError::Argument(format!(
                "a step of {h} s at substeps of {dt_max} s would take {n:e} substeps; at most {MAX_SUBSTEPS} are allowed per step"
            )));
        }
        let n = substeps(h, dt_max);
        let dt = h / n as f64;
        let t0 = self.time();
        let fixed = StepConstants::of(&self.plant, t0)?;
        self.state_into(&mut sc.y);
        let mut events = 0;
        let input = (torque, set_point);
        for k in 0..n {
            let t = t0 + k as f64 * dt;
            let t_end = t0 + (k + 1) as f64 * dt;
            events += self.substep(&fixed, (t, t_end), input, external, sc)?;
        }
        let y = &sc.y;
        if let Some(x) = y.iter().find(|x| !x.is_finite()) {
            return Err(PlantError::Argument(format!(
                "the state became non-finite ({x}) at t = {:.6} s",
                t0 + h
            )));
        }
        let c = &mut sc.stages.cables;
        self.stretch_and_tension(t0 + h, y, c)?;
        let (p, v) = Self::split(y);
        self.plant.set_state(t0 + h, p, v)?;
        self.theta.copy_from_slice(&y[12..12 + m]);
        self.theta_dot.copy_from_slice(&y[12 + m..]);
        self.tension.copy_from_slice(&c.t);
        self.events += events;
        self.plant.sample();
        Ok(())
    }

    /// One substep from `t` to `t_end` of the state in `sc.y`, split at the slack/taut
    /// crossings it locates (at most [`MAX_EVENTS_PER_SUBSTEP`]); their number.
    fn substep(
        &self,
        fixed: &StepConstants,
        (mut t, t_end): (f64, f64),
        input: (&[f64], Option<&[f64]>),
        external: &dyn Fn(f64) -> Vector6<f64>,
        sc: &mut Scratch,
    ) -> Result<usize, PlantError> {
        let mut found = 0;
        loop {
            let rest = t_end - t;
            let st = &mut sc.stages;
            self.rk4(fixed, (t, &sc.y, rest), input, external, st, &mut sc.y1)?;
            self.stretch_and_tension(t, &sc.y, &mut st.cables)?;
            taut_into(&st.cables.s, &mut sc.before);
            self.stretch_and_tension(t + rest, &sc.y1, &mut st.cables)?;
            taut_into(&st.cables.s, &mut sc.after);
            if sc.before == sc.after || found >= MAX_EVENTS_PER_SUBSTEP {
                std::mem::swap(&mut sc.y, &mut sc.y1);
                return Ok(found);
            }
            // the earliest change of the slack/taut pattern in (0, rest]
            let (mut lo, mut hi) = (0.0, rest);
            while hi - lo > 1e-12 * rest {
                let mid = 0.5 * (lo + hi);
                self.rk4(fixed, (t, &sc.y, mid), input, external, st, &mut sc.probe)?;
                self.stretch_and_tension(t + mid, &sc.probe, &mut st.cables)?;
                taut_into(&st.cables.s, &mut sc.now);
                if sc.now == sc.before {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            found += 1;
            if hi >= rest {
                std::mem::swap(&mut sc.y, &mut sc.y1);
                return Ok(found);
            }
            self.rk4(fixed, (t, &sc.y, hi), input, external, st, &mut sc.probe)?;
            std::mem::swap(&mut sc.y, &mut sc.probe);
            t += hi;
        }
    }

    /// [`DrivePlant::step`] with the drive's own tension loop closed inside the drive (at
    /// every RK4 stage, as a servo drive's fast inner loop): the motor torque is
    /// `torque` (the feedforward, e.g. [`motor_torque`]) plus (r/i)(K_p (t* − T) − K_d k ṡ),
    /// t* = `set_point` [N], T and k ṡ (the tension's elastic rate, 0 when slack) those of
    /// the stage, K_p = [`Drive::tension_kp`], K_d = [`Drive::tension_kd`] [s] of the TRUE
    /// drive (the drive's own controller), saturated at ±τ_max. Allocates nothing (but the
    /// message of an error).
    pub fn step_tension(
        &mut self,
        h: f64,
        max_step: f64,
        torque: &[f64],
        set_point: &[f64],
        external: &dyn Fn(f64) -> Vector6<f64>,
    ) -> Result<(), PlantError> {
        if set_point.len() != self.theta.len() || set_point.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::Argument(format!(
                "{} finite tension set points needed, got {set_point:?}",
                self.theta.len()
            )));
        }
        let mut sc = std::mem::take(&mut self.scratch);
        sc.size(self.theta.len());
        let r = self.advance(h, max_step, (torque, Some(set_point)), external, &mut sc);
        self.scratch = sc;
        r
    }

    /// Set the state (Model Exchange) at `time`: pose, rates and the drum angles `theta`
    /// [rad] and speeds `theta_dot` [rad/s] (m each), without drawing noise; refreshes the
    /// cable kinematics and the tensions. On error (wrong sizes, a non-finite number, a
    /// degenerate pose, a cable wound in below [`MIN_FREE_LENGTH`]) nothing is changed.
    pub fn set_state(
        &mut self,
        time: f64,
        pose: Vector6<f64>,
        pose_dot: Vector6<f64>,
        theta: &[f64],
        theta_dot: &[f64],
    ) -> Result<(), PlantError> {
        let m = self.theta.len();
        if theta.len() != m || theta_dot.len() != m {
            return Err(PlantError::Argument(format!(
                "{m} drum angles and speeds needed, got {} and {}",
                theta.len(),
                theta_dot.len()
            )));
        }
        if let Some(x) = theta.iter().chain(theta_dot).find(|x| !x.is_finite()) {
            return Err(PlantError::Argument(format!("non-finite drum state {x}")));
        }
        let mut sc = std::mem::take(&mut self.scratch);
        sc.size(m);
        let y = &mut sc.y;
        y[0..6].copy_from_slice(pose.as_slice());
        y[6..12].copy_from_slice(pose_dot.as_slice());
        y[12..12 + m].copy_from_slice(theta);
        y[12 + m..].copy_from_slice(theta_dot);
        let c = &mut sc.stages.cables;
        let r = self
            .stretch_and_tension(time, y, c)
            .and_then(|()| self.plant.set_state(time, pose, pose_dot));
        if r.is_ok() {
            self.theta.copy_from_slice(theta);
            self.theta_dot.copy_from_slice(theta_dot);
            self.tension.copy_from_slice(&c.t);
        }
        self.scratch = sc;
        r
    }

    /// The time derivative of the state [ż1 (6), ż2 (6), θ̇ (m), θ̈ (m)] at the current
    /// state under the motor torques `torque` [N m] and the external wrench `external`, with
    /// the drive's own tension loop closed on `set_point` [N] when given (as
    /// [`DrivePlant::step_tension`]): the right-hand side the RK4 stages of
    /// [`DrivePlant::step`] evaluate (Model Exchange).
    pub fn derivative(
        &mut self,
        torque: &[f64],
        set_point: Option<&[f64]>,
        external: &Vector6<f64>,
    ) -> Result<Vec<f64>, PlantError> {
        let m = self.theta.len();
        let sizes_ok = torque.len() == m && set_point.is_none_or(|s| s.len() == m);
        if !sizes_ok {
            return Err(PlantError::Argument(format!(
                "{m} motor torques (and tension set points) needed"
            )));
        }
        let mut sc = std::mem::take(&mut self.scratch);
        sc.size(m);
        self.state_into(&mut sc.y);
        let mut dy = vec![0.0; 12 + 2 * m];
        let c = &mut sc.stages.cables;
        let input = (torque, set_point);
        let r = StepConstants::of(&self.plant, self.time())
            .and_then(|fixed| self.rhs(&fixed, (self.time(), &sc.y), input, external, c, &mut dy));
        self.scratch = sc;
        r.map(|()| dy)
    }

    /// Replace the true inertial parameters (a payload picked up), keeping the state.
    pub fn set_inertial(&mut self, inertial: Inertial) {
        self.plant.set_inertial(inertial);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tension::TensionSolver;

    fn paper_drive() -> Drive {
        Drive {
            motor_inertia: 1.5e-3,
            drum_inertia: 1.0e-2,
            gear_ratio: 8.0,
            drum_radius: 0.05,
            viscous: 0.2,
            coulomb: 2.0,
            coulomb_speed: 0.1,
            torque_max: 40.0,
            ea: 5.0e5,
            damping: 1.0e3,
            tension_kp: 0.0,
            tension_kd: 0.0,
            torque_damping: 0.0,
        }
    }

    /// [`paper_drive`] with the drive's own tension loop of robots/paper-drives.toml.
    fn looped_drive() -> Drive {
        Drive {
            tension_kp: 300.0,
            tension_kd: 0.002,
            ..paper_drive()
        }
    }

    fn robot(drive: Drive) -> Robot {
        Robot {
            drive: Some(drive),
            ..Robot::paper(40.0, 40.0)
        }
    }

    fn home() -> Vector6<f64> {
        Vector6::new(0.1, -0.2, 5.5, 0.02, -0.01, 0.03)
    }

    /// The rigid tension distribution holding the platform still at `pose`.
    fn static_tensions(r: &Robot, pose: &Vector6<f64>) -> Vec<f64> {
        let mut c = crate::kinematics::CableState::new(r);
        c.update(r, pose).unwrap();
        let u =
            crate::dynamics::inverse(&Inertial::of(r), pose, &Vector6::zeros(), &Vector6::zeros());
        let mut t = vec![0.0; r.cables()];
        TensionSolver::new(r).solve(&c.structure, &u, &mut t);
        t
    }

    /// A winch alone: J = i² J_m + J_d, and under a torque step θ̈ = (i τ − r T − b θ̇ −
    /// τ_c tanh(θ̇/ω_c)) / J, the torque saturated at ±τ_max.
    #[test]
    fn a_winch_accelerates_by_its_equation() {
        let d = paper_drive();
        let j = 64.0 * 1.5e-3 + 1.0e-2;
        assert_eq!(d.inertia(), j);
        // at rest, no tension: only the torque
        assert!((d.acceleration(10.0, 0.0, 0.0) - 8.0 * 10.0 / j).abs() < 1e-12);
        // tension and friction
        let (tau, t, w) = (20.0, 1500.0, 3.0);
        let expect = (8.0 * tau - 0.05 * t - 0.2 * w - 2.0 * (w / 0.1f64).tanh()) / j;
        assert!((d.acceleration(tau, t, w) - expect).abs() < 1e-12);
        // saturation
        assert_eq!(
            d.acceleration(1e6, 0.0, 0.0),
            d.acceleration(40.0, 0.0, 0.0)
        );
        assert_eq!(
            d.acceleration(-1e6, 0.0, 0.0),
            d.acceleration(-40.0, 0.0, 0.0)
        );
        // the Coulomb friction is odd and bounded by τ_c
        assert_eq!(d.friction(-w), -d.friction(w));
        assert!((d.friction(1e3) - 0.2 * 1e3 - 2.0).abs() < 1e-9);
    }

    /// A static cable: T = k (l − l0) with k = EA / l0; slack (l <= l0) gives 0; the damping
    /// adds c ṡ when taut and cannot pull the tension below 0.
    #[test]
    fn a_cable_pulls_by_its_stretch_and_never_pushes() {
        let d = paper_drive();
        let (l0, s) = (6.0, 2e-3);
        let k = 5.0e5 / 6.0;
        assert!((d.tension(l0 + s, 0.0, l0, 0.0) - k * s).abs() < 1e-9);
        assert_eq!(d.tension(l0 - s, 0.0, l0, 0.0), 0.0);
        assert_eq!(d.tension(l0, 0.0, l0, 0.0), 0.0);
        assert_eq!(
            d.tension(l0 - s, 5.0, l0, 0.0),
            0.0,
            "slack: no damping force"
        );
        let c = 1.0e3 / 6.0;
        assert!((d.tension(l0 + s, 0.1, l0, 0.0) - (k * s + c * 0.1)).abs() < 1e-9);
        assert_eq!(
            d.tension(l0 + s, -100.0, l0, 0.0),
            0.0,
            "the damping cannot push"
        );
    }

    /// The static equilibrium on elastic cables is the rigid one, the cables stretched by
    /// T/k: started on the rigid tension distribution of gravity and held by the torques
    /// [`motor_torque`] gives for it (no motion), the platform stays put and the measured
    /// tensions stay the rigid ones, k_i (l_i − l0_i) = T_i.
    #[test]
    fn the_platform_hangs_still_on_the_rigid_tensions_stretched() {
        let r = robot(paper_drive());
        let pose = home();
        let t = static_tensions(&r, &pose);
        let mut p = DrivePlant::new(&r, 0.0, pose, Vector6::zeros(), Noise::none(), &t).unwrap();
        let mut ind = vec![0.0; 8];
        p.event_indicators(&mut ind);
        for i in 0..8 {
            assert!(
                (ind[i] - t[i]).abs() < 1e-9 * t[i],
                "{i}: {} vs {}",
                ind[i],
                t[i]
            );
            let stretch = t[i] / r.drive.unwrap().stiffness(p.free_length()[i]);
            assert!((p.plant().cables().length[i] - p.free_length()[i] - stretch).abs() < 1e-12);
        }
        let mut tau = vec![0.0; 8];
        motor_torque(p.drive(), &t, &[0.0; 8], &[0.0; 8], &mut tau);
        for i in 0..8 {
            assert!((tau[i] - 0.05 * t[i] / 8.0).abs() < 1e-12);
        }
        for _ in 0..200 {
            p.step(1e-3, 1e-4, &tau, &|_| Vector6::zeros()).unwrap();
        }
        let drift = (p.plant().pose() - pose).amax();
        assert!(drift < 1e-9, "the platform moved by {drift:e}");
        for i in 0..8 {
            assert!((p.tension()[i] - t[i]).abs() < 1e-6 * t[i], "{i}");
        }
        assert_eq!(p.events_located(), 0);
    }

    /// [`motor_torque`] on the true data inverts the winch: with the tension it is given,
    /// the drum accelerates as the expected cable acceleration asks, θ̈ = −l̈/r.
    #[test]
    fn the_torque_mapping_inverts_the_winch() {
        let d = paper_drive();
        let (t, w, la) = ([800.0, 1200.0], [2.0, -40.0], [0.3, -1.5]);
        let mut tau = [0.0; 2];
        motor_torque(&d, &t, &w, &la, &mut tau);
        for i in 0..2 {
            assert!(tau[i].abs() < d.torque_max);
            let a = d.acceleration(tau[i], t[i], w[i]);
            assert!((a + la[i] / d.drum_radius).abs() < 1e-9, "{i}: {a}");
        }
        motor_torque(&d, &[1e6, 0.0], &[0.0; 2], &[0.0; 2], &mut tau);
        assert_eq!(tau[0], d.torque_max);
    }

    /// [`motor_torque_damped`] is [`motor_torque`] bit for bit at D = 0; with D > 0 the
    /// drum's acceleration on the true data is the expected one less r D ṡ / J, ṡ = l̇ + r θ̇
    /// the stretch rate of the given speeds (a damper between drum and cable end).
    #[test]
    fn the_damped_torque_mapping_damps_the_stretch_rate() {
        let d = paper_drive();
        let (t, w, la, ld) = ([800.0, 1200.0], [2.0, -40.0], [0.3, -1.5], [-0.05, 1.9]);
        let (mut plain, mut damped) = ([0.0; 2], [0.0; 2]);
        motor_torque(&d, &t, &w, &la, &mut plain);
        motor_torque_damped(&d, &t, &w, &la, &ld, &mut damped);
        assert_eq!(plain, damped);
        let dd = Drive {
            torque_damping: 500.0,
            ..d
        };
        motor_torque_damped(&dd, &t, &w, &la, &ld, &mut damped);
        for i in 0..2 {
            let s_dot = ld[i] + d.drum_radius * w[i];
            let expect = -la[i] / d.drum_radius - d.drum_radius * 500.0 * s_dot / d.inertia();
            let a = dd.acceleration(damped[i], t[i], w[i]);
            assert!((a - expect).abs() < 1e-9, "{i}: {a} vs {expect}");
        }
        let bad = Drive {
            torque_damping: -1.0,
            ..d
        };
        assert_eq!(bad.problems()[0].key, "drive.torque_damping");
    }

    /// The substep the plant picks keeps RK4 stable and accurate: undamped, frictionless
    /// cables plucked off their equilibrium (every free length 1 mm shorter) oscillate with
    /// a tension amplitude that does not grow, and the state at that substep matches one at
    /// a tenth of it. (Under constant torques the platform itself has no positional
    /// stiffness: its pose drifts, physically, and is only compared between the substeps.)
    #[test]
    fn the_stiff_cables_integrate_stably_at_the_chosen_substep() {
        let d = Drive {
            viscous: 0.0,
            coulomb: 0.0,
            damping: 0.0,
            ..paper_drive()
        };
        let r = robot(d);
        let pose = home();
        let t = static_tensions(&r, &pose);
        let mut tau = vec![0.0; 8];
        motor_torque(&d, &t, &[0.0; 8], &[0.0; 8], &mut tau);
        let plucked = |p: &mut DrivePlant| {
            for th in p.theta.iter_mut() {
                *th = 1e-3 / d.drum_radius;
            }
        };
        let mut a = DrivePlant::new(&r, 0.0, pose, Vector6::zeros(), Noise::none(), &t).unwrap();
        plucked(&mut a);
        let mut b = a.clone();
        let h = a.stable_step();
        assert!(h > 1e-4 && h < 1e-2, "stable step {h}");
        let mut peak_first = 0.0f64;
        let mut peak_last = 0.0f64;
        let n = 1000;
        for k in 0..n {
            a.step(1e-3, h, &tau, &|_| Vector6::zeros()).unwrap();
            b.step(1e-3, h / 10.0, &tau, &|_| Vector6::zeros()).unwrap();
            let dev = (0..8)
                .map(|i| (a.tension()[i] - t[i]).abs())
                .fold(0.0, f64::max);
            if k < n / 4 {
                peak_first = peak_first.max(dev);
            } else if k >= 3 * n / 4 {
                peak_last = peak_last.max(dev);
            }
        }
        eprintln!("tension deviation {peak_first} N → {peak_last} N");
        assert!(peak_first > 10.0, "no oscillation: {peak_first}");
        // the modes exchange energy (the tensions beat): bounded, not conserved per mode;
        // an unstable RK4 would grow by orders of magnitude over these 1e4 substeps
        assert!(peak_last < 1.5 * peak_first, "{peak_first} → {peak_last}");
        let diff = (a.plant().pose() - b.plant().pose()).amax();
        let dt = (0..8)
            .map(|i| (a.tension()[i] - b.tension()[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("h = {h:e} s vs h/10: pose {diff:e}, tension {dt:e} N");
        assert!(
            diff < 1e-8 && dt < 1e-3,
            "substep h vs h/10: pose {diff:e}, tension {dt:e}"
        );
    }

    /// The drive's own tension loop tracks a set point: +100 N on every cable, the platform
    /// free, with the gains of robots/paper-drives.toml the tensions are within 10 N of it
    /// after 20 ms; open loop (the drum's torque shared between the drum's and the
    /// platform's inertia) they are still more than 50 N short.
    #[test]
    fn the_drive_tension_loop_tracks_a_set_point() {
        let run = |kp: f64, kd: f64, ms: usize| {
            let d = Drive {
                tension_kp: kp,
                tension_kd: kd,
                torque_max: 150.0,
                ..paper_drive()
            };
            let r = robot(d);
            let t = static_tensions(&r, &home());
            let mut p =
                DrivePlant::new(&r, 0.0, home(), Vector6::zeros(), Noise::none(), &t).unwrap();
            let sp: Vec<f64> = t.iter().map(|x| x + 100.0).collect();
            let mut tau = vec![0.0; 8];
            motor_torque(&d, &sp, &[0.0; 8], &[0.0; 8], &mut tau);
            for _ in 0..ms {
                p.step_tension(1e-3, 1e-4, &tau, &sp, &|_| Vector6::zeros())
                    .unwrap();
            }
            (0..8)
                .map(|i| (p.tension()[i] - sp[i]).abs())
                .fold(0.0, f64::max)
        };
        let closed = run(300.0, 0.002, 20);
        let open = run(0.0, 0.0, 20);
        assert!(closed < 10.0, "closed loop: {closed} N off");
        assert!(open > 50.0, "open loop: {open} N off");
    }

    /// [`cable_accelerations`] is the second time derivative of the lengths along a motion
    /// z1(t) = z1 + ż1 t + z̈1 t²/2 (checked against a central difference of the exact
    /// lengths at 1e-4 s), and [`cable_lengths`]' rates the first.
    #[test]
    fn cable_rates_and_accelerations_are_the_lengths_derivatives() {
        let r = Robot::paper(40.0, 40.0);
        let (p, v) = (home(), Vector6::new(0.3, -0.2, 0.1, 0.05, -0.04, 0.08));
        let a = Vector6::new(-1.0, 0.5, 2.0, 0.3, 0.2, -0.4);
        let len = |t: f64| {
            let (mut l, mut d) = (vec![0.0; 8], vec![0.0; 8]);
            let z = p + v * t + a * (0.5 * t * t);
            cable_lengths(&r, &z, &(v + a * t), &mut l, &mut d).unwrap();
            (l, d)
        };
        let h = 1e-4;
        let (l0, d0) = len(0.0);
        let (lp, _) = len(h);
        let (lm, _) = len(-h);
        let mut acc = vec![0.0; 8];
        cable_accelerations(&r, &p, &v, &a, &mut acc).unwrap();
        for i in 0..8 {
            let speed = (lp[i] - lm[i]) / (2.0 * h);
            let accel = (lp[i] - 2.0 * l0[i] + lm[i]) / (h * h);
            assert!((d0[i] - speed).abs() < 1e-7, "{i}: {} vs {speed}", d0[i]);
            assert!(
                (acc[i] - accel).abs() < 1e-4 * (1.0 + accel.abs()),
                "{i}: {} vs {accel}",
                acc[i]
            );
        }
    }

    /// [`DrivePlant::derivative`] is the right-hand side [`DrivePlant::step`] integrates (a
    /// step of 1e-7 s moves the state by dt · derivative to O(dt²)), with and without the
    /// tension loop; [`DrivePlant::set_state`] puts a state back exactly and refuses a
    /// wound-in cable, changing nothing.
    #[test]
    fn the_derivative_is_what_a_step_integrates_and_states_set_back() {
        let d = looped_drive();
        let r = robot(d);
        let t = static_tensions(&r, &home());
        let v0 = Vector6::new(0.1, -0.05, 0.02, 0.01, 0.0, -0.02);
        let p0 = DrivePlant::new(&r, 0.0, home(), v0, Noise::none(), &t).unwrap();
        let tau: Vec<f64> = (0..8).map(|i| 0.5 + 0.1 * i as f64).collect();
        let sp: Vec<f64> = t.iter().map(|x| x + 50.0).collect();
        let ext = Vector6::new(5.0, 0.0, -3.0, 0.0, 1.0, 0.0);
        let dt = 1e-7;
        for set in [None, Some(&sp[..])] {
            let mut p = p0.clone();
            let dy = p.derivative(&tau, set, &ext).unwrap();
            let y0 = p.state();
            match set {
                None => p.step(dt, dt, &tau, &|_| ext).unwrap(),
                Some(s) => p.step_tension(dt, dt, &tau, s, &|_| ext).unwrap(),
            }
            let y1 = p.state();
            for j in 0..y0.len() {
                let fd = (y1[j] - y0[j]) / dt;
                assert!(
                    (fd - dy[j]).abs() < 1e-4 * (1.0 + dy[j].abs()),
                    "{j}: {fd} vs {}",
                    dy[j]
                );
            }
            let mut q = p0.clone();
            q.set_state(
                dt,
                *p.plant().pose(),
                *p.plant().pose_dot(),
                p.winch_angle(),
                p.winch_speed(),
            )
            .unwrap();
            assert_eq!(q.state(), y1);
            assert_eq!(q.tension(), p.tension());
        }
        let mut q = p0.clone();
        let wound = vec![1e3; 8];
        assert!(q.set_state(0.0, home(), v0, &wound, &[0.0; 8]).is_err());
        assert_eq!(q, p0);
    }

    /// The substep bound of the robot file's drive at the home (docs/model.md §6).
    #[test]
    fn the_stable_step_of_the_paper_drive() {
        let r = robot(paper_drive());
        let t = static_tensions(&r, &home());
        let p = DrivePlant::new(&r, 0.0, home(), Vector6::zeros(), Noise::none(), &t).unwrap();
        let h = p.stable_step();
        eprintln!("Λ = {} 1/s, stable step {h:e} s", p.stiffness_rate());
        assert!(h > 1e-4, "{h}");
    }

    /// A cable paid out goes slack: its tension is then exactly 0 (never negative), the
    /// crossing is located inside a substep, and its event indicator changes sign.
    #[test]
    fn a_cable_paid_out_goes_slack_with_zero_tension() {
        let r = robot(paper_drive());
        let pose = home();
        let t = static_tensions(&r, &pose);
        let mut p = DrivePlant::new(&r, 0.0, pose, Vector6::zeros(), Noise::none(), &t).unwrap();
        let mut tau = vec![0.0; 8];
        motor_torque(p.drive(), &t, &[0.0; 8], &[0.0; 8], &mut tau);
        let lower = (0..8).min_by(|&i, &j| t[i].total_cmp(&t[j])).unwrap();
        tau[lower] = -p.drive().torque_max;
        let mut ind = vec![0.0; 8];
        let mut went_slack = false;
        for _ in 0..50 {
            p.step(1e-3, 1e-4, &tau, &|_| Vector6::zeros()).unwrap();
            assert!(p.tension().iter().all(|x| *x >= 0.0));
            p.event_indicators(&mut ind);
            if ind[lower] <= 0.0 {
                went_slack = true;
                assert_eq!(p.tension()[lower], 0.0);
            }
        }
        assert!(went_slack, "cable {} never went slack", lower + 1);
        assert!(p.events_located() >= 1);
    }

    /// [`DrivePlant::copy_step_state_from`] copies all a step changes, across slack/taut
    /// crossings and with the drive's loop closed: a copy of the plant before the steps
    /// becomes equal to the plant after them, and back; [`DrivePlant::step_state`] holds
    /// what changed.
    #[test]
    fn the_drive_step_state_copy_is_all_a_step_changes() {
        let d = looped_drive();
        let r = robot(d);
        let t = static_tensions(&r, &home());
        let noise = Noise::new(3, [1e-4; 6], [1e-3; 6]);
        let mut p = DrivePlant::new(&r, 0.0, home(), Vector6::zeros(), noise, &t).unwrap();
        let before = p.clone();
        let mut tau = vec![0.0; 8];
        motor_torque(&d, &t, &[0.0; 8], &[0.0; 8], &mut tau);
        let mut sp = t.clone();
        let lower = (0..8).min_by(|&i, &j| t[i].total_cmp(&t[j])).unwrap();
        (tau[lower], sp[lower]) = (-d.torque_max, 0.0);
        for k in 0..60 {
            if k % 2 == 0 {
                p.step(1e-3, 1e-4, &tau, &|_| Vector6::zeros()).unwrap();
            } else {
                p.step_tension(1e-3, 1e-4, &tau, &sp, &|_| Vector6::zeros())
                    .unwrap();
            }
        }
        assert!(p.events_located() >= 1, "no crossing");
        let state = |q: &DrivePlant| format!("{:?}", q.step_state());
        assert_ne!(state(&p), state(&before));
        let mut copy = before.clone();
        copy.copy_step_state_from(&p);
        assert_eq!(copy, p, "a field a step changes is not copied");
        assert_eq!(state(&copy), state(&p));
        p.copy_step_state_from(&before);
        assert_eq!(p, before, "the copy back is not the state before");
    }

    /// A robot file's `[drive]` is read into [`Robot::drive`]; its problems name the key.
    #[test]
    fn drive_sections_are_read_and_their_errors_keyed() {
        let base = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/paper.toml"),
        )
        .unwrap();
        let section = "\n[drive]\nmotor_inertia = 1.5e-3\ndrum_inertia = 1e-2\ngear_ratio = 8.0\ndrum_radius = 0.05\nviscous = 0.2\ncoulomb = 2.0\ncoulomb_speed = 0.1\ntorque_max = 40.0\nea = 5e5\ndamping = 1e3\n";
        let r = Robot::from_toml_str(&format!("{base}{section}"), "x").unwrap();
        assert_eq!(r.drive, Some(paper_drive()));
        assert_eq!(Robot::from_toml_str(&base, "x").unwrap().drive, None);
        let keys = |text: String| -> Vec<String> {
            Robot::from_toml_str(&text, "x")
                .unwrap_err()
                .problems
                .into_iter()
                .map(|p| p.key)
                .collect()
        };
        let bad = section.replace("ea = 5e5", "ea = -5e5");
        assert_eq!(keys(format!("{base}{bad}")), ["drive.ea"]);
        let bad = section
            .replace("gear_ratio = 8.0", "gear_ratio = 0.0")
            .replace("viscous = 0.2", "viscous = -1.0");
        assert_eq!(
            keys(format!("{base}{bad}")),
            ["drive.viscous", "drive.gear_ratio"]
        );
        let bad = format!("{section}stiffness = 3.0\n");
        assert_eq!(keys(format!("{base}{bad}")), ["drive.stiffness"]);
        let bad = section.replace("damping = 1e3\n", "");
        let k = keys(format!("{base}{bad}"));
        assert_eq!(k.len(), 1);
        assert!(k[0].starts_with("drive"), "{k:?}");
        let bad = section.replace("ea = 5e5", "ea = \"big\"");
        assert_eq!(keys(format!("{base}{bad}")), ["drive.ea"]);
    }

    /// The robot's serialized form (in an FMU's state) does not carry the drive (`serde(skip)`):
    /// the ideal plant's serialized state is as before.
    #[test]
    fn the_drive_is_not_serialized_with_the_robot() {
        let with = robot(paper_drive());
        let without = Robot::paper(40.0, 40.0);
        assert_eq!(
            toml::to_string(&with).unwrap(),
            toml::to_string(&without).unwrap()
        );
    }
}
