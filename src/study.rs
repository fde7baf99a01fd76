//! Studies beyond the paper: many closed-loop runs derived from one scenario, run in
//! parallel over the cores, summarised in a table (markdown and JSON) and plots.
//!
//! A study file (studies/*.toml) names a scenario and a kind:
//! - `monte_carlo`: the same run over many noise seeds; mean and spread of every metric;
//! - `mismatch`: the true mass swept (inertia scaled alike), the nominal model fixed;
//! - `payload`: a payload attached to the true plant during the run (pick-and-place);
//! - `sampling`: the sampling period swept, with both μ laws of the ASTC;
//! - `divergence`: noise seeds × the ASTC as the paper gives it (α unbounded, no back-off)
//!   and as shipped (α bounded below the discrete-time stability limit, back-off): how often
//!   each diverges, and why (peak α against the limit, the period-2 signature).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::control::astc::{AlphaBound, AstcGains, MuLaw, VInit, WrenchSaturation};
use crate::control::{alpha_bound, Law};
use crate::dynamics::Inertial;
use crate::metrics::{Metrics, MetricsAccumulator};
use crate::robot::{DescriptionError, Problem};
use crate::scenario::{PayloadSpec, Scenario};
use crate::sim::{simulate, simulate_into, RunOptions, SimError, Trace};

/// What a study varies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum StudyKind {
    /// Noise seeds `first_seed .. first_seed + seeds`.
    MonteCarlo {
        /// Number of seeds.
        seeds: u64,
        /// First seed.
        #[serde(default = "one")]
        first_seed: u64,
    },
    /// True masses [kg]; the true inertia is scaled by mass / (the scenario's true mass).
    Mismatch {
        /// The true masses.
        masses: Vec<f64>,
    },
    /// A payload attached during the run; compared with the run without it.
    Payload {
        /// The payload.
        payload: PayloadSpec,
    },
    /// Noise seeds `first_seed .. first_seed + seeds`, each ASTC law once as the paper gives
    /// it (group `paper law`: α unbounded, no back-off) and once as shipped (group
    /// `bounded`); ATSMC once. The signals of `trace_seeds` are kept for the figures.
    Divergence {
        /// Number of seeds.
        seeds: u64,
        /// First seed.
        #[serde(default = "one")]
        first_seed: u64,
        /// Seeds whose runs are drawn (α history, the period-2 signature).
        #[serde(default)]
        trace_seeds: Vec<u64>,
    },
    /// Noise seeds × the two measurements (group `pose`: the pose sensor of the scenario's
    /// noise; group `cable_lengths`: forward kinematics from the cable encoders of
    /// `encoders`), each law; the measurement errors of every run are kept.
    Sensing {
        /// Number of seeds.
        seeds: u64,
        /// First seed.
        #[serde(default = "one")]
        first_seed: u64,
        /// The cable encoders: resolution and white noise of the lengths and the speeds.
        encoders: EncoderSpec,
    },
    /// The base scenario's robots scaled, for every pair of `sizes` × `masses`: anchors ×
    /// size, mass and tension limits × mass, inertia × mass · size²; each scaled robot gets
    /// the scenario `cdpr scenario` fits to it ([`crate::fit::fit`], the base scenario as the
    /// template), run on noise seeds `first_seed .. first_seed + seeds`.
    Scale {
        /// The size factors.
        sizes: Vec<f64>,
        /// The mass factors.
        masses: Vec<f64>,
        /// Number of seeds.
        seeds: u64,
        /// First seed.
        #[serde(default = "one")]
        first_seed: u64,
    },
    /// The base scenario (its robots with a `[drive]`) over cable stiffnesses `ea` [N] and
    /// winch inertias `inertia` [kg m^2] at the drum axis, against the ideal plant; with
    /// `mapping_variants`, also the torque mapping undamped and the drive's tension loop open
    /// ([`crate::drive_study`]).
    Drives {
        /// Cable stiffnesses EA [N].
        #[serde(default)]
        ea: Vec<f64>,
        /// Winch inertias i² J_motor + J_drum [kg m^2].
        #[serde(default)]
        inertia: Vec<f64>,
        /// Also run the file's drive data undamped, with the tension loop open, and both.
        #[serde(default)]
        mapping_variants: bool,
    },
    /// Sampling periods [s] × μ laws (ASTC laws only; ATSMC runs once per period).
    Sampling {
        /// The periods.
        sample_periods: Vec<f64>,
        /// The μ laws.
        mu_laws: Vec<MuLaw>,
    },
}

fn one() -> u64 {
    1
}

/// The cable encoders of a sensing study (the `[noise]` keys of a scenario).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncoderSpec {
    /// Length resolution [m].
    pub cable_length_resolution: f64,
    /// White noise on the lengths [m].
    pub cable_length_std: f64,
    /// Speed resolution [m/s].
    pub cable_speed_resolution: f64,
    /// White noise on the speeds [m/s].
    pub cable_speed_std: f64,
}

