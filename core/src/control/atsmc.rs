//! Adaptive terminal sliding-mode control (the paper's baseline, ref. [2], Babaghasabha,
//! Khosravi, Taghirad 2015), reconstructed from its structure since its text is not at
//! hand (docs/atsmc.md states the exact form and why). Per axis j, with e, ė the errors in
//! regular-form coordinates:
//!
//! ```text
//! s     = e + β⁻¹ |ė|^γ sign(ė)                        nonsingular terminal sliding surface
//! ż2r   = ż2d − (β/γ) |ė|^(2−γ) sign(ė)                reference acceleration
//! ẍr    = A⁻¹ (ż2r − Ȧ ẋ) = [p̈r; E ν̈r + Ė ν̇]
//! u     = Y(x, ẋ, ẍr) θ̂ − K1 s − K2 |s|^ρ sign(s)
//! θ̂̇    = −Λ Yᵀ diag(|ė|^(γ−1)) s                     (forward Euler at Te)
//! ```
//!
//! Y is the regressor of the 10 inertial parameters θ = (m, m c_E, I_O), I_O the inertia
//! about O_E in the platform frame: B(θ) a + C(θ) ẋ − g(θ) = Y(x, ẋ, a) θ.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use super::astc::sign;
use super::{ControlError, Measurement};
use crate::dynamics::Inertial;
use crate::kinematics::{euler_rate_map, euler_rate_map_dot, rotation, skew};
use crate::reference::RefPoint;
use crate::robot::inertia_components;

/// Number of inertial parameters in θ.
pub const N_PARAMS: usize = 10;

/// The 6 × 10 regressor matrix.
pub type Regressor = SMatrix<f64, 6, N_PARAMS>;

/// The inertial parameter vector θ = (m, m c_E, Ixx, Iyy, Izz, Ixy, Ixz, Iyz of I_O).
pub type Params = SVector<f64, N_PARAMS>;

/// Gains of the ATSMC; defaults are the paper's Table III in acceleration units (over the
/// paper's nominal 50 kg, 50 kg m²; docs/choices.md, "gains in acceleration units").
///
/// K1, K2 and Λ are in the units [`crate::control::Gains::units`] names: per unit of the
/// nominal inertia (K1 s, K2 |s|^ρ are accelerations, mapped to a wrench by the nominal
/// inertia of each axis; Λ is per unit of each parameter's nominal scale, [`param_scale`]),
/// or as in the paper (N/m, N m/rad; kg-sized rates).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AtsmcGains {
    /// K1, linear gain on s [1/s², or N/m, N m/rad].
    pub k1: [f64; 6],
    /// K2, gain of the terminal term.
    pub k2: [f64; 6],
    /// β of the sliding surface.
    pub beta: f64,
    /// γ of the sliding surface (1 < γ < 2).
    pub gamma: f64,
    /// ρ, exponent of the terminal term (0 < ρ < 1).
    pub rho: f64,
    /// Λ, adaptation rates of the 10 parameters (m, m c_E ×3, I_O ×6).
    pub adaptation: [f64; N_PARAMS],
}

impl Default for AtsmcGains {
    fn default() -> Self {
        Self {
            k1: [60.0, 50.0, 60.0, 3.0, 6.0, 10.0],
            k2: [24.0, 14.0, 20.0, 3.0, 6.0, 10.0],
            beta: 1.0,
            gamma: 1.5,
            rho: 0.33,
            adaptation: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 10.0, 10.0, 10.0, 10.0],
        }
    }
}

impl AtsmcGains {
    /// The paper's Table III as it stands (N/m, N m/rad, kg-sized rates): the gains of a file
    /// with `units = "wrench"` that leaves one out.
    pub fn paper_wrench() -> Self {
        Self {
            k1: [3000.0, 2500.0, 3000.0, 150.0, 300.0, 500.0],
            k2: [1200.0, 700.0, 1000.0, 150.0, 300.0, 500.0],
            adaptation: [
                1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 500.0, 500.0, 500.0, 500.0,
            ],
            ..Self::default()
        }
    }

