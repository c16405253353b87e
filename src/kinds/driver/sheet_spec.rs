//! Workbook schemas: sheets, keys, units, defaults and ranges of a kind. The template writer,
//! the reader and the echo of the inputs in the result workbook all use the same schema, so
//! they cannot drift (docs/CONTRACT.md §4).

use crate::engine::formulas::{closest, did_you_mean};
use crate::workbook::problem::ok_unless;
use crate::workbook::tables::{self, PARAM_HEADER};
use crate::workbook::write::Out;
use crate::workbook::{coerce, Book, Problem, Value};
use std::collections::HashMap;

/// A bound of a numeric range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound.
    Open,
    /// ≥ or ≤ the value.
    Incl(f64),
    /// > or < the value.
    Excl(f64),
}

/// The type of a value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ty {
    /// A number with a range.
    Number(Bound, Bound),
    /// A number that is 0 or positive (`roll_period_s`).
    ZeroOrPositive,
    /// A yes/no switch.
    Switch,
    /// One word of a list.
    Word(&'static [&'static str]),
    /// A name (text).
    Name,
}

/// The default of a key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Default {
    /// Required: no default.
    Required,
    /// A number.
    Num(f64),
    /// A word of an enumeration.
    Word(&'static str),
    /// A switch value.
    Switch(bool),
    /// The value of another key.
    Key(&'static Param),
    /// Computed by the model; the text says how.
    Computed(&'static str),
}

/// The example value a template writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Example {
    /// A number.
    Num(f64),
    /// A word or name.
    Text(&'static str),
    /// A switch.
    Switch(bool),
    /// Left empty (optional keys whose default is another key or computed).
    Empty,
}

/// One input key of a parameter table: its one declaration — name, label, unit, type and
/// range, plausible range, default, the template's example and note, and whether the Summary
/// shows it. Kinds read a key through its declaration (`ctx.num(&LPP_M)`), so a misspelt key
/// does not compile; a kind that shows a shared key with its own example or default derives
/// it (`LPP_M.example(…)`, `.with_default(…)`), keeping the key, type and ranges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// Key (snake_case; the suffix fixes the unit).
    pub key: &'static str,
    /// Human-readable name (column B).
    pub label: &'static str,
    /// Unit text (column D).
    pub unit: &'static str,
    /// Type and range.
    pub ty: Ty,
    /// Default.
    pub default: Default,
    /// Template value.
    pub example: Example,
    /// Note (column E).
    pub note: &'static str,
    /// The plausible range (lower, upper) of a physical input: a value outside is refused with
    /// the range, whatever its type allows.
    pub plausible: Option<(f64, f64)>,
    /// Shown among the ship particulars of the Summary.
    pub summary: bool,
    /// Required unless this other key is given (`displacement_t` or `block_coefficient`):
    /// the reader asks for one of the two with the other missing keys, at the key's cell.
    pub or_given: Option<&'static str>,
    /// Required unless a hull is given, which then gives the value (a ship's draught,
    /// breadth and GM in the roll simulator): the kind that reads a hull asks for it, at its
    /// cell, when there is none.
    pub unless_hull: bool,
}

impl Param {
    /// A key with its label, unit, type and default (no example, no note).
    pub const fn new(
        key: &'static str,
        label: &'static str,
        unit: &'static str,
        ty: Ty,
        default: Default,
    ) -> Self {
        Self {
            key,
            label,
            unit,
            ty,
            default,
            example: Example::Empty,
            note: "",
            plausible: None,
            summary: false,
            or_given: None,
            unless_hull: false,
        }
    }
    /// The same key, required unless `other` is given (exactly one of the two).
    pub const fn or_given(mut self, other: &'static str) -> Self {
        self.or_given = Some(other);
        self
    }
    /// The same key with the template's example value and its note.
    pub const fn example(mut self, example: Example, note: &'static str) -> Self {
        self.example = example;
        self.note = note;
        self
    }
    /// The same key with another label (a kind's own wording).
    pub const fn label(mut self, label: &'static str) -> Self {
        self.label = label;
        self
    }
    /// The same key, required unless a hull is given: `how` (the default shown) says what the
    /// hull gives.
    pub const fn unless_hull(mut self, how: &'static str) -> Self {
        self.default = Default::Computed(how);
        self.unless_hull = true;
        self
    }
    /// The same key with another default (a kind's own).
    pub const fn with_default(mut self, default: Default) -> Self {
        self.default = default;
        self
    }
    /// The same key with a plausible range.
    pub const fn plausible(mut self, lo: f64, hi: f64) -> Self {
        self.plausible = Some((lo, hi));
        self
    }
    /// The same key, shown among the ship particulars of the Summary.
    pub const fn on_summary(mut self) -> Self {
        self.summary = true;
        self
    }
    /// The row of a parameter sheet that holds this key.
    pub const fn row(self) -> Row {
        Row::Param(self)
    }
}

/// A row of a parameter sheet: a section title or a key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Row {
    /// A section title in column B.
    Section(&'static str),
    /// A key.
    Param(Param),
}

/// One column of a list table: its one declaration (header key, type, whether every record
/// needs it, unit or meaning, plausible range). Kinds read a record's value through it
/// (`r.num(&X_M)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    /// Header key.
    pub key: &'static str,
    /// Type.
    pub ty: Ty,
    /// True when every record needs a value.
    pub required: bool,
    /// Unit or meaning, for the comment.
    pub unit: &'static str,
    /// The plausible range (lower, upper), as for a [`Param`].
    pub plausible: Option<(f64, f64)>,
}

