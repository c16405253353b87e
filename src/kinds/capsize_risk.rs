//! Kind `capsize-risk`: capsize risk from simulated maximum roll angles (docs/WORKBOOKS.md §5,
//! docs/models/capsize.md).

use super::common::conditions::{headings, speeds, HEADINGS, SPEEDS};
use super::common::hull::{self as hull_kind, HullTable, HULL_SIDE_INPUT};
use super::common::scatter::{normalise_list, normalise_matrix};
use super::common::simulator::{
    integer, read_simulator, Cond as RollCond, SeawayKind, Simulator, GZ, HULL_OFFSETS_SHEET,
    ROLL_MODEL_ROWS,
};
use super::driver::progress::Progress;
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Row, SheetSpec, Ty,
    ANY, POS,
};
use super::driver::types::{KindInfo, TCell, Table};
use super::driver::words::Word;
use super::driver::{
    num, table, text, Chart, Col, Fmt, Kind, Line, Notes, Part, ReadCtx, Report, Reported,
    ResultRow, SideInput, SideMode, SideOutput,
};
use crate::models::capsize::evaluate_condition;
use crate::models::capsize::{
    ConditionRisk, FitMethod, FitSettings, Fitted, Gumbel, Key, Risk, RiskCase,
};
use crate::models::capsize::{RISK_INTOLERABLE_PER_YEAR, RISK_NEGLIGIBLE_PER_YEAR};
use crate::models::Share;
use crate::models::G;
use crate::workbook::problem::ok_unless;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, Fill, Out, SheetOut};
use crate::workbook::Problem;
use rayon::prelude::*;
use std::collections::BTreeMap;

/// The models the kind calls.
#[rustfmt::skip]
const MODELS: &[&str] = &["capsize-risk", "wave-spectrum", "encounter-frequency", "cfe-roll", "roll-simulation"];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "capsize-risk",
    "Capsize risk",
    "capsize risk from simulated maximum roll angles (McTaggart & de Kat)",
    SHEETS,
    MODELS,
)
.with_side_inputs(
    &[
        SideInput {
            name: "samples",
            help: "Simulated maxima as CSV (the Samples columns), replacing the Samples sheet",
            mode: SideMode::Streamed("Samples"),
        },
        HULL_SIDE_INPUT,
    ],
    &[],
)
.with_side_outputs(&[SideOutput {
    name: "samples-out",
    table: "simulated_samples",
    help: "capsize-risk with samples_source = simulate: also write the simulated maxima as a CSV in the --samples format (one run, not a batch)",
    needs: "simulated no samples (capsize-risk with samples_source = simulate does)",
}]);

/// The kind.
pub struct CapsizeRisk;

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    
    
    use crate::kinds::driver::sheet_spec::Param;
    pub const CAPSIZE_ANGLE_DEG: Param = Param::new("capsize_angle_deg", "capsize angle φ_c", "deg", Ty::Number(Bound::Excl(0.0), Bound::Excl(180.0)), D::Num(70.0)).example(X::Num(70.0), "the study assumed capsize at 70°");
    pub const STOP_ANGLE_DEG: Param = Param::new("stop_angle_deg", "stop angle of the simulations: maxima at or above it are runs that capsized", "deg", Ty::Number(Bound::Excl(0.0), Bound::Incl(180.0)), D::Computed("max(90, capsize_angle_deg)")).example(X::Empty, "at least capsize_angle_deg");
    pub const SIMULATION_DURATION_H: Param = Param::new("simulation_duration_h", "duration of each simulation D_s", "h", POS, D::Num(0.5)).plausible(0.0, 8766.0).example(X::Num(0.5), "30-minute simulations");
    pub const EXPOSURE_DURATION_H: Param = Param::new("exposure_duration_h", "exposure duration D", "h", POS, D::Num(1.0)).plausible(0.0, 8766.0).example(X::Num(1.0), "hourly risk");
    pub const FRACTION_AT_SEA: Param = Param::new("fraction_at_sea", "fraction of the year at sea", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)), D::Num(0.33)).example(X::Num(0.33), "");
    pub const SAMPLES_SOURCE: Param = Param::new("samples_source", "where the maxima come from", "sheet|simulate", Ty::Word(SamplesSource::WORDS), D::Word("sheet")).example(X::Text("sheet"), "sheet: the Samples sheet or --samples; simulate: the study of docs/models/capsize.md §7 with the Roll model and GZ curve sheets");
    pub const REALISATIONS: Param = Param::new("realisations", "realisations per simulated condition (simulate)", "—", Ty::Number(Bound::Incl(3.0), Bound::Incl(10000.0)), D::Num(10.0)).example(X::Num(10.0), "an integer ≥ 3");
    pub const REALISATIONS_HIGH: Param = Param::new("realisations_high", "realisations where P(C_D | c) > 1e-3 (simulate)", "—", Ty::Number(Bound::Incl(3.0), Bound::Incl(10000.0)), D::Num(20.0)).example(X::Num(20.0), "an integer ≥ realisations");
    pub const RISK_FLOOR: Param = Param::new("risk_floor", "go down the Hs rows while P(C_D | c) ≥ this (simulate)", "—", Ty::Number(Bound::Excl(0.0), Bound::Excl(1.0)), D::Num(1e-6)).example(X::Num(1e-6), "the first Hs below it is simulated and scaled to the lower ones");
    pub const FIT_UPPER_RANGE_DEG: Param = Param::new("fit_upper_range_deg", "fit the samples within this range of the largest (0 = all)", "deg", Ty::Number(Bound::Incl(0.0), Bound::Open), D::Num(30.0)).example(X::Num(30.0), "lsq-study");
    pub const FIT_MIN_POINTS: Param = Param::new("fit_min_points", "fit at least this many samples", "—", Ty::Number(Bound::Incl(3.0), Bound::Open), D::Num(5.0)).example(X::Num(5.0), "an integer ≥ 3");
    pub const GUMBEL_FIT: Param = Param::new("gumbel_fit", "fit method", "lsq-study|mle", Ty::Word(GumbelFit::WORDS), D::Word("lsq-study")).example(X::Text("lsq-study"), "lsq-study: the study's procedure; mle: maximum likelihood");
    pub const BIAS_CORRECTION: Param = Param::new("bias_correction", "apply a = â (1 − 0.64/√N) (lsq-study only)", "yes/no", Ty::Switch, D::Switch(true)).example(X::Switch(true), "");
}

#[rustfmt::skip]
const ROWS: &[Row] = &[
    Row::Section("Capsize criterion and durations"),
    key::CAPSIZE_ANGLE_DEG.row(),
    key::STOP_ANGLE_DEG.row(),
    key::SIMULATION_DURATION_H.row(),
    key::EXPOSURE_DURATION_H.row(),
    key::FRACTION_AT_SEA.row(),
    Row::Section("Samples"),
    key::SAMPLES_SOURCE.row(),
    key::REALISATIONS.row(),
    key::REALISATIONS_HIGH.row(),
    key::RISK_FLOOR.row(),
    Row::Section("Gumbel fit"),
    key::FIT_UPPER_RANGE_DEG.row(),
    key::FIT_MIN_POINTS.row(),
    key::GUMBEL_FIT.row(),
    key::BIAS_CORRECTION.row(),
];

/// The columns of the list `SAMPLES`, each declared once.
#[rustfmt::skip]
pub(crate) mod samples {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const SPEED_KN: Column = col("speed_kn", ANY, true, "kn (a value of Speeds)").plausible(0.0, 80.0);
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg (nearest heading bin within half its width)");
    pub const HS_M: Column = col("hs_m", ANY, true, "m (an Hs row of the scatter)").plausible(0.0, 30.0);
    pub const TP_S: Column = col("tp_s", ANY, true, "s (a Tp column of the scatter)");
    pub const MAX_ROLL_DEG: Column = col("max_roll_deg", ANY, true, "deg, largest |roll| of the simulation, in [0, 180]");
}

