//! Outputs of runs and studies: `timeseries.csv`, `metrics.json`, `summary.json`,
//! `summary.md` and the paper's figures.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::claims::{sigma_dot, Claim};
use crate::control::Law;
use crate::metrics::Metrics;
use crate::plot::{figure, Panel, PlotError, Series};
use crate::scenario::Scenario;
use crate::sim::Trace;

/// Errors of writing outputs.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// File system error.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// A figure failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io {
        path: path.display().to_string(),
        source,
    }
}

const AX: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];

/// Write the trace as CSV: one row per control sample.
pub fn write_timeseries(trace: &Trace, path: &Path) -> Result<(), ReportError> {
    let f = std::fs::File::create(path).map_err(io(path))?;
    let mut w = std::io::BufWriter::new(f);
    w.write_all(timeseries_header(trace.cables).as_bytes())
        .map_err(io(path))?;
    let mut rows = Vec::with_capacity(1 << 20);
    for start in (0..trace.len()).step_by(1000) {
        rows.clear();
        timeseries_rows(trace, start..(start + 1000).min(trace.len()), &mut rows);
        w.write_all(&rows).map_err(io(path))?;
    }
    w.flush().map_err(io(path))
}

/// The header row of timeseries.csv (with its newline) for a robot of `cables` cables.
pub fn timeseries_header(cables: usize) -> String {
    let mut header = vec!["time".to_string()];
    for group in [
        "ref",
        "ref_dot",
        "ref_ddot",
        "pose",
        "pose_dot",
        "pose_meas",
        "pose_dot_meas",
        "e",
        "edot",
        "sigma",
        "alpha",
        "wrench",
        "wrench_ff",
        "wrench_sm",
        "wrench_ext",
    ] {
        for a in AX {
            header.push(format!("{group}_{a}"));
        }
    }
    for i in 1..=cables {
        header.push(format!("tension_{i}"));
    }
    header.push("tension_status".into());
    header.join(",") + "\n"
}

/// Append the timeseries.csv rows of the samples `range` of `trace` to `out`.
pub fn timeseries_rows(trace: &Trace, range: std::ops::Range<usize>, out: &mut Vec<u8>) {
    let mut fmt = zmij::Buffer::new();
    for k in range {
        push_f64(out, &mut fmt, trace.time[k]);
        let r = &trace.reference[k];
        for v in [
            &r.pose,
            &r.pose_dot,
            &r.accel,
            &trace.pose[k],
            &trace.pose_dot[k],
            &trace.measured[k].pose,
            &trace.measured[k].pose_dot,
            &trace.error[k],
            &trace.error_rate[k],
            &trace.sigma[k],
            &trace.alpha[k],
            &trace.wrench[k],
            &trace.wrench_ff[k],
            &trace.wrench_sm[k],
            &trace.disturbance[k],
        ] {
            for &x in v.iter() {
                out.push(b',');
                push_f64(out, &mut fmt, x);
            }
        }
        for &x in trace.tensions(k) {
            out.push(b',');
            push_f64(out, &mut fmt, x);
        }
        out.push(b',');
        out.extend_from_slice(
            itoa::Buffer::new()
                .format(trace.status[k].code())
                .as_bytes(),
        );
        out.push(b'\n');
    }
}

/// timeseries.csv written on a thread of its own while the run goes on: the run hands over
/// its samples in chunks ([`TimeseriesStream::send`]), the thread formats and writes them
/// (the same text as [`write_timeseries`]). The file is written as `<path>.partial` and
/// renamed by [`TimeseriesStream::finish`]; a run that fails leaves no file
/// ([`TimeseriesStream::abandon`]).
#[derive(Debug)]
pub struct TimeseriesStream {
    tx: Option<std::sync::mpsc::SyncSender<Trace>>,
    writer: Option<std::thread::JoinHandle<Result<(), ReportError>>>,
    partial: PathBuf,
    path: PathBuf,
}

impl TimeseriesStream {
    /// Start writing `path` for a robot of `cables` cables.
    pub fn create(path: &Path, cables: usize) -> Result<Self, ReportError> {
        let mut partial = path.as_os_str().to_owned();
        partial.push(".partial");
        let partial = PathBuf::from(partial);
        let file = std::fs::File::create(&partial).map_err(io(&partial))?;
        // a few chunks in flight: the run never waits unless the disk is slower than it
        let (tx, rx) = std::sync::mpsc::sync_channel::<Trace>(4);
        let p = partial.clone();
        let writer = std::thread::spawn(move || {
            let mut w = std::io::BufWriter::with_capacity(1 << 20, file);
            w.write_all(timeseries_header(cables).as_bytes())
                .map_err(io(&p))?;
            let mut rows = Vec::with_capacity(1 << 20);
            for chunk in rx {
                rows.clear();
                timeseries_rows(&chunk, 0..chunk.len(), &mut rows);
                w.write_all(&rows).map_err(io(&p))?;
            }
            w.flush().map_err(io(&p))
        });
        Ok(Self {
            tx: Some(tx),
            writer: Some(writer),
            partial,
            path: path.to_path_buf(),
        })
    }

