//! Every input key that several kinds read, declared once: its name (the suffix fixes the
//! unit), label, unit, type and range, plausible range, default and whether the Summary shows
//! it (docs/WORKBOOKS.md §0). A kind's rows show a key with its own example and note
//! (`LPP_M.example(…).row()`); a kind reads it through the declaration (`ctx.num(&LPP_M)`), so
//! a misspelt key does not compile. Also the key of every model [`Quantity`]: the models name
//! what went wrong with a quantity; the kinds locate it at the cell of the key the user
//! entered (one `match` without a catch-all, so a new quantity cannot be left without a key).

use crate::kinds::driver::sheet_spec::{Bound, Default as D, Param, Ty, ANY, NONNEG, POS};
use crate::kinds::driver::words::Word;
use crate::models::cfe::{RollModel, SmithFactor};
use crate::models::short_term::Spreading;
use crate::models::{ModelError, Quantity};

// The ship block (docs/WORKBOOKS.md §0), in the order of its rows.
#[rustfmt::skip]
mod ship {
    use super::*;
    pub const LPP_M: Param = Param::new("lpp_m", "length between perpendiculars Lpp", "m", POS, D::Required).plausible(1.0, 500.0).on_summary();
    pub const BREADTH_M: Param = Param::new("breadth_m", "moulded waterline breadth B0", "m", POS, D::Required).plausible(0.1, 100.0).on_summary();
    pub const DRAUGHT_M: Param = Param::new("draught_m", "draught T", "m", POS, D::Required).plausible(0.01, 50.0).on_summary();
    // the pair of which exactly one is given: each names the other by its constant
    const DISPLACEMENT: &str = "displacement_t";
    const CB: &str = "block_coefficient";
    pub const DISPLACEMENT_T: Param = Param::new(DISPLACEMENT, "displacement Δ (C_B = Δ / (1.025 Lpp B0 T))", "t", POS, D::Computed("from block_coefficient")).or_given(CB).on_summary();
    pub const BLOCK_COEFFICIENT: Param = Param::new(CB, "block coefficient C_B", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)), D::Computed("from displacement_t")).or_given(DISPLACEMENT).plausible(0.1, 1.0).on_summary();
    pub const WATERPLANE_COEFFICIENT: Param = Param::new("waterplane_coefficient", "water-plane coefficient C_WP", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)), D::Computed("(1 + 2 C_B)/3"));
    pub const GM_M: Param = Param::new("gm_m", "transverse metacentric height GM (free-surface corrected)", "m", POS, D::Required).plausible(0.0, 50.0).on_summary();
    pub const KG_M: Param = Param::new("kg_m", "centre of gravity above the baseline KG", "m", POS, D::Required).plausible(0.0, 100.0).on_summary();
    pub const LCG_M: Param = Param::new("lcg_m", "longitudinal centre of gravity LCG from the AP", "m", Ty::Number(Bound::Incl(0.0), Bound::Open), D::Computed("Lpp/2 (midship)"));
    pub const ROLL_PERIOD_S: Param = Param::new("roll_period_s", "natural roll period T_N (0 = IMO estimate)", "s", Ty::ZeroOrPositive, D::Num(0.0)).plausible(0.0, 100.0).on_summary();
    pub const ROLL_GYRADIUS_M: Param = Param::new("roll_gyradius_m", "roll radius of gyration k_xx, added inertia included", "m", POS, D::Computed("none (roll_period_s or the IMO estimate)"));
    pub const ROLL_SPLIT: Param = Param::new("roll_split", "δ of the two-part roll hull", "—", Ty::Number(Bound::Excl(0.0), Bound::Excl(1.0)), D::Num(0.4));
    pub const ACTIVE_STABILISATION: Param = Param::new("active_stabilisation", "active stabilisation fitted and working", "yes/no", Ty::Switch, D::Switch(false));
    pub const ROLL_ADDED_DAMPING_OFF: Param = Param::new("roll_added_damping_off", "extra roll damping μ_r without stabilisation (fraction of critical)", "—", Ty::Number(Bound::Incl(0.01), Bound::Open), D::Num(1.0)).plausible(0.0, 100.0);
    pub const ROLL_ADDED_DAMPING_ON: Param = Param::new("roll_added_damping_on", "extra roll damping μ_r with stabilisation", "—", Ty::Number(Bound::Incl(0.01), Bound::Open), D::Num(2.0)).plausible(0.0, 100.0);
    pub const PITCH_DAMPING_OFF: Param = Param::new("pitch_damping_off", "pitch-moment reduction c_p without stabilisation", "—", Ty::Number(Bound::Incl(0.0), Bound::Incl(1.0)), D::Num(0.0));
    pub const PITCH_DAMPING_ON: Param = Param::new("pitch_damping_on", "pitch-moment reduction c_p with stabilisation", "—", Ty::Number(Bound::Incl(0.0), Bound::Incl(1.0)), D::Num(0.5));
    pub const SMITH_FACTOR: Param = Param::new("smith_factor", "Smith correction factor κ", "full|effective", Ty::Word(SmithFactor::WORDS), D::Word("full"));
    pub const ROLL_MODEL: Param = Param::new("roll_model", "roll model", "full|slope", Ty::Word(RollModel::WORDS), D::Word("full"));
    pub const EFFECTIVE_WAVE_SLOPE: Param = Param::new("effective_wave_slope", "effective wave slope coefficient r_e (slope model)", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.5)), D::Computed("0.73 + 0.6 (KG − T)/T"));
    pub const INCLUDE_GRAVITY: Param = Param::new("include_gravity", "horizontal accelerations include the tilt of gravity", "yes/no", Ty::Switch, D::Switch(false));
    pub const SPREADING: Param = Param::new("spreading", "wave spreading", "long-crested|cos2", Ty::Word(Spreading::WORDS), D::Word("long-crested"));
}
pub use ship::*;

