//! The result workbook as an engineer opens it: the Summary first and active, every number
//! formatted for what it is, the print setup, and the JSON's units and expected values. Run
//! over every worked example.

mod common;

use seakeep::kinds;
use seakeep::testing::Case;
use seakeep::workbook::write::{Out, SheetOut};
use seakeep::workbook::Book;
use std::io::Read;
use std::path::Path;

use common::examples;

/// The whole output of a worked example, in process.
fn run_example(path: &Path) -> kinds::RunOutput {
    Case::file(path).run().expect("runs").output().clone()
}

/// The result sheets of a worked example, in process.
fn result_sheets(path: &Path) -> Vec<SheetOut> {
    run_example(path).workbook
}

/// The value as a number format shows it (Excel's rounding), for the formats seakeep uses.
fn shown(x: f64, f: &str) -> f64 {
    if let Some(f) = f.strip_suffix('%') {
        return shown(100.0 * x, f) / 100.0;
    }
    if let Some(mantissa) = f.split('E').next().filter(|_| f.contains('E')) {
        let d = mantissa.split('.').nth(1).map_or(0, str::len) as i32;
        let e = x.abs().log10().floor();
        let scale = 10f64.powi(d);
        return (x / 10f64.powf(e) * scale).round() / scale * 10f64.powf(e);
    }
    let d = f
        .split('.')
        .nth(1)
        .map_or(0, |t| t.chars().filter(|c| matches!(c, '0' | '#')).count()) as i32;
    (x * 10f64.powi(d)).round() / 10f64.powi(d)
}

#[test]
fn no_number_of_any_worked_example_is_hidden_by_its_format() {
    let mut checked = 0;
    let mut bad = Vec::new();
    for path in examples() {
        for s in result_sheets(&path) {
            for (r, c, cell) in &s.cells {
                let (Out::Number(x), Some(f)) = (&cell.value, cell.num_format) else {
                    continue;
                };
                if *x == 0.0 {
                    continue;
                }
                checked += 1;
                // at least two significant figures: within 5 % of the value
                let rel = ((shown(*x, f) - x) / x).abs();
                if rel > 0.05 && bad.len() < 20 {
                    bad.push(format!(
                        "{}: {}!R{}C{}: {x} shows as {} in {f}",
                        path.display(),
                        s.name,
                        r + 1,
                        c + 1,
                        shown(*x, f)
                    ));
                }
            }
        }
    }
    assert!(checked > 10_000, "only {checked} numeric cells checked");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn the_summary_is_first_and_states_the_condition_and_the_headline_results() {
    for path in examples() {
        let sheets = result_sheets(&path);
        let names: Vec<&str> = sheets.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names[0], "Summary", "{}: {names:?}", path.display());
        assert_eq!(names[1], "Results", "{}: {names:?}", path.display());
        assert_eq!(names.last(), Some(&"Log"));
        assert!(sheets[0].active && sheets.iter().skip(1).all(|s| !s.active));
        let texts: Vec<&str> = sheets[0]
            .cells
            .iter()
            .filter_map(|(_, _, c)| match &c.value {
                Out::Text(t) => Some(t.as_str()),
                _ => None,
            })
            .collect();
        for want in [
            "Condition",
            "Headline results",
            "Warnings",
            "Where to look next",
        ] {
            assert!(texts.contains(&want), "{}: no '{want}'", path.display());
        }
        // every sheet of the workbook is named in the guide
        for n in names.iter().skip(1) {
            assert!(texts.contains(n), "{}: the guide lacks {n}", path.display());
        }
        // the input echoes come after the result tables
        let results_at = names.iter().position(|n| *n == "Results").unwrap_or(0);
        let signature = sheets
            .iter()
            .position(|s| kinds::KINDS.iter().any(|k| k.info().signature == s.name))
            .expect("the signature sheet is echoed");
        assert!(signature > results_at + 1, "{}: {names:?}", path.display());
    }
}

/// The format of the Results value of `key`.
fn result_format(sheets: &[SheetOut], key: &str) -> Option<&'static str> {
    let s = sheets.iter().find(|s| s.name == "Results")?;
    let row = s
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(key.into()))
        .map(|(r, _, _)| *r)?;
    s.cells
        .iter()
        .find(|(r, c, _)| *r == row && *c == 2)
        .and_then(|(_, _, cell)| cell.num_format)
}

#[test]
fn results_are_formatted_per_quantity() {
    let root = common::root().join("workbooks");
    let capsize = result_sheets(&root.join("capsize_risk_frigate.xlsx"));
    assert_eq!(
        result_format(&capsize, "capsize_probability_exposure"),
        Some("0.00E+00")
    );
    assert_eq!(result_format(&capsize, "n_conditions_fitted"), Some("0"));
    let availability = result_sheets(&root.join("availability_fast_ferry.xlsx"));
    assert_eq!(
        result_format(&availability, "through_life_cost_eur"),
        Some("#,##0")
    );
    assert_eq!(result_format(&availability, "n_conditions"), Some("0"));
    let short = result_sheets(&root.join("short_term_fast_ferry.xlsx"));
    // a physical quantity: three to four significant figures
    assert_eq!(result_format(&short, "roll_max_deg"), Some("0.000"));
    assert_eq!(result_format(&short, "vbm_max_mnm"), Some("0.0"));
    // the expected largest value is a number beside the most probable peak
    let results = short.iter().find(|s| s.name == "Results").expect("Results");
    assert!(results
        .cells
        .iter()
        .any(|(_, _, c)| c.value == Out::Text("Expected largest".into())));
}

/// The text of one part of a result workbook.
fn part(bytes: &[u8], name: &str) -> String {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let mut f = z.by_name(name).expect("part");
    let mut s = String::new();
    f.read_to_string(&mut s).expect("read");
    s
}

