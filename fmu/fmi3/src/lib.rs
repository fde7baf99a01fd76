//! # fmi3-export: FMI 3.0 from the declarations of fmi2-export
//!
//! The variables of a model are declared once, for fmi2-export
//! ([`fmi2_export::Model::declare`]); this crate writes the FMI 3.0 modelDescription.xml of
//! that same declaration ([`model_description`]) and exports the FMI 3.0 C API over
//! fmi2-export's instances ([`capi`], [`export_fmu3!`]): one binary serves both versions,
//! the `fmi2…` and the `fmi3…` symbols side by side.
//!
//! ## How the FMI 2.0 variables map to FMI 3.0
//! * A family of FMI 2.0 scalars `name[i]` (`i` = 1..n) or `name[i,k]` (a full matrix), or
//!   `der(name[i])`, becomes **one array variable** `name` (`der(name)`) when its elements
//!   are all there and agree in everything but their start value, description and
//!   dependencies ([`arrays`]); the start values become the array's start list (row-major),
//!   the descriptions one description, the dependencies their union. A family whose elements
//!   differ (e.g. a pose whose first three elements are in m and the last three in rad)
//!   stays scalar variables with their FMI 2.0 names.
//! * The families [`Options::cable_arrays`] names (sized by the number of cables) take their
//!   first dimension from the structural parameter `cables` (`UInt64`,
//!   `causality="structuralParameter"`, `variability="fixed"`, start = the number of cables):
//!   `<Dimension valueReference="1"/>`; every other dimension is static, `<Dimension
//!   start="6"/>`.
//! * Types: Real → `Float64`, Integer → `Int32`, Boolean, String, Enumeration (with an
//!   `EnumerationType` in `TypeDefinitions`).
//! * Value references are new, one per FMI 3.0 variable, dense from 0 in the order of
//!   `ModelVariables`: 0 is the independent variable `time` (the declared one, or one the
//!   description adds: FMI 3.0 requires it), 1 is `cables` when there is one, then the
//!   variables in the order of their first element in the FMI 2.0 table. The FMI 2.0
//!   description and its value references do not change.
//! * `causality`, `variability` and `initial` are the FMI 2.0 ones; ModelStructure has the
//!   FMI 2.0 content (`Output`, `ContinuousStateDerivative`, `InitialUnknown`) with
//!   dependencies between FMI 3.0 variables (an array depends on what any element depends
//!   on; `providesPerElementDependencies="false"`).
//! * `instantiationToken` is the FMI 2.0 GUID (the same declaration).

pub mod arrays;
pub mod capi;
pub mod docs;
mod xml;

pub use capi::Export3;

pub use xml::model_description;

/// What an FMI 3.0 description needs beyond the shared declaration.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Options {
    /// The families sized by the number of cables (e.g. `tension`, `world_anchor`): their
    /// first dimension refers to the structural parameter `cables`.
    pub cable_arrays: Vec<String>,
    /// The number of cables (the start value of `cables`); each family of
    /// [`Options::cable_arrays`] must have it as its first dimension.
    pub cables: usize,
    /// Co-Simulation with event mode (`hasEventMode="true"`): the model's samples are time
    /// events (the controller).
    pub has_event_mode: bool,
}

/// Why an FMI 3.0 description cannot be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A family of [`Options::cable_arrays`] is not in the declaration as an array.
    #[error("{0} is declared as a cable array but is not an array variable of the declaration (missing, or its elements differ)")]
    NotAnArray(String),
    /// A family of [`Options::cable_arrays`] has another first dimension.
    #[error(
        "{name} has {size} elements in its first dimension, but the robot has {cables} cables"
    )]
    WrongSize {
        /// The family.
        name: String,
        /// Its first dimension.
        size: usize,
        /// [`Options::cables`].
        cables: usize,
    },
    /// An FMI 3.0 variable name is taken twice (e.g. a scalar `x` and a family `x[i]`).
    #[error("the FMI 3.0 name {0} is taken by two variables")]
    Duplicate(String),
}

/// The environment variable that makes [`verify`] write the generated description (the
/// one fmi2-export's contract uses).
pub const UPDATE: &str = fmi2_export::contract::UPDATE;

/// Panics unless the FMI 3.0 description of `info` equals the file at `committed`; with
/// `UPDATE_MODEL_DESCRIPTION` set, the file is written first (review the diff, then commit
/// it). `package` names the crate in the message (how to regenerate).
pub fn verify(info: &fmi2_export::ModelInfo, options: &Options, committed: &str, package: &str) {
    let generated = match model_description(info, options) {
        Ok(xml) => xml,
        Err(e) => panic!("the FMI 3.0 description of {}: {e}", info.model_name),
    };
    fmi2_export::contract::verify_file(committed, &generated, package);
}

