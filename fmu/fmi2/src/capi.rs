//! The C API: every fmi2 function, each written once, generic over the model type, behind
//! the `fmi2…` symbols that [`crate::export_fmu!`] emits (a symbol only forwards here).
//!
//! Each function here converts the C arguments of one fmi2 function (pointers, `fmi2Boolean`,
//! raw enum values) into Rust values, checks every pointer, and runs the function's logic
//! through `Instance::call` (state check, finiteness guard, logging of a failure). The
//! functions that differ only in their value type are one generic body each: fmi2Get/Set of
//! the four scalar types ([`get`], [`set`], over `FmiScalar`), the status getters
//! ([`get_scalar_status`]), the Model Exchange vector getters ([`get_vector`]) and the
//! functions this layer does not provide ([`not_provided`]). Every call runs inside [`std::panic::catch_unwind`]: a panic in the
//! model is logged as `"panic in fmi2DoStep: <message>"`, the instance enters the Fatal state
//! and fmi2Fatal is returned; no panic ever unwinds into the importer.
//!
//! Pointer rules: a NULL `fmi2Component`, or one that does not carry this model's instance
//! header, gives fmi2Error without logging (there is no logger to use); NULL or misaligned
//! array/out pointers give fmi2Error with a log naming the argument; a NULL array is fine when
//! its length is 0. Enum-typed arguments (`fmi2Type`, `fmi2StatusKind`) are taken as `i32` and
//! range-checked, so an out-of-range value is an error and never undefined behaviour.
//!
//! # Safety
//! All `unsafe fn`s here share one contract, the one of the FMI 2.0 standard: every non-NULL
//! pointer argument points to valid memory of the documented size (arrays of `nvr`/`nx`/...
//! elements, NUL-terminated strings), `c` is NULL or a component returned by
//! [`instantiate`] for the same model type and not yet freed, and no two calls on the same
//! component run concurrently.

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::{Arc, Mutex};

use crate::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate,
    fmi2False, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference,
};

use crate::fmustate::{self, LayerState, Snapshot};
use crate::instance::{
    restored_state_ok, Fail, Guard, Instance, ModelData, Step, DO_STEP_TIME_TOLERANCE,
};
use crate::logging::{Logger, ModelLog, RawCallbacks, Sink};
use crate::model::{InstanceContext, Interface, Model, ModelInfo};
use crate::scalar::FmiScalar;
use crate::state::{Function, State};
use crate::transition::Transition;
use crate::unload::UnloadCell;
use crate::uri::{resource_dir_from_uri, UriError};
use crate::TypeClass;

/// Per-model-type statics of an exported FMU: the cached `ModelData` and the C strings of
/// the introspection functions. The export macro creates one `static` of this type. They
/// are `UnloadCell`s: freed when the library is unloaded (`unload`).
pub struct Statics {
    data: UnloadCell<Arc<ModelData>>,
    /// The declarations of the configurations met so far (configuration text, its
    /// description or why it failed), in the order they were first met.
    configured: UnloadCell<Mutex<Vec<Configured>>>,
    /// Messages of configurations that could not be read, for [`introspect_configured`].
    errors: UnloadCell<Mutex<Vec<CString>>>,
    xml: UnloadCell<CString>,
    html: UnloadCell<CString>,
    identifier: UnloadCell<CString>,
    problems: UnloadCell<CString>,
}

impl Statics {
    /// Empty (everything is built on first use).
    #[allow(clippy::new_without_default)]
    pub const fn new() -> Self {
        Statics {
            data: UnloadCell::new(),
            configured: UnloadCell::new(),
            errors: UnloadCell::new(),
            xml: UnloadCell::new(),
            html: UnloadCell::new(),
            identifier: UnloadCell::new(),
            problems: UnloadCell::new(),
        }
    }

    /// The model data of `M` (built from `M::declare()` on first use, freed at unload with
    /// its accessors).
    pub(crate) fn data<M: Model>(&'static self) -> &'static Arc<ModelData> {
        self.data.get_or_init(|| Arc::new(ModelData::of::<M>()))
    }

    /// The configuration of the FMU whose resources are in `resource_dir`
    /// ([`Model::configuration`]) and the model data declared for it: `Ok(None)` when the
    /// folder holds no configuration. The declarations (and refusals) of the last
    /// [`MAX_CONFIGURATIONS`] configurations met are kept, the least recently used one
    /// evicted to make room: an FMU carries one configuration; a process loading the same
    /// binary for more robots declares an evicted one again when it meets it again (an
    /// instance keeps its declaration alive while it lives).
    pub(crate) fn configured<M: Model>(
        &'static self,
        resource_dir: &Path,
    ) -> Result<Option<Declared>, String> {
        let Some(text) = M::configuration(resource_dir)? else {
            return Ok(None);
        };
        let cell = self.configured.get_or_init(|| Mutex::new(Vec::new()));
        let mut known = cell.lock().unwrap_or_else(|p| p.into_inner());
        let found = match known.iter().position(|c| *c.text == *text) {
            Some(i) => {
                // the most recently used last
                let hit = known.remove(i);
                known.push(hit);
                known.last().expect("just pushed")
            }
            None => {
                if known.len() >= MAX_CONFIGURATIONS {
                    known.remove(0);
                }
                let result = M::declare_configured(&text)
                    .map(|v| {
                        let (info, access) = v.into_parts();
                        let data = Arc::new(ModelData::with_access(info, access));
                        let strings = Arc::new(Strings::of(&data));
                        (data, strings)
                    })
                    .map_err(|e| c_string(e.into_message()));
                known.push(Configured {
                    text: text.into(),
                    result,
                });
                known.last().expect("just pushed")
            }
        };
        match &found.result {
            Ok((d, s)) => Ok(Some((found.text.clone(), d.clone(), s.clone()))),
            Err(e) => Err(e.to_string_lossy().into_owned()),
        }
    }

    /// `fmi2_export_describe`: see [`introspect_configured`]. The strings live in the
    /// cache of configurations (until the configuration is evicted or the library unloads).
    fn describe<M: Model>(&'static self, resource_dir: &Path, what: i32) -> *const c_char {
        match self.configured::<M>(resource_dir) {
            Ok(Some((_, _, s))) => match what {
                0 => s.xml.as_ptr(),
                1 => s.html.as_ptr(),
                2 => s.identifier.as_ptr(),
                3 => s.problems.as_ptr(),
                _ => ptr::null(),
            },
            Ok(None) => ptr::null(),
            Err(e) if what == 4 => self.error_string(&e),
            Err(_) => ptr::null(),
        }
    }

    /// A C string for `message` kept until unload (one per distinct message).
    fn error_string(&'static self, message: &str) -> *const c_char {
        let cell = self.errors.get_or_init(|| Mutex::new(Vec::new()));
        let mut errors = cell.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(e) = errors.iter().find(|e| e.to_string_lossy() == message) {
            return e.as_ptr();
        }
        if errors.len() >= MAX_CONFIGURATIONS {
            errors.remove(0);
        }
        errors.push(c_string(message.to_string()));
        errors.last().expect("just pushed").as_ptr()
    }
}

fn c_string(s: String) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// How many configurations (declared or refused) a library keeps declared at once
/// (`Statics::configured`); about 330 kB each for a cdpr FMU.
pub const MAX_CONFIGURATIONS: usize = 16;

/// A configuration text, the model data declared for it and its introspection strings.
pub(crate) type Declared = (Arc<str>, Arc<ModelData>, Arc<Strings>);

/// One configuration of a model and its declaration (or why it failed).
struct Configured {
    text: Arc<str>,
    result: Result<(Arc<ModelData>, Arc<Strings>), CString>,
}

/// The introspection strings of one declaration (what the packer reads).
#[derive(Debug)]
pub(crate) struct Strings {
    /// modelDescription.xml.
    pub xml: CString,
    /// documentation/index.html.
    pub html: CString,
    /// modelIdentifier.
    pub identifier: CString,
    /// The problems of the table, one per line.
    pub problems: CString,
}

impl Strings {
    fn of(data: &ModelData) -> Self {
        Strings {
            xml: c_string(crate::xml::model_description(&data.info)),
            html: c_string(crate::docs::html(&data.info)),
            identifier: c_string(data.info.model_identifier.clone()),
            problems: c_string(data.problems.join("\n")),
        }
    }
}

/// The library's destructor (run by the `.fini_array` entry of [`crate::export_fmu!`] when
/// the library is unloaded): frees every `UnloadCell` of the library.
///
/// # Safety
/// Only at unload: nothing of the library may run afterwards.
pub unsafe fn unload() {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: the caller's contract.
        unsafe { crate::unload::release_all() }
    });
}

