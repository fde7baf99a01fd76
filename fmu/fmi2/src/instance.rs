//! One FMU instance and what every fmi2 function does around its own logic, in safe Rust.
//!
//! [`Instance`] holds the model, its [`InstanceContext`], the state machine, the time, the
//! logger and the buffers the C API needs. Each fmi2 function is written once, in
//! [`crate::capi`]; it runs its body through [`Instance::call`], which:
//!
//! 1. checks the call against the state machine ([`Function::check`]);
//! 2. keeps a copy to go back to when the call may change the state ([`crate::guard`]);
//! 3. runs the body, which traces the call under `logAll` (when enabled) and checks the
//!    arguments (value references, set rules, finiteness, sizes) **before** changing
//!    anything: a rejected call returns fmi2Error, logs why, and has no effect (the state
//!    is not changed, so the master may correct the call);
//! 4. converts what the model returns ([`Instance::model_result`]): a [`ModelError`] is
//!    logged under `logStatusDiscard` / `logStatusError` / `logStatusFatal` and its status
//!    returned; Error and Fatal move the instance into the Error / Fatal state.
//!
//! The reads and writes of fmi2Get/Set through the declared accessors are here too
//! ([`Instance::read`], [`Instance::write`]), generic over the scalar type.

use std::any::TypeId;
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Arc;

use crate::types::fmi2Status;

use crate::check::check;
use crate::declare::{Access, Accessor, AnyAccess};
use crate::fmustate::LayerState;
use crate::guard;
use crate::logging::{Logger, LOG_ALL, LOG_EVENTS};
use crate::model::TypeClass;
use crate::model::{
    InstanceContext, Interface, Model, ModelError, ModelInfo, ModelResult, ValueRef, Variable,
};
use crate::scalar::FmiScalar;
use crate::state::{settable, Function, State};

/// Relative tolerance of the check `currentCommunicationPoint == time` in fmi2DoStep:
/// `|t - time| <= DO_STEP_TIME_TOLERANCE * max(1, |time|)`.
pub const DO_STEP_TIME_TOLERANCE: f64 = 1e-9;

/// The static description of a model type and the lookup tables derived from it; built once
/// per model type (the export macro keeps it in an [`crate::UnloadCell`], so the
/// declaration with its accessors is freed at unload) and shared by all instances.
pub struct ModelData {
    /// The model's description.
    pub info: ModelInfo,
    /// The problems [`check`] found (instantiation is refused when not empty).
    pub problems: Vec<String>,
    /// Per value-reference class (Real, Integer, Boolean, String), the [`Slot`] of each
    /// value reference (value references are dense per class).
    lookup: [Vec<Option<Slot>>; 4],
    /// Value references too large for the dense tables (a model with sparse numbering).
    sparse: HashMap<(TypeClass, ValueRef), Slot>,
    /// The accessor of each variable (`Vec<Access<M>>`, same order as `info.variables`).
    access: AnyAccess,
}

impl std::fmt::Debug for ModelData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ModelData")
            .field("info", &self.info)
            .field("problems", &self.problems)
            .finish_non_exhaustive()
    }
}

/// What a value reference resolves to, resolved once when the model data is built: a set
/// or get is then a table lookup, a bit test and the accessor's load or store.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Slot {
    /// The index of the variable in `info.variables` (and of its accessor).
    pub(crate) var: u32,
    /// The states in which the variable may be set ([`crate::state::settable_states`]).
    pub(crate) settable: u16,
    /// A set stores the value as it is ([`Access::is_plain_store`]): no guard needed.
    pub(crate) plain: bool,
    /// The variable's causality (what [`Model::changed`] is told after a set).
    pub(crate) causality: crate::model::Causality,
}

impl Slot {
    /// The variable's index in `info.variables`.
    #[inline]
    pub(crate) fn index(self) -> usize {
        self.var as usize
    }
}

fn class_slot(class: TypeClass) -> usize {
    match class {
        TypeClass::Real => 0,
        TypeClass::Integer => 1,
        TypeClass::Boolean => 2,
        TypeClass::String => 3,
    }
}

impl ModelData {
    /// The declaration of `M` ([`Model::declare`]): its description, checked, the lookup
    /// tables and the accessors.
    pub fn of<M: Model>() -> Self {
        let (info, access) = M::declare().into_parts();
        Self::with_access(info, access)
    }

