//! The FMI 3.0 C API: every `fmi3…` function, generic over the model type, behind the
//! symbols [`crate::export_fmu3!`] emits (a symbol only forwards here).
//!
//! An FMI 3.0 instance ([`Instance3`]) wraps an instance of fmi2-export's layer (an
//! `fmi2Component`, instantiated with the same declaration, checks and logging): each
//! `fmi3…` function checks its pointers, maps the FMI 3.0 value references to FMI 2.0 ones
//! ([`crate::arrays::layout`], the table the description is written from), and calls the
//! fmi2-export function that does the work (state machine, argument checks, finiteness
//! guard with rollback, FMU state, logging). What FMI 3.0 has and FMI 2.0 has not is here:
//!
//! * arrays: a value reference of an array stands for its elements, row-major, and
//!   `nValues` must be their total; the structural parameter `cables` is read with
//!   fmi3GetUInt64 (it cannot be set: the FMU's configuration fixes it); the independent
//!   variable `time` (value reference 0) reads the instance's time;
//! * Co-Simulation with event mode (`eventModeUsed`, the Reference-FMUs' `Stair` pattern):
//!   fmi3ExitInitializationMode enters Event Mode; fmi3UpdateDiscreteStates returns the
//!   next time event ([`Export3::next_event_time`]); fmi3EnterStepMode; fmi3DoStep stops at
//!   the next time event inside the step when `earlyReturnAllowed` (`earlyReturn`, the
//!   event time as `lastSuccessfulTime`), and sets `eventHandlingNeeded` when the step ends
//!   on an event;
//! * Model Exchange: the FMI 2.0 functions under their FMI 3.0 names (fmi3UpdateDiscreteStates
//!   is fmi2NewDiscreteStates with the event info as out-arguments);
//! * what no model here has (Float32, Int8…UInt32, Int64, Binary and Clock variables,
//!   clocks, intervals, configuration mode, directional and adjoint derivatives, output
//!   derivatives, variable dependencies, Scheduled Execution) returns fmi3Error with a log
//!   (a get or set of no value reference is fmi3OK).
//!
//! An FMU state is the shared layer's (the model, the time, the FMI 2.0 state): it does not
//! record Event Mode, and fmi3SetFMUState leaves the instance in the mode it is in. A panic
//! in this layer is caught by the shared layer's guard ([`c2::catch_unwind`]), logged with
//! its message and answered with fmi3Fatal.
//!
//! The messages of the shared layer name the FMI 3.0 functions; they name the variables by
//! their FMI 2.0 names and value references (those of the shared declaration, in
//! the FMU's FMI 2.0 description).
//!
//! # Safety
//! Every `unsafe fn` here has the contract of the FMI 3.0 standard: every non-NULL pointer
//! argument points to valid memory of the documented size, `instance` is NULL or an
//! instance returned by this model's fmi3Instantiate… and not yet freed, and no two calls
//! on one instance run concurrently.

use std::any::TypeId;
use std::ffi::{c_char, c_void, CStr};
use std::marker::PhantomData;
use std::panic::AssertUnwindSafe;
use std::path::PathBuf;
use std::ptr;

use fmi2_export::__export::capi::{self as c2, Fmi3LoggerFn, Statics};
use fmi2_export::__export::{
    fmi2Boolean, fmi2Component, fmi2EventInfo, fmi2Status, has_header, Function, Instance,
};
use fmi2_export::{Interface, Model, ModelInfo, TypeClass};

use crate::arrays::{layout, Kind};
use crate::Options;

fmi2_export::fmi_status!(
    /// `fmi3Status`.
    #[repr(C)]
    #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
    Fmi3Status,
    "fmi3"
);

impl From<fmi2Status> for Fmi3Status {
    fn from(s: fmi2Status) -> Self {
        match s {
            fmi2Status::Ok => Self::Ok,
            fmi2Status::Warning => Self::Warning,
            fmi2Status::Discard => Self::Discard,
            fmi2Status::Fatal => Self::Fatal,
            _ => Self::Error,
        }
    }
}

/// What a model exports as FMI 3.0 beyond its FMI 2.0 [`Model`].
pub trait Export3: Model {
    /// The families sized by the number of cables ([`Options::cable_arrays`]).
    const CABLE_ARRAYS: &'static [&'static str] = &[];
    /// Co-Simulation with event mode ([`Options::has_event_mode`]).
    const HAS_EVENT_MODE: bool = false;
    /// The number of cables a declaration has ([`Options::cables`]).
    fn cables(_info: &ModelInfo) -> usize {
        0
    }
    /// The first time event after `time` (s) (Co-Simulation with event mode: the next
    /// sample), `None` when there is none.
    fn next_event_time(&self, _time: f64) -> Option<f64> {
        None
    }
}

