//! The operability kind through the binary: the external RAO table (sheet and CSV) against the
//! closed form, formula criteria, and every rejection named in the issue.

mod common;

use common::*;
use seakeep::workbook::write::{CellOut, Fill, Out, SheetOut};
use seakeep::workbook::Book;
use serde_json::Value as J;
use std::io::Write;

/// Replaces the records below the list header whose column A reads `header` on `sheet`.
fn rows_below(sheets: &mut [SheetOut], sheet: &str, header: &str, rows: &[Vec<Out>]) {
    let h = key_row(sheets, sheet, header);
    let s = sheets.iter_mut().find(|s| s.name == sheet).expect("sheet");
    s.cells.retain(|(r, _, _)| *r <= h);
    for (i, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            s.put(
                h + 1 + i as u32,
                c as u16,
                CellOut::new(v.clone(), Fill::Input),
            );
        }
    }
}

fn t(s: &str) -> Out {
    Out::Text(s.into())
}
fn n(x: f64) -> Out {
    Out::Number(x)
}
fn b() -> Out {
    Out::Blank
}

/// The template with one speed and two headings (fast), and the criteria given.
fn small(criteria: &[Vec<Out>]) -> Vec<SheetOut> {
    let mut s = template("operability");
    rows_below(&mut s, "Speeds", "speed_kn", &[vec![n(17.0), n(1.0)]]);
    rows_below(
        &mut s,
        "Headings",
        "heading_deg",
        &[vec![n(90.0), n(0.5)], vec![n(180.0), n(0.5)]],
    );
    if !criteria.is_empty() {
        rows_below(&mut s, "Criteria", "mission", criteria);
    }
    s
}

fn crit(
    mission: &str,
    response: &str,
    location: Out,
    stat: &str,
    limit: Out,
    t_ref: Out,
) -> Vec<Out> {
    vec![t(mission), t(response), location, t(stat), limit, t_ref]
}

fn pct(doc: &J, k: &str) -> f64 {
    doc["results"][k]
        .as_f64()
        .unwrap_or_else(|| panic!("{k} in {}", doc["results"]))
}

/// A small closed-form RAO table (amplitude, lead phase) for 17 kn at 90° and 180°.
fn rao_rows(headings: &[f64], omegas: &[f64]) -> Vec<Vec<Out>> {
    let mut rows = Vec::new();
    for h in headings {
        for w in omegas {
            rows.push(vec![
                n(17.0),
                n(*h),
                n(*w),
                n(0.9),
                n(10.0),
                n(1.0),
                n(20.0),
                n(0.5),
                n(-80.0),
            ]);
        }
    }
    rows
}

/// Runs a worked example (with side files: (name, path)) and returns its JSON document.
fn run_example(name: &str, side: &[(&str, &std::path::Path)]) -> J {
    side.iter()
        .fold(
            seakeep::testing::Case::file(root().join("workbooks").join(name)),
            |c, (n, p)| c.side_file(*n, *p),
        )
        .json()
        .unwrap_or_else(|p| panic!("{p}"))
}

#[test]
fn the_external_table_of_closed_form_raos_gives_the_closed_form_operability() {
    let a = run_example("operability_frigate.xlsx", &[]);
    let b = run_example("operability_frigate_external_rao.xlsx", &[]);
    let keys = [
        "operability_transit_pct",
        "operability_helicopter_operations_pct",
        "operability_all_pct",
    ];
    for k in keys {
        let (x, y) = (pct(&a, k), pct(&b, k));
        assert!(
            (x - y).abs() <= 1e-6,
            "{k}: closed form {x} vs external {y}"
        );
        assert!(x > 10.0 && x < 100.0, "{k} = {x}");
    }
    // The log names the table and its reference point.
    let warnings = b["warnings"].to_string();
    assert!(!warnings.contains("above the last row"), "{warnings}");
}

