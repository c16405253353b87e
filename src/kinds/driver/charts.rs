//! Charts on result tables, declared by column name ([`Chart`]) and drawn by the workbook
//! writer. What a chart draws beyond a table's columns is made here, from the table, as the
//! chart's own data: the criteria's lines ([`Line`]), a series drawn only where another column
//! is not negligible (a phase where its amplitude is), a window of a long time history around
//! its largest value, metres and degrees on separate axes, and no series that is zero
//! throughout.

use super::sheets;
use super::types::{TCell, Table};
use super::units;
use crate::kinds::common::scatter::trimmed;
use crate::workbook::format;
use crate::workbook::write::{self, CellOut, ChartKind, ChartOut, Fill, SeriesStyle, SheetOut};

/// A chart on a table sheet, its axes and series named by column.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Kind.
    pub kind: ChartKind,
    /// Title.
    pub title: String,
    /// X-axis title.
    pub x_title: String,
    /// Y-axis title.
    pub y_title: String,
    /// The column of the x values (categories).
    pub x: &'static str,
    /// (series name, column).
    pub series: Vec<(String, &'static str)>,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Top-left cell (row, column).
    pub anchor: (u32, u16),
    /// Criteria's lines, drawn dashed across the plot.
    pub lines: Vec<Line>,
    /// Draw each series only where this column's |value| is at least [`MASK_SHARE`] of its
    /// largest (a phase is noise where its amplitude is negligible).
    pub masked_by: Option<&'static str>,
    /// Fixed ends of the x axis (`None`: the writer's choice).
    pub x_range: (Option<f64>, Option<f64>),
    /// A window of a long series: `(column, span)` draws the rows within `span` of x around
    /// the row of the column's largest |value| (a few hundred seconds around the largest
    /// roll), from a round number, kept inside the table's x range; a table no longer than
    /// `span` is drawn whole.
    pub window: Option<(&'static str, f64)>,
    /// `(unit, axis title)`: the series whose column has this unit (by its suffix) are drawn
    /// against a secondary y axis on the right with this title (metres beside degrees).
    pub y2: Option<(&'static str, String)>,
}

impl Default for Chart {
    /// A line chart with no series.
    fn default() -> Self {
        Self {
            kind: ChartKind::Lines,
            title: String::new(),
            x_title: String::new(),
            y_title: String::new(),
            x: "",
            series: Vec::new(),
            log_y: false,
            anchor: (1, 0),
            lines: Vec::new(),
            masked_by: None,
            x_range: (None, None),
            window: None,
            y2: None,
        }
    }
}

/// A criterion's line on a chart: a level across the plot or a value up it.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The name in the legend, with its value (`capsize angle 70°`).
    pub name: String,
    /// Where it is drawn.
    pub at: LineAt,
}

/// Where a [`Line`] is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LineAt {
    /// Up the plot at this x (over the y range of the drawn series).
    X(f64),
    /// Across the plot at this y (over the x range drawn).
    Y(f64),
}

impl Line {
    /// A line up the plot at `x`.
    pub fn at_x(name: impl Into<String>, x: f64) -> Self {
        Self {
            name: name.into(),
            at: LineAt::X(x),
        }
    }
    /// A line across the plot at `y`.
    pub fn at_y(name: impl Into<String>, y: f64) -> Self {
        Self {
            name: name.into(),
            at: LineAt::Y(y),
        }
    }
}

/// The share of its largest |value| below which a masking column hides a point: 1 %.
pub const MASK_SHARE: f64 = 0.01;

/// A series drawn from the chart's own data, not from a table column.
#[derive(Debug, Clone, PartialEq)]
struct OwnSeries {
    name: String,
    /// (x, y); `None`: a gap.
    points: Vec<(f64, Option<f64>)>,
    style: SeriesStyle,
}

/// A number as an axis title shows it: at most one decimal, none when it is whole.
fn short(x: f64) -> String {
    trimmed(x, 1)
}

