//! Reference trajectories and external-disturbance profiles, with exact derivatives.
//!
//! A trajectory gives, per axis of z1 = [x, y, z, φ, θ, ψ], `offset + Σ amplitude ·
//! sin(2π t / period + phase)`, so its first and second derivatives are exact. A
//! disturbance is a sum of wrench pulses with raised-cosine edges.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// One sinusoidal term `amplitude · sin(2π t / period + phase)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sinusoid {
    /// Amplitude [m or rad].
    pub amplitude: f64,
    /// Period [s] (> 0).
    pub period: f64,
    /// Phase [rad].
    #[serde(default)]
    pub phase: f64,
}

/// One axis: `offset + Σ terms`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// Constant part [m or rad].
    #[serde(default)]
    pub offset: f64,
    /// Sinusoidal terms.
    #[serde(default)]
    pub terms: Vec<Sinusoid>,
}

impl Axis {
    /// Value, first and second derivative at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (mut q, mut qd, mut qdd) = (self.offset, 0.0, 0.0);
        for s in &self.terms {
            let w = TAU / s.period;
            let (sn, cs) = (w * t + s.phase).sin_cos();
            q += s.amplitude * sn;
            qd += s.amplitude * w * cs;
            qdd -= s.amplitude * w * w * sn;
        }
        (q, qd, qdd)
    }
}

/// The reference at one instant: z1d, z2d and ż2d.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RefPoint {
    /// Desired pose z1d = [x, y, z, φ, θ, ψ] [m, rad].
    pub pose: Vector6<f64>,
    /// Desired rates z2d = [ẋ, ẏ, ż, φ̇, θ̇, ψ̇] [m/s, rad/s].
    pub pose_dot: Vector6<f64>,
    /// Desired accelerations ż2d [m/s², rad/s²].
    pub accel: Vector6<f64>,
}

/// Which value of a [`Trajectory`] or a [`Disturbance`] a [`ReferenceProblem`] is about
/// (indices 0-based: axis in x, y, z, φ, θ, ψ order, term, pulse, wrench component).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReferenceField {
    /// `Trajectory::scale`.
    TrajectoryScale,
    /// The offset of an axis.
    Offset(usize),
    /// The amplitude of term `.1` of axis `.0`.
    Amplitude(usize, usize),
    /// The period of term `.1` of axis `.0`.
    Period(usize, usize),
    /// The phase of term `.1` of axis `.0`.
    Phase(usize, usize),
    /// `Disturbance::scale`.
    DisturbanceScale,
    /// The start of a pulse.
    PulseStart(usize),
    /// The end of a pulse (before its start).
    PulseEnd(usize),
    /// The edge of a pulse.
    PulseEdge(usize),
    /// Component `.1` of the wrench of pulse `.0`.
    PulseWrench(usize, usize),
}

/// A bad value found by [`Trajectory::validate`] or [`Disturbance::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceProblem {
    /// Which value.
    pub field: ReferenceField,
    /// What is wrong, e.g. `must be finite and > 0 s, got 0`.
    pub message: String,
}

fn finite(out: &mut Vec<ReferenceProblem>, field: ReferenceField, v: f64) {
    if !v.is_finite() {
        out.push(ReferenceProblem {
            field,
            message: format!("must be finite, got {v}"),
        });
    }
}

/// A 6-axis reference trajectory.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Trajectory {
    /// Axes in the order x, y, z, φ, θ, ψ.
    pub axes: [Axis; 6],
    /// Scale applied to every sinusoidal amplitude (1 = as given, 0 = hold the offsets).
    pub scale: f64,
}

impl Trajectory {
    /// The paper trajectory (docs/model.md §4).
    pub fn paper() -> Self {
        let term = |a: f64, p: f64| Sinusoid {
            amplitude: a,
            period: p,
            phase: 0.0,
        };
        let axis = |offset: f64, a: f64, p: f64| Axis {
            offset,
            terms: vec![term(a, p)],
        };
        Self {
            axes: [
                axis(0.0, 1.5, 10.0),
                axis(0.0, 1.0, 5.0),
                axis(5.5, -1.0, 10.0),
                axis(0.0, 0.05, 10.0),
                axis(0.0, 0.04, 5.0),
                axis(0.0, 0.08, 10.0),
            ],
            scale: 1.0,
        }
    }