/// Writes the RAO sheet of the external-RAO example as CSV, amplitudes multiplied by `scale`.
fn rao_csv(path: &std::path::Path, scale: f64) {
    let book =
        Book::open(&root().join("workbooks/operability_frigate_external_rao.xlsx")).expect("book");
    let sheet = book.sheet("RAO").expect("RAO sheet");
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("csv"));
    let mut header: Option<Vec<String>> = None;
    let last = sheet.last_row().expect("rows");
    for r in 0..=last {
        let cells: Vec<String> = (0..9)
            .map(|c| {
                let amp = header
                    .as_ref()
                    .is_some_and(|h| h[c as usize].contains("_amp_"));
                match sheet.get(r, c) {
                    Some(seakeep::workbook::Value::Number(x)) if amp => format!("{}", x * scale),
                    Some(seakeep::workbook::Value::Number(x)) => format!("{x}"),
                    Some(seakeep::workbook::Value::Text(s)) => s.clone(),
                    _ => String::new(),
                }
            })
            .collect();
        if cells[0] == "speed_kn" {
            header = Some(cells.clone());
        }
        if header.is_some() {
            writeln!(f, "{}", cells.join(",")).expect("write");
        }
    }
}

#[test]
fn the_rao_table_from_csv_gives_the_same_results_as_the_sheet() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("frigate_rao.csv");
    rao_csv(&csv, 1.0);
    let a = run_example("operability_frigate_external_rao.xlsx", &[]);
    let b = run_example(
        "operability_frigate_external_rao.xlsx",
        &[("rao", csv.as_path())],
    );
    assert_eq!(a["results"], b["results"]);
    assert_eq!(a["tables"]["limiting_hs"], b["tables"]["limiting_hs"]);
    // The same table as a decimal-comma locale exports it: `;` separators, `0,25`.
    let text = std::fs::read_to_string(&csv).expect("csv");
    let semi = dir.path().join("frigate_rao_semicolon.csv");
    std::fs::write(&semi, text.replace(',', ";").replace('.', ",")).expect("write");
    let d = run_example(
        "operability_frigate_external_rao.xlsx",
        &[("rao", semi.as_path())],
    );
    assert_eq!(a["results"], d["results"]);
    // The CSV replaces the sheet: doubled motions lower every mission's operability.
    let doubled = dir.path().join("doubled.csv");
    rao_csv(&doubled, 2.0);
    let c = run_example(
        "operability_frigate_external_rao.xlsx",
        &[("rao", doubled.as_path())],
    );
    let pct = |d: &J, k: &str| d["results"][k].as_f64().expect(k);
    for k in ["operability_transit_pct", "operability_all_pct"] {
        assert!(
            pct(&c, k) < pct(&a, k) - 1.0,
            "{k}: {} vs {}",
            pct(&c, k),
            pct(&a, k)
        );
    }
}

#[test]
fn a_formula_criterion_equals_the_same_limits_given_as_criteria() {
    let mut s = small(&[
        crit("native", "roll", b(), "rms", n(2.0), b()),
        crit(
            "native",
            "vertical_velocity",
            t("flight deck"),
            "rms",
            n(0.8),
            b(),
        ),
        crit("native", "msi", t("bridge"), "pct", n(15.0), b()),
        crit("formula", "helo_ok", b(), "formula", b(), b()),
        crit("peaks", "pitch", b(), "peak", n(3.0), n(1800.0)),
    ]);
    add_formulas(
        &mut s,
        &[
            (
                "helo_ok",
                "roll_rms <= 2 && vertical_velocity_rms_flight_deck <= 0.8 && msi_pct_bridge <= 15",
            ),
            (
                "native_minus_formula",
                "operability_native_pct - operability_formula_pct",
            ),
            ("unused_state", "2 * roll_rms"),
        ],
    );
    let doc = run_json(&s);
    let (a, f) = (
        pct(&doc, "operability_native_pct"),
        pct(&doc, "operability_formula_pct"),
    );
    assert!((a - f).abs() <= 1e-6, "native {a} vs formula {f}");
    assert!(a > 0.0 && a < 100.0, "{a}");
    // A global formula is a result; a per-sea-state formula that no criterion uses is not,
    // with a warning.
    assert!(pct(&doc, "native_minus_formula").abs() <= 1e-6);
    assert!(doc["results"].get("unused_state").is_none());
    assert!(
        doc["warnings"].to_string().contains("unused_state"),
        "{}",
        doc["warnings"]
    );
    // Every row of limiting_hs names its governing criterion or is unbounded.
    let rows = doc["tables"]["limiting_hs"]["rows"]
        .as_array()
        .expect("rows");
    assert!(rows
        .iter()
        .any(|r| r[5].as_str() == Some("formula helo_ok")));
    for r in rows {
        assert_eq!(r[4].is_null(), r[5].is_null(), "{r:?}");
    }
    // The polar table covers every mission (and all), speed and heading.
    let polar = doc["tables"]["operability_polar"]["rows"]
        .as_array()
        .expect("rows");
    assert_eq!(polar.len(), 4 * 2);
}

