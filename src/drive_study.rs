//! The drive study (`kind = "drives"`, studies/drives.toml): the base scenario on the plant
//! with drives (docs/model.md §6) over the cable stiffness EA and the winch inertia J,
//! against the ideal plant (the same scenario with the `[drive]` sections removed), each
//! law; its table says how far each law's RMS error and chattering are from its ideal-plant
//! values, its figure draws those ratios against EA and J.
//!
//! Groups of a law's runs: [`IDEAL`] (value 0), [`EA`] (value EA [N], J of the file),
//! [`INERTIA`] (value J [kg m^2], EA of the file), and with `mapping_variants` three runs
//! at the file's drive data (value its EA): [`UNDAMPED`] (the torque mapping without its
//! stretch damping, `torque_damping` = 0), [`TORQUE_ONLY`] (the drive's own tension loop
//! open: the torque mapping alone) and [`TORQUE_ONLY_UNDAMPED`] (both).
//! Both the true and the nominal drive get the varied value (the controller knows its
//! drives); J is varied by scaling the motor's and the drum's inertia alike.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use crate::control::Law;
use crate::drive::Drive;
use crate::plot::{figure, Panel, PlotError, Series};
use crate::robot::Problem;
use crate::scenario::Scenario;
use crate::study::{Row, Study, StudyKind};

/// Group of the runs on the ideal plant.
pub const IDEAL: &str = "ideal";
/// Group of the runs over the cable stiffness EA.
pub const EA: &str = "EA";
/// Group of the runs over the winch inertia J.
pub const INERTIA: &str = "inertia";
/// Group of the runs without the torque mapping's stretch damping (`torque_damping` = 0).
pub const UNDAMPED: &str = "undamped";
/// Group of the runs with the drive's own tension loop open (the torque mapping alone).
pub const TORQUE_ONLY: &str = "torque only";
/// Group of the runs with the tension loop open and no stretch damping.
pub const TORQUE_ONLY_UNDAMPED: &str = "torque only, undamped";

/// The factor on the ideal-plant RMS position error ASTC+FF must stay within on the
/// drive plant.
pub const TARGET_FACTOR: f64 = 3.0;

/// `base` with `edit` applied to the drive of its plant and of its nominal model.
fn with_drive(base: &Scenario, edit: &dyn Fn(&mut Drive)) -> Scenario {
    let mut s = base.clone();
    for r in [&mut s.plant, &mut s.nominal] {
        if let Some(d) = r.drive.as_mut() {
            edit(d);
        }
    }
    s
}

/// `drive` with its inertia at the drum axis i² J_motor + J_drum set to `j` [kg m^2], both
/// parts scaled alike.
fn set_inertia(drive: &mut Drive, j: f64) {
    let k = j / drive.inertia();
    drive.motor_inertia *= k;
    drive.drum_inertia *= k;
}

/// The runs of one law: (group, value, scenario), in the order of the table.
pub fn cases(
    base: &Scenario,
    ea: &[f64],
    inertia: &[f64],
    mapping_variants: bool,
) -> Vec<(&'static str, f64, Scenario)> {
    let mut out = Vec::new();
    let mut ideal = base.clone();
    ideal.plant.drive = None;
    ideal.nominal.drive = None;
    out.push((IDEAL, 0.0, ideal));
    for &v in ea {
        out.push((EA, v, with_drive(base, &|d| d.ea = v)));
    }
    for &j in inertia {
        out.push((INERTIA, j, with_drive(base, &|d| set_inertia(d, j))));
    }
    if mapping_variants {
        let value = base.plant.drive.map_or(0.0, |d| d.ea);
        let undamped = |d: &mut Drive| d.torque_damping = 0.0;
        let open = |d: &mut Drive| {
            d.tension_kp = 0.0;
            d.tension_kd = 0.0;
        };
        out.push((UNDAMPED, value, with_drive(base, &undamped)));
        out.push((TORQUE_ONLY, value, with_drive(base, &open)));
        let both = with_drive(&with_drive(base, &open), &undamped);
        out.push((TORQUE_ONLY_UNDAMPED, value, both));
    }
    out
}

