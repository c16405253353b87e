//! Kind `short-term`: the S@S short-term analysis in one sea state (docs/WORKBOOKS.md §1).

use super::common::ship::{
    location_scale, outside_hull, point, read_ship, validity_warnings, SHIP_ROWS,
};
use super::driver::sheet_spec::{
    self, Bound, Content, Default as D, Example as X, List, Param, Row, SheetSpec, Ty, ANY, POS,
};
use super::driver::types::{KindInfo, TCell};
use super::driver::words::Word;
use super::driver::{
    num, table, text, Chart, Col, Fmt, Kind, Notes, Part, ReadCtx, Report, Reported, ResultRow,
};
use crate::engine::Quantities;
use crate::models::cfe::{Condition, Rao, Ship};
use crate::models::phase_deg;
use crate::models::responses::{Operator, Point, PointRao};
use crate::models::short_term::{
    in_g, PeakRule, PointStatistics, ShortTermCase, ShortTermMoments, Spreading,
};
use crate::models::waves::{Peak, PeakBasis, SeaState, SpectrumShape, BUCKLEY_STEEPNESS};
use crate::workbook::problem::ok_unless;
use crate::workbook::write::ChartKind;
use crate::workbook::Problem;

/// The models the kind calls.
#[rustfmt::skip]
const MODELS: &[&str] = &["wave-spectrum", "encounter-frequency", "spectral-moments", "cfe-heave-pitch", "cfe-roll", "cfe-vbm", "point-responses", "slamming-wetness", "msi", "lfe-mii", "short-term-peaks"];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "short-term",
    "Short_term_stat",
    "short-term analysis in one sea state (S@S Short_term_stat)",
    SHEETS,
    MODELS,
);

/// The kind.
pub struct ShortTerm;

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::common::keys;
    pub use crate::kinds::common::keys::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const SPEED_KN: Param = keys::SPEED_KN.example(X::Num(38.0), "service speed");
    pub const HEADING_DEG: Param = keys::HEADING_DEG.example(X::Num(150.0), "bow-quartering seas from starboard; reduced modulo 360°");
    pub const HS_M: Param = keys::HS_M.example(X::Num(2.5), "");
    pub const TZ_S: Param = keys::TZ_S.example(X::Num(6.5), "Tp follows exactly from γ");
    pub const GAMMA: Param = keys::GAMMA.example(X::Num(1.0), "");
    pub const REFERENCE_PERIOD_S: Param = Param::new("reference_period_s", "reference period for peaks (0 = RMS only)", "s", Ty::Number(Bound::Incl(0.0), Bound::Open), D::Num(300.0)).example(X::Num(300.0), "most probable peak σ √(2 ln N), N = T_ref / Tz");
    pub const PEAK_COUNT_BASIS: Param = Param::new("peak_count_basis", "cycles counted with the wave or the response Tz", "wave|response", Ty::Word(PeakBasis::WORDS), D::Word("wave")).example(X::Text("wave"), "wave: the S@S rule");
    pub const POINT_X_M: Param = Param::new("point_x_m", "x of the point", "m", ANY, D::Required).example(X::Num(75.0), "forward passenger area, assumed").plausible(-1000.0, 1000.0);
    pub const POINT_Y_M: Param = Param::new("point_y_m", "y of the point (positive to port)", "m", ANY, D::Num(0.0)).example(X::Num(3.0), "off the centreline, so roll enters").plausible(-1000.0, 1000.0);
    pub const POINT_Z_M: Param = Param::new("point_z_m", "z of the point", "m", ANY, D::Required).example(X::Num(7.5), "upper deck, assumed").plausible(-1000.0, 1000.0);
    pub const LOCAL_DRAUGHT_M: Param = Param::new("local_draught_m", "local draught at the point's x (slamming, emergence)", "m", POS, D::Key(&keys::DRAUGHT_M)).example(X::Num(2.0), "assumed");
    pub const FREEBOARD_M: Param = Param::new("freeboard_m", "freeboard at the point's x (deck wetness)", "m", POS, D::Required).example(X::Num(4.8), "assumed");
    pub const OPERATOR_HALF_STANCE_M: Param = keys::OPERATOR_HALF_STANCE_M.example(X::Num(0.25), "MII");
    pub const OPERATOR_CG_HEIGHT_M: Param = keys::OPERATOR_CG_HEIGHT_M.example(X::Num(1.0), "MII");
}

