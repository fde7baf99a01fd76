//! Read the description of a model from its built shared library.
//!
//! [`crate::export_fmu!`] also exports four `extern "C"` functions returning static strings:
//! `fmi2_export_model_description`, `fmi2_export_documentation`, `fmi2_export_model_identifier`
//! and `fmi2_export_problems`. [`read_library`] loads a library and calls them, so a packer
//! gets exactly the modelDescription.xml that belongs to the binary, without linking the
//! adapter crates (which would clash on the `fmi2…` symbols).

use std::ffi::{c_char, CStr};
use std::path::{Path, PathBuf};

/// Why a shared library's description could not be read ([`read_library`],
/// [`read_library_configured`], and `fmi3_export::read_library`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum IntrospectError {
    /// The library could not be loaded.
    #[error("cannot load {}: {message}", path.display())]
    Load {
        /// The library.
        path: PathBuf,
        /// The loader's message.
        message: String,
    },
    /// The library lacks a symbol of the export layer.
    #[error("{} has no symbol {symbol} ({hint}): {message}", path.display())]
    NoSymbol {
        /// The library.
        path: PathBuf,
        /// The symbol.
        symbol: String,
        /// What its absence suggests.
        hint: &'static str,
        /// The loader's message.
        message: String,
    },
    /// A description function returned NULL (it panicked).
    #[error("{symbol} of {} failed (panicked)", path.display())]
    Panicked {
        /// The library.
        path: PathBuf,
        /// The function.
        symbol: String,
    },
    /// The resources folder's path holds a NUL byte.
    #[error("{}: a path with a NUL byte", dir.display())]
    NulInPath {
        /// The folder.
        dir: PathBuf,
    },
    /// The model refused the configuration in the folder.
    #[error("{}: the configuration in {}: {why}", path.display(), dir.display())]
    Refused {
        /// The library.
        path: PathBuf,
        /// The resources folder.
        dir: PathBuf,
        /// The model's reason.
        why: String,
    },
    /// The model found no configuration in the folder.
    #[error("{}: the model finds no configuration in {}", path.display(), dir.display())]
    NoConfiguration {
        /// The library.
        path: PathBuf,
        /// The resources folder.
        dir: PathBuf,
    },
    /// The library's description function reported an error (FMI 3.0).
    #[error("{}: {message}", path.display())]
    Described {
        /// The library.
        path: PathBuf,
        /// The library's message.
        message: String,
    },
}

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

/// A shared library built with this layer (or fmi3-export's), loaded, with the errors of
/// [`IntrospectError`] naming it: what [`read_library`] and `fmi3_export::read_library`
/// read a description through.
#[derive(Debug)]
pub struct Loaded {
    lib: libloading::Library,
    path: PathBuf,
}

impl Loaded {
    /// Load the library at `path`. Loading a library runs its initializers; only load
    /// libraries you built.
    pub fn open(path: &Path) -> Result<Self, IntrospectError> {
        // SAFETY: loading a shared library runs its initialization code; the caller only
        // passes libraries built from this workspace (Rust cdylibs without custom
        // initializers).
        let lib = unsafe { libloading::Library::new(path) }.map_err(|e| IntrospectError::Load {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Ok(Loaded {
            lib,
            path: path.to_path_buf(),
        })
    }

    /// The library's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The symbol `symbol` (valid while `self` lives); `hint` says what its absence suggests.
    ///
    /// # Safety
    /// `T` is the type the symbol has (a function pointer type of the export layer).
    pub unsafe fn symbol<T>(
        &self,
        symbol: &str,
        hint: &'static str,
    ) -> Result<libloading::Symbol<'_, T>, IntrospectError> {
        // SAFETY: the caller's contract: `T` is the symbol's type.
        unsafe { self.lib.get::<T>(symbol.as_bytes()) }.map_err(|e| IntrospectError::NoSymbol {
            path: self.path.clone(),
            symbol: symbol.to_string(),
            hint,
            message: e.to_string(),
        })
    }
}

/// `dir` as a C string (the argument of the description functions).
pub fn c_path(dir: &Path) -> Result<std::ffi::CString, IntrospectError> {
    std::ffi::CString::new(dir.to_string_lossy().as_bytes()).map_err(|_| {
        IntrospectError::NulInPath {
            dir: dir.to_path_buf(),
        }
    })
}

/// Load `path` and read its [`LibraryDescription`].
///
/// Loading a library runs its initializers; only load libraries you built.
pub fn read_library(path: &Path) -> Result<LibraryDescription, IntrospectError> {
    read(path, None)
}

/// Load `path` and read its [`LibraryDescription`] for the configuration in the folder
/// `resource_dir` (the `resources` folder the FMU will carry, [`crate::Model::configuration`]):
/// an error names the library and why the model refused the configuration, or says that it
/// found none there.
pub fn read_library_configured(
    path: &Path,
    resource_dir: &Path,
) -> Result<LibraryDescription, IntrospectError> {
    read(path, Some(resource_dir))
}

fn read(path: &Path, resource_dir: Option<&Path>) -> Result<LibraryDescription, IntrospectError> {
    let lib = Loaded::open(path)?;
    let get = |symbol: &str| -> Result<String, IntrospectError> {
        // SAFETY: the symbol, when present, was emitted by export_fmu! with exactly this
        // signature: `extern "C" fn() -> *const c_char`.
        let f = unsafe {
            lib.symbol::<unsafe extern "C" fn() -> *const c_char>(
                symbol,
                "not built with export_fmu!?",
            )
        }?;
        // SAFETY: the function takes no argument and returns a pointer to a static string.
        let p = unsafe { f() };
        if p.is_null() {
            return Err(IntrospectError::Panicked {
                path: path.to_path_buf(),
                symbol: symbol.to_string(),
            });
        }
        // SAFETY: non-NULL pointer to a NUL-terminated string owned by a `static` of the
        // library, which stays loaded while `lib` lives; it is copied before `lib` is dropped.
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    if let Some(dir) = resource_dir {
        let c_dir = c_path(dir)?;
        // SAFETY: the symbol, when present, was emitted by export_fmu! with exactly this
        // signature: `unsafe extern "C" fn(*const c_char, i32) -> *const c_char`.
        let describe = unsafe {
            lib.symbol::<unsafe extern "C" fn(*const c_char, i32) -> *const c_char>(
                "fmi2_export_describe",
                "built with an older fmi2-export?",
            )
        }?;
        let text = |what: i32| -> Option<String> {
            // SAFETY: `c_dir` is NUL-terminated and outlives the call.
            let p = unsafe { describe(c_dir.as_ptr(), what) };
            // SAFETY: non-NULL pointers are NUL-terminated strings the library keeps until it
            // is unloaded; each is copied before `lib` is dropped.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        if let Some(e) = text(4) {
            return Err(IntrospectError::Refused {
                path: path.to_path_buf(),
                dir: dir.to_path_buf(),
                why: e,
            });
        }
        let xml = text(0).ok_or_else(|| IntrospectError::NoConfiguration {
            path: path.to_path_buf(),
            dir: dir.to_path_buf(),
        })?;
        let problems = text(3).unwrap_or_default();
        return Ok(LibraryDescription {
            model_identifier: text(2).unwrap_or_default(),
            model_description: xml,
            documentation: text(1).unwrap_or_default(),
            problems: problems
                .lines()
                .map(str::to_owned)
                .filter(|l| !l.is_empty())
                .collect(),
        });
    }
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
