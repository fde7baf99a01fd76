//! Speed of the hot paths, printed as figures (run: `cargo bench --bench hot_paths`).
//! A benchmark, not a test: timings depend on the machine and its load.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::hint::black_box;
use std::time::Instant;

use cdpr::control::{Command, ControlError, Controller, Law, Measurement};
use cdpr::kinematics::CableState;
use cdpr::nalgebra::Vector6;
use cdpr::plant::{Noise, Plant};
use cdpr::reference::RefPoint;
use cdpr::scenario::Scenario;
use cdpr::sim::{simulate, RunOptions};
use cdpr::tension::{TensionSolver, TensionStatus};

#[path = "../tests/common/mod.rs"]
mod common;

fn time<F: FnMut()>(name: &str, iters: usize, mut f: F) {
    for _ in 0..iters / 10 {
        f();
    }
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t0 = Instant::now();
        for _ in 0..iters {
            f();
        }
        best = best.min(t0.elapsed().as_secs_f64() / iters as f64);
    }
    println!("{name:<52} {:>10.3} µs", best * 1e6);
}

/// The active-set tension solve with bounds active on `robot` around `centre`: a set of
/// wrenches from tensions with many cables at their bounds, solved in turn (each solve
/// warm-starts from the previous wrench's active set), the same wrench again (the warm
/// start is the answer), and Clarabel on the same wrenches.
fn tension_bench(name: &str, robot: &cdpr::robot::Robot, centre: &Vector6<f64>) {
    let m = robot.cables();
    let mut cables = CableState::new(robot);
    cables.update(robot, centre).unwrap();
    let mut solver = TensionSolver::new(robot);
    let mut rng = common::Rng::new(3);
    let mut t = vec![0.0; m];
    let mut wrenches = Vec::new();
    let mut gen = vec![0.0; m];
    while wrenches.len() < 64 {
        for x in gen.iter_mut() {
            let c = rng.uniform(0.0, 1.0);
            *x = if c < 0.4 {
                robot.tension_min
            } else if c < 0.6 {
                robot.tension_max
            } else {
                rng.uniform(robot.tension_min, robot.tension_max)
            };
        }
        let u = cables.wrench(&gen);
        if solver.solve(&cables.structure, &u, &mut t).status == TensionStatus::Qp {
            wrenches.push(u);
        }
    }
    let mut k = 0;
    time(
        &format!(
            "tension solve, bounds active, exact, {name} (r = {})",
            m - 6
        ),
        20_000,
        || {
            k = (k + 1) % wrenches.len();
            black_box(solver.solve(&cables.structure, black_box(&wrenches[k]), &mut t));
        },
    );
    let u = wrenches[0];
    time(
        &format!("  same wrench again (warm start hits), r = {}", m - 6),
        20_000,
        || {
            black_box(solver.solve(&cables.structure, black_box(&u), &mut t));
        },
    );
    time(&format!("  Clarabel, r = {}", m - 6), 200, || {
        k = (k + 1) % wrenches.len();
        black_box(solver.solve_clarabel(&cables.structure, black_box(&wrenches[k]), &mut t, None));
    });
}

/// The bound on a sample's cost (docs/fmu.md): a random search for the slowest samples a
/// master can ask for. Measured poses anywhere in the robot's frame (the box of its world
/// anchors grown by its largest side, where the controller runs its full tension
/// distribution), any orientation; per pose and law a fresh controller, the mean of 20
/// samples (command + advance) against the reference at its centre. Prints the slowest
/// pose per robot, and the median.
fn worst_samples() {
    let paper = Scenario::paper();
    let hall12 = Scenario::load(std::path::Path::new("scenarios/hall12.toml")).unwrap();
    let robots = [
        (
            paper.nominal.clone(),
            paper.gains.clone(),
            paper.sample_period,
        ),
        (
            hall12.nominal.clone(),
            hall12.gains.clone(),
            hall12.sample_period,
        ),
        (
            common::synthetic_robot(24),
            paper.gains.clone(),
            paper.sample_period,
        ),
    ];
    let mut rng = common::Rng::new(17);
    for (robot, gains, te) in robots {
        let b = cdpr::workspace::anchor_box(&robot);
        let (lo, hi): ([f64; 3], [f64; 3]) = (
            std::array::from_fn(|k| b[k][0]),
            std::array::from_fn(|k| b[k][1]),
        );
        let grow = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
        let centre: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        let mut reference = paper.reference.eval(0.0);
        reference.pose = Vector6::new(centre[0], centre[1], centre[2], 0.0, 0.0, 0.0);
        reference.pose_dot = Vector6::zeros();
        reference.accel = Vector6::zeros();
        let mut meas = cdpr::control::Measurement {
            pose: Vector6::zeros(),
            pose_dot: Vector6::zeros(),
        };
        // Mean time of 20 samples from a fresh controller at `pose`.
        let sample = |law: Law, pose: &Vector6<f64>, meas: &mut cdpr::control::Measurement| {
            meas.pose = *pose;
            let mut c = Controller::new(law, &robot, &gains, te).unwrap();
            let t0 = Instant::now();
            for _ in 0..20 {
                let _ = black_box(c.command(black_box(meas), black_box(&reference)));
                c.advance();
            }
            t0.elapsed().as_secs_f64() / 20.0
        };
        // The search, then the 10 slowest candidates timed again, best of 5 (one pass is
        // at the mercy of the machine's load).
        let mut found = Vec::new();
        for _ in 0..300 {
            let mut pose = Vector6::zeros();
            for k in 0..3 {
                pose[k] = rng.uniform(lo[k] - grow, hi[k] + grow);
                pose[k + 3] = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
            }
            for law in Law::ALL {
                found.push((sample(law, &pose, &mut meas), pose, law));
            }
        }
        found.sort_by(|a, b| b.0.total_cmp(&a.0));
        let median = found[found.len() / 2].0;
        let mut worst = (0.0, Vector6::zeros(), "");
        for (_, pose, law) in found.iter().take(10) {
            let best = (0..5)
                .map(|_| sample(*law, pose, &mut meas))
                .fold(f64::INFINITY, f64::min);
            if best > worst.0 {
                worst = (best, *pose, law.id());
            }
        }
        println!(
            "{:<52} {:>10.3} µs  (median {:.3} µs; {} at {:.3?})",
            format!("worst sample, 300 poses x 3 laws, m = {}", robot.cables()),
            worst.0 * 1e6,
            median * 1e6,
            worst.2,
            worst.1.as_slice()
        );
    }
}

