//! The simulated plant: the true robot's rigid-body dynamics in regular-form coordinates
//! z = (z1, z2) = ([p; ν], [ṗ; ν̇]), integrated with fixed-step RK4 under tensions held over
//! each step (zero-order hold), plus seeded Gaussian measurement noise.
//!
//! The plant FMU wraps exactly this type, so the native loop and an FMI master that
//! drives the FMUs compute the same numbers.

use nalgebra::{Cholesky, Matrix3, Vector6, U3};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use crate::control::Measurement;
use crate::dynamics::{inertia_factor, pose_ddot_factored, DynamicsError, Inertial};
use crate::kinematics::{
    cable_wrench_shortest, check_finite_pose, twist_from_pose_dot, AnchorLanes, CableState, Trig,
};
use crate::robot::Robot;

/// Seeded Gaussian measurement noise: each sample draws 12 standard normals, in the order
/// pose[1..6], pose_dot[1..6], whatever the standard deviations (so a zero deviation does not
/// shift the other channels' sequence).
///
/// The cable sensors' noise ([`CableNoise`]) draws from a stream of its own (the same seed,
/// 2^192 draws on: Xoshiro's long jump), two standard normals per cable and sample, so the
/// pose noise is the same with or without it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Noise {
    rng: Xoshiro256PlusPlus,
    /// Standard deviation on each pose component [m, rad].
    pub pose_std: [f64; 6],
    /// Standard deviation on each rate component [m/s, rad/s].
    pub pose_dot_std: [f64; 6],
    /// The cable sensors' noise.
    pub cables: CableNoise,
    cable_rng: Xoshiro256PlusPlus,
}

/// Noise of the cable sensors (winch encoders): white Gaussian noise of `*_std`, then
/// quantisation to the encoder's resolution, `q round((x + σ n) / q)` (no quantisation
/// when the resolution is 0).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CableNoise {
    /// Resolution of the lengths [m].
    pub length_resolution: f64,
    /// Standard deviation of the white noise on the lengths [m].
    pub length_std: f64,
    /// Resolution of the speeds [m/s].
    pub speed_resolution: f64,
    /// Standard deviation of the white noise on the speeds [m/s].
    pub speed_std: f64,
}

impl CableNoise {
    /// None at all.
    pub fn is_none(&self) -> bool {
        *self == CableNoise::default()
    }

    /// The first value that is negative or not finite, named.
    pub fn invalid(&self) -> Option<(&'static str, f64)> {
        [
            ("cable_length_resolution", self.length_resolution),
            ("cable_length_std", self.length_std),
            ("cable_speed_resolution", self.speed_resolution),
            ("cable_speed_std", self.speed_std),
        ]
        .into_iter()
        .find(|(_, v)| !(v.is_finite() && *v >= 0.0))
    }
}

fn quantise(x: f64, q: f64) -> f64 {
    if q > 0.0 {
        q * (x / q).round()
    } else {
        x
    }
}

impl Noise {
    /// Noise with the given seed and standard deviations.
    pub fn new(seed: u64, pose_std: [f64; 6], pose_dot_std: [f64; 6]) -> Self {
        let rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut cable_rng = rng.clone();
        cable_rng.long_jump();
        Self {
            rng,
            pose_std,
            pose_dot_std,
            cables: CableNoise::default(),
            cable_rng,
        }
    }

    /// This noise with the cable sensors' noise `cables`.
    pub fn with_cables(mut self, cables: CableNoise) -> Self {
        self.cables = cables;
        self
    }

    /// Measured cable lengths and speeds of the true `length` and `speed` (m each), into
    /// `out_length`, `out_speed`.
    pub fn draw_cables(
        &mut self,
        length: &[f64],
        speed: &[f64],
        out_length: &mut [f64],
        out_speed: &mut [f64],
    ) {
        let c = self.cables;
        if c.is_none() {
            out_length.copy_from_slice(length);
            out_speed.copy_from_slice(speed);
            return;
        }
        for i in 0..length.len() {
            let a: f64 = StandardNormal.sample(&mut self.cable_rng);
            let b: f64 = StandardNormal.sample(&mut self.cable_rng);
            out_length[i] = quantise(length[i] + c.length_std * a, c.length_resolution);
            out_speed[i] = quantise(speed[i] + c.speed_std * b, c.speed_resolution);
        }
    }

