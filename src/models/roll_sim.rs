//! Time-domain roll in a seaway: random and regular long-crested seaways, the non-linear roll
//! equation with the righting arm in waves from Grim's effective wave, RK4 integration with
//! capsize detection, and the linearised frequency-domain RMS beside it
//! (docs/models/roll_sim.md).
//!
//! Heave and pitch are not integrated: their effect on roll enters only through the righting
//! arm in waves (the "Rolls" approach: heave and pitch linear and quasi-static, roll
//! non-linear). Everything is referred to midship, SI inside (rad, s, N·m).

use super::wave_train::{constrain_crest, wavenumber, TrainComponent, WaveTrain};
use super::{positive, waves::SeaState, ModelError, Quantity, SplitMix64, G};
use num_complex::Complex64;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, Ordering};

// ---------------------------------------------------------------------------------------
// Seaway

/// One wave component, referred to midship: elevation Re{a e^{i(ω_e t + ε)}} there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Wave frequency ω, rad/s.
    pub omega: f64,
    /// Wave number k = ω²/g (deep water), rad/m.
    pub k: f64,
    /// Encounter frequency ω_e = ω − k V cos μ, rad/s (signed).
    pub omega_e: f64,
    /// Amplitude a, m.
    pub amplitude: f64,
    /// Phase ε, rad.
    pub phase: f64,
}

/// A long-crested seaway as seen by the ship: its components.
#[derive(Debug, Clone, PartialEq)]
pub struct Seaway {
    /// The components in frequency order.
    pub components: Vec<Component>,
}

impl Seaway {
    /// One random-phase realisation of a sea state \[S\] (docs/models/roll_sim.md §1).
    ///
    /// `n` equal bins over [lo·ω_p, hi·ω_p]; in each a frequency drawn uniformly inside the
    /// bin, then a phase uniform in (0, 2π) (drawn in that order, bin by bin, from
    /// [`SplitMix64::seeded`]`(seed, condition, realisation)`).
    ///
    /// # Formula
    /// ```text
    /// Δω = (ω_hi − ω_lo)/n,  ω_i = ω_lo + (i + u_i) Δω,  a_i = √(2 S(ω_i) Δω),  ε_i = 2π v_i
    /// k_i = ω_i²/g,  ω_e,i = ω_i − k_i V cos μ
    /// ```
    ///
    /// # Errors
    /// No components, a frequency range that is empty or not positive, a speed that is not
    /// finite.
    #[allow(clippy::too_many_arguments)]
    pub fn irregular(
        sea: &SeaState,
        n: usize,
        (lo_factor, hi_factor): (f64, f64),
        speed_m_s: f64,
        cos_mu: f64,
        (seed, condition, realisation): (u64, u64, u64),
    ) -> Result<Self, ModelError> {
        if n == 0 {
            return Err(ModelError::new(
                Quantity::WaveComponents,
                "at least one wave component is needed",
            ));
        }
        positive(Quantity::Omega, lo_factor)?;
        if !hi_factor.is_finite() || hi_factor <= lo_factor {
            return Err(ModelError::new(
                Quantity::Omega,
                format!("the frequency range [{lo_factor}, {hi_factor}]·ω_p is empty"),
            ));
        }
        finite(Quantity::Speed, speed_m_s)?;
        let (lo, hi) = (lo_factor * sea.omega_p(), hi_factor * sea.omega_p());
        let dw = (hi - lo) / n as f64;
        let mut rng = SplitMix64::seeded(seed, condition, realisation);
        let components = (0..n)
            .map(|i| {
                let omega = lo + (i as f64 + rng.uniform()) * dw;
                let phase = 2.0 * PI * rng.uniform();
                let k = omega * omega / G;
                Component {
                    omega,
                    k,
                    omega_e: omega - k * speed_m_s * cos_mu,
                    amplitude: (2.0 * sea.density(omega) * dw).sqrt(),
                    phase,
                }
            })
            .collect();
        Ok(Self { components })
    }

    /// One random-phase realisation on the periodic grid of a tailored sequence \[S\]
    /// (docs/models/wave_train.md §7): every ω_j = 2πj/T_s inside [ω_lo, ω_hi] (absolute,
    /// rad/s), no jitter, one phase per component drawn from
    /// [`SplitMix64::seeded`]`(seed, condition, realisation)` in frequency order, wave numbers
    /// for `depth` (`None`: deep water). The sequence repeats itself after T_s at every fixed
    /// point, so that its train at the probe can be written as a record of length T_s.
    ///
    /// # Formula
    /// ```text
    /// Δω = 2π/T_s,  ω_j = j Δω for ⌈ω_lo/Δω⌉ ≤ j ≤ ⌊ω_hi/Δω⌋,  a_j = √(2 S(ω_j) Δω),  ε_j = 2π v_j
    /// ω_j² = g k_j tanh(k_j h),  ω_e,j = ω_j − k_j V cos μ
    /// ```
    ///
    /// # Errors
    /// A period or band that is not positive, a band holding no harmonic of 2π/T_s, a speed
    /// that is not finite, a depth that is not positive.
    #[allow(clippy::too_many_arguments)]
    pub fn periodic(
        sea: &SeaState,
        (lo, hi): (f64, f64),
        period: f64,
        speed_m_s: f64,
        cos_mu: f64,
        depth: Option<f64>,
        (seed, condition, realisation): (u64, u64, u64),
    ) -> Result<Self, ModelError> {
        positive(Quantity::Duration, period)?;
        positive(Quantity::Omega, lo)?;
        finite(Quantity::Speed, speed_m_s)?;
        let dw = 2.0 * PI / period;
        let (first, last) = ((lo / dw).ceil().max(1.0), (hi / dw).floor());
        if last.is_nan() || last < first {
            return Err(ModelError::new(
                Quantity::Omega,
                format!("the band [{lo:.4}, {hi:.4}] rad/s holds no harmonic of 2π/{period} s"),
            ));
        }
        let mut rng = SplitMix64::seeded(seed, condition, realisation);
        let mut components = Vec::with_capacity((last - first) as usize + 1);
        for j in first as u64..=last as u64 {
            let omega = j as f64 * dw;
            let k = wavenumber(omega, depth)?;
            components.push(Component {
                omega,
                k,
                omega_e: omega - k * speed_m_s * cos_mu,
                amplitude: (2.0 * sea.density(omega) * dw).sqrt(),
                phase: 2.0 * PI * rng.uniform(),
            });
        }
        Ok(Self { components })
    }

