//! The availability kind through the binary: counts versus probabilities, normalisation
//! warnings, reordering of list tables, variants, and every rejection of docs/WORKBOOKS.md §3.
#![allow(clippy::needless_range_loop)]

mod common;

use common::*;
use seakeep::workbook::write::Out;

const SC: &str = "Scatter diag.";

/// A small, quick availability case: a 3 × 3 scatter and 4 headings.
fn small() -> Vec<seakeep::workbook::write::SheetOut> {
    let mut s = template("availability");
    let corner = corner_row(&s, SC);
    let sheet = s.iter_mut().find(|x| x.name == SC).expect("scatter");
    sheet.cells.retain(|(r, _, _)| *r < corner);
    let g =
        |v: f64| seakeep::workbook::write::CellOut::new(v, seakeep::workbook::write::Fill::Input);
    sheet.put(
        corner,
        0,
        seakeep::workbook::write::CellOut::new(
            "Hs \\ Tz",
            seakeep::workbook::write::Fill::Guidance,
        ),
    );
    for (j, t) in [5.5, 7.5, 9.5].iter().enumerate() {
        sheet.put(corner, 1 + j as u16, g(*t));
    }
    let values = [[0.10, 0.15, 0.05], [0.05, 0.25, 0.15], [0.0, 0.10, 0.15]];
    for (i, h) in [1.5, 4.5, 8.5].iter().enumerate() {
        sheet.put(corner + 1 + i as u32, 0, g(*h));
        for j in 0..3 {
            sheet.put(corner + 1 + i as u32, 1 + j as u16, g(values[i][j]));
        }
    }
    // four headings
    let rows = list_rows(&s, "Incidence distrib.", "heading_deg");
    let inc = s
        .iter_mut()
        .find(|x| x.name == "Incidence distrib.")
        .expect("inc");
    for r in &rows[4..] {
        inc.cells.retain(|(rr, _, _)| rr != r);
    }
    for (i, (h, p)) in [(0.0, 0.1), (90.0, 0.2), (180.0, 0.4), (270.0, 0.3)]
        .iter()
        .enumerate()
    {
        inc.cells.retain(|(rr, _, _)| *rr != rows[i]);
        inc.put(rows[i], 0, g(*h));
        inc.put(rows[i], 1, g(*p));
    }
    // a criterion that makes the answer non-trivial
    set_cell(
        &mut s,
        "Class criteria",
        "HSC safety level 1",
        3,
        Out::Number(0.5),
    );
    s
}

fn availability(doc: &serde_json::Value) -> f64 {
    doc["results"]["availability"]
        .as_f64()
        .expect("availability")
}

#[test]
fn small_case_is_between_0_and_1_and_tables_add_up() {
    let doc = run_json(&small());
    let a = availability(&doc);
    assert!(a > 0.0 && a < 1.0, "{a}");
    let t = &doc["tables"]["availability_by_heading"]["rows"];
    let sum: f64 = t
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r[1].as_f64().expect("p") * r[2].as_f64().expect("a"))
        .sum();
    assert!((sum - a).abs() < 1e-12);
    assert_eq!(doc["results"]["n_conditions"], 36);
    assert_eq!(
        doc["tables"]["governing_acceleration"]["rows"]
            .as_array()
            .map(Vec::len),
        Some(36)
    );
}

#[test]
fn counts_give_the_same_result_as_probabilities_with_a_warning() {
    let base = run_json(&small());
    let mut s = small();
    let corner = corner_row(&s, SC);
    let values = [[10.0, 15.0, 5.0], [5.0, 25.0, 15.0], [0.0, 10.0, 15.0]];
    for i in 0..3 {
        for j in 0..3 {
            put(
                &mut s,
                SC,
                corner + 1 + i as u32,
                1 + j as u16,
                Out::Number(values[i][j]),
            );
        }
    }
    let counts = run_json(&s);
    assert!((availability(&counts) - availability(&base)).abs() < 1e-12);
    let w = counts["warnings"].as_array().expect("warnings");
    assert!(
        w.iter().any(|x| x.as_str().is_some_and(
            |t| t.contains("Scatter diag.: probabilities summed to 100; normalised to 1")
        )),
        "{w:?}"
    );
    assert!(!base["warnings"]
        .as_array()
        .expect("w")
        .iter()
        .any(|x| x.as_str().is_some_and(|t| t.contains("normalised"))));
}