thread_local! {
    /// How deep this thread is in the library's guarded calls ([`catch_unwind`]).
    static GUARDED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// [`std::panic::catch_unwind`] with the panic report silenced while `f` runs: a panic
/// inside an FMI call is logged through the importer's logger ("panic in fmi2DoStep: ..."),
/// never printed to the host's stderr. The library's panic hook is installed on the first
/// call (each FMU library has its own Rust runtime, so the hook is the library's); a panic
/// outside the guarded calls is printed as Rust's default hook prints it. Public for the
/// FMI 3.0 layer (fmi3-export), whose own code runs under the same guard.
pub fn catch_unwind<F: FnOnce() -> R + std::panic::UnwindSafe, R>(f: F) -> std::thread::Result<R> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        // a closure without captures: its box allocates nothing (nothing to free at unload)
        drop(std::panic::take_hook());
        std::panic::set_hook(Box::new(|info| {
            if GUARDED.with(|g| g.get()) == 0 {
                eprintln!("{info}");
            }
        }));
    });
    GUARDED.with(|g| g.set(g.get() + 1));
    let r = std::panic::catch_unwind(f);
    GUARDED.with(|g| g.set(g.get() - 1));
    r
}

/// The message of a caught panic (its `&str` or `String` payload).
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_owned()
    }
}

/// Drop a panic payload without letting a panicking `Drop` escape.
pub fn drop_payload(payload: Box<dyn Any + Send>) {
    let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
}

/// Run `body` on the instance behind `c` with the panic guard.
///
/// # Safety
/// See the module documentation.
unsafe fn with<M: Model>(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    let ptr = c.cast::<Instance<M>>();
    // SAFETY: `c` is NULL or a component of this model (contract); for such a pointer the
    // header is readable.
    if !unsafe { Instance::<M>::is_valid_ptr(ptr) } {
        return fmi2Status::Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `ptr` is a live instance created by `instantiate` (checked header); the FMI
        // standard forbids concurrent calls on one component, so this is the only reference.
        let inst = unsafe { &mut *ptr };
        body(inst)
    }));
    match result {
        Ok(status) => status,
        Err(payload) => {
            let msg = panic_message(&*payload);
            drop_payload(payload);
            // SAFETY: the reference created inside the closure ended when it unwound; `ptr` is
            // still the live, exclusively used instance.
            let inst = unsafe { &mut *ptr };
            catch_unwind(AssertUnwindSafe(|| inst.on_panic(f, &msg))).unwrap_or(fmi2Status::Fatal)
        }
    }
}

/// Why a pointer argument is refused (logged with the function name, fmi2Error).
#[derive(Debug, thiserror::Error)]
enum ArgError {
    /// A NULL array with elements.
    #[error("argument {what} is NULL but its length is {len}")]
    NullArray { what: &'static str, len: usize },
    /// A NULL out-parameter.
    #[error("argument {0} is NULL")]
    Null(&'static str),
    /// A pointer not aligned for its type.
    #[error("argument {0} is misaligned")]
    Misaligned(&'static str),
    /// An `fmi2FMUstate` that is none of this model's.
    #[error("FMUstate is NULL or not an FMU state of this model")]
    NotAState,
}

/// `n` elements at `p` as a slice (empty when `n == 0`, whatever `p` is).
///
/// # Safety
/// When `n > 0` and `p` is non-NULL and aligned, it points to `n` initialized `T`s that stay
/// valid and unaliased by writes for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &'static str) -> Result<&'a [T], ArgError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(ArgError::NullArray { what, len: n });
    }
    if !p.is_aligned() {
        return Err(ArgError::Misaligned(what));
    }
    // SAFETY: non-NULL, aligned and, by the caller's contract, `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p` (empty when `n == 0`).
///
/// # Safety
/// When `n > 0` and `p` is non-NULL and aligned, it points to `n` writable `T`s (any bit
/// pattern valid for `T`) not otherwise referenced for `'a`.
unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], ArgError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(ArgError::NullArray { what, len: n });
    }
    if !p.is_aligned() {
        return Err(ArgError::Misaligned(what));
    }
    // SAFETY: non-NULL, aligned and, by the caller's contract, `n` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A single out-parameter.
///
/// # Safety
/// `p` is NULL or points to a writable, aligned `T` not otherwise referenced for `'a`.
unsafe fn out<'a, T>(p: *mut T, what: &'static str) -> Result<&'a mut T, ArgError> {
    if p.is_null() {
        return Err(ArgError::Null(what));
    }
    if !p.is_aligned() {
        return Err(ArgError::Misaligned(what));
    }
    // SAFETY: non-NULL and aligned; valid and exclusive by the caller's contract.
    Ok(unsafe { &mut *p })
}

/// A C string argument that must be UTF-8 (the resource location: a URI): `None` for NULL,
/// `Some(Err)` naming the first invalid byte.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the call.
unsafe fn utf8_string(p: *const c_char) -> Option<Result<String, UriError>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let bytes = unsafe { CStr::from_ptr(p) }.to_bytes();
    Some(
        std::str::from_utf8(bytes)
            .map(str::to_owned)
            .map_err(|e| UriError::NotUtf8 {
                at: e.valid_up_to(),
                len: bytes.len(),
            }),
    )
}

