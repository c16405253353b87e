//! Capsize risk from the ship's own simulations (`samples_source = simulate`,
//! docs/models/capsize.md §7): the adaptive choice of conditions against a synthetic simulator
//! whose capsize probability per condition is known, the written samples read back, thread
//! independence, and the inputs the study refuses.

mod common;

use common::*;
use seakeep::kinds::capsize_risk::{adaptive_study, StudyPlan, TOP_UP_ABOVE};
use seakeep::models::capsize::{FitMethod, FitSettings, Key, RiskCase};
use seakeep::models::Share;
use seakeep::workbook::write::Out;
use serde_json::Value as J;
use std::collections::BTreeMap;

/// The synthetic case: one speed, three headings, Hs 1–5 m, Tp 8 and 10 s; the Tp = 8 s column
/// has no probability at Hs 5 m. Fits on every sample without the bias correction, so a set
/// of exact Gumbel quantiles is fitted exactly.
fn synthetic_case() -> RiskCase {
    RiskCase {
        speeds: vec![Share::new(10.0, 1.0)],
        headings: vec![
            Share::new(0.0, 0.25),
            Share::new(90.0, 0.5),
            Share::new(180.0, 0.25),
        ],
        hs: vec![1.0, 2.0, 3.0, 4.0, 5.0],
        tp: vec![8.0, 10.0],
        p: vec![
            vec![0.1, 0.1],
            vec![0.1, 0.1],
            vec![0.1, 0.1],
            vec![0.1, 0.1],
            vec![0.0, 0.2],
        ],
        samples: BTreeMap::new(),
        fit: FitSettings {
            method: FitMethod::LsqStudy {
                bias_correction: false,
            },
            upper_range_deg: 0.0,
            min_points: 5,
        },
        capsize_angle: 70.0,
        stop_angle: 90.0,
        simulation_h: 0.5,
        exposure_h: 1.0,
        fraction_at_sea: 0.33,
    }
}

/// What the synthetic simulator gives a condition: the capsize probability in the exposure
/// (from which exact Gumbel quantiles with a = 5° are made), every run capsized, or no roll.
#[derive(Clone, Copy)]
enum Truth {
    P(f64),
    AllCapsized,
    Flat(f64),
    NoRoll,
}

/// The table of the known probabilities, by (heading index, Hs index, Tp index).
fn truth(ih: usize, k: usize, l: usize) -> Truth {
    match (ih, k, l) {
        // beam seas, Tp 10: top up at 5 m, go on at 4 m (1e-4 ≥ floor), stop at 3 m (1e-7)
        (1, 4, 1) => Truth::P(5e-3),
        (1, 3, 1) => Truth::P(1e-4),
        (1, 2, 1) => Truth::P(1e-7),
        // beam seas, Tp 8: its top Hs (4 m) is already below the floor
        (1, 3, 0) => Truth::P(1e-7),
        // heading 180°, Tp 10: top up twice, go on at exactly the floor, stop below it
        (2, 4, 1) => Truth::P(0.5),
        (2, 3, 1) => Truth::P(2e-3),
        (2, 2, 1) => Truth::P(1.001e-6),
        (2, 1, 1) => Truth::P(5e-7),
        // heading 180°, Tp 8: every run capsizes at 4 m (empirical, P = 1: top up, go on);
        // every maximum 10° at 3 m (one distinct value: empirical with P = 0, below the floor
        // but never a source: go on); no roll at 2 m (P = 0: the source of 1 m)
        (2, 3, 0) => Truth::AllCapsized,
        (2, 2, 0) => Truth::Flat(10.0),
        (2, 1, 0) => Truth::NoRoll,
        // anything else: far below the floor
        _ => Truth::P(1e-12),
    }
}

/// Exact Gumbel quantiles for N = 10 whose fit gives P(C_D | c) = p with a = 5°, D/D_s = 2:
/// b = φ_c − a ln 2 − a y, y = −ln(−ln(1 − p)). Realisation r ≥ 10 repeats r − 10.
fn quantile(p: f64, r: u64) -> f64 {
    let a = 5.0;
    let y = -(-(1.0 - p).ln()).ln();
    let b = 70.0 - a * 2f64.ln() - a * y;
    let i = (r % 10) as f64 + 1.0;
    b - a * (-(i / 11.0).ln()).ln()
}

