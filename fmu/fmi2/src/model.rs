//! What a model (an FMU adapter) declares and implements: the variable table (with the
//! methods of its types: XML spellings, value-reference classes, FMI defaults) and the
//! [`Model`] trait. Everything FMI-specific (state machine, argument checks, logging,
//! the C symbols, modelDescription.xml) is built on top of this by the export layer.

use serde::{de::DeserializeOwned, Serialize};

/// A value reference, as in the FMI standard.
pub type ValueRef = u32;

/// FMI 2.0 causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Independent parameter, set by the user before initialization (or tunable later).
    Parameter,
    /// Computed from parameters during initialization.
    CalculatedParameter,
    /// Input, set by the master at any communication point.
    Input,
    /// Output, read by the master.
    Output,
    /// Local variable (e.g. a continuous state that is not an output).
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI 2.0 variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May change at event instants / communication points (parameters that can be tuned).
    Tunable,
    /// Changes only at event instants / communication points.
    Discrete,
    /// May change continuously in time (Real only).
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed by the model during initialization.
    Calculated,
}

/// Start value of a variable (must match the variable's type).
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// Real start value.
    Real(f64),
    /// Integer (or enumeration) start value.
    Integer(i32),
    /// Boolean start value.
    Boolean(bool),
    /// String start value.
    String(String),
}

/// The type of a scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub enum VarType {
    /// fmi2Real, with an optional unit (name of a [`UnitDef`]) and, for a state
    /// derivative, the value reference of the state it is the derivative of.
    Real {
        /// Unit name, declared in [`ModelInfo::units`].
        unit: Option<String>,
        /// `Some(vr_of_state)` when this variable is the derivative of that state.
        derivative_of: Option<ValueRef>,
    },
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
    /// An enumeration declared in [`ModelInfo::enumerations`] (accessed with fmi2Get/SetInteger).
    Enumeration {
        /// Name of the enumeration type.
        type_name: String,
    },
}

/// One scalar variable of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name, e.g. `tension[3]` or `world_anchor[2,1]`.
    pub name: String,
    /// Value reference (unique per type class Real / Integer+Enumeration / Boolean / String).
    pub vr: ValueRef,
    /// Human-readable description, with units spelled out where useful.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (None = the FMI default for this causality/variability).
    pub initial: Option<Initial>,
    /// Type (and for Reals unit and derivative relation).
    pub ty: VarType,
    /// Start value (required for inputs, parameters and initial=exact/approx).
    pub start: Option<Start>,
    /// For outputs, derivatives and calculated initial unknowns: the value references of the
    /// inputs (and states) this variable depends on. `None` = depends on all (the FMI default);
    /// `Some(vec![])` = depends on none of them.
    ///
    /// How modelDescription.xml uses it ([`crate::xml`]): in `Outputs` and `Derivatives` only
    /// the entries that are inputs, continuous states or the independent variable are written;
    /// in `InitialUnknowns` the entries that are inputs or variables with `initial=exact`
    /// (parameters, exact states), so list parameter value references too if the initial value
    /// depends on them. A value reference is looked up among those candidates, Real first.
    pub dependencies: Option<Vec<ValueRef>>,
    /// Declared minimum (`min`, Real and Integer; a start value of the variable's type).
    /// Written to modelDescription.xml; declare it only where the model (or the layer, for
    /// a declaration that asks it to, [`crate::declare::Var::refuse_outside`]) refuses
    /// values below it.
    pub min: Option<Start>,
    /// Declared maximum (`max`, Real and Integer), like [`Variable::min`].
    pub max: Option<Start>,
}

/// A unit definition: name and SI base-unit exponents.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UnitDef {
    /// Unit name as used in variables, e.g. `N.m`.
    pub name: String,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

/// An enumeration type: name and items `(name, value, description)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Enumeration {
    /// Type name.
    pub name: String,
    /// Items: name, integer value, description.
    pub items: Vec<(String, i32, String)>,
}

