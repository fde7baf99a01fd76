//! What the cdpr FMU adapters share: the robot parameter block of the plant and the
//! controller ([`declare_robot`]), the SI units, the component names, the messages that name
//! FMU variables, and the model header with its GUID ([`cdpr_vars`]).
//!
//! FMI names follow the structured convention: arrays are `name[i]`, matrices
//! `name[i,k]`, 1-based.
//!
//! An FMU packed for a robot (`cdpr pack --robot/--scenario`, docs/fmu.md §"FMUs for your
//! robot") carries its configuration in `resources/`: [`CONFIG_FILE`] (its name),
//! [`ROBOT_FILE`], [`NOMINAL_FILE`] and [`SCENARIO_FILE`]. The adapters read it
//! ([`configuration`], [`Setup`]) and declare m cables and the robot's and scenario's values
//! as start values; without it they are the paper's FMUs.

use std::path::{Path, PathBuf};

use cdpr_core::robot::{KeyNames, Robot, RobotParams};
use cdpr_core::scenario::Scenario;
use fmi2_export::declare::Vars;
use fmi2_export::{ModelError, ModelInfo, ModelResult, UnitDef};

/// The number of cables of the paper's FMUs (an FMU packed for a robot declares the robot's
/// m; the adapters take it from the robot, not from here).
pub const CABLES: usize = 8;

/// The file in `resources/` that marks an FMU packed for a robot and holds its name.
pub const CONFIG_FILE: &str = "fmu.toml";
/// The true robot (the plant's parameters), a robot description file.
pub const ROBOT_FILE: &str = "robot.toml";
/// The controller's nominal model, a robot description file.
pub const NOMINAL_FILE: &str = "nominal.toml";
/// The scenario (reference, disturbance, noise, gains, periods); its `[robot]` paths are
/// not read: [`ROBOT_FILE`] and [`NOMINAL_FILE`] are its robots.
pub const SCENARIO_FILE: &str = "scenario.toml";

/// What an FMU packed for a robot was packed for: its name (part of the model name) and the
/// scenario with both robots, read from its resources.
#[derive(Debug, Clone)]
pub struct Setup {
    /// The name given at packing (`--name`, default the robot's), `[A-Za-z0-9_-]+`.
    pub name: String,
    /// The scenario, its plant and nominal robots those of the resources.
    pub scenario: Scenario,
}

