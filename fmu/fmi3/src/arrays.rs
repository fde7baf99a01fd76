//! The FMI 3.0 variables of a declaration: the FMI 2.0 scalars grouped into arrays, with
//! their new value references ([`layout`]; the rules are in the crate documentation).

use std::collections::{HashMap, HashSet};

use fmi2_export::{Causality, ModelInfo, TypeClass, VarType, Variable};

use crate::{Error, Options};

/// One dimension of an FMI 3.0 array variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// A static size (`<Dimension start="6"/>`).
    Fixed(usize),
    /// The structural parameter `cables` (`<Dimension valueReference="1"/>`).
    Cables,
}

/// What an FMI 3.0 variable is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The independent variable, added because the declaration has none (FMI 3.0 requires
    /// one).
    AddedTime,
    /// The structural parameter `cables` (the number of cables).
    Cables,
    /// Declared FMI 2.0 variables (one for a scalar, the elements of an array).
    Declared,
}

/// One variable of the FMI 3.0 description.
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Var {
    /// Its FMI 3.0 name (`tension`, `der(pose_dot)`, or the FMI 2.0 name of a scalar).
    pub name: String,
    /// Its FMI 3.0 value reference.
    pub vr: u32,
    /// What it is made of.
    pub kind: Kind,
    /// The 0-based indices of its FMI 2.0 variables in [`ModelInfo::variables`], in array
    /// (row-major) order; empty unless [`Kind::Declared`].
    pub members: Vec<usize>,
    /// Its dimensions (empty: a scalar).
    pub dims: Vec<Dim>,
}

/// The FMI 3.0 variables of a declaration and where each FMI 2.0 variable went.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The FMI 3.0 variables, in `ModelVariables` order (the value reference of each is
    /// its position).
    pub variables: Vec<Fmi3Var>,
    /// For each FMI 2.0 variable (by index): the index of the FMI 3.0 variable it is in.
    pub owner: Vec<usize>,
}

/// A family of FMI 2.0 variables with one FMI 3.0 name; `dims` is `None` while its
/// elements stay scalars.
struct Family {
    key: String,
    members: Vec<usize>,
    dims: Option<Vec<usize>>,
}

/// `tension[3]` → (`tension`, [3]); `der(pose_dot[2])` → (`der(pose_dot)`, [2]);
/// `world_anchor[2,1]` → (`world_anchor`, [2, 1]); `None` for a name without indices.
fn split(name: &str) -> Option<(String, Vec<usize>)> {
    let der = name.strip_prefix("der(").and_then(|s| s.strip_suffix(')'));
    let inner = der.unwrap_or(name);
    let open = inner.rfind('[')?;
    let list = inner[open + 1..].strip_suffix(']')?;
    let indices = list
        .split(',')
        .map(|s| s.trim().parse::<usize>().ok().filter(|i| *i >= 1))
        .collect::<Option<Vec<_>>>()?;
    let base = &inner[..open];
    if base.is_empty() || base.contains(['[', ']']) {
        return None;
    }
    let key = match der {
        Some(_) => format!("der({base})"),
        None => base.to_owned(),
    };
    Some((key, indices))
}

/// An element of a family: its index in [`ModelInfo::variables`] and its 1-based indices.
type Element = (usize, Vec<usize>);

/// The type without the derivative relation (which differs per element).
fn plain_type(v: &Variable) -> VarType {
    match &v.ty {
        VarType::Real { unit, .. } => VarType::Real {
            unit: unit.clone(),
            derivative_of: None,
        },
        t => t.clone(),
    }
}

/// Do `a` and `b` agree in everything an FMI 3.0 array has once?
fn alike(a: &Variable, b: &Variable) -> bool {
    a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && plain_type(a) == plain_type(b)
        && a.min == b.min
        && a.max == b.max
        && a.start.is_some() == b.start.is_some()
        && a.derivative_of().is_some() == b.derivative_of().is_some()
}