/// Everything static about a model: what goes into modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// modelName.
    pub model_name: String,
    /// modelIdentifier (also the shared library's file name, without `.so`).
    pub model_identifier: String,
    /// The GUID, checked at instantiation.
    pub guid: String,
    /// description.
    pub description: String,
    /// version of the model.
    pub version: String,
    /// Provides Co-Simulation.
    pub co_simulation: bool,
    /// Provides Model Exchange.
    pub model_exchange: bool,
    /// CS: canHandleVariableCommunicationStepSize.
    pub can_handle_variable_step: bool,
    /// DefaultExperiment (startTime, stopTime, stepSize).
    pub default_experiment: Option<(f64, f64, f64)>,
    /// Unit definitions.
    pub units: Vec<UnitDef>,
    /// Enumeration type definitions.
    pub enumerations: Vec<Enumeration>,
    /// Log categories `(name, description)` beyond the standard ones the layer declares.
    pub log_categories: Vec<(String, String)>,
    /// All variables, in the order they appear in modelDescription.xml.
    pub variables: Vec<Variable>,
    /// Number of continuous states (ME); their value references in state-vector order.
    pub states: Vec<ValueRef>,
    /// Number of event indicators (ME).
    pub event_indicators: usize,
}

/// Which FMI interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// fmi2ModelExchange.
    ModelExchange,
    /// fmi2CoSimulation.
    CoSimulation,
}

/// What a model learns at instantiation.
#[derive(Debug, Clone)]
pub struct InstanceContext {
    /// Instance name given by the master.
    pub instance_name: String,
    /// Interface type the instance runs in.
    pub interface: Interface,
    /// The `resources` folder, decoded from the resource-location URI, when given.
    pub resource_dir: Option<std::path::PathBuf>,
    /// The configuration the instance was declared with ([`Model::configuration`]): `None`
    /// for the model's own declaration ([`Model::declare`]).
    pub configuration: Option<std::sync::Arc<str>>,
}

/// The error a model returns: the variant is the status the layer returns, the text is
/// what it logs (`Display`: `"Error: <text>"`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// fmi2Error for a call whose arguments the model refused before changing anything:
    /// the instance keeps its state (like the layer's own argument checks), so the master
    /// can correct the call.
    #[error("Rejected: {0}")]
    Rejected(String),
    /// fmi2Discard: the step was not done, the instance is still usable.
    #[error("Discard: {0}")]
    Discard(String),
    /// fmi2Error: the call failed, the instance may be reset or freed.
    #[error("Error: {0}")]
    Error(String),
    /// fmi2Fatal: the instance is unusable.
    #[error("Fatal: {0}")]
    Fatal(String),
}

impl ModelError {
    /// An fmi2Error with this message.
    pub fn error(message: impl Into<String>) -> Self {
        Self::Error(message.into())
    }
    /// An fmi2Error that leaves the instance in its state: the call was refused before
    /// anything changed.
    pub fn rejected(message: impl Into<String>) -> Self {
        Self::Rejected(message.into())
    }
    /// An fmi2Discard with this message.
    pub fn discard(message: impl Into<String>) -> Self {
        Self::Discard(message.into())
    }
    /// An fmi2Fatal with this message (the instance becomes unusable).
    pub fn fatal(message: impl Into<String>) -> Self {
        Self::Fatal(message.into())
    }
    /// Why, for the log.
    pub fn message(&self) -> &str {
        match self {
            Self::Rejected(m) | Self::Discard(m) | Self::Error(m) | Self::Fatal(m) => m,
        }
    }
    /// [`ModelError::message`], owned.
    pub fn into_message(self) -> String {
        match self {
            Self::Rejected(m) | Self::Discard(m) | Self::Error(m) | Self::Fatal(m) => m,
        }
    }
}

impl From<ModelError> for String {
    /// The message (without the status).
    fn from(e: ModelError) -> String {
        e.into_message()
    }
}

/// Result type of model calls.
pub type ModelResult<T> = Result<T, ModelError>;

/// A sink for log messages the model wants to emit (warnings, info); the layer forwards
/// them to the importer's logger under the given category when logging is on.
pub trait Log {
    /// Log `message` under `category` (one of the declared categories) with status OK/Warning.
    fn log(&mut self, warning: bool, category: &str, message: &str);
}

