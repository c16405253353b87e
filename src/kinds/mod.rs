//! Workbook kinds: one module per kind with its schema, the models it calls and its result
//! sheets. [`KINDS`] is the static registry; [`detect`] finds a workbook's kind from its
//! signature sheet.

/// The result keys of a kind: `result_keys!["key", "quantity", "unit"; …]`.
macro_rules! result_keys {
    ($( $k:literal, $q:literal, $u:literal; )*) => { &[ $( $crate::kinds::ResultKey { key: $k, quantity: $q, unit: $u } ),* ] };
}

pub mod availability;
pub mod capsize_risk;
pub mod long_term_vbm;
pub mod operability;
pub mod scatter;
pub mod schema;
pub mod ship;
pub mod short_term;
pub mod variants;

use crate::engine::formulas::FormulaSet;
use crate::engine::{Quantities, Scalar};
use crate::workbook::tables::{self, FormulaRow};
use crate::workbook::write::{CellOut, ChartOut, Fill, Out, SheetOut};
use crate::workbook::{Book, Problem};
use schema::SheetSpec;

/// The seakeep version written into results.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// One scalar result key of a kind (spec/sheets.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResultKey {
    /// Key (the suffix fixes the unit).
    pub key: &'static str,
    /// Human-readable quantity.
    pub quantity: &'static str,
    /// Unit text.
    pub unit: &'static str,
}

/// A table cell.
#[derive(Debug, Clone, PartialEq)]
pub enum TCell {
    /// A number.
    Num(f64),
    /// Text.
    Text(String),
    /// A boolean.
    Bool(bool),
    /// Not available.
    Null,
}

impl From<f64> for TCell {
    fn from(x: f64) -> Self {
        if x.is_finite() {
            TCell::Num(x)
        } else {
            TCell::Null
        }
    }
}
impl From<Option<f64>> for TCell {
    fn from(x: Option<f64>) -> Self {
        x.map_or(TCell::Null, TCell::from)
    }
}

/// A result table (JSON `tables` and a sheet of the same name).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Name.
    pub name: String,
    /// Column names (suffix rule of SPEC.md §3).
    pub columns: Vec<String>,
    /// Rows.
    pub rows: Vec<Vec<TCell>>,
}

/// One scalar result with its presentation.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultEntry {
    /// Key.
    pub key: String,
    /// Quantity.
    pub quantity: String,
    /// Unit.
    pub unit: String,
    /// Value (`None` = not available).
    pub value: Option<Scalar>,
    /// Note (e.g. the expected largest value beside a peak).
    pub note: String,
}

/// What a run produces.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutput {
    /// Scalar results in spec order, then the plugin formulas.
    pub results: Vec<ResultEntry>,
    /// Tables.
    pub tables: Vec<Table>,
    /// Warnings (console, `Log`, JSON).
    pub warnings: Vec<String>,
    /// Further `Log` lines (substitute models, grid counts, conventions).
    pub log: Vec<String>,
    /// The complete result workbook.
    pub workbook: Vec<SheetOut>,
}

/// The static facts of a workbook kind.
#[derive(Debug, Clone, Copy)]
pub struct KindInfo {
    /// CLI name, e.g. `short-term`.
    pub name: &'static str,
    /// Signature sheet name.
    pub signature: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The input sheets.
    pub sheets: &'static [SheetSpec],
    /// The scalar result keys in order.
    pub result_keys: &'static [ResultKey],
    /// The model ids it calls (see the registry).
    pub models: &'static [&'static str],
}

/// A workbook kind.
pub trait Kind: Sync {
    /// The kind's static facts.
    fn info(&self) -> &'static KindInfo;
    /// CLI name, e.g. `short-term`.
    fn name(&self) -> &'static str {
        self.info().name
    }
    /// Signature sheet name.
    fn signature(&self) -> &'static str {
        self.info().signature
    }
    /// One-line description.
    fn description(&self) -> &'static str {
        self.info().description
    }
    /// The input sheets.
    fn sheets(&self) -> &'static [SheetSpec] {
        self.info().sheets
    }
    /// The scalar result keys in order.
    fn result_keys(&self) -> &'static [ResultKey] {
        self.info().result_keys
    }
    /// The model ids it calls (see the registry).
    fn models(&self) -> &'static [&'static str] {
        self.info().models
    }
    /// Evaluates one case: the workbook with `overrides` of scalar input keys applied (none
    /// for the base case).
    ///
    /// # Errors
    /// Every input problem found.
    fn evaluate(
        &self,
        book: &Book,
        overrides: &[variants::Override],
    ) -> Result<RunOutput, Vec<Problem>>;
    /// Runs the base case and every variant of the optional `Variants` sheet.
    ///
    /// # Errors
    /// Every input problem found (a variant's problems are prefixed with its name).
    fn run(&self, book: &Book) -> Result<RunOutput, Vec<Problem>> {
        variants::run_with_variants(self, book)
    }
    /// The template workbook (example-filled, colour-coded), with the empty `Formulas` and
    /// `Variants` sheets every kind accepts.
    fn template(&self) -> Vec<SheetOut> {
        let mut out: Vec<SheetOut> = self
            .sheets()
            .iter()
            .map(|s| schema::render(s, schema::Fillin::Template))
            .collect();
        out.push(schema::render(
            &variants::VARIANTS_SHEET,
            schema::Fillin::Template,
        ));
        out
    }
}

/// Kinds of SPEC.md §2 and whether this version implements them.
pub static KIND_NAMES: &[(&str, &str)] = &[
    ("short-term", "Short_term_stat"),
    ("long-term-vbm", "Long term VBM"),
    ("availability", "Main"),
    ("operability", "Operability"),
    ("capsize-risk", "Capsize risk"),
];

