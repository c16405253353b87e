//! Kind `capsize-risk`: capsize risk from simulated maximum roll angles (spec/sheets.md §5,
//! spec/risk.md §2).

use super::scatter::{normalise_list, normalise_matrix};
use super::schema::{
    self, Bound, Column, Content, Default as D, Example as X, Fillin, List, MatrixSpec, Record,
    Row, SheetSpec, Ty,
};
use super::ship::p;
use super::take;
use super::variants::Override;
use super::{
    append_formulas, log_sheet, read_formulas, results_sheet, table_sheet, Kind, KindInfo,
    ResultKey, RunOutput, TCell, Table,
};
use crate::models::capsize::{FitMethod, FitSettings, Key, RiskCase};
use crate::models::G;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, Out, SheetOut};
use crate::workbook::{Book, Problem};
use std::collections::BTreeMap;
use std::io::BufRead;

/// The kind.
pub struct CapsizeRisk;

const POS: Ty = Ty::Number(Bound::Excl(0.0), Bound::Open);
const ANY: Ty = Ty::Number(Bound::Open, Bound::Open);

const ROWS: &[Row] = &[
    Row::Section("Capsize criterion and durations"),
    p(
        "capsize_angle_deg",
        "capsize angle φ_c",
        "deg",
        Ty::Number(Bound::Excl(0.0), Bound::Excl(180.0)),
        D::Num(70.0),
        X::Num(70.0),
        "the study assumed capsize at 70°",
    ),
    p(
        "simulation_duration_h",
        "duration of each simulation D_s",
        "h",
        POS,
        D::Num(0.5),
        X::Num(0.5),
        "30-minute simulations",
    ),
    p(
        "exposure_duration_h",
        "exposure duration D",
        "h",
        POS,
        D::Num(1.0),
        X::Num(1.0),
        "hourly risk",
    ),
    p(
        "fraction_at_sea",
        "fraction of the year at sea",
        "—",
        Ty::Number(Bound::Excl(0.0), Bound::Incl(1.0)),
        D::Num(0.33),
        X::Num(0.33),
        "",
    ),
    Row::Section("Gumbel fit"),
    p(
        "fit_upper_range_deg",
        "fit the samples within this range of the largest (0 = all)",
        "deg",
        Ty::Number(Bound::Incl(0.0), Bound::Open),
        D::Num(30.0),
        X::Num(30.0),
        "lsq-study",
    ),
    p(
        "fit_min_points",
        "fit at least this many samples",
        "—",
        Ty::Number(Bound::Incl(3.0), Bound::Open),
        D::Num(5.0),
        X::Num(5.0),
        "an integer ≥ 3",
    ),
    p(
        "gumbel_fit",
        "fit method",
        "lsq-study|mle",
        Ty::Word(&["lsq-study", "mle"]),
        D::Word("lsq-study"),
        X::Text("lsq-study"),
        "lsq-study: the study's procedure; mle: maximum likelihood",
    ),
    p(
        "bias_correction",
        "apply a = â (1 − 0.64/N) (lsq-study only)",
        "yes/no",
        Ty::Switch,
        D::Switch(true),
        X::Switch(true),
        "",
    ),
];

