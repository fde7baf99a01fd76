//! The export layer driven through the real C API of the example FMU (examples/oscillator.rs),
//! loaded with dlopen like any importer would.

mod common;

use std::ffi::{c_void, CStr};
use std::ptr;

use common::oscillator::analytic_x;
use common::*;
use fmi_rs::fmi2::types::*;

#[test]
fn version_platform_and_every_symbol() {
    let api = api();
    // SAFETY: static strings
    unsafe {
        assert_eq!(
            CStr::from_ptr((api.fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr((api.fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
    // `api()` resolved all 44 fmi2 functions; check the count of the list matches FMI 2.0
    let lib = &api.lib;
    let names = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2EnterEventMode",
        "fmi2NewDiscreteStates",
        "fmi2EnterContinuousTimeMode",
        "fmi2CompletedIntegratorStep",
        "fmi2SetTime",
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2GetEventIndicators",
        "fmi2GetContinuousStates",
        "fmi2GetNominalsOfContinuousStates",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    assert_eq!(names.len(), 44);
    for n in names {
        // SAFETY: only the address is taken
        let sym = unsafe { lib.get::<*const c_void>(n.as_bytes()) };
        assert!(sym.is_ok(), "{n} not exported");
    }
}

#[test]
fn instantiate_checks_guid_type_and_callbacks() {
    // wrong GUID containing printf directives: NULL, and the log shows them literally
    // (the message is passed as the argument of "%s")
    let (inst, log) = try_instantiate("a", CS, "{%s%n%d#}", None, false);
    assert!(inst.is_none());
    assert!(has(log, "wrong GUID '{%s%n%d#}'"), "{:?}", messages(log));
    assert!(has(log, GUID));
    let m = log.lock().unwrap()[0].clone();
    assert_eq!(m.status, fmi2Status::Error);
    assert_eq!(m.category, "logStatusError");
    assert_eq!(m.instance, "a");

    let (inst, log) = try_instantiate("b", 7, GUID, None, false);
    assert!(inst.is_none());
    assert!(has(log, "invalid fmuType 7"), "{:?}", messages(log));
    let (inst, log) = try_instantiate("", CS, GUID, None, false);
    assert!(inst.is_none());
    assert!(has(log, "instanceName is NULL or empty"));

    // both interfaces are provided by the example
    assert!(try_instantiate("me", ME, GUID, None, false).0.is_some());
    assert!(try_instantiate("cs", CS, GUID, Some(""), false).0.is_some());

    let api = api();
    let name = cstr("n");
    let guid = cstr(GUID);
    // fmi2Instantiate of "n" in Co-Simulation with the fmuGUID `guid` and the callbacks `cb`
    let raw = |guid: *const std::ffi::c_char, cb: *const c_void| {
        // SAFETY: deliberately invalid arguments the layer must reject: `guid` NULL or a C
        // string, `cb` NULL or pointing to an fmi2CallbackFunctions-sized struct
        unsafe { (api.fmi2Instantiate)(name.as_ptr(), CS, guid, ptr::null(), cb, 0, 0) }
    };
    // NULL callbacks: NULL, no crash
    assert!(raw(guid.as_ptr(), ptr::null()).is_null());
    // NULL logger inside the callbacks: NULL, no crash
    #[repr(C)]
    struct NullLogger {
        logger: *const c_void,
        alloc: *const c_void,
        free: *const c_void,
        step: *const c_void,
        env: *const c_void,
    }
    let cb = NullLogger {
        logger: ptr::null(),
        alloc: ptr::null(),
        free: ptr::null(),
        step: ptr::null(),
        env: ptr::null(),
    };
    assert!(raw(guid.as_ptr(), &cb as *const NullLogger as *const c_void).is_null());
    // NULL GUID
    let (cb2, log) = callbacks();
    assert!(raw(ptr::null(), &*cb2 as *const _ as *const c_void).is_null());
    assert!(has(log, "fmuGUID is NULL"));
}

#[test]
fn resource_location_is_decoded_or_warned() {
    let (inst, log) = try_instantiate(
        "r",
        CS,
        GUID,
        Some("file://localhost/tmp/with%20space/resources"),
        true,
    );
    assert!(inst.is_some());
    assert!(
        has(log, "resources in /tmp/with space/resources"),
        "{:?}",
        messages(log)
    );
    let (inst, log) = try_instantiate("r", CS, GUID, Some("http://example.org/r"), false);
    assert!(inst.is_some(), "an unusable location is only a warning");
    // warnings are not delivered when logging is off
    assert!(messages(log).is_empty(), "{:?}", messages(log));
    let (inst, log) = try_instantiate("r", CS, GUID, Some("http://example.org/r"), true);
    assert!(inst.is_some());
    let warn = first(log, |m| m.contains("ignored"));
    assert_eq!(warn.expect("warning").status, fmi2Status::Warning);
}

#[test]
fn illegal_call_sequence_is_an_error_with_a_log_and_no_effect() {
    let i = instantiate(CS);
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Error);
    assert_logged(i.log, "fmi2DoStep: not allowed in state Instantiated");
    // errors are delivered although logging is off
    assert_eq!(i.log.lock().unwrap()[0].status, fmi2Status::Error);
    assert_eq!(i.exit_init(), fmi2Status::Error);
    assert!(has(
        i.log,
        "fmi2ExitInitializationMode: not allowed in state Instantiated"
    ));
    let (s, _) = i.get_real(&[X]);
    assert_eq!(s, fmi2Status::Error);
    assert!(has(i.log, "fmi2GetReal: not allowed in state Instantiated"));
    // ME function on a CS instance
    // SAFETY: live instance
    let s = unsafe { (api().fmi2SetTime)(i.c, 1.0) };
    assert_eq!(s, fmi2Status::Error);
    assert!(has(
        i.log,
        "fmi2SetTime: not allowed for a Co-Simulation instance"
    ));
    // the rejected calls had no effect: the normal sequence still works
    i.init();
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Ok);
    assert_eq!(i.enter_init(), fmi2Status::Error);
    assert!(has(
        i.log,
        "fmi2EnterInitializationMode: not allowed in state StepComplete"
    ));
    // SAFETY: live instance
    assert_eq!(unsafe { (api().fmi2Terminate)(i.c) }, fmi2Status::Ok);
    assert_eq!(i.do_step(0.1, 0.1), fmi2Status::Error);
    assert!(has(i.log, "fmi2DoStep: not allowed in state Terminated"));
    // NULL component: error, no crash
    // SAFETY: NULL is rejected by the layer
    assert_eq!(
        unsafe { (api().fmi2DoStep)(ptr::null_mut(), 0.0, 0.1, 0) },
        fmi2Status::Error
    );
}

#[test]
fn non_finite_set_real_is_rejected_and_nothing_changes() {
    let i = instantiate(CS);
    assert_eq!(i.set_real(&[F, M], &[2.5, f64::NAN]), fmi2Status::Error);
    assert_logged(
        i.log,
        "value NaN for variable 'm' (vr 6) is not finite; nothing was set",
    );
    assert_eq!(i.set_real(&[F], &[f64::INFINITY]), fmi2Status::Error);
    assert!(has(i.log, "value inf for variable 'F' (vr 5)"));
    i.init();
    assert_eq!(
        i.real(F),
        0.0,
        "the valid first element of the rejected array was not applied"
    );
    assert_eq!(i.real(M), 1.0);
    assert_eq!(i.set_real(&[F], &[f64::NEG_INFINITY]), fmi2Status::Error);
    assert_eq!(i.real(F), 0.0);
    assert_eq!(i.set_real(&[F], &[3.0]), fmi2Status::Ok);
    assert_eq!(i.real(F), 3.0);
}

#[test]
fn set_rules_and_value_references() {
    let i = instantiate(CS);
    // before initialization: parameters, inputs and exact states are settable
    assert_eq!(
        i.set_real(&[M, K, F, X, V], &[2.0, 8.0, 0.0, 0.5, 0.0]),
        fmi2Status::Ok
    );
    // an output computed by the model is never settable
    assert_eq!(i.set_real(&[ENERGY], &[1.0]), fmi2Status::Error);
    assert_logged(i.log, "variable 'energy' (vr 9, causality output");
    // the independent variable neither
    assert_eq!(i.set_real(&[TIME], &[1.0]), fmi2Status::Error);
    assert!(has(i.log, "variable 'time' (vr 0, causality independent"));
    let (s, _) = i.get_integer(STEPS);
    assert_eq!(s, fmi2Status::Error);
    i.init();
    assert_eq!(i.real(M), 2.0);
    assert_eq!(i.real(X), 0.5);
    // after initialization: a fixed parameter is not settable, a tunable one is
    assert_eq!(i.set_real(&[M], &[3.0]), fmi2Status::Error);
    assert!(has(i.log, "variable 'm' (vr 6, causality parameter, variability fixed) cannot be set in state StepComplete"));
    assert_eq!(i.set_real(&[C], &[0.1]), fmi2Status::Ok);
    assert_eq!(i.set_real(&[X], &[0.0]), fmi2Status::Error);
    assert_eq!(i.real(X), 0.5);
    // a model-level rejection (c < 0) is a Discard, the value is kept
    assert_eq!(i.set_real(&[C], &[-1.0]), fmi2Status::Discard);
    assert_eq!(i.real(C), 0.1);
    // unknown value reference and wrong type class, with vr and name in the log
    let (s, _) = i.get_real(&[X, 99]);
    assert_eq!(s, fmi2Status::Error);
    assert_logged(i.log, "fmi2GetReal: unknown value reference 99");
    let (s, _) = i.get_integer(LABEL + 7);
    assert_eq!(s, fmi2Status::Error);
    assert_logged(
        i.log,
        "value reference 7 is the Real variable 'k', not an Integer",
    );
    // enumeration values must be items
    let (s, v) = i.get_integer(INTEGRATOR);
    assert_eq!((s, v), (fmi2Status::Ok, 1));
    assert_eq!(
        i.set_integer(INTEGRATOR, 2),
        fmi2Status::Error,
        "fixed after init"
    );
    // time is answered by the layer
    assert_eq!(i.do_step(0.0, 0.25), fmi2Status::Ok);
    assert_eq!(i.real(TIME), 0.25);
    // NULL arrays
    // SAFETY: deliberately NULL value array with nvr = 1
    let s = unsafe { (api().fmi2GetReal)(i.c, &X, 1, ptr::null_mut()) };
    assert_eq!(s, fmi2Status::Error);
    assert!(has(
        i.log,
        "fmi2GetReal: argument value is NULL but its length is 1"
    ));
    // SAFETY: NULL arrays with nvr = 0 are fine
    let s = unsafe { (api().fmi2GetReal)(i.c, ptr::null(), 0, ptr::null_mut()) };
    assert_eq!(s, fmi2Status::Ok);
}

#[test]
fn enumeration_boolean_and_string_variables() {
    let i = instantiate(CS);
    assert_eq!(i.set_integer(INTEGRATOR, 3), fmi2Status::Error);
    assert_logged(
        i.log,
        "value 3 for variable 'integrator' (vr 1) is no item of enumeration 'Integrator'",
    );
    assert_eq!(i.set_integer(INTEGRATOR, 2), fmi2Status::Ok);
    assert_eq!(i.set_string(LABEL, "a%sb#c"), fmi2Status::Ok);
    i.init();
    assert_eq!(i.get_integer(INTEGRATOR), (fmi2Status::Ok, 2));
    assert_eq!(i.get_string(LABEL), (fmi2Status::Ok, "a%sb#c".to_string()));
    assert_eq!(i.get_boolean(PANIC), (fmi2Status::Ok, fmi2False));
    // explicit Euler differs from RK4
    assert_eq!(i.do_step(0.0, 1.0), fmi2Status::Ok);
    assert!((i.real(X) - analytic_x(1.0)).abs() > 1e-5);
    assert_eq!(i.get_integer(STEPS), (fmi2Status::Ok, 1000));
}

#[test]
fn co_simulation_matches_the_analytic_solution() {
    let i = instantiate(CS);
    i.init();
    let h = 0.01;
    let mut worst = 0.0f64;
    for k in 0..500 {
        let t = k as f64 * h;
        assert_eq!(i.do_step(t, h), fmi2Status::Ok);
        worst = worst.max((i.real(X) - analytic_x(t + h)).abs());
    }
    assert!(worst < 1e-9, "max error {worst}");
    let mut t = f64::NAN;
    // SAFETY: live instance, valid out pointer
    let s = unsafe { (api().fmi2GetRealStatus)(i.c, 2, &mut t) };
    assert_eq!(s, fmi2Status::Ok);
    assert!((t - 5.0).abs() < 1e-12);
}

#[test]
fn do_step_checks_time_and_step_size() {
    let i = instantiate(CS);
    assert_eq!(i.setup(1.5), fmi2Status::Ok);
    assert_eq!(i.enter_init(), fmi2Status::Ok);
    assert_eq!(i.exit_init(), fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Error);
    assert_logged(
        i.log,
        "fmi2DoStep: currentCommunicationPoint does not match the FMU time: expected 1.5, got 0",
    );
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(i.do_step(1.5, h), fmi2Status::Error);
    }
    assert!(has(
        i.log,
        "communicationStepSize must be finite and > 0, got NaN"
    ));
    // within the relative tolerance
    assert_eq!(i.do_step(1.5 + 1e-12, 0.1), fmi2Status::Ok);
    assert_eq!(i.real(TIME), 1.5 + 1e-12 + 0.1);
    let x = i.real(X);
    assert_eq!(i.do_step(1.6 + 1e-8, 0.1), fmi2Status::Error);
    assert_eq!(i.real(X), x, "a rejected step changes nothing");
}

#[test]
fn status_functions() {
    let i = instantiate(CS);
    i.init();
    let api = api();
    let mut st = fmi2Status::Ok;
    let mut b = 7;
    let mut n = 0;
    let mut s: fmi2String = ptr::null();
    // SAFETY: live instance and valid out pointers
    unsafe {
        assert_eq!((api.fmi2GetBooleanStatus)(i.c, 3, &mut b), fmi2Status::Ok);
        assert_eq!(b, fmi2False);
        assert_eq!((api.fmi2GetStatus)(i.c, 0, &mut st), fmi2Status::Discard);
        assert_eq!(
            (api.fmi2GetIntegerStatus)(i.c, 2, &mut n),
            fmi2Status::Discard
        );
        assert_eq!(
            (api.fmi2GetStringStatus)(i.c, 1, &mut s),
            fmi2Status::Discard
        );
        assert_eq!(
            (api.fmi2GetRealStatus)(i.c, 42, &mut 0.0),
            fmi2Status::Error
        );
        assert_eq!(
            (api.fmi2GetBooleanStatus)(i.c, -1, &mut b),
            fmi2Status::Error
        );
        assert_eq!((api.fmi2CancelStep)(i.c), fmi2Status::Error);
        assert_eq!(
            (api.fmi2GetRealOutputDerivatives)(i.c, &X, 1, &1, &mut 0.0),
            fmi2Status::Error
        );
        assert_eq!(
            (api.fmi2SetRealInputDerivatives)(i.c, &F, 1, &1, &0.0),
            fmi2Status::Error
        );
        assert_eq!(
            (api.fmi2GetDirectionalDerivative)(i.c, &X, 1, &F, 1, &1.0, &mut 0.0),
            fmi2Status::Error
        );
    }
    assert!(has(i.log, "invalid fmi2StatusKind 42"));
    assert!(has(i.log, "fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative=false)"));
    assert!(has(i.log, "maxOutputDerivativeOrder=0"));
    assert!(has(i.log, "canInterpolateInputs=false"));
    // Discard messages are not delivered with logging off
    assert!(!has(i.log, "fmi2DoStepStatus"));
}

#[test]
fn model_error_enters_error_state_and_reset_restores_start_values() {
    let i = instantiate(CS);
    assert_eq!(i.set_real(&[M], &[-1.0]), fmi2Status::Ok);
    assert_eq!(i.setup(0.0), fmi2Status::Ok);
    assert_eq!(i.enter_init(), fmi2Status::Ok);
    assert_eq!(i.exit_init(), fmi2Status::Error);
    let m = first(i.log, |m| m.contains("mass m must be > 0")).expect("model error logged");
    assert_eq!(
        (m.status, m.category.as_str()),
        (fmi2Status::Error, "logStatusError")
    );
    assert_eq!(
        m.message,
        "fmi2ExitInitializationMode: mass m must be > 0, got -1"
    );
    // Error state: no stepping, getters for diagnostics, reset
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Error);
    assert!(has(i.log, "fmi2DoStep: not allowed in state Error"));
    assert_eq!(i.real(M), -1.0);
    // SAFETY: live instance
    assert_eq!(unsafe { (api().fmi2Reset)(i.c) }, fmi2Status::Ok);
    i.init();
    assert_eq!(i.real(M), 1.0, "reset brings back the start values");
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Ok);
}

/// Truncated and corrupted copies of the serialized state `bytes` are rejected by `j` with
/// a clear message.
fn refuses_truncated_and_corrupted(j: &Inst, bytes: &[u8]) {
    let api = api();
    let size = bytes.len();
    let mut other: fmi2FMUstate = ptr::null_mut();
    // SAFETY: shorter prefix of a valid buffer
    unsafe {
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(j.c, bytes.as_ptr(), size - 3, &mut other),
            fmi2Status::Error
        );
    }
    assert!(other.is_null());
    assert!(has(j.log, "truncated"), "{:?}", messages(j.log));
    let mut bad = bytes.to_vec();
    bad[12] ^= 1; // first GUID byte
                  // SAFETY: buffer of `size` bytes
    unsafe {
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(j.c, bad.as_ptr(), size, &mut other),
            fmi2Status::Error
        );
    }
    assert!(
        has(j.log, "belongs to another model"),
        "{:?}",
        messages(j.log)
    );
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let api = api();
    let i = instantiate(CS);
    i.init();
    assert_eq!(i.set_real(&[F], &[0.3]), fmi2Status::Ok);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 0.1, 0.1), fmi2Status::Ok);
    }
    let mut state: fmi2FMUstate = ptr::null_mut();
    // SAFETY: live instance, valid pointer; the state is freed below
    unsafe {
        assert_eq!((api.fmi2GetFMUstate)(i.c, &mut state), fmi2Status::Ok);
    }
    assert!(!state.is_null());
    let bytes = i.serialized(state);
    let size = bytes.len();
    let run = |i: &Inst| -> Vec<u64> {
        let mut out = Vec::new();
        for k in 10..30 {
            assert_eq!(i.do_step(k as f64 * 0.1, 0.1), fmi2Status::Ok);
            out.extend(
                i.get_real(&[X, V, ENERGY, TIME])
                    .1
                    .iter()
                    .map(|v| v.to_bits()),
            );
        }
        out
    };
    let reference = run(&i);
    // restore the in-memory state
    // SAFETY: state from fmi2GetFMUstate of this instance
    assert_eq!(unsafe { (api.fmi2SetFMUstate)(i.c, state) }, fmi2Status::Ok);
    assert_eq!(run(&i), reference);
    // reuse: GetFMUstate into the existing state, same pointer
    let before = state;
    // SAFETY: as above
    unsafe { assert_eq!((api.fmi2GetFMUstate)(i.c, &mut state), fmi2Status::Ok) };
    assert_eq!(state, before);
    // restore the serialized state into a new instance
    let j = instantiate(CS);
    let mut restored: fmi2FMUstate = ptr::null_mut();
    // SAFETY: bytes from fmi2SerializeFMUstate
    unsafe {
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(j.c, bytes.as_ptr(), size, &mut restored),
            fmi2Status::Ok
        );
        assert_eq!((api.fmi2SetFMUstate)(j.c, restored), fmi2Status::Ok);
    }
    assert_eq!(
        run(&j),
        reference,
        "bit-identical after deserialization in another instance"
    );
    refuses_truncated_and_corrupted(&j, &bytes);
    // a state of a CS instance cannot be set into an ME instance
    let me = instantiate(ME);
    // SAFETY: a valid state, of the other interface
    assert_eq!(
        unsafe { (api.fmi2SetFMUstate)(me.c, state) },
        fmi2Status::Error
    );
    assert!(has(me.log, "other interface type"));
    // a garbage pointer is rejected
    let mut garbage = [0u64; 8];
    // SAFETY: readable memory that is not a state
    let s = unsafe { (api.fmi2SetFMUstate)(i.c, garbage.as_mut_ptr() as fmi2FMUstate) };
    assert_eq!(s, fmi2Status::Error);
    // free: pointers are nulled
    // SAFETY: states of these instances
    unsafe {
        assert_eq!((api.fmi2FreeFMUstate)(i.c, &mut state), fmi2Status::Ok);
        assert!(state.is_null());
        assert_eq!((api.fmi2FreeFMUstate)(j.c, &mut restored), fmi2Status::Ok);
        assert!(restored.is_null());
        assert_eq!(
            (api.fmi2FreeFMUstate)(j.c, &mut restored),
            fmi2Status::Ok,
            "NULL state: no-op"
        );
    }
}

