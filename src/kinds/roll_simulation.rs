//! Kind `roll-simulation`: the non-linear roll equation in random and regular seaways with the
//! righting arm in waves (docs/WORKBOOKS.md §6, docs/models/roll_sim.md).

use super::common::hull::{
    self, HullTable, TableSpec, HULL_SHEET, HULL_SIDE_INPUT, OFFSETS, OFFSETS_GUIDANCE,
};
use super::common::ship::{read_ship, ship_rows_except, SHIP_ROWS};
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, Origin, Param, Record, Row,
    SheetSpec, Ty, Val, ANY, NONNEG, POS,
};
use super::driver::types::{Check, KindInfo, ResultEntry, SideInput, SideMode, SideOutput, TCell};
use super::driver::words::Word;
use super::driver::{
    entry, num, table, Chart, Col, Fmt, Kind, Notes, Part, ReadCtx, Report, Reported, ResultRow,
};
use crate::engine::Scalar;
use crate::models::cfe::{Condition, Ship};
use crate::models::hydrostatics::{Condition as HydroCondition, Particulars};
use crate::models::roll_sim::{
    effective_wave_extreme, effective_wave_sigma, grim_factor, linear_rms, simulate, Forcing,
    Pchip, Righting, RollModel, RunResult, RunSettings, Sample, Seaway, WaveGz,
};
use crate::models::wave_train::WaveTrain;
use crate::models::waves::{SeaState, SpectrumShape};
use crate::models::G;
use crate::workbook::problem::ok_unless;
use crate::workbook::write::{ChartKind, SheetOut};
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

/// The ship keys the roll simulation does not use: the excitation is always the
/// effective-slope moment of a long-crested sea, and heave, pitch and the horizontal
/// accelerations are not computed. [`read_simulator`] gives them fixed values.
const UNUSED_SHIP_KEYS: &[Param] = &[
    key::LCG_M,
    key::PITCH_DAMPING_OFF,
    key::PITCH_DAMPING_ON,
    key::SMITH_FACTOR,
    key::ROLL_MODEL,
    key::INCLUDE_GRAVITY,
    key::SPREADING,
];

/// The default of the ship keys a hull gives.
const FROM_HULL: &str = "with a hull: the hull's at displacement_t (a value given must agree within 2 %); required without";

/// The ship keys a hull gives, required without one.
const HULL_GIVES: [&Param; 3] = [&key::BREADTH_M, &key::DRAUGHT_M, &key::GM_M];

/// The ship rows with the capsize study's frigate (Table 2 of the study) as the example.
#[rustfmt::skip]
const FRIGATE: [Row; SHIP_ROWS.len() - UNUSED_SHIP_KEYS.len()] = ship_rows_except(
    "Ship (frigate of the capsize study, its Table 2)",
    &[
        (key::LPP_M, X::Num(124.5), "the study's frigate"),
        (key::BREADTH_M.with_default(D::Computed(FROM_HULL)), X::Num(14.7), "the study's frigate"),
        (key::DRAUGHT_M.with_default(D::Computed(FROM_HULL)), X::Num(4.64), "the study's frigate"),
        (key::DISPLACEMENT_T, X::Num(4077.0), "the study's frigate; required with a hull"),
        (key::BLOCK_COEFFICIENT, X::Empty, "from displacement_t"),
        (key::WATERPLANE_COEFFICIENT, X::Num(0.78), "assumed; with a hull, the hull's"),
        (key::GM_M.with_default(D::Computed(FROM_HULL)), X::Num(1.224), "the study's frigate"),
        (key::KG_M, X::Num(6.44), "the study's frigate"),
        (key::ROLL_PERIOD_S, X::Num(11.7), "the study's frigate"),
        (key::ROLL_ADDED_DAMPING_OFF, X::Num(0.1), "time-domain value (the S@S 1 and 2 belong to the full closed-form roll model)"),
        (key::ROLL_ADDED_DAMPING_ON, X::Num(0.2), "time-domain value"),
    ],
    UNUSED_SHIP_KEYS,
);

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::common::keys;
    pub use crate::kinds::common::keys::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const GAMMA: Param = keys::GAMMA.example(X::Num(1.0), "");
    pub const WAVE_COMPONENTS: Param = Param::new("wave_components", "wave components of a realisation", "—", Ty::Number(Bound::Incl(20.0), Bound::Incl(5000.0)), D::Num(200.0)).example(X::Num(200.0), "an integer; equal bins, one random frequency in each");
    pub const OMEGA_LOW_FACTOR: Param = Param::new("omega_low_factor", "lowest frequency ω_lo / ω_p", "—", Ty::Number(Bound::Excl(0.0), Bound::Open), D::Num(0.2)).example(X::Num(0.2), "");
    pub const OMEGA_HIGH_FACTOR: Param = Param::new("omega_high_factor", "highest frequency ω_hi / ω_p", "—", Ty::Number(Bound::Excl(0.0), Bound::Open), D::Num(3.0)).example(X::Num(3.0), "above omega_low_factor");
    pub const RANDOM_SEED: Param = Param::new("random_seed", "random seed", "—", NONNEG, D::Num(1.0)).example(X::Num(1.0), "an integer ≥ 0; realisations are reproducible per (seed, condition, realisation)");
    pub const REALISATIONS: Param = Param::new("realisations", "realisations per condition (when the Conditions row leaves it blank)", "—", Ty::Number(Bound::Incl(1.0), Bound::Incl(10000.0)), D::Num(10.0)).example(X::Num(10.0), "an integer ≥ 1");
    pub const ROLL_DAMPING_QUADRATIC: Param = Param::new("roll_damping_quadratic", "quadratic roll damping b2 (per rad)", "—", NONNEG, D::Num(0.0)).example(X::Num(0.0), "B2 = b2 (I + A)");
    pub const GZ_WAVE_AMPLITUDE_M: Param = Param::new("gz_wave_amplitude_m", "wave amplitude of the crest/trough GZ (and of gm_crest_m, gm_trough_m)", "m", POS, D::Computed("none (required with them)")).example(X::Num(2.0), "illustrative");
    pub const GM_CREST_M: Param = Param::new("gm_crest_m", "GM with a crest amidships (instead of the GZ curve's crest column)", "m", ANY, D::Computed("none")).example(X::Empty, "give both, with gz_wave_amplitude_m");
    pub const GM_TROUGH_M: Param = Param::new("gm_trough_m", "GM with a trough amidships", "m", ANY, D::Computed("none")).example(X::Empty, "give both, with gz_wave_amplitude_m");
    pub const GZ_WAVE_CLIP: Param = Param::new("gz_wave_clip", "largest |ζ_eff| / gz_wave_amplitude_m applied (with a hull: ζ_max / ζ_ref of the GZ table)", "—", Ty::Number(Bound::Incl(1.0), Bound::Open), D::Num(1.5)).example(X::Num(1.5), "with a hull, ζ_max = min(clip × ζ_ref, L/14)");
    pub const INITIAL_ROLL_DEG: Param = Param::new("initial_roll_deg", "initial heel φ_0", "deg", Ty::Number(Bound::Incl(0.0), Bound::Incl(45.0)), D::Num(0.0)).example(X::Num(2.0), "starts parametric roll in head and following seas");
    pub const TIME_STEP_S: Param = Param::new("time_step_s", "time step dt", "s", POS, D::Computed("min(0.05 s, T_N/100)")).example(X::Empty, "at most T_N/20");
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
    pub const LCG_M: Param = keys::LCG_M.with_default(D::Computed("the LCB at Δ on a level keel")).example(X::Empty, "with a hull only");
    pub const FREE_SURFACE_M: Param = keys::FREE_SURFACE_M.example(X::Empty, "with a hull only (default 0)");
    pub const TRIM_MODE: Param = keys::TRIM_MODE.example(X::Empty, "with a hull only (default free)");
    pub const WATER_DENSITY_T_M3: Param = keys::WATER_DENSITY_T_M3.example(X::Empty, "with a hull only (default 1.025)");
    pub const GZ_TABLE_LEVELS: Param = Param::new("gz_table_levels", "levels ζ_eff of the hull's GZ table in [−ζ_max, ζ_max]", "—", Ty::Number(Bound::Incl(3.0), Bound::Incl(201.0)), D::Num(21.0)).example(X::Empty, "with a hull only: an odd integer (default 21)");
    pub const GZ_TABLE_STEP_DEG: Param = Param::new("gz_table_step_deg", "heel step of the hull's GZ table", "deg", Ty::Number(Bound::Incl(0.5), Bound::Incl(15.0)), D::Num(2.5)).example(X::Empty, "with a hull only (default 2.5)");
    pub const GZ_WAVE_VARIATION: Param = Param::new("gz_wave_variation", "GZ varies in waves (the hull's table; no: calm water only)", "yes/no", Ty::Switch, D::Switch(true)).example(X::Empty, "with a hull only (default yes)");
}

/// The seaway keys (shared with the capsize-risk study).
#[rustfmt::skip]
pub(crate) const SEAWAY_ROWS: &[Row] = &[
    Row::Section("Seaway (docs/models/roll_sim.md §1)"),
    key::GAMMA.row(),
    key::WAVE_COMPONENTS.row(),
    key::OMEGA_LOW_FACTOR.row(),
    key::OMEGA_HIGH_FACTOR.row(),
    key::RANDOM_SEED.row(),
];