fn synthetic_run((_, ih, k, l): Key, from: u64, to: u64) -> Result<Vec<(f64, bool)>, String> {
    Ok((from..to)
        .map(|r| match truth(ih, k, l) {
            Truth::P(p) => (quantile(p, r), false),
            Truth::AllCapsized => (90.0, true),
            Truth::Flat(x) => (x, false),
            Truth::NoRoll => (0.0, false),
        })
        .collect())
}

#[test]
fn the_adaptive_study_simulates_tops_up_and_scales_the_conditions_the_procedure_names() {
    let case = synthetic_case();
    let plan = StudyPlan {
        realisations: 10,
        realisations_high: 20,
        risk_floor: 1e-6,
        simulated_heading: vec![22.5, 90.0, 157.5],
    };
    // the exact quantiles give back the tabulated probability
    let s: Vec<f64> = (0..10).map(|r| quantile(5e-3, r)).collect();
    let lim = case.limits();
    let f = seakeep::models::capsize::evaluate_condition(&s, &case.fit, &lim).expect("fit");
    assert!((f.p / 5e-3 - 1.0).abs() < 1e-9, "{}", f.p);
    const { assert!(TOP_UP_ABOVE == 1e-3) };

    let runs = adaptive_study(&case, &plan, synthetic_run, &Default::default()).expect("study");
    let mut per: BTreeMap<Key, u64> = BTreeMap::new();
    for r in &runs {
        *per.entry(r.key).or_default() += 1;
        assert_eq!(r.heading_deg, plan.simulated_heading[r.key.1]);
    }
    let expected: BTreeMap<Key, u64> = [
        // heading 0° (simulated at 22.5°): each column's top Hs only
        ((0, 0, 3, 0), 10),
        ((0, 0, 4, 1), 10),
        // beam seas
        ((0, 1, 3, 0), 10),
        ((0, 1, 4, 1), 20),
        ((0, 1, 3, 1), 10),
        ((0, 1, 2, 1), 10),
        // heading 180° (simulated at 157.5°); all capsized is P = 1 > 1e-3: topped up too
        ((0, 2, 3, 0), 20),
        ((0, 2, 2, 0), 10),
        ((0, 2, 1, 0), 10),
        ((0, 2, 4, 1), 20),
        ((0, 2, 3, 1), 20),
        ((0, 2, 2, 1), 10),
        ((0, 2, 1, 1), 10),
    ]
    .into_iter()
    .collect();
    assert_eq!(per, expected, "conditions simulated and their realisations");
    // realisations are numbered from 0 in each condition, in order
    for (key, n) in &per {
        let r: Vec<u64> = runs
            .iter()
            .filter(|x| x.key == *key)
            .map(|x| x.realisation)
            .collect();
        assert_eq!(r, (0..*n).collect::<Vec<_>>());
    }

    // the fits: every other cell with probability is scaled from the lowest simulated Hs above it
    let mut case = case;
    for r in &runs {
        case.samples.entry(r.key).or_default().push(r.max_roll_deg);
    }
    let risk = case.evaluate().expect("risk");
    let scaled: BTreeMap<Key, Option<usize>> = risk
        .conditions
        .iter()
        .map(|c| (c.key, c.scaled_from))
        .collect();
    for (ih, l, from, below) in [
        (0, 0, 3, 0..3),
        (0, 1, 4, 0..4),
        (1, 0, 3, 0..3),
        (1, 1, 2, 0..2),
        (2, 0, 1, 0..1),
        (2, 1, 1, 0..1),
    ] {
        for k in below {
            assert_eq!(scaled[&(0, ih, k, l)], Some(from), "({ih}, {k}, {l})");
        }
    }
    assert_eq!(
        risk.conditions.len(),
        5 * 2 * 3 - 3,
        "every cell with probability"
    );
    // the empirical conditions and the zero one below them
    let c = |k: Key| {
        risk.conditions
            .iter()
            .find(|c| c.key == k)
            .expect("condition")
    };
    assert_eq!(c((0, 2, 3, 0)).p_capsize, 1.0);
    assert_eq!(c((0, 2, 2, 0)).p_capsize, 0.0);
    assert_eq!(c((0, 2, 1, 0)).p_capsize, 0.0);
    assert_eq!(c((0, 2, 0, 0)).p_capsize, 0.0, "a P = 0 source scales to 0");
    assert!((c((0, 1, 3, 1)).p_capsize / 1e-4 - 1.0).abs() < 1e-9);
}

