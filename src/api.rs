//! Running an input from Rust: the one entry point behind the command line, batch runs and
//! the Python package.
//!
//! An [`Input`] is a workbook file, a JSON input document file, or a JSON input document
//! built in memory (the shape of a result document's `inputs`, `seakeep schema --input`),
//! with optional side files (`rao`, `samples`, as the kind declares them). [`run`] reads it
//! with the same reader as the CLI, runs every model and every design variant, and returns
//! a [`Document`]: the results, the JSON v2 document and the result workbook. Every input
//! problem comes back in [`Problems::Invalid`], located by sheet and cell, CSV line or JSON
//! pointer.
//!
//! # Example
//! ```
//! use seakeep::api::{self, Input};
//! use serde_json::json;
//!
//! // A short-term input built in code: the keys not given take their defaults.
//! let input = Input::json(json!({
//!     "kind": "short-term",
//!     "sheets": { "Short_term_stat": {
//!         "lpp_m": 88.0, "breadth_m": 17.1, "draught_m": 2.7,
//!         "block_coefficient": 0.4, "waterplane_coefficient": 0.72,
//!         "gm_m": 2.0, "kg_m": 6.0,
//!         "speed_kn": 38.0, "heading_deg": 150.0, "hs_m": 2.5, "tz_s": 6.5,
//!         "point_x_m": 75.0, "point_z_m": 7.5, "freeboard_m": 4.8 } }
//! }));
//! let doc = api::run(&input)?;
//! let heave = doc.result("heave_rms_m").unwrap_or(f64::NAN);
//! assert!(heave > 0.0 && heave < 2.5 / 2.0, "an RMS heave below Hs/2: {heave}");
//! assert_eq!(doc.json()["results"]["heave_rms_m"], json!(heave));
//! assert_eq!(doc.json()["result_info"]["heave_rms_m"]["unit"], json!("m"));
//!
//! // A bad value is a located problem, not a panic.
//! let mut bad = api::template("short-term")?;
//! bad["sheets"]["Short_term_stat"]["lpp_m"] = json!("abc");
//! let err = api::run(&Input::json(bad)).err();
//! let first = err.as_ref().and_then(|e| e.problems().first()).map(ToString::to_string);
//! assert!(first.is_some_and(|p| p.starts_with("/sheets/Short_term_stat/lpp_m: ")));
//! # Ok::<(), seakeep::api::Problems>(())
//! ```

use crate::engine::formulas::FUNCTIONS;
use crate::engine::registry::models;
use crate::engine::Scalar;
use crate::kinds::driver::Fmt;
use crate::kinds::types::Detail;
use crate::kinds::{self, AnyKind, RunOutput, TCell, KINDS, VERSION};
use crate::workbook::{Book, Problem};
use serde_json::{json, Map, Value as J};
use std::path::{Path, PathBuf};

/// What to run: a file (workbook or `.json` document) or a JSON document in memory, with
/// its side files.
#[derive(Debug, Clone)]
pub struct Input {
    source: Source,
    side_files: Vec<(String, PathBuf)>,
}

#[derive(Debug, Clone)]
enum Source {
    File(PathBuf),
    Json { value: J, name: PathBuf },
}

impl Input {
    /// A workbook (`.xlsx`, `.xlsm`, `.xls`, `.ods`) or a JSON input document (`.json`).
    pub fn file(path: impl Into<PathBuf>) -> Self {
        Self {
            source: Source::File(path.into()),
            side_files: Vec::new(),
        }
    }
    /// A JSON input document in memory; relative side files are found in the current folder.
    pub fn json(value: J) -> Self {
        Self::json_named(value, "input.json")
    }
    /// A JSON input document in memory, named `name` in messages; relative side files are
    /// found in `name`'s folder.
    pub fn json_named(value: J, name: impl Into<PathBuf>) -> Self {
        Self {
            source: Source::Json {
                value,
                name: name.into(),
            },
            side_files: Vec::new(),
        }
    }
    /// Adds a side file (`rao`, `samples`, …), as the CLI's `--rao FILE`.
    #[must_use]
    pub fn side_file(mut self, name: impl Into<String>, path: impl Into<PathBuf>) -> Self {
        self.side_files.push((name.into(), path.into()));
        self
    }
    /// The file, or the name of the document in memory.
    pub fn path(&self) -> &Path {
        match &self.source {
            Source::File(p) => p,
            Source::Json { name, .. } => name,
        }
    }
    /// The side files given.
    pub fn side_files(&self) -> &[(String, PathBuf)] {
        &self.side_files
    }
}

/// Why an input gave no results.
#[derive(Debug, Clone, thiserror::Error)]
pub enum Problems {
    /// The input is invalid: every problem found (CLI exit 2).
    #[error("{} problem(s) in the input{}", problems.len(), first(problems))]
    Invalid {
        /// The kind, when it was recognised.
        kind: Option<&'static str>,
        /// Every problem, located.
        problems: Vec<Problem>,
    },
    /// An internal error: a fault in the computed results, or an output that cannot be
    /// built (CLI exit 1).
    #[error("internal error: {0}")]
    Internal(String),
}

