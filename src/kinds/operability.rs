//! Kind `operability`: operability against mission criteria over speeds, headings and a
//! scatter diagram, on the closed-form RAOs or an external RAO table (spec/sheets.md §4).

use super::capsize_risk::{HEADINGS, SPEEDS};
use super::scatter::{normalise_list, normalise_matrix};
use super::schema::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Record, Row,
    SheetSpec, Ty, Val,
};
use super::ship::{p, resolve, ship_rows_for, SHIP_ROWS};
use super::take;
use super::variants::Override;
use super::{
    log_sheet, results_sheet, table_sheet, Kind, KindInfo, ResultEntry, ResultKey, RunOutput,
    TCell, Table,
};
use crate::engine::formulas::{closest, FormulaSet, Functions};
use crate::engine::{Quantities, Scalar};
use crate::models::external_rao::{ExternalRaos, PhaseConvention, RaoTable, Reference};
use crate::models::operability::{
    Context, Criterion, FormulaCriteria, Measure, Mission, MotionSource, OperabilityCase, Response,
    State, Statistic,
};
use crate::models::responses::{Operator, Point};
use crate::models::short_term::Spreading;
use crate::models::waves::SpectrumShape;
use crate::models::G;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, SheetOut};
use crate::workbook::{Book, Problem, Sheet, Value};
use std::collections::HashMap;

/// The kind.
pub struct Operability;

const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
const NONNEG: Ty = Ty::Number(Bound::Incl(0.0), Bound::Open);
const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

/// The ship rows with the Halifax-class frigate of data/README.md.
const FRIGATE_ROWS: [Row; SHIP_ROWS.len()] = ship_rows_for::<{ SHIP_ROWS.len() }>(
    "Ship (Halifax-class frigate, capsize-risk study particulars)",
    &[
        ("lpp_m", X::Num(124.5), "published (Halifax class)"),
        ("breadth_m", X::Num(14.7), "published"),
        ("draught_m", X::Num(4.64), "published (midship, no trim)"),
        (
            "block_coefficient",
            X::Num(0.4684),
            "from the published Δ = 4077 t: 4077 / (1.025 · 124.5 · 14.7 · 4.64)",
        ),
        ("waterplane_coefficient", X::Num(0.75), "assumed"),
        ("gm_m", X::Num(1.224), "published (free-surface corrected)"),
        ("kg_m", X::Num(6.44), "published"),
        (
            "roll_period_s",
            X::Num(11.7),
            "published (the IMO estimate gives 10.43 s)",
        ),
        (
            "roll_model",
            X::Text("slope"),
            "slope: effective wave slope, recommended for other hulls than the S@S ferries",
        ),
        (
            "roll_added_damping_off",
            X::Num(0.1),
            "slope model value (spec/cfe.md §3)",
        ),
        (
            "roll_added_damping_on",
            X::Num(0.3),
            "assumed (fin stabilisers)",
        ),
    ],
);

const CASE_ROWS: &[Row] = &[
    Row::Section("Waves and operator"),
    p(
        "gamma",
        "JONSWAP peak enhancement γ (1 = ITTC/PM)",
        "—",
        Ty::Number(Bound::Incl(1.0), Bound::Incl(10.0)),
        D::Num(1.0),
        X::Num(1.0),
        "the period conversions Tz ↔ Tp use the exact ratio of this γ",
    ),
    p(
        "operator_half_stance_m",
        "operator half stance width l (MII, LFE)",
        "m",
        POS,
        D::Num(0.25),
        X::Num(0.25),
        "Graham's default",
    ),
    p(
        "operator_cg_height_m",
        "operator centre of gravity above the deck h (MII, LFE)",
        "m",
        POS,
        D::Num(1.0),
        X::Num(1.0),
        "Graham's default",
    ),
    Row::Section("External RAO table (sheet RAO or --rao FILE.csv; not used when absent or empty)"),
    p(
        "rao_reference_x_m",
        "x of the table's reference point (rotations, phases)",
        "m",
        ANY,
        D::Computed("lpp_m / 2"),
        X::Empty,
        "from AP; default midship",
    ),
    p(
        "rao_reference_y_m",
        "y of the table's reference point",
        "m",
        ANY,
        D::Num(0.0),
        X::Num(0.0),
        "to port",
    ),
    p(
        "rao_reference_z_m",
        "z of the table's reference point",
        "m",
        ANY,
        D::Key("kg_m"),
        X::Empty,
        "from the baseline; with heave, pitch and roll only it does not change the motions (no surge or sway)",
    ),
    p(
        "rao_phase_convention",
        "phase convention of the table",
        "lead|lag",
        Ty::Word(&["lead", "lag"]),
        D::Word("lead"),
        X::Text("lead"),
        "relative to the wave crest at the reference point",
    ),
];

const MAIN_ROWS: &[Row] =
    &schema::concat_rows::<{ SHIP_ROWS.len() + CASE_ROWS.len() }>(&FRIGATE_ROWS, CASE_ROWS);

const fn col(key: &'static str, ty: Ty, required: bool, unit: &'static str) -> Column {
    Column {
        key,
        ty,
        required,
        unit,
    }
}

const LOCATIONS: List = List {
    columns: &[
        col("name", Ty::Name, true, ""),
        col("x_m", ANY, true, "m from AP"),
        col("y_m", ANY, true, "m, positive to port"),
        col("z_m", ANY, true, "m from baseline"),
        col(
            "local_draught_m",
            POS,
            false,
            "m at the point's x (slamming, emergence); default draught_m",
        ),
        col(
            "freeboard_m",
            POS,
            false,
            "m at the point's x (deck wetness); blank = no deck wetness",
        ),
    ],
    unique: &["name"],
    examples: &[
        &[
            X::Text("bridge"),
            X::Num(85.0),
            X::Num(0.0),
            X::Num(15.0),
            X::Empty,
            X::Empty,
        ],
        &[
            X::Text("flight deck"),
            X::Num(12.0),
            X::Num(0.0),
            X::Num(9.0),
            X::Empty,
            X::Empty,
        ],
        &[
            X::Text("forecastle"),
            X::Num(121.0),
            X::Num(0.0),
            X::Num(11.0),
            X::Empty,
            X::Num(6.4),
        ],
        &[
            X::Text("bow keel"),
            X::Num(106.0),
            X::Num(0.0),
            X::Num(0.0),
            X::Num(4.0),
            X::Empty,
        ],
    ],
};

const STATISTICS: &[&str] = &["rms", "significant", "peak", "per_hour", "pct", "formula"];

const TBV: X = X::Text("to be verified: commonly quoted, no primary source checked");