// The operating condition and the sea state.
#[rustfmt::skip]
mod sea {
    use super::*;
    pub const SPEED_KN: Param = Param::new("speed_kn", "ship speed V", "kn", NONNEG, D::Required).plausible(0.0, 80.0);
    pub const HEADING_DEG: Param = Param::new("heading_deg", "wave heading μ (0 following, 90 beam from starboard, 180 head)", "deg", ANY, D::Required);
    pub const HS_M: Param = Param::new("hs_m", "significant wave height Hs", "m", POS, D::Required).plausible(0.0, 30.0);
    pub const TZ_S: Param = Param::new("tz_s", "mean zero up-crossing period Tz", "s", POS, D::Required).plausible(1.0, 30.0);
    pub const GAMMA: Param = Param::new("gamma", "JONSWAP peak enhancement γ (1 = ITTC/PM)", "—", Ty::Number(Bound::Incl(1.0), Bound::Incl(10.0)), D::Num(1.0));
    pub const OPERATOR_HALF_STANCE_M: Param = Param::new("operator_half_stance_m", "operator half stance width l", "m", POS, D::Num(0.25)).plausible(0.01, 5.0);
    pub const OPERATOR_CG_HEIGHT_M: Param = Param::new("operator_cg_height_m", "operator centre of gravity above the deck h", "m", POS, D::Num(1.0)).plausible(0.1, 5.0);
}
pub use sea::*;

// The loading condition of a hull (the stability kind, and the roll simulation with a hull).
#[rustfmt::skip]
mod loading {
    use super::*;
    use crate::models::hydrostatics::TrimMode;
    pub const FREE_SURFACE_M: Param = Param::new("free_surface_m", "free-surface correction FSC (KG_eff = KG + FSC)", "m", NONNEG, D::Num(0.0));
    pub const TRIM_MODE: Param = Param::new("trim_mode", "trim at heel and in waves", "free|fixed", Ty::Word(TrimMode::WORDS), D::Word("free"));
    pub const WATER_DENSITY_T_M3: Param = Param::new("water_density_t_m3", "water density ρ", "t/m³", Ty::Number(Bound::Incl(0.99), Bound::Incl(1.05)), D::Num(1.025));
}
pub use loading::*;

/// The input key (or, for a model step, the word) of a model quantity.
pub fn key_of(q: Quantity) -> &'static str {
    match q {
        Quantity::Lpp => LPP_M.key,
        Quantity::Breadth => BREADTH_M.key,
        Quantity::Draught => DRAUGHT_M.key,
        Quantity::BlockCoefficient => BLOCK_COEFFICIENT.key,
        Quantity::WaterplaneCoefficient => WATERPLANE_COEFFICIENT.key,
        Quantity::Gm => GM_M.key,
        Quantity::Kg => KG_M.key,
        Quantity::Lcg => LCG_M.key,
        Quantity::RollPeriod => ROLL_PERIOD_S.key,
        Quantity::RollSplit => ROLL_SPLIT.key,
        Quantity::RollAddedDamping => "roll_added_damping",
        Quantity::PitchDamping => "pitch_damping",
        Quantity::EffectiveWaveSlope => EFFECTIVE_WAVE_SLOPE.key,
        Quantity::Speed => SPEED_KN.key,
        Quantity::Heading => HEADING_DEG.key,
        Quantity::Hs => HS_M.key,
        Quantity::Tz => TZ_S.key,
        Quantity::Tp => "tp_s",
        Quantity::Gamma => GAMMA.key,
        Quantity::PointX => "x_m",
        Quantity::PointY => "y_m",
        Quantity::PointZ => "z_m",
        Quantity::LocalDraught => "local_draught_m",
        Quantity::Freeboard => "freeboard_m",
        Quantity::OperatorHalfStance => OPERATOR_HALF_STANCE_M.key,
        Quantity::OperatorCgHeight => OPERATOR_CG_HEIGHT_M.key,
        Quantity::Omega => "omega_rad_s",
        Quantity::Rao => "rao",
        Quantity::Profile => "profile",
        Quantity::Samples => "samples",
        Quantity::Grid => "grid",
        Quantity::Root => "root",
        Quantity::Sweep => "sweep",
        Quantity::Formula => "formula",
        Quantity::Displacement => DISPLACEMENT_T.key,
        Quantity::WaveComponents => "wave_components",
        Quantity::GzCurve => "GZ curve",
        Quantity::WaveAmplitude => "gz_wave_amplitude_m",
        Quantity::RollDamping => "roll_damping_quadratic",
        Quantity::TimeStep => "time_step_s",
        Quantity::Duration => "duration_s",
        Quantity::CapsizeAngle => "capsize_angle_deg",
        Quantity::WaterDepth => "water_depth_m",
        Quantity::WaveRecord => "Waves",
        Quantity::Hull => "Hull offsets",
        Quantity::Balance => "balance",
        Quantity::FreeSurface => "free_surface_m",
        Quantity::Heel => "heel_deg",
        Quantity::GzWave => "Waves for GZ",
        Quantity::WaterDensity => "water_density_t_m3",
    }
}

/// A model error in the words of the workbook: `'hs_m' must be a positive number, found -1`.
pub fn message(e: &ModelError) -> String {
    format!("'{}' {}", key_of(e.quantity), e.message)
}
