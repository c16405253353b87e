//! The roll-simulation kind: the template runs; parametric roll grows in head seas when the
//! GZ varies in waves and dies out when it does not; results independent of the thread count
//! and of topping up; the GZ criteria against hand values; bad input located.

mod common;

use common::*;
use seakeep::workbook::write::{Out, SheetOut};
use serde_json::Value as J;
use std::f64::consts::PI;

const SHEET: &str = "Roll simulation";

fn rows(doc: &J, table: &str) -> Vec<Vec<J>> {
    doc["tables"][table]["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r.as_array().expect("row").clone())
        .collect()
}

fn col(doc: &J, table: &str, name: &str) -> usize {
    doc["tables"][table]["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("{table} has no {name}"))
}

/// The template with only its head-sea parametric-roll condition.
fn head_seas_only() -> Vec<SheetOut> {
    let mut s = template("roll-simulation");
    let rows = list_rows(&s, "Conditions", "speed_kn");
    // the fourth row (regular, λ = L, ω_e = 2 ω_N) moved to the first, the others removed
    let sheet = s
        .iter_mut()
        .find(|x| x.name == "Conditions")
        .expect("Conditions");
    sheet.cells.retain(|(r, _, _)| !rows[..3].contains(r));
    for cell in sheet.cells.iter_mut().filter(|(r, _, _)| *r == rows[3]) {
        cell.0 = rows[0];
    }
    s
}

#[test]
fn the_template_runs_and_reports_every_table() {
    let doc = run_json(&template("roll-simulation"));
    for t in ["condition_results", "maxima", "time_series", "gz_curves"] {
        assert!(!rows(&doc, t).is_empty(), "{t}");
    }
    assert_eq!(doc["results"]["n_realisations"], 16);
    assert_eq!(doc["results"]["roll_period_s"], 11.7);
    // beam seas: the time domain near its linearised RMS (the GZ is nearly linear at 6°)
    let cr = rows(&doc, "condition_results");
    let (td, lin) = (
        cr[0][col(&doc, "condition_results", "roll_rms_deg")]
            .as_f64()
            .expect("rms"),
        cr[0][col(&doc, "condition_results", "roll_rms_linear_deg")]
            .as_f64()
            .expect("lin"),
    );
    assert!((td / lin - 1.0).abs() < 0.05, "{td} vs {lin}");
    // a regular condition has no spectrum to integrate
    assert!(cr[3][col(&doc, "condition_results", "roll_rms_linear_deg")].is_null());
}

#[test]
fn parametric_roll_grows_in_head_seas_only_when_the_gz_varies_in_waves() {
    let doc = run_json(&head_seas_only());
    let largest = |d: &J| {
        rows(d, "maxima")[0][col(d, "maxima", "roll_max_deg")]
            .as_f64()
            .expect("max")
    };
    assert!(
        largest(&doc) > 20.0,
        "parametric roll from 2°: {}",
        largest(&doc)
    );
    // the same with the crest and trough curves equal to the calm one
    let mut s = head_seas_only();
    let gz = list_rows(&s, "GZ curve", "heel_deg");
    for (i, r) in gz.iter().enumerate() {
        let calm = seakeep::kinds::common::simulator::template_gz()[i][1];
        put(&mut s, "GZ curve", *r, 2, Out::Number(calm));
        put(&mut s, "GZ curve", *r, 3, Out::Number(calm));
    }
    let flat = run_json(&s);
    assert!(
        largest(&flat) < 2.0 + 1e-9,
        "no variation, no growth: {}",
        largest(&flat)
    );
}

#[test]
fn results_do_not_depend_on_the_threads_and_topping_up_keeps_the_first_realisations() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut s = template("roll-simulation");
    let conds = list_rows(&s, "Conditions", "speed_kn");
    // two irregular conditions, 3 then 6 realisations
    let sheet = s
        .iter_mut()
        .find(|x| x.name == "Conditions")
        .expect("Conditions");
    sheet.cells.retain(|(r, _, _)| !conds[2..].contains(r));
    put(&mut s, "Conditions", conds[0], 4, Out::Number(3.0));
    put(&mut s, "Conditions", conds[1], 4, Out::Number(3.0));
    let p = dir.path().join("rs.xlsx");
    save(&s, &p);
    let doc = |threads: &str| {
        let out = std::process::Command::new(bin())
            .args(["check", p.to_str().expect("utf8"), "--json", "-", "--quiet"])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .expect("runs");
        assert!(out.status.success());
        let d: J = serde_json::from_slice(&out.stdout).expect("json");
        (d["results"].clone(), d["tables"].clone())
    };
    assert_eq!(doc("1"), doc("2"), "bit for bit with 1 and 2 threads");
    let three = run_json(&s);
    put(&mut s, "Conditions", conds[0], 4, Out::Number(6.0));
    let six = run_json(&s);
    let m3 = rows(&three, "maxima");
    let m6 = rows(&six, "maxima");
    assert_eq!(m6.len(), 9);
    assert_eq!(&m6[..3], &m3[..3], "realisations 1–3 of condition 1 kept");
    assert_eq!(&m6[6..], &m3[3..], "condition 2 unchanged");
}

#[test]
fn bad_gz_curves_and_settings_are_located() {
    let gz = |edit: &dyn Fn(&mut Vec<SheetOut>, &[u32])| {
        let mut s = template("roll-simulation");
        let r = list_rows(&s, "GZ curve", "heel_deg");
        edit(&mut s, &r);
        s
    };
    // not ascending
    let s = gz(&|s, r| put(s, "GZ curve", r[3], 0, Out::Number(15.0)));
    run_bad(
        &s,
        &[
            &format!("GZ curve!A{}", list_rows(&s, "GZ curve", "heel_deg")[3] + 1),
            "heels must ascend",
        ],
    );
    // not from 0
    let s = gz(&|s, r| put(s, "GZ curve", r[0], 0, Out::Number(1.0)));
    run_bad(&s, &["must start at heel 0"]);
    // not to the stop angle
    let s = gz(&|s, r| {
        let sheet = s.iter_mut().find(|x| x.name == "GZ curve").expect("GZ");
        sheet.cells.retain(|(row, _, _)| !r[8..].contains(row));
    });
    run_bad(&s, &["it must reach the stop angle 90°"]);
    // a time step above T_N/20, negative damping
    let mut s = template("roll-simulation");
    set_param(&mut s, SHEET, "time_step_s", Out::Number(1.0));
    run_bad(
        &s,
        &[
            &format!("{SHEET}!C{}", key_row(&s, SHEET, "time_step_s") + 1),
            "above T_N/20",
        ],
    );
    let mut s = template("roll-simulation");
    set_param(&mut s, SHEET, "roll_damping_quadratic", Out::Number(-1.0));
    run_bad(
        &s,
        &[&format!(
            "{SHEET}!C{}",
            key_row(&s, SHEET, "roll_damping_quadratic") + 1
        )],
    );
    // zero realisations
    let mut s = template("roll-simulation");
    let c = list_rows(&s, "Conditions", "speed_kn");
    put(&mut s, "Conditions", c[0], 4, Out::Number(0.0));
    run_bad(&s, &[&format!("Conditions!E{}", c[0] + 1)]);
}

#[test]
fn a_steep_regular_wave_and_a_gz_slope_far_from_gm_are_warned() {
    let mut s = template("roll-simulation");
    let c = list_rows(&s, "Conditions", "speed_kn");
    put(&mut s, "Conditions", c[3], 2, Out::Number(20.0));
    let r = list_rows(&s, "GZ curve", "heel_deg");
    put(&mut s, "GZ curve", r[1], 1, Out::Number(0.4));
    let doc = run_json(&s);
    let w = doc["warnings"].to_string();
    assert!(w.contains("above 1/7, the breaking limit"), "{w}");
    assert!(w.contains("initial slope"), "{w}");
    // each names its cell
    assert!(
        w.contains(&format!("Conditions!C{}: the regular wave", c[3] + 1)),
        "{w}"
    );
    assert!(
        w.contains(&format!("GZ curve!B{}: the initial slope", r[1] + 1)),
        "{w}"
    );
}

#[test]
fn yes_no_results_are_written_as_words_and_the_time_history_chart_is_wide() {
    use std::io::Read;
    let out = seakeep::kinds::by_name("roll-simulation")
        .expect("kind")
        .run(&seakeep::workbook::read::book_of(
            &template("roll-simulation"),
            "rs.xlsx".into(),
        ))
        .expect("runs");
    let bytes = seakeep::workbook::write::to_bytes(&out.workbook).expect("xlsx");
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let names: Vec<String> = (0..z.len())
        .filter_map(|i| {
            z.by_index(i)
                .ok()
                .and_then(|f| f.name().ok().map(|n| n.to_string()))
        })
        .filter(|n| n.starts_with("xl/drawings/drawing"))
        .collect();
    let mut text = |name: &str| {
        let mut s = String::new();
        z.by_name(name)
            .expect(name)
            .read_to_string(&mut s)
            .expect("read");
        s
    };
    let styles = text("xl/styles.xml");
    assert!(
        styles.contains("&quot;yes&quot;;&quot;yes&quot;;&quot;no&quot;"),
        "the yes/no format is in the workbook"
    );
    // the time-history chart spans 960 px (15 default columns), the others the default
    let ends: Vec<u32> = names
        .iter()
        .map(|n| {
            let d = text(n);
            // the last column the chart reaches (its <xdr:to> anchor)
            d.split("<xdr:to><xdr:col>")
                .nth(1)
                .and_then(|t| t.split('<').next())
                .and_then(|c| c.parse().ok())
                .unwrap_or(0)
        })
        .collect();
    assert_eq!(ends.len(), 2, "{names:?}");
    // the time history is on the sheet `time_series charts` from column A (the table and a
    // 960 px chart beside it would not print on one page width): 960 px reach column 15
    assert!(ends.iter().any(|c| *c >= 15), "a wide chart: {ends:?}");
    assert!(ends.iter().any(|c| *c <= 13), "a default one: {ends:?}");
}

// --- deterministic runs in a registered wave train (docs/models/wave_train.md §6) ---

/// The template with one Conditions row (speed, heading, H, T, one realisation, `seaway`).
fn one_condition(speed: f64, heading: f64, h: f64, t: f64, seaway: &str) -> Vec<SheetOut> {
    let mut s = template("roll-simulation");
    let rows = list_rows(&s, "Conditions", "speed_kn");
    for sheet in s.iter_mut().filter(|x| x.name == "Conditions") {
        sheet.cells.retain(|(r, _, _)| !rows[1..].contains(r));
    }
    for (c, v) in [speed, heading, h, t, 1.0].into_iter().enumerate() {
        put(&mut s, "Conditions", rows[0], c as u16, Out::Number(v));
    }
    put(&mut s, "Conditions", rows[0], 5, Out::Text(seaway.into()));
    s
}

/// Writes a wave record on the `Waves` sheet below its header.
fn with_waves(s: &mut [SheetOut], record: &[(f64, f64)]) {
    let header = key_row(s, "Waves", "time_s");
    for (i, (t, e)) in record.iter().enumerate() {
        put(s, "Waves", header + 1 + i as u32, 0, Out::Number(*t));
        put(s, "Waves", header + 1 + i as u32, 1, Out::Number(*e));
    }
}

/// A periodic record of cosines (bin j of a 4096 × 0.5 s record, amplitude, phase).
fn record(parts: &[(usize, f64, f64)]) -> Vec<(f64, f64)> {
    let (n, dt) = (4096usize, 0.5);
    let period = n as f64 * dt;
    (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            let e = parts
                .iter()
                .map(|(j, a, p)| a * (2.0 * PI * *j as f64 / period * t + p).cos())
                .sum();
            (t, e)
        })
        .collect()
}

