//! A bounded, seeded fuzzer of the C API. It loads the example FMU and the three
//! cdpr adapters like an importer (dlopen) and drives each with random call sequences
//! (every fmi2 function, in and out of the allowed order), random and unknown value
//! references, values from a pool of hostile numbers (NaN, ±Inf, ±huge, ±tiny, 0, -0,
//! ordinary ones) and FMU states that are serialized, bit-flipped, deserialized and set.
//!
//! Asserted after every call:
//! * the status is one of the five fmi2Status values;
//! * no fmi2Fatal and no "panic in" log, except by design (the example's `panic_on_step`);
//! * no fmi2OK / fmi2Warning with a non-finite value handed out (fmi2GetReal, derivatives,
//!   states, nominals, event indicators, fmi2GetRealStatus);
//! * no hang: a watchdog aborts the process when one call runs longer than 30 s.
//!
//! Bounded by a case count and a time budget (`CDPR_FUZZ_SECONDS`, default 40 s over the four
//! libraries); the seed is `CDPR_FUZZ_SEED` (default fixed, so CI is reproducible) and is
//! printed with the counts. Run with `--nocapture` to see them.
//!
//! The work of one call is bounded: at most 10^5 controller samples
//! (`MAX_SAMPLES_PER_STEP`) or 10^6 plant substeps per fmi2DoStep, so a legal but long step
//! (a sample whose tension distribution is infeasible costs up to about 40 µs instead of
//! 0.5 µs) stays well within the watchdog.
//!
//! Step-like values are drawn from the whole hostile pool: `max_step`, `sample_period` and
//! the communication step h (down to 5e-324 and 1e-300, up to f64::MAX, NaN, ±Inf), half of
//! the time, and from [1e-4, 1] s the other half (so that steps also succeed). After
//! fmi2SetFMUstate of a bit-flipped state was accepted the instance goes on being stepped:
//! restored states are validated with the rules of initialization, so no tolerance is left
//! for them. `CDPR_FUZZ_NARROW=1` draws step-like values from [1e-4, 1] s only, e.g. to
//! compare coverage.
//!
//! `spliced_and_relabelled_states_of_packed_fmus_are_refused` hands each packed plant and
//! controller the states of the others, relabelled (header GUID replaced, equal m included)
//! and spliced (one's parameters with another's inner model). A measured position outside
//! the robot's frame costs about 1 µs per sample (docs/fmu.md, `sample_period`).

// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

mod common;

/// A call's name, status and the reals it handed out.
type Outcome = (&'static str, fmi2Status, Vec<f64>);

use std::ptr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use common::fmu::{Comp, Fmu};
use common::*;
use fmi_rs::fmi2::types::*;

/// SplitMix64: small, seeded, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A value from the hostile pool.
    fn value(&mut self) -> f64 {
        const POOL: [f64; 16] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            -f64::MAX,
            1e300,
            -1e300,
            1e200,
            5e-324,
            -5e-324,
            1e-300,
            f64::MIN_POSITIVE,
            0.0,
            -0.0,
            1e-308,
            1e308,
        ];
        match self.below(3) {
            0 => POOL[self.below(POOL.len())],
            1 => (self.unit() - 0.5) * 20.0,
            _ => (self.unit() - 0.5) * 10f64.powi(self.below(40) as i32 - 20),
        }
    }
    /// A step-like value: with `all`, from the whole pool half of the time; else (and the
    /// other half) from [1e-4, 1] (see the module documentation).
    fn step_like(&mut self, all: bool) -> f64 {
        if all && self.chance(0.5) {
            self.value()
        } else {
            10f64.powf(-4.0 + 4.0 * self.unit())
        }
    }
}

#[derive(Default, Debug)]
struct Counts {
    sequences: u64,
    calls: u64,
    ok: u64,
    warning: u64,
    discard: u64,
    error: u64,
    fatal_by_design: u64,
    steps_after_flipped: u64,
    /// calls that ran longer than 1 s (bounded, legal work: e.g. 10^5 controller samples)
    slow_calls: u64,
    longest_call_ms: u64,
    states_flipped: u64,
    flipped_accepted: u64,
}

/// The watchdog: the start time (ms since `origin`) of the call running now, 0 = none.
struct Watchdog {
    origin: Instant,
    started: Arc<AtomicU64>,
    what: Arc<std::sync::Mutex<String>>,
}