impl Column {
    /// The same column with a plausible range.
    pub const fn plausible(mut self, lo: f64, hi: f64) -> Self {
        self.plausible = Some((lo, hi));
        self
    }
    /// The same column, optional (blank cells allowed) or required.
    pub const fn required(mut self, required: bool) -> Self {
        self.required = required;
        self
    }
}

/// A list column (const constructor for the schemas).
pub const fn col(key: &'static str, ty: Ty, required: bool, unit: &'static str) -> Column {
    Column {
        key,
        ty,
        required,
        unit,
        plausible: None,
    }
}

/// A number in a range (const shorthands for the schemas).
pub const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
/// A number ≥ 0.
pub const NONNEG: Ty = Ty::Number(Bound::Incl(0.0), Bound::Open);
/// Any number.
pub const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

/// The rows of a const table of template records as slices, for [`List::examples`]:
/// `const REFS: [&[Example]; N] = example_refs(&ROWS);`.
pub const fn example_refs<const N: usize, const M: usize>(
    rows: &'static [[Example; M]; N],
) -> [&'static [Example]; N] {
    let mut out: [&'static [Example]; N] = [&[]; N];
    let mut i = 0;
    while i < N {
        out[i] = &rows[i];
        i += 1;
    }
    out
}

/// The plausibility problem of a number `x` of `key` with the plausible range `range` (see
/// [`Param::plausible`]), in words.
/// The unit is the key's by its suffix.
pub fn implausible(key: &str, range: Option<(f64, f64)>, x: f64) -> Option<String> {
    let (lo, hi) = range?;
    let unit = super::units::of_name(key);
    (x < lo || x > hi).then(|| {
        format!(
            "'{key}' = {} {unit} lies outside the plausible range [{lo}, {hi}] {unit}",
            shown(x)
        )
    })
}

/// A list table and its template records.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct List {
    /// Columns in template order.
    pub columns: &'static [Column],
    /// Columns whose values together must be unique.
    pub unique: &'static [&'static str],
    /// Template records (one value per column; `Example::Empty` leaves it blank).
    pub examples: &'static [&'static [Example]],
}

/// A matrix table (scatter diagram) and its template values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixSpec {
    /// The corner text the template writes (`Hs \ Tz` or `Hs \ Tp`).
    pub corner: &'static str,
    /// The period kinds the kind accepts.
    pub accepts: &'static [tables::PeriodKind],
    /// Template data as CSV: first row corner and periods, then one row per Hs.
    pub template_csv: &'static str,
}

/// What a sheet holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Content {
    /// A parameter table (and optionally a list below).
    Params(&'static [Row], Option<List>),
    /// A parameter table and a matrix table below it.
    ParamsMatrix(&'static [Row], MatrixSpec),
    /// A matrix table alone.
    Matrix(MatrixSpec),
    /// A list table only.
    List(List),
    /// The formula table.
    Formulas,
}

/// One sheet of a kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SheetSpec {
    /// Sheet name.
    pub name: &'static str,
    /// False for optional sheets.
    pub required: bool,
    /// Guidance lines above the first header.
    pub guidance: &'static [&'static str],
    /// Tables.
    pub content: Content,
}

/// One override of a scalar input key by a variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Variant name.
    pub variant: String,
    /// Input key (lower-cased, trimmed).
    pub key: String,
    /// The value cell as read (coerced by the key's type).
    pub value: Value,
    /// Sheet the override stands on.
    pub sheet: String,
    /// Zero-based row.
    pub row: u32,
}

/// Keys that only a `Variants` row can set (they say how a variant applies, and are not
/// inputs of the base case): key, type, meaning.
pub const VARIANT_ONLY_KEYS: &[Param] = &[LOCATIONS_SCALE];

/// A variant-only switch: the locations move with the ship.
pub const LOCATIONS_SCALE: Param = Param::new(
    "locations_scale",
    "yes: the locations move with the ship (x scales with Lpp, y with the breadth, z with the draught)",
    "yes/no",
    Ty::Switch,
    Default::Switch(false),
);

/// A value read from a parameter or list cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Val {
    /// A number.
    Num(f64),
    /// A switch.
    Bool(bool),
    /// A word of an enumeration (canonical spelling).
    Word(&'static str),
    /// A name.
    Text(String),
}

