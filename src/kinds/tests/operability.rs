use super::*;

#[test]
fn the_template_ship_is_the_halifax_class_frigate() {
    let ship = template_ship().unwrap();
    let p = ship.particulars();
    assert_eq!(
        (p.lpp, p.breadth, p.draught, p.gm, p.kg),
        (124.5, 14.7, 4.64, 1.224, 6.44)
    );
    assert_eq!(p.roll_model, crate::models::cfe::RollModel::Slope);
    assert_eq!(
        (p.roll_period, p.roll_added_damping, p.roll_split),
        (11.7, 0.1, 0.4)
    );
    // C_B from the published displacement of 4077 t, to the 4 digits the template gives.
    let cb = 4077.0 / (1.025 * 124.5 * 14.7 * 4.64);
    assert!((p.block_coefficient - cb).abs() < 5e-5, "{cb}");
}

#[test]
fn mission_names_become_keys() {
    assert_eq!(key_name("Helicopter operations"), "helicopter_operations");
    assert_eq!(key_name("  RAS / VERTREP (day) "), "ras_vertrep_day");
    assert_eq!(key_name("--"), "");
}
