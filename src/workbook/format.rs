//! Number formats chosen for the value: three to four significant figures for physical
//! quantities, scientific notation where fixed decimals would hide the value, integers as
//! integers. A probability of 1e-7 never shows as `0.0000`.
//!
//! # Formula
//!
//! For a value (or a table column) of largest magnitude `m`, the number of decimals is
//! `d = clamp(3 − floor(log10 m), 0, 6)`: 0.5 → `0.5000`, 12.3 → `12.30`, 1500 → `1500`. A
//! non-zero value that would show fewer than two significant figures with `d` decimals
//! (`|x| < 10^(1−d)`) is shown in scientific notation, `0.00E+00` — in a table column, the
//! whole column then is.

/// Fixed-decimal formats, by number of decimals.
const DECIMALS: [&str; 7] = ["0", "0.0", "0.00", "0.000", "0.0000", "0.00000", "0.000000"];

/// The format with `d` fixed decimals (at most 6).
///
/// ```
/// assert_eq!(seakeep::workbook::format::decimals(2), "0.00");
/// ```
pub fn decimals(d: usize) -> &'static str {
    DECIMALS[d.min(6)]
}

/// Scientific notation with three significant figures.
pub const SCIENTIFIC: &str = "0.00E+00";
/// Thousands separators, no decimals (large values, costs).
pub const THOUSANDS: &str = "#,##0";

/// The decimals for a largest magnitude `m` (> 0), or `None` when even six decimals would
/// not show it (scientific).
fn decimals_for(m: f64) -> Option<usize> {
    if !(m.is_finite() && m > 0.0) {
        return Some(0);
    }
    let d = 3 - m.log10().floor() as i64;
    match d {
        d if d > 6 => None,
        d if d < 0 => Some(0),
        d => Some(d as usize),
    }
}

/// The format of `x` with `d` decimals, or scientific when that would hide it.
fn with_decimals(x: f64, d: Option<usize>) -> &'static str {
    let Some(d) = d else { return SCIENTIFIC };
    if x != 0.0 && x.abs() < 10f64.powi(1 - d as i32) {
        return SCIENTIFIC;
    }
    if d == 0 && x.abs() >= 1e4 {
        return THOUSANDS;
    }
    DECIMALS[d]
}

/// The format of one physical value: three to four significant figures.
///
/// ```
/// use seakeep::workbook::format::significant;
/// assert_eq!(significant(0.5), "0.0000");
/// assert_eq!(significant(12.3), "0.00");
/// assert_eq!(significant(1.07e-5), "0.00E+00");
/// assert_eq!(significant(1_934_000.0), "#,##0");
/// assert_eq!(significant(0.0), "0");
/// ```
pub fn significant(x: f64) -> &'static str {
    if x == 0.0 || !x.is_finite() {
        return DECIMALS[0];
    }
    with_decimals(x, decimals_for(x.abs()))
}

/// The format of a table column's numbers — one for the whole column, as an engineer writes
/// a table: integers as integers; otherwise fixed decimals chosen from the column's largest
/// value (or more when every value has at most three decimals: then all of them), when every
/// non-zero value then keeps at least two significant figures; otherwise scientific for the
/// whole column. Returned once per value, for the writer.
///
/// ```
/// use seakeep::workbook::format::column;
/// assert_eq!(column(&[0.0, 45.0, 90.0]), vec!["0", "0", "0"]);
/// assert_eq!(column(&[2.5, 17.25]), vec!["0.00", "0.00"]);
/// // times every 0.5 s up to 1860 s: one decimal for all, not 5.00E-01 and "11" for 10.5
/// assert_eq!(column(&[0.5, 10.5, 1860.0]), vec!["0.0", "0.0", "0.0"]);
/// // a value that fixed decimals would hide makes the whole column scientific
/// assert_eq!(column(&[0.25, 0.5, 1e-7]), vec!["0.00E+00"; 3]);
/// // a tiny value is never taken for an exact zero
/// assert_eq!(column(&[1e-10, 0.5])[0], "0.00E+00");
/// ```
pub fn column(values: &[f64]) -> Vec<&'static str> {
    vec![column_format(values); values.len()]
}