impl Val {
    /// The number, if any.
    pub fn num(&self) -> Option<f64> {
        match self {
            Val::Num(x) => Some(*x),
            _ => None,
        }
    }
    /// The value as written into a cell.
    pub fn out(&self) -> Out {
        match self {
            Val::Num(x) => Out::Number(*x),
            Val::Bool(b) => Out::Text(if *b { "yes".into() } else { "no".into() }),
            Val::Word(w) => Out::Text((*w).into()),
            Val::Text(t) => Out::Text(t.clone()),
        }
    }
}

/// Where a parameter value came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// Read from a cell (sheet, zero-based row).
    Cell(String, u32),
    /// The default was applied.
    Default,
    /// Derived from another input (the note says from what: "from the hull").
    Derived(&'static str),
}

/// The name of the optional sheet of a hull's offsets (the stability kind, the roll
/// simulation and the capsize study read it; the reader names it in its guidance).
pub const HULL_SHEET: &str = "Hull offsets";

/// The parameters of a workbook, typed and range-checked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Params {
    values: HashMap<String, (Val, Origin)>,
    /// Keys that are missing or blank (defaults still to apply).
    pub blank: Vec<String>,
    /// Where a blank key's row is (sheet, row), so that a problem about it names its cell.
    blank_at: HashMap<String, (String, u32)>,
}

impl Params {
    /// The value of a key, if given or defaulted.
    pub fn get(&self, p: &Param) -> Option<&Val> {
        self.get_key(p.key)
    }
    /// A number (given or defaulted).
    pub fn num(&self, p: &Param) -> Option<f64> {
        self.num_key(p.key)
    }
    /// A switch (given or defaulted).
    pub fn switch(&self, p: &Param) -> Option<bool> {
        match self.get(p) {
            Some(Val::Bool(b)) => Some(*b),
            _ => None,
        }
    }
    /// A word (given or defaulted).
    pub fn word(&self, p: &Param) -> Option<&'static str> {
        match self.get(p) {
            Some(Val::Word(w)) => Some(w),
            _ => None,
        }
    }
    /// Where a key came from.
    pub fn origin(&self, p: &Param) -> Option<&Origin> {
        self.origin_key(p.key)
    }
    /// Sets a value (used for defaults and variants).
    pub fn set(&mut self, p: &Param, v: Val, origin: Origin) {
        self.set_key(p.key, v, origin);
    }
    /// Removes a key (a variant lets C_B follow a changed displacement or length).
    pub fn remove(&mut self, p: &Param) {
        self.values.remove(p.key);
    }
    /// A number that must be there (given or defaulted).
    ///
    /// # Errors
    /// The key has no number, located at its cell or on `sheet`.
    pub fn need(&self, p: &Param, sheet: &str) -> Result<f64, Problem> {
        self.num(p)
            .ok_or_else(|| self.located(p, sheet, format!("'{}' needs a number", p.key)))
    }
    /// A problem located at the cell `p` was read from, or on `sheet` when it was not read.
    pub fn located(&self, p: &Param, sheet: &str, message: impl Into<String>) -> Problem {
        self.located_key(p.key, sheet, message)
    }
    /// The typed value of an enumeration key (given or defaulted).
    pub fn typed<T: super::words::Word>(&self, p: &Param) -> Option<T> {
        self.word(p).and_then(T::from_word)
    }
    /// The cell a key was read from, for messages.
    pub fn cell(&self, p: &Param) -> Option<(String, u32)> {
        self.cell_key(p.key)
    }

    // By the key's name: for the driver, which goes through the declarations (the kinds read
    // a key through its declaration, so that a misspelt key does not compile).

    /// [`Params::get`] by name.
    pub(in crate::kinds::driver) fn get_key(&self, key: &str) -> Option<&Val> {
        self.values.get(key).map(|v| &v.0)
    }
    /// [`Params::num`] by name.
    pub(in crate::kinds::driver) fn num_key(&self, key: &str) -> Option<f64> {
        self.get_key(key).and_then(Val::num)
    }
    /// [`Params::origin`] by name.
    pub(in crate::kinds::driver) fn origin_key(&self, key: &str) -> Option<&Origin> {
        self.values.get(key).map(|v| &v.1)
    }
    /// [`Params::set`] by name.
    pub(in crate::kinds::driver) fn set_key(&mut self, key: &str, v: Val, origin: Origin) {
        self.values.insert(key.to_string(), (v, origin));
    }
    /// [`Params::located`] by name: for the key of a model quantity
    /// ([`crate::kinds::common::keys::key_of`]).
    pub(in crate::kinds) fn located_key(
        &self,
        key: &str,
        sheet: &str,
        message: impl Into<String>,
    ) -> Problem {
        let blank = || {
            self.blank_at
                .get(key)
                .filter(|_| !self.values.contains_key(key))
                .cloned()
        };
        match self.cell_key(key).or_else(blank) {
            Some((s, r)) => Problem::cell(&s, r, 2, message).with_key(key),
            None => Problem::sheet(sheet, message).with_key(key),
        }
    }
    /// [`Params::cell`] by name.
    pub(in crate::kinds::driver) fn cell_key(&self, key: &str) -> Option<(String, u32)> {
        match self.origin_key(key) {
            Some(Origin::Cell(s, r)) => Some((s.clone(), *r)),
            _ => None,
        }
    }
}