/// A C string argument (`None` for NULL; invalid UTF-8 replaced).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the call.
unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

macro_rules! try_arg {
    ($inst:expr, $f:expr, $e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) => return $inst.reject($f, &e.to_string()),
        }
    };
}

// ------------------------------------------------------------------ common functions

/// fmi2GetTypesPlatform: `"default"`.
pub fn get_types_platform() -> fmi2String {
    c"default".as_ptr()
}

/// fmi2GetVersion: `"2.0"`.
pub fn get_version() -> fmi2String {
    c"2.0".as_ptr()
}

/// The interface of fmuType (0 = Model Exchange, 1 = Co-Simulation).
fn interface_of(fmu_type: i32) -> Result<Interface, String> {
    match fmu_type {
        0 => Ok(Interface::ModelExchange),
        1 => Ok(Interface::CoSimulation),
        t => Err(format!(
            "invalid fmuType {t} (0 = fmi2ModelExchange, 1 = fmi2CoSimulation)"
        )),
    }
}

/// fmi2Instantiate's answer to a panic: logged as fatal, NULL.
fn instantiate_panicked(sink: Sink, log_name: &str, payload: Box<dyn Any + Send>) -> fmi2Component {
    let msg = format!("panic in fmi2Instantiate: {}", panic_message(&*payload));
    drop_payload(payload);
    Logger::new(sink, log_name, &[], true).log_status(fmi2Status::Fatal, &msg);
    ptr::null_mut()
}

/// The resources folder of fmuResourceLocation, and why the location was refused (a
/// warning now; for the error that follows if the instance is refused as well, logged
/// whatever loggingOn says).
fn resource_dir_of(
    logger: &Logger,
    location: Option<Result<String, UriError>>,
) -> (Option<PathBuf>, Option<UriError>) {
    match location.map(|l| l.and_then(|l| resource_dir_from_uri(&l))) {
        None => (None, None),
        Some(Ok(dir)) => (dir, None),
        Some(Err(e)) => {
            logger.log_status(
                fmi2Status::Warning,
                &format!("fmi2Instantiate: fmuResourceLocation ignored: {e}"),
            );
            (None, Some(e))
        }
    }
}

/// The importer's `guid` must be the declaration's `expected`; `declared` says where the
/// declaration came from, for the message.
fn check_guid(
    guid: Option<&str>,
    expected: &str,
    declared: impl FnOnce() -> String,
) -> Result<(), String> {
    match guid {
        None => Err("fmuGUID is NULL".into()),
        Some(g) if g != expected => Err(format!(
            "wrong GUID '{g}', this FMU's GUID is '{expected}'{}",
            declared()
        )),
        Some(_) => Ok(()),
    }
}

/// Where the declaration of a refused GUID came from, for the message.
fn declared_from(
    resource_dir: Option<&Path>,
    configured: bool,
    refused_location: Option<&UriError>,
) -> String {
    match (resource_dir, configured) {
        (None, _) => match refused_location {
            Some(e) => format!(" (the fmuResourceLocation was refused: {e}; an FMU packed for a robot reads its configuration from its resources folder)"),
            None => " (no usable fmuResourceLocation was given: an FMU packed for a robot reads its configuration from its resources folder)".to_string(),
        },
        (Some(d), false) => format!(" (declared without a configuration: none in {})", d.display()),
        (Some(d), true) => format!(" (declared from the configuration in {})", d.display()),
    }
}

/// fmi2Instantiate. Returns NULL (after logging the reason through the given logger when
/// there is one) for: NULL `functions` or logger, NULL/empty instance name, `fmu_type` not 0/1
/// or not provided by the model, a configuration in the resources folder that cannot be read
/// or declared ([`Model::configuration`]), a GUID different from the declaration's (the
/// configured one when the resources hold a configuration, else `info().guid`; the message
/// says which), an inconsistent model table, a failing `Model::instantiate`, or a panic. An
/// unusable resource location is only a warning (the instance gets `resource_dir = None`
/// and the model's own declaration).
///
/// # Safety
/// See the module documentation; `functions` points to a `fmi2CallbackFunctions`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    statics: &'static Statics,
    instance_name: fmi2String,
    fmu_type: i32,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let raw = functions.cast::<RawCallbacks>();
    if raw.is_null() || !raw.is_aligned() {
        return ptr::null_mut();
    }
    // SAFETY: non-NULL and aligned; by contract it points to an fmi2CallbackFunctions, whose
    // layout RawCallbacks mirrors with nullable function pointers (size and alignment are
    // asserted equal at compile time), so a NULL logger is read as `None`, not as UB.
    let (logger_fn, env) = unsafe { ((*raw).logger, (*raw).component_environment) };
    let Some(logger_fn) = logger_fn else {
        return ptr::null_mut();
    };
    let sink = || Sink::C {
        logger: logger_fn,
        env,
    };
    // SAFETY: NULL or NUL-terminated strings by contract.
    let (name, guid, location) = unsafe {
        (
            string(instance_name),
            string(guid),
            utf8_string(resource_location),
        )
    };
    let request = Request {
        name,
        fmu_type,
        guid,
        location: Location::Uri(location),
        logging_on: logging_on != fmi2False,
    };
    instantiate_from::<M>(statics, sink, request)
}

/// Where an importer says the FMU's resources are.
enum Location {
    /// FMI 2.0's fmuResourceLocation (a URI; `None` for NULL, `Some(Err)` when not UTF-8).
    Uri(Option<Result<String, UriError>>),
    /// FMI 3.0's resourcePath (a directory; `None` for NULL).
    Dir(Option<PathBuf>),
}

/// The arguments of fmi2Instantiate (and of FMI 3.0's fmi3Instantiate…) once read from C.
struct Request {
    /// instanceName (`None` for NULL or not UTF-8).
    name: Option<String>,
    /// 0 (Model Exchange) or 1 (Co-Simulation).
    fmu_type: i32,
    /// fmuGUID (FMI 3.0: instantiationToken).
    guid: Option<String>,
    /// Where the resources are.
    location: Location,
    /// loggingOn.
    logging_on: bool,
}

