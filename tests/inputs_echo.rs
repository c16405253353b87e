//! The JSON `inputs` of every worked example is itself an input document: read back through
//! the same reader it reproduces the results and tables exactly, variants included.

mod common;

use seakeep::kinds;
use seakeep::workbook::Book;

#[test]
fn every_worked_examples_inputs_echo_reproduces_its_results_exactly() {
    let mut checked = 0;
    for path in common::examples() {
        let name = path.to_string_lossy().to_string();
        let book = Book::open(&path).expect("opens");
        let kind = kinds::detect(&book).expect("kind");
        let first = kind.run(&book).expect("runs");
        let json = seakeep::input_json::to_json(&first.inputs);
        // through text, as a design tool would pass it
        let text = serde_json::to_string(&json).expect("serialises");
        let back: serde_json::Value = serde_json::from_str(&text).expect("parses");
        let again_book = seakeep::input_json::book(&back, "inputs.json".into())
            .expect("a valid input document")
            .book;
        let again_kind = kinds::detect(&again_book).expect("kind of the document");
        assert_eq!(again_kind.name(), kind.name());
        let again = again_kind.run(&again_book).expect("runs again");
        assert_eq!(again.results, first.results, "{name}: results");
        assert_eq!(again.tables.len(), first.tables.len(), "{name}: tables");
        for (a, b) in again.tables.iter().zip(&first.tables) {
            assert_eq!(a.name, b.name, "{name}");
            assert_eq!(a.columns, b.columns, "{name}: {}", a.name);
            assert_eq!(a.rows.len(), b.rows.len(), "{name}: {} rows", a.name);
            for (i, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
                assert_eq!(ra, rb, "{name}: {} row {i}", a.name);
            }
        }
        assert_eq!(again.warnings, first.warnings, "{name}: warnings");
        assert_eq!(again.defaults, first.defaults, "{name}: defaults applied");
        assert_eq!(again.variants, first.variants, "{name}: variants");
        // what the user entered, not the defaults
        for (k, _) in &first.defaults {
            assert!(
                !text.contains(&format!("\"{k}\":")),
                "{name}: default {k} echoed as entered"
            );
        }
        checked += 1;
    }
    assert!(checked >= 6);
}

#[test]
fn a_bad_input_document_names_the_json_pointer() {
    let bad = serde_json::json!({
        "kind": "short-term",
        "sheets": { "Main": { "lpp_m": [1, 2] }, "Scatter": { "matrix": { "hs_m": [1, "x"], "tz_s": [5], "p": 3 } } }
    });
    let err = seakeep::input_json::book(&bad, "x.json".into()).expect_err("bad");
    let text: Vec<String> = err.iter().map(|p| p.to_string()).collect();
    assert!(
        text.iter().any(|t| t.contains("/sheets/Main/lpp_m:")),
        "{text:?}"
    );
    assert!(
        text.iter()
            .any(|t| t.contains("/sheets/Scatter/matrix/hs_m/1:")),
        "{text:?}"
    );
    assert!(
        text.iter().any(|t| t.contains("/sheets/Scatter/matrix/p:")),
        "{text:?}"
    );
    let unknown = serde_json::json!({ "kind": "long-range", "sheets": {} });
    let err = seakeep::input_json::book(&unknown, "x.json".into()).expect_err("unknown kind");
    assert!(err[0].to_string().contains("/kind:"));
}
