//! Batch runs from the command line: every worked example plus an invalid file in one call,
//! results identical to single runs whatever the thread count, mirrored output folders, one
//! failure leaving the others' results, shards and their merge.

mod common;

use common::{document_of, examples, root, run};
use serde_json::Value as J;
use std::path::Path;

fn read_json(p: &Path) -> J {
    serde_json::from_str(
        &std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
    )
    .expect("JSON")
}

/// What a run computed (not when or from where).
fn computed(doc: &J) -> J {
    let mut d = doc.clone();
    for k in ["generated_at", "input", "input_sha256", "inputs"] {
        if let Some(o) = d.as_object_mut() {
            o.remove(k);
        }
    }
    d
}

fn summary_rows(dir: &Path, stem: &str) -> Vec<J> {
    let s = read_json(&dir.join(format!("{stem}.json")));
    s["rows"].as_array().expect("rows").clone()
}

#[test]
fn a_batch_over_the_worked_examples_and_an_invalid_file_gives_every_result_and_exit_2() {
    let d = tempfile::tempdir().expect("tmp");
    let bad = d.path().join("bad.json");
    std::fs::write(
        &bad,
        r#"{"kind": "short-term", "sheets": {"Short_term_stat": {"lpp_m": "abc"}}}"#,
    )
    .expect("write");
    let out = d.path().join("out");
    let workbooks = root().join("workbooks");
    let (code, _, err) = run(&[
        "run",
        workbooks.to_str().expect("utf8"),
        bad.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("bad.json: /sheets/Short_term_stat/lpp_m: 'lpp_m' must be a positive number"),
        "{err}"
    );
    let rows = summary_rows(&out, "batch_summary");
    let examples = examples();
    assert_eq!(rows.len(), examples.len() + 1);
    assert!(out.join("batch_summary.xlsx").is_file());
    for (i, ex) in examples.iter().enumerate() {
        let stem = ex.file_stem().expect("stem").to_string_lossy();
        let row = &rows[i];
        assert_eq!(row["status"], "ok", "{row}");
        assert_eq!(row["index"], i);
        let wb = out.join(format!("{stem}.results.xlsx"));
        assert!(wb.is_file(), "{}", wb.display());
        // identical to a single run
        let batch = read_json(&out.join(format!("{stem}.results.json")));
        let single = document_of(ex, &[]);
        assert_eq!(computed(&batch), computed(&single), "{stem}");
        // the summary's headline numbers are the document's
        for (k, v) in row["headline"].as_object().expect("headline") {
            assert_eq!(v, &batch["results"][k], "{stem} {k}");
            assert_eq!(row["units"][k], batch["result_info"][k]["unit"]);
        }
        assert!(!row["headline"].as_object().expect("headline").is_empty());
    }
    let last = rows.last().expect("bad row");
    assert_eq!(last["status"], "invalid");
    assert_eq!(last["ok"], false);
    assert_eq!(last["kind"], "short-term");
    assert!(last["outputs"].is_null());
    assert!(
        !out.join("bad.results.json").exists(),
        "an invalid input writes nothing"
    );
}

#[test]
fn one_and_two_jobs_give_the_same_documents() {
    let d = tempfile::tempdir().expect("tmp");
    let workbooks = root().join("workbooks");
    let mut docs = Vec::new();
    for jobs in ["1", "2"] {
        let out = d.path().join(jobs);
        let (code, _, err) = run(&[
            "run",
            workbooks.to_str().expect("utf8"),
            "-o",
            out.to_str().expect("utf8"),
            "--jobs",
            jobs,
            "--quiet",
        ]);
        assert_eq!(code, 0, "{err}");
        let mut these = Vec::new();
        for ex in examples() {
            let stem = ex.file_stem().expect("stem").to_string_lossy().to_string();
            these.push(computed(&read_json(
                &out.join(format!("{stem}.results.json")),
            )));
        }
        docs.push(these);
    }
    assert_eq!(docs[0], docs[1]);
}

#[test]
fn outputs_mirror_subfolders_and_one_failure_leaves_the_others_in_place() {
    let d = tempfile::tempdir().expect("tmp");
    let input = d.path().join("in");
    let example = root().join("workbooks/short_term_fast_ferry.xlsx");
    for sub in ["a", "b"] {
        std::fs::create_dir_all(input.join(sub)).expect("mkdir");
        std::fs::copy(&example, input.join(sub).join("x.xlsx")).expect("copy");
    }
    let out = d.path().join("out");
    // without --recursive the subfolders are not inputs: nothing to run is refused
    let (code, _, err) = run(&[
        "run",
        input.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("is a folder with no inputs") && err.contains("--recursive"),
        "{err}"
    );
    assert!(!out.exists());
    // b's JSON cannot be written (a folder stands where it goes): b fails, a is written
    std::fs::create_dir_all(out.join("b/x.results.json")).expect("mkdir");
    let (code, _, err) = run(&[
        "run",
        input.to_str().expect("utf8"),
        "--recursive",
        "-o",
        out.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(out.join("a/x.results.xlsx").is_file());
    assert!(out.join("a/x.results.json").is_file());
    assert!(
        !out.join("b/x.results.xlsx").exists(),
        "the workbook and JSON of one input are committed together"
    );
    let rows = summary_rows(&out, "batch_summary");
    assert_eq!(rows[0]["status"], "ok");
    assert_eq!(rows[1]["status"], "failed");
    assert!(rows[1]["errors"][0]["message"]
        .as_str()
        .is_some_and(|m| m.contains("x.results.json")));
}

#[test]
fn shards_run_disjoint_slices_and_their_merge_is_the_whole_batch() {
    let d = tempfile::tempdir().expect("tmp");
    let workbooks = root().join("workbooks");
    let w = workbooks.to_str().expect("utf8");
    let whole = d.path().join("whole");
    let shards = d.path().join("shards");
    let (code, _, err) = run(&["run", w, "-o", whole.to_str().expect("utf8"), "--quiet"]);
    assert_eq!(code, 0, "{err}");
    for k in ["1/3", "2/3", "3/3"] {
        let (code, _, err) = run(&[
            "run",
            w,
            "-o",
            shards.to_str().expect("utf8"),
            "--shard",
            k,
            "--quiet",
        ]);
        assert_eq!(code, 0, "{err}");
    }
    let first = summary_rows(&shards, "batch_summary.1-of-3");
    assert_eq!(
        first.iter().map(|r| r["index"].clone()).collect::<Vec<_>>(),
        (0..examples().len())
            .step_by(3)
            .map(J::from)
            .collect::<Vec<_>>()
    );
    let merged = d.path().join("merged");
    let (code, _, err) = run(&[
        "merge-summaries",
        shards.to_str().expect("utf8"),
        "-o",
        merged.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{err}");
    let strip_outputs = |rows: Vec<J>| -> Vec<J> {
        rows.into_iter()
            .map(|mut r| {
                r["outputs"] = J::Null;
                r
            })
            .collect()
    };
    assert_eq!(
        strip_outputs(summary_rows(&merged, "batch_summary")),
        strip_outputs(summary_rows(&whole, "batch_summary"))
    );
    assert!(merged.join("batch_summary.xlsx").is_file());
    // a missing shard is named and the merge exits 1
    std::fs::remove_file(shards.join("batch_summary.2-of-3.json")).expect("rm");
    let (code, _, err) = run(&[
        "merge-summaries",
        shards.to_str().expect("utf8"),
        "-o",
        merged.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("shard 2 of 3 is missing"), "{err}");
}

#[test]
fn a_batch_without_an_output_folder_or_with_json_is_refused_before_it_runs() {
    let w = root().join("workbooks");
    let w = w.to_str().expect("utf8");
    let (code, _, err) = run(&["run", w]);
    assert_eq!(code, 2);
    assert!(err.contains("needs -o FOLDER"), "{err}");
    let d = tempfile::tempdir().expect("tmp");
    let out = d.path().join("o");
    let (code, _, err) = run(&["run", w, "-o", out.to_str().expect("utf8"), "--json", "-"]);
    assert_eq!(code, 2);
    assert!(err.contains("--json applies to one input"), "{err}");
    assert!(!out.exists(), "nothing written");
    let (code, _, err) = run(&[
        "run",
        w,
        "-o",
        out.to_str().expect("utf8"),
        "--shard",
        "4/3",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--shard must be K/N"), "{err}");
}

#[cfg(unix)]
#[test]
fn a_recursive_batch_visits_a_folder_once_however_many_links_lead_to_it() {
    // in/x.xlsx, and two links in/loop1 → in, in/sub/loop2 → in: without the guard the walk
    // lists in/loop1/loop1/… and in/sub/loop2/loop1/… without end
    let d = tempfile::tempdir().expect("tmp");
    let input = d.path().join("in");
    std::fs::create_dir_all(input.join("sub")).expect("mkdir");
    std::fs::copy(
        root().join("workbooks/short_term_fast_ferry.xlsx"),
        input.join("x.xlsx"),
    )
    .expect("copy");
    std::os::unix::fs::symlink(&input, input.join("loop1")).expect("link");
    std::os::unix::fs::symlink(&input, input.join("sub/loop2")).expect("link");
    let out = d.path().join("out");
    let (code, _, err) = run(&[
        "run",
        input.to_str().expect("utf8"),
        "--recursive",
        "-o",
        out.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows = summary_rows(&out, "batch_summary");
    assert_eq!(rows.len(), 1, "{rows:?}");
    assert!(out.join("x.results.xlsx").is_file());
}

#[test]
fn jobs_beyond_a_few_per_core_are_refused_before_anything_runs() {
    let d = tempfile::tempdir().expect("tmp");
    let out = d.path().join("out");
    let (code, _, err) = run(&[
        "run",
        root().join("workbooks").to_str().expect("utf8"),
        "--jobs",
        "100000",
        "-o",
        out.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--jobs 100000: give 1 to"), "{err}");
    assert!(!out.exists());
}

#[test]
fn no_shard_overwrites_an_input_of_another_shard() {
    // in/a.xlsx writes in/a.results.xlsx, which is also given as an input: whichever shard
    // runs a.xlsx must refuse, though a.results.xlsx is the other shard's input
    let d = tempfile::tempdir().expect("tmp");
    let input = d.path().join("in");
    std::fs::create_dir_all(&input).expect("mkdir");
    let a = input.join("a.xlsx");
    let other = input.join("a.results.xlsx");
    std::fs::copy(root().join("workbooks/short_term_fast_ferry.xlsx"), &a).expect("copy");
    std::fs::copy(
        root().join("workbooks/availability_fast_ferry.xlsx"),
        &other,
    )
    .expect("copy");
    let before = std::fs::read(&other).expect("read");
    let mut codes = Vec::new();
    for k in ["1/2", "2/2"] {
        let (code, _, err) = run(&[
            "run",
            a.to_str().expect("utf8"),
            other.to_str().expect("utf8"),
            "--shard",
            k,
            "-o",
            input.to_str().expect("utf8"),
            "--quiet",
        ]);
        if code == 2 {
            assert!(err.contains("a.results.xlsx"), "{err}");
        }
        codes.push(code);
    }
    assert!(codes.contains(&2), "{codes:?}");
    assert_eq!(
        std::fs::read(&other).expect("read"),
        before,
        "an input was overwritten"
    );
}

#[test]
fn only_exact_result_names_are_skipped_and_each_skip_is_named() {
    // hull.results.v2.xlsx is the user's input; a.results.xlsx is a result of a.xlsx
    let d = tempfile::tempdir().expect("tmp");
    let input = d.path().join("in");
    std::fs::create_dir_all(&input).expect("mkdir");
    let example = root().join("workbooks/short_term_fast_ferry.xlsx");
    for name in ["a.xlsx", "hull.results.v2.xlsx", "a.results.xlsx"] {
        std::fs::copy(&example, input.join(name)).expect("copy");
    }
    let out = d.path().join("out");
    let (code, _, err) = run(&[
        "run",
        input.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{err}");
    let rows = summary_rows(&out, "batch_summary");
    assert_eq!(rows.len(), 2, "{rows:?}");
    assert!(out.join("hull.results.v2.results.xlsx").is_file());
    assert!(
        err.contains("a.results.xlsx is not run: it is named like a seakeep result"),
        "{err}"
    );
}

#[test]
fn the_batch_summary_links_each_input_to_its_result_files() {
    // two worked examples of two kinds: on the overview each row links its result workbook
    // and JSON (paths relative to the summary, which exist), and on each kind's sheet the
    // input's name, beside its headline results, opens its workbook
    let d = tempfile::tempdir().expect("tmp");
    let out = d.path().join("out");
    let workbooks = root().join("workbooks");
    let inputs = ["stability_box_barge.xlsx", "short_term_fast_ferry.xlsx"];
    let mut args = vec!["run".to_string()];
    args.extend(
        inputs
            .iter()
            .map(|i| workbooks.join(i).display().to_string()),
    );
    args.extend(["-o".into(), out.display().to_string(), "--quiet".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let book = out.join("batch_summary.xlsx");
    let mut z = zip::ZipArchive::new(std::fs::File::open(&book).expect("open")).expect("zip");
    let mut targets = Vec::new();
    for i in 0..z.len() {
        let mut f = z.by_index(i).expect("part");
        let name = f.name().expect("name").to_string();
        if name.starts_with("xl/worksheets/_rels/") {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut f, &mut text).expect("rels");
            for t in text.split("Target=\"").skip(1) {
                targets.push((
                    name.clone(),
                    t.split('"').next().expect("quote").to_string(),
                ));
            }
        }
    }
    for stem in ["stability_box_barge", "short_term_fast_ferry"] {
        for ext in ["results.xlsx", "results.json"] {
            let name = format!("{stem}.{ext}");
            let linked: Vec<_> = targets.iter().filter(|(_, t)| *t == name).collect();
            assert!(!linked.is_empty(), "no link to {name} in {targets:?}");
            assert!(
                out.join(&name).is_file(),
                "{name} exists beside the summary"
            );
        }
    }
    // the overview and the two kind sheets all link
    let sheets: std::collections::BTreeSet<_> = targets.iter().map(|(s, _)| s.clone()).collect();
    assert_eq!(sheets.len(), 3, "{sheets:?}");
    // the kind sheets show the headline results beside the link
    let b = seakeep::workbook::Book::open(&book).expect("summary");
    let stab = b.sheet("stability").expect("stability sheet");
    assert!(stab
        .cells()
        .any(|(_, v)| matches!(v, seakeep::workbook::Value::Number(_))));
}
