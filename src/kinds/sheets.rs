//! The sheets and formula steps every kind shares: reading and evaluating the `Formulas`
//! sheet, the formula variables, and the `Results`, table and `Log` sheets of a result
//! workbook.

use super::schema::{self, SheetSpec};
use super::types::{Fmt, KindInfo, ResultEntry, Table, VERSION};
use crate::engine::formulas::{self, FormulaSet};
use crate::engine::{Quantities, Scalar};
use crate::workbook::tables::{self, FormulaRow};
use crate::workbook::write::{CellOut, ChartOut, Fill, Out, SheetOut};
use crate::workbook::{Book, Problem};

/// The value of one read, or `None` with its problems added to `problems`: a kind reads every
/// table, then stops with all their problems at once.
pub fn take<T>(read: Result<T, Vec<Problem>>, problems: &mut Vec<Problem>) -> Option<T> {
    read.map_err(|p| problems.extend(p)).ok()
}

/// Reads the optional `Formulas` sheet and parses it against the kind's variables.
///
/// # Errors
/// Every problem of the formula table.
pub fn read_formulas(
    book: &Book,
    variables: &[String],
) -> Result<(Vec<FormulaRow>, FormulaSet), Vec<Problem>> {
    let Some(sheet) = book.sheet("Formulas") else {
        return Ok((Vec::new(), FormulaSet::default()));
    };
    let rows = tables::formula_table(sheet)?;
    let sources: Vec<formulas::Source> = rows
        .iter()
        .map(|r| formulas::Source {
            name: r.name.clone(),
            expression: r.expression.clone(),
            unit: r.unit.clone(),
            description: r.description.clone(),
        })
        .collect();
    let set = FormulaSet::parse(&sources, variables)
        .map_err(|e| formula_problems(e, &rows, &sheet.name))?;
    Ok((rows, set))
}

/// The engine's formula errors located at their cells: column A for a name, B for an
/// expression, on the row the formula was read from.
pub fn formula_problems(
    errors: Vec<formulas::FormulaError>,
    rows: &[FormulaRow],
    sheet: &str,
) -> Vec<Problem> {
    errors
        .into_iter()
        .map(|e| {
            let col = match e.part {
                formulas::Part::Name => 0,
                formulas::Part::Expression => 1,
            };
            match rows.get(e.index) {
                Some(r) => Problem::cell(sheet, r.row, col, e.message).with_key(&e.name),
                None => Problem::sheet(sheet, e.message).with_key(&e.name),
            }
        })
        .collect()
}

/// Evaluates the formulas with the inputs and results as variables and appends them to the
/// results; problems are located on the formula `rows` of `sheet`.
///
/// # Errors
/// Evaluation problems.
pub fn append_formulas(
    results: &mut Vec<ResultEntry>,
    inputs: &Quantities,
    set: &FormulaSet,
    (rows, sheet): (&[FormulaRow], &str),
) -> Result<(), Vec<Problem>> {
    if set.is_empty() {
        return Ok(());
    }
    let mut vars = inputs.clone();
    for r in results.iter() {
        vars.set(&r.key, r.value);
    }
    let values = set
        .evaluate(&vars)
        .map_err(|e| formula_problems(e, rows, sheet))?;
    for f in set.formulas() {
        let v = values.iter().find(|(n, _)| *n == f.name).map(|(_, v)| *v);
        results.push(ResultEntry {
            key: f.name.clone(),
            quantity: if f.description.is_empty() {
                f.expression.clone()
            } else {
                f.description.clone()
            },
            unit: f.unit.clone(),
            value: v,
            note: format!("plugin formula: {}", f.expression),
            format: Fmt::Real,
        });
    }
    Ok(())
}

/// The variables a plugin formula may use: every scalar input key and every result key.
pub fn formula_variables(sheets: &[SheetSpec], keys: &[&str]) -> Vec<String> {
    schema::input_keys(sheets)
        .into_iter()
        .chain(keys.iter().copied())
        .map(String::from)
        .collect()
}

/// The scalar inputs as formula variables: the values used (defaults applied), switches as
/// booleans, words and names not available.
pub fn input_quantities(params: &schema::Params, sheets: &[SheetSpec]) -> Quantities {
    let mut q = Quantities::new();
    for key in schema::input_keys(sheets) {
        match params.get(key) {
            Some(schema::Val::Num(x)) => q.number(key, Some(*x)),
            Some(schema::Val::Bool(b)) => q.set(key, Some(Scalar::Bool(*b))),
            _ => q.set(key, None),
        }
    }
    q
}

