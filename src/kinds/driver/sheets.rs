//! The sheets and formula steps every kind shares: reading and evaluating the `Formulas`
//! sheet, the formula variables, and the `Results`, table and `Log` sheets of a result
//! workbook.

use super::sheet_spec::{self, Param, SheetSpec};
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
    let by_name: std::collections::HashMap<&str, Scalar> =
        values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    for f in set.formulas() {
        let v = by_name.get(f.name.as_str()).copied();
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
            expected: None,
        });
    }
    Ok(())
}

/// The variables a plugin formula may use: every scalar input key and every result key.
pub fn formula_variables(sheets: &[SheetSpec], keys: &[&str]) -> Vec<String> {
    sheet_spec::input_keys(sheets)
        .into_iter()
        .chain(keys.iter().copied())
        .map(String::from)
        .collect()
}

/// The scalar inputs as formula variables: the values used (defaults applied), switches as
/// booleans, words and names not available.
pub fn input_quantities(params: &sheet_spec::Params, sheets: &[SheetSpec]) -> Quantities {
    let mut q = Quantities::new();
    for key in sheet_spec::input_keys(sheets) {
        match params.get_key(key) {
            Some(sheet_spec::Val::Num(x)) => q.number(key, Some(*x)),
            Some(sheet_spec::Val::Bool(b)) => q.set(key, Some(Scalar::Bool(*b))),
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

/// The `Results` sheet: a header block (model, version, input, date, the condition run), then
/// `Key | Quantity | Value | Unit | Note`.
pub fn results_sheet(
    kind: &KindInfo,
    input: &str,
    condition: &[(String, String)],
    results: &[ResultEntry],
) -> SheetOut {
    let mut s = SheetOut::new("Results");
    let mut header = vec![
        (
            "Model".to_string(),
            format!("seakeep {} — {}", kind.name, kind.description),
        ),
        ("seakeep version".into(), VERSION.to_string()),
        ("Input file".into(), input.to_string()),
        ("Date".into(), today()),
    ];
    header.extend(condition.iter().cloned());
    for (i, (k, v)) in header.iter().enumerate() {
        s.put(i as u32, 0, CellOut::new(k.as_str(), Fill::Guidance).bold());
        s.put(i as u32, 1, CellOut::new(v.as_str(), Fill::Guidance));
    }
    let top = header.len() as u32 + 1;
    let any_expected = results.iter().any(|r| r.expected.is_some());
    let mut header = vec!["Key", "Quantity", "Value", "Unit"];
    if any_expected {
        header.push("Expected largest");
    }
    header.push("Note");
    for (c, h) in header.iter().enumerate() {
        s.put(top, c as u16, CellOut::new(*h, Fill::Guidance).bold());
    }
    for (i, r) in results.iter().enumerate() {
        let row = top + 1 + i as u32;
        s.put(row, 0, CellOut::new(r.key.as_str(), Fill::Plain));
        s.put(row, 1, CellOut::new(r.quantity.as_str(), Fill::Plain));
        let (cell, note) = result_cell(r);
        s.put(row, 2, cell);
        s.put(row, 3, CellOut::new(r.unit.as_str(), Fill::Plain));
        let mut c = 4;
        if any_expected {
            if let Some(e) = r.expected {
                let f = crate::workbook::format::significant(e);
                s.put(row, 4, CellOut::new(e, Fill::Result).format(f));
            }
            c = 5;
        }
        if !note.is_empty() {
            s.put(row, c, CellOut::new(note, Fill::Plain));
        }
    }
    s.freeze = Some((top + 1, 0));
    s.print_header = Some(top);
    s.widths = vec![(0, 30.0), (1, 52.0), (2, 14.0), (3, 10.0)];
    if any_expected {
        s.widths.push((4, 16.0));
    }
    s.widths.push((header.len() as u16 - 1, 60.0));
    s
}

/// What the `Summary` sheet shows.
pub struct SummaryParts<'a> {
    /// The kind.
    pub kind: &'a KindInfo,
    /// The input file's name.
    pub input: &'a str,
    /// Ship particulars: label, value, unit.
    pub ship: Vec<(String, Out, String)>,
    /// The condition(s) run.
    pub condition: &'a [(String, String)],
    /// The headline results.
    pub headline: Vec<&'a ResultEntry>,
    /// Criteria judged.
    pub checks: &'a [super::types::Check],
}

/// The ship particulars present among the inputs, with their labels and units, as used.
pub fn ship_lines(
    params: &sheet_spec::Params,
    sheets: &[SheetSpec],
    results: &[ResultEntry],
) -> Vec<(String, Out, String)> {
    // the keys the Summary shows (declared with the flag), each once, in the order of the
    // sheets
    let mut shown: Vec<&sheet_spec::Param> = Vec::new();
    for p in sheets.iter().flat_map(sheet_spec::params_of) {
        if p.summary && !shown.iter().any(|s| s.key == p.key) {
            shown.push(p);
        }
    }
    // no ship given (e.g. a capsize-risk study from samples, whose optional Roll model sheet
    // is absent): no Ship block of defaults
    if shown
        .iter()
        .all(|p| !matches!(params.origin(p), Some(sheet_spec::Origin::Cell(..))))
    {
        return Vec::new();
    }
    shown
        .iter()
        .filter_map(|p| {
            let given = params.num(p);
            // a result of the same key is the value the models used (T_N from the IMO
            // estimate when 0 was entered, C_B from the displacement)
            let used = results
                .iter()
                .find(|r| r.key == p.key)
                .and_then(|r| match r.value {
                    Some(Scalar::Number(x)) => Some(x),
                    _ => None,
                });
            let defaulted = matches!(params.origin(p), Some(sheet_spec::Origin::Default));
            let derived = match params.origin(p) {
                Some(sheet_spec::Origin::Derived(from)) => Some(*from),
                _ => None,
            };
            let (v, label) = match (given, used) {
                (Some(g), _) if derived.is_some() => {
                    (g, format!("{} ({})", p.label, derived.unwrap_or_default()))
                }
                (Some(g), Some(u)) if g != u => (u, format!("{} (as used)", p.label)),
                (None, Some(u)) => (u, format!("{} (as used)", p.label)),
                (Some(g), _) if defaulted => (g, format!("{} (default)", p.label)),
                (Some(g), _) => (g, p.label.to_string()),
                (None, None) => return None,
            };
            Some((label, Out::Number(v), p.unit.to_string()))
        })
        .collect()
}

/// The declaration of an input key.
fn param_spec<'a>(sheets: &'a [SheetSpec], key: &str) -> Option<&'a sheet_spec::Param> {
    sheets.iter().find_map(|s| {
        let rows = match &s.content {
            sheet_spec::Content::Params(rows, _) | sheet_spec::Content::ParamsMatrix(rows, _) => {
                rows
            }
            _ => return None,
        };
        rows.iter().find_map(|r| match r {
            sheet_spec::Row::Param(p) if p.key == key => Some(p),
            _ => None,
        })
    })
}

