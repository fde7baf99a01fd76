//! # cdpr-pack: FMU and SSP packing
//!
//! * [`pack_fmu`] writes an `.fmu` (zip, deflate) from a [`ModelInfo`] and the built shared
//!   library: `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.so`,
//!   `documentation/index.html`;
//! * [`pack_fmu_from_library`] does the same with the description read from the library
//!   itself ([`fmi2_export::introspect`]), so the packer needs no link to the adapter crates;
//!   [`pack_fmu_for_platforms`] adds the binaries of other platforms (cross-compiled, e.g.
//!   `binaries/win64/<modelIdentifier>.dll`) next to the one the description is read from;
//! * [`pack_fmu_version`] packs the same library as an FMI 3.0 FMU ([`FmiVersion::Three`]:
//!   the FMI 3.0 description the library exports, [`fmi3_export::read_library`], and the
//!   FMI 3.0 platform folders `binaries/x86_64-linux/…`, [`fmi3_platform`]; its own
//!   `documentation/index.html`, [`fmi3_export::docs::html`]);
//! * [`cli`] is the `cdpr-pack` command line (also behind `cdpr pack`), [`cli::find_lib_dir`]
//!   finds the built libraries without the source tree;
//! * [`write_ssp`] writes an SSP 1.0 archive (`SystemStructure.ssd` + `resources/*.fmu`);
//!   [`connect_by_name`] derives the connections "equal names connect"; the system's
//!   DefaultExperiment (with the OSP fixed-step annotation libcosim reads) is the one the FMUs
//!   agree on ([`ssp_default_experiment`]).
//!
//! Archives are deterministic: fixed entry order and timestamps (1980-01-01), so packing the
//! same inputs twice gives the same bytes.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use fmi2_export::introspect::{read_library, IntrospectError, LibraryDescription};
use fmi2_export::ModelInfo;
use fmi_rs::model_description::fmi2::{Causality, ModelDescription, VariableType};
use quick_xml::events::{BytesDecl, Event};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipArchive, ZipWriter};

mod error;
pub use error::{PackError, Result};

/// The FMI 2.0 platform folder of the machine we build on (`linux64` on x86-64 Linux).
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
    "linux64"
} else if cfg!(all(target_os = "linux", target_arch = "x86")) {
    "linux32"
} else if cfg!(all(target_os = "windows", target_arch = "x86_64")) {
    "win64"
} else if cfg!(target_os = "macos") {
    "darwin64"
} else {
    "aarch64-linux"
};

pub mod cli;

/// The shared-library file name a platform folder holds, `<modelIdentifier>.so` on Linux.
pub fn binary_name(model_identifier: &str) -> String {
    format!("{model_identifier}{}", std::env::consts::DLL_SUFFIX)
}

/// The file name of a binary in the FMI 2.0 platform folder `platform`:
/// `<modelIdentifier>.dll` for `win32`/`win64`, `.dylib` for `darwin*`, `.so` otherwise.
pub fn platform_binary_name(platform: &str, model_identifier: &str) -> String {
    format!("{model_identifier}{}", platform_suffix(platform))
}

/// The shared-library suffix of an FMI 2.0 platform folder (`.dll`, `.dylib`, `.so`).
pub fn platform_suffix(platform: &str) -> &'static str {
    if platform.starts_with("win") {
        ".dll"
    } else if platform.starts_with("darwin") {
        ".dylib"
    } else {
        ".so"
    }
}

/// The FMI 3.0 platform tuple of an FMI 2.0 platform folder: `linux64` → `x86_64-linux`,
/// `win64` → `x86_64-windows`, `darwin64` → `x86_64-darwin` (`linux32`, `win32`: `x86-…`).
pub fn fmi3_platform(platform: &str) -> String {
    let (arch, os) = match platform {
        p if p.ends_with("32") => ("x86", &p[..p.len() - 2]),
        p => ("x86_64", p.strip_suffix("64").unwrap_or(p)),
    };
    let os = match os {
        "win" => "windows",
        o => o,
    };
    format!("{arch}-{os}")
}

/// The FMI version of a packed FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: the FMI 2.0 description, `binaries/linux64/…`.
    Two,
    /// FMI 3.0: the FMI 3.0 description of the same declaration (fmi3-export),
    /// `binaries/x86_64-linux/…`.
    Three,
}

/// The file name Cargo gives the cdylib of the crate library `crate_lib` (`cdpr_fmu_plant`)
/// built for the FMI 2.0 platform folder `platform`: `libcdpr_fmu_plant.so` (`linux*`),
/// `cdpr_fmu_plant.dll` (`win*`), `libcdpr_fmu_plant.dylib` (`darwin*`).
pub fn cargo_library_name(platform: &str, crate_lib: &str) -> String {
    let prefix = if platform.starts_with("win") {
        ""
    } else {
        "lib"
    };
    format!("{prefix}{crate_lib}{}", platform_suffix(platform))
}