/// The behaviour of a model. The export layer has already checked the state machine,
/// the pointers, the value references (they exist, have the right type, and may be set in
/// the current state according to causality/variability), that Real values are finite and
/// that values lie in a range the declaration asks it to enforce, before any accessor or
/// method is called; the model checks the meaning of the values.
///
/// The variables and how each maps to the model are declared once in [`Model::declare`]
/// ([`crate::declare`]); the layer resolves each value reference once and calls the
/// declared field or getter/setter.
///
/// The whole instance state is `Self`: fmi2GetFMUstate clones it, fmi2SerializeFMUstate
/// serializes it (postcard), so state save/restore is exact by construction.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The declaration: the static description and every variable with its accessor
    /// (built once per model type; the layer caches it).
    fn declare() -> crate::declare::Vars<Self>;

    /// The static description (what goes into modelDescription.xml).
    fn info() -> ModelInfo {
        Self::declare().into_info()
    }

    /// The configuration an FMU of this model carries in its `resources` folder, read at
    /// fmi2Instantiate (and by the packer, from the folder it packs): `Ok(None)` when the
    /// folder holds none (the FMU is the model's own, [`Model::declare`]), else a text that
    /// determines the declaration ([`Model::declare_configured`]) and that the instance finds
    /// in [`InstanceContext::configuration`]. Instances with equal texts share one
    /// declaration; its GUID is the one fmi2Instantiate checks. An error refuses the
    /// instantiation with its message. The default: no configuration.
    fn configuration(_resource_dir: &std::path::Path) -> ModelResult<Option<String>> {
        Ok(None)
    }

    /// The declaration for a configuration text returned by [`Model::configuration`] (a
    /// model whose variables depend on a file, such as the number of cables of a robot).
    fn declare_configured(_configuration: &str) -> ModelResult<crate::declare::Vars<Self>> {
        Err(ModelError::error("this model takes no configuration"))
    }

    /// A new instance with every variable at its start value.
    fn instantiate(ctx: &InstanceContext) -> ModelResult<Self>;

    /// Called after a value was set through a declared accessor, with the variable's
    /// causality: the place to drop what was derived from it (a cached output, a built
    /// object). The default does nothing.
    ///
    /// It may only drop or flag derived data, not compute new numbers: after a set whose
    /// variables are all declared with field accessors the layer does not walk the state for
    /// non-finite numbers (the values it stored were checked), see docs/fmu.md.
    fn changed(&mut self, _causality: Causality) {}

    /// fmi2EnterInitializationMode: `start_time` from fmi2SetupExperiment (0 if not called).
    fn enter_initialization(&mut self, _start_time: f64, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }
    /// fmi2ExitInitializationMode: validate the parameters and build the working objects.
    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()>;

    /// Check a state restored by fmi2SetFMUstate or fmi2DeSerializeFMUstate (`self` is the
    /// restored model, `time` the restored current time) with the rules the model applies
    /// to parameters and inputs at initialization. An error refuses the state: the call
    /// returns fmi2Error and the instance (or the FMU state being written) is unchanged.
    /// The default accepts every state.
    fn validate_restored(&self, _time: f64) -> ModelResult<()> {
        Ok(())
    }

    /// Check that a restored state (`self`) fits this instance's declaration, which
    /// `current` (the instance's model before the restore) has, field by field: the sizes
    /// of its arrays, what the configuration fixed and no variable can change (a robot's
    /// name), and every object built from the parameters (the inner plant or controller)
    /// equal to what the restored parameters build. A model declared per configuration
    /// ([`Model::configuration`]) must check them: a serialized state carries the GUID of
    /// the declaration that saved it, but its bytes may be anyone's (a state relabelled by
    /// hand, or spliced from two states). An error refuses the state, as
    /// [`Model::validate_restored`]; the default accepts every state (a model with one
    /// declaration).
    fn fits(&self, _current: &Self) -> ModelResult<()> {
        Ok(())
    }

    /// The step guard (docs/fmu.md, "What the guard checks"): copy into `backup` what the
    /// fmi2DoStep from `t` by `h` (s) about to run can change in `self`, and return `true`.
    /// `backup` is a value the instance cloned from its model once and keeps for this: only
    /// what this method writes is read back ([`Model::restore_step`]), its other fields may
    /// be stale; a copy into it should reuse its buffers, so that a step allocates nothing.
    /// A model that knows that this step changes less (e.g. a sample already computed from
    /// the inputs set) copies less. Return `false` (the default) when the model does not
    /// know what a step changes (e.g. its working objects are not built yet): the layer
    /// then keeps a copy of the whole model and walks all of it.
    fn save_step(&self, _backup: &mut Self, _t: f64, _h: f64) -> bool {
        false
    }

    /// Put back what [`Model::save_step`] copied into `backup` (the step failed or left a
    /// non-finite number): the model is then as before the step. Called only after
    /// `save_step` returned `true`.
    fn restore_step(&mut self, _backup: &Self) {}

    /// The first non-finite number among what fmi2DoStep changed (after a step that
    /// [`Model::save_step`] guarded): every number `save_step` copies, named by its path.
    /// The default walks the whole model ([`crate::guard::first_non_finite`]).
    fn step_non_finite(&self) -> Option<crate::guard::NonFinite> {
        crate::guard::first_non_finite(self)
    }

    /// CS: advance from `t` by `h` (> 0, already checked).
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut dyn Log) -> ModelResult<()> {
        Err(ModelError::error(
            "this model does not provide Co-Simulation",
        ))
    }

    /// ME: fmi2SetTime.
    fn set_time(&mut self, _t: f64) -> ModelResult<()> {
        Ok(())
    }
    /// ME: write the continuous states (length = `info().states.len()`).
    fn get_continuous_states(&mut self, _x: &mut [f64]) -> ModelResult<()> {
        Err(ModelError::error("this model has no continuous states"))
    }
    /// ME: set the continuous states.
    fn set_continuous_states(&mut self, _x: &[f64]) -> ModelResult<()> {
        Err(ModelError::error("this model has no continuous states"))
    }
    /// ME: the state derivatives at the current time, states and inputs.
    fn get_derivatives(&mut self, _dx: &mut [f64]) -> ModelResult<()> {
        Err(ModelError::error("this model has no continuous states"))
    }
    /// ME: nominal values of the states (default 1).
    fn get_nominals(&mut self, x: &mut [f64]) -> ModelResult<()> {
        x.iter_mut().for_each(|v| *v = 1.0);
        Ok(())
    }
    /// ME: fmi2CompletedIntegratorStep.
    fn completed_integrator_step(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }
    /// ME: the event indicators (length = `info().event_indicators`, already checked).
    /// The default suits a model without event indicators.
    fn get_event_indicators(&mut self, z: &mut [f64]) -> ModelResult<()> {
        if z.is_empty() {
            Ok(())
        } else {
            Err(ModelError::error(
                "this model does not compute event indicators",
            ))
        }
    }
}

