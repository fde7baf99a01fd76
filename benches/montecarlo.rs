//! The Monte Carlo of the paper scenario through the three FMUs in the C master
//! (tests/c/master.c): 64 runs of 10 s at 1 ms, noise seeds 1..=64, each a whole process
//! (load the libraries, instantiate, initialize, 10 001 communication steps, free), one
//! after the other; reported as runs per second. A benchmark, not a test: the figures
//! depend on the machine and its load.
//!
//! Run: `cargo bench --bench montecarlo` (the release libraries of this workspace,
//! `target/release`). With `MONTECARLO_BEFORE=DIR` (a folder holding the three release
//! libraries of another build: libcdpr_fmu_plant.so, ..., and, for a build whose variables
//! differ from today's, its CdprPlant.xml, ... as `cdpr-pack --xml-dir` writes them) both are
//! measured, seed by seed in turn so that both see the same machine, and with
//! `MONTECARLO_FIGURE=PATH` the wall time of every run is drawn to PATH
//! (docs/figures/montecarlo.png). Needs gcc (Linux).
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use cdpr::plot::{figure, Panel, Series};

const SEEDS: u32 = 64;
const MODELS: [(&str, &str); 3] = [
    ("CdprPlant", "cdpr_fmu_plant"),
    ("CdprController", "cdpr_fmu_controller"),
    ("CdprReference", "cdpr_fmu_reference"),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(cmd: &mut Command, what: &str) {
    let out = cmd.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        out.status.success(),
        "{what} failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The adapter crate's folder under fmu/ of the library `stem` (cdpr_fmu_plant → plant),
/// where its committed modelDescription (`<id>.xml`) lives.
fn crate_dir(stem: &str) -> &str {
    stem.trim_start_matches("cdpr_fmu_")
}

/// The three FMU folders the master loads (modelDescription.xml, binaries/linux64/<id>.so)
/// for the libraries in `libs` (and the descriptions there, if any), under `dir`.
fn fmu_dirs(libs: &Path, dir: &Path) -> Vec<PathBuf> {
    MODELS
        .iter()
        .map(|(id, stem)| {
            let d = dir.join(id);
            let bin = d.join("binaries/linux64");
            std::fs::create_dir_all(&bin).unwrap();
            // the build's own description when its folder holds one (an older build's
            // variables and GUIDs), else the committed one
            let own = libs.join(format!("{id}.xml"));
            let xml = if own.exists() {
                own
            } else {
                root()
                    .join("fmu")
                    .join(crate_dir(stem))
                    .join(format!("{id}.xml"))
            };
            std::fs::copy(&xml, d.join("modelDescription.xml"))
                .unwrap_or_else(|e| panic!("{}: {e}", xml.display()));
            let lib = libs.join(format!("lib{stem}.so"));
            std::fs::copy(&lib, bin.join(format!("{id}.so")))
                .unwrap_or_else(|e| panic!("{}: {e}", lib.display()));
            d
        })
        .collect()
}

/// Wall time [s] of one run of the master for `seed`.
fn once(master: &Path, dirs: &[PathBuf], seed: u32) -> f64 {
    let t0 = Instant::now();
    run(
        Command::new(master)
            .arg("--seed")
            .arg(seed.to_string())
            .args(dirs),
        "master",
    );
    t0.elapsed().as_secs_f64()
}

fn main() {
    let target = root().join("target");
    let work = target.join("montecarlo");
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();
    let master = work.join("master");
    run(
        Command::new("gcc")
            .args(["-std=c99", "-D_DEFAULT_SOURCE", "-O2", "-o"])
            .arg(&master)
            .arg(root().join("tests/c/master.c"))
            .args(["-ldl", "-lm"]),
        "gcc tests/c/master.c",
    );
    let mut builds = vec![("this build".to_string(), target.join("release"))];
    if let Ok(before) = std::env::var("MONTECARLO_BEFORE") {
        builds.insert(0, ("before".to_string(), PathBuf::from(before)));
    }
    let dirs: Vec<Vec<PathBuf>> = builds
        .iter()
        .enumerate()
        .map(|(i, (_, libs))| fmu_dirs(libs, &work.join(i.to_string())))
        .collect();
    let mut walls = vec![Vec::new(); builds.len()];
    for seed in 1..=SEEDS {
        for (b, d) in dirs.iter().enumerate() {
            walls[b].push(once(&master, d, seed));
        }
    }
    println!(
        "Monte Carlo of the paper scenario through the C master: {SEEDS} runs of 10 s at 1 ms (noise seeds 1..={SEEDS}), whole processes one after the other"
    );
    let mut series = Vec::new();
    for ((name, libs), w) in builds.iter().zip(&walls) {
        let total: f64 = w.iter().sum();
        let mut sorted = w.clone();
        sorted.sort_by(f64::total_cmp);
        println!(
            "{:<12} {:>6.2} runs/s  (64 runs in {:.2} s; per run median {:.0} ms, best {:.0} ms)  {}",
            name,
            SEEDS as f64 / total,
            total,
            sorted[sorted.len() / 2] * 1e3,
            sorted[0] * 1e3,
            libs.display()
        );
        series.push(Series {
            label: format!("{name}: {:.2} runs/s", SEEDS as f64 / total),
            x: (1..=SEEDS).map(f64::from).collect(),
            y: w.iter().map(|s| s * 1e3).collect(),
        });
    }
    if let Ok(path) = std::env::var("MONTECARLO_FIGURE") {
        let panel = Panel {
            title: format!("{SEEDS} runs of the paper scenario (10 s at 1 ms) through the three FMUs in the C master"),
            x_label: "noise seed".into(),
            y_label: "wall time of the run [ms]".into(),
            series,
            y_range: None,
            legend: true,
        };
        figure(
            Path::new(&path),
            "Monte Carlo through the FMUs: runs per second",
            &[panel],
            1,
            1000,
            500,
        )
        .expect("figure");
        println!("wrote {path}");
    }
}
