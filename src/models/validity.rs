//! Where the closed-form models are valid: one table of ranges, each with its source, and
//! the check that names the quantity, its value and the range (docs/models/validity.md).

/// A validity range of a model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The quantity, in words (with its symbol).
    pub quantity: &'static str,
    /// Lower and upper end (inclusive; infinity for none).
    pub bounds: (f64, f64),
    /// The model the range belongs to.
    pub model: &'static str,
    /// Where the range comes from.
    pub source: &'static str,
}

/// Froude number V/√(g Lpp) of the closed-form RAOs.
#[rustfmt::skip]
pub const FROUDE: Range = Range::new("Froude number Fn", (0.0, 0.4), "closed-form RAOs",
    "linear strip theory, which the closed form condenses, is reliable up to Fn ≈ 0.4 (Salvesen, Tuck & Faltinsen 1970; Journée 1992)");

/// Length-to-breadth ratio Lpp/B0 of the closed-form RAOs.
#[rustfmt::skip]
pub const LENGTH_BREADTH: Range = Range::new("length-to-breadth ratio L/B", (3.0, f64::INFINITY), "closed-form RAOs",
    "the slender-body assumption of strip theory (Salvesen, Tuck & Faltinsen 1970)");

/// Breadth-to-draught ratio B0/T of the closed-form RAOs.
#[rustfmt::skip]
pub const BREADTH_DRAUGHT: Range = Range::new("breadth-to-draught ratio B/T", (1.0, 6.0), "closed-form RAOs",
    "the section-ratio range of the fitted roll damping (Jensen, Mansour & Olsen 2004)");

/// Block coefficient of the closed-form midship VBM.
#[rustfmt::skip]
pub const VBM_BLOCK: Range = Range::new("block coefficient C_B", (0.6, 1.0), "closed-form midship VBM",
    "the VBM's correction factor uses C_B' = max(C_B, 0.6), so finer hulls are treated as C_B = 0.6 (Jensen & Mansour 2002)");

/// Peak wavelength over length λ_p/L of one sea state \[E\].
#[rustfmt::skip]
pub const WAVELENGTH: Range = Range::new("peak wavelength over length λ_p/L", (0.3, f64::INFINITY), "closed-form RAOs",
    "[E] in shorter waves the responses are small and set by the box model's short-wave zeros; the panel-method comparison of docs/models/cfe.md §6 covers λ_p/L ≈ 0.9–3");

/// Every range, for the docs and the tests.
pub const RANGES: &[Range] = &[
    FROUDE,
    LENGTH_BREADTH,
    BREADTH_DRAUGHT,
    VBM_BLOCK,
    WAVELENGTH,
];

impl Range {
    /// A range.
    pub const fn new(
        quantity: &'static str,
        bounds: (f64, f64),
        model: &'static str,
        source: &'static str,
    ) -> Self {
        Self {
            quantity,
            bounds,
            model,
            source,
        }
    }

    /// True when `value` lies in the range.
    pub fn contains(&self, value: f64) -> bool {
        value >= self.bounds.0 && value <= self.bounds.1
    }

    /// The warning for `value` outside the range (`what` says where it was found), or none.
    ///
    /// # Examples
    /// ```
    /// use seakeep::models::validity::FROUDE;
    /// assert!(FROUDE.check(0.3, "").is_none());
    /// let w = FROUDE.check(0.69, " at 40 kn").unwrap_or_default();
    /// assert!(w.contains("Froude number Fn 0.690 at 40 kn lies outside [0, 0.4], the validity range"));
    /// ```
    pub fn check(&self, value: f64, what: &str) -> Option<String> {
        if self.contains(value) {
            return None;
        }
        let (lo, hi) = self.bounds;
        let hi = if hi.is_finite() {
            format!("{hi}]")
        } else {
            "∞)".into()
        };
        Some(format!(
            "{} {value:.3}{what} lies outside [{}, {hi}, the validity range of the {} ({})",
            self.quantity, lo, self.model, self.source
        ))
    }
}

/// The warnings for a ship's hull proportions (L/B and B/T), and for the VBM's C_B when
/// `with_vbm`.
pub fn hull_warnings(lpp: f64, breadth: f64, draught: f64, cb: f64, with_vbm: bool) -> Vec<String> {
    let mut out: Vec<String> = [
        LENGTH_BREADTH.check(lpp / breadth, ""),
        BREADTH_DRAUGHT.check(breadth / draught, ""),
    ]
    .into_iter()
    .flatten()
    .collect();
    if with_vbm {
        out.extend(VBM_BLOCK.check(cb, ""));
    }
    out
}

/// The warning for the largest Froude number of a run.
pub fn speed_warning(froude: f64, speed_kn: f64) -> Option<String> {
    FROUDE.check(froude, &format!(" at {speed_kn} kn"))
}

#[cfg(test)]
#[path = "tests/validity.rs"]
mod tests;
