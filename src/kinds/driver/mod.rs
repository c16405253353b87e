//! The one driver every workbook kind plugs into.
//!
//! A kind supplies three things (see [`Kind`]):
//! - [`Kind::read`]: the workbook, already read into typed parameters, lists and matrices
//!   by the schema, into the kind's typed input struct;
//! - [`Kind::compute`]: the typed input into the kind's typed output — the only place models
//!   are called;
//! - its result rows ([`Reported::RESULTS`]: key, quantity, unit, format and value together) and
//!   [`Kind::report`]: its tables (declared column by column with [`Col`]), charts (by column
//!   name) and any sheet of its own.
//!
//! Everything else is written once, here: the required sheets, the parameter tables with
//! defaults, the list and matrix tables, side inputs that replace a sheet, the `Formulas`
//! sheet, the input echo, the `Results` and `Log` sheets and the result document. Design
//! variants ([`self::variants`]) call [`evaluate_with`] once per variant; the evaluation of
//! the base case, with the variants' comparison added, is presented once by
//! [`present::present`] (the one place the result workbook is put together).

#[macro_use]
pub mod words;
pub mod charts;
pub mod columns;
pub mod inputs;
pub mod keep;
pub mod present;
pub mod progress;
pub mod render;
pub mod sheet_spec;
pub mod sheets;
pub mod types;
pub mod units;
pub mod variants;

use self::charts::{table_sheet_names, table_with_charts};
pub use self::charts::{Chart, Line};
use self::inputs::{InputDoc, MatrixDoc, SheetDoc};
pub use self::present::present;
use self::progress::Progress;
use self::sheet_spec::{Override, Param, Params, Record, SheetSpec};
use self::types::BookParts;
pub use self::types::Evaluation;
pub use self::types::{Detail, Fmt, Notes, SideInput, SideMode, SideOutput};
use self::types::{KindInfo, ResultEntry, RunOutput, TCell, Table};
use self::words::Word;
use super::common::keys::{key_of, message};
use crate::engine::formulas::FormulaSet;
use crate::engine::{Quantities, Scalar};
use crate::workbook::problem::ok_unless;
use crate::workbook::tables::{FormulaRow, Matrix};
use crate::workbook::write::{CellOut, Fill, Out, SheetOut};
use crate::workbook::{Book, Problem};
use std::path::Path;

/// One scalar result of a kind: key, quantity, unit, format and how its value (and, for a
/// peak, the expected largest value) follows from the kind's output.
pub struct ResultRow<O> {
    /// Key (the suffix fixes the unit).
    pub key: &'static str,
    /// Human-readable quantity.
    pub quantity: &'static str,
    /// Unit text.
    pub unit: &'static str,
    /// Presentation.
    pub format: Fmt,
    /// The value (`None` or non-finite = not available).
    pub value: fn(&O) -> Option<f64>,
    /// The expected largest value beside a most probable peak.
    pub expected: Option<fn(&O) -> Option<f64>>,
    /// The note when the value is not available (why).
    pub missing: &'static str,
    /// A yes/no result instead of a number: its value.
    pub verdict: Option<fn(&O) -> Option<bool>>,
}

impl<O> ResultRow<O> {
    /// A result row without an expected largest value.
    pub const fn new(
        key: &'static str,
        quantity: &'static str,
        unit: &'static str,
        format: Fmt,
        value: fn(&O) -> Option<f64>,
    ) -> Self {
        Self {
            key,
            quantity,
            unit,
            format,
            value,
            expected: None,
            missing: "",
            verdict: None,
        }
    }

    /// A yes/no result (a verdict): `true` or `false` in the JSON, yes or no in the workbook.
    pub const fn verdict(
        key: &'static str,
        quantity: &'static str,
        value: fn(&O) -> Option<bool>,
    ) -> Self {
        Self {
            key,
            quantity,
            unit: "—",
            format: Fmt::Real,
            value: |_| None,
            expected: None,
            missing: "",
            verdict: Some(value),
        }
    }

    /// The same row with a note saying why the value can be missing.
    pub const fn if_missing(mut self, note: &'static str) -> Self {
        self.missing = note;
        self
    }

    /// The same row with the expected largest value beside it.
    pub const fn with_expected(mut self, expected: fn(&O) -> Option<f64>) -> Self {
        self.expected = Some(expected);
        self
    }

    /// The result entry of this row for `out`.
    pub fn entry(&self, out: &O) -> ResultEntry {
        // Non-finite values are kept here so that the final check (`result_faults`) sees
        // them; it reports them and blanks them before anything is written.
        let value = match self.verdict {
            Some(v) => v(out).map(Scalar::Bool),
            None => (self.value)(out).map(Scalar::Number),
        };
        let expected = value.and(self.expected.and_then(|e| e(out)));
        let note = match value {
            None => self.missing.to_string(),
            Some(_) => String::new(),
        };
        ResultEntry {
            key: self.key.into(),
            quantity: self.quantity.into(),
            unit: self.unit.into(),
            value,
            note,
            format: self.format,
            expected,
        }
    }
}

/// One column of a result table: its JSON name (the suffix fixes the unit) and how a row
/// item gives its cell.
pub struct Col<R> {
    /// Column name.
    pub name: &'static str,
    /// The cell of a row item.
    pub value: fn(&R) -> TCell,
}