/// The condition lines of `keys`: label and "value unit", as used (defaults marked).
pub fn condition_lines(
    params: &sheet_spec::Params,
    sheets: &[SheetSpec],
    keys: &[Param],
) -> Vec<(String, String)> {
    keys.iter()
        .filter_map(|k| {
            let p = param_spec(sheets, k.key)?;
            let v = match params.get(k)? {
                sheet_spec::Val::Num(x) => crate::kinds::common::scatter::trimmed(*x, 4),
                sheet_spec::Val::Bool(b) => if *b { "yes" } else { "no" }.to_string(),
                sheet_spec::Val::Word(w) => (*w).to_string(),
                sheet_spec::Val::Text(t) => t.clone(),
            };
            let unit = match p.unit {
                "—" | "" | "name" | "yes/no" => String::new(),
                u if u.contains('|') => String::new(),
                u => format!(" {u}"),
            };
            let dflt = if matches!(params.origin(k), Some(sheet_spec::Origin::Default)) {
                " (default)"
            } else {
                ""
            };
            Some((p.label.to_string(), format!("{v}{unit}{dflt}")))
        })
        .collect()
}

/// A list table in a few words: its size, and its first column's values when short
/// ("3 rows; speed_kn: 10, 17, 17").
pub fn list_summary(records: &[sheet_spec::Record]) -> String {
    let first = |r: &sheet_spec::Record| {
        let mut vals: Vec<(&&str, &Option<sheet_spec::Val>)> = r.values.iter().collect();
        vals.sort_by_key(|(k, _)| r.columns.get(**k).copied().unwrap_or(u32::MAX));
        vals.first().and_then(|(k, v)| {
            let v = match v {
                Some(sheet_spec::Val::Num(x)) => crate::kinds::common::scatter::trimmed(*x, 4),
                Some(sheet_spec::Val::Text(t)) => t.clone(),
                Some(sheet_spec::Val::Word(w)) => (*w).to_string(),
                _ => return None,
            };
            Some((**k, v))
        })
    };
    let n = records.len();
    let size = if n == 1 {
        "1 row".to_string()
    } else {
        format!("{n} rows")
    };
    let vals: Vec<(&str, String)> = records.iter().filter_map(first).collect();
    match vals.first() {
        Some((key, _)) if n <= 12 => {
            let shown: Vec<&str> = vals.iter().map(|(_, v)| v.as_str()).collect();
            format!("{size}; {key}: {}", shown.join(", "))
        }
        _ => size,
    }
}

