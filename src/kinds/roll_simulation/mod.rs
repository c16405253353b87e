//! Kind `roll-simulation`: the non-linear roll equation in random and regular seaways with the
//! righting arm in waves (docs/WORKBOOKS.md §6, docs/models/roll_sim.md).

mod parts;
mod types;
use parts::*;
use types::SeriesPick;
pub use types::{Comparison, Input, Output};

use super::common::hull::{self, HullTable, HULL_SIDE_INPUT};
use super::common::simulator::{
    integer, interpolate, read_simulator, Cond, Deterministic, Place, SeawayKind, Simulator,
    EQUATION_ROWS, FRIGATE, GZ, HULL_OFFSETS_SHEET, HULL_ROWS, SEAWAY_ROWS, STEP_ROWS,
};
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, Record, Row, SheetSpec, Ty,
    ANY, NONNEG, POS,
};
use super::driver::types::{KindInfo, SideInput, SideMode, SideOutput};
use super::driver::words::Word;
use super::driver::{Fmt, Kind, Notes, ReadCtx, Report, Reported, ResultRow};
use crate::models::cfe::Condition;
use crate::models::roll_sim::{linear_rms, Sample, Seaway};
use crate::models::stability::{design_criteria, DesignCriteria};
use crate::models::wave_train::WaveTrain;
use crate::models::waves::SeaState;
use crate::models::G;
use crate::workbook::problem::ok_unless;
use crate::workbook::write::SheetOut;
use crate::workbook::Problem;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The models the kind calls.
#[rustfmt::skip]
const MODELS: &[&str] = &["wave-spectrum", "encounter-frequency", "cfe-roll", "roll-simulation", "wave-train"];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "roll-simulation",
    "Roll simulation",
    "time-domain roll in random and regular seaways with the righting arm in waves (capsize study frigate)",
    SHEETS,
    MODELS,
)
.with_side_inputs(
    &[
        SideInput {
            name: "waves",
            help: "A registered wave train as CSV (time_s,eta_m at a uniform step), replacing the Waves sheet: a deterministic run",
            mode: SideMode::ReplacesList("Waves"),
        },
        SideInput {
            name: "measured",
            help: "A measured roll series as CSV (time_s,roll_deg on the wave train's time base), replacing the Measured roll sheet",
            mode: SideMode::ReplacesList("Measured roll"),
        },
        HULL_SIDE_INPUT,
    ],
    &[],
)
.with_side_outputs(&[SideOutput {
    name: "waves-out",
    table: "wave_maker_train",
    help: "roll-simulation with a design crest on the series condition: also write the wave train at the probe that makes it (time_s,eta_m), for a wave maker or --waves (one run, not a batch)",
    needs: "made no tailored sequence (roll-simulation with design_crest_m on the series_condition row does)",
}]);

/// The kind.
pub struct RollSimulation;

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note), beside the simulator set-up's; the kind
/// reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    pub use crate::kinds::common::simulator::key::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const REALISATIONS: Param = Param::new("realisations", "realisations per condition (when the Conditions row leaves it blank)", "—", Ty::Number(Bound::Incl(1.0), Bound::Incl(10000.0)), D::Num(10.0)).example(X::Num(10.0), "an integer ≥ 1");
    pub const DURATION_S: Param = Param::new("duration_s", "simulated duration after the ramp D_s", "s", Ty::Number(Bound::Incl(60.0), Bound::Incl(36000.0)), D::Num(1800.0)).example(X::Num(1800.0), "30 minutes as in the study");
    pub const CAPSIZE_ANGLE_DEG: Param = Param::new("capsize_angle_deg", "risk threshold φ_c", "deg", Ty::Number(Bound::Excl(0.0), Bound::Excl(180.0)), D::Num(70.0)).example(X::Num(70.0), "the study assumed capsize at 70°");
    pub const STOP_ANGLE_DEG: Param = Param::new("stop_angle_deg", "stop angle (a run stops there and counts as capsized)", "deg", Ty::Number(Bound::Excl(0.0), Bound::Incl(180.0)), D::Computed("max(90, capsize_angle_deg)")).example(X::Empty, "at least capsize_angle_deg");
    pub const PROBE_X_M: Param = Param::new("probe_x_m", "position of the wave probe, earth-fixed, along the direction the waves travel", "m", ANY, D::Num(0.0)).example(X::Num(0.0), "with a wave train or a design crest");
    pub const SHIP_START_X_M: Param = Param::new("ship_start_x_m", "position of midship at t = 0 on the same axis", "m", ANY, D::Num(0.0)).example(X::Num(0.0), "with a wave train or a design crest");
    pub const BASIN_LENGTH_M: Param = Param::new("basin_length_m", "length of the basin, from x = 0 along the same axis", "m", POS, D::Computed("none (no basin)")).example(X::Empty, "the probe must lie in [0, basin_length_m]");
    pub const WATER_DEPTH_M: Param = Param::new("water_depth_m", "water depth", "m", POS, D::Computed("deep water")).example(X::Empty, "blank: deep water; with a wave train or a design crest");
    pub const OMEGA_MAX_RAD_S: Param = Param::new("omega_max_rad_s", "highest wave frequency kept from the train", "rad/s", POS, D::Computed("the smallest holding 99.9 % of the variance")).example(X::Empty, "the Log gives the components kept and the energy dropped");
    pub const VERTICAL_PRISMATIC_COEFFICIENT: Param = Param::new("vertical_prismatic_coefficient", "vertical prismatic coefficient C_VP", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)), D::Computed("C_B / C_WP")).example(X::Empty, "sets the required GZ area");
    pub const SERIES_CONDITION: Param = Param::new("series_condition", "condition of the time series shown (1-based)", "—", Ty::Number(Bound::Incl(1.0), Bound::Open), D::Num(1.0)).example(X::Num(1.0), "an integer");
    pub const SERIES_REALISATION: Param = Param::new("series_realisation", "realisation of the time series shown (1-based)", "—", Ty::Number(Bound::Incl(1.0), Bound::Open), D::Num(1.0)).example(X::Num(1.0), "an integer");
    pub const SERIES_EVERY: Param = Param::new("series_every", "every how many steps the time series is written", "—", Ty::Number(Bound::Incl(1.0), Bound::Open), D::Computed("max(1, round(0.5 s / dt))")).example(X::Empty, "an integer");
}

/// The realisations per condition.
#[rustfmt::skip]
const REALISATION_ROWS: &[Row] = &[
    key::REALISATIONS.row(),
];

/// The duration, risk threshold and stop angle (the capsize-risk kind has its own).
#[rustfmt::skip]
const RUN_ROWS: &[Row] = &[
    key::DURATION_S.row(),
    key::CAPSIZE_ANGLE_DEG.row(),
    key::STOP_ANGLE_DEG.row(),
];

/// The keys of a deterministic run (a `Waves` sheet or `--waves`).
#[rustfmt::skip]
const DETERMINISTIC_ROWS: &[Row] = &[
    Row::Section("Deterministic and tailored wave sequences (a Waves sheet or --waves, or design_crest_m in Conditions; docs/models/wave_train.md)"),
    key::PROBE_X_M.row(),
    key::SHIP_START_X_M.row(),
    key::BASIN_LENGTH_M.row(),
    key::WATER_DEPTH_M.row(),
    key::OMEGA_MAX_RAD_S.row(),
];

