//! FMUs packed for a robot (`cdpr pack --robot/--nominal/--scenario/--name`): the files an
//! FMU carries in `resources/` and the checks made before packing (docs/fmu.md, "FMUs for
//! your robot").
//!
//! The three FMUs of one robot carry the same four files: `fmu.toml` (the name, and what
//! the files are), `robot.toml` (the true robot: the plant), `nominal.toml` (the
//! controller's model) and `scenario.toml` (reference, disturbance, noise, gains and periods;
//! its `[robot]` paths are not read inside the FMU). Each FMU declares its variables from
//! them (m cables: `tension[1..m]`, `world_anchor[1..m,1..3]`, …) with the files' values as
//! start values; the same library serves every robot.

use std::path::{Path, PathBuf};

use cdpr_core::robot::DescriptionError;
use cdpr_core::scenario::Scenario;
use cdpr_core::sim::{check_workspace, WorkspaceViolation};

/// Why the files of an FMU packed for a robot cannot be made.
#[derive(Debug, thiserror::Error)]
pub enum ResourcesError {
    /// A file named on the command line cannot be read.
    #[error("{what} {}: cannot read", path.display())]
    Read {
        /// `robot`, `nominal robot` or `scenario`.
        what: &'static str,
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The scenario's `[robot]` section does not name a robot file
    /// ([`cdpr_fmu_common::scenario_robot`]).
    #[error(transparent)]
    ScenarioRobot(cdpr_fmu_common::ResourceError),
    /// The scenario or a robot breaks the loader's rules.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// The reference leaves the plant's wrench-feasible workspace.
    #[error(
        "{scenario} on robot '{robot}' ({robot_source}): {violation}; give a scenario whose \
         reference suits this robot (--scenario; `cdpr scenario ROBOT.toml` writes one, \
         scenarios/ has one per shipped robot, `cdpr workspace` maps where it can hold its \
         platform)"
    )]
    Workspace {
        /// Where the scenario comes from (its path, or `the paper scenario`).
        scenario: String,
        /// The robot's name.
        robot: String,
        /// Where the robot comes from.
        robot_source: String,
        /// Where and how far it leaves.
        violation: Box<WorkspaceViolation>,
    },
    /// A name the model names cannot carry.
    #[error(
        "the FMUs' name {0:?} (--name, default the robot's name) must be 1 to 64 of A-Z a-z \
         0-9 _ -"
    )]
    Name(String),
    /// A file cannot be written.
    #[error("{}", path.display())]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
}

/// The paper scenario (scenarios/paper.toml as built in), for `--robot` without
/// `--scenario` and as `cdpr scenario`'s default template.
pub const PAPER_SCENARIO: &str = include_str!("../scenarios/paper.toml");
/// The paper robot (robots/paper.toml as built in).
pub const PAPER_ROBOT: &str = include_str!("../robots/paper.toml");
/// The paper's nominal model (robots/paper-nominal.toml as built in).
pub const PAPER_NOMINAL: &str = include_str!("../robots/paper-nominal.toml");

/// The paper scenario with its two robots, as built in.
pub fn paper_scenario() -> Scenario {
    Scenario::from_toml_str_with_robots(
        PAPER_SCENARIO,
        "the paper scenario",
        (PAPER_ROBOT, "the paper robot"),
        (PAPER_NOMINAL, "the paper's nominal robot"),
    )
    .expect("the built-in paper scenario is valid")
}

/// What to pack for: each file as given on the command line.
#[derive(Debug, Clone, Default)]
pub struct Request {
    /// `--robot`: the true robot (default: the scenario's plant).
    pub robot: Option<PathBuf>,
    /// `--nominal`: the controller's model (default: `--robot` when given, else the
    /// scenario's nominal).
    pub nominal: Option<PathBuf>,
    /// `--scenario`: reference, disturbance, gains (default: the paper scenario).
    pub scenario: Option<PathBuf>,
    /// `--name`: part of the model names (default: the robot's name).
    pub name: Option<String>,
}

impl Request {
    /// Does it ask for FMUs packed for a robot (else: the paper's FMUs)?
    pub fn any(&self) -> bool {
        self.robot.is_some()
            || self.nominal.is_some()
            || self.scenario.is_some()
            || self.name.is_some()
    }
}