    /// The gains with K1, K2 multiplied by the axis's factor `f[j]` and Λ by the
    /// parameter's factor `p[i]` (from acceleration units to the paper's with the nominal
    /// scales, the other way with their inverses).
    pub fn rescaled(&self, f: &[f64; 6], p: &[f64; N_PARAMS]) -> Self {
        Self {
            k1: std::array::from_fn(|j| self.k1[j] * f[j]),
            k2: std::array::from_fn(|j| self.k2[j] * f[j]),
            adaptation: std::array::from_fn(|i| self.adaptation[i] * p[i]),
            ..self.clone()
        }
    }

    /// Check the gains; `(key, message)` for every bad one.
    pub fn problems(&self) -> Vec<(String, String)> {
        let mut p = Vec::new();
        for (name, v) in [
            ("k1", &self.k1[..]),
            ("k2", &self.k2[..]),
            ("adaptation", &self.adaptation[..]),
        ] {
            for (j, x) in v.iter().enumerate() {
                if !(x.is_finite() && *x >= 0.0) {
                    p.push((
                        format!("{name}[{}]", j + 1),
                        format!("must be finite and >= 0, got {x}"),
                    ));
                }
            }
        }
        if !(self.beta.is_finite() && self.beta > 0.0) {
            p.push((
                "beta".into(),
                format!("must be finite and > 0, got {}", self.beta),
            ));
        }
        if !(self.gamma > 1.0 && self.gamma < 2.0) {
            p.push((
                "gamma".into(),
                format!("must be in (1, 2), got {}", self.gamma),
            ));
        }
        if !(self.rho > 0.0 && self.rho < 1.0) {
            p.push(("rho".into(), format!("must be in (0, 1), got {}", self.rho)));
        }
        p
    }
}

/// θ of an inertial parameter set: (m, m c_E, I_O) with I_O = I_E + m [c_E×][c_E×]ᵀ.
pub fn params_of(inertial: &Inertial) -> Params {
    let m = inertial.mass;
    let c = inertial.com;
    let cx = skew(&c);
    let io = inertial.inertia + m * cx * cx.transpose();
    let mut p = [0.0; N_PARAMS];
    p[..4].copy_from_slice(&[m, m * c.x, m * c.y, m * c.z]);
    p[4..].copy_from_slice(&inertia_components(&io));
    Params::from_column_slice(&p)
}

/// The nominal scale of each inertial parameter, by which Λ in acceleration units is
/// multiplied: the nominal mass m̂ for m, m̂ r̂ for m c_E (r̂ = √(tr Î_O / 3 m̂), the radius of
/// gyration), the nominal diagonal of I_O for its diagonal entries and their geometric means
/// for the products (the paper robot: 50 for every one). θ̂ then moves in proportion to the
/// platform: a platform k times heavier, k times the rate, the same relative θ̂ (exact under
/// a change of mass; docs/choices.md).
pub fn param_scale(nominal: &Inertial) -> [f64; N_PARAMS] {
    let t = params_of(nominal);
    let m = nominal.mass;
    let (xx, yy, zz) = (t[4].abs(), t[5].abs(), t[6].abs());
    let mr = m * ((xx + yy + zz) / (3.0 * m)).sqrt();
    [
        m,
        mr,
        mr,
        mr,
        xx,
        yy,
        zz,
        (xx * yy).sqrt(),
        (xx * zz).sqrt(),
        (yy * zz).sqrt(),
    ]
}

/// L(v) with I v = L(v) [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] for a symmetric I.
fn inertia_map(v: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    SMatrix::<f64, 3, 6>::from_row_slice(&[
        v.x, 0.0, 0.0, v.y, v.z, 0.0, //
        0.0, v.y, 0.0, v.x, 0.0, v.z, //
        0.0, 0.0, v.z, 0.0, v.x, v.y,
    ])
}

/// The regressor Y(x, ẋ, a) at orientation `rot`, world angular velocity `omega`,
/// acceleration `a` = [p̈; ω̇], gravity `g0`: B a + C ẋ − g = Y θ.
pub fn regressor(rot: &Matrix3<f64>, omega: &Vector3<f64>, a: &Vector6<f64>, g0: f64) -> Regressor {
    let ap = Vector3::new(a[0], a[1], a[2] + g0);
    let aw = Vector3::new(a[3], a[4], a[5]);
    let wx = skew(omega);
    let mut y = Regressor::zeros();
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(&ap);
    y.fixed_view_mut::<3, 3>(0, 1)
        .copy_from(&((skew(&aw) + wx * wx) * rot));
    y.fixed_view_mut::<3, 3>(3, 1)
        .copy_from(&(-skew(&ap) * rot));
    let rt = rot.transpose();
    let ang = rot * inertia_map(&(rt * aw)) + wx * rot * inertia_map(&(rt * omega));
    y.fixed_view_mut::<3, 6>(3, 4).copy_from(&ang);
    y
}

