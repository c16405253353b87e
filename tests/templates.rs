//! The committed templates are what `seakeep template KIND` writes: same sheets, same
//! cells, same values (SPEC.md §5).

mod common;

use seakeep::workbook::Book;

#[test]
fn committed_templates_match_the_generator() {
    for kind in seakeep::kinds::KINDS {
        let dir = tempfile::tempdir().expect("tmp");
        let fresh = dir.path().join(format!("{}.xlsx", kind.name()));
        let (code, _, err) =
            common::run(&["template", kind.name(), "-o", fresh.to_str().expect("utf8")]);
        assert_eq!(code, 0, "{err}");
        let committed = common::root()
            .join("templates")
            .join(format!("{}.xlsx", kind.name()));
        let a = Book::open(&fresh).expect("fresh template");
        let b = Book::open(&committed).expect(
            "committed template; regenerate with `seakeep template KIND -o templates/KIND.xlsx`",
        );
        assert_eq!(a.sheet_names(), b.sheet_names(), "{}", kind.name());
        for (sa, sb) in a.sheets.iter().zip(&b.sheets) {
            let ca: Vec<_> = sa.cells().collect();
            let cb: Vec<_> = sb.cells().collect();
            assert_eq!(
                ca,
                cb,
                "{}: sheet {} differs from the generator",
                kind.name(),
                sa.name
            );
        }
        // and it runs as generated
        let (code, _, err) = common::run(&["check", fresh.to_str().expect("utf8")]);
        assert_eq!(code, 0, "{}: {err}", kind.name());
    }
}

#[test]
fn the_worked_example_is_the_template_plus_its_formulas() {
    let t = Book::open(&common::root().join("templates/short-term.xlsx")).expect("template");
    let w =
        Book::open(&common::root().join("workbooks/short_term_fast_ferry.xlsx")).expect("example");
    let st = |b: &Book| {
        b.sheet("Short_term_stat")
            .map(|s| s.cells().map(|(k, v)| (*k, v.clone())).collect::<Vec<_>>())
    };
    assert_eq!(st(&t), st(&w));
    let f = w.sheet("Formulas").expect("Formulas");
    assert!(f.cells().count() > t.sheet("Formulas").expect("Formulas").cells().count());
}
