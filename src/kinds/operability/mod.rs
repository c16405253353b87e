//! Kind `operability`: operability against mission criteria over speeds, headings and a
//! scatter diagram, on the closed-form RAOs or an external RAO table (docs/WORKBOOKS.md §4).

mod parts;
mod types;
use parts::*;
use types::*;
pub use types::{Input, Output};

use super::common::conditions::{HEADINGS, SPEEDS};
use super::common::ship::{
    location_scale, outside_hull, point, rao_grid, rao_headings, read_ship, ship_rows_for,
    validity_warnings, SHIP_ROWS,
};
use super::driver::sheet_spec::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Record, Row,
    SheetSpec, Ty, Val, ANY, NONNEG, POS,
};
use super::driver::types::KindInfo;
use super::driver::words::Word;
use super::driver::{
    table, Fmt, Kind, Notes, Part, ReadCtx, Report, Reported, ResultRow, SideInput, SideMode,
};
use crate::engine::formulas::{closest, did_you_mean, FormulaSet, Functions};
use crate::engine::{Quantities, Scalar};
use crate::models::cfe::Ship;
use crate::models::external_rao::{ExternalRaos, PhaseConvention, RaoTable, Reference};
use crate::models::operability::{
    Context, Criterion, FormulaCriteria, Measure, Mission, MotionSource, Operability as Computed,
    OperabilityCase, Response, State, Statistic,
};
use crate::models::responses::{Operator, Point};
use crate::models::short_term::Spreading;
use crate::models::waves::SpectrumShape;
use crate::models::Share;
use crate::models::G;
use crate::workbook::problem::ok_unless;
use crate::workbook::tables::PeriodKind;
use crate::workbook::Problem;
use std::collections::HashMap;

/// The static facts of the kind.
const INFO: KindInfo = KindInfo::new(
    "operability",
    "Operability",
    "operability against mission criteria over speeds, headings and a scatter diagram",
    SHEETS,
    MODELS,
)
.with_side_inputs(
    &[SideInput {
        name: "rao",
        help: "External RAO table as CSV (the RAO columns), replacing the RAO sheet",
        mode: SideMode::ReplacesList("RAO"),
    }],
    &["RAO"],
);

/// The kind.
pub struct Operability;

/// The ship rows with the Halifax-class frigate of data/README.md.
#[rustfmt::skip]
const FRIGATE_ROWS: [Row; SHIP_ROWS.len()] = ship_rows_for::<{ SHIP_ROWS.len() }>(
    "Ship (Halifax-class frigate, capsize-risk study particulars)",
    &[
        (key::LPP_M, X::Num(124.5), "published (Halifax class)"),
        (key::BREADTH_M, X::Num(14.7), "published"),
        (key::DRAUGHT_M, X::Num(4.64), "published (midship, no trim)"),
        (key::BLOCK_COEFFICIENT, X::Num(0.4684), "from the published Δ = 4077 t: 4077 / (1.025 · 124.5 · 14.7 · 4.64)"),
        (key::WATERPLANE_COEFFICIENT, X::Num(0.75), "assumed"),
        (key::GM_M, X::Num(1.224), "published (free-surface corrected)"),
        (key::KG_M, X::Num(6.44), "published"),
        (key::ROLL_PERIOD_S, X::Num(11.7), "published (the IMO estimate gives 10.43 s)"),
        (key::ROLL_MODEL, X::Text("slope"), "slope: effective wave slope, recommended for other hulls than the S@S ferries"),
        (key::ROLL_ADDED_DAMPING_OFF, X::Num(0.1), "slope model value (docs/models/cfe.md §3)"),
        (key::ROLL_ADDED_DAMPING_ON, X::Num(0.3), "assumed (fin stabilisers)"),
    ],
);

/// The input keys of the kind's own sheets, each declared once (name, label, unit, type and
/// range, default, the template's example and note); the kind reads them through these.
#[rustfmt::skip]
pub(crate) mod key {
    use super::*;
    use crate::kinds::common::keys;
    pub use crate::kinds::common::keys::*;
    use crate::kinds::driver::sheet_spec::Param;
    pub const GAMMA: Param = keys::GAMMA.example(X::Num(1.0), "the period conversions Tz ↔ Tp use the exact ratio of this γ");
    pub const OPERATOR_HALF_STANCE_M: Param = keys::OPERATOR_HALF_STANCE_M.label("operator half stance width l (MII, LFE)").example(X::Num(0.25), "Graham's default");
    pub const OPERATOR_CG_HEIGHT_M: Param = keys::OPERATOR_CG_HEIGHT_M.label("operator centre of gravity above the deck h (MII, LFE)").example(X::Num(1.0), "Graham's default");
    pub const RAO_REFERENCE_X_M: Param = Param::new("rao_reference_x_m", "x of the table's reference point (rotations, phases)", "m", ANY, D::Computed("lpp_m / 2")).example(X::Empty, "from AP; default midship");
    pub const RAO_REFERENCE_Y_M: Param = Param::new("rao_reference_y_m", "y of the table's reference point", "m", ANY, D::Num(0.0)).example(X::Num(0.0), "to port");
    pub const RAO_REFERENCE_Z_M: Param = Param::new("rao_reference_z_m", "z of the table's reference point", "m", ANY, D::Key(&keys::KG_M)).example(X::Empty, "from the baseline; with heave, pitch and roll only it does not change the motions (no surge or sway)");
    pub const RAO_PHASE_CONVENTION: Param = Param::new("rao_phase_convention", "phase convention of the table", "lead|lag", Ty::Word(PhaseConvention::WORDS), D::Word("lead")).example(X::Text("lead"), "relative to the wave crest at the reference point");
}

#[rustfmt::skip]
const CASE_ROWS: &[Row] = &[
    Row::Section("Waves and operator"),
    key::GAMMA.row(),
    key::OPERATOR_HALF_STANCE_M.row(),
    key::OPERATOR_CG_HEIGHT_M.row(),
    Row::Section("External RAO table (sheet RAO or --rao FILE.csv; not used when absent or empty)"),
    key::RAO_REFERENCE_X_M.row(),
    key::RAO_REFERENCE_Y_M.row(),
    key::RAO_REFERENCE_Z_M.row(),
    key::RAO_PHASE_CONVENTION.row(),
];

