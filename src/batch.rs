//! Batch runs: many inputs (workbooks and JSON documents, files or folders), in parallel,
//! each with its own result workbook and JSON, and one summary (`batch_summary.xlsx`,
//! `batch_summary.json`); deterministic shards for a cluster and the merge of their
//! summaries.
//!
//! # Output paths
//! Each input's outputs mirror its path relative to the folder given (a file given: its
//! name): `folder/a/x.xlsx` → `OUT/a/x.results.xlsx` and `OUT/a/x.results.json`. Where two
//! inputs of one folder share a stem, each keeps its extension: `x.ods.results.xlsx`. A
//! folder means its inputs (`.xlsx`, `.xlsm`, `.xls`, `.ods`, `.json`), not its subfolders
//! unless `recursive`; the names seakeep writes (exactly `<stem>.results.xlsx` or `.json`,
//! `batch_summary.*`), hidden files and office lock files (`~$x.xlsx`, `.~lock.x.xlsx#`) are
//! skipped, a result name named on stderr by the CLI.
//!
//! # Shards
//! The inputs are ordered (each argument in turn, a folder's inputs by relative path) and
//! numbered from 0; shard `K/N` (K from 1 to N) runs the inputs whose number modulo N is
//! K − 1, and writes `batch_summary.K-of-N.{json,xlsx}` so that the shards of a job can share
//! one output folder. [`merge`] joins the shards' summaries.

use crate::api::{self, Input, Problems};
use crate::kinds::Detail;
use crate::kinds::VERSION;
use crate::workbook::commit::OutputSet;
use crate::workbook::write::{to_bytes, CellOut, Fill, Out, SheetOut};
use crate::workbook::Problem;
use rayon::prelude::*;
use serde_json::{json, Value as J};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// The extensions a folder's inputs have.
pub const INPUT_EXTENSIONS: &[&str] = &["xlsx", "xlsm", "xls", "ods", "json"];

/// One input of a batch and where its outputs go.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Planned {
    /// Its number in the whole batch (before sharding).
    pub index: usize,
    /// The input file.
    pub input: PathBuf,
    /// Its result workbook.
    pub workbook: PathBuf,
    /// Its JSON document.
    pub json: PathBuf,
}

/// Which slice of the inputs to run: the `k`-th (1-based) of `n`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1 ..= n.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("--shard must be K/N with 1 ≤ K ≤ N (e.g. 2/8), found '{s}'");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if n == 0 || k == 0 || k > n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }
}

/// True for a file name a folder input skips: results, summaries, hidden and lock files.
fn skipped(name: &str) -> bool {
    name.starts_with('.') || name.starts_with("~$") || is_result_name(name)
}

/// A name seakeep writes: exactly `<stem>.results.xlsx`, `<stem>.results.json` or a batch
/// summary (`batch_summary.xlsx`, `batch_summary.K-of-N.json`) — not every name that holds
/// `.results.` (`hull.results.v2.xlsx` is an input).
fn is_result_name(name: &str) -> bool {
    let lower = name.to_lowercase();
    lower.ends_with(".results.xlsx")
        || lower.ends_with(".results.json")
        || (lower.starts_with("batch_summary.")
            && (lower.ends_with(".xlsx") || lower.ends_with(".json")))
}

fn is_input_name(name: &str) -> bool {
    Path::new(name)
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| INPUT_EXTENSIONS.iter().any(|x| x.eq_ignore_ascii_case(e)))
        && !skipped(name)
}

/// `--jobs` at most this many times the machine's cores.
pub const JOBS_PER_CORE: usize = 4;

/// The largest `--jobs`: [`JOBS_PER_CORE`] × the cores (more inputs at once only share the
/// same cores, and each holds its own workbook in memory).
pub fn max_jobs() -> usize {
    JOBS_PER_CORE * std::thread::available_parallelism().map_or(1, usize::from)
}

/// The input files under `dir` as (relative path, path), sorted, and the files of an input
/// extension skipped because seakeep writes such names (results, summaries). With `recursive`, a folder
/// is visited once however many links lead to it (its canonical path is remembered), so
/// that symbolic links in a loop cannot make the walk endless.
type Found = (Vec<(PathBuf, PathBuf)>, Vec<PathBuf>);

