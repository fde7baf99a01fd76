//! Speed of the hot paths, printed as figures (run: `cargo bench --bench hot_paths`).
//! A benchmark, not a test: timings depend on the machine and its load.

use std::hint::black_box;
use std::time::Instant;

use cdpr::control::{Controller, Law};
use cdpr::kinematics::CableState;
use cdpr::plant::{Noise, Plant};
use cdpr::scenario::Scenario;
use cdpr::sim::{simulate, RunOptions};
use cdpr::tension::TensionSolver;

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
    println!("{name:<44} {:>10.3} µs", best * 1e6);
}

fn main() {
    let s = Scenario::paper();
    let r = s.reference.eval(1.0);
    let n = s.noise.clone().unwrap();
    let mut plant = Plant::new(
        &s.plant,
        1.0,
        r.pose,
        r.rates,
        Noise::new(n.seed, n.pose_std, n.pose_dot_std),
    )
    .unwrap();
    let meas = *plant.measurement();
    println!("best of 5 runs, time per call");
    for law in Law::ALL {
        let mut c = Controller::new(law, &s.nominal, &s.gains, s.sample_period).unwrap();
        time(
            &format!("control step {} (command + advance)", law.id()),
            20_000,
            || {
                black_box(c.command(black_box(&meas), black_box(&r)).unwrap());
                c.advance();
            },
        );
    }
    let mut cables = CableState::new(&s.plant);
    time("cable kinematics + structure matrix", 100_000, || {
        cables.update(&s.plant, black_box(&r.pose)).unwrap();
    });
    let mut solver = TensionSolver::new(&s.plant);
    let mut t = vec![0.0; 8];
    let u = cdpr::nalgebra::Vector6::new(10.0, -20.0, 392.4, 5.0, -3.0, 1.0);
    time("tension solve, closed form", 100_000, || {
        black_box(solver.solve(&cables.structure, black_box(&u), &mut t));
    });
    let u_qp = cdpr::nalgebra::Vector6::new(0.0, 0.0, 60000.0, 0.0, 0.0, 0.0);
    time("tension solve, QP fallback (Clarabel)", 500, || {
        black_box(solver.solve(&cables.structure, black_box(&u_qp), &mut t));
    });
    let tension = [5000.0; 8];
    let zero = cdpr::nalgebra::Vector6::zeros();
    time("plant right-hand side", 100_000, || {
        black_box(
            plant
                .derivative(1.0, black_box(&r.pose), &r.rates, &tension, &zero)
                .unwrap(),
        );
    });
    time("plant step, Te = 1 ms (10 RK4 substeps)", 2_000, || {
        let mut p = plant.clone();
        p.step(1e-3, 1e-4, &tension, &|_| zero).unwrap();
        black_box(p);
    });
    let t0 = Instant::now();
    let tr = simulate(&s, Law::AstcFf, RunOptions::default(), &mut |_, _| {}).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{:<44} {:>10.3} s  ({:.2} µs per sample, recording included)",
        "paper scenario, ASTC+FF, 10 s",
        wall,
        wall * 1e6 / tr.len() as f64
    );
}
