//! The ship parameters shared by the kinds (docs/WORKBOOKS.md §0) and their resolution into a
//! validated [`Ship`].

use super::keys::*;
use crate::kinds::driver::sheet_spec::{
    col, Column, Example as X, Origin, Override, Param, Params, Row, Ty, Val, ANY, POS,
};
use crate::models::cfe::{
    block_coefficient_from_displacement, RollModel, Ship, ShipParticulars, SmithFactor,
};
use crate::models::Quantity;
use crate::models::Share;
use crate::workbook::Problem;

/// The ship rows, with example values of the SuperSeaCat-3-like fast ferry.
#[rustfmt::skip]
pub const SHIP_ROWS: &[Row] = &[
    Row::Section("Ship (fast monohull ferry, SuperSeaCat Three-like)"),
    LPP_M.example(X::Num(88.0), "assumed (length overall about 100 m)").row(),
    BREADTH_M.example(X::Num(17.1), "published").row(),
    DRAUGHT_M.example(X::Num(2.7), "published (about)").row(),
    DISPLACEMENT_T.example(X::Empty, "give this or block_coefficient").row(),
    BLOCK_COEFFICIENT.example(X::Num(0.40), "assumed").row(),
    WATERPLANE_COEFFICIENT.example(X::Num(0.72), "assumed; in [C_B, 1]").row(),
    GM_M.example(X::Num(2.0), "assumed").row(),
    KG_M.example(X::Num(6.0), "assumed").row(),
    LCG_M.example(X::Empty, "heave is reported at the CG; point motions do not depend on it").row(),
    ROLL_PERIOD_S.example(X::Num(0.0), "IMO: T_N = 2 C B0/√GM").row(),
    ROLL_GYRADIUS_M.example(X::Empty, "instead of roll_period_s: T_N = 2π k_xx/√(g GM)").row(),
    ROLL_SPLIT.example(X::Num(0.4), "[E] default 0.4; must be < C_WP").row(),
    ACTIVE_STABILISATION.example(X::Switch(false), "selects the _on or _off values below").row(),
    ROLL_ADDED_DAMPING_OFF.example(X::Num(1.0), "S@S calibration for a fast monohull (full roll model)").row(),
    ROLL_ADDED_DAMPING_ON.example(X::Num(2.0), "S@S calibration").row(),
    PITCH_DAMPING_OFF.example(X::Num(0.0), "S@S value").row(),
    PITCH_DAMPING_ON.example(X::Num(0.5), "S@S value").row(),
    SMITH_FACTOR.example(X::Text("full"), "full: exp(−kT); effective: exp(−k|cos μ|T)").row(),
    ROLL_MODEL.example(X::Text("full"), "full: S@S closed form; slope: effective wave slope (other hulls, μ_r ≈ 0.1)").row(),
    EFFECTIVE_WAVE_SLOPE.example(X::Empty, "IMO weather-criterion coefficient").row(),
    INCLUDE_GRAVITY.example(X::Switch(false), "no matches the replaced workbooks; MII and LFE always include it").row(),
    SPREADING.example(X::Text("long-crested"), "cos2: (2/π) cos² θ over ±90°").row(),
];