/// The positions in `results` of the headline results: the first `leading` results (e.g.
/// one per mission), then those whose key is in `keys`, in the kind's order.
pub fn headline(results: &[ResultEntry], leading: usize, keys: &[&str]) -> Vec<usize> {
    results
        .iter()
        .enumerate()
        .filter(|(i, r)| *i < leading || keys.contains(&r.key.as_str()))
        .map(|(i, _)| i)
        .collect()
}

/// Appends to the `summary` the warnings of the whole run (variants included) and a guide
/// to `others`, every other sheet of the workbook as it finally is: the results, the result
/// tables, the input as used, the Log.
///
/// `inputs` are the names of the kind's input sheets.
pub fn append_guide(
    summary: &mut SheetOut,
    others: &[SheetOut],
    inputs: &[&str],
    warnings: &[String],
) {
    let guide: Vec<(String, String)> = others
        .iter()
        .map(|s| {
            let data = if s.print_rows.is_some() {
                "; a data sheet: prints its first rows only"
            } else {
                ""
            };
            let what = match s.name.as_str() {
                "Results" => "every scalar result with its unit".to_string(),
                "Log" => "warnings and information of the run".to_string(),
                n if inputs.iter().any(|i| i.eq_ignore_ascii_case(n)) => {
                    // an optional sheet left empty (no plugin formulas, no variants) says so
                    // instead of promising an input that is not there
                    let entered = s.cells.iter().any(|(_, _, c)| {
                        matches!(c.fill, Fill::Input | Fill::Intermediate) && c.value != Out::Blank
                    });
                    if entered {
                        format!("the input as used (defaults shown in grey){data}")
                    } else {
                        "nothing entered (an optional sheet, kept for the next run)".to_string()
                    }
                }
                _ => describe_sheet(s),
            };
            (s.name.clone(), what)
        })
        .collect();
    let mut row = summary.cells.iter().map(|(r, _, _)| *r).max().unwrap_or(0) + 2;
    let section = |s: &mut SheetOut, row: &mut u32, title: &str| {
        for c in 0..3 {
            let text = if c == 0 { title } else { "" };
            s.put(*row, c, CellOut::new(text, Fill::Guidance).bold());
        }
        *row += 1;
    };
    section(summary, &mut row, "Warnings");
    row = summary_warnings(summary, row, warnings) + 1;
    section(summary, &mut row, "Where to look next");
    for (name, what) in guide {
        summary.put(row, 0, CellOut::new(name, Fill::Plain).bold());
        summary.put(row, 1, CellOut::new(what, Fill::Plain));
        row += 1;
    }
}

/// The most warnings the Summary lists; the others are counted, and all are on the Log.
pub const SUMMARY_WARNINGS: usize = 10;

/// True for a warning that a model is used outside its validity range.
fn is_validity(w: &str) -> bool {
    w.contains("the validity range")
}