    /// The components as (ω_e, complex amplitude a e^{iε} at midship at t = 0).
    pub fn phasors(&self) -> Vec<(f64, Complex64)> {
        self.components
            .iter()
            .map(|c| (c.omega_e, Complex64::from_polar(c.amplitude, c.phase)))
            .collect()
    }

    /// Embeds a crest of height α at midship at time t_0 (constrained NewWave, see
    /// [`constrain_crest`]): every component's amplitude and phase change, its frequencies
    /// stay, so the moment and the effective wave built from the seaway follow the crest \[S\]
    /// (docs/models/wave_train.md §7).
    ///
    /// # Errors
    /// A seaway without energy or without a component of non-zero encounter frequency.
    pub fn constrain_crest(&mut self, alpha: f64, t0: f64) -> Result<(), ModelError> {
        let mut p = self.phasors();
        constrain_crest(&mut p, alpha, t0)?;
        for (c, (_, a)) in self.components.iter_mut().zip(&p) {
            c.amplitude = a.norm();
            c.phase = a.arg();
        }
        Ok(())
    }

    /// The train at a probe x_p of a seaway met by a ship whose midship was at x_0 at t = 0,
    /// as a periodic record of length `period` (the seaway of [`Seaway::periodic`]): what a
    /// wave maker must generate there \[S\] (docs/models/wave_train.md §7).
    ///
    /// # Formula
    /// ```text
    /// A_j(x_p) = a_j e^{iε_j} e^{+i k_j (x_0 − x_p)}
    /// ```
    pub fn at_probe(&self, period: f64, x0: f64, x_p: f64) -> WaveTrain {
        let components: Vec<TrainComponent> = self
            .components
            .iter()
            .map(|c| TrainComponent {
                omega: c.omega,
                k: c.k,
                amplitude: Complex64::from_polar(c.amplitude, c.phase + c.k * (x0 - x_p)),
            })
            .collect();
        let variance = components
            .iter()
            .map(|c| c.amplitude.norm_sqr() / 2.0)
            .sum();
        WaveTrain {
            mean: 0.0,
            available: components.len(),
            components,
            period,
            variance,
            dropped_variance: 0.0,
            capped_from: None,
        }
    }

    /// A regular wave of height `h` and period `t`, phase 0.
    ///
    /// # Errors
    /// A height or period that is not positive, a speed that is not finite.
    pub fn regular(h: f64, t: f64, speed_m_s: f64, cos_mu: f64) -> Result<Self, ModelError> {
        positive(Quantity::Hs, h)?;
        positive(Quantity::Tp, t)?;
        finite(Quantity::Speed, speed_m_s)?;
        let omega = 2.0 * PI / t;
        let k = omega * omega / G;
        Ok(Self {
            components: vec![Component {
                omega,
                k,
                omega_e: omega - k * speed_m_s * cos_mu,
                amplitude: h / 2.0,
                phase: 0.0,
            }],
        })
    }

    /// The components of a registered train as met by a ship whose midship is at x_0 at
    /// t = 0 and moves at speed V on heading μ ([`WaveTrain::encountered`]) \[S\]
    /// (docs/models/wave_train.md §3).
    ///
    /// # Formula
    /// ```text
    /// ω_e,j = ω_j − k_j V cos μ,   a_j e^{iε_j} = A_j e^{−i k_j (x_0 − x_p)}
    /// ```
    pub fn from_train(train: &WaveTrain, x0: f64, x_p: f64, speed_m_s: f64, cos_mu: f64) -> Self {
        Self {
            components: train
                .encountered(x0, x_p, speed_m_s, cos_mu)
                .iter()
                .zip(&train.components)
                .map(|((omega_e, a), c)| Component {
                    omega: c.omega,
                    k: c.k,
                    omega_e: *omega_e,
                    amplitude: a.norm(),
                    phase: a.arg(),
                })
                .collect(),
        }
    }

    /// Calm water: no components.
    pub fn calm() -> Self {
        Self {
            components: Vec::new(),
        }
    }

    /// The elevation at midship, by direct summation (the reference for the recurrences).
    pub fn elevation(&self, t: f64) -> f64 {
        self.components
            .iter()
            .map(|c| c.amplitude * (c.omega_e * t + c.phase).cos())
            .sum()
    }
}

fn finite(q: Quantity, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ModelError::new(
            q,
            format!("must be a finite number, found {x}"),
        ))
    }
}

// ---------------------------------------------------------------------------------------
// Grim's effective wave

/// Grim's effective-wave factor: the amplitude of the cos(2π x/L) part of the least-squares
/// fit of a wave of wave number k, at heading μ, over the length L, per unit wave amplitude,
/// as a function of q = k L cos μ / 2. Even in q; F(0) = 0 and F(±π) = 1 (the wave as long as
/// the ship) \[S\] (docs/models/roll_sim.md §3).
///
/// # Formula
/// ```text
/// F(q) = 2 q sin q / (π² − q²)
/// near |q| = π, with d = |q| − π:  F = 2(π + d) · (sin d / d) / (2π + d),  sin d / d by its series
/// ```
pub fn grim_factor(q: f64) -> f64 {
    let q = q.abs();
    let d = q - PI;
    if d.abs() < 1e-3 {
        let d2 = d * d;
        let sinc = 1.0 - d2 / 6.0 + d2 * d2 / 120.0;
        2.0 * (PI + d) * sinc / (2.0 * PI + d)
    } else {
        2.0 * q * q.sin() / (PI * PI - q * q)
    }
}

/// The standard deviation of Grim's effective wave in a long-crested sea state at heading
/// cos μ for a ship of length L, over [ω_lo, ω_hi] (deep water) by composite Simpson on `n`
/// points \[S\] (docs/models/roll_sim.md §3).
///
/// # Formula
/// ```text
/// σ²_ζeff = ∫ S(ω) F(q)² dω,   q = k L cos μ / 2,  k = ω²/g
/// ```
///
/// # Errors
/// An empty range or fewer than three points.
pub fn effective_wave_sigma(
    sea: &SeaState,
    (lo, hi): (f64, f64),
    n: usize,
    length_m: f64,
    cos_mu: f64,
) -> Result<f64, ModelError> {
    let grid = super::waves::Grid::simpson(lo, hi, n.max(3) | 1)?;
    let var: f64 = grid
        .omega
        .iter()
        .zip(&grid.weight)
        .map(|(&w, &wt)| {
            let f = grim_factor(w * w / G * length_m * cos_mu / 2.0);
            wt * sea.density(w) * f * f
        })
        .sum();
    Ok(var.sqrt())
}