#[rustfmt::skip]
const CASE_ROWS: &[Row] = &[
    Row::Section("Operating condition"),
    key::SPEED_KN.row(),
    key::HEADING_DEG.row(),
    Row::Section("Sea state"),
    key::HS_M.row(),
    key::TZ_S.row(),
    key::GAMMA.row(),
    key::REFERENCE_PERIOD_S.row(),
    key::PEAK_COUNT_BASIS.row(),
    Row::Section("Selected point (x from AP, y to port, z from baseline)"),
    key::POINT_X_M.row(),
    key::POINT_Y_M.row(),
    key::POINT_Z_M.row(),
    key::LOCAL_DRAUGHT_M.row(),
    key::FREEBOARD_M.row(),
    key::OPERATOR_HALF_STANCE_M.row(),
    key::OPERATOR_CG_HEIGHT_M.row(),
];

#[rustfmt::skip]
const LOCATIONS: List = List {
    columns: super::common::ship::POINT_COLUMNS,
    unique: &["name"],
    examples: &[
        &[X::Text("bridge"), X::Num(70.0), X::Num(0.0), X::Num(11.0), X::Empty, X::Empty],
        &[X::Text("saloon fwd port"), X::Num(60.0), X::Num(5.0), X::Num(7.5), X::Empty, X::Empty],
        &[X::Text("saloon aft starboard"), X::Num(20.0), X::Num(-5.0), X::Num(7.5), X::Empty, X::Empty],
        &[X::Text("bow keel"), X::Num(85.0), X::Num(0.0), X::Num(0.5), X::Num(1.2), X::Num(6.0)],
    ],
};

const GUIDANCE: &[&str] = &[
    "seakeep short-term analysis (S@S Short_term_stat): closed-form RAOs and responses in one sea state",
    "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Axes: x forward from AP, y to port, z up from the baseline.",
    sheet_spec::COLOUR_GUIDE,
];

/// Rows of the signature sheet: ship, condition, sea state, point.
pub const ROWS: &[Row] =
    &sheet_spec::concat_rows::<{ SHIP_ROWS.len() + CASE_ROWS.len() }>(SHIP_ROWS, CASE_ROWS);

const SHEETS: &[SheetSpec] = &[
    SheetSpec { name: "Short_term_stat", required: true, guidance: GUIDANCE, content: Content::Params(ROWS, None) },
    SheetSpec {
        name: "Locations",
        required: false,
        guidance: &["Optional: more locations for the table 'points' (x from AP, y to port, z from the baseline)."],
        content: Content::List(LOCATIONS),
    },
    sheet_spec::FORMULAS_SHEET,
];

/// The typed input: the case of the models, the named locations and the peak rule.
pub struct Input {
    case: ShortTermCase,
    locations: Vec<Location>,
    rule: PeakRule,
    listed: bool,
    speed_kn: f64,
    tz_s: f64,
}

