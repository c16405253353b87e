//! The long-term VBM kind through the binary: a single sea state against the short-term
//! kind, weather routing, whipping, years, table identities, and the profile rejections.

mod common;

use common::*;
use seakeep::workbook::write::{CellOut, Fill, Out, SheetOut};

const LT: &str = "Long term VBM";
const OP: &str = "Operational profile";
const SC: &str = "Scatter diag.";

/// The template with a one-cell scatter (Hs 2.5 m, Tz 6.5 s) and a one-row profile
/// (`speed_kn`, heading 150°).
fn single(speed: f64) -> Vec<SheetOut> {
    let mut s = template("long-term-vbm");
    let corner = corner_row(&s, SC);
    let sc = s.iter_mut().find(|x| x.name == SC).expect("scatter");
    sc.cells.retain(|(r, _, _)| *r < corner);
    sc.put(corner, 0, CellOut::new("Hs \\ Tz", Fill::Guidance));
    sc.put(corner, 1, CellOut::new(6.5, Fill::Guidance));
    sc.put(corner + 1, 0, CellOut::new(2.5, Fill::Guidance));
    sc.put(corner + 1, 1, CellOut::new(1.0, Fill::Input));
    let rows = list_rows(&s, OP, "hs_from_m");
    let op = s.iter_mut().find(|x| x.name == OP).expect("profile");
    op.cells.retain(|(r, _, _)| !rows[1..].contains(r));
    for (c, v) in [0.0, 17.0, speed, 150.0, 1.0].iter().enumerate() {
        op.cells
            .retain(|(r, cc, _)| !(*r == rows[0] && *cc == c as u16));
        op.put(rows[0], c as u16, CellOut::new(*v, Fill::Input));
    }
    set_param(&mut s, LT, "whipping_peak_fraction", Out::Number(0.0));
    set_param(&mut s, LT, "check_hs_m", Out::Number(2.5));
    set_param(&mut s, LT, "check_tz_s", Out::Number(6.5));
    set_param(&mut s, LT, "check_speed_kn", Out::Number(speed));
    s
}

fn r(doc: &serde_json::Value, k: &str) -> f64 {
    doc["results"][k]
        .as_f64()
        .unwrap_or_else(|| panic!("{k}: {}", doc["results"][k]))
}