fn first(p: &[Problem]) -> String {
    p.first()
        .map(|p| format!(", first: {p}"))
        .unwrap_or_default()
}

impl Problems {
    /// The located problems (none for an internal error).
    pub fn problems(&self) -> &[Problem] {
        match self {
            Self::Invalid { problems, .. } => problems,
            Self::Internal(_) => &[],
        }
    }
    /// The kind, when it was recognised.
    pub fn kind(&self) -> Option<&'static str> {
        match self {
            Self::Invalid { kind, .. } => *kind,
            Self::Internal(_) => None,
        }
    }
    /// The JSON document of a failed run (`ok: false`, `errors`).
    pub fn to_json(&self, input: &Path) -> J {
        let errors: Vec<J> = match self {
            Self::Invalid { problems, .. } => problems
                .iter()
                .map(|p| serde_json::to_value(p).unwrap_or(J::Null))
                .collect(),
            Self::Internal(m) => {
                vec![json!({"sheet": null, "cell": null, "key": null, "message": m})]
            }
        };
        json!({
            "seakeep": VERSION,
            "schema_version": 2,
            "kind": self.kind(),
            "input": input.display().to_string(),
            "ok": false,
            "warnings": [],
            "errors": errors,
        })
    }
}

/// The outcome of a successful run.
#[derive(Clone)]
pub struct Document {
    kind: &'static dyn AnyKind,
    input: PathBuf,
    /// Whether the input is a file (its SHA-256 goes into the JSON document).
    from_file: bool,
    /// Every file read: the input file and the side files (also those a JSON document names).
    files_read: Vec<PathBuf>,
    output: RunOutput,
}

impl std::fmt::Debug for Document {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Document")
            .field("kind", &self.kind.name())
            .field("input", &self.input)
            .field("results", &self.output.results.len())
            .finish_non_exhaustive()
    }
}

impl Document {
    /// The kind's name (`short-term`, …).
    pub fn kind(&self) -> &'static str {
        self.kind.name()
    }
    /// A scalar result by key (`None` for a key the kind does not have, a result not
    /// available, or a yes/no result: see [`Document::json`] for those).
    pub fn result(&self, key: &str) -> Option<f64> {
        match self.output.results.iter().find(|r| r.key == key)?.value {
            Some(Scalar::Number(x)) => Some(x),
            _ => None,
        }
    }
    /// Every file the run read: the input file (none for a document in memory) and every
    /// side file, also those a JSON document names. No output may be one of them.
    pub fn files_read(&self) -> &[PathBuf] {
        &self.files_read
    }
    /// The warnings (also in the Log sheet and the JSON).
    pub fn warnings(&self) -> &[String] {
        &self.output.warnings
    }
    /// Everything the run produced: results, tables, log, the result workbook's sheets.
    pub fn output(&self) -> &RunOutput {
        &self.output
    }
    /// The JSON v2 document (`seakeep schema`): results with units, tables, warnings, log,
    /// defaults applied, the input echo, criteria and variants.
    pub fn json(&self) -> J {
        success_json(self.kind, &self.input, self.sha256(), &self.output)
    }
    /// The input file's SHA-256, hashed only when the document is asked for (a large input
    /// costs milliseconds); null for a document in memory.
    fn sha256(&self) -> J {
        if self.from_file {
            input_sha256(&self.input)
        } else {
            J::Null
        }
    }
    /// [`Document::json`] serialised as indented JSON text, the same bytes as
    /// `serde_json::to_vec_pretty(&doc.json())`, with the tables (most of a large document)
    /// written straight from the results instead of through a JSON tree.
    ///
    /// # Errors
    /// The document cannot be serialised.
    ///
    /// # Examples
    /// ```
    /// use seakeep::api::{self, Input};
    /// let doc = api::run(&Input::json(api::template("short-term").unwrap())).unwrap();
    /// assert_eq!(doc.json_pretty().unwrap(), serde_json::to_vec_pretty(&doc.json()).unwrap());
    /// ```
    pub fn json_pretty(&self) -> Result<Vec<u8>, serde_json::Error> {
        let tables = &self.output.tables;
        let unique = tables
            .iter()
            .enumerate()
            .all(|(i, t)| tables[..i].iter().all(|u| u.name != t.name));
        if !unique {
            // the tree keeps the last table of a name where the first stood
            return serde_json::to_vec_pretty(&self.json());
        }
        // the input echo written straight from the document where its tree would hold the
        // same members (it is the bulk of the document for an external RAO table)
        let inputs = Some(&self.output.inputs).filter(|d| inputs_writable(d));
        let head = success_head(
            self.kind,
            &self.input,
            self.sha256(),
            &self.output,
            inputs.is_none(),
        );
        pretty_document(&head, &self.output.tables, inputs)
    }
    /// The result workbook as `.xlsx` bytes.
    ///
    /// # Errors
    /// [`Problems::Internal`] when the workbook cannot be built.
    pub fn workbook(&self) -> Result<Vec<u8>, Problems> {
        crate::workbook::write::to_bytes(&self.output.workbook)
            .map_err(|e| Problems::Internal(format!("cannot build the workbook: {e}")))
    }
}