/// A finite number of a table cell.
fn value(c: &TCell) -> Option<f64> {
    match c {
        TCell::Number(x) if x.is_finite() => Some(*x),
        _ => None,
    }
}

/// The smallest and largest of some numbers (`None` when there are none).
fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values.into_iter().fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

impl Chart {
    /// The chart for the sheet of `t` (columns resolved by name, unknown names dropped) and
    /// the series it draws from its own data; `None` when every series is zero throughout.
    fn on(&self, t: &Table) -> Option<(ChartOut, Vec<OwnSeries>)> {
        let col = |name: &str| t.columns.iter().position(|c| c == name);
        let column = |i: usize| -> Vec<Option<f64>> {
            t.rows.iter().map(|r| r.get(i).and_then(value)).collect()
        };
        let x_i = col(self.x).unwrap_or(0);
        let xs = column(x_i);
        let (first, last) = self.rows_drawn(t, &xs);
        let drawn = |v: &[Option<f64>]| -> Vec<(f64, f64)> {
            (first..=last)
                .filter_map(|r| Some((xs.get(r).copied().flatten()?, v.get(r).copied().flatten()?)))
                .collect()
        };
        // every series known, and not zero throughout (a chart of zeros only is no chart)
        let series: Vec<(String, usize, Vec<Option<f64>>)> = self
            .series
            .iter()
            .filter_map(|(n, c)| col(c).map(|i| (n.clone(), i, column(i))))
            .filter(|(_, _, v)| v.iter().any(|y| y.is_some_and(|y| y != 0.0)))
            .collect();
        if series.is_empty() && !self.series.is_empty() {
            return None;
        }
        let style_of = |i: usize| match &self.y2 {
            Some((unit, _)) if units::of_name(&t.columns[i]) == *unit => SeriesStyle::Secondary,
            _ => SeriesStyle::Plain,
        };
        let mut own = Vec::new();
        let mut from_table = Vec::new();
        let mut ys: Vec<f64> = Vec::new();
        let mask = self.masked_by.and_then(col).map(|i| {
            let amp = column(i);
            let largest = (first..=last)
                .filter_map(|r| amp.get(r).copied().flatten())
                .fold(0.0_f64, |m, a| m.max(a.abs()));
            (amp, largest * MASK_SHARE)
        });
        for (name, i, v) in &series {
            ys.extend(drawn(v).iter().map(|p| p.1));
            match &mask {
                Some((amp, floor)) => own.push(OwnSeries {
                    name: name.clone(),
                    points: (first..=last)
                        .filter_map(|r| {
                            let x = xs.get(r).copied().flatten()?;
                            let a = amp.get(r).copied().flatten().unwrap_or(0.0);
                            Some((x, v[r].filter(|_| a.abs() >= *floor && *floor > 0.0)))
                        })
                        .collect(),
                    style: style_of(*i),
                }),
                None => from_table.push((name.clone(), *i as u16, style_of(*i))),
            }
        }
        // (an empty table draws no line: there is no x range to span)
        own.extend(self.line_series(xs.get(first..=last).unwrap_or(&[]), &ys));
        let (x_title, x_range) = self.x_axis(t, &xs, (first, last));
        let out = ChartOut {
            kind: self.kind,
            title: self.title.clone(),
            x_title,
            y_title: self.y_title.clone(),
            x_col: x_i as u16,
            series: from_table.iter().map(|(n, i, _)| (n.clone(), *i)).collect(),
            styles: from_table.iter().map(|(_, _, s)| *s).collect(),
            rows: (first as u32 + 1, last as u32 + 1),
            log_y: self.log_y,
            // beside the table, one column right of its last
            anchor: (self.anchor.0, t.columns.len() as u16 + 1),
            y_range: self.y_range(),
            x_range,
            y2_title: self.y2.as_ref().map(|(_, title)| title.clone()),
            ..ChartOut::default()
        };
        Some((out, own))
    }