fn unit_words(unit: &str) -> &str {
    match unit {
        "m" => "metres",
        "s" => "seconds",
        "kn" => "knots",
        "deg" => "degrees",
        "t" => "tonnes",
        "g" => "g",
        "h" => "hours",
        "EUR" => "EUR",
        _ => unit,
    }
}

pub fn expectation(ty: &Ty, unit: &str) -> String {
    let u = if unit.is_empty() || unit == "—" {
        String::new()
    } else {
        format!(" ({})", unit_words(unit))
    };
    match ty {
        Ty::Number(Bound::Excl(a), Bound::Open) if *a == 0.0 => format!("a positive number{u}"),
        Ty::Number(Bound::Incl(a), Bound::Open) => format!("a number ≥ {a}{u}"),
        Ty::Number(Bound::Excl(a), Bound::Open) => format!("a number > {a}{u}"),
        Ty::Number(Bound::Open, Bound::Open) => format!("a number{u}"),
        Ty::Number(lo, hi) => {
            let l = match lo {
                Bound::Incl(a) => format!("[{a}"),
                Bound::Excl(a) => format!("({a}"),
                Bound::Open => "(−∞".into(),
            };
            let h = match hi {
                Bound::Incl(a) => format!("{a}]"),
                Bound::Excl(a) => format!("{a})"),
                Bound::Open => "∞)".into(),
            };
            format!("a number in {l}, {h}{u}")
        }
        Ty::ZeroOrPositive => format!("0 or a positive number{u}"),
        Ty::Switch => "yes or no".into(),
        Ty::Word(w) => format!("one of {}", w.join(", ")),
        Ty::Name => "a name (text)".into(),
    }
}

/// A number as a message shows it: plain, or in exponent form when very large or small.
fn shown(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e15 || x.abs() < 1e-6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Coerces and range-checks one cell value.
///
/// # Errors
/// "found …" text for the message.
pub fn coerce_value(ty: &Ty, v: &Value) -> Result<Val, String> {
    match ty {
        Ty::Number(lo, hi) => {
            let x = coerce::number(v)?;
            let ok_lo = match lo {
                Bound::Open => true,
                Bound::Incl(a) => x >= *a,
                Bound::Excl(a) => x > *a,
            };
            let ok_hi = match hi {
                Bound::Open => true,
                Bound::Incl(a) => x <= *a,
                Bound::Excl(a) => x < *a,
            };
            if ok_lo && ok_hi {
                Ok(Val::Num(x))
            } else {
                Err(format!("found {}", shown(x)))
            }
        }
        Ty::ZeroOrPositive => {
            let x = coerce::number(v)?;
            if x >= 0.0 {
                Ok(Val::Num(x))
            } else {
                Err(format!("found {}", shown(x)))
            }
        }
        Ty::Switch => coerce::switch(v).map(Val::Bool),
        Ty::Word(w) => coerce::word(v, w).map(Val::Word),
        Ty::Name => coerce::name(v).map(Val::Text),
    }
}

/// The parameters declared on a sheet, in order.
pub fn params_of(spec: &SheetSpec) -> impl Iterator<Item = &'static Param> {
    let rows: &'static [Row] = match spec.content {
        Content::Params(rows, _) | Content::ParamsMatrix(rows, _) => rows,
        _ => &[],
    };
    rows.iter().filter_map(|r| match r {
        Row::Param(p) => Some(p),
        Row::Section(_) => None,
    })
}

/// True when the sheet holds a list table.
pub fn has_list(spec: &SheetSpec) -> bool {
    list_of(spec).is_some()
}

/// True when the sheet holds a matrix table.
pub fn has_matrix(spec: &SheetSpec) -> bool {
    matches!(spec.content, Content::ParamsMatrix(..) | Content::Matrix(_))
}

/// The list table of a sheet, if it has one.
pub fn list_of(spec: &SheetSpec) -> Option<List> {
    match spec.content {
        Content::Params(_, l) => l,
        Content::List(l) => Some(l),
        Content::Formulas | Content::ParamsMatrix(..) | Content::Matrix(_) => None,
    }
}

/// Parses a template CSV matrix into (periods, hs, values).
pub fn parse_csv_matrix(csv: &str) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let mut lines = csv.lines().filter(|l| !l.trim().is_empty());
    let periods = lines
        .next()
        .map(|h| {
            h.split(',')
                .skip(1)
                .filter_map(|x| x.trim().parse().ok())
                .collect()
        })
        .unwrap_or_default();
    let mut hs = Vec::new();
    let mut values = Vec::new();
    for l in lines {
        let mut cells = l.split(',').map(|x| x.trim().parse::<f64>().unwrap_or(0.0));
        hs.push(cells.next().unwrap_or(0.0));
        values.push(cells.collect());
    }
    (periods, hs, values)
}

