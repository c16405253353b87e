//! Finding tables on a sheet by their header text (docs/CONTRACT.md §4): parameter tables, list
//! tables, matrix tables and the formula table.

use super::problem::{ok_unless, Problem};
use super::read::{Sheet, Value};

/// Header of a parameter table, columns A–E.
pub const PARAM_HEADER: [&str; 5] = ["key", "parameter", "value", "unit", "note"];
/// Header of the formula table, columns A–D.
pub const FORMULA_HEADER: [&str; 4] = ["name", "expression", "unit", "description"];

/// One row of a parameter table.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamRow {
    /// Key from column A, trimmed and lower-cased.
    pub key: String,
    /// Zero-based row.
    pub row: u32,
    /// Column C, `None` when blank.
    pub value: Option<Value>,
}

/// True when a row holds `header` from column A on (trimmed, case-insensitive).
fn is_header(sheet: &Sheet, row: u32, header: &[&str]) -> bool {
    header
        .iter()
        .enumerate()
        .all(|(c, h)| sheet.key_at(row, c as u32).as_deref() == Some(*h))
}

/// True when column A of `row` is a matrix corner (`Hs \ Tz` or `Hs \ Tp`).
pub fn matrix_corner(sheet: &Sheet, row: u32) -> Option<PeriodKind> {
    let t: String = sheet
        .key_at(row, 0)?
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect();
    match t.as_str() {
        "hs\\tz" => Some(PeriodKind::Tz),
        "hs\\tp" => Some(PeriodKind::Tp),
        _ => None,
    }
}

/// The parameter table of a sheet: the rows after its header up to the next table header (a
/// row whose column A holds one of `list_keys`, or a matrix corner) or the last used row.
/// Rows with an empty column A are skipped. `None` when the sheet has no parameter header.
///
/// # Errors
/// Keys that are not text.
pub fn param_table(
    sheet: &Sheet,
    list_keys: &[&str],
) -> Result<Option<(u32, Vec<ParamRow>)>, Vec<Problem>> {
    let Some(last) = sheet.last_row() else {
        return Ok(None);
    };
    let Some(header) = (0..=last).find(|r| is_header(sheet, *r, &PARAM_HEADER)) else {
        return Ok(None);
    };
    let mut rows = Vec::new();
    let mut problems = Vec::new();
    for row in header + 1..=last {
        let Some(a) = sheet.get(row, 0) else { continue };
        if matrix_corner(sheet, row).is_some() {
            break;
        }
        let Some(key) = a.text().map(str::to_lowercase) else {
            problems.push(Problem::cell(
                &sheet.name,
                row,
                0,
                format!("a key must be text, found {}", a.describe()),
            ));
            continue;
        };
        if list_keys.contains(&key.as_str()) {
            break;
        }
        rows.push(ParamRow {
            key,
            row,
            value: sheet.get(row, 2).cloned(),
        });
    }
    ok_unless(problems, Some((header, rows)))
}

/// A list table: header keys with their columns, and the records below.
#[derive(Debug, Clone, PartialEq)]
pub struct ListTable {
    /// Zero-based header row.
    pub header_row: u32,
    /// Header keys (trimmed, lower-cased) and their zero-based columns.
    pub columns: Vec<(String, u32)>,
    /// Records: zero-based row and the cell of each header column.
    pub records: Vec<(u32, Vec<Option<Value>>)>,
}

impl ListTable {
    /// The position of a column in `columns`.
    pub fn column(&self, key: &str) -> Option<usize> {
        self.columns.iter().position(|(k, _)| k == key)
    }
}