#[test]
fn a_criterion_that_never_binds_leaves_full_operability() {
    let doc = run_json(&small(&[crit("easy", "heave", b(), "rms", n(100.0), b())]));
    assert_eq!(pct(&doc, "operability_easy_pct"), 100.0);
    assert_eq!(pct(&doc, "operability_all_pct"), 100.0);
}

#[test]
fn external_rao_tables_are_checked() {
    let omegas = [0.2, 0.4, 0.8, 1.6];
    // A heading of Headings missing from the table.
    let mut s = small(&[]);
    rows_below(&mut s, "RAO", "speed_kn", &rao_rows(&[90.0], &omegas));
    run_bad(&s, &["RAO", "no rows for speed 17 kn and heading 180"]);
    // ω not increasing.
    let mut rows = rao_rows(&[90.0, 180.0], &omegas);
    rows.swap(1, 2);
    let mut s = small(&[]);
    rows_below(&mut s, "RAO", "speed_kn", &rows);
    run_bad(&s, &["RAO!C", "omega_rad_s must increase"]);
    // A phase column without its amplitude column.
    let mut s = small(&[]);
    let h = key_row(&s, "RAO", "speed_kn");
    let header = [
        "speed_kn",
        "heading_deg",
        "omega_rad_s",
        "heave_phase_deg",
        "roll_amp_deg_m",
        "pitch_amp_deg_m",
    ];
    for c in 0..9u16 {
        put(
            &mut s,
            "RAO",
            h,
            c,
            header.get(c as usize).map_or(b(), |x| t(x)),
        );
    }
    let rows: Vec<Vec<Out>> = [90.0, 180.0]
        .iter()
        .flat_map(|hd| {
            omegas
                .iter()
                .map(move |w| vec![n(17.0), n(*hd), n(*w), n(10.0), n(1.0), n(0.5)])
        })
        .collect();
    rows_below(&mut s, "RAO", "speed_kn", &rows);
    run_bad(
        &s,
        &[
            "RAO",
            "'heave_phase_deg' is given without its amplitude 'heave_amp_m_m'",
        ],
    );
    // Amplitudes only with a reference point off midship.
    let mut s = small(&[crit("t", "roll", b(), "rms", n(4.0), b())]);
    let rows: Vec<Vec<Out>> = rao_rows(&[90.0, 180.0], &omegas)
        .into_iter()
        .map(|mut r| {
            for c in [4, 6, 8] {
                r[c] = Out::Blank;
            }
            r
        })
        .collect();
    rows_below(&mut s, "RAO", "speed_kn", &rows);
    set_param(&mut s, "Operability", "rao_reference_x_m", n(10.0));
    run_bad(&s, &["RAO", "reference point must be midship"]);
    // Amplitudes only and a response that adds heave and pitch off midship.
    let mut s = small(&[crit("t", "vertical_acc", t("bridge"), "rms", n(0.2), b())]);
    rows_below(&mut s, "RAO", "speed_kn", &rows);
    run_bad(&s, &["Criteria!B", "needs the phases"]);
    // A CSV with text in a number cell is located by file and cell.
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("bad_rao.csv");
    std::fs::write(
        &csv,
        "speed_kn,heading_deg,omega_rad_s,heave_amp_m_m,roll_amp_deg_m,pitch_amp_deg_m\n17,90,0.2,1,1,1\n17,90,abc,1,1,1\n",
    )
    .expect("csv");
    let wb = dir.path().join("op.xlsx");
    save(&small(&[]), &wb);
    let o = format!("{}/out/", dir.path().display());
    let with_rao = || {
        let args = [
            "run",
            wb.to_str().expect("utf8"),
            "-o",
            &o,
            "--rao",
            csv.to_str().expect("utf8"),
        ];
        run(&args)
    };
    let (code, _, err) = with_rao();
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("bad_rao.csv!C3"), "{err}");
    let written = std::fs::read_dir(dir.path().join("out"))
        .map(|d| d.count())
        .unwrap_or(0);
    assert_eq!(written, 0, "no output may be written");
    // A CSV with its header only is an error, not a silent fall-back to the closed form.
    std::fs::write(
        &csv,
        "speed_kn,heading_deg,omega_rad_s,heave_amp_m_m,roll_amp_deg_m,pitch_amp_deg_m\n",
    )
    .expect("csv");
    let (code, _, err) = run(&["check", wb.to_str().expect("utf8")]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = with_rao();
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("bad_rao.csv: the RAO file has no rows"),
        "{err}"
    );
}