/// Is `name` usable in a model name (`CdprPlant_<name>`): 1 to 64 of `A-Z a-z 0-9 _ -`?
pub fn valid_name(name: &str) -> bool {
    (1..=64).contains(&name.len())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// The largest resource file an FMU reads, in bytes (each of [`CONFIG_FILE`],
/// [`ROBOT_FILE`], [`NOMINAL_FILE`], [`SCENARIO_FILE`]): a robot of [`MAX_CABLES`] cables
/// with comments takes about 20 kB, a scenario of [`MAX_PULSES`] pulses about 60 kB.
pub const MAX_RESOURCE_BYTES: u64 = 1 << 20;

/// The most cables an FMU packed for a robot declares (robot.toml and nominal.toml).
pub const MAX_CABLES: usize = 64;

/// The most disturbance pulses an FMU packed for a robot declares (scenario.toml).
pub const MAX_PULSES: usize = 256;

/// The longest communication step (s) at which the loop over a plant with drives (motor
/// torques in, `actuation` = 2) still tracks (RMS |e_pos| < 1 mm over the 10 s scenario) in a
/// Jacobi master such as libcosim or Ecos, whose one step of delay on the controller → plant
/// path the drum-cable dynamics do not tolerate at 1 ms; an exact master (docs/fmu.md order)
/// tracks up to [`LONGEST_DRIVE_EXACT_STEP`]. Measured on scenarios/paper-drives.toml (sample
/// period 1 ms) by tests/fmpy/test_drives.py::test_largest_tracking_step_over_the_drives,
/// stated in docs/fmu.md. The FMUs packed for a robot with drives take it as the step of
/// their DefaultExperiment (when shorter than the sample period), so a master that steps at
/// the default tracks.
pub const LONGEST_DRIVE_TRACKING_STEP: f64 = 5e-4;

/// The longest communication step (s) at which the loop over a plant with drives tracks in
/// an exact master.
pub const LONGEST_DRIVE_EXACT_STEP: f64 = 1e-3;

/// The text of the resource file `file` at `path`: a regular file (a symbolic link is
/// followed; a device, FIFO, socket or folder is refused before it is opened, so nothing
/// blocks), at most [`MAX_RESOURCE_BYTES`] long (checked before and while reading), UTF-8
/// without NUL bytes. `Ok(None)` when it does not exist and `optional`. Every refusal names
/// the file, its path and the reason.
fn read_resource(path: &Path, file: &str, optional: bool) -> ModelResult<Option<String>> {
    use std::io::Read;
    let refuse = |why: String| {
        ModelError::error(format!(
            "resources/{file} cannot be read ({}): {why}",
            path.display()
        ))
    };
    let meta = match std::fs::metadata(path) {
        Err(e) if optional && e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(refuse(e.to_string())),
        Ok(m) => m,
    };
    let regular = |m: &std::fs::Metadata| -> ModelResult<()> {
        if !m.is_file() {
            return Err(refuse(format!(
                "not a regular file but {} (a resource file must be a regular file)",
                file_kind(m)
            )));
        }
        if m.len() > MAX_RESOURCE_BYTES {
            return Err(refuse(format!(
                "{} bytes, more than the {MAX_RESOURCE_BYTES} bytes a resource file may have",
                m.len()
            )));
        }
        Ok(())
    };
    regular(&meta)?;
    let f = std::fs::File::open(path).map_err(|e| refuse(e.to_string()))?;
    // the file opened is the one checked (not replaced in between)
    regular(&f.metadata().map_err(|e| refuse(e.to_string()))?)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    f.take(MAX_RESOURCE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| refuse(e.to_string()))?;
    if bytes.len() as u64 > MAX_RESOURCE_BYTES {
        return Err(refuse(format!(
            "it grew past the {MAX_RESOURCE_BYTES} bytes a resource file may have while it was read"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| refuse(format!("not UTF-8 text: {e}")))?;
    if text.contains('\0') {
        return Err(ModelError::error(format!(
            "resources/{file} holds a NUL byte: not a TOML file"
        )));
    }
    Ok(Some(text))
}

/// What a file that is not a regular file is, for the message of [`read_resource`].
fn file_kind(m: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = m.file_type();
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if m.is_dir() {
        "a folder"
    } else {
        "a special file"
    }
}

/// The `Model` methods of an FMU declared from its configuration, inside its `impl Model`:
/// `declare` (the paper's FMU: `declare_for(None)`, which must succeed; `$paper` says
/// what it declares), `configuration` ([`configuration`]) and `declare_configured`
/// (`declare_for` of the [`Setup`] the configuration text parses to). `declare_for` is
/// the adapter's `fn(Option<&Setup>) -> ModelResult<Vars<Self>>`.
#[macro_export]
macro_rules! declared_from_setup {
    ($declare_for:path, $paper:literal) => {
        fn declare() -> $crate::__fmi2::declare::Vars<Self> {
            $declare_for(None).expect($paper)
        }

        fn configuration(
            resource_dir: &::std::path::Path,
        ) -> $crate::__fmi2::ModelResult<Option<String>> {
            $crate::configuration(resource_dir)
        }

        fn declare_configured(
            configuration: &str,
        ) -> $crate::__fmi2::ModelResult<$crate::__fmi2::declare::Vars<Self>> {
            $declare_for(Some(&$crate::Setup::parse(configuration)?))
        }
    };
}

#[doc(hidden)]
pub use fmi2_export as __fmi2;

/// The configuration in the resources folder `dir` (the text [`Setup::parse`] reads): `None`
/// when there is no [`CONFIG_FILE`] (the paper's FMU). Each file must be a regular file of
/// at most [`MAX_RESOURCE_BYTES`] bytes of UTF-8 text (a FIFO or a link to a device is
/// refused before it is opened); a file that is not is an error naming it,
/// its path and why.
pub fn configuration(dir: &Path) -> ModelResult<Option<String>> {
    let Some(config) = read_resource(&dir.join(CONFIG_FILE), CONFIG_FILE, true)? else {
        return Ok(None);
    };
    let mut parts = Vec::with_capacity(4);
    parts.push(config);
    for file in [ROBOT_FILE, NOMINAL_FILE, SCENARIO_FILE] {
        let text = read_resource(&dir.join(file), file, false)?.expect("not optional");
        parts.push(text);
    }
    Ok(Some(parts.join("\0")))
}

/// Why the resources of an FMU packed for a scenario cannot be found or written
/// ([`write_resources`], [`scenario_robot`]).
#[derive(Debug, thiserror::Error)]
pub enum ResourceError {
    /// A file or folder that cannot be read, created or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A scenario file that is not TOML.
    #[error("{}: {source}", path.display())]
    Toml {
        /// The scenario file.
        path: PathBuf,
        /// Why.
        source: toml::de::Error,
    },
    /// A scenario whose `[robot]` section does not name the robot file `robot.<key>`.
    #[error("{}: no robot.{key} (a robot file)", path.display())]
    NoRobot {
        /// The scenario file.
        path: PathBuf,
        /// `plant` or `nominal`.
        key: String,
    },
}

/// The robot file a scenario's `[robot]` section names for `key` (`plant`, `nominal`),
/// relative to the scenario file `scenario` whose text is `text`.
pub fn scenario_robot(text: &str, scenario: &Path, key: &str) -> Result<PathBuf, ResourceError> {
    let table: toml::Table = toml::from_str(text).map_err(|source| ResourceError::Toml {
        path: scenario.to_path_buf(),
        source,
    })?;
    let rel = table
        .get("robot")
        .and_then(|r| r.get(key))
        .and_then(|v| v.as_str())
        .ok_or_else(|| ResourceError::NoRobot {
            path: scenario.to_path_buf(),
            key: key.to_string(),
        })?;
    Ok(scenario.parent().unwrap_or(Path::new(".")).join(rel))
}

/// Write into `dir` (created) the resources of the FMUs packed for the scenario file
/// `scenario` under `name`, as `cdpr pack --scenario` writes them: the scenario and the two
/// robot files its `[robot]` section names (relative to it, [`scenario_robot`]), and a
/// [`CONFIG_FILE`]. For tests of the adapters' declarations and for tools that assemble an
/// FMU by hand.
pub fn write_resources(scenario: &Path, name: &str, dir: &Path) -> Result<(), ResourceError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| ResourceError::Io { path, source }
    };
    let text = std::fs::read_to_string(scenario).map_err(io(scenario))?;
    let robot = |key: &str| -> Result<String, ResourceError> {
        let p = scenario_robot(&text, scenario, key)?;
        std::fs::read_to_string(&p).map_err(io(&p))
    };
    let files = [
        (CONFIG_FILE, format!("name = \"{name}\"\n")),
        (ROBOT_FILE, robot("plant")?),
        (NOMINAL_FILE, robot("nominal")?),
        (SCENARIO_FILE, text.clone()),
    ];
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    for (file, content) in files {
        let p = dir.join(file);
        std::fs::write(&p, content).map_err(io(&p))?;
    }
    Ok(())
}

/// The model-description tests of an adapter crate, in its `tests/model_description.rs`:
/// `committed_model_description_matches_the_declaration` (the committed XML `$xml`, beside
/// the crate's Cargo.toml, is the one the code generates and the declaration passes the
/// layer's checks: [`fmi2_export::contract::verify`]) and
/// `every_robot_declaration_is_consistent` ([`check_every_robot`] over the repository's
/// scenarios, `$cables` counting the cables a declaration shows).
///
/// With `fmi3: "<file>"` also `committed_fmi3_model_description_matches_the_declaration`:
/// the committed FMI 3.0 description `<file>` is the one fmi3-export writes from the same
/// declaration with the model's FMI 3.0 options (its `fmi3_export::Export3`: the cable
/// arrays, event mode; [`fmi3_export::verify`](../fmi3_export/fn.verify.html)), the ones its
/// binary exports.
#[macro_export]
macro_rules! model_description_tests {
    ($model:ty, $xml:literal, $cables:expr, fmi3: $xml3:literal) => {
        $crate::model_description_tests!($model, $xml, $cables);

        #[test]
        fn committed_fmi3_model_description_matches_the_declaration() {
            let info = <$model as ::fmi2_export::Model>::info();
            let options = ::fmi3_export::capi::options::<$model>(&info);
            ::fmi3_export::verify(
                &info,
                &options,
                concat!(env!("CARGO_MANIFEST_DIR"), "/", $xml3),
                env!("CARGO_PKG_NAME"),
            );
        }
    };
    ($model:ty, $xml:literal, $cables:expr) => {
        #[test]
        fn committed_model_description_matches_the_declaration() {
            ::fmi2_export::contract::verify::<$model>(
                concat!(env!("CARGO_MANIFEST_DIR"), "/", $xml),
                env!("CARGO_PKG_NAME"),
            );
        }

        #[test]
        fn every_robot_declaration_is_consistent() {
            let root = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
            let scratch = ::std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
                .join(concat!(env!("CARGO_PKG_NAME"), "-robots"));
            let problems =
                $crate::check_every_robot::<$model>(&root.join("scenarios"), &scratch, $cables);
            assert!(problems.is_empty(), "{problems:#?}");
        }
    };
}

/// The `.toml` files of the folder `dir` (scenarios/, robots/), sorted: what the shell glob
/// `dir/*.toml` of scripts/run and scripts/pack takes, so hidden files (a script's or an
/// editor's scratch copy, `.name.toml`) are left out. Empty when the folder cannot be read.
pub fn toml_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default();
    files.retain(|p| {
        let hidden = p
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with('.'));
        !hidden && p.extension().is_some_and(|e| e == "toml")
    });
    files.sort();
    files
}