#[rustfmt::skip]
const SAMPLES: List = List {
    columns: &[samples::SPEED_KN, samples::HEADING_DEG, samples::HS_M, samples::TP_S, samples::MAX_ROLL_DEG],
    unique: &[],
    examples: &[],
};

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Capsize risk",
        required: true,
        guidance: &[
            "seakeep capsize risk from simulated maximum roll angles (McTaggart & de Kat frigate study)",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas.",
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(ROWS, None),
    },
    SheetSpec { name: "Speeds", required: true, guidance: &["Speed distribution (normalised to 1 with a warning)."], content: Content::List(SPEEDS) },
    SheetSpec {
        name: "Headings",
        required: true,
        guidance: &["Heading distribution: 0° following, 90° beam from starboard, 180° head seas. The template's 0° and 180° bins have half width (7.5°)."],
        content: Content::List(HEADINGS),
    },
    SheetSpec {
        name: "Scatter diag.",
        required: true,
        guidance: &["Scattergram Hs (m) × Tp (s), counts or probabilities (normalised). Default: Bales (1981) North Atlantic as adapted for the study."],
        content: Content::Matrix(MatrixSpec { corner: "Hs \\ Tp", accepts: &[PeriodKind::Tp], template_csv: include_str!("../../data/bales_north_atlantic_tp.csv") }),
    },
    SheetSpec {
        name: "Samples",
        required: false,
        guidance: &["One row per simulation: its condition and its largest |roll| (deg). A capsized run reports at least the simulator's stop angle. --samples FILE.csv replaces this sheet."],
        content: Content::List(SAMPLES),
    },
    SheetSpec {
        name: "Roll model",
        required: false,
        guidance: &[
            "Only with samples_source = simulate: the ship and the roll simulation of docs/WORKBOOKS.md §6 (the roll-simulation kind's keys but its duration, φ_c, stop angle and realisations, which are this kind's).",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas.",
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(ROLL_MODEL_ROWS, None),
    },
    SheetSpec {
        name: "GZ curve",
        required: false,
        guidance: &["Only with samples_source = simulate and no hull: righting arm GZ (m) against heel (deg), from 0 to at least the stop angle. The template's curve is ILLUSTRATIVE (docs/WORKBOOKS.md §6): replace it with the ship's hydrostatics, or give the hull."],
        content: Content::List(GZ),
    },
    HULL_OFFSETS_SHEET,
    sheet_spec::FORMULAS_SHEET,
];

/// Where the maxima come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SamplesSource {
    /// The `Samples` sheet or a `--samples` CSV.
    Sheet,
    /// Simulated here with the roll simulation (docs/models/capsize.md §7).
    Simulate,
}
words!(SamplesSource { "sheet" => SamplesSource::Sheet, "simulate" => SamplesSource::Simulate });

/// The fit method word of `gumbel_fit`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GumbelFit {
    /// The study's least squares.
    LsqStudy,
    /// Maximum likelihood.
    Mle,
}
words!(GumbelFit { "lsq-study" => GumbelFit::LsqStudy, "mle" => GumbelFit::Mle });

type R = ResultRow<Output>;
#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("capsize_probability_exposure", "capsize probability in the exposure duration P(C_D)", "—", Fmt::Probability, |o| Some(o.risk.exposure)),
    R::new("capsize_probability_exposure_sd", "its sample-size standard deviation", "—", Fmt::Probability, |o| Some(o.risk.exposure_sd)),
    R::new("capsize_probability_annual", "annual capsize probability", "—", Fmt::Probability, |o| Some(o.risk.annual)),
    R::new("n_conditions_fitted", "conditions with a Gumbel fit", "—", Fmt::Count, |o| Some(o.n_fitted as f64)),
    R::new("n_conditions_scaled", "conditions scaled from a higher simulated Hs", "—", Fmt::Count, |o| Some((o.risk.conditions.len() - o.n_fitted) as f64)),
    R::new("n_simulations", "simulations run (samples_source = simulate)", "—", Fmt::Count, |o| o.simulated.as_ref().map(|s| s.len() as f64)).if_missing("samples_source = sheet: nothing simulated"),
    R::new("n_simulated_capsizes", "simulations that capsized (samples_source = simulate)", "—", Fmt::Count, |o| o.simulated.as_ref().map(|s| s.iter().filter(|x| x.capsized).count() as f64)).if_missing("samples_source = sheet: nothing simulated"),
    R::new("most_likely_coverage", "share of the risk in the most_likely table", "—", Fmt::Real, |o| o.given(o.top.iter().map(|c| c.weight * c.p_capsize).sum())),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

/// Nominal Gumbel parameters of the synthetic maxima: b = Hs β, a = 0.15 Hs β with
/// β = 0.8 R(Tp) (0.25 + |sin μ|) (1 + 0.01 V), R a roll resonance at 11.7 s with 15 %
/// damping. Proportional to Hs, so the study's scaling of lower Hs is exact for them.
pub fn synthetic_gumbel(speed_kn: f64, heading_deg: f64, hs: f64, tp: f64) -> (f64, f64) {
    let r = 11.7 / tp;
    let res = 1.0 / ((1.0 - r * r).powi(2) + (0.3 * r).powi(2)).sqrt();
    let beta = 0.8 * res * (0.25 + heading_deg.to_radians().sin().abs()) * (1.0 + 0.01 * speed_kn);
    (hs * beta, 0.15 * hs * beta)
}

/// The exact hourly capsize probability of the synthetic frigate case: the template's speeds
/// (1/3 each), headings (0–180° in 15°, half-width end bins), the Bales scatter, φ_c = 70°,
/// D/D_s = 2, with the nominal Gumbel parameters of [`synthetic_gumbel`] at the simulated
/// headings — the answer a fit of infinitely many samples would give.
pub fn synthetic_truth() -> f64 {
    let (periods, hs, values) =
        sheet_spec::parse_csv_matrix(include_str!("../../data/bales_north_atlantic_tp.csv"));
    let total: f64 = values.iter().flatten().sum();
    let mut p = 0.0;
    for v in [10.0, 17.0, 24.0] {
        for i in 0..13 {
            let ph = if i == 0 || i == 12 {
                1.0 / 24.0
            } else {
                1.0 / 12.0
            };
            let simulated = match i {
                0 => 3.75,
                12 => 176.25,
                _ => 15.0 * i as f64,
            };
            for (k, h) in hs.iter().enumerate() {
                for (l, tp) in periods.iter().enumerate() {
                    let w = values[k].get(l).copied().unwrap_or(0.0) / total * ph / 3.0;
                    if w > 0.0 {
                        let (b, a) = synthetic_gumbel(v, simulated, *h, *tp);
                        p += w * crate::models::capsize::capsize_probability(
                            &crate::models::capsize::Gumbel { b, a },
                            70.0,
                            2.0,
                            1,
                        )
                        .0;
                    }
                }
            }
        }
    }
    p
}

/// Synthetic samples (speed, heading, Hs, Tp, max roll) for every (speed, heading, Tp) at the
/// highest Hs row with probability of the Tp column, from [`synthetic_gumbel`] with a fixed
/// seed; the 0° and 180° bins are simulated at 3.75° and 176.25° as in the study; values are
/// clamped to [0, 90]° (a capsized run reports the stop angle).
pub fn synthetic_samples(per_condition: usize, seed: u64) -> Vec<[f64; 5]> {
    synthetic_samples_at(per_condition, seed, false)
}