    /// The lookup tables of `info` and its check, with the accessors of a declaration
    /// (from [`crate::declare::Vars::into_parts`]).
    pub(crate) fn with_access<M: Model>(info: ModelInfo, access: Vec<Access<M>>) -> Self {
        let problems = check(&info);
        let mut lookup: [Vec<Option<Slot>>; 4] = Default::default();
        let mut sparse = HashMap::new();
        let dense_limit = 4 * info.variables.len() + 1024;
        for (i, v) in info.variables.iter().enumerate() {
            let Ok(var) = u32::try_from(i) else { break };
            let slot = Slot {
                var,
                settable: crate::state::settable_states(v),
                plain: access.get(i).is_some_and(Access::is_plain_store),
                causality: v.causality,
            };
            let table = &mut lookup[class_slot(v.class())];
            let vr = v.vr as usize;
            if vr <= dense_limit {
                if table.len() <= vr {
                    table.resize(vr + 1, None);
                }
                table[vr].get_or_insert(slot);
            } else {
                sparse.entry((v.class(), v.vr)).or_insert(slot);
            }
        }
        let access: AnyAccess = Box::new(access);
        ModelData {
            info,
            problems,
            lookup,
            sparse,
            access,
        }
    }

    /// The variable with value reference `vr` in `class`.
    pub fn variable(&self, class: TypeClass, vr: ValueRef) -> Option<&Variable> {
        self.index(class, vr).map(|i| &self.info.variables[i])
    }

    /// The index in `info.variables` of value reference `vr` in `class`.
    #[inline]
    pub fn index(&self, class: TypeClass, vr: ValueRef) -> Option<usize> {
        self.slot(class, vr).map(Slot::index)
    }

    /// What value reference `vr` in `class` resolves to.
    #[inline]
    pub(crate) fn slot(&self, class: TypeClass, vr: ValueRef) -> Option<Slot> {
        match self.lookup[class_slot(class)].get(vr as usize) {
            Some(slot) => *slot,
            None => self.sparse_slot(class, vr),
        }
    }

    /// [`Self::slot`] of a value reference beyond the dense table.
    #[cold]
    fn sparse_slot(&self, class: TypeClass, vr: ValueRef) -> Option<Slot> {
        self.sparse.get(&(class, vr)).copied()
    }

    /// The slot of `vr` in `class`, or the error naming it (for the log).
    #[inline]
    fn resolve(&self, class: TypeClass, vr: ValueRef) -> Step<Slot> {
        match self.slot(class, vr) {
            Some(slot) => Ok(slot),
            None => Err(self.unknown(class, vr)),
        }
    }

    /// The first of `vrs` that is no variable of `class`, as the error naming it.
    #[inline]
    fn resolve_all(&self, class: TypeClass, vrs: &[ValueRef]) -> Step<()> {
        match vrs.iter().find(|vr| self.slot(class, **vr).is_none()) {
            None => Ok(()),
            Some(vr) => Err(self.unknown(class, *vr)),
        }
    }

    /// The error for a value reference that is no variable of `class`.
    #[cold]
    fn unknown(&self, class: TypeClass, vr: ValueRef) -> Fail {
        Fail::error(self.unknown_vr(class, vr))
    }

    /// Why `vr` is not a variable of `class` (for the log).
    fn unknown_vr(&self, class: TypeClass, vr: ValueRef) -> String {
        let other = [
            TypeClass::Real,
            TypeClass::Integer,
            TypeClass::Boolean,
            TypeClass::String,
        ]
        .into_iter()
        .filter(|c| *c != class)
        .find_map(|c| self.variable(c, vr));
        match other {
            Some(v) => format!(
                "value reference {vr} is the {} variable '{}', not a{} {}",
                v.class().name(),
                v.name,
                if class == TypeClass::Integer { "n" } else { "" },
                class.name()
            ),
            None => format!(
                "unknown value reference {vr} (no {} variable has it)",
                class.name()
            ),
        }
    }
}

/// A failed call: status and message (without the function-name prefix).
pub(crate) struct Fail {
    pub(crate) status: fmi2Status,
    pub(crate) message: String,
}

impl Fail {
    pub(crate) fn error(message: impl Into<String>) -> Self {
        Fail {
            status: fmi2Status::Error,
            message: message.into(),
        }
    }
    pub(crate) fn discard(message: impl Into<String>) -> Self {
        Fail {
            status: fmi2Status::Discard,
            message: message.into(),
        }
    }
}

pub(crate) type Step<T> = Result<T, Fail>;

