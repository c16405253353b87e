//! The hull, for every kind that takes one (`stability`, and `roll-simulation` and
//! `capsize-risk` with a hull): the `Hull offsets` list or `--hull` file, its limits, the
//! loading keys, the tables of the hydrostatics and the GZ curve, and the hull's GZ table on
//! Grim's effective wave for the time domain (docs/models/hydrostatics.md §5,
//! docs/models/roll_sim.md §3).

use super::keys;
use crate::kinds::driver::sheet_spec::{
    col, Column, List, Origin, Param, Record, Val, ANY, NONNEG,
};
use crate::kinds::driver::types::{SideInput, SideMode};
use crate::kinds::driver::{num, table, Chart, Col, Part, ReadCtx};
use crate::models::hull::{Hull, Station};
use crate::models::hydrostatics::{Afloat, Condition, Loading, LongWave, Particulars, Righting};
use crate::models::roll_sim::GzTable;
use crate::models::{ModelError, SplitMix64};
use crate::workbook::problem::ok_unless;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, Out, SheetOut};
use crate::workbook::Problem;

/// The sheet of the offsets (declared with the sheet schema, whose reader names it).
pub use crate::kinds::driver::sheet_spec::HULL_SHEET;

/// The most points an offsets table may have.
pub const MAX_HULL_POINTS: usize = 100_000;
/// The most stations.
pub const MAX_STATIONS: usize = 1_000;
/// The most points of one station.
pub const MAX_STATION_POINTS: usize = 10_000;

/// The columns of the offsets table, each declared once.
#[rustfmt::skip]
pub(crate) mod offsets {
    use super::*;
    pub const X_M: Column = col("x_m", ANY, true, "m from AP").plausible(-1000.0, 1000.0);
    pub const Z_M: Column = col("z_m", ANY, true, "m from baseline").plausible(-1000.0, 1000.0);
    pub const Y_M: Column = col("y_m", NONNEG, true, "m, half-breadth").plausible(-1000.0, 1000.0);
}

/// The offsets list: one row per point.
pub const OFFSETS: List = List {
    columns: &[offsets::X_M, offsets::Z_M, offsets::Y_M],
    unique: &[],
    examples: &[],
};

/// The sheet's guidance: how the offsets are read.
pub const OFFSETS_GUIDANCE: &str = "One row per offset point: x of the station (from the AP), z above the baseline, half-breadth y ≥ 0. A station's rows together, stations in increasing x; within a station z does not decrease, from the keel on the centreline to the deck edge. Between points the section is straight; it is closed by its mirror image and the deck line.";

/// `--hull FILE.csv`, replacing the offsets sheet.
pub const HULL_SIDE_INPUT: SideInput = SideInput {
    name: "hull",
    help: "The hull's offsets as CSV (x_m,z_m,y_m: one row per point, stations in increasing x), replacing the Hull offsets sheet",
    mode: SideMode::ReplacesList(HULL_SHEET),
};

/// A station as read: its x, its first row (zero-based) and its deck edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationAt {
    /// x, m from the AP.
    pub x: f64,
    /// Its first row, zero-based.
    pub row: u32,
    /// z of its last point, m.
    pub deck_z: f64,
}

/// The hull as read: the hull afloat, its stations and where they came from.
#[derive(Debug, Clone)]
pub struct HullIn {
    /// The hull at Lpp in water of density ρ.
    pub afloat: Afloat,
    /// Each station's x, first row and deck edge.
    pub stations: Vec<StationAt>,
    /// The sheet or the `--hull` file.
    pub source: String,
}

/// Whether a hull is given: rows on the offsets sheet or a `--hull` file.
pub fn given(ctx: &ReadCtx<'_>) -> bool {
    !ctx.list(HULL_SHEET).is_empty()
}