    /// Check every value: finite offsets, amplitudes, phases and scale, periods finite and
    /// > 0. Returns every problem found.
    pub fn validate(&self) -> Result<(), Vec<ReferenceProblem>> {
        use ReferenceField as F;
        let mut p = Vec::new();
        finite(&mut p, F::TrajectoryScale, self.scale);
        for (j, a) in self.axes.iter().enumerate() {
            finite(&mut p, F::Offset(j), a.offset);
            for (k, s) in a.terms.iter().enumerate() {
                finite(&mut p, F::Amplitude(j, k), s.amplitude);
                if !(s.period.is_finite() && s.period > 0.0) {
                    p.push(ReferenceProblem {
                        field: F::Period(j, k),
                        message: format!("must be finite and > 0 s, got {}", s.period),
                    });
                }
                finite(&mut p, F::Phase(j, k), s.phase);
            }
        }
        if p.is_empty() {
            Ok(())
        } else {
            Err(p)
        }
    }

    /// z1d, z2d, ż2d at `t`.
    pub fn eval(&self, t: f64) -> RefPoint {
        let mut r = RefPoint::default();
        for (i, a) in self.axes.iter().enumerate() {
            let (q, qd, qdd) = a.eval(t);
            r.pose[i] = a.offset + self.scale * (q - a.offset);
            r.pose_dot[i] = self.scale * qd;
            r.accel[i] = self.scale * qdd;
        }
        r
    }
}

/// A wrench pulse: ramps up with a raised cosine over `[start, start + edge]`, holds, ramps
/// down over `[end, end + edge]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pulse {
    /// Start of the rising edge [s].
    pub start: f64,
    /// Start of the falling edge [s].
    pub end: f64,
    /// Edge duration [s] (>= 0; 0 = a step).
    #[serde(default = "default_edge")]
    pub edge: f64,
    /// Wrench [Fx, Fy, Fz, Tφ, Tθ, Tψ] [N, N m] (force in the world frame, torque about O_E
    /// in the world frame).
    pub wrench: [f64; 6],
}

fn default_edge() -> f64 {
    0.05
}

/// Raised-cosine ramp 0 → 1 over `[0, edge]`.
fn ramp(t: f64, edge: f64) -> f64 {
    if t <= 0.0 {
        0.0
    } else if t >= edge {
        1.0
    } else {
        0.5 * (1.0 - (PI * t / edge).cos())
    }
}

impl Pulse {
    /// Weight in [0, 1] of the pulse at `t`.
    pub fn weight(&self, t: f64) -> f64 {
        ramp(t - self.start, self.edge) - ramp(t - self.end, self.edge)
    }
}

/// The external wrench ζ(t): a sum of pulses, scaled.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Disturbance {
    /// The pulses.
    pub pulses: Vec<Pulse>,
    /// Scale applied to every pulse (1 = as given, 0 = off).
    pub scale: f64,
}

