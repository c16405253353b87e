//! The roll simulator that the roll-simulation kind and the capsize-risk study's simulated
//! maxima share (docs/WORKBOOKS.md §6–7, docs/models/roll_sim.md): its keys and sheets (the
//! ship, the seaway, the roll equation, the hull, the time step; the `GZ curve` list and the
//! optional `Hull offsets` sheet), the reader of all of them into a [`Simulator`], and the
//! runs — random, regular, tailored and in a registered wave train.

use crate::kinds::common::hull::{
    self, HullTable, TableSpec, HULL_SHEET, OFFSETS, OFFSETS_GUIDANCE,
};
use crate::kinds::common::ship::{read_ship, ship_rows_except, SHIP_ROWS};
use crate::kinds::driver::sheet_spec::{
    self, Bound, Content, Default as D, Example as X, List, Origin, Param, Row, SheetSpec, Ty, Val,
    ANY, NONNEG, POS,
};
use crate::kinds::driver::{Notes, ReadCtx};
use crate::models::cfe::{Condition, Ship};
use crate::models::hydrostatics::{Condition as HydroCondition, Particulars};
use crate::models::roll_sim::{
    effective_wave_extreme, effective_wave_sigma, grim_factor, simulate_until, Forcing, Pchip,
    Righting, RollModel, RunResult, RunSettings, Seaway, WaveGz,
};
use crate::models::wave_train::WaveTrain;
use crate::models::waves::{SeaState, SpectrumShape};
use crate::models::G;
use crate::workbook::problem::ok_unless;
use crate::workbook::Problem;
use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;

/// The input keys of the simulator set-up, each declared once (name, label, unit, type and
/// range, default, the template's example and note); both kinds read them through these.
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
    pub const ROLL_DAMPING_QUADRATIC: Param = Param::new("roll_damping_quadratic", "quadratic roll damping b2 (per rad)", "—", NONNEG, D::Num(0.0)).example(X::Num(0.0), "B2 = b2 (I + A)");
    pub const GZ_WAVE_AMPLITUDE_M: Param = Param::new("gz_wave_amplitude_m", "wave amplitude of the crest/trough GZ (and of gm_crest_m, gm_trough_m)", "m", POS, D::Computed("none (required with them)")).example(X::Num(2.0), "illustrative");
    pub const GM_CREST_M: Param = Param::new("gm_crest_m", "GM with a crest amidships (instead of the GZ curve's crest column)", "m", ANY, D::Computed("none")).example(X::Empty, "give both, with gz_wave_amplitude_m");
    pub const GM_TROUGH_M: Param = Param::new("gm_trough_m", "GM with a trough amidships", "m", ANY, D::Computed("none")).example(X::Empty, "give both, with gz_wave_amplitude_m");
    pub const GZ_WAVE_CLIP: Param = Param::new("gz_wave_clip", "largest |ζ_eff| / gz_wave_amplitude_m applied (with a hull: ζ_max / ζ_ref of the GZ table)", "—", Ty::Number(Bound::Incl(1.0), Bound::Open), D::Num(1.5)).example(X::Num(1.5), "with a hull, ζ_max = min(clip × ζ_ref, L/14)");
    pub const INITIAL_ROLL_DEG: Param = Param::new("initial_roll_deg", "initial heel φ_0", "deg", Ty::Number(Bound::Incl(0.0), Bound::Incl(45.0)), D::Num(0.0)).example(X::Num(2.0), "starts parametric roll in head and following seas");
    pub const TIME_STEP_S: Param = Param::new("time_step_s", "time step dt", "s", POS, D::Computed("min(0.05 s, T_N/100)")).example(X::Empty, "at most T_N/20");
    pub const LCG_M: Param = keys::LCG_M.with_default(D::Computed("the LCB at Δ on a level keel")).example(X::Empty, "with a hull only");
    pub const FREE_SURFACE_M: Param = keys::FREE_SURFACE_M.example(X::Empty, "with a hull only (default 0)");
    pub const TRIM_MODE: Param = keys::TRIM_MODE.example(X::Empty, "with a hull only (default free)");
    pub const WATER_DENSITY_T_M3: Param = keys::WATER_DENSITY_T_M3.example(X::Empty, "with a hull only (default 1.025)");
    pub const GZ_TABLE_LEVELS: Param = Param::new("gz_table_levels", "levels ζ_eff of the hull's GZ table in [−ζ_max, ζ_max]", "—", Ty::Number(Bound::Incl(3.0), Bound::Incl(201.0)), D::Num(21.0)).example(X::Empty, "with a hull only: an odd integer (default 21)");
    pub const GZ_TABLE_STEP_DEG: Param = Param::new("gz_table_step_deg", "heel step of the hull's GZ table", "deg", Ty::Number(Bound::Incl(0.5), Bound::Incl(15.0)), D::Num(2.5)).example(X::Empty, "with a hull only (default 2.5)");
    pub const GZ_WAVE_VARIATION: Param = Param::new("gz_wave_variation", "GZ varies in waves (the hull's table; no: calm water only)", "yes/no", Ty::Switch, D::Switch(true)).example(X::Empty, "with a hull only (default yes)");
}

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

