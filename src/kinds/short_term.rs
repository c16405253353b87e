//! Kind `short-term`: the S@S short-term analysis in one sea state (spec/sheets.md §1).

use super::schema::{
    self, Bound, Column, Content, Default as D, Example as X, List, Params, Row, SheetSpec, Ty,
};
use super::ship::{p, resolve, SHIP_ROWS};
use super::take;
use super::variants::Override;
use super::{
    append_formulas, log_sheet, read_formulas, results_sheet, table_sheet, Kind, KindInfo,
    ResultEntry, ResultKey, RunOutput, TCell, Table,
};
use crate::engine::Scalar;
use crate::models::cfe::Condition;
use crate::models::phase_deg;
use crate::models::responses::{Operator, Point};
use crate::models::short_term::{in_g, PeakRule, PointStatistics, ShortTermCase, Spreading};
use crate::models::waves::{PeakBasis, SeaState, SpectrumShape, BUCKLEY_STEEPNESS};
use crate::workbook::write::{ChartKind, ChartOut};
use crate::workbook::{Book, Problem};

/// The kind.
pub struct ShortTerm;

const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

const CASE_ROWS: &[Row] = &[
    Row::Section("Operating condition"),
    p(
        "speed_kn",
        "ship speed V",
        "kn",
        Ty::Number(Bound::Incl(0.0), Bound::Open),
        D::Required,
        X::Num(38.0),
        "service speed",
    ),
    p(
        "heading_deg",
        "wave heading μ (0 following, 90 beam from starboard, 180 head)",
        "deg",
        ANY,
        D::Required,
        X::Num(150.0),
        "bow-quartering seas from starboard; reduced modulo 360°",
    ),
    Row::Section("Sea state"),
    p(
        "hs_m",
        "significant wave height Hs",
        "m",
        POS,
        D::Required,
        X::Num(2.5),
        "",
    ),
    p(
        "tz_s",
        "mean zero up-crossing period Tz",
        "s",
        POS,
        D::Required,
        X::Num(6.5),
        "Tp follows exactly from γ",
    ),
    p(
        "gamma",
        "JONSWAP peak enhancement γ (1 = ITTC/PM)",
        "—",
        Ty::Number(Bound::Incl(1.0), Bound::Incl(10.0)),
        D::Num(1.0),
        X::Num(1.0),
        "",
    ),
    p(
        "reference_period_s",
        "reference period for peaks (0 = RMS only)",
        "s",
        Ty::Number(Bound::Incl(0.0), Bound::Open),
        D::Num(300.0),
        X::Num(300.0),
        "most probable peak σ √(2 ln N), N = T_ref / Tz",
    ),
    p(
        "peak_count_basis",
        "cycles counted with the wave or the response Tz",
        "wave|response",
        Ty::Word(&["wave", "response"]),
        D::Word("wave"),
        X::Text("wave"),
        "wave: the S@S rule",
    ),
    Row::Section("Selected point (x from AP, y to port, z from baseline)"),
    p(
        "point_x_m",
        "x of the point",
        "m",
        ANY,
        D::Required,
        X::Num(75.0),
        "forward passenger area, assumed",
    ),
    p(
        "point_y_m",
        "y of the point (positive to port)",
        "m",
        ANY,
        D::Num(0.0),
        X::Num(3.0),
        "off the centreline, so roll enters",
    ),
    p(
        "point_z_m",
        "z of the point",
        "m",
        ANY,
        D::Required,
        X::Num(7.5),
        "upper deck, assumed",
    ),
    p(
        "local_draught_m",
        "local draught at the point's x (slamming, emergence)",
        "m",
        POS,
        D::Key("draught_m"),
        X::Num(2.0),
        "assumed",
    ),
    p(
        "freeboard_m",
        "freeboard at the point's x (deck wetness)",
        "m",
        POS,
        D::Required,
        X::Num(4.8),
        "assumed",
    ),
    p(
        "operator_half_stance_m",
        "operator half stance width l",
        "m",
        POS,
        D::Num(0.25),
        X::Num(0.25),
        "MII",
    ),
    p(
        "operator_cg_height_m",
        "operator centre of gravity above the deck h",
        "m",
        POS,
        D::Num(1.0),
        X::Num(1.0),
        "MII",
    ),
];

