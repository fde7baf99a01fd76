//! `cdpr paper`: every law of the scenario, the claims, the summary and the figures.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use indicatif::MultiProgress;

use cdpr::claims;
use cdpr::control::Law;
use cdpr::metrics::Metrics;
use cdpr::report;
use cdpr::scenario::Scenario;
use cdpr::sim::{RunOptions, Trace};

use super::progress::{run_shown, Progress};
use super::{mkdir, write_metrics};

#[derive(Args)]
pub(crate) struct PaperArgs {
    /// Scenario file (TOML).
    #[arg(long, default_value = "scenarios/paper.toml")]
    scenario: PathBuf,
    /// Output folder (created).
    #[arg(long, default_value = "out/paper")]
    out: PathBuf,
    /// Skip the figures.
    #[arg(long)]
    no_figures: bool,
    /// Skip the per-law timeseries.csv files.
    #[arg(long)]
    no_timeseries: bool,
}

/// `cdpr paper`: every law of the scenario, the claims, the summary and the figures.
pub(crate) fn run(args: PaperArgs) -> anyhow::Result<()> {
    let s = Scenario::load(&args.scenario)?;
    let PaperArgs {
        out,
        no_figures,
        no_timeseries,
        ..
    } = args;
    mkdir(&out)?;
    let mut metrics = BTreeMap::new();
    let mut traces = BTreeMap::new();
    // the laws run side by side (rayon, one per core), each writing its own folder; the
    // summary is assembled in the scenario's order of the laws
    let multi = MultiProgress::new();
    let runs: Vec<anyhow::Result<(Law, Trace, f64, Metrics)>> = {
        use rayon::prelude::*;
        s.laws
            .par_iter()
            .map(|&law| {
                let p = Progress::within(law.id(), &multi);
                let (trace, wall) = run_shown(&s, law, RunOptions::default(), p)?;
                let m = Metrics::of(&trace);
                let dir = out.join(law.id());
                mkdir(&dir)?;
                if !no_timeseries {
                    report::write_timeseries(&trace, &dir.join("timeseries.csv"))?;
                }
                write_metrics(&s, law, trace.len(), m, &dir)?;
                Ok((law, trace, wall, m))
            })
            .collect()
    };
    for r in runs {
        let (law, trace, wall, m) = r?;
        eprintln!("{:>8}: {} samples in {wall:.2} s", law.label(), trace.len());
        metrics.insert(law, m);
        traces.insert(law, trace);
    }
    let claims = claims::decide(&s, &metrics, &traces);
    let summary = report::Summary {
        scenario: s.name.clone(),
        laws: metrics
            .iter()
            .map(|(l, m)| (l.id().to_string(), *m))
            .collect(),
        claims: claims.clone(),
    };
    report::write_json(&summary, &out.join("summary.json"))?;
    let md = report::summary_markdown(&s, &metrics, &claims);
    std::fs::write(out.join("summary.md"), &md)
        .with_context(|| out.join("summary.md").display().to_string())?;
    if !no_figures {
        let files = report::paper_figures(&s, &traces, &out)?;
        eprintln!("figures: {}", files.join(", "));
    }
    println!("{md}");
    println!("wrote {}/summary.json, summary.md", out.display());
    Ok(())
}
