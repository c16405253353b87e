//! Capsize risk from simulated maximum roll angles (McTaggart & de Kat; docs/models/capsize.md):
//! Gumbel fits per condition, duration scaling, conditional capsize probability, sample-size
//! error, scaling of unsimulated lower wave heights, aggregation and annual conversion.

use super::long_term::solve_decreasing;
use super::{ModelError, Quantity, Share};
use std::f64::consts::PI;

/// The individual risk a year above which IMO's Formal Safety Assessment guidelines take a
/// risk to crew as intolerable (MSC-MEPC.2/Circ.12/Rev.2, appendix 4): 10⁻³. Drawn on the
/// exceedance chart for orientation: the annual capsize probability bounds the individual
/// risk of capsize to a crew member from above (docs/models/capsize.md §5, the chart's levels \[E\]).
pub const RISK_INTOLERABLE_PER_YEAR: f64 = 1e-3;

/// The individual risk a year below which the same guidelines take a risk as negligible:
/// 10⁻⁶.
pub const RISK_NEGLIGIBLE_PER_YEAR: f64 = 1e-6;

/// Euler–Mascheroni constant as the study used it.
const EULER: f64 = 0.5772;

/// How the Gumbel distribution is fitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitMethod {
    /// The study's least squares on the Gumbel plot over the fit range (default).
    LsqStudy {
        /// Apply the study's small-sample correction a = â (1 − 0.64/√N).
        bias_correction: bool,
    },
    /// Maximum likelihood on all samples.
    Mle,
}

/// Fit settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitSettings {
    /// Method.
    pub method: FitMethod,
    /// Fit the samples within this many degrees of the largest (0 = all).
    pub upper_range_deg: f64,
    /// At least this many samples (≥ 3) are fitted.
    pub min_points: usize,
}

/// A Gumbel distribution of the maximum roll angle in the simulation duration (degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gumbel {
    /// Location b, deg.
    pub b: f64,
    /// Scale a, deg.
    pub a: f64,
}

impl Gumbel {
    /// F(X) = exp(−exp(−(X − b)/a)) \[S\] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// F(X) = exp(−exp(−(X − b)/a))
    /// ```
    pub fn cdf(&self, x: f64) -> f64 {
        (-(-(x - self.b) / self.a).exp()).exp()
    }
    /// Mean b + 0.5772 a \[S\] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// mean = b + 0.5772 a
    /// ```
    pub fn mean(&self) -> f64 {
        self.b + EULER * self.a
    }
    /// Standard deviation π a / √6 \[S\] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// sd = π a / √6
    /// ```
    pub fn sd(&self) -> f64 {
        PI * self.a / 6f64.sqrt()
    }
    /// The distribution of the maximum over `ratio` = D / D_s times the duration \[S\]
    /// (docs/models/capsize.md):
    /// F_D = F^(D/D_s), i.e. b_D = b + a ln(D/D_s), same scale.
    ///
    /// # Formula
    /// ```text
    /// b_D = b + a ln(D/D_s),  a unchanged   (F_D = F^(D/D_s))
    /// ```
    pub fn for_duration(&self, ratio: f64) -> Gumbel {
        Gumbel {
            b: self.b + self.a * ratio.ln(),
            a: self.a,
        }
    }
    /// Scales both parameters: the study's linear-response assumption for unsimulated lower Hs
    /// \[S\] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// a' = a Hs/Hs_sim,  b' = b Hs/Hs_sim
    /// ```
    pub fn scaled(&self, f: f64) -> Gumbel {
        Gumbel {
            b: self.b * f,
            a: self.a * f,
        }
    }
}

/// The maxima of a condition sorted ascending.
///
/// # Errors
/// Fewer than 3 samples.
fn sorted(samples: &[f64]) -> Result<Vec<f64>, ModelError> {
    let n = samples.len();
    if n < 3 {
        return Err(ModelError::new(
            Quantity::Samples,
            format!("a condition needs at least 3 samples, found {n}"),
        ));
    }
    let mut x = samples.to_vec();
    x.sort_by(f64::total_cmp);
    Ok(x)
}