#[test]
fn single_sea_state_reproduces_the_short_term_sigma_and_hand_values() {
    let doc = run_json(&single(16.0));
    // the same condition in the short-term kind (S175 particulars in the short-term template)
    let mut st = template("short-term");
    for (k, v) in [
        ("lpp_m", 175.0),
        ("breadth_m", 25.4),
        ("draught_m", 9.5),
        ("block_coefficient", 0.572),
        ("speed_kn", 16.0),
        ("heading_deg", 150.0),
        ("hs_m", 2.5),
        ("tz_s", 6.5),
        ("kg_m", 9.5),
        ("gm_m", 1.0),
    ] {
        set_param(&mut st, "Short_term_stat", k, Out::Number(v));
    }
    set_param(
        &mut st,
        "Short_term_stat",
        "waterplane_coefficient",
        Out::Number(0.715),
    );
    let sdoc = run_json(&st);
    let sigma_st = r(&sdoc, "vbm_rms_mnm");
    // the check sea state is exactly the short-term σ (both within the 0.1 % grid test)
    let check = &doc["tables"]["check_sea_state"]["rows"];
    let row = check
        .as_array()
        .expect("rows")
        .iter()
        .find(|x| x[0] == 150.0)
        .expect("150°");
    let sigma = row[1].as_f64().expect("σ");
    assert!(
        (sigma / sigma_st - 1.0).abs() < 2e-3,
        "{sigma} vs {sigma_st}"
    );
    // Q(M) = exp(−M²/2σ²) for one condition; P_max = 1 − exp(−N Q)
    let peak = r(&doc, "rule_hog_mnm");
    let q = (-peak * peak / (2.0 * sigma * sigma)).exp();
    assert!((r(&doc, "q_individual_at_peak") / q - 1.0).abs() < 1e-9);
    let n = r(&doc, "n_peaks");
    let tz_r = row[2].as_f64().expect("tz");
    assert!((n / (20.0 * 365.25 * 86400.0 / tz_r) - 1.0).abs() < 1e-9);
    assert!((r(&doc, "p_max_at_peak") - (1.0 - (-n * q).exp())).abs() < 1e-12);
    assert!(
        (r(&doc, "vbm_most_probable_max_mnm") / (sigma * (2.0 * n.ln()).sqrt()) - 1.0).abs() < 1e-9
    );
    // no whipping: the same maximum
    assert!((r(&doc, "vbm_whipping_mnm") - r(&doc, "vbm_most_probable_max_mnm")).abs() < 1e-9);
    // per-Tz and per-cell shares sum to 1
    let by_tz: f64 = doc["tables"]["exceedance_by_tz"]["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|x| x[1].as_f64().expect("share"))
        .sum();
    assert!((by_tz - 1.0).abs() < 1e-12);
}

#[test]
fn weather_routing_scales_every_linear_moment_and_years_move_the_maximum() {
    let base = run_json(&template("long-term-vbm"));
    let mut s = template("long-term-vbm");
    set_param(&mut s, LT, "weather_routing_factor", Out::Number(0.8));
    let routed = run_json(&s);
    for k in [
        "vbm_most_probable_max_mnm",
        "vbm_1e8_mnm",
        "weibull_scale_mnm",
        "vbm_sag_mnm",
        "vbm_hog_mnm",
        "vbm_whipping_mnm",
    ] {
        assert!((r(&routed, k) / r(&base, k) - 0.8).abs() < 1e-9, "{k}");
    }
    assert_eq!(
        r(&routed, "check_sigma_head_mnm"),
        r(&base, "check_sigma_head_mnm"),
        "the check sea state has no routing"
    );
    assert!((r(&routed, "weibull_shape") / r(&base, "weibull_shape") - 1.0).abs() < 1e-9);
    // doubling the years: Q at the new maximum is half the Q at the old one (N Q = 1)
    let mut s = template("long-term-vbm");
    set_param(&mut s, LT, "operational_years", Out::Number(40.0));
    let long = run_json(&s);
    assert!(r(&long, "vbm_most_probable_max_mnm") > r(&base, "vbm_most_probable_max_mnm"));
    assert!((r(&long, "n_peaks") / r(&base, "n_peaks") - 2.0).abs() < 1e-12);
    // the exceedance table: Q(0) = 1, decreasing
    let rows = base["tables"]["exceedance"]["rows"]
        .as_array()
        .expect("rows")
        .clone();
    assert_eq!(rows.len(), 151);
    assert!((rows[0][1].as_f64().expect("q") - 1.0).abs() < 1e-15);
    for w in rows.windows(2) {
        assert!(w[1][1].as_f64().expect("q") <= w[0][1].as_f64().expect("q"));
    }
}

#[test]
fn band_not_summing_to_one_is_normalised_with_a_warning() {
    let mut s = single(10.0);
    let rows = list_rows(&s, OP, "hs_from_m");
    put(&mut s, OP, rows[0], 4, Out::Number(0.5));
    let doc = run_json(&s);
    let w = doc["warnings"].as_array().expect("w");
    assert!(
        w.iter()
            .any(|x| x.as_str().is_some_and(|t| t
                .contains("Operational profile: the band 0–17 m summed to 0.5; normalised to 1"))),
        "{w:?}"
    );
}

#[test]
fn profile_rejections() {
    // overlapping bands
    let mut s = template("long-term-vbm");
    let rows = list_rows(&s, OP, "hs_from_m");
    put(&mut s, OP, rows[25], 0, Out::Number(3.0));
    run_bad(&s, &["Operational profile!A", "overlaps the band"]);
    // a gap: the 8–17 m band becomes 9–17 m, leaving Hs 8.5 uncovered
    let mut s = template("long-term-vbm");
    for r in &rows[40..] {
        put(&mut s, OP, *r, 0, Out::Number(9.0));
    }
    run_bad(&s, &["no band covers the scatter rows Hs = 8.5 m"]);
    // negative probability
    let mut s = template("long-term-vbm");
    put(&mut s, OP, rows[3], 4, Out::Number(-0.1));
    run_bad(
        &s,
        &[&format!(
            "Operational profile!E{}: a probability must be ≥ 0, found -0.1",
            rows[3] + 1
        )],
    );
    // bad parameter
    let mut s = template("long-term-vbm");
    set_param(&mut s, LT, "weather_routing_factor", Out::Number(1.5));
    run_bad(&s, &["'weather_routing_factor' must be a number in (0, 1]"]);
    // below 90 m the reference moment is required
    let mut s = template("long-term-vbm");
    set_param(&mut s, LT, "lpp_m", Out::Number(60.0));
    run_bad(&s, &["peak_vbm_mnm is required"]);
}