/// The realisations per condition.
#[rustfmt::skip]
const REALISATION_ROWS: &[Row] = &[
    key::REALISATIONS.row(),
];

/// The roll-equation and GZ-in-waves keys (shared with the capsize-risk study).
#[rustfmt::skip]
pub(crate) const EQUATION_ROWS: &[Row] = &[
    Row::Section("Roll equation (docs/models/roll_sim.md §2–3)"),
    key::ROLL_DAMPING_QUADRATIC.row(),
    key::GZ_WAVE_AMPLITUDE_M.row(),
    key::GM_CREST_M.row(),
    key::GM_TROUGH_M.row(),
    key::GZ_WAVE_CLIP.row(),
];

/// The hull's loading and GZ-table keys (shared with the capsize-risk study): read with a
/// hull only (docs/models/roll_sim.md §3).
#[rustfmt::skip]
pub(crate) const HULL_ROWS: &[Row] = &[
    Row::Section("Hull (with the Hull offsets sheet or --hull: GZ in calm water and in waves from the hull, docs/models/hydrostatics.md; blank without)"),
    key::LCG_M.row(),
    key::FREE_SURFACE_M.row(),
    key::TRIM_MODE.row(),
    key::WATER_DENSITY_T_M3.row(),
    key::GZ_TABLE_LEVELS.row(),
    key::GZ_TABLE_STEP_DEG.row(),
    key::GZ_WAVE_VARIATION.row(),
];

/// The start and the time step (shared with the capsize-risk study).
#[rustfmt::skip]
pub(crate) const STEP_ROWS: &[Row] = &[
    Row::Section("Integration and capsize (docs/models/roll_sim.md §4)"),
    key::INITIAL_ROLL_DEG.row(),
    key::TIME_STEP_S.row(),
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

const RM_A: [Row; FRIGATE.len() + SEAWAY_ROWS.len()] =
    sheet_spec::concat_rows(&FRIGATE, SEAWAY_ROWS);
const RM_B: [Row; RM_A.len() + EQUATION_ROWS.len()] = sheet_spec::concat_rows(&RM_A, EQUATION_ROWS);
const RM_BH: [Row; RM_B.len() + HULL_ROWS.len()] = sheet_spec::concat_rows(&RM_B, HULL_ROWS);
const RM_C: [Row; RM_BH.len() + STEP_ROWS.len()] = sheet_spec::concat_rows(&RM_BH, STEP_ROWS);

/// The rows of the capsize-risk kind's `Roll model` sheet: ship, seaway, roll equation, start
/// and time step (its duration, φ_c, stop angle and realisations are the study's keys).
pub const ROLL_MODEL_ROWS: &[Row] = &RM_C;

/// The illustrative GZ curve of the template (docs/WORKBOOKS.md §6): a calm-water curve with
/// the study frigate's GM as its initial slope, its maximum 0.90 m at 50° and vanishing at
/// 98°, and crest and trough curves at 0.45 and 1.5 times it — not the frigate's
/// hydrostatics; replace it with the ship's.
#[rustfmt::skip]
const GZ_EXAMPLES: [[X; 4]; 11] = [
    [X::Num(0.0), X::Num(0.000), X::Num(0.000), X::Num(0.000)],
    [X::Num(10.0), X::Num(0.216), X::Num(0.097), X::Num(0.324)],
    [X::Num(20.0), X::Num(0.450), X::Num(0.203), X::Num(0.675)],
    [X::Num(30.0), X::Num(0.700), X::Num(0.315), X::Num(1.050)],
    [X::Num(40.0), X::Num(0.860), X::Num(0.387), X::Num(1.290)],
    [X::Num(50.0), X::Num(0.900), X::Num(0.405), X::Num(1.350)],
    [X::Num(60.0), X::Num(0.820), X::Num(0.369), X::Num(1.230)],
    [X::Num(70.0), X::Num(0.660), X::Num(0.297), X::Num(0.990)],
    [X::Num(80.0), X::Num(0.440), X::Num(0.198), X::Num(0.660)],
    [X::Num(90.0), X::Num(0.200), X::Num(0.090), X::Num(0.300)],
    [X::Num(100.0), X::Num(-0.040), X::Num(-0.018), X::Num(-0.060)],
];
const GZ_REFS: [&[X]; 11] = sheet_spec::example_refs(&GZ_EXAMPLES);

/// The columns of the list `GZ`, each declared once.
#[rustfmt::skip]
pub(crate) mod gz {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const HEEL_DEG: Column = col("heel_deg", NONNEG, true, "deg, ascending from 0");
    pub const GZ_CALM_M: Column = col("gz_calm_m", ANY, true, "m, calm water, 0 at 0°");
    pub const GZ_CREST_M: Column = col("gz_crest_m", ANY, false, "m, crest amidships (optional, with gz_trough_m)");
    pub const GZ_TROUGH_M: Column = col("gz_trough_m", ANY, false, "m, trough amidships (optional, with gz_crest_m)");
}

pub(crate) const GZ: List = List {
    columns: &[gz::HEEL_DEG, gz::GZ_CALM_M, gz::GZ_CREST_M, gz::GZ_TROUGH_M],
    unique: &["heel_deg"],
    examples: &GZ_REFS,
};

/// The seaway of a condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeawayKind {
    /// Random phases from the spectrum.
    Irregular,
    /// One regular wave: hs_m is its height H, tp_s its period T.
    Regular,
}
words!(SeawayKind { "irregular" => SeawayKind::Irregular, "regular" => SeawayKind::Regular });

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

/// The optional offsets sheet (shared with the capsize-risk study).
pub(crate) const HULL_OFFSETS_SHEET: SheetSpec = SheetSpec {
    name: HULL_SHEET,
    required: false,
    guidance: &[
        "Optional: the hull's offsets, as for the stability kind (or --hull FILE.csv). With them the righting arm in calm water and on Grim's effective wave comes from the hull (a table made once, docs/models/roll_sim.md §3), the draught, breadth, C_WP and GM from the hull at displacement_t and kg_m, and the GZ curve sheet is not read.",
        OFFSETS_GUIDANCE,
    ],
    content: Content::List(OFFSETS),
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

/// One condition of the `Conditions` list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cond {
    /// Speed, kn.
    pub speed_kn: f64,
    /// Heading μ, deg.
    pub heading_deg: f64,
    /// Hs (irregular) or H (regular), m.
    pub hs: f64,
    /// Tp (irregular) or T (regular), s.
    pub tp: f64,
    /// Realisations.
    pub realisations: u64,
    /// Seaway.
    pub seaway: SeawayKind,
    /// A tailored sequence: the crest height α at midship (m) and its time t_0 (s).
    pub design: Option<(f64, f64)>,
}

/// Where a wave sequence meets the ship: the probe, midship at t = 0, the water depth
/// (docs/models/wave_train.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Place {
    /// Probe position x_p, m.
    pub probe_x: f64,
    /// Midship at t = 0, m.
    pub ship_start_x: f64,
    /// Water depth (None: deep water), m.
    pub depth: Option<f64>,
    /// The basin length, if given, m.
    pub basin: Option<f64>,
}

/// Everything a realisation needs besides its condition: the ship, the roll model, the seaway
/// settings and the integration settings. Shared with the capsize-risk kind's simulated study.
#[derive(Debug, Clone)]
pub struct Simulator {
    ship: Ship,
    model: RollModel,
    shape: SpectrumShape,
    components: usize,
    band: (f64, f64),
    seed: u64,
    settings: RunSettings,
    gz_table: Vec<[f64; 4]>,
    curves: bool,
    /// With a hull: its loading condition and how its GZ table is made; the roll model's
    /// righting arm is set by [`Simulator::with_hull_table`].
    hull: Option<HullSim>,
}

/// The hull of a simulation: the loading condition afloat, its level-keel particulars and how
/// its GZ table is made (docs/models/roll_sim.md §3).
#[derive(Debug, Clone)]
pub struct HullSim {
    /// The loading condition, balanced upright.
    pub condition: HydroCondition,
    /// The level-keel particulars at Δ (the `hydrostatics` row).
    pub level: Particulars,
    /// How the table is made.
    pub spec: TableSpec,
}

impl Simulator {
    /// The work of `runs` realisations of `components` wave components each (a regular wave:
    /// 1), component-steps: runs × ⌈(t_r + D_s)/dt⌉ × components — what the budget
    /// [`MAX_SIM_WORK`] bounds before any simulation.
    pub fn work(&self, runs: f64, components: f64) -> f64 {
        let s = &self.settings;
        runs * ((s.ramp_s + s.duration_s) / s.dt).ceil() * components
    }

    /// The wave components of an irregular realisation.
    pub fn components(&self) -> usize {
        self.components
    }

    /// The budget check: a problem at `time_step_s` naming the work and the limit when `work`
    /// exceeds [`MAX_SIM_WORK`].
    pub fn check_work(&self, ctx: &ReadCtx<'_>, work: f64, what: &str) -> Result<(), Vec<Problem>> {
        if work > MAX_SIM_WORK {
            return Err(vec![ctx.at(
                &key::TIME_STEP_S,
                format!(
                    "{what} would take {work:.2e} component-steps (realisations × steps × wave components), above the limit of {MAX_SIM_WORK:.0e} (about half an hour on two cores): use fewer realisations, conditions or wave_components, a shorter duration or a longer time_step_s"
                ),
            )]);
        }
        Ok(())
    }

