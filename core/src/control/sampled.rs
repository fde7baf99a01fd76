//! A sampled controller on its own time grid: [`Controller::command`] and
//! [`Controller::advance`] driven by communication steps of any length, as a digital
//! controller inside a continuous-time simulation runs.
//!
//! The grid is t_k = t_0 + k·Te. At each communication point t the master hands the inputs
//! (measurement and reference) and may read the outputs; a step from t to t + h then covers
//! the grid points in [t, t + h):
//!
//! - one at t itself (t is on the grid): its command is computed from the inputs just set
//!   (direct feedthrough: the outputs read at t already are u_k);
//! - those strictly inside (t, t + h): taken in order from the inputs held since t;
//! - one at t + h is not taken: it waits for the inputs of the next communication point.
//!
//! Between grid points the outputs hold the last command (zero-order hold). A communication
//! point counts as on the grid when it is within [`grid_tolerance`] of a grid point (the
//! usual floating-point drift of t + h). A step refuses to take more than
//! [`MAX_SAMPLES_PER_STEP`] samples, so every call does bounded work; a failed step changes
//! nothing.
//!
//! ```text
//! grid        t0        t0+Te       t0+2Te      t0+3Te
//!             |           |           |           |
//! comm. pts   *     *     *     *           *     *
//! outputs     u0---u0---->u1---u1---------->u2-u3 ... (u2 taken inside the step, u3 at *)
//! ```

use serde::{Deserialize, Serialize};

use super::{Command, ControlError, Controller, Gains, Law, Measurement, SampleState};
use crate::reference::RefPoint;
use crate::robot::Robot;

/// The relative tolerance of "a communication point is on the grid": |t − t_k| within
/// `GRID_TOLERANCE · max(|t|, Te)` (at most Te / 4), see [`grid_tolerance`].
pub const GRID_TOLERANCE: f64 = 1e-9;

/// The most samples one communication step may take; a longer step is refused (nothing
/// changes), so a call never runs unbounded. At Te = 1 ms this is a step of 100 s. A sample
/// costs about 0.5 µs when the tensions are feasible and at most about 40 µs when nothing
/// is (a measurement far outside the workspace: the saturation's line search and the
/// solver's fallback; `cargo bench --bench hot_paths`), so one call takes at most a few
/// seconds (10^6, the bound before, allowed steps of over half a minute).
pub const MAX_SAMPLES_PER_STEP: u64 = 100_000;

/// The smallest sampling period accepted [s] (declared as the `min` of `sample_period`):
/// the grid arithmetic's floor; with it the longest step accepted is 0.1 ms.
pub const MIN_SAMPLE_PERIOD: f64 = 1e-9;

/// The tolerance within which time `t` counts as the grid point it is closest to:
/// `GRID_TOLERANCE · max(|t|, Te)`, at most `Te / 4` (so a time is near one grid point at most).
#[inline]
pub fn grid_tolerance(t: f64, te: f64) -> f64 {
    (GRID_TOLERANCE * t.abs().max(te)).min(0.25 * te)
}

/// Errors of a sampled step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampledError {
    /// A command failed (the step changed nothing).
    #[error("control step: {0}")]
    Control(#[from] ControlError),
    /// The call was refused before anything was done (bad step, too many samples, bad
    /// configuration or state).
    #[error("{0}")]
    Refused(String),
}

/// The inputs of one command, compared bit for bit to know whether a command is current.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Inputs {
    meas: Measurement,
    reference: RefPoint,
}

impl Inputs {
    fn same(&self, other: &Inputs) -> bool {
        // bit for bit, array by array (this runs at every value of an fmi2GetReal of the
        // FMU: a plain loop per array, no chained iterator)
        fn bits_eq(a: &[f64], b: &[f64]) -> bool {
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        }
        let (m, n) = (&self.meas, &other.meas);
        let (r, q) = (&self.reference, &other.reference);
        bits_eq(m.pose.as_slice(), n.pose.as_slice())
            && bits_eq(m.pose_dot.as_slice(), n.pose_dot.as_slice())
            && bits_eq(r.pose.as_slice(), q.pose.as_slice())
            && bits_eq(r.pose_dot.as_slice(), q.pose_dot.as_slice())
            && bits_eq(r.accel.as_slice(), q.accel.as_slice())
    }
}

