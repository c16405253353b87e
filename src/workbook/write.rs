//! Writing colour-coded workbooks with rust_xlsxwriter (docs/CONTRACT.md §5). A workbook is described
//! as [`SheetOut`]s of cells with a [`Fill`] role; it is written to a temporary file in the
//! target folder and renamed, so a failed write never leaves a half file.

use rust_xlsxwriter::{
    Chart, ChartType, Color, DocProperties, ExcelDateTime, Format, FormatBorder, Note, Workbook,
    XlsxError,
};
use std::collections::HashMap;
use std::path::Path;

/// The colour code (docs/CONTRACT.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fill {
    /// Light green `#CCFFCC`: input entered by the user.
    Input,
    /// Yellow `#FFFF99`: result of the model.
    Result,
    /// Grey `#D9D9D9`: intermediate quantity, or a default applied by the model.
    Intermediate,
    /// Green `#92D050`: guidance (headings, conventions, hints).
    Guidance,
    /// Light red: a failed check in a result grid.
    Fail,
    /// Light blue: a passed check in a result grid (never the input green).
    Pass,
    /// A five-step colour scale, 0 = red (worst) … 4 = green (best), for result grids.
    Scale(u8),
    /// Light orange `#FFEB9C`: a warning the reader must see (the Summary's warnings).
    Warning,
    /// No fill.
    Plain,
}

impl Fill {
    fn color(self) -> Option<u32> {
        match self {
            Fill::Input => Some(0xCCFFCC),
            Fill::Result => Some(0xFFFF99),
            Fill::Intermediate => Some(0xD9D9D9),
            Fill::Guidance => Some(0x92D050),
            Fill::Fail => Some(0xFFC7CE),
            Fill::Pass => Some(0xBDD7EE),
            Fill::Warning => Some(0xFFEB9C),
            Fill::Scale(step) => Some(match step {
                0 => 0xF8696B,
                1 => 0xFBAA77,
                2 => 0xFFEB84,
                3 => 0xB1D580,
                _ => 0x63BE7B,
            }),
            Fill::Plain => None,
        }
    }
}

/// A value to write.
#[derive(Debug, Clone, PartialEq)]
pub enum Out {
    /// An empty (but possibly filled) cell.
    Blank,
    /// A number.
    Number(f64),
    /// Text.
    Text(String),
    /// A boolean.
    Bool(bool),
}

impl From<f64> for Out {
    fn from(x: f64) -> Self {
        if x.is_finite() {
            Out::Number(x)
        } else {
            Out::Blank
        }
    }
}
impl From<&str> for Out {
    fn from(s: &str) -> Self {
        Out::Text(s.to_string())
    }
}
impl From<String> for Out {
    fn from(s: String) -> Self {
        Out::Text(s)
    }
}
impl From<bool> for Out {
    fn from(b: bool) -> Self {
        Out::Bool(b)
    }
}
impl From<Option<f64>> for Out {
    fn from(x: Option<f64>) -> Self {
        x.map_or(Out::Blank, Out::from)
    }
}

/// One cell to write.
#[derive(Debug, Clone, PartialEq)]
pub struct CellOut {
    /// Value.
    pub value: Out,
    /// Fill role.
    pub fill: Fill,
    /// Bold (headers).
    pub bold: bool,
    /// Number format, e.g. `0.000`.
    pub num_format: Option<&'static str>,
    /// Cell comment (input cells: default, unit, range).
    pub comment: Option<String>,
    /// Format as text (the Expression column of `Formulas`).
    pub text_format: bool,
    /// Text wrapped within the column's width, aligned to the top (long messages).
    pub wrap: bool,
    /// A text cell that links to a file, its path relative to the workbook's folder (the
    /// batch summary's links to each input's results).
    pub link: Option<String>,
}

impl CellOut {
    /// A cell with a value and a fill.
    pub fn new(value: impl Into<Out>, fill: Fill) -> Self {
        Self {
            value: value.into(),
            fill,
            bold: false,
            num_format: None,
            comment: None,
            text_format: false,
            wrap: false,
            link: None,
        }
    }
    /// A link to a file, its path relative to the workbook's folder; the cell's text is
    /// what it shows.
    pub fn link(mut self, path: impl Into<String>) -> Self {
        self.link = Some(path.into());
        self
    }
    /// Bold.
    pub fn bold(mut self) -> Self {
        self.bold = true;
        self
    }
    /// With a number format.
    pub fn format(mut self, f: &'static str) -> Self {
        self.num_format = Some(f);
        self
    }
    /// With a comment.
    pub fn comment(mut self, c: impl Into<String>) -> Self {
        self.comment = Some(c.into());
        self
    }
    /// Formatted as text.
    pub fn as_text(mut self) -> Self {
        self.text_format = true;
        self
    }
    /// Text wrapped within the column's width (a long message reads in the column, not
    /// across the page).
    pub fn wrapped(mut self) -> Self {
        self.wrap = true;
        self
    }
}