/// How far a run's measurement (what the controller saw) was from the true state, RMS over
/// the samples: the forward-kinematics error and the velocity noise of a sensing study.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct MeasurementError {
    /// RMS |p_meas − p| [m].
    pub pos: f64,
    /// RMS |ν_meas − ν| [rad].
    pub rot: f64,
    /// RMS |ṗ_meas − ṗ| [m/s].
    pub rate_pos: f64,
    /// RMS |ν̇_meas − ν̇| [rad/s].
    pub rate_rot: f64,
}

/// Sums of squares behind a [`MeasurementError`], fed by a recorder.
#[derive(Debug, Clone, Default)]
struct MeasurementSums {
    n: usize,
    sums: [f64; 4],
}

impl MeasurementSums {
    fn add(&mut self, x: &crate::sim::Sample<'_>) {
        let e = crate::kinematics::pose_error(&x.measured.pose, x.pose);
        let r = x.measured.pose_dot - x.pose_dot;
        self.sums[0] += e.fixed_rows::<3>(0).norm_squared();
        self.sums[1] += e.fixed_rows::<3>(3).norm_squared();
        self.sums[2] += r.fixed_rows::<3>(0).norm_squared();
        self.sums[3] += r.fixed_rows::<3>(3).norm_squared();
        self.n += 1;
    }
    fn finish(&self) -> MeasurementError {
        let n = self.n.max(1) as f64;
        let f = |k: usize| (self.sums[k] / n).sqrt();
        MeasurementError {
            pos: f(0),
            rot: f(1),
            rate_pos: f(2),
            rate_rot: f(3),
        }
    }
}

/// The metrics and the measurement errors of a run as it goes.
struct WithMeasurement {
    metrics: MetricsAccumulator,
    errors: MeasurementSums,
}

impl crate::sim::Recorder for WithMeasurement {
    fn record(&mut self, x: &crate::sim::Sample<'_>) {
        self.metrics.record(x);
        self.errors.add(x);
    }
}

/// Group of a sensing study: the controller from the pose sensor.
pub const POSE: &str = "pose";
/// Group of a sensing study: the controller from the cable encoders.
pub const CABLE_LENGTHS: &str = "cable_lengths";

/// One law and group of a sensing study, over the seeds.
#[derive(Debug, Clone, Serialize)]
pub struct SensingSummary {
    /// Law id.
    pub law: String,
    /// Group ([`POSE`] or [`CABLE_LENGTHS`]).
    pub group: String,
    /// Seeds that ran.
    pub runs: usize,
    /// Seeds that failed.
    pub failed: usize,
    /// Mean over the seeds of the RMS |e_pos| [m].
    pub rms_e_pos: f64,
    /// Largest over the seeds [m].
    pub rms_e_pos_max: f64,
    /// Mean RMS |e_rot| [rad].
    pub rms_e_rot: f64,
    /// Mean RMS |ė_pos| [m/s].
    pub rms_edot_pos: f64,
    /// Mean tension chattering [N/s].
    pub chattering: f64,
    /// Mean measurement errors.
    pub measurement: MeasurementError,
}

/// The rows by law and group: one entry per run of consecutive rows of one law and group,
/// in row order, with every row of that law and group.
pub fn by_law_and_group(rows: &[Row]) -> Vec<(String, String, Vec<&Row>)> {
    let mut keys: Vec<(String, String)> = rows
        .iter()
        .map(|r| (r.law.clone(), r.group.clone()))
        .collect();
    keys.dedup();
    keys.into_iter()
        .map(|(law, group)| {
            let mine = rows
                .iter()
                .filter(|r| r.law == law && r.group == group)
                .collect();
            (law, group, mine)
        })
        .collect()
}

fn sensing_of(rows: &[Row]) -> Vec<SensingSummary> {
    by_law_and_group(rows)
        .into_iter()
        .map(|(law, group, mine)| {
            let ok: Vec<(&Metrics, MeasurementError)> = mine
                .iter()
                .filter_map(|r| r.metrics.as_ref().zip(r.measurement))
                .collect();
            let n = ok.len().max(1) as f64;
            let mean = |f: &dyn Fn(&Metrics, &MeasurementError) -> f64| {
                ok.iter().map(|(m, e)| f(m, e)).sum::<f64>() / n
            };
            SensingSummary {
                runs: mine.len(),
                failed: mine.len() - ok.len(),
                rms_e_pos: mean(&|m, _| m.rms_e_pos),
                rms_e_pos_max: ok.iter().map(|(m, _)| m.rms_e_pos).fold(0.0, f64::max),
                rms_e_rot: mean(&|m, _| m.rms_e_rot),
                rms_edot_pos: mean(&|m, _| m.rms_edot_pos),
                chattering: mean(&|m, _| m.chattering),
                measurement: MeasurementError {
                    pos: mean(&|_, e| e.pos),
                    rot: mean(&|_, e| e.rot),
                    rate_pos: mean(&|_, e| e.rate_pos),
                    rate_rot: mean(&|_, e| e.rate_rot),
                },
                law,
                group,
            }
        })
        .collect()
}

