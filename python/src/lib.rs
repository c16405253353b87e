//! The native part of the `seakeep` Python package: the library API (`seakeep::api`) with
//! JSON text in and out; `seakeep/__init__.py` turns it into dicts and exceptions.
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use pyo3::prelude::*;
use seakeep::api::{self, Input, Problems};
use seakeep::kinds::{Detail, Progress};
use serde_json::Value as J;
use std::path::PathBuf;

/// The outcome as (status, JSON text): status `ok`, `invalid` (the JSON is the failed
/// document, `errors` listing every problem) or `internal`.
fn outcome(r: Result<J, Problems>, name: &std::path::Path) -> (String, String) {
    match r {
        Ok(doc) => ("ok".into(), doc.to_string()),
        Err(e @ Problems::Invalid { .. }) => ("invalid".into(), e.to_json(name).to_string()),
        Err(Problems::Interrupted) => ("interrupted".into(), String::new()),
        Err(e) => ("internal".into(), e.to_string()),
    }
}

/// The input of `source`: a path (`is_path`) or JSON text of an input document.
fn input_of(source: &str, is_path: bool, side: Vec<(String, String)>) -> Result<Input, Problems> {
    let input = if is_path {
        Input::file(source)
    } else {
        let v: J = serde_json::from_str(source).map_err(|e| Problems::Invalid {
            kind: None,
            problems: vec![seakeep::workbook::Problem::general(format!(
                "the input document is not JSON: {e}"
            ))],
        })?;
        Input::json(v)
    };
    Ok(side
        .into_iter()
        .fold(input, |i, (n, p)| i.side_file(n, PathBuf::from(p))))
}

/// How often the waiting thread looks for a signal (Ctrl-C) and reports progress.
const POLL: std::time::Duration = std::time::Duration::from_millis(100);

/// The stack of the thread a run works on (as the CLI's main thread and more: a design
/// variant's run recurses through the reader).
const RUN_STACK: usize = 64 << 20;

/// Runs `work` on a thread of its own while this one, holding the GIL only between waits,
/// looks every [`POLL`] for a signal and passes the progress to `callback`
/// (`callback(done, total, unit, runs, capsizes)`). On a signal (Ctrl-C raises
/// `KeyboardInterrupt` in Python) the run is stopped through its [`Progress`] handle — the
/// kinds look between realisations and every 65 536 time steps — and the signal's exception
/// is raised once the work has returned.
fn watched<T: Send + 'static>(
    py: Python<'_>,
    callback: Option<PyObject>,
    work: impl FnOnce(&Progress) -> T + Send + 'static,
) -> PyResult<T> {
    use std::sync::mpsc::RecvTimeoutError;
    let progress = Progress::new();
    let (tx, rx) = std::sync::mpsc::channel();
    let p = progress.clone();
    let spawned = std::thread::Builder::new()
        .name("seakeep-run".into())
        .stack_size(RUN_STACK)
        .spawn(move || {
            // the receiver is gone only when the waiting thread itself failed
            let _ = tx.send(work(&p));
        });
    if let Err(e) = spawned {
        return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
            "cannot start the run's thread: {e}"
        )));
    }
    let mut last = None;
    let mut rx = rx;
    loop {
        // the receiver goes into the GIL-free wait and comes back (it may not be shared)
        let (got, back) = py.allow_threads(move || (rx.recv_timeout(POLL), rx));
        rx = back;
        match got {
            Ok(out) => return Ok(out),
            Err(RecvTimeoutError::Disconnected) => {
                return Err(pyo3::exceptions::PyRuntimeError::new_err(
                    "the run's thread ended without a result (an internal error; please report it with the input)",
                ))
            }
            Err(RecvTimeoutError::Timeout) => {}
        }
        if let Err(signal) = py.check_signals() {
            progress.stop();
            // the kinds stop within a fraction of a second; the result is dropped
            let _ = py.allow_threads(move || rx.recv());
            return Err(signal);
        }
        if let (Some(cb), Some(s)) = (&callback, progress.status()) {
            if last != Some(s) {
                last = Some(s);
                if let Err(e) = cb.call1(py, (s.done, s.total, s.unit, s.runs, s.capsizes)) {
                    progress.stop();
                    let _ = py.allow_threads(move || rx.recv());
                    return Err(e);
                }
            }
        }
    }
}

/// Runs an input; with `workbook`, also writes the result workbook there (atomically, never
/// over the input). Returns (status, JSON text). Ctrl-C stops the run (`KeyboardInterrupt`);
/// `progress`, when given, is called as `progress(done, total, unit, runs, capsizes)` while a
/// long kind runs.
#[pyfunction]
#[pyo3(signature = (source, is_path, side, workbook=None, progress=None))]
fn run(
    py: Python<'_>,
    source: String,
    is_path: bool,
    side: Vec<(String, String)>,
    workbook: Option<String>,
    progress: Option<PyObject>,
) -> PyResult<(String, String)> {
    watched(py, progress, move |watch| {
        let name = if is_path {
            PathBuf::from(&source)
        } else {
            PathBuf::from("input.json")
        };
        let r = input_of(&source, is_path, side).and_then(|input| {
            let doc = api::run_watched(&input, Detail::Full, watch)?;
            if let Some(w) = &workbook {
                let bytes = doc.workbook()?;
                let inputs: Vec<&std::path::Path> =
                    doc.files_read().iter().map(PathBuf::as_path).collect();
                let mut set = seakeep::workbook::commit::OutputSet::new(&inputs);
                set.add(PathBuf::from(w), bytes);
                set.commit()
                    .map_err(|e| Problems::Internal(format!("cannot write the workbook: {e}")))?;
            }
            Ok(doc.json())
        });
        outcome(r, &name)
    })
}

/// Validates an input and runs its models without tables or workbook. Returns (status,
/// JSON text: the list of warnings, or the failed document). Ctrl-C stops it as [`run`].
#[pyfunction]
#[pyo3(signature = (source, is_path, side, progress=None))]
fn check(
    py: Python<'_>,
    source: String,
    is_path: bool,
    side: Vec<(String, String)>,
    progress: Option<PyObject>,
) -> PyResult<(String, String)> {
    watched(py, progress, move |watch| {
        let name = PathBuf::from(if is_path {
            source.as_str()
        } else {
            "input.json"
        });
        let r = input_of(&source, is_path, side)
            .and_then(|input| api::run_watched(&input, Detail::Results, watch))
            .map(|d| J::from(d.warnings().to_vec()));
        outcome(r, &name)
    })
}

/// The example input of a kind as JSON text (status, text).
#[pyfunction]
fn template(kind: String) -> (String, String) {
    outcome(api::template(&kind), std::path::Path::new(&kind))
}

/// Kinds, models, keys and functions as JSON text.
#[pyfunction]
fn models() -> String {
    api::models_json().to_string()
}

/// The JSON Schemas (result document, input document) as JSON text.
#[pyfunction]
fn schemas() -> (String, String) {
    let names: Vec<&str> = seakeep::kinds::KINDS.iter().map(|k| k.name()).collect();
    (
        seakeep::json_schema::result_schema(&names).to_string(),
        seakeep::json_schema::input_schema().to_string(),
    )
}

/// The engine's version.
#[pyfunction]
fn version() -> &'static str {
    seakeep::kinds::VERSION
}

#[pymodule]
fn _seakeep(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(template, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(schemas, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
