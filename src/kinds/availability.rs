//! Kind `availability`: availability and active-stabilisation cost of a fast craft at its
//! service speed over a scatter diagram and an incidence distribution (docs/WORKBOOKS.md §3).

use super::common::scatter::{normalise_list, normalise_matrix, trimmed};
use super::common::ship::{
    location_scale, outside_hull, rao_grid, rao_headings, read_ship, validity_warnings, SHIP_ROWS,
};
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Row, SheetSpec, Ty,
    Val, ANY, NONNEG, POS,
};
use super::driver::sheets::{block_chart_sheet, BlockChart};
use super::driver::types::{Check, KindInfo, TCell, Table};
use super::driver::words::Word;
use super::driver::{
    num, table, Chart, Col, Fmt, Kind, Notes, Part, ReadCtx, Report, Reported, ResultRow,
};
use crate::models::availability::{
    Availability as Computed, AvailabilityCase, Criterion, Damping, Governing, Location,
    LocationKind,
};
use crate::models::cfe::{Rao, Ship};
use crate::models::waves::{SeaState, SpectrumShape, BUCKLEY_STEEPNESS};
use crate::models::Share;
use crate::models::G;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, Fill, Out, SheetOut};
use crate::workbook::Problem;

/// The models the kind calls.
#[rustfmt::skip]
const MODELS: &[&str] = &["wave-spectrum", "encounter-frequency", "spectral-moments", "cfe-heave-pitch", "cfe-roll", "point-responses", "short-term-peaks", "availability"];

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "availability",
    "Main",
    "availability and active-stabilisation cost over a scatter diagram (S@S availability)",
    SHEETS,
    MODELS,
);

/// The kind.
pub struct Availability;

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::common::keys;
    pub use crate::kinds::common::keys::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const SPEED_KN: Param = keys::SPEED_KN.label("service speed V").example(X::Num(38.0), "SuperSeaCat Three service speed");
    pub const CLASS_CRITERIA: Param = Param::new("class_criteria", "criteria set (a name on sheet 'Class criteria')", "name", Ty::Name, D::Required).example(X::Text("HSC safety level 1"), "");
    pub const EQUIPMENT_COST_EUR: Param = Param::new("equipment_cost_eur", "equipment cost", "EUR", NONNEG, D::Required).example(X::Num(1_200_000.0), "assumed");
    pub const LABOUR_HOURS: Param = Param::new("labour_hours", "installation labour", "h", NONNEG, D::Num(2600.0)).example(X::Num(2600.0), "S@S default");
    pub const LABOUR_RATE_EUR_PER_H: Param = Param::new("labour_rate_eur_per_h", "labour rate", "EUR/h", NONNEG, D::Num(45.0)).example(X::Num(45.0), "S@S default");
    pub const OVERHEAD_PCT: Param = Param::new("overhead_pct", "overheads on labour", "%", Ty::Number(Bound::Incl(0.0), Bound::Incl(500.0)), D::Required).example(X::Num(100.0), "assumed");
    pub const MAINTENANCE_EUR_PER_YEAR: Param = Param::new("maintenance_eur_per_year", "maintenance", "EUR/year", NONNEG, D::Required).example(X::Num(25_000.0), "assumed");
    pub const SERVICE_LIFE_YEARS: Param = Param::new("service_life_years", "service life", "years", POS, D::Num(20.0)).example(X::Num(20.0), "");
}

#[rustfmt::skip]
const CONDITION_ROWS: &[Row] = &[
    Row::Section("Operating condition"),
    key::SPEED_KN.row(),
    key::CLASS_CRITERIA.row(),
];

const MAIN_ROWS: &[Row] = &sheet_spec::concat_rows::<{ SHIP_ROWS.len() + CONDITION_ROWS.len() }>(
    SHIP_ROWS,
    CONDITION_ROWS,
);

/// The columns of the list `LOCATIONS`, each declared once.
#[rustfmt::skip]
pub(crate) mod locations {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const NAME: Column = col("name", Ty::Name, true, "");
    pub const KIND: Column = col("kind", Ty::Word(LocationKind::WORDS), true, "horizontal or vertical");
    pub const X_M: Column = col("x_m", ANY, true, "m from AP").plausible(-1000.0, 1000.0);
    pub const Y_M: Column = col("y_m", ANY, true, "m, positive to port").plausible(-1000.0, 1000.0);
    pub const Z_M: Column = col("z_m", ANY, true, "m from baseline").plausible(-1000.0, 1000.0);
}