/// Reads and runs an input: results, tables, the JSON document and the result workbook.
///
/// # Errors
/// [`Problems::Invalid`] with every input problem found; [`Problems::Internal`] when the
/// computed results hold a fault (nothing should be written then).
pub fn run(input: &Input) -> Result<Document, Problems> {
    run_with(input, Detail::Full)
}

/// Reads and runs an input and checks its results, building neither tables nor workbook:
/// the warnings of a valid input.
///
/// # Errors
/// As [`run`].
pub fn check(input: &Input) -> Result<Vec<String>, Problems> {
    run_with(input, Detail::Results).map(|d| d.output.warnings)
}

/// [`run`] with the detail wanted: [`Detail::Workbook`] skips the input echo, which only
/// the JSON document shows.
///
/// # Errors
/// As [`run`].
pub fn run_with(input: &Input, detail: Detail) -> Result<Document, Problems> {
    let invalid = |kind, problems| Problems::Invalid { kind, problems };
    // a JSON input document is laid out as a workbook and read by the same reader; its
    // problems are located by JSON pointer
    let mut json_input = match &input.source {
        Source::File(p) if crate::input_json::is_json(p) => {
            Some(crate::input_json::open(p).map_err(|p| invalid(None, p))?)
        }
        Source::File(_) => None,
        Source::Json { value, name } => {
            Some(crate::input_json::book(value, name.clone()).map_err(|p| invalid(None, p))?)
        }
    };
    let mut book = match (&input.source, json_input.as_mut()) {
        (_, Some(j)) => std::mem::take(&mut j.book),
        (Source::File(p), None) => Book::open(p).map_err(|p| invalid(None, vec![p]))?,
        (Source::Json { .. }, None) => return Err(Problems::Internal("no document".into())),
    };
    let kind = kinds::detect(&book).map_err(|p| {
        let p = vec![p];
        invalid(
            None,
            json_input
                .as_ref()
                .map_or_else(|| p.clone(), |j| j.relocate(p.clone())),
        )
    })?;
    for (name, path) in &input.side_files {
        if !kind
            .info()
            .side_inputs
            .iter()
            .any(|s| s.name == name.as_str())
        {
            let owner = kinds::side_inputs()
                .find(|(s, _)| s.name == name.as_str())
                .map_or_else(
                    || format!("no kind ('{name}' is not a side file)"),
                    |(_, k)| format!("the {} kind", k.name()),
                );
            return Err(invalid(
                Some(kind.name()),
                vec![Problem::general(format!(
                    "--{name} applies to {owner}, not to {}",
                    kind.name()
                ))],
            ));
        }
        book.side_files.insert(name.clone(), path.clone());
        if let Some(j) = json_input.as_mut() {
            j.doc.side_files.push((name.clone(), path.clone()));
        }
    }
    let files_read: Vec<PathBuf> = std::iter::once(input.path().to_path_buf())
        .filter(|_| matches!(input.source, Source::File(_)))
        .chain(book.side_files.values().cloned())
        .collect();
    let mut output = kind.run_with(&book, detail).map_err(|p| {
        let p = match &json_input {
            Some(j) => j.relocate(p),
            None => p,
        };
        invalid(Some(kind.name()), p)
    })?;
    // the console's and the JSON's warnings name the document's JSON pointers (the result
    // workbook's Log keeps the cells of its own echo sheets)
    if let Some(j) = &json_input {
        for w in &mut output.warnings {
            *w = j.relocate_text(w);
        }
    }
    if !output.faults.is_empty() {
        return Err(Problems::Internal(format!(
            "please report it with the input: {}",
            output.faults.join("; ")
        )));
    }
    Ok(Document {
        kind,
        input: input.path().to_path_buf(),
        from_file: matches!(input.source, Source::File(_)),
        files_read,
        output,
    })
}

/// The example input of a kind as a JSON input document (what `seakeep template KIND
/// --json` writes).
///
/// # Errors
/// An unknown kind ([`Problems::Invalid`]).
pub fn template(kind: &str) -> Result<J, Problems> {
    let Some(k) = kinds::by_name(kind) else {
        return Err(Problems::Invalid {
            kind: None,
            problems: vec![unknown_kind(kind)],
        });
    };
    let book =
        crate::workbook::read::book_of(&k.template(), PathBuf::from(format!("{}.xlsx", k.name())));
    let out = k.run_with(&book, Detail::Full).map_err(|p| {
        Problems::Internal(format!(
            "the template does not run: {}",
            p.first().map(ToString::to_string).unwrap_or_default()
        ))
    })?;
    Ok(crate::input_json::to_json(&out.inputs))
}