    /// Hand over a chunk of samples (written after the previous ones). When the writer has
    /// failed the chunk is dropped; the error comes from [`TimeseriesStream::finish`].
    pub fn send(&mut self, chunk: Trace) {
        if let Some(tx) = &self.tx {
            if tx.send(chunk).is_err() {
                self.tx = None;
            }
        }
    }

    fn join(&mut self) -> Result<(), ReportError> {
        self.tx = None;
        match self.writer.take().map(std::thread::JoinHandle::join) {
            None | Some(Ok(Ok(()))) => Ok(()),
            Some(Ok(Err(e))) => Err(e),
            Some(Err(_)) => Err(ReportError::Io {
                path: self.partial.display().to_string(),
                source: std::io::Error::other("the writer thread panicked"),
            }),
        }
    }

    /// Wait for every row to be written, then give the file its name. On an error (the
    /// writer failed, the rename failed) the partial file is removed.
    pub fn finish(mut self) -> Result<(), ReportError> {
        self.join()?;
        std::fs::rename(&self.partial, &self.path).map_err(io(&self.path))?;
        self.partial = PathBuf::new();
        Ok(())
    }

    /// Stop writing and remove the partial file (the run failed).
    pub fn abandon(self) {
        drop(self);
    }
}

impl Drop for TimeseriesStream {
    /// Unless [`TimeseriesStream::finish`] renamed it, the partial file goes (a run that
    /// failed or panicked leaves no file).
    fn drop(&mut self) {
        let _ = self.join();
        if !self.partial.as_os_str().is_empty() {
            let _ = std::fs::remove_file(&self.partial);
        }
    }
}

/// Append `x` to `out` as the shortest decimal text that reads back to the same f64 (zmij, the Żmij algorithm):
/// positional notation from 1e-5 to 1e16 (`0.25`, `-12.5`, `3.0`), an exponent outside it
/// (`1.5e-7`, `2.0e20`); `NaN`, `inf` and `-inf` for the non-finite values. Every CSV
/// reader (pandas, numpy, Python's `float`, Rust's `str::parse`) reads it exactly.
pub fn push_f64(out: &mut Vec<u8>, buf: &mut zmij::Buffer, x: f64) {
    if x.is_finite() {
        out.extend_from_slice(buf.format_finite(x).as_bytes());
    } else if x.is_nan() {
        out.extend_from_slice(b"NaN");
    } else if x > 0.0 {
        out.extend_from_slice(b"inf");
    } else {
        out.extend_from_slice(b"-inf");
    }
}

/// Write any serializable value as pretty JSON.
pub fn write_json<T: Serialize>(value: &T, path: &Path) -> Result<(), ReportError> {
    let text = serde_json::to_string_pretty(value).expect("serializable");
    std::fs::write(path, text + "\n").map_err(io(path))
}

/// `metrics.json` of a single run.
#[derive(Debug, Serialize)]
pub struct RunReport<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Law id.
    pub law: &'a str,
    /// Control samples.
    pub samples: usize,
    /// Sampling period [s].
    pub sample_period: f64,
    /// The metrics.
    pub metrics: Metrics,
}

/// `summary.json` of the paper study.
#[derive(Debug, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Metrics per law id.
    pub laws: BTreeMap<String, Metrics>,
    /// The five claims.
    pub claims: Vec<Claim>,
}

/// A metric of a run, read from its [`Metrics`].
type Getter<T> = fn(&Metrics) -> T;

/// The metrics table in markdown.
pub fn metrics_table(metrics: &BTreeMap<Law, Metrics>) -> String {
    let mut s = String::new();
    s.push_str("| metric | unit |");
    for l in metrics.keys() {
        let _ = write!(s, " {} |", l.label());
    }
    s.push_str("\n|---|---|");
    for _ in metrics {
        s.push_str("---:|");
    }
    s.push('\n');
    // the measured values: name, unit, decimals, value in that unit
    let values: [(&str, &str, usize, Getter<f64>); 9] = [
        ("RMS \\|e_pos\\|", "mm", 3, |m| m.rms_e_pos * 1e3),
        ("max \\|e_pos\\|", "mm", 3, |m| m.max_e_pos * 1e3),
        ("RMS \\|e_rot\\|", "mrad", 3, |m| m.rms_e_rot * 1e3),
        ("max \\|e_rot\\|", "mrad", 3, |m| m.max_e_rot * 1e3),
        ("RMS \\|ė_pos\\|", "mm/s", 2, |m| m.rms_edot_pos * 1e3),
        ("RMS \\|ė_rot\\|", "mrad/s", 2, |m| m.rms_edot_rot * 1e3),
        ("tension chattering", "N/s", 0, |m| m.chattering),
        ("min tension", "N", 1, |m| m.tension_min),
        ("max tension", "N", 1, |m| m.tension_max),
    ];
    // the counters, in samples
    let counts: [(&str, Getter<usize>); 7] = [
        ("solver fallbacks", |m| m.solver_fallbacks),
        ("infeasible steps", |m| m.infeasible_steps),
        ("longest infeasible run", |m| m.longest_infeasible_run),
        ("guard: saturated wrench", |m| m.saturated_steps),
        ("longest saturated run", |m| m.longest_saturated_run),
        ("guard: α at its bound", |m| m.alpha_at_bound_steps),
        ("guard: sample-rate oscillation", |m| m.oscillation_steps),
    ];
    for (name, unit, decimals, get) in values {
        row(&mut s, name, unit, metrics, |m| {
            format!("{:.*}", decimals, get(m))
        });
    }
    for (name, get) in counts {
        row(&mut s, name, "steps", metrics, |m| get(m).to_string());
    }
    s
}