#[test]
fn two_instances_are_independent_also_on_two_threads() {
    let a = instantiate(CS);
    let b = instantiate(CS);
    assert_eq!(b.set_real(&[K], &[9.0]), fmi2Status::Ok);
    a.init();
    b.init();
    let ta = std::thread::spawn(move || {
        for k in 0..200 {
            assert_eq!(a.do_step(k as f64 * 0.01, 0.01), fmi2Status::Ok);
        }
        (a.real(X), a.real(K))
    });
    let tb = std::thread::spawn(move || {
        for k in 0..100 {
            assert_eq!(b.do_step(k as f64 * 0.02, 0.02), fmi2Status::Ok);
        }
        (b.real(X), b.real(K))
    });
    let (xa, ka) = ta.join().unwrap();
    let (xb, kb) = tb.join().unwrap();
    assert_eq!((ka, kb), (4.0, 9.0));
    assert!((xa - analytic_x(2.0)).abs() < 1e-9, "{xa}");
    assert!(
        (xa - xb).abs() > 1e-3,
        "different stiffness, different motion"
    );
}

#[test]
fn a_panic_in_the_model_becomes_fatal_not_a_crash() {
    let i = instantiate(CS);
    i.init();
    assert_eq!(
        i.set_boolean(PANIC, true),
        fmi2Status::Ok,
        "tunable: settable after init"
    );
    assert_eq!(i.do_step(0.0, 0.1), fmi2Status::Fatal);
    let m = first(i.log, |m| m.starts_with("panic in fmi2DoStep")).expect("panic logged");
    assert!(
        m.message.contains("deliberate test panic in do_step"),
        "{}",
        m.message
    );
    assert_eq!(
        (m.status, m.category.as_str()),
        (fmi2Status::Fatal, "logStatusFatal")
    );
    // Fatal: nothing but fmi2FreeInstance
    assert_eq!(i.get_real(&[X]).0, fmi2Status::Error);
    assert!(has(i.log, "fmi2GetReal: not allowed in state Fatal"));
    // SAFETY: live instance
    assert_eq!(unsafe { (api().fmi2Reset)(i.c) }, fmi2Status::Error);
    // other instances are unaffected
    let j = instantiate(CS);
    j.init();
    assert_eq!(j.do_step(0.0, 0.1), fmi2Status::Ok);

    // the same in Model Exchange
    let me = instantiate(ME);
    me.init();
    assert_eq!(me.set_boolean(PANIC, true), fmi2Status::Ok);
    let mut dx = [0.0; 2];
    // SAFETY: array of 2
    let s = unsafe { (api().fmi2GetDerivatives)(me.c, dx.as_mut_ptr(), 2) };
    assert_eq!(s, fmi2Status::Fatal);
    assert!(has(
        me.log,
        "panic in fmi2GetDerivatives: deliberate test panic"
    ));
}

