//! Reading workbooks with calamine into a plain grid of typed cells.

use super::problem::Problem;
use calamine::{open_workbook_auto, Data, Reader, Sheets, Xlsx};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The value of one non-blank cell as stored (never the display format).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A numeric cell (integers are read as numbers).
    Number(f64),
    /// A text cell (never empty or whitespace only: those are blank).
    Text(String),
    /// A boolean cell.
    Bool(bool),
    /// A date or time cell (its serial value).
    Date(f64),
    /// An error cell such as `#DIV/0!`.
    Error(String),
    /// A formula cell without a cached value (the formula text).
    Uncached(String),
}

impl Value {
    /// How the value reads in a message: text quoted, numbers as stored.
    pub fn describe(&self) -> String {
        match self {
            Value::Number(x) => format!("{x}"),
            Value::Text(s) => format!("\"{s}\""),
            Value::Bool(b) => {
                if *b {
                    "TRUE".into()
                } else {
                    "FALSE".into()
                }
            }
            Value::Date(x) => format!("a date ({x})"),
            Value::Error(e) => format!("the error value {e}"),
            Value::Uncached(f) => format!("the formula ={f} without a cached value"),
        }
    }
    /// The value as it is written back into a cell (a copy of the user's sheet, the JSON):
    /// a date as its serial number, an error value and an uncached formula (`=…`) as text.
    pub fn to_out(&self) -> super::write::Out {
        use super::write::Out;
        match self {
            Value::Number(x) | Value::Date(x) => Out::Number(*x),
            Value::Text(t) | Value::Error(t) => Out::Text(t.clone()),
            Value::Bool(b) => Out::Bool(*b),
            Value::Uncached(f) => Out::Text(format!("={f}")),
        }
    }
    /// The text of a text cell, trimmed.
    pub fn text(&self) -> Option<&str> {
        match self {
            Value::Text(s) => Some(s.trim()),
            _ => None,
        }
    }
}

/// One worksheet: its name and non-blank cells by zero-based (row, column).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sheet {
    /// Sheet name as in the workbook.
    pub name: String,
    cells: BTreeMap<(u32, u32), Value>,
    /// Cell comments (notes) by (row, column), from an .xlsx or .xlsm.
    comments: BTreeMap<(u32, u32), String>,
}

impl Sheet {
    /// An empty sheet.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            cells: BTreeMap::new(),
            comments: BTreeMap::new(),
        }
    }
    /// Sets a cell (a blank or whitespace text removes it).
    pub fn set(&mut self, row: u32, col: u32, value: Value) {
        match &value {
            Value::Text(s) if s.trim().is_empty() => {
                self.cells.remove(&(row, col));
            }
            _ => {
                self.cells.insert((row, col), value);
            }
        }
    }
    /// The value at (row, col), `None` when blank.
    pub fn get(&self, row: u32, col: u32) -> Option<&Value> {
        self.cells.get(&(row, col))
    }
    /// The trimmed, lower-cased text at (row, col), if it is a text cell.
    pub fn key_at(&self, row: u32, col: u32) -> Option<String> {
        self.get(row, col)
            .and_then(Value::text)
            .map(str::to_lowercase)
    }
    /// Last used row (zero-based), `None` for an empty sheet.
    pub fn last_row(&self) -> Option<u32> {
        self.cells.keys().map(|k| k.0).max()
    }
    /// Every non-blank cell in row-major order.
    pub fn cells(&self) -> impl Iterator<Item = (&(u32, u32), &Value)> {
        self.cells.iter()
    }
    /// Every cell comment (note) in row-major order.
    pub fn comments(&self) -> impl Iterator<Item = (&(u32, u32), &String)> {
        self.comments.iter()
    }
    /// The comment (note) on (row, col).
    pub fn comment(&self, row: u32, col: u32) -> Option<&str> {
        self.comments.get(&(row, col)).map(String::as_str)
    }
    /// Sets the comment on (row, col) (a blank text removes it).
    pub fn set_comment(&mut self, row: u32, col: u32, text: impl Into<String>) {
        let text = text.into();
        if text.trim().is_empty() {
            self.comments.remove(&(row, col));
        } else {
            self.comments.insert((row, col), text);
        }
    }
    /// True when row `row` is blank in columns `cols`.
    pub fn row_blank(&self, row: u32, cols: impl IntoIterator<Item = u32>) -> bool {
        cols.into_iter().all(|c| self.get(row, c).is_none())
    }
}

/// The most non-empty cells a workbook may hold (all sheets together): about 100 MB of
/// cells in memory. The largest input table (a 100 × 100 scatter, 500 000 CSV rows are read
/// elsewhere) needs far fewer.
pub const MAX_CELLS: usize = 2_000_000;

