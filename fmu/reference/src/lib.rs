//! CdprReference: the paper's reference trajectory (with exact first and second
//! derivatives) and external-wrench profile as an FMI 2.0 Co-Simulation FMU: the
//! declaration of its variables on [`cdpr_core::reference`]; outputs depend on time only.
//!
//! Per axis j: `offset[j] + trajectory_scale · amplitude[j] · sin(2π t / period[j] + phase[j])`;
//! wrench pulses (the paper's four, or the scenario's of an FMU packed for a robot) with
//! raised-cosine edges of `pulse_edge`, scaled by `disturbance_scale` (0 switches them off,
//! as `trajectory_scale = 0` holds the offsets).

use cdpr_core::reference::{Disturbance, RefPoint, ReferenceField, ReferenceProblem, Trajectory};
use cdpr_fmu_common::{
    accel_unit, cdpr_vars, pose_unit, rate_unit, wrench_unit, Setup, AXES, WRENCH,
};
use fmi2_export::declare::Vars;
use fmi2_export::{Causality, InstanceContext, Log, Model, ModelError, ModelResult};
use serde::{Deserialize, Serialize};

/// Number of disturbance pulses of the paper's FMU.
pub const PULSES: usize = 4;

/// The start values: the paper's trajectory and pulses, or the scenario's of an FMU packed
/// for a robot, in the FMU's form: one sinusoid per axis (an axis without one gets a
/// sinusoid of amplitude 0, which adds exactly nothing) and one edge for every pulse.
fn starts(setup: Option<&Setup>) -> ModelResult<(Trajectory, Disturbance)> {
    let Some(c) = setup else {
        return Ok((Trajectory::paper(), Disturbance::paper()));
    };
    let (mut tr, d) = (c.scenario.reference.clone(), c.scenario.disturbance.clone());
    const NAMES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
    for (j, a) in tr.axes.iter_mut().enumerate() {
        match a.terms.len() {
            0 => a.terms.push(cdpr_core::reference::Sinusoid {
                amplitude: 0.0,
                period: 1.0,
                phase: 0.0,
            }),
            1 => {}
            n => {
                return Err(ModelError::error(format!(
                "the reference FMU has one sinusoid per axis; reference.{} of the scenario has {n}",
                NAMES[j]
            )))
            }
        }
    }
    let Some(first) = d.pulses.first() else {
        return Err(ModelError::error(
            "the reference FMU needs at least one [[disturbance]] pulse (give one with a zero wrench for none)",
        ));
    };
    if let Some((i, p)) = d
        .pulses
        .iter()
        .enumerate()
        .find(|(_, p)| p.edge != first.edge)
    {
        return Err(ModelError::error(format!(
            "the reference FMU has one pulse_edge for every pulse; disturbance[{}].edge = {} differs from disturbance[1].edge = {}",
            i + 1,
            p.edge,
            first.edge
        )));
    }
    Ok((tr, d))
}

/// The declaration for the paper (`None`) or for the scenario an FMU was packed for.
fn declare_for(setup: Option<&Setup>) -> ModelResult<Vars<CdprReference>> {
    let (tr, d) = starts(setup)?;
    let description = match setup {
        None => "Reference trajectory (pose, rate, acceleration) and external-wrench profile of the paper scenario (Schenk et al., ICSTCC 2015, Sec. IV)".to_string(),
        Some(c) => format!(
            "Reference trajectory (pose, rate, acceleration) and external-wrench profile of the scenario '{}'",
            c.scenario.name
        ),
    };
    Ok(cdpr_vars("CdprReference", &description, setup, |v| {
        declare(v, &tr, &d)
    }))
}

/// The sinusoid of axis j (one per axis in the FMU).
macro_rules! sine {
    ($m:ident, $j:expr) => {
        $m.trajectory.axes[$j].terms[0]
    };
}

