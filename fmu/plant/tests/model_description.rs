//! The committed modelDescription/CdprPlant.xml is the one the code generates, and the
//! variable table passes the layer's checks. Regenerate with
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p cdpr-fmu-plant --test model_description`.

use cdpr_fmi2::Model;
use cdpr_fmu_plant::PlantFmu;

const COMMITTED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../modelDescription/CdprPlant.xml"
);

#[test]
fn variable_table_passes_the_layer_checks() {
    let problems = cdpr_fmi2::check::check(&PlantFmu::info());
    assert!(problems.is_empty(), "{problems:#?}");
}

#[test]
fn committed_model_description_matches_the_code() {
    let generated = cdpr_fmi2::xml::model_description(&PlantFmu::info());
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(COMMITTED, &generated).expect("write modelDescription");
    }
    let committed = std::fs::read_to_string(COMMITTED).unwrap_or_default();
    assert!(
        committed == generated,
        "modelDescription/CdprPlant.xml differs from what the code generates: the variable table changed. Review the change, then regenerate it with UPDATE_MODEL_DESCRIPTION=1 cargo test -p cdpr-fmu-plant --test model_description"
    );
}