// ---------------------------------------------------------------------------------------
// Righting arm

/// A monotone cubic (PCHIP, Fritsch & Carlson 1980) through points with ascending x \[S\]
/// (docs/models/roll_sim.md §3).
#[derive(Debug, Clone, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
}

impl Pchip {
    /// The interpolant of (x, y), x strictly ascending, at least two points.
    ///
    /// # Formula
    /// ```text
    /// δ_k = (y_{k+1} − y_k)/h_k;  interior slopes d_k = 0 where δ_{k−1} δ_k ≤ 0, else the
    /// weighted harmonic mean (w1 + w2)/(w1/δ_{k−1} + w2/δ_k), w1 = 2h_k + h_{k−1}, w2 = h_k + 2h_{k−1};
    /// end slopes by the three-point formula, limited to keep the shape
    /// ```
    ///
    /// # Errors
    /// Fewer than two points, lengths that differ, x not strictly ascending, a value not
    /// finite.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, ModelError> {
        let n = x.len();
        if n < 2 || y.len() != n {
            return Err(ModelError::new(
                Quantity::GzCurve,
                format!(
                    "needs at least two points with one value each (found {n} heels, {} values)",
                    y.len()
                ),
            ));
        }
        if x.iter().chain(&y).any(|v| !v.is_finite()) {
            return Err(ModelError::new(
                Quantity::GzCurve,
                "holds a value that is not a number",
            ));
        }
        if let Some(i) = (1..n).find(|&i| x[i] <= x[i - 1]) {
            return Err(ModelError::new(
                Quantity::GzCurve,
                format!(
                    "heels must ascend: {} follows {} (point {})",
                    x[i],
                    x[i - 1],
                    i + 1
                ),
            ));
        }
        let h: Vec<f64> = (0..n - 1).map(|k| x[k + 1] - x[k]).collect();
        let delta: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut d = vec![0.0; n];
        if n == 2 {
            d[0] = delta[0];
            d[1] = delta[0];
        } else {
            for k in 1..n - 1 {
                if delta[k - 1] * delta[k] > 0.0 {
                    let w1 = 2.0 * h[k] + h[k - 1];
                    let w2 = h[k] + 2.0 * h[k - 1];
                    d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
                }
            }
            d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
            d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
        }
        Ok(Self { x, y, d })
    }

    /// The value at `t`; beyond the ends, the end's tangent line.
    pub fn eval(&self, t: f64) -> f64 {
        self.at(self.locate(t), t)
    }

    /// Where `t` lies: before the first x, after the last, or in an interval with its Hermite
    /// basis — the same for every curve on the same x, so that a table of curves on one heel
    /// grid locates a heel once ([`GzTable::eval`]).
    #[inline]
    fn locate(&self, t: f64) -> Located {
        self.locate_near(t, None)
    }

    /// [`Pchip::locate`] starting the search for the interval at `guess` (on an evenly spaced
    /// x, `t/step`): the same interval as the binary search — the largest k with x_k ≤ t —
    /// found by walking from the guess.
    #[inline]
    fn locate_near(&self, t: f64, guess: Option<usize>) -> Located {
        let n = self.x.len();
        if t <= self.x[0] {
            return Located::Before;
        }
        if t >= self.x[n - 1] {
            return Located::After;
        }
        // the interval holding t (x ascending)
        let k = match guess {
            Some(g) => {
                let mut k = g.min(n - 2);
                while k > 0 && self.x[k] > t {
                    k -= 1;
                }
                while k + 2 < n && self.x[k + 1] <= t {
                    k += 1;
                }
                k
            }
            None => self
                .x
                .partition_point(|&v| v <= t)
                .saturating_sub(1)
                .min(n - 2),
        };
        let h = self.x[k + 1] - self.x[k];
        let s = (t - self.x[k]) / h;
        let (s2, s3) = (s * s, s * s * s);
        Located::Inside {
            k,
            h,
            basis: [
                2.0 * s3 - 3.0 * s2 + 1.0,
                s3 - 2.0 * s2 + s,
                -2.0 * s3 + 3.0 * s2,
                s3 - s2,
            ],
        }
    }

    /// The value at `t` located by [`Pchip::locate`] on the same x.
    #[inline]
    fn at(&self, loc: Located, t: f64) -> f64 {
        let n = self.x.len();
        match loc {
            Located::Before => self.y[0] + self.d[0] * (t - self.x[0]),
            Located::After => self.y[n - 1] + self.d[n - 1] * (t - self.x[n - 1]),
            Located::Inside {
                k,
                h,
                basis: [h00, h10, h01, h11],
            } => {
                h00 * self.y[k]
                    + h10 * h * self.d[k]
                    + h01 * self.y[k + 1]
                    + h11 * h * self.d[k + 1]
            }
        }
    }

    /// The largest x.
    pub fn last_x(&self) -> f64 {
        self.x[self.x.len() - 1]
    }
}

/// Where a value lies on a PCHIP's x ([`Pchip::locate`]).
#[derive(Debug, Clone, Copy)]
enum Located {
    Before,
    After,
    Inside { k: usize, h: f64, basis: [f64; 4] },
}

/// The shape-preserving three-point end slope of PCHIP.
fn end_slope(h0: f64, h1: f64, del0: f64, del1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
    if d * del0 <= 0.0 {
        0.0
    } else if del0 * del1 <= 0.0 && d.abs() > 3.0 * del0.abs() {
        3.0 * del0
    } else {
        d
    }
}

/// How the righting arm changes in waves (docs/models/roll_sim.md §3).
#[derive(Debug, Clone, PartialEq)]
pub enum WaveGz {
    /// It does not (no parametric roll, no loss of stability on the crest).
    None,
    /// Righting-arm curves with a crest and with a trough amidships, in a wave of the
    /// reference amplitude.
    Curves {
        /// Crest amidships, m over rad.
        crest: Pchip,
        /// Trough amidships.
        trough: Pchip,
    },
    /// Metacentric heights with a crest and with a trough amidships: ΔGZ = (GM_w − GM) sin φ.
    Gm {
        /// GM with a crest amidships, m.
        crest: f64,
        /// GM with a trough amidships, m.
        trough: f64,
    },
    /// GZ from the hull on a grid of effective-wave levels (docs/models/roll_sim.md §3).
    Table(GzTable),
}

