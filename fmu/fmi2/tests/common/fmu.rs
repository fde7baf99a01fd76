//! Any FMU library of the workspace, loaded with its own `dlopen` (the example and the three
//! cdpr adapters), and instances whose log is freed with them (no leak per instance, so
//! memory can be measured across load/unload cycles).
#![allow(dead_code)]

use std::ffi::{c_void, CString};
use std::ptr;
use std::sync::Mutex;

use fmi_rs::fmi2::types::*;

use super::{guid, load_api, model_description, variables, Api, Log, Msg, VarDesc};

/// A loaded FMU library and its variables.
pub struct Fmu {
    pub api: Api,
    pub vars: Vec<VarDesc>,
    pub guid: String,
    pub name: String,
}

impl Fmu {
    /// dlopen `path` (a fresh load; dropping the `Fmu` unloads it).
    pub fn load(path: &std::path::Path) -> Fmu {
        let api = load_api(path);
        let xml = model_description(&api);
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Fmu {
            vars: variables(&xml),
            guid: guid(&xml),
            api,
            name,
        }
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.name))
            .vr
    }

    /// Instantiate (`ty`: 0 = ME, 1 = CS); `None` when the FMU refuses.
    pub fn instantiate(&self, name: &str, ty: i32) -> Option<Comp<'_>> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let mut cb = Box::new(fmi2CallbackFunctions {
            logger: super::collect,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        super::proxy(&mut cb);
        let name = CString::new(name).unwrap();
        let guid = CString::new(self.guid.clone()).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                name.as_ptr(),
                ty,
                guid.as_ptr(),
                ptr::null(),
                &*cb as *const fmi2CallbackFunctions as *const c_void,
                fmi2False,
                fmi2False,
            )
        };
        (!c.is_null()).then(|| Comp {
            fmu: self,
            c,
            log,
            _cb: cb,
        })
    }
}

/// An instance of a loaded [`Fmu`], freed on drop (then its log).
pub struct Comp<'a> {
    pub fmu: &'a Fmu,
    pub c: fmi2Component,
    pub log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Drop for Comp<'_> {
    fn drop(&mut self) {
        // SAFETY: c was returned by fmi2Instantiate and is freed once
        unsafe { (self.fmu.api.fmi2FreeInstance)(self.c) }
    }
}

impl Comp<'_> {
    pub fn api(&self) -> &Api {
        &self.fmu.api
    }
    pub fn messages(&self) -> Vec<Msg> {
        self.log.lock().unwrap().clone()
    }
    pub fn has(&self, needle: &str) -> bool {
        self.log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.message.contains(needle))
    }
    pub fn text(&self) -> String {
        self.messages()
            .iter()
            .map(|m| m.message.clone())
            .collect::<Vec<_>>()
            .join("\n")
    }
    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }
    /// setup(0), enter and exit initialization: the status of the first call not OK.
    pub fn init(&self) -> fmi2Status {
        // SAFETY: live instance
        unsafe {
            let s = (self.api().fmi2SetupExperiment)(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
            if s != fmi2Status::Ok {
                return s;
            }
            let s = (self.api().fmi2EnterInitializationMode)(self.c);
            if s != fmi2Status::Ok {
                return s;
            }
            (self.api().fmi2ExitInitializationMode)(self.c)
        }
    }
    pub fn get_real(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: arrays of vrs.len() elements
        let s =
            unsafe { (self.api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        // SAFETY: arrays of vrs.len() elements
        unsafe { (self.api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        self.set_real(&[self.fmu.vr(name)], &[value])
    }
    pub fn get(&self, name: &str) -> (fmi2Status, f64) {
        let (s, v) = self.get_real(&[self.fmu.vr(name)]);
        (s, v[0])
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, fmi2True) }
    }
}
