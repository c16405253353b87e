//! The committed templates are what `seakeep template KIND` writes: same sheets, same
//! cells, same values (docs/CONTRACT.md §5).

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
        // formats, drop-downs, comments and print setup too: the files are byte-identical
        // (the generator is deterministic)
        assert!(
            std::fs::read(&fresh).expect("fresh") == std::fs::read(&committed).expect("committed"),
            "{}: templates/{}.xlsx differs from the generator in more than its values; \
             regenerate with `seakeep template KIND -o templates/KIND.xlsx --force`",
            kind.name(),
            kind.name()
        );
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

#[test]
fn the_template_ships_resolve_to_their_example_particulars() {
    let ferry = seakeep::kinds::short_term::template_ship().expect("ferry");
    let p = ferry.particulars();
    assert_eq!(
        (p.lpp, p.breadth, p.draught, p.block_coefficient),
        (88.0, 17.1, 2.7, 0.4)
    );
    assert_eq!(
        (p.gm, p.kg, p.roll_added_damping, p.pitch_damping),
        (2.0, 6.0, 1.0, 0.0)
    );
    // roll_period_s = 0 in the template: the IMO estimate is used.
    assert!(ferry.roll_period_estimated());
    let frigate = seakeep::kinds::operability::template_ship().expect("frigate");
    assert_eq!(frigate.roll_period(), 11.7);
}

/// Every key whose value is a word of a list or yes/no, on every sheet of every template,
/// has a drop-down on its value cell listing exactly its words.
#[test]
fn every_enumeration_and_switch_key_of_every_template_has_a_drop_down() {
    use seakeep::kinds::driver::sheet_spec::{Content, Row, Ty};
    use seakeep::workbook::write::Out;
    let mut checked = 0;
    for kind in seakeep::kinds::KINDS {
        let sheets = kind.template();
        for spec in kind.info().sheets {
            let rows = match &spec.content {
                Content::Params(rows, _) | Content::ParamsMatrix(rows, _) => *rows,
                _ => continue,
            };
            let sheet = sheets.iter().find(|s| s.name == spec.name).expect("sheet");
            for r in rows {
                let Row::Param(p) = r else { continue };
                let words: Vec<String> = match p.ty {
                    Ty::Switch => vec!["yes".into(), "no".into()],
                    Ty::Word(w) => w.iter().map(|x| x.to_string()).collect(),
                    _ => continue,
                };
                let row = sheet
                    .cells
                    .iter()
                    .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(p.key.into()))
                    .map(|(r, _, _)| *r)
                    .expect("key row");
                assert!(
                    sheet.validations.contains(&(row, 2, words.clone())),
                    "{}: {}!{} has no drop-down {words:?}",
                    kind.name(),
                    spec.name,
                    p.key
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 20, "only {checked} keys");
}

#[test]
fn every_list_header_fits_its_column() {
    // a list sheet's columns are as wide as their headers: design_time_s, the eighth column of
    // the roll simulation's Conditions, and reference_period_s of the operability Criteria
    // are not cut
    for (kind, sheet, key) in [
        ("roll-simulation", "Conditions", "design_time_s"),
        ("roll-simulation", "Conditions", "design_crest_m"),
        ("operability", "Criteria", "reference_period_s"),
        ("capsize-risk", "Samples", "max_roll_deg"),
    ] {
        let sheets = common::template(kind);
        let s = sheets.iter().find(|s| s.name == sheet).expect("sheet");
        let col = s
            .cells
            .iter()
            .find(|(_, _, c)| c.value == seakeep::workbook::write::Out::Text(key.into()))
            .map(|(_, c, _)| *c)
            .expect("header");
        let width = s
            .widths
            .iter()
            .find(|(c, _)| *c == col)
            .map_or(8.43, |w| w.1);
        assert!(
            width >= key.chars().count() as f64 + 1.0,
            "{kind} {sheet}!{key}: width {width}"
        );
    }
}

#[test]
fn templates_show_numbers_as_typed() {
    // no example value with a dozen decimals (0.3333333333333333, 0.04000000000000001), and
    // no input format with optional decimals (`0.####`, which shows a typed 4 as "4.")
    for kind in seakeep::kinds::KINDS {
        let path = common::root()
            .join("templates")
            .join(format!("{}.xlsx", kind.name()));
        let book = Book::open(&path).expect("template");
        for s in &book.sheets {
            for ((r, c), v) in s.cells() {
                if let seakeep::workbook::Value::Number(x) = v {
                    let digits = format!("{x}").split('.').nth(1).map_or(0, str::len);
                    assert!(
                        digits < 10,
                        "{}: {}!R{}C{} holds {x}",
                        kind.name(),
                        s.name,
                        r + 1,
                        c + 1
                    );
                }
            }
        }
        let styles = zip_part(&path, "xl/styles.xml");
        assert!(
            !styles.contains("0.####"),
            "{}: a format with optional decimals",
            kind.name()
        );
    }
}

/// One part of a zip file as text.
fn zip_part(path: &std::path::Path, part: &str) -> String {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).expect("open")).expect("zip");
    let mut text = String::new();
    z.by_name(part)
        .expect("part")
        .read_to_string(&mut text)
        .expect("utf8");
    text
}