/// As [`synthetic_samples`]; with `every_cell` at every scatter cell with probability instead
/// of only the highest Hs of each Tp column.
pub fn synthetic_samples_at(per_condition: usize, seed: u64, every_cell: bool) -> Vec<[f64; 5]> {
    let (periods, hs, values) =
        sheet_spec::parse_csv_matrix(include_str!("../../data/bales_north_atlantic_tp.csv"));
    let mut rng = crate::models::SplitMix64(seed);
    let mut out = Vec::new();
    for v in [10.0, 17.0, 24.0] {
        for i in 0..13 {
            let nominal = 15.0 * i as f64;
            let simulated = match i {
                0 => 3.75,
                12 => 176.25,
                _ => nominal,
            };
            for (j, tp) in periods.iter().enumerate() {
                let rows: Vec<usize> = if every_cell {
                    (0..hs.len())
                        .filter(|k| values[*k].get(j).is_some_and(|x| *x > 0.0))
                        .collect()
                } else {
                    (0..hs.len())
                        .rev()
                        .find(|k| values[*k].get(j).is_some_and(|x| *x > 0.0))
                        .into_iter()
                        .collect()
                };
                for k in rows {
                    let (b, a) = synthetic_gumbel(v, simulated, hs[k], *tp);
                    for _ in 0..per_condition {
                        let x = rng.gumbel(b, a);
                        out.push([
                            v,
                            simulated,
                            hs[k],
                            *tp,
                            (x.clamp(0.0, 90.0) * 1e4).round() / 1e4,
                        ]);
                    }
                }
            }
        }
    }
    out
}

/// The columns of a sample, in the order of [`Assign::key`]'s arguments.
const SAMPLE_COLUMNS: [Column; 5] = [
    samples::SPEED_KN,
    samples::HEADING_DEG,
    samples::HS_M,
    samples::TP_S,
    samples::MAX_ROLL_DEG,
];

/// Assigns samples to conditions.
struct Assign<'a> {
    speeds: &'a [Share],
    headings: &'a [Share],
    widths: Vec<f64>,
    hs: &'a [f64],
    tp: &'a [f64],
}

impl Assign<'_> {
    /// The condition of a sample, or the index in [`SAMPLE_COLUMNS`] of the faulty value
    /// with the message.
    fn key(&self, v: f64, h: f64, hs: f64, tp: f64, roll: f64) -> Result<Key, (usize, String)> {
        if !(0.0..=180.0).contains(&roll) {
            return Err((
                4,
                format!("max_roll_deg must lie in [0, 180], found {roll}"),
            ));
        }
        let near = |list: &[f64], x: f64, at: usize| {
            list.iter()
                .position(|y| (y - x).abs() <= 1e-6)
                .ok_or_else(|| {
                    (
                        at,
                        format!("{} {x} is not a value of the table", SAMPLE_COLUMNS[at].key),
                    )
                })
        };
        let iv = near(
            &self.speeds.iter().map(|s| s.value).collect::<Vec<_>>(),
            v,
            0,
        )?;
        let k = near(self.hs, hs, 2)?;
        let l = near(self.tp, tp, 3)?;
        let h = h.rem_euclid(360.0);
        let dist = |a: f64| {
            let d = (a - h).abs() % 360.0;
            d.min(360.0 - d)
        };
        let (ih, d) = self
            .headings
            .iter()
            .enumerate()
            .map(|(i, x)| (i, dist(x.value)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .ok_or((1, "no headings".to_string()))?;
        if d > self.widths[ih] / 2.0 + 1e-9 {
            return Err((
                1,
                format!("heading_deg {h} is not within half the bin width of any heading"),
            ));
        }
        Ok((iv, ih, k, l))
    }
}

/// Bin widths of sorted headings: interior (h_{i+1} − h_{i−1})/2, ends (h_1 − h_0)/2.
fn bin_widths(h: &[Share]) -> Vec<f64> {
    let n = h.len();
    if n < 2 {
        return vec![360.0; n];
    }
    (0..n)
        .map(|i| match i {
            0 => (h[1].value - h[0].value) / 2.0,
            _ if i == n - 1 => (h[n - 1].value - h[n - 2].value) / 2.0,
            _ => (h[i + 1].value - h[i - 1].value) / 2.0,
        })
        .collect()
}

/// The most rows a `--samples` CSV may have: 10 million maxima (80 MB in memory), a thousand
/// times the study's 8 400 simulations.
pub const MAX_SAMPLE_ROWS: usize = 10_000_000;

/// The five numbers of a samples line, read from its fields `idx` (the columns `want`); or
/// the first column (its position in `want`) that is not a finite number, with the message.
fn sample_values(
    record: &crate::workbook::csv::Record,
    idx: &[usize],
    want: &[&str],
) -> Result<[f64; 5], (usize, String)> {
    let mut vals = [0.0; 5];
    let mut bad = None;
    for (j, c) in idx.iter().enumerate() {
        match record.fields.get(*c).map(|x| (x, x.parse::<f64>())) {
            Some((_, Ok(x))) if x.is_finite() => vals[j] = x,
            Some((t, _)) => bad = Some((j, format!("{} must be a number, found \"{t}\"", want[j]))),
            None => bad = Some((j, format!("the line has no {} column", want[j]))),
        }
    }
    bad.map_or(Ok(vals), Err)
}

/// Reads samples from a CSV with the `Samples` columns (any order), streaming, at most
/// `max_rows` data rows.
fn read_csv(
    path: &std::path::Path,
    assign: &Assign,
    samples: &mut BTreeMap<Key, Vec<f64>>,
    max_rows: usize,
) -> Result<usize, Vec<Problem>> {
    let mut file = crate::workbook::csv::open(path).map_err(|p| vec![p])?;
    let name = file.name().to_string();
    let want: Vec<&str> = SAMPLE_COLUMNS.iter().map(|c| c.key).collect();
    let header = match file.next() {
        Some(Ok(h)) => h,
        Some(Err(p)) => return Err(vec![p]),
        None => {
            return Err(vec![Problem::general(format!(
                "{name}: the file is empty; expected a header {}",
                want.join(",")
            ))])
        }
    };
    let cols: Vec<String> = header.fields.iter().map(str::to_lowercase).collect();
    let idx: Vec<usize> = want
        .iter()
        .filter_map(|w| cols.iter().position(|c| c == w))
        .collect();
    if idx.len() < want.len() {
        return Err(vec![Problem::general(format!(
            "{name}:{}: the header must name the columns {} (found {})",
            header.line,
            want.join(", "),
            cols.join(", ")
        ))]);
    }
    let mut problems = Vec::new();
    let (mut more, mut n) = (0usize, 0usize);
    for (i, record) in file.enumerate() {
        let record = match record {
            Ok(r) => r,
            Err(p) => {
                problems.push(p);
                break;
            }
        };
        if i >= max_rows {
            return Err(vec![Problem::general(format!(
                "{name}:{}: more than {max_rows} samples; seakeep reads at most that many",
                record.line
            ))]);
        }
        let vals = sample_values(&record, &idx, &want);
        match vals.and_then(|v| assign.key(v[0], v[1], v[2], v[3], v[4]).map(|k| (k, v))) {
            Ok((k, vals)) => {
                samples.entry(k).or_default().push(vals[4]);
                n += 1;
            }
            Err((j, m)) if problems.len() < 50 => {
                // the CSV's line as the row and its field as the column, as for a sheet
                let row = u32::try_from(record.line.saturating_sub(1)).unwrap_or(u32::MAX);
                let col = u32::try_from(idx[j]).unwrap_or(u32::MAX);
                problems.push(Problem::cell(&name, row, col, m));
            }
            Err(_) => more += 1,
        }
    }
    if more > 0 {
        problems.push(Problem::general(format!(
            "{name}: {more} more lines with problems"
        )));
    }
    ok_unless(problems, n)
}

/// The typed input.
pub struct Input {
    case: RiskCase,
    study: Option<Study>,
}

/// The simulated study of `samples_source = simulate` (docs/models/capsize.md §7).
pub struct Study {
    sim: Simulator,
    plan: StudyPlan,
}

/// P(C_D | c) above which a simulated condition is topped up to `realisations_high`.
pub const TOP_UP_ABOVE: f64 = 1e-3;

/// One simulation of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Simulated {
    /// The condition.
    pub key: Key,
    /// The heading simulated (the bin's centre), deg.
    pub heading_deg: f64,
    /// Realisation, 0-based.
    pub realisation: u64,
    /// Largest |roll|, deg (at least the stop angle when it capsized).
    pub max_roll_deg: f64,
    /// Whether it capsized.
    pub capsized: bool,
}

