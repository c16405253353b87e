//! Writes the largest legal inputs (at or just under every size limit) into a folder, for the
//! memory-budget measurement of docs/RELIABILITY.md §4:
//!
//! ```text
//! cargo run --release --example large_inputs -- /tmp/large
//! ```
//!
//! - `cells_2m.xlsx` — capsize risk with 1 999 000 non-empty cells (the Samples sheet filled
//!   up to the cell limit of 2 000 000);
//! - `texts_2m.xlsx` — the short-term template with an extra sheet of 1 980 000 cells that all
//!   show one 130-character shared string (257 MB of text in memory, just under the text
//!   budget of 256 MiB, from a file of a few MB);
//! - `capsize.xlsx` + `samples_500k.csv` — 500 000 simulated maxima as `--samples` (the CSV row
//!   limit);
//! - `operability.xlsx` + `rao_222k.csv` — an external RAO table of 222 000 rows as `--rao`
//!   (9 columns: just under the 2 000 000 cells a CSV read as a table may hold);
//! - `long_term_100x100_v200.xlsx` — long-term VBM with a 100 × 100 scatter (the matrix limit)
//!   and 200 design variants (the variant limit);
//! - `availability_100x100.xlsx` and `availability_100x100_v200.xlsx` — availability with a
//!   100 × 100 scatter, without and with 200 variants.

use seakeep::kinds::by_name;
use seakeep::kinds::capsize_risk::{fill_samples, synthetic_samples};
use seakeep::workbook::write::{save, CellOut, Fill, Out, SheetOut};
use std::fmt::Write as _;
use std::path::Path;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

fn template(kind: &str) -> Res<Vec<SheetOut>> {
    Ok(by_name(kind).ok_or(kind.to_string())?.template())
}

fn sheet<'a>(sheets: &'a mut [SheetOut], name: &str) -> Res<&'a mut SheetOut> {
    sheets
        .iter_mut()
        .find(|s| s.name == name)
        .ok_or_else(|| format!("no sheet {name}").into())
}

/// The zero-based row whose column A starts with `prefix`.
fn row_of(s: &SheetOut, prefix: &str) -> Res<u32> {
    s.cells
        .iter()
        .find(|(_, c, cell)| {
            *c == 0 && matches!(&cell.value, Out::Text(t) if t.starts_with(prefix))
        })
        .map(|(r, _, _)| *r)
        .ok_or_else(|| format!("no row '{prefix}' on {}", s.name).into())
}

fn input(v: impl Into<Out>) -> CellOut {
    CellOut::new(v, Fill::Input)
}

/// Replaces the scatter diagram by an `n` × `n` one (Hs 0.25…, Tz 2…, all cells 1).
fn big_scatter(sheets: &mut [SheetOut], n: u32) -> Res<()> {
    let s = sheet(sheets, "Scatter diag.")?;
    let corner = row_of(s, "Hs \\")?;
    s.cells.retain(|(r, _, _)| *r < corner);
    s.put(corner, 0, input("Hs \\ Tz"));
    for j in 1..=n {
        s.put(corner, j as u16, input(2.0 + 0.2 * f64::from(j)));
    }
    for i in 1..=n {
        s.put(corner + i, 0, input(0.15 * f64::from(i)));
        for j in 1..=n {
            s.put(corner + i, j as u16, input(1.0));
        }
    }
    Ok(())
}

/// `count` variants, each changing `key` a little.
fn variants(sheets: &mut [SheetOut], key: &str, base: f64, count: u32) -> Res<()> {
    let s = sheet(sheets, "Variants")?;
    let h = row_of(s, "variant")?;
    for i in 0..count {
        s.put(h + 1 + i, 0, input(format!("v{i}")));
        s.put(h + 1 + i, 1, input(key));
        s.put(h + 1 + i, 2, input(base * (1.0 + 0.001 * f64::from(i + 1))));
    }
    Ok(())
}

fn cells(sheets: &[SheetOut]) -> usize {
    sheets.iter().map(|s| s.cells.len()).sum()
}