pub(crate) const SPEEDS: List = List {
    columns: &[
        Column {
            key: "speed_kn",
            ty: Ty::Number(Bound::Incl(0.0), Bound::Open),
            required: true,
            unit: "kn",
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
        &[X::Num(10.0), X::Num(1.0 / 3.0)],
        &[X::Num(17.0), X::Num(1.0 / 3.0)],
        &[X::Num(24.0), X::Num(1.0 / 3.0)],
    ],
};

const HEADING_EXAMPLES: [[X; 2]; 13] = {
    let mut out = [[X::Empty; 2]; 13];
    let mut i = 0;
    while i < 13 {
        let p = if i == 0 || i == 12 {
            1.0 / 24.0
        } else {
            1.0 / 12.0
        };
        out[i] = [X::Num(15.0 * i as f64), X::Num(p)];
        i += 1;
    }
    out
};
const HEADING_REFS: [&[X]; 13] = {
    let mut out: [&[X]; 13] = [&[]; 13];
    let mut i = 0;
    while i < 13 {
        out[i] = &HEADING_EXAMPLES[i];
        i += 1;
    }
    out
};

pub(crate) const HEADINGS: List = List {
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
    examples: &HEADING_REFS,
};

const SAMPLES: List = List {
    columns: &[
        Column {
            key: "speed_kn",
            ty: ANY,
            required: true,
            unit: "kn (a value of Speeds)",
        },
        Column {
            key: "heading_deg",
            ty: ANY,
            required: true,
            unit: "deg (nearest heading bin within half its width)",
        },
        Column {
            key: "hs_m",
            ty: ANY,
            required: true,
            unit: "m (an Hs row of the scatter)",
        },
        Column {
            key: "tp_s",
            ty: ANY,
            required: true,
            unit: "s (a Tp column of the scatter)",
        },
        Column {
            key: "max_roll_deg",
            ty: ANY,
            required: true,
            unit: "deg, largest |roll| of the simulation, in [0, 180]",
        },
    ],
    unique: &[],
    examples: &[],
};

const SHEETS: &[SheetSpec] = &[
    SheetSpec {
        name: "Capsize risk",
        required: true,
        guidance: &[
            "seakeep capsize risk from simulated maximum roll angles (McTaggart & de Kat frigate study)",
            "Heading μ: 0° following seas, 90° beam seas (waves from starboard), 180° head seas.",
            schema::COLOUR_GUIDE,
        ],
        content: Content::Params(ROWS, None),
    },
    SheetSpec { name: "Speeds", required: true, guidance: &["Speed distribution (normalised to 1 with a warning)."], content: Content::List(SPEEDS) },
    SheetSpec {
        name: "Headings",
        required: true,
        guidance: &["Heading distribution: 0° following, 90° beam from starboard, 180° head seas. The template's 0° and 180° bins have half width (7.5°)."],
        content: Content::List(HEADINGS),
    },
    SheetSpec {
        name: "Scatter diag.",
        required: true,
        guidance: &["Scattergram Hs (m) × Tp (s), counts or probabilities (normalised). Default: Bales (1981) North Atlantic as adapted for the study."],
        content: Content::Matrix(MatrixSpec { corner: "Hs \\ Tp", accepts: &[PeriodKind::Tp], template_csv: include_str!("../../data/bales_north_atlantic_tp.csv") }),
    },
    SheetSpec {
        name: "Samples",
        required: true,
        guidance: &["One row per simulation: its condition and its largest |roll| (deg). A capsized run reports at least the simulator's stop angle. --samples FILE.csv replaces this sheet."],
        content: Content::List(SAMPLES),
    },
    schema::FORMULAS_SHEET,
];

const RESULT_KEYS: &[ResultKey] = result_keys![
    "capsize_probability_exposure", "capsize probability in the exposure duration P(C_D)", "—";
    "capsize_probability_exposure_sd", "its sample-size standard deviation", "—";
    "capsize_probability_annual", "annual capsize probability", "—";
    "n_conditions_fitted", "conditions with a Gumbel fit", "—";
    "n_conditions_scaled", "conditions scaled from a higher simulated Hs", "—";
    "most_likely_coverage", "share of the risk in the most_likely table", "—";
];

/// Nominal Gumbel parameters of the synthetic maxima: b = Hs β, a = 0.15 Hs β with
/// β = 0.8 R(Tp) (0.25 + |sin μ|) (1 + 0.01 V), R a roll resonance at 11.7 s with 15 %
/// damping. Proportional to Hs, so the study's scaling of lower Hs is exact for them.
pub fn synthetic_gumbel(speed_kn: f64, heading_deg: f64, hs: f64, tp: f64) -> (f64, f64) {
    let r = 11.7 / tp;
    let res = 1.0 / ((1.0 - r * r).powi(2) + (0.3 * r).powi(2)).sqrt();
    let beta = 0.8 * res * (0.25 + heading_deg.to_radians().sin().abs()) * (1.0 + 0.01 * speed_kn);
    (hs * beta, 0.15 * hs * beta)
}

/// The exact hourly capsize probability of the synthetic frigate case: the template's speeds
/// (1/3 each), headings (0–180° in 15°, half-width end bins), the Bales scatter, φ_c = 70°,
/// D/D_s = 2, with the nominal Gumbel parameters of [`synthetic_gumbel`] at the simulated
/// headings — the answer a fit of infinitely many samples would give.
pub fn synthetic_truth() -> f64 {
    let (periods, hs, values) =
        schema::parse_csv_matrix(include_str!("../../data/bales_north_atlantic_tp.csv"));
    let total: f64 = values.iter().flatten().sum();
    let mut p = 0.0;
    for v in [10.0, 17.0, 24.0] {
        for i in 0..13 {
            let ph = if i == 0 || i == 12 {
                1.0 / 24.0
            } else {
                1.0 / 12.0
            };
            let simulated = match i {
                0 => 3.75,
                12 => 176.25,
                _ => 15.0 * i as f64,
            };
            for (k, h) in hs.iter().enumerate() {
                for (l, tp) in periods.iter().enumerate() {
                    let w = values[k].get(l).copied().unwrap_or(0.0) / total * ph / 3.0;
                    if w > 0.0 {
                        let (b, a) = synthetic_gumbel(v, simulated, *h, *tp);
                        p += w * crate::models::capsize::capsize_probability(
                            &crate::models::capsize::Gumbel { b, a },
                            70.0,
                            2.0,
                            1,
                        )
                        .0;
                    }
                }
            }
        }
    }
    p
}

/// Synthetic samples (speed, heading, Hs, Tp, max roll) for every (speed, heading, Tp) at the
/// highest Hs row with probability of the Tp column, from [`synthetic_gumbel`] with a fixed
/// seed; the 0° and 180° bins are simulated at 3.75° and 176.25° as in the study; values are
/// clamped to [0, 90]° (a capsized run reports the stop angle).
pub fn synthetic_samples(per_condition: usize, seed: u64) -> Vec<[f64; 5]> {
    synthetic_samples_at(per_condition, seed, false)
}

/// As [`synthetic_samples`]; with `every_cell` at every scatter cell with probability instead
/// of only the highest Hs of each Tp column.
pub fn synthetic_samples_at(per_condition: usize, seed: u64, every_cell: bool) -> Vec<[f64; 5]> {
    let (periods, hs, values) =
        schema::parse_csv_matrix(include_str!("../../data/bales_north_atlantic_tp.csv"));
    let mut rng = crate::models::SplitMix64(seed);
    let mut out = Vec::new();
    for v in [10.0, 17.0, 24.0] {
        for i in 0..13 {
            let nominal = 15.0 * i as f64;
            let simulated = match i {
                0 => 3.75,
                12 => 176.25,
                _ => nominal,
            };
            for (j, tp) in periods.iter().enumerate() {
                let rows: Vec<usize> = if every_cell {
                    (0..hs.len())
                        .filter(|k| values[*k].get(j).is_some_and(|x| *x > 0.0))
                        .collect()
                } else {
                    (0..hs.len())
                        .rev()
                        .find(|k| values[*k].get(j).is_some_and(|x| *x > 0.0))
                        .into_iter()
                        .collect()
                };
                for k in rows {
                    let (b, a) = synthetic_gumbel(v, simulated, hs[k], *tp);
                    for _ in 0..per_condition {
                        let x = rng.gumbel(b, a);
                        out.push([
                            v,
                            simulated,
                            hs[k],
                            *tp,
                            (x.clamp(0.0, 90.0) * 1e4).round() / 1e4,
                        ]);
                    }
                }
            }
        }
    }
    out
}

/// Assigns samples to conditions.
struct Assign<'a> {
    speeds: &'a [(f64, f64)],
    headings: &'a [(f64, f64)],
    widths: Vec<f64>,
    hs: &'a [f64],
    tp: &'a [f64],
}

