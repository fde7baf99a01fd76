//! The metrics of a run (SPEC sec. 4), computed from a [`Trace`].

use serde::{Deserialize, Serialize};

use crate::sim::Trace;
use crate::tension::TensionStatus;

/// Metrics of one run, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Metrics {
    /// RMS over samples of |e_pos| (Euclidean norm of the position error) [m].
    pub rms_e_pos: f64,
    /// Max |e_pos| [m].
    pub max_e_pos: f64,
    /// RMS of |e_rot| [rad].
    pub rms_e_rot: f64,
    /// Max |e_rot| [rad].
    pub max_e_rot: f64,
    /// RMS of |ė_pos| [m/s].
    pub rms_edot_pos: f64,
    /// RMS of |ė_rot| [rad/s].
    pub rms_edot_rot: f64,
    /// Tension chattering: mean over cables of (1/T) Σ_k |t_k − t_{k−1}| [N/s].
    pub chattering: f64,
    /// Lowest commanded tension [N].
    pub tension_min: f64,
    /// Highest commanded tension [N].
    pub tension_max: f64,
    /// Samples where the tension solver left the closed form.
    pub solver_fallbacks: usize,
    /// Samples whose tensions miss the wrench: no feasible tensions give it (status 2) or
    /// the solver failed (status 3).
    pub infeasible_steps: usize,
}

impl Metrics {
    /// The metrics of a trace.
    pub fn of(trace: &Trace) -> Metrics {
        let n = trace.len();
        if n == 0 {
            return Metrics::default();
        }
        let norm3 = |v: &nalgebra::Vector6<f64>, o: usize| {
            (v[o] * v[o] + v[o + 1] * v[o + 1] + v[o + 2] * v[o + 2]).sqrt()
        };
        let rms = |f: &dyn Fn(usize) -> f64| {
            ((0..n).map(|k| f(k).powi(2)).sum::<f64>() / n as f64).sqrt()
        };
        let max = |f: &dyn Fn(usize) -> f64| (0..n).map(f).fold(0.0, f64::max);
        let ep = |k: usize| norm3(&trace.error[k], 0);
        let er = |k: usize| norm3(&trace.error[k], 3);
        let vp = |k: usize| norm3(&trace.error_rate[k], 0);
        let vr = |k: usize| norm3(&trace.error_rate[k], 3);
        let m = trace.cables;
        let duration = trace.time[n - 1] - trace.time[0];
        let mut total = 0.0;
        for k in 1..n {
            let (a, b) = (trace.tensions(k - 1), trace.tensions(k));
            total += a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>();
        }
        let chattering = if duration > 0.0 {
            total / m as f64 / duration
        } else {
            0.0
        };
        Metrics {
            rms_e_pos: rms(&ep),
            max_e_pos: max(&ep),
            rms_e_rot: rms(&er),
            max_e_rot: max(&er),
            rms_edot_pos: rms(&vp),
            rms_edot_rot: rms(&vr),
            chattering,
            tension_min: trace.tension.iter().copied().fold(f64::INFINITY, f64::min),
            tension_max: trace
                .tension
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
            solver_fallbacks: trace
                .status
                .iter()
                .filter(|s| **s != TensionStatus::Exact)
                .count(),
            infeasible_steps: trace
                .status
                .iter()
                .filter(|s| matches!(**s, TensionStatus::Infeasible | TensionStatus::SolverFailed))
                .count(),
        }
    }
}