/// The hull of the offsets list at `lpp_key` and the water density key, its warnings (coarse
/// stations, stations short of Lpp) in the notes.
///
/// # Errors
/// Every problem of the offsets, located at its row and cell; an Lpp or density the models
/// refuse, at its key.
pub fn read(ctx: &mut ReadCtx<'_>, lpp_key: &Param) -> Result<HullIn, Vec<Problem>> {
    let (stations, at, source) = read_offsets(ctx)?;
    let hull = Hull::new(&stations).map_err(|e| {
        vec![Problem::sheet(
            &source,
            format!("'{HULL_SHEET}': {}", e.message),
        )]
    })?;
    let lpp = ctx.num(lpp_key)?;
    let rho = ctx.num(&keys::WATER_DENSITY_T_M3)?;
    let afloat = Afloat::new(hull, lpp, rho).map_err(|e| {
        let key = match e.quantity {
            crate::models::Quantity::WaterDensity => &keys::WATER_DENSITY_T_M3,
            _ => lpp_key,
        };
        vec![ctx.at(key, format!("'{}' {}", key.key, e.message))]
    })?;
    let n = at.len();
    if n < 11 {
        ctx.notes.warnings.push(format!(
            "the hull has {n} stations: coarse (docs/VALIDATION.md gives the error against the number of stations; 21 or more are usual)"
        ));
    }
    let (x0, x1) = (at[0].x, at[n - 1].x);
    if x0 > 1e-6 * lpp || x1 < lpp * (1.0 - 1e-6) {
        ctx.notes.warnings.push(format!(
            "the stations span x {x0} to {x1} m, not the whole [0, {lpp}] m of Lpp: the hull is what the offsets give (Lpp still sets x_ref, the Froude scaling and the criteria)"
        ));
    }
    Ok(HullIn {
        afloat,
        stations: at,
        source,
    })
}

/// The loading condition of the keys `displacement_t`, `kg_m`, `free_surface_m`, `lcg_m` and
/// `trim_mode` (declared by the kind: their examples and defaults differ).
///
/// # Errors
/// A key missing or out of range, at its cell; a displacement the hull cannot float.
pub fn loading(
    ctx: &ReadCtx<'_>,
    hull: &HullIn,
    [displacement, kg, lcg]: [&Param; 3],
) -> Result<Loading, Vec<Problem>> {
    let loading = Loading {
        displacement: ctx.num(displacement)?,
        kg: ctx.num(kg)?,
        free_surface: ctx.num(&keys::FREE_SURFACE_M)?,
        lcg: ctx.params.num(lcg),
        trim: ctx.word(&keys::TRIM_MODE)?,
    };
    // the displacement the hull can float, before any work
    let closed = hull.afloat.hull.closed_volume() * hull.afloat.rho;
    if loading.displacement >= closed {
        return Err(vec![ctx.at(
            displacement,
            format!(
                "'displacement_t' {} t cannot float on this hull: its closed volume holds {closed:.1} t (ρ × volume; offsets on {})",
                loading.displacement, hull.source
            ),
        )]);
    }
    Ok(loading)
}

/// A value the hull gives for a ship key: a value typed in that differs from the hull's by
/// more than 2 % is a problem naming both; a blank one takes the hull's, echoed in grey as
/// "from the hull".
pub fn from_hull(
    ctx: &mut ReadCtx<'_>,
    key: &Param,
    what: &str,
    value: f64,
    problems: &mut Vec<Problem>,
) {
    let typed = matches!(ctx.params.origin(key), Some(Origin::Cell(..)));
    match ctx.params.num(key) {
        Some(v) if typed => {
            if (v - value).abs() > 0.02 * value.abs() {
                problems.push(ctx.at(
                    key,
                    format!(
                        "'{}' {v} {} differs from the hull's {what} {value:.4} {} by more than 2 %: leave it blank to use the hull's, or check the offsets and the loading",
                        key.key, key.unit, key.unit
                    ),
                ));
            }
        }
        _ => ctx
            .params
            .set(key, Val::Num(value), Origin::Derived("from the hull")),
    }
}