/// The variables: one statement each (name, size, causality, unit, start, min, description
/// and the field or getter/setter), value references in this order.
#[rustfmt::skip] // a table: one variable per statement
fn declare(v: &mut Vars<CdprReference>, tr: &Trajectory, d: &Disturbance) {
    let pulses = d.pulses.len();
    v.real("pose_ref").array(6).output().discrete().unit_each(pose_unit)
        .about_each(|j| format!("reference pose z1,d, {}", AXES[j]))
        .get(|m, j| Ok(m.outputs().0.pose[j]));
    v.real("pose_dot_ref").array(6).output().discrete().unit_each(rate_unit)
        .about_each(|j| format!("reference rate z2,d (exact derivative), {}", AXES[j]))
        .get(|m, j| Ok(m.outputs().0.pose_dot[j]));
    v.real("pose_ddot_ref").array(6).output().discrete().unit_each(accel_unit)
        .about_each(|j| format!("reference acceleration ż2,d (exact second derivative), {}", AXES[j]))
        .get(|m, j| Ok(m.outputs().0.accel[j]));
    v.real("wrench_ext").array(6).output().discrete().unit_each(wrench_unit)
        .about_each(|j| format!("external wrench ζ (force world frame, torque about the platform origin), {}", WRENCH[j]))
        .get(|m, j| Ok(m.outputs().1[j]));
    v.real("trajectory_scale").parameter().start(tr.scale)
        .about("scale of every sinusoidal amplitude (1 = the paper, 0 = hold the offsets)")
        .field(|m| &mut m.trajectory.scale);
    v.real("disturbance_scale").parameter().start(d.scale)
        .about("scale of every disturbance pulse (1 = the paper, 0 = no disturbance)")
        .field(|m| &mut m.disturbance.scale);
    // per axis j (the value references interleave the four arrays)
    for j in 0..6 {
        let s = tr.axes[j].terms[0];
        v.real("offset").array(6).at(j).parameter().unit_each(pose_unit).start(tr.axes[j].offset)
            .about_each(|j| format!("constant part of the reference, {}", AXES[j]))
            .access(|m, j| Ok(m.trajectory.axes[j].offset), |m, j, x| { m.trajectory.axes[j].offset = x; Ok(()) });
        v.real("amplitude").array(6).at(j).parameter().unit_each(pose_unit).start(s.amplitude)
            .about_each(|j| format!("amplitude of the sinusoid, {}", AXES[j]))
            .access(|m, j| Ok(sine!(m, j).amplitude), |m, j, x| { sine!(m, j).amplitude = x; Ok(()) });
        v.real("period").array(6).at(j).parameter().unit("s").start(s.period).min(0.0)
            .about_each(|j| format!("period of the sinusoid, {} (> 0)", AXES[j]))
            .access(|m, j| Ok(sine!(m, j).period), |m, j, x| {
                let mut t = m.trajectory.clone();
                t.axes[j].terms[0].period = x;
                refuse_if(t.validate(), ReferenceField::Period(j, 0))?;
                m.trajectory = t;
                Ok(())
            });
        v.real("phase").array(6).at(j).parameter().unit("rad").start(s.phase)
            .about_each(|j| format!("phase of the sinusoid, {}", AXES[j]))
            .access(|m, j| Ok(sine!(m, j).phase), |m, j, x| { sine!(m, j).phase = x; Ok(()) });
    }
    // per pulse p
    for (p, pulse) in d.pulses.iter().enumerate() {
        v.real("pulse_start").array(pulses).at(p).parameter().unit("s").start(pulse.start)
            .about_each(|p| format!("pulse {}: start of the rising edge", p + 1))
            .access(|m, p| Ok(m.disturbance.pulses[p].start), |m, p, x| { m.disturbance.pulses[p].start = x; Ok(()) });
        v.real("pulse_end").array(pulses).at(p).parameter().unit("s").start(pulse.end)
            .about_each(|p| format!("pulse {}: start of the falling edge", p + 1))
            .access(|m, p| Ok(m.disturbance.pulses[p].end), |m, p, x| { m.disturbance.pulses[p].end = x; Ok(()) });
        v.real("pulse_wrench").matrix(pulses, 6).only(6 * p..6 * p + 6).parameter().unit_each(|e| wrench_unit(e % 6))
            .start_each(|e| pulse.wrench[e % 6])
            .about_each(|e| format!("pulse {}: wrench component {}", e / 6 + 1, WRENCH[e % 6]))
            .access(|m, e| Ok(m.disturbance.pulses[e / 6].wrench[e % 6]), |m, e, x| { m.disturbance.pulses[e / 6].wrench[e % 6] = x; Ok(()) });
    }
    v.real("pulse_edge").parameter().unit("s").start(d.pulses[0].edge).min(0.0)
        .about("duration of the raised-cosine edges of every pulse (>= 0)")
        .access(|m, _| Ok(m.disturbance.pulses[0].edge), |m, _, x| {
            let mut e = m.disturbance.clone();
            e.pulses.iter_mut().for_each(|p| p.edge = x);
            refuse_if(e.validate(), ReferenceField::PulseEdge(0))?;
            m.disturbance = e;
            Ok(())
        });
}

/// The reference FMU instance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CdprReference {
    trajectory: Trajectory,
    disturbance: Disturbance,
    time: f64,
    /// The outputs at `time`, computed once per time (None = to compute).
    outputs: Option<(RefPoint, [f64; 6])>,
}

impl CdprReference {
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

impl Model for CdprReference {
    cdpr_fmu_common::declared_from_setup!(declare_for, "the paper's reference");

    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self> {
        let (trajectory, disturbance) = starts(Setup::of(ctx)?.as_ref())?;
        Ok(Self {
            trajectory,
            disturbance,
            time: 0.0,
            outputs: None,
        })
    }

    fn changed(&mut self, _causality: Causality) {
        self.outputs = None;
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = start_time;
        self.outputs = None;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        self.check()
    }

    fn fits(&self, current: &Self) -> ModelResult<()> {
        let (a, b) = (
            self.disturbance.pulses.len(),
            current.disturbance.pulses.len(),
        );
        if a != b {
            return Err(ModelError::error(format!(
                "{a} disturbance pulses, this FMU has {b}"
            )));
        }
        Ok(())
    }

    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        if self.trajectory.axes.iter().any(|a| a.terms.len() != 1)
            || self.disturbance.pulses.is_empty()
            || !self.time.is_finite()
        {
            return Err(ModelError::error(
                "the reference needs one term per axis, a pulse and a finite time",
            ));
        }
        self.check()
    }

    fn save_step(&self, backup: &mut Self, _t: f64, _h: f64) -> bool {
        // a step changes the time (and drops `outputs`, a cache of the functions of time)
        backup.time = self.time;
        true
    }

    fn restore_step(&mut self, backup: &Self) {
        self.time = backup.time;
        self.outputs = None;
    }

    fn step_non_finite(&self) -> Option<fmi2_export::guard::NonFinite> {
        #[derive(Serialize)]
        struct Changed {
            time: f64,
        }
        fmi2_export::guard::first_non_finite(&Changed { time: self.time })
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = t + h;
        self.outputs = None;
        Ok(())
    }
}

impl CdprReference {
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

/// FMI 3.0: Co-Simulation, no cable arrays.
impl fmi3_export::Export3 for CdprReference {}

fmi2_export::export_fmu!(CdprReference);
fmi3_export::export_fmu3!(CdprReference);
