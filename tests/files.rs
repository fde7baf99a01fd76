//! Robot and scenario files: every bad file gives an error naming the key; several problems
//! are all reported; the shipped files equal the built-in paper robot and scenario.

use std::path::{Path, PathBuf};

use cdpr::robot::{DescriptionError, Robot};
use cdpr::scenario::Scenario;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A valid 8-cable description (the paper robot), as a template for the bad files.
fn robot_toml(
    mass: &str,
    com: &str,
    inertia: &str,
    tmin: &str,
    tmax: &str,
    cables: &[(&str, &str)],
) -> String {
    let mut s = format!(
        "name = \"t\"\ngravity = 9.81\n\n[platform]\nmass = {mass}\ncom = {com}\ninertia = {inertia}\n\n[tension]\nmin = {tmin}\nmax = {tmax}\n"
    );
    for (a, b) in cables {
        s.push_str(&format!(
            "\n[[cable]]\nworld_anchor = {a}\nplatform_anchor = {b}\n"
        ));
    }
    s
}

const CABLES: [(&str, &str); 8] = [
    ("[5.0, 5.0, 10.0]", "[-0.5, 0.4, 0.0]"),
    ("[5.0, 5.0, 1.0]", "[0.0, 0.5, -0.4]"),
    ("[5.0, -5.0, 10.0]", "[-0.5, -0.4, 0.0]"),
    ("[5.0, -5.0, 1.0]", "[0.0, -0.5, -0.4]"),
    ("[-5.0, 5.0, 10.0]", "[0.0, 0.5, 0.4]"),
    ("[-5.0, 5.0, 1.0]", "[0.5, 0.4, 0.0]"),
    ("[-5.0, -5.0, 10.0]", "[0.0, -0.5, 0.4]"),
    ("[-5.0, -5.0, 1.0]", "[0.5, -0.4, 0.0]"),
];

const COM: &str = "[0.0, 0.0, 0.0]";
const INERTIA: &str = "[40.0, 40.0, 40.0, 0.0, 0.0, 0.0]";

fn good() -> String {
    robot_toml("40.0", COM, INERTIA, "10.0", "10000.0", &CABLES)
}

fn expect_err(text: &str, what: &str) -> DescriptionError {
    match Robot::from_toml_str(text, "bad.toml") {
        Ok(r) => panic!("{what}: expected an error, got {r:?}"),
        Err(e) => {
            assert_eq!(e.source, "bad.toml", "{what}: the error names the file");
            assert!(!e.problems.is_empty());
            e
        }
    }
}

/// The error has a problem with exactly `key`, whose message contains `needle`.
fn assert_key(e: &DescriptionError, key: &str, needle: &str) {
    let shown = e.to_string();
    assert!(
        e.problems
            .iter()
            .any(|p| p.key == key && p.message.contains(needle)),
        "expected a problem at `{key}` mentioning {needle:?}; got:\n{shown}"
    );
    assert!(
        shown.contains(key),
        "Display must name the key `{key}`: {shown}"
    );
    assert!(
        shown.contains("bad.toml"),
        "Display must name the file: {shown}"
    );
}

#[test]
fn the_template_is_valid_and_is_the_paper_robot() {
    let r = Robot::from_toml_str(&good(), "good.toml").expect("valid");
    let mut want = Robot::paper(40.0, 40.0);
    want.name = "t".into();
    assert_eq!(r, want);
}

