//! The `cdpr-pack` command line, a library module so that `cdpr pack` runs the same code
//! in its own process: pack FMUs (and an SSP) from shared libraries built with
//! `fmi2_export::export_fmu!`. The description of each model is read from its library, so
//! the packer links none of the adapters. Every path is taken as given, relative to the
//! working directory of the process.

use std::path::{Path, PathBuf};
use std::str::FromStr;

use clap::Parser;

use crate::{
    cargo_library_name, connect_by_name, pack_libraries_configured, pack_libraries_version,
    strip_copy, write_ssp, FmiVersion, LibraryDescription, PackError, Resources, Result, PLATFORM,
};

/// The FMUs of this project: (SSP component name, library crate name).
pub const DEFAULT_MODELS: &[(&str, &str)] = &[
    ("plant", "cdpr_fmu_plant"),
    ("controller", "cdpr_fmu_controller"),
    ("reference", "cdpr_fmu_reference"),
];

/// The SSP written with the default models.
pub const DEFAULT_SSP: &str = "CdprClosedLoop.ssp";

/// The options of `cdpr-pack` (see its `--help`); `cdpr pack` fills them in itself.
#[derive(Debug, Default, Clone, PartialEq, Eq, Parser)]
#[command(
    name = "cdpr-pack",
    about = "Packs <OUT>/<modelIdentifier>.fmu from each shared library built with \
             fmi2_export::export_fmu! (modelDescription.xml and documentation/index.html are \
             read from the library itself)"
)]
pub struct PackOptions {
    /// Path of a shared library; without any, the project's three adapters
    /// (libcdpr_fmu_plant, libcdpr_fmu_controller, libcdpr_fmu_reference) are taken from
    /// --lib-dir and CdprClosedLoop.ssp is written too.
    #[arg(value_name = "LIB")]
    pub libs: Vec<PathBuf>,
    /// Folder of the default libraries (default: target/release).
    #[arg(long, value_name = "DIR")]
    pub lib_dir: Option<PathBuf>,
    /// Also pack, for each library, its build for the FMI platform P (e.g.
    /// win64=target/x86_64-pc-windows-gnu/release: cdpr_fmu_plant.dll there becomes
    /// binaries/win64/CdprPlant.dll); repeatable.
    #[arg(long = "platform", value_name = "P=DIR")]
    pub platforms: Vec<PlatformDir>,
    /// Output folder (default: dist).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Write this SSP (in --out) connecting the FMUs by equal variable names.
    #[arg(long, value_name = "FILE")]
    pub ssp: Option<String>,
    /// Do not write an SSP.
    #[arg(long)]
    pub no_ssp: bool,
    /// Also write `DIR/<modelIdentifier>.xml` (the modelDescription.xml).
    #[arg(
        long,
        value_name = "DIR",
        help = "Also write DIR/<modelIdentifier>.xml (the modelDescription.xml)"
    )]
    pub xml_dir: Option<PathBuf>,
    /// Pack the files of DIR as every FMU's resources/, each described by its library for
    /// the configuration there (an FMU packed for a robot: `cdpr pack --scenario FILE`
    /// writes DIR).
    #[arg(long, value_name = "DIR")]
    pub resources: Option<PathBuf>,
    /// How messages name --resources (default: its path); `cdpr pack` sets it, the command
    /// line cannot.
    #[arg(skip)]
    pub resources_name: Option<String>,
    /// Pack nothing: write the SSP (--ssp, required) of these already packed FMUs,
    /// component NAME each, connected by equal variable names; FMUs packed for different
    /// robots are refused (repeatable).
    #[arg(long = "fmu", value_name = "NAME=FMU")]
    pub fmus: Vec<NamedFmu>,
    /// Pack the libraries as they are (default: without debug information and symbol
    /// table, via `strip --strip-all` when the tool is installed).
    #[arg(long)]
    pub no_strip: bool,
    /// The FMI version of the FMUs: 2 (in --out, with the SSP), 3 (in --out, FMI 3.0
    /// description, binaries/x86_64-linux/…, no SSP) or both (FMI 3.0 in --out/fmi3).
    #[arg(long, value_name = "2|3|both", default_value = "2")]
    pub fmi: Fmi,
}

/// `--fmi`: which FMI versions to pack.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Fmi {
    /// FMI 2.0 only.
    #[default]
    #[value(name = "2")]
    Two,
    /// FMI 3.0 only.
    #[value(name = "3")]
    Three,
    /// FMI 2.0 in the output folder, FMI 3.0 in its `fmi3/`.
    #[value(name = "both")]
    Both,
}