    /// The x-axis title and range: as declared, or for a window the part of the table it
    /// shows (`time (s), 250 to 550 of 0 to 660`) over the window's x values.
    fn x_axis(
        &self,
        t: &Table,
        xs: &[Option<f64>],
        (first, last): (usize, usize),
    ) -> (String, (Option<f64>, Option<f64>)) {
        if first == 0 && last + 1 >= t.rows.len() {
            return (self.x_title.clone(), self.x_range);
        }
        let x_at = |r: usize| xs.get(r).copied().flatten();
        let range = (
            self.x_range.0.or(x_at(first)),
            self.x_range.1.or(x_at(last)),
        );
        let at = |r: usize| x_at(r).map_or(String::new(), short);
        let whole = extent(xs.iter().flatten().copied()).unwrap_or((0.0, 0.0));
        let title = format!(
            "{}, {} to {} of {} to {}",
            self.x_title,
            at(first),
            at(last),
            short(whole.0),
            short(whole.1)
        );
        (title, range)
    }

    /// The zero-based first and last table rows drawn: all of them, or the window.
    fn rows_drawn(&self, t: &Table, xs: &[Option<f64>]) -> (usize, usize) {
        let all = (0, t.rows.len().saturating_sub(1));
        let Some((name, span)) = self.window else {
            return all;
        };
        let Some(i) = t.columns.iter().position(|c| c == name) else {
            return all;
        };
        let Some((x_lo, x_hi)) = extent(xs.iter().flatten().copied()) else {
            return all;
        };
        if x_hi - x_lo <= span {
            return all;
        }
        let peak = t
            .rows
            .iter()
            .enumerate()
            .filter_map(|(r, row)| Some((r, row.get(i).and_then(value)?.abs(), xs[r]?)))
            .fold(None, |best: Option<(usize, f64, f64)>, p| match best {
                Some(b) if b.1 >= p.1 => Some(b),
                _ => Some(p),
            });
        let Some((_, _, x_peak)) = peak else {
            return all;
        };
        // from a round number (a step of 1, 2 or 5 × 10ⁿ near a sixth of the span), so that
        // the axis ticks on round numbers
        let raw = span / 6.0;
        let p = 10f64.powf(raw.log10().floor());
        let step = p * [1.0, 2.0, 5.0, 10.0][match raw / p {
            m if m < 2.0 => 0,
            m if m < 5.0 => 1,
            m if m < 10.0 => 2,
            _ => 3,
        }];
        let lo = ((x_peak - span / 2.0) / step).floor() * step;
        let lo = lo.clamp(x_lo, x_hi - span);
        let hi = lo + span;
        let first = xs.iter().position(|x| x.is_some_and(|x| x >= lo));
        let last = xs.iter().rposition(|x| x.is_some_and(|x| x <= hi));
        match (first, last) {
            (Some(a), Some(b)) if a <= b => (a, b),
            _ => all,
        }
    }

    /// The criteria's lines as two-point series: a level from the first to the last x drawn
    /// (or the fixed x range), a value from the bottom to the top of the drawn y values (on a
    /// logarithmic axis from the decade below the smallest positive value; a fixed end of the
    /// y axis where there is one).
    fn line_series(&self, xs: &[Option<f64>], ys: &[f64]) -> Vec<OwnSeries> {
        let x_ext = extent(xs.iter().flatten().copied());
        let y_ext = if self.log_y {
            extent(ys.iter().copied().filter(|y| *y > 0.0))
                .map(|(lo, hi)| (10f64.powf(lo.log10().floor()), hi))
        } else {
            extent(ys.iter().copied()).map(|(lo, hi)| (lo.min(0.0), hi))
        };
        let (y_lo, y_hi) = self.y_range();
        self.lines
            .iter()
            .filter_map(|l| {
                let points = match l.at {
                    LineAt::Y(y) => {
                        let (a, b) = x_ext?;
                        let (a, b) = (self.x_range.0.unwrap_or(a), self.x_range.1.unwrap_or(b));
                        [(a, Some(y)), (b, Some(y))]
                    }
                    LineAt::X(x) => {
                        let (a, b) = y_ext?;
                        let (a, b) = (y_lo.unwrap_or(a), y_hi.unwrap_or(b));
                        [(x, Some(a)), (x, Some(b))]
                    }
                };
                let finite = points
                    .iter()
                    .all(|(x, y)| x.is_finite() && y.is_some_and(f64::is_finite));
                finite.then(|| OwnSeries {
                    name: l.name.clone(),
                    points: points.to_vec(),
                    style: SeriesStyle::Criterion,
                })
            })
            .collect()
    }

