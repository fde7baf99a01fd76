//! The paper study (docs/model.md §4) as regression bounds: ASTC+FF on scenarios/paper.toml,
//! reproducibility bit for bit, and the wrench-feasible workspace check.

use std::path::PathBuf;

use cdpr::control::Law;
use cdpr::metrics::Metrics;
use cdpr::reference::Sinusoid;
use cdpr::scenario::Scenario;
use cdpr::sim::{check_workspace, simulate, RunOptions, SimError, Trace};
use cdpr::tension::TensionStatus;
use cdpr::workspace::largest_static_rotation;

fn paper_scenario() -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml");
    Scenario::load(&path).expect("scenarios/paper.toml")
}

fn run(s: &Scenario, law: Law) -> Trace {
    simulate(s, law, RunOptions::default(), &mut |_, _| {}).expect("the paper run succeeds")
}

/// The trace as raw bits, every recorded signal.
fn bits(t: &Trace) -> Vec<u64> {
    let mut v: Vec<u64> = Vec::new();
    let mut push6 = |xs: &[nalgebra::Vector6<f64>]| {
        for x in xs {
            v.extend(x.iter().map(|f| f.to_bits()));
        }
    };
    push6(&t.pose);
    push6(&t.pose_dot);
    push6(&t.measured.iter().map(|m| m.pose).collect::<Vec<_>>());
    push6(&t.measured.iter().map(|m| m.pose_dot).collect::<Vec<_>>());
    push6(&t.error);
    push6(&t.error_rate);
    push6(&t.sigma);
    push6(&t.alpha);
    push6(&t.wrench);
    push6(&t.wrench_ff);
    push6(&t.wrench_sm);
    push6(&t.disturbance);
    v.extend(t.tension.iter().map(|f| f.to_bits()));
    v.extend(t.time.iter().map(|f| f.to_bits()));
    v.extend(t.status.iter().map(|s| s.code() as u64));
    v
}

#[test]
fn astc_ff_on_the_paper_scenario() {
    let s = paper_scenario();
    let trace = run(&s, Law::AstcFf);
    let m = Metrics::of(&trace);
    eprintln!("ASTC+FF paper: {m:?}");
    assert_eq!(trace.len(), 10_001, "10 s at Te = 1 ms, k = 0..=N");
    assert!(
        m.rms_e_pos < 1e-3,
        "RMS position error {} m >= 1 mm",
        m.rms_e_pos
    );
    assert!(
        m.tension_min >= 10.0 && m.tension_max <= 10_000.0,
        "tensions in [{}, {}] N leave [10, 10000]",
        m.tension_min,
        m.tension_max
    );
    assert!(
        trace.tension.iter().all(|t| t.is_finite()),
        "non-finite tension"
    );
    assert_eq!(m.infeasible_steps, 0, "infeasible tension steps");
    assert!(
        trace.status.iter().all(|s| *s != TensionStatus::Infeasible),
        "a step was infeasible"
    );
    // The noise really is on: the measurement differs from the true state.
    let k = 5000;
    assert!((trace.measured[k].pose - trace.pose[k]).norm() > 0.0);
    // Claim 3 of the paper, qualitatively: α rises far during the disturbance transients
    // (the paper's Fig. 6: ~2500) and is back near α_min between them.
    let max_in = |t0: f64, t1: f64| {
        (0..trace.len())
            .filter(|&k| trace.time[k] >= t0 && trace.time[k] < t1)
            .map(|k| trace.alpha[k].max())
            .fold(0.0, f64::max)
    };
    let mean_in = |t0: f64, t1: f64| {
        let ks: Vec<usize> = (0..trace.len())
            .filter(|&k| trace.time[k] >= t0 && trace.time[k] < t1)
            .collect();
        ks.iter().map(|&k| trace.alpha[k].sum() / 6.0).sum::<f64>() / ks.len() as f64
    };
    let peak = max_in(3.5, 3.8);
    assert!(
        peak > 1000.0,
        "α at the onset of pulse 2 only reached {peak}"
    );
    let calm = mean_in(3.0, 3.5);
    assert!(
        calm < 30.0,
        "mean α before pulse 2 is {calm}, not near α_min"
    );
}