/// A restored FMU state (fmi2SetFMUstate, fmi2DeSerializeFMUstate) is accepted only when the
/// layer's times, the shape of the instance's declaration ([`Model::fits`], against the
/// instance's model `current`) and the model's own rules ([`Model::validate_restored`])
/// accept it; a refusal is an fmi2Error that changes nothing.
pub(crate) fn restored_state_ok<M: Model>(layer: &LayerState, model: &M, current: &M) -> Step<()> {
    let refuse = |why: String| {
        Fail::error(format!(
            "the FMU state is refused: {why}; nothing was changed"
        ))
    };
    if let Some(p) = layer.problem() {
        return Err(refuse(p));
    }
    model.fits(current).map_err(|e| {
        refuse(format!(
            "it does not fit this FMU's declaration ({}): a state of another configuration?",
            e.message()
        ))
    })?;
    model
        .validate_restored(layer.time)
        .map_err(|e| refuse(e.into_message()))
}

const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"

/// The leading fields of the values this layer (and fmi3-export) hands to an importer
/// behind a pointer (`Instance`, `Snapshot`, the FMI 3.0 instance): each is `repr(C)` and
/// starts with a `magic: u64` and the `type_id: TypeId` of its model.
#[repr(C)]
struct Header {
    magic: u64,
    type_id: TypeId,
}

/// Whether `ptr` is non-NULL, aligned and points to a value whose header (`Header`: the
/// leading `magic: u64` and `type_id: TypeId` of a `repr(C)` struct) holds `magic` and
/// `type_id`: a defence against an importer passing another FMU's pointer; it cannot
/// detect every invalid pointer.
///
/// # Safety
/// `ptr` is NULL or points to at least `size_of::<u64>() + size_of::<TypeId>()` readable
/// bytes laid out as `Header` (`T` is `repr(C)` and leads with those two fields).
pub unsafe fn has_header<T>(ptr: *const T, magic: u64, type_id: TypeId) -> bool {
    if ptr.is_null() || !ptr.is_aligned() {
        return false;
    }
    let h = ptr.cast::<Header>();
    // SAFETY: the caller's contract: the header is readable; it is read by raw pointer,
    // without creating a reference to the whole value.
    unsafe {
        std::ptr::addr_of!((*h).magic).read() == magic
            && std::ptr::addr_of!((*h).type_id).read() == type_id
    }
}

/// How a call is guarded ([`crate::guard`], docs/fmu.md "What the guard checks").
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Guard {
    /// No copy, no walk: the call changes nothing the guard checks (or only stores values
    /// that were checked).
    Off,
    /// A copy of the whole model to go back to, the walk of the whole model after.
    Whole,
    /// fmi2DoStep from `t` by `h` [s] of a model that declares what a step changes
    /// ([`Model::save_step`]): that part copied into the instance's spare model, and
    /// walked after.
    Step {
        /// The communication point of the call [s].
        t: f64,
        /// The communication step size of the call [s].
        h: f64,
    },
}

/// What a guarded call goes back to.
enum Backup<M> {
    None,
    /// The whole model, boxed: a backup moves through the call as a few words, whatever
    /// the model's size (the step and the unguarded calls copy no model).
    Whole(Box<M>, LayerState),
    /// The step state is in [`Instance::spare`].
    Step(LayerState),
}

/// One FMU instance (what an `fmi2Component` points to).
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    type_id: TypeId,
    pub(crate) data: Arc<ModelData>,
    pub(crate) ctx: InstanceContext,
    pub(crate) model: M,
    pub(crate) layer: LayerState,
    pub(crate) logger: Logger,
    /// The strings returned by the last fmi2GetString (valid until the next call).
    pub(crate) strings: Vec<CString>,
    /// The addresses of the FMU states this instance created and the importer has not
    /// freed yet (freed by fmi2FreeInstance, see [`crate::capi`]).
    states: Vec<usize>,
    /// The step guard's rollback buffer ([`Model::save_step`]): a clone of the model made
    /// at the first guarded step, then reused.
    spare: Option<M>,
}