/// The FMI 3.0 options of `M` for the declaration `info`.
pub fn options<M: Export3>(info: &ModelInfo) -> Options {
    Options {
        cable_arrays: M::CABLE_ARRAYS.iter().map(|s| (*s).to_owned()).collect(),
        cables: M::cables(info),
        has_event_mode: M::HAS_EVENT_MODE,
    }
}

/// The FMI 3.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    /// `Float64` (an FMI 2.0 Real).
    Float64,
    /// `Int32` (an FMI 2.0 Integer).
    Int32,
    /// `Int64` (an FMI 2.0 Enumeration).
    Int64,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
    /// `UInt64` (the structural parameter `cables`).
    UInt64,
    /// A type no variable of these FMUs has (`Float32`, `Int8`, …): its name.
    None(&'static str),
}

impl Ty {
    fn name(self) -> &'static str {
        match self {
            Ty::Float64 => "Float64",
            Ty::Int32 => "Int32",
            Ty::Int64 => "Int64",
            Ty::Boolean => "Boolean",
            Ty::String => "String",
            Ty::UInt64 => "UInt64",
            Ty::None(n) => n,
        }
    }
}

/// Where one element of an FMI 3.0 variable is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    /// The FMI 2.0 variable with this value reference.
    Fmi2(u32),
    /// The instance's time.
    Time,
    /// The number of cables.
    Cables,
}

/// One FMI 3.0 variable: its name, type and elements.
#[derive(Debug, Clone)]
struct Var3 {
    name: String,
    ty: Ty,
    slots: Vec<Slot>,
}

/// The FMI 3.0 variables of a declaration, indexed by value reference.
fn variables(info: &ModelInfo, options: &Options) -> Result<Vec<Var3>, crate::Error> {
    let l = layout(info, options)?;
    Ok(l.variables
        .iter()
        .map(|v| {
            let (ty, slots) = match v.kind {
                Kind::AddedTime => (Ty::Float64, vec![Slot::Time]),
                Kind::Cables => (Ty::UInt64, vec![Slot::Cables]),
                Kind::Declared => {
                    let first = &info.variables[v.members[0]];
                    let ty = match (first.class(), &first.ty) {
                        (TypeClass::Real, _) => Ty::Float64,
                        (TypeClass::Integer, fmi2_export::VarType::Enumeration { .. }) => Ty::Int64,
                        (TypeClass::Integer, _) => Ty::Int32,
                        (TypeClass::Boolean, _) => Ty::Boolean,
                        (TypeClass::String, _) => Ty::String,
                    };
                    let slots = v
                        .members
                        .iter()
                        .map(|i| Slot::Fmi2(info.variables[*i].vr))
                        .collect();
                    (ty, slots)
                }
            };
            Var3 {
                name: v.name.clone(),
                ty,
                slots,
            }
        })
        .collect())
}

const MAGIC: u64 = 0x464d_4933_494e_5354; // "FMI3INST"

/// One FMI 3.0 instance (what an `fmi3Instance` points to): the FMI 2.0 instance of the
/// shared layer and what FMI 3.0 adds.
#[repr(C)]
pub struct Instance3<M: Model> {
    magic: u64,
    type_id: TypeId,
    inner: fmi2Component,
    vars: Vec<Var3>,
    cables: u64,
    interface: Interface,
    event_mode_used: bool,
    early_return_allowed: bool,
    /// Co-Simulation in Event Mode.
    in_event_mode: bool,
    _model: PhantomData<M>,
}

/// A failed FMI 3.0 call: its status and the message to log.
struct Fail(Fmi3Status, String);

fn error(message: impl Into<String>) -> Fail {
    Fail(Fmi3Status::Error, message.into())
}

type R<T> = Result<T, Fail>;

impl<M: Export3> Instance3<M> {
    /// The shared layer's instance (for its time, model and logger).
    fn inner(&self) -> &Instance<M> {
        // SAFETY: `inner` is the live instance fmi2-export created for this one (freed only
        // with it); the calls on one instance do not overlap (contract).
        unsafe { &*self.inner.cast::<Instance<M>>() }
    }

    /// The shared layer's instance, to change (its state).
    fn inner_mut(&mut self) -> &mut Instance<M> {
        // SAFETY: as in `inner`; `&mut self` is the only reference to this instance.
        unsafe { &mut *self.inner.cast::<Instance<M>>() }
    }

    fn log_error(&self, f: &str, message: &str) {
        self.inner()
            .logger()
            .log_status(fmi2Status::Error, &format!("{f}: {message}"));
    }

    fn log_event(&self, message: impl FnOnce() -> String) {
        self.inner()
            .logger()
            .log_lazy(fmi2Status::Ok, "logEvents", message);
    }

