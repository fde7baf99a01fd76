//! What the controller's tests through the C ABI share.

use cdpr_fmu_controller::CdprController;
use fmi2_export::testing as abi;

/// The value references the tests use with `m` cables: the tension outputs (`m`) and the
/// pose inputs ([`input_vrs`]).
pub fn vrs(m: usize) -> (Vec<u32>, Vec<u32>) {
    (abi::vrs::<CdprController>("tension", m), input_vrs())
}

/// The value references of the controller's pose inputs, 6 each, in the order of the
/// 30 values the tests set: measured pose and rates, reference pose, rates and
/// accelerations.
fn input_vrs() -> Vec<u32> {
    let inputs = [
        "pose_meas",
        "pose_dot_meas",
        "pose_ref",
        "pose_dot_ref",
        "pose_ddot_ref",
    ];
    abi::vrs_all::<CdprController>(&inputs, 6)
}
