//! The input document as JSON: the `inputs` of a result document, and a document that stands
//! for a workbook.
//!
//! ```json
//! { "kind": "availability",
//!   "sheets": {
//!     "Main":          { "lpp_m": 88.0, "speed_kn": 38.0, "class_criteria": "HSC safety level 1" },
//!     "Locations":     { "rows": [ { "name": "bow", "kind": "vertical", "x_m": 80.0, "y_m": 0.0, "z_m": 7.5 } ] },
//!     "Scatter diag.": { "gamma": 1.0, "matrix": { "hs_m": [1.0], "tz_s": [6.5], "p": [[1.0]] } },
//!     "Formulas":      { "formulas": [ { "name": "a", "expression": "2 * lpp_m", "unit": "m", "description": "" } ] },
//!     "Variants":      { "rows": [ { "variant": "long", "key": "lpp_m", "value": 100.0 } ] } },
//!   "side_files": { "samples": "maxima.csv" } }
//! ```
//!
//! A relative path in `side_files` is taken relative to the document's folder.
//!
//! A sheet's object holds its parameters by key (only those the user entered; the others
//! take their defaults), `rows` for its list, `matrix` for its scatter diagram (`tp_s`
//! instead of `tz_s` for peak periods) and `formulas` for the `Formulas` sheet.

use crate::kinds::TCell;
use crate::kinds::{pointer_token, InputDoc, MatrixDoc, SheetDoc};
use crate::workbook::Problem;
use serde_json::{json, Map, Value as J};

/// A cell value as JSON (`null` for a blank).
pub fn cell(v: &TCell) -> J {
    match v {
        TCell::Number(x) => json!(x),
        TCell::Text(t) => json!(t),
        TCell::Bool(b) => json!(b),
        TCell::Blank => J::Null,
    }
}

/// The document as JSON.
pub fn to_json(doc: &InputDoc) -> J {
    let mut sheets = Map::new();
    for s in &doc.sheets {
        let mut o = Map::new();
        for (k, v) in &s.params {
            o.insert(k.clone(), cell(v));
        }
        if let Some(rows) = &s.rows {
            let rows: Vec<J> = rows
                .iter()
                .map(|r| J::Object(r.iter().map(|(k, v)| (k.clone(), cell(v))).collect()))
                .collect();
            o.insert("rows".into(), J::Array(rows));
        }
        if let Some(m) = &s.matrix {
            let period = if m.periods_are_tp { "tp_s" } else { "tz_s" };
            o.insert(
                "matrix".into(),
                json!({ "hs_m": m.hs, period: m.periods, "p": m.values }),
            );
        }
        if let Some(fs) = &s.formulas {
            let fs: Vec<J> = fs
                .iter()
                .map(|[n, e, u, d]| json!({ "name": n, "expression": e, "unit": u, "description": d }))
                .collect();
            o.insert("formulas".into(), J::Array(fs));
        }
        sheets.insert(s.name.clone(), J::Object(o));
    }
    let side: Map<String, J> = doc
        .side_files
        .iter()
        .map(|(k, p)| (k.clone(), json!(p.display().to_string())))
        .collect();
    // moved into place (`json!` would copy the sheets, the bulk of the echo)
    let mut out = Map::new();
    out.insert("kind".into(), J::from(doc.kind.clone()));
    out.insert("sheets".into(), J::Object(sheets));
    out.insert("side_files".into(), J::Object(side));
    J::Object(out)
}

/// A problem at a JSON pointer.
fn at(pointer: &str, message: impl std::fmt::Display) -> Problem {
    Problem::general(format!("{pointer}: {message}"))
}

/// A scalar cell from JSON.
fn scalar(v: &J, pointer: &str, problems: &mut Vec<Problem>) -> TCell {
    match v {
        J::Number(n) => match n.as_f64() {
            Some(x) => TCell::Number(x),
            None => {
                problems.push(at(pointer, "a number out of range"));
                TCell::Blank
            }
        },
        J::String(s) => TCell::Text(s.clone()),
        J::Bool(b) => TCell::Bool(*b),
        J::Null => TCell::Blank,
        _ => {
            problems.push(at(pointer, "must be a number, text, true/false or null"));
            TCell::Blank
        }
    }
}

/// A list of numbers from JSON.
fn numbers(v: Option<&J>, pointer: &str, problems: &mut Vec<Problem>) -> Vec<f64> {
    let Some(J::Array(a)) = v else {
        problems.push(at(pointer, "must be an array of numbers"));
        return Vec::new();
    };
    a.iter()
        .enumerate()
        .filter_map(|(i, x)| {
            let x = x.as_f64();
            if x.is_none() {
                problems.push(at(&format!("{pointer}/{i}"), "must be a number"));
            }
            x
        })
        .collect()
}