/// The models' output.
pub struct Output {
    risk: Risk,
    n_fitted: usize,
    top: Vec<ConditionRisk>,
    /// The simulations of a simulated study, in condition then realisation order.
    simulated: Option<Vec<Simulated>>,
    /// A simulated study on a hull: its GZ table.
    hull: Option<HullTable>,
}

impl Output {
    /// A share of the total risk (P(· | C)), not available when the risk is 0.
    fn given(&self, x: f64) -> Option<f64> {
        (self.risk.exposure > 0.0).then(|| x / self.risk.exposure)
    }
}

/// The samples of the sheet or of the `--samples` CSV, by condition.
fn samples(
    ctx: &mut ReadCtx<'_>,
    assign: &Assign,
) -> Result<BTreeMap<Key, Vec<f64>>, Vec<Problem>> {
    let mut samples: BTreeMap<Key, Vec<f64>> = BTreeMap::new();
    if let Some(path) = ctx.side_file("samples") {
        let n = read_csv(path, assign, &mut samples, MAX_SAMPLE_ROWS)?;
        ctx.notes.log.push(format!(
            "{n} samples read from {} (the Samples sheet, if any, is not used and not copied)",
            path.display()
        ));
        return Ok(samples);
    }
    let mut bad = Vec::new();
    for r in ctx.list("Samples") {
        let values: Result<Vec<f64>, Problem> = SAMPLE_COLUMNS
            .iter()
            .map(|k| r.need(k, "Samples"))
            .collect();
        let v = match values {
            Ok(v) => v,
            Err(p) => {
                bad.push(p);
                continue;
            }
        };
        match assign.key(v[0], v[1], v[2], v[3], v[4]) {
            Ok(k) => samples.entry(k).or_default().push(v[4]),
            Err((j, m)) => bad.push(r.at(&SAMPLE_COLUMNS[j], "Samples", m)),
        }
    }
    ok_unless(bad, samples)
}

/// The problems of a failed risk evaluation, naming the conditions.
fn risk_problems(case: &RiskCase, e: crate::models::capsize::RiskProblems) -> Vec<Problem> {
    let name = |k: &Key| {
        format!(
            "(speed {} kn, heading {}°, Hs {} m, Tp {} s)",
            case.speeds[k.0].value, case.headings[k.1].value, case.hs[k.2], case.tp[k.3]
        )
    };
    let list = |v: Vec<String>| {
        let n = v.len();
        let mut s: Vec<String> = v.into_iter().take(30).collect();
        if n > 30 {
            s.push(format!("and {} more", n - 30));
        }
        s.join(", ")
    };
    let mut p = Vec::new();
    if !e.too_few.is_empty() {
        p.push(Problem::sheet(
            "Samples",
            format!(
                "{} conditions have only 1 or 2 samples (at least 3 are needed): {}",
                e.too_few.len(),
                list(
                    e.too_few
                        .iter()
                        .map(|(k, n)| format!("{} with {n}", name(k)))
                        .collect()
                )
            ),
        ));
    }
    if !e.missing.is_empty() {
        p.push(Problem::sheet("Samples", format!("{} scatter cells with probability have neither samples nor a simulated higher Hs to scale from: {}", e.missing.len(), list(e.missing.iter().map(name).collect()))));
    }
    if !e.empirical_source.is_empty() {
        p.push(Problem::sheet("Samples", format!("{} scatter cells would be scaled from a simulated higher Hs whose fit is empirical (too few distinct maxima below the stop angle); simulate a lower Hs of the column: {}", e.empirical_source.len(), list(e.empirical_source.iter().map(|(k, k2)| format!("{} from Hs {} m", name(k), case.hs[*k2])).collect()))));
    }
    for (k, m) in e.failed {
        p.push(Problem::sheet("Samples", format!("{}: {m}", name(&k))));
    }
    p
}

/// The fit settings, with `fit_min_points` an integer.
fn fit_settings(ctx: &ReadCtx<'_>) -> Result<FitSettings, Vec<Problem>> {
    let min_points = ctx.num(&key::FIT_MIN_POINTS)?;
    if min_points.fract() != 0.0 {
        return Err(vec![ctx.at(
            &key::FIT_MIN_POINTS,
            format!("'fit_min_points' must be an integer ≥ 3, found {min_points}"),
        )]);
    }
    Ok(FitSettings {
        method: match ctx.word::<GumbelFit>(&key::GUMBEL_FIT)? {
            GumbelFit::Mle => FitMethod::Mle,
            GumbelFit::LsqStudy => FitMethod::LsqStudy {
                bias_correction: ctx.switch(&key::BIAS_CORRECTION)?,
            },
        },
        upper_range_deg: ctx.num(&key::FIT_UPPER_RANGE_DEG)?,
        min_points: min_points as usize,
    })
}

/// The heading each bin is simulated at: the centre (lo + hi)/2 of its bin, the interior bins
/// reaching half way to their neighbours and the end bins from their heading to half way
/// (3.75° and 176.25° for the study's 0–180° in 15°).
fn bin_centres(h: &[Share]) -> Vec<f64> {
    let n = h.len();
    (0..n)
        .map(|i| {
            if n < 2 {
                return h[i].value;
            }
            let lo = if i == 0 {
                h[0].value
            } else {
                (h[i - 1].value + h[i].value) / 2.0
            };
            let hi = if i == n - 1 {
                h[n - 1].value
            } else {
                (h[i].value + h[i + 1].value) / 2.0
            };
            (lo + hi) / 2.0
        })
        .collect()
}

/// Reads the simulated study: the `Roll model` and `GZ curve` sheets and the study keys.
fn read_study(
    ctx: &mut ReadCtx<'_>,
    headings: &[Share],
    capsize: f64,
    stop: f64,
    simulation_h: f64,
) -> Result<Study, Vec<Problem>> {
    if ctx.side_file("samples").is_some() {
        return Err(vec![ctx.at(&key::SAMPLES_SOURCE,
            "--samples together with samples_source = simulate: give one source of maxima (set samples_source = sheet to read the file)",
        )]);
    }
    let with_hull = hull_kind::given(ctx);
    let missing: Vec<&str> = ["Roll model", "GZ curve"]
        .into_iter()
        .filter(|s| ctx.book.sheet(s).is_none() && !(with_hull && *s == "GZ curve"))
        .collect();
    if !missing.is_empty() {
        return Err(vec![ctx.at(
            &key::SAMPLES_SOURCE,
            format!(
                "samples_source = simulate needs the sheet(s) {} (the template has them)",
                missing
                    .iter()
                    .map(|s| format!("'{s}'"))
                    .collect::<Vec<_>>()
                    .join(" and ")
            ),
        )]);
    }
    if ctx
        .book
        .sheet("Samples")
        .is_some_and(|_| !ctx.list("Samples").is_empty())
    {
        ctx.notes.log.push("samples_source = simulate: the rows of the Samples sheet are not used (the simulated ones are in simulated_samples)".into());
    }
    let realisations = integer(ctx, &key::REALISATIONS)?;
    let realisations_high = integer(ctx, &key::REALISATIONS_HIGH)?;
    if realisations_high < realisations {
        return Err(vec![ctx.at(
            &key::REALISATIONS_HIGH,
            format!("realisations_high {realisations_high} is below realisations {realisations}"),
        )]);
    }
    let sim = read_simulator(ctx, "Roll model", capsize, stop, simulation_h * 3600.0)?;
    Ok(Study {
        sim,
        plan: StudyPlan {
            realisations,
            realisations_high,
            risk_floor: ctx.num(&key::RISK_FLOOR)?,
            simulated_heading: bin_centres(headings),
        },
    })
}

