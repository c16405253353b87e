//! Cell-value coercion in one place: numbers, counts, switches, enumerations and names
//! (docs/CONTRACT.md §4). Each function returns the value or the words "expected …, found …".

use super::read::Value;

/// A numeric cell. Text that looks like a number, booleans, dates, errors and formulas
/// without a cached value are refused.
///
/// # Errors
/// A description of what was found.
pub fn number(v: &Value) -> Result<f64, String> {
    match v {
        Value::Number(x) if x.is_finite() => Ok(*x),
        Value::Text(s) if s.trim().parse::<f64>().is_ok() => {
            Err(format!("found {} (a number stored as text)", v.describe()))
        }
        Value::Uncached(f) => Err(format!(
            "found the formula ={f} without a cached value; recalculate and save the workbook in Excel or LibreOffice"
        )),
        _ => Err(format!("found {}", v.describe())),
    }
}

/// A yes/no switch: text `yes`, `no`, `true`, `false` or a boolean cell.
///
/// # Errors
/// A description of what was found.
pub fn switch(v: &Value) -> Result<bool, String> {
    match v {
        Value::Bool(b) => Ok(*b),
        Value::Text(s) => match s.trim().to_lowercase().as_str() {
            "yes" | "true" => Ok(true),
            "no" | "false" => Ok(false),
            _ => Err(format!("found {}", v.describe())),
        },
        _ => Err(format!("found {}", v.describe())),
    }
}

/// One word of an enumeration, trimmed and case-insensitive; returns the allowed spelling.
///
/// # Errors
/// A description of what was found.
pub fn word(v: &Value, allowed: &[&'static str]) -> Result<&'static str, String> {
    if let Value::Text(s) = v {
        let t = s.trim().to_lowercase();
        if let Some(w) = allowed.iter().find(|a| a.to_lowercase() == t) {
            return Ok(w);
        }
    }
    Err(format!("found {}", v.describe()))
}

/// A name: text, or a number turned into its shortest decimal text.
///
/// # Errors
/// A description of what was found.
pub fn name(v: &Value) -> Result<String, String> {
    match v {
        Value::Text(s) => Ok(s.trim().to_string()),
        Value::Number(x) => Ok(format!("{x}")),
        _ => Err(format!("found {}", v.describe())),
    }
}

#[cfg(test)]
#[path = "tests/coerce.rs"]
mod tests;