const LOCATIONS: List = List {
    columns: &[
        Column {
            key: "name",
            ty: Ty::Name,
            required: true,
            unit: "",
        },
        Column {
            key: "x_m",
            ty: ANY,
            required: true,
            unit: "m from AP",
        },
        Column {
            key: "y_m",
            ty: ANY,
            required: true,
            unit: "m, positive to port",
        },
        Column {
            key: "z_m",
            ty: ANY,
            required: true,
            unit: "m from baseline",
        },
        Column {
            key: "local_draught_m",
            ty: POS,
            required: false,
            unit: "m; default draught_m",
        },
        Column {
            key: "freeboard_m",
            ty: POS,
            required: false,
            unit: "m; blank = no deck wetness",
        },
    ],
    unique: &["name"],
    examples: &[
        &[
            X::Text("bridge"),
            X::Num(70.0),
            X::Num(0.0),
            X::Num(11.0),
            X::Empty,
            X::Empty,
        ],
        &[
            X::Text("saloon fwd port"),
            X::Num(60.0),
            X::Num(5.0),
            X::Num(7.5),
            X::Empty,
            X::Empty,
        ],
        &[
            X::Text("saloon aft starboard"),
            X::Num(20.0),
            X::Num(-5.0),
            X::Num(7.5),
            X::Empty,
            X::Empty,
        ],
        &[
            X::Text("bow keel"),
            X::Num(85.0),
            X::Num(0.0),
            X::Num(0.5),
            X::Num(1.2),
            X::Num(6.0),
        ],
    ],
};

const GUIDANCE: &[&str] = &[
    "seakeep short-term analysis (S@S Short_term_stat): closed-form RAOs and responses in one sea state",
    "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Axes: x forward from AP, y to port, z up from the baseline.",
    schema::COLOUR_GUIDE,
];

/// Rows of the signature sheet: ship, condition, sea state, point.
pub const ROWS: &[Row] =
    &schema::concat_rows::<{ SHIP_ROWS.len() + CASE_ROWS.len() }>(SHIP_ROWS, CASE_ROWS);

const SHEETS: &[SheetSpec] = &[
    SheetSpec { name: "Short_term_stat", required: true, guidance: GUIDANCE, content: Content::Params(ROWS, None) },
    SheetSpec {
        name: "Locations",
        required: false,
        guidance: &["Optional: more locations for the table 'points' (x from AP, y to port, z from the baseline)."],
        content: Content::List(LOCATIONS),
    },
    schema::FORMULAS_SHEET,
];

const RESULT_KEYS: &[ResultKey] = result_keys![
    "block_coefficient", "block coefficient C_B used", "—";
    "roll_period_s", "natural roll period used", "s";
    "froude_number", "Froude number V/√(g Lpp)", "—";
    "tp_s", "peak period Tp of the spectrum", "s";
    "wave_cycles", "wave cycles N = T_ref/Tz in the reference period", "—";
    "heave_rms_m", "RMS heave", "m";
    "heave_max_m", "most probable peak heave", "m";
    "pitch_rms_deg", "RMS pitch", "deg";
    "pitch_max_deg", "most probable peak pitch", "deg";
    "roll_rms_deg", "RMS roll", "deg";
    "roll_max_deg", "most probable peak roll", "deg";
    "vertical_motion_max_m", "most probable peak vertical motion at the point", "m";
    "acc_vertical_rms_g", "RMS vertical acceleration at the point", "g";
    "acc_vertical_max_g", "most probable peak vertical acceleration at the point", "g";
    "acc_longitudinal_max_g", "most probable peak longitudinal acceleration at the point", "g";
    "acc_transverse_max_g", "most probable peak transverse acceleration at the point", "g";
    "acc_horizontal_max_g", "most probable peak horizontal acceleration at the point (σ_h² = σ_x² + σ_y²)", "g";
    "relative_motion_max_m", "most probable peak relative vertical motion at the point", "m";
    "relative_velocity_max_m_s", "most probable peak relative vertical velocity at the point", "m/s";
    "vbm_rms_mnm", "RMS vertical wave bending moment amidships", "MN·m";
    "vbm_max_mnm", "most probable peak vertical wave bending moment amidships", "MN·m";
    "slams_per_hour", "slams per hour at the point (Ochi)", "1/h";
    "slams_in_period", "slams in the reference period", "—";
    "deck_wetness_per_hour", "deck wetness events per hour at the point", "1/h";
    "deck_wetness_in_period", "deck wetness events in the reference period", "—";
    "emergence_per_hour", "emergences per hour at the point", "1/h";
    "msi_pct", "motion sickness incidence at the point, 2 h", "%";
    "lfe_rms_g", "RMS lateral force estimator at the point", "g";
    "mii_per_hour", "motion induced interruptions per hour at the point", "1/h";
    "mii_per_minute", "motion induced interruptions per minute at the point", "1/min";
];

