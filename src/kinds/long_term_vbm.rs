//! Kind `long-term-vbm`: long-term distribution of the midship vertical wave bending moment
//! over an operational profile and a scatter diagram (docs/WORKBOOKS.md §2, docs/models/long_term.md).

use super::common::scatter::normalise_matrix;
use super::common::ship::block_coefficient;
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Record, Row,
    SheetSpec, Ty, ANY, NONNEG, POS,
};
use super::driver::types::KindInfo;
use super::driver::{
    num, table, Chart, Col, Fmt, Kind, Line, Notes, Part, ReadCtx, Report, Reported, ResultRow,
};
use crate::engine::Quantities;
use crate::models::availability::Scatter;
use crate::models::cfe::{RollModel, Ship, ShipParticulars, SmithFactor};
use crate::models::long_term::{
    hog_sag_epsilon, iacs_rule_moments, level_with_slope, vbm_unit_moments_many, Component,
    Mixture, Weibull,
};
use crate::models::short_term::Spreading;
use crate::models::waves::{peak, Moments, SpectrumShape};
use crate::workbook::problem::ok_unless;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::ChartKind;
use crate::workbook::Problem;

/// The models the kind calls.
#[rustfmt::skip]
const MODELS: &[&str] = &["wave-spectrum", "encounter-frequency", "spectral-moments", "cfe-vbm", "short-term-peaks", "long-term-vbm", "hog-sag-e", "whipping-e", "iacs-s11"];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "long-term-vbm",
    "Long term VBM",
    "long-term vertical wave bending moment amidships (S@S long-term loading)",
    SHEETS,
    MODELS,
);

/// The kind.
pub struct LongTermVbm;

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::common::keys;
    
    use crate::kinds::driver::sheet_spec::Param;
    pub const LPP_M: Param = keys::LPP_M.example(X::Num(175.0), "S175");
    pub const BREADTH_M: Param = keys::BREADTH_M.example(X::Num(25.4), "S175");
    pub const DRAUGHT_M: Param = keys::DRAUGHT_M.example(X::Num(9.5), "S175");
    pub const DISPLACEMENT_T: Param = keys::DISPLACEMENT_T.example(X::Empty, "give this or block_coefficient");
    pub const BLOCK_COEFFICIENT: Param = keys::BLOCK_COEFFICIENT.example(X::Num(0.572), "S175");
    pub const SMITH_FACTOR: Param = keys::SMITH_FACTOR.example(X::Text("full"), "");
    pub const SPREADING: Param = keys::SPREADING.example(X::Text("long-crested"), "");
    pub const GAMMA: Param = keys::GAMMA.example(X::Num(1.0), "");
    pub const OPERATIONAL_YEARS: Param = Param::new("operational_years", "operational time", "years", POS, D::Num(20.0)).example(X::Num(20.0), "");
    pub const WEATHER_ROUTING_FACTOR: Param = Param::new("weather_routing_factor", "weather-routing factor w on every linear moment (1 = none)", "—", Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)), D::Num(1.0)).example(X::Num(1.0), "").plausible(0.01, 1.0);
    pub const BOW_FLARE_COEFFICIENT: Param = Param::new("bow_flare_coefficient", "bow-flare increase of the sag/hog ratio", "—", NONNEG, D::Num(0.0)).example(X::Num(0.0), "[E] 0 = IACS rule ratio");
    pub const WHIPPING_PEAK_FRACTION: Param = Param::new("whipping_peak_fraction", "fraction of peaks with whipping r_w", "—", Ty::Number(Bound::Incl(0.0), Bound::Incl(1.0)), D::Num(0.0)).example(X::Num(0.1), "[E] assumed");
    pub const WHIPPING_STD_RATIO: Param = Param::new("whipping_std_ratio", "whipping σ ÷ wave σ of the same condition s_w", "—", NONNEG, D::Num(0.0)).example(X::Num(0.5), "[E] assumed");
    pub const CHECK_HS_M: Param = Param::new("check_hs_m", "check sea state Hs", "m", POS, D::Required).plausible(0.0, 30.0).example(X::Num(8.5), "");
    pub const CHECK_TZ_S: Param = Param::new("check_tz_s", "check sea state Tz", "s", POS, D::Required).plausible(1.0, 30.0).example(X::Num(9.5), "");
    pub const CHECK_SPEED_KN: Param = Param::new("check_speed_kn", "check speed", "kn", NONNEG, D::Required).plausible(0.0, 80.0).example(X::Num(10.0), "");
    pub const PEAK_VBM_MNM: Param = Param::new("peak_vbm_mnm", "reference moment 'Peak' for Q and P_max", "MN·m", POS, D::Computed("the IACS hogging moment; required when Lpp < 90 m"));
}