    /// Fixed ends of the y axis when every series is a probability (0 to 1; a logarithmic
    /// axis only ends at 1) or a percentage (0 to 100), by the columns' names
    /// ([`super::columns::bounds`]).
    fn y_range(&self) -> (Option<f64>, Option<f64>) {
        let mut bounds = self.series.iter().map(|(_, c)| super::columns::bounds(c));
        let first = bounds.next().flatten();
        match first {
            Some((lo, hi)) if bounds.all(|b| b == first) => {
                (if self.log_y { None } else { Some(lo) }, Some(hi))
            }
            _ => (None, None),
        }
    }
}

/// Tables wider than this get their charts on a sheet of their own, placed before the table,
/// so that the charts are in view when the sheet opens.
const CHARTS_BESIDE_AT_MOST: usize = 8;

/// The names of the sheets [`table_with_charts`] makes for `t`.
pub(super) fn table_sheet_names(t: &Table, charts: &[Chart]) -> Vec<String> {
    // a table without charts is its one sheet (not built for a JSON-only run)
    if charts.is_empty() {
        return vec![t.name.clone()];
    }
    table_with_charts(t, charts, "")
        .into_iter()
        .map(|s| s.name)
        .collect()
}

/// True when a table sheet with its charts beside it prints on one page width at the smallest
/// print scale (a chart is not cut between two pages).
fn fits_beside(sheet: &SheetOut) -> bool {
    write::content_px(sheet) * f64::from(write::MIN_PRINT_SCALE) / 100.0 <= write::PRINT_WIDTH_PX
}

/// The sheets of a result table with charts: the table with its charts beside it when it has
/// at most [`CHARTS_BESIDE_AT_MOST`] columns and the two print on one page width, else a
/// `… charts` sheet before the table with the charts two abreast (one a row when wide). The
/// charts' own data is on the table's sheet, right of everything else, outside the print
/// area.
pub(super) fn table_with_charts(t: &Table, charts: &[Chart], note: &str) -> Vec<SheetOut> {
    let (mut outs, own): (Vec<ChartOut>, Vec<Vec<OwnSeries>>) =
        charts.iter().filter_map(|c| c.on(t)).unzip();
    for c in &mut outs {
        if !note.is_empty() {
            c.title = format!("{} — {note}", c.title);
        }
        if c.kind == ChartKind::Columns {
            c.y_title = format!("{} (axis from 0)", c.y_title);
        }
    }
    let mut sheet = sheets::table_sheet(t, outs);
    if sheet.charts.is_empty() || (t.columns.len() <= CHARTS_BESIDE_AT_MOST && fits_beside(&sheet))
    {
        // right of the table and of the charts beside it
        let col0 = write::used_extent(&sheet).1 + 2;
        let mut charts = std::mem::take(&mut sheet.charts);
        own_data(&mut sheet, col0, &mut charts, own);
        sheet.charts = charts;
        return vec![sheet];
    }
    let mut outs = std::mem::take(&mut sheet.charts);
    let mut chart_sheet = SheetOut::new(format!("{} charts", t.name));
    chart_sheet.put(
        0,
        0,
        CellOut::new(
            if note.is_empty() {
                format!("Charts of the table '{}' (the next sheet)", t.name)
            } else {
                format!("Charts of the table '{}' (the next sheet); {note}", t.name)
            },
            Fill::Guidance,
        ),
    );
    // two abreast (9 default columns apart) unless a chart is wider than that, 16 rows a
    // chart or the chart's height in rows of 20 px and two more
    let per_row = if outs.iter().any(|c| write::chart_size(c).0 > 9 * 64) {
        1
    } else {
        2
    };
    let step = outs
        .iter()
        .map(|c| (write::chart_size(c).1 / 20 + 2).max(16))
        .max()
        .unwrap_or(16);
    for (i, c) in outs.iter_mut().enumerate() {
        c.anchor = (2 + step * (i / per_row) as u32, 9 * (i % per_row) as u16);
        c.data_sheet = Some(t.name.clone());
    }
    let col0 = write::used_extent(&sheet).1 + 2;
    own_data(&mut sheet, col0, &mut outs, own);
    chart_sheet.charts = outs;
    vec![chart_sheet, sheet]
}

