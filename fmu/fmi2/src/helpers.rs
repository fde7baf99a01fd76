//! Convenience constructors and queries for the variable table of [`crate::model`].
//!
//! Nothing here is required: a [`Variable`] can always be written as a struct literal.
//! The builders only make the common FMI 2.0 combinations short and hard to get wrong:
//!
//! ```
//! use fmi2_export::{Variable, Causality, Variability, Initial};
//! let m = Variable::parameter("mass", 1, 12.0, Some("kg")).describe("platform mass");
//! let f = Variable::input("force", 2, 0.0, Some("N"));
//! let x = Variable::output("x", 3, Some("m")).depends_on(vec![]);
//! let s = Variable::state("pos", 4, 1.0, Some("m"));
//! let d = Variable::derivative("der(pos)", 5, 4, Some("m/s"));
//! assert_eq!(m.causality, Causality::Parameter);
//! assert_eq!(m.variability, Variability::Fixed);
//! assert_eq!(s.effective_initial(), Some(Initial::Exact));
//! assert_eq!(d.effective_initial(), Some(Initial::Calculated));
//! # let _ = (f, x);
//! ```

use crate::model::{
    Causality, Enumeration, Initial, ModelInfo, Start, UnitDef, ValueRef, VarType, Variability,
    Variable,
};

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
pub fn format_real(v: f64) -> String {
    format!("{v:?}")
}

/// The FMI 2.0 default of `initial` for a causality/variability pair (spec table in
/// section 2.2.7), `None` where `initial` is not defined (inputs behave as `exact`, see
/// [`Variable::effective_initial`]; the independent variable has none).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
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
    pub fn parameter(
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
    pub fn state(name: impl Into<String>, vr: ValueRef, start: f64, unit: Option<&str>) -> Self {
        Self::real(name, vr, Causality::Local, Variability::Continuous, unit)
            .with_initial(Initial::Exact)
            .with_start(Start::Real(start))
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

    /// An Integer variable.
    pub fn integer(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        let mut v = Self::real(name, vr, causality, variability, None);
        v.ty = VarType::Integer;
        v
    }

    /// A Boolean variable.
    pub fn boolean(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        let mut v = Self::real(name, vr, causality, variability, None);
        v.ty = VarType::Boolean;
        v
    }

    /// A String variable.
    pub fn string(
        name: impl Into<String>,
        vr: ValueRef,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        let mut v = Self::real(name, vr, causality, variability, None);
        v.ty = VarType::String;
        v
    }

    /// A variable of the enumeration type `type_name` (declared in [`ModelInfo::enumerations`]).
    pub fn enumeration(
        name: impl Into<String>,
        vr: ValueRef,
        type_name: impl Into<String>,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        let mut v = Self::real(name, vr, causality, variability, None);
        v.ty = VarType::Enumeration {
            type_name: type_name.into(),
        };
        v
    }

    /// Set the description.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// Set the start value.
    pub fn with_start(mut self, start: Start) -> Self {
        self.start = Some(start);
        self
    }

    /// Declare the `min` and `max` of an Integer variable.
    pub fn with_min_max(self, min: i32, max: i32) -> Self {
        self.with_range(Some(Start::Integer(min)), Some(Start::Integer(max)))
    }

    /// Declare `min` and `max` (either may be `None`; Real or Integer, as the variable).
    pub fn with_range(mut self, min: Option<Start>, max: Option<Start>) -> Self {
        self.min = min;
        self.max = max;
        self
    }

    /// Set `initial` explicitly.
    pub fn with_initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// Make the variable tunable (for parameters: settable after initialization).
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Declare the dependencies (value references, see [`Variable::dependencies`]).
    pub fn depends_on(mut self, vrs: Vec<ValueRef>) -> Self {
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
    pub fn variable_by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}
