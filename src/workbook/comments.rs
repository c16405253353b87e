//! The cell comments (notes) of an .xlsx or .xlsm workbook, which calamine does not read: the
//! workbook's sheet list, each sheet's relationships and its comments part, parsed with
//! quick-xml. Called after [`super::read`]'s zip pass has bounded every part's inflated size,
//! so each part read here is at most that size; at most [`MAX_COMMENTS`] comments are kept.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;

use quick_xml::events::Event;

/// At most this many comments are read from one workbook (Excel users write a few dozen);
/// those beyond are left out of the result workbook, with a warning.
pub const MAX_COMMENTS: usize = 10_000;

/// Sheet name → (zero-based row, column) → comment text, and a warning when comments were
/// left out. A file that is not a zip workbook, or whose parts cannot be parsed, has none
/// (the cells are what the run needs; calamine reports a damaged file).
pub fn read(path: &Path, part_limit: u64) -> (Comments, Option<String>) {
    read_within(path, part_limit, MAX_COMMENTS)
}

/// Sheet name → (zero-based row, column) → comment text.
pub type Comments = BTreeMap<String, BTreeMap<(u32, u32), String>>;

/// [`read`] keeping at most `max` comments.
fn read_within(path: &Path, part_limit: u64, max: usize) -> (Comments, Option<String>) {
    let mut out = BTreeMap::new();
    let Ok(file) = std::fs::File::open(path) else {
        return (out, None);
    };
    let Ok(mut zip) = zip::ZipArchive::new(std::io::BufReader::new(file)) else {
        return (out, None);
    };
    let mut part = |name: &str| -> Option<Vec<u8>> {
        let mut e = zip.by_name(name).ok()?;
        let mut v = Vec::new();
        (&mut e).take(part_limit).read_to_end(&mut v).ok()?;
        Some(v)
    };
    let Some(workbook) = part("xl/workbook.xml") else {
        return (out, None);
    };
    let targets = relationships(
        &part("xl/_rels/workbook.xml.rels").unwrap_or_default(),
        "xl/",
    );
    let mut kept = 0usize;
    let mut left_out = 0usize;
    for (name, id) in sheets(&workbook) {
        let Some((_, sheet_part)) = targets.iter().find(|(i, _)| *i == id) else {
            continue;
        };
        let (dir, file) = sheet_part.rsplit_once('/').unwrap_or(("", sheet_part));
        let rels = part(&format!("{dir}/_rels/{file}.rels")).unwrap_or_default();
        let comment_parts: Vec<String> = relationship_types(&rels, &format!("{dir}/"))
            .into_iter()
            .filter(|(ty, _)| ty.ends_with("/comments"))
            .map(|(_, t)| t)
            .collect();
        let mut cells = BTreeMap::new();
        for p in comment_parts {
            for (at, text) in comments(&part(&p).unwrap_or_default()) {
                if kept == max {
                    left_out += 1;
                    continue;
                }
                kept += 1;
                cells.insert(at, text);
            }
        }
        if !cells.is_empty() {
            out.insert(name, cells);
        }
    }
    let warning = (left_out > 0).then(|| {
        format!("the workbook holds more than {max} cell comments; {left_out} were left out of the result workbook (the input keeps them)")
    });
    (out, warning)
}

/// The value of attribute `key` (local name) of an element, unescaped.
fn attribute(e: &quick_xml::events::BytesStart<'_>, key: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.local_name().as_ref() == key)
        .and_then(|a| {
            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .ok()
                .map(|v| v.into_owned())
        })
}