/// The warnings themselves on the Summary from `row` (validity warnings first, then the
/// others in the run's order; at most [`SUMMARY_WARNINGS`], then "N more on the Log sheet"),
/// each wrapped in the warning colour across the first column; the next free row.
pub fn summary_warnings(summary: &mut SheetOut, mut row: u32, warnings: &[String]) -> u32 {
    if warnings.is_empty() {
        summary.put(row, 0, CellOut::new("none", Fill::Plain));
        return row + 1;
    }
    let ordered = warnings
        .iter()
        .filter(|w| is_validity(w))
        .chain(warnings.iter().filter(|w| !is_validity(w)));
    for w in ordered.take(SUMMARY_WARNINGS) {
        summary.put(row, 0, CellOut::new(w.as_str(), Fill::Warning).wrapped());
        // the first column is 60 wide; running text is about 15 % narrower than digits
        let lines = wrapped_lines(w, 69);
        if lines > 1 {
            summary.heights.push((row, 15.0 * lines as f64));
        }
        row += 1;
    }
    let more = warnings.len().saturating_sub(SUMMARY_WARNINGS);
    let tail = match more {
        0 => "also on the Log sheet, with the run's information".to_string(),
        1 => "1 more on the Log sheet".to_string(),
        n => format!("{n} more on the Log sheet"),
    };
    summary.put(row, 0, CellOut::new(tail, Fill::Plain));
    row + 1
}

/// One line on what a result sheet holds.
pub fn describe_sheet(s: &SheetOut) -> String {
    let rows = s.cells.iter().map(|(r, _, _)| *r).max().unwrap_or(0);
    let cols = s
        .cells
        .iter()
        .map(|(_, c, _)| *c)
        .max()
        .map_or(0, |c| c + 1);
    let charts = match s.charts.len() {
        0 => String::new(),
        1 => ", with a chart".into(),
        n => format!(", with {n} charts"),
    };
    if rows == 0 {
        if let Some(d) = s.charts.first().and_then(|c| c.data_sheet.as_deref()) {
            return format!("{} charts of the table '{d}'", s.charts.len());
        }
    }
    let data = match (s.print_rows.is_some(), s.charts.is_empty()) {
        (true, false) => "; prints its charts, the data below them stays on screen",
        (true, true) => "; a data sheet: prints its first rows only",
        _ => "",
    };
    let rows = if rows == 1 {
        "1 row".to_string()
    } else {
        format!("{rows} rows")
    };
    format!("table of {rows} × {cols} columns{charts}{data}")
}

/// The `Summary` sheet: what was run, on which ship and condition, the headline results,
/// the criteria, the warnings and where to look next.
pub fn summary_sheet(p: &SummaryParts<'_>) -> SheetOut {
    let mut s = SheetOut::new("Summary");
    let mut row = 0u32;
    let title = format!("seakeep {} — {}", p.kind.name, p.kind.description);
    s.put(row, 0, CellOut::new(title, Fill::Guidance).bold());
    row += 2;
    let line = |s: &mut SheetOut, row: &mut u32, k: &str, v: Out, unit: &str, fill: Fill| {
        s.put(*row, 0, CellOut::new(k, Fill::Plain).bold());
        let cell = match &v {
            Out::Number(x) => {
                CellOut::new(v.clone(), fill).format(crate::workbook::format::significant(*x))
            }
            _ => CellOut::new(v.clone(), fill),
        };
        s.put(*row, 1, cell);
        if !unit.is_empty() {
            s.put(*row, 2, CellOut::new(unit, Fill::Plain));
        }
        *row += 1;
    };
    line(
        &mut s,
        &mut row,
        "Input file",
        Out::Text(p.input.into()),
        "",
        Fill::Plain,
    );
    line(
        &mut s,
        &mut row,
        "Run on",
        Out::Text(format!("{} with seakeep {VERSION}", today())),
        "",
        Fill::Plain,
    );
    let section = |s: &mut SheetOut, row: &mut u32, title: &str| {
        *row += 1;
        s.put(*row, 0, CellOut::new(title, Fill::Guidance).bold());
        s.put(*row, 1, CellOut::new("", Fill::Guidance));
        s.put(*row, 2, CellOut::new("", Fill::Guidance));
        *row += 1;
    };
    if !p.ship.is_empty() {
        section(&mut s, &mut row, "Ship");
        for (k, v, u) in &p.ship {
            line(&mut s, &mut row, k, v.clone(), u, Fill::Plain);
        }
    }
    if !p.condition.is_empty() {
        section(&mut s, &mut row, "Condition");
        for (k, v) in p.condition {
            line(&mut s, &mut row, k, Out::Text(v.clone()), "", Fill::Plain);
        }
    }
    section(&mut s, &mut row, "Headline results");
    if p.headline.iter().any(|r| r.expected.is_some()) {
        s.put(
            row - 1,
            3,
            CellOut::new("expected largest", Fill::Guidance).bold(),
        );
    }
    for r in &p.headline {
        let (cell, note) = result_cell(r);
        s.put(
            row,
            0,
            CellOut::new(r.quantity.as_str(), Fill::Plain).bold(),
        );
        s.put(row, 1, cell);
        s.put(row, 2, CellOut::new(r.unit.as_str(), Fill::Plain));
        if let Some(e) = r.expected {
            let f = crate::workbook::format::significant(e);
            s.put(row, 3, CellOut::new(e, Fill::Result).format(f));
        }
        if !note.is_empty() {
            s.put(row, 4, CellOut::new(note, Fill::Plain));
        }
        row += 1;
    }
    if !p.checks.is_empty() {
        section(&mut s, &mut row, "Criteria");
        criteria_rows(&mut s, row, p.checks);
    }
    s.active = true;
    s.widths = vec![(0, 60.0), (1, 34.0), (2, 12.0), (3, 16.0), (4, 10.0)];
    s
}