#[rustfmt::skip]
const ROWS: &[Row] = &[
    Row::Section("Ship (S175-like container ship)"),
    key::LPP_M.row(),
    key::BREADTH_M.row(),
    key::DRAUGHT_M.row(),
    key::DISPLACEMENT_T.row(),
    key::BLOCK_COEFFICIENT.row(),
    key::SMITH_FACTOR.row(),
    key::SPREADING.row(),
    key::GAMMA.row(),
    Row::Section("Operation"),
    key::OPERATIONAL_YEARS.row(),
    key::WEATHER_ROUTING_FACTOR.row(),
    Row::Section("Non-linear and whipping effects [E]"),
    key::BOW_FLARE_COEFFICIENT.row(),
    key::WHIPPING_PEAK_FRACTION.row(),
    key::WHIPPING_STD_RATIO.row(),
    Row::Section("Check sea state and reference moment"),
    key::CHECK_HS_M.row(),
    key::CHECK_TZ_S.row(),
    key::CHECK_SPEED_KN.row(),
    key::PEAK_VBM_MNM.row(),
];

/// The columns of the list `PROFILE`, each declared once.
#[rustfmt::skip]
pub(crate) mod profile {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const HS_FROM_M: Column = col("hs_from_m", NONNEG, true, "m, band lower limit (included)");
    pub const HS_TO_M: Column = col("hs_to_m", POS, true, "m, band upper limit (excluded; the last band includes it)");
    pub const SPEED_KN: Column = col("speed_kn", NONNEG, true, "kn").plausible(0.0, 80.0);
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg (0 following, 180 head; the VBM is symmetric)");
    pub const PROBABILITY: Column = col("probability", ANY, true, "probability in the band");
}

#[rustfmt::skip]
const PROFILE: List = List {
    columns: &[profile::HS_FROM_M, profile::HS_TO_M, profile::SPEED_KN, profile::HEADING_DEG, profile::PROBABILITY],
    unique: &["hs_from_m", "hs_to_m", "speed_kn", "heading_deg"],
    examples: &PROFILE_EXAMPLES,
};

const fn profile_row(from: f64, to: f64, speed: f64, heading: f64, p: f64) -> [X; 5] {
    [
        X::Num(from),
        X::Num(to),
        X::Num(speed),
        X::Num(heading),
        X::Num(p),
    ]
}

/// S@S layout: 3 Hs bands × 4 speeds × 5 headings (0–180°), slower in heavier weather.
const PROFILE_ROWS: [[X; 5]; 60] = {
    let bands = [
        (0.0, 4.0, [0.6, 0.2, 0.1, 0.1]),
        (4.0, 8.0, [0.3, 0.4, 0.2, 0.1]),
        (8.0, 17.0, [0.1, 0.2, 0.4, 0.3]),
    ];
    let speeds = [20.0, 15.0, 10.0, 5.0];
    let mut out = [[X::Empty; 5]; 60];
    let mut i = 0;
    let mut b = 0;
    while b < 3 {
        let mut s = 0;
        while s < 4 {
            let mut h = 0;
            while h < 5 {
                out[i] = profile_row(
                    bands[b].0,
                    bands[b].1,
                    speeds[s],
                    45.0 * h as f64,
                    // a fifth to each heading (÷ 5, not × 0.2: 0.04, not 0.04000000000000001)
                    bands[b].2[s] / 5.0,
                );
                i += 1;
                h += 1;
            }
            s += 1;
        }
        b += 1;
    }
    out
};

const PROFILE_EXAMPLES: [&[X]; 60] = sheet_spec::example_refs(&PROFILE_ROWS);

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Long term VBM",
        required: true,
        guidance: &[
            "seakeep long-term vertical wave bending moment amidships (S@S long-term loading workbook)",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. VBM values are positive magnitudes in MN·m.",
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(ROWS, None),
    },
    SheetSpec {
        name: "Operational profile",
        required: true,
        guidance: &["For each Hs band (hs_from ≤ Hs < hs_to; the last band includes its top) the probabilities of each (speed, heading) pair, summing to 1 in the band (normalised with a warning)."],
        content: Content::List(PROFILE),
    },
    SheetSpec {
        name: "Scatter diag.",
        required: true,
        guidance: &["Scatter diagram Hs (m) × Tz (s), probabilities or counts (normalised to 1 with a warning). Default: IACS Rec. 34 North Atlantic (per 100 000)."],
        content: Content::Matrix(MatrixSpec { corner: "Hs \\ Tz", accepts: &[PeriodKind::Tz], template_csv: include_str!("../../data/iacs_rec34_north_atlantic.csv") }),
    },
    sheet_spec::FORMULAS_SHEET,
];

