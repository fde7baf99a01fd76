//! The errors of the packer, [`PackError`].

use std::path::{Path, PathBuf};

use fmi_rs::model_description::ModelDescriptionError;

/// An error while packing FMUs or writing an SSP. A variant that wraps another error
/// (`Io`, `Zip`, `ModelDescription`) says what was being done in its message and keeps the
/// cause as its [`source`](std::error::Error::source): print the chain (`{:#}` of an
/// `anyhow::Error`, or walk the sources) to see both.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    /// A file or folder could not be read, written or created.
    #[error("{what}")]
    Io {
        /// What was being done, with the path (`cannot create fmu/x`).
        what: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// A zip archive (an FMU, an SSP) could not be read or written.
    #[error("{what}")]
    Zip {
        /// What was being done, with the path (`fmu/x.fmu is not a zip archive`).
        what: String,
        /// The cause.
        #[source]
        source: zip::result::ZipError,
    },
    /// The modelDescription.xml of an FMU does not parse.
    #[error("modelDescription.xml of {}", fmu.display())]
    ModelDescription {
        /// The FMU.
        fmu: PathBuf,
        /// The cause.
        #[source]
        source: ModelDescriptionError,
    },
    /// A shared library could not be loaded or described.
    #[error(transparent)]
    Library(#[from] fmi2_export::introspect::IntrospectError),
    /// The FMI 3.0 documentation page of a library's description could not be written.
    #[error("{}: the FMI 3.0 documentation", library.display())]
    Documentation {
        /// The shared library.
        library: PathBuf,
        /// The cause.
        #[source]
        source: fmi3_export::docs::DocsError,
    },
    /// A library refused the configuration of the FMUs' `resources/`.
    #[error("{}: the configuration in {resources}: {detail}", library.display())]
    Configuration {
        /// The shared library.
        library: PathBuf,
        /// The resources, as [`Resources::name`](crate::Resources::name) names them.
        resources: String,
        /// Why the library refused it.
        detail: String,
    },
    /// A model description with problems ([`fmi2_export::check::check`]).
    #[error("the model description {of} is inconsistent:\n  {}", problems.join("\n  "))]
    Inconsistent {
        /// Whose: `of 'Model'` or `in path/lib.so`.
        of: String,
        /// One line each.
        problems: Vec<String>,
    },
    /// The project's three FMU libraries are not where the packer looked.
    #[error(
        "the FMU libraries were not found; looked at\n  {}\nbuild them with \
         `cargo build --release {}` in the cdpr sources and pass --lib-dir \
         <sources>/target/release (or set {})",
        looked.join("\n  "),
        crates.join(" "),
        crate::cli::LIB_DIR_VAR
    )]
    LibrariesNotFound {
        /// Each place looked at and what it lacked.
        looked: Vec<String>,
        /// The `-p crate` arguments that build them.
        crates: Vec<String>,
    },
    /// A connection of an SSP that cannot be made.
    #[error("connection {from} -> {to}: {problem}")]
    Connection {
        /// `component.variable` of the start.
        from: String,
        /// `component.variable` of the end.
        to: String,
        /// What is wrong with it.
        problem: String,
    },
    /// Options of `cdpr-pack` that do not go together.
    #[error("{0}")]
    Options(String),
    /// Inputs the packer refuses (a file that is not what it should be, two FMUs of one
    /// name, FMUs of different robots in one system, …), said in words.
    #[error("{0}")]
    Refused(String),
}

/// Result of the packing functions.
pub type Result<T> = std::result::Result<T, PackError>;

impl PackError {
    /// The [`PackError::Refused`] of this message, as an `Err`.
    pub(crate) fn refused<T>(message: impl Into<String>) -> Result<T> {
        Err(PackError::Refused(message.into()))
    }

    /// A closure for `map_err` making an [`PackError::Io`] of what `what` says.
    pub(crate) fn io(what: impl FnOnce() -> String) -> impl FnOnce(std::io::Error) -> Self {
        move |source| PackError::Io {
            what: what(),
            source,
        }
    }

    /// A closure for `map_err` making a [`PackError::Zip`] of what `what` says.
    pub(crate) fn zip(what: impl FnOnce() -> String) -> impl FnOnce(zip::result::ZipError) -> Self {
        move |source| PackError::Zip {
            what: what(),
            source,
        }
    }

    /// A closure for `map_err` making a [`PackError::ModelDescription`] of `fmu`.
    pub(crate) fn model_description(fmu: &Path) -> impl FnOnce(ModelDescriptionError) -> Self {
        let fmu = fmu.to_path_buf();
        move |source| PackError::ModelDescription { fmu, source }
    }

    /// The error "`path`: no file name".
    pub(crate) fn no_file_name(path: &Path) -> Self {
        PackError::Refused(format!("{}: no file name", path.display()))
    }
}
