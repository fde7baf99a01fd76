//! documentation/index.html of an FMI 3.0 FMU, from its FMI 3.0 modelDescription.xml
//! ([`html`]): the FMI 3.0 variables with their FMI 3.0 value references, types and
//! dimensions (not the FMI 2.0 ones: the value references differ), and how the FMI 3.0
//! functions behave on bad calls. Deterministic, self-contained (no external CSS or
//! scripts).

use std::fmt::Write;

use fmi2_export::docs::escape;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// Why a description cannot be documented.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DocsError {
    /// Not well-formed XML, or an attribute that cannot be read.
    #[error("the FMI 3.0 description is not readable XML: {0}")]
    Xml(String),
    /// No `fmiModelDescription` of version 3.0.
    #[error("not an FMI 3.0 modelDescription.xml (no fmiModelDescription fmiVersion=\"3.0\")")]
    NotFmi3,
}

/// The element names of FMI 3.0 variables.
const VARIABLE_TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

/// The columns of the variable table, as (heading, attribute).
const COLUMNS: [(&str, &str); 8] = [
    ("vr", "valueReference"),
    ("causality", "causality"),
    ("variability", "variability"),
    ("initial", "initial"),
    ("unit", "unit"),
    ("start", "start"),
    ("min", "min"),
    ("max", "max"),
];

/// One FMI 3.0 variable as the page lists it.
#[derive(Debug, Default)]
struct Var {
    ty: String,
    attrs: Vec<(String, String)>,
    /// `6` for `<Dimension start="6"/>`, the variable's name for `valueReference`.
    dims: Vec<String>,
}

impl Var {
    fn attr(&self, name: &str) -> &str {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map_or("", |(_, v)| v.as_str())
    }
}

/// What the page shows of a description.
#[derive(Debug, Default)]
struct Description {
    root: Vec<(String, String)>,
    /// (interface element, its attributes).
    interfaces: Vec<(String, Vec<(String, String)>)>,
    experiment: Vec<(String, String)>,
    variables: Vec<Var>,
}

fn attributes(e: &BytesStart) -> Result<Vec<(String, String)>, DocsError> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|err| DocsError::Xml(err.to_string()))?;
            let value = a
                .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                .map_err(|err| DocsError::Xml(err.to_string()))?;
            Ok((a.key.as_ref().to_owned(), value.into_owned()))
        })
        .collect()
}

fn lookup<'a>(attrs: &'a [(String, String)], name: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.as_str())
}

/// Read what the page shows from the description `xml`.
fn read(xml: &str) -> Result<Description, DocsError> {
    let mut reader = Reader::from_str(xml);
    let mut d = Description::default();
    let mut in_variables = false;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| DocsError::Xml(e.to_string()))?;
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(e) if e.name().as_ref() == "ModelVariables" => {
                in_variables = false;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().as_ref().to_owned();
        match name.as_str() {
            "fmiModelDescription" => d.root = attributes(e)?,
            "CoSimulation" | "ModelExchange" | "ScheduledExecution" => {
                d.interfaces.push((name, attributes(e)?));
            }
            "DefaultExperiment" => d.experiment = attributes(e)?,
            "ModelVariables" => in_variables = !empty,
            "Dimension" if in_variables => {
                let attrs = attributes(e)?;
                let dim = match (lookup(&attrs, "start"), lookup(&attrs, "valueReference")) {
                    (Some(n), _) => n.to_owned(),
                    (None, Some(vr)) => d
                        .variables
                        .iter()
                        .find(|v| v.attr("valueReference") == vr)
                        .map_or_else(|| format!("vr {vr}"), |v| v.attr("name").to_owned()),
                    (None, None) => "?".to_owned(),
                };
                if let Some(v) = d.variables.last_mut() {
                    v.dims.push(dim);
                }
            }
            t if in_variables && VARIABLE_TYPES.contains(&t) => d.variables.push(Var {
                ty: name.clone(),
                attrs: attributes(e)?,
                dims: Vec::new(),
            }),
            _ => {}
        }
    }
    if lookup(&d.root, "fmiVersion") != Some("3.0") {
        return Err(DocsError::NotFmi3);
    }
    Ok(d)
}

/// The page's head and general table.
fn head(h: &mut String, d: &Description) {
    let root = |k| escape(lookup(&d.root, k).unwrap_or(""));
    let name = root("modelName");
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name} (FMI 3.0)</title>\n<style>\nbody {{ font-family: sans-serif; margin: 2em; }}\nth, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}\ntable {{ border-collapse: collapse; }}\n</style>\n</head>\n<body>\n<h1>{name} (FMI 3.0)</h1>\n<p>{}</p>\n<table>\n<tr><th>instantiationToken</th><td><code>{}</code></td></tr>\n<tr><th>version</th><td>{}</td></tr>",
        root("description"),
        root("instantiationToken"),
        root("version"),
    );
    for (interface, attrs) in &d.interfaces {
        let event_mode = match lookup(attrs, "hasEventMode") {
            Some("true") => " with event mode (the model's samples are time events)",
            _ => "",
        };
        let _ = writeln!(
            h,
            "<tr><th>FMI</th><td>3.0, {interface}{event_mode}, modelIdentifier <code>{}</code></td></tr>",
            escape(lookup(attrs, "modelIdentifier").unwrap_or(""))
        );
    }
    if !d.experiment.is_empty() {
        let x = |k| lookup(&d.experiment, k).unwrap_or("");
        let _ = writeln!(
            h,
            "<tr><th>default experiment</th><td>start {}, stop {}, step {} (s)</td></tr>",
            escape(x("startTime")),
            escape(x("stopTime")),
            escape(x("stepSize"))
        );
    }
    h.push_str("</table>\n");
}