/// GZ(φ, ζ_eff) on a grid: equally spaced levels ζ_eff ∈ [−ζ_max, ζ_max] (an odd number, so
/// that 0, calm water, is one), per level a PCHIP in heel over the same heels \[S\]
/// (docs/models/roll_sim.md §3).
#[derive(Debug, Clone, PartialEq)]
pub struct GzTable {
    levels: Vec<f64>,
    curves: Vec<Pchip>,
    /// 1 / (the second heel), the guess of a heel's interval.
    inv_heel_step: f64,
}

impl GzTable {
    /// The table of GZ (m) at `levels` (m, ascending, equally spaced, an odd number with 0 in
    /// the middle; a single level 0 is calm water only) and `heels` (rad, ascending from 0):
    /// `gz[j][i]` at level j and heel i.
    ///
    /// # Errors
    /// Levels that are not an odd number, not equally spaced within 1e-9 of their step, or
    /// without 0 in the middle; a row of another length than the heels; heels or values the
    /// PCHIP refuses; a curve that does not start at GZ 0 at heel 0.
    pub fn new(levels: Vec<f64>, heels: &[f64], gz: &[Vec<f64>]) -> Result<Self, ModelError> {
        let n = levels.len();
        fn bad<T>(m: String) -> Result<T, ModelError> {
            Err(ModelError::new(Quantity::GzCurve, m))
        }
        if n % 2 == 0 || gz.len() != n {
            return bad(format!(
                "a GZ table needs an odd number of levels and one row per level, found {n} levels and {} rows",
                gz.len()
            ));
        }
        if levels[n / 2] != 0.0 {
            return bad(format!(
                "the middle level of a GZ table must be 0 (calm water), found {}",
                levels[n / 2]
            ));
        }
        if n > 1 {
            let step = levels[1] - levels[0];
            let even = step > 0.0
                && levels
                    .windows(2)
                    .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-9 * step);
            if !even {
                return bad("the levels of a GZ table must ascend in equal steps".into());
            }
        }
        if heels.first() != Some(&0.0) {
            return bad("the heels of a GZ table must start at 0".into());
        }
        let curves = gz
            .iter()
            .map(|row| {
                if row.len() != heels.len() {
                    return bad(format!(
                        "a GZ table row has {} values for {} heels",
                        row.len(),
                        heels.len()
                    ));
                }
                if row[0] != 0.0 {
                    return bad(format!("GZ at heel 0 must be 0, found {}", row[0]));
                }
                Pchip::new(heels.to_vec(), row.clone())
            })
            .collect::<Result<Vec<_>, _>>()?;
        let inv_heel_step = heels.get(1).map_or(0.0, |h| 1.0 / h);
        Ok(Self {
            levels,
            curves,
            inv_heel_step,
        })
    }

    /// The calm-water curve (level 0).
    pub fn calm(&self) -> &Pchip {
        &self.curves[self.levels.len() / 2]
    }

    /// The levels ζ_eff, m.
    pub fn levels(&self) -> &[f64] {
        &self.levels
    }

    /// ζ_max, the largest level, m (0 for calm water only).
    pub fn zeta_max(&self) -> f64 {
        self.levels[self.levels.len() - 1]
    }

    /// GZ at heel |φ| = `a` (rad, ≥ 0) and ζ_eff (m), and whether ζ_eff lay beyond ±ζ_max
    /// (held at the end level).
    ///
    /// # Formula
    /// ```text
    /// u = (ζ_eff + ζ_max)/Δζ clamped to [0, n−1],  j = ⌊u⌋ (≤ n−2),  w = u − j
    /// GZ = (1 − w) PCHIP_j(a) + w PCHIP_{j+1}(a)
    /// ```
    pub fn eval(&self, a: f64, zeta: f64) -> (f64, bool) {
        let n = self.levels.len();
        if n == 1 {
            return (self.curves[0].eval(a), false);
        }
        let (lo, hi) = (self.levels[0], self.levels[n - 1]);
        let clipped = zeta < lo || zeta > hi;
        let u = ((zeta - lo) / (self.levels[1] - lo)).clamp(0.0, (n - 1) as f64);
        let j = (u.floor() as usize).min(n - 2);
        let w = u - j as f64;
        // every level shares the heel grid: the heel is located once, from a guess on its
        // (nominal) step
        let guess = (a * self.inv_heel_step).max(0.0) as usize;
        let loc = self.curves[j].locate_near(a, Some(guess));
        let g = if w == 0.0 {
            self.curves[j].at(loc, a)
        } else {
            (1.0 - w) * self.curves[j].at(loc, a) + w * self.curves[j + 1].at(loc, a)
        };
        (g, clipped)
    }
}

/// The righting arm GZ(φ, ζ_eff): calm-water curve (odd in φ) and its change in waves.
#[derive(Debug, Clone, PartialEq)]
pub struct Righting {
    calm: Pchip,
    wave: WaveGz,
    gm: f64,
    amplitude_ref: f64,
    clip: f64,
}

impl Righting {
    /// A righting arm from its calm-water curve (heel in rad from 0, GZ in m, 0 at 0), how it
    /// changes in waves, GM, the reference wave amplitude of the wave curves and the clip of
    /// |ζ_eff| / amplitude.
    ///
    /// # Errors
    /// A curve that does not start at 0 heel with GZ 0, a GM or reference amplitude that is
    /// not positive, a clip below 1.
    pub fn new(
        calm: Pchip,
        wave: WaveGz,
        gm: f64,
        amplitude_ref: f64,
        clip: f64,
    ) -> Result<Self, ModelError> {
        positive(Quantity::Gm, gm)?;
        let starts = |p: &Pchip| p.x[0] == 0.0 && p.y[0] == 0.0;
        let all_start = starts(&calm)
            && match &wave {
                WaveGz::Curves { crest, trough } => starts(crest) && starts(trough),
                _ => true,
            };
        if !all_start {
            return Err(ModelError::new(
                Quantity::GzCurve,
                "every righting-arm curve must start at heel 0 with GZ 0",
            ));
        }
        if matches!(wave, WaveGz::Curves { .. } | WaveGz::Gm { .. }) {
            positive(Quantity::WaveAmplitude, amplitude_ref)?;
        }
        if !clip.is_finite() || clip < 1.0 {
            return Err(ModelError::new(
                Quantity::WaveAmplitude,
                format!("the clip of ζ_eff / amplitude must be at least 1, found {clip}"),
            ));
        }
        Ok(Self {
            calm,
            wave,
            gm,
            amplitude_ref,
            clip,
        })
    }