#[derive(Deserialize)]
struct FileStudy {
    name: Option<String>,
    description: Option<String>,
    scenario: String,
    laws: Option<Vec<String>>,
}

/// A loaded study.
#[derive(Debug, Clone)]
pub struct Study {
    /// Name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Base scenario.
    pub scenario: Scenario,
    /// Laws compared.
    pub laws: Vec<Law>,
    /// What is varied.
    pub kind: StudyKind,
    /// File it came from.
    pub source: PathBuf,
    /// The scale study's fits, made once ([`Study::scaled`]).
    fits: std::sync::OnceLock<Vec<ScaledFit>>,
}

/// One robot of a scale study: its group label, and the fitted scenario with the amplitude
/// its tracking is judged against [m], or why no scenario was fitted.
#[derive(Debug, Clone)]
pub struct ScaledFit {
    /// `size S, mass M`.
    pub group: String,
    /// Size and mass factors.
    pub factors: (f64, f64),
    /// The fitted scenario and its amplitude, or the fit's error.
    pub fit: Result<(Scenario, f64), crate::fit::FitError>,
}

/// What a scale study measured on one robot and law, over the seeds.
#[derive(Debug, Clone, Serialize)]
pub struct ScaleSummary {
    /// `size S, mass M`.
    pub group: String,
    /// Size factor.
    pub size: f64,
    /// Mass factor.
    pub mass: f64,
    /// Law id.
    pub law: String,
    /// The platform's mass [kg].
    pub platform_mass: f64,
    /// The amplitude the relative error is taken over [m] (0 when no scenario was fitted).
    pub amplitude: f64,
    /// Runs, and those that failed.
    pub runs: usize,
    /// Failed runs.
    pub failed: usize,
    /// Mean and largest RMS |e_pos| [m].
    pub rms_e_pos_mean: f64,
    /// Largest RMS |e_pos| [m].
    pub rms_e_pos_max: f64,
    /// Largest infeasible samples of a run.
    pub infeasible_max: usize,
    /// Largest number of saturated samples of a run.
    pub saturated_max: usize,
    /// Longest saturated run of any run.
    pub longest_saturated_run: usize,
    /// Why no scenario was fitted.
    pub refused: Option<String>,
}

/// One run of a study.
#[derive(Debug, Clone)]
pub struct Case {
    /// Group label (e.g. `mu=constant`), empty if none.
    pub group: String,
    /// The varied value (seed, mass, Te, 0/1 for payload off/on).
    pub value: f64,
    /// The law.
    pub law: Law,
    /// The scenario of this run.
    pub scenario: Scenario,
}

/// The result of one case.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Group label.
    pub group: String,
    /// The varied value.
    pub value: f64,
    /// Law id.
    pub law: String,
    /// Metrics, or None if the run failed.
    pub metrics: Option<Metrics>,
    /// Why the run failed.
    pub error: Option<String>,
    /// Wall time of the run [s].
    pub wall_time: f64,
    /// For a sensing study: how far the measurement was from the true state.
    pub measurement: Option<MeasurementError>,
}

/// Mean and standard deviation of a metric.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Spread {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub std: f64,
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
}

/// The result of a study.
#[derive(Debug, Clone, Serialize)]
pub struct StudyResult {
    /// Study name.
    pub study: String,
    /// Kind.
    pub kind: StudyKind,
    /// Every run.
    pub rows: Vec<Row>,
    /// For Monte Carlo: per law, per metric, mean and spread.
    pub spread: BTreeMap<String, BTreeMap<String, Spread>>,
    /// For Monte Carlo and divergence studies: per law and group, the divergent seeds.
    pub divergence: Vec<DivergenceCount>,
    /// For a sensing study: per law and group, the means over the seeds.
    pub sensing: Vec<SensingSummary>,
    /// For a scale study: per robot and law, what the seeds measured.
    pub scale: Vec<ScaleSummary>,
}

/// Group of a divergence study: the ASTC as the paper gives it (α unbounded, no back-off,
/// v(0) = 0, no saturation of the demanded wrench).
pub const PAPER_LAW: &str = "paper law";
/// Group of a divergence study: the ASTC as shipped (α bounded, back-off, bumpless start on
/// a suspended robot, saturation of an infeasible demand).
pub const BOUNDED: &str = "bounded";

