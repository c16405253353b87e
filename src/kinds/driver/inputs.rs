//! The input document: what the user entered, sheet by sheet (parameters read from a cell,
//! list rows, the scatter matrix, formulas, variants), not the defaults. The JSON result's
//! `inputs` is this document; [`to_book`] lays it out as a workbook in the reader's layout,
//! so that the same reader, defaults and checks apply to it as to a workbook.

use super::sheet_spec::{self, Content, Row, SheetSpec, Val};
use crate::workbook::write::Out as TCell;
use crate::workbook::{Book, Sheet, Value};
use std::path::PathBuf;

/// A scatter diagram as entered.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixDoc {
    /// True when the columns are peak periods Tp, false for Tz.
    pub periods_are_tp: bool,
    /// Significant wave heights, m (the rows).
    pub hs: Vec<f64>,
    /// Periods, s (the columns).
    pub periods: Vec<f64>,
    /// Probabilities or counts, `values[hs][period]`.
    pub values: Vec<Vec<f64>>,
}

/// One formula row: name, expression, unit, description.
pub type FormulaDoc = [String; 4];

/// One sheet as entered.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SheetDoc {
    /// The sheet's name (the kind's spelling).
    pub name: String,
    /// Parameters read from a cell: key and value.
    pub params: Vec<(String, TCell)>,
    /// The list rows (`None` for a sheet without a list): per row its non-blank cells.
    pub rows: Option<Vec<Vec<(String, TCell)>>>,
    /// The matrix, for a sheet with one.
    pub matrix: Option<MatrixDoc>,
    /// The formula rows, for the `Formulas` sheet.
    pub formulas: Option<Vec<FormulaDoc>>,
}

/// What the user entered for one run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputDoc {
    /// The kind's CLI name.
    pub kind: String,
    /// The sheets, in the kind's order, then `Variants`.
    pub sheets: Vec<SheetDoc>,
    /// Side files streamed by the kind (`samples` → path), not copied into the document.
    pub side_files: Vec<(String, PathBuf)>,
}

/// A value as entered: switches as booleans, words in their canonical spelling.
pub(super) fn entered(v: &Val) -> TCell {
    match v {
        Val::Num(x) => TCell::Number(*x),
        Val::Bool(b) => TCell::Bool(*b),
        Val::Word(w) => TCell::Text((*w).to_string()),
        Val::Text(t) => TCell::Text(t.clone()),
    }
}

/// The parameter rows of a sheet's spec.
pub(super) fn param_rows(spec: &SheetSpec) -> &'static [Row] {
    match spec.content {
        Content::Params(rows, _) | Content::ParamsMatrix(rows, _) => rows,
        _ => &[],
    }
}

/// The `Variants` sheet (named `name`) of the document: one row per override.
pub(super) fn variants_sheet(name: &str, variants: &[(String, Vec<(String, TCell)>)]) -> SheetDoc {
    SheetDoc {
        name: name.to_string(),
        rows: Some(
            variants
                .iter()
                .flat_map(|(name, overrides)| {
                    overrides.iter().map(move |(k, v)| {
                        vec![
                            ("variant".to_string(), TCell::Text(name.clone())),
                            ("key".to_string(), TCell::Text(k.clone())),
                            ("value".to_string(), v.clone()),
                        ]
                    })
                })
                .collect(),
        ),
        ..SheetDoc::default()
    }
}

/// A cell value of the laid-out workbook.
fn value(v: &TCell) -> Option<Value> {
    match v {
        TCell::Number(x) => Some(Value::Number(*x)),
        TCell::Text(t) => Some(Value::Text(t.clone())),
        TCell::Bool(b) => Some(Value::Bool(*b)),
        TCell::Blank => None,
    }
}

/// Puts a row of texts from column A.
fn header(s: &mut Sheet, row: u32, texts: &[&str]) {
    for (c, t) in texts.iter().enumerate() {
        s.set(row, c as u32, Value::Text((*t).to_string()));
    }
}

/// Escapes a key for a JSON pointer (RFC 6901).
pub fn pointer_token(k: &str) -> String {
    k.replace('~', "~0").replace('/', "~1")
}

/// (sheet, A1 address) → JSON pointer of every laid-out cell.
type PointerMap = std::collections::HashMap<(String, String), String>;

/// Where each laid-out cell came from in the document: (sheet, A1 address) → JSON pointer.
/// Made only when a problem or a warning names a cell, by laying the document out again
/// with the pointers: most runs never ask, and making them is most of the cost of laying a
/// document out.
#[derive(Debug, Default)]
pub struct Pointers {
    /// The spec each sheet of the document was laid out with.
    specs: Vec<Option<&'static SheetSpec>>,
    map: std::sync::OnceLock<PointerMap>,
}