/// The problems of the declarations `M` makes for every scenario in the folder
/// `scenarios` (the repository's scenarios/, its [`toml_files`]), one line each (empty =
/// consistent): each passes the layer's checks, a new instance holds its start values, it
/// is named `<kind>_<scenario>`, `cables(info)` (the number of cables the declaration
/// shows, `None` for a model without cables) equals the robot's, and a declaration of as
/// many variables as the paper's (m = 8, four pulses) has the paper's names and value
/// references, in its order, and another GUID. Scratch files go to `scratch`.
pub fn check_every_robot<M: fmi2_export::Model>(
    scenarios: &Path,
    scratch: &Path,
    cables: impl Fn(&ModelInfo) -> Option<usize>,
) -> Vec<String> {
    let mut out = Vec::new();
    let files = toml_files(scenarios);
    if files.is_empty() {
        out.push(format!("no scenario in {}", scenarios.display()));
    }
    for file in files {
        let name = file
            .file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        let dir = scratch.join(&name);
        let r = write_resources(&file, &name, &dir)
            .map_err(|e| e.to_string())
            .and_then(|()| {
                let problems = fmi2_export::contract::configured_start_mismatches::<M>(Some(&dir))?;
                let text = M::configuration(&dir)?.ok_or("no configuration")?;
                let info = M::declare_configured(&text)?.into_info();
                let setup = Setup::parse(&text)?;
                Ok((problems, info, setup))
            });
        match r {
            Err(e) => out.push(format!("{name}: {e}")),
            Ok((problems, info, setup)) => {
                out.extend(problems.into_iter().map(|p| format!("{name}: {p}")));
                let kind = &info.model_identifier;
                if info.model_name != format!("{kind}_{name}") {
                    out.push(format!("{name}: model name {}", info.model_name));
                }
                let paper = M::info();
                if info.variables.len() == paper.variables.len() {
                    let moved = paper
                        .variables
                        .iter()
                        .zip(&info.variables)
                        .find(|(a, b)| (&a.name, a.vr) != (&b.name, b.vr));
                    if let Some((a, b)) = moved {
                        out.push(format!(
                            "{name}: {} has value reference {}, the paper FMU's {} has {}",
                            b.name, b.vr, a.name, a.vr
                        ));
                    }
                    if info.guid == paper.guid {
                        out.push(format!("{name}: the paper FMU's GUID"));
                    }
                }
                if let Some(m) = cables(&info) {
                    if m != setup.scenario.plant.cables() {
                        out.push(format!(
                            "{name}: {m} cables declared, the robot has {}",
                            setup.scenario.plant.cables()
                        ));
                    }
                }
            }
        }
    }
    out
}