/// A ship for the VBM alone: the closed-form VBM needs Lpp, B0, T, C_B and the Smith factor;
/// the roll and stability particulars are placeholders that no VBM result uses.
fn vbm_ship(
    l: f64,
    b: f64,
    t: f64,
    cb: f64,
    smith: SmithFactor,
) -> Result<Ship, crate::models::ModelError> {
    Ship::new(ShipParticulars {
        lpp: l,
        breadth: b,
        draught: t,
        block_coefficient: cb,
        waterplane_coefficient: (1.0 + 2.0 * cb) / 3.0,
        gm: 1.0,
        kg: t,
        roll_period: 10.0,
        roll_split: 0.4_f64.min((1.0 + 2.0 * cb) / 3.0 * 0.9),
        roll_added_damping: 1.0,
        pitch_damping: 0.0,
        smith_factor: smith,
        roll_model: RollModel::Full,
        effective_wave_slope: None,
        lcg: None,
    })
}

struct Band {
    from: f64,
    to: f64,
    rows: Vec<(f64, f64, f64)>,
}

const PROFILE_SHEET: &str = "Operational profile";

/// Groups the profile into bands, checks overlaps and coverage, normalises each band.
fn bands(
    records: &[Record],
    hs: &[f64],
    row_has_p: &[bool],
    warnings: &mut Vec<String>,
) -> Result<Vec<Band>, Vec<Problem>> {
    let out = group_bands(records)?;
    let last_to = out.last().map_or(f64::NAN, |b| b.0.to);
    let uncovered: Vec<String> = hs
        .iter()
        .zip(row_has_p)
        .filter(|(h, p)| {
            **p && !out
                .iter()
                .any(|(b, _)| **h >= b.from && (**h < b.to || (b.to == last_to && **h <= b.to)))
        })
        .map(|(h, _)| format!("{h}"))
        .collect();
    if !uncovered.is_empty() {
        return Err(vec![Problem::sheet(PROFILE_SHEET, format!("no band covers the scatter rows Hs = {} m (bands must cover every Hs row with probability)", uncovered.join(", ")))]);
    }
    let mut bands = Vec::new();
    for (mut b, row) in out {
        let total: f64 = b.rows.iter().map(|r| r.2).sum();
        if total.is_nan() || total <= 0.0 {
            return Err(vec![Problem::cell(
                PROFILE_SHEET,
                row,
                4,
                format!("the band {}–{} m has only zero probabilities", b.from, b.to),
            )]);
        }
        if (total - 1.0).abs() > 1e-9 {
            warnings.push(format!(
                "{PROFILE_SHEET}: the band {}–{} m summed to {}; normalised to 1",
                b.from,
                b.to,
                (total * 1e10).round() / 1e10
            ));
            for r in &mut b.rows {
                r.2 /= total;
            }
        }
        bands.push(b);
    }
    Ok(bands)
}

/// The profile rows grouped by band (with the first row of each), sorted, without overlaps.
fn group_bands(records: &[Record]) -> Result<Vec<(Band, u32)>, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut out: Vec<(Band, u32)> = Vec::new();
    for r in records {
        let at = |c: u32, m: String| Problem::cell(PROFILE_SHEET, r.row, c, m);
        let need = |k: &Column| r.need(k, PROFILE_SHEET);
        let (from, to, pr) = match (
            need(&profile::HS_FROM_M),
            need(&profile::HS_TO_M),
            need(&profile::PROBABILITY),
        ) {
            (Ok(f), Ok(t), Ok(p)) => (f, t, p),
            (f, t, p) => {
                problems.extend([f.err(), t.err(), p.err()].into_iter().flatten());
                continue;
            }
        };
        if to <= from {
            problems.push(at(
                1,
                format!("hs_to_m {to} must be above hs_from_m {from}"),
            ));
            continue;
        }
        if pr < 0.0 {
            problems.push(at(4, format!("a probability must be ≥ 0, found {pr}")));
            continue;
        }
        let entry = (
            r.num(&profile::SPEED_KN).unwrap_or(0.0),
            r.num(&profile::HEADING_DEG)
                .unwrap_or(0.0)
                .rem_euclid(360.0),
            pr,
        );
        match out.iter_mut().find(|(b, _)| b.from == from && b.to == to) {
            Some((b, _)) => b.rows.push(entry),
            None => out.push((
                Band {
                    from,
                    to,
                    rows: vec![entry],
                },
                r.row,
            )),
        }
    }
    out.sort_by(|a, b| a.0.from.total_cmp(&b.0.from));
    for w in out.windows(2) {
        if w[1].0.from < w[0].0.to {
            problems.push(Problem::cell(
                PROFILE_SHEET,
                w[1].1,
                0,
                format!(
                    "the band {}–{} m overlaps the band {}–{} m (row {})",
                    w[1].0.from,
                    w[1].0.to,
                    w[0].0.from,
                    w[0].0.to,
                    w[0].1 + 1
                ),
            ));
        }
    }
    ok_unless(problems, out)
}

