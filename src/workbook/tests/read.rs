use super::*;
use crate::workbook::write::{save, CellOut, Fill, SheetOut};

fn book_with(cells: u32, dir: &Path) -> PathBuf {
    let mut s = SheetOut::new("Data");
    for i in 0..cells {
        s.put(i, 0, CellOut::new(f64::from(i), Fill::Input));
    }
    let p = dir.join("cells.xlsx");
    save(&p, &[s]).expect("save");
    p
}

/// The inflated size of the part `name` of the workbook at `path`.
fn part_size(path: &Path, name: &str) -> usize {
    let bytes = std::fs::read(path).expect("read");
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let mut entry = archive.by_name(name).expect("the part");
    std::io::copy(&mut entry, &mut std::io::sink()).expect("inflate") as usize
}

#[test]
fn the_text_budget_bounds_a_string_repeated_in_every_cell() {
    // one shared string of 10 000 characters in 50 cells: a small file, 500 kB of copies
    let dir = tempfile::tempdir().expect("tempdir");
    let mut s = SheetOut::new("Data");
    let long = "x".repeat(10_000);
    for i in 0..50 {
        s.put(i, 0, CellOut::new(long.as_str(), Fill::Input));
    }
    let p = dir.path().join("strings.xlsx");
    save(&p, &[s]).expect("save");
    assert!(std::fs::metadata(&p).expect("meta").len() < 20_000);
    // the budget holds the copies in the cells and the shared strings calamine holds
    let strings = part_size(&p, "xl/sharedStrings.xml");
    assert!(strings > 10_000);
    Book::open_within(&p, MAX_CELLS, 500_000 + strings).expect("within the budget");
    let e = Book::open_within(&p, MAX_CELLS, 499_999 + strings).expect_err("one byte over");
    assert_eq!(e.sheet.as_deref(), Some("Data"));
    assert!(e.message.contains("MiB of text"), "{}", e.message);
}

#[test]
fn the_cell_budget_counts_every_non_empty_cell_of_the_workbook() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = book_with(10, dir.path());
    let book = Book::open_within(&p, 10, MAX_TEXT_BYTES).expect("ten cells are within ten");
    assert_eq!(book.sheets[0].get(9, 0), Some(&Value::Number(9.0)));
    let e = Book::open_within(&p, 9, MAX_TEXT_BYTES).expect_err("ten cells are over nine");
    assert_eq!(e.sheet.as_deref(), Some("Data"));
    assert!(
        e.message.contains("more than 9 non-empty cells"),
        "{}",
        e.message
    );
}

/// The parts of `book` rewritten (deflated) with `edit` applied to each part's bytes by name,
/// and `extra` parts added.
fn rezip(src: &Path, dst: &Path, edit: impl Fn(&str, Vec<u8>) -> Vec<u8>, extra: &[(&str, &[u8])]) {
    use std::io::{Read, Write};
    let bytes = std::fs::read(src).expect("read");
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("entry");
        let name = entry.name().expect("name").to_string();
        let mut content = Vec::new();
        entry.read_to_end(&mut content).expect("read entry");
        out.start_file(name.as_str(), opts).expect("start");
        out.write_all(&edit(&name, content)).expect("write");
    }
    for (name, content) in extra {
        out.start_file(*name, opts).expect("start");
        out.write_all(content).expect("write");
    }
    std::fs::write(dst, out.finish().expect("finish").into_inner()).expect("write");
}

/// `LIMITS` with the part and total limits given.
fn inflating(part: u64, inflated: u64) -> Limits {
    Limits {
        part,
        inflated,
        ..LIMITS
    }
}

#[test]
fn a_part_is_counted_while_it_inflates_and_refused_past_its_limit() {
    let dir = tempfile::tempdir().expect("tempdir");
    let src = book_with(3, dir.path());
    let padded = dir.path().join("padded.xlsx");
    // a sheet padded with 1 MiB of white space before its end: a small file, a large part
    rezip(
        &src,
        &padded,
        |name, c| {
            if name == "xl/worksheets/sheet1.xml" {
                let text = String::from_utf8(c).expect("utf8");
                text.replace(
                    "</sheetData>",
                    &format!("{}</sheetData>", " ".repeat(1 << 20)),
                )
                .into_bytes()
            } else {
                c
            }
        },
        &[],
    );
    assert!(std::fs::metadata(&padded).expect("meta").len() < 50_000);
    let book = Book::open_limited(&padded, inflating(2 << 20, 4 << 20)).expect("2 MiB a part");
    assert_eq!(book.sheets[0].get(2, 0), Some(&Value::Number(2.0)));
    let e = Book::open_limited(&padded, inflating(1 << 20, 4 << 20)).expect_err("1 MiB a part");
    assert!(
        e.message
            .contains("'xl/worksheets/sheet1.xml' inflates to more than 1 MiB"),
        "{}",
        e.message
    );
    // the parts together: each under its limit, their sum over the total
    let e = Book::open_limited(&padded, inflating(2 << 20, 1 << 20)).expect_err("1 MiB in all");
    assert!(
        e.message.contains("inflate to more than 1 MiB together"),
        "{}",
        e.message
    );
    assert!(Book::open(&padded).is_ok());
}

#[test]
fn unused_shared_strings_count_against_the_text_budget() {
    let dir = tempfile::tempdir().expect("tempdir");
    let src = book_with(3, dir.path());
    // a workbook whose cells are numbers, with 600 kB of strings no cell uses
    let unused = dir.path().join("unused.xlsx");
    let strings = format!(
        r#"<?xml version="1.0" encoding="UTF-8" standalone="yes"?><sst xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main" count="1" uniqueCount="1"><si><t>{}</t></si></sst>"#,
        "y".repeat(600_000)
    );
    rezip(
        &src,
        &unused,
        |_, c| c,
        &[("xl/sharedStrings.xml", strings.as_bytes())],
    );
    Book::open_within(&unused, MAX_CELLS, 700_000).expect("700 kB of text");
    let e = Book::open_within(&unused, MAX_CELLS, 500_000).expect_err("the unused strings count");
    assert!(
        e.message.contains("shared strings hold more than"),
        "{}",
        e.message
    );
}

#[test]
fn a_workbook_with_macros_says_they_are_not_carried() {
    let dir = tempfile::tempdir().expect("tempdir");
    let src = book_with(3, dir.path());
    let xlsm = dir.path().join("macros.xlsm");
    rezip(
        &src,
        &xlsm,
        |_, c| c,
        &[("xl/vbaProject.bin", b"\xd0\xcf\x11\xe0 not run")],
    );
    let book = Book::open(&xlsm).expect("opens");
    assert_eq!(book.warnings.len(), 1, "{:?}", book.warnings);
    assert!(book.warnings[0].contains("macros.xlsm carries macros"));
    assert!(Book::open(&src).expect("opens").warnings.is_empty());
}