#[test]
fn reordering_list_rows_changes_nothing() {
    let base = run_json(&small());
    let mut s = small();
    // reverse the incidence, location and criteria rows
    for (sheet, key) in [
        ("Incidence distrib.", "heading_deg"),
        ("Locations", "name"),
        ("Class criteria", "name"),
    ] {
        let rows = list_rows(&s, sheet, key);
        let sh = s.iter_mut().find(|x| x.name == sheet).expect("sheet");
        let n = rows.len();
        for (r, _, _) in sh.cells.iter_mut().filter(|(r, _, _)| rows.contains(r)) {
            let i = rows.iter().position(|x| x == r).expect("row");
            *r = rows[n - 1 - i];
        }
    }
    let rev = run_json(&s);
    assert_eq!(availability(&rev), availability(&base));
    assert_eq!(rev["results"], base["results"]);
}

#[test]
fn variants_side_by_side() {
    let mut s = small();
    let header = key_row(&s, "Variants", "variant");
    put(&mut s, "Variants", header + 1, 0, Out::Text("short".into()));
    put(&mut s, "Variants", header + 1, 1, Out::Text("lpp_m".into()));
    put(&mut s, "Variants", header + 1, 2, Out::Number(44.0));
    put(&mut s, "Variants", header + 2, 0, Out::Text("stab".into()));
    put(
        &mut s,
        "Variants",
        header + 2,
        1,
        Out::Text("active_stabilisation".into()),
    );
    put(&mut s, "Variants", header + 2, 2, Out::Text("yes".into()));
    let doc = run_json(&s);
    let t = &doc["tables"]["variants"];
    assert_eq!(
        t["columns"],
        serde_json::json!(["key", "base", "short", "short_delta", "stab", "stab_delta"])
    );
    let row = &t["rows"][0];
    assert_eq!(row[0], "availability");
    assert_eq!(row[1], doc["results"]["availability"]);
    let with = doc["results"]["availability_with_stabilisation"]
        .as_f64()
        .expect("with");
    assert_eq!(
        row[4].as_f64(),
        Some(with),
        "the stabilised variant selects the with-stabilisation value"
    );
    assert!(
        (row[3].as_f64().expect("d") - (row[2].as_f64().expect("v") - row[1].as_f64().expect("b")))
            .abs()
            < 1e-15
    );
}

#[test]
fn bad_variants() {
    let mut s = small();
    let header = key_row(&s, "Variants", "variant");
    put(&mut s, "Variants", header + 1, 0, Out::Text("v1".into()));
    put(
        &mut s,
        "Variants",
        header + 1,
        1,
        Out::Text("lpp_mm".into()),
    );
    put(&mut s, "Variants", header + 1, 2, Out::Number(44.0));
    put(&mut s, "Variants", header + 2, 0, Out::Text("v2".into()));
    put(&mut s, "Variants", header + 2, 1, Out::Text("gm_m".into()));
    put(&mut s, "Variants", header + 2, 2, Out::Text("big".into()));
    run_bad(
        &s,
        &[
            &format!(
                "Variants!B{}: variant 'v1': unknown input key 'lpp_mm'; did you mean lpp_m",
                header + 2
            ),
            &format!(
                "Variants!C{}: variant 'v2': 'gm_m' must be a positive number (metres)",
                header + 3
            ),
        ],
    );
}

