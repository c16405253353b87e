//! Fuzz harness on stable Rust (proptest): the workbook reader, the CSV reader and the formula
//! parser must never panic, hang or run out of memory, whatever they are given.
//!
//! Four targets, each a property "this input gives `Ok` or located problems, never a panic":
//!
//! - `formula`: token soup and arbitrary text as plugin formulas, parsed and evaluated;
//! - `csv`: arbitrary bytes and CSV-like text (quotes, BOM, `;`, CRLF) through the CSV reader
//!   and its sheet conversion;
//! - `workbook`: the templates of every kind with random cells overwritten (numbers including
//!   NaN, ±inf, 1e308; key names; text; booleans; far-away cells), read and run in process;
//! - `xlsx`: the bytes of a template workbook flipped, cut and spliced, opened and run.
//!
//! In `cargo test` every target runs a fixed number of cases from a fixed seed, so CI is
//! bounded and reproducible. For a long run set `SEAKEEP_FUZZ_SECONDS` (per target) and pick a
//! target with the test filter, e.g.
//!
//! ```text
//! SEAKEEP_FUZZ_SECONDS=600 cargo test --release --test fuzz -- --nocapture formula
//! ```
//!
//! which keeps drawing new seeds until the time is up, fails on any case slower than
//! `SEAKEEP_FUZZ_CASE_LIMIT_S` (default 10 s: a hang) and prints the cases run, the slowest
//! case and the peak memory of the process (VmHWM). A failure is shrunk by proptest and printed;
//! keep it as a regression test at the bottom of this file.

mod common;

use common::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use seakeep::engine::formulas::{FormulaSet, Source};
use seakeep::engine::{Quantities, Scalar};
use seakeep::kinds::{self, KINDS};
use seakeep::workbook::{Book, Value};

use std::time::{Duration, Instant};

/// Runs `test` on `strategy`: `ci_cases` from a fixed seed, or for `SEAKEEP_FUZZ_SECONDS`
/// from fresh seeds.
fn fuzz<S: Strategy>(
    target: &str,
    ci_cases: u32,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) where
    S::Value: std::fmt::Debug,
{
    let seconds: Option<u64> = std::env::var("SEAKEEP_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok());
    let case_limit = Duration::from_secs_f64(
        std::env::var("SEAKEEP_FUZZ_CASE_LIMIT_S")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(10.0),
    );
    let slowest = std::cell::Cell::new(Duration::ZERO);
    let timed = |v: S::Value| {
        let t = Instant::now();
        let r = test(v);
        let dt = t.elapsed();
        slowest.set(slowest.get().max(dt));
        if seconds.is_some() && dt > case_limit {
            return Err(TestCaseError::fail(format!("case took {dt:?} (a hang?)")));
        }
        r
    };
    let config = |cases| Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2_000,
        ..Config::default()
    };
    let run = |seed: [u8; 32], cases: u32| {
        let mut runner = TestRunner::new_with_rng(
            config(cases),
            TestRng::from_seed(RngAlgorithm::ChaCha, &seed),
        );
        #[allow(clippy::needless_borrows_for_generic_args)] // `run` is called once per round
        if let Err(e) = runner.run(&strategy, &timed) {
            panic!("fuzz target '{target}' failed (seed {seed:?}): {e}");
        }
    };
    match seconds {
        None => run([7; 32], ci_cases),
        Some(s) => {
            let start = Instant::now();
            let mut total = 0u64;
            let mut round = 0u64;
            while start.elapsed() < Duration::from_secs(s) {
                let mut seed = [0u8; 32];
                let nanos = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(round, |d| d.as_nanos() as u64);
                seed[..8].copy_from_slice(&nanos.to_le_bytes());
                seed[8..16].copy_from_slice(&round.to_le_bytes());
                run(seed, 256);
                total += 256;
                round += 1;
            }
            println!(
                "fuzz {target}: {total} cases in {:.0} s, slowest case {:?}, peak memory {}",
                start.elapsed().as_secs_f64(),
                slowest.get(),
                peak_memory()
            );
        }
    }
}

