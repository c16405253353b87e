use super::*;

fn file(text: &[u8]) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.csv");
    std::fs::write(&p, text).unwrap();
    (dir, p)
}

#[test]
fn what_excel_writes_is_read() {
    // byte-order mark, quoted fields, CRLF, a blank line, padding
    let (_d, p) = file(b"\xEF\xBB\xBFspeed_kn,\"name, quoted\"\r\n\r\n 1.5 ,\"a\"\r\n");
    let recs: Vec<Record> = open(&p).unwrap().map(Result::unwrap).collect();
    assert_eq!(recs.len(), 2);
    assert_eq!(&recs[0].fields[0], "speed_kn");
    assert_eq!(&recs[0].fields[1], "name, quoted");
    assert_eq!(recs[1].line, 3);
    assert_eq!(&recs[1].fields[0], "1.5");
    let sheet = to_sheet(&p, "RAO").unwrap();
    assert_eq!(sheet.get(0, 0), Some(&Value::Text("speed_kn".into())));
    assert_eq!(sheet.get(2, 0), Some(&Value::Number(1.5)));
}

#[test]
fn line_numbers_count_blank_lines_and_multi_line_fields() {
    let (_d, p) = file(b"a,b\n\n\nc,d\r\n\r\ne\n\"multi\nline\",q\nlast");
    let lines: Vec<(u64, String)> = open(&p)
        .unwrap()
        .map(Result::unwrap)
        .map(|r| (r.line, r.fields[0].to_string()))
        .collect();
    let want = [
        (1, "a"),
        (4, "c"),
        (6, "e"),
        (7, "multi\nline"),
        (9, "last"),
    ];
    let want: Vec<(u64, String)> = want.iter().map(|(l, s)| (*l, s.to_string())).collect();
    assert_eq!(lines, want);
}

#[test]
fn a_directory_is_named() {
    let d = tempfile::tempdir().unwrap();
    let e = open(d.path()).err().unwrap();
    assert!(e.message.contains("is a directory"), "{e}");
}

#[test]
fn a_file_without_line_ends_is_refused_without_filling_the_memory() {
    let (_d, p) = file(&vec![b'0'; (MAX_LINE_BYTES + 10) as usize]);
    let e = open(&p).unwrap().next().unwrap().unwrap_err();
    assert!(e.message.contains("longer than"), "{e}");
    assert!(to_sheet(&p, "RAO")
        .unwrap_err()
        .message
        .contains("longer than"));
}

#[test]
fn a_table_of_too_many_rows_is_refused() {
    let text = "1,2\n".repeat(MAX_SHEET_ROWS as usize + 1);
    let (_d, p) = file(text.as_bytes());
    let e = to_sheet(&p, "RAO").unwrap_err();
    assert!(e.message.contains("more than 500000 rows"), "{e}");
}

#[test]
fn a_decimal_comma_export_with_semicolons_is_read_as_numbers() {
    // What Excel writes as "CSV" in a German or French locale.
    let (_d, p) = file(
        b"\xEF\xBB\xBFomega_rad_s;heave_m_per_m;name\r\n0,25;1,02;\"a; b\"\r\n\r\n-1,5E-2;3;1.234,5\r\n",
    );
    let sheet = to_sheet(&p, "RAO").unwrap();
    assert_eq!(sheet.get(0, 1), Some(&Value::Text("heave_m_per_m".into())));
    assert_eq!(sheet.get(1, 0), Some(&Value::Number(0.25)));
    assert_eq!(sheet.get(1, 1), Some(&Value::Number(1.02)));
    assert_eq!(sheet.get(1, 2), Some(&Value::Text("a; b".into())));
    assert_eq!(sheet.get(3, 0), Some(&Value::Number(-0.015)));
    assert_eq!(sheet.get(3, 1), Some(&Value::Number(3.0)));
    // thousands separators are ambiguous: left as text, so the table reader names the cell
    assert_eq!(sheet.get(3, 2), Some(&Value::Text("1.234,5".into())));
}

#[test]
fn a_comma_separated_file_keeps_its_commas_as_separators() {
    // one `;` inside a quoted header field does not make it a semicolon file
    let (_d, p) = file(b"omega_rad_s,\"note; free text\",x\n0.25,1,2\n");
    let sheet = to_sheet(&p, "RAO").unwrap();
    assert_eq!(sheet.get(1, 0), Some(&Value::Number(0.25)));
    assert_eq!(sheet.get(1, 2), Some(&Value::Number(2.0)));
}
