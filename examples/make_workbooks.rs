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
    Ok(())
}