    /// Noise with the given seed and standard deviations, each checked to be finite and
    /// >= 0 (the first bad one is the error).
    pub fn checked(
        seed: u64,
        pose_std: [f64; 6],
        pose_dot_std: [f64; 6],
    ) -> Result<Self, NoiseError> {
        let noise = Self::new(seed, pose_std, pose_dot_std);
        noise.validate()?;
        Ok(noise)
    }

    /// Check the standard deviations: finite and >= 0.
    pub fn validate(&self) -> Result<(), NoiseError> {
        for (pose_dot, v) in [(false, &self.pose_std), (true, &self.pose_dot_std)] {
            if let Some((j, x)) = v
                .iter()
                .enumerate()
                .find(|(_, x)| !(x.is_finite() && **x >= 0.0))
            {
                return Err(NoiseError {
                    pose_dot,
                    index: j + 1,
                    value: *x,
                });
            }
        }
        Ok(())
    }

    /// No noise.
    pub fn none() -> Self {
        Self::new(0, [0.0; 6], [0.0; 6])
    }

    /// Draw one sample: (pose noise, rate noise).
    pub fn draw(&mut self) -> (Vector6<f64>, Vector6<f64>) {
        let mut a = Vector6::zeros();
        let mut b = Vector6::zeros();
        for j in 0..6 {
            let n: f64 = StandardNormal.sample(&mut self.rng);
            a[j] = self.pose_std[j] * n;
        }
        for j in 0..6 {
            let n: f64 = StandardNormal.sample(&mut self.rng);
            b[j] = self.pose_dot_std[j] * n;
        }
        (a, b)
    }
}

/// A noise standard deviation that is negative or not finite.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the standard deviation of the {} noise [{index}] must be finite and >= 0, got {value}", if *pose_dot { "rate" } else { "pose" })]
pub struct NoiseError {
    /// On pose_dot (else on the pose).
    pub pose_dot: bool,
    /// 1-based component.
    pub index: usize,
    /// The value.
    pub value: f64,
}

/// The most RK4 substeps one [`Plant::step`] may take; a longer step is refused (nothing
/// changes), so a call never runs unbounded. At the default `max_step` of 0.1 ms this is a
/// step of 100 s.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// The smallest integration step accepted by [`IntegrationStep::new`] [s]: below it a
/// communication step of 1 ms would take more than [`MAX_SUBSTEPS`] substeps.
pub const MIN_INTEGRATION_STEP: f64 = 1e-9;

/// The largest RK4 substep of [`Plant::step`], validated: finite and >=
/// [`MIN_INTEGRATION_STEP`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegrationStep(f64);

impl IntegrationStep {
    /// `max_step` [s] if it is finite and >= [`MIN_INTEGRATION_STEP`].
    pub fn new(max_step: f64) -> Result<Self, PlantError> {
        if max_step.is_finite() && max_step >= MIN_INTEGRATION_STEP {
            Ok(Self(max_step))
        } else {
            Err(PlantError::Argument(format!(
                "max_step must be finite and >= {MIN_INTEGRATION_STEP:e} s (a step of 1 ms would take more than {MAX_SUBSTEPS} substeps), got {max_step}"
            )))
        }
    }

    /// The step [s].
    pub fn get(self) -> f64 {
        self.0
    }
}

/// Errors of the plant.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// The dynamics failed (gimbal lock, degenerate cable).
    #[error("at t = {time:.6} s: {source}")]
    Dynamics {
        /// Simulation time of the failing evaluation [s].
        time: f64,
        /// The cause.
        source: DynamicsError,
    },
    /// A bad argument.
    #[error("{0}")]
    Argument(String),
}

impl PlantError {
    /// The error of the dynamics at `time` [s], as a function of its cause (for `map_err`).
    pub(crate) fn at<E: Into<DynamicsError>>(time: f64) -> impl Fn(E) -> Self + Copy {
        move |e| Self::Dynamics {
            time,
            source: e.into(),
        }
    }
}

/// The plant: true robot, state, held inputs, noise and scratch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    robot: Robot,
    inertial: Inertial,
    time: f64,
    pose: Vector6<f64>,
    pose_dot: Vector6<f64>,
    noise: Noise,
    measured: Measurement,
    cables: CableState,
    /// The measured cable lengths and speeds of the current sample.
    cable_measured: CableMeasurement,
    /// Scratch: the true cable speeds of the current sample.
    #[serde(skip)]
    true_speed: Vec<f64>,
}