const MAIN_ROWS: &[Row] =
    &sheet_spec::concat_rows::<{ SHIP_ROWS.len() + CASE_ROWS.len() }>(&FRIGATE_ROWS, CASE_ROWS);

#[rustfmt::skip]
const LOCATIONS: List = List {
    columns: super::common::ship::POINT_COLUMNS,
    unique: &["name"],
    examples: &[
        &[X::Text("bridge"), X::Num(85.0), X::Num(0.0), X::Num(15.0), X::Empty, X::Empty],
        &[X::Text("flight deck"), X::Num(12.0), X::Num(0.0), X::Num(9.0), X::Empty, X::Empty],
        &[X::Text("forecastle"), X::Num(121.0), X::Num(0.0), X::Num(11.0), X::Empty, X::Num(6.4)],
        &[X::Text("bow keel"), X::Num(106.0), X::Num(0.0), X::Num(0.0), X::Num(4.0), X::Empty],
    ],
};

/// The `statistic` word of a criterion: a statistic of the response, or `formula` (`None`).
pub type StatisticWord = Option<Statistic>;
words!(StatisticWord {
    "rms" => Some(Statistic::Rms),
    "significant" => Some(Statistic::Significant),
    "peak" => Some(Statistic::Peak),
    "per_hour" => Some(Statistic::PerHour),
    "pct" => Some(Statistic::Pct),
    "formula" => None,
});

/// The share of the time a criterion must hold for a pass when its row leaves
/// `required_operability_pct` blank, %.
pub const DEFAULT_REQUIRED_PCT: f64 = 90.0;

const TBV: X = X::Text("to be verified: commonly quoted, no primary source checked");

/// The columns of the list `CRITERIA`, each declared once.
#[rustfmt::skip]
pub(crate) mod criteria {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const MISSION: Column = col("mission", Ty::Name, true, "mission name");
    pub const RESPONSE: Column = col("response", Ty::Name, true, "a response word or a boolean formula's name");
    pub const LOCATION: Column = col("location", Ty::Name, false, "a name on sheet Locations (responses at a location)");
    pub const STATISTIC: Column = col("statistic", Ty::Word(StatisticWord::WORDS), true, "rms, significant (2σ), peak, per_hour, pct or formula");
    pub const LIMIT: Column = col("limit", ANY, false, "largest allowed value: m, deg, m/s, g, MN·m, per hour or % (blank for formulas)");
    pub const REFERENCE_PERIOD_S: Column = col("reference_period_s", NONNEG, false, "s, for peak (most probable peak in the period)");
    pub const REQUIRED_OPERABILITY_PCT: Column = col("required_operability_pct", Ty::Number(Bound::Excl(0.0), Bound::Incl(100.0)), false, "%: the share of the time the criterion must hold for a pass (blank: 90)");
    pub const NOTE: Column = col("note", Ty::Name, false, "source of the criterion");
}

#[rustfmt::skip]
const CRITERIA: List = List {
    columns: &[criteria::MISSION, criteria::RESPONSE, criteria::LOCATION, criteria::STATISTIC, criteria::LIMIT, criteria::REFERENCE_PERIOD_S, criteria::REQUIRED_OPERABILITY_PCT, criteria::NOTE],
    unique: &[],
    examples: &[
        &[X::Text("transit"), X::Text("roll"), X::Empty, X::Text("rms"), X::Num(4.0), X::Empty, X::Num(90.0), TBV],
        &[X::Text("transit"), X::Text("pitch"), X::Empty, X::Text("rms"), X::Num(1.5), X::Empty, X::Num(90.0), TBV],
        &[X::Text("transit"), X::Text("vertical_acc"), X::Text("bridge"), X::Text("rms"), X::Num(0.2), X::Empty, X::Num(90.0), TBV],
        &[X::Text("transit"), X::Text("transverse_acc"), X::Text("bridge"), X::Text("rms"), X::Num(0.1), X::Empty, X::Num(90.0), TBV],
        &[X::Text("transit"), X::Text("slamming"), X::Text("bow keel"), X::Text("per_hour"), X::Num(20.0), X::Empty, X::Num(90.0), TBV],
        &[X::Text("transit"), X::Text("msi"), X::Text("bridge"), X::Text("pct"), X::Num(20.0), X::Empty, X::Num(90.0), TBV],
        &[X::Text("helicopter operations"), X::Text("roll"), X::Empty, X::Text("rms"), X::Num(2.5), X::Empty, X::Num(90.0), TBV],
        &[X::Text("helicopter operations"), X::Text("pitch"), X::Empty, X::Text("rms"), X::Num(1.0), X::Empty, X::Num(90.0), TBV],
        &[X::Text("helicopter operations"), X::Text("vertical_velocity"), X::Text("flight deck"), X::Text("rms"), X::Num(1.0), X::Empty, X::Num(90.0), TBV],
        &[X::Text("helicopter operations"), X::Text("mii"), X::Text("flight deck"), X::Text("per_hour"), X::Num(60.0), X::Empty, X::Num(90.0), TBV],
    ],
};

/// The columns of the list `RAO`, each declared once.
#[rustfmt::skip]
pub(crate) mod rao {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const SPEED_KN: Column = col("speed_kn", NONNEG, true, "kn (every value of Speeds)").plausible(0.0, 80.0);
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg (every value of Headings)");
    pub const OMEGA_RAD_S: Column = col("omega_rad_s", POS, true, "wave frequency, rad/s, increasing");
    pub const HEAVE_AMP_M_M: Column = col("heave_amp_m_m", NONNEG, false, "m per m at the reference point");
    pub const HEAVE_PHASE_DEG: Column = col("heave_phase_deg", ANY, false, "deg");
    pub const ROLL_AMP_DEG_M: Column = col("roll_amp_deg_m", NONNEG, false, "deg per m, port up");
    pub const ROLL_PHASE_DEG: Column = col("roll_phase_deg", ANY, false, "deg");
    pub const PITCH_AMP_DEG_M: Column = col("pitch_amp_deg_m", NONNEG, false, "deg per m, bow up");
    pub const PITCH_PHASE_DEG: Column = col("pitch_phase_deg", ANY, false, "deg");
}

