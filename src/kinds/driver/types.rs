//! The types every kind and the driver share: the result document's parts (scalar results,
//! tables, notes), the static facts of a kind and its side inputs.

use super::sheet_spec::{Override, SheetSpec};
use crate::engine::Scalar;
use crate::workbook::write::{Out, SheetOut};

/// The seakeep version written into results.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// A table cell: a number, text, a boolean, or blank (not available); the same value the
/// sheet writer writes (non-finite numbers become blank).
pub use crate::workbook::write::Out as TCell;

/// A result table (JSON `tables` and a sheet of the same name).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Name.
    pub name: String,
    /// Column names (suffix rule of docs/CONTRACT.md §3).
    pub columns: Vec<String>,
    /// Rows.
    pub rows: Vec<Vec<TCell>>,
}

impl Table {
    /// A number whose magnitude is below this share of its column's largest is written as 0
    /// (in the JSON, the workbook and a CSV): round-off of a sum or a far tail of a
    /// distribution (1.26E-293 beside 0.25), not a value an engineer reads.
    pub const TINY: f64 = 1e-30;

    /// Writes as 0 every number below [`Table::TINY`] × the largest magnitude of its column.
    ///
    /// # Examples
    /// ```
    /// use seakeep::kinds::{Table, TCell};
    /// let mut t = Table {
    ///     name: "t".into(),
    ///     columns: vec!["p".into(), "q".into()],
    ///     rows: vec![
    ///         vec![TCell::Number(0.25), TCell::Number(1e-300)],
    ///         vec![TCell::Number(1.26e-293), TCell::Number(2e-300)],
    ///     ],
    /// };
    /// t.flush_tiny();
    /// // p: 1.26e-293 is far below 1e-30 × 0.25; q: every value is of the same order
    /// assert_eq!(t.rows[1][0], TCell::Number(0.0));
    /// assert_eq!(t.rows[1][1], TCell::Number(2e-300));
    /// ```
    pub fn flush_tiny(&mut self) {
        for j in 0..self.columns.len() {
            let largest = self
                .rows
                .iter()
                .filter_map(|r| match r.get(j) {
                    Some(TCell::Number(x)) if x.is_finite() => Some(x.abs()),
                    _ => None,
                })
                .fold(0.0f64, f64::max);
            let floor = largest * Self::TINY;
            for r in &mut self.rows {
                if let Some(TCell::Number(x)) = r.get_mut(j) {
                    if *x != 0.0 && x.abs() < floor {
                        *x = 0.0;
                    }
                }
            }
        }
    }

    /// The table as CSV: a header of the column names, one line per row; numbers in the
    /// shortest form that reads back to the same double, yes/no for booleans, text quoted
    /// when it holds a comma, a quote or a line break.
    ///
    /// # Examples
    /// ```
    /// use seakeep::kinds::{Table, TCell};
    /// let t = Table {
    ///     name: "t".into(),
    ///     columns: vec!["x_m".into(), "ok".into()],
    ///     rows: vec![vec![TCell::Number(0.1), TCell::Bool(true)]],
    /// };
    /// assert_eq!(t.to_csv(), "x_m,ok\n0.1,yes\n");
    /// ```
    pub fn to_csv(&self) -> String {
        let field = |c: &TCell| match c {
            TCell::Blank => String::new(),
            TCell::Number(x) => format!("{x}"),
            TCell::Bool(b) => (if *b { "yes" } else { "no" }).to_string(),
            TCell::Text(t) if t.contains([',', '"', '\n', '\r']) => {
                format!("\"{}\"", t.replace('"', "\"\""))
            }
            TCell::Text(t) => t.clone(),
        };
        let mut out = self.columns.join(",");
        out.push('\n');
        for r in &self.rows {
            out.push_str(&r.iter().map(field).collect::<Vec<_>>().join(","));
            out.push('\n');
        }
        out
    }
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
    /// Note (e.g. why a value is not available).
    pub note: String,
    /// The expected largest value beside a most probable peak.
    pub expected: Option<f64>,
    /// Presentation.
    pub format: Fmt,
}

/// How much of a run's output to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detail {
    /// Everything: results, tables, the result workbook and the input echo (`inputs`).
    Full,
    /// Results, tables and the result workbook, without the input echo (a run whose JSON
    /// document is not asked for: the echo of a large RAO table costs as much as its sweeps).
    Workbook,
    /// Results, tables and the input echo without the result workbook (`check --json`: a
    /// workbook that is never written is not built; the JSON document is the one `run`
    /// writes).
    Json,
    /// The results, warnings and faults only (a design variant): no tables, no workbook, no
    /// input echo.
    Results,
}

