//! `seakeep run input.json`: a JSON input document runs through the same reader as a
//! workbook — the `inputs` echo of every worked example gives the same results and tables as
//! the workbook, and a bad document is reported by JSON pointer, exit 2, nothing written.

mod common;

use serde_json::Value as J;

fn read(path: &std::path::Path) -> J {
    serde_json::from_str(&std::fs::read_to_string(path).expect("json")).expect("parses")
}

#[test]
fn every_worked_examples_inputs_run_from_the_cli_give_its_results() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut checked = 0;
    for path in common::examples() {
        let stem = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        let doc = common::document_of(&path, &[]);
        let input = dir.path().join(format!("{stem}.json"));
        std::fs::write(
            &input,
            serde_json::to_string_pretty(&doc["inputs"]).expect("ser"),
        )
        .expect("write");
        let again = dir.path().join(format!("{stem}.again.json"));
        let (code, _, err) = common::run(&[
            "run",
            input.to_str().expect("utf8"),
            "--json",
            again.to_str().expect("utf8"),
            "--quiet",
        ]);
        assert_eq!(code, 0, "{stem}: {err}");
        // the default result workbook beside the input
        assert!(dir.path().join(format!("{stem}.results.xlsx")).is_file());
        let second = read(&again);
        assert_eq!(second["kind"], doc["kind"]);
        assert_eq!(second["results"], doc["results"], "{stem}: results");
        assert_eq!(second["tables"], doc["tables"], "{stem}: tables");
        assert_eq!(second["warnings"], doc["warnings"], "{stem}: warnings");
        assert_eq!(
            second["defaults_applied"], doc["defaults_applied"],
            "{stem}"
        );
        assert_eq!(
            second["inputs"], doc["inputs"],
            "{stem}: the echo of the echo"
        );
        checked += 1;
    }
    assert!(checked >= 6);
}

/// Runs a JSON document; returns (exit code, stderr) and asserts nothing was written.
fn run_doc(doc: &J) -> (i32, String) {
    let dir = tempfile::tempdir().expect("tmp");
    let input = dir.path().join("in.json");
    std::fs::write(&input, doc.to_string()).expect("write");
    let before = std::fs::read(&input).expect("read");
    let out = dir.path().join("out.json");
    let (code, _, err) = common::run(&[
        "run",
        input.to_str().expect("utf8"),
        "--json",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(
        std::fs::read(&input).expect("read"),
        before,
        "input untouched"
    );
    assert!(!dir.path().join("in.results.xlsx").exists(), "no workbook");
    (code, err)
}

fn example_inputs(stem: &str) -> J {
    let wb = common::root().join(format!("workbooks/{stem}.xlsx"));
    common::document_of(&wb, &[])["inputs"].clone()
}

#[test]
fn a_bad_input_document_is_reported_by_json_pointer() {
    let base = example_inputs("availability_fast_ferry");
    // a parameter
    let mut d = base.clone();
    d["sheets"]["Main"]["lpp_m"] = J::from("abc");
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(
            "/sheets/Main/lpp_m: 'lpp_m' must be a positive number (metres), found \"abc\""
        ),
        "{err}"
    );
    // a list cell
    let mut d = base.clone();
    d["sheets"]["Locations"]["rows"][1]["z_m"] = J::from("high");
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2);
    assert!(err.contains("/sheets/Locations/rows/1/z_m:"), "{err}");
    // a scatter cell
    let mut d = base.clone();
    d["sheets"]["Scatter diag."]["matrix"]["p"][2][5] = J::from(-1.0);
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2);
    assert!(err.contains("/sheets/Scatter diag./matrix/p/2/5:"), "{err}");
    // a missing required key
    let mut d = base.clone();
    d["sheets"]["Main"]
        .as_object_mut()
        .expect("object")
        .remove("speed_kn");
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2);
    assert!(err.contains("/sheets/Main"), "{err}");
    assert!(err.contains("speed_kn"), "{err}");
    // a document that is not JSON, and one of an unknown kind
    let dir = tempfile::tempdir().expect("tmp");
    let broken = dir.path().join("broken.json");
    std::fs::write(&broken, "{\"kind\": \"short-term\", ").expect("write");
    let (code, _, err) = common::run(&["run", broken.to_str().expect("utf8")]);
    assert_eq!(code, 2);
    assert!(err.contains("broken.json is not a JSON document"), "{err}");
    let (code, err) = run_doc(&serde_json::json!({ "kind": "long-range", "sheets": {} }));
    assert_eq!(code, 2);
    assert!(err.contains("/kind: 'long-range' is not a kind"), "{err}");
}