impl<R> Col<R> {
    /// A column.
    pub const fn new(name: &'static str, value: fn(&R) -> TCell) -> Self {
        Self { name, value }
    }
}

/// A result table built from its declared columns and one row item per row.
pub fn table<R, I: std::borrow::Borrow<R>>(
    name: &str,
    columns: &[Col<R>],
    items: impl IntoIterator<Item = I>,
) -> Table {
    Table {
        name: name.into(),
        columns: columns.iter().map(|c| c.name.to_string()).collect(),
        rows: items
            .into_iter()
            .map(|item| columns.iter().map(|c| (c.value)(item.borrow())).collect())
            .collect(),
    }
}

/// The result sheets added after a kind's own (the Log, and the comparison of design
/// variants): a user's sheet of the same name is copied under another.
const SHEETS_ADDED_LATER: [&str; 2] = ["Log", "Variants results"];

/// Numbers far below their column's largest are 0 in every output ([`Table::TINY`]): the
/// result tables of the parts, before the JSON and the workbook are made from them.
fn flush_noise(parts: &mut [Part]) {
    for part in parts {
        if let Part::Table(t, _) | Part::Shown(t, _) = part {
            t.flush_tiny();
        }
    }
}

/// One sheet after `Results`: a result table (also in the JSON) or a sheet of the kind's own.
pub enum Part {
    /// A result table with its charts.
    Table(Table, Vec<Chart>),
    /// A sheet that is not a JSON table (grids, guidance, chart data).
    Sheet(SheetOut),
    /// A result table shown on a sheet of the kind's own.
    Shown(Table, SheetOut),
}

/// What a kind reports beside its declared result rows.
#[derive(Default)]
pub struct Report {
    /// Results placed before the declared rows (e.g. one per mission).
    pub leading: Vec<ResultEntry>,
    /// The sheets after `Results`, in order.
    pub parts: Vec<Part>,
    /// The input keys that state the condition run (shown with their labels, values and
    /// units on the `Summary` and in the `Results` title).
    pub condition_keys: &'static [Param],
    /// The input tables that make up the condition (a scatter diagram, the speeds): their
    /// size, and for a short list its values.
    pub condition_tables: &'static [&'static str],
    /// Further condition lines of the kind's own, as label and text.
    pub condition: Vec<(String, String)>,
    /// The result keys shown on the `Summary` (the leading results are always shown): each
    /// names a result of the kind, or the run is an engine fault (a misspelt key fails every
    /// test of the kind's worked example instead of silently leaving the Summary short).
    pub headline: &'static [&'static str],
    /// The plugin formulas shown on the `Summary` when the `Formulas` sheet defines them (a
    /// user may delete a worked example's formula).
    pub headline_formulas: &'static [&'static str],
    /// The condition in a few words, appended to every chart title
    /// (e.g. "38 kn, μ 150°, Hs 2.5 m, Tz 6.5 s").
    pub chart_note: String,
    /// Criteria judged, for the `Summary`: what, the value, the limit, pass.
    pub checks: Vec<self::types::Check>,
}

/// A kind's output with its declared scalar results, in order.
pub trait Reported: Sized + 'static {
    /// The result rows.
    const RESULTS: &'static [ResultRow<Self>];
}

/// A workbook kind: read, compute, report. Registered in [`super::KINDS`].
pub trait Kind: Sync + 'static {
    /// The typed input.
    type Input: Sync;
    /// The typed output of the models, with its result rows.
    type Output: Reported;
    /// The static facts of the kind.
    const INFO: KindInfo;
    /// True when the kind reads the `Formulas` sheet itself (with its own variables) through
    /// [`ReadCtx::read_formulas`]; otherwise the driver reads it with every input and result
    /// key as a variable.
    const OWN_FORMULAS: bool = false;

    /// The typed input from the workbook's typed tables.
    ///
    /// # Errors
    /// Every input problem found, located.
    fn read(ctx: &mut ReadCtx<'_>) -> Result<Self::Input, Vec<Problem>>;

    /// The models: the only place they are called.
    ///
    /// # Errors
    /// Problems the models find in the input.
    fn compute(input: &Self::Input, notes: &mut Notes) -> Result<Self::Output, Vec<Problem>>;

    /// The leading results, tables, charts and own sheets.
    fn report(input: &Self::Input, out: &Self::Output) -> Report;

    /// What a design variant needs of [`Kind::report`]: its leading results and checks (by
    /// default the whole report; a kind with large tables builds only these).
    fn report_results(input: &Self::Input, out: &Self::Output) -> Report {
        Self::report(input, out)
    }

    /// Adjusts the formula variables taken from the inputs (e.g. a value normalised by the
    /// model); by default the values used as read.
    fn formula_inputs(_input: &Self::Input, _q: &mut Quantities) {}

    /// The template workbook.
    fn template() -> Vec<SheetOut> {
        default_template(Self::INFO.sheets)
    }
}

/// The template sheets of a kind: every sheet in the colour code with its examples, and the
/// empty `Variants` sheet every kind accepts.
pub fn default_template(sheets: &[SheetSpec]) -> Vec<SheetOut> {
    sheets
        .iter()
        .map(|s| render::render(s, render::Fillin::Template))
        .chain([render::render(
            &self::variants::VARIANTS_SHEET,
            render::Fillin::Template,
        )])
        .collect()
}

