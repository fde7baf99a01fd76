//! modelDescription.xml (FMI 2.0) from a [`ModelInfo`].
//!
//! The output is deterministic (same bytes for the same `ModelInfo`): no generation date, a
//! fixed attribute order, reals in shortest round-trip form (`format_real`).
//!
//! ModelStructure:
//! * **Outputs**: every `causality=output` variable, in variable order; `dependencies` from
//!   [`Variable::dependencies`] restricted to the knowns of Continuous-Time/Event Mode
//!   (inputs, states, the independent variable), omitted (= depends on all) when `None`;
//! * **Derivatives**: one per continuous state, in the order of [`ModelInfo::states`] (that
//!   order defines the state vector of fmi2GetContinuousStates);
//! * **InitialUnknowns** (FMI 2.0 section 2.2.8): outputs with initial approx/calculated,
//!   calculated parameters, the state derivatives and states with initial approx/calculated,
//!   sorted by index; `dependencies` from the same list restricted to the knowns of
//!   initialization (inputs, variables with initial=exact such as parameters, the
//!   independent variable) as far as declared, and omitted (= depends on all) when a declared
//!   dependency is itself an initial unknown.
//!
//! `dependenciesKind` is not written (the FMI default, `dependent`, is always correct).

use std::collections::BTreeSet;
use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::check::{is_continuous_known, is_initial_known, resolve_dependency};
use crate::logging::STANDARD_CATEGORIES;
use crate::model::{format_real, TypeClass};
use crate::model::{Causality, Initial, ModelInfo, VarType, Variable};

/// The FMI 2.0 modelDescription.xml of `info`.
pub fn model_description(info: &ModelInfo) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_all(&mut w, info).expect("writing XML into a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

/// 1-based index of the variable with `vr` in `class`.
fn index1(info: &ModelInfo, class: TypeClass, vr: u32) -> Option<usize> {
    crate::check::index_of(info, class, vr).map(|i| i + 1)
}

/// `dependencies` of an Outputs/Derivatives entry (None = attribute omitted).
fn continuous_dependencies(info: &ModelInfo, v: &Variable) -> Option<String> {
    let deps = v.dependencies.as_ref()?;
    let mut idx = BTreeSet::new();
    for d in deps {
        let i = resolve_dependency(info, *d)?;
        if is_continuous_known(info, &info.variables[i]) {
            idx.insert(i + 1);
        }
    }
    Some(join(&idx))
}

/// `dependencies` of an InitialUnknowns entry (None = attribute omitted).
fn initial_dependencies(info: &ModelInfo, v: &Variable) -> Option<String> {
    let deps = v.dependencies.as_ref()?;
    let mut idx = BTreeSet::new();
    for d in deps {
        let i = resolve_dependency(info, *d)?;
        let known = &info.variables[i];
        if is_initial_known(known) {
            idx.insert(i + 1);
        } else if is_continuous_known(info, known) {
            // a state that is itself an initial unknown: its own dependencies are not
            // expanded here, so declare "depends on all knowns"
            return None;
        }
    }
    Some(join(&idx))
}

fn join(idx: &BTreeSet<usize>) -> String {
    idx.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The 0-based indices of the InitialUnknowns, sorted.
pub fn initial_unknowns(info: &ModelInfo) -> BTreeSet<usize> {
    let approx_or_calc = |v: &Variable| {
        matches!(
            v.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        )
    };
    let mut set = BTreeSet::new();
    for (i, v) in info.variables.iter().enumerate() {
        if (v.causality == Causality::Output && approx_or_calc(v))
            || v.causality == Causality::CalculatedParameter
        {
            set.insert(i);
        }
        if let Some(of) = v.derivative_of() {
            if approx_or_calc(v) {
                set.insert(i);
            }
            if let Some(s) = crate::check::index_of(info, TypeClass::Real, of) {
                if approx_or_calc(&info.variables[s]) {
                    set.insert(s);
                }
            }
        }
    }
    set
}

/// An XML boolean.
pub fn b(v: bool) -> &'static str {
    if v {
        "true"
    } else {
        "false"
    }
}

/// The XML declaration, then the `<fmiModelDescription>` start of `info` for FMI `version`
/// ("2.0", "3.0"): its name, its token under `token` (`guid`, `instantiationToken`), the
/// description and version when there are any, `tool` as the generation tool and the
/// structured naming convention; the caller adds its own attributes and the content.
pub fn write_root<'a>(
    w: &'a mut Writer<Vec<u8>>,
    info: &'a ModelInfo,
    version: &'a str,
    token: &'a str,
    tool: &'a str,
) -> io::Result<quick_xml::writer::ElementWriter<'a, Vec<u8>>> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut root = w
        .create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", version))
        .with_attribute(("modelName", info.model_name.as_str()))
        .with_attribute((token, info.guid.as_str()));
    if !info.description.is_empty() {
        root = root.with_attribute(("description", info.description.as_str()));
    }
    if !info.version.is_empty() {
        root = root.with_attribute(("version", info.version.as_str()));
    }
    Ok(root
        .with_attribute(("generationTool", tool))
        .with_attribute(("variableNamingConvention", "structured")))
}

