//! The FMI 3.0 C API of the three adapters, loaded with dlopen like any importer: every
//! function of fmi3Functions.h is exported; an array value reference reads the FMI 2.0
//! elements of the same binary; the controller's samples are time events (event mode,
//! early return); the plant's Model Exchange functions give the FMI 2.0 numbers; the FMU
//! state round-trips; what is not provided is fmi3Error (NULL for Scheduled Execution)
//! with a log, never a crash.
#![allow(non_snake_case, clippy::unwrap_used)]

#[path = "../../fmi2/tests/common/cargo.rs"]
mod cargo;

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::{Mutex, OnceLock};

type Inst = *mut c_void;
type S = i32;
const OK: S = 0;
const ERROR: S = 3;
const FATAL: S = 4;

/// The adapters' cdylibs, built once in the profile of this test.
fn library(stem: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        cargo::cargo_build(&[
            "-p",
            "cdpr-fmu-plant",
            "-p",
            "cdpr-fmu-controller",
            "-p",
            "cdpr-fmu-reference",
        ])
    });
    cargo::library_in(dir, stem)
}

/// The FMI 3.0 standard's functions (fmi3Functions.h).
const FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// One loaded FMU library and its committed descriptions.
struct Fmu {
    lib: libloading::Library,
    xml3: String,
    xml2: String,
}

type Logger = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);
type Str = *const c_char;
/// fmi3InstantiateCoSimulation.
type InstantiateCs = unsafe extern "C" fn(
    Str,
    Str,
    Str,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<Logger>,
    *const c_void,
) -> Inst;
/// fmi3InstantiateModelExchange.
type InstantiateMe =
    unsafe extern "C" fn(Str, Str, Str, bool, bool, *mut c_void, Option<Logger>) -> Inst;

/// The logger: appends each message to the `Mutex<Vec<String>>` behind `env`.
unsafe extern "C" fn log(env: *mut c_void, _status: i32, _cat: *const c_char, msg: *const c_char) {
    // SAFETY: `env` is the test's log, alive while its instances are; `msg` a C string.
    let (log, msg) = unsafe { (&*(env as *const Mutex<Vec<String>>), CStr::from_ptr(msg)) };
    log.lock().unwrap().push(msg.to_string_lossy().into_owned());
}

impl Fmu {
    fn load(stem: &str, folder: &str, model: &str) -> Self {
        // SAFETY: a cdylib of this workspace.
        let lib = unsafe { libloading::Library::new(library(stem)) }.unwrap();
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join(folder);
        let read = |f: String| std::fs::read_to_string(dir.join(f)).unwrap();
        Fmu {
            lib,
            xml3: read(format!("{model}.fmi3.xml")),
            xml2: read(format!("{model}.xml")),
        }
    }

    fn sym<T: Copy>(&self, name: &str) -> T {
        // SAFETY: the caller names the symbol with its fmi3Functions.h signature.
        *unsafe { self.lib.get::<T>(name.as_bytes()) }.unwrap()
    }

    /// The value reference of the FMI 3.0 (`fmi3`) or FMI 2.0 variable `name`.
    fn vr(&self, name: &str, fmi3: bool) -> u32 {
        let xml = if fmi3 { &self.xml3 } else { &self.xml2 };
        let at = xml
            .find(&format!("name=\"{name}\" valueReference=\""))
            .unwrap();
        let rest = &xml[at + name.len() + 24..];
        rest[..rest.find('"').unwrap()].parse().unwrap()
    }

    fn token(&self) -> CString {
        let at = self.xml3.find("instantiationToken=\"").unwrap() + 20;
        let rest = &self.xml3[at..];
        CString::new(&rest[..rest.find('"').unwrap()]).unwrap()
    }

    fn instantiate_cs(&self, log: &Mutex<Vec<String>>, event_mode: bool, early: bool) -> Inst {
        self.instantiate_with(log, &self.token(), Some((event_mode, early)))
    }

    fn instantiate_me(&self, log: &Mutex<Vec<String>>) -> Inst {
        self.instantiate_with(log, &self.token(), None)
    }

