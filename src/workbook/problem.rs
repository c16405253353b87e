//! A problem with the input, located as precisely as possible (sheet and cell), and the A1
//! address of a cell.

/// A problem with the input, located as precisely as possible.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Problem {
    /// Sheet name, when the problem is on a sheet.
    pub sheet: Option<String>,
    /// Cell address (`C7`), when the problem is in a cell.
    pub cell: Option<String>,
    /// Input key or formula name, when one applies.
    pub key: Option<String>,
    /// What is wrong and what was expected.
    pub message: String,
}

impl Problem {
    /// A problem about the whole input.
    pub fn general(message: impl Into<String>) -> Self {
        Self {
            sheet: None,
            cell: None,
            key: None,
            message: message.into(),
        }
    }
    /// A problem on a sheet (no single cell).
    pub fn sheet(sheet: &str, message: impl Into<String>) -> Self {
        Self {
            sheet: Some(sheet.to_string()),
            cell: None,
            key: None,
            message: message.into(),
        }
    }
    /// A problem in one cell (`row`, `col` zero-based).
    pub fn cell(sheet: &str, row: u32, col: u32, message: impl Into<String>) -> Self {
        Self {
            sheet: Some(sheet.to_string()),
            cell: Some(address(row, col)),
            key: None,
            message: message.into(),
        }
    }
    /// Names the key or formula the problem is about.
    pub fn with_key(mut self, key: impl Into<String>) -> Self {
        self.key = Some(key.into());
        self
    }
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (&self.sheet, &self.cell) {
            (Some(s), Some(c)) => write!(f, "{s}!{c}: {}", self.message),
            (Some(s), None) => write!(f, "{s}: {}", self.message),
            _ => write!(f, "{}", self.message),
        }
    }
}

/// `value` when no problem was found, else every problem: the end of a reader that
/// collects all problems before it stops.
pub fn ok_unless<T, E>(problems: Vec<E>, value: T) -> Result<T, Vec<E>> {
    if problems.is_empty() {
        Ok(value)
    } else {
        Err(problems)
    }
}

/// A1-style address of a zero-based (row, column).
pub fn address(row: u32, col: u32) -> String {
    let mut c = col + 1;
    let mut letters = Vec::new();
    while c > 0 {
        let rem = ((c - 1) % 26) as u8;
        letters.push((b'A' + rem) as char);
        c = (c - 1) / 26;
    }
    letters.reverse();
    format!("{}{}", letters.into_iter().collect::<String>(), row + 1)
}

#[cfg(test)]
#[path = "tests/address.rs"]
mod tests;
