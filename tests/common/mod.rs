//! Helpers shared by the integration tests: building workbooks from the templates,
//! running the binary.
#![allow(dead_code)]

use rust_xlsxwriter::{Formula, Workbook};
use seakeep::kinds::by_name;
use seakeep::workbook::write::{CellOut, Fill, Out, SheetOut};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The binary under test.
pub fn bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_seakeep"))
}

/// The project root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the binary; returns (exit code, stdout, stderr).
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(bin())
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The template sheets of a kind.
pub fn template(kind: &str) -> Vec<SheetOut> {
    by_name(kind).expect("kind").template()
}

fn sheet_mut<'a>(sheets: &'a mut [SheetOut], name: &str) -> &'a mut SheetOut {
    sheets.iter_mut().find(|s| s.name == name).expect("sheet")
}

/// The zero-based row whose column A holds `key` on `sheet`.
pub fn key_row(sheets: &[SheetOut], sheet: &str, key: &str) -> u32 {
    let s = sheets.iter().find(|s| s.name == sheet).expect("sheet");
    s.cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(key.into()))
        .map(|(r, _, _)| *r)
        .expect("key row")
}

/// Sets column `col` of the row of `key`.
pub fn set_cell(sheets: &mut [SheetOut], sheet: &str, key: &str, col: u16, value: Out) {
    let row = key_row(sheets, sheet, key);
    let s = sheet_mut(sheets, sheet);
    s.cells.retain(|(r, c, _)| !(*r == row && *c == col));
    s.put(row, col, CellOut::new(value, Fill::Input));
}

/// Sets the value (column C) of a parameter.
pub fn set_param(sheets: &mut [SheetOut], sheet: &str, key: &str, value: Out) {
    set_cell(sheets, sheet, key, 2, value);
}

/// Removes the whole row of a parameter.
pub fn remove_param(sheets: &mut [SheetOut], sheet: &str, key: &str) {
    let row = key_row(sheets, sheet, key);
    sheet_mut(sheets, sheet).cells.retain(|(r, _, _)| *r != row);
}

/// Puts a cell at (row, col) of a sheet.
pub fn put(sheets: &mut [SheetOut], sheet: &str, row: u32, col: u16, value: Out) {
    let s = sheet_mut(sheets, sheet);
    s.cells.retain(|(r, c, _)| !(*r == row && *c == col));
    s.put(row, col, CellOut::new(value, Fill::Input));
}

/// Appends formula rows to the `Formulas` sheet.
pub fn add_formulas(sheets: &mut [SheetOut], rows: &[(&str, &str)]) {
    let header = key_row(sheets, "Formulas", "Name");
    let s = sheet_mut(sheets, "Formulas");
    for (i, (n, e)) in rows.iter().enumerate() {
        let r = header + 1 + i as u32;
        s.cells.retain(|(rr, _, _)| *rr != r);
        s.put(r, 0, CellOut::new(*n, Fill::Input));
        s.put(r, 1, CellOut::new(*e, Fill::Input));
    }
}

/// Saves sheets as .xlsx with the library writer.
pub fn save(sheets: &[SheetOut], path: &Path) {
    seakeep::workbook::write::save(path, sheets).expect("save");
}

/// Saves sheets with plain values and one formula cell without a cached value at
/// (sheet, row, col), as a workbook saved by a program that does not calculate.
pub fn save_with_uncached_formula(
    sheets: &[SheetOut],
    path: &Path,
    at: (&str, u32, u16),
    formula: &str,
) {
    let mut wb = Workbook::new();
    for s in sheets {
        let ws = wb.add_worksheet();
        ws.set_name(&s.name).expect("name");
        ws.set_formula_result_default("");
        for (r, c, cell) in &s.cells {
            if (s.name.as_str(), *r, *c) == at {
                continue;
            }
            match &cell.value {
                Out::Number(x) => ws.write_number(*r, *c, *x).map(|_| ()),
                Out::Text(t) => ws.write_string(*r, *c, t).map(|_| ()),
                Out::Bool(b) => ws.write_boolean(*r, *c, *b).map(|_| ()),
                Out::Blank => Ok(()),
            }
            .expect("write");
        }
        if s.name == at.0 {
            ws.write_formula(at.1, at.2, Formula::new(formula))
                .expect("formula");
        }
    }
    wb.save(path).expect("save");
}

/// The zero-based row of the matrix corner (`Hs \ Tz` or `Hs \ Tp`) on a sheet.
pub fn corner_row(sheets: &[SheetOut], sheet: &str) -> u32 {
    let s = sheets.iter().find(|s| s.name == sheet).expect("sheet");
    s.cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && matches!(&cell.value, Out::Text(t) if t.replace(' ', "").to_lowercase().starts_with("hs\\")))
        .map(|(r, _, _)| *r)
        .expect("corner")
}