/// Resolves C_B, C_WP and the stabilisation switch into a validated ship; returns warnings.
///
/// # Errors
/// Inconsistent or out-of-range particulars, located at their cells.
pub fn resolve(
    params: &mut Params,
    sheet: &str,
    overrides: &[Override],
) -> Result<(Ship, Vec<String>), Vec<Problem>> {
    let mut warnings = Vec::new();
    let num = |params: &Params, k: &Param| params.need(k, sheet).map_err(|p| vec![p]);
    let (l, b, t) = (
        num(params, &LPP_M)?,
        num(params, &BREADTH_M)?,
        num(params, &DRAUGHT_M)?,
    );
    let cb = block_coefficient(params, sheet, overrides)?;
    if params.num(&WATERPLANE_COEFFICIENT).is_none() {
        let cwp = (1.0 + 2.0 * cb) / 3.0;
        params.set(&WATERPLANE_COEFFICIENT, Val::Num(cwp), Origin::Default);
        warnings.push(format!(
            "waterplane_coefficient not given: C_WP = (1 + 2 C_B)/3 = {cwp:.4} used"
        ));
    }
    let stab = params.switch(&ACTIVE_STABILISATION).unwrap_or(false);
    let (mu_key, cp_key) = if stab {
        (&ROLL_ADDED_DAMPING_ON, &PITCH_DAMPING_ON)
    } else {
        (&ROLL_ADDED_DAMPING_OFF, &PITCH_DAMPING_OFF)
    };
    let particulars = ShipParticulars {
        lpp: l,
        breadth: b,
        draught: t,
        block_coefficient: cb,
        waterplane_coefficient: num(params, &WATERPLANE_COEFFICIENT)?,
        gm: num(params, &GM_M)?,
        kg: num(params, &KG_M)?,
        roll_period: roll_period(params, &mut warnings)?,
        roll_split: num(params, &ROLL_SPLIT)?,
        roll_added_damping: num(params, mu_key)?,
        pitch_damping: num(params, cp_key)?,
        smith_factor: params.typed(&SMITH_FACTOR).unwrap_or(SmithFactor::Full),
        roll_model: params.typed(&ROLL_MODEL).unwrap_or(RollModel::Full),
        effective_wave_slope: params.num(&EFFECTIVE_WAVE_SLOPE),
        lcg: params.num(&LCG_M),
    };
    let ship = Ship::new(particulars).map_err(|e| {
        let key = match e.quantity {
            Quantity::RollAddedDamping => mu_key.key,
            Quantity::PitchDamping => cp_key.key,
            q => key_of(q),
        };
        vec![params.located_key(key, sheet, format!("'{key}' {}", e.message))]
    })?;
    warnings.extend(ship.warnings());
    Ok((ship, warnings))
}

/// The natural roll period: `roll_period_s` when given (> 0), else from the roll radius of
/// gyration when given, T_N = 2π k_xx/√(g GM) [S], else 0 (the IMO estimate).
fn roll_period(params: &Params, warnings: &mut Vec<String>) -> Result<f64, Vec<Problem>> {
    let given = params.num(&ROLL_PERIOD_S).filter(|t| *t > 0.0);
    match (given, params.num(&ROLL_GYRADIUS_M)) {
        (Some(t), Some(k)) => {
            warnings.push(format!("both roll_period_s ({t} s) and roll_gyradius_m ({k} m) are given: roll_period_s is used"));
            Ok(t)
        }
        (Some(t), None) => Ok(t),
        (None, Some(k)) => {
            let gm = params.need(&GM_M, "").map_err(|p| vec![p])?;
            Ok(crate::models::cfe::roll_period_from_gyradius(k, gm))
        }
        (None, None) => Ok(0.0),
    }
}