/// Re-exports used by the code that [`export_fmu3!`] expands to (not a stable API).
#[doc(hidden)]
pub mod __export {
    pub use crate::capi;
    pub use crate::capi::{Fmi3Status, Instantiation};
    pub use fmi2_export::__export::capi as c2;
    pub use fmi2_export::__export::capi::{Fmi3LoggerFn, Statics};
    pub use fmi2_export::__export::Function;
    pub use fmi2_export::Interface;
}

/// Load the library at `path` (built with [`export_fmu3!`]) and read the FMI 3.0
/// description of its model for the configuration in `resource_dir` (`None`: the model's
/// own declaration). Loading a library runs its initializers; only load libraries you built.
pub fn read_library(
    path: &std::path::Path,
    resource_dir: Option<&std::path::Path>,
) -> Result<String, fmi2_export::introspect::IntrospectError> {
    use fmi2_export::introspect::{c_path, IntrospectError, Loaded};
    type Describe =
        unsafe extern "C" fn(*const std::ffi::c_char, *mut u8, usize, *mut i32) -> usize;
    let lib = Loaded::open(path)?;
    // SAFETY: the symbol, when present, was emitted by export_fmu3! with this signature.
    let describe =
        unsafe { lib.symbol::<Describe>("fmi3_export_describe", "not built with export_fmu3!") }?;
    let dir = resource_dir.map(c_path).transpose()?;
    let dir_ptr = dir.as_ref().map_or(std::ptr::null(), |d| d.as_ptr());
    let mut is_error = 0;
    // SAFETY: a NULL buffer of size 0 asks for the length only; `dir_ptr` is NULL or valid.
    let len = unsafe { describe(dir_ptr, std::ptr::null_mut(), 0, &mut is_error) };
    let mut buf = vec![0u8; len];
    // SAFETY: `buf` holds `len` writable bytes.
    let written = unsafe { describe(dir_ptr, buf.as_mut_ptr(), len, &mut is_error) };
    buf.truncate(written.min(len));
    let text = String::from_utf8_lossy(&buf).into_owned();
    if is_error != 0 {
        Err(IntrospectError::Described {
            path: path.to_path_buf(),
            message: text,
        })
    } else {
        Ok(text)
    }
}