/// One row of [`metrics_table`]: the metric's name, its unit, its value per law.
fn row(
    s: &mut String,
    name: &str,
    unit: &str,
    metrics: &BTreeMap<Law, Metrics>,
    get: impl Fn(&Metrics) -> String,
) {
    let _ = write!(s, "| {name} | {unit} |");
    for m in metrics.values() {
        let _ = write!(s, " {} |", get(m));
    }
    s.push('\n');
}

/// The guard's section of `summary.md`: for each law that reached a limit of the
/// controller (α at its bound, σ oscillating at the sample rate, 10 or more consecutive
/// infeasible wrenches), a warning line; one line saying none did otherwise.
pub fn guard_markdown(metrics: &BTreeMap<Law, Metrics>) -> String {
    let mut s = String::from("\n## Guard\n\n");
    let mut any = false;
    for (law, m) in metrics {
        let mut parts = Vec::new();
        if m.alpha_at_bound_steps > 0 {
            parts.push(format!(
                "α at its stability bound on {} samples",
                m.alpha_at_bound_steps
            ));
        }
        if m.oscillation_steps > 0 {
            parts.push(format!(
                "σ oscillating at the sample rate on {} samples",
                m.oscillation_steps
            ));
        }
        if m.longest_infeasible_run >= crate::control::INFEASIBLE_RUN_WARNING as usize {
            parts.push(format!(
                "{} consecutive infeasible wrenches",
                m.longest_infeasible_run
            ));
        }
        if m.saturated_steps > 0 {
            parts.push(format!(
                "demanded wrench infeasible and saturated to the cables' limits on {} samples (longest run {})",
                m.saturated_steps, m.longest_saturated_run
            ));
        }
        if !parts.is_empty() {
            any = true;
            let _ = writeln!(
                s,
                "- **warning**, {}: {} (see docs/divergence.md)",
                law.label(),
                parts.join("; ")
            );
        }
    }
    if !any {
        s.push_str("No law reached a limit of the controller (α bound, sample-rate oscillation, a run of infeasible wrenches, a saturated wrench).\n");
    }
    s
}

/// `summary.md` of the paper study.
pub fn summary_markdown(
    scenario: &Scenario,
    metrics: &BTreeMap<Law, Metrics>,
    claims: &[Claim],
) -> String {
    let mut s = format!(
        "# Study `{}`\n\n{}\n\nDuration {} s, Te = {} s, plant RK4 substep {} s, {} cables.\n\n## Metrics\n\n",
        scenario.name,
        scenario.description,
        scenario.duration,
        scenario.sample_period,
        scenario.plant_step,
        scenario.plant.cables()
    );
    s.push_str(&metrics_table(metrics));
    s.push_str(&guard_markdown(metrics));
    s.push_str("\n## The paper's claims\n\n| # | claim | holds | evidence |\n|---|---|---|---|\n");
    for c in claims {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            c.id,
            c.statement,
            if c.holds { "yes" } else { "**no**" },
            c.evidence.replace('|', "\\|")
        );
    }
    s
}

fn series6(
    trace: &Trace,
    get: &dyn Fn(usize) -> nalgebra::Vector6<f64>,
    names: &[&str; 6],
) -> Vec<Series> {
    (0..6)
        .map(|j| Series {
            label: names[j].to_string(),
            x: trace.time.clone(),
            y: (0..trace.len()).map(|k| get(k)[j]).collect(),
        })
        .collect()
}

fn tension_series(trace: &Trace, t0: f64, t1: f64) -> Vec<Series> {
    let idx: Vec<usize> = (0..trace.len())
        .filter(|&k| trace.time[k] >= t0 && trace.time[k] <= t1)
        .collect();
    (0..trace.cables)
        .map(|i| Series {
            label: format!("t{}", i + 1),
            x: idx.iter().map(|&k| trace.time[k]).collect(),
            y: idx.iter().map(|&k| trace.tensions(k)[i]).collect(),
        })
        .collect()
}

const NAMES: [&str; 6] = ["x", "y", "z", "φ", "θ", "ψ"];

/// Window of the tension zoom figure [s]: the onset of the second disturbance pulse.
pub const ZOOM_WINDOW: (f64, f64) = (3.4, 3.7);

/// Draw the paper's figures (Figs. 2-6 and a tension zoom) into `dir`; returns the files.
pub fn paper_figures(
    scenario: &Scenario,
    traces: &BTreeMap<Law, Trace>,
    dir: &Path,
) -> Result<Vec<String>, ReportError> {
    let Some(any) = traces.values().next() else {
        return Ok(Vec::new());
    };
    // the figures are independent: drawn side by side (rayon), listed in this order
    type Job<'a> = Box<dyn Fn() -> Result<Option<PathBuf>, ReportError> + Sync + 'a>;
    let jobs: [Job; 6] = [
        Box::new(|| fig2_reference(scenario, any, dir).map(Some)),
        Box::new(|| fig3_disturbance(any, dir).map(Some)),
        Box::new(|| fig4_sigma(traces, dir)),
        Box::new(|| fig5_comparison(scenario, traces, dir).map(Some)),
        Box::new(|| fig5_tension_zoom(traces, dir).map(Some)),
        Box::new(|| fig6_alpha(traces, dir)),
    ];
    let figures: Vec<Option<PathBuf>> = {
        use rayon::prelude::*;
        jobs.par_iter().map(|job| job()).collect::<Result<_, _>>()?
    };
    Ok(figures
        .into_iter()
        .flatten()
        .map(|f| f.display().to_string())
        .collect())
}