/// The stability-criteria and time-series keys.
#[rustfmt::skip]
const CRITERIA_ROWS: &[Row] = &[
    Row::Section("Stability criteria and the time series shown"),
    key::VERTICAL_PRISMATIC_COEFFICIENT.row(),
    key::SERIES_CONDITION.row(),
    key::SERIES_REALISATION.row(),
    key::SERIES_EVERY.row(),
];

const SIM_A: [Row; SEAWAY_ROWS.len() + REALISATION_ROWS.len()] =
    sheet_spec::concat_rows(SEAWAY_ROWS, REALISATION_ROWS);
const SIM_B: [Row; SIM_A.len() + EQUATION_ROWS.len()] =
    sheet_spec::concat_rows(&SIM_A, EQUATION_ROWS);
const SIM_BH: [Row; SIM_B.len() + HULL_ROWS.len()] = sheet_spec::concat_rows(&SIM_B, HULL_ROWS);
const SIM_C: [Row; SIM_BH.len() + STEP_ROWS.len()] = sheet_spec::concat_rows(&SIM_BH, STEP_ROWS);
const SIM_D: [Row; SIM_C.len() + RUN_ROWS.len()] = sheet_spec::concat_rows(&SIM_C, RUN_ROWS);
const SIM_E: [Row; SIM_D.len() + DETERMINISTIC_ROWS.len()] =
    sheet_spec::concat_rows(&SIM_D, DETERMINISTIC_ROWS);
const SIM_ROWS: [Row; SIM_E.len() + CRITERIA_ROWS.len()] =
    sheet_spec::concat_rows(&SIM_E, CRITERIA_ROWS);

/// Rows of the signature sheet: ship, then the simulation.
pub const ROWS: &[Row] =
    &sheet_spec::concat_rows::<{ FRIGATE.len() + SIM_ROWS.len() }>(&FRIGATE, &SIM_ROWS);

/// The columns of the list `CONDITIONS`, each declared once.
#[rustfmt::skip]
pub(crate) mod conditions {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const SPEED_KN: Column = col("speed_kn", NONNEG, true, "kn").plausible(0.0, 80.0);
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg: 0 following, 90 beam from starboard, 180 head");
    pub const HS_M: Column = col("hs_m", POS, false, "m: Hs (irregular) or the wave height H (regular); blank in a deterministic run (the train is the sea)").plausible(0.0, 30.0);
    pub const TP_S: Column = col("tp_s", POS, false, "s: Tp (irregular) or the wave period T (regular); blank in a deterministic run");
    pub const REALISATIONS: Column = col("realisations", Ty::Number(Bound::Incl(1.0), Bound::Incl(10000.0)), false, "blank: the key realisations");
    pub const SEAWAY: Column = col("seaway", Ty::Word(SeawayKind::WORDS), false, "irregular (default) or regular");
    pub const DESIGN_CREST_M: Column = col("design_crest_m", POS, false, "m: a crest of this height at midship at design_time_s in every realisation (a tailored sequence, irregular only); blank: none");
    pub const DESIGN_TIME_S: Column = col("design_time_s", NONNEG, false, "s: when the design crest stands at midship, in [t_r, t_r + duration_s]; blank: t_r + duration_s/2");
}

#[rustfmt::skip]
const CONDITIONS: List = List {
    columns: &[conditions::SPEED_KN, conditions::HEADING_DEG, conditions::HS_M, conditions::TP_S, conditions::REALISATIONS, conditions::SEAWAY, conditions::DESIGN_CREST_M, conditions::DESIGN_TIME_S],
    unique: &[],
    examples: &[
        &[X::Num(10.0), X::Num(90.0), X::Num(5.5), X::Num(11.7), X::Num(5.0), X::Text("irregular")],
        &[X::Num(17.0), X::Num(45.0), X::Num(6.5), X::Num(12.4), X::Num(5.0), X::Text("irregular")],
        &[X::Num(17.0), X::Num(15.0), X::Num(6.5), X::Num(12.4), X::Num(5.0), X::Text("irregular")],
        &[X::Num(14.3), X::Num(180.0), X::Num(4.0), X::Num(8.93), X::Num(1.0), X::Text("regular")],
    ],
};

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Roll simulation",
        required: true,
        guidance: &[
            "seakeep time-domain roll simulation: non-linear roll with the righting arm in waves (Grim's effective wave), RK4, capsize detection",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Roll positive port up; the wave, moment and effective wave are referred to midship.",
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(ROWS, None),
    },
    SheetSpec {
        name: "GZ curve",
        required: false,
        guidance: &["Righting arm GZ (m) against heel (deg), from 0 to at least the stop angle; not read with a hull (Hull offsets). The template's curve is ILLUSTRATIVE (made from GM, see docs/WORKBOOKS.md §6): replace it with the ship's hydrostatics, or give the hull."],
        content: Content::List(GZ),
    },
    HULL_OFFSETS_SHEET,
    SheetSpec {
        name: "Conditions",
        required: true,
        guidance: &["One row per condition: speed, heading, sea state (Hs and Tp, or H and T of a regular wave), realisations, seaway; optionally a design crest (height at midship and its time) that every realisation of the row then meets (docs/models/wave_train.md §7)."],
        content: Content::List(CONDITIONS),
    },
    SheetSpec {
        name: "Waves",
        required: false,
        guidance: &["Optional: a registered wave train at the probe (time_s ascending at a uniform step, eta_m). With it the run is deterministic: the first Conditions row gives the speed and heading, the train the sea (docs/models/wave_train.md). --waves FILE.csv replaces this sheet."],
        content: Content::List(WAVES),
    },
    SheetSpec {
        name: "Measured roll",
        required: false,
        guidance: &["Optional, with a wave train: the roll measured in it (time_s ascending on the train's time base, roll_deg). The run starts from its first roll and rate without a ramp and is compared with it (correlation, RMS difference, lag). --measured FILE.csv replaces this sheet."],
        content: Content::List(MEASURED),
    },
    sheet_spec::FORMULAS_SHEET,
];

/// The columns of the list `WAVES`, each declared once.
#[rustfmt::skip]
pub(crate) mod waves {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const TIME_S: Column = col("time_s", ANY, true, "s, uniform step");
    pub const ETA_M: Column = col("eta_m", ANY, true, "m, elevation at the probe");
}

const WAVES: List = List {
    columns: &[waves::TIME_S, waves::ETA_M],
    unique: &[],
    examples: &[],
};

/// The columns of the list `MEASURED`, each declared once.
#[rustfmt::skip]
pub(crate) mod measured {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const TIME_S: Column = col("time_s", ANY, true, "s, ascending");
    pub const ROLL_DEG: Column = col("roll_deg", ANY, true, "deg, measured roll");
}

const MEASURED: List = List {
    columns: &[measured::TIME_S, measured::ROLL_DEG],
    unique: &[],
    examples: &[],
};