/// The simulated worked example's document, with its samples written to `csv`.
fn simulated(csv: &std::path::Path, threads: &str) -> J {
    let wb = root().join("workbooks/capsize_risk_frigate_simulated.xlsx");
    let dir = tempfile::tempdir().expect("tmp");
    let json = dir.path().join("r.json");
    let o = format!("{}/", dir.path().display());
    let out = std::process::Command::new(bin())
        .args([
            "run",
            wb.to_str().expect("utf8"),
            "-o",
            &o,
            "--json",
            json.to_str().expect("utf8"),
            "--samples-out",
            csv.to_str().expect("utf8"),
            "--quiet",
        ])
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses")
}

fn close(a: &J, b: &J, at: &str) {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => assert!(
            (x - y).abs() <= 1e-12 * y.abs().max(1e-300),
            "{at}: {x} vs {y}"
        ),
        _ => assert_eq!(a, b, "{at}"),
    }
}

#[test]
fn the_written_samples_read_back_give_the_same_risk_and_threads_do_not_matter() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("samples.csv");
    let doc = simulated(&csv, "2");
    assert!(doc["results"]["n_simulations"].as_u64().unwrap_or(0) > 0);
    // one thread: bit for bit the same samples and results
    let csv1 = dir.path().join("samples1.csv");
    let one = simulated(&csv1, "1");
    assert_eq!(
        std::fs::read(&csv).expect("csv"),
        std::fs::read(&csv1).expect("csv")
    );
    assert_eq!(one["results"], doc["results"]);
    assert_eq!(one["tables"], doc["tables"]);

    // the CSV has the --samples columns and one row per simulation
    let text = std::fs::read_to_string(&csv).expect("csv");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("speed_kn,heading_deg,hs_m,tp_s,max_roll_deg,realisation,capsized")
    );
    assert_eq!(
        lines.count() as u64,
        doc["results"]["n_simulations"].as_u64().unwrap_or(0)
    );

    // the same study with samples_source = sheet and the CSV as --samples
    let mut input = doc["inputs"].clone();
    input["sheets"]["Capsize risk"]["samples_source"] = J::from("sheet");
    let path = dir.path().join("again.json");
    std::fs::write(&path, input.to_string()).expect("write");
    let again = dir.path().join("again.out.json");
    let (code, _, err) = run(&[
        "run",
        path.to_str().expect("utf8"),
        "--samples",
        csv.to_str().expect("utf8"),
        "--json",
        again.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let back: J =
        serde_json::from_str(&std::fs::read_to_string(&again).expect("json")).expect("parses");
    let results = doc["results"].as_object().expect("results");
    for (k, v) in results {
        if k == "n_simulations" || k == "n_simulated_capsizes" {
            assert!(back["results"][k].is_null(), "{k} is not simulated");
            continue;
        }
        close(&back["results"][k], v, k);
    }
    let tables = doc["tables"].as_object().expect("tables");
    let mut compared = 0;
    for (name, t) in tables {
        if name == "simulated_samples" {
            assert!(back["tables"].get(name).is_none());
            continue;
        }
        let b = &back["tables"][name];
        assert_eq!(b["columns"], t["columns"], "{name}");
        let (rows, brows) = (
            t["rows"].as_array().expect("rows"),
            b["rows"].as_array().expect("rows"),
        );
        assert_eq!(rows.len(), brows.len(), "{name}");
        for (i, (r, s)) in rows.iter().zip(brows).enumerate() {
            for (j, (x, y)) in r
                .as_array()
                .expect("row")
                .iter()
                .zip(s.as_array().expect("row"))
                .enumerate()
            {
                close(y, x, &format!("{name} row {i} column {j}"));
                compared += 1;
            }
        }
    }
    assert!(compared > 500, "{compared}");
}

/// The simulated example's sheets.
fn example() -> Vec<seakeep::workbook::write::SheetOut> {
    let mut t = template("capsize-risk");
    set_param(
        &mut t,
        "Capsize risk",
        "samples_source",
        Out::Text("simulate".into()),
    );
    t
}

#[test]
fn a_simulated_study_refuses_what_it_cannot_run() {
    // realisations_high below realisations
    let mut t = example();
    set_param(
        &mut t,
        "Capsize risk",
        "realisations_high",
        Out::Number(5.0),
    );
    run_bad(
        &t,
        &[
            "Capsize risk!C",
            "realisations_high 5 is below realisations 10",
        ],
    );
    // a fractional realisations count
    let mut t = example();
    set_param(&mut t, "Capsize risk", "realisations", Out::Number(4.5));
    run_bad(&t, &["'realisations' must be a whole number"]);
    // without the GZ curve
    let mut t = example();
    t.retain(|s| s.name != "GZ curve");
    run_bad(
        &t,
        &["samples_source = simulate needs the sheet(s) 'GZ curve'"],
    );
    // a time step above T_N/20, on the Roll model sheet
    let mut t = example();
    set_param(&mut t, "Roll model", "time_step_s", Out::Number(1.0));
    run_bad(&t, &["Roll model!C", "above T_N/20"]);
    // a GZ curve that does not reach the stop angle
    let mut t = example();
    let rows = list_rows(&t, "GZ curve", "heel_deg");
    let last = *rows.last().expect("rows");
    for s in t.iter_mut().filter(|s| s.name == "GZ curve") {
        s.cells.retain(|(r, _, _)| *r != last && *r != last - 1);
    }
    run_bad(&t, &["GZ curve!A", "must reach the stop angle 90°"]);
}

#[test]
fn samples_and_simulate_together_are_refused_and_samples_out_needs_a_simulation() {
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("sim.xlsx");
    save(&example(), &wb);
    let csv = dir.path().join("s.csv");
    std::fs::write(&csv, "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n").expect("csv");
    let before = std::fs::read(&csv).expect("csv");
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--samples",
        csv.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--samples together with samples_source = simulate"),
        "{err}"
    );
    assert_eq!(std::fs::read(&csv).expect("csv"), before);
    // --samples-out onto an input is refused before any work
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--samples-out",
        wb.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--samples-out"), "{err}");
    // a sheet-mode study has nothing to write: refused, nothing written
    let sheet = root().join("workbooks/capsize_risk_frigate.xlsx");
    let out = dir.path().join("never.csv");
    let o = format!("{}/", dir.path().display());
    let (code, _, err) = run(&[
        "run",
        sheet.to_str().expect("utf8"),
        "-o",
        &o,
        "--samples-out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("simulated no samples"), "{err}");
    assert!(!out.exists());
    assert!(!dir
        .path()
        .join("capsize_risk_frigate.results.xlsx")
        .exists());
}

#[test]
fn the_summary_of_a_simulated_study_counts_its_simulations_and_says_when_the_estimate_is_unresolved(
) {
    // simulated: 90 simulations, none capsized, sd 1.5e-6 above the estimate 6.2e-7
    let (texts, warnings) =
        summary_texts(&root().join("workbooks/capsize_risk_frigate_simulated.xlsx"));
    for label in [
        "simulations run (samples_source = simulate)",
        "simulations that capsized (samples_source = simulate)",
    ] {
        assert!(
            texts.iter().any(|t| t == label),
            "the Summary lacks '{label}'"
        );
    }
    let caveat = "larger than itself: the estimate is not resolved";
    assert!(warnings.iter().any(|w| w.contains(caveat)), "{warnings:?}");
    assert!(
        texts.iter().any(|t| t.contains(caveat)),
        "the caveat is not on the Summary"
    );
    // from the Samples sheet: sd 3.4e-6 below the estimate 5.0e-6, nothing simulated
    let (texts, warnings) = summary_texts(&root().join("workbooks/capsize_risk_frigate.xlsx"));
    assert!(!warnings.iter().any(|w| w.contains(caveat)), "{warnings:?}");
    assert!(!texts.iter().any(|t| t.starts_with("simulations run")));
}
