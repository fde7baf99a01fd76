//! Rigid-body dynamics of the platform (paper eqs. 5-9, 14-17), Newton-Euler about the
//! platform origin O_E:
//!
//! ```text
//! B(x) ẍ + C(x, ẋ) ẋ − g(x) = u + ζ
//! ```
//!
//! with ẍ = [p̈; ω̇], and the regular form ż2 = f + h u in the coordinates
//! z1 = [p; ν], z2 = [ṗ; ν̇]. All functions are plain functions of an [`Inertial`] parameter
//! set, so the same code serves the true plant, the nominal model and adapted estimates.

use nalgebra::{Cholesky, Matrix3, Matrix6, Vector3, Vector6, U3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::kinematics::{
    check_pitch, euler_rate_map, euler_rate_map_dot, euler_rate_map_inv, rotation, skew,
    KinematicsError, Trig,
};
use crate::robot::Robot;

/// Inertial parameters of the platform and gravity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inertial {
    /// Mass m [kg].
    pub mass: f64,
    /// Centre of mass c_E in the platform frame [m].
    pub com: Vector3<f64>,
    /// Inertia about the CoM in the platform frame [kg m^2].
    pub inertia: Matrix3<f64>,
    /// Gravity g0 [m/s^2] along −z.
    pub gravity: f64,
}

impl Inertial {
    /// The inertial parameters of a robot description.
    pub fn of(robot: &Robot) -> Self {
        Self {
            mass: robot.mass,
            com: robot.com,
            inertia: robot.inertia,
            gravity: robot.gravity,
        }
    }
}

/// Errors of the dynamics.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum DynamicsError {
    /// A kinematic singularity or degenerate input.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// The mass matrix is not positive definite (bad inertial parameters).
    #[error("the mass matrix B is not positive definite (mass {mass} kg)")]
    MassMatrix {
        /// The mass used.
        mass: f64,
    },
}

/// The terms of the equation of motion at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terms {
    /// Mass matrix B (6×6, symmetric positive definite).
    pub mass_matrix: Matrix6<f64>,
    /// Velocity terms C(x, ẋ) ẋ.
    pub velocity: Vector6<f64>,
    /// Gravity wrench g(x).
    pub gravity: Vector6<f64>,
}

/// B, C ẋ and g at orientation `rot` with world angular velocity `omega` (eqs. 6-9).
pub fn terms(inertial: &Inertial, rot: &Matrix3<f64>, omega: &Vector3<f64>) -> Terms {
    let m = inertial.mass;
    let c = rot * inertial.com;
    let cx = skew(&c);
    let h = rot * inertial.inertia * rot.transpose() + m * cx * cx.transpose();
    let mut b = Matrix6::zeros();
    b.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m));
    b.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(m * cx.transpose()));
    b.fixed_view_mut::<3, 3>(3, 0).copy_from(&(m * cx));
    b.fixed_view_mut::<3, 3>(3, 3).copy_from(&h);
    let lin = m * omega.cross(&omega.cross(&c));
    let ang = omega.cross(&(h * omega));
    let g0 = inertial.gravity;
    Terms {
        mass_matrix: b,
        velocity: Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z),
        gravity: Vector6::new(0.0, 0.0, -m * g0, -m * c.y * g0, m * c.x * g0, 0.0),
    }
}

/// Forward dynamics: ẍ = B⁻¹ (u + g − C ẋ) for the total wrench `wrench` (cables plus
/// external) at orientation `rot` and angular velocity `omega`.
///
/// Uses the structure of B = [m I, −m [c×]; m [c×], I_w − m [c×]²] (c = R c_E, I_w = R I Rᵀ):
/// with f = u + g − C ẋ, the angular acceleration is ω̇ = I_w⁻¹ (f_ω − c × f_p) =
/// R I⁻¹ Rᵀ (f_ω − c × f_p) and the linear one p̈ = f_p / m + c × ω̇, so the solve is a 3×3
/// Cholesky of the body inertia, not a 6×6 one; C ẋ is formed without B.
pub fn forward(
    inertial: &Inertial,
    rot: &Matrix3<f64>,
    omega: &Vector3<f64>,
    wrench: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let chol = inertia_factor(inertial)?;
    forward_factored(inertial, &chol, rot, omega, wrench)
}