fn options(method: CompressionMethod) -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(method)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644)
}

/// One archive entry: name, content, executable, compression.
type Entry = (String, Vec<u8>, bool, CompressionMethod);

/// Write `entries` into a zip at `out`, atomically (via a temporary file in the same
/// folder). Folders of the entries are added first.
fn write_zip(out: &Path, entries: &[Entry]) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(PackError::io(|| format!("cannot create {}", dir.display())))?;
    }
    let tmp = out.with_extension("tmp-pack");
    let file =
        File::create(&tmp).map_err(PackError::io(|| format!("cannot create {}", tmp.display())))?;
    let mut zip = ZipWriter::new(file);
    let mut dirs = std::collections::BTreeSet::new();
    for (name, ..) in entries {
        let mut p = name.as_str();
        while let Some(i) = p.rfind('/') {
            p = &p[..i];
            dirs.insert(format!("{p}/"));
        }
    }
    let dir_opts = options(CompressionMethod::Stored).unix_permissions(0o755);
    for d in &dirs {
        zip.add_directory(d.as_str(), dir_opts)
            .map_err(PackError::zip(|| format!("zip {d}")))?;
    }
    for (name, bytes, exec, method) in entries {
        let opts = options(*method).unix_permissions(if *exec { 0o755 } else { 0o644 });
        zip.start_file(name.as_str(), opts)
            .map_err(PackError::zip(|| format!("zip {name}")))?;
        zip.write_all(bytes)
            .map_err(PackError::io(|| format!("zip {name}")))?;
    }
    zip.finish().map_err(PackError::zip(|| {
        format!("cannot finish {}", tmp.display())
    }))?;
    std::fs::rename(&tmp, out)
        .map_err(PackError::io(|| format!("cannot write {}", out.display())))?;
    Ok(())
}

/// The files of the folder `dir` and its subfolders as `(path relative to dir with '/',
/// content)`, sorted by path (an FMU's `resources/`).
pub fn read_resources(dir: &Path) -> Result<Vec<(String, Vec<u8>)>> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, Vec<u8>)>) -> Result<()> {
        let entries = std::fs::read_dir(dir)
            .map_err(PackError::io(|| format!("cannot read {}", dir.display())))?;
        for e in entries {
            let path = e
                .map_err(PackError::io(|| format!("cannot read {}", dir.display())))?
                .path();
            if path.is_dir() {
                walk(root, &path, out)?;
            } else {
                let rel = path.strip_prefix(root).expect("under root");
                let name: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                let bytes = std::fs::read(&path)
                    .map_err(PackError::io(|| format!("cannot read {}", path.display())))?;
                out.push((name.join("/"), bytes));
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out)?;
    out.sort();
    Ok(out)
}

/// Write an FMU from its parts: `binaries` are `(platform folder, shared library)`,
/// `resources` the files of `resources/` ([`read_resources`]).
fn write_fmu(
    version: FmiVersion,
    model_identifier: &str,
    xml: &str,
    html: &str,
    binaries: &[(&str, &Path)],
    resources: &[(String, Vec<u8>)],
    out: &Path,
) -> Result<()> {
    let deflate = CompressionMethod::Deflated;
    let mut entries = vec![(
        "modelDescription.xml".to_string(),
        xml.as_bytes().to_vec(),
        false,
        deflate,
    )];
    let mut platforms = HashSet::new();
    for (platform, lib) in binaries {
        if !platforms.insert(*platform) {
            return PackError::refused(format!("two binaries for the platform {platform}"));
        }
        let bytes = std::fs::read(lib)
            .map_err(PackError::io(|| format!("cannot read {}", lib.display())))?;
        let folder = match version {
            FmiVersion::Two => (*platform).to_owned(),
            FmiVersion::Three => fmi3_platform(platform),
        };
        entries.push((
            format!(
                "binaries/{folder}/{}",
                platform_binary_name(platform, model_identifier)
            ),
            bytes,
            true,
            deflate,
        ));
    }
    entries.push((
        "documentation/index.html".to_string(),
        html.as_bytes().to_vec(),
        false,
        deflate,
    ));
    for (name, bytes) in resources {
        entries.push((format!("resources/{name}"), bytes.clone(), false, deflate));
    }
    write_zip(out, &entries)
}

/// Pack `shared_lib` (the adapter's cdylib) with the modelDescription.xml and the
/// documentation generated from `info` into the FMU `out`. Refuses a `ModelInfo` with
/// problems ([`fmi2_export::check::check`]).
pub fn pack_fmu(info: &ModelInfo, shared_lib: &Path, out: &Path) -> Result<()> {
    let problems = fmi2_export::check::check(info);
    if !problems.is_empty() {
        return Err(PackError::Inconsistent {
            of: format!("of '{}'", info.model_name),
            problems,
        });
    }
    let xml = fmi2_export::xml::model_description(info);
    let html = fmi2_export::docs::html(info);
    write_fmu(
        FmiVersion::Two,
        &info.model_identifier,
        &xml,
        &html,
        &[(PLATFORM, shared_lib)],
        &[],
        out,
    )
}

/// Pack `shared_lib` into the FMU `out` with the description the library exports
/// (a cdylib built with `fmi2_export::export_fmu!`). Returns that description.
pub fn pack_fmu_from_library(shared_lib: &Path, out: &Path) -> Result<LibraryDescription> {
    pack_fmu_for_platforms(shared_lib, &[], out)
}

/// [`pack_fmu_from_library`] with the binaries of other platforms too: `shared_lib` (loadable
/// here, the description is read from it) goes to `binaries/<PLATFORM>`, each
/// `(platform, binary)` of `others` to `binaries/<platform>/<modelIdentifier><suffix>`
/// ([`platform_binary_name`]). A binary of another platform cannot be loaded here; as a
/// sanity check it is refused unless it holds the model identifier and the name
/// `fmi2Instantiate` (an FMU binary of this model, not another one's).
pub fn pack_fmu_for_platforms(
    shared_lib: &Path,
    others: &[(&str, &Path)],
    out: &Path,
) -> Result<LibraryDescription> {
    pack_fmu_configured(shared_lib, others, None, out)
}

/// The folder whose files become every FMU's `resources/` (the configuration each library
/// is described for), and how messages name it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resources {
    /// The folder.
    pub dir: PathBuf,
    /// How messages name the folder (default: its path). `cdpr pack` stages the files of a
    /// robot in a temporary folder that is gone when a message is read, and names them by
    /// robot and scenario instead.
    pub name: Option<String>,
}

