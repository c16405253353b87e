//! Kind `stability`: from a hull offsets table and a loading condition to the upright
//! hydrostatics, the righting arm in calm water and in longitudinal waves, cross curves and the
//! 2008 IS Code Part A criteria (docs/WORKBOOKS.md §7; docs/models/hydrostatics.md,
//! docs/models/stability.md).

use super::common::hull::{
    self, gz_row, heel_grid, trim_m, GzRow, HullIn, GZ_COLUMNS, HULL_SHEET, HYDRO_COLUMNS, OFFSETS,
    OFFSETS_GUIDANCE,
};
use super::common::keys;
use super::driver::sheet_spec::{
    self, col, Bound, Column, Content, Default as D, Example as X, List, Row, SheetSpec, Ty, ANY,
    NONNEG, POS,
};
use super::driver::types::{Check, KindInfo};
use super::driver::{
    num, table, Chart, Col, Fmt, Kind, Notes, Part, ReadCtx, Report, Reported, ResultRow,
};
use crate::models::hull::Station;
use crate::models::hydrostatics::{
    cross_curves, Afloat, Condition, Loading, LongWave, Particulars,
};
use crate::models::stability::{self, Assessment, Criterion, Wind};
use crate::workbook::problem::ok_unless;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, Out, SeriesStyle, SheetOut};
use crate::workbook::Problem;

/// The models the kind calls.
const MODELS: &[&str] = &[
    "hull-sections",
    "hydrostatics",
    "righting-arm",
    "is-code-2008",
];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "stability",
    "Stability",
    "hydrostatics, righting arms in calm water and in waves, and the 2008 IS Code criteria from the hull's offsets",
    SHEETS,
    MODELS,
)
.with_side_inputs(
    &[hull::HULL_SIDE_INPUT],
    &[],
);

/// The kind.
pub struct StabilityKind;

const WAVES_SHEET: &str = "Waves for GZ";
const CROSS_SHEET: &str = "Cross curves";

/// The input keys of the kind's own sheets, each declared once.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const LPP_M: Param = keys::LPP_M.example(X::Num(124.5), "the capsize study's frigate (its Table 2)");
    pub const DISPLACEMENT_T: Param = keys::DISPLACEMENT_T.label("displacement Δ").with_default(D::Required).example(X::Num(4077.0), "the study's frigate");
    pub const KG_M: Param = keys::KG_M.example(X::Num(6.44), "the study's frigate");
    pub const LCG_M: Param = keys::LCG_M.with_default(D::Computed("the LCB at Δ on a level keel (no trim)")).example(X::Empty, "blank: the ship floats on a level keel");
    pub const FREE_SURFACE_M: Param = keys::FREE_SURFACE_M.example(X::Num(0.0), "the study's GM 1.224 m is free-surface corrected");
    pub const TRIM_MODE: Param = keys::TRIM_MODE.example(X::Text("free"), "free: balanced in heave and trim; fixed: the upright trim throughout");
    pub const WATER_DENSITY_T_M3: Param = keys::WATER_DENSITY_T_M3.example(X::Num(1.025), "sea water");
    pub const DOWNFLOODING_ANGLE_DEG: Param = Param::new("downflooding_angle_deg", "downflooding angle φ_f", "deg", Ty::Number(Bound::Excl(0.0), Bound::Incl(180.0)), D::Computed("none")).example(X::Empty, "the least heel at which an opening that cannot be closed weathertight immerses; blank: none");
    pub const HEEL_MAX_DEG: Param = Param::new("heel_max_deg", "largest heel of the GZ curve", "deg", Ty::Number(Bound::Excl(0.0), Bound::Incl(180.0)), D::Num(90.0)).example(X::Num(90.0), "the criteria use at least 50°");
    pub const HEEL_STEP_DEG: Param = Param::new("heel_step_deg", "heel step of the reported GZ curve", "deg", Ty::Number(Bound::Incl(0.5), Bound::Incl(45.0)), D::Num(5.0)).example(X::Num(5.0), "the criteria use every whole degree");
    pub const HYDROSTATICS_FROM_M: Param = Param::new("hydrostatics_from_m", "hydrostatics table: first draught", "m", POS, D::Computed("0.5 T (T: the level-keel draught at Δ)")).example(X::Empty, "");
    pub const HYDROSTATICS_TO_M: Param = Param::new("hydrostatics_to_m", "hydrostatics table: last draught", "m", POS, D::Computed("min(1.5 T, the lowest deck edge)")).example(X::Empty, "");
    pub const HYDROSTATICS_STEPS: Param = Param::new("hydrostatics_steps", "hydrostatics table: draughts, the ends included", "—", Ty::Number(Bound::Incl(2.0), Bound::Incl(201.0)), D::Num(21.0)).example(X::Num(21.0), "an integer");
    pub const WINDAGE_AREA_M2: Param = Param::new("windage_area_m2", "lateral windage area A above the waterline", "m²", POS, D::Computed("none: the weather criterion is not evaluated")).example(X::Num(1250.0), "assumed for the example (hull and superstructure)");
    pub const WINDAGE_LEVER_M: Param = Param::new("windage_lever_m", "wind lever Z: centre of A to the centre of the underwater lateral area", "m", POS, D::Computed("none: the weather criterion is not evaluated")).example(X::Num(7.5), "assumed; about to d/2");
    pub const BILGE_KEEL_AREA_M2: Param = Param::new("bilge_keel_area_m2", "total area of the bilge keels A_k", "m²", NONNEG, D::Num(0.0)).example(X::Num(24.0), "assumed");
    pub const SHARP_BILGE: Param = Param::new("sharp_bilge", "sharp bilge (k = 0.7)", "yes/no", Ty::Switch, D::Switch(false)).example(X::Switch(false), "");
    pub const WATERLINE_LENGTH_M: Param = Param::new("waterline_length_m", "waterline length L_wl of the weather criterion", "m", POS, D::Computed("between the first and last stations the upright waterline cuts")).example(X::Empty, "");
    pub const WIND_PRESSURE_PA: Param = Param::new("wind_pressure_pa", "wind pressure P", "Pa", POS, D::Num(504.0)).example(X::Num(504.0), "the Code's 504 Pa (26 m/s)");
}

#[rustfmt::skip]
const ROWS: &[Row] = &[
    Row::Section("Hull and loading condition (the hull's offsets on sheet Hull offsets, or --hull FILE.csv)"),
    key::LPP_M.row(),
    key::DISPLACEMENT_T.row(),
    key::KG_M.row(),
    key::LCG_M.row(),
    key::FREE_SURFACE_M.row(),
    key::TRIM_MODE.row(),
    key::WATER_DENSITY_T_M3.row(),
    key::DOWNFLOODING_ANGLE_DEG.row(),
    Row::Section("Righting arms"),
    key::HEEL_MAX_DEG.row(),
    key::HEEL_STEP_DEG.row(),
    Row::Section("Hydrostatics table (upright, level keel)"),
    key::HYDROSTATICS_FROM_M.row(),
    key::HYDROSTATICS_TO_M.row(),
    key::HYDROSTATICS_STEPS.row(),
    Row::Section("Weather criterion, IS Code 2.3 (evaluated when windage_area_m2 and windage_lever_m are given)"),
    key::WINDAGE_AREA_M2.row(),
    key::WINDAGE_LEVER_M.row(),
    key::BILGE_KEEL_AREA_M2.row(),
    key::SHARP_BILGE.row(),
    key::WATERLINE_LENGTH_M.row(),
    key::WIND_PRESSURE_PA.row(),
];

