//! The FMI 2.0 call-sequence state machine (spec sections 2.1.7, 3.2.3 and 4.2.4) and the
//! rules for which variables may be set in which state.
//!
//! Every entry point of the C API is a [`Function`]; [`Function::check`] says whether it may
//! be called in a [`State`] by an instance of an [`Interface`]. The masks follow the state
//! tables of the standard (and the Modelica Reference-FMUs, which implement them), with two
//! deliberate choices:
//!
//! * `fmi2FreeInstance` is accepted in every state, including `Fatal` (freeing memory is
//!   always safe here, and a master has no other way to release the instance);
//! * the getters of continuous states, derivatives, event indicators and nominals are also
//!   accepted in `InitializationMode` (the standard lists derivatives as initial unknowns).
//!
//! A call that is not allowed returns fmi2Error, logs `"<function>: not allowed in state
//! <state>"` and does not change the state (the call has no effect).

use serde::{Deserialize, Serialize};

use crate::model::{Causality, Initial, Interface, ValueRef, Variability, Variable};

/// State of an instance in the FMI 2.0 state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// ME: event mode (after initialization, fmi2EnterEventMode).
    EventMode,
    /// ME: continuous-time mode (after fmi2EnterContinuousTimeMode).
    ContinuousTimeMode,
    /// CS: after initialization or a successful fmi2DoStep.
    StepComplete,
    /// CS: fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// CS: a step was canceled (never reached: fmi2DoStep is synchronous here).
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A call failed inside the model with fmi2Error: only getters (for diagnostics),
    /// FMU-state functions, fmi2Reset and fmi2FreeInstance remain.
    Error,
    /// A call failed with fmi2Fatal (or panicked): only fmi2FreeInstance remains.
    Fatal,
}

/// Every state of the state machine, in declaration order.
pub(crate) const ALL_STATES: [State; 10] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::StepComplete,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
];

impl State {
    /// The state's bit in a mask of states.
    #[inline]
    pub(crate) const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// The state's name as used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::EventMode => "EventMode",
            State::ContinuousTimeMode => "ContinuousTimeMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }
}

impl std::fmt::Display for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

const INST: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const EVENT: u16 = State::EventMode.bit();
const CONT: u16 = State::ContinuousTimeMode.bit();
const STEP_OK: u16 = State::StepComplete.bit();
const STEP_FAILED: u16 = State::StepFailed.bit();
const STEP_CANCELED: u16 = State::StepCanceled.bit();
const TERM: u16 = State::Terminated.bit();
const ERROR: u16 = State::Error.bit();
const FATAL: u16 = State::Fatal.bit();

/// Every state but Fatal.
const ALIVE: u16 =
    INST | INIT | EVENT | CONT | STEP_OK | STEP_FAILED | STEP_CANCELED | TERM | ERROR;
/// Where the getters of variable values are allowed.
const GETTABLE: u16 = INIT | EVENT | CONT | STEP_OK | STEP_FAILED | STEP_CANCELED | TERM | ERROR;

macro_rules! functions {
    ($($variant:ident => $mask:expr, $iface:expr;)*) => {
        /// An entry point of the FMI 2.0 C API (its C name: `fmi2` and the variant's name).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Function {
            $(
                #[doc = concat!("`fmi2", stringify!($variant), "`")]
                $variant,
            )*
        }

        impl Function {
            /// The C name, e.g. `fmi2DoStep`.
            pub fn name(self) -> &'static str {
                match self { $(Function::$variant => concat!("fmi2", stringify!($variant)),)* }
            }
            /// The states in which the call is allowed (bit mask of [`State`]s).
            #[inline]
            fn mask(self) -> u16 {
                match self { $(Function::$variant => $mask,)* }
            }
            /// The interface the function belongs to (`None` = common to both).
            #[inline]
            pub fn interface(self) -> Option<Interface> {
                match self { $(Function::$variant => $iface,)* }
            }
        }
    };
}

const ME: Option<Interface> = Some(Interface::ModelExchange);
const CS: Option<Interface> = Some(Interface::CoSimulation);