impl Disturbance {
    /// The paper's disturbance (docs/model.md §4, Fig. 3).
    pub fn paper() -> Self {
        let p = |start: f64, wrench: [f64; 6]| Pulse {
            start,
            end: start + 1.0,
            edge: 0.05,
            wrench,
        };
        Self {
            pulses: vec![
                p(1.5, [200.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
                p(3.5, [0.0, -100.0, 300.0, 0.0, 0.0, 0.0]),
                p(5.5, [0.0, 0.0, 0.0, 100.0, 0.0, 50.0]),
                p(7.5, [0.0, 150.0, 0.0, 0.0, -80.0, 0.0]),
            ],
            scale: 1.0,
        }
    }

    /// Check every pulse: finite start <= end, edge finite and >= 0, finite wrench; and a
    /// finite scale. Returns every problem found.
    pub fn validate(&self) -> Result<(), Vec<ReferenceProblem>> {
        use ReferenceField as F;
        let mut p = Vec::new();
        finite(&mut p, F::DisturbanceScale, self.scale);
        for (i, q) in self.pulses.iter().enumerate() {
            finite(&mut p, F::PulseStart(i), q.start);
            if !q.end.is_finite() {
                finite(&mut p, F::PulseEnd(i), q.end);
            } else if q.end < q.start {
                p.push(ReferenceProblem {
                    field: F::PulseEnd(i),
                    message: format!("{} s is before the start {} s", q.end, q.start),
                });
            }
            if !(q.edge.is_finite() && q.edge >= 0.0) {
                p.push(ReferenceProblem {
                    field: F::PulseEdge(i),
                    message: format!("must be finite and >= 0 s, got {}", q.edge),
                });
            }
            for (j, w) in q.wrench.iter().enumerate() {
                finite(&mut p, F::PulseWrench(i, j), *w);
            }
        }
        if p.is_empty() {
            Ok(())
        } else {
            Err(p)
        }
    }

    /// ζ(t).
    pub fn eval(&self, t: f64) -> Vector6<f64> {
        let mut z = Vector6::zeros();
        for p in &self.pulses {
            let w = p.weight(t);
            if w != 0.0 {
                z += Vector6::from(p.wrench) * w;
            }
        }
        z * self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let tr = Trajectory::paper();
        let h = 1e-5;
        for &t in &[0.0, 1.3, 4.7, 9.9] {
            let (a, b, c) = (tr.eval(t - h), tr.eval(t), tr.eval(t + h));
            let fd1 = (c.pose - a.pose) / (2.0 * h);
            let fd2 = (c.pose_dot - a.pose_dot) / (2.0 * h);
            assert!((fd1 - b.pose_dot).norm() < 1e-8, "pose_dot at {t}");
            assert!((fd2 - b.accel).norm() < 1e-7, "accel at {t}");
        }
    }

    #[test]
    fn validate_names_every_bad_value() {
        assert_eq!(Trajectory::paper().validate(), Ok(()));
        assert_eq!(Disturbance::paper().validate(), Ok(()));
        let mut t = Trajectory::paper();
        t.axes[4].terms[0].period = 0.0;
        t.axes[1].offset = f64::NAN;
        t.scale = f64::INFINITY;
        let fields: Vec<ReferenceField> =
            t.validate().unwrap_err().iter().map(|p| p.field).collect();
        assert_eq!(
            fields,
            [
                ReferenceField::TrajectoryScale,
                ReferenceField::Offset(1),
                ReferenceField::Period(4, 0)
            ]
        );
        let mut d = Disturbance::paper();
        d.pulses[2].end = d.pulses[2].start - 0.1;
        d.pulses[0].edge = -1.0;
        d.pulses[3].wrench[5] = f64::NAN;
        let e = d.validate().unwrap_err();
        let fields: Vec<ReferenceField> = e.iter().map(|p| p.field).collect();
        assert_eq!(
            fields,
            [
                ReferenceField::PulseEdge(0),
                ReferenceField::PulseEnd(2),
                ReferenceField::PulseWrench(3, 5)
            ]
        );
        assert!(
            e[1].message.contains("before the start"),
            "{}",
            e[1].message
        );
    }

    #[test]
    fn pulse_edges() {
        let d = Disturbance::paper();
        assert_eq!(d.eval(1.5)[0], 0.0);
        assert!((d.eval(1.525)[0] - 100.0).abs() < 1e-9);
        assert_eq!(d.eval(1.55)[0], 200.0);
        assert_eq!(d.eval(2.5)[0], 200.0);
        assert!((d.eval(2.525)[0] - 100.0).abs() < 1e-9);
        assert_eq!(d.eval(2.55)[0], 0.0);
        assert_eq!(d.eval(3.6)[2], 300.0);
        assert_eq!(d.eval(3.6)[1], -100.0);
    }
}