/// The process's peak resident memory (Linux `VmHWM`).
fn peak_memory() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .map(|l| l.trim_start_matches("VmHWM:").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

// ---------------------------------------------------------------------------------------
// formula

const TOKENS: &[&str] = &[
    "1", "0", "2.5", "1e308", "-1e308", "1e-320", "0.0", "a_m", "b_deg", "flag", "f0", "f1", "f2",
    "nope", "+", "-", "*", "/", "%", "^", "(", ")", ",", "&&", "||", "!", "==", "!=", "<", ">=",
    "true", "false", "if", "sqrt", "sin", "cos", "exp", "ln", "abs", "min", "max", "pi", "floor",
    "\"text\"", " ", "=", ";", "a_m =", "::", "()", "1.5.2", "∞", "é",
];

fn token_soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(TOKENS), 0..40).prop_map(|t| t.concat())
}

fn expression() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => token_soup(),
        2 => ".{0,80}",
        1 => (1usize..200, prop::sample::select(&["(", "-", "!", "(-", "1+"][..]))
            .prop_map(|(n, t)| t.repeat(n) + "1"),
    ]
}

#[test]
fn fuzz_formula() {
    let known: Vec<String> = ["a_m", "b_deg", "flag"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut vars = Quantities::new();
    vars.number("a_m", Some(2.0));
    vars.number("b_deg", Some(30.0));
    vars.set("flag", Some(Scalar::Bool(true)));
    let rows = prop::collection::vec(expression(), 1..4);
    fuzz("formula", 3_000, rows, |exprs| {
        let sources: Vec<Source> = exprs
            .iter()
            .enumerate()
            .map(|(i, e)| Source {
                name: format!("f{i}"),
                expression: e.clone(),
                unit: String::new(),
                description: String::new(),
            })
            .collect();
        match FormulaSet::parse(&sources, &known) {
            Err(problems) => prop_assert!(!problems.is_empty()),
            Ok(set) => {
                if let Ok(values) = set.evaluate(&vars) {
                    for (name, v) in values {
                        if let Scalar::Number(x) = v {
                            prop_assert!(x.is_finite(), "{name} = {x} passed as a result");
                        }
                    }
                }
            }
        }
        Ok(())
    });
}

// ---------------------------------------------------------------------------------------
// csv

const FIELDS: &[&str] = &[
    "1",
    "0.5",
    "-3",
    "1e308",
    "NaN",
    "inf",
    "",
    " ",
    "abc",
    "\"q\"",
    "\"a,b\"",
    "\"\"\"",
    "\"open",
    "1,5",
    "speed_kn",
    "heading_deg",
    "omega_rad_s",
    "max_roll_deg",
    "é",
    "\u{feff}",
];

fn csv_text() -> impl Strategy<Value = Vec<u8>> {
    let line = (
        prop::collection::vec(prop::sample::select(FIELDS), 0..10),
        prop::sample::select(&[",", ";", "\t"][..]),
    )
        .prop_map(|(f, sep)| f.join(sep));
    (
        any::<bool>(),
        prop::collection::vec(line, 0..30),
        prop::sample::select(&["\n", "\r\n", "\r"][..]),
    )
        .prop_map(|(bom, lines, end)| {
            let mut b = if bom {
                b"\xEF\xBB\xBF".to_vec()
            } else {
                Vec::new()
            };
            b.extend_from_slice(lines.join(end).as_bytes());
            b
        })
}

fn csv_bytes() -> impl Strategy<Value = Vec<u8>> {
    prop_oneof![
        3 => csv_text(),
        1 => prop::collection::vec(any::<u8>(), 0..2048),
    ]
}

#[test]
fn fuzz_csv() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("fuzz.csv");
    fuzz("csv", 1_500, csv_bytes(), |bytes| {
        std::fs::write(&path, &bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        if let Ok(file) = seakeep::workbook::csv::open(&path) {
            let mut last = 0;
            for record in file {
                match record {
                    Ok(r) => {
                        prop_assert!(r.line > last, "line numbers must increase");
                        last = r.line;
                    }
                    Err(p) => {
                        prop_assert!(!p.to_string().is_empty());
                        break;
                    }
                }
            }
        }
        if let Ok(sheet) = seakeep::workbook::csv::to_sheet(&path, "RAO") {
            prop_assert!(sheet.cells().count() <= bytes.len() + 1);
        }
        Ok(())
    });
}

// ---------------------------------------------------------------------------------------
// workbook (cells)

/// The template of every kind, read back as the engine reads a user's workbook.
fn template_books() -> Vec<Book> {
    let dir = tempfile::tempdir().expect("tmp");
    KINDS
        .iter()
        .map(|k| {
            let p = dir.path().join(format!("{}.xlsx", k.name()));
            save(&k.template(), &p);
            Book::open(&p).expect("template opens")
        })
        .collect()
}

fn value() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => prop::sample::select(&[
            0.0, -1.0, 1.0, 0.5, 2.0, 90.0, 180.0, 1e6, 1e308, -1e308, 1e-300, 4.9e-324,
            f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 3.0e9,
        ][..]).prop_map(Value::Number),
        1 => any::<f64>().prop_map(Value::Number),
        2 => prop::sample::select(&[
            "abc", "yes", "no", "maybe", "lpp_m", "hs_m", "speed_kn", "name", "Hs \\ Tz",
            "mission", "variant", "heading_deg", "probability", "roll", "bridge", "full",
            "slope", "lsq-study", "mle", "1e400", "=1/0", "#DIV/0!", "transit", "rms",
        ][..]).prop_map(|s| Value::Text(s.into())),
        1 => any::<bool>().prop_map(Value::Bool),
        1 => prop::sample::select(&["#DIV/0!", "#N/A"][..]).prop_map(|e| Value::Error(e.into())),
        1 => Just(Value::Date(45_000.0)),
        1 => Just(Value::Uncached("1+1".into())),
    ]
}