fn write_all(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let n_ei = info.event_indicators.to_string();
    write_root(w, info, "2.0", "guid", "fmi2-export")?
        .with_attribute(("numberOfEventIndicators", n_ei.as_str()))
        .write_inner_content(|w| write_body(w, info))?;
    Ok(())
}

fn write_body(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    write_interfaces(w, info)?;
    write_units(w, info)?;
    write_enumerations(w, info)?;
    write_log_categories(w, &STANDARD_CATEGORIES, info)?;
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for (i, v) in info.variables.iter().enumerate() {
                w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                    " index {} ",
                    i + 1
                ))))?;
                write_variable(w, info, v)?;
            }
            Ok(())
        })?;
    write_model_structure(w, info)
}

/// `<ModelExchange>` and `<CoSimulation>`, those the model provides.
fn write_interfaces(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let id = info.model_identifier.as_str();
    if info.model_exchange {
        w.create_element("ModelExchange")
            .with_attribute(("modelIdentifier", id))
            .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
            .with_attribute(("canGetAndSetFMUstate", "true"))
            .with_attribute(("canSerializeFMUstate", "true"))
            .with_attribute(("providesDirectionalDerivative", "false"))
            .write_empty()?;
    }
    if info.co_simulation {
        w.create_element("CoSimulation")
            .with_attribute(("modelIdentifier", id))
            .with_attribute((
                "canHandleVariableCommunicationStepSize",
                b(info.can_handle_variable_step),
            ))
            .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
            .with_attribute(("canGetAndSetFMUstate", "true"))
            .with_attribute(("canSerializeFMUstate", "true"))
            .with_attribute(("providesDirectionalDerivative", "false"))
            .with_attribute(("canInterpolateInputs", "false"))
            .with_attribute(("maxOutputDerivativeOrder", "0"))
            .write_empty()?;
    }
    Ok(())
}

/// `<outer>` with one `<inner name="…">` per item of `items`, its content written by
/// `content`; nothing when there are no items (the same in FMI 2.0 and 3.0).
pub fn write_named<T>(
    w: &mut Writer<Vec<u8>>,
    outer: &str,
    inner: &str,
    items: &[T],
    name: impl Fn(&T) -> &str,
    content: impl Fn(&mut Writer<Vec<u8>>, &T) -> io::Result<()>,
) -> io::Result<()> {
    if !items.is_empty() {
        w.create_element(outer).write_inner_content(|w| {
            for item in items {
                w.create_element(inner)
                    .with_attribute(("name", name(item)))
                    .write_inner_content(|w| content(w, item))?;
            }
            Ok(())
        })?;
    }
    Ok(())
}

/// `<UnitDefinitions>`, when there are units (the same element in FMI 2.0 and 3.0).
pub fn write_units(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    write_named(
        w,
        "UnitDefinitions",
        "Unit",
        &info.units,
        |u| u.name.as_str(),
        |w, u| {
            let exps = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)];
            let strs: Vec<(&str, String)> = exps
                .iter()
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| (*n, e.to_string()))
                .collect();
            w.create_element("BaseUnit")
                .with_attributes(strs.iter().map(|(n, e)| (*n, e.as_str())))
                .write_empty()?;
            Ok(())
        },
    )
}

