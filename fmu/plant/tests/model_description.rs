//! The committed modelDescription/CdprPlant.xml is the one the code generates, and the
//! declaration passes the layer's checks. Regenerate with
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p cdpr-fmu-plant --test model_description`.

use cdpr_fmu_plant::PlantFmu;

#[test]
fn committed_model_description_matches_the_declaration() {
    fmi2_export::contract::verify::<PlantFmu>(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../modelDescription/CdprPlant.xml"
        ),
        env!("CARGO_PKG_NAME"),
    );
}