#[test]
fn criteria_rows_are_checked() {
    let cases: Vec<(Vec<Vec<Out>>, Vec<&str>)> = vec![
        (
            vec![crit("t", "rol", b(), "rms", n(4.0), b())],
            vec!["Criteria!B", "unknown response 'rol'", "roll"],
        ),
        (
            vec![crit("t", "vertical_acc", t("brdge"), "rms", n(0.2), b())],
            vec!["Criteria!C", "unknown location 'brdge'", "bridge"],
        ),
        (
            vec![crit("t", "vertical_acc", b(), "rms", n(0.2), b())],
            vec!["Criteria!C", "needs a location"],
        ),
        (
            vec![crit("t", "roll", t("bridge"), "rms", n(4.0), b())],
            vec!["Criteria!C", "roll takes no location"],
        ),
        (
            vec![crit("t", "roll", b(), "per_hour", n(4.0), b())],
            vec![
                "Criteria!D",
                "roll takes the statistic rms or significant or peak",
            ],
        ),
        (
            vec![crit("t", "roll", b(), "peak", n(4.0), b())],
            vec!["Criteria!F", "reference_period_s"],
        ),
        (
            vec![crit("t", "roll", b(), "rms", b(), b())],
            vec!["Criteria!E", "'limit' needs a value"],
        ),
        (
            vec![crit("t", "roll", b(), "rms", n(-1.0), b())],
            vec!["Criteria!E", "positive"],
        ),
        (
            vec![crit(
                "t",
                "deck_wetness",
                t("bridge"),
                "per_hour",
                n(10.0),
                b(),
            )],
            vec!["Criteria!C", "needs freeboard_m"],
        ),
        (
            vec![
                crit("Transit", "roll", b(), "rms", n(4.0), b()),
                crit("transit!", "pitch", b(), "rms", n(1.0), b()),
            ],
            vec!["Criteria!A", "both give the key operability_transit_pct"],
        ),
        (
            vec![crit("All", "roll", b(), "rms", n(4.0), b())],
            vec!["Criteria!A", "operability_all_pct"],
        ),
        (
            vec![crit("t", "no_such_formula", b(), "formula", b(), b())],
            vec!["Criteria!B", "not a formula"],
        ),
    ];
    for (rows, expect) in cases {
        run_bad(&small(&rows), &expect);
    }
    // A formula criterion with a limit, and one that gives a number.
    let mut s = small(&[crit("t", "f_num", b(), "formula", n(1.0), b())]);
    add_formulas(&mut s, &[("f_num", "roll_rms * 2")]);
    run_bad(&s, &["Criteria!E", "takes no limit"]);
    let mut s = small(&[crit("t", "f_num", b(), "formula", b(), b())]);
    add_formulas(&mut s, &[("f_num", "roll_rms * 2")]);
    run_bad(&s, &["must give true or false"]);
    // A formula criterion that uses a result of the criteria.
    let mut s = small(&[crit("t", "f_res", b(), "formula", b(), b())]);
    add_formulas(&mut s, &[("f_res", "operability_t_pct > 50")]);
    run_bad(&s, &["Criteria!B", "uses the result 'operability_t_pct'"]);
    // Unknown variable in a criterion formula, with the close names.
    let mut s = small(&[crit("t", "f_bad", b(), "formula", b(), b())]);
    add_formulas(&mut s, &[("f_bad", "roll_rsm < 3")]);
    run_bad(&s, &["Formulas!B", "unknown name 'roll_rsm'", "roll_rms"]);
}