/// The number of cables a declaration shows: its `tension[i]` variables (for
/// [`check_every_robot`]).
pub fn declared_tensions(info: &ModelInfo) -> Option<usize> {
    Some(
        info.variables
            .iter()
            .filter(|v| v.name.starts_with("tension["))
            .count(),
    )
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigFile {
    name: String,
}

/// Refuse the resource file `file` (text `text`) when its array of tables `key` has more
/// than `limit` entries (`what`: what they are), before the robot or scenario is built from
/// it. A text that is not TOML passes: the full parse reports it.
fn check_limits(text: &str, file: &str, key: &str, what: &str, limit: usize) -> ModelResult<()> {
    let Ok(table) = toml::from_str::<toml::Table>(text) else {
        return Ok(());
    };
    match table.get(key).and_then(|v| v.as_array()) {
        Some(a) if a.len() > limit => Err(ModelError::error(format!(
            "resources/{file}: {} {what} ([[{key}]]), more than the {limit} an FMU may declare",
            a.len()
        ))),
        _ => Ok(()),
    }
}

impl Setup {
    /// Parse a configuration text of [`configuration`]: the four files, checked (at most
    /// [`MAX_CABLES`] cables in each robot and [`MAX_PULSES`] pulses in the scenario, counted
    /// before anything is built from them; the scenario by the library's rules, against the
    /// resources' robots).
    pub fn parse(text: &str) -> ModelResult<Setup> {
        let parts: Vec<&str> = text.split('\0').collect();
        let [config, robot, nominal, scenario] = parts[..] else {
            return Err(ModelError::error(
                "a configuration is the four files fmu.toml, robot.toml, nominal.toml and scenario.toml",
            ));
        };
        let c: ConfigFile = toml::from_str(config)
            .map_err(|e| ModelError::error(format!("resources/{CONFIG_FILE}: {e}")))?;
        if !valid_name(&c.name) {
            return Err(ModelError::error(format!(
                "resources/{CONFIG_FILE}: name {:?} must be 1 to 64 of A-Z a-z 0-9 _ -",
                c.name
            )));
        }
        check_limits(robot, ROBOT_FILE, "cable", "cables", MAX_CABLES)?;
        check_limits(nominal, NOMINAL_FILE, "cable", "cables", MAX_CABLES)?;
        check_limits(scenario, SCENARIO_FILE, "disturbance", "pulses", MAX_PULSES)?;
        let scenario = Scenario::from_toml_str_with_robots(
            scenario,
            &format!("resources/{SCENARIO_FILE}"),
            (robot, &format!("resources/{ROBOT_FILE}")),
            (nominal, &format!("resources/{NOMINAL_FILE}")),
        )
        .map_err(|e| ModelError::error(e.to_string()))?;
        Ok(Setup {
            name: c.name,
            scenario,
        })
    }

    /// The setup of an instance ([`fmi2_export::InstanceContext::configuration`]), `None` for the
    /// paper's FMU.
    pub fn of(ctx: &fmi2_export::InstanceContext) -> ModelResult<Option<Setup>> {
        ctx.configuration.as_deref().map(Setup::parse).transpose()
    }
}

/// The SI units the FMUs use.
pub fn units() -> Vec<UnitDef> {
    vec![
        UnitDef::new("m", 0, 1, 0, 0),
        UnitDef::new("rad", 0, 0, 0, 1),
        UnitDef::new("s", 0, 0, 1, 0),
        UnitDef::new("kg", 1, 0, 0, 0),
        UnitDef::new("m/s", 0, 1, -1, 0),
        UnitDef::new("rad/s", 0, 0, -1, 1),
        UnitDef::new("m/s2", 0, 1, -2, 0),
        UnitDef::new("rad/s2", 0, 0, -2, 1),
        UnitDef::new("N", 1, 1, -2, 0),
        UnitDef::new("N.m", 1, 2, -2, 0),
        UnitDef::new("kg.m2", 1, 2, 0, 0),
        UnitDef::new("1/s", 0, 0, -1, 0),
    ]
}

/// `translation` for the components 0, 1, 2 of a pose-like vector, `rotation` for 3, 4, 5.
fn by_axis(j: usize, translation: &'static str, rotation: &'static str) -> &'static str {
    if j < 3 {
        translation
    } else {
        rotation
    }
}