/// A numeric column of a table (NaN where blank).
fn column(doc: &J, table: &str, name: &str) -> Vec<f64> {
    let i = col(doc, table, name);
    rows(doc, table)
        .iter()
        .map(|r| r[i].as_f64().unwrap_or(f64::NAN))
        .collect()
}

#[test]
fn a_regular_train_gives_the_regular_run() {
    // one cosine of H = 4 m at bin 180 of a 2048 s record: T = 2048/180 s, beam seas, V = 0
    let t = 2048.0 / 180.0;
    let mut regular = one_condition(0.0, 90.0, 4.0, t, "regular");
    // the deterministic run lasts the record: the ramp (60 s) and then 1988 s
    set_param(&mut regular, SHEET, "duration_s", Out::Number(1988.0));
    let mut train = one_condition(0.0, 90.0, 4.0, t, "irregular");
    with_waves(&mut train, &record(&[(180, 2.0, 0.0)]));
    let (a, b) = (run_json(&regular), run_json(&train));
    for col in ["roll_max_deg", "roll_rms_deg"] {
        let (x, y) = (column(&a, "maxima", col), column(&b, "maxima", col));
        assert_eq!(x.len(), 1);
        assert!(
            (x[0] - y[0]).abs() <= 1e-9 * x[0].abs(),
            "{col}: {x:?} vs {y:?}"
        );
    }
    assert!(
        b["tables"]["condition_results"]["rows"][0][9].is_null(),
        "no linearised RMS"
    );
    let log = b["log"].to_string();
    assert!(
        log.contains("deterministic run in the registered train"),
        "{log}"
    );
    assert!(
        log.contains("validity: the waves met between t = 0.0 s and 2048.0 s"),
        "{log}"
    );
}