/// The ship rows with the capsize study's frigate (Table 2 of the study) as the example.
#[rustfmt::skip]
pub(crate) const FRIGATE: [Row; SHIP_ROWS.len() - UNUSED_SHIP_KEYS.len()] = ship_rows_except(
    "Ship (frigate of the capsize study, its Table 2)",
    &[
        (key::LPP_M, X::Num(124.5), "the study's frigate"),
        (key::BREADTH_M.unless_hull(FROM_HULL), X::Num(14.7), "the study's frigate"),
        (key::DRAUGHT_M.unless_hull(FROM_HULL), X::Num(4.64), "the study's frigate"),
        (key::DISPLACEMENT_T, X::Num(4077.0), "the study's frigate; required with a hull"),
        (key::BLOCK_COEFFICIENT, X::Empty, "from displacement_t"),
        (key::WATERPLANE_COEFFICIENT, X::Num(0.78), "assumed; with a hull, the hull's"),
        (key::GM_M.unless_hull(FROM_HULL), X::Num(1.224), "the study's frigate"),
        (key::KG_M, X::Num(6.44), "the study's frigate"),
        (key::ROLL_PERIOD_S, X::Num(11.7), "the study's frigate"),
        (key::ROLL_ADDED_DAMPING_OFF, X::Num(0.1), "time-domain value (the S@S 1 and 2 belong to the full closed-form roll model)"),
        (key::ROLL_ADDED_DAMPING_ON, X::Num(0.2), "time-domain value"),
    ],
    UNUSED_SHIP_KEYS,
);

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
    pub(in crate::kinds) ship: Ship,
    pub(in crate::kinds) model: RollModel,
    pub(in crate::kinds) shape: SpectrumShape,
    pub(in crate::kinds) components: usize,
    pub(in crate::kinds) band: (f64, f64),
    pub(in crate::kinds) seed: u64,
    pub(in crate::kinds) settings: RunSettings,
    pub(in crate::kinds) gz_table: Vec<[f64; 4]>,
    pub(in crate::kinds) curves: bool,
    /// With a hull: its loading condition and how its GZ table is made; the roll model's
    /// righting arm is set by [`Simulator::with_hull_table`].
    pub(in crate::kinds) hull: Option<HullSim>,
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
        stop: &AtomicBool,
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
        let out = self.run_in(&cond, &seaway, &self.settings, record, None, stop)?;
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
        stop: &AtomicBool,
    ) -> Result<(RunResult, Vec<f64>, Seaway, f64), crate::models::ModelError> {
        let cond = Condition::new(k.speed_kn, k.heading_deg)?;
        let (seaway, _, period) = self.tailored_seaway(index, k, r, place)?;
        let out = self.run_in(&cond, &seaway, &self.settings, record, place.depth, stop)?;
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
        stop: &AtomicBool,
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
        simulate_until(&self.model, &forcing, settings, record, stop)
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
        stop: &AtomicBool,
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
        let out = self.run_in(&cond, &seaway, &settings, Some(every), place.depth, stop)?;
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

/// The time step: `time_step_s` when given (above T_N/20 or below T_N/10 000 a problem at
/// its cell), else min(0.05 s, T_N/100).
fn time_step(ctx: &ReadCtx<'_>, t_n: f64, problems: &mut Vec<Problem>) -> f64 {
    match ctx.params.num(&key::TIME_STEP_S) {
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
    }
}

/// The closed-form keys the simulator fixes: the excitation is the effective-slope moment of
/// a long-crested sea; heave, pitch and the horizontal accelerations are not computed (the
/// ship keys of those are not on the sheet, and the closed form gets fixed values for them).
fn fix_closed_form_keys(ctx: &mut ReadCtx<'_>) {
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
    fix_closed_form_keys(ctx);
    let hull_sim = if hull::given(ctx) {
        Some(read_hull_sim(ctx, stop)?)
    } else {
        refuse_hull_keys(ctx)?;
        None
    };
    let ship = read_ship(ctx, sheet)?;
    let t_n = ship.roll_period();
    let mut problems = Vec::new();
    let dt = time_step(ctx, t_n, &mut problems);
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
    let (righting, table, curves) = righting_of(ctx, hull_sim.is_some(), stop, gm, problems)?;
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

/// The righting of the simulation, with the problems found so far (`problems`, returned if
/// any): the typed `GZ curve` (its table, and whether it has curves in waves), or with a hull
/// a linear placeholder of `gm` that the hull's table replaces before a run
/// (`Simulator::with_hull_table`; GM alone sets the inertia).
fn righting_of(
    ctx: &mut ReadCtx<'_>,
    hull_given: bool,
    stop: f64,
    gm: f64,
    mut problems: Vec<Problem>,
) -> Result<TypedGz, Vec<Problem>> {
    if hull_given {
        refuse_typed_gz(ctx, &mut problems);
        if !problems.is_empty() {
            return Err(problems);
        }
        let r = Righting::linear(gm, stop.to_radians(), WaveGz::None, 1.0)
            .map_err(|e| vec![ctx.model(&e)])?;
        return Ok((r, Vec::new(), false));
    }
    let typed = typed_righting(ctx, stop, gm, &mut problems)?;
    if !problems.is_empty() {
        return Err(problems);
    }
    Ok(typed)
}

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
    // the keys declared required unless a hull is given
    let hull_gives: Vec<&Param> = ctx
        .input_sheets()
        .iter()
        .flat_map(sheet_spec::params_of)
        .filter(|p| p.unless_hull)
        .collect();
    for k in hull_gives {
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

/// With a hull, the loading keys: `displacement_t` given, `block_coefficient` blank (it
/// follows from the hull).
fn hull_loading_keys(ctx: &ReadCtx<'_>) -> Result<(), Vec<Problem>> {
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
    ok_unless(problems, ())
}

/// The ship keys that follow from the hull's upright condition `up` (draught, breadth, C_WP,
/// GM), each refused if the user gave it (into `problems`); the LCG the hull's LCB `lcg`
/// when not given.
fn derived_from_hull(
    ctx: &mut ReadCtx<'_>,
    up: &hull::Upright,
    lcg: f64,
    problems: &mut Vec<Problem>,
) {
    hull::from_hull(
        ctx,
        &key::DRAUGHT_M,
        "upright draught d",
        up.draught,
        problems,
    );
    hull::from_hull(
        ctx,
        &key::BREADTH_M,
        "waterline breadth B",
        up.breadth,
        problems,
    );
    hull::from_hull(
        ctx,
        &key::WATERPLANE_COEFFICIENT,
        "waterplane coefficient C_WP",
        up.cwp,
        problems,
    );
    hull::from_hull(ctx, &key::GM_M, "GM_eff", up.gm, problems);
    if ctx.params.num(&key::LCG_M).is_none() {
        ctx.params.set(
            &key::LCG_M,
            Val::Num(lcg),
            Origin::Derived("from the hull: the LCB at Δ, level keel"),
        );
    }
}

/// The hull of a simulation (docs/models/roll_sim.md §3): the offsets and the loading
/// condition, the ship block's draught, breadth, C_WP and GM from the hull (a value typed in
/// more than 2 % off is a problem naming both), and the table keys.
///
/// # Errors
/// Every problem of the offsets and keys, located; a GM_eff that is not positive.
fn read_hull_sim(ctx: &mut ReadCtx<'_>, stop: f64) -> Result<HullSim, Vec<Problem>> {
    hull_loading_keys(ctx)?;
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
    let mut problems = Vec::new();
    derived_from_hull(ctx, &up, c.lcg, &mut problems);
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

/// Linear interpolation of an ascending series (held at its ends).
pub(crate) fn interpolate(s: &[(f64, f64)], t: f64) -> f64 {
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