/// The rows (zero-based, in order) of the records of the list table whose header has `key`
/// in column A.
pub fn list_rows(sheets: &[SheetOut], sheet: &str, key: &str) -> Vec<u32> {
    let header = key_row(sheets, sheet, key);
    let s = sheets.iter().find(|s| s.name == sheet).expect("sheet");
    let mut rows: Vec<u32> = s
        .cells
        .iter()
        .filter(|(r, c, cell)| *r > header && *c == 0 && cell.value != Out::Blank)
        .map(|(r, _, _)| *r)
        .collect();
    rows.sort();
    rows.dedup();
    rows
}

/// Runs sheets in-process through the library (`seakeep::testing::Case`) and returns the JSON
/// document.
pub fn run_json(sheets: &[SheetOut]) -> serde_json::Value {
    seakeep::testing::Case::sheets(sheets.to_vec())
        .json()
        .unwrap_or_else(|p| panic!("{p}"))
}

/// Runs a bad workbook: exit 2, the fragments in stderr, no output, input unchanged; returns
/// the JSON document.
pub fn run_bad(sheets: &[SheetOut], expect: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().expect("tmp");
    let p = dir.path().join("bad.xlsx");
    save(sheets, &p);
    let before = std::fs::read(&p).expect("read");
    let json = dir.path().join("e.json");
    let out = dir.path().join("out");
    let o = format!("{}/", out.display());
    let (code, stdout, err) = run(&[
        "run",
        p.to_str().expect("utf8"),
        "-o",
        &o,
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(stdout.is_empty());
    for e in expect {
        assert!(err.contains(e), "stderr lacks {e:?}:\n{err}");
    }
    let written = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
    assert_eq!(written, 0, "no output may be written");
    assert_eq!(std::fs::read(&p).expect("read"), before);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).expect("json")).expect("parse");
    assert_eq!(doc["ok"], false);
    doc
}

/// Every worked example in `workbooks/` (not their results), sorted.
pub fn examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("workbooks"))
        .expect("workbooks/")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            let n = p.to_string_lossy();
            n.ends_with(".xlsx") && !n.ends_with(".results.xlsx")
        })
        .collect();
    v.sort();
    assert!(v.len() >= 6, "the worked examples");
    v
}

/// The JSON document of an input file (`check --json`, exit 0), with extra arguments.
pub fn document_of(path: &Path, extra: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().expect("tmp");
    let json = dir.path().join("doc.json");
    let mut args = vec![
        "check",
        path.to_str().expect("utf8"),
        "--json",
        json.to_str().expect("utf8"),
        "--quiet",
    ];
    args.extend_from_slice(extra);
    let (code, _, err) = run(&args);
    assert_eq!(code, 0, "{}: {err}", path.display());
    serde_json::from_str(&std::fs::read_to_string(json).expect("json")).expect("parse")
}

/// A table of a JSON result document as numbers by column name (NaN where blank).
pub fn table_column(doc: &serde_json::Value, table: &str, col: &str) -> Vec<f64> {
    let t = &doc["tables"][table];
    let i = t["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c == col)
        .unwrap_or_else(|| panic!("{table} has no {col}"));
    t["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r[i].as_f64().unwrap_or(f64::NAN))
        .collect()
}

/// A worked example (or any input workbook) run in process: the texts of its Summary and its
/// warnings.
#[allow(dead_code)] // not every test file reads a Summary
pub fn summary_texts(path: &Path) -> (Vec<String>, Vec<String>) {
    let book = seakeep::workbook::Book::open(path).expect("opens");
    let out = seakeep::kinds::detect(&book)
        .expect("kind")
        .run(&book)
        .expect("runs");
    let texts = out.workbook[0]
        .cells
        .iter()
        .filter_map(|(_, _, c)| match &c.value {
            Out::Text(t) => Some(t.clone()),
            _ => None,
        })
        .collect();
    (texts, out.warnings)
}

/// Each kind's template written by `seakeep template KIND -o DIR/KIND.xlsx`: (kind, path).
#[allow(dead_code)]
pub fn template_books(dir: &Path) -> Vec<(String, PathBuf)> {
    let (code, out, err) = run(&["models", "--json"]);
    assert_eq!(code, 0, "{err}");
    let models: serde_json::Value = serde_json::from_str(&out).expect("models");
    models["kinds"]
        .as_array()
        .expect("kinds")
        .iter()
        .map(|k| {
            let kind = k["kind"].as_str().expect("kind").to_string();
            let book = dir.join(format!("{kind}.xlsx"));
            let (code, _, err) = run(&["template", &kind, "-o", book.to_str().expect("utf8")]);
            assert_eq!(code, 0, "{err}");
            (kind, book)
        })
        .collect()
}
