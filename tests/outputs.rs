//! Outputs never touch inputs (reliability, data loss): `--json` or `-o` equal to an input
//! (any spelling, hard links) or to each other is refused before anything is written; a
//! failed JSON write leaves no result workbook; an interrupted run leaves no temporary file.

mod common;

use common::*;
use seakeep::workbook::write::Out;
use std::path::{Path, PathBuf};

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("dir")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .collect();
    v.sort();
    v
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf8")
}

/// A short-term template workbook in a fresh folder.
fn setup() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = dir.path().join("in.xlsx");
    save(&template("short-term"), &p);
    (dir, p)
}

/// Runs `args`; asserts exit 2, the message, the input byte-identical and no new file.
fn refused(dir: &Path, input: &Path, args: &[&str], message: &str) {
    let before = std::fs::read(input).expect("input");
    let listing = files(dir);
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(err.contains(message), "{args:?}: {err}");
    assert!(out.is_empty());
    assert_eq!(
        std::fs::read(input).expect("input"),
        before,
        "input changed"
    );
    assert_eq!(files(dir), listing, "{args:?} wrote a file");
}

#[test]
fn json_equal_to_the_input_is_refused_for_run_and_check() {
    let (dir, p) = setup();
    let same = "is the same file as the input";
    refused(dir.path(), &p, &["run", s(&p), "--json", s(&p)], same);
    refused(dir.path(), &p, &["check", s(&p), "--json", s(&p)], same);
    let dotted = format!("{}/./in.xlsx", dir.path().display());
    refused(dir.path(), &p, &["run", s(&p), "--json", &dotted], same);
    // a hard link to the input is the input
    let link = dir.path().join("link.json");
    std::fs::hard_link(&p, &link).expect("link");
    refused(dir.path(), &p, &["run", s(&p), "--json", s(&link)], same);
}

#[test]
fn json_equal_to_the_input_of_an_invalid_workbook_is_refused() {
    let (dir, p) = setup();
    let mut sheets = template("short-term");
    set_param(
        &mut sheets,
        "Short_term_stat",
        "lpp_m",
        seakeep::workbook::write::Out::Text("abc".into()),
    );
    save(&sheets, &p);
    refused(
        dir.path(),
        &p,
        &["run", s(&p), "--json", s(&p)],
        "is the same file as the input",
    );
}

#[test]
fn json_equal_to_the_result_workbook_is_refused() {
    let (dir, p) = setup();
    let out = dir.path().join("r.xlsx");
    refused(
        dir.path(),
        &p,
        &["run", s(&p), "-o", s(&out), "--json", s(&out)],
        "-o and --json: the outputs",
    );
}

#[test]
fn side_files_are_inputs_too() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = dir.path().join("cr.xlsx");
    save(&template("capsize-risk"), &p);
    let samples = dir.path().join("samples.csv");
    std::fs::write(&samples, "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n").expect("csv");
    refused(
        dir.path(),
        &samples,
        &[
            "run",
            s(&p),
            "--samples",
            s(&samples),
            "--json",
            s(&samples),
        ],
        "is the same file as the input",
    );
}

#[test]
fn a_failed_json_write_leaves_no_result_workbook() {
    let (dir, p) = setup();
    let out = dir.path().join("r.xlsx");
    // the JSON target is a folder that does not exist
    let missing = dir.path().join("no").join("such").join("r.json");
    let listing = files(dir.path());
    let (code, _, err) = run(&["run", s(&p), "-o", s(&out), "--json", s(&missing)]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("nothing was written"), "{err}");
    assert_eq!(files(dir.path()), listing, "an output was left behind");
    // the JSON target is a directory
    let (code, _, err) = run(&["run", s(&p), "-o", s(&out), "--json", s(dir.path())]);
    assert_ne!(code, 0, "{err}");
    assert!(err.contains("is a directory"), "{err}");
    assert_eq!(files(dir.path()), listing);
}

#[test]
fn both_outputs_are_written_on_success() {
    let (dir, p) = setup();
    let out = dir.path().join("r.xlsx");
    let json = dir.path().join("r.json");
    let (code, _, err) = run(&["run", s(&p), "-o", s(&out), "--json", s(&json)]);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_file() && json.is_file());
    assert!(err.contains("wrote") && err.contains("r.json"), "{err}");
}