/// The dimensions and the row-major members of a family, when its elements form a full
/// array or matrix of alike variables.
fn shape(info: &ModelInfo, elements: &[Element]) -> Option<(Vec<usize>, Vec<usize>)> {
    let rank = elements.first()?.1.len();
    if rank > 2 || elements.iter().any(|(_, ix)| ix.len() != rank) {
        return None;
    }
    let dims: Vec<usize> = (0..rank)
        .map(|d| elements.iter().map(|(_, ix)| ix[d]).max().unwrap_or(0))
        .collect();
    let n: usize = dims.iter().product();
    if n != elements.len() {
        return None;
    }
    let mut members = vec![None; n];
    for (i, ix) in elements {
        let pos = ix.iter().zip(&dims).fold(0, |p, (k, d)| p * d + (k - 1));
        if members[pos].replace(*i).is_some() {
            return None;
        }
    }
    let members: Vec<usize> = members.into_iter().collect::<Option<_>>()?;
    let first = &info.variables[members[0]];
    members
        .iter()
        .all(|i| alike(first, &info.variables[*i]))
        .then_some((dims, members))
}

/// The families of `info`: every variable with indices, grouped by FMI 3.0 name, in the
/// order of their first element; each grouped where [`shape`] allows.
fn families(info: &ModelInfo) -> Vec<Family> {
    let mut order: Vec<(String, Vec<Element>)> = Vec::new();
    let mut at: HashMap<String, usize> = HashMap::new();
    for (i, v) in info.variables.iter().enumerate() {
        if let Some((key, indices)) = split(&v.name) {
            let k = *at.entry(key.clone()).or_insert_with(|| {
                order.push((key, Vec::new()));
                order.len() - 1
            });
            order[k].1.push((i, indices));
        }
    }
    order
        .into_iter()
        .map(|(key, elements)| match shape(info, &elements) {
            Some((dims, members)) => Family {
                key,
                members,
                dims: Some(dims),
            },
            None => Family {
                key,
                members: elements.into_iter().map(|(i, _)| i).collect(),
                dims: None,
            },
        })
        .collect()
}

/// Ungroup each array of derivatives whose states are not the elements of one array, in
/// the same order, until none is left (a state array ungrouped can ungroup its derivatives).
fn ungroup_derivatives(info: &ModelInfo, families: &mut [Family]) {
    loop {
        let mut at: HashMap<usize, (usize, usize)> = HashMap::new();
        for (f, fam) in families.iter().enumerate() {
            if fam.dims.is_some() {
                for (e, i) in fam.members.iter().enumerate() {
                    at.insert(*i, (f, e));
                }
            }
        }
        let real = |vr| {
            info.variables
                .iter()
                .position(|v| v.class() == TypeClass::Real && v.vr == vr)
        };
        let broken = families.iter().position(|fam| {
            let (Some(_), Some(first)) = (&fam.dims, fam.members.first()) else {
                return false;
            };
            if info.variables[*first].derivative_of().is_none() {
                return false;
            }
            let states: Vec<Option<(usize, usize)>> = fam
                .members
                .iter()
                .map(|i| {
                    let of = info.variables[*i].derivative_of()?;
                    at.get(&real(of)?).copied()
                })
                .collect();
            let Some(Some((g, _))) = states.first() else {
                return true;
            };
            families[*g].members.len() != fam.members.len()
                || states.iter().enumerate().any(|(e, s)| *s != Some((*g, e)))
        });
        match broken {
            Some(f) => families[f].dims = None,
            None => return,
        }
    }
}