/// Reads the matrix of a sheet whose content is a parameter table and a matrix.
///
/// # Errors
/// A missing matrix, a period kind the kind does not accept, or cell problems.
pub fn read_matrix(book: &Book, spec: &SheetSpec) -> Result<Option<tables::Matrix>, Vec<Problem>> {
    let m = match spec.content {
        Content::ParamsMatrix(_, m) | Content::Matrix(m) => m,
        _ => return Ok(None),
    };
    let Some(sheet) = book.sheet(spec.name) else {
        return Ok(None);
    };
    match tables::matrix(sheet)? {
        None => Err(vec![Problem::sheet(
            &sheet.name,
            format!(
                "no matrix table: expected a corner cell '{}' in column A",
                m.corner
            ),
        )]),
        Some(mx) if !m.accepts.contains(&mx.period_kind) => Err(vec![Problem::cell(
            &sheet.name,
            mx.corner_row,
            0,
            format!(
                "this kind needs the corner '{}' (the period kind of the columns)",
                m.corner
            ),
        )]),
        Some(mx) => Ok(Some(mx)),
    }
}

/// The matrix of a required matrix sheet (see [`read_matrix`]).
///
/// # Errors
/// As [`read_matrix`], and a sheet without a matrix table.
pub fn read_required_matrix(book: &Book, spec: &SheetSpec) -> Result<tables::Matrix, Vec<Problem>> {
    read_matrix(book, spec)?.ok_or_else(|| vec![Problem::sheet(spec.name, "no matrix table")])
}

/// Checks that every required sheet is present.
pub fn check_sheets(book: &Book, sheets: &[SheetSpec]) -> Vec<Problem> {
    sheets
        .iter()
        .filter(|s| s.required && book.sheet(s.name).is_none())
        .map(|s| {
            // at the sheet: a JSON document's problem is then located at /sheets/NAME
            Problem::sheet(
                s.name,
                format!(
                    "the required sheet '{}' is missing (sheets found: {})",
                    s.name,
                    book.sheet_names().join(", ")
                ),
            )
        })
        .collect()
}

/// Reads, types and range-checks every parameter of the kind's sheets. Defaults are not
/// applied here (see [`apply_defaults`]).
///
/// # Errors
/// Every problem found: unknown keys (with close matches, or the sheet they belong on),
/// duplicates (naming both cells), bad values, missing required keys.
pub fn read_params(
    book: &Book,
    sheets: &[SheetSpec],
    overrides: &[Override],
) -> Result<Params, Vec<Problem>> {
    let mut r = ParamReader {
        sheets,
        out: Params::default(),
        seen: HashMap::new(),
        problems: Vec::new(),
    };
    for spec in sheets {
        let Content::Params(_, list) = spec.content else {
            continue;
        };
        let Some(sheet) = book.sheet(spec.name) else {
            continue;
        };
        let list_keys: Vec<&str> = list
            .map(|l| l.columns.iter().map(|c| c.key).collect())
            .unwrap_or_default();
        match tables::param_table(sheet, &list_keys) {
            Ok(Some((_, rows))) => {
                for row in &rows {
                    r.row(spec, &sheet.name, row);
                }
                r.required(spec, &sheet.name);
                r.one_of(spec, &sheet.name);
            }
            Ok(None) => r.problems.push(Problem::sheet(
                &sheet.name,
                format!(
                    "no parameter table: expected the header '{}' in columns A–E",
                    PARAM_HEADER.join(" | ")
                ),
            )),
            Err(p) => r.problems.extend(p),
        }
    }
    // Variant overrides of scalar input keys (docs/CONTRACT.md §6).
    for o in overrides {
        r.apply(o);
    }
    if r.problems.is_empty() {
        Ok(r.out)
    } else {
        Err(r.problems)
    }
}

/// The state of [`read_params`]: the values read, where each key was seen, the problems.
struct ParamReader<'a> {
    sheets: &'a [SheetSpec],
    out: Params,
    seen: HashMap<String, (String, u32)>,
    problems: Vec<Problem>,
}