/// Finds the list table whose header is the first row at or after `from` with one of `keys`
/// in column A. Header cells run right to the first blank; records run to the first row that
/// is blank in every header column.
pub fn list_table(sheet: &Sheet, keys: &[&str], from: u32) -> Option<ListTable> {
    let last = sheet.last_row()?;
    let header_row = (from..=last).find(|r| {
        sheet
            .key_at(*r, 0)
            .is_some_and(|k| keys.contains(&k.as_str()))
    })?;
    let mut columns = Vec::new();
    let mut c = 0;
    while let Some(v) = sheet.get(header_row, c) {
        columns.push((
            v.text()
                .map(str::to_lowercase)
                .unwrap_or_else(|| v.describe()),
            c,
        ));
        c += 1;
    }
    let cols: Vec<u32> = columns.iter().map(|x| x.1).collect();
    let mut records = Vec::new();
    for row in header_row + 1..=last {
        if sheet.row_blank(row, cols.iter().copied()) {
            break;
        }
        records.push((
            row,
            cols.iter().map(|c| sheet.get(row, *c).cloned()).collect(),
        ));
    }
    Some(ListTable {
        header_row,
        columns,
        records,
    })
}

/// Which period a scatter diagram's columns give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeriodKind {
    /// Mean zero up-crossing period.
    Tz,
    /// Peak period.
    Tp,
}

/// A matrix table (scatter diagram): Hs rows × period columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix {
    /// Zero-based corner row (the corner is in column A).
    pub corner_row: u32,
    /// Tz or Tp columns.
    pub period_kind: PeriodKind,
    /// Period headers, s.
    pub periods: Vec<f64>,
    /// Hs headers, m.
    pub hs: Vec<f64>,
    /// Cell values, `values[hs][period]` (blank = 0).
    pub values: Vec<Vec<f64>>,
}

/// The most Hs rows, and the most period columns, of a matrix table.
pub const MAX_MATRIX: usize = 100;

/// Reads the matrix table of a sheet, if it has a corner cell (docs/CONTRACT.md §4).
///
/// # Errors
/// Every header or cell problem found.
pub fn matrix(sheet: &Sheet) -> Result<Option<Matrix>, Vec<Problem>> {
    let Some(last) = sheet.last_row() else {
        return Ok(None);
    };
    let Some((corner_row, kind)) = (0..=last).find_map(|r| matrix_corner(sheet, r).map(|k| (r, k)))
    else {
        return Ok(None);
    };
    let mut problems = Vec::new();
    let mut periods = Vec::new();
    let mut col = 1;
    while sheet.get(corner_row, col).is_some() {
        let prev = periods.last().copied();
        periods.push(matrix_header(
            sheet,
            (corner_row, col),
            "period",
            prev,
            &mut problems,
        ));
        col += 1;
    }
    let mut hs = Vec::new();
    let mut row = corner_row + 1;
    while sheet.get(row, 0).is_some() {
        let prev = hs.last().copied();
        hs.push(matrix_header(sheet, (row, 0), "Hs", prev, &mut problems));
        row += 1;
    }
    if periods.is_empty() || hs.is_empty() {
        problems.push(Problem::cell(
            &sheet.name,
            corner_row,
            0,
            "the matrix needs at least one period column and one Hs row",
        ));
    }
    if periods.len() > MAX_MATRIX || hs.len() > MAX_MATRIX {
        problems.push(Problem::cell(
            &sheet.name,
            corner_row,
            0,
            format!(
                "the matrix has {} Hs rows and {} period columns; at most {MAX_MATRIX} of each are read",
                hs.len(),
                periods.len()
            ),
        ));
        return Err(problems);
    }
    let values = matrix_values(sheet, corner_row, (hs.len(), periods.len()), &mut problems);
    if problems.is_empty() {
        Ok(Some(Matrix {
            corner_row,
            period_kind: kind,
            periods,
            hs,
            values,
        }))
    } else {
        Err(problems)
    }
}

/// A period or Hs header of a matrix: a positive number above the previous one.
fn matrix_header(
    sheet: &Sheet,
    (row, col): (u32, u32),
    what: &str,
    prev: Option<f64>,
    problems: &mut Vec<Problem>,
) -> f64 {
    let at = |m: String| Problem::cell(&sheet.name, row, col, m);
    match sheet.get(row, col).map(super::coerce::number) {
        Some(Ok(x)) if x > 0.0 && prev.is_none_or(|p| x > p) => x,
        Some(Ok(x)) => {
            problems.push(at(format!(
                "{what} headers must be positive and strictly increasing, found {x}"
            )));
            x
        }
        Some(Err(e)) => {
            problems.push(at(format!("{what} header must be a number, {e}")));
            f64::NAN
        }
        None => f64::NAN,
    }
}

