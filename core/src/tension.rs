//! Tension distribution: the cable tensions t that produce a wrench u.
//!
//! ```text
//! min ½ |t − t_m|²   s.t.   W t = u  (W = −Jᵀ),   t_min ≤ t ≤ t_max,   t_m = (t_min + t_max)/2
//! ```
//!
//! Fast path: the closed form t = t_m + Wᵀ (W Wᵀ)⁻¹ (u − W t_m), the exact minimiser of the
//! equality-constrained problem; when it lies within the bounds it is also the QP's answer,
//! and it costs one 6×6 Cholesky and no allocation. Otherwise the QP is solved with
//! Clarabel. If no tensions within the bounds give u (the wrench is infeasible), the solver
//! returns the nearest feasible tensions (least squares on the wrench error within the
//! bounds, with a tiny regularisation towards t_m) and says so in the status. The result
//! is never NaN and never outside the bounds.

use clarabel::algebra::CscMatrix;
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

/// The tension solver of one robot: limits, and scratch for the closed form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TensionSolver {
    t_min: f64,
    t_max: f64,
    scratch: Vec<f64>,
}

impl TensionSolver {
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
    pub fn solve(
        &mut self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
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
        let status = match self.qp(w, u, out, false) {
            Some(true) => TensionStatus::Qp,
            Some(false) => match self.qp(w, u, out, true) {
                Some(_) => TensionStatus::Infeasible,
                None => TensionStatus::SolverFailed,
            },
            None => TensionStatus::SolverFailed,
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

    /// Solve with Clarabel in scaled variables x = (t − t_m)/s, s = (t_max − t_min)/2, so
    /// |x| <= 1. `nearest = false`: the exact QP; returns Some(true) if solved, Some(false) if
    /// infeasible. `nearest = true`: min ½|W t − u|²/s² + ½ε|x|²; Some(true) if solved.
    /// None on solver failure.
    fn qp(
        &self,
        w: &Matrix6xX<f64>,
        u: &Vector6<f64>,
        out: &mut [f64],
        nearest: bool,
    ) -> Option<bool> {
        let m = w.ncols();
        let tm = 0.5 * (self.t_min + self.t_max);
        let s = 0.5 * (self.t_max - self.t_min);
        // r = (u − W t_m) / s: the wrench to produce in scaled units.
        let mut r = *u;
        for i in 0..m {
            r -= w.fixed_view::<6, 1>(0, i) * tm;
        }
        r /= s;
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(200)
            .build()
            .ok()?;
        // Box constraints: [I; −I] x + s = [1; 1].
        let mut rows = Vec::new();
        let mut cols = Vec::new();
        let mut vals = Vec::new();
        let offset = if nearest { 0 } else { 6 };
        if !nearest {
            for j in 0..m {
                for k in 0..6 {
                    rows.push(k);
                    cols.push(j);
                    vals.push(w[(k, j)]);
                }
            }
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
