//! CdprReference: the paper's reference trajectory (with exact first and second
//! derivatives) and external-wrench profile as an FMI 2.0 Co-Simulation FMU. The variable
//! table and the mapping to [`cdpr::reference`]; outputs depend on time only.
//!
//! Per axis j: `offset[j] + trajectory_scale · amplitude[j] · sin(2π t / period[j] + phase[j])`;
//! four wrench pulses with raised-cosine edges of `pulse_edge`, scaled by
//! `disturbance_scale` (0 switches them off, as `trajectory_scale = 0` holds the offsets).

#![warn(missing_docs)]
// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr::reference::{Disturbance, RefPoint, ReferenceField, ReferenceProblem, Trajectory};
use cdpr_fmi2::{
    InstanceContext, Log, Model, ModelError, ModelInfo, ModelResult, ValueRef, Variable,
};
use cdpr_fmu_common::{
    accel_unit, cdpr_model_info, discrete_output, pose_unit, rate_unit, wrench_unit, Group, Table,
    AXES,
};
use serde::{Deserialize, Serialize};

/// Number of disturbance pulses.
pub const PULSES: usize = 4;

/// What a value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// Output reference pose j.
    PoseRef(usize),
    /// Output reference rate j.
    PoseDotRef(usize),
    /// Output reference acceleration j.
    PoseDdotRef(usize),
    /// Output external wrench j.
    WrenchExt(usize),
    /// Parameter: scale of every sinusoid.
    TrajectoryScale,
    /// Parameter: scale of every pulse.
    DisturbanceScale,
    /// Parameter: offset of axis j.
    Offset(usize),
    /// Parameter: amplitude of axis j.
    Amplitude(usize),
    /// Parameter: period of axis j.
    Period(usize),
    /// Parameter: phase of axis j.
    Phase(usize),
    /// Parameter: start of pulse p.
    PulseStart(usize),
    /// Parameter: end of pulse p.
    PulseEnd(usize),
    /// Parameter: edge duration of every pulse.
    PulseEdge,
    /// Parameter: wrench component j of pulse p.
    PulseWrench(usize, usize),
}

/// The variable table, built once.
pub fn table() -> &'static Table<Key> {
    static T: cdpr_fmi2::UnloadCell<Table<Key>> = cdpr_fmi2::UnloadCell::new();
    T.get_or_init(build_table)
}

