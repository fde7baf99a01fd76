//! Tension distribution: the cable tensions t that produce a wrench u.
//!
//! ```text
//! min ½ |t − t_m|²   s.t.   W t = u  (W = −Jᵀ),   t_min ≤ t ≤ t_max,   t_m = (t_min + t_max)/2
//! ```
//!
//! Fast path: the closed form t = t_m + Wᵀ (W Wᵀ)⁻¹ (u − W t_m), the exact minimiser of the
//! equality-constrained problem; when it lies within the bounds it is also the QP's answer,
//! and it costs one 6×6 Cholesky and no allocation. Otherwise the QP is solved exactly by
//! a dual active-set method (Goldfarb–Idnani, see [`TensionSolver::solve`]), warm-started
//! from the previous solve's active set, also without allocation. If no tensions within
//! the bounds give u (the wrench is infeasible), the solver returns the nearest feasible
//! tensions (least squares on the wrench error within the bounds, with a tiny
//! regularisation towards t_m) by a bounded primal active-set method
//! ([`TensionSolver::nearest`]) and says so in the status; the same method stands in
//! when the dual method fails numerically (cables nearly dependent). Both methods are
//! capped at 4 m + 20 steps of one 6×6 Cholesky each, so a solve costs a bounded time.
//! Clarabel, an interior-point solver, is the oracle of the tests
//! ([`TensionSolver::solve_clarabel`]). The result is never NaN and never outside the
//! bounds.

#[cfg(feature = "clarabel")]
use clarabel::algebra::CscMatrix;
#[cfg(feature = "clarabel")]
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{Matrix6, Matrix6xX, Vector6};
use serde::{Deserialize, Serialize};

use crate::robot::Robot;

/// How the tensions were obtained. The integer values are the FMU's `tension_status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TensionStatus {
    /// 0: the closed form, within bounds: exact.
    Exact = 0,
    /// 1: the closed form left the bounds; the QP gave exact tensions within bounds.
    Qp = 1,
    /// 2: no tensions within bounds give the wrench; nearest feasible tensions returned.
    Infeasible = 2,
    /// 3: the QP solver failed numerically; the closed form clamped to the bounds returned.
    SolverFailed = 3,
}

impl TensionStatus {
    /// The integer code (FMU `tension_status`).
    pub fn code(self) -> i32 {
        self as i32
    }
    /// Short name.
    pub fn name(self) -> &'static str {
        match self {
            TensionStatus::Exact => "exact",
            TensionStatus::Qp => "qp",
            TensionStatus::Infeasible => "infeasible",
            TensionStatus::SolverFailed => "solver_failed",
        }
    }
}

/// Outcome of one tension solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensionOutcome {
    /// How the tensions were obtained.
    pub status: TensionStatus,
    /// |W t − u|, the wrench the tensions fail to produce [N, N m mixed norm].
    pub wrench_error: f64,
}

/// Relative regularisation of the nearest-feasible problem (towards t_m, scaled units).
const NEAREST_REGULARISATION: f64 = 1e-9;

/// Scaled wrench error |W x − r| / max(1, |r|) below which the nearest tensions count as
/// producing the wrench (the fallback when the dual method fails numerically): the
/// regularisation's own bias is about 1e-9 of the scale.
const NEAREST_FEASIBLE_TOL: f64 = 1e-7;

/// Bound violation the active-set method tolerates, in scaled units (bounds at ±1):
/// 1e-12 of the half range (t_max − t_min)/2.
const BOUND_TOL: f64 = 1e-12;

/// Smallest 1 − w_iᵀ (W_F W_Fᵀ)⁻¹ w_i (the part of a bound's normal outside the span of the
/// active constraints, scale-free in [0, 1]) for which the bound is added as independent.
const INDEPENDENCE_TOL: f64 = 1e-9;

/// Outcome of the active-set method.
enum ActiveSet {
    /// Solved exactly; the scaled tensions are in `x`.
    Solved,
    /// No tensions within the bounds give the wrench.
    Infeasible,
    /// Numerical trouble (singular reduced system, iteration limit): fall back.
    Failed,
}