/// A cell near the tables (most of the time) or anywhere on the grid.
fn position() -> impl Strategy<Value = (u32, u32)> {
    prop_oneof![
        8 => (0u32..80, 0u32..20),
        1 => (0u32..1_048_576, 0u32..16_384),
    ]
}

#[test]
fn fuzz_workbook() {
    let books = template_books();
    let n = books.len();
    let edits = (
        0..n,
        prop::collection::vec((0usize..16, position(), value()), 1..12),
    );
    fuzz("workbook", 120, edits, |(k, edits)| {
        let mut book = books[k].clone();
        let n_sheets = book.sheets.len();
        for (s, (r, c), v) in edits {
            book.sheets[s % n_sheets].set(r, c, v);
        }
        run_in_process(&book)
    });
}

/// Detects the kind and runs it; input problems are fine, a panic or an unlocated problem
/// is not.
fn run_in_process(book: &Book) -> Result<(), TestCaseError> {
    let Ok(kind) = kinds::detect(book) else {
        return Ok(());
    };
    match kind.run(book) {
        Ok(out) => {
            for f in &out.faults {
                prop_assert!(!f.is_empty());
            }
        }
        Err(problems) => {
            prop_assert!(!problems.is_empty(), "an error without a problem");
            for p in problems {
                prop_assert!(!p.to_string().trim().is_empty());
            }
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// xlsx (bytes)

#[derive(Debug, Clone)]
enum Mutation {
    Flip(usize, u8),
    Cut(usize),
    Splice(usize, usize, usize),
    Insert(usize, Vec<u8>),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), 1u8..=255).prop_map(|(i, b)| Mutation::Flip(i, b)),
        1 => any::<usize>().prop_map(Mutation::Cut),
        2 => (any::<usize>(), any::<usize>(), 1usize..64).prop_map(|(a, b, n)| Mutation::Splice(a, b, n)),
        1 => (any::<usize>(), prop::collection::vec(any::<u8>(), 1..32)).prop_map(|(i, v)| Mutation::Insert(i, v)),
    ]
}

fn mutate(bytes: &mut Vec<u8>, m: &Mutation) {
    let n = bytes.len().max(1);
    match m {
        Mutation::Flip(i, b) => {
            if let Some(x) = bytes.get_mut(i % n) {
                *x ^= b;
            }
        }
        Mutation::Cut(i) => bytes.truncate(i % n),
        Mutation::Splice(a, b, len) => {
            let (a, b) = (a % n, b % n);
            let piece: Vec<u8> = bytes.iter().skip(a).take(*len).copied().collect();
            for (j, x) in piece.into_iter().enumerate() {
                if let Some(y) = bytes.get_mut(b + j) {
                    *y = x;
                }
            }
        }
        Mutation::Insert(i, v) => {
            let at = i % n;
            if at <= bytes.len() {
                bytes.splice(at..at, v.iter().copied());
            }
        }
    }
}