/// The width of a column of the charts' own data, characters.
const OWN_DATA_WIDTH: f64 = 16.0;

/// Writes the charts' own series on `sheet` (the data sheet of every chart) from column
/// `col0` (right of what it holds), outside its print area, and adds them to their charts:
/// two columns a series, headed `<chart>: x` and `<chart>: <series>` in the header row, the
/// points below (a gap is a blank cell); the first header's comment says what the block is.
fn own_data(sheet: &mut SheetOut, col0: u16, charts: &mut [ChartOut], own: Vec<Vec<OwnSeries>>) {
    if own.iter().all(Vec::is_empty) {
        return;
    }
    // the print area ends with the last column used before the block
    sheet.print_cols = Some(col0 - 1);
    let mut c = col0;
    for (chart, series) in charts.iter_mut().zip(own) {
        if series.is_empty() {
            continue;
        }
        let n = chart.series.len();
        chart.series_rows = vec![chart.rows; n];
        chart.series_x = vec![chart.x_col; n];
        chart.styles.resize(n, SeriesStyle::Plain);
        let head = write::chart_titles(chart).0;
        for s in series {
            let x_head = CellOut::new(format!("{head}: x"), Fill::Guidance).bold();
            sheet.put(
                0,
                c,
                if c == col0 {
                    x_head.comment("The charts' own data (not printed): the criteria's lines, and the series drawn only in part (a phase where its amplitude is below 1 % of its largest is left blank).")
                } else {
                    x_head
                },
            );
            sheet.put(
                0,
                c + 1,
                CellOut::new(format!("{head}: {}", s.name), Fill::Guidance).bold(),
            );
            // one number format a column, as in the tables
            let xs: Vec<f64> = s.points.iter().map(|p| p.0).collect();
            let ys: Vec<f64> = s.points.iter().map(|p| p.1.unwrap_or(f64::NAN)).collect();
            let (x_formats, y_formats) = (format::column(&xs), format::column(&ys));
            for (k, (x, y)) in s.points.iter().enumerate() {
                let r = 1 + k as u32;
                let cell = CellOut::new(*x, Fill::Intermediate).format(x_formats[k]);
                sheet.put(r, c, cell);
                if let Some(y) = y {
                    let cell = CellOut::new(*y, Fill::Intermediate).format(y_formats[k]);
                    sheet.put(r, c + 1, cell);
                }
            }
            sheet.widths.push((c, OWN_DATA_WIDTH));
            sheet.widths.push((c + 1, OWN_DATA_WIDTH));
            let rows = (1, s.points.len().max(1) as u32);
            chart.series.push((s.name, c + 1));
            chart.series_x.push(c);
            chart.series_rows.push(rows);
            chart.styles.push(s.style);
            c += 2;
        }
    }
}

#[cfg(test)]
#[path = "tests/charts.rs"]
mod tests;
