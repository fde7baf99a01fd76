//! documentation/index.html from a [`ModelInfo`]: the variable table and the layer's
//! behaviour on bad calls. Deterministic, self-contained (no external CSS or scripts).

use std::fmt::Write;

use crate::instance::DO_STEP_TIME_TOLERANCE;
use crate::logging::STANDARD_CATEGORIES;
use crate::model::format_real;
use crate::model::{Initial, ModelInfo, Start, VarType};

/// Escape text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

fn type_name(ty: &VarType) -> String {
    match ty {
        VarType::Enumeration { type_name } => format!("Enumeration ({type_name})"),
        other => other.element_name().to_owned(),
    }
}

fn start_text(s: &Option<Start>) -> String {
    match s {
        None => String::new(),
        Some(Start::Real(v)) => format_real(*v),
        Some(Start::String(v)) => format!("\"{v}\""),
        Some(other) => other.to_xml_string(),
    }
}

/// The page up to the general table's last fixed row: `{{key}}` placeholders.
const HEAD: &str = include_str!("docs/head.html");
/// The section on the layer's error behaviour, to the end of the page.
const ERRORS: &str = include_str!("docs/errors.html");

/// `template` with each `{{key}}` of `values` replaced by its value (in one pass, so a
/// value is never scanned for placeholders); an unknown key is kept as it is.
fn fill(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(i) = rest.find("{{") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        let value = after.find("}}").and_then(|j| {
            let key = &after[..j];
            values
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, v)| (*v, j + 2))
        });
        match value {
            Some((v, len)) => {
                out.push_str(v);
                rest = &after[len..];
            }
            None => {
                out.push_str("{{");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The HTML documentation page of `info`.
pub fn html(info: &ModelInfo) -> String {
    let e = escape;
    let interfaces = match (info.co_simulation, info.model_exchange) {
        (true, true) => "Co-Simulation and Model Exchange",
        (true, false) => "Co-Simulation",
        (false, true) => "Model Exchange",
        (false, false) => "none",
    };
    let mut h = fill(
        HEAD,
        &[
            ("name", &e(&info.model_name)),
            ("desc", &e(&info.description)),
            ("id", &e(&info.model_identifier)),
            ("guid", &e(&info.guid)),
            ("version", &e(&info.version)),
            ("interfaces", interfaces),
        ],
    );
    general_rows(&mut h, info);
    variables(&mut h, info);
    enumerations(&mut h, info);
    units(&mut h, info);
    log_categories(&mut h, info);
    h.push_str(&fill(
        ERRORS,
        &[
            ("tol", &format!("{DO_STEP_TIME_TOLERANCE:e}")),
            ("guid", &e(&info.guid)),
        ],
    ));
    h
}

// Writing into a String cannot fail: the results of `write!` below are ignored.

/// The general table's optional rows (default experiment, Model Exchange sizes) and its end.
fn general_rows(h: &mut String, info: &ModelInfo) {
    if let Some((start, stop, step)) = info.default_experiment {
        let _ = writeln!(
            h,
            "<tr><th>default experiment</th><td>start {}, stop {}, step {} (s)</td></tr>",
            format_real(start),
            format_real(stop),
            format_real(step)
        );
    }
    if info.model_exchange {
        let _ = writeln!(
            h,
            "<tr><th>continuous states</th><td>{}</td></tr>\n<tr><th>event indicators</th><td>{}</td></tr>",
            info.states.len(),
            info.event_indicators
        );
    }
    h.push_str("</table>\n");
}

/// The table of variables.
fn variables(h: &mut String, info: &ModelInfo) {
    let e = escape;
    let _ = writeln!(h, "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>initial</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>");
    for v in &info.variables {
        let mut desc = e(&v.description);
        if let Some(of) = v.derivative_of() {
            let state = info.variables.iter().find(|s| {
                s.vr == of && s.derivative_of().is_none() && matches!(s.ty, VarType::Real { .. })
            });
            if let Some(s) = state {
                if !desc.is_empty() {
                    desc.push(' ');
                }
                let _ = write!(desc, "(derivative of <code>{}</code>)", e(&s.name));
            }
        }
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            e(&v.name),
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            v.effective_initial().map_or("", Initial::as_str),
            e(&type_name(&v.ty)),
            e(v.unit().unwrap_or("")),
            e(&start_text(&v.start)),
            e(&start_text(&v.min)),
            e(&start_text(&v.max)),
            desc
        );
    }
    h.push_str("</table>\n");
}

/// The enumeration types, one table each.
fn enumerations(h: &mut String, info: &ModelInfo) {
    let e = escape;
    if !info.enumerations.is_empty() {
        h.push_str("<h2>Enumerations</h2>\n");
        for en in &info.enumerations {
            let _ = writeln!(
                h,
                "<h3>{}</h3>\n<table>\n<tr><th>item</th><th>value</th><th>description</th></tr>",
                e(&en.name)
            );
            for (n, v, d) in &en.items {
                let _ = writeln!(
                    h,
                    "<tr><td><code>{}</code></td><td>{v}</td><td>{}</td></tr>",
                    e(n),
                    e(d)
                );
            }
            h.push_str("</table>\n");
        }
    }
}

/// The table of units.
fn units(h: &mut String, info: &ModelInfo) {
    if info.units.is_empty() {
        return;
    }
    h.push_str("<h2>Units</h2>\n<table>\n<tr><th>unit</th><th>kg</th><th>m</th><th>s</th><th>rad</th></tr>\n");
    for u in &info.units {
        let name = escape(&u.name);
        let _ = writeln!(
            h,
            "<tr><td><code>{name}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            u.kg, u.m, u.s, u.rad
        );
    }
    h.push_str("</table>\n");
}

/// The table of log categories, the standard ones first.
fn log_categories(h: &mut String, info: &ModelInfo) {
    let e = escape;
    h.push_str(
        "<h2>Log categories</h2>\n<table>\n<tr><th>category</th><th>description</th></tr>\n",
    );
    let own = info
        .log_categories
        .iter()
        .map(|(n, d)| (n.as_str(), d.as_str()));
    for (n, d) in STANDARD_CATEGORIES.iter().copied().chain(own) {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td></tr>",
            e(n),
            e(d)
        );
    }
    h.push_str("</table>\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Causality, Variability, Variable};

    #[test]
    fn fill_replaces_known_keys_once_and_keeps_the_rest() {
        let t = "a {{x}} b {{y}} {{unknown}} {{x";
        assert_eq!(
            fill(t, &[("x", "{{y}}"), ("y", "2")]),
            "a {{y}} b 2 {{unknown}} {{x"
        );
    }

    #[test]
    fn lists_every_variable_escaped_and_error_section() {
        let info = ModelInfo {
            model_name: "M<1>".into(),
            model_identifier: "M".into(),
            guid: "{g}".into(),
            version: "1".into(),
            variables: vec![
                Variable::parameter("a<b", 3, 0.5, None)
                    .describe("x < y")
                    .with_range(Some(Start::Real(0.0)), None),
                Variable::output("out", 4, None),
                Variable::string("label", 0, Causality::Parameter, Variability::Fixed)
                    .with_start(Start::String("hi".into())),
            ],
            ..ModelInfo::named("M", "d & e")
        };
        let h = html(&info);
        assert!(h.contains("<title>M&lt;1&gt;</title>"));
        assert!(h.contains("<code>a&lt;b</code></td><td>3</td><td>parameter</td><td>fixed</td><td>exact</td><td>Real</td><td></td><td>0.5</td><td>0.0</td><td></td><td>x &lt; y</td>"), "{h}");
        assert!(h.contains("<code>out</code></td><td>4</td><td>output</td>"));
        assert!(h.contains("&quot;hi&quot;"));
        assert!(h.contains("<h2>Error behaviour</h2>"));
        assert!(h.contains("not allowed in state"));
        assert!(h.contains("within a relative 1e-9"), "{h}");
        assert_eq!(h, html(&info));
    }
}
