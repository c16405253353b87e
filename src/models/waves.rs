//! Wave spectra, encounter frequency, integration grids, spectral moments and short-term
//! statistics (docs/models/waves.md).

use super::{positive, ModelError, Quantity, G};
use std::f64::consts::PI;

/// Lower end of the integration range as a multiple of ω_p (docs/models/waves.md §3).
pub const GRID_LOW: f64 = 0.2;
/// Upper end of the integration range as a multiple of ω_p (docs/models/waves.md §3).
pub const GRID_HIGH: f64 = 6.0;
/// First Simpson point count (docs/models/waves.md §3).
pub const GRID_START: usize = 401;
/// Largest Simpson point count (docs/models/waves.md §3).
pub const GRID_MAX: usize = 6401;
/// Relative change of any σ that forces another doubling (docs/models/waves.md §3).
pub const GRID_TOLERANCE: f64 = 1e-3;
/// Buckley steepness limit H/λ \[S\] (docs/models/waves.md §7).
pub const BUCKLEY_STEEPNESS: f64 = 0.049;

/// Encounter frequency ω_e = ω − k V cos μ with k = ω²/g \[V\] (docs/models/waves.md §1).
///
/// `cos_mu` is the cosine of the heading (0° following, 180° head seas); ω_e is signed.
///
/// # Formula
/// ```text
/// ω_e = ω − k V cos μ,   k = ω²/g
/// ```
///
/// # Examples
/// ```
/// use seakeep::models::waves::encounter_frequency;
/// // head seas (cos μ = −1) at 10 m/s: ω_e = 0.6 + 0.6²/9.81 · 10
/// let we = encounter_frequency(0.6, 10.0, -1.0);
/// assert!((we - (0.6 + 0.36 / 9.81 * 10.0)).abs() < 1e-12);
/// ```
pub fn encounter_frequency(omega: f64, speed_m_s: f64, cos_mu: f64) -> f64 {
    omega * (1.0 - omega * speed_m_s * cos_mu / G)
}

/// The normalised JONSWAP shape for one peak enhancement γ \[S\] (docs/models/waves.md §2).
///
/// Holds the exact normalisation C(γ) and the period ratios Tz/Tp and T1/Tp, all computed over
/// [0, ∞) once per γ: the Pierson–Moskowitz moments are closed-form
/// (m_n = 5/64 · 1.25^((n−4)/4) · Γ(1 − n/4) for Hs = 1, ω_p = 1) and only the enhancement
/// (γ^r − 1)·S_PM, which vanishes outside 0.4 < ω/ω_p < 2.5, is integrated numerically.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumShape {
    gamma: f64,
    c_gamma: f64,
    tz_over_tp: f64,
    t1_over_tp: f64,
}

impl SpectrumShape {
    /// Builds the shape for γ in [1, 10].
    ///
    /// # Errors
    /// `gamma` outside [1, 10] or not finite.
    pub fn new(gamma: f64) -> Result<Self, ModelError> {
        if !(gamma.is_finite() && (1.0..=10.0).contains(&gamma)) {
            return Err(ModelError::new(
                Quantity::Gamma,
                format!("must lie in [1, 10], found {gamma}"),
            ));
        }
        // Dimensionless PM moments m0, m1, m2 over [0, ∞) (Hs = 1, ω_p = 1).
        let pm = |n: f64| {
            5.0 / 64.0
                * 1.25_f64.powf((n - 4.0) / 4.0)
                * statrs::function::gamma::gamma(1.0 - n / 4.0)
        };
        let mut m = [pm(0.0), pm(1.0), pm(2.0)];
        if gamma != 1.0 {
            let ln_g = gamma.ln();
            let excess = |x: f64| {
                let s = if x <= 1.0 { 0.07 } else { 0.09 };
                let r = (-(x - 1.0).powi(2) / (2.0 * s * s)).exp();
                (r * ln_g).exp_m1() * pm_shape(x)
            };
            // Two smooth pieces, split at the σ switch x = 1.
            for (lo, hi) in [(0.4, 1.0), (1.0, 2.5)] {
                let n = 4000;
                let h = (hi - lo) / n as f64;
                for i in 0..=n {
                    let x = lo + h * i as f64;
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    } * h
                        / 3.0;
                    let e = excess(x) * w;
                    m[0] += e;
                    m[1] += e * x;
                    m[2] += e * x * x;
                }
            }
        }
        Ok(Self {
            gamma,
            c_gamma: if gamma == 1.0 {
                1.0
            } else {
                (1.0 / 16.0) / m[0]
            },
            tz_over_tp: (m[0] / m[2]).sqrt(),
            t1_over_tp: m[0] / m[1],
        })
    }

    /// Peak enhancement γ.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    /// Exact normalisation C(γ), so that ∫ S dω = Hs²/16.
    pub fn c_gamma(&self) -> f64 {
        self.c_gamma
    }
    /// Tz / Tp for this γ.
    pub fn tz_over_tp(&self) -> f64 {
        self.tz_over_tp
    }
    /// T1 / Tp for this γ.
    pub fn t1_over_tp(&self) -> f64 {
        self.t1_over_tp
    }

    /// Spectral density S(ω) in m²·s for Hs and ω_p.
    ///
    /// # Formula
    /// ```text
    /// S(ω) = C(γ) (5/16) Hs² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω/ω_p)⁻⁴) γ^r,
    /// r = exp(−(ω − ω_p)²/(2σ²ω_p²)), σ = 0.07 (ω ≤ ω_p) or 0.09
    /// ```
    pub fn density(&self, hs: f64, omega_p: f64, omega: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        let x = omega / omega_p;
        let base = hs * hs / omega_p * pm_shape(x);
        if self.gamma == 1.0 {
            base
        } else {
            let s = if omega <= omega_p { 0.07 } else { 0.09 };
            let r = (-(x - 1.0).powi(2) / (2.0 * s * s)).exp();
            self.c_gamma * base * self.gamma.powf(r)
        }
    }
}