    /// A linear righting arm GM φ up to `to_rad` (tests and the linear limit).
    ///
    /// # Errors
    /// GM or `to_rad` not positive.
    pub fn linear(
        gm: f64,
        to_rad: f64,
        wave: WaveGz,
        amplitude_ref: f64,
    ) -> Result<Self, ModelError> {
        positive(Quantity::GzCurve, to_rad)?;
        let calm = Pchip::new(vec![0.0, to_rad], vec![0.0, gm * to_rad])?;
        Self::new(calm, wave, gm, amplitude_ref, 1.5)
    }

    /// A righting arm from the hull's table: calm water is its level 0 (docs/models/roll_sim.md
    /// §3).
    ///
    /// # Errors
    /// A GM that is not positive.
    pub fn from_table(table: GzTable, gm: f64) -> Result<Self, ModelError> {
        let calm = table.calm().clone();
        Self::new(calm, WaveGz::Table(table), gm, 1.0, 1.0)
    }

    /// The calm-water curve.
    pub fn calm(&self) -> &Pchip {
        &self.calm
    }

    /// How GZ changes in waves.
    pub fn wave(&self) -> &WaveGz {
        &self.wave
    }

    /// GM, m.
    pub fn gm(&self) -> f64 {
        self.gm
    }

    /// The largest heel of the calm-water curve, rad.
    pub fn last_heel(&self) -> f64 {
        self.calm.last_x()
    }

    /// GZ at heel φ (rad) with the effective wave ζ_eff at midship (m), and whether
    /// |ζ_eff| / amplitude was held at the clip \[S\] (docs/models/roll_sim.md §3).
    ///
    /// # Formula
    /// ```text
    /// w = ζ_eff / a_ref, |w| ≤ clip;  GZ = gz_calm + w (gz_crest − gz_calm)  (w ≥ 0)
    ///                                     gz_calm + |w| (gz_trough − gz_calm)  (w < 0)
    /// GM form: gz_wave − gz_calm = (GM_w − GM) sin φ;  GZ(−φ) = −GZ(φ)
    /// ```
    pub fn gz(&self, phi: f64, zeta_eff: f64) -> (f64, bool) {
        let a = phi.abs();
        if let WaveGz::Table(t) = &self.wave {
            let (g, clipped) = t.eval(a, zeta_eff);
            return (if phi < 0.0 { -g } else { g }, clipped);
        }
        let calm = self.calm.eval(a);
        let (extra, clipped) = match &self.wave {
            WaveGz::None | WaveGz::Table(_) => (0.0, false),
            _ => {
                let w = zeta_eff / self.amplitude_ref;
                let clipped = w.abs() > self.clip;
                let w = w.clamp(-self.clip, self.clip);
                let towards = match &self.wave {
                    WaveGz::Curves { crest, trough } => {
                        if w >= 0.0 {
                            crest.eval(a) - calm
                        } else {
                            trough.eval(a) - calm
                        }
                    }
                    WaveGz::Gm { crest, trough } => {
                        let gm_w = if w >= 0.0 { *crest } else { *trough };
                        (gm_w - self.gm) * a.sin()
                    }
                    WaveGz::None | WaveGz::Table(_) => 0.0,
                };
                (w.abs() * towards, clipped)
            }
        };
        let g = calm + extra;
        (if phi < 0.0 { -g } else { g }, clipped)
    }
}

// ---------------------------------------------------------------------------------------
// The roll equation

/// The coefficients of the roll equation (docs/models/roll_sim.md §2).
#[derive(Debug, Clone, PartialEq)]
pub struct RollModel {
    /// (I + A) = Δg GM (T_N/2π)², N·m·s².
    pub inertia: f64,
    /// Linear damping B1 = 2 ζ_r (I + A) ω_N, N·m·s.
    pub b1: f64,
    /// Quadratic damping B2 = b2 (I + A), N·m·s².
    pub b2: f64,
    /// Displacement weight Δg, N.
    pub weight: f64,
    /// The righting arm.
    pub righting: Righting,
}

impl RollModel {
    /// The roll equation of a ship of weight Δg (N), natural period T_N (s), damping ratio
    /// ζ_r and quadratic damping b2 (per rad), with its righting arm \[S\]\[E\]
    /// (docs/models/roll_sim.md §2).
    ///
    /// # Formula
    /// ```text
    /// (I+A) = Δg GM (T_N/2π)²,  B1 = 2 ζ_r (I+A) ω_N,  B2 = b2 (I+A),  ω_N = 2π/T_N
    /// ```
    ///
    /// # Errors
    /// A weight or period that is not positive, a negative damping.
    pub fn new(
        weight_n: f64,
        roll_period_s: f64,
        zeta: f64,
        b2: f64,
        righting: Righting,
    ) -> Result<Self, ModelError> {
        positive(Quantity::Displacement, weight_n)?;
        positive(Quantity::RollPeriod, roll_period_s)?;
        for (name, v) in [("damping ratio ζ_r", zeta), ("quadratic damping b2", b2)] {
            if !v.is_finite() || v < 0.0 {
                return Err(ModelError::new(
                    Quantity::RollDamping,
                    format!("the {name} must be zero or positive, found {v}"),
                ));
            }
        }
        let omega_n = 2.0 * PI / roll_period_s;
        let inertia = weight_n * righting.gm() / (omega_n * omega_n);
        Ok(Self {
            inertia,
            b1: 2.0 * zeta * inertia * omega_n,
            b2: b2 * inertia,
            weight: weight_n,
            righting,
        })
    }

    /// The natural frequency ω_N = √(Δg GM / (I + A)), rad/s.
    pub fn omega_n(&self) -> f64 {
        (self.weight * self.righting.gm() / self.inertia).sqrt()
    }

    /// The damping ratio ζ_r = B1 / (2 (I + A) ω_N).
    pub fn zeta(&self) -> f64 {
        self.b1 / (2.0 * self.inertia * self.omega_n())
    }
}