/// The FMI 3.0 variables of `info` with `options` (see the crate documentation).
pub fn layout(info: &ModelInfo, options: &Options) -> Result<Layout, Error> {
    let mut families = families(info);
    ungroup_derivatives(info, &mut families);
    // (first FMI 2.0 index, variable) of every declared FMI 3.0 variable
    let mut declared: Vec<(usize, Fmi3Var)> = Vec::new();
    let mut grouped = vec![false; info.variables.len()];
    for fam in &families {
        let Some(dims) = &fam.dims else { continue };
        let mut dims: Vec<Dim> = dims.iter().map(|d| Dim::Fixed(*d)).collect();
        if options.cable_arrays.contains(&fam.key) {
            match dims[0] {
                Dim::Fixed(size) if size != options.cables => {
                    return Err(Error::WrongSize {
                        name: fam.key.clone(),
                        size,
                        cables: options.cables,
                    })
                }
                _ => dims[0] = Dim::Cables,
            }
        }
        fam.members.iter().for_each(|i| grouped[*i] = true);
        let first = fam.members.iter().min().copied().unwrap_or(0);
        declared.push((first, var(&fam.key, fam.members.clone(), dims)));
    }
    for name in &options.cable_arrays {
        if !families.iter().any(|f| &f.key == name && f.dims.is_some()) {
            return Err(Error::NotAnArray(name.clone()));
        }
    }
    for (i, v) in info.variables.iter().enumerate() {
        if !grouped[i] && v.causality != Causality::Independent {
            declared.push((i, var(&v.name, vec![i], vec![])));
        }
    }
    declared.sort_by_key(|(first, _)| *first);

    let time = info
        .variables
        .iter()
        .position(|v| v.causality == Causality::Independent);
    let mut variables = vec![match time {
        Some(i) => var(&info.variables[i].name, vec![i], vec![]),
        None => Fmi3Var {
            kind: Kind::AddedTime,
            ..var("time", vec![], vec![])
        },
    }];
    if !options.cable_arrays.is_empty() {
        variables.push(Fmi3Var {
            kind: Kind::Cables,
            ..var("cables", vec![], vec![])
        });
    }
    variables.extend(declared.into_iter().map(|(_, v)| v));
    let mut names = HashSet::new();
    let mut owner = vec![0; info.variables.len()];
    for (k, v) in variables.iter_mut().enumerate() {
        v.vr = k as u32;
        if !names.insert(v.name.clone()) {
            return Err(Error::Duplicate(v.name.clone()));
        }
        v.members.iter().for_each(|i| owner[*i] = k);
    }
    Ok(Layout { variables, owner })
}

fn var(name: &str, members: Vec<usize>, dims: Vec<Dim>) -> Fmi3Var {
    Fmi3Var {
        name: name.to_owned(),
        vr: 0,
        kind: Kind::Declared,
        members,
        dims,
    }
}

