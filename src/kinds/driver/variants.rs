//! Design variants (docs/CONTRACT.md §6), generic for every kind: an optional `Variants` sheet, list
//! `variant | key | value`, each variant overriding scalar input keys of the base case. The
//! base case and every variant are evaluated (in parallel); the result workbook gets a
//! `Variants results` sheet and the JSON a table `variants` with every result key side by
//! side and the deltas to the base.

use super::sheet_spec::{col, Column, Content, List, SheetSpec, Ty};
use super::types::{Evaluation, RunOutput, TCell, Table};
use crate::engine::Scalar;
use crate::workbook::problem::ok_unless;
use crate::workbook::{tables, Book, Problem, Value};
use rayon::prelude::*;

pub use super::sheet_spec::Override;

#[rustfmt::skip]
const COLUMNS: &[Column] = &[
    col("variant", Ty::Name, true, "name of the variant"),
    col("key", Ty::Name, true, "a scalar input key"),
    col("value", Ty::Name, true, "the value in the key's unit"),
];

/// The most variants of one workbook.
pub const MAX_VARIANTS: usize = 200;

/// The `Variants` sheet (optional in every kind; templates carry it empty).
pub const VARIANTS_SHEET: SheetSpec = SheetSpec {
    name: "Variants",
    required: false,
    guidance: &[
        "Optional design variants: each row overrides one scalar input key of the base case (value in the key's unit). With displacement_t given, C_B follows a changed length.",
        "A row 'locations_scale | yes' makes the variant's locations move with the ship: x (from the AP) scales with Lpp, y with the breadth, z with the draught. Without it the locations keep their coordinates, and any that fall outside the variant's hull are warned about.",
    ],
    content: Content::List(List { columns: COLUMNS, unique: &["variant", "key"], examples: &[] }),
};

/// Reads the `Variants` sheet: variants in order of first appearance with their overrides.
///
/// # Errors
/// Unknown or missing columns, blank cells, duplicate (variant, key) pairs, a variant named
/// "base".
pub fn read(book: &Book) -> Result<Vec<(String, Vec<Override>)>, Vec<Problem>> {
    let Some(sheet) = book.sheet(VARIANTS_SHEET.name) else {
        return Ok(Vec::new());
    };
    let keys = ["variant", "key", "value"];
    let Some(table) = tables::list_table(sheet, &keys, 0) else {
        return Ok(Vec::new());
    };
    let mut problems = unknown_columns(&sheet.name, &table, &keys);
    let col = |k: &str| table.column(k);
    let (Some(cv), Some(ck), Some(cx)) = (col("variant"), col("key"), col("value")) else {
        problems.push(Problem::sheet(
            &sheet.name,
            "the variants table needs the columns variant, key, value",
        ));
        return Err(problems);
    };
    let at = |row: u32, i: usize, m: String| Problem::cell(&sheet.name, row, table.columns[i].1, m);
    let mut out: Vec<(String, Vec<Override>)> = Vec::new();
    for (row, cells) in &table.records {
        let text = |i: usize, what: &str| -> Result<String, Problem> {
            match &cells[i] {
                Some(v) => crate::workbook::coerce::name(v)
                    .map_err(|e| at(*row, i, format!("the {what} must be text, {e}"))),
                None => Err(at(*row, i, format!("the {what} is missing"))),
            }
        };
        let name = text(cv, "variant name");
        let key = text(ck, "key").map(|k| k.to_lowercase());
        let value = cells[cx]
            .clone()
            .ok_or_else(|| at(*row, cx, "the value is missing".into()));
        let (name, key, value) = match (name, key, value) {
            (Ok(n), Ok(k), Ok(v)) => (n, k, v),
            (n, k, v) => {
                problems.extend([n.err(), k.err(), v.err()].into_iter().flatten());
                continue;
            }
        };
        if name.eq_ignore_ascii_case("base") {
            problems.push(at(
                *row,
                cv,
                "'base' is the name of the base case; name the variant otherwise".into(),
            ));
            continue;
        }
        let entry = variant_named(&mut out, &name);
        if let Some(first) = entry.1.iter().find(|o| o.key == key) {
            let m = format!(
                "variant '{name}' sets '{key}' twice (also in row {})",
                first.row + 1
            );
            problems.push(at(*row, ck, m));
            continue;
        }
        entry.1.push(Override {
            variant: name,
            key,
            value,
            sheet: sheet.name.clone(),
            row: *row,
        });
    }
    if out.len() > MAX_VARIANTS {
        problems.push(too_many(&sheet.name, out.len()));
        return Err(problems);
    }
    problems.extend(column_collisions(&out, |row, m| at(row, cv, m)));
    ok_unless(problems, out)
}

