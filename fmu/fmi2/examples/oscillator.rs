//! Example FMU for testing the export layer: a damped mass-spring oscillator
//!
//! ```text
//! m x'' + c x' + k x = F
//! ```
//!
//! with the continuous states `x` (position, also an output) and `v` (velocity), the input
//! `F`, the parameters `m`, `k` (fixed), `c` (tunable), the output `energy`, Co-Simulation by
//! internal RK4 sub-steps of at most `max_step`, and Model Exchange.
//!
//! It also exercises the other type classes: an Integer output `steps`, an enumeration
//! parameter `integrator` (RK4 or explicit Euler), a String parameter `label` and a Boolean
//! parameter `panic_on_step`, which is **for tests only**: when true, the next fmi2DoStep or
//! fmi2GetDerivatives panics on purpose, to check that the layer's panic guard turns it into
//! fmi2Fatal instead of a crash.
//!
//! Build: `cargo build -p cdpr-fmi2 --example oscillator` → `target/debug/examples/liboscillator.so`.

use cdpr_fmi2::{
    Causality, Enumeration, InstanceContext, Log, Model, ModelError, ModelInfo, ModelResult, Start,
    UnitDef, ValueRef, Variability, Variable,
};
use serde::{Deserialize, Serialize};

/// Real value references.
mod vr {
    pub const TIME: u32 = 0;
    pub const X: u32 = 1;
    pub const DER_X: u32 = 2;
    pub const V: u32 = 3;
    pub const DER_V: u32 = 4;
    pub const F: u32 = 5;
    pub const M: u32 = 6;
    pub const K: u32 = 7;
    pub const C: u32 = 8;
    pub const ENERGY: u32 = 9;
    pub const MAX_STEP: u32 = 10;
    // Integer class
    pub const STEPS: u32 = 0;
    pub const INTEGRATOR: u32 = 1;
    // Boolean class
    pub const PANIC_ON_STEP: u32 = 0;
    // String class
    pub const LABEL: u32 = 0;
}

/// The GUID of the example (checked by fmi2Instantiate).
pub const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

/// At most this many RK4 substeps per fmi2DoStep (a longer step is refused, nothing changes).
const MAX_SUBSTEPS: usize = 1_000_000;

/// The oscillator: all of its state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Oscillator {
    x: f64,
    v: f64,
    force: f64,
    m: f64,
    k: f64,
    c: f64,
    max_step: f64,
    steps: i32,
    /// 1 = RK4, 2 = explicit Euler.
    integrator: i32,
    label: String,
    panic_on_step: bool,
    time: f64,
}

impl Oscillator {
    fn derivatives(&self, x: f64, v: f64) -> (f64, f64) {
        (v, (self.force - self.c * v - self.k * x) / self.m)
    }

    fn energy(&self) -> f64 {
        0.5 * self.m * self.v * self.v + 0.5 * self.k * self.x * self.x
    }