#[rustfmt::skip]
/// One bad value each: what it is, the line of the template it replaces, the line put
/// there, the key of the one problem reported, a part of its message.
const BAD_VALUES: &[(&str, &str, &str, &str, &str)] = &[
    ("mass as a string", "mass = 40.0", "mass = \"fifty\"", "platform.mass", "invalid type: string \"fifty\""),
    ("a string in cable 3's world anchor", "world_anchor = [5.0, -5.0, 10.0]", "world_anchor = [5.0, \"x\", 10.0]", "cable[3].world_anchor[2]", "expected f64"),
    ("com with 2 numbers", "com = [0.0, 0.0, 0.0]", "com = [0.0, 0.0]", "platform.com", "3 numbers"),
    ("cable 3 world anchor with 4 numbers", "world_anchor = [5.0, -5.0, 10.0]", "world_anchor = [5.0, -5.0, 10.0, 1.0]", "cable[3].world_anchor", "got 4"),
    ("inertia with 3 numbers", "inertia = [40.0, 40.0, 40.0, 0.0, 0.0, 0.0]", "inertia = [40.0, 40.0, 40.0]", "platform.inertia", "6 numbers"),
    ("zero mass", "mass = 40.0", "mass = 0.0", "platform.mass", "> 0"),
    ("negative mass", "mass = 40.0", "mass = -40.0", "platform.mass", "> 0"),
    // symmetric, eigenvalues 40 ± 50 and 40: one negative
    ("negative eigenvalue", "inertia = [40.0, 40.0, 40.0, 0.0, 0.0, 0.0]", "inertia = [40.0, 40.0, 40.0, 50.0, 0.0, 0.0]", "platform.inertia", "positive definite"),
    ("negative Ixx", "inertia = [40.0, 40.0, 40.0, 0.0, 0.0, 0.0]", "inertia = [-1.0, 40.0, 40.0, 0.0, 0.0, 0.0]", "platform.inertia", "positive definite"),
    ("tension_min < 0", "min = 10.0", "min = -1.0", "tension.min", ">= 0"),
    ("tension_min = tension_max", "min = 10.0\nmax = 10000.0", "min = 100.0\nmax = 100.0", "tension.max", "tension.min"),
    ("tension_min > tension_max", "min = 10.0\nmax = 10000.0", "min = 500.0\nmax = 100.0", "tension.max", "tension.min"),
    ("NaN mass", "mass = 40.0", "mass = nan", "platform.mass", "NaN"),
    ("NaN com", "com = [0.0, 0.0, 0.0]", "com = [0.0, nan, 0.0]", "platform.com", "finite"),
    ("NaN anchor", "platform_anchor = [0.0, -0.5, -0.4]", "platform_anchor = [0.0, nan, -0.4]", "cable[4].platform_anchor", "finite"),
    ("infinite t_max", "max = 10000.0", "max = inf", "tension.max", "finite"),
];

/// Each bad value of [`BAD_VALUES`] in the template gives one problem, at its dotted key.
#[test]
fn each_bad_value_is_one_problem_at_its_key() {
    let good = good();
    for &(what, line, bad, key, needle) in BAD_VALUES {
        assert_eq!(
            good.matches(line).count(),
            1,
            "{what}: {line:?} once in the template"
        );
        let e = expect_err(&good.replacen(line, bad, 1), what);
        assert_key(&e, key, needle);
        assert_eq!(e.problems.len(), 1, "{what}: {e}");
    }
}

#[test]
fn too_few_cables() {
    let e = expect_err(
        &robot_toml("40.0", COM, INERTIA, "10.0", "10000.0", &CABLES[..5]),
        "5 cables",
    );
    assert_key(&e, "cable", "at least 6");
    // Six is enough.
    Robot::from_toml_str(
        &robot_toml("40.0", COM, INERTIA, "10.0", "10000.0", &CABLES[..6]),
        "six.toml",
    )
    .expect("6 cables are allowed");
}

/// Two cables with both anchors in common are the same cable twice: refused. Cables that
/// share one exit point (the NIST RoboCrane's overhead points each serve two cables, so do
/// its platform points) are a real design: accepted, the workspace check judges the rest.
#[test]
fn coincident_anchors() {
    let mut cables = CABLES;
    cables[5] = cables[1]; // cable 6 runs where cable 2 runs
    let e = expect_err(
        &robot_toml("40.0", COM, INERTIA, "10.0", "10000.0", &cables),
        "a duplicated cable",
    );
    assert_key(&e, "cable[6]", "cable[2]");
    let mut cables = CABLES;
    cables[5].0 = cables[1].0; // cable 6's world anchor on cable 2's
    cables[7].1 = cables[0].1; // cable 8's platform anchor on cable 1's
    let r = Robot::from_toml_str(
        &robot_toml("40.0", COM, INERTIA, "10.0", "10000.0", &cables),
        "shared.toml",
    )
    .expect("shared exit points are accepted");
    assert_eq!(r.world_anchors[5], r.world_anchors[1]);
}

#[test]
fn unknown_keys() {
    let text = good().replace("mass = 40.0", "masss = 40.0\nmass = 40.0");
    let e = expect_err(&text, "unknown key masss");
    let shown = e.to_string();
    assert!(
        shown.contains("masss"),
        "the error must name `masss`: {shown}"
    );
    assert!(shown.contains("unknown field"), "{shown}");
    let text = good().replace("gravity = 9.81", "gravity = 9.81\ncolour = \"red\"");
    let shown = expect_err(&text, "unknown top-level key").to_string();
    assert!(shown.contains("colour"), "{shown}");
    let text = good().replacen(
        "platform_anchor = [-0.5, 0.4, 0.0]",
        "platform_anchor = [-0.5, 0.4, 0.0]\nstiffness = 1e6",
        1,
    );
    let shown = expect_err(&text, "unknown cable key").to_string();
    assert!(shown.contains("stiffness"), "{shown}");
}