fn build_table() -> Table<Key> {
    let tr = Trajectory::paper();
    let d = Disturbance::paper();
    let mut t = Table::new();
    let outs: [Group<Key>; 4] = [
        ("pose_ref", Key::PoseRef, pose_unit, "reference pose z1,d"),
        (
            "pose_dot_ref",
            Key::PoseDotRef,
            rate_unit,
            "reference rate z2,d (exact derivative)",
        ),
        (
            "pose_ddot_ref",
            Key::PoseDdotRef,
            accel_unit,
            "reference acceleration ż2,d (exact second derivative)",
        ),
        (
            "wrench_ext",
            Key::WrenchExt,
            wrench_unit,
            "external wrench ζ (force world frame, torque about the platform origin)",
        ),
    ];
    for (name, key, unit, what) in outs {
        for j in 0..6 {
            t.real(key(j), |vr| {
                discrete_output(format!("{name}[{}]", j + 1), vr, Some(unit(j))).describe(format!(
                    "{what}, {}",
                    if name == "wrench_ext" {
                        ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"][j]
                    } else {
                        AXES[j]
                    }
                ))
            });
        }
    }
    t.real(Key::TrajectoryScale, |vr| {
        Variable::parameter("trajectory_scale", vr, 1.0, None)
            .describe("scale of every sinusoidal amplitude (1 = the paper, 0 = hold the offsets)")
    });
    t.real(Key::DisturbanceScale, |vr| {
        Variable::parameter("disturbance_scale", vr, 1.0, None)
            .describe("scale of every disturbance pulse (1 = the paper, 0 = no disturbance)")
    });
    for j in 0..6 {
        let a = &tr.axes[j];
        let s = a.terms[0];
        t.real(Key::Offset(j), |vr| {
            Variable::parameter(
                format!("offset[{}]", j + 1),
                vr,
                a.offset,
                Some(pose_unit(j)),
            )
            .describe(format!("constant part of the reference, {}", AXES[j]))
        });
        t.real(Key::Amplitude(j), |vr| {
            Variable::parameter(
                format!("amplitude[{}]", j + 1),
                vr,
                s.amplitude,
                Some(pose_unit(j)),
            )
            .describe(format!("amplitude of the sinusoid, {}", AXES[j]))
        });
        t.real(Key::Period(j), |vr| {
            Variable::parameter(format!("period[{}]", j + 1), vr, s.period, Some("s"))
                .describe(format!("period of the sinusoid, {} (> 0)", AXES[j]))
        });
        t.real(Key::Phase(j), |vr| {
            Variable::parameter(format!("phase[{}]", j + 1), vr, s.phase, Some("rad"))
                .describe(format!("phase of the sinusoid, {}", AXES[j]))
        });
    }
    for (p, pulse) in d.pulses.iter().enumerate() {
        t.real(Key::PulseStart(p), |vr| {
            Variable::parameter(
                format!("pulse_start[{}]", p + 1),
                vr,
                pulse.start,
                Some("s"),
            )
            .describe(format!("pulse {}: start of the rising edge", p + 1))
        });
        t.real(Key::PulseEnd(p), |vr| {
            Variable::parameter(format!("pulse_end[{}]", p + 1), vr, pulse.end, Some("s"))
                .describe(format!("pulse {}: start of the falling edge", p + 1))
        });
        for j in 0..6 {
            t.real(Key::PulseWrench(p, j), |vr| {
                Variable::parameter(
                    format!("pulse_wrench[{},{}]", p + 1, j + 1),
                    vr,
                    pulse.wrench[j],
                    Some(wrench_unit(j)),
                )
                .describe(format!(
                    "pulse {}: wrench component {}",
                    p + 1,
                    ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"][j]
                ))
            });
        }
    }
    t.real(Key::PulseEdge, |vr| {
        Variable::parameter("pulse_edge", vr, d.pulses[0].edge, Some("s"))
            .describe("duration of the raised-cosine edges of every pulse (>= 0)")
    });
    t
}

/// The reference FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ReferenceFmu {
    trajectory: Trajectory,
    disturbance: Disturbance,
    time: f64,
    /// The outputs at `time`, computed once per time (None = to compute).
    outputs: Option<(RefPoint, [f64; 6])>,
}

impl ReferenceFmu {
    fn outputs(&mut self) -> &(RefPoint, [f64; 6]) {
        let (tr, d, t) = (&self.trajectory, &self.disturbance, self.time);
        self.outputs
            .get_or_insert_with(|| (tr.eval(t), d.eval(t).into()))
    }
}

/// The FMU variable of a library field (every axis has one term, every pulse the same edge).
fn variable_of(f: ReferenceField) -> String {
    use ReferenceField as F;
    match f {
        F::TrajectoryScale => "trajectory_scale".into(),
        F::DisturbanceScale => "disturbance_scale".into(),
        F::Offset(j) => format!("offset[{}]", j + 1),
        F::Amplitude(j, _) => format!("amplitude[{}]", j + 1),
        F::Period(j, _) => format!("period[{}]", j + 1),
        F::Phase(j, _) => format!("phase[{}]", j + 1),
        F::PulseStart(p) => format!("pulse_start[{}]", p + 1),
        F::PulseEnd(p) => format!("pulse_end[{}]", p + 1),
        F::PulseEdge(_) => "pulse_edge".into(),
        F::PulseWrench(p, j) => format!("pulse_wrench[{},{}]", p + 1, j + 1),
    }
}

/// Refuse a value whose `field` the library's validation finds bad (the value is not set).
fn refuse_if(r: Result<(), Vec<ReferenceProblem>>, field: ReferenceField) -> ModelResult<()> {
    let same = |a: ReferenceField| {
        a == field
            || matches!(
                (a, field),
                (ReferenceField::PulseEdge(_), ReferenceField::PulseEdge(_))
            )
    };
    match r
        .err()
        .and_then(|ps| ps.into_iter().find(|p| same(p.field)))
    {
        Some(p) => Err(ModelError::rejected(format!(
            "{} {}; the value was not set",
            variable_of(p.field),
            p.message
        ))),
        None => Ok(()),
    }
}

