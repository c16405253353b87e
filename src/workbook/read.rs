//! Reading workbooks with calamine into a plain grid of typed cells.

use super::problem::Problem;
use calamine::{open_workbook_auto, Data, Reader};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The value of one non-blank cell as stored (never the display format).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A numeric cell (integers are read as numbers).
    Number(f64),
    /// A text cell (never empty or whitespace only: those are blank).
    Text(String),
    /// A boolean cell.
    Bool(bool),
    /// A date or time cell (its serial value).
    Date(f64),
    /// An error cell such as `#DIV/0!`.
    Error(String),
    /// A formula cell without a cached value (the formula text).
    Uncached(String),
}

impl Value {
    /// How the value reads in a message: text quoted, numbers as stored.
    pub fn describe(&self) -> String {
        match self {
            Value::Number(x) => format!("{x}"),
            Value::Text(s) => format!("\"{s}\""),
            Value::Bool(b) => {
                if *b {
                    "TRUE".into()
                } else {
                    "FALSE".into()
                }
            }
            Value::Date(x) => format!("a date ({x})"),
            Value::Error(e) => format!("the error value {e}"),
            Value::Uncached(f) => format!("the formula ={f} without a cached value"),
        }
    }
    /// The text of a text cell, trimmed.
    pub fn text(&self) -> Option<&str> {
        match self {
            Value::Text(s) => Some(s.trim()),
            _ => None,
        }
    }
}

/// One worksheet: its name and non-blank cells by zero-based (row, column).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sheet {
    /// Sheet name as in the workbook.
    pub name: String,
    cells: BTreeMap<(u32, u32), Value>,
}

impl Sheet {
    /// An empty sheet.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            cells: BTreeMap::new(),
        }
    }
    /// Sets a cell (a blank or whitespace text removes it).
    pub fn set(&mut self, row: u32, col: u32, value: Value) {
        match &value {
            Value::Text(s) if s.trim().is_empty() => {
                self.cells.remove(&(row, col));
            }
            _ => {
                self.cells.insert((row, col), value);
            }
        }
    }
    /// The value at (row, col), `None` when blank.
    pub fn get(&self, row: u32, col: u32) -> Option<&Value> {
        self.cells.get(&(row, col))
    }
    /// The trimmed, lower-cased text at (row, col), if it is a text cell.
    pub fn key_at(&self, row: u32, col: u32) -> Option<String> {
        self.get(row, col)
            .and_then(Value::text)
            .map(str::to_lowercase)
    }
    /// Last used row (zero-based), `None` for an empty sheet.
    pub fn last_row(&self) -> Option<u32> {
        self.cells.keys().map(|k| k.0).max()
    }
    /// Every non-blank cell in row-major order.
    pub fn cells(&self) -> impl Iterator<Item = (&(u32, u32), &Value)> {
        self.cells.iter()
    }
    /// True when row `row` is blank in columns `cols`.
    pub fn row_blank(&self, row: u32, cols: impl IntoIterator<Item = u32>) -> bool {
        cols.into_iter().all(|c| self.get(row, c).is_none())
    }
}

/// A whole workbook read into memory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Book {
    /// Where it was read from.
    pub path: PathBuf,
    /// Sheets in workbook order.
    pub sheets: Vec<Sheet>,
    /// Side files given with the workbook (e.g. `samples` → a CSV that replaces a sheet).
    pub side_files: std::collections::BTreeMap<String, PathBuf>,
}

impl Book {
    /// Reads every sheet of an .xlsx, .xlsm, .xls or .ods file.
    ///
    /// # Errors
    /// A missing, empty, unreadable or corrupt file, as one general [`Problem`].
    pub fn open(path: &Path) -> Result<Self, Problem> {
        let meta = std::fs::metadata(path)
            .map_err(|e| Problem::general(format!("cannot read {}: {e}", path.display())))?;
        if meta.len() == 0 {
            return Err(Problem::general(format!(
                "{} is an empty file, not a workbook",
                path.display()
            )));
        }
        let mut wb = open_workbook_auto(path).map_err(|e| {
            Problem::general(format!(
                "{} is not a readable workbook (.xlsx, .xlsm, .xls, .ods): {e}",
                path.display()
            ))
        })?;
        let mut sheets = Vec::new();
        for name in wb.sheet_names() {
            let range = wb
                .worksheet_range(&name)
                .map_err(|e| Problem::sheet(&name, format!("cannot read the sheet: {e}")))?;
            let mut sheet = Sheet::new(name.clone());
            for (r, c, d) in range.used_cells() {
                let (r0, c0) = range.start().unwrap_or((0, 0));
                let (row, col) = (r0 + r as u32, c0 + c as u32);
                let v = match d {
                    Data::Int(i) => Value::Number(*i as f64),
                    Data::Float(x) => Value::Number(*x),
                    Data::String(s) => Value::Text(s.clone()),
                    Data::Bool(b) => Value::Bool(*b),
                    Data::DateTime(t) => Value::Date(t.as_f64()),
                    Data::DateTimeIso(s) | Data::DurationIso(s) => Value::Text(s.clone()),
                    Data::Error(e) => Value::Error(format!("{e}")),
                    Data::Empty => continue,
                };
                sheet.set(row, col, v);
            }
            // Formula cells without a cached value read as blank: find them.
            if let Ok(formulas) = wb.worksheet_formula(&name) {
                let (r0, c0) = formulas.start().unwrap_or((0, 0));
                for (r, c, f) in formulas.used_cells() {
                    let (row, col) = (r0 + r as u32, c0 + c as u32);
                    if !f.trim().is_empty() && sheet.get(row, col).is_none() {
                        sheet.set(row, col, Value::Uncached(f.clone()));
                    }
                }
            }
            sheets.push(sheet);
        }
        Ok(Self {
            path: path.to_path_buf(),
            sheets,
            side_files: std::collections::BTreeMap::new(),
        })
    }

    /// The sheet whose name matches `name` trimmed and case-insensitively.
    pub fn sheet(&self, name: &str) -> Option<&Sheet> {
        let want = name.trim().to_lowercase();
        self.sheets
            .iter()
            .find(|s| s.name.trim().to_lowercase() == want)
    }
    /// Sheet names in workbook order.
    pub fn sheet_names(&self) -> Vec<&str> {
        self.sheets.iter().map(|s| s.name.as_str()).collect()
    }
}