    /// The elements of `vrs` as variables of type `ty`, in order (the error names the
    /// first value reference that is not one).
    fn slots(&self, ty: Ty, vrs: &[u32]) -> R<Vec<Slot>> {
        let mut out = Vec::with_capacity(vrs.len());
        for vr in vrs {
            match self.vars.get(*vr as usize) {
                Some(v) if v.ty == ty => out.extend_from_slice(&v.slots),
                Some(v) => {
                    return Err(error(format!(
                        "value reference {vr} is the {} variable '{}', not a{} {}",
                        v.ty.name(),
                        v.name,
                        if ty.name().starts_with(['I', 'U']) {
                            "n"
                        } else {
                            ""
                        },
                        ty.name()
                    )))
                }
                None => {
                    return Err(error(format!(
                        "unknown value reference {vr} (the FMU has {} variables, 0..{})",
                        self.vars.len(),
                        self.vars.len().saturating_sub(1)
                    )))
                }
            }
        }
        Ok(out)
    }
}

/// Run `body` on the FMI 3.0 instance behind `instance`: fmi3Error for NULL or a foreign
/// pointer (nothing to log with) and for an instance in the Fatal state (logged), a
/// failure logged under `f`, a panic caught (fmi3Fatal, the instance enters the Fatal
/// state; logged as "`f`: panic in the FMI 3.0 layer: <message>" through the importer's
/// logger, not printed to stderr: the FMI 2.0 layer's guard, [`c2::catch_unwind`]).
///
/// # Safety
/// See the module documentation.
unsafe fn with<M: Export3>(
    instance: *mut c_void,
    f: &str,
    body: impl FnOnce(&mut Instance3<M>) -> R<Fmi3Status>,
) -> Fmi3Status {
    let p = instance.cast::<Instance3<M>>();
    // SAFETY: NULL or an instance of this model by contract (repr(C), the header first).
    if !unsafe { has_header(p, MAGIC, TypeId::of::<M>()) } {
        return Fmi3Status::Error;
    }
    // SAFETY: a live instance (checked header), used by this call only (contract).
    let w = unsafe { &mut *p };
    if w.inner().is_fatal() {
        w.log_error(f, "not allowed in state Fatal");
        return Fmi3Status::Error;
    }
    let r = c2::catch_unwind(AssertUnwindSafe(|| body(&mut *w)));
    match r {
        Ok(Ok(s)) => s,
        Ok(Err(Fail(s, m))) => {
            w.log_error(f, &m);
            s
        }
        Err(payload) => {
            let message = format!(
                "{f}: panic in the FMI 3.0 layer: {}",
                c2::panic_message(&*payload)
            );
            c2::drop_payload(payload);
            // a panicking logger stays inside the guard
            let _ = c2::catch_unwind(AssertUnwindSafe(|| w.inner_mut().fatal(&message)));
            Fmi3Status::Fatal
        }
    }
}

/// `n` elements at `p` (empty when `n == 0`).
///
/// # Safety
/// When `n > 0` and `p` is non-NULL and aligned, it points to `n` valid `T`s for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> R<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(error(format!(
            "argument {what} is NULL or misaligned but its length is {n}"
        )));
    }
    // SAFETY: non-NULL, aligned, `n` valid elements (caller's contract).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p` (empty when `n == 0`).
///
/// # Safety
/// When `n > 0` and `p` is non-NULL and aligned, it points to `n` writable `T`s not
/// otherwise referenced for `'a`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> R<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(error(format!(
            "argument {what} is NULL or misaligned but its length is {n}"
        )));
    }
    // SAFETY: non-NULL, aligned, `n` writable elements (caller's contract).
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// One out-argument.
///
/// # Safety
/// `p` is NULL or a writable, aligned `T` not otherwise referenced for `'a`.
unsafe fn out<'a, T>(p: *mut T, what: &str) -> R<&'a mut T> {
    if p.is_null() || !p.is_aligned() {
        return Err(error(format!("argument {what} is NULL or misaligned")));
    }
    // SAFETY: non-NULL and aligned; valid and exclusive by the caller's contract.
    Ok(unsafe { &mut *p })
}

/// A C string (`None` for NULL).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the call.
unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated (contract).
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The status of a shared-layer call; an error stops the FMI 3.0 call (already logged).
fn status(s: fmi2Status) -> R<Fmi3Status> {
    let s = Fmi3Status::from(s);
    if s >= Fmi3Status::Discard {
        Err(Fail(s, String::new()))
    } else {
        Ok(s)
    }
}

/// [`with`] where the body's failures of the shared layer are logged already: only the
/// FMI 3.0 layer's own messages are logged again.
///
/// # Safety
/// See the module documentation.
unsafe fn call<M: Export3>(
    instance: *mut c_void,
    f: &str,
    body: impl FnOnce(&mut Instance3<M>) -> R<Fmi3Status>,
) -> Fmi3Status {
    // SAFETY: forwarded under the same contract.
    unsafe {
        with::<M>(instance, f, |w| match body(w) {
            Err(Fail(s, m)) if m.is_empty() => Ok(s),
            r => r,
        })
    }
}

