//! The capsize-risk kind through the binary: samples from the sheet and from CSV, the known
//! answer of the synthetic case, the conditional tables, and every rejection.

mod common;

use common::*;
use seakeep::kinds::capsize_risk::{synthetic_samples, synthetic_samples_at, synthetic_truth};
use seakeep::workbook::write::{Out, SheetOut};
use std::io::Write;

fn write_csv(path: &std::path::Path, rows: &[[f64; 5]]) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("csv"));
    writeln!(f, "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg").expect("write");
    for r in rows {
        writeln!(f, "{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4]).expect("write");
    }
}

fn results(doc: &serde_json::Value, k: &str) -> f64 {
    doc["results"][k].as_f64().unwrap_or_else(|| panic!("{k}"))
}

/// Runs a capsize workbook (with side files: (name, path)) and returns its JSON document.
fn run_path(wb: &std::path::Path, side: &[(&str, &std::path::Path)]) -> serde_json::Value {
    side.iter()
        .fold(seakeep::testing::Case::file(wb), |c, (n, p)| {
            c.side_file(*n, *p)
        })
        .json()
        .unwrap_or_else(|p| panic!("{p}"))
}

#[test]
fn csv_samples_give_the_same_answer_as_the_sheet() {
    // Samples that differ from the template's: the CSV must replace the sheet's samples.
    let other = synthetic_samples(7, 99);
    let dir = tempfile::tempdir().expect("tmp");
    let template_wb = dir.path().join("cr.xlsx");
    save(&template("capsize-risk"), &template_wb);
    let mut sheets = template("capsize-risk");
    let samples = sheets
        .iter_mut()
        .find(|s| s.name == "Samples")
        .expect("Samples sheet");
    samples.cells.retain(|(r, _, _)| *r <= 2);
    seakeep::kinds::capsize_risk::fill_samples(samples, &other);
    let sheet_wb = dir.path().join("other.xlsx");
    save(&sheets, &sheet_wb);
    let csv = dir.path().join("s.csv");
    write_csv(&csv, &other);
    let from_sheet = run_path(&sheet_wb, &[]);
    let from_csv = run_path(&template_wb, &[("samples", csv.as_path())]);
    let template_only = run_path(&template_wb, &[]);
    assert_eq!(from_sheet["results"], from_csv["results"]);
    assert_eq!(
        from_sheet["tables"]["conditions"],
        from_csv["tables"]["conditions"]
    );
    assert_ne!(
        from_csv["results"]["capsize_probability_exposure"],
        template_only["results"]["capsize_probability_exposure"],
        "the CSV samples were not used"
    );
    // the input echo names the streamed file (absolute), not its rows, and runs again from
    // another folder to the same results
    let samples = from_csv["inputs"]["side_files"]["samples"]
        .as_str()
        .expect("the samples file named");
    assert!(std::path::Path::new(samples).is_absolute(), "{samples}");
    assert!(from_csv["inputs"]["sheets"].get("Samples").is_none());
    let elsewhere = tempfile::tempdir().expect("tmp");
    let doc = elsewhere.path().join("again.json");
    std::fs::write(&doc, from_csv["inputs"].to_string()).expect("write");
    let again = run_path(&doc, &[]);
    assert_eq!(again["results"], from_csv["results"]);
    // a relative side file is found beside the document, whatever the current folder
    let mut relative = from_csv["inputs"].clone();
    relative["side_files"]["samples"] = serde_json::json!("s.csv");
    let beside = dir.path().join("relative.json");
    std::fs::write(&beside, relative.to_string()).expect("write");
    let again = run_path(&beside, &[]);
    assert_eq!(again["results"], from_csv["results"]);
}