/// `<TypeDefinitions>` of the enumerations, when there are any.
fn write_enumerations(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    write_named(
        w,
        "TypeDefinitions",
        "SimpleType",
        &info.enumerations,
        |e| e.name.as_str(),
        |w, e| {
            w.create_element("Enumeration")
                .write_inner_content(|w| write_items(w, e))?;
            Ok(())
        },
    )
}

/// The `<Item>`s of the enumeration `e` (the same element in FMI 2.0 and 3.0).
pub fn write_items(w: &mut Writer<Vec<u8>>, e: &crate::Enumeration) -> io::Result<()> {
    for (name, value, desc) in &e.items {
        let value = value.to_string();
        let mut item = w
            .create_element("Item")
            .with_attribute(("name", name.as_str()))
            .with_attribute(("value", value.as_str()));
        if !desc.is_empty() {
            item = item.with_attribute(("description", desc.as_str()));
        }
        item.write_empty()?;
    }
    Ok(())
}

/// `<LogCategories>` (the layer's `standard` ones first, then the model's) and
/// `<DefaultExperiment>`: the same elements in FMI 2.0 and 3.0.
pub fn write_log_categories(
    w: &mut Writer<Vec<u8>>,
    standard: &[(&str, &str)],
    info: &ModelInfo,
) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        let standard = standard.iter().map(|(n, d)| (*n, *d));
        let own = info
            .log_categories
            .iter()
            .map(|(n, d)| (n.as_str(), d.as_str()));
        for (name, desc) in standard.chain(own) {
            let mut c = w.create_element("Category").with_attribute(("name", name));
            if !desc.is_empty() {
                c = c.with_attribute(("description", desc));
            }
            c.write_empty()?;
        }
        Ok(())
    })?;

    if let Some((start, stop, step)) = info.default_experiment {
        let (start, stop, step) = (format_real(start), format_real(stop), format_real(step));
        w.create_element("DefaultExperiment")
            .with_attribute(("startTime", start.as_str()))
            .with_attribute(("stopTime", stop.as_str()))
            .with_attribute(("stepSize", step.as_str()))
            .write_empty()?;
    }
    Ok(())
}

/// `<ModelStructure>`: outputs, derivatives and initial unknowns with their dependencies.
fn write_model_structure(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            let outputs: Vec<(usize, Option<String>)> = info
                .variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Output)
                .map(|(i, v)| (i + 1, continuous_dependencies(info, v)))
                .collect();
            write_unknowns(w, "Outputs", &outputs)?;

            let derivatives: Vec<(usize, Option<String>)> = info
                .states
                .iter()
                .filter_map(|s| {
                    info.variables
                        .iter()
                        .position(|v| v.derivative_of() == Some(*s))
                        .map(|i| (i + 1, continuous_dependencies(info, &info.variables[i])))
                })
                .collect();
            write_unknowns(w, "Derivatives", &derivatives)?;

            let initial: Vec<(usize, Option<String>)> = initial_unknowns(info)
                .into_iter()
                .map(|i| (i + 1, initial_dependencies(info, &info.variables[i])))
                .collect();
            write_unknowns(w, "InitialUnknowns", &initial)?;
            Ok(())
        })?;
    Ok(())
}

