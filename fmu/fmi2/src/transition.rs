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

impl<M: Model> Instance<M> {
    /// The fmi2 function `f` (one without arguments): its trace line, then what it does;
    /// a function that has no transition here does nothing.
    pub(crate) fn transition(&mut self, f: Function) -> Step<fmi2Status> {
        self.trace(|| format!("{}()", f.name()));
        match f {
            Function::EnterInitializationMode => {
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
            Function::ExitInitializationMode => {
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
            Function::Terminate => self.enter(State::Terminated, "terminated"),
            Function::EnterEventMode => self.enter(State::EventMode, "event mode"),
            Function::EnterContinuousTimeMode => self.layer.state = State::ContinuousTimeMode,
            Function::Reset => {
                let r = M::instantiate(&self.ctx);
                self.model = self.model_result(r)?;
                self.layer = LayerState::initial(self.layer.co_simulation);
                self.strings.clear();
                self.event(|| "reset to the start values, state Instantiated".into());
            }
            _ => {}
        }
        Ok(fmi2Status::Ok)
    }

    /// Enter `state`, logged as the event "`what` at t = <time>".
    fn enter(&mut self, state: State, what: &str) {
        self.layer.state = state;
        self.event(|| format!("{what} at t = {}", self.layer.time));
    }
}
