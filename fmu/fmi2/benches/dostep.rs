//! fmi2DoStep of each cdpr FMU through the C ABI, as an importer calls it: the release cdylibs
//! loaded with dlopen, the paper's closed loop wired by value references (reference →
//! controller ← plant, controller → plant), each call timed on its own. Printed as figures
//! (run: `cargo bench -p fmi2-export --bench dostep`). A benchmark, not a test: the timings
//! depend on the machine and its load.
//!
//! Per communication step of 1 ms (the paper's sample period) it reports, per FMU, the time
//! of fmi2DoStep alone and of one exchange (fmi2SetReal of the inputs + fmi2GetReal of the
//! outputs the loop reads), medians over the steps of a 10 s run and the best of 3 runs.

#[path = "../tests/common/mod.rs"]
#[allow(unused_imports)]
mod common;

use std::time::Instant;

use common::fmu::{Comp, Fmu};
use common::workspace_library;
use fmi_rs::fmi2::types::fmi2Status;

const STEP: f64 = 1e-3;
const STEPS: usize = 10_000;

fn names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

fn vrs(fmu: &Fmu, names: &[String]) -> Vec<u32> {
    names.iter().map(|n| fmu.vr(n)).collect()
}

fn ok(s: fmi2Status, what: &str, c: &Comp<'_>) {
    assert_eq!(s, fmi2Status::Ok, "{what}: {}", c.text());
}

/// Per-FMU timings [s] of one 10 s closed-loop run: (do_step, exchange) per step.
struct Timings {
    plant: (Vec<f64>, Vec<f64>),
    controller: (Vec<f64>, Vec<f64>),
    reference: (Vec<f64>, Vec<f64>),
}

fn run(plant: &Fmu, controller: &Fmu, reference: &Fmu) -> Timings {
    let p = plant.instantiate("plant", 1).expect("plant");
    let c = controller.instantiate("controller", 1).expect("controller");
    let r = reference.instantiate("reference", 1).expect("reference");
    for (x, n) in [(&p, "plant"), (&c, "controller"), (&r, "reference")] {
        ok(x.init(), n, x);
    }
    let m = 8;
    let ref_out: Vec<String> = ["pose_ref", "pose_dot_ref", "pose_ddot_ref"]
        .iter()
        .flat_map(|b| names(b, 6))
        .collect();
    let meas: Vec<String> = ["pose_meas", "pose_dot_meas"]
        .iter()
        .flat_map(|b| names(b, 6))
        .collect();
    let (r_out, r_ext) = (
        vrs(reference, &ref_out),
        vrs(reference, &names("wrench_ext", 6)),
    );
    let (c_ref, c_meas) = (vrs(controller, &ref_out), vrs(controller, &meas));
    let c_ten = vrs(controller, &names("tension", m));
    let (p_meas, p_ten) = (vrs(plant, &meas), vrs(plant, &names("tension", m)));
    let p_ext = vrs(plant, &names("wrench_ext", 6));
    let mut t_ = Timings {
        plant: (Vec::with_capacity(STEPS), Vec::with_capacity(STEPS)),
        controller: (Vec::with_capacity(STEPS), Vec::with_capacity(STEPS)),
        reference: (Vec::with_capacity(STEPS), Vec::with_capacity(STEPS)),
    };
    let mut t = 0.0;
    for k in 0..STEPS {
        // exchange at t: reference and plant outputs into the controller, its tensions
        // and the disturbance into the plant
        let t0 = Instant::now();
        let (s1, refs) = r.get_real(&r_out);
        let (s2, ext) = r.get_real(&r_ext);
        let tr = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let (s3, y) = p.get_real(&p_meas);
        let tp = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let s4 = c.set_real(&c_ref, &refs);
        let s5 = c.set_real(&c_meas, &y);
        let (s6, ten) = c.get_real(&c_ten);
        let tc = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let s7 = p.set_real(&p_ten, &ten);
        let s8 = p.set_real(&p_ext, &ext);
        let tp = tp + t0.elapsed().as_secs_f64();
        for (s, what) in [(s1, "ref get"), (s2, "ref get"), (s3, "plant get")] {
            ok(s, what, &p);
        }
        for (s, what) in [(s4, "ctl set"), (s5, "ctl set"), (s6, "ctl get")] {
            ok(s, what, &c);
        }
        ok(s7, "plant set", &p);
        ok(s8, "plant set", &p);
        t_.reference.1.push(tr);
        t_.plant.1.push(tp);
        t_.controller.1.push(tc);
        for (x, acc) in [
            (&r, &mut t_.reference.0),
            (&c, &mut t_.controller.0),
            (&p, &mut t_.plant.0),
        ] {
            let t0 = Instant::now();
            let s = x.do_step(t, STEP);
            acc.push(t0.elapsed().as_secs_f64());
            ok(s, &format!("doStep at step {k}"), x);
        }
        t = (k + 1) as f64 * STEP;
    }
    t_
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let plant = Fmu::load(&workspace_library("cdpr-fmu-plant", "cdpr_fmu_plant"));
    let controller = Fmu::load(&workspace_library(
        "cdpr-fmu-controller",
        "cdpr_fmu_controller",
    ));
    let reference = Fmu::load(&workspace_library(
        "cdpr-fmu-reference",
        "cdpr_fmu_reference",
    ));
    let mut best = [[f64::INFINITY; 2]; 3];
    let mut wall = f64::INFINITY;
    for _ in 0..3 {
        let t0 = Instant::now();
        let mut t = run(&plant, &controller, &reference);
        wall = wall.min(t0.elapsed().as_secs_f64());
        for (i, (d, x)) in [&mut t.plant, &mut t.controller, &mut t.reference]
            .into_iter()
            .enumerate()
        {
            best[i][0] = best[i][0].min(median(d));
            best[i][1] = best[i][1].min(median(x));
        }
    }
    println!("fmi2DoStep through the C ABI (dlopen'ed release cdylibs), paper closed loop,");
    println!("communication step 1 ms, medians over {STEPS} steps, best of 3 runs");
    for (i, (name, what)) in [
        ("CdprPlant", "10 RK4 substeps of 0.1 ms"),
        (
            "CdprController",
            "one sample: ASTC+FF + tension distribution",
        ),
        ("CdprReference", "trajectory and disturbance at t + h"),
    ]
    .into_iter()
    .enumerate()
    {
        println!(
            "{:<52} {:>10.3} µs",
            format!("{name} fmi2DoStep ({what})"),
            best[i][0] * 1e6
        );
        println!(
            "{:<52} {:>10.3} µs",
            format!(
                "  {name} {}",
                if i == 1 {
                    "set inputs + get tensions (computes the sample)"
                } else {
                    "fmi2SetReal/fmi2GetReal of the loop"
                }
            ),
            best[i][1] * 1e6
        );
    }
    println!(
        "{:<52} {:>10.3} s",
        "closed loop, 10 s simulated, three FMUs", wall
    );
}
