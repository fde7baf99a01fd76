//! # fmi2-export: one generic FMI 2.0 export layer
//!
//! An FMU adapter implements [`Model`]: [`Model::declare`] declares each variable once
//! (name, size, causality, type, unit, start, min/max, description and the field or
//! getter/setter it maps to, [`declare`]), the other methods are the behaviour; it invokes
//! [`export_fmu!`] once in its `cdylib`. The layer provides everything FMI-specific, written
//! once for every model type:
//!
//! * every `fmi2…` symbol of FMI 2.0 Co-Simulation **and** Model Exchange, each function
//!   written once ([`capi`]);
//! * the call-sequence state machine and the set rules (module `state`);
//! * argument checks: pointers, value references, non-finite reals, sizes (`instance`);
//! * logging through the importer's logger with the declared categories (`logging`);
//! * a panic guard around every entry point;
//! * FMU state get/set/serialize (`fmustate`);
//! * `modelDescription.xml` ([`xml::model_description`]) and `documentation/index.html`
//!   ([`docs::html`]) generated from the same [`ModelInfo`], so they cannot disagree with the
//!   binary; [`check::check`] verifies the table.
//!
//! ```ignore
//! // in the adapter crate (crate-type = ["cdylib"]):
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! pub struct MyModel { /* ... */ }
//! impl fmi2_export::Model for MyModel { /* ... */ }
//! fmi2_export::export_fmu!(MyModel);
//! ```
//!
//! A complete example (a damped oscillator with CS and ME) is `examples/oscillator.rs`.
//!
//! ## Several adapters in one binary
//! The exported symbols have fixed C names (`fmi2DoStep`, ...), so two crates that both
//! invoke `export_fmu!` cannot be linked into the same executable (duplicate symbols). A tool
//! that needs the description of several models (like `cdpr-pack`) should read it from the
//! built shared libraries with [`introspect::read_library`] instead of linking the adapters;
//! or an adapter can put the invocation behind a cargo feature:
//! `#[cfg(feature = "export")] fmi2_export::export_fmu!(MyModel);`.
//!
//! ## Panics
//! The panic guard needs unwinding: do not build FMUs with `panic = "abort"`.

pub mod capi;
pub mod check;
pub mod contract;
pub mod declare;
pub mod docs;
mod fmustate;
pub mod guard;
mod instance;
pub mod introspect;
mod logging;
pub mod model;
mod scalar;
mod state;
#[cfg(feature = "testing")]
pub mod testing;
mod transition;
pub mod types;
mod unload;
mod uri;
pub mod xml;

pub use model::*;

/// Re-exports used by the code that [`export_fmu!`] expands to (not a stable API).
#[doc(hidden)]
pub mod __export {
    pub use crate::capi;
    pub use crate::instance::{has_header, Instance};
    pub use crate::state::Function;
    pub use crate::types::{
        fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate,
        fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference,
    };
}

