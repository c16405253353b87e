//! The command line (SPEC.md §2): `run`, `check`, `template`, `models`; exit codes 0
//! (success), 2 (invalid input, every problem listed), 1 (internal or output error).

use crate::engine::formulas::FUNCTIONS;
use crate::engine::registry::models;
use crate::engine::Scalar;
use crate::kinds::{self, Kind, RunOutput, TCell, KIND_NAMES, VERSION};
use crate::workbook::commit::{install_signal_cleanup, OutputSet};
use crate::workbook::write::{to_bytes, write_atomic};
use crate::workbook::{Book, Problem};
use clap::{Parser, Subcommand};
use serde_json::{json, Map, Value as J};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// seakeep: closed-form seakeeping, operability and risk models from colour-coded workbooks.
#[derive(Debug, Parser)]
#[command(name = "seakeep", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a workbook and write the result workbook (and JSON with --json).
    Run {
        /// Input workbook (.xlsx, .xlsm, .xls, .ods).
        input: PathBuf,
        /// Output file, or a directory (existing, or ending in '/'); default <stem>.results.xlsx beside the input.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Write the JSON document to FILE, or to stdout with '-'.
        #[arg(long, value_name = "FILE|-")]
        json: Option<String>,
        /// Hide console warnings (they stay in the Log sheet and the JSON).
        #[arg(long)]
        quiet: bool,
        /// External RAO table as CSV (operability kind).
        #[arg(long, value_name = "FILE.csv")]
        rao: Option<PathBuf>,
        /// Simulated maxima as CSV (capsize-risk kind).
        #[arg(long, value_name = "FILE.csv")]
        samples: Option<PathBuf>,
    },
    /// Validate a workbook and run every model; write no workbook.
    Check {
        /// Input workbook.
        input: PathBuf,
        /// Write the JSON document to FILE, or to stdout with '-'.
        #[arg(long, value_name = "FILE|-")]
        json: Option<String>,
    },
    /// Write the example-filled, colour-coded input workbook of a kind.
    Template {
        /// short-term, long-term-vbm, availability, operability or capsize-risk.
        kind: String,
        /// Output file (default ./KIND.xlsx).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// List kinds, models, keys and plugin-formula functions.
    Models {
        /// As JSON on stdout.
        #[arg(long)]
        json: bool,
    },
}

/// A spinner on stderr for runs longer than about a second, on a terminal only (none when
/// piped or with `--quiet`); it appears after one second and is cleared at the end.
struct Progress {
    bar: indicatif::ProgressBar,
    stop: std::sync::Arc<std::sync::atomic::AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    fn start(quiet: bool, message: String) -> Option<Self> {
        use std::io::IsTerminal;
        if quiet || !std::io::stderr().is_terminal() {
            return None;
        }
        let bar =
            indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::hidden());
        if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
            bar.set_style(style);
        }
        bar.set_message(message);
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let (b, s) = (bar.clone(), stop.clone());
        let thread = std::thread::spawn(move || {
            for _ in 0..20 {
                std::thread::sleep(std::time::Duration::from_millis(50));
                if s.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
            }
            b.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            b.enable_steady_tick(std::time::Duration::from_millis(120));
        });
        Some(Self {
            bar,
            stop,
            thread: Some(thread),
        })
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        self.bar.finish_and_clear();
    }
}

/// An outcome that maps to an exit code.
enum Failure {
    /// Exit 2: invalid input.
    Input(Option<&'static str>, Vec<Problem>),
    /// Exit 1: internal error or output that cannot be written.
    Internal(String),
    /// Exit 2: outputs that would overwrite an input or each other (nothing is read).
    Refused(String),
}

/// Parses the arguments and runs the command.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = install_signal_cleanup() {
        eprintln!("warning: no Ctrl-C handler: {e}");
    }
    match cli.command {
        Command::Run {
            input,
            output,
            json,
            quiet,
            rao,
            samples,
        } => run(
            &input,
            output.as_deref(),
            json.as_deref(),
            quiet,
            rao.as_deref(),
            samples.as_deref(),
            true,
        ),
        Command::Check { input, json } => {
            run(&input, None, json.as_deref(), false, None, None, false)
        }
        Command::Template { kind, output } => template(&kind, output),
        Command::Models { json } => list_models(json),
    }
}