impl ParamReader<'_> {
    /// One row of a parameter table of `spec` on `sheet`.
    fn row(&mut self, spec: &SheetSpec, sheet: &str, r: &tables::ParamRow) {
        let here = Problem::cell(sheet, r.row, 0, String::new()).with_key(&r.key);
        let Some(param) = params_of(spec).find(|p| p.key == r.key) else {
            let elsewhere = self
                .sheets
                .iter()
                .find(|s| params_of(s).any(|p| p.key == r.key));
            let message = match elsewhere {
                Some(s) => format!("the key '{}' belongs on sheet '{}'", r.key, s.name),
                None => {
                    let near = closest(&r.key, params_of(spec).map(|p| p.key));
                    format!("unknown key '{}'{}", r.key, did_you_mean(&near))
                }
            };
            self.problems.push(Problem { message, ..here });
            return;
        };
        if let Some((s, row)) = self.seen.get(&r.key) {
            self.problems.push(Problem {
                message: format!(
                    "the key '{}' appears twice: here and at {}!{}",
                    r.key,
                    s,
                    crate::workbook::address(*row, 0)
                ),
                ..here
            });
            return;
        }
        self.seen.insert(r.key.clone(), (sheet.to_string(), r.row));
        match &r.value {
            None => {
                self.out.blank.push(r.key.clone());
                self.out
                    .blank_at
                    .insert(r.key.clone(), (sheet.to_string(), r.row));
            }
            Some(v) => match coerce_value(&param.ty, v) {
                Ok(Val::Num(x)) if implausible(&r.key, param.plausible, x).is_some() => {
                    let m = implausible(&r.key, param.plausible, x).unwrap_or_default();
                    self.problems
                        .push(Problem::cell(sheet, r.row, 2, m).with_key(&r.key));
                }
                Ok(val) => self
                    .out
                    .set_key(&r.key, val, Origin::Cell(sheet.to_string(), r.row)),
                Err(found) => self.problems.push(
                    Problem::cell(
                        sheet,
                        r.row,
                        2,
                        format!(
                            "'{}' must be {}, {found}",
                            r.key,
                            expectation(&param.ty, param.unit)
                        ),
                    )
                    .with_key(&r.key),
                ),
            },
        }
    }

    /// Of two keys required one for the other (`or_given`), neither has a value: a problem at
    /// the cell of the first of the two rows (or the sheet), with the other missing keys of
    /// the same run.
    fn one_of(&mut self, spec: &SheetSpec, sheet: &str) {
        let valued =
            |r: &Self, k: &str| r.seen.contains_key(k) && !r.out.blank.iter().any(|b| b == k);
        for p in params_of(spec) {
            let Some(other) = p.or_given else { continue };
            // once per pair, from the key that comes first
            if p.key > other || valued(self, p.key) || valued(self, other) {
                continue;
            }
            let hull = self.sheets.iter().any(|s| s.name == HULL_SHEET);
            let message = format!(
                "give {other} or {} (exactly one is required{})",
                p.key,
                if hull {
                    format!("; with a hull (sheet '{HULL_SHEET}' or --hull), {other}")
                } else {
                    String::new()
                }
            );
            // at the first of the two rows on the sheet
            let at = [p.key, other]
                .into_iter()
                .filter_map(|k| self.seen.get(k).cloned())
                .min_by_key(|(s, row)| (s.clone(), *row));
            self.problems.push(
                match at {
                    Some((s, row)) => Problem::cell(&s, row, 2, message),
                    None => Problem::sheet(sheet, message),
                }
                .with_key(p.key),
            );
        }
    }

    /// Every required key of `spec` is there and has a value.
    fn required(&mut self, spec: &SheetSpec, sheet: &str) {
        for p in params_of(spec).filter(|p| p.default == Default::Required) {
            if !self.seen.contains_key(p.key) {
                self.problems.push(
                    Problem::sheet(
                        sheet,
                        format!("the required key '{}' ({}) is missing", p.key, p.label),
                    )
                    .with_key(p.key),
                );
            } else if self.out.blank.iter().any(|b| b == p.key) {
                let (s, row) = self.seen.get(p.key).cloned().unwrap_or_default();
                self.problems.push(
                    Problem::cell(
                        &s,
                        row,
                        2,
                        format!(
                            "the required key '{}' has no value; enter {}",
                            p.key,
                            expectation(&p.ty, p.unit)
                        ),
                    )
                    .with_key(p.key),
                );
            }
        }
    }

    /// A variant's override of a scalar input key.
    fn apply(&mut self, o: &Override) {
        if let Some(p) = VARIANT_ONLY_KEYS.iter().find(|p| p.key == o.key) {
            if let Err(found) = coerce_value(&p.ty, &o.value) {
                self.problems.push(bad_override(o, &p.ty, "", &found));
            }
            return;
        }
        let all = || self.sheets.iter().flat_map(params_of);
        let Some(param) = all().find(|p| p.key == o.key) else {
            let near = closest(&o.key, all().map(|p| p.key));
            let message = format!(
                "variant '{}': unknown input key '{}'{}",
                o.variant,
                o.key,
                did_you_mean(&near)
            );
            self.problems
                .push(Problem::cell(&o.sheet, o.row, 1, message).with_key(&o.key));
            return;
        };
        match coerce_value(&param.ty, &o.value) {
            Ok(v) => {
                self.out.blank.retain(|b| b != &o.key);
                self.out
                    .set_key(&o.key, v, Origin::Cell(o.sheet.clone(), o.row));
            }
            Err(found) => self
                .problems
                .push(bad_override(o, &param.ty, param.unit, &found)),
        }
    }
}

/// A variant's value that its key's type refuses, located at the value cell.
fn bad_override(o: &Override, ty: &Ty, unit: &str, found: &str) -> Problem {
    let message = format!(
        "variant '{}': '{}' must be {}, {found}",
        o.variant,
        o.key,
        expectation(ty, unit)
    );
    Problem::cell(&o.sheet, o.row, 2, message).with_key(&o.key)
}