/// How many seeds of one law and group diverged. A run diverges when it fails, when its
/// commanded wrench is infeasible on some sample, when its demanded wrench is saturated to
/// the cables' limits on [`crate::control::INFEASIBLE_RUN_WARNING`] or more consecutive
/// samples, or when its RMS |e_pos| exceeds 3 times the median over the seeds.
#[derive(Debug, Clone, Serialize)]
pub struct DivergenceCount {
    /// Law id.
    pub law: String,
    /// Group.
    pub group: String,
    /// Seeds run.
    pub seeds: usize,
    /// The divergent seeds.
    pub divergent: Vec<u64>,
    /// Seeds with at least one infeasible wrench.
    pub infeasible_runs: usize,
    /// Median RMS |e_pos| over the seeds [m].
    pub median_rms_e_pos: f64,
    /// Largest RMS |e_pos| [m].
    pub max_rms_e_pos: f64,
    /// Largest peak α over the seeds, per axis.
    pub alpha_peak: [f64; 6],
    /// The discrete-time stability limit α_crit = 2 I √μ / Te per axis, with the true
    /// inertia of the plant (control::alpha_bound with factor 1).
    pub alpha_crit: [f64; 6],
    /// Seeds in which σ oscillated at the sample rate (3+ consecutive sign changes outside
    /// the boundary layer) at least once.
    pub oscillating_runs: usize,
    /// Seeds with at least one saturated demand.
    pub saturated_runs: usize,
    /// Most saturated samples in one seed.
    pub max_saturated_steps: usize,
    /// Longest run of consecutive saturated samples over the seeds.
    pub longest_saturated_run: usize,
}

fn divergence_of(base: &Scenario, rows: &[Row]) -> Vec<DivergenceCount> {
    let crit_gains = AstcGains {
        alpha_bound: AlphaBound::Stability,
        alpha_bound_factor: 1.0,
        ..base.gains.astc.clone()
    };
    let scale =
        crate::control::GainScale::for_units(base.gains.units, &Inertial::of(&base.nominal));
    let alpha_crit = alpha_bound(
        &crit_gains,
        &scale,
        &Inertial::of(&base.plant),
        base.sample_period,
    );
    by_law_and_group(rows)
        .into_iter()
        .map(|(law, group, mine)| {
            let mut rms: Vec<f64> = mine
                .iter()
                .filter_map(|r| r.metrics.map(|m| m.rms_e_pos))
                .collect();
            rms.sort_by(f64::total_cmp);
            let median = if rms.is_empty() {
                f64::NAN
            } else if rms.len() % 2 == 1 {
                rms[rms.len() / 2]
            } else {
                0.5 * (rms[rms.len() / 2 - 1] + rms[rms.len() / 2])
            };
            let divergent = mine
                .iter()
                .filter(|r| match &r.metrics {
                    None => true,
                    Some(m) => {
                        m.infeasible_steps > 0
                            || m.longest_saturated_run
                                >= crate::control::INFEASIBLE_RUN_WARNING as usize
                            || m.rms_e_pos > 3.0 * median
                    }
                })
                .map(|r| r.value as u64)
                .collect();
            let mut alpha_peak = [0.0_f64; 6];
            for m in mine.iter().filter_map(|r| r.metrics.as_ref()) {
                for j in 0..6 {
                    alpha_peak[j] = alpha_peak[j].max(m.alpha_peak[j]);
                }
            }
            DivergenceCount {
                seeds: mine.len(),
                divergent,
                infeasible_runs: mine
                    .iter()
                    .filter(|r| r.metrics.is_some_and(|m| m.infeasible_steps > 0))
                    .count(),
                median_rms_e_pos: median,
                max_rms_e_pos: rms.last().copied().unwrap_or(f64::NAN),
                alpha_peak,
                alpha_crit,
                oscillating_runs: mine
                    .iter()
                    .filter(|r| r.metrics.is_some_and(|m| m.oscillation_steps > 0))
                    .count(),
                saturated_runs: mine
                    .iter()
                    .filter(|r| r.metrics.is_some_and(|m| m.saturated_steps > 0))
                    .count(),
                max_saturated_steps: mine
                    .iter()
                    .filter_map(|r| r.metrics.map(|m| m.saturated_steps))
                    .max()
                    .unwrap_or(0),
                longest_saturated_run: mine
                    .iter()
                    .filter_map(|r| r.metrics.map(|m| m.longest_saturated_run))
                    .max()
                    .unwrap_or(0),
                law,
                group,
            }
        })
        .collect()
}