#[test]
fn scatter_rejections() {
    let corner = corner_row(&small(), SC);
    let case = |f: &dyn Fn(&mut Vec<seakeep::workbook::write::SheetOut>), expect: &[&str]| {
        let mut s = small();
        f(&mut s);
        let doc = run_bad(&s, expect);
        assert_eq!(doc["errors"][0]["sheet"], SC, "{doc}");
    };
    case(
        &|s| put(s, SC, corner + 2, 2, Out::Number(-0.1)),
        &[&format!(
            "Scatter diag.!C{}: a probability must be ≥ 0, found -0.1",
            corner + 3
        )],
    );
    case(
        &|s| put(s, SC, corner + 2, 2, Out::Text("x".into())),
        &["a probability must be a number"],
    );
    case(
        &|s| put(s, SC, corner, 3, Out::Number(7.0)),
        &[&format!(
            "Scatter diag.!D{}: period headers must be positive and strictly increasing, found 7",
            corner + 1
        )],
    );
    case(
        &|s| put(s, SC, corner + 2, 0, Out::Number(1.5)),
        &["Hs headers must be positive and strictly increasing, found 1.5"],
    );
    case(
        &|s| put(s, SC, corner + 1, 5, Out::Number(0.3)),
        &["value outside the matrix"],
    );
    case(
        &|s| put(s, SC, corner, 0, Out::Text("Hs \\ Tp".into())),
        &["this kind needs the corner 'Hs \\ Tz'"],
    );
    case(
        &|s| {
            for i in 0..3 {
                for j in 0..3 {
                    put(s, SC, corner + 1 + i, 1 + j, Out::Number(0.0));
                }
            }
        },
        &["the scatter diagram is all zero"],
    );
}

#[test]
fn incidence_and_criteria_rejections() {
    let rows = list_rows(&small(), "Incidence distrib.", "heading_deg");
    let mut s = small();
    put(&mut s, "Incidence distrib.", rows[3], 0, Out::Number(360.0));
    run_bad(&s, &[&format!("Incidence distrib.!A{}: heading 0° (after reduction modulo 360°) appears twice (also in row {})", rows[3] + 1, rows[0] + 1)]);
    let mut s = small();
    put(&mut s, "Incidence distrib.", rows[1], 1, Out::Number(-0.2));
    run_bad(
        &s,
        &[
            "Incidence distrib.",
            "a probability must be ≥ 0, found -0.2",
        ],
    );
    let mut s = small();
    set_param(&mut s, "Main", "class_criteria", Out::Text("IMO".into()));
    run_bad(
        &s,
        &[
            "class_criteria 'IMO' is not a name on sheet 'Class criteria'",
            "HSC safety level 1",
        ],
    );
    let mut s = small();
    set_cell(
        &mut s,
        "Locations",
        "centre of gravity",
        1,
        Out::Text("diagonal".into()),
    );
    run_bad(
        &s,
        &["Locations!B", "'kind' must be one of horizontal, vertical"],
    );
    let mut s = small();
    set_param(&mut s, "Cost Data", "overhead_pct", Out::Number(600.0));
    run_bad(
        &s,
        &["Cost Data!C", "'overhead_pct' must be a number in [0, 500]"],
    );
    let mut s = small();
    s.retain(|x| x.name != "Class criteria");
    run_bad(&s, &["the required sheet 'Class criteria' is missing"]);
}

#[test]
fn a_key_on_the_wrong_sheet_says_where_it_belongs() {
    let mut s = small();
    let row = key_row(&s, "Cost Data", "service_life_years") + 1;
    put(&mut s, "Cost Data", row, 0, Out::Text("speed_kn".into()));
    put(&mut s, "Cost Data", row, 2, Out::Number(30.0));
    run_bad(
        &s,
        &[&format!(
            "Cost Data!A{}: the key 'speed_kn' belongs on sheet 'Main'",
            row + 1
        )],
    );
}

/// Adds variant rows (variant, key, value) below the header of the `Variants` sheet.
fn with_variants(s: &mut [seakeep::workbook::write::SheetOut], rows: &[(&str, &str, Out)]) {
    let header = key_row(s, "Variants", "variant");
    for (i, (v, k, x)) in rows.iter().enumerate() {
        let r = header + 1 + i as u32;
        put(s, "Variants", r, 0, Out::Text((*v).into()));
        put(s, "Variants", r, 1, Out::Text((*k).into()));
        put(s, "Variants", r, 2, x.clone());
    }
}