// ------------------------------------------------------------------ values

/// An FMI 3.0 value type and how it travels through the shared layer.
pub trait Value3: Copy {
    /// The element of the shared layer's arrays for it.
    type F2: Copy + Default;
    /// Its FMI 3.0 type.
    const TY: Ty;
    /// Its fmi3Get… name.
    const GET: &'static str;
    /// Its fmi3Set… name.
    const SET: &'static str;
    /// fmi2Get… of the shared layer.
    ///
    /// # Safety
    /// The fmi2Get… contract.
    unsafe fn get2<M: Model>(
        c: fmi2Component,
        vr: *const u32,
        n: usize,
        v: *mut Self::F2,
    ) -> fmi2Status;
    /// fmi2Set… of the shared layer.
    ///
    /// # Safety
    /// The fmi2Set… contract.
    unsafe fn set2<M: Model>(
        c: fmi2Component,
        vr: *const u32,
        n: usize,
        v: *const Self::F2,
    ) -> fmi2Status;
    /// A value of the shared layer as this type.
    fn from2(v: Self::F2) -> Self;
    /// This value for the shared layer (`None`: out of its range).
    fn to2(self) -> Option<Self::F2>;
    /// The time as this type (Float64 only).
    fn time(_t: f64) -> Option<Self> {
        None
    }
    /// The number of cables as this type (UInt64 only).
    fn cables(_n: u64) -> Option<Self> {
        None
    }
}

macro_rules! value3 {
    ($($t:ty => $f2:ty, $scalar:ty, $ty:ident, $from:expr, $to:expr $(, { $($extra:item)* })?;)*) => {$(
        impl Value3 for $t {
            type F2 = $f2;
            const TY: Ty = Ty::$ty;
            const GET: &'static str = concat!("fmi3Get", stringify!($ty));
            const SET: &'static str = concat!("fmi3Set", stringify!($ty));
            unsafe fn get2<M: Model>(c: fmi2Component, vr: *const u32, n: usize,
                v: *mut $f2) -> fmi2Status {
                // SAFETY: forwarded under the same contract.
                unsafe { c2::get::<M, $scalar>(c, vr, n, v) }
            }
            unsafe fn set2<M: Model>(c: fmi2Component, vr: *const u32, n: usize,
                v: *const $f2) -> fmi2Status {
                // SAFETY: forwarded under the same contract.
                unsafe { c2::set::<M, $scalar>(c, vr, n, v) }
            }
            fn from2(v: $f2) -> Self {
                ($from)(v)
            }
            fn to2(self) -> Option<$f2> {
                ($to)(self)
            }
            $($($extra)*)?
        }
    )*};
}

// the FMI 3.0 type => its FMI 2.0 C value, the shared layer's scalar type, the FMI 3.0 type's
// name (`Ty`, and the functions fmi3Get<name> / fmi3Set<name>), the conversions from and
// to the FMI 2.0 value
value3! {
    f64 => f64, f64, Float64, |v| v, Some, { fn time(t: f64) -> Option<Self> { Some(t) } };
    i32 => i32, i32, Int32, |v| v, Some;
    i64 => i32, i32, Int64, i64::from, |v: i64| i32::try_from(v).ok();
    bool => fmi2Boolean, bool, Boolean, |v: fmi2Boolean| v != 0, |v: bool| Some(fmi2Boolean::from(v));
    *const c_char => *const c_char, String, String, |v| v, Some;
    u64 => f64, f64, UInt64, |_| 0, |_| None, { fn cables(n: u64) -> Option<Self> { Some(n) } };
}

macro_rules! no_var {
    ($($t:ty, $name:literal, $get:literal, $set:literal;)*) => {$(
        impl Value3 for $t {
            type F2 = f64;
            const TY: Ty = Ty::None($name);
            const GET: &'static str = $get;
            const SET: &'static str = $set;
            unsafe fn get2<M: Model>(c: fmi2Component, vr: *const u32, n: usize,
                v: *mut f64) -> fmi2Status {
                // SAFETY: forwarded under the same contract.
                unsafe { c2::get::<M, f64>(c, vr, n, v) }
            }
            unsafe fn set2<M: Model>(c: fmi2Component, vr: *const u32, n: usize,
                v: *const f64) -> fmi2Status {
                // SAFETY: forwarded under the same contract.
                unsafe { c2::set::<M, f64>(c, vr, n, v) }
            }
            fn from2(_: f64) -> Self {
                <$t>::default()
            }
            fn to2(self) -> Option<f64> {
                None
            }
        }
    )*};
}