impl Resources {
    /// The files of `dir`, named by its path.
    pub fn in_folder(dir: impl Into<PathBuf>) -> Self {
        Self {
            dir: dir.into(),
            name: None,
        }
    }

    /// How messages name the folder.
    pub fn name(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| self.dir.display().to_string())
    }

    /// The description `lib` declares for this configuration. A refusal of the library
    /// ([`IntrospectError::Refused`]) becomes a [`PackError::Configuration`] naming the
    /// folder by [`Resources::name`].
    fn describe(&self, lib: &Path) -> Result<LibraryDescription> {
        fmi2_export::introspect::read_library_configured(lib, &self.dir).map_err(|e| match e {
            IntrospectError::Refused { why, .. } => PackError::Configuration {
                library: lib.to_path_buf(),
                resources: self.name(),
                detail: why,
            },
            e => PackError::Library(e),
        })
    }
}

/// The description of `lib`, for the configuration `resources` when given.
fn describe(lib: &Path, resources: Option<&Resources>) -> Result<LibraryDescription> {
    match resources {
        None => read_library(lib).map_err(PackError::Library),
        Some(r) => r.describe(lib),
    }
}

/// [`pack_fmu_for_platforms`] for the configuration `resources`, when given: the
/// description is the one the library declares for it
/// ([`fmi2_export::introspect::read_library_configured`]) and the folder's files become the
/// FMU's `resources/`, where the instance reads the same configuration.
pub fn pack_fmu_configured(
    shared_lib: &Path,
    others: &[(&str, &Path)],
    resources: Option<&Resources>,
    out: &Path,
) -> Result<LibraryDescription> {
    pack_fmu_version(FmiVersion::Two, shared_lib, others, resources, out)
}

/// [`pack_fmu_configured`] as an FMU of `version`: for FMI 3.0 the description is the
/// FMI 3.0 one the library exports for the configuration ([`fmi3_export::read_library`],
/// returned as the [`LibraryDescription::model_description`]), the documentation the page
/// of that description ([`fmi3_export::docs::html`]: the FMI 3.0 variables and value
/// references), and the binaries go to the FMI 3.0 platform folders ([`fmi3_platform`]);
/// the resources are the same.
pub fn pack_fmu_version(
    version: FmiVersion,
    shared_lib: &Path,
    others: &[(&str, &Path)],
    resources: Option<&Resources>,
    out: &Path,
) -> Result<LibraryDescription> {
    let mut d = describe(shared_lib, resources)?;
    if version == FmiVersion::Three {
        d.model_description =
            fmi3_export::read_library(shared_lib, resources.map(|r| r.dir.as_path()))
                .map_err(PackError::Library)?;
        d.documentation = fmi3_export::docs::html(&d.model_description).map_err(|source| {
            PackError::Documentation {
                library: shared_lib.to_path_buf(),
                source,
            }
        })?;
    }
    let files = match resources {
        None => Vec::new(),
        Some(r) => read_resources(&r.dir)?,
    };
    if !d.problems.is_empty() {
        return Err(PackError::Inconsistent {
            of: format!("in {}", shared_lib.display()),
            problems: d.problems,
        });
    }
    for (platform, lib) in others {
        let bytes = std::fs::read(lib)
            .map_err(PackError::io(|| format!("cannot read {}", lib.display())))?;
        let holds = |needle: &[u8]| bytes.windows(needle.len()).any(|w| w == needle);
        if !holds(d.model_identifier.as_bytes()) || !holds(b"fmi2Instantiate") {
            return PackError::refused(format!(
                "{} ({platform}) is not an FMU binary of {} (no '{}' or fmi2Instantiate in it)",
                lib.display(),
                d.model_identifier,
                d.model_identifier
            ));
        }
    }
    let mut binaries = vec![(PLATFORM, shared_lib)];
    binaries.extend(others.iter().copied());
    write_fmu(
        version,
        &d.model_identifier,
        &d.model_description,
        &d.documentation,
        &binaries,
        &files,
        out,
    )?;
    Ok(d)
}