/// A [`Controller`] sampled on its own grid t_k = t0 + k·Te (see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampledController {
    controller: Controller,
    t0: f64,
    /// The current communication point.
    time: f64,
    /// Index of the next grid point whose sample has not been taken (advanced) yet.
    next: u64,
    /// The inputs the open sample's command was computed from (None: not computed yet).
    computed: Option<Inputs>,
}

/// What a step changes in a [`SampledController`] ([`SampledController::step_state`]):
/// the time, the grid position, the inputs of the open sample and the controller's
/// [`SampleState`].
#[derive(Debug, Serialize)]
pub struct StepState<'a> {
    time: f64,
    computed: Option<&'a Inputs>,
    controller: SampleState<'a>,
}

impl StepState<'_> {
    /// Hand every `f64` of the step state to `f`, as slices, in serialization order: the
    /// numbers its serialization holds, without serde.
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        let StepState {
            time,
            computed,
            controller,
        } = self;
        f(&[*time]);
        if let Some(Inputs { meas, reference }) = computed {
            let Measurement { pose, pose_dot } = meas;
            f(pose.as_slice());
            f(pose_dot.as_slice());
            let RefPoint {
                pose,
                pose_dot,
                accel,
            } = reference;
            f(pose.as_slice());
            f(pose_dot.as_slice());
            f(accel.as_slice());
        }
        controller.visit_numbers(f);
    }

    /// Whether every number of the step state is finite ([`StepState::visit_numbers`]).
    pub fn is_finite(&self) -> bool {
        // no early exit: a branch-free pass over the few hundred numbers; x · 0 is ±0 for a
        // finite x and NaN for an infinity or a NaN, and a NaN stays in the sum
        // (four lanes, so that the long slices go by vectors)
        let mut lanes = [0.0f64; 4];
        self.visit_numbers(&mut |s| {
            let chunks = s.chunks_exact(4);
            for (j, x) in chunks.remainder().iter().enumerate() {
                lanes[j] += x * 0.0;
            }
            for c in chunks {
                for j in 0..4 {
                    lanes[j] += c[j] * 0.0;
                }
            }
        });
        lanes.iter().sum::<f64>() == 0.0
    }
}