impl Watchdog {
    fn start(limit: Duration) -> Watchdog {
        let origin = Instant::now();
        let started = Arc::new(AtomicU64::new(0));
        let what = Arc::new(std::sync::Mutex::new(String::new()));
        let (s, w) = (started.clone(), what.clone());
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(200));
            let t = s.load(Ordering::SeqCst);
            if t != 0 && origin.elapsed().as_millis() as u64 - t > limit.as_millis() as u64 {
                eprintln!(
                    "FUZZ FAILURE: a call did not return within {limit:?}: {}",
                    w.lock().map(|g| g.clone()).unwrap_or_default()
                );
                std::process::abort();
            }
        });
        Watchdog {
            origin,
            started,
            what,
        }
    }
    fn enter(&self, what: impl FnOnce() -> String) {
        if let Ok(mut g) = self.what.lock() {
            *g = what();
        }
        let now = self.origin.elapsed().as_millis() as u64;
        self.started.store(now.max(1), Ordering::SeqCst);
    }
    /// The call is over: how long it ran.
    fn leave(&self) -> Duration {
        let t = self.started.swap(0, Ordering::SeqCst);
        let now = self.origin.elapsed().as_millis() as u64;
        Duration::from_millis(now.saturating_sub(t))
    }
}

struct Fuzzer<'a> {
    rng: Rng,
    counts: Counts,
    dog: &'a Watchdog,
    all: bool,
    failures: Vec<String>,
    /// The end of the current library's share of the time budget (checked between calls).
    deadline: Instant,
}

/// What the instance under test is in, for the documented tolerances.
struct Case<'a, 'b> {
    comp: &'b Comp<'a>,
    time: f64,
    panic_armed: bool,
    restored_flipped: bool,
    states: Vec<fmi2FMUstate>,
    seq: u64,
}

impl<'a> Case<'a, '_> {
    /// The FMU under test, its C API and the instance.
    fn parts(&self) -> (&'a Fmu, &'a Api, fmi2Component) {
        let fmu = self.comp.fmu;
        (fmu, &fmu.api, self.comp.c)
    }
}