/// One run of a study: its row of the table and, when `keep`, its trace; `sensing` keeps
/// the measurement errors too.
fn run_case(c: &Case, keep: bool, sensing: bool) -> (Row, Option<Trace>) {
    let t0 = std::time::Instant::now();
    // only the payload figure needs the signals: the other studies accumulate
    // the metrics as the run goes (a 1e-5 s run would otherwise hold ~0.85 GB)
    let mut measurement = None;
    let r: Result<(Metrics, Option<Trace>), SimError> = if keep {
        simulate(&c.scenario, c.law, RunOptions::default(), &mut |_, _| {})
            .map(|tr| (Metrics::of(&tr), Some(tr)))
    } else if sensing {
        let mut acc = WithMeasurement {
            metrics: MetricsAccumulator::new(c.scenario.plant.cables()),
            errors: MeasurementSums::default(),
        };
        let r = simulate_into(
            &c.scenario,
            c.law,
            RunOptions::default(),
            &mut acc,
            &mut |_, _| {},
        );
        measurement = Some(acc.errors.finish());
        r.map(|()| (acc.metrics.finish(), None))
    } else {
        let mut acc = MetricsAccumulator::new(c.scenario.plant.cables());
        simulate_into(
            &c.scenario,
            c.law,
            RunOptions::default(),
            &mut acc,
            &mut |_, _| {},
        )
        .map(|()| (acc.finish(), None))
    };
    let wall = t0.elapsed().as_secs_f64();
    let error_free = r.is_ok();
    let (metrics, error, trace) = match r {
        Ok((m, tr)) => (Some(m), None, tr),
        Err(e) => (None, Some(e.to_string()), None),
    };
    (
        Row {
            group: c.group.clone(),
            value: c.value,
            law: c.law.id().into(),
            metrics,
            error,
            wall_time: wall,
            measurement: measurement.filter(|_| error_free),
        },
        trace,
    )
}

/// The laws named by a study file's `laws` (`astc_ff`, …); an unknown name is a problem
/// at its key `laws[i]`.
fn parse_laws(names: &[String], problems: &mut Vec<Problem>) -> Vec<Law> {
    names
        .iter()
        .enumerate()
        .filter_map(|(i, l)| {
            let r = Law::parse(l);
            if r.is_none() {
                problems.push(Problem {
                    key: format!("laws[{}]", i + 1),
                    message: format!("unknown law {l:?}; known: astc_ff, astc, atsmc"),
                });
            }
            r
        })
        .collect()
}

/// The problems of a study's kind keys (seeds, factors, masses, periods, encoders,
/// payload), each with its key.
fn kind_problems(kind: &StudyKind, scenario: &Scenario) -> Vec<Problem> {
    let mut problems = Vec::new();
    match kind {
        StudyKind::MonteCarlo { seeds, .. }
        | StudyKind::Divergence { seeds, .. }
        | StudyKind::Sensing { seeds, .. }
        | StudyKind::Scale { seeds, .. }
            if *seeds == 0 =>
        {
            problems.push(Problem {
                key: "seeds".into(),
                message: "must be >= 1".into(),
            })
        }
        StudyKind::Scale { sizes, masses, .. } => {
            for (key, v) in [("sizes", sizes), ("masses", masses)] {
                if v.is_empty() {
                    problems.push(Problem {
                        key: key.into(),
                        message: "needs at least one factor".into(),
                    });
                }
                for (i, x) in v.iter().enumerate() {
                    if !(x.is_finite() && *x > 0.0) {
                        problems.push(Problem {
                            key: format!("{key}[{}]", i + 1),
                            message: format!("must be finite and > 0, got {x}"),
                        });
                    }
                }
            }
        }
        StudyKind::Mismatch { masses } => {
            for (i, m) in masses.iter().enumerate() {
                if !(m.is_finite() && *m > 0.0) {
                    problems.push(Problem {
                        key: format!("masses[{}]", i + 1),
                        message: format!("must be > 0 kg, got {m}"),
                    });
                }
            }
        }
        StudyKind::Sampling { sample_periods, .. } => {
            for (i, t) in sample_periods.iter().enumerate() {
                if !(t.is_finite() && *t > 0.0) {
                    problems.push(Problem {
                        key: format!("sample_periods[{}]", i + 1),
                        message: format!("must be > 0 s, got {t}"),
                    });
                }
            }
        }
        StudyKind::Sensing { encoders: e, .. } => {
            for (k, v) in [
                (
                    "encoders.cable_length_resolution",
                    e.cable_length_resolution,
                ),
                ("encoders.cable_length_std", e.cable_length_std),
                ("encoders.cable_speed_resolution", e.cable_speed_resolution),
                ("encoders.cable_speed_std", e.cable_speed_std),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    problems.push(Problem {
                        key: k.into(),
                        message: format!("must be finite and >= 0, got {v}"),
                    });
                }
            }
            if scenario.noise.is_none() {
                problems.push(Problem {
                    key: "scenario".into(),
                    message: "a sensing study needs a scenario with [noise]".into(),
                });
            }
        }
        StudyKind::Drives { ea, inertia, .. } => {
            problems.extend(crate::drive_study::problems(scenario, ea, inertia));
        }
        StudyKind::Payload { payload } => {
            for (k, m) in payload.problems() {
                problems.push(Problem {
                    key: format!("payload.{k}"),
                    message: m,
                });
            }
        }
        _ => {}
    }
    problems
}