/// Fits a Gumbel distribution to the maxima of one condition (≥ 3 samples) \[S\]
/// (docs/models/capsize.md): the study's least squares on the Gumbel plot, or maximum likelihood.
///
/// # Formula
/// ```text
/// lsq-study: y_i = −ln(−ln(i/(N+1))) regressed on X_i over the fit range, y = (X − b)/â,
/// a = â (1 − 0.64/√N);   mle: a = X̄ − Σ X e^(−X/a)/Σ e^(−X/a),  b = −a ln(mean e^(−X/a))
/// ```
///
/// # Errors
/// Fewer than 3 samples, or samples that are all equal.
pub fn fit(samples: &[f64], s: &FitSettings) -> Result<Gumbel, ModelError> {
    let x = sorted(samples)?;
    let n = x.len();
    if x[n - 1] == x[0] {
        return Err(ModelError::new(
            Quantity::Samples,
            "all samples of the condition are equal; no scale can be fitted",
        ));
    }
    match s.method {
        FitMethod::LsqStudy { bias_correction } => {
            lsq_fit(&x, fit_range(&x, s), n, bias_correction)
        }
        FitMethod::Mle => {
            // a solves a = mean − Σ x e^{−x/a} / Σ e^{−x/a}; b = −a ln(mean e^{−x/a}).
            let mean = x.iter().sum::<f64>() / n as f64;
            let x0 = x[0];
            let weighted = |a: f64| {
                let (num, den) = x.iter().fold((0.0, 0.0), |acc, v| {
                    let w = (-(v - x0) / a).exp();
                    (acc.0 + v * w, acc.1 + w)
                });
                num / den
            };
            // g(a) = mean − weighted(a) − a decreases from mean − min > 0 at a → 0.
            let g = |a: f64| {
                if a <= 0.0 {
                    mean - x0
                } else {
                    mean - weighted(a) - a
                }
            };
            let spread = x[n - 1] - x0;
            let a = solve_decreasing(g, spread)?;
            let s = x.iter().map(|v| (-(v - x0) / a).exp()).sum::<f64>() / n as f64;
            Ok(Gumbel {
                b: x0 - a * s.ln(),
                a,
            })
        }
    }
}

/// Capsize probability of one condition in the exposure duration and its sample-size
/// standard deviation (docs/models/capsize.md): P = 1 − exp(−exp(−(φ_c − b_D)/a)), var(b) ≈ 1.16
/// a²/N, var(a) ≈ 1.45 a²/N (the seed's Monte-Carlo estimates), propagated linearly.
///
/// # Formula
/// ```text
/// P = 1 − exp(−exp(−(φ_c − b_D)/a)),  b_D = b + a ln(D/D_s),
/// var(P) = (∂P/∂b)² 1.16 a²/N + (∂P/∂a)² 1.45 a²/N
/// ```
pub fn capsize_probability(
    g: &Gumbel,
    capsize_angle: f64,
    duration_ratio: f64,
    n_samples: usize,
) -> (f64, f64) {
    let gd = g.for_duration(duration_ratio);
    let z = (capsize_angle - gd.b) / gd.a;
    let e = (-z).exp();
    let p = -(-e).exp_m1();
    let dens = (-e).exp() * e; // −dP/dz
    let dp_db = dens / gd.a;
    let dp_da = dens * (z + duration_ratio.ln()) / gd.a;
    let n = n_samples as f64;
    let var = dp_db * dp_db * 1.16 * g.a * g.a / n + dp_da * dp_da * 1.45 * g.a * g.a / n;
    (p, var.sqrt())
}