/// What [`Kind::read`] reads from: the workbook's typed parameters (defaults applied), lists
/// and matrices, its side files, and the notes so far.
pub struct ReadCtx<'a> {
    /// The workbook.
    pub book: &'a Book,
    /// The variant's overrides (empty for the base case).
    pub overrides: &'a [Override],
    /// The parameters, typed, range-checked, defaults applied.
    pub params: Params,
    /// Notes for the Log.
    pub notes: Notes,
    info: &'static KindInfo,
    lists: Vec<(&'static str, Vec<Record>, String)>,
    matrices: Vec<(&'static str, Matrix)>,
    formula_rows: Vec<FormulaRow>,
    formulas: Option<FormulaSet>,
}

impl<'a> ReadCtx<'a> {
    /// Reads every table of the kind's sheets, collecting every problem.
    fn new(
        book: &'a Book,
        overrides: &'a [Override],
        info: &'static KindInfo,
        formula_vars: Option<Vec<String>>,
    ) -> Result<Self, Vec<Problem>> {
        missing_sheets(book, info)?;
        let mut problems = Vec::new();
        let p = &mut problems;
        let params = sheets::take(sheet_spec::read_params(book, info.sheets, overrides), p);
        let mut lists = Vec::new();
        let mut matrices = Vec::new();
        for spec in info.sheets {
            let side = info.side_inputs.iter().find(|s| s.sheet() == spec.name);
            if let (Some(s), Some(path)) = (side, side.and_then(|s| book.side_files.get(s.name))) {
                if let SideMode::ReplacesList(_) = s.mode {
                    if let Some(r) = sheets::take(side_list(path, spec), p) {
                        lists.push(r);
                    }
                }
                continue;
            }
            if sheet_spec::has_list(spec) {
                if let Some(r) = sheets::take(sheet_spec::read_list(book, spec), p) {
                    lists.push((spec.name, r, sheet_name(book, spec.name)));
                }
            }
            if sheet_spec::has_matrix(spec) {
                match sheets::take(sheet_spec::read_matrix(book, spec), p) {
                    Some(Some(m)) => matrices.push((spec.name, m)),
                    Some(None) if spec.required => {
                        p.push(Problem::sheet(spec.name, "no matrix table"));
                    }
                    _ => {}
                }
            }
        }
        let mut formula_rows = Vec::new();
        let mut formulas = None;
        if let Some(vars) = formula_vars {
            if let Some((rows, set)) = sheets::take(sheets::read_formulas(book, &vars), p) {
                formula_rows = rows;
                formulas = Some(set);
            }
        }
        match params {
            Some(mut params) if problems.is_empty() => {
                sheet_spec::apply_defaults(&mut params, info.sheets);
                Ok(Self {
                    book,
                    overrides,
                    params,
                    notes: Notes::default(),
                    info,
                    lists,
                    matrices,
                    formula_rows,
                    formulas,
                })
            }
            _ => Err(problems),
        }
    }

    /// The matrix of a sheet, if it has one.
    pub fn matrix_of(&self, sheet: &str) -> Option<&Matrix> {
        self.matrices
            .iter()
            .find(|(n, _)| *n == sheet)
            .map(|(_, m)| m)
    }

    /// The formula rows read.
    pub fn formula_rows(&self) -> &[FormulaRow] {
        &self.formula_rows
    }

    /// The records of a list sheet (empty when the optional sheet is absent).
    pub fn list(&self, sheet: &str) -> &[Record] {
        self.lists
            .iter()
            .find(|(n, _, _)| *n == sheet)
            .map_or(&[], |(_, r, _)| r.as_slice())
    }

    /// The records of a list sheet and where they came from (the sheet, or the side file that
    /// replaced it), at most `max` of them: more is a problem naming how many and the limit
    /// (`what`: "offset points", "waves").
    ///
    /// # Errors
    /// More than `max` records.
    pub fn bounded_list(
        &self,
        sheet: &str,
        max: usize,
        what: &str,
    ) -> Result<(&[Record], String), Vec<Problem>> {
        let (recs, source) = (self.list(sheet), self.list_source(sheet));
        if recs.len() > max {
            return Err(vec![Problem::sheet(
                &source,
                format!("{} {what}: seakeep reads at most {max}", recs.len()),
            )]);
        }
        Ok((recs, source))
    }

    /// The name to cite for a list sheet's problems: the sheet's own spelling in the
    /// workbook, or the side file that replaced it.
    pub fn list_source(&self, sheet: &str) -> String {
        self.lists
            .iter()
            .find(|(n, _, _)| *n == sheet)
            .map_or_else(|| sheet_name(self.book, sheet), |(_, _, s)| s.clone())
    }

    /// True when a side file replaced the sheet's list.
    pub fn from_side_file(&self, name: &str) -> bool {
        self.book.side_files.contains_key(name)
    }

    /// The matrix of a matrix sheet.
    ///
    /// # Errors
    /// The sheet has no matrix (only for an optional sheet; a required one is checked on
    /// reading).
    pub fn matrix(&self, sheet: &str) -> Result<&Matrix, Vec<Problem>> {
        self.matrices
            .iter()
            .find(|(n, _)| *n == sheet)
            .map(|(_, m)| m)
            .ok_or_else(|| vec![Problem::sheet(sheet, "no matrix table")])
    }

    /// A variant-only switch ([`sheet_spec::VARIANT_ONLY_KEYS`]) of this variant: false when not
    /// set (and in the base case).
    pub fn variant_switch(&self, p: &Param) -> bool {
        self.overrides
            .iter()
            .find(|o| o.key == p.key)
            .is_some_and(|o| crate::workbook::coerce::switch(&o.value).unwrap_or(false))
    }

    /// A number of the base case (the workbook without this variant's overrides).
    pub fn base_num(&self, p: &Param) -> Option<f64> {
        match self.overrides.iter().find(|o| o.key == p.key) {
            None => self.params.num(p),
            Some(_) => {
                let mut base = sheet_spec::read_params(self.book, self.info.sheets, &[]).ok()?;
                sheet_spec::apply_defaults(&mut base, self.info.sheets);
                base.num(p)
            }
        }
    }

    /// The input sheets of the kind being read (their declarations).
    pub fn input_sheets(&self) -> &'static [SheetSpec] {
        self.info.sheets
    }

    /// The workbook's own spelling of a sheet name.
    pub fn sheet_name(&self, name: &str) -> String {
        sheet_name(self.book, name)
    }

    /// A side file given on the command line.
    pub fn side_file(&self, name: &str) -> Option<&Path> {
        self.book.side_files.get(name).map(|p| p.as_path())
    }

    /// A number parameter (given or defaulted).
    ///
    /// # Errors
    /// The key has no number (a schema without a default for an optional key).
    pub fn num(&self, p: &Param) -> Result<f64, Vec<Problem>> {
        self.params
            .num(p)
            .ok_or_else(|| vec![self.at(p, format!("'{}' needs a number", p.key))])
    }

    /// A yes/no parameter (given or defaulted).
    ///
    /// # Errors
    /// The key has no value.
    pub fn switch(&self, p: &Param) -> Result<bool, Vec<Problem>> {
        self.params
            .switch(p)
            .ok_or_else(|| vec![self.at(p, format!("'{}' needs yes or no", p.key))])
    }

    /// An enumeration parameter as its typed value.
    ///
    /// # Errors
    /// The key has no word or a word the type does not know (naming the allowed words).
    pub fn word<T: Word>(&self, p: &Param) -> Result<T, Vec<Problem>> {
        let w = self.params.word(p).unwrap_or_default();
        T::from_word(w).ok_or_else(|| {
            vec![self.at(
                p,
                format!(
                    "'{}' must be one of {}, found \"{w}\"",
                    p.key,
                    T::WORDS.join(", ")
                ),
            )]
        })
    }

    /// A problem located at the cell a key was read from (or its signature sheet).
    pub fn at(&self, p: &Param, message: impl Into<String>) -> Problem {
        self.at_key(p.key, message)
    }

    /// [`ReadCtx::at`] by the key's name (a model quantity's key).
    fn at_key(&self, key: &str, message: impl Into<String>) -> Problem {
        self.params.located_key(key, self.info.signature, message)
    }

    /// A model's validation error located at the cell of the key it is about.
    pub fn model(&self, e: &crate::models::ModelError) -> Problem {
        self.at_key(key_of(e.quantity), message(e))
    }

    /// Reads the `Formulas` sheet with `known` as the variables (kinds with
    /// [`Kind::OWN_FORMULAS`]); the set becomes the one reported unless
    /// [`ReadCtx::report_formulas`] replaces it.
    ///
    /// # Errors
    /// Every problem of the formula table.
    pub fn read_formulas(&mut self, known: &[String]) -> Result<FormulaSet, Vec<Problem>> {
        let (rows, set) = sheets::read_formulas(self.book, known)?;
        self.formula_rows = rows;
        self.formulas = Some(set.clone());
        Ok(set)
    }

    /// The formulas evaluated after the models and reported as results.
    pub fn report_formulas(&mut self, set: FormulaSet) {
        self.formulas = Some(set);
    }
}

