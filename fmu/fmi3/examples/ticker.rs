//! Example FMU of the FMI 3.0 layer's tests: a clock, Co-Simulation with event mode (a time
//! event every `period`; the layer gives the model its time). Its [`fmi3_export::Export3::next_event_time`]
//! panics on purpose when the Boolean parameter `panic_on_event` is true (**for tests
//! only**), to check that a panic inside the FMI 3.0 layer is logged through the importer's
//! logger, returns fmi3Fatal and is never printed to the host's stderr.
//!
//! Build: `cargo build -p fmi3-export --example ticker` → `target/debug/examples/libticker.so`.

use fmi2_export::declare::Vars;
use fmi2_export::{InstanceContext, Log, Model, ModelInfo, ModelResult, UnitDef};
use serde::{Deserialize, Serialize};

/// The clock: its period and the test switch.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Ticker {
    period: f64,
    panic_on_event: bool,
}

impl Model for Ticker {
    fn declare() -> Vars<Self> {
        let mut info = ModelInfo::named(
            "Ticker",
            "A clock with a time event every period (fmi3-export example)",
        );
        info.guid = "{5a1c2e3d-7b4f-4c1e-9d2a-3f6b8e0c1d02}".into();
        info.default_experiment = Some((0.0, 1.0, 0.1));
        info.units = vec![UnitDef::new("s", 0, 0, 1, 0)];
        let mut d: Vars<Self> = Vars::new(info);
        d.real("period")
            .parameter()
            .unit("s")
            .min(0.0)
            .start(0.1)
            .about("time between two events (> 0)")
            .field(|s| &mut s.period);
        d.boolean("panic_on_event")
            .parameter()
            .start(false)
            .about("TEST ONLY: when true, asking for the next time event panics on purpose")
            .field(|s| &mut s.panic_on_event);
        d
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(Ticker {
            period: 0.1,
            panic_on_event: false,
        })
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }

    /// Nothing to advance: the clock is its time, which the layer keeps.
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }
}

/// FMI 3.0: Co-Simulation with event mode, an event every period.
impl fmi3_export::Export3 for Ticker {
    const HAS_EVENT_MODE: bool = true;

    fn next_event_time(&self, time: f64) -> Option<f64> {
        if self.panic_on_event {
            panic!("deliberate test panic in next_event_time at t = {time}");
        }
        Some(((time / self.period).floor() + 1.0) * self.period)
    }
}

fmi2_export::export_fmu!(Ticker);
fmi3_export::export_fmu3!(Ticker);