const RAO_COLUMNS: &[&str] = &[
    "omega_rad_s",
    "omega_e_rad_s",
    "heave_amp_m_m",
    "heave_phase_deg",
    "pitch_amp_deg_m",
    "pitch_over_k",
    "pitch_phase_deg",
    "roll_amp_deg_m",
    "roll_phase_deg",
    "vertical_amp_m_m",
    "vertical_phase_deg",
    "vertical_acc_m_s2_m",
    "longitudinal_amp_m_m",
    "longitudinal_acc_m_s2_m",
    "transverse_amp_m_m",
    "transverse_acc_m_s2_m",
    "relative_motion_m_m",
    "relative_velocity_m_s_m",
    "vbm_mnm_m",
];

const POINT_COLUMNS: &[&str] = &[
    "name",
    "x_m",
    "y_m",
    "z_m",
    "vertical_motion_max_m",
    "acc_vertical_rms_g",
    "acc_vertical_max_g",
    "acc_longitudinal_max_g",
    "acc_transverse_max_g",
    "acc_horizontal_max_g",
    "relative_motion_max_m",
    "relative_velocity_max_m_s",
    "slams_per_hour",
    "slams_in_period",
    "deck_wetness_per_hour",
    "deck_wetness_in_period",
    "emergence_per_hour",
    "msi_pct",
    "lfe_rms_g",
    "mii_per_hour",
    "mii_per_minute",
];

fn at(params: &Params, key: &str, msg: String) -> Problem {
    match params.cell(key) {
        Some((s, r)) => Problem::cell(&s, r, 2, msg).with_key(key),
        None => Problem::sheet("Short_term_stat", msg).with_key(key),
    }
}

/// A named location (the selected point is "point").
struct Location {
    name: String,
    xyz: (f64, f64, f64),
    point: Point,
    has_freeboard: bool,
}

/// The template's fast ferry as a [`Ship`](crate::models::cfe::Ship) (for benchmarks and
/// examples that need the template's ship without a workbook).
///
/// # Errors
/// A template value the ship model refuses (not the case for the committed template).
pub fn template_ship() -> Result<crate::models::cfe::Ship, Vec<Problem>> {
    super::ship::template_ship(ROWS, SHEETS, "Short_term_stat")
}

/// The static facts of the kind.
const INFO: KindInfo = KindInfo {
    name: "short-term",
    signature: "Short_term_stat",
    description: "short-term analysis in one sea state (S@S Short_term_stat)",
    sheets: SHEETS,
    result_keys: RESULT_KEYS,
    models: &[
        "wave-spectrum",
        "encounter-frequency",
        "spectral-moments",
        "cfe-heave-pitch",
        "cfe-roll",
        "cfe-vbm",
        "point-responses",
        "slamming-wetness",
        "msi",
        "lfe-mii",
        "short-term-peaks",
    ],
};