fn folder_inputs(dir: &Path, recursive: bool) -> Result<Found, String> {
    let mut found = Vec::new();
    let mut results = Vec::new();
    let mut stack = vec![PathBuf::new()];
    let mut seen = std::collections::HashSet::new();
    while let Some(rel) = stack.pop() {
        let here = dir.join(&rel);
        // a folder reached again through a link is not listed again
        if let Ok(canonical) = std::fs::canonicalize(&here) {
            if !seen.insert(canonical) {
                continue;
            }
        }
        let entries =
            std::fs::read_dir(&here).map_err(|e| format!("cannot list {}: {e}", here.display()))?;
        for e in entries {
            let e = e.map_err(|e| format!("cannot list {}: {e}", here.display()))?;
            let name = e.file_name().to_string_lossy().to_string();
            let path = e.path();
            if path.is_dir() {
                if recursive && !name.starts_with('.') {
                    stack.push(rel.join(&name));
                }
            } else if is_input_name(&name) {
                found.push((rel.join(&name), path));
            } else if is_result_name(&name) {
                results.push(path);
            }
        }
    }
    found.sort();
    results.sort();
    Ok((found, results))
}

/// The inputs of a batch in order, with their output paths under `out`.
///
/// # Errors
/// A path that does not exist or cannot be listed; two inputs whose outputs would be the
/// same file (from two folders with the same inner paths).
pub fn plan(given: &[PathBuf], out: &Path, recursive: bool) -> Result<Vec<Planned>, String> {
    plan_noting(given, out, recursive).map(|(planned, _)| planned)
}

/// [`plan`], with the files of the given folders that were skipped because they are named like
/// seakeep's results or summaries (`<stem>.results.xlsx`), so that each skip can be named.
///
/// # Errors
/// As [`plan`].
pub fn plan_noting(
    given: &[PathBuf],
    out: &Path,
    recursive: bool,
) -> Result<(Vec<Planned>, Vec<PathBuf>), String> {
    let mut rel_inputs: Vec<(PathBuf, PathBuf)> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut skipped_results = Vec::new();
    for g in given {
        let found = if g.is_dir() {
            let (found, results) = folder_inputs(g, recursive)?;
            skipped_results.extend(results);
            if found.is_empty() {
                return Err(format!(
                    "{} is a folder with no inputs ({}{})",
                    g.display(),
                    INPUT_EXTENSIONS
                        .iter()
                        .map(|e| format!(".{e}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    if recursive {
                        ""
                    } else {
                        "; subfolders are read with --recursive"
                    }
                ));
            }
            found
        } else if g.is_file() {
            let name = g.file_name().map(PathBuf::from).unwrap_or_default();
            vec![(name, g.clone())]
        } else {
            return Err(format!("{} does not exist", g.display()));
        };
        for (rel, path) in found {
            // an input given twice (a file and its folder) runs once
            let id = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());
            if seen.insert(id) {
                rel_inputs.push((rel, path));
            }
        }
    }
    // stems shared by two inputs of one folder keep their extensions
    let mut stems: HashMap<(PathBuf, String), usize> = HashMap::new();
    for (_, input) in &rel_inputs {
        *stems.entry(stem_key(input)).or_default() += 1;
    }
    let mut planned = Vec::with_capacity(rel_inputs.len());
    let mut outputs: HashMap<PathBuf, PathBuf> = HashMap::new();
    for (index, (rel, input)) in rel_inputs.into_iter().enumerate() {
        let key = stem_key(&input);
        let base = if stems.get(&key).copied().unwrap_or(0) > 1 {
            rel.file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_default()
        } else {
            key.1.clone()
        };
        let dir = out.join(rel.parent().unwrap_or(Path::new("")));
        let workbook = dir.join(format!("{base}.results.xlsx"));
        let json = dir.join(format!("{base}.results.json"));
        if let Some(other) = outputs.insert(workbook.clone(), input.clone()) {
            return Err(format!(
                "{} and {} would both write {}; run them with different -o folders",
                other.display(),
                input.display(),
                workbook.display()
            ));
        }
        planned.push(Planned {
            index,
            input,
            workbook,
            json,
        });
    }
    Ok((planned, skipped_results))
}