/// The offsets as stations, each with its first row; every problem located at its row and
/// cell.
fn read_offsets(ctx: &ReadCtx<'_>) -> Result<(Vec<Station>, Vec<StationAt>, String), Vec<Problem>> {
    let (recs, source) = ctx.bounded_list(HULL_SHEET, MAX_HULL_POINTS, "offset points")?;
    let mut problems = Vec::new();
    let mut stations: Vec<Station> = Vec::new();
    let mut at: Vec<StationAt> = Vec::new();
    let mut seen: Vec<(f64, u32)> = Vec::new();
    let mut last_row: Option<&Record> = None;
    // a station already reported split or out of order: its size is not reported again
    let mut misplaced = false;
    for r in recs {
        let (Some(x), Some(z), Some(y)) = (
            r.num(&offsets::X_M),
            r.num(&offsets::Z_M),
            r.num(&offsets::Y_M),
        ) else {
            // the reader located a blank or bad cell already
            continue;
        };
        let same = stations.last().is_some_and(|s| s.x == x);
        if !same {
            let prev_misplaced = misplaced;
            misplaced = false;
            if let Some(prev) = stations.last() {
                if let Some(p) = misplaced_station(r, (x, prev.x), &seen, &source) {
                    misplaced = true;
                    problems.push(p);
                }
                if prev.offsets.len() < 2 && !prev_misplaced {
                    if let Some(s) = at.last() {
                        problems.push(one_point(&source, s));
                    }
                }
            }
            if stations.len() >= MAX_STATIONS {
                return Err(vec![r.at(
                    &offsets::X_M,
                    &source,
                    format!("more than {MAX_STATIONS} stations: seakeep reads at most that many"),
                )]);
            }
            seen.push((x, r.row));
            at.push(StationAt {
                x,
                row: r.row,
                deck_z: z,
            });
            stations.push(Station {
                x,
                offsets: Vec::new(),
            });
        }
        if let (Some(s), Some(a)) = (stations.last_mut(), at.last_mut()) {
            if let Some(p) = s.offsets.last() {
                if z < p[1] {
                    problems.push(r.at(
                        &offsets::Z_M,
                        &source,
                        format!(
                            "z must not decrease within a station: {z} m after {} m (station x {x} m)",
                            p[1]
                        ),
                    ));
                }
            }
            if s.offsets.len() >= MAX_STATION_POINTS {
                return Err(vec![r.at(
                    &offsets::X_M,
                    &source,
                    format!(
                        "the station x {x} m has more than {MAX_STATION_POINTS} points: seakeep reads at most that many"
                    ),
                )]);
            }
            s.offsets.push([y, z]);
            a.deck_z = z;
        }
        last_row = Some(r);
    }
    if let (Some(s), Some(a)) = (stations.last(), at.last()) {
        if s.offsets.len() < 2 && !misplaced {
            problems.push(one_point(&source, a));
        }
    }
    if problems.is_empty() && stations.len() < crate::models::hull::MIN_STATIONS {
        let where_ = last_row.map_or_else(
            || Problem::sheet(&source, ""),
            |r| r.at(&offsets::X_M, &source, ""),
        );
        problems.push(Problem {
            message: format!(
                "the hull has {} station(s): it needs at least {} (distinct x)",
                stations.len(),
                crate::models::hull::MIN_STATIONS
            ),
            ..where_
        });
    }
    ok_unless(problems, (stations, at, source))
}

/// A new station at `x` after the station at `prev_x` that is misplaced: split (its first
/// rows came earlier, at the row `seen` records) or out of increasing x.
fn misplaced_station(
    r: &Record,
    (x, prev_x): (f64, f64),
    seen: &[(f64, u32)],
    source: &str,
) -> Option<Problem> {
    if let Some((_, row)) = seen.iter().find(|(sx, _)| *sx == x) {
        return Some(r.at(
            &offsets::X_M,
            source,
            format!(
                "the station x {x} m is split: its rows must be together (it starts at {source}!{})",
                crate::workbook::address(*row, 0)
            ),
        ));
    }
    (x < prev_x).then(|| {
        r.at(
            &offsets::X_M,
            source,
            format!("stations must be in increasing x: {x} m follows {prev_x} m"),
        )
    })
}

fn one_point(source: &str, s: &StationAt) -> Problem {
    Problem::cell(
        source,
        s.row,
        0,
        format!(
            "the station x {} m has one point: a station needs at least two (keel and deck edge)",
            s.x
        ),
    )
}

