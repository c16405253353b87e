//! Kind `long-term-vbm`: long-term distribution of the midship vertical wave bending moment
//! over an operational profile and a scatter diagram (spec/sheets.md §2, spec/risk.md §1).

use super::scatter::normalise_matrix;
use super::schema::{
    self, Bound, Column, Content, Default as D, Example as X, List, MatrixSpec, Record, Row,
    SheetSpec, Ty,
};
use super::ship::{block_coefficient, p};
use super::take;
use super::variants::Override;
use super::{
    append_formulas, log_sheet, read_formulas, results_sheet, table_sheet, Kind, KindInfo,
    ResultKey, RunOutput, TCell, Table,
};
use crate::models::cfe::{RollModel, Ship, ShipParticulars, SmithFactor};
use crate::models::long_term::{
    hog_sag_epsilon, iacs_rule_moments, level_with_slope, vbm_unit_moments_many, Component,
    Mixture, Weibull,
};
use crate::models::short_term::Spreading;
use crate::models::waves::{peak, Moments, SpectrumShape};
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{ChartKind, ChartOut};
use crate::workbook::{Book, Problem};

/// The kind.
pub struct LongTermVbm;

const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
const NONNEG: Ty = Ty::Number(Bound::Incl(0.0), Bound::Open);
const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

const ROWS: &[Row] = &[
    Row::Section("Ship (S175-like container ship)"),
    p(
        "lpp_m",
        "length between perpendiculars Lpp",
        "m",
        POS,
        D::Required,
        X::Num(175.0),
        "S175",
    ),
    p(
        "breadth_m",
        "moulded waterline breadth B0",
        "m",
        POS,
        D::Required,
        X::Num(25.4),
        "S175",
    ),
    p(
        "draught_m",
        "draught T",
        "m",
        POS,
        D::Required,
        X::Num(9.5),
        "S175",
    ),
    p(
        "displacement_t",
        "displacement Δ (C_B = Δ / (1.025 Lpp B0 T))",
        "t",
        POS,
        D::Computed("from block_coefficient"),
        X::Empty,
        "give this or block_coefficient",
    ),
    p(
        "block_coefficient",
        "block coefficient C_B",
        "—",
        Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)),
        D::Computed("from displacement_t"),
        X::Num(0.572),
        "S175",
    ),
    p(
        "smith_factor",
        "Smith correction factor κ",
        "full|effective",
        Ty::Word(&["full", "effective"]),
        D::Word("full"),
        X::Text("full"),
        "",
    ),
    p(
        "spreading",
        "wave spreading",
        "long-crested|cos2",
        Ty::Word(&["long-crested", "cos2"]),
        D::Word("long-crested"),
        X::Text("long-crested"),
        "",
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
    Row::Section("Operation"),
    p(
        "operational_years",
        "operational time",
        "years",
        POS,
        D::Num(20.0),
        X::Num(20.0),
        "",
    ),
    p(
        "weather_routing_factor",
        "weather-routing factor w on every linear moment (1 = none)",
        "—",
        Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)),
        D::Num(1.0),
        X::Num(1.0),
        "",
    ),
    Row::Section("Non-linear and whipping effects [E]"),
    p(
        "bow_flare_coefficient",
        "bow-flare increase of the sag/hog ratio",
        "—",
        NONNEG,
        D::Num(0.0),
        X::Num(0.0),
        "[E] 0 = IACS rule ratio",
    ),
    p(
        "whipping_peak_fraction",
        "fraction of peaks with whipping r_w",
        "—",
        Ty::Number(Bound::Incl(0.0), Bound::Incl(1.0)),
        D::Num(0.0),
        X::Num(0.1),
        "[E] assumed",
    ),
    p(
        "whipping_std_ratio",
        "whipping σ ÷ wave σ of the same condition s_w",
        "—",
        NONNEG,
        D::Num(0.0),
        X::Num(0.5),
        "[E] assumed",
    ),
    Row::Section("Check sea state and reference moment"),
    p(
        "check_hs_m",
        "check sea state Hs",
        "m",
        POS,
        D::Required,
        X::Num(8.5),
        "",
    ),
    p(
        "check_tz_s",
        "check sea state Tz",
        "s",
        POS,
        D::Required,
        X::Num(9.5),
        "",
    ),
    p(
        "check_speed_kn",
        "check speed",
        "kn",
        NONNEG,
        D::Required,
        X::Num(10.0),
        "",
    ),
    p(
        "peak_vbm_mnm",
        "reference moment 'Peak' for Q and P_max",
        "MN·m",
        POS,
        D::Computed("the IACS hogging moment; required when Lpp < 90 m"),
        X::Empty,
        "",
    ),
];

