//! Studies beyond the paper: many closed-loop runs derived from one scenario, run in
//! parallel over the cores, summarised in a table (markdown and JSON) and plots.
//!
//! A study file (studies/*.toml) names a scenario and a kind:
//! - `monte_carlo`: the same run over many noise seeds; mean and spread of every metric;
//! - `mismatch`: the true mass swept (inertia scaled alike), the nominal model fixed;
//! - `payload`: a payload attached to the true plant during the run (pick-and-place);
//! - `sampling`: the sampling period swept, with both μ laws of the ASTC.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::control::astc::MuLaw;
use crate::control::Law;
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
}

impl Study {
    /// Load a study file (scenario path relative to it).
    pub fn load(path: &Path) -> Result<Study, DescriptionError> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| {
            DescriptionError::single(&source, "<file>", format!("cannot read: {e}"))
        })?;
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
            Some(ls) => ls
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
                .collect(),
        };
        match &kind {
            StudyKind::MonteCarlo { seeds, .. } if *seeds == 0 => problems.push(Problem {
                key: "seeds".into(),
                message: "must be >= 1".into(),
            }),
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
        })
    }

    /// The runs of the study.
    pub fn cases(&self) -> Vec<Case> {
        let mut out = Vec::new();
        let base = &self.scenario;
        for &law in &self.laws {
            match &self.kind {
                StudyKind::MonteCarlo { seeds, first_seed } => {
                    for seed in *first_seed..*first_seed + *seeds {
                        let mut s = base.clone();
                        if let Some(n) = &mut s.noise {
                            n.seed = seed;
                        }
                        out.push(Case {
                            group: String::new(),
                            value: seed as f64,
                            law,
                            scenario: s,
                        });
                    }
                }
                StudyKind::Mismatch { masses } => {
                    for &m in masses {
                        let mut s = base.clone();
                        let k = m / base.plant.mass;
                        s.plant.mass = m;
                        s.plant.inertia = base.plant.inertia * k;
                        out.push(Case {
                            group: String::new(),
                            value: m,
                            law,
                            scenario: s,
                        });
                    }
                }
                StudyKind::Payload { payload } => {
                    let mut without = base.clone();
                    without.payload = None;
                    out.push(Case {
                        group: "without payload".into(),
                        value: 0.0,
                        law,
                        scenario: without,
                    });
                    let mut with = base.clone();
                    with.payload = Some(payload.clone());
                    out.push(Case {
                        group: "with payload".into(),
                        value: 1.0,
                        law,
                        scenario: with,
                    });
                }
                StudyKind::Sampling {
                    sample_periods,
                    mu_laws,
                } => {
                    for &te in sample_periods {
                        let astc = matches!(law, Law::AstcFf | Law::Astc);
                        let laws_mu: Vec<Option<MuLaw>> = if astc {
                            mu_laws.iter().copied().map(Some).collect()
                        } else {
                            vec![None]
                        };
                        for mu in laws_mu {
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
                            out.push(Case {
                                group,
                                value: te,
                                law,
                                scenario: s,
                            });
                        }
                    }
                }
            }
        }
        out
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
        let keep = matches!(self.kind, StudyKind::Payload { .. });
        let results: Vec<(Row, Option<Trace>)> = cases
            .par_iter()
            .map(|c| {
                let t0 = std::time::Instant::now();
                // only the payload figure needs the signals: the other studies accumulate
                // the metrics as the run goes (a 1e-5 s run would otherwise hold ~0.85 GB)
                let r: Result<(Metrics, Option<Trace>), SimError> = if keep {
                    simulate(&c.scenario, c.law, RunOptions::default(), &mut |_, _| {})
                        .map(|tr| (Metrics::of(&tr), Some(tr)))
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
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(n, total);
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
                    },
                    trace,
                )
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
        let spread = if matches!(self.kind, StudyKind::MonteCarlo { .. }) {
            spread_of(&rows)
        } else {
            BTreeMap::new()
        };
        (
            StudyResult {
                study: self.name.clone(),
                kind: self.kind.clone(),
                rows,
                spread,
            },
            traces,
        )
    }
}

/// The metrics as (name, value) pairs, in table order.
pub fn metric_values(m: &Metrics) -> [(&'static str, f64); 11] {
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