/// A warning for every sheet of the workbook whose name is close to a sheet the kind reads
/// (e.g. `Formulás` for `Formulas`): such a sheet is not read — also when the sheet it is
/// close to is there too (a template's empty `Formulas` beside the user's `Formulás`), where
/// the user's rows would otherwise be left out without a word.
fn misspelt_sheets(book: &Book, info: &KindInfo) -> Vec<String> {
    let names = book.sheet_names();
    let known: Vec<&str> = info
        .sheets
        .iter()
        .map(|s| s.name)
        .chain([self::variants::VARIANTS_SHEET.name])
        .collect();
    // the distance counts characters (an accent is one), on lower case
    let close = |n: &str, k: &str| strsim::levenshtein(&n.to_lowercase(), &k.to_lowercase()) <= 2;
    names
        .iter()
        .filter(|n| !known.iter().any(|k| k.eq_ignore_ascii_case(n.trim())))
        .filter_map(|n| {
            let near = known.iter().find(|k| close(n.trim(), k))?;
            Some(if book.sheet(near).is_some() {
                format!(
                    "the sheet '{n}' is not read: the kind reads '{near}', which is also in the workbook (a sheet is read by its exact name; merge the two)"
                )
            } else {
                format!(
                    "the sheet '{n}' is not read: did you mean '{near}'? (a sheet is read by its exact name)"
                )
            })
        })
        .collect()
}