#[test]
fn fuzz_xlsx() {
    let dir = tempfile::tempdir().expect("tmp");
    let originals: Vec<Vec<u8>> = ["short-term", "long-term-vbm", "operability"]
        .iter()
        .map(|k| seakeep::workbook::write::to_bytes(&template(k)).expect("template bytes"))
        .collect();
    let path = dir.path().join("fuzz.xlsx");
    let cases = (0..originals.len(), prop::collection::vec(mutation(), 1..6));
    fuzz("xlsx", 150, cases, |(k, ms)| {
        let mut bytes = originals[k].clone();
        for m in &ms {
            mutate(&mut bytes, m);
        }
        std::fs::write(&path, &bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        match Book::open(&path) {
            Ok(book) => run_in_process(&book),
            Err(p) => {
                prop_assert!(p.to_string().contains("fuzz.xlsx"), "{p}");
                Ok(())
            }
        }
    });
}

// ---------------------------------------------------------------------------------------
// json (input documents)

/// One edit of a JSON input document.
#[derive(Debug, Clone)]
enum JsonEdit {
    /// The value at the n-th node (in document order) replaced.
    Set(usize, serde_json::Value),
    /// The n-th object member removed.
    Remove(usize),
    /// The n-th object member renamed: upper case, a near miss, or another member's name.
    Rename(usize, u8),
    /// A member added to the n-th object.
    Add(usize, String, serde_json::Value),
}

fn json_leaf() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::json;
    prop_oneof![
        3 => prop::sample::select(&[
            0.0, -1.0, 1.0, 0.5, 2.0, 90.0, 1e6, 1e300, -1e300, 1e-300, 4.9e-324, 3.0e9, 0.1,
        ][..]).prop_map(|x| json!(x)),
        1 => any::<i64>().prop_map(|x| json!(x)),
        2 => prop::sample::select(&[
            "abc", "yes", "no", "lpp_m", "Main", "rows", "matrix", "full", "simulate", "1e400",
            "", " ", "bridge", "samples.csv", "../x.csv", "/dev/zero", "é", "Formulas",
        ][..]).prop_map(|s| json!(s)),
        1 => any::<bool>().prop_map(|b| json!(b)),
        1 => Just(serde_json::Value::Null),
    ]
}

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    json_leaf().prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(serde_json::Value::Array),
            prop::collection::vec(
                (
                    prop::sample::select(&["hs_m", "tz_s", "p", "rows", "x_m", "name", "a"][..]),
                    inner
                ),
                0..4
            )
            .prop_map(|kv| serde_json::Value::Object(
                kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
            )),
        ]
    })
}

fn json_edit() -> impl Strategy<Value = JsonEdit> {
    prop_oneof![
        5 => (any::<usize>(), json_value()).prop_map(|(i, v)| JsonEdit::Set(i, v)),
        2 => any::<usize>().prop_map(JsonEdit::Remove),
        2 => (any::<usize>(), any::<u8>()).prop_map(|(i, k)| JsonEdit::Rename(i, k)),
        2 => (any::<usize>(), prop::sample::select(&["lpp_m", "LPP_M", "rows", "matrix", "formulas", "Locations", "locations", "side_files", "junk"][..]), json_value())
            .prop_map(|(i, k, v)| JsonEdit::Add(i, k.to_string(), v)),
    ]
}

/// Every node of `v` by its JSON pointer, in document order.
fn pointers(v: &serde_json::Value, at: String, out: &mut Vec<String>) {
    out.push(at.clone());
    match v {
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        serde_json::Value::Object(o) => {
            for (k, x) in o {
                pointers(
                    x,
                    format!("{at}/{}", k.replace('~', "~0").replace('/', "~1")),
                    out,
                );
            }
        }
        _ => {}
    }
}

fn apply(doc: &mut serde_json::Value, edit: &JsonEdit) {
    let mut all = Vec::new();
    pointers(doc, String::new(), &mut all);
    let objects: Vec<String> = all
        .iter()
        .filter(|p| doc.pointer(p).is_some_and(serde_json::Value::is_object))
        .cloned()
        .collect();
    let members: Vec<(String, String)> = objects
        .iter()
        .flat_map(|p| {
            let keys: Vec<String> = doc
                .pointer(p)
                .and_then(serde_json::Value::as_object)
                .map(|o| o.keys().cloned().collect())
                .unwrap_or_default();
            keys.into_iter().map(move |k| (p.clone(), k))
        })
        .collect();
    match edit {
        JsonEdit::Set(i, v) => {
            let p = &all[i % all.len()];
            if let Some(x) = doc.pointer_mut(p) {
                *x = v.clone();
            }
        }
        JsonEdit::Remove(i) if !members.is_empty() => {
            let (p, k) = &members[i % members.len()];
            if let Some(o) = doc
                .pointer_mut(p)
                .and_then(serde_json::Value::as_object_mut)
            {
                o.remove(k);
            }
        }
        JsonEdit::Rename(i, how) if !members.is_empty() => {
            let (p, k) = &members[i % members.len()];
            let new = match how % 3 {
                0 => k.to_uppercase(),
                1 => format!("{k}x"),
                _ => members[usize::from(*how) % members.len()].1.clone(),
            };
            if let Some(o) = doc
                .pointer_mut(p)
                .and_then(serde_json::Value::as_object_mut)
            {
                if let Some(v) = o.remove(k) {
                    o.insert(new, v);
                }
            }
        }
        JsonEdit::Add(i, k, v) if !objects.is_empty() => {
            let p = &objects[i % objects.len()];
            if let Some(o) = doc
                .pointer_mut(p)
                .and_then(serde_json::Value::as_object_mut)
            {
                o.insert(k.clone(), v.clone());
            }
        }
        _ => {}
    }
}