impl Pointers {
    /// The JSON pointer of a laid-out cell of `doc` (the document the book was laid out
    /// from), e.g. ("Main", "C3") → `/sheets/Main/lpp_m`.
    fn get(&self, doc: &InputDoc, sheet: &str, cell: &str) -> Option<&String> {
        let map = self.map.get_or_init(|| {
            let mut at = PointerMap::new();
            for (d, spec) in doc.sheets.iter().zip(&self.specs) {
                lay_out(d, *spec, Some(&mut at));
            }
            at
        });
        map.get(&(sheet.to_string(), cell.to_string()))
    }
}

/// The columns of a list laid out from a document: the list's columns, then any other key a
/// row names (a misspelt `freebord_m`), so that the reader reports it as an unknown column at
/// that row's key instead of dropping it; with the row that first names each such key.
fn list_keys<V>(
    spec: Option<&SheetSpec>,
    rows: &[Vec<(String, V)>],
) -> (Vec<String>, Vec<(String, usize)>) {
    let mut first_seen: Vec<(String, usize)> = Vec::new();
    let mut keys: Vec<String> = match spec.and_then(sheet_spec::list_of) {
        Some(list) => list.columns.iter().map(|c| c.key.to_string()).collect(),
        None => {
            let mut keys: Vec<String> = Vec::new();
            for (k, _) in rows.iter().flatten() {
                if !keys.contains(k) {
                    keys.push(k.clone());
                }
            }
            keys
        }
    };
    for (i, r) in rows.iter().enumerate() {
        for (k, _) in r {
            if !keys.contains(k) {
                keys.push(k.clone());
                first_seen.push((k.clone(), i));
            }
        }
    }
    (keys, first_seen)
}

/// Lays one sheet out as the reader expects it: the parameter table (`Key | Parameter |
/// Value`), a blank row, then the list (header = the spec's column keys), the matrix (corner
/// `Hs \ Tz` or `Hs \ Tp`) or the formula table. `spec` is `None` for a sheet the kind does
/// not know (it is laid out as a list or formulas as given). With `at`, every cell's JSON
/// pointer goes into it (the pointers are made only then).
fn lay_out(doc: &SheetDoc, spec: Option<&SheetSpec>, mut at: Option<&mut PointerMap>) -> Sheet {
    let mut s = Sheet::new(doc.name.as_str());
    let base = format!("/sheets/{}", pointer_token(&doc.name));
    let mut mark = |row: u32, col: u32, pointer: &dyn Fn() -> String| {
        if let Some(at) = at.as_deref_mut() {
            at.insert(
                (
                    doc.name.clone(),
                    crate::workbook::problem::address(row, col),
                ),
                pointer(),
            );
        }
    };
    let mut row = 0u32;
    let has_params = spec.is_some_and(|sp| !param_rows(sp).is_empty()) || !doc.params.is_empty();
    if has_params {
        header(&mut s, row, &["Key", "Parameter", "Value", "Unit", "Note"]);
        row += 1;
        for (k, v) in &doc.params {
            s.set(row, 0, Value::Text(k.clone()));
            if let Some(v) = value(v) {
                s.set(row, 2, v);
            }
            for c in 0..5 {
                mark(row, c, &|| format!("{base}/{}", pointer_token(k)));
            }
            row += 1;
        }
        row += 1;
    }
    if let Some(rows) = &doc.rows {
        let (keys, first_seen) = list_keys(spec, rows);
        let keys_ref: Vec<&str> = keys.iter().map(String::as_str).collect();
        header(&mut s, row, &keys_ref);
        for (c, k) in keys.iter().enumerate() {
            match first_seen.iter().find(|(x, _)| x == k) {
                Some((_, i)) => mark(row, c as u32, &|| {
                    format!("{base}/rows/{i}/{}", pointer_token(k))
                }),
                None => mark(row, c as u32, &|| format!("{base}/rows")),
            }
        }
        for (i, r) in rows.iter().enumerate() {
            row += 1;
            for (c, k) in keys.iter().enumerate() {
                mark(row, c as u32, &|| {
                    format!("{base}/rows/{i}/{}", pointer_token(k))
                });
            }
            for (k, v) in r {
                let col = keys.iter().position(|x| x == k);
                if let (Some(c), Some(v)) = (col, value(v)) {
                    s.set(row, c as u32, v);
                }
            }
        }
    }
    if let Some(m) = &doc.matrix {
        let (corner, pk) = if m.periods_are_tp {
            ("Hs \\ Tp", "tp_s")
        } else {
            ("Hs \\ Tz", "tz_s")
        };
        s.set(row, 0, Value::Text(corner.into()));
        mark(row, 0, &|| format!("{base}/matrix"));
        for (j, p) in m.periods.iter().enumerate() {
            s.set(row, 1 + j as u32, Value::Number(*p));
            mark(row, 1 + j as u32, &|| format!("{base}/matrix/{pk}/{j}"));
        }
        for (i, h) in m.hs.iter().enumerate() {
            let r = row + 1 + i as u32;
            s.set(r, 0, Value::Number(*h));
            mark(r, 0, &|| format!("{base}/matrix/hs_m/{i}"));
            for j in 0..m.periods.len() {
                mark(r, 1 + j as u32, &|| format!("{base}/matrix/p/{i}/{j}"));
            }
            for (j, v) in m.values.get(i).into_iter().flatten().enumerate() {
                if *v != 0.0 {
                    s.set(r, 1 + j as u32, Value::Number(*v));
                }
            }
        }
    }
    if let Some(fs) = &doc.formulas {
        header(&mut s, row, &["Name", "Expression", "Unit", "Description"]);
        for (i, f) in fs.iter().enumerate() {
            row += 1;
            for (c, t) in f.iter().enumerate() {
                let field = ["name", "expression", "unit", "description"][c];
                mark(row, c as u32, &|| format!("{base}/formulas/{i}/{field}"));
                if !t.is_empty() {
                    s.set(row, c as u32, Value::Text(t.clone()));
                }
            }
        }
    }
    s
}

