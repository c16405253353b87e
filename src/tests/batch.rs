//! The batch plan (inputs of folders, output paths, shards), exit codes and the merge of
//! shard summaries.

use super::*;

fn touch(dir: &Path, rel: &str) {
    let p = dir.join(rel);
    if let Some(d) = p.parent() {
        std::fs::create_dir_all(d).unwrap();
    }
    std::fs::write(p, b"x").unwrap();
}

fn names(planned: &[Planned], root: &Path) -> Vec<String> {
    planned
        .iter()
        .map(|p| p.workbook.strip_prefix(root).unwrap().display().to_string())
        .collect()
}

#[test]
fn a_folder_means_its_inputs_without_results_summaries_lock_files_or_others() {
    let d = tempfile::tempdir().unwrap();
    let inp = d.path().join("in");
    for f in [
        "x.xlsx",
        "x.ods",
        "y.json",
        "x.results.xlsx",
        "x.results.json",
        "batch_summary.json",
        "batch_summary.2-of-3.xlsx",
        "~$x.xlsx",
        ".~lock.x.xlsx#",
        ".hidden.xlsx",
        "notes.txt",
        "sub/z.xlsx",
    ] {
        touch(&inp, f);
    }
    let out = d.path().join("out");
    let flat = plan(std::slice::from_ref(&inp), &out, false).unwrap();
    // a shared stem keeps its extension; the JSON beside the workbook
    assert_eq!(
        names(&flat, &out),
        [
            "x.ods.results.xlsx",
            "x.xlsx.results.xlsx",
            "y.results.xlsx"
        ]
    );
    assert_eq!(flat[2].json, out.join("y.results.json"));
    assert_eq!(flat.iter().map(|p| p.index).collect::<Vec<_>>(), [0, 1, 2]);
    // subfolders only when asked, mirrored under the output folder
    let deep = plan(&[inp], &out, true).unwrap();
    assert_eq!(
        names(&deep, &out),
        [
            "sub/z.results.xlsx",
            "x.ods.results.xlsx",
            "x.xlsx.results.xlsx",
            "y.results.xlsx"
        ]
    );
}

#[test]
fn files_are_named_by_their_name_run_once_and_clashing_outputs_are_refused() {
    let d = tempfile::tempdir().unwrap();
    touch(d.path(), "a/q.xlsx");
    touch(d.path(), "b/q.xlsx");
    touch(d.path(), "b/r.xlsx");
    let out = d.path().join("out");
    let a = d.path().join("a");
    let b = d.path().join("b");
    // a file and its folder: the file runs once
    let p = plan(&[b.join("r.xlsx"), b.clone()], &out, false).unwrap();
    assert_eq!(names(&p, &out), ["r.results.xlsx", "q.results.xlsx"]);
    // two folders with the same inner path would write one file
    let e = plan(&[a, b], &out, false).unwrap_err();
    assert!(
        e.contains("would both write") && e.contains("q.results.xlsx"),
        "{e}"
    );
    let e = plan(&[d.path().join("none.xlsx")], &out, false).unwrap_err();
    assert!(e.contains("does not exist"), "{e}");
}

#[test]
fn shards_are_disjoint_deterministic_and_cover_every_input() {
    assert_eq!("2/8".parse::<Shard>(), Ok(Shard { k: 2, n: 8 }));
    for bad in ["0/3", "4/3", "1/0", "a/b", "3", ""] {
        assert!(bad.parse::<Shard>().is_err(), "{bad}");
    }
    let all: Vec<Planned> = (0..11)
        .map(|i| Planned {
            index: i,
            input: PathBuf::from(format!("{i}.xlsx")),
            workbook: PathBuf::new(),
            json: PathBuf::new(),
        })
        .collect();
    let mut seen: Vec<usize> = (1..=3)
        .flat_map(|k| select(all.clone(), Some(Shard { k, n: 3 })))
        .map(|p| p.index)
        .collect();
    assert_eq!(
        select(all.clone(), Some(Shard { k: 1, n: 3 }))
            .iter()
            .map(|p| p.index)
            .collect::<Vec<_>>(),
        [0, 3, 6, 9]
    );
    seen.sort_unstable();
    assert_eq!(seen, (0..11).collect::<Vec<_>>());
    assert_eq!(select(all.clone(), None), all);
}

fn row(index: usize, status: Status) -> Row {
    Row {
        index,
        input: format!("in/{index}.xlsx"),
        kind: Some("short-term".into()),
        status,
        headline: vec![
            ("heave_rms_m".into(), json!(0.5 + index as f64), "m".into()),
            ("gz_area_ok".into(), json!(index % 2 == 0), "—".into()),
        ],
        warnings: vec![format!("warning {index}")],
        errors: if status == Status::Ok {
            vec![]
        } else {
            vec![Problem::cell("Main", 6, 2, "bad")]
        },
        outputs: (status == Status::Ok).then(|| ("a.xlsx".into(), "a.json".into())),
    }
}

#[test]
fn the_exit_code_is_2_for_an_invalid_input_else_1_for_a_failure() {
    assert_eq!(exit_code(&[row(0, Status::Ok)]), 0);
    assert_eq!(exit_code(&[row(0, Status::Ok), row(1, Status::Failed)]), 1);
    assert_eq!(
        exit_code(&[row(0, Status::Failed), row(1, Status::Invalid)]),
        2
    );
}

