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

#[test]
fn a_column_has_one_format() {
    // mixed magnitudes: every value scientific, not fixed beside scientific
    let f = column(&[0.9, 0.02, 3e-9, 0.0]);
    assert!(f.iter().all(|x| *x == SCIENTIFIC), "{f:?}");
    // every value keeps two figures at the largest's decimals: all fixed
    assert_eq!(column(&[0.9, 0.02, 0.0015]), vec!["0.0000"; 3]);
    // large values with a small one: two figures of 0.5 need one decimal, so scientific
    assert_eq!(column(&[12_345.678_9, 0.531_7]), vec![SCIENTIFIC; 2]);
    assert_eq!(column(&[12_345.678_9, 53.177_7]), vec![THOUSANDS; 2]);
    // no format of a column shows a non-zero value with fewer than two figures
    let mut x = 1e-9;
    while x < 1e9 {
        let vals = [x, x * 7.3, x * 0.0123, 0.0];
        let f = column(&vals);
        assert!(f.windows(2).all(|w| w[0] == w[1]));
        for v in &vals[..3] {
            let rel = ((shown(*v, f[0]) - v) / v).abs();
            assert!(rel < 0.05, "{v} in {} of {vals:?}", f[0]);
        }
        x *= 4.1;
    }
}