#[cfg(unix)]
#[test]
fn an_interrupted_run_leaves_no_temporary_file() {
    let (dir, p) = setup();
    let out = dir.path().join("r.xlsx");
    let json = dir.path().join("r.json");
    let listing = files(dir.path());
    for signal in ["INT", "TERM"] {
        let child = std::process::Command::new(bin())
            .args(["run", s(&p), "-o", s(&out), "--json", s(&json)])
            .env("SEAKEEP_TEST_COMMIT_DELAY_MS", "20000")
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawn");
        // wait until both temporary files exist, then interrupt
        let start = std::time::Instant::now();
        while files(dir.path())
            .iter()
            .filter(|f| s(f).ends_with(".tmp"))
            .count()
            < 2
        {
            assert!(
                start.elapsed().as_secs() < 30,
                "no temporary files appeared"
            );
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let status = std::process::Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .expect("kill");
        assert!(status.success());
        let output = child.wait_with_output().expect("wait");
        assert_eq!(output.status.code(), Some(130), "SIG{signal}");
        assert_eq!(files(dir.path()), listing, "SIG{signal} left files behind");
    }
}

#[test]
fn a_new_output_folder_is_not_left_behind_by_a_failed_run() {
    let (dir, p) = setup();
    let listing = files(dir.path());
    let out = format!("{}/new/deeper/", dir.path().display());
    // the JSON cannot be written (its folder is missing): nothing may remain, not the folders
    let json = dir.path().join("missing").join("r.json");
    let (code, _, err) = run(&["run", s(&p), "-o", &out, "--json", s(&json)]);
    assert_eq!(code, 1, "{err}");
    assert_eq!(
        files(dir.path()),
        listing,
        "folders or files were left behind"
    );
    // and with good outputs the folder is created
    let (code, _, err) = run(&["run", s(&p), "-o", &out]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.path().join("new/deeper/in.results.xlsx").is_file());
}

#[test]
fn template_writes_xlsx_only_and_replaces_only_with_force() {
    let dir = tempfile::tempdir().expect("tmp");
    let t = dir.path().join("t.xlsx");
    let (code, _, err) = run(&["template", "short-term", "-o", s(&t)]);
    assert_eq!(code, 0, "{err}");
    let before = std::fs::read(&t).expect("t");
    std::fs::write(&t, b"my own notes").expect("write");
    let (code, _, err) = run(&["template", "short-term", "-o", s(&t)]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("exists; give --force"), "{err}");
    assert_eq!(std::fs::read(&t).expect("t"), b"my own notes");
    let (code, _, err) = run(&["template", "short-term", "-o", s(&t), "--force"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&t).expect("t").len(), before.len());
    let (code, _, err) = run(&[
        "template",
        "short-term",
        "-o",
        s(&dir.path().join("t.json")),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("does not end in .xlsx"), "{err}");
}

#[test]
fn an_existing_file_given_as_output_folder_is_an_output_error() {
    let (dir, p) = setup();
    let f = dir.path().join("afile");
    std::fs::write(&f, b"x").expect("write");
    let listing = files(dir.path());
    let (code, _, err) = run(&["run", s(&p), "-o", &format!("{}/", f.display())]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("cannot create the folder"), "{err}");
    assert_eq!(files(dir.path()), listing);
}

#[cfg(unix)]
#[test]
fn an_interrupted_batch_says_how_many_inputs_results_were_written() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = dir.path().join("in");
    std::fs::create_dir(&input).expect("mkdir");
    for name in ["a.xlsx", "b.xlsx", "c.xlsx"] {
        save(&template("short-term"), &input.join(name));
    }
    let out = dir.path().join("out");
    let child = std::process::Command::new(bin())
        .args(["run", s(&input), "-o", s(&out), "--jobs", "1"])
        .env("SEAKEEP_TEST_COMMIT_DELAY_MS", "1500")
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    // one input's results in place and the next one's staged: interrupt there
    let start = std::time::Instant::now();
    loop {
        let listing = if out.is_dir() {
            files(&out)
        } else {
            Vec::new()
        };
        let name = |f: &PathBuf| {
            f.file_name()
                .map_or(String::new(), |n| n.to_string_lossy().to_string())
        };
        // a lock (.seakeep-lock-a.results.json) is not a result
        let done = listing
            .iter()
            .filter(|f| name(f).ends_with(".results.json") && !name(f).starts_with(".seakeep-"))
            .count();
        let staged = listing.iter().filter(|f| s(f).ends_with(".tmp")).count();
        if done == 1 && staged == 2 {
            break;
        }
        assert!(
            start.elapsed().as_secs() < 60,
            "the batch did not get there: {listing:?}"
        );
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let status = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(status.success());
    let output = child.wait_with_output().expect("wait");
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted: the results of 1 of 3 inputs were written"),
        "{err}"
    );
    // the first input's workbook and JSON, nothing else: no temporary file, no lock
    let left: Vec<String> = files(&out)
        .iter()
        .map(|f| f.file_name().expect("name").to_string_lossy().to_string())
        .collect();
    assert_eq!(left.len(), 2, "{left:?}");
    assert!(left.iter().all(|n| n.contains(".results.")), "{left:?}");
}

#[cfg(unix)]
#[test]
fn a_second_run_onto_the_same_outputs_waits_for_the_first_and_its_pair_is_what_stays() {
    // run A pauses between staging and renaming; run B, started then onto the same workbook
    // and JSON, waits for A's lock: A's pair is replaced by B's whole, never one of each
    let dir = tempfile::tempdir().expect("tempdir");
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (d, hs) in [(&a, 2.0), (&b, 3.0)] {
        std::fs::create_dir(d).expect("mkdir");
        let mut t = template("short-term");
        set_param(&mut t, "Short_term_stat", "hs_m", Out::Number(hs));
        save(&t, &d.join("x.xlsx"));
    }
    let out = dir.path().join("out");
    std::fs::create_dir(&out).expect("mkdir");
    let args = |d: &Path| {
        vec![
            "run".to_string(),
            s(&d.join("x.xlsx")).to_string(),
            "-o".into(),
            s(&out.join("x.results.xlsx")).to_string(),
            "--json".into(),
            s(&out.join("x.json")).to_string(),
        ]
    };
    let first = std::process::Command::new(bin())
        .args(args(&a))
        .env("SEAKEEP_TEST_COMMIT_DELAY_MS", "2000")
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    let start = std::time::Instant::now();
    while files(&out)
        .iter()
        .filter(|f| s(f).ends_with(".tmp"))
        .count()
        < 2
    {
        assert!(start.elapsed().as_secs() < 60, "run A staged nothing");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let second = std::process::Command::new(bin())
        .args(args(&b))
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    let second = second.wait_with_output().expect("wait");
    // B finished after A: A's process is gone when B's commit was allowed
    let first = first.wait_with_output().expect("wait");
    assert_eq!(first.status.code(), Some(0));
    assert_eq!(
        second.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("x.json")).expect("json")).expect("parse");
    assert!(
        json["input"].as_str().is_some_and(|p| p.contains("/b/")),
        "the JSON is not B's: {}",
        json["input"]
    );
    // the workbook is B's too: the one B writes alone
    let alone = dir.path().join("alone.xlsx");
    let mut solo = args(&b);
    solo[3] = s(&alone).to_string();
    solo.truncate(4);
    let solo: Vec<&str> = solo.iter().map(String::as_str).collect();
    let (code, _, err) = run(&solo);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        std::fs::read(out.join("x.results.xlsx")).expect("xlsx"),
        std::fs::read(&alone).expect("alone"),
        "the workbook of one run beside the JSON of the other"
    );
    assert_eq!(files(&out).len(), 2, "{:?}", files(&out));
}

#[test]
fn a_result_run_again_keeps_its_name_and_never_replaces_itself() {
    // x.results.xlsx beside itself would be the input: refused, nothing written; into a
    // folder it is DIR/x.results.xlsx, never x.results.results.xlsx
    let dir = tempfile::tempdir().expect("tempdir");
    let input = dir.path().join("x.results.xlsx");
    save(&template("short-term"), &input);
    let before = std::fs::read(&input).expect("read");
    let listing = files(dir.path());
    let (code, _, err) = run(&["run", s(&input)]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("the result would replace its input") && err.contains("give -o"),
        "{err}"
    );
    assert_eq!(files(dir.path()), listing, "something was written");
    assert_eq!(std::fs::read(&input).expect("read"), before);
    let out = format!("{}/", dir.path().join("out").display());
    let (code, _, err) = run(&["run", s(&input), "-o", &out, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.path().join("out/x.results.xlsx").is_file());
    assert!(!dir.path().join("out/x.results.results.xlsx").exists());
    // an ordinary input still gets <stem>.results.xlsx beside it
    let plain = dir.path().join("y.xlsx");
    save(&template("short-term"), &plain);
    let (code, _, err) = run(&["run", s(&plain), "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.path().join("y.results.xlsx").is_file());
}