// ------------------------------------------------------------------ methods of the table's types

/// The four value-reference spaces of FMI 2.0: a value reference is unique within one class.
/// Enumerations share the Integer class (they are accessed with fmi2Get/SetInteger).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TypeClass {
    /// fmi2Real.
    Real,
    /// fmi2Integer and enumerations.
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

impl TypeClass {
    /// "Real", "Integer", "Boolean" or "String".
    pub fn name(self) -> &'static str {
        match self {
            TypeClass::Real => "Real",
            TypeClass::Integer => "Integer",
            TypeClass::Boolean => "Boolean",
            TypeClass::String => "String",
        }
    }
}

impl Causality {
    /// The modelDescription.xml spelling (`parameter`, `calculatedParameter`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// The modelDescription.xml spelling (`constant`, `fixed`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The modelDescription.xml spelling (`exact`, `approx`, `calculated`).
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

impl VarType {
    /// The value-reference class of this type.
    pub fn class(&self) -> TypeClass {
        match self {
            VarType::Real { .. } => TypeClass::Real,
            VarType::Integer | VarType::Enumeration { .. } => TypeClass::Integer,
            VarType::Boolean => TypeClass::Boolean,
            VarType::String => TypeClass::String,
        }
    }
    /// The XML element name (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`).
    pub fn element_name(&self) -> &'static str {
        match self {
            VarType::Real { .. } => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration { .. } => "Enumeration",
        }
    }
}

impl Start {
    /// The value as written in modelDescription.xml (reals in shortest round-trip form).
    pub fn to_xml_string(&self) -> String {
        match self {
            Start::Real(v) => format_real(*v),
            Start::Integer(v) => v.to_string(),
            Start::Boolean(v) => v.to_string(),
            Start::String(v) => v.clone(),
        }
    }
}

/// A real number in the shortest form that parses back to the same `f64`
/// (Rust's `{:?}`), e.g. `1.0`, `0.1`, `1e-7`, `-2.5e21`.
pub(crate) fn format_real(v: f64) -> String {
    format!("{v:?}")
}