/// The folder of the FMI 3.0 FMUs within the output folder with `--fmi both`.
pub const FMI3_SUBDIR: &str = "fmi3";

/// A value `KEY=PATH` of the command line that is not one.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("wants {wants}, not '{given}'")]
pub struct PairError {
    /// The form wanted, `PLATFORM=DIR`.
    pub wants: &'static str,
    /// The value given.
    pub given: String,
}

/// Split `KEY=PATH` with both sides non-empty.
fn key_and_path(s: &str, wants: &'static str) -> std::result::Result<(String, PathBuf), PairError> {
    match s.split_once('=') {
        Some((k, p)) if !k.is_empty() && !p.is_empty() => Ok((k.to_string(), p.into())),
        _ => Err(PairError {
            wants,
            given: s.to_string(),
        }),
    }
}

/// `--platform P=DIR`: the folder of the libraries built for another FMI platform.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlatformDir {
    /// The FMI platform folder (`win64`).
    pub platform: String,
    /// The folder of the libraries built for it.
    pub dir: PathBuf,
}

/// `--fmu NAME=FMU`: an already packed FMU and its component name in the SSP.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NamedFmu {
    /// The component name.
    pub name: String,
    /// The FMU file.
    pub fmu: PathBuf,
}

/// `FromStr` for a struct of a `KEY=PATH` value: its two fields and the form wanted.
macro_rules! from_key_and_path {
    ($t:ident { $key:ident, $path:ident }, $wants:literal) => {
        impl FromStr for $t {
            type Err = PairError;
            fn from_str(s: &str) -> std::result::Result<Self, PairError> {
                key_and_path(s, $wants).map(|($key, $path)| Self { $key, $path })
            }
        }
    };
}

from_key_and_path!(PlatformDir { platform, dir }, "PLATFORM=DIR");
from_key_and_path!(NamedFmu { name, fmu }, "NAME=FMU");

impl PackOptions {
    /// The `--resources` folder with its name for messages.
    fn resources(&self) -> Option<Resources> {
        self.resources.as_ref().map(|dir| Resources {
            dir: dir.clone(),
            name: self.resources_name.clone(),
        })
    }
}

fn library_file(dir: &Path, crate_lib: &str) -> PathBuf {
    dir.join(format!(
        "{}{crate_lib}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

/// The crate library name of a shared library file (`libcdpr_fmu_plant.so` ->
/// `cdpr_fmu_plant`).
fn crate_lib_of(lib: &Path) -> Result<String> {
    let name = lib
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| PackError::no_file_name(lib))?;
    let name = name
        .strip_suffix(std::env::consts::DLL_SUFFIX)
        .unwrap_or(name);
    Ok(name
        .strip_prefix(std::env::consts::DLL_PREFIX)
        .unwrap_or(name)
        .to_string())
}

/// The environment variable that names the folder of the built FMU libraries, for
/// [`find_lib_dir`].
pub const LIB_DIR_VAR: &str = "CDPR_FMU_LIB_DIR";

/// The folder holding the project's three built FMU libraries ([`DEFAULT_MODELS`]),
/// without the source tree: `explicit` (a `--lib-dir`) when given, else `$CDPR_FMU_LIB_DIR`
/// when set, else the folder of the running executable (`target/release/cdpr` sits next to
/// `target/release/libcdpr_fmu_plant.so`). The first of these that is given decides; when it
/// lacks a library the error says where it looked and how to build them.
pub fn find_lib_dir(explicit: Option<&Path>) -> Result<PathBuf> {
    let env = std::env::var_os(LIB_DIR_VAR)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from);
    let exe_dir = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_path_buf));
    lib_dir_from(explicit, env.as_deref(), exe_dir.as_deref())
}

