//! Helpers for allocation tests (feature `testing`, for dev-dependencies only): a counting
//! global allocator, and an adapter's own exported `fmi2…` symbols called through the C ABI
//! inside the test process (the adapter's rlib is linked into the test, so its allocations
//! go through the test's counting global allocator).
//!
//! A test installs the allocator with `fmi2_export::count_allocations!();` and reads
//! [`allocs`]. [`Instance`] needs the test to link exactly one adapter (each
//! exports the same symbols); its methods are generic over the model, so the references to
//! those symbols are only compiled into such a test.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::marker::PhantomData;
use std::ptr;

use crate::types::{fmi2CallbackFunctions, fmi2Status};

use crate::Model;

/// A global allocator that forwards to the system allocator and counts the allocations
/// (and reallocations) of each thread.
pub struct Counting;

/// Install [`Counting`] as the global allocator of the test binary that invokes it (at
/// item level).
#[macro_export]
macro_rules! count_allocations {
    () => {
        #[global_allocator]
        static COUNTING: $crate::testing::Counting = $crate::testing::Counting;
    };
}

thread_local! {
    /// Allocations of this thread (the test harness's own threads allocate meanwhile).
    static LOCAL: Cell<usize> = const { Cell::new(0) };
}

/// Allocations so far on the calling thread (through [`Counting`], when it is the global
/// allocator).
pub fn allocs() -> usize {
    LOCAL.with(Cell::get)
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = LOCAL.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = LOCAL.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

type Component = *mut c_void;

unsafe extern "C" {
    fn fmi2Instantiate(
        name: *const c_char,
        ty: i32,
        guid: *const c_char,
        resources: *const c_char,
        functions: *const fmi2CallbackFunctions,
        visible: i32,
        logging_on: i32,
    ) -> Component;
    fn fmi2FreeInstance(c: Component);
    fn fmi2SetupExperiment(
        c: Component,
        tol_defined: i32,
        tol: f64,
        t0: f64,
        stop_defined: i32,
        stop: f64,
    ) -> fmi2Status;
    fn fmi2EnterInitializationMode(c: Component) -> fmi2Status;
    fn fmi2ExitInitializationMode(c: Component) -> fmi2Status;
    fn fmi2SetReal(c: Component, vr: *const u32, n: usize, v: *const f64) -> fmi2Status;
    fn fmi2GetReal(c: Component, vr: *const u32, n: usize, v: *mut f64) -> fmi2Status;
    fn fmi2DoStep(c: Component, t: f64, h: f64, no_prior: i32) -> fmi2Status;
}

/// The logger: prints what the FMU logs (its format string, unformatted: nothing is
/// logged on the paths these tests count).
unsafe extern "C" fn print(
    _env: *mut c_void,
    _instance: *const c_char,
    status: fmi2Status,
    _category: *const c_char,
    message: *const c_char,
) {
    if !message.is_null() {
        // SAFETY: the FMU passes a NUL-terminated string
        let m = unsafe { CStr::from_ptr(message) };
        eprintln!("FMU log ({status:?}): {}", m.to_string_lossy());
    }
}

/// A Co-Simulation instance of the adapter `M` (its own declaration), initialized at t = 0.
pub struct Instance<M: Model> {
    c: Component,
    _callbacks: Box<fmi2CallbackFunctions>,
    _model: PhantomData<fn() -> M>,
}

impl<M: Model> Instance<M> {
    /// Instantiate and initialize (fmi2SetupExperiment at 0, enter and exit initialization).
    #[allow(clippy::new_without_default)] // instantiates an FMU: not a default value
    pub fn new() -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: print,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        });
        let guid = CString::new(M::info().guid).expect("a GUID has no NUL");
        let name = c"alloc";
        // SAFETY: valid strings and callbacks that outlive the instance (freed on drop)
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let i = Instance {
            c,
            _callbacks: callbacks,
            _model: PhantomData,
        };
        // SAFETY: a live instance
        unsafe {
            ok(
                fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            ok(
                fmi2EnterInitializationMode(i.c),
                "fmi2EnterInitializationMode",
            );
            ok(
                fmi2ExitInitializationMode(i.c),
                "fmi2ExitInitializationMode",
            );
        }
        i
    }

    /// fmi2SetReal, which must return fmi2OK.
    pub fn set(&self, vrs: &[u32], values: &[f64]) {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance, arrays of vrs.len()
        ok(
            unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            "fmi2SetReal",
        );
    }

    /// fmi2GetReal, which must return fmi2OK.
    pub fn get(&self, vrs: &[u32], values: &mut [f64]) {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance, arrays of vrs.len()
        ok(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) },
            "fmi2GetReal",
        );
    }

    /// fmi2DoStep, which must return fmi2OK.
    pub fn step(&self, t: f64, h: f64) {
        ok(self.try_step(t, h), "fmi2DoStep");
    }

    /// fmi2DoStep and its status.
    pub fn try_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        // SAFETY: returned by fmi2Instantiate, freed once
        unsafe { fmi2FreeInstance(self.c) }
    }
}

fn ok(s: fmi2Status, what: &str) {
    assert_eq!(s, fmi2Status::Ok, "{what}");
}

/// The value references of `name[1..=n]` in `M`'s declaration.
pub fn vrs<M: Model>(name: &str, n: usize) -> Vec<u32> {
    let info = M::info();
    (1..=n)
        .map(|i| {
            let full = format!("{name}[{i}]");
            info.variables
                .iter()
                .find(|v| v.name == full)
                .unwrap_or_else(|| panic!("no variable {full}"))
                .vr
        })
        .collect()
}

/// The value references of `name[1..=n]` for each of `names`, in order.
pub fn vrs_all<M: Model>(names: &[&str], n: usize) -> Vec<u32> {
    names.iter().flat_map(|name| vrs::<M>(name, n)).collect()
}

/// Run `pass` (a number of communication steps) twice, the first as warm-up (first calls
/// build lazily, the rollback buffer is made at the first step), and return the
/// allocations of the second.
pub fn allocations_of(mut pass: impl FnMut(usize)) -> usize {
    pass(0);
    let before = allocs();
    pass(1);
    allocs() - before
}

/// Assert that `steps` communication steps of `h` (s) allocate nothing once warm
/// ([`allocations_of`]): `step(t)` is called at t = k h, k counting on from the warm-up
/// pass into the counted one; `what` names the steps in the failure message.
pub fn assert_steps_allocate_nothing(what: &str, steps: usize, h: f64, mut step: impl FnMut(f64)) {
    let mut k = 0usize;
    let allocs = allocations_of(|_| {
        for _ in 0..steps {
            step(k as f64 * h);
            k += 1;
        }
    });
    assert_eq!(
        allocs, 0,
        "{allocs} allocations in {steps} {what} steps through the C ABI"
    );
}