/// `base` with the noise seed `seed` (when it has noise).
fn seeded(base: &Scenario, seed: u64) -> Scenario {
    let mut s = base.clone();
    if let Some(n) = &mut s.noise {
        n.seed = seed;
    }
    s
}

/// The ASTC gains as the paper gives them: no bound on α, no back-off, v starting at
/// zero, no wrench saturation (the divergence study's group `paper`).
fn as_the_paper_gives(astc: &mut AstcGains) {
    astc.alpha_bound = AlphaBound::None;
    astc.backoff_samples = 0;
    astc.v_init = VInit::Zero;
    astc.wrench_saturation = WrenchSaturation::None;
}

/// `base` on noise seed `seed`, measured by `sensing`, with the cable encoders `e`.
fn sensed(
    base: &Scenario,
    seed: u64,
    sensing: crate::scenario::Sensing,
    e: &EncoderSpec,
) -> Scenario {
    let mut s = base.clone();
    s.measurement = sensing;
    if let Some(n) = &mut s.noise {
        n.seed = seed;
        n.cable_length_resolution = e.cable_length_resolution;
        n.cable_length_std = e.cable_length_std;
        n.cable_speed_resolution = e.cable_speed_resolution;
        n.cable_speed_std = e.cable_speed_std;
    }
    s
}

/// The runs of a sampling study at the sample period `te` for `law`: one per μ law for the
/// ASTC laws (group `mu=constant`, …), one for ATSMC (no group).
fn sampled(base: &Scenario, law: Law, te: f64, mu_laws: &[MuLaw]) -> Vec<(String, Scenario)> {
    let astc = matches!(law, Law::AstcFf | Law::Astc);
    let laws_mu: Vec<Option<MuLaw>> = if astc {
        mu_laws.iter().copied().map(Some).collect()
    } else {
        vec![None]
    };
    laws_mu
        .into_iter()
        .map(|mu| {
            let mut s = base.clone();
            s.sample_period = te;
            s.plant_step = base.plant_step.min(te);
            let group = match mu {
                Some(mu) => {
                    s.gains.astc.mu_law = mu;
                    format!(
                        "mu={}",
                        match mu {
                            MuLaw::Constant => "constant",
                            MuLaw::Proportional => "proportional",
                        }
                    )
                }
                None => String::new(),
            };
            (group, s)
        })
        .collect()
}

impl Study {
    /// Load a study file (scenario path relative to it).
    pub fn load(path: &Path) -> Result<Study, DescriptionError> {
        let (source, text) = DescriptionError::read(path)?;
        // The common keys, then the rest must be exactly one kind's keys.
        let mut table: toml::Table =
            toml::from_str(&text).map_err(|e| crate::robot::toml_error(&source, &text, &e))?;
        let mut common = toml::Table::new();
        for k in ["name", "description", "scenario", "laws"] {
            if let Some(v) = table.remove(k) {
                common.insert(k.to_string(), v);
            }
        }
        let f: FileStudy = common.try_into().map_err(|e: toml::de::Error| {
            DescriptionError::single(&source, "<study>", e.message())
        })?;
        let kind: StudyKind = table
            .try_into()
            .map_err(|e: toml::de::Error| DescriptionError::single(&source, "kind", e.message()))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let scenario = Scenario::load(&dir.join(&f.scenario))
            .map_err(|e| DescriptionError::single(&source, "scenario", e.to_string()))?;
        let mut problems = Vec::new();
        let laws = match f.laws {
            None => scenario.laws.clone(),
            Some(ls) => parse_laws(&ls, &mut problems),
        };
        problems.extend(kind_problems(&kind, &scenario));
        if !problems.is_empty() {
            return Err(DescriptionError { source, problems });
        }
        Ok(Study {
            name: f.name.unwrap_or_else(|| "study".into()),
            description: f.description.unwrap_or_default(),
            scenario,
            laws,
            kind,
            source: path.to_path_buf(),
            fits: std::sync::OnceLock::new(),
        })
    }

    /// The robots of a scale study with their fitted scenarios (empty for other kinds),
    /// fitted once.
    pub fn scaled(&self) -> &[ScaledFit] {
        self.fits.get_or_init(|| match &self.kind {
            StudyKind::Scale { sizes, masses, .. } => {
                let base = &self.scenario;
                let scale = |r: &crate::robot::Robot, l: f64, k: f64, name: &str| {
                    let mut r = r.clone();
                    r.name = name.to_string();
                    for a in r
                        .world_anchors
                        .iter_mut()
                        .chain(r.platform_anchors.iter_mut())
                    {
                        *a *= l;
                    }
                    r.com *= l;
                    r.mass *= k;
                    r.inertia *= k * l * l;
                    r.tension_min *= k;
                    r.tension_max *= k;
                    r
                };
                let pairs: Vec<(f64, f64)> = sizes
                    .iter()
                    .flat_map(|&l| masses.iter().map(move |&k| (l, k)))
                    .collect();
                pairs
                    .par_iter()
                    .map(|&(l, k)| {
                        let group = format!("size {l}, mass {k}");
                        let plant =
                            scale(&base.plant, l, k, &format!("{}-x{l}-m{k}", base.plant.name));
                        let nominal = scale(
                            &base.nominal,
                            l,
                            k,
                            &format!("{}-x{l}-m{k}", base.nominal.name),
                        );
                        let fit = crate::fit::fit(base, plant, nominal, None, &group).map(|f| {
                            let a = f.amplitude;
                            (f.scenario, a)
                        });
                        ScaledFit {
                            group,
                            factors: (l, k),
                            fit,
                        }
                    })
                    .collect()
            }
            _ => Vec::new(),
        })
    }

