//! End to end: pack the fmi2-export example (examples/oscillator.rs) into an FMU, validate it
//! and simulate it with fmi-rs's importer; SSP packing.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use cdpr_pack::{
    connect_by_name, pack_fmu, pack_fmu_from_library, read_model_description,
    ssp_default_experiment, strip_copy, write_ssp, zip_entries,
};
use fmi2_export::{Causality, ModelInfo, UnitDef, Variability, Variable};
use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::{fmi2Status, fmi2True};
use fmi_rs::model_description::fmi2::ModelDescription;

#[path = "../../fmi2/tests/common/cargo.rs"]
mod cargo;
#[path = "../../fmi2/tests/common/oscillator.rs"]
mod oscillator;

use cargo::example_library;
use oscillator::analytic_x;

const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

/// A file in this test binary's scratch folder, under the target directory (cargo's
/// CARGO_TARGET_TMPDIR), emptied once per run: the packed FMUs of a run (~130 MB with
/// debug libraries) do not pile up in the system's temp folder.
fn tmp(name: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cdpr-pack-test");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    })
    .join(name)
}

fn oscillator_fmu() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let out = tmp("Oscillator.fmu");
        let d = pack_fmu_from_library(&example_library(), &out).unwrap();
        assert_eq!(d.model_identifier, "Oscillator");
        out
    })
    .clone()
}

#[test]
fn packed_fmu_has_the_fmi_layout_and_validates() {
    let fmu = oscillator_fmu();
    assert_eq!(
        zip_entries(&fmu).unwrap(),
        [
            "binaries/",
            "binaries/linux64/",
            "documentation/",
            "modelDescription.xml",
            "binaries/linux64/Oscillator.so",
            "documentation/index.html",
        ]
    );
    let xml = read_model_description(&fmu).unwrap();
    let md = ModelDescription::from_string(&xml).unwrap();
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert_eq!(problems, Vec::<String>::new());
    assert_eq!(md.guid, GUID);
    assert_eq!(md.modelVariables.len(), 15);
    assert!(md.coSimulation.is_some() && md.modelExchange.is_some());
    assert_eq!(md.derivatives.len(), 2);
}