#[test]
fn a_moving_ship_meets_the_train_shifted_by_its_path() {
    // head seas at 10 kn, midship 200 m down-wave of the probe at t = 0
    let parts = [(150, 1.2, 0.3), (180, 1.5, -1.1), (210, 0.9, 2.0)];
    let mut s = one_condition(10.0, 180.0, 1.0, 10.0, "irregular");
    set_param(&mut s, SHEET, "ship_start_x_m", Out::Number(200.0));
    set_param(&mut s, SHEET, "probe_x_m", Out::Number(0.0));
    with_waves(&mut s, &record(&parts));
    let doc = run_json(&s);
    let time = column(&doc, "time_series", "time_s");
    let (mid, probe) = (
        column(&doc, "time_series", "eta_mid_m"),
        column(&doc, "time_series", "eta_probe_m"),
    );
    let v = 10.0 * 1852.0 / 3600.0;
    let g = seakeep::models::G;
    let mut checked = 0;
    for ((t, m), p) in time.iter().zip(&mid).zip(&probe) {
        // direct superposition along the path x_s(t) = x_0 + V cos μ t, cos μ = −1
        let xs = 200.0 - v * t;
        let (mut at_ship, mut at_probe) = (0.0, 0.0);
        for (j, a, ph) in parts {
            let w = 2.0 * PI * j as f64 / 2048.0;
            let k = w * w / g;
            at_ship += a * (w * t - k * xs + ph).cos();
            at_probe += a * (w * t + ph).cos();
        }
        assert!(
            (m - at_ship).abs() < 1e-9,
            "t {t}: midship {m} vs {at_ship}"
        );
        assert!(
            (p - at_probe).abs() < 1e-9,
            "t {t}: probe {p} vs {at_probe}"
        );
        checked += 1;
    }
    assert!(checked > 3000, "{checked}");
}

#[test]
fn the_waves_csv_equals_the_waves_sheet() {
    let rec = record(&[(160, 1.0, 0.5), (190, 1.4, 0.0)]);
    let mut sheet = one_condition(12.0, 60.0, 1.0, 10.0, "irregular");
    with_waves(&mut sheet, &rec);
    let a = run_json(&sheet);
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("waves.csv");
    let text: String = std::iter::once("time_s,eta_m".to_string())
        .chain(rec.iter().map(|(t, e)| format!("{t},{e}")))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&csv, text).expect("csv");
    let wb = dir.path().join("case.xlsx");
    save(&one_condition(12.0, 60.0, 1.0, 10.0, "irregular"), &wb);
    let json = dir.path().join("r.json");
    let o = format!("{}/", dir.path().display());
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "--waves",
        csv.to_str().expect("utf8"),
        "-o",
        &o,
        "--json",
        json.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let b: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    assert_eq!(a["results"], b["results"]);
    assert_eq!(a["tables"], b["tables"]);
}