/// Unit of pose component j (0-based): m for x, y, z; rad for φ, θ, ψ.
pub fn pose_unit(j: usize) -> &'static str {
    by_axis(j, "m", "rad")
}

/// Unit of rate component j: m/s or rad/s.
pub fn rate_unit(j: usize) -> &'static str {
    by_axis(j, "m/s", "rad/s")
}

/// Unit of acceleration component j: m/s2 or rad/s2.
pub fn accel_unit(j: usize) -> &'static str {
    by_axis(j, "m/s2", "rad/s2")
}

/// Unit of wrench component j: N or N.m.
pub fn wrench_unit(j: usize) -> &'static str {
    by_axis(j, "N", "N.m")
}

/// Names of the pose components, for descriptions.
pub const AXES: [&str; 6] = ["x", "y", "z", "roll φ", "pitch θ", "yaw ψ"];

/// Names of the wrench components, for descriptions.
pub const WRENCH: [&str; 6] = ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"];

const INERTIA_NAMES: [&str; 6] = ["Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];

/// A model that holds the robot parameter block.
pub trait HasRobot: 'static {
    /// The robot parameters (set by the master before initialization).
    fn robot(&mut self) -> &mut RobotParams;
}

/// Declare the robot parameter block with `robot`'s values as start values; `limits` adds
/// `tension_min`/`tension_max`; `what` says whose parameters they are ("true" or
/// "nominal"). Min is declared where the robot description refuses values below it
/// (checked at fmi2ExitInitializationMode by [`build_robot`]).
#[rustfmt::skip] // a table: one variable per statement
pub fn declare_robot<M: HasRobot>(v: &mut Vars<M>, robot: &Robot, limits: bool, what: &str) {
    let p = robot.to_params();
    let m = robot.cables();
    v.real("mass").parameter().unit("kg").start(p.mass).min(0.0)
        .about(&format!("{what} platform mass (> 0)"))
        .field(|m| &mut m.robot().mass);
    v.real("com").array(3).parameter().unit("m").starts(&p.com)
        .about_each(|k| format!("{what} centre of mass, {} in the platform frame", AXES[k]))
        .fields(|m| &mut m.robot().com[..]);
    v.real("inertia").array(6).parameter().unit("kg.m2").starts(&p.inertia)
        .about_each(|k| format!("{what} inertia about the centre of mass, platform frame: {}", INERTIA_NAMES[k]))
        .fields(|m| &mut m.robot().inertia[..]);
    v.real("gravity").parameter().unit("m/s2").start(p.gravity).min(0.0)
        .about("gravitational acceleration, acting along -z of the world frame (>= 0)")
        .field(|m| &mut m.robot().gravity);
    v.real("world_anchor").matrix(m, 3).parameter().unit("m")
        .start_each(|e| p.world_anchors[e / 3][e % 3])
        .about_each(|e| format!("cable {i} exit point a_{i}, {} in the world frame", AXES[e % 3], i = e / 3 + 1))
        .access(|m, e| Ok(m.robot().world_anchors[e / 3][e % 3]),
                |m, e, x| { m.robot().world_anchors[e / 3][e % 3] = x; Ok(()) });
    v.real("platform_anchor").matrix(m, 3).parameter().unit("m")
        .start_each(|e| p.platform_anchors[e / 3][e % 3])
        .about_each(|e| format!("cable {i} attachment point b_{i}, {} in the platform frame", AXES[e % 3], i = e / 3 + 1))
        .access(|m, e| Ok(m.robot().platform_anchors[e / 3][e % 3]),
                |m, e, x| { m.robot().platform_anchors[e / 3][e % 3] = x; Ok(()) });
    if limits {
        v.real("tension_min").parameter().unit("N").start(p.tension_min).min(0.0)
            .about("lowest admissible cable tension (>= 0)")
            .field(|m| &mut m.robot().tension_min);
        v.real("tension_max").parameter().unit("N").start(p.tension_max).min(0.0)
            .about("highest admissible cable tension (> tension_min)")
            .field(|m| &mut m.robot().tension_max);
    }
}