/// What the RK4 stages of one step share, computed once per step: the Cholesky factor of
/// the true body inertia ([`inertia_factor`] of the plant's inertial parameters) and the
/// largest platform-anchor radius ([`platform_reach`]) for the domain bound.
pub(crate) struct StepConstants {
    /// The factor of the body inertia.
    pub(crate) chol: Cholesky<f64, U3>,
    /// max_i |b_i| [m].
    pub(crate) reach: f64,
    /// The anchors coordinate by coordinate (`None`: too many cables for it).
    pub(crate) lanes: Option<AnchorLanes>,
}

impl StepConstants {
    /// Of `plant`; a mass matrix that is not positive definite is the error, at `time` [s].
    pub(crate) fn of(plant: &Plant, time: f64) -> Result<Self, PlantError> {
        let chol = inertia_factor(&plant.inertial).map_err(PlantError::at(time))?;
        Ok(Self {
            chol,
            reach: platform_reach(&plant.robot),
            lanes: AnchorLanes::of(&plant.robot),
        })
    }
}

/// What the cable sensors measure: m lengths [m] and m speeds [m/s].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CableMeasurement {
    /// Measured lengths.
    pub length: Vec<f64>,
    /// Measured speeds.
    pub speed: Vec<f64>,
}

/// Integration substeps for a step `h` with at most `max_step` per substep.
pub fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

/// What a step changes in a [`Plant`] ([`Plant::step_state`]): time, state, the noise
/// generator, the measurements (pose and cables) and the cable geometry at the new pose.
#[derive(Debug, Serialize)]
pub struct PlantStepState<'a> {
    time: f64,
    pose: &'a Vector6<f64>,
    pose_dot: &'a Vector6<f64>,
    measured: &'a Measurement,
    cables: &'a CableState,
    cable_measured: &'a CableMeasurement,
}

