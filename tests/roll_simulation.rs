//! The roll-simulation kind: the template runs; parametric roll grows in head seas when the
//! GZ varies in waves and dies out when it does not; results independent of the thread count
//! and of topping up; the GZ criteria against hand values; bad input located.

mod common;

use common::*;
use seakeep::workbook::write::{Out, SheetOut};
use serde_json::Value as J;

const SHEET: &str = "Roll simulation";

fn rows(doc: &J, table: &str) -> Vec<Vec<J>> {
    doc["tables"][table]["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r.as_array().expect("row").clone())
        .collect()
}

fn col(doc: &J, table: &str, name: &str) -> usize {
    doc["tables"][table]["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("{table} has no {name}"))
}

/// The template with only its head-sea parametric-roll condition.
fn head_seas_only() -> Vec<SheetOut> {
    let mut s = template("roll-simulation");
    let rows = list_rows(&s, "Conditions", "speed_kn");
    // the fourth row (regular, λ = L, ω_e = 2 ω_N) moved to the first, the others removed
    let sheet = s
        .iter_mut()
        .find(|x| x.name == "Conditions")
        .expect("Conditions");
    sheet.cells.retain(|(r, _, _)| !rows[..3].contains(r));
    for cell in sheet.cells.iter_mut().filter(|(r, _, _)| *r == rows[3]) {
        cell.0 = rows[0];
    }
    s
}

#[test]
fn the_template_runs_and_reports_every_table() {
    let doc = run_json(&template("roll-simulation"));
    for t in ["condition_results", "maxima", "time_series", "gz_curves"] {
        assert!(!rows(&doc, t).is_empty(), "{t}");
    }
    assert_eq!(doc["results"]["n_realisations"], 16);
    assert_eq!(doc["results"]["roll_period_s"], 11.7);
    // beam seas: the time domain near its linearised RMS (the GZ is nearly linear at 6°)
    let cr = rows(&doc, "condition_results");
    let (td, lin) = (
        cr[0][col(&doc, "condition_results", "roll_rms_deg")]
            .as_f64()
            .expect("rms"),
        cr[0][col(&doc, "condition_results", "roll_rms_linear_deg")]
            .as_f64()
            .expect("lin"),
    );
    assert!((td / lin - 1.0).abs() < 0.05, "{td} vs {lin}");
    // a regular condition has no spectrum to integrate
    assert!(cr[3][col(&doc, "condition_results", "roll_rms_linear_deg")].is_null());
}

#[test]
fn parametric_roll_grows_in_head_seas_only_when_the_gz_varies_in_waves() {
    let doc = run_json(&head_seas_only());
    let largest = |d: &J| {
        rows(d, "maxima")[0][col(d, "maxima", "roll_max_deg")]
            .as_f64()
            .expect("max")
    };
    assert!(
        largest(&doc) > 20.0,
        "parametric roll from 2°: {}",
        largest(&doc)
    );
    // the same with the crest and trough curves equal to the calm one
    let mut s = head_seas_only();
    let gz = list_rows(&s, "GZ curve", "heel_deg");
    for (i, r) in gz.iter().enumerate() {
        let calm = seakeep::kinds::roll_simulation::template_gz()[i][1];
        put(&mut s, "GZ curve", *r, 2, Out::Number(calm));
        put(&mut s, "GZ curve", *r, 3, Out::Number(calm));
    }
    let flat = run_json(&s);
    assert!(
        largest(&flat) < 2.0 + 1e-9,
        "no variation, no growth: {}",
        largest(&flat)
    );
}

#[test]
fn results_do_not_depend_on_the_threads_and_topping_up_keeps_the_first_realisations() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut s = template("roll-simulation");
    let conds = list_rows(&s, "Conditions", "speed_kn");
    // two irregular conditions, 3 then 6 realisations
    let sheet = s
        .iter_mut()
        .find(|x| x.name == "Conditions")
        .expect("Conditions");
    sheet.cells.retain(|(r, _, _)| !conds[2..].contains(r));
    put(&mut s, "Conditions", conds[0], 4, Out::Number(3.0));
    put(&mut s, "Conditions", conds[1], 4, Out::Number(3.0));
    let p = dir.path().join("rs.xlsx");
    save(&s, &p);
    let doc = |threads: &str| {
        let out = std::process::Command::new(bin())
            .args(["check", p.to_str().expect("utf8"), "--json", "-", "--quiet"])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .expect("runs");
        assert!(out.status.success());
        let d: J = serde_json::from_slice(&out.stdout).expect("json");
        (d["results"].clone(), d["tables"].clone())
    };
    assert_eq!(doc("1"), doc("2"), "bit for bit with 1 and 2 threads");
    let three = run_json(&s);
    put(&mut s, "Conditions", conds[0], 4, Out::Number(6.0));
    let six = run_json(&s);
    let m3 = rows(&three, "maxima");
    let m6 = rows(&six, "maxima");
    assert_eq!(m6.len(), 9);
    assert_eq!(&m6[..3], &m3[..3], "realisations 1–3 of condition 1 kept");
    assert_eq!(&m6[6..], &m3[3..], "condition 2 unchanged");
}

#[test]
fn the_gz_criteria_of_a_sine_curve_are_its_hand_values() {
    // GZ = 0.5 sin 2φ from 0 to 100° in 5° steps: maximum 0.5 at 45°, vanishing at 90°,
    // area to 30° 0.25 (1 − cos 60°) = 0.125, positive area 0.5 m·rad
    let heel: Vec<f64> = (0..=20).map(|i| 5.0 * f64::from(i)).collect();
    let calm = seakeep::models::roll_sim::Pchip::new(
        heel.iter().map(|h| h.to_radians()).collect(),
        heel.iter()
            .map(|h| 0.5 * (2.0 * h.to_radians()).sin())
            .collect(),
    )
    .expect("curve");
    let g = seakeep::kinds::roll_simulation::gz_criteria(&calm, 0.625);
    assert!((g.max - 0.5).abs() < 1e-3 && (g.max_angle - 45.0).abs() < 0.2);
    assert!((g.vanishing.expect("vanishes") - 90.0).abs() < 0.05);
    assert!((g.area_30.expect("a30") - 0.125).abs() < 1e-3);
    assert!((g.area_positive.expect("area") - 0.5).abs() < 1e-3);
    // C_VP 0.625 halfway between 0.55 and 0.70
    assert!((g.area_required - 0.835).abs() < 1e-12);
    assert_eq!(g.positive_to_90, Some(true));
}

#[test]
fn bad_gz_curves_and_settings_are_located() {
    let gz = |edit: &dyn Fn(&mut Vec<SheetOut>, &[u32])| {
        let mut s = template("roll-simulation");
        let r = list_rows(&s, "GZ curve", "heel_deg");
        edit(&mut s, &r);
        s
    };
    // not ascending
    let s = gz(&|s, r| put(s, "GZ curve", r[3], 0, Out::Number(15.0)));
    run_bad(
        &s,
        &[
            &format!("GZ curve!A{}", list_rows(&s, "GZ curve", "heel_deg")[3] + 1),
            "heels must ascend",
        ],
    );
    // not from 0
    let s = gz(&|s, r| put(s, "GZ curve", r[0], 0, Out::Number(1.0)));
    run_bad(&s, &["must start at heel 0"]);
    // not to the stop angle
    let s = gz(&|s, r| {
        let sheet = s.iter_mut().find(|x| x.name == "GZ curve").expect("GZ");
        sheet.cells.retain(|(row, _, _)| !r[8..].contains(row));
    });
    run_bad(&s, &["it must reach the stop angle 90°"]);
    // a time step above T_N/20, negative damping
    let mut s = template("roll-simulation");
    set_param(&mut s, SHEET, "time_step_s", Out::Number(1.0));
    run_bad(
        &s,
        &[
            &format!("{SHEET}!C{}", key_row(&s, SHEET, "time_step_s") + 1),
            "above T_N/20",
        ],
    );
    let mut s = template("roll-simulation");
    set_param(&mut s, SHEET, "roll_damping_quadratic", Out::Number(-1.0));
    run_bad(
        &s,
        &[&format!(
            "{SHEET}!C{}",
            key_row(&s, SHEET, "roll_damping_quadratic") + 1
        )],
    );
    // zero realisations
    let mut s = template("roll-simulation");
    let c = list_rows(&s, "Conditions", "speed_kn");
    put(&mut s, "Conditions", c[0], 4, Out::Number(0.0));
    run_bad(&s, &[&format!("Conditions!E{}", c[0] + 1)]);
}

#[test]
fn a_steep_regular_wave_and_a_gz_slope_far_from_gm_are_warned() {
    let mut s = template("roll-simulation");
    let c = list_rows(&s, "Conditions", "speed_kn");
    put(&mut s, "Conditions", c[3], 2, Out::Number(20.0));
    let r = list_rows(&s, "GZ curve", "heel_deg");
    put(&mut s, "GZ curve", r[1], 1, Out::Number(0.4));
    let doc = run_json(&s);
    let w = doc["warnings"].to_string();
    assert!(w.contains("above 1/7, the breaking limit"), "{w}");
    assert!(w.contains("initial slope"), "{w}");
    // each names its cell
    assert!(
        w.contains(&format!("Conditions!C{}: the regular wave", c[3] + 1)),
        "{w}"
    );
    assert!(
        w.contains(&format!("GZ curve!B{}: the initial slope", r[1] + 1)),
        "{w}"
    );
}

#[test]
fn yes_no_results_are_written_as_words_and_the_time_history_chart_is_wide() {
    use std::io::Read;
    let out = seakeep::kinds::by_name("roll-simulation")
        .expect("kind")
        .run(&seakeep::workbook::read::book_of(
            &template("roll-simulation"),
            "rs.xlsx".into(),
        ))
        .expect("runs");
    let bytes = seakeep::workbook::write::to_bytes(&out.workbook).expect("xlsx");
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let names: Vec<String> = (0..z.len())
        .filter_map(|i| {
            z.by_index(i)
                .ok()
                .and_then(|f| f.name().ok().map(|n| n.to_string()))
        })
        .filter(|n| n.starts_with("xl/drawings/drawing"))
        .collect();
    let mut text = |name: &str| {
        let mut s = String::new();
        z.by_name(name)
            .expect(name)
            .read_to_string(&mut s)
            .expect("read");
        s
    };
    let styles = text("xl/styles.xml");
    assert!(
        styles.contains("&quot;yes&quot;;&quot;yes&quot;;&quot;no&quot;"),
        "the yes/no format is in the workbook"
    );
    // the time-history chart spans 960 px (15 default columns), the others the default
    let ends: Vec<u32> = names
        .iter()
        .map(|n| {
            let d = text(n);
            // the last column the chart reaches (its <xdr:to> anchor)
            d.split("<xdr:to><xdr:col>")
                .nth(1)
                .and_then(|t| t.split('<').next())
                .and_then(|c| c.parse().ok())
                .unwrap_or(0)
        })
        .collect();
    assert_eq!(ends.len(), 2, "{names:?}");
    // time_series: 6 columns, the chart from column 7; 960 px reach 15 columns further
    assert!(ends.iter().any(|c| *c >= 21), "a wide chart: {ends:?}");
    assert!(ends.iter().any(|c| *c <= 13), "a default one: {ends:?}");
}