/// How the adaptive study chooses its simulations (docs/models/capsize.md §7).
#[derive(Debug, Clone, PartialEq)]
pub struct StudyPlan {
    /// Realisations of every simulated condition.
    pub realisations: u64,
    /// Realisations where P(C_D | c) > [`TOP_UP_ABOVE`].
    pub realisations_high: u64,
    /// Go down the Hs rows of a column while P(C_D | c) is at least this.
    pub risk_floor: f64,
    /// The heading each bin is simulated at, by heading index.
    pub simulated_heading: Vec<f64>,
}

/// The adaptive study \[S\] (docs/models/capsize.md §7) with any simulator: for every (speed,
/// heading bin, Tp column) with probability, the Hs rows of the column with probability from
/// the largest down — `realisations` runs, topped up to `realisations_high` when P(C_D | c) >
/// 1e-3 — while P(C_D | c) ≥ `risk_floor`; the first Hs below the floor is the last simulated
/// (an empirical condition is not a scaling source, so the study goes on below one).
/// `run(key, from, to)` gives realisations `from..to` of a condition as (largest |roll| in deg,
/// capsized). Columns run in parallel and are collected in order, so with a simulator whose
/// realisations do not depend on the threads, neither do the samples.
///
/// # Errors
/// The condition whose simulation or fit failed, with the message.
pub fn adaptive_study<F>(
    case: &RiskCase,
    plan: &StudyPlan,
    run: F,
    progress: &Progress,
) -> Result<Vec<Simulated>, (Key, String)>
where
    F: Fn(Key, u64, u64) -> Result<Vec<(f64, bool)>, String> + Sync,
{
    let (nh, nhs, ntp) = (case.headings.len(), case.hs.len(), case.tp.len());
    let columns: Vec<(usize, usize, usize)> = (0..case.speeds.len())
        .flat_map(|iv| (0..nh).flat_map(move |ih| (0..ntp).map(move |l| (iv, ih, l))))
        .filter(|&(iv, ih, l)| {
            case.speeds[iv].probability > 0.0
                && case.headings[ih].probability > 0.0
                && (0..nhs).any(|k| case.p[k][l] > 0.0)
        })
        .collect();
    let lim = case.limits();
    progress.start(columns.len() as u64, "scatter columns");
    let column = |&(iv, ih, l): &(usize, usize, usize)| -> Result<Vec<Simulated>, (Key, String)> {
        let mut out = Vec::new();
        for k in (0..nhs).rev().filter(|k| case.p[*k][l] > 0.0) {
            let key = (iv, ih, k, l);
            let batch = |from: u64, to: u64| -> Result<Vec<Simulated>, (Key, String)> {
                let runs = run(key, from, to).map_err(|m| (key, m))?;
                let capsizes = runs.iter().filter(|x| x.1).count() as u64;
                progress.ran(runs.len() as u64, capsizes);
                Ok(runs
                    .into_iter()
                    .zip(from..)
                    .map(|((max_roll_deg, capsized), realisation)| Simulated {
                        key,
                        heading_deg: plan.simulated_heading[ih],
                        realisation,
                        max_roll_deg,
                        capsized,
                    })
                    .collect())
            };
            let fit_of = |runs: &[Simulated]| {
                let maxima: Vec<f64> = runs.iter().map(|x| x.max_roll_deg).collect();
                evaluate_condition(&maxima, &case.fit, &lim).map_err(|e| (key, e.message))
            };
            let mut runs = batch(0, plan.realisations)?;
            let mut fit = fit_of(&runs)?;
            if fit.p > TOP_UP_ABOVE && plan.realisations_high > plan.realisations {
                runs.extend(batch(plan.realisations, plan.realisations_high)?);
                fit = fit_of(&runs)?;
            }
            out.extend(runs);
            if fit.p < plan.risk_floor && !matches!(fit.fitted, Fitted::Empirical(_)) {
                break;
            }
        }
        progress.part_done();
        Ok(out)
    };
    let done: Result<Vec<Vec<Simulated>>, (Key, String)> = columns.par_iter().map(column).collect();
    progress.finish();
    done.map(|v| v.into_iter().flatten().collect())
}