/// What fmi2Instantiate does once the C arguments are read: `sink` builds the instance's
/// log sink.
fn instantiate_from<M: Model>(
    statics: &'static Statics,
    sink: impl Fn() -> Sink,
    request: Request,
) -> fmi2Component {
    let Request {
        name,
        fmu_type,
        guid,
        location,
        logging_on,
    } = request;
    let log_name = name.clone().unwrap_or_else(|| "?".into());

    let data = match catch_unwind(AssertUnwindSafe(|| statics.data::<M>().clone())) {
        Ok(d) => d,
        Err(payload) => return instantiate_panicked(sink(), &log_name, payload),
    };
    let logger = Logger::new(sink(), &log_name, &data.info.log_categories, logging_on);
    let result = catch_unwind(AssertUnwindSafe(move || {
        let fail = |logger: &Logger, msg: String| {
            logger.log_status(fmi2Status::Error, &format!("fmi2Instantiate: {msg}"));
            ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.trim().is_empty() => n,
            _ => {
                return fail(
                    &logger,
                    "instanceName is NULL or empty (or only white space)".into(),
                )
            }
        };
        let interface = match interface_of(fmu_type) {
            Ok(i) => i,
            Err(msg) => return fail(&logger, msg),
        };
        let (resource_dir, refused_location) = match location {
            Location::Uri(uri) => resource_dir_of(&logger, uri),
            Location::Dir(dir) => (dir, None),
        };
        // the FMU's configuration (resources/), when it carries one, declares the variables
        let (data, configuration) =
            match resource_dir.as_deref().map(|d| statics.configured::<M>(d)) {
                None | Some(Ok(None)) => (data, None),
                Some(Ok(Some((text, configured, _)))) => (configured, Some(text)),
                Some(Err(e)) => return fail(&logger, format!("the FMU's configuration: {e}")),
            };
        let declared = || {
            declared_from(
                resource_dir.as_deref(),
                configuration.is_some(),
                refused_location.as_ref(),
            )
        };
        if let Err(msg) = check_guid(guid.as_deref(), &data.info.guid, declared) {
            return fail(&logger, msg);
        }
        let ctx = InstanceContext {
            instance_name: name,
            interface,
            resource_dir,
            configuration,
        };
        match Instance::<M>::new(data, ctx, logger) {
            Ok(inst) => Box::into_raw(Box::new(inst)).cast(),
            Err(_logger) => ptr::null_mut(),
        }
    }));
    match result {
        Ok(c) => c,
        Err(payload) => instantiate_panicked(sink(), &log_name, payload),
    }
}

/// The C type of FMI 3.0's `fmi3LogMessageCallback`.
pub use crate::logging::Fmi3LoggerFn;

/// fmi3InstantiateModelExchange / fmi3InstantiateCoSimulation of fmi3-export: the
/// instance of [`instantiate`] (the same checks, the same declaration from the resources),
/// logging through an FMI 3.0 `logger` with `env`, the resources in the directory
/// `resource_dir` (FMI 3.0's resourcePath). NULL when refused (the reason logged).
#[allow(clippy::too_many_arguments)]
pub fn instantiate_fmi3<M: Model>(
    statics: &'static Statics,
    name: Option<String>,
    interface: Interface,
    token: Option<String>,
    resource_dir: Option<PathBuf>,
    logger: Fmi3LoggerFn,
    env: *mut std::ffi::c_void,
    logging_on: bool,
) -> fmi2Component {
    let fmu_type = match interface {
        Interface::ModelExchange => 0,
        Interface::CoSimulation => 1,
    };
    let sink = || Sink::Fmi3 { logger, env };
    let request = Request {
        name,
        fmu_type,
        guid: token,
        location: Location::Dir(resource_dir),
        logging_on,
    };
    instantiate_from::<M>(statics, sink, request)
}

/// The declaration an FMU of `M` with its resources in `resource_dir` has (its
/// configuration's, [`Model::configuration`], or [`Model::info`] when it holds none): what
/// fmi3-export writes the FMI 3.0 description of. `Err` says why the configuration is
/// refused.
pub fn configured_info<M: Model>(
    statics: &'static Statics,
    resource_dir: Option<&Path>,
) -> Result<ModelInfo, String> {
    match resource_dir.map(|d| statics.configured::<M>(d)) {
        None | Some(Ok(None)) => Ok(statics.data::<M>().info.clone()),
        Some(Ok(Some((_, data, _)))) => Ok(data.info.clone()),
        Some(Err(e)) => Err(e),
    }
}

/// fmi2FreeInstance (NULL is ignored; allowed in every state).
///
/// # Safety
/// See the module documentation; `c` must not be used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let ptr = c.cast::<Instance<M>>();
    // SAFETY: NULL or a component of this model (contract).
    if !unsafe { Instance::<M>::is_valid_ptr(ptr) } {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `ptr` came from Box::into_raw in `instantiate` and is freed exactly once
        // (the master must not use `c` after this call; the header is cleared).
        let mut inst = unsafe { Box::from_raw(ptr) };
        inst.logger()
            .log_lazy(fmi2Status::Ok, crate::logging::LOG_ALL, || {
                "fmi2FreeInstance()".into()
            });
        inst.invalidate();
        // the FMU states the importer did not free
        for addr in std::mem::take(inst.live_states()) {
            // SAFETY: every address in the list came from Box::into_raw of a
            // Snapshot<M> in `register` and was not freed (fmi2FreeFMUstate removes it).
            drop(unsafe { Box::from_raw(addr as *mut Snapshot<M>) });
        }
        drop(inst);
    }));
}

/// Run `body` as the fmi2 function `f` on the instance behind `c`: the panic guard, the
/// state check, the finiteness guard of `f` ([`guard::mutates`]), the body; a failure is
/// logged with the function name (`Instance::call`).
///
/// # Safety
/// See the module documentation.
unsafe fn call<M: Model>(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Instance<M>) -> Step<fmi2Status>,
) -> fmi2Status {
    // SAFETY: the caller's contract.
    unsafe { with::<M>(c, f, |inst| inst.call(f, body)) }
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let on = logging_on != fmi2False;
    let body = |inst: &mut Instance<M>| {
        let f = Function::SetDebugLogging;
        // SAFETY: `categories` holds `n` string pointers by contract.
        let ptrs = try_arg!(inst, f, unsafe { slice(categories, n, "categories") });
        let mut names = Vec::with_capacity(n);
        for (i, p) in ptrs.iter().enumerate() {
            // SAFETY: each entry is NULL or a NUL-terminated string by contract.
            match unsafe { string(*p) } {
                Some(s) => names.push(s),
                None => return inst.reject(f, &format!("categories[{i}] is NULL")),
            }
        }
        inst.call(f, |s| {
            s.logger
                .set_debug_logging(on, &names)
                .map_err(|e| Fail::error(e.to_string()))?;
            s.trace(|| format!("fmi2SetDebugLogging(loggingOn={on}, categories={names:?})"));
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::SetDebugLogging, body) }
}

/// fmi2SetupExperiment.
///
/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
    let stop = (stop_time_defined != fmi2False).then_some(stop_time);
    let body = |s: &mut Instance<M>| {
        s.trace(|| {
            format!("fmi2SetupExperiment(tolerance={tolerance:?}, startTime={start}, stopTime={stop:?})")
        });
        if !start.is_finite() {
            return Err(Fail::error(format!("startTime {start} is not finite")));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol >= 0.0) {
                return Err(Fail::error(format!(
                    "tolerance {tol} must be finite and >= 0 (toleranceDefined is true)"
                )));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Fail::error(format!(
                    "stopTime {stop} must be finite and >= startTime {start}"
                )));
            }
        }
        s.layer.start_time = start;
        s.layer.stop_time = stop;
        s.layer.time = start;
        s.layer.last_successful_time = start;
        Ok(fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { call::<M>(c, Function::SetupExperiment, body) }
}