/// The inputs of one shard of a planned batch, each output checked against every input of
/// the whole batch — of any shard, not only this one's — identified once, so that planning
/// N inputs costs O(N) (`benches/batch_plan.rs`). An output that cannot be written (a folder
/// where it goes) fails that input only, when it is committed.
///
/// # Errors
/// An output that is an input of the batch, or two outputs that are one file (the message).
pub fn checked_shard(all: Vec<Planned>, shard: Option<Shard>) -> Result<Vec<Planned>, String> {
    use crate::workbook::commit::{CommitError, InputIds, OutputSet};
    let inputs: Vec<&Path> = all.iter().map(|p| p.input.as_path()).collect();
    let ids = InputIds::of(&inputs);
    let mut problem = None;
    for p in &all {
        if shard.is_some_and(|s| p.index % s.n != s.k - 1) {
            continue;
        }
        match OutputSet::check_against(&ids, &[p.workbook.as_path(), p.json.as_path()]) {
            Ok(()) | Err(CommitError::IsDirectory(_)) => {}
            Err(e) => {
                problem = Some(e.to_string());
                break;
            }
        }
    }
    drop(ids);
    match problem {
        Some(e) => Err(e),
        None => Ok(select(all, shard)),
    }
}

/// The inputs of one shard (all of them without one): number modulo n = k − 1.
pub fn select(all: Vec<Planned>, shard: Option<Shard>) -> Vec<Planned> {
    match shard {
        Some(s) => all
            .into_iter()
            .filter(|p| p.index % s.n == s.k - 1)
            .collect(),
        None => all,
    }
}

/// An input's folder and stem: two inputs with one key keep their extensions.
fn stem_key(input: &Path) -> (PathBuf, String) {
    (
        input.parent().map(Path::to_path_buf).unwrap_or_default(),
        input
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_default(),
    )
}

/// The outcome of one input.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Its number in the whole batch.
    pub index: usize,
    /// The input file.
    pub input: String,
    /// The kind, when recognised.
    pub kind: Option<String>,
    /// `ok`, `invalid` (input problems) or `failed` (internal or output error).
    pub status: Status,
    /// Headline results: key, value as in the result document, unit.
    pub headline: Vec<(String, J, String)>,
    /// Warnings.
    pub warnings: Vec<String>,
    /// Problems (invalid) or the error (failed).
    pub errors: Vec<Problem>,
    /// The result workbook and JSON written (none unless ok).
    pub outputs: Option<(String, String)>,
}

/// The outcome of one input, as an exit code would tell it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Results written.
    Ok,
    /// Input problems: nothing written (exit 2).
    Invalid,
    /// Internal or output error: nothing written (exit 1).
    Failed,
}

impl Status {
    /// As in the summary.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Invalid => "invalid",
            Self::Failed => "failed",
        }
    }
    fn parse(s: &str) -> Option<Self> {
        [Self::Ok, Self::Invalid, Self::Failed]
            .into_iter()
            .find(|x| x.name() == s)
    }
}