/// The implemented kinds.
pub static KINDS: &[&dyn Kind] = &[
    &short_term::ShortTerm,
    &long_term_vbm::LongTermVbm,
    &availability::Availability,
    &operability::Operability,
    &capsize_risk::CapsizeRisk,
];

/// The implemented kind of this name.
pub fn by_name(name: &str) -> Option<&'static dyn Kind> {
    KINDS.iter().copied().find(|k| k.name() == name)
}

/// Finds the kind of a workbook from its signature sheet.
///
/// # Errors
/// No signature sheet, several, or the signature of a kind this version does not implement.
pub fn detect(book: &Book) -> Result<&'static dyn Kind, Problem> {
    let found: Vec<(&str, &str)> = KIND_NAMES
        .iter()
        .copied()
        .filter(|(_, sig)| book.sheet(sig).is_some())
        .collect();
    match found.as_slice() {
        [] => Err(Problem::general(format!(
            "no signature sheet found ({}); the workbook has the sheets {}",
            KIND_NAMES
                .iter()
                .map(|(k, s)| format!("'{s}' for {k}"))
                .collect::<Vec<_>>()
                .join(", "),
            book.sheet_names()
                .iter()
                .map(|s| format!("'{s}'"))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
        [(name, _)] => by_name(name).ok_or_else(|| {
            Problem::general(format!(
                "the {name} kind is specified but not implemented in seakeep {VERSION} yet"
            ))
        }),
        many => Err(Problem::general(format!(
            "the workbook has the signature sheets of several kinds: {}",
            many.iter()
                .map(|(k, s)| format!("'{s}' ({k})"))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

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
    let set = FormulaSet::parse(&sheet.name, &rows, variables)?;
    Ok((rows, set))
}

/// Evaluates the formulas with the inputs and results as variables and appends them to the
/// results.
///
/// # Errors
/// Evaluation problems.
pub fn append_formulas(
    results: &mut Vec<ResultEntry>,
    inputs: &Quantities,
    set: &FormulaSet,
) -> Result<(), Vec<Problem>> {
    if set.is_empty() {
        return Ok(());
    }
    let mut vars = inputs.clone();
    for r in results.iter() {
        vars.set(&r.key, r.value);
    }
    let values = set.evaluate(&vars)?;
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
        });
    }
    Ok(())
}

/// The variables a plugin formula may use: every scalar input key and every result key.
pub fn formula_variables(sheets: &[SheetSpec], keys: &[ResultKey]) -> Vec<String> {
    schema::input_keys(sheets)
        .into_iter()
        .chain(keys.iter().map(|k| k.key))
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

/// Result entries for `keys` with their values (`None` or non-finite = not available) and
/// empty notes.
pub fn result_entries(
    keys: &[ResultKey],
    values: impl IntoIterator<Item = Option<f64>>,
) -> Vec<ResultEntry> {
    keys.iter()
        .zip(values)
        .map(|(k, v)| ResultEntry {
            key: k.key.into(),
            quantity: k.quantity.into(),
            unit: k.unit.into(),
            value: v.filter(|x| x.is_finite()).map(Scalar::Number),
            note: String::new(),
        })
        .collect()
}

/// The input file name for the `Results` header.
pub fn input_name(book: &Book) -> String {
    book.path
        .file_name()
        .map(|f| f.to_string_lossy().to_string())
        .unwrap_or_default()
}

/// Echoes every input sheet the kind reads (required ones, and optional ones present), with
/// the values used: `records` gives each list sheet's records, `matrix` the scatter sheet's
/// matrix; sheets named in `skip` are left out.
pub fn echo_inputs(
    book: &Book,
    sheets: &[SheetSpec],
    params: &schema::Params,
    formula_rows: &[FormulaRow],
    records: &[(&str, &[schema::Record])],
    matrix: Option<(&str, &tables::Matrix)>,
    skip: &[&str],
) -> Vec<SheetOut> {
    sheets
        .iter()
        .filter(|spec| {
            (spec.required || book.sheet(spec.name).is_some()) && !skip.contains(&spec.name)
        })
        .map(|spec| {
            let recs = records
                .iter()
                .find(|(n, _)| *n == spec.name)
                .map_or(&[][..], |(_, r)| *r);
            let mx = matrix.filter(|(n, _)| *n == spec.name).map(|(_, m)| m);
            schema::render(spec, schema::Fillin::Echo(params, recs, formula_rows, mx))
        })
        .collect()
}

/// The `Results` sheet: a four-line header block, then `Key | Quantity | Value | Unit | Note`.
pub fn results_sheet(kind: &dyn Kind, input: &str, results: &[ResultEntry]) -> SheetOut {
    let mut s = SheetOut::new("Results");
    let header = [
        (
            "Model",
            format!("seakeep {} — {}", kind.name(), kind.description()),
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
        let cell = CellOut::new(v.clone(), Fill::Result);
        s.put(
            row,
            2,
            if matches!(v, Out::Number(_)) {
                cell.format("0.0000")
            } else {
                cell
            },
        );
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
    let rows: Vec<Vec<Out>> = t
        .rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| match c {
                    TCell::Num(x) => Out::Number(*x),
                    TCell::Text(t) => Out::Text(t.clone()),
                    TCell::Bool(b) => Out::Bool(*b),
                    TCell::Null => Out::Blank,
                })
                .collect()
        })
        .collect();
    s.table(0, &header, &rows, Fill::Result);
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