impl Plant {
    /// The numbers a step ([`Plant::step`]) changes: what the FMI layer walks for
    /// non-finite numbers after fmi2DoStep (the noise generator's state is integers).
    pub fn step_state(&self) -> PlantStepState<'_> {
        PlantStepState {
            time: self.time,
            pose: &self.pose,
            pose_dot: &self.pose_dot,
            measured: &self.measured,
            cables: &self.cables,
            cable_measured: &self.cable_measured,
        }
    }

    /// Copy from `other` what a step changes, reusing the buffers: with `other` a plant of
    /// the same robot (a copy of this one), `self` becomes equal to `other` without an
    /// allocation. The FMU's rollback copy (docs/fmu.md).
    pub fn copy_step_state_from(&mut self, other: &Plant) {
        // every field named: a new one does not compile until it is sorted in here
        let Plant {
            robot: _,    // set at construction
            inertial: _, // set at construction
            time,
            pose,
            pose_dot,
            noise,
            measured,
            cables,
            cable_measured,
            true_speed,
        } = other;
        self.time = *time;
        self.pose = *pose;
        self.pose_dot = *pose_dot;
        self.noise.clone_from(noise);
        self.measured = *measured;
        self.cables.copy_from(cables);
        self.cable_measured
            .length
            .clone_from(&cable_measured.length);
        self.cable_measured.speed.clone_from(&cable_measured.speed);
        self.true_speed.clone_from(true_speed);
    }

    /// A plant of `robot` at rest state (`pose`, `pose_dot`) at time `t0`; draws the noise of
    /// the first sample.
    pub fn new(
        robot: &Robot,
        t0: f64,
        pose: Vector6<f64>,
        pose_dot: Vector6<f64>,
        noise: Noise,
    ) -> Result<Self, PlantError> {
        let mut p = Self {
            robot: robot.clone(),
            inertial: Inertial::of(robot),
            time: t0,
            pose,
            pose_dot,
            noise,
            measured: Measurement::default(),
            cables: CableState::new(robot),
            cable_measured: CableMeasurement {
                length: vec![0.0; robot.cables()],
                speed: vec![0.0; robot.cables()],
            },
            true_speed: vec![0.0; robot.cables()],
        };
        p.cables.update(robot, &pose).map_err(PlantError::at(t0))?;
        crate::kinematics::check_pitch(pose[4]).map_err(PlantError::at(t0))?;
        p.sample();
        Ok(p)
    }

    /// The true robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }
    /// True pose z1.
    pub fn pose(&self) -> &Vector6<f64> {
        &self.pose
    }
    /// True pose_dot z2 (the rates ṗ, ν̇).
    pub fn pose_dot(&self) -> &Vector6<f64> {
        &self.pose_dot
    }
    /// World angular velocity ω = E(ν) ν̇.
    pub fn omega(&self) -> nalgebra::Vector3<f64> {
        let t = twist_from_pose_dot(&self.pose, &self.pose_dot);
        nalgebra::Vector3::new(t[3], t[4], t[5])
    }
    /// The measurement of the current sample (true state plus this sample's noise).
    pub fn measurement(&self) -> &Measurement {
        &self.measured
    }
    /// The cable sensors' measurement of the current sample (true lengths and speeds plus
    /// this sample's cable noise).
    pub fn cable_measurement(&self) -> &CableMeasurement {
        &self.cable_measured
    }
    /// Cable kinematics at the current pose.
    pub fn cables(&self) -> &CableState {
        &self.cables
    }
    /// Cable speeds ρ̇ at the current state.
    pub fn cable_speeds(&self, out: &mut [f64]) {
        let twist = twist_from_pose_dot(&self.pose, &self.pose_dot);
        self.cables.speeds(&twist, out);
    }

    /// Replace the true inertial parameters (e.g. a payload picked up), keeping the state.
    pub fn set_inertial(&mut self, inertial: Inertial) {
        self.inertial = inertial;
    }

    /// The true inertial parameters in use.
    pub fn inertial(&self) -> &Inertial {
        &self.inertial
    }

    /// The measurement noise generator (its deviations and the state of its stream).
    pub fn noise(&self) -> &Noise {
        &self.noise
    }

    /// Set the state (Model Exchange), without drawing noise; refreshes the cable
    /// kinematics. On error (degenerate pose) nothing is changed.
    pub fn set_state(
        &mut self,
        time: f64,
        pose: Vector6<f64>,
        pose_dot: Vector6<f64>,
    ) -> Result<(), PlantError> {
        if let Some(x) = pose_dot.iter().find(|x| !x.is_finite()) {
            return Err(PlantError::Argument(format!("non-finite rate {x}")));
        }
        if let Err(e) = self.cables.update(&self.robot, &pose) {
            let old = self.pose;
            let _ = self.cables.update(&self.robot, &old);
            return Err(PlantError::Dynamics {
                time,
                source: e.into(),
            });
        }
        self.time = time;
        self.pose = pose;
        self.pose_dot = pose_dot;
        Ok(())
    }

    /// Draw the noise of a new sample at the current state.
    pub fn sample(&mut self) {
        let (np, nr) = self.noise.draw();
        self.measured = Measurement {
            pose: self.pose + np,
            pose_dot: self.pose_dot + nr,
        };
        let twist = twist_from_pose_dot(&self.pose, &self.pose_dot);
        self.true_speed.resize(self.cables.cables(), 0.0);
        self.cables.speeds(&twist, &mut self.true_speed);
        let m = &mut self.cable_measured;
        self.noise.draw_cables(
            &self.cables.length,
            &self.true_speed,
            &mut m.length,
            &mut m.speed,
        );
    }

    /// The derivative (ż1, ż2) = (z2, f(z, t_cables, ζ)) at `pose`, `pose_dot`; uses and
    /// refreshes the cable scratch.
    pub fn derivative(
        &mut self,
        time: f64,
        pose: &Vector6<f64>,
        pose_dot: &Vector6<f64>,
        tension: &[f64],
        external: &Vector6<f64>,
    ) -> Result<Vector6<f64>, PlantError> {
        self.cables
            .update(&self.robot, pose)
            .map_err(PlantError::at(time))?;
        self.rhs(time, pose, pose_dot, tension, external)
    }

    /// The right-hand side f(z, t_cables, ζ) of [`Plant::derivative`] without touching the
    /// cable scratch (what the RK4 stages evaluate): the angles' sines and cosines once, the
    /// cable wrench without forming W, the mass-matrix solve by its structure
    /// ([`crate::dynamics::forward`]). Errors on inertial parameters whose mass matrix is not
    /// positive definite, then as the stages do.
    pub fn rhs(
        &self,
        time: f64,
        pose: &Vector6<f64>,
        pose_dot: &Vector6<f64>,
        tension: &[f64],
        external: &Vector6<f64>,
    ) -> Result<Vector6<f64>, PlantError> {
        let fixed = StepConstants::of(self, time)?;
        self.rhs_factored(&fixed, time, pose, pose_dot, tension, external)
    }

    /// [`Plant::rhs`] with the step's constants `fixed` (the factor of the body inertia,
    /// the anchors) already computed.
    pub(crate) fn rhs_factored(
        &self,
        fixed: &StepConstants,
        time: f64,
        pose: &Vector6<f64>,
        pose_dot: &Vector6<f64>,
        tension: &[f64],
        external: &Vector6<f64>,
    ) -> Result<Vector6<f64>, PlantError> {
        let trig = Trig::of(pose);
        let at = (&trig, &trig.rotation(), fixed);
        let (a, _) = self.rhs_at(time, pose, at, pose_dot, tension, external)?;
        Ok(a)
    }

    /// [`Plant::rhs`] with `at` = (the sines and cosines of `pose`'s angles ([`Trig::of`]),
    /// its rotation, the step's constants) already computed; also the shortest
    /// cable length at `pose` [m] (where the domain bound of the substep starts).
    fn rhs_at(
        &self,
        time: f64,
        pose: &Vector6<f64>,
        (trig, rot, fixed): (&Trig, &Matrix3<f64>, &StepConstants),
        pose_dot: &Vector6<f64>,
        tension: &[f64],
        external: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, f64), PlantError> {
        check_finite_pose(pose).map_err(PlantError::at(time))?;
        let (u, shortest) = match &fixed.lanes {
            Some(lanes) => lanes.wrench_shortest(pose, rot, tension),
            None => cable_wrench_shortest(&self.robot, pose, rot, tension),
        }
        .map_err(PlantError::at(time))?;
        let u = u + external;
        let a = pose_ddot_factored(&self.inertial, &fixed.chol, trig, rot, pose_dot, &u)
            .map_err(PlantError::at(time))?;
        Ok((a, shortest))
    }

    /// Advance by `h` with RK4 substeps of at most `max_step`, tensions held, the external
    /// wrench given as a function of time (evaluated at the RK4 stage times). On error the
    /// state is unchanged. Draws the noise of the new sample on success.
    pub fn step(
        &mut self,
        h: f64,
        max_step: f64,
        tension: &[f64],
        external: &dyn Fn(f64) -> Vector6<f64>,
    ) -> Result<(), PlantError> {
        if !(h.is_finite() && h > 0.0 && max_step.is_finite() && max_step > 0.0) {
            return Err(PlantError::Argument(format!(
                "step {h} s and max_step {max_step} s must be finite and > 0"
            )));
        }
        let n = (h / max_step).ceil();
        if n > MAX_SUBSTEPS as f64 {
            return Err(PlantError::Argument(format!(
                "a step of {h} s with max_step {max_step} s would take {n:e} substeps; at most {MAX_SUBSTEPS} are allowed per step"
            )));
        }
        if tension.len() != self.robot.cables() {
            return Err(PlantError::Argument(format!(
                "{} tensions for {} cables",
                tension.len(),
                self.robot.cables()
            )));
        }
        let result = self.integrate(h, max_step, tension, external);
        let (p, v) = match result {
            Ok(pv) => pv,
            Err(e) => {
                // Restore the cable scratch to the (unchanged) state.
                let pose = self.pose;
                let _ = self.cables.update(&self.robot, &pose);
                return Err(e);
            }
        };
        self.pose = p;
        self.pose_dot = v;
        self.time += h;
        self.sample();
        Ok(())
    }

    /// Check a plant restored from elsewhere (e.g. a serialized FMU state) with the rules of
    /// [`Plant::new`]: a valid robot, finite positive inertial parameters, a finite time and
    /// state inside the model's domain (pitch away from gimbal lock, no degenerate cable),
    /// valid noise and a finite measurement.
    pub fn validate(&self) -> Result<(), PlantError> {
        let arg = |m: String| Err(PlantError::Argument(m));
        if let Err(e) = Robot::from_params(&self.robot.to_params(), "plant robot") {
            return arg(e.to_string());
        }
        let i = &self.inertial;
        let inertial_ok = i.mass.is_finite()
            && i.mass > 0.0
            && i.com.iter().chain(i.inertia.iter()).all(|x| x.is_finite())
            && i.gravity.is_finite()
            && i.inertia.symmetric_eigenvalues().min() > 0.0;
        if !inertial_ok {
            return arg(
                "the inertial parameters must be finite, the mass and inertia positive".into(),
            );
        }
        let state = [
            ("time", std::slice::from_ref(&self.time)),
            ("pose", self.pose.as_slice()),
            ("pose_dot", self.pose_dot.as_slice()),
            ("pose_meas", self.measured.pose.as_slice()),
            ("pose_dot_meas", self.measured.pose_dot.as_slice()),
        ];
        for (what, v) in state {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return arg(format!("{what} must be finite, got {x}"));
            }
        }
        self.noise
            .validate()
            .map_err(|e| PlantError::Argument(e.to_string()))?;
        if let Some((what, v)) = self.noise.cables.invalid() {
            return arg(format!("noise {what} must be finite and >= 0, got {v}"));
        }
        let m = self.robot.cables();
        let c = &self.cable_measured;
        if c.length.len() != m || c.speed.len() != m {
            return arg(format!("the cable measurement is not sized for {m} cables"));
        }
        if let Some(x) = c.length.iter().chain(&c.speed).find(|x| !x.is_finite()) {
            return arg(format!("the cable measurement must be finite, got {x}"));
        }
        let mut cables = self.cables.clone();
        cables
            .update(&self.robot, &self.pose)
            .map_err(PlantError::at(self.time))?;
        crate::kinematics::check_pitch(self.pose[4]).map_err(PlantError::at(self.time))?;
        Ok(())
    }

    /// The RK4 substeps of [`Plant::step`]: the new (pose, pose_dot), the cable scratch at
    /// the new pose. `external` is a function of time: a time of the stages met again (the
    /// end of a substep, the start of the next) takes the wrench already evaluated there.
    fn integrate(
        &mut self,
        h: f64,
        max_step: f64,
        tension: &[f64],
        external: &dyn Fn(f64) -> Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>), PlantError> {
        let n = substeps(h, max_step);
        let dt = h / n as f64;
        let t0 = self.time;
        let (mut p, mut v) = (self.pose, self.pose_dot);
        let fixed = StepConstants::of(self, t0)?;
        // the wrench at the end of the last substep, and its time
        let mut end: Option<(f64, Vector6<f64>)> = None;
        for k in 0..n {
            let t = t0 + k as f64 * dt;
            let z1 = match end {
                Some((te, z)) if te == t => z,
                _ => external(t),
            };
            let trig = Trig::of(&p);
            let rot = trig.rotation();
            let (a1, shortest) = self.rhs_at(t, &p, (&trig, &rot, &fixed), &v, tension, &z1)?;
            let (p2, v2) = (p + v * (0.5 * dt), v + a1 * (0.5 * dt));
            let zm = external(t + 0.5 * dt);
            let domain = |b: &Vector6<f64>| {
                stays_in_domain(&self.robot, t, &p, b, Some((shortest, fixed.reach)))
            };
            domain(&p2)?;
            let a2 = self.rhs_factored(&fixed, t + 0.5 * dt, &p2, &v2, tension, &zm)?;
            let (p3, v3) = (p + v2 * (0.5 * dt), v + a2 * (0.5 * dt));
            domain(&p3)?;
            let a3 = self.rhs_factored(&fixed, t + 0.5 * dt, &p3, &v3, tension, &zm)?;
            let (p4, v4) = (p + v3 * dt, v + a3 * dt);
            domain(&p4)?;
            let z4 = external(t + dt);
            end = Some((t + dt, z4));
            let a4 = self.rhs_factored(&fixed, t + dt, &p4, &v4, tension, &z4)?;
            let p_new = p + (v + (v2 + v3) * 2.0 + v4) * (dt / 6.0);
            domain(&p_new)?;
            p = p_new;
            v += (a1 + (a2 + a3) * 2.0 + a4) * (dt / 6.0);
        }
        if let Some(x) = p.iter().chain(v.iter()).find(|x| !x.is_finite()) {
            return Err(PlantError::Argument(format!(
                "the state became non-finite ({x}) at t = {:.6} s",
                t0 + h
            )));
        }
        self.cables
            .update(&self.robot, &p)
            .map_err(PlantError::at(t0 + h))?;
        Ok((p, v))
    }
}