/// The C functions of the fmi2 functions without arguments, one row each (`name =>
/// Transition`): the state check and the rest of [`call`], then `Instance::transition`.
macro_rules! without_arguments {
    ($($(#[$doc:meta])* $name:ident => $f:ident;)*) => {$(
        $(#[$doc])*
        ///
        /// # Safety
        /// See the module documentation.
        pub unsafe fn $name<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: `c` is NULL or a live component of this model (contract of this function).
            unsafe { call::<M>(c, Transition::$f.function(), |s| s.transition(Transition::$f)) }
        }
    )*};
}

without_arguments! {
    /// fmi2EnterInitializationMode: the model's `enter_initialization` at the start time.
    enter_initialization_mode => EnterInitializationMode;
    /// fmi2ExitInitializationMode: the model's `exit_initialization`; then Event Mode (Model
    /// Exchange) or Step Complete (Co-Simulation).
    exit_initialization_mode => ExitInitializationMode;
    /// fmi2Terminate.
    terminate => Terminate;
    /// fmi2Reset: the model is instantiated again from the stored context (start values), the
    /// state is Instantiated, the logging settings are kept.
    reset => Reset;
    /// fmi2EnterEventMode.
    enter_event_mode => EnterEventMode;
    /// fmi2EnterContinuousTimeMode.
    enter_continuous_time_mode => EnterContinuousTimeMode;
}

// ------------------------------------------------------------------ get / set

/// Values to set, for the trace: `NULL` for a String that is NULL or not UTF-8.
struct Shown<'a, T>(&'a [Option<T>]);

impl<T: std::fmt::Debug> std::fmt::Debug for Shown<'_, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut list = f.debug_list();
        for v in self.0 {
            match v {
                Some(v) => list.entry(v),
                None => list.entry(&format_args!("NULL")),
            };
        }
        list.finish()
    }
}

/// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean and fmi2GetString, one body for the
/// scalar type `T` (`FmiScalar`): every value reference is checked before anything is
/// read; a Real handed out must be finite; the strings of fmi2GetString stay valid until
/// the next fmi2GetString, fmi2Reset or fmi2FreeInstance of the instance.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: Model, T: FmiScalar>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        // SAFETY: `vr` and `value` hold `nvr` elements by contract.
        let vrs = try_arg!(inst, T::GET, unsafe { slice(vr, nvr, "vr") });
        // SAFETY: as above.
        let out = try_arg!(inst, T::GET, unsafe { slice_mut(value, nvr, "value") });
        inst.call(T::GET, |s| {
            match T::as_values_mut(out) {
                // Real, Integer: read in place (nothing allocated)
                Some(values) => {
                    s.read::<T>(vrs, values)?;
                    s.trace(|| format!("{}(vr={vrs:?}) -> {values:?}", T::GET.name()));
                }
                None => {
                    let mut values = vec![T::default(); nvr];
                    s.read::<T>(vrs, &mut values)?;
                    s.trace(|| format!("{}(vr={vrs:?}) -> {values:?}", T::GET.name()));
                    T::to_c(values, s.strings(), out);
                }
            }
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, T::GET, body) }
}

/// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean and fmi2SetString, one body for the scalar
/// type `T` (`FmiScalar`): all value references, the set rules, the refusals of the type
/// (a non-finite Real, an Integer that is no item of its enumeration, a NULL or non-UTF-8
/// String) and the declared ranges are checked before any value is applied, so a rejected
/// array changes nothing. Any non-zero fmi2Boolean is true.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: Model, T: FmiScalar>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        // SAFETY: `vr` and `value` hold `nvr` elements by contract.
        let vrs = try_arg!(inst, T::SET, unsafe { slice(vr, nvr, "vr") });
        // SAFETY: as above.
        let values = try_arg!(inst, T::SET, unsafe { slice(value, nvr, "value") });
        let guard = inst.set_guard(T::class(), vrs);
        let Some(direct) = T::as_values(values) else {
            // Boolean, String: converted (a String NULL or not UTF-8 is `None`)
            let converted: Vec<Option<T>> = values
                .iter()
                // SAFETY: each String is NULL or a NUL-terminated string valid for the
                // duration of this call (contract).
                .map(|v| unsafe { T::from_c(v) })
                .collect();
            return inst.call_guarded(T::SET, guard, |s| {
                s.trace(|| {
                    format!(
                        "{}(vr={vrs:?}, value={:?})",
                        T::SET.name(),
                        Shown(&converted)
                    )
                });
                s.lookup_settable(T::class(), vrs)?;
                if let Some(k) = converted.iter().position(Option::is_none) {
                    return Err(s.refused_null(T::class(), vrs[k]));
                }
                let values: Vec<T> = converted.into_iter().flatten().collect();
                s.write::<T>(vrs, &values)?;
                Ok(fmi2Status::Ok)
            });
        };
        // Real, Integer: the C array as it is (nothing allocated)
        inst.call_guarded(T::SET, guard, |s| {
            s.trace(|| format!("{}(vr={vrs:?}, value={direct:?})", T::SET.name()));
            s.write::<T>(vrs, direct)?;
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, T::SET, body) }
}

/// fmi2GetDirectionalDerivative, fmi2SetRealInputDerivatives and
/// fmi2GetRealOutputDerivatives: not provided (fmi2Error with a log naming the capability
/// flag of modelDescription.xml that says so).
///
/// # Safety
/// See the module documentation.
pub unsafe fn not_provided<M: Model>(c: fmi2Component, f: Function) -> fmi2Status {
    let flag = match f {
        Function::GetDirectionalDerivative => "providesDirectionalDerivative=false",
        Function::SetRealInputDerivatives => "canInterpolateInputs=false",
        _ => "maxOutputDerivativeOrder=0",
    };
    let body = |_: &mut Instance<M>| Err(Fail::error(format!("not provided by this FMU ({flag})")));
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { call::<M>(c, f, body) }
}

// ------------------------------------------------------------------ FMU state

/// The snapshot an `fmi2FMUstate` points to, if it is one of this model's.
///
/// # Safety
/// `state` is NULL or a value returned by fmi2GetFMUstate/fmi2DeSerializeFMUstate of this
/// model, not yet freed.
unsafe fn snapshot<'a, M: Model>(state: fmi2FMUstate) -> Result<&'a mut Snapshot<M>, ArgError> {
    let p = state.cast::<Snapshot<M>>();
    // SAFETY: NULL or a live snapshot by contract, whose header is readable.
    if unsafe { Snapshot::<M>::is_valid_ptr(p) } {
        // SAFETY: a live snapshot created by this layer; the master does not use it
        // concurrently.
        Ok(unsafe { &mut *p })
    } else {
        Err(ArgError::NotAState)
    }
}