    /// One realisation `r` (0-based) of condition `k`, seeded by (seed, `index`, `r`); with
    /// `record`, the time series every that many steps and the midship wave beside it.
    ///
    /// # Errors
    /// A condition the models refuse.
    pub fn run(
        &self,
        index: u64,
        k: &Cond,
        r: u64,
        record: Option<u64>,
    ) -> Result<(RunResult, Vec<f64>), crate::models::ModelError> {
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let v = k.speed_kn * 1852.0 / 3600.0;
        // exact at multiples of 90°: no effective wave in beam seas
        let cos_mu = cond.cos_mu;
        let seaway = match k.seaway {
            SeawayKind::Regular => Seaway::regular(k.hs, k.tp, v, cos_mu)?,
            SeawayKind::Irregular => {
                let sea = SeaState::from_tp(k.hs, k.tp, self.shape)?;
                Seaway::irregular(
                    &sea,
                    self.components,
                    self.band,
                    v,
                    cos_mu,
                    (self.seed, index, r),
                )?
            }
        };
        let out = self.run_in(&cond, &seaway, &self.settings, record, None)?;
        let eta = self.wave_met(&out, &seaway);
        Ok((out, eta))
    }

    /// One realisation `r` (0-based) of a tailored condition `k` (docs/models/wave_train.md §7):
    /// a random realisation on the periodic grid of T_s = t_r + D_s (rounded up to whole
    /// steps) with the crest α at midship at t_0, met from `place`; with `record`, the time
    /// series every that many steps and the midship wave beside it. Returns the seaway met
    /// (constrained) and T_s as well, for the train at the probe.
    ///
    /// # Errors
    /// A condition without a design crest; a condition the models refuse.
    pub fn run_tailored(
        &self,
        index: u64,
        k: &Cond,
        r: u64,
        record: Option<u64>,
        place: &Place,
    ) -> Result<(RunResult, Vec<f64>, Seaway, f64), crate::models::ModelError> {
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let (seaway, _, period) = self.tailored_seaway(index, k, r, place)?;
        let out = self.run_in(&cond, &seaway, &self.settings, record, place.depth)?;
        let eta = self.wave_met(&out, &seaway);
        Ok((out, eta, seaway, period))
    }

    /// The seaway of realisation `r` of a tailored condition, with cos μ and T_s.
    fn tailored_seaway(
        &self,
        index: u64,
        k: &Cond,
        r: u64,
        place: &Place,
    ) -> Result<(Seaway, f64, f64), crate::models::ModelError> {
        let Some((alpha, t0)) = k.design else {
            return Err(crate::models::ModelError::new(
                crate::models::Quantity::WaveRecord,
                "a tailored run needs a design crest",
            ));
        };
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let v = k.speed_kn * 1852.0 / 3600.0;
        let sea = SeaState::from_tp(k.hs, k.tp, self.shape)?;
        let band = (self.band.0 * sea.omega_p(), self.band.1 * sea.omega_p());
        let period = self.sequence_period();
        let mut seaway = Seaway::periodic(
            &sea,
            band,
            period,
            v,
            cond.cos_mu,
            place.depth,
            (self.seed, index, r),
        )?;
        seaway.constrain_crest(alpha, t0)?;
        Ok((seaway, cond.cos_mu, period))
    }

    /// The wave at midship at every recorded step of a run: the wave the ship meets, without
    /// the ramp (as in a deterministic run; the ramp scales the excitation, not the sea).
    fn wave_met(&self, out: &RunResult, seaway: &Seaway) -> Vec<f64> {
        out.series.iter().map(|s| seaway.elevation(s.t)).collect()
    }

    /// The period T_s of a tailored sequence: t_r + D_s rounded up to whole time steps, s.
    pub fn sequence_period(&self) -> f64 {
        let dt = self.settings.dt;
        ((self.settings.ramp_s + self.settings.duration_s) / dt - 1e-9).ceil() * dt
    }

    /// The ramp t_r, s.
    pub fn ramp_s(&self) -> f64 {
        self.settings.ramp_s
    }

    /// One run in a given seaway. With `depth`, the components' wave numbers are those of
    /// finite depth, and the slope moment takes both its slope and its length average at
    /// that k ([`Ship::roll_moment_at`]; docs/models/wave_train.md §2).
    fn run_in(
        &self,
        cond: &Condition,
        seaway: &Seaway,
        settings: &RunSettings,
        record: Option<u64>,
        depth: Option<f64>,
    ) -> Result<RunResult, crate::models::ModelError> {
        if self.hull.is_some() && !matches!(self.model.righting.wave(), WaveGz::Table(_)) {
            return Err(crate::models::ModelError::new(
                crate::models::Quantity::Hull,
                "the hull's GZ table was not built before the run (Simulator::with_hull_table)",
            ));
        }
        let length = self.ship.particulars().lpp;
        let forcing = Forcing::new(seaway, length, cond.cos_mu, |x| match depth {
            Some(_) => self.ship.roll_moment_at(cond, x.omega, x.k),
            None => self.ship.rao_parts(cond, x.omega).roll_moment,
        });
        simulate(&self.model, &forcing, settings, record)
    }

    /// The deterministic run in a registered train (docs/models/wave_train.md §3): the ship
    /// with midship at `x0` at t = 0 moving at the speed and heading of `k` through the train
    /// registered at `x_p`, over the record [0, T] (the ramp, then T − t_r); the time series
    /// every `every` steps with the wave at midship and at the probe (both without the ramp).
    ///
    /// # Errors
    /// A record not longer than the ramp; a condition the models refuse.
    pub fn run_train(
        &self,
        det: &Deterministic,
        place: &Place,
        train: &WaveTrain,
        k: &Cond,
        every: u64,
    ) -> Result<(RunResult, Vec<f64>, Vec<f64>), crate::models::ModelError> {
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let v = k.speed_kn * 1852.0 / 3600.0;
        let t = train.period;
        if t <= self.settings.ramp_s + self.settings.dt {
            return Err(crate::models::ModelError::new(
                crate::models::Quantity::WaveRecord,
                format!(
                    "the wave train lasts {t} s, not longer than the ramp of {} s",
                    self.settings.ramp_s
                ),
            ));
        }
        let seaway = Seaway::from_train(train, place.ship_start_x, place.probe_x, v, cond.cos_mu);
        // from a measured state: no ramp, the whole record
        let settings = match det.measured.as_slice() {
            [(t0, p0), (t1, p1), ..] => RunSettings {
                ramp_s: 0.0,
                duration_s: t,
                initial_roll_rad: interpolate(&det.measured, 0.0),
                initial_rate_rad_s: (p1 - p0) / (t1 - t0),
                ..self.settings
            },
            _ => RunSettings {
                duration_s: t - self.settings.ramp_s,
                ..self.settings
            },
        };
        let out = self.run_in(&cond, &seaway, &settings, Some(every), place.depth)?;
        let mid: Vec<f64> = out
            .series
            .iter()
            // from the components the roll equation is driven by
            .map(|s| train.mean + seaway.elevation(s.t))
            .collect();
        let probe: Vec<f64> = out
            .series
            .iter()
            .map(|s| train.at_point(place.probe_x, place.probe_x, s.t))
            .collect();
        Ok((out, mid, probe))
    }

    /// The hull, if the righting arm comes from one.
    pub fn hull(&self) -> Option<&HullSim> {
        self.hull.as_ref()
    }

    /// With a hull, the simulator whose righting arm is the hull's GZ table for ζ_ref (m),
    /// and the table (docs/models/roll_sim.md §3); `None` for a typed curve (the simulator
    /// is ready as it is).
    ///
    /// # Errors
    /// A balance that fails while the table is made.
    pub fn with_hull_table(
        &self,
        zeta_ref: f64,
    ) -> Result<Option<(Simulator, HullTable)>, crate::models::ModelError> {
        let Some(h) = &self.hull else {
            return Ok(None);
        };
        let t = hull::gz_table(&h.condition, &h.spec, zeta_ref)?;
        let mut sim = self.clone();
        sim.model.righting = Righting::from_table(t.table.clone(), self.model.righting.gm())?;
        sim.gz_table = t
            .calm
            .iter()
            .map(|r| [r.heel_deg, r.gz, r.gz, r.gz])
            .collect();
        Ok(Some((sim, t)))
    }

    /// The reference effective wave ζ_ref of the hull's table for a set of conditions
    /// (docs/models/roll_sim.md §3): at least 0.5 m, the largest of 4 σ_ζeff of every irregular
    /// condition and |F| H/2 of every regular one; the caller adds the largest |ζ_eff(t)| of a
    /// deterministic or tailored train.
    ///
    /// # Errors
    /// A condition the models refuse.
    pub fn zeta_ref(&self, conditions: &[Cond]) -> Result<f64, crate::models::ModelError> {
        let l = self.ship.particulars().lpp;
        let mut z = 0.5f64;
        for k in conditions {
            let cond = Condition::new(k.speed_kn, k.heading_deg)?;
            let v = match k.seaway {
                SeawayKind::Regular => {
                    let omega = 2.0 * PI / k.tp;
                    grim_factor(omega * omega / G * l * cond.cos_mu / 2.0).abs() * k.hs / 2.0
                }
                SeawayKind::Irregular => {
                    let sea = SeaState::from_tp(k.hs, k.tp, self.shape)?;
                    let band = (self.band.0 * sea.omega_p(), self.band.1 * sea.omega_p());
                    4.0 * effective_wave_sigma(&sea, band, 401, l, cond.cos_mu)?
                }
            };
            z = z.max(v);
        }
        Ok(z)
    }