#[test]
fn a_run_is_reproducible_bit_for_bit() {
    let s = paper_scenario();
    let a = bits(&run(&s, Law::AstcFf));
    let b = bits(&run(&s, Law::AstcFf));
    assert_eq!(a.len(), b.len());
    let first = a.iter().zip(&b).position(|(x, y)| x != y);
    assert!(first.is_none(), "runs differ first at word {first:?}");
    // A different noise seed gives a different run (the check above can fail).
    let mut s2 = s.clone();
    s2.noise.as_mut().unwrap().seed = 2;
    let c = bits(&run(&s2, Law::AstcFf));
    assert_ne!(a, c, "the seed must matter");
}

#[test]
fn the_paper_reference_is_inside_the_workspace() {
    let s = paper_scenario();
    check_workspace(&s).unwrap_or_else(|v| panic!("paper reference: {v}"));
}

#[test]
fn a_large_roll_leaves_the_workspace() {
    let mut s = paper_scenario();
    s.reference.axes[3].terms = vec![Sinusoid {
        amplitude: 0.2,
        period: 10.0,
        phase: 0.0,
    }];
    let v = check_workspace(&s).expect_err("0.2 rad roll must leave the workspace");
    eprintln!("0.2 rad roll: {v}");
    assert!(v.infeasible_instants > 0 && v.infeasible_instants <= v.checked_instants);
    assert!(v.wrench_error > 0.0);
    assert!(
        v.pose[3].abs() > 0.15,
        "first infeasible roll {}",
        v.pose[3]
    );
    assert!(v.to_string().contains("workspace"), "{v}");
    for law in Law::ALL {
        match simulate(&s, law, RunOptions::default(), &mut |_, _| {}) {
            Err(SimError::Workspace(w)) => assert_eq!(w, v, "{law}"),
            Err(e) => panic!("{law}: expected SimError::Workspace, got {e}"),
            Ok(_) => panic!("{law}: expected SimError::Workspace, got a trace"),
        }
    }
}

/// docs/model.md §4: at the home pose no wrench balances a roll beyond about 0.175 rad. The
/// largest feasible static roll comes from the workspace module (docs/workspace.md); the
/// scenario loader's workspace check agrees on both sides of it.
#[test]
fn static_roll_limit_at_home_is_0_1732_rad() {
    let feasible = |roll: f64| {
        let mut s = paper_scenario();
        s.duration = 0.01;
        s.disturbance.scale = 0.0;
        for a in s.reference.axes.iter_mut() {
            a.terms.clear();
        }
        s.reference.axes[2].offset = 5.5;
        s.reference.axes[3].offset = roll;
        check_workspace(&s).is_ok()
    };
    let s = paper_scenario();
    let home = nalgebra::Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0);
    let lo = largest_static_rotation(&s.plant, &home, 0, 1.0, 1.0, 1e-7).expect("home is feasible");
    eprintln!("largest feasible static roll at home: {lo:.5} rad");
    assert!(
        (lo - 0.1732).abs() < 1e-3,
        "static roll limit {lo} rad, docs/model.md §4 says about 0.175"
    );
    assert!(
        feasible(0.999 * lo) && !feasible(1.001 * lo),
        "check_workspace agrees"
    );
    // Symmetric in the sign of the roll (the geometry is mirror-symmetric).
    let minus = largest_static_rotation(&s.plant, &home, 0, -1.0, 1.0, 1e-7).unwrap();
    assert!((minus - lo).abs() < 1e-6, "−{minus} vs +{lo}");
    assert!(feasible(-0.95 * lo) && !feasible(-1.05 * lo));
}

/// A reference whose required wrench is not finite (the acceleration overflows) is not in
/// the workspace. The tension solver answers such a wrench with `SolverFailed`, which
/// check_workspace counts as feasible.
#[test]
fn a_non_finite_required_wrench_leaves_the_workspace() {
    let mut s = paper_scenario();
    // Valid by the scenario rules (finite amplitude, period > 0), but ẍ_d = A (2π/P)² sin
    // overflows: the motion needs an infinite force at almost every instant.
    s.reference.axes[0].terms[0].amplitude = 1e-10;
    s.reference.axes[0].terms[0].period = 1e-160;
    assert!(s.reference.eval(0.37).accel[0].is_infinite());
    let v = check_workspace(&s).expect_err("an infinite wrench is not feasible");
    assert!(
        v.infeasible_instants > v.checked_instants / 2,
        "{} of {} instants flagged",
        v.infeasible_instants,
        v.checked_instants
    );
}