/// fmi2NewDiscreteStates, the state, derivative and event-indicator vectors, and the
/// refused lengths and non-finite values (right after initialization).
fn event_and_vector_calls(i: &Inst) {
    let api = api();
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 7,
        terminateSimulation: 7,
        nominalsOfContinuousStatesChanged: 7,
        valuesOfContinuousStatesChanged: 7,
        nextEventTimeDefined: 7,
        nextEventTime: 7.0,
    };
    let mut x = [0.0; 2];
    let mut dx = [0.0; 2];
    // SAFETY: live instance, arrays of the given lengths
    unsafe {
        assert_eq!((api.fmi2NewDiscreteStates)(i.c, &mut info), fmi2Status::Ok);
        assert_eq!(
            [
                info.newDiscreteStatesNeeded,
                info.terminateSimulation,
                info.nominalsOfContinuousStatesChanged,
                info.valuesOfContinuousStatesChanged,
                info.nextEventTimeDefined
            ],
            [0; 5]
        );
        assert_eq!(i.set_states(&x), fmi2Status::Error, "not in event mode");
        assert_eq!((api.fmi2EnterContinuousTimeMode)(i.c), fmi2Status::Ok);
        assert_eq!(
            (api.fmi2GetContinuousStates)(i.c, x.as_mut_ptr(), 2),
            fmi2Status::Ok
        );
        assert_eq!(x, [1.0, 0.0]);
        assert_eq!(i.derivatives(&mut dx), fmi2Status::Ok);
        assert_eq!(dx, [0.0, -4.0]);
        assert_eq!(
            (api.fmi2GetEventIndicators)(i.c, ptr::null_mut(), 0),
            fmi2Status::Ok
        );
        assert_eq!(
            (api.fmi2GetEventIndicators)(i.c, dx.as_mut_ptr(), 1),
            fmi2Status::Error
        );
        assert_eq!(
            (api.fmi2SetContinuousStates)(i.c, x.as_ptr(), 3),
            fmi2Status::Error
        );
        let bad = [0.5, f64::NAN];
        assert_eq!(i.set_states(&bad), fmi2Status::Error);
        assert_eq!((api.fmi2SetTime)(i.c, f64::NAN), fmi2Status::Error);
    }
}