/// The most text a workbook's cells may hold together, bytes. A cell refers to a shared
/// string, so a small file can repeat one 32 767-character string in every cell; each is a
/// copy in memory, and this bounds them (256 MiB) far above any real input.
pub const MAX_TEXT_BYTES: usize = 256 << 20;

/// The most bytes one part (zip entry) of an .xlsx, .xlsm or .ods may inflate to, counted
/// while it is inflated (the sizes the zip directory declares are not trusted). A sheet of
/// two million cells, the cell limit, is about 100 MB of XML; a few-MB file of white space or
/// of empty rows that inflates to gigabytes is refused before calamine parses it.
pub const MAX_PART_BYTES: u64 = 256 << 20;

/// The most bytes all the parts of a workbook together may inflate to.
pub const MAX_INFLATED_BYTES: u64 = 1 << 30;

/// The most parts (zip entries) a workbook may hold; Excel writes a few dozen.
pub const MAX_PARTS: usize = 10_000;

/// What a workbook may hold: its cells, their text and its inflated parts.
#[derive(Debug, Clone, Copy)]
struct Limits {
    cells: usize,
    text: usize,
    part: u64,
    inflated: u64,
}

const LIMITS: Limits = Limits {
    cells: MAX_CELLS,
    text: MAX_TEXT_BYTES,
    part: MAX_PART_BYTES,
    inflated: MAX_INFLATED_BYTES,
};

/// What the zip pass found: the inflated size of the shared strings, and whether the file
/// carries macros.
#[derive(Debug, Default)]
struct ZipFacts {
    shared_strings: u64,
    macros: bool,
    /// A zip workbook (.xlsx, .xlsm) whose parts were all counted within the limits.
    zip: bool,
}

/// Every part of a zip-based workbook inflated once into nothing, counting its bytes, before
/// calamine reads any of it. A damaged archive or part is left to calamine, whose message
/// names it; a file that is not a zip (an .xls) has nothing to count.
fn zip_facts(path: &Path, limits: Limits) -> Result<ZipFacts, Problem> {
    use std::io::Read;
    let Ok(file) = std::fs::File::open(path) else {
        return Ok(ZipFacts::default());
    };
    let mut file = std::io::BufReader::new(file);
    let mut magic = [0u8; 4];
    if file.read_exact(&mut magic).is_err() || &magic != b"PK\x03\x04" {
        return Ok(ZipFacts::default());
    }
    let Ok(mut archive) = zip::ZipArchive::new(file) else {
        return Ok(ZipFacts::default());
    };
    let name = path.display();
    if archive.len() > MAX_PARTS {
        return Err(Problem::general(format!(
            "{name} holds {} parts (zip entries); a workbook of at most {MAX_PARTS} is read (Excel writes a few dozen)",
            archive.len()
        )));
    }
    let mut facts = ZipFacts::default();
    let mut total = 0u64;
    for i in 0..archive.len() {
        let Ok(mut entry) = archive.by_index(i) else {
            continue;
        };
        let part = entry.name().map(|n| n.to_string()).unwrap_or_default();
        let lower = part.to_ascii_lowercase();
        facts.macros |= lower.ends_with("vbaproject.bin");
        let mut limited = (&mut entry).take(limits.part + 1);
        let Ok(n) = std::io::copy(&mut limited, &mut std::io::sink()) else {
            continue;
        };
        if n > limits.part {
            return Err(Problem::general(format!(
                "{name}: its part '{part}' inflates to more than {} MiB; seakeep reads at most that much of one part (a sheet within the cell limit is far smaller: clear the unused rows and cells, save it again)",
                limits.part >> 20
            )));
        }
        total += n;
        if total > limits.inflated {
            return Err(Problem::general(format!(
                "{name}: its parts inflate to more than {} MiB together; seakeep reads at most that much of a workbook (clear the unused rows and cells, save it again)",
                limits.inflated >> 20
            )));
        }
        if lower == "xl/sharedstrings.xml" {
            facts.shared_strings = n;
        }
    }
    facts.zip = true;
    Ok(facts)
}

/// The cells and text a workbook may still hold.
struct CellBudget {
    limit: usize,
    used: usize,
    text_limit: usize,
    text_used: usize,
}

