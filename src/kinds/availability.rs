//! Kind `availability`: availability and active-stabilisation cost of a fast craft at its
//! service speed over a scatter diagram and an incidence distribution (spec/sheets.md §3).

use super::scatter::{normalise_list, normalise_matrix};
use super::schema::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Row, SheetSpec, Ty,
    Val,
};
use super::ship::{p, resolve, SHIP_ROWS};
use super::take;
use super::variants::Override;
use super::{
    append_formulas, log_sheet, read_formulas, results_sheet, table_sheet, Kind, KindInfo,
    ResultKey, RunOutput, TCell, Table,
};
use crate::models::availability::{AvailabilityCase, Criterion, Damping, Location, LocationKind};
use crate::models::short_term::Spreading;
use crate::models::waves::SpectrumShape;
use crate::models::G;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, Out, SheetOut};
use crate::workbook::{Book, Problem};

/// The kind.
pub struct Availability;

const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
const NONNEG: Ty = Ty::Number(Bound::Incl(0.0), Bound::Open);
const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

const CONDITION_ROWS: &[Row] = &[
    Row::Section("Operating condition"),
    p(
        "speed_kn",
        "service speed V",
        "kn",
        NONNEG,
        D::Required,
        X::Num(38.0),
        "SuperSeaCat Three service speed",
    ),
    p(
        "class_criteria",
        "criteria set (a name on sheet 'Class criteria')",
        "name",
        Ty::Name,
        D::Required,
        X::Text("HSC safety level 1"),
        "",
    ),
];

const MAIN_ROWS: &[Row] =
    &schema::concat_rows::<{ SHIP_ROWS.len() + CONDITION_ROWS.len() }>(SHIP_ROWS, CONDITION_ROWS);