/// The FMI 2.0 default of `initial` for a causality/variability pair (spec table in
/// section 2.2.7), `None` where `initial` is not defined (inputs behave as `exact`, see
/// [`Variable::effective_initial`]; the independent variable has none).
fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Independent, _) => None,
        (C::Input, _) => None,
        (_, V::Constant) => Some(Initial::Exact),
        (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
    }
}

impl Variable {
    /// A Real variable with the given causality and variability, no start value,
    /// no description, default `initial`, unknown dependencies.
    pub fn real(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
        unit: Option<&str>,
    ) -> Self {
        Variable {
            name: name.into(),
            vr,
            description: String::new(),
            causality,
            variability,
            initial: None,
            ty: VarType::Real {
                unit: unit.map(str::to_owned),
                derivative_of: None,
            },
            start: None,
            dependencies: None,
            min: None,
            max: None,
        }
    }

    /// A fixed Real parameter (`causality=parameter`, `variability=fixed`, `initial=exact`).
    /// Use [`Variable::tunable`] to make it tunable.
    #[cfg(test)]
    pub(crate) fn parameter(
        name: impl Into<String>,
        vr: ValueRef,
        start: f64,
        unit: Option<&str>,
    ) -> Self {
        Self::real(name, vr, Causality::Parameter, Variability::Fixed, unit)
            .with_start(Start::Real(start))
    }

    /// A continuous Real input with its start value.
    pub fn input(name: impl Into<String>, vr: ValueRef, start: f64, unit: Option<&str>) -> Self {
        Self::real(name, vr, Causality::Input, Variability::Continuous, unit)
            .with_start(Start::Real(start))
    }

    /// A continuous Real output computed by the model (`initial=calculated`, no start).
    pub fn output(name: impl Into<String>, vr: ValueRef, unit: Option<&str>) -> Self {
        Self::real(name, vr, Causality::Output, Variability::Continuous, unit)
    }

    /// A continuous state that is not an output: local, continuous, `initial=exact`
    /// with its start value (settable before initialization, as FMI allows).
    #[cfg(test)]
    pub(crate) fn state(
        name: impl Into<String>,
        vr: ValueRef,
        start: f64,
        unit: Option<&str>,
    ) -> Self {
        let mut v = Self::real(name, vr, Causality::Local, Variability::Continuous, unit)
            .with_start(Start::Real(start));
        v.initial = Some(Initial::Exact);
        v
    }

    /// The derivative of the state with value reference `of` (local, continuous, calculated).
    pub fn derivative(
        name: impl Into<String>,
        vr: ValueRef,
        of: ValueRef,
        unit: Option<&str>,
    ) -> Self {
        let mut v = Self::real(name, vr, Causality::Local, Variability::Continuous, unit);
        v.ty = VarType::Real {
            unit: unit.map(str::to_owned),
            derivative_of: Some(of),
        };
        v
    }

    /// The independent variable `time` (a continuous Real without a unit), for the
    /// tests' tables.
    #[cfg(test)]
    pub(crate) fn time(vr: ValueRef) -> Self {
        Self::real(
            "time",
            vr,
            Causality::Independent,
            Variability::Continuous,
            None,
        )
    }

    /// An Integer variable.
    pub fn integer(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Self::real(name, vr, causality, variability, None).typed(VarType::Integer)
    }

    /// A String variable.
    #[cfg(test)]
    pub(crate) fn string(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Self::real(name, vr, causality, variability, None).typed(VarType::String)
    }

    /// A variable of the enumeration type `type_name` (declared in [`ModelInfo::enumerations`]).
    #[cfg(test)]
    pub(crate) fn enumeration(
        name: impl Into<String>,
        vr: ValueRef,
        type_name: impl Into<String>,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        let ty = VarType::Enumeration {
            type_name: type_name.into(),
        };
        Self::real(name, vr, causality, variability, None).typed(ty)
    }

    /// The same variable of type `ty`.
    fn typed(mut self, ty: VarType) -> Self {
        self.ty = ty;
        self
    }

    /// Set the description.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// Set the start value.
    pub(crate) fn with_start(mut self, start: Start) -> Self {
        self.start = Some(start);
        self
    }