/// A chart: series of columns of a sheet against one x column.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartOut {
    /// Chart kind.
    pub kind: ChartKind,
    /// Title.
    pub title: String,
    /// X-axis title.
    pub x_title: String,
    /// Y-axis title.
    pub y_title: String,
    /// Zero-based column of x values (or categories).
    pub x_col: u16,
    /// Series: name and zero-based column.
    pub series: Vec<(String, u16)>,
    /// Zero-based first and last data rows.
    pub rows: (u32, u32),
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Zero-based anchor cell (row, column).
    pub anchor: (u32, u16),
    /// Per series its own rows (first, last), for a long table where each series is a block
    /// of rows; empty: every series spans `rows`.
    pub series_rows: Vec<(u32, u32)>,
    /// The sheet the series are read from (`None`: the chart's own sheet).
    pub data_sheet: Option<String>,
    /// Per series its own column of x values; empty: every series uses `x_col`.
    pub series_x: Vec<u16>,
    /// The chart's size in pixels (`None`: the kind's default, 480 × 288).
    pub size: Option<(u32, u32)>,
    /// Fixed ends of the y axis (`None`: the writer's choice): a probability axis runs 0 to 1
    /// (a logarithmic one ends at 1), a percentage 0 to 100.
    pub y_range: (Option<f64>, Option<f64>),
    /// Fixed ends of the x axis of a line chart (`None`: the writer's choice).
    pub x_range: (Option<f64>, Option<f64>),
    /// The title of a secondary y axis on the right, for the series styled
    /// [`SeriesStyle::Secondary`] (metres beside degrees).
    pub y2_title: Option<String>,
    /// Per series its style; empty or shorter: [`SeriesStyle::Plain`].
    pub styles: Vec<SeriesStyle>,
}

impl Default for ChartOut {
    /// A line chart with no series at (0, 0).
    fn default() -> Self {
        Self {
            kind: ChartKind::Lines,
            title: String::new(),
            x_title: String::new(),
            y_title: String::new(),
            x_col: 0,
            series: Vec::new(),
            rows: (1, 1),
            log_y: false,
            anchor: (0, 0),
            series_rows: Vec::new(),
            data_sheet: None,
            series_x: Vec::new(),
            size: None,
            y_range: (None, None),
            x_range: (None, None),
            y2_title: None,
            styles: Vec::new(),
        }
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SeriesStyle {
    /// A line in the series' colour, against the primary y axis.
    #[default]
    Plain,
    /// A line against the secondary y axis (on the right).
    Secondary,
    /// A criterion's line (a limit, a rule value, a level): dashed, in the series' colour.
    Criterion,
}

/// Chart kinds in use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// x–y lines.
    Lines,
    /// Column chart by category.
    Columns,
    /// Radar chart by category.
    Radar,
}

/// One sheet to write.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SheetOut {
    /// Sheet name.
    pub name: String,
    /// Cells by zero-based (row, column).
    pub cells: Vec<(u32, u16, CellOut)>,
    /// Column widths (characters).
    pub widths: Vec<(u16, f64)>,
    /// Freeze panes at (row, column).
    pub freeze: Option<(u32, u16)>,
    /// Charts.
    pub charts: Vec<ChartOut>,
    /// The sheet the workbook opens on (the first such sheet).
    pub active: bool,
    /// Rows 0..=r repeated at the top of every printed page (a table's header).
    pub print_header: Option<u32>,
    /// A data sheet that few people print: only its first rows are in the print area.
    pub print_rows: Option<u32>,
    /// Only the columns before this one are in the print area (the charts' own data to their
    /// right is not printed).
    pub print_cols: Option<u16>,
    /// Drop-down lists: (row, column, allowed words).
    pub validations: Vec<(u32, u16, Vec<String>)>,
    /// Heat maps: cell ranges (first row, first column, last row, last column) coloured
    /// from white (smallest) through light orange (the median cell) to orange (largest) by a
    /// colour-scale conditional format.
    pub heat_maps: Vec<(u32, u16, u32, u16)>,
    /// Row heights (zero-based row, points) where a row holds wrapped text of several
    /// lines: the readers do not grow a row for its wrapped text on opening.
    pub heights: Vec<(u32, f64)>,
}

impl SheetOut {
    /// An empty sheet.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }
    /// Puts a cell.
    pub fn put(&mut self, row: u32, col: u16, cell: CellOut) {
        self.cells.push((row, col, cell));
    }
    /// A table: a bold header row at `row` and then one row per record, all with `fill`.
    pub fn table(&mut self, row: u32, header: &[String], rows: &[Vec<Out>], fill: Fill) {
        for (c, h) in header.iter().enumerate() {
            self.put(
                row,
                c as u16,
                CellOut::new(h.as_str(), Fill::Guidance).bold(),
            );
        }
        let width = rows
            .iter()
            .map(Vec::len)
            .max()
            .unwrap_or(0)
            .max(header.len());
        let mut formats: Vec<Vec<&'static str>> = Vec::with_capacity(width);
        for c in 0..width {
            let values: Vec<f64> = rows
                .iter()
                .map(|r| match r.get(c) {
                    Some(Out::Number(x)) => *x,
                    _ => f64::NAN,
                })
                .collect();
            formats.push(super::format::column(&values));
        }
        for (i, r) in rows.iter().enumerate() {
            for (c, v) in r.iter().enumerate() {
                let cell = CellOut::new(v.clone(), fill);
                let cell = match v {
                    Out::Number(_) => cell.format(formats[c][i]),
                    _ => cell,
                };
                self.put(row + 1 + i as u32, c as u16, cell);
            }
        }
        self.freeze = Some((row + 1, 0));
        self.print_header = Some(row);
        self.fit_widths();
    }