/// The problems of a drive study's keys: a base scenario whose plant and nominal robots both
/// have a `[drive]`, at least one value in `ea` or `inertia`, each finite and > 0.
pub fn problems(base: &Scenario, ea: &[f64], inertia: &[f64]) -> Vec<Problem> {
    let mut out = Vec::new();
    if base.plant.drive.is_none() || base.nominal.drive.is_none() {
        out.push(Problem {
            key: "scenario".into(),
            message: "a drive study needs a scenario whose plant and nominal robots have a [drive]"
                .into(),
        });
    }
    if ea.is_empty() && inertia.is_empty() {
        out.push(Problem {
            key: "ea".into(),
            message: "needs at least one value in ea or inertia".into(),
        });
    }
    for (key, values, unit) in [("ea", ea, "N"), ("inertia", inertia, "kg m^2")] {
        for (i, v) in values.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                out.push(Problem {
                    key: format!("{key}[{}]", i + 1),
                    message: format!("must be finite and > 0 {unit}, got {v}"),
                });
            }
        }
    }
    out
}

/// One run of a drive study against its law's ideal-plant run.
#[derive(Debug, Clone, Serialize)]
pub struct DriveSummary {
    /// Law id.
    pub law: String,
    /// Group ([`EA`], [`INERTIA`], [`UNDAMPED`], [`TORQUE_ONLY`], [`TORQUE_ONLY_UNDAMPED`]).
    pub group: String,
    /// EA [N] or J [kg m^2].
    pub value: f64,
    /// RMS |e_pos| [m] (NaN when the run failed).
    pub rms_e_pos: f64,
    /// RMS |e_pos| over the law's ideal-plant RMS |e_pos| [-].
    pub rms_e_pos_ratio: f64,
    /// RMS |e_rot| over the ideal plant's [-].
    pub rms_e_rot_ratio: f64,
    /// Chattering of the commanded tensions over the ideal plant's [-].
    pub chattering_ratio: f64,
    /// Why the run failed.
    pub error: Option<String>,
}

/// Per law and drive run, the ratios to the law's ideal-plant run (rows of other groups
/// than [`IDEAL`]; NaN where a run failed).
pub fn summary(rows: &[Row]) -> Vec<DriveSummary> {
    rows.iter()
        .filter(|r| r.group != IDEAL)
        .map(|r| {
            let ideal = rows
                .iter()
                .find(|x| x.law == r.law && x.group == IDEAL)
                .and_then(|x| x.metrics);
            let ratio = |get: fn(&crate::metrics::Metrics) -> f64| match (&r.metrics, &ideal) {
                (Some(m), Some(i)) => get(m) / get(i),
                _ => f64::NAN,
            };
            DriveSummary {
                law: r.law.clone(),
                group: r.group.clone(),
                value: r.value,
                rms_e_pos: r.metrics.map_or(f64::NAN, |m| m.rms_e_pos),
                rms_e_pos_ratio: ratio(|m| m.rms_e_pos),
                rms_e_rot_ratio: ratio(|m| m.rms_e_rot),
                chattering_ratio: ratio(|m| m.chattering),
                error: r.error.clone(),
            }
        })
        .collect()
}