/// The matrix of a sheet from JSON.
fn matrix(m: &J, pointer: &str, problems: &mut Vec<Problem>) -> Option<MatrixDoc> {
    let J::Object(m) = m else {
        problems.push(at(
            pointer,
            "must be an object with hs_m, tz_s (or tp_s) and p",
        ));
        return None;
    };
    let periods_are_tp = m.contains_key("tp_s");
    let pk = if periods_are_tp { "tp_s" } else { "tz_s" };
    let hs = numbers(m.get("hs_m"), &format!("{pointer}/hs_m"), problems);
    let periods = numbers(m.get(pk), &format!("{pointer}/{pk}"), problems);
    let values = match m.get("p") {
        Some(J::Array(rows)) => rows
            .iter()
            .enumerate()
            .map(|(i, r)| numbers(Some(r), &format!("{pointer}/p/{i}"), problems))
            .collect(),
        _ => {
            problems.push(at(
                &format!("{pointer}/p"),
                "must be an array of rows of numbers",
            ));
            Vec::new()
        }
    };
    // a JSON row has no blank cells to pad it: every row holds one value per period
    for (i, r) in values.iter().enumerate() {
        if r.len() != periods.len() {
            problems.push(at(
                &format!("{pointer}/p/{i}"),
                format!(
                    "holds {} values; the diagram has {} periods ({pk})",
                    r.len(),
                    periods.len()
                ),
            ));
        }
    }
    if values.len() != hs.len() && m.get("p").is_some_and(J::is_array) {
        problems.push(at(
            &format!("{pointer}/p"),
            format!(
                "holds {} rows; the diagram has {} wave heights (hs_m)",
                values.len(),
                hs.len()
            ),
        ));
    }
    Some(MatrixDoc {
        periods_are_tp,
        hs,
        periods,
        values,
    })
}

/// The rows of a list from JSON.
fn rows(v: &J, pointer: &str, problems: &mut Vec<Problem>) -> Vec<Vec<(String, TCell)>> {
    let J::Array(a) = v else {
        problems.push(at(pointer, "must be an array of row objects"));
        return Vec::new();
    };
    a.iter()
        .enumerate()
        .map(|(i, r)| match r {
            J::Object(o) => o
                .iter()
                .map(|(k, v)| {
                    let p = format!("{pointer}/{i}/{}", pointer_token(k));
                    (k.to_lowercase(), scalar(v, &p, problems))
                })
                .collect(),
            _ => {
                problems.push(at(
                    &format!("{pointer}/{i}"),
                    "must be an object (column → value)",
                ));
                Vec::new()
            }
        })
        .collect()
}

/// The formulas of a sheet from JSON.
fn formulas(v: &J, pointer: &str, problems: &mut Vec<Problem>) -> Vec<[String; 4]> {
    let J::Array(a) = v else {
        problems.push(at(
            pointer,
            "must be an array of {name, expression, unit, description}",
        ));
        return Vec::new();
    };
    a.iter()
        .enumerate()
        .map(|(i, f)| {
            let field = |k: &str| match f.get(k) {
                Some(J::String(s)) => s.clone(),
                Some(J::Number(n)) => n.to_string(),
                _ => String::new(),
            };
            if !f.is_object() {
                problems.push(at(&format!("{pointer}/{i}"), "must be an object"));
            }
            [
                field("name"),
                field("expression"),
                field("unit"),
                field("description"),
            ]
        })
        .collect()
}

/// One sheet of an input document (`o`, at JSON pointer `base`): its keys (compared without
/// case, as in a workbook), rows, matrix or formulas.
fn sheet_doc(
    name: &str,
    o: &serde_json::Map<String, J>,
    base: &str,
    problems: &mut Vec<Problem>,
) -> SheetDoc {
    let mut sheet = SheetDoc {
        name: name.to_string(),
        ..SheetDoc::default()
    };
    let mut spelt: Vec<&String> = Vec::new();
    for (k, v) in o {
        let p = format!("{base}/{}", pointer_token(k));
        // keys are case-insensitive too: both spellings named
        if let Some(first) = spelt.iter().find(|x| x.eq_ignore_ascii_case(k)) {
            problems.push(at(
                &p,
                format!("the key '{k}' is the key '{first}' spelt in another case (keys are case-insensitive): give it once"),
            ));
            continue;
        }
        spelt.push(k);
        match k.as_str() {
            "rows" => sheet.rows = Some(rows(v, &p, problems)),
            "matrix" => sheet.matrix = matrix(v, &p, problems),
            "formulas" => sheet.formulas = Some(formulas(v, &p, problems)),
            _ => {
                let c = scalar(v, &p, problems);
                sheet.params.push((k.to_lowercase(), c));
            }
        }
    }
    sheet
}

