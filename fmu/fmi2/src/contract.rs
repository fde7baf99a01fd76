//! The committed modelDescription.xml as a contract: one test helper for every FMU crate.
//!
//! ```ignore
//! #[test]
//! fn model_description_is_the_committed_one() {
//!     fmi2_export::contract::verify::<MyModel>(
//!         concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml"),
//!         env!("CARGO_PKG_NAME"),
//!     );
//! }
//! ```

use crate::declare::Access;
use crate::model::{InstanceContext, Interface, Model, Start};

/// The environment variable that makes [`verify`] write the generated description.
pub const UPDATE: &str = "UPDATE_MODEL_DESCRIPTION";

/// Panics unless `M`'s declaration passes the layer's checks ([`crate::check::check`]), a
/// new instance holds the declared start values ([`start_mismatches`]) and the
/// modelDescription.xml it generates equals the file at `committed`. With
/// `UPDATE_MODEL_DESCRIPTION` set, the file is written first (review the diff, then
/// commit it). `package` names the crate in the message (how to regenerate).
pub fn verify<M: Model>(committed: &str, package: &str) {
    let info = M::info();
    let problems = crate::check::check(&info);
    assert!(problems.is_empty(), "{problems:#?}");
    let starts = start_mismatches::<M>();
    assert!(starts.is_empty(), "{starts:#?}");
    verify_file(committed, &crate::xml::model_description(&info), package);
}

/// Panics unless the file at `committed` holds `generated`; with `UPDATE_MODEL_DESCRIPTION`
/// set, `generated` is written there first. `package` names the crate in the message (how
/// to regenerate).
pub fn verify_file(committed: &str, generated: &str, package: &str) {
    if std::env::var_os(UPDATE).is_some() {
        std::fs::write(committed, generated).expect("write modelDescription");
    }
    let on_disk = std::fs::read_to_string(committed).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{committed} differs from what the code generates: the declaration changed. Review the change, then regenerate it with {UPDATE}=1 cargo test -p {package} --test model_description"
    );
}

/// The variables whose declared start value differs from what a new instance holds (read
/// through the declared accessor of an instance of each interface the model provides), one
/// line each: the start value is written once in the declaration, the instance's default in
/// [`Model::instantiate`], and this keeps the two equal. Empty = consistent.
pub fn start_mismatches<M: Model>() -> Vec<String> {
    configured_start_mismatches::<M>(None).expect("no configuration")
}

/// [`start_mismatches`] for the declaration of a configuration ([`Model::configuration`]
/// of the folder `resource_dir`; `None` = the model's own), after the layer's checks of
/// that declaration (their problems are returned too). An error: the folder holds no
/// configuration, or it cannot be declared.
pub fn configured_start_mismatches<M: Model>(
    resource_dir: Option<&std::path::Path>,
) -> Result<Vec<String>, String> {
    let (configuration, (info, access)) = match resource_dir {
        None => (None, M::declare().into_parts()),
        Some(dir) => {
            let text = M::configuration(dir)?
                .ok_or_else(|| format!("{} holds no configuration", dir.display()))?;
            let vars = M::declare_configured(&text)?;
            (Some(std::sync::Arc::<str>::from(text)), vars.into_parts())
        }
    };
    let mut out = crate::check::check(&info);
    let interfaces = [
        (info.co_simulation, Interface::CoSimulation),
        (info.model_exchange, Interface::ModelExchange),
    ];
    for (_, interface) in interfaces.into_iter().filter(|(on, _)| *on) {
        let ctx = InstanceContext {
            instance_name: "contract".into(),
            interface,
            resource_dir: resource_dir.map(std::path::Path::to_path_buf),
            configuration: configuration.clone(),
        };
        let mut m = match M::instantiate(&ctx) {
            Ok(m) => m,
            Err(e) => {
                out.push(format!("{interface:?}: fmi2Instantiate failed: {e}"));
                continue;
            }
        };
        for (v, a) in info.variables.iter().zip(&access) {
            let Some(start) = &v.start else { continue };
            let held = match a {
                Access::Time => continue,
                Access::Real(a) => a.get(&mut m).map(Start::Real),
                Access::Integer(a) => a.get(&mut m).map(Start::Integer),
                Access::Boolean(a) => a.get(&mut m).map(Start::Boolean),
                Access::String(a) => a.get(&mut m).map(Start::String),
            };
            match held {
                Ok(h) if &h == start => {}
                Ok(h) => out.push(format!(
                    "{interface:?}: '{}' is declared with start {start:?}, a new instance holds {h:?}",
                    v.name
                )),
                Err(e) => out.push(format!("{interface:?}: '{}' cannot be read: {e}", v.name)),
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::declare::Vars;
    use crate::model::{Log, ModelInfo, ModelResult};
    use serde::{Deserialize, Serialize};

    #[derive(Clone, Serialize, Deserialize)]
    struct Gain {
        k: f64,
        n: i32,
    }

    impl Model for Gain {
        fn declare() -> Vars<Self> {
            let mut v: Vars<Self> = Vars::new(ModelInfo::named("Gain", "test"));
            v.info_mut().guid = "{g}".into();
            v.real("k").parameter().start(2.0).field(|m| &mut m.k);
            v.integer("n").parameter().start(3).field(|m| &mut m.n);
            v
        }
        fn instantiate(_ctx: &InstanceContext) -> ModelResult<Self> {
            // n differs from its declared start
            Ok(Gain { k: 2.0, n: 4 })
        }
        fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
            Ok(())
        }
    }

    #[test]
    fn a_default_that_differs_from_the_declared_start_is_named() {
        assert_eq!(
            start_mismatches::<Gain>(),
            vec!["CoSimulation: 'n' is declared with start Integer(3), a new instance holds Integer(4)"]
        );
    }
}