/// The input file name for the `Results` header.
pub fn input_name(book: &Book) -> String {
    book.path
        .file_name()
        .map(|f| f.to_string_lossy().to_string())
        .unwrap_or_default()
}

/// The `Results` sheet: a four-line header block, then `Key | Quantity | Value | Unit | Note`.
pub fn results_sheet(kind: &KindInfo, input: &str, results: &[ResultEntry]) -> SheetOut {
    let mut s = SheetOut::new("Results");
    let header = [
        (
            "Model",
            format!("seakeep {} — {}", kind.name, kind.description),
        ),
        ("seakeep version", VERSION.to_string()),
        ("Input file", input.to_string()),
        ("Date", today()),
    ];
    for (i, (k, v)) in header.iter().enumerate() {
        s.put(i as u32, 0, CellOut::new(*k, Fill::Guidance).bold());
        s.put(i as u32, 1, CellOut::new(v.as_str(), Fill::Guidance));
    }
    let top = 5;
    for (c, h) in ["Key", "Quantity", "Value", "Unit", "Note"]
        .iter()
        .enumerate()
    {
        s.put(top, c as u16, CellOut::new(*h, Fill::Guidance).bold());
    }
    for (i, r) in results.iter().enumerate() {
        let row = top + 1 + i as u32;
        s.put(row, 0, CellOut::new(r.key.as_str(), Fill::Plain));
        s.put(row, 1, CellOut::new(r.quantity.as_str(), Fill::Plain));
        let (cell, note) = result_cell(r);
        s.put(row, 2, cell);
        s.put(row, 3, CellOut::new(r.unit.as_str(), Fill::Plain));
        if !note.is_empty() {
            s.put(row, 4, CellOut::new(note, Fill::Plain));
        }
    }
    s.freeze = Some((top + 1, 0));
    s.widths = vec![(0, 30.0), (1, 52.0), (2, 16.0), (3, 10.0), (4, 60.0)];
    s
}

/// A sheet for a result table, with the JSON column names as header.
pub fn table_sheet(t: &Table, charts: Vec<ChartOut>) -> SheetOut {
    let mut s = SheetOut::new(t.name.as_str());
    let header: Vec<String> = t.columns.iter().map(|c| c.to_string()).collect();
    s.table(0, &header, &t.rows, Fill::Result);
    s.charts = charts;
    s
}

/// The `Log` sheet.
pub fn log_sheet(warnings: &[String], log: &[String]) -> SheetOut {
    let mut s = SheetOut::new("Log");
    s.put(0, 0, CellOut::new("Kind", Fill::Guidance).bold());
    s.put(0, 1, CellOut::new("Message", Fill::Guidance).bold());
    let mut row = 1;
    for w in warnings {
        s.put(row, 0, CellOut::new("warning", Fill::Fail));
        s.put(row, 1, CellOut::new(w.as_str(), Fill::Plain));
        row += 1;
    }
    for l in log {
        s.put(row, 0, CellOut::new("info", Fill::Intermediate));
        s.put(row, 1, CellOut::new(l.as_str(), Fill::Plain));
        row += 1;
    }
    s.widths = vec![(0, 10.0), (1, 160.0)];
    s.freeze = Some((1, 0));
    s
}

/// Today's date (UTC) as YYYY-MM-DD.
fn today() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let days = secs.div_euclid(86_400);
    // civil-from-days (Howard Hinnant)
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    format!("{:04}-{:02}-{:02}", if m <= 2 { y + 1 } else { y }, m, d)
}

/// The fill and format of a Results value cell.
pub fn result_cell(r: &ResultEntry) -> (CellOut, String) {
    let (v, note) = match r.value {
        Some(Scalar::Number(x)) => (Out::Number(x), r.note.clone()),
        Some(Scalar::Bool(b)) => (Out::Bool(b), r.note.clone()),
        None => (
            Out::Blank,
            if r.note.is_empty() {
                "not available".into()
            } else {
                format!("not available; {}", r.note)
            },
        ),
    };
    let numeric = matches!(v, Out::Number(_));
    let cell = CellOut::new(v, Fill::Result);
    (
        if numeric {
            cell.format(r.format.excel())
        } else {
            cell
        },
        note,
    )
}