/// The drive study's section of `study.md`: per law and run, RMS errors and chattering
/// over the ideal plant's, and whether ASTC+FF on the file's drive data stays within
/// [`TARGET_FACTOR`] times its ideal-plant RMS position error.
pub fn markdown(study: &Study, rows: &[Row]) -> String {
    let StudyKind::Drives { .. } = &study.kind else {
        return String::new();
    };
    let file_ea = study.scenario.plant.drive.map_or(f64::NAN, |d| d.ea);
    let mut s = String::from(
        "## On the drive plant against the ideal plant\n\n\
         Ratios of each run's metric to the same law's on the ideal plant (group `ideal`).\n\n\
         | law | group | EA [N] or J [kg m²] | RMS \\|e_pos\\| [mm] | / ideal | RMS \\|e_rot\\| / ideal | chattering / ideal |\n\
         |---|---|---:|---:|---:|---:|---:|\n",
    );
    let sums = summary(rows);
    for d in &sums {
        match &d.error {
            None => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {:e} | {:.3} | {:.2} | {:.2} | {:.2} |",
                    d.law,
                    d.group,
                    d.value,
                    d.rms_e_pos * 1e3,
                    d.rms_e_pos_ratio,
                    d.rms_e_rot_ratio,
                    d.chattering_ratio
                );
            }
            Some(e) => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {:e} | failed: {} | | | |",
                    d.law,
                    d.group,
                    d.value,
                    e.replace('|', "\\|")
                );
            }
        }
    }
    let at_file = sums
        .iter()
        .find(|d| d.law == Law::AstcFf.id() && d.group == EA && d.value == file_ea);
    match at_file {
        Some(d) if d.error.is_none() => {
            let _ = writeln!(
                s,
                "\nASTC+FF on the file's drive data (EA = {file_ea:e} N): {:.2} × its ideal-plant RMS |e_pos| ({}within the target of {TARGET_FACTOR}×).",
                d.rms_e_pos_ratio,
                if d.rms_e_pos_ratio <= TARGET_FACTOR { "" } else { "NOT " }
            );
        }
        _ => {
            let _ = writeln!(
                s,
                "\nASTC+FF on the file's drive data: no run at the file's EA = {file_ea:e} N (add it to `ea`)."
            );
        }
    }
    s.push('\n');
    s
}

/// The drive study's figure: log10 of RMS |e_pos| and of the chattering over the ideal
/// plant's, against log10 EA and against J, one line per law, with the ideal plant's line
/// (0) and, for the RMS error, the target's (log10 3); into `path`.
pub fn draw(study: &Study, rows: &[Row], path: &Path) -> Result<(), PlotError> {
    let sums = summary(rows);
    let mut laws: Vec<&str> = sums.iter().map(|d| d.law.as_str()).collect();
    laws.dedup();
    type Get = fn(&DriveSummary) -> f64;
    let metrics: [(&str, Get); 2] = [
        ("log10(RMS |e_pos| / ideal)", |d| d.rms_e_pos_ratio.log10()),
        ("log10(chattering / ideal)", |d| d.chattering_ratio.log10()),
    ];
    type Axis = (&'static str, &'static str, fn(f64) -> f64);
    let axes: [Axis; 2] = [
        (EA, "log10(EA / 1 N)", f64::log10),
        (INERTIA, "J at the drum axis [kg m^2]", |x| x),
    ];
    let mut panels = Vec::new();
    for (name, get) in metrics {
        for (group, x_label, fx) in axes {
            let mut series: Vec<Series> = laws
                .iter()
                .map(|law| {
                    let pts: Vec<(f64, f64)> = sums
                        .iter()
                        .filter(|d| d.law == *law && d.group == group && get(d).is_finite())
                        .map(|d| (fx(d.value), get(d)))
                        .collect();
                    Series {
                        label: law.to_string(),
                        x: pts.iter().map(|p| p.0).collect(),
                        y: pts.iter().map(|p| p.1).collect(),
                    }
                })
                .collect();
            let xs: Vec<f64> = series.iter().flat_map(|s| s.x.iter().copied()).collect();
            let (lo, hi) = xs
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                    (a.min(*x), b.max(*x))
                });
            if lo < hi {
                let lines: &[(&str, f64)] = if name.contains("RMS") {
                    &[("ideal plant", 0.0), ("3x (target)", TARGET_FACTOR.log10())]
                } else {
                    &[("ideal plant", 0.0)]
                };
                for &(label, y) in lines {
                    series.push(Series {
                        label: label.into(),
                        x: vec![lo, hi],
                        y: vec![y, y],
                    });
                }
            }
            panels.push(Panel {
                title: format!("{name} against {group}"),
                x_label: x_label.into(),
                y_label: name.into(),
                series,
                legend: true,
                ..Default::default()
            });
        }
    }
    figure(
        path,
        &format!("Study {} — {}", study.name, study.description),
        &panels,
        2,
        1400,
        1000,
    )
}