/// Every required sheet is there (or replaced by its side file).
fn missing_sheets(book: &Book, info: &KindInfo) -> Result<(), Vec<Problem>> {
    let replaced = |name: &str| {
        info.side_inputs
            .iter()
            .any(|s| s.sheet() == name && book.side_files.contains_key(s.name))
    };
    let missing: Vec<Problem> = info
        .sheets
        .iter()
        .filter(|s| s.required && book.sheet(s.name).is_none() && !replaced(s.name))
        .map(|s| {
            let side = info
                .side_inputs
                .iter()
                .find(|i| i.sheet() == s.name)
                .map(|i| format!(" (or give --{} FILE.csv)", i.name))
                .unwrap_or_default();
            // at the sheet: a JSON document's problem is then located at /sheets/NAME
            Problem::sheet(
                s.name,
                format!(
                    "the required sheet '{}' is missing{side} (sheets found: {})",
                    s.name,
                    book.sheet_names().join(", ")
                ),
            )
        })
        .collect();
    ok_unless(missing, ())
}

fn sheet_name(book: &Book, name: &str) -> String {
    book.sheet(name)
        .map_or_else(|| name.to_string(), |s| s.name.clone())
}

/// Reads a side CSV as the list table of `spec`, problems cited as `file.csv!C3`.
fn side_list(
    path: &Path,
    spec: &SheetSpec,
) -> Result<(&'static str, Vec<Record>, String), Vec<Problem>> {
    let name = path.file_name().map_or_else(
        || path.display().to_string(),
        |f| f.to_string_lossy().to_string(),
    );
    let sheet = crate::workbook::csv::to_sheet(path, spec.name).map_err(|p| vec![p])?;
    let book = Book {
        path: path.to_path_buf(),
        sheets: vec![sheet],
        side_files: Default::default(),
        warnings: Vec::new(),
    };
    let recs = sheet_spec::read_list(&book, spec).map_err(|ps| {
        ps.into_iter()
            .map(|mut p| {
                p.sheet = Some(name.clone());
                p
            })
            .collect::<Vec<_>>()
    })?;
    Ok((spec.name, recs, name))
}

/// Evaluates one case of kind `K`: the workbook with `overrides` applied, presented.
///
/// # Errors
/// Every input problem found.
pub fn evaluate<K: Kind>(book: &Book, overrides: &[Override]) -> Result<RunOutput, Vec<Problem>> {
    evaluate_with::<K>(book, overrides, Detail::Full, &Progress::new())
        .map(|ev| present::present(ev, &K::INFO))
}

/// Evaluates one case of kind `K` with the detail wanted, reporting to `progress`: its
/// output and what its workbook is built from, for [`present::present`] (after the design
/// variants have added theirs).
///
/// # Errors
/// Every input problem found.
pub fn evaluate_with<K: Kind>(
    book: &Book,
    overrides: &[Override],
    detail: Detail,
    progress: &Progress,
) -> Result<Evaluation, Vec<Problem>> {
    let info = &K::INFO;
    let keys: Vec<&'static str> = <K::Output as Reported>::RESULTS
        .iter()
        .map(|r| r.key)
        .collect();
    let vars = (!K::OWN_FORMULAS).then(|| sheets::formula_variables(info.sheets, &keys));
    let mut ctx = ReadCtx::new(book, overrides, info, vars)?;
    ctx.notes.warnings.extend(book.warnings.iter().cloned());
    ctx.notes.warnings.extend(misspelt_sheets(book, info));
    let input = K::read(&mut ctx)?;
    let mut notes = std::mem::take(&mut ctx.notes);
    notes.progress = progress.clone();
    let output = K::compute(&input, &mut notes)?;
    let mut report = match detail {
        Detail::Results => K::report_results(&input, &output),
        Detail::Full | Detail::Workbook | Detail::Json => K::report(&input, &output),
    };
    let mut results = std::mem::take(&mut report.leading);
    let n_leading = results.len();
    results.extend(
        <K::Output as Reported>::RESULTS
            .iter()
            .map(|r| r.entry(&output)),
    );
    // Before the plugin formulas: a non-finite formula value is the user's input error,
    // reported by the formula evaluation with its cell; a model's is the engine's fault.
    let mut faults = result_faults(&mut results);
    faults.extend(headline_faults(&results, report.headline));
    if let Some(set) = &ctx.formulas {
        let mut q = sheets::input_quantities(&ctx.params, info.sheets);
        K::formula_inputs(&input, &mut q);
        let sheet = ctx.sheet_name("Formulas");
        sheets::append_formulas(&mut results, &q, set, (&ctx.formula_rows, &sheet))?;
    }
    let run = Evaluated {
        faults,
        results,
        n_leading,
        report,
        notes,
    };
    Ok(match detail {
        Detail::Results => Evaluation {
            output: run.results_only(&ctx, info),
            book: None,
        },
        Detail::Json | Detail::Full | Detail::Workbook => run.for_presentation(book, &ctx, detail),
    })
}