impl Model for ReferenceFmu {
    fn info() -> ModelInfo {
        let t = table();
        cdpr_model_info(
            "CdprReference",
            "Reference trajectory (pose, rate, acceleration) and external-wrench profile of the paper scenario (Schenk et al., ICSTCC 2015, Sec. IV)",
            t.vars.clone(),
            vec![],
            vec![],
        )
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(Self {
            trajectory: Trajectory::paper(),
            disturbance: Disturbance::paper(),
            time: 0.0,
            outputs: None,
        })
    }

    fn get_real(&mut self, vr: ValueRef) -> ModelResult<f64> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        match key {
            Key::PoseRef(j) => return Ok(self.outputs().0.pose[j]),
            Key::PoseDotRef(j) => return Ok(self.outputs().0.rates[j]),
            Key::PoseDdotRef(j) => return Ok(self.outputs().0.accel[j]),
            Key::WrenchExt(j) => return Ok(self.outputs().1[j]),
            _ => {}
        }
        let tr = &self.trajectory;
        let d = &self.disturbance;
        Ok(match key {
            Key::PoseRef(_) | Key::PoseDotRef(_) | Key::PoseDdotRef(_) | Key::WrenchExt(_) => {
                unreachable!("answered above")
            }
            Key::TrajectoryScale => tr.scale,
            Key::DisturbanceScale => d.scale,
            Key::Offset(j) => tr.axes[j].offset,
            Key::Amplitude(j) => tr.axes[j].terms[0].amplitude,
            Key::Period(j) => tr.axes[j].terms[0].period,
            Key::Phase(j) => tr.axes[j].terms[0].phase,
            Key::PulseStart(p) => d.pulses[p].start,
            Key::PulseEnd(p) => d.pulses[p].end,
            Key::PulseEdge => d.pulses[0].edge,
            Key::PulseWrench(p, j) => d.pulses[p].wrench[j],
        })
    }

    fn set_real(&mut self, vr: ValueRef, v: f64) -> ModelResult<()> {
        let key = table()
            .real_key(vr)
            .ok_or_else(|| ModelError::error(format!("no Real {vr}")))?;
        self.outputs = None;
        let tr = &mut self.trajectory;
        let d = &mut self.disturbance;
        match key {
            Key::TrajectoryScale => tr.scale = v,
            Key::DisturbanceScale => d.scale = v,
            Key::Offset(j) => tr.axes[j].offset = v,
            Key::Amplitude(j) => tr.axes[j].terms[0].amplitude = v,
            Key::Period(j) => {
                let mut t = tr.clone();
                t.axes[j].terms[0].period = v;
                refuse_if(t.validate(), ReferenceField::Period(j, 0))?;
                *tr = t;
            }
            Key::Phase(j) => tr.axes[j].terms[0].phase = v,
            Key::PulseStart(p) => d.pulses[p].start = v,
            Key::PulseEnd(p) => d.pulses[p].end = v,
            Key::PulseEdge => {
                let mut e = d.clone();
                e.pulses.iter_mut().for_each(|p| p.edge = v);
                refuse_if(e.validate(), ReferenceField::PulseEdge(0))?;
                *d = e;
            }
            Key::PulseWrench(p, j) => d.pulses[p].wrench[j] = v,
            _ => return Err(ModelError::error(format!("variable {vr} cannot be set"))),
        }
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = start_time;
        self.outputs = None;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        self.check()
    }

    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        if self.trajectory.axes.iter().any(|a| a.terms.len() != 1)
            || self.disturbance.pulses.len() != PULSES
            || !self.time.is_finite()
        {
            return Err(ModelError::error(format!(
                "the reference needs one term per axis, {PULSES} pulses and a finite time"
            )));
        }
        self.check()
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = t + h;
        self.outputs = None;
        Ok(())
    }
}

impl ReferenceFmu {
    /// The parameters, checked by the library's rules; every bad one named by its variable.
    fn check(&self) -> ModelResult<()> {
        let mut problems = self.trajectory.validate().err().unwrap_or_default();
        problems.extend(self.disturbance.validate().err().unwrap_or_default());
        if problems.is_empty() {
            return Ok(());
        }
        let all: Vec<String> = problems
            .iter()
            .map(|p| format!("{}: {}", variable_of(p.field), p.message))
            .collect();
        Err(ModelError::error(format!(
            "invalid reference parameters: {}",
            all.join("; ")
        )))
    }
}

cdpr_fmi2::export_fmu!(ReferenceFmu);