/// Pack every `(info, shared library)` into `out_dir/<modelIdentifier>.fmu`; returns the
/// FMU paths.
pub fn pack_all(models: &[(ModelInfo, PathBuf)], out_dir: &Path) -> Result<Vec<PathBuf>> {
    models
        .iter()
        .map(|(info, lib)| {
            let out = out_dir.join(format!("{}.fmu", info.model_identifier));
            pack_fmu(info, lib, &out)?;
            Ok(out)
        })
        .collect()
}

/// Pack every shared library into `out_dir/<modelIdentifier>.fmu` (description read from the
/// library); returns the descriptions and FMU paths.
pub fn pack_libraries(
    libs: &[PathBuf],
    out_dir: &Path,
) -> Result<Vec<(LibraryDescription, PathBuf)>> {
    let none: Vec<Vec<(String, PathBuf)>> = vec![Vec::new(); libs.len()];
    pack_libraries_for_platforms(libs, &none, out_dir)
}

/// [`pack_libraries`] with, for the i-th library, the binaries `others[i]` of other
/// platforms (`(platform, binary)`, see [`pack_fmu_for_platforms`]).
pub fn pack_libraries_for_platforms(
    libs: &[PathBuf],
    others: &[Vec<(String, PathBuf)>],
    out_dir: &Path,
) -> Result<Vec<(LibraryDescription, PathBuf)>> {
    pack_libraries_configured(libs, others, None, out_dir)
}

/// [`pack_libraries_for_platforms`], every FMU for the configuration in `resources`
/// ([`pack_fmu_configured`]).
pub fn pack_libraries_configured(
    libs: &[PathBuf],
    others: &[Vec<(String, PathBuf)>],
    resources: Option<&Resources>,
    out_dir: &Path,
) -> Result<Vec<(LibraryDescription, PathBuf)>> {
    pack_libraries_version(FmiVersion::Two, libs, others, resources, out_dir)
}

/// [`pack_libraries_configured`] as FMUs of `version` ([`pack_fmu_version`]).
pub fn pack_libraries_version(
    version: FmiVersion,
    libs: &[PathBuf],
    others: &[Vec<(String, PathBuf)>],
    resources: Option<&Resources>,
    out_dir: &Path,
) -> Result<Vec<(LibraryDescription, PathBuf)>> {
    if others.len() != libs.len() {
        return PackError::refused("one list of other-platform binaries per library is needed");
    }
    // every library described for the configuration first: a refused one writes nothing
    for lib in libs {
        describe(lib, resources)?;
    }
    libs.iter()
        .zip(others)
        .map(|(lib, other)| {
            let d = read_library(lib).map_err(PackError::Library)?;
            let out = out_dir.join(format!("{}.fmu", d.model_identifier));
            let refs: Vec<(&str, &Path)> = other
                .iter()
                .map(|(p, b)| (p.as_str(), b.as_path()))
                .collect();
            let d = pack_fmu_version(version, lib, &refs, resources, &out)?;
            Ok((d, out))
        })
        .collect()
}

/// Write a copy of the shared library `lib` without debug information and without its
/// static symbol table into `dir` (with the same file name) using `strip --strip-all` (the
/// tool named by `$STRIP`, default `strip`); the dynamic symbols (ELF) and the export table
/// (PE), and so the FMI API, stay. `Ok(None)` when the tool is not installed. A release
/// build of an adapter with `debug = 1` shrinks from about 20 MB to 1.8-2.5 MB (linux64) and
/// 3.4-3.7 MB (win64); `--strip-debug` alone left 2.2-3.0 and 4.7-5.0 MB.
pub fn strip_copy(lib: &Path, dir: &Path) -> Result<Option<PathBuf>> {
    let name = lib
        .file_name()
        .ok_or_else(|| PackError::no_file_name(lib))?;
    std::fs::create_dir_all(dir)
        .map_err(PackError::io(|| format!("cannot create {}", dir.display())))?;
    let out = dir.join(name);
    let tool = std::env::var("STRIP").unwrap_or_else(|_| "strip".into());
    let status = std::process::Command::new(&tool)
        .arg("--strip-all")
        .arg("-o")
        .arg(&out)
        .arg(lib)
        .status();
    match status {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => PackError::refused(format!("cannot run {tool}: {e}")),
        Ok(s) if s.success() => Ok(Some(out)),
        Ok(s) => PackError::refused(format!("{tool} --strip-all {} failed ({s})", lib.display())),
    }
}