/// The columns of the waves for GZ, each declared once.
#[rustfmt::skip]
pub(crate) mod waves {
    use super::*;
    pub const WAVE_LENGTH_M: Column = col("wave_length_m", POS, true, "m, λ");
    pub const WAVE_HEIGHT_M: Column = col("wave_height_m", NONNEG, true, "m, H (crest to trough)");
    pub const CREST_X_M: Column = col("crest_x_m", ANY, true, "m from AP, a crest");
}

/// The columns of the cross curves, each declared once.
#[rustfmt::skip]
pub(crate) mod cross {
    use super::*;
    pub const DISPLACEMENT_T: Column = col("displacement_t", POS, true, "t");
}

/// The template's hull: the frigate form on 21 stations (docs/models/hull_forms.md §2).
pub fn template_offsets() -> Vec<Station> {
    crate::models::hull_forms::frigate(&crate::models::hull_forms::STUDY_FRIGATE, 21, 16)
}

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Stability",
        required: true,
        guidance: &[
            "seakeep stability: hydrostatics, righting arms GZ in calm water and in waves, cross curves and the 2008 IS Code Part A criteria, from the hull's offsets",
            "Axes: x forward from the AP, y to port, z up from the baseline; heel positive port up; trim bow down positive. The hull is what the offsets give: no superstructure, no appendages.",
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(ROWS, None),
    },
    SheetSpec {
        name: HULL_SHEET,
        required: true,
        guidance: &[
            OFFSETS_GUIDANCE,
            "Template: the frigate form of docs/models/hull_forms.md §2 on 21 stations (fitted to the capsize study's Lpp, B, T, Δ and GM) — replace it with the ship's offsets.",
        ],
        content: Content::List(OFFSETS),
    },
    SheetSpec {
        name: WAVES_SHEET,
        required: false,
        guidance: &["Optional: the static waves along the ship for GZ in waves (η = H/2 cos(2π(x − x_c)/λ)). Absent or empty: λ = Lpp, H = Lpp/20, once with the crest and once with the trough amidships."],
        content: Content::List(List {
            columns: &[waves::WAVE_LENGTH_M, waves::WAVE_HEIGHT_M, waves::CREST_X_M],
            unique: &[],
            examples: &[],
        }),
    },
    SheetSpec {
        name: CROSS_SHEET,
        required: false,
        guidance: &["Optional: the displacements of the cross curves KN(φ) (free trim, LCG at each displacement's level-keel LCB)."],
        content: Content::List(List {
            columns: &[cross::DISPLACEMENT_T],
            unique: &["displacement_t"],
            examples: &[],
        }),
    },
    sheet_spec::FORMULAS_SHEET,
];

/// The most rows of `Waves for GZ` and of `Cross curves`.
pub const MAX_LIST_ROWS: usize = 50;

/// The typed input.
pub struct Input {
    afloat: Afloat,
    loading: Loading,
    stations: Vec<hull::StationAt>,
    source: String,
    heel_max: f64,
    heel_step: f64,
    hydro: (Option<f64>, Option<f64>, usize),
    waves: Vec<LongWave>,
    cross: Vec<f64>,
    wind: Option<WindIn>,
    downflooding: Option<f64>,
}

/// The weather criterion's inputs as read (the waterline length may be computed).
#[derive(Debug, Clone, Copy)]
struct WindIn {
    area: f64,
    lever: f64,
    bilge_keel_area: f64,
    sharp_bilge: bool,
    waterline_length: Option<f64>,
    pressure: f64,
}

/// The models' output.
pub struct Output {
    /// The upright hydrostatics at the loading condition (level-keel particulars at T).
    level: Particulars,
    /// The balanced upright condition: d, τ, LCB, KB, BM, KM.
    upright: Upright,
    hydrostatics: Vec<Particulars>,
    curve: Vec<GzRow>,
    in_waves: Vec<(usize, LongWave, Vec<GzRow>)>,
    cross: Vec<(f64, f64, f64)>,
    assessment: Assessment,
    deck_edge: Option<f64>,
    waterline_length: f64,
    downflooding: Option<f64>,
    lpp: f64,
}

/// The upright balance of the loading condition.
#[derive(Debug, Clone, Copy)]
struct Upright {
    d: f64,
    trim: f64,
    lcb: f64,
    kb: f64,
    bm: f64,
    km: f64,
    gm: f64,
    gm_solid: f64,
}

type R = ResultRow<Output>;
const REAL: Fmt = Fmt::Real;

fn general(o: &Output, key: &str) -> Option<f64> {
    o.assessment
        .general
        .iter()
        .find(|c| c.key == key)
        .and_then(|c| c.value)
}

fn general_ok(o: &Output, key: &str) -> Option<bool> {
    o.assessment
        .general
        .iter()
        .find(|c| c.verdict_key == key)
        .map(|c| c.pass)
}

fn weather(o: &Output) -> Option<&stability::Weather> {
    o.assessment.weather.as_ref()
}