const TIME: &str = "time [s]";

/// Fig. 2: the reference z1,d.
fn fig2_reference(scenario: &Scenario, any: &Trace, dir: &Path) -> Result<PathBuf, ReportError> {
    let f = dir.join("fig2_reference.png");
    figure(
        &f,
        &format!("Fig. 2 — desired trajectory z1,d ({})", scenario.name),
        &[Panel::new(
            "z1,d",
            TIME,
            "[m, rad]",
            series6(any, &|k| any.reference[k].pose, &NAMES),
        )],
        1,
        1000,
        500,
    )?;
    Ok(f)
}

/// Fig. 3: the external disturbance ζ.
fn fig3_disturbance(any: &Trace, dir: &Path) -> Result<PathBuf, ReportError> {
    let f = dir.join("fig3_disturbance.png");
    figure(
        &f,
        "Fig. 3 — external disturbance ζ",
        &[Panel::new(
            "ζ (force world frame, torque about O_E)",
            TIME,
            "[N, N m]",
            series6(any, &|k| any.disturbance[k], &NAMES),
        )],
        1,
        1000,
        500,
    )?;
    Ok(f)
}

/// Fig. 4: σ and σ̇ of ASTC+FF (none when ASTC+FF was not run).
fn fig4_sigma(traces: &BTreeMap<Law, Trace>, dir: &Path) -> Result<Option<PathBuf>, ReportError> {
    let Some(tr) = traces.get(&Law::AstcFf) else {
        return Ok(None);
    };
    let sd = sigma_dot(tr);
    let f = dir.join("fig4_sigma.png");
    figure(
        &f,
        "Fig. 4 — sliding variable with ASTC+FF",
        &[
            Panel::new(
                "(a) σ",
                TIME,
                "σ [m/s, rad/s]",
                series6(tr, &|k| tr.sigma[k], &NAMES),
            ),
            Panel::new(
                "(b) σ̇ (differences over Te)",
                TIME,
                "σ̇ [m/s², rad/s²]",
                series6(tr, &|k| sd[k], &NAMES),
            ),
        ],
        1,
        1000,
        800,
    )?;
    Ok(Some(f))
}

/// Fig. 5: e, ė and the tensions per law, side by side on the same axes.
fn fig5_comparison(
    scenario: &Scenario,
    traces: &BTreeMap<Law, Trace>,
    dir: &Path,
) -> Result<PathBuf, ReportError> {
    let mut panels = Vec::new();
    let (mut e_lo, mut e_hi, mut v_lo, mut v_hi) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for tr in traces.values() {
        for k in 0..tr.len() {
            e_lo = e_lo.min(tr.error[k].min());
            e_hi = e_hi.max(tr.error[k].max());
            v_lo = v_lo.min(tr.error_rate[k].min());
            v_hi = v_hi.max(tr.error_rate[k].max());
        }
    }
    for (row, (what, unit)) in [("e", "[m, rad]"), ("ė", "[m/s, rad/s]"), ("t", "[N]")]
        .into_iter()
        .enumerate()
    {
        for (law, tr) in traces {
            let (series, y_range) = match row {
                0 => (series6(tr, &|k| tr.error[k], &NAMES), Some((e_lo, e_hi))),
                1 => (
                    series6(tr, &|k| tr.error_rate[k], &NAMES),
                    Some((v_lo, v_hi)),
                ),
                _ => (
                    tension_series(tr, f64::NEG_INFINITY, f64::INFINITY),
                    Some((
                        scenario.nominal.tension_min.min(0.0),
                        9000.0f64.min(scenario.nominal.tension_max),
                    )),
                ),
            };
            panels.push(Panel {
                title: format!("{what} — {}", law.label()),
                x_label: TIME.into(),
                y_label: format!("{what} {unit}"),
                series,
                y_range,
                legend: row < 2,
            });
        }
    }
    let f = dir.join("fig5_comparison.png");
    figure(
        &f,
        "Fig. 5 — tracking errors and cable tensions per controller (same axes)",
        &panels,
        traces.len(),
        520 * traces.len() as u32,
        1100,
    )?;
    Ok(f)
}