/// The parts of a report laid out: the result tables (the JSON's), the names of the sheets
/// after `Results` and, when built, those sheets.
struct LaidOut {
    tables: Vec<Table>,
    sheets: Vec<SheetOut>,
    names: Vec<String>,
}

/// Lays out the parts of a report, building their sheets (each table with its charts) when
/// `build`: one walk for the JSON-only and the workbook runs, so that their tables and sheet
/// names cannot drift apart.
fn lay_out(parts: Vec<Part>, chart_note: &str, build: bool) -> LaidOut {
    let mut out = LaidOut {
        tables: Vec::new(),
        sheets: Vec::new(),
        names: Vec::new(),
    };
    for part in parts {
        match part {
            Part::Table(t, charts) if build => {
                let made = table_with_charts(&t, &charts, chart_note);
                out.names.extend(made.iter().map(|s| s.name.clone()));
                out.sheets.extend(made);
                out.tables.push(t);
            }
            Part::Table(t, charts) => {
                out.names.extend(table_sheet_names(&t, &charts));
                out.tables.push(t);
            }
            Part::Sheet(s) => {
                out.names.push(s.name.clone());
                out.sheets.extend(build.then_some(s));
            }
            Part::Shown(t, s) => {
                out.names.push(s.name.clone());
                out.sheets.extend(build.then_some(s));
                out.tables.push(t);
            }
        }
    }
    out
}

/// What a run computed, before it is presented: the results (the kind's leading ones first),
/// the engine's faults, the kind's report and the notes.
struct Evaluated {
    faults: Vec<String>,
    results: Vec<ResultEntry>,
    n_leading: usize,
    report: Report,
    notes: Notes,
}

impl Evaluated {
    /// The results, the notes and the checks, no tables (a sweep's variant).
    fn results_only(self, ctx: &ReadCtx<'_>, info: &KindInfo) -> RunOutput {
        RunOutput {
            faults: self.faults,
            results: self.results,
            warnings: self.notes.warnings,
            log: self.notes.log,
            defaults: defaults_applied(&ctx.params, info),
            checks: self.report.checks,
            ..RunOutput::default()
        }
    }

    /// The output of a run with its tables, headline keys and Log lines (the JSON document's)
    /// and, unless `detail` is [`Detail::Json`], what its workbook is built from: the sheets
    /// after `Results`, the input as used, the user's other sheets and the Summary's facts.
    fn for_presentation(mut self, book: &Book, ctx: &ReadCtx<'_>, detail: Detail) -> Evaluation {
        let info = ctx.info;
        let build = matches!(detail, Detail::Full | Detail::Workbook);
        flush_noise(&mut self.report.parts);
        let parts = std::mem::take(&mut self.report.parts);
        let LaidOut {
            tables,
            sheets: mut after,
            names,
        } = lay_out(parts, &self.report.chart_note, build);
        let mut echoes = if build { echo(ctx) } else { Vec::new() };
        for s in after.iter_mut().chain(echoes.iter_mut()) {
            mark_data_sheet(s);
        }
        let taken: Vec<&str> = ["Summary", "Results"]
            .into_iter()
            .chain(names.iter().map(String::as_str))
            .chain(echoed(ctx).map(|spec| spec.name))
            .chain(SHEETS_ADDED_LATER)
            .collect();
        let others = if build {
            extra_sheets(book, info, &taken, &mut self.notes.log)
        } else {
            extra_sheet_names(book, info, &taken, &mut self.notes.log);
            Vec::new()
        };
        let keys: Vec<&str> = self
            .report
            .headline
            .iter()
            .chain(self.report.headline_formulas)
            .copied()
            .collect();
        let headline: Vec<usize> = sheets::headline(&self.results, self.n_leading, &keys);
        let parts = build.then(|| BookParts {
            input_name: sheets::input_name(book),
            ship: sheets::ship_lines(&ctx.params, info.sheets, &self.results),
            condition: condition(ctx, info, &mut self.report),
            headline: headline.clone(),
            tables: after,
            echoes,
            others,
            variants: None,
        });
        let output = RunOutput {
            faults: self.faults,
            headline: headline
                .iter()
                .filter_map(|&i| self.results.get(i).map(|r| r.key.clone()))
                .collect(),
            results: self.results,
            tables,
            warnings: self.notes.warnings,
            log: self.notes.log,
            defaults: defaults_applied(&ctx.params, info),
            checks: self.report.checks,
            inputs: match detail {
                Detail::Full | Detail::Json => input_doc(ctx, info),
                Detail::Workbook | Detail::Results => InputDoc::default(),
            },
            ..RunOutput::default()
        };
        Evaluation {
            output,
            book: parts,
        }
    }
}

/// The condition run, for the Summary and the Results title: the kind's condition keys with
/// their values, the size of its condition tables (and a short list's values), then the
/// kind's own lines.
fn condition(ctx: &ReadCtx<'_>, info: &KindInfo, report: &mut Report) -> Vec<(String, String)> {
    let mut condition = sheets::condition_lines(&ctx.params, info.sheets, report.condition_keys);
    for t in report.condition_tables {
        if let Some(m) = ctx.matrix_of(t) {
            let p = match m.period_kind {
                crate::workbook::tables::PeriodKind::Tz => "Tz",
                crate::workbook::tables::PeriodKind::Tp => "Tp",
            };
            condition.push((
                format!("sea states ('{t}')"),
                format!("{} Hs × {} {p} cells", m.hs.len(), m.periods.len()),
            ));
        } else {
            condition.push((format!("'{t}'"), sheets::list_summary(ctx.list(t))));
        }
    }
    condition.append(&mut report.condition);
    condition
}