/// The variant `name` of `out` (names compare without case), added empty if new.
fn variant_named<'a>(
    out: &'a mut Vec<(String, Vec<Override>)>,
    name: &str,
) -> &'a mut (String, Vec<Override>) {
    let i = match out.iter().position(|(n, _)| n.eq_ignore_ascii_case(name)) {
        Some(i) => i,
        None => {
            out.push((name.to_string(), Vec::new()));
            out.len() - 1
        }
    };
    &mut out[i]
}

/// The problem of `n` variants, more than [`MAX_VARIANTS`].
fn too_many(sheet: &str, n: usize) -> Problem {
    Problem::sheet(
        sheet,
        format!(
            "{n} variants; at most {MAX_VARIANTS} are run (split the study into several workbooks)"
        ),
    )
}

/// A problem for every header cell of the variants table that is not one of `keys`.
fn unknown_columns(sheet: &str, table: &tables::ListTable, keys: &[&str]) -> Vec<Problem> {
    table
        .columns
        .iter()
        .filter(|(k, _)| !keys.contains(&k.as_str()))
        .map(|(k, c)| super::sheet_spec::unknown_column(sheet, (table.header_row, *c), k, keys))
        .collect()
}

/// Two variants whose JSON column names collide, located at the later one's first row.
fn column_collisions(
    variants: &[(String, Vec<Override>)],
    at: impl Fn(u32, String) -> Problem,
) -> Vec<Problem> {
    let mut problems = Vec::new();
    for (i, (a, oa)) in variants.iter().enumerate() {
        for (b, ob) in &variants[..i] {
            if column_name(a) == column_name(b) {
                problems.push(at(
                    oa[0].row,
                    format!(
                        "variants '{a}' and '{b}' (row {}) both give the column name '{}'; rename one",
                        ob[0].row + 1,
                        column_name(a)
                    ),
                ));
            }
        }
    }
    problems
}

/// The JSON column name of a variant: lower case, `+` → plus, `%` → pct, every other run of
/// non-alphanumerics → `_` (a leading `-` → minus).
pub fn column_name(variant: &str) -> String {
    let mut s = String::new();
    let t = variant.trim().to_lowercase();
    let mut prev_alnum = false;
    for ch in t.chars() {
        let word = match ch {
            '+' => Some("plus"),
            '%' => Some("pct"),
            '-' if !prev_alnum => Some("minus"),
            _ => None,
        };
        if let Some(w) = word {
            if !s.is_empty() && !s.ends_with('_') {
                s.push('_');
            }
            s.push_str(w);
            s.push('_');
            prev_alnum = false;
        } else if ch.is_ascii_alphanumeric() {
            s.push(ch);
            prev_alnum = true;
        } else {
            if !s.ends_with('_') {
                s.push('_');
            }
            prev_alnum = false;
        }
    }
    let s = s.trim_matches('_').to_string();
    if s.is_empty() {
        "variant".into()
    } else {
        s
    }
}

/// How one case of a workbook is evaluated: the workbook and a variant's overrides.
pub type Evaluate<'a> = dyn Fn(&Book, &[Override], super::types::Detail) -> Result<Evaluation, Vec<Problem>>
    + Sync
    + 'a;

/// The stack of the thread that hands the variants to the pool (a main thread's: it may
/// evaluate one itself).
const VARIANT_STACK: usize = 8 << 20;