#[test]
fn a_bad_wave_train_is_refused_at_its_place() {
    // a step that is not uniform, at its row
    let mut rec = record(&[(180, 1.0, 0.0)]);
    rec[100].0 += 0.1;
    let mut s = one_condition(0.0, 90.0, 1.0, 10.0, "irregular");
    with_waves(&mut s, &rec);
    let row = key_row(&s, "Waves", "time_s") + 1 + 100 + 1;
    run_bad(
        &s,
        &[&format!("Waves!A{row}: the time step must be uniform")],
    );
    // text as an elevation
    let mut s = one_condition(0.0, 90.0, 1.0, 10.0, "irregular");
    with_waves(&mut s, &record(&[(180, 1.0, 0.0)]));
    let row = key_row(&s, "Waves", "time_s") + 1 + 7;
    put(&mut s, "Waves", row, 1, Out::Text("high".into()));
    run_bad(&s, &[&format!("Waves!B{}", row + 1)]);
    // shorter than two peak periods (and than the ramp)
    let mut s = one_condition(0.0, 90.0, 1.0, 10.0, "irregular");
    let short: Vec<(f64, f64)> = (0..30)
        .map(|i| (i as f64 * 0.5, (2.0 * PI * i as f64 * 0.5 / 15.0).cos()))
        .collect();
    with_waves(&mut s, &short);
    run_bad(
        &s,
        &["Waves: the wave train lasts 15.0 s, less than two peak periods"],
    );
}

/// Writes a measured roll series on the `Measured roll` sheet below its header.
fn with_measured(s: &mut [SheetOut], series: &[(f64, f64)]) {
    let header = key_row(s, "Measured roll", "time_s");
    for (i, (t, r)) in series.iter().enumerate() {
        put(
            s,
            "Measured roll",
            header + 1 + i as u32,
            0,
            Out::Number(*t),
        );
        put(
            s,
            "Measured roll",
            header + 1 + i as u32,
            1,
            Out::Number(*r),
        );
    }
}

#[test]
fn a_simulated_roll_fed_back_as_measured_is_matched_and_a_delay_is_found() {
    let parts = [(150, 1.2, 0.3), (180, 1.5, -1.1), (210, 0.9, 2.0)];
    let base = || {
        let mut s = one_condition(5.0, 60.0, 1.0, 10.0, "irregular");
        with_waves(&mut s, &record(&parts));
        s
    };
    let first = run_json(&base());
    assert!(first["results"]["roll_correlation"].is_null());
    let (t, roll) = (
        column(&first, "time_series", "time_s"),
        column(&first, "time_series", "roll_deg"),
    );
    let series: Vec<(f64, f64)> = t.iter().copied().zip(roll.iter().copied()).collect();
    // fed back: the second run starts from its roll and rate at t = 0 without a ramp
    let mut s = base();
    with_measured(&mut s, &series);
    let again = run_json(&s);
    let r = &again["results"];
    assert!(r["roll_correlation"].as_f64().unwrap_or(0.0) > 0.999, "{r}");
    assert_eq!(r["roll_lag_s"].as_f64(), Some(0.0), "{r}");
    assert!(
        r["roll_rms_difference_deg"].as_f64().unwrap_or(1.0) < 0.05 * 8.0,
        "{r}"
    );
    assert_eq!(
        column(&again, "time_series", "roll_measured_deg")[100],
        series[100].1
    );
    // it started from the measured roll and rate (from the first two samples)
    let (r0, v0) = (
        column(&again, "time_series", "roll_deg")[0],
        column(&again, "time_series", "roll_rate_deg_s")[0],
    );
    let rate = (series[1].1 - series[0].1) / (series[1].0 - series[0].0);
    assert!(
        (r0 - series[0].1).abs() < 1e-12 && (v0 - rate).abs() < 1e-9,
        "{r0} {v0} {rate}"
    );
    // the same series measured 2 s later: the simulation is 2 s early (lag −2 s)
    let late: Vec<(f64, f64)> = series.iter().map(|(t, r)| (t + 2.0, *r)).collect();
    let mut s = base();
    with_measured(&mut s, &late);
    let shifted = run_json(&s);
    assert_eq!(
        shifted["results"]["roll_lag_s"].as_f64(),
        Some(-2.0),
        "{}",
        shifted["results"]
    );
    // a measured series without a wave train
    let mut s = one_condition(5.0, 60.0, 1.0, 10.0, "irregular");
    with_measured(&mut s, &series[..10]);
    run_bad(
        &s,
        &["Measured roll: a measured roll series needs the wave train"],
    );
}

// --- tailored sequences: a design crest at midship (docs/models/wave_train.md §5) ---