/// Runs one input and commits its workbook and JSON together.
pub fn run_one(p: &Planned) -> Row {
    let mut row = Row {
        index: p.index,
        input: p.input.display().to_string(),
        kind: None,
        status: Status::Ok,
        headline: Vec::new(),
        warnings: Vec::new(),
        errors: Vec::new(),
        outputs: None,
    };
    let failed = |mut row: Row, message: String| {
        row.status = Status::Failed;
        row.errors = vec![Problem::general(message)];
        row
    };
    let doc = match api::run_with(&Input::file(&p.input), Detail::Full) {
        Ok(d) => d,
        Err(e) => {
            row.kind = e.kind().map(str::to_string);
            match e {
                Problems::Invalid { problems, .. } => {
                    row.status = Status::Invalid;
                    row.errors = problems;
                    return row;
                }
                Problems::Internal(m) => return failed(row, format!("internal error: {m}")),
                Problems::Interrupted => return failed(row, "interrupted".to_string()),
            }
        }
    };
    row.kind = Some(doc.kind().to_string());
    row.warnings = doc.warnings().to_vec();
    let out = doc.output();
    let json = doc.json();
    row.headline = out
        .headline
        .iter()
        .filter_map(|k| out.results.iter().find(|r| &r.key == k))
        .map(|r| {
            (
                r.key.clone(),
                json["results"][&r.key].clone(),
                r.unit.clone(),
            )
        })
        .collect();
    let bytes = match doc.workbook() {
        Ok(b) => b,
        Err(e) => return failed(row, e.to_string()),
    };
    let text = match serde_json::to_string_pretty(&json) {
        Ok(t) => t + "\n",
        Err(e) => return failed(row, format!("cannot serialise the JSON: {e}")),
    };
    if let Some(dir) = p.workbook.parent() {
        if let Err(e) = std::fs::create_dir_all(dir) {
            return failed(
                row,
                format!("cannot create the folder {}: {e}", dir.display()),
            );
        }
    }
    let read: Vec<&Path> = doc.files_read().iter().map(PathBuf::as_path).collect();
    let mut set = OutputSet::new(&read);
    set.add(p.workbook.clone(), bytes);
    set.add(p.json.clone(), text.into_bytes());
    if let Err(e) = set.commit() {
        return failed(row, format!("{e}; nothing was written for this input"));
    }
    WRITTEN.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    row.outputs = Some((
        p.workbook.display().to_string(),
        p.json.display().to_string(),
    ));
    row
}

/// Inputs of the running batch whose results were written, and the inputs it runs: what an
/// interrupted batch says it wrote.
static WRITTEN: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
static PLANNED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// What Ctrl-C says in a batch: how many inputs' results were written.
fn interrupted_batch() -> String {
    use std::sync::atomic::Ordering::SeqCst;
    format!(
        "the results of {} of {} inputs were written (each input's workbook and JSON complete); the others and the batch summary were not",
        WRITTEN.load(SeqCst),
        PLANNED.load(SeqCst)
    )
}

/// Runs the planned inputs on `jobs` threads (all cores when `None`), calling `tick` after
/// each; the rows come back in the plan's order, whatever the thread count. Ctrl-C meanwhile
/// says how many inputs' results were written.
///
/// # Errors
/// The thread pool cannot be built.
pub fn run_all(
    planned: &[Planned],
    jobs: Option<usize>,
    tick: &(dyn Fn(&Row) + Sync),
) -> Result<Vec<Row>, String> {
    let mut b = rayon::ThreadPoolBuilder::new().stack_size(8 << 20);
    if let Some(n) = jobs {
        b = b.num_threads(n.max(1));
    }
    let pool = b
        .build()
        .map_err(|e| format!("cannot start the threads: {e}"))?;
    WRITTEN.store(0, std::sync::atomic::Ordering::SeqCst);
    PLANNED.store(planned.len(), std::sync::atomic::Ordering::SeqCst);
    crate::workbook::commit::set_interrupt_report(interrupted_batch);
    // the largest inputs first, one task each, so that a long run does not start last; the
    // rows are put back in the plan's order
    let mut order: Vec<(u64, usize)> = planned
        .iter()
        .enumerate()
        .map(|(i, p)| (std::fs::metadata(&p.input).map_or(0, |m| m.len()), i))
        .collect();
    order.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut rows: Vec<(usize, Row)> = pool.install(|| {
        order
            .par_iter()
            .with_max_len(1)
            .map(|&(_, i)| {
                let r = run_one(&planned[i]);
                tick(&r);
                (i, r)
            })
            .collect()
    });
    rows.sort_by_key(|(i, _)| *i);
    Ok(rows.into_iter().map(|(_, r)| r).collect())
}