/// C_B from `block_coefficient` or `displacement_t` (exactly one required; both must agree
/// within 2 %, then the displacement is used); the value used is stored as
/// `block_coefficient`.
///
/// # Errors
/// Neither given, both given and inconsistent, or a displacement giving C_B outside (0, 1].
pub fn block_coefficient(
    params: &mut Params,
    sheet: &str,
    overrides: &[Override],
) -> Result<f64, Vec<Problem>> {
    // With displacement_t given, C_B follows a variant's changed length, breadth or draught.
    if !overrides.is_empty()
        && params.get(&DISPLACEMENT_T).is_some()
        && !overrides.iter().any(|o| o.key == BLOCK_COEFFICIENT.key)
    {
        params.remove(&BLOCK_COEFFICIENT);
    }
    let at = |params: &Params, key: &Param, msg: String| params.located(key, sheet, msg);
    let num = |params: &Params, k: &Param| params.need(k, sheet).map_err(|p| vec![p]);
    let (l, b, t) = (
        num(params, &LPP_M)?,
        num(params, &BREADTH_M)?,
        num(params, &DRAUGHT_M)?,
    );
    let cb = match (params.num(&DISPLACEMENT_T), params.num(&BLOCK_COEFFICIENT)) {
        (None, None) => {
            return Err(vec![Problem::sheet(
                sheet,
                "give displacement_t or block_coefficient (exactly one is required)",
            )
            .with_key(BLOCK_COEFFICIENT.key)])
        }
        (Some(d), given) => {
            let cb = block_coefficient_from_displacement(d, l, b, t);
            if let Some(g) = given {
                if (cb - g).abs() > 0.02 * g {
                    let where_d = params
                        .cell(&DISPLACEMENT_T)
                        .map(|(s, r)| format!(" at {s}!{}", crate::workbook::address(r, 2)))
                        .unwrap_or_default();
                    return Err(vec![at(
                        params,
                        &BLOCK_COEFFICIENT,
                        format!(
                            "block_coefficient {g} and displacement_t {d}{where_d} (C_B = {cb:.4}) differ by more than 2 %; give one of them"
                        ),
                    )]);
                }
            }
            // a box's own displacement gives C_B = 1 up to rounding: kept as 1
            let cb = if cb > 1.0 && cb <= 1.0 + 1e-9 {
                1.0
            } else {
                cb
            };
            if !(cb > 0.0 && cb <= 1.0) {
                return Err(vec![at(
                    params,
                    &DISPLACEMENT_T,
                    format!("displacement_t {d} gives C_B = {cb:.4}, outside (0, 1]"),
                )]);
            }
            params.set(&BLOCK_COEFFICIENT, Val::Num(cb), Origin::Default);
            cb
        }
        (None, Some(g)) => g,
    };
    Ok(cb)
}

/// The ship a template describes: the template values of `rows` read as the reader would
/// (with the literal defaults of `sheets` applied), resolved like a workbook's `sheet`.
///
/// # Errors
/// A template value the ship model refuses (not the case for a committed template).
pub fn template_ship(
    rows: &[Row],
    sheets: &[crate::kinds::driver::sheet_spec::SheetSpec],
    sheet: &str,
) -> Result<Ship, Vec<Problem>> {
    let mut params = Params::default();
    for row in rows {
        if let Row::Param(p) = row {
            let v = match p.example {
                X::Num(x) => Some(Val::Num(x)),
                X::Switch(b) => Some(Val::Bool(b)),
                X::Text(t) => match p.ty {
                    Ty::Word(words) => words.iter().find(|w| **w == t).map(|w| Val::Word(w)),
                    _ => Some(Val::Text(t.to_string())),
                },
                X::Empty => None,
            };
            if let Some(v) = v {
                params.set(p, v, Origin::Default);
            }
        }
    }
    crate::kinds::driver::sheet_spec::apply_defaults(&mut params, sheets);
    resolve(&mut params, sheet, &[]).map(|(ship, _)| ship)
}

/// The columns of a `Locations` list of points (x from AP, y to port, z from the baseline),
/// with the local draught and freeboard used by slamming, emergence and deck wetness.
#[rustfmt::skip]
pub const POINT_COLUMNS: &[Column] = &[point::NAME, point::X_M, point::Y_M, point::Z_M, point::LOCAL_DRAUGHT_M, point::FREEBOARD_M];

/// The columns of [`POINT_COLUMNS`], each declared once.
#[rustfmt::skip]
pub mod point {
    use super::*;
    pub const NAME: Column = col("name", Ty::Name, true, "");
    pub const X_M: Column = col("x_m", ANY, true, "m from AP").plausible(-1000.0, 1000.0);
    pub const Y_M: Column = col("y_m", ANY, true, "m, positive to port").plausible(-1000.0, 1000.0);
    pub const Z_M: Column = col("z_m", ANY, true, "m from baseline").plausible(-1000.0, 1000.0);
    pub const LOCAL_DRAUGHT_M: Column = col("local_draught_m", POS, false, "m at the point's x (slamming, emergence); default draught_m");
    pub const FREEBOARD_M: Column = col("freeboard_m", POS, false, "m at the point's x (deck wetness); blank = no deck wetness");
}

