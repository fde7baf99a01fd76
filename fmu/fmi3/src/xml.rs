//! modelDescription.xml (FMI 3.0) from a [`ModelInfo`] and its [`Layout`].
//!
//! Deterministic like the FMI 2.0 one (no date, fixed attribute order, reals in shortest
//! round-trip form). ModelStructure lists the FMI 2.0 unknowns by the FMI 3.0 variable
//! they are in: `Output` (every output, in `ModelVariables` order), `ContinuousStateDerivative`
//! (in the order of the states, [`ModelInfo::states`]) and `InitialUnknown` (the FMI 2.0
//! set); the dependencies are the FMI 2.0 ones (fmi2-export's rules) mapped to FMI 3.0
//! variables, omitted (= depends on all) when an element's are.

use std::collections::BTreeSet;
use std::io;

use fmi2_export::check::{is_continuous_known, is_initial_known, resolve_dependency};
use fmi2_export::xml::b;
use fmi2_export::{Causality, ModelInfo, Start, TypeClass, VarType, Variable};
use quick_xml::Writer;

use crate::arrays::{layout, merge_descriptions, Dim, Fmi3Var, Kind, Layout};
use crate::{Error, Options};

/// The log categories of the layer (the same names as FMI 2.0's, with FMI 3.0 statuses).
const CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "State transitions: initialization, event mode, termination, reset",
    ),
    ("logStatusWarning", "Messages with status fmi3Warning"),
    ("logStatusDiscard", "Messages with status fmi3Discard"),
    (
        "logStatusError",
        "Messages with status fmi3Error (always delivered, even with logging off)",
    ),
    (
        "logStatusFatal",
        "Messages with status fmi3Fatal (always delivered, even with logging off)",
    ),
    (
        "logAll",
        "Everything, including a trace of every fmi3 call with its arguments",
    ),
];

type W = Writer<Vec<u8>>;

/// The FMI 3.0 modelDescription.xml of `info` (see the crate documentation for how the
/// FMI 2.0 variables map); an error when `options` do not fit the declaration.
pub fn model_description(info: &ModelInfo, options: &Options) -> Result<String, Error> {
    let layout = layout(info, options)?;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_all(&mut w, info, options, &layout).expect("writing XML into a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

fn write_all(w: &mut W, info: &ModelInfo, options: &Options, l: &Layout) -> io::Result<()> {
    fmi2_export::xml::write_root(w, info, "3.0", "instantiationToken", "fmi3-export")?
        .write_inner_content(|w| {
            write_interfaces(w, info, options)?;
            fmi2_export::xml::write_units(w, info)?;
            write_types(w, info)?;
            fmi2_export::xml::write_log_categories(w, &CATEGORIES, info)?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in &l.variables {
                        write_variable(w, info, options, l, v)?;
                    }
                    Ok(())
                })?;
            write_model_structure(w, info, l)
        })?;
    Ok(())
}

/// `<ModelExchange>` and `<CoSimulation>`, those the model provides.
fn write_interfaces(w: &mut W, info: &ModelInfo, options: &Options) -> io::Result<()> {
    let id = info.model_identifier.as_str();
    if info.model_exchange {
        w.create_element("ModelExchange")
            .with_attribute(("modelIdentifier", id))
            .with_attribute(("canGetAndSetFMUState", "true"))
            .with_attribute(("canSerializeFMUState", "true"))
            .with_attribute(("needsCompletedIntegratorStep", "false"))
            .write_empty()?;
    }
    if info.co_simulation {
        w.create_element("CoSimulation")
            .with_attribute(("modelIdentifier", id))
            .with_attribute(("canGetAndSetFMUState", "true"))
            .with_attribute(("canSerializeFMUState", "true"))
            .with_attribute((
                "canHandleVariableCommunicationStepSize",
                b(info.can_handle_variable_step),
            ))
            .with_attribute(("hasEventMode", b(options.has_event_mode)))
            .with_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"))
            .write_empty()?;
    }
    Ok(())
}