const PROFILE: List = List {
    columns: &[
        Column {
            key: "hs_from_m",
            ty: NONNEG,
            required: true,
            unit: "m, band lower limit (included)",
        },
        Column {
            key: "hs_to_m",
            ty: POS,
            required: true,
            unit: "m, band upper limit (excluded; the last band includes it)",
        },
        Column {
            key: "speed_kn",
            ty: NONNEG,
            required: true,
            unit: "kn",
        },
        Column {
            key: "heading_deg",
            ty: ANY,
            required: true,
            unit: "deg (0 following, 180 head; the VBM is symmetric)",
        },
        Column {
            key: "probability",
            ty: ANY,
            required: true,
            unit: "probability in the band",
        },
    ],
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
                    bands[b].2[s] * 0.2,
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

const PROFILE_EXAMPLES: [&[X]; 60] = {
    let mut out: [&[X]; 60] = [&[]; 60];
    let mut i = 0;
    while i < 60 {
        out[i] = &PROFILE_ROWS[i];
        i += 1;
    }
    out
};

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Long term VBM",
        required: true,
        guidance: &[
            "seakeep long-term vertical wave bending moment amidships (S@S long-term loading workbook)",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas. VBM values are positive magnitudes in MN·m.",
            schema::COLOUR_GUIDE,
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
    schema::FORMULAS_SHEET,
];

const RESULT_KEYS: &[ResultKey] = result_keys![
    "n_peaks", "expected number of VBM peaks in the operational time", "—";
    "q_individual_at_peak", "probability that an individual peak exceeds Peak, Q(Peak)", "—";
    "q_weibull_at_peak", "Weibull fit at Peak", "—";
    "p_max_at_peak", "probability that the largest peak exceeds Peak, P_max(Peak)", "—";
    "vbm_most_probable_max_mnm", "most probable largest linear VBM in the operational time", "MN·m";
    "vbm_1e8_mnm", "linear VBM at Q = 1e-8", "MN·m";
    "weibull_scale_mnm", "Weibull scale M_c", "MN·m";
    "weibull_shape", "Weibull shape h", "—";
    "weibull_residual", "RMS error of the Weibull fit in ln(−ln Q)", "—";
    "vbm_sag_mnm", "most probable largest sagging moment (non-linear [E])", "MN·m";
    "vbm_hog_mnm", "most probable largest hogging moment (non-linear [E])", "MN·m";
    "vbm_whipping_mnm", "most probable largest VBM with whipping [E]", "MN·m";
    "rule_hog_mnm", "IACS UR S11 hogging wave moment", "MN·m";
    "rule_sag_mnm", "IACS UR S11 sagging wave moment (magnitude)", "MN·m";
    "check_sigma_head_mnm", "check sea state: RMS VBM in head seas", "MN·m";
    "check_sigma_following_mnm", "check sea state: RMS VBM in following seas", "MN·m";
    "check_max_3h_head_mnm", "check sea state: most probable 3-hour maximum in head seas", "MN·m";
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
    })
}

struct Band {
    from: f64,
    to: f64,
    rows: Vec<(f64, f64, f64)>,
}