/// The grid of a matrix below its corner (blank = 0), every cell outside it a problem.
fn matrix_values(
    sheet: &Sheet,
    corner_row: u32,
    (n_h, n_p): (usize, usize),
    problems: &mut Vec<Problem>,
) -> Vec<Vec<f64>> {
    let mut values = vec![vec![0.0; n_p]; n_h];
    let (n_p, n_h) = (n_p as u32, n_h as u32);
    for ((r, c), v) in sheet.cells() {
        if *r <= corner_row || (*c == 0 && *r <= corner_row + n_h) {
            continue;
        }
        let at = |m: String| Problem::cell(&sheet.name, *r, *c, m);
        let (i, j) = (r - corner_row - 1, c.wrapping_sub(1));
        if *c == 0 || i >= n_h || j >= n_p {
            problems.push(at(format!("value outside the matrix ({})", v.describe())));
            continue;
        }
        match super::coerce::number(v) {
            Ok(x) if x >= 0.0 => values[i as usize][j as usize] = x,
            Ok(x) => problems.push(at(format!("a probability must be ≥ 0, found {x}"))),
            Err(e) => problems.push(at(format!("a probability must be a number, {e}"))),
        }
    }
    values
}

/// One row of the formula table.
#[derive(Debug, Clone, PartialEq)]
pub struct FormulaRow {
    /// Zero-based row.
    pub row: u32,
    /// Name (column A), trimmed.
    pub name: String,
    /// Expression (column B), as text.
    pub expression: String,
    /// Unit (column C).
    pub unit: String,
    /// Description (column D).
    pub description: String,
}

/// Reads the formula table (`Name | Expression | Unit | Description`) of a sheet.
///
/// # Errors
/// A missing header, names or expressions that are not text.
pub fn formula_table(sheet: &Sheet) -> Result<Vec<FormulaRow>, Vec<Problem>> {
    let Some(last) = sheet.last_row() else {
        return Ok(Vec::new());
    };
    let Some(header) = (0..=last).find(|r| is_header(sheet, *r, &FORMULA_HEADER)) else {
        return Err(vec![Problem::sheet(
            &sheet.name,
            "no header 'Name | Expression | Unit | Description' in columns A–D",
        )]);
    };
    let mut out = Vec::new();
    let mut problems = Vec::new();
    for row in header + 1..=last {
        if sheet.row_blank(row, 0..4) {
            break;
        }
        match formula_row(sheet, row) {
            Ok(f) => out.push(f),
            Err(p) => problems.push(p),
        }
    }
    ok_unless(problems, out)
}

/// One row of the formula table: a text name and an expression (text or a number).
fn formula_row(sheet: &Sheet, row: u32) -> Result<FormulaRow, Problem> {
    let at = |col: u32, m: String| Problem::cell(&sheet.name, row, col, m);
    let text = |col: u32| -> Option<String> {
        sheet.get(row, col).map(|v| match v {
            Value::Text(s) => s.trim().to_string(),
            Value::Number(x) => format!("{x}"),
            other => other.describe(),
        })
    };
    let name = match sheet.get(row, 0) {
        Some(Value::Text(s)) => s.trim().to_string(),
        Some(v) => {
            return Err(at(
                0,
                format!("a formula name must be text, found {}", v.describe()),
            ))
        }
        None => return Err(at(0, "the formula has no name".into())),
    };
    let expression = match sheet.get(row, 1) {
        Some(Value::Text(s)) => s.trim().to_string(),
        Some(Value::Number(x)) => format!("{x}"),
        Some(v) => {
            return Err(at(
                1,
                format!("an expression must be text, found {}", v.describe()),
            )
            .with_key(&name))
        }
        None => return Err(at(1, format!("formula '{name}' has no expression")).with_key(&name)),
    };
    Ok(FormulaRow {
        row,
        name,
        expression,
        unit: text(2).unwrap_or_default(),
        description: text(3).unwrap_or_default(),
    })
}

#[cfg(test)]
#[path = "tests/tables.rs"]
mod tests;