const CRITERIA: List = List {
    columns: &[
        col("mission", Ty::Name, true, "mission name"),
        col(
            "response",
            Ty::Name,
            true,
            "a response word or a boolean formula's name",
        ),
        col(
            "location",
            Ty::Name,
            false,
            "a name on sheet Locations (responses at a location)",
        ),
        col(
            "statistic",
            Ty::Word(STATISTICS),
            true,
            "rms, significant (2σ), peak, per_hour, pct or formula",
        ),
        col(
            "limit",
            ANY,
            false,
            "largest allowed value: m, deg, m/s, g, MN·m, per hour or % (blank for formulas)",
        ),
        col(
            "reference_period_s",
            NONNEG,
            false,
            "s, for peak (most probable peak in the period)",
        ),
        col("note", Ty::Name, false, "source of the criterion"),
    ],
    unique: &[],
    examples: &[
        &[
            X::Text("transit"),
            X::Text("roll"),
            X::Empty,
            X::Text("rms"),
            X::Num(4.0),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("transit"),
            X::Text("pitch"),
            X::Empty,
            X::Text("rms"),
            X::Num(1.5),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("transit"),
            X::Text("vertical_acc"),
            X::Text("bridge"),
            X::Text("rms"),
            X::Num(0.2),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("transit"),
            X::Text("transverse_acc"),
            X::Text("bridge"),
            X::Text("rms"),
            X::Num(0.1),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("transit"),
            X::Text("slamming"),
            X::Text("bow keel"),
            X::Text("per_hour"),
            X::Num(20.0),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("transit"),
            X::Text("msi"),
            X::Text("bridge"),
            X::Text("pct"),
            X::Num(20.0),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("helicopter operations"),
            X::Text("roll"),
            X::Empty,
            X::Text("rms"),
            X::Num(2.5),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("helicopter operations"),
            X::Text("pitch"),
            X::Empty,
            X::Text("rms"),
            X::Num(1.0),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("helicopter operations"),
            X::Text("vertical_velocity"),
            X::Text("flight deck"),
            X::Text("rms"),
            X::Num(1.0),
            X::Empty,
            TBV,
        ],
        &[
            X::Text("helicopter operations"),
            X::Text("mii"),
            X::Text("flight deck"),
            X::Text("per_hour"),
            X::Num(60.0),
            X::Empty,
            TBV,
        ],
    ],
};

const RAO: List = List {
    columns: &[
        col("speed_kn", NONNEG, true, "kn (every value of Speeds)"),
        col("heading_deg", ANY, true, "deg (every value of Headings)"),
        col(
            "omega_rad_s",
            POS,
            true,
            "wave frequency, rad/s, increasing",
        ),
        col(
            "heave_amp_m_m",
            NONNEG,
            false,
            "m per m at the reference point",
        ),
        col("heave_phase_deg", ANY, false, "deg"),
        col("roll_amp_deg_m", NONNEG, false, "deg per m, port up"),
        col("roll_phase_deg", ANY, false, "deg"),
        col("pitch_amp_deg_m", NONNEG, false, "deg per m, bow up"),
        col("pitch_phase_deg", ANY, false, "deg"),
    ],
    unique: &["speed_kn", "heading_deg", "omega_rad_s"],
    examples: &[],
};

const GUIDE: &str = "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. Axes: x forward from AP, y to port, z up from the baseline.";

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Operability",
        required: true,
        guidance: &[
            "seakeep operability against mission criteria (closed-form RAOs, or an external table on sheet RAO)",
            GUIDE,
            schema::COLOUR_GUIDE,
        ],
        content: Content::Params(MAIN_ROWS, None),
    },
    SheetSpec {
        name: "Speeds",
        required: true,
        guidance: &["Speeds and the share of time at each (normalised to 1 with a warning). Template: equal time at 10, 17 and 24 kn (assumed)."],
        content: Content::List(SPEEDS),
    },
    SheetSpec {
        name: "Headings",
        required: true,
        guidance: &["Headings 0–360° and their probabilities (normalised to 1 with a warning); no mirroring is applied.", "Template: all directions equally likely, folded onto 0–180° (the end bins are half as wide), valid because every template location is on the centreline.", GUIDE],
        content: Content::List(HEADINGS),
    },
    SheetSpec {
        name: "Scatter diag.",
        required: true,
        guidance: &["Scatter diagram Hs (m) × Tz or Tp (s): the corner 'Hs \\ Tz' or 'Hs \\ Tp' decides; probabilities or counts (normalised with a warning). Template: IACS Rec. 34 North Atlantic (per 100 000)."],
        content: Content::Matrix(MatrixSpec { corner: "Hs \\ Tz", accepts: &[PeriodKind::Tz, PeriodKind::Tp], template_csv: include_str!("../../data/iacs_rec34_north_atlantic.csv") }),
    },
    SheetSpec {
        name: "Locations",
        required: true,
        guidance: &["Named locations (x from AP, y to port, z from the baseline); the template's heights and the forecastle freeboard are assumed."],
        content: Content::List(LOCATIONS),
    },
    SheetSpec {
        name: "Criteria",
        required: true,
        guidance: &[
            "Mission criteria: every criterion of a mission must hold (value ≤ limit). Responses: heave, pitch, roll, vbm (no location); vertical_motion, relative_motion, vertical_velocity, vertical_acc, longitudinal_acc, transverse_acc, horizontal_acc, lfe (rms | significant | peak); slamming, deck_wetness, emergence, mii (per_hour); msi (pct, 2 h).",
            "Units of limit: m, deg, m/s, g, MN·m, per hour, %. significant = 2σ (amplitude); peak = most probable peak in reference_period_s. A boolean formula of sheet Formulas is a criterion with statistic 'formula' and no limit.",
            "The template limits are commonly quoted values, all to be verified against the navy's own criteria: transit roll 4° RMS, pitch 1.5° RMS, vertical acceleration 0.2 g RMS, lateral 0.1 g RMS, 20 slams per hour, MSI 20 %; helicopter operations roll 2.5° RMS, pitch 1° RMS, flight-deck vertical velocity 1 m/s RMS, MII 1 per minute.",
        ],
        content: Content::List(CRITERIA),
    },
    SheetSpec {
        name: "RAO",
        required: false,
        guidance: &[
            "Optional external RAOs (panel or strip theory) replacing the closed-form heave, pitch and roll; the VBM stays closed-form. ω is the wave frequency. Phases relative to the crest at the reference point (Operability sheet), in its convention; amplitudes only when the phase columns are left out (responses that need phases are then not available).",
            "Interpolated linearly in ω as complex numbers; below the first row the first row is held, above the last the RAOs are 0 (both logged). Leave the table empty to use the closed form.",
        ],
        content: Content::List(RAO),
    },
    schema::FORMULAS_SHEET,
];

const RESULT_KEYS: &[ResultKey] = result_keys![
    "operability_<mission>_pct", "operability of each mission (one key per mission name)", "%";
    "operability_all_pct", "operability with every criterion of every mission", "%";
    "block_coefficient", "block coefficient C_B used", "—";
    "roll_period_s", "natural roll period used", "s";
];

/// The template's frigate as a [`Ship`], from the template values of the `Operability` sheet
/// (defaults applied as the reader would), e.g. to write an external RAO table of its
/// closed-form RAOs that matches the template exactly.
///
/// # Errors
/// A template value the ship model refuses (not the case for the committed template).
pub fn template_ship() -> Result<crate::models::cfe::Ship, Vec<Problem>> {
    super::ship::template_ship(MAIN_ROWS, SHEETS, "Operability")
}

/// A mission name as it appears in a result key: lower-cased, every run of
/// non-alphanumerics replaced by `_`, trimmed of `_`.
pub fn key_name(name: &str) -> String {
    let mut out = String::new();
    let mut gap = false;
    for c in name.trim().chars().flat_map(char::to_lowercase) {
        if c.is_ascii_alphanumeric() {
            if gap && !out.is_empty() {
                out.push('_');
            }
            gap = false;
            out.push(c);
        } else {
            gap = true;
        }
    }
    out
}