fn main() {
    let s = Scenario::paper();
    let r = s.reference.eval(1.0);
    let noise = s.noise.as_ref().unwrap().generator();
    let mut plant = Plant::new(&s.plant, 1.0, r.pose, r.pose_dot, noise).unwrap();
    let meas = *plant.measurement();
    control_steps(&s, &r, &meas);
    worst_samples();
    let cables = kinematics(&s, &r);
    tension_solves(&s, &cables);
    plant_steps(&mut plant, &r);
    whole_runs(&s);
}

/// A control step of each law, at the sample of t = 1 s and at the worst measurements.
fn control_steps(s: &Scenario, r: &RefPoint, meas: &Measurement) {
    let meas = *meas;
    println!("best of 5 runs, time per call");
    for law in Law::ALL {
        let label = format!("control step {} (command + advance)", law.id());
        time_control_steps(s, law, &label, 20_000, &meas, r, |c| {
            c.expect("the sample of t = 1 s commands");
        });
    }
    // The worst samples a master can ask for (docs/fmu.md states the bound): measurements
    // outside the robot's frame (x = 1e5 m; the fuzzer's (-10, -1000, 10, 0, 1.4, -0.5),
    // 10 ms per sample before the frame check) take the cheap distribution; inside the
    // frame the worst pose a random search found (an orientation where W is
    // ill-conditioned: the solver's Clarabel fallback).
    let absurd: [(&str, [f64; 6]); 3] = [
        ("x = 1e5 m", [1e5, r.pose[1], r.pose[2], 0.0, 0.0, 0.0]),
        (
            "(-10, -1000, 10, 0, 1.4, -0.5)",
            [-10.0, -1000.0, 10.0, 0.0, 1.4, -0.5],
        ),
        (
            "in the frame, (-0.2, -1.41, 5.05, -1.6, -0.015, -3.07)",
            [-0.1976, -1.4143, 5.0506, -1.6046, -0.0150, -3.0696],
        ),
    ];
    for (what, pose) in absurd {
        let mut m = meas;
        m.pose = Vector6::from(pose);
        for law in Law::ALL {
            let label = format!("  same, measured {what}, {}", law.id());
            time_control_steps(s, law, &label, 200, &m, r, |_| {});
        }
    }
}

/// Times `calls` control steps (command + advance) of a fresh `law` controller of `s` on
/// `meas` and `r`, under `label`; `check` sees each command's result.
fn time_control_steps(
    s: &Scenario,
    law: Law,
    label: &str,
    calls: usize,
    meas: &Measurement,
    r: &RefPoint,
    check: impl Fn(Result<&Command, ControlError>),
) {
    let mut c = Controller::new(law, &s.nominal, &s.gains, s.sample_period).unwrap();
    time(label, calls, || {
        check(black_box(c.command(black_box(meas), black_box(r))));
        c.advance();
    });
}

