//! The operability kind's tables and charts: the limits, the polar and per-speed
//! operability, the missions, the RAOs used, and the limiting-criterion grids.

use super::types::*;
use crate::kinds::common::conditions::{headings, speeds};
use crate::kinds::common::scatter::{normalise_list, normalise_matrix, trimmed};
use crate::kinds::common::ship::rao_grid;
use crate::kinds::driver::sheet_spec::Column;
use crate::kinds::driver::sheets::{block_chart_sheet, table_sheet, BlockChart};
use crate::kinds::driver::types::{Check, ResultEntry, TCell, Table};
use crate::kinds::driver::{entry, num, table, text, Col, Fmt, ReadCtx};
use crate::models::availability::Scatter;
use crate::models::external_rao::Motions;
use crate::models::operability::{Limit, MotionSource, Operability as Computed, OperabilityCase};
use crate::models::Share;
use crate::workbook::tables::PeriodKind;
use crate::workbook::write::{CellOut, ChartKind, ChartOut, Fill, SeriesStyle, SheetOut};
use crate::workbook::Problem;

/// One (mission, speed, heading, period) cell of the `limiting_hs` table.
pub(super) struct LimitRow<'a> {
    mission: &'a str,
    speed: f64,
    heading: f64,
    period: f64,
    limit: Limit,
    governing: Option<String>,
}

pub(super) fn limit_columns<'a>() -> [Col<LimitRow<'a>>; 6] {
    [
        Col::new("mission", |r| text(r.mission)),
        Col::new("speed_kn", |r| num(r.speed)),
        Col::new("heading_deg", |r| num(r.heading)),
        Col::new("period_s", |r| num(r.period)),
        Col::new("hs_lim_m", |r| num(r.limit.hs)),
        Col::new("governing_criterion", |r| {
            r.governing.clone().map_or(TCell::Blank, TCell::Text)
        }),
    ]
}

/// (mission, speed, heading or probability, operability 0–1).
pub(super) type GroupRow<'a> = (&'a str, f64, f64, f64);

pub(super) fn polar_columns<'a>() -> [Col<GroupRow<'a>>; 4] {
    [
        Col::new("mission", |r| text(r.0)),
        Col::new("speed_kn", |r| num(r.1)),
        Col::new("heading_deg", |r| num(r.2)),
        Col::new("operability_pct", |r| num(100.0 * r.3)),
    ]
}

pub(super) fn by_speed_columns<'a>() -> [Col<GroupRow<'a>>; 4] {
    [
        Col::new("mission", |r| text(r.0)),
        Col::new("speed_kn", |r| num(r.1)),
        Col::new("probability", |r| num(r.2)),
        Col::new("operability_pct", |r| num(100.0 * r.3)),
    ]
}

pub(super) fn criteria_columns<'a>() -> [Col<(usize, &'a CriterionRow)>; 3] {
    [
        Col::new("criterion", |(i, _)| num((i + 1) as f64)),
        Col::new("mission", |(_, c)| text(c.mission.as_str())),
        Col::new("description", |(_, c)| text(c.label())),
    ]
}