    /// The largest |ζ_eff(t)| over a run of the seaway met at `cond`, s from 0 to the end.
    fn zeta_extreme(&self, seaway: &Seaway, cos_mu: f64, settings: &RunSettings) -> f64 {
        let forcing = Forcing::new(seaway, self.ship.particulars().lpp, cos_mu, |_| {
            num_complex::Complex64::new(0.0, 0.0)
        });
        let steps = ((settings.ramp_s + settings.duration_s) / settings.dt).ceil() as u64;
        effective_wave_extreme(&forcing, settings.dt, steps)
    }

    /// The largest |ζ_eff(t)| of the tailored realisations of `k` (its index `c`) met from
    /// `place`.
    ///
    /// # Errors
    /// A condition the models refuse.
    pub fn tailored_zeta_extreme(
        &self,
        c: u64,
        k: &Cond,
        place: &Place,
    ) -> Result<f64, crate::models::ModelError> {
        let mut z = 0.0f64;
        for r in 0..k.realisations {
            let (seaway, cos_mu, _) = self.tailored_seaway(c, k, r, place)?;
            z = z.max(self.zeta_extreme(&seaway, cos_mu, &self.settings));
        }
        Ok(z)
    }

    /// The largest |ζ_eff(t)| of the deterministic run in a registered train (as
    /// [`Simulator::run_train`] meets it).
    ///
    /// # Errors
    /// A condition the models refuse.
    pub fn train_zeta_extreme(
        &self,
        place: &Place,
        train: &WaveTrain,
        k: &Cond,
    ) -> Result<f64, crate::models::ModelError> {
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let v = k.speed_kn * 1852.0 / 3600.0;
        let seaway = Seaway::from_train(train, place.ship_start_x, place.probe_x, v, cond.cos_mu);
        let settings = RunSettings {
            ramp_s: 0.0,
            duration_s: train.period,
            ..self.settings
        };
        Ok(self.zeta_extreme(&seaway, cond.cos_mu, &settings))
    }

    /// The linear damping ratio ζ_r.
    pub fn zeta(&self) -> f64 {
        self.model.zeta()
    }

    /// The simulated duration after the ramp, s.
    pub fn duration_s(&self) -> f64 {
        self.settings.duration_s
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.settings.dt
    }

    /// The natural roll period T_N, s.
    pub fn roll_period(&self) -> f64 {
        self.ship.roll_period()
    }

    /// The ship's calm-water GZ table (heel deg, GZ m, crest, trough) and whether it has the
    /// crest and trough columns.
    pub fn gz_table(&self) -> (&[[f64; 4]], bool) {
        (&self.gz_table, self.curves)
    }
}

/// A registered wave train and where it was registered (docs/models/wave_train.md).
#[derive(Debug, Clone)]
pub struct Deterministic {
    /// The record η_n at the probe, m.
    pub eta: Vec<f64>,
    /// Its time step, s.
    pub dt: f64,
    /// The highest frequency kept (None: 99.9 % of the variance), rad/s.
    pub omega_max: Option<f64>,
    /// Where the record came from (the sheet, or the `--waves` file), for messages.
    pub source: String,
    /// A measured roll series (time s, roll rad), ascending.
    pub measured: Vec<(f64, f64)>,
}

/// The typed input.
pub struct Input {
    sim: Simulator,
    conditions: Vec<Cond>,
    series: (usize, u64, u64),
    vertical_prismatic: f64,
    deterministic: Option<Deterministic>,
    place: Place,
}