#[rustfmt::skip]
const RAO: List = List {
    columns: &[rao::SPEED_KN, rao::HEADING_DEG, rao::OMEGA_RAD_S, rao::HEAVE_AMP_M_M, rao::HEAVE_PHASE_DEG, rao::ROLL_AMP_DEG_M, rao::ROLL_PHASE_DEG, rao::PITCH_AMP_DEG_M, rao::PITCH_PHASE_DEG],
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
            sheet_spec::COLOUR_GUIDE,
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
        content: Content::Matrix(MatrixSpec { corner: "Hs \\ Tz", accepts: &[PeriodKind::Tz, PeriodKind::Tp], template_csv: include_str!("../../../data/iacs_rec34_north_atlantic.csv") }),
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
    sheet_spec::FORMULAS_SHEET,
];

/// The template's frigate as a [`Ship`], from the template values of the `Operability` sheet
/// (defaults applied as the reader would), e.g. to write an external RAO table of its
/// closed-form RAOs that matches the template exactly.
///
/// # Errors
/// A template value the ship model refuses (not the case for the committed template).
pub fn template_ship() -> Result<crate::models::cfe::Ship, Vec<Problem>> {
    super::common::ship::template_ship(MAIN_ROWS, SHEETS, "Operability")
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

/// The variable-name key of a location or mission name ([`key_name`]), or why it has none.
fn name_key(name: &str, what: &str) -> Result<String, String> {
    let key = key_name(name);
    if key.is_empty() {
        Err(format!("{what} name '{name}' has no letters or digits"))
    } else {
        Ok(key)
    }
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

/// A response in words, as an engineer names it (the workbook word is its key).
fn response_words(r: Response) -> &'static str {
    match r {
        Response::Heave => "heave",
        Response::Pitch => "pitch",
        Response::Roll => "roll",
        Response::Vbm => "vertical bending moment",
        Response::VerticalMotion => "vertical motion",
        Response::RelativeMotion => "relative motion",
        Response::VerticalVelocity => "vertical velocity",
        Response::VerticalAcc => "vertical acceleration",
        Response::LongitudinalAcc => "longitudinal acceleration",
        Response::TransverseAcc => "transverse acceleration",
        Response::HorizontalAcc => "horizontal acceleration",
        Response::Lfe => "lateral force estimator",
        Response::Slamming => "slams",
        Response::DeckWetness => "deck wettings",
        Response::Emergence => "emergences",
        Response::Msi => "motion sickness incidence (2 h)",
        Response::Mii => "motion-induced interruptions",
    }
}

/// A criterion in words with its unit, e.g. "RMS roll (deg)", "slams per hour at bow keel",
/// "most probable peak pitch in 3600 s (deg)".
fn criterion_words(response: Response, statistic: Statistic, at_loc: &str, t_ref: f64) -> String {
    let (unit, _) = unit_of(response);
    let name = response_words(response);
    match statistic {
        Statistic::Rms => format!("RMS {name}{at_loc} ({unit})"),
        Statistic::Significant => format!("significant {name} (2σ){at_loc} ({unit})"),
        Statistic::Peak => format!("most probable peak {name} in {t_ref} s{at_loc} ({unit})"),
        Statistic::PerHour => format!("{name} {unit}{at_loc}"),
        Statistic::Pct => format!("{name}{at_loc} ({unit})"),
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

/// The boolean formula criteria of a run.
struct Formulas<'a> {
    set: &'a FormulaSet,
    functions: Functions,
    /// Per formula criterion: its closure and reference period.
    targets: &'a [(Vec<usize>, f64)],
    inputs: &'a Quantities,
    vars: &'a HashMap<String, Var>,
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

/// What a criterion judges and its limit in words (`None` for a boolean formula).
type Described = (String, Option<String>);

/// True when the column `key` is given: some record has a value in it (a list reads a missing
/// optional column and an empty one alike).
fn column_given(recs: &[Record], c: &Column) -> bool {
    recs.iter().any(|r| r.value(c).is_some())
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
        column_given(recs, &rao::HEAVE_PHASE_DEG),
        column_given(recs, &rao::PITCH_PHASE_DEG),
        column_given(recs, &rao::ROLL_PHASE_DEG),
    ];
    let mut groups: Vec<((f64, f64), Vec<&Record>)> = Vec::new();
    for r in recs {
        let (speed, heading) = match (
            r.need(&rao::SPEED_KN, sheet),
            r.need(&rao::HEADING_DEG, sheet),
        ) {
            (Ok(v), Ok(h)) => (v, h),
            (v, h) => {
                problems.extend([v.err(), h.err()].into_iter().flatten());
                continue;
            }
        };
        let key = (speed, heading.rem_euclid(360.0));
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
        let mut omega: Vec<f64> = Vec::new();
        let mut motions = Vec::new();
        for r in &rows {
            let w = match r.need(&rao::OMEGA_RAD_S, sheet) {
                Ok(w) => w,
                Err(p) => {
                    problems.push(p);
                    continue;
                }
            };
            if let Some(prev) = omega.last().filter(|p| w <= **p) {
                problems.push(Problem::cell(
                    sheet,
                    r.row,
                    2,
                    format!("omega_rad_s must increase within speed {speed} kn, heading {heading}° ({prev} then {w})"),
                ));
            }
            omega.push(w);
            motions.push(rao_row(r, sheet, convention, phases, &mut problems));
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

/// Heave (m/m), pitch and roll (rad/m) of one row of an external table as complex numbers
/// in the table's convention; a blank cell in a given phase column is a problem.
fn rao_row(
    r: &Record,
    sheet: &str,
    convention: PhaseConvention,
    phases: [bool; 3],
    problems: &mut Vec<Problem>,
) -> [num_complex::Complex64; 3] {
    let rad = std::f64::consts::PI / 180.0;
    let columns = [
        (&rao::HEAVE_AMP_M_M, &rao::HEAVE_PHASE_DEG, 1.0),
        (&rao::PITCH_AMP_DEG_M, &rao::PITCH_PHASE_DEG, rad),
        (&rao::ROLL_AMP_DEG_M, &rao::ROLL_PHASE_DEG, rad),
    ];
    let mut m = [num_complex::Complex64::new(0.0, 0.0); 3];
    for (j, (amp, ph, scale)) in columns.iter().enumerate() {
        let a = r.num(amp).unwrap_or(f64::NAN) * scale;
        let phase = match (phases[j], r.num(ph)) {
            (false, _) => 0.0,
            (true, Some(x)) => x,
            (true, None) => {
                let c = RAO
                    .columns
                    .iter()
                    .position(|c| c.key == ph.key)
                    .unwrap_or(0);
                problems.push(Problem::cell(
                    sheet,
                    r.row,
                    c as u32,
                    format!(
                        "'{}' needs a value: the column is given for other rows",
                        ph.key
                    ),
                ));
                0.0
            }
        };
        m[j] = convention.complex(a, phase);
    }
    m
}

/// What the criteria refer to while they are read.
struct Scope<'a> {
    sheet: &'a str,
    set: &'a FormulaSet,
    result_names: &'a [String],
    loc_names: &'a [(String, String)],
    points: &'a [Point],
    phases: [bool; 3],
}

/// A formula criterion's closure (formula indices) and reference period.
type Target = (Vec<usize>, f64);

/// Mission names and their result-key names.
type MissionKeys = Vec<(String, String)>;

/// Reads the `Criteria` rows; the missions receive their criteria.
///
/// # Errors
/// Every invalid row, located at its cell.
fn read_criteria(
    records: &[Record],
    scope: &Scope<'_>,
    missions: &mut [Mission],
) -> Result<Criteria, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut out = Criteria::default();
    for r in records {
        let mission = r
            .text(&criteria::MISSION)
            .unwrap_or_default()
            .trim()
            .to_string();
        let Some(mi) = missions
            .iter()
            .position(|m| m.name.eq_ignore_ascii_case(&mission))
        else {
            continue;
        };
        let resp_text = r
            .text(&criteria::RESPONSE)
            .unwrap_or_default()
            .trim()
            .to_lowercase();
        let t_ref = r.num(&criteria::REFERENCE_PERIOD_S).unwrap_or(0.0);
        let made = match r.word::<StatisticWord>(&criteria::STATISTIC) {
            Some(None) => formula_criterion(r, scope, &resp_text, out.targets.len()).map(
                |(c, what, target)| {
                    out.targets.push(target);
                    (c, (what, None))
                },
            ),
            stat => response_criterion(r, scope, &resp_text, stat.flatten(), t_ref),
        };
        match made {
            Ok((crit, (what, limit))) => {
                out.crits.push(crit);
                out.rows.push(CriterionRow {
                    mission: missions[mi].name.clone(),
                    what,
                    limit,
                    required: r
                        .num(&criteria::REQUIRED_OPERABILITY_PCT)
                        .unwrap_or(DEFAULT_REQUIRED_PCT)
                        / 100.0,
                });
                missions[mi].criteria.push(out.crits.len() - 1);
            }
            Err(p) => problems.extend(p),
        }
    }
    ok_unless(problems, out)
}

/// A formula criterion: its criterion, label and (closure, reference period).
fn formula_criterion(
    r: &Record,
    scope: &Scope<'_>,
    name: &str,
    target_index: usize,
) -> Result<(Criterion, String, Target), Vec<Problem>> {
    let at = |c: u32, m: String| Problem::cell(scope.sheet, r.row, c, m);
    let set = scope.set;
    let Some(f) = set.formulas().iter().find(|f| f.name == name) else {
        let names: Vec<&str> = set.formulas().iter().map(|f| f.name.as_str()).collect();
        let near = closest(name, names.iter().copied());
        return Err(vec![at(
            1,
            format!(
                "'{name}' is not a formula of sheet Formulas{}",
                did_you_mean(&near)
            ),
        )]);
    };
    let mut problems = Vec::new();
    if r.num(&criteria::LIMIT).is_some() {
        problems.push(at(
            4,
            "a formula criterion takes no limit (the formula is the test)".into(),
        ));
    }
    if r.text(&criteria::LOCATION).is_some() {
        problems.push(at(
            2,
            "a formula criterion takes no location (use the location in the variable names)".into(),
        ));
    }
    let closure = set.closure(&f.name);
    for g in closure.iter().filter_map(|i| set.formulas().get(*i)) {
        if let Some(d) = g.deps().iter().find(|d| scope.result_names.contains(d)) {
            problems.push(at(1, format!("formula criterion '{}' uses the result '{d}' (through '{}'), which the criteria decide", f.name, g.name)));
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let t_ref = r.num(&criteria::REFERENCE_PERIOD_S).unwrap_or(0.0);
    Ok((
        Criterion {
            measure: Measure::Formula(target_index),
            limit: f64::NAN,
        },
        format!("formula {}", f.name),
        (closure, t_ref),
    ))
}

/// The location of a response criterion (`None` for a ship response).
fn criterion_location(
    r: &Record,
    scope: &Scope<'_>,
    response: Response,
) -> Result<Option<usize>, Vec<Problem>> {
    let at = |m: String| vec![Problem::cell(scope.sheet, r.row, 2, m)];
    let location = r.text(&criteria::LOCATION);
    if !response.at_location() {
        return match location {
            Some(_) => Err(at(format!("{} takes no location", response.word()))),
            None => Ok(None),
        };
    }
    let Some(l) = location else {
        return Err(at(format!(
            "{} needs a location (a name on sheet Locations)",
            response.word()
        )));
    };
    let names = scope.loc_names;
    match names.iter().position(|(_, k)| *k == key_name(l)) {
        Some(i) => Ok(Some(i)),
        None => {
            let near = closest(&key_name(l), names.iter().map(|(_, k)| k.as_str()));
            Err(at(format!(
                "unknown location '{l}'; the locations are {}{}",
                names
                    .iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
                did_you_mean(&near)
            )))
        }
    }
}

/// The response named by a criterion row.
fn criterion_response(
    r: &Record,
    scope: &Scope<'_>,
    name: &str,
    stat: Option<Statistic>,
) -> Result<(Response, Statistic), Vec<Problem>> {
    let at = |c: u32, m: String| vec![Problem::cell(scope.sheet, r.row, c, m)];
    let Some(response) = Response::ALL.iter().copied().find(|x| x.word() == name) else {
        let words: Vec<&str> = Response::ALL.iter().map(|r| r.word()).collect();
        let mut cands = words.clone();
        cands.extend(scope.set.formulas().iter().map(|f| f.name.as_str()));
        let near = closest(name, cands.iter().copied());
        return Err(at(
            1,
            format!(
                "unknown response '{name}': one of {}{}",
                words.join(", "),
                did_you_mean(&near)
            ),
        ));
    };
    match stat.filter(|s| response.statistics().contains(s)) {
        Some(s) => Ok((response, s)),
        None => {
            let allowed: Vec<&str> = response.statistics().iter().map(|s| s.word()).collect();
            Err(at(
                3,
                format!(
                    "{} takes the statistic {}, found '{}'",
                    response.word(),
                    allowed.join(" or "),
                    stat.map_or("", Statistic::word)
                ),
            ))
        }
    }
}

/// A response criterion with its label.
fn response_criterion(
    r: &Record,
    scope: &Scope<'_>,
    name: &str,
    stat: Option<Statistic>,
    t_ref: f64,
) -> Result<(Criterion, Described), Vec<Problem>> {
    let at = |c: u32, m: String| vec![Problem::cell(scope.sheet, r.row, c, m)];
    let (response, statistic) = criterion_response(r, scope, name, stat)?;
    let li = criterion_location(r, scope, response)?;
    let (unit, factor) = unit_of(response);
    let Some(limit) = r.num(&criteria::LIMIT) else {
        return Err(at(
            4,
            format!("'limit' needs a value: {} in {unit}", response.word()),
        ));
    };
    if limit <= 0.0 {
        return Err(at(
            4,
            format!("'limit' must be a positive number ({unit}), found {limit}"),
        ));
    }
    if statistic == Statistic::Peak && t_ref <= 0.0 {
        return Err(at(
            5,
            "'reference_period_s' must be > 0 for a peak criterion".into(),
        ));
    }
    let point = li.and_then(|i| scope.points.get(i));
    let location = r.text(&criteria::LOCATION).unwrap_or_default();
    if response == Response::DeckWetness && point.is_some_and(|p| p.freeboard.is_infinite()) {
        return Err(at(
            2,
            format!("deck_wetness at '{location}' needs freeboard_m on sheet Locations"),
        ));
    }
    let need = phases_needed(response, point);
    if need.iter().zip(&scope.phases).any(|(n, p)| *n && !p) {
        return Err(at(
            1,
            format!(
                "{} at this location needs the phases of the RAO table, which it does not give",
                response.word()
            ),
        ));
    }
    let at_loc = if li.is_some() {
        format!(" at {location}")
    } else {
        String::new()
    };
    Ok((
        Criterion {
            measure: Measure::Response {
                response,
                statistic,
                location: li,
                reference_period: t_ref,
            },
            limit: limit / factor,
        },
        (
            criterion_words(response, statistic, &at_loc, t_ref),
            Some(format!("≤ {limit} {unit}")),
        ),
    ))
}

/// The locations as points, with their names and variable-name keys.
#[allow(clippy::type_complexity)]
fn locations(
    ctx: &mut ReadCtx<'_>,
    ship: &Ship,
) -> Result<(Vec<Point>, Vec<(String, String)>), Vec<Problem>> {
    let sp = ship.particulars();
    let (lpp, kg, draught) = (sp.lpp, sp.kg, sp.draught);
    let [sx, sy, sz] = location_scale(ctx);
    let mut warnings = Vec::new();
    let sheet = ctx.sheet_name("Locations");
    let recs = ctx.list("Locations");
    if recs.is_empty() {
        return Err(vec![Problem::sheet(
            &sheet,
            "at least one location is needed",
        )]);
    }
    let mut problems = Vec::new();
    let mut points = Vec::new();
    let mut names: Vec<(String, String)> = Vec::new();
    for r in recs {
        let name = r.text(&point::NAME).unwrap_or_default().to_string();
        let at = |m: String| Problem::cell(&sheet, r.row, 0, m);
        let Ok(key) = name_key(&name, "location").map_err(|m| problems.push(at(m))) else {
            continue;
        };
        if let Some((other, _)) = names.iter().find(|(_, k)| *k == key) {
            problems.push(at(format!(
                "location '{name}' gives the same variable name '{key}' as '{other}'"
            )));
            continue;
        }
        let (Some(x), Some(y), Some(z)) =
            (r.num(&point::X_M), r.num(&point::Y_M), r.num(&point::Z_M))
        else {
            problems.push(at("x_m, y_m and z_m are needed".into()));
            continue;
        };
        let (x, y, z) = (x * sx, y * sy, z * sz);
        warnings.extend(outside_hull(&name, (x, y, z), ship));
        let d = r.num(&point::LOCAL_DRAUGHT_M).unwrap_or(draught);
        let fb = r.num(&point::FREEBOARD_M).unwrap_or(f64::INFINITY);
        match Point::new(x, y, z, lpp, kg, d, fb) {
            Ok(p) => points.push(p),
            Err(e) => problems.push(at(super::common::keys::message(&e))),
        }
        names.push((name, key));
    }
    ctx.notes.warnings.extend(warnings);
    ok_unless(problems, (points, names))
}

/// Checks the amplitude and phase columns of an external RAO table.
fn check_rao_columns(recs: &[Record], sheet: &str) -> Result<(), Vec<Problem>> {
    let mut problems = Vec::new();
    for (amp, ph) in [
        (&rao::HEAVE_AMP_M_M, &rao::HEAVE_PHASE_DEG),
        (&rao::PITCH_AMP_DEG_M, &rao::PITCH_PHASE_DEG),
        (&rao::ROLL_AMP_DEG_M, &rao::ROLL_PHASE_DEG),
    ] {
        if !column_given(recs, amp) {
            problems.push(Problem::sheet(
                sheet,
                if column_given(recs, ph) {
                    format!("'{}' is given without its amplitude '{}'", ph.key, amp.key)
                } else {
                    format!("the RAO table has no column '{}'", amp.key)
                },
            ));
            continue;
        }
        for r in recs.iter().filter(|r| r.num(amp).is_none()) {
            problems.push(r.at(
                amp,
                sheet,
                format!("'{}' needs a value (the column is given)", amp.key),
            ));
        }
    }
    ok_unless(problems, ())
}

/// The motions: the closed form, or the external RAO table of the sheet or `--rao` file,
/// checked to cover every speed and heading (and spreading direction).
fn motions(
    ctx: &mut ReadCtx<'_>,
    sp: &[Share],
    hd: &[Share],
    lpp: f64,
) -> Result<MotionSource, Vec<Problem>> {
    let recs = ctx.list("RAO");
    if recs.is_empty() && ctx.from_side_file("rao") {
        return Err(vec![Problem::sheet(
            &ctx.list_source("RAO"),
            "the RAO file has no rows below its header (give the table, or leave out --rao to use the closed form)",
        )]);
    }
    if recs.is_empty() {
        if ctx.book.sheet("RAO").is_some() && !ctx.from_side_file("rao") {
            ctx.notes
                .log
                .push("sheet RAO is empty: the closed-form motions are used".into());
        }
        return Ok(MotionSource::ClosedForm);
    }
    let sheet = ctx.list_source("RAO");
    check_rao_columns(recs, &sheet)?;
    let x_ref = ctx.num(&key::RAO_REFERENCE_X_M)?;
    let reference = Reference {
        x_m: x_ref - lpp / 2.0,
        y: ctx.num(&key::RAO_REFERENCE_Y_M)?,
    };
    let convention: PhaseConvention = ctx.word(&key::RAO_PHASE_CONVENTION)?;
    let x = external_tables(recs, &sheet, convention, reference)?;
    let mut problems = Vec::new();
    if x.phases.iter().any(|p| !p) && (reference.x_m != 0.0 || reference.y != 0.0) {
        problems.push(Problem::sheet(&sheet, "without all three phase columns the reference point must be midship on the centreline (heave cannot be moved without phases)").with_key("rao_reference_x_m"));
    }
    let offsets: Vec<f64> = match ctx.word::<Spreading>(&key::SPREADING)? {
        Spreading::Cos2 => Spreading::Cos2.directions().iter().map(|d| d.0).collect(),
        Spreading::LongCrested => vec![0.0],
    };
    for Share { value: v, .. } in sp {
        for Share { value: h, .. } in hd {
            for off in &offsets {
                if x.table(*v, h + off).is_none() {
                    problems.push(Problem::sheet(
                        &sheet,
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
    ctx.notes.log.push(format!(
        "external RAOs from {sheet}: {} (speed, heading) tables, {} rows, reference point x = {x_ref} m, y = {} m, {} phases{}; moved to midship on the centreline; VBM closed-form",
        x.tables.len(),
        recs.len(),
        reference.y,
        if convention == PhaseConvention::Lag { "lag" } else { "lead" },
        if x.phases.iter().all(|p| *p) { String::new() } else { " (some phase columns missing: amplitudes only)".into() }
    ));
    ctx.notes.log.push(format!(
        "the {sheet} table is not copied to the result workbook"
    ));
    if !ctx.overrides.is_empty() {
        ctx.notes.warnings.push("this variant changes input keys, but the external RAO table is used as given: heave, pitch and roll do not follow a changed ship (the closed-form VBM does)".into());
    }
    Ok(MotionSource::External(x))
}

/// The per-sea-state formula variables: speed, heading, Hs, Tz, Tp and every response
/// statistic (per location where it applies).
fn state_variables(loc_names: &[(String, String)]) -> HashMap<String, Var> {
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
    vars
}

/// The missions in order of first appearance, with their result-key names.
fn missions(ctx: &ReadCtx<'_>) -> Result<(Vec<Mission>, MissionKeys), Vec<Problem>> {
    let sheet = ctx.sheet_name("Criteria");
    let records = ctx.list("Criteria");
    let mut problems = Vec::new();
    let mut missions: Vec<Mission> = Vec::new();
    let mut keys: Vec<(String, String)> = Vec::new();
    for r in records {
        let name = r
            .text(&criteria::MISSION)
            .unwrap_or_default()
            .trim()
            .to_string();
        if missions.iter().any(|m| m.name.eq_ignore_ascii_case(&name)) {
            continue;
        }
        let at = |m: String| Problem::cell(&sheet, r.row, 0, m);
        let Ok(key) = name_key(&name, "mission").map_err(|m| problems.push(at(m))) else {
            continue;
        };
        if key == "all" {
            problems.push(at(format!("mission '{name}' would give the key operability_all_pct, which is all criteria together; rename it")));
            continue;
        }
        if let Some((other, _)) = keys.iter().find(|(_, k)| *k == key) {
            problems.push(at(format!(
                "missions '{other}' and '{name}' both give the key operability_{key}_pct"
            )));
            continue;
        }
        keys.push((name.clone(), key));
        missions.push(Mission {
            name,
            criteria: Vec::new(),
        });
    }
    if records.is_empty() {
        problems.push(Problem::sheet(&sheet, "at least one criterion is needed"));
    }
    ok_unless(problems, (missions, keys))
}

/// The formulas that use a per-sea-state variable, directly or through another formula.
fn per_state_formulas(set: &FormulaSet, vars: &HashMap<String, Var>) -> Vec<String> {
    let mut per_state: Vec<String> = Vec::new();
    for f in set.formulas() {
        if f.deps()
            .iter()
            .any(|d| vars.contains_key(d) || per_state.contains(d))
        {
            per_state.push(f.name.clone());
        }
    }
    per_state
}

/// The models the kind calls.
const MODELS: &[&str] = &[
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
];

type R = ResultRow<Output>;
#[rustfmt::skip]
const RESULTS: &[R] = &[
    R::new("operability_all_pct", "operability with every criterion of every mission", "%", Fmt::Real, |o| o.r.total.last().map(|t| 100.0 * t)),
    R::new("block_coefficient", "block coefficient C_B used", "—", Fmt::Real, |o| Some(o.block_coefficient)),
    R::new("roll_period_s", "natural roll period used", "s", Fmt::Real, |o| Some(o.roll_period)),
];

impl Reported for Output {
    const RESULTS: &'static [ResultRow<Self>] = RESULTS;
}

impl Kind for Operability {
    type Input = Input;
    type Output = Output;
    const INFO: KindInfo = INFO;
    const OWN_FORMULAS: bool = true;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<Input, Vec<Problem>> {
        let ship = read_ship(ctx, "Operability")?;
        let lpp = ship.particulars().lpp;
        if ctx.params.num(&key::RAO_REFERENCE_X_M).is_none() {
            ctx.params.set(
                &key::RAO_REFERENCE_X_M,
                Val::Num(lpp / 2.0),
                sheet_spec::Origin::Default,
            );
        }
        let (scatter, periods_are_tp, sp, hd) = distributions(ctx)?;
        let (points, loc_names) = locations(ctx, &ship)?;
        let motions = motions(ctx, &sp, &hd, lpp)?;
        let speeds: Vec<f64> = sp.iter().map(|Share { value: v, .. }| *v).collect();
        let with_vbm = ctx.list("Criteria").iter().any(|r| {
            r.text(&criteria::RESPONSE)
                .is_some_and(|t| t.trim().eq_ignore_ascii_case("vbm"))
        });
        ctx.notes
            .warnings
            .extend(validity_warnings(&ship, &speeds, with_vbm));
        let phases = match &motions {
            MotionSource::External(x) => x.phases,
            MotionSource::ClosedForm => [true; 3],
        };
        let vars = state_variables(&loc_names);
        let (mut missions, mission_keys) = missions(ctx)?;
        let (result_names, known) = formula_names(&mission_keys, &vars);
        let set = ctx.read_formulas(&known)?;
        let per_state = per_state_formulas(&set, &vars);
        let scope = Scope {
            sheet: &ctx.sheet_name("Criteria"),
            set: &set,
            result_names: &result_names,
            loc_names: &loc_names,
            points: &points,
            phases,
        };
        let criteria = read_criteria(ctx.list("Criteria"), &scope, &mut missions)?;
        unreported_formulas(&set, &per_state, &criteria, &mut ctx.notes);
        ctx.report_formulas(set.subset(|f| !per_state.contains(&f.name)));
        let operator = Operator::new(
            ctx.num(&key::OPERATOR_HALF_STANCE_M)?,
            ctx.num(&key::OPERATOR_CG_HEIGHT_M)?,
        )
        .map_err(|e| vec![Problem::sheet("Operability", e.to_string())])?;
        let shape = SpectrumShape::new(ctx.num(&key::GAMMA)?)
            .map_err(|e| vec![Problem::sheet("Operability", e.to_string()).with_key("gamma")])?;
        Ok(Input {
            case: OperabilityCase {
                ship,
                motions,
                shape,
                periods_are_tp,
                spreading: ctx.word(&key::SPREADING)?,
                include_gravity: ctx.switch(&key::INCLUDE_GRAVITY)?,
                operator,
                speeds: sp,
                headings: hd,
                hs: scatter.hs,
                periods: scatter.tz,
                p: scatter.p,
                locations: points,
                criteria: criteria.crits.clone(),
                missions,
            },
            set,
            criteria,
            vars,
            inputs: super::driver::sheets::input_quantities(&ctx.params, SHEETS),
            mission_keys,
            phases,
        })
    }

    fn compute(input: &Input, notes: &mut Notes) -> Result<Output, Vec<Problem>> {
        let case = &input.case;
        let formulas = Formulas {
            set: &input.set,
            functions: Functions::new(),
            targets: &input.criteria.targets,
            inputs: &input.inputs,
            vars: &input.vars,
            locations: &case.locations,
            phases: input.phases,
            lpp: case.ship.particulars().lpp,
            operator: case.operator,
            shape: case.shape,
            periods_are_tp: case.periods_are_tp,
        };
        let r = case.evaluate(&formulas).map_err(|e| {
            if e.quantity == crate::models::Quantity::Formula {
                vec![Problem::sheet("Formulas", e.message.clone())]
            } else {
                vec![Problem::general(format!("operability model: {e}"))]
            }
        })?;
        operability_notes(input, &r, notes);
        let grid = rao_grid();
        let headings = match case.motions {
            MotionSource::ClosedForm => rao_headings(&case.headings),
            // a table is given per heading: its own, as given
            MotionSource::External(_) => case
                .headings
                .iter()
                .map(|Share { value: h, .. }| *h)
                .collect(),
        };
        let mut raos = Vec::new();
        for Share { value: v, .. } in &case.speeds {
            for h in &headings {
                let r = case
                    .raos_used(*v, *h, &grid)
                    .map_err(|e| vec![Problem::general(format!("operability model: {e}"))])?;
                raos.push((*v, *h, r));
            }
        }
        Ok(Output {
            raos,
            block_coefficient: case.ship.particulars().block_coefficient,
            roll_period: case.ship.roll_period(),
            r,
        })
    }

    fn report_results(input: &Input, o: &Output) -> Report {
        Report {
            leading: mission_results(input, o),
            checks: checks(input, o),
            ..Report::default()
        }
    }

    fn report(input: &Input, o: &Output) -> Report {
        let case = &input.case;
        let leading = mission_results(input, o);
        let groups: Vec<String> = case
            .missions
            .iter()
            .map(|m| m.name.clone())
            .chain(["all".to_string()])
            .collect();
        let limiting = table(
            "limiting_hs",
            &limit_columns(),
            limit_rows(input, o, &groups),
        );
        let (mut polar, mut by_speed) = (Vec::new(), Vec::new());
        for (g, name) in groups.iter().enumerate() {
            for (
                v,
                Share {
                    value: speed,
                    probability: pv,
                },
            ) in case.speeds.iter().enumerate()
            {
                by_speed.push((name.as_str(), *speed, *pv, o.r.by_speed[g][v]));
                for (h, Share { value: heading, .. }) in case.headings.iter().enumerate() {
                    polar.push((name.as_str(), *speed, *heading, o.r.polar[g][v][h]));
                }
            }
        }
        let mirrored = case
            .headings
            .iter()
            .all(|Share { value: h, .. }| *h <= 180.0)
            && case.locations.iter().all(|p| p.y == 0.0);
        let pk = if case.periods_are_tp { "Tp" } else { "Tz" };
        let cap = 2.0 * case.hs.iter().copied().fold(0.0, f64::max);
        let limits_sheet = limiting_sheet(&limiting);
        let grid = grid_sheet(&groups, case, &o.r, pk, cap);
        Report {
            leading,
            parts: vec![
                Part::Sheet(chart_sheet(
                    &groups,
                    &required_levels(input),
                    &case.speeds,
                    &case.headings,
                    &o.r.polar,
                    mirrored,
                )),
                Part::Table(
                    table("operability_polar", &polar_columns(), polar),
                    Vec::new(),
                ),
                Part::Shown(limiting, limits_sheet),
                Part::Sheet(limiting_chart_sheet(&groups, case, &o.r, pk)),
                Part::Sheet(rao_chart_sheet(case, o)),
                Part::Table(rao_table(o), Vec::new()),
                Part::Sheet(grid),
                Part::Table(
                    table("operability_by_speed", &by_speed_columns(), by_speed),
                    Vec::new(),
                ),
                Part::Table(
                    table(
                        "criteria_list",
                        &criteria_columns(),
                        input.criteria.rows.iter().enumerate(),
                    ),
                    Vec::new(),
                ),
            ],
            condition_keys: &[key::GAMMA],
            condition_tables: &["Speeds", "Headings", "Scatter diag."],
            checks: checks(input, o),
            ..Report::default()
        }
    }
}

/// The result keys the criteria decide, and every name a formula may use: the input keys,
/// those results and the per-sea-state variables.
fn formula_names(
    mission_keys: &MissionKeys,
    vars: &HashMap<String, Var>,
) -> (Vec<String>, Vec<String>) {
    let result_names: Vec<String> = mission_keys
        .iter()
        .map(|(_, k)| format!("operability_{k}_pct"))
        .chain(RESULTS.iter().map(|r| r.key.to_string()))
        .collect();
    let mut known = super::driver::sheets::formula_variables(SHEETS, &[]);
    known.extend(result_names.iter().cloned());
    known.extend(vars.keys().cloned());
    known.sort();
    known.dedup();
    (result_names, known)
}

/// Warns about per-sea-state formulas that no criterion uses (they are not reported).
fn unreported_formulas(set: &FormulaSet, per_state: &[String], c: &Criteria, notes: &mut Notes) {
    for f in set.formulas() {
        if per_state.contains(&f.name)
            && !c.targets.iter().any(|(cl, _)| {
                cl.iter()
                    .any(|i| set.formulas().get(*i).is_some_and(|g| g.name == f.name))
            })
        {
            notes.warnings.push(format!("formula '{}' uses per-sea-state variables and is not a criterion (nor used by one): it is not reported", f.name));
        }
    }
}

/// The Log lines and warnings of the sweeps, the limits and the RAO coverage.
fn operability_notes(input: &Input, r: &Computed, notes: &mut Notes) {
    let case = &input.case;
    let pk = if case.periods_are_tp { "Tp" } else { "Tz" };
    notes.log.push(format!(
        "{} RAO sweeps ({} speeds × {} headings × {} {pk} columns with probability), largest Simpson grid {} points{}; one shared log-frequency lattice per speed and heading",
        r.sweeps, case.speeds.len(), case.headings.len(), r.columns.iter().filter(|c| **c).count(), r.grid.0,
        if r.grid.1 { "" } else { " (some sweeps did not converge to 0.1 %)" }
    ));
    let empty: Vec<String> = case
        .periods
        .iter()
        .zip(&r.columns)
        .filter(|(_, c)| !**c)
        .map(|(t, _)| format!("{t}"))
        .collect();
    if !empty.is_empty() {
        notes.log.push(format!(
            "{pk} columns without probability are not swept and have no limiting Hs: {} s",
            empty.join(", ")
        ));
    }
    if !r.grid.1 {
        notes
            .warnings
            .push("some sweeps did not converge to 0.1 % at 6401 points".into());
    }
    notes.log.push(format!(
        "limiting Hs: linear statistics by exact scaling, event rates and MSI by exact inversion, MII and formulas by bisection to 1e-6 m on [0, {}] m (2 × the largest Hs); above it unbounded",
        2.0 * case.hs.iter().copied().fold(0.0, f64::max)
    ));
    if case.periods_are_tp {
        notes.log.push(format!(
            "period columns are Tp; Tz = {:.6} Tp for γ = {} (exact ratio)",
            case.shape.tz_over_tp(),
            case.shape.gamma()
        ));
    }
    if r.coverage.below {
        notes.warnings.push("some integration frequencies lie below the first row of the RAO table: the first row was held there".into());
    }
    if r.coverage.above {
        notes.warnings.push("some integration frequencies lie above the last row of the RAO table: the RAOs were set to 0 there".into());
    }
    if let Some((ci, v, h, t)) = r.calm_failures.first().copied() {
        notes.warnings.push(format!(
            "{} cells where a formula criterion is false already at Hs = 1e-6 m (limiting Hs 0), e.g. '{}' at {} kn, {}°, period {} s",
            r.calm_failures.len(), input.criteria.rows[ci].label(), case.speeds[v].value, case.headings[h].value, case.periods[t]
        ));
    }
}

/// Per mission, then for all missions together, the highest required operability of its
/// criteria, %: the level drawn on its radar chart.
fn required_levels(input: &Input) -> Vec<f64> {
    let highest = |criteria: &mut dyn Iterator<Item = usize>| {
        criteria
            .filter_map(|ci| input.criteria.rows.get(ci))
            .map(|row| 100.0 * row.required)
            .fold(f64::NAN, f64::max)
    };
    input
        .case
        .missions
        .iter()
        .map(|m| highest(&mut m.criteria.iter().copied()))
        .chain([highest(&mut (0..input.criteria.rows.len()))])
        .collect()
}

#[cfg(test)]
#[path = "../tests/operability.rs"]
mod tests;