/// Applies the literal defaults (numbers, words, switches) of every key that was missing or
/// blank; defaults naming another key or computed by the model are left to the kind.
pub fn apply_defaults(params: &mut Params, sheets: &[SheetSpec]) {
    for spec in sheets {
        for p in params_of(spec) {
            if params.get(p).is_some() {
                continue;
            }
            let v = match p.default {
                Default::Num(x) => Val::Num(x),
                Default::Word(w) => Val::Word(w),
                Default::Switch(b) => Val::Bool(b),
                Default::Key(k) => match params.get(k) {
                    Some(v) => v.clone(),
                    None => continue,
                },
                Default::Required | Default::Computed(_) => continue,
            };
            params.set(p, v, Origin::Default);
        }
    }
}

/// A typed record of a list table.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Sheet and zero-based row.
    pub row: u32,
    /// Values by column key (`None` = blank optional cell); the kinds read them through the
    /// columns' declarations ([`Record::num`], …).
    pub(in crate::kinds::driver) values: HashMap<&'static str, Option<Val>>,
    /// Zero-based column of each key, as found in the header (one map shared by the records
    /// of a table).
    pub columns: std::sync::Arc<HashMap<&'static str, u32>>,
}

impl Record {
    /// The value of a column (`None` for a blank cell or a column the table lacks).
    pub fn value(&self, c: &Column) -> Option<&Val> {
        self.values.get(c.key).and_then(|v| v.as_ref())
    }
    /// A number of the record.
    pub fn num(&self, c: &Column) -> Option<f64> {
        self.value(c).and_then(Val::num)
    }
    /// A number the record must have (a required column), or a problem at its row.
    ///
    /// # Errors
    /// The cell is blank or not a number.
    pub fn need(&self, c: &Column, sheet: &str) -> Result<f64, Problem> {
        self.num(c)
            .ok_or_else(|| self.at(c, sheet, format!("'{}' needs a number", c.key)))
    }
    /// A problem at the cell of column `c` in this record (column A when the column is
    /// absent).
    pub fn at(&self, c: &Column, sheet: &str, message: impl Into<String>) -> Problem {
        let col = self.columns.get(c.key).copied().unwrap_or(0);
        Problem::cell(sheet, self.row, col, message)
    }
    /// A name of the record.
    pub fn text(&self, c: &Column) -> Option<&str> {
        match self.value(c) {
            Some(Val::Text(t)) => Some(t),
            _ => None,
        }
    }
    /// The typed value of an enumeration column.
    pub fn word<T: super::words::Word>(&self, c: &Column) -> Option<T> {
        match self.value(c) {
            Some(Val::Word(w)) => T::from_word(w),
            _ => None,
        }
    }
}

/// Reads the list table of a sheet.
///
/// # Errors
/// Unknown or missing columns, blank required cells, bad values, duplicate records.
pub fn read_list(book: &Book, spec: &SheetSpec) -> Result<Vec<Record>, Vec<Problem>> {
    let Some(list) = list_of(spec) else {
        return Ok(Vec::new());
    };
    let Some(sheet) = book.sheet(spec.name) else {
        return Ok(Vec::new());
    };
    let keys: Vec<&str> = list.columns.iter().map(|c| c.key).collect();
    let from = match spec.content {
        Content::Params(..) => tables::param_table(sheet, &keys)
            .ok()
            .flatten()
            .map_or(0, |(h, _)| h + 1),
        _ => 0,
    };
    let Some(table) = tables::list_table(sheet, &keys, from) else {
        return if matches!(spec.content, Content::List(_)) {
            Err(vec![Problem::sheet(
                &sheet.name,
                format!(
                    "no list table: expected a header row starting with one of {} in column A",
                    keys.join(", ")
                ),
            )])
        } else {
            Ok(Vec::new())
        };
    };
    let mut problems = Vec::new();
    let cols = list_columns(&sheet.name, &list, &table, &mut problems);
    let mut records = Vec::new();
    let mut seen: HashMap<String, u32> = HashMap::new();
    let columns: std::sync::Arc<HashMap<&'static str, u32>> = std::sync::Arc::new(
        cols.iter()
            .zip(&table.columns)
            .filter_map(|(col, (_, c))| col.map(|col| (col.key, *c)))
            .collect(),
    );
    for (row, cells) in &table.records {
        let mut values = HashMap::new();
        for ((col, cell), (_, c)) in cols.iter().zip(cells).zip(&table.columns) {
            let Some(col) = col else { continue };
            match list_cell(col, cell.as_ref()) {
                Ok(v) => {
                    values.insert(col.key, v);
                }
                Err(m) => problems.push(Problem::cell(&sheet.name, *row, *c, m)),
            }
        }
        if let Some(id) = record_id(&list, &values) {
            if let Some(first) = seen.insert(id.clone(), *row) {
                problems.push(Problem::cell(
                    &sheet.name,
                    *row,
                    0,
                    format!("duplicate record '{id}' (also in row {})", first + 1),
                ));
            }
        }
        records.push(Record {
            row: *row,
            values,
            columns: columns.clone(),
        });
    }
    ok_unless(problems, records)
}

