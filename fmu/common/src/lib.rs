//! What the cdpr FMU adapters share: a variable [`Table`] that assigns value references and
//! maps them back to the adapter's own variable kinds, the robot parameter block
//! ([`RobotKey`]) of the plant and the controller, and the SI unit definitions.
//!
//! FMI names follow the structured convention: arrays are `name[i]`, matrices
//! `name[i,k]`, 1-based.

#![warn(missing_docs)]
// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

use cdpr::robot::{Robot, RobotParams};
use cdpr_fmi2::{Causality, UnitDef, ValueRef, Variability, Variable};

/// The number of cables of the built FMUs (FMI 2.0 variable lists are static).
pub const CABLES: usize = 8;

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

/// Unit of pose component j (0-based): m for x, y, z; rad for φ, θ, ψ.
pub fn pose_unit(j: usize) -> &'static str {
    if j < 3 {
        "m"
    } else {
        "rad"
    }
}

/// Unit of rate component j: m/s or rad/s.
pub fn rate_unit(j: usize) -> &'static str {
    if j < 3 {
        "m/s"
    } else {
        "rad/s"
    }
}

/// Unit of acceleration component j: m/s2 or rad/s2.
pub fn accel_unit(j: usize) -> &'static str {
    if j < 3 {
        "m/s2"
    } else {
        "rad/s2"
    }
}

/// Unit of wrench component j: N or N.m.
pub fn wrench_unit(j: usize) -> &'static str {
    if j < 3 {
        "N"
    } else {
        "N.m"
    }
}

/// Names of the pose components, for descriptions.
pub const AXES: [&str; 6] = ["x", "y", "z", "roll φ", "pitch θ", "yaw ψ"];

/// A variable table: the variables in declaration order, and per value-reference class the
/// adapter's key of each value reference (value references are 0-based per class).
#[derive(Debug, Clone)]
pub struct Table<K: Copy> {
    /// The variables, in modelDescription order.
    pub vars: Vec<Variable>,
    real: Vec<K>,
    integer: Vec<K>,
    boolean: Vec<K>,
}

impl<K: Copy> Default for Table<K> {
    fn default() -> Self {
        Self {
            vars: Vec::new(),
            real: Vec::new(),
            integer: Vec::new(),
            boolean: Vec::new(),
        }
    }
}

impl<K: Copy> Table<K> {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a Real variable built by `make(vr)`; returns its value reference.
    pub fn real(&mut self, key: K, make: impl FnOnce(ValueRef) -> Variable) -> ValueRef {
        let vr = self.real.len() as ValueRef;
        self.real.push(key);
        self.vars.push(make(vr));
        vr
    }

    /// Add an Integer or Enumeration variable built by `make(vr)`.
    pub fn integer(&mut self, key: K, make: impl FnOnce(ValueRef) -> Variable) -> ValueRef {
        let vr = self.integer.len() as ValueRef;
        self.integer.push(key);
        self.vars.push(make(vr));
        vr
    }

    /// Add a Boolean variable built by `make(vr)`.
    pub fn boolean(&mut self, key: K, make: impl FnOnce(ValueRef) -> Variable) -> ValueRef {
        let vr = self.boolean.len() as ValueRef;
        self.boolean.push(key);
        self.vars.push(make(vr));
        vr
    }

    /// The key of a Real value reference.
    pub fn real_key(&self, vr: ValueRef) -> Option<K> {
        self.real.get(vr as usize).copied()
    }
    /// The key of an Integer value reference.
    pub fn integer_key(&self, vr: ValueRef) -> Option<K> {
        self.integer.get(vr as usize).copied()
    }
    /// The key of a Boolean value reference.
    pub fn boolean_key(&self, vr: ValueRef) -> Option<K> {
        self.boolean.get(vr as usize).copied()
    }

    /// The value reference of the variable named `name`.
    pub fn vr(&self, name: &str) -> Option<ValueRef> {
        self.vars.iter().find(|v| v.name == name).map(|v| v.vr)
    }
}

/// A parameter of the robot block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotKey {
    /// Platform mass [kg].
    Mass,
    /// CoM component (0-based) in the platform frame [m].
    Com(usize),
    /// Inertia component (0-based: Ixx, Iyy, Izz, Ixy, Ixz, Iyz) about the CoM [kg m²].
    Inertia(usize),
    /// Gravity [m/s²].
    Gravity,
    /// World anchor (cable, coordinate), 0-based [m].
    WorldAnchor(usize, usize),
    /// Platform anchor (cable, coordinate), 0-based [m].
    PlatformAnchor(usize, usize),
    /// Minimum tension [N].
    TensionMin,
    /// Maximum tension [N].
    TensionMax,
}