/// The modelDescription.xml inside an FMU.
pub fn read_model_description(fmu: &Path) -> Result<String> {
    let file =
        File::open(fmu).map_err(PackError::io(|| format!("cannot open {}", fmu.display())))?;
    let mut zip = ZipArchive::new(file).map_err(PackError::zip(|| {
        format!("{} is not a zip archive", fmu.display())
    }))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(PackError::zip(|| {
            format!("{} has no modelDescription.xml", fmu.display())
        }))?;
    let mut xml = String::new();
    entry.read_to_string(&mut xml).map_err(PackError::io(|| {
        format!("cannot read the modelDescription.xml of {}", fmu.display())
    }))?;
    Ok(xml)
}

/// A variable as far as SSP connectors need it.
#[derive(Debug, Clone)]
struct Port {
    index: usize,
    causality: Causality,
    ty: &'static str,
}

fn ports(fmu: &Path) -> Result<HashMap<String, Port>> {
    let xml = read_model_description(fmu)?;
    let md = ModelDescription::from_string(&xml).map_err(PackError::model_description(fmu))?;
    Ok(md
        .modelVariables
        .iter()
        .enumerate()
        .map(|(index, v)| {
            let ty = match v.variableType {
                VariableType::Real { .. } => "Real",
                VariableType::Integer { .. } => "Integer",
                VariableType::Boolean { .. } => "Boolean",
                VariableType::String { .. } => "String",
                VariableType::Enumeration { .. } => "Enumeration",
            };
            (
                v.name.clone(),
                Port {
                    index,
                    causality: v.causality,
                    ty,
                },
            )
        })
        .collect())
}

/// A DefaultExperiment as written in the XML: start time, stop time, step size (strings
/// kept as the FMUs spell them).
pub type Experiment = (String, String, String);

/// The DefaultExperiment of an SSP over these FMUs: the one every FMU that declares a
/// `stepSize` agrees on (start, stop and step equal as numbers); `None` when no FMU declares
/// one or two disagree (the master must then be given the step).
pub fn ssp_default_experiment(fmus: &[(&str, &Path)]) -> Result<Option<Experiment>> {
    let mut found: Option<(Experiment, [f64; 3])> = None;
    for (_, fmu) in fmus {
        let xml = read_model_description(fmu)?;
        let md = ModelDescription::from_string(&xml).map_err(PackError::model_description(fmu))?;
        let Some(d) = md.defaultExperiment else {
            continue;
        };
        let Some(step) = d.stepSize else { continue };
        let start = d.startTime.unwrap_or_else(|| "0".into());
        let Some(stop) = d.stopTime else { continue };
        let num = |s: &str| s.trim().parse::<f64>().ok();
        let (Some(a), Some(b), Some(h)) = (num(&start), num(&stop), num(&step)) else {
            return PackError::refused(format!(
                "{}: DefaultExperiment with a value that is not a number",
                fmu.display()
            ));
        };
        match &found {
            None => found = Some(((start, stop, step), [a, b, h])),
            Some((_, v)) if *v == [a, b, h] => {}
            Some(_) => return Ok(None),
        }
    }
    Ok(found.map(|(e, _)| e))
}

/// The connections "equal names connect": for every input of a component, the output of the
/// same name of another component. An input with no such output stays unconnected; an input
/// that two components could feed is an error. Sorted by target component and variable.
pub fn connect_by_name(fmus: &[(&str, &Path)]) -> Result<Vec<(String, String, String, String)>> {
    let all: Vec<(&str, HashMap<String, Port>)> = fmus
        .iter()
        .map(|(c, p)| Ok((*c, ports(p)?)))
        .collect::<Result<_>>()?;
    let mut out = Vec::new();
    for (to_comp, to_ports) in &all {
        let mut inputs: Vec<(&String, &Port)> = to_ports
            .iter()
            .filter(|(_, p)| p.causality == Causality::Input)
            .collect();
        inputs.sort_by_key(|(_, p)| p.index);
        for (name, _) in inputs {
            let sources: Vec<&str> = all
                .iter()
                .filter(|(c, ps)| {
                    c != to_comp
                        && ps
                            .get(name)
                            .is_some_and(|p| p.causality == Causality::Output)
                })
                .map(|(c, _)| *c)
                .collect();
            match sources.as_slice() {
                [] => {}
                [from] => out.push((
                    from.to_string(),
                    name.clone(),
                    to_comp.to_string(),
                    name.clone(),
                )),
                many => {
                    return PackError::refused(format!(
                        "input {to_comp}.{name} could be fed by several components: {}",
                        many.join(", ")
                    ))
                }
            }
        }
    }
    Ok(out)
}

