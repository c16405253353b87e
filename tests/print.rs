//! Every sheet of every worked example's result workbook and of every template prints on A4
//! landscape at an explicit scale s (never fit-to-page) with s × the font size ≥ 7 pt: at s it
//! fits the page width, or s is the smallest scale and the sheet prints across pages in column
//! groups, its first column repeated on each. Read from the written files.

mod common;

use std::io::Read;
use std::path::Path;

/// A4 landscape between the default margins (0.7 in each side), px at 96 dpi, over the 1.34
/// by which LibreOffice lays out columns wider than Excel (`workbook::write::PRINT_WIDTH_PX`).
const PRINT_WIDTH_PX: f64 = (297.0 / 25.4 - 1.4) * 96.0 / 1.34;

/// The value of attribute `name` in the first element `tag` of `xml`.
fn attr(xml: &str, tag: &str, name: &str) -> Option<String> {
    let at = xml.find(&format!("<{tag} "))?;
    let end = at + xml[at..].find('>')?;
    let element = &xml[at..end];
    let key = format!(" {name}=\"");
    let v = element.find(&key)? + key.len();
    Some(element[v..v + element[v..].find('"')?].to_string())
}

/// A column's zero-based index from its letters (`K` → 10).
fn column_of(letters: &str) -> u32 {
    letters
        .chars()
        .take_while(char::is_ascii_alphabetic)
        .fold(0, |a, c| a * 26 + (c as u32 - 'A' as u32 + 1))
        - 1
}

/// Pixel widths of columns 0..=last from the sheet's `<col>` elements (64 px by default).
fn column_px(xml: &str, last: u32) -> Vec<f64> {
    let mut px = vec![64.0; last as usize + 1];
    for part in xml.split("<col ").skip(1) {
        let get = |k: &str| attr(&format!("<c {part}"), "c", k);
        let (Some(min), Some(max), Some(w)) = (get("min"), get("max"), get("width")) else {
            continue;
        };
        let (min, max, w): (u32, u32, f64) = (
            min.parse().expect("min"),
            max.parse().expect("max"),
            w.parse().expect("width"),
        );
        for c in min..=max.min(last + 1) {
            if let Some(p) = px.get_mut(c as usize - 1) {
                *p = (w * 7.0 + 0.5).floor();
            }
        }
    }
    px
}

/// Checks every sheet of the workbook at `path`; returns how many were checked.
fn check_workbook(path: &Path) -> usize {
    let what = path.display().to_string();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).expect("open")).expect("zip");
    let mut part = |name: &str| -> Option<String> {
        let mut s = String::new();
        zip.by_name(name).ok()?.read_to_string(&mut s).ok()?;
        Some(s)
    };
    let workbook = part("xl/workbook.xml").expect("workbook.xml");
    let styles = part("xl/styles.xml").expect("styles.xml");
    // the smallest font of the cell formats (not of the notes, which do not print)
    let section = |from: &str, to: &str| {
        &styles[styles.find(from).expect("section")..styles.find(to).expect("section end")]
    };
    let sizes: Vec<f64> = section("<fonts", "</fonts>")
        .split("<font>")
        .skip(1)
        .map(|f| {
            let v = f.split("<sz val=\"").nth(1).expect("size");
            v[..v.find('"').expect("quote")]
                .parse::<f64>()
                .expect("size")
        })
        .collect();
    let font_pt = section("<cellXfs", "</cellXfs>")
        .split("fontId=\"")
        .skip(1)
        .map(|v| {
            sizes[v[..v.find('"').expect("quote")]
                .parse::<usize>()
                .expect("id")]
        })
        .fold(f64::INFINITY, f64::min);
    let names: Vec<String> = workbook
        .split("<sheet ")
        .skip(1)
        .map(|s| attr(&format!("<sheet {s}"), "sheet", "name").expect("name"))
        .collect();
    let mut checked = 0;
    for (i, name) in names.iter().enumerate() {
        let xml = part(&format!("xl/worksheets/sheet{}.xml", i + 1)).expect("sheet part");
        let at = format!("{what}: sheet '{name}'");
        assert_eq!(
            attr(&xml, "pageSetup", "paperSize").as_deref(),
            Some("9"),
            "{at}: A4"
        );
        assert_eq!(
            attr(&xml, "pageSetup", "orientation").as_deref(),
            Some("landscape"),
            "{at}"
        );
        assert!(
            !xml.contains("fitToPage=\"1\""),
            "{at}: an explicit scale, not fit-to-page"
        );
        // OOXML's default scale is 100 (the writer leaves it out then)
        let scale: f64 =
            attr(&xml, "pageSetup", "scale").map_or(100.0, |s| s.parse().expect("scale"));
        assert!(
            scale * font_pt / 100.0 >= 7.0,
            "{at}: {scale} % of {font_pt} pt is below 7 pt"
        );
        let Some(dim) = attr(&xml, "dimension", "ref") else {
            continue;
        };
        // the cells that print: those within the print area (a chart's own data right of
        // it is not printed)
        let area = workbook
            .split("<definedName ")
            .skip(1)
            .find(|d| d.starts_with(&format!("name=\"_xlnm.Print_Area\" localSheetId=\"{i}\"")))
            .and_then(|d| d.split('>').nth(1))
            .and_then(|d| d.split('<').next())
            .map(|r| {
                r.rsplit(':')
                    .next()
                    .unwrap_or(r)
                    .trim_start_matches('$')
                    .to_string()
            });
        let used = column_of(dim.rsplit(':').next().unwrap_or(&dim));
        let last = area.as_deref().map_or(used, |a| column_of(a).min(used));
        let px = column_px(&xml, last);
        let printed = px.iter().sum::<f64>() * scale / 100.0;
        let repeats_first_column = workbook.split("<definedName ").skip(1).any(|d| {
            d.starts_with(&format!("name=\"_xlnm.Print_Titles\" localSheetId=\"{i}\""))
                && d.contains("$A:$A")
        });
        if printed > PRINT_WIDTH_PX + 1.0 {
            // column groups across pages: only at the smallest scale, each group with the first
            // column, and no column wider than a page
            assert!(
                scale <= 64.0,
                "{at}: {printed:.0} px at {scale} % could print smaller"
            );
            assert!(
                repeats_first_column,
                "{at}: the first column repeated on every page"
            );
            for (c, p) in px.iter().enumerate() {
                assert!(
                    (px[0] + p) * scale / 100.0 <= PRINT_WIDTH_PX + 1.0 || c == 0,
                    "{at}: column {c} ({p} px) does not fit a page beside the first"
                );
            }
        }
        checked += 1;
    }
    checked
}

#[test]
fn every_sheet_prints_on_a4_at_a_readable_explicit_scale() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut sheets = 0;
    for path in common::examples() {
        let out = dir.path().join(format!(
            "{}.results.xlsx",
            path.file_stem().expect("stem").to_string_lossy()
        ));
        let (code, _, err) = common::run(&[
            "run",
            path.to_str().expect("utf8"),
            "-o",
            out.to_str().expect("utf8"),
            "--quiet",
        ]);
        assert_eq!(code, 0, "{}: {err}", path.display());
        sheets += check_workbook(&out);
    }
    for (_, book) in common::template_books(dir.path()) {
        sheets += check_workbook(&book);
    }
    assert!(sheets > 100, "{sheets} sheets checked");
}