/// Units of a response in the workbook, with the factor from SI.
fn unit_of(r: Response) -> (&'static str, f64) {
    match r {
        Response::Pitch | Response::Roll => ("deg", 180.0 / std::f64::consts::PI),
        Response::Vbm => ("MN·m", 1e-6),
        Response::VerticalVelocity => ("m/s", 1.0),
        Response::VerticalAcc
        | Response::LongitudinalAcc
        | Response::TransverseAcc
        | Response::HorizontalAcc
        | Response::Lfe => ("g", 1.0 / G),
        Response::Slamming | Response::DeckWetness | Response::Emergence | Response::Mii => {
            ("per hour", 1.0)
        }
        Response::Msi => ("%", 1.0),
        Response::Heave | Response::VerticalMotion | Response::RelativeMotion => ("m", 1.0),
    }
}

/// Which phases (heave, pitch, roll) a response at a point needs: a quantity that adds two
/// motions, or a motion and the wave, needs the phases of both.
fn phases_needed(r: Response, p: Option<&Point>) -> [bool; 3] {
    let (x, y) = p.map_or((0.0, 0.0), |p| (p.x_m, p.y));
    let vertical = [true, x != 0.0, y != 0.0];
    let several = vertical.iter().filter(|b| **b).count() > 1;
    match r {
        Response::VerticalMotion
        | Response::VerticalVelocity
        | Response::VerticalAcc
        | Response::Msi
            if several =>
        {
            vertical
        }
        Response::RelativeMotion
        | Response::Slamming
        | Response::DeckWetness
        | Response::Emergence => vertical,
        Response::Mii => [vertical[0], vertical[1], true],
        _ => [false; 3],
    }
}

/// A per-sea-state formula variable.
#[derive(Debug, Clone, Copy)]
enum Var {
    Speed,
    Heading,
    Hs,
    Tz,
    Tp,
    Stat(Response, Statistic, Option<usize>),
}

/// The boolean formula criteria of a run.
struct Formulas<'a> {
    set: &'a FormulaSet,
    functions: Functions,
    /// Per formula criterion: its closure and reference period.
    targets: Vec<(Vec<usize>, f64)>,
    inputs: &'a Quantities,
    vars: HashMap<String, Var>,
    locations: &'a [Point],
    phases: [bool; 3],
    lpp: f64,
    operator: Operator,
    shape: SpectrumShape,
    periods_are_tp: bool,
}

impl FormulaCriteria for Formulas<'_> {
    fn holds(
        &self,
        index: usize,
        speed: f64,
        heading: f64,
        period: f64,
        state: &State<'_>,
    ) -> Result<bool, String> {
        let Some((closure, t_ref)) = self.targets.get(index) else {
            return Err(format!("formula criterion {index} out of range"));
        };
        let ctx = Context {
            locations: self.locations,
            lpp: self.lpp,
            operator: &self.operator,
        };
        let (tz, tp) = if self.periods_are_tp {
            (period * self.shape.tz_over_tp(), period)
        } else {
            (period, period / self.shape.tz_over_tp())
        };
        let lookup = |name: &str| -> Option<Scalar> {
            if let Some(v) = self.inputs.get(name) {
                return v;
            }
            let x = match self.vars.get(name)? {
                Var::Speed => speed,
                Var::Heading => heading,
                Var::Hs => state.hs,
                Var::Tz => tz,
                Var::Tp => tp,
                Var::Stat(r, s, loc) => {
                    if *s == Statistic::Peak && *t_ref <= 0.0 {
                        return None;
                    }
                    let need = phases_needed(*r, loc.and_then(|i| self.locations.get(i)));
                    if need.iter().zip(&self.phases).any(|(n, p)| *n && !p) {
                        return None;
                    }
                    state.value(&ctx, *r, *s, *loc, *t_ref)? * unit_of(*r).1
                }
            };
            Some(Scalar::Number(x))
        };
        match self.set.evaluate_target(closure, &self.functions, &lookup) {
            Ok(Scalar::Bool(b)) => Ok(b),
            Ok(Scalar::Number(x)) => Err(format!(
                "a formula criterion must give true or false, gives {x} (at {speed} kn, {heading}°, period {period} s, Hs {:.4} m)",
                state.hs
            )),
            Err(e) => Err(format!("{e} (at {speed} kn, {heading}°, period {period} s, Hs {:.4} m; a peak variable needs reference_period_s on the criterion's row, a phase-dependent one needs the RAO phases)", state.hs)),
        }
    }
}

/// A criterion row as read, for labels and tables.
struct CriterionRow {
    mission: String,
    label: String,
}

/// Reads the RAO list from the sheet or from the `--rao` CSV (same columns).
fn rao_records(book: &Book) -> Result<(Vec<Record>, String), Vec<Problem>> {
    let spec = &SHEETS[6];
    if let Some(path) = book.side_files.get("rao") {
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |f| f.to_string_lossy().to_string(),
        );
        let text = std::fs::read_to_string(path).map_err(|e| {
            vec![Problem::general(format!(
                "cannot read the RAO file {}: {e}",
                path.display()
            ))]
        })?;
        let mut sheet = Sheet::new("RAO");
        for (r, line) in text.lines().enumerate() {
            for (c, cell) in line.split(',').enumerate() {
                let t = cell.trim();
                if t.is_empty() {
                    continue;
                }
                let v = t
                    .parse::<f64>()
                    .map_or_else(|_| Value::Text(t.to_string()), Value::Number);
                sheet.set(r as u32, c as u32, v);
            }
        }
        let csv_book = Book {
            path: path.clone(),
            sheets: vec![sheet],
            side_files: Default::default(),
        };
        let recs = schema::read_list(&csv_book, spec).map_err(|ps| {
            ps.into_iter()
                .map(|mut p| {
                    p.sheet = Some(name.clone());
                    p
                })
                .collect::<Vec<_>>()
        })?;
        return Ok((recs, name));
    }
    let recs = schema::read_list(book, spec)?;
    let name = book
        .sheet("RAO")
        .map_or_else(|| "RAO".to_string(), |s| s.name.clone());
    Ok((recs, name))
}

/// True when the column `key` is given: some record has a value in it (a list reads a missing
/// optional column and an empty one alike).
fn column_given(recs: &[Record], key: &str) -> bool {
    recs.iter()
        .any(|r| matches!(r.values.get(key), Some(Some(_))))
}

