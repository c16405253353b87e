//! The command line end to end: bad input (exit 2, located messages, nothing written, input
//! untouched), output paths, JSON, plugin formulas through a workbook, templates.

mod common;

use common::*;
use seakeep::workbook::write::{CellOut, Fill, Out};
use seakeep::workbook::{Book, Value};
use serde_json::json;
use std::path::Path;

struct Case {
    dir: tempfile::TempDir,
}

impl Case {
    fn new() -> Self {
        Self {
            dir: tempfile::tempdir().expect("tempdir"),
        }
    }
    fn path(&self, name: &str) -> std::path::PathBuf {
        self.dir.path().join(name)
    }
    fn out_dir(&self) -> std::path::PathBuf {
        self.dir.path().join("out")
    }
}

/// Runs a bad input: exit 2, every expected fragment in stderr, errors located in the JSON,
/// no output workbook, input byte-identical.
fn assert_bad(case: &Case, input: &Path, extra: &[&str], expect: &[&str]) -> serde_json::Value {
    let before = std::fs::read(input).expect("input exists");
    let json = case.path("errors.json");
    let out = format!("{}/", case.out_dir().display());
    let mut args = vec![
        "run",
        input.to_str().expect("utf8"),
        "-o",
        &out,
        "--json",
        json.to_str().expect("utf8"),
    ];
    args.extend_from_slice(extra);
    let (code, stdout, stderr) = run(&args);
    assert_eq!(code, 2, "exit code; stderr:\n{stderr}");
    assert!(stdout.is_empty(), "stdout must stay empty: {stdout}");
    for e in expect {
        assert!(stderr.contains(e), "stderr lacks {e:?}:\n{stderr}");
    }
    let written: Vec<_> = std::fs::read_dir(case.out_dir())
        .map(|d| d.filter_map(Result::ok).map(|e| e.path()).collect())
        .unwrap_or_default();
    assert!(written.is_empty(), "no output may be written: {written:?}");
    assert_eq!(
        std::fs::read(input).expect("input"),
        before,
        "input changed"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    assert_eq!(doc["ok"], false);
    assert!(doc.get("results").is_none() && doc.get("tables").is_none());
    assert!(!doc["errors"].as_array().expect("errors").is_empty());
    doc
}

fn bad_param(key: &str, value: Out, expect: &[&str]) {
    let case = Case::new();
    let mut s = template("short-term");
    set_param(&mut s, "Short_term_stat", key, value);
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(&case, &p, &[], expect);
    let e = &doc["errors"][0];
    assert_eq!(e["sheet"], "Short_term_stat");
    assert_eq!(e["key"], key);
    assert!(
        e["cell"].as_str().is_some_and(|c| c.starts_with('C')),
        "{e}"
    );
}

#[test]
fn text_in_a_number_cell() {
    let case = Case::new();
    let mut s = template("short-term");
    set_param(&mut s, "Short_term_stat", "lpp_m", Out::Text("abc".into()));
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let row = key_row(&s, "Short_term_stat", "lpp_m") + 1;
    let want = format!(
        "Short_term_stat!C{row}: 'lpp_m' must be a positive number (metres), found \"abc\""
    );
    assert_bad(&case, &p, &[], &[&want]);
}

#[test]
fn number_stored_as_text() {
    bad_param(
        "breadth_m",
        Out::Text("17.1".into()),
        &["'breadth_m'", "number stored as text"],
    );
}

#[test]
fn negative_hs() {
    bad_param(
        "hs_m",
        Out::Number(-2.0),
        &["'hs_m' must be a positive number (metres), found -2"],
    );
}

#[test]
fn heading_as_text() {
    bad_param(
        "heading_deg",
        Out::Text("head seas".into()),
        &["'heading_deg' must be a number (degrees), found \"head seas\""],
    );
}

#[test]
fn switch_and_enumeration_words() {
    bad_param(
        "active_stabilisation",
        Out::Text("maybe".into()),
        &["'active_stabilisation' must be yes or no"],
    );
    bad_param(
        "roll_model",
        Out::Text("linear".into()),
        &["'roll_model' must be one of full, slope"],
    );
}

#[test]
fn range_checks_from_the_model() {
    bad_param("roll_split", Out::Number(0.9), &["'roll_split'", "C_WP"]);
    bad_param(
        "roll_added_damping_off",
        Out::Number(0.001),
        &["'roll_added_damping_off'"],
    );
}

#[test]
fn missing_required_key() {
    let case = Case::new();
    let mut s = template("short-term");
    remove_param(&mut s, "Short_term_stat", "hs_m");
    remove_param(&mut s, "Short_term_stat", "gm_m");
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(
        &case,
        &p,
        &[],
        &[
            "Short_term_stat: the required key 'hs_m'",
            "the required key 'gm_m'",
        ],
    );
    assert_eq!(
        doc["errors"].as_array().map(Vec::len),
        Some(2),
        "all problems at once"
    );
}

#[test]
fn unknown_key_suggests_the_close_one() {
    let case = Case::new();
    let mut s = template("short-term");
    let row = key_row(&s, "Short_term_stat", "operator_cg_height_m") + 1;
    put(&mut s, "Short_term_stat", row, 0, Out::Text("hs_mm".into()));
    put(&mut s, "Short_term_stat", row, 2, Out::Number(1.0));
    let p = case.path("bad.xlsx");
    save(&s, &p);
    assert_bad(
        &case,
        &p,
        &[],
        &[&format!(
            "Short_term_stat!A{}: unknown key 'hs_mm'; did you mean hs_m",
            row + 1
        )],
    );
}

#[test]
fn duplicate_key_names_both_cells() {
    let case = Case::new();
    let mut s = template("short-term");
    let first = key_row(&s, "Short_term_stat", "tz_s") + 1;
    let row = key_row(&s, "Short_term_stat", "operator_cg_height_m") + 1;
    put(&mut s, "Short_term_stat", row, 0, Out::Text("tz_s".into()));
    put(&mut s, "Short_term_stat", row, 2, Out::Number(7.0));
    let p = case.path("bad.xlsx");
    save(&s, &p);
    assert_bad(
        &case,
        &p,
        &[],
        &[&format!(
            "appears twice: here and at Short_term_stat!A{first}"
        )],
    );
}

#[test]
fn missing_signature_sheet() {
    let case = Case::new();
    let mut s = template("short-term");
    s[0].name = "Short term".into();
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(&case, &p, &[], &["no signature sheet", "'Short term'"]);
    assert_eq!(doc["kind"], serde_json::Value::Null);
}

#[test]
fn formula_cell_without_cached_value() {
    let case = Case::new();
    let s = template("short-term");
    let row = key_row(&s, "Short_term_stat", "lpp_m");
    let p = case.path("bad.xlsx");
    save_with_uncached_formula(&s, &p, ("Short_term_stat", row, 2), "40+48");
    assert_bad(
        &case,
        &p,
        &[],
        &[&format!("Short_term_stat!C{}", row + 1), "recalculate"],
    );
}

#[test]
fn corrupt_xlsx() {
    let case = Case::new();
    let p = case.path("corrupt.xlsx");
    std::fs::write(&p, b"PK\x03\x04 this is not really a zip archive").expect("write");
    let doc = assert_bad(&case, &p, &[], &["not a readable workbook"]);
    assert_eq!(doc["errors"][0]["sheet"], serde_json::Value::Null);
}

#[test]
fn a_directory_as_the_workbook() {
    let case = Case::new();
    let p = case.path("folder.xlsx");
    std::fs::create_dir(&p).expect("mkdir");
    let out = format!("{}/", case.out_dir().display());
    let (code, _, err) = run(&["run", p.to_str().expect("utf8"), "-o", &out]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("folder.xlsx is a folder with no inputs"),
        "{err}"
    );
    assert!(!case.out_dir().exists());
}

#[test]
fn empty_file() {
    let case = Case::new();
    let p = case.path("empty.xlsx");
    std::fs::write(&p, b"").expect("write");
    assert_bad(&case, &p, &[], &["empty file"]);
}

#[test]
fn missing_file() {
    let case = Case::new();
    let p = case.path("nothing.xlsx");
    let (code, _, err) = run(&["run", p.to_str().expect("utf8")]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read"), "{err}");
}

#[test]
fn plugin_formula_cycle() {
    let case = Case::new();
    let mut s = template("short-term");
    add_formulas(
        &mut s,
        &[
            ("a_margin", "b_margin + 1"),
            ("b_margin", "c_margin * 2"),
            ("c_margin", "a_margin - roll_max_deg"),
        ],
    );
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(
        &case,
        &p,
        &[],
        &["Formulas!B", "cycle", "a_margin", "b_margin", "c_margin"],
    );
    assert_eq!(doc["errors"][0]["sheet"], "Formulas");
}

#[test]
fn unknown_variable_in_a_formula() {
    let case = Case::new();
    let mut s = template("short-term");
    add_formulas(&mut s, &[("margin_deg", "25 - roll_maxx_deg")]);
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(
        &case,
        &p,
        &[],
        &["formula 'margin_deg' uses the unknown name 'roll_maxx_deg'; did you mean roll_max_deg"],
    );
    assert_eq!(doc["errors"][0]["key"], "margin_deg");
}

#[test]
fn output_path_equal_to_input() {
    let case = Case::new();
    let p = case.path("same.xlsx");
    save(&template("short-term"), &p);
    let before = std::fs::read(&p).expect("read");
    let (code, _, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        p.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is the same file as the input"), "{err}");
    assert_eq!(std::fs::read(&p).expect("read"), before);
    // also through another spelling of the same path
    let other = format!("{}/./same.xlsx", case.dir.path().display());
    let (code, _, _) = run(&["run", p.to_str().expect("utf8"), "-o", &other]);
    assert_eq!(code, 2);
}

#[test]
fn locations_problems_are_all_reported() {
    let case = Case::new();
    let mut s = template("short-term");
    let first = key_row(&s, "Locations", "bridge");
    put(
        &mut s,
        "Locations",
        first + 1,
        0,
        Out::Text("bridge".into()),
    );
    put(&mut s, "Locations", first + 2, 3, Out::Text("high".into()));
    put(
        &mut s,
        "Locations",
        first - 1,
        6,
        Out::Text("colour".into()),
    );
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let doc = assert_bad(
        &case,
        &p,
        &[],
        &[
            "duplicate record 'bridge'",
            "'z_m' must be a number",
            "unknown column 'colour'",
        ],
    );
    assert!(doc["errors"].as_array().expect("errors").len() >= 3);
}

#[test]
fn inconsistent_displacement_and_block_coefficient() {
    let case = Case::new();
    let mut s = template("short-term");
    set_param(
        &mut s,
        "Short_term_stat",
        "displacement_t",
        Out::Number(3000.0),
    );
    let p = case.path("bad.xlsx");
    save(&s, &p);
    let cb = key_row(&s, "Short_term_stat", "block_coefficient") + 1;
    let d = key_row(&s, "Short_term_stat", "displacement_t") + 1;
    assert_bad(&case, &p, &[], &[&format!("Short_term_stat!C{cb}: block_coefficient 0.4 and displacement_t 3000 at Short_term_stat!C{d}"), "differ by more than 2 %"]);
}

#[test]
fn rao_flag_on_the_wrong_kind() {
    let case = Case::new();
    let p = case.path("st.xlsx");
    save(&template("short-term"), &p);
    assert_bad(
        &case,
        &p,
        &["--rao", "x.csv"],
        &["--rao applies to the operability kind"],
    );
}

#[test]
fn every_template_runs_and_output_paths_follow_the_rules() {
    let case = Case::new();
    let t = case.path("short-term.xlsx");
    let (code, _, err) = run(&["template", "short-term", "-o", t.to_str().expect("utf8")]);
    assert_eq!(code, 0, "{err}");
    // default output beside the input
    let (code, out, err) = run(&["run", t.to_str().expect("utf8")]);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_empty());
    assert!(case.path("short-term.results.xlsx").is_file());
    // a new directory given with a trailing slash is created
    let d = format!("{}/new/dir/", case.dir.path().display());
    let (code, _, err) = run(&["run", t.to_str().expect("utf8"), "-o", &d, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "--quiet: {err}");
    assert!(case.path("new/dir/short-term.results.xlsx").is_file());
    // an explicit file; not .xlsx is refused
    let f = case.path("x.xlsx");
    assert_eq!(
        run(&[
            "run",
            t.to_str().expect("utf8"),
            "-o",
            f.to_str().expect("utf8")
        ])
        .0,
        0
    );
    assert!(f.is_file());
    assert_eq!(
        run(&[
            "run",
            t.to_str().expect("utf8"),
            "-o",
            case.path("x.csv").to_str().expect("utf8")
        ])
        .0,
        2
    );
    // unknown and unimplemented kinds
    assert_eq!(run(&["template", "weather"]).0, 2);
    // no temporary files left behind
    let leftovers: Vec<_> = std::fs::read_dir(case.dir.path())
        .expect("dir")
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn check_validates_without_writing() {
    let case = Case::new();
    let p = case.path("st.xlsx");
    save(&template("short-term"), &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json on stdout");
    assert_eq!(doc["ok"], true);
    assert_eq!(doc["kind"], "short-term");
    assert!(!case.path("st.results.xlsx").exists());
}

#[test]
fn plugin_formulas_in_json_and_workbook() {
    let case = Case::new();
    let mut s = template("short-term");
    // rows in reverse dependency order
    add_formulas(
        &mut s,
        &[
            ("double_margin", "2 * roll_margin_deg"),
            ("roll_margin_deg", "25.0 - roll_max_deg"),
            ("half", "1/2"),
            ("comfort_ok", "msi_pct < 10 && acc_vertical_rms_g < 0.05"),
            ("stabilised", "active_stabilisation"),
            ("speed_ms", "speed_kn * 1852 / 3600"),
        ],
    );
    let p = case.path("f.xlsx");
    save(&s, &p);
    let out = case.path("f.results.xlsx");
    let (code, json, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--json",
        "-",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&json).expect("json");
    let r = &doc["results"];
    let roll = r["roll_max_deg"].as_f64().expect("roll");
    assert_eq!(r["half"], 0.5);
    assert!((r["roll_margin_deg"].as_f64().expect("m") - (25.0 - roll)).abs() < 1e-12);
    assert!((r["double_margin"].as_f64().expect("d") - 2.0 * (25.0 - roll)).abs() < 1e-12);
    assert_eq!(r["comfort_ok"], false);
    assert_eq!(r["stabilised"], false);
    assert!((r["speed_ms"].as_f64().expect("v") - 38.0 * 1852.0 / 3600.0).abs() < 1e-12);
    // formulas come after every result key, in evaluation order
    let keys: Vec<&String> = r.as_object().expect("obj").keys().collect();
    assert_eq!(keys.last().map(|k| k.as_str()), Some("speed_ms"));
    assert_eq!(keys[keys.len() - 7].as_str(), "mii_per_minute");
    // and in the Results sheet
    let book = Book::open(&out).expect("result workbook");
    let results = book.sheet("Results").expect("Results sheet");
    let find = |key: &str| {
        results
            .cells()
            .find(|(_, v)| **v == Value::Text(key.into()))
            .map(|((r, _), _)| *r)
            .and_then(|r| results.get(r, 2).cloned())
    };
    assert_eq!(find("half"), Some(Value::Number(0.5)));
    // a boolean reads no in the workbook (false in the JSON)
    assert_eq!(find("comfort_ok"), Some(Value::Text("no".into())));
    // the echoed Formulas sheet keeps the expressions
    let f = book.sheet("Formulas").expect("Formulas echoed");
    assert!(f
        .cells()
        .any(|(_, v)| *v == Value::Text("25.0 - roll_max_deg".into())));
}

#[test]
fn models_listing() {
    let (code, out, _) = run(&["models", "--json"]);
    assert_eq!(code, 0);
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(doc["models"]
        .as_array()
        .expect("models")
        .iter()
        .any(|m| m["id"] == "cfe-roll"));
    assert!(doc["functions"]
        .as_array()
        .expect("f")
        .iter()
        .any(|f| f["function"] == "norm_cdf(x)"));
    let (code, out, _) = run(&["models"]);
    assert_eq!(code, 0);
    assert!(out.contains("short-term") && out.contains("norm_cdf"));
}

#[test]
fn validity_warnings_reach_the_console_the_log_and_the_json() {
    let case = Case::new();
    let mut s = template("short-term");
    // an 88 m ship at 50 kn: Fn = 25.72 / √(9.81 · 88) = 0.875
    set_param(&mut s, "Short_term_stat", "speed_kn", Out::Number(50.0));
    let p = case.path("fast.xlsx");
    save(&s, &p);
    let json = case.path("fast.json");
    let out = case.path("fast.results.xlsx");
    let (code, _, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{err}");
    let needle = "Froude number Fn 0.875 at 50 kn lies outside [0, 0.4]";
    assert!(err.contains(needle), "{err}");
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    let n = doc["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter(|w| w.as_str().is_some_and(|w| w.contains(needle)))
        .count();
    assert_eq!(n, 1, "once per run");
    let book = Book::open(&out).expect("result");
    let log = book.sheet("Log").expect("Log");
    assert!(log
        .cells()
        .any(|(_, v)| matches!(v, Value::Text(t) if t.contains(needle))));
}

#[test]
fn a_deeply_nested_formula_is_an_input_error_not_a_crash() {
    let mut s = template("short-term");
    let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    let minus = format!("{}roll_max_deg", "-".repeat(10_000));
    add_formulas(
        &mut s,
        &[("deep", deep.as_str()), ("minus", minus.as_str())],
    );
    let case = Case::new();
    let p = case.path("deep.xlsx");
    save(&s, &p);
    assert_bad(
        &case,
        &p,
        &[],
        &[
            "formula 'deep': parentheses are nested 10000 deep; at most 100 levels are accepted",
            "formula 'minus': 10000 prefix operators in a row",
        ],
    );
}

#[test]
fn absurd_physical_inputs_are_refused_with_their_range() {
    let cases: [(&str, f64, &str); 4] = [
        (
            "speed_kn",
            1e308,
            "'speed_kn' = 1e308 kn lies outside the plausible range [0, 80] kn",
        ),
        (
            "hs_m",
            1e200,
            "'hs_m' = 1e200 m lies outside the plausible range [0, 30] m",
        ),
        (
            "tz_s",
            1e-300,
            "'tz_s' = 1e-300 s lies outside the plausible range [1, 30] s",
        ),
        (
            "lpp_m",
            1e308,
            "'lpp_m' = 1e308 m lies outside the plausible range [1, 500] m",
        ),
    ];
    for (key, value, want) in cases {
        bad_param(key, Out::Number(value), &[want]);
    }
}

#[test]
fn a_misspelt_optional_sheet_is_warned_about() {
    let case = Case::new();
    let mut s = template("short-term");
    add_formulas(&mut s, &[("margin_deg", "25 - roll_max_deg")]);
    for sheet in s.iter_mut().filter(|x| x.name == "Formulas") {
        sheet.name = "Formulás".into();
    }
    let p = case.path("typo.xlsx");
    save(&s, &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("the sheet 'Formulás' is not read: did you mean 'Formulas'?"),
        "{err}"
    );
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(doc["results"].get("margin_deg").is_none());
    assert!(doc["warnings"].to_string().contains("Formulás"));
    // beside the template's own (empty) Formulas sheet it is still not read, and still warned
    let mut s = template("short-term");
    let mut mine = s
        .iter()
        .find(|x| x.name == "Formulas")
        .expect("Formulas")
        .clone();
    mine.name = "Formulás".into();
    s.push(mine);
    add_formulas(&mut s, &[]);
    let sheet = s.iter_mut().find(|x| x.name == "Formulás").expect("mine");
    let header = sheet
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("Name".into()))
        .map(|(r, _, _)| *r)
        .expect("header");
    sheet.put(header + 1, 0, CellOut::new("margin_deg", Fill::Input));
    sheet.put(
        header + 1,
        1,
        CellOut::new("25 - roll_max_deg", Fill::Input),
    );
    let p = case.path("both.xlsx");
    save(&s, &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(doc["results"].get("margin_deg").is_none());
    assert!(
        err.contains("the sheet 'Formulás' is not read: the kind reads 'Formulas', which is also in the workbook"),
        "{err}"
    );
}

#[test]
fn a_stray_cell_at_the_corner_of_the_grid_costs_nothing() {
    // XFD1048576, the last cell of an Excel sheet: reading the sheet's used range as a grid
    // would need 17 billion cells. Streamed, it is one more note and the run succeeds.
    let case = Case::new();
    let mut s = template("short-term");
    put(
        &mut s,
        "Short_term_stat",
        1_048_575,
        16_383,
        Out::Text("stray note".into()),
    );
    let p = case.path("stray.xlsx");
    save(&s, &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(doc["ok"], true);
}

#[test]
fn a_steep_45_by_45_scatter_runs_and_its_warning_stays_one_line() {
    // Hs 0.5–22.5 m against Tz 1–14.2 s: 1107 of the 2025 cells are steeper than waves can
    // be. The runs still work (or name what is missing); the warning names a few cells.
    use seakeep::workbook::write::{CellOut, Fill};
    for (kind, code_expected, expect) in [
        ("availability", 0, "1107 scatter cells with probability are steeper than the Buckley limit 0.049: (Hs 0.5, Tz 1), (Hs 0.5, Tz 1.3), (Hs 0.5, Tz 1.6), (Hs 1, Tz 1),"),
        ("long-term-vbm", 2, "Operational profile: no band covers the scatter rows Hs = 17.5, 18,"),
        ("operability", 0, "is valid (5 results)"),
    ] {
        let mut s = template(kind);
        let corner = corner_row(&s, "Scatter diag.");
        let sheet = s
            .iter_mut()
            .find(|x| x.name == "Scatter diag.")
            .expect("scatter");
        sheet.cells.retain(|(r, _, _)| *r < corner);
        sheet.put(corner, 0, CellOut::new("Hs \\ Tz", Fill::Guidance));
        let g = |v: f64| CellOut::new(v, Fill::Input);
        for j in 0..45u16 {
            sheet.put(corner, 1 + j, g(1.0 + 0.3 * f64::from(j)));
        }
        for i in 0..45u32 {
            sheet.put(corner + 1 + i, 0, g(0.5 * f64::from(i + 1)));
            for j in 0..45u16 {
                sheet.put(corner + 1 + i, 1 + j, g(1.0 / 2025.0));
            }
        }
        let case = Case::new();
        let p = case.path("steep.xlsx");
        save(&s, &p);
        let (code, _, err) = run(&["check", p.to_str().expect("utf8")]);
        assert_eq!(code, code_expected, "{kind}: {err}");
        assert!(err.contains(expect), "{kind}: {err}");
        if kind == "availability" {
            assert!(err.contains(" and 1087 more"), "{err}");
        }
        assert!(err.lines().all(|l| l.len() < 600), "{kind}: a very long line\n{err}");
    }
}

#[test]
fn long_operator_chains_evaluate_without_deep_recursion() {
    // Up to 10 000 operands in one expression (at most 30 000 characters, under Excel's 32 767):
    // the parser and the evaluator must neither overflow the stack nor go quadratic.
    let n = 10_000;
    let cases = [
        ("sum_ones", vec!["1"; n].join("+"), json!(10_000.0)),
        ("power_tower", vec!["1"; n].join("^"), json!(1.0)),
        ("negated_powers", vec!["1"; n].join("^-"), json!(1.0)),
        // 9 999 sign changes
        ("negated_products", vec!["1"; n].join("*-"), json!(-1.0)),
        ("all_true", vec!["true"; n / 2].join("&&"), json!(true)),
    ];
    let case = Case::new();
    let mut s = template("short-term");
    let rows: Vec<(&str, &str)> = cases.iter().map(|(k, e, _)| (*k, e.as_str())).collect();
    add_formulas(&mut s, &rows);
    let p = case.path("chains.xlsx");
    save(&s, &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    for (k, _, want) in &cases {
        assert_eq!(&doc["results"][*k], want, "{k}");
    }
    // and in a design variant, evaluated on a worker thread of the pool (given a main
    // thread's stack by the CLI)
    let header = key_row(&s, "Variants", "variant");
    put(&mut s, "Variants", header + 1, 0, Out::Text("v1".into()));
    put(&mut s, "Variants", header + 1, 1, Out::Text("lpp_m".into()));
    put(&mut s, "Variants", header + 1, 2, Out::Number(90.0));
    let p = case.path("chains_variant.xlsx");
    save(&s, &p);
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    let rows = doc["tables"]["variants"]["rows"]
        .as_array()
        .expect("variants table");
    let row = rows
        .iter()
        .find(|r| r[0] == "power_tower")
        .expect("the formula in the variant");
    assert_eq!(row[2], json!(1.0));
}

#[test]
fn formula_argument_errors_are_in_plain_words() {
    for (e, want) in [
        ("pi(1, 2, 3)", "pi takes no argument, found 3"),
        ("sqrt(1, 2)", "sqrt takes 1 argument, found 2"),
        ("max()", "max takes at least 1 argument, found 0"),
        ("if(true, 1)", "if takes 3 arguments, found 2"),
        (
            "sqrt(true)",
            "a number was expected, found the boolean true",
        ),
        (
            "max(1, true)",
            "a number was expected, found the boolean true",
        ),
        (
            "if(2, 1, 0)",
            "a boolean (true or false) was expected, found the number 2",
        ),
    ] {
        let case = Case::new();
        let mut s = template("short-term");
        add_formulas(&mut s, &[("f", e)]);
        let p = case.path("f.xlsx");
        save(&s, &p);
        let (code, _, err) = run(&["check", p.to_str().expect("utf8")]);
        assert_eq!(code, 2, "{e}: {err}");
        assert!(
            err.contains("formula 'f'") && err.contains(want),
            "{e}: {err}"
        );
        assert!(
            !err.contains("Value::"),
            "{e}: evalexpr's words leak: {err}"
        );
    }
}

#[test]
fn a_formula_at_excels_length_limit_runs_and_its_echo_is_shortened_with_a_warning() {
    let case = Case::new();
    let mut s = template("short-term");
    let e = vec!["1"; 16_384].join("+");
    assert_eq!(e.len(), 32_767);
    add_formulas(&mut s, &[("many_ones", &e)]);
    let p = case.path("long.xlsx");
    save(&s, &p);
    let out = case.path("long.results.xlsx");
    let (code, json, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--json",
        "-",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("was shortened to Excel's cell limit"), "{err}");
    let doc: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(doc["results"]["many_ones"], 16_384.0);
    assert!(doc["warnings"].to_string().contains("shortened"));
    let book = Book::open(&out).expect("result workbook");
    let log = book.sheet("Log").expect("Log");
    let logged = log
        .cells()
        .any(|(_, v)| matches!(v, Value::Text(t) if t.contains("was shortened")));
    assert!(logged, "the Log names the shortened cell");
}

#[test]
fn check_takes_the_side_files_and_quiet() {
    let case = Case::new();
    let p = case.path("op.xlsx");
    save(&template("operability"), &p);
    let rao = case.path("rao.csv");
    std::fs::write(
        &rao,
        "speed_kn,heading_deg,omega_rad_s,heave_amp_m_m\n10,0,abc,1\n",
    )
    .expect("write");
    // the side file is read by check as by run: its error is located in it
    let (code, _, err) = run(&[
        "check",
        p.to_str().expect("utf8"),
        "--rao",
        rao.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("rao.csv!C2"), "{err}");
    // a valid workbook with warnings: --quiet prints nothing, the JSON keeps the warnings
    let (code, out, err) = run(&["check", p.to_str().expect("utf8"), "--quiet", "--json", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "--quiet prints nothing on success: {err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(!doc["warnings"].as_array().expect("warnings").is_empty());
    let (_, _, loud) = run(&["check", p.to_str().expect("utf8")]);
    assert!(
        loud.contains("warning:") && loud.contains("is valid"),
        "{loud}"
    );
}
