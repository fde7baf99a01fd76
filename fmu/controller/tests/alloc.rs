//! fmi2SetReal, fmi2GetReal and fmi2DoStep of the controller allocate nothing (once warm),
//! through the C ABI: the controller FMU in the paper's closed loop, the plant native.

use fmi2_export::testing as abi;

mod common;

fmi2_export::count_allocations!();

use cdpr_core::plant::{Noise, Plant};
use cdpr_core::scenario::Scenario;
use cdpr_fmu_controller::CdprController;

#[test]
fn the_controller_steps_without_allocating() {
    let s = Scenario::paper();
    let ctrl = abi::Instance::<CdprController>::new();
    let (tension_vr, inputs_vr) = common::vrs(s.plant.cables());
    let r0 = s.reference.eval(0.0);
    let mut plant = Plant::new(
        &s.plant,
        0.0,
        r0.pose,
        r0.pose_dot,
        Noise::new(1, [0.0; 6], [0.0; 6]),
    )
    .unwrap();
    let mut u = [0.0; 30];
    let mut tension = vec![0.0; tension_vr.len()];
    let te = s.sample_period;
    abi::assert_steps_allocate_nothing("controller", 200, te, |t| {
        let (y, r) = (plant.measurement(), s.reference.eval(t));
        for (j, v) in [&y.pose, &y.pose_dot, &r.pose, &r.pose_dot, &r.accel]
            .iter()
            .enumerate()
        {
            u[6 * j..6 * j + 6].copy_from_slice(v.as_slice());
        }
        ctrl.set(&inputs_vr, &u);
        ctrl.get(&tension_vr, &mut tension);
        ctrl.step(t, te);
        let zeta = s.disturbance.eval(t);
        plant.step(te, s.plant_step, &tension, &|_| zeta).unwrap();
    });
}