/// The tension of one cable (the one that chatters most under the last law) around the onset
/// of pulse 2, per law on the same axes.
fn fig5_tension_zoom(traces: &BTreeMap<Law, Trace>, dir: &Path) -> Result<PathBuf, ReportError> {
    let last = traces.values().last().expect("non-empty");
    let cable = (0..last.cables)
        .max_by(|&a, &b| {
            let ch = |i: usize| {
                (1..last.len())
                    .map(|k| (last.tensions(k)[i] - last.tensions(k - 1)[i]).abs())
                    .sum::<f64>()
            };
            ch(a).total_cmp(&ch(b))
        })
        .unwrap_or(0);
    let (z0, z1) = ZOOM_WINDOW;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for tr in traces.values() {
        for k in (0..tr.len()).filter(|&k| tr.time[k] >= z0 && tr.time[k] <= z1) {
            lo = lo.min(tr.tensions(k)[cable]);
            hi = hi.max(tr.tensions(k)[cable]);
        }
    }
    let panels: Vec<Panel> = traces
        .iter()
        .map(|(law, tr)| {
            let idx: Vec<usize> = (0..tr.len())
                .filter(|&k| tr.time[k] >= z0 && tr.time[k] <= z1)
                .collect();
            Panel {
                title: format!("cable {} — {}", cable + 1, law.label()),
                x_label: TIME.into(),
                y_label: "t [N]".into(),
                series: vec![Series {
                    label: format!("t{}", cable + 1),
                    x: idx.iter().map(|&k| tr.time[k]).collect(),
                    y: idx.iter().map(|&k| tr.tensions(k)[cable]).collect(),
                }],
                y_range: lo.is_finite().then_some((lo, hi)),
                legend: false,
            }
        })
        .collect();
    let f = dir.join("fig5_tension_zoom.png");
    figure(
        &f,
        &format!(
            "Tension of cable {} around the onset of pulse 2, {z0}-{z1} s (chattering)",
            cable + 1
        ),
        &panels,
        traces.len(),
        520 * traces.len() as u32,
        450,
    )?;
    Ok(f)
}

/// Fig. 6: the adaptive gains α of the ASTC laws (none when neither was run).
fn fig6_alpha(traces: &BTreeMap<Law, Trace>, dir: &Path) -> Result<Option<PathBuf>, ReportError> {
    let panels: Vec<Panel> = [Law::AstcFf, Law::Astc]
        .iter()
        .filter_map(|l| traces.get(l).map(|tr| (l, tr)))
        .map(|(law, tr)| {
            Panel::new(
                format!("α — {}", law.label()),
                TIME,
                "α",
                series6(tr, &|k| tr.alpha[k], &NAMES),
            )
        })
        .collect();
    if panels.is_empty() {
        return Ok(None);
    }
    let f = dir.join("fig6_alpha.png");
    let n = panels.len();
    figure(
        &f,
        "Fig. 6 — adaptive gain α",
        &panels,
        1,
        1000,
        450 * n as u32,
    )?;
    Ok(Some(f))
}

/// The divergence table of a study: per law and group, how many seeds diverged (which), the
/// median and largest RMS |e_pos|, the peak α against the stability limit.
pub fn divergence_markdown(d: &[crate::study::DivergenceCount]) -> String {
    markdown_table(d, "## Divergences\n\nA run diverges when it fails, commands an infeasible wrench on some sample, saturates its demanded wrench to the cables' limits on 10 or more consecutive samples, or its RMS |e_pos| exceeds 3x the median over the seeds. α_crit = 2 I √μ / Te is the discrete-time stability limit with the plant's true inertia I per axis (docs/divergence.md).\n\n| law | group | seeds | divergent | divergent seeds | runs with infeasible wrenches | runs with sample-rate oscillation | runs with saturated wrenches (most samples, longest run) | median RMS \\|e_pos\\| [mm] | max RMS \\|e_pos\\| [mm] | peak α / α_crit, worst axis |\n|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|\n", |s, c| {
            let (j, ratio) = (0..6)
                .map(|j| (j, c.alpha_peak[j] / c.alpha_crit[j]))
                .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
            let seeds: Vec<String> = c.divergent.iter().map(|x| x.to_string()).collect();
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} ({}, {}) | {:.3} | {:.3} | {:.2} ({}: {:.0} / {:.0}) |",
                c.law,
                if c.group.is_empty() { "-" } else { &c.group },
                c.seeds,
                c.divergent.len(),
                if seeds.is_empty() {
                    "-".into()
                } else {
                    seeds.join(", ")
                },
                c.infeasible_runs,
                c.oscillating_runs,
                c.saturated_runs,
                c.max_saturated_steps,
                c.longest_saturated_run,
                c.median_rms_e_pos * 1e3,
                c.max_rms_e_pos * 1e3,
                ratio,
                NAMES[j],
                c.alpha_peak[j],
                c.alpha_crit[j]
            );
    })
}

/// A markdown section: `head` (its title and the table's header) and one line per row
/// written by `line`, then a blank line; nothing when there are no rows.
fn markdown_table<T>(rows: &[T], head: &str, line: impl Fn(&mut String, &T)) -> String {
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from(head);
    for r in rows {
        line(&mut s, r);
    }
    s.push('\n');
    s
}