/// An unknown key and a bad value in the same file: both are reported (the module promises
/// "every problem of a file is reported at once").
#[test]
fn unknown_key_is_reported_together_with_other_problems() {
    let text = robot_toml("-1.0", COM, INERTIA, "10.0", "10000.0", &CABLES)
        .replace("mass = -1.0", "masss = 40.0\nmass = -1.0");
    let e = expect_err(&text, "unknown key and bad mass");
    let shown = e.to_string();
    assert!(shown.contains("masss"), "{shown}");
    assert_key(&e, "platform.mass", "> 0");
    assert_eq!(e.problems.len(), 2, "{shown}");
}

#[test]
fn all_problems_are_reported_at_once() {
    let mut cables = CABLES;
    cables[2].0 = "[5.0, -5.0, 10.0, 1.0]";
    let text = robot_toml(
        "-1.0",
        "[0.0, 0.0]",
        "[40.0, 40.0, 40.0, 50.0, 0.0, 0.0]",
        "20.0",
        "10.0",
        &cables,
    );
    let e = expect_err(&text, "five problems");
    for key in [
        "platform.mass",
        "platform.com",
        "platform.inertia",
        "tension.max",
        "cable[3].world_anchor",
    ] {
        assert_key(&e, key, "");
    }
    assert_eq!(e.problems.len(), 5, "{e}");
    assert!(e.to_string().contains("5 problems"), "{e}");
}

#[test]
fn bad_files_in_tests_data() {
    // Fixtures on disk, loaded through Robot::load (the error names the file path).
    let dir = root().join("tests/data");
    for (file, key) in [
        ("bad-robot-five-cables.toml", "cable"),
        ("bad-robot-inertia.toml", "platform.inertia"),
    ] {
        let path = dir.join(file);
        let e = Robot::load(&path).expect_err(file);
        assert!(
            e.source.ends_with(file),
            "{file}: error source {} should be the path",
            e.source
        );
        assert!(e.problems.iter().any(|p| p.key == key), "{file}: {e}");
    }
    let e = Robot::load(&dir.join("no-such-robot.toml")).unwrap_err();
    assert!(e.to_string().contains("no-such-robot.toml"), "{e}");
}

// ---------------------------------------------------------------- scenarios

fn robots_dir() -> PathBuf {
    root().join("robots")
}

fn scenario_toml(extra_top: &str, plant: &str, reference: &str) -> String {
    format!(
        "{extra_top}\nduration = 1.0\nsample_period = 1e-3\n\n[robot]\nplant = \"{plant}\"\nnominal = \"paper-nominal.toml\"\n\n[reference]\n{reference}\n"
    )
}

const REF: &str = "x = { terms = [{ amplitude = 0.1, period = 10.0 }] }\nz = { offset = 5.5 }";

fn scenario_err(text: &str, what: &str) -> DescriptionError {
    match Scenario::from_toml_str(text, "bad.toml", &robots_dir()) {
        Ok(_) => panic!("{what}: expected an error"),
        Err(e) => {
            assert_eq!(e.source, "bad.toml");
            e
        }
    }
}

#[test]
fn the_scenario_template_is_valid() {
    let s = Scenario::from_toml_str(
        &scenario_toml("", "paper.toml", REF),
        "ok.toml",
        &robots_dir(),
    )
    .expect("valid");
    assert_eq!(
        s.plant,
        Robot::load(&robots_dir().join("paper.toml")).unwrap()
    );
    assert_eq!(s.reference.eval(0.0).pose[2], 5.5);
}

#[test]
fn bad_scenarios_name_the_key() {
    let shown = scenario_err(
        &scenario_toml("sample_periood = 1e-3", "paper.toml", REF),
        "unknown key",
    )
    .to_string();
    assert!(shown.contains("sample_periood"), "{shown}");

    for te in ["0.0", "-1e-3"] {
        let text = scenario_toml("", "paper.toml", REF)
            .replace("sample_period = 1e-3", &format!("sample_period = {te}"));
        let e = scenario_err(&text, "sample_period <= 0");
        assert_key(&e, "sample_period", "> 0");
    }

    // (what, extra top-level line, plant file, reference, key, a part of the message)
    #[rustfmt::skip]
    let cases = [
        ("unknown law", "laws = [\"astc_ff\", \"pid\"]", "paper.toml", REF, "laws[2]", "pid"),
        ("a law twice", "laws = [\"astc\", \"atsmc\", \"astc\"]", "paper.toml", REF, "laws[3]", "listed twice"),
        ("missing robot file", "", "missing-robot.toml", REF, "robot.plant", "missing-robot.toml"),
        ("reference period 0", "", "paper.toml", "roll = { terms = [{ amplitude = 0.1, period = 0.0 }] }", "reference.roll.terms[1].period", "> 0"),
    ];
    for (what, top, plant, reference, key, needle) in cases {
        let e = scenario_err(&scenario_toml(top, plant, reference), what);
        assert_key(&e, key, needle);
    }
}