/// `<TypeDefinitions>`: an `EnumerationType` per enumeration, when there are any.
fn write_types(w: &mut W, info: &ModelInfo) -> io::Result<()> {
    fmi2_export::xml::write_named(
        w,
        "TypeDefinitions",
        "EnumerationType",
        &info.enumerations,
        |e| e.name.as_str(),
        fmi2_export::xml::write_items,
    )
}

/// The FMI 3.0 element name of a type: `Float64` for a Real, `Int32` for an Integer, else
/// the FMI 2.0 name (`Boolean`, `String` and `Enumeration` are the same in both).
fn element(ty: &VarType) -> &'static str {
    match ty {
        VarType::Real { .. } => "Float64",
        VarType::Integer => "Int32",
        other => other.element_name(),
    }
}

/// The added `time` or the structural parameter `cables`.
fn write_added(w: &mut W, options: &Options, v: &Fmi3Var) -> io::Result<()> {
    let vr = v.vr.to_string();
    let e = w
        .create_element(if v.kind == Kind::Cables {
            "UInt64"
        } else {
            "Float64"
        })
        .with_attribute(("name", v.name.as_str()))
        .with_attribute(("valueReference", vr.as_str()));
    if v.kind == Kind::Cables {
        let m = options.cables.to_string();
        e.with_attribute(("description", "number of cables m of the robot: the size of the cable arrays (fixed by the robot the FMU is declared for)"))
            .with_attribute(("causality", "structuralParameter"))
            .with_attribute(("variability", "fixed"))
            .with_attribute(("start", m.as_str()))
            .write_empty()?;
    } else {
        e.with_attribute(("description", "simulation time"))
            .with_attribute(("causality", "independent"))
            .with_attribute(("variability", "continuous"))
            .with_attribute(("unit", "s"))
            .write_empty()?;
    }
    Ok(())
}