    /// The runs of the study: for each law, the cases of the study's kind.
    pub fn cases(&self) -> Vec<Case> {
        let mut out = Vec::new();
        for &law in &self.laws {
            self.cases_of(law, &mut out);
        }
        out
    }

    /// The cases of one law, in the order of the study's table.
    fn cases_of(&self, law: Law, out: &mut Vec<Case>) {
        let base = &self.scenario;
        let case = |group: &str, value: f64, scenario: Scenario| Case {
            group: group.into(),
            value,
            law,
            scenario,
        };
        match &self.kind {
            StudyKind::MonteCarlo { seeds, first_seed } => {
                for seed in *first_seed..*first_seed + *seeds {
                    out.push(case("", seed as f64, seeded(base, seed)));
                }
            }
            StudyKind::Divergence {
                seeds, first_seed, ..
            } => {
                let groups: &[&str] = if law == Law::Atsmc {
                    &[""]
                } else {
                    &[PAPER_LAW, BOUNDED]
                };
                for &group in groups {
                    for seed in *first_seed..*first_seed + *seeds {
                        let mut s = seeded(base, seed);
                        if group == PAPER_LAW {
                            as_the_paper_gives(&mut s.gains.astc);
                        }
                        out.push(case(group, seed as f64, s));
                    }
                }
            }
            StudyKind::Sensing {
                seeds,
                first_seed,
                encoders,
            } => {
                for (group, sensing) in [
                    (POSE, crate::scenario::Sensing::Pose),
                    (CABLE_LENGTHS, crate::scenario::Sensing::CableLengths),
                ] {
                    for seed in *first_seed..*first_seed + *seeds {
                        let s = sensed(base, seed, sensing, encoders);
                        out.push(case(group, seed as f64, s));
                    }
                }
            }
            StudyKind::Mismatch { masses } => {
                for &m in masses {
                    let mut s = base.clone();
                    let k = m / base.plant.mass;
                    s.plant.mass = m;
                    s.plant.inertia = base.plant.inertia * k;
                    out.push(case("", m, s));
                }
            }
            StudyKind::Payload { payload } => {
                let mut without = base.clone();
                without.payload = None;
                out.push(case("without payload", 0.0, without));
                let mut with = base.clone();
                with.payload = Some(payload.clone());
                out.push(case("with payload", 1.0, with));
            }
            StudyKind::Scale {
                seeds, first_seed, ..
            } => {
                for f in self.scaled() {
                    let Ok((fitted, _)) = &f.fit else { continue };
                    for seed in *first_seed..*first_seed + *seeds {
                        out.push(case(&f.group, seed as f64, seeded(fitted, seed)));
                    }
                }
            }
            StudyKind::Drives {
                ea,
                inertia,
                mapping_variants,
            } => {
                let cases = crate::drive_study::cases(base, ea, inertia, *mapping_variants);
                for (group, value, s) in cases {
                    out.push(case(group, value, s));
                }
            }
            StudyKind::Sampling {
                sample_periods,
                mu_laws,
            } => {
                for &te in sample_periods {
                    for (group, s) in sampled(base, law, te, mu_laws) {
                        out.push(case(&group, te, s));
                    }
                }
            }
        }
    }

