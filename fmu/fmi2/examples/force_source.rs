//! Second example FMU (Co-Simulation only): a sinusoidal force `F = amplitude sin(omega t)`.
//! Its output `F` has the name of the oscillator's input, so the two connect by equal names
//! (used by the SSP tests). Build: `cargo build -p cdpr-fmi2 --example force_source`.

use cdpr_fmi2::{
    InstanceContext, Log, Model, ModelError, ModelInfo, ModelResult, UnitDef, ValueRef, Variable,
};
use serde::{Deserialize, Serialize};

const F: u32 = 0;
const AMPLITUDE: u32 = 1;
const OMEGA: u32 = 2;

/// The source: parameters and the current time.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ForceSource {
    amplitude: f64,
    omega: f64,
    time: f64,
}

impl Model for ForceSource {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "ForceSource".into(),
            model_identifier: "ForceSource".into(),
            guid: "{0b8f6a51-5c51-4f0e-9a43-6f4be0d1f001}".into(),
            description: "Sinusoidal force F = amplitude sin(omega t) (cdpr-fmi2 example)".into(),
            version: "1.0".into(),
            co_simulation: true,
            model_exchange: false,
            can_handle_variable_step: true,
            default_experiment: Some((0.0, 10.0, 0.01)),
            units: vec![
                UnitDef::new("N", 1, 1, -2, 0),
                UnitDef::new("rad/s", 0, 0, -1, 1),
            ],
            enumerations: vec![],
            log_categories: vec![],
            variables: vec![
                Variable::output("F", F, Some("N"))
                    .depends_on(vec![])
                    .describe("the force"),
                Variable::parameter("amplitude", AMPLITUDE, 1.0, Some("N")).tunable(),
                Variable::parameter("omega", OMEGA, 1.0, Some("rad/s")),
            ],
            states: vec![],
            event_indicators: 0,
        }
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(ForceSource {
            amplitude: 1.0,
            omega: 1.0,
            time: 0.0,
        })
    }

    fn get_real(&mut self, vr: ValueRef) -> ModelResult<f64> {
        match vr {
            F => Ok(self.amplitude * (self.omega * self.time).sin()),
            AMPLITUDE => Ok(self.amplitude),
            OMEGA => Ok(self.omega),
            _ => Err(ModelError::error(format!("no Real variable {vr}"))),
        }
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        match vr {
            AMPLITUDE => self.amplitude = value,
            OMEGA => self.omega = value,
            _ => {
                return Err(ModelError::error(format!(
                    "Real variable {vr} cannot be set"
                )))
            }
        }
        Ok(())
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

cdpr_fmi2::export_fmu!(ForceSource);