/// The study with the roll simulation: realisation r of condition (i, j, k, l) seeded by
/// (random_seed, ((i n_heading + j) n_hs + k) n_tp + l, r), realisations in parallel.
fn simulate_study(
    case: &RiskCase,
    st: &Study,
    sim: &Simulator,
    clipped: &std::sync::atomic::AtomicU64,
    progress: &Progress,
) -> Result<Vec<Simulated>, Vec<Problem>> {
    let (nh, nhs, ntp) = (case.headings.len(), case.hs.len(), case.tp.len());
    let run = |(iv, ih, k, l): Key, from: u64, to: u64| {
        let index = (((iv * nh + ih) * nhs + k) * ntp + l) as u64;
        let cond = RollCond {
            speed_kn: case.speeds[iv].value,
            heading_deg: st.plan.simulated_heading[ih],
            hs: case.hs[k],
            tp: case.tp[l],
            realisations: to,
            seaway: SeawayKind::Irregular,
            design: None,
        };
        (from..to)
            .into_par_iter()
            .map(|r| {
                sim.run(index, &cond, r, None, progress.stop_flag())
                    .map(|(o, _)| {
                        clipped.fetch_add(o.clipped_steps, std::sync::atomic::Ordering::Relaxed);
                        (o.max_rad.to_degrees(), o.capsized)
                    })
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())
    };
    adaptive_study(case, &st.plan, run, progress).map_err(|(k, m)| {
        vec![Problem::general(format!(
            "the simulation of (speed {} kn, heading {}°, Hs {} m, Tp {} s) failed: {m}",
            case.speeds[k.0].value, st.plan.simulated_heading[k.1], case.hs[k.2], case.tp[k.3]
        ))]
    })
}

/// ζ_ref of a study's hull table (docs/models/roll_sim.md §3): 4 σ_ζeff of every condition with
/// probability — σ_ζeff is linear in Hs and does not depend on the speed, so per heading bin
/// and Tp column the column's largest Hs with probability stands for the column.
fn study_zeta_ref(case: &RiskCase, st: &Study) -> Result<f64, crate::models::ModelError> {
    let mut conds = Vec::new();
    for (ih, h) in case.headings.iter().enumerate() {
        if h.probability <= 0.0 {
            continue;
        }
        for (l, tp) in case.tp.iter().enumerate() {
            let hs = (0..case.hs.len())
                .filter(|k| case.p[*k][l] > 0.0)
                .map(|k| case.hs[k])
                .fold(0.0, f64::max);
            if hs > 0.0 {
                conds.push(RollCond {
                    speed_kn: 0.0,
                    heading_deg: st.plan.simulated_heading[ih],
                    hs,
                    tp: *tp,
                    realisations: 1,
                    seaway: SeawayKind::Irregular,
                    design: None,
                });
            }
        }
    }
    st.sim.zeta_ref(&conds)
}

/// The Log lines of a simulated study.
fn study_notes(case: &RiskCase, st: &Study, runs: &[Simulated], notes: &mut Notes) {
    let mut per: BTreeMap<Key, u64> = BTreeMap::new();
    for r in runs {
        *per.entry(r.key).or_default() += 1;
    }
    let topped = per.values().filter(|n| **n > st.plan.realisations).count();
    let capsized = runs.iter().filter(|r| r.capsized).count();
    let centres: Vec<String> = case
        .headings
        .iter()
        .zip(&st.plan.simulated_heading)
        .map(|(h, c)| format!("{}° at {}°", h.value, c))
        .collect();
    notes.log.push(format!(
        "samples_source = simulate: {} conditions simulated with {} realisations each, {topped} of them topped up to {} (P(C_D | c) > {TOP_UP_ABOVE:e}), {} simulations of {} s after a ramp, {capsized} capsized; each column of the scatter goes down in Hs while P(C_D | c) ≥ {:e} (docs/models/capsize.md §7)",
        per.len(),
        st.plan.realisations,
        st.plan.realisations_high,
        runs.len(),
        st.sim.duration_s(),
        st.plan.risk_floor
    ));
    notes.log.push(format!(
        "heading bins simulated at their centres: {}",
        centres.join(", ")
    ));
    notes.log.push(format!(
        "roll model: T_N {:.4} s, ζ_r {:.4}, time step {} s; realisation r of the condition (speed i, heading j, Hs k, Tp l) is seeded by (random_seed, ((i·n_heading + j)·n_hs + k)·n_tp + l, r), so the samples do not depend on the threads",
        st.sim.roll_period(),
        st.sim.zeta(),
        st.sim.dt()
    ));
}

/// The `simulated_samples` table: every simulation of the study with its condition.
fn simulated_table(case: &RiskCase, sim: &[Simulated]) -> Table {
    let rows = sim.iter().map(|x| SimRow {
        speed_kn: case.speeds[x.key.0].value,
        heading_deg: x.heading_deg,
        hs_m: case.hs[x.key.2],
        tp_s: case.tp[x.key.3],
        run: *x,
    });
    table("simulated_samples", SIMULATED_COLUMNS, rows)
}

/// The `exceedance` table: for every whole degree to 90° the probability that the largest
/// roll of the exposure exceeds it, and the annual probability.
fn exceedance_table(case: &RiskCase, o: &Output) -> Table {
    let rows = (0..=90).map(|d| {
        let q = case.exceedance(&o.risk, d as f64);
        let annual =
            crate::models::capsize::annual(q.min(1.0), case.fraction_at_sea, case.exposure_h);
        (d as f64, q, annual)
    });
    table("exceedance", EXCEEDANCE_COLUMNS, rows)
}

impl Kind for CapsizeRisk {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn template() -> Vec<SheetOut> {
        let mut out = super::driver::default_template(SHEETS);
        if let Some(sheet) = out.iter_mut().find(|s| s.name == "Samples") {
            fill_samples(sheet, &synthetic_samples(5, 2026));
        }
        out
    }

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let fit = fit_settings(ctx)?;
        let capsize_angle = ctx.num(&key::CAPSIZE_ANGLE_DEG)?;
        let stop_angle = ctx
            .params
            .num(&key::STOP_ANGLE_DEG)
            .unwrap_or(capsize_angle.max(90.0));
        if stop_angle < capsize_angle {
            return Err(vec![ctx.at(
                &key::STOP_ANGLE_DEG,
                format!("the stop angle {stop_angle}° is below capsize_angle_deg {capsize_angle}°"),
            )]);
        }
        let (scatter, w) = normalise_matrix(ctx.matrix("Scatter diag.")?, "Scatter diag.")?;
        ctx.notes.warnings.extend(w);
        let (mut sp, w) = normalise_list(
            ctx.list("Speeds"),
            "Speeds",
            (&speeds::SPEED_KN, &speeds::PROBABILITY),
            false,
        )?;
        ctx.notes.warnings.extend(w);
        let (mut hd, w) = normalise_list(
            ctx.list("Headings"),
            "Headings",
            (&headings::HEADING_DEG, &headings::PROBABILITY),
            true,
        )?;
        ctx.notes.warnings.extend(w);
        sp.sort_by(|a, b| a.value.total_cmp(&b.value));
        hd.sort_by(|a, b| a.value.total_cmp(&b.value));
        let assign = Assign {
            speeds: &sp,
            headings: &hd,
            widths: bin_widths(&hd),
            hs: &scatter.hs,
            tp: &scatter.tz,
        };
        let simulation_h = ctx.num(&key::SIMULATION_DURATION_H)?;
        let source = ctx.word::<SamplesSource>(&key::SAMPLES_SOURCE)?;
        let (samples, study) = match source {
            SamplesSource::Sheet => {
                if ctx.side_file("samples").is_none() && ctx.book.sheet("Samples").is_none() {
                    return Err(vec![ctx.at(&key::SAMPLES_SOURCE, "samples_source = sheet needs the Samples sheet (or --samples FILE.csv); the sheet is missing")]);
                }
                if ctx.book.sheet("Roll model").is_some() {
                    ctx.notes.log.push(
                        "samples_source = sheet: the Roll model and GZ curve sheets are not used"
                            .into(),
                    );
                }
                (samples(ctx, &assign)?, None)
            }
            SamplesSource::Simulate => {
                let study = read_study(ctx, &hd, capsize_angle, stop_angle, simulation_h)?;
                // the adaptive study's upper bound, before any simulation: every (speed, heading
                // bin, Hs, Tp) cell with probability at realisations_high
                let cells = sp.iter().filter(|s| s.probability > 0.0).count()
                    * hd.iter().filter(|h| h.probability > 0.0).count()
                    * scatter.p.iter().flatten().filter(|p| **p > 0.0).count();
                let work = study.sim.work(
                    cells as f64 * study.plan.realisations_high as f64,
                    study.sim.components() as f64,
                );
                study
                    .sim
                    .check_work(ctx, work, "the simulated study (its upper bound)")?;
                (BTreeMap::new(), Some(study))
            }
        };
        Ok(Input {
            study,
            case: RiskCase {
                speeds: sp,
                headings: hd,
                hs: scatter.hs,
                tp: scatter.tz,
                p: scatter.p,
                samples,
                fit,
                capsize_angle,
                stop_angle,
                simulation_h,
                exposure_h: ctx.num(&key::EXPOSURE_DURATION_H)?,
                fraction_at_sea: ctx.num(&key::FRACTION_AT_SEA)?,
            },
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let mut owned = None;
        let mut hull = None;
        let simulated = match &input.study {
            Some(st) => {
                let fail = |e: crate::models::ModelError| vec![Problem::general(e.to_string())];
                let (own, table) = st
                    .sim
                    .with_hull_table(study_zeta_ref(&input.case, st).map_err(fail)?)
                    .map_err(fail)?
                    .unzip();
                let sim = own.as_ref().unwrap_or(&st.sim);
                let clipped = std::sync::atomic::AtomicU64::new(0);
                let runs = simulate_study(&input.case, st, sim, &clipped, &notes.progress)?;
                if let (Some(t), Some(h)) = (&table, st.sim.hull()) {
                    let (log, warnings) = hull_kind::table_notes(t, &h.spec, clipped.into_inner());
                    notes.log.extend(log);
                    notes.warnings.extend(warnings);
                }
                hull = table;
                let mut case = input.case.clone();
                for r in &runs {
                    case.samples.entry(r.key).or_default().push(r.max_roll_deg);
                }
                study_notes(&case, st, &runs, notes);
                owned = Some(case);
                Some(runs)
            }
            None => None,
        };
        let case = owned.as_ref().unwrap_or(&input.case);
        let risk = case.evaluate().map_err(|e| risk_problems(case, e))?;
        let n_fitted = risk
            .conditions
            .iter()
            .filter(|c| c.scaled_from.is_none())
            .count();
        if risk.exposure <= 0.0 {
            notes.warnings.push("the capsize probability is 0 to double precision: the conditional probabilities given capsize are not available".into());
        } else if risk.exposure_sd > risk.exposure {
            notes.warnings.push(format!(
                "the capsize probability per exposure {:.3e} has a sample-size standard deviation {:.3e}, larger than itself: the estimate is not resolved (an order of magnitude at best); more samples, or more realisations (realisations_high), resolve it",
                risk.exposure, risk.exposure_sd
            ));
        }
        let mut ranked: Vec<&ConditionRisk> =
            risk.conditions.iter().filter(|c| c.weight > 0.0).collect();
        ranked.sort_by(|a, b| (b.weight * b.p_capsize).total_cmp(&(a.weight * a.p_capsize)));
        let top = ranked.into_iter().take(10).cloned().collect();
        risk_notes(case, &risk, n_fitted, notes);
        Ok(Output {
            risk,
            n_fitted,
            top,
            simulated,
            hull,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let case = &input.case;
        let chart = exceedance_chart(case.capsize_angle);
        let cond = |c| Cond { case, c };
        let most_likely = o
            .top
            .iter()
            .map(|c| (cond(c), o.given(c.weight * c.p_capsize)));
        let marginals = marginals(case, o);
        let mut parts = vec![
            Part::Table(
                table(
                    "conditions",
                    &condition_columns(),
                    o.risk.conditions.iter().map(cond),
                ),
                Vec::new(),
            ),
            Part::Table(exceedance_table(case, o), vec![chart]),
            Part::Table(
                table("most_likely", &most_likely_columns(), most_likely),
                Vec::new(),
            ),
        ];
        if let Some(sim) = &o.simulated {
            parts.push(Part::Table(simulated_table(case, sim), Vec::new()));
        }
        if let (Some(t), Some(h)) = (&o.hull, input.study.as_ref().and_then(|st| st.sim.hull())) {
            parts.extend(hull_kind::sim_parts(&h.condition, &h.level, t));
        }
        let guidance = guidance_sheet(
            &case.speeds,
            &case.headings,
            &marginals[2],
            o.simulated.is_some(),
        );
        parts.extend(marginals.into_iter().map(|t| Part::Table(t, Vec::new())));
        parts.push(Part::Sheet(guidance));
        Report {
            leading: Vec::new(),
            parts,
            chart_note: format!(
                "capsize at {}°, {} speeds × {} headings × {} Hs × {} Tp",
                crate::kinds::common::scatter::trimmed(case.capsize_angle, 1),
                case.speeds.len(),
                case.headings.len(),
                case.hs.len(),
                case.tp.len()
            ),
            condition_keys: &[
                key::CAPSIZE_ANGLE_DEG,
                key::SIMULATION_DURATION_H,
                key::EXPOSURE_DURATION_H,
                key::FRACTION_AT_SEA,
                key::GUMBEL_FIT,
                key::SAMPLES_SOURCE,
            ],
            condition_tables: &["Speeds", "Headings", "Scatter diag."],
            // a simulated study also says how many simulations it ran and how many capsized
            headline: if input.study.is_some() {
                &[
                    "capsize_probability_exposure",
                    "capsize_probability_exposure_sd",
                    "capsize_probability_annual",
                    "n_simulations",
                    "n_simulated_capsizes",
                ]
            } else {
                &[
                    "capsize_probability_exposure",
                    "capsize_probability_exposure_sd",
                    "capsize_probability_annual",
                ]
            },
            ..Report::default()
        }
    }
}

/// A condition of the risk table with the case that names it.
struct Cond<'a> {
    case: &'a RiskCase,
    c: &'a ConditionRisk,
}

impl Cond<'_> {
    fn speed(&self) -> f64 {
        self.case.speeds[self.c.key.0].value
    }
    fn heading(&self) -> f64 {
        self.case.headings[self.c.key.1].value
    }
    fn hs(&self) -> f64 {
        self.case.hs[self.c.key.2]
    }
    fn tp(&self) -> f64 {
        self.case.tp[self.c.key.3]
    }
    /// `lsq-study`, `mle`, `empirical` or `none` (docs/models/capsize.md §2a).
    fn fit_word(&self) -> &'static str {
        match (&self.c.fitted, self.case.fit.method) {
            (Fitted::Gumbel(_), FitMethod::LsqStudy { .. }) => "lsq-study",
            (Fitted::Gumbel(_), FitMethod::Mle) => "mle",
            (Fitted::Empirical(_), _) => "empirical",
            (Fitted::Zero, _) => "none",
        }
    }
}

fn condition_columns<'a>() -> [Col<Cond<'a>>; 13] {
    [
        Col::new("speed_kn", |r| num(r.speed())),
        Col::new("heading_deg", |r| num(r.heading())),
        Col::new("hs_m", |r| num(r.hs())),
        Col::new("tp_s", |r| num(r.tp())),
        Col::new("n", |r| num(r.c.n as f64)),
        Col::new("fit", |r| text(r.fit_word())),
        Col::new("a_deg", |r| num(r.c.fitted.gumbel().map(|g| g.a))),
        Col::new("b_deg", |r| num(r.c.fitted.gumbel().map(|g| g.b))),
        Col::new("mean_deg", |r| num(r.c.fitted.gumbel().map(Gumbel::mean))),
        Col::new("sd_deg", |r| num(r.c.fitted.gumbel().map(Gumbel::sd))),
        Col::new("p_capsize", |r| num(r.c.p_capsize)),
        Col::new("p_capsize_sd", |r| num(r.c.p_capsize_sd)),
        Col::new("scaled", |r| TCell::Bool(r.c.scaled_from.is_some())),
    ]
}

