//! Motions and accelerations at points, relative motion, slamming, deck wetness, emergence,
//! MSI, LFE and MII (docs/models/responses.md).

use super::cfe::{Condition, Rao};
use super::waves::Moments;
use super::{positive, ModelError, Quantity, G};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A point on the ship, in model coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// x_m = x − Lpp/2, m (positive forward of midship).
    pub x_m: f64,
    /// y, m (positive to port).
    pub y: f64,
    /// z' = z − KG, m (height above the centre of gravity).
    pub z_rel: f64,
    /// Local draught at the point's x (slamming, emergence), m.
    pub local_draught: f64,
    /// Freeboard at the point's x (deck wetness), m; infinite when not given.
    pub freeboard: f64,
}

impl Point {
    /// A point from ship coordinates (x from AP, y to port, z from the baseline).
    ///
    /// # Errors
    /// Non-finite coordinates, or a draught or freeboard that is not positive.
    pub fn new(
        x: f64,
        y: f64,
        z: f64,
        lpp: f64,
        kg: f64,
        local_draught: f64,
        freeboard: f64,
    ) -> Result<Self, ModelError> {
        for (q, v) in [
            (Quantity::PointX, x),
            (Quantity::PointY, y),
            (Quantity::PointZ, z),
        ] {
            if !v.is_finite() {
                return Err(ModelError::new(q, "must be a finite number"));
            }
        }
        positive(Quantity::LocalDraught, local_draught)?;
        // An infinite freeboard stands for "no deck at risk" (no deck wetness).
        if freeboard.is_nan() || freeboard <= 0.0 {
            return Err(ModelError::new(
                Quantity::Freeboard,
                format!("must be a positive number, found {freeboard}"),
            ));
        }
        Ok(Self {
            x_m: x - lpp / 2.0,
            y,
            z_rel: z - kg,
            local_draught,
            freeboard,
        })
    }
}

/// An operator standing at a point (docs/models/responses.md §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operator {
    /// Half stance width l, m.
    pub half_stance: f64,
    /// Height of the centre of gravity above the deck h, m.
    pub cg_height: f64,
}

impl Operator {
    /// Validated operator; the defaults are l = 0.25 m, h = 1.0 m.
    ///
    /// # Errors
    /// l or h not positive.
    pub fn new(half_stance: f64, cg_height: f64) -> Result<Self, ModelError> {
        positive(Quantity::OperatorHalfStance, half_stance)?;
        positive(Quantity::OperatorCgHeight, cg_height)?;
        Ok(Self {
            half_stance,
            cg_height,
        })
    }
    /// Tipping coefficient l/h.
    pub fn tipping(&self) -> f64 {
        self.half_stance / self.cg_height
    }
}

/// Transfer functions at a point for one frequency (docs/models/responses.md §1, §2, §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointRao {
    /// Encounter frequency ω_e, rad/s.
    pub omega_e: f64,
    /// Vertical motion H_z = H_w + x_m H_θ + y H_φ, m/m.
    pub vertical: Complex64,
    /// Longitudinal motion H_x = −z' H_θ, m/m.
    pub longitudinal: Complex64,
    /// Transverse motion H_y = −z' H_φ, m/m.
    pub transverse: Complex64,
    /// Relative motion H_r = H_z − H_ζ (ship minus wave), m/m.
    pub relative: Complex64,
    /// Lateral force estimator −(g + ω_e² z') H_φ, m/s² per m.
    pub lfe: Complex64,
    /// Tipping force to one side X1 = LFE − (l/h) a_z.
    pub x1: Complex64,
    /// Tipping force to the other side X2 = −LFE − (l/h) a_z.
    pub x2: Complex64,
    /// |horizontal acceleration| per unit rotation: ω_e² |z'| (kinematic) or |g + ω_e² z'|
    /// (with the tilt of gravity), m/s² per rad.
    horizontal_factor: f64,
    pitch_norm_sqr: f64,
    roll_norm_sqr: f64,
}

impl PointRao {
    /// |vertical acceleration| ω_e² |H_z|, m/s² per m.
    pub fn acc_vertical(&self) -> f64 {
        self.omega_e * self.omega_e * self.vertical.norm()
    }
    /// |longitudinal acceleration|, m/s² per m.
    pub fn acc_longitudinal(&self) -> f64 {
        self.horizontal_factor * self.pitch_norm_sqr.sqrt()
    }
    /// |transverse acceleration|, m/s² per m.
    pub fn acc_transverse(&self) -> f64 {
        self.horizontal_factor * self.roll_norm_sqr.sqrt()
    }
}

