//! fmi2GetReal and fmi2DoStep of the reference allocate nothing (once warm), through the
//! C ABI: the outputs the paper's closed loop reads, at every communication step.

use fmi2_export::testing as abi;

fmi2_export::count_allocations!();

use cdpr_fmu_reference::CdprReference;

#[test]
fn the_reference_steps_without_allocating() {
    let r = abi::Instance::<CdprReference>::new();
    let outputs: Vec<u32> = ["pose_ref", "pose_dot_ref", "pose_ddot_ref", "wrench_ext"]
        .iter()
        .flat_map(|n| abi::vrs::<CdprReference>(n, 6))
        .collect();
    let mut y = [0.0; 24];
    let te = 1e-3;
    abi::assert_steps_allocate_nothing("reference", 200, te, |t| {
        r.get(&outputs, &mut y);
        r.step(t, te);
    });
    assert!(y.iter().all(|v| v.is_finite()));
}