impl CellBudget {
    /// One more cell on sheet `name`, or the error once a limit is passed.
    fn take(&mut self, name: &str, value: &Value) -> Result<(), Problem> {
        if let Value::Text(t) | Value::Uncached(t) | Value::Error(t) = value {
            self.text_used += t.len();
            if self.text_used > self.text_limit {
                return Err(Problem::sheet(
                    name,
                    format!(
                        "the workbook's cells hold more than {} MiB of text; seakeep reads at most \
                         that much (clear the unused cells or shorten the long texts)",
                        self.text_limit >> 20
                    ),
                ));
            }
        }
        self.used += 1;
        if self.used > self.limit {
            return Err(Problem::sheet(
                name,
                format!(
                    "the workbook holds more than {} non-empty cells; seakeep reads at most \
                     that many (clear the unused cells or move large tables to a CSV side file)",
                    self.limit
                ),
            ));
        }
        Ok(())
    }
}

fn value_of(d: &Data) -> Option<Value> {
    Some(match d {
        Data::Int(i) => Value::Number(*i as f64),
        Data::Float(x) => Value::Number(*x),
        Data::String(s) => Value::Text(s.clone()),
        Data::Bool(b) => Value::Bool(*b),
        Data::DateTime(t) => Value::Date(t.as_f64()),
        Data::DateTimeIso(s) | Data::DurationIso(s) => Value::Text(s.clone()),
        Data::Error(e) => Value::Error(format!("{e}")),
        Data::Empty => return None,
    })
}

/// A sheet that cannot be read: the file is damaged.
fn damaged(file: &Path, sheet: &str, e: &dyn std::fmt::Display) -> Problem {
    Problem::general(format!(
        "{}: the sheet '{sheet}' cannot be read, the file is damaged ({e}); open it in Excel or LibreOffice and save it again",
        file.display()
    ))
}

/// One sheet of an .xlsx, cell by cell (values, and formulas without a cached value).
fn stream_xlsx_sheet<R: std::io::Read + std::io::Seek>(
    file: &Path,
    x: &mut Xlsx<R>,
    name: &str,
    budget: &mut CellBudget,
) -> Result<Sheet, Problem> {
    let unreadable = |e: calamine::XlsxError| damaged(file, name, &e);
    let mut reader = x.worksheet_cells_reader(name).map_err(unreadable)?;
    let mut sheet = Sheet::new(name);
    while let Some(cell) = reader.next_cell_with_formula().map_err(unreadable)? {
        let (row, col) = cell.pos;
        let cached = value_of(&Data::from(cell.value))
            .filter(|v| !matches!(v, Value::Text(t) if t.trim().is_empty()));
        let v = match (cached, cell.formula) {
            (Some(v), _) => v,
            // A formula without a cached value reads as blank: keep it to say so.
            (None, Some(f)) if !f.trim().is_empty() => Value::Uncached(f),
            (None, _) => continue,
        };
        budget.take(name, &v)?;
        sheet.set(row, col, v);
    }
    Ok(sheet)
}

/// Every sheet of an .xls or .ods (calamine builds each sheet's used range).
fn ranged_sheets<R: std::io::Read + std::io::Seek>(
    file: &Path,
    wb: &mut Sheets<R>,
    budget: &mut CellBudget,
) -> Result<Vec<Sheet>, Problem> {
    let mut sheets = Vec::new();
    for name in wb.sheet_names() {
        let range = wb
            .worksheet_range(&name)
            .map_err(|e| damaged(file, &name, &e))?;
        let mut sheet = Sheet::new(name.clone());
        let (r0, c0) = range.start().unwrap_or((0, 0));
        for (r, c, d) in range.used_cells() {
            let Some(v) = value_of(d) else { continue };
            budget.take(&name, &v)?;
            sheet.set(r0 + r as u32, c0 + c as u32, v);
        }
        // Formula cells without a cached value read as blank: find them.
        if let Ok(formulas) = wb.worksheet_formula(&name) {
            let (r0, c0) = formulas.start().unwrap_or((0, 0));
            for (r, c, f) in formulas.used_cells() {
                let (row, col) = (r0 + r as u32, c0 + c as u32);
                if !f.trim().is_empty() && sheet.get(row, col).is_none() {
                    sheet.set(row, col, Value::Uncached(f.clone()));
                }
            }
        }
        sheets.push(sheet);
    }
    Ok(sheets)
}

/// A whole workbook read into memory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Book {
    /// Where it was read from.
    pub path: PathBuf,
    /// Sheets in workbook order.
    pub sheets: Vec<Sheet>,
    /// Side files given with the workbook (e.g. `samples` → a CSV that replaces a sheet).
    pub side_files: std::collections::BTreeMap<String, PathBuf>,
    /// What the reader noticed about the file itself (macros it does not carry), for the
    /// run's warnings.
    pub warnings: Vec<String>,
}

impl Book {
    /// Reads every sheet of an .xlsx, .xlsm, .xls or .ods file.
    ///
    /// # Errors
    /// A missing, empty, unreadable or corrupt file, as one general [`Problem`].
    pub fn open(path: &Path) -> Result<Self, Problem> {
        Self::open_limited(path, LIMITS)
    }

