//! Read the description of a model from its built shared library.
//!
//! [`crate::export_fmu!`] also exports four `extern "C"` functions returning static strings:
//! `fmi2_export_model_description`, `fmi2_export_documentation`, `fmi2_export_model_identifier`
//! and `fmi2_export_problems`. [`read_library`] loads a library and calls them, so a packer
//! gets exactly the modelDescription.xml that belongs to the binary, without linking the
//! adapter crates (which would clash on the `fmi2…` symbols).

use std::ffi::{c_char, CStr};
use std::path::Path;

/// What a shared library built with [`crate::export_fmu!`] says about its model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LibraryDescription {
    /// modelIdentifier (the file name the library must have inside the FMU).
    pub model_identifier: String,
    /// modelDescription.xml.
    pub model_description: String,
    /// documentation/index.html.
    pub documentation: String,
    /// Problems of the model table ([`crate::check::check`]); empty = consistent.
    pub problems: Vec<String>,
}

/// Load `path` and read its [`LibraryDescription`].
///
/// Loading a library runs its initializers; only load libraries you built.
pub fn read_library(path: &Path) -> Result<LibraryDescription, String> {
    // SAFETY: loading a shared library runs its initialization code; the caller only passes
    // libraries built from this workspace (Rust cdylibs without custom initializers).
    let lib = unsafe { libloading::Library::new(path) }
        .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
    let get = |symbol: &str| -> Result<String, String> {
        // SAFETY: the symbol, when present, was emitted by export_fmu! with exactly this
        // signature: `extern "C" fn() -> *const c_char`.
        let f = unsafe { lib.get::<unsafe extern "C" fn() -> *const c_char>(symbol.as_bytes()) }
            .map_err(|e| {
                format!(
                    "{} has no symbol {symbol} (not built with export_fmu!?): {e}",
                    path.display()
                )
            })?;
        // SAFETY: the function takes no argument and returns a pointer to a static string.
        let p = unsafe { f() };
        if p.is_null() {
            return Err(format!("{symbol} of {} failed (panicked)", path.display()));
        }
        // SAFETY: non-NULL pointer to a NUL-terminated string owned by a `static` of the
        // library, which stays loaded while `lib` lives; it is copied before `lib` is dropped.
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let problems = get("fmi2_export_problems")?;
    Ok(LibraryDescription {
        model_identifier: get("fmi2_export_model_identifier")?,
        model_description: get("fmi2_export_model_description")?,
        documentation: get("fmi2_export_documentation")?,
        problems: problems
            .lines()
            .map(str::to_owned)
            .filter(|l| !l.is_empty())
            .collect(),
    })
}