/// The documentation page of the FMI 3.0 description `xml` (one this crate wrote).
pub fn html(xml: &str) -> Result<String, DocsError> {
    let d = read(xml)?;
    let mut h = String::new();
    head(&mut h, &d);
    h.push_str("<h2>Variables</h2>\n<p>The value references are the FMI 3.0 ones of this description; they differ from those of the same model as an FMI 2.0 FMU. A variable with dimensions is an array: its value reference stands for all its elements (row-major), and <code>nValues</code> of a get or set counts the elements. A dimension named by a variable (<code>cables</code>) is sized by that structural parameter.</p>\n<table>\n<tr><th>name</th><th>type</th><th>dimensions</th>");
    for (heading, _) in COLUMNS {
        let _ = write!(h, "<th>{heading}</th>");
    }
    h.push_str("<th>description</th></tr>\n");
    for v in &d.variables {
        let _ = write!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td>",
            escape(v.attr("name")),
            v.ty,
            escape(&v.dims.join(" × "))
        );
        for (_, attr) in COLUMNS {
            let _ = write!(h, "<td>{}</td>", escape(v.attr(attr)));
        }
        let _ = writeln!(h, "<td>{}</td></tr>", escape(v.attr("description")));
    }
    h.push_str("</table>\n");
    h.push_str(ERRORS);
    Ok(h)
}

/// The section on the FMI 3.0 functions' behaviour on bad calls, to the end of the page.
const ERRORS: &str = "<h2>Error behaviour</h2>
<p>The FMI 3.0 functions (fmi3-export) run over the instance of the FMI 2.0 layer
(fmi2-export) of the same binary: the call-sequence rules, the checks of the value
references, of which variables may be set and of non-finite values (all values are checked
before any is applied), the model's errors and the FMU state are those of the FMI 2.0 layer.
A rejected call returns <code>fmi3Error</code>, logs the reason under the FMI 3.0 function's
name and has no effect; the messages name variables by their FMI 2.0 names and value
references. <code>nValues</code> must equal the number of elements the value references stand
for. What no model here has (Float32, the 8- to 32-bit and 64-bit integers but
<code>cables</code>, Binary and Clock variables, clocks, intervals, configuration mode,
directional and adjoint derivatives, output derivatives, variable dependencies, Scheduled
Execution) returns <code>fmi3Error</code> with a log. A panic inside the FMU never crosses the
C boundary: it is logged and <code>fmi3Fatal</code> is returned.</p>
</body>
</html>
";

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M&lt;1&gt;" instantiationToken="{t}" description="d &amp; e" version="1">
  <CoSimulation modelIdentifier="M" hasEventMode="true"/>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="cables" valueReference="1" causality="structuralParameter" variability="fixed" start="8"/>
    <Float64 name="tension" valueReference="2" description="a &lt; b" causality="input" variability="continuous" unit="N" start="0.0 0.0">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="anchor" valueReference="3" causality="parameter" variability="fixed" start="1 2 3 4 5 6">
      <Dimension valueReference="1"/>
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <InitialUnknown valueReference="2"/>
  </ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn lists_the_fmi3_variables_with_their_value_references_and_dimensions() {
        let h = html(XML).unwrap_or_default();
        assert!(h.contains("<title>M&lt;1&gt; (FMI 3.0)</title>"), "{h}");
        assert!(h.contains("3.0, CoSimulation with event mode"), "{h}");
        assert!(h.contains("<tr><td><code>tension</code></td><td>Float64</td><td>cables</td><td>2</td><td>input</td><td>continuous</td><td></td><td>N</td><td>0.0 0.0</td><td></td><td></td><td>a &lt; b</td></tr>"), "{h}");
        assert!(
            h.contains("<code>anchor</code></td><td>Float64</td><td>cables × 3</td><td>3</td>"),
            "{h}"
        );
        assert!(h.contains("<code>cables</code></td><td>UInt64</td><td></td><td>1</td><td>structuralParameter</td>"), "{h}");
        // nothing of the ModelStructure is taken for a variable
        assert_eq!(h.matches("<tr><td><code>").count(), 4, "{h}");
        assert!(h.contains("fmi3Fatal"));
        assert_eq!(html(XML), Ok(h));
    }

    #[test]
    fn refuses_what_is_not_an_fmi3_description() {
        let fmi2 = XML.replace("fmiVersion=\"3.0\"", "fmiVersion=\"2.0\"");
        assert_eq!(html(&fmi2), Err(DocsError::NotFmi3));
        assert!(matches!(html("<a><b></a>"), Err(DocsError::Xml(_))));
    }
}