/// Validate the robot parameters; the message names every bad parameter by its FMU
/// variable name.
pub fn build_robot(p: &RobotParams) -> Result<Robot, fmi2_export::ModelError> {
    Robot::from_params_named(p, "parameters", &FmuVariables).map_err(|e| {
        let all: Vec<String> = e.problems.iter().map(ToString::to_string).collect();
        fmi2_export::ModelError::error(format!("invalid robot parameters: {}", all.join("; ")))
    })
}

/// The robot description's keys written as the FMU variables ([`variable_of_key`]): the
/// naming of [`build_robot`]'s problems.
struct FmuVariables;

impl KeyNames for FmuVariables {
    fn name(&self, key: &str) -> String {
        variable_of_key(key)
    }
}

/// The FMU variable name(s) of a robot-description key (`platform.mass` → `mass`,
/// `cable[3].world_anchor` → `world_anchor[3,1..3]`, `tension.min` → `tension_min`).
pub fn variable_of_key(key: &str) -> String {
    if let Some(rest) = key.strip_prefix("cable[") {
        if let Some((i, field)) = rest.split_once("].") {
            return format!("{field}[{i},1..3]");
        }
    }
    match key {
        "platform.mass" => "mass".into(),
        "platform.com" => "com[1..3]".into(),
        "platform.inertia" => "inertia[1..6]".into(),
        "tension.min" => "tension_min".into(),
        "tension.max" => "tension_max".into(),
        "cable" => "world_anchor, platform_anchor".into(),
        other => other.into(),
    }
}

/// Set the GUID of `info` from a hash of its whole modelDescription.xml (written with an
/// empty GUID): it changes whenever anything in the description changes (variables,
/// units, ModelStructure, capabilities), so an FMU never accepts another build's
/// modelDescription.xml.
pub fn set_guid(info: &mut ModelInfo) {
    info.guid = String::new();
    let text = fmi2_export::xml::model_description(info);
    // FNV-1a, 64 bit, twice with different offsets: 128 bits.
    let fnv = |offset: u64| {
        let mut h = offset;
        for b in text.bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x100_0000_01b3);
        }
        h
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    info.guid = format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    );
}