/// The models' output.
pub struct Output {
    zeta: f64,
    roll_period: f64,
    /// (condition, realisation, result), in that order.
    runs: Vec<(usize, u64, RunResult)>,
    /// Per condition: RMS of the linearised equation and of the slope model, rad.
    linear: Vec<Option<(f64, f64)>>,
    gz: GzCriteria,
    series: Vec<Sample>,
    series_eta: Vec<f64>,
    /// A deterministic run: the wave at the probe beside the time series (else empty).
    series_probe: Vec<f64>,
    /// The conditions as run (a deterministic run: the train's Hs and peak period).
    conditions: Vec<Cond>,
    /// A measured series beside the time series (else empty), deg.
    series_measured: Vec<f64>,
    /// The comparison with a measured series.
    comparison: Option<Comparison>,
    /// A tailored series condition: its train at the probe, one sample per time step (else
    /// empty), m.
    wave_maker: Vec<f64>,
    /// With a hull: its GZ table.
    hull: Option<HullTable>,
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

/// The stability criteria of the calm-water GZ curve (docs/WORKBOOKS.md §6).
#[derive(Debug, Clone, PartialEq)]
pub struct GzCriteria {
    /// GZ_max, m.
    pub max: f64,
    /// The heel of GZ_max, deg.
    pub max_angle: f64,
    /// The angle of vanishing stability, deg (`None`: beyond the table).
    pub vanishing: Option<f64>,
    /// Area to 30°, m·rad (`None`: the table ends before).
    pub area_30: Option<f64>,
    /// Area to 40°, m·rad.
    pub area_40: Option<f64>,
    /// Area under the positive GZ, m·rad (`None`: the table ends before GZ vanishes).
    pub area_positive: Option<f64>,
    /// The required area A_req, m·rad.
    pub area_required: f64,
    /// GZ positive up to at least 90° (`None`: not known from the table).
    pub positive_to_90: Option<bool>,
}

/// The criteria of a calm-water curve (heel in rad) for C_VP: the areas by the rule of the
/// stability criteria ([`crate::models::stability::area`]) on 0.1° steps of the curve.
///
/// # Formula
/// ```text
/// A_req = 1.00 m·rad (C_VP ≤ 0.55), 0.67 (C_VP ≥ 0.70), linear between
/// ```
pub fn gz_criteria(calm: &Pchip, c_vp: f64) -> GzCriteria {
    let end = calm.last_x();
    let step = 0.1f64.to_radians();
    let n = (end / step).floor() as usize;
    let xs: Vec<f64> = (0..=n)
        .map(|i| i as f64 * step)
        .chain((n as f64 * step < end).then_some(end))
        .collect();
    let ys: Vec<f64> = xs.iter().map(|x| calm.eval(*x)).collect();
    let (mut max, mut max_angle) = (f64::NEG_INFINITY, 0.0);
    for (x, y) in xs.iter().zip(&ys) {
        if *y > max {
            max = *y;
            max_angle = x.to_degrees();
        }
    }
    // the first sign change to ≤ 0 after the start
    let vanishing = xs
        .windows(2)
        .zip(ys.windows(2))
        .skip(1)
        .find(|(_, y)| y[0] > 0.0 && y[1] <= 0.0)
        .map(|(x, y)| (x[0] + (x[1] - x[0]) * y[0] / (y[0] - y[1])).to_degrees());
    // the areas by the rule of the stability criteria (docs/models/stability.md §1) on the
    // fine grid's points from the curve's PCHIP, the limits inserted
    let mut points: Vec<(f64, f64)> = xs.iter().copied().zip(ys.iter().copied()).collect();
    for limit in [30f64.to_radians(), 40f64.to_radians()]
        .into_iter()
        .chain(vanishing.map(f64::to_radians))
    {
        if limit <= end + 1e-12 && points.iter().all(|p| (p.0 - limit).abs() > 1e-12) {
            let i = points.partition_point(|p| p.0 < limit);
            points.insert(i, (limit, calm.eval(limit)));
        }
    }
    let area_to = |to_deg: f64| -> Option<f64> {
        let to = to_deg.to_radians();
        (to <= end + 1e-12).then(|| crate::models::stability::area(&points, 0.0, to))
    };
    let area_required = if c_vp <= 0.55 {
        1.0
    } else if c_vp >= 0.70 {
        0.67
    } else {
        1.0 + (0.67 - 1.0) * (c_vp - 0.55) / 0.15
    };
    let positive_to_90 = match vanishing {
        Some(v) => Some(v >= 90.0),
        None if end >= 90f64.to_radians() - 1e-12 => Some(true),
        None => None,
    };
    GzCriteria {
        max,
        max_angle,
        area_30: area_to(30.0),
        area_40: area_to(40.0),
        area_positive: vanishing.and_then(area_to),
        vanishing,
        area_required,
        positive_to_90,
    }
}

/// Reads the GZ curve: ascending heels from 0, GZ 0 there, reaching the stop angle; crest
/// and trough columns together or not at all.
fn read_gz(ctx: &ReadCtx<'_>, stop_deg: f64) -> Result<(Vec<[f64; 4]>, bool), Vec<Problem>> {
    let sheet = "GZ curve";
    let mut rows = Vec::new();
    let mut problems = Vec::new();
    let mut with_waves: Option<bool> = None;
    for r in ctx.list(sheet) {
        let heel = r.need(&gz::HEEL_DEG, sheet);
        let calm = r.need(&gz::GZ_CALM_M, sheet);
        let (crest, trough) = (r.num(&gz::GZ_CREST_M), r.num(&gz::GZ_TROUGH_M));
        let has = crest.is_some() || trough.is_some();
        if crest.is_some() != trough.is_some() {
            let missing = if crest.is_none() {
                &gz::GZ_CREST_M
            } else {
                &gz::GZ_TROUGH_M
            };
            problems.push(r.at(
                missing,
                sheet,
                "gz_crest_m and gz_trough_m go together: give both or neither",
            ));
        }
        match with_waves {
            None => with_waves = Some(has),
            Some(w) if w != has => problems.push(r.at(
                &gz::GZ_CREST_M,
                sheet,
                "every row must give the crest and trough values, or none",
            )),
            _ => {}
        }
        match (heel, calm) {
            (Ok(h), Ok(c)) => rows.push(([h, c, crest.unwrap_or(0.0), trough.unwrap_or(0.0)], r)),
            (h, c) => problems.extend(h.err().into_iter().chain(c.err())),
        }
    }
    if rows.len() < 2 {
        problems.push(Problem::sheet(
            sheet,
            "the GZ curve needs at least two rows (heel 0 and more)",
        ));
    }
    if let Some((first, r)) = rows.first() {
        if first[0] != 0.0 {
            problems.push(r.at(
                &gz::HEEL_DEG,
                sheet,
                format!("the GZ curve must start at heel 0°, found {}", first[0]),
            ));
        } else {
            for (j, key) in [
                (1, &gz::GZ_CALM_M),
                (2, &gz::GZ_CREST_M),
                (3, &gz::GZ_TROUGH_M),
            ] {
                if first[j] != 0.0 && (j == 1 || with_waves == Some(true)) {
                    problems.push(r.at(
                        key,
                        sheet,
                        format!("GZ at heel 0° must be 0, found {}", first[j]),
                    ));
                }
            }
        }
    }
    for w in rows.windows(2) {
        if w[1].0[0] <= w[0].0[0] {
            problems.push(w[1].1.at(
                &gz::HEEL_DEG,
                sheet,
                format!("heels must ascend: {} follows {}", w[1].0[0], w[0].0[0]),
            ));
        }
    }
    if let Some((last, r)) = rows.last() {
        if last[0] < stop_deg {
            problems.push(r.at(
                &gz::HEEL_DEG,
                sheet,
                format!(
                    "the GZ curve ends at {}°; it must reach the stop angle {stop_deg}°",
                    last[0]
                ),
            ));
        }
    }
    ok_unless(
        problems,
        (
            rows.into_iter().map(|(v, _)| v).collect(),
            with_waves == Some(true),
        ),
    )
}

/// An integer parameter (≥ 0).
///
/// # Errors
/// A value that is not a whole number, at its cell.
pub(crate) fn integer(ctx: &ReadCtx<'_>, key: &Param) -> Result<u64, Vec<Problem>> {
    let x = ctx.num(key)?;
    if x.fract() != 0.0 || x < 0.0 {
        return Err(vec![ctx.at(
            key,
            format!("'{}' must be a whole number, found {x}", key.key),
        )]);
    }
    Ok(x as u64)
}

/// Reads the ship, the seaway settings, the GZ curve and the roll equation of a simulation
/// (docs/WORKBOOKS.md §6): everything but the conditions. The caller gives the risk threshold,
/// the stop angle and the duration, whose keys differ between the kinds.
///
/// # Errors
/// Every problem of those keys and of the `GZ curve` sheet, located.
pub fn read_simulator(
    ctx: &mut ReadCtx<'_>,
    sheet: &str,
    capsize: f64,
    stop: f64,
    duration_s: f64,
) -> Result<Simulator, Vec<Problem>> {
    // the excitation is the effective-slope moment of a long-crested sea; heave, pitch and
    // the horizontal accelerations are not computed: the ship keys of those are not on the
    // sheet, and the closed form gets fixed values for them
    for (key, value) in [
        (&key::ROLL_MODEL, Val::Word("slope")),
        (&key::SMITH_FACTOR, Val::Word("full")),
        (&key::SPREADING, Val::Word("long-crested")),
        (&key::PITCH_DAMPING_OFF, Val::Num(0.0)),
        (&key::PITCH_DAMPING_ON, Val::Num(0.0)),
        (&key::INCLUDE_GRAVITY, Val::Bool(false)),
    ] {
        ctx.params.set(key, value, Origin::Default);
    }
    let hull_sim = if hull::given(ctx) {
        Some(read_hull_sim(ctx, stop)?)
    } else {
        refuse_hull_keys(ctx)?;
        None
    };
    let ship = read_ship(ctx, sheet)?;
    let t_n = ship.roll_period();
    let mut problems = Vec::new();
    let dt = match ctx.params.num(&key::TIME_STEP_S) {
        Some(dt) if dt > t_n / 20.0 => {
            problems.push(ctx.at(
                &key::TIME_STEP_S,
                format!("the time step {dt} s is above T_N/20 = {:.3} s", t_n / 20.0),
            ));
            dt
        }
        Some(dt) if dt < t_n / 10_000.0 => {
            problems.push(ctx.at(
                &key::TIME_STEP_S,
                format!(
                    "the time step {dt} s is below T_N/10 000 = {:.3e} s: nothing gains from it, and the run would not end",
                    t_n / 10_000.0
                ),
            ));
            dt
        }
        Some(dt) => dt,
        None => (t_n / 100.0).min(0.05),
    };
    let (lo, hi) = (
        ctx.num(&key::OMEGA_LOW_FACTOR)?,
        ctx.num(&key::OMEGA_HIGH_FACTOR)?,
    );
    if hi <= lo {
        problems.push(ctx.at(
            &key::OMEGA_HIGH_FACTOR,
            format!("omega_high_factor {hi} must exceed omega_low_factor {lo}"),
        ));
    }
    let components = integer(ctx, &key::WAVE_COMPONENTS)?;
    let seed = integer(ctx, &key::RANDOM_SEED)?;
    let gm = ship.particulars().gm;
    let (righting, table, curves) = match &hull_sim {
        Some(_) => {
            refuse_typed_gz(ctx, &mut problems);
            if !problems.is_empty() {
                return Err(problems);
            }
            // replaced by the hull's table before a run (Simulator::with_hull_table); GM
            // alone sets the inertia
            let r = Righting::linear(gm, stop.to_radians(), WaveGz::None, 1.0)
                .map_err(|e| vec![ctx.model(&e)])?;
            (r, Vec::new(), false)
        }
        None => {
            let (r, table, curves) = typed_righting(ctx, stop, gm, &mut problems)?;
            if !problems.is_empty() {
                return Err(problems);
            }
            (r, table, curves)
        }
    };
    let hull_sim = hull_sim.map(|mut h| {
        h.spec.seed = seed;
        h.spec.clip = ctx.params.num(&key::GZ_WAVE_CLIP).unwrap_or(1.5);
        h
    });
    // ζ_r = μ_r + ζ_hyd(ω_N): the hydrodynamic part at ω_e = ω_N (zero speed, beam seas)
    let beam = Condition::new(0.0, 90.0).map_err(|e| vec![ctx.model(&e)])?;
    let zeta_hyd = ship.rao_parts(&beam, 2.0 * PI / t_n).roll_hydro_damping / ship.b44_crit();
    let zeta = ship.particulars().roll_added_damping + zeta_hyd;
    let model = RollModel::new(
        ship.displacement_kg() * G,
        t_n,
        zeta,
        ctx.num(&key::ROLL_DAMPING_QUADRATIC)?,
        righting,
    )
    .map_err(|e| vec![ctx.model(&e)])?;
    let ramp_s = ramp_length(t_n, zeta, &mut ctx.notes);
    let settings = RunSettings {
        dt,
        ramp_s,
        duration_s,
        initial_roll_rad: ctx.num(&key::INITIAL_ROLL_DEG)?.to_radians(),
        initial_rate_rad_s: 0.0,
        capsize_rad: capsize.to_radians(),
        stop_rad: stop.to_radians(),
        reseed: 2000,
    };
    ctx.notes.log.push("the roll simulation covers roll resonance, parametric roll and loss of stability on a wave crest; it does not model surge, surf-riding, broaching, sway-roll coupling or wind (docs/models/roll_sim.md §6) [E]".into());
    let shape = SpectrumShape::new(ctx.num(&key::GAMMA)?)
        .map_err(|e| vec![ctx.at(&key::GAMMA, e.message)])?;
    Ok(Simulator {
        ship,
        model,
        shape,
        components: components as usize,
        band: (lo, hi),
        seed,
        settings,
        gz_table: table,
        curves,
        hull: hull_sim,
    })
}

/// The typed righting arm, its table as read (heel, calm, crest, trough) and whether it has
/// crest and trough curves.
type TypedGz = (Righting, Vec<[f64; 4]>, bool);

/// The typed righting arm: the `GZ curve` sheet and how it varies in waves, the initial slope
/// warned against GM.
fn typed_righting(
    ctx: &mut ReadCtx<'_>,
    stop: f64,
    gm: f64,
    problems: &mut Vec<Problem>,
) -> Result<TypedGz, Vec<Problem>> {
    if ctx.book.sheet("GZ curve").is_none() && ctx.list("GZ curve").is_empty() {
        problems.push(Problem::sheet(
            "GZ curve",
            "the sheet 'GZ curve' is missing: give the righting arm there, or the hull's offsets (sheet 'Hull offsets' or --hull)",
        ));
        return Err(std::mem::take(problems));
    }
    let (table, curves) = match read_gz(ctx, stop) {
        Ok(t) => t,
        Err(p) => {
            problems.extend(p);
            return Err(std::mem::take(problems));
        }
    };
    let amplitude = ctx.params.num(&key::GZ_WAVE_AMPLITUDE_M);
    let calm = gz_column(&table, 1)?;
    let wave = read_wave_gz(ctx, &table, curves, problems)?;
    // the initial slope of the curve against GM
    let slope = table.get(1).map(|r| r[1] / r[0].to_radians());
    if let Some(s) = slope.filter(|s| (s / gm - 1.0).abs() > 0.1) {
        let message = format!("the initial slope gz(φ_1)/φ_1 = {s:.3} m/rad differs from GM = {gm} m by more than 10 % (the inertia, the linearised RMS and T_N use GM)");
        // named at the cell of the first heel above 0
        let at = ctx.list("GZ curve").get(1).map_or_else(
            || format!("GZ curve: {message}"),
            |r| {
                r.at(&gz::GZ_CALM_M, "GZ curve", message.clone())
                    .to_string()
            },
        );
        ctx.notes.warnings.push(at);
    }
    if !problems.is_empty() {
        return Err(std::mem::take(problems));
    }
    let righting = Righting::new(
        calm,
        wave,
        gm,
        amplitude.unwrap_or(1.0),
        ctx.num(&key::GZ_WAVE_CLIP)?,
    )
    .map_err(|e| vec![ctx.model(&e)])?;
    Ok((righting, table, curves))
}

/// The keys that are read with a hull only.
const HULL_ONLY: [&Param; 7] = [
    &key::LCG_M,
    &key::FREE_SURFACE_M,
    &key::TRIM_MODE,
    &key::WATER_DENSITY_T_M3,
    &key::GZ_TABLE_LEVELS,
    &key::GZ_TABLE_STEP_DEG,
    &key::GZ_WAVE_VARIATION,
];

/// Without a hull: a hull-only key typed in is a problem naming the offsets; the defaults of
/// the others are dropped (echoed as not used); the ship keys the hull would give are
/// required.
/// The largest work of a run, component-steps (realisations × RK4 steps × wave components),
/// checked before any simulation: about half an hour on two cores at the measured 1.2·10⁹
/// component-steps per second.
pub const MAX_SIM_WORK: f64 = 2e12;

/// The longest ramp, s: a ship whose linear damping needs longer to forget its start is
/// warned about instead.
pub const MAX_RAMP_S: f64 = 3600.0;

/// The ramp t_r = max(3 T_N, 60 s, 3/(ζ_r ω_N)), s: three natural periods, at least a minute,
/// and three decay times of the linear damping (a start-up transient falls to e⁻³ = 5 %
/// before the statistics window opens); at most [`MAX_RAMP_S`], with a warning. The Log
/// gives its length and which term set it.
fn ramp_length(t_n: f64, zeta: f64, notes: &mut Notes) -> f64 {
    let decay = 3.0 * t_n / (2.0 * PI * zeta);
    let base = (3.0 * t_n).max(60.0);
    let (ramp, why) = if decay > base {
        (
            decay,
            "3/(ζ_r ω_N), three decay times of the linear damping",
        )
    } else if 3.0 * t_n >= 60.0 {
        (base, "3 T_N")
    } else {
        (base, "the 60 s minimum")
    };
    if ramp > MAX_RAMP_S {
        notes.warnings.push(format!(
            "the linear roll damping ζ_r = {zeta:.4} needs a ramp of {ramp:.0} s (3/(ζ_r ω_N)) for the start-up transient to die out; the ramp is held at {MAX_RAMP_S:.0} s, and the first part of the window may still carry the transient: give more roll_added_damping_off if the ship has it"
        ));
        return MAX_RAMP_S;
    }
    notes.log.push(format!(
        "the ramp lasts t_r = {ramp:.1} s = max(3 T_N, 60 s, 3/(ζ_r ω_N)), set by {why} (T_N {t_n} s, ζ_r {zeta:.4}); statistics from t_r on"
    ));
    ramp
}

fn refuse_hull_keys(ctx: &mut ReadCtx<'_>) -> Result<(), Vec<Problem>> {
    let mut problems = Vec::new();
    for k in HULL_GIVES {
        if ctx.params.num(k).is_none() {
            let blank = ctx.params.blank.iter().any(|b| b == k.key);
            let what = if blank {
                format!("the required key '{}' has no value", k.key)
            } else {
                format!("the required key '{}' ({}) is missing", k.key, k.label)
            };
            problems.push(ctx.at(
                k,
                format!(
                    "{what}; enter {}, or give the hull's offsets (sheet '{HULL_SHEET}' or --hull)",
                    sheet_spec::expectation(&k.ty, k.unit)
                ),
            ));
        }
    }
    for k in HULL_ONLY {
        if matches!(ctx.params.origin(k), Some(Origin::Cell(..))) {
            problems.push(ctx.at(
                k,
                format!(
                    "'{}' is read with a hull only (sheet '{HULL_SHEET}' or --hull): give the hull's offsets, or leave it blank",
                    k.key
                ),
            ));
        } else {
            ctx.params.remove(k);
        }
    }
    ok_unless(problems, ())
}

/// With a hull: the typed righting arm is a problem — rows on `GZ curve`, and the keys of GZ
/// in waves.
fn refuse_typed_gz(ctx: &ReadCtx<'_>, problems: &mut Vec<Problem>) {
    let hull_source = ctx.list_source(HULL_SHEET);
    if let Some(r) = ctx.list("GZ curve").first() {
        problems.push(r.at(
            &gz::HEEL_DEG,
            "GZ curve",
            format!(
                "the GZ curve has rows and the hull is given ({hull_source}): with a hull GZ comes from the hull alone; delete the rows of 'GZ curve' or the hull"
            ),
        ));
    }
    for k in [
        &key::GZ_WAVE_AMPLITUDE_M,
        &key::GM_CREST_M,
        &key::GM_TROUGH_M,
    ] {
        if matches!(ctx.params.origin(k), Some(Origin::Cell(..))) {
            problems.push(ctx.at(
                k,
                format!(
                    "'{}' with a hull ({hull_source}): GZ in waves comes from the hull's table; leave it blank",
                    k.key
                ),
            ));
        }
    }
}

/// The hull of a simulation (docs/models/roll_sim.md §3): the offsets and the loading
/// condition, the ship block's draught, breadth, C_WP and GM from the hull (a value typed in
/// more than 2 % off is a problem naming both), and the table keys.
///
/// # Errors
/// Every problem of the offsets and keys, located; a GM_eff that is not positive.
fn read_hull_sim(ctx: &mut ReadCtx<'_>, stop: f64) -> Result<HullSim, Vec<Problem>> {
    let mut problems = Vec::new();
    if ctx.params.num(&key::DISPLACEMENT_T).is_none() {
        problems.push(ctx.at(
            &key::DISPLACEMENT_T,
            "with a hull 'displacement_t' is required: the loading condition the hull floats at",
        ));
    }
    if matches!(
        ctx.params.origin(&key::BLOCK_COEFFICIENT),
        Some(Origin::Cell(..))
    ) {
        problems.push(ctx.at(
            &key::BLOCK_COEFFICIENT,
            "'block_coefficient' with a hull: C_B follows from displacement_t and the hull's draught and breadth; leave block_coefficient blank",
        ));
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let h = hull::read(ctx, &key::LPP_M)?;
    let loading = hull::loading(ctx, &h, [&key::DISPLACEMENT_T, &key::KG_M, &key::LCG_M])?;
    let located = |ctx: &ReadCtx<'_>, e: &crate::models::ModelError| {
        use crate::models::Quantity as Q;
        let k = match e.quantity {
            Q::Displacement => Some(&key::DISPLACEMENT_T),
            Q::Kg => Some(&key::KG_M),
            Q::Lcg => Some(&key::LCG_M),
            Q::FreeSurface => Some(&key::FREE_SURFACE_M),
            _ => None,
        };
        match k {
            Some(k) => ctx.at(k, format!("'{}' {}", k.key, e.message)),
            None => Problem::sheet(&h.source, e.message.clone()),
        }
    };
    let c = HydroCondition::new(h.afloat.clone(), loading).map_err(|e| vec![located(ctx, &e)])?;
    let (up, level) = hull::upright(&c).map_err(|e| vec![located(ctx, &e)])?;
    if up.gm <= 0.0 {
        return Err(vec![ctx.at(
            &key::KG_M,
            format!(
                "the hull's GM_eff = KM − KG − FSC = {:.4} m at displacement_t {} t is not positive: the roll equation needs GM > 0 (the stability kind reports such a condition)",
                up.gm, loading.displacement
            ),
        )]);
    }
    hull::from_hull(
        ctx,
        &key::DRAUGHT_M,
        "upright draught d",
        up.draught,
        &mut problems,
    );
    hull::from_hull(
        ctx,
        &key::BREADTH_M,
        "waterline breadth B",
        up.breadth,
        &mut problems,
    );
    hull::from_hull(
        ctx,
        &key::WATERPLANE_COEFFICIENT,
        "waterplane coefficient C_WP",
        up.cwp,
        &mut problems,
    );
    hull::from_hull(ctx, &key::GM_M, "GM_eff", up.gm, &mut problems);
    if ctx.params.num(&key::LCG_M).is_none() {
        ctx.params.set(
            &key::LCG_M,
            Val::Num(c.lcg),
            Origin::Derived("from the hull: the LCB at Δ, level keel"),
        );
    }
    let levels = ctx.num(&key::GZ_TABLE_LEVELS)?;
    if levels.fract() != 0.0 || levels % 2.0 == 0.0 {
        problems.push(ctx.at(
            &key::GZ_TABLE_LEVELS,
            format!("'gz_table_levels' must be an odd whole number (so that calm water is a level), found {levels}"),
        ));
    }
    let spec = TableSpec {
        levels: levels as usize,
        step_deg: ctx.num(&key::GZ_TABLE_STEP_DEG)?,
        stop_deg: stop,
        variation: ctx.switch(&key::GZ_WAVE_VARIATION)?,
        clip: 1.5,
        seed: 0,
    };
    ok_unless(
        problems,
        HullSim {
            condition: c,
            level,
            spec,
        },
    )
}

/// One column of the GZ table (heel in rad) as a PCHIP curve; a bad column is a problem of
/// the `GZ curve` sheet.
fn gz_column(table: &[[f64; 4]], j: usize) -> Result<Pchip, Vec<Problem>> {
    Pchip::new(
        table.iter().map(|r| r[0].to_radians()).collect(),
        table.iter().map(|r| r[j]).collect(),
    )
    .map_err(|e| vec![Problem::sheet("GZ curve", e.message)])
}

/// How GZ varies in waves (docs/models/roll_sim.md §3): the crest and trough columns of the
/// table, or `gm_crest_m` and `gm_trough_m`, or not at all (a Log line); giving both, one of
/// the two keys, or either without `gz_wave_amplitude_m` is a problem at the key.
fn read_wave_gz(
    ctx: &mut ReadCtx<'_>,
    table: &[[f64; 4]],
    curves: bool,
    problems: &mut Vec<Problem>,
) -> Result<WaveGz, Vec<Problem>> {
    let amplitude = ctx.params.num(&key::GZ_WAVE_AMPLITUDE_M);
    let (gm_crest, gm_trough) = (
        ctx.params.num(&key::GM_CREST_M),
        ctx.params.num(&key::GM_TROUGH_M),
    );
    let pchip = |j: usize| gz_column(table, j);
    let wave = match (curves, gm_crest, gm_trough) {
        (true, None, None) => WaveGz::Curves {
            crest: pchip(2)?,
            trough: pchip(3)?,
        },
        (false, Some(c), Some(t)) => WaveGz::Gm {
            crest: c,
            trough: t,
        },
        (false, None, None) => {
            ctx.notes.log.push("the GZ curve has no crest and trough columns and gm_crest_m, gm_trough_m are blank: GZ does not vary in waves, so parametric roll and loss of stability on a crest are not modelled".into());
            WaveGz::None
        }
        (true, _, _) => {
            problems.push(ctx.at(
                &key::GM_CREST_M,
                "give the crest and trough GZ columns or gm_crest_m and gm_trough_m, not both",
            ));
            WaveGz::None
        }
        (false, _, _) => {
            problems.push(ctx.at(
                &key::GM_CREST_M,
                "gm_crest_m and gm_trough_m go together: give both or neither",
            ));
            WaveGz::None
        }
    };
    if !matches!(wave, WaveGz::None) && amplitude.is_none() {
        problems.push(ctx.at(
            &key::GZ_WAVE_AMPLITUDE_M,
            "the wave amplitude of the crest and trough GZ is needed with them",
        ));
    }
    Ok(wave)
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

/// Linear interpolation of an ascending series (held at its ends).
fn interpolate(s: &[(f64, f64)], t: f64) -> f64 {
    let i = s.partition_point(|p| p.0 <= t);
    match i {
        0 => s.first().map_or(0.0, |p| p.1),
        _ if i >= s.len() => s.last().map_or(0.0, |p| p.1),
        _ => {
            let (a, b) = (s[i - 1], s[i]);
            a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
        }
    }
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
fn gz_of(input: &Input, sim: &Simulator, notes: &mut Notes) -> GzCriteria {
    let gz = gz_criteria(sim.model.righting.calm(), input.vertical_prismatic);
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
    let (_, _, every) = input.series;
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
    let (out, mid, probe) = sim
        .run_train(det, &input.place, &train, &cond, every)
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

/// A row of the time series: the sample, the wave at midship, at the probe, the measured roll.
type Row4 = (Sample, f64, Option<f64>, Option<f64>);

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
        let mut conditions = Vec::new();
        let (mut log, mut warnings) = (Vec::new(), Vec::new());
        // a deterministic run takes the sea from its train: the first row's speed and heading
        // only
        let train = !ctx.list("Waves").is_empty();
        for r in ctx.list("Conditions") {
            let rows = RowsRead {
                train,
                default_realisations,
                window,
                depth: place.depth,
            };
            let row = read_condition(r, &rows, &mut problems, &mut log, &mut warnings);
            conditions.extend(row);
        }
        ctx.notes.log.extend(log);
        ctx.notes.warnings.extend(warnings);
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
        if deterministic.is_some() && conditions.iter().any(|c| c.design.is_some()) {
            ctx.notes.log.push("a deterministic run: the design crests of Conditions are not used (the wave train is the sea)".into());
        }
        if deterministic.is_some() && conditions.len() > 1 {
            ctx.notes.log.push(format!("a deterministic run: the speed and heading of the first Conditions row are used; its Hs, period and realisations and the other {} rows are not", conditions.len() - 1));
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
        // the work budget, before any simulation: a deterministic run is one run over its
        // record with at most half its samples as components; otherwise every realisation of
        // every condition
        let work = match &deterministic {
            Some(d) => {
                let n = d.eta.len() as f64;
                let components = (n / 2.0)
                    .floor()
                    .min(crate::models::wave_train::MAX_TRAIN_COMPONENTS as f64);
                (n * d.dt / dt).ceil() * components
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
        };
        sim.check_work(ctx, work, "the simulation")?;
        let series = (
            integer(ctx, &key::SERIES_CONDITION)? as usize,
            integer(ctx, &key::SERIES_REALISATION)?,
            match ctx.params.num(&key::SERIES_EVERY) {
                Some(x) => x.round().max(1.0) as u64,
                None => (0.5 / dt).round().max(1.0) as u64,
            },
        );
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
        let (sc, sr, every) = input.series;
        let sim = own.as_ref().unwrap_or(&input.sim);
        let run = |&(c, r): &(usize, u64)| {
            let record = (c + 1 == sc && r + 1 == sr).then_some(every);
            let k = &input.conditions[c];
            if k.design.is_some() {
                sim.run_tailored(c as u64, k, r, record, &input.place)
                    .map(|(out, eta, w, period)| (c, r, out, eta, record.map(|_| (w, period))))
            } else {
                sim.run(c as u64, k, r, record)
                    .map(|(out, eta)| (c, r, out, eta, None))
            }
        };
        for (c, k) in input.conditions.iter().enumerate() {
            tailored_log(input, c, k, notes).map_err(fail)?;
        }
        let progress = notes.progress.clone();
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
        }
    }

    fn template() -> Vec<SheetOut> {
        super::driver::default_template(SHEETS)
    }
}

/// The `condition_results` table: per condition its runs and the linearised RMS beside them.
fn condition_part(o: &Output) -> Part {
    let condition_rows: Vec<CondRow<'_>> = o
        .conditions
        .iter()
        .enumerate()
        .map(|(c, k)| {
            (
                *k,
                o.runs.iter().filter(|r| r.0 == c).map(|r| &r.2).collect(),
                o.linear[c],
            )
        })
        .collect();
    let cond_cols: Vec<Col<CondRow<'_>>> = vec![
        Col::new("speed_kn", |r| num(r.0.speed_kn)),
        Col::new("heading_deg", |r| num(r.0.heading_deg)),
        Col::new("hs_m", |r| num(r.0.hs)),
        Col::new("tp_s", |r| num(r.0.tp)),
        Col::new("realisations", |r| num(r.1.len() as f64)),
        Col::new("capsizes", |r| {
            num(r.1.iter().filter(|x| x.capsized).count() as f64)
        }),
        Col::new("roll_max_mean_deg", |r| {
            num(r.1.iter().map(|x| x.max_rad.to_degrees()).sum::<f64>() / r.1.len().max(1) as f64)
        }),
        Col::new("roll_max_largest_deg", |r| {
            num(r
                .1
                .iter()
                .map(|x| x.max_rad.to_degrees())
                .fold(0.0, f64::max))
        }),
        Col::new("roll_rms_deg", |r| {
            num(
                (r.1.iter().map(|x| x.rms_rad * x.rms_rad).sum::<f64>() / r.1.len().max(1) as f64)
                    .sqrt()
                    .to_degrees(),
            )
        }),
        Col::new("roll_rms_linear_deg", |r| {
            r.2.map_or(TCell::Blank, |x| num(x.0.to_degrees()))
        }),
        Col::new("roll_rms_slope_deg", |r| {
            r.2.map_or(TCell::Blank, |x| num(x.1.to_degrees()))
        }),
    ];
    Part::Table(
        table("condition_results", &cond_cols, condition_rows.iter()),
        Vec::new(),
    )
}

/// The `maxima` table: one row per realisation.
fn maxima_part(o: &Output) -> Part {
    let maxima_cols: Vec<Col<(usize, u64, RunResult)>> = vec![
        Col::new("condition", |r| num((r.0 + 1) as f64)),
        Col::new("realisation", |r| num((r.1 + 1) as f64)),
        Col::new("roll_max_deg", |r| num(r.2.max_rad.to_degrees())),
        Col::new("capsized", |r| TCell::Bool(r.2.capsized)),
        Col::new("capsize_time_s", |r| {
            r.2.capsize_time_s.map_or(TCell::Blank, num)
        }),
        Col::new("roll_rms_deg", |r| num(r.2.rms_rad.to_degrees())),
        Col::new("roll_cycles", |r| num(r.2.cycles as f64)),
    ];
    Part::Table(table("maxima", &maxima_cols, o.runs.iter()), Vec::new())
}

/// The condition of the time series, for chart titles.
fn series_note(input: &Input, o: &Output) -> String {
    let (sc, sr, _) = input.series;
    let deterministic = o
        .conditions
        .first()
        .filter(|_| input.deterministic.is_some());
    match deterministic {
        Some(k) => format!(
            "the registered wave train ({} kn, μ {}°, Hs {:.2} m, Tp {:.2} s)",
            k.speed_kn, k.heading_deg, k.hs, k.tp
        ),
        None => input
            .conditions
            .get(sc.saturating_sub(1))
            .map_or(String::new(), |k| {
                format!(
                    "condition {sc} ({} kn, μ {}°, {} {} m, {} {} s), realisation {sr}",
                    k.speed_kn,
                    k.heading_deg,
                    if k.seaway == SeawayKind::Regular {
                        "H"
                    } else {
                        "Hs"
                    },
                    k.hs,
                    if k.seaway == SeawayKind::Regular {
                        "T"
                    } else {
                        "Tp"
                    },
                    k.tp
                ) + &k.design.map_or(String::new(), |(a, t0)| {
                    format!(", design crest {a} m at {t0} s")
                })
            }),
    }
}

/// The `time_series` table with its charts: wave, effective wave and roll; with a measured
/// series also the comparison of the two rolls with the wave at midship.
fn series_part(o: &Output, series_note: &str, deterministic: bool) -> Part {
    let series: Vec<Row4> = o
        .series
        .iter()
        .copied()
        .zip(o.series_eta.iter().copied())
        .enumerate()
        .map(|(i, (s, e))| {
            (
                s,
                e,
                o.series_probe.get(i).copied(),
                o.series_measured.get(i).copied(),
            )
        })
        .collect();
    let mut series_cols: Vec<Col<Row4>> = vec![
        Col::new("time_s", |r| num(r.0.t)),
        Col::new("eta_mid_m", |r| num(r.1)),
        Col::new("zeta_eff_m", |r| num(r.0.zeta_eff)),
        Col::new("moment_mnm", |r| num(r.0.moment / 1e6)),
        Col::new("roll_deg", |r| num(r.0.phi.to_degrees())),
        Col::new("roll_rate_deg_s", |r| num(r.0.phi_dot.to_degrees())),
    ];
    if !o.series_probe.is_empty() {
        series_cols.insert(2, Col::new("eta_probe_m", |r| num(r.2)));
    }
    if !o.series_measured.is_empty() {
        series_cols.push(Col::new("roll_measured_deg", |r| num(r.3)));
    }
    let mut time_series = vec![
        ("wave at midship (m)".into(), "eta_mid_m"),
        ("effective wave (m)".into(), "zeta_eff_m"),
        ("roll (deg)".into(), "roll_deg"),
    ];
    if deterministic {
        time_series.insert(1, ("wave at the probe (m)".into(), "eta_probe_m"));
    }
    if !o.series_measured.is_empty() {
        time_series.push(("measured roll (deg)".into(), "roll_measured_deg"));
    }
    let time_chart = series_chart(
        format!("Wave, effective wave and roll, {series_note}"),
        "m, deg",
        time_series,
        1,
    );
    // with a measured series, the comparison on its own: the two rolls and the wave met
    let compare_chart = (!o.series_measured.is_empty()).then(|| {
        series_chart(
            format!("Simulated and measured roll with the wave at midship, {series_note}"),
            "roll (deg), wave (m)",
            vec![
                // the measurement first, the simulation drawn over it
                ("measured roll (deg)".into(), "roll_measured_deg"),
                ("simulated roll (deg)".into(), "roll_deg"),
                ("wave at midship (m)".into(), "eta_mid_m"),
            ],
            22,
        )
    });
    Part::Table(
        table("time_series", &series_cols, series.iter()),
        std::iter::once(time_chart).chain(compare_chart).collect(),
    )
}

/// A line chart of `time_series` columns against time, anchored at `row` beside the table.
fn series_chart(
    title: String,
    y_title: &str,
    series: Vec<(String, &'static str)>,
    row: u32,
) -> Chart {
    Chart {
        kind: ChartKind::Lines,
        title,
        x_title: "time (s)".into(),
        y_title: y_title.into(),
        x: "time_s",
        series,
        log_y: false,
        anchor: (row, 8),
    }
}

/// The `gz_curves` table with its chart (without crest and trough columns the three curves
/// are the calm-water one).
fn gz_part(input: &Input) -> Part {
    let gz_cols: Vec<Col<[f64; 4]>> = vec![
        Col::new("heel_deg", |r| num(r[0])),
        Col::new("gz_calm_m", |r| num(r[1])),
        Col::new("gz_crest_m", |r| num(r[2])),
        Col::new("gz_trough_m", |r| num(r[3])),
    ];
    let gz_chart = Chart {
        kind: ChartKind::Lines,
        title: "Righting arm GZ in calm water, on a crest and in a trough".into(),
        x_title: "heel (deg)".into(),
        y_title: "GZ (m)".into(),
        x: "heel_deg",
        series: vec![
            ("calm water".into(), "gz_calm_m"),
            ("crest amidships".into(), "gz_crest_m"),
            ("trough amidships".into(), "gz_trough_m"),
        ],
        log_y: false,
        anchor: (1, 6),
    };
    // without crest and trough columns the three curves are the calm-water one
    let gz_rows: Vec<[f64; 4]> = if input.sim.curves {
        input.sim.gz_table.clone()
    } else {
        input
            .sim
            .gz_table
            .iter()
            .map(|r| [r[0], r[1], r[1], r[1]])
            .collect()
    };
    Part::Table(table("gz_curves", &gz_cols, gz_rows.iter()), vec![gz_chart])
}

/// The `wave_maker_train` table of a tailored series condition: the train at the probe, one
/// sample per time step `dt`.
fn wave_maker_part(o: &Output, dt: f64) -> Part {
    let cols: Vec<Col<(f64, f64)>> = vec![
        Col::new("time_s", |r| num(r.0)),
        Col::new("eta_m", |r| num(r.1)),
    ];
    let rows: Vec<(f64, f64)> = (0..o.wave_maker.len())
        .map(|i| (i as f64 * dt, o.wave_maker[i]))
        .collect();
    Part::Table(table("wave_maker_train", &cols, rows.iter()), Vec::new())
}

/// The yes/no results and the Summary's criteria of the calm-water GZ curve.
fn gz_checks(o: &Output) -> (Vec<ResultEntry>, Vec<Check>) {
    let leading = vec![
        bool_entry(
            "gz_positive_to_90",
            "GZ positive up to at least 90°",
            o.gz.positive_to_90,
        ),
        bool_entry(
            "gz_area_ok",
            "area under the positive GZ at least A_req",
            o.gz.area_positive.map(|a| a >= o.gz.area_required),
        ),
    ];
    let mut checks = Vec::new();
    if let Some(p) = o.gz.positive_to_90 {
        checks.push(Check {
            what: "GZ positive to 90°".into(),
            limit: "vanishing angle ≥ 90°".into(),
            share: None,
            pass: p,
            governing: false,
            value: None,
            margin: None,
        });
    }
    if let Some(a) = o.gz.area_positive {
        checks.push(Check {
            what: "area under the positive GZ".into(),
            limit: format!("≥ {:.2} m·rad", o.gz.area_required),
            share: None,
            pass: a >= o.gz.area_required,
            governing: false,
            value: None,
            margin: None,
        });
    }
    (leading, checks)
}

/// A condition with its runs and its linearised and slope-model RMS (rad).
type CondRow<'a> = (Cond, Vec<&'a RunResult>, Option<(f64, f64)>);

/// A yes/no result outside the declared rows (`None` = not available).
fn bool_entry(key: &str, quantity: &str, value: Option<bool>) -> ResultEntry {
    let mut e = entry(
        key.into(),
        quantity.into(),
        "—",
        Fmt::Real,
        None,
        String::new(),
    );
    match value {
        Some(b) => e.value = Some(Scalar::Bool(b)),
        None => e.note = "the GZ curve ends before it is known".into(),
    }
    e
}

/// The examples' GZ values, for the docs and tests: heel (deg), calm, crest, trough (m).
pub fn template_gz() -> Vec<[f64; 4]> {
    GZ_EXAMPLES
        .iter()
        .map(|r| {
            let v = |x: &X| match x {
                X::Num(n) => *n,
                _ => 0.0,
            };
            [v(&r[0]), v(&r[1]), v(&r[2]), v(&r[3])]
        })
        .collect()
}

#[cfg(test)]
#[path = "tests/roll_simulation.rs"]
mod tests;