/// Annual probability from the probability per exposure: 1 − (1 − P)^(8766 f_sea / D) \[S\]
/// (docs/models/capsize.md).
///
/// # Formula
/// ```text
/// P_year = 1 − (1 − P)^(8766 f_sea / D)
/// ```
///
/// # Examples
/// ```
/// use seakeep::models::capsize::annual;
/// // the study: 2e-7 per hour at 33 % time at sea is about 6e-4 per year
/// let p = annual(2e-7, 0.33, 1.0);
/// assert!((p - 5.8e-4).abs() < 1e-5);
/// ```
pub fn annual(p_exposure: f64, fraction_at_sea: f64, exposure_h: f64) -> f64 {
    let n = 8766.0 * fraction_at_sea / exposure_h;
    -((-p_exposure).ln_1p() * n).exp_m1()
}

#[cfg(test)]
#[path = "tests/capsize.rs"]
mod tests;

/// One condition (indices into speeds, headings, Hs rows, Tp columns).
pub type Key = (usize, usize, usize, usize);

/// Maxima below this are "no roll": a condition whose maxima all lie below it has P = 0 (deg).
pub const ZERO_ROLL_DEG: f64 = 0.01;

/// What one condition's maxima allow (docs/models/capsize.md §2a): a Gumbel fit, the samples'
/// own frequencies, or nothing because they never rolled.
#[derive(Debug, Clone, PartialEq)]
pub enum Fitted {
    /// A Gumbel fit (or its Hs scaling) of the maxima in the simulation duration.
    Gumbel(Gumbel),
    /// Too few distinct maxima below the stop angle in the fit range: the samples' own
    /// exceedance frequencies, sorted ascending.
    Empirical(Vec<f64>),
    /// Every maximum below 0.01°: P(C | c) = 0 and Q_c ≡ 0.
    Zero,
}

/// A condition's fit, its capsize probability in the exposure and the probability's
/// sample-size standard deviation.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionFit {
    /// The fit.
    pub fitted: Fitted,
    /// P(C_D | c).
    pub p: f64,
    /// Its standard deviation.
    pub sd: f64,
}

/// Limits of a condition's fit: the capsize angle φ_c, the stop angle of the simulations
/// (samples at or above it are runs that capsized) and D/D_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// φ_c, deg.
    pub capsize_deg: f64,
    /// Stop angle, deg (≥ φ_c).
    pub stop_deg: f64,
    /// D / D_s.
    pub duration_ratio: f64,
}

/// The indices (into the sorted maxima) of the fit range of the study's least squares: the
/// samples within `upper_range_deg` of the largest (0 = all), at least min(min_points, N).
fn fit_range(x: &[f64], s: &FitSettings) -> usize {
    let n = x.len();
    let largest = x[n - 1];
    let mut start = if s.upper_range_deg > 0.0 {
        x.iter()
            .position(|v| *v >= largest - s.upper_range_deg)
            .unwrap_or(0)
    } else {
        0
    };
    let min_pts = s.min_points.min(n);
    if n - start < min_pts {
        start = n - min_pts;
    }
    start
}

