use cdpr::control::Law;
use cdpr::metrics::Metrics;
use cdpr::scenario::Scenario;
use cdpr::sim::{simulate, RunOptions};
fn main() {
    let s = Scenario::load(std::path::Path::new("scenarios/paper.toml")).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    for law in [Law::AstcFf, Law::Astc, Law::Atsmc] {
        let t0 = std::time::Instant::now();
        match simulate(&s, law, RunOptions::default(), &mut |_, _| {}) {
            Ok(tr) => println!(
                "{law}: {:.2}s {:?}",
                t0.elapsed().as_secs_f64(),
                Metrics::of(&tr)
            ),
            Err(e) => println!("{law}: error {e}"),
        }
    }
}