/// The problem of a name that is not a kind.
pub fn unknown_kind(kind: &str) -> Problem {
    let known: Vec<&str> = KINDS.iter().map(|k| k.name()).collect();
    Problem::general(format!(
        "unknown kind '{kind}'; the kinds are {}",
        known.join(", ")
    ))
}

/// Kinds, models, keys and plugin-formula functions (`seakeep models --json`).
pub fn models_json() -> J {
    let kinds_json: Vec<J> = KINDS
        .iter()
        .map(|k| {
            json!({
                "kind": k.name(),
                "signature_sheet": k.signature(),
                "implemented": true,
                "models": k.models(),
                "input_keys": kinds::schema::input_keys(k.sheets()),
                "result_keys": k.result_keys(),
                "side_inputs": k.info().side_inputs.iter().map(|s| format!("--{}", s.name)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let models_json: Vec<J> = models()
        .map(|m| json!({"id": m.id(), "title": m.title(), "spec": m.spec(), "tags": m.tags(), "used_by": used_by(m.id()), "implementation": m.implementation()}))
        .collect();
    let functions: Vec<J> = FUNCTIONS
        .iter()
        .map(|(f, d)| json!({"function": f, "description": d}))
        .collect();
    json!({"seakeep": VERSION, "kinds": kinds_json, "models": models_json, "functions": functions})
}

/// The kinds that call a model (derived from the kinds' model lists).
fn used_by(model: &str) -> Vec<&'static str> {
    KINDS
        .iter()
        .filter(|k| k.models().contains(&model))
        .map(|k| k.name())
        .collect()
}

fn scalar_json(v: Option<Scalar>) -> J {
    match v {
        Some(Scalar::Number(x)) if x.is_finite() => json!(x),
        Some(Scalar::Bool(b)) => json!(b),
        _ => J::Null,
    }
}

/// The JSON document of a successful run (docs/CONTRACT.md §3).
fn success_json(kind: &dyn AnyKind, input: &Path, sha256: J, r: &RunOutput) -> J {
    let mut doc = success_head(kind, input, sha256, r, true);
    let mut tables = Map::new();
    for t in &r.tables {
        let rows: Vec<J> = t
            .rows
            .iter()
            .map(|row| J::Array(row.iter().map(crate::input_json::cell).collect()))
            .collect();
        tables.insert(
            t.name.to_string(),
            json!({ "columns": t.columns, "rows": rows }),
        );
    }
    // the key is in place already (insertion order is kept): only its value changes
    doc["tables"] = J::Object(tables);
    doc
}

/// The indent level of a table's `rows` member in the document (document → `tables` →
/// table → `rows`): its rows stand one level deeper, their cells two.
const ROWS_LEVEL: usize = 3;
/// A table of at least this many rows is written in parallel, [`ROWS_CHUNK`] rows a task.
const PARALLEL_ROWS: usize = 512;
/// Rows per task of a table written in parallel.
const ROWS_CHUNK: usize = 256;

/// `level` indents of two spaces, as `serde_json`'s pretty printer writes them.
fn indent(out: &mut Vec<u8>, level: usize) {
    out.extend(std::iter::repeat_n(b' ', 2 * level));
}

/// The success document's text as `serde_json::to_vec_pretty` writes [`success_json`],
/// without building the tables' JSON tree: the head (every member but the tables) by
/// serde_json with `tables` null, then the tables written in its place, a long table's rows
/// in parallel (chunks joined in order, so the text does not depend on the number of
/// threads). Tables must have distinct names (the tree keeps one table of a name).
fn pretty_document(
    head: &J,
    tables: &[kinds::types::Table],
    inputs: Option<&crate::kinds::inputs::InputDoc>,
) -> Result<Vec<u8>, serde_json::Error> {
    let text = serde_json::to_vec_pretty(head)?;
    // A raw line break never stands inside a pretty-printed string (it is escaped there), so
    // these are the top-level members and nothing else.
    let find = |member: &[u8]| -> Result<usize, serde_json::Error> {
        text.windows(member.len())
            .position(|w| w == member)
            .map(|at| at + member.len() - b"null".len())
            .ok_or_else(|| serde::ser::Error::custom("the document head lacks a member"))
    };
    let mut holes = vec![(find(b"\n  \"tables\": null")?, true)];
    if inputs.is_some() {
        holes.push((find(b"\n  \"inputs\": null")?, false));
    }
    holes.sort_unstable();
    let rows: usize = tables.iter().map(|t| t.rows.len()).sum();
    let mut out = Vec::with_capacity(text.len() + rows * 96);
    let mut from = 0;
    for (at, is_tables) in holes {
        out.extend_from_slice(&text[from..at]);
        match (is_tables, inputs) {
            (true, _) => pretty_tables(&mut out, tables)?,
            (false, Some(doc)) => pretty_inputs(&mut out, doc)?,
            (false, None) => out.extend_from_slice(b"null"),
        }
        from = at + b"null".len();
    }
    out.extend_from_slice(&text[from..]);
    Ok(out)
}

/// Whether the input echo can be written straight from the document as its JSON tree
/// ([`crate::input_json::to_json`]) writes it: distinct sheet names, distinct keys in each
/// sheet and each row, and no parameter named as a member the echo adds (a JSON object keeps
/// one member of a name).
fn inputs_writable(doc: &crate::kinds::inputs::InputDoc) -> bool {
    fn distinct<'a>(keys: impl Iterator<Item = &'a str>) -> bool {
        let mut seen = std::collections::HashSet::new();
        keys.into_iter().all(|k| seen.insert(k))
    }
    let side = doc.side_files.iter().map(|(k, _)| k.as_str());
    distinct(doc.sheets.iter().map(|s| s.name.as_str()))
        && distinct(side)
        && doc.sheets.iter().all(|s| {
            distinct(s.params.iter().map(|(k, _)| k.as_str()))
                && s.params
                    .iter()
                    .all(|(k, _)| !matches!(k.as_str(), "rows" | "matrix" | "formulas"))
                && s.rows
                    .iter()
                    .flatten()
                    .all(|r| distinct(r.iter().map(|(k, _)| k.as_str())))
        })
}

/// `value` pretty-printed with its members at `level` + 1 (its lines indented by `level`).
fn pretty_value_at(out: &mut Vec<u8>, value: &J, level: usize) -> Result<(), serde_json::Error> {
    for b in serde_json::to_vec_pretty(value)? {
        out.push(b);
        if b == b'\n' {
            indent(out, level);
        }
    }
    Ok(())
}

/// A member's separator: a line break after the object's opening brace or after a comma, then
/// the member's indent.
fn member(out: &mut Vec<u8>, first: bool, level: usize) {
    out.extend_from_slice(if first { b"\n" } else { b",\n" });
    indent(out, level);
}

/// Closes an array or object (`bracket`) whose members were written one per line: a new line,
/// the indentation of `level`, the bracket.
fn close(out: &mut Vec<u8>, level: usize, bracket: u8) {
    out.push(b'\n');
    indent(out, level);
    out.push(bracket);
}

/// A scalar cell as [`crate::input_json::cell`] makes it (a non-finite number is null), written
/// by serde_json itself so that it reads as the tree writes it.
fn pretty_cell(out: &mut Vec<u8>, c: &TCell) -> Result<(), serde_json::Error> {
    match c {
        TCell::Number(x) if x.is_finite() => serde_json::to_writer(&mut *out, x),
        TCell::Number(_) | TCell::Blank => {
            out.extend_from_slice(b"null");
            Ok(())
        }
        TCell::Text(t) => serde_json::to_writer(&mut *out, t),
        TCell::Bool(b) => serde_json::to_writer(&mut *out, b),
    }
}

/// The document's `inputs` member at level 1, as the pretty printer writes
/// [`crate::input_json::to_json`]; a long list's rows in parallel, joined in order.
fn pretty_inputs(
    out: &mut Vec<u8>,
    doc: &crate::kinds::inputs::InputDoc,
) -> Result<(), serde_json::Error> {
    out.push(b'{');
    member(out, true, 2);
    out.extend_from_slice(b"\"kind\": ");
    serde_json::to_writer(&mut *out, &doc.kind)?;
    member(out, false, 2);
    out.extend_from_slice(b"\"sheets\": ");
    if doc.sheets.is_empty() {
        out.extend_from_slice(b"{}");
    } else {
        out.push(b'{');
        for (i, s) in doc.sheets.iter().enumerate() {
            member(out, i == 0, 3);
            serde_json::to_writer(&mut *out, &s.name)?;
            out.extend_from_slice(b": ");
            pretty_sheet(out, s)?;
        }
        close(out, 2, b'}');
    }
    member(out, false, 2);
    out.extend_from_slice(b"\"side_files\": ");
    let side: Map<String, J> = doc
        .side_files
        .iter()
        .map(|(k, p)| (k.clone(), json!(p.display().to_string())))
        .collect();
    pretty_value_at(out, &J::Object(side), 2)?;
    close(out, 1, b'}');
    Ok(())
}

/// One sheet of the input echo, its members at level 4.
fn pretty_sheet(
    out: &mut Vec<u8>,
    s: &crate::kinds::inputs::SheetDoc,
) -> Result<(), serde_json::Error> {
    let mut first = true;
    let mut next = |out: &mut Vec<u8>, key: &str| -> Result<(), serde_json::Error> {
        if first {
            out.push(b'{');
        }
        member(out, first, 4);
        first = false;
        serde_json::to_writer(&mut *out, key)?;
        out.extend_from_slice(b": ");
        Ok(())
    };
    for (k, v) in &s.params {
        next(out, k)?;
        pretty_cell(out, v)?;
    }
    if let Some(rows) = &s.rows {
        next(out, "rows")?;
        if rows.is_empty() {
            out.extend_from_slice(b"[]");
        } else {
            out.push(b'[');
            chunked(out, rows, 256, pretty_records)?;
            close(out, 4, b']');
        }
    }
    if let Some(m) = &s.matrix {
        next(out, "matrix")?;
        let period = if m.periods_are_tp { "tp_s" } else { "tz_s" };
        let value = json!({ "hs_m": m.hs, period: m.periods, "p": m.values });
        pretty_value_at(out, &value, 4)?;
    }
    if let Some(fs) = &s.formulas {
        next(out, "formulas")?;
        let value: Vec<J> = fs
            .iter()
            .map(|[n, e, u, d]| json!({ "name": n, "expression": e, "unit": u, "description": d }))
            .collect();
        pretty_value_at(out, &J::Array(value), 4)?;
    }
    if first {
        out.extend_from_slice(b"{}");
    } else {
        close(out, 3, b'}');
    }
    Ok(())
}

/// List rows (from index `first` of their list) as objects at level 5 of the input echo.
fn pretty_records(
    out: &mut Vec<u8>,
    rows: &[Vec<(String, TCell)>],
    first: usize,
) -> Result<(), serde_json::Error> {
    pretty_items(out, rows, first, 5, *b"{}", |out, (k, v)| {
        serde_json::to_writer(&mut *out, k)?;
        out.extend_from_slice(b": ");
        pretty_cell(out, v)
    })
}

/// Items `items` (from index `first` of their array) at `level`, each an array or an object
/// (`brackets`) with its members one per line at `level` + 1, each written by `write`: as
/// the pretty printer writes them, each item on a new line after a comma (none before the
/// array's first item), an empty item as `[]` or `{}`.
fn pretty_items<T>(
    out: &mut Vec<u8>,
    items: &[Vec<T>],
    first: usize,
    level: usize,
    brackets: [u8; 2],
    write: impl Fn(&mut Vec<u8>, &T) -> Result<(), serde_json::Error>,
) -> Result<(), serde_json::Error> {
    for (i, item) in items.iter().enumerate() {
        member(out, first + i == 0, level);
        if item.is_empty() {
            out.extend_from_slice(&brackets);
            continue;
        }
        out.push(brackets[0]);
        for (j, x) in item.iter().enumerate() {
            member(out, j == 0, level + 1);
            write(out, x)?;
        }
        close(out, level, brackets[1]);
    }
    Ok(())
}

/// The `tables` object at level 1: name → { columns, rows }.
fn pretty_tables(
    out: &mut Vec<u8>,
    tables: &[kinds::types::Table],
) -> Result<(), serde_json::Error> {
    if tables.is_empty() {
        out.extend_from_slice(b"{}");
        return Ok(());
    }
    out.push(b'{');
    for (i, t) in tables.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"\n" } else { b",\n" });
        indent(out, ROWS_LEVEL - 1);
        serde_json::to_writer(&mut *out, &t.name)?;
        out.extend_from_slice(b": {\n");
        indent(out, ROWS_LEVEL);
        out.extend_from_slice(b"\"columns\": ");
        pretty_strings(out, &t.columns, ROWS_LEVEL)?;
        out.extend_from_slice(b",\n");
        indent(out, ROWS_LEVEL);
        out.extend_from_slice(b"\"rows\": ");
        if t.rows.is_empty() {
            out.extend_from_slice(b"[]");
        } else {
            out.push(b'[');
            chunked(out, &t.rows, 96, pretty_rows)?;
            close(out, ROWS_LEVEL, b']');
        }
        close(out, ROWS_LEVEL - 1, b'}');
    }
    close(out, ROWS_LEVEL - 2, b'}');
    Ok(())
}