/// The heels every `step` from 0 to `max`, the last included (deg).
pub fn heel_grid(max: f64, step: f64) -> Vec<f64> {
    let n = (max / step + 1e-9).floor() as usize;
    let mut out: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    if out.last().is_some_and(|l| max - l > 1e-9) {
        out.push(max);
    }
    out
}

/// One row of a GZ curve.
#[derive(Debug, Clone, Copy)]
pub struct GzRow {
    /// Heel, deg.
    pub heel_deg: f64,
    /// GZ, m.
    pub gz: f64,
    /// KN, m.
    pub kn: f64,
    /// The waterline at x_ref, m.
    pub d: f64,
    /// The trim, m.
    pub trim: f64,
}

/// The row of a righting arm.
pub fn gz_row(r: &Righting, lpp: f64) -> GzRow {
    GzRow {
        heel_deg: r.heel.to_degrees(),
        gz: r.gz,
        kn: r.kn,
        d: r.balance.d,
        trim: trim_m(r.balance.tau, lpp),
    }
}

/// The trim τ L in m, a trim below a nanometre (the balance's rounding) shown as 0.
pub fn trim_m(tau: f64, lpp: f64) -> f64 {
    let t = tau * lpp;
    if t.abs() < 1e-9 {
        0.0
    } else {
        t
    }
}

/// The columns of the `gz_curve` table.
pub const GZ_COLUMNS: &[Col<GzRow>] = &[
    Col::new("heel_deg", |r| num(r.heel_deg)),
    Col::new("gz_m", |r| num(r.gz)),
    Col::new("kn_m", |r| num(r.kn)),
    Col::new("waterline_m", |r| num(r.d)),
    Col::new("trim_m", |r| num(r.trim)),
];

/// The columns of the `hydrostatics` table.
#[rustfmt::skip]
pub const HYDRO_COLUMNS: &[Col<Particulars>] = &[
    Col::new("draught_m", |p| num(p.draught)),
    Col::new("volume_m3", |p| num(p.volume)),
    Col::new("displacement_t", |p| num(p.displacement)),
    Col::new("lcb_m", |p| num(p.lcb)),
    Col::new("kb_m", |p| num(p.kb)),
    Col::new("awp_m2", |p| num(p.awp)),
    Col::new("lcf_m", |p| num(p.lcf)),
    Col::new("it_m4", |p| num(p.it)),
    Col::new("il_m4", |p| num(p.il)),
    Col::new("bm_m", |p| num(p.bm)),
    Col::new("bml_m", |p| num(p.bml)),
    Col::new("km_m", |p| num(p.km)),
    Col::new("tpc_t_cm", |p| num(p.tpc)),
    Col::new("mct1cm_t_m_cm", |p| num(p.mct1cm)),
    Col::new("breadth_m", |p| num(p.breadth)),
    Col::new("cb", |p| num(p.cb)),
    Col::new("cwp", |p| num(p.cwp)),
    Col::new("cm", |p| num(p.cm)),
    Col::new("cp", |p| num(p.cp)),
];

// ---------------------------------------------------------------------------------------
// The hull in the time domain

/// The upright particulars the roll equation takes from the hull at the loading condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Upright {
    /// The draught at x_ref, upright and balanced, m.
    pub draught: f64,
    /// The waterline breadth at the level-keel draught, m.
    pub breadth: f64,
    /// The waterplane coefficient at the level-keel draught.
    pub cwp: f64,
    /// GM_eff = KB + BM − KG − FSC, m.
    pub gm: f64,
}

/// The upright particulars of a condition.
///
/// # Errors
/// The level-keel particulars the hull cannot give.
pub fn upright(c: &Condition) -> Result<(Upright, Particulars), ModelError> {
    let level = c.afloat.particulars(c.level_draught)?;
    let up = &c.upright;
    Ok((
        Upright {
            draught: up.d,
            breadth: level.breadth,
            cwp: level.cwp,
            gm: up.zb + up.sums.it / up.volume - c.kg_eff,
        },
        level,
    ))
}