/// Every criterion of every mission with the share of the operating time it alone holds,
/// the governing one marked per mission.
pub(super) fn checks(input: &Input, o: &Output) -> Vec<Check> {
    input
        .case
        .missions
        .iter()
        .flat_map(|m| {
            let rows: Vec<_> = m
                .criteria
                .iter()
                .filter_map(|&ci| Some((ci, input.criteria.rows.get(ci)?)))
                .collect();
            let group = Check::group(
                rows.iter()
                    .map(|(ci, row)| {
                        let limit = row.limit.clone().unwrap_or_else(|| "formula true".into());
                        let share = o.r.by_criterion.get(*ci).copied().unwrap_or(f64::NAN);
                        (format!("{}: {}", m.name, row.what), limit, share)
                    })
                    .collect(),
            );
            // the verdict: the time it holds against the required level
            group
                .into_iter()
                .zip(&rows)
                .map(|(c, (_, row))| c.requiring(row.required))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The scatter diagram (and whether its columns are Tp), the speeds and the headings,
/// normalised.
#[allow(clippy::type_complexity)]
pub(super) fn distributions(
    ctx: &mut ReadCtx<'_>,
) -> Result<(Scatter, bool, Vec<Share>, Vec<Share>), Vec<Problem>> {
    let matrix = ctx.matrix("Scatter diag.")?;
    let periods_are_tp = matrix.period_kind == PeriodKind::Tp;
    let (scatter, w) = normalise_matrix(matrix, &ctx.sheet_name("Scatter diag."))?;
    ctx.notes.warnings.extend(w);
    let list = |name: &str, columns: (&Column, &Column), heading: bool| {
        normalise_list(ctx.list(name), &ctx.sheet_name(name), columns, heading)
    };
    let (sp, w_sp) = list("Speeds", (&speeds::SPEED_KN, &speeds::PROBABILITY), false)?;
    let (hd, w_hd) = list(
        "Headings",
        (&headings::HEADING_DEG, &headings::PROBABILITY),
        true,
    )?;
    ctx.notes.warnings.extend(w_sp);
    ctx.notes.warnings.extend(w_hd);
    Ok((scatter, periods_are_tp, sp, hd))
}

/// One result per mission: its operability in %.
pub(super) fn mission_results(input: &Input, o: &Output) -> Vec<ResultEntry> {
    input
        .mission_keys
        .iter()
        .enumerate()
        .map(|(mi, (name, key))| {
            entry(
                format!("operability_{key}_pct"),
                format!("operability of mission '{name}'"),
                "%",
                Fmt::Real,
                Some(100.0 * o.r.total[mi]),
                format!("{} criteria", input.case.missions[mi].criteria.len()),
            )
        })
        .collect()
}

/// The rows of the `limiting_hs` table: every group, speed, heading and swept period.
pub(super) fn limit_rows<'a>(
    input: &'a Input,
    o: &'a Output,
    groups: &'a [String],
) -> Vec<LimitRow<'a>> {
    let case = &input.case;
    let rows = &input.criteria.rows;
    let mut out = Vec::new();
    for (g, gname) in groups.iter().enumerate() {
        for (v, Share { value: speed, .. }) in case.speeds.iter().enumerate() {
            for (h, Share { value: heading, .. }) in case.headings.iter().enumerate() {
                for (t, period) in case.periods.iter().enumerate() {
                    if !o.r.columns[t] {
                        continue;
                    }
                    let limit = o.r.limits[g][v][h][t];
                    let governing = limit.governing.map(|ci| {
                        if g == case.missions.len() {
                            format!("{}: {}", rows[ci].mission, rows[ci].label())
                        } else {
                            rows[ci].label()
                        }
                    });
                    out.push(LimitRow {
                        mission: gname,
                        speed: *speed,
                        heading: *heading,
                        period: *period,
                        limit,
                        governing,
                    });
                }
            }
        }
    }
    out
}

/// A radar chart of operability by heading for mission `name` (series, rows and anchor to be
/// set): headings as categories in column A, percentages from 0 to 100.
fn radar_chart(name: &str) -> ChartOut {
    ChartOut {
        kind: ChartKind::Radar,
        title: format!("Operability by heading: {name} (%)"),
        x_title: "heading μ (deg; 0 following, 180 head)".into(),
        y_title: "operability %".into(),
        x_col: 0,
        // a percentage of the time: 0 to 100
        y_range: (Some(0.0), Some(100.0)),
        ..ChartOut::default()
    }
}

/// The headings of the radar charts, sorted: (heading, index of the computed heading,
/// mirrored), with the mirror images 360° − μ of the headings strictly between 0° and 180°
/// when `mirrored`.
fn radar_headings(hd: &[Share], mirrored: bool) -> Vec<(f64, usize, bool)> {
    let mut headings: Vec<(f64, usize, bool)> = hd
        .iter()
        .enumerate()
        .map(|(i, Share { value: h, .. })| (*h, i, false))
        .collect();
    if mirrored {
        for (i, Share { value: h, .. }) in hd.iter().enumerate() {
            if *h > 0.0 && *h < 180.0 {
                headings.push((360.0 - h, i, true));
            }
        }
    }
    headings.sort_by(|a, b| a.0.total_cmp(&b.0));
    headings
}

/// A column of the radar data at `(top, c)`: the mission's required level under the header
/// `<name> required`, on every one of `n` headings.
fn required_column(s: &mut SheetOut, (top, c): (u32, u16), name: &str, level: f64, n: usize) {
    let title = format!("{name} required");
    s.put(top, c, CellOut::new(title.as_str(), Fill::Guidance).bold());
    for k in 0..n {
        s.put(
            top + 1 + k as u32,
            c,
            CellOut::new(level, Fill::Intermediate)
                .format(crate::workbook::format::fixed(level, 1)),
        );
    }
}

/// The radar-chart data: operability by heading, one column per mission and speed, and one
/// radar chart per mission with a series per speed. With headings on 0–180° and every
/// location on the centreline, the other side is drawn mirrored (marked as such).
pub(super) fn chart_sheet(
    groups: &[String],
    required: &[f64],
    sp: &[Share],
    hd: &[Share],
    polar: &[Vec<Vec<f64>>],
    mirrored: bool,
) -> SheetOut {
    let mut s = SheetOut::new("operability_chart");
    let headings = radar_headings(hd, mirrored);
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
        for (v, Share { value: speed, .. }) in sp.iter().enumerate() {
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
                s.put(
                    top + 1 + k as u32,
                    c,
                    CellOut::new(pct, fill).format(crate::workbook::format::fixed(pct, 1)),
                );
            }
            series.push((format!("{speed} kn"), c));
            c += 1;
        }
        // the required level: a dashed circle
        let mut styles = vec![SeriesStyle::Plain; series.len()];
        if let Some(level) = required.get(g).copied().filter(|r| r.is_finite()) {
            required_column(&mut s, (top, c), name, level, headings.len());
            series.push((format!("required {}", trimmed(level, 1)) + " %", c));
            styles.push(SeriesStyle::Criterion);
            c += 1;
        }
        charts.push(ChartOut {
            series,
            styles,
            rows: (top + 1, top + n),
            anchor: (top + 2 + n + 28 * g as u32, 0),
            ..radar_chart(name)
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

/// The `rao_used` table: per speed, heading and ω the motion RAOs at midship.
pub(super) fn rao_table(o: &Output) -> Table {
    let grid = rao_grid();
    let rows = o.raos.iter().flat_map(|(v, h, r)| {
        grid.iter()
            .zip(r)
            .map(move |(w, (we, m))| (*v, *h, *w, *we, *m))
    });
    table("rao_used", RAO_USED_COLUMNS, rows)
}

pub(super) type RaoUsedRow = (f64, f64, f64, f64, Motions);
pub(super) const RAO_USED_COLUMNS: &[Col<RaoUsedRow>] = &[
    Col::new("speed_kn", |r| num(r.0)),
    Col::new("heading_deg", |r| num(r.1)),
    Col::new("omega_rad_s", |r| num(r.2)),
    Col::new("omega_e_rad_s", |r| num(r.3)),
    Col::new("heave_amp_m_m", |r| num(r.4[0].norm())),
    Col::new("pitch_amp_deg_m", |r| num(r.4[1].norm().to_degrees())),
    Col::new("roll_amp_deg_m", |r| num(r.4[2].norm().to_degrees())),
];

/// Charts of the RAOs used against ω, per speed: heave, pitch and roll, a line per heading,
/// drawn from the `rao_used` table (a block of rows per speed and heading, in that order).
pub(super) fn rao_chart_sheet(case: &OperabilityCase, o: &Output) -> SheetOut {
    let source = match case.motions {
        MotionSource::ClosedForm => "closed-form RAOs",
        MotionSource::External(_) => "RAOs of the external table (interpolated, moved to midship)",
    };
    let n = rao_grid().len() as u32;
    let col = |name: &str| {
        RAO_USED_COLUMNS
            .iter()
            .position(|c| c.name == name)
            .unwrap_or(0) as u16
    };
    let per_speed: Vec<f64> = o
        .raos
        .iter()
        .filter(|(s, _, _)| *s == case.speeds[0].value)
        .map(|(_, h, _)| *h)
        .collect();
    let drawn: Vec<f64> = crate::kinds::driver::sheets::chart_headings(&per_speed)
        .into_iter()
        .map(|i| per_speed[i])
        .collect();
    let mut charts = Vec::new();
    for Share { value: speed, .. } in &case.speeds {
        let v = crate::kinds::common::scatter::trimmed(*speed, 3);
        for (title, y, column) in [
            ("Heave", "heave amplitude (m per m)", "heave_amp_m_m"),
            ("Pitch", "pitch amplitude (deg per m)", "pitch_amp_deg_m"),
            ("Roll", "roll amplitude (deg per m)", "roll_amp_deg_m"),
        ] {
            let series = o
                .raos
                .iter()
                .enumerate()
                .filter(|(_, (s, h, _))| s == speed && drawn.contains(h))
                .map(|(b, (_, h, _))| {
                    let first = 1 + b as u32 * n;
                    let label = format!("μ {}°", crate::kinds::common::scatter::trimmed(*h, 4));
                    (label, col(column), (first, first + n - 1))
                })
                .collect();
            charts.push(BlockChart {
                title: format!("{title} RAO at {v} kn"),
                y_title: y.into(),
                x_col: col("omega_rad_s"),
                series,
            });
        }
    }
    let note = format!("The {source} the operability used (centre direction of the spreading, amplitude per metre of wave amplitude, at midship on the centreline) against the wave frequency ω, from the table rao_used (the next sheet, with ω_e beside every ω); a line per heading μ (0° following, 90° beam, 180° head seas; beyond seven headings those on a 45° step, the table holds every one).");
    block_chart_sheet(
        "rao_used_chart",
        &note,
        "rao_used",
        "wave frequency ω (rad/s)",
        charts,
    )
}

/// Limiting Hs against the period, one chart per mission (and "all") and speed with a line
/// per heading, drawn from the `limiting_hs` sheet (rows by mission, speed, heading and
/// swept period); an unbounded limit is a blank cell there, a gap in its line.
pub(super) fn limiting_chart_sheet(
    groups: &[String],
    case: &OperabilityCase,
    r: &Computed,
    pk: &str,
) -> SheetOut {
    let nt = r.columns.iter().filter(|c| **c).count() as u32;
    let (nv, nh) = (case.speeds.len(), case.headings.len());
    let col = |name: &str| {
        limit_columns()
            .iter()
            .position(|c| c.name == name)
            .unwrap_or(0) as u16
    };
    let headings: Vec<f64> = case
        .headings
        .iter()
        .map(|Share { value: h, .. }| *h)
        .collect();
    let drawn = crate::kinds::driver::sheets::chart_headings(&headings);
    let mut charts = Vec::new();
    for (g, name) in groups.iter().enumerate() {
        for (v, Share { value: speed, .. }) in case.speeds.iter().enumerate() {
            let speed = crate::kinds::common::scatter::trimmed(*speed, 3);
            let series = case
                .headings
                .iter()
                .enumerate()
                .filter(|(h, _)| drawn.contains(h))
                .map(|(h, Share { value: heading, .. })| {
                    let first = 1 + ((g * nv + v) * nh + h) as u32 * nt;
                    let label =
                        format!("μ {}°", crate::kinds::common::scatter::trimmed(*heading, 4));
                    (label, col("hs_lim_m"), (first, first + nt - 1))
                })
                .collect();
            charts.push(BlockChart {
                title: format!("Limiting Hs against {pk}: {name}, {speed} kn"),
                y_title: "limiting Hs (m)".into(),
                x_col: col("period_s"),
                series,
            });
        }
    }
    let note = format!("Limiting significant wave height against {pk} for every mission and speed, one line per heading μ (0° following, 90° beam, 180° head seas; beyond seven headings those on a 45° step), from the table limiting_hs (the previous sheet). A gap is an unbounded limit (no criterion limits Hs within 2 × the largest Hs of the scatter); only periods with probability are computed.");
    block_chart_sheet(
        "limiting_hs_chart",
        &note,
        "limiting_hs",
        &format!("{pk} (s)"),
        charts,
    )
}

/// The limiting-Hs table; an unbounded cell stays a blank number cell (no text in a numeric
/// column) with a note saying so, and its governing criterion reads "none within 2 × max Hs".
pub(super) fn limiting_sheet(t: &Table) -> SheetOut {
    let mut s = table_sheet(t, Vec::new());
    for (i, row) in t.rows.iter().enumerate() {
        if matches!(row.get(4), Some(TCell::Blank)) {
            let r = 1 + i as u32;
            s.cells
                .retain(|(rr, c, _)| !(*rr == r && (*c == 4 || *c == 5)));
            s.put(
                r,
                4,
                CellOut::new(TCell::Blank, Fill::Result)
                    .comment("unbounded (> max): no criterion limits Hs within 2 × the largest Hs of the scatter"),
            );
            s.put(r, 5, CellOut::new("none within 2 × max Hs", Fill::Result));
        }
    }
    s
}

/// Per mission and speed, a heading × period grid of the limiting Hs coloured by a scale
/// (red = low, green = high or unbounded).
pub(super) fn grid_sheet(
    groups: &[String],
    case: &OperabilityCase,
    r: &Computed,
    pk: &str,
    cap: f64,
) -> SheetOut {
    let (sp, hd, periods) = (&case.speeds, &case.headings, &case.periods);
    let (columns, limits) = (&r.columns, &r.limits);
    let mut s = SheetOut::new("limiting_hs_grid");
    s.put(0, 0, CellOut::new(format!("Limiting Hs (m) for every mission, speed, heading and {pk}; colour scale from red (0) to green (≥ the largest Hs of the scatter, {:.1} m); a dark green cell without a number = unbounded (> max, see its note); no fill = column without probability (not computed).", cap / 2.0), Fill::Guidance));
    let mut row = 2u32;
    for (g, name) in groups.iter().enumerate() {
        for (v, Share { value: speed, .. }) in sp.iter().enumerate() {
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
            for (h, Share { value: heading, .. }) in hd.iter().enumerate() {
                s.put(row, 0, CellOut::new(*heading, Fill::Guidance).bold());
                for t in 0..periods.len() {
                    if !columns[t] {
                        continue; // no probability in this column: not computed, left blank
                    }
                    let l = limits[g][v][h][t].hs;
                    let frac = l.map_or(1.0, |x| (x / (cap / 2.0)).min(1.0));
                    let step = (frac * 4.0).round() as u8;
                    let cell = match l {
                        Some(x) => CellOut::new(x, Fill::Scale(step))
                            .format(crate::workbook::format::fixed(x, 2)),
                        None => CellOut::new(TCell::Blank, Fill::Scale(4))
                            .comment("unbounded (> max): no criterion limits Hs"),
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