#[rustfmt::skip]
const LOCATIONS: List = List {
    columns: &[locations::NAME, locations::KIND, locations::X_M, locations::Y_M, locations::Z_M],
    unique: &["name"],
    examples: &[
        &[X::Text("upper deck at FP"), X::Text("horizontal"), X::Num(88.0), X::Num(0.0), X::Num(7.5)],
        &[X::Text("upper deck port"), X::Text("horizontal"), X::Num(44.0), X::Num(8.55), X::Num(7.5)],
        &[X::Text("upper deck starboard"), X::Text("horizontal"), X::Num(44.0), X::Num(-8.55), X::Num(7.5)],
        &[X::Text("centre of gravity"), X::Text("vertical"), X::Num(44.0), X::Num(0.0), X::Num(6.0)],
    ],
};

#[rustfmt::skip]
const SCATTER_ROWS: &[Row] = &[key::GAMMA.example(X::Num(1.0), "").row()];

/// The columns of the list `INCIDENCE`, each declared once.
#[rustfmt::skip]
pub(crate) mod incidence {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg: 0 following, 90 beam from starboard, 180 head");
    pub const PROBABILITY: Column = col("probability", ANY, true, "probability or count");
}

#[rustfmt::skip]
const INCIDENCE: List = List {
    columns: &[incidence::HEADING_DEG, incidence::PROBABILITY],
    unique: &[],
    examples: &[
        &[X::Num(0.0), X::Num(0.125)],
        &[X::Num(45.0), X::Num(0.125)],
        &[X::Num(90.0), X::Num(0.125)],
        &[X::Num(135.0), X::Num(0.125)],
        &[X::Num(180.0), X::Num(0.125)],
        &[X::Num(225.0), X::Num(0.125)],
        &[X::Num(270.0), X::Num(0.125)],
        &[X::Num(315.0), X::Num(0.125)],
    ],
};

/// The columns of the list `CRITERIA`, each declared once.
#[rustfmt::skip]
pub(crate) mod criteria {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const NAME: Column = col("name", Ty::Name, true, "");
    pub const REFERENCE_PERIOD_S: Column = col("reference_period_s", NONNEG, true, "s; 0 compares RMS values");
    pub const MAX_HORIZONTAL_ACC_G: Column = col("max_horizontal_acc_g", POS, true, "g");
    pub const MAX_VERTICAL_ACC_G: Column = col("max_vertical_acc_g", POS, true, "g");
}

#[rustfmt::skip]
const CRITERIA: List = List {
    columns: &[criteria::NAME, criteria::REFERENCE_PERIOD_S, criteria::MAX_HORIZONTAL_ACC_G, criteria::MAX_VERTICAL_ACC_G],
    unique: &["name"],
    examples: &[
        &[X::Text("HSC safety level 1"), X::Num(300.0), X::Num(0.20), X::Num(1.00)],
        &[
            X::Text("comfort (to be verified)"),
            X::Num(0.0),
            X::Num(0.04),
            X::Num(0.05),
        ],
    ],
};

#[rustfmt::skip]
const COST_ROWS: &[Row] = &[
    Row::Section("Active stabilisation cost"),
    key::EQUIPMENT_COST_EUR.row(),
    key::LABOUR_HOURS.row(),
    key::LABOUR_RATE_EUR_PER_H.row(),
    key::OVERHEAD_PCT.row(),
    key::MAINTENANCE_EUR_PER_YEAR.row(),
    key::SERVICE_LIFE_YEARS.row(),
];