    /// fmi3InstantiateCoSimulation with `cs` = (eventModeUsed, earlyReturnAllowed), else
    /// fmi3InstantiateModelExchange, with the instantiation token `token`.
    fn instantiate_with(
        &self,
        log: &Mutex<Vec<String>>,
        token: &CStr,
        cs: Option<(bool, bool)>,
    ) -> Inst {
        let env = log as *const Mutex<Vec<String>> as *mut c_void;
        let (name, token, null) = (c"test".as_ptr(), token.as_ptr(), ptr::null());
        match cs {
            Some((event_mode, early)) => {
                let f: InstantiateCs = self.sym("fmi3InstantiateCoSimulation");
                // SAFETY: valid strings, a logger with its signature, `log` outlives the
                // instance.
                unsafe {
                    f(
                        name,
                        token,
                        null,
                        false,
                        false,
                        event_mode,
                        early,
                        ptr::null(),
                        0,
                        env,
                        Some(log_fn()),
                        ptr::null(),
                    )
                }
            }
            None => {
                let f: InstantiateMe = self.sym("fmi3InstantiateModelExchange");
                // SAFETY: as above.
                unsafe { f(name, token, null, false, false, env, Some(log_fn())) }
            }
        }
    }

    fn call(&self, name: &str, c: Inst) -> S {
        let f: unsafe extern "C" fn(Inst) -> S = self.sym(name);
        // SAFETY: a live instance.
        unsafe { f(c) }
    }

    fn init(&self, c: Inst) {
        let f: unsafe extern "C" fn(Inst, bool, f64, f64, bool, f64) -> S =
            self.sym("fmi3EnterInitializationMode");
        // SAFETY: a live instance.
        assert_eq!(unsafe { f(c, false, 0.0, 0.0, false, 0.0) }, OK);
        assert_eq!(self.call("fmi3ExitInitializationMode", c), OK);
    }