/// The figure of one seed of a divergence study: α of every axis against its stability
/// limit, for the paper's law and the bounded one (ASTC+FF), and, sample by sample around
/// the first sample-rate oscillation of the paper's law, σ and u_SM on that axis (the
/// period-2 signature).
fn divergence_figure(
    study: &crate::study::Study,
    seed: u64,
    runs: &[&(crate::study::Case, Trace)],
    path: &Path,
) -> Result<(), ReportError> {
    use crate::control::astc::{AlphaBound, AstcGains};
    let base = &study.scenario;
    let crit_gains = AstcGains {
        alpha_bound: AlphaBound::Stability,
        alpha_bound_factor: 1.0,
        ..base.gains.astc.clone()
    };
    let crit = crate::control::alpha_bound(
        &crit_gains,
        &crate::control::GainScale::for_units(
            base.gains.units,
            &crate::dynamics::Inertial::of(&base.nominal),
        ),
        &crate::dynamics::Inertial::of(&base.plant),
        base.sample_period,
    );
    let t = "time [s]";
    let mut panels = Vec::new();
    for (c, tr) in runs.iter().map(|r| (&r.0, &r.1)) {
        if c.law != Law::AstcFf {
            continue;
        }
        let mut series = series6(tr, &|k| tr.alpha[k], &NAMES);
        for (label, j) in [("α_crit φ", 3), ("α_crit x", 0)] {
            series.push(Series {
                label: label.into(),
                x: vec![0.0, base.duration],
                y: vec![crit[j]; 2],
            });
        }
        panels.push(Panel::new(
            format!("α, {} ({}), seed {seed}", c.law.label(), c.group),
            t,
            "α",
            series,
        ));
    }
    // the first sample-rate oscillation of the paper's law
    let paper = runs
        .iter()
        .find(|r| r.0.law == Law::AstcFf && r.0.group == crate::study::PAPER_LAW);
    if let Some((_, tr)) = paper.map(|r| (&r.0, &r.1)) {
        let first = (0..tr.len()).find_map(|k| {
            tr.guard[k]
                .oscillating
                .iter()
                .position(|&o| o)
                .map(|j| (k, j))
        });
        if let Some((k, j)) = first {
            let (k0, k1) = (k.saturating_sub(40), (k + 60).min(tr.len() - 1));
            let x: Vec<f64> = (k0..=k1).map(|i| tr.time[i]).collect();
            panels.push(Panel::new(
                format!(
                    "σ_{} sample by sample at the first sample-rate oscillation (paper law)",
                    NAMES[j]
                ),
                t,
                "σ",
                vec![Series {
                    label: format!("σ_{}", NAMES[j]),
                    x: x.clone(),
                    y: (k0..=k1).map(|i| tr.sigma[i][j]).collect(),
                }],
            ));
            panels.push(Panel::new(
                format!("u_SM,{} (paper law)", NAMES[j]),
                t,
                "u_SM [N, N m]",
                vec![Series {
                    label: format!("u_SM,{}", NAMES[j]),
                    x,
                    y: (k0..=k1).map(|i| tr.wrench_sm[i][j]).collect(),
                }],
            ));
        }
    }
    figure(
        path,
        &format!("Study {}: divergence, seed {seed}", study.name),
        &panels,
        2,
        1400,
        900,
    )?;
    Ok(())
}

/// `study.md`: one row per (group, value), per law the main metrics; for a Monte Carlo
/// study, also the mean ± standard deviation of every metric.
pub fn study_markdown(study: &crate::study::Study, result: &crate::study::StudyResult) -> String {
    use crate::study::StudyKind;
    let mut s = format!(
        "# Study `{}`\n\n{}\n\nBase scenario `{}`: {} s at Te = {} s.\n\n",
        study.name,
        study.description,
        study.scenario.name,
        study.scenario.duration,
        study.scenario.sample_period
    );
    let value_name = match &study.kind {
        StudyKind::Mismatch { .. } => "true mass [kg]",
        StudyKind::Payload { .. } => "payload",
        StudyKind::Sampling { .. } => "Te [s]",
        StudyKind::Drives { .. } => "EA [N] or J [kg m²]",
        // the Monte Carlo, divergence, sensing and scale studies: one run per seed
        _ => "seed",
    };
    if !result.spread.is_empty() {
        s.push_str("## Mean ± standard deviation over the seeds [min, max]\n\n| metric |");
        for law in result.spread.keys() {
            let _ = write!(s, " {law} |");
        }
        s.push_str("\n|---|");
        for _ in result.spread.keys() {
            s.push_str("---:|");
        }
        s.push('\n');
        if let Some(first) = result.spread.values().next() {
            for metric in first.keys() {
                let _ = write!(s, "| {metric} |");
                for per in result.spread.values() {
                    let v = per[metric];
                    let _ = write!(
                        s,
                        " {:.4e} ± {:.2e} [{:.4e}, {:.4e}] |",
                        v.mean, v.std, v.min, v.max
                    );
                }
                s.push('\n');
            }
        }
        s.push('\n');
    }
    s.push_str(&divergence_markdown(&result.divergence));
    s.push_str(&sensing_markdown(&result.sensing));
    s.push_str(&scale_markdown(&result.scale));
    s.push_str(&crate::drive_study::markdown(study, &result.rows));
    s.push_str("## Every run\n\n");
    let _ = writeln!(
        s,
        "| law | group | {value_name} | RMS \\|e_pos\\| [mm] | max \\|e_pos\\| [mm] | RMS \\|e_rot\\| [mrad] | RMS \\|ė_pos\\| [mm/s] | chattering [N/s] | tensions [N] | fallbacks | infeasible | saturated | wall [s] |"
    );
    s.push_str("|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|\n");
    for r in &result.rows {
        let value = match &study.kind {
            StudyKind::Payload { .. } => if r.value > 0.5 { "on" } else { "off" }.to_string(),
            StudyKind::Sampling { .. } => format!("{:e}", r.value),
            _ => format!("{}", r.value),
        };
        match (&r.metrics, &r.error) {
            (Some(m), _) => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {value} | {:.3} | {:.3} | {:.3} | {:.2} | {:.0} | [{:.0}, {:.0}] | {} | {} | {} | {:.2} |",
                    r.law, r.group, m.rms_e_pos * 1e3, m.max_e_pos * 1e3, m.rms_e_rot * 1e3,
                    m.rms_edot_pos * 1e3, m.chattering, m.tension_min, m.tension_max,
                    m.solver_fallbacks, m.infeasible_steps, m.saturated_steps, r.wall_time
                );
            }
            (None, e) => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {value} | failed: {} | | | | | | | | | {:.2} |",
                    r.law,
                    r.group,
                    e.as_deref().unwrap_or("?").replace('|', "\\|"),
                    r.wall_time
                );
            }
        }
    }
    s
}