/// Builds the external tables, one per (speed, heading), in the table's own frame.
fn external_tables(
    recs: &[Record],
    sheet: &str,
    convention: PhaseConvention,
    reference: Reference,
) -> Result<ExternalRaos, Vec<Problem>> {
    let mut problems = Vec::new();
    let phases = [
        column_given(recs, "heave_phase_deg"),
        column_given(recs, "pitch_phase_deg"),
        column_given(recs, "roll_phase_deg"),
    ];
    let mut groups: Vec<((f64, f64), Vec<&Record>)> = Vec::new();
    for r in recs {
        let key = (
            r.num("speed_kn").unwrap_or(f64::NAN),
            r.num("heading_deg").unwrap_or(f64::NAN).rem_euclid(360.0),
        );
        match groups
            .iter_mut()
            .find(|(k, _)| (k.0 - key.0).abs() <= 1e-9 && (k.1 - key.1).abs() <= 1e-9)
        {
            Some((_, g)) => g.push(r),
            None => groups.push((key, vec![r])),
        }
    }
    let mut tables = Vec::new();
    for ((speed, heading), rows) in groups {
        let mut omega = Vec::new();
        let mut motions = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let w = r.num("omega_rad_s").unwrap_or(f64::NAN);
            if i > 0 && w <= omega[i - 1] {
                problems.push(Problem::cell(
                    sheet,
                    r.row,
                    2,
                    format!("omega_rad_s must increase within speed {speed} kn, heading {heading}° ({} then {w})", omega[i - 1]),
                ));
            }
            omega.push(w);
            let mut m = [num_complex::Complex64::new(0.0, 0.0); 3];
            for (j, (amp, ph, scale)) in [
                ("heave_amp_m_m", "heave_phase_deg", 1.0),
                (
                    "pitch_amp_deg_m",
                    "pitch_phase_deg",
                    std::f64::consts::PI / 180.0,
                ),
                (
                    "roll_amp_deg_m",
                    "roll_phase_deg",
                    std::f64::consts::PI / 180.0,
                ),
            ]
            .iter()
            .enumerate()
            {
                let a = r.num(amp).unwrap_or(f64::NAN) * scale;
                let phase = if phases[j] {
                    match r.num(ph) {
                        Some(x) => x,
                        None => {
                            let c = RAO.columns.iter().position(|c| c.key == *ph).unwrap_or(0);
                            problems.push(Problem::cell(
                                sheet,
                                r.row,
                                c as u32,
                                format!("'{ph}' needs a value: the column is given for other rows"),
                            ));
                            0.0
                        }
                    }
                } else {
                    0.0
                };
                m[j] = convention.complex(a, phase);
            }
            motions.push(m);
        }
        if problems.is_empty() {
            match RaoTable::new(speed, heading, omega, motions) {
                Ok(t) => tables.push(t),
                Err(e) => problems.push(Problem::sheet(
                    sheet,
                    format!("speed {speed} kn, heading {heading}°: {e}"),
                )),
            }
        }
    }
    if problems.is_empty() {
        Ok(ExternalRaos {
            tables,
            reference,
            phases,
        })
    } else {
        Err(problems)
    }
}