/// Evaluates one condition's maxima with the rules that hold for every sample source \[S\]
/// (docs/models/capsize.md §2a): all maxima below 0.01° → P = 0 (`Zero`); samples at or above
/// the stop angle are capsized runs — they count in N and in the plotting positions of the
/// others but are not fitted; fewer than 3 distinct maxima below the stop angle in the final
/// fit range → `Empirical`; otherwise the Gumbel fit of [`fit`] on the maxima below the stop
/// angle. `mle` with capsized runs is `Empirical` too (the likelihood of stopped runs is not
/// that of their recorded maxima).
///
/// # Formula
/// ```text
/// empirical:  p = n_c/N (n_c: maxima ≥ φ_c),  P_D = 1 − (1 − p)^(D/D_s),
///             sd_D = (D/D_s) (1 − p)^(D/D_s − 1) √(p(1 − p)/N)
/// ```
///
/// # Errors
/// Fewer than 3 samples; a Gumbel fit that fails.
pub fn evaluate_condition(
    samples: &[f64],
    s: &FitSettings,
    lim: &Limits,
) -> Result<ConditionFit, ModelError> {
    let x = sorted(samples)?;
    let n = x.len();
    if x[n - 1] < ZERO_ROLL_DEG {
        return Ok(ConditionFit {
            fitted: Fitted::Zero,
            p: 0.0,
            sd: 0.0,
        });
    }
    let capsized = x.iter().filter(|v| **v >= lim.stop_deg).count();
    let start = match s.method {
        FitMethod::LsqStudy { .. } => fit_range(&x, s),
        FitMethod::Mle => 0,
    };
    let mut below: Vec<f64> = x[start.min(n - capsized)..n - capsized]
        .iter()
        .copied()
        .filter(|v| *v < lim.stop_deg)
        .collect();
    below.dedup();
    let empirical = below.len() < 3 || (capsized > 0 && s.method == FitMethod::Mle);
    if empirical {
        let nc = x.iter().filter(|v| **v >= lim.capsize_deg).count() as f64;
        let nf = n as f64;
        let p = nc / nf;
        let r = lim.duration_ratio;
        let pd = -((-p).ln_1p() * r).exp_m1();
        let sd = if p < 1.0 {
            r * (1.0 - p).powf(r - 1.0) * (p * (1.0 - p) / nf).sqrt()
        } else {
            0.0
        };
        return Ok(ConditionFit {
            fitted: Fitted::Empirical(x),
            p: pd,
            sd,
        });
    }
    let g = match s.method {
        FitMethod::LsqStudy { bias_correction } => {
            lsq_fit(&x[..n - capsized], start, n, bias_correction)?
        }
        FitMethod::Mle => fit(&x, s)?,
    };
    let (p, sd) = capsize_probability(&g, lim.capsize_deg, lim.duration_ratio, n);
    Ok(ConditionFit {
        fitted: Fitted::Gumbel(g),
        p,
        sd,
    })
}

/// The study's least squares on the sorted maxima `x[start..m]` of a condition of `n` (the
/// top `n − m` are runs that capsized): plotting positions i/(n+1) of the whole condition.
fn lsq_fit(x: &[f64], start: usize, n: usize, bias_correction: bool) -> Result<Gumbel, ModelError> {
    let pts: Vec<(f64, f64)> = (start..x.len())
        .map(|i| {
            let f = (i + 1) as f64 / (n + 1) as f64;
            (x[i], -(-f.ln()).ln())
        })
        .collect();
    least_squares(&pts, n, bias_correction)
}

/// Least squares of y on X, y = (X − b)/â, with the study's a = â (1 − 0.64/√N).
fn least_squares(
    pts: &[(f64, f64)],
    n: usize,
    bias_correction: bool,
) -> Result<Gumbel, ModelError> {
    let m = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 / m, a.1 + p.1 / m));
    let (sxx, sxy) = pts.iter().fold((0.0, 0.0), |a, p| {
        (a.0 + (p.0 - mx).powi(2), a.1 + (p.0 - mx) * (p.1 - my))
    });
    if sxx <= 0.0 || sxy <= 0.0 {
        return Err(ModelError::new(
            Quantity::Samples,
            "the samples in the fit range are all equal; widen fit_upper_range_deg",
        ));
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let a_hat = 1.0 / slope;
    let b = -intercept * a_hat;
    let a = if bias_correction {
        a_hat * (1.0 - 0.64 / (n as f64).sqrt())
    } else {
        a_hat
    };
    Ok(Gumbel { b, a })
}