/// The factors (x, y, z) by which a variant with `locations_scale = yes` moves the locations
/// with the ship: its Lpp, breadth and draught over those of the base case; (1, 1, 1)
/// otherwise (x from the AP, y from the centreline, z from the baseline scale as the ship).
pub fn location_scale(ctx: &crate::kinds::driver::ReadCtx<'_>) -> [f64; 3] {
    if !ctx.variant_switch(&crate::kinds::driver::sheet_spec::LOCATIONS_SCALE) {
        return [1.0; 3];
    }
    let ratio = |k: &Param| match (ctx.params.num(k), ctx.base_num(k)) {
        (Some(v), Some(b)) if b > 0.0 => v / b,
        _ => 1.0,
    };
    [ratio(&LPP_M), ratio(&BREADTH_M), ratio(&DRAUGHT_M)]
}

/// A warning when a location lies outside the hull envelope: x outside [0, Lpp], |y| above
/// B/2, or z below the keel.
pub fn outside_hull(name: &str, (x, y, z): (f64, f64, f64), ship: &Ship) -> Option<String> {
    let p = ship.particulars();
    let outside = !(0.0..=p.lpp).contains(&x) || y.abs() > p.breadth / 2.0 || z < 0.0;
    outside.then(|| {
        format!(
            "location '{name}' (x {x} m, y {y} m, z {z} m) lies outside the hull (x in [0, {}] m, |y| ≤ {} m, z ≥ 0); check its coordinates, or let a variant move it with locations_scale = yes",
            p.lpp,
            p.breadth / 2.0
        )
    })
}

/// The validity warnings of the closed-form models for `ship` at the largest of `speeds_kn`
/// (docs/models/validity.md): hull proportions, Froude number, and the VBM's C_B when
/// `with_vbm`.
pub fn validity_warnings(ship: &Ship, speeds_kn: &[f64], with_vbm: bool) -> Vec<String> {
    use crate::models::validity;
    let p = ship.particulars();
    let mut out =
        validity::hull_warnings(p.lpp, p.breadth, p.draught, p.block_coefficient, with_vbm);
    if let Some(v) = speeds_kn.iter().copied().reduce(f64::max) {
        out.extend(validity::speed_warning(
            ship.froude_number(v * crate::models::KNOT),
            v,
        ));
    }
    out
}

/// The ship of a kind's signature sheet `sheet`: resolved (C_B, C_WP, the stabilisation
/// switch, a variant's overrides) and validated; its warnings and `Log` lines go to the notes.
///
/// # Errors
/// Inconsistent or out-of-range particulars, located at their cells.
pub fn read_ship(
    ctx: &mut crate::kinds::driver::ReadCtx<'_>,
    sheet: &str,
) -> Result<Ship, Vec<Problem>> {
    let (ship, warnings) = resolve(&mut ctx.params, sheet, ctx.overrides)?;
    ctx.notes.warnings.extend(warnings);
    ctx.notes.log.extend(ship_log(&ctx.params, &ship));
    Ok(ship)
}

/// The `Log` lines every kind with a ship writes: the \[E\] default roll split, the validity of
/// the roll model in use, and the IMO estimate of the roll period when it was used.
pub fn ship_log(params: &Params, ship: &Ship) -> Vec<String> {
    let mut log = Vec::new();
    if params.origin(&ROLL_SPLIT) == Some(&Origin::Default) {
        log.push("[E] roll_split δ = 0.4 (the default of the two-part roll hull) is an engineering substitute (docs/models/cfe.md §3)".into());
    }
    match ship.particulars().roll_model {
        RollModel::Full => log.push(
            "roll model full (S@S closed form): against a 3-D panel method it over-predicts beam-sea RMS roll 4.1–4.9× for a frigate-like hull and 3.5–9× for a box barge; the S@S calibration μ_r = 1 (2 stabilised) compensates for a fast monohull — use roll_model = slope for other hulls".into(),
        ),
        RollModel::Slope => log.push(format!(
            "roll model slope: effective wave slope r_e = {:.4}; within 5–13 % of a panel method for a frigate-like hull, 1.9–3.4× for a box barge",
            ship.effective_wave_slope()
        )),
    }
    if ship.roll_period_estimated() {
        log.push(format!(
            "roll period from the IMO estimate: T_N = {:.4} s",
            ship.roll_period()
        ));
    }
    log
}