/// The Cholesky factor of the body inertia of `inertial`, checked with its mass (what
/// [`forward`] solves with; a caller that solves often with the same parameters keeps it
/// and calls [`forward_factored`]).
pub fn inertia_factor(inertial: &Inertial) -> Result<Cholesky<f64, U3>, DynamicsError> {
    let m = inertial.mass;
    let fail = DynamicsError::MassMatrix { mass: m };
    if !(m > 0.0 && m.is_finite()) {
        return Err(fail);
    }
    inertial.inertia.cholesky().ok_or(fail)
}

/// [`forward`] with the Cholesky factor `chol` of the body inertia already computed
/// ([`inertia_factor`] of `inertial`): the same numbers, bit for bit.
pub fn forward_factored(
    inertial: &Inertial,
    chol: &Cholesky<f64, U3>,
    rot: &Matrix3<f64>,
    omega: &Vector3<f64>,
    wrench: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let m = inertial.mass;
    if !(m > 0.0 && m.is_finite()) {
        return Err(DynamicsError::MassMatrix { mass: m });
    }
    let c = rot * inertial.com;
    let rt = rot.transpose();
    // C ẋ = [m ω × (ω × c); ω × (H ω)], H ω = I_w ω + m c × (ω × c).
    let oc = omega.cross(&c);
    let lin = m * omega.cross(&oc);
    let h_omega = rot * (inertial.inertia * (rt * omega)) + m * c.cross(&oc);
    let ang = omega.cross(&h_omega);
    let g0 = inertial.gravity;
    let fp = Vector3::new(wrench[0], wrench[1], wrench[2] - m * g0) - lin;
    let fw = Vector3::new(
        wrench[3] - m * c.y * g0,
        wrench[4] + m * c.x * g0,
        wrench[5],
    ) - ang;
    let aw = rot * chol.solve(&(rt * (fw - c.cross(&fp))));
    let ap = fp / m + c.cross(&aw);
    Ok(Vector6::new(ap.x, ap.y, ap.z, aw.x, aw.y, aw.z))
}

/// Regular-form acceleration ż2 = [p̈; ν̈] at z1 = `pose`, z2 = `pose_dot` = [ṗ; ν̇] under the
/// total wrench `wrench`: ν̈ = E⁻¹ (ω̇ − Ė ν̇). Errors near gimbal lock, then on a mass
/// matrix that is not positive definite.
pub fn pose_ddot(
    inertial: &Inertial,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
    wrench: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let trig = Trig::of(pose);
    check_pitch(trig.theta)?;
    let chol = inertia_factor(inertial)?;
    pose_ddot_factored(inertial, &chol, &trig, &trig.rotation(), pose_dot, wrench)
}

/// [`pose_ddot`] with the Cholesky factor of the body inertia `chol` ([`inertia_factor`]
/// of `inertial`), the pose's sines and cosines `trig` and its rotation `rot` already
/// computed (the plant factors once per step and computes the angles once per state): the
/// same numbers, bit for bit.
pub fn pose_ddot_factored(
    inertial: &Inertial,
    chol: &Cholesky<f64, U3>,
    trig: &Trig,
    rot: &Matrix3<f64>,
    pose_dot: &Vector6<f64>,
    wrench: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let einv = trig.euler_rate_map_inv()?;
    let e = trig.euler_rate_map();
    let nu_dot = Vector3::new(pose_dot[3], pose_dot[4], pose_dot[5]);
    let omega = e * nu_dot;
    let xdd = forward_factored(inertial, chol, rot, &omega, wrench)?;
    let edot = trig.euler_rate_map_dot(pose_dot[4], pose_dot[5]);
    let nu_dd = einv * (Vector3::new(xdd[3], xdd[4], xdd[5]) - edot * nu_dot);
    Ok(Vector6::new(
        xdd[0], xdd[1], xdd[2], nu_dd.x, nu_dd.y, nu_dd.z,
    ))
}