/// A row of `simulated_samples`: the `--samples` columns, the realisation and whether it
/// capsized.
struct SimRow {
    speed_kn: f64,
    heading_deg: f64,
    hs_m: f64,
    tp_s: f64,
    run: Simulated,
}

const SIMULATED_COLUMNS: &[Col<SimRow>] = &[
    Col::new("speed_kn", |r| num(r.speed_kn)),
    Col::new("heading_deg", |r| num(r.heading_deg)),
    Col::new("hs_m", |r| num(r.hs_m)),
    Col::new("tp_s", |r| num(r.tp_s)),
    Col::new("max_roll_deg", |r| num(r.run.max_roll_deg)),
    Col::new("realisation", |r| num((r.run.realisation + 1) as f64)),
    Col::new("capsized", |r| TCell::Bool(r.run.capsized)),
];

const EXCEEDANCE_COLUMNS: &[Col<(f64, f64, f64)>] = &[
    Col::new("roll_deg", |r| num(r.0)),
    Col::new("q_exposure", |r| num(r.1)),
    Col::new("q_annual", |r| num(r.2)),
];

fn most_likely_columns<'a>() -> [Col<(Cond<'a>, Option<f64>)>; 5] {
    [
        Col::new("speed_kn", |r| num(r.0.speed())),
        Col::new("heading_deg", |r| num(r.0.heading())),
        Col::new("hs_m", |r| num(r.0.hs())),
        Col::new("tp_s", |r| num(r.0.tp())),
        Col::new("p_given_capsize", |r| num(r.1)),
    ]
}

/// The marginal tables: P(C | group) = Σ w P / Σ w and P(group | C) = Σ w P / P(C) by speed,
/// heading, speed and heading, sea state and steepness.
fn marginals(case: &RiskCase, o: &Output) -> Vec<Table> {
    let steep = |k: usize, l: usize| {
        ((2.0 * std::f64::consts::PI * case.hs[k] / (G * case.tp[l].powi(2))) * 1e6).round() / 1e6
    };
    let (sp, hd) = (&case.speeds, &case.headings);
    vec![
        marginal(o, "by_speed", &["speed_kn"], &|k| vec![sp[k.0].value]),
        marginal(o, "by_heading", &["heading_deg"], &|k| vec![hd[k.1].value]),
        marginal(o, "by_speed_heading", &["speed_kn", "heading_deg"], &|k| {
            vec![sp[k.0].value, hd[k.1].value]
        }),
        marginal(o, "by_sea_state", &["hs_m", "tp_s"], &|k| {
            vec![case.hs[k.2], case.tp[k.3]]
        }),
        marginal(o, "by_steepness", &["steepness"], &|k| {
            vec![steep(k.2, k.3)]
        }),
    ]
}