functions! {
    SetDebugLogging => ALIVE, None;
    FreeInstance => ALIVE | FATAL, None;
    SetupExperiment => INST, None;
    EnterInitializationMode => INST, None;
    ExitInitializationMode => INIT, None;
    Terminate => EVENT | CONT | STEP_OK | STEP_FAILED, None;
    Reset => ALIVE, None;
    GetReal => GETTABLE, None;
    GetInteger => GETTABLE, None;
    GetBoolean => GETTABLE, None;
    GetString => GETTABLE, None;
    SetReal => INST | INIT | EVENT | CONT | STEP_OK, None;
    SetInteger => INST | INIT | EVENT | STEP_OK, None;
    SetBoolean => INST | INIT | EVENT | STEP_OK, None;
    SetString => INST | INIT | EVENT | STEP_OK, None;
    GetFMUstate => ALIVE, None;
    SetFMUstate => ALIVE, None;
    FreeFMUstate => ALIVE, None;
    SerializedFMUstateSize => ALIVE, None;
    SerializeFMUstate => ALIVE, None;
    DeSerializeFMUstate => ALIVE, None;
    GetDirectionalDerivative => GETTABLE, None;
    EnterEventMode => EVENT | CONT, ME;
    NewDiscreteStates => EVENT, ME;
    EnterContinuousTimeMode => EVENT, ME;
    CompletedIntegratorStep => CONT, ME;
    SetTime => EVENT | CONT, ME;
    SetContinuousStates => CONT, ME;
    GetDerivatives => INIT | EVENT | CONT | TERM | ERROR, ME;
    GetEventIndicators => INIT | EVENT | CONT | TERM | ERROR, ME;
    GetContinuousStates => INIT | EVENT | CONT | TERM | ERROR, ME;
    GetNominalsOfContinuousStates => INST | INIT | EVENT | CONT | TERM | ERROR, ME;
    SetRealInputDerivatives => INST | INIT | STEP_OK, CS;
    GetRealOutputDerivatives => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM | ERROR, CS;
    DoStep => STEP_OK, CS;
    CancelStep => 0, CS;
    GetStatus => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM, CS;
    GetRealStatus => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM, CS;
    GetIntegerStatus => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM, CS;
    GetBooleanStatus => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM, CS;
    GetStringStatus => STEP_OK | STEP_FAILED | STEP_CANCELED | TERM, CS;
}

/// A call the state machine refuses (logged as it reads, fmi2Error).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum CallError {
    /// A function of the other interface.
    #[error("{}: not allowed for a {} instance", .f.name(), interface_name(*.interface))]
    Interface {
        /// The function called.
        f: Function,
        /// The instance's interface.
        interface: Interface,
    },
    /// A function not allowed in the instance's state.
    #[error("{}: not allowed in state {}", .f.name(), .state.name())]
    State {
        /// The function called.
        f: Function,
        /// The instance's state.
        state: State,
    },
}

impl Function {
    /// `Ok` when the call is allowed for an instance of `interface` in `state`, else why
    /// (`"fmi2DoStep: not allowed in state Instantiated"`).
    #[inline]
    pub fn check(self, state: State, interface: Interface) -> Result<(), CallError> {
        if let Some(required) = self.interface() {
            if required != interface {
                return Err(CallError::Interface { f: self, interface });
            }
        }
        if self.mask() & state.bit() == 0 {
            return Err(CallError::State { f: self, state });
        }
        Ok(())
    }
}

/// "Model Exchange" or "Co-Simulation".
pub fn interface_name(i: Interface) -> &'static str {
    match i {
        Interface::ModelExchange => "Model Exchange",
        Interface::CoSimulation => "Co-Simulation",
    }
}

/// A variable the set rules do not let be set in a state ([`settable`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "variable '{name}' (vr {vr}, causality {}, variability {}) cannot be set in state {}: {rule}",
    .causality.as_str(),
    .variability.as_str(),
    .state.name()
)]
pub struct SetRuleError {
    /// The variable's name.
    pub name: String,
    /// Its value reference.
    pub vr: ValueRef,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
    /// The instance's state.
    pub state: State,
    /// The rule that refuses it.
    pub rule: &'static str,
}