#[test]
fn the_written_workbook_opens_on_the_summary_and_prints_with_titles() {
    let path = common::root().join("workbooks/capsize_risk_frigate.xlsx");
    let sheets = result_sheets(&path);
    let bytes = seakeep::workbook::write::to_bytes(&sheets).expect("bytes");
    let book = part(&bytes, "xl/workbook.xml");
    // the first sheet is the active one (activeTab 0 is Excel's default)
    assert!(
        !book.contains("activeTab=") || book.contains("activeTab=\"0\""),
        "{book}"
    );
    assert!(part(&bytes, "xl/worksheets/sheet1.xml").contains("tabSelected=\"1\""));
    // table headers repeat on every page
    assert!(book.contains("_xlnm.Print_Titles"), "{book}");
    // a narrow table prints at full size on A4 (an explicit scale, tests/print.rs), with
    // file, sheet and page in header and footer
    let i = sheets
        .iter()
        .position(|s| s.name == "by_speed")
        .expect("by_speed")
        + 1;
    let sheet = part(&bytes, &format!("xl/worksheets/sheet{i}.xml"));
    assert!(!sheet.contains("fitToPage=\"1\""), "no fit to page");
    assert!(sheet.contains("paperSize=\"9\""), "A4");
    assert!(sheet.contains("&amp;P of &amp;N"), "page numbers");
    // a data sheet's print area is limited
    assert!(
        book.contains("_xlnm.Print_Area"),
        "data sheets have a print area"
    );
    // the log axis of the exceedance chart labels its decades in scientific notation
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes.as_slice())).expect("zip");
    let charts: Vec<String> = z
        .file_names()
        .filter_map(Result::ok)
        .filter(|n| n.starts_with("xl/charts/chart"))
        .map(|n| n.to_string())
        .collect();
    assert!(charts.iter().any(|c| {
        let mut t = String::new();
        z.by_name(c).map(|mut f| f.read_to_string(&mut t)).is_ok()
            && t.contains("logBase")
            && t.contains("formatCode=\"0E+00\"")
    }));
}

#[test]
fn the_json_states_units_descriptions_and_expected_values() {
    let root = common::root().join("workbooks");
    let dir = tempfile::tempdir().expect("tmp");
    let json = dir.path().join("r.json");
    let (code, _, err) = common::run(&[
        "check",
        root.join("short_term_fast_ferry.xlsx")
            .to_str()
            .expect("utf8"),
        "--json",
        json.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).expect("json")).expect("parse");
    assert_eq!(doc["schema_version"], 3);
    assert_eq!(doc["result_info"]["roll_max_deg"]["unit"], "deg");
    assert_eq!(doc["result_info"]["roll_max_deg"]["format"], "real");
    assert!(doc["result_info"]["roll_max_deg"]["description"]
        .as_str()
        .is_some_and(|d| d.contains("roll")));
    let e = doc["expected_largest"]["roll_max_deg"]
        .as_f64()
        .expect("expected");
    let mp = doc["results"]["roll_max_deg"].as_f64().expect("peak");
    assert!(
        e > mp,
        "the expected largest value exceeds the most probable peak"
    );
    assert_eq!(
        doc["input_sha256"].as_str().map(str::len),
        Some(64),
        "{}",
        doc["input_sha256"]
    );
    let log = doc["log"].as_array().expect("log");
    assert!(log.iter().any(|l| l["level"] == "info"));
    assert!(log.iter().any(|l| l["level"] == "warning"));
}

#[test]
fn the_users_notes_side_cells_and_extra_sheets_survive_a_run() {
    use common::{key_row, put, save, set_cell, template};
    let mut s = template("short-term");
    let row = key_row(&s, "Short_term_stat", "lpp_m");
    set_cell(
        &mut s,
        "Short_term_stat",
        "lpp_m",
        1,
        Out::Text("Lpp from the GA".into()),
    );
    set_cell(
        &mut s,
        "Short_term_stat",
        "lpp_m",
        4,
        Out::Text("our own note".into()),
    );
    // the template's note of breadth_m is deleted by the user
    let b = key_row(&s, "Short_term_stat", "breadth_m");
    for sh in s.iter_mut().filter(|x| x.name == "Short_term_stat") {
        sh.cells.retain(|(r, c, _)| !(*r == b && *c == 4));
    }
    put(
        &mut s,
        "Short_term_stat",
        3,
        8,
        Out::Text("side calculation".into()),
    );
    put(&mut s, "Short_term_stat", 4, 8, Out::Number(42.5));
    let mut notes = SheetOut::new("Notes");
    notes.put(
        0,
        0,
        seakeep::workbook::write::CellOut::new(
            "design review 3",
            seakeep::workbook::write::Fill::Plain,
        ),
    );
    let mut clash = SheetOut::new("Summary");
    clash.put(
        1,
        1,
        seakeep::workbook::write::CellOut::new(7.0, seakeep::workbook::write::Fill::Plain),
    );
    s.push(notes);
    s.push(clash);
    let dir = tempfile::tempdir().expect("tmp");
    let p = dir.path().join("mine.xlsx");
    save(&s, &p);
    let out = result_sheets(&p);
    let echo = out
        .iter()
        .find(|x| x.name == "Short_term_stat")
        .expect("echo");
    let at = |r: u32, c: u16| {
        echo.cells
            .iter()
            .find(|(rr, cc, _)| *rr == r && *cc == c)
            .map(|(_, _, cell)| cell.value.clone())
    };
    assert_eq!(at(row, 1), Some(Out::Text("Lpp from the GA".into())));
    assert_eq!(at(row, 4), Some(Out::Text("our own note".into())));
    assert_eq!(
        at(b, 4),
        None,
        "a deleted note is not replaced by the template's"
    );
    assert_eq!(at(3, 8), Some(Out::Text("side calculation".into())));
    assert_eq!(at(4, 8), Some(Out::Number(42.5)));
    let names: Vec<&str> = out.iter().map(|x| x.name.as_str()).collect();
    assert!(names.contains(&"Notes"), "{names:?}");
    assert!(names.contains(&"Summary (input)"), "{names:?}");
    assert_eq!(names.last(), Some(&"Log"));
    let log = out.iter().find(|x| x.name == "Log").expect("Log");
    assert!(log.cells.iter().any(|(_, _, c)| matches!(&c.value,
        Out::Text(t) if t.contains("sheet 'Notes' is not read") && t.contains("values only"))));
}

