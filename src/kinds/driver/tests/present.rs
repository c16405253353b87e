//! The presentation step: the sheets in their places, the Excel limits applied to every
//! sheet with each change a warning on the Log and the Summary, the guide naming every sheet.

use super::*;
use crate::kinds::driver::types::{BookParts, Table, VariantsRun};
use crate::kinds::short_term::ShortTerm;
use crate::kinds::Kind;
use crate::workbook::write::{CellOut, Fill, MAX_CELL_TEXT};
use crate::workbook::write::{Out, SheetOut};

fn sheet(name: &str, text: &str) -> SheetOut {
    let mut s = SheetOut::new(name);
    s.put(0, 0, CellOut::new(text, Fill::Plain));
    s
}

/// Every text of a sheet.
fn texts(s: &SheetOut) -> Vec<String> {
    s.cells
        .iter()
        .filter_map(|(_, _, c)| match &c.value {
            Out::Text(t) => Some(t.clone()),
            _ => None,
        })
        .collect()
}

/// An evaluation with one result table, one echo, a user's sheet with a text longer than an
/// Excel cell holds, and one design variant.
fn evaluation() -> Evaluation {
    let comparison = Table {
        name: "variants".into(),
        columns: vec!["key".into(), "base".into()],
        rows: Vec::new(),
    };
    Evaluation {
        output: RunOutput {
            warnings: vec!["a warning of the model".into()],
            log: vec!["a line of the Log".into()],
            ..RunOutput::default()
        },
        book: Some(BookParts {
            input_name: "ship.xlsx".into(),
            tables: vec![sheet("rao", "a result table")],
            echoes: vec![sheet("Short_term_stat", "the input as used")],
            others: vec![sheet("Notes", &"x".repeat(MAX_CELL_TEXT + 10))],
            variants: Some(VariantsRun {
                listed: vec![("GM +20 %".into(), Vec::new())],
                comparison,
            }),
            ..BookParts::default()
        }),
    }
}

#[test]
fn the_sheets_stand_in_their_places_summary_first_log_last() {
    let out = present(evaluation(), &ShortTerm::INFO);
    let names: Vec<&str> = out.workbook.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "Summary",
            "Results",
            "Variants results",
            "rao",
            "Short_term_stat",
            "Notes",
            "Variants",
            "Log"
        ]
    );
    // the guide names every other sheet, in the workbook's order
    let summary = texts(&out.workbook[0]);
    let guide = summary
        .iter()
        .position(|t| t == "Where to look next")
        .expect("a guide");
    let listed: Vec<&str> = summary[guide + 1..]
        .iter()
        .map(String::as_str)
        .filter(|t| names.contains(t))
        .collect();
    assert_eq!(listed, names[1..]);
}

#[test]
fn a_text_beyond_excels_cell_is_cut_and_said_on_the_log_and_the_summary() {
    let out = present(evaluation(), &ShortTerm::INFO);
    let notes = out
        .workbook
        .iter()
        .find(|s| s.name == "Notes")
        .expect("Notes");
    assert!(texts(notes)
        .iter()
        .all(|t| t.encode_utf16().count() <= MAX_CELL_TEXT));
    let said = |t: &String| t.contains("Notes!A1") && t.contains("was shortened");
    assert!(out.warnings.iter().any(said), "{:?}", out.warnings);
    let log = out.workbook.last().expect("Log");
    assert!(texts(log).iter().any(said), "the Log does not say it");
    assert!(
        texts(&out.workbook[0]).iter().any(said),
        "the Summary does not say it"
    );
    // the model's warning and the Log line stay
    assert!(texts(log).iter().any(|t| t == "a warning of the model"));
    assert!(texts(log).iter().any(|t| t == "a line of the Log"));
}

#[test]
fn an_evaluation_without_workbook_parts_is_returned_as_it_is() {
    let mut ev = evaluation();
    ev.book = None;
    let before = ev.output.clone();
    assert_eq!(present(ev, &ShortTerm::INFO), before);
}
