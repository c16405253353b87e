use super::*;

/// The digits a format shows of `x`, as Excel would round them.
fn shown(x: f64, f: &str) -> f64 {
    if f == SCIENTIFIC {
        let e = x.abs().log10().floor();
        return (x / 10f64.powf(e) * 100.0).round() / 100.0 * 10f64.powf(e);
    }
    let d = f.split('.').nth(1).map_or(0, str::len) as i32;
    (x * 10f64.powi(d)).round() / 10f64.powi(d)
}

#[test]
fn every_non_zero_value_shows_at_least_two_significant_figures() {
    let mut x = 1e-12;
    while x < 1e12 {
        for v in [x, -x, x * 1.234_567, x * 9.87] {
            let f = significant(v);
            let rel = ((shown(v, f) - v) / v).abs();
            assert!(rel < 0.05, "{v} in {f} shows {} ({rel})", shown(v, f));
            let col = column(&[v, 1000.0 * v.abs()]);
            let rel = ((shown(v, col[0]) - v) / v).abs();
            assert!(rel < 0.05, "{v} in column format {} ({rel})", col[0]);
        }
        x *= 3.7;
    }
}

#[test]
fn widths_follow_the_format() {
    assert_eq!(shown_width(12.5, "0.00"), 5);
    assert_eq!(shown_width(-0.5, "0.0000"), 7);
    assert_eq!(shown_width(1_934_000.0, THOUSANDS), 9);
    assert_eq!(shown_width(1e-7, SCIENTIFIC), 8);
}