/// Evaluates the point transfer functions from the ship RAOs.
///
/// # Formula
/// ```text
/// H_z = H_w + x_m H_θ + y H_φ,   H_x = −z' H_θ,   H_y = −z' H_φ
/// ```
pub fn point_rao(
    rao: &Rao,
    cond: &Condition,
    point: &Point,
    include_gravity: bool,
    operator: &Operator,
) -> PointRao {
    let phase = -rao.k * (point.x_m * cond.cos_mu + point.y * cond.sin_mu);
    let (sp, cp) = phase.sin_cos();
    point_rao_with_wave(
        rao,
        point,
        include_gravity,
        operator,
        Complex64::new(cp, sp),
    )
}

/// The wave elevation H_ζ(P) = e^{−ik(x_m cos μ + y sin μ)} at a point on the uniform grid
/// ω_j = ω₀ + j h, by recurrence (docs/models/responses.md §2), for [`point_rao_with_wave`].
pub fn wave_at_point_sweep(
    cond: &Condition,
    point: &Point,
    omega0: f64,
    h: f64,
) -> super::QuadraticPhase {
    let f = -(point.x_m * cond.cos_mu + point.y * cond.sin_mu) / G;
    super::QuadraticPhase::of_omega_squared(f, omega0, h)
}

/// [`point_rao`] with the wave elevation at the point given.
pub fn point_rao_with_wave(
    rao: &Rao,
    point: &Point,
    include_gravity: bool,
    operator: &Operator,
    wave: Complex64,
) -> PointRao {
    let we2 = rao.omega_e * rao.omega_e;
    let vertical = rao.heave + rao.pitch * point.x_m + rao.roll * point.y;
    let longitudinal = -rao.pitch * point.z_rel;
    let transverse = -rao.roll * point.z_rel;
    let relative = vertical - wave;
    let tilt = G + we2 * point.z_rel;
    let horizontal_factor = if include_gravity {
        tilt.abs()
    } else {
        we2 * point.z_rel.abs()
    };
    let lfe = -rao.roll * tilt;
    let a_z = -vertical * we2;
    let lh = operator.tipping();
    PointRao {
        omega_e: rao.omega_e,
        vertical,
        longitudinal,
        transverse,
        relative,
        lfe,
        x1: lfe - a_z * lh,
        x2: -lfe - a_z * lh,
        horizontal_factor,
        pitch_norm_sqr: rao.pitch.norm_sqr(),
        roll_norm_sqr: rao.roll.norm_sqr(),
    }
}

/// Spectral moments of every point response.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointMoments {
    /// Vertical motion.
    pub vertical: Moments,
    /// Vertical acceleration.
    pub acc_vertical: Moments,
    /// Longitudinal acceleration.
    pub acc_longitudinal: Moments,
    /// Transverse acceleration.
    pub acc_transverse: Moments,
    /// Relative motion.
    pub relative: Moments,
    /// Relative velocity.
    pub relative_velocity: Moments,
    /// Lateral force estimator.
    pub lfe: Moments,
    /// Tipping force X1.
    pub x1: Moments,
    /// Tipping force X2.
    pub x2: Moments,
}

impl PointMoments {
    /// Adds one integration point (`w` = weight × S(ω)); squared amplitudes only, no roots.
    #[inline]
    pub fn add(&mut self, w: f64, omega_e: f64, r: &PointRao) {
        let we2 = omega_e * omega_e;
        let rel2 = r.relative.norm_sqr();
        let vert2 = r.vertical.norm_sqr();
        let h2 = r.horizontal_factor * r.horizontal_factor;
        self.vertical.add(w, omega_e, vert2);
        self.acc_vertical.add(w, omega_e, we2 * we2 * vert2);
        self.acc_longitudinal.add(w, omega_e, h2 * r.pitch_norm_sqr);
        self.acc_transverse.add(w, omega_e, h2 * r.roll_norm_sqr);
        self.relative.add(w, omega_e, rel2);
        self.relative_velocity.add(w, omega_e, we2 * rel2);
        self.lfe.add(w, omega_e, r.lfe.norm_sqr());
        self.x1.add(w, omega_e, r.x1.norm_sqr());
        self.x2.add(w, omega_e, r.x2.norm_sqr());
    }

    /// Horizontal acceleration moments: the sum of the longitudinal and transverse variances
    /// (docs/models/responses.md §1).
    pub fn acc_horizontal(&self) -> Moments {
        Moments {
            m0: self.acc_longitudinal.m0 + self.acc_transverse.m0,
            m2: self.acc_longitudinal.m2 + self.acc_transverse.m2,
        }
    }

    /// The σ of every channel, for the grid-convergence test.
    pub fn sigmas(&self) -> [f64; 9] {
        [
            self.vertical.sigma(),
            self.acc_vertical.sigma(),
            self.acc_longitudinal.sigma(),
            self.acc_transverse.sigma(),
            self.relative.sigma(),
            self.relative_velocity.sigma(),
            self.lfe.sigma(),
            self.x1.sigma(),
            self.x2.sigma(),
        ]
    }
}