const LOCATIONS: List = List {
    columns: &[
        Column {
            key: "name",
            ty: Ty::Name,
            required: true,
            unit: "",
        },
        Column {
            key: "kind",
            ty: Ty::Word(&["horizontal", "vertical"]),
            required: true,
            unit: "horizontal or vertical",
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
    ],
    unique: &["name"],
    examples: &[
        &[
            X::Text("upper deck at FP"),
            X::Text("horizontal"),
            X::Num(88.0),
            X::Num(0.0),
            X::Num(7.5),
        ],
        &[
            X::Text("upper deck port"),
            X::Text("horizontal"),
            X::Num(44.0),
            X::Num(8.55),
            X::Num(7.5),
        ],
        &[
            X::Text("upper deck starboard"),
            X::Text("horizontal"),
            X::Num(44.0),
            X::Num(-8.55),
            X::Num(7.5),
        ],
        &[
            X::Text("centre of gravity"),
            X::Text("vertical"),
            X::Num(44.0),
            X::Num(0.0),
            X::Num(6.0),
        ],
    ],
};

const SCATTER_ROWS: &[Row] = &[p(
    "gamma",
    "JONSWAP peak enhancement γ (1 = ITTC/PM)",
    "—",
    Ty::Number(Bound::Incl(1.0), Bound::Incl(10.0)),
    D::Num(1.0),
    X::Num(1.0),
    "",
)];

const INCIDENCE: List = List {
    columns: &[
        Column {
            key: "heading_deg",
            ty: ANY,
            required: true,
            unit: "deg: 0 following, 90 beam from starboard, 180 head",
        },
        Column {
            key: "probability",
            ty: ANY,
            required: true,
            unit: "probability or count",
        },
    ],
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

const CRITERIA: List = List {
    columns: &[
        Column {
            key: "name",
            ty: Ty::Name,
            required: true,
            unit: "",
        },
        Column {
            key: "reference_period_s",
            ty: NONNEG,
            required: true,
            unit: "s; 0 compares RMS values",
        },
        Column {
            key: "max_horizontal_acc_g",
            ty: POS,
            required: true,
            unit: "g",
        },
        Column {
            key: "max_vertical_acc_g",
            ty: POS,
            required: true,
            unit: "g",
        },
    ],
    unique: &["name"],
    examples: &[
        &[
            X::Text("HSC safety level 1"),
            X::Num(300.0),
            X::Num(0.20),
            X::Num(1.00),
        ],
        &[
            X::Text("comfort (to be verified)"),
            X::Num(0.0),
            X::Num(0.04),
            X::Num(0.05),
        ],
    ],
};

const COST_ROWS: &[Row] = &[
    Row::Section("Active stabilisation cost"),
    p(
        "equipment_cost_eur",
        "equipment cost",
        "EUR",
        NONNEG,
        D::Required,
        X::Num(1_200_000.0),
        "assumed",
    ),
    p(
        "labour_hours",
        "installation labour",
        "h",
        NONNEG,
        D::Num(2600.0),
        X::Num(2600.0),
        "S@S default",
    ),
    p(
        "labour_rate_eur_per_h",
        "labour rate",
        "EUR/h",
        NONNEG,
        D::Num(45.0),
        X::Num(45.0),
        "S@S default",
    ),
    p(
        "overhead_pct",
        "overheads on labour",
        "%",
        Ty::Number(Bound::Incl(0.0), Bound::Incl(500.0)),
        D::Required,
        X::Num(100.0),
        "assumed",
    ),
    p(
        "maintenance_eur_per_year",
        "maintenance",
        "EUR/year",
        NONNEG,
        D::Required,
        X::Num(25_000.0),
        "assumed",
    ),
    p(
        "service_life_years",
        "service life",
        "years",
        POS,
        D::Num(20.0),
        X::Num(20.0),
        "",
    ),
];

const GUIDE: &str = "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Axes: x forward from AP, y to port, z up from the baseline.";

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Main",
        required: true,
        guidance: &[
            "seakeep availability and active-stabilisation cost (S@S availability workbook)",
            GUIDE,
            schema::COLOUR_GUIDE,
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
    schema::FORMULAS_SHEET,
];

const RESULT_KEYS: &[ResultKey] = result_keys![
    "availability", "availability in the selected mode (active_stabilisation)", "—";
    "availability_without_stabilisation", "availability without active stabilisation", "—";
    "availability_with_stabilisation", "availability with active stabilisation", "—";
    "block_coefficient", "block coefficient C_B used", "—";
    "roll_period_s", "natural roll period used", "s";
    "n_conditions", "conditions: Hs rows × Tz columns × headings", "—";
    "equipment_cost_eur", "equipment cost", "EUR";
    "labour_cost_eur", "labour cost", "EUR";
    "overhead_cost_eur", "overhead cost", "EUR";
    "build_cost_eur", "build cost", "EUR";
    "maintenance_cost_eur_per_year", "maintenance cost", "EUR/year";
    "through_life_cost_eur", "through-life cost", "EUR";
];

fn sheet(i: usize) -> &'static SheetSpec {
    &SHEETS[i]
}

/// The static facts of the kind.
const INFO: KindInfo = KindInfo {
    name: "availability",
    signature: "Main",
    description:
        "availability and active-stabilisation cost over a scatter diagram (S@S availability)",
    sheets: SHEETS,
    result_keys: RESULT_KEYS,
    models: &[
        "wave-spectrum",
        "encounter-frequency",
        "spectral-moments",
        "cfe-heave-pitch",
        "cfe-roll",
        "point-responses",
        "short-term-peaks",
        "availability",
    ],
};

impl Kind for Availability {
    fn info(&self) -> &'static KindInfo {
        &INFO
    }

    fn evaluate(&self, book: &Book, overrides: &[Override]) -> Result<RunOutput, Vec<Problem>> {
        let mut problems = schema::check_sheets(book, SHEETS);
        if !problems.is_empty() {
            return Err(problems);
        }
        let p = &mut problems;
        let params = take(schema::read_params(book, SHEETS, overrides), p);
        let locs = take(schema::read_list(book, sheet(1)), p);
        let matrix = take(schema::read_required_matrix(book, sheet(2)), p);
        let incidence = take(schema::read_list(book, sheet(3)), p);
        let criteria = take(schema::read_list(book, sheet(4)), p);
        let variables = super::formula_variables(SHEETS, RESULT_KEYS);
        let formulas = take(read_formulas(book, &variables), p);
        let (
            Some(mut params),
            Some(locs),
            Some(matrix),
            Some(incidence),
            Some(criteria),
            Some((formula_rows, formulas)),
        ) = (params, locs, matrix, incidence, criteria, formulas)
        else {
            return Err(problems);
        };
        schema::apply_defaults(&mut params, SHEETS);
        let (ship, mut warnings) = resolve(&mut params, "Main")?;
        let num = |k: &str| params.num(k).unwrap_or(f64::NAN);
        let mut log = Vec::new();

        let (scatter, w) = normalise_matrix(
            &matrix,
            &book
                .sheet("Scatter diag.")
                .map_or("Scatter diag.".to_string(), |s| s.name.clone()),
        )?;
        warnings.extend(w);
        let inc_sheet = book
            .sheet("Incidence distrib.")
            .map_or("Incidence distrib.".to_string(), |s| s.name.clone());
        let (inc, w) = normalise_list(&incidence, &inc_sheet, "heading_deg", true)?;
        warnings.extend(w);
        if locs.is_empty() {
            return Err(vec![Problem::sheet(
                "Locations",
                "at least one location is needed",
            )]);
        }
        let wanted = match params.get("class_criteria") {
            Some(Val::Text(t)) => t.clone(),
            _ => String::new(),
        };
        let Some(crit) = criteria.iter().find(|r| {
            r.text("name")
                .is_some_and(|n| n.eq_ignore_ascii_case(&wanted))
        }) else {
            let names: Vec<&str> = criteria.iter().filter_map(|r| r.text("name")).collect();
            let (s, r) = params
                .cell("class_criteria")
                .unwrap_or_else(|| ("Main".into(), 0));
            return Err(vec![Problem::cell(
                &s,
                r,
                2,
                format!(
                    "class_criteria '{wanted}' is not a name on sheet 'Class criteria' (found: {})",
                    names.join(", ")
                ),
            )
            .with_key("class_criteria")]);
        };
        let criterion = Criterion {
            reference_period: crit.num("reference_period_s").unwrap_or(0.0),
            max_horizontal: crit.num("max_horizontal_acc_g").unwrap_or(f64::NAN) * G,
            max_vertical: crit.num("max_vertical_acc_g").unwrap_or(f64::NAN) * G,
        };
        let (l, kg) = (ship.particulars().lpp, ship.particulars().kg);
        let locations: Vec<Location> = locs
            .iter()
            .map(|r| Location {
                kind: if matches!(r.values.get("kind"), Some(Some(Val::Word("vertical")))) {
                    LocationKind::Vertical
                } else {
                    LocationKind::Horizontal
                },
                x_m: r.num("x_m").unwrap_or(0.0) - l / 2.0,
                y: r.num("y_m").unwrap_or(0.0),
                z_rel: r.num("z_m").unwrap_or(0.0) - kg,
            })
            .collect();
        let shape = SpectrumShape::new(num("gamma"))
            .map_err(|e| vec![Problem::sheet("Scatter diag.", e.to_string()).with_key("gamma")])?;
        let modes = [
            Damping {
                roll_added: num("roll_added_damping_off"),
                pitch: num("pitch_damping_off"),
            },
            Damping {
                roll_added: num("roll_added_damping_on"),
                pitch: num("pitch_damping_on"),
            },
        ];
        for (m, keys) in modes.iter().zip([
            ("roll_added_damping_off", "pitch_damping_off"),
            ("roll_added_damping_on", "pitch_damping_on"),
        ]) {
            ship.with_damping(m.roll_added, m.pitch).map_err(|e| {
                let k = if e.quantity == "pitch_damping" {
                    keys.1
                } else {
                    keys.0
                };
                vec![Problem::sheet("Main", format!("'{k}' {}", e.message)).with_key(k)]
            })?;
        }
        let case = AvailabilityCase {
            ship: ship.clone(),
            speed_kn: num("speed_kn"),
            shape,
            spreading: if params.word("spreading") == Some("cos2") {
                Spreading::Cos2
            } else {
                Spreading::LongCrested
            },
            include_gravity: params.switch("include_gravity").unwrap_or(false),
            scatter: scatter.clone(),
            incidence: inc.clone(),
            locations: locations.clone(),
            criterion,
            modes,
            fold_mirror: true,
        };
        let a = case
            .evaluate()
            .map_err(|e| vec![Problem::general(format!("availability model: {e}"))])?;
        let stab = params.switch("active_stabilisation").unwrap_or(false);
        let sel = usize::from(stab);
        log.push(format!(
            "{} RAO sweeps ({} headings{} × {} Tz columns), largest Simpson grid {} points{}",
            a.sweeps,
            inc.len(),
            if case.mirror_symmetric() {
                ", μ and 360° − μ computed once (mirror-symmetric locations)"
            } else {
                ""
            },
            scatter.tz.len(),
            a.grid.0,
            if a.grid.1 {
                ""
            } else {
                " (some sweeps did not converge to 0.1 %)"
            }
        ));
        if !a.grid.1 {
            warnings.push("some sweeps did not converge to 0.1 % at 6401 points".into());
        }
        if a.peak_factor.iter().any(|p| p.1) {
            warnings.push(
                "fewer than e^½ waves in the reference period for some Tz columns: peaks set to σ"
                    .into(),
            );
        }
        log.extend(super::ship::ship_log(&params, &ship));
        let steep: Vec<String> = scatter
            .hs
            .iter()
            .enumerate()
            .flat_map(|(k, hs)| {
                scatter
                    .tz
                    .iter()
                    .enumerate()
                    .map(move |(j, tz)| (k, j, *hs, *tz))
            })
            .filter(|(k, j, hs, tz)| {
                scatter.p[*k][*j] > 0.0
                    && crate::models::waves::SeaState::from_tz(*hs, *tz, shape)
                        .is_ok_and(|s| s.steepness() > crate::models::waves::BUCKLEY_STEEPNESS)
            })
            .map(|(_, _, hs, tz)| format!("(Hs {hs}, Tz {tz})"))
            .collect();
        if !steep.is_empty() {
            warnings.push(format!(
                "{} scatter cells with probability are steeper than the Buckley limit 0.049: {}",
                steep.len(),
                steep.join(", ")
            ));
        }

        // Costs (spec/sheets.md §3).
        let labour = num("labour_hours") * num("labour_rate_eur_per_h");
        let overhead = num("overhead_pct") / 100.0 * labour;
        let build = num("equipment_cost_eur") + labour + overhead;
        let through_life = build + num("maintenance_eur_per_year") * num("service_life_years");
        let n_conditions = (scatter.hs.len() * scatter.tz.len() * inc.len()) as f64;
        let values = [
            a.total[sel],
            a.total[0],
            a.total[1],
            ship.particulars().block_coefficient,
            ship.roll_period(),
            n_conditions,
            num("equipment_cost_eur"),
            labour,
            overhead,
            build,
            num("maintenance_eur_per_year"),
            through_life,
        ];
        let mut results = super::result_entries(RESULT_KEYS, values.map(Some));
        let inputs = super::input_quantities(&params, SHEETS);
        append_formulas(&mut results, &inputs, &formulas)?;

        // Tables.
        let by_heading = Table {
            name: "availability_by_heading".into(),
            columns: vec![
                "heading_deg".into(),
                "probability".into(),
                "availability".into(),
            ],
            rows: inc
                .iter()
                .zip(&a.by_heading[sel])
                .map(|((h, p), av)| vec![TCell::from(*h), TCell::from(*p), TCell::from(*av)])
                .collect(),
        };
        let by_tz = Table {
            name: "availability_by_tz".into(),
            columns: vec!["tz_s".into(), "availability".into()],
            rows: scatter
                .tz
                .iter()
                .zip(&a.by_tz[sel])
                .map(|(t, av)| vec![TCell::from(*t), TCell::from(*av)])
                .collect(),
        };
        let mut gov_rows = Vec::new();
        for (hi, (h, _)) in inc.iter().enumerate() {
            for (k, hs) in scatter.hs.iter().enumerate() {
                for (j, tz) in scatter.tz.iter().enumerate() {
                    let g = a.governing[sel][hi][j];
                    let f = hs * a.peak_factor[j].0;
                    let (v, hz) = (f * g.vertical, f * g.horizontal);
                    let ratio = (v / criterion.max_vertical).max(hz / criterion.max_horizontal);
                    let pass = v <= criterion.max_vertical && hz <= criterion.max_horizontal;
                    let _ = k;
                    gov_rows.push(vec![
                        TCell::from(*h),
                        TCell::from(*hs),
                        TCell::from(*tz),
                        TCell::from(v / G),
                        TCell::from(hz / G),
                        TCell::from(ratio),
                        TCell::Bool(pass),
                    ]);
                }
            }
        }
        let governing = Table {
            name: "governing_acceleration".into(),
            columns: [
                "heading_deg",
                "hs_m",
                "tz_s",
                "vertical_acc_g",
                "horizontal_acc_g",
                "ratio_to_limit",
                "pass",
            ]
            .iter()
            .map(|c| c.to_string())
            .collect(),
            rows: gov_rows,
        };
        let tables = vec![by_heading, by_tz, governing];

        // Workbook.
        let input_name = super::input_name(book);
        let mut workbook = super::echo_inputs(
            book,
            SHEETS,
            &params,
            &formula_rows,
            &[
                ("Locations", &locs),
                ("Incidence distrib.", &incidence),
                ("Class criteria", &criteria),
            ],
            Some(("Scatter diag.", &matrix)),
            &[],
        );
        workbook.push(results_sheet(self, &input_name, &results));
        let n = tables[0].rows.len() as u32;
        let chart = ChartOut {
            kind: ChartKind::Columns,
            title: format!(
                "Availability by heading ({})",
                if stab {
                    "with active stabilisation"
                } else {
                    "without active stabilisation"
                }
            ),
            x_title: "heading μ (deg; 0 following, 180 head)".into(),
            y_title: "availability".into(),
            x_col: 0,
            series: vec![("availability".into(), 2)],
            rows: (1, n),
            log_y: false,
            anchor: (1, 5),
        };
        workbook.push(table_sheet(&tables[0], vec![chart]));
        workbook.push(table_sheet(&tables[1], Vec::new()));
        workbook.push(table_sheet(&tables[2], Vec::new()));
        workbook.push(grid_sheet(
            &inc,
            &scatter.hs,
            &scatter.tz,
            &scatter.p,
            &a.governing[sel],
            &a.peak_factor,
            &criterion,
        ));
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

/// Per heading, an Hs × Tz grid of the governing ratio to the limit, green where the ship
/// passes and red where it stops sailing.
fn grid_sheet(
    inc: &[(f64, f64)],
    hs: &[f64],
    tz: &[f64],
    p: &[Vec<f64>],
    gov: &[Vec<crate::models::availability::Governing>],
    factor: &[(f64, bool)],
    c: &Criterion,
) -> SheetOut {
    let mut s = SheetOut::new("governing_grid");
    s.put(0, 0, CellOut::new("Governing acceleration ÷ limit for every heading: the larger of vertical and horizontal; light green = passes (≤ 1), red = fails. Blank = cell without probability.", Fill::Guidance));
    let mut row = 2;
    for (hi, (h, ph)) in inc.iter().enumerate() {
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
                let fill = if ratio <= 1.0 {
                    Fill::Input
                } else {
                    Fill::Fail
                };
                let v = if p[k][j] > 0.0 {
                    Out::Number(ratio)
                } else {
                    Out::Blank
                };
                s.put(
                    row,
                    1 + j as u16,
                    CellOut::new(v, if p[k][j] > 0.0 { fill } else { Fill::Plain }).format("0.00"),
                );
            }
            row += 1;
        }
        row += 1;
    }
    s.widths = (0..=tz.len() as u16)
        .map(|c| (c, if c == 0 { 12.0 } else { 7.0 }))
        .collect();
    s
}