impl Kind for ShortTerm {
    fn info(&self) -> &'static KindInfo {
        &INFO
    }

    fn evaluate(&self, book: &Book, overrides: &[Override]) -> Result<RunOutput, Vec<Problem>> {
        let mut problems = schema::check_sheets(book, SHEETS);
        let p = &mut problems;
        let params = take(schema::read_params(book, SHEETS, overrides), p);
        let locations = take(schema::read_list(book, &SHEETS[1]), p);
        let variables = super::formula_variables(SHEETS, RESULT_KEYS);
        let formulas = take(read_formulas(book, &variables), p);
        let (Some(mut params), Some(records), Some((formula_rows, formulas))) =
            (params, locations, formulas)
        else {
            return Err(problems);
        };
        if !problems.is_empty() {
            return Err(problems);
        }
        schema::apply_defaults(&mut params, SHEETS);
        let (ship, mut warnings) = resolve(&mut params, "Short_term_stat")?;
        let num = |k: &str| params.num(k).unwrap_or(f64::NAN);
        let mut log = Vec::new();

        let shape = SpectrumShape::new(num("gamma"))
            .map_err(|e| vec![at(&params, "gamma", e.to_string())])?;
        let sea = SeaState::from_tz(num("hs_m"), num("tz_s"), shape)
            .map_err(|e| vec![at(&params, e.quantity, e.to_string())])?;
        let condition = Condition::new(num("speed_kn"), num("heading_deg"))
            .map_err(|e| vec![at(&params, e.quantity, e.to_string())])?;
        let operator = Operator::new(num("operator_half_stance_m"), num("operator_cg_height_m"))
            .map_err(|e| vec![at(&params, e.quantity, e.to_string())])?;
        let (l, kg) = (ship.particulars().lpp, ship.particulars().kg);
        let mut locs = vec![Location {
            name: "point".into(),
            xyz: (num("point_x_m"), num("point_y_m"), num("point_z_m")),
            point: Point::new(
                num("point_x_m"),
                num("point_y_m"),
                num("point_z_m"),
                l,
                kg,
                num("local_draught_m"),
                num("freeboard_m"),
            )
            .map_err(|e| vec![at(&params, e.quantity, e.to_string())])?,
            has_freeboard: true,
        }];
        let mut list_problems = Vec::new();
        for r in &records {
            let (x, y, z) = (
                r.num("x_m").unwrap_or(f64::NAN),
                r.num("y_m").unwrap_or(f64::NAN),
                r.num("z_m").unwrap_or(f64::NAN),
            );
            let fb = r.num("freeboard_m");
            let draught = r
                .num("local_draught_m")
                .unwrap_or(ship.particulars().draught);
            match Point::new(x, y, z, l, kg, draught, fb.unwrap_or(f64::INFINITY)) {
                Ok(point) => locs.push(Location {
                    name: r.text("name").unwrap_or_default().to_string(),
                    xyz: (x, y, z),
                    point,
                    has_freeboard: fb.is_some(),
                }),
                Err(e) => list_problems.push(Problem::cell("Locations", r.row, 0, e.to_string())),
            }
        }
        if !list_problems.is_empty() {
            return Err(list_problems);
        }

        let spreading = if params.word("spreading") == Some("cos2") {
            Spreading::Cos2
        } else {
            Spreading::LongCrested
        };
        let case = ShortTermCase {
            ship: ship.clone(),
            condition,
            sea,
            spreading,
            include_gravity: params.switch("include_gravity").unwrap_or(false),
            operator,
            points: locs.iter().map(|l| l.point).collect(),
        };
        let m = case
            .moments()
            .map_err(|e| vec![Problem::general(format!("integration failed: {e}"))])?;
        log.push(format!(
            "integration: composite Simpson over ω ∈ [{:.4}, {:.4}] rad/s (0.2–6 ω_p) with {} points{}",
            case.sea.integration_range().0,
            case.sea.integration_range().1,
            m.grid_points,
            if spreading == Spreading::Cos2 { ", 11 spreading directions (cos², 15° apart)" } else { "" }
        ));
        if !m.converged {
            warnings.push(
                "the integration did not converge to 0.1 % at 6401 points; results use 6401 points"
                    .into(),
            );
        }
        if let Some(w0) = condition.zero_encounter_omega() {
            let (lo, hi) = case.sea.integration_range();
            if w0 >= lo && w0 <= hi {
                log.push(format!(
                    "ω_e = 0 at ω = {w0:.4} rad/s lies inside the integration range (speed {} kn, heading {}°, Tz {} s); treated as an ordinary point with the floor |ω_e| ≥ 1e-3 rad/s in the roll damping and excitation",
                    num("speed_kn"), condition.heading_deg, num("tz_s")
                ));
            }
        }
        if sea.steepness() > BUCKLEY_STEEPNESS {
            warnings.push(format!(
                "the sea state Hs {} m, Tp {:.3} s has steepness H/λ = {:.4}, above the Buckley limit {BUCKLEY_STEEPNESS}",
                sea.hs(),
                sea.tp(),
                sea.steepness()
            ));
        }
        log.extend(super::ship::ship_log(&params, &ship));
        log.push("slamming threshold velocity v_th = 0.093 √(g Lpp) (Ochi); dynamic swell-up is not modelled".into());
        log.push("MII: small-angle form without Graham's −(h/3)·φ̈ term; MSI from the mean absolute vertical acceleration and ω̄ in rad/s".into());

        // Statistics.
        let t_ref = num("reference_period_s");
        let rule = PeakRule {
            reference_period: t_ref,
            basis: if params.word("peak_count_basis") == Some("response") {
                PeakBasis::Response
            } else {
                PeakBasis::Wave
            },
        };
        let tz = sea.tz();
        let stats: Vec<PointStatistics> = locs
            .iter()
            .zip(&m.points)
            .map(|(loc, pm)| PointStatistics::new(pm, &loc.point, &rule, tz, l, &operator))
            .collect();
        let deg = |x: f64| x.to_degrees();
        let heave = rule.peak(&m.heave, tz);
        let pitch = rule.peak(&m.pitch, tz);
        let roll = rule.peak(&m.roll, tz);
        let vbm = rule.peak(&m.vbm, tz);
        if heave
            .iter()
            .chain(&pitch)
            .chain(&roll)
            .chain(&vbm)
            .any(|p| p.clamped)
            || stats.iter().any(|s| s.clamped)
        {
            warnings.push(format!(
                "fewer than e^½ ≈ 1.65 cycles in the reference period of {t_ref} s: most probable peaks set to σ"
            ));
        }
        let s = &stats[0];
        let mp = |p: Option<crate::models::waves::Peak>, f: f64| p.map(|p| p.most_probable * f);
        let values: Vec<Option<f64>> = vec![
            Some(ship.particulars().block_coefficient),
            Some(ship.roll_period()),
            Some(ship.froude_number(condition.speed)),
            Some(sea.tp()),
            Some(if t_ref > 0.0 { t_ref / tz } else { 0.0 }),
            Some(m.heave.sigma()),
            mp(heave, 1.0),
            Some(deg(m.pitch.sigma())),
            mp(pitch, 180.0 / std::f64::consts::PI),
            Some(deg(m.roll.sigma())),
            mp(roll, 180.0 / std::f64::consts::PI),
            s.vertical_motion_max,
            Some(in_g(s.acc_vertical_rms)),
            s.acc_vertical_max.map(in_g),
            s.acc_longitudinal_max.map(in_g),
            s.acc_transverse_max.map(in_g),
            s.acc_horizontal_max.map(in_g),
            s.relative_motion_max,
            s.relative_velocity_max,
            Some(m.vbm.sigma() / 1e6),
            mp(vbm, 1e-6),
            Some(s.slams_per_hour),
            Some(s.slams_in_period),
            Some(s.deck_wetness_per_hour),
            Some(s.deck_wetness_in_period),
            Some(s.emergence_per_hour),
            Some(s.msi_pct),
            Some(in_g(s.lfe_rms)),
            Some(s.mii_per_hour),
            Some(s.mii_per_hour / 60.0),
        ];
        let exp = |p: Option<crate::models::waves::Peak>, f: f64| p.map(|p| p.expected * f);
        let expected: Vec<(&str, Option<f64>)> = vec![
            ("heave_max_m", exp(heave, 1.0)),
            ("pitch_max_deg", exp(pitch, 180.0 / std::f64::consts::PI)),
            ("roll_max_deg", exp(roll, 180.0 / std::f64::consts::PI)),
            ("vertical_motion_max_m", s.expected[0]),
            ("acc_vertical_max_g", s.expected[1].map(in_g)),
            ("acc_longitudinal_max_g", s.expected[2].map(in_g)),
            ("acc_transverse_max_g", s.expected[3].map(in_g)),
            ("acc_horizontal_max_g", s.expected[4].map(in_g)),
            ("relative_motion_max_m", s.expected[5]),
            ("relative_velocity_max_m_s", s.expected[6]),
            ("vbm_max_mnm", exp(vbm, 1e-6)),
        ];
        let mut results: Vec<ResultEntry> = RESULT_KEYS
            .iter()
            .zip(values)
            .map(|(k, v)| {
                let note = expected
                    .iter()
                    .find(|(n, _)| *n == k.key)
                    .and_then(|(_, e)| *e)
                    .map(|e| format!("expected largest value {e:.6}"))
                    .unwrap_or_default();
                ResultEntry {
                    key: k.key.into(),
                    quantity: k.quantity.into(),
                    unit: k.unit.into(),
                    value: v.filter(|x| x.is_finite()).map(Scalar::Number),
                    note,
                }
            })
            .collect();

        // Plugin formulas: every scalar input (values used) and result.
        let mut inputs = super::input_quantities(&params, SHEETS);
        inputs.number("heading_deg", Some(condition.heading_deg));
        append_formulas(&mut results, &inputs, &formulas)?;

        // Tables.
        let rao_rows = case.rao_rows(&m.grid, &locs[0].point);
        let rao = Table {
            name: "rao".into(),
            columns: RAO_COLUMNS.iter().map(|c| c.to_string()).collect(),
            rows: rao_rows
                .iter()
                .map(|(r, pr)| {
                    [
                        r.omega,
                        r.omega_e,
                        r.heave.norm(),
                        phase_deg(r.heave),
                        deg(r.pitch.norm()),
                        r.pitch.norm() / r.k,
                        phase_deg(r.pitch),
                        deg(r.roll.norm()),
                        phase_deg(r.roll),
                        pr.vertical.norm(),
                        phase_deg(pr.vertical),
                        pr.acc_vertical(),
                        pr.longitudinal.norm(),
                        pr.acc_longitudinal(),
                        pr.transverse.norm(),
                        pr.acc_transverse(),
                        pr.relative.norm(),
                        r.omega_e.abs() * pr.relative.norm(),
                        r.vbm / 1e6,
                    ]
                    .into_iter()
                    .map(TCell::from)
                    .collect()
                })
                .collect(),
        };
        let spectrum = Table {
            name: "spectrum".into(),
            columns: vec!["omega_rad_s".into(), "s_m2_s".into()],
            rows: m
                .grid
                .omega
                .iter()
                .map(|w| vec![TCell::from(*w), TCell::from(sea.density(*w))])
                .collect(),
        };
        let mut tables = vec![rao, spectrum];
        if !records.is_empty() {
            let rows = locs
                .iter()
                .zip(&stats)
                .skip(1)
                .map(|(loc, s)| {
                    let wet = |x: f64| {
                        if loc.has_freeboard {
                            TCell::from(x)
                        } else {
                            TCell::Null
                        }
                    };
                    vec![
                        TCell::Text(loc.name.clone()),
                        TCell::from(loc.xyz.0),
                        TCell::from(loc.xyz.1),
                        TCell::from(loc.xyz.2),
                        TCell::from(s.vertical_motion_max),
                        TCell::from(in_g(s.acc_vertical_rms)),
                        TCell::from(s.acc_vertical_max.map(in_g)),
                        TCell::from(s.acc_longitudinal_max.map(in_g)),
                        TCell::from(s.acc_transverse_max.map(in_g)),
                        TCell::from(s.acc_horizontal_max.map(in_g)),
                        TCell::from(s.relative_motion_max),
                        TCell::from(s.relative_velocity_max),
                        TCell::from(s.slams_per_hour),
                        TCell::from(s.slams_in_period),
                        wet(s.deck_wetness_per_hour),
                        wet(s.deck_wetness_in_period),
                        TCell::from(s.emergence_per_hour),
                        TCell::from(s.msi_pct),
                        TCell::from(in_g(s.lfe_rms)),
                        TCell::from(s.mii_per_hour),
                        TCell::from(s.mii_per_hour / 60.0),
                    ]
                })
                .collect();
            tables.push(Table {
                name: "points".into(),
                columns: POINT_COLUMNS.iter().map(|c| c.to_string()).collect(),
                rows,
            });
        }

        // Workbook: echoed inputs, Results, tables with charts, Log.
        let input_name = super::input_name(book);
        let mut workbook = super::echo_inputs(
            book,
            SHEETS,
            &params,
            &formula_rows,
            &[("Locations", &records)],
            None,
            &[],
        );
        workbook.push(results_sheet(self, &input_name, &results));
        let n = tables[0].rows.len() as u32;
        let chart = |title: &str, y: &str, series: Vec<(&str, u16)>, anchor: (u32, u16)| ChartOut {
            kind: ChartKind::Lines,
            title: title.into(),
            x_title: "wave frequency ω (rad/s)".into(),
            y_title: y.into(),
            x_col: 0,
            series: series
                .into_iter()
                .map(|(n, c)| (n.to_string(), c))
                .collect(),
            rows: (1, n),
            log_y: false,
            anchor,
        };
        let charts = vec![
            chart("Heave RAO", "m/m", vec![("heave", 2)], (1, 20)),
            chart("Pitch RAO", "deg/m", vec![("pitch", 4)], (17, 20)),
            chart("Roll RAO", "deg/m", vec![("roll", 7)], (33, 20)),
            chart("VBM RAO amidships", "MN·m/m", vec![("VBM", 18)], (49, 20)),
        ];
        for (i, t) in tables.iter().enumerate() {
            workbook.push(table_sheet(
                t,
                if i == 0 { charts.clone() } else { Vec::new() },
            ));
        }
        workbook.push(log_sheet(&warnings, &log));
        Ok(RunOutput {
            results,
            tables,
            warnings,
            log,
            workbook,
        })
    }
}
