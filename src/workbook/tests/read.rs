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
fn the_cell_budget_counts_every_non_empty_cell_of_the_workbook() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = book_with(10, dir.path());
    let book = Book::open_within(&p, 10).expect("ten cells are within ten");
    assert_eq!(book.sheets[0].get(9, 0), Some(&Value::Number(9.0)));
    let e = Book::open_within(&p, 9).expect_err("ten cells are over nine");
    assert_eq!(e.sheet.as_deref(), Some("Data"));
    assert!(
        e.message.contains("more than 9 non-empty cells"),
        "{}",
        e.message
    );
}