/// An array of strings whose member stands at `level`.
fn pretty_strings(
    out: &mut Vec<u8>,
    items: &[String],
    level: usize,
) -> Result<(), serde_json::Error> {
    if items.is_empty() {
        out.extend_from_slice(b"[]");
        return Ok(());
    }
    out.push(b'[');
    for (i, c) in items.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"\n" } else { b",\n" });
        indent(out, level + 1);
        serde_json::to_writer(&mut *out, c)?;
    }
    close(out, level, b']');
    Ok(())
}

/// Rows `rows` (from index `first` of their table) as the pretty printer writes them inside
/// the table's `rows` array: each on a new line after a comma (none before the table's first
/// row), its cells one per line, each cell as [`crate::input_json::cell`] makes it.
fn pretty_rows(
    out: &mut Vec<u8>,
    rows: &[Vec<TCell>],
    first: usize,
) -> Result<(), serde_json::Error> {
    pretty_items(out, rows, first, ROWS_LEVEL + 1, *b"[]", pretty_cell)
}

/// `items` written by `write(out, part, index of its first item)`: at least [`PARALLEL_ROWS`]
/// of them in parallel chunks of [`ROWS_CHUNK`] (about `bytes` bytes an item) joined in order,
/// so that the text does not depend on the number of threads; fewer in one go.
fn chunked<T: Sync>(
    out: &mut Vec<u8>,
    items: &[T],
    bytes: usize,
    write: impl Fn(&mut Vec<u8>, &[T], usize) -> Result<(), serde_json::Error> + Sync,
) -> Result<(), serde_json::Error> {
    use rayon::prelude::*;
    if items.len() < PARALLEL_ROWS {
        return write(out, items, 0);
    }
    let chunks: Vec<Vec<u8>> = items
        .par_chunks(ROWS_CHUNK)
        .enumerate()
        .map(|(k, c)| {
            let mut o = Vec::with_capacity(c.len() * bytes);
            write(&mut o, c, k * ROWS_CHUNK).map(|()| o)
        })
        .collect::<Result<_, _>>()?;
    for c in &chunks {
        out.extend_from_slice(c);
    }
    Ok(())
}