fn write_variable(
    w: &mut W,
    info: &ModelInfo,
    options: &Options,
    l: &Layout,
    v: &Fmi3Var,
) -> io::Result<()> {
    let Some(first) = v.members.first().map(|i| &info.variables[*i]) else {
        return write_added(w, options, v);
    };
    let members: Vec<&Variable> = v.members.iter().map(|i| &info.variables[*i]).collect();
    let vr = v.vr.to_string();
    let texts: Vec<&str> = members.iter().map(|m| m.description.as_str()).collect();
    // a matrix: each row's descriptions merged, then the rows'
    let description = match v.dims.as_slice() {
        [_, Dim::Fixed(columns)] if *columns > 0 => {
            let rows: Vec<String> = texts.chunks(*columns).map(merge_descriptions).collect();
            merge_descriptions(&rows.iter().map(String::as_str).collect::<Vec<_>>())
        }
        _ => merge_descriptions(&texts),
    };
    let mut e = w
        .create_element(element(&first.ty))
        .with_attribute(("name", v.name.as_str()))
        .with_attribute(("valueReference", vr.as_str()));
    if !description.is_empty() {
        e = e.with_attribute(("description", description.as_str()));
    }
    e = e
        .with_attribute(("causality", first.causality.as_str()))
        .with_attribute(("variability", first.variability.as_str()));
    if let (Some(initial), false) = (
        first.initial,
        matches!(first.causality, Causality::Input | Causality::Independent),
    ) {
        e = e.with_attribute(("initial", initial.as_str()));
    }
    match &first.ty {
        VarType::Enumeration { type_name } => {
            e = e.with_attribute(("declaredType", type_name.as_str()));
        }
        VarType::Real { unit: Some(u), .. } => e = e.with_attribute(("unit", u.as_str())),
        _ => {}
    }
    let bound = |b: &Option<Start>| b.as_ref().map(Start::to_xml_string);
    if let Some(min) = bound(&first.min) {
        e = e.with_attribute(("min", min.as_str()));
    }
    if let Some(max) = bound(&first.max) {
        e = e.with_attribute(("max", max.as_str()));
    }
    let starts: Option<Vec<String>> = members
        .iter()
        .map(|m| m.start.as_ref().map(Start::to_xml_string))
        .collect();
    let string = first.class() == TypeClass::String;
    if let (Some(s), false) = (&starts, string) {
        e = e.with_attribute(("start", s.join(" ").as_str()));
    }
    if let Some(of) = first.derivative_of() {
        let state = info
            .variables
            .iter()
            .position(|x| x.class() == TypeClass::Real && x.vr == of);
        if let Some(s) = state {
            e = e.with_attribute((
                "derivative",
                l.variables[l.owner[s]].vr.to_string().as_str(),
            ));
        }
    }
    if v.dims.is_empty() && !(string && starts.is_some()) {
        e.write_empty()?;
        return Ok(());
    }
    e.write_inner_content(|w| {
        for d in &v.dims {
            let d = match d {
                Dim::Fixed(n) => ("start", n.to_string()),
                Dim::Cables => ("valueReference", l.variables[1].vr.to_string()),
            };
            w.create_element("Dimension")
                .with_attribute((d.0, d.1.as_str()))
                .write_empty()?;
        }
        for s in starts.iter().flatten().filter(|_| string) {
            w.create_element("Start")
                .with_attribute(("value", s.as_str()))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The FMI 3.0 value references an FMI 2.0 unknown depends on, by fmi2-export's rules
/// (`continuous`: the knowns of Continuous-Time/Event Mode, else those of initialization);
/// `None` = depends on all.
fn dependencies(
    info: &ModelInfo,
    l: &Layout,
    v: &Variable,
    continuous: bool,
) -> Option<BTreeSet<u32>> {
    let mut out = BTreeSet::new();
    for d in v.dependencies.as_ref()? {
        let i = resolve_dependency(info, *d)?;
        let known = &info.variables[i];
        let counts = if continuous {
            is_continuous_known(info, known)
        } else if is_initial_known(known) {
            true
        } else if is_continuous_known(info, known) {
            // a state that is itself an initial unknown (as in fmi2-export's XML)
            return None;
        } else {
            false
        };
        if counts {
            out.insert(l.variables[l.owner[i]].vr);
        }
    }
    Some(out)
}

/// The union of the dependencies of the members of `k` (`None` if one has `None`).
fn union(info: &ModelInfo, l: &Layout, k: usize, continuous: bool) -> Option<String> {
    let mut all = BTreeSet::new();
    for i in &l.variables[k].members {
        all.extend(dependencies(info, l, &info.variables[*i], continuous)?);
    }
    Some(all.iter().map(u32::to_string).collect::<Vec<_>>().join(" "))
}

fn write_model_structure(w: &mut W, info: &ModelInfo, l: &Layout) -> io::Result<()> {
    let outputs: Vec<usize> = (0..l.variables.len())
        .filter(|k| {
            l.variables[*k]
                .members
                .first()
                .is_some_and(|i| info.variables[*i].causality == Causality::Output)
        })
        .collect();
    let mut derivatives: Vec<usize> = Vec::new();
    for s in &info.states {
        let d = info
            .variables
            .iter()
            .position(|v| v.derivative_of() == Some(*s));
        if let Some(k) = d.map(|i| l.owner[i]).filter(|k| !derivatives.contains(k)) {
            derivatives.push(k);
        }
    }
    let initial: BTreeSet<usize> = fmi2_export::xml::initial_unknowns(info)
        .into_iter()
        .map(|i| l.owner[i])
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            let lists = [
                ("Output", outputs, true),
                ("ContinuousStateDerivative", derivatives, true),
                ("InitialUnknown", initial.into_iter().collect(), false),
            ];
            for (name, list, continuous) in lists {
                for k in list {
                    let vr = l.variables[k].vr.to_string();
                    let deps = union(info, l, k, continuous);
                    let mut u = w
                        .create_element(name)
                        .with_attribute(("valueReference", vr.as_str()));
                    if let Some(d) = &deps {
                        u = u.with_attribute(("dependencies", d.as_str()));
                    }
                    u.write_empty()?;
                }
            }
            Ok(())
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::{Enumeration, Initial, UnitDef, Variability};

    /// A model with every type: a cable array, a 2x2 matrix, a scalar String parameter, a
    /// Boolean array, an enumeration, an output depending on the cable array.
    fn sample() -> ModelInfo {
        let mut info = ModelInfo::named("S", "sample");
        info.guid = "{1}".into();
        info.units = vec![UnitDef::new("N", 1, 1, -2, 0)];
        info.enumerations = vec![Enumeration::new("Mode", &[("a", 1, "first"), ("b", 2, "")])];
        let p = |name: &str, vr, start| {
            Variable::input(name, vr, start, Some("N")).describe(format!("{name} in"))
        };
        let mut vars = vec![p("t[1]", 0, 1.0), p("t[2]", 1, 2.0)];
        for (i, name) in ["k[1,1]", "k[1,2]", "k[2,1]", "k[2,2]"].iter().enumerate() {
            let mut v = p(name, 2 + i as u32, i as f64);
            v.causality = Causality::Parameter;
            v.variability = Variability::Fixed;
            vars.push(v);
        }
        let mut y = Variable::output("y", 6, Some("N"));
        y.dependencies = Some(vec![0, 1]);
        y.initial = Some(Initial::Calculated);
        vars.push(y);
        let mut s = Variable::real("label", 0, Causality::Parameter, Variability::Fixed, None);
        s.ty = VarType::String;
        s.start = Some(Start::String("a <b>".into()));
        vars.push(s);
        for i in 1..=2 {
            let mut b = Variable::real(
                format!("on[{i}]"),
                i - 1,
                Causality::Parameter,
                Variability::Fixed,
                None,
            );
            b.ty = VarType::Boolean;
            b.start = Some(Start::Boolean(i == 1));
            vars.push(b);
        }
        let mut e = Variable::integer("mode", 0, Causality::Parameter, Variability::Fixed);
        e.ty = VarType::Enumeration {
            type_name: "Mode".into(),
        };
        e.start = Some(Start::Integer(2));
        vars.push(e);
        info.variables = vars;
        info
    }

    #[test]
    fn every_type_and_dimension_is_written_in_fmi3_form() {
        let options = Options {
            cable_arrays: vec!["t".into()],
            cables: 2,
            has_event_mode: true,
        };
        let xml = model_description(&sample(), &options).unwrap();
        for expected in [
            r#"<fmiModelDescription fmiVersion="3.0" modelName="S" instantiationToken="{1}""#,
            r#"hasEventMode="true""#,
            r#"<EnumerationType name="Mode">"#,
            r#"<Float64 name="time" valueReference="0" description="simulation time" causality="independent""#,
            r#"<UInt64 name="cables" valueReference="1" description="number of cables"#,
            r#"<Float64 name="t" valueReference="2" description="t[{1 | 2}] in" causality="input" variability="continuous" unit="N" start="1.0 2.0">"#,
            r#"<Dimension valueReference="1"/>"#,
            r#"<Float64 name="k" valueReference="3""#,
            r#"start="0.0 1.0 2.0 3.0">"#,
            r#"<Dimension start="2"/>"#,
            r#"<String name="label" valueReference="5" causality="parameter" variability="fixed">"#,
            r#"<Start value="a &lt;b&gt;"/>"#,
            r#"<Boolean name="on" valueReference="6" causality="parameter" variability="fixed" start="true false">"#,
            r#"<Enumeration name="mode" valueReference="7" causality="parameter" variability="fixed" declaredType="Mode" start="2"/>"#,
            r#"<Output valueReference="4" dependencies="2"/>"#,
            r#"<InitialUnknown valueReference="4" dependencies="2"/>"#,
        ] {
            assert!(xml.contains(expected), "{expected} not in\n{xml}");
        }
        // the matrix has two static dimensions
        assert_eq!(xml.matches(r#"<Dimension start="2"/>"#).count(), 3);
    }
}