#[test]
fn template_json_is_the_example_input_and_runs_to_the_templates_results() {
    let dir = tempfile::tempdir().expect("tmp");
    for kind in seakeep::kinds::KINDS.iter().map(|k| k.name()) {
        let doc = dir.path().join(format!("{kind}.json"));
        let (code, _, err) = common::run(&[
            "template",
            kind,
            "--json",
            "-o",
            doc.to_str().expect("utf8"),
        ]);
        assert_eq!(code, 0, "{kind}: {err}");
        assert_eq!(read(&doc)["kind"], kind);
        let from_json = dir.path().join(format!("{kind}.from_json.json"));
        let (code, _, err) = common::run(&[
            "check",
            doc.to_str().expect("utf8"),
            "--json",
            from_json.to_str().expect("utf8"),
        ]);
        assert_eq!(code, 0, "{kind}: {err}");
        let xlsx = common::root().join(format!("templates/{kind}.xlsx"));
        let from_xlsx = dir.path().join(format!("{kind}.from_xlsx.json"));
        let (code, _, err) = common::run(&[
            "check",
            xlsx.to_str().expect("utf8"),
            "--json",
            from_xlsx.to_str().expect("utf8"),
        ]);
        assert_eq!(code, 0, "{kind}: {err}");
        assert_eq!(
            read(&from_json)["results"],
            read(&from_xlsx)["results"],
            "{kind}: the JSON template and the workbook template"
        );
    }
    // a JSON template needs a .json name
    let (code, _, err) = common::run(&["template", "short-term", "--json", "-o", "x.xlsx"]);
    assert_eq!(code, 2);
    assert!(err.contains("does not end in .json"), "{err}");
}

#[test]
fn an_oversized_input_document_is_refused_before_it_is_read_or_laid_out() {
    let dir = tempfile::tempdir().expect("tmp");
    // a (sparse) file above the text budget: refused by its size
    let huge = dir.path().join("huge.json");
    let f = std::fs::File::create(&huge).expect("create");
    f.set_len(300 << 20).expect("sparse file");
    drop(f);
    let (code, _, err) = common::run(&["check", huge.to_str().expect("utf8")]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("huge.json is 300 MiB; a JSON input document of at most 256 MiB is read"),
        "{err}"
    );
    // more values than a workbook may hold: refused before they become cells
    let n = seakeep::workbook::read::MAX_CELLS / 5 + 1;
    let rows: Vec<J> = (0..n)
        .map(|_| serde_json::json!({ "speed_kn": 10, "heading_deg": 0, "hs_m": 1, "tp_s": 5, "max_roll_deg": 1 }))
        .collect();
    let doc =
        serde_json::json!({ "kind": "capsize-risk", "sheets": { "Samples": { "rows": rows } } });
    let (code, err) = run_doc(&doc);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/sheets: the document holds"), "{err}");
}

#[test]
fn a_document_with_a_byte_order_mark_reads_as_without_one() {
    let doc = example_inputs("short_term_fast_ferry");
    let dir = tempfile::tempdir().expect("tmp");
    let plain = dir.path().join("plain.json");
    let bom = dir.path().join("bom.json");
    std::fs::write(&plain, doc.to_string()).expect("write");
    std::fs::write(&bom, format!("\u{feff}{doc}")).expect("write");
    let (a, b) = (
        common::document_of(&plain, &[]),
        common::document_of(&bom, &[]),
    );
    assert_eq!(a["results"], b["results"]);
}

#[cfg(unix)]
#[test]
fn a_named_pipe_is_refused_before_anything_is_read() {
    // a FIFO would be read once by the reader and then block the input's SHA-256 for ever
    let dir = tempfile::tempdir().expect("tmp");
    let fifo = dir.path().join("in.json");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo");
    assert!(made.success());
    let (code, _, err) = common::run(&["check", fifo.to_str().expect("utf8"), "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is not a regular file"), "{err}");
}

#[test]
fn an_unknown_key_in_a_list_row_is_an_error_at_that_key() {
    // a misspelt freeboard_m was dropped, and the location took its default
    let mut d = example_inputs("short_term_fast_ferry");
    d["sheets"]["Locations"]["rows"][0]["freebord_m"] = serde_json::json!(5.0);
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("/sheets/Locations/rows/0/freebord_m: unknown column 'freebord_m'; did you mean freeboard_m?"),
        "{err}"
    );
}

#[test]
fn sheets_and_keys_that_differ_only_in_case_are_errors_naming_both() {
    let base = example_inputs("short_term_fast_ferry");
    // a second Locations spelt in lower case was silently left unread
    let mut d = base.clone();
    let mut other = d["sheets"]["Locations"].clone();
    other["rows"][0]["x_m"] = serde_json::json!(1.0);
    d["sheets"]["locations"] = other;
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("the sheet 'locations' differs only in case from the sheet 'Locations'"),
        "{err}"
    );
    // a key given twice in two cases
    let mut d = base;
    d["sheets"]["Short_term_stat"]["LPP_M"] = serde_json::json!(100.0);
    let (code, err) = run_doc(&d);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("/sheets/Short_term_stat/LPP_M: the key 'LPP_M' is the key 'lpp_m'"),
        "{err}"
    );
}

#[test]
fn values_are_counted_while_the_document_is_parsed() {
    use seakeep::input_json::parse_strict;
    // an object, its key's array and three numbers: five values (keys are not values)
    let text = r#"{"a": [1, 2.5, 3]}"#;
    assert!(parse_strict(text.as_bytes(), 5).is_ok());
    let e = parse_strict(text.as_bytes(), 4).expect_err("five values are over four");
    assert!(e.to_string().contains("more than 4 values"), "{e}");
    // empty containers count: a document of empty arrays is not free
    let empties = format!("[{}[]]", "[],".repeat(99));
    assert!(parse_strict(empties.as_bytes(), 101).is_ok());
    let e = parse_strict(empties.as_bytes(), 100).expect_err("101 values");
    // the error is located where the limit was passed
    assert!(e.to_string().contains("line 1 column"), "{e}");
    assert_eq!(
        seakeep::input_json::MAX_JSON_VALUES,
        2 * seakeep::workbook::read::MAX_CELLS
    );
}