/// What a run produces.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunOutput {
    /// Faults found by the final check of the computed results (a NaN, an infinity, a
    /// probability outside [0, 1]): a run with faults is an internal error, and the CLI
    /// writes nothing and exits 1.
    pub faults: Vec<String>,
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
    /// The keys of the headline results (the Summary's), for the console.
    pub headline: Vec<String>,
    /// Every input key that took its default in this case, with the value it took.
    pub defaults: Vec<(String, TCell)>,
    /// The design variants run: name and overrides (key, value as read).
    pub variants: Vec<(String, Vec<(String, TCell)>)>,
    /// The criteria judged in the base case (the Summary's), JSON `criteria`.
    pub checks: Vec<Check>,
    /// What the user entered (JSON `inputs`), variants included.
    pub inputs: super::inputs::InputDoc,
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
    /// The model ids it calls (see the registry).
    pub models: &'static [&'static str],
    /// Side files (`--rao`, `--samples`) the kind reads.
    pub side_inputs: &'static [SideInput],
    /// Input sheets read but not copied into the result workbook.
    pub not_echoed: &'static [&'static str],
    /// Result tables `run` also writes as CSV when asked (`--samples-out`, `--waves-out`).
    pub side_outputs: &'static [SideOutput],
}

impl KindInfo {
    /// A kind without side inputs whose input sheets are all echoed.
    pub const fn new(
        name: &'static str,
        signature: &'static str,
        description: &'static str,
        sheets: &'static [SheetSpec],
        models: &'static [&'static str],
    ) -> Self {
        Self {
            name,
            signature,
            description,
            sheets,
            models,
            side_inputs: &[],
            not_echoed: &[],
            side_outputs: &[],
        }
    }

    /// The same kind reading `side_inputs`, and not echoing the sheets `not_echoed`.
    pub const fn with_side_inputs(
        mut self,
        side_inputs: &'static [SideInput],
        not_echoed: &'static [&'static str],
    ) -> Self {
        self.side_inputs = side_inputs;
        self.not_echoed = not_echoed;
        self
    }

    /// The same kind writing `side_outputs` when asked.
    pub const fn with_side_outputs(mut self, side_outputs: &'static [SideOutput]) -> Self {
        self.side_outputs = side_outputs;
        self
    }
}

/// A result table that `run` also writes as CSV when asked: `--NAME FILE.csv` (one run, not
/// a batch).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SideOutput {
    /// Flag name without dashes, e.g. `samples-out`.
    pub name: &'static str,
    /// The result table written.
    pub table: &'static str,
    /// Help text.
    pub help: &'static str,
    /// What makes the table, for the message when a run has none ("simulated no samples
    /// (… does)").
    pub needs: &'static str,
}

/// How a result value is shown (the workbook's number format; counts are JSON integers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmt {
    /// A physical quantity: three to four significant figures.
    Real,
    /// A count: an integer.
    Count,
    /// A probability (checked to lie in [0, 1]) that can be small: scientific, three
    /// significant figures.
    Probability,
    /// A cost: thousands separators, no decimals.
    Cost,
}

impl Fmt {
    /// The format's name in the JSON document (`result_info`).
    pub fn name(self) -> &'static str {
        match self {
            Fmt::Real => "real",
            Fmt::Count => "count",
            Fmt::Probability => "probability",
            Fmt::Cost => "cost",
        }
    }

    /// The Excel number format of value `x`: three to four significant figures for a
    /// physical quantity (scientific where decimals would hide it), an integer for a count,
    /// scientific for a probability, thousands for a cost.
    pub fn excel(self, x: f64) -> &'static str {
        match self {
            Fmt::Real => crate::workbook::format::significant(x),
            Fmt::Count => "0",
            Fmt::Probability if x == 0.0 || x >= 0.01 => "0.0000",
            Fmt::Probability => crate::workbook::format::SCIENTIFIC,
            Fmt::Cost => crate::workbook::format::THOUSANDS,
        }
    }
}

/// Warnings (console, `Log`, JSON) and further `Log` lines of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Notes {
    /// Warnings.
    pub warnings: Vec<String>,
    /// Information.
    pub log: Vec<String>,
    /// The progress of the run, for a long computation to report to (the front end watches
    /// it; nobody does by default).
    pub progress: super::progress::Progress,
}

/// How a kind's side file (a CLI flag) enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SideMode {
    /// The CSV is read as the list table of this sheet (same columns), replacing the sheet.
    ReplacesList(&'static str),
    /// The kind streams the CSV itself; it replaces this sheet.
    Streamed(&'static str),
}

/// A side input of a kind: `--NAME FILE.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SideInput {
    /// Flag name without dashes, e.g. `rao`.
    pub name: &'static str,
    /// Help text.
    pub help: &'static str,
    /// How it enters.
    pub mode: SideMode,
}

impl SideInput {
    /// The sheet the side file replaces.
    pub fn sheet(&self) -> &'static str {
        match self.mode {
            SideMode::ReplacesList(s) | SideMode::Streamed(s) => s,
        }
    }
}