/// How the hull's GZ table is made (the keys of docs/models/roll_sim.md §3).
#[derive(Debug, Clone, PartialEq)]
pub struct TableSpec {
    /// Levels of ζ_eff (odd).
    pub levels: usize,
    /// Heel step, deg.
    pub step_deg: f64,
    /// The last heel (the stop angle), deg.
    pub stop_deg: f64,
    /// GZ varies in waves (no: the calm level only).
    pub variation: bool,
    /// ζ_max / ζ_ref.
    pub clip: f64,
    /// The seed of the cells whose mid-points are checked.
    pub seed: u64,
}

/// The hull's GZ table and what the Log says of it.
#[derive(Debug, Clone)]
pub struct HullTable {
    /// The table (levels ascending, heels ascending).
    pub table: GzTable,
    /// The heels, deg.
    pub heels_deg: Vec<f64>,
    /// GZ per level and heel, m.
    pub gz: Vec<Vec<f64>>,
    /// The calm-water curve with its balances.
    pub calm: Vec<GzRow>,
    /// ζ_ref, m.
    pub zeta_ref: f64,
    /// The check at cell mid-points: the largest |GZ_table − GZ_balance| (m) with its ζ_eff
    /// (m) and heel (deg), and the cells checked.
    pub check: Option<(f64, f64, f64, usize)>,
}

/// Cells whose mid-points the Log checks.
pub const CHECKED_CELLS: usize = 20;

/// The largest ζ_max: L/14, a wave of steepness 1/7 (breaking) at λ = L.
pub fn zeta_cap(lpp: f64) -> f64 {
    lpp / 14.0
}

/// The hull's GZ table for ζ_ref \[S\] (docs/models/roll_sim.md §3): ζ_max = min(clip ζ_ref,
/// L/14), `levels` equally spaced levels in [−ζ_max, ζ_max] (only calm water without
/// variation), heels every `step_deg` to the stop angle; then GZ by the balance at the
/// mid-points of [`CHECKED_CELLS`] cells drawn by splitmix64(seed) against the table.
///
/// # Errors
/// A balance that fails at a node or a mid-point; a table the interpolant refuses.
pub fn gz_table(c: &Condition, spec: &TableSpec, zeta_ref: f64) -> Result<HullTable, ModelError> {
    let heels_deg = heel_grid(spec.stop_deg, spec.step_deg);
    let heels: Vec<f64> = heels_deg.iter().map(|h| h.to_radians()).collect();
    let lpp = c.afloat.lpp;
    let zeta_max = (spec.clip * zeta_ref).min(zeta_cap(lpp));
    let n = if spec.variation {
        spec.levels.max(1)
    } else {
        1
    };
    let half = (n / 2) as f64;
    let levels: Vec<f64> = (0..n)
        .map(|j| {
            let k = j as f64 - half;
            if k == 0.0 {
                0.0
            } else {
                zeta_max * k / half
            }
        })
        .collect();
    let mut gz = c.gz_table(&levels, &heels)?;
    // upright, the mirrored hull's GZ is 0: what the balance leaves is rounding (1e-17 m)
    for row in &mut gz {
        row[0] = 0.0;
    }
    let calm: Vec<GzRow> = c
        .curve(&heels, None)?
        .iter()
        .map(|r| {
            let mut row = gz_row(r, lpp);
            if r.heel == 0.0 {
                (row.gz, row.kn) = (0.0, 0.0);
            }
            row
        })
        .collect();
    let table = GzTable::new(levels.clone(), &heels, &gz)?;
    let check = if n > 1 && heels.len() > 1 {
        let mut rng = SplitMix64::seeded(spec.seed, 0x006a_7a74_6162_6c65, 0);
        let cells = (n - 1) * (heels.len() - 1);
        let mut worst = (0.0f64, 0.0, 0.0);
        for _ in 0..CHECKED_CELLS {
            let k = ((rng.uniform() * cells as f64) as usize).min(cells - 1);
            let (j, i) = (k / (heels.len() - 1), k % (heels.len() - 1));
            let z = 0.5 * (levels[j] + levels[j + 1]);
            let h = 0.5 * (heels[i] + heels[i + 1]);
            let exact = c
                .righting(h, Some(&LongWave::grim(z, lpp, c.afloat.x_ref)), None)?
                .gz;
            let err = (table.eval(h, z).0 - exact).abs();
            if err > worst.0 {
                worst = (err, z, h.to_degrees());
            }
        }
        Some((worst.0, worst.1, worst.2, CHECKED_CELLS))
    } else {
        None
    };
    Ok(HullTable {
        table,
        heels_deg,
        gz,
        calm,
        zeta_ref,
        check,
    })
}