const GUIDE: &str = "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Axes: x forward from AP, y to port, z up from the baseline.";

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Main",
        required: true,
        guidance: &[
            "seakeep availability and active-stabilisation cost (S@S availability workbook)",
            GUIDE,
            sheet_spec::COLOUR_GUIDE,
        ],
        content: Content::Params(MAIN_ROWS, None),
    },
    SheetSpec {
        name: "Locations",
        required: true,
        guidance: &["Locations judged on their horizontal (σ_h² = σ_x² + σ_y²) or vertical acceleration. x from AP, y to port, z from the baseline.", "The template's upper deck is at z = 7.5 m (assumed)."],
        content: Content::List(LOCATIONS),
    },
    SheetSpec {
        name: "Scatter diag.",
        required: true,
        guidance: &["Scatter diagram Hs (m) × Tz (s), probabilities or counts (normalised to 1 with a warning). Default: IACS Rec. 34 North Atlantic (per 100 000)."],
        content: Content::ParamsMatrix(SCATTER_ROWS, MatrixSpec { corner: "Hs \\ Tz", accepts: &[PeriodKind::Tz], template_csv: include_str!("../../data/iacs_rec34_north_atlantic.csv") }),
    },
    SheetSpec {
        name: "Incidence distrib.",
        required: true,
        guidance: &["Wave incidence distribution (normalised to 1 with a warning).", GUIDE],
        content: Content::List(INCIDENCE),
    },
    SheetSpec {
        name: "Class criteria",
        required: true,
        guidance: &["Acceleration criteria sets: most probable peak in the reference period (RMS when it is 0) at every location of each kind must not exceed the limit."],
        content: Content::List(CRITERIA),
    },
    SheetSpec { name: "Cost Data", required: true, guidance: &["Active stabilisation costs."], content: Content::Params(COST_ROWS, None) },
    sheet_spec::FORMULAS_SHEET,
];

/// The costs of the stabilisation (spec: labour, overhead, build, through life).
#[derive(Debug, Clone, Copy)]
struct Costs {
    equipment: f64,
    labour: f64,
    overhead: f64,
    build: f64,
    maintenance: f64,
    through_life: f64,
}

/// The typed input.
pub struct Input {
    case: AvailabilityCase,
    stabilised: bool,
    equipment_eur: f64,
    labour_hours: f64,
    labour_rate: f64,
    overhead_pct: f64,
    maintenance_eur: f64,
    service_life_years: f64,
}

/// The models' output.
pub struct Output {
    a: Computed,
    sel: usize,
    block_coefficient: f64,
    roll_period: f64,
    n_conditions: f64,
    costs: Costs,
    /// The RAOs used: per heading (μ ≤ 180° when mirror-symmetric), per ω of
    /// [`rao_grid`], both modes.
    raos: Vec<(f64, Vec<[Rao; 2]>)>,
}