/// Reads the `Criteria` rows into model criteria (SI limits), their labels, and for each
/// formula criterion its closure and reference period; the missions receive their criteria.
///
/// # Errors
/// Every invalid row, located at its cell.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn read_criteria(
    criteria: &[Record],
    crit_sheet: &str,
    missions: &mut [Mission],
    set: &FormulaSet,
    result_names: &[String],
    loc_names: &[(String, String)],
    points: &[Point],
    phases: [bool; 3],
) -> Result<(Vec<Criterion>, Vec<CriterionRow>, Vec<(Vec<usize>, f64)>), Vec<Problem>> {
    let mut problems = Vec::new();
    // Criteria.
    let mut crits: Vec<Criterion> = Vec::new();
    let mut rows: Vec<CriterionRow> = Vec::new();
    let mut targets: Vec<(Vec<usize>, f64)> = Vec::new();
    let loc_index = |name: &str| loc_names.iter().position(|(_, k)| *k == key_name(name));
    let words: Vec<&str> = Response::ALL.iter().map(|r| r.word()).collect();
    for r in criteria {
        let at = |c: u32, m: String| Problem::cell(crit_sheet, r.row, c, m);
        let mission = r.text("mission").unwrap_or_default().trim().to_string();
        let Some(mi) = missions
            .iter()
            .position(|m| m.name.eq_ignore_ascii_case(&mission))
        else {
            continue;
        };
        let resp_text = r.text("response").unwrap_or_default().trim().to_lowercase();
        let stat = match r.values.get("statistic") {
            Some(Some(Val::Word(w))) => *w,
            _ => "",
        };
        let location = r.text("location").map(str::to_string);
        let limit = r.num("limit");
        let t_ref = r.num("reference_period_s").unwrap_or(0.0);
        if stat == "formula" {
            let Some(f) = set.formulas().iter().find(|f| f.name == resp_text) else {
                let names: Vec<&str> = set.formulas().iter().map(|f| f.name.as_str()).collect();
                let near = closest(&resp_text, names.iter().copied());
                problems.push(at(
                    1,
                    format!(
                        "'{resp_text}' is not a formula of sheet Formulas{}",
                        if near.is_empty() {
                            String::new()
                        } else {
                            format!("; did you mean {}?", near.join(", "))
                        }
                    ),
                ));
                continue;
            };
            if limit.is_some() {
                problems.push(at(
                    4,
                    "a formula criterion takes no limit (the formula is the test)".into(),
                ));
            }
            if location.is_some() {
                problems.push(at(2, "a formula criterion takes no location (use the location in the variable names)".into()));
            }
            let closure = set.closure(&f.name);
            for i in &closure {
                if let Some(g) = set.formulas().get(*i) {
                    if let Some(d) = g.deps().iter().find(|d| result_names.contains(d)) {
                        problems.push(at(1, format!("formula criterion '{}' uses the result '{d}' (through '{}'), which the criteria decide", f.name, g.name)));
                    }
                }
            }
            crits.push(Criterion {
                measure: Measure::Formula(targets.len()),
                limit: f64::NAN,
            });
            targets.push((closure, t_ref));
            rows.push(CriterionRow {
                mission: missions[mi].name.clone(),
                label: format!("formula {}", f.name),
            });
            missions[mi].criteria.push(crits.len() - 1);
            continue;
        }
        let Some(response) = Response::ALL
            .iter()
            .copied()
            .find(|x| x.word() == resp_text)
        else {
            let mut cands: Vec<&str> = words.clone();
            cands.extend(set.formulas().iter().map(|f| f.name.as_str()));
            let near = closest(&resp_text, cands.iter().copied());
            problems.push(at(
                1,
                format!(
                    "unknown response '{resp_text}': one of {}{}",
                    words.join(", "),
                    if near.is_empty() {
                        String::new()
                    } else {
                        format!("; did you mean {}?", near.join(", "))
                    }
                ),
            ));
            continue;
        };
        let Some(statistic) = response
            .statistics()
            .iter()
            .copied()
            .find(|s| s.word() == stat)
        else {
            let allowed: Vec<&str> = response.statistics().iter().map(|s| s.word()).collect();
            problems.push(at(
                3,
                format!(
                    "{} takes the statistic {}, found '{stat}'",
                    response.word(),
                    allowed.join(" or ")
                ),
            ));
            continue;
        };
        let li = if response.at_location() {
            match &location {
                None => {
                    problems.push(at(
                        2,
                        format!(
                            "{} needs a location (a name on sheet Locations)",
                            response.word()
                        ),
                    ));
                    continue;
                }
                Some(l) => match loc_index(l) {
                    Some(i) => Some(i),
                    None => {
                        let near = closest(&key_name(l), loc_names.iter().map(|(_, k)| k.as_str()));
                        problems.push(at(
                            2,
                            format!(
                                "unknown location '{l}'; the locations are {}{}",
                                loc_names
                                    .iter()
                                    .map(|(n, _)| n.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", "),
                                if near.is_empty() {
                                    String::new()
                                } else {
                                    format!("; did you mean {}?", near.join(", "))
                                }
                            ),
                        ));
                        continue;
                    }
                },
            }
        } else {
            if location.is_some() {
                problems.push(at(2, format!("{} takes no location", response.word())));
                continue;
            }
            None
        };
        let Some(limit) = limit else {
            problems.push(at(
                4,
                format!(
                    "'limit' needs a value: {} in {}",
                    response.word(),
                    unit_of(response).0
                ),
            ));
            continue;
        };
        if limit <= 0.0 {
            problems.push(at(
                4,
                format!(
                    "'limit' must be a positive number ({}), found {limit}",
                    unit_of(response).0
                ),
            ));
            continue;
        }
        if statistic == Statistic::Peak && t_ref <= 0.0 {
            problems.push(at(
                5,
                "'reference_period_s' must be > 0 for a peak criterion".into(),
            ));
            continue;
        }
        if response == Response::DeckWetness
            && li
                .and_then(|i| points.get(i))
                .is_some_and(|p| p.freeboard.is_infinite())
        {
            problems.push(at(
                2,
                format!(
                    "deck_wetness at '{}' needs freeboard_m on sheet Locations",
                    location.clone().unwrap_or_default()
                ),
            ));
            continue;
        }
        let need = phases_needed(response, li.and_then(|i| points.get(i)));
        if need.iter().zip(&phases).any(|(n, p)| *n && !p) {
            problems.push(at(
                1,
                format!(
                    "{} at this location needs the phases of the RAO table, which it does not give",
                    response.word()
                ),
            ));
            continue;
        }
        let (unit, factor) = unit_of(response);
        crits.push(Criterion {
            measure: Measure::Response {
                response,
                statistic,
                location: li,
                reference_period: t_ref,
            },
            limit: limit / factor,
        });
        let at_loc = location
            .as_ref()
            .map(|l| format!(" at {l}"))
            .unwrap_or_default();
        let peak = if statistic == Statistic::Peak {
            format!(" in {t_ref} s")
        } else {
            String::new()
        };
        rows.push(CriterionRow {
            mission: missions[mi].name.clone(),
            label: format!(
                "{} {}{at_loc}{peak} ≤ {limit} {unit}",
                response.word(),
                statistic.word()
            ),
        });
        missions[mi].criteria.push(crits.len() - 1);
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    Ok((crits, rows, targets))
}

/// The static facts of the kind.
const INFO: KindInfo = KindInfo {
    name: "operability",
    signature: "Operability",
    description: "operability against mission criteria over speeds, headings and a scatter diagram",
    sheets: SHEETS,
    result_keys: RESULT_KEYS,
    models: &[
        "wave-spectrum",
        "encounter-frequency",
        "spectral-moments",
        "cfe-heave-pitch",
        "cfe-roll",
        "cfe-vbm",
        "external-rao",
        "point-responses",
        "short-term-peaks",
        "operability",
    ],
};

impl Kind for Operability {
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
        let speeds = take(schema::read_list(book, &SHEETS[1]), p);
        let headings = take(schema::read_list(book, &SHEETS[2]), p);
        let matrix = take(schema::read_required_matrix(book, &SHEETS[3]), p);
        let locs = take(schema::read_list(book, &SHEETS[4]), p);
        let criteria = take(schema::read_list(book, &SHEETS[5]), p);
        let raos = take(rao_records(book), p);
        let (
            Some(mut params),
            Some(speeds),
            Some(headings),
            Some(matrix),
            Some(locs),
            Some(criteria),
            Some((rao_recs, rao_sheet)),
        ) = (params, speeds, headings, matrix, locs, criteria, raos)
        else {
            return Err(problems);
        };
        schema::apply_defaults(&mut params, SHEETS);
        let (ship, mut warnings) = resolve(&mut params, "Operability")?;
        let mut log = Vec::new();
        let num = |params: &schema::Params, k: &str| params.num(k).unwrap_or(f64::NAN);
        let (lpp, kg, draught) = (
            ship.particulars().lpp,
            ship.particulars().kg,
            ship.particulars().draught,
        );
        if params.num("rao_reference_x_m").is_none() {
            params.set(
                "rao_reference_x_m",
                Val::Num(lpp / 2.0),
                schema::Origin::Default,
            );
        }
        let sheet_name = |n: &str| book.sheet(n).map_or(n.to_string(), |s| s.name.clone());

        // Lists and scatter.
        let (scatter, w) = normalise_matrix(&matrix, &sheet_name("Scatter diag."))?;
        warnings.extend(w);
        let (sp, w) = normalise_list(&speeds, &sheet_name("Speeds"), "speed_kn", false)?;
        warnings.extend(w);
        let (hd, w) = normalise_list(&headings, &sheet_name("Headings"), "heading_deg", true)?;
        warnings.extend(w);
        let periods_are_tp = matrix.period_kind == PeriodKind::Tp;

        // Locations.
        let loc_sheet = sheet_name("Locations");
        if locs.is_empty() {
            return Err(vec![Problem::sheet(
                &loc_sheet,
                "at least one location is needed",
            )]);
        }
        let mut points = Vec::new();
        let mut loc_names: Vec<(String, String)> = Vec::new();
        for r in &locs {
            let name = r.text("name").unwrap_or_default().to_string();
            let key = key_name(&name);
            if key.is_empty() {
                problems.push(Problem::cell(
                    &loc_sheet,
                    r.row,
                    0,
                    format!("location name '{name}' has no letters or digits"),
                ));
                continue;
            }
            if let Some((other, _)) = loc_names.iter().find(|(_, k)| *k == key) {
                problems.push(Problem::cell(
                    &loc_sheet,
                    r.row,
                    0,
                    format!("location '{name}' gives the same variable name '{key}' as '{other}'"),
                ));
                continue;
            }
            let g = |k: &str| r.num(k);
            match Point::new(
                g("x_m").unwrap_or(f64::NAN),
                g("y_m").unwrap_or(f64::NAN),
                g("z_m").unwrap_or(f64::NAN),
                lpp,
                kg,
                g("local_draught_m").unwrap_or(draught),
                g("freeboard_m").unwrap_or(f64::INFINITY),
            ) {
                Ok(p) => points.push(p),
                Err(e) => problems.push(Problem::cell(&loc_sheet, r.row, 0, e.to_string())),
            }
            loc_names.push((name, key));
        }
        if !problems.is_empty() {
            return Err(problems);
        }

        // External RAOs.
        let reference = Reference {
            x_m: num(&params, "rao_reference_x_m") - lpp / 2.0,
            y: num(&params, "rao_reference_y_m"),
        };
        let convention = if params.word("rao_phase_convention") == Some("lag") {
            PhaseConvention::Lag
        } else {
            PhaseConvention::Lead
        };
        let motions = if rao_recs.is_empty() {
            if book.sheet("RAO").is_some() && !book.side_files.contains_key("rao") {
                log.push("sheet RAO is empty: the closed-form motions are used".into());
            }
            MotionSource::ClosedForm
        } else {
            // Amplitude columns are required; a phase column needs its amplitude column.
            for (amp, ph) in [
                ("heave_amp_m_m", "heave_phase_deg"),
                ("pitch_amp_deg_m", "pitch_phase_deg"),
                ("roll_amp_deg_m", "roll_phase_deg"),
            ] {
                if !column_given(&rao_recs, amp) {
                    problems.push(Problem::sheet(
                        &rao_sheet,
                        if column_given(&rao_recs, ph) {
                            format!("'{ph}' is given without its amplitude '{amp}'")
                        } else {
                            format!("the RAO table has no column '{amp}'")
                        },
                    ));
                    continue;
                }
                let c = RAO.columns.iter().position(|c| c.key == amp).unwrap_or(0) as u32;
                for r in rao_recs.iter().filter(|r| r.num(amp).is_none()) {
                    problems.push(Problem::cell(
                        &rao_sheet,
                        r.row,
                        c,
                        format!("'{amp}' needs a value (the column is given)"),
                    ));
                }
            }
            if !problems.is_empty() {
                return Err(problems);
            }
            let x = external_tables(&rao_recs, &rao_sheet, convention, reference)?;
            if x.phases.iter().any(|p| !p) && (reference.x_m != 0.0 || reference.y != 0.0) {
                problems.push(Problem::sheet(&rao_sheet, "without all three phase columns the reference point must be midship on the centreline (heave cannot be moved without phases)").with_key("rao_reference_x_m"));
            }
            let spreading_offsets: Vec<f64> = if params.word("spreading") == Some("cos2") {
                Spreading::Cos2.directions().iter().map(|d| d.0).collect()
            } else {
                vec![0.0]
            };
            for (v, _) in &sp {
                for (h, _) in &hd {
                    for off in &spreading_offsets {
                        if x.table(*v, h + off).is_none() {
                            problems.push(Problem::sheet(
                                &rao_sheet,
                                format!(
                                    "the RAO table has no rows for speed {v} kn and heading {}°{}",
                                    (h + off).rem_euclid(360.0),
                                    if *off != 0.0 {
                                        " (needed by the cos2 spreading)"
                                    } else {
                                        ""
                                    }
                                ),
                            ));
                        }
                    }
                }
            }
            if !problems.is_empty() {
                return Err(problems);
            }
            log.push(format!(
                "external RAOs from {rao_sheet}: {} (speed, heading) tables, {} rows, reference point x = {} m, y = {} m, {} phases{}; moved to midship on the centreline; VBM closed-form",
                x.tables.len(),
                rao_recs.len(),
                num(&params, "rao_reference_x_m"),
                reference.y,
                if convention == PhaseConvention::Lag { "lag" } else { "lead" },
                if x.phases.iter().all(|p| *p) { String::new() } else { " (some phase columns missing: amplitudes only)".into() }
            ));
            log.push(format!(
                "the {rao_sheet} table is not copied to the result workbook"
            ));
            MotionSource::External(x)
        };
        if !overrides.is_empty() && matches!(motions, MotionSource::External(_)) {
            warnings.push("this variant changes input keys, but the external RAO table is used as given: heave, pitch and roll do not follow a changed ship (the closed-form VBM does)".into());
        }
        let phases = match &motions {
            MotionSource::External(x) => x.phases,
            MotionSource::ClosedForm => [true; 3],
        };

        // Formulas: every input and result key and the per-sea-state variables.
        let mut vars: HashMap<String, Var> = HashMap::new();
        vars.insert("speed_kn".into(), Var::Speed);
        vars.insert("heading_deg".into(), Var::Heading);
        vars.insert("hs_m".into(), Var::Hs);
        vars.insert("tz_s".into(), Var::Tz);
        vars.insert("tp_s".into(), Var::Tp);
        for r in Response::ALL {
            for s in r.statistics() {
                if r.at_location() {
                    for (i, (_, k)) in loc_names.iter().enumerate() {
                        vars.insert(
                            format!("{}_{}_{k}", r.word(), s.word()),
                            Var::Stat(r, *s, Some(i)),
                        );
                    }
                } else {
                    vars.insert(format!("{}_{}", r.word(), s.word()), Var::Stat(r, *s, None));
                }
            }
        }
        // Missions in order of first appearance.
        let crit_sheet = sheet_name("Criteria");
        let mut missions: Vec<Mission> = Vec::new();
        let mut mission_keys: Vec<(String, String, u32)> = Vec::new();
        for r in &criteria {
            let name = r.text("mission").unwrap_or_default().trim().to_string();
            if missions.iter().any(|m| m.name.eq_ignore_ascii_case(&name)) {
                continue;
            }
            let key = key_name(&name);
            if key.is_empty() {
                problems.push(Problem::cell(
                    &crit_sheet,
                    r.row,
                    0,
                    format!("mission name '{name}' has no letters or digits"),
                ));
                continue;
            }
            if key == "all" {
                problems.push(Problem::cell(&crit_sheet, r.row, 0, format!("mission '{name}' would give the key operability_all_pct, which is all criteria together; rename it")));
                continue;
            }
            if let Some((other, _, _)) = mission_keys.iter().find(|(_, k, _)| *k == key) {
                problems.push(Problem::cell(
                    &crit_sheet,
                    r.row,
                    0,
                    format!(
                        "missions '{other}' and '{name}' both give the key operability_{key}_pct"
                    ),
                ));
                continue;
            }
            mission_keys.push((name.clone(), key, r.row));
            missions.push(Mission {
                name,
                criteria: Vec::new(),
            });
        }
        if criteria.is_empty() {
            problems.push(Problem::sheet(
                &crit_sheet,
                "at least one criterion is needed",
            ));
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        let result_names: Vec<String> = mission_keys
            .iter()
            .map(|(_, k, _)| format!("operability_{k}_pct"))
            .chain(RESULT_KEYS[1..].iter().map(|k| k.key.to_string()))
            .collect();
        let mut known = super::formula_variables(SHEETS, &[]);
        known.extend(result_names.iter().cloned());
        known.extend(vars.keys().cloned());
        known.sort();
        known.dedup();
        let (formula_rows, set) = super::read_formulas(book, &known)?;
        // Per-sea-state formulas: those using a per-sea-state variable, directly or not.
        let mut per_state: Vec<&str> = Vec::new();
        for f in set.formulas() {
            if f.deps()
                .iter()
                .any(|d| vars.contains_key(d) || per_state.contains(&d.as_str()))
            {
                per_state.push(f.name.as_str());
            }
        }

        // Criteria.
        let (crits, rows, targets) = read_criteria(
            &criteria,
            &crit_sheet,
            &mut missions,
            &set,
            &result_names,
            &loc_names,
            &points,
            phases,
        )?;
        for f in set.formulas() {
            if per_state.contains(&f.name.as_str())
                && !targets.iter().any(|(c, _)| {
                    c.iter()
                        .any(|i| set.formulas().get(*i).is_some_and(|g| g.name == f.name))
                })
            {
                warnings.push(format!("formula '{}' uses per-sea-state variables and is not a criterion (nor used by one): it is not reported", f.name));
            }
        }

        let shape = SpectrumShape::new(num(&params, "gamma"))
            .map_err(|e| vec![Problem::sheet("Operability", e.to_string()).with_key("gamma")])?;
        let operator = Operator::new(
            num(&params, "operator_half_stance_m"),
            num(&params, "operator_cg_height_m"),
        )
        .map_err(|e| vec![Problem::sheet("Operability", e.to_string())])?;
        let spreading = if params.word("spreading") == Some("cos2") {
            Spreading::Cos2
        } else {
            Spreading::LongCrested
        };
        let case = OperabilityCase {
            ship: ship.clone(),
            motions,
            shape,
            periods_are_tp,
            spreading,
            include_gravity: params.switch("include_gravity").unwrap_or(false),
            operator,
            speeds: sp.clone(),
            headings: hd.clone(),
            hs: scatter.hs.clone(),
            periods: scatter.tz.clone(),
            p: scatter.p.clone(),
            locations: points.clone(),
            criteria: crits.clone(),
            missions: missions.clone(),
        };
        let inputs = super::input_quantities(&params, SHEETS);
        let formulas = Formulas {
            set: &set,
            functions: Functions::new(),
            targets,
            inputs: &inputs,
            vars,
            locations: &points,
            phases,
            lpp,
            operator,
            shape,
            periods_are_tp,
        };
        let r = case.evaluate(&formulas).map_err(|e| {
            if e.quantity == "formula" {
                vec![Problem::sheet("Formulas", e.message.clone())]
            } else {
                vec![Problem::general(format!("operability model: {e}"))]
            }
        })?;

        // Log and warnings.
        let pk = if periods_are_tp { "Tp" } else { "Tz" };
        log.push(format!(
            "{} RAO sweeps ({} speeds × {} headings × {} {pk} columns with probability), largest Simpson grid {} points{}; one shared log-frequency lattice per speed and heading",
            r.sweeps, sp.len(), hd.len(), r.columns.iter().filter(|c| **c).count(), r.grid.0,
            if r.grid.1 { "" } else { " (some sweeps did not converge to 0.1 %)" }
        ));
        let empty: Vec<String> = scatter
            .tz
            .iter()
            .zip(&r.columns)
            .filter(|(_, c)| !**c)
            .map(|(t, _)| format!("{t}"))
            .collect();
        if !empty.is_empty() {
            log.push(format!(
                "{pk} columns without probability are not swept and have no limiting Hs: {} s",
                empty.join(", ")
            ));
        }
        if !r.grid.1 {
            warnings.push("some sweeps did not converge to 0.1 % at 6401 points".into());
        }
        log.push(format!(
            "limiting Hs: linear statistics by exact scaling, event rates and MSI by exact inversion, MII and formulas by bisection to 1e-6 m on [0, {}] m (2 × the largest Hs); above it unbounded",
            2.0 * scatter.hs.iter().copied().fold(0.0, f64::max)
        ));
        if periods_are_tp {
            log.push(format!(
                "period columns are Tp; Tz = {:.6} Tp for γ = {} (exact ratio)",
                shape.tz_over_tp(),
                shape.gamma()
            ));
        }
        if r.coverage.below {
            warnings.push("some integration frequencies lie below the first row of the RAO table: the first row was held there".into());
        }
        if r.coverage.above {
            warnings.push("some integration frequencies lie above the last row of the RAO table: the RAOs were set to 0 there".into());
        }
        if !r.calm_failures.is_empty() {
            let (ci, v, h, t) = r.calm_failures[0];
            warnings.push(format!(
                "{} cells where a formula criterion is false already at Hs = 1e-6 m (limiting Hs 0), e.g. '{}' at {} kn, {}°, period {} s",
                r.calm_failures.len(), rows[ci].label, sp[v].0, hd[h].0, scatter.tz[t]
            ));
        }
        log.extend(super::ship::ship_log(&params, &ship));

        // Results.
        let mut results: Vec<ResultEntry> = Vec::new();
        for (mi, (name, key, _)) in mission_keys.iter().enumerate() {
            results.push(ResultEntry {
                key: format!("operability_{key}_pct"),
                quantity: format!("operability of mission '{name}'"),
                unit: "%".into(),
                value: Some(Scalar::Number(100.0 * r.total[mi])),
                note: format!("{} criteria", missions[mi].criteria.len()),
            });
        }
        let tail = super::result_entries(
            &RESULT_KEYS[1..],
            [
                Some(100.0 * r.total[missions.len()]),
                Some(ship.particulars().block_coefficient),
                Some(ship.roll_period()),
            ],
        );
        results.extend(tail);
        let global = set.subset(|f| !per_state.contains(&f.name.as_str()));
        super::append_formulas(&mut results, &inputs, &global)?;

        // Tables.
        let group_names: Vec<String> = missions
            .iter()
            .map(|m| m.name.clone())
            .chain(["all".to_string()])
            .collect();
        let mut polar_rows = Vec::new();
        let mut speed_rows = Vec::new();
        let mut lim_rows = Vec::new();
        for (g, gname) in group_names.iter().enumerate() {
            for (v, (speed, pv)) in sp.iter().enumerate() {
                speed_rows.push(vec![
                    TCell::Text(gname.clone()),
                    TCell::from(*speed),
                    TCell::from(*pv),
                    TCell::from(100.0 * r.by_speed[g][v]),
                ]);
                for (h, (heading, _)) in hd.iter().enumerate() {
                    polar_rows.push(vec![
                        TCell::Text(gname.clone()),
                        TCell::from(*speed),
                        TCell::from(*heading),
                        TCell::from(100.0 * r.polar[g][v][h]),
                    ]);
                    for (t, period) in scatter.tz.iter().enumerate() {
                        if !r.columns[t] {
                            continue;
                        }
                        let l = r.limits[g][v][h][t];
                        let gov = l.governing.map_or(TCell::Null, |ci| {
                            TCell::Text(if g == missions.len() {
                                format!("{}: {}", rows[ci].mission, rows[ci].label)
                            } else {
                                rows[ci].label.clone()
                            })
                        });
                        lim_rows.push(vec![
                            TCell::Text(gname.clone()),
                            TCell::from(*speed),
                            TCell::from(*heading),
                            TCell::from(*period),
                            TCell::from(l.hs),
                            gov,
                        ]);
                    }
                }
            }
        }
        let cols = |c: &[&str]| c.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let polar = Table {
            name: "operability_polar".into(),
            columns: cols(&["mission", "speed_kn", "heading_deg", "operability_pct"]),
            rows: polar_rows,
        };
        let limiting = Table {
            name: "limiting_hs".into(),
            columns: cols(&[
                "mission",
                "speed_kn",
                "heading_deg",
                "period_s",
                "hs_lim_m",
                "governing_criterion",
            ]),
            rows: lim_rows,
        };
        let by_speed = Table {
            name: "operability_by_speed".into(),
            columns: cols(&["mission", "speed_kn", "probability", "operability_pct"]),
            rows: speed_rows,
        };
        let criteria_table = Table {
            name: "criteria_list".into(),
            columns: cols(&["criterion", "mission", "description"]),
            rows: rows
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    vec![
                        TCell::from((i + 1) as f64),
                        TCell::Text(c.mission.clone()),
                        TCell::Text(c.label.clone()),
                    ]
                })
                .collect(),
        };
        let tables = vec![polar, limiting, by_speed, criteria_table];

        // Workbook.
        let mut workbook = super::echo_inputs(
            book,
            SHEETS,
            &params,
            &formula_rows,
            &[
                ("Speeds", &speeds),
                ("Headings", &headings),
                ("Locations", &locs),
                ("Criteria", &criteria),
            ],
            Some(("Scatter diag.", &matrix)),
            &["RAO"],
        );
        workbook.push(results_sheet(self, &super::input_name(book), &results));
        let mirrored = hd.iter().all(|(h, _)| *h <= 180.0) && points.iter().all(|p| p.y == 0.0);
        workbook.push(chart_sheet(&group_names, &sp, &hd, &r.polar, mirrored));
        workbook.push(table_sheet(&tables[0], Vec::new()));
        workbook.push(limiting_sheet(&tables[1]));
        workbook.push(grid_sheet(
            &group_names,
            &sp,
            &hd,
            &scatter.tz,
            &r.columns,
            pk,
            &r.limits,
            2.0 * scatter.hs.iter().copied().fold(0.0, f64::max),
        ));
        workbook.push(table_sheet(&tables[2], Vec::new()));
        workbook.push(table_sheet(&tables[3], Vec::new()));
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

/// The radar-chart data: operability by heading, one column per mission and speed, and one
/// radar chart per mission with a series per speed. With headings on 0–180° and every
/// location on the centreline, the other side is drawn mirrored (marked as such).
fn chart_sheet(
    groups: &[String],
    sp: &[(f64, f64)],
    hd: &[(f64, f64)],
    polar: &[Vec<Vec<f64>>],
    mirrored: bool,
) -> SheetOut {
    let mut s = SheetOut::new("operability_chart");
    let mut headings: Vec<(f64, usize, bool)> = hd
        .iter()
        .enumerate()
        .map(|(i, (h, _))| (*h, i, false))
        .collect();
    if mirrored {
        for (i, (h, _)) in hd.iter().enumerate() {
            if *h > 0.0 && *h < 180.0 {
                headings.push((360.0 - h, i, true));
            }
        }
    }
    headings.sort_by(|a, b| a.0.total_cmp(&b.0));
    let note = if mirrored {
        "Operability (%) by heading for each speed. Headings above 180° are the mirror images of the computed ones (centreline locations), for the picture only."
    } else {
        "Operability (%) by heading for each speed."
    };
    s.put(0, 0, CellOut::new(note, Fill::Guidance));
    let top = 2u32;
    s.put(top, 0, CellOut::new("heading_deg", Fill::Guidance).bold());
    let mut c = 1u16;
    let mut charts = Vec::new();
    let n = headings.len() as u32;
    for (g, name) in groups.iter().enumerate() {
        let mut series = Vec::new();
        for (v, (speed, _)) in sp.iter().enumerate() {
            let title = format!("{name} {speed} kn");
            s.put(top, c, CellOut::new(title.as_str(), Fill::Guidance).bold());
            for (k, (_, i, m)) in headings.iter().enumerate() {
                // Computed values on the red-to-green scale (0–100 %), mirrored ones grey.
                let pct = 100.0 * polar[g][v][*i];
                let fill = if *m {
                    Fill::Intermediate
                } else {
                    Fill::Scale((pct / 25.0).round() as u8)
                };
                s.put(top + 1 + k as u32, c, CellOut::new(pct, fill).format("0.0"));
            }
            series.push((format!("{speed} kn"), c));
            c += 1;
        }
        charts.push(ChartOut {
            kind: ChartKind::Radar,
            title: format!("Operability by heading: {name} (%)"),
            x_title: "heading μ (deg; 0 following, 180 head)".into(),
            y_title: "operability %".into(),
            x_col: 0,
            series,
            rows: (top + 1, top + n),
            log_y: false,
            anchor: (top + 2 + n + 28 * g as u32, 0),
        });
    }
    for (k, (h, _, _)) in headings.iter().enumerate() {
        s.put(
            top + 1 + k as u32,
            0,
            CellOut::new(*h, Fill::Guidance).bold(),
        );
    }
    s.charts = charts;
    s.widths = (0..c)
        .map(|i| (i, if i == 0 { 12.0 } else { 16.0 }))
        .collect();
    s
}

/// The limiting-Hs table with unbounded cells written `> max`.
fn limiting_sheet(t: &Table) -> SheetOut {
    let mut s = table_sheet(t, Vec::new());
    for (i, row) in t.rows.iter().enumerate() {
        if matches!(row.get(4), Some(TCell::Null)) {
            s.put(1 + i as u32, 4, CellOut::new("> max", Fill::Result));
            s.put(
                1 + i as u32,
                5,
                CellOut::new("none within 2 × max Hs", Fill::Result),
            );
        }
    }
    s
}

/// Per mission and speed, a heading × period grid of the limiting Hs coloured by a scale
/// (red = low, green = high or unbounded).
#[allow(clippy::too_many_arguments)]
fn grid_sheet(
    groups: &[String],
    sp: &[(f64, f64)],
    hd: &[(f64, f64)],
    periods: &[f64],
    columns: &[bool],
    pk: &str,
    limits: &[Vec<Vec<Vec<crate::models::operability::Limit>>>],
    cap: f64,
) -> SheetOut {
    let mut s = SheetOut::new("limiting_hs_grid");
    s.put(0, 0, CellOut::new(format!("Limiting Hs (m) for every mission, speed, heading and {pk}; colour scale from red (0) to green (≥ the largest Hs of the scatter, {:.1} m); '> max' = unbounded; '—' = column without probability (not computed).", cap / 2.0), Fill::Guidance));
    let mut row = 2u32;
    for (g, name) in groups.iter().enumerate() {
        for (v, (speed, _)) in sp.iter().enumerate() {
            s.put(
                row,
                0,
                CellOut::new(format!("{name}, {speed} kn"), Fill::Guidance).bold(),
            );
            row += 1;
            s.put(
                row,
                0,
                CellOut::new(format!("μ \\ {pk}"), Fill::Guidance).bold(),
            );
            for (t, p) in periods.iter().enumerate() {
                s.put(
                    row,
                    1 + t as u16,
                    CellOut::new(*p, Fill::Guidance).bold().format("0.0"),
                );
            }
            row += 1;
            for (h, (heading, _)) in hd.iter().enumerate() {
                s.put(row, 0, CellOut::new(*heading, Fill::Guidance).bold());
                for t in 0..periods.len() {
                    if !columns[t] {
                        s.put(row, 1 + t as u16, CellOut::new("—", Fill::Plain));
                        continue;
                    }
                    let l = limits[g][v][h][t].hs;
                    let frac = l.map_or(1.0, |x| (x / (cap / 2.0)).min(1.0));
                    let step = (frac * 4.0).round() as u8;
                    let cell = match l {
                        Some(x) => CellOut::new(x, Fill::Scale(step)).format("0.00"),
                        None => CellOut::new("> max", Fill::Scale(4)),
                    };
                    s.put(row, 1 + t as u16, cell);
                }
                row += 1;
            }
            row += 1;
        }
    }
    s.widths = (0..=periods.len() as u16)
        .map(|c| (c, if c == 0 { 22.0 } else { 7.0 }))
        .collect();
    s
}

#[cfg(test)]
#[path = "tests/operability.rs"]
mod tests;