/// Runs the base case and every variant of a workbook.
///
/// # Errors
/// Problems of the variants table, of the base case, or of any variant (prefixed with its
/// name).
pub fn run_with_variants(
    book: &Book,
    detail: super::types::Detail,
    evaluate: &Evaluate<'_>,
) -> Result<Evaluation, Vec<Problem>> {
    let variants = read(book);
    // The base case and the variants side by side: the base's report and workbook, built on
    // one thread, overlap the variants' models (each evaluation is independent, so the
    // results do not depend on the number of threads). A variant's problems count only when
    // the base case and the variants table are valid.
    let listed: &[(String, Vec<Override>)] = variants.as_deref().unwrap_or(&[]);
    // The base case stays on the calling thread (its stack: the formula engine's nesting
    // limit is sized for a main thread's), the variants go to the thread pool.
    let stopped = || {
        vec![Problem::general(
            "internal error: the evaluation of a design variant stopped",
        )]
    };
    let (base, outs) = std::thread::scope(|s| {
        // no thread for a run without variants
        if listed.is_empty() {
            return (evaluate(book, &[], detail), Ok(Vec::new()));
        }
        let variants = std::thread::Builder::new()
            .stack_size(VARIANT_STACK)
            .spawn_scoped(s, || run_variants(book, evaluate, listed));
        let base = evaluate(book, &[], detail);
        let outs = match variants {
            Ok(h) => h.join().unwrap_or_else(|_| Err(stopped())),
            Err(_) => Err(stopped()),
        };
        (base, outs)
    });
    let (variants, mut ev) = match (variants, base) {
        (Ok(v), Ok(b)) => (v, b),
        (v, b) => {
            let mut p = Vec::new();
            for e in [v.err(), b.err()].into_iter().flatten() {
                p.extend(e);
            }
            return Err(p);
        }
    };
    if variants.is_empty() {
        return Ok(ev);
    }
    let outs = outs?;
    let base = &mut ev.output;
    base.variants = variants
        .iter()
        .map(|(name, o)| {
            let overrides = o
                .iter()
                .map(|x| (x.key.clone(), x.value.to_out()))
                .collect();
            (name.clone(), overrides)
        })
        .collect();
    if matches!(
        detail,
        super::types::Detail::Full | super::types::Detail::Json
    ) {
        base.inputs.sheets.push(super::inputs::variants_sheet(
            VARIANTS_SHEET.name,
            &base.variants,
        ));
    }
    let table = comparison(&variants, base, &outs);
    merge_notes(base, &variants, &outs);
    base.tables.push(table.clone());
    // the workbook's sheets of the variants are built by the presentation step
    if let Some(book) = &mut ev.book {
        book.variants = Some(super::types::VariantsRun {
            listed: variants,
            comparison: table,
        });
    }
    Ok(ev)
}

