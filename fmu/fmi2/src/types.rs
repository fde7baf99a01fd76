//! The C types of the FMI 2.0 API, as `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` of the
//! standard define them (the standard's "default" platform: `fmi2Boolean` an `int`,
//! `fmi2ValueReference` an `unsigned int`).
//!
//! The layer declares them itself rather than taking them from fmi-rs: a cdylib exports
//! every `#[no_mangle]` function of every crate it links, and fmi-rs's logger callbacks
//! (`fmi2_logger_callback`, `fmi3_logger_callback`, `add_logger_proxy`) drag its FMU import
//! side (zip, lzma, url, roxmltree …) into each FMU: about 1.4 MB of a win64 DLL's 5.2 MB of
//! code. fmi-rs stays the importer of the tests and the packer's validator.
//!
//! What an importer passes in is read defensively: the enum arguments (`fmi2Type`,
//! `fmi2StatusKind`) are taken as `i32` by the layer and range-checked, and the layer reads
//! the callbacks through its own view of the struct with every pointer nullable
//! (`logging::RawCallbacks`), so that a NULL logger is a value it can test. The struct
//! here has the shape importers written in Rust build (fmi-rs's): a plain `logger`.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use std::fmt;
use std::os::raw::{c_char, c_void};

/// `double`.
pub type fmi2Real = f64;
/// `int`.
pub type fmi2Integer = i32;
/// `int`: [`fmi2True`] or [`fmi2False`].
pub type fmi2Boolean = i32;
/// `char`.
pub type fmi2Char = c_char;
/// `const char*`, NUL-terminated.
pub type fmi2String = *const c_char;
/// `char` as a byte of a serialized FMU state.
pub type fmi2Byte = u8;
/// `unsigned int`.
pub type fmi2ValueReference = u32;
/// An FMU state: a pointer the FMU owns.
pub type fmi2FMUstate = *mut c_void;
/// An instance: a pointer the FMU owns.
pub type fmi2Component = *mut c_void;
/// The importer's pointer handed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// Declare the status enum `$name` of an FMI standard whose C names start with `$prefix`:
/// the codes OK, Warning, Discard, Error and Fatal (0 to 4), then the `$more` codes
/// (`Name = value`); `$attr` are its attributes (its `repr` among them). fmi2Status here,
/// fmi3-export's `Fmi3Status`.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_status {
    ($(#[$attr:meta])* $name:ident, $prefix:literal $(, $more:ident = $value:literal)*) => {
        $(#[$attr])*
        pub enum $name {
            #[doc = concat!("`", $prefix, "OK`.")]
            Ok = 0,
            #[doc = concat!("`", $prefix, "Warning`.")]
            Warning = 1,
            #[doc = concat!("`", $prefix, "Discard`.")]
            Discard = 2,
            #[doc = concat!("`", $prefix, "Error`.")]
            Error = 3,
            #[doc = concat!("`", $prefix, "Fatal`.")]
            Fatal = 4,
            $(
                #[doc = concat!("`", $prefix, stringify!($more), "`.")]
                $more = $value,
            )*
        }
    };
}

fmi_status!(
    /// `fmi2Status`: what every function returns. The layer only produces it.
    #[repr(i32)]
    #[derive(PartialEq, Eq, PartialOrd, Ord, Clone, Copy)]
    fmi2Status,
    "fmi2",
    Pending = 5
);

impl fmt::Debug for fmi2Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Ok => "fmi2OK",
            Self::Warning => "fmi2Warning",
            Self::Discard => "fmi2Discard",
            Self::Error => "fmi2Error",
            Self::Fatal => "fmi2Fatal",
            Self::Pending => "fmi2Pending",
        })
    }
}

/// `fmi2CallbackLogger`, as an importer written in Rust defines it (without the C
/// signature's trailing `...`, which a Rust function cannot have; the layer calls the
/// logger with its variadic signature, `logging::LoggerFn`).
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    componentEnvironment: fmi2ComponentEnvironment,
    instanceName: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
);

/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void;

/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);

/// `fmi2StepFinished`.
pub type fmi2StepFinished =
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug)]
pub struct fmi2CallbackFunctions {
    /// `logger` (the layer refuses an instantiation with a NULL one).
    pub logger: fmi2CallbackLogger,
    /// `allocateMemory`.
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// `freeMemory`.
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// `stepFinished`.
    pub stepFinished: Option<fmi2StepFinished>,
    /// `componentEnvironment`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo`, filled by fmi2NewDiscreteStates.
#[repr(C)]
#[derive(Debug, Default, Clone, Copy)]
pub struct fmi2EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// `terminateSimulation`.
    pub terminateSimulation: fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub nextEventTimeDefined: fmi2Boolean,
    /// `nextEventTime`.
    pub nextEventTime: fmi2Real,
}