impl Fitted {
    /// Q_c(φ): the probability that the maximum in the exposure exceeds φ \[S\] (docs/models/capsize.md
    /// §2a): 1 − F_D(φ) for a Gumbel, 1 − (1 − q(φ))^(D/D_s) with q(φ) the share of maxima
    /// ≥ φ for an empirical condition, 0 for `Zero`.
    pub fn exceedance(&self, phi: f64, duration_ratio: f64) -> f64 {
        match self {
            Fitted::Gumbel(g) => {
                let gd = g.for_duration(duration_ratio);
                -(-(-(phi - gd.b) / gd.a).exp()).exp_m1()
            }
            Fitted::Empirical(x) => {
                let q = x.iter().filter(|v| **v >= phi).count() as f64 / x.len() as f64;
                -((-q).ln_1p() * duration_ratio).exp_m1()
            }
            Fitted::Zero => 0.0,
        }
    }
    /// The Gumbel, when there is one.
    pub fn gumbel(&self) -> Option<&Gumbel> {
        match self {
            Fitted::Gumbel(g) => Some(g),
            _ => None,
        }
    }
}

/// Everything the risk aggregation needs.
#[derive(Debug, Clone)]
pub struct RiskCase {
    /// Speeds (kn) and probabilities (summing to 1).
    pub speeds: Vec<Share>,
    /// Headings (deg) and probabilities (summing to 1).
    pub headings: Vec<Share>,
    /// Hs rows, m, ascending.
    pub hs: Vec<f64>,
    /// Tp columns, s.
    pub tp: Vec<f64>,
    /// Scatter probabilities p\[hs\]\[tp\], summing to 1.
    pub p: Vec<Vec<f64>>,
    /// Samples (max roll, deg) by condition.
    pub samples: std::collections::BTreeMap<Key, Vec<f64>>,
    /// Fit settings.
    pub fit: FitSettings,
    /// Capsize angle φ_c, deg.
    pub capsize_angle: f64,
    /// Stop angle of the simulations, deg: samples at or above it are runs that capsized.
    pub stop_angle: f64,
    /// Simulation duration D_s, h.
    pub simulation_h: f64,
    /// Exposure duration D, h.
    pub exposure_h: f64,
    /// Fraction of the time at sea.
    pub fraction_at_sea: f64,
}

/// A fitted or scaled condition.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionRisk {
    /// The condition.
    pub key: Key,
    /// Samples of the condition (of its source when scaled).
    pub n: usize,
    /// The fit of the maximum in the simulation duration.
    pub fitted: Fitted,
    /// P(C_D | c).
    pub p_capsize: f64,
    /// Its sample-size standard deviation.
    pub p_capsize_sd: f64,
    /// Scaled from a higher simulated Hs (its Hs index) rather than fitted.
    pub scaled_from: Option<usize>,
    /// p_V p_μ p(Hs, Tp).
    pub weight: f64,
}

/// The result of the risk aggregation.
#[derive(Debug, Clone, PartialEq)]
pub struct Risk {
    /// Conditions, fitted and scaled.
    pub conditions: Vec<ConditionRisk>,
    /// P(C_D).
    pub exposure: f64,
    /// Its standard deviation.
    pub exposure_sd: f64,
    /// Annual probability.
    pub annual: f64,
}

/// Problems found while aggregating: conditions with too few samples, cells without samples
/// or a scalable fit, fit failures.
#[derive(Debug, Clone, PartialEq)]
pub struct RiskProblems {
    /// Conditions with 1 or 2 samples.
    pub too_few: Vec<(Key, usize)>,
    /// Cells with probability and neither samples nor a scalable higher-Hs fit.
    pub missing: Vec<Key>,
    /// Cells whose nearest simulated higher Hs is empirical (the Hs it is, as an index).
    pub empirical_source: Vec<(Key, usize)>,
    /// Fit failures.
    pub failed: Vec<(Key, String)>,
}

impl RiskCase {
    /// The limits of the conditions' fits.
    pub fn limits(&self) -> Limits {
        Limits {
            capsize_deg: self.capsize_angle,
            stop_deg: self.stop_angle,
            duration_ratio: self.exposure_h / self.simulation_h,
        }
    }