/// The domain check between two poses of one RK4 substep (from its start to a stage or
/// its end), so that a step cannot jump over the part of the state space the model
/// excludes: on the straight path from `a` to `b`, the pitch must not enter the gimbal band
/// |cos θ| < [`GIMBAL_LOCK_COS`](crate::kinematics::GIMBAL_LOCK_COS) and no cable vector
/// a_i − p − R b_i (interpolated linearly) may come closer to zero length than
/// [`MIN_CABLE_LENGTH`](crate::kinematics::MIN_CABLE_LENGTH). The poses themselves are
/// checked by [`CableState::update`] in [`Plant::derivative`].
///
/// `bound` = (the shortest cable length at `a`, the largest platform-anchor radius |b_i|)
/// lets the check accept without looking at each cable when no cable can come near zero
/// length: |l_i(b) − l_i(a)| ≤ |p_b − p_a| + ‖R_b − R_a‖ |b_i|, and for R = R_z R_y R_x
/// ‖R_b − R_a‖ ≤ |Δφ| + |Δθ| + |Δψ| (each factor's change has norm 2|sin(Δ/2)|), so the
/// segment from l_i(a) to l_i(b) stays at least |l_i(a)| minus that far from zero. When that
/// bound is not clear by a factor of two the cables are checked one by one, as without it:
/// the bound only saves work, it never accepts what the cable-by-cable check refuses.
///
/// The common case (the pitch clear of the band, the bound clear) is decided inline; the
/// rest by [`stays_in_domain_checked`], which decides the common case the same way.
#[inline]
pub(crate) fn stays_in_domain(
    robot: &Robot,
    time: f64,
    a: &Vector6<f64>,
    b: &Vector6<f64>,
    bound: Option<(f64, f64)>,
) -> Result<(), PlantError> {
    if let Some((shortest, reach)) = bound {
        let (lo, hi) = (a[4].min(b[4]), a[4].max(b[4]));
        if lo > -PITCH_CLEAR
            && hi < PITCH_CLEAR
            && shortest - moved(a, b, reach) > 2.0 * crate::kinematics::MIN_CABLE_LENGTH
        {
            return Ok(());
        }
    }
    stays_in_domain_checked(robot, time, a, b, bound)
}