/// 2 s of the oscillator integrated with RK4 (h = 1 ms) through the ME interface; returns
/// the time reached.
fn integrate_rk4(i: &Inst) -> f64 {
    let api = api();
    // integrate with RK4 through the ME interface
    let h = 1e-3;
    let mut t = 0.0;
    let deriv = |x: &[f64; 2], t: f64| -> [f64; 2] {
        let mut d = [0.0; 2];
        // SAFETY: arrays of 2
        unsafe {
            assert_eq!((api.fmi2SetTime)(i.c, t), fmi2Status::Ok);
            assert_eq!(i.set_states(x), fmi2Status::Ok);
            assert_eq!(i.derivatives(&mut d), fmi2Status::Ok);
        }
        d
    };
    let mut state = [1.0, 0.0];
    for _ in 0..2000 {
        let k1 = deriv(&state, t);
        let k2 = deriv(
            &[state[0] + 0.5 * h * k1[0], state[1] + 0.5 * h * k1[1]],
            t + 0.5 * h,
        );
        let k3 = deriv(
            &[state[0] + 0.5 * h * k2[0], state[1] + 0.5 * h * k2[1]],
            t + 0.5 * h,
        );
        let k4 = deriv(&[state[0] + h * k3[0], state[1] + h * k3[1]], t + h);
        for n in 0..2 {
            state[n] += h / 6.0 * (k1[n] + 2.0 * k2[n] + 2.0 * k3[n] + k4[n]);
        }
        t += h;
        let (mut e, mut term) = (7, 7);
        // SAFETY: arrays of 2, valid out pointers
        unsafe {
            assert_eq!((api.fmi2SetTime)(i.c, t), fmi2Status::Ok);
            assert_eq!(i.set_states(&state), fmi2Status::Ok);
            assert_eq!(
                (api.fmi2CompletedIntegratorStep)(i.c, 1, &mut e, &mut term),
                fmi2Status::Ok
            );
        }
        assert_eq!((e, term), (0, 0));
    }
    t
}