/// How [`TensionSolver`] finishes a wrench the closed form does not answer within the
/// bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Method {
    /// The bounded active-set methods (the controller's path).
    ActiveSet,
    /// Clarabel, the test oracle ([`TensionSolver::solve_clarabel`]).
    #[cfg(feature = "clarabel")]
    Clarabel,
}

/// The tension solver of one robot: limits, the warm start of the active-set method and
/// scratch, allocated once.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TensionSolver {
    t_min: f64,
    t_max: f64,
    scratch: Vec<f64>,
    /// Active set of the last active-set solve, per cable: 0 free, −1 at t_min, +1 at t_max.
    side: Vec<i8>,
    /// Scaled tensions x = (t − t_m)/s of the active-set method.
    x: Vec<f64>,
    /// Multipliers of the active bounds.
    mu: Vec<f64>,
    /// Dual step direction of the active bounds.
    dir: Vec<f64>,
    /// Bounds of the nearest-tension method, per cable: 0 free, −1 at t_min, +1 at t_max
    /// (scratch: that method starts cold).
    near: Vec<i8>,
    /// Clarabel's tolerances in [`TensionSolver::solve_clarabel`] (None: defaults).
    #[serde(skip)]
    #[cfg_attr(not(feature = "clarabel"), allow(dead_code))]
    tolerance: Option<f64>,
}