const INERTIA_NAMES: [&str; 6] = ["Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];

/// Declare the robot parameter block with `robot`'s values as start values. `wrap` turns a
/// [`RobotKey`] into the adapter's key; `limits` adds `tension_min`/`tension_max`; `what`
/// says whose parameters they are (e.g. "true" or "nominal").
pub fn declare_robot<K: Copy>(
    table: &mut Table<K>,
    wrap: impl Fn(RobotKey) -> K,
    robot: &Robot,
    limits: bool,
    what: &str,
) {
    let p = robot.to_params();
    table.real(wrap(RobotKey::Mass), |vr| {
        Variable::parameter("mass", vr, p.mass, Some("kg"))
            .describe(format!("{what} platform mass"))
    });
    for k in 0..3 {
        table.real(wrap(RobotKey::Com(k)), |vr| {
            Variable::parameter(format!("com[{}]", k + 1), vr, p.com[k], Some("m")).describe(
                format!("{what} centre of mass, {} in the platform frame", AXES[k]),
            )
        });
    }
    for k in 0..6 {
        table.real(wrap(RobotKey::Inertia(k)), |vr| {
            Variable::parameter(
                format!("inertia[{}]", k + 1),
                vr,
                p.inertia[k],
                Some("kg.m2"),
            )
            .describe(format!(
                "{what} inertia about the centre of mass, platform frame: {}",
                INERTIA_NAMES[k]
            ))
        });
    }
    table.real(wrap(RobotKey::Gravity), |vr| {
        Variable::parameter("gravity", vr, p.gravity, Some("m/s2"))
            .describe("gravitational acceleration, acting along -z of the world frame")
    });
    for i in 0..CABLES {
        for k in 0..3 {
            table.real(wrap(RobotKey::WorldAnchor(i, k)), |vr| {
                Variable::parameter(
                    format!("world_anchor[{},{}]", i + 1, k + 1),
                    vr,
                    p.world_anchors[i][k],
                    Some("m"),
                )
                .describe(format!(
                    "cable {} exit point a_{}, {} in the world frame",
                    i + 1,
                    i + 1,
                    AXES[k]
                ))
            });
        }
    }
    for i in 0..CABLES {
        for k in 0..3 {
            table.real(wrap(RobotKey::PlatformAnchor(i, k)), |vr| {
                Variable::parameter(
                    format!("platform_anchor[{},{}]", i + 1, k + 1),
                    vr,
                    p.platform_anchors[i][k],
                    Some("m"),
                )
                .describe(format!(
                    "cable {} attachment point b_{}, {} in the platform frame",
                    i + 1,
                    i + 1,
                    AXES[k]
                ))
            });
        }
    }
    if limits {
        table.real(wrap(RobotKey::TensionMin), |vr| {
            Variable::parameter("tension_min", vr, p.tension_min, Some("N"))
                .describe("lowest admissible cable tension")
        });
        table.real(wrap(RobotKey::TensionMax), |vr| {
            Variable::parameter("tension_max", vr, p.tension_max, Some("N"))
                .describe("highest admissible cable tension")
        });
    }
}

/// Read a robot parameter.
pub fn get_robot(p: &RobotParams, key: RobotKey) -> f64 {
    match key {
        RobotKey::Mass => p.mass,
        RobotKey::Com(k) => p.com[k],
        RobotKey::Inertia(k) => p.inertia[k],
        RobotKey::Gravity => p.gravity,
        RobotKey::WorldAnchor(i, k) => p.world_anchors[i][k],
        RobotKey::PlatformAnchor(i, k) => p.platform_anchors[i][k],
        RobotKey::TensionMin => p.tension_min,
        RobotKey::TensionMax => p.tension_max,
    }
}

/// Write a robot parameter.
pub fn set_robot(p: &mut RobotParams, key: RobotKey, v: f64) {
    match key {
        RobotKey::Mass => p.mass = v,
        RobotKey::Com(k) => p.com[k] = v,
        RobotKey::Inertia(k) => p.inertia[k] = v,
        RobotKey::Gravity => p.gravity = v,
        RobotKey::WorldAnchor(i, k) => p.world_anchors[i][k] = v,
        RobotKey::PlatformAnchor(i, k) => p.platform_anchors[i][k] = v,
        RobotKey::TensionMin => p.tension_min = v,
        RobotKey::TensionMax => p.tension_max = v,
    }
}

/// Validate the robot parameters; the message names every bad parameter by its FMU
/// variable name.
pub fn build_robot(p: &RobotParams) -> Result<Robot, cdpr_fmi2::ModelError> {
    Robot::from_params(p, "parameters").map_err(|e| {
        let all: Vec<String> = e
            .problems
            .iter()
            .map(|q| {
                format!(
                    "{}: {}",
                    variable_of_key(&q.key),
                    variables_in_message(&q.message)
                )
            })
            .collect();
        cdpr_fmi2::ModelError::error(format!("invalid robot parameters: {}", all.join("; ")))
    })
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

/// A robot-description message with the keys it mentions (`tension.min`,
/// `cable[2].world_anchor`, ...) written as the FMU variables ([`variable_of_key`]).
pub fn variables_in_message(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while !rest.is_empty() {
        let key_len = if rest.starts_with("cable[") {
            // cable[N].field
            rest.find("].").map(|i| {
                i + 2
                    + rest[i + 2..]
                        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                        .unwrap_or(rest.len() - i - 2)
            })
        } else {
            [
                "tension.min",
                "tension.max",
                "platform.mass",
                "platform.com",
                "platform.inertia",
            ]
            .iter()
            .find(|k| {
                rest.starts_with(**k)
                    && !rest[k.len()..].starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_')
            })
            .map(|k| k.len())
        };
        let boundary = out
            .chars()
            .last()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'));
        match key_len {
            Some(n) if boundary => {
                out.push_str(&variable_of_key(&rest[..n]));
                rest = &rest[n..];
            }
            _ => {
                let c = rest.chars().next().expect("not empty");
                out.push(c);
                rest = &rest[c.len_utf8()..];
            }
        }
    }
    out
}

/// A Real output with `unit`, discrete variability (changes only at communication points).
pub fn discrete_output(name: String, vr: ValueRef, unit: Option<&str>) -> Variable {
    Variable::real(name, vr, Causality::Output, Variability::Discrete, unit)
}

/// Set the GUID of `info` from a hash of its whole modelDescription.xml (written with an
/// empty GUID): it changes whenever anything in the description changes (variables,
/// units, ModelStructure, capabilities), so an FMU never accepts another build's
/// modelDescription.xml.
pub fn with_guid(mut info: cdpr_fmi2::ModelInfo) -> cdpr_fmi2::ModelInfo {
    info.guid = String::new();
    let text = cdpr_fmi2::xml::model_description(&info);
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
    info
}

/// The unit of component j of a 6-vector group.
pub type UnitFn = fn(usize) -> &'static str;

/// A group of six variables: name, key constructor, unit of each component, description.
pub type Group<K> = (&'static str, fn(usize) -> K, UnitFn, &'static str);

/// The description of one of the cdpr FMUs: Co-Simulation (and Model Exchange when it has
/// `states`), variable communication steps, the paper's default experiment (0-10 s at
/// 1 ms), the SI units, no event indicators, and the GUID from [`with_guid`].
pub fn cdpr_model_info(
    name: &str,
    description: &str,
    variables: Vec<Variable>,
    states: Vec<ValueRef>,
    enumerations: Vec<cdpr_fmi2::Enumeration>,
) -> cdpr_fmi2::ModelInfo {
    with_guid(cdpr_fmi2::ModelInfo {
        model_name: name.into(),
        model_identifier: name.into(),
        guid: String::new(),
        description: description.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        co_simulation: true,
        model_exchange: !states.is_empty(),
        can_handle_variable_step: true,
        default_experiment: Some((0.0, 10.0, 1e-3)),
        units: units(),
        enumerations,
        log_categories: vec![],
        variables,
        states,
        event_indicators: 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_fmu_variables() {
        assert_eq!(
            variables_in_message("must be > tension.min (10 N), got 5 N"),
            "must be > tension_min (10 N), got 5 N"
        );
        assert_eq!(
            variables_in_message("coincides with cable[2].world_anchor at [1.0, 2.0, 3.0]"),
            "coincides with world_anchor[2,1..3] at [1.0, 2.0, 3.0]"
        );
        assert_eq!(
            variables_in_message("no key: x.tension.minimal"),
            "no key: x.tension.minimal"
        );
        let mut p = Robot::paper(50.0, 50.0).to_params();
        p.tension_max = p.tension_min;
        let e = build_robot(&p).unwrap_err().message;
        assert!(e.contains("tension_max: must be > tension_min"), "{e}");
        assert!(!e.contains("tension."), "{e}");
    }
}