/// The summary of a batch (or of a shard) as JSON.
pub fn summary_json(rows: &[Row], shard: Option<Shard>, total: usize) -> J {
    let count = |s: Status| rows.iter().filter(|r| r.status == s).count();
    json!({
        "seakeep": VERSION,
        "batch_summary_version": 1,
        "generated_at": api::generated_at(),
        "shard": shard.map(|s| json!({"k": s.k, "n": s.n})),
        "inputs_total": total,
        "counts": {
            "ok": count(Status::Ok),
            "invalid": count(Status::Invalid),
            "failed": count(Status::Failed),
        },
        "rows": rows.iter().map(row_json).collect::<Vec<_>>(),
    })
}

fn row_json(r: &Row) -> J {
    json!({
        "index": r.index,
        "input": r.input,
        "kind": r.kind,
        "ok": r.status == Status::Ok,
        "status": r.status.name(),
        "headline": r.headline.iter().map(|(k, v, _)| (k.clone(), v.clone())).collect::<serde_json::Map<_, _>>(),
        "units": r.headline.iter().map(|(k, _, u)| (k.clone(), json!(u))).collect::<serde_json::Map<_, _>>(),
        "warnings": r.warnings,
        "errors": r.errors,
        "outputs": r.outputs.as_ref().map(|(w, j)| json!({"workbook": w, "json": j})),
    })
}

fn row_of_json(v: &J, file: &Path) -> Result<Row, String> {
    let bad = |what: &str| {
        format!(
            "{}: a row without a valid '{what}' (not a seakeep batch summary?)",
            file.display()
        )
    };
    let text = |k: &str| v.get(k).and_then(J::as_str).map(str::to_string);
    let status = text("status")
        .and_then(|s| Status::parse(&s))
        .ok_or_else(|| bad("status"))?;
    let headline = match (v.get("headline"), v.get("units")) {
        (Some(J::Object(h)), Some(J::Object(u))) => h
            .iter()
            .map(|(k, x)| {
                (
                    k.clone(),
                    x.clone(),
                    u.get(k).and_then(J::as_str).unwrap_or("").to_string(),
                )
            })
            .collect(),
        _ => return Err(bad("headline")),
    };
    let errors = v
        .get("errors")
        .and_then(J::as_array)
        .ok_or_else(|| bad("errors"))?
        .iter()
        .map(|e| Problem {
            sheet: e.get("sheet").and_then(J::as_str).map(str::to_string),
            cell: e.get("cell").and_then(J::as_str).map(str::to_string),
            key: e.get("key").and_then(J::as_str).map(str::to_string),
            message: e
                .get("message")
                .and_then(J::as_str)
                .unwrap_or("")
                .to_string(),
        })
        .collect();
    Ok(Row {
        index: v
            .get("index")
            .and_then(J::as_u64)
            .ok_or_else(|| bad("index"))? as usize,
        input: text("input").ok_or_else(|| bad("input"))?,
        kind: text("kind"),
        status,
        headline,
        warnings: v
            .get("warnings")
            .and_then(J::as_array)
            .map(|a| a.iter().filter_map(J::as_str).map(str::to_string).collect())
            .unwrap_or_default(),
        errors,
        outputs: v.get("outputs").and_then(|o| {
            Some((
                o.get("workbook")?.as_str()?.to_string(),
                o.get("json")?.as_str()?.to_string(),
            ))
        }),
    })
}