fn main() -> Res<()> {
    let dir = std::env::args()
        .nth(1)
        .ok_or("usage: large_inputs FOLDER")?;
    let dir = Path::new(&dir);
    std::fs::create_dir_all(dir)?;
    let write = |name: &str, sheets: &[SheetOut]| -> Res<()> {
        save(&dir.join(name), sheets)?;
        eprintln!("wrote {name} ({} cells)", cells(sheets));
        Ok(())
    };

    // 1. 1 999 000 cells: the Samples sheet filled with synthetic maxima.
    let mut s = template("capsize-risk")?;
    let room = (1_999_000 - cells(&s)) / 5;
    let per = synthetic_samples(1, 1).len();
    let mut samples = synthetic_samples(room.div_ceil(per), 2026);
    samples.truncate(room);
    let samples_sheet = sheet(&mut s, "Samples")?;
    let header = row_of(samples_sheet, "speed_kn")?;
    samples_sheet.cells.retain(|(r, _, _)| *r <= header);
    fill_samples(samples_sheet, &samples);
    write("cells_2m.xlsx", &s)?;

    // 1b. Nearly 2 000 000 cells of one shared 130-character string.
    let mut s = template("short-term")?;
    let mut notes = SheetOut::new("Notes");
    let text = "a note repeated in every cell of this sheet, to fill the memory that a small file can ask for through its shared strings ".repeat(2);
    let text = &text[..130];
    for i in 0..1_980_000u32 {
        notes.put(i / 20, (i % 20) as u16, input(text));
    }
    s.push(notes);
    write("texts_2m.xlsx", &s)?;

    // 2. 500 000 samples as --samples.
    write("capsize.xlsx", &template("capsize-risk")?)?;
    let mut csv = String::from("speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n");
    let mut rows = synthetic_samples(500_000usize.div_ceil(per), 7);
    rows.truncate(500_000);
    for r in &rows {
        writeln!(csv, "{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4])?;
    }
    std::fs::write(dir.join("samples_500k.csv"), csv)?;
    eprintln!("wrote samples_500k.csv ({} rows)", rows.len());

    // 3. An external RAO table of 222 000 rows (3 speeds × 13 headings × 5 692 frequencies): 9
    // columns, just under the 2 000 000 cells of a CSV read as a table.
    write("operability.xlsx", &template("operability")?)?;
    let mut csv = String::from("speed_kn,heading_deg,omega_rad_s,heave_amp_m_m,heave_phase_deg,roll_amp_deg_m,roll_phase_deg,pitch_amp_deg_m,pitch_phase_deg\n");
    let mut n = 0;
    const ROWS: usize = 222_000;
    let per_pair = (ROWS / 39) as u32;
    'all: for v in [10, 17, 24] {
        for h in (0..=180).step_by(15) {
            for i in 0..per_pair {
                if n == ROWS {
                    break 'all;
                }
                let w = 0.05 + 4.0 * f64::from(i) / f64::from(per_pair);
                writeln!(
                    csv,
                    "{v},{h},{w:.6},{:.6},0,{:.6},90,{:.6},-90",
                    1.0 / (1.0 + w * w),
                    2.0 / (1.0 + (w - 0.6).powi(2) * 20.0),
                    0.8 / (1.0 + w.powi(4))
                )?;
                n += 1;
            }
        }
    }
    std::fs::write(dir.join("rao_222k.csv"), csv)?;
    eprintln!("wrote rao_222k.csv ({n} rows)");

    // 4. Long-term VBM: 100 × 100 scatter and 200 variants.
    let mut s = template("long-term-vbm")?;
    big_scatter(&mut s, 100)?;
    variants(&mut s, "lpp_m", 175.0, 200)?;
    write("long_term_100x100_v200.xlsx", &s)?;

    // 5. Availability: 100 × 100 scatter, alone and with 20 variants.
    let mut s = template("availability")?;
    big_scatter(&mut s, 100)?;
    write("availability_100x100.xlsx", &s)?;
    variants(&mut s, "gm_m", 2.0, 200)?;
    write("availability_100x100_v200.xlsx", &s)?;
    Ok(())
}