/// The user's text survives a run as written: a retitled section, a note of their own in a
/// blank row, a comment on an input cell (theirs first, the generated one after a blank
/// line), a comment on a cell the kind does not read, and an extra sheet with its comment,
/// all read back from the written result workbook.
#[test]
fn the_users_titles_comments_and_notes_are_kept_as_written() {
    use common::{key_row, save, template};
    use seakeep::workbook::write::{CellOut, Fill};
    let sheet = "Short_term_stat";
    let mut s = template("short-term");
    let lpp = key_row(&s, sheet, "lpp_m");
    let gm = key_row(&s, sheet, "gm_m");
    let st = s.iter_mut().find(|x| x.name == sheet).expect("sheet");
    // the first section title (column B, above the first key) retitled
    let title_row = lpp - 1;
    let title = st
        .cells
        .iter_mut()
        .find(|(r, c, _)| *r == title_row && *c == 1)
        .expect("a section title above lpp_m");
    let template_title = title.2.value.clone();
    title.2.value = Out::Text("Ship — as built, survey of March".into());
    // a comment of the user's own in place of the generated one, and one added after it
    let generated = |st: &SheetOut, row: u32| {
        st.cells
            .iter()
            .find(|(r, c, _)| *r == row && *c == 2)
            .and_then(|(_, _, cell)| cell.comment.clone())
            .expect("the template's comment")
    };
    let (g_lpp, g_gm) = (generated(st, lpp), generated(st, gm));
    for (r, c, cell) in &mut st.cells {
        if *c == 2 && *r == lpp {
            cell.comment = Some("Lpp from the GA, rev. B".into());
        }
        if *c == 2 && *r == gm {
            cell.comment = Some(format!("{g_gm}\ninclining test 2026-11"));
        }
    }
    // a note of their own in a blank row below the parameter table (column A empty, so the
    // reader skips it), with a comment of its own
    let blank = st.cells.iter().map(|(r, _, _)| *r).max().expect("rows") + 2;
    st.put(
        blank,
        1,
        CellOut::new("checked by R. Jansen", Fill::Plain).comment("see the review minutes"),
    );
    let mut notes = SheetOut::new("Review notes");
    notes.put(
        0,
        0,
        CellOut::new("open points", Fill::Plain).comment("for the next loop"),
    );
    notes.put(1, 0, CellOut::new(3.0, Fill::Plain));
    s.push(notes);
    let dir = tempfile::tempdir().expect("tmp");
    let (input, result) = (dir.path().join("mine.xlsx"), dir.path().join("out.xlsx"));
    save(&s, &input);
    let (code, _, err) = common::run(&[
        "run",
        input.to_str().expect("utf8"),
        "-o",
        result.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let book = seakeep::workbook::read::Book::open(&result).expect("the result reads back");
    let echo = book.sheet(sheet).expect("echo");
    let text = |r: u32, c: u32| echo.get(r, c).and_then(|v| v.text()).map(str::to_string);
    assert_eq!(
        text(title_row, 1).as_deref(),
        Some("Ship — as built, survey of March")
    );
    assert_ne!(
        Out::Text(text(title_row, 1).unwrap_or_default()),
        template_title
    );
    assert_eq!(
        echo.comment(lpp, 2),
        Some(format!("Lpp from the GA, rev. B\n\n{g_lpp}").as_str()),
        "theirs verbatim, the generated comment after a blank line"
    );
    assert_eq!(
        echo.comment(gm, 2),
        Some(format!("inclining test 2026-11\n\n{g_gm}").as_str()),
        "the generated comment once"
    );
    assert_eq!(text(blank, 1).as_deref(), Some("checked by R. Jansen"));
    assert_eq!(echo.comment(blank, 1), Some("see the review minutes"));
    let extra = book.sheet("Review notes").expect("the extra sheet");
    assert_eq!(extra.get(0, 0).and_then(|v| v.text()), Some("open points"));
    assert_eq!(extra.comment(0, 0), Some("for the next loop"));
    // the echo's untouched input cells keep only the generated comment
    let b = key_row(&s, sheet, "breadth_m");
    assert!(echo.comment(b, 2).is_some_and(|c| !c.contains("\n\n")));
}

/// A section title of the user's stays with its section when the template's rows have moved:
/// the deterministic roll example was written with an older template whose "Integration and
/// capsize" title stands where the echo's "Hull" title stands now; each title in the echo stays
/// directly above its own section's first key.
#[test]
fn a_users_section_title_stays_with_its_section_when_rows_moved() {
    let path = common::root().join("workbooks/roll_simulation_deterministic.xlsx");
    let user = seakeep::workbook::read::Book::open(&path).expect("input");
    let user = user.sheet("Roll simulation").expect("sheet");
    let out = result_sheets(&path);
    let echo = out
        .iter()
        .find(|x| x.name == "Roll simulation")
        .expect("echo");
    let echo_at = |r: u32, c: u16| {
        echo.cells
            .iter()
            .find(|(rr, cc, _)| *rr == r && *cc == c)
            .map(|(_, _, cell)| cell.value.clone())
    };
    let row_of = |key: &str| {
        echo.cells
            .iter()
            .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(key.into()))
            .map(|(r, _, _)| *r)
            .expect("key row")
    };
    let title = |r: u32| match echo_at(r, 1) {
        Some(Out::Text(t)) => t,
        other => panic!("no title at row {r}: {other:?}"),
    };
    // the layout did move: the user's integration title stands at the echo's hull title row
    let hull_title = row_of("lcg_m") - 1;
    let users = user
        .get(hull_title, 1)
        .and_then(|v| v.text())
        .unwrap_or_default();
    assert!(users.starts_with("Integration"), "{users}");
    assert!(
        title(hull_title).starts_with("Hull"),
        "{}",
        title(hull_title)
    );
    assert!(title(row_of("initial_roll_deg") - 1).starts_with("Integration"));
}

/// Everything of a run but its result workbook, for comparing details.
fn without_workbook(mut o: kinds::RunOutput) -> kinds::RunOutput {
    o.workbook.clear();
    o
}

#[test]
fn check_builds_no_workbook_but_the_document_run_writes() {
    use seakeep::kinds::driver::types::Detail;
    use seakeep::workbook::write::{CellOut, Fill};
    // a worked example of every kind with variants, and a book with sheets of the user's own
    // (a clash with a result sheet's name renames the copy, which the Log states)
    let dir = tempfile::tempdir().expect("tmp");
    let mut s = common::template("short-term");
    let mut notes = SheetOut::new("Notes");
    notes.put(0, 0, CellOut::new("design review 3", Fill::Plain));
    let mut clash = SheetOut::new("Summary");
    clash.put(1, 1, CellOut::new(7.0, Fill::Plain));
    s.push(notes);
    s.push(clash);
    let mine = dir.path().join("mine.xlsx");
    common::save(&s, &mine);
    let mut books: Vec<std::path::PathBuf> = examples();
    books.push(mine.clone());
    for path in &books {
        let book = Book::open(path).expect("opens");
        let kind = kinds::detect(&book).expect("kind");
        let full = kind
            .run_with(&book, Detail::Full, &Default::default())
            .expect("runs");
        let json = kind
            .run_with(&book, Detail::Json, &Default::default())
            .expect("checks");
        assert!(json.workbook.is_empty(), "{}", path.display());
        assert!(!full.workbook.is_empty(), "{}", path.display());
        assert_eq!(without_workbook(full), json, "{}", path.display());
    }
    let book = Book::open(&mine).expect("opens");
    let out = kinds::detect(&book)
        .expect("kind")
        .run_with(&book, Detail::Json, &Default::default())
        .expect("checks");
    assert!(
        out.log
            .iter()
            .any(|l| l.contains("sheet 'Summary' is not read") && l.contains("'Summary (input)'")),
        "{:?}",
        out.log
    );
}

#[test]
fn the_console_names_the_files_written_and_the_headline_results() {
    let dir = tempfile::tempdir().expect("tmp");
    let input = common::root().join("workbooks/availability_fast_ferry.xlsx");
    let json = dir.path().join("a.json");
    let out = format!("{}/", dir.path().display());
    let (code, _, err) = common::run(&[
        "run",
        input.to_str().expect("utf8"),
        "-o",
        &out,
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("wrote ") && err.contains("availability_fast_ferry.results.xlsx"),
        "{err}"
    );
    assert!(err.contains(&format!("wrote {}", json.display())), "{err}");
    assert!(err.contains("  through-life cost: 1,934,000 EUR"), "{err}");
    assert!(
        err.contains("  availability without active stabilisation: 0."),
        "{err}"
    );
}

#[test]
fn the_json_lists_the_defaults_applied_and_the_variants_with_their_overrides() {
    let input = common::root().join("workbooks/availability_fast_ferry.xlsx");
    let (code, out, err) = common::run(&[
        "check",
        input.to_str().expect("utf8"),
        "--json",
        "-",
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("json");
    // gamma is blank in the worked example: the default 1 was applied
    assert_eq!(doc["defaults_applied"]["gamma"], 1.0);
    assert!(
        doc["defaults_applied"].get("lpp_m").is_none(),
        "a given key is not a default"
    );
    let variants = doc["variants"].as_array().expect("variants");
    let half = variants
        .iter()
        .find(|v| v["name"] == "half length")
        .expect("the variant by name");
    assert_eq!(half["overrides"]["lpp_m"], 44.0);
    assert_eq!(half["overrides"]["locations_scale"], "yes");
    let mut names: Vec<&str> = variants.iter().filter_map(|v| v["name"].as_str()).collect();
    let n = names.len();
    names.dedup();
    assert!(n >= 2 && names.len() == n, "{names:?}");
}

#[test]
fn no_numeric_column_of_a_result_table_or_grid_holds_text() {
    let mut checked = 0;
    for path in examples() {
        let out = run_example(&path);
        let tables: Vec<&str> = out.tables.iter().map(|t| t.name.as_str()).collect();
        for s in out
            .workbook
            .iter()
            .filter(|s| tables.contains(&s.name.as_str()))
        {
            let cols: std::collections::BTreeSet<u16> =
                s.cells.iter().map(|(_, c, _)| *c).collect();
            for c in cols {
                let body: Vec<&Out> = s
                    .cells
                    .iter()
                    .filter(|(r, cc, _)| *r > 0 && *cc == c)
                    .map(|(_, _, cell)| &cell.value)
                    .collect();
                let numbers = body.iter().any(|v| matches!(v, Out::Number(_)));
                let texts: Vec<&&Out> = body.iter().filter(|v| matches!(v, Out::Text(_))).collect();
                if numbers {
                    checked += 1;
                    assert!(
                        texts.is_empty(),
                        "{}: {} column {c} mixes numbers and text: {:?}",
                        path.display(),
                        s.name,
                        texts.first()
                    );
                }
            }
        }
        // the limiting-Hs grid marks unbounded cells by colour and note, not with text
        if let Some(g) = out.workbook.iter().find(|s| s.name == "limiting_hs_grid") {
            assert!(!g
                .cells
                .iter()
                .any(|(_, _, c)| c.value == Out::Text("> max".into())));
            assert!(g.cells.iter().any(|(_, _, c)| c.value == Out::Blank
                && c.comment
                    .as_deref()
                    .is_some_and(|n| n.contains("unbounded"))));
        }
    }
    assert!(checked > 50, "{checked} numeric columns");
}

#[test]
fn every_numeric_column_of_a_result_table_states_its_unit_in_the_header() {
    let mut checked = 0;
    for path in examples() {
        let out = run_example(&path);
        for t in &out.tables {
            let Some(s) = out.workbook.iter().find(|s| s.name == t.name) else {
                continue;
            };
            for (i, name) in t.columns.iter().enumerate() {
                let numeric = t
                    .rows
                    .iter()
                    .any(|r| matches!(r.get(i), Some(Out::Number(_))));
                if !numeric {
                    continue;
                }
                let header = s
                    .cells
                    .iter()
                    .find(|(r, c, _)| *r == 0 && usize::from(*c) == i)
                    .map(|(_, _, cell)| cell.value.clone());
                let want = format!("{name} [{}]", kinds::driver::units::of_name(name));
                assert_eq!(
                    header,
                    Some(Out::Text(want)),
                    "{}: {} column {name}",
                    path.display(),
                    t.name
                );
                checked += 1;
            }
        }
    }
    // the suffix rule itself, on names from the tables
    assert_eq!(kinds::driver::units::of_name("heading_deg"), "deg");
    assert_eq!(
        kinds::driver::units::of_name("vertical_acc_m_s2_m"),
        "m/s² per m"
    );
    assert_eq!(kinds::driver::units::of_name("s_m2_s"), "m²·s");
    assert_eq!(kinds::driver::units::of_name("operability_pct"), "%");
    assert!(checked > 100, "{checked} numeric columns");
}

#[test]
fn the_summary_judges_every_criterion_and_marks_the_governing_one() {
    for (stem, groups) in [
        ("availability_fast_ferry", 1usize),
        ("operability_frigate", 2),
    ] {
        let path = common::root().join(format!("workbooks/{stem}.xlsx"));
        let out = run_example(&path);
        assert!(!out.checks.is_empty(), "{stem}: criteria judged");
        let governing = out.checks.iter().filter(|c| c.governing).count();
        assert_eq!(
            governing, groups,
            "{stem}: one governing criterion per group"
        );
        for c in &out.checks {
            let share = c.share.expect("share");
            assert!((0.0..=1.0).contains(&share));
            // against the required level where the criterion has one (operability), else
            // holding everywhere (availability)
            assert_eq!(c.pass, share >= c.required.unwrap_or(1.0), "{stem}: {c:?}");
        }
        // the governing criterion holds least in its group
        let worst = out
            .checks
            .iter()
            .filter_map(|c| c.share)
            .fold(1.0, f64::min);
        assert!(out
            .checks
            .iter()
            .any(|c| c.governing && c.share == Some(worst)));
        let summary = &out.workbook[0];
        let texts: Vec<String> = summary
            .cells
            .iter()
            .filter_map(|(_, _, c)| match &c.value {
                Out::Text(t) => Some(t.clone()),
                _ => None,
            })
            .collect();
        assert!(texts.iter().any(|t| t == "Criteria"), "{stem}");
        for c in &out.checks {
            assert!(
                texts.iter().any(|t| t.starts_with(&c.what)),
                "{stem}: {} on the Summary",
                c.what
            );
        }
        let verdicts = texts
            .iter()
            .filter(|t| *t == "pass" || *t == "fail")
            .count();
        assert_eq!(
            verdicts,
            out.checks.len(),
            "{stem}: a verdict per criterion"
        );
        assert!(texts.iter().any(|t| t.ends_with("(governing)")));
    }
    // the availability example's horizontal comfort limit binds, the vertical one does not
    let path = common::root().join("workbooks/availability_fast_ferry.xlsx");
    let out = run_example(&path);
    assert!(out.checks[0].pass && !out.checks[1].pass && out.checks[1].governing);
    // its share equals the availability when the other limit never binds
    let a = out
        .results
        .iter()
        .find(|r| r.key == "availability")
        .and_then(|r| match r.value {
            Some(seakeep::engine::Scalar::Number(x)) => Some(x),
            _ => None,
        })
        .expect("availability");
    assert!((out.checks[1].share.expect("share") - a).abs() < 1e-12);
}

#[test]
fn the_charts_a_seakeeping_engineer_expects_are_in_the_result_workbooks() {
    let sheets_of =
        |stem: &str| result_sheets(&common::root().join(format!("workbooks/{stem}.xlsx")));
    let charts = |sheets: &[SheetOut], name: &str| -> Vec<String> {
        sheets
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.charts.iter().map(|c| c.title.clone()).collect())
            .unwrap_or_default()
    };
    let av = sheets_of("availability_fast_ferry");
    assert!(charts(&av, "availability_by_tz")
        .iter()
        .any(|t| t.starts_with("Availability against the zero-crossing period")));
    let rao = charts(&av, "rao_used_chart");
    assert_eq!(rao.len(), 4, "{rao:?}");
    assert!(rao.iter().all(|t| t.contains("38 kn")), "{rao:?}");
    for stem in ["operability_frigate", "operability_frigate_external_rao"] {
        let op = sheets_of(stem);
        let lim = charts(&op, "limiting_hs_chart");
        // one per mission and "all" per speed: 3 groups × 3 speeds
        assert_eq!(lim.len(), 9, "{stem}: {lim:?}");
        assert!(lim.iter().all(|t| t.starts_with("Limiting Hs against")));
        let rao = charts(&op, "rao_used_chart");
        assert_eq!(rao.len(), 9, "{stem}: heave, pitch, roll per speed");
        // every series of the RAO charts is one heading's block of the rao_used table: ω
        // ascending over its rows, the same heading on every row, numbers throughout
        let s = op
            .iter()
            .find(|s| s.name == "rao_used_chart")
            .expect("sheet");
        let data = op.iter().find(|s| s.name == "rao_used").expect("table");
        let at = |r: u32, c: u16| {
            data.cells
                .iter()
                .find(|(rr, cc, _)| *rr == r && *cc == c)
                .and_then(|(_, _, cell)| match cell.value {
                    Out::Number(x) => Some(x),
                    _ => None,
                })
        };
        for c in &s.charts {
            assert_eq!(c.data_sheet.as_deref(), Some("rao_used"));
            assert_eq!(c.series_rows.len(), c.series.len());
            for ((label, col), (r0, r1)) in c.series.iter().zip(&c.series_rows) {
                let heading = at(*r0, 1).expect("heading");
                assert!(
                    label.contains(&format!("μ {heading}°")),
                    "{stem}: {label} vs {heading}"
                );
                for r in *r0..=*r1 {
                    assert_eq!(at(r, 1), Some(heading), "{stem}: {} row {r}", c.title);
                    assert!(at(r, *col).is_some(), "{stem}: {} row {r}", c.title);
                }
                assert!(at(*r1, c.x_col) > at(*r0, c.x_col), "ω ascending");
                assert!(
                    at(r1 + 1, 1) != Some(heading) || at(r1 + 1, c.x_col) < at(*r1, c.x_col),
                    "the block ends at its last ω"
                );
            }
        }
        // the limiting-Hs charts read the limiting_hs sheet: each series one heading's periods
        let s = op
            .iter()
            .find(|s| s.name == "limiting_hs_chart")
            .expect("sheet");
        let data = op.iter().find(|s| s.name == "limiting_hs").expect("table");
        let text = |r: u32, c: u16| {
            data.cells
                .iter()
                .find(|(rr, cc, _)| *rr == r && *cc == c)
                .map(|(_, _, cell)| cell.value.clone())
        };
        for c in &s.charts {
            for ((label, _), (r0, r1)) in c.series.iter().zip(&c.series_rows) {
                let Some(Out::Number(h)) = text(*r0, 2) else {
                    panic!("heading")
                };
                assert!(label.contains(&format!("μ {h}°")));
                assert_eq!(text(*r1, 2), Some(Out::Number(h)));
                let Some(Out::Text(mission)) = text(*r0, 0) else {
                    panic!("mission")
                };
                assert!(c.title.contains(&mission), "{}: {mission}", c.title);
            }
        }
    }
    // the scatter diagram as used is a heat map over its cells
    for stem in [
        "availability_fast_ferry",
        "operability_frigate",
        "long_term_vbm_s175",
        "capsize_risk_frigate",
    ] {
        let sheets = sheets_of(stem);
        let scatter = sheets
            .iter()
            .find(|s| !s.heat_maps.is_empty())
            .unwrap_or_else(|| panic!("{stem}: a heat map"));
        let (r0, c0, r1, c1) = scatter.heat_maps[0];
        assert!(
            r1 > r0 + 3 && c1 > c0 + 3,
            "{stem}: {:?}",
            scatter.heat_maps
        );
        let inside = |r: u32, c: u16| (r0..=r1).contains(&r) && (c0..=c1).contains(&c);
        assert!(scatter
            .cells
            .iter()
            .all(|(r, c, cell)| !inside(*r, *c) || !matches!(cell.value, Out::Text(_))));
        assert!(scatter
            .cells
            .iter()
            .any(|(r, c, cell)| inside(*r, *c) && matches!(cell.value, Out::Number(_))));
    }
    // and the written file carries it as a colour scale
    let bytes = seakeep::workbook::write::to_bytes(&av).expect("writes");
    let at = av
        .iter()
        .position(|s| !s.heat_maps.is_empty())
        .expect("heat map");
    let xml = part(&bytes, &format!("xl/worksheets/sheet{}.xml", at + 1));
    assert!(
        xml.contains("colorScale"),
        "conditional colour scale written"
    );
}

#[test]
fn a_chart_with_a_line_per_heading_draws_at_most_about_seven() {
    use seakeep::kinds::driver::sheets::chart_headings;
    let every_15: Vec<f64> = (0..13).map(|i| 15.0 * f64::from(i)).collect();
    let drawn: Vec<f64> = chart_headings(&every_15)
        .iter()
        .map(|i| every_15[*i])
        .collect();
    assert_eq!(drawn, vec![0.0, 45.0, 90.0, 135.0, 180.0]);
    let few = [0.0, 30.0, 60.0];
    assert_eq!(chart_headings(&few), vec![0, 1, 2]);
    let every_10: Vec<f64> = (0..36).map(|i| 10.0 * f64::from(i)).collect();
    let d = chart_headings(&every_10);
    assert!(d.len() <= 9 && d.len() >= 3, "{d:?}");
    let odd: Vec<f64> = (0..20).map(|i| 7.0 + 17.0 * f64::from(i)).collect();
    let d = chart_headings(&odd);
    assert!(d.len() <= 7 && d.len() >= 3, "{d:?}");
    // the operability example's charts follow it; its tables keep every heading
    let op = result_sheets(&common::root().join("workbooks/operability_frigate.xlsx"));
    let rao = op
        .iter()
        .find(|s| s.name == "rao_used_chart")
        .expect("sheet");
    assert!(rao.charts.iter().all(|c| c.series.len() == 5));
}

/// A row of `Variants results` is one quantity across the variants: each of its numbers is
/// in the format that quantity has on `Results` (availability 0.6990, not 6.99E-01 from a
/// column that also holds counts and costs), a difference too.
#[test]
fn each_variants_results_row_is_in_its_quantitys_format() {
    let mut rows = 0;
    for path in examples() {
        let out = run_example(&path);
        let Some(sheet) = out.workbook.iter().find(|s| s.name == "Variants results") else {
            continue;
        };
        for (row, col, cell) in &sheet.cells {
            let (Out::Number(x), true) = (&cell.value, *row > 0 && *col >= 2) else {
                continue;
            };
            let r = &out.results[*row as usize - 1];
            rows += usize::from(*col == 2);
            if *col == 2 {
                // the base column: as the same result on Results
                let (on_results, _) = seakeep::kinds::driver::sheets::result_cell(r);
                assert_eq!(
                    cell.num_format,
                    on_results.num_format,
                    "{}: {}",
                    path.display(),
                    r.key
                );
            }
            if r.key.starts_with("availability") && x.abs() >= 0.01 {
                let f = cell.num_format.unwrap_or("General");
                assert!(
                    !f.contains('E'),
                    "{}: {} = {x} in {f}",
                    path.display(),
                    r.key
                );
            }
        }
    }
    assert!(rows >= 10, "only {rows} rows of Variants results checked");
}

/// `Variants results` heads each variant's columns with the name the user gave it
/// ("GM +20 %"), as the JSON's `variants_list` gives it, not the JSON column name.
#[test]
fn the_variants_results_columns_are_headed_by_the_names_given() {
    let mut seen = 0;
    for path in examples() {
        let out = run_example(&path);
        let Some(sheet) = out.workbook.iter().find(|s| s.name == "Variants results") else {
            continue;
        };
        let header: Vec<String> = sheet
            .cells
            .iter()
            .filter(|(row, _, _)| *row == 0)
            .map(|(_, _, c)| match &c.value {
                Out::Text(t) => t.clone(),
                other => format!("{other:?}"),
            })
            .collect();
        assert_eq!(header[..3], ["key", "unit", "base"], "{}", path.display());
        let doc = common::document_of(&path, &[]);
        let list = doc["variants_list"].as_array().expect("variants_list");
        for (i, v) in list.iter().enumerate() {
            let name = v["name"].as_str().expect("name");
            assert_eq!(header[3 + 2 * i], name, "{}", path.display());
            assert_eq!(header[4 + 2 * i], format!("Δ {name}"));
            seen += usize::from(name != v["column"].as_str().expect("column"));
        }
    }
    assert!(
        seen >= 2,
        "names that differ from their column names: {seen}"
    );
}

/// A chart of probabilities (exceedance, availability, shares) has its y axis from 0 to 1, a
/// logarithmic one ending at 1, never beyond; a chart of percentages 0 to 100. In every worked
/// example's result workbook, read back from the written chart parts as well.
#[test]
fn probability_axes_end_at_one_and_percentages_at_a_hundred() {
    let mut seen = 0;
    for path in examples() {
        let sheets = result_sheets(&path);
        for s in &sheets {
            for c in &s.charts {
                let y = c.y_title.to_lowercase();
                let percent = y.contains('%');
                let probability =
                    !percent && (y.contains("probability") || y.starts_with("availability"));
                if !(percent || probability) {
                    continue;
                }
                let at = format!("{}: '{}' on {}", path.display(), c.title, s.name);
                let top = if percent { 100.0 } else { 1.0 };
                assert_eq!(c.y_range.1, Some(top), "{at}: the axis ends at {top}");
                if c.log_y {
                    assert_eq!(c.y_range.0, None, "{at}: a log axis has no zero");
                } else {
                    assert_eq!(c.y_range.0, Some(0.0), "{at}: from 0");
                }
                seen += 1;
            }
        }
        // as written
        let bytes = seakeep::workbook::write::to_bytes(&sheets).expect("bytes");
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes.as_slice())).expect("zip");
        for i in 0..z.len() {
            let mut f = z.by_index(i).expect("part");
            if !f.name().is_ok_and(|n| n.starts_with("xl/charts/chart")) {
                continue;
            }
            let mut x = String::new();
            std::io::Read::read_to_string(&mut f, &mut x).expect("xml");
            if x.contains("probability of exceedance") {
                assert!(x.contains("<c:logBase val=\"10\"/>"), "{}", path.display());
                assert!(
                    x.contains("<c:max val=\"1\"/>"),
                    "{}: log axis ends at 1",
                    path.display()
                );
            }
        }
    }
    assert!(seen >= 6, "{seen} probability or percentage charts");
}

/// Every chart's title is one line (no line break, the condition moved under the plot into
/// the x-axis title), in every worked example's result workbook.
#[test]
fn chart_titles_are_one_line_with_the_condition_under_the_plot() {
    let mut moved = 0;
    for path in examples() {
        for s in result_sheets(&path) {
            for c in &s.charts {
                let (title, x_title) = seakeep::workbook::write::chart_titles(c);
                let at = format!("{}: '{}' on {}", path.display(), c.title, s.name);
                assert!(!title.contains('\n') && !title.contains(" — "), "{at}");
                assert!(x_title.starts_with(c.x_title.as_str()), "{at}");
                moved += usize::from(x_title != c.x_title);
            }
        }
    }
    assert!(moved >= 5, "{moved} conditions moved under the plot");
}

/// The `Log` sheet wraps its messages in a column a page wide and gives a long message the
/// rows it needs, so that the sheet prints at full size.
#[test]
fn the_log_wraps_a_long_message_in_rows_of_its_own_height() {
    use seakeep::kinds::driver::sheets::{log_sheet, wrapped_lines, LOG_MESSAGE_WIDTH};
    // by hand: "aaa bbb ccc" in 7 characters is "aaa bbb" and "ccc"; a 10-letter word in 4
    // characters takes 3 lines ("abcd", "efgh", "ij"), and "x abcdefghij y" 4 ("x", the
    // word, "ij y"); one short word takes 1
    assert_eq!(wrapped_lines("aaa bbb ccc", 7), 2);
    assert_eq!(wrapped_lines("aaa bbb", 7), 1);
    assert_eq!(wrapped_lines("abcdefghij", 4), 3);
    assert_eq!(wrapped_lines("x abcdefghij y", 4), 4);
    assert_eq!(wrapped_lines("ok", 110), 1);
    let long = "Hs 3.5, Tz 4.5; ".repeat(40);
    let s = log_sheet(std::slice::from_ref(&long), &["short".to_string()]);
    assert!(s
        .cells
        .iter()
        .filter(|(r, _, _)| *r > 0)
        .all(|(_, _, c)| c.wrap));
    assert_eq!(
        s.widths.iter().find(|(c, _)| *c == 1).map(|w| w.1),
        Some(LOG_MESSAGE_WIDTH)
    );
    let lines = wrapped_lines(&long, (LOG_MESSAGE_WIDTH * 1.15) as usize);
    assert!(lines >= 5, "{lines}");
    assert_eq!(
        s.heights,
        vec![(1, 15.0 * lines as f64)],
        "the short line keeps its height"
    );
}

/// The Summary's guide to the sheets tells an optional input sheet left empty (the frigate's
/// `Formulas`) from an input sheet with entries (its `Locations`), instead of calling both
/// "the input as used".
#[test]
fn the_summary_tells_an_empty_optional_sheet_from_an_input() {
    let path = common::root()
        .join("workbooks")
        .join("operability_frigate.xlsx");
    let sheets = result_sheets(&path);
    let summary = sheets
        .iter()
        .find(|s| s.name == "Summary")
        .expect("Summary");
    let guide = |name: &str| -> String {
        let row = summary
            .cells
            .iter()
            .filter(|(_, c, cell)| *c == 0 && cell.value == Out::Text(name.into()))
            .map(|(r, _, _)| *r)
            .max()
            .expect("a guide line");
        summary
            .cells
            .iter()
            .filter(|(r, c, _)| *r == row && *c > 0)
            .find_map(|(_, _, cell)| match &cell.value {
                Out::Text(t) if !t.is_empty() => Some(t.clone()),
                _ => None,
            })
            .expect("its description")
    };
    assert!(
        guide("Formulas").starts_with("nothing entered"),
        "{}",
        guide("Formulas")
    );
    assert!(
        guide("Locations").starts_with("the input as used"),
        "{}",
        guide("Locations")
    );
}

#[test]
fn the_summary_lists_the_warnings_themselves_validity_first() {
    let mut seen_validity = false;
    for path in examples() {
        let out = run_example(&path);
        let summary = &out.workbook[0];
        assert_eq!(summary.name, "Summary");
        let texts: Vec<(u32, String)> = summary
            .cells
            .iter()
            .filter(|(_, c, _)| *c == 0)
            .filter_map(|(r, _, cell)| match &cell.value {
                Out::Text(t) => Some((*r, t.clone())),
                _ => None,
            })
            .collect();
        let at = texts
            .iter()
            .position(|(_, t)| t == "Warnings")
            .unwrap_or_else(|| panic!("{}: no Warnings section", path.display()));
        let shown: Vec<&str> = texts[at + 1..]
            .iter()
            .map(|(_, t)| t.as_str())
            .take_while(|t| out.warnings.iter().any(|w| w == t))
            .collect();
        let n = out.warnings.len();
        assert_eq!(shown.len(), n.min(10), "{}: {shown:?}", path.display());
        // validity warnings first
        let validity = |w: &str| w.contains("the validity range");
        let first_other = shown
            .iter()
            .position(|w| !validity(w))
            .unwrap_or(shown.len());
        assert!(
            shown[first_other..].iter().all(|w| !validity(w)),
            "{}: a validity warning after another: {shown:?}",
            path.display()
        );
        seen_validity |= shown.iter().any(|w| validity(w));
        let tail = &texts[at + 1 + shown.len()].1;
        match n {
            0 => assert_eq!(tail, "none"),
            1..=10 => assert!(tail.starts_with("also on the Log sheet"), "{tail}"),
            _ => assert_eq!(tail, &format!("{} more on the Log sheet", n - 10)),
        }
    }
    assert!(seen_validity, "no worked example shows a validity warning");
}

#[test]
fn every_table_column_has_one_format_and_no_numeric_noise() {
    // over every worked example: on each result table's sheet, the numbers of a column share
    // one number format; in the tables (the JSON and the sheets), no number is non-zero and
    // below Table::TINY × its column's largest
    for path in common::examples() {
        let out = run_example(&path);
        let stem = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        for t in &out.tables {
            for (j, c) in t.columns.iter().enumerate() {
                let xs: Vec<f64> = t
                    .rows
                    .iter()
                    .filter_map(|r| match r.get(j) {
                        Some(kinds::TCell::Number(x)) if x.is_finite() => Some(*x),
                        _ => None,
                    })
                    .collect();
                let m = xs.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let noise = xs
                    .iter()
                    .filter(|x| **x != 0.0 && x.abs() < kinds::Table::TINY * m)
                    .count();
                assert_eq!(
                    noise, 0,
                    "{stem}: {}.{c} has {noise} numbers of noise",
                    t.name
                );
            }
            let Some(sheet) = out.workbook.iter().find(|s| s.name == t.name) else {
                continue;
            };
            let mut formats: std::collections::BTreeMap<u16, std::collections::BTreeSet<&str>> =
                Default::default();
            for (_, col, cell) in &sheet.cells {
                if let (Out::Number(_), Some(f)) = (&cell.value, cell.num_format) {
                    formats.entry(*col).or_default().insert(f);
                }
            }
            for (col, f) in formats {
                assert_eq!(
                    f.len(),
                    1,
                    "{stem}: sheet {} column {col} has formats {f:?}",
                    t.name
                );
            }
        }
    }
}

#[test]
fn booleans_read_yes_or_no_in_every_result_workbook() {
    // a workbook cell never holds TRUE/FALSE (Excel shows those whatever the format); the
    // JSON keeps true/false
    let dir = tempfile::tempdir().expect("tmp");
    let mut seen = 0;
    for path in common::examples() {
        let out = format!("{}/", dir.path().display());
        let (code, _, err) =
            common::run(&["run", path.to_str().expect("utf8"), "-o", &out, "--quiet"]);
        assert_eq!(code, 0, "{err}");
        let stem = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        let written = dir.path().join(format!(
            "{}.results.xlsx",
            stem.trim_end_matches(".results")
        ));
        let book = Book::open(&written).expect("result");
        for s in &book.sheets {
            for ((r, c), v) in s.cells() {
                assert!(
                    !matches!(v, seakeep::workbook::Value::Bool(_)),
                    "{stem}: {}!R{}C{} is a boolean",
                    s.name,
                    r + 1,
                    c + 1
                );
                seen += usize::from(matches!(v.text(), Some("yes" | "no")));
            }
        }
    }
    assert!(seen > 0, "yes/no cells written");
}

/// The `Variants` echo is as wide as the variant names and keys entered, as every other list
/// echo (its columns kept the template's header widths and cut "maximum likelihood").
#[test]
fn the_variants_echo_is_as_wide_as_its_names() {
    let mut seen = 0;
    for path in examples() {
        let out = run_example(&path);
        let Some(sheet) = out.workbook.iter().find(|s| s.name == "Variants") else {
            continue;
        };
        let header = sheet
            .cells
            .iter()
            .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("variant".into()))
            .map(|(r, _, _)| *r)
            .expect("the header");
        for (_, c, cell) in sheet.cells.iter().filter(|(r, _, _)| *r > header) {
            let Out::Text(t) = &cell.value else { continue };
            let width = sheet
                .widths
                .iter()
                .find(|(col, _)| col == c)
                .map_or(8.43, |(_, w)| *w);
            assert!(
                width >= t.chars().count() as f64,
                "{}: '{t}' in a column {width} wide",
                path.display()
            );
            seen += 1;
        }
    }
    assert!(seen >= 6, "only {seen} cells of Variants echoes checked");
}