/// Reads an input document from JSON. Problems name their JSON pointer.
///
/// # Errors
/// A document that is not an object with `kind` and `sheets`, or members of the wrong type.
pub fn from_json(v: &J) -> Result<InputDoc, Vec<Problem>> {
    let mut problems = Vec::new();
    let kind = match v.get("kind") {
        Some(J::String(k)) => k.clone(),
        _ => {
            problems.push(at("/kind", "must be the kind's name, e.g. \"short-term\""));
            String::new()
        }
    };
    let mut doc = InputDoc {
        kind,
        ..InputDoc::default()
    };
    match v.get("sheets") {
        Some(J::Object(sheets)) => {
            let mut names: Vec<&String> = Vec::new();
            for (name, s) in sheets {
                let base = format!("/sheets/{}", pointer_token(name));
                // sheet names are case-insensitive in a workbook: two that differ only in case
                // would be one sheet there, and one of them silently unread here
                if let Some(first) = names.iter().find(|n| n.eq_ignore_ascii_case(name)) {
                    problems.push(at(
                        &base,
                        format!("the sheet '{name}' differs only in case from the sheet '{first}' (sheet names are case-insensitive, as in Excel): give one of them"),
                    ));
                    continue;
                }
                names.push(name);
                let J::Object(o) = s else {
                    problems.push(at(&base, "must be an object"));
                    continue;
                };
                doc.sheets.push(sheet_doc(name, o, &base, &mut problems));
            }
        }
        _ => problems.push(at(
            "/sheets",
            "must be an object: sheet name → its keys, rows, matrix or formulas",
        )),
    }
    if let Some(J::Object(side)) = v.get("side_files") {
        for (k, p) in side {
            match p {
                J::String(s) => doc.side_files.push((k.clone(), s.into())),
                _ => problems.push(at(
                    &format!("/side_files/{}", pointer_token(k)),
                    "must be a path",
                )),
            }
        }
    }
    if problems.is_empty() {
        Ok(doc)
    } else {
        Err(problems)
    }
}

/// A JSON input document laid out as a workbook, with where each cell came from.
#[derive(Debug)]
pub struct JsonInput {
    /// The workbook it stands for (read by the same reader as a file).
    pub book: crate::workbook::Book,
    /// The document.
    pub doc: InputDoc,
    /// (sheet, cell) → JSON pointer.
    pub pointers: crate::kinds::Pointers,
}

impl JsonInput {
    /// The reader's problems located by JSON pointer (`/sheets/Main/lpp_m: …`).
    pub fn relocate(&self, problems: Vec<Problem>) -> Vec<Problem> {
        crate::kinds::relocate(problems, &self.pointers, &self.doc)
    }

    /// A warning's references to cells of the laid-out document as JSON pointers.
    pub fn relocate_text(&self, text: &str) -> String {
        crate::kinds::cells_to_pointers(text, &self.pointers, &self.doc)
    }
}

