//! The ship keys lcg_m and roll_gyradius_m through the binary: a CG at midship changes
//! nothing, point motions do not depend on where the CG is declared, heave is reported at
//! the CG, and the roll period follows from the radius of gyration.

mod common;

use common::*;
use seakeep::workbook::write::{Out, SheetOut};

const ST: &str = "Short_term_stat";

fn results(doc: &serde_json::Value) -> &serde_json::Map<String, serde_json::Value> {
    doc["results"].as_object().expect("results")
}

fn num(doc: &serde_json::Value, k: &str) -> f64 {
    doc["results"][k].as_f64().unwrap_or_else(|| panic!("{k}"))
}

/// The short-term template with a location on the centreline at x = 30 m.
fn with_cg_location() -> Vec<SheetOut> {
    let mut s = template("short-term");
    let rows = list_rows(&s, "Locations", "name");
    let r = rows[rows.len() - 1] + 1;
    for (c, v) in [
        Out::Text("at x 30".into()),
        Out::Number(30.0),
        Out::Number(0.0),
        Out::Number(5.0),
    ]
    .into_iter()
    .enumerate()
    {
        put(&mut s, "Locations", r, c as u16, v);
    }
    s
}

#[test]
fn a_cg_at_midship_changes_nothing_bit_for_bit() {
    let base = run_json(&template("short-term"));
    let mut s = template("short-term");
    set_param(&mut s, ST, "lcg_m", Out::Number(44.0)); // Lpp / 2
    let mid = run_json(&s);
    assert_eq!(base["results"], mid["results"]);
    assert_eq!(base["tables"], mid["tables"]);
}

#[test]
fn point_motions_do_not_depend_on_the_cg_and_heave_is_reported_there() {
    let base = run_json(&with_cg_location());
    let mut s = with_cg_location();
    set_param(&mut s, ST, "lcg_m", Out::Number(30.0));
    let moved = run_json(&s);
    // every point quantity is the same: the rigid-body motion is the same
    assert_eq!(base["tables"]["points"], moved["tables"]["points"]);
    for (k, v) in results(&base) {
        if !k.starts_with("heave_") {
            assert_eq!(&moved["results"][k], v, "{k}");
        }
    }
    // heave at the CG is the vertical motion of the centreline point at the CG's x
    let points = &moved["tables"]["points"];
    let cols = points["columns"].as_array().expect("columns");
    let col = cols
        .iter()
        .position(|c| c == "vertical_motion_max_m")
        .expect("col");
    let row = points["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .find(|r| r[0] == "at x 30")
        .expect("row");
    let at_cg = row[col].as_f64().expect("value");
    assert!(
        (num(&moved, "heave_max_m") - at_cg).abs() <= 1e-12 * at_cg,
        "{at_cg}"
    );
    assert_ne!(num(&moved, "heave_max_m"), num(&base, "heave_max_m"));
}

#[test]
fn a_cg_outside_the_ship_is_refused_at_its_cell() {
    let mut s = template("short-term");
    set_param(&mut s, ST, "lcg_m", Out::Number(100.0));
    let row = key_row(&s, ST, "lcg_m");
    run_bad(
        &s,
        &[&format!(
            "{ST}!C{}: 'lcg_m' must lie in [0, Lpp] = [0, 88], found 100",
            row + 1
        )],
    );
}

#[test]
fn the_roll_period_follows_from_the_radius_of_gyration() {
    let mut s = template("short-term");
    set_param(&mut s, ST, "roll_gyradius_m", Out::Number(6.5));
    let doc = run_json(&s);
    let gm: f64 = 2.0; // the template ferry
    let want = 2.0 * std::f64::consts::PI * 6.5 / (9.81 * gm).sqrt();
    assert!((num(&doc, "roll_period_s") - want).abs() < 1e-12);
    assert!(!doc["warnings"].to_string().contains("roll_gyradius_m"));
    // both given: the period is used, with a warning
    set_param(&mut s, ST, "roll_period_s", Out::Number(9.0));
    let doc = run_json(&s);
    assert_eq!(num(&doc, "roll_period_s"), 9.0);
    assert!(doc["warnings"]
        .to_string()
        .contains("both roll_period_s (9 s) and roll_gyradius_m (6.5 m) are given"));
}

#[test]
fn a_missing_displacement_and_block_coefficient_are_asked_for_with_the_other_missing_keys() {
    // one run names every missing key: lpp_m blank and neither displacement_t nor
    // block_coefficient — both problems in the same run, the pair at its cell
    let mut s = template("short-term");
    set_param(&mut s, ST, "lpp_m", Out::Blank);
    set_param(&mut s, ST, "block_coefficient", Out::Blank);
    set_param(&mut s, ST, "displacement_t", Out::Blank);
    // at the first of the two rows
    let row = key_row(&s, ST, "block_coefficient").min(key_row(&s, ST, "displacement_t")) + 1;
    let doc = run_bad(
        &s,
        &[
            "the required key 'lpp_m' has no value",
            &format!(
                "{ST}!C{row}: give displacement_t or block_coefficient (exactly one is required)"
            ),
        ],
    );
    assert!(doc["errors"].as_array().expect("errors").len() >= 2);
    // a kind that may read a hull says which one a hull takes
    let mut s = template("roll-simulation");
    set_param(&mut s, "Roll simulation", "lpp_m", Out::Blank);
    set_param(&mut s, "Roll simulation", "displacement_t", Out::Blank);
    run_bad(
        &s,
        &[
            "the required key 'lpp_m' has no value",
            "give displacement_t or block_coefficient (exactly one is required; with a hull (sheet 'Hull offsets' or --hull), displacement_t)",
        ],
    );
}
