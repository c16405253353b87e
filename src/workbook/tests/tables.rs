use super::*;

fn t(s: &str) -> Value {
    Value::Text(s.into())
}

#[test]
fn param_and_list_tables() {
    let mut s = Sheet::new("Main");
    s.set(0, 0, t("guidance"));
    for (c, h) in ["Key", "Parameter", " VALUE ", "Unit", "Note"]
        .iter()
        .enumerate()
    {
        s.set(1, c as u32, t(h));
    }
    s.set(2, 0, t("lpp_m"));
    s.set(2, 2, Value::Number(100.0));
    s.set(3, 1, t("section title"));
    s.set(4, 0, t("gm_m"));
    s.set(6, 0, t("name"));
    s.set(6, 1, t("x_m"));
    s.set(7, 0, t("bridge"));
    s.set(7, 1, Value::Number(80.0));
    s.set(8, 1, Value::Number(10.0));
    let (h, rows) = param_table(&s, &["name"]).unwrap().unwrap();
    assert_eq!(h, 1);
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0].value, Some(Value::Number(100.0)));
    assert_eq!(rows[1].value, None);
    let l = list_table(&s, &["name", "x_m"], h + 1).unwrap();
    assert_eq!(l.header_row, 6);
    assert_eq!(l.columns.len(), 2);
    assert_eq!(l.records.len(), 2);
    assert_eq!(l.records[1].1[0], None);
}

#[test]
fn matrix_reading_and_errors() {
    let mut s = Sheet::new("Scatter diag.");
    s.set(0, 0, t("Hs \\ Tz"));
    s.set(0, 1, Value::Number(5.0));
    s.set(0, 2, Value::Number(7.0));
    s.set(1, 0, Value::Number(1.0));
    s.set(2, 0, Value::Number(3.0));
    s.set(1, 1, Value::Number(0.5));
    s.set(2, 2, Value::Number(0.5));
    let m = matrix(&s).unwrap().unwrap();
    assert_eq!(m.period_kind, PeriodKind::Tz);
    assert_eq!(m.values, vec![vec![0.5, 0.0], vec![0.0, 0.5]]);
    s.set(1, 3, Value::Number(1.0));
    s.set(2, 1, t("x"));
    let e = matrix(&s).unwrap_err();
    assert_eq!(e.len(), 2);
    assert!(e
        .iter()
        .any(|p| p.message.contains("outside the matrix") && p.cell.as_deref() == Some("D2")));
}