#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("draught_m", "upright draught d at x_ref (Lpp/2)", "m", REAL, |o| Some(o.upright.d)),
    R::new("trim_m", "trim τ·Lpp, bow down positive", "m", REAL, |o| Some(o.upright.trim)),
    R::new("lcb_m", "longitudinal centre of buoyancy LCB from the AP", "m", REAL, |o| Some(o.upright.lcb)),
    R::new("kb_m", "centre of buoyancy above the baseline KB", "m", REAL, |o| Some(o.upright.kb)),
    R::new("bm_m", "transverse metacentric radius BM", "m", REAL, |o| Some(o.upright.bm)),
    R::new("km_m", "transverse metacentre above the baseline KM", "m", REAL, |o| Some(o.upright.km)),
    R::new("gm_m", "metacentric height GM_eff = KM − KG − FSC", "m", REAL, |o| Some(o.upright.gm)),
    R::new("gm_solid_m", "metacentric height without the free-surface correction KM − KG", "m", REAL, |o| Some(o.upright.gm_solid)),
    R::new("breadth_m", "largest waterline breadth B at the loading condition", "m", REAL, |o| Some(o.level.breadth)),
    R::new("block_coefficient", "block coefficient C_B at the loading condition", "—", REAL, |o| Some(o.level.cb).filter(|x| x.is_finite())).if_missing("no waterline breadth at the section or the hull"),
    R::new("waterplane_coefficient", "waterplane coefficient C_WP at the loading condition", "—", REAL, |o| Some(o.level.cwp).filter(|x| x.is_finite())).if_missing("no waterline breadth at the section or the hull"),
    R::new("midship_coefficient", "midship section coefficient C_M at the loading condition", "—", REAL, |o| Some(o.level.cm).filter(|x| x.is_finite())).if_missing("no waterline breadth at the section or the hull"),
    R::new("waterline_length_m", "waterline length L_wl", "m", REAL, |o| Some(o.waterline_length)),
    R::new("gz_max_m", "largest righting arm GZ_max", "m", REAL, |o| Some(o.assessment.gz_max)),
    R::new("gz_max_angle_deg", "heel of GZ_max", "deg", REAL, |o| Some(o.assessment.gz_max_angle_deg)),
    R::new("vanishing_angle_deg", "angle of vanishing stability", "deg", REAL, |o| o.assessment.vanishing_deg).if_missing("GZ does not fall from positive to zero up to the last heel"),
    R::new("loll_angle_deg", "angle of loll (negative initial stability)", "deg", REAL, |o| o.assessment.loll_deg).if_missing("GM_eff > 0: no loll"),
    R::new("deck_edge_angle_deg", "heel of deck-edge immersion (free trim)", "deg", REAL, |o| o.deck_edge).if_missing("no deck edge immerses up to the last heel"),
    R::new("downflooding_angle_deg", "downflooding angle φ_f", "deg", REAL, |o| o.downflooding).if_missing("none given"),
    R::new("is_area_30_m_rad", "IS Code 2.2: area under GZ 0–30°", "m·rad", REAL, |o| general(o, "is_area_30_m_rad")),
    R::verdict("is_area_30_ok", "IS Code 2.2: area 0–30° ≥ 0.055 m·rad", |o| general_ok(o, "is_area_30_ok")),
    R::new("is_area_40_m_rad", "IS Code 2.2: area under GZ 0–40° (or to φ_f)", "m·rad", REAL, |o| general(o, "is_area_40_m_rad")),
    R::verdict("is_area_40_ok", "IS Code 2.2: area 0–40° ≥ 0.090 m·rad", |o| general_ok(o, "is_area_40_ok")),
    R::new("is_area_30_40_m_rad", "IS Code 2.2: area under GZ 30–40° (or to φ_f)", "m·rad", REAL, |o| general(o, "is_area_30_40_m_rad")).if_missing("φ_f < 30°"),
    R::verdict("is_area_30_40_ok", "IS Code 2.2: area 30–40° ≥ 0.030 m·rad", |o| general_ok(o, "is_area_30_40_ok")),
    R::new("is_gz_30_m", "IS Code 2.2: largest GZ at 30° or more", "m", REAL, |o| general(o, "is_gz_30_m")).if_missing("φ_f < 30°"),
    R::verdict("is_gz_30_ok", "IS Code 2.2: GZ at 30° or more ≥ 0.20 m", |o| general_ok(o, "is_gz_30_ok")),
    R::new("is_gz_max_angle_deg", "IS Code 2.2: angle of maximum GZ", "deg", REAL, |o| general(o, "is_gz_max_angle_deg")),
    R::verdict("is_gz_max_angle_ok", "IS Code 2.2: angle of maximum GZ ≥ 25°", |o| general_ok(o, "is_gz_max_angle_ok")),
    R::new("is_gm_m", "IS Code 2.2: initial GM (free-surface corrected)", "m", REAL, |o| general(o, "is_gm_m")),
    R::verdict("is_gm_ok", "IS Code 2.2: initial GM ≥ 0.15 m", |o| general_ok(o, "is_gm_ok")),
    R::new("wind_lever_steady_m", "IS Code 2.3: steady wind heeling lever l_w1", "m", REAL, |o| weather(o).map(|w| w.lever_steady)).if_missing("the weather criterion is not evaluated"),
    R::new("wind_lever_gust_m", "IS Code 2.3: gust wind heeling lever l_w2 = 1.5 l_w1", "m", REAL, |o| weather(o).map(|w| w.lever_gust)).if_missing("the weather criterion is not evaluated"),
    R::new("wind_heel_deg", "IS Code 2.3: heel under the steady wind φ_0", "deg", REAL, |o| weather(o).and_then(|w| w.wind_heel_deg)).if_missing("not evaluated, or the steady wind heels the ship beyond its stability"),
    R::new("roll_back_deg", "IS Code 2.3: angle of roll to windward φ_1", "deg", REAL, |o| weather(o).and_then(|w| w.roll_back_deg)).if_missing("not evaluated, or GM_eff ≤ 0"),
    R::new("weather_roll_period_s", "IS Code 2.3: roll period T_r = 2 C B/√GM", "s", REAL, |o| weather(o).and_then(|w| w.roll_period)).if_missing("not evaluated, or GM_eff ≤ 0"),
    R::new("weather_phi_c1_deg", "IS Code 2.3: first intercept φ_c1 of l_w2 with GZ", "deg", REAL, |o| weather(o).and_then(|w| w.phi_c1_deg)).if_missing("not evaluated, or l_w2 exceeds GZ_max"),
    R::new("weather_phi2_deg", "IS Code 2.3: upper limit of area b φ_2 = min(φ_f, 50°, φ_c2)", "deg", REAL, |o| weather(o).and_then(|w| w.phi2_deg)).if_missing("the weather criterion is not evaluated"),
    R::new("weather_area_a_m_rad", "IS Code 2.3: area a (roll to windward)", "m·rad", REAL, |o| weather(o).and_then(|w| w.area_a)).if_missing("not evaluated, or GM_eff ≤ 0, or no φ_0 or φ_c1"),
    R::new("weather_area_b_m_rad", "IS Code 2.3: area b (reserve to φ_2)", "m·rad", REAL, |o| weather(o).and_then(|w| w.area_b)).if_missing("not evaluated, or GM_eff ≤ 0"),
    R::verdict("weather_wind_heel_ok", "IS Code 2.3: φ_0 ≤ 16° and ≤ 0.8 × the deck-edge angle", |o| weather(o).map(|w| w.wind_heel.pass)),
    R::verdict("weather_area_ok", "IS Code 2.3: area b ≥ area a", |o| weather(o).map(|w| w.areas.pass)),
    R::verdict("is_code_ok", "IS Code 2008 Part A: every criterion evaluated passes (2.2, and 2.3 when evaluated)", |o| Some(o.assessment.ok)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

/// The waves for GZ: the sheet's rows, or the default crest and trough amidships.
fn read_waves(ctx: &ReadCtx<'_>, lpp: f64) -> Result<(Vec<LongWave>, bool), Vec<Problem>> {
    let (recs, sheet) = ctx.bounded_list(WAVES_SHEET, MAX_LIST_ROWS, "waves")?;
    if recs.is_empty() {
        let h = lpp / 20.0;
        let x_ref = lpp / 2.0;
        return Ok((
            vec![
                LongWave {
                    length: lpp,
                    height: h,
                    crest_x: x_ref,
                },
                LongWave {
                    length: lpp,
                    height: h,
                    crest_x: x_ref + lpp / 2.0,
                },
            ],
            true,
        ));
    }
    let mut out = Vec::new();
    let mut problems = Vec::new();
    for r in recs {
        match (
            r.need(&waves::WAVE_LENGTH_M, &sheet),
            r.need(&waves::WAVE_HEIGHT_M, &sheet),
            r.need(&waves::CREST_X_M, &sheet),
        ) {
            (Ok(length), Ok(height), Ok(crest_x)) => out.push(LongWave {
                length,
                height,
                crest_x,
            }),
            (a, b, c) => problems.extend([a.err(), b.err(), c.err()].into_iter().flatten()),
        }
    }
    ok_unless(problems, (out, false))
}

/// The displacements of the cross curves.
fn read_cross(ctx: &ReadCtx<'_>) -> Result<Vec<f64>, Vec<Problem>> {
    let (recs, sheet) = ctx.bounded_list(CROSS_SHEET, MAX_LIST_ROWS, "displacements")?;
    let mut out = Vec::new();
    let mut problems = Vec::new();
    for r in recs {
        match r.need(&cross::DISPLACEMENT_T, &sheet) {
            Ok(d) => out.push(d),
            Err(p) => problems.push(p),
        }
    }
    ok_unless(problems, out)
}

/// GZ in each wave of `Waves for GZ` and the cross curves (displacement, heel, KN), at the
/// regular heels (degrees).
#[allow(clippy::type_complexity)]
fn waves_and_cross(
    c: &Condition,
    input: &Input,
    regular: &[f64],
) -> Result<(Vec<(usize, LongWave, Vec<GzRow>)>, Vec<(f64, f64, f64)>), crate::models::ModelError> {
    let lpp = c.afloat.lpp;
    let regular_rad: Vec<f64> = regular.iter().map(|d| d.to_radians()).collect();
    let mut in_waves = Vec::with_capacity(input.waves.len());
    for (i, w) in input.waves.iter().enumerate() {
        let rows = c
            .curve(&regular_rad, Some(w))?
            .iter()
            .map(|r| gz_row(r, lpp))
            .collect();
        in_waves.push((i + 1, *w, rows));
    }
    let kn = cross_curves(&c.afloat, &input.cross, &regular_rad)?;
    let mut cross = Vec::new();
    for (j, h) in regular.iter().enumerate() {
        for (i, d) in input.cross.iter().enumerate() {
            cross.push((*d, *h, kn[i][j]));
        }
    }
    Ok((in_waves, cross))
}

/// The warnings of deck edges under water upright: at each station whose deck edge the
/// upright waterline `(draught at x_ref, trim slope)` is above.
fn decks_under_water(input: &Input, (d, tau): (f64, f64), x_ref: f64) -> Vec<String> {
    input
        .stations
        .iter()
        .filter_map(|s| {
            let w = d + tau * (s.x - x_ref);
            (w > s.deck_z + 1e-9).then(|| {
                format!(
                    "the deck is under water upright at the station x {} m ({}, row {}): the waterline {:.3} m is above its deck edge {} m",
                    s.x,
                    input.source,
                    s.row + 1,
                    w,
                    s.deck_z
                )
            })
        })
        .collect()
}

/// The heels of the reported curve, deg: the regular ones, the criteria's angles that are not
/// whole degrees (up to the last heel), 30°, 40° and the downflooding angle, sorted, once
/// each.
fn reported_heels(input: &Input, regular: &[f64], points: &[(f64, f64)]) -> Vec<f64> {
    let mut heels: Vec<f64> = regular.to_vec();
    for (x, _) in points {
        let d = x.to_degrees();
        let whole = (d - d.round()).abs() < 1e-9;
        if d <= input.heel_max + 1e-9 && !whole {
            heels.push(d);
        }
    }
    for d in [30.0, 40.0]
        .into_iter()
        .chain(input.downflooding)
        .filter(|d| *d <= input.heel_max)
    {
        heels.push(d);
    }
    heels.sort_by(f64::total_cmp);
    heels.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    heels
}

/// The stability kind's own lines of the condition: the hull and whether the weather
/// criterion is evaluated.
fn condition_lines(input: &Input) -> Vec<(String, String)> {
    vec![
        (
            "hull".into(),
            format!(
                "{} stations from x {} to {} m ({}); the hull alone: no superstructure, no appendages",
                input.stations.len(),
                input.stations.first().map_or(0.0, |s| s.x),
                input.stations.last().map_or(0.0, |s| s.x),
                input.source
            ),
        ),
        (
            "weather criterion".into(),
            if input.wind.is_some() {
                "evaluated (IS Code 2.3)".into()
            } else {
                "not evaluated: no windage_area_m2 and windage_lever_m (is_code_ok covers 2.2 only)".into()
            },
        ),
    ]
}

/// The upright condition's particulars: draught, trim, LCB, KB, BM, KM and GM (with the free
/// surfaces, and solid with `kg_solid`).
fn upright_of(c: &Condition, kg_solid: f64) -> Upright {
    let up = &c.upright;
    let kb = up.zb;
    let bm = up.sums.it / up.volume;
    Upright {
        d: up.d,
        trim: trim_m(up.tau, c.afloat.lpp),
        lcb: up.xb,
        kb,
        bm,
        km: kb + bm,
        gm: kb + bm - c.kg_eff,
        gm_solid: kb + bm - kg_solid,
    }
}

/// The warning of a negative initial stability (`gm` ≤ 0), with the angle of loll if the
/// curve has one.
fn loll_warning(gm: f64, loll_deg: Option<f64>) -> Option<String> {
    (gm <= 0.0).then(|| match loll_deg {
        Some(l) => format!("negative initial stability: GM_eff = {gm:.3} m; the ship lolls to {l:.2}°"),
        None => format!(
            "negative initial stability: GM_eff = {gm:.3} m, and GZ stays negative up to the last heel (no angle of loll)"
        ),
    })
}

impl Kind for StabilityKind {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let h = hull::read(ctx, &key::LPP_M)?;
        let loading = hull::loading(ctx, &h, [&key::DISPLACEMENT_T, &key::KG_M, &key::LCG_M])?;
        let HullIn {
            afloat,
            stations: at,
            source,
        } = h;
        let lpp = afloat.lpp;
        let steps = ctx.num(&key::HYDROSTATICS_STEPS)?;
        if steps.fract() != 0.0 {
            return Err(vec![ctx.at(
                &key::HYDROSTATICS_STEPS,
                format!("'hydrostatics_steps' must be a whole number, found {steps}"),
            )]);
        }
        let wind = match (
            ctx.params.num(&key::WINDAGE_AREA_M2),
            ctx.params.num(&key::WINDAGE_LEVER_M),
        ) {
            (Some(area), Some(lever)) => Some(WindIn {
                area,
                lever,
                bilge_keel_area: ctx.num(&key::BILGE_KEEL_AREA_M2)?,
                sharp_bilge: ctx.switch(&key::SHARP_BILGE)?,
                waterline_length: ctx.params.num(&key::WATERLINE_LENGTH_M),
                pressure: ctx.num(&key::WIND_PRESSURE_PA)?,
            }),
            (None, None) => None,
            (Some(_), None) => {
                return Err(vec![ctx.at(
                    &key::WINDAGE_LEVER_M,
                    "the weather criterion needs 'windage_lever_m' with 'windage_area_m2'",
                )])
            }
            (None, Some(_)) => {
                return Err(vec![ctx.at(
                    &key::WINDAGE_AREA_M2,
                    "the weather criterion needs 'windage_area_m2' with 'windage_lever_m'",
                )])
            }
        };
        let (waves, waves_default) = read_waves(ctx, lpp)?;
        let cross = read_cross(ctx)?;
        if waves_default {
            ctx.notes.log.push(format!(
                "waves for GZ: none given; λ = Lpp = {lpp} m, H = Lpp/20 = {} m, crest and trough amidships",
                lpp / 20.0
            ));
        }
        Ok(Input {
            afloat,
            loading,
            stations: at,
            source,
            heel_max: ctx.num(&key::HEEL_MAX_DEG)?,
            heel_step: ctx.num(&key::HEEL_STEP_DEG)?,
            hydro: (
                ctx.params.num(&key::HYDROSTATICS_FROM_M),
                ctx.params.num(&key::HYDROSTATICS_TO_M),
                steps as usize,
            ),
            waves,
            cross,
            wind,
            downflooding: ctx.params.num(&key::DOWNFLOODING_ANGLE_DEG),
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        // the hull's models fail on the hull and its loading: at the offsets (a JSON
        // document's /sheets/Hull offsets, or the --hull CSV)
        let fail = |e: crate::models::ModelError| {
            vec![Problem::sheet(
                &input.source,
                format!("{e} (check the offsets and the loading)"),
            )]
        };
        let c = Condition::new(input.afloat.clone(), input.loading).map_err(fail)?;
        let a = &c.afloat;
        let lpp = a.lpp;
        let level = a.particulars(c.level_draught).map_err(fail)?;
        let up = &c.upright;
        let upright = upright_of(&c, input.loading.kg);
        notes
            .warnings
            .extend(decks_under_water(input, (up.d, up.tau), a.x_ref));
        let reach = input.heel_max.max(90.0);
        let deck_edge = c.deck_edge_angle(reach).map_err(fail)?;
        let waterline_length = waterline_length(&c, input);
        let particulars = stability::Particulars {
            displacement: input.loading.displacement,
            gm: upright.gm,
            draught: level.draught,
            breadth: level.breadth,
            cb: level.cb,
            kg: c.kg_eff,
            deck_edge_deg: deck_edge,
            downflooding_deg: input.downflooding,
        };
        let wind = input.wind.map(|w| Wind {
            area: w.area,
            lever: w.lever,
            pressure: w.pressure,
            bilge_keel_area: w.bilge_keel_area,
            sharp_bilge: w.sharp_bilge,
            waterline_length: w.waterline_length.unwrap_or(waterline_length),
        });
        let mut start = (up.d, up.tau);
        let mut gz = |x: f64| -> Result<f64, crate::models::ModelError> {
            let r = c.righting(x, None, Some(start))?;
            start = (r.balance.d, r.balance.tau);
            Ok(r.gz)
        };
        let assessment = stability::assess(&mut gz, &particulars, wind.as_ref(), input.heel_max)
            .map_err(fail)?;
        notes.warnings.extend(assessment.warnings.iter().cloned());
        notes
            .warnings
            .extend(loll_warning(upright.gm, assessment.loll_deg));
        // the reported curve: the regular heels and the criteria's angles
        let regular = heel_grid(input.heel_max, input.heel_step);
        let heels = reported_heels(input, &regular, &assessment.points);
        let rad: Vec<f64> = heels.iter().map(|d| d.to_radians()).collect();
        let curve: Vec<GzRow> = c
            .curve(&rad, None)
            .map_err(fail)?
            .iter()
            .map(|r| gz_row(r, lpp))
            .collect();
        let (in_waves, cross) = waves_and_cross(&c, input, &regular).map_err(fail)?;
        let hydrostatics = hydrostatics_table(&c, input, notes).map_err(fail)?;
        Ok(Output {
            level,
            upright,
            hydrostatics,
            curve,
            in_waves,
            cross,
            assessment,
            deck_edge,
            waterline_length,
            downflooding: input.downflooding,
            lpp,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let note = format!(
            "Δ {} t, KG {} m",
            crate::kinds::common::scatter::trimmed(input.loading.displacement, 1),
            crate::kinds::common::scatter::trimmed(input.loading.kg, 3)
        );
        let mut parts = vec![
            Part::Sheet(gz_chart_sheet(input, o, &note)),
            Part::Sheet(body_plan_sheet(input)),
        ];
        parts.push(Part::Table(
            table("gz_curve", GZ_COLUMNS, &o.curve),
            Vec::new(),
        ));
        parts.push(Part::Table(
            table("hydrostatics", HYDRO_COLUMNS, &o.hydrostatics),
            curves_of_form(),
        ));
        let waves_rows: Vec<(usize, LongWave, GzRow)> = o
            .in_waves
            .iter()
            .flat_map(|(c, w, rows)| rows.iter().map(move |r| (*c, *w, *r)))
            .collect();
        parts.push(Part::Sheet(waves_chart_sheet(input, o, &note)));
        parts.push(Part::Table(
            table("gz_in_waves", WAVES_COLUMNS, &waves_rows),
            Vec::new(),
        ));
        if !o.cross.is_empty() {
            parts.push(Part::Table(
                table("cross_curves", CROSS_COLUMNS, &o.cross),
                Vec::new(),
            ));
            parts.push(Part::Sheet(cross_chart_sheet(input, o)));
        }
        Report {
            parts,
            condition: condition_lines(input),
            condition_keys: &[
                key::FREE_SURFACE_M,
                key::LCG_M,
                key::TRIM_MODE,
                key::WATER_DENSITY_T_M3,
            ],
            headline: &[
                "draught_m",
                "trim_m",
                "kb_m",
                "bm_m",
                "km_m",
                "gm_m",
                "gz_max_m",
                "gz_max_angle_deg",
                "vanishing_angle_deg",
                "deck_edge_angle_deg",
                "is_code_ok",
            ],
            // the tables' charts (the curves of form) are the hull's, not the loading condition's: no
            // condition in their titles
            chart_note: String::new(),
            checks: checks(o),
            ..Report::default()
        }
    }

    fn template() -> Vec<SheetOut> {
        Self::template_sheets()
    }
}

/// The waterline length: between the first and the last stations the upright waterline cuts
/// (their sections reach below and above it), zero-breadth stations included.
fn waterline_length(c: &Condition, input: &Input) -> f64 {
    let up = &c.upright;
    let cut: Vec<f64> = c
        .afloat
        .hull
        .keels()
        .zip(&input.stations)
        .filter(|((x, keel), s)| {
            let w = up.d + up.tau * (x - c.afloat.x_ref);
            *keel <= w && s.deck_z >= w
        })
        .map(|((x, _), _)| x)
        .collect();
    match (cut.first(), cut.last()) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    }
}

/// The upright hydrostatics table over the draught range.
fn hydrostatics_table(
    c: &Condition,
    input: &Input,
    notes: &mut Notes,
) -> Result<Vec<Particulars>, crate::models::ModelError> {
    let t = c.level_draught;
    let lowest_deck = input
        .stations
        .iter()
        .map(|s| s.deck_z)
        .fold(f64::INFINITY, f64::min);
    let from = input.hydro.0.unwrap_or(0.5 * t);
    let to = input.hydro.1.unwrap_or((1.5 * t).min(lowest_deck));
    let n = input.hydro.2.max(2);
    let (from, to) = if to > from { (from, to) } else { (to, from) };
    let keel = c
        .afloat
        .hull
        .keels()
        .map(|(_, z)| z)
        .fold(f64::INFINITY, f64::min);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let d = from + (to - from) * i as f64 / (n - 1) as f64;
        if d <= keel {
            continue;
        }
        out.push(c.afloat.particulars(d)?);
    }
    notes.log.push(format!(
        "hydrostatics: {} draughts from {from:.3} to {to:.3} m, level keel (T = {t:.4} m at Δ)",
        out.len()
    ));
    Ok(out)
}

/// The criteria for the Summary: value, requirement, margin, verdict.
fn checks(o: &Output) -> Vec<Check> {
    let mut out: Vec<Check> = o.assessment.general.iter().map(check).collect();
    if let Some(w) = &o.assessment.weather {
        out.push(check(&w.wind_heel));
        let mut areas = check(&w.areas);
        areas.limit = match w.area_a {
            Some(a) => format!("≥ area a = {a:.4} m·rad"),
            None => "≥ area a".into(),
        };
        out.push(areas);
    }
    out
}

fn check(c: &Criterion) -> Check {
    let unit = if c.key.ends_with("_deg") {
        "°"
    } else if c.key.ends_with("_m_rad") {
        " m·rad"
    } else {
        " m"
    };
    let limit = format!(
        "{} {}{unit}",
        if c.at_least { "≥" } else { "≤" },
        crate::kinds::common::scatter::trimmed(c.required, 4)
    );
    let what = if c.note.is_empty() {
        c.what.to_string()
    } else {
        format!("{} ({})", c.what, c.note)
    };
    Check {
        what,
        limit,
        share: None,
        pass: c.pass,
        required: None,
        governing: false,
        value: c.value,
        margin: c.margin(),
    }
}

const WAVES_COLUMNS: &[Col<(usize, LongWave, GzRow)>] = &[
    Col::new("case", |(c, _, _)| num(*c as f64)),
    Col::new("wave_length_m", |(_, w, _)| num(w.length)),
    Col::new("wave_height_m", |(_, w, _)| num(w.height)),
    Col::new("crest_x_m", |(_, w, _)| num(w.crest_x)),
    Col::new("heel_deg", |(_, _, r)| num(r.heel_deg)),
    Col::new("gz_m", |(_, _, r)| num(r.gz)),
    Col::new("waterline_m", |(_, _, r)| num(r.d)),
    Col::new("trim_m", |(_, _, r)| num(r.trim)),
];

const CROSS_COLUMNS: &[Col<(f64, f64, f64)>] = &[
    Col::new("displacement_t", |(d, _, _)| num(*d)),
    Col::new("heel_deg", |(_, h, _)| num(*h)),
    Col::new("kn_m", |(_, _, k)| num(*k)),
];

/// The curves of form against draught.
fn curves_of_form() -> Vec<Chart> {
    let chart = |title: &str, y: &str, series: Vec<(String, &'static str)>| Chart {
        kind: ChartKind::Lines,
        title: title.to_string(),
        x_title: "draught d (m)".into(),
        y_title: y.to_string(),
        x: "draught_m",
        series,
        log_y: false,
        anchor: (1, 0),
        ..Chart::default()
    };
    vec![
        chart(
            "Curves of form: displacement",
            "displacement Δ (t)",
            vec![("Δ".into(), "displacement_t")],
        ),
        chart(
            "Curves of form: KB, BM, KM",
            "height (m)",
            vec![
                ("KB".into(), "kb_m"),
                ("BM".into(), "bm_m"),
                ("KM".into(), "km_m"),
            ],
        ),
        chart(
            "Curves of form: LCB and LCF",
            "from the AP (m)",
            vec![("LCB".into(), "lcb_m"), ("LCF".into(), "lcf_m")],
        ),
        chart(
            "Curves of form: coefficients",
            "coefficient (—)",
            vec![
                ("C_B".into(), "cb"),
                ("C_WP".into(), "cwp"),
                ("C_M".into(), "cm"),
                ("C_P".into(), "cp"),
            ],
        ),
        chart(
            "Curves of form: TPC",
            "tonnes per cm immersion TPC (t/cm)",
            vec![("TPC".into(), "tpc_t_cm")],
        ),
    ]
}

/// The criteria's angles marked on the GZ chart, (name, heel in degrees): 30°, 40°, the
/// downflooding angle, the deck-edge angle and the angle of vanishing stability.
fn angle_marks(o: &Output) -> Vec<(String, f64)> {
    let mut marks: Vec<(String, f64)> = vec![("30°".into(), 30.0), ("40°".into(), 40.0)];
    if let Some(f) = o.downflooding {
        marks.push((format!("φ_f {f:.1}°"), f));
    }
    if let Some(d) = o.deck_edge {
        marks.push((format!("deck edge {d:.1}°"), d));
    }
    if let Some(v) = o.assessment.vanishing_deg {
        marks.push((format!("vanishing {v:.1}°"), v));
    }
    marks
}

/// One line of the GZ chart: its name, points (heel in degrees, metres) and style.
struct GzLine {
    name: String,
    points: Vec<(f64, f64)>,
    style: SeriesStyle,
}

impl GzLine {
    fn new(name: String, points: Vec<(f64, f64)>, style: SeriesStyle) -> Self {
        Self {
            name,
            points,
            style,
        }
    }
}

/// The lines of the GZ chart, each as (name, points (heel in degrees, metres), style): GZ,
/// the GM line, the criteria's angles up to the curve (dashed), and with the weather
/// criterion the levers l_w1 and l_w2 (dashed) and the areas a and b hatched.
fn gz_chart_lines(input: &Input, o: &Output) -> Vec<GzLine> {
    let a = &o.assessment;
    let deg = |pts: &[(f64, f64)]| -> Vec<(f64, f64)> {
        pts.iter().map(|(x, y)| (x.to_degrees(), *y)).collect()
    };
    let end = a.points.last().map_or(90.0, |p| p.0.to_degrees());
    let curve: Vec<(f64, f64)> = deg(&a.points)
        .into_iter()
        .filter(|(x, _)| *x <= input.heel_max.max(50.0) + 1e-9)
        .collect();
    let gm = o.upright.gm;
    let mut series: Vec<GzLine> = Vec::new();
    series.push(GzLine::new(
        "GZ (m)".into(),
        curve.clone(),
        SeriesStyle::Plain,
    ));
    series.push(GzLine::new(
        format!("GM = {gm:.3} m at 1 rad"),
        vec![(0.0, 0.0), (180.0 / std::f64::consts::PI, gm)],
        SeriesStyle::Plain,
    ));
    let gz_at = |x: f64| -> f64 {
        curve
            .windows(2)
            .find(|w| w[0].0 <= x && x <= w[1].0)
            .map_or(0.0, |w| {
                let f = if w[1].0 > w[0].0 {
                    (x - w[0].0) / (w[1].0 - w[0].0)
                } else {
                    0.0
                };
                w[0].1 + f * (w[1].1 - w[0].1)
            })
    };
    for (name, x) in angle_marks(o).into_iter().filter(|(_, x)| *x <= end) {
        series.push(GzLine::new(
            name,
            vec![(x, 0.0), (x, gz_at(x))],
            SeriesStyle::Criterion,
        ));
    }
    if let Some(w) = &a.weather {
        let top = end.min(input.heel_max.max(50.0));
        let from = w
            .wind_heel_deg
            .zip(w.roll_back_deg)
            .map_or(0.0, |(p0, p1)| (p0 - p1).min(0.0));
        series.push(GzLine::new(
            format!("l_w1 = {:.3} m", w.lever_steady),
            vec![(from, w.lever_steady), (top, w.lever_steady)],
            SeriesStyle::Criterion,
        ));
        series.push(GzLine::new(
            format!("l_w2 = {:.3} m", w.lever_gust),
            vec![(from, w.lever_gust), (top, w.lever_gust)],
            SeriesStyle::Criterion,
        ));
        // area a: from φ_0 − φ_1 (the curve mirrored) to φ_c1, between l_w2 and GZ; each area
        // drawn as one line hatching it (up and down between the lever and the curve)
        let odd = |x: f64| if x < 0.0 { -gz_at(-x) } else { gz_at(x) };
        if let (Some(p0), Some(p1), Some(c1)) = (w.wind_heel_deg, w.roll_back_deg, w.phi_c1_deg) {
            series.push(GzLine::new(
                format!("area a = {:.4} m·rad", w.area_a.unwrap_or(f64::NAN)),
                hatch(p0 - p1, c1, w.lever_gust, &odd),
                SeriesStyle::Plain,
            ));
        }
        if let (Some(c1), Some(p2)) = (w.phi_c1_deg, w.phi2_deg) {
            if p2 > c1 {
                series.push(GzLine::new(
                    format!("area b = {:.4} m·rad", w.area_b.unwrap_or(f64::NAN)),
                    hatch(c1, p2, w.lever_gust, &odd),
                    SeriesStyle::Plain,
                ));
            }
        }
    }
    series
}

/// The GZ curve with the GM line, the criteria's angles, the wind levers and the weather
/// criterion's areas a and b, on a sheet with the chart's data.
fn gz_chart_sheet(input: &Input, o: &Output, note: &str) -> SheetOut {
    let mut s = SheetOut::new("GZ and criteria");
    s.put(
        0,
        0,
        CellOut::new(
            "The righting arm GZ of the loading condition (calm water, balanced in heave and trim at every heel), the GM line, the criteria's angles and, with the weather criterion, the wind levers and the areas a and b. The chart's data below (grey).",
            Fill::Guidance,
        ),
    );
    let series = gz_chart_lines(input, o);
    // the chart's data below it: one block of rows per line (name, heel, value)
    let data_row0 = 30u32;
    s.put(
        data_row0,
        0,
        CellOut::new(
            "the chart's data: one block of rows per line",
            Fill::Guidance,
        ),
    );
    for (c, h) in ["line", "heel_deg", "value"].iter().enumerate() {
        s.put(
            data_row0 + 1,
            c as u16,
            CellOut::new(*h, Fill::Guidance).bold(),
        );
    }
    let mut row = data_row0 + 2;
    let mut chart_series = Vec::new();
    let mut series_rows = Vec::new();
    let mut styles = Vec::new();
    for GzLine {
        name,
        points: pts,
        style,
    } in &series
    {
        styles.push(*style);
        let first = row;
        for (x, y) in pts {
            s.put(row, 0, CellOut::new(name.as_str(), Fill::Intermediate));
            s.put(row, 1, CellOut::new(Out::Number(*x), Fill::Intermediate));
            s.put(row, 2, CellOut::new(Out::Number(*y), Fill::Intermediate));
            row += 1;
        }
        chart_series.push((name.clone(), 2u16));
        series_rows.push((first, row.saturating_sub(1).max(first)));
    }
    s.charts.push(ChartOut {
        kind: ChartKind::Lines,
        title: format!("GZ and the IS Code criteria ({note})"),
        x_title: "heel φ (deg)".into(),
        y_title: "GZ, levers (m)".into(),
        x_col: 1,
        series: chart_series,
        rows: (data_row0 + 2, data_row0 + 2),
        log_y: false,
        anchor: (2, 0),
        series_rows,
        data_sheet: None,
        series_x: Vec::new(),
        size: Some((860, 520)),
        y_range: (None, None),
        styles,
        ..ChartOut::default()
    });
    s.widths = vec![(0, 28.0), (1, 10.0), (2, 12.0)];
    s.print_rows = Some(data_row0);
    s
}

/// The body plan: the sections as the offsets give them, the aft body on the left (−y), the
/// fore body on the right, each station a line (the stations separated by a blank row).
fn body_plan_sheet(input: &Input) -> SheetOut {
    let mut s = SheetOut::new("body plan");
    s.put(
        0,
        0,
        CellOut::new(
            "The body plan of the offsets: the stations aft of midship drawn to the left, those forward to the right (half-breadth y against z). The chart's data below (grey).",
            Fill::Guidance,
        ),
    );
    let r0 = 30u32;
    for (c, h) in ["station_x_m", "y_m", "z_aft_m", "z_fore_m"]
        .iter()
        .enumerate()
    {
        s.put(r0, c as u16, CellOut::new(*h, Fill::Guidance).bold());
    }
    let mut row = r0 + 1;
    let x_ref = input.afloat.x_ref;
    let xs: Vec<f64> = input.afloat.hull.xs().collect();
    for (i, x) in xs.iter().enumerate() {
        let fore = *x >= x_ref;
        for k in 0.. {
            let Some((y, z)) = input.afloat.hull.offset(i, k) else {
                break;
            };
            let (y, col) = if fore { (y, 3) } else { (-y, 2) };
            s.put(row, 0, CellOut::new(Out::Number(*x), Fill::Intermediate));
            s.put(row, 1, CellOut::new(Out::Number(y), Fill::Intermediate));
            s.put(row, col, CellOut::new(Out::Number(z), Fill::Intermediate));
            row += 1;
        }
        // a blank row: the line of the next station starts anew
        row += 1;
    }
    s.charts.push(ChartOut {
        kind: ChartKind::Lines,
        title: format!("Body plan ({} stations)", xs.len()),
        x_title: "y (m): aft body to the left, fore body to the right".into(),
        y_title: "z above the baseline (m)".into(),
        x_col: 1,
        series: vec![("aft body".into(), 2), ("fore body".into(), 3)],
        rows: (r0 + 1, row.saturating_sub(1)),
        log_y: false,
        anchor: (2, 0),
        series_rows: Vec::new(),
        data_sheet: None,
        series_x: Vec::new(),
        size: Some((720, 520)),
        y_range: (None, None),
        ..ChartOut::default()
    });
    s.widths = vec![(0, 12.0), (1, 10.0), (2, 10.0), (3, 10.0)];
    s.print_rows = Some(r0);
    s
}

/// A line that hatches the region between the level `level` and the curve `f` from `from`
/// to `to` (deg): up and down every half degree, along the boundaries between.
fn hatch(from: f64, to: f64, level: f64, f: &dyn Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let n = ((to - from) / 0.5).ceil().max(1.0) as usize;
    let mut out = Vec::with_capacity(2 * n + 3);
    for i in 0..=n {
        let x = from + (to - from) * i as f64 / n as f64;
        let (a, b) = (level, f(x));
        if i % 2 == 0 {
            out.push((x, a));
            out.push((x, b));
        } else {
            out.push((x, b));
            out.push((x, a));
        }
    }
    out
}

/// GZ in calm water and in each wave of `Waves for GZ`, against the heel.
fn waves_chart_sheet(input: &Input, o: &Output, note: &str) -> SheetOut {
    let mut s = SheetOut::new("GZ in waves chart");
    s.put(
        0,
        0,
        CellOut::new(
            "GZ in calm water and on each static wave along the ship (balanced in heave and trim on the wave); the data in the table gz_in_waves and below (grey).",
            Fill::Guidance,
        ),
    );
    let calm: Vec<&GzRow> = o
        .curve
        .iter()
        .filter(|r| {
            input.heel_step > 0.0 && {
                let k = r.heel_deg / input.heel_step;
                (k - k.round()).abs() < 1e-9 || (r.heel_deg - input.heel_max).abs() < 1e-9
            }
        })
        .collect();
    let r0 = 24u32;
    s.put(r0, 0, CellOut::new("heel_deg", Fill::Guidance).bold());
    s.put(r0, 1, CellOut::new("calm water", Fill::Guidance).bold());
    for (i, r) in calm.iter().enumerate() {
        s.put(
            r0 + 1 + i as u32,
            0,
            CellOut::new(Out::Number(r.heel_deg), Fill::Intermediate),
        );
        s.put(
            r0 + 1 + i as u32,
            1,
            CellOut::new(Out::Number(r.gz), Fill::Intermediate),
        );
    }
    let mut series = vec![("calm water".to_string(), 1u16)];
    for (k, (case, w, rows)) in o.in_waves.iter().enumerate() {
        let col = 2 + k as u16;
        let name = wave_name(*case, w, o.lpp);
        s.put(r0, col, CellOut::new(name.as_str(), Fill::Guidance).bold());
        for (i, r) in rows.iter().enumerate() {
            s.put(
                r0 + 1 + i as u32,
                col,
                CellOut::new(Out::Number(r.gz), Fill::Intermediate),
            );
        }
        series.push((name, col));
    }
    let n = calm.len().max(1) as u32;
    s.charts.push(ChartOut {
        kind: ChartKind::Lines,
        title: format!("GZ in calm water and in waves ({note})"),
        x_title: "heel φ (deg)".into(),
        y_title: "GZ (m)".into(),
        x_col: 0,
        series,
        rows: (r0 + 1, r0 + n),
        log_y: false,
        anchor: (2, 0),
        series_rows: Vec::new(),
        data_sheet: None,
        series_x: Vec::new(),
        size: Some((800, 440)),
        y_range: (None, None),
        ..ChartOut::default()
    });
    s.widths = vec![(0, 10.0), (1, 12.0)];
    s.print_rows = Some(r0);
    s
}

/// A wave in words: the crest or trough amidships, or where the crest is.
fn wave_name(case: usize, w: &LongWave, lpp: f64) -> String {
    let x_ref = lpp / 2.0;
    let rel = (w.crest_x - x_ref).rem_euclid(w.length);
    let place = if rel.abs() < 1e-9 || (w.length - rel).abs() < 1e-9 {
        "crest amidships".to_string()
    } else if (rel - w.length / 2.0).abs() < 1e-9 {
        "trough amidships".to_string()
    } else {
        format!("crest at x {} m", w.crest_x)
    };
    format!(
        "{case}: λ {} m, H {} m, {place}",
        crate::kinds::common::scatter::trimmed(w.length, 2),
        crate::kinds::common::scatter::trimmed(w.height, 3)
    )
}

/// The cross curves KN against displacement, one line per heel (from the table's rows).
fn cross_chart_sheet(input: &Input, o: &Output) -> SheetOut {
    let nd = input.cross.len() as u32;
    let heels: Vec<f64> = o
        .cross
        .iter()
        .map(|(_, h, _)| *h)
        .fold(Vec::new(), |mut v, h| {
            if v.last() != Some(&h) {
                v.push(h);
            }
            v
        });
    let shown: Vec<(usize, f64)> = heels
        .iter()
        .copied()
        .enumerate()
        .filter(|(_, h)| *h > 0.0 && (h % 10.0).abs() < 1e-9)
        .collect();
    let series = shown
        .iter()
        .map(|(i, h)| {
            let first = 1 + *i as u32 * nd;
            (format!("{h}°"), 2u16, (first, first + nd - 1))
        })
        .collect();
    super::driver::sheets::block_chart_sheet(
        "cross_curves charts",
        "Cross curves of stability: KN against displacement, one line per heel (every 10°), free trim with LCG at each displacement's level-keel LCB; the data on the sheet cross_curves.",
        "cross_curves",
        "displacement Δ (t)",
        vec![super::driver::sheets::BlockChart {
            title: "Cross curves KN".into(),
            y_title: "KN (m)".into(),
            x_col: 0,
            series,
        }],
    )
}

/// The template's offsets as the list examples.
pub fn template_hull_rows() -> Vec<[f64; 3]> {
    template_offsets()
        .iter()
        .flat_map(|s| s.offsets.iter().map(move |p| [s.x, p[1], p[0]]))
        .collect()
}

impl StabilityKind {
    /// The template: the schema's sheets with the frigate form's offsets in `Hull offsets`.
    pub fn template_sheets() -> Vec<SheetOut> {
        let mut sheets = super::driver::default_template(SHEETS);
        if let Some(h) = sheets.iter_mut().find(|s| s.name == HULL_SHEET) {
            fill_offsets(h, &template_hull_rows());
        }
        sheets
    }
}

/// Writes offsets rows under the header of a rendered `Hull offsets` sheet.
fn fill_offsets(s: &mut SheetOut, rows: &[[f64; 3]]) {
    let header = s
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("x_m".into()))
        .map(|(r, _, _)| *r)
        .unwrap_or(3);
    s.cells.retain(|(r, _, _)| *r <= header);
    s.validations.retain(|(r, _, _)| *r <= header);
    for (i, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            // the offsets as the generator gives them, to 4 decimals (0.1 mm)
            let v = (v * 1e4).round() / 1e4;
            s.put(
                header + 1 + i as u32,
                c as u16,
                CellOut::new(Out::Number(v), Fill::Input),
            );
        }
    }
}