/// Per kind of the inputs that ran, a sheet of one row per input with its headline results
/// in numeric columns.
fn kind_sheets(rows: &[Row]) -> Vec<SheetOut> {
    let mut sheets = Vec::new();
    let mut kinds: Vec<&str> = Vec::new();
    for r in rows.iter().filter(|r| r.status == Status::Ok) {
        if let Some(k) = r.kind.as_deref() {
            if !kinds.contains(&k) {
                kinds.push(k);
            }
        }
    }
    for kind in kinds {
        let mine: Vec<&Row> = rows
            .iter()
            .filter(|r| r.status == Status::Ok && r.kind.as_deref() == Some(kind))
            .collect();
        let mut keys: Vec<(String, String)> = Vec::new();
        for r in &mine {
            for (k, _, u) in &r.headline {
                if !keys.iter().any(|(x, _)| x == k) {
                    keys.push((k.clone(), u.clone()));
                }
            }
        }
        let mut header = vec!["Input".to_string()];
        header.extend(keys.iter().map(|(k, u)| match u.as_str() {
            "" | "—" => k.clone(),
            u => format!("{k} [{u}]"),
        }));
        let table: Vec<Vec<Out>> = mine
            .iter()
            .map(|r| {
                let mut v = vec![Out::Text(r.input.clone())];
                v.extend(keys.iter().map(|(k, _)| {
                    match r.headline.iter().find(|(x, _, _)| x == k).map(|h| &h.1) {
                        Some(J::Bool(b)) => Out::Bool(*b),
                        Some(J::Number(x)) => x.as_f64().map_or(Out::Blank, Out::Number),
                        _ => Out::Blank,
                    }
                }));
                v
            })
            .collect();
        let mut k = SheetOut::new(kind);
        k.table(0, &header, &table, Fill::Result);
        // the input's name opens its result workbook
        for (row, c, x) in &mut k.cells {
            let target = (*row >= 1 && *c == 0)
                .then(|| mine.get(*row as usize - 1))
                .flatten()
                .and_then(|r| r.outputs.as_ref());
            if let Some((w, _)) = target {
                x.link = Some(w.clone());
            }
        }
        sheets.push(k);
    }
    sheets
}

/// The summary workbook: a `Batch summary` sheet (one row per input: kind, status, counts,
/// result workbook, first problem), per kind a sheet of the inputs run with their headline
/// results in numeric columns `key [unit]`, and a `Problems` sheet (every error and warning).
pub fn summary_workbook(rows: &[Row], shard: Option<Shard>, total: usize) -> Vec<SheetOut> {
    let count = |s: Status| rows.iter().filter(|r| r.status == s).count();
    let mut s = SheetOut::new("Batch summary");
    s.active = true;
    let title = format!(
        "seakeep {VERSION} batch{}: {} of {total} inputs run — {} ok, {} invalid, {} failed",
        shard.map_or(String::new(), |s| format!(" (shard {} of {})", s.k, s.n)),
        rows.len(),
        count(Status::Ok),
        count(Status::Invalid),
        count(Status::Failed),
    );
    s.put(0, 0, CellOut::new(title.as_str(), Fill::Guidance).bold());
    let header: Vec<String> = [
        "Input",
        "Kind",
        "Status",
        "Warnings",
        "Errors",
        "Result workbook",
        "Result JSON",
        "First problem",
    ]
    .iter()
    .map(|h| (*h).to_string())
    .collect();
    let table: Vec<Vec<Out>> = rows
        .iter()
        .map(|r| {
            vec![
                Out::Text(r.input.clone()),
                r.kind.clone().map_or(Out::Blank, Out::Text),
                Out::Text(r.status.name().into()),
                Out::Number(r.warnings.len() as f64),
                Out::Number(r.errors.len() as f64),
                r.outputs
                    .as_ref()
                    .map_or(Out::Blank, |(w, _)| Out::Text(w.clone())),
                r.outputs
                    .as_ref()
                    .map_or(Out::Blank, |(_, j)| Out::Text(j.clone())),
                r.errors
                    .first()
                    .map_or(Out::Blank, |p| Out::Text(p.to_string())),
            ]
        })
        .collect();
    s.table(2, &header, &table, Fill::Result);
    // counts as integers; the status as the pass/fail pair
    for (row, c, x) in &mut s.cells {
        if *row < 3 {
            continue;
        }
        match *c {
            2 => {
                x.fill = if matches!(&x.value, Out::Text(t) if t == "ok") {
                    Fill::Pass
                } else {
                    Fill::Fail
                }
            }
            3 | 4 => x.num_format = Some("0"),
            // each input's result workbook and JSON, a link to open
            5 | 6 => {
                if let Out::Text(t) = &x.value {
                    x.link = Some(t.clone());
                }
            }
            _ => {}
        }
    }
    s.fit_widths();
    let mut book = vec![s];
    book.extend(kind_sheets(rows));
    book.push(problems_sheet(rows));
    book
}