/// The document of the base case as read by `ctx`.
fn input_doc(ctx: &ReadCtx<'_>, info: &KindInfo) -> InputDoc {
    let mut doc = InputDoc {
        kind: info.name.to_string(),
        ..InputDoc::default()
    };
    for spec in info.sheets {
        let side = info.side_inputs.iter().find(|s| s.sheet() == spec.name);
        let side_path = side.and_then(|s| ctx.side_file(s.name).map(|p| (s, p)));
        if let Some((s, p)) = side_path {
            if matches!(s.mode, SideMode::Streamed(_)) {
                // absolute, so that the document runs from any folder
                let p = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
                doc.side_files.push((s.name.to_string(), p));
                continue;
            }
        }
        if ctx.book.sheet(spec.name).is_none() && side_path.is_none() {
            continue;
        }
        let mut sheet = SheetDoc {
            name: spec.name.to_string(),
            ..SheetDoc::default()
        };
        for r in inputs::param_rows(spec) {
            if let sheet_spec::Row::Param(p) = r {
                if let (Some(v), Some(sheet_spec::Origin::Cell(..))) =
                    (ctx.params.get(p), ctx.params.origin(p))
                {
                    sheet.params.push((p.key.to_string(), inputs::entered(v)));
                }
            }
        }
        if let Some(list) = sheet_spec::list_of(spec) {
            let rows = ctx
                .list(spec.name)
                .iter()
                .map(|rec| {
                    list.columns
                        .iter()
                        .filter_map(|c| match rec.values.get(c.key) {
                            Some(Some(v)) => Some((c.key.to_string(), inputs::entered(v))),
                            _ => None,
                        })
                        .collect()
                })
                .collect();
            sheet.rows = Some(rows);
        }
        if let Some(m) = ctx.matrix_of(spec.name) {
            sheet.matrix = Some(MatrixDoc {
                periods_are_tp: m.period_kind == crate::workbook::tables::PeriodKind::Tp,
                hs: m.hs.clone(),
                periods: m.periods.clone(),
                values: m.values.clone(),
            });
        }
        if let sheet_spec::Content::Formulas = spec.content {
            sheet.formulas = Some(
                ctx.formula_rows()
                    .iter()
                    .map(|f| {
                        [
                            f.name.clone(),
                            f.expression.clone(),
                            f.unit.clone(),
                            f.description.clone(),
                        ]
                    })
                    .collect(),
            );
        }
        doc.sheets.push(sheet);
    }
    doc
}

/// The input keys that took their default or a value derived from another input (the hull's
/// draught), with the value taken, in the kind's order.
fn defaults_applied(params: &sheet_spec::Params, info: &KindInfo) -> Vec<(String, Out)> {
    sheet_spec::input_keys(info.sheets)
        .into_iter()
        .filter(|k| {
            matches!(
                params.origin_key(k),
                Some(sheet_spec::Origin::Default | sheet_spec::Origin::Derived(_))
            )
        })
        .filter_map(|k| params.get_key(k).map(|v| (k.to_string(), v.out())))
        .collect()
}

/// Rows printed of a data sheet (a long table few people print: samples, per-cell detail).
pub const DATA_SHEET_PRINT_ROWS: u32 = 60;

/// A sheet longer than 250 rows is a data sheet: its print area is its first
/// [`DATA_SHEET_PRINT_ROWS`] rows (the whole table stays in the workbook and the JSON), so a
/// result prints in tens of pages, not hundreds.
fn mark_data_sheet(s: &mut SheetOut) {
    let rows = s.cells.iter().map(|(r, _, _)| *r).max().unwrap_or(0);
    if rows > 250 && s.print_rows.is_none() {
        s.print_rows = Some(DATA_SHEET_PRINT_ROWS);
    }
}

/// The input sheets that are echoed into the result workbook (each under its own name).
fn echoed<'a>(ctx: &'a ReadCtx<'_>) -> impl Iterator<Item = &'a SheetSpec> + 'a {
    ctx.info.sheets.iter().filter(|spec| {
        (spec.required || ctx.book.sheet(spec.name).is_some())
            && !ctx.info.not_echoed.contains(&spec.name)
            && !ctx
                .info
                .side_inputs
                .iter()
                .any(|s| s.sheet() == spec.name && ctx.from_side_file(s.name))
    })
}

/// The echo of every input sheet read, with the values used.
fn echo(ctx: &ReadCtx<'_>) -> Vec<SheetOut> {
    echoed(ctx)
        .map(|spec| {
            let recs = ctx.list(spec.name);
            let mx = ctx
                .matrices
                .iter()
                .find(|(n, _)| *n == spec.name)
                .map(|(_, m)| m);
            let mut s = render::render(
                spec,
                render::Fillin::Echo(&ctx.params, recs, &ctx.formula_rows, mx),
            );
            if let Some(user) = ctx.book.sheet(spec.name) {
                keep::keep_user_text(&mut s, user, spec, &ctx.params);
            }
            s
        })
        .collect()
}