    fn sub_step(&mut self, h: f64) {
        let (x, v) = (self.x, self.v);
        if self.integrator == 2 {
            let (dx, dv) = self.derivatives(x, v);
            self.x += h * dx;
            self.v += h * dv;
        } else {
            let (k1x, k1v) = self.derivatives(x, v);
            let (k2x, k2v) = self.derivatives(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
            let (k3x, k3v) = self.derivatives(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
            let (k4x, k4v) = self.derivatives(x + h * k3x, v + h * k3v);
            self.x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            self.v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        self.steps = self.steps.saturating_add(1);
    }
}

impl Model for Oscillator {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Oscillator".into(),
            model_identifier: "Oscillator".into(),
            guid: GUID.into(),
            description: "Damped mass-spring oscillator m x'' + c x' + k x = F (cdpr-fmi2 example)"
                .into(),
            version: "1.0".into(),
            co_simulation: true,
            model_exchange: true,
            can_handle_variable_step: true,
            default_experiment: Some((0.0, 10.0, 0.01)),
            units: vec![
                UnitDef::new("m", 0, 1, 0, 0),
                UnitDef::new("m/s", 0, 1, -1, 0),
                UnitDef::new("m/s2", 0, 1, -2, 0),
                UnitDef::new("N", 1, 1, -2, 0),
                UnitDef::new("kg", 1, 0, 0, 0),
                UnitDef::new("N/m", 1, 0, -2, 0),
                UnitDef::new("N.s/m", 1, 0, -1, 0),
                UnitDef::new("J", 1, 2, -2, 0),
                UnitDef::new("s", 0, 0, 1, 0),
            ],
            enumerations: vec![Enumeration::new(
                "Integrator",
                &[("RK4", 1, "classical Runge-Kutta 4"), ("Euler", 2, "explicit Euler")],
            )],
            log_categories: vec![("logOscillator".into(), "Messages of the oscillator model".into())],
            variables: vec![
                Variable::real("time", vr::TIME, Causality::Independent, Variability::Continuous, Some("s"))
                    .describe("simulation time"),
                Variable::real("x", vr::X, Causality::Output, Variability::Continuous, Some("m"))
                    .with_initial(cdpr_fmi2::Initial::Exact)
                    .with_start(Start::Real(1.0))
                    .describe("position (continuous state)"),
                Variable::derivative("der(x)", vr::DER_X, vr::X, Some("m/s")).depends_on(vec![vr::V]),
                Variable::state("v", vr::V, 0.0, Some("m/s")).describe("velocity (continuous state)"),
                Variable::derivative("der(v)", vr::DER_V, vr::V, Some("m/s2"))
                    .depends_on(vec![vr::X, vr::V, vr::F, vr::M, vr::K, vr::C]),
                Variable::input("F", vr::F, 0.0, Some("N")).describe("external force"),
                Variable::parameter("m", vr::M, 1.0, Some("kg")).describe("mass (> 0)"),
                Variable::parameter("k", vr::K, 4.0, Some("N/m")).describe("spring stiffness (>= 0)"),
                Variable::parameter("c", vr::C, 0.4, Some("N.s/m"))
                    .tunable()
                    .describe("damping coefficient (>= 0, tunable)"),
                Variable::output("energy", vr::ENERGY, Some("J"))
                    .depends_on(vec![vr::X, vr::V, vr::M, vr::K])
                    .describe("kinetic + potential energy"),
                Variable::parameter("max_step", vr::MAX_STEP, 1e-3, Some("s"))
                    .describe("CS: largest internal integration step (> 0)"),
                Variable::integer("steps", vr::STEPS, Causality::Output, Variability::Discrete)
                    .depends_on(vec![])
                    .describe("number of internal CS steps / completed ME integrator steps"),
                Variable::enumeration("integrator", vr::INTEGRATOR, "Integrator", Causality::Parameter, Variability::Fixed)
                    .with_start(Start::Integer(1))
                    .describe("CS integration method"),
                Variable::boolean("panic_on_step", vr::PANIC_ON_STEP, Causality::Parameter, Variability::Tunable)
                    .with_start(Start::Boolean(false))
                    .describe("TEST ONLY: when true, the next fmi2DoStep / fmi2GetDerivatives panics on purpose"),
                Variable::string("label", vr::LABEL, Causality::Parameter, Variability::Fixed)
                    .with_start(Start::String("oscillator".into()))
                    .describe("a free text, echoed in the log at initialization"),
            ],
            states: vec![vr::X, vr::V],
            event_indicators: 0,
        }
    }

    fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(Oscillator {
            x: 1.0,
            v: 0.0,
            force: 0.0,
            m: 1.0,
            k: 4.0,
            c: 0.4,
            max_step: 1e-3,
            steps: 0,
            integrator: 1,
            label: "oscillator".into(),
            panic_on_step: false,
            time: 0.0,
        })
    }