/// Dimensionless Pierson–Moskowitz shape (5/16) x⁻⁵ exp(−1.25 x⁻⁴) (Hs = 1, ω_p = 1).
fn pm_shape(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let x4 = x * x * x * x;
    5.0 / 16.0 / (x4 * x) * (-1.25 / x4).exp()
}

/// One sea state: Hs and the peak period, with the shape of its γ (docs/models/waves.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaState {
    hs: f64,
    tp: f64,
    shape: SpectrumShape,
}

impl SeaState {
    /// Sea state from Hs and the mean zero up-crossing period Tz (exact per γ).
    ///
    /// # Errors
    /// Hs or Tz not positive.
    pub fn from_tz(hs: f64, tz: f64, shape: SpectrumShape) -> Result<Self, ModelError> {
        positive(Quantity::Hs, hs)?;
        positive(Quantity::Tz, tz)?;
        Ok(Self {
            hs,
            tp: tz / shape.tz_over_tp,
            shape,
        })
    }

    /// Sea state from Hs and the peak period Tp.
    ///
    /// # Errors
    /// Hs or Tp not positive.
    pub fn from_tp(hs: f64, tp: f64, shape: SpectrumShape) -> Result<Self, ModelError> {
        positive(Quantity::Hs, hs)?;
        positive(Quantity::Tp, tp)?;
        Ok(Self { hs, tp, shape })
    }

    /// Significant wave height, m.
    pub fn hs(&self) -> f64 {
        self.hs
    }
    /// Peak period, s.
    pub fn tp(&self) -> f64 {
        self.tp
    }
    /// Mean zero up-crossing period, s.
    pub fn tz(&self) -> f64 {
        self.tp * self.shape.tz_over_tp
    }
    /// Mean period T1, s.
    pub fn t1(&self) -> f64 {
        self.tp * self.shape.t1_over_tp
    }
    /// Peak frequency ω_p = 2π/Tp, rad/s.
    pub fn omega_p(&self) -> f64 {
        2.0 * PI / self.tp
    }
    /// The spectrum's shape.
    pub fn shape(&self) -> &SpectrumShape {
        &self.shape
    }
    /// S(ω), m²·s.
    pub fn density(&self, omega: f64) -> f64 {
        self.shape.density(self.hs, self.omega_p(), omega)
    }
    /// Nominal steepness H/λ = 2π Hs / (g Tp²) (docs/models/waves.md §7).
    ///
    /// # Formula
    /// ```text
    /// H/λ = 2π Hs / (g Tp²)
    /// ```
    pub fn steepness(&self) -> f64 {
        2.0 * PI * self.hs / (G * self.tp * self.tp)
    }
    /// The integration range [0.2 ω_p, 6 ω_p] (docs/models/waves.md §3).
    ///
    /// # Formula
    /// ```text
    /// [ω_lo, ω_hi] = [0.2 ω_p, 6 ω_p],   ω_p = 2π/Tp
    /// ```
    pub fn integration_range(&self) -> (f64, f64) {
        (GRID_LOW * self.omega_p(), GRID_HIGH * self.omega_p())
    }
}