fn write_unknowns(
    w: &mut Writer<Vec<u8>>,
    element: &str,
    unknowns: &[(usize, Option<String>)],
) -> io::Result<()> {
    if unknowns.is_empty() {
        return Ok(());
    }
    w.create_element(element).write_inner_content(|w| {
        for (index, deps) in unknowns {
            let index = index.to_string();
            let mut u = w
                .create_element("Unknown")
                .with_attribute(("index", index.as_str()));
            if let Some(d) = deps {
                u = u.with_attribute(("dependencies", d.as_str()));
            }
            u.write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_variable(w: &mut Writer<Vec<u8>>, info: &ModelInfo, v: &Variable) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut sv = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name.as_str()))
        .with_attribute(("valueReference", vr.as_str()));
    if !v.description.is_empty() {
        sv = sv.with_attribute(("description", v.description.as_str()));
    }
    sv = sv
        .with_attribute(("causality", v.causality.as_str()))
        .with_attribute(("variability", v.variability.as_str()));
    if let (Some(initial), false) = (
        v.initial,
        matches!(v.causality, Causality::Input | Causality::Independent),
    ) {
        sv = sv.with_attribute(("initial", initial.as_str()));
    }
    sv.write_inner_content(|w| {
        let start = v.start.as_ref().map(|s| s.to_xml_string());
        let mut el = w.create_element(v.ty.element_name());
        match &v.ty {
            VarType::Enumeration { type_name } => {
                el = el.with_attribute(("declaredType", type_name.as_str()));
            }
            VarType::Real {
                unit,
                derivative_of,
            } => {
                if let Some(u) = unit {
                    el = el.with_attribute(("unit", u.as_str()));
                }
                if let Some(of) = derivative_of {
                    if let Some(i) = index1(info, TypeClass::Real, *of) {
                        el = el.with_attribute(("derivative", i.to_string().as_str()));
                    }
                }
            }
            _ => {}
        }
        if matches!(v.ty, VarType::Real { .. } | VarType::Integer) {
            if let Some(min) = &v.min {
                el = el.with_attribute(("min", min.to_xml_string().as_str()));
            }
            if let Some(max) = &v.max {
                el = el.with_attribute(("max", max.to_xml_string().as_str()));
            }
        }
        if let Some(s) = &start {
            el = el.with_attribute(("start", s.as_str()));
        }
        el.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Enumeration, Start, UnitDef, Variability};

    pub(crate) fn sample() -> ModelInfo {
        ModelInfo {
            model_name: "Sample & <Model>".into(),
            model_identifier: "Sample".into(),
            guid: "{1234}".into(),
            description: "a \"quoted\" description".into(),
            version: "1.0".into(),
            co_simulation: true,
            model_exchange: true,
            can_handle_variable_step: true,
            default_experiment: Some((0.0, 10.0, 0.1)),
            units: vec![
                UnitDef::new("m", 0, 1, 0, 0),
                UnitDef::new("N", 1, 1, -2, 0),
            ],
            enumerations: vec![Enumeration::new(
                "Mode",
                &[("slow", 1, "slowly"), ("fast", 2, "")],
            )],
            log_categories: vec![("logModel".into(), "model messages".into())],
            variables: vec![
                Variable::time(0),
                Variable::state("x", 1, 0.1, Some("m")).describe("position"),
                Variable::derivative("der(x)", 2, 1, None).depends_on(vec![1, 3]),
                Variable::input("u", 3, 0.0, Some("N")),
                Variable::output("y", 4, Some("m")).depends_on(vec![1, 5]),
                Variable::parameter("k", 5, 1e-7, None),
                Variable::output("z", 6, None),
                Variable::enumeration("mode", 0, "Mode", Causality::Parameter, Variability::Fixed)
                    .with_start(Start::Integer(2)),
                Variable::real(
                    "kc",
                    7,
                    Causality::CalculatedParameter,
                    Variability::Fixed,
                    None,
                ),
            ],
            states: vec![1],
            event_indicators: 0,
        }
    }

    #[test]
    fn deterministic_and_escaped() {
        let a = model_description(&sample());
        assert_eq!(a, model_description(&sample()));
        assert!(a.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
        assert!(
            a.contains("modelName=\"Sample &amp; &lt;Model&gt;\""),
            "{a}"
        );
        assert!(a.contains("description=\"a &quot;quoted&quot; description\""));
        assert!(
            a.contains("start=\"1e-7\""),
            "reals in shortest round-trip form"
        );
        for want in [
            "<Real unit=\"m\" start=\"0.1\"/>",
            "<BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>",
            "<Enumeration declaredType=\"Mode\" start=\"2\"/>",
            "<Item name=\"slow\" value=\"1\" description=\"slowly\"/>",
            "<Category name=\"logStatusError\"",
            "<Category name=\"logModel\" description=\"model messages\"/>",
            "numberOfEventIndicators=\"0\"",
        ] {
            assert!(a.contains(want), "{want} missing in {a}");
        }
    }

    #[test]
    fn integer_min_max() {
        let mut info = sample();
        info.variables.push(
            Variable::integer("code", 1, Causality::Parameter, Variability::Fixed)
                .with_min_max(1, 3)
                .with_start(Start::Integer(2)),
        );
        let a = model_description(&info);
        assert!(
            a.contains("<Integer min=\"1\" max=\"3\" start=\"2\"/>"),
            "{a}"
        );
    }

    #[test]
    fn model_structure() {
        let a = model_description(&sample());
        // y (index 5) depends on the state x (index 2); the parameter k is no Outputs known
        assert!(a.contains("<Outputs>\n      <Unknown index=\"5\" dependencies=\"2\"/>\n      <Unknown index=\"7\"/>"), "{a}");
        // der(x) (index 3) = derivative of index 2, depends on x and u
        assert!(a.contains("<Real derivative=\"2\"/>"), "{a}");
        assert!(
            a.contains("<Derivatives>\n      <Unknown index=\"3\" dependencies=\"2 4\"/>"),
            "{a}"
        );
        // initial unknowns: der(x) (state x is exact: known at init), y, z, kc
        // y at init depends on x (exact state) and k (parameter)
        assert!(a.contains(
            "<InitialUnknowns>\n      <Unknown index=\"3\" dependencies=\"2 4\"/>\n      <Unknown index=\"5\" dependencies=\"2 6\"/>\n      <Unknown index=\"7\"/>\n      <Unknown index=\"9\"/>"
        ), "{a}");
    }

    #[test]
    fn passes_fmi_rs_validation() {
        let xml = model_description(&sample());
        let md = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml).unwrap();
        assert_eq!(fmi_rs_problems(&md), Vec::<String>::new());
        assert_eq!(md.modelVariables.len(), 9);
        assert_eq!(md.guid, "{1234}");
    }

    #[test]
    fn initial_unknowns_with_approx_state() {
        let mut info = sample();
        info.variables[1].initial = Some(Initial::Approx);
        let xml = model_description(&info);
        // the state x is now an initial unknown; y depends on it: no dependencies attribute
        assert!(xml.contains("<InitialUnknowns>\n      <Unknown index=\"2\"/>\n      <Unknown index=\"3\"/>\n      <Unknown index=\"5\"/>"), "{xml}");
        let md = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml).unwrap();
        assert_eq!(fmi_rs_problems(&md), Vec::<String>::new());
    }

    #[test]
    fn validations_on_many_threads_take_turns() {
        // without the lock in fmi_rs_problems this crashes the test binary (SIGSEGV here,
        // the flex error in CI) within a few hundred concurrent validations
        let xml = model_description(&sample());
        let threads: Vec<_> = (0..4)
            .map(|_| {
                let xml = xml.clone();
                std::thread::spawn(move || {
                    for _ in 0..100 {
                        let md =
                            fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml)
                                .unwrap();
                        assert!(fmi_rs_problems(&md).is_empty());
                    }
                })
            })
            .collect();
        for thread in threads {
            thread.join().unwrap();
        }
    }

    /// fmi-rs's `validate` checks variable names with a non-reentrant flex scanner
    /// (structured_variable_name.yy.c, global buffer state): two validations on two test
    /// threads at once abort the process ("fatal flex scanner internal error--end of buffer
    /// missed", seen in CI). Validations in this binary take turns.
    fn fmi_rs_problems(md: &fmi_rs::model_description::fmi2::ModelDescription) -> Vec<String> {
        static SCANNER: std::sync::Mutex<()> = std::sync::Mutex::new(());
        let _turn = SCANNER
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        md.validate().into_iter().map(|p| p.message).collect()
    }
}
