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
//! It also shows a model declared per configuration ([`Model::configuration`]): an FMU whose
//! `resources/` holds `oscillator.cfg` with the line `k = <stiffness>` declares that stiffness
//! as the start value of `k`, under a GUID of its own (the layer checks it at fmi2Instantiate).
//!
//! Build: `cargo build -p fmi2-export --example oscillator` → `target/debug/examples/liboscillator.so`.

use fmi2_export::declare::Vars;
use fmi2_export::{
    Enumeration, Initial, InstanceContext, Log, Model, ModelError, ModelInfo, ModelResult, UnitDef,
};
use serde::{Deserialize, Serialize};

/// The GUID of the example (checked by fmi2Instantiate).
pub const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

/// The configuration file an FMU of the example may carry in `resources/`.
pub const CONFIG_FILE: &str = "oscillator.cfg";

/// The stiffness a configuration text (`k = <number>`, > 0) gives.
fn configured_k(text: &str) -> ModelResult<f64> {
    let value = text
        .trim()
        .strip_prefix('k')
        .map(str::trim_start)
        .and_then(|r| r.strip_prefix('='))
        .map(str::trim)
        .ok_or_else(|| {
            ModelError::error(format!(
                "{CONFIG_FILE}: want one line `k = <number>`, got {text:?}"
            ))
        })?;
    match value.parse::<f64>() {
        Ok(k) if k.is_finite() && k > 0.0 => Ok(k),
        _ => Err(ModelError::error(format!(
            "{CONFIG_FILE}: k must be a finite number > 0, got {value:?}"
        ))),
    }
}

/// The GUID of the example configured with stiffness `k` ([`GUID`] for the default k = 4).
pub fn configured_guid(k: f64) -> String {
    if k == 4.0 {
        GUID.into()
    } else {
        format!("{{8c4e810f-3df3-4a00-8277-{:012x}}}", k.to_bits() >> 16)
    }
}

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

/// Real value references that dependency lists name before the variable is declared
/// (value references follow the declaration order per class: Real time = 0, x = 1,
/// der(x) = 2, v = 3, der(v) = 4, F = 5, m = 6, k = 7, c = 8, energy = 9, max_step = 10;
/// Integer steps = 0, integrator = 1; Boolean panic_on_step = 0; String label = 0).
mod vr {
    pub const X: u32 = 1;
    pub const V: u32 = 3;
    pub const F: u32 = 5;
    pub const M: u32 = 6;
    pub const K: u32 = 7;
    pub const C: u32 = 8;
}

/// The declaration: every variable once, with its field or getter/setter.
#[rustfmt::skip] // a table: one variable per statement
fn declare(d: &mut Vars<Oscillator>, k: f64) {
    d.enumeration(Enumeration::new(
        "Integrator",
        &[("RK4", 1, "classical Runge-Kutta 4"), ("Euler", 2, "explicit Euler")],
    ));
    d.time("time", "simulation time");
    let x = d.real("x").output().initial(Initial::Exact).unit("m").start(1.0).state()
        .about("position (continuous state)").field(|o| &mut o.x);
    d.real("der(x)").unit("m/s").derivative_of(&x).depends(|_| vec![vr::V])
        .get(|o, _| Ok(o.v));
    let v = d.real("v").initial(Initial::Exact).unit("m/s").start(0.0).state()
        .about("velocity (continuous state)").field(|o| &mut o.v);
    d.real("der(v)").unit("m/s2").derivative_of(&v)
        .depends(|_| vec![vr::X, vr::V, vr::F, vr::M, vr::K, vr::C])
        .get(|o, _| Ok(o.derivatives(o.x, o.v).1));
    d.real("F").input().unit("N").start(0.0).about("external force").field(|o| &mut o.force);
    d.real("m").parameter().unit("kg").start(1.0).min(0.0).about("mass (> 0)").field(|o| &mut o.m);
    d.real("k").parameter().unit("N/m").start(k).min(0.0).about("spring stiffness (>= 0)").field(|o| &mut o.k);
    d.real("c").parameter().tunable().unit("N.s/m").start(0.4).min(0.0)
        .about("damping coefficient (>= 0, tunable)")
        .access(|o, _| Ok(o.c), |o, _, c| {
            if c < 0.0 {
                return Err(ModelError::discard(format!("damping c must be >= 0, got {c}")));
            }
            o.c = c;
            Ok(())
        });
    d.real("energy").output().unit("J").depends(|_| vec![vr::X, vr::V, vr::M, vr::K])
        .about("kinetic + potential energy").get(|o, _| Ok(o.energy()));
    d.real("max_step").parameter().unit("s").start(1e-3).min(0.0)
        .about("CS: largest internal integration step (> 0)").field(|o| &mut o.max_step);
    d.integer("steps").output().discrete().depends(|_| vec![])
        .about("number of internal CS steps / completed ME integrator steps").get(|o, _| Ok(o.steps));
    d.integer("integrator").parameter().enumeration("Integrator").start(1)
        .about("CS integration method").field(|o| &mut o.integrator);
    d.boolean("panic_on_step").parameter().tunable().start(false)
        .about("TEST ONLY: when true, the next fmi2DoStep / fmi2GetDerivatives panics on purpose")
        .field(|o| &mut o.panic_on_step);
    d.string("label").parameter().start("oscillator".into())
        .about("a free text, echoed in the log at initialization").field(|o| &mut o.label);
}

/// The example's declaration with stiffness start value `k`.
fn declare_with(k: f64) -> Vars<Oscillator> {
    let mut info = ModelInfo::named(
        "Oscillator",
        "Damped mass-spring oscillator m x'' + c x' + k x = F (fmi2-export example)",
    );
    info.guid = configured_guid(k);
    info.model_exchange = true;
    info.default_experiment = Some((0.0, 10.0, 0.01));
    info.units = [
        ("m", 0, 1, 0),
        ("m/s", 0, 1, -1),
        ("m/s2", 0, 1, -2),
        ("N", 1, 1, -2),
        ("kg", 1, 0, 0),
        ("N/m", 1, 0, -2),
        ("N.s/m", 1, 0, -1),
        ("J", 1, 2, -2),
        ("s", 0, 0, 1),
    ]
    .into_iter()
    .map(|(n, kg, m, s)| UnitDef::new(n, kg, m, s, 0))
    .collect();
    info.log_categories = vec![(
        "logOscillator".into(),
        "Messages of the oscillator model".into(),
    )];
    let mut d = Vars::new(info);
    declare(&mut d, k);
    d
}

impl Model for Oscillator {
    fn declare() -> Vars<Self> {
        declare_with(4.0)
    }

    fn configuration(resource_dir: &std::path::Path) -> ModelResult<Option<String>> {
        match std::fs::read_to_string(resource_dir.join(CONFIG_FILE)) {
            Ok(text) => Ok(Some(text)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(ModelError::error(format!("{CONFIG_FILE}: {e}"))),
        }
    }

    fn declare_configured(configuration: &str) -> ModelResult<Vars<Self>> {
        Ok(declare_with(configured_k(configuration)?))
    }

    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self> {
        let k = match &ctx.configuration {
            Some(text) => configured_k(text)?,
            None => 4.0,
        };
        Ok(Oscillator {
            x: 1.0,
            v: 0.0,
            force: 0.0,
            m: 1.0,
            k,
            c: 0.4,
            max_step: 1e-3,
            steps: 0,
            integrator: 1,
            label: "oscillator".into(),
            panic_on_step: false,
            time: 0.0,
        })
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

fmi2_export::export_fmu!(Oscillator);