impl Fuzzer<'_> {
    fn vr(&mut self, fmu: &Fmu, ty: &str) -> u32 {
        let of_type: Vec<u32> = fmu
            .vars
            .iter()
            .filter(|v| v.ty == ty)
            .map(|v| v.vr)
            .collect();
        if of_type.is_empty() || self.rng.chance(0.05) {
            self.rng.next() as u32 % 2000
        } else {
            of_type[self.rng.below(of_type.len())]
        }
    }

    fn real_value(&mut self, fmu: &Fmu, vr: u32) -> f64 {
        let name = fmu
            .vars
            .iter()
            .find(|v| v.vr == vr && v.ty == "Real")
            .map(|v| v.name.as_str())
            .unwrap_or("");
        if name == "max_step" || name == "sample_period" {
            self.rng.step_like(self.all)
        } else {
            self.rng.value()
        }
    }

    /// Check a status and the values handed out with it.
    fn check(&mut self, case: &mut Case, f: &str, s: fmi2Status, out: &[f64]) {
        self.counts.calls += 1;
        match s {
            fmi2Status::Ok => self.counts.ok += 1,
            fmi2Status::Warning => self.counts.warning += 1,
            fmi2Status::Discard => self.counts.discard += 1,
            fmi2Status::Error => self.counts.error += 1,
            fmi2Status::Fatal => {
                if case.panic_armed && case.comp.fmu.name.contains("oscillator") {
                    self.counts.fatal_by_design += 1;
                } else {
                    self.failures.push(format!(
                        "{} seq {}: {f} returned fmi2Fatal: {}",
                        case.comp.fmu.name,
                        case.seq,
                        case.comp.text()
                    ));
                }
            }
            _ => self.failures.push(format!(
                "{} seq {}: {f} returned the invalid status {}",
                case.comp.fmu.name, case.seq, s as i32
            )),
        }
        if s <= fmi2Status::Warning {
            if let Some(x) = out.iter().find(|x| !x.is_finite()) {
                self.failures.push(format!(
                    "{} seq {}: {f} returned {s:?} with the non-finite value {x}",
                    case.comp.fmu.name, case.seq
                ));
            }
        }
        if case.comp.has("panic in")
            && !(case.panic_armed && case.comp.fmu.name.contains("oscillator"))
        {
            self.failures.push(format!(
                "{} seq {}: a panic after {f}: {}",
                case.comp.fmu.name,
                case.seq,
                case.comp.text()
            ));
            case.comp.clear();
        }
    }

    /// One random call on `case`.
    fn call(&mut self, case: &mut Case) {
        let fmu = case.comp.fmu;
        let nx = fmu
            .vars
            .iter()
            .filter(|v| v.name.starts_with("der("))
            .count();
        let pick = self.rng.below(24);
        let name = format!("call {pick}");
        self.dog
            .enter(|| format!("{} seq {}: {name}", fmu.name, case.seq));
        let (f, s, out) = match pick {
            0..=10 => self.scalar_call(case, pick),
            11..=13 => self.step_call(case, pick),
            14..=18 => self.vector_or_mode_call(case, pick, nx),
            _ => self.state_or_end_call(case, pick),
        };
        let took = self.dog.leave();
        if took > Duration::from_secs(1) {
            self.counts.slow_calls += 1;
        }
        self.counts.longest_call_ms = self.counts.longest_call_ms.max(took.as_millis() as u64);
        self.check(case, f, s, &out);
    }

    /// One random call of setup, initialization and the scalar get/set calls (picks 0 to 10).
    fn scalar_call(&mut self, case: &mut Case, pick: usize) -> Outcome {
        let (fmu, api, c) = case.parts();
        // SAFETY (whole match): every pointer passed points to a live buffer of the length
        // passed with it; `c` is the live instance of `api`; states are ones this instance
        // returned and has not freed.
        unsafe {
            match pick {
                0 => {
                    let tol = self.rng.value();
                    let start = if self.rng.chance(0.8) {
                        0.0
                    } else {
                        self.rng.value()
                    };
                    let s = (api.fmi2SetupExperiment)(
                        c,
                        self.rng.chance(0.5) as i32,
                        tol,
                        start,
                        self.rng.chance(0.3) as i32,
                        self.rng.value(),
                    );
                    if s == fmi2Status::Ok {
                        case.time = start;
                    }
                    ("fmi2SetupExperiment", s, vec![])
                }
                1 => (
                    "fmi2EnterInitializationMode",
                    (api.fmi2EnterInitializationMode)(c),
                    vec![],
                ),
                2 => (
                    "fmi2ExitInitializationMode",
                    (api.fmi2ExitInitializationMode)(c),
                    vec![],
                ),
                3..=5 => {
                    let n = 1 + self.rng.below(4);
                    let vrs: Vec<u32> = (0..n).map(|_| self.vr(fmu, "Real")).collect();
                    let vals: Vec<f64> = vrs.iter().map(|vr| self.real_value(fmu, *vr)).collect();
                    (
                        "fmi2SetReal",
                        (api.fmi2SetReal)(c, vrs.as_ptr(), n, vals.as_ptr()),
                        vec![],
                    )
                }
                6 | 7 => {
                    let n = 1 + self.rng.below(8);
                    let vrs: Vec<u32> = (0..n).map(|_| self.vr(fmu, "Real")).collect();
                    let mut v = vec![0.0; n];
                    let s = (api.fmi2GetReal)(c, vrs.as_ptr(), n, v.as_mut_ptr());
                    ("fmi2GetReal", s, v)
                }
                8 => {
                    let ty = if self.rng.chance(0.5) {
                        "Integer"
                    } else {
                        "Enumeration"
                    };
                    let vr = self.vr(fmu, ty);
                    let v = match self.rng.below(4) {
                        0 => i32::MIN,
                        1 => i32::MAX,
                        2 => -1,
                        _ => self.rng.below(5) as i32,
                    };
                    (
                        "fmi2SetInteger",
                        (api.fmi2SetInteger)(c, &vr, 1, &v),
                        vec![],
                    )
                }
                9 => {
                    let vr = self.vr(fmu, "Boolean");
                    let v = self.rng.next() as i32;
                    let v = if fmu.name.contains("oscillator") {
                        0
                    } else {
                        v
                    };
                    (
                        "fmi2SetBoolean",
                        (api.fmi2SetBoolean)(c, &vr, 1, &v),
                        vec![],
                    )
                }
                10 => {
                    let (vr, mut v, mut b) = (self.vr(fmu, "Integer"), 0, 0);
                    let s1 = (api.fmi2GetInteger)(c, &vr, 1, &mut v);
                    let vr = self.vr(fmu, "Boolean");
                    let s2 = (api.fmi2GetBoolean)(c, &vr, 1, &mut b);
                    ("fmi2GetInteger/Boolean", s1.max(s2), vec![])
                }
                _ => unreachable!("pick {pick} is not one of this group's"),
            }
        }
    }

    /// One random call of fmi2DoStep with a hostile or step-like h (picks 11 to 13).
    fn step_call(&mut self, case: &mut Case, pick: usize) -> Outcome {
        let (fmu, api, c) = case.parts();
        // SAFETY (whole match): every pointer passed points to a live buffer of the length
        // passed with it; `c` is the live instance of `api`; states are ones this instance
        // returned and has not freed.
        unsafe {
            match pick {
                11..=13 => {
                    if case.restored_flipped {
                        self.counts.steps_after_flipped += 1;
                    }
                    const REFUSED: [f64; 6] =
                        [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
                    let h = if self.rng.chance(0.1) {
                        REFUSED[self.rng.below(REFUSED.len())]
                    } else {
                        self.rng.step_like(self.all)
                    };
                    let t = if self.rng.chance(0.9) {
                        case.time
                    } else {
                        self.rng.value()
                    };
                    self.dog.enter(|| {
                        format!(
                            "{} seq {}: fmi2DoStep(t = {t:e}, h = {h:e})",
                            fmu.name, case.seq
                        )
                    });
                    let s = (api.fmi2DoStep)(c, t, h, fmi2True);
                    if s == fmi2Status::Ok {
                        case.time = t + h;
                    }
                    ("fmi2DoStep", s, vec![])
                }
                _ => unreachable!("pick {pick} is not one of this group's"),
            }
        }
    }

    /// One random call of the Model Exchange vectors, time and mode calls (picks 14 to 18).
    fn vector_or_mode_call(&mut self, case: &mut Case, pick: usize, nx: usize) -> Outcome {
        let (_, api, c) = case.parts();
        // SAFETY (whole match): every pointer passed points to a live buffer of the length
        // passed with it; `c` is the live instance of `api`; states are ones this instance
        // returned and has not freed.
        unsafe {
            match pick {
                14 => {
                    let mut v = 0.0;
                    let s = (api.fmi2GetRealStatus)(c, self.rng.below(5) as i32 - 1, &mut v);
                    ("fmi2GetRealStatus", s, vec![v])
                }
                15 => {
                    let n = if self.rng.chance(0.9) {
                        nx
                    } else {
                        self.rng.below(20)
                    };
                    let mut v = vec![0.0; n];
                    let s = match self.rng.below(4) {
                        0 => (api.fmi2GetDerivatives)(c, v.as_mut_ptr(), n),
                        1 => (api.fmi2GetContinuousStates)(c, v.as_mut_ptr(), n),
                        2 => (api.fmi2GetNominalsOfContinuousStates)(c, v.as_mut_ptr(), n),
                        _ => (api.fmi2GetEventIndicators)(c, v.as_mut_ptr(), 0),
                    };
                    ("fmi2Get<vector>", s, v)
                }
                16 => {
                    let n = if self.rng.chance(0.9) {
                        nx
                    } else {
                        self.rng.below(20)
                    };
                    let v: Vec<f64> = (0..n).map(|_| self.rng.value()).collect();
                    (
                        "fmi2SetContinuousStates",
                        (api.fmi2SetContinuousStates)(c, v.as_ptr(), n),
                        vec![],
                    )
                }
                17 => {
                    let t = self.rng.value();
                    ("fmi2SetTime", (api.fmi2SetTime)(c, t), vec![])
                }
                18 => {
                    let s = match self.rng.below(4) {
                        0 => (api.fmi2EnterEventMode)(c),
                        1 => (api.fmi2EnterContinuousTimeMode)(c),
                        2 => {
                            let mut info = std::mem::zeroed::<fmi2EventInfo>();
                            (api.fmi2NewDiscreteStates)(c, &mut info)
                        }
                        _ => {
                            let (mut e, mut t) = (0, 0);
                            (api.fmi2CompletedIntegratorStep)(c, fmi2True, &mut e, &mut t)
                        }
                    };
                    ("ME mode function", s, vec![])
                }
                _ => unreachable!("pick {pick} is not one of this group's"),
            }
        }
    }

    /// One random call of the FMU-state calls, then terminate/reset/cancel (picks 19 and up).
    fn state_or_end_call(&mut self, case: &mut Case, pick: usize) -> Outcome {
        let (_, api, c) = case.parts();
        // SAFETY (whole match): every pointer passed points to a live buffer of the length
        // passed with it; `c` is the live instance of `api`; states are ones this instance
        // returned and has not freed.
        unsafe {
            match pick {
                19 => {
                    let mut st: fmi2FMUstate = ptr::null_mut();
                    let s = (api.fmi2GetFMUstate)(c, &mut st);
                    if s == fmi2Status::Ok && !st.is_null() {
                        case.states.push(st);
                    }
                    ("fmi2GetFMUstate", s, vec![])
                }
                20 => {
                    if case.states.is_empty() {
                        ("(no state)", fmi2Status::Ok, vec![])
                    } else {
                        let st = case.states[self.rng.below(case.states.len())];
                        ("fmi2SetFMUstate", (api.fmi2SetFMUstate)(c, st), vec![])
                    }
                }
                21 => {
                    // serialize, flip bits (or not), deserialize, set
                    if case.states.is_empty() {
                        ("(no state)", fmi2Status::Ok, vec![])
                    } else {
                        let st = case.states[self.rng.below(case.states.len())];
                        let mut size = 0usize;
                        let s = (api.fmi2SerializedFMUstateSize)(c, st, &mut size);
                        if s != fmi2Status::Ok {
                            ("fmi2SerializedFMUstateSize", s, vec![])
                        } else {
                            let mut bytes = vec![0u8; size];
                            let s = (api.fmi2SerializeFMUstate)(c, st, bytes.as_mut_ptr(), size);
                            let flip = self.rng.chance(0.7) && size > 0;
                            if flip {
                                self.counts.states_flipped += 1;
                                for _ in 0..1 + self.rng.below(4) {
                                    let bit = self.rng.below(size * 8);
                                    bytes[bit / 8] ^= 1 << (bit % 8);
                                }
                            }
                            let len = if self.rng.chance(0.1) {
                                self.rng.below(size + 1)
                            } else {
                                size
                            };
                            let mut new: fmi2FMUstate = ptr::null_mut();
                            let s2 =
                                (api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr(), len, &mut new);
                            let mut s3 = fmi2Status::Ok;
                            if s2 == fmi2Status::Ok && !new.is_null() {
                                case.states.push(new);
                                s3 = (api.fmi2SetFMUstate)(c, new);
                                if s3 == fmi2Status::Ok && flip {
                                    self.counts.flipped_accepted += 1;
                                    case.restored_flipped = true;
                                }
                            }
                            ("fmi2(De)SerializeFMUstate+Set", s.max(s2).max(s3), vec![])
                        }
                    }
                }
                22 => {
                    if case.states.is_empty() {
                        ("(no state)", fmi2Status::Ok, vec![])
                    } else {
                        let k = self.rng.below(case.states.len());
                        let mut st = case.states[k];
                        let s = (api.fmi2FreeFMUstate)(c, &mut st);
                        if s == fmi2Status::Ok {
                            case.states.swap_remove(k);
                        }
                        ("fmi2FreeFMUstate", s, vec![])
                    }
                }
                _ => {
                    let s = match self.rng.below(3) {
                        0 => (api.fmi2Terminate)(c),
                        1 => {
                            let s = (api.fmi2Reset)(c);
                            if s == fmi2Status::Ok {
                                case.time = 0.0;
                                case.restored_flipped = false;
                                case.panic_armed = false;
                            }
                            s
                        }
                        _ => (api.fmi2CancelStep)(c),
                    };
                    ("fmi2Terminate/Reset/CancelStep", s, vec![])
                }
            }
        }
    }

    fn sequence(&mut self, fmu: &Fmu, seq: u64, calls: usize) {
        self.counts.sequences += 1;
        let ty = if self.rng.chance(0.5) { 1 } else { 0 };
        self.dog
            .enter(|| format!("{} seq {seq}: fmi2Instantiate", fmu.name));
        let comp = fmu.instantiate("fuzz", ty);
        self.dog.leave();
        let Some(comp) = comp else {
            return; // an adapter without ME
        };
        let mut case = Case {
            comp: &comp,
            time: 0.0,
            panic_armed: false,
            restored_flipped: false,
            states: Vec::new(),
            seq,
        };
        // half the sequences start from a proper initialization
        if self.rng.chance(0.5) {
            let s = comp.init();
            self.check(&mut case, "initialization", s, &[]);
        }
        for _ in 0..calls {
            if Instant::now() > self.deadline {
                break;
            }
            self.call(&mut case);
        }
        // half the states are left to fmi2FreeInstance
        for st in case.states.iter_mut() {
            if self.rng.chance(0.5) {
                // SAFETY: a live state of this instance
                unsafe { (fmu.api.fmi2FreeFMUstate)(comp.c, st) };
            }
        }
        self.dog
            .enter(|| format!("{} seq {seq}: fmi2FreeInstance", fmu.name));
        drop(comp);
        self.dog.leave();
    }
}

