//! The metrics of docs/model.md §4 against hand-computed values, and the streamed metrics of a
//! run (what `cdpr study` uses) against the metrics of its recorded trace.

use std::path::PathBuf;

use cdpr::control::Law;
use cdpr::metrics::{Metrics, MetricsAccumulator};
use cdpr::scenario::Scenario;
use cdpr::sim::{simulate, simulate_into, RunOptions, Trace};
use cdpr::tension::TensionStatus;
use nalgebra::Vector6;

/// Three samples over 1 s, two cables, every metric known by hand.
fn hand_made() -> Trace {
    let mut t = Trace::with_capacity(3, 2);
    t.time = vec![0.0, 0.5, 1.0];
    t.error = vec![
        Vector6::new(3.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 4.0, 0.0, 0.0, 0.0, 2.0),
        Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    ];
    t.error_rate = vec![
        Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, 1.0, 6.0, 0.0, 0.0),
    ];
    t.tension = vec![10.0, 20.0, 12.0, 17.0, 12.0, 17.0];
    t.status = vec![
        TensionStatus::Exact,
        TensionStatus::Qp,
        TensionStatus::Infeasible,
    ];
    t
}

#[test]
fn metrics_of_hand_made_signals() {
    let m = Metrics::of(&hand_made());
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(m.rms_e_pos, (25.0_f64 / 3.0).sqrt()), "{m:?}");
    assert_eq!(m.max_e_pos, 4.0);
    assert!(close(m.rms_e_rot, (4.0_f64 / 3.0).sqrt()), "{m:?}");
    assert_eq!(m.max_e_rot, 2.0);
    assert!(close(m.rms_edot_pos, 1.0), "{m:?}");
    assert!(close(m.rms_edot_rot, (36.0_f64 / 3.0).sqrt()), "{m:?}");
    // Σ|Δt| = (2 + 3) + 0 over 2 cables and 1 s
    assert!(close(m.chattering, 2.5), "{m:?}");
    assert_eq!((m.tension_min, m.tension_max), (10.0, 20.0));
    assert_eq!((m.solver_fallbacks, m.infeasible_steps), (2, 1));
    assert_eq!(Metrics::of(&Trace::with_capacity(0, 2)), Metrics::default());
}

#[test]
fn streamed_metrics_equal_the_metrics_of_the_trace() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml");
    let s = Scenario::load(&path).unwrap();
    for law in [Law::AstcFf, Law::Atsmc] {
        let trace = simulate(&s, law, RunOptions::default(), &mut |_, _| {}).unwrap();
        let mut acc = MetricsAccumulator::new(s.plant.cables());
        simulate_into(&s, law, RunOptions::default(), &mut acc, &mut |_, _| {}).unwrap();
        let (a, b) = (acc.finish(), Metrics::of(&trace));
        assert!(b.rms_e_pos > 0.0 && b.chattering > 0.0, "{b:?}");
        // bit for bit: same loop, same order of summation
        assert_eq!(a, b, "{law:?}");
    }
}