impl SampledController {
    /// The part a step ([`SampledController::step`], [`SampledController::outputs`])
    /// changes: what the FMI layer walks for non-finite numbers after fmi2DoStep.
    pub fn step_state(&self) -> StepState<'_> {
        StepState {
            time: self.time,
            computed: self.computed.as_ref(),
            controller: self.controller.sample_state(),
        }
    }

    /// Copy from `other` what a step changes, reusing the buffers: with `other` a controller
    /// of the same robot, law, gains and grid (a copy of this one), `self` becomes equal to
    /// `other` without an allocation ([`Controller::copy_sample_state_from`]).
    pub fn copy_step_state_from(&mut self, other: &SampledController) {
        self.copy_with(other, Controller::copy_sample_state_from);
    }

    /// Whether [`SampledController::step`] from `t` by `h` with these inputs would only
    /// advance past the open sample, its command already computed from these very inputs
    /// (one sample taken, nothing computed): then the step changes only what
    /// [`SampledController::copy_advance_state_from`] copies.
    pub fn step_only_advances(
        &self,
        t: f64,
        h: f64,
        meas: &Measurement,
        reference: &RefPoint,
    ) -> bool {
        let inputs = Inputs {
            meas: *meas,
            reference: *reference,
        };
        h.is_finite()
            && h > 0.0
            && t.is_finite()
            && self.on_grid()
            && self.computed.is_some_and(|c| c.same(&inputs))
            && self
                .samples_before(t + h)
                .is_ok_and(|stop| stop == self.next + 1)
    }

    /// Copy from `other` what a step that only advances
    /// ([`SampledController::step_only_advances`]) changes: the time, the grid position, the
    /// open sample's inputs and what [`Controller::copy_advance_state_from`] copies.
    pub fn copy_advance_state_from(&mut self, other: &SampledController) {
        self.copy_with(other, Controller::copy_advance_state_from);
    }

    /// Copy the time, the grid position and the open sample's inputs from `other`, and its
    /// controller's state by `copy`.
    fn copy_with(&mut self, other: &SampledController, copy: fn(&mut Controller, &Controller)) {
        // every field named: a new one does not compile until it is sorted in here
        let SampledController {
            controller,
            t0: _, // set at construction
            time,
            next,
            computed,
        } = other;
        copy(&mut self.controller, controller);
        self.time = *time;
        self.next = *next;
        self.computed = *computed;
    }

    /// `controller` sampled from `t0` on (the first sample is at t0, the current time).
    /// Refuses a non-finite `t0` and a sampling period below [`MIN_SAMPLE_PERIOD`].
    pub fn new(controller: Controller, t0: f64) -> Result<Self, SampledError> {
        check_period(controller.sample_period())?;
        if !t0.is_finite() {
            return Err(SampledError::Refused(format!(
                "start time must be finite, got {t0}"
            )));
        }
        Ok(Self {
            controller,
            t0,
            time: t0,
            next: 0,
            computed: None,
        })
    }

    /// A [`Controller::new`] of `law` sampled at `te` from `t0` on; the sampling period is
    /// checked first (finite, >= [`MIN_SAMPLE_PERIOD`]).
    pub fn build(
        law: Law,
        robot: &Robot,
        gains: &Gains,
        te: f64,
        t0: f64,
    ) -> Result<Self, SampledError> {
        check_period(te)?;
        Self::new(Controller::new(law, robot, gains, te)?, t0)
    }

    /// The controller.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }
    /// The sampling period Te [s].
    #[inline]
    pub fn sample_period(&self) -> f64 {
        self.controller.sample_period()
    }
    /// The first grid point t0 [s].
    pub fn start_time(&self) -> f64 {
        self.t0
    }
    /// The current communication point [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The grid point t_k = t0 + k·Te.
    #[inline]
    pub fn grid_time(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.sample_period()
    }

    /// Is the current communication point on the grid point of the next sample (its
    /// command then follows the inputs: direct feedthrough)?
    #[inline]
    pub fn on_grid(&self) -> bool {
        let te = self.sample_period();
        (self.grid_time(self.next) - self.time).abs() <= grid_tolerance(self.time, te)
    }

    /// The index of the sample whose command the outputs show now: the open one on the
    /// grid, else the last one taken.
    pub fn sample_index(&self) -> u64 {
        if self.on_grid() {
            self.next
        } else {
            self.next.saturating_sub(1)
        }
    }

    /// The time of the sample whose command the outputs show now (a grid point, exactly
    /// `t0 + k·Te`).
    pub fn sample_time(&self) -> f64 {
        self.grid_time(self.sample_index())
    }

    /// The number of samples whose commands were computed up to now, the one shown
    /// included (`sample_index() + 1`).
    pub fn sample_count(&self) -> u64 {
        self.sample_index() + 1
    }

    /// The outputs at the current communication point for the inputs just set: on the grid,
    /// the command of this sample from these inputs (computed once per inputs); between
    /// grid points, the last command (held).
    pub fn outputs(
        &mut self,
        meas: &Measurement,
        reference: &RefPoint,
    ) -> Result<&Command, SampledError> {
        if self.on_grid() {
            self.compute(meas, reference)?;
        }
        Ok(self.controller.last())
    }

    /// The last command (what [`SampledController::outputs`] shows between grid points).
    #[inline]
    pub fn last(&self) -> &Command {
        self.controller.last()
    }

    fn compute(&mut self, meas: &Measurement, reference: &RefPoint) -> Result<(), SampledError> {
        let inputs = Inputs {
            meas: *meas,
            reference: *reference,
        };
        if !self.computed.is_some_and(|c| c.same(&inputs)) {
            self.controller.command(meas, reference)?;
            self.computed = Some(inputs);
        }
        Ok(())
    }

    /// The index of the first grid point at or after `end` (within the tolerance): the
    /// samples a step to `end` takes are `next..samples_before(end)`.
    fn samples_before(&self, end: f64) -> Result<u64, SampledError> {
        let te = self.sample_period();
        let limit = end - grid_tolerance(end, te);
        let k = ((limit - self.t0) / te).ceil();
        if !(k.is_finite() && k - (self.next as f64) <= MAX_SAMPLES_PER_STEP as f64 + 1.0) {
            return Err(SampledError::Refused(format!(
                "a communication step to t = {end} s would take about {} samples of sample_period {te} s from t = {} s; at most {MAX_SAMPLES_PER_STEP} are allowed per step; nothing was done",
                (k - self.next as f64).max(0.0),
                self.time
            )));
        }
        let mut k = k.max(self.next as f64) as u64;
        // ceil of a rounded quotient can be one off: settle on the grid times themselves
        while k > self.next && self.grid_time(k - 1) >= limit {
            k -= 1;
        }
        while self.grid_time(k) < limit {
            k += 1;
        }
        Ok(k)
    }

    /// Step from the communication point `t` (the current time) by `h` > 0 with the inputs
    /// set at `t`: take every sample of the grid in [t, t + h) (see the module
    /// documentation). On error nothing changes.
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        meas: &Measurement,
        reference: &RefPoint,
    ) -> Result<(), SampledError> {
        if !(h.is_finite() && h > 0.0 && t.is_finite()) {
            return Err(SampledError::Refused(format!(
                "communication point {t} s and step {h} s must be finite, the step > 0; nothing was done"
            )));
        }
        let end = t + h;
        let stop = self.samples_before(end)?;
        let taken = stop - self.next;
        if taken > MAX_SAMPLES_PER_STEP {
            return Err(SampledError::Refused(format!(
                "a communication step of {h} s would take {taken} samples of sample_period {} s; at most {MAX_SAMPLES_PER_STEP} are allowed per step; nothing was done",
                self.sample_period()
            )));
        }
        // Several samples: keep the state to restore if one fails (one sample changes
        // nothing when its command fails).
        let saved = (taken > 1).then(|| self.clone());
        let first_open = self.on_grid();
        for k in self.next..stop {
            let r = if k == self.next && first_open {
                self.compute(meas, reference)
            } else {
                self.controller
                    .command(meas, reference)
                    .map(|_| ())
                    .map_err(SampledError::from)
            };
            if let Err(e) = r {
                if let Some(s) = saved {
                    *self = s;
                }
                return Err(e);
            }
            self.controller.advance();
            self.computed = None;
            self.next = k + 1;
        }
        self.time = end;
        Ok(())
    }

    /// Check a state restored from elsewhere (e.g. a serialized FMU state) with the rules
    /// of construction: the controller ([`Controller::validate`]), the sampling period,
    /// finite times, and a next sample within one period of the current time.
    pub fn validate(&self) -> Result<(), SampledError> {
        self.controller.validate()?;
        check_period(self.sample_period())?;
        let te = self.sample_period();
        if !(self.t0.is_finite() && self.time.is_finite() && self.time >= self.t0) {
            return Err(SampledError::Refused(format!(
                "the sample grid starts at {} s and the time is {} s: both must be finite, the time not before the start",
                self.t0, self.time
            )));
        }
        let tn = self.grid_time(self.next);
        let tol = grid_tolerance(self.time, te);
        if !(tn >= self.time - 2.0 * tol && tn <= self.time + te + tol) {
            return Err(SampledError::Refused(format!(
                "the next sample (t = {tn} s) is not within one sample_period {te} s of the time {} s",
                self.time
            )));
        }
        Ok(())
    }
}