/// Groups the profile into bands, checks overlaps and coverage, normalises each band.
fn bands(
    records: &[Record],
    hs: &[f64],
    row_has_p: &[bool],
    warnings: &mut Vec<String>,
) -> Result<Vec<Band>, Vec<Problem>> {
    let sheet = "Operational profile";
    let mut problems = Vec::new();
    let mut out: Vec<(Band, u32)> = Vec::new();
    for r in records {
        let (from, to) = (
            r.num("hs_from_m").unwrap_or(f64::NAN),
            r.num("hs_to_m").unwrap_or(f64::NAN),
        );
        let pr = r.num("probability").unwrap_or(f64::NAN);
        if to.is_nan() || from.is_nan() || to <= from {
            problems.push(Problem::cell(
                sheet,
                r.row,
                1,
                format!("hs_to_m {to} must be above hs_from_m {from}"),
            ));
            continue;
        }
        if pr.is_nan() || pr < 0.0 {
            problems.push(Problem::cell(
                sheet,
                r.row,
                4,
                format!("a probability must be ≥ 0, found {pr}"),
            ));
            continue;
        }
        let entry = (
            r.num("speed_kn").unwrap_or(0.0),
            r.num("heading_deg").unwrap_or(0.0).rem_euclid(360.0),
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
                sheet,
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
    if !problems.is_empty() {
        return Err(problems);
    }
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
        return Err(vec![Problem::sheet(sheet, format!("no band covers the scatter rows Hs = {} m (bands must cover every Hs row with probability)", uncovered.join(", ")))]);
    }
    let mut bands = Vec::new();
    for (mut b, row) in out {
        let total: f64 = b.rows.iter().map(|r| r.2).sum();
        if total.is_nan() || total <= 0.0 {
            return Err(vec![Problem::cell(
                sheet,
                row,
                4,
                format!("the band {}–{} m has only zero probabilities", b.from, b.to),
            )]);
        }
        if (total - 1.0).abs() > 1e-9 {
            warnings.push(format!(
                "{sheet}: the band {}–{} m summed to {}; normalised to 1",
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

/// The static facts of the kind.
const INFO: KindInfo = KindInfo {
    name: "long-term-vbm",
    signature: "Long term VBM",
    description: "long-term vertical wave bending moment amidships (S@S long-term loading)",
    sheets: SHEETS,
    result_keys: RESULT_KEYS,
    models: &[
        "wave-spectrum",
        "encounter-frequency",
        "spectral-moments",
        "cfe-vbm",
        "short-term-peaks",
        "long-term-vbm",
        "hog-sag-e",
        "whipping-e",
        "iacs-s11",
    ],
};

impl Kind for LongTermVbm {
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
        let profile = take(schema::read_list(book, &SHEETS[1]), p);
        let matrix = take(schema::read_required_matrix(book, &SHEETS[2]), p);
        let variables = super::formula_variables(SHEETS, RESULT_KEYS);
        let formulas = take(read_formulas(book, &variables), p);
        let (Some(mut params), Some(profile), Some(matrix), Some((formula_rows, formulas))) =
            (params, profile, matrix, formulas)
        else {
            return Err(problems);
        };
        schema::apply_defaults(&mut params, SHEETS);
        let cb = block_coefficient(&mut params, "Long term VBM")?;
        let num = |k: &str| params.num(k).unwrap_or(f64::NAN);
        let (l, b0, t) = (num("lpp_m"), num("breadth_m"), num("draught_m"));
        let smith = if params.word("smith_factor") == Some("effective") {
            SmithFactor::Effective
        } else {
            SmithFactor::Full
        };
        let ship = vbm_ship(l, b0, t, cb, smith)
            .map_err(|e| vec![Problem::sheet("Long term VBM", e.to_string())])?;
        let spreading = if params.word("spreading") == Some("cos2") {
            Spreading::Cos2
        } else {
            Spreading::LongCrested
        };
        let shape = SpectrumShape::new(num("gamma"))
            .map_err(|e| vec![Problem::sheet("Long term VBM", e.to_string()).with_key("gamma")])?;
        let mut warnings = Vec::new();
        let mut log = Vec::new();
        let (scatter, w) = normalise_matrix(&matrix, "Scatter diag.")?;
        warnings.extend(w);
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
        let bands = bands(&profile, &scatter.hs, &row_has_p, &mut warnings)?;
        let rule = iacs_rule_moments(l, b0, cb);
        let peak_vbm = match (params.num("peak_vbm_mnm"), rule) {
            (Some(p), _) => p * 1e6,
            (None, Some((hog, _))) => hog * 1e3,
            (None, None) => {
                return Err(vec![Problem::sheet("Long term VBM", format!("peak_vbm_mnm is required when the IACS rule moments do not apply (Lpp = {l} m is outside 90–500 m)")).with_key("peak_vbm_mnm")])
            }
        };

        // Unit-Hs sweeps: every (speed, heading) of the profile and the check speed at 0°,
        // 180° and every profile heading, for every Tz column and the check Tz.
        let mut pairs: Vec<(f64, f64)> = Vec::new();
        for b in &bands {
            for r in &b.rows {
                if !pairs.contains(&(r.0, r.1)) {
                    pairs.push((r.0, r.1));
                }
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
            for tz in &scatter.tz {
                triples.push((*v, *h, *tz));
            }
        }
        let check_speed = num("check_speed_kn");
        let check_tz = num("check_tz_s");
        for h in &check_headings {
            triples.push((check_speed, *h, check_tz));
        }
        let unit = vbm_unit_moments_many(&ship, &triples, shape, spreading)
            .map_err(|e| vec![Problem::general(format!("long-term model: {e}"))])?;
        let n_grid = unit.iter().map(|u| u.1).max().unwrap_or(0);
        if unit.iter().any(|u| !u.2) {
            warnings.push("some VBM sweeps did not converge to 0.1 % at 6401 points".into());
        }
        let index: std::collections::HashMap<(u64, u64, u64), usize> = triples
            .iter()
            .enumerate()
            .map(|(i, (v, h, t))| ((v.to_bits(), h.to_bits(), t.to_bits()), i))
            .collect();
        let find = |v: f64, h: f64, tz: f64| -> Moments {
            index
                .get(&(v.to_bits(), h.to_bits(), tz.to_bits()))
                .map_or(Moments::default(), |i| unit[*i].0)
        };

        let w = num("weather_routing_factor");
        let last_to = bands.last().map_or(f64::NAN, |b| b.to);
        let mut comps = Vec::new();
        for (k, hs) in scatter.hs.iter().enumerate() {
            let Some(band) = bands
                .iter()
                .find(|b| *hs >= b.from && (*hs < b.to || (b.to == last_to && *hs <= b.to)))
            else {
                continue;
            };
            for (j, tz) in scatter.tz.iter().enumerate() {
                let pc = scatter.p[k][j];
                if pc == 0.0 {
                    continue;
                }
                for (v, h, pb) in &band.rows {
                    let m = find(*v, *h, *tz);
                    comps.push(Component {
                        p: pc * pb,
                        sigma: w * hs * m.sigma(),
                        nu: m.nu0(),
                        cell: (k, j),
                    });
                }
            }
        }
        let mix = Mixture::new(comps)
            .map_err(|e| vec![Problem::sheet("Operational profile", e.message)])?;
        let years = num("operational_years");
        let n = mix.peaks(years);
        let scale = mix.sigma_max();
        let err =
            |e: crate::models::ModelError| vec![Problem::general(format!("long-term model: {e}"))];
        let m_mp = level_with_slope(|m| mix.q_slope(m), 1.0 / n, scale).map_err(err)?;
        let m_1e8 = level_with_slope(|m| mix.q_slope(m), 1e-8, scale).map_err(err)?;
        let weib = Weibull::fit(|m| mix.q_slope(m), scale).map_err(err)?;
        let eps = hog_sag_epsilon(cb, num("bow_flare_coefficient"));
        let (rw, sw) = (num("whipping_peak_fraction"), num("whipping_std_ratio"));
        let whip = |m: f64| {
            if rw == 0.0 {
                return mix.q_slope(m);
            }
            let (q1, d1) = mix.q_slope(m);
            let (q2, d2) = mix.q_slope_scaled(m, (1.0 + sw * sw).sqrt());
            ((1.0 - rw) * q1 + rw * q2, (1.0 - rw) * d1 + rw * d2)
        };
        let m_whip = level_with_slope(whip, 1.0 / n, scale).map_err(err)?;
        let q_peak = mix.q(peak_vbm);
        let check = |h: f64| find(check_speed, h, check_tz).scaled(num("check_hs_m").powi(2));
        let max3h = |m: &Moments| peak(m.sigma(), 10_800.0 / check_tz).most_probable;
        let values: Vec<Option<f64>> = vec![
            Some(n),
            Some(q_peak),
            Some(weib.q(peak_vbm)),
            Some(1.0 - (-n * q_peak).exp()),
            Some(m_mp / 1e6),
            Some(m_1e8 / 1e6),
            Some(weib.scale / 1e6),
            Some(weib.shape),
            Some(weib.residual),
            Some(m_mp * (1.0 + eps) / 1e6),
            Some(m_mp * (1.0 - eps) / 1e6),
            Some(m_whip / 1e6),
            rule.map(|r| r.0 / 1e3),
            rule.map(|r| r.1 / 1e3),
            Some(check(180.0).sigma() / 1e6),
            Some(check(0.0).sigma() / 1e6),
            Some(max3h(&check(180.0)) / 1e6),
        ];
        let mut results = super::result_entries(RESULT_KEYS, values);
        for r in results.iter_mut().filter(|r| r.value.is_none()) {
            r.note = "below 90 m the rule moments do not apply".into();
        }
        let mut inputs = super::input_quantities(&params, SHEETS);
        inputs.number("block_coefficient", Some(cb));
        append_formulas(&mut results, &inputs, &formulas)?;

        log.push(format!("{} unit-Hs VBM sweeps ({} (speed, heading) pairs × {} Tz columns + {} check headings), largest Simpson grid {n_grid} points", triples.len(), pairs.len(), scatter.tz.len(), check_headings.len()));
        log.push(format!("[E] non-linear hog/sag: ε = (r − 1)/(r + 1) with r the IACS sag/hog rule ratio × (1 + bow_flare_coefficient); ε = {eps:.6} (spec/risk.md §1)"));
        log.push(format!("[E] whipping: a fraction r_w = {rw} of the peaks is Rayleigh with σ √(1 + s_w²), s_w = {sw} (spec/risk.md §1)"));
        log.push(format!(
            "reference moment Peak = {:.3} MN·m ({})",
            peak_vbm / 1e6,
            if params.num("peak_vbm_mnm").is_some() {
                "input"
            } else {
                "IACS UR S11 hogging moment"
            }
        ));
        if w < 1.0 {
            log.push(format!(
                "weather routing: every linear moment multiplied by w = {w}"
            ));
        }

        // Tables.
        let top = 1.5
            * [
                m_1e8,
                rule.map_or(0.0, |r| r.0 * 1e3),
                rule.map_or(0.0, |r| r.1 * 1e3),
            ]
            .iter()
            .fold(0.0f64, |a, b| a.max(*b));
        let exceedance = Table {
            name: "exceedance".into(),
            columns: [
                "vbm_mnm",
                "q_linear",
                "q_weibull",
                "q_sag",
                "q_hog",
                "q_whipping",
                "p_max",
            ]
            .iter()
            .map(|c| c.to_string())
            .collect(),
            rows: {
                let step = top / 150.0;
                let tot = (1.0 + sw * sw).sqrt();
                let t = mix.q_table(step, 151, &[1.0, 1.0 + eps, 1.0 - eps, tot]);
                (0..151)
                    .map(|i| {
                        let m = step * i as f64;
                        let q = t[0][i];
                        let whip = if rw == 0.0 {
                            q
                        } else {
                            (1.0 - rw) * q + rw * t[3][i]
                        };
                        vec![
                            TCell::from(m / 1e6),
                            TCell::from(q),
                            TCell::from(weib.q(m)),
                            TCell::from(t[1][i]),
                            TCell::from(t[2][i]),
                            TCell::from(whip),
                            TCell::from(-(-n * q).exp_m1()),
                        ]
                    })
                    .collect()
            },
        };
        let cells = mix.by_cell(peak_vbm);
        let mut by_tz = Vec::new();
        for (j, tz) in scatter.tz.iter().enumerate() {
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
                            a.0 + c.p
                                * c.nu
                                * (-peak_vbm * peak_vbm / (2.0 * c.sigma * c.sigma)).exp(),
                            a.1 + c.p * c.nu,
                        )
                    });
            by_tz.push(vec![
                TCell::from(*tz),
                TCell::from(share),
                if den > 0.0 {
                    TCell::from(num_e / den)
                } else {
                    TCell::Null
                },
            ]);
        }
        let exceedance_by_tz = Table {
            name: "exceedance_by_tz".into(),
            columns: vec![
                "tz_s".into(),
                "share_of_q_at_peak".into(),
                "q_conditional_at_peak".into(),
            ],
            rows: by_tz,
        };
        let exceedance_by_cell = Table {
            name: "exceedance_by_cell".into(),
            columns: [
                "hs_m",
                "tz_s",
                "share_of_q_at_peak",
                "q_conditional_at_peak",
            ]
            .iter()
            .map(|c| c.to_string())
            .collect(),
            rows: cells
                .iter()
                .map(|((k, j), share, cond)| {
                    vec![
                        TCell::from(scatter.hs[*k]),
                        TCell::from(scatter.tz[*j]),
                        TCell::from(*share),
                        TCell::from(*cond),
                    ]
                })
                .collect(),
        };
        let check_sea_state = Table {
            name: "check_sea_state".into(),
            columns: ["heading_deg", "sigma_mnm", "tz_response_s", "max_3h_mnm"]
                .iter()
                .map(|c| c.to_string())
                .collect(),
            rows: check_headings
                .iter()
                .map(|h| {
                    let m = check(*h);
                    vec![
                        TCell::from(*h),
                        TCell::from(m.sigma() / 1e6),
                        TCell::from(m.tz_response()),
                        TCell::from(max3h(&m) / 1e6),
                    ]
                })
                .collect(),
        };
        let tables = vec![
            exceedance,
            exceedance_by_tz,
            exceedance_by_cell,
            check_sea_state,
        ];

        let input_name = super::input_name(book);
        let mut workbook = super::echo_inputs(
            book,
            SHEETS,
            &params,
            &formula_rows,
            &[("Operational profile", &profile)],
            Some(("Scatter diag.", &matrix)),
            &[],
        );
        workbook.push(results_sheet(self, &input_name, &results));
        let chart = ChartOut {
            kind: ChartKind::Lines,
            title: "Long-term exceedance of the midship VBM".into(),
            x_title: "VBM (MN·m)".into(),
            y_title: "probability of exceedance".into(),
            x_col: 0,
            series: vec![
                ("linear".into(), 1),
                ("Weibull".into(), 2),
                ("sag [E]".into(), 3),
                ("hog [E]".into(), 4),
                ("whipping [E]".into(), 5),
            ],
            rows: (1, 151),
            log_y: true,
            anchor: (1, 8),
        };
        for (i, t) in tables.iter().enumerate() {
            workbook.push(table_sheet(
                t,
                if i == 0 {
                    vec![chart.clone()]
                } else {
                    Vec::new()
                },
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