/// The variants' faults and warnings (each named by its variant, a warning the base has
/// already once) and a Log line of the variants evaluated, into the base's.
fn merge_notes(base: &mut RunOutput, variants: &[(String, Vec<Override>)], outs: &[RunOutput]) {
    for ((name, _), o) in variants.iter().zip(outs) {
        base.faults
            .extend(o.faults.iter().map(|f| format!("variant '{name}': {f}")));
        for w in &o.warnings {
            if !base.warnings.contains(w) {
                base.warnings.push(format!("variant '{name}': {w}"));
            }
        }
    }
    base.log.push(format!(
        "{} variant(s) evaluated: {}",
        variants.len(),
        variants
            .iter()
            .map(|(n, o)| format!(
                "{n} ({})",
                o.iter()
                    .map(|x| x.key.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
            .collect::<Vec<_>>()
            .join("; ")
    ));
}

/// The `Variants results` sheet: the comparison `table` with each row's unit beside its key
/// (the JSON table keeps its columns: they are variant names, not quantities), each row in
/// its result's format.
pub(super) fn results_sheet(
    variants: &[(String, Vec<Override>)],
    table: &Table,
    results: &[super::types::ResultEntry],
) -> crate::workbook::write::SheetOut {
    let mut shown = table.clone();
    shown.columns.insert(1, "unit".into());
    for (row, r) in shown.rows.iter_mut().zip(results) {
        row.insert(1, TCell::Text(r.unit.clone()));
    }
    let mut sheet = super::sheets::table_sheet_headed(&shown, &given_header(variants), Vec::new());
    sheet.name = "Variants results".into();
    row_formats(&mut sheet, results);
    sheet
}

/// Every variant, in parallel; a variant's problems are prefixed with its name.
fn run_variants(
    book: &Book,
    evaluate: &Evaluate<'_>,
    variants: &[(String, Vec<Override>)],
) -> Result<Vec<RunOutput>, Vec<Problem>> {
    let runs: Vec<Result<Evaluation, Vec<Problem>>> = variants
        .par_iter()
        // Only a variant's results, faults and warnings are compared: its workbook, tables and
        // input echo are never built, so 200 variants of a 100 × 100 scatter stay within the
        // memory budget (docs/RELIABILITY.md §4) and cost their models only.
        .map(|(_, o)| evaluate(book, o, super::types::Detail::Results))
        .collect();
    let mut problems = Vec::new();
    let mut outs = Vec::new();
    for ((name, _), r) in variants.iter().zip(runs) {
        match r {
            Ok(o) => outs.push(o.output),
            Err(ps) => problems.extend(ps.into_iter().map(|mut p| {
                if !p.message.starts_with("variant '") {
                    p.message = format!("variant '{name}': {}", p.message);
                }
                p
            })),
        }
    }
    ok_unless(problems, outs)
}

/// The `variants` table: every result of the base case and of each variant, with the deltas.
fn comparison(variants: &[(String, Vec<Override>)], base: &RunOutput, outs: &[RunOutput]) -> Table {
    let mut columns = vec!["key".to_string(), "base".to_string()];
    for (name, _) in variants {
        let c = column_name(name);
        columns.push(c.clone());
        columns.push(format!("{c}_delta"));
    }
    let cell = |v: Option<Scalar>| match v {
        Some(Scalar::Number(x)) => TCell::from(x),
        Some(Scalar::Bool(b)) => TCell::Bool(b),
        None => TCell::Blank,
    };
    let rows = base
        .results
        .iter()
        .map(|r| {
            let mut row = vec![TCell::Text(r.key.clone()), cell(r.value)];
            for o in outs {
                let v = o
                    .results
                    .iter()
                    .find(|x| x.key == r.key)
                    .and_then(|x| x.value);
                row.push(cell(v));
                row.push(match (r.value, v) {
                    (Some(Scalar::Number(a)), Some(Scalar::Number(b))) => TCell::from(b - a),
                    _ => TCell::Blank,
                });
            }
            row
        })
        .collect();
    Table {
        name: "variants".into(),
        columns,
        rows,
    }
}

/// The header of the `Variants results` sheet: `key`, `unit`, `base`, then each variant's
/// name as given (`GM +20 %`) and its difference (`Δ GM +20 %`), not the JSON's column names.
fn given_header(variants: &[(String, Vec<Override>)]) -> Vec<String> {
    let mut header: Vec<String> = ["key", "unit", "base"].map(String::from).to_vec();
    for (name, _) in variants {
        header.push(name.clone());
        header.push(format!("Δ {name}"));
    }
    header
}

/// Each row of the `Variants results` sheet in its result's own format (a row is one
/// quantity across the variants: availability as 0.6990, a count as an integer, a cost with
/// thousands), the differences too, a small probability difference in scientific notation
/// (the column-wide choice of a table mixes availabilities, counts and costs in one column
/// and showed 0.699 as 6.99E-01).
fn row_formats(
    sheet: &mut crate::workbook::write::SheetOut,
    results: &[super::types::ResultEntry],
) {
    use crate::workbook::write::Out;
    for (row, _, cell) in sheet.cells.iter_mut().filter(|(r, c, _)| *r > 0 && *c >= 2) {
        match (results.get(*row as usize - 1), &cell.value) {
            (Some(r), Out::Number(x)) => cell.num_format = Some(r.format.excel(x.abs())),
            // as on Results: a yes/no result reads yes or no, not 1 or 0
            (Some(_), Out::Bool(_)) => cell.num_format = Some("\"yes\";\"yes\";\"no\""),
            _ => {}
        }
    }
    sheet.fit_widths();
}

/// The `Variants` sheet as used (the input echo of the variants run).
pub(super) fn echo_sheet(variants: &[(String, Vec<Override>)]) -> crate::workbook::write::SheetOut {
    use crate::workbook::write::{CellOut, Fill, Out};
    let mut s = super::render::render(&VARIANTS_SHEET, super::render::Fillin::Template);
    let header = s
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("variant".into()))
        .map_or(1, |(r, _, _)| *r);
    let mut row = header + 1;
    for (name, os) in variants {
        for o in os {
            let v = match &o.value {
                Value::Number(x) => Out::Number(*x),
                Value::Text(t) => Out::Text(t.clone()),
                Value::Bool(b) => Out::Bool(*b),
                other => Out::Text(other.describe()),
            };
            s.put(row, 0, CellOut::new(name.as_str(), Fill::Input));
            s.put(row, 1, CellOut::new(o.key.as_str(), Fill::Input));
            s.put(row, 2, CellOut::new(v, Fill::Input));
            row += 1;
        }
    }
    // as wide as the names and values entered, as every other list echo
    super::render::fit_list_widths(&mut s, header);
    s
}