no_var!(
    f32, "Float32", "fmi3GetFloat32", "fmi3SetFloat32";
    i8, "Int8", "fmi3GetInt8", "fmi3SetInt8";
    u8, "UInt8", "fmi3GetUInt8", "fmi3SetUInt8";
    i16, "Int16", "fmi3GetInt16", "fmi3SetInt16";
    u16, "UInt16", "fmi3GetUInt16", "fmi3SetUInt16";
    u32, "UInt32", "fmi3GetUInt32", "fmi3SetUInt32";
);

/// The shared layer's value references of `slots`.
fn fmi2_vrs(slots: &[Slot]) -> Vec<u32> {
    slots
        .iter()
        .filter_map(|s| match s {
            Slot::Fmi2(vr) => Some(*vr),
            _ => None,
        })
        .collect()
}

/// `nValues` must be the number of elements of the value references.
fn count_check(slots: usize, n: usize) -> R<()> {
    if slots != n {
        return Err(error(format!(
            "nValues = {n}, but the value references have {slots} elements in all (an array stands for all its elements, row-major); nothing was done"
        )));
    }
    Ok(())
}

/// fmi3Get… of `T`: the elements of every value reference, row-major, into `values`
/// (`n_values` of them in all); read by the shared layer's fmi2Get… (its state check, its
/// refusal of a non-finite Real).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: Export3, T: Value3>(
    instance: *mut c_void,
    vr: *const u32,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, T::GET, |w| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(values, n_values, "values")?;
            let slots = w.slots(T::TY, vrs)?;
            count_check(slots.len(), n_values)?;
            let v2 = fmi2_vrs(&slots);
            let mut buf = vec![T::F2::default(); v2.len()];
            let s = status(T::get2::<M>(
                w.inner,
                v2.as_ptr(),
                v2.len(),
                buf.as_mut_ptr(),
            ))?;
            let time = w.inner().time();
            let mut k = 0;
            for (o, slot) in out.iter_mut().zip(&slots) {
                *o = match slot {
                    Slot::Fmi2(_) => {
                        k += 1;
                        T::from2(buf[k - 1])
                    }
                    Slot::Time => T::time(time).ok_or_else(|| error("time is a Float64"))?,
                    Slot::Cables => {
                        T::cables(w.cables).ok_or_else(|| error("cables is a UInt64"))?
                    }
                };
            }
            Ok(s)
        })
    }
}

/// fmi3Set… of `T`: every element checked (the value references, their count, the
/// range of the shared layer's type) before the shared layer's fmi2Set… sets them all or
/// none. `time` and `cables` are not settable.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: Export3, T: Value3>(
    instance: *mut c_void,
    vr: *const u32,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, T::SET, |w| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let input = slice(values, n_values, "values")?;
            let slots = w.slots(T::TY, vrs)?;
            count_check(slots.len(), n_values)?;
            let mut buf = Vec::with_capacity(slots.len());
            for (v, slot) in input.iter().zip(&slots) {
                match slot {
                    Slot::Fmi2(_) => buf.push(v.to2().ok_or_else(|| {
                        error(format!("a value is outside the range of {}", T::TY.name()))
                    })?),
                    Slot::Time => return Err(error("time is the independent variable: it cannot be set; nothing was set")),
                    Slot::Cables => return Err(error("cables (the number of cables) is fixed by the FMU's configuration (its robot): it cannot be set; nothing was set")),
                }
            }
            let v2 = fmi2_vrs(&slots);
            status(T::set2::<M>(w.inner, v2.as_ptr(), v2.len(), buf.as_ptr()))
        })
    }
}

/// fmi3GetBinary, fmi3SetBinary, fmi3GetClock, fmi3SetClock: no variable has these types;
/// no value reference is fmi3OK, any other an error naming the variable.
///
/// # Safety
/// See the module documentation.
pub unsafe fn no_such_type<M: Export3>(
    instance: *mut c_void,
    f: &str,
    ty: &'static str,
    vr: *const u32,
    nvr: usize,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, f, |w| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            w.slots(Ty::None(ty), vrs)?;
            Ok(Fmi3Status::Ok)
        })
    }
}

/// A function these FMUs do not provide: fmi3Error with a log saying which capability.
///
/// # Safety
/// See the module documentation.
pub unsafe fn not_provided<M: Export3>(instance: *mut c_void, f: &str, why: &str) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe { with::<M>(instance, f, |_| Err(error(format!("not provided: {why}")))) }
}

// ------------------------------------------------------------------ life cycle

/// A logger for an importer that passed none.
unsafe extern "C" fn silent(_: *mut c_void, _: i32, _: *const c_char, _: *const c_char) {}