/// The criteria rows of the Summary from `row`: a guidance line, a header, then per criterion
/// its name (the governing one marked), limit, share of the time it holds and verdict.
fn criteria_rows(s: &mut SheetOut, mut row: u32, checks: &[super::types::Check]) {
    // criteria of the operating conditions have a share of the time; design criteria (of the
    // GZ curve) hold or not
    let required = checks.iter().any(|c| c.required.is_some());
    let guidance = if checks.iter().all(|c| c.share.is_none()) {
        "pass = the design meets the criterion (a property of the ship, not of the operating conditions)"
    } else if required {
        "pass = the time the criterion alone holds reaches the required operability (required_operability_pct on Criteria, default 90 %); 'in every condition' = it holds at every speed, heading and sea state with probability; governing = the one that holds least"
    } else {
        "pass = the criterion holds in every operating condition (every speed, heading and sea state with probability); the share is the time it alone holds; governing = the one that holds least"
    };
    s.put(row, 0, CellOut::new(guidance, Fill::Guidance));
    row += 1;
    if checks.iter().any(|c| c.value.is_some()) {
        design_rows(s, row, checks);
        return;
    }
    let headers: &[&str] = if required {
        &[
            "criterion",
            "limit",
            "time it holds",
            "required",
            "verdict",
            "in every condition",
        ]
    } else {
        &["criterion", "limit", "time it holds", "verdict"]
    };
    for (c, h) in headers.iter().enumerate() {
        s.put(row, c as u16, CellOut::new(*h, Fill::Plain).bold());
    }
    row += 1;
    for c in checks {
        let what = if c.governing {
            format!("{} (governing)", c.what)
        } else {
            c.what.clone()
        };
        s.put(row, 0, CellOut::new(what, Fill::Plain));
        s.put(row, 1, CellOut::new(c.limit.as_str(), Fill::Plain));
        // a design criterion has no share of the time: it holds always or never
        let cell = match c.share {
            Some(x) => CellOut::new(Out::Number(x), Fill::Result)
                .format(crate::workbook::format::percent(x)),
            None => CellOut::new("— (design)", Fill::Plain),
        };
        s.put(row, 2, cell);
        let mut col = 3;
        if required {
            s.put(
                row,
                col,
                match c.required {
                    Some(q) => CellOut::new(Out::Number(q), Fill::Plain)
                        .format(crate::workbook::format::percent(q)),
                    None => CellOut::new("—", Fill::Plain),
                },
            );
            col += 1;
        }
        let (word, fill) = if c.pass {
            ("pass", Fill::Pass)
        } else {
            ("fail", Fill::Fail)
        };
        s.put(row, col, CellOut::new(word, fill));
        if required {
            let everywhere = match c.holds_everywhere() {
                Some(true) => "yes",
                Some(false) => "no",
                None => "—",
            };
            s.put(row, col + 1, CellOut::new(everywhere, Fill::Plain));
        }
        row += 1;
    }
}