#[test]
fn model_exchange_calls() {
    let api = api();
    let i = instantiate(ME);
    let mut nominal = [0.0; 2];
    // SAFETY: arrays of the given lengths
    unsafe {
        assert_eq!(
            (api.fmi2GetNominalsOfContinuousStates)(i.c, nominal.as_mut_ptr(), 2),
            fmi2Status::Ok
        );
    }
    assert_eq!(nominal, [1.0, 1.0]);
    i.init();
    event_and_vector_calls(&i);
    assert!(has(i.log, "nx = 3, but the model has 2 continuous states"));
    assert!(has(i.log, "value NaN for state 1 'v' (vr 3) is not finite"));
    assert!(has(i.log, "ni = 1, but the model has 0 event indicators"));
    assert_eq!(i.real(X), 1.0, "nothing was set");
    // only continuous inputs are settable in continuous-time mode
    assert_eq!(i.set_real(&[F], &[0.0]), fmi2Status::Ok);
    assert_eq!(i.set_real(&[C], &[0.4]), fmi2Status::Error);
    assert_eq!(i.set_integer(INTEGRATOR, 1), fmi2Status::Error);
    let t = integrate_rk4(&i);
    assert!((i.real(X) - analytic_x(2.0)).abs() < 1e-9);
    assert_eq!(i.real(TIME), t);
    assert_eq!(i.get_integer(STEPS), (fmi2Status::Ok, 2000));
    // CS function on an ME instance
    assert_eq!(i.do_step(t, 0.1), fmi2Status::Error);
    assert!(has(
        i.log,
        "fmi2DoStep: not allowed for a Model Exchange instance"
    ));
    // SAFETY: live instance
    unsafe {
        assert_eq!((api.fmi2EnterEventMode)(i.c), fmi2Status::Ok);
        assert_eq!((api.fmi2Terminate)(i.c), fmi2Status::Ok);
    }
}