/// The files under `resources/` inside an FMU, `(name below resources/, content)`, sorted.
pub fn fmu_resources(fmu: &Path) -> Result<Vec<(String, Vec<u8>)>> {
    let file =
        File::open(fmu).map_err(PackError::io(|| format!("cannot open {}", fmu.display())))?;
    let mut zip = ZipArchive::new(file).map_err(PackError::zip(|| {
        format!("{} is not a zip archive", fmu.display())
    }))?;
    let mut out = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(PackError::zip(|| format!("cannot read {}", fmu.display())))?;
        let entry_name = entry
            .name()
            .map_err(PackError::zip(|| {
                format!("an entry name of {}", fmu.display())
            }))?
            .into_owned();
        let Some(name) = entry_name.strip_prefix("resources/").map(str::to_owned) else {
            continue;
        };
        if name.is_empty() || name.ends_with('/') {
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(PackError::io(|| {
            format!("cannot read resources/{name} of {}", fmu.display())
        }))?;
        out.push((name, bytes));
    }
    out.sort();
    Ok(out)
}

/// The value of the attribute `name` of the root element of a modelDescription.xml.
fn root_attribute(xml: &str, name: &str) -> Option<String> {
    let start = xml.find("<fmiModelDescription")?;
    let end = start + xml[start..].find('>')?;
    let head = &xml[start..end];
    let key = format!(" {name}=\"");
    let i = head.find(&key)? + key.len();
    let j = head[i..].find('"')?;
    Some(head[i..i + j].to_string())
}

/// The files with the comment lines (`#` first after white space) of the text ones removed:
/// what two FMUs of one configuration share even when packed apart (the comments of
/// `fmu.toml` name the packing tool's version and the paths as typed).
fn without_comments(files: Vec<(String, Vec<u8>)>) -> Vec<(String, Vec<u8>)> {
    files
        .into_iter()
        .map(|(name, bytes)| match String::from_utf8(bytes) {
            Ok(text) => {
                let kept: Vec<&str> = text
                    .lines()
                    .filter(|l| !l.trim_start().starts_with('#'))
                    .map(str::trim_end)
                    .collect();
                (name, kept.join("\n").into_bytes())
            }
            Err(e) => (name, e.into_bytes()),
        })
        .collect()
}

/// Refuse a system whose FMUs built with fmi2-export were packed for different
/// configurations (their `resources/` differ, comments aside: FMUs of different robots, or a
/// robot's and the paper's): the error names both FMUs, their model names and the first file
/// that differs.
fn same_configuration(fmus: &[(&str, &Path)]) -> Result<()> {
    type Files = Vec<(String, Vec<u8>)>;
    let mut first: Option<(&str, &Path, String, Files)> = None;
    for (comp, fmu) in fmus {
        let xml = read_model_description(fmu)?;
        if root_attribute(&xml, "generationTool").as_deref() != Some("fmi2-export") {
            continue;
        }
        let model = root_attribute(&xml, "modelName").unwrap_or_default();
        let files = without_comments(fmu_resources(fmu)?);
        let Some((c0, f0, m0, r0)) = &first else {
            first = Some((comp, fmu, model, files));
            continue;
        };
        if *r0 == files {
            continue;
        }
        let names: BTreeSet<&String> = r0.iter().chain(&files).map(|(n, _)| n).collect();
        let differs = names
            .into_iter()
            .find(|n| r0.iter().find(|(a, _)| a == *n) != files.iter().find(|(a, _)| a == *n))
            .map(|n| format!("resources/{n}"))
            .unwrap_or_default();
        let what = |r: &[(String, Vec<u8>)]| {
            if r.is_empty() {
                "the paper's FMU, no resources".to_string()
            } else {
                format!("packed with {} resource files", r.len())
            }
        };
        return PackError::refused(format!(
            "the FMUs of one system must be packed for one robot and scenario: component '{c0}' ({}, model {m0}: {}) and component '{comp}' ({}, model {model}: {}) differ in {differs}; pack them together (cdpr pack --scenario FILE or --robot FILE)",
            f0.display(),
            what(r0),
            fmu.display(),
            what(&files),
        ));
    }
    Ok(())
}