/// The cable kinematics and the forward kinematics (warm); returns the cable state at
/// the pose of t = 1 s.
fn kinematics(s: &Scenario, r: &RefPoint) -> CableState {
    let mut cables = CableState::new(&s.plant);
    time("cable kinematics + structure matrix", 100_000, || {
        cables.update(&s.plant, black_box(&r.pose)).unwrap();
    });
    // Forward kinematics at m = 8, warm: the lengths at t = 1 s from the pose of the sample
    // before (t = 0.999 s), as the controller from cable lengths runs it; and the rates.
    {
        let mut fk = cdpr::forward::ForwardKinematics::new(&s.plant);
        cables.update(&s.plant, &r.pose).unwrap();
        let lengths = cables.length.clone();
        let mut speeds = vec![0.0; 8];
        cables.speeds(
            &cdpr::kinematics::twist_from_pose_dot(&r.pose, &r.pose_dot),
            &mut speeds,
        );
        let before = s.reference.eval(1.0 - s.sample_period).pose;
        time(
            "forward kinematics, warm (m = 8, pose from 1 ms before)",
            100_000,
            || {
                black_box(
                    fk.solve(&s.plant, black_box(&lengths), black_box(&before))
                        .unwrap(),
                );
            },
        );
        time("  + rates from the cable speeds", 100_000, || {
            fk.solve(&s.plant, black_box(&lengths), black_box(&before))
                .unwrap();
            black_box(fk.pose_dot(black_box(&speeds)).unwrap());
        });
    }
    cables
}

/// The tension solves: closed form, bounds active, and the paper's and synthetic robots'.
fn tension_solves(s: &Scenario, cables: &CableState) {
    let mut solver = TensionSolver::new(&s.plant);
    let mut t = vec![0.0; 8];
    let u = Vector6::new(10.0, -20.0, 392.4, 5.0, -3.0, 1.0);
    time("tension solve, closed form", 100_000, || {
        black_box(solver.solve(&cables.structure, black_box(&u), &mut t));
    });
    let u_qp = Vector6::new(0.0, 0.0, 60000.0, 0.0, 0.0, 0.0);
    time(
        "tension solve, bounds active, Clarabel (before)",
        500,
        || {
            black_box(solver.solve_clarabel(&cables.structure, black_box(&u_qp), &mut t, None));
        },
    );
    tension_bench(
        "paper robot",
        &s.plant,
        &Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0),
    );
    for m in [10, 12] {
        let robot = common::synthetic_robot(m);
        tension_bench(
            &robot.name,
            &robot,
            &Vector6::new(0.0, 0.0, 5.0, 0.0, 0.0, 0.0),
        );
    }
}

/// The plant's derivative, right-hand side and steps.
fn plant_steps(plant: &mut Plant, r: &RefPoint) {
    let tension = [5000.0; 8];
    let zero = Vector6::zeros();
    time(
        "Plant::derivative (ME: cable state refreshed too)",
        100_000,
        || {
            black_box(
                plant
                    .derivative(1.0, black_box(&r.pose), &r.pose_dot, &tension, &zero)
                    .unwrap(),
            );
        },
    );
    for m in [6, 8, 12, 24] {
        let robot = common::synthetic_robot(m);
        let pose = Vector6::new(0.1, -0.2, 5.0, 0.02, -0.03, 0.05);
        let pose_dot = Vector6::new(0.1, 0.2, -0.1, 0.05, 0.02, -0.04);
        let p = Plant::new(&robot, 0.0, pose, pose_dot, Noise::none()).unwrap();
        let t = vec![2000.0; m];
        time(
            &format!("Plant::rhs, one call (with the factor and lanes a step shares), m = {m}"),
            200_000,
            || {
                black_box(p.rhs(0.0, black_box(&pose), &pose_dot, &t, &zero).unwrap());
            },
        );
        time(
            &format!("  plant step 1 ms = 40 stages, m = {m}"),
            5_000,
            || {
                let mut q = p.clone();
                q.step(1e-3, 1e-4, &t, &|_| zero).unwrap();
                black_box(q);
            },
        );
    }
    time("plant step, Te = 1 ms (10 RK4 substeps)", 2_000, || {
        let mut p = plant.clone();
        p.step(1e-3, 1e-4, &tension, &|_| zero).unwrap();
        black_box(p);
    });
}

/// A whole run of the paper scenario, and its timeseries.csv.
fn whole_runs(s: &Scenario) {
    let tr = simulate(s, Law::AstcFf, RunOptions::default(), &mut |_, _| {}).unwrap();
    let dir = std::env::temp_dir().join(format!("cdpr-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("timeseries.csv");
    let t0 = Instant::now();
    cdpr::report::write_timeseries(&tr, &csv).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{:<52} {:>10.3} µs  ({:.1} MB in {:.1} ms)",
        "timeseries.csv, per sample",
        wall * 1e6 / tr.len() as f64,
        std::fs::metadata(&csv).unwrap().len() as f64 / 1e6,
        wall * 1e3
    );
    let _ = std::fs::remove_dir_all(&dir);
    let t0 = Instant::now();
    let tr = simulate(s, Law::AstcFf, RunOptions::default(), &mut |_, _| {}).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{:<52} {:>10.3} s  ({:.2} µs per sample, recording included)",
        "paper scenario, ASTC+FF, 10 s",
        wall,
        wall * 1e6 / tr.len() as f64
    );
}