#[test]
fn debug_logging_switches_categories() {
    let i = instantiate(CS);
    i.init();
    assert!(
        messages(i.log).is_empty(),
        "logging off: nothing but errors"
    );
    assert_eq!(i.debug_logging(true, &["logAll"]), fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.5), fmi2Status::Ok);
    assert_logged(i.log, "fmi2DoStep(t=0, h=0.5");
    assert_eq!(i.debug_logging(false, &[]), fmi2Status::Ok);
    clear(i.log);
    assert_eq!(i.do_step(0.5, 0.5), fmi2Status::Ok);
    assert!(messages(i.log).is_empty());
    // unknown category: error, logged, nothing changed
    assert_eq!(
        i.debug_logging(true, &["logEvents", "noSuchCategory"]),
        fmi2Status::Error
    );
    assert!(has(i.log, "unknown log category 'noSuchCategory'"));
    clear(i.log);
    // the model's own category
    // SAFETY: live instance
    assert_eq!(unsafe { (api().fmi2Reset)(i.c) }, fmi2Status::Ok);
    assert_eq!(i.debug_logging(true, &["logOscillator"]), fmi2Status::Ok);
    i.init();
    let msgs = i.log.lock().unwrap().clone();
    assert_eq!(msgs.len(), 1, "{msgs:?}");
    assert_eq!(msgs[0].category, "logOscillator");
    assert_eq!(
        msgs[0].message,
        "initialized 'oscillator' (m = 1, k = 4, c = 0.4)"
    );
    assert_eq!(msgs[0].instance, "osc");
    // loggingOn at instantiation enables everything, logEvents included
    let (j, log) = try_instantiate("j", CS, GUID, None, true);
    let j = j.unwrap();
    j.init();
    assert!(
        has(log, "initialization done, now in state StepComplete"),
        "{:?}",
        messages(log)
    );
}