/// The workbook a JSON input document stands for; `path` names it in messages.
///
/// # Errors
/// See [`from_json`]; an unknown kind.
pub fn book(v: &J, path: std::path::PathBuf) -> Result<JsonInput, Vec<Problem>> {
    let mut doc = from_json(v)?;
    // the same cell budget as a workbook's
    let cells: usize = doc
        .sheets
        .iter()
        .map(|s| {
            s.params.len()
                + s.rows.as_ref().map_or(0, |r| r.iter().map(Vec::len).sum())
                + s.matrix
                    .as_ref()
                    .map_or(0, |m| m.hs.len() * (m.periods.len() + 1))
                + s.formulas.as_ref().map_or(0, |f| 4 * f.len())
        })
        .sum();
    if cells > crate::workbook::read::MAX_CELLS {
        return Err(vec![at(
            "/sheets",
            format!(
                "the document holds {cells} values; at most {} are read (use a side file such as --samples for long tables)",
                crate::workbook::read::MAX_CELLS
            ),
        )]);
    }
    // a side file named relative to the document is found beside it
    if let Some(dir) = path.parent() {
        for (_, p) in &mut doc.side_files {
            if p.is_relative() {
                *p = dir.join(&*p);
            }
        }
    }
    let Some(kind) = crate::kinds::by_name(&doc.kind) else {
        let names: Vec<&str> = crate::kinds::KINDS.iter().map(|k| k.name()).collect();
        return Err(vec![at(
            "/kind",
            format!(
                "'{}' is not a kind (one of: {})",
                doc.kind,
                names.join(", ")
            ),
        )]);
    };
    let specs: Vec<&'static crate::kinds::SheetSpec> = kind
        .sheets()
        .iter()
        .chain([&crate::kinds::VARIANTS_SHEET])
        .collect();
    // a document has no notes sheets to keep: a sheet the kind does not read, or a side
    // file it does not take, would be lost without a word
    let mut problems = Vec::new();
    for s in &doc.sheets {
        if !specs.iter().any(|x| x.name.eq_ignore_ascii_case(&s.name)) {
            let names: Vec<&str> = specs.iter().map(|x| x.name).collect();
            let near = names
                .iter()
                .min_by_key(|n| strsim::levenshtein(&n.to_lowercase(), &s.name.to_lowercase()))
                .map(|n| format!(" (did you mean '{n}'?)"))
                .unwrap_or_default();
            problems.push(at(
                &format!("/sheets/{}", pointer_token(&s.name)),
                format!(
                    "'{}' is not a sheet of the {} kind{near}; its sheets are {}",
                    s.name,
                    kind.name(),
                    names.join(", ")
                ),
            ));
        }
    }
    for (name, _) in &doc.side_files {
        if !kind
            .info()
            .side_inputs
            .iter()
            .any(|x| x.name == name.as_str())
        {
            let owner = crate::kinds::side_inputs()
                .find(|(x, _)| x.name == name.as_str())
                .map_or_else(
                    || "no kind".to_string(),
                    |(_, k)| format!("the {} kind", k.name()),
                );
            problems.push(at(
                &format!("/side_files/{}", pointer_token(name)),
                format!("'{name}' is a side file of {owner}, not of {}", kind.name()),
            ));
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let (book, pointers) = crate::kinds::to_book(&doc, &specs, path);
    Ok(JsonInput {
        book,
        doc,
        pointers,
    })
}

/// The most values (numbers, texts, booleans, nulls, arrays and objects, each counted once)
/// a JSON input document may hold: twice the cell limit, room for the cells and the rows and
/// objects that hold them. Counted while the document is parsed, so a document of empty arrays
/// or of one long number array stops at the limit, not after it has been built in memory.
pub const MAX_JSON_VALUES: usize = 2 * crate::workbook::read::MAX_CELLS;

/// The file at `path` as a buffered reader of at most `limit` bytes, its UTF-8 byte-order
/// mark (Windows editors write one) skipped as in the CSV reader.
fn text_reader(path: &std::path::Path, limit: u64) -> std::io::Result<impl std::io::BufRead> {
    use std::io::{BufRead, Read};
    let file = std::fs::File::open(path)?;
    let mut r = std::io::BufReader::with_capacity(1 << 16, file.take(limit));
    if r.fill_buf()?.starts_with(b"\xef\xbb\xbf") {
        r.consume(3);
    }
    Ok(r)
}

/// Reads a JSON input document from a file.
///
/// The file is parsed once, streaming from the file (its text is never held whole), and
/// the values are counted during the parse ([`MAX_JSON_VALUES`]).
///
/// # Errors
/// The file cannot be read or is not JSON (with its line and column), holds more than
/// [`MAX_JSON_VALUES`] values, or see [`book`].
pub fn open(path: &std::path::Path) -> Result<JsonInput, Vec<Problem>> {
    let name = path.display();
    // the same text budget as a workbook's, checked before the file is read
    let limit = crate::workbook::read::MAX_TEXT_BYTES as u64;
    if let Ok(m) = std::fs::metadata(path) {
        if m.len() > limit {
            return Err(vec![Problem::general(format!(
                "{name} is {} MiB; a JSON input document of at most {} MiB is read",
                m.len() >> 20,
                limit >> 20
            ))]);
        }
    }
    let reader = text_reader(path, limit)
        .map_err(|e| vec![Problem::general(format!("cannot read {name}: {e}"))])?;
    let v: J = parse_strict(reader, MAX_JSON_VALUES).map_err(|e| {
        let e = e.to_string();
        let what = if e.contains("values; at most") {
            "holds too much"
        } else {
            "is not a JSON document"
        };
        vec![Problem::general(format!("{name} {what}: {e}"))]
    })?;
    book(&v, path.to_path_buf())
}

/// JSON text as a value, refusing an object that names a key twice (serde_json would keep
/// the last silently; a workbook's duplicate key is an error too) and a document of more
/// than `max_values` values (counted as they are parsed).
///
/// # Errors
/// Not JSON, a duplicate key or the value past `max_values` (with its line and column).
pub fn parse_strict(reader: impl std::io::Read, max_values: usize) -> Result<J, serde_json::Error> {
    use serde::de::{DeserializeSeed, Deserializer, Error, MapAccess, SeqAccess, Visitor};
    use std::cell::Cell;
    /// The visitor, with the values parsed so far and the limit.
    #[derive(Clone, Copy)]
    struct Strict<'a> {
        count: &'a Cell<usize>,
        max: usize,
    }
    impl Strict<'_> {
        /// One more value, or the error past the limit.
        fn one<E: Error>(self) -> Result<(), E> {
            let n = self.count.get() + 1;
            self.count.set(n);
            if n > self.max {
                return Err(E::custom(format!(
                    "more than {} values; at most that many are read (a long table belongs in a side file such as --samples)",
                    self.max
                )));
            }
            Ok(())
        }
    }
    impl<'de> DeserializeSeed<'de> for Strict<'_> {
        type Value = J;
        fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<J, D::Error> {
            d.deserialize_any(self)
        }
    }
    impl<'de> Visitor<'de> for Strict<'_> {
        type Value = J;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("a JSON value")
        }
        fn visit_bool<E: Error>(self, v: bool) -> Result<J, E> {
            self.one()?;
            Ok(J::Bool(v))
        }
        fn visit_i64<E: Error>(self, v: i64) -> Result<J, E> {
            self.one()?;
            Ok(J::from(v))
        }
        fn visit_u64<E: Error>(self, v: u64) -> Result<J, E> {
            self.one()?;
            Ok(J::from(v))
        }
        fn visit_f64<E: Error>(self, v: f64) -> Result<J, E> {
            self.one()?;
            Ok(serde_json::Number::from_f64(v).map_or(J::Null, J::Number))
        }
        fn visit_str<E: Error>(self, v: &str) -> Result<J, E> {
            self.one()?;
            Ok(J::String(v.to_string()))
        }
        fn visit_string<E: Error>(self, v: String) -> Result<J, E> {
            self.one()?;
            Ok(J::String(v))
        }
        fn visit_unit<E: Error>(self) -> Result<J, E> {
            self.one()?;
            Ok(J::Null)
        }
        fn visit_none<E: Error>(self) -> Result<J, E> {
            self.one()?;
            Ok(J::Null)
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<J, A::Error> {
            self.one()?;
            let mut out = Vec::new();
            while let Some(v) = seq.next_element_seed(self)? {
                out.push(v);
            }
            Ok(J::Array(out))
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<J, A::Error> {
            self.one()?;
            let mut out = Map::new();
            while let Some(k) = map.next_key::<String>()? {
                if out.contains_key(&k) {
                    return Err(A::Error::custom(format!("the key '{k}' is given twice")));
                }
                let v = map.next_value_seed(self)?;
                out.insert(k, v);
            }
            Ok(J::Object(out))
        }
    }
    let count = Cell::new(0);
    let seed = Strict {
        count: &count,
        max: max_values,
    };
    let mut de = serde_json::Deserializer::from_reader(reader);
    let v = seed.deserialize(&mut de)?;
    de.end()?;
    Ok(v)
}

