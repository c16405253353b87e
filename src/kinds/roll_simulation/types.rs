//! The roll simulation's typed input and the models' output, between its reader, its
//! computation and its tables.

use crate::kinds::common::hull::HullTable;
use crate::kinds::common::simulator::{Cond, Deterministic, Place, Simulator};
use crate::models::roll_sim::{RunResult, Sample};
use crate::models::stability::DesignCriteria;

/// The time series to record: which run, and how often.
#[derive(Debug, Clone, Copy)]
pub struct SeriesPick {
    /// The condition (1-based, a row of `Conditions`).
    pub(super) condition: usize,
    /// The realisation of that condition (1-based).
    pub(super) realisation: u64,
    /// A sample every this many time steps.
    pub(super) every: u64,
}

/// The typed input.
pub struct Input {
    pub(super) sim: Simulator,
    pub(super) conditions: Vec<Cond>,
    pub(super) series: SeriesPick,
    pub(super) vertical_prismatic: f64,
    pub(super) deterministic: Option<Deterministic>,
    pub(super) place: Place,
}

/// The models' output.
pub struct Output {
    pub(super) zeta: f64,
    pub(super) roll_period: f64,
    /// (condition, realisation, result), in that order.
    pub(super) runs: Vec<(usize, u64, RunResult)>,
    /// Per condition: RMS of the linearised equation and of the slope model, rad.
    pub(super) linear: Vec<Option<(f64, f64)>>,
    pub(super) gz: DesignCriteria,
    pub(super) series: Vec<Sample>,
    pub(super) series_eta: Vec<f64>,
    /// A deterministic run: the wave at the probe beside the time series (else empty).
    pub(super) series_probe: Vec<f64>,
    /// The conditions as run (a deterministic run: the train's Hs and peak period).
    pub(super) conditions: Vec<Cond>,
    /// A measured series beside the time series (else empty), deg.
    pub(super) series_measured: Vec<f64>,
    /// The comparison with a measured series.
    pub(super) comparison: Option<Comparison>,
    /// A tailored series condition: its train at the probe, one sample per time step (else
    /// empty), m.
    pub(super) wave_maker: Vec<f64>,
    /// With a hull: its GZ table.
    pub(super) hull: Option<HullTable>,
}

/// Simulated against measured roll (docs/models/wave_train.md §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// Pearson correlation.
    pub correlation: f64,
    /// RMS of the difference, deg.
    pub rms_difference_deg: f64,
    /// The shift of the simulated series that maximises the cross-correlation, s.
    pub lag_s: f64,
    /// The length of the window compared, s.
    pub window_s: f64,
}
