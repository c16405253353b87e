//! Workbook kinds: one module per kind (its schema, its typed input and output, the models it
//! calls and its result rows), plugged into the one [`driver`]. [`KINDS`] is the only list of
//! kinds; [`detect`] finds a workbook's kind from its signature sheet.

#[macro_use]
pub mod driver;
pub mod common;

pub mod availability;
pub mod capsize_risk;
pub mod long_term_vbm;
pub mod operability;
pub mod roll_simulation;
pub mod short_term;
pub mod stability;

// The face of the kinds for the library API, the CLI, the batch and the JSON input reader:
// what they use of the kinds is named here, so that none of them reaches into the driver.
pub use driver::inputs::{
    cells_to_pointers, pointer_token, relocate, to_book, InputDoc, MatrixDoc, Pointers, SheetDoc,
};
pub use driver::progress::{self, Progress};
pub use driver::sheet_spec::{input_keys, SheetSpec};
pub use driver::sheets::civil_from_days;
pub use driver::types::{
    Detail, Fmt, KindInfo, ResultEntry, RunOutput, SideOutput, TCell, Table, VERSION,
};
pub use driver::variants::VARIANTS_SHEET;

use crate::workbook::write::SheetOut;
use crate::workbook::{Book, Problem};
use driver::types::SideInput;
use driver::Kind;

/// A registered workbook kind, object-safe: every [`Kind`] is one.
pub trait AnyKind: Sync {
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
    /// The model ids it calls (see the registry).
    fn models(&self) -> &'static [&'static str] {
        self.info().models
    }
    /// The declared scalar result keys in order.
    fn result_keys(&self) -> Vec<&'static str>;
    /// Evaluates one case: the workbook with `overrides` of scalar input keys applied (none
    /// for the base case).
    ///
    /// # Errors
    /// Every input problem found.
    fn evaluate(
        &self,
        book: &Book,
        overrides: &[driver::variants::Override],
    ) -> Result<RunOutput, Vec<Problem>> {
        self.evaluate_with(
            book,
            overrides,
            driver::types::Detail::Full,
            &Progress::new(),
        )
    }
    /// [`AnyKind::evaluate`] with the detail wanted (a design variant needs its results, not
    /// its workbook), reporting to `progress`.
    ///
    /// # Errors
    /// Every input problem found.
    fn evaluate_with(
        &self,
        book: &Book,
        overrides: &[driver::variants::Override],
        detail: driver::types::Detail,
        progress: &Progress,
    ) -> Result<RunOutput, Vec<Problem>> {
        self.evaluate_case(book, overrides, detail, progress)
            .map(|ev| driver::present(ev, self.info()))
    }
    /// One case evaluated, not yet presented: its output and what its workbook is built
    /// from ([`driver::present()`] builds it, after the design variants add theirs).
    ///
    /// # Errors
    /// Every input problem found.
    fn evaluate_case(
        &self,
        book: &Book,
        overrides: &[driver::variants::Override],
        detail: driver::types::Detail,
        progress: &Progress,
    ) -> Result<driver::Evaluation, Vec<Problem>>;
    /// Runs the base case and every variant of the optional `Variants` sheet.
    ///
    /// # Errors
    /// Every input problem found (a variant's problems are prefixed with its name).
    fn run(&self, book: &Book) -> Result<RunOutput, Vec<Problem>> {
        self.run_with(book, driver::types::Detail::Full, &Progress::new())
    }
    /// [`AnyKind::run`] with the detail wanted of the base case (`Full` or `Workbook`; the
    /// variants always build their results only), the base case and the variants reporting
    /// to `progress`.
    ///
    /// # Errors
    /// Every input problem found.
    fn run_with(
        &self,
        book: &Book,
        detail: driver::types::Detail,
        progress: &Progress,
    ) -> Result<RunOutput, Vec<Problem>> {
        let ev = driver::variants::run_with_variants(book, detail, &|b, o, d| {
            self.evaluate_case(b, o, d, progress)
        })?;
        Ok(driver::present(ev, self.info()))
    }
    /// The template workbook (example-filled, colour-coded).
    fn template(&self) -> Vec<SheetOut>;
}

impl<K: Kind> AnyKind for K {
    fn info(&self) -> &'static KindInfo {
        &K::INFO
    }
    fn result_keys(&self) -> Vec<&'static str> {
        <K::Output as driver::Reported>::RESULTS
            .iter()
            .map(|r| r.key)
            .collect()
    }
    fn evaluate_case(
        &self,
        book: &Book,
        overrides: &[driver::variants::Override],
        detail: driver::types::Detail,
        progress: &Progress,
    ) -> Result<driver::Evaluation, Vec<Problem>> {
        driver::evaluate_with::<K>(book, overrides, detail, progress)
    }
    fn template(&self) -> Vec<SheetOut> {
        K::template()
    }
}

/// The kinds: the only list of them.
pub static KINDS: &[&dyn AnyKind] = &[
    &short_term::ShortTerm,
    &long_term_vbm::LongTermVbm,
    &availability::Availability,
    &operability::Operability,
    &capsize_risk::CapsizeRisk,
    &roll_simulation::RollSimulation,
    &stability::StabilityKind,
];

/// The kind of this name.
pub fn by_name(name: &str) -> Option<&'static dyn AnyKind> {
    KINDS.iter().copied().find(|k| k.name() == name)
}

/// Every side input of every kind, with its owner.
pub fn side_inputs() -> impl Iterator<Item = (&'static SideInput, &'static dyn AnyKind)> {
    KINDS
        .iter()
        .flat_map(|k| k.info().side_inputs.iter().map(move |s| (s, *k)))
}

/// Every side output of every kind, with its owner.
pub fn side_outputs() -> impl Iterator<Item = (&'static SideOutput, &'static dyn AnyKind)> {
    KINDS
        .iter()
        .flat_map(|k| k.info().side_outputs.iter().map(move |s| (s, *k)))
}

/// Finds the kind of a workbook from its signature sheet.
///
/// # Errors
/// No signature sheet, or several.
pub fn detect(book: &Book) -> Result<&'static dyn AnyKind, Problem> {
    let found: Vec<&'static dyn AnyKind> = KINDS
        .iter()
        .copied()
        .filter(|k| book.sheet(k.signature()).is_some())
        .collect();
    match found.as_slice() {
        [] => Err(Problem::general(format!(
            "no signature sheet found ({}); the workbook has the sheets {}",
            KINDS
                .iter()
                .map(|k| format!("'{}' for {}", k.signature(), k.name()))
                .collect::<Vec<_>>()
                .join(", "),
            book.sheet_names()
                .iter()
                .map(|s| format!("'{s}'"))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
        [k] => Ok(*k),
        many => Err(Problem::general(format!(
            "the workbook has the signature sheets of several kinds: {}",
            many.iter()
                .map(|k| format!("'{}' ({})", k.signature(), k.name()))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

#[cfg(test)]
#[path = "tests/registry.rs"]
mod tests;