/// May `var` be set (fmi2SetXXX) in `state`? `Err` carries the reason for the log.
///
/// * constants and the independent variable: never;
/// * Instantiated, InitializationMode: inputs and every variable with `initial` exact or
///   approx (parameters, states with start values);
/// * EventMode, StepComplete: inputs and tunable parameters;
/// * ContinuousTimeMode: continuous inputs only;
/// * other states are already excluded by the state machine.
#[inline]
pub fn settable(var: &Variable, state: State) -> Result<(), SetRuleError> {
    let why = |rule: &'static str| {
        Err(SetRuleError {
            name: var.name.clone(),
            vr: var.vr,
            causality: var.causality,
            variability: var.variability,
            state,
            rule,
        })
    };
    if var.variability == Variability::Constant {
        return why("it is a constant");
    }
    if var.causality == Causality::Independent {
        return why("the independent variable is set with fmi2SetTime / fmi2DoStep");
    }
    let input = var.causality == Causality::Input;
    match state {
        State::Instantiated | State::InitializationMode => {
            if input
                || matches!(
                    var.effective_initial(),
                    Some(Initial::Exact | Initial::Approx)
                )
            {
                Ok(())
            } else {
                why("only inputs and variables with initial exact/approx before initialization ends")
            }
        }
        State::EventMode | State::StepComplete => {
            if input
                || (var.causality == Causality::Parameter
                    && var.variability == Variability::Tunable)
            {
                Ok(())
            } else {
                why("only inputs and tunable parameters after initialization")
            }
        }
        State::ContinuousTimeMode => {
            if input && var.variability == Variability::Continuous {
                Ok(())
            } else {
                why("only continuous inputs in continuous-time mode")
            }
        }
        _ => why("no variable can be set in this state"),
    }
}