impl<M: Model> Instance<M> {
    /// Create an instance: `M::instantiate(&ctx)` with the logger. Fails (after logging why)
    /// when the model table has problems, the model does not support the interface, or the
    /// model's instantiate fails.
    pub fn new(data: Arc<ModelData>, ctx: InstanceContext, logger: Logger) -> Result<Self, Logger> {
        let fail = |logger: Logger, msg: String| {
            logger.log_status(fmi2Status::Error, &format!("fmi2Instantiate: {msg}"));
            Err(logger)
        };
        if !data.problems.is_empty() {
            let msg = format!(
                "the model description of '{}' is inconsistent: {}",
                data.info.model_name,
                data.problems.join("; ")
            );
            return fail(logger, msg);
        }
        let supported = match ctx.interface {
            Interface::ModelExchange => data.info.model_exchange,
            Interface::CoSimulation => data.info.co_simulation,
        };
        if !supported {
            let msg = format!(
                "the model '{}' does not provide {}",
                data.info.model_name,
                crate::state::interface_name(ctx.interface)
            );
            return fail(logger, msg);
        }
        match M::instantiate(&ctx) {
            Ok(model) => {
                let co_simulation = ctx.interface == Interface::CoSimulation;
                let inst = Instance {
                    magic: INSTANCE_MAGIC,
                    type_id: TypeId::of::<M>(),
                    data,
                    ctx,
                    model,
                    layer: LayerState::initial(co_simulation),
                    logger,
                    strings: Vec::new(),
                    states: Vec::new(),
                    spare: None,
                };
                inst.logger.log_lazy(fmi2Status::Ok, LOG_EVENTS, || {
                    format!(
                        "fmi2Instantiate: instance '{}' of '{}' created for {}{}",
                        inst.ctx.instance_name,
                        inst.data.info.model_name,
                        crate::state::interface_name(inst.ctx.interface),
                        match &inst.ctx.resource_dir {
                            Some(d) => format!(", resources in {}", d.display()),
                            None => String::new(),
                        }
                    )
                });
                Ok(inst)
            }
            Err(e) => fail(logger, e.into_message()),
        }
    }

    /// Does `ptr` look like a live `Instance<M>` (magic and model type)?
    ///
    /// # Safety
    /// `ptr` must be null or point to at least `size_of::<u64>() + size_of::<TypeId>()`
    /// readable bytes.
    pub unsafe fn is_valid_ptr(ptr: *const Self) -> bool {
        // SAFETY: the caller's contract; `Instance` is repr(C) and leads with the header.
        unsafe { has_header(ptr, INSTANCE_MAGIC, TypeId::of::<M>()) }
    }

    /// Mark as freed (defence against use after fmi2FreeInstance).
    pub(crate) fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// The addresses of the live FMU states this instance created.
    pub(crate) fn live_states(&mut self) -> &mut Vec<usize> {
        &mut self.states
    }