/// A sheet for a result table, with the JSON column names as header and, on every numeric
/// column, the unit its suffix states (`heading_deg [deg]`).
/// Design criteria with their values: criterion, requirement, value, margin (the value's
/// distance to the limit, negative when it fails), verdict.
fn design_rows(s: &mut SheetOut, mut row: u32, checks: &[super::types::Check]) {
    for (c, h) in ["criterion", "requirement", "value", "margin", "verdict"]
        .iter()
        .enumerate()
    {
        s.put(row, c as u16, CellOut::new(*h, Fill::Plain).bold());
    }
    row += 1;
    let number = |x: Option<f64>| match x.filter(|x| x.is_finite()) {
        Some(x) => CellOut::new(Out::Number(x), Fill::Result)
            .format(crate::workbook::format::significant(x)),
        None => CellOut::new("—", Fill::Plain),
    };
    for c in checks {
        s.put(row, 0, CellOut::new(c.what.as_str(), Fill::Plain));
        s.put(row, 1, CellOut::new(c.limit.as_str(), Fill::Plain));
        s.put(row, 2, number(c.value));
        s.put(row, 3, number(c.margin));
        let (word, fill) = if c.pass {
            ("pass", Fill::Pass)
        } else {
            ("fail", Fill::Fail)
        };
        s.put(row, 4, CellOut::new(word, fill));
        row += 1;
    }
}

pub fn table_sheet(t: &Table, charts: Vec<ChartOut>) -> SheetOut {
    let header: Vec<String> = t
        .columns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let numeric = t
                .rows
                .iter()
                .any(|r| matches!(r.get(i), Some(Out::Number(_))));
            super::units::header(c, numeric)
        })
        .collect();
    table_sheet_headed(t, &header, charts)
}

/// A sheet for a result table under the given header.
pub fn table_sheet_headed(t: &Table, header: &[String], charts: Vec<ChartOut>) -> SheetOut {
    let mut s = SheetOut::new(t.name.as_str());
    s.table(0, header, &t.rows, Fill::Result);
    s.charts = charts;
    s
}

/// The width of the `Log` sheet's message column, in characters.
pub const LOG_MESSAGE_WIDTH: f64 = 110.0;

/// The number of lines `text` takes wrapped at word boundaries in a column `width`
/// characters wide (a word longer than the column takes lines of its own).
pub fn wrapped_lines(text: &str, width: usize) -> usize {
    let width = width.max(1);
    let (mut lines, mut used) = (1, 0);
    for word in text.split_whitespace() {
        let n = word.chars().count();
        let need = if used == 0 { n } else { used + 1 + n };
        if need <= width {
            used = need;
        } else {
            lines += usize::from(used > 0) + (n.saturating_sub(1)) / width;
            used = (n - 1) % width + 1;
        }
    }
    lines
}

/// The `Log` sheet.
pub fn log_sheet(warnings: &[String], log: &[String]) -> SheetOut {
    let mut s = SheetOut::new("Log");
    s.put(0, 0, CellOut::new("Kind", Fill::Guidance).bold());
    s.put(0, 1, CellOut::new("Message", Fill::Guidance).bold());
    // Messages wrap in a column of 110 characters: a long one (the list of sea states beyond
    // a limit) reads on the sheet and the page stays printable at full size (one line of 160
    // characters shrank the whole page to a third).
    let mut row = 1;
    for w in warnings {
        s.put(row, 0, CellOut::new("warning", Fill::Fail).wrapped());
        s.put(row, 1, CellOut::new(w.as_str(), Fill::Plain).wrapped());
        row += 1;
    }
    for l in log {
        s.put(row, 0, CellOut::new("info", Fill::Intermediate).wrapped());
        s.put(row, 1, CellOut::new(l.as_str(), Fill::Plain).wrapped());
        row += 1;
    }
    s.widths = vec![(0, 10.0), (1, LOG_MESSAGE_WIDTH)];
    s.heights = warnings
        .iter()
        .chain(log)
        .enumerate()
        .filter_map(|(i, m)| {
            // a column width counts digits; running text is about 15 % narrower
            let lines = wrapped_lines(m, (LOG_MESSAGE_WIDTH * 1.15) as usize);
            (lines > 1).then(|| (i as u32 + 1, 15.0 * lines as f64))
        })
        .collect();
    s.freeze = Some((1, 0));
    s
}