/// The states in which `var` may be set ([`settable`]) as a mask of [`State::bit`]s:
/// resolved once per variable, so that a set tests one bit (the message of a refusal
/// still comes from [`settable`]).
pub(crate) fn settable_states(var: &Variable) -> u16 {
    ALL_STATES
        .iter()
        .filter(|s| settable(var, **s).is_ok())
        .fold(0, |mask, s| mask | s.bit())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Start;

    const ALL: [State; 10] = ALL_STATES;

    fn allowed(f: Function, i: Interface) -> Vec<State> {
        ALL.into_iter().filter(|s| f.check(*s, i).is_ok()).collect()
    }

    /// Each function is allowed for its interface in exactly its states: the
    /// initialization sequence (Co-Simulation) and the Model Exchange modes.
    #[test]
    fn the_states_of_the_initialization_and_the_modes() {
        let (cs, me) = (Interface::CoSimulation, Interface::ModelExchange);
        let cases: [(Interface, Function, &[State]); 6] = [
            (cs, Function::SetupExperiment, &[State::Instantiated]),
            (
                cs,
                Function::EnterInitializationMode,
                &[State::Instantiated],
            ),
            (
                cs,
                Function::ExitInitializationMode,
                &[State::InitializationMode],
            ),
            (
                me,
                Function::SetContinuousStates,
                &[State::ContinuousTimeMode],
            ),
            (
                me,
                Function::EnterEventMode,
                &[State::EventMode, State::ContinuousTimeMode],
            ),
            (me, Function::NewDiscreteStates, &[State::EventMode]),
        ];
        for (i, f, states) in cases {
            assert_eq!(allowed(f, i), states, "{f:?} ({i:?})");
        }
    }

    #[test]
    fn do_step_only_in_step_complete() {
        assert_eq!(
            allowed(Function::DoStep, Interface::CoSimulation),
            vec![State::StepComplete]
        );
        assert_eq!(allowed(Function::DoStep, Interface::ModelExchange), vec![]);
        assert_eq!(
            Function::DoStep
                .check(State::Instantiated, Interface::CoSimulation)
                .map_err(|e| e.to_string()),
            Err("fmi2DoStep: not allowed in state Instantiated".to_string())
        );
        assert_eq!(
            Function::DoStep
                .check(State::EventMode, Interface::ModelExchange)
                .map_err(|e| e.to_string()),
            Err("fmi2DoStep: not allowed for a Model Exchange instance".to_string())
        );
    }

    #[test]
    fn initialization_sequence() {
        let cs = Interface::CoSimulation;
        assert!(Function::GetReal.check(State::Instantiated, cs).is_err());
        assert!(Function::GetReal
            .check(State::InitializationMode, cs)
            .is_ok());
        assert!(Function::GetReal.check(State::Error, cs).is_ok());
        assert!(Function::GetReal.check(State::Fatal, cs).is_err());
    }

    #[test]
    fn fatal_allows_only_free_instance() {
        for i in [Interface::CoSimulation, Interface::ModelExchange] {
            let mut ok = Vec::new();
            for f in [
                Function::SetDebugLogging,
                Function::FreeInstance,
                Function::Reset,
                Function::GetReal,
                Function::SetReal,
                Function::GetFMUstate,
                Function::SetFMUstate,
                Function::Terminate,
            ] {
                if f.check(State::Fatal, i).is_ok() {
                    ok.push(f);
                }
            }
            assert_eq!(ok, vec![Function::FreeInstance]);
        }
    }

    #[test]
    fn me_modes() {
        let me = Interface::ModelExchange;
        assert!(Function::SetInteger
            .check(State::ContinuousTimeMode, me)
            .is_err());
        assert!(Function::SetReal
            .check(State::ContinuousTimeMode, me)
            .is_ok());
        assert_eq!(
            allowed(Function::CancelStep, Interface::CoSimulation),
            vec![]
        );
    }

    #[test]
    fn set_rules() {
        let fixed = Variable::parameter("p", 1, 1.0, None);
        let tunable = Variable::parameter("q", 2, 1.0, None).tunable();
        let input = Variable::input("u", 3, 0.0, None);
        let disc_input = Variable::input("d", 4, 0.0, None);
        let disc_input = Variable {
            variability: Variability::Discrete,
            ..disc_input
        };
        let output = Variable::output("y", 5, None);
        let state = Variable::state("x", 6, 0.0, None);
        let calc = Variable::real(
            "c",
            7,
            Causality::CalculatedParameter,
            Variability::Fixed,
            None,
        );
        let time = Variable::time(8);
        let constant = Variable::real("k", 9, Causality::Local, Variability::Constant, None)
            .with_start(Start::Real(1.0));

        for s in [State::Instantiated, State::InitializationMode] {
            for v in [&fixed, &tunable, &input, &disc_input, &state] {
                assert!(settable(v, s).is_ok(), "{} in {s}", v.name);
            }
            for v in [&output, &calc, &time, &constant] {
                assert!(settable(v, s).is_err(), "{} in {s}", v.name);
            }
        }
        for s in [State::EventMode, State::StepComplete] {
            for v in [&tunable, &input, &disc_input] {
                assert!(settable(v, s).is_ok(), "{} in {s}", v.name);
            }
            for v in [&fixed, &output, &state, &calc, &time, &constant] {
                assert!(settable(v, s).is_err(), "{} in {s}", v.name);
            }
        }
        assert!(settable(&input, State::ContinuousTimeMode).is_ok());
        for v in [&tunable, &disc_input, &fixed, &output] {
            assert!(
                settable(v, State::ContinuousTimeMode).is_err(),
                "{}",
                v.name
            );
        }
        let msg = settable(&output, State::StepComplete)
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("'y'") && msg.contains("vr 5") && msg.contains("output"),
            "{msg}"
        );
        // the mask resolved once per variable says what the rules say, in every state
        let all = [
            &fixed,
            &tunable,
            &input,
            &disc_input,
            &output,
            &state,
            &calc,
            &time,
            &constant,
        ];
        for v in all {
            let mask = settable_states(v);
            for s in ALL {
                assert_eq!(
                    mask & s.bit() != 0,
                    settable(v, s).is_ok(),
                    "{} in {s}",
                    v.name
                );
            }
        }
        assert_ne!(settable_states(&input), 0);
        assert_eq!(settable_states(&output), 0);
    }
}