/// Hand a new snapshot to the importer: remember it as a live state of `inst` (freed by
/// fmi2FreeFMUstate, or by fmi2FreeInstance when the importer did not).
fn register<M: Model>(inst: &mut Instance<M>, b: Box<Snapshot<M>>) -> fmi2FMUstate {
    let p = Box::into_raw(b);
    inst.live_states().push(p as usize);
    p.cast()
}

/// The out-argument `*state` of fmi2GetFMUstate and fmi2DeSerializeFMUstate, and the
/// snapshot it holds to reuse (`None` when `*state` is NULL).
///
/// # Safety
/// `state` is NULL or points to an `fmi2FMUstate` that is NULL or a state of this model.
unsafe fn reusable<'a, M: Model>(
    state: *mut fmi2FMUstate,
) -> Result<(&'a mut fmi2FMUstate, Option<&'a mut Snapshot<M>>), ArgError> {
    // SAFETY: the caller's contract.
    let slot = unsafe { out(state, "FMUstate") }?;
    let existing = if slot.is_null() {
        None
    } else {
        // SAFETY: a non-NULL *FMUstate is a state of this model (the caller's contract).
        Some(unsafe { snapshot::<M>(*slot) }?)
    };
    Ok((slot, existing))
}

/// Store `layer` and `model` (`None`: the instance's model, copied) as an FMU state of `s`:
/// into `existing` (overwritten) or a new snapshot handed out in `*slot`.
fn store<M: Model>(
    s: &mut Instance<M>,
    slot: &mut fmi2FMUstate,
    existing: Option<&mut Snapshot<M>>,
    layer: LayerState,
    model: Option<M>,
) {
    match existing {
        Some(snap) => {
            snap.layer = layer;
            match model {
                Some(m) => snap.model = m,
                None => snap.model.clone_from(&s.model),
            }
            snap.guid.clone_from(&s.data.info.guid);
        }
        None => {
            let guid = s.data.info.guid.clone();
            let model = model.unwrap_or_else(|| s.model.clone());
            *slot = register(s, Box::new(Snapshot::new(guid, layer, model)));
        }
    }
}

/// fmi2GetFMUstate: into `*state` when it is a state of this instance to reuse (it is
/// overwritten), else into a new snapshot.
///
/// # Safety
/// See the module documentation; `state` points to an `fmi2FMUstate`.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::GetFMUstate;
        // SAFETY: by contract `state` is NULL or points to an fmi2FMUstate.
        let (slot, existing) = try_arg!(inst, f, unsafe { reusable::<M>(state) });
        inst.call(f, |s| {
            s.trace(|| format!("fmi2GetFMUstate(reuse={})", existing.is_some()));
            let layer = s.layer;
            store(s, slot, existing, layer, None);
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::GetFMUstate, body) }
}

/// fmi2SetFMUstate: restore the model and the layer's state (state-machine state included).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        // SAFETY: a state of this model or NULL (contract).
        let snap = try_arg!(inst, Function::SetFMUstate, unsafe { snapshot::<M>(state) });
        inst.call(Function::SetFMUstate, |s| {
            s.trace(|| {
                format!(
                    "fmi2SetFMUstate(t={}, state={})",
                    snap.layer.time, snap.layer.state
                )
            });
            if snap.layer.co_simulation != s.layer.co_simulation {
                return Err(Fail::error(
                    "the FMU state was saved by an instance of the other interface type",
                ));
            }
            if snap.guid != s.data.info.guid {
                return Err(Fail::error(format!(
                    "the FMU state was saved by an instance of another declaration (GUID {}, this instance's is {}: an FMU packed for another robot)",
                    snap.guid, s.data.info.guid
                )));
            }
            restored_state_ok(&snap.layer, &snap.model, &s.model)?;
            s.model.clone_from(&snap.model);
            s.layer = snap.layer;
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::SetFMUstate, body) }
}

/// fmi2FreeFMUstate (frees `*state` and sets it to NULL; a NULL `*state` is a no-op).
///
/// # Safety
/// See the module documentation; `state` points to an `fmi2FMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::FreeFMUstate;
        let traced = |inst: &mut Instance<M>| {
            inst.call(f, |s| {
                s.trace(|| "fmi2FreeFMUstate()".into());
                Ok(fmi2Status::Ok)
            })
        };
        // SAFETY: by contract `state` is NULL or points to an fmi2FMUstate.
        let slot = try_arg!(inst, f, unsafe { out(state, "FMUstate") });
        if slot.is_null() {
            return traced(inst);
        }
        // only a live state of this instance is freed (checked before the pointer is
        // read: a state freed already, or one of another instance, is refused)
        let addr = *slot as usize;
        let Some(k) = inst.live_states().iter().position(|a| *a == addr) else {
            return inst.reject(
                f,
                "FMUstate is not a live FMU state of this instance (freed already, or created by another instance)",
            );
        };
        // SAFETY: a live state of this instance (just checked), of this model.
        let snap: *mut Snapshot<M> = try_arg!(inst, f, unsafe { snapshot::<M>(*slot) });
        let status = traced(inst);
        if status == fmi2Status::Ok {
            *slot = ptr::null_mut();
            inst.live_states().swap_remove(k);
            // SAFETY: the snapshot was created by Box::into_raw in `register` and is freed
            // exactly once: it was just removed from the live list and the master's
            // pointer was set to NULL.
            drop(unsafe { Box::from_raw(snap) });
        }
        status
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::FreeFMUstate, body) }
}

/// The serialized form of `snap`, with the GUID of the declaration that saved it: a state
/// of another configuration serialized here keeps its own, and is refused where it does
/// not belong.
fn serialized<M: Model>(snap: &Snapshot<M>) -> Step<Vec<u8>> {
    fmustate::serialize(&snap.guid, &snap.layer, &snap.model)
        .map_err(|e| Fail::error(e.to_string()))
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::SerializedFMUstateSize;
        // SAFETY: a state of this model or NULL (contract).
        let snap = try_arg!(inst, f, unsafe { snapshot::<M>(state) });
        // SAFETY: NULL or a writable size_t (contract).
        let size = try_arg!(inst, f, unsafe { out(size, "size") });
        inst.call(f, |s| {
            *size = serialized(snap)?.len();
            s.trace(|| format!("fmi2SerializedFMUstateSize() -> {size}"));
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::SerializedFMUstateSize, body) }
}

