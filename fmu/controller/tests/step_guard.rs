//! The controller's step guard through the C ABI: a fmi2DoStep after a get computed the
//! sample keeps only the controller's advance state for the rollback
//! (`Model::save_step`); a refused step put back from that copy leaves the controller
//! as a twin that was never refused, sample after sample, bit for bit.

use fmi2_export::testing as abi;

mod common;
use fmi2_export::types::fmi2Status;

use cdpr_core::scenario::Scenario;
use cdpr_fmu_controller::CdprController;

#[test]
fn a_refused_step_after_a_computed_sample_changes_nothing() {
    let s = Scenario::paper();
    let m = s.plant.cables();
    let (refused, twin) = (
        abi::Instance::<CdprController>::new(),
        abi::Instance::<CdprController>::new(),
    );
    let (tension_vr, inputs_vr) = common::vrs(m);
    let te = s.sample_period;
    let (mut a, mut b) = (vec![0.0; m], vec![0.0; m]);
    let mut u = [0.0; 30];
    for k in 0..300 {
        let t = k as f64 * te;
        let r = s.reference.eval(t);
        // a measurement off the reference, far off (infeasible) over samples 100..150
        let mut y = (r.pose, r.pose_dot);
        y.0[0] += 1e-3 * (7.0 * t).sin();
        if (100..150).contains(&k) {
            y.0[2] -= 0.8;
            y.1[0] += 3.0;
        }
        for (j, v) in [&y.0, &y.1, &r.pose, &r.pose_dot, &r.accel]
            .iter()
            .enumerate()
        {
            u[6 * j..6 * j + 6].copy_from_slice(v.as_slice());
        }
        for (i, out) in [(&refused, &mut a), (&twin, &mut b)] {
            i.set(&inputs_vr, &u);
            i.get(&tension_vr, out);
        }
        assert_eq!(a, b, "sample {k}");
        // a communication point 1 µs before the FMU time: refused, after the step guard
        // saved the advance state (the step would take this one sample only)
        assert_eq!(
            refused.try_step(t - 1e-6, te),
            fmi2Status::Error,
            "sample {k}"
        );
        refused.get(&tension_vr, &mut a);
        assert_eq!(a, b, "sample {k}: the refused step changed the outputs");
        refused.step(t, te);
        twin.step(t, te);
    }
}