/// One irregular condition (beam seas at 10 kn unless given) with a design crest α at t_0,
/// `n` realisations, 240 s after the ramp, every step in the time series.
fn tailored(heading: f64, alpha: f64, t0: Option<f64>, n: f64) -> Vec<SheetOut> {
    let mut s = one_condition(10.0, heading, 5.5, 11.7, "irregular");
    let rows = list_rows(&s, "Conditions", "speed_kn");
    put(&mut s, "Conditions", rows[0], 4, Out::Number(n));
    put(&mut s, "Conditions", rows[0], 6, Out::Number(alpha));
    if let Some(t0) = t0 {
        put(&mut s, "Conditions", rows[0], 7, Out::Number(t0));
    }
    set_param(&mut s, SHEET, "duration_s", Out::Number(240.0));
    set_param(&mut s, SHEET, "series_every", Out::Number(1.0));
    set_param(&mut s, SHEET, "ship_start_x_m", Out::Number(-150.0));
    set_param(&mut s, SHEET, "probe_x_m", Out::Number(40.0));
    s
}

/// The value of a time-series column at the sample nearest t.
fn at_time(doc: &J, name: &str, t: f64) -> f64 {
    let time = column(doc, "time_series", "time_s");
    let i = (0..time.len())
        .min_by(|a, b| (time[*a] - t).abs().total_cmp(&(time[*b] - t).abs()))
        .expect("samples");
    column(doc, "time_series", name)[i]
}

