//! Golden files: every workbook in `workbooks/` is run through the binary and every result
//! key and table cell is compared with `tests/golden/<stem>.json` (relative tolerance 1e-9,
//! absolute 1e-12 near zero), the warnings and the Log lines exactly. The goldens were produced once and reviewed; to regenerate one
//! after a deliberate model change, run
//! `cargo run --release -- run workbooks/X.xlsx -o out/ --json tests/golden/X.json`,
//! drop its `inputs` member (the input echo, up to 8 MB for the external RAO table; it is
//! tested by tests/inputs_echo.rs and tests/json_input.rs, not pinned here) and review the diff
//! before committing.

mod common;

use serde_json::Value as J;

const REL: f64 = 1e-9;
const ABS: f64 = 1e-12;

fn close(a: &J, b: &J, at: &str, problems: &mut Vec<String>) {
    match (a, b) {
        (J::Number(x), J::Number(y)) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            let ok = (x - y).abs() <= ABS.max(REL * y.abs());
            if !ok {
                problems.push(format!("{at}: {x} vs golden {y}"));
            }
        }
        _ if a == b => {}
        _ => problems.push(format!("{at}: {a} vs golden {b}")),
    }
}

#[test]
fn every_worked_example_matches_its_golden_json() {
    let dir = common::root().join("workbooks");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).expect("workbooks/") {
        let path = entry.expect("entry").path();
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        if !name.ends_with(".xlsx") || name.ends_with(".results.xlsx") {
            continue;
        }
        let stem = name.trim_end_matches(".xlsx");
        let golden_path = common::root()
            .join("tests/golden")
            .join(format!("{stem}.json"));
        let golden: J = serde_json::from_str(
            &std::fs::read_to_string(&golden_path)
                .unwrap_or_else(|_| panic!("{golden_path:?} missing")),
        )
        .expect("golden parses");
        let out = tempfile::tempdir().expect("tmp");
        let json = out.path().join("r.json");
        let o = format!("{}/", out.path().display());
        let (code, _, err) = common::run(&[
            "run",
            path.to_str().expect("utf8"),
            "-o",
            &o,
            "--json",
            json.to_str().expect("utf8"),
            "--quiet",
        ]);
        assert_eq!(code, 0, "{name}: {err}");
        assert!(out.path().join(format!("{stem}.results.xlsx")).is_file());
        let got: J =
            serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
        let mut problems = Vec::new();
        for k in ["seakeep", "kind", "ok", "warnings", "log", "errors"] {
            close(&got[k], &golden[k], k, &mut problems);
        }
        let (gr, wr) = (
            got["results"].as_object().expect("results"),
            golden["results"].as_object().expect("results"),
        );
        let gk: Vec<&String> = gr.keys().collect();
        let wk: Vec<&String> = wr.keys().collect();
        assert_eq!(gk, wk, "{name}: result keys and their order");
        for (k, v) in wr {
            close(&gr[k], v, &format!("results.{k}"), &mut problems);
        }
        let (gt, wt) = (
            got["tables"].as_object().expect("tables"),
            golden["tables"].as_object().expect("tables"),
        );
        assert_eq!(
            gt.keys().collect::<Vec<_>>(),
            wt.keys().collect::<Vec<_>>(),
            "{name}: tables"
        );
        for (t, table) in wt {
            assert_eq!(gt[t]["columns"], table["columns"], "{name}: columns of {t}");
            let (grows, wrows) = (
                gt[t]["rows"].as_array().expect("rows"),
                table["rows"].as_array().expect("rows"),
            );
            assert_eq!(grows.len(), wrows.len(), "{name}: rows of {t}");
            for (i, (g, w)) in grows.iter().zip(wrows).enumerate() {
                for (j, (a, b)) in g
                    .as_array()
                    .expect("row")
                    .iter()
                    .zip(w.as_array().expect("row"))
                    .enumerate()
                {
                    close(a, b, &format!("tables.{t}[{i}][{j}]"), &mut problems);
                }
            }
        }
        assert!(
            problems.is_empty(),
            "{name}: {} differences, first: {:#?}",
            problems.len(),
            &problems[..problems.len().min(10)]
        );
        checked += 1;
    }
    assert!(checked >= 1, "no worked examples found");
}