/// What fmi3InstantiateCoSimulation / fmi3InstantiateModelExchange ask for.
#[derive(Debug, Clone, Copy)]
pub struct Instantiation {
    /// instanceName.
    pub instance_name: *const c_char,
    /// instantiationToken.
    pub token: *const c_char,
    /// resourcePath.
    pub resource_path: *const c_char,
    /// loggingOn.
    pub logging_on: bool,
    /// eventModeUsed (CS).
    pub event_mode_used: bool,
    /// earlyReturnAllowed (CS).
    pub early_return_allowed: bool,
    /// instanceEnvironment.
    pub env: *mut c_void,
    /// logMessage (may be NULL: nothing is logged).
    pub logger: Option<Fmi3LoggerFn>,
}

/// fmi3InstantiateCoSimulation / fmi3InstantiateModelExchange: the shared layer's instance
/// (its checks: the instantiation token is the GUID of the declaration, the configuration
/// in the resources), then the FMI 3.0 variables of its declaration. NULL when refused
/// (logged): also for `eventModeUsed` on an FMU without event mode.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate<M: Export3>(
    statics: &'static Statics,
    interface: Interface,
    a: Instantiation,
) -> *mut c_void {
    let logger = a.logger.unwrap_or(silent);
    // SAFETY: NULL or NUL-terminated strings (contract).
    let (name, token, path) = unsafe {
        (
            string(a.instance_name),
            string(a.token),
            string(a.resource_path),
        )
    };
    let refuse = |message: &str| {
        let m = std::ffi::CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer's logger with its own signature and valid strings.
        unsafe {
            logger(
                a.env,
                Fmi3Status::Error as i32,
                c"logStatusError".as_ptr(),
                m.as_ptr(),
            )
        };
        ptr::null_mut()
    };
    let event_mode = interface == Interface::CoSimulation && a.event_mode_used;
    if event_mode && !M::HAS_EVENT_MODE {
        return refuse("fmi3InstantiateCoSimulation: eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\")");
    }
    let dir = path.filter(|p| !p.is_empty()).map(PathBuf::from);
    let inner = c2::instantiate_fmi3::<M>(
        statics,
        name,
        interface,
        token,
        dir,
        logger,
        a.env,
        a.logging_on,
    );
    if inner.is_null() {
        return ptr::null_mut();
    }
    let built = c2::catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `inner` is the live instance just created, of this model.
        let info = unsafe { &*inner.cast::<Instance<M>>() }.info();
        let options = options::<M>(info);
        variables(info, &options).map(|v| (v, options.cables as u64))
    }));
    let (vars, cables) = match built {
        Ok(Ok(v)) => v,
        Ok(Err(e)) => {
            // SAFETY: `inner` was created above and is not used afterwards.
            unsafe { c2::free_instance::<M>(inner) };
            return refuse(&format!("fmi3Instantiate: the FMI 3.0 variables: {e}"));
        }
        Err(payload) => {
            let message = format!(
                "fmi3Instantiate: panic while building the FMI 3.0 variables: {}",
                c2::panic_message(&*payload)
            );
            c2::drop_payload(payload);
            // SAFETY: as above.
            unsafe { c2::free_instance::<M>(inner) };
            return refuse(&message);
        }
    };
    let w = Instance3::<M> {
        magic: MAGIC,
        type_id: TypeId::of::<M>(),
        inner,
        vars,
        cables,
        interface,
        event_mode_used: event_mode,
        early_return_allowed: a.early_return_allowed,
        in_event_mode: false,
        _model: PhantomData,
    };
    Box::into_raw(Box::new(w)).cast()
}

/// fmi3InstantiateScheduledExecution: not provided (NULL, logged).
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate_scheduled(env: *mut c_void, logger: Option<Fmi3LoggerFn>) -> *mut c_void {
    if let Some(logger) = logger {
        // SAFETY: the importer's logger with its own signature and static strings.
        unsafe {
            logger(
                env,
                Fmi3Status::Error as i32,
                c"logStatusError".as_ptr(),
                c"fmi3InstantiateScheduledExecution: not provided: the FMU has no ScheduledExecution interface".as_ptr(),
            )
        };
    }
    ptr::null_mut()
}

/// fmi3FreeInstance (NULL is ignored).
///
/// # Safety
/// See the module documentation; `instance` is not used afterwards.
pub unsafe fn free_instance<M: Export3>(instance: *mut c_void) {
    let p = instance.cast::<Instance3<M>>();
    // SAFETY: NULL or an instance of this model by contract (repr(C), the header first).
    if !unsafe { has_header(p, MAGIC, TypeId::of::<M>()) } {
        return;
    }
    // SAFETY: from Box::into_raw in `instantiate`, freed once (header cleared).
    let mut w = unsafe { Box::from_raw(p) };
    w.magic = 0;
    // SAFETY: the shared layer's instance of this one, not used afterwards.
    unsafe { c2::free_instance::<M>(w.inner) };
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Export3>(
    instance: *mut c_void,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3SetDebugLogging", |w| {
            status(c2::set_debug_logging::<M>(
                w.inner,
                on.into(),
                n,
                categories,
            ))
        })
    }
}