fn check_period(te: f64) -> Result<(), SampledError> {
    if te.is_finite() && te >= MIN_SAMPLE_PERIOD {
        Ok(())
    } else {
        Err(SampledError::Refused(format!(
            "sample_period: must be finite and >= {MIN_SAMPLE_PERIOD:e} s (a step of 1 ms would take more than {MAX_SAMPLES_PER_STEP} samples), got {te}"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::Trajectory;

    const TE: f64 = 1e-3;

    fn controller() -> Controller {
        controller_at(TE)
    }

    /// The ASTC+FF on the paper robot (50 kg) with the default gains, sampled every `te` [s].
    fn controller_at(te: f64) -> Controller {
        Controller::new(
            Law::AstcFf,
            &Robot::paper(50.0, 50.0),
            &Gains::default(),
            te,
        )
        .unwrap()
    }

    /// `law` on the paper robot (50 kg) with the default gains, sampled every [`TE`] from
    /// 0 s.
    fn sampled_of(law: Law) -> SampledController {
        let c = Controller::new(law, &Robot::paper(50.0, 50.0), &Gains::default(), TE).unwrap();
        SampledController::new(c, 0.0).unwrap()
    }

    /// The inputs at time t: the paper reference and a measurement off it by a smooth error.
    fn inputs(t: f64) -> (Measurement, RefPoint) {
        let r = Trajectory::paper().eval(t);
        let mut m = Measurement {
            pose: r.pose,
            pose_dot: r.pose_dot,
        };
        m.pose[0] += 1e-3 * (7.0 * t).sin();
        m.pose_dot[1] += 2e-3 * (3.0 * t).cos();
        (m, r)
    }

    /// [`inputs`] at time t of sample k, far off the reference at samples 10..20 (a demand
    /// beyond the cables' limits).
    fn inputs_of_sample(t: f64, k: usize) -> (Measurement, RefPoint) {
        let (mut m, r) = inputs(t);
        if (10..20).contains(&k) {
            m.pose[2] -= 0.8;
            m.pose_dot[0] += 3.0;
        }
        (m, r)
    }

    /// The `f64`s of a step state's serialization, in order: the number tokens of its JSON
    /// text (fields in declaration order) that are floats (serde_json writes an `f64` with
    /// a `.` or an exponent, an integer without).
    fn serialized_numbers(state: &StepState<'_>) -> Vec<f64> {
        let text = serde_json::to_string(state).unwrap();
        let (mut out, mut token, mut in_string) = (Vec::new(), String::new(), false);
        for ch in text.chars().chain([' ']) {
            if ch == '"' {
                in_string = !in_string;
            }
            let starts = ch.is_ascii_digit() || ch == '-';
            if !in_string && (starts || (!token.is_empty() && "+.eE".contains(ch))) {
                token.push(ch);
                continue;
            }
            if token.contains(['.', 'e', 'E']) {
                out.push(token.parse::<f64>().unwrap());
            }
            token.clear();
        }
        out
    }

    /// [`StepState::visit_numbers`] hands out exactly the numbers of the step state's
    /// serialization (what the FMI layer's serde walk checked), in the same order, bit for
    /// bit, for every law, before the first sample, with a sample computed and not, and
    /// after infeasible samples; [`StepState::is_finite`] finds a non-finite number.
    #[test]
    fn the_step_state_numbers_are_those_of_its_serialization() {
        for law in Law::ALL {
            let mut s = sampled_of(law);
            let mut t = 0.0;
            for k in 0..30 {
                let (m, r) = inputs_of_sample(t, k);
                if k % 3 != 2 {
                    s.outputs(&m, &r).unwrap();
                }
                let state = s.step_state();
                let mut visited = Vec::new();
                state.visit_numbers(&mut |x| visited.extend_from_slice(x));
                let serialized = serialized_numbers(&state);
                assert!(visited.len() > 100, "{law:?}: {} numbers", visited.len());
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&visited), bits(&serialized), "{law:?}, sample {k}");
                assert!(state.is_finite());
                s.step(t, TE, &m, &r).unwrap();
                t = s.time();
            }
            // a non-finite number in the state is found
            let (m, mut r) = inputs(t);
            r.accel[4] = f64::NAN;
            let mut c = s.clone();
            c.computed = Some(Inputs {
                meas: m,
                reference: r,
            });
            assert!(!c.step_state().is_finite(), "{law:?}");
        }
    }

    /// A step that [`SampledController::step_only_advances`] says only advances changes only
    /// what [`SampledController::copy_advance_state_from`] copies: a copy of the controller
    /// before it becomes equal to the controller after it, and back, for every law, through
    /// infeasible samples; a step over two samples, a step without the sample computed and
    /// one with other inputs do not only advance.
    #[test]
    fn a_step_that_only_advances_changes_only_the_advance_state() {
        for law in Law::ALL {
            let mut s = sampled_of(law);
            let mut t = 0.0;
            let mut advanced = 0;
            for k in 0..30 {
                let (m, r) = inputs_of_sample(t, k);
                if k % 4 == 3 {
                    // not computed: the step computes the command
                    assert!(!s.step_only_advances(t, TE, &m, &r), "{law:?}, sample {k}");
                    s.step(t, TE, &m, &r).unwrap();
                    t = s.time();
                    continue;
                }
                s.outputs(&m, &r).unwrap();
                assert!(
                    !s.step_only_advances(t, 2.0 * TE, &m, &r),
                    "{law:?}: two samples"
                );
                let mut other = m;
                other.pose[0] += 1e-9;
                assert!(
                    !s.step_only_advances(t, TE, &other, &r),
                    "{law:?}: other inputs"
                );
                assert!(s.step_only_advances(t, TE, &m, &r), "{law:?}, sample {k}");
                let before = s.clone();
                s.step(t, TE, &m, &r).unwrap();
                let mut copy = before.clone();
                copy.copy_advance_state_from(&s);
                assert_eq!(
                    copy, s,
                    "{law:?}, sample {k}: a field the step changed is not copied"
                );
                let mut back = s.clone();
                back.copy_advance_state_from(&before);
                assert_eq!(
                    back, before,
                    "{law:?}, sample {k}: the copy back is not the state before"
                );
                advanced += 1;
                t = s.time();
            }
            assert!(advanced > 15, "{law:?}");
        }
    }

    /// [`SampledController::copy_step_state_from`] copies all a step changes: a copy of the
    /// controller before the steps becomes equal to the controller after them, and back,
    /// for every law, through samples whose demand is infeasible (saturation, the guard's
    /// counters) and feasible again.
    #[test]
    fn the_step_state_copy_is_all_a_step_changes() {
        for law in Law::ALL {
            let mut s = sampled_of(law);
            let before = s.clone();
            let mut t = 0.0;
            for k in 0..40 {
                let (mut m, r) = inputs(t);
                if (10..25).contains(&k) {
                    // far off the reference: a demand beyond the cables' limits
                    m.pose[2] -= 0.8;
                    m.pose_dot[0] += 3.0;
                }
                s.outputs(&m, &r).unwrap();
                s.step(t, if k % 7 == 3 { 2.5 * TE } else { TE }, &m, &r)
                    .unwrap();
                t = s.time();
            }
            assert_ne!(s, before, "{law:?}: the steps changed nothing");
            let mut copy = before.clone();
            copy.copy_step_state_from(&s);
            assert_eq!(copy, s, "{law:?}: a field a step changes is not copied");
            s.copy_step_state_from(&before);
            assert_eq!(s, before, "{law:?}: the copy back is not the state before");
        }
    }

    /// A step sequence run as a master would: at each communication point set the inputs,
    /// read the outputs, step. Returns (time, tensions, sample_time, sample_count) at each
    /// communication point.
    fn run(steps: &[f64]) -> Vec<(f64, Vec<f64>, f64, u64)> {
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let mut t = 0.0;
        let mut out = Vec::new();
        for &h in steps {
            let (m, r) = inputs(t);
            let u = s.outputs(&m, &r).unwrap().tension.clone();
            out.push((t, u, s.sample_time(), s.sample_count()));
            s.step(t, h, &m, &r).unwrap();
            t += h;
        }
        let (m, r) = inputs(t);
        let u = s.outputs(&m, &r).unwrap().tension.clone();
        out.push((t, u, s.sample_time(), s.sample_count()));
        out
    }

    /// Today's loop: command from the inputs at `times[k]`, advance, one sample per step.
    fn reference_loop_at(times: &[f64]) -> Vec<Vec<f64>> {
        let mut c = controller();
        times
            .iter()
            .map(|&t| {
                let (m, r) = inputs(t);
                let u = c.command(&m, &r).unwrap().tension.clone();
                c.advance();
                u
            })
            .collect()
    }

    fn reference_loop(n: usize) -> Vec<Vec<f64>> {
        let times: Vec<f64> = (0..=n).map(|k| k as f64 * TE).collect();
        reference_loop_at(&times)
    }

    #[test]
    fn steps_on_the_grid_are_the_plain_loop_bit_for_bit() {
        let steps = vec![TE; 50];
        // the master's time t += h drifts off k·Te; the grid tolerance absorbs it
        let got = run(&steps);
        let times: Vec<f64> = got.iter().map(|g| g.0).collect();
        assert_ne!(times[34], 34.0 * TE, "the master's time drifts");
        let want = reference_loop_at(&times);
        for (k, (t, u, ts, n)) in got.iter().enumerate() {
            assert_eq!(u, &want[k], "sample {k} at t = {t}");
            assert_eq!(ts.to_bits(), (k as f64 * TE).to_bits());
            assert_eq!(*n, k as u64 + 1);
        }
    }

    #[test]
    fn half_steps_hold_between_samples_and_sample_on_the_grid() {
        // 0.5 ms steps with the inputs of each grid point held over the half step: the
        // commands at the grid points equal the 1 ms loop bit for bit.
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let want = reference_loop(20);
        let mut last = Vec::new();
        for j in 0..40 {
            let t = j as f64 * 0.5 * TE;
            let k = j / 2;
            let (m, r) = inputs(k as f64 * TE);
            let u = s.outputs(&m, &r).unwrap().tension.clone();
            if j % 2 == 0 {
                assert_eq!(u, want[k], "grid point {k}");
                assert!(s.on_grid());
            } else {
                assert_eq!(u, last, "held over the half step at t = {t}");
                assert!(!s.on_grid());
            }
            assert_eq!(s.sample_time(), k as f64 * TE);
            assert_eq!(s.sample_count(), k as u64 + 1);
            last = u;
            s.step(t, 0.5 * TE, &m, &r).unwrap();
        }
    }

    #[test]
    fn irregular_steps_take_every_grid_point_once_in_order() {
        let pattern = [0.3e-3, 0.7e-3, 1.0e-3, 1.5e-3, 2.5e-3, 0.25e-3];
        let steps: Vec<f64> = pattern.iter().cycle().take(60).copied().collect();
        let got = run(&steps);
        for (t, _, ts, n) in &got {
            // the sample shown is the last grid point at or before t (within the tolerance)
            let k = ((t / TE) + 1e-6).floor();
            assert_eq!(*ts, k * TE, "t = {t}");
            assert_eq!(*n, k as u64 + 1, "t = {t}");
        }
        // off-grid points hold the previous command
        for w in got.windows(2) {
            let (ta, ua, _, na) = &w[0];
            let (tb, ub, _, nb) = &w[1];
            if na == nb {
                assert_eq!(ua, ub, "held from {ta} to {tb}");
            }
        }
    }

    #[test]
    fn samples_inside_a_step_use_the_held_inputs() {
        // one step of 3 Te from 0: samples 0, 1, 2 from the inputs at 0, sample 3 waits.
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let (m, r) = inputs(0.0);
        s.step(0.0, 3.0 * TE, &m, &r).unwrap();
        let mut c = controller();
        for _ in 0..3 {
            c.command(&m, &r).unwrap();
            c.advance();
        }
        assert!(s.on_grid());
        assert_eq!(s.sample_count(), 4);
        let (m3, r3) = inputs(3.0 * TE);
        assert_eq!(
            s.outputs(&m3, &r3).unwrap(),
            c.command(&m3, &r3).unwrap(),
            "sample 3 from the inputs at 3 Te"
        );
        // a step of 1.5 Te from an off-grid point: the sample strictly inside uses the
        // inputs held since that point
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let mut c = controller();
        let (m0, r0) = inputs(0.0);
        s.step(0.0, 0.5 * TE, &m0, &r0).unwrap();
        c.command(&m0, &r0).unwrap();
        c.advance();
        let (mh, rh) = inputs(0.5 * TE);
        assert_eq!(s.outputs(&mh, &rh).unwrap(), c.last(), "held");
        s.step(0.5 * TE, 1.5 * TE, &mh, &rh).unwrap();
        c.command(&mh, &rh).unwrap();
        c.advance();
        let (m2, r2) = inputs(2.0 * TE);
        assert_eq!(s.outputs(&m2, &r2).unwrap(), c.command(&m2, &r2).unwrap());
    }

    #[test]
    fn a_tiny_step_keeps_the_sample_open() {
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let (m, r) = inputs(0.0);
        s.step(0.0, 1e-15, &m, &r).unwrap();
        assert!(s.on_grid());
        assert_eq!(s.sample_count(), 1);
        s.step(1e-15, TE - 1e-15, &m, &r).unwrap();
        assert_eq!(s.sample_count(), 2);
    }

    #[test]
    fn a_start_time_off_zero_and_a_drifting_master() {
        let t0 = 1234.5;
        let mut s = SampledController::new(controller(), t0).unwrap();
        let mut t = t0;
        for k in 0..100u64 {
            assert!(s.on_grid(), "t = {t}");
            assert_eq!(s.sample_count(), k + 1);
            let (m, r) = inputs(t - t0);
            s.outputs(&m, &r).unwrap();
            s.step(t, TE, &m, &r).unwrap();
            t += TE; // drifts: 1234.5 + 0.001 is not exact
        }
    }

    #[test]
    fn a_failed_step_changes_nothing() {
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let (m, r) = inputs(0.0);
        s.step(0.0, TE, &m, &r).unwrap();
        let before = s.clone();
        let mut bad = m;
        bad.pose[4] = std::f64::consts::FRAC_PI_2; // gimbal lock: the command fails
        for h in [0.5 * TE, TE, 3.5 * TE] {
            assert!(matches!(
                s.step(TE, h, &bad, &r),
                Err(SampledError::Control(_))
            ));
            assert_eq!(s, before, "h = {h}");
        }
        // from an off-grid point: the samples inside fail, nothing changes either
        s.step(TE, 0.5 * TE, &m, &r).unwrap();
        let before = s.clone();
        assert!(s.step(1.5 * TE, 2.0 * TE, &bad, &r).is_err());
        assert_eq!(s, before);
    }

    #[test]
    fn work_per_step_is_bounded() {
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let (m, r) = inputs(0.0);
        let before = s.clone();
        for h in [1e4, 1e300, f64::MAX] {
            let e = s.step(0.0, h, &m, &r).unwrap_err();
            assert!(
                matches!(&e, SampledError::Refused(msg) if msg.contains("at most 100000")),
                "{e}"
            );
            assert_eq!(s, before);
        }
        // at the limit it runs
        let c = controller_at(1e-6);
        let mut s = SampledController::new(c, 0.0).unwrap();
        s.step(0.0, 1e-3, &m, &r).unwrap();
        assert_eq!(s.sample_count(), 1001);
        // a period below the floor is refused at construction
        let c = controller_at(1e-300);
        let e = SampledController::new(c, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("sample_period: "), "{e}");
        let robot = Robot::paper(50.0, 50.0);
        for te in [0.0, -1.0, 1e-300, f64::NAN] {
            let e = SampledController::build(Law::Astc, &robot, &Gains::default(), te, 0.0)
                .unwrap_err();
            assert!(
                matches!(&e, SampledError::Refused(m) if m.starts_with("sample_period: ")),
                "{e}"
            );
        }
    }

    #[test]
    fn validate_refuses_inconsistent_grids() {
        let mut s = SampledController::new(controller(), 0.0).unwrap();
        let (m, r) = inputs(0.0);
        s.step(0.0, 2.5 * TE, &m, &r).unwrap();
        s.validate().unwrap();
        let mut bad = s.clone();
        bad.next = 100;
        assert!(bad.validate().is_err());
        let mut bad = s.clone();
        bad.time = f64::NAN;
        assert!(bad.validate().is_err());
        let mut bad = s.clone();
        bad.t0 = 1.0;
        assert!(bad.validate().is_err());
    }
}