const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The ship rows with another example ship: the section title replaced and, for every
/// `(key, example, note)` given, that key's row the `Param` given (the kind's declaration of
/// the shared key: it may make a required key optional, or required unless a hull is given,
/// and say when it is needed) with that template value and note. `N` must be
/// `SHIP_ROWS.len()`.
pub const fn ship_rows_for<const N: usize>(
    title: &'static str,
    examples: &'static [(Param, X, &'static str)],
) -> [Row; N] {
    let mut out = [Row::Section(""); N];
    let mut i = 0;
    while i < N {
        out[i] = match SHIP_ROWS[i] {
            Row::Section(_) => Row::Section(title),
            Row::Param(mut p) => {
                let mut j = 0;
                while j < examples.len() {
                    if same(examples[j].0.key, p.key) {
                        // the whole declaration, so that no property of it is dropped
                        p = Param {
                            example: examples[j].1,
                            note: examples[j].2,
                            ..examples[j].0
                        };
                    }
                    j += 1;
                }
                Row::Param(p)
            }
        };
        i += 1;
    }
    out
}

/// The ship rows of [`ship_rows_for`] without the keys `except` (a kind whose models do not
/// use them).
///
/// # Panics
/// When `N` is not `SHIP_ROWS.len() − except.len()` — at compile time, where it builds a
/// constant.
pub const fn ship_rows_except<const N: usize>(
    title: &'static str,
    examples: &'static [(Param, X, &'static str)],
    except: &'static [Param],
) -> [Row; N] {
    const ALL: usize = SHIP_ROWS.len();
    let all: [Row; ALL] = ship_rows_for(title, examples);
    let mut out = [Row::Section(""); N];
    let (mut i, mut n) = (0, 0);
    while i < ALL {
        let skip = match all[i] {
            Row::Param(p) => {
                let mut j = 0;
                let mut found = false;
                while j < except.len() {
                    if same(except[j].key, p.key) {
                        found = true;
                    }
                    j += 1;
                }
                found
            }
            Row::Section(_) => false,
        };
        if !skip {
            assert!(n < N, "ship_rows_except: N is too small");
            out[n] = all[i];
            n += 1;
        }
        i += 1;
    }
    assert!(
        n == N,
        "ship_rows_except: N must be SHIP_ROWS.len() − except.len()"
    );
    out
}

/// The wave frequencies of the `rao_used` tables: 0.2 to 2.0 rad/s in steps of 0.05 (37
/// points; wave periods 3.1 to 31 s), where the motions of a ship of 50 m and more respond
/// (a resonance is some 0.1 rad/s wide, so two to three points cover it).
pub fn rao_grid() -> Vec<f64> {
    (0..37).map(|i| 0.2 + 0.05 * f64::from(i)).collect()
}

/// The headings of a closed-form `rao_used` table: each heading of the distribution once, in
/// order, a heading above 180° as its mirror image 360° − μ (a symmetric hull has the same
/// RAO amplitudes at midship there; only the sign of roll changes).
pub fn rao_headings(headings: &[Share]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for s in headings {
        let h = if s.value > 180.0 {
            360.0 - s.value
        } else {
            s.value
        };
        if !out.contains(&h) {
            out.push(h);
        }
    }
    out.sort_by(f64::total_cmp);
    out
}