/// One description for the elements of an array: theirs when they agree, else the common
/// beginning and end around the parts that differ, `{x | y | z}`.
pub fn merge_descriptions(texts: &[&str]) -> String {
    let Some(first) = texts.first() else {
        return String::new();
    };
    if texts.iter().all(|t| t == first) {
        return (*first).to_owned();
    }
    // the common prefix, cut back to the end of a word
    let mut prefix = first.len();
    for t in texts {
        let common = first
            .char_indices()
            .zip(t.chars())
            .take_while(|((_, a), b)| a == b)
            .last()
            .map_or(0, |((i, a), _)| i + a.len_utf8());
        prefix = prefix.min(common);
    }
    while prefix > 0
        && first[..prefix]
            .chars()
            .last()
            .is_some_and(char::is_alphanumeric)
    {
        prefix = first[..prefix].char_indices().last().map_or(0, |(i, _)| i);
    }
    let rests: Vec<&str> = texts.iter().map(|t| &t[prefix..]).collect();
    let shortest = rests.iter().map(|r| r.len()).min().unwrap_or(0);
    let mut suffix = 0;
    let last = rests[0];
    for (i, c) in last.char_indices().rev() {
        let len = last.len() - i;
        if len > shortest || !rests.iter().all(|r| r.ends_with(&last[i..])) {
            break;
        }
        if !c.is_alphanumeric() {
            suffix = len;
        }
    }
    let middles: Vec<&str> = rests.iter().map(|r| &r[..r.len() - suffix]).collect();
    format!(
        "{}{{{}}}{}",
        &first[..prefix],
        middles.join(" | "),
        &last[last.len() - suffix..]
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::{Start, Variability};

    fn param(name: &str, vr: u32, unit: &str) -> Variable {
        let mut v = Variable::real(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Some(unit),
        );
        v.start = Some(Start::Real(f64::from(vr)));
        v
    }

    /// The name and value reference of each FMI 3.0 variable of `l`, in order.
    fn names_and_vrs(l: &Layout) -> Vec<(&str, u32)> {
        l.variables
            .iter()
            .map(|v| (v.name.as_str(), v.vr))
            .collect()
    }

    fn info(variables: Vec<Variable>) -> ModelInfo {
        ModelInfo {
            variables,
            ..ModelInfo::named("T", "test")
        }
    }

    fn cables(n: usize, names: &[&str]) -> Options {
        Options {
            cable_arrays: names.iter().map(|s| (*s).to_owned()).collect(),
            cables: n,
            has_event_mode: false,
        }
    }

    #[test]
    fn names_are_split_into_family_and_indices() {
        assert_eq!(split("tension[3]"), Some(("tension".into(), vec![3])));
        assert_eq!(split("a[2,1]"), Some(("a".into(), vec![2, 1])));
        assert_eq!(split("der(v[2])"), Some(("der(v)".into(), vec![2])));
        assert_eq!(split("mass"), None);
        assert_eq!(split("x[0]"), None);
        assert_eq!(split("[1]"), None);
    }

    #[test]
    fn interleaved_families_become_arrays_and_matrices_keep_row_major_order() {
        // offset[1], gain[1], offset[2], gain[2], then a 2x3 matrix declared column by column
        let mut vars = vec![
            param("offset[1]", 0, "m"),
            param("gain[1]", 1, "m"),
            param("offset[2]", 2, "m"),
            param("gain[2]", 3, "m"),
        ];
        let mut vr = 4;
        for k in 1..=3 {
            for i in 1..=2 {
                vars.push(param(&format!("a[{i},{k}]"), vr, "m"));
                vr += 1;
            }
        }
        let l = layout(&info(vars), &cables(2, &["a"])).unwrap();
        assert_eq!(
            names_and_vrs(&l),
            [
                ("time", 0),
                ("cables", 1),
                ("offset", 2),
                ("gain", 3),
                ("a", 4)
            ]
        );
        assert_eq!(l.variables[2].members, [0, 2]);
        assert_eq!(l.variables[4].dims, [Dim::Cables, Dim::Fixed(3)]);
        // a[1,1], a[1,2], a[1,3], a[2,1], ...
        assert_eq!(l.variables[4].members, [4, 6, 8, 5, 7, 9]);
        assert_eq!(l.owner, [2, 3, 2, 3, 4, 4, 4, 4, 4, 4]);
    }

    #[test]
    fn a_family_with_mixed_units_or_a_gap_stays_scalar() {
        let vars = vec![
            param("pose[1]", 0, "m"),
            param("pose[2]", 1, "rad"),
            param("gap[1]", 2, "m"),
            param("gap[3]", 3, "m"),
        ];
        let l = layout(&info(vars), &Options::default()).unwrap();
        let names: Vec<_> = l.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["time", "pose[1]", "pose[2]", "gap[1]", "gap[3]"]);
        assert!(l.variables.iter().all(|v| v.dims.is_empty()));
    }

    #[test]
    fn a_cable_array_of_the_wrong_size_or_not_an_array_is_refused() {
        let vars = vec![param("t[1]", 0, "N"), param("t[2]", 1, "N")];
        assert_eq!(
            layout(&info(vars.clone()), &cables(3, &["t"])),
            Err(Error::WrongSize {
                name: "t".into(),
                size: 2,
                cables: 3
            })
        );
        assert_eq!(
            layout(&info(vars), &cables(2, &["u"])),
            Err(Error::NotAnArray("u".into()))
        );
    }

    #[test]
    fn derivatives_of_a_scalar_family_stay_scalar() {
        let mut x1 = param("x[1]", 0, "m");
        let mut x2 = param("x[2]", 1, "rad");
        (x1.causality, x2.causality) = (Causality::Local, Causality::Local);
        let d = |name: &str, vr, of| Variable::derivative(name, vr, of, Some("m"));
        let vars = vec![x1, x2, d("der(x[1])", 2, 0), d("der(x[2])", 3, 1)];
        let l = layout(&info(vars.clone()), &Options::default()).unwrap();
        assert!(l.variables.iter().all(|v| v.dims.is_empty()), "{l:?}");
        // with alike states both become arrays
        let mut vars = vars;
        vars[1].ty = vars[0].ty.clone();
        let l = layout(&info(vars), &Options::default()).unwrap();
        let names: Vec<_> = l.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["time", "x", "der(x)"]);
    }

    #[test]
    fn descriptions_merge_around_what_differs() {
        assert_eq!(merge_descriptions(&["a b", "a b"]), "a b");
        assert_eq!(
            merge_descriptions(&["tension of cable 1 (N)", "tension of cable 10 (N)"]),
            "tension of cable {1 | 10} (N)"
        );
        assert_eq!(
            merge_descriptions(&["pose, x", "pose, roll φ"]),
            "pose, {x | roll φ}"
        );
    }
}