/// The declaration of one of the cdpr FMUs: Co-Simulation (and Model Exchange when it
/// declares states), variable communication steps, the paper's default experiment (0-10 s
/// at 1 ms), the SI units, no event indicators; `declare` adds the variables, then the GUID
/// is set from the whole description ([`set_guid`]).
///
/// For an FMU packed for a robot (`setup`), the model name is `<name>_<setup.name>` (the
/// modelIdentifier, the binary's name, stays `name`), the description says which robot and
/// scenario, and the default experiment is the scenario's (0 to its duration at its sample
/// period; for a plant with drives at most [`LONGEST_DRIVE_TRACKING_STEP`]).
pub fn cdpr_vars<M: 'static>(
    name: &str,
    description: &str,
    setup: Option<&Setup>,
    declare: impl FnOnce(&mut Vars<M>),
) -> Vars<M> {
    let mut info = ModelInfo::named(name, description);
    info.version = env!("CARGO_PKG_VERSION").into();
    info.default_experiment = Some((0.0, 10.0, 1e-3));
    if let Some(s) = setup {
        let sc = &s.scenario;
        info.model_name = format!("{name}_{}", s.name);
        info.description = format!(
            "{description}; packed for robot '{}' ({} cables, resources/{ROBOT_FILE}) and scenario '{}' (resources/{SCENARIO_FILE}) as '{}'",
            sc.plant.name,
            sc.plant.cables(),
            sc.name,
            s.name
        );
        // over drives a Jacobi master tracks at steps up to LONGEST_DRIVE_TRACKING_STEP only
        let step = if sc.plant.drive.is_some() {
            sc.sample_period.min(LONGEST_DRIVE_TRACKING_STEP)
        } else {
            sc.sample_period
        };
        info.default_experiment = Some((0.0, sc.duration, step));
    }
    info.units = units();
    let mut v = Vars::new(info);
    declare(&mut v);
    let info = v.info_mut();
    info.model_exchange = !info.states.is_empty();
    set_guid(info);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`toml_files`] takes the `.toml` files the shell glob takes, sorted, and leaves out
    /// hidden ones and other files.
    #[test]
    fn toml_files_are_the_visible_toml_files() {
        let dir = std::env::temp_dir().join(format!("cdpr-fmu-common-list-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for name in [
            "b.toml",
            "a.toml",
            ".chk-a.toml",
            ".#b.toml",
            "notes.txt",
            "c.toml.bak",
        ] {
            std::fs::write(dir.join(name), "").unwrap();
        }
        let names: Vec<String> = toml_files(&dir)
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["a.toml", "b.toml"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A scratch resources folder `name` holding the paper scenario's four files.
    fn paper_resources(name: &str) -> std::path::PathBuf {
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let dir = std::env::temp_dir()
            .join(format!("cdpr-fmu-common-{}", std::process::id()))
            .join(name);
        let _ = std::fs::remove_dir_all(&dir);
        write_resources(&repo.join("scenarios/paper.toml"), "paper", &dir).unwrap();
        dir
    }

    /// [`configuration`] of `dir` in a thread: its error, or a failure when it does not
    /// answer within 10 s (a FIFO read as a file would block it for ever).
    fn refusal(dir: &Path) -> String {
        let (tx, rx) = std::sync::mpsc::channel();
        let d = dir.to_path_buf();
        std::thread::spawn(move || {
            let _ = tx.send(configuration(&d).map(|c| c.is_some()));
        });
        match rx.recv_timeout(std::time::Duration::from_secs(10)) {
            Ok(Err(e)) => e.into_message(),
            Ok(Ok(c)) => panic!("accepted (configuration: {c})"),
            Err(_) => panic!("no answer within 10 s"),
        }
    }

    /// A resource file must be a regular file of at most MAX_RESOURCE_BYTES; a FIFO
    /// (which would block fmi2Instantiate for ever), a link to /dev/zero (which would allocate
    /// until memory ran out), a folder and an oversized file are refused at once, naming the file,
    /// its path and why. A link to a regular file is read.
    #[test]
    #[cfg(unix)]
    fn resource_files_are_regular_files_of_bounded_size() {
        let ok = paper_resources("ok");
        assert!(configuration(&ok).unwrap().is_some());
        let robot = ok.join(ROBOT_FILE);
        let text = std::fs::read_to_string(&robot).unwrap();
        type Make<'a> = &'a dyn Fn(&Path);
        let cases: [(&str, Make, &str); 5] = [
            (
                "fifo",
                &|p| {
                    let s = std::process::Command::new("mkfifo")
                        .arg(p)
                        .status()
                        .unwrap();
                    assert!(s.success());
                },
                "not a regular file but a FIFO",
            ),
            (
                "zero",
                &|p| std::os::unix::fs::symlink("/dev/zero", p).unwrap(),
                "not a regular file but a character device",
            ),
            (
                "folder",
                &|p| std::fs::create_dir(p).unwrap(),
                "not a regular file but a folder",
            ),
            (
                "large",
                &|p| {
                    let f = std::fs::File::create(p).unwrap();
                    f.set_len(MAX_RESOURCE_BYTES + 1).unwrap();
                },
                "1048577 bytes, more than the 1048576 bytes a resource file may have",
            ),
            (
                "link",
                &|p| std::os::unix::fs::symlink(&robot, p).unwrap(),
                "",
            ),
        ];
        for (name, make, why) in cases {
            let dir = paper_resources(name);
            let target = dir.join(ROBOT_FILE);
            std::fs::remove_file(&target).unwrap();
            make(&target);
            if why.is_empty() {
                let c = configuration(&dir).unwrap().unwrap();
                assert!(c.contains(&text), "{name}");
                continue;
            }
            let t0 = std::time::Instant::now();
            let e = refusal(&dir);
            assert!(
                e.starts_with(&format!(
                    "resources/{ROBOT_FILE} cannot be read ({}): {why}",
                    target.display()
                )),
                "{name}: {e}"
            );
            assert!(
                t0.elapsed().as_secs_f64() < 5.0,
                "{name}: {:?}",
                t0.elapsed()
            );
        }
        // the marker file too
        let dir = paper_resources("config-fifo");
        std::fs::remove_file(dir.join(CONFIG_FILE)).unwrap();
        std::os::unix::fs::symlink("/dev/zero", dir.join(CONFIG_FILE)).unwrap();
        assert!(refusal(&dir).contains("resources/fmu.toml cannot be read"));
    }

    /// A robot with drives is accepted: the setup keeps the drive data of both robots (the
    /// plant's true drive, the controller's nominal one).
    #[test]
    fn a_robot_with_drives_is_set_up_with_its_drive_data() {
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let dir = std::env::temp_dir()
            .join(format!("cdpr-fmu-common-{}", std::process::id()))
            .join("drives");
        let _ = std::fs::remove_dir_all(&dir);
        write_resources(
            &repo.join("scenarios/paper-drives.toml"),
            "paper-drives",
            &dir,
        )
        .unwrap();
        let text = configuration(&dir).unwrap().unwrap();
        let s = Setup::parse(&text).unwrap().scenario;
        let files = Scenario::load(&repo.join("scenarios/paper-drives.toml")).unwrap();
        assert!(s.plant.drive.is_some() && s.nominal.drive.is_some());
        assert_eq!(s.plant.drive, files.plant.drive);
        assert_eq!(s.nominal.drive, files.nominal.drive);
        // the default step: over drives at most the step a Jacobi master tracks at (0.5 ms,
        // half the sample period); the paper robot's at its sample period
        let setup = Setup::parse(&text).unwrap();
        let drives = cdpr_vars::<()>("CdprPlant", "plant", Some(&setup), |_| {});
        assert_eq!(
            drives.info().default_experiment,
            Some((0.0, 10.0, LONGEST_DRIVE_TRACKING_STEP))
        );
        assert!(LONGEST_DRIVE_TRACKING_STEP < s.sample_period);
        let paper =
            Setup::parse(&configuration(&paper_resources("step")).unwrap().unwrap()).unwrap();
        let ideal = cdpr_vars::<()>("CdprPlant", "plant", Some(&paper), |_| {});
        assert_eq!(ideal.info().default_experiment, Some((0.0, 10.0, 1e-3)));
    }

    /// At most MAX_CABLES cables per robot file and MAX_PULSES pulses, counted
    /// before the robot, the scenario or a declaration is built; the error names the file,
    /// the count and the limit. A robot of 100 000 cables does not fit in a resource file.
    #[test]
    fn the_cable_and_pulse_counts_are_bounded_before_anything_is_built() {
        let dir = paper_resources("limits");
        let base = configuration(&dir).unwrap().unwrap();
        let parts: Vec<&str> = base.split('\0').collect();
        let cable =
            "\n[[cable]]\nworld_anchor = [5.0, 5.0, 10.0]\nplatform_anchor = [-0.5, 0.4, 0.0]\n";
        let many = |n: usize| format!("{}{}", parts[1], cable.repeat(n - 8));
        let with = |i: usize, text: &str| {
            let mut p: Vec<String> = parts.iter().map(|s| s.to_string()).collect();
            p[i] = text.to_string();
            p.join("\0")
        };
        let e = Setup::parse(&with(1, &many(MAX_CABLES + 1)))
            .unwrap_err()
            .into_message();
        assert_eq!(
            e,
            "resources/robot.toml: 65 cables ([[cable]]), more than the 64 an FMU may declare"
        );
        let e = Setup::parse(&with(2, &many(MAX_CABLES + 1)))
            .unwrap_err()
            .into_message();
        assert!(e.starts_with("resources/nominal.toml: 65 cables"), "{e}");
        let pulse = "\n[[disturbance]]\nstart = 1.0\nend = 2.0\nedge = 0.1\nwrench = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n";
        let scenario = format!("{}{}", parts[3], pulse.repeat(MAX_PULSES));
        let e = Setup::parse(&with(3, &scenario))
            .unwrap_err()
            .into_message();
        assert!(
            e.starts_with(
                "resources/scenario.toml: 260 pulses ([[disturbance]]), more than the 256"
            ),
            "{e}"
        );
        // 100 000 cables: refused by the size of the file, at once
        std::fs::write(dir.join(ROBOT_FILE), many(100_000)).unwrap();
        let t0 = std::time::Instant::now();
        let e = configuration(&dir).unwrap_err().into_message();
        assert!(e.contains("a resource file may have"), "{e}");
        println!("100 000 cables refused in {:?}: {e}", t0.elapsed());
        assert!(t0.elapsed().as_secs_f64() < 5.0);
        // 64 cables (a file under the cap): refused at the count, before the robot is built
        std::fs::write(dir.join(ROBOT_FILE), many(MAX_CABLES + 1)).unwrap();
        let text = configuration(&dir).unwrap().unwrap();
        let t0 = std::time::Instant::now();
        assert!(Setup::parse(&text).is_err());
        println!("65 cables refused in {:?}", t0.elapsed());
    }

    #[test]
    fn messages_name_the_fmu_variables() {
        // (an edit of the paper robot, the FMU's message, the robot file's message)
        type Edit = fn(&mut RobotParams);
        let cases: [(Edit, &str, &str); 2] = [
            (
                |p| p.tension_max = p.tension_min,
                "tension_max: must be > tension_min",
                "tension.max: must be > tension.min",
            ),
            (
                |p| p.world_anchors[2].truncate(2),
                "world_anchor[3,1..3]: needs 3 numbers",
                "cable[3].world_anchor: needs 3 numbers",
            ),
        ];
        for (edit, fmu, file) in cases {
            let mut p = Robot::paper(50.0, 50.0).to_params();
            edit(&mut p);
            let e = build_robot(&p).unwrap_err().into_message();
            assert!(e.contains(fmu), "{e}");
            assert!(!e.contains("tension.") && !e.contains("cable["), "{e}");
            let shown = Robot::from_params(&p, "robot.toml")
                .unwrap_err()
                .to_string();
            assert!(shown.contains(file), "{shown}");
        }
    }
}