#[test]
fn many_samples_with_mle_approach_the_known_answer() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut s = template("capsize-risk");
    set_param(
        &mut s,
        "Capsize risk",
        "gumbel_fit",
        Out::Text("mle".into()),
    );
    let wb = dir.path().join("cr.xlsx");
    save(&s, &wb);
    let csv = dir.path().join("s.csv");
    write_csv(&csv, &synthetic_samples(500, 42));
    let (code, out, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "-o",
        &format!("{}/", dir.path().display()),
        "--json",
        "-",
        "--quiet",
        "--samples",
        csv.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    let p = results(&doc, "capsize_probability_exposure");
    let truth = synthetic_truth();
    assert!((2.0e-7..2.6e-7).contains(&truth), "{truth}");
    assert!(
        p / truth > 0.67 && p / truth < 1.5,
        "estimate {p} vs truth {truth}"
    );
}

#[test]
fn conditional_tables_sum_to_one_and_most_likely_is_sorted() {
    let doc = run_json(&template("capsize-risk"));
    for t in [
        "by_speed",
        "by_heading",
        "by_speed_heading",
        "by_sea_state",
        "by_steepness",
    ] {
        let rows = doc["tables"][t]["rows"].as_array().expect("rows");
        let last = rows[0].as_array().expect("row").len() - 1;
        let s: f64 = rows.iter().map(|r| r[last].as_f64().unwrap_or(0.0)).sum();
        assert!((s - 1.0).abs() < 1e-9, "{t}: {s}");
    }
    let ml = doc["tables"]["most_likely"]["rows"]
        .as_array()
        .expect("rows");
    assert_eq!(ml.len(), 10);
    let shares: Vec<f64> = ml.iter().map(|r| r[4].as_f64().expect("p")).collect();
    assert!(shares.windows(2).all(|w| w[0] >= w[1]));
    assert!((shares.iter().sum::<f64>() - results(&doc, "most_likely_coverage")).abs() < 1e-12);
    // the exceedance curve is a probability that decreases with the angle (a Gumbel has
    // support below 0°, so Q(0) may fall short of 1 for the calmest cells)
    let ex = doc["tables"]["exceedance"]["rows"]
        .as_array()
        .expect("rows");
    assert_eq!(ex.len(), 91);
    let q0 = ex[0][1].as_f64().expect("q");
    assert!(q0 > 0.9 && q0 <= 1.0, "{q0}");
    assert!(ex.windows(2).all(|w| w[1][1].as_f64() <= w[0][1].as_f64()));
    // P(C) at 70° in the exceedance curve equals the capsize probability
    assert!(
        (ex[70][1].as_f64().expect("q") / results(&doc, "capsize_probability_exposure") - 1.0)
            .abs()
            < 1e-9
    );
    assert_eq!(doc["results"]["n_conditions_fitted"], 585);
}

fn samples_sheet(rows: &[[f64; 5]]) -> Vec<SheetOut> {
    let mut s = template("capsize-risk");
    let sh = s.iter_mut().find(|x| x.name == "Samples").expect("samples");
    let header = sh
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("speed_kn".into()))
        .map(|(r, _, _)| *r)
        .expect("h");
    sh.cells.retain(|(r, _, _)| *r <= header);
    seakeep::kinds::capsize_risk::fill_samples(sh, rows);
    s
}