/// The table of a sensing study: per law, pose against cable-length sensing, the tracking
/// error and what the controller measured (forward-kinematics error, velocity noise).
fn sensing_markdown(rows: &[crate::study::SensingSummary]) -> String {
    markdown_table(rows, "## Pose sensing against cable-length sensing (means over the seeds)\n\n| law | measurement | runs (failed) | RMS \\|e_pos\\| [mm] | worst seed [mm] | ratio to pose | RMS \\|e_rot\\| [mrad] | RMS \\|ė_pos\\| [mm/s] | chattering [N/s] | measured pose error [mm] | [mrad] | measured rate error [mm/s] | [mrad/s] |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n", |s, r| {
            let pose = rows
                .iter()
                .find(|p| p.law == r.law && p.group == crate::study::POSE)
                .map_or(f64::NAN, |p| p.rms_e_pos);
            let m = &r.measurement;
            let _ = writeln!(
                s,
                "| {} | {} | {} ({}) | {:.3} | {:.3} | {:.2} | {:.3} | {:.2} | {:.0} | {:.4} | {:.4} | {:.3} | {:.3} |",
                r.law,
                r.group,
                r.runs,
                r.failed,
                r.rms_e_pos * 1e3,
                r.rms_e_pos_max * 1e3,
                r.rms_e_pos / pose,
                r.rms_e_rot * 1e3,
                r.rms_edot_pos * 1e3,
                r.chattering,
                m.pos * 1e3,
                m.rot * 1e3,
                m.rate_pos * 1e3,
                m.rate_rot * 1e3
            );
    })
}

/// The table of a scale study: per robot and law, over the seeds, the RMS |e_pos| (mean and
/// largest), the largest relative error (over the fitted amplitude), infeasible and
/// saturated samples; a robot `cdpr scenario` could not fit, with why.
fn scale_markdown(rows: &[crate::study::ScaleSummary]) -> String {
    markdown_table(rows, "## Across scale\n\nThe relative error is RMS |e_pos| over the fitted motion's largest translation amplitude (the paper robot: 1.74e-4; 10 times: 1.74e-3).\n\n| size | mass | platform [kg] | law | runs (failed) | amplitude [m] | RMS \\|e_pos\\| mean / max [mm] | relative, max | infeasible, max | saturated, max | longest saturated run |\n|---:|---:|---:|---|---|---:|---|---:|---:|---:|---:|\n", |s, r| {
            if let Some(why) = &r.refused {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | no scenario: {} | | | | | | |",
                    r.size,
                    r.mass,
                    r.platform_mass,
                    r.law,
                    why.replace('|', "\\|")
                );
                return;
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} ({}) | {:.4} | {:.4} / {:.4} | {:.3e} | {} | {} | {} |",
                r.size,
                r.mass,
                r.platform_mass,
                r.law,
                r.runs,
                r.failed,
                r.amplitude,
                r.rms_e_pos_mean * 1e3,
                r.rms_e_pos_max * 1e3,
                r.rms_e_pos_max / r.amplitude,
                r.infeasible_max,
                r.saturated_max,
                r.longest_saturated_run
            );
    })
}

/// Figures of a study: metrics against the varied value (one line per law and group), or
/// for the payload study the error over time with and without the payload.
pub fn study_figures(
    study: &crate::study::Study,
    result: &crate::study::StudyResult,
    traces: &[(crate::study::Case, Trace)],
    dir: &Path,
) -> Result<Vec<String>, ReportError> {
    use crate::study::StudyKind;
    let mut files = Vec::new();
    if let StudyKind::Payload { payload } = &study.kind {
        let panels = payload_panels(payload, traces);
        let f = dir.join("payload_errors.png");
        figure(&f, &format!("Study {}", study.name), &panels, 1, 1100, 900)?;
        files.push(f.display().to_string());
        return Ok(files);
    }
    if let StudyKind::Drives { .. } = &study.kind {
        let f = dir.join(format!("{}.png", study.name));
        crate::drive_study::draw(study, &result.rows, &f)?;
        files.push(f.display().to_string());
        return Ok(files);
    }
    if let StudyKind::Divergence { trace_seeds, .. } = &study.kind {
        for &seed in trace_seeds {
            let mine: Vec<&(crate::study::Case, Trace)> = traces
                .iter()
                .filter(|(c, _)| c.value as u64 == seed)
                .collect();
            if !mine.is_empty() {
                let f = dir.join(format!("divergence_seed{seed}.png"));
                divergence_figure(study, seed, &mine, &f)?;
                files.push(f.display().to_string());
            }
        }
    }
    let panels = metric_panels(study, result);
    let f = dir.join(format!("{}.png", study.name));
    figure(
        &f,
        &format!("Study {} — {}", study.name, study.description),
        &panels,
        2,
        1400,
        1000,
    )?;
    files.push(f.display().to_string());
    Ok(files)
}

