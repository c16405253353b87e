//! Golden files: every workbook in `workbooks/` is run through the binary and every result
//! key and table cell is compared with `tests/golden/<stem>.json` (relative tolerance 1e-9,
//! absolute 1e-12 near zero), the warnings and the Log lines exactly. A table of more than
//! 1 000 rows is pinned by its row count, the SHA-256 of its rows at 6 significant digits, its
//! column sums (to 1e-9 of the magnitudes) and 40 sampled rows (cell by cell), so that no
//! golden is over 1 MB. The goldens were produced once and reviewed; to regenerate one after a
//! deliberate model change, run
//! `cargo run --release -- run workbooks/X.xlsx -o out/ --json out/X.json` and
//! `python3 tools/golden.py out/X.json tests/golden/X.json` (which leaves out the input echo,
//! up to 8 MB for the external RAO table, tested by tests/inputs_echo.rs and
//! tests/json_input.rs), and review the diff before committing.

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

fn close_row(g: &J, w: &J, at: &str, problems: &mut Vec<String>) {
    let (g, w) = (g.as_array().expect("row"), w.as_array().expect("row"));
    if g.len() != w.len() {
        problems.push(format!("{at}: {} cells vs golden {}", g.len(), w.len()));
    }
    for (j, (a, b)) in g.iter().zip(w).enumerate() {
        close(a, b, &format!("{at}[{j}]"), problems);
    }
}

/// A cell as the digest reads it (tools/golden.py `canonical`): a number at 6 significant
/// digits with a plain integer exponent (`1.23457e2`), a string as it is, true/false/null.
fn canonical(v: &J) -> String {
    match v {
        J::Number(n) => {
            let s = format!("{:.5e}", n.as_f64().unwrap_or(f64::NAN));
            match s.split_once('e') {
                Some((m, e)) => format!("{m}e{}", e.parse::<i32>().unwrap_or(0)),
                None => s,
            }
        }
        J::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The SHA-256 (hex) of rows, each cell [`canonical`], cells joined by `,`, rows by a newline.
fn digest(rows: &[J]) -> String {
    use sha2::{Digest, Sha256};
    let text = rows
        .iter()
        .map(|r| {
            r.as_array()
                .map(|cells| cells.iter().map(canonical).collect::<Vec<_>>().join(","))
                .unwrap_or_default()
        })
        .collect::<Vec<_>>()
        .join("\n");
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// A long table against its pinned golden: row count, digest, column sums, sampled rows.
fn pinned(rows: &[J], golden: &J, at: &str, problems: &mut Vec<String>) {
    let n = golden["n_rows"].as_u64().expect("n_rows") as usize;
    if rows.len() != n {
        problems.push(format!("{at}: {} rows vs golden {n}", rows.len()));
        return;
    }
    for pair in golden["sample_rows"].as_array().expect("sample_rows") {
        let i = pair[0].as_u64().expect("index") as usize;
        close_row(&rows[i], &pair[1], &format!("{at}[{i}]"), problems);
    }
    let sums = golden["column_sums"].as_array().expect("column_sums");
    let magnitudes = golden["column_abs_sums"]
        .as_array()
        .expect("column_abs_sums");
    for (j, (sum, magnitude)) in sums.iter().zip(magnitudes).enumerate() {
        let xs: Vec<f64> = rows
            .iter()
            .filter_map(|r| r.get(j).and_then(J::as_f64))
            .collect();
        match (sum.as_f64(), magnitude.as_f64()) {
            (Some(s), Some(m)) => {
                let got: f64 = xs.iter().sum();
                if (got - s).abs() > ABS.max(REL * m) {
                    problems.push(format!("{at}: sum of column {j} {got} vs golden {s}"));
                }
            }
            _ if !xs.is_empty() => problems.push(format!("{at}: column {j} has numbers now")),
            _ => {}
        }
    }
    let d = digest(rows);
    if golden["rows_sha256"].as_str() != Some(d.as_str()) {
        problems.push(format!(
            "{at}: rows at 6 significant digits hash to {d}, the golden's to {}",
            golden["rows_sha256"]
        ));
    }
}

#[test]
fn every_golden_is_under_one_megabyte() {
    for entry in std::fs::read_dir(common::root().join("tests/golden")).expect("tests/golden") {
        let path = entry.expect("entry").path();
        let size = std::fs::metadata(&path).expect("size").len();
        assert!(size < 1 << 20, "{}: {size} bytes", path.display());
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
            let grows = gt[t]["rows"].as_array().expect("rows");
            if table.get("rows").is_none() {
                pinned(grows, table, &format!("tables.{t}"), &mut problems);
                continue;
            }
            let wrows = table["rows"].as_array().expect("rows");
            assert_eq!(grows.len(), wrows.len(), "{name}: rows of {t}");
            for (i, (g, w)) in grows.iter().zip(wrows).enumerate() {
                close_row(g, w, &format!("tables.{t}[{i}]"), &mut problems);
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
