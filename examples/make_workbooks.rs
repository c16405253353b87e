//! Writes the worked-example workbooks under `workbooks/` from the kinds' templates plus
//! the example's own additions (plugin formulas). Run once, review, commit:
//!
//! ```text
//! cargo run --example make_workbooks
//! ```

use seakeep::kinds::by_name;
use seakeep::workbook::write::{save, CellOut, Fill, Out};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let kind = by_name("short-term").ok_or("short-term kind missing")?;
    let mut sheets = kind.template();
    let formulas = sheets
        .iter_mut()
        .find(|s| s.name == "Formulas")
        .ok_or("no Formulas sheet")?;
    // The header row of the formula table is the row holding "Name" in column A.
    let header = formulas
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == "Name".into())
        .map(|(r, _, _)| *r)
        .ok_or("no formula header")?;
    let rows = [
        (
            "roll_margin_deg",
            "25.0 - roll_max_deg",
            "deg",
            "margin of the peak roll to a 25° limit",
        ),
        (
            "vbm_peak_factor",
            "vbm_max_mnm / vbm_rms_mnm",
            "—",
            "peak over RMS VBM, √(2 ln N)",
        ),
        (
            "comfort_ok",
            "msi_pct < 10 && acc_vertical_rms_g < 0.05",
            "—",
            "passenger comfort check",
        ),
        (
            "hsc_level1_ok",
            "acc_vertical_max_g <= 1.0 && acc_horizontal_max_g <= 0.2",
            "—",
            "HSC safety level 1 at the point",
        ),
        (
            "slams_per_minute",
            "slams_per_hour / 60",
            "1/min",
            "slam rate per minute",
        ),
    ];
    formulas.cells.retain(|(r, _, _)| *r <= header);
    for (i, (n, e, u, d)) in rows.iter().enumerate() {
        let r = header + 1 + i as u32;
        formulas.put(r, 0, CellOut::new(*n, Fill::Input));
        formulas.put(r, 1, CellOut::new(*e, Fill::Input).as_text());
        formulas.put(r, 2, CellOut::new(*u, Fill::Input));
        formulas.put(r, 3, CellOut::new(*d, Fill::Input));
    }
    save(
        std::path::Path::new("workbooks/short_term_fast_ferry.xlsx"),
        &sheets,
    )?;
    eprintln!("wrote workbooks/short_term_fast_ferry.xlsx");

    // Availability of the fast ferry over the IACS North Atlantic scatter, 8 headings, HSC
    // safety level 1, with a length study, ±20 % GM and active stabilisation as variants.
    let kind = by_name("availability").ok_or("availability kind missing")?;
    let mut sheets = kind.template();
    let variants = sheets
        .iter_mut()
        .find(|s| s.name == "Variants")
        .ok_or("no Variants sheet")?;
    let header = variants
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == "variant".into())
        .map(|(r, _, _)| *r)
        .ok_or("no variants header")?;
    let rows: [(&str, &str, Out); 4] = [
        ("half length", "lpp_m", Out::Number(44.0)),
        ("GM +20 %", "gm_m", Out::Number(2.4)),
        ("GM -20 %", "gm_m", Out::Number(1.6)),
        (
            "stabilised",
            "active_stabilisation",
            Out::Text("yes".into()),
        ),
    ];
    for (i, (v, k, x)) in rows.into_iter().enumerate() {
        let r = header + 1 + i as u32;
        variants.put(r, 0, CellOut::new(v, Fill::Input));
        variants.put(r, 1, CellOut::new(k, Fill::Input));
        variants.put(r, 2, CellOut::new(x, Fill::Input));
    }
    save(
        std::path::Path::new("workbooks/availability_fast_ferry.xlsx"),
        &sheets,
    )?;
    eprintln!("wrote workbooks/availability_fast_ferry.xlsx");

    // Long-term VBM of the S175-like container ship: 20 years in the North Atlantic, the S@S
    // profile layout, with the ratios to the IACS rule moments as plugin formulas.
    let kind = by_name("long-term-vbm").ok_or("long-term-vbm kind missing")?;
    let mut sheets = kind.template();
    add_formulas(
        &mut sheets,
        &[
            (
                "mp_over_rule_hog",
                "vbm_most_probable_max_mnm / rule_hog_mnm",
                "—",
                "most probable 20-year linear VBM ÷ IACS hogging moment",
            ),
            (
                "mp_over_rule_sag",
                "vbm_most_probable_max_mnm / rule_sag_mnm",
                "—",
                "most probable 20-year linear VBM ÷ IACS sagging moment",
            ),
            (
                "e8_over_rule_mean",
                "vbm_1e8_mnm / ((rule_hog_mnm + rule_sag_mnm) / 2)",
                "—",
                "1e-8 level ÷ mean rule moment",
            ),
        ],
    )?;
    save(
        std::path::Path::new("workbooks/long_term_vbm_s175.xlsx"),
        &sheets,
    )?;
    eprintln!("wrote workbooks/long_term_vbm_s175.xlsx");

    // Capsize risk of the frigate: 20 synthetic maxima per simulated condition from known
    // Gumbel parameters (seakeep::kinds::capsize_risk::synthetic_gumbel), at the highest Hs
    // of every Tp column, for 3 speeds × 13 headings; lower Hs are scaled as in the study.
    let kind = by_name("capsize-risk").ok_or("capsize-risk kind missing")?;
    let mut sheets = kind.template();
    let samples = sheets
        .iter_mut()
        .find(|s| s.name == "Samples")
        .ok_or("no Samples sheet")?;
    let header = samples
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == "speed_kn".into())
        .map(|(r, _, _)| *r)
        .ok_or("no samples header")?;
    samples.cells.retain(|(r, _, _)| *r <= header);
    seakeep::kinds::capsize_risk::fill_samples(
        samples,
        &seakeep::kinds::capsize_risk::synthetic_samples(20, 1996),
    );
    let variants = sheets
        .iter_mut()
        .find(|s| s.name == "Variants")
        .ok_or("no Variants sheet")?;
    let header = variants
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == "variant".into())
        .map(|(r, _, _)| *r)
        .ok_or("no variants header")?;
    for (i, (v, k, x)) in [
        ("maximum likelihood", "gumbel_fit", "mle"),
        ("no bias correction", "bias_correction", "no"),
    ]
    .iter()
    .enumerate()
    {
        let r = header + 1 + i as u32;
        variants.put(r, 0, CellOut::new(*v, Fill::Input));
        variants.put(r, 1, CellOut::new(*k, Fill::Input));
        variants.put(r, 2, CellOut::new(*x, Fill::Input));
    }
    save(
        std::path::Path::new("workbooks/capsize_risk_frigate.xlsx"),
        &sheets,
    )?;
    eprintln!("wrote workbooks/capsize_risk_frigate.xlsx (exact hourly risk of the synthetic case: {:.4e})", seakeep::kinds::capsize_risk::synthetic_truth());
    Ok(())
}

/// Appends formula rows below the header of the `Formulas` sheet.
fn add_formulas(
    sheets: &mut [seakeep::workbook::write::SheetOut],
    rows: &[(&str, &str, &str, &str)],
) -> Result<(), Box<dyn std::error::Error>> {
    let formulas = sheets
        .iter_mut()
        .find(|s| s.name == "Formulas")
        .ok_or("no Formulas sheet")?;
    let header = formulas
        .cells
        .iter()
        .find(|(_, c, cell)| *c == 0 && cell.value == "Name".into())
        .map(|(r, _, _)| *r)
        .ok_or("no formula header")?;
    formulas.cells.retain(|(r, _, _)| *r <= header);
    for (i, (n, e, u, d)) in rows.iter().enumerate() {
        let r = header + 1 + i as u32;
        formulas.put(r, 0, CellOut::new(*n, Fill::Input));
        formulas.put(r, 1, CellOut::new(*e, Fill::Input).as_text());
        formulas.put(r, 2, CellOut::new(*u, Fill::Input));
        formulas.put(r, 3, CellOut::new(*d, Fill::Input));
    }
    Ok(())
}