#[test]
fn a_tp_scatter_gives_the_operability_of_the_equivalent_tz_scatter() {
    // The worked example's Tp scatter is the template's Tz scatter divided by the exact ratio.
    let a = run_example("operability_frigate.xlsx", &[]);
    let dir = tempfile::tempdir().expect("tmp");
    let p = dir.path().join("tz.xlsx");
    save(&template("operability"), &p);
    let o = format!("{}/", dir.path().display());
    let (code, out, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        &o,
        "--json",
        "-",
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let b: J = serde_json::from_str(&out).expect("json");
    for k in [
        "operability_transit_pct",
        "operability_helicopter_operations_pct",
        "operability_all_pct",
    ] {
        assert!(
            (pct(&a, k) - pct(&b, k)).abs() <= 1e-6,
            "{k}: {} vs {}",
            pct(&a, k),
            pct(&b, k)
        );
    }
}

#[test]
fn every_response_and_statistic_of_the_spec_runs_as_a_criterion() {
    let rows = vec![
        crit("a", "heave", b(), "significant", n(3.0), b()),
        crit("a", "pitch", b(), "peak", n(4.0), n(1800.0)),
        crit("a", "roll", b(), "rms", n(4.0), b()),
        crit("a", "vbm", b(), "peak", n(400.0), n(3600.0)),
        crit(
            "b",
            "vertical_motion",
            t("forecastle"),
            "significant",
            n(6.0),
            b(),
        ),
        crit(
            "b",
            "relative_motion",
            t("forecastle"),
            "peak",
            n(8.0),
            n(1800.0),
        ),
        crit(
            "b",
            "vertical_velocity",
            t("flight deck"),
            "rms",
            n(1.0),
            b(),
        ),
        crit("b", "vertical_acc", t("bridge"), "peak", n(0.6), n(1800.0)),
        crit("c", "longitudinal_acc", t("bridge"), "rms", n(0.05), b()),
        crit(
            "c",
            "transverse_acc",
            t("bridge"),
            "significant",
            n(0.2),
            b(),
        ),
        crit("c", "horizontal_acc", t("bridge"), "rms", n(0.1), b()),
        crit("c", "lfe", t("flight deck"), "rms", n(0.1), b()),
        crit("d", "slamming", t("bow keel"), "per_hour", n(20.0), b()),
        crit(
            "d",
            "deck_wetness",
            t("forecastle"),
            "per_hour",
            n(30.0),
            b(),
        ),
        crit("d", "emergence", t("bow keel"), "per_hour", n(60.0), b()),
        crit("d", "msi", t("bridge"), "pct", n(20.0), b()),
        crit("d", "mii", t("flight deck"), "per_hour", n(60.0), b()),
    ];
    let doc = run_json(&small(&rows));
    let mut all = 100.0f64;
    for m in ["a", "b", "c", "d"] {
        let x = pct(&doc, &format!("operability_{m}_pct"));
        assert!((0.0..=100.0).contains(&x), "{m}: {x}");
        all = all.min(x);
    }
    assert!(pct(&doc, "operability_all_pct") <= all + 1e-12);
    // Every criterion is listed, and several of them govern some cell.
    let listed = doc["tables"]["criteria_list"]["rows"]
        .as_array()
        .expect("rows")
        .len();
    assert_eq!(listed, rows.len());
    let governing: std::collections::BTreeSet<String> = doc["tables"]["limiting_hs"]["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .filter_map(|r| r[5].as_str().map(str::to_string))
        .collect();
    assert!(governing.len() >= 4, "{governing:?}");
}

#[test]
fn a_linear_limit_over_the_short_term_rms_at_one_metre_gives_the_limiting_hs() {
    // The short-term kind (uniform grid in ω, pointwise RAOs) and the operability kind (shared
    // log-frequency lattice, quadratic forms) are independent paths to the same σ.
    let mut st = template("short-term");
    for (k, v) in [
        ("lpp_m", n(124.5)),
        ("breadth_m", n(14.7)),
        ("draught_m", n(4.64)),
        ("block_coefficient", n(0.4684)),
        ("waterplane_coefficient", n(0.75)),
        ("gm_m", n(1.224)),
        ("kg_m", n(6.44)),
        ("roll_period_s", n(11.7)),
        ("roll_model", t("slope")),
        ("roll_added_damping_off", n(0.1)),
        ("roll_added_damping_on", n(0.3)),
        ("speed_kn", n(17.0)),
        ("heading_deg", n(90.0)),
        ("hs_m", n(1.0)),
        ("tz_s", n(8.5)),
        ("point_x_m", n(85.0)),
        ("point_y_m", n(0.0)),
        ("point_z_m", n(15.0)),
    ] {
        set_param(&mut st, "Short_term_stat", k, v);
    }
    let short = run_json(&st);
    let roll_rms = short["results"]["roll_rms_deg"].as_f64().expect("roll");
    let acc_rms = short["results"]["acc_vertical_rms_g"]
        .as_f64()
        .expect("acc");
    let op = run_json(&small(&[
        crit("roll", "roll", b(), "rms", n(4.0), b()),
        crit("acc", "vertical_acc", t("bridge"), "rms", n(0.2), b()),
    ]));
    let rows = op["tables"]["limiting_hs"]["rows"]
        .as_array()
        .expect("rows");
    let lim = |m: &str| {
        rows.iter()
            .find(|r| r[0] == m && r[1] == 17.0 && r[2] == 90.0 && r[3] == 8.5)
            .and_then(|r| r[4].as_f64())
            .unwrap_or_else(|| panic!("{m}"))
    };
    for (m, expect) in [("roll", 4.0 / roll_rms), ("acc", 0.2 / acc_rms)] {
        let got = lim(m);
        assert!(
            (got - expect).abs() <= 2e-3 * expect,
            "{m}: {got} vs {expect}"
        );
    }
}

#[test]
fn every_verdict_is_the_time_held_against_the_required_level() {
    // over the kind's worked examples: the verdict is the share of the time against the
    // required level (90 % when blank), whether it holds everywhere is said apart, and the
    // criterion is named in words with its unit
    for name in [
        "operability_frigate.xlsx",
        "operability_frigate_external_rao.xlsx",
    ] {
        let doc = run_example(name, &[]);
        let crits = doc["criteria"].as_array().expect("criteria");
        let (mut passes_not_everywhere, mut fails) = (0, 0);
        for c in crits {
            let share = c["share"].as_f64().expect("share");
            assert_eq!(c["required"].as_f64(), Some(0.9), "{name}: {c}");
            assert_eq!(c["pass"], J::Bool(share >= 0.9), "{name}: {c}");
            assert_eq!(c["holds_everywhere"], J::Bool(share >= 1.0), "{name}: {c}");
            let words = c["criterion"].as_str().expect("name");
            assert!(!words.contains('_'), "{name}: a raw key in '{words}'");
            assert!(
                words.ends_with(')') || words.contains(" per hour"),
                "{name}: no unit in '{words}'"
            );
            passes_not_everywhere += usize::from((0.9..1.0).contains(&share));
            fails += usize::from(share < 0.9);
        }
        assert!(
            passes_not_everywhere > 0 && fails > 0,
            "{name}: both kinds of verdict"
        );
        let (texts, _) = summary_texts(&root().join("workbooks").join(name));
        for h in ["required", "in every condition"] {
            assert!(texts.iter().any(|t| t == h), "{name}: Summary column '{h}'");
        }
    }
}

#[test]
fn a_criterions_required_operability_sets_its_verdict() {
    // roll RMS ≤ 4 deg holds part of the time: pass at 1 %, fail at 100 %
    let verdict = |required: Out| {
        let mut row = crit("t", "roll", b(), "rms", n(4.0), b());
        row.push(required);
        let doc = run_json(&small(&[row]));
        let c = doc["criteria"][0].clone();
        let share = c["share"].as_f64().expect("share");
        assert!(share > 0.01 && share < 1.0, "{c}");
        (
            c["pass"].as_bool(),
            c["required"].as_f64(),
            c["holds_everywhere"].as_bool(),
        )
    };
    assert_eq!(verdict(n(1.0)), (Some(true), Some(0.01), Some(false)));
    assert_eq!(verdict(n(100.0)), (Some(false), Some(1.0), Some(false)));
    assert_eq!(verdict(b()).1, Some(0.9), "blank: 90 %");
    for bad in [n(0.0), n(120.0), t("most")] {
        let mut row = crit("t", "roll", b(), "rms", n(4.0), b());
        row.push(bad);
        run_bad(&small(&[row]), &["Criteria!G", "required_operability_pct"]);
    }
}
