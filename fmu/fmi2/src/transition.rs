//! What the fmi2 functions without arguments do to an instance (after the state check of
//! `Instance::call`): fmi2EnterInitializationMode, fmi2ExitInitializationMode,
//! fmi2Terminate, fmi2Reset, fmi2EnterEventMode and fmi2EnterContinuousTimeMode. Their C
//! functions ([`crate::capi`]) are one table row each.

use crate::fmustate::LayerState;
use crate::instance::{Instance, Step};
use crate::logging::ModelLog;
use crate::model::{Interface, Model};
use crate::state::{Function, State};
use crate::types::fmi2Status;

/// Declares [`Transition`], one variant per fmi2 function without arguments, each named
/// as its [`Function`].
macro_rules! transitions {
    ($($(#[$doc:meta])* $f:ident,)*) => {
        /// The fmi2 functions without arguments: what each does is a transition of the
        /// instance ([`Instance::transition`]).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub(crate) enum Transition {
            $($(#[$doc])* $f,)*
        }

        impl Transition {
            /// The fmi2 function (for the state check and the log).
            pub(crate) fn function(self) -> Function {
                match self {
                    $(Self::$f => Function::$f,)*
                }
            }
        }
    };
}

transitions! {
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2EnterEventMode.
    EnterEventMode,
    /// fmi2EnterContinuousTimeMode.
    EnterContinuousTimeMode,
}

impl<M: Model> Instance<M> {
    /// The fmi2 function without arguments `t`: its trace line, then what it does.
    pub(crate) fn transition(&mut self, t: Transition) -> Step<fmi2Status> {
        self.trace(|| format!("{}()", t.function().name()));
        match t {
            Transition::EnterInitializationMode => {
                let start = self.layer.start_time;
                let r = self.model.enter_initialization(
                    start,
                    &mut ModelLog {
                        logger: &self.logger,
                    },
                );
                self.model_result(r)?;
                self.layer.state = State::InitializationMode;
                self.layer.time = start;
                self.event(|| format!("entered initialization mode at t = {start}"));
            }
            Transition::ExitInitializationMode => {
                let r = self.model.exit_initialization(&mut ModelLog {
                    logger: &self.logger,
                });
                self.model_result(r)?;
                self.layer.state = match self.ctx.interface {
                    Interface::ModelExchange => State::EventMode,
                    Interface::CoSimulation => State::StepComplete,
                };
                self.layer.last_successful_time = self.layer.time;
                self.event(|| format!("initialization done, now in state {}", self.layer.state));
            }
            Transition::Terminate => self.enter(State::Terminated, "terminated"),
            Transition::EnterEventMode => self.enter(State::EventMode, "event mode"),
            Transition::EnterContinuousTimeMode => self.layer.state = State::ContinuousTimeMode,
            Transition::Reset => {
                let r = M::instantiate(&self.ctx);
                self.model = self.model_result(r)?;
                self.layer = LayerState::initial(self.layer.co_simulation);
                self.strings.clear();
                self.event(|| "reset to the start values, state Instantiated".into());
            }
        }
        Ok(fmi2Status::Ok)
    }

    /// Enter `state`, logged as the event "`what` at t = <time>".
    fn enter(&mut self, state: State, what: &str) {
        self.layer.state = state;
        self.event(|| format!("{what} at t = {}", self.layer.time));
    }
}