/// fmi2SerializeFMUstate into `bytes` (at least fmi2SerializedFMUstateSize bytes; the rest
/// is zeroed).
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::SerializeFMUstate;
        // SAFETY: a state of this model or NULL (contract).
        let snap = try_arg!(inst, f, unsafe { snapshot::<M>(state) });
        // SAFETY: `bytes` holds `size` writable bytes (contract).
        let buffer = try_arg!(inst, f, unsafe {
            slice_mut(bytes, size, "serializedState")
        });
        inst.call(f, |s| {
            let bytes = serialized(snap)?;
            s.trace(|| {
                format!(
                    "fmi2SerializeFMUstate(size={}) needs {}",
                    buffer.len(),
                    bytes.len()
                )
            });
            if buffer.len() < bytes.len() {
                return Err(Fail::error(format!(
                    "the buffer has {} bytes, the state needs {} (see fmi2SerializedFMUstateSize)",
                    buffer.len(),
                    bytes.len()
                )));
            }
            buffer[..bytes.len()].copy_from_slice(&bytes);
            buffer[bytes.len()..].fill(0);
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::SerializeFMUstate, body) }
}

/// fmi2DeSerializeFMUstate into `*state` when it is a state of this instance to reuse (it
/// is overwritten), else into a new snapshot.
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::DeSerializeFMUstate;
        // SAFETY: `bytes` holds `size` bytes (contract).
        let buf = try_arg!(inst, f, unsafe { slice(bytes, size, "serializedState") });
        // SAFETY: by contract `state` is NULL or points to an fmi2FMUstate.
        let (slot, existing) = try_arg!(inst, f, unsafe { reusable::<M>(state) });
        inst.call(f, |s| {
            s.trace(|| format!("fmi2DeSerializeFMUstate(size={})", buf.len()));
            let (layer, model) = fmustate::deserialize::<M>(&s.data.info.guid, buf)
                .map_err(|e| Fail::error(e.to_string()))?;
            restored_state_ok(&layer, &model, &s.model)?;
            store(s, slot, existing, layer, Some(model));
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::DeSerializeFMUstate, body) }
}

// ------------------------------------------------------------------ Model Exchange

/// fmi2NewDiscreteStates: this layer has no discrete-state iteration; reports no event.
///
/// # Safety
/// See the module documentation.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::NewDiscreteStates;
        // SAFETY: NULL or a writable fmi2EventInfo (contract).
        let info = try_arg!(inst, f, unsafe { out(info, "fmi2eventInfo") });
        inst.call(f, |s| {
            s.trace(|| "fmi2NewDiscreteStates()".into());
            // no event: every flag fmi2False, nextEventTime 0
            *info = fmi2EventInfo::default();
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::NewDiscreteStates, body) }
}

/// fmi2CompletedIntegratorStep: never requests an event or termination.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::CompletedIntegratorStep;
        // SAFETY: NULL or writable fmi2Booleans (contract).
        let e = try_arg!(inst, f, unsafe { out(enter_event_mode, "enterEventMode") });
        // SAFETY: as above.
        let t = try_arg!(inst, f, unsafe {
            out(terminate_simulation, "terminateSimulation")
        });
        inst.call(f, |s| {
            s.trace(|| format!("fmi2CompletedIntegratorStep(t={})", s.layer.time));
            let r = s
                .model
                .completed_integrator_step(&mut ModelLog { logger: &s.logger });
            s.model_result(r)?;
            *e = fmi2False;
            *t = fmi2False;
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::CompletedIntegratorStep, body) }
}

/// fmi2SetTime.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    let body = |s: &mut Instance<M>| {
        s.trace(|| format!("fmi2SetTime({t})"));
        if !t.is_finite() {
            return Err(Fail::error(format!("time {t} is not finite")));
        }
        let r = s.model.set_time(t);
        s.model_result(r)?;
        s.layer.time = t;
        Ok(fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { call::<M>(c, Function::SetTime, body) }
}

/// fmi2SetContinuousStates (length and finiteness checked before anything is set).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        let f = Function::SetContinuousStates;
        // SAFETY: `x` holds `nx` elements (contract).
        let x = try_arg!(inst, f, unsafe { slice(x, nx, "x") });
        inst.call(f, |s| {
            s.trace(|| format!("fmi2SetContinuousStates({x:?})"));
            s.check_nx(x.len())?;
            if let Some(k) = x.iter().position(|v| !v.is_finite()) {
                let vr = s.data.info.states[k];
                let name = s
                    .data
                    .variable(TypeClass::Real, vr)
                    .map_or("?", |v| v.name.as_str());
                return Err(Fail::error(format!(
                    "value {} for state {k} '{name}' (vr {vr}) is not finite; nothing was set",
                    x[k]
                )));
            }
            let r = s.model.set_continuous_states(x);
            s.model_result(r)?;
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, Function::SetContinuousStates, body) }
}

/// fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates and
/// fmi2GetNominalsOfContinuousStates, one body: the length checked (`nx` or `ni`), the
/// model's values handed out when every one is finite.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_vector<M: Model>(
    c: fmi2Component,
    f: Function,
    values: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    let arg = match f {
        Function::GetDerivatives => "derivatives",
        Function::GetEventIndicators => "eventIndicators",
        Function::GetNominalsOfContinuousStates => "x_nominal",
        _ => "x",
    };
    let body = |inst: &mut Instance<M>| {
        // SAFETY: `values` holds `n` writable elements (contract).
        let x = try_arg!(inst, f, unsafe { slice_mut(values, n, arg) });
        inst.call(f, |s| {
            if f == Function::GetEventIndicators {
                let ni = s.data.info.event_indicators;
                if n != ni {
                    return Err(Fail::error(format!(
                        "ni = {n}, but the model has {ni} event indicators"
                    )));
                }
            } else {
                s.check_nx(n)?;
            }
            let r = match f {
                Function::GetDerivatives => s.model.get_derivatives(x),
                Function::GetEventIndicators => s.model.get_event_indicators(x),
                Function::GetNominalsOfContinuousStates => s.model.get_nominals(x),
                _ => s.model.get_continuous_states(x),
            };
            s.model_result(r)?;
            if let Some(k) = x.iter().position(|v| !v.is_finite()) {
                let name = match f {
                    Function::GetDerivatives => format!("the derivative of {}", s.state_name(k)),
                    Function::GetEventIndicators => format!("event indicator {k}"),
                    Function::GetNominalsOfContinuousStates => {
                        format!("the nominal of {}", s.state_name(k))
                    }
                    _ => s.state_name(k),
                };
                return Err(Fail::error(format!(
                    "{name} = {} is not finite; refused",
                    x[k]
                )));
            }
            s.trace(|| format!("{}() -> {x:?}", f.name()));
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, f, body) }
}

// ------------------------------------------------------------------ Co-Simulation