/// The typed input.
pub struct Input {
    ship: Ship,
    cb: f64,
    shape: SpectrumShape,
    spreading: Spreading,
    scatter: Scatter,
    bands: Vec<Band>,
    rule: Option<(f64, f64)>,
    peak_vbm: f64,
    peak_given: bool,
    check_speed: f64,
    check_tz: f64,
    check_hs: f64,
    routing: f64,
    years: f64,
    bow_flare: f64,
    whip_fraction: f64,
    whip_ratio: f64,
}

/// The most probable largest moments and their levels, N·m.
struct Levels {
    n: f64,
    most_probable: f64,
    at_1e8: f64,
    whipping: f64,
    eps: f64,
    q_peak: f64,
}

/// The models' output.
pub struct Output {
    weibull: Weibull,
    levels: Levels,
    check: Vec<(f64, Moments)>,
    exceedance: Vec<ExceedanceRow>,
    by_tz: Vec<(f64, f64, Option<f64>)>,
    by_cell: Vec<(f64, f64, f64, f64)>,
    rule: Option<(f64, f64)>,
    peak_vbm: f64,
    check_tz: f64,
}

impl Output {
    fn check_at(&self, h: f64) -> Option<&Moments> {
        self.check.iter().find(|(x, _)| *x == h).map(|(_, m)| m)
    }
    fn max_3h(&self, m: &Moments) -> f64 {
        peak(m.sigma(), 10_800.0 / self.check_tz).most_probable
    }
}

const RULE_NOTE: &str = "below 90 m the rule moments do not apply";