/// Export a [`Model`] as an FMI 2.0 FMU: emits every `fmi2…` function of the C API (Model
/// Exchange and Co-Simulation) as `#[no_mangle] extern "C"` symbols forwarding to
/// [`capi`], plus the introspection symbols used by `cdpr-pack`
/// (`fmi2_export_model_description`, `fmi2_export_documentation`, `fmi2_export_model_identifier`,
/// `fmi2_export_problems`, each returning a static NUL-terminated string, and
/// `fmi2_export_describe`, the same for the configuration in a resources folder,
/// [`capi::introspect_configured`]).
///
/// Invoke it once, at item level, in the adapter's `cdylib` crate:
/// `fmi2_export::export_fmu!(MyModel);`
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        const _: () = {
            use $crate::__export as x;
            use $crate::__export::capi;
            use $crate::__export::Function as F;
            type M = $model;
            static STATICS: capi::Statics = capi::Statics::new();

            /// The library's destructor: frees the layer's and the adapter's
            /// `UnloadCell`s when the library is unloaded (`fmi2_export::unload`).
            #[cfg(all(
                not(target_vendor = "apple"),
                not(target_os = "windows"),
                not(target_family = "wasm")
            ))]
            #[used]
            #[unsafe(link_section = ".fini_array")]
            static CDPR_FMI2_UNLOAD: extern "C" fn() = {
                extern "C" fn fmi2_export_unload() {
                    // SAFETY: run from .fini_array at unload (or exit), after the last call.
                    unsafe { capi::unload() }
                }
                fmi2_export_unload
            };

            /// fmi2GetTypesPlatform.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> x::fmi2String {
                capi::get_types_platform()
            }

            /// fmi2GetVersion.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> x::fmi2String {
                capi::get_version()
            }

            // Each symbol: its C signature = the one implementation in `capi` it forwards to.
            $crate::export_fmu!(@symbols
                /// fmi2SetDebugLogging.
                fmi2SetDebugLogging(c: x::fmi2Component, logging_on: x::fmi2Boolean, n: usize,
                    categories: *const x::fmi2String) -> x::fmi2Status
                    = capi::set_debug_logging::<M>(c, logging_on, n, categories);
                /// fmi2Instantiate (fmuType taken as int and range-checked).
                fmi2Instantiate(instance_name: x::fmi2String, fmu_type: i32, guid: x::fmi2String,
                    resource_location: x::fmi2String, functions: *const x::fmi2CallbackFunctions,
                    visible: x::fmi2Boolean, logging_on: x::fmi2Boolean) -> x::fmi2Component
                    = capi::instantiate::<M>(&STATICS, instance_name, fmu_type, guid,
                        resource_location, functions, visible, logging_on);
                /// fmi2FreeInstance.
                fmi2FreeInstance(c: x::fmi2Component) = capi::free_instance::<M>(c);
                /// fmi2SetupExperiment.
                fmi2SetupExperiment(c: x::fmi2Component, tolerance_defined: x::fmi2Boolean,
                    tolerance: x::fmi2Real, start_time: x::fmi2Real,
                    stop_time_defined: x::fmi2Boolean, stop_time: x::fmi2Real) -> x::fmi2Status
                    = capi::setup_experiment::<M>(c, tolerance_defined, tolerance, start_time,
                        stop_time_defined, stop_time);
                /// fmi2EnterInitializationMode.
                fmi2EnterInitializationMode(c: x::fmi2Component) -> x::fmi2Status
                    = capi::enter_initialization_mode::<M>(c);
                /// fmi2ExitInitializationMode.
                fmi2ExitInitializationMode(c: x::fmi2Component) -> x::fmi2Status
                    = capi::exit_initialization_mode::<M>(c);
                /// fmi2Terminate.
                fmi2Terminate(c: x::fmi2Component) -> x::fmi2Status = capi::terminate::<M>(c);
                /// fmi2Reset.
                fmi2Reset(c: x::fmi2Component) -> x::fmi2Status = capi::reset::<M>(c);

                /// fmi2GetReal.
                fmi2GetReal(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *mut x::fmi2Real) -> x::fmi2Status = capi::get::<M, f64>(c, vr, nvr, value);
                /// fmi2GetInteger.
                fmi2GetInteger(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *mut x::fmi2Integer) -> x::fmi2Status = capi::get::<M, i32>(c, vr, nvr, value);
                /// fmi2GetBoolean.
                fmi2GetBoolean(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *mut x::fmi2Boolean) -> x::fmi2Status = capi::get::<M, bool>(c, vr, nvr, value);
                /// fmi2GetString.
                fmi2GetString(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *mut x::fmi2String) -> x::fmi2Status
                    = capi::get::<M, ::std::string::String>(c, vr, nvr, value);
                /// fmi2SetReal.
                fmi2SetReal(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *const x::fmi2Real) -> x::fmi2Status = capi::set::<M, f64>(c, vr, nvr, value);
                /// fmi2SetInteger.
                fmi2SetInteger(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *const x::fmi2Integer) -> x::fmi2Status = capi::set::<M, i32>(c, vr, nvr, value);
                /// fmi2SetBoolean.
                fmi2SetBoolean(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *const x::fmi2Boolean) -> x::fmi2Status = capi::set::<M, bool>(c, vr, nvr, value);
                /// fmi2SetString.
                fmi2SetString(c: x::fmi2Component, vr: *const x::fmi2ValueReference, nvr: usize,
                    value: *const x::fmi2String) -> x::fmi2Status
                    = capi::set::<M, ::std::string::String>(c, vr, nvr, value);

                /// fmi2GetFMUstate.
                fmi2GetFMUstate(c: x::fmi2Component, state: *mut x::fmi2FMUstate) -> x::fmi2Status
                    = capi::get_fmu_state::<M>(c, state);
                /// fmi2SetFMUstate.
                fmi2SetFMUstate(c: x::fmi2Component, state: x::fmi2FMUstate) -> x::fmi2Status
                    = capi::set_fmu_state::<M>(c, state);
                /// fmi2FreeFMUstate.
                fmi2FreeFMUstate(c: x::fmi2Component, state: *mut x::fmi2FMUstate) -> x::fmi2Status
                    = capi::free_fmu_state::<M>(c, state);
                /// fmi2SerializedFMUstateSize.
                fmi2SerializedFMUstateSize(c: x::fmi2Component, state: x::fmi2FMUstate,
                    size: *mut usize) -> x::fmi2Status
                    = capi::serialized_fmu_state_size::<M>(c, state, size);
                /// fmi2SerializeFMUstate.
                fmi2SerializeFMUstate(c: x::fmi2Component, state: x::fmi2FMUstate,
                    bytes: *mut x::fmi2Byte, size: usize) -> x::fmi2Status
                    = capi::serialize_fmu_state::<M>(c, state, bytes, size);
                /// fmi2DeSerializeFMUstate.
                fmi2DeSerializeFMUstate(c: x::fmi2Component, bytes: *const x::fmi2Byte, size: usize,
                    state: *mut x::fmi2FMUstate) -> x::fmi2Status
                    = capi::deserialize_fmu_state::<M>(c, bytes, size, state);
                /// fmi2GetDirectionalDerivative (not provided: fmi2Error).
                fmi2GetDirectionalDerivative(c: x::fmi2Component,
                    _unknowns: *const x::fmi2ValueReference, _n_unknown: usize,
                    _knowns: *const x::fmi2ValueReference, _n_known: usize,
                    _dv_known: *const x::fmi2Real, _dv_unknown: *mut x::fmi2Real) -> x::fmi2Status
                    = capi::not_provided::<M>(c, F::GetDirectionalDerivative);

                /// fmi2EnterEventMode.
                fmi2EnterEventMode(c: x::fmi2Component) -> x::fmi2Status
                    = capi::enter_event_mode::<M>(c);
                /// fmi2NewDiscreteStates.
                fmi2NewDiscreteStates(c: x::fmi2Component, info: *mut x::fmi2EventInfo) -> x::fmi2Status
                    = capi::new_discrete_states::<M>(c, info);
                /// fmi2EnterContinuousTimeMode.
                fmi2EnterContinuousTimeMode(c: x::fmi2Component) -> x::fmi2Status
                    = capi::enter_continuous_time_mode::<M>(c);
                /// fmi2CompletedIntegratorStep.
                fmi2CompletedIntegratorStep(c: x::fmi2Component, no_set_prior: x::fmi2Boolean,
                    enter_event_mode: *mut x::fmi2Boolean,
                    terminate_simulation: *mut x::fmi2Boolean) -> x::fmi2Status
                    = capi::completed_integrator_step::<M>(c, no_set_prior, enter_event_mode,
                        terminate_simulation);
                /// fmi2SetTime.
                fmi2SetTime(c: x::fmi2Component, time: x::fmi2Real) -> x::fmi2Status
                    = capi::set_time::<M>(c, time);
                /// fmi2SetContinuousStates.
                fmi2SetContinuousStates(c: x::fmi2Component, states: *const x::fmi2Real, nx: usize)
                    -> x::fmi2Status = capi::set_continuous_states::<M>(c, states, nx);
                /// fmi2GetDerivatives.
                fmi2GetDerivatives(c: x::fmi2Component, values: *mut x::fmi2Real, n: usize)
                    -> x::fmi2Status = capi::get_vector::<M>(c, F::GetDerivatives, values, n);
                /// fmi2GetEventIndicators.
                fmi2GetEventIndicators(c: x::fmi2Component, values: *mut x::fmi2Real, n: usize)
                    -> x::fmi2Status = capi::get_vector::<M>(c, F::GetEventIndicators, values, n);
                /// fmi2GetContinuousStates.
                fmi2GetContinuousStates(c: x::fmi2Component, values: *mut x::fmi2Real, n: usize)
                    -> x::fmi2Status = capi::get_vector::<M>(c, F::GetContinuousStates, values, n);
                /// fmi2GetNominalsOfContinuousStates.
                fmi2GetNominalsOfContinuousStates(c: x::fmi2Component, values: *mut x::fmi2Real,
                    n: usize) -> x::fmi2Status
                    = capi::get_vector::<M>(c, F::GetNominalsOfContinuousStates, values, n);

                /// fmi2SetRealInputDerivatives (not provided: fmi2Error).
                fmi2SetRealInputDerivatives(c: x::fmi2Component, _vr: *const x::fmi2ValueReference,
                    _nvr: usize, _order: *const x::fmi2Integer, _value: *const x::fmi2Real)
                    -> x::fmi2Status = capi::not_provided::<M>(c, F::SetRealInputDerivatives);
                /// fmi2GetRealOutputDerivatives (not provided: fmi2Error).
                fmi2GetRealOutputDerivatives(c: x::fmi2Component, _vr: *const x::fmi2ValueReference,
                    _nvr: usize, _order: *const x::fmi2Integer, _value: *mut x::fmi2Real)
                    -> x::fmi2Status = capi::not_provided::<M>(c, F::GetRealOutputDerivatives);
                /// fmi2DoStep.
                fmi2DoStep(c: x::fmi2Component, current_communication_point: x::fmi2Real,
                    communication_step_size: x::fmi2Real, no_set_prior: x::fmi2Boolean)
                    -> x::fmi2Status = capi::do_step::<M>(c, current_communication_point,
                        communication_step_size, no_set_prior);
                /// fmi2CancelStep.
                fmi2CancelStep(c: x::fmi2Component) -> x::fmi2Status = capi::cancel_step::<M>(c);
                /// fmi2GetStatus (status kind taken as int and range-checked).
                fmi2GetStatus(c: x::fmi2Component, kind: i32, value: *mut x::fmi2Status)
                    -> x::fmi2Status = capi::get_status::<M>(c, kind, value);
                /// fmi2GetRealStatus (status kind taken as int and range-checked).
                fmi2GetRealStatus(c: x::fmi2Component, kind: i32, value: *mut x::fmi2Real)
                    -> x::fmi2Status = capi::get_scalar_status::<M, f64>(c, kind, value);
                /// fmi2GetIntegerStatus (status kind taken as int and range-checked).
                fmi2GetIntegerStatus(c: x::fmi2Component, kind: i32, value: *mut x::fmi2Integer)
                    -> x::fmi2Status = capi::get_scalar_status::<M, i32>(c, kind, value);
                /// fmi2GetBooleanStatus (status kind taken as int and range-checked).
                fmi2GetBooleanStatus(c: x::fmi2Component, kind: i32, value: *mut x::fmi2Boolean)
                    -> x::fmi2Status = capi::get_scalar_status::<M, bool>(c, kind, value);
                /// fmi2GetStringStatus (status kind taken as int and range-checked).
                fmi2GetStringStatus(c: x::fmi2Component, kind: i32, value: *mut x::fmi2String)
                    -> x::fmi2Status
                    = capi::get_scalar_status::<M, ::std::string::String>(c, kind, value);
            );

            /// The modelDescription.xml of this FMU (static string).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2_export_model_description() -> *const ::std::ffi::c_char {
                capi::introspect_model_description::<M>(&STATICS)
            }

            /// The documentation/index.html of this FMU (static string).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2_export_documentation() -> *const ::std::ffi::c_char {
                capi::introspect_documentation::<M>(&STATICS)
            }

            /// The modelIdentifier of this FMU (static string).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2_export_model_identifier() -> *const ::std::ffi::c_char {
                capi::introspect_model_identifier::<M>(&STATICS)
            }

            /// The problems of the model table, one per line (static string, empty = none).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2_export_problems() -> *const ::std::ffi::c_char {
                capi::introspect_problems::<M>(&STATICS)
            }

            /// The description of this FMU for the configuration in a resources folder
            /// (`fmi2_export::capi::introspect_configured`).
            ///
            /// # Safety
            /// `resource_dir` is NULL or a NUL-terminated string.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2_export_describe(
                resource_dir: *const ::std::ffi::c_char,
                what: i32,
            ) -> *const ::std::ffi::c_char {
                // SAFETY: forwarded under the same contract.
                unsafe { capi::introspect_configured::<M>(&STATICS, resource_dir, what) }
            }
        };
    };

    // One `#[no_mangle] unsafe extern "C"` symbol per entry: `doc name(args) -> ret = call;`.
    (@symbols $($(#[$doc:meta])* $sym:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?
        = $call:expr;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// The FMI 2.0 pointer contract (see `fmi2_export::capi`).
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $sym($($arg: $ty),*) $(-> $ret)? {
                // SAFETY: arguments forwarded unchanged under the same contract.
                unsafe { $call }
            }
        )*
    };
}