/// The one format of a column ([`column`]).
fn column_format(values: &[f64]) -> &'static str {
    let finite = || values.iter().copied().filter(|x| x.is_finite());
    let m = finite().fold(0.0f64, |m, x| m.max(x.abs()));
    if finite().all(|x| x.fract() == 0.0 && x.abs() < 1e15) {
        return if m >= 1e4 { THOUSANDS } else { DECIMALS[0] };
    }
    // a column whose values all have at most three decimals (times at 0.5 s, headings at
    // 3.75°) shows each of them exactly, even where its largest value would ask for fewer
    let exact = (1..=3).find(|k| {
        let scale = 10f64.powi(*k);
        // a non-zero value must not round to zero
        finite().all(|x| {
            let y = x * scale;
            (y - y.round()).abs() < 1e-6 && (x == 0.0 || y.round() != 0.0)
        })
    });
    if let Some(k) = exact {
        let d = decimals_for(m).unwrap_or(6).max(k as usize).min(6);
        return DECIMALS[d];
    }
    let Some(d) = decimals_for(m) else {
        return SCIENTIFIC;
    };
    // every non-zero value keeps two significant figures with d decimals, or none is fixed
    let floor = 10f64.powi(1 - d as i32);
    if finite().any(|x| x != 0.0 && x.abs() < floor) {
        return SCIENTIFIC;
    }
    if d == 0 && m >= 1e4 {
        THOUSANDS
    } else {
        DECIMALS[d]
    }
}

/// `d` fixed decimals (at most 6), as a grid of ratios or percentages reads best, unless that
/// would show fewer than two significant figures of `x`: then scientific, which keeps the
/// grid's columns narrow.
///
/// ```
/// use seakeep::workbook::format::fixed;
/// assert_eq!(fixed(0.87, 2), "0.00");
/// assert_eq!(fixed(0.0043, 2), "0.00E+00");
/// ```
pub fn fixed(x: f64, d: usize) -> &'static str {
    let d = d.min(6);
    if x != 0.0 && x.abs() < 10f64.powi(1 - d as i32) {
        SCIENTIFIC
    } else {
        DECIMALS[d]
    }
}

/// The number of characters a value takes in format `f` (for column widths).
pub fn shown_width(x: f64, f: &str) -> usize {
    if f == SCIENTIFIC {
        return if x < 0.0 { 9 } else { 8 };
    }
    let decimals = f.split('.').nth(1).map_or(0, str::len);
    let digits = if x.abs() < 1.0 {
        1
    } else {
        x.abs().log10().floor() as usize + 1
    };
    let separators = if f == THOUSANDS {
        digits.saturating_sub(1) / 3
    } else {
        0
    };
    digits + separators + decimals + usize::from(decimals > 0) + usize::from(x < 0.0)
}

#[cfg(test)]
#[path = "tests/format.rs"]
mod tests;

/// Percent formats, by number of decimals.
const PERCENTS: [&str; 7] = [
    "0%",
    "0.0%",
    "0.00%",
    "0.000%",
    "0.0000%",
    "0.00000%",
    "0.000000%",
];

/// The percent format of a share `x` in [0, 1]: at least one decimal, and as many more (up to
/// six) as it takes for a share below 1 not to show as 100 % and a small share to keep two
/// significant figures; scientific below that.
///
/// ```
/// use seakeep::workbook::format::percent;
/// assert_eq!(percent(0.75), "0.0%");
/// assert_eq!(percent(0.99996), "0.000%");
/// assert_eq!(percent(1.0), "0.0%");
/// assert_eq!(percent(0.0004), "0.00%");
/// ```
pub fn percent(x: f64) -> &'static str {
    if !x.is_finite() || x == 0.0 || x == 1.0 {
        return PERCENTS[1];
    }
    let pct = 100.0 * x;
    for (d, f) in PERCENTS.iter().enumerate().skip(1) {
        let scale = 10f64.powi(d as i32);
        let shown = (pct * scale).round() / scale;
        let hides_shortfall = x < 1.0 && shown >= 100.0;
        let hides_value = ((shown - pct) / pct).abs() > 0.05;
        if !hides_shortfall && !hides_value {
            return f;
        }
    }
    SCIENTIFIC
}