#[test]
fn fuzz_json() {
    use seakeep::api::{self, Input, Problems};
    let dir = tempfile::tempdir().expect("tmp");
    let docs: Vec<serde_json::Value> = KINDS
        .iter()
        .map(|k| api::template(k.name()).expect("template"))
        .collect();
    let path = dir.path().join("fuzz.json");
    let cases = (
        0..docs.len(),
        prop::collection::vec(json_edit(), 1..6),
        prop::collection::vec(mutation(), 0..2),
    );
    fuzz("json", 60, cases, |(k, edits, bytes_mutations)| {
        let mut doc = docs[k].clone();
        for e in &edits {
            apply(&mut doc, e);
        }
        let mut bytes = doc.to_string().into_bytes();
        for m in &bytes_mutations {
            mutate(&mut bytes, m);
        }
        std::fs::write(&path, &bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        match api::check(&Input::file(&path)) {
            Ok(_) => {}
            Err(Problems::Invalid { problems, .. }) => {
                prop_assert!(!problems.is_empty(), "an error without a problem");
                for p in &problems {
                    let text = p.to_string();
                    // located: a JSON pointer, the file, or a side file it names
                    prop_assert!(
                        text.contains('/') || text.contains("fuzz.json") || text.contains(".csv"),
                        "an unlocated problem: {text}"
                    );
                }
            }
            Err(Problems::Internal(m)) => {
                prop_assert!(false, "an internal error: {m}");
            }
            Err(Problems::Interrupted) => {
                prop_assert!(false, "interrupted, though nothing asked it to stop");
            }
        }
        Ok(())
    });
}

// ---------------------------------------------------------------------------------------
// batch planning (folders, links, names)

/// One entry of a generated folder tree.
#[derive(Debug, Clone)]
enum Entry {
    /// A file `dir/name` (`dir` an index of the folders so far).
    File(usize, &'static str),
    /// A folder `dir/name`.
    Folder(usize, &'static str),
    /// A link `dir/name` to folder `target` (possibly an ancestor: a loop).
    Link(usize, &'static str, usize),
    /// A link to a file that does not exist.
    Dangling(usize, &'static str),
}

const NAMES: &[&str] = &[
    "a.xlsx",
    "a.json",
    "a.results.xlsx",
    "a.results.json",
    "b.XLSX",
    "batch_summary.json",
    "batch_summary.xlsx",
    "a.results.v2.xlsx",
    "x.xlsm",
    "x.ods",
    "x.xls",
    ".hidden.xlsx",
    "notes.txt",
    "a",
    "sub",
    "é.xlsx",
    "with space.json",
    "a.xlsx.json",
    "..xlsx",
    "c.Json",
];

fn entry() -> impl Strategy<Value = Entry> {
    let name = prop::sample::select(NAMES);
    prop_oneof![
        5 => (0usize..8, name.clone()).prop_map(|(d, n)| Entry::File(d, n)),
        3 => (0usize..8, name.clone()).prop_map(|(d, n)| Entry::Folder(d, n)),
        2 => (0usize..8, name.clone(), 0usize..8).prop_map(|(d, n, t)| Entry::Link(d, n, t)),
        1 => (0usize..8, name).prop_map(|(d, n)| Entry::Dangling(d, n)),
    ]
}

#[test]
fn fuzz_batch_planning() {
    use seakeep::batch;
    use seakeep::workbook::commit::{InputIds, OutputSet};
    let cases = (
        prop::collection::vec(entry(), 0..24),
        any::<bool>(),
        0u8..4,
        (1usize..4, 1usize..4),
    );
    fuzz(
        "batch-planning",
        150,
        cases,
        |(entries, recursive, out_at, (k, n))| {
            let dir = tempfile::tempdir().map_err(|e| TestCaseError::fail(e.to_string()))?;
            let root = dir.path().join("in");
            std::fs::create_dir(&root).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let mut folders = vec![root.clone()];
            let mut files = Vec::new();
            for e in &entries {
                let at = |d: usize| folders[d % folders.len()].clone();
                match e {
                    Entry::File(d, name) => {
                        let p = at(*d).join(name);
                        if std::fs::write(&p, b"x").is_ok() {
                            files.push(p);
                        }
                    }
                    Entry::Folder(d, name) => {
                        let p = at(*d).join(name);
                        if std::fs::create_dir(&p).is_ok() {
                            folders.push(p);
                        }
                    }
                    Entry::Link(d, name, t) => {
                        let target = at(*t);
                        let _ = std::os::unix::fs::symlink(target, at(*d).join(name));
                    }
                    Entry::Dangling(d, name) => {
                        let _ = std::os::unix::fs::symlink("/nonexistent/x", at(*d).join(name));
                    }
                }
            }
            // the results inside the tree, beside it, or in a folder of it
            let out = match out_at {
                0 => dir.path().join("out"),
                1 => root.clone(),
                2 => folders[folders.len() - 1].clone(),
                _ => root.join("sub").join("deeper"),
            };
            let mut given = vec![root.clone()];
            given.extend(files.iter().take(2).cloned());
            let t = Instant::now();
            match batch::plan_noting(&given, &out, recursive) {
                Err(m) => prop_assert!(!m.trim().is_empty()),
                Ok((planned, _skipped)) => {
                    prop_assert!(
                        t.elapsed() < Duration::from_secs(5),
                        "planning took {:?}",
                        t.elapsed()
                    );
                    let mut outs = std::collections::HashSet::new();
                    for p in &planned {
                        // a file, or a link to nothing, which its run reports as unreadable
                        prop_assert!(
                            p.input.is_file() || p.input.symlink_metadata().is_ok(),
                            "{} is not in the folder",
                            p.input.display()
                        );
                        prop_assert!(
                            outs.insert(p.workbook.clone()),
                            "two inputs write {}",
                            p.workbook.display()
                        );
                        prop_assert!(outs.insert(p.json.clone()));
                    }
                    let shard = (k <= n).then_some(batch::Shard { k, n });
                    let chosen = batch::select(planned.clone(), shard);
                    prop_assert!(chosen.len() <= planned.len());
                    // the output check against the whole batch: an error, never a panic
                    let inputs: Vec<&std::path::Path> =
                        planned.iter().map(|p| p.input.as_path()).collect();
                    let ids = InputIds::of(&inputs);
                    for p in &chosen {
                        let _ = OutputSet::check_against(&ids, &[&p.workbook, &p.json]);
                    }
                }
            }
            Ok(())
        },
    );
}

/// The harness itself: a target whose property fails must fail the test (so a crash in a
/// reader cannot pass unnoticed).
#[test]
#[should_panic(expected = "fuzz target 'self-check' failed")]
fn the_harness_reports_a_failing_property() {
    fuzz("self-check", 50, 0u32..100, |x| {
        prop_assert!(x < 90);
        Ok(())
    });
}

// ---------------------------------------------------------------------------------------
// Regressions found by the harness

/// Found by `xlsx`: a workbook whose directory is intact but one sheet's local header is
/// damaged was reported as "Operational profile: cannot read the sheet: Zip error…",
/// without the file; now the message names the file and says what to do.
#[test]
fn regression_a_damaged_sheet_names_the_file() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut bytes =
        seakeep::workbook::write::to_bytes(&template("long-term-vbm")).expect("template bytes");
    let name = b"xl/worksheets/sheet2.xml";
    let at = bytes
        .windows(name.len())
        .position(|w| w == name)
        .expect("the sheet's local header");
    assert_eq!(&bytes[at - 30..at - 26], b"PK\x03\x04");
    bytes[at - 30] ^= 0xFF;
    let path = dir.path().join("damaged.xlsx");
    std::fs::write(&path, &bytes).expect("write");
    let p = Book::open(&path).expect_err("a damaged sheet is a problem");
    let text = p.to_string();
    assert!(text.contains("damaged.xlsx"), "{text}");
    assert!(
        text.contains("cannot be read, the file is damaged"),
        "{text}"
    );
}