/// The checked contents of an FMU's `resources/`.
#[derive(Debug, Clone)]
pub struct Resources {
    /// The name (model names `CdprPlant_<name>`, …).
    pub name: String,
    /// The scenario as the FMUs will read it.
    pub scenario: Scenario,
    /// `(file name, text)`: fmu.toml, robot.toml, nominal.toml, scenario.toml.
    pub files: Vec<(&'static str, String)>,
}

pub use cdpr_fmu_common::valid_name;
use cdpr_fmu_common::{scenario_robot, CONFIG_FILE, NOMINAL_FILE, ROBOT_FILE, SCENARIO_FILE};

fn read(path: &Path, what: &'static str) -> Result<String, ResourcesError> {
    std::fs::read_to_string(path).map_err(|source| ResourcesError::Read {
        what,
        path: path.to_path_buf(),
        source,
    })
}

/// Read and check what `request` names: the scenario with its robots by the loader's rules,
/// its reference inside the plant's wrench-feasible workspace (the loader's check), a name
/// the model names can carry.
pub fn resources(request: &Request) -> Result<Resources, ResourcesError> {
    let (scenario_text, scenario_source, scenario_robots) = match &request.scenario {
        Some(p) => {
            let text = read(p, "scenario")?;
            let robots = (
                scenario_robot(&text, p, "plant").map_err(ResourcesError::ScenarioRobot)?,
                scenario_robot(&text, p, "nominal").map_err(ResourcesError::ScenarioRobot)?,
            );
            (text, p.display().to_string(), Some(robots))
        }
        None => (
            PAPER_SCENARIO.to_string(),
            "the paper scenario".to_string(),
            None,
        ),
    };
    let file = |p: &Path, what: &'static str| {
        Ok::<_, ResourcesError>((read(p, what)?, p.display().to_string()))
    };
    let (robot, robot_source) = match (&request.robot, &scenario_robots) {
        (Some(p), _) => file(p, "robot")?,
        (None, Some((p, _))) => file(p, "robot")?,
        (None, None) => (PAPER_ROBOT.to_string(), "the paper robot".to_string()),
    };
    let (nominal, nominal_source) = match (&request.nominal, &request.robot, &scenario_robots) {
        (Some(p), _, _) => file(p, "nominal robot")?,
        (None, Some(p), _) => file(p, "robot")?,
        (None, None, Some((_, p))) => file(p, "nominal robot")?,
        (None, None, None) => (
            PAPER_NOMINAL.to_string(),
            "the paper's nominal robot".to_string(),
        ),
    };
    let scenario = Scenario::from_toml_str_with_robots(
        &scenario_text,
        &scenario_source,
        (&robot, &robot_source),
        (&nominal, &nominal_source),
    )?;
    check_workspace(&scenario).map_err(|violation| ResourcesError::Workspace {
        scenario: scenario_source.clone(),
        robot: scenario.plant.name.clone(),
        robot_source: robot_source.clone(),
        violation,
    })?;
    let name = request
        .name
        .clone()
        .unwrap_or_else(|| scenario.plant.name.clone());
    if !valid_name(&name) {
        return Err(ResourcesError::Name(name));
    }
    let config = format!(
        "# This FMU was packed for a robot by `cdpr pack` (cdpr {version}). Its variables\n\
         # (tension[1..m], world_anchor[1..m,1..3], ...) and their start values come from the\n\
         # files next to this one:\n\
         #   robot.toml     the true robot (the plant's parameters): {robot_source}\n\
         #   nominal.toml   the controller's nominal model: {nominal_source}\n\
         #   scenario.toml  reference, disturbance, noise, gains, periods: {scenario_source}\n\
         #                  (its [robot] paths are not read: the two files above are its robots)\n\
         # The GUID in modelDescription.xml is computed from the description they give: an FMU\n\
         # whose files were edited to other values is refused by fmi2Instantiate. To change the\n\
         # robot, pack again.\n\
         name = \"{name}\"\n",
        version = env!("CARGO_PKG_VERSION"),
        robot_source = one_line(&robot_source),
        nominal_source = one_line(&nominal_source),
        scenario_source = one_line(&scenario_source),
    );
    Ok(Resources {
        name,
        scenario,
        files: vec![
            (CONFIG_FILE, config),
            (ROBOT_FILE, robot),
            (NOMINAL_FILE, nominal),
            (SCENARIO_FILE, scenario_text),
        ],
    })
}

fn one_line(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// Write the files of `r` into the folder `dir` (created).
pub fn write(r: &Resources, dir: &Path) -> Result<(), ResourcesError> {
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |source| ResourcesError::Write { path, source }
    };
    std::fs::create_dir_all(dir).map_err(failed(dir))?;
    for (name, text) in &r.files {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(failed(&p))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A file of the repository.
    fn repo(path: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
    }

    #[test]
    fn names_are_checked() {
        assert!(valid_name("cogiro") && valid_name("hall-12_b"));
        assert!(
            !valid_name("")
                && !valid_name("a b")
                && !valid_name("é")
                && !valid_name(&"x".repeat(65))
        );
    }

    #[test]
    fn the_paper_is_the_default_and_its_files_are_the_repository_ones() {
        let r = resources(&Request {
            name: Some("p".into()),
            ..Request::default()
        })
        .unwrap();
        assert_eq!(r.name, "p");
        assert_eq!(r.scenario.plant.cables(), 8);
        let on_disk = |p: &str| std::fs::read_to_string(repo(p)).unwrap();
        assert_eq!(r.files[1].1, on_disk("robots/paper.toml"));
        assert_eq!(r.files[3].1, on_disk("scenarios/paper.toml"));
        assert!(r.files[0].1.contains("name = \"p\""));
    }

    #[test]
    fn a_robot_the_paper_reference_does_not_fit_is_refused_with_a_hint() {
        let e = resources(&Request {
            robot: Some(repo("robots/nist-robocrane.toml")),
            ..Request::default()
        })
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("wrench-feasible workspace") && e.contains("--scenario"),
            "{e}"
        );
        let e = resources(&Request {
            scenario: Some(repo("scenarios/cogiro.toml")),
            name: Some("bad name".into()),
            ..Request::default()
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("\"bad name\""), "{e}");
    }

    #[test]
    fn the_scenario_names_the_robots_unless_robot_or_nominal_say_otherwise() {
        let r = resources(&Request {
            scenario: Some(repo("scenarios/hall12.toml")),
            ..Request::default()
        })
        .unwrap();
        assert_eq!(r.scenario.plant.cables(), 12);
        assert_eq!(r.name, r.scenario.plant.name);
        assert_ne!(
            r.scenario.plant.to_params().mass,
            r.scenario.nominal.to_params().mass
        );
        // --robot without --nominal: the controller gets the exact model
        let r = resources(&Request {
            scenario: Some(repo("scenarios/hall12.toml")),
            robot: Some(repo("robots/hall12.toml")),
            ..Request::default()
        })
        .unwrap();
        assert_eq!(r.files[1].1, r.files[2].1);
    }
}