/// The success document in the document's key order, with `tables` a placeholder (null), and
/// `inputs` too unless `with_inputs`.
fn success_head(
    kind: &dyn AnyKind,
    input: &Path,
    sha256: J,
    r: &RunOutput,
    with_inputs: bool,
) -> J {
    let mut results = Map::new();
    for e in &r.results {
        let v = match (e.format == Fmt::Count, e.value) {
            (true, Some(Scalar::Number(x))) if x.fract() == 0.0 => json!(x as i64),
            _ => scalar_json(e.value),
        };
        results.insert(e.key.clone(), v);
    }
    let mut result_info = Map::new();
    let mut expected = Map::new();
    for e in &r.results {
        result_info.insert(
            e.key.clone(),
            json!({ "unit": e.unit, "description": e.quantity, "format": e.format.name() }),
        );
        if let Some(x) = e.expected {
            expected.insert(e.key.clone(), json!(x));
        }
    }
    let log: Vec<J> = r
        .warnings
        .iter()
        .map(|w| json!({ "level": "warning", "message": w }))
        .chain(
            r.log
                .iter()
                .map(|l| json!({ "level": "info", "message": l })),
        )
        .collect();
    // The members moved into place: `json!` would copy each value it is given (through
    // `to_value`), the input echo of an external RAO table among them (7.6 MB of JSON).
    let members: [(&str, J); 18] = [
        ("seakeep", J::from(VERSION)),
        ("schema_version", J::from(2)),
        ("kind", J::from(kind.name())),
        ("input", J::from(input.display().to_string())),
        ("input_sha256", sha256),
        ("generated_at", J::from(generated_at())),
        ("ok", J::from(true)),
        ("results", J::Object(results)),
        ("result_info", J::Object(result_info)),
        ("expected_largest", J::Object(expected)),
        ("tables", J::Null),
        ("warnings", J::from(r.warnings.clone())),
        ("log", J::Array(log)),
        ("defaults_applied", out_map(&r.defaults)),
        (
            "inputs",
            if with_inputs {
                crate::input_json::to_json(&r.inputs)
            } else {
                J::Null
            },
        ),
        (
            "criteria",
            r.checks
                .iter()
                .map(|c| {
                    json!({
                        "criterion": c.what,
                        "limit": c.limit,
                        "share": c.share,
                        "pass": c.pass,
                        "governing": c.governing,
                    })
                })
                .collect(),
        ),
        (
            "variants",
            r.variants
                .iter()
                .map(|(name, o)| json!({ "name": name, "overrides": out_map(o) }))
                .collect(),
        ),
        ("errors", J::Array(Vec::new())),
    ];
    J::Object(
        members
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
    )
}

