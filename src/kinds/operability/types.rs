//! The operability kind's typed input, its criteria as read, and the models' output, between
//! its reader, its computation and its tables.

use crate::engine::formulas::FormulaSet;
use crate::engine::Quantities;
use crate::models::external_rao::Motions;
use crate::models::operability::{
    Criterion, Operability as Computed, OperabilityCase, Response, Statistic,
};
use std::collections::HashMap;

/// A per-sea-state formula variable.
#[derive(Debug, Clone, Copy)]
pub(super) enum Var {
    Speed,
    Heading,
    Hs,
    Tz,
    Tp,
    Stat(Response, Statistic, Option<usize>),
}

/// A criterion row as read, for labels and tables: what it judges and its limit in words
/// (`None` for a boolean formula, which is its own test).
pub(super) struct CriterionRow {
    pub(super) mission: String,
    pub(super) what: String,
    pub(super) limit: Option<String>,
    /// The share of the time it must hold for a pass, in (0, 1].
    pub(super) required: f64,
}

impl CriterionRow {
    /// The criterion in a few words, e.g. "roll rms ≤ 4 deg".
    pub(super) fn label(&self) -> String {
        match &self.limit {
            Some(l) => format!("{} {l}", self.what),
            None => self.what.clone(),
        }
    }
}

/// The criteria as read: model criteria (SI limits), their labels, and per formula criterion
/// its closure and reference period.
#[derive(Default)]
pub(super) struct Criteria {
    pub(super) crits: Vec<Criterion>,
    pub(super) rows: Vec<CriterionRow>,
    pub(super) targets: Vec<(Vec<usize>, f64)>,
}

/// The typed input.
pub struct Input {
    pub(super) case: OperabilityCase,
    pub(super) set: FormulaSet,
    pub(super) criteria: Criteria,
    pub(super) vars: HashMap<String, Var>,
    pub(super) inputs: Quantities,
    pub(super) mission_keys: Vec<(String, String)>,
    pub(super) phases: [bool; 3],
}

/// The models' output.
pub struct Output {
    pub(super) r: Computed,
    pub(super) block_coefficient: f64,
    pub(super) roll_period: f64,
    /// The RAOs used: per speed and heading, per ω of [`rao_grid`], ω_e and the motions.
    pub(super) raos: Vec<RaosAt>,
}

/// The RAOs used at one (speed, heading): per ω, ω_e and the motions.
pub(super) type RaosAt = (f64, f64, Vec<(f64, Motions)>);
