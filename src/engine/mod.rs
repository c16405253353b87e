//! The engine: named scalar quantities, plugin formulas evaluated in dependency order, and
//! the registry of models.

pub mod formulas;
pub mod functions;
pub mod registry;

/// A scalar quantity: a number or a boolean.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    /// A number in the unit of its key's suffix.
    Number(f64),
    /// A boolean (switches, boolean formulas).
    Bool(bool),
}

impl Scalar {
    /// The number, if this is one.
    pub fn number(&self) -> Option<f64> {
        match self {
            Scalar::Number(x) => Some(*x),
            Scalar::Bool(_) => None,
        }
    }
}

/// Named quantities in a fixed order; `None` = not available. A name is found through an
/// index, so setting or getting each of N quantities costs O(N), not O(N²).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Quantities {
    entries: Vec<(String, Option<Scalar>)>,
    index: std::collections::HashMap<String, usize>,
}

impl Quantities {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets a quantity (replacing an existing one of that name in place).
    pub fn set(&mut self, name: &str, value: Option<Scalar>) {
        if let Some(e) = self.index.get(name).and_then(|&i| self.entries.get_mut(i)) {
            e.1 = value;
        } else {
            self.index.insert(name.to_string(), self.entries.len());
            self.entries.push((name.to_string(), value));
        }
    }
    /// Sets a number (`None` when not finite or not available).
    pub fn number(&mut self, name: &str, value: Option<f64>) {
        self.set(name, value.filter(|x| x.is_finite()).map(Scalar::Number));
    }
    /// The value of a quantity: outer `None` = unknown name, inner `None` = not available.
    pub fn get(&self, name: &str) -> Option<Option<Scalar>> {
        self.index
            .get(name)
            .and_then(|&i| self.entries.get(i))
            .map(|e| e.1)
    }
    /// The number of a quantity, if known and available.
    pub fn get_number(&self, name: &str) -> Option<f64> {
        self.get(name).flatten().and_then(|s| s.number())
    }
    /// All names and values in order.
    pub fn iter(&self) -> impl Iterator<Item = &(String, Option<Scalar>)> {
        self.entries.iter()
    }
    /// Number of quantities.
    pub fn len(&self) -> usize {
        self.entries.len()
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}