    /// Input numbers shown as typed: with the decimals they have (up to four: a fraction such
    /// as 1/3 as `0.3333`, not 0.333333333333333; the stored value stays exact), integers in
    /// the General format — never a format with optional decimals (`0.####`), which shows an
    /// integer typed over it as "4.".
    ///
    /// # Examples
    /// ```
    /// use seakeep::workbook::write::{CellOut, Fill, SheetOut};
    /// let mut s = SheetOut::new("Main");
    /// s.put(0, 1, CellOut::new(0.25, Fill::Input));
    /// s.put(1, 1, CellOut::new(1.0 / 3.0, Fill::Input));
    /// s.put(2, 1, CellOut::new(4.0, Fill::Input));
    /// s.show_inputs_as_typed();
    /// let f: Vec<_> = s.cells.iter().map(|c| c.2.num_format).collect();
    /// assert_eq!(f, vec![Some("0.00"), Some("0.0000"), None]);
    /// ```
    pub fn show_inputs_as_typed(&mut self) {
        for (_, _, cell) in self.cells.iter_mut() {
            if let (Out::Number(x), None, Fill::Input | Fill::Intermediate) =
                (&cell.value, cell.num_format, cell.fill)
            {
                if x.fract() != 0.0 && x.is_finite() {
                    cell.num_format = Some(if x.abs() >= 1e-3 {
                        let k = (1..=4)
                            .find(|k| {
                                let y = x * 10f64.powi(*k);
                                (y - y.round()).abs() < 1e-6 * y.abs().max(1.0)
                            })
                            .unwrap_or(4);
                        super::format::decimals(k as usize)
                    } else {
                        super::format::SCIENTIFIC
                    });
                }
            }
        }
    }

    /// Sets every column's width from what it shows: the longest text of at most 60
    /// characters (longer guidance lines overflow into empty neighbours), numbers as their
    /// format shows them, headers included; 6 to 60 characters.
    pub fn fit_widths(&mut self) {
        let mut widths: Vec<usize> = Vec::new();
        for (_, c, cell) in &self.cells {
            let w = match &cell.value {
                Out::Text(t) => {
                    let n = t.chars().count();
                    if n > 60 {
                        continue;
                    }
                    n + usize::from(cell.bold)
                }
                Out::Number(x) => {
                    super::format::shown_width(*x, cell.num_format.unwrap_or("0.000000"))
                }
                Out::Bool(_) => 5,
                Out::Blank => 0,
            };
            let c = usize::from(*c);
            if widths.len() <= c {
                widths.resize(c + 1, 0);
            }
            widths[c] = widths[c].max(w);
        }
        self.widths = widths
            .into_iter()
            .enumerate()
            .filter(|(_, w)| *w > 0)
            .map(|(c, w)| (c as u16, (w + 2).clamp(6, 60) as f64))
            .collect();
    }
}