type R = ResultRow<Output>;
#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("roll_damping_ratio", "linear roll damping ratio ζ_r = μ_r + ζ_hyd(ω_N)", "—", Fmt::Real, |o| Some(o.zeta)),
    R::new("roll_period_s", "natural roll period T_N", "s", Fmt::Real, |o| Some(o.roll_period)),
    R::new("n_realisations", "realisations simulated", "—", Fmt::Count, |o| Some(o.runs.len() as f64)),
    R::new("n_capsizes", "realisations that capsized", "—", Fmt::Count, |o| Some(o.runs.iter().filter(|r| r.2.capsized).count() as f64)),
    R::new("roll_max_largest_deg", "largest roll of all realisations (the stop angle for a capsized run)", "deg", Fmt::Real, |o| Some(o.runs.iter().map(|r| r.2.max_rad.to_degrees()).fold(0.0, f64::max))),
    R::new("roll_correlation", "correlation of the simulated with the measured roll (Pearson, validity window)", "—", Fmt::Real, |o| o.comparison.map(|c| c.correlation)).if_missing("no measured roll series"),
    R::new("roll_rms_difference_deg", "RMS of simulated minus measured roll (validity window)", "deg", Fmt::Real, |o| o.comparison.map(|c| c.rms_difference_deg)).if_missing("no measured roll series"),
    R::new("roll_lag_s", "shift of the simulated roll that best matches the measured (positive = later)", "s", Fmt::Real, |o| o.comparison.map(|c| c.lag_s)).if_missing("no measured roll series"),
    R::new("roll_compared_s", "length of the window the simulated and measured roll are compared over (where both exist, after t_r, inside the validity window)", "s", Fmt::Real, |o| o.comparison.map(|c| c.window_s)).if_missing("no measured roll series"),
    R::new("gz_max_m", "largest righting arm GZ_max", "m", Fmt::Real, |o| Some(o.gz.max)),
    R::new("gz_max_angle_deg", "heel of GZ_max", "deg", Fmt::Real, |o| Some(o.gz.max_angle)),
    R::new("vanishing_angle_deg", "angle of vanishing stability", "deg", Fmt::Real, |o| o.gz.vanishing).if_missing("the GZ curve ends before GZ vanishes"),
    R::new("gz_area_30_m_rad", "area under GZ to 30°", "m·rad", Fmt::Real, |o| o.gz.area_30),
    R::new("gz_area_40_m_rad", "area under GZ to 40°", "m·rad", Fmt::Real, |o| o.gz.area_40),
    R::new("gz_area_positive_m_rad", "area under the positive GZ", "m·rad", Fmt::Real, |o| o.gz.area_positive).if_missing("the GZ curve ends before GZ vanishes"),
    R::new("gz_area_required_m_rad", "required area A_req (1.00 m·rad for C_VP ≤ 0.55, 0.67 for C_VP ≥ 0.70)", "m·rad", Fmt::Real, |o| Some(o.gz.area_required)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

/// Reads the measured roll series (time ascending, at least two rows), in rad.
fn read_measured(ctx: &ReadCtx<'_>, problems: &mut Vec<Problem>) -> Vec<(f64, f64)> {
    let source = ctx.list_source("Measured roll");
    let sheet = source.as_str();
    let mut out: Vec<(f64, f64)> = Vec::new();
    for r in ctx.list("Measured roll") {
        match (
            r.need(&measured::TIME_S, sheet),
            r.need(&measured::ROLL_DEG, sheet),
        ) {
            (Ok(t), Ok(phi)) => {
                if let Some(&(last, _)) = out.last() {
                    if t <= last {
                        problems.push(r.at(
                            &measured::TIME_S,
                            sheet,
                            format!("time must ascend: {t} s follows {last} s"),
                        ));
                        continue;
                    }
                }
                out.push((t, phi.to_radians()));
            }
            (a, b) => problems.extend(a.err().into_iter().chain(b.err())),
        }
    }
    if out.len() == 1 {
        problems.push(Problem::sheet(
            sheet,
            "a measured roll series needs at least two rows",
        ));
    }
    out
}

/// Pearson correlation, RMS difference and the best shift (within ±`max_lag` samples of step
/// `h`) of a simulated against a measured series on the same times [S]
/// (docs/models/wave_train.md §6).
///
/// # Formula
/// ```text
/// ρ = Σ (x − x̄)(y − ȳ) / √(Σ (x − x̄)² Σ (y − ȳ)²),  RMS = √(mean (x − y)²),
/// lag = the s maximising ρ(x(t + s), y(t)) (positive: the simulation is later)
/// ```
fn compare(sim: &[f64], meas: &[f64], h: f64, max_lag: usize) -> Comparison {
    let corr = |x: &[f64], y: &[f64]| {
        let n = x.len().min(y.len()) as f64;
        let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
        let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
        for (a, b) in x.iter().zip(y) {
            sxy += (a - mx) * (b - my);
            sxx += (a - mx) * (a - mx);
            syy += (b - my) * (b - my);
        }
        if sxx > 0.0 && syy > 0.0 {
            sxy / (sxx * syy).sqrt()
        } else {
            0.0
        }
    };
    let n = sim.len().min(meas.len());
    let mut best = (0i64, f64::NEG_INFINITY);
    let max_lag = max_lag.min(n / 4) as i64;
    for lag in -max_lag..=max_lag {
        // x(t + s) against y(t): simulated sample i + lag with measured sample i
        let (x, y) = if lag >= 0 {
            (&sim[lag as usize..n], &meas[..n - lag as usize])
        } else {
            (&sim[..n - (-lag) as usize], &meas[(-lag) as usize..n])
        };
        let c = corr(x, y);
        if c > best.1 {
            best = (lag, c);
        }
    }
    let rms = (sim[..n]
        .iter()
        .zip(&meas[..n])
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        / n.max(1) as f64)
        .sqrt();
    Comparison {
        correlation: corr(&sim[..n], &meas[..n]),
        rms_difference_deg: rms,
        lag_s: best.0 as f64 * h,
        window_s: (sim.len().saturating_sub(1)) as f64 * h,
    }
}

/// Reads the registered wave train of the `Waves` sheet or of `--waves` (the same list): time
/// ascending at a uniform step (within 1e-6 of the first step), numbers everywhere, at least
/// four samples; `None` without rows.
fn read_waves(ctx: &ReadCtx<'_>) -> Result<Option<Deterministic>, Vec<Problem>> {
    let rows = ctx.list("Waves");
    if rows.is_empty() {
        if !ctx.list("Measured roll").is_empty() {
            return Err(vec![Problem::sheet(
                &ctx.list_source("Measured roll"),
                "a measured roll series needs the wave train it was measured in (a Waves sheet or --waves)",
            )]);
        }
        return Ok(None);
    }
    // the sheet, or the --waves file that replaced it
    let source = ctx.list_source("Waves");
    let sheet = source.as_str();
    let mut problems = Vec::new();
    let mut eta = Vec::with_capacity(rows.len());
    let mut times: Vec<f64> = Vec::with_capacity(rows.len());
    let mut step = None;
    for r in rows {
        let (t, e) = match (r.need(&waves::TIME_S, sheet), r.need(&waves::ETA_M, sheet)) {
            (Ok(t), Ok(e)) => (t, e),
            (t, e) => {
                problems.extend(t.err().into_iter().chain(e.err()));
                continue;
            }
        };
        if let Some(&last) = times.last() {
            let d = t - last;
            match step {
                None if d > 0.0 => step = Some(d),
                None => problems.push(r.at(&waves::TIME_S, sheet, format!("time must ascend: {t} s follows {last} s"))),
                Some(h) if (d - h).abs() > 1e-6 * h => problems.push(r.at(&waves::TIME_S,
                    sheet,
                    format!("the time step must be uniform: {t} s follows {last} s, a step of {d} s against the first step of {h} s"),
                )),
                Some(_) => {}
            }
        }
        times.push(t);
        eta.push(e);
        if problems.len() > 50 {
            break;
        }
    }
    if problems.is_empty() && eta.len() < 4 {
        problems.push(Problem::sheet(
            sheet,
            format!(
                "a wave train needs at least four samples, found {}",
                eta.len()
            ),
        ));
    }
    let dt = step.unwrap_or(0.0);
    let measured = read_measured(ctx, &mut problems);
    ok_unless(
        problems,
        Some(Deterministic {
            eta,
            dt,
            omega_max: ctx.params.num(&key::OMEGA_MAX_RAD_S),
            source: source.clone(),
            measured,
        }),
    )
}

/// What every `Conditions` row is read with: whether a wave train is the sea (then `hs_m` and
/// `tp_s` may be blank), the realisations of a row that leaves them blank, the window a design
/// crest may stand in and the water depth.
#[derive(Debug, Clone, Copy)]
struct RowsRead {
    train: bool,
    default_realisations: u64,
    window: Option<(f64, f64)>,
    depth: Option<f64>,
}

/// The time series to record: the condition and realisation (1-based) and every how many
/// steps a sample is kept (default: every 0.5 s at time step `dt`).
fn read_series(ctx: &ReadCtx<'_>, dt: f64) -> Result<SeriesPick, Vec<Problem>> {
    Ok(SeriesPick {
        condition: integer(ctx, &key::SERIES_CONDITION)? as usize,
        realisation: integer(ctx, &key::SERIES_REALISATION)?,
        every: match ctx.params.num(&key::SERIES_EVERY) {
            Some(x) => x.round().max(1.0) as u64,
            None => (0.5 / dt).round().max(1.0) as u64,
        },
    })
}

/// The Log lines of what a deterministic run does not use of `Conditions`: the design crests,
/// and every row but the first's speed and heading.
fn unused_by_a_train(conditions: &[Cond]) -> Vec<String> {
    let mut log = Vec::new();
    if conditions.iter().any(|c| c.design.is_some()) {
        log.push("a deterministic run: the design crests of Conditions are not used (the wave train is the sea)".into());
    }
    if conditions.len() > 1 {
        log.push(format!("a deterministic run: the speed and heading of the first Conditions row are used; its Hs, period and realisations and the other {} rows are not", conditions.len() - 1));
    }
    log
}

/// Every row of `Conditions` read ([`read_condition`]), their Log lines and warnings into
/// the run's notes.
fn read_conditions(
    ctx: &mut ReadCtx<'_>,
    rows: &RowsRead,
    problems: &mut Vec<Problem>,
) -> Vec<Cond> {
    let mut conditions = Vec::new();
    let (mut log, mut warnings) = (Vec::new(), Vec::new());
    for r in ctx.list("Conditions") {
        conditions.extend(read_condition(r, rows, problems, &mut log, &mut warnings));
    }
    ctx.notes.log.extend(log);
    ctx.notes.warnings.extend(warnings);
    conditions
}

/// The work budget of a run, before any simulation (steps × wave components): a
/// deterministic run is one run over its record with at most half its samples as
/// components; otherwise every realisation of every condition.
fn planned_work(
    sim: &Simulator,
    deterministic: Option<&Deterministic>,
    conditions: &[Cond],
) -> f64 {
    match deterministic {
        Some(d) => {
            let n = d.eta.len() as f64;
            let components = (n / 2.0)
                .floor()
                .min(crate::models::wave_train::MAX_TRAIN_COMPONENTS as f64);
            (n * d.dt / sim.settings.dt).ceil() * components
        }
        None => conditions
            .iter()
            .map(|k| {
                let components = match k.seaway {
                    SeawayKind::Regular => 1.0,
                    SeawayKind::Irregular => sim.components() as f64,
                };
                sim.work(k.realisations as f64, components)
            })
            .sum(),
    }
}

/// One `Conditions` row (docs/WORKBOOKS.md §6): speed, heading, sea state, realisations
/// (blank: `default_realisations`; one for a regular wave), seaway and design crest; `None`
/// when a required cell is missing (its problem added). A regular wave steeper than 1/7 is
/// warned.
fn read_condition(
    r: &Record,
    rows: &RowsRead,
    problems: &mut Vec<Problem>,
    log: &mut Vec<String>,
    warnings: &mut Vec<String>,
) -> Option<Cond> {
    let RowsRead {
        train,
        default_realisations,
        window,
        depth,
    } = *rows;
    let need = |k: &Column| r.need(k, "Conditions");
    // with a wave train the sea is the train's: Hs and the period may be blank (NaN here; the
    // run replaces them by the train's), and only the first row's speed and heading are used
    let sea = |k: &Column| match train {
        true => Ok(r.num(k).unwrap_or(f64::NAN)),
        false => need(k),
    };
    let (v, h, hs, tp) = match (
        need(&conditions::SPEED_KN),
        need(&conditions::HEADING_DEG),
        sea(&conditions::HS_M),
        sea(&conditions::TP_S),
    ) {
        (Ok(a), Ok(b), Ok(c), Ok(d)) => (a, b, c, d),
        (a, b, c, d) => {
            problems.extend([a.err(), b.err(), c.err(), d.err()].into_iter().flatten());
            return None;
        }
    };
    let seaway = r
        .word::<SeawayKind>(&conditions::SEAWAY)
        .unwrap_or(SeawayKind::Irregular);
    let n = match r.num(&conditions::REALISATIONS) {
        Some(x) if x.fract() != 0.0 => {
            problems.push(r.at(
                &conditions::REALISATIONS,
                "Conditions",
                format!("realisations must be a whole number, found {x}"),
            ));
            1
        }
        Some(x) => x as u64,
        None => default_realisations,
    };
    let n = if seaway == SeawayKind::Regular && n > 1 {
        log.push(format!("Conditions row {}: a regular wave is the same in every realisation; 1 realisation run instead of {n}", r.row + 1));
        1
    } else {
        n
    };
    if seaway == SeawayKind::Regular {
        let steep = hs / (G * tp * tp / (2.0 * PI));
        if steep > 1.0 / 7.0 {
            warnings.push(
                r.at(
                    &conditions::HS_M,
                    "Conditions",
                    format!("the regular wave H/λ = {steep:.3} is above 1/7, the breaking limit"),
                )
                .to_string(),
            );
        }
    }
    let design = read_design(r, seaway, tp, window, depth, problems, warnings);
    Some(Cond {
        speed_kn: v,
        heading_deg: h,
        hs,
        tp,
        realisations: n,
        seaway,
        design,
    })
}

/// The probe, the ship's start, the depth and the basin of a deterministic or tailored run;
/// a probe outside the basin is a problem at `probe_x_m`.
fn read_place(ctx: &ReadCtx<'_>, problems: &mut Vec<Problem>) -> Place {
    let place = Place {
        probe_x: ctx.params.num(&key::PROBE_X_M).unwrap_or(0.0),
        ship_start_x: ctx.params.num(&key::SHIP_START_X_M).unwrap_or(0.0),
        depth: ctx.params.num(&key::WATER_DEPTH_M),
        basin: ctx.params.num(&key::BASIN_LENGTH_M),
    };
    if let Some(b) = place.basin {
        if !(0.0..=b).contains(&place.probe_x) {
            problems.push(ctx.at(
                &key::PROBE_X_M,
                format!(
                    "the probe at {} m lies outside the basin [0, {b}] m of basin_length_m",
                    place.probe_x
                ),
            ));
        }
    }
    place
}

/// The design crest (α, t_0) of a `Conditions` row (docs/models/wave_train.md §7): t_0 blank
/// is the middle of `window` = [t_r, t_r + D_s]; a time without a crest, a crest on a regular
/// wave and t_0 outside the window are problems at their cells, a crest above the breaking
/// limit of the peak wave (period `tp`, water `depth`) a warning.
fn read_design(
    r: &Record,
    seaway: SeawayKind,
    tp: f64,
    window: Option<(f64, f64)>,
    depth: Option<f64>,
    problems: &mut Vec<Problem>,
    warnings: &mut Vec<String>,
) -> Option<(f64, f64)> {
    match (
        r.num(&conditions::DESIGN_CREST_M),
        r.num(&conditions::DESIGN_TIME_S),
    ) {
        (None, None) => None,
        (None, Some(_)) => {
            problems.push(r.at(
                &conditions::DESIGN_TIME_S,
                "Conditions",
                "design_time_s needs design_crest_m, the crest that stands at midship then",
            ));
            None
        }
        (Some(_), _) if seaway == SeawayKind::Regular => {
            problems.push(r.at(&conditions::DESIGN_CREST_M, "Conditions", "a design crest is embedded in an irregular seaway; a regular wave has its crests already"));
            None
        }
        (Some(alpha), t0) => {
            let (lo, hi) = window.unwrap_or((0.0, f64::INFINITY));
            let t0 = t0.unwrap_or((lo + hi) / 2.0);
            if !(lo..=hi).contains(&t0) {
                problems.push(r.at(&conditions::DESIGN_TIME_S, "Conditions", format!("the design crest's time {t0} s lies outside the run after the ramp, [t_r, t_r + duration_s] = [{lo:.1}, {hi:.1}] s")));
            }
            // the limit of a crest of the peak wave: H/2 with H/λ = 0.142 tanh(kh) (Miche)
            let k_p = crate::models::wave_train::wavenumber(2.0 * PI / tp, depth)
                .unwrap_or((2.0 * PI / tp).powi(2) / G);
            let limit = 0.142 * PI / k_p * depth.map_or(1.0, |d| (k_p * d).tanh());
            if alpha > limit {
                warnings.push(r.at(&conditions::DESIGN_CREST_M, "Conditions", format!("the design crest {alpha} m is above the breaking limit of a wave of the peak period, H/2 = 0.071 λ_p tanh(k_p h) = {limit:.2} m: the linear sequence does not break, the sea it stands for would")).to_string());
            }
            Some((alpha, t0))
        }
    }
}

/// The stability criteria of the calm-water GZ curve, with a Log line when it is short.
fn gz_of(input: &Input, sim: &Simulator, notes: &mut Notes) -> DesignCriteria {
    let gz = design_criteria(sim.model.righting.calm(), input.vertical_prismatic);
    if gz.positive_to_90.is_none() {
        notes.log.push("the GZ curve ends before 90° and before GZ vanishes: the criteria that need the rest are not available".into());
    }
    gz
}

/// With a hull, the simulator on the hull's GZ table for ζ_ref (at least `at_least`, m): the
/// conditions' 4 σ or |F| H/2, and the largest |ζ_eff(t)| of every tailored realisation.
fn prepare(
    input: &Input,
    at_least: f64,
) -> Result<Option<(Simulator, HullTable)>, crate::models::ModelError> {
    if input.sim.hull().is_none() {
        return Ok(None);
    }
    let mut z = at_least.max(0.5);
    if input.deterministic.is_none() {
        z = z.max(input.sim.zeta_ref(&input.conditions)?);
        for (c, k) in input.conditions.iter().enumerate() {
            if k.design.is_some() {
                z = z.max(input.sim.tailored_zeta_extreme(c as u64, k, &input.place)?);
            }
        }
    }
    input.sim.with_hull_table(z)
}

/// The Log and warnings of the righting arm as run: the hull's table, or the typed curve's
/// clip count.
fn righting_notes(sim: &Simulator, table: Option<&HullTable>, clipped: u64, notes: &mut Notes) {
    match (table, sim.hull()) {
        (Some(t), Some(h)) => {
            let (log, warnings) = hull::table_notes(t, &h.spec, clipped);
            notes.log.extend(log);
            notes.warnings.extend(warnings);
        }
        _ if clipped > 0 => notes.log.push(format!(
            "|ζ_eff| / gz_wave_amplitude_m was held at gz_wave_clip in {clipped} steps"
        )),
        _ => {}
    }
}

/// The group velocity of a component (deep or finite depth) [S] (docs/models/wave_train.md §6).
///
/// # Formula
/// ```text
/// c_g = (ω/k)/2 (1 + 2kh/sinh 2kh)      (deep water: (ω/k)/2)
/// ```
fn group_velocity(omega: f64, k: f64, depth: Option<f64>) -> f64 {
    let c = omega / k;
    match depth {
        Some(h) if 2.0 * k * h < 700.0 => c / 2.0 * (1.0 + 2.0 * k * h / (2.0 * k * h).sinh()),
        _ => c / 2.0,
    }
}

/// The warning of a lowered cut-off and the Log line of the train a deterministic run uses:
/// its components, the variance dropped, the mean level, Hs, the peak period `tp`, the record.
fn train_notes(det: &Deterministic, train: &WaveTrain, tp: f64, notes: &mut Notes) {
    let kept: f64 = train.variance - train.dropped_variance;
    if let Some(asked) = train.capped_from {
        notes.warnings.push(format!(
            "{}: the cut-off {} would keep more than {} components; it was lowered to {:.4} rad/s, the frequency of the {}th, which drops {:.3} % of the variance (give omega_max_rad_s to choose it)",
            det.source,
            if asked.is_finite() { format!("{asked:.4} rad/s") } else { "of the record".into() },
            crate::models::wave_train::MAX_TRAIN_COMPONENTS,
            train.components.last().map_or(0.0, |c| c.omega),
            crate::models::wave_train::MAX_TRAIN_COMPONENTS,
            100.0 * train.dropped_variance / train.variance.max(f64::MIN_POSITIVE),
        ));
    }
    notes.log.push(format!(
        "deterministic run in the registered train: {} of {} components kept (ω ≤ {:.4} rad/s), {:.3} % of the variance dropped; the mean level {:.4} m is a constant (no dynamics); Hs 4σ = {:.3} m, peak period {tp:.2} s, record {} samples at {} s ({:.1} s)",
        train.components.len(),
        train.available,
        train.components.last().map_or(0.0, |c| c.omega),
        100.0 * train.dropped_variance / train.variance.max(f64::MIN_POSITIVE),
        // no "-0.0000" for a mean of rounding size
        if train.mean.abs() < 5e-5 { 0.0 } else { train.mean },
        4.0 * kept.sqrt(),
        det.eta.len(),
        det.dt,
        train.period
    ));
}

/// A deterministic run in the registered train (docs/models/wave_train.md §3, §6): one run over
/// the record with the first condition's speed and heading; the Log gives the components
/// kept and the window of validity.
fn deterministic(
    input: &Input,
    det: &Deterministic,
    notes: &mut Notes,
) -> Result<Output, Vec<Problem>> {
    let at_waves = |m: String| vec![Problem::sheet(&det.source, m)];
    let train = WaveTrain::from_record(&det.eta, det.dt, det.omega_max, input.place.depth)
        .map_err(|e| at_waves(e.message))?;
    let peak = train
        .components
        .iter()
        .max_by(|a, b| a.amplitude.norm().total_cmp(&b.amplitude.norm()))
        .copied()
        .ok_or_else(|| at_waves("the wave train has no components below omega_max_rad_s".into()))?;
    let tp = 2.0 * PI / peak.omega;
    if train.period < 2.0 * tp {
        return Err(at_waves(format!(
            "the wave train lasts {:.1} s, less than two peak periods (2 × {tp:.2} s)",
            train.period
        )));
    }
    let kept: f64 = train.variance - train.dropped_variance;
    train_notes(det, &train, tp, notes);
    let first = input.conditions.first().copied().ok_or_else(|| {
        vec![Problem::sheet(
            "Conditions",
            "no conditions: the first row gives the speed and heading of a deterministic run",
        )]
    })?;
    let cond = Cond {
        hs: 4.0 * kept.sqrt(),
        tp,
        realisations: 1,
        seaway: SeawayKind::Irregular,
        ..first
    };
    let (lo, hi) = validity_window(input, det, &train, &cond, &peak, notes)?;
    let every = input.series.every;
    let fail = |e: crate::models::ModelError| vec![Problem::general(e.to_string())];
    let zeta_train = match input.sim.hull() {
        Some(_) => input
            .sim
            .train_zeta_extreme(&input.place, &train, &cond)
            .map_err(fail)?,
        None => 0.0,
    };
    let (own, table) = prepare(input, zeta_train).map_err(fail)?.unzip();
    let sim = own.as_ref().unwrap_or(&input.sim);
    let progress = notes.progress.clone();
    let (out, mid, probe) = sim
        .run_train(
            det,
            &input.place,
            &train,
            &cond,
            every,
            progress.stop_flag(),
        )
        .map_err(|e| at_waves(e.message))?;
    let mut out = out;
    let series = std::mem::take(&mut out.series);
    let (series_measured, comparison) =
        compare_measured(input, det, &series, (lo, hi), every, notes);
    righting_notes(sim, table.as_ref(), out.clipped_steps, notes);
    Ok(Output {
        zeta: sim.model.zeta(),
        roll_period: sim.ship.roll_period(),
        runs: vec![(0, 0, out)],
        linear: vec![None],
        gz: gz_of(input, sim, notes),
        series,
        series_eta: mid,
        series_probe: probe,
        conditions: vec![cond],
        series_measured,
        comparison,
        wave_maker: Vec::new(),
        hull: table,
    })
}

/// The measured roll on the run's time base (blank where nothing was measured, never held)
/// and its comparison with the simulated roll over the validity window `(lo, hi)` after t_r,
/// where the measured series exists; the Log says over how long (docs/models/wave_train.md §6).
fn compare_measured(
    input: &Input,
    det: &Deterministic,
    series: &[Sample],
    (lo, hi): (f64, f64),
    every: u64,
    notes: &mut Notes,
) -> (Vec<f64>, Option<Comparison>) {
    if det.measured.is_empty() {
        return (Vec::new(), None);
    }
    // the measured roll where it was measured (blank outside, never held)
    let (m_lo, m_hi) = (
        det.measured.first().map_or(0.0, |p| p.0),
        det.measured.last().map_or(0.0, |p| p.0),
    );
    let measured: Vec<f64> = series
        .iter()
        .map(|x| {
            if (m_lo..=m_hi).contains(&x.t) {
                interpolate(&det.measured, x.t).to_degrees()
            } else {
                f64::NAN
            }
        })
        .collect();
    // the validity window, from t_r on (a measured series that was itself ramped is
    // compared after its ramp), where the measured series exists
    let from = lo.max(input.sim.settings.ramp_s).max(m_lo);
    let hi = hi.min(m_hi);
    let idx: Vec<usize> = (0..series.len())
        .filter(|i| series[*i].t >= from && series[*i].t <= hi)
        .collect();
    let sim: Vec<f64> = idx.iter().map(|i| series[*i].phi.to_degrees()).collect();
    let meas: Vec<f64> = idx.iter().map(|i| measured[*i]).collect();
    let h = every as f64 * input.sim.settings.dt;
    let max_lag = (input.sim.ship.roll_period() / h).round() as usize;
    let c = (sim.len() >= 8).then(|| {
        let window_s = idx
            .first()
            .zip(idx.last())
            .map_or(0.0, |(a, b)| series[*b].t - series[*a].t);
        Comparison {
            window_s,
            ..compare(&sim, &meas, h, max_lag)
        }
    });
    let run_s = series.last().map_or(0.0, |x| x.t);
    match c {
        Some(c) => notes.log.push(format!("measured roll compared over t = {from:.1} … {hi:.1} s, {:.1} s of the {run_s:.1} s run ({} samples every {h} s): the run starts from the measured roll and rate at t = 0 without a ramp", c.window_s, sim.len())),
        None => notes.warnings.push("the measured roll could not be compared: fewer than 8 samples of the time series lie in the validity window after t_r".into()),
    }
    (measured, c)
}

/// The window of the run's time whose waves passed the probe inside the record, in the Log
/// (a warning when there is none), and the basin warning (docs/models/wave_train.md §6).
///
/// # Formula
/// ```text
/// the waves met at t passed the probe at τ = t − (x_s(t) − x_p)/c_g,  x_s = x_0 + V cos μ t;
/// valid where 0 ≤ τ ≤ T
/// ```
fn validity_window(
    input: &Input,
    det: &Deterministic,
    train: &WaveTrain,
    cond: &Cond,
    peak: &crate::models::wave_train::TrainComponent,
    notes: &mut Notes,
) -> Result<(f64, f64), Vec<Problem>> {
    // the waves met at t passed the probe at τ = t − (x_s(t) − x_p)/c_g, x_s = x_0 + V cos μ t
    let c = Condition::new(cond.speed_kn, cond.heading_deg)
        .map_err(|e| vec![Problem::general(e.to_string())])?;
    let v = cond.speed_kn * 1852.0 / 3600.0;
    let cg = group_velocity(peak.omega, peak.k, input.place.depth);
    let slope = 1.0 - v * c.cos_mu / cg;
    let offset = (input.place.ship_start_x - input.place.probe_x) / cg;
    let (mut lo, mut hi) = (0.0f64, train.period);
    if slope.abs() > 1e-12 {
        let (a, b) = (offset / slope, (train.period + offset) / slope);
        lo = lo.max(a.min(b));
        hi = hi.min(a.max(b));
    } else if !(0.0..=train.period).contains(&(-offset)) {
        hi = lo - 1.0;
    }
    if hi > lo {
        notes.log.push(format!("validity: the waves met between t = {lo:.1} s and {hi:.1} s passed the probe inside the record (group velocity {cg:.2} m/s at the peak); outside that window the periodic record stands in for waves that were not registered"));
    } else {
        notes.warnings.push(format!("{}: no part of the run meets waves that passed the probe inside the record (group velocity {cg:.2} m/s at the peak): the periodic record stands in for waves that were not registered", det.source));
    }
    if let Some(w) = basin_warning(&input.place, v * c.cos_mu, train.period) {
        notes.warnings.push(format!("{}: {w}", det.source));
    }
    Ok((lo, hi))
}

/// The linearised RMS and the slope model's RMS of an irregular condition, rad (None for a
/// regular wave): both by quadrature of the continuous spectrum over [ω_lo, ω_hi]
/// (docs/models/roll_sim.md §5).
fn linear_of(sim: &Simulator, k: &Cond) -> Result<Option<(f64, f64)>, crate::models::ModelError> {
    let shape = sim.shape;
    if k.seaway == SeawayKind::Regular {
        return Ok(None);
    }
    let cond = Condition::new(k.speed_kn, k.heading_deg)?;
    let sea = SeaState::from_tp(k.hs, k.tp, shape)?;
    let band = (sim.band.0 * sea.omega_p(), sim.band.1 * sea.omega_p());
    let v = k.speed_kn * 1852.0 / 3600.0;
    let lin = linear_rms(&sim.model, &sea, band, 2001, v, cond.cos_mu, |w, _, _| {
        sim.ship.rao_parts(&cond, w).roll_moment
    })?;
    let slope: f64 = {
        let grid = crate::models::waves::Grid::simpson(band.0, band.1, 2001)?;
        let mu_r = sim.ship.particulars().roll_added_damping;
        grid.omega
            .iter()
            .zip(&grid.weight)
            .map(|(w, wt)| {
                wt * sea.density(*w)
                    * sim
                        .ship
                        .rao_parts(&cond, *w)
                        .assemble(&sim.ship, mu_r, 0.0)
                        .roll
                        .norm_sqr()
            })
            .sum::<f64>()
            .sqrt()
    };
    Ok(Some((lin, slope)))
}

/// The Log of a tailored condition (docs/models/wave_train.md §7): the sequence's grid, its
/// highest frequency (the `omega_max_rad_s` that reads its train back whole), and the most
/// probable largest crest the ship would meet in the run without the design crest; a warning
/// when the ship leaves the basin.
fn tailored_log(
    input: &Input,
    c: usize,
    k: &Cond,
    notes: &mut Notes,
) -> Result<(), crate::models::ModelError> {
    let Some((alpha, t0)) = k.design else {
        return Ok(());
    };
    let sim = &input.sim;
    let cond = Condition::new(k.speed_kn, k.heading_deg)?;
    let v = k.speed_kn * 1852.0 / 3600.0;
    let sea = SeaState::from_tp(k.hs, k.tp, sim.shape)?;
    let band = (sim.band.0 * sea.omega_p(), sim.band.1 * sea.omega_p());
    let period = sim.sequence_period();
    let free = Seaway::periodic(
        &sea,
        band,
        period,
        v,
        cond.cos_mu,
        input.place.depth,
        (sim.seed, c as u64, 0),
    )?;
    let (m0, m2) = free.components.iter().fold((0.0, 0.0), |(a, b), x| {
        let s = x.amplitude * x.amplitude / 2.0;
        (a + s, b + s * x.omega_e * x.omega_e)
    });
    let top = free.components.last().map_or(0.0, |x| x.omega);
    // Rayleigh crests: the most probable largest of N_e = D_s / T_z,e is σ √(2 ln N_e)
    let expected = if m2 > 0.0 {
        let n = sim.duration_s() / (2.0 * PI * (m0 / m2).sqrt());
        format!(
            "{:.2} m (σ √(2 ln N), N = {n:.0} encountered zero up-crossings)",
            m0.sqrt() * (2.0 * n.max(1.0).ln()).sqrt()
        )
    } else {
        "not defined (no encounter frequency)".into()
    };
    notes.log.push(format!(
        "condition {}: a tailored sequence, the crest {alpha} m at midship at t = {t0} s in every realisation: {} components on ω_j = 2πj/T_s, T_s = {} s, from {:.4} to {top:.6} rad/s (read the --waves-out train back with omega_max_rad_s ≥ {:.6}); the most probable largest crest met in {} s without it is {expected}",
        c + 1,
        free.components.len(),
        super::common::scatter::trimmed(period, 6),
        free.components.first().map_or(0.0, |x| x.omega),
        // rounded up, so that the value as printed keeps the top component
        (top * 1e6).ceil() / 1e6,
        sim.duration_s(),
    ));
    if let Some(warning) = basin_warning(&input.place, v * cond.cos_mu, period) {
        notes
            .warnings
            .push(format!("condition {}: {warning}", c + 1));
    }
    Ok(())
}

/// When midship, at x_0 + V cos μ t for t in [0, T], leaves the basin [0, L_b].
fn basin_warning(place: &Place, velocity: f64, t: f64) -> Option<String> {
    let b = place.basin?;
    let (a, e) = (place.ship_start_x, place.ship_start_x + velocity * t);
    let (lo, hi) = (a.min(e), a.max(e));
    (lo < 0.0 || hi > b).then(|| {
        format!("midship moves from x = {a:.1} m to {e:.1} m in {t:.1} s and leaves the basin [0, {b}] m of basin_length_m")
    })
}

impl Kind for RollSimulation {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let sheet = "Roll simulation";
        let capsize = ctx.num(&key::CAPSIZE_ANGLE_DEG)?;
        let stop = ctx
            .params
            .num(&key::STOP_ANGLE_DEG)
            .unwrap_or(capsize.max(90.0));
        let mut problems = Vec::new();
        if stop < capsize {
            problems.push(ctx.at(
                &key::STOP_ANGLE_DEG,
                format!("the stop angle {stop}° is below capsize_angle_deg {capsize}°"),
            ));
        }
        let duration = ctx.num(&key::DURATION_S)?;
        let sim = read_simulator(ctx, sheet, capsize, stop, duration);
        let default_realisations = integer(ctx, &key::REALISATIONS)?;
        let place = read_place(ctx, &mut problems);
        // the window a design crest may stand in: after the ramp, inside the run
        let window = sim
            .as_ref()
            .ok()
            .map(|s| (s.ramp_s(), s.ramp_s() + s.duration_s()));
        let rows = RowsRead {
            // a deterministic run takes the sea from its train: the first row's speed and
            // heading only
            train: !ctx.list("Waves").is_empty(),
            default_realisations,
            window,
            depth: place.depth,
        };
        let conditions = read_conditions(ctx, &rows, &mut problems);
        if conditions.is_empty() && problems.is_empty() {
            problems.push(Problem::sheet(
                "Conditions",
                "no conditions: give at least one row",
            ));
        }
        let deterministic = match read_waves(ctx) {
            Ok(d) => d,
            Err(p) => {
                problems.extend(p);
                None
            }
        };
        if deterministic.is_some() {
            ctx.notes.log.extend(unused_by_a_train(&conditions));
        }
        let sim = match sim {
            Ok(sim) if problems.is_empty() => sim,
            Ok(_) => return Err(problems),
            Err(p) => {
                problems.extend(p);
                return Err(problems);
            }
        };
        let dt = sim.settings.dt;
        sim.check_work(
            ctx,
            planned_work(&sim, deterministic.as_ref(), &conditions),
            "the simulation",
        )?;
        let series = read_series(ctx, dt)?;
        let particulars = sim.ship.particulars();
        let vertical_prismatic = ctx
            .params
            .num(&key::VERTICAL_PRISMATIC_COEFFICIENT)
            .unwrap_or(particulars.block_coefficient / particulars.waterplane_coefficient);
        Ok(Input {
            sim,
            conditions,
            series,
            vertical_prismatic,
            deterministic,
            place,
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let fail = |e: crate::models::ModelError| vec![Problem::general(e.to_string())];
        if let Some(det) = &input.deterministic {
            return deterministic(input, det, notes);
        }
        let (own, table) = prepare(input, 0.0).map_err(fail)?.unzip();
        // every (condition, realisation), each from its own seed: the order of the results
        // does not depend on the threads
        let jobs: Vec<(usize, u64)> = input
            .conditions
            .iter()
            .enumerate()
            .flat_map(|(c, k)| (0..k.realisations).map(move |r| (c, r)))
            .collect();
        let SeriesPick {
            condition: sc,
            realisation: sr,
            every,
        } = input.series;
        let sim = own.as_ref().unwrap_or(&input.sim);
        let progress = notes.progress.clone();
        // a stop asked for through the handle ends each realisation at its next look
        let stop = progress.stop_flag();
        let run = |&(c, r): &(usize, u64)| {
            let record = (c + 1 == sc && r + 1 == sr).then_some(every);
            let k = &input.conditions[c];
            if k.design.is_some() {
                sim.run_tailored(c as u64, k, r, record, &input.place, stop)
                    .map(|(out, eta, w, period)| (c, r, out, eta, record.map(|_| (w, period))))
            } else {
                sim.run(c as u64, k, r, record, stop)
                    .map(|(out, eta)| (c, r, out, eta, None))
            }
        };
        for (c, k) in input.conditions.iter().enumerate() {
            tailored_log(input, c, k, notes).map_err(fail)?;
        }
        progress.start(jobs.len() as u64, "realisations");
        let done: Result<Vec<_>, _> = jobs
            .par_iter()
            .map(|j| {
                let out = run(j);
                if let Ok(x) = &out {
                    progress.ran(1, u64::from(x.2.capsized));
                }
                progress.part_done();
                out
            })
            .collect();
        progress.finish();
        let done = done.map_err(fail)?;
        let mut series = Vec::new();
        let mut series_eta = Vec::new();
        let mut runs = Vec::with_capacity(done.len());
        let mut wave_maker = Vec::new();
        for (c, r, mut out, eta, tailored) in done {
            if !out.series.is_empty() {
                series = std::mem::take(&mut out.series);
                series_eta = eta;
            }
            if let Some((w, period)) = tailored {
                // the train at the probe, one sample per time step over T_s
                let n = (period / sim.settings.dt).round() as usize;
                let place = &input.place;
                wave_maker = w
                    .at_probe(period, place.ship_start_x, place.probe_x)
                    .samples(n)
                    .map_err(fail)?;
            }
            runs.push((c, r, out));
        }
        if series.is_empty() {
            notes.log.push(format!(
                "no time series: condition {sc}, realisation {sr} was not run"
            ));
        }
        let clipped: u64 = runs.iter().map(|r| r.2.clipped_steps).sum();
        righting_notes(sim, table.as_ref(), clipped, notes);
        // the linearised and the slope-model RMS beside every irregular condition
        let linear: Vec<Option<(f64, f64)>> = input
            .conditions
            .iter()
            .map(|k| linear_of(sim, k))
            .collect::<Result<_, crate::models::ModelError>>()
            .map_err(fail)?;
        Ok(Output {
            zeta: sim.model.zeta(),
            roll_period: sim.ship.roll_period(),
            runs,
            linear,
            gz: gz_of(input, sim, notes),
            series,
            series_eta,
            series_probe: Vec::new(),
            conditions: input.conditions.clone(),
            series_measured: Vec::new(),
            comparison: None,
            wave_maker,
            hull: table,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let (leading, checks) = gz_checks(o);
        let mut parts = vec![
            condition_part(o),
            maxima_part(o),
            series_part(o, &series_note(input, o), input.deterministic.is_some()),
        ];
        match (&o.hull, input.sim.hull()) {
            (Some(t), Some(h)) => parts.extend(hull::sim_parts(&h.condition, &h.level, t)),
            _ => parts.push(gz_part(input)),
        }
        if !o.wave_maker.is_empty() {
            parts.push(wave_maker_part(o, input.sim.settings.dt));
        }
        Report {
            leading,
            parts,
            condition_keys: &[key::RANDOM_SEED, key::DURATION_S],
            condition_tables: &["Conditions"],
            condition: Vec::new(),
            // a deterministic run beside a measured roll says how the two compare
            headline: if o.comparison.is_some() {
                &[
                    "n_realisations",
                    "n_capsizes",
                    "roll_max_largest_deg",
                    "roll_damping_ratio",
                    "gz_max_m",
                    "vanishing_angle_deg",
                    "roll_correlation",
                    "roll_rms_difference_deg",
                    "roll_lag_s",
                    "roll_compared_s",
                ]
            } else {
                &[
                    "n_realisations",
                    "n_capsizes",
                    "roll_max_largest_deg",
                    "roll_damping_ratio",
                    "gz_max_m",
                    "vanishing_angle_deg",
                ]
            },
            chart_note: String::new(),
            checks,
            ..Report::default()
        }
    }

    fn template() -> Vec<SheetOut> {
        super::driver::default_template(SHEETS)
    }
}
