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
    Book::open_within(&p, MAX_CELLS, 500_000).expect("500 000 bytes are within the budget");
    let e = Book::open_within(&p, MAX_CELLS, 499_999).expect_err("one byte over");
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
