use super::*;
#[test]
fn numbers() {
    assert_eq!(number(&Value::Number(2.5)), Ok(2.5));
    assert!(number(&Value::Text("12".into()))
        .unwrap_err()
        .contains("stored as text"));
    assert!(number(&Value::Text("abc".into()))
        .unwrap_err()
        .contains("\"abc\""));
    assert!(number(&Value::Bool(true)).is_err());
    assert!(number(&Value::Uncached("A1*2".into()))
        .unwrap_err()
        .contains("recalculate"));
}
#[test]
fn switches_words_names() {
    assert_eq!(switch(&Value::Text(" Yes ".into())), Ok(true));
    assert_eq!(switch(&Value::Text("FALSE".into())), Ok(false));
    assert_eq!(switch(&Value::Bool(true)), Ok(true));
    assert!(switch(&Value::Number(1.0)).is_err());
    assert_eq!(
        word(&Value::Text(" Full".into()), &["full", "effective"]),
        Ok("full")
    );
    assert!(word(&Value::Text("half".into()), &["full", "effective"]).is_err());
    assert_eq!(name(&Value::Number(12.0)), Ok("12".into()));
    assert_eq!(name(&Value::Number(0.5)), Ok("0.5".into()));
}