/// Ochi's threshold velocity for slamming, v_th = 0.093 √(g Lpp) m/s \[S\]
/// (docs/models/responses.md §2).
///
/// # Formula
/// ```text
/// v_th = 0.093 √(g Lpp)
/// ```
///
/// # Examples
/// ```
/// use seakeep::models::responses::slam_threshold_velocity;
/// // Ochi: 12 ft/s for a 520 ft ship
/// let v = slam_threshold_velocity(520.0 * 0.3048);
/// assert!((v / 0.3048 - 12.0).abs() < 0.05);
/// ```
pub fn slam_threshold_velocity(lpp: f64) -> f64 {
    0.093 * (G * lpp).sqrt()
}

/// Rates of relative-motion events at a point (docs/models/responses.md §2), per second.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventRates {
    /// Mean up-crossing rate of the relative motion ν_r = σ_v / (2π σ_r), 1/s.
    pub nu_r: f64,
    /// Probability of emergence per cycle exp(−T_x²/(2σ_r²)).
    pub p_emergence: f64,
    /// Probability of a slam per cycle (Ochi).
    pub p_slam: f64,
    /// Probability of deck wetness per cycle exp(−F²/(2σ_r²)).
    pub p_wetness: f64,
}

impl EventRates {
    /// From the relative-motion and relative-velocity moments.
    pub fn new(relative: &Moments, relative_velocity: &Moments, point: &Point, lpp: f64) -> Self {
        let (s_r, s_v) = (relative.sigma(), relative_velocity.sigma());
        if s_r <= 0.0 {
            return Self {
                nu_r: 0.0,
                p_emergence: 0.0,
                p_slam: 0.0,
                p_wetness: 0.0,
            };
        }
        let v_th = slam_threshold_velocity(lpp);
        let e = point.local_draught.powi(2) / (2.0 * s_r * s_r);
        let v = if s_v > 0.0 {
            v_th * v_th / (2.0 * s_v * s_v)
        } else {
            f64::INFINITY
        };
        Self {
            nu_r: s_v / (2.0 * PI * s_r),
            p_emergence: (-e).exp(),
            p_slam: (-e - v).exp(),
            p_wetness: (-point.freeboard.powi(2) / (2.0 * s_r * s_r)).exp(),
        }
    }
    /// Expected number of events with probability `p` per cycle in `duration` seconds.
    ///
    /// # Formula
    /// ```text
    /// n = T ν_r P
    /// ```
    pub fn events(&self, p: f64, duration: f64) -> f64 {
        duration * self.nu_r * p
    }
}

/// Motion sickness incidence (O'Hanlon & McCauley, Lloyd's form) in %, 2-hour exposure \[S\]
/// (docs/models/responses.md §3), from the vertical-acceleration moments (m/s²). Zero acceleration
/// gives 0 %.
///
/// # Formula
/// ```text
/// ā = 0.798 √m0/g,  ω̄ = √(m2/m0),  μ = −0.819 + 2.32 (log10 ω̄)²,
/// MSI = 100 Φ((log10 ā − μ)/0.4)
/// ```
pub fn msi_pct(acc_vertical: &Moments) -> f64 {
    if acc_vertical.m0 <= 0.0 || acc_vertical.m2 <= 0.0 {
        return 0.0;
    }
    let a_bar = 0.798 * acc_vertical.m0.sqrt() / G;
    let w_bar = (acc_vertical.m2 / acc_vertical.m0).sqrt();
    msi_from(a_bar, w_bar)
}

/// MSI % from the mean absolute vertical acceleration ā (g) and the characteristic
/// frequency ω̄ (rad/s) \[S\] (docs/models/responses.md §3).
pub fn msi_from(a_bar_g: f64, omega_bar: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal};
    let mu = -0.819 + 2.32 * omega_bar.log10().powi(2);
    let z = (a_bar_g.log10() - mu) / 0.4;
    match Normal::new(0.0, 1.0) {
        Ok(n) => 100.0 * n.cdf(z),
        Err(_) => f64::NAN,
    }
}

/// Motion-induced interruptions per hour (Graham, small-angle form) [S, R]
/// (docs/models/responses.md §4) from the moments of X1 and X2 (m/s²).
///
/// # Formula
/// ```text
/// MII = 3600 Σ_j ν_j exp(−(g l/h)²/(2σ_j²)),   σ_j² = m0(X_j),  ν_j = √(m2/m0)(X_j)/(2π)
/// ```
pub fn mii_per_hour(x1: &Moments, x2: &Moments, operator: &Operator) -> f64 {
    let threshold = G * operator.tipping();
    [x1, x2]
        .iter()
        .map(|m| {
            if m.m0 <= 0.0 {
                0.0
            } else {
                m.nu0() * (-threshold * threshold / (2.0 * m.m0)).exp()
            }
        })
        .sum::<f64>()
        * 3600.0
}

#[cfg(test)]
#[path = "tests/responses.rs"]
mod tests;