/// The forcing of one realisation: per component, the complex amplitudes of the moment and
/// of the effective wave at t = 0 (phase included) and the encounter frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Forcing {
    omega_e: Vec<f64>,
    moment: Vec<Complex64>,
    zeta: Vec<Complex64>,
}

impl Forcing {
    /// The forcing of a seaway at heading μ for a ship of length L, with the moment per unit
    /// wave amplitude `moment(component)` (N·m per m; the kinds give the effective-slope
    /// moment).
    ///
    /// # Formula
    /// ```text
    /// M(t) = Re Σ a_i M_c,i e^{i(ω_e,i t + ε_i)},   ζ_eff(t) = Re Σ a_i F(k_i L cos μ / 2) e^{i(ω_e,i t + ε_i)}
    /// ```
    pub fn new(
        seaway: &Seaway,
        length_m: f64,
        cos_mu: f64,
        moment: impl Fn(&Component) -> Complex64,
    ) -> Self {
        let c = &seaway.components;
        let phasor = |x: &Component| Complex64::from_polar(x.amplitude, x.phase);
        Self {
            omega_e: c.iter().map(|x| x.omega_e).collect(),
            moment: c.iter().map(|x| phasor(x) * moment(x)).collect(),
            zeta: c
                .iter()
                .map(|x| phasor(x) * grim_factor(x.k * length_m * cos_mu / 2.0))
                .collect(),
        }
    }

    /// M(t) and ζ_eff(t) by direct summation (the reference for [`Phasors`]).
    pub fn at(&self, t: f64) -> (f64, f64) {
        let mut m = 0.0;
        let mut z = 0.0;
        for i in 0..self.omega_e.len() {
            let e = Complex64::from_polar(1.0, self.omega_e[i] * t);
            m += (self.moment[i] * e).re;
            z += (self.zeta[i] * e).re;
        }
        (m, z)
    }
}

/// Phasors e^{iω_e t} of every component, advanced by one multiplication per step and
/// re-seeded from cos/sin every `reseed` steps, which bounds the rounding
/// drift (docs/models/roll_sim.md §4). The arrays are padded to a multiple of [`LANES`] with
/// zero coefficients and summed in that many lanes, so that the loop is vectorised and its
/// result does not depend on how.
#[derive(Debug, Clone)]
pub struct Phasors<'a> {
    forcing: &'a Forcing,
    /// Per block of [`LANES`] components: phasor (re, im), half-step rotation (re, im),
    /// moment and effective-wave coefficients (re, im).
    blocks: Vec<Block>,
    half: f64,
    steps: u64,
    reseed: u64,
    #[cfg(target_arch = "x86_64")]
    avx: bool,
}

/// The lanes of the phasor sums.
pub const LANES: usize = 4;

/// [`LANES`] components side by side.
#[derive(Debug, Clone, Copy, Default)]
struct Block {
    re: [f64; LANES],
    im: [f64; LANES],
    rot_re: [f64; LANES],
    rot_im: [f64; LANES],
    m_re: [f64; LANES],
    m_im: [f64; LANES],
    z_re: [f64; LANES],
    z_im: [f64; LANES],
}

impl<'a> Phasors<'a> {
    /// Phasors at t = 0, advancing by `half` seconds per call of [`Phasors::advance`].
    pub fn new(forcing: &'a Forcing, half: f64, reseed: u64) -> Self {
        let n = forcing.omega_e.len();
        let blocks = (0..n.div_ceil(LANES))
            .map(|b| {
                // padding lanes: phasor 1, rotation 1, coefficients 0
                let mut x = Block {
                    re: [1.0; LANES],
                    rot_re: [1.0; LANES],
                    ..Block::default()
                };
                for l in 0..LANES {
                    let i = b * LANES + l;
                    if i < n {
                        let (s, c) = (forcing.omega_e[i] * half).sin_cos();
                        x.rot_re[l] = c;
                        x.rot_im[l] = s;
                        x.m_re[l] = forcing.moment[i].re;
                        x.m_im[l] = forcing.moment[i].im;
                        x.z_re[l] = forcing.zeta[i].re;
                        x.z_im[l] = forcing.zeta[i].im;
                    }
                }
                x
            })
            .collect();
        Self {
            forcing,
            blocks,
            half,
            steps: 0,
            reseed: reseed.max(1),
            #[cfg(target_arch = "x86_64")]
            avx: std::arch::is_x86_feature_detected!("avx"),
        }
    }

    /// M and ζ_eff at the current time.
    #[allow(clippy::needless_range_loop)]
    pub fn values(&self) -> (f64, f64) {
        let mut m = [0.0; LANES];
        let mut z = [0.0; LANES];
        for b in &self.blocks {
            for l in 0..LANES {
                m[l] += b.m_re[l] * b.re[l] - b.m_im[l] * b.im[l];
                z[l] += b.z_re[l] * b.re[l] - b.z_im[l] * b.im[l];
            }
        }
        (sum_lanes(&m), sum_lanes(&z))
    }

    /// Advances by one half step.
    pub fn advance(&mut self) {
        let _ = self.advance_values();
    }

    /// Advances by one half step and returns M and ζ_eff there (one pass over the arrays).
    pub fn advance_values(&mut self) -> (f64, f64) {
        self.steps += 1;
        if self.steps % self.reseed == 0 {
            let t = self.steps as f64 * self.half;
            for (i, w) in self.forcing.omega_e.iter().enumerate() {
                let (s, c) = (w * t).sin_cos();
                let b = &mut self.blocks[i / LANES];
                b.re[i % LANES] = c;
                b.im[i % LANES] = s;
            }
            return self.values();
        }
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is true only where the CPU was found to support AVX.
            return unsafe { rotate_sum_avx(&mut self.blocks) };
        }
        rotate_sum(&mut self.blocks)
    }
}

/// The rotation and sums compiled for AVX (a block's lanes in one register); without FMA the
/// arithmetic, and so the result, is that of the portable loop.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn rotate_sum_avx(blocks: &mut [Block]) -> (f64, f64) {
    rotate_sum(blocks)
}

