//! The command line (docs/CONTRACT.md §2): `run`, `check`, `template`, `models`; exit codes 0
//! (success), 2 (invalid input, every problem listed), 1 (internal or output error).

use crate::engine::registry::models;
use crate::engine::Scalar;
use crate::kinds::{self, AnyKind, KINDS, VERSION};
use crate::workbook::commit::{install_signal_cleanup, CommitError, OutputSet};
use crate::workbook::write::{to_bytes, write_atomic};
use crate::workbook::Problem;
use clap::{Arg, CommandFactory, FromArgMatches, Parser, Subcommand};
use serde_json::Value as J;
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
    /// Run a workbook or JSON input document and write the result workbook (and JSON with
    /// --json); several inputs or a folder run as a batch into the -o folder.
    Run {
        /// Input workbook (.xlsx, .xlsm, .xls, .ods) or JSON input document (.json); several,
        /// or a folder, for a batch.
        #[arg(required = true, num_args = 1..)]
        inputs: Vec<PathBuf>,
        /// Output file, or a directory (existing, or ending in '/'); default <stem>.results.xlsx beside the input.
        /// A batch needs a folder: each input's results and batch_summary.{xlsx,json} go there.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// A batch: also the inputs in the given folders' subfolders.
        #[arg(long)]
        recursive: bool,
        /// A batch: the number of inputs run at once (default: one per core).
        #[arg(long, value_name = "N")]
        jobs: Option<usize>,
        /// A batch: run only the K-th of N deterministic slices of the inputs (1 ≤ K ≤ N), for
        /// a job array; the summary is batch_summary.K-of-N.{xlsx,json}.
        #[arg(long, value_name = "K/N")]
        shard: Option<crate::batch::Shard>,
        /// Write the JSON document to FILE, or to stdout with '-'.
        #[arg(long, value_name = "FILE|-")]
        json: Option<String>,
        /// Print only errors: no warnings, no "wrote" lines (warnings stay in the Log sheet and the JSON).
        #[arg(long)]
        quiet: bool,
    },
    /// Validate a workbook or JSON input document and run every model; write no workbook.
    Check {
        /// Input workbook (.xlsx, .xlsm, .xls, .ods) or JSON input document (.json).
        input: PathBuf,
        /// Write the JSON document to FILE, or to stdout with '-'.
        #[arg(long, value_name = "FILE|-")]
        json: Option<String>,
        /// Print only errors: no warnings, no "is valid" line (warnings stay in the JSON).
        #[arg(long)]
        quiet: bool,
    },
    /// Write the example-filled, colour-coded input workbook of a kind.
    Template {
        /// The kind (its names are listed by the kinds).
        kind: String,
        /// Output file (default ./KIND.xlsx).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Replace an existing file.
        #[arg(long)]
        force: bool,
        /// Write the example input as a JSON input document instead (default ./KIND.json).
        #[arg(long)]
        json: bool,
    },
    /// Print the JSON Schema (draft 2020-12) of the result document (or, with --input, of
    /// the input document).
    Schema {
        /// The schema of the input document (a result document's `inputs`).
        #[arg(long)]
        input: bool,
    },
    /// Join the summaries of a sharded batch (batch_summary.K-of-N.json in each folder) into
    /// one batch_summary.{xlsx,json}.
    MergeSummaries {
        /// Folders holding shard summaries.
        #[arg(required = true, num_args = 1..)]
        dirs: Vec<PathBuf>,
        /// Folder for the merged summary (default: the first folder).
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
struct Spinner {
    bar: indicatif::ProgressBar,
    stop: std::sync::Arc<std::sync::atomic::AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Spinner {
    /// Shows `message` with the counts of `progress` (the run's handle).
    fn start(quiet: bool, message: String, progress: &kinds::Progress) -> Option<Self> {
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
        let (b, s, p) = (bar.clone(), stop.clone(), progress.clone());
        let thread = std::thread::spawn(move || {
            for _ in 0..20 {
                std::thread::sleep(std::time::Duration::from_millis(50));
                if s.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
            }
            b.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            b.enable_steady_tick(std::time::Duration::from_millis(120));
            // a simulation reports its progress: parts done / to do, runs, capsizes
            let base = b.message();
            while !s.load(std::sync::atomic::Ordering::Relaxed) {
                if let Some(st) = p.status() {
                    b.set_message(format!(
                        "{base}: {}/{} {}, {} simulations, {} capsized",
                        st.done, st.total, st.unit, st.runs, st.capsizes
                    ));
                }
                // short, so that the end of the run is not kept waiting
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
        });
        Some(Self {
            bar,
            stop,
            thread: Some(thread),
        })
    }
}

impl Drop for Spinner {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        self.bar.finish_and_clear();
    }
}

/// `seakeep schema`: the JSON Schema of the result document, or with `input` of the input
/// document, on stdout.
fn schema(input: bool) -> ExitCode {
    let names: Vec<&str> = KINDS.iter().map(|k| k.name()).collect();
    let schema = if input {
        let mut s = crate::json_schema::input_schema();
        s["$schema"] = serde_json::json!("https://json-schema.org/draft/2020-12/schema");
        s["$id"] = serde_json::json!("urn:seakeep:input-document:1");
        s["title"] = serde_json::json!("seakeep input document");
        s["properties"]["kind"]["enum"] = serde_json::json!(names);
        s
    } else {
        crate::json_schema::result_schema(&names)
    };
    match serde_json::to_string_pretty(&schema) {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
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

/// The side-file flags of every kind (`--rao`, `--samples`, …), declared by the kinds.
/// A flag several kinds read (`--hull`) is declared once, naming them all.
fn side_args() -> Vec<Arg> {
    let mut flags: Vec<(&'static str, &'static str, Vec<&'static str>)> = Vec::new();
    for (s, k) in kinds::side_inputs() {
        match flags.iter_mut().find(|(name, _, _)| *name == s.name) {
            Some((_, _, owners)) => owners.push(k.name()),
            None => flags.push((s.name, s.help, vec![k.name()])),
        }
    }
    flags
        .into_iter()
        .map(|(name, help, owners)| {
            let which = match owners.as_slice() {
                [one] => format!("{one} kind"),
                many => format!("{} kinds", many.join(", ")),
            };
            Arg::new(name)
                .long(name)
                .value_name("FILE.csv")
                .value_parser(clap::value_parser!(PathBuf))
                .help(format!("{help} ({which})"))
        })
        .collect()
}

/// The flags of the result tables the kinds write as CSV when asked (`--samples-out`, …),
/// declared by the kinds.
fn side_out_args() -> Vec<Arg> {
    kinds::side_outputs()
        .map(|(s, k)| {
            Arg::new(s.name)
                .long(s.name)
                .value_name("FILE.csv")
                .value_parser(clap::value_parser!(PathBuf))
                .help(format!("{} ({} kind)", s.help, k.name()))
        })
        .collect()
}

/// What `run` and `check` are asked to do.
struct RunArgs<'a> {
    input: &'a Path,
    output: Option<&'a Path>,
    json: Option<&'a str>,
    /// `--samples-out`, `--waves-out`: result tables also written as CSV.
    csv_out: Vec<(&'static kinds::SideOutput, &'a Path)>,
    quiet: bool,
    side: Vec<(&'static str, PathBuf)>,
    write: bool,
}

/// What a batch `run` is asked to do.
struct BatchArgs<'a> {
    inputs: &'a [PathBuf],
    output: Option<&'a Path>,
    json: Option<&'a str>,
    quiet: bool,
    recursive: bool,
    jobs: Option<usize>,
    shard: Option<crate::batch::Shard>,
    side: &'a [(&'static str, PathBuf)],
}

/// A progress bar of a batch on stderr, on a terminal only (none when piped or quiet).
fn batch_bar(quiet: bool, n: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(n as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:30} {pos}/{len} inputs ({elapsed}, about {eta} left)",
    ) {
        bar.set_style(style);
    }
    Some(bar)
}

/// Runs several inputs (files, folders) into one folder with a summary (see
/// [`crate::batch`]); exit 2 if any input was invalid, else 1 if any failed.
fn batch_run(b: &BatchArgs<'_>) -> ExitCode {
    let refuse = |msg: String| {
        eprintln!("error: {msg}");
        eprintln!("nothing was run");
        ExitCode::from(2)
    };
    // what the arguments name first: a missing path or an empty folder is the real mistake
    let (all, skipped) =
        match crate::batch::plan_noting(b.inputs, b.output.unwrap_or(Path::new("")), b.recursive) {
            Ok(p) => p,
            Err(e) => return refuse(e),
        };
    if !b.quiet {
        for s in &skipped {
            eprintln!(
                "note: {} is not run: it is named like a seakeep result (<stem>.results.xlsx or .json, batch_summary.*); rename it to run it",
                s.display()
            );
        }
    }
    if b.json.is_some() {
        return refuse("--json applies to one input; a batch writes each input's <stem>.results.json and batch_summary.json into the -o folder".into());
    }
    if let Some((name, _)) = b.side.first() {
        return refuse(format!("--{name} applies to one input; in a batch, name side files in each JSON input document's \"side_files\""));
    }
    let Some(out) = b.output else {
        return refuse("a batch (several inputs or a folder) needs -o FOLDER for its results and batch_summary.xlsx".into());
    };
    if out.is_file() {
        return refuse(format!(
            "-o {}: a batch writes into a folder, and this is a file",
            out.display()
        ));
    }
    let total = all.len();
    // the summary may overwrite no input of the whole batch either
    let all_paths: Vec<PathBuf> = all.iter().map(|p| p.input.clone()).collect();
    let inputs: Vec<&Path> = all_paths.iter().map(PathBuf::as_path).collect();
    let planned = match crate::batch::checked_shard(all, b.shard) {
        Ok(p) => p,
        Err(e) => return refuse(e),
    };
    let bar = batch_bar(b.quiet, planned.len());
    let say = |line: String| match &bar {
        Some(bar) => bar.suspend(|| eprintln!("{line}")),
        None => eprintln!("{line}"),
    };
    let tick = |r: &crate::batch::Row| {
        for e in &r.errors {
            say(format!("error: {}: {e}", r.input));
        }
        if !b.quiet {
            for w in &r.warnings {
                say(format!("warning: {}: {w}", r.input));
            }
        }
        if let Some(bar) = &bar {
            bar.inc(1);
        }
    };
    let rows = match crate::batch::run_all(&planned, b.jobs, &tick) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let written = crate::batch::write_summary(out, &rows, b.shard, total, &inputs);
    let count = |s: crate::batch::Status| rows.iter().filter(|r| r.status == s).count();
    let code = crate::batch::exit_code(&rows);
    match written {
        Ok((x, j)) => {
            if !b.quiet {
                eprintln!("wrote {} and {}", x.display(), j.display());
            }
        }
        Err(e) => {
            eprintln!("error: the summary: {e}");
            return ExitCode::from(1);
        }
    }
    if !b.quiet || code != 0 {
        eprintln!(
            "batch: {} input(s): {} ok, {} invalid, {} failed",
            rows.len(),
            count(crate::batch::Status::Ok),
            count(crate::batch::Status::Invalid),
            count(crate::batch::Status::Failed)
        );
    }
    ExitCode::from(code)
}

/// Joins shard summaries into one; exit 2/1/0 by the rows as a batch, 1 when a shard or an
/// input is missing.
fn merge_summaries(dirs: &[PathBuf], output: Option<&Path>) -> ExitCode {
    let merged = match crate::batch::merge(dirs) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    for m in &merged.missing {
        eprintln!("warning: {m}");
    }
    let Some(out) = output.or(dirs.first().map(PathBuf::as_path)) else {
        return ExitCode::from(2);
    };
    let read: Vec<&Path> = merged.files.iter().map(PathBuf::as_path).collect();
    match crate::batch::write_summary(out, &merged.rows, None, merged.total, &read) {
        Ok((x, j)) => eprintln!(
            "merged {} summaries ({} of {} inputs): wrote {} and {}",
            merged.files.len(),
            merged.rows.len(),
            merged.total,
            x.display(),
            j.display()
        ),
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    }
    match crate::batch::exit_code(&merged.rows) {
        0 if !merged.missing.is_empty() => ExitCode::from(1),
        c => ExitCode::from(c),
    }
}

/// The side inputs given to `run` or `check` (`--hull`, `--samples`, …), each name once.
fn given_side_inputs(matches: &clap::ArgMatches) -> Vec<(&'static str, PathBuf)> {
    matches
        .subcommand_matches("run")
        .or_else(|| matches.subcommand_matches("check"))
        .map(|m| {
            let mut side: Vec<(&'static str, PathBuf)> = Vec::new();
            for (s, _) in kinds::side_inputs() {
                if side.iter().all(|(n, _)| *n != s.name) {
                    if let Some(p) = m.get_one::<PathBuf>(s.name) {
                        side.push((s.name, p.clone()));
                    }
                }
            }
            side
        })
        .unwrap_or_default()
}

/// The side outputs given to `run` (`--samples-out`, `--waves-out`).
fn given_side_outputs(matches: &clap::ArgMatches) -> Vec<(&'static kinds::SideOutput, PathBuf)> {
    matches
        .subcommand_matches("run")
        .map(|m| {
            kinds::side_outputs()
                .filter_map(|(s, _)| m.get_one::<PathBuf>(s.name).map(|p| (s, p.clone())))
                .collect()
        })
        .unwrap_or_default()
}

/// Exit 2 with the message when `run`'s flags do not go together: a side output of a batch,
/// or `--jobs` outside 1 to the cap.
fn refused_flags(
    batch: bool,
    csv_out: &[(&'static kinds::SideOutput, &Path)],
    jobs: Option<usize>,
) -> Option<ExitCode> {
    if let (true, Some((c, _))) = (batch, csv_out.first()) {
        eprintln!(
            "error: --{} writes a table of one run, not of a batch; nothing was written",
            c.name
        );
        return Some(ExitCode::from(2));
    }
    if let Some(n) = jobs {
        let cap = crate::batch::max_jobs();
        if n == 0 || n > cap {
            eprintln!(
                        "error: --jobs {n}: give 1 to {cap} (at most {} × the machine's {} cores: more inputs at once only share the same cores); nothing was run",
                        crate::batch::JOBS_PER_CORE,
                        cap / crate::batch::JOBS_PER_CORE
                    );
            return Some(ExitCode::from(2));
        }
    }
    None
}

/// Parses the arguments and runs the command.
pub fn main() -> ExitCode {
    let matches = Cli::command()
        .mut_subcommand("run", |c| c.args(side_args()))
        .mut_subcommand("check", |c| c.args(side_args()))
        .mut_subcommand("run", |c| c.args(side_out_args()))
        .mut_subcommand("template", |c| {
            let names: Vec<&str> = KINDS.iter().map(|k| k.name()).collect();
            c.mut_arg("kind", |a| a.help(names.join(", ")))
        })
        .get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    // The pool's threads get a main thread's stack: design variants evaluate their plugin
    // formulas there, and the formula engine's nesting limit is sized for 8 MiB. (An error
    // means the pool was already built; it then keeps its own size.)
    let _ = rayon::ThreadPoolBuilder::new()
        .stack_size(8 << 20)
        .build_global();
    if let Err(e) = install_signal_cleanup() {
        eprintln!("warning: no Ctrl-C handler: {e}");
    }
    let side = given_side_inputs(&matches);
    let side_out = given_side_outputs(&matches);
    match cli.command {
        Command::Run {
            inputs,
            output,
            json,
            quiet,
            recursive,
            jobs,
            shard,
        } => {
            let csv_out: Vec<(&'static kinds::SideOutput, &Path)> =
                side_out.iter().map(|(c, p)| (*c, p.as_path())).collect();
            let batch = inputs.len() > 1
                || inputs.iter().any(|p| p.is_dir())
                || recursive
                || jobs.is_some()
                || shard.is_some();
            if let Some(refused) = refused_flags(batch, &csv_out, jobs) {
                return refused;
            }
            if batch {
                return batch_run(&BatchArgs {
                    inputs: &inputs,
                    output: output.as_deref(),
                    json: json.as_deref(),
                    quiet,
                    recursive,
                    jobs,
                    shard,
                    side: &side,
                });
            }
            let Some(input) = inputs.first() else {
                return ExitCode::from(2);
            };
            run(&RunArgs {
                input,
                output: output.as_deref(),
                json: json.as_deref(),
                csv_out,
                quiet,
                side,
                write: true,
            })
        }
        Command::Check { input, json, quiet } => run(&RunArgs {
            input: &input,
            output: None,
            json: json.as_deref(),
            csv_out: Vec::new(),
            quiet,
            side,
            write: false,
        }),
        Command::Template {
            kind,
            output,
            force,
            json,
        } => template(&kind, output, force, json),
        Command::Schema { input } => schema(input),
        Command::MergeSummaries { dirs, output } => merge_summaries(&dirs, output.as_deref()),
        Command::Models { json } => list_models(json),
    }
}

fn output_path(input: &Path, output: Option<&Path>) -> Result<PathBuf, Problem> {
    let stem = input
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "seakeep".into());
    // a result run again keeps its name: x.results.xlsx gives x.results.xlsx, never
    // x.results.results.xlsx
    let stem = stem.strip_suffix(".results").unwrap_or(&stem);
    let name = format!("{stem}.results.xlsx");
    let path = match output {
        None => {
            let beside = input.with_file_name(&name);
            if beside.file_name() == input.file_name() {
                return Err(Problem::general(format!(
                    "the result would replace its input {}: give -o (a folder or another file name)",
                    input.display()
                )));
            }
            beside
        }
        Some(o) => {
            let s = o.to_string_lossy();
            if o.is_dir() {
                o.join(name)
            } else if s.ends_with('/') || s.ends_with(std::path::MAIN_SEPARATOR) {
                // created when the outputs are committed, so a failed run leaves no folder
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
    inputs: &[&Path],
    out_path: Option<&Path>,
    json: Option<&str>,
    csv_out: &[(&'static kinds::SideOutput, &Path)],
) -> Result<(), Failure> {
    let json_path = json.filter(|j| *j != "-").map(Path::new);
    let refused = |option: &str, e: CommitError| match e {
        // a directory where a file must go cannot be written: an output error
        CommitError::IsDirectory(_) => Failure::Internal(format!("{option}: {e}")),
        _ => Failure::Refused(format!("{option}: {e}")),
    };
    if let Some(out) = out_path {
        OutputSet::check_paths(inputs, &[out]).map_err(|e| refused("-o", e))?;
    }
    if let Some(j) = json_path {
        OutputSet::check_paths(inputs, &[j]).map_err(|e| refused("--json", e))?;
    }
    for (c, p) in csv_out {
        OutputSet::check_paths(inputs, &[p]).map_err(|e| refused(&format!("--{}", c.name), e))?;
    }
    // two outputs that are one file: both options named
    let labelled: Vec<(String, &Path)> = out_path
        .map(|p| ("-o".to_string(), p))
        .into_iter()
        .chain(json_path.map(|p| ("--json".to_string(), p)))
        .chain(csv_out.iter().map(|(c, p)| (format!("--{}", c.name), *p)))
        .collect();
    for (i, (la, a)) in labelled.iter().enumerate() {
        for (lb, b) in &labelled[i + 1..] {
            OutputSet::check_paths(&[], &[a, b])
                .map_err(|e| refused(&format!("{la} and {lb}"), e))?;
        }
    }
    Ok(())
}

/// The JSON document as bytes, for stdout (`-`) or a file.
fn json_bytes(doc: &J) -> Result<Vec<u8>, Failure> {
    finish_json(serde_json::to_vec_pretty(doc))
}

/// The serialised JSON document with its final newline.
fn finish_json(bytes: Result<Vec<u8>, serde_json::Error>) -> Result<Vec<u8>, Failure> {
    let mut bytes = bytes.map_err(|e| Failure::Internal(e.to_string()))?;
    bytes.push(b'\n');
    // the buffer grew by doubling: give the slack back before the workbook's peak
    bytes.shrink_to_fit();
    Ok(bytes)
}

/// Commits the run's outputs together: the workbook (if any) and the JSON file (if any);
/// JSON for `-` goes to stdout after the files are in place.
fn commit_outputs(
    inputs: &[&Path],
    workbook: Option<(&Path, Vec<u8>)>,
    json: Option<&str>,
    text: Option<Vec<u8>>,
    extra: Vec<(&Path, Vec<u8>)>,
) -> Result<(), String> {
    let text = json.and(text);
    let mut set = OutputSet::new(inputs);
    if let Some((p, bytes)) = workbook {
        set.add(p.to_path_buf(), bytes);
    }
    if let (Some(j), Some(t)) = (json.filter(|j| *j != "-"), &text) {
        set.add(PathBuf::from(j), t.clone());
    }
    for (p, bytes) in extra {
        set.add(p.to_path_buf(), bytes);
    }
    set.commit().map_err(|e| e.to_string())?;
    if let (Some("-"), Some(t)) = (json, &text) {
        print!("{}", String::from_utf8_lossy(t));
    }
    Ok(())
}

/// Reads, checks the side files against the kind, and runs every case.
fn execute(
    a: &RunArgs<'_>,
    inputs: &[&Path],
    progress: &kinds::Progress,
) -> Result<(crate::api::Document, Option<PathBuf>), Failure> {
    let out_path = if a.write {
        Some(output_path(a.input, a.output).map_err(|p| Failure::Input(None, vec![p]))?)
    } else {
        None
    };
    check_outputs(inputs, out_path.as_deref(), a.json, &a.csv_out)?;
    let input = a
        .side
        .iter()
        .fold(crate::api::Input::file(a.input), |i, (n, p)| {
            i.side_file(*n, p.clone())
        });
    // the input echo only for a JSON document, the result workbook only when it is written
    let detail = match (a.write, a.json) {
        (true, Some(_)) => kinds::Detail::Full,
        (true, None) => kinds::Detail::Workbook,
        (false, _) => kinds::Detail::Json,
    };
    let doc = crate::api::run_watched(&input, detail, progress).map_err(|e| match e {
        crate::api::Problems::Invalid { kind, problems } => Failure::Input(kind, problems),
        crate::api::Problems::Internal(m) => {
            Failure::Internal(format!("internal error, {m}; nothing was written"))
        }
        crate::api::Problems::Interrupted => {
            Failure::Internal("the run was interrupted; nothing was written".to_string())
        }
    })?;
    Ok((doc, out_path))
}

fn run(a: &RunArgs<'_>) -> ExitCode {
    // the side files a JSON document names are inputs too, known before any work
    let named = if crate::input_json::is_json(a.input) {
        crate::input_json::side_files_of(a.input)
    } else {
        Vec::new()
    };
    let inputs: Vec<&Path> = std::iter::once(a.input)
        .chain(a.side.iter().map(|(_, p)| p.as_path()))
        .chain(named.iter().map(PathBuf::as_path))
        .collect();
    let progress = kinds::Progress::new();
    let spinner = Spinner::start(a.quiet, format!("running {}", a.input.display()), &progress);
    let outcome = execute(a, &inputs, &progress);
    drop(spinner);
    match outcome {
        Ok((doc, path)) => succeeded(a, &inputs, &doc, path.as_deref()),
        Err(Failure::Input(kind, problems)) => {
            for p in &problems {
                eprintln!("error: {p}");
            }
            eprintln!(
                "{} problem(s) found in {}; nothing was written",
                problems.len(),
                a.input.display()
            );
            let doc = crate::api::Problems::Invalid { kind, problems }.to_json(a.input);
            let text = json_bytes(&doc).ok();
            if let Err(e) = commit_outputs(&inputs, None, a.json, text, Vec::new()) {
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

/// Writes the outputs of a successful run together and tells what was written.
fn succeeded(
    a: &RunArgs<'_>,
    inputs: &[&Path],
    d: &crate::api::Document,
    path: Option<&Path>,
) -> ExitCode {
    let result = d.output();
    if !a.quiet {
        for w in &result.warnings {
            eprintln!("warning: {w}");
        }
    }
    // the tables asked for as CSV, before anything is written
    let mut csv = Vec::with_capacity(a.csv_out.len());
    for (c, p) in &a.csv_out {
        match result.tables.iter().find(|t| t.name == c.table) {
            Some(t) => csv.push((*p, t.to_csv().into_bytes())),
            None => {
                eprintln!(
                    "error: --{}: {} {}; nothing was written",
                    c.name,
                    a.input.display(),
                    c.needs
                );
                return ExitCode::from(2);
            }
        }
    }
    // The workbook, then the JSON document (only when asked for) as bytes, its tables written
    // straight from the results: the two peaks do not add up.
    let workbook = match path.map(|p| d.workbook().map(|b| (p, b))).transpose() {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let text = match a.json.map(|_| finish_json(d.json_pretty())).transpose() {
        Ok(t) => t,
        Err(_) => {
            eprintln!(
                "error: internal error, cannot serialise the JSON document; nothing was written"
            );
            return ExitCode::from(1);
        }
    };
    // A new output folder (`-o new/dir/`) is made only now, and removed again if the outputs
    // cannot be written.
    let created = match new_output_folder(a.output) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}; nothing was written");
            return ExitCode::from(1);
        }
    };
    if let Err(e) = commit_outputs(inputs, workbook, a.json, text, csv) {
        for d in &created {
            let _ = std::fs::remove_dir(d);
        }
        eprintln!("error: {e}; nothing was written");
        return ExitCode::from(1);
    }
    if !a.quiet {
        say_written(a, d, path);
    }
    ExitCode::SUCCESS
}

/// The folder of `-o new/dir/` (a path ending in a separator that does not exist) created,
/// with every folder made for it, innermost first (to remove them again if the outputs cannot
/// be written); nothing for any other output.
fn new_output_folder(output: Option<&Path>) -> Result<Vec<PathBuf>, String> {
    let new_dir = output
        .filter(|o| {
            let s = o.to_string_lossy();
            (s.ends_with('/') || s.ends_with(std::path::MAIN_SEPARATOR)) && !o.exists()
        })
        .map(Path::to_path_buf);
    let created: Vec<PathBuf> = new_dir.as_deref().map_or_else(Vec::new, |d| {
        d.ancestors()
            .take_while(|p| !p.as_os_str().is_empty() && !p.exists())
            .map(Path::to_path_buf)
            .collect()
    });
    if let Some(d) = &new_dir {
        std::fs::create_dir_all(d)
            .map_err(|e| format!("cannot create the folder {}: {e}", d.display()))?;
    }
    Ok(created)
}

/// The console's account of a run that succeeded: the files written (or that the input is
/// valid) and the headline results.
fn say_written(a: &RunArgs<'_>, d: &crate::api::Document, path: Option<&Path>) {
    let result = d.output();
    match path {
        Some(p) => eprintln!("wrote {}", p.display()),
        None => eprintln!(
            "{}: {} is valid ({} results)",
            d.kind(),
            a.input.display(),
            result.results.len()
        ),
    }
    if let Some(j) = a.json.filter(|j| *j != "-") {
        eprintln!("wrote {j}");
    }
    for (_, p) in &a.csv_out {
        eprintln!("wrote {}", p.display());
    }
    for key in &result.headline {
        if let Some(e) = result.results.iter().find(|r| &r.key == key) {
            eprintln!("  {}: {}", e.quantity, console_value(e));
        }
    }
}

/// A result as the console shows it: as its workbook format shows it, with its unit.
fn console_value(e: &crate::kinds::ResultEntry) -> String {
    let v = match e.value {
        Some(Scalar::Number(x)) => {
            let f = e.format.excel(x);
            let text = if f.contains('E') {
                format!("{x:.2e}")
            } else if f.contains(',') {
                let digits = format!("{:.0}", x.abs());
                let mut grouped = String::new();
                for (i, ch) in digits.chars().enumerate() {
                    if i > 0 && (digits.len() - i) % 3 == 0 {
                        grouped.push(',');
                    }
                    grouped.push(ch);
                }
                if x < 0.0 {
                    format!("-{grouped}")
                } else {
                    grouped
                }
            } else {
                let d = f.split('.').nth(1).map_or(0, str::len);
                format!("{x:.d$}")
            };
            text
        }
        Some(Scalar::Bool(b)) => if b { "yes" } else { "no" }.to_string(),
        // no value: why, without a unit
        None if e.note.is_empty() => return "not available".to_string(),
        None => return format!("not available ({})", e.note),
    };
    match e.unit.as_str() {
        "" | "—" => v,
        u => format!("{v} {u}"),
    }
}

/// The example input of a kind as a JSON input document.
fn template_json(k: &'static dyn AnyKind) -> Result<Vec<u8>, String> {
    let doc = crate::api::template(k.name()).map_err(|e| e.to_string())?;
    json_bytes(&doc).map_err(|_| "cannot serialise the JSON".to_string())
}

fn template(kind: &str, output: Option<PathBuf>, force: bool, json: bool) -> ExitCode {
    let Some(k) = kinds::by_name(kind) else {
        let known: Vec<&str> = KINDS.iter().map(|k| k.name()).collect();
        eprintln!(
            "error: unknown kind '{kind}'; the kinds are {}",
            known.join(", ")
        );
        return ExitCode::from(2);
    };
    let ext = if json { "json" } else { "xlsx" };
    let path = output.unwrap_or_else(|| PathBuf::from(format!("{kind}.{ext}")));
    if !path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case(ext))
    {
        eprintln!(
            "error: a template is an .{ext} file here; {} does not end in .{ext}",
            path.display()
        );
        return ExitCode::from(2);
    }
    if path.exists() && !force {
        eprintln!(
            "error: {} exists; give --force to replace it",
            path.display()
        );
        return ExitCode::from(2);
    }
    let bytes = if json {
        template_json(k)
    } else {
        to_bytes(&k.template()).map_err(|e| e.to_string())
    };
    match bytes.and_then(|b| write_atomic(&path, &b).map_err(|e| e.to_string())) {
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
    if as_json {
        match serde_json::to_string_pretty(&crate::api::models_json()) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(1);
            }
        }
        return ExitCode::SUCCESS;
    }
    println!("seakeep {VERSION}\n\nKinds:");
    for k in KINDS {
        println!("  {:<15} signature sheet '{}'", k.name(), k.signature());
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
    for k in KINDS {
        println!("\nKind {}: input keys", k.name());
        println!("  {}", kinds::input_keys(k.sheets()).join(", "));
        println!("Kind {}: result keys", k.name());
        println!("  {}", k.result_keys().join(", "));
    }
    println!("\nPlugin-formula functions (evalexpr, floating point):");
    for (f, d) in crate::engine::functions::listing() {
        println!("  {f:<28} {d}");
    }
    ExitCode::SUCCESS
}