/// The user's sheets that the kind does not read, each with the name it gets in the result
/// workbook (" (input)" added when a result sheet already has it) and its Log line.
fn extra_sheet_names<'b>(
    book: &'b Book,
    info: &KindInfo,
    taken: &[&str],
    log: &mut Vec<String>,
) -> Vec<(&'b crate::workbook::read::Sheet, String)> {
    let known = |n: &str| {
        info.sheets
            .iter()
            .map(|s| s.name)
            .chain([self::variants::VARIANTS_SHEET.name])
            .any(|k| k.eq_ignore_ascii_case(n.trim()))
    };
    let mut out = Vec::new();
    for sheet in book.sheets.iter().filter(|s| !known(&s.name)) {
        let mut name = sheet.name.clone();
        if taken.iter().any(|t| t.eq_ignore_ascii_case(&name)) {
            name = format!("{} (input)", name.chars().take(22).collect::<String>());
        }
        log.push(format!(
            "sheet '{}' is not read by the {} kind; copied into the result workbook as '{name}' (values only)",
            sheet.name, info.name
        ));
        out.push((sheet, name));
    }
    out
}

/// The user's sheets that the kind does not read, copied as values (after the echoes),
/// each with a Log line ([`extra_sheet_names`]).
fn extra_sheets(
    book: &Book,
    info: &KindInfo,
    taken: &[&str],
    log: &mut Vec<String>,
) -> Vec<SheetOut> {
    let mut out = Vec::new();
    for (sheet, name) in extra_sheet_names(book, info, taken, log) {
        let mut s = SheetOut::new(name.as_str());
        for ((r, c), v) in sheet.cells() {
            if let Ok(c) = u16::try_from(*c) {
                s.put(*r, c, CellOut::new(v.to_out(), Fill::Plain));
            }
        }
        let mut at = keep::index(&s);
        for ((r, c), text) in sheet.comments() {
            if let Ok(c) = u16::try_from(*c) {
                keep::attach_comment(&mut s, &mut at, *r, c, text);
            }
        }
        s.fit_widths();
        out.push(s);
    }
    out
}

/// A number cell of a table (`None`/non-finite = blank).
pub fn num(x: impl Into<TCell>) -> TCell {
    x.into()
}

/// A text cell.
pub fn text(s: impl Into<String>) -> TCell {
    TCell::Text(s.into())
}

/// A result entry outside the declared rows (e.g. one per mission).
pub fn entry(
    key: String,
    quantity: String,
    unit: &str,
    format: Fmt,
    value: Option<f64>,
    note: String,
) -> ResultEntry {
    ResultEntry {
        key,
        quantity,
        unit: unit.into(),
        value: value.map(Scalar::Number),
        note,
        format,
        expected: None,
    }
}

/// The headline keys that name no result of the kind (checked before the plugin formulas are
/// added): each an engine fault.
fn headline_faults(results: &[ResultEntry], keys: &[&str]) -> Vec<String> {
    keys.iter()
        .filter(|k| !results.iter().any(|r| r.key == **k))
        .map(|k| format!("the Summary's headline names '{k}', which is no result of the kind"))
        .collect()
}

/// The final check of every computed scalar result: a NaN or an infinity, or a probability
/// outside [0, 1], is a fault of the engine (the input was validated), never something to
/// write. Each fault is described and the offending value blanked.
///
/// # Examples
///
/// ```
/// use seakeep::engine::Scalar;
/// use seakeep::kinds::driver::{entry, result_faults};
/// use seakeep::kinds::driver::types::Fmt;
///
/// let mut rows = vec![
///     entry("p".into(), "a probability".into(), "—", Fmt::Probability, Some(1.5), String::new()),
///     entry("x".into(), "a length".into(), "m", Fmt::Real, Some(f64::NAN), String::new()),
///     entry("y".into(), "a length".into(), "m", Fmt::Real, Some(2.0), String::new()),
/// ];
/// let faults = result_faults(&mut rows);
/// assert_eq!(faults.len(), 2);
/// assert!(rows[1].value.is_none());
/// assert_eq!(rows[2].value, Some(Scalar::Number(2.0)));
/// ```
pub fn result_faults(results: &mut [ResultEntry]) -> Vec<String> {
    /// Rounding allowance on a probability computed as 1 − exp(−x) or a sum of terms.
    const SLACK: f64 = 1e-9;
    let mut faults = Vec::new();
    for r in results.iter_mut() {
        let Some(Scalar::Number(x)) = r.value else {
            continue;
        };
        if !x.is_finite() {
            faults.push(format!(
                "result '{}' ({}) is {x}, not a number",
                r.key, r.quantity
            ));
            r.value = None;
        } else if r.format == Fmt::Probability && !(-SLACK..=1.0 + SLACK).contains(&x) {
            faults.push(format!(
                "result '{}' ({}) is {x:e}, outside [0, 1] for a probability",
                r.key, r.quantity
            ));
            r.value = None;
        }
    }
    faults
}

#[cfg(test)]
#[path = "tests/faults.rs"]
mod tests;