/// Equally spaced points with composite-Simpson weights.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// First abscissa, rad/s.
    pub lo: f64,
    /// Spacing, rad/s (ω_i = lo + i h).
    pub h: f64,
    /// Abscissae ω, rad/s.
    pub omega: Vec<f64>,
    /// Simpson weights (including h/3).
    pub weight: Vec<f64>,
}

impl Grid {
    /// Composite Simpson grid of `n` points (odd, ≥ 3) on [lo, hi].
    ///
    /// # Formula
    /// ```text
    /// ∫ f dω ≈ Σ w_i f(ω_i),  w = h/3 · (1, 4, 2, 4, …, 2, 4, 1),  h = (hi − lo)/(n − 1)
    /// ```
    ///
    /// # Errors
    /// An even or too small `n`, or an empty range.
    pub fn simpson(lo: f64, hi: f64, n: usize) -> Result<Self, ModelError> {
        if n < 3 || n % 2 == 0 {
            return Err(ModelError::new(
                Quantity::Grid,
                format!("needs an odd count ≥ 3, found {n}"),
            ));
        }
        if !(lo.is_finite() && hi.is_finite() && hi > lo) {
            return Err(ModelError::new(
                Quantity::Grid,
                format!("empty range [{lo}, {hi}]"),
            ));
        }
        let h = (hi - lo) / (n - 1) as f64;
        let omega = (0..n).map(|i| lo + h * i as f64).collect();
        let weight = (0..n)
            .map(|i| {
                let c = if i == 0 || i == n - 1 {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                c * h / 3.0
            })
            .collect();
        Ok(Self {
            lo,
            h,
            omega,
            weight,
        })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.omega.len()
    }
    /// True when the grid has no points (never, for a built grid).
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
}

/// True when any σ of `b` differs from the σ of `a` at the same place by more than 0.1 %
/// (docs/models/waves.md §3).
pub fn sigmas_changed(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).any(|(a, b)| {
        let scale = a.abs().max(b.abs());
        scale > 0.0 && (a - b).abs() > GRID_TOLERANCE * scale
    })
}

/// Doubling steps after the first pair: 401/801, 801/1601, 1601/3201, 3201/6401 points.
pub const GRID_LEVELS: u32 = 3;

/// The doubling policy of docs/models/waves.md §3 on any family of grids: `eval(level)` evaluates
/// the integrands once on the fine grid of a level (step halved at each level) and returns
/// the coarse and the fine results with the σ of every response and the coarse point count.
/// Returns the coarse result of the first level whose σ agree within 0.1 %, its point count
/// and `true`; or the fine result of the last level (`GRID_LEVELS`), its count and `false`.
///
/// # Errors
/// Whatever `eval` returns.
#[allow(clippy::type_complexity)]
pub fn doubling<T>(
    mut eval: impl FnMut(u32) -> Result<((T, Vec<f64>), (T, Vec<f64>), usize), ModelError>,
) -> Result<(T, usize, bool), ModelError> {
    let mut level = 0;
    loop {
        let ((coarse, sc), (fine, sf), n) = eval(level)?;
        if !sigmas_changed(&sc, &sf) {
            return Ok((coarse, n, true));
        }
        if level == GRID_LEVELS {
            return Ok((fine, 2 * n - 1, false));
        }
        level += 1;
    }
}

/// The doubling test of docs/models/waves.md §3 with shared evaluations on Simpson grids over
/// [lo, hi]: for n = 401, 801, …, `eval(fine, coarse)` evaluates the integrands once on the
/// fine grid of 2n − 1 points (whose even points are the coarse grid of n) and returns the
/// coarse and the fine results with the σ of every response ([`doubling`]).
///
/// # Errors
/// Whatever `eval` returns.
#[allow(clippy::type_complexity)]
pub fn converge<T>(
    lo: f64,
    hi: f64,
    mut eval: impl FnMut(&Grid, &Grid) -> Result<((T, Vec<f64>), (T, Vec<f64>)), ModelError>,
) -> Result<(T, usize, bool), ModelError> {
    doubling(|level| {
        let n = (GRID_START - 1) * (1 << level) + 1;
        let (c, f) = eval(
            &Grid::simpson(lo, hi, 2 * n - 1)?,
            &Grid::simpson(lo, hi, n)?,
        )?;
        Ok((c, f, n))
    })
}

