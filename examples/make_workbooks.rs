//! Writes the worked-example workbooks under `workbooks/` from the kinds' templates plus each
//! example's own additions (plugin formulas, variants, synthetic samples). Run once, review the
//! results and the golden files, commit:
//!
//! ```text
//! cargo run --release --example make_workbooks
//! ```

use seakeep::kinds::by_name;
use seakeep::kinds::capsize_risk::{fill_samples, synthetic_samples, synthetic_truth};
use seakeep::workbook::write::{save, CellOut, Fill, Out, SheetOut};
use std::path::Path;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// Replaces the records below the header (the row whose column A reads `header`) of `sheet`.
fn rows_below(sheets: &mut [SheetOut], sheet: &str, header: &str, rows: &[Vec<Out>]) -> Res<()> {
    let s = sheets
        .iter_mut()
        .find(|s| s.name == sheet)
        .ok_or(format!("no sheet {sheet}"))?;
    let h = s
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(header.into()))
        .map(|(r, _, _)| *r)
        .ok_or(format!("no header {header} on {sheet}"))?;
    s.cells.retain(|(r, _, _)| *r <= h);
    for (i, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let cell = CellOut::new(v.clone(), Fill::Input);
            // the Expression column of the formula table is text
            let cell = if sheet == "Formulas" && c == 1 {
                cell.as_text()
            } else {
                cell
            };
            s.put(h + 1 + i as u32, c as u16, cell);
        }
    }
    Ok(())
}

fn texts(rows: &[[&str; 4]]) -> Vec<Vec<Out>> {
    rows.iter()
        .map(|r| r.iter().map(|t| Out::Text((*t).into())).collect())
        .collect()
}

fn write(name: &str, sheets: &[SheetOut]) -> Res<()> {
    save(Path::new(name), sheets)?;
    eprintln!("wrote {name}");
    Ok(())
}

fn main() -> Res<()> {
    // Short-term: the template (fast ferry, 38 kn, 150°, off-centre point) and plugin formulas.
    let mut sheets = by_name("short-term").ok_or("short-term")?.template();
    rows_below(
        &mut sheets,
        "Formulas",
        "Name",
        &texts(&[
            [
                "roll_margin_deg",
                "25.0 - roll_max_deg",
                "deg",
                "margin of the peak roll to a 25° limit",
            ],
            [
                "vbm_peak_factor",
                "vbm_max_mnm / vbm_rms_mnm",
                "—",
                "peak over RMS VBM, √(2 ln N)",
            ],
            [
                "comfort_ok",
                "msi_pct < 10 && acc_vertical_rms_g < 0.05",
                "—",
                "passenger comfort check",
            ],
            [
                "hsc_level1_ok",
                "acc_vertical_max_g <= 1.0 && acc_horizontal_max_g <= 0.2",
                "—",
                "HSC safety level 1 at the point",
            ],
            [
                "slams_per_minute",
                "slams_per_hour / 60",
                "1/min",
                "slam rate per minute",
            ],
        ]),
    )?;
    write("workbooks/short_term_fast_ferry.xlsx", &sheets)?;

    // Availability over the IACS North Atlantic scatter, 8 headings, HSC safety level 1, with a
    // length study, ±20 % GM and active stabilisation as variants.
    let mut sheets = by_name("availability").ok_or("availability")?.template();
    let variant = |v: &str, k: &str, x: Out| vec![Out::Text(v.into()), Out::Text(k.into()), x];
    rows_below(
        &mut sheets,
        "Variants",
        "variant",
        &[
            variant("half length", "lpp_m", Out::Number(44.0)),
            variant("GM +20 %", "gm_m", Out::Number(2.4)),
            variant("GM -20 %", "gm_m", Out::Number(1.6)),
            variant(
                "stabilised",
                "active_stabilisation",
                Out::Text("yes".into()),
            ),
        ],
    )?;
    write("workbooks/availability_fast_ferry.xlsx", &sheets)?;

    // Long-term VBM of the S175-like container ship, with the ratios to the rule moments.
    let mut sheets = by_name("long-term-vbm").ok_or("long-term-vbm")?.template();
    rows_below(
        &mut sheets,
        "Formulas",
        "Name",
        &texts(&[
            [
                "mp_over_rule_hog",
                "vbm_most_probable_max_mnm / rule_hog_mnm",
                "—",
                "most probable 20-year linear VBM ÷ IACS hogging moment",
            ],
            [
                "mp_over_rule_sag",
                "vbm_most_probable_max_mnm / rule_sag_mnm",
                "—",
                "most probable 20-year linear VBM ÷ IACS sagging moment",
            ],
            [
                "e8_over_rule_mean",
                "vbm_1e8_mnm / ((rule_hog_mnm + rule_sag_mnm) / 2)",
                "—",
                "1e-8 level ÷ mean rule moment",
            ],
        ]),
    )?;
    write("workbooks/long_term_vbm_s175.xlsx", &sheets)?;

    // Capsize risk of the frigate: 20 synthetic maxima per simulated condition from known
    // Gumbel parameters (seakeep::kinds::capsize_risk::synthetic_gumbel) at the highest Hs of
    // every Tp column, 3 speeds × 13 headings; lower Hs are scaled as in the study. Variants
    // compare the fit methods.
    let mut sheets = by_name("capsize-risk").ok_or("capsize-risk")?.template();
    rows_below(&mut sheets, "Samples", "speed_kn", &[])?;
    let samples = sheets
        .iter_mut()
        .find(|s| s.name == "Samples")
        .ok_or("no Samples sheet")?;
    fill_samples(samples, &synthetic_samples(20, 1996));
    rows_below(
        &mut sheets,
        "Variants",
        "variant",
        &[
            variant("maximum likelihood", "gumbel_fit", Out::Text("mle".into())),
            variant(
                "no bias correction",
                "bias_correction",
                Out::Text("no".into()),
            ),
        ],
    )?;
    write("workbooks/capsize_risk_frigate.xlsx", &sheets)?;
    eprintln!(
        "exact hourly risk of the synthetic frigate: {:.4e}",
        synthetic_truth()
    );
    Ok(())
}
