use super::*;

#[test]
fn the_summary_shows_ten_warnings_validity_first_then_counts_the_rest() {
    // twelve warnings, the validity ones last in the run's order
    let mut warnings: Vec<String> = (0..10).map(|i| format!("other warning {i}")).collect();
    warnings.push("Froude number Fn 0.7 lies outside [0, 0.4], the validity range of X".into());
    warnings.push("C_B 0.4 lies outside [0.6, 1], the validity range of Y".into());
    let mut s = SheetOut::new("Summary");
    let next = summary_warnings(&mut s, 5, &warnings);
    let text = |r: u32| text_of(&s, r);
    assert!(text(5).starts_with("Froude number"));
    assert!(text(6).starts_with("C_B 0.4"));
    assert_eq!(text(7), "other warning 0");
    assert_eq!(text(14), "other warning 7");
    assert_eq!(text(15), "2 more on the Log sheet");
    assert_eq!(next, 16);
    assert!(s
        .cells
        .iter()
        .filter(|(r, _, _)| (5..15).contains(r))
        .all(|(_, _, c)| c.fill == Fill::Warning));
    // none
    let mut s = SheetOut::new("Summary");
    assert_eq!(summary_warnings(&mut s, 0, &[]), 1);
    assert_eq!(text_of(&s, 0), "none");
}

fn text_of(s: &SheetOut, r: u32) -> String {
    s.cells
        .iter()
        .find(|(row, c, _)| *row == r && *c == 0)
        .and_then(|(_, _, cell)| match &cell.value {
            Out::Text(t) => Some(t.clone()),
            _ => None,
        })
        .unwrap_or_default()
}