fn output_path(input: &Path, output: Option<&Path>) -> Result<PathBuf, Problem> {
    let stem = input
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "seakeep".into());
    let name = format!("{stem}.results.xlsx");
    let path = match output {
        None => input.with_file_name(name),
        Some(o) => {
            let s = o.to_string_lossy();
            if o.is_dir() {
                o.join(name)
            } else if s.ends_with('/') || s.ends_with(std::path::MAIN_SEPARATOR) {
                std::fs::create_dir_all(o).map_err(|e| {
                    Problem::general(format!("cannot create the folder {}: {e}", o.display()))
                })?;
                o.join(name)
            } else {
                o.to_path_buf()
            }
        }
    };
    if !path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xlsx"))
    {
        return Err(Problem::general(format!(
            "the output {} must be an .xlsx file",
            path.display()
        )));
    }
    Ok(path)
}

/// Refuses outputs that are inputs or each other, before any work is done.
fn check_outputs(
    input: &Path,
    side: &[Option<&Path>],
    out_path: Option<&Path>,
    json: Option<&str>,
) -> Result<(), Failure> {
    let inputs: Vec<&Path> = std::iter::once(input)
        .chain(side.iter().flatten().copied())
        .collect();
    let json_path = json.filter(|j| *j != "-").map(Path::new);
    let outputs: Vec<&Path> = out_path.into_iter().chain(json_path).collect();
    OutputSet::check_paths(&inputs, &outputs).map_err(|e| Failure::Refused(e.to_string()))
}

/// The JSON document as bytes, for stdout (`-`) or a file.
fn json_bytes(doc: &J) -> Result<Vec<u8>, Failure> {
    serde_json::to_string_pretty(doc)
        .map(|t| (t + "\n").into_bytes())
        .map_err(|e| Failure::Internal(e.to_string()))
}

