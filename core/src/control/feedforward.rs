//! Feedforward dynamic inversion of the nominal model (paper eq. 27):
//! u_FF = h_n⁻¹ (ż2d − f_n), evaluated at the measured state, computed without inverting
//! E as u_FF = B_n A⁻¹ (ż2d − Ȧ ẋ) + C_n ẋ − g_n with ω = E(ν_meas) ν̇_meas.

use nalgebra::Vector6;

use crate::dynamics::{inverse, Inertial};

/// u_FF at the measured pose and rates for the desired acceleration `accel_ref`.
pub fn feedforward(
    nominal: &Inertial,
    pose: &Vector6<f64>,
    pose_dot: &Vector6<f64>,
    accel_ref: &Vector6<f64>,
) -> Vector6<f64> {
    inverse(nominal, pose, pose_dot, accel_ref)
}