#[test]
fn a_design_crest_stands_at_midship_and_its_wave_maker_train_puts_it_there_again() {
    let (alpha, t0) = (4.5, 150.0);
    // bow-quartering seas at 10 kn: the ship moves through the sequence
    let s = tailored(135.0, alpha, Some(t0), 3.0);
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("tailored.xlsx");
    save(&s, &wb);
    let (json, csv) = (dir.path().join("t.json"), dir.path().join("maker.csv"));
    let o = format!("{}/", dir.path().display());
    let path = |p: &std::path::Path| p.to_str().expect("utf8").to_string();
    let (code, _, err) = run(&[
        "run",
        &path(&wb),
        "-o",
        &o,
        "--json",
        &path(&json),
        "--waves-out",
        &path(&csv),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: J =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    // the crest at its time: η(t0) = α, η̇(t0) = 0 (a maximum between its neighbours)
    let time = column(&doc, "time_series", "time_s");
    let eta = column(&doc, "time_series", "eta_mid_m");
    let i = time
        .iter()
        .position(|t| (t - t0).abs() < 1e-6)
        .expect("t0 sampled");
    assert!((eta[i] - alpha).abs() < 1e-9, "η(t0) = {}", eta[i]);
    let dt = time[1] - time[0];
    let slope = (eta[i + 1] - eta[i - 1]) / (2.0 * dt);
    let curvature = (eta[i + 1] - 2.0 * eta[i] + eta[i - 1]) / (dt * dt);
    assert!(
        slope.abs() < 1e-3 * curvature.abs(),
        "η̇(t0) ≈ {slope}, η̈ ≈ {curvature}"
    );
    assert_eq!(
        column(&doc, "maxima", "realisation").len(),
        3,
        "every realisation tailored"
    );
    let log = doc["log"].to_string();
    assert!(
        log.contains("condition 1: a tailored sequence, the crest 4.5 m"),
        "{log}"
    );
    // the wave-maker train: one sample per step over T_s = t_r + D_s, as the table
    let text = std::fs::read_to_string(&csv).expect("csv");
    assert!(text.starts_with("time_s,eta_m\n"), "{}", &text[..40]);
    let samples = text.lines().count() - 1;
    let ramp = (3.0f64 * 11.7).max(60.0);
    assert_eq!(samples, ((ramp + 240.0) / dt).round() as usize);
    assert_eq!(rows(&doc, "wave_maker_train").len(), samples);
    // read back with --waves (omega_max_rad_s above the sequence's top, as the Log gives it):
    // the crest α at midship at t0 again
    let top: f64 = log
        .split("omega_max_rad_s ≥ ")
        .nth(1)
        .and_then(|r| r.split(')').next())
        .and_then(|x| x.parse().ok())
        .expect("the Log gives the top frequency");
    let mut back = one_condition(10.0, 135.0, 5.5, 11.7, "irregular");
    set_param(&mut back, SHEET, "series_every", Out::Number(1.0));
    set_param(&mut back, SHEET, "ship_start_x_m", Out::Number(-150.0));
    set_param(&mut back, SHEET, "probe_x_m", Out::Number(40.0));
    set_param(&mut back, SHEET, "omega_max_rad_s", Out::Number(top));
    let wb2 = dir.path().join("back.xlsx");
    save(&back, &wb2);
    let json2 = dir.path().join("b.json");
    let (code, _, err) = run(&[
        "check",
        &path(&wb2),
        "--waves",
        &path(&csv),
        "--json",
        &path(&json2),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let b: J =
        serde_json::from_str(&std::fs::read_to_string(&json2).expect("json")).expect("parses");
    let again = at_time(&b, "eta_mid_m", t0);
    assert!((again - alpha).abs() < 1e-6, "read back: η(t0) = {again}");
    // and the ship rolls in it as in the tailored run (the same components, the same ramp)
    let (r1, r2) = (
        at_time(&doc, "roll_deg", 200.0),
        at_time(&b, "roll_deg", 200.0),
    );
    assert!(
        (r1 - r2).abs() < 1e-6 * r1.abs().max(1.0),
        "roll {r1} vs {r2}"
    );
}

#[test]
fn bad_design_crests_and_a_probe_outside_the_basin_are_located() {
    let s = tailored(90.0, 3.0, Some(20.0), 1.0);
    let row = list_rows(&s, "Conditions", "speed_kn")[0] + 1;
    run_bad(
        &s,
        &[&format!(
            "Conditions!H{row}: the design crest's time 20 s lies outside the run after the ramp"
        )],
    );
    // a time without a crest, a crest on a regular wave
    let mut s = tailored(90.0, 3.0, Some(100.0), 1.0);
    let r0 = row - 1;
    put(&mut s, "Conditions", r0, 6, Out::Blank);
    run_bad(
        &s,
        &[&format!(
            "Conditions!H{row}: design_time_s needs design_crest_m"
        )],
    );
    let mut s = tailored(90.0, 3.0, Some(100.0), 1.0);
    put(&mut s, "Conditions", r0, 5, Out::Text("regular".into()));
    run_bad(
        &s,
        &[&format!(
            "Conditions!G{row}: a design crest is embedded in an irregular seaway"
        )],
    );
    // the probe beyond the basin
    let mut s = tailored(90.0, 3.0, Some(100.0), 1.0);
    set_param(&mut s, SHEET, "basin_length_m", Out::Number(30.0));
    let probe = key_row(&s, SHEET, "probe_x_m") + 1;
    run_bad(
        &s,
        &[&format!(
            "{SHEET}!C{probe}: the probe at 40 m lies outside the basin [0, 30] m"
        )],
    );
    // a crest above the breaking limit is warned at its cell, and run; the ship leaving the
    // basin too
    let mut s = tailored(180.0, 30.0, None, 1.0);
    set_param(&mut s, SHEET, "basin_length_m", Out::Number(400.0));
    let doc = run_json(&s);
    let warnings = doc["warnings"].to_string();
    assert!(
        warnings.contains(&format!(
            "Conditions!G{row}: the design crest 30 m is above the breaking limit"
        )),
        "{warnings}"
    );
    assert!(
        warnings.contains("leaves the basin [0, 400] m"),
        "{warnings}"
    );
    // blank design_time_s: the middle of the run after the ramp
    let log = doc["log"].to_string();
    let ramp = (3.0f64 * 11.7).max(60.0);
    assert!(log.contains(&format!("at t = {} s", ramp + 120.0)), "{log}");
}

#[test]
fn waves_out_without_a_tailored_series_writes_nothing() {
    let s = one_condition(10.0, 90.0, 5.5, 11.7, "irregular");
    let dir = tempfile::tempdir().expect("tmp");
    let wb = dir.path().join("plain.xlsx");
    save(&s, &wb);
    let csv = dir.path().join("maker.csv");
    let o = format!("{}/out/", dir.path().display());
    let (code, _, err) = run(&[
        "run",
        wb.to_str().expect("utf8"),
        "-o",
        &o,
        "--waves-out",
        csv.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--waves-out") && err.contains("made no tailored sequence"),
        "{err}"
    );
    assert!(!csv.exists() && !dir.path().join("out").exists());
}

#[test]
fn the_deterministic_examples_train_is_the_tailored_examples_wave_maker_train() {
    // workbooks/roll_simulation_deterministic.xlsx was made from roll_simulation_tailored.xlsx
    // (examples/make_workbooks.rs): its Waves sheet is the tailored run's --waves-out train
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("maker.csv");
    let tailored = root().join("workbooks/roll_simulation_tailored.xlsx");
    let json = dir.path().join("t.json");
    let o = format!("{}/", dir.path().display());
    let (code, _, err) = run(&[
        "run",
        tailored.to_str().expect("utf8"),
        "-o",
        &o,
        "--json",
        json.to_str().expect("utf8"),
        "--waves-out",
        csv.to_str().expect("utf8"),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    // the crest of the documentation: 5.5 m at midship at t = 400 s
    let t: J =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    assert!((at_time(&t, "eta_mid_m", 400.0) - 5.5).abs() < 1e-9);
    let made: Vec<(f64, f64)> = std::fs::read_to_string(&csv)
        .expect("csv")
        .lines()
        .skip(1)
        .map(|l| {
            let (t, e) = l.split_once(',').expect("two fields");
            (t.parse().expect("time"), e.parse().expect("eta"))
        })
        .collect();
    let doc = document_of(
        &root().join("workbooks/roll_simulation_deterministic.xlsx"),
        &[],
    );
    let committed: Vec<(f64, f64)> = doc["inputs"]["sheets"]["Waves"]["rows"]
        .as_array()
        .expect("Waves rows")
        .iter()
        .map(|r| {
            (
                r["time_s"].as_f64().expect("t"),
                r["eta_m"].as_f64().expect("eta"),
            )
        })
        .collect();
    assert_eq!(made.len(), 6600);
    assert_eq!(made.len(), committed.len());
    for ((t, e), (tc, ec)) in made.iter().zip(&committed) {
        assert!(
            (t - tc).abs() < 1e-12 && (e - ec).abs() < 1e-12,
            "{t} {e} vs {tc} {ec}"
        );
    }
}

#[test]
fn in_finite_depth_the_ship_meets_the_train_with_the_finite_depth_wave_numbers() {
    // the moving-ship case in 25 m of water: k from ω² = g k tanh(k h), longer waves than in
    // deep water at the same ω
    let parts = [(150, 1.2, 0.3), (180, 1.5, -1.1), (210, 0.9, 2.0)];
    let depth = 25.0;
    let mut s = one_condition(10.0, 180.0, 1.0, 10.0, "irregular");
    set_param(&mut s, SHEET, "ship_start_x_m", Out::Number(200.0));
    set_param(&mut s, SHEET, "water_depth_m", Out::Number(depth));
    with_waves(&mut s, &record(&parts));
    let doc = run_json(&s);
    let time = column(&doc, "time_series", "time_s");
    let mid = column(&doc, "time_series", "eta_mid_m");
    let v = 10.0 * 1852.0 / 3600.0;
    let g = seakeep::models::G;
    let (mut checked, mut deep_differs) = (0, false);
    for (t, m) in time.iter().zip(&mid) {
        let xs = 200.0 - v * t;
        let (mut finite, mut deep) = (0.0, 0.0);
        for (j, a, ph) in parts {
            let w = 2.0 * PI * j as f64 / 2048.0;
            // the dispersion relation by bisection, independent of the model's Newton
            let (mut lo, mut hi) = (w * w / g, w / (g * depth).sqrt() * 2.0);
            for _ in 0..200 {
                let k = 0.5 * (lo + hi);
                if g * k * (k * depth).tanh() > w * w {
                    hi = k;
                } else {
                    lo = k;
                }
            }
            let k = 0.5 * (lo + hi);
            finite += a * (w * t - k * xs + ph).cos();
            deep += a * (w * t - w * w / g * xs + ph).cos();
        }
        assert!((m - finite).abs() < 1e-9, "t {t}: midship {m} vs {finite}");
        deep_differs |= (m - deep).abs() > 0.1;
        checked += 1;
    }
    assert!(checked > 3000 && deep_differs, "{checked}");
}

#[test]
fn in_finite_depth_the_slope_moment_grows_with_the_wave_slope() {
    // one regular component in beam seas at rest, midship at the probe: the moment in 20 m of
    // water is the deep-water moment times k g/ω², the ratio of the wave slopes
    let rec = record(&[(180, 1.0, 0.4)]);
    let run_in = |depth: Option<f64>| {
        let mut s = one_condition(0.0, 90.0, 1.0, 10.0, "irregular");
        if let Some(h) = depth {
            set_param(&mut s, SHEET, "water_depth_m", Out::Number(h));
        }
        with_waves(&mut s, &rec);
        column(&run_json(&s), "time_series", "moment_mnm")
    };
    let (deep, finite) = (run_in(None), run_in(Some(20.0)));
    let w = 2.0 * PI * 180.0 / 2048.0;
    let g = seakeep::models::G;
    let k = seakeep::models::wave_train::wavenumber(w, Some(20.0)).expect("k");
    // the dispersion residual: an independent check of k
    assert!((g * k * (k * 20.0).tanh() - w * w).abs() < 1e-12);
    let ratio = k * g / (w * w);
    assert!(ratio > 1.05, "a depth that matters: {ratio}");
    let size = deep.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut checked = 0;
    for (d, f) in deep.iter().zip(&finite) {
        if d.abs() > 0.5 * size {
            assert!((f / d - ratio).abs() < 1e-9, "{f} / {d} vs {ratio}");
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

// --- the loose ends of the independent check ---

/// The GZ curve's crest and trough columns set to the calm one: GZ does not vary in waves.
fn without_gz_variation(s: &mut [SheetOut]) {
    let gz = list_rows(s, "GZ curve", "heel_deg");
    for (i, r) in gz.iter().enumerate() {
        let calm = seakeep::kinds::common::simulator::template_gz()[i][1];
        put(s, "GZ curve", *r, 2, Out::Number(calm));
        put(s, "GZ curve", *r, 3, Out::Number(calm));
    }
}

#[test]
fn a_lightly_damped_ship_is_ramped_until_its_start_up_transient_has_died() {
    // the least added damping (0.01): ζ_r about 0.016 with the closed form's hydrodynamic
    // part, and 3/(ζ_r ω_N) some 350 s against the 60 s of 3 T_N or the minimum
    let mut s = one_condition(0.0, 90.0, 1.0, 9.0, "regular");
    set_param(&mut s, SHEET, "roll_added_damping_off", Out::Number(0.01));
    set_param(&mut s, SHEET, "initial_roll_deg", Out::Number(0.0));
    set_param(&mut s, SHEET, "duration_s", Out::Number(600.0));
    without_gz_variation(&mut s);
    let doc = run_json(&s);
    let zeta = doc["results"]["roll_damping_ratio"].as_f64().expect("ζ");
    assert!(zeta < 0.02, "{zeta}");
    // after the ramp the roll is the steady forced response: its peak is √2 × its RMS (a
    // free oscillation left over from the start would beat with it and raise the peak)
    let (max, rms) = (
        column(&doc, "maxima", "roll_max_deg")[0],
        column(&doc, "maxima", "roll_rms_deg")[0],
    );
    assert!(rms > 0.5, "{rms}");
    assert!(
        (max / (rms * 2f64.sqrt()) - 1.0).abs() < 0.01,
        "peak {max} vs √2 RMS {}",
        rms * 2f64.sqrt()
    );
    assert!(
        doc["log"].to_string().contains("set by 3/(ζ_r ω_N)"),
        "{}",
        doc["log"]
    );
    // eta_mid_m is the wave met, not the ramped excitation: the full H/2 from the start
    let (t, eta) = (
        column(&doc, "time_series", "time_s"),
        column(&doc, "time_series", "eta_mid_m"),
    );
    let early = t
        .iter()
        .zip(&eta)
        .filter(|(t, _)| **t <= 9.0)
        .fold(0.0f64, |m, (_, e)| m.max(e.abs()));
    assert!(early > 0.95 * 0.5, "{early}");
}

#[test]
fn a_deterministic_run_needs_neither_hs_nor_the_period_in_its_conditions_row() {
    let t = 2048.0 / 180.0;
    let mut given = one_condition(0.0, 90.0, 4.0, t, "irregular");
    with_waves(&mut given, &record(&[(180, 2.0, 0.0)]));
    let mut blank = given.clone();
    let row = list_rows(&blank, "Conditions", "speed_kn")[0];
    put(&mut blank, "Conditions", row, 2, Out::Blank);
    put(&mut blank, "Conditions", row, 3, Out::Blank);
    let (a, b) = (run_json(&given), run_json(&blank));
    assert_eq!(a["tables"]["maxima"], b["tables"]["maxima"]);
    assert_eq!(
        a["tables"]["condition_results"],
        b["tables"]["condition_results"]
    );
    // without a train both stay required
    let mut s = one_condition(0.0, 90.0, 4.0, t, "irregular");
    let row = list_rows(&s, "Conditions", "speed_kn")[0];
    put(&mut s, "Conditions", row, 2, Out::Blank);
    run_bad(&s, &["Conditions!C", "'hs_m' needs a number"]);
}

#[test]
fn a_finite_depth_train_averages_the_slope_at_its_own_wave_number() {
    // one small cosine (T = 11.38 s) at μ = 120°, V = 0: the roll is linear in the moment, and
    // ω_e = ω in both waters, so the roll ratio is the moment ratio
    //   k_h sinc(k_h cos μ L/2) / (k_0 sinc(k_0 cos μ L/2)) = 1.1566 at h = 25 m
    // (the slope ratio k_h/k_0 alone would give 1.3037)
    let t = 2048.0 / 180.0;
    let case = |depth: Option<f64>| {
        let mut s = one_condition(0.0, 120.0, 0.5, t, "irregular");
        with_waves(&mut s, &record(&[(180, 0.25, 0.0)]));
        set_param(&mut s, SHEET, "initial_roll_deg", Out::Number(0.0));
        without_gz_variation(&mut s);
        if let Some(h) = depth {
            set_param(&mut s, SHEET, "water_depth_m", Out::Number(h));
        }
        run_json(&s)
    };
    let rms = |d: &J| column(d, "maxima", "roll_rms_deg")[0];
    let (deep, shallow) = (case(None), case(Some(25.0)));
    // the ratio by hand
    let (g, l) = (seakeep::models::G, 124.5);
    let w = 2.0 * PI / t;
    let k0 = w * w / g;
    let mut k = k0;
    for _ in 0..200 {
        k = w * w / (g * (k * 25.0).tanh());
    }
    let sinc = |k: f64| {
        let u = k * -0.5 * l / 2.0;
        u.sin() / u
    };
    let want = k * sinc(k) / (k0 * sinc(k0));
    let got = rms(&shallow) / rms(&deep);
    assert!((got / want - 1.0).abs() < 0.01, "{got} vs {want}");
}

#[test]
fn a_measured_series_shorter_than_the_train_is_compared_where_it_exists() {
    let parts = [(150, 1.2, 0.3), (180, 1.5, -1.1), (210, 0.9, 2.0)];
    let base = || {
        let mut s = one_condition(5.0, 60.0, 1.0, 10.0, "irregular");
        with_waves(&mut s, &record(&parts));
        s
    };
    let first = run_json(&base());
    let (t, roll) = (
        column(&first, "time_series", "time_s"),
        column(&first, "time_series", "roll_deg"),
    );
    // the first 600 s only
    let series: Vec<(f64, f64)> = t
        .iter()
        .copied()
        .zip(roll.iter().copied())
        .filter(|(t, _)| *t <= 600.0)
        .collect();
    let mut s = base();
    with_measured(&mut s, &series);
    let doc = run_json(&s);
    let r = &doc["results"];
    // compared from t_r = 60 s to 600 s: 540 s, not the 2048 s of the run
    let window = r["roll_compared_s"].as_f64().expect("window");
    assert!((window - 540.0).abs() <= 0.5, "{r}");
    assert!(r["roll_correlation"].as_f64().unwrap_or(0.0) > 0.999, "{r}");
    let log = doc["log"].to_string();
    assert!(log.contains("540.0 s of the"), "{log}");
    // the measured column is blank where nothing was measured, not held at its last value
    let measured = column(&doc, "time_series", "roll_measured_deg");
    let after = t
        .iter()
        .zip(&measured)
        .filter(|(t, _)| **t > 600.5)
        .collect::<Vec<_>>();
    assert!(!after.is_empty() && after.iter().all(|(_, m)| m.is_nan()));
}

#[test]
fn a_deterministic_run_beside_a_measured_roll_shows_the_comparison_on_its_summary() {
    let summary = |name: &str| summary_texts(&root().join("workbooks").join(name)).0;
    let labels = [
        "correlation of the simulated with the measured roll (Pearson, validity window)",
        "RMS of simulated minus measured roll (validity window)",
        "shift of the simulated roll that best matches the measured (positive = later)",
    ];
    let with = summary("roll_simulation_deterministic.xlsx");
    for l in labels {
        assert!(with.iter().any(|t| t == l), "the Summary lacks '{l}'");
    }
    let without = summary("roll_simulation_frigate.xlsx");
    assert!(!without.iter().any(|t| t == labels[0]));
}