    fn get_real(&mut self, vr: ValueRef) -> ModelResult<f64> {
        let (dx, dv) = self.derivatives(self.x, self.v);
        Ok(match vr {
            vr::X => self.x,
            vr::DER_X => dx,
            vr::V => self.v,
            vr::DER_V => dv,
            vr::F => self.force,
            vr::M => self.m,
            vr::K => self.k,
            vr::C => self.c,
            vr::ENERGY => self.energy(),
            vr::MAX_STEP => self.max_step,
            _ => return Err(ModelError::error(format!("no Real variable {vr}"))),
        })
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        match vr {
            vr::X => self.x = value,
            vr::V => self.v = value,
            vr::F => self.force = value,
            vr::M => self.m = value,
            vr::K => self.k = value,
            vr::C if value < 0.0 => {
                return Err(ModelError::discard(format!(
                    "damping c must be >= 0, got {value}"
                )))
            }
            vr::C => self.c = value,
            vr::MAX_STEP => self.max_step = value,
            _ => {
                return Err(ModelError::error(format!(
                    "Real variable {vr} cannot be set"
                )))
            }
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: ValueRef) -> ModelResult<i32> {
        match vr {
            vr::STEPS => Ok(self.steps),
            vr::INTEGRATOR => Ok(self.integrator),
            _ => Err(ModelError::error(format!("no Integer variable {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        match vr {
            vr::INTEGRATOR => {
                self.integrator = value;
                Ok(())
            }
            _ => Err(ModelError::error(format!(
                "Integer variable {vr} cannot be set"
            ))),
        }
    }

    fn get_boolean(&mut self, vr: ValueRef) -> ModelResult<bool> {
        match vr {
            vr::PANIC_ON_STEP => Ok(self.panic_on_step),
            _ => Err(ModelError::error(format!("no Boolean variable {vr}"))),
        }
    }

    fn set_boolean(&mut self, vr: ValueRef, value: bool) -> ModelResult<()> {
        match vr {
            vr::PANIC_ON_STEP => {
                self.panic_on_step = value;
                Ok(())
            }
            _ => Err(ModelError::error(format!("no Boolean variable {vr}"))),
        }
    }

    fn get_string(&mut self, vr: ValueRef) -> ModelResult<String> {
        match vr {
            vr::LABEL => Ok(self.label.clone()),
            _ => Err(ModelError::error(format!("no String variable {vr}"))),
        }
    }

    fn set_string(&mut self, vr: ValueRef, value: &str) -> ModelResult<()> {
        match vr {
            vr::LABEL => {
                self.label = value.to_owned();
                Ok(())
            }
            _ => Err(ModelError::error(format!("no String variable {vr}"))),
        }
    }

    fn enter_initialization(&mut self, start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        self.time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()> {
        if self.m <= 0.0 {
            return Err(ModelError::error(format!(
                "mass m must be > 0, got {}",
                self.m
            )));
        }
        if self.k < 0.0 || self.c < 0.0 {
            return Err(ModelError::error(format!(
                "k and c must be >= 0, got k = {}, c = {}",
                self.k, self.c
            )));
        }
        if self.max_step <= 0.0 {
            return Err(ModelError::error(format!(
                "max_step must be > 0, got {}",
                self.max_step
            )));
        }
        log.log(
            false,
            "logOscillator",
            &format!(
                "initialized '{}' (m = {}, k = {}, c = {})",
                self.label, self.m, self.k, self.c
            ),
        );
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        if self.panic_on_step {
            panic!("deliberate test panic in do_step at t = {t} (panic_on_step = true)");
        }
        // bounded work per call, like the cdpr FMUs: a tiny max_step (down to 5e-324) or a
        // huge h would otherwise run for hours
        let n = (h / self.max_step).ceil().max(1.0);
        if n.is_nan() || n > MAX_SUBSTEPS as f64 {
            return Err(ModelError::rejected(format!(
                "a step of {h} s with max_step {} s would take {n:e} substeps; at most {MAX_SUBSTEPS} are allowed per step",
                self.max_step
            )));
        }
        let n = n as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            self.sub_step(dt);
        }
        self.time = t + h;
        Ok(())
    }

    fn set_time(&mut self, t: f64) -> ModelResult<()> {
        self.time = t;
        Ok(())
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> ModelResult<()> {
        x.copy_from_slice(&[self.x, self.v]);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult<()> {
        self.x = x[0];
        self.v = x[1];
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> ModelResult<()> {
        if self.panic_on_step {
            panic!("deliberate test panic in get_derivatives (panic_on_step = true)");
        }
        let (a, b) = self.derivatives(self.x, self.v);
        dx.copy_from_slice(&[a, b]);
        Ok(())
    }

    fn completed_integrator_step(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        self.steps = self.steps.saturating_add(1);
        Ok(())
    }
}

cdpr_fmi2::export_fmu!(Oscillator);