/// The payload study's panels: |e_pos| and |e_rot| over time, with and without the payload.
fn payload_panels(
    payload: &crate::scenario::PayloadSpec,
    traces: &[(crate::study::Case, Trace)],
) -> Vec<Panel> {
    let mut panels = Vec::new();
    for (what, f) in [
        (
            "|e_pos| [m]",
            (|tr: &Trace, k: usize| tr.error[k].fixed_rows::<3>(0).norm())
                as fn(&Trace, usize) -> f64,
        ),
        ("|e_rot| [rad]", |tr: &Trace, k: usize| {
            tr.error[k].fixed_rows::<3>(3).norm()
        }),
    ] {
        let series = traces
            .iter()
            .map(|(c, tr)| Series {
                label: format!("{} {}", c.law.label(), c.group),
                x: tr.time.clone(),
                y: (0..tr.len()).map(|k| f(tr, k)).collect(),
            })
            .collect();
        panels.push(Panel::new(
            format!(
                "{what}, payload {} kg at t = {} s",
                payload.mass, payload.time
            ),
            "time [s]",
            what,
            series,
        ));
    }
    panels
}

/// A study's panels of four metrics against the varied value, one line per law and group.
fn metric_panels(study: &crate::study::Study, result: &crate::study::StudyResult) -> Vec<Panel> {
    use crate::study::StudyKind;
    let log_x = matches!(study.kind, StudyKind::Sampling { .. });
    let x_label = match &study.kind {
        StudyKind::MonteCarlo { .. }
        | StudyKind::Divergence { .. }
        | StudyKind::Sensing { .. }
        | StudyKind::Scale { .. } => "noise seed",
        StudyKind::Mismatch { .. } => "true mass [kg] (nominal 50 kg)",
        StudyKind::Sampling { .. } => "log10(Te / 1 s)",
        StudyKind::Payload { .. } | StudyKind::Drives { .. } => "",
    };
    let groups = crate::study::by_law_and_group(&result.rows);
    let metrics: [(&str, Getter<f64>); 4] = [
        ("RMS |e_pos| [m]", |m| m.rms_e_pos),
        ("RMS |e_rot| [rad]", |m| m.rms_e_rot),
        ("RMS |ė_pos| [m/s]", |m| m.rms_edot_pos),
        ("chattering [N/s]", |m| m.chattering),
    ];
    metrics
        .iter()
        .map(|(name, get)| {
            Panel::new(
                name.to_string(),
                x_label,
                name.to_string(),
                groups
                    .iter()
                    .map(|(law, group, mine)| {
                        let pts: Vec<(f64, f64)> = mine
                            .iter()
                            .filter_map(|r| {
                                r.metrics.as_ref().map(|m| {
                                    (if log_x { r.value.log10() } else { r.value }, get(m))
                                })
                            })
                            .collect();
                        Series {
                            label: format!("{law} {group}").trim().to_string(),
                            x: pts.iter().map(|p| p.0).collect(),
                            y: pts.iter().map(|p| p.1).collect(),
                        }
                    })
                    .collect(),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::push_f64;
    use rand::{Rng, SeedableRng};

    fn check(x: f64) {
        let mut out = Vec::new();
        push_f64(&mut out, &mut zmij::Buffer::new(), x);
        let text = String::from_utf8(out).unwrap();
        let back: f64 = text.parse().unwrap();
        if x.is_nan() {
            assert!(back.is_nan(), "{text}");
        } else {
            // the same f64, the sign of zero included
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e} written as {text}");
        }
    }

    #[test]
    fn push_f64_writes_the_shortest_text_that_reads_back() {
        let mut out = Vec::new();
        let mut buf = zmij::Buffer::new();
        for (x, text) in [
            (0.0, "0.0"),
            (-0.0, "-0.0"),
            (0.25, "0.25"),
            (-12.5, "-12.5"),
            (1e-7, "1e-7"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            out.clear();
            push_f64(&mut out, &mut buf, x);
            assert_eq!(String::from_utf8_lossy(&out), text);
        }
        for x in [
            1.0,
            0.1,
            1e-5,
            1.5e-300,
            5e-324,
            1e15,
            1e16,
            1e17,
            1.2e21,
            f64::MAX,
            f64::MIN_POSITIVE,
            123456.789,
            1.0137298621705073e15,
        ] {
            check(x);
            check(-x);
        }
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
        for _ in 0..200_000 {
            // Every bit pattern (all exponents), and values of the sizes a run writes.
            check(f64::from_bits(rng.random::<u64>()));
            let m: f64 = rng.random_range(-1.0..1.0);
            check(m * 10f64.powi(rng.random_range(-12..8)));
        }
    }
}