/// The workbook an input document stands for, read by the same reader as a file; `specs`
/// are the sheets the kind reads (the `Variants` sheet included). With it, where each cell
/// came from in the document ([`relocate`]).
pub fn to_book(doc: &InputDoc, specs: &[&'static SheetSpec], path: PathBuf) -> (Book, Pointers) {
    let mut at = Pointers::default();
    let sheets = doc
        .sheets
        .iter()
        .map(|d| {
            let spec = specs
                .iter()
                .copied()
                .find(|s| s.name.eq_ignore_ascii_case(&d.name));
            at.specs.push(spec);
            lay_out(d, spec, None)
        })
        .collect();
    let book = Book {
        path,
        sheets,
        side_files: doc
            .side_files
            .iter()
            .map(|(k, p)| (k.clone(), p.clone()))
            .collect(),
        warnings: Vec::new(),
    };
    (book, at)
}

/// A message's references to cells of the document (`… at Main!C34 …`) as JSON pointers.
pub fn cells_to_pointers(message: &str, at: &Pointers, doc: &InputDoc) -> String {
    let mut out = message.to_string();
    for s in &doc.sheets {
        let prefix = format!("{}!", s.name);
        let mut from = 0;
        while let Some(i) = out[from..].find(&prefix).map(|i| i + from) {
            let start = i + prefix.len();
            let len = out[start..]
                .char_indices()
                .find(|(_, c)| !c.is_ascii_alphanumeric())
                .map_or(out.len() - start, |(j, _)| j);
            let cell = &out[start..start + len];
            match at.get(doc, &s.name, cell) {
                Some(ptr) => {
                    let ptr = ptr.clone();
                    out.replace_range(i..start + len, &ptr);
                    from = i + ptr.len();
                }
                None => from = start,
            }
        }
    }
    out
}

/// The problems of a laid-out document, located by JSON pointer instead of sheet and cell:
/// `/sheets/Main/lpp_m: 'lpp_m' must be a positive number …`. A problem of a side file keeps
/// its file and cell.
pub fn relocate(
    problems: Vec<crate::workbook::Problem>,
    at: &Pointers,
    doc: &InputDoc,
) -> Vec<crate::workbook::Problem> {
    problems
        .into_iter()
        .map(|p| {
            let pointer = match (&p.sheet, &p.cell) {
                (Some(s), Some(c)) => at.get(doc, s, c).cloned(),
                _ => None,
            }
            .or_else(|| {
                let s = p.sheet.as_ref()?;
                // a side file's problem keeps its file (and cell)
                let side_file = doc.side_files.iter().any(|(_, f)| {
                    f.file_name()
                        .is_some_and(|n| n.to_string_lossy() == s.as_str())
                        || f.display().to_string() == *s
                });
                if side_file {
                    return None;
                }
                let known =
                    doc.sheets.iter().any(|d| d.name.eq_ignore_ascii_case(s)) || p.cell.is_none();
                known.then(|| format!("/sheets/{}", pointer_token(s)))
            });
            let message = cells_to_pointers(&p.message, at, doc);
            match pointer {
                Some(ptr) => crate::workbook::Problem {
                    sheet: None,
                    cell: None,
                    key: p.key,
                    message: format!("{ptr}: {message}"),
                },
                None => crate::workbook::Problem { message, ..p },
            }
        })
        .collect()
}

#[cfg(test)]
#[path = "tests/inputs.rs"]
mod tests;