/// One criterion judged by a kind over its operating conditions (speeds, headings, sea
/// states with probability).
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The criterion, e.g. "transit: roll RMS".
    pub what: String,
    /// The limit in words with its unit, e.g. "≤ 4 deg".
    pub limit: String,
    /// The share of the operating time the criterion alone holds, in [0, 1] (`None` = not
    /// available).
    pub share: Option<f64>,
    /// The verdict: with a required share, the share reaches it; without one, the criterion
    /// holds in every operating condition (share 1) — or, for a design criterion, the design
    /// meets it.
    pub pass: bool,
    /// The share of the operating time the criterion must hold for a pass, in (0, 1]
    /// (operability: `required_operability_pct` / 100; `None`: it must hold always).
    pub required: Option<f64>,
    /// True for the criterion that governs its group (the smallest share; one per group).
    pub governing: bool,
    /// A design criterion's value in the limit's unit (`None`: not a design criterion, or no
    /// value).
    pub value: Option<f64>,
    /// How far the value is on the right side of the limit (negative: it fails), in the same
    /// unit.
    pub margin: Option<f64>,
}

impl Check {
    /// A share this close to 1 is 1: the probabilities are normalised in floating point, so
    /// a criterion that holds everywhere sums to 1 within a few ulps (a real shortfall is at
    /// least the smallest cell's probability, far above this).
    pub const SHARE_TOLERANCE: f64 = 1e-9;

    /// The checks of one group of criteria (what, limit, share), the one with the smallest
    /// share below 1 marked governing.
    pub fn group(items: Vec<(String, String, f64)>) -> Vec<Check> {
        let items: Vec<(String, String, f64)> = items
            .into_iter()
            .map(|(w, l, s)| {
                let s = if s >= 1.0 - Self::SHARE_TOLERANCE {
                    1.0
                } else {
                    s
                };
                (w, l, s)
            })
            .collect();
        let worst = items
            .iter()
            .enumerate()
            .filter(|(_, (_, _, s))| *s < 1.0)
            .min_by(|a, b| a.1 .2.total_cmp(&b.1 .2))
            .map(|(i, _)| i);
        items
            .into_iter()
            .enumerate()
            .map(|(i, (what, limit, share))| Check {
                what,
                limit,
                share: share.is_finite().then_some(share),
                pass: share >= 1.0,
                required: None,
                governing: worst == Some(i),
                value: None,
                margin: None,
            })
            .collect()
    }

    /// The check judged against a required share of the time: the verdict is then whether
    /// the share reaches it (within [`Check::SHARE_TOLERANCE`]), and whether it holds in
    /// every condition is [`Check::holds_everywhere`].
    #[must_use]
    pub fn requiring(mut self, required: f64) -> Self {
        self.required = Some(required);
        self.pass = self
            .share
            .is_some_and(|s| s >= required - Self::SHARE_TOLERANCE);
        self
    }

    /// Whether the criterion holds in every operating condition (`None`: a design criterion,
    /// or the share is not available).
    pub fn holds_everywhere(&self) -> Option<bool> {
        self.share.map(|s| s >= 1.0)
    }
}

/// One case evaluated: its output and, when its workbook is wanted, what the workbook is
/// built from. [`super::present::present`] turns it into the run's [`RunOutput`].
#[derive(Debug, Default)]
pub struct Evaluation {
    /// The results, tables, warnings and Log lines (the workbook not yet built).
    pub(crate) output: RunOutput,
    /// What the workbook is built from (`None`: no workbook wanted).
    pub(crate) book: Option<BookParts>,
}

/// The parts of a result workbook that only the evaluation can make, and the facts of its
/// Summary; with the design variants' listing and comparison when there are any.
#[derive(Debug, Default)]
pub(crate) struct BookParts {
    /// The input file's name (Summary and `Results` titles).
    pub(crate) input_name: String,
    /// Ship particulars: label, value, unit.
    pub(crate) ship: Vec<(String, Out, String)>,
    /// The condition run.
    pub(crate) condition: Vec<(String, String)>,
    /// The Summary's headline results, as positions in the output's results.
    pub(crate) headline: Vec<usize>,
    /// The sheets after `Results`: the result tables with their charts, the kind's own.
    pub(crate) tables: Vec<SheetOut>,
    /// The input as used, one sheet per input sheet read.
    pub(crate) echoes: Vec<SheetOut>,
    /// The user's sheets the kind does not read, copied as values.
    pub(crate) others: Vec<SheetOut>,
    /// The design variants run, when there are any.
    pub(crate) variants: Option<VariantsRun>,
}

/// The design variants of a run, for their sheets.
#[derive(Debug)]
pub(crate) struct VariantsRun {
    /// Each variant's name and overrides, in the order of the `Variants` sheet.
    pub(crate) listed: Vec<(String, Vec<Override>)>,
    /// The comparison: every result of the base case and of each variant (JSON `variants`).
    pub(crate) comparison: Table,
}
