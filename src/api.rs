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

use crate::engine::registry::models;
use crate::engine::Scalar;
use crate::kinds::Detail;
use crate::kinds::{self, AnyKind, Progress, RunOutput, KINDS, VERSION};
use crate::result_json;
pub use crate::result_json::generated_at;
use crate::workbook::{Book, Problem};
use serde_json::{json, Value as J};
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
    /// The run was stopped through its [`Progress`] handle ([`Progress::stop`], as the
    /// Python package does on Ctrl-C) before it finished; nothing was computed to the end.
    #[error("the run was interrupted")]
    Interrupted,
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
            Self::Internal(_) | Self::Interrupted => &[],
        }
    }
    /// The kind, when it was recognised.
    pub fn kind(&self) -> Option<&'static str> {
        match self {
            Self::Invalid { kind, .. } => *kind,
            Self::Internal(_) | Self::Interrupted => None,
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
            Self::Interrupted => {
                vec![
                    json!({"sheet": null, "cell": null, "key": null, "message": "the run was interrupted"}),
                ]
            }
        };
        json!({
            "seakeep": VERSION,
            "schema_version": crate::result_json::SCHEMA_VERSION,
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
        result_json::tree(self.kind, &self.input, self.sha256(), &self.output)
    }
    /// The input file's SHA-256, hashed only when the document is asked for (a large input
    /// costs milliseconds); null for a document in memory.
    fn sha256(&self) -> J {
        if self.from_file {
            result_json::input_sha256(&self.input)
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
        result_json::text(self.kind, &self.input, self.sha256(), &self.output)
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
    run_watched(input, detail, &Progress::new())
}

/// [`run_with`] reporting the progress of a long computation (a simulated study, a roll
/// simulation) to `progress`, which the caller may read from another thread while it runs.
///
/// # Errors
/// As [`run`].
///
/// # Examples
/// ```
/// use seakeep::api::{self, Input};
/// use seakeep::kinds::{Detail, Progress};
/// let progress = Progress::new();
/// let input = Input::json(api::template("roll-simulation")?);
/// let doc = api::run_watched(&input, Detail::Results, &progress)?;
/// assert!(doc.result("n_realisations").is_some_and(|n| n > 0.0));
/// assert_eq!(progress.status(), None, "nothing runs after the run");
/// # Ok::<(), api::Problems>(())
/// ```
pub fn run_watched(
    input: &Input,
    detail: Detail,
    progress: &Progress,
) -> Result<Document, Problems> {
    let invalid = |kind, problems| Problems::Invalid { kind, problems };
    let (mut json_input, mut book) = open_input(input)?;
    // a document names its kind: a missing signature sheet is then that kind's missing
    // sheet, not an unknown workbook
    let named = json_input
        .as_ref()
        .and_then(|j| kinds::by_name(&j.doc.kind));
    let kind = named
        .map_or_else(|| kinds::detect(&book), Ok)
        .map_err(|p| {
            let p = vec![p];
            invalid(
                None,
                json_input
                    .as_ref()
                    .map_or_else(|| p.clone(), |j| j.relocate(p.clone())),
            )
        })?;
    for (name, path) in &input.side_files {
        side_file_of(kind, name)?;
        book.side_files.insert(name.clone(), path.clone());
        if let Some(j) = json_input.as_mut() {
            j.doc.side_files.push((name.clone(), path.clone()));
        }
    }
    let files_read: Vec<PathBuf> = std::iter::once(input.path().to_path_buf())
        .filter(|_| matches!(input.source, Source::File(_)))
        .chain(book.side_files.values().cloned())
        .collect();
    let mut output = kind.run_with(&book, detail, progress).map_err(|p| {
        if progress.stopped() {
            return Problems::Interrupted;
        }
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

/// The input opened: a workbook as a `Book`, a JSON input document laid out as one (with its
/// JSON pointers); a pipe or a device refused before anything is read.
fn open_input(input: &Input) -> Result<(Option<crate::input_json::JsonInput>, Book), Problems> {
    let invalid = |kind, problems| Problems::Invalid { kind, problems };
    // an input is read more than once (the reader, then its SHA-256): a named pipe or a
    // device, which reads once or never ends, is refused before anything is read
    if let Source::File(p) = &input.source {
        if let Ok(m) = std::fs::metadata(p) {
            if !m.is_file() && !m.is_dir() {
                return Err(invalid(
                    None,
                    vec![Problem::general(format!(
                        "{} is not a regular file (a pipe, a socket or a device): seakeep reads a workbook or a JSON document from a file; copy it to one first",
                        p.display()
                    ))],
                ));
            }
        }
    }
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
    let book = match (&input.source, json_input.as_mut()) {
        (_, Some(j)) => std::mem::take(&mut j.book),
        (Source::File(p), None) => Book::open(p).map_err(|p| invalid(None, vec![p]))?,
        (Source::Json { .. }, None) => return Err(Problems::Internal("no document".into())),
    };
    Ok((json_input, book))
}

/// A side file's flag checked against the kind: `--rao` applies to the operability kind, not
/// to the one run.
fn side_file_of(kind: &'static dyn AnyKind, name: &str) -> Result<(), Problems> {
    if kind.info().side_inputs.iter().any(|s| s.name == name) {
        return Ok(());
    }
    let owner = kinds::side_inputs()
        .find(|(s, _)| s.name == name)
        .map_or_else(
            || format!("no kind ('{name}' is not a side file)"),
            |(_, k)| format!("the {} kind", k.name()),
        );
    Err(Problems::Invalid {
        kind: Some(kind.name()),
        problems: vec![Problem::general(format!(
            "--{name} applies to {owner}, not to {}",
            kind.name()
        ))],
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
    let out = k
        .run_with(&book, Detail::Full, &Progress::new())
        .map_err(|p| {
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
                "input_keys": kinds::input_keys(k.sheets()),
                "result_keys": k.result_keys(),
                "side_inputs": k.info().side_inputs.iter().map(|s| format!("--{}", s.name)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let models_json: Vec<J> = models()
        .map(|m| json!({"id": m.id(), "title": m.title(), "spec": m.spec(), "tags": m.tags(), "used_by": used_by(m.id()), "implementation": m.implementation()}))
        .collect();
    let functions: Vec<J> = crate::engine::functions::listing()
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