/// Inside |θ| < π/2 − 0.01 rad, |cos θ| > sin 0.01 ≈ 1e-2 and no band centre lies between
/// two such pitches: nothing to compute there (and NaN fails the test).
const PITCH_CLEAR: f64 = std::f64::consts::FRAC_PI_2 - 1e-2;
const _: () = assert!(
    crate::kinematics::GIMBAL_LOCK_COS < 9e-3,
    "PITCH_CLEAR assumes a narrower band"
);

/// How far a cable end can move from pose `a` to pose `b` at most, |p_b − p_a| +
/// (|Δφ| + |Δθ| + |Δψ|) `reach` [m] ([`stays_in_domain`]).
#[inline]
fn moved(a: &Vector6<f64>, b: &Vector6<f64>, reach: f64) -> f64 {
    let d = b - a;
    d.fixed_rows::<3>(0).norm() + (d[3].abs() + d[4].abs() + d[5].abs()) * reach
}

/// [`stays_in_domain`], every case.
#[inline(never)]
fn stays_in_domain_checked(
    robot: &Robot,
    time: f64,
    a: &Vector6<f64>,
    b: &Vector6<f64>,
    bound: Option<(f64, f64)>,
) -> Result<(), PlantError> {
    use crate::kinematics::{check_pitch, rotation, KinematicsError, MIN_CABLE_LENGTH};
    use std::f64::consts::{FRAC_PI_2, PI};
    let err = PlantError::at::<KinematicsError>(time);
    let (lo, hi) = (a[4].min(b[4]), a[4].max(b[4]));
    if !(lo > -PITCH_CLEAR && hi < PITCH_CLEAR) {
        check_pitch(lo).map_err(err)?;
        check_pitch(hi).map_err(err)?;
        // the first θ = π/2 + kπ at or above lo
        let centre = FRAC_PI_2 + ((lo - FRAC_PI_2) / PI).ceil() * PI;
        if centre <= hi {
            return Err(err(KinematicsError::GimbalLock { theta: centre }));
        }
    }
    if let Some((shortest, reach)) = bound {
        if shortest - moved(a, b, reach) > 2.0 * MIN_CABLE_LENGTH {
            return Ok(());
        }
    }
    let (ra, rb) = (rotation(a[3], a[4], a[5]), rotation(b[3], b[4], b[5]));
    let (pa, pb) = (a.fixed_rows::<3>(0), b.fixed_rows::<3>(0));
    for i in 0..robot.cables() {
        let la = robot.world_anchors[i] - pa - ra * robot.platform_anchors[i];
        let d = robot.world_anchors[i] - pb - rb * robot.platform_anchors[i] - la;
        let s = if d.norm_squared() > 0.0 {
            (-la.dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let closest = (la + d * s).norm();
        if closest < MIN_CABLE_LENGTH {
            return Err(err(KinematicsError::DegenerateCable {
                cable: i + 1,
                length: closest,
            }));
        }
    }
    Ok(())
}

/// The largest platform-anchor radius max_i |b_i| [m] (how far a rotation moves an anchor).
fn platform_reach(robot: &Robot) -> f64 {
    robot
        .platform_anchors
        .iter()
        .map(|b| b.norm())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// [`Plant::copy_step_state_from`] copies all a step changes: a copy of the plant before
    /// the steps becomes equal to the plant after them, and back.
    #[test]
    fn the_step_state_copy_is_all_a_step_changes() {
        let robot = Robot::paper(50.0, 40.0);
        let pose = Vector6::new(0.1, -0.2, 1.4, 0.02, -0.03, 0.05);
        let noise = Noise::new(3, [1e-4; 6], [1e-3; 6]);
        let mut p = Plant::new(&robot, 0.0, pose, Vector6::zeros(), noise).unwrap();
        let before = p.clone();
        let tension = vec![350.0; robot.cables()];
        for _ in 0..20 {
            p.step(1e-3, 1e-4, &tension, &|_| Vector6::zeros()).unwrap();
        }
        assert_ne!(p, before);
        let mut copy = before.clone();
        copy.copy_step_state_from(&p);
        assert_eq!(copy, p, "a field a step changes is not copied");
        p.copy_step_state_from(&before);
        assert_eq!(p, before, "the copy back is not the state before");
    }

    /// The bound of [`stays_in_domain`] only saves work: over random pairs of poses, near
    /// the anchors and the gimbal band included, it accepts and refuses exactly what the
    /// cable-by-cable check does.
    #[test]
    fn the_domain_bound_decides_as_the_cable_by_cable_check() {
        let robot = Robot::paper(50.0, 40.0);
        let reach = platform_reach(&robot);
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
        let (mut refused, mut fast) = (0, 0);
        for k in 0..20_000 {
            let mut a = Vector6::zeros();
            for j in 0..6 {
                a[j] = rng.random_range(-1.0..1.0) * if j < 3 { 6.0 } else { 1.6 };
            }
            if k % 4 == 0 {
                // start at a world anchor's foot: some cable is short
                let w = robot.world_anchors[k % robot.cables()];
                let r = crate::kinematics::rotation(a[3], a[4], a[5]);
                let q = w - r * robot.platform_anchors[k % robot.cables()];
                a.fixed_rows_mut::<3>(0).copy_from(&q);
                a[0] += rng.random_range(-1e-3..1e-3);
            }
            let scale = 10f64.powf(rng.random_range(-6.0..0.5));
            let mut b = a;
            for j in 0..6 {
                b[j] += rng.random_range(-1.0..1.0) * scale;
            }
            let ra = crate::kinematics::rotation(a[3], a[4], a[5]);
            let tension = vec![1.0; robot.cables()];
            let shortest = crate::kinematics::cable_wrench_shortest(&robot, &a, &ra, &tension)
                .map_or(f64::NAN, |(_, s)| s);
            let with = stays_in_domain(&robot, 0.0, &a, &b, Some((shortest, reach)));
            let without = stays_in_domain(&robot, 0.0, &a, &b, None);
            assert_eq!(with.is_ok(), without.is_ok(), "a = {a:?}, b = {b:?}");
            refused += usize::from(without.is_err());
            fast += usize::from(
                shortest - moved(&a, &b, reach) > 2.0 * crate::kinematics::MIN_CABLE_LENGTH,
            );
        }
        // both branches exercised
        assert!(
            refused > 100 && fast > 1000,
            "refused {refused}, fast {fast}"
        );
    }
}