/// Each element named `tag` (local name, start or empty), through `f`.
fn each_element(xml: &[u8], tag: &str, mut f: impl FnMut(&quick_xml::events::BytesStart<'_>)) {
    let mut reader = quick_xml::Reader::from_reader(xml);
    let mut buf = Vec::new();
    loop {
        match reader.read_event_into(&mut buf) {
            Ok(Event::Start(e) | Event::Empty(e)) if e.local_name().as_ref() == tag => f(&e),
            Ok(Event::Eof) | Err(_) => break,
            _ => {}
        }
        buf.clear();
    }
}

/// The sheets of `xl/workbook.xml`: name and relationship id, in workbook order.
fn sheets(xml: &[u8]) -> Vec<(String, String)> {
    let mut v = Vec::new();
    each_element(xml, "sheet", |e| {
        if let (Some(n), Some(id)) = (attribute(e, "name"), attribute(e, "id")) {
            v.push((n, id));
        }
    });
    v
}

/// A relationships part's (id, target part), targets resolved against `dir` (the folder of
/// the part the relationships belong to).
fn relationships(xml: &[u8], dir: &str) -> Vec<(String, String)> {
    let mut v = Vec::new();
    each_element(xml, "Relationship", |e| {
        if let (Some(id), Some(t)) = (attribute(e, "Id"), attribute(e, "Target")) {
            v.push((id, resolve(dir, &t)));
        }
    });
    v
}

/// A relationships part's (type, target part).
fn relationship_types(xml: &[u8], dir: &str) -> Vec<(String, String)> {
    let mut v = Vec::new();
    each_element(xml, "Relationship", |e| {
        if let (Some(ty), Some(t)) = (attribute(e, "Type"), attribute(e, "Target")) {
            v.push((ty, resolve(dir, &t)));
        }
    });
    v
}

/// A relationship target as a part name: absolute (`/xl/comments1.xml`) or relative to `dir`
/// (`../comments1.xml` from `xl/worksheets/`).
fn resolve(dir: &str, target: &str) -> String {
    if let Some(abs) = target.strip_prefix('/') {
        return abs.to_string();
    }
    let mut parts: Vec<&str> = dir.split('/').filter(|p| !p.is_empty()).collect();
    for seg in target.split('/') {
        match seg {
            ".." => {
                parts.pop();
            }
            "." | "" => {}
            s => parts.push(s),
        }
    }
    parts.join("/")
}

/// The comments of a comments part: cell (zero-based row, column) → the text of its runs.
fn comments(xml: &[u8]) -> Vec<((u32, u32), String)> {
    let mut out = Vec::new();
    let mut reader = quick_xml::Reader::from_reader(xml);
    let mut buf = Vec::new();
    // the cell of the comment being read, and whether inside one of its <t> runs
    let mut at: Option<(u32, u32)> = None;
    let mut in_t = false;
    let mut in_phonetic = false;
    let mut text = String::new();
    loop {
        match reader.read_event_into(&mut buf) {
            Ok(Event::Start(e)) => match e.local_name().as_ref() {
                "comment" => {
                    at = attribute(&e, "ref").and_then(|r| cell_ref(&r));
                    text.clear();
                }
                "t" => in_t = at.is_some() && !in_phonetic,
                // phonetic runs are not the comment's text
                "rPh" => in_phonetic = true,
                _ => {}
            },
            Ok(Event::Text(t)) if in_t => text.push_str(&t.xml10_content()),
            Ok(Event::GeneralRef(r)) if in_t => {
                if let Ok(Some(c)) = r.resolve_char_ref() {
                    text.push(c);
                } else if let Some(s) = quick_xml::escape::resolve_predefined_entity(r.as_ref()) {
                    text.push_str(s);
                }
            }
            Ok(Event::End(e)) => match e.local_name().as_ref() {
                "t" => in_t = false,
                "rPh" => in_phonetic = false,
                "comment" => {
                    if let Some(cell) = at.take() {
                        if !text.trim().is_empty() {
                            out.push((cell, std::mem::take(&mut text)));
                        }
                    }
                }
                _ => {}
            },
            Ok(Event::Eof) | Err(_) => break,
            _ => {}
        }
        buf.clear();
    }
    out
}

/// An A1 reference as a zero-based (row, column); `None` for anything else.
fn cell_ref(r: &str) -> Option<(u32, u32)> {
    let r = r.trim().replace('$', "");
    let split = r.find(|c: char| c.is_ascii_digit())?;
    let (letters, digits) = r.split_at(split);
    if letters.is_empty() || letters.len() > 3 || !letters.chars().all(|c| c.is_ascii_alphabetic())
    {
        return None;
    }
    let col = letters.chars().fold(0u32, |a, c| {
        a * 26 + (c.to_ascii_uppercase() as u32 - 'A' as u32 + 1)
    }) - 1;
    let row: u32 = digits.parse().ok()?;
    row.checked_sub(1).map(|r| (r, col))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_workbooks_comments_are_read_by_sheet_and_bounded() {
        use crate::workbook::write::{save, CellOut, Fill, SheetOut};
        let dir = tempfile::tempdir().expect("tmp");
        let p = dir.path().join("c.xlsx");
        let mut a = SheetOut::new("A");
        a.put(6, 2, CellOut::new(1.0, Fill::Input).comment("from the GA"));
        a.put(0, 0, CellOut::new("t", Fill::Plain).comment("a title's"));
        let mut b = SheetOut::new("B & C");
        b.put(1, 1, CellOut::new(2.0, Fill::Input).comment("x < y"));
        save(&p, &[a, b]).expect("save");
        let (c, warning) = read(&p, 1 << 20);
        assert_eq!(warning, None);
        assert_eq!(c["A"][&(6, 2)], "from the GA");
        assert_eq!(c["A"][&(0, 0)], "a title's");
        assert_eq!(c["B & C"][&(1, 1)], "x < y");
        let (c, warning) = read_within(&p, 1 << 20, 2);
        assert_eq!(c.values().map(BTreeMap::len).sum::<usize>(), 2);
        assert!(warning.is_some_and(
            |w| w.contains("more than 2 cell comments") && w.contains("1 were left out")
        ));
        // not a zip, or a zip without a workbook part: no comments, no panic
        let q = dir.path().join("q.xlsx");
        std::fs::write(&q, b"PK\x03\x04 not a zip").expect("write");
        assert!(read(&q, 1 << 20).0.is_empty());
    }

    #[test]
    fn broken_xml_gives_what_it_held_before_the_break() {
        let xml = br#"<comments><commentList><comment ref="A1"><text><t>kept</t></text></comment><comment ref="B2"><text><t>cut &bogus; <"#;
        assert_eq!(comments(xml), vec![((0, 0), "kept".to_string())]);
        assert!(sheets(b"<workbook><sheets><sheet name=").is_empty());
    }

    #[test]
    fn references_and_targets_resolve() {
        assert_eq!(cell_ref("C7"), Some((6, 2)));
        assert_eq!(cell_ref("$AA$10"), Some((9, 26)));
        assert_eq!(cell_ref("A0"), None);
        assert_eq!(cell_ref("7"), None);
        assert_eq!(
            resolve("xl/worksheets/", "../comments1.xml"),
            "xl/comments1.xml"
        );
        assert_eq!(
            resolve("xl/", "/xl/worksheets/sheet2.xml"),
            "xl/worksheets/sheet2.xml"
        );
        assert_eq!(
            resolve("xl/", "worksheets/sheet1.xml"),
            "xl/worksheets/sheet1.xml"
        );
    }

    #[test]
    fn a_comment_is_the_text_of_its_runs_with_entities_resolved() {
        let xml = br#"<?xml version="1.0"?><comments xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main"><authors><author>me</author></authors><commentList>
<comment ref="C7" authorId="0"><text><r><rPr><b/></rPr><t>me:</t></r><r><t xml:space="preserve">
from the GA &amp; the &#8804; 2 &lt;rule&gt;</t></r></text></comment>
<comment ref="B2" authorId="0"><text><t>plain</t><rPh sb="0" eb="1"><t>phonetic</t></rPh></text></comment>
<comment ref="ZZ" authorId="0"><text><t>bad ref</t></text></comment>
</commentList></comments>"#;
        let c = comments(xml);
        assert_eq!(
            c,
            vec![
                ((6, 2), "me:\nfrom the GA & the ≤ 2 <rule>".to_string()),
                ((1, 1), "plain".to_string()),
            ]
        );
    }
}
