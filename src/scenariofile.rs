//! A scenario written back as a scenario file (TOML), in the format
//! [`Scenario::load`](cdpr_core::scenario::Scenario::load) reads: the text `cdpr scenario`
//! writes for a robot that has no scenario of its own (the fitted scenario of
//! [`cdpr_core::fit`]).
//!
//! The file names its two robot files by paths relative to the file's own folder. It holds
//! every number of the scenario, the gains included, so reading it back gives the same
//! scenario ([`to_toml`] is pinned by a round-trip test). A scenario's initial pose and
//! payload change are not written: [`cdpr_core::fit::fit`] drops them.

use std::path::{Component, Path, PathBuf};

use serde::Serialize;

use cdpr_core::control::Gains;
use cdpr_core::reference::{Axis, Pulse};
use cdpr_core::scenario::{DisturbanceSampling, NoiseSpec, Scenario};

/// Why a scenario cannot be written as a file.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioFileError {
    /// The scenario has what a scenario file here does not hold.
    #[error(
        "scenario '{0}': an initial pose or a payload change is not written to a scenario file \
         here"
    )]
    NotWritten(String),
    /// The TOML serializer failed.
    #[error("scenario '{name}': {source}")]
    Toml {
        /// The scenario's name.
        name: String,
        /// The cause.
        source: toml::ser::Error,
    },
    /// A path that has no absolute form (no working directory).
    #[error("{}: {source}", path.display())]
    Path {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

#[derive(Serialize)]
struct File<'a> {
    name: &'a str,
    description: &'a str,
    duration: f64,
    sample_period: f64,
    plant_step: f64,
    disturbance_sampling: DisturbanceSampling,
    laws: Vec<&'static str>,
    disturbance_scale: f64,
    robot: Robots<'a>,
    reference: Reference<'a>,
    disturbance: &'a [Pulse],
    #[serde(skip_serializing_if = "Option::is_none")]
    noise: Option<&'a NoiseSpec>,
    controller: &'a Gains,
}

#[derive(Serialize)]
struct Robots<'a> {
    plant: &'a str,
    nominal: &'a str,
}

#[derive(Serialize)]
struct Reference<'a> {
    scale: f64,
    x: &'a Axis,
    y: &'a Axis,
    z: &'a Axis,
    roll: &'a Axis,
    pitch: &'a Axis,
    yaw: &'a Axis,
}

/// `s` as a scenario file whose `[robot]` section names `plant` and `nominal` (paths as they
/// are to be written: relative to the file's folder), after the comment lines `header`.
///
/// # Errors
/// The scenario has an initial pose or a payload change (not written), or the TOML
/// serializer fails.
pub fn to_toml(
    s: &Scenario,
    plant: &str,
    nominal: &str,
    header: &str,
) -> Result<String, ScenarioFileError> {
    if s.initial_pose.is_some() || s.initial_pose_dot.is_some() || s.payload.is_some() {
        return Err(ScenarioFileError::NotWritten(s.name.clone()));
    }
    let [x, y, z, roll, pitch, yaw] = &s.reference.axes;
    let file = File {
        name: &s.name,
        description: &s.description,
        duration: s.duration,
        sample_period: s.sample_period,
        plant_step: s.plant_step,
        disturbance_sampling: s.disturbance_sampling,
        laws: s.laws.iter().map(|l| l.id()).collect(),
        disturbance_scale: s.disturbance.scale,
        robot: Robots { plant, nominal },
        reference: Reference {
            scale: s.reference.scale,
            x,
            y,
            z,
            roll,
            pitch,
            yaw,
        },
        disturbance: &s.disturbance.pulses,
        noise: s.noise.as_ref(),
        controller: &s.gains,
    };
    let body = toml::to_string(&file).map_err(|source| ScenarioFileError::Toml {
        name: s.name.clone(),
        source,
    })?;
    let mut text = String::new();
    for line in header.lines() {
        text.push_str("# ");
        text.push_str(line);
        text.push('\n');
    }
    text.push_str(&body);
    Ok(text)
}

/// `target` as a path relative to the folder `from` (both made absolute against the working
/// directory first; `..` where needed), with `/` separators, as a scenario file names its
/// robots. `target` itself, absolute, when the two share no root (another drive).
pub fn relative_path(target: &Path, from: &Path) -> Result<String, ScenarioFileError> {
    let abs = |p: &Path| -> Result<PathBuf, ScenarioFileError> {
        let p = std::path::absolute(p).map_err(|source| ScenarioFileError::Path {
            path: p.to_path_buf(),
            source,
        })?;
        // lexically: `a/./b/../c` → `a/c` (the files may not exist yet)
        let mut out = PathBuf::new();
        for c in p.components() {
            match c {
                Component::CurDir => {}
                Component::ParentDir => {
                    out.pop();
                }
                other => out.push(other),
            }
        }
        Ok(out)
    };
    let (t, f) = (abs(target)?, abs(from)?);
    let (tc, fc): (Vec<_>, Vec<_>) = (t.components().collect(), f.components().collect());
    if tc.first() != fc.first() {
        return Ok(t.display().to_string());
    }
    let common = tc.iter().zip(&fc).take_while(|(a, b)| a == b).count();
    let mut parts: Vec<String> = vec!["..".into(); fc.len() - common];
    parts.extend(
        tc[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    Ok(parts.join("/"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
    }

    #[test]
    fn every_shipped_scenario_reads_back_the_same() {
        let files = cdpr_fmu_common::toml_files(&root().join("scenarios"));
        assert!(!files.is_empty());
        for path in files {
            let s = Scenario::load(&path).unwrap();
            let table: toml::Table =
                toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            let robot = |k: &str| table["robot"][k].as_str().unwrap().to_string();
            let text = to_toml(
                &s,
                &robot("plant"),
                &robot("nominal"),
                "a header\nof two lines",
            )
            .unwrap();
            assert!(text.starts_with("# a header\n# of two lines\n"), "{text}");
            let dir = root().join("scenarios");
            let mut back = Scenario::from_toml_str(&text, "written", &dir).unwrap();
            back.source = s.source.clone();
            assert_eq!(back, s, "{}", path.display());
        }
    }

    #[test]
    fn relative_paths_climb_and_descend() {
        let r = |t: &str, f: &str| relative_path(Path::new(t), Path::new(f)).unwrap();
        assert_eq!(r("/a/robots/x.toml", "/a/scenarios"), "../robots/x.toml");
        assert_eq!(r("/a/x.toml", "/a"), "x.toml");
        assert_eq!(r("/a/b/./c/../x.toml", "/a/d/e"), "../../b/x.toml");
        assert_eq!(r("/x.toml", "/a/b"), "../../x.toml");
    }

    #[test]
    fn a_scenario_with_an_initial_pose_is_not_written() {
        let mut s = Scenario::load(&root().join("scenarios/paper.toml")).unwrap();
        s.initial_pose = Some(Default::default());
        assert!(to_toml(&s, "a", "b", "")
            .unwrap_err()
            .to_string()
            .contains("initial pose"));
    }
}