type R = ResultRow<Output>;
#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("availability", "availability in the selected mode (active_stabilisation)", "—", Fmt::Real, |o| Some(o.a.total[o.sel])),
    R::new("availability_without_stabilisation", "availability without active stabilisation", "—", Fmt::Real, |o| Some(o.a.total[0])),
    R::new("availability_with_stabilisation", "availability with active stabilisation", "—", Fmt::Real, |o| Some(o.a.total[1])),
    R::new("block_coefficient", "block coefficient C_B used", "—", Fmt::Real, |o| Some(o.block_coefficient)),
    R::new("roll_period_s", "natural roll period used", "s", Fmt::Real, |o| Some(o.roll_period)),
    R::new("n_conditions", "conditions: Hs rows × Tz columns × headings", "—", Fmt::Count, |o| Some(o.n_conditions)),
    R::new("equipment_cost_eur", "equipment cost", "EUR", Fmt::Cost, |o| Some(o.costs.equipment)),
    R::new("labour_cost_eur", "labour cost", "EUR", Fmt::Cost, |o| Some(o.costs.labour)),
    R::new("overhead_cost_eur", "overhead cost", "EUR", Fmt::Cost, |o| Some(o.costs.overhead)),
    R::new("build_cost_eur", "build cost", "EUR", Fmt::Cost, |o| Some(o.costs.build)),
    R::new("maintenance_cost_eur_per_year", "maintenance cost", "EUR/year", Fmt::Cost, |o| Some(o.costs.maintenance)),
    R::new("through_life_cost_eur", "through-life cost", "EUR", Fmt::Cost, |o| Some(o.costs.through_life)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

/// One row of the `governing_acceleration` table.
struct GovRow {
    heading: f64,
    hs: f64,
    tz: f64,
    vertical: f64,
    horizontal: f64,
    criterion: Criterion,
}

const GOV_COLUMNS: &[Col<GovRow>] = &[
    Col::new("heading_deg", |r| num(r.heading)),
    Col::new("hs_m", |r| num(r.hs)),
    Col::new("tz_s", |r| num(r.tz)),
    Col::new("vertical_acc_g", |r| num(r.vertical / G)),
    Col::new("horizontal_acc_g", |r| num(r.horizontal / G)),
    Col::new("ratio_to_limit", |r| {
        num((r.vertical / r.criterion.max_vertical).max(r.horizontal / r.criterion.max_horizontal))
    }),
    Col::new("pass", |r| {
        TCell::Bool(
            r.vertical <= r.criterion.max_vertical && r.horizontal <= r.criterion.max_horizontal,
        )
    }),
];

const BY_HEADING_COLUMNS: &[Col<(Share, f64)>] = &[
    Col::new("heading_deg", |(s, _)| num(s.value)),
    Col::new("probability", |(s, _)| num(s.probability)),
    Col::new("availability", |(_, a)| num(*a)),
];

const BY_TZ_COLUMNS: &[Col<(f64, Option<f64>)>] = &[
    Col::new("tz_s", |(t, _)| num(*t)),
    Col::new("availability", |(_, a)| num(*a)),
];

/// The class criterion named by `class_criteria` on sheet `Class criteria`.
fn criterion(ctx: &ReadCtx<'_>) -> Result<Criterion, Vec<Problem>> {
    let wanted = match ctx.params.get(&key::CLASS_CRITERIA) {
        Some(Val::Text(t)) => t.clone(),
        _ => String::new(),
    };
    let criteria = ctx.list("Class criteria");
    let Some(crit) = criteria.iter().find(|r| {
        r.text(&criteria::NAME)
            .is_some_and(|n| n.eq_ignore_ascii_case(&wanted))
    }) else {
        let names: Vec<&str> = criteria
            .iter()
            .filter_map(|r| r.text(&criteria::NAME))
            .collect();
        return Err(vec![ctx.at(
            &key::CLASS_CRITERIA,
            format!(
                "class_criteria '{wanted}' is not a name on sheet 'Class criteria' (found: {})",
                names.join(", ")
            ),
        )]);
    };
    let need = |k: &Column| {
        crit.num(k).ok_or_else(|| {
            vec![Problem::cell(
                "Class criteria",
                crit.row,
                0,
                format!("'{}' needs a value", k.key),
            )]
        })
    };
    Ok(Criterion {
        reference_period: crit.num(&criteria::REFERENCE_PERIOD_S).unwrap_or(0.0),
        max_horizontal: need(&criteria::MAX_HORIZONTAL_ACC_G)? * G,
        max_vertical: need(&criteria::MAX_VERTICAL_ACC_G)? * G,
    })
}

/// The locations, x from midship and z from the centre of gravity.
fn locations(ctx: &mut ReadCtx<'_>, ship: &Ship) -> Result<Vec<Location>, Vec<Problem>> {
    let (lpp, kg) = (ship.particulars().lpp, ship.particulars().kg);
    let [sx, sy, sz] = location_scale(ctx);
    let recs = ctx.list("Locations");
    if recs.is_empty() {
        return Err(vec![Problem::sheet(
            "Locations",
            "at least one location is needed",
        )]);
    }
    let mut warnings = Vec::new();
    let mut out = Vec::new();
    for r in recs {
        let need = |k: &Column| r.need(k, "Locations");
        let (x, y, z) = match (
            need(&locations::X_M),
            need(&locations::Y_M),
            need(&locations::Z_M),
        ) {
            (Ok(x), Ok(y), Ok(z)) => (x * sx, y * sy, z * sz),
            (x, y, z) => return Err([x.err(), y.err(), z.err()].into_iter().flatten().collect()),
        };
        let name = r.text(&locations::NAME).unwrap_or_default();
        warnings.extend(outside_hull(name, (x, y, z), ship));
        out.push(Location {
            kind: r.word(&locations::KIND).unwrap_or(LocationKind::Horizontal),
            x_m: x - lpp / 2.0,
            y,
            z_rel: z - kg,
        });
    }
    ctx.notes.warnings.extend(warnings);
    Ok(out)
}

/// The two damping modes, each checked against the ship model.
fn modes(ctx: &ReadCtx<'_>, ship: &crate::models::cfe::Ship) -> Result<[Damping; 2], Vec<Problem>> {
    let keys = [
        (&key::ROLL_ADDED_DAMPING_OFF, &key::PITCH_DAMPING_OFF),
        (&key::ROLL_ADDED_DAMPING_ON, &key::PITCH_DAMPING_ON),
    ];
    let mut modes = [Damping {
        roll_added: 0.0,
        pitch: 0.0,
    }; 2];
    for (m, (roll, pitch)) in modes.iter_mut().zip(keys) {
        *m = Damping {
            roll_added: ctx.num(roll)?,
            pitch: ctx.num(pitch)?,
        };
        ship.with_damping(m.roll_added, m.pitch).map_err(|e| {
            let k = if e.quantity == crate::models::Quantity::PitchDamping {
                pitch
            } else {
                roll
            };
            vec![Problem::sheet("Main", format!("'{}' {}", k.key, e.message)).with_key(k.key)]
        })?;
    }
    Ok(modes)
}

impl Kind for Availability {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let ship = read_ship(ctx, "Main")?;
        let (scatter, w) = normalise_matrix(
            ctx.matrix("Scatter diag.")?,
            &ctx.sheet_name("Scatter diag."),
        )?;
        ctx.notes.warnings.extend(w);
        let inc_sheet = ctx.sheet_name("Incidence distrib.");
        let (incidence, w) = normalise_list(
            ctx.list("Incidence distrib."),
            &inc_sheet,
            (&incidence::HEADING_DEG, &incidence::PROBABILITY),
            true,
        )?;
        ctx.notes.warnings.extend(w);
        let locations = locations(ctx, &ship)?;
        let criterion = criterion(ctx)?;
        let shape = SpectrumShape::new(ctx.num(&key::GAMMA)?).map_err(|e| {
            vec![Problem::sheet("Scatter diag.", e.to_string()).with_key(key::GAMMA.key)]
        })?;
        let modes = modes(ctx, &ship)?;
        let validity = validity_warnings(&ship, &[ctx.num(&key::SPEED_KN)?], false);
        ctx.notes.warnings.extend(validity);
        Ok(Input {
            case: AvailabilityCase {
                ship,
                speed_kn: ctx.num(&key::SPEED_KN)?,
                shape,
                spreading: ctx.word(&key::SPREADING)?,
                include_gravity: ctx.switch(&key::INCLUDE_GRAVITY)?,
                scatter,
                incidence,
                locations,
                criterion,
                modes,
                fold_mirror: true,
            },
            stabilised: ctx.switch(&key::ACTIVE_STABILISATION)?,
            equipment_eur: ctx.num(&key::EQUIPMENT_COST_EUR)?,
            labour_hours: ctx.num(&key::LABOUR_HOURS)?,
            labour_rate: ctx.num(&key::LABOUR_RATE_EUR_PER_H)?,
            overhead_pct: ctx.num(&key::OVERHEAD_PCT)?,
            maintenance_eur: ctx.num(&key::MAINTENANCE_EUR_PER_YEAR)?,
            service_life_years: ctx.num(&key::SERVICE_LIFE_YEARS)?,
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let case = &input.case;
        let a = case
            .evaluate()
            .map_err(|e| vec![Problem::general(format!("availability model: {e}"))])?;
        sweep_notes(case, &a, notes);
        let labour = input.labour_hours * input.labour_rate;
        let overhead = input.overhead_pct / 100.0 * labour;
        let build = input.equipment_eur + labour + overhead;
        let sc = &case.scatter;
        let grid = rao_grid();
        let raos = rao_headings(&case.incidence)
            .into_iter()
            .map(|h| case.raos_used(h, &grid).map(|r| (h, r)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| vec![Problem::general(format!("availability model: {e}"))])?;
        Ok(Output {
            raos,
            sel: usize::from(input.stabilised),
            block_coefficient: case.ship.particulars().block_coefficient,
            roll_period: case.ship.roll_period(),
            n_conditions: (sc.hs.len() * sc.tz.len() * case.incidence.len()) as f64,
            costs: Costs {
                equipment: input.equipment_eur,
                labour,
                overhead,
                build,
                maintenance: input.maintenance_eur,
                through_life: build + input.maintenance_eur * input.service_life_years,
            },
            a,
        })
    }

    fn report(input: &Input, o: &Output) -> Report {
        let case = &input.case;
        let (sc, sel) = (&case.scatter, o.sel);
        let by_heading = table(
            "availability_by_heading",
            BY_HEADING_COLUMNS,
            case.incidence
                .iter()
                .copied()
                .zip(o.a.by_heading[sel].iter().copied()),
        );
        let by_tz = table(
            "availability_by_tz",
            BY_TZ_COLUMNS,
            sc.tz.iter().copied().zip(o.a.by_tz[sel].iter().copied()),
        );
        let mode = if input.stabilised {
            "with active stabilisation"
        } else {
            "without active stabilisation"
        };
        let [by_heading_chart, by_tz_chart] = charts(mode);
        Report {
            leading: Vec::new(),
            parts: vec![
                Part::Table(by_heading, vec![by_heading_chart]),
                Part::Table(by_tz, vec![by_tz_chart]),
                Part::Table(governing_table(input, o), Vec::new()),
                Part::Sheet(rao_chart_sheet(case.speed_kn, o)),
                Part::Table(rao_table(o), Vec::new()),
                Part::Sheet(grid_sheet(
                    &case.incidence,
                    sc,
                    &o.a.governing[sel],
                    &o.a.peak_factor,
                    &case.criterion,
                )),
            ],
            chart_note: format!(
                "{} kn, {} Hs × {} Tz sea states",
                crate::kinds::common::scatter::trimmed(case.speed_kn, 2),
                sc.hs.len(),
                sc.tz.len()
            ),
            checks: checks(&case.criterion, o.a.by_criterion[sel]),
            condition_keys: &[
                key::SPEED_KN,
                key::CLASS_CRITERIA,
                key::ACTIVE_STABILISATION,
            ],
            condition_tables: &["Scatter diag.", "Incidence distrib."],
            headline: &[
                "availability",
                "availability_without_stabilisation",
                "availability_with_stabilisation",
                "through_life_cost_eur",
            ],
            ..Report::default()
        }
    }
}

/// The `governing_acceleration` table: per heading, Hs and Tz the significant vertical and
/// horizontal accelerations of the governing location and the criterion judged.
fn governing_table(input: &Input, o: &Output) -> Table {
    let case = &input.case;
    let (sc, sel) = (&case.scatter, o.sel);
    let gov = case.incidence.iter().enumerate().flat_map(|(hi, s)| {
        let h = &s.value;
        sc.hs.iter().flat_map(move |hs| {
            sc.tz.iter().enumerate().map(move |(j, tz)| {
                let g = o.a.governing[sel][hi][j];
                let f = hs * o.a.peak_factor[j].0;
                GovRow {
                    heading: *h,
                    hs: *hs,
                    tz: *tz,
                    vertical: f * g.vertical,
                    horizontal: f * g.horizontal,
                    criterion: case.criterion,
                }
            })
        })
    });
    table("governing_acceleration", GOV_COLUMNS, gov)
}

/// The charts of availability by heading and against Tz, `mode` (with or without active
/// stabilisation) in their titles.
fn charts(mode: &str) -> [Chart; 2] {
    let by_heading = Chart {
        kind: ChartKind::Columns,
        title: format!("Availability by heading ({mode})"),
        x_title: "heading μ (deg; 0 following, 180 head)".into(),
        y_title: "availability".into(),
        x: "heading_deg",
        series: vec![("availability".into(), "availability")],
        log_y: false,
        anchor: (1, 5),
        ..Chart::default()
    };
    let by_tz = Chart {
        kind: ChartKind::Lines,
        title: format!("Availability against the zero-crossing period ({mode})"),
        x_title: "Tz (s)".into(),
        y_title: "availability given Tz (—)".into(),
        x: "tz_s",
        series: vec![("availability".into(), "availability")],
        log_y: false,
        anchor: (1, 3),
        ..Chart::default()
    };
    [by_heading, by_tz]
}

/// The `rao_used` table: per heading and ω the RAOs of both modes.
fn rao_table(o: &Output) -> Table {
    let grid = rao_grid();
    let rows = o
        .raos
        .iter()
        .flat_map(|(h, r)| grid.iter().zip(r).map(move |(w, [a, b])| (*h, *w, *a, *b)));
    table("rao_used", RAO_COLUMNS, rows)
}

type RaoRow = (f64, f64, Rao, Rao);
const RAO_COLUMNS: &[Col<RaoRow>] = &[
    Col::new("heading_deg", |r| num(r.0)),
    Col::new("omega_rad_s", |r| num(r.1)),
    Col::new("omega_e_rad_s", |r| num(r.2.omega_e)),
    Col::new("heave_amp_m_m", |r| num(r.2.heave.norm())),
    Col::new("pitch_amp_deg_m", |r| num(r.2.pitch.norm().to_degrees())),
    Col::new("roll_amp_deg_m", |r| num(r.2.roll.norm().to_degrees())),
    Col::new("pitch_stabilised_amp_deg_m", |r| {
        num(r.3.pitch.norm().to_degrees())
    }),
    Col::new("roll_stabilised_amp_deg_m", |r| {
        num(r.3.roll.norm().to_degrees())
    }),
];

/// Charts of the RAOs used against ω: heave, pitch and roll, both modes, a line per heading,
/// drawn from the `rao_used` table (a block of rows per heading).
fn rao_chart_sheet(speed_kn: f64, o: &Output) -> SheetOut {
    let v = trimmed(speed_kn, 3);
    let n = rao_grid().len() as u32;
    let col = |name: &str| RAO_COLUMNS.iter().position(|c| c.name == name).unwrap_or(0) as u16;
    let chart = |title: &str, y: &str, column: &str| BlockChart {
        title: format!("{title} RAO at {v} kn"),
        y_title: y.into(),
        x_col: col("omega_rad_s"),
        series: o
            .raos
            .iter()
            .enumerate()
            .map(|(k, (h, _))| {
                let first = 1 + k as u32 * n;
                (
                    format!("μ {}°", trimmed(*h, 4)),
                    col(column),
                    (first, first + n - 1),
                )
            })
            .collect(),
    };
    let charts = vec![
        chart("Heave", "heave amplitude (m per m)", "heave_amp_m_m"),
        chart("Pitch", "pitch amplitude (deg per m)", "pitch_amp_deg_m"),
        chart(
            "Roll (without active stabilisation)",
            "roll amplitude (deg per m)",
            "roll_amp_deg_m",
        ),
        chart(
            "Roll (with active stabilisation)",
            "roll amplitude (deg per m)",
            "roll_stabilised_amp_deg_m",
        ),
    ];
    block_chart_sheet(
        "rao_used_chart",
        "The closed-form RAOs the availability used (long-crested centre direction, amplitude per metre of wave amplitude, at midship) against the wave frequency ω, from the table rao_used (the next sheet, with ω_e beside every ω); a line per heading μ (0° following, 90° beam, 180° head seas).",
        "rao_used",
        "wave frequency ω (rad/s)",
        charts,
    )
}

/// The two acceleration limits of the criteria set, each with the share of the time it alone
/// holds (`by_criterion`: vertical, horizontal).
fn checks(c: &Criterion, by_criterion: [f64; 2]) -> Vec<Check> {
    let statistic = if c.reference_period > 0.0 {
        format!("most probable peak in {} s", trimmed(c.reference_period, 4))
    } else {
        "RMS".to_string()
    };
    let limit = |x: f64| format!("≤ {} g, {statistic}", trimmed(x / G, 4));
    Check::group(vec![
        (
            "vertical acceleration at the vertical locations".into(),
            limit(c.max_vertical),
            by_criterion[0],
        ),
        (
            "horizontal acceleration at the horizontal locations".into(),
            limit(c.max_horizontal),
            by_criterion[1],
        ),
    ])
}

/// The Log lines and warnings of the sweeps and the scatter.
fn sweep_notes(case: &AvailabilityCase, a: &Computed, notes: &mut Notes) {
    let sc = &case.scatter;
    notes.log.push(format!(
        "{} RAO sweeps ({} headings{} × {} Tz columns), largest Simpson grid {} points{}; one shared log-frequency lattice per heading",
        a.sweeps,
        case.incidence.len(),
        if case.mirror_symmetric() {
            ", μ and 360° − μ computed once (mirror-symmetric locations)"
        } else {
            ""
        },
        sc.tz.len(),
        a.grid.0,
        if a.grid.1 {
            ""
        } else {
            " (some sweeps did not converge to 0.1 %)"
        }
    ));
    if !a.grid.1 {
        notes
            .warnings
            .push("some sweeps did not converge to 0.1 % at 6401 points".into());
    }
    if a.peak_factor.iter().any(|p| p.1) {
        notes.warnings.push(
            "fewer than e^½ waves in the reference period for some Tz columns: peaks set to σ"
                .into(),
        );
    }
    let mut steep = Vec::new();
    for (k, hs) in sc.hs.iter().enumerate() {
        for (j, tz) in sc.tz.iter().enumerate() {
            if sc.p[k][j] > 0.0
                && SeaState::from_tz(*hs, *tz, case.shape)
                    .is_ok_and(|s| s.steepness() > BUCKLEY_STEEPNESS)
            {
                steep.push(format!("(Hs {}, Tz {})", trimmed(*hs, 6), trimmed(*tz, 6)));
            }
        }
    }
    if !steep.is_empty() {
        // The first few cells name the region; a warning is a line to read, not a table.
        const SHOWN: usize = 20;
        let more = match steep.len().saturating_sub(SHOWN) {
            0 => String::new(),
            n => format!(" and {n} more"),
        };
        notes.warnings.push(format!(
            "{} scatter cells with probability are steeper than the Buckley limit {BUCKLEY_STEEPNESS}: {}{more}",
            steep.len(),
            steep[..steep.len().min(SHOWN)].join(", ")
        ));
    }
}

/// Per heading, an Hs × Tz grid of the governing ratio to the limit, green where the ship
/// passes and red where it stops sailing.
fn grid_sheet(
    inc: &[Share],
    scatter: &crate::models::availability::Scatter,
    gov: &[Vec<Governing>],
    factor: &[(f64, bool)],
    c: &Criterion,
) -> SheetOut {
    let (hs, tz, p) = (&scatter.hs, &scatter.tz, &scatter.p);
    let mut s = SheetOut::new("governing_grid");
    s.put(0, 0, CellOut::new("Governing acceleration ÷ limit for every heading: the larger of vertical and horizontal; light blue = passes (≤ 1), red = fails. Blank = cell without probability.", Fill::Guidance));
    let mut row = 2;
    for (
        hi,
        Share {
            value: h,
            probability: ph,
        },
    ) in inc.iter().enumerate()
    {
        s.put(
            row,
            0,
            CellOut::new(
                format!("heading {h}° (probability {ph:.4})"),
                Fill::Guidance,
            )
            .bold(),
        );
        row += 1;
        s.put(row, 0, CellOut::new("Hs \\ Tz", Fill::Guidance).bold());
        for (j, t) in tz.iter().enumerate() {
            s.put(row, 1 + j as u16, CellOut::new(*t, Fill::Guidance).bold());
        }
        row += 1;
        for (k, hh) in hs.iter().enumerate() {
            s.put(row, 0, CellOut::new(*hh, Fill::Guidance).bold());
            for (j, _) in tz.iter().enumerate() {
                let g = gov[hi][j];
                let f = hh * factor[j].0;
                let ratio =
                    (f * g.vertical / c.max_vertical).max(f * g.horizontal / c.max_horizontal);
                let fill = if ratio <= 1.0 { Fill::Pass } else { Fill::Fail };
                let v = if p[k][j] > 0.0 {
                    Out::Number(ratio)
                } else {
                    Out::Blank
                };
                s.put(
                    row,
                    1 + j as u16,
                    CellOut::new(v, if p[k][j] > 0.0 { fill } else { Fill::Plain })
                        .format(crate::workbook::format::fixed(ratio, 3)),
                );
            }
            row += 1;
        }
        row += 1;
    }
    s.widths = (0..=tz.len() as u16)
        .map(|c| (c, if c == 0 { 12.0 } else { 9.0 }))
        .collect();
    s
}