#[test]
fn merged_shard_summaries_give_every_row_once_and_name_a_missing_shard() {
    let d = tempfile::tempdir().unwrap();
    let rows: Vec<Row> = (0..5)
        .map(|i| row(i, if i == 3 { Status::Invalid } else { Status::Ok }))
        .collect();
    for k in 1..=2 {
        let s = Shard { k, n: 2 };
        let mine: Vec<Row> = rows
            .iter()
            .filter(|r| r.index % 2 == k - 1)
            .cloned()
            .collect();
        write_summary(d.path(), &mine, Some(s), 5, &[]).unwrap();
    }
    assert!(d.path().join("batch_summary.2-of-2.xlsx").is_file());
    let m = merge(&[d.path().to_path_buf()]).unwrap();
    assert_eq!(m.rows, rows, "rows read back as written, in order");
    assert_eq!(m.total, 5);
    assert!(m.missing.is_empty(), "{:?}", m.missing);
    std::fs::remove_file(d.path().join("batch_summary.1-of-2.json")).unwrap();
    let m = merge(&[d.path().to_path_buf()]).unwrap();
    assert_eq!(m.rows.len(), 2);
    assert_eq!(m.missing, ["shard 1 of 2 is missing"]);
    let empty = tempfile::tempdir().unwrap();
    assert!(merge(&[empty.path().to_path_buf()]).is_err());
}

#[test]
fn the_summary_workbook_has_a_row_per_input_and_per_kind_numeric_headline_columns() {
    let rows = vec![row(0, Status::Ok), row(1, Status::Invalid)];
    let book = summary_workbook(&rows, None, 2);
    let at = |s: &SheetOut, r: u32, c: u16| {
        s.cells
            .iter()
            .find(|(a, b, _)| (*a, *b) == (r, c))
            .map(|(_, _, x)| x.clone())
    };
    let s = &book[0];
    assert!(s.active && s.name == "Batch summary");
    assert_eq!(at(s, 3, 2).map(|c| c.fill), Some(Fill::Pass));
    assert_eq!(at(s, 4, 2).map(|c| c.fill), Some(Fill::Fail));
    assert_eq!(
        at(s, 4, 7).map(|c| c.value),
        Some(Out::Text("Main!C7: bad".into()))
    );
    // the ok input's result workbook and JSON are links to what they show; the invalid
    // input has neither
    for c in [5, 6] {
        let cell = at(s, 3, c).expect("cell");
        let Out::Text(shown) = &cell.value else {
            panic!("{cell:?}")
        };
        assert_eq!(cell.link.as_ref(), Some(shown));
        assert!(at(s, 4, c).is_none_or(|x| x.link.is_none()));
    }
    // the kind's sheet holds the inputs run, with numbers under `key [unit]`
    let k = &book[1];
    assert_eq!(k.name, "short-term");
    assert_eq!(
        at(k, 0, 1).map(|c| c.value),
        Some(Out::Text("heave_rms_m [m]".into()))
    );
    assert_eq!(at(k, 1, 1).map(|c| c.value), Some(Out::Number(0.5)));
    assert!(
        at(k, 2, 0).is_none(),
        "the invalid input has no results row"
    );
    // every error and warning on the Problems sheet
    assert_eq!(book[2].name, "Problems");
    let problems = book[2]
        .cells
        .iter()
        .filter(|(r, c, _)| *r > 0 && *c == 2)
        .count();
    assert_eq!(problems, 3);
}

#[test]
fn a_merge_trusts_no_count_and_no_shard_given_twice() {
    // a real shard summary with its shard and total replaced
    let write = |dir: &std::path::Path, name: &str, k: u64, n: u64, total: u64, index: usize| {
        let mut doc = summary_json(&[row(index, Status::Ok)], None, 1);
        doc["shard"] = serde_json::json!({"k": k, "n": n});
        doc["inputs_total"] = serde_json::json!(total);
        std::fs::write(dir.join(name), doc.to_string()).unwrap();
    };
    // a summary claiming 10^18 shards and 10^18 inputs: reported, not looped over
    let huge = 1_000_000_000_000_000_000u64;
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "batch_summary.1-of-huge.json", 1, huge, huge, 0);
    let m = merge(&[d.path().to_path_buf()]).unwrap();
    assert_eq!(m.missing.len(), 11, "{:?}", m.missing);
    assert_eq!(m.missing[0], "shard 2 of 1000000000000000000 is missing");
    assert!(
        m.missing[10].starts_with("and 999999999999999989 more"),
        "{:?}",
        m.missing
    );
    // one shard in two folders with different rows: an error naming both files
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    write(a.path(), "batch_summary.1-of-2.json", 1, 2, 2, 0);
    write(b.path(), "batch_summary.1-of-2.json", 1, 2, 2, 1);
    let e = merge(&[a.path().to_path_buf(), b.path().to_path_buf()]).expect_err("refused");
    assert!(
        e.contains("shard 1 of 2 is given twice with different content"),
        "{e}"
    );
    assert!(
        e.contains(&a.path().display().to_string()) && e.contains(&b.path().display().to_string()),
        "{e}"
    );
    // a shard number beyond its count
    let c = tempfile::tempdir().unwrap();
    write(c.path(), "batch_summary.3-of-2.json", 3, 2, 2, 0);
    assert!(merge(&[c.path().to_path_buf()]).is_err());
}