impl Assign<'_> {
    fn key(&self, v: f64, h: f64, hs: f64, tp: f64, roll: f64) -> Result<Key, String> {
        if !(0.0..=180.0).contains(&roll) {
            return Err(format!("max_roll_deg must lie in [0, 180], found {roll}"));
        }
        let near = |list: &[f64], x: f64, what: &str| {
            list.iter()
                .position(|y| (y - x).abs() <= 1e-6)
                .ok_or_else(|| format!("{what} {x} is not a value of the table"))
        };
        let iv = near(
            &self.speeds.iter().map(|s| s.0).collect::<Vec<_>>(),
            v,
            "speed_kn",
        )?;
        let k = near(self.hs, hs, "hs_m")?;
        let l = near(self.tp, tp, "tp_s")?;
        let h = h.rem_euclid(360.0);
        let dist = |a: f64| {
            let d = (a - h).abs() % 360.0;
            d.min(360.0 - d)
        };
        let (ih, d) = self
            .headings
            .iter()
            .enumerate()
            .map(|(i, x)| (i, dist(x.0)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .ok_or("no headings")?;
        if d > self.widths[ih] / 2.0 + 1e-9 {
            return Err(format!(
                "heading_deg {h} is not within half the bin width of any heading"
            ));
        }
        Ok((iv, ih, k, l))
    }
}

/// Bin widths of sorted headings: interior (h_{i+1} − h_{i−1})/2, ends (h_1 − h_0)/2.
fn bin_widths(h: &[(f64, f64)]) -> Vec<f64> {
    let n = h.len();
    if n < 2 {
        return vec![360.0; n];
    }
    (0..n)
        .map(|i| match i {
            0 => (h[1].0 - h[0].0) / 2.0,
            _ if i == n - 1 => (h[n - 1].0 - h[n - 2].0) / 2.0,
            _ => (h[i + 1].0 - h[i - 1].0) / 2.0,
        })
        .collect()
}

/// Reads samples from a CSV with the `Samples` columns (any order), streaming.
fn read_csv(
    path: &std::path::Path,
    assign: &Assign,
    samples: &mut BTreeMap<Key, Vec<f64>>,
) -> Result<usize, Vec<Problem>> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path)
        .map_err(|e| vec![Problem::general(format!("cannot read {name}: {e}"))])?;
    let mut lines = std::io::BufReader::new(file).lines();
    let header = match lines.next() {
        Some(Ok(h)) => h,
        _ => return Err(vec![Problem::general(format!("{name}: the file is empty; expected a header speed_kn,heading_deg,hs_m,tp_s,max_roll_deg"))]),
    };
    let cols: Vec<String> = header
        .split(',')
        .map(|c| c.trim().trim_matches('"').to_lowercase())
        .collect();
    let want = ["speed_kn", "heading_deg", "hs_m", "tp_s", "max_roll_deg"];
    let idx: Vec<Option<usize>> = want
        .iter()
        .map(|w| cols.iter().position(|c| c == w))
        .collect();
    if idx.iter().any(Option::is_none) {
        return Err(vec![Problem::general(format!(
            "{name}:1: the header must name the columns {} (found {})",
            want.join(", "),
            cols.join(", ")
        ))]);
    }
    let idx: Vec<usize> = idx.into_iter().flatten().collect();
    let mut problems = Vec::new();
    let mut more = 0usize;
    let mut n = 0usize;
    for (i, line) in lines.enumerate() {
        let lineno = i + 2;
        let line = match line {
            Ok(l) => l,
            Err(e) => {
                problems.push(Problem::general(format!(
                    "{name}:{lineno}: cannot read the line: {e}"
                )));
                break;
            }
        };
        if line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line
            .split(',')
            .map(|c| c.trim().trim_matches('"'))
            .collect();
        let mut vals = [0.0; 5];
        let mut bad = None;
        for (j, c) in idx.iter().enumerate() {
            match cells.get(*c).map(|x| x.parse::<f64>()) {
                Some(Ok(x)) if x.is_finite() => vals[j] = x,
                Some(_) => {
                    bad = Some(format!(
                        "{} must be a number, found \"{}\"",
                        want[j],
                        cells.get(*c).copied().unwrap_or("")
                    ))
                }
                None => bad = Some(format!("the line has no {} column", want[j])),
            }
        }
        let r = match bad {
            Some(b) => Err(b),
            None => assign.key(vals[0], vals[1], vals[2], vals[3], vals[4]),
        };
        match r {
            Ok(k) => {
                samples.entry(k).or_default().push(vals[4]);
                n += 1;
            }
            Err(m) if problems.len() < 50 => {
                problems.push(Problem::general(format!("{name}:{lineno}: {m}")))
            }
            Err(_) => more += 1,
        }
    }
    if more > 0 {
        problems.push(Problem::general(format!(
            "{name}: {more} more lines with problems"
        )));
    }
    if problems.is_empty() {
        Ok(n)
    } else {
        Err(problems)
    }
}