    /// Fits, scales and aggregates \[S\] (docs/models/capsize.md): P(C_D) = Σ p_V p_μ p(Hs,Tp) P(C_D|c),
    /// var = Σ (p_V p_μ p)² var(P(C_D|c)), annual conversion.
    ///
    /// # Errors
    /// Every condition that cannot be evaluated.
    pub fn evaluate(&self) -> Result<Risk, RiskProblems> {
        let lim = self.limits();
        let ratio = lim.duration_ratio;
        let mut probs = RiskProblems {
            too_few: Vec::new(),
            missing: Vec::new(),
            empirical_source: Vec::new(),
            failed: Vec::new(),
        };
        let mut fitted: std::collections::BTreeMap<Key, (ConditionFit, usize)> =
            std::collections::BTreeMap::new();
        for (k, s) in &self.samples {
            if s.len() < 3 {
                probs.too_few.push((*k, s.len()));
                continue;
            }
            match evaluate_condition(s, &self.fit, &lim) {
                Ok(f) => {
                    fitted.insert(*k, (f, s.len()));
                }
                Err(e) => probs.failed.push((*k, e.message)),
            }
        }
        let mut conditions = Vec::new();
        for (
            iv,
            Share {
                probability: pv, ..
            },
        ) in self.speeds.iter().enumerate()
        {
            for (
                ih,
                Share {
                    probability: ph, ..
                },
            ) in self.headings.iter().enumerate()
            {
                for (k, hs) in self.hs.iter().enumerate() {
                    for (l, _) in self.tp.iter().enumerate() {
                        let key = (iv, ih, k, l);
                        let w = pv * ph * self.p[k][l];
                        let (fit, n, from) = if let Some((f, n)) = fitted.get(&key) {
                            (f.clone(), *n, None)
                        } else if w > 0.0 && !self.samples.contains_key(&key) {
                            let source = (k + 1..self.hs.len())
                                .find_map(|k2| fitted.get(&(iv, ih, k2, l)).map(|f| (k2, f)));
                            match source {
                                Some((k2, (f, n))) => match &f.fitted {
                                    Fitted::Gumbel(g) => {
                                        let g = g.scaled(hs / self.hs[k2]);
                                        let (p, sd) =
                                            capsize_probability(&g, self.capsize_angle, ratio, *n);
                                        (
                                            ConditionFit {
                                                fitted: Fitted::Gumbel(g),
                                                p,
                                                sd,
                                            },
                                            *n,
                                            Some(k2),
                                        )
                                    }
                                    Fitted::Zero => (f.clone(), *n, Some(k2)),
                                    Fitted::Empirical(_) => {
                                        probs.empirical_source.push((key, k2));
                                        continue;
                                    }
                                },
                                None => {
                                    probs.missing.push(key);
                                    continue;
                                }
                            }
                        } else {
                            continue;
                        };
                        conditions.push(ConditionRisk {
                            key,
                            n,
                            fitted: fit.fitted,
                            p_capsize: fit.p,
                            p_capsize_sd: fit.sd,
                            scaled_from: from,
                            weight: w,
                        });
                    }
                }
            }
        }
        if !probs.too_few.is_empty()
            || !probs.missing.is_empty()
            || !probs.failed.is_empty()
            || !probs.empirical_source.is_empty()
        {
            return Err(probs);
        }
        let exposure: f64 = conditions.iter().map(|c| c.weight * c.p_capsize).sum();
        let var: f64 = conditions
            .iter()
            .map(|c| (c.weight * c.p_capsize_sd).powi(2))
            .sum();
        Ok(Risk {
            exposure,
            exposure_sd: var.sqrt(),
            annual: annual(exposure, self.fraction_at_sea, self.exposure_h),
            conditions,
        })
    }

    /// Exceedance probability of a roll angle in the exposure duration, Σ w_c Q_c(φ) \[S\]
    /// (docs/models/capsize.md).
    pub fn exceedance(&self, risk: &Risk, phi: f64) -> f64 {
        let ratio = self.exposure_h / self.simulation_h;
        risk.conditions
            .iter()
            .map(|c| c.weight * c.fitted.exceedance(phi, ratio))
            .sum()
    }
}