#[test]
fn fuzz_the_c_api_of_the_example_and_the_three_fmus() {
    let seed = std::env::var("CDPR_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x11c0_ffee_u64);
    let budget: f64 = std::env::var("CDPR_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(40.0);
    let max_sequences: u64 = std::env::var("CDPR_FUZZ_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(8000);
    let all = std::env::var_os("CDPR_FUZZ_NARROW").is_none();
    // the slowest last: the time the others leave over goes to it
    let libs = [
        example_library(),
        workspace_library("cdpr-fmu-reference", "cdpr_fmu_reference"),
        workspace_library("cdpr-fmu-plant", "cdpr_fmu_plant"),
        workspace_library("cdpr-fmu-controller", "cdpr_fmu_controller"),
    ];
    let start = Instant::now();
    let dog = Watchdog::start(Duration::from_secs(30));
    let mut fuzzer = Fuzzer {
        rng: Rng(seed),
        counts: Counts::default(),
        dog: &dog,
        all,
        failures: Vec::new(),
        deadline: Instant::now(),
    };
    println!("fuzz: seed {seed} (CDPR_FUZZ_SEED), budget {budget} s, all values: {all}");
    for (i, lib) in libs.iter().enumerate() {
        let fmu = Fmu::load(lib);
        // each library its own stream: what it is fed does not depend on how far the
        // libraries before it got in their time
        fuzzer.rng = Rng(seed ^ (i as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        // this library's share: what is left of the budget over the libraries left
        let share = (budget - start.elapsed().as_secs_f64()).max(0.0) / (libs.len() - i) as f64;
        let before = fuzzer.counts.calls;
        let t0 = Instant::now();
        fuzzer.deadline = t0 + Duration::from_secs_f64(share);
        let mut seq = 0;
        while seq < max_sequences / libs.len() as u64 && Instant::now() < fuzzer.deadline {
            let calls = 5 + fuzzer.rng.below(40);
            fuzzer.sequence(&fmu, seq, calls);
            seq += 1;
            if fuzzer.failures.len() > 20 {
                break;
            }
        }
        println!(
            "fuzz: {}: {seq} sequences, {} calls in {:.1} s",
            fmu.name,
            fuzzer.counts.calls - before,
            t0.elapsed().as_secs_f64()
        );
    }
    println!("fuzz: seed {seed}: {:?}", fuzzer.counts);
    assert!(
        fuzzer.counts.ok > 0 && fuzzer.counts.error > 0,
        "the fuzzer must reach both outcomes"
    );
    assert!(
        fuzzer.failures.is_empty(),
        "fuzz seed {seed}: {} failures, first ones:\n{}",
        fuzzer.failures.len(),
        fuzzer.failures[..fuzzer.failures.len().min(5)].join("\n\n")
    );
}

/// A serialized state (format of `fmi2_export::fmustate`) split into its GUID and payload.
fn split_state(bytes: &[u8]) -> (&[u8], &[u8]) {
    let n = usize::from(u16::from_le_bytes([bytes[10], bytes[11]]));
    let p = u64::from_le_bytes(bytes[12 + n..20 + n].try_into().unwrap()) as usize;
    (&bytes[12..12 + n], &bytes[20 + n..20 + n + p])
}

/// A serialized state with `guid` in its header and `payload`.
fn join_state(guid: &[u8], payload: &[u8]) -> Vec<u8> {
    let mut out = b"FMI2FMUS".to_vec();
    out.extend_from_slice(&2u16.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u16).to_le_bytes());
    out.extend_from_slice(guid);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// States of one declaration passed to another, as a hostile importer would. For
/// the plant and the controller of the paper and of the FMUs packed for hall12 (12 cables),
/// CoGiRo and the MPI simulator (8 cables, as the paper's):
/// * relabelled: a state whose header GUID is replaced by the other declaration's (equal m
///   included: CoGiRo → paper, MPI → paper, paper → CoGiRo);
/// * spliced: the other instance's own state (its parameters and inputs) with the inner
///   model (the plant or controller built at initialization) of this one. A state's payload
///   ends with the inner model and then `trailer` bytes (0 for the plant, 1 for the
///   controller: its `long_step_warned`); the splice point is found as the length of a state
///   saved before initialization, whose inner model is `None` (one byte); every trailer up
///   to 2 is tried.
///
/// Each must be refused by fmi2DeSerializeFMUstate (fmi2Error, "the FMU state is refused"),
/// the instance unchanged and usable; a state of its own is accepted (the check can pass).
#[test]
fn spliced_and_relabelled_states_of_packed_fmus_are_refused() {
    let robots = ["paper", "hall12", "cogiro", "mpi-crs"];
    for (package, stem) in [
        ("cdpr-fmu-plant", "cdpr_fmu_plant"),
        ("cdpr-fmu-controller", "cdpr_fmu_controller"),
    ] {
        let fmu = Fmu::load(&workspace_library(package, stem));
        // (instance, state before initialization, state after three steps)
        let mut units = Vec::new();
        for robot in robots {
            // the paper's FMU carries no resources
            let (guid, uri) = if robot == "paper" {
                (fmu.guid.clone(), None)
            } else {
                let (dir, uri) = packed_resources(robot, robot);
                (fmu.guid_for(&dir).unwrap(), Some(uri))
            };
            let comp = fmu
                .instantiate_at(robot, 1, &guid, uri.as_deref().map(str::as_bytes), true)
                .unwrap_or_else(|log| panic!("{}: {robot}: {log:?}", fmu.name));
            let pre = comp.serialized_state();
            assert_eq!(comp.init(), fmi2Status::Ok, "{}", comp.text());
            for k in 0..3 {
                assert_eq!(
                    comp.do_step(k as f64 * 1e-3, 1e-3),
                    fmi2Status::Ok,
                    "{}",
                    comp.text()
                );
            }
            let post = comp.serialized_state();
            units.push((robot, comp, pre, post));
        }
        for (b, (rb, comp, _, own)) in units.iter().enumerate() {
            // its own state is accepted
            assert_eq!(comp.restore(own), fmi2Status::Ok, "{rb}: {}", comp.text());
            let (guid_b, payload_b) = split_state(own);
            for (a, (ra, _, pre_a, post_a)) in units.iter().enumerate() {
                if a == b {
                    continue;
                }
                let (_, payload_a) = split_state(post_a);
                let mut forged = vec![(
                    format!("{ra} relabelled as {rb}"),
                    join_state(guid_b, payload_a),
                )];
                let (_, pre_payload_a) = split_state(pre_a);
                for trailer in 0..=2 {
                    // b's outer part: as long as a state of b before initialization, less
                    // its `None` and trailer
                    let (_, pre_b) = split_state(&units[b].2);
                    let (Some(outer_b), Some(at)) = (
                        (pre_b.len()).checked_sub(1 + trailer),
                        (pre_payload_a.len()).checked_sub(1 + trailer),
                    ) else {
                        continue;
                    };
                    let mut spliced = payload_b[..outer_b].to_vec();
                    spliced.extend_from_slice(&payload_a[at..]);
                    forged.push((
                        format!("{rb}'s parameters with {ra}'s inner model (trailer {trailer})"),
                        join_state(guid_b, &spliced),
                    ));
                }
                for (what, bytes) in forged {
                    comp.clear();
                    let s = comp.restore(&bytes);
                    assert_eq!(
                        s,
                        fmi2Status::Error,
                        "{}: {what}: accepted ({s:?}): {}",
                        fmu.name,
                        comp.text()
                    );
                    assert!(
                        comp.has("the FMU state is refused") || comp.has("cannot be decoded"),
                        "{}: {what}: {}",
                        fmu.name,
                        comp.text()
                    );
                    assert!(!comp.has("panic"), "{}: {what}: {}", fmu.name, comp.text());
                }
            }
            // unchanged and usable
            comp.clear();
            assert_eq!(
                comp.do_step(3e-3, 1e-3),
                fmi2Status::Ok,
                "{rb}: {}",
                comp.text()
            );
            assert_eq!(comp.restore(own), fmi2Status::Ok, "{rb}: {}", comp.text());
        }
        // the splices that decoded were refused for what they are
        drop(units);
    }
}