type R = ResultRow<Output>;
#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("n_peaks", "expected number of VBM peaks in the operational time", "—", Fmt::Real, |o| Some(o.levels.n)),
    R::new("q_individual_at_peak", "probability that an individual peak exceeds Peak, Q(Peak)", "—", Fmt::Probability, |o| Some(o.levels.q_peak)),
    R::new("q_weibull_at_peak", "Weibull fit at Peak", "—", Fmt::Probability, |o| Some(o.weibull.q(o.peak_vbm))),
    R::new("p_max_at_peak", "probability that the largest peak exceeds Peak, P_max(Peak)", "—", Fmt::Probability, |o| Some(1.0 - (-o.levels.n * o.levels.q_peak).exp())),
    R::new("vbm_most_probable_max_mnm", "most probable largest linear VBM in the operational time", "MN·m", Fmt::Real, |o| Some(o.levels.most_probable / 1e6)),
    R::new("vbm_1e8_mnm", "linear VBM at Q = 1e-8", "MN·m", Fmt::Real, |o| Some(o.levels.at_1e8 / 1e6)),
    R::new("weibull_scale_mnm", "Weibull scale M_c", "MN·m", Fmt::Real, |o| Some(o.weibull.scale / 1e6)),
    R::new("weibull_shape", "Weibull shape h", "—", Fmt::Real, |o| Some(o.weibull.shape)),
    R::new("weibull_residual", "RMS error of the Weibull fit in ln(−ln Q)", "—", Fmt::Real, |o| Some(o.weibull.residual)),
    R::new("vbm_sag_mnm", "most probable largest sagging moment (non-linear [E])", "MN·m", Fmt::Real, |o| Some(o.levels.most_probable * (1.0 + o.levels.eps) / 1e6)),
    R::new("vbm_hog_mnm", "most probable largest hogging moment (non-linear [E])", "MN·m", Fmt::Real, |o| Some(o.levels.most_probable * (1.0 - o.levels.eps) / 1e6)),
    R::new("vbm_whipping_mnm", "most probable largest VBM with whipping [E]", "MN·m", Fmt::Real, |o| Some(o.levels.whipping / 1e6)),
    R::new("rule_hog_mnm", "IACS UR S11 hogging wave moment", "MN·m", Fmt::Real, |o| o.rule.map(|r| r.0 / 1e3)).if_missing(RULE_NOTE),
    R::new("rule_sag_mnm", "IACS UR S11 sagging wave moment (magnitude)", "MN·m", Fmt::Real, |o| o.rule.map(|r| r.1 / 1e3)).if_missing(RULE_NOTE),
    R::new("check_sigma_head_mnm", "check sea state: RMS VBM in head seas", "MN·m", Fmt::Real, |o| o.check_at(180.0).map(|m| m.sigma() / 1e6)),
    R::new("check_sigma_following_mnm", "check sea state: RMS VBM in following seas", "MN·m", Fmt::Real, |o| o.check_at(0.0).map(|m| m.sigma() / 1e6)),
    R::new("check_max_3h_head_mnm", "check sea state: most probable 3-hour maximum in head seas", "MN·m", Fmt::Real, |o| o.check_at(180.0).map(|m| o.max_3h(m) / 1e6)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

/// One row of the `exceedance` table (moments in N·m).
struct ExceedanceRow {
    m: f64,
    q: f64,
    weibull: f64,
    sag: f64,
    hog: f64,
    whipping: f64,
    p_max: f64,
}

const EXCEEDANCE_COLUMNS: &[Col<ExceedanceRow>] = &[
    Col::new("vbm_mnm", |r| num(r.m / 1e6)),
    Col::new("q_linear", |r| num(r.q)),
    Col::new("q_weibull", |r| num(r.weibull)),
    Col::new("q_sag", |r| num(r.sag)),
    Col::new("q_hog", |r| num(r.hog)),
    Col::new("q_whipping", |r| num(r.whipping)),
    Col::new("p_max", |r| num(r.p_max)),
];

const BY_TZ_COLUMNS: &[Col<(f64, f64, Option<f64>)>] = &[
    Col::new("tz_s", |r| num(r.0)),
    Col::new("share_of_q_at_peak", |r| num(r.1)),
    Col::new("q_conditional_at_peak", |r| num(r.2)),
];

const BY_CELL_COLUMNS: &[Col<(f64, f64, f64, f64)>] = &[
    Col::new("hs_m", |r| num(r.0)),
    Col::new("tz_s", |r| num(r.1)),
    Col::new("share_of_q_at_peak", |r| num(r.2)),
    Col::new("q_conditional_at_peak", |r| num(r.3)),
];

/// (heading, moments in the check sea state, most probable 3-hour maximum).
type CheckRow = (f64, Moments, f64);

const CHECK_COLUMNS: &[Col<CheckRow>] = &[
    Col::new("heading_deg", |r| num(r.0)),
    Col::new("sigma_mnm", |r| num(r.1.sigma() / 1e6)),
    Col::new("tz_response_s", |r| num(r.1.tz_response())),
    Col::new("max_3h_mnm", |r| num(r.2 / 1e6)),
];

/// The reference moment Peak: the input, else the IACS hogging moment.
fn peak_moment(ctx: &ReadCtx<'_>, rule: Option<(f64, f64)>, l: f64) -> Result<f64, Vec<Problem>> {
    match (ctx.params.num(&key::PEAK_VBM_MNM), rule) {
        (Some(p), _) => Ok(p * 1e6),
        (None, Some((hog, _))) => Ok(hog * 1e3),
        (None, None) => Err(vec![Problem::sheet("Long term VBM", format!("peak_vbm_mnm is required when the IACS rule moments do not apply (Lpp = {l} m is outside 90–500 m)")).with_key("peak_vbm_mnm")]),
    }
}

impl Kind for LongTermVbm {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let cb = block_coefficient(&mut ctx.params, "Long term VBM", ctx.overrides)?;
        let (l, b0, t) = (
            ctx.num(&key::LPP_M)?,
            ctx.num(&key::BREADTH_M)?,
            ctx.num(&key::DRAUGHT_M)?,
        );
        let ship = vbm_ship(l, b0, t, cb, ctx.word(&key::SMITH_FACTOR)?)
            .map_err(|e| vec![Problem::sheet("Long term VBM", e.to_string())])?;
        let shape = SpectrumShape::new(ctx.num(&key::GAMMA)?)
            .map_err(|e| vec![Problem::sheet("Long term VBM", e.to_string()).with_key("gamma")])?;
        let (scatter, w) = normalise_matrix(ctx.matrix("Scatter diag.")?, "Scatter diag.")?;
        ctx.notes.warnings.extend(w);
        let profile = ctx.list("Operational profile");
        if profile.is_empty() {
            return Err(vec![Problem::sheet(
                "Operational profile",
                "the operational profile has no rows",
            )]);
        }
        let row_has_p: Vec<bool> = scatter
            .p
            .iter()
            .map(|r| r.iter().any(|x| *x > 0.0))
            .collect();
        let mut warnings = Vec::new();
        let bands = bands(profile, &scatter.hs, &row_has_p, &mut warnings)?;
        ctx.notes.warnings.extend(warnings);
        let rule = iacs_rule_moments(l, b0, cb);
        let speeds: Vec<f64> = bands
            .iter()
            .flat_map(|b| b.rows.iter().map(|r| r.0))
            .collect();
        ctx.notes
            .warnings
            .extend(super::common::ship::validity_warnings(&ship, &speeds, true));
        Ok(Input {
            peak_vbm: peak_moment(ctx, rule, l)?,
            peak_given: ctx.params.num(&key::PEAK_VBM_MNM).is_some(),
            ship,
            cb,
            shape,
            spreading: ctx.word(&key::SPREADING)?,
            scatter,
            bands,
            rule,
            check_speed: ctx.num(&key::CHECK_SPEED_KN)?,
            check_tz: ctx.num(&key::CHECK_TZ_S)?,
            check_hs: ctx.num(&key::CHECK_HS_M)?,
            routing: ctx.num(&key::WEATHER_ROUTING_FACTOR)?,
            years: ctx.num(&key::OPERATIONAL_YEARS)?,
            bow_flare: ctx.num(&key::BOW_FLARE_COEFFICIENT)?,
            whip_fraction: ctx.num(&key::WHIPPING_PEAK_FRACTION)?,
            whip_ratio: ctx.num(&key::WHIPPING_STD_RATIO)?,
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let sweeps = Sweeps::run(input, notes)?;
        let mix = mixture(input, &sweeps)?;
        let err =
            |e: crate::models::ModelError| vec![Problem::general(format!("long-term model: {e}"))];
        let scale = mix.sigma_max();
        let n = mix.peaks(input.years);
        let weibull = Weibull::fit(|m| mix.q_slope(m), scale).map_err(err)?;
        let (rw, sw) = (input.whip_fraction, input.whip_ratio);
        let whip = |m: f64| {
            if rw == 0.0 {
                return mix.q_slope(m);
            }
            let (q1, d1) = mix.q_slope(m);
            let (q2, d2) = mix.q_slope_scaled(m, (1.0 + sw * sw).sqrt());
            ((1.0 - rw) * q1 + rw * q2, (1.0 - rw) * d1 + rw * d2)
        };
        let levels = Levels {
            n,
            most_probable: level_with_slope(|m| mix.q_slope(m), 1.0 / n, scale).map_err(err)?,
            at_1e8: level_with_slope(|m| mix.q_slope(m), 1e-8, scale).map_err(err)?,
            whipping: level_with_slope(whip, 1.0 / n, scale).map_err(err)?,
            eps: hog_sag_epsilon(input.cb, input.bow_flare),
            q_peak: mix.q(input.peak_vbm),
        };
        long_term_notes(input, &sweeps, &levels, notes);
        let check = sweeps
            .check_headings
            .iter()
            .map(|h| (*h, sweeps.check(input, *h)))
            .collect();
        let exceedance = exceedance(input, &mix, &weibull, &levels);
        let (by_tz, by_cell) = shares(input, &mix);
        Ok(Output {
            weibull,
            levels,
            check,
            exceedance,
            by_tz,
            by_cell,
            rule: input.rule,
            peak_vbm: input.peak_vbm,
            check_tz: input.check_tz,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let chart = Chart {
            kind: ChartKind::Lines,
            title: "Long-term exceedance of the midship VBM".into(),
            x_title: "VBM (MN·m)".into(),
            y_title: "probability of exceedance".into(),
            x: "vbm_mnm",
            series: vec![
                ("linear".into(), "q_linear"),
                ("Weibull".into(), "q_weibull"),
                ("sag [E]".into(), "q_sag"),
                ("hog [E]".into(), "q_hog"),
                ("whipping [E]".into(), "q_whipping"),
            ],
            log_y: true,
            anchor: (1, 8),
            lines: vbm_lines(o.rule),
            ..Chart::default()
        };
        let check = o.check.iter().map(|(h, m)| (*h, *m, o.max_3h(m)));
        Report {
            leading: Vec::new(),
            parts: vec![
                Part::Table(
                    table("exceedance", EXCEEDANCE_COLUMNS, &o.exceedance),
                    vec![chart],
                ),
                Part::Table(
                    table("exceedance_by_tz", BY_TZ_COLUMNS, &o.by_tz),
                    Vec::new(),
                ),
                Part::Table(
                    table("exceedance_by_cell", BY_CELL_COLUMNS, &o.by_cell),
                    Vec::new(),
                ),
                Part::Table(table("check_sea_state", CHECK_COLUMNS, check), Vec::new()),
            ],
            chart_note: format!("{} operational profile bands", input.bands.len()),
            condition_keys: &[
                key::OPERATIONAL_YEARS,
                key::WEATHER_ROUTING_FACTOR,
                key::GAMMA,
            ],
            condition_tables: &["Scatter diag.", "Operational profile"],
            headline: &[
                "vbm_most_probable_max_mnm",
                "vbm_1e8_mnm",
                "vbm_hog_mnm",
                "vbm_sag_mnm",
                "rule_hog_mnm",
                "rule_sag_mnm",
            ],
            // the worked example's plugin formulas
            headline_formulas: &["mp_over_rule_hog", "mp_over_rule_sag"],
            ..Report::default()
        }
    }

    fn formula_inputs(input: &Input, q: &mut Quantities) {
        q.number("block_coefficient", Some(input.cb));
    }
}

/// The unit-Hs sweeps: every (speed, heading) of the profile and the check speed at 0°, 180°
/// and every profile heading, for every Tz column and the check Tz.
struct Sweeps {
    pairs: Vec<(f64, f64)>,
    check_headings: Vec<f64>,
    triples: Vec<(f64, f64, f64)>,
    unit: Vec<(Moments, usize, bool)>,
    index: std::collections::HashMap<(u64, u64, u64), usize>,
}

impl Sweeps {
    fn run(input: &Input, notes: &mut Notes) -> Result<Self, Vec<Problem>> {
        let mut pairs: Vec<(f64, f64)> = Vec::new();
        for r in input.bands.iter().flat_map(|b| &b.rows) {
            if !pairs.contains(&(r.0, r.1)) {
                pairs.push((r.0, r.1));
            }
        }
        let mut check_headings: Vec<f64> = vec![0.0, 180.0];
        for (_, h) in &pairs {
            if !check_headings.contains(h) {
                check_headings.push(*h);
            }
        }
        let mut triples: Vec<(f64, f64, f64)> = Vec::new();
        for (v, h) in &pairs {
            for tz in &input.scatter.tz {
                triples.push((*v, *h, *tz));
            }
        }
        for h in &check_headings {
            triples.push((input.check_speed, *h, input.check_tz));
        }
        let unit = vbm_unit_moments_many(&input.ship, &triples, input.shape, input.spreading)
            .map_err(|e| vec![Problem::general(format!("long-term model: {e}"))])?;
        if unit.iter().any(|u| !u.2) {
            notes
                .warnings
                .push("some VBM sweeps did not converge to 0.1 % at 6401 points".into());
        }
        let index = triples
            .iter()
            .enumerate()
            .map(|(i, (v, h, t))| ((v.to_bits(), h.to_bits(), t.to_bits()), i))
            .collect();
        Ok(Self {
            pairs,
            check_headings,
            triples,
            unit,
            index,
        })
    }

    fn find(&self, v: f64, h: f64, tz: f64) -> Moments {
        self.index
            .get(&(v.to_bits(), h.to_bits(), tz.to_bits()))
            .map_or(Moments::default(), |i| self.unit[*i].0)
    }

    fn check(&self, input: &Input, h: f64) -> Moments {
        self.find(input.check_speed, h, input.check_tz)
            .scaled(input.check_hs.powi(2))
    }
}

/// The mixture of Rayleigh peaks over the scatter cells and the profile bands.
fn mixture(input: &Input, sweeps: &Sweeps) -> Result<Mixture, Vec<Problem>> {
    let sc = &input.scatter;
    let last_to = input.bands.last().map_or(f64::NAN, |b| b.to);
    let mut comps = Vec::new();
    for (k, hs) in sc.hs.iter().enumerate() {
        let Some(band) = input
            .bands
            .iter()
            .find(|b| *hs >= b.from && (*hs < b.to || (b.to == last_to && *hs <= b.to)))
        else {
            continue;
        };
        for (j, tz) in sc.tz.iter().enumerate() {
            let pc = sc.p[k][j];
            if pc == 0.0 {
                continue;
            }
            for (v, h, pb) in &band.rows {
                let m = sweeps.find(*v, *h, *tz);
                comps.push(Component {
                    p: pc * pb,
                    sigma: input.routing * hs * m.sigma(),
                    nu: m.nu0(),
                    cell: (k, j),
                });
            }
        }
    }
    Mixture::new(comps).map_err(|e| vec![Problem::sheet("Operational profile", e.message)])
}

/// The `exceedance` table: 151 moments up to 1.5 × the largest of the 1e-8 level and the rule
/// moments.
fn exceedance(input: &Input, mix: &Mixture, weib: &Weibull, lv: &Levels) -> Vec<ExceedanceRow> {
    let rule = input.rule;
    let top = 1.5
        * [
            lv.at_1e8,
            rule.map_or(0.0, |r| r.0 * 1e3),
            rule.map_or(0.0, |r| r.1 * 1e3),
        ]
        .iter()
        .fold(0.0f64, |a, b| a.max(*b));
    let (rw, sw, eps) = (input.whip_fraction, input.whip_ratio, lv.eps);
    let step = top / 150.0;
    let tot = (1.0 + sw * sw).sqrt();
    let t = mix.q_table(step, 151, &[1.0, 1.0 + eps, 1.0 - eps, tot]);
    (0..151)
        .map(|i| {
            let m = step * i as f64;
            let q = t[0][i];
            ExceedanceRow {
                m,
                q,
                weibull: weib.q(m),
                sag: t[1][i],
                hog: t[2][i],
                whipping: if rw == 0.0 {
                    q
                } else {
                    (1.0 - rw) * q + rw * t[3][i]
                },
                p_max: -(-lv.n * q).exp_m1(),
            }
        })
        .collect()
}

/// The shares of Q(Peak) by Tz column and by scatter cell, with the conditional exceedance.
#[allow(clippy::type_complexity)]
fn shares(
    input: &Input,
    mix: &Mixture,
) -> (Vec<(f64, f64, Option<f64>)>, Vec<(f64, f64, f64, f64)>) {
    let (sc, peak) = (&input.scatter, input.peak_vbm);
    let cells = mix.by_cell(peak);
    let by_tz = sc
        .tz
        .iter()
        .enumerate()
        .map(|(j, tz)| {
            let share: f64 = cells
                .iter()
                .filter(|c| c.0 .1 == j)
                .fold(0.0, |a, c| a + c.1);
            let (num_e, den): (f64, f64) =
                mix.components
                    .iter()
                    .filter(|c| c.cell.1 == j)
                    .fold((0.0, 0.0), |a, c| {
                        (
                            a.0 + c.p * c.nu * (-peak * peak / (2.0 * c.sigma * c.sigma)).exp(),
                            a.1 + c.p * c.nu,
                        )
                    });
            (*tz, share, (den > 0.0).then(|| num_e / den))
        })
        .collect();
    let by_cell = cells
        .iter()
        .map(|((k, j), share, cond)| (sc.hs[*k], sc.tz[*j], *share, *cond))
        .collect();
    (by_tz, by_cell)
}

/// The Log lines of the long-term analysis.
fn long_term_notes(input: &Input, sw: &Sweeps, lv: &Levels, notes: &mut Notes) {
    let n_grid = sw.unit.iter().map(|u| u.1).max().unwrap_or(0);
    notes.log.push(format!("{} unit-Hs VBM sweeps ({} (speed, heading) pairs × {} Tz columns + {} check headings), largest Simpson grid {n_grid} points; one shared log-frequency lattice per heading", sw.triples.len(), sw.pairs.len(), input.scatter.tz.len(), sw.check_headings.len()));
    notes.log.push(format!("[E] non-linear hog/sag: ε = (r − 1)/(r + 1) with r the IACS sag/hog rule ratio × (1 + bow_flare_coefficient); ε = {:.6} (docs/models/long_term.md)", lv.eps));
    notes.log.push(format!("[E] whipping: a fraction r_w = {} of the peaks is Rayleigh with σ √(1 + s_w²), s_w = {} (docs/models/long_term.md)", input.whip_fraction, input.whip_ratio));
    notes.log.push(format!(
        "reference moment Peak = {:.3} MN·m ({})",
        input.peak_vbm / 1e6,
        if input.peak_given {
            "input"
        } else {
            "IACS UR S11 hogging moment"
        }
    ));
    if input.routing < 1.0 {
        notes.log.push(format!(
            "weather routing: every linear moment multiplied by w = {}",
            input.routing
        ));
    }
}
/// The lines of the exceedance chart: the IACS UR S11 hogging and sagging wave moments when
/// the rule applies, and the 10⁻⁸ level of the design moment.
fn vbm_lines(rule: Option<(f64, f64)>) -> Vec<Line> {
    let mut lines = Vec::new();
    if let Some((hog, sag)) = rule {
        let mnm = |x: f64| format!("{:.0}", x / 1e3);
        lines.push(Line::at_x(format!("rule hog {} MN·m", mnm(hog)), hog / 1e3));
        lines.push(Line::at_x(format!("rule sag {} MN·m", mnm(sag)), sag / 1e3));
    }
    lines.push(Line::at_y("Q = 10⁻⁸ (design level)", 1e-8));
    lines
}