fn lib_dir_from(
    explicit: Option<&Path>,
    env: Option<&Path>,
    exe_dir: Option<&Path>,
) -> Result<PathBuf> {
    let env_name = format!("${LIB_DIR_VAR}");
    let sources = [
        ("--lib-dir", explicit),
        (env_name.as_str(), env),
        ("the executable's folder", exe_dir),
    ];
    let mut looked = Vec::new();
    for (what, dir) in sources {
        let Some(dir) = dir else {
            looked.push(format!("{what}: not given"));
            continue;
        };
        let missing: Vec<String> = DEFAULT_MODELS
            .iter()
            .map(|(_, lib)| library_file(dir, lib))
            .filter(|f| !f.is_file())
            .map(|f| {
                f.file_name()
                    .unwrap_or_default()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        if missing.is_empty() {
            return Ok(dir.to_path_buf());
        }
        looked.push(format!(
            "{what}: {} (no {})",
            dir.display(),
            missing.join(", ")
        ));
        break;
    }
    let crates: Vec<String> = DEFAULT_MODELS
        .iter()
        .map(|(_, lib)| format!("-p {}", lib.replace('_', "-")))
        .collect();
    Err(PackError::LibrariesNotFound { looked, crates })
}

/// For each library, its builds for the other platforms of `o.platforms`.
fn other_platforms(o: &PackOptions, libs: &[PathBuf]) -> Result<Vec<Vec<(String, PathBuf)>>> {
    libs.iter()
        .map(|lib| {
            let crate_lib = crate_lib_of(lib)?;
            o.platforms
                .iter()
                .map(|PlatformDir { platform, dir }| {
                    if platform == PLATFORM {
                        return Err(PackError::Options(format!(
                            "--platform {platform}: the {PLATFORM} binary is the library \
                             itself (--lib-dir or LIB)"
                        )));
                    }
                    let path = dir.join(cargo_library_name(platform, &crate_lib));
                    if path.is_file() {
                        Ok((platform.clone(), path))
                    } else {
                        Err(PackError::Refused(format!(
                            "{} not found (the {platform} build of {})",
                            path.display(),
                            lib.display()
                        )))
                    }
                })
                .collect()
        })
        .collect()
}

/// Run `cdpr-pack` with these options: pack the libraries, or write the SSP of `--fmu`.
pub fn run(o: &PackOptions) -> Result<()> {
    let out = o.out.clone().unwrap_or_else(|| "dist".into());
    if !o.fmus.is_empty() {
        return ssp_of_fmus(o, &out);
    }
    let defaults = o.libs.is_empty();
    let (names, libs): (Vec<Option<&str>>, Vec<PathBuf>) = if defaults {
        let dir = o.lib_dir.clone().unwrap_or_else(|| "target/release".into());
        DEFAULT_MODELS
            .iter()
            .map(|(comp, lib)| {
                let path = library_file(&dir, lib);
                if path.is_file() {
                    Ok((Some(*comp), path))
                } else {
                    Err(PackError::Refused(format!(
                        "{} not found: build it first (cargo build --release -p {})",
                        path.display(),
                        lib.replace('_', "-")
                    )))
                }
            })
            .collect::<Result<Vec<_>>>()?
            .into_iter()
            .unzip()
    } else {
        (vec![None; o.libs.len()], o.libs.clone())
    };

    let scratch = std::env::temp_dir().join(format!("cdpr-pack-{}", std::process::id()));
    let result = pack_and_write(o, &out, defaults, &names, &libs, &scratch);
    let _ = std::fs::remove_dir_all(&scratch);
    result
}

fn pack_and_write(
    o: &PackOptions,
    out: &Path,
    defaults: bool,
    names: &[Option<&str>],
    libs: &[PathBuf],
    scratch: &Path,
) -> Result<()> {
    let strip = |lib: &PathBuf, dir: PathBuf| -> Result<PathBuf> {
        let stripped = if o.no_strip {
            None
        } else {
            strip_copy(lib, &dir)?
        };
        if stripped.is_none() && !o.no_strip {
            eprintln!(
                "cdpr-pack: no `strip` tool found, packing {} with its debug information",
                lib.display()
            );
        }
        Ok(stripped.unwrap_or_else(|| lib.clone()))
    };
    let others = other_platforms(o, libs)?;
    let mut to_pack = Vec::with_capacity(libs.len());
    let mut others_to_pack = Vec::with_capacity(libs.len());
    for (i, (lib, other)) in libs.iter().zip(&others).enumerate() {
        to_pack.push(strip(lib, scratch.join(i.to_string()))?);
        others_to_pack.push(
            other
                .iter()
                .map(|(p, b)| Ok((p.clone(), strip(b, scratch.join(format!("{i}-{p}")))?)))
                .collect::<Result<Vec<_>>>()?,
        );
    }
    let resources = o.resources();
    if o.fmi != Fmi::Two {
        let dir = match o.fmi {
            Fmi::Both => out.join(FMI3_SUBDIR),
            _ => out.to_path_buf(),
        };
        std::fs::create_dir_all(&dir).map_err(PackError::io(|| dir.display().to_string()))?;
        let packed = pack_libraries_version(
            FmiVersion::Three,
            &to_pack,
            &others_to_pack,
            resources.as_ref(),
            &dir,
        )?;
        report(o, &packed, &others_to_pack, "fmi3.xml")?;
        if o.fmi == Fmi::Three {
            return Ok(());
        }
    }
    let packed = pack_libraries_configured(&to_pack, &others_to_pack, resources.as_ref(), out)?;
    report(o, &packed, &others_to_pack, "xml")?;
    write_default_ssp(o, out, defaults, names, &packed)
}

/// Print what was packed; write each description into --xml-dir as
/// `<modelIdentifier>.<ext>`.
fn report(
    o: &PackOptions,
    packed: &[(LibraryDescription, PathBuf)],
    others_to_pack: &[Vec<(String, PathBuf)>],
    ext: &str,
) -> Result<()> {
    for ((d, path), other) in packed.iter().zip(others_to_pack) {
        let platforms: Vec<&str> = std::iter::once(PLATFORM)
            .chain(other.iter().map(|(p, _)| p.as_str()))
            .collect();
        println!(
            "wrote {} ({}; {})",
            path.display(),
            d.model_identifier,
            platforms.join(", ")
        );
        if let Some(dir) = &o.xml_dir {
            std::fs::create_dir_all(dir).map_err(PackError::io(|| dir.display().to_string()))?;
            let xml = dir.join(format!("{}.{ext}", d.model_identifier));
            std::fs::write(&xml, &d.model_description)
                .map_err(PackError::io(|| xml.display().to_string()))?;
            println!("wrote {}", xml.display());
        }
    }
    Ok(())
}

/// The SSP of the FMI 2.0 FMUs (--ssp, or the default one for the default libraries).
fn write_default_ssp(
    o: &PackOptions,
    out: &Path,
    defaults: bool,
    names: &[Option<&str>],
    packed: &[(LibraryDescription, PathBuf)],
) -> Result<()> {
    let ssp = match (&o.ssp, o.no_ssp, defaults) {
        (_, true, _) => None,
        (Some(s), false, _) => Some(s.clone()),
        (None, false, true) => Some(DEFAULT_SSP.to_string()),
        (None, false, false) => None,
    };
    if let Some(ssp) = ssp {
        let comps: Vec<(String, PathBuf)> = packed
            .iter()
            .zip(names)
            .map(|((d, path), n)| {
                (
                    n.map_or_else(|| d.model_identifier.clone(), str::to_owned),
                    path.clone(),
                )
            })
            .collect();
        write_connected_ssp(&out.join(&ssp), &comps)?;
    }
    Ok(())
}

/// Write the SSP `path` of the FMUs `(component, path)`, connected by equal variable names.
fn write_connected_ssp(path: &Path, comps: &[(String, PathBuf)]) -> Result<()> {
    let fmus: Vec<(&str, &Path)> = comps
        .iter()
        .map(|(c, p)| (c.as_str(), p.as_path()))
        .collect();
    let conns = connect_by_name(&fmus)?;
    let conn_refs: Vec<(&str, &str, &str, &str)> = conns
        .iter()
        .map(|(a, b, c, d)| (a.as_str(), b.as_str(), c.as_str(), d.as_str()))
        .collect();
    write_ssp(path, &fmus, &conn_refs)?;
    println!("wrote {} ({} connections)", path.display(), conns.len());
    Ok(())
}

/// `--fmu NAME=FMU ...`: the SSP `--ssp` (in `--out`) of already packed FMUs.
fn ssp_of_fmus(o: &PackOptions, out: &Path) -> Result<()> {
    let Some(ssp) = &o.ssp else {
        return Err(PackError::Options(
            "--fmu writes an SSP: give its file name with --ssp".into(),
        ));
    };
    if !o.libs.is_empty()
        || o.resources.is_some()
        || o.no_ssp
        || o.xml_dir.is_some()
        || !o.platforms.is_empty()
        || o.lib_dir.is_some()
    {
        return Err(PackError::Options(
            "--fmu packs nothing: it takes no LIB, --lib-dir, --resources, --platform, --xml-dir or --no-ssp".into(),
        ));
    }
    let comps: Vec<(String, PathBuf)> = o
        .fmus
        .iter()
        .map(|f| (f.name.clone(), f.fmu.clone()))
        .collect();
    write_connected_ssp(&out.join(ssp), &comps)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(a: &[&str]) -> std::result::Result<PackOptions, clap::Error> {
        PackOptions::try_parse_from(std::iter::once("cdpr-pack").chain(a.iter().copied()))
    }

    #[test]
    fn parses_options_and_libraries() {
        let o = parse(&[
            "--lib-dir",
            "L",
            "--out",
            "O",
            "a.so",
            "--platform",
            "win64=W",
            "--ssp",
            "S.ssp",
            "b.so",
        ])
        .unwrap();
        assert_eq!(o.lib_dir, Some(PathBuf::from("L")));
        assert_eq!(o.out, Some(PathBuf::from("O")));
        assert_eq!(o.ssp.as_deref(), Some("S.ssp"));
        assert_eq!(o.libs, vec![PathBuf::from("a.so"), PathBuf::from("b.so")]);
        assert_eq!(
            o.platforms,
            vec![PlatformDir {
                platform: "win64".to_string(),
                dir: PathBuf::from("W")
            }]
        );
        assert_eq!(o.fmi, Fmi::Two);
        assert_eq!(parse(&["--fmi", "3"]).unwrap().fmi, Fmi::Three);
        assert_eq!(parse(&["--fmi", "both"]).unwrap().fmi, Fmi::Both);
        assert!(parse(&["--fmi", "4"]).is_err());
        let e = parse(&["--platform", "win64"]).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::ValueValidation);
        assert!(e.to_string().contains("PLATFORM=DIR"), "{e}");
        let e = parse(&["--fmu", "=x.fmu"]).unwrap_err();
        assert!(e.to_string().contains("NAME=FMU"), "{e}");
        let e = parse(&["--out"]).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::InvalidValue);
        assert!(e.to_string().contains("--out"), "{e}");
        let e = parse(&["--bogus"]).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::UnknownArgument);
        assert!(e.to_string().contains("--bogus"), "{e}");
        // the help names every option
        let help = parse(&["--help"]).unwrap_err();
        assert_eq!(help.kind(), clap::error::ErrorKind::DisplayHelp);
        for flag in [
            "--lib-dir",
            "--platform",
            "--out",
            "--ssp",
            "--no-ssp",
            "--xml-dir",
            "--resources",
            "--fmu",
            "--no-strip",
            "--help",
        ] {
            assert!(help.to_string().contains(flag), "{flag}: {help}");
        }
    }

    #[test]
    fn missing_default_library_is_a_clear_error() {
        let o = parse(&["--lib-dir", "/nonexistent", "--out", "/tmp/x"]).unwrap();
        let e = run(&o).unwrap_err().to_string();
        assert!(
            e.contains("libcdpr_fmu_plant")
                && e.contains("cargo build --release -p cdpr-fmu-plant"),
            "{e}"
        );
    }

    #[test]
    fn lib_dir_is_the_first_given_folder_and_the_error_says_where_it_looked() {
        let dir = std::env::temp_dir().join(format!("cdpr-pack-libdir-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let empty = dir.join("empty");
        std::fs::create_dir_all(&empty).unwrap();
        for (_, lib) in DEFAULT_MODELS {
            std::fs::write(library_file(&dir, lib), b"x").unwrap();
        }
        assert_eq!(lib_dir_from(Some(dir.as_path()), None, None).unwrap(), dir);
        assert_eq!(
            lib_dir_from(None, Some(dir.as_path()), Some(empty.as_path())).unwrap(),
            dir
        );
        assert_eq!(lib_dir_from(None, None, Some(dir.as_path())).unwrap(), dir);
        // an explicit folder without the libraries is an error, not a fall-back
        let e = lib_dir_from(
            Some(empty.as_path()),
            Some(dir.as_path()),
            Some(dir.as_path()),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("--lib-dir: ") && e.contains("libcdpr_fmu_plant"),
            "{e}"
        );
        assert!(e.contains("cargo build --release -p cdpr-fmu-plant -p cdpr-fmu-controller"));
        let e = lib_dir_from(None, None, Some(empty.as_path()))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--lib-dir: not given")
                && e.contains("$CDPR_FMU_LIB_DIR: not given")
                && e.contains(&format!("the executable's folder: {}", empty.display())),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn other_platform_binaries_are_named_like_cargo_names_them() {
        let dir = std::env::temp_dir().join(format!("cdpr-pack-cli-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("cdpr_fmu_plant.dll"), b"x").unwrap();
        let mut o = parse(&["--platform", &format!("win64={}", dir.display())]).unwrap();
        let lib = PathBuf::from(format!(
            "target/{}cdpr_fmu_plant{}",
            std::env::consts::DLL_PREFIX,
            std::env::consts::DLL_SUFFIX
        ));
        let found = other_platforms(&o, std::slice::from_ref(&lib)).unwrap();
        assert_eq!(
            found,
            vec![vec![("win64".to_string(), dir.join("cdpr_fmu_plant.dll"))]]
        );
        let missing = other_platforms(&o, &[PathBuf::from("libcdpr_fmu_other.so")]);
        assert!(missing
            .unwrap_err()
            .to_string()
            .contains("cdpr_fmu_other.dll not found"));
        o.platforms[0].platform = PLATFORM.to_string();
        assert!(other_platforms(&o, &[lib]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