impl TensionSolver {
    /// Hand every `f64` of the solver to `f`, as slices, in serialization order (what the
    /// FMI layer's finiteness check walks).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        // every field named: a new one does not compile until it is sorted in here
        let TensionSolver {
            t_min,
            t_max,
            scratch,
            side: _, // integers
            x,
            mu,
            dir,
            near: _,      // integers
            tolerance: _, // not serialized
        } = self;
        f(&[*t_min, *t_max]);
        f(scratch);
        f(x);
        f(mu);
        f(dir);
    }

    /// Make `self` equal to `other` (limits, warm start, scratch), reusing the buffers: no
    /// allocation when both are sized for the same number of cables.
    pub fn copy_from(&mut self, other: &TensionSolver) {
        // every field named: a new one does not compile until it is copied here
        let TensionSolver {
            t_min,
            t_max,
            scratch,
            side,
            x,
            mu,
            dir,
            near,
            tolerance,
        } = other;
        self.t_min = *t_min;
        self.t_max = *t_max;
        self.scratch.clone_from(scratch);
        self.side.clone_from(side);
        self.x.clone_from(x);
        self.mu.clone_from(mu);
        self.dir.clone_from(dir);
        self.near.clone_from(near);
        self.tolerance = *tolerance;
    }

    /// A solver for `robot`'s cable count and tension limits.
    pub fn new(robot: &Robot) -> Self {
        Self::with_limits(robot.cables(), robot.tension_min, robot.tension_max)
    }

    /// A solver for `m` cables with limits `[t_min, t_max]` (t_min < t_max).
    pub fn with_limits(m: usize, t_min: f64, t_max: f64) -> Self {
        Self {
            t_min,
            t_max,
            scratch: vec![0.0; m],
            side: vec![0; m],
            x: vec![0.0; m],
            mu: vec![0.0; m],
            dir: vec![0.0; m],
            near: vec![0; m],
            tolerance: None,
        }
    }

    /// Lower tension limit [N].
    pub fn t_min(&self) -> f64 {
        self.t_min
    }
    /// Upper tension limit [N].
    pub fn t_max(&self) -> f64 {
        self.t_max
    }

    /// Tensions `out` (length m) for wrench `u` under structure matrix `w` (6 × m).
    ///
    /// When the closed form leaves the bounds, the QP is solved in scaled variables
    /// x = (t − t_m)/s (s = (t_max − t_min)/2, bounds ±1) by the dual active-set method of
    /// Goldfarb and Idnani with the six equalities W x = r always active: it starts from the
    /// closed form (the unconstrained optimum) or from the previous solve's active set when
    /// that set is still dual feasible, adds the most violated bound, drops bounds whose
    /// multiplier would turn negative, and stops when no bound is violated (optimal) or a
    /// violated bound can be reached neither by a primal nor a dual step (infeasible). With
    /// the bounds A active, the free tensions are x_F = W_Fᵀ (W_F W_Fᵀ)⁻¹ (r − W_A x_A), so
    /// every step costs one 6×6 Cholesky whatever the redundancy m − 6, and the answer is
    /// recomputed from the final active set in this closed form (exact to rounding).
    pub fn solve(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
    ) -> TensionOutcome {
        self.solve_with(w, u, out, Method::ActiveSet)
    }

    /// The same problem with Clarabel whenever the closed form leaves the bounds: the
    /// exact QP, and the nearest tensions of an infeasible wrench (the oracle of the
    /// active-set methods in tests and benches). `tolerance`: Clarabel's gap and
    /// feasibility tolerances (None: its defaults, 1e-8).
    #[cfg(feature = "clarabel")]
    pub fn solve_clarabel(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        tolerance: Option<f64>,
    ) -> TensionOutcome {
        self.tolerance = tolerance;
        let o = self.solve_with(w, u, out, Method::Clarabel);
        self.tolerance = None;
        o
    }

    /// The tensions of [`TensionSolver::solve`] when the wrench `u` is feasible (status
    /// [`TensionStatus::Exact`] or [`TensionStatus::Qp`]); `None` when no tensions within
    /// the bounds give it or the solvers fail. Unlike `solve` it does not look for the
    /// nearest feasible tensions of an infeasible wrench (`out` then holds no answer), so it
    /// is cheap enough to search along a line of wrenches (the controller's saturation).
    pub fn solve_feasible(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
    ) -> Option<TensionOutcome> {
        self.feasible_with(w, u, out, None)
    }

    /// [`TensionSolver::solve_feasible`] without the nearest-tension fallback, on a budget
    /// of active-set steps: `None` also when the active-set method fails numerically or
    /// `budget` runs out. A call takes at most min(`budget`, 4 m + 20) steps and takes them
    /// off `budget`. The controller's saturation searches with it, on one budget per sample.
    pub fn solve_feasible_exact(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        budget: &mut usize,
    ) -> Option<TensionOutcome> {
        self.feasible_with(w, u, out, Some(budget))
    }

    /// `budget`: None, the nearest-tension fallback and a cap of 4 m + 20 active-set steps;
    /// Some, no fallback and at most that many steps (taken off it).
    fn feasible_with(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        budget: Option<&mut usize>,
    ) -> Option<TensionOutcome> {
        let fallback = budget.is_none();
        let tm = 0.5 * (self.t_min + self.t_max);
        if !u.iter().all(|v| v.is_finite()) {
            return None;
        }
        let closed = self.closed_form(w, u, out);
        if closed && out.iter().all(|&t| t >= self.t_min && t <= self.t_max) {
            return Some(TensionOutcome {
                status: TensionStatus::Exact,
                wrench_error: residual(w, out, u),
            });
        }
        if !closed {
            out.iter_mut().for_each(|t| *t = tm);
        }
        let cap = 4 * w.ncols() + 20;
        let result = match (closed, budget) {
            (false, _) => ActiveSet::Failed,
            (true, None) => self.active_set(w, u, cap).0,
            (true, Some(budget)) => {
                let (result, steps) = self.active_set(w, u, cap.min(*budget));
                *budget = budget.saturating_sub(steps);
                result
            }
        };
        let solved = match result {
            ActiveSet::Solved => {
                let s = 0.5 * (self.t_max - self.t_min);
                for (o, x) in out.iter_mut().zip(&self.x) {
                    *o = (tm + s * x).clamp(self.t_min, self.t_max);
                }
                true
            }
            ActiveSet::Infeasible => false,
            ActiveSet::Failed if !fallback => {
                self.side.iter_mut().for_each(|v| *v = 0);
                false
            }
            ActiveSet::Failed => {
                self.side.iter_mut().for_each(|v| *v = 0);
                self.nearest(w, u, out) <= NEAREST_FEASIBLE_TOL
            }
        };
        solved.then(|| TensionOutcome {
            status: TensionStatus::Qp,
            wrench_error: residual(w, out, u),
        })
    }

    /// The cheap answer for a wrench not worth a search (the controller's measurement
    /// outside the robot's frame, [`crate::robot::Robot::in_frame`]): the closed form (t_m
    /// when W Wᵀ is singular) clamped to the bounds, status [`TensionStatus::SolverFailed`].
    /// One 6×6 Cholesky, no iteration.
    pub fn solve_clamped(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
    ) -> TensionOutcome {
        let tm = 0.5 * (self.t_min + self.t_max);
        if !(u.iter().all(|v| v.is_finite()) && self.closed_form(w, u, out)) {
            out.iter_mut().for_each(|t| *t = tm);
        }
        for t in out.iter_mut() {
            *t = if t.is_finite() {
                t.clamp(self.t_min, self.t_max)
            } else {
                tm
            };
        }
        TensionOutcome {
            status: TensionStatus::SolverFailed,
            wrench_error: residual(w, out, u),
        }
    }

    fn solve_with(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        method: Method,
    ) -> TensionOutcome {
        let m = w.ncols();
        debug_assert_eq!(out.len(), m);
        let tm = 0.5 * (self.t_min + self.t_max);
        if !u.iter().all(|v| v.is_finite()) {
            out.iter_mut().for_each(|t| *t = tm);
            return TensionOutcome {
                status: TensionStatus::SolverFailed,
                wrench_error: f64::INFINITY,
            };
        }
        let closed = self.closed_form(w, u, out);
        if closed && out.iter().all(|&t| t >= self.t_min && t <= self.t_max) {
            return TensionOutcome {
                status: TensionStatus::Exact,
                wrench_error: residual(w, out, u),
            };
        }
        // Keep the closed form (or t_m) as the fallback of last resort.
        if !closed {
            out.iter_mut().for_each(|t| *t = tm);
        }
        self.scratch.copy_from_slice(out);
        let exact = if closed && method == Method::ActiveSet {
            self.active_set(w, u, 4 * m + 20).0
        } else {
            ActiveSet::Failed
        };
        let exact = match exact {
            ActiveSet::Solved => {
                let s = 0.5 * (self.t_max - self.t_min);
                for (o, x) in out.iter_mut().zip(&self.x) {
                    *o = (tm + s * x).clamp(self.t_min, self.t_max);
                }
                return TensionOutcome {
                    status: TensionStatus::Qp,
                    wrench_error: residual(w, out, u),
                };
            }
            ActiveSet::Infeasible => Some(false),
            ActiveSet::Failed => {
                self.side.iter_mut().for_each(|v| *v = 0);
                None
            }
        };
        let status = match method {
            // Bounded: the nearest tensions; when the dual method failed numerically they
            // also tell whether the wrench is feasible.
            Method::ActiveSet => {
                let error = self.nearest(w, u, out);
                if !error.is_finite() {
                    TensionStatus::SolverFailed
                } else if exact.is_none() && error <= NEAREST_FEASIBLE_TOL {
                    TensionStatus::Qp
                } else {
                    TensionStatus::Infeasible
                }
            }
            #[cfg(feature = "clarabel")]
            Method::Clarabel => self.clarabel_status(w, u, out, exact),
        };
        if status == TensionStatus::SolverFailed {
            out.copy_from_slice(&self.scratch);
        }
        for t in out.iter_mut() {
            *t = if t.is_finite() {
                t.clamp(self.t_min, self.t_max)
            } else {
                tm
            };
        }
        TensionOutcome {
            status,
            wrench_error: residual(w, out, u),
        }
    }

    /// The status of the Clarabel oracle ([`TensionSolver::solve_clarabel`]): the exact QP
    /// unless the dual method already told (`exact`), then the nearest tensions of an
    /// infeasible wrench; `out` holds the answer.
    #[cfg(feature = "clarabel")]
    fn clarabel_status(
        &self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        exact: Option<bool>,
    ) -> TensionStatus {
        let feasible = match exact {
            Some(f) => Some(f),
            None => self.qp(w, u, out, false),
        };
        match feasible {
            Some(true) => TensionStatus::Qp,
            Some(false) => match self.qp(w, u, out, true) {
                Some(_) => TensionStatus::Infeasible,
                None => TensionStatus::SolverFailed,
            },
            None => TensionStatus::SolverFailed,
        }
    }

    /// The closed form; false when W Wᵀ is singular (then `out` is untouched).
    fn closed_form(&mut self, w: &Matrix6xX<f64>, u: &Vector6<f64>, out: &mut [f64]) -> bool {
        let tm = 0.5 * (self.t_min + self.t_max);
        let mut gram = Matrix6::zeros();
        let mut r = *u;
        for i in 0..w.ncols() {
            let c = w.fixed_view::<6, 1>(0, i);
            gram += c * c.transpose();
            r -= c * tm;
        }
        let Some(chol) = gram.cholesky() else {
            return false;
        };
        let y = chol.solve(&r);
        for (i, t) in out.iter_mut().enumerate() {
            *t = tm + w.fixed_view::<6, 1>(0, i).dot(&y);
        }
        out.iter().all(|t| t.is_finite())
    }

    /// r = (u − W t_m) / s with s half the tension range: the wrench to produce in the
    /// scaled variables both solvers work in.
    fn scaled_wrench(&self, w: &Matrix6xX<f64>, u: &Vector6<f64>) -> Vector6<f64> {
        let tm = 0.5 * (self.t_min + self.t_max);
        let s = 0.5 * (self.t_max - self.t_min);
        let mut r = *u;
        for i in 0..w.ncols() {
            r -= w.fixed_view::<6, 1>(0, i) * tm;
        }
        r / s
    }

    /// The dual active-set method (see [`TensionSolver::solve`]) for wrench `u`, at most
    /// `cap` steps (`Failed` beyond); on `Solved` the scaled tensions are in `self.x` and the
    /// active set in `self.side`. Returns the outcome and the steps taken.
    fn active_set(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        cap: usize,
    ) -> (ActiveSet, usize) {
        let mut iterations = 0;
        let result = self.active_set_steps(w, u, cap, &mut iterations);
        (result, iterations)
    }

    fn active_set_steps(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        cap: usize,
        iterations: &mut usize,
    ) -> ActiveSet {
        let m = w.ncols();
        let r = self.scaled_wrench(w, u);
        // Start: the previous active set if it is still dual feasible, else the closed form.
        let warm = self.side.iter().any(|&v| v != 0) && self.start(w, &r, true) == Some(true);
        if !warm && self.start(w, &r, false).is_none() {
            return ActiveSet::Failed;
        }
        loop {
            // The most violated bound among the free tensions.
            let mut p = None;
            let mut worst = BOUND_TOL;
            for i in 0..m {
                if self.side[i] == 0 {
                    let v = self.x[i].abs() - 1.0;
                    if v > worst {
                        worst = v;
                        p = Some(i);
                    }
                }
            }
            let Some(p) = p else {
                break;
            };
            // Constraint σ x_p ≥ −1: σ = +1 for the lower bound, −1 for the upper one.
            let sigma = if self.x[p] < 0.0 { 1.0 } else { -1.0 };
            let wp = w.fixed_view::<6, 1>(0, p).into_owned();
            let mut u_p = 0.0;
            loop {
                if *iterations >= cap {
                    return ActiveSet::Failed;
                }
                *iterations += 1;
                let Some(chol) = self.free_gram(w).cholesky() else {
                    return ActiveSet::Failed;
                };
                // Primal direction z_F = σ (e_p − W_Fᵀ y), y = G_F⁻¹ w_p; dual direction of
                // the active bounds r_j = −σ_j σ w_jᵀ y (σ_j = −side_j).
                let y = chol.solve(&wp);
                let zn = 1.0 - wp.dot(&y);
                let mut t1 = f64::INFINITY;
                let mut drop = None;
                for j in 0..m {
                    if self.side[j] != 0 {
                        let sj = -f64::from(self.side[j]);
                        let rj = -sj * sigma * w.fixed_view::<6, 1>(0, j).dot(&y);
                        self.dir[j] = rj;
                        if rj > 0.0 && self.mu[j] / rj < t1 {
                            t1 = self.mu[j] / rj;
                            drop = Some(j);
                        }
                    }
                }
                let slack = sigma * self.x[p] + 1.0;
                let t2 = if zn > INDEPENDENCE_TOL {
                    (-slack / zn).max(0.0)
                } else {
                    f64::INFINITY
                };
                let t = t1.min(t2);
                if !t.is_finite() {
                    return ActiveSet::Infeasible;
                }
                if t2.is_finite() {
                    for j in 0..m {
                        if self.side[j] == 0 {
                            let zj =
                                f64::from(u8::from(j == p)) - w.fixed_view::<6, 1>(0, j).dot(&y);
                            self.x[j] += t * sigma * zj;
                        }
                    }
                }
                for j in 0..m {
                    if self.side[j] != 0 {
                        self.mu[j] -= t * self.dir[j];
                    }
                }
                u_p += t;
                if t2 <= t1 {
                    // Full step: the bound becomes active.
                    self.side[p] = if sigma > 0.0 { -1 } else { 1 };
                    self.mu[p] = u_p;
                    self.x[p] = -sigma;
                    break;
                }
                // Partial step: drop the bound whose multiplier reached zero.
                let Some(k) = drop else {
                    return ActiveSet::Failed;
                };
                self.side[k] = 0;
                self.mu[k] = 0.0;
            }
        }
        // The exact answer of the final active set.
        if self.start(w, &r, true).is_none() {
            return ActiveSet::Failed;
        }
        // Within the bounds and producing the wrench (an ill-conditioned W_F would not).
        let mut e = -r;
        for (j, x) in self.x.iter_mut().enumerate() {
            if x.abs() > 1.0 + 1e3 * BOUND_TOL {
                return ActiveSet::Failed;
            }
            *x = x.clamp(-1.0, 1.0);
            e += w.fixed_view::<6, 1>(0, j) * *x;
        }
        if e.norm() > 1e-10 * r.norm().max(1.0) {
            return ActiveSet::Failed;
        }
        ActiveSet::Solved
    }

    /// The nearest feasible tensions of wrench `u` into `out`, by a primal active-set
    /// method on the bounds (as BVLS, Stark and Parker 1995), in the scaled variables:
    ///
    /// ```text
    /// min ½ |W x − r|² + ½ ε |x|²   s.t.   −1 ≤ x ≤ 1,   ε = 1e-9
    /// ```
    ///
    /// From x = 0 (t_m) with every tension free, each step takes the minimiser on the
    /// current face, x_F = W_Fᵀ (W_F W_Fᵀ + ε I)⁻¹ (r − W_A x_A) (one 6×6 Cholesky, any m),
    /// and moves towards it until a bound blocks (that bound becomes active); at the face's
    /// minimiser it frees the active bound whose multiplier has the wrong sign, and stops
    /// when none has. Every iterate is within the bounds and the objective never rises, so
    /// the cap of 4 m + 20 steps (never reached in the tests) returns the best point so far.
    /// Returns the scaled wrench error |W x − r| / max(1, |r|), or infinity (with `out` at
    /// t_m) when a result is not finite.
    fn nearest(&mut self, w: &Matrix6xX<f64>, u: &Vector6<f64>, out: &mut [f64]) -> f64 {
        let m = w.ncols();
        let (tm, s) = (
            0.5 * (self.t_min + self.t_max),
            0.5 * (self.t_max - self.t_min),
        );
        let r = self.scaled_wrench(w, u);
        let scale = r.norm().max(1.0);
        // x: the iterate; dir: the face's minimiser (scratch of the dual method).
        self.near.iter_mut().for_each(|v| *v = 0);
        self.x.iter_mut().for_each(|v| *v = 0.0);
        let mut steps = 0;
        while steps < 4 * m + 20 {
            steps += 1;
            let mut g = Matrix6::identity() * NEAREST_REGULARISATION;
            let mut rhs = r;
            for (j, &side) in self.near.iter().enumerate() {
                let c = w.fixed_view::<6, 1>(0, j);
                if side == 0 {
                    g += c * c.transpose();
                } else {
                    rhs -= c * f64::from(side);
                }
            }
            let Some(chol) = g.cholesky() else {
                break;
            };
            // G is ill-conditioned where the free cables span less than six axes (its
            // smallest eigenvalues are ε): one step of iterative refinement.
            let mut y = chol.solve(&rhs);
            y += chol.solve(&(rhs - g * y));
            // The longest step towards the face's minimiser within the bounds.
            let mut alpha = 1.0_f64;
            for j in 0..m {
                if self.near[j] == 0 {
                    let z = w.fixed_view::<6, 1>(0, j).dot(&y);
                    self.dir[j] = z;
                    let d = z - self.x[j];
                    if z > 1.0 {
                        alpha = alpha.min((1.0 - self.x[j]) / d);
                    } else if z < -1.0 {
                        alpha = alpha.min((-1.0 - self.x[j]) / d);
                    }
                }
            }
            let alpha = alpha.clamp(0.0, 1.0);
            let mut blocked = false;
            for j in 0..m {
                if self.near[j] == 0 {
                    let x = self.x[j] + alpha * (self.dir[j] - self.x[j]);
                    if alpha < 1.0 && x.abs() >= 1.0 - BOUND_TOL {
                        self.x[j] = x.signum();
                        self.near[j] = if x > 0.0 { 1 } else { -1 };
                        blocked = true;
                    } else {
                        self.x[j] = x.clamp(-1.0, 1.0);
                    }
                }
            }
            if blocked || alpha < 1.0 {
                continue;
            }
            // At the face's minimiser: free the bound whose multiplier is most negative,
            // the gradient w_jᵀ (W x − r) + ε x_j pointing into the box.
            let mut e = -r;
            for (j, x) in self.x.iter().enumerate() {
                e += w.fixed_view::<6, 1>(0, j) * *x;
            }
            let tol = 1e-12 * scale;
            let mut free = None;
            let mut worst = tol;
            for j in 0..m {
                if self.near[j] != 0 {
                    let grad =
                        w.fixed_view::<6, 1>(0, j).dot(&e) + NEAREST_REGULARISATION * self.x[j];
                    let v = f64::from(self.near[j]) * grad;
                    if v > worst {
                        worst = v;
                        free = Some(j);
                    }
                }
            }
            match free {
                Some(j) => self.near[j] = 0,
                None => break,
            }
        }
        let mut e = -r;
        for (j, (o, x)) in out.iter_mut().zip(&self.x).enumerate() {
            *o = (tm + s * x).clamp(self.t_min, self.t_max);
            e += w.fixed_view::<6, 1>(0, j) * *x;
        }
        let error = e.norm() / scale;
        if error.is_finite() && out.iter().all(|t| t.is_finite()) {
            error
        } else {
            out.iter_mut().for_each(|t| *t = tm);
            f64::INFINITY
        }
    }

    /// G_F = W_F W_Fᵀ over the free tensions.
    fn free_gram(&self, w: &Matrix6xX<f64>) -> Matrix6<f64> {
        let mut g = Matrix6::zeros();
        for (j, &side) in self.side.iter().enumerate() {
            if side == 0 {
                let c = w.fixed_view::<6, 1>(0, j);
                g += c * c.transpose();
            }
        }
        g
    }

    /// The minimiser with the bounds `self.side` active (all free when `keep` is false):
    /// x_F = W_Fᵀ y, y = G_F⁻¹ (r − W_A x_A), and the bounds' multipliers
    /// μ_j = −1 − σ_j w_jᵀ y. Some(whether every multiplier is ≥ 0, i.e. a dual-feasible
    /// start); None (active set cleared) when G_F is singular or the result not finite.
    fn start(&mut self, w: &Matrix6xX<f64>, r: &Vector6<f64>, keep: bool) -> Option<bool> {
        if !keep {
            self.side.iter_mut().for_each(|v| *v = 0);
        }
        let mut rhs = *r;
        for (j, &side) in self.side.iter().enumerate() {
            if side != 0 {
                rhs -= w.fixed_view::<6, 1>(0, j) * f64::from(side);
            }
        }
        let Some(chol) = self.free_gram(w).cholesky() else {
            self.side.iter_mut().for_each(|v| *v = 0);
            return None;
        };
        let y = chol.solve(&rhs);
        let mut dual_feasible = true;
        for j in 0..self.side.len() {
            let wy = w.fixed_view::<6, 1>(0, j).dot(&y);
            if self.side[j] == 0 {
                self.x[j] = wy;
                self.mu[j] = 0.0;
            } else {
                let side = f64::from(self.side[j]);
                self.x[j] = side;
                self.mu[j] = -1.0 + side * wy;
                dual_feasible &= self.mu[j] >= 0.0;
            }
        }
        if !self.x.iter().all(|x| x.is_finite()) {
            self.side.iter_mut().for_each(|v| *v = 0);
            return None;
        }
        Some(dual_feasible)
    }

    /// Solve with Clarabel in scaled variables x = (t − t_m)/s, s = (t_max − t_min)/2, so
    /// |x| <= 1. `nearest = false`: the exact QP; returns Some(true) if solved, Some(false) if
    /// infeasible. `nearest = true`: min ½|W t − u|²/s² + ½ε|x|²; Some(true) if solved.
    /// None on solver failure.
    #[cfg(feature = "clarabel")]
    fn qp(
        &self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        nearest: bool,
    ) -> Option<bool> {
        let m = w.ncols();
        let (tm, s) = (
            0.5 * (self.t_min + self.t_max),
            0.5 * (self.t_max - self.t_min),
        );
        let r = self.scaled_wrench(w, u);
        let mut settings = DefaultSettingsBuilder::default();
        settings.verbose(false).max_iter(200);
        if let Some(tol) = self.tolerance {
            settings
                .tol_gap_abs(tol)
                .tol_gap_rel(tol)
                .tol_feas(tol)
                .tol_infeas_abs(tol)
                .tol_infeas_rel(tol)
                .tol_ktratio(tol);
        }
        let settings = settings.build().ok()?;
        // Box constraints: [I; −I] x + s = [1; 1].
        let mut rows = Vec::new();
        let mut cols = Vec::new();
        let mut vals = Vec::new();
        let offset = if nearest { 0 } else { 6 };
        if !nearest {
            crate::workspace::push_structure(w, &mut rows, &mut cols, &mut vals);
        }
        for j in 0..m {
            rows.push(offset + j);
            cols.push(j);
            vals.push(1.0);
            rows.push(offset + m + j);
            cols.push(j);
            vals.push(-1.0);
        }
        let a = CscMatrix::new_from_triplets(offset + 2 * m, m, rows, cols, vals);
        let mut b = Vec::with_capacity(offset + 2 * m);
        if !nearest {
            b.extend(r.iter().copied());
        }
        b.extend(std::iter::repeat_n(1.0, 2 * m));
        let mut cones = Vec::new();
        if !nearest {
            cones.push(SupportedConeT::ZeroConeT(6));
        }
        cones.push(SupportedConeT::NonnegativeConeT(2 * m));
        let (p, q) = if nearest {
            // P = WᵀW + εI (upper triangle), q = −Wᵀ r.
            let wtw = w.transpose() * w;
            let (mut pr, mut pc, mut pv) = (Vec::new(), Vec::new(), Vec::new());
            for j in 0..m {
                for i in 0..=j {
                    let v = wtw[(i, j)] + if i == j { NEAREST_REGULARISATION } else { 0.0 };
                    if v != 0.0 {
                        pr.push(i);
                        pc.push(j);
                        pv.push(v);
                    }
                }
            }
            let q: Vec<f64> = (0..m).map(|j| -w.column(j).dot(&r)).collect();
            (CscMatrix::new_from_triplets(m, m, pr, pc, pv), q)
        } else {
            (CscMatrix::identity(m), vec![0.0; m])
        };
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                for (o, x) in out.iter_mut().zip(&solver.solution.x) {
                    *o = tm + s * x;
                }
                Some(true)
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible if !nearest => {
                Some(false)
            }
            _ => None,
        }
    }
}

/// |W t − u|.
pub fn residual(w: &Matrix6xX<f64>, t: &[f64], u: &Vector6<f64>) -> f64 {
    let mut e = -u;
    for (i, ti) in t.iter().enumerate() {
        e += w.fixed_view::<6, 1>(0, i) * *ti;
    }
    e.norm()
}