/// Rotates every phasor by half a step and sums the moment and the effective wave.
// lane loops index several arrays with one lane number: the form the vectoriser wants
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn rotate_sum(blocks: &mut [Block]) -> (f64, f64) {
    let mut m = [0.0; LANES];
    let mut z = [0.0; LANES];
    // one statement per lane-wide operation, so that each becomes one vector instruction;
    // two sets of sums (even and odd blocks) halve the chain of dependent additions
    let mut m2 = [0.0; LANES];
    let mut z2 = [0.0; LANES];
    let mut pairs = blocks.chunks_exact_mut(2);
    for pair in &mut pairs {
        let (a, b) = pair.split_at_mut(1);
        rotate_add(&mut a[0], &mut m, &mut z);
        rotate_add(&mut b[0], &mut m2, &mut z2);
    }
    for b in pairs.into_remainder() {
        rotate_add(b, &mut m, &mut z);
    }
    for l in 0..LANES {
        m[l] += m2[l];
        z[l] += z2[l];
    }
    (sum_lanes(&m), sum_lanes(&z))
}

/// One block: its phasors rotated by half a step, their moment and effective wave added.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn rotate_add(b: &mut Block, m: &mut [f64; LANES], z: &mut [f64; LANES]) {
    let mut r2 = [0.0; LANES];
    let mut s2 = [0.0; LANES];
    for l in 0..LANES {
        r2[l] = b.re[l] * b.rot_re[l] - b.im[l] * b.rot_im[l];
    }
    for l in 0..LANES {
        s2[l] = b.re[l] * b.rot_im[l] + b.im[l] * b.rot_re[l];
    }
    b.re = r2;
    b.im = s2;
    for l in 0..LANES {
        m[l] += b.m_re[l] * r2[l] - b.m_im[l] * s2[l];
    }
    for l in 0..LANES {
        z[l] += b.z_re[l] * r2[l] - b.z_im[l] * s2[l];
    }
}

fn sum_lanes(x: &[f64; LANES]) -> f64 {
    (x[0] + x[1]) + (x[2] + x[3])
}

/// The largest |ζ_eff| of a forcing at the whole steps 0, dt, …, `steps` dt (by the phasors
/// of the simulation, without the ramp).
pub fn effective_wave_extreme(forcing: &Forcing, dt: f64, steps: u64) -> f64 {
    let mut p = Phasors::new(forcing, dt, 2000);
    let mut m = p.values().1.abs();
    for _ in 0..steps {
        m = m.max(p.advance_values().1.abs());
    }
    m
}

/// How a realisation is run (docs/models/roll_sim.md §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// Time step, s.
    pub dt: f64,
    /// Ramp duration t_r, s (0: none).
    pub ramp_s: f64,
    /// Statistics window after the ramp, s.
    pub duration_s: f64,
    /// Initial heel, rad.
    pub initial_roll_rad: f64,
    /// Initial roll rate φ̇_0, rad/s (a run started from a measured state; else 0).
    pub initial_rate_rad_s: f64,
    /// Risk threshold φ_c, rad.
    pub capsize_rad: f64,
    /// Stop angle, rad.
    pub stop_rad: f64,
    /// Steps between exact re-seeds of the phasors.
    pub reseed: u64,
}

/// One time step of a recorded series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time from the start, s.
    pub t: f64,
    /// Wave elevation at midship (with the ramp), m — filled by the caller when wanted.
    pub zeta_eff: f64,
    /// Exciting moment (with the ramp), N·m.
    pub moment: f64,
    /// Roll, rad.
    pub phi: f64,
    /// Roll rate, rad/s.
    pub phi_dot: f64,
}

/// What one realisation gave.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Largest |φ| in the window (the stop angle for a run stopped there), rad.
    pub max_rad: f64,
    /// |φ| reached the risk threshold (or the stop angle).
    pub capsized: bool,
    /// When the stop angle was reached, s from t = 0.
    pub capsize_time_s: Option<f64>,
    /// RMS roll over the window (up to the stop), rad.
    pub rms_rad: f64,
    /// Zero up-crossings of φ in the window.
    pub cycles: u64,
    /// Steps at which |ζ_eff| / amplitude was held at the clip.
    pub clipped_steps: u64,
    /// The recorded series (every `record_every` steps), when asked for.
    pub series: Vec<Sample>,
}

/// The half-cosine ramp: 0 at t = 0, 1 from t_r on \[S\] (docs/models/roll_sim.md §4).
///
/// # Formula
/// ```text
/// r(t) = (1 − cos(π t / t_r)) / 2 for t < t_r, else 1
/// ```
pub fn ramp(t: f64, t_r: f64) -> f64 {
    if t_r <= 0.0 || t >= t_r {
        1.0
    } else {
        0.5 * (1.0 - (PI * t / t_r).cos())
    }
}

/// Runs one realisation of the roll equation by classical RK4 \[S\] (docs/models/roll_sim.md
/// §2, §4), recording every `record_every` steps when given.
///
/// # Formula
/// ```text
/// (I+A) φ̈ + B1 φ̇ + B2 φ̇|φ̇| + Δg GZ(φ, r ζ_eff) = r M,   r the ramp
/// ```
///
/// # Errors
/// A time step or duration that is not positive, a stop angle below the risk threshold.
pub fn simulate(
    model: &RollModel,
    forcing: &Forcing,
    s: &RunSettings,
    record_every: Option<u64>,
) -> Result<RunResult, ModelError> {
    simulate_until(model, forcing, s, record_every, &AtomicBool::new(false))
}

impl RunSettings {
    /// A positive time step, duration and capsize angle, and a stop angle not below the
    /// capsize angle.
    fn check(&self) -> Result<(), ModelError> {
        positive(Quantity::TimeStep, self.dt)?;
        positive(Quantity::Duration, self.duration_s)?;
        positive(Quantity::CapsizeAngle, self.capsize_rad)?;
        if self.stop_rad.is_nan() || self.stop_rad < self.capsize_rad {
            return Err(ModelError::new(
                Quantity::CapsizeAngle,
                format!(
                    "the stop angle ({:.1}°) must not be below the risk threshold ({:.1}°)",
                    self.stop_rad.to_degrees(),
                    self.capsize_rad.to_degrees()
                ),
            ));
        }
        Ok(())
    }
}

/// A run of [`simulate_until`] looks at its stop flag every this many time steps (and at
/// the first): about 40 ms of work for a 200-component sea on one core.
pub const STOP_CHECK_STEPS: u64 = 1 << 16;