/// The static facts of the kind.
const INFO: KindInfo = KindInfo {
    name: "capsize-risk",
    signature: "Capsize risk",
    description: "capsize risk from simulated maximum roll angles (McTaggart & de Kat)",
    sheets: SHEETS,
    result_keys: RESULT_KEYS,
    models: &["capsize-risk"],
};

impl Kind for CapsizeRisk {
    fn info(&self) -> &'static KindInfo {
        &INFO
    }

    fn template(&self) -> Vec<SheetOut> {
        let mut out: Vec<SheetOut> = SHEETS
            .iter()
            .map(|s| schema::render(s, Fillin::Template))
            .collect();
        if let Some(sheet) = out.iter_mut().find(|s| s.name == "Samples") {
            fill_samples(sheet, &synthetic_samples(5, 2026));
        }
        out.push(schema::render(
            &super::variants::VARIANTS_SHEET,
            Fillin::Template,
        ));
        out
    }

    fn evaluate(&self, book: &Book, overrides: &[Override]) -> Result<RunOutput, Vec<Problem>> {
        let mut problems = schema::check_sheets(book, &SHEETS[..4]);
        if !problems.is_empty() {
            return Err(problems);
        }
        let csv = book.side_files.get("samples").cloned();
        if csv.is_none() && book.sheet("Samples").is_none() {
            return Err(vec![Problem::general(
                "the required sheet 'Samples' is missing (or give --samples FILE.csv)",
            )]);
        }
        let p = &mut problems;
        let params = take(schema::read_params(book, SHEETS, overrides), p);
        let speeds = take(schema::read_list(book, &SHEETS[1]), p);
        let headings = take(schema::read_list(book, &SHEETS[2]), p);
        let matrix = take(schema::read_required_matrix(book, &SHEETS[3]), p);
        let variables = super::formula_variables(SHEETS, RESULT_KEYS);
        let formulas = take(read_formulas(book, &variables), p);
        let (
            Some(mut params),
            Some(speeds),
            Some(headings),
            Some(matrix),
            Some((formula_rows, formulas)),
        ) = (params, speeds, headings, matrix, formulas)
        else {
            return Err(problems);
        };
        schema::apply_defaults(&mut params, SHEETS);
        let num = |k: &str| params.num(k).unwrap_or(f64::NAN);
        let min_points = num("fit_min_points");
        if min_points.fract() != 0.0 {
            let (s, r) = params.cell("fit_min_points").unwrap_or_default();
            return Err(vec![Problem::cell(
                &s,
                r,
                2,
                format!("'fit_min_points' must be an integer ≥ 3, found {min_points}"),
            )
            .with_key("fit_min_points")]);
        }
        let mut warnings = Vec::new();
        let mut log = Vec::new();
        let (scatter, w) = normalise_matrix(&matrix, "Scatter diag.")?;
        warnings.extend(w);
        let (mut sp, w) = normalise_list(&speeds, "Speeds", "speed_kn", false)?;
        warnings.extend(w);
        let (mut hd, w) = normalise_list(&headings, "Headings", "heading_deg", true)?;
        warnings.extend(w);
        sp.sort_by(|a, b| a.0.total_cmp(&b.0));
        hd.sort_by(|a, b| a.0.total_cmp(&b.0));
        let assign = Assign {
            speeds: &sp,
            headings: &hd,
            widths: bin_widths(&hd),
            hs: &scatter.hs,
            tp: &scatter.tz,
        };
        let mut samples: BTreeMap<Key, Vec<f64>> = BTreeMap::new();
        let mut sample_records: Vec<Record> = Vec::new();
        match &csv {
            Some(path) => {
                let n = read_csv(path, &assign, &mut samples)?;
                log.push(format!("{n} samples read from {} (the Samples sheet, if any, is not used and not copied)", path.display()));
            }
            None => {
                let recs = schema::read_list(book, &SHEETS[4])?;
                let mut bad = Vec::new();
                for r in &recs {
                    let g = |k: &str| r.num(k).unwrap_or(f64::NAN);
                    match assign.key(
                        g("speed_kn"),
                        g("heading_deg"),
                        g("hs_m"),
                        g("tp_s"),
                        g("max_roll_deg"),
                    ) {
                        Ok(k) => samples.entry(k).or_default().push(g("max_roll_deg")),
                        Err(m) => bad.push(Problem::cell("Samples", r.row, 0, m)),
                    }
                }
                if !bad.is_empty() {
                    return Err(bad);
                }
                sample_records = recs;
            }
        }
        let method = if params.word("gumbel_fit") == Some("mle") {
            FitMethod::Mle
        } else {
            FitMethod::LsqStudy {
                bias_correction: params.switch("bias_correction").unwrap_or(true),
            }
        };
        let case = RiskCase {
            speeds: sp.clone(),
            headings: hd.clone(),
            hs: scatter.hs.clone(),
            tp: scatter.tz.clone(),
            p: scatter.p.clone(),
            samples,
            fit: FitSettings {
                method,
                upper_range_deg: num("fit_upper_range_deg"),
                min_points: min_points as usize,
            },
            capsize_angle: num("capsize_angle_deg"),
            simulation_h: num("simulation_duration_h"),
            exposure_h: num("exposure_duration_h"),
            fraction_at_sea: num("fraction_at_sea"),
        };
        let name = |k: &Key| {
            format!(
                "(speed {} kn, heading {}°, Hs {} m, Tp {} s)",
                sp[k.0].0, hd[k.1].0, scatter.hs[k.2], scatter.tz[k.3]
            )
        };
        let risk = case.evaluate().map_err(|e| {
            let mut p = Vec::new();
            let list = |v: Vec<String>| {
                let n = v.len();
                let mut s: Vec<String> = v.into_iter().take(30).collect();
                if n > 30 {
                    s.push(format!("and {} more", n - 30));
                }
                s.join(", ")
            };
            if !e.too_few.is_empty() {
                p.push(Problem::sheet("Samples", format!("{} conditions have only 1 or 2 samples (at least 3 are needed): {}", e.too_few.len(), list(e.too_few.iter().map(|(k, n)| format!("{} with {n}", name(k))).collect()))));
            }
            if !e.missing.is_empty() {
                p.push(Problem::sheet("Samples", format!("{} scatter cells with probability have neither samples nor a simulated higher Hs to scale from: {}", e.missing.len(), list(e.missing.iter().map(name).collect()))));
            }
            for (k, m) in e.failed {
                p.push(Problem::sheet("Samples", format!("{}: {m}", name(&k))));
            }
            p
        })?;
        let total = risk.exposure;
        let n_fitted = risk
            .conditions
            .iter()
            .filter(|c| c.scaled_from.is_none())
            .count();
        let n_scaled = risk.conditions.len() - n_fitted;
        let zero_p = risk.conditions.iter().filter(|c| c.weight == 0.0).count();
        if total <= 0.0 {
            warnings.push("the capsize probability is 0 to double precision: the conditional probabilities given capsize are not available".into());
        }
        let given = |x: f64| if total > 0.0 { Some(x / total) } else { None };
        // most likely conditions given capsize
        let mut ranked: Vec<&crate::models::capsize::ConditionRisk> =
            risk.conditions.iter().filter(|c| c.weight > 0.0).collect();
        ranked.sort_by(|a, b| (b.weight * b.p_capsize).total_cmp(&(a.weight * a.p_capsize)));
        let top: Vec<&crate::models::capsize::ConditionRisk> =
            ranked.into_iter().take(10).collect();
        let coverage = given(top.iter().map(|c| c.weight * c.p_capsize).sum());
        let values = [
            Some(total),
            Some(risk.exposure_sd),
            Some(risk.annual),
            Some(n_fitted as f64),
            Some(n_scaled as f64),
            coverage,
        ];
        let mut results = super::result_entries(RESULT_KEYS, values);
        let inputs = super::input_quantities(&params, SHEETS);
        append_formulas(&mut results, &inputs, &formulas)?;

        log.push(format!("{n_fitted} conditions fitted ({zero_p} of them, or of the scaled ones, with zero probability: fitted, contributing nothing), {n_scaled} scaled from a higher simulated Hs by Hs/Hs_sim"));
        log.push(match method {
            FitMethod::LsqStudy { bias_correction } => format!(
                "Gumbel fit lsq-study: least squares of −ln(−ln(i/(N+1))) on the sorted maxima within {} deg of the largest (at least {} points){}; the study's correction leaves the scale biased high for small N (E[a]/a ≈ 1.19, 1.15, 1.09 at N = 10, 20, 50 fitting all samples), so extrapolated capsize probabilities are conservative",
                num("fit_upper_range_deg"),
                min_points,
                if bias_correction { ", a = â (1 − 0.64/N)" } else { ", no bias correction" }
            ),
            FitMethod::Mle => "Gumbel fit mle: maximum likelihood on all samples of each condition".into(),
        });
        log.push("sample-size error: var(b) ≈ 1.16 a²/N, var(a) ≈ 1.45 a²/N (the seed's Monte-Carlo estimates; its garbled text leaves the pairing of the two constants uncertain), propagated linearly".into());

        // Tables.
        let cond_rows = risk
            .conditions
            .iter()
            .map(|c| {
                let k = c.key;
                vec![
                    TCell::from(sp[k.0].0),
                    TCell::from(hd[k.1].0),
                    TCell::from(scatter.hs[k.2]),
                    TCell::from(scatter.tz[k.3]),
                    TCell::from(c.n as f64),
                    TCell::from(c.gumbel.a),
                    TCell::from(c.gumbel.b),
                    TCell::from(c.gumbel.mean()),
                    TCell::from(c.gumbel.sd()),
                    TCell::from(c.p_capsize),
                    TCell::from(c.p_capsize_sd),
                    TCell::Bool(c.scaled_from.is_some()),
                ]
            })
            .collect();
        let conditions = Table {
            name: "conditions".into(),
            columns: [
                "speed_kn",
                "heading_deg",
                "hs_m",
                "tp_s",
                "n",
                "a_deg",
                "b_deg",
                "mean_deg",
                "sd_deg",
                "p_capsize",
                "p_capsize_sd",
                "scaled",
            ]
            .iter()
            .map(|c| c.to_string())
            .collect(),
            rows: cond_rows,
        };
        let exceedance = Table {
            name: "exceedance".into(),
            columns: vec!["roll_deg".into(), "q_exposure".into(), "q_annual".into()],
            rows: (0..=90)
                .map(|d| {
                    let q = case.exceedance(&risk, d as f64);
                    vec![
                        TCell::from(d as f64),
                        TCell::from(q),
                        TCell::from(crate::models::capsize::annual(
                            q.min(1.0),
                            case.fraction_at_sea,
                            case.exposure_h,
                        )),
                    ]
                })
                .collect(),
        };
        let steep = |k: usize, l: usize| {
            ((2.0 * std::f64::consts::PI * scatter.hs[k] / (G * scatter.tz[l].powi(2))) * 1e6)
                .round()
                / 1e6
        };
        let cond_cols = |k: &Key| {
            vec![
                TCell::from(sp[k.0].0),
                TCell::from(hd[k.1].0),
                TCell::from(scatter.hs[k.2]),
                TCell::from(scatter.tz[k.3]),
            ]
        };
        let most_likely = Table {
            name: "most_likely".into(),
            columns: ["speed_kn", "heading_deg", "hs_m", "tp_s", "p_given_capsize"]
                .iter()
                .map(|c| c.to_string())
                .collect(),
            rows: top
                .iter()
                .map(|c| {
                    let mut r = cond_cols(&c.key);
                    r.push(TCell::from(given(c.weight * c.p_capsize)));
                    r
                })
                .collect(),
        };
        // marginals: P(C | group) = Σ w P / Σ w, P(group | C) = Σ w P / P(C)
        let marginal = |name: &str, cols: &[&str], group: &dyn Fn(&Key) -> Vec<f64>| -> Table {
            let mut acc: Vec<(Vec<f64>, f64, f64)> = Vec::new();
            for c in &risk.conditions {
                let g = group(&c.key);
                match acc.iter_mut().find(|x| x.0 == g) {
                    Some(x) => {
                        x.1 += c.weight * c.p_capsize;
                        x.2 += c.weight;
                    }
                    None => acc.push((g, c.weight * c.p_capsize, c.weight)),
                }
            }
            acc.sort_by(|a, b| {
                a.0.iter()
                    .zip(&b.0)
                    .map(|(x, y)| x.total_cmp(y))
                    .find(|o| o.is_ne())
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            let mut columns: Vec<String> = cols.iter().map(|c| c.to_string()).collect();
            columns.push("p_capsize".into());
            columns.push("p_given_capsize".into());
            Table {
                name: name.into(),
                columns,
                rows: acc
                    .into_iter()
                    .map(|(g, wp, w)| {
                        let mut r: Vec<TCell> = g.into_iter().map(TCell::from).collect();
                        r.push(if w > 0.0 {
                            TCell::from(wp / w)
                        } else {
                            TCell::Null
                        });
                        r.push(TCell::from(given(wp)));
                        r
                    })
                    .collect(),
            }
        };
        let by_speed = marginal("by_speed", &["speed_kn"], &|k| vec![sp[k.0].0]);
        let by_heading = marginal("by_heading", &["heading_deg"], &|k| vec![hd[k.1].0]);
        let by_speed_heading = marginal("by_speed_heading", &["speed_kn", "heading_deg"], &|k| {
            vec![sp[k.0].0, hd[k.1].0]
        });
        let by_sea_state = marginal("by_sea_state", &["hs_m", "tp_s"], &|k| {
            vec![scatter.hs[k.2], scatter.tz[k.3]]
        });
        let by_steepness = marginal("by_steepness", &["steepness"], &|k| vec![steep(k.2, k.3)]);
        let tables = vec![
            conditions,
            exceedance,
            most_likely,
            by_speed,
            by_heading,
            by_speed_heading,
            by_sea_state,
            by_steepness,
        ];

        // Workbook.
        let input_name = super::input_name(book);
        let skip: &[&str] = if csv.is_some() { &["Samples"] } else { &[] };
        let mut workbook = super::echo_inputs(
            book,
            SHEETS,
            &params,
            &formula_rows,
            &[
                ("Speeds", &speeds),
                ("Headings", &headings),
                ("Samples", &sample_records),
            ],
            Some(("Scatter diag.", &matrix)),
            skip,
        );
        workbook.push(results_sheet(self, &input_name, &results));
        let chart = ChartOut {
            kind: ChartKind::Lines,
            title: "Probability that the roll angle is exceeded".into(),
            x_title: "roll angle (deg)".into(),
            y_title: "probability of exceedance".into(),
            x_col: 0,
            series: vec![("per exposure".into(), 1), ("annual".into(), 2)],
            rows: (1, 91),
            log_y: true,
            anchor: (1, 5),
        };
        for (i, t) in tables.iter().enumerate() {
            workbook.push(table_sheet(
                t,
                if i == 1 {
                    vec![chart.clone()]
                } else {
                    Vec::new()
                },
            ));
        }
        workbook.push(guidance_sheet(&sp, &hd, &tables[5]));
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

/// Writes sample rows below the header of a `Samples` sheet.
pub fn fill_samples(sheet: &mut SheetOut, samples: &[[f64; 5]]) {
    let header = sheet
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text("speed_kn".into()))
        .map_or(2, |(r, _, _)| *r);
    for (i, s) in samples.iter().enumerate() {
        for (c, v) in s.iter().enumerate() {
            sheet.put(
                header + 1 + i as u32,
                c as u16,
                CellOut::new(*v, Fill::Input),
            );
        }
    }
}

/// The operator-guidance picture: P(C | speed, heading) with headings down and speeds across,
/// coloured by decade: light green below 1e-8, yellow below 1e-6, red above.
fn guidance_sheet(sp: &[(f64, f64)], hd: &[(f64, f64)], by_sh: &Table) -> SheetOut {
    let mut s = SheetOut::new("capsize_guidance");
    s.put(0, 0, CellOut::new("Capsize probability per exposure given speed and heading: light green < 1e-8, yellow 1e-8 – 1e-6, red ≥ 1e-6. Heading 0° following, 90° beam from starboard, 180° head seas.", Fill::Guidance));
    s.put(
        2,
        0,
        CellOut::new("heading \\ speed (kn)", Fill::Guidance).bold(),
    );
    for (j, (v, _)) in sp.iter().enumerate() {
        s.put(2, 1 + j as u16, CellOut::new(*v, Fill::Guidance).bold());
    }
    for (i, (h, _)) in hd.iter().enumerate() {
        s.put(3 + i as u32, 0, CellOut::new(*h, Fill::Guidance).bold());
        for (j, (v, _)) in sp.iter().enumerate() {
            let p = by_sh
                .rows
                .iter()
                .find(|r| r[0] == TCell::Num(*v) && r[1] == TCell::Num(*h))
                .and_then(|r| match r[2] {
                    TCell::Num(x) => Some(x),
                    _ => None,
                });
            let (val, fill) = match p {
                Some(x) if x >= 1e-6 => (Out::Number(x), Fill::Fail),
                Some(x) if x >= 1e-8 => (Out::Number(x), Fill::Result),
                Some(x) => (Out::Number(x), Fill::Input),
                None => (Out::Blank, Fill::Plain),
            };
            s.put(
                3 + i as u32,
                1 + j as u16,
                CellOut::new(val, fill).format("0.0E+00"),
            );
        }
    }
    s.widths = vec![(0, 22.0), (1, 12.0), (2, 12.0), (3, 12.0), (4, 12.0)];
    s
}