/// Spectral moments m0 and m2 of one response (docs/models/waves.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Moments {
    /// ∫ |H|² S dω.
    pub m0: f64,
    /// ∫ ω_e² |H|² S dω.
    pub m2: f64,
}

impl Moments {
    /// Adds one weighted integration point: `w` = Simpson weight × S(ω) × spreading weight.
    #[inline]
    pub fn add(&mut self, w: f64, omega_e: f64, amp2: f64) {
        let a = w * amp2;
        self.m0 += a;
        self.m2 += a * omega_e * omega_e;
    }
    /// RMS value σ = √m0.
    ///
    /// # Formula
    /// ```text
    /// σ = √m0
    /// ```
    pub fn sigma(&self) -> f64 {
        self.m0.max(0.0).sqrt()
    }
    /// Mean zero up-crossing period T_zr = 2π √(m0/m2); `None` for a zero response.
    ///
    /// # Formula
    /// ```text
    /// T_zr = 2π √(m0/m2)   (None when m2 = 0)
    /// ```
    pub fn tz_response(&self) -> Option<f64> {
        if self.m0 > 0.0 && self.m2 > 0.0 {
            Some(2.0 * PI * (self.m0 / self.m2).sqrt())
        } else {
            None
        }
    }
    /// Up-crossings per second ν0 = 1/T_zr (0 for a zero response).
    pub fn nu0(&self) -> f64 {
        self.tz_response().map_or(0.0, |t| 1.0 / t)
    }
    /// Scales both moments (σ² scales with Hs²).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            m0: self.m0 * factor,
            m2: self.m2 * factor,
        }
    }
}

/// How the number of cycles in the reference period is counted (docs/models/waves.md §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeakBasis {
    /// N = T_ref / Tz of the waves (S@S rule, default).
    Wave,
    /// N = T_ref / T_zr of the response itself.
    Response,
}

/// A most probable peak and the expected largest value beside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Most probable peak σ √(2 ln N).
    pub most_probable: f64,
    /// Expected largest value σ (√(2 ln N) + 0.5772/√(2 ln N)).
    pub expected: f64,
    /// True when N < e^½ and the peak was set to σ.
    pub clamped: bool,
}

/// Most probable peak in N cycles \[S\] (docs/models/waves.md §6). For N < e^½ the peak is σ (and
/// the expected largest value σ (1 + 0.5772)), flagged `clamped` so the caller can warn.
///
/// # Formula
/// ```text
/// peak = σ √(2 ln N),   expected = σ (√(2 ln N) + 0.5772/√(2 ln N));   N < e^½ → σ, σ (1 + 0.5772)
/// ```
///
/// # Examples
/// ```
/// use seakeep::models::waves::peak;
/// let p = peak(1.0, 1000.0);
/// assert!((p.most_probable - (2.0 * 1000f64.ln()).sqrt()).abs() < 1e-12);
/// assert!(!p.clamped && p.expected > p.most_probable);
/// ```
pub fn peak(sigma: f64, n_cycles: f64) -> Peak {
    let two_ln_n = 2.0 * n_cycles.ln();
    if two_ln_n.is_nan() || two_ln_n < 1.0 {
        return Peak {
            most_probable: sigma,
            expected: sigma * (1.0 + EULER_GAMMA),
            clamped: true,
        };
    }
    let s = two_ln_n.sqrt();
    Peak {
        most_probable: sigma * s,
        expected: sigma * (s + EULER_GAMMA / s),
        clamped: false,
    }
}

/// The Euler–Mascheroni constant as the S@S sheets used it (0.5772).
pub const EULER_GAMMA: f64 = 0.5772;

/// Rayleigh probability that an amplitude exceeds `x` (docs/models/waves.md §6).
pub fn rayleigh_exceedance(x: f64, m0: f64) -> f64 {
    if m0 <= 0.0 {
        return if x > 0.0 { 0.0 } else { 1.0 };
    }
    (-x * x / (2.0 * m0)).exp()
}

#[cfg(test)]
#[path = "tests/waves.rs"]
mod tests;