/// The ATSMC state: the parameter estimate θ̂.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AtsmcState {
    /// θ̂ = (m, m c_E, I_O).
    pub theta: Params,
}

/// What one ATSMC step computes.
#[derive(Debug, Clone, PartialEq)]
pub struct AtsmcOutput {
    /// The sliding surface s.
    pub surface: Vector6<f64>,
    /// Y θ̂, the model-based part [N, N m].
    pub wrench_model: Vector6<f64>,
    /// −K1 s − K2 |s|^ρ sign(s), the robust part [N, N m].
    pub wrench_robust: Vector6<f64>,
    /// The state after one sample period.
    pub next: AtsmcState,
}

impl AtsmcState {
    /// Hand every `f64` of the state to `f`, as slices, in serialization order (what the
    /// FMI layer's finiteness check walks).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        let AtsmcState { theta } = self;
        f(theta.as_slice());
    }

    /// θ̂(0) = the nominal parameters.
    pub fn initial(nominal: &Inertial) -> Self {
        Self {
            theta: params_of(nominal),
        }
    }

    /// One step: command parts and next state. `e`, `edot` are the (wrapped) errors. K1, K2
    /// are taken times `scale.axis[j]` and Λ times `scale.params[i]`, the factors from the
    /// gains' units to the paper's (1 for gains in the paper's units).
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &self,
        g: &AtsmcGains,
        scale: &super::GainScale,
        nominal: &Inertial,
        meas: &Measurement,
        reference: &RefPoint,
        e: &Vector6<f64>,
        edot: &Vector6<f64>,
        te: f64,
    ) -> Result<AtsmcOutput, ControlError> {
        let mut s = Vector6::zeros();
        let mut zr = Vector6::zeros();
        let mut w = Vector6::zeros(); // diag(|ė|^(γ−1)) s
        for j in 0..6 {
            let ad = edot[j].abs();
            s[j] = e[j] + ad.powf(g.gamma) * sign(edot[j]) / g.beta;
            zr[j] =
                reference.accel[j] - (g.beta / g.gamma) * ad.powf(2.0 - g.gamma) * sign(edot[j]);
            w[j] = ad.powf(g.gamma - 1.0) * s[j];
        }
        let pose = &meas.pose;
        let (theta, psi) = (pose[4], pose[5]);
        let emap = euler_rate_map(theta, psi);
        let nu_dot = Vector3::new(meas.pose_dot[3], meas.pose_dot[4], meas.pose_dot[5]);
        let omega = emap * nu_dot;
        let edot_map = euler_rate_map_dot(theta, psi, meas.pose_dot[4], meas.pose_dot[5]);
        let wd = emap * Vector3::new(zr[3], zr[4], zr[5]) + edot_map * nu_dot;
        let xr = Vector6::new(zr[0], zr[1], zr[2], wd.x, wd.y, wd.z);
        let rot = rotation(pose[3], theta, psi);
        let y = regressor(&rot, &omega, &xr, nominal.gravity);
        let model = y * self.theta;
        let mut robust = Vector6::zeros();
        for j in 0..6 {
            let f = scale.axis[j];
            robust[j] = -(g.k1[j] * f) * s[j] - (g.k2[j] * f) * s[j].abs().powf(g.rho) * sign(s[j]);
        }
        let rate = y.transpose() * w;
        let mut next = self.clone();
        for i in 0..N_PARAMS {
            next.theta[i] -= te * (g.adaptation[i] * scale.params[i]) * rate[i];
        }
        if let Some((i, v)) = next.theta.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(ControlError::NonFinite {
                what: "adapted parameter θ̂",
                index: i + 1,
                value: *v,
            });
        }
        Ok(AtsmcOutput {
            surface: s,
            wrench_model: model,
            wrench_robust: robust,
            next,
        })
    }
}