/// fmi2DoStep: `h` finite and > 0, `t` equal to the current time within
/// `DO_STEP_TIME_TOLERANCE` (relative); synchronous; on success the time is `t + h`. A
/// model Discard leaves the time at `t` and the state StepFailed.
///
/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    no_set_prior: fmi2Boolean,
) -> fmi2Status {
    let no_set_prior = no_set_prior != fmi2False;
    let body = |s: &mut Instance<M>| {
        s.trace(|| {
            format!("fmi2DoStep(t={t}, h={h}, noSetFMUStatePriorToCurrentPoint={no_set_prior})")
        });
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::error(format!(
                "communicationStepSize must be finite and > 0, got {h}"
            )));
        }
        let now = s.layer.time;
        if !t.is_finite() || (t - now).abs() > DO_STEP_TIME_TOLERANCE * now.abs().max(1.0) {
            return Err(Fail::error(format!(
                "currentCommunicationPoint does not match the FMU time: expected {now}, got {t}"
            )));
        }
        let r = s.model.do_step(t, h, &mut ModelLog { logger: &s.logger });
        match s.model_result(r) {
            Ok(()) => {
                s.layer.time = t + h;
                s.layer.last_successful_time = t + h;
                Ok(fmi2Status::Ok)
            }
            Err(fail) => {
                if fail.status == fmi2Status::Discard {
                    s.layer.state = State::StepFailed;
                    s.layer.last_successful_time = t;
                }
                Err(fail)
            }
        }
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe {
        with::<M>(c, Function::DoStep, |inst| {
            inst.call_guarded(Function::DoStep, Guard::Step { t, h }, body)
        })
    }
}

/// fmi2CancelStep: there is never a pending step (fmi2DoStep is synchronous).
///
/// # Safety
/// See the module documentation.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { call::<M>(c, Function::CancelStep, |_| Ok(fmi2Status::Ok)) }
}

/// The name of the fmi2StatusKind `kind`.
fn status_kind(f: Function, kind: i32) -> Step<&'static str> {
    match kind {
        0 => Ok("fmi2DoStepStatus"),
        1 => Ok("fmi2PendingStatus"),
        2 => Ok("fmi2LastSuccessfulTime"),
        3 => Ok("fmi2Terminated"),
        k => Err(Fail::error(format!(
            "invalid fmi2StatusKind {k} for {}",
            f.name()
        ))),
    }
}

/// fmi2GetStatus: no status kind is available as an fmi2Status (fmi2Discard).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2Status,
) -> fmi2Status {
    let f = Function::GetStatus;
    let body = |inst: &mut Instance<M>| {
        // SAFETY: NULL or a writable fmi2Status (contract).
        try_arg!(inst, f, unsafe { out(value.cast::<i32>(), "value") });
        inst.call(f, |_| {
            Err(status_discard(status_kind(f, kind)?, "fmi2Status"))
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, f, body) }
}

/// fmi2GetRealStatus, fmi2GetIntegerStatus, fmi2GetBooleanStatus and fmi2GetStringStatus,
/// one body for the scalar type `T` (`FmiScalar::status`): fmi2LastSuccessfulTime as a
/// Real, fmi2Terminated as a Boolean (always false: the model never asks to stop); every
/// other kind gives fmi2Discard.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_scalar_status<M: Model, T: FmiScalar>(
    c: fmi2Component,
    kind: i32,
    value: *mut T::C,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| {
        // SAFETY: NULL or a writable value of the type (contract).
        let v = try_arg!(inst, T::STATUS, unsafe { out(value, "value") });
        inst.call(T::STATUS, |s| {
            let k = status_kind(T::STATUS, kind)?;
            *v = T::status(k, s.layer.last_successful_time)
                .ok_or_else(|| status_discard(k, T::C_NAME))?;
            Ok(fmi2Status::Ok)
        })
    };
    // SAFETY: `c` is NULL or a live component of this model (contract of this function).
    unsafe { with::<M>(c, T::STATUS, body) }
}

/// Status kind `kind` is not available as the type `ty`.
fn status_discard(kind: &str, ty: &str) -> Fail {
    Fail::discard(format!(
        "status kind {kind} is not available as {ty} (fmi2DoStep is synchronous, no step is pending)"
    ))
}
// ------------------------------------------------------------------ introspection

fn cached(cell: &'static UnloadCell<CString>, make: impl FnOnce() -> String) -> *const c_char {
    catch_unwind(AssertUnwindSafe(|| {
        cell.get_or_init(|| c_string(make())).as_ptr()
    }))
    .unwrap_or_else(|payload| {
        drop_payload(payload);
        ptr::null()
    })
}

/// `fmi2_export_model_description`: the modelDescription.xml of `M` (NULL after a panic).
pub fn introspect_model_description<M: Model>(statics: &'static Statics) -> *const c_char {
    cached(&statics.xml, || {
        crate::xml::model_description(&statics.data::<M>().info)
    })
}

/// `fmi2_export_describe(resource_dir, what)`: the description of `M` declared for the
/// configuration in the folder `resource_dir` (a NUL-terminated path, the `resources` folder
/// an FMU will carry; [`Model::configuration`]): `what` = 0 modelDescription.xml,
/// 1 documentation/index.html, 2 modelIdentifier, 3 the problems of the table (one per
/// line), 4 why the configuration could not be read or declared. NULL when there is no
/// such string: 0-3 for a folder without a configuration or a failed one, 4 when it is fine.
/// The string stays valid until [`MAX_CONFIGURATIONS`] other configurations have been met
/// since (the cache is bounded) or the library is unloaded: copy it at once.
///
/// # Safety
/// `resource_dir` is NULL (gives NULL) or a NUL-terminated string.
pub unsafe fn introspect_configured<M: Model>(
    statics: &'static Statics,
    resource_dir: *const c_char,
    what: i32,
) -> *const c_char {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or NUL-terminated (contract).
        match unsafe { string(resource_dir) } {
            Some(dir) => statics.describe::<M>(Path::new(&dir), what),
            None => ptr::null(),
        }
    }));
    match result {
        Ok(p) => p,
        Err(payload) => {
            let msg = format!(
                "panic while describing the configuration: {}",
                panic_message(&*payload)
            );
            drop_payload(payload);
            if what == 4 {
                catch_unwind(AssertUnwindSafe(|| statics.error_string(&msg))).unwrap_or(ptr::null())
            } else {
                ptr::null()
            }
        }
    }
}

/// `fmi2_export_documentation`: documentation/index.html of `M`.
pub fn introspect_documentation<M: Model>(statics: &'static Statics) -> *const c_char {
    cached(&statics.html, || {
        crate::docs::html(&statics.data::<M>().info)
    })
}

/// `fmi2_export_model_identifier`: the modelIdentifier of `M`.
pub fn introspect_model_identifier<M: Model>(statics: &'static Statics) -> *const c_char {
    cached(&statics.identifier, || {
        statics.data::<M>().info.model_identifier.clone()
    })
}

/// `fmi2_export_problems`: the problems of `M`'s table, one per line (empty = consistent).
pub fn introspect_problems<M: Model>(statics: &'static Statics) -> *const c_char {
    cached(&statics.problems, || {
        statics.data::<M>().problems.join("\n")
    })
}