/// The Log lines of a hull's table and the warning when the interpolation error found is
/// above 2 % of GZ_max.
pub fn table_notes(t: &HullTable, spec: &TableSpec, clipped: u64) -> (Vec<String>, Vec<String>) {
    let mut log = Vec::new();
    let mut warnings = Vec::new();
    let levels = t.table.levels();
    if levels.len() == 1 {
        log.push(format!(
            "GZ from the hull in calm water only (gz_wave_variation = no): {} heels every {}° to {}°; parametric roll and loss of stability on the crest are not modelled",
            t.heels_deg.len(),
            spec.step_deg,
            spec.stop_deg
        ));
        return (log, warnings);
    }
    let zeta_max = t.table.zeta_max();
    log.push(format!(
        "GZ in waves computed from the hull: the balance in heave and trim on Grim's effective wave ζ_eff cos(2π(x − x_ref)/L) (crest amidships for ζ_eff > 0), a table of {} levels ζ_eff from −{zeta_max:.4} to {zeta_max:.4} m (step {:.4} m) × {} heels every {}° to {}°, PCHIP in heel and linear in ζ_eff between nodes, held at ±ζ_max beyond; ζ_ref = {:.4} m, ζ_max = min(gz_wave_clip {} × ζ_ref, L/14) = {zeta_max:.4} m",
        levels.len(),
        levels[1] - levels[0],
        t.heels_deg.len(),
        spec.step_deg,
        spec.stop_deg,
        t.zeta_ref,
        spec.clip,
    ));
    let gz_max = t.calm.iter().map(|r| r.gz).fold(0.0, f64::max);
    if let Some((err, z, h, n)) = t.check {
        log.push(format!(
            "the table's interpolation error at the mid-points of {n} cells (drawn with splitmix64(random_seed)): at most {err:.5} m ({:.2} % of GZ_max {gz_max:.4} m), at ζ_eff {z:.4} m, heel {h:.2}°",
            100.0 * err / gz_max.max(f64::MIN_POSITIVE)
        ));
        if err > 0.02 * gz_max {
            warnings.push(format!(
                "the hull's GZ table interpolates GZ to {err:.4} m at ζ_eff {z:.4} m, heel {h:.2}°, above 2 % of GZ_max {gz_max:.4} m: use more gz_table_levels or a smaller gz_table_step_deg"
            ));
        }
    }
    if clipped > 0 {
        log.push(format!(
            "|ζ_eff| exceeded ζ_max = {zeta_max:.4} m in {clipped} steps: GZ was held at the end level there"
        ));
    }
    (log, warnings)
}