/// Regular form (eqs. 15-16): ż2 = f + h u, returns `(f, h)` at z1 = `pose`, z2 = `pose_dot`.
pub fn regular_form(
    inertial: &Inertial,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
) -> Result<(Vector6<f64>, Matrix6<f64>), DynamicsError> {
    let (theta, psi) = (pose[4], pose[5]);
    let einv = euler_rate_map_inv(theta, psi)?;
    let e = euler_rate_map(theta, psi);
    let nu_dot = Vector3::new(pose_dot[3], pose_dot[4], pose_dot[5]);
    let omega = e * nu_dot;
    let rot = rotation(pose[3], theta, psi);
    let t = terms(inertial, &rot, &omega);
    let binv = t
        .mass_matrix
        .try_inverse()
        .ok_or(DynamicsError::MassMatrix {
            mass: inertial.mass,
        })?;
    let mut a = Matrix6::identity();
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&einv);
    let h = a * binv;
    // Ȧ ẋ = [0; d(E⁻¹)/dt ω] = [0; −E⁻¹ Ė ν̇]
    let edot = euler_rate_map_dot(theta, psi, pose_dot[4], pose_dot[5]);
    let adx = -einv * edot * nu_dot;
    let f = -h * (t.velocity - t.gravity) + Vector6::new(0.0, 0.0, 0.0, adx.x, adx.y, adx.z);
    Ok((f, h))
}

/// Inverse dynamics in regular-form coordinates: the wrench u that gives ż2 = `accel` at
/// z1 = `pose`, z2 = `pose_dot`: u = B A⁻¹ (ż2 − Ȧ ẋ) + C ẋ − g, where
/// A⁻¹ (ż2 − Ȧ ẋ) = [p̈; E ν̈ + Ė ν̇] (no inverse of E needed).
pub fn inverse(
    inertial: &Inertial,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
    accel: &Vector6<f64>,
) -> Vector6<f64> {
    let (theta, psi) = (pose[4], pose[5]);
    let e = euler_rate_map(theta, psi);
    let nu_dot = Vector3::new(pose_dot[3], pose_dot[4], pose_dot[5]);
    let omega = e * nu_dot;
    let rot = rotation(pose[3], theta, psi);
    let t = terms(inertial, &rot, &omega);
    let edot = euler_rate_map_dot(theta, psi, pose_dot[4], pose_dot[5]);
    let wd = e * Vector3::new(accel[3], accel[4], accel[5]) + edot * nu_dot;
    let xdd = Vector6::new(accel[0], accel[1], accel[2], wd.x, wd.y, wd.z);
    t.mass_matrix * xdd + t.velocity - t.gravity
}

/// Kinetic energy ½ ẋᵀ B ẋ [J] at orientation `rot` and twist `[ṗ; ω]`.
pub fn kinetic_energy(inertial: &Inertial, rot: &Matrix3<f64>, twist: &Vector6<f64>) -> f64 {
    let omega = Vector3::new(twist[3], twist[4], twist[5]);
    let t = terms(inertial, rot, &omega);
    0.5 * twist.dot(&(t.mass_matrix * twist))
}

/// Linear and angular momentum about the world origin `(P, L)` at position `p`,
/// orientation `rot`, twist `[ṗ; ω]`.
pub fn momentum(
    inertial: &Inertial,
    p: &Vector3<f64>,
    rot: &Matrix3<f64>,
    twist: &Vector6<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let c = rot * inertial.com;
    let omega = Vector3::new(twist[3], twist[4], twist[5]);
    let vc = Vector3::new(twist[0], twist[1], twist[2]) + omega.cross(&c);
    let lin = inertial.mass * vc;
    let i_world = rot * inertial.inertia * rot.transpose();
    let ang = (p + c).cross(&lin) + i_world * omega;
    (lin, ang)
}
