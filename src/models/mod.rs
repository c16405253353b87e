//! Pure physics and statistics. No I/O; SI units inside (m, s, rad, N, kg).
//!
//! One module per model: [`waves`] (spectra, encounter frequency, spectral moments, short-term
//! statistics), [`cfe`] (closed-form RAOs), [`responses`] (point responses, slamming, MSI,
//! MII, LFE). Inputs are validated when the typed structs are built; evaluation never panics.

pub mod availability;
pub mod capsize;
pub mod cfe;
pub mod external_rao;
pub mod long_term;
pub mod operability;
pub mod responses;
pub mod short_term;
pub mod waves;

/// Gravitational acceleration, m/s² (SPEC.md §1).
pub const G: f64 = 9.81;
/// Sea-water density, kg/m³ (SPEC.md §1).
pub const RHO: f64 = 1025.0;
/// One knot in m/s.
pub const KNOT: f64 = 1852.0 / 3600.0;

/// A model input that failed validation: which quantity, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{quantity}: {message}")]
pub struct ModelError {
    /// The input key or quantity the problem refers to (e.g. `lpp_m`).
    pub quantity: &'static str,
    /// What is wrong, in words an engineer understands.
    pub message: String,
}

impl ModelError {
    pub(crate) fn new(quantity: &'static str, message: impl Into<String>) -> Self {
        Self {
            quantity,
            message: message.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(quantity: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::new(
            quantity,
            format!("must be a positive number, found {value}"),
        ))
    }
}

/// e^x for arguments that may be very negative: 0 below −700 (e^−700 ≈ 1e−304). A term that
/// small changes no reported value, and the libm exponential is slow on its underflow path.
#[inline]
pub(crate) fn exp_neg(x: f64) -> f64 {
    if x < -700.0 {
        0.0
    } else {
        x.exp()
    }
}

/// A small deterministic generator (splitmix64) for synthetic data and Monte-Carlo tests:
/// uniform numbers in (0, 1).
#[derive(Debug, Clone)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next uniform number in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// A Gumbel variate with location b and scale a.
    pub fn gumbel(&mut self, b: f64, a: f64) -> f64 {
        b - a * (-self.uniform().ln()).ln()
    }
}

/// `sin(u)/u`, with the series 1 − u²/6 for |u| < 1e-3 (spec/cfe.md §2).
pub fn sinc(u: f64) -> f64 {
    if u.abs() < 1e-3 {
        1.0 - u * u / 6.0
    } else {
        u.sin() / u
    }
}

/// Cosine and sine of a heading in degrees, exact at multiples of 90° (spec/cfe.md §2.1) and
/// exactly mirrored: for μ in (180°, 360°) the values of 360° − μ with the sine negated, so that
/// μ and 360° − μ give bit-identical mirrored responses.
pub fn heading_cos_sin(heading_deg: f64) -> (f64, f64) {
    let h = heading_deg.rem_euclid(360.0);
    if h > 180.0 {
        let (c, s) = heading_cos_sin(360.0 - h);
        return (c, -s);
    }
    if h == 0.0 {
        (1.0, 0.0)
    } else if h == 90.0 {
        (0.0, 1.0)
    } else if h == 180.0 {
        (-1.0, 0.0)
    } else {
        let r = h.to_radians();
        (r.cos(), r.sin())
    }
}

/// Phase of a complex number in degrees, in (−180°, 180°] (SPEC.md §3).
pub fn phase_deg(z: num_complex::Complex64) -> f64 {
    let p = z.im.atan2(z.re).to_degrees();
    if p <= -180.0 {
        p + 360.0
    } else {
        p
    }
}