#[test]
fn bad_scenario_problems_are_all_reported() {
    let text = scenario_toml(
        "laws = [\"nope\"]",
        "missing-robot.toml",
        "y = { terms = [{ amplitude = 0.1, period = -2.0 }] }",
    )
    .replace("sample_period = 1e-3", "sample_period = 0.0");
    let e = scenario_err(&text, "four problems");
    for key in [
        "sample_period",
        "laws[1]",
        "robot.plant",
        "reference.y.terms[1].period",
    ] {
        assert_key(&e, key, "");
    }
}

#[test]
fn a_bad_robot_inside_a_scenario_is_named() {
    let dir = root().join("tests/data");
    let text = scenario_toml("", "bad-robot-inertia.toml", REF).replace(
        "nominal = \"paper-nominal.toml\"",
        "nominal = \"../../robots/paper-nominal.toml\"",
    );
    let e = Scenario::from_toml_str(&text, "bad.toml", &dir).unwrap_err();
    assert_key(&e, "robot.plant", "platform.inertia");
}

// ---------------------------------------------------------------- shipped files

#[test]
fn shipped_robots_are_the_paper_robots() {
    let plant = Robot::load(&robots_dir().join("paper.toml")).unwrap();
    let nominal = Robot::load(&robots_dir().join("paper-nominal.toml")).unwrap();
    assert_eq!(plant, Robot::paper(40.0, 40.0), "robots/paper.toml");
    // The nominal file is labelled "paper-nominal"; every number equals Robot::paper(50, 50).
    assert_eq!(nominal.name, "paper-nominal");
    let mut want = Robot::paper(50.0, 50.0);
    want.name = nominal.name.clone();
    assert_eq!(nominal, want, "robots/paper-nominal.toml");
}

fn load_paper_scenario() -> Scenario {
    Scenario::load(&root().join("scenarios/paper.toml")).expect("scenarios/paper.toml")
}

/// scenarios/paper.toml pins the numbers of docs/model.md §4: every field equals Scenario::paper(), except
/// `source` and the two free-text labels (the description, the nominal robot's name).
#[test]
fn shipped_scenario_has_the_paper_numbers() {
    let mut file = load_paper_scenario();
    assert_eq!(
        file.source.as_deref(),
        Some(root().join("scenarios/paper.toml").as_path())
    );
    let builtin = Scenario::paper();
    file.source = None;
    file.description = builtin.description.clone();
    file.nominal.name = builtin.nominal.name.clone();
    // Compare field by field first, for a readable failure.
    assert_eq!(file.name, builtin.name);
    assert_eq!(file.duration, builtin.duration);
    assert_eq!(file.sample_period, builtin.sample_period);
    assert_eq!(file.plant_step, builtin.plant_step);
    assert_eq!(file.disturbance_sampling, builtin.disturbance_sampling);
    assert_eq!(file.laws, builtin.laws);
    assert_eq!(file.plant, builtin.plant);
    assert_eq!(file.nominal, builtin.nominal);
    assert_eq!(file.reference, builtin.reference);
    assert_eq!(file.disturbance, builtin.disturbance);
    assert_eq!(file.noise, builtin.noise);
    assert_eq!(file.initial_pose, builtin.initial_pose);
    assert_eq!(file.initial_pose_dot, builtin.initial_pose_dot);
    assert_eq!(file.payload, builtin.payload);
    assert_eq!(file.gains, builtin.gains);
    assert_eq!(file, builtin);
}

/// The brief's stricter reading: equal in every field except `source`, labels included.
#[test]
fn shipped_scenario_equals_builtin_except_source() {
    let mut file = load_paper_scenario();
    file.source = None;
    let builtin = Scenario::paper();
    assert_eq!(file.description, builtin.description, "description");
    assert_eq!(
        file.nominal.name, builtin.nominal.name,
        "nominal robot name"
    );
    assert_eq!(file, builtin);
}

#[test]
fn scenario_paths_resolve_against_the_scenario_dir() {
    // The same file text, read with another directory, fails on the robot paths.
    let text = std::fs::read_to_string(root().join("scenarios/paper.toml")).unwrap();
    let e = Scenario::from_toml_str(&text, "paper.toml", Path::new("/nonexistent")).unwrap_err();
    assert_key_src(&e, "robot.plant");
    assert_key_src(&e, "robot.nominal");
}

fn assert_key_src(e: &DescriptionError, key: &str) {
    assert!(e.problems.iter().any(|p| p.key == key), "{key}: {e}");
}