/// The batch summary's `Problems` sheet: every error and warning of every input, one a row.
fn problems_sheet(rows: &[Row]) -> SheetOut {
    let mut p = SheetOut::new("Problems");
    let lines: Vec<Vec<Out>> = rows
        .iter()
        .flat_map(|r| {
            let errors = r.errors.iter().map(move |e| {
                vec![
                    Out::Text(r.input.clone()),
                    Out::Text("error".into()),
                    Out::Text(e.to_string()),
                ]
            });
            let warnings = r.warnings.iter().map(move |w| {
                vec![
                    Out::Text(r.input.clone()),
                    Out::Text("warning".into()),
                    Out::Text(w.clone()),
                ]
            });
            errors.chain(warnings)
        })
        .collect();
    p.table(
        0,
        &["Input".into(), "Level".into(), "Message".into()],
        &lines,
        Fill::Result,
    );
    p
}

/// The file names of a summary: `batch_summary` or `batch_summary.K-of-N`.
pub fn summary_stem(shard: Option<Shard>) -> String {
    match shard {
        Some(s) => format!("batch_summary.{}-of-{}", s.k, s.n),
        None => "batch_summary".into(),
    }
}

/// Writes the summary workbook and JSON into `out` together.
///
/// # Errors
/// The workbook cannot be built or the files cannot be written.
pub fn write_summary(
    out: &Path,
    rows: &[Row],
    shard: Option<Shard>,
    total: usize,
    inputs: &[&Path],
) -> Result<(PathBuf, PathBuf), String> {
    std::fs::create_dir_all(out)
        .map_err(|e| format!("cannot create the folder {}: {e}", out.display()))?;
    let stem = summary_stem(shard);
    let (x, j) = (
        out.join(format!("{stem}.xlsx")),
        out.join(format!("{stem}.json")),
    );
    // the workbook's links and paths relative to the folder it is in (the JSON keeps the
    // paths as written)
    let shown: Vec<Row> = rows
        .iter()
        .map(|r| {
            let mut r = r.clone();
            let near = |p: &str| {
                Path::new(p)
                    .strip_prefix(out)
                    .map_or_else(|_| p.to_string(), |q| q.display().to_string())
            };
            r.outputs = r.outputs.map(|(w, j)| (near(&w), near(&j)));
            r
        })
        .collect();
    let book = to_bytes(&summary_workbook(&shown, shard, total))
        .map_err(|e| format!("cannot build the summary workbook: {e}"))?;
    let text = serde_json::to_string_pretty(&summary_json(rows, shard, total))
        .map_err(|e| format!("cannot serialise the summary: {e}"))?;
    let mut set = OutputSet::new(inputs);
    set.add(x.clone(), book);
    set.add(j.clone(), (text + "\n").into_bytes());
    set.commit().map_err(|e| e.to_string())?;
    Ok((x, j))
}

/// The exit code of a set of rows: 2 if any input was invalid, else 1 if any failed, else 0.
pub fn exit_code(rows: &[Row]) -> u8 {
    if rows.iter().any(|r| r.status == Status::Invalid) {
        2
    } else if rows.iter().any(|r| r.status == Status::Failed) {
        1
    } else {
        0
    }
}

/// What [`merge`] found.
#[derive(Debug)]
pub struct Merged {
    /// Every row, by index.
    pub rows: Vec<Row>,
    /// The number of inputs of the whole batch.
    pub total: usize,
    /// The summaries read.
    pub files: Vec<PathBuf>,
    /// Shards missing (K of N), inputs missing or summaries that disagree.
    pub missing: Vec<String>,
}

/// The summaries in `dirs`: each folder's shard summaries (`batch_summary.K-of-N.json`, in
/// name order), or its `batch_summary.json` when it has none.
///
/// # Errors
/// A folder that cannot be listed or holds no batch summary.
fn summary_files(dirs: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    for d in dirs {
        let mut shards: Vec<PathBuf> = std::fs::read_dir(d)
            .map_err(|e| format!("cannot list {}: {e}", d.display()))?
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| {
                p.file_name().is_some_and(|n| {
                    let n = n.to_string_lossy();
                    n.starts_with("batch_summary.") && n.ends_with(".json") && n.contains("-of-")
                })
            })
            .collect();
        shards.sort();
        if shards.is_empty() {
            let plain = d.join("batch_summary.json");
            if !plain.is_file() {
                return Err(format!("{} holds no batch summary", d.display()));
            }
            shards.push(plain);
        }
        files.extend(shards);
    }
    Ok(files)
}