/// Export a model ([`Export3`]) as an FMI 3.0 FMU too: emits every function of
/// fmi3Functions.h as a `#[no_mangle] extern "C"` symbol forwarding to [`capi`], and
/// `fmi3_export_describe` (the FMI 3.0 description for a resources folder, [`read_library`]).
/// Invoke it once, at item level, beside `fmi2_export::export_fmu!(MyModel)`:
/// `fmi3_export::export_fmu3!(MyModel);`
#[macro_export]
macro_rules! export_fmu3 {
    ($model:ty) => {
        const _: () = {
            use $crate::__export::{self as x, c2, capi, Fmi3Status as S, Function as F};
            use ::std::ffi::{c_char, c_void};
            type M = $model;
            type Inst = *mut c_void;
            type Vr = *const u32;
            static STATICS: x::Statics = x::Statics::new();

            /// fmi3GetVersion.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                capi::get_version()
            }

            /// The FMI 3.0 description for the resources folder `dir` (NULL: the model's
            /// own) into `out` (`size` bytes); returns its length, `*is_error` = 1 when it
            /// is the reason there is none.
            ///
            /// # Safety
            /// `dir` NULL or NUL-terminated; `out` NULL or `size` writable bytes.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3_export_describe(dir: *const c_char, out: *mut u8,
                size: usize, is_error: *mut i32) -> usize {
                let dir = (!dir.is_null()).then(|| {
                    // SAFETY: non-NULL and NUL-terminated (contract).
                    ::std::path::PathBuf::from(unsafe { ::std::ffi::CStr::from_ptr(dir) }
                        .to_string_lossy().into_owned())
                });
                let r = ::std::panic::catch_unwind(|| capi::describe::<M>(&STATICS, dir.as_deref()))
                    .unwrap_or_else(|_| Err("panic while describing the model".into()));
                let (text, err) = match r { Ok(t) => (t, 0), Err(e) => (e, 1) };
                if !is_error.is_null() {
                    // SAFETY: non-NULL, writable (contract).
                    unsafe { *is_error = err };
                }
                if !out.is_null() {
                    let n = text.len().min(size);
                    // SAFETY: `out` has `size` >= `n` writable bytes (contract).
                    unsafe { ::std::ptr::copy_nonoverlapping(text.as_ptr(), out, n) };
                }
                text.len()
            }

            $crate::export_fmu3!(@symbols
                /// fmi3SetDebugLogging.
                fmi3SetDebugLogging(c: Inst, on: bool, n: usize, cats: *const *const c_char) -> S
                    = capi::set_debug_logging::<M>(c, on, n, cats);
                /// fmi3InstantiateModelExchange.
                fmi3InstantiateModelExchange(name: *const c_char, token: *const c_char,
                    path: *const c_char, _visible: bool, logging_on: bool, env: *mut c_void,
                    logger: Option<x::Fmi3LoggerFn>) -> Inst
                    = capi::instantiate::<M>(&STATICS, x::Interface::ModelExchange,
                        x::Instantiation { instance_name: name, token, resource_path: path,
                            logging_on, event_mode_used: false, early_return_allowed: false,
                            env, logger });
                /// fmi3InstantiateCoSimulation (no intermediate update: the callback and
                /// the required intermediate variables are not used).
                fmi3InstantiateCoSimulation(name: *const c_char, token: *const c_char,
                    path: *const c_char, _visible: bool, logging_on: bool,
                    event_mode_used: bool, early_return_allowed: bool, _required: Vr,
                    _n_required: usize, env: *mut c_void, logger: Option<x::Fmi3LoggerFn>,
                    _intermediate: *const c_void) -> Inst
                    = capi::instantiate::<M>(&STATICS, x::Interface::CoSimulation,
                        x::Instantiation { instance_name: name, token, resource_path: path,
                            logging_on, event_mode_used, early_return_allowed, env, logger });
                /// fmi3InstantiateScheduledExecution (not provided: NULL).
                fmi3InstantiateScheduledExecution(_name: *const c_char, _token: *const c_char,
                    _path: *const c_char, _visible: bool, _logging_on: bool, env: *mut c_void,
                    logger: Option<x::Fmi3LoggerFn>, _clock_update: *const c_void,
                    _lock: *const c_void, _unlock: *const c_void) -> Inst
                    = capi::instantiate_scheduled(env, logger);
                /// fmi3FreeInstance.
                fmi3FreeInstance(c: Inst) = capi::free_instance::<M>(c);
                /// fmi3EnterInitializationMode.
                fmi3EnterInitializationMode(c: Inst, tol_def: bool, tol: f64, start: f64,
                    stop_def: bool, stop: f64) -> S
                    = capi::enter_initialization_mode::<M>(c, tol_def, tol, start, stop_def, stop);
                /// fmi3ExitInitializationMode.
                fmi3ExitInitializationMode(c: Inst) -> S = capi::exit_initialization_mode::<M>(c);
                /// fmi3EnterEventMode.
                fmi3EnterEventMode(c: Inst) -> S = capi::enter_event_mode::<M>(c);
                /// fmi3Terminate.
                fmi3Terminate(c: Inst) -> S = capi::plain::<M>(c, "fmi3Terminate", c2::terminate::<M>);
                /// fmi3Reset.
                fmi3Reset(c: Inst) -> S = capi::plain::<M>(c, "fmi3Reset", c2::reset::<M>);
            );
            $crate::export_fmu3!(@get_set
                /// fmi3GetFloat32, fmi3SetFloat32 (no Float32 variable).
                fmi3GetFloat32 / fmi3SetFloat32: f32;
                /// fmi3GetFloat64, fmi3SetFloat64.
                fmi3GetFloat64 / fmi3SetFloat64: f64;
                /// fmi3GetInt8, fmi3SetInt8 (no Int8 variable).
                fmi3GetInt8 / fmi3SetInt8: i8;
                /// fmi3GetUInt8, fmi3SetUInt8 (no UInt8 variable).
                fmi3GetUInt8 / fmi3SetUInt8: u8;
                /// fmi3GetInt16, fmi3SetInt16 (no Int16 variable).
                fmi3GetInt16 / fmi3SetInt16: i16;
                /// fmi3GetUInt16, fmi3SetUInt16 (no UInt16 variable).
                fmi3GetUInt16 / fmi3SetUInt16: u16;
                /// fmi3GetInt32, fmi3SetInt32.
                fmi3GetInt32 / fmi3SetInt32: i32;
                /// fmi3GetUInt32, fmi3SetUInt32 (no UInt32 variable).
                fmi3GetUInt32 / fmi3SetUInt32: u32;
                /// fmi3GetInt64, fmi3SetInt64 (the Enumerations).
                fmi3GetInt64 / fmi3SetInt64: i64;
                /// fmi3GetUInt64, fmi3SetUInt64 (the structural parameter cables, not settable).
                fmi3GetUInt64 / fmi3SetUInt64: u64;
                /// fmi3GetBoolean, fmi3SetBoolean.
                fmi3GetBoolean / fmi3SetBoolean: bool;
                /// fmi3GetString, fmi3SetString.
                fmi3GetString / fmi3SetString: *const c_char;
            );
            $crate::export_fmu3!(@symbols
                /// fmi3GetBinary (no Binary variable).
                fmi3GetBinary(c: Inst, vr: Vr, nvr: usize, _sizes: *mut usize, _v: *mut *const u8, _n: usize) -> S
                    = capi::no_such_type::<M>(c, "fmi3GetBinary", "Binary", vr, nvr);
                /// fmi3GetClock (no Clock variable).
                fmi3GetClock(c: Inst, vr: Vr, nvr: usize, _v: *mut bool) -> S
                    = capi::no_such_type::<M>(c, "fmi3GetClock", "Clock", vr, nvr);
                /// fmi3SetBinary (no Binary variable).
                fmi3SetBinary(c: Inst, vr: Vr, nvr: usize, _sizes: *const usize, _v: *const *const u8, _n: usize) -> S
                    = capi::no_such_type::<M>(c, "fmi3SetBinary", "Binary", vr, nvr);
                /// fmi3SetClock (no Clock variable).
                fmi3SetClock(c: Inst, vr: Vr, nvr: usize, _v: *const bool) -> S
                    = capi::no_such_type::<M>(c, "fmi3SetClock", "Clock", vr, nvr);

                /// fmi3GetNumberOfVariableDependencies (not provided).
                fmi3GetNumberOfVariableDependencies(c: Inst, _vr: u32, _n: *mut usize) -> S
                    = capi::not_provided::<M>(c, "fmi3GetNumberOfVariableDependencies", "the dependencies are in the ModelStructure of modelDescription.xml");
                /// fmi3GetVariableDependencies (not provided).
                fmi3GetVariableDependencies(c: Inst, _dep: u32, _ei: *mut usize, _ind: *mut u32,
                    _eii: *mut usize, _kinds: *mut i32, _n: usize) -> S
                    = capi::not_provided::<M>(c, "fmi3GetVariableDependencies", "the dependencies are in the ModelStructure of modelDescription.xml");

                /// fmi3GetFMUState.
                fmi3GetFMUState(c: Inst, s: *mut *mut c_void) -> S
                    = capi::forward::<M>(c, "fmi3GetFMUState", |i| unsafe { c2::get_fmu_state::<M>(i, s) });
                /// fmi3SetFMUState.
                fmi3SetFMUState(c: Inst, s: *mut c_void) -> S
                    = capi::forward::<M>(c, "fmi3SetFMUState", |i| unsafe { c2::set_fmu_state::<M>(i, s) });
                /// fmi3FreeFMUState.
                fmi3FreeFMUState(c: Inst, s: *mut *mut c_void) -> S
                    = capi::forward::<M>(c, "fmi3FreeFMUState", |i| unsafe { c2::free_fmu_state::<M>(i, s) });
                /// fmi3SerializedFMUStateSize.
                fmi3SerializedFMUStateSize(c: Inst, s: *mut c_void, size: *mut usize) -> S
                    = capi::forward::<M>(c, "fmi3SerializedFMUStateSize", |i| unsafe { c2::serialized_fmu_state_size::<M>(i, s, size) });
                /// fmi3SerializeFMUState.
                fmi3SerializeFMUState(c: Inst, s: *mut c_void, bytes: *mut u8, size: usize) -> S
                    = capi::forward::<M>(c, "fmi3SerializeFMUState", |i| unsafe { c2::serialize_fmu_state::<M>(i, s, bytes, size) });
                /// fmi3DeserializeFMUState.
                fmi3DeserializeFMUState(c: Inst, bytes: *const u8, size: usize, s: *mut *mut c_void) -> S
                    = capi::forward::<M>(c, "fmi3DeserializeFMUState", |i| unsafe { c2::deserialize_fmu_state::<M>(i, bytes, size, s) });

                /// fmi3GetDirectionalDerivative (not provided).
                fmi3GetDirectionalDerivative(c: Inst, _u: Vr, _nu: usize, _k: Vr, _nk: usize,
                    _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize) -> S
                    = capi::not_provided::<M>(c, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives=false");
                /// fmi3GetAdjointDerivative (not provided).
                fmi3GetAdjointDerivative(c: Inst, _u: Vr, _nu: usize, _k: Vr, _nk: usize,
                    _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize) -> S
                    = capi::not_provided::<M>(c, "fmi3GetAdjointDerivative", "providesAdjointDerivatives=false");
                /// fmi3EnterConfigurationMode (not provided).
                fmi3EnterConfigurationMode(c: Inst) -> S
                    = capi::not_provided::<M>(c, "fmi3EnterConfigurationMode", "the structural parameter cables is fixed by the FMU's configuration");
                /// fmi3ExitConfigurationMode (not provided).
                fmi3ExitConfigurationMode(c: Inst) -> S
                    = capi::not_provided::<M>(c, "fmi3ExitConfigurationMode", "the structural parameter cables is fixed by the FMU's configuration");
                /// fmi3GetIntervalDecimal (no clocks).
                fmi3GetIntervalDecimal(c: Inst, _vr: Vr, _n: usize, _i: *mut f64, _q: *mut i32) -> S
                    = capi::not_provided::<M>(c, "fmi3GetIntervalDecimal", "the FMU has no clocks");
                /// fmi3GetIntervalFraction (no clocks).
                fmi3GetIntervalFraction(c: Inst, _vr: Vr, _n: usize, _counters: *mut u64, _r: *mut u64, _q: *mut i32) -> S
                    = capi::not_provided::<M>(c, "fmi3GetIntervalFraction", "the FMU has no clocks");
                /// fmi3GetShiftDecimal (no clocks).
                fmi3GetShiftDecimal(c: Inst, _vr: Vr, _n: usize, _s: *mut f64) -> S
                    = capi::not_provided::<M>(c, "fmi3GetShiftDecimal", "the FMU has no clocks");
                /// fmi3GetShiftFraction (no clocks).
                fmi3GetShiftFraction(c: Inst, _vr: Vr, _n: usize, _counters: *mut u64, _r: *mut u64) -> S
                    = capi::not_provided::<M>(c, "fmi3GetShiftFraction", "the FMU has no clocks");
                /// fmi3SetIntervalDecimal (no clocks).
                fmi3SetIntervalDecimal(c: Inst, _vr: Vr, _n: usize, _i: *const f64) -> S
                    = capi::not_provided::<M>(c, "fmi3SetIntervalDecimal", "the FMU has no clocks");
                /// fmi3SetIntervalFraction (no clocks).
                fmi3SetIntervalFraction(c: Inst, _vr: Vr, _n: usize, _counters: *const u64, _r: *const u64) -> S
                    = capi::not_provided::<M>(c, "fmi3SetIntervalFraction", "the FMU has no clocks");
                /// fmi3SetShiftDecimal (no clocks).
                fmi3SetShiftDecimal(c: Inst, _vr: Vr, _n: usize, _s: *const f64) -> S
                    = capi::not_provided::<M>(c, "fmi3SetShiftDecimal", "the FMU has no clocks");
                /// fmi3SetShiftFraction (no clocks).
                fmi3SetShiftFraction(c: Inst, _vr: Vr, _n: usize, _counters: *const u64, _r: *const u64) -> S
                    = capi::not_provided::<M>(c, "fmi3SetShiftFraction", "the FMU has no clocks");
                /// fmi3EvaluateDiscreteStates (not provided).
                fmi3EvaluateDiscreteStates(c: Inst) -> S
                    = capi::not_provided::<M>(c, "fmi3EvaluateDiscreteStates", "the FMU has no clocks");
                /// fmi3UpdateDiscreteStates.
                fmi3UpdateDiscreteStates(c: Inst, need: *mut bool, term: *mut bool,
                    nominals: *mut bool, values: *mut bool, next_def: *mut bool, next: *mut f64) -> S
                    = capi::update_discrete_states::<M>(c, need, term, nominals, values, next_def, next);

                /// fmi3EnterContinuousTimeMode.
                fmi3EnterContinuousTimeMode(c: Inst) -> S
                    = capi::plain::<M>(c, "fmi3EnterContinuousTimeMode", c2::enter_continuous_time_mode::<M>);
                /// fmi3CompletedIntegratorStep.
                fmi3CompletedIntegratorStep(c: Inst, no_set_prior: bool, enter: *mut bool, term: *mut bool) -> S
                    = capi::completed_integrator_step::<M>(c, no_set_prior, enter, term);
                /// fmi3SetTime.
                fmi3SetTime(c: Inst, t: f64) -> S
                    = capi::forward::<M>(c, "fmi3SetTime", |i| unsafe { c2::set_time::<M>(i, t) });
                /// fmi3SetContinuousStates.
                fmi3SetContinuousStates(c: Inst, x: *const f64, n: usize) -> S
                    = capi::forward::<M>(c, "fmi3SetContinuousStates", |i| unsafe { c2::set_continuous_states::<M>(i, x, n) });
                /// fmi3GetContinuousStateDerivatives.
                fmi3GetContinuousStateDerivatives(c: Inst, v: *mut f64, n: usize) -> S
                    = capi::get_vector::<M>(c, "fmi3GetContinuousStateDerivatives", F::GetDerivatives, v, n);
                /// fmi3GetEventIndicators.
                fmi3GetEventIndicators(c: Inst, v: *mut f64, n: usize) -> S
                    = capi::get_vector::<M>(c, "fmi3GetEventIndicators", F::GetEventIndicators, v, n);
                /// fmi3GetContinuousStates.
                fmi3GetContinuousStates(c: Inst, v: *mut f64, n: usize) -> S
                    = capi::get_vector::<M>(c, "fmi3GetContinuousStates", F::GetContinuousStates, v, n);
                /// fmi3GetNominalsOfContinuousStates.
                fmi3GetNominalsOfContinuousStates(c: Inst, v: *mut f64, n: usize) -> S
                    = capi::get_vector::<M>(c, "fmi3GetNominalsOfContinuousStates", F::GetNominalsOfContinuousStates, v, n);
                /// fmi3GetNumberOfEventIndicators.
                fmi3GetNumberOfEventIndicators(c: Inst, n: *mut usize) -> S
                    = capi::get_number::<M>(c, "fmi3GetNumberOfEventIndicators", false, n);
                /// fmi3GetNumberOfContinuousStates.
                fmi3GetNumberOfContinuousStates(c: Inst, n: *mut usize) -> S
                    = capi::get_number::<M>(c, "fmi3GetNumberOfContinuousStates", true, n);

                /// fmi3EnterStepMode.
                fmi3EnterStepMode(c: Inst) -> S = capi::enter_step_mode::<M>(c);
                /// fmi3GetOutputDerivatives (not provided).
                fmi3GetOutputDerivatives(c: Inst, _vr: Vr, _nvr: usize, _o: *const i32, _v: *mut f64, _n: usize) -> S
                    = capi::not_provided::<M>(c, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder=0");
                /// fmi3DoStep.
                fmi3DoStep(c: Inst, t: f64, h: f64, no_set_prior: bool, event: *mut bool,
                    term: *mut bool, early: *mut bool, last: *mut f64) -> S
                    = capi::do_step::<M>(c, t, h, no_set_prior, event, term, early, last);
                /// fmi3ActivateModelPartition (not provided: no Scheduled Execution).
                fmi3ActivateModelPartition(c: Inst, _clock: u32, _t: f64) -> S
                    = capi::not_provided::<M>(c, "fmi3ActivateModelPartition", "the FMU has no ScheduledExecution interface");
            );
        };
    };

    // One `#[no_mangle] unsafe extern "C"` symbol per entry: `doc name(args) -> ret = call;`.
    (@get_set $($(#[$doc:meta])* $get:ident / $set:ident: $t:ty;)*) => {
        $crate::export_fmu3!(@symbols $(
            $(#[$doc])*
            $get(c: Inst, vr: Vr, nvr: usize, v: *mut $t, n: usize) -> S
                = capi::get::<M, $t>(c, vr, nvr, v, n);
            $(#[$doc])*
            $set(c: Inst, vr: Vr, nvr: usize, v: *const $t, n: usize) -> S
                = capi::set::<M, $t>(c, vr, nvr, v, n);
        )*);
    };
    (@symbols $($(#[$doc:meta])* $sym:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?
        = $call:expr;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// The FMI 3.0 pointer contract (see `fmi3_export::capi`).
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $sym($($arg: $ty),*) $(-> $ret)? {
                // SAFETY: arguments forwarded unchanged under the same contract.
                #[allow(unused_unsafe)]
                unsafe { $call }
            }
        )*
    };
}