    /// The current time.
    pub fn time(&self) -> f64 {
        self.layer.time
    }
    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }
    /// The declaration of this instance (its configuration's).
    pub fn info(&self) -> &ModelInfo {
        &self.data.info
    }
    /// The interface the instance was created for.
    pub fn interface(&self) -> Interface {
        self.ctx.interface
    }
    /// The logger.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    // ----------------------------------------------------------------- scaffolding

    /// Run `body` as the fmi2 function `f`: state check, then the body; failures logged with
    /// the function name.
    pub(crate) fn call(
        &mut self,
        f: Function,
        body: impl FnOnce(&mut Self) -> Step<fmi2Status>,
    ) -> fmi2Status {
        let guard = if guard::mutates(f) {
            Guard::Whole
        } else {
            Guard::Off
        };
        self.call_guarded(f, guard, body)
    }

    /// [`Self::call`] with the finiteness guard `guard`: a copy of the state to go back to
    /// and the walk of the state after the call (crate::guard).
    pub(crate) fn call_guarded(
        &mut self,
        f: Function,
        guard: Guard,
        body: impl FnOnce(&mut Self) -> Step<fmi2Status>,
    ) -> fmi2Status {
        if let Err(e) = f.check(self.layer.state, self.ctx.interface) {
            self.logger.log_status(fmi2Status::Error, &e.to_string());
            return fmi2Status::Error;
        }
        // the finiteness invariant (crate::guard): a copy to go back to
        let backup = match guard {
            Guard::Off => Backup::None,
            Guard::Step { t, h } if self.save_step(t, h) => Backup::Step(self.layer),
            Guard::Step { .. } | Guard::Whole => {
                Backup::Whole(Box::new(self.model.clone()), self.layer)
            }
        };
        match body(self) {
            Ok(status) => match backup {
                Backup::None => status,
                backup => self.check_state(f, status, backup),
            },
            Err(fail) => {
                // a refused call (the instance stays usable) changes nothing, also when the
                // model refused a value in the middle of an array
                if fail.status == fmi2Status::Error && self.layer.state != State::Error {
                    match backup {
                        Backup::None => {}
                        Backup::Whole(model, _) => self.model = *model,
                        Backup::Step(_) => self.restore_step(),
                    }
                }
                self.logger
                    .log_status(fail.status, &format!("{}: {}", f.name(), fail.message));
                fail.status
            }
        }
    }

    /// Copy what a step from `t` by `h` changes into the spare model
    /// ([`Model::save_step`]); `false` when the model does not declare it.
    fn save_step(&mut self, t: f64, h: f64) -> bool {
        let spare = self.spare.get_or_insert_with(|| self.model.clone());
        self.model.save_step(spare, t, h)
    }

    /// Put back what [`Self::save_step`] saved.
    fn restore_step(&mut self) {
        if let Some(spare) = &self.spare {
            self.model.restore_step(spare);
        }
    }

    /// After a successful call of `f` that may have changed the state: when the state now
    /// holds a non-finite number, go back to `backup` and return fmi2Error naming it. With
    /// a step backup only what the step changed is walked ([`Model::step_non_finite`]).
    fn check_state(&mut self, f: Function, status: fmi2Status, backup: Backup<M>) -> fmi2Status {
        let layer = [
            ("time", self.layer.time),
            ("startTime", self.layer.start_time),
            ("lastSuccessfulTime", self.layer.last_successful_time),
        ];
        let bad = match layer.iter().find(|(_, v)| !v.is_finite()) {
            Some((name, v)) => Some(format!("the FMU {name} = {v}")),
            None => match &backup {
                Backup::Step(_) => self.model.step_non_finite(),
                _ => guard::first_non_finite(&self.model),
            }
            .map(|n| format!("the model's {n}")),
        };
        let Some(bad) = bad else { return status };
        match backup {
            Backup::None => {}
            Backup::Whole(model, layer) => (self.model, self.layer) = (*model, layer),
            Backup::Step(layer) => {
                self.restore_step();
                self.layer = layer;
            }
        }
        self.logger.log_status(
            fmi2Status::Error,
            &format!(
                "{}: refused, {bad} is not finite; the instance is back in its state before the call",
                f.name()
            ),
        );
        fmi2Status::Error
    }

    /// The name of continuous state `k` for a log.
    pub(crate) fn state_name(&self, k: usize) -> String {
        let vr = self
            .data
            .info
            .states
            .get(k)
            .copied()
            .unwrap_or(ValueRef::MAX);
        let name = self
            .data
            .variable(TypeClass::Real, vr)
            .map_or("?", |v| v.name.as_str());
        format!("state {k} '{name}'")
    }

    pub(crate) fn trace(&self, message: impl FnOnce() -> String) {
        self.logger.log_lazy(fmi2Status::Ok, LOG_ALL, message);
    }

    pub(crate) fn event(&self, message: impl FnOnce() -> String) {
        self.logger.log_lazy(fmi2Status::Ok, LOG_EVENTS, message);
    }

    /// Convert a model result; Error / Fatal move the instance to the Error / Fatal state.
    pub(crate) fn model_result<T>(&mut self, r: ModelResult<T>) -> Step<T> {
        r.map_err(|e| {
            let status = match e {
                ModelError::Rejected(_) => fmi2Status::Error,
                ModelError::Discard(_) => fmi2Status::Discard,
                ModelError::Error(_) => {
                    self.layer.state = State::Error;
                    fmi2Status::Error
                }
                ModelError::Fatal(_) => {
                    self.layer.state = State::Fatal;
                    fmi2Status::Fatal
                }
            };
            Fail {
                status,
                message: e.into_message(),
            }
        })
    }

    /// The guard a set of `vrs` needs (a copy to go back to, the walk of
    /// the state after the call). It does not when every value reference is declared with
    /// a field accessor ([`crate::declare::Accessor::is_plain_store`]): the layer checks every
    /// value (finite, within its declared range) before it writes any, a field write cannot
    /// fail, and it puts only that value into the state, so the call is atomic and the state
    /// stays finite by construction; [`Model::changed`] may only drop what was derived. A
    /// value reference that is not found keeps the guard (the call will fail anyway).
    pub(crate) fn set_guard(&self, class: TypeClass, vrs: &[ValueRef]) -> Guard {
        let plain = vrs
            .iter()
            .all(|vr| self.data.slot(class, *vr).is_some_and(|s| s.plain));
        if plain {
            Guard::Off
        } else {
            Guard::Whole
        }
    }

    /// Check that every value reference exists in `class` (error naming the first bad
    /// one), before anything is read or written. Allocates nothing.
    fn lookup(&self, class: TypeClass, vrs: &[ValueRef]) -> Step<()> {
        self.data.resolve_all(class, vrs)
    }

    /// Check existence and the set rules for every value reference.
    pub(crate) fn lookup_settable(&self, class: TypeClass, vrs: &[ValueRef]) -> Step<()> {
        for vr in vrs {
            let slot = self.data.resolve(class, *vr)?;
            if slot.settable & self.layer.state.bit() == 0 {
                return Err(self.not_settable(slot));
            }
        }
        Ok(())
    }

    /// Why the variable of `slot` cannot be set in the current state ([`settable`]).
    #[cold]
    fn not_settable(&self, slot: Slot) -> Fail {
        let state = self.layer.state;
        match self.data.info.variables.get(slot.index()) {
            Some(var) => match settable(var, state) {
                Err(e) => Fail::error(e.to_string()),
                Ok(()) => Fail::error(format!(
                    "variable '{}' cannot be set in state {state}",
                    var.name
                )),
            },
            None => Fail::error(format!("no variable {} to set", slot.var)),
        }
    }

    /// The error for a variable whose accessor is not of the type of the call.
    #[cold]
    fn no_accessor(class: TypeClass, vr: ValueRef) -> Fail {
        Fail::error(format!("no {} accessor for vr {vr}", class.name()))
    }

    /// The error for a String to set that is NULL or not UTF-8 (value reference `vr`).
    pub(crate) fn refused_null(&self, class: TypeClass, vr: ValueRef) -> Fail {
        let var = self
            .data
            .variable(class, vr)
            .map_or(("?", vr), |v| (&v.name, v.vr));
        Fail::error(format!(
            "the value for variable '{}' (vr {}) is NULL or not UTF-8; nothing was set",
            var.0, var.1
        ))
    }

    /// The C strings of the last fmi2GetString (valid until the next call).
    pub(crate) fn strings(&mut self) -> &mut Vec<CString> {
        &mut self.strings
    }

    /// Called by the C layer after a panic was caught in `f`: log, enter Fatal.
    pub fn on_panic(&mut self, f: Function, message: &str) -> fmi2Status {
        self.fatal(&format!("panic in {}: {message}", f.name()))
    }

    /// Enter the Fatal state (only fmi2FreeInstance remains) and log `message` under
    /// logStatusFatal: after a panic caught by this layer ([`Self::on_panic`]) or by the
    /// FMI 3.0 layer.
    pub fn fatal(&mut self, message: &str) -> fmi2Status {
        self.layer.state = State::Fatal;
        self.logger.log_status(fmi2Status::Fatal, message);
        fmi2Status::Fatal
    }

    /// Whether the instance is in the Fatal state (a call failed fatally or panicked).
    pub fn is_fatal(&self) -> bool {
        self.layer.state == State::Fatal
    }

    /// Reject a call of `f` for a reason found by the C layer (NULL pointer, ...):
    /// log under logStatusError and return fmi2Error; nothing changes.
    pub fn reject(&self, f: Function, message: &str) -> fmi2Status {
        self.logger
            .log_status(fmi2Status::Error, &format!("{}: {message}", f.name()));
        fmi2Status::Error
    }

    // ----------------------------------------------------------------- get / set, states

    /// The accessor table of `M` (the model data was built by [`ModelData::of`]).
    fn table(data: &ModelData) -> Step<&[Access<M>]> {
        data.access
            .downcast_ref::<Vec<Access<M>>>()
            .map(Vec::as_slice)
            .ok_or_else(|| {
                Fail::error(format!(
                    "the model data of '{}' has no accessors for this model type",
                    data.info.model_name
                ))
            })
    }

    /// Read `vrs` through the declared accessors of `T` into `values` (the independent
    /// variable gets the layer's time); [`FmiScalar::refuse_out`] refuses a value handed
    /// out (the finiteness of Reals).
    pub(crate) fn read<T: FmiScalar>(&mut self, vrs: &[ValueRef], values: &mut [T]) -> Step<()> {
        let class = T::class();
        self.lookup(class, vrs)?;
        let data = &*self.data;
        let table = Self::table(data)?;
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let Some(slot) = data.slot(class, *vr) else {
                return Err(data.unknown(class, *vr));
            };
            let i = slot.index();
            let Some(r) = T::read(&mut self.model, &table[i], self.layer.time) else {
                return Err(Self::no_accessor(class, *vr));
            };
            *out = match r {
                Ok(v) => v,
                Err(e) => return self.model_result(Err(e)),
            };
            if let Some(why) = T::refuse_out(&data.info.variables[i], out) {
                return Err(Fail::error(why));
            }
        }
        Ok(())
    }

    /// Write `vrs` through the declared accessors of `T`, after the set rules, the
    /// refusals of the type ([`FmiScalar::refuse_in`]) and the ranges the declaration
    /// enforces were checked for all of them (a refused array changes nothing; a value the
    /// model's setter refuses rolls the whole call back, [`Instance::call`]);
    /// [`Model::changed`] follows each value.
    pub(crate) fn write<T: FmiScalar>(&mut self, vrs: &[ValueRef], values: &[T]) -> Step<()> {
        let class = T::class();
        let data = &*self.data;
        let table = Self::table(data)?;
        let bit = self.layer.state.bit();
        let accessor = |slot: Slot, vr: ValueRef| -> Step<&Accessor<M, T>> {
            T::accessor(&table[slot.index()]).ok_or_else(|| Self::no_accessor(class, vr))
        };
        // every value checked before any is written: the set rules, the type's refusals,
        // the declared range (one pass, one slot lookup per value)
        for (vr, v) in vrs.iter().zip(values) {
            let Some(slot) = data.slot(class, *vr) else {
                return Err(data.unknown(class, *vr));
            };
            if slot.settable & bit == 0 {
                return Err(self.not_settable(slot));
            }
            let a = accessor(slot, *vr)?;
            let var = &data.info.variables[slot.index()];
            if let Some(why) = T::refuse_in(&data.info, var, v) {
                return Err(Fail::error(why));
            }
            a.check(var, v).map_err(Fail::error)?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            let Some(slot) = data.slot(class, *vr) else {
                return Err(data.unknown(class, *vr));
            };
            if let Err(e) = accessor(slot, *vr)?.set(&mut self.model, v.clone()) {
                return self.model_result(Err(e));
            }
            self.model.changed(slot.causality);
        }
        Ok(())
    }

    pub(crate) fn check_nx(&self, n: usize) -> Step<()> {
        let nx = self.data.info.states.len();
        if n != nx {
            return Err(Fail::error(format!(
                "nx = {n}, but the model has {nx} continuous states"
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod step_guard_tests {
    //! The step guard ([`Model::save_step`]): a step that leaves a non-finite number in what
    //! it changes is refused and rolled back; the rest of the model is neither copied nor
    //! walked.
    use super::*;
    use crate::capi;
    use crate::declare::Vars;
    use crate::logging::Sink;
    use crate::model::{Log, ModelInfo};
    use crate::types::{fmi2False, fmi2True};
    use serde::{Deserialize, Serialize};
    use std::sync::Mutex;

    /// `x` integrates `rate`; `note` is a parameter a step does not change.
    #[derive(Clone, Serialize, Deserialize)]
    struct Ramp {
        x: f64,
        rate: f64,
        note: f64,
    }

    impl Model for Ramp {
        fn declare() -> Vars<Self> {
            let mut v: Vars<Self> = Vars::new(ModelInfo::named("Ramp", "test"));
            v.info_mut().guid = "{ramp}".into();
            v.real("rate").input().start(1.0).field(|m| &mut m.rate);
            v.real("x").output().get(|m, _| Ok(m.x));
            v
        }
        fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
            Ok(Ramp {
                x: 0.0,
                rate: 1.0,
                note: 0.0,
            })
        }
        fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
            Ok(())
        }
        fn save_step(&self, backup: &mut Self, _t: f64, _h: f64) -> bool {
            backup.x = self.x;
            true
        }
        fn restore_step(&mut self, backup: &Self) {
            self.x = backup.x;
        }
        fn step_non_finite(&self) -> Option<guard::NonFinite> {
            #[derive(Serialize)]
            struct Changed {
                x: f64,
            }
            guard::first_non_finite(&Changed { x: self.x })
        }
        fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn Log) -> ModelResult<()> {
            self.x += self.rate * h;
            Ok(())
        }
    }

    fn instance() -> (Instance<Ramp>, Arc<Mutex<Vec<String>>>) {
        let log = Arc::new(Mutex::new(Vec::new()));
        let sink = log.clone();
        let logger = Logger::new(
            Sink::Rust(Box::new(move |_, _, m| sink.lock().unwrap().push(m.into()))),
            "ramp",
            &[],
            false,
        );
        let ctx = InstanceContext {
            instance_name: "ramp".into(),
            interface: Interface::CoSimulation,
            resource_dir: None,
            configuration: None,
        };
        let mut i = Instance::new(Arc::new(ModelData::of::<Ramp>()), ctx, logger)
            .unwrap_or_else(|_| panic!("instantiate"));
        let c = component(&mut i);
        // SAFETY: `c` is the live instance `i`, used by nothing else during the calls.
        unsafe {
            assert_eq!(
                capi::setup_experiment::<Ramp>(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2Status::Ok
            );
            assert_eq!(capi::enter_initialization_mode::<Ramp>(c), fmi2Status::Ok);
            assert_eq!(capi::exit_initialization_mode::<Ramp>(c), fmi2Status::Ok);
        }
        (i, log)
    }

    /// The instance as the C API's component.
    fn component(i: &mut Instance<Ramp>) -> crate::types::fmi2Component {
        (i as *mut Instance<Ramp>).cast()
    }

    /// fmi2SetReal of one value, through the C API.
    fn set_real(i: &mut Instance<Ramp>, vr: ValueRef, v: f64) -> fmi2Status {
        // SAFETY: the component is the live instance `i`, used by nothing else during the
        // call; `vr` and `v` are one element each.
        unsafe { capi::set::<Ramp, f64>(component(i), &vr, 1, &v) }
    }

    /// fmi2DoStep through the C API.
    fn do_step(i: &mut Instance<Ramp>, t: f64, h: f64) -> fmi2Status {
        // SAFETY: the component is the live instance `i`, used by nothing else.
        unsafe { capi::do_step::<Ramp>(component(i), t, h, fmi2True) }
    }

    #[test]
    fn a_step_into_a_non_finite_step_state_is_rolled_back() {
        let (mut i, log) = instance();
        assert_eq!(do_step(&mut i, 0.0, 0.5), fmi2Status::Ok);
        assert_eq!(i.model().x, 0.5);
        let rate = i
            .data
            .info
            .variables
            .iter()
            .find(|v| v.name == "rate")
            .unwrap()
            .vr;
        assert_eq!(set_real(&mut i, rate, f64::MAX), fmi2Status::Ok);
        // x = 0.5 + 1.8e308 * 2 overflows
        assert_eq!(do_step(&mut i, 0.5, 2.0), fmi2Status::Error);
        let text = log.lock().unwrap().join("\n");
        assert!(
            text.contains("fmi2DoStep: refused, the model's x = inf is not finite; the instance is back in its state before the call"),
            "{text}"
        );
        // as before the step: x and the time; the instance still steps
        assert_eq!(i.model().x, 0.5);
        assert_eq!(i.time(), 0.5);
        assert_eq!(set_real(&mut i, rate, 1.0), fmi2Status::Ok);
        assert_eq!(do_step(&mut i, 0.5, 0.5), fmi2Status::Ok);
        assert_eq!(i.model().x, 1.0);
    }

    #[test]
    fn every_value_reference_resolves_to_its_variable_rules_and_accessor() {
        let data = ModelData::of::<Ramp>();
        let table = Instance::<Ramp>::table(&data).unwrap_or_else(|_| panic!("accessors"));
        for (i, v) in data.info.variables.iter().enumerate() {
            let slot = data.slot(v.class(), v.vr).unwrap();
            assert_eq!(slot.index(), i, "{}", v.name);
            assert_eq!(
                slot.settable,
                crate::state::settable_states(v),
                "{}",
                v.name
            );
            assert_eq!(slot.plain, table[i].is_plain_store(), "{}", v.name);
            assert_eq!(slot.causality, v.causality, "{}", v.name);
        }
        // the field `rate` is a plain store, the getter-only `x` is not
        let plain: Vec<bool> = ["rate", "x"]
            .iter()
            .map(|n| {
                let v = data.info.variables.iter().find(|v| v.name == *n).unwrap();
                data.slot(TypeClass::Real, v.vr).unwrap().plain
            })
            .collect();
        assert_eq!(plain, [true, false]);
        assert_eq!(data.slot(TypeClass::Real, 1_000_000), None);
        assert_eq!(data.slot(TypeClass::String, 0), None);
    }

    #[test]
    fn the_step_guard_walks_only_the_step_state() {
        let (mut i, _) = instance();
        // a non-finite number outside what a step changes (only a model bug could put it
        // there: the layer refuses it at every entry) is not walked by the step guard
        i.model.note = f64::NAN;
        assert_eq!(do_step(&mut i, 0.0, 0.5), fmi2Status::Ok);
        assert!(guard::first_non_finite(i.model()).is_some());
        // the step guard's buffer is the spare model, cloned at the first step
        assert!(i.spare.is_some());
    }
}