#[test]
fn sample_rejections() {
    let all = synthetic_samples(5, 2026);
    // a condition with 2 samples
    let mut two = all.clone();
    two.retain(|r| !(r[0] == 10.0 && r[1] == 90.0 && r[3] == 12.4) || r[4] < 0.0);
    let first = all
        .iter()
        .position(|r| r[0] == 10.0 && r[1] == 90.0 && r[3] == 12.4)
        .expect("c");
    two.push(all[first]);
    two.push(all[first + 1]);
    run_bad(
        &samples_sheet(&two),
        &[
            "conditions have only 1 or 2 samples",
            "(speed 10 kn, heading 90°, Hs 9.5 m, Tp 12.4 s) with 2",
        ],
    );
    // a column without any simulated Hs
    let mut gap = all.clone();
    gap.retain(|r| !(r[0] == 24.0 && r[1] == 45.0 && r[3] == 9.7));
    run_bad(
        &samples_sheet(&gap),
        &[
            "scatter cells with probability have neither samples nor a simulated higher Hs",
            "(speed 24 kn, heading 45°, Hs 6.5 m, Tp 9.7 s)",
        ],
    );
    // a sample matching no condition, and one out of range
    let mut odd = all.clone();
    odd.push([11.0, 90.0, 9.5, 12.4, 20.0]);
    odd.push([10.0, 90.0, 9.5, 12.4, 190.0]);
    odd.push([10.0, 95.0, 9.5, 12.4, 20.0]);
    let doc = run_bad(
        &samples_sheet(&odd),
        &[
            "speed_kn 11 is not a value of the table",
            "max_roll_deg must lie in [0, 180], found 190",
        ],
    );
    assert_eq!(
        doc["errors"].as_array().map(Vec::len),
        Some(2),
        "95° lies within 7.5° of the 90° bin: {doc}"
    );
    let mut far = all;
    far.push([10.0, 3.9, 0.5, 3.2, 1.0]);
    run_bad(
        &samples_sheet(&far),
        &["heading_deg 3.9 is not within half the bin width"],
    );
    // parameters
    let mut s = template("capsize-risk");
    set_param(&mut s, "Capsize risk", "fit_min_points", Out::Number(4.5));
    run_bad(&s, &["'fit_min_points' must be an integer ≥ 3, found 4.5"]);
    let mut s = template("capsize-risk");
    set_param(
        &mut s,
        "Capsize risk",
        "capsize_angle_deg",
        Out::Number(190.0),
    );
    run_bad(&s, &["'capsize_angle_deg' must be a number in (0, 180)"]);
}

#[test]
fn csv_errors_are_line_numbered() {
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("cr.xlsx");
    save(&template("capsize-risk"), &wb);
    let csv = dir.path().join("s.csv");
    let mut rows = synthetic_samples(5, 2026);
    rows[2][4] = 200.0;
    write_csv(&csv, &rows);
    let mut text = std::fs::read_to_string(&csv).expect("read");
    text.push_str("10,90,9.5,12.4,abc\n");
    std::fs::write(&csv, &text).expect("write");
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--samples",
        csv.to_str().expect("utf8"),
        "-o",
        &format!("{}/out/", dir.path().display()),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("s.csv!E4: max_roll_deg must lie in [0, 180], found 200"),
        "{err}"
    );
    assert!(
        err.contains(&format!(
            "s.csv!E{}: max_roll_deg must be a number, found \"abc\"",
            rows.len() + 2
        )),
        "{err}"
    );
    assert!(!dir.path().join("out").join("cr.results.xlsx").exists());
    std::fs::write(&csv, "speed,heading\n1,2\n").expect("write");
    let (code, _, err) = run(&["check", wb.to_str().expect("utf8")]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--samples",
        csv.to_str().expect("utf8"),
        "-o",
        &format!("{}/out/", dir.path().display()),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("s.csv:1: the header must name the columns"),
        "{err}"
    );
}

#[test]
fn every_cell_simulated_needs_no_scaling() {
    let rows = synthetic_samples_at(3, 9, true);
    let doc = run_json(&samples_sheet(&rows));
    assert_eq!(doc["results"]["n_conditions_scaled"], 0);
}

#[cfg(unix)]
#[test]
fn an_endless_samples_file_is_refused_at_once() {
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("cr.xlsx");
    save(&template("capsize-risk"), &wb);
    let o = format!("{}/", dir.path().join("out").display());
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--samples",
        "/dev/zero",
        "-o",
        &o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("/dev/zero:1: cannot read the line: a line is longer than"),
        "{err}"
    );
    assert!(!dir.path().join("out").exists());
}

#[test]
fn a_folder_given_as_samples_is_named() {
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("cr.xlsx");
    save(&template("capsize-risk"), &wb);
    let (code, _, err) = run(&["check", wb.to_str().expect("utf8")]);
    assert_eq!(code, 0, "{err}");
    let o = format!("{}/", dir.path().join("out").display());
    let d = dir.path().to_str().expect("utf8");
    let (code, _, err) = run(&["run", wb.to_str().expect("utf8"), "--samples", d, "-o", &o]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is a directory, not a CSV file"), "{err}");
}
