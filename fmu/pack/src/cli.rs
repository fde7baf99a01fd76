//! `cdpr-pack`: pack FMUs (and an SSP) from shared libraries built with
//! `cdpr_fmi2::export_fmu!`. The description of each model is read from its library, so
//! this binary links none of the adapters. Run `cdpr-pack --help`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use cdpr_pack::{connect_by_name, pack_libraries, strip_debug_copy, write_ssp, PackError, Result};

/// The FMUs of this project: (SSP component name, library crate name).
const DEFAULT_MODELS: &[(&str, &str)] = &[
    ("plant", "cdpr_fmu_plant"),
    ("controller", "cdpr_fmu_controller"),
    ("reference", "cdpr_fmu_reference"),
];

/// The SSP written with the default models.
const DEFAULT_SSP: &str = "CdprClosedLoop.ssp";

const USAGE: &str = "\
Usage: cdpr-pack [OPTIONS] [LIB ...]

Packs <OUT>/<modelIdentifier>.fmu from each shared library built with
cdpr_fmi2::export_fmu! (modelDescription.xml and documentation/index.html are read from
the library itself).

  LIB              path of a shared library; without any, the project's three adapters
                   (libcdpr_fmu_plant, libcdpr_fmu_controller, libcdpr_fmu_reference) are
                   taken from --lib-dir and CdprClosedLoop.ssp is written too
  --lib-dir DIR    folder of the default libraries (default: target/release)
  --out DIR        output folder (default: fmu)
  --ssp FILE       write this SSP (in --out) connecting the FMUs by equal variable names
  --no-ssp         do not write an SSP
  --xml-dir DIR    also write DIR/<modelIdentifier>.xml (the modelDescription.xml)
  --no-strip       pack the libraries as they are (default: without debug information,
                   via `strip --strip-debug` when the tool is installed)
  -h, --help       this text
";

#[derive(Debug, Default)]
struct Options {
    libs: Vec<PathBuf>,
    lib_dir: Option<PathBuf>,
    out: Option<PathBuf>,
    ssp: Option<String>,
    no_ssp: bool,
    xml_dir: Option<PathBuf>,
    no_strip: bool,
    help: bool,
}

fn parse(args: impl IntoIterator<Item = String>) -> Result<Options> {
    let mut o = Options::default();
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .ok_or_else(|| PackError(format!("{name} needs a value\n\n{USAGE}")))
        };
        match a.as_str() {
            "-h" | "--help" => o.help = true,
            "--lib-dir" => o.lib_dir = Some(value("--lib-dir")?.into()),
            "--out" => o.out = Some(value("--out")?.into()),
            "--ssp" => o.ssp = Some(value("--ssp")?),
            "--no-ssp" => o.no_ssp = true,
            "--no-strip" => o.no_strip = true,
            "--xml-dir" => o.xml_dir = Some(value("--xml-dir")?.into()),
            s if s.starts_with('-') => {
                return Err(PackError(format!("unknown option {s}\n\n{USAGE}")))
            }
            s => o.libs.push(s.into()),
        }
    }
    Ok(o)
}

fn library_file(dir: &Path, crate_lib: &str) -> PathBuf {
    dir.join(format!(
        "{}{crate_lib}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

fn run(o: Options) -> Result<()> {
    if o.help {
        print!("{USAGE}");
        return Ok(());
    }
    let out = o.out.clone().unwrap_or_else(|| "fmu".into());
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
                    Err(PackError(format!(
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
    let result = pack_and_write(&o, &out, defaults, &names, &libs, &scratch);
    let _ = std::fs::remove_dir_all(&scratch);
    result
}

fn pack_and_write(
    o: &Options,
    out: &Path,
    defaults: bool,
    names: &[Option<&str>],
    libs: &[PathBuf],
    scratch: &Path,
) -> Result<()> {
    let mut to_pack = Vec::with_capacity(libs.len());
    for (i, lib) in libs.iter().enumerate() {
        let stripped = if o.no_strip {
            None
        } else {
            strip_debug_copy(lib, &scratch.join(i.to_string()))?
        };
        if stripped.is_none() && !o.no_strip {
            eprintln!(
                "cdpr-pack: no `strip` tool found, packing {} with its debug information",
                lib.display()
            );
        }
        to_pack.push(stripped.unwrap_or_else(|| lib.clone()));
    }
    let packed = pack_libraries(&to_pack, out)?;
    for (d, path) in &packed {
        println!("wrote {} ({})", path.display(), d.model_identifier);
        if let Some(dir) = &o.xml_dir {
            std::fs::create_dir_all(dir)
                .map_err(|e| PackError(format!("{}: {e}", dir.display())))?;
            let xml = dir.join(format!("{}.xml", d.model_identifier));
            std::fs::write(&xml, &d.model_description)
                .map_err(|e| PackError(format!("{}: {e}", xml.display())))?;
            println!("wrote {}", xml.display());
        }
    }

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
        let fmus: Vec<(&str, &Path)> = comps
            .iter()
            .map(|(c, p)| (c.as_str(), p.as_path()))
            .collect();
        let conns = connect_by_name(&fmus)?;
        let conn_refs: Vec<(&str, &str, &str, &str)> = conns
            .iter()
            .map(|(a, b, c, d)| (a.as_str(), b.as_str(), c.as_str(), d.as_str()))
            .collect();
        let path = out.join(&ssp);
        write_ssp(&path, &fmus, &conn_refs)?;
        println!("wrote {} ({} connections)", path.display(), conns.len());
    }
    Ok(())
}

fn main() -> ExitCode {
    match parse(std::env::args().skip(1)).and_then(run) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cdpr-pack: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn parses_options_and_libraries() {
        let o = parse(args(&[
            "--lib-dir",
            "L",
            "--out",
            "O",
            "a.so",
            "--ssp",
            "S.ssp",
            "b.so",
        ]))
        .unwrap();
        assert_eq!(o.lib_dir, Some(PathBuf::from("L")));
        assert_eq!(o.out, Some(PathBuf::from("O")));
        assert_eq!(o.ssp.as_deref(), Some("S.ssp"));
        assert_eq!(o.libs, vec![PathBuf::from("a.so"), PathBuf::from("b.so")]);
        assert!(parse(args(&["--out"]))
            .unwrap_err()
            .0
            .contains("--out needs a value"));
        assert!(parse(args(&["--bogus"]))
            .unwrap_err()
            .0
            .contains("unknown option --bogus"));
    }

    #[test]
    fn missing_default_library_is_a_clear_error() {
        let o = parse(args(&["--lib-dir", "/nonexistent", "--out", "/tmp/x"])).unwrap();
        let e = run(o).unwrap_err().0;
        assert!(
            e.contains("libcdpr_fmu_plant")
                && e.contains("cargo build --release -p cdpr-fmu-plant"),
            "{e}"
        );
    }
}
