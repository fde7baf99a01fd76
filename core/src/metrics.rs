//! The metrics of a run (docs/model.md §4): from a recorded [`Trace`], or accumulated sample by
//! sample while the loop runs ([`MetricsAccumulator`], a [`Recorder`]) so that long runs
//! need not keep their signals. Both give the same numbers, bit for bit.

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::control::GuardFlags;
use crate::sim::{Recorder, Sample, Trace};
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
    /// Guard: samples with the ASTC's α at its stability bound on some axis.
    #[serde(default)]
    pub alpha_at_bound_steps: usize,
    /// Guard: samples with σ oscillating at the sample rate on some axis (α backs off).
    #[serde(default)]
    pub oscillation_steps: usize,
    /// Guard: longest run of consecutive infeasible samples.
    #[serde(default)]
    pub longest_infeasible_run: usize,
    /// Peak of the ASTC's adaptive gain α per axis (zeros for ATSMC).
    #[serde(default)]
    pub alpha_peak: [f64; 6],
    /// Guard: samples whose demanded wrench was infeasible and was scaled back to the
    /// cables' limits (the ASTC's saturation; their tensions give the saturated wrench).
    #[serde(default)]
    pub saturated_steps: usize,
    /// Guard: longest run of consecutive saturated samples.
    #[serde(default)]
    pub longest_saturated_run: usize,
}

impl Metrics {
    /// The metrics of a trace.
    pub fn of(trace: &Trace) -> Metrics {
        let mut acc = MetricsAccumulator::new(trace.cables);
        for k in 0..trace.len() {
            acc.add(
                trace.time[k],
                &trace.error[k],
                &trace.error_rate[k],
                trace.tensions(k),
                trace.status[k],
            );
            if let (Some(g), Some(a)) = (trace.guard.get(k), trace.alpha.get(k)) {
                acc.add_guard(g, a);
            }
        }
        acc.finish()
    }
}

/// Running sums of the metrics, fed one sample at a time in sample order; memory is one
/// sample's tensions whatever the length of the run.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    samples: usize,
    first_time: f64,
    last_time: f64,
    sum_sq: [f64; 4],
    max: [f64; 4],
    /// Σ_k Σ_j |t_j,k − t_j,k−1|.
    variation: f64,
    previous: Vec<f64>,
    tension_min: f64,
    tension_max: f64,
    solver_fallbacks: usize,
    infeasible_steps: usize,
    alpha_at_bound_steps: usize,
    oscillation_steps: usize,
    infeasible_run: usize,
    longest_infeasible_run: usize,
    alpha_peak: [f64; 6],
    saturated_steps: usize,
    longest_saturated_run: usize,
}

impl MetricsAccumulator {
    /// Nothing recorded yet, for a robot with `cables` cables.
    pub fn new(cables: usize) -> Self {
        MetricsAccumulator {
            samples: 0,
            first_time: 0.0,
            last_time: 0.0,
            sum_sq: [0.0; 4],
            max: [0.0; 4],
            variation: 0.0,
            previous: vec![0.0; cables],
            tension_min: f64::INFINITY,
            tension_max: f64::NEG_INFINITY,
            solver_fallbacks: 0,
            infeasible_steps: 0,
            alpha_at_bound_steps: 0,
            oscillation_steps: 0,
            infeasible_run: 0,
            longest_infeasible_run: 0,
            alpha_peak: [0.0; 6],
            saturated_steps: 0,
            longest_saturated_run: 0,
        }
    }

    /// Add sample k: time, pose error, rate error, commanded tensions, solver status.
    ///
    /// # Panics
    /// If `tensions` does not have the cable count given to [`MetricsAccumulator::new`].
    pub fn add(
        &mut self,
        time: f64,
        error: &Vector6<f64>,
        error_rate: &Vector6<f64>,
        tensions: &[f64],
        status: TensionStatus,
    ) {
        assert_eq!(tensions.len(), self.previous.len(), "cable count");
        let norm3 = |v: &Vector6<f64>, o: usize| {
            (v[o] * v[o] + v[o + 1] * v[o + 1] + v[o + 2] * v[o + 2]).sqrt()
        };
        let norms = [
            norm3(error, 0),
            norm3(error, 3),
            norm3(error_rate, 0),
            norm3(error_rate, 3),
        ];
        for (i, v) in norms.into_iter().enumerate() {
            self.sum_sq[i] += v.powi(2);
            self.max[i] = self.max[i].max(v);
        }
        if self.samples == 0 {
            self.first_time = time;
        } else {
            self.variation += self
                .previous
                .iter()
                .zip(tensions)
                .map(|(a, b)| (a - b).abs())
                .sum::<f64>();
        }
        self.previous.copy_from_slice(tensions);
        self.last_time = time;
        for &t in tensions {
            self.tension_min = self.tension_min.min(t);
            self.tension_max = self.tension_max.max(t);
        }
        if status != TensionStatus::Exact {
            self.solver_fallbacks += 1;
        }
        if matches!(
            status,
            TensionStatus::Infeasible | TensionStatus::SolverFailed
        ) {
            self.infeasible_steps += 1;
            self.infeasible_run += 1;
            self.longest_infeasible_run = self.longest_infeasible_run.max(self.infeasible_run);
        } else {
            self.infeasible_run = 0;
        }
        self.samples += 1;
    }

    /// Add the controller's guard flags and adaptive gain α of the sample last added.
    pub fn add_guard(&mut self, g: &GuardFlags, alpha: &Vector6<f64>) {
        for j in 0..6 {
            self.alpha_peak[j] = self.alpha_peak[j].max(alpha[j]);
        }
        self.alpha_at_bound_steps += usize::from(g.any_alpha_at_bound());
        self.oscillation_steps += usize::from(g.any_oscillating());
        self.saturated_steps += usize::from(g.saturated());
        self.longest_saturated_run = self.longest_saturated_run.max(g.saturated_run as usize);
    }

    /// The metrics of the samples added so far (all zero when none).
    pub fn finish(&self) -> Metrics {
        let n = self.samples;
        if n == 0 {
            return Metrics::default();
        }
        let rms = |i: usize| (self.sum_sq[i] / n as f64).sqrt();
        let duration = self.last_time - self.first_time;
        let cables = self.previous.len();
        let chattering = if duration > 0.0 && cables > 0 {
            self.variation / cables as f64 / duration
        } else {
            0.0
        };
        Metrics {
            rms_e_pos: rms(0),
            max_e_pos: self.max[0],
            rms_e_rot: rms(1),
            max_e_rot: self.max[1],
            rms_edot_pos: rms(2),
            rms_edot_rot: rms(3),
            chattering,
            tension_min: self.tension_min,
            tension_max: self.tension_max,
            solver_fallbacks: self.solver_fallbacks,
            infeasible_steps: self.infeasible_steps,
            alpha_at_bound_steps: self.alpha_at_bound_steps,
            oscillation_steps: self.oscillation_steps,
            longest_infeasible_run: self.longest_infeasible_run,
            alpha_peak: self.alpha_peak,
            saturated_steps: self.saturated_steps,
            longest_saturated_run: self.longest_saturated_run,
        }
    }
}

impl Recorder for MetricsAccumulator {
    fn record(&mut self, x: &Sample<'_>) {
        let c = x.command;
        self.add(x.time, x.error, x.error_rate, &c.tension, c.tension_status);
        self.add_guard(&c.guard, &c.alpha);
    }
}