/// The `gz_table` chart sheet: GZ against heel at five levels (−ζ_max, −ζ_max/2, calm water,
/// ζ_max/2, ζ_max, the nearest levels of the table), the data below in grey.
pub fn table_chart_sheet(t: &HullTable, note: &str) -> SheetOut {
    let mut s = SheetOut::new("gz_table chart");
    s.put(
        0,
        0,
        CellOut::new(
            "GZ from the hull on Grim's effective wave at a few levels of the table gz_table (crest amidships for ζ_eff > 0, trough for ζ_eff < 0); the data below (grey).",
            Fill::Guidance,
        ),
    );
    let levels = t.table.levels();
    let n = levels.len();
    let mut picks: Vec<usize> = [0, n / 4, n / 2, n - 1 - n / 4, n - 1].to_vec();
    picks.dedup();
    let r0 = 24u32;
    s.put(r0, 0, CellOut::new("heel_deg", Fill::Guidance).bold());
    for (i, h) in t.heels_deg.iter().enumerate() {
        s.put(
            r0 + 1 + i as u32,
            0,
            CellOut::new(Out::Number(*h), Fill::Intermediate),
        );
    }
    let mut series = Vec::new();
    for (k, &j) in picks.iter().enumerate() {
        let col = 1 + k as u16;
        let name = if levels[j] == 0.0 {
            "calm water".to_string()
        } else {
            format!(
                "ζ_eff {:+.2} m ({})",
                levels[j],
                if levels[j] > 0.0 { "crest" } else { "trough" }
            )
        };
        s.put(r0, col, CellOut::new(name.as_str(), Fill::Guidance).bold());
        for (i, g) in t.gz[j].iter().enumerate() {
            s.put(
                r0 + 1 + i as u32,
                col,
                CellOut::new(Out::Number(*g), Fill::Intermediate),
            );
        }
        series.push((name, col));
    }
    s.charts.push(ChartOut {
        kind: ChartKind::Lines,
        title: format!("GZ from the hull on the effective wave ({note})"),
        x_title: "heel φ (deg)".into(),
        y_title: "GZ (m)".into(),
        x_col: 0,
        series,
        rows: (r0 + 1, r0 + t.heels_deg.len() as u32),
        log_y: false,
        anchor: (2, 0),
        series_rows: Vec::new(),
        data_sheet: None,
        series_x: Vec::new(),
        size: Some((800, 440)),
        y_range: (None, None),
        ..ChartOut::default()
    });
    s.widths = vec![(0, 10.0)];
    s.print_rows = Some(r0);
    s
}

/// The `gz_table` columns: one row per node.
pub const TABLE_COLUMNS: &[Col<(f64, f64, f64)>] = &[
    Col::new("zeta_eff_m", |r| num(r.0)),
    Col::new("heel_deg", |r| num(r.1)),
    Col::new("gz_m", |r| num(r.2)),
];

/// The nodes of a table: (ζ_eff, heel, GZ), levels ascending, heels ascending within a level.
pub fn table_rows(t: &HullTable) -> Vec<(f64, f64, f64)> {
    t.table
        .levels()
        .iter()
        .zip(&t.gz)
        .flat_map(|(z, row)| t.heels_deg.iter().zip(row).map(move |(h, g)| (*z, *h, *g)))
        .collect()
}

/// The result parts of a simulation on a hull: `hydrostatics` (the level-keel particulars at
/// Δ), `gz_curve` with its chart and `gz_table` with the chart sheet of a few levels.
pub fn sim_parts(c: &Condition, level: &Particulars, t: &HullTable) -> Vec<Part> {
    let note = format!(
        "Δ {} t, KG {} m, GM_eff {:.3} m",
        crate::kinds::common::scatter::trimmed(c.loading.displacement, 1),
        crate::kinds::common::scatter::trimmed(c.loading.kg, 3),
        c.upright.zb + c.upright.sums.it / c.upright.volume - c.kg_eff
    );
    let chart = Chart {
        kind: ChartKind::Lines,
        title: format!("Righting arm GZ in calm water from the hull ({note})"),
        x_title: "heel φ (deg)".into(),
        y_title: "GZ (m)".into(),
        x: "heel_deg",
        series: vec![("GZ calm water (m)".into(), "gz_m")],
        log_y: false,
        anchor: (1, 7),
        ..Chart::default()
    };
    vec![
        Part::Table(
            table("hydrostatics", HYDRO_COLUMNS, std::iter::once(level)),
            Vec::new(),
        ),
        Part::Table(table("gz_curve", GZ_COLUMNS, t.calm.iter()), vec![chart]),
        Part::Table(
            table("gz_table", TABLE_COLUMNS, table_rows(t).iter()),
            Vec::new(),
        ),
        Part::Sheet(table_chart_sheet(t, &note)),
    ]
}

#[cfg(test)]
#[path = "../tests/hull.rs"]
mod tests;