    /// Run every case in parallel; `progress(done, total)` after each case. Traces are kept
    /// only for the payload study (its figure shows them).
    pub fn run(
        &self,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> (StudyResult, Vec<(Case, Trace)>) {
        let cases = self.cases();
        let total = cases.len();
        let done = AtomicUsize::new(0);
        let keep_seeds: &[u64] = match &self.kind {
            StudyKind::Divergence { trace_seeds, .. } => trace_seeds,
            _ => &[],
        };
        let keep_all = matches!(self.kind, StudyKind::Payload { .. });
        let sensing = matches!(self.kind, StudyKind::Sensing { .. });
        let results: Vec<(Row, Option<Trace>)> = cases
            .par_iter()
            .map(|c| {
                let keep = keep_all || keep_seeds.contains(&(c.value as u64));
                let row = run_case(c, keep, sensing);
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(n, total);
                row
            })
            .collect();
        let mut rows = Vec::new();
        let mut traces = Vec::new();
        for (c, (row, tr)) in cases.into_iter().zip(results) {
            rows.push(row);
            if let Some(tr) = tr {
                traces.push((c, tr));
            }
        }
        let spread = if matches!(
            self.kind,
            StudyKind::MonteCarlo { .. } | StudyKind::Divergence { .. }
        ) {
            spread_of(&rows)
        } else {
            BTreeMap::new()
        };
        let sensing_summary = if sensing {
            sensing_of(&rows)
        } else {
            Vec::new()
        };
        let divergence = if matches!(
            self.kind,
            StudyKind::MonteCarlo { .. } | StudyKind::Divergence { .. }
        ) {
            divergence_of(&self.scenario, &rows)
        } else {
            Vec::new()
        };
        let scale = self.scale_summary(&rows);
        (
            StudyResult {
                study: self.name.clone(),
                kind: self.kind.clone(),
                rows,
                spread,
                divergence,
                sensing: sensing_summary,
                scale,
            },
            traces,
        )
    }
}

impl Study {
    /// Per robot and law of a scale study, what its seeds measured (empty for other kinds).
    fn scale_summary(&self, rows: &[Row]) -> Vec<ScaleSummary> {
        let mut out = Vec::new();
        for f in self.scaled() {
            let (l, k) = f.factors;
            for &law in &self.laws {
                let mine: Vec<&Row> = rows
                    .iter()
                    .filter(|r| r.group == f.group && r.law == law.id())
                    .collect();
                let ms: Vec<&Metrics> = mine.iter().filter_map(|r| r.metrics.as_ref()).collect();
                let rms: Vec<f64> = ms.iter().map(|m| m.rms_e_pos).collect();
                let max =
                    |g: &dyn Fn(&Metrics) -> usize| ms.iter().map(|m| g(m)).max().unwrap_or(0);
                out.push(ScaleSummary {
                    group: f.group.clone(),
                    size: l,
                    mass: k,
                    law: law.id().into(),
                    platform_mass: self.scenario.plant.mass * k,
                    amplitude: f.fit.as_ref().map_or(0.0, |(_, a)| *a),
                    runs: mine.len(),
                    failed: mine.len() - ms.len(),
                    rms_e_pos_mean: if rms.is_empty() {
                        f64::NAN
                    } else {
                        rms.iter().sum::<f64>() / rms.len() as f64
                    },
                    rms_e_pos_max: rms.iter().copied().fold(f64::NAN, f64::max),
                    infeasible_max: max(&|m| m.infeasible_steps),
                    saturated_max: max(&|m| m.saturated_steps),
                    longest_saturated_run: max(&|m| m.longest_saturated_run),
                    refused: f.fit.as_ref().err().map(ToString::to_string),
                });
            }
        }
        out
    }
}

/// The metrics as (name, value) pairs, in table order.
pub fn metric_values(m: &Metrics) -> [(&'static str, f64); 12] {
    [
        ("rms_e_pos", m.rms_e_pos),
        ("max_e_pos", m.max_e_pos),
        ("rms_e_rot", m.rms_e_rot),
        ("max_e_rot", m.max_e_rot),
        ("rms_edot_pos", m.rms_edot_pos),
        ("rms_edot_rot", m.rms_edot_rot),
        ("chattering", m.chattering),
        ("tension_min", m.tension_min),
        ("tension_max", m.tension_max),
        ("solver_fallbacks", m.solver_fallbacks as f64),
        ("infeasible_steps", m.infeasible_steps as f64),
        ("saturated_steps", m.saturated_steps as f64),
    ]
}

fn spread_of(rows: &[Row]) -> BTreeMap<String, BTreeMap<String, Spread>> {
    let mut out: BTreeMap<String, BTreeMap<String, Spread>> = BTreeMap::new();
    let mut laws: Vec<&str> = rows.iter().map(|r| r.law.as_str()).collect();
    laws.dedup();
    for law in laws {
        let ms: Vec<&Metrics> = rows
            .iter()
            .filter(|r| r.law == law)
            .filter_map(|r| r.metrics.as_ref())
            .collect();
        if ms.is_empty() {
            continue;
        }
        let mut per = BTreeMap::new();
        for i in 0..11 {
            let vals: Vec<f64> = ms.iter().map(|m| metric_values(m)[i].1).collect();
            let n = vals.len() as f64;
            let mean = vals.iter().sum::<f64>() / n;
            let var = if vals.len() > 1 {
                vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
            } else {
                0.0
            };
            per.insert(
                metric_values(ms[0])[i].0.to_string(),
                Spread {
                    mean,
                    std: var.sqrt(),
                    min: vals.iter().copied().fold(f64::INFINITY, f64::min),
                    max: vals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                },
            );
        }
        out.insert(law.to_string(), per);
    }
    out
}