    fn get_f64(&self, c: Inst, vrs: &[u32], n: usize) -> (S, Vec<f64>) {
        let f: unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> S =
            self.sym("fmi3GetFloat64");
        let mut v = vec![0.0; n];
        // SAFETY: `vrs` and `v` hold what is passed.
        let s = unsafe { f(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
        (s, v)
    }

    fn do_step(&self, c: Inst, t: f64, h: f64) -> (S, bool, bool, f64) {
        type F = unsafe extern "C" fn(
            Inst,
            f64,
            f64,
            bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> S;
        let f: F = self.sym("fmi3DoStep");
        let (mut event, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: out-arguments alive for the call.
        let s = unsafe { f(c, t, h, true, &mut event, &mut term, &mut early, &mut last) };
        assert!(!term);
        (s, event, early, last)
    }

    fn update(&self, c: Inst) -> (S, bool, f64) {
        type F = unsafe extern "C" fn(
            Inst,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> S;
        let f: F = self.sym("fmi3UpdateDiscreteStates");
        let (mut a, mut b, mut c2, mut d, mut defined, mut next) =
            (false, false, false, false, false, 0.0);
        // SAFETY: out-arguments alive for the call.
        let s = unsafe { f(c, &mut a, &mut b, &mut c2, &mut d, &mut defined, &mut next) };
        (s, defined, next)
    }

    fn free(&self, c: Inst) {
        let f: unsafe extern "C" fn(Inst) = self.sym("fmi3FreeInstance");
        // SAFETY: a live instance, not used afterwards.
        unsafe { f(c) }
    }
}

fn log_fn() -> Logger {
    log
}

fn logged(log: &Mutex<Vec<String>>, part: &str) -> bool {
    log.lock().unwrap().iter().any(|m| m.contains(part))
}

fn controller() -> Fmu {
    Fmu::load("cdpr_fmu_controller", "controller", "CdprController")
}

fn plant() -> Fmu {
    Fmu::load("cdpr_fmu_plant", "plant", "CdprPlant")
}

/// This crate's example FMU (examples/ticker.rs), built in the profile of this test, with
/// the FMI 3.0 description it exports.
fn ticker() -> Fmu {
    let dir = cargo::cargo_build(&["-p", "fmi3-export", "--example", "ticker"]);
    let path = cargo::library_in(&dir.join("examples"), "ticker");
    let xml3 = fmi3_export::read_library(&path, None).unwrap();
    // SAFETY: the example cdylib of this crate.
    let lib = unsafe { libloading::Library::new(&path) }.unwrap();
    Fmu {
        lib,
        xml3,
        xml2: String::new(),
    }
}

/// The child of [`a_panic_in_the_fmi3_layer_is_logged_not_printed_to_stderr`]: the
/// example's next_event_time panics on purpose (does nothing unless run as that child).
#[test]
fn panic_child() {
    if std::env::var_os("FMI3_PANIC_CHILD").is_none() {
        return;
    }
    let fmu = ticker();
    let log = Mutex::new(Vec::new());
    let c = fmu.instantiate_cs(&log, true, false);
    assert!(!c.is_null(), "{:?}", log.lock().unwrap());
    let set: unsafe extern "C" fn(Inst, *const u32, usize, *const bool, usize) -> S =
        fmu.sym("fmi3SetBoolean");
    let vr = fmu.vr("panic_on_event", true);
    // SAFETY: a live instance, one value reference and one value.
    assert_eq!(unsafe { set(c, &vr, 1, &true, 1) }, OK);
    fmu.init(c);
    assert_eq!(fmu.update(c).0, FATAL);
    assert!(
        logged(
            &log,
            "fmi3UpdateDiscreteStates: panic in the FMI 3.0 layer: deliberate test panic in next_event_time at t = 0"
        ),
        "{:?}",
        log.lock().unwrap()
    );
    // the instance is in the Fatal state: every call but fmi3FreeInstance is refused, those
    // the FMI 3.0 layer answers itself (the time, value reference 0) and the one that would
    // reach the model again included
    assert_eq!(fmu.get_f64(c, &[0], 1).0, ERROR);
    assert_eq!(fmu.update(c).0, ERROR);
    assert_eq!(fmu.do_step(c, 0.0, 0.1).0, ERROR);
    assert!(
        logged(&log, "fmi3GetFloat64: not allowed in state Fatal"),
        "{:?}",
        log.lock().unwrap()
    );
    fmu.free(c);
    eprintln!("child done");
}

/// A panic inside the FMI 3.0 layer (here in the model's next_event_time, which the layer
/// calls itself) is logged through the importer's logger with its message and returns
/// fmi3Fatal; it is not printed to the host's stderr (Rust's default panic hook printed
/// "thread ... panicked at ...").
#[test]
fn a_panic_in_the_fmi3_layer_is_logged_not_printed_to_stderr() {
    cargo::assert_panic_child_quiet("FMI3_PANIC_CHILD");
}

#[test]
fn every_fmi3_function_is_exported_by_the_three_fmus() {
    for (stem, folder, model) in [
        ("cdpr_fmu_plant", "plant", "CdprPlant"),
        ("cdpr_fmu_controller", "controller", "CdprController"),
        ("cdpr_fmu_reference", "reference", "CdprReference"),
    ] {
        let fmu = Fmu::load(stem, folder, model);
        for name in FUNCTIONS {
            // SAFETY: only the address is taken.
            let s = unsafe { fmu.lib.get::<*const c_void>(name.as_bytes()) };
            assert!(s.is_ok(), "{stem} lacks {name}");
        }
        let v: unsafe extern "C" fn() -> *const c_char = fmu.sym("fmi3GetVersion");
        // SAFETY: a static string.
        assert_eq!(unsafe { CStr::from_ptr(v()) }.to_str().unwrap(), "3.0");
    }
}

#[test]
fn the_controller_samples_are_time_events_and_its_arrays_its_fmi2_elements() {
    let fmu = controller();
    let log = Mutex::new(Vec::new());
    let c = fmu.instantiate_cs(&log, true, true);
    assert!(!c.is_null(), "{:?}", log.lock().unwrap());
    fmu.init(c);
    // in Event Mode after initialization: no step; the next event is the next sample
    assert_eq!(fmu.do_step(c, 0.0, 1e-3).0, ERROR);
    assert!(logged(&log, "fmi3DoStep: the instance is in Event Mode"));
    assert_eq!(fmu.update(c), (OK, true, 1e-3));
    assert_eq!(fmu.call("fmi3EnterStepMode", c), OK);
    assert_eq!(fmu.call("fmi3EnterStepMode", c), ERROR);
    // a step over 2.5 samples returns early at the first one
    assert_eq!(fmu.do_step(c, 0.0, 2.5e-3), (OK, true, true, 1e-3));
    assert_eq!(fmu.call("fmi3EnterEventMode", c), OK);
    assert_eq!(fmu.update(c), (OK, true, 2e-3));
    // one value reference, 8 values: the FMI 2.0 tension[1..8] of an instance of the same
    // binary stepped the same way (FMI 2.0 Co-Simulation: the sample at 0 then at 1 ms)
    let (s, t3) = fmu.get_f64(c, &[fmu.vr("tension", true)], 8);
    assert_eq!(s, OK);
    let (s, _) = fmu.get_f64(c, &[fmu.vr("tension", true)], 7);
    assert_eq!(s, ERROR);
    assert!(logged(
        &log,
        "nValues = 7, but the value references have 8 elements"
    ));
    let t2 = fmi2_tensions(&fmu, 1e-3);
    assert_eq!(t3, t2);
    assert!(t3.iter().all(|t| t.is_finite() && *t > 0.0), "{t3:?}");
    fmu.free(c);
    // without event mode: Event Mode functions are refused, the step is whole
    let c = fmu.instantiate_cs(&log, false, false);
    fmu.init(c);
    assert_eq!(fmu.call("fmi3EnterEventMode", c), ERROR);
    assert_eq!(fmu.do_step(c, 0.0, 2.5e-3), (OK, false, false, 2.5e-3));
    fmu.free(c);
}

/// What docs/fmu.md says of the FMU state and Event Mode, measured: a state holds the model
/// and the FMI 2.0 layer's state (time, samples), not the FMI 3.0 mode; fmi3SetFMUState
/// leaves the instance in the mode it is in.
#[test]
fn an_fmu_state_does_not_record_event_mode() {
    let fmu = controller();
    let log = Mutex::new(Vec::new());
    let c = fmu.instantiate_cs(&log, true, false);
    fmu.init(c);
    let get_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> S = fmu.sym("fmi3GetFMUState");
    let set_state: unsafe extern "C" fn(Inst, *mut c_void) -> S = fmu.sym("fmi3SetFMUState");
    let free_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> S = fmu.sym("fmi3FreeFMUState");
    let mut st = ptr::null_mut();
    // SAFETY: a live instance and an out-argument.
    assert_eq!(unsafe { get_state(c, &mut st) }, OK); // taken in Event Mode at t = 0
    assert_eq!(fmu.update(c), (OK, true, 1e-3));
    assert_eq!(fmu.call("fmi3EnterStepMode", c), OK);
    assert_eq!(fmu.do_step(c, 0.0, 1e-3), (OK, true, false, 1e-3));
    // restored in Step Mode: the time is 0 again, the mode stays Step Mode (a step from 0
    // is accepted, as it would not be in Event Mode)
    // SAFETY: the state of this instance.
    assert_eq!(unsafe { set_state(c, st) }, OK);
    assert_eq!(fmu.do_step(c, 0.0, 1e-3), (OK, true, false, 1e-3));
    // and restored in Event Mode it stays in Event Mode
    assert_eq!(fmu.call("fmi3EnterEventMode", c), OK);
    // SAFETY: as above.
    assert_eq!(unsafe { set_state(c, st) }, OK);
    assert_eq!(fmu.do_step(c, 0.0, 1e-3).0, ERROR);
    // SAFETY: as above; not used afterwards.
    assert_eq!(unsafe { free_state(c, &mut st) }, OK);
    fmu.free(c);
}

/// The controller's tensions through FMI 2.0 after one step of `h` from 0.
fn fmi2_tensions(fmu: &Fmu, h: f64) -> Vec<f64> {
    #[repr(C)]
    struct Callbacks {
        logger: *const c_void,
        alloc: *const c_void,
        free: *const c_void,
        step_finished: *const c_void,
        env: *mut c_void,
    }
    unsafe extern "C" fn silent() {}
    let cb = Callbacks {
        logger: silent as *const c_void,
        alloc: ptr::null(),
        free: ptr::null(),
        step_finished: ptr::null(),
        env: ptr::null_mut(),
    };
    type Inst2 = unsafe extern "C" fn(
        *const c_char,
        i32,
        *const c_char,
        *const c_char,
        *const Callbacks,
        i32,
        i32,
    ) -> Inst;
    let inst: Inst2 = fmu.sym("fmi2Instantiate");
    let guid = fmu.token();
    // SAFETY: valid arguments; the logger is never called (no error happens).
    let c = unsafe { inst(c"fmi2".as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    let setup: unsafe extern "C" fn(Inst, i32, f64, f64, i32, f64) -> S =
        fmu.sym("fmi2SetupExperiment");
    let step: unsafe extern "C" fn(Inst, f64, f64, i32) -> S = fmu.sym("fmi2DoStep");
    let get: unsafe extern "C" fn(Inst, *const u32, usize, *mut f64) -> S = fmu.sym("fmi2GetReal");
    let vrs: Vec<u32> = (1..=8)
        .map(|i| fmu.vr(&format!("tension[{i}]"), false))
        .collect();
    let mut t = vec![0.0; 8];
    // SAFETY: a live instance, arrays of the sizes passed.
    unsafe {
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmu.call("fmi2EnterInitializationMode", c), OK);
        assert_eq!(fmu.call("fmi2ExitInitializationMode", c), OK);
        assert_eq!(step(c, 0.0, h, 1), OK);
        assert_eq!(get(c, vrs.as_ptr(), 8, t.as_mut_ptr()), OK);
    }
    let free: unsafe extern "C" fn(Inst) = fmu.sym("fmi2FreeInstance");
    // SAFETY: not used afterwards.
    unsafe { free(c) };
    t
}

#[test]
fn the_plant_in_model_exchange_and_its_fmu_state() {
    let fmu = plant();
    let log = Mutex::new(Vec::new());
    let c = fmu.instantiate_me(&log);
    assert!(!c.is_null(), "{:?}", log.lock().unwrap());
    fmu.init(c);
    let number: unsafe extern "C" fn(Inst, *mut usize) -> S =
        fmu.sym("fmi3GetNumberOfContinuousStates");
    let mut nx = 0;
    // SAFETY: a live instance and an out-argument.
    assert_eq!(unsafe { number(c, &mut nx) }, OK);
    assert_eq!(nx, 12);
    let update = fmu.update(c);
    assert_eq!(update.0, OK);
    assert_eq!(fmu.call("fmi3EnterContinuousTimeMode", c), OK);
    let vector = |name: &str| {
        let f: unsafe extern "C" fn(Inst, *mut f64, usize) -> S = fmu.sym(name);
        let mut v = vec![0.0; nx];
        // SAFETY: `v` holds nx values.
        assert_eq!(unsafe { f(c, v.as_mut_ptr(), nx) }, OK, "{name}");
        v
    };
    let x = vector("fmi3GetContinuousStates");
    let dx = vector("fmi3GetContinuousStateDerivatives");
    assert!(dx.iter().all(|d| d.is_finite()));
    // the state moved by hand: the derivatives follow
    let set_time: unsafe extern "C" fn(Inst, f64) -> S = fmu.sym("fmi3SetTime");
    let set_x: unsafe extern "C" fn(Inst, *const f64, usize) -> S =
        fmu.sym("fmi3SetContinuousStates");
    let mut x2 = x.clone();
    x2[6] += 0.1; // a velocity
                  // SAFETY: a live instance, nx values.
    unsafe {
        assert_eq!(set_time(c, 0.01), OK);
        assert_eq!(set_x(c, x2.as_ptr(), nx), OK);
    }
    assert_eq!(vector("fmi3GetContinuousStates"), x2);
    assert_eq!(vector("fmi3GetContinuousStateDerivatives")[0], dx[0] + 0.1);
    // the FMU state: saved, serialized, restored
    let get_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> S = fmu.sym("fmi3GetFMUState");
    let set_state: unsafe extern "C" fn(Inst, *mut c_void) -> S = fmu.sym("fmi3SetFMUState");
    let free_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> S = fmu.sym("fmi3FreeFMUState");
    let size: unsafe extern "C" fn(Inst, *mut c_void, *mut usize) -> S =
        fmu.sym("fmi3SerializedFMUStateSize");
    let ser: unsafe extern "C" fn(Inst, *mut c_void, *mut u8, usize) -> S =
        fmu.sym("fmi3SerializeFMUState");
    let de: unsafe extern "C" fn(Inst, *const u8, usize, *mut *mut c_void) -> S =
        fmu.sym("fmi3DeserializeFMUState");
    let mut st = ptr::null_mut();
    let mut n = 0;
    // SAFETY: a live instance; the states are this instance's.
    unsafe {
        assert_eq!(get_state(c, &mut st), OK);
        assert_eq!(size(c, st, &mut n), OK);
        let mut bytes = vec![0u8; n];
        assert_eq!(ser(c, st, bytes.as_mut_ptr(), n), OK);
        assert_eq!(set_x(c, x.as_ptr(), nx), OK);
        let mut st2 = ptr::null_mut();
        assert_eq!(de(c, bytes.as_ptr(), n, &mut st2), OK);
        assert_eq!(set_state(c, st2), OK);
        assert_eq!(free_state(c, &mut st2), OK);
        assert_eq!(free_state(c, &mut st), OK);
    }
    assert_eq!(vector("fmi3GetContinuousStates"), x2);
    // Co-Simulation functions in Model Exchange are refused
    assert_eq!(fmu.call("fmi3EnterStepMode", c), ERROR);
    fmu.free(c);
}

#[test]
fn what_is_not_provided_is_an_error_with_a_log() {
    let fmu = plant();
    let log = Mutex::new(Vec::new());
    // the plant has no event mode in Co-Simulation
    assert!(fmu.instantiate_cs(&log, true, false).is_null());
    assert!(logged(
        &log,
        "eventModeUsed = true, but this FMU has no event mode"
    ));
    // Scheduled Execution: NULL
    type Sched = unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        *mut c_void,
        Option<Logger>,
        *const c_void,
        *const c_void,
        *const c_void,
    ) -> Inst;
    let sched: Sched = fmu.sym("fmi3InstantiateScheduledExecution");
    let env = &log as *const Mutex<Vec<String>> as *mut c_void;
    // SAFETY: valid arguments.
    let s = unsafe {
        sched(
            c"x".as_ptr(),
            fmu.token().as_ptr(),
            ptr::null(),
            false,
            false,
            env,
            Some(log_fn()),
            ptr::null(),
            ptr::null(),
            ptr::null(),
        )
    };
    assert!(s.is_null());
    assert!(logged(&log, "no ScheduledExecution interface"));
    let c = fmu.instantiate_cs(&log, false, false);
    fmu.init(c);
    assert_eq!(fmu.call("fmi3EnterConfigurationMode", c), ERROR);
    assert!(logged(&log, "fmi3EnterConfigurationMode: not provided"));
    assert_eq!(fmu.call("fmi3EvaluateDiscreteStates", c), ERROR);
    // a type no variable has: no value reference is fine, any other names the variable
    let f32s: unsafe extern "C" fn(Inst, *const u32, usize, *mut f32, usize) -> S =
        fmu.sym("fmi3GetFloat32");
    let tension = fmu.vr("tension", true);
    let mut v = [0f32; 8];
    // SAFETY: arrays of the sizes passed.
    unsafe {
        assert_eq!(f32s(c, ptr::null(), 0, ptr::null_mut(), 0), OK);
        assert_eq!(f32s(c, &tension, 1, v.as_mut_ptr(), 8), ERROR);
    }
    assert!(logged(
        &log,
        "value reference 2 is the Float64 variable 'tension', not a Float32"
    ));
    // the number of cables is a UInt64 that cannot be set
    let get_u64: unsafe extern "C" fn(Inst, *const u32, usize, *mut u64, usize) -> S =
        fmu.sym("fmi3GetUInt64");
    let set_u64: unsafe extern "C" fn(Inst, *const u32, usize, *const u64, usize) -> S =
        fmu.sym("fmi3SetUInt64");
    let mut m = 0u64;
    // SAFETY: one element each.
    unsafe {
        assert_eq!(get_u64(c, &1, 1, &mut m, 1), OK);
        assert_eq!(set_u64(c, &1, 1, &4, 1), ERROR);
    }
    assert_eq!(m, 8);
    assert!(logged(&log, "cannot be set"));
    // a non-finite input: refused by the shared layer, under the FMI 3.0 name
    let set_f64: unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> S =
        fmu.sym("fmi3SetFloat64");
    let nan = [f64::NAN; 8];
    // SAFETY: 8 values.
    assert_eq!(unsafe { set_f64(c, &tension, 1, nan.as_ptr(), 8) }, ERROR);
    assert!(logged(&log, "fmi3SetFloat64"), "{:?}", log.lock().unwrap());
    // a NULL or foreign instance is an error, not a crash
    assert_eq!(fmu.call("fmi3Terminate", ptr::null_mut()), ERROR);
    let mut junk = [0u64; 8];
    assert_eq!(fmu.call("fmi3Terminate", junk.as_mut_ptr().cast()), ERROR);
    // a wrong token
    let w = fmu.instantiate_with(&log, c"{nope}", Some((false, false)));
    assert!(w.is_null());
    assert!(
        logged(&log, "wrong GUID '{nope}'"),
        "{:?}",
        log.lock().unwrap()
    );
    assert_eq!(fmu.call("fmi3Terminate", c), OK);
    fmu.free(c);
}