/// One marginal table, grouped by `group` and sorted by it.
fn marginal(o: &Output, name: &str, cols: &[&str], group: &dyn Fn(&Key) -> Vec<f64>) -> Table {
    let mut acc: Vec<(Vec<f64>, f64, f64)> = Vec::new();
    for c in &o.risk.conditions {
        let g = group(&c.key);
        match acc.iter_mut().find(|x| x.0 == g) {
            Some(x) => {
                x.1 += c.weight * c.p_capsize;
                x.2 += c.weight;
            }
            None => acc.push((g, c.weight * c.p_capsize, c.weight)),
        }
    }
    acc.sort_by(|a, b| {
        a.0.iter()
            .zip(&b.0)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut columns: Vec<String> = cols.iter().map(|c| c.to_string()).collect();
    columns.push("p_capsize".into());
    columns.push("p_given_capsize".into());
    Table {
        name: name.into(),
        columns,
        rows: acc
            .into_iter()
            .map(|(g, wp, w)| {
                let mut r: Vec<TCell> = g.into_iter().map(TCell::from).collect();
                r.push(if w > 0.0 {
                    TCell::from(wp / w)
                } else {
                    TCell::Blank
                });
                r.push(TCell::from(o.given(wp)));
                r
            })
            .collect(),
    }
}

/// The Log lines of the fit and the aggregation.
fn risk_notes(case: &RiskCase, risk: &Risk, n_fitted: usize, notes: &mut Notes) {
    let n_scaled = risk.conditions.len() - n_fitted;
    let zero_p = risk.conditions.iter().filter(|c| c.weight == 0.0).count();
    notes.log.push(format!("{n_fitted} conditions fitted ({zero_p} of them, or of the scaled ones, with zero probability: fitted, contributing nothing), {n_scaled} scaled from a higher simulated Hs by Hs/Hs_sim"));
    notes.log.push(match case.fit.method {
        FitMethod::LsqStudy { bias_correction } => format!(
            "Gumbel fit lsq-study: least squares of −ln(−ln(i/(N+1))) on the sorted maxima within {} deg of the largest (at least {} points){}; with its correction the scale is unbiased when every sample is fitted, but a window of the largest samples still biases it high (+3 % to +38 % with 30°, docs/models/capsize.md §2), so extrapolated capsize probabilities are conservative",
            case.fit.upper_range_deg,
            case.fit.min_points,
            if bias_correction { ", a = â (1 − 0.64/√N)" } else { ", no bias correction" }
        ),
        FitMethod::Mle => "Gumbel fit mle: maximum likelihood on all samples of each condition".into(),
    });
    let count = |f: fn(&Fitted) -> bool| {
        risk.conditions
            .iter()
            .filter(|c| c.scaled_from.is_none() && f(&c.fitted))
            .count()
    };
    let (empirical, zero) = (
        count(|f| matches!(f, Fitted::Empirical(_))),
        count(|f| matches!(f, Fitted::Zero)),
    );
    let capsized = case
        .samples
        .values()
        .flatten()
        .filter(|x| **x >= case.stop_angle)
        .count();
    notes.log.push(format!("samples at or above the stop angle {}° count as runs that capsized: {capsized}; they count in N and in the plotting positions but are not fitted. {empirical} conditions empirical (fewer than 3 distinct maxima below the stop angle in the fit range: P from the share of maxima ≥ φ_c), {zero} with every maximum below 0.01° (P = 0, fit none)", case.stop_angle));
    notes.log.push("sample-size error: var(b) ≈ 1.16 a²/N, var(a) ≈ 1.45 a²/N (the seed's Monte-Carlo estimates; its garbled text leaves the pairing of the two constants uncertain), propagated linearly".into());
}

/// Writes sample rows below the header of a `Samples` sheet.
pub fn fill_samples(sheet: &mut SheetOut, samples: &[[f64; 5]]) {
    let header = sheet
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("speed_kn".into()))
        .map_or(2, |(r, _, _)| *r);
    for (i, s) in samples.iter().enumerate() {
        for (c, v) in s.iter().enumerate() {
            sheet.put(
                header + 1 + i as u32,
                c as u16,
                CellOut::new(*v, Fill::Input),
            );
        }
    }
}

/// The operator-guidance picture: P(C | speed, heading) with headings down and speeds across,
/// coloured by decade: light blue below 1e-8, yellow below 1e-6, red above.
fn guidance_sheet(sp: &[Share], hd: &[Share], by_sh: &Table, simulated: bool) -> SheetOut {
    let mut s = SheetOut::new("capsize_guidance");
    s.put(0, 0, CellOut::new("Capsize probability per exposure given speed and heading: light blue < 1e-8, yellow 1e-8 – 1e-6, red ≥ 1e-6. Heading 0° following, 90° beam from starboard, 180° head seas.", Fill::Guidance));
    if simulated {
        s.put(1, 0, CellOut::new("Simulated here: seakeep's 1-DOF roll (roll resonance, parametric roll, loss of stability on a crest; no surf-riding or broaching) of the ship on the Roll model sheet (on its hull when Hull offsets has rows) — not a 6-DOF study's result; docs/VALIDATION.md compares the frigate example with the seed study.", Fill::Guidance));
    }
    s.put(
        2,
        0,
        CellOut::new("heading \\ speed (kn)", Fill::Guidance).bold(),
    );
    for (j, Share { value: v, .. }) in sp.iter().enumerate() {
        s.put(2, 1 + j as u16, CellOut::new(*v, Fill::Guidance).bold());
    }
    for (i, Share { value: h, .. }) in hd.iter().enumerate() {
        s.put(3 + i as u32, 0, CellOut::new(*h, Fill::Guidance).bold());
        for (j, Share { value: v, .. }) in sp.iter().enumerate() {
            let p = by_sh
                .rows
                .iter()
                .find(|r| r[0] == TCell::Number(*v) && r[1] == TCell::Number(*h))
                .and_then(|r| match r[2] {
                    TCell::Number(x) => Some(x),
                    _ => None,
                });
            let (val, fill) = match p {
                Some(x) if x >= 1e-6 => (Out::Number(x), Fill::Fail),
                Some(x) if x >= 1e-8 => (Out::Number(x), Fill::Result),
                Some(x) => (Out::Number(x), Fill::Pass),
                None => (Out::Blank, Fill::Plain),
            };
            s.put(
                3 + i as u32,
                1 + j as u16,
                CellOut::new(val, fill).format("0.0E+00"),
            );
        }
    }
    s.widths = vec![(0, 22.0), (1, 12.0), (2, 12.0), (3, 12.0), (4, 12.0)];
    s
}

/// The exceedance chart: the roll exceeded per exposure and a year, with the capsize angle
/// and, for orientation, the FSA levels of annual risk.
fn exceedance_chart(capsize_angle: f64) -> Chart {
    Chart {
        kind: ChartKind::Lines,
        title: "Probability that the roll angle is exceeded".into(),
        x_title: "roll angle (deg)".into(),
        y_title: "probability of exceedance".into(),
        x: "roll_deg",
        series: vec![
            ("per exposure".into(), "q_exposure"),
            ("annual".into(), "q_annual"),
        ],
        log_y: true,
        anchor: (1, 5),
        // the capsize angle, and the individual-risk bounds of IMO's FSA guidelines for
        // orientation (docs/models/capsize.md §5)
        lines: vec![
            Line::at_x(
                format!(
                    "capsize angle {}°",
                    crate::kinds::common::scatter::trimmed(capsize_angle, 1)
                ),
                capsize_angle,
            ),
            Line::at_y("10⁻³ a year (FSA: intolerable)", RISK_INTOLERABLE_PER_YEAR),
            Line::at_y("10⁻⁶ a year (FSA: negligible)", RISK_NEGLIGIBLE_PER_YEAR),
        ],
        ..Chart::default()
    }
}

#[cfg(test)]
#[path = "tests/capsize_risk.rs"]
mod tests;