#[test]
fn a_location_outside_the_hull_is_a_warning_naming_it_and_the_variant() {
    let mut s = small();
    with_variants(&mut s, &[("half", "lpp_m", Out::Number(44.0))]);
    let doc = run_json(&s);
    let warnings: Vec<&str> = doc["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(|w| w.as_str())
        .collect();
    let outside: Vec<&&str> = warnings
        .iter()
        .filter(|w| w.contains("outside the hull"))
        .collect();
    assert_eq!(outside.len(), 1, "{warnings:?}");
    assert!(
        outside[0].starts_with("variant 'half': location 'upper deck at FP' (x 88 m"),
        "{}",
        outside[0]
    );
    // the base case has every location inside the ship
    let base = run_json(&small());
    assert!(!base["warnings"].to_string().contains("outside the hull"));
}

#[test]
fn locations_scale_moves_the_locations_with_the_ship() {
    // Half the length with the locations moved equals a base case whose locations are
    // moved by hand (x halved; y and z unchanged since B and T are).
    let mut s = small();
    with_variants(
        &mut s,
        &[
            ("half", "lpp_m", Out::Number(44.0)),
            ("half", "locations_scale", Out::Text("yes".into())),
        ],
    );
    let doc = run_json(&s);
    assert!(!doc["warnings"].to_string().contains("outside the hull"));
    let half = doc["tables"]["variants"]["rows"][0][2]
        .as_f64()
        .expect("half");
    let mut by_hand = small();
    set_param(&mut by_hand, "Main", "lpp_m", Out::Number(44.0));
    for r in list_rows(&by_hand, "Locations", "name") {
        let sheet = by_hand.iter().find(|x| x.name == "Locations").expect("loc");
        let x = sheet
            .cells
            .iter()
            .find(|(rr, c, _)| *rr == r && *c == 2)
            .and_then(|(_, _, cell)| match cell.value {
                Out::Number(x) => Some(x),
                _ => None,
            })
            .expect("x_m");
        put(&mut by_hand, "Locations", r, 2, Out::Number(x / 2.0));
    }
    let moved = availability(&run_json(&by_hand));
    assert_eq!(half, moved);
    // and differs from the variant that leaves the locations where they were
    let mut kept = small();
    with_variants(&mut kept, &[("half", "lpp_m", Out::Number(44.0))]);
    let kept = run_json(&kept)["tables"]["variants"]["rows"][0][2]
        .as_f64()
        .expect("kept");
    assert_ne!(half, kept);
}

#[test]
fn locations_scale_takes_yes_or_no() {
    let mut s = small();
    with_variants(&mut s, &[("half", "locations_scale", Out::Number(2.0))]);
    let header = key_row(&s, "Variants", "variant");
    run_bad(
        &s,
        &[&format!(
            "Variants!C{}: variant 'half': 'locations_scale' must be yes or no",
            header + 2
        )],
    );
}

#[test]
fn too_many_variants_and_a_huge_scatter_are_refused() {
    let mut s = small();
    let rows: Vec<(String, &str, Out)> = (0..201)
        .map(|i| (format!("v{i}"), "gm_m", Out::Number(2.0)))
        .collect();
    let rows: Vec<(&str, &str, Out)> = rows
        .iter()
        .map(|(v, k, x)| (v.as_str(), *k, x.clone()))
        .collect();
    with_variants(&mut s, &rows);
    run_bad(&s, &["Variants: 201 variants; at most 200 are run"]);
    // 101 period columns
    let mut s = small();
    let corner = corner_row(&s, SC);
    for j in 0..101u16 {
        put(&mut s, SC, corner, 1 + j, Out::Number(1.0 + j as f64));
    }
    run_bad(&s, &["1 period columns; at most 100"]);
}