/// The schema column of every header cell (`None` for an unknown one, reported), and a
/// problem for every required column that is missing.
fn list_columns<'l>(
    sheet: &str,
    list: &'l List,
    table: &tables::ListTable,
    problems: &mut Vec<Problem>,
) -> Vec<Option<&'l Column>> {
    let keys: Vec<&str> = list.columns.iter().map(|c| c.key).collect();
    let mut cols = Vec::new();
    for (k, c) in &table.columns {
        let col = list.columns.iter().find(|x| x.key == k);
        if col.is_none() {
            problems.push(unknown_column(sheet, (table.header_row, *c), k, &keys));
        }
        cols.push(col);
    }
    for c in list.columns.iter().filter(|c| c.required) {
        if table.column(c.key).is_none() {
            problems.push(Problem::sheet(
                sheet,
                format!("the list table has no column '{}'", c.key),
            ));
        }
    }
    cols
}

/// An unknown header cell of a list table, with the close column names or all of them.
pub fn unknown_column(sheet: &str, (row, col): (u32, u32), name: &str, keys: &[&str]) -> Problem {
    let near = closest(name, keys.iter().copied());
    let hint = if near.is_empty() {
        format!("; the columns are {}", keys.join(", "))
    } else {
        format!("; did you mean {}?", near.join(", "))
    };
    Problem::cell(sheet, row, col, format!("unknown column '{name}'{hint}"))
}

/// One cell of a list record: its typed value (`None` for a blank optional cell), or what is
/// wrong.
fn list_cell(col: &Column, cell: Option<&Value>) -> Result<Option<Val>, String> {
    match cell {
        None if col.required => Err(format!(
            "'{}' needs a value: {}",
            col.key,
            expectation(&col.ty, col.unit)
        )),
        None => Ok(None),
        Some(v) => match coerce_value(&col.ty, v) {
            Ok(Val::Num(x)) => match implausible(col.key, col.plausible, x) {
                Some(m) => Err(m),
                None => Ok(Some(Val::Num(x))),
            },
            other => other.map(Some),
        }
        .map_err(|found| {
            format!(
                "'{}' must be {}, {found}",
                col.key,
                expectation(&col.ty, col.unit)
            )
        }),
    }
}

/// The identity of a record in the list's unique columns (none when it has none).
fn record_id(list: &List, values: &HashMap<&'static str, Option<Val>>) -> Option<String> {
    if list.unique.is_empty() {
        return None;
    }
    let id: Vec<String> = list
        .unique
        .iter()
        .map(|k| match values.get(k) {
            Some(Some(Val::Num(x))) => format!("{x}"),
            Some(Some(Val::Text(t))) => t.to_lowercase(),
            Some(Some(v)) => format!("{v:?}"),
            _ => String::new(),
        })
        .collect();
    Some(id.join(" | "))
}

/// Concatenates two row lists at compile time (a kind's signature sheet is the shared ship
/// rows followed by its own): `concat_rows::<{ A.len() + B.len() }>(A, B)`.
///
/// # Panics
/// When `N` is not `a.len() + b.len()` — at compile time, where it builds a constant.
pub const fn concat_rows<const N: usize>(a: &'static [Row], b: &'static [Row]) -> [Row; N] {
    assert!(
        N == a.len() + b.len(),
        "concat_rows: N must be a.len() + b.len()"
    );
    let mut out = [Row::Section(""); N];
    let mut i = 0;
    while i < a.len() {
        out[i] = a[i];
        i += 1;
    }
    let mut j = 0;
    while j < b.len() {
        out[i + j] = b[j];
        j += 1;
    }
    out
}

/// The optional `Formulas` sheet every kind accepts (docs/CONTRACT.md §6).
pub const FORMULAS_SHEET: SheetSpec = SheetSpec {
    name: "Formulas",
    required: false,
    guidance: &["Optional plugin formulas: evalexpr in floating point (1/2 = 0.5; -2^2 = -4, unlike Excel). Variables: every input and result key; formulas may use each other."],
    content: Content::Formulas,
};

/// Guidance line on the heading convention (docs/CONTRACT.md §1).
pub const HEADING_GUIDE: &str =
    "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas.";

/// Guidance line on the colour code (docs/CONTRACT.md §5).
pub const COLOUR_GUIDE: &str = "Colours: light green = input, yellow = result, grey = intermediate/default applied, green = guidance. Comments give default, unit and range.";

/// Every scalar input key of the kind (the variables formulas may use).
pub fn input_keys(sheets: &[SheetSpec]) -> Vec<&'static str> {
    sheets.iter().flat_map(params_of).map(|p| p.key).collect()
}