/// The models' output.
pub struct Output {
    block_coefficient: f64,
    roll_period: f64,
    froude: f64,
    tp: f64,
    wave_cycles: f64,
    m: ShortTermMoments,
    stats: Vec<PointStatistics>,
    heave: Option<Peak>,
    pitch: Option<Peak>,
    roll: Option<Peak>,
    vbm: Option<Peak>,
    rao: Vec<(Rao, PointRao)>,
    spectrum: Vec<(f64, f64)>,
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

fn most_probable(p: Option<Peak>, f: f64) -> Option<f64> {
    p.map(|p| p.most_probable * f)
}
fn expected(p: Option<Peak>, f: f64) -> Option<f64> {
    p.map(|p| p.expected * f)
}
fn point(o: &Output) -> &PointStatistics {
    &o.stats[0]
}

type R = ResultRow<Output>;
const REAL: Fmt = Fmt::Real;

#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("block_coefficient", "block coefficient C_B used", "—", REAL, |o| Some(o.block_coefficient)),
    R::new("roll_period_s", "natural roll period used", "s", REAL, |o| Some(o.roll_period)),
    R::new("froude_number", "Froude number V/√(g Lpp)", "—", REAL, |o| Some(o.froude)),
    R::new("tp_s", "peak period Tp of the spectrum", "s", REAL, |o| Some(o.tp)),
    R::new("wave_cycles", "wave cycles N = T_ref/Tz in the reference period", "—", REAL, |o| Some(o.wave_cycles)),
    R::new("heave_rms_m", "RMS heave", "m", REAL, |o| Some(o.m.heave.sigma())),
    R::new("heave_max_m", "most probable peak heave", "m", REAL, |o| most_probable(o.heave, 1.0))
    .with_expected(|o| expected(o.heave, 1.0)),
    R::new("pitch_rms_deg", "RMS pitch", "deg", REAL, |o| Some(o.m.pitch.sigma() * DEG)),
    R::new("pitch_max_deg", "most probable peak pitch", "deg", REAL, |o| most_probable(o.pitch, DEG)).with_expected(|o| expected(o.pitch, DEG)),
    R::new("roll_rms_deg", "RMS roll", "deg", REAL, |o| Some(o.m.roll.sigma() * DEG)),
    R::new("roll_max_deg", "most probable peak roll", "deg", REAL, |o| most_probable(o.roll, DEG)).with_expected(|o| expected(o.roll, DEG)),
    R::new("vertical_motion_max_m", "most probable peak vertical motion at the point", "m", REAL, |o| point(o).vertical_motion_max).with_expected(|o| point(o).expected.vertical_motion),
    R::new("acc_vertical_rms_g", "RMS vertical acceleration at the point", "g", REAL, |o| Some(in_g(point(o).acc_vertical_rms))),
    R::new("acc_vertical_max_g", "most probable peak vertical acceleration at the point", "g", REAL, |o| point(o).acc_vertical_max.map(in_g)).with_expected(|o| point(o).expected.acc_vertical.map(in_g)),
    R::new("acc_longitudinal_max_g", "most probable peak longitudinal acceleration at the point", "g", REAL, |o| point(o).acc_longitudinal_max.map(in_g)).with_expected(|o| point(o).expected.acc_longitudinal.map(in_g)),
    R::new("acc_transverse_max_g", "most probable peak transverse acceleration at the point", "g", REAL, |o| point(o).acc_transverse_max.map(in_g)).with_expected(|o| point(o).expected.acc_transverse.map(in_g)),
    R::new("acc_horizontal_max_g", "most probable peak horizontal acceleration at the point (σ_h² = σ_x² + σ_y²)", "g", REAL, |o| point(o).acc_horizontal_max.map(in_g)).with_expected(|o| point(o).expected.acc_horizontal.map(in_g)),
    R::new("relative_motion_max_m", "most probable peak relative vertical motion at the point", "m", REAL, |o| point(o).relative_motion_max).with_expected(|o| point(o).expected.relative_motion),
    R::new("relative_velocity_max_m_s", "most probable peak relative vertical velocity at the point", "m/s", REAL, |o| point(o).relative_velocity_max).with_expected(|o| point(o).expected.relative_velocity),
    R::new("vbm_rms_mnm", "RMS vertical wave bending moment amidships", "MN·m", REAL, |o| Some(o.m.vbm.sigma() / 1e6)),
    R::new("vbm_max_mnm", "most probable peak vertical wave bending moment amidships", "MN·m", REAL, |o| most_probable(o.vbm, 1e-6)).with_expected(|o| expected(o.vbm, 1e-6)),
    R::new("slams_per_hour", "slams per hour at the point (Ochi)", "1/h", REAL, |o| Some(point(o).slams_per_hour)),
    R::new("slams_in_period", "slams in the reference period", "—", REAL, |o| Some(point(o).slams_in_period)),
    R::new("deck_wetness_per_hour", "deck wetness events per hour at the point", "1/h", REAL, |o| Some(point(o).deck_wetness_per_hour)),
    R::new("deck_wetness_in_period", "deck wetness events in the reference period", "—", REAL, |o| Some(point(o).deck_wetness_in_period)),
    R::new("emergence_per_hour", "emergences per hour at the point", "1/h", REAL, |o| Some(point(o).emergence_per_hour)),
    R::new("msi_pct", "motion sickness incidence at the point, 2 h", "%", REAL, |o| Some(point(o).msi_pct)),
    R::new("lfe_rms_g", "RMS lateral force estimator at the point", "g", REAL, |o| Some(in_g(point(o).lfe_rms))),
    R::new("mii_per_hour", "motion induced interruptions per hour at the point", "1/h", REAL, |o| Some(point(o).mii_per_hour)),
    R::new("mii_per_minute", "motion induced interruptions per minute at the point", "1/min", REAL, |o| Some(point(o).mii_per_hour / 60.0)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

type RaoRow = (Rao, PointRao);

const RAO_COLUMNS: &[Col<RaoRow>] = &[
    Col::new("omega_rad_s", |(r, _)| num(r.omega)),
    Col::new("omega_e_rad_s", |(r, _)| num(r.omega_e)),
    Col::new("heave_amp_m_m", |(r, _)| num(r.heave.norm())),
    Col::new("heave_phase_deg", |(r, _)| num(phase_deg(r.heave))),
    Col::new("pitch_amp_deg_m", |(r, _)| num(r.pitch.norm() * DEG)),
    Col::new("pitch_over_k", |(r, _)| num(r.pitch.norm() / r.k)),
    Col::new("pitch_phase_deg", |(r, _)| num(phase_deg(r.pitch))),
    Col::new("roll_amp_deg_m", |(r, _)| num(r.roll.norm() * DEG)),
    Col::new("roll_phase_deg", |(r, _)| num(phase_deg(r.roll))),
    Col::new("vertical_amp_m_m", |(_, p)| num(p.vertical.norm())),
    Col::new("vertical_phase_deg", |(_, p)| num(phase_deg(p.vertical))),
    Col::new("vertical_acc_m_s2_m", |(_, p)| num(p.acc_vertical())),
    Col::new("longitudinal_amp_m_m", |(_, p)| num(p.longitudinal.norm())),
    Col::new(
        "longitudinal_acc_m_s2_m",
        |(_, p)| num(p.acc_longitudinal()),
    ),
    Col::new("transverse_amp_m_m", |(_, p)| num(p.transverse.norm())),
    Col::new("transverse_acc_m_s2_m", |(_, p)| num(p.acc_transverse())),
    Col::new("relative_motion_m_m", |(_, p)| num(p.relative.norm())),
    Col::new("relative_velocity_m_s_m", |(r, p)| {
        num(r.omega_e.abs() * p.relative.norm())
    }),
    Col::new("vbm_mnm_m", |(r, _)| num(r.vbm / 1e6)),
];

const SPECTRUM_COLUMNS: &[Col<(f64, f64)>] = &[
    Col::new("omega_rad_s", |(w, _)| num(*w)),
    Col::new("s_m2_s", |(_, s)| num(*s)),
];

type PointRow<'a> = (&'a Location, &'a PointStatistics);

/// Deck wetness where the location has a freeboard, blank otherwise.
fn wet(l: &Location, x: f64) -> TCell {
    if l.has_freeboard {
        num(x)
    } else {
        TCell::Blank
    }
}

/// The columns of the `points` table.
fn point_columns<'a>() -> Vec<Col<PointRow<'a>>> {
    vec![
        Col::new("name", |(l, _)| text(l.name.as_str())),
        Col::new("x_m", |(l, _)| num(l.xyz.0)),
        Col::new("y_m", |(l, _)| num(l.xyz.1)),
        Col::new("z_m", |(l, _)| num(l.xyz.2)),
        Col::new("vertical_motion_max_m", |(_, s)| num(s.vertical_motion_max)),
        Col::new("acc_vertical_rms_g", |(_, s)| num(in_g(s.acc_vertical_rms))),
        Col::new("acc_vertical_max_g", |(_, s)| {
            num(s.acc_vertical_max.map(in_g))
        }),
        Col::new("acc_longitudinal_max_g", |(_, s)| {
            num(s.acc_longitudinal_max.map(in_g))
        }),
        Col::new("acc_transverse_max_g", |(_, s)| {
            num(s.acc_transverse_max.map(in_g))
        }),
        Col::new("acc_horizontal_max_g", |(_, s)| {
            num(s.acc_horizontal_max.map(in_g))
        }),
        Col::new("relative_motion_max_m", |(_, s)| num(s.relative_motion_max)),
        Col::new("relative_velocity_max_m_s", |(_, s)| {
            num(s.relative_velocity_max)
        }),
        Col::new("slams_per_hour", |(_, s)| num(s.slams_per_hour)),
        Col::new("slams_in_period", |(_, s)| num(s.slams_in_period)),
        Col::new("deck_wetness_per_hour", |(l, s)| {
            wet(l, s.deck_wetness_per_hour)
        }),
        Col::new("deck_wetness_in_period", |(l, s)| {
            wet(l, s.deck_wetness_in_period)
        }),
        Col::new("emergence_per_hour", |(_, s)| num(s.emergence_per_hour)),
        Col::new("msi_pct", |(_, s)| num(s.msi_pct)),
        Col::new("lfe_rms_g", |(_, s)| num(in_g(s.lfe_rms))),
        Col::new("mii_per_hour", |(_, s)| num(s.mii_per_hour)),
        Col::new("mii_per_minute", |(_, s)| num(s.mii_per_hour / 60.0)),
    ]
}

/// A named location (the selected point is "point").
struct Location {
    name: String,
    xyz: (f64, f64, f64),
    point: Point,
    has_freeboard: bool,
}

/// The template's fast ferry as a [`Ship`] (for benchmarks and
/// examples that need the template's ship without a workbook).
///
/// # Errors
/// A template value the ship model refuses (not the case for the committed template).
pub fn template_ship() -> Result<crate::models::cfe::Ship, Vec<Problem>> {
    super::common::ship::template_ship(ROWS, SHEETS, "Short_term_stat")
}

/// The selected point and the listed locations.
fn locations(ctx: &mut ReadCtx<'_>, ship: &Ship) -> Result<Vec<Location>, Vec<Problem>> {
    let sp = ship.particulars();
    let (lpp, kg, draught) = (sp.lpp, sp.kg, sp.draught);
    let [sx, sy, sz] = location_scale(ctx);
    let n = |k: &Param| ctx.num(k);
    let (x, y, z) = (
        n(&key::POINT_X_M)? * sx,
        n(&key::POINT_Y_M)? * sy,
        n(&key::POINT_Z_M)? * sz,
    );
    let at = Point::new(
        x,
        y,
        z,
        lpp,
        kg,
        n(&key::LOCAL_DRAUGHT_M)?,
        n(&key::FREEBOARD_M)?,
    )
    .map_err(|e| vec![ctx.model(&e)])?;
    let mut locs = vec![Location {
        name: "point".into(),
        xyz: (x, y, z),
        point: at,
        has_freeboard: true,
    }];
    let mut problems = Vec::new();
    for r in ctx.list("Locations") {
        let (Some(x), Some(y), Some(z)) =
            (r.num(&point::X_M), r.num(&point::Y_M), r.num(&point::Z_M))
        else {
            problems.push(Problem::cell(
                "Locations",
                r.row,
                0,
                "x_m, y_m and z_m are needed",
            ));
            continue;
        };
        let (x, y, z) = (x * sx, y * sy, z * sz);
        let fb = r.num(&point::FREEBOARD_M);
        let d = r.num(&point::LOCAL_DRAUGHT_M).unwrap_or(draught);
        match Point::new(x, y, z, lpp, kg, d, fb.unwrap_or(f64::INFINITY)) {
            Ok(point) => locs.push(Location {
                name: r.text(&point::NAME).unwrap_or_default().to_string(),
                xyz: (x, y, z),
                point,
                has_freeboard: fb.is_some(),
            }),
            Err(e) => problems.push(Problem::cell(
                "Locations",
                r.row,
                0,
                super::common::keys::message(&e),
            )),
        }
    }
    for l in &locs {
        if let Some(w) = outside_hull(&l.name, l.xyz, ship) {
            ctx.notes.warnings.push(w);
        }
    }
    ok_unless(problems, locs)
}

impl Kind for ShortTerm {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let ship = read_ship(ctx, "Short_term_stat")?;
        let shape = SpectrumShape::new(ctx.num(&key::GAMMA)?).map_err(|e| vec![ctx.model(&e)])?;
        let sea = SeaState::from_tz(ctx.num(&key::HS_M)?, ctx.num(&key::TZ_S)?, shape)
            .map_err(|e| vec![ctx.model(&e)])?;
        let condition = Condition::new(ctx.num(&key::SPEED_KN)?, ctx.num(&key::HEADING_DEG)?)
            .map_err(|e| vec![ctx.model(&e)])?;
        let lambda_p = crate::models::G * sea.tp().powi(2) / (2.0 * std::f64::consts::PI);
        let mut validity = validity_warnings(&ship, &[ctx.num(&key::SPEED_KN)?], true);
        validity.extend(crate::models::validity::WAVELENGTH.check(
            lambda_p / ship.particulars().lpp,
            &format!(" (Tp {:.2} s)", sea.tp()),
        ));
        ctx.notes.warnings.extend(validity);
        let operator = Operator::new(
            ctx.num(&key::OPERATOR_HALF_STANCE_M)?,
            ctx.num(&key::OPERATOR_CG_HEIGHT_M)?,
        )
        .map_err(|e| vec![ctx.model(&e)])?;
        let locations = locations(ctx, &ship)?;
        let rule = PeakRule {
            reference_period: ctx.num(&key::REFERENCE_PERIOD_S)?,
            basis: ctx.word(&key::PEAK_COUNT_BASIS)?,
        };
        Ok(Input {
            case: ShortTermCase {
                ship,
                condition,
                sea,
                spreading: ctx.word(&key::SPREADING)?,
                include_gravity: ctx.switch(&key::INCLUDE_GRAVITY)?,
                operator,
                points: locations.iter().map(|l| l.point).collect(),
            },
            locations,
            rule,
            listed: !ctx.list("Locations").is_empty(),
            speed_kn: ctx.num(&key::SPEED_KN)?,
            tz_s: ctx.num(&key::TZ_S)?,
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let case = &input.case;
        let m = case
            .moments()
            .map_err(|e| vec![Problem::general(format!("integration failed: {e}"))])?;
        integration_notes(input, &m, notes);
        let (rule, tz) = (&input.rule, case.sea.tz());
        let l = case.ship.particulars().lpp;
        let stats: Vec<PointStatistics> = input
            .locations
            .iter()
            .zip(&m.points)
            .map(|(loc, pm)| PointStatistics::new(pm, &loc.point, rule, tz, l, &case.operator))
            .collect();
        let (heave, pitch, roll, vbm) = (
            rule.peak(&m.heave, tz),
            rule.peak(&m.pitch, tz),
            rule.peak(&m.roll, tz),
            rule.peak(&m.vbm, tz),
        );
        if [heave, pitch, roll, vbm]
            .iter()
            .flatten()
            .any(|p| p.clamped)
            || stats.iter().any(|s| s.clamped)
        {
            notes.warnings.push(format!(
                "fewer than e^½ ≈ 1.65 cycles in the reference period of {} s: most probable peaks set to σ",
                rule.reference_period
            ));
        }
        let t_ref = rule.reference_period;
        Ok(Output {
            block_coefficient: case.ship.particulars().block_coefficient,
            roll_period: case.ship.roll_period(),
            froude: case.ship.froude_number(case.condition.speed),
            tp: case.sea.tp(),
            wave_cycles: if t_ref > 0.0 { t_ref / tz } else { 0.0 },
            rao: case.rao_rows(&m.grid, &input.locations[0].point),
            spectrum: m
                .grid
                .omega
                .iter()
                .map(|w| (*w, case.sea.density(*w)))
                .collect(),
            m,
            stats,
            heave,
            pitch,
            roll,
            vbm,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let charts = rao_charts(o);
        let spectrum = Chart {
            title: "Wave spectrum".into(),
            x_title: "wave frequency ω (rad/s)".into(),
            y_title: "S(ω) (m²·s)".into(),
            x: "omega_rad_s",
            series: vec![("wave".into(), "s_m2_s")],
            anchor: (1, 20),
            ..Chart::default()
        };
        let mut parts = vec![
            Part::Table(table("rao", RAO_COLUMNS, o.rao.iter().copied()), charts),
            Part::Table(
                table("spectrum", SPECTRUM_COLUMNS, o.spectrum.iter().copied()),
                vec![spectrum],
            ),
        ];
        if input.listed {
            let rows = input.locations.iter().zip(&o.stats).skip(1);
            parts.push(Part::Table(
                table("points", &point_columns(), rows),
                Vec::new(),
            ));
        }
        Report {
            leading: Vec::new(),
            parts,
            chart_note: format!(
                "{} kn, μ {}°, Hs {} m, Tz {} s",
                crate::kinds::common::scatter::trimmed(input.speed_kn, 2),
                crate::kinds::common::scatter::trimmed(input.case.condition.heading_deg, 2),
                crate::kinds::common::scatter::trimmed(input.case.sea.hs(), 3),
                crate::kinds::common::scatter::trimmed(input.tz_s, 3)
            ),
            condition_keys: &[
                key::SPEED_KN,
                key::HEADING_DEG,
                key::HS_M,
                key::TZ_S,
                key::GAMMA,
                key::SPREADING,
                key::REFERENCE_PERIOD_S,
            ],
            headline: &[
                "heave_rms_m",
                "pitch_rms_deg",
                "roll_rms_deg",
                "roll_max_deg",
                "acc_vertical_rms_g",
                "acc_vertical_max_g",
                "acc_horizontal_max_g",
                "slams_per_hour",
                "deck_wetness_per_hour",
                "msi_pct",
                "mii_per_hour",
                "vbm_max_mnm",
            ],
            ..Report::default()
        }
    }

    fn formula_inputs(input: &Input, q: &mut Quantities) {
        q.number("heading_deg", Some(input.case.condition.heading_deg));
    }
}

/// The Log lines and warnings of the integration.
fn integration_notes(input: &Input, m: &ShortTermMoments, notes: &mut Notes) {
    let case = &input.case;
    let (lo, hi) = case.sea.integration_range();
    notes.log.push(format!(
        "integration: composite Simpson over ω ∈ [{lo:.4}, {hi:.4}] rad/s (0.2–6 ω_p) with {} points{}",
        m.grid_points,
        if case.spreading == Spreading::Cos2 { ", 11 spreading directions (cos², 15° apart)" } else { "" }
    ));
    if !m.converged {
        notes.warnings.push(
            "the integration did not converge to 0.1 % at 6401 points; results use 6401 points"
                .into(),
        );
    }
    if let Some(w0) = case.condition.zero_encounter_omega() {
        if w0 >= lo && w0 <= hi {
            notes.log.push(format!(
                "ω_e = 0 at ω = {w0:.4} rad/s lies inside the integration range (speed {} kn, heading {}°, Tz {} s); treated as an ordinary point with the floor |ω_e| ≥ 1e-3 rad/s in the roll damping and excitation",
                input.speed_kn, case.condition.heading_deg, input.tz_s
            ));
        }
    }
    let sea = &case.sea;
    if sea.steepness() > BUCKLEY_STEEPNESS {
        notes.warnings.push(format!(
            "the sea state Hs {} m, Tp {:.3} s has steepness H/λ = {:.4}, above the Buckley limit {BUCKLEY_STEEPNESS}",
            sea.hs(),
            sea.tp(),
            sea.steepness()
        ));
    }
    notes.log.push("slamming threshold velocity v_th = 0.093 √(g Lpp) (Ochi); dynamic swell-up is not modelled".into());
    notes.log.push("MII: small-angle form without Graham's −(h/3)·φ̈ term; MSI from the mean absolute vertical acceleration and ω̄ in rad/s".into());
}
/// The charts of the `rao` table: heave, pitch, roll and VBM amplitudes, the heave and roll
/// phases (where their amplitude is not negligible) against ω, and the roll against ω_e where
/// the roll has energy.
fn rao_charts(o: &Output) -> Vec<Chart> {
    let chart = |title: &str, y: &str, name: &str, col: &'static str, row: u32| Chart {
        kind: ChartKind::Lines,
        title: title.into(),
        x_title: "wave frequency ω (rad/s)".into(),
        y_title: y.into(),
        x: "omega_rad_s",
        series: vec![(name.into(), col)],
        log_y: false,
        anchor: (row, 20),
        ..Chart::default()
    };
    let mut charts = vec![
        chart("Heave RAO", "m/m", "heave", "heave_amp_m_m", 1),
        chart("Pitch RAO", "deg/m", "pitch", "pitch_amp_deg_m", 17),
        chart("Roll RAO", "deg/m", "roll", "roll_amp_deg_m", 33),
        chart("VBM RAO amidships", "MN·m/m", "VBM", "vbm_mnm_m", 49),
        // a phase where its amplitude is below 1 % of the largest is noise: not drawn
        Chart {
            masked_by: Some("heave_amp_m_m"),
            ..chart(
                "Heave RAO phase",
                "deg (lead +)",
                "heave",
                "heave_phase_deg",
                65,
            )
        },
        Chart {
            masked_by: Some("roll_amp_deg_m"),
            ..chart(
                "Roll RAO phase",
                "deg (lead +)",
                "roll",
                "roll_phase_deg",
                81,
            )
        },
    ];
    charts.push(Chart {
        title: "Roll RAO against the encounter frequency".into(),
        x_title: "encounter frequency ω_e (rad/s), where the roll has energy".into(),
        x: "omega_e_rad_s",
        x_range: energetic_omega_e(o),
        ..chart("", "deg/m", "roll", "roll_amp_deg_m", 97)
    });
    charts
}

/// The share of its peak above which a spectrum has energy, for the range of a chart: 1 %.
const ENERGY_SHARE: f64 = 0.01;

/// The range of encounter frequencies over which the roll RAO is drawn: the ω_e of the wave
/// frequencies where the roll response spectrum |RAO|²·S(ω) is at least [`ENERGY_SHARE`] of
/// its peak, out to the next 0.5 rad/s on each side (`None` ends when the roll has no
/// energy; docs/WORKBOOKS.md §9).
fn energetic_omega_e(o: &Output) -> (Option<f64>, Option<f64>) {
    let response: Vec<f64> = o
        .rao
        .iter()
        .zip(&o.spectrum)
        .map(|((r, _), (_, s))| r.roll.norm_sqr() * s)
        .collect();
    let r_peak = response.iter().copied().fold(0.0_f64, f64::max);
    let energetic = o
        .rao
        .iter()
        .zip(&response)
        .filter(|(_, r)| r_peak > 0.0 && **r >= ENERGY_SHARE * r_peak)
        .map(|((rao, _), _)| rao.omega_e)
        .filter(|w| w.is_finite());
    let Some((lo, hi)) = energetic.fold(None, |acc: Option<(f64, f64)>, w| {
        Some(acc.map_or((w, w), |(a, b)| (a.min(w), b.max(w))))
    }) else {
        return (None, None);
    };
    (
        Some((lo * 2.0).floor() / 2.0),
        Some((hi * 2.0).ceil() / 2.0),
    )
}
