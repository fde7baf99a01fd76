//! Second example FMU (Co-Simulation only): a sinusoidal force `F = amplitude sin(omega t)`.
//! Its output `F` has the name of the oscillator's input, so the two connect by equal names
//! (used by the SSP tests). Build: `cargo build -p fmi2-export --example force_source`.

use fmi2_export::declare::Vars;
use fmi2_export::{InstanceContext, Log, Model, ModelInfo, ModelResult, UnitDef};
use serde::{Deserialize, Serialize};

/// The source: parameters and the current time.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ForceSource {
    amplitude: f64,
    omega: f64,
    time: f64,
}

impl Model for ForceSource {
    fn declare() -> Vars<Self> {
        let mut info = ModelInfo::named(
            "ForceSource",
            "Sinusoidal force F = amplitude sin(omega t) (fmi2-export example)",
        );
        info.guid = "{0b8f6a51-5c51-4f0e-9a43-6f4be0d1f001}".into();
        info.default_experiment = Some((0.0, 10.0, 0.01));
        info.units = vec![
            UnitDef::new("N", 1, 1, -2, 0),
            UnitDef::new("rad/s", 0, 0, -1, 1),
        ];
        let mut d: Vars<Self> = Vars::new(info);
        d.real("F")
            .output()
            .unit("N")
            .depends(|_| vec![])
            .about("the force")
            .get(|s, _| Ok(s.amplitude * (s.omega * s.time).sin()));
        d.real("amplitude")
            .parameter()
            .tunable()
            .unit("N")
            .start(1.0)
            .field(|s| &mut s.amplitude);
        d.real("omega")
            .parameter()
            .unit("rad/s")
            .start(1.0)
            .field(|s| &mut s.omega);
        d
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(ForceSource {
            amplitude: 1.0,
            omega: 1.0,
            time: 0.0,
        })
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = t + h;
        Ok(())
    }
}

fmi2_export::export_fmu!(ForceSource);