/// A failure to write the result.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The xlsx writer refused the content.
    #[error("cannot build the workbook: {0}")]
    Xlsx(#[from] XlsxError),
    /// The file could not be written.
    #[error(transparent)]
    Commit(#[from] super::commit::CommitError),
}

/// What sets a cell's look: fill, bold, number format (numbers only), text format, wrap.
type FormatKey = (Fill, bool, Option<&'static str>, bool, bool);

/// The cell formats of a workbook, one per [`FormatKey`] in use.
type Formats = HashMap<FormatKey, Format>;

/// The format key of a cell (`None`: the default look, nothing to set).
fn format_key(cell: &CellOut) -> Option<FormatKey> {
    let num = match cell.value {
        // a boolean takes a format too ("yes";"yes";"no" shows it as a word)
        Out::Number(_) | Out::Bool(_) => cell.num_format,
        _ => None,
    };
    let key = (cell.fill, cell.bold, num, cell.text_format, cell.wrap);
    (cell.fill.color().is_some() || cell.bold || num.is_some() || cell.text_format || cell.wrap)
        .then_some(key)
}

/// The writer's format of a key.
fn format_of(key: FormatKey) -> Format {
    let (fill, bold, num, text, wrap) = key;
    let mut f = Format::new();
    if let Some(c) = fill.color() {
        f = f
            .set_background_color(Color::RGB(c))
            .set_border(FormatBorder::Thin)
            .set_border_color(Color::RGB(0xA6A6A6));
    }
    if bold {
        f = f.set_bold();
    }
    if let Some(n) = num {
        f = f.set_num_format(n);
    }
    if text {
        f = f.set_num_format("@");
    }
    if wrap {
        f = f
            .set_text_wrap()
            .set_align(rust_xlsxwriter::FormatAlign::Top);
    }
    f
}

/// Writes a sheet's cells: every value without a format, then the formats in vertical runs
/// of equal look (one format lookup per run instead of one per cell — the writer hashes a
/// whole format on every lookup), then the notes. A cell put twice keeps its last value.
fn write_cells(
    ws: &mut rust_xlsxwriter::Worksheet,
    cells: &[(u32, u16, CellOut)],
    formats: &mut Formats,
) -> Result<(), XlsxError> {
    // the last cell put at each place, in column-then-row order: bucketed by column (cells
    // are put row by row, so each column's rows are mostly in order already)
    let width = cells
        .iter()
        .map(|c| usize::from(c.1) + 1)
        .max()
        .unwrap_or(0);
    let mut columns: Vec<Vec<usize>> = vec![Vec::new(); width];
    for (i, c) in cells.iter().enumerate() {
        columns[usize::from(c.1)].push(i);
    }
    let mut order: Vec<usize> = Vec::with_capacity(cells.len());
    for mut col in columns {
        if !col.is_sorted_by_key(|&i| cells[i].0) {
            col.sort_by_key(|&i| cells[i].0);
        }
        order.extend(col);
    }
    order.dedup_by(|later, earlier| {
        let (a, b) = (&cells[*later], &cells[*earlier]);
        if (a.0, a.1) == (b.0, b.1) {
            // keep the one put last
            *earlier = (*earlier).max(*later);
            true
        } else {
            false
        }
    });
    for &i in &order {
        let (row, col, cell) = &cells[i];
        match &cell.value {
            Out::Blank => {}
            Out::Number(x) => {
                ws.write_number(*row, *col, *x)?;
            }
            Out::Text(t) => match &cell.link {
                // a relative file link (file:/// with a relative path is written relative)
                Some(path) => {
                    let url = rust_xlsxwriter::Url::new(format!("file:///{path}")).set_text(t);
                    ws.write_url(*row, *col, url)?;
                }
                None => {
                    ws.write_string(*row, *col, t)?;
                }
            },
            // yes/no as an engineer writes them (Excel would show TRUE/FALSE whatever the
            // format); the JSON keeps true/false, and a yes/no input reads back the same
            Out::Bool(b) => {
                ws.write_string(*row, *col, if *b { "yes" } else { "no" })?;
            }
        }
        if let Some(c) = &cell.comment {
            ws.insert_note(
                *row,
                *col,
                &Note::new(c).set_author("seakeep").add_author_prefix(false),
            )?;
        }
    }
    let mut run: Option<(u16, u32, u32, FormatKey)> = None;
    let mut flush = |ws: &mut rust_xlsxwriter::Worksheet,
                     run: Option<(u16, u32, u32, FormatKey)>|
     -> Result<(), XlsxError> {
        if let Some((col, r0, r1, key)) = run {
            let f = formats.entry(key).or_insert_with(|| format_of(key));
            ws.set_range_format(r0, col, r1, col, f)?;
        }
        Ok(())
    };
    for &i in &order {
        let (row, col, cell) = &cells[i];
        let key = format_key(cell);
        run = match (run, key) {
            (Some((c, r0, r1, k)), Some(key)) if c == *col && r1 + 1 == *row && k == key => {
                Some((c, r0, *row, k))
            }
            (prev, key) => {
                flush(ws, prev)?;
                key.map(|k| (*col, *row, *row, k))
            }
        };
    }
    flush(ws, run)
}

/// The size of a chart of a long series (a time history): 960 × 400 px.
const WIDE_CHART: (u32, u32) = (960, 400);

/// True for a line chart of more than 500 points per series (a time history), drawn wide.
fn wide(ch: &ChartOut) -> bool {
    ch.kind == ChartKind::Lines
        && ch.series_rows.is_empty()
        && ch.rows.1.saturating_sub(ch.rows.0) > 500
}

/// The size of a chart, px: as given, else 960 × 400 for a long time history, 640 × 520 for a
/// polar picture (which needs room), 560 × 400 for a chart with criteria's lines (their
/// legend under the plot), 480 × 288 (the writer's default) for any other.
pub fn chart_size(ch: &ChartOut) -> (u32, u32) {
    match ch.size {
        Some(size) => size,
        None if wide(ch) => WIDE_CHART,
        None if ch.kind == ChartKind::Radar => (640, 520),
        // the legend of criteria's lines under the plot takes height
        None if ch.kind == ChartKind::Lines && ch.styles.contains(&SeriesStyle::Criterion) => {
            (560, 400)
        }
        None => (480, 288),
    }
}

/// A chart's title and x-axis title as written: the title up to " — " (one line), the
/// condition after it beside the x-axis title (`roll angle (deg) — capsize at 70°, …`); a
/// title longer than [`MAX_CHART_TITLE`] without " — " moves its last bracketed part there.
///
/// ```
/// use seakeep::workbook::write::{chart_titles, ChartKind, ChartOut};
/// let ch = ChartOut {
///     kind: ChartKind::Lines,
///     title: "Probability that the roll is exceeded — capsize at 70°".into(),
///     x_title: "roll angle (deg)".into(),
///     y_title: "probability".into(),
///     x_col: 0,
///     series: Vec::new(),
///     rows: (1, 2),
///     log_y: true,
///     anchor: (0, 4),
///     series_rows: Vec::new(),
///     data_sheet: None,
///     series_x: Vec::new(),
///     y_range: (None, Some(1.0)),
///     ..ChartOut::default()
/// };
/// assert_eq!(
///     chart_titles(&ch),
///     ("Probability that the roll is exceeded".to_string(), "roll angle (deg) — capsize at 70°".to_string())
/// );
/// ```
pub fn chart_titles(ch: &ChartOut) -> (String, String) {
    let (mut head, mut conditions) = match ch.title.split_once(" — ") {
        Some((head, condition)) => (head.trim(), vec![condition.trim()]),
        None => (ch.title.as_str(), Vec::new()),
    };
    // a head too long for one line ending in a bracketed condition: the bracket goes first
    if head.chars().count() > MAX_CHART_TITLE {
        if let Some((h, bracket)) = head.strip_suffix(')').and_then(|t| t.rsplit_once(" (")) {
            head = h.trim();
            conditions.insert(0, bracket.trim());
        }
    }
    if conditions.is_empty() {
        return (ch.title.clone(), ch.x_title.clone());
    }
    (
        head.to_string(),
        format!("{} — {}", ch.x_title, conditions.join("; ")),
    )
}

/// The longest chart title kept whole on its line, characters (a 12 pt bold line across a
/// 480 px chart); a longer one ending in a bracketed condition moves the condition under the
/// plot.
pub const MAX_CHART_TITLE: usize = 60;

/// A chart of sheet `sheet`.
fn chart(sheet: &str, ch: &ChartOut) -> Chart {
    let mut chart = Chart::new(match ch.kind {
        ChartKind::Lines => ChartType::ScatterStraight,
        ChartKind::Columns => ChartType::Column,
        ChartKind::Radar => ChartType::Radar,
    });
    let (w, h) = chart_size(ch);
    chart.set_width(w).set_height(h);
    if ch.kind == ChartKind::Lines {
        // the x values as they are (0.5, 1860), not in the first data cell's format, and
        // below the plot even where y goes negative
        chart
            .x_axis()
            .set_num_format("General")
            .set_label_position(rust_xlsxwriter::ChartAxisLabelPosition::Low);
    }
    // a one-line title that leaves the plot its room: the condition after " — " goes to the
    // x-axis title, under the plot
    let (title, x_title) = chart_titles(ch);
    chart
        .title()
        .set_name(&title)
        .set_font(rust_xlsxwriter::ChartFont::new().set_bold().set_size(12));
    chart.x_axis().set_name(&x_title);
    chart.y_axis().set_name(&ch.y_title);
    if ch.log_y {
        // decades as 1E-08, not 0.00000001, each of them ticked
        chart
            .y_axis()
            .set_log_base(10)
            .set_major_unit(10.0)
            .set_num_format("0E+00");
    }
    if ch.kind == ChartKind::Columns {
        // bars start at zero: a zoomed axis makes 0.9997 look like half of 1.0000
        chart.y_axis().set_min(0.0);
    }
    if let Some(lo) = ch.y_range.0 {
        chart.y_axis().set_min(lo);
    }
    if let Some(hi) = ch.y_range.1 {
        // a probability never beyond 1 (a logarithmic axis ticks each decade below it)
        chart.y_axis().set_max(hi);
    }
    if let Some(lo) = ch.x_range.0 {
        chart.x_axis().set_min(lo);
    }
    if let Some(hi) = ch.x_range.1 {
        chart.x_axis().set_max(hi);
    }
    if let Some(t) = &ch.y2_title {
        chart.y2_axis().set_name(t);
    }
    add_series(&mut chart, sheet, ch);
    if ch.kind == ChartKind::Lines && ch.styles.contains(&SeriesStyle::Criterion) {
        // the criteria's names are long: under the plot, which keeps the chart's width
        chart
            .legend()
            .set_position(rust_xlsxwriter::ChartLegendPosition::Bottom);
    }
    // a masked series (a phase where its amplitude is negligible) breaks, not drawn to zero
    chart.show_empty_cells_as(rust_xlsxwriter::ChartEmptyCells::Gaps);
    chart
}

/// The series of a chart, read from sheet `sheet` (or the chart's data sheet), each in its
/// style.
fn add_series(chart: &mut Chart, sheet: &str, ch: &ChartOut) {
    let sheet = ch.data_sheet.as_deref().unwrap_or(sheet);
    for (i, (name, col)) in ch.series.iter().enumerate() {
        let (r0, r1) = ch.series_rows.get(i).copied().unwrap_or(ch.rows);
        let x = ch.series_x.get(i).copied().unwrap_or(ch.x_col);
        let series = chart
            .add_series()
            .set_name(name.as_str())
            .set_categories((sheet, r0, x, r1, x))
            .set_values((sheet, r0, *col, r1, *col));
        let style = ch.styles.get(i).copied().unwrap_or_default();
        if style == SeriesStyle::Criterion {
            // wider than a gridline, which a level on a decade lies on
            series.set_format(
                rust_xlsxwriter::ChartLine::new()
                    .set_width(2.25)
                    .set_dash_type(rust_xlsxwriter::ChartLineDashType::Dash),
            );
        } else if wide(ch) {
            // a long time history in thin lines, so that a series drawn over another (a
            // simulation over its measurement) leaves the other visible where they differ
            series.set_format(rust_xlsxwriter::ChartLine::new().set_width(1.0));
        }
        if style == SeriesStyle::Secondary {
            series.set_secondary_axis(true);
        }
    }
}

/// Excel's paper size code of A4.
pub const PAPER_A4: u8 = 9;

/// The width a sheet may take on an A4 page in landscape, in Excel's pixels at 96 dpi: the
/// 988 px between the writer's default margins ((297 mm / 25.4 − 1.4 in) × 96) over 1.34,
/// since LibreOffice lays the same column widths out 4/3 as wide as Excel does (measured: a
/// column of 60.71 characters, 425 px = 4.43 in in Excel, is 5.90 in in LibreOffice's ODS
/// export, and so are the others of the Summary), so that a sheet meant for one page width
/// prints on one in both (with room to spare in Excel).
pub const PRINT_WIDTH_PX: f64 = (297.0 / 25.4 - 1.4) * 96.0 / 1.34;

/// The font size of every cell, pt (the writer's Calibri 11).
pub const FONT_PT: f64 = 11.0;

/// The smallest print scale, %: 64 % of 11 pt is 7.04 pt, the smallest type printed.
pub const MIN_PRINT_SCALE: u16 = 64;

/// The width in pixels of a column `width` characters wide (Excel's rule for Calibri 11: 7 px
/// a character and 5 px of padding, rounded; below one character, 12 px a character).
pub fn column_px(width: f64) -> f64 {
    if width < 1.0 {
        (width * 12.0 + 0.5).floor()
    } else {
        (width * 7.0 + 0.5).floor() + 5.0
    }
}

/// The default column width of a sheet, characters (64 px).
const DEFAULT_WIDTH: f64 = 8.43;

/// The width of column `c` of a sheet, characters.
fn column_width(s: &SheetOut, c: u16) -> f64 {
    s.widths
        .iter()
        .rev()
        .find(|(k, _)| *k == c)
        .map_or(DEFAULT_WIDTH, |(_, w)| *w)
}

/// The last row and column a sheet prints: its cells and the cells its charts cover (rows of
/// 20 px unless set, columns by their widths).
fn print_extent(s: &SheetOut) -> (u32, u16) {
    let (last_row, last_col) = used_extent(s);
    match s.print_cols {
        Some(n) => (last_row, last_col.min(n.saturating_sub(1))),
        None => (last_row, last_col),
    }
}

/// The last row and column a sheet uses: its cells and the cells its charts cover (rows of
/// 20 px unless set, columns by their widths), within Excel's grid.
pub fn used_extent(s: &SheetOut) -> (u32, u16) {
    let row_px = |r: u32| {
        s.heights
            .iter()
            .rev()
            .find(|(k, _)| *k == r)
            .map_or(20.0, |(_, h)| h / 0.75)
    };
    let mut last_row = s.cells.iter().map(|(r, _, _)| *r).max().unwrap_or(0);
    let mut last_col = s.cells.iter().map(|(_, c, _)| *c).max().unwrap_or(0);
    for ch in &s.charts {
        let (w, h) = chart_size(ch);
        let (mut col, mut px) = (ch.anchor.1, 0.0);
        while px < f64::from(w) && col < u16::MAX {
            px += column_px(column_width(s, col));
            col += 1;
        }
        let (mut row, mut py) = (ch.anchor.0, 0.0);
        while py < f64::from(h) && row < u32::MAX {
            py += row_px(row);
            row += 1;
        }
        last_col = last_col.max(col.saturating_sub(1));
        last_row = last_row.max(row.saturating_sub(1));
    }
    // within Excel's grid (a chart near its edge is cut there)
    (last_row.min(1_048_575), last_col.min(16_383))
}

/// The width of what a sheet prints, px: its columns up to the last used one, and each chart
/// from the left edge of its anchor column.
pub fn content_px(s: &SheetOut) -> f64 {
    let width = |c: u16| column_width(s, c);
    let left_of = |c: u16| (0..c).map(|k| column_px(width(k))).sum::<f64>();
    let cells = s
        .cells
        .iter()
        .map(|(_, c, _)| *c)
        .filter(|c| s.print_cols.is_none_or(|n| *c < n))
        .max()
        .map_or(0.0, |c| left_of(c) + column_px(width(c)));
    let charts = s
        .charts
        .iter()
        .map(|c| left_of(c.anchor.1) + f64::from(chart_size(c).0))
        .fold(0.0, f64::max);
    cells.max(charts)
}

/// The print scale of a sheet, %: 100 when it fits the width of an A4 landscape page, else the
/// scale that makes it fit, never below [`MIN_PRINT_SCALE`] (a wider sheet prints across
/// pages in column groups, its key column repeated on each).
pub fn print_scale(s: &SheetOut) -> u16 {
    let w = content_px(s);
    if w <= PRINT_WIDTH_PX {
        return 100;
    }
    ((PRINT_WIDTH_PX / w * 100.0).floor() as u16).max(MIN_PRINT_SCALE)
}

/// Page setup: A4 landscape at [`print_scale`] (an explicit scale, never fit-to-page, so that
/// type never prints below 7 pt); a sheet wider than the page at the smallest scale prints
/// across pages in column groups with its first column repeated on each; the header rows
/// repeated; file, sheet and page in the header and footer; a data sheet's print area limited
/// to its first rows.
fn print_setup(ws: &mut rust_xlsxwriter::Worksheet, s: &SheetOut) -> Result<(), XlsxError> {
    ws.set_landscape();
    ws.set_paper_size(PAPER_A4);
    ws.set_header("&L&F&R&A");
    ws.set_footer("&CPage &P of &N");
    let (last_row, last_col) = print_extent(s);
    let scale = print_scale(s);
    ws.set_print_scale(scale);
    if content_px(s) * f64::from(scale) / 100.0 > PRINT_WIDTH_PX {
        ws.set_repeat_columns(0, 0)?;
    }
    if let Some(r) = s.print_header {
        ws.set_repeat_rows(0, r)?;
    }
    // the print area is the cells and the charts: a long title in the first row does not
    // overflow onto pages of its own (LibreOffice prints overflowing text); a data sheet
    // prints its first rows
    let last_row = s.print_rows.map_or(last_row, |n| n.saturating_sub(1));
    ws.set_print_area(0, 0, last_row, last_col)?;
    if s.active {
        ws.set_active(true);
    }
    Ok(())
}

/// One sheet as a worksheet of the writer.
fn worksheet(s: &SheetOut) -> Result<rust_xlsxwriter::Worksheet, XlsxError> {
    let mut formats: Formats = HashMap::new();
    let mut sheet = rust_xlsxwriter::Worksheet::new();
    let ws = &mut sheet;
    ws.set_name(&s.name)?;
    for (c, w) in &s.widths {
        ws.set_column_width(*c, *w)?;
    }
    write_cells(ws, &s.cells, &mut formats)?;
    for (r, h) in &s.heights {
        ws.set_row_height(*r, *h)?;
    }
    if let Some((r, c)) = s.freeze {
        ws.set_freeze_panes(r, c)?;
    }
    for (r, c, words) in &s.validations {
        let v = rust_xlsxwriter::DataValidation::new()
            .allow_list_strings(&words.iter().map(String::as_str).collect::<Vec<_>>())?;
        ws.add_data_validation(*r, *c, *r, *c, &v)?;
    }
    for &(r0, c0, r1, c1) in &s.heat_maps {
        // white → light orange at the median cell → orange: the rare sea states of the tail
        // stay visible beside the few most frequent ones
        let scale = rust_xlsxwriter::ConditionalFormat3ColorScale::new()
            .set_minimum_color(Color::RGB(0xFFFFFF))
            .set_midpoint_color(Color::RGB(0xFCE4C4))
            .set_maximum_color(Color::RGB(0xF4A300));
        ws.add_conditional_format(r0, c0, r1, c1, &scale)?;
    }
    print_setup(ws, s)?;
    for ch in &s.charts {
        ws.insert_chart(ch.anchor.0, ch.anchor.1, &chart(&s.name, ch))?;
    }
    Ok(sheet)
}

/// Builds the workbook bytes. Document properties are fixed so that regenerated files
/// compare equal.
///
/// # Errors
/// Invalid sheet names or ranges.
pub fn to_bytes(sheets: &[SheetOut]) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    let created = ExcelDateTime::from_ymd(2026, 1, 1)?;
    wb.set_properties(
        &DocProperties::new()
            .set_title("seakeep workbook")
            .set_author("seakeep")
            .set_creation_datetime(&created),
    );
    // Deflate level 2, chosen by measurement (docs/PERFORMANCE.md): 16 % fewer instructions
    // than the default 6 for the short-term example, for files 8–15 % larger.
    wb.set_zip_compression_level(2);
    // The sheets are built in parallel (rayon, each with its own format cache) and added in
    // order: the bytes do not depend on the number of threads.
    use rayon::prelude::*;
    let built: Vec<Result<rust_xlsxwriter::Worksheet, XlsxError>> =
        sheets.par_iter().map(worksheet).collect();
    for ws in built {
        wb.push_worksheet(ws?);
    }
    wb.save_to_buffer()
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename (one
/// output of [`OutputSet`](super::commit::OutputSet)).
///
/// # Errors
/// The folder cannot be written, the path is a directory, or the rename fails.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut set = super::commit::OutputSet::new(&[]);
    set.add(path.to_path_buf(), bytes.to_vec());
    set.commit().map_err(WriteError::from)
}

/// Builds and writes a workbook atomically.
///
/// # Errors
/// See [`to_bytes`] and [`write_atomic`].
pub fn save(path: &Path, sheets: &[SheetOut]) -> Result<(), WriteError> {
    let bytes = to_bytes(sheets)?;
    write_atomic(path, &bytes)
}

/// Excel's limit on the text of a cell, in UTF-16 code units.
pub const MAX_CELL_TEXT: usize = 32_767;
/// Excel's limit on the text of a cell note (what rust_xlsxwriter accepts).
pub const MAX_NOTE_TEXT: usize = 32_767 - 54;
/// Excel's grid: rows and columns of a sheet.
pub const GRID: (u32, u16) = (1_048_576, 16_384);

/// `text` cut so that it and `marker` fit `limit` UTF-16 units, with `marker` appended.
fn shortened(text: &str, limit: usize, marker: &str) -> String {
    let room = limit.saturating_sub(marker.encode_utf16().count());
    let mut used = 0;
    let mut out = String::new();
    for ch in text.chars() {
        used += ch.len_utf16();
        if used > room {
            break;
        }
        out.push(ch);
    }
    out.push_str(marker);
    out
}

/// Makes sheets fit Excel's limits instead of failing to write them: a text longer than a
/// cell holds is cut and marked, a note likewise, and cells beyond the grid are left out.
/// Returns one line per change (for the Log), each saying where the full content is
/// (`full`, e.g. "the JSON document has it in full").
///
/// ```
/// use seakeep::workbook::write::{fit_excel_limits, CellOut, Fill, SheetOut, MAX_CELL_TEXT};
/// let mut s = SheetOut::new("Formulas");
/// s.put(3, 1, CellOut::new("1+".repeat(20_000) + "1", Fill::Input));
/// let notes = fit_excel_limits(std::slice::from_mut(&mut s), "the input has it in full");
/// assert_eq!(notes.len(), 1);
/// assert!(notes[0].starts_with("Formulas!B4: a text of 40001 characters"));
/// # use seakeep::workbook::write::Out;
/// assert!(matches!(&s.cells[0].2.value,
///     Out::Text(t) if t.encode_utf16().count() <= MAX_CELL_TEXT && t.ends_with(']')));
/// ```
pub fn fit_excel_limits(sheets: &mut [SheetOut], full: &str) -> Vec<String> {
    let mut notes = Vec::new();
    for s in sheets.iter_mut() {
        let before = s.cells.len();
        s.cells.retain(|(r, c, _)| *r < GRID.0 && *c < GRID.1);
        let dropped = before - s.cells.len();
        if dropped > 0 {
            notes.push(format!(
                "{}: {dropped} cells beyond Excel's grid ({} rows × {} columns) were left out; {full}",
                s.name, GRID.0, GRID.1
            ));
        }
        let name = &s.name;
        for (r, c, cell) in s.cells.iter_mut() {
            let at = || {
                format!(
                    "{name}!{}",
                    crate::workbook::problem::address(*r, u32::from(*c))
                )
            };
            if let Out::Text(t) = &mut cell.value {
                let n = t.encode_utf16().count();
                if n > MAX_CELL_TEXT {
                    let marker =
                        format!(" … [shortened from {n} characters to fit Excel's cell; {full}]");
                    *t = shortened(t, MAX_CELL_TEXT, &marker);
                    notes.push(format!(
                        "{}: a text of {n} characters was shortened to Excel's cell limit of {MAX_CELL_TEXT}; {full}",
                        at()
                    ));
                }
            }
            if let Some(note) = &mut cell.comment {
                let n = note.encode_utf16().count();
                if n > MAX_NOTE_TEXT {
                    *note = shortened(note, MAX_NOTE_TEXT, " … [shortened]");
                    notes.push(format!(
                        "{}: a cell note of {n} characters was shortened to fit Excel",
                        at()
                    ));
                }
            }
        }
    }
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_print_area_ends_before_print_cols() {
        let mut s = SheetOut::new("t");
        for c in 0..6 {
            s.put(0, c, CellOut::new(1.0, Fill::Result));
        }
        assert_eq!(print_extent(&s), (0, 5));
        let all = content_px(&s);
        s.print_cols = Some(3);
        assert_eq!(print_extent(&s), (0, 2), "columns 0–2 print");
        assert_eq!(used_extent(&s), (0, 5), "all six are used");
        assert!(content_px(&s) < all, "the scale is chosen for what prints");
    }
}