/// Keys and written values as a JSON object.
fn out_map(pairs: &[(String, TCell)]) -> J {
    J::Object(
        pairs
            .iter()
            .map(|(k, v)| (k.clone(), crate::input_json::cell(v)))
            .collect(),
    )
}

/// The SHA-256 of the input file, hex (`null` when it cannot be read, as for a document
/// in memory).
fn input_sha256(input: &Path) -> J {
    use sha2::Digest;
    match std::fs::read(input) {
        Ok(bytes) => {
            let digest = sha2::Sha256::digest(&bytes);
            json!(digest
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect::<String>())
        }
        Err(_) => J::Null,
    }
}

/// The current UTC time as ISO 8601 (`2026-12-16T05:22:17Z`).
pub fn generated_at() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (y, m, d) = crate::kinds::sheets::civil_from_days(days);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_input_echo_is_written_as_the_json_tree_writes_it() {
        use crate::kinds::inputs::{InputDoc, MatrixDoc, SheetDoc};
        let cells = vec![
            ("a \"quoted\" key".to_string(), TCell::Number(0.1)),
            ("nan".into(), TCell::Number(f64::NAN)),
            ("blank".into(), TCell::Blank),
            ("yes".into(), TCell::Bool(true)),
            ("text".into(), TCell::Text("≤ 20\nper hour".into())),
        ];
        // a list long enough to be written in parallel, an empty row inside it
        let mut long: Vec<Vec<(String, TCell)>> = (0..PARALLEL_ROWS + 7)
            .map(|i| {
                vec![
                    ("x_m".into(), TCell::Number(i as f64 / 3.0)),
                    ("n".into(), TCell::Text(format!("p{i}"))),
                ]
            })
            .collect();
        long[3] = Vec::new();
        let doc = InputDoc {
            kind: "operability".into(),
            sheets: vec![
                SheetDoc {
                    name: "Main".into(),
                    params: cells.clone(),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Empty".into(),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "List".into(),
                    params: vec![("gamma".into(), TCell::Number(3.3))],
                    rows: Some(long),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "No rows".into(),
                    rows: Some(Vec::new()),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Scatter diag.".into(),
                    matrix: Some(MatrixDoc {
                        periods_are_tp: true,
                        hs: vec![0.5, 1.5],
                        periods: vec![6.0],
                        values: vec![vec![0.25], vec![0.75]],
                    }),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Formulas".into(),
                    formulas: Some(vec![[
                        "a".into(),
                        "2 * lpp_m".into(),
                        "m".into(),
                        String::new(),
                    ]]),
                    ..SheetDoc::default()
                },
            ],
            side_files: vec![("rao".into(), std::path::PathBuf::from("raos.csv"))],
        };
        let head = |inputs: J| json!({ "ok": true, "tables": null, "inputs": inputs, "after": [] });
        assert!(inputs_writable(&doc));
        let text = pretty_document(&head(J::Null), &[], Some(&doc)).expect("text");
        let mut tree = head(crate::input_json::to_json(&doc));
        tree["tables"] = json!({});
        assert_eq!(
            String::from_utf8(text).expect("utf8"),
            serde_json::to_string_pretty(&tree).expect("tree")
        );
        // a key twice in a row, a parameter named as a member the echo adds, a sheet twice:
        // the tree keeps one member of a name, so those documents go through the tree
        let mut twice = doc.clone();
        twice.sheets[0]
            .params
            .push(("yes".into(), TCell::Bool(false)));
        let mut named = doc.clone();
        named.sheets[0]
            .params
            .push(("rows".into(), TCell::Number(1.0)));
        let mut sheets = doc.clone();
        sheets.sheets.push(SheetDoc {
            name: "Main".into(),
            ..SheetDoc::default()
        });
        for d in [twice, named, sheets] {
            assert!(!inputs_writable(&d));
        }
    }

    #[test]
    fn the_tables_are_written_as_the_json_tree_writes_them() {
        use kinds::types::Table;
        // every kind of cell, the numbers JSON cannot hold among them (null in both)
        let row = vec![
            TCell::Number(0.1),
            TCell::Number(-0.0),
            TCell::Number(1e-300),
            TCell::Number(3.0),
            TCell::Number(f64::NAN),
            TCell::Number(f64::INFINITY),
            TCell::Blank,
            TCell::Bool(true),
            TCell::Text("a \"quoted\" ≤ 20 per hour\n".into()),
        ];
        // a table long enough to be written in parallel, its length not a whole number of
        // chunks, an empty row inside it
        let mut long: Vec<Vec<TCell>> = (0..PARALLEL_ROWS + ROWS_CHUNK + 3)
            .map(|i| vec![TCell::Number(i as f64 / 7.0), TCell::Text(format!("r{i}"))])
            .collect();
        long[ROWS_CHUNK] = Vec::new();
        let tables = vec![
            Table {
                name: "cells".into(),
                columns: (0..row.len()).map(|i| format!("c{i}")).collect(),
                rows: vec![row.clone(), Vec::new()],
            },
            Table {
                name: "a \"long\" one".into(),
                columns: Vec::new(),
                rows: long,
            },
            Table {
                name: "empty".into(),
                columns: vec!["x".into()],
                rows: Vec::new(),
            },
        ];
        let head = json!({ "ok": true, "tables": null, "after": [1, { "k": "tables" }] });
        let text = pretty_document(&head, &tables, None).expect("text");
        let mut tree = head.clone();
        tree["tables"] = J::Object(
            tables
                .iter()
                .map(|t| {
                    let rows: Vec<J> = t
                        .rows
                        .iter()
                        .map(|r| J::Array(r.iter().map(crate::input_json::cell).collect()))
                        .collect();
                    (
                        t.name.clone(),
                        json!({ "columns": t.columns, "rows": rows }),
                    )
                })
                .collect(),
        );
        assert_eq!(
            String::from_utf8(text).expect("utf8"),
            serde_json::to_string_pretty(&tree).expect("tree")
        );
        // no tables: an empty object
        let none = pretty_document(&head, &[], None).expect("text");
        tree["tables"] = json!({});
        assert_eq!(none, serde_json::to_vec_pretty(&tree).expect("tree"));
    }
}