/// Reads the shard summaries in `dirs` (`batch_summary.K-of-N.json`, or a folder's
/// `batch_summary.json` when it has no shard summaries) and joins their rows.
///
/// # Errors
/// A folder without a summary, a summary that is not one, two summaries with different rows
/// for one input number.
pub fn merge(dirs: &[PathBuf]) -> Result<Merged, String> {
    let files = summary_files(dirs)?;
    let mut by_index: BTreeMap<usize, Row> = BTreeMap::new();
    let mut totals = std::collections::BTreeSet::new();
    let mut seen_shards: BTreeMap<usize, std::collections::BTreeSet<usize>> = BTreeMap::new();
    // which file gave each shard (k, n), and its text: a shard given twice must be the same
    let mut shard_files: BTreeMap<(usize, usize), (&PathBuf, String)> = BTreeMap::new();
    for f in &files {
        let text =
            std::fs::read_to_string(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let v: J =
            serde_json::from_str(&text).map_err(|e| format!("{} is not JSON: {e}", f.display()))?;
        let rows = v
            .get("rows")
            .and_then(J::as_array)
            .ok_or_else(|| format!("{} is not a seakeep batch summary", f.display()))?;
        if let Some(t) = v.get("inputs_total").and_then(J::as_u64) {
            totals.insert(t as usize);
        }
        if let Some(s) = v.get("shard").filter(|s| !s.is_null()) {
            if let (Some(k), Some(n)) = (
                s.get("k").and_then(J::as_u64),
                s.get("n").and_then(J::as_u64),
            ) {
                if k == 0 || k > n {
                    return Err(format!(
                        "{} says it is shard {k} of {n}: not a shard of a seakeep batch",
                        f.display()
                    ));
                }
                let key = (k as usize, n as usize);
                if let Some((first, before)) = shard_files.get(&key) {
                    if *before != text {
                        return Err(format!(
                            "shard {k} of {n} is given twice with different content: {} and {}",
                            first.display(),
                            f.display()
                        ));
                    }
                }
                shard_files.insert(key, (f, text.clone()));
                seen_shards
                    .entry(n as usize)
                    .or_default()
                    .insert(k as usize);
            }
        }
        for r in rows {
            let row = row_of_json(r, f)?;
            if let Some(old) = by_index.get(&row.index) {
                if old.input != row.input {
                    return Err(format!(
                        "input number {} is {} in one summary and {} in {}",
                        row.index,
                        old.input,
                        row.input,
                        f.display()
                    ));
                }
            }
            by_index.insert(row.index, row);
        }
    }
    let mut missing = Vec::new();
    if totals.len() > 1 {
        missing.push(format!(
            "the summaries are of batches of different sizes: {totals:?}"
        ));
    }
    // the counts a summary claims are checked against what is present, never looped over:
    // a summary that says it is one of 10^18 shards or of 10^18 inputs costs nothing
    for (n, ks) in &seen_shards {
        let absent = n - ks.len();
        let named: Vec<usize> = (1..=*n).filter(|k| !ks.contains(k)).take(10).collect();
        for k in &named {
            missing.push(format!("shard {k} of {n} is missing"));
        }
        if absent > named.len() {
            missing.push(format!(
                "and {} more of the {n} shards are missing",
                absent - named.len()
            ));
        }
    }
    if seen_shards.len() > 1 {
        missing.push("the summaries come from different shard counts".into());
    }
    let total = totals.iter().next_back().copied().unwrap_or(by_index.len());
    let absent = total - by_index.range(..total).count();
    if absent > 0 && missing.is_empty() {
        missing.push(format!("{absent} of {total} inputs have no row"));
    }
    Ok(Merged {
        rows: by_index.into_values().collect(),
        total,
        files,
        missing,
    })
}

#[cfg(test)]
#[path = "tests/batch.rs"]
mod tests;