/// Write the SSP 1.0 archive `out`: `SystemStructure.ssd` (one Component of type
/// `application/x-fmu-sharedlibrary` per `(component name, fmu)`, with Connectors for the
/// connected variables, and the Connections `(from_comp, from_var, to_comp, to_var)`) and the
/// FMUs under `resources/` (stored, not compressed again). The system is named after the file stem of `out`. Each connection
/// is checked against the FMUs' modelDescription.xml: the start is an output, the end an
/// input of the same type, and no input is fed twice. The `ssd:DefaultExperiment` is
/// [`ssp_default_experiment`] (when there is one), with its step also in the OSP annotation
/// `osp:FixedStepAlgorithm baseStepSize`, so libcosim's `from_ssp_file` needs no step.
pub fn write_ssp(
    out: &Path,
    fmus: &[(&str, &Path)],
    connections: &[(&str, &str, &str, &str)],
) -> Result<()> {
    let name = out
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .ok_or_else(|| PackError::no_file_name(out))?
        .to_owned();

    same_configuration(fmus)?;

    let (comps, resources) = components(fmus)?;
    let connectors = connectors(&comps, connections)?;
    let experiment = ssp_default_experiment(fmus)?;
    let ssd = ssd_xml(&name, &comps, &connectors, connections, experiment.as_ref())
        .map_err(PackError::io(|| "SystemStructure.ssd".into()))?;
    let mut entries = vec![(
        "SystemStructure.ssd".to_string(),
        ssd.into_bytes(),
        false,
        CompressionMethod::Deflated,
    )];
    for (file, path) in &resources {
        let bytes = std::fs::read(path)
            .map_err(PackError::io(|| format!("cannot read {}", path.display())))?;
        // an FMU is already compressed: stored as it is
        entries.push((
            format!("resources/{file}"),
            bytes,
            false,
            CompressionMethod::Stored,
        ));
    }
    write_zip(out, &entries)
}

/// A component of an SSP: its name, the ports of its FMU, its source in the archive.
type Component<'a> = (&'a str, HashMap<String, Port>, String);

/// The components of `fmus` and the FMU files they take from the archive's `resources/`
/// (by file name; two different FMUs of one file name are refused).
fn components<'a>(
    fmus: &[(&'a str, &Path)],
) -> Result<(Vec<Component<'a>>, BTreeMap<String, PathBuf>)> {
    let mut comps: Vec<Component<'a>> = Vec::new();
    let mut resources: BTreeMap<String, PathBuf> = BTreeMap::new();
    for &(comp, fmu) in fmus {
        if comp.is_empty() || comps.iter().any(|(c, _, _)| *c == comp) {
            return PackError::refused(format!("component name '{comp}' is empty or used twice"));
        }
        let file = fmu
            .file_name()
            .and_then(|f| f.to_str())
            .ok_or_else(|| PackError::no_file_name(fmu))?
            .to_owned();
        match resources.get(&file) {
            Some(p) if p != fmu => {
                return PackError::refused(format!(
                    "two different FMUs are named {file}: {} and {}",
                    p.display(),
                    fmu.display()
                ))
            }
            _ => {
                resources.insert(file.clone(), fmu.to_path_buf());
            }
        }
        comps.push((comp, ports(fmu)?, format!("resources/{file}")));
    }
    Ok((comps, resources))
}

/// The connectors of each component for `connections`, each connection checked: the start
/// an output, the end an input of the same type, no input fed twice.
fn connectors<'a>(
    comps: &[Component<'_>],
    connections: &[(&'a str, &'a str, &'a str, &'a str)],
) -> Result<Connectors<'a>> {
    let mut connectors: Connectors<'a> = HashMap::new();
    let mut fed = HashSet::new();
    for &(fc, fv, tc, tv) in connections {
        let refused = |problem: String| PackError::Connection {
            from: format!("{fc}.{fv}"),
            to: format!("{tc}.{tv}"),
            problem,
        };
        let port = |c: &str, v: &str| -> Result<Port> {
            let (_, ps, _) = comps
                .iter()
                .find(|(n, _, _)| *n == c)
                .ok_or_else(|| refused(format!("unknown component '{c}'")))?;
            ps.get(v)
                .cloned()
                .ok_or_else(|| refused(format!("component '{c}' has no variable '{v}'")))
        };
        let (from, to) = (port(fc, fv)?, port(tc, tv)?);
        if from.causality != Causality::Output {
            return Err(refused(format!("{fc}.{fv} is not an output")));
        }
        if to.causality != Causality::Input {
            return Err(refused(format!("{tc}.{tv} is not an input")));
        }
        if from.ty != to.ty || from.ty == "Enumeration" {
            return Err(refused(format!(
                "types {} and {} cannot be connected",
                from.ty, to.ty
            )));
        }
        if !fed.insert((tc, tv)) {
            return PackError::refused(format!("input {tc}.{tv} is connected twice"));
        }
        connectors
            .entry(fc)
            .or_default()
            .insert(from.index, (fv, "output", from.ty));
        connectors
            .entry(tc)
            .or_default()
            .insert(to.index, (tv, "input", to.ty));
    }
    Ok(connectors)
}

/// The XML namespace of the Open Simulation Platform's SSP annotations.
const OSP_NAMESPACE: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