/// The side files a JSON input document names (relative ones resolved beside it), read
/// without checking the rest: the files no output may overwrite, known before any work.
/// Only `side_files` is kept: the rest of the document is skipped as it streams past, so a
/// batch's plan holds no document. Empty when the file cannot be read or parsed (its reader
/// reports that).
pub fn side_files_of(path: &std::path::Path) -> Vec<std::path::PathBuf> {
    /// The one member the plan needs; every other member is skipped unparsed into values.
    #[derive(serde::Deserialize)]
    struct SideFiles {
        #[serde(default)]
        side_files: Map<String, J>,
    }
    // a regular file only (a named pipe would block here; the run refuses it), within the
    // text budget, a byte-order mark skipped
    let limit = crate::workbook::read::MAX_TEXT_BYTES as u64;
    let regular = std::fs::metadata(path).is_ok_and(|m| m.is_file() && m.len() <= limit);
    let Some(doc) = regular
        .then(|| text_reader(path, limit).ok())
        .flatten()
        .and_then(|r| serde_json::from_reader::<_, SideFiles>(r).ok())
    else {
        return Vec::new();
    };
    let dir = path.parent().unwrap_or(std::path::Path::new(""));
    doc.side_files
        .values()
        .filter_map(J::as_str)
        .map(|s| dir.join(s))
        .collect()
}

/// True for a path the CLI reads as a JSON input document (`.json`).
pub fn is_json(path: &std::path::Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}