/// Commits the run's outputs together: the workbook (if any) and the JSON file (if any);
/// JSON for `-` goes to stdout after the files are in place.
fn commit_outputs(
    inputs: &[&Path],
    workbook: Option<(&Path, Vec<u8>)>,
    json: Option<&str>,
    doc: &J,
) -> Result<(), Failure> {
    let text = match json {
        Some(_) => Some(json_bytes(doc)?),
        None => None,
    };
    let mut set = OutputSet::new(inputs);
    if let Some((p, bytes)) = workbook {
        set.add(p.to_path_buf(), bytes);
    }
    if let (Some(j), Some(t)) = (json.filter(|j| *j != "-"), &text) {
        set.add(PathBuf::from(j), t.clone());
    }
    set.commit().map_err(|e| Failure::Internal(e.to_string()))?;
    if let (Some("-"), Some(t)) = (json, &text) {
        print!("{}", String::from_utf8_lossy(t));
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn run(
    input: &Path,
    output: Option<&Path>,
    json: Option<&str>,
    quiet: bool,
    rao: Option<&Path>,
    samples: Option<&Path>,
    write: bool,
) -> ExitCode {
    let side = [rao, samples];
    let inputs: Vec<&Path> = std::iter::once(input)
        .chain(side.iter().flatten().copied())
        .collect();
    let progress = Progress::start(quiet, format!("running {}", input.display()));
    let outcome = (|| -> Result<(&'static dyn Kind, RunOutput, Option<PathBuf>), Failure> {
        let out_path = if write {
            Some(output_path(input, output).map_err(|p| Failure::Input(None, vec![p]))?)
        } else {
            None
        };
        check_outputs(input, &side, out_path.as_deref(), json)?;
        let mut book = Book::open(input).map_err(|p| Failure::Input(None, vec![p]))?;
        if let Some(s) = samples {
            book.side_files.insert("samples".into(), s.to_path_buf());
        }
        if let Some(r) = rao {
            book.side_files.insert("rao".into(), r.to_path_buf());
        }
        let kind = kinds::detect(&book).map_err(|p| Failure::Input(None, vec![p]))?;
        for (flag, given, owner) in [
            ("--rao", rao.is_some(), "operability"),
            ("--samples", samples.is_some(), "capsize-risk"),
        ] {
            if given && kind.name() != owner {
                return Err(Failure::Input(
                    Some(kind.name()),
                    vec![Problem::general(format!(
                        "{flag} applies to the {owner} kind, not to {}",
                        kind.name()
                    ))],
                ));
            }
        }
        let result = kind
            .run(&book)
            .map_err(|p| Failure::Input(Some(kind.name()), p))?;
        Ok((kind, result, out_path))
    })();
    drop(progress);
    match outcome {
        Ok((kind, result, path)) => {
            if !quiet {
                for w in &result.warnings {
                    eprintln!("warning: {w}");
                }
            }
            let doc = success_json(kind, input, &result);
            let workbook = match &path {
                Some(p) => match to_bytes(&result.workbook) {
                    Ok(b) => Some((p.as_path(), b)),
                    Err(e) => {
                        eprintln!("error: cannot build the workbook: {e}");
                        return ExitCode::from(1);
                    }
                },
                None => None,
            };
            if let Err(Failure::Internal(e) | Failure::Refused(e)) =
                commit_outputs(&inputs, workbook, json, &doc)
            {
                eprintln!("error: {e}; nothing was written");
                return ExitCode::from(1);
            }
            if !quiet {
                match (&path, json.filter(|j| *j != "-")) {
                    (Some(p), j) => {
                        eprintln!("wrote {}", p.display());
                        if let Some(j) = j {
                            eprintln!("wrote {j}");
                        }
                    }
                    (None, j) => {
                        eprintln!(
                            "{}: {} is valid ({} results)",
                            kind.name(),
                            input.display(),
                            result.results.len()
                        );
                        if let Some(j) = j {
                            eprintln!("wrote {j}");
                        }
                    }
                }
            }
            ExitCode::SUCCESS
        }
        Err(Failure::Input(kind, problems)) => {
            for p in &problems {
                eprintln!("error: {p}");
            }
            eprintln!(
                "{} problem(s) found in {}; nothing was written",
                problems.len(),
                input.display()
            );
            let doc = json!({
                "seakeep": VERSION,
                "kind": kind,
                "input": input.display().to_string(),
                "ok": false,
                "warnings": [],
                "errors": problems,
            });
            if let Err(Failure::Internal(e) | Failure::Refused(e)) =
                commit_outputs(&inputs, None, json, &doc)
            {
                eprintln!("error: {e}");
                return ExitCode::from(1);
            }
            ExitCode::from(2)
        }
        Err(Failure::Refused(msg)) => {
            eprintln!("error: {msg}");
            eprintln!("nothing was written");
            ExitCode::from(2)
        }
        Err(Failure::Internal(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}

fn scalar_json(v: Option<Scalar>) -> J {
    match v {
        Some(Scalar::Number(x)) if x.is_finite() => json!(x),
        Some(Scalar::Bool(b)) => json!(b),
        _ => J::Null,
    }
}

/// The JSON document of a successful run (SPEC.md §3).
pub fn success_json(kind: &dyn Kind, input: &Path, r: &RunOutput) -> J {
    let mut results = Map::new();
    for e in &r.results {
        let v = match (e.key.starts_with("n_") && e.key != "n_peaks", e.value) {
            (true, Some(Scalar::Number(x))) if x.fract() == 0.0 => json!(x as i64),
            _ => scalar_json(e.value),
        };
        results.insert(e.key.clone(), v);
    }
    let mut tables = Map::new();
    for t in &r.tables {
        let rows: Vec<J> = t
            .rows
            .iter()
            .map(|row| {
                J::Array(
                    row.iter()
                        .map(|c| match c {
                            TCell::Num(x) => json!(x),
                            TCell::Text(s) => json!(s),
                            TCell::Bool(b) => json!(b),
                            TCell::Null => J::Null,
                        })
                        .collect(),
                )
            })
            .collect();
        tables.insert(
            t.name.to_string(),
            json!({ "columns": t.columns, "rows": rows }),
        );
    }
    json!({
        "seakeep": VERSION,
        "kind": kind.name(),
        "input": input.display().to_string(),
        "ok": true,
        "results": results,
        "tables": tables,
        "warnings": r.warnings,
        "errors": [],
    })
}

fn template(kind: &str, output: Option<PathBuf>) -> ExitCode {
    let Some(k) = kinds::by_name(kind) else {
        let known: Vec<&str> = KIND_NAMES.iter().map(|k| k.0).collect();
        if known.contains(&kind) {
            eprintln!(
                "error: the {kind} kind is specified but not implemented in seakeep {VERSION} yet"
            );
        } else {
            eprintln!(
                "error: unknown kind '{kind}'; the kinds are {}",
                known.join(", ")
            );
        }
        return ExitCode::from(2);
    };
    let path = output.unwrap_or_else(|| PathBuf::from(format!("{kind}.xlsx")));
    match to_bytes(&k.template())
        .map_err(|e| e.to_string())
        .and_then(|b| write_atomic(&path, &b).map_err(|e| e.to_string()))
    {
        Ok(()) => {
            eprintln!("wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

fn list_models(as_json: bool) -> ExitCode {
    let kinds_json: Vec<J> = KIND_NAMES
        .iter()
        .map(|(name, sig)| {
            let k = kinds::by_name(name);
            json!({
                "kind": name,
                "signature_sheet": sig,
                "implemented": k.is_some(),
                "models": k.map(|k| k.models().to_vec()).unwrap_or_default(),
                "input_keys": k.map(|k| kinds::schema::input_keys(k.sheets())).unwrap_or_default(),
                "result_keys": k.map(|k| k.result_keys().iter().map(|r| r.key).collect::<Vec<_>>()).unwrap_or_default(),
            })
        })
        .collect();
    let models_json: Vec<J> = models()
        .map(|m| json!({"id": m.id(), "title": m.title(), "spec": m.spec(), "tags": m.tags(), "used_by": m.used_by(), "implementation": m.implementation()}))
        .collect();
    let functions: Vec<J> = FUNCTIONS
        .iter()
        .map(|(f, d)| json!({"function": f, "description": d}))
        .collect();
    if as_json {
        let doc = json!({"seakeep": VERSION, "kinds": kinds_json, "models": models_json, "functions": functions});
        match serde_json::to_string_pretty(&doc) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(1);
            }
        }
        return ExitCode::SUCCESS;
    }
    println!("seakeep {VERSION}\n\nKinds:");
    for (name, sig) in KIND_NAMES {
        let state = if kinds::by_name(name).is_some() {
            ""
        } else {
            "  (not implemented yet)"
        };
        println!("  {name:<15} signature sheet '{sig}'{state}");
    }
    println!("\nModels:");
    for m in models() {
        let tags: Vec<String> = m.tags().iter().map(|t| format!("[{t:?}]")).collect();
        println!(
            "  {:<20} {} {} ({})",
            m.id(),
            tags.join(""),
            m.title(),
            m.spec()
        );
    }
    for k in kinds::KINDS {
        println!("\nKind {}: input keys", k.name());
        println!("  {}", kinds::schema::input_keys(k.sheets()).join(", "));
        println!("Kind {}: result keys", k.name());
        println!(
            "  {}",
            k.result_keys()
                .iter()
                .map(|r| r.key)
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    println!("\nPlugin-formula functions (evalexpr, floating point):");
    for (f, d) in FUNCTIONS {
        println!("  {f:<28} {d}");
    }
    ExitCode::SUCCESS
}