type Connectors<'a> = HashMap<&'a str, BTreeMap<usize, (&'a str, &'static str, &'static str)>>;

/// The writer of `SystemStructure.ssd`.
type XmlWriter = quick_xml::Writer<Vec<u8>>;

fn ssd_xml(
    name: &str,
    comps: &[(&str, HashMap<String, Port>, String)],
    connectors: &Connectors<'_>,
    connections: &[(&str, &str, &str, &str)],
    experiment: Option<&Experiment>,
) -> std::io::Result<String> {
    let mut w = quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("ssd:SystemStructureDescription")
        .with_attribute((
            "xmlns:ssc",
            "http://ssp-standard.org/SSP1/SystemStructureCommon",
        ))
        .with_attribute((
            "xmlns:ssd",
            "http://ssp-standard.org/SSP1/SystemStructureDescription",
        ))
        .with_attribute(("version", "1.0"))
        .with_attribute(("name", name))
        .with_attribute(("generationTool", "cdpr-pack"))
        .with_attributes(experiment.map(|_| ("xmlns:osp", OSP_NAMESPACE)))
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attribute(("name", name))
                .write_inner_content(|w| {
                    w.create_element("ssd:Elements")
                        .write_inner_content(|w| write_components(w, comps, connectors))?;
                    if !connections.is_empty() {
                        w.create_element("ssd:Connections")
                            .write_inner_content(|w| write_connections(w, connections))?;
                    }
                    Ok(())
                })?;
            if let Some(experiment) = experiment {
                write_experiment(w, experiment)?;
            }
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).map_err(std::io::Error::other)?;
    s.push('\n');
    Ok(s)
}

/// The `ssd:Component` of each component, with the `ssd:Connectors` of its connected
/// variables.
fn write_components(
    w: &mut XmlWriter,
    comps: &[(&str, HashMap<String, Port>, String)],
    connectors: &Connectors<'_>,
) -> std::io::Result<()> {
    for (comp, _, source) in comps {
        let el = w
            .create_element("ssd:Component")
            .with_attribute(("name", *comp))
            .with_attribute(("type", "application/x-fmu-sharedlibrary"))
            .with_attribute(("source", source.as_str()));
        match connectors.get(comp) {
            Some(cs) if !cs.is_empty() => {
                el.write_inner_content(|w| {
                    w.create_element("ssd:Connectors")
                        .write_inner_content(|w| {
                            for (var, kind, ty) in cs.values() {
                                let ty = format!("ssc:{ty}");
                                write_nested(
                                    w,
                                    &[
                                        ("ssd:Connector", &[("name", var), ("kind", kind)]),
                                        (&ty, &[]),
                                    ],
                                )?;
                            }
                            Ok(())
                        })?;
                    Ok(())
                })?;
            }
            _ => {
                el.write_empty()?;
            }
        }
    }
    Ok(())
}

/// One `ssd:Connection` per connection `(from_comp, from_var, to_comp, to_var)`.
fn write_connections(
    w: &mut XmlWriter,
    connections: &[(&str, &str, &str, &str)],
) -> std::io::Result<()> {
    for (fc, fv, tc, tv) in connections {
        w.create_element("ssd:Connection")
            .with_attribute(("startElement", *fc))
            .with_attribute(("startConnector", *fv))
            .with_attribute(("endElement", *tc))
            .with_attribute(("endConnector", *tv))
            .write_empty()?;
    }
    Ok(())
}

/// The `ssd:DefaultExperiment` with its step in the OSP annotation
/// `osp:FixedStepAlgorithm baseStepSize`.
fn write_experiment(w: &mut XmlWriter, (start, stop, step): &Experiment) -> std::io::Result<()> {
    w.create_element("ssd:DefaultExperiment")
        .with_attribute(("startTime", start.as_str()))
        .with_attribute(("stopTime", stop.as_str()))
        .write_inner_content(|w| {
            write_nested(
                w,
                &[
                    ("ssd:Annotations", &[]),
                    ("ssc:Annotation", &[("type", "com.opensimulationplatform")]),
                    ("osp:Algorithm", &[]),
                    ("osp:FixedStepAlgorithm", &[("baseStepSize", step)]),
                ],
            )
        })?;
    Ok(())
}

/// Elements nested one in the other, each with its attributes, the innermost empty.
fn write_nested(w: &mut XmlWriter, chain: &[(&str, &[(&str, &str)])]) -> std::io::Result<()> {
    let Some(((name, attributes), inner)) = chain.split_first() else {
        return Ok(());
    };
    let el = w
        .create_element(*name)
        .with_attributes(attributes.iter().copied());
    if inner.is_empty() {
        el.write_empty()?;
    } else {
        el.write_inner_content(|w| write_nested(w, inner))?;
    }
    Ok(())
}

/// The names of the entries of a zip archive, in archive order.
pub fn zip_entries(path: &Path) -> Result<Vec<String>> {
    let file =
        File::open(path).map_err(PackError::io(|| format!("cannot open {}", path.display())))?;
    let zip = ZipArchive::new(file).map_err(PackError::zip(|| {
        format!("{} is not a zip archive", path.display())
    }))?;
    zip.file_names()
        .map(|n| n.map(|n| n.into_owned()))
        .collect::<std::result::Result<_, _>>()
        .map_err(PackError::zip(|| {
            format!("{}: bad entry name", path.display())
        }))
}