/// fmi3EnterInitializationMode: fmi2SetupExperiment and fmi2EnterInitializationMode.
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: Export3>(
    instance: *mut c_void,
    tolerance_defined: bool,
    tolerance: f64,
    start: f64,
    stop_defined: bool,
    stop: f64,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3EnterInitializationMode", |w| {
            status(c2::setup_experiment::<M>(
                w.inner,
                tolerance_defined.into(),
                tolerance,
                start,
                stop_defined.into(),
                stop,
            ))?;
            status(c2::enter_initialization_mode::<M>(w.inner))
        })
    }
}

/// fmi3ExitInitializationMode; Co-Simulation with event mode enters Event Mode.
///
/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode<M: Export3>(instance: *mut c_void) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3ExitInitializationMode", |w| {
            let s = status(c2::exit_initialization_mode::<M>(w.inner))?;
            if w.event_mode_used {
                w.in_event_mode = true;
                w.log_event(|| "event mode (Co-Simulation) after initialization".into());
            }
            Ok(s)
        })
    }
}

/// fmi3EnterEventMode: Model Exchange's, or Co-Simulation's with `eventModeUsed`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_event_mode<M: Export3>(instance: *mut c_void) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3EnterEventMode", |w| {
            if w.interface == Interface::ModelExchange {
                return status(c2::enter_event_mode::<M>(w.inner));
            }
            if !w.event_mode_used {
                return Err(error(
                    "the instance was instantiated with eventModeUsed = false",
                ));
            }
            if w.in_event_mode {
                return Err(error("the instance is in Event Mode already"));
            }
            w.in_event_mode = true;
            w.log_event(|| format!("event mode at t = {}", w.inner().time()));
            Ok(Fmi3Status::Ok)
        })
    }
}

/// The out-arguments of fmi3UpdateDiscreteStates.
struct Update<'a> {
    need_update: &'a mut bool,
    terminate: &'a mut bool,
    nominals_changed: &'a mut bool,
    values_changed: &'a mut bool,
    next_defined: &'a mut bool,
    next: &'a mut f64,
}

/// fmi3UpdateDiscreteStates: Model Exchange's fmi2NewDiscreteStates; in Co-Simulation Event
/// Mode the next time event ([`Export3::next_event_time`]; the outputs at an event follow
/// the inputs set in Event Mode, as at any communication point of the shared layer).
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: Export3>(
    instance: *mut c_void,
    need_update: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_defined: *mut bool,
    next: *mut f64,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3UpdateDiscreteStates", |w| {
            let u = Update {
                need_update: out(need_update, "discreteStatesNeedUpdate")?,
                terminate: out(terminate, "terminateSimulation")?,
                nominals_changed: out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
                values_changed: out(values_changed, "valuesOfContinuousStatesChanged")?,
                next_defined: out(next_defined, "nextEventTimeDefined")?,
                next: out(next, "nextEventTime")?,
            };
            if w.interface == Interface::ModelExchange {
                let mut info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 0,
                    terminateSimulation: 0,
                    nominalsOfContinuousStatesChanged: 0,
                    valuesOfContinuousStatesChanged: 0,
                    nextEventTimeDefined: 0,
                    nextEventTime: 0.0,
                };
                let s = status(c2::new_discrete_states::<M>(w.inner, &mut info))?;
                *u.need_update = info.newDiscreteStatesNeeded != 0;
                *u.terminate = info.terminateSimulation != 0;
                *u.nominals_changed = info.nominalsOfContinuousStatesChanged != 0;
                *u.values_changed = info.valuesOfContinuousStatesChanged != 0;
                *u.next_defined = info.nextEventTimeDefined != 0;
                *u.next = info.nextEventTime;
                return Ok(s);
            }
            if !w.in_event_mode {
                return Err(error("allowed in Event Mode only (fmi3EnterEventMode)"));
            }
            let next = w.inner().model().next_event_time(w.inner().time());
            *u.need_update = false;
            *u.terminate = false;
            *u.nominals_changed = false;
            *u.values_changed = false;
            *u.next_defined = next.is_some();
            *u.next = next.unwrap_or(0.0);
            Ok(Fmi3Status::Ok)
        })
    }
}

/// fmi3EnterStepMode (Co-Simulation, from Event Mode).
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_step_mode<M: Export3>(instance: *mut c_void) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3EnterStepMode", |w| {
            if w.interface != Interface::CoSimulation || !w.in_event_mode {
                return Err(error(
                    "allowed in Co-Simulation Event Mode only (the instance is not in it)",
                ));
            }
            w.in_event_mode = false;
            w.log_event(|| format!("step mode at t = {}", w.inner().time()));
            Ok(Fmi3Status::Ok)
        })
    }
}