/// [`simulate`] that gives up when `stop` is set (looked at every [`STOP_CHECK_STEPS`]
/// steps), so that a front end can interrupt a long study.
///
/// # Errors
/// As [`simulate`]; and a [`Quantity::Duration`] error "interrupted" when stopped.
pub fn simulate_until(
    model: &RollModel,
    forcing: &Forcing,
    s: &RunSettings,
    record_every: Option<u64>,
    stop: &AtomicBool,
) -> Result<RunResult, ModelError> {
    s.check()?;
    let end = s.ramp_s.max(0.0) + s.duration_s;
    let n = (end / s.dt).ceil() as u64;
    let first_window = (s.ramp_s.max(0.0) / s.dt).ceil() as u64;
    // The forcing depends on time only: the phasors advance by whole steps and the value at
    // the half step is the four-point midpoint interpolant of the whole steps around it,
    // (9 (f_n + f_n+1) − (f_n−1 + f_n+2)) / 16, whose relative error for a component of
    // encounter frequency ω is 1 − (9 cos(ωh/2) − cos(3ωh/2))/8 ≈ (3/128) (ωh)⁴ (docs/models/roll_sim.md §4).
    let mut p = Phasors::new(forcing, s.dt, s.reseed);
    let (i, b1, b2, w) = (model.inertia, model.b1, model.b2, model.weight);
    let mut clipped = 0u64;
    // the clip is counted once per step, at its first stage
    let accel = |phi: f64, v: f64, (m, z): (f64, f64), r: f64| {
        let (gz, c) = model.righting.gz(phi, r * z);
        ((r * m - b1 * v - b2 * v * v.abs() - w * gz) / i, c)
    };
    let (mut phi, mut v) = (s.initial_roll_rad, s.initial_rate_rad_s);
    let mut fm1 = forcing.at(-s.dt);
    let mut f0 = p.values();
    let mut f1 = p.advance_values();
    let mut out = RunResult {
        max_rad: 0.0,
        capsized: false,
        capsize_time_s: None,
        rms_rad: 0.0,
        cycles: 0,
        clipped_steps: 0,
        series: Vec::new(),
    };
    let (mut sum2, mut count) = (0.0, 0u64);
    let record = |out: &mut RunResult, step: u64, phi: f64, v: f64, (m, z): (f64, f64)| {
        if let Some(e) = record_every {
            if step % e.max(1) == 0 {
                let t = step as f64 * s.dt;
                let r = ramp(t, s.ramp_s);
                out.series.push(Sample {
                    t,
                    zeta_eff: r * z,
                    moment: r * m,
                    phi,
                    phi_dot: v,
                });
            }
        }
    };
    record(&mut out, 0, phi, v, f0);
    for step in 0..n {
        if step % STOP_CHECK_STEPS == 0 && stop.load(Ordering::Relaxed) {
            return Err(ModelError::new(
                Quantity::Duration,
                "interrupted: the run was stopped before its end",
            ));
        }
        let t = step as f64 * s.dt;
        let h = s.dt;
        let f2 = p.advance_values();
        let fh = (
            (9.0 * (f0.0 + f1.0) - (fm1.0 + f2.0)) / 16.0,
            (9.0 * (f0.1 + f1.1) - (fm1.1 + f2.1)) / 16.0,
        );
        let (r0, rh, r1) = (
            ramp(t, s.ramp_s),
            ramp(t + h / 2.0, s.ramp_s),
            ramp(t + h, s.ramp_s),
        );
        let k1p = v;
        let (k1v, c) = accel(phi, v, f0, r0);
        clipped += u64::from(c);
        let k2p = v + h / 2.0 * k1v;
        let k2v = accel(phi + h / 2.0 * k1p, k2p, fh, rh).0;
        let k3p = v + h / 2.0 * k2v;
        let k3v = accel(phi + h / 2.0 * k2p, k3p, fh, rh).0;
        let k4p = v + h * k3v;
        let k4v = accel(phi + h * k3p, k4p, f1, r1).0;
        let last = phi;
        phi += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        record(&mut out, step + 1, phi, v, f1);
        (fm1, f0, f1) = (f0, f1, f2);
        if !phi.is_finite() || phi.abs() >= s.stop_rad {
            out.capsized = true;
            out.max_rad = s.stop_rad;
            out.capsize_time_s = Some(t + h);
            break;
        }
        if step + 1 > first_window {
            out.max_rad = out.max_rad.max(phi.abs());
            sum2 += phi * phi;
            count += 1;
            if last < 0.0 && phi >= 0.0 {
                out.cycles += 1;
            }
        }
    }
    if !out.capsized {
        out.capsized = out.max_rad >= s.capsize_rad;
    }
    out.rms_rad = if count > 0 {
        (sum2 / count as f64).sqrt()
    } else {
        0.0
    };
    out.clipped_steps = clipped;
    Ok(out)
}

/// The RMS roll of the linearised equation (GM φ, b2 = 0, no GZ variation, ζ_r held) in a sea
/// state, integrated over [ω_lo, ω_hi] by composite Simpson on `n` points (odd) of the
/// continuous spectrum; `moment(ω, k, ω_e)` is the moment per unit wave amplitude \[S\]
/// (docs/models/roll_sim.md §5).
///
/// # Formula
/// ```text
/// σ² = ∫ S(ω) |M_c(ω)|² / [ (C44 − (I+A) ω_e²)² + (B1 ω_e)² ] dω,   C44 = Δg GM
/// ```
///
/// # Errors
/// An empty range or fewer than three points.
pub fn linear_rms(
    model: &RollModel,
    sea: &SeaState,
    (lo, hi): (f64, f64),
    n: usize,
    speed_m_s: f64,
    cos_mu: f64,
    moment: impl Fn(f64, f64, f64) -> Complex64,
) -> Result<f64, ModelError> {
    let grid = super::waves::Grid::simpson(lo, hi, n.max(3) | 1)?;
    let c44 = model.weight * model.righting.gm();
    let var: f64 = grid
        .omega
        .iter()
        .zip(&grid.weight)
        .map(|(&w, &wt)| {
            let k = w * w / G;
            let we = w - k * speed_m_s * cos_mu;
            let den = (c44 - model.inertia * we * we).powi(2) + (model.b1 * we).powi(2);
            wt * sea.density(w) * moment(w, k, we).norm_sqr() / den
        })
        .sum();
    Ok(var.sqrt())
}

#[cfg(test)]
#[path = "tests/roll_sim.rs"]
mod tests;