#[test]
fn packing_is_deterministic() {
    let a = tmp("a/Oscillator.fmu");
    let b = tmp("b/Oscillator.fmu");
    pack_fmu_from_library(&example_library(), &a).unwrap();
    pack_fmu_from_library(&example_library(), &b).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn fmi_rs_importer_simulates_the_packed_fmu_in_cs_and_me() {
    let fmu = oscillator_fmu();
    let builder = FMU2Builder::new(&fmu).unwrap();
    let cs = builder.instantiate_cs("cs").unwrap();
    assert_eq!(cs.setupExperiment(None, 0.0, Some(2.0)), fmi2Status::Ok);
    assert_eq!(cs.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(cs.exitInitializationMode(), fmi2Status::Ok);
    let mut x = [0.0];
    for k in 0..200 {
        assert_eq!(cs.doStep(k as f64 * 0.01, 0.01, fmi2True), fmi2Status::Ok);
    }
    assert_eq!(cs.getReal(&[1], &mut x), fmi2Status::Ok);
    assert!((x[0] - analytic_x(2.0)).abs() < 1e-9, "{}", x[0]);

    let me = builder.instantiate_me("me").unwrap();
    assert_eq!(me.setupExperiment(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(me.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(me.exitInitializationMode(), fmi2Status::Ok);
    assert_eq!(me.enterContinuousTimeMode(), fmi2Status::Ok);
    let mut dx = [0.0; 2];
    assert_eq!(me.getDerivatives(&mut dx), fmi2Status::Ok);
    assert_eq!(dx, [0.0, -4.0]);
}

fn source_info(output_name: &str) -> ModelInfo {
    ModelInfo {
        model_name: "Source".into(),
        model_identifier: "Source".into(),
        guid: "{source}".into(),
        description: "a force source (static test model)".into(),
        version: "1".into(),
        co_simulation: true,
        model_exchange: false,
        can_handle_variable_step: true,
        default_experiment: None,
        units: vec![UnitDef::new("N", 1, 1, -2, 0)],
        enumerations: vec![],
        log_categories: vec![],
        variables: vec![
            Variable::output(output_name, 0, Some("N")),
            Variable::integer("count", 0, Causality::Output, Variability::Discrete),
        ],
        states: vec![],
        event_indicators: 0,
    }
}

#[test]
fn pack_fmu_writes_the_xml_of_the_model_info_and_refuses_a_broken_one() {
    let info = source_info("F");
    let out = tmp("Source.fmu");
    pack_fmu(&info, &example_library(), &out).unwrap();
    assert_eq!(
        read_model_description(&out).unwrap(),
        fmi2_export::xml::model_description(&info)
    );
    assert!(zip_entries(&out)
        .unwrap()
        .contains(&"binaries/linux64/Source.so".to_string()));

    let mut broken = info.clone();
    broken.variables[1].vr = 0;
    broken.variables[1].ty = fmi2_export::VarType::Real {
        unit: None,
        derivative_of: None,
    };
    let e = pack_fmu(&broken, &example_library(), &tmp("Broken.fmu")).unwrap_err();
    assert!(
        e.to_string().contains("share the Real value reference 0"),
        "{e}"
    );
    assert!(!tmp("Broken.fmu").exists());
}

/// The SystemStructure.ssd of `ssp` (Loop.ssp: Source.F -> osc.F) and the packed
/// oscillator `osc` inside it.
fn check_loop_ssd(ssp: &Path, osc: &Path) {
    let file = std::fs::File::open(ssp).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut ssd = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("SystemStructure.ssd").unwrap(), &mut ssd)
        .unwrap();
    assert!(ssd.contains("<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"Loop\""), "{ssd}");
    assert!(ssd.contains("<ssd:Component name=\"osc\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/Oscillator.fmu\">"));
    assert!(
        ssd.contains("<ssd:Connector name=\"F\" kind=\"input\">\n            <ssc:Real/>"),
        "{ssd}"
    );
    assert!(ssd.contains("<ssd:Connector name=\"F\" kind=\"output\">"));
    assert!(ssd.contains("<ssd:Connection startElement=\"src\" startConnector=\"F\" endElement=\"osc\" endConnector=\"F\"/>"));
    // the step the FMUs declare (Oscillator: 0.01 s; Source: none) is the system's, also as
    // the OSP annotation libcosim reads
    assert!(ssd.contains("xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\""));
    assert!(
        ssd.contains("<ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"10.0\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          <osp:FixedStepAlgorithm baseStepSize=\"0.01\"/>"),
        "{ssd}"
    );
    assert!(ssd.find("</ssd:System>") < ssd.find("<ssd:DefaultExperiment"));
    // the packed FMU inside is the same file
    let mut inner = Vec::new();
    std::io::Read::read_to_end(
        &mut zip.by_name("resources/Oscillator.fmu").unwrap(),
        &mut inner,
    )
    .unwrap();
    assert_eq!(inner, std::fs::read(osc).unwrap());
}

#[test]
fn ssp_connects_components_and_checks_connections() {
    let osc = oscillator_fmu();
    let src = tmp("src/Source.fmu");
    pack_fmu(&source_info("F"), &example_library(), &src).unwrap();

    // equal names connect: Source.F -> osc.F
    let fmus: [(&str, &Path); 2] = [("osc", &osc), ("src", &src)];
    let conns = connect_by_name(&fmus).unwrap();
    assert_eq!(
        conns,
        vec![("src".into(), "F".into(), "osc".into(), "F".into())]
    );

    let ssp = tmp("Loop.ssp");
    write_ssp(&ssp, &fmus, &[("src", "F", "osc", "F")]).unwrap();
    assert_eq!(
        zip_entries(&ssp).unwrap(),
        [
            "resources/",
            "SystemStructure.ssd",
            "resources/Oscillator.fmu",
            "resources/Source.fmu"
        ]
    );
    check_loop_ssd(&ssp, &osc);

    // FMUs that disagree on the step: no DefaultExperiment
    let fast = tmp("fast/Source.fmu");
    let mut info_fast = source_info("F");
    info_fast.default_experiment = Some((0.0, 10.0, 1e-3));
    pack_fmu(&info_fast, &example_library(), &fast).unwrap();
    let disagree: [(&str, &Path); 2] = [("osc", &osc), ("src", &fast)];
    assert_eq!(ssp_default_experiment(&disagree).unwrap(), None);
    assert_eq!(
        ssp_default_experiment(&fmus).unwrap(),
        Some(("0.0".into(), "10.0".into(), "0.01".into()))
    );

    // two instances of one FMU share the resource
    let twice: [(&str, &Path); 2] = [("a", &osc), ("b", &osc)];
    write_ssp(&tmp("Two.ssp"), &twice, &[("a", "x", "b", "F")]).unwrap();
    assert_eq!(zip_entries(&tmp("Two.ssp")).unwrap().len(), 3);

    // bad connections
    let bad = |c: (&str, &str, &str, &str)| {
        write_ssp(&tmp("Bad.ssp"), &fmus, &[c])
            .unwrap_err()
            .to_string()
    };
    assert!(bad(("osc", "F", "src", "F")).contains("osc.F is not an output"));
    assert!(bad(("osc", "x", "src", "count")).contains("src.count is not an input"));
    assert!(bad(("osc", "nope", "src", "F")).contains("has no variable 'nope'"));
    assert!(bad(("zzz", "x", "osc", "F")).contains("unknown component 'zzz'"));
    assert!(
        bad(("src", "count", "osc", "F")).contains("types Integer and Real cannot be connected")
    );
    let e = write_ssp(
        &tmp("Bad.ssp"),
        &fmus,
        &[("src", "F", "osc", "F"), ("osc", "x", "osc", "F")],
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("input osc.F is connected twice"),
        "{e}"
    );

    // two possible sources for one input
    let src2 = tmp("src2/Source2.fmu");
    let mut info2 = source_info("F");
    info2.model_identifier = "Source2".into();
    pack_fmu(&info2, &example_library(), &src2).unwrap();
    let three: [(&str, &Path); 3] = [("osc", &osc), ("src", &src), ("src2", &src2)];
    let e = connect_by_name(&three).unwrap_err();
    assert!(
        e.to_string()
            .contains("input osc.F could be fed by several components: src, src2"),
        "{e}"
    );
}

#[test]
fn stripped_library_keeps_the_fmi_api() {
    let lib = example_library();
    let Some(stripped) = strip_copy(&lib, &tmp("stripped")).unwrap() else {
        eprintln!("no strip tool: nothing to test");
        return;
    };
    let (a, b) = (
        std::fs::metadata(&lib).unwrap().len(),
        std::fs::metadata(&stripped).unwrap().len(),
    );
    assert!(b < a, "stripped {b} bytes, original {a}");
    let d = fmi2_export::introspect::read_library(&stripped).unwrap();
    assert_eq!(d.model_identifier, "Oscillator");
    let out = tmp("stripped/Oscillator.fmu");
    pack_fmu_from_library(&stripped, &out).unwrap();
    let builder = FMU2Builder::new(&out).unwrap();
    let cs = builder.instantiate_cs("s").unwrap();
    assert_eq!(cs.setupExperiment(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(cs.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(cs.exitInitializationMode(), fmi2Status::Ok);
    assert_eq!(cs.doStep(0.0, 0.5, fmi2True), fmi2Status::Ok);
}

#[test]
fn an_fmi3_fmu_holds_the_committed_fmi3_description_and_the_fmi3_platform_folder() {
    use cdpr_pack::{fmi3_platform, pack_fmu_version, FmiVersion};
    assert_eq!(fmi3_platform("linux64"), "x86_64-linux");
    assert_eq!(fmi3_platform("win64"), "x86_64-windows");
    assert_eq!(fmi3_platform("darwin64"), "x86_64-darwin");
    assert_eq!(fmi3_platform("win32"), "x86-windows");
    let dir = cargo::cargo_build(&["-p", "cdpr-fmu-reference"]);
    let lib = cargo::library_in(&dir, "cdpr_fmu_reference");
    let out = tmp("CdprReference3.fmu");
    // a "win64 binary" that is this one: the packer only checks that it is the model's
    let d = pack_fmu_version(FmiVersion::Three, &lib, &[("win64", &lib)], None, &out).unwrap();
    assert_eq!(
        zip_entries(&out).unwrap(),
        [
            "binaries/",
            "binaries/x86_64-linux/",
            "binaries/x86_64-windows/",
            "documentation/",
            "modelDescription.xml",
            "binaries/x86_64-linux/CdprReference.so",
            "binaries/x86_64-windows/CdprReference.dll",
            "documentation/index.html",
        ]
    );
    let committed = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../reference/CdprReference.fmi3.xml"),
    )
    .unwrap();
    assert_eq!(read_model_description(&out).unwrap(), committed);
    assert_eq!(d.model_description, committed);
    // its own documentation: the FMI 3.0 variables and value references (pose_ref[1] is
    // vr 1 in FMI 3.0, 0 in FMI 2.0), the arrays with their dimensions
    let file = std::fs::File::open(&out).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut html = String::new();
    std::io::Read::read_to_string(
        &mut zip.by_name("documentation/index.html").unwrap(),
        &mut html,
    )
    .unwrap();
    assert_eq!(html, d.documentation);
    assert!(
        html.contains("<title>CdprReference (FMI 3.0)</title>"),
        "{html}"
    );
    assert!(
        html.contains("<tr><td><code>pose_ref[1]</code></td><td>Float64</td><td></td><td>1</td><td>output</td>"),
        "{html}"
    );
    assert!(
        html.contains("<tr><td><code>period</code></td><td>Float64</td><td>6</td><td>29</td><td>parameter</td>"),
        "{html}"
    );
    assert!(!html.contains("fmi2Error"), "{html}");
}

/// A resources folder the model refuses is a `PackError::Configuration` naming the folder as
/// the caller names it; a folder without a configuration says so (`IntrospectError`).
#[test]
fn a_refused_or_missing_configuration_is_a_typed_error() {
    use cdpr_pack::{pack_fmu_version, FmiVersion, PackError, Resources};
    use fmi2_export::introspect::IntrospectError;
    let dir = cargo::cargo_build(&["-p", "cdpr-fmu-reference"]);
    let lib = cargo::library_in(&dir, "cdpr_fmu_reference");
    let out = tmp("Refused.fmu");
    let empty = tmp("no-configuration");
    std::fs::create_dir_all(&empty).unwrap();
    let e = pack_fmu_version(
        FmiVersion::Two,
        &lib,
        &[],
        Some(&Resources::in_folder(&empty)),
        &out,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            PackError::Library(IntrospectError::NoConfiguration { .. })
        ),
        "{e:?}"
    );
    // fmu.toml without the robot files it goes with
    let broken = tmp("broken-configuration");
    std::fs::create_dir_all(&broken).unwrap();
    std::fs::write(broken.join("fmu.toml"), "name = \"x\"\n").unwrap();
    let mut resources = Resources::in_folder(&broken);
    resources.name = Some("the broken folder".into());
    let e = pack_fmu_version(FmiVersion::Two, &lib, &[], Some(&resources), &out).unwrap_err();
    match &e {
        PackError::Configuration {
            library, resources, ..
        } => {
            assert_eq!(library, &lib);
            assert_eq!(resources, "the broken folder");
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("the broken folder"), "{e}");
}