/// The out-arguments of fmi3DoStep.
struct StepOut<'a> {
    event: &'a mut bool,
    terminate: &'a mut bool,
    early: &'a mut bool,
    last: &'a mut f64,
}

/// fmi3DoStep: the shared layer's fmi2DoStep, to the next time event inside the step when
/// the instance uses event mode and may return early.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Export3>(
    instance: *mut c_void,
    t: f64,
    h: f64,
    no_set_prior: bool,
    event_handling_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3DoStep", |w| {
            let o = StepOut {
                event: out(event_handling_needed, "eventHandlingNeeded")?,
                terminate: out(terminate, "terminateSimulation")?,
                early: out(early_return, "earlyReturn")?,
                last: out(last_successful_time, "lastSuccessfulTime")?,
            };
            if w.in_event_mode {
                return Err(error(
                    "the instance is in Event Mode: call fmi3EnterStepMode first",
                ));
            }
            let end = t + h;
            let tol = 1e-9 * end.abs().max(1.0);
            let next = if w.event_mode_used {
                w.inner().model().next_event_time(t)
            } else {
                None
            };
            let (step, early) = match next {
                Some(te) if w.early_return_allowed && te > t && te < end - tol => (te - t, true),
                _ => (h, false),
            };
            let r = c2::do_step::<M>(w.inner, t, step, no_set_prior.into());
            *o.terminate = false;
            *o.last = w.inner().time();
            *o.early = false;
            *o.event = false;
            let s = status(r)?;
            *o.early = early;
            *o.event = early || next.is_some_and(|te| (te - end).abs() <= tol);
            Ok(s)
        })
    }
}

/// A shared-layer function with the instance only (fmi3Terminate, fmi3Reset,
/// fmi3EnterContinuousTimeMode).
///
/// # Safety
/// See the module documentation.
pub unsafe fn plain<M: Export3>(
    instance: *mut c_void,
    f: &str,
    g: unsafe fn(fmi2Component) -> fmi2Status,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, f, |w| {
            let s = status(g(w.inner))?;
            w.in_event_mode = false;
            Ok(s)
        })
    }
}

/// A shared-layer function on the instance's inner component with its other arguments
/// as they are (the FMU state functions, the Model Exchange vector functions).
///
/// # Safety
/// See the module documentation.
pub unsafe fn forward<M: Export3>(
    instance: *mut c_void,
    f: &str,
    g: impl FnOnce(fmi2Component) -> fmi2Status,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe { call::<M>(instance, f, |w| status(g(w.inner))) }
}

/// The Model Exchange vector getters under their FMI 3.0 names.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_vector<M: Export3>(
    instance: *mut c_void,
    f: &str,
    which: Function,
    values: *mut f64,
    n: usize,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe { forward::<M>(instance, f, |c| c2::get_vector::<M>(c, which, values, n)) }
}

/// fmi3CompletedIntegratorStep.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: Export3>(
    instance: *mut c_void,
    no_set_prior: bool,
    enter_event_mode: *mut bool,
    terminate: *mut bool,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, "fmi3CompletedIntegratorStep", |w| {
            let e = out(enter_event_mode, "enterEventMode")?;
            let t = out(terminate, "terminateSimulation")?;
            let (mut e2, mut t2) = (0, 0);
            let s = status(c2::completed_integrator_step::<M>(
                w.inner,
                no_set_prior.into(),
                &mut e2,
                &mut t2,
            ))?;
            (*e, *t) = (e2 != 0, t2 != 0);
            Ok(s)
        })
    }
}

/// fmi3GetNumberOfContinuousStates (`states`) and fmi3GetNumberOfEventIndicators.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_number<M: Export3>(
    instance: *mut c_void,
    f: &str,
    states: bool,
    n: *mut usize,
) -> Fmi3Status {
    // SAFETY: the contract of this function.
    unsafe {
        call::<M>(instance, f, |w| {
            let n = out(n, "n")?;
            let info = w.inner().info();
            *n = if states {
                info.states.len()
            } else {
                info.event_indicators
            };
            Ok(Fmi3Status::Ok)
        })
    }
}

/// fmi3GetVersion: `"3.0"`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// The FMI 3.0 description of the FMU of `M` with its resources in `resource_dir` (`None`:
/// the model's own declaration), for the packer (`fmi3_export_describe`,
/// [`crate::read_library`]); `Err` says why the configuration is refused.
pub fn describe<M: Export3>(
    statics: &'static Statics,
    resource_dir: Option<&std::path::Path>,
) -> Result<String, String> {
    let info = c2::configured_info::<M>(statics, resource_dir)?;
    crate::model_description(&info, &options::<M>(&info)).map_err(|e| e.to_string())
}