    /// [`Book::open`] with at most `limit` non-empty cells holding at most `text_limit` bytes
    /// of text.
    #[cfg(test)]
    fn open_within(path: &Path, limit: usize, text_limit: usize) -> Result<Self, Problem> {
        Self::open_limited(
            path,
            Limits {
                cells: limit,
                text: text_limit,
                ..LIMITS
            },
        )
    }

    /// [`Book::open`] within `limits`.
    fn open_limited(path: &Path, limits: Limits) -> Result<Self, Problem> {
        let meta = std::fs::metadata(path)
            .map_err(|e| Problem::general(format!("cannot read {}: {e}", path.display())))?;
        if meta.is_dir() {
            return Err(Problem::general(format!(
                "{} is a directory, not a workbook",
                path.display()
            )));
        }
        if meta.len() == 0 {
            return Err(Problem::general(format!(
                "{} is an empty file, not a workbook",
                path.display()
            )));
        }
        // the parts are inflated and counted before calamine holds any of them
        let facts = zip_facts(path, limits)?;
        let wb = open_workbook_auto(path).map_err(|e| {
            Problem::general(format!(
                "{} is not a readable workbook (.xlsx, .xlsm, .xls, .ods): {e}",
                path.display()
            ))
        })?;
        // calamine holds every shared string, used or not: they count against the text
        // budget as the copies in the cells do
        let mut budget = CellBudget {
            limit: limits.cells,
            used: 0,
            text_limit: limits.text,
            text_used: usize::try_from(facts.shared_strings).unwrap_or(usize::MAX),
        };
        if budget.text_used > budget.text_limit {
            return Err(Problem::general(format!(
                "{}: its shared strings hold more than {} MiB of text; seakeep reads at most that much (clear the unused cells and save it again, which drops unused strings)",
                path.display(),
                limits.text >> 20
            )));
        }
        let mut sheets = match wb {
            // .xlsx and .xlsm are streamed cell by cell: a stray cell far outside the
            // tables (ZZ140000) costs one map entry, not a grid of its used range.
            Sheets::Xlsx(mut x) => {
                let mut sheets = Vec::new();
                for name in x.sheet_names() {
                    sheets.push(stream_xlsx_sheet(path, &mut x, &name, &mut budget)?);
                }
                sheets
            }
            mut other => ranged_sheets(path, &mut other, &mut budget)?,
        };
        let mut warnings = Vec::new();
        if facts.zip {
            // the parts are bounded by the zip pass above
            let (comments, left_out) = super::comments::read(path, limits.part);
            for sheet in &mut sheets {
                if let Some(c) = comments.get(&sheet.name) {
                    sheet.comments = c.clone();
                }
            }
            warnings.extend(left_out);
        }
        if facts.macros {
            warnings.push(format!(
                "{} carries macros (VBA); they were not run, and the result workbook (.xlsx) does not carry them",
                path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().to_string())
            ));
        }
        Ok(Self {
            path: path.to_path_buf(),
            sheets,
            side_files: std::collections::BTreeMap::new(),
            warnings,
        })
    }

    /// The sheet whose name matches `name` trimmed and case-insensitively.
    pub fn sheet(&self, name: &str) -> Option<&Sheet> {
        let want = name.trim().to_lowercase();
        self.sheets
            .iter()
            .find(|s| s.name.trim().to_lowercase() == want)
    }
    /// Sheet names in workbook order.
    pub fn sheet_names(&self) -> Vec<&str> {
        self.sheets.iter().map(|s| s.name.as_str()).collect()
    }
}

#[cfg(test)]
#[path = "tests/read.rs"]
mod tests;

/// The workbook a set of written sheets stands for, as the reader would see it once saved
/// (numbers, text and booleans; blanks, formats and notes dropped).
pub fn book_of(sheets: &[super::write::SheetOut], path: PathBuf) -> Book {
    let sheets = sheets
        .iter()
        .map(|s| {
            let mut sheet = Sheet::new(s.name.as_str());
            for (r, c, cell) in &s.cells {
                let v = match &cell.value {
                    super::write::Out::Number(x) => Value::Number(*x),
                    super::write::Out::Text(t) => Value::Text(t.clone()),
                    super::write::Out::Bool(b) => Value::Bool(*b),
                    super::write::Out::Blank => continue,
                };
                sheet.set(*r, u32::from(*c), v);
            }
            sheet
        })
        .collect();
    Book {
        path,
        sheets,
        side_files: Default::default(),
        warnings: Vec::new(),
    }
}
