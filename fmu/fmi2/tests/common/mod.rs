//! Test harness: build the example FMU library, load it, drive it through the C API.
#![allow(dead_code, non_snake_case)]
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

pub mod cargo;
pub mod fmu;
pub mod oscillator;

pub use cargo::{cargo_build, example_library, library_in};

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use fmi_rs::fmi2::types::*;

pub const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";
pub const ME: i32 = 0;
pub const CS: i32 = 1;

// value references of the example
pub const X: u32 = 1;
pub const DER_X: u32 = 2;
pub const V: u32 = 3;
pub const DER_V: u32 = 4;
pub const F: u32 = 5;
pub const M: u32 = 6;
pub const K: u32 = 7;
pub const C: u32 = 8;
pub const ENERGY: u32 = 9;
pub const TIME: u32 = 0;
pub const STEPS: u32 = 0;
pub const INTEGRATOR: u32 = 1;
pub const PANIC: u32 = 0;
pub const LABEL: u32 = 0;

type Comp = fmi2Component;
type Vr = *const fmi2ValueReference;

/// The entry points, with enum arguments as `i32` (as the FMU exports them).
pub struct Api {
    pub lib: libloading::Library,
    pub fmi2GetTypesPlatform: unsafe extern "C" fn() -> fmi2String,
    pub fmi2GetVersion: unsafe extern "C" fn() -> fmi2String,
    pub fmi2SetDebugLogging:
        unsafe extern "C" fn(Comp, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub fmi2Instantiate: unsafe extern "C" fn(
        fmi2String,
        i32,
        fmi2String,
        fmi2String,
        *const c_void,
        fmi2Boolean,
        fmi2Boolean,
    ) -> Comp,
    pub fmi2FreeInstance: unsafe extern "C" fn(Comp),
    pub fmi2SetupExperiment:
        unsafe extern "C" fn(Comp, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    pub fmi2EnterInitializationMode: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2ExitInitializationMode: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2Terminate: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2Reset: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2GetReal: unsafe extern "C" fn(Comp, Vr, usize, *mut f64) -> fmi2Status,
    pub fmi2GetInteger: unsafe extern "C" fn(Comp, Vr, usize, *mut i32) -> fmi2Status,
    pub fmi2GetBoolean: unsafe extern "C" fn(Comp, Vr, usize, *mut i32) -> fmi2Status,
    pub fmi2GetString: unsafe extern "C" fn(Comp, Vr, usize, *mut fmi2String) -> fmi2Status,
    pub fmi2SetReal: unsafe extern "C" fn(Comp, Vr, usize, *const f64) -> fmi2Status,
    pub fmi2SetInteger: unsafe extern "C" fn(Comp, Vr, usize, *const i32) -> fmi2Status,
    pub fmi2SetBoolean: unsafe extern "C" fn(Comp, Vr, usize, *const i32) -> fmi2Status,
    pub fmi2SetString: unsafe extern "C" fn(Comp, Vr, usize, *const fmi2String) -> fmi2Status,
    pub fmi2GetFMUstate: unsafe extern "C" fn(Comp, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SetFMUstate: unsafe extern "C" fn(Comp, fmi2FMUstate) -> fmi2Status,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(Comp, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SerializedFMUstateSize:
        unsafe extern "C" fn(Comp, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub fmi2SerializeFMUstate:
        unsafe extern "C" fn(Comp, fmi2FMUstate, *mut u8, usize) -> fmi2Status,
    pub fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(Comp, *const u8, usize, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2GetDirectionalDerivative:
        unsafe extern "C" fn(Comp, Vr, usize, Vr, usize, *const f64, *mut f64) -> fmi2Status,
    pub fmi2EnterEventMode: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2NewDiscreteStates: unsafe extern "C" fn(Comp, *mut fmi2EventInfo) -> fmi2Status,
    pub fmi2EnterContinuousTimeMode: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2CompletedIntegratorStep:
        unsafe extern "C" fn(Comp, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status,
    pub fmi2SetTime: unsafe extern "C" fn(Comp, f64) -> fmi2Status,
    pub fmi2SetContinuousStates: unsafe extern "C" fn(Comp, *const f64, usize) -> fmi2Status,
    pub fmi2GetDerivatives: unsafe extern "C" fn(Comp, *mut f64, usize) -> fmi2Status,
    pub fmi2GetEventIndicators: unsafe extern "C" fn(Comp, *mut f64, usize) -> fmi2Status,
    pub fmi2GetContinuousStates: unsafe extern "C" fn(Comp, *mut f64, usize) -> fmi2Status,
    pub fmi2GetNominalsOfContinuousStates:
        unsafe extern "C" fn(Comp, *mut f64, usize) -> fmi2Status,
    pub fmi2SetRealInputDerivatives:
        unsafe extern "C" fn(Comp, Vr, usize, *const i32, *const f64) -> fmi2Status,
    pub fmi2GetRealOutputDerivatives:
        unsafe extern "C" fn(Comp, Vr, usize, *const i32, *mut f64) -> fmi2Status,
    pub fmi2DoStep: unsafe extern "C" fn(Comp, f64, f64, fmi2Boolean) -> fmi2Status,
    pub fmi2CancelStep: unsafe extern "C" fn(Comp) -> fmi2Status,
    pub fmi2GetStatus: unsafe extern "C" fn(Comp, i32, *mut fmi2Status) -> fmi2Status,
    pub fmi2GetRealStatus: unsafe extern "C" fn(Comp, i32, *mut f64) -> fmi2Status,
    pub fmi2GetIntegerStatus: unsafe extern "C" fn(Comp, i32, *mut i32) -> fmi2Status,
    pub fmi2GetBooleanStatus: unsafe extern "C" fn(Comp, i32, *mut fmi2Boolean) -> fmi2Status,
    pub fmi2GetStringStatus: unsafe extern "C" fn(Comp, i32, *mut fmi2String) -> fmi2Status,
}

macro_rules! load {
    ($lib:expr; $($name:ident),*) => {{
        let lib = $lib;
        // SAFETY: each symbol is an FMI 2.0 function exported by the example with the
        // signature declared in `Api`.
        unsafe {
            Api {
                $($name: *lib.get(concat!(stringify!($name), "\0").as_bytes()).expect(stringify!($name)),)*
                lib,
            }
        }
    }};
}

/// Build the cdylib of workspace package `package` (library file stem `stem`, e.g.
/// `cdpr_fmu_plant`) in the profile of this test binary and return its path.
pub fn workspace_library(package: &str, stem: &str) -> PathBuf {
    library_in(&cargo_build(&["-p", package, "--lib"]), stem)
}

/// Load the FMU library at `path` (a fresh `dlopen`; dropping the `Api` unloads it).
pub fn load_api(path: &std::path::Path) -> Api {
    // SAFETY: an FMU library of this workspace.
    let lib = unsafe { libloading::Library::new(path) }.expect("load FMU library");
    load!(lib;
        fmi2GetTypesPlatform, fmi2GetVersion, fmi2SetDebugLogging, fmi2Instantiate,
        fmi2FreeInstance, fmi2SetupExperiment, fmi2EnterInitializationMode,
        fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset, fmi2GetReal, fmi2GetInteger,
        fmi2GetBoolean, fmi2GetString, fmi2SetReal, fmi2SetInteger, fmi2SetBoolean,
        fmi2SetString, fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
        fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate,
        fmi2GetDirectionalDerivative, fmi2EnterEventMode, fmi2NewDiscreteStates,
        fmi2EnterContinuousTimeMode, fmi2CompletedIntegratorStep, fmi2SetTime,
        fmi2SetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators,
        fmi2GetContinuousStates, fmi2GetNominalsOfContinuousStates,
        fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives, fmi2DoStep,
        fmi2CancelStep, fmi2GetStatus, fmi2GetRealStatus, fmi2GetIntegerStatus,
        fmi2GetBooleanStatus, fmi2GetStringStatus)
}

/// The model description of a loaded FMU library (its introspection symbol).
pub fn model_description(api: &Api) -> String {
    // SAFETY: the export macro's introspection symbol: a static NUL-terminated string.
    unsafe {
        let f = api
            .lib
            .get::<unsafe extern "C" fn() -> *const c_char>(b"fmi2_export_model_description\0")
            .expect("fmi2_export_model_description");
        CStr::from_ptr(f()).to_string_lossy().into_owned()
    }
}

/// One variable of a model description: name, value reference, type element, causality.
#[derive(Debug, Clone)]
pub struct VarDesc {
    pub name: String,
    pub vr: u32,
    pub ty: String,
    pub causality: String,
}

/// The variables of a modelDescription.xml (a plain scan, enough for the generated files).
pub fn variables(xml: &str) -> Vec<VarDesc> {
    let attr = |el: &str, key: &str| -> Option<String> {
        let pat = format!(" {key}=\"");
        let i = el.find(&pat)? + pat.len();
        let j = el[i..].find('"')? + i;
        Some(el[i..j].to_string())
    };
    let mut out = Vec::new();
    for chunk in xml.split("<ScalarVariable").skip(1) {
        let end = chunk.find("</ScalarVariable>").unwrap_or(chunk.len());
        let el = &chunk[..end];
        let head = &el[..el.find('>').unwrap_or(el.len())];
        let ty = ["Real", "Integer", "Boolean", "String", "Enumeration"]
            .into_iter()
            .find(|t| el.contains(&format!("<{t}")))
            .unwrap_or("?");
        if let (Some(name), Some(vr)) = (attr(head, "name"), attr(head, "valueReference")) {
            out.push(VarDesc {
                name: name.replace("&quot;", "\""),
                vr: vr.parse().expect("valueReference"),
                ty: ty.to_string(),
                causality: attr(head, "causality").unwrap_or_else(|| "local".into()),
            });
        }
    }
    out
}

/// The GUID of a modelDescription.xml.
pub fn guid(xml: &str) -> String {
    let i = xml.find("guid=\"").expect("guid") + 6;
    let j = xml[i..].find('"').expect("guid end") + i;
    xml[i..j].to_string()
}

/// Load the example library once per test process.
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| load_api(&example_library()))
}

// ------------------------------------------------------------------ logger

/// One message received by the test logger.
#[derive(Debug, Clone)]
pub struct Msg {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

pub type Log = Mutex<Vec<Msg>>;

unsafe extern "C" {
    /// fmi-rs's C logger proxy (logger_proxy.c): replaces `functions->logger` by a real
    /// variadic C function that formats with vsnprintf and forwards the formatted message.
    fn add_logger_proxy(functions: *mut fmi2CallbackFunctions);
}

/// Called by the proxy with the formatted message.
pub extern "C" fn collect(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let s = |p: fmi2String| {
        if p.is_null() {
            "<null>".to_string()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: env is the `&'static Log` leaked by `callbacks`
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(Msg {
        instance: s(instance),
        status,
        category: s(category),
        message: s(message),
    });
}

/// Callback functions whose logger collects into a fresh `Log` (leaked: tests are short).
pub fn callbacks() -> (Box<fmi2CallbackFunctions>, &'static Log) {
    let log: &'static Log = Box::leak(Box::new(Mutex::new(Vec::new())));
    let mut cb = Box::new(fmi2CallbackFunctions {
        logger: collect,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    });
    proxy(&mut cb);
    (cb, log)
}

/// Put fmi-rs's variadic C logger proxy in front of `cb.logger`.
pub fn proxy(cb: &mut fmi2CallbackFunctions) {
    static PROXY: Mutex<()> = Mutex::new(());
    let _guard = PROXY.lock().unwrap();
    // SAFETY: cb is a valid, exclusively borrowed fmi2CallbackFunctions; the proxy's global
    // is only written under the lock, always with the same function.
    unsafe { add_logger_proxy(cb) };
}

pub fn messages(log: &Log) -> Vec<String> {
    log.lock()
        .unwrap()
        .iter()
        .map(|m| m.message.clone())
        .collect()
}

pub fn has(log: &Log, needle: &str) -> bool {
    log.lock()
        .unwrap()
        .iter()
        .any(|m| m.message.contains(needle))
}

/// Assert that a message containing `needle` was logged (the messages listed when not).
#[track_caller]
pub fn assert_logged(log: &Log, needle: &str) {
    assert!(
        has(log, needle),
        "{needle:?} not logged in {:?}",
        messages(log)
    );
}

/// The first message logged whose text satisfies `pred`.
pub fn first(log: &Log, pred: impl Fn(&str) -> bool) -> Option<Msg> {
    log.lock()
        .unwrap()
        .iter()
        .find(|m| pred(&m.message))
        .cloned()
}

pub fn clear(log: &Log) {
    log.lock().unwrap().clear();
}

// ------------------------------------------------------------------ instance wrapper

/// An instance, freed on drop.
pub struct Inst {
    pub c: fmi2Component,
    pub log: &'static Log,
    _cb: Box<fmi2CallbackFunctions>,
}

// SAFETY: an FMI instance may be used from another thread as long as calls do not overlap;
// the tests move an `Inst` into one thread and use it only there.
unsafe impl Send for Inst {}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// Instantiate with the given type, GUID, resource location and logging switch.
pub fn try_instantiate(
    name: &str,
    ty: i32,
    guid: &str,
    location: Option<&str>,
    logging_on: bool,
) -> (Option<Inst>, &'static Log) {
    let api = api();
    let (cb, log) = callbacks();
    let name = cstr(name);
    let guid = cstr(guid);
    let loc = location.map(cstr);
    // SAFETY: valid strings and callbacks that outlive the call
    let c = unsafe {
        (api.fmi2Instantiate)(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            loc.as_ref().map_or(std::ptr::null(), |l| l.as_ptr()),
            &*cb as *const fmi2CallbackFunctions as *const c_void,
            fmi2False,
            logging_on as i32,
        )
    };
    let inst = (!c.is_null()).then_some(Inst { c, log, _cb: cb });
    (inst, log)
}

pub fn instantiate(ty: i32) -> Inst {
    try_instantiate("osc", ty, GUID, Some("file:///tmp/resources"), false)
        .0
        .expect("instantiate")
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: c was returned by fmi2Instantiate and is freed once
        unsafe { (api().fmi2FreeInstance)(self.c) }
    }
}

impl Inst {
    /// `state` of this instance serialized (fmi2SerializedFMUstateSize,
    /// fmi2SerializeFMUstate), with its magic number checked.
    pub fn serialized(&self, state: fmi2FMUstate) -> Vec<u8> {
        let api = api();
        let mut size = 0usize;
        // SAFETY: live instance, a state of it, valid pointers
        unsafe {
            assert_eq!(
                (api.fmi2SerializedFMUstateSize)(self.c, state, &mut size),
                fmi2Status::Ok
            );
        }
        let mut bytes = vec![0u8; size];
        // SAFETY: buffer of `size` bytes
        unsafe {
            assert_eq!(
                (api.fmi2SerializeFMUstate)(self.c, state, bytes.as_mut_ptr(), size),
                fmi2Status::Ok
            );
        }
        assert_eq!(&bytes[..8], b"FMI2FMUS");
        bytes
    }
    pub fn setup(&self, start: f64) -> fmi2Status {
        // SAFETY: live instance
        unsafe { (api().fmi2SetupExperiment)(self.c, fmi2False, 0.0, start, fmi2False, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        // SAFETY: live instance
        unsafe { (api().fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: live instance
        unsafe { (api().fmi2ExitInitializationMode)(self.c) }
    }
    /// setup(0), enter and exit initialization, all OK.
    pub fn init(&self) {
        assert_eq!(self.setup(0.0), fmi2Status::Ok);
        assert_eq!(self.enter_init(), fmi2Status::Ok);
        assert_eq!(self.exit_init(), fmi2Status::Ok, "{:?}", messages(self.log));
    }
    pub fn get_real(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements
        let s = unsafe { (api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, fmi2Status::Ok, "{:?}", messages(self.log));
        v[0]
    }
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        // SAFETY: arrays of vrs.len() elements
        unsafe { (api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_integer(&self, vr: u32) -> (fmi2Status, i32) {
        let mut v = -99;
        // SAFETY: one element
        let s = unsafe { (api().fmi2GetInteger)(self.c, &vr, 1, &mut v) };
        (s, v)
    }
    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        // SAFETY: one element
        unsafe { (api().fmi2SetInteger)(self.c, &vr, 1, &value) }
    }
    pub fn set_boolean(&self, vr: u32, value: bool) -> fmi2Status {
        let v = value as i32;
        // SAFETY: one element
        unsafe { (api().fmi2SetBoolean)(self.c, &vr, 1, &v) }
    }
    pub fn get_boolean(&self, vr: u32) -> (fmi2Status, i32) {
        let mut v = -1;
        // SAFETY: one element
        let s = unsafe { (api().fmi2GetBoolean)(self.c, &vr, 1, &mut v) };
        (s, v)
    }
    pub fn get_string(&self, vr: u32) -> (fmi2Status, String) {
        let mut p: fmi2String = std::ptr::null();
        // SAFETY: one element
        let s = unsafe { (api().fmi2GetString)(self.c, &vr, 1, &mut p) };
        let v = if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU returns a NUL-terminated string valid until the next call
            unsafe { CStr::from_ptr(p as *const c_char) }
                .to_string_lossy()
                .into_owned()
        };
        (s, v)
    }
    pub fn set_string(&self, vr: u32, value: &str) -> fmi2Status {
        let c = cstr(value);
        let p = c.as_ptr();
        // SAFETY: one element
        unsafe { (api().fmi2SetString)(self.c, &vr, 1, &p) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance
        unsafe { (api().fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    /// fmi2SetContinuousStates of `x`.
    pub fn set_states(&self, x: &[f64]) -> fmi2Status {
        // SAFETY: an array of x.len() elements
        unsafe { (api().fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    /// fmi2GetDerivatives into `dx`.
    pub fn derivatives(&self, dx: &mut [f64]) -> fmi2Status {
        // SAFETY: an array of dx.len() elements
        unsafe { (api().fmi2GetDerivatives)(self.c, dx.as_mut_ptr(), dx.len()) }
    }
    pub fn debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let cs: Vec<CString> = categories.iter().map(|c| cstr(c)).collect();
        let ps: Vec<fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: array of categories.len() strings
        unsafe { (api().fmi2SetDebugLogging)(self.c, on as i32, ps.len(), ps.as_ptr()) }
    }
}

/// The resources of the FMUs packed for the repository's scenario `robot` (what `cdpr pack
/// --scenario scenarios/ROBOT.toml --name NAME` writes), in a scratch folder; its file:// URI.
pub fn packed_resources(robot: &str, name: &str) -> (std::path::PathBuf, String) {
    let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fuzz-states")
        .join(name)
        .join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    let read = |p: std::path::PathBuf| std::fs::read_to_string(&p).unwrap();
    for (file, text) in [
        ("fmu.toml", format!("name = \"{name}\"\n")),
        (
            "robot.toml",
            read(repo.join(format!("robots/{robot}.toml"))),
        ),
        (
            "nominal.toml",
            read(repo.join(format!("robots/{robot}-nominal.toml"))),
        ),
        (
            "scenario.toml",
            read(repo.join(format!("scenarios/{robot}.toml"))),
        ),
    ] {
        std::fs::write(dir.join(file), text).unwrap();
    }
    let uri = format!("file://{}", dir.canonicalize().unwrap().display());
    (dir, uri)
}