/// Today's date (UTC) as YYYY-MM-DD.
fn today() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let (y, m, d) = civil_from_days(secs.div_euclid(86_400));
    format!("{y:04}-{m:02}-{d:02}")
}

/// The (year, month, day) of a day count since 1970-01-01 (Howard Hinnant's civil-from-days).
pub fn civil_from_days(days: i64) -> (i64, i64, i64) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (if m <= 2 { y + 1 } else { y }, m, d)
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
    let cell = match v {
        Out::Number(x) => CellOut::new(v, Fill::Result).format(r.format.excel(x)),
        // a yes/no result reads yes or no (a boolean cell is 1 or 0 to a number format)
        Out::Bool(_) => CellOut::new(v, Fill::Result).format("\"yes\";\"yes\";\"no\""),
        _ => CellOut::new(v, Fill::Result),
    };
    (cell, note)
}

/// One line chart of a [`block_chart_sheet`]: series that are blocks of rows of a long table.
pub struct BlockChart {
    /// Chart title (with the condition).
    pub title: String,
    /// Y-axis title with its unit.
    pub y_title: String,
    /// The table column of the x values.
    pub x_col: u16,
    /// One line per series: its name, the table column of its values and its rows (first,
    /// last) on the table's sheet.
    pub series: Vec<(String, u16, (u32, u32))>,
}

/// A sheet of line charts two abreast (in view when it opens), drawn from the rows of the
/// table on sheet `data` (each series a block of its rows), so that no number is written
/// twice. It prints its charts.
pub fn block_chart_sheet(
    name: &str,
    note: &str,
    data: &str,
    x_title: &str,
    charts: Vec<BlockChart>,
) -> SheetOut {
    let mut s = SheetOut::new(name);
    s.put(0, 0, CellOut::new(note, Fill::Guidance));
    let n = charts.len() as u32;
    s.charts = charts
        .into_iter()
        .enumerate()
        .map(|(i, ch)| {
            let rows = ch.series.first().map_or((1, 1), |(_, _, r)| *r);
            ChartOut {
                kind: crate::workbook::write::ChartKind::Lines,
                title: ch.title,
                x_title: x_title.to_string(),
                y_title: ch.y_title,
                x_col: ch.x_col,
                series: ch.series.iter().map(|(l, c, _)| (l.clone(), *c)).collect(),
                rows,
                log_y: false,
                // 480 × 288 px: 8 default columns, 15 rows
                anchor: (2 + 16 * (i as u32 / 2), 8 * (i % 2) as u16),
                series_rows: ch.series.iter().map(|(_, _, r)| *r).collect(),
                data_sheet: Some(data.to_string()),
                series_x: Vec::new(),
                size: None,
                y_range: (None, None),
                ..ChartOut::default()
            }
        })
        .collect();
    s.print_rows = Some(2 + 16 * n.div_ceil(2));
    s
}

/// The headings drawn as lines in a chart with a line per heading: all of them up to seven;
/// beyond that those on a 45° step (0°, 45°, 90°, …) when at least three are, else every
/// k-th, so that a chart stays readable (the table beside it keeps every heading).
pub fn chart_headings(headings: &[f64]) -> Vec<usize> {
    const MAX_LINES: usize = 7;
    if headings.len() <= MAX_LINES {
        return (0..headings.len()).collect();
    }
    let on_45: Vec<usize> = (0..headings.len())
        .filter(|&i| (headings[i].rem_euclid(45.0)).abs() < 1e-9)
        .collect();
    if on_45.len() >= 3 && on_45.len() <= MAX_LINES + 2 {
        return on_45;
    }
    let k = headings.len().div_ceil(MAX_LINES);
    (0..headings.len()).step_by(k).collect()
}

#[cfg(test)]
#[path = "tests/sheets.rs"]
mod tests;