    /// Declare the `min` and `max` of an Integer variable.
    #[cfg(test)]
    pub(crate) fn with_min_max(self, min: i32, max: i32) -> Self {
        self.with_range(Some(Start::Integer(min)), Some(Start::Integer(max)))
    }

    /// Declare `min` and `max` (either may be `None`; Real or Integer, as the variable).
    #[cfg(test)]
    pub(crate) fn with_range(mut self, min: Option<Start>, max: Option<Start>) -> Self {
        self.min = min;
        self.max = max;
        self
    }

    /// Make the variable tunable (for parameters: settable after initialization).
    #[cfg(test)]
    pub(crate) fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Declare the dependencies (value references, see [`Variable::dependencies`]).
    #[cfg(test)]
    pub(crate) fn depends_on(mut self, vrs: Vec<ValueRef>) -> Self {
        self.dependencies = Some(vrs);
        self
    }

    /// The value-reference class of this variable.
    pub fn class(&self) -> TypeClass {
        self.ty.class()
    }

    /// `initial` as it applies: the explicit one, else the FMI default; inputs count as
    /// `Exact` (their start value is their initial value); `None` only for the
    /// independent variable.
    pub fn effective_initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Independent => None,
            Causality::Input => Some(Initial::Exact),
            _ => self
                .initial
                .or(default_initial(self.causality, self.variability)),
        }
    }

    /// For a derivative variable: the value reference of its state.
    pub fn derivative_of(&self) -> Option<ValueRef> {
        match &self.ty {
            VarType::Real { derivative_of, .. } => *derivative_of,
            _ => None,
        }
    }

    /// The unit name of a Real variable.
    pub fn unit(&self) -> Option<&str> {
        match &self.ty {
            VarType::Real { unit, .. } => unit.as_deref(),
            _ => None,
        }
    }
}

impl UnitDef {
    /// A unit with the given SI base-unit exponents (kg, m, s, rad).
    pub fn new(name: impl Into<String>, kg: i32, m: i32, s: i32, rad: i32) -> Self {
        UnitDef {
            name: name.into(),
            kg,
            m,
            s,
            rad,
        }
    }
}

impl Enumeration {
    /// An enumeration type from `(name, value, description)` items.
    pub fn new(name: impl Into<String>, items: &[(&str, i32, &str)]) -> Self {
        Enumeration {
            name: name.into(),
            items: items
                .iter()
                .map(|(n, v, d)| ((*n).to_owned(), *v, (*d).to_owned()))
                .collect(),
        }
    }
}

impl ModelInfo {
    /// A Co-Simulation model `name` (also its identifier) with this description, version
    /// 1.0, variable communication steps, no GUID yet, and nothing declared.
    pub fn named(name: &str, description: &str) -> Self {
        ModelInfo {
            model_name: name.into(),
            model_identifier: name.into(),
            guid: String::new(),
            description: description.into(),
            version: "1.0".into(),
            co_simulation: true,
            model_exchange: false,
            can_handle_variable_step: true,
            default_experiment: None,
            units: vec![],
            enumerations: vec![],
            log_categories: vec![],
            variables: vec![],
            states: vec![],
            event_indicators: 0,
        }
    }

    /// The variable with this value reference in this class.
    pub fn variable(&self, class: TypeClass, vr: ValueRef) -> Option<&Variable> {
        self.variables
            .iter()
            .find(|v| v.class() == class && v.vr == vr)
    }

    /// The variable with this name.
    #[cfg(test)]
    pub(crate) fn variable_by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

#[cfg(test)]
mod builder_tests {
    use super::*;

    #[test]
    fn the_variable_builders_give_the_fmi_defaults() {
        let m = Variable::parameter("mass", 1, 12.0, Some("kg")).describe("platform mass");
        let f = Variable::input("force", 2, 0.0, Some("N"));
        let x = Variable::output("x", 3, Some("m")).depends_on(vec![]);
        let s = Variable::state("pos", 4, 1.0, Some("m"));
        let d = Variable::derivative("der(pos)", 5, 4, Some("m/s"));
        assert_eq!(m.causality, Causality::Parameter);
        assert_eq!(m.variability, Variability::Fixed);
        assert_eq!(s.effective_initial(), Some(Initial::Exact));
        assert_eq!(d.effective_initial(), Some(Initial::Calculated));
        let _ = (f, x);
    }
}
