//! Capsize risk from simulated maximum roll angles (McTaggart & de Kat; docs/models/capsize.md):
//! Gumbel fits per condition, duration scaling, conditional capsize probability, sample-size
//! error, scaling of unsimulated lower wave heights, aggregation and annual conversion.

use super::long_term::solve_decreasing;
use super::{ModelError, Quantity};
use std::f64::consts::PI;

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
    /// F(X) = exp(−exp(−(X − b)/a)) [S] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// F(X) = exp(−exp(−(X − b)/a))
    /// ```
    pub fn cdf(&self, x: f64) -> f64 {
        (-(-(x - self.b) / self.a).exp()).exp()
    }
    /// Mean b + 0.5772 a [S] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// mean = b + 0.5772 a
    /// ```
    pub fn mean(&self) -> f64 {
        self.b + EULER * self.a
    }
    /// Standard deviation π a / √6 [S] (docs/models/capsize.md).
    ///
    /// # Formula
    /// ```text
    /// sd = π a / √6
    /// ```
    pub fn sd(&self) -> f64 {
        PI * self.a / 6f64.sqrt()
    }
    /// The distribution of the maximum over `ratio` = D / D_s times the duration [S]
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
    /// [S] (docs/models/capsize.md).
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

/// Fits a Gumbel distribution to the maxima of one condition (≥ 3 samples) [S]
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
    let n = samples.len();
    if n < 3 {
        return Err(ModelError::new(
            Quantity::Samples,
            format!("a condition needs at least 3 samples, found {n}"),
        ));
    }
    let mut x: Vec<f64> = samples.to_vec();
    x.sort_by(f64::total_cmp);
    if x[n - 1] == x[0] {
        return Err(ModelError::new(
            Quantity::Samples,
            "all samples of the condition are equal; no scale can be fitted",
        ));
    }
    match s.method {
        FitMethod::LsqStudy { bias_correction } => {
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
            // y_i = −ln(−ln F_i), F_i = i/(N+1), on X_i over the fit range
            let pts: Vec<(f64, f64)> = (start..n)
                .map(|i| {
                    let f = (i + 1) as f64 / (n + 1) as f64;
                    (x[i], -(-f.ln()).ln())
                })
                .collect();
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

/// Annual probability from the probability per exposure: 1 − (1 − P)^(8766 f_sea / D) [S]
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

/// Everything the risk aggregation needs.
#[derive(Debug, Clone)]
pub struct RiskCase {
    /// Speeds (kn) and probabilities (summing to 1).
    pub speeds: Vec<(f64, f64)>,
    /// Headings (deg) and probabilities (summing to 1).
    pub headings: Vec<(f64, f64)>,
    /// Hs rows, m.
    pub hs: Vec<f64>,
    /// Tp columns, s.
    pub tp: Vec<f64>,
    /// Scatter probabilities p[hs][tp], summing to 1.
    pub p: Vec<Vec<f64>>,
    /// Samples (max roll, deg) by condition.
    pub samples: std::collections::BTreeMap<Key, Vec<f64>>,
    /// Fit settings.
    pub fit: FitSettings,
    /// Capsize angle φ_c, deg.
    pub capsize_angle: f64,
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
    /// Gumbel of the maximum in the simulation duration.
    pub gumbel: Gumbel,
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
    /// Fit failures.
    pub failed: Vec<(Key, String)>,
}

impl RiskCase {
    /// Fits, scales and aggregates [S] (docs/models/capsize.md): P(C_D) = Σ p_V p_μ p(Hs,Tp) P(C_D|c),
    /// var = Σ (p_V p_μ p)² var(P(C_D|c)), annual conversion.
    ///
    /// # Errors
    /// Every condition that cannot be evaluated.
    pub fn evaluate(&self) -> Result<Risk, RiskProblems> {
        let ratio = self.exposure_h / self.simulation_h;
        let mut probs = RiskProblems {
            too_few: Vec::new(),
            missing: Vec::new(),
            failed: Vec::new(),
        };
        let mut fitted: std::collections::BTreeMap<Key, (Gumbel, usize)> =
            std::collections::BTreeMap::new();
        for (k, s) in &self.samples {
            if s.len() < 3 {
                probs.too_few.push((*k, s.len()));
                continue;
            }
            match fit(s, &self.fit) {
                Ok(g) => {
                    fitted.insert(*k, (g, s.len()));
                }
                Err(e) => probs.failed.push((*k, e.message)),
            }
        }
        let mut conditions = Vec::new();
        for (iv, (_, pv)) in self.speeds.iter().enumerate() {
            for (ih, (_, ph)) in self.headings.iter().enumerate() {
                for (k, hs) in self.hs.iter().enumerate() {
                    for (l, _) in self.tp.iter().enumerate() {
                        let key = (iv, ih, k, l);
                        let w = pv * ph * self.p[k][l];
                        let (g, n, from) = if let Some((g, n)) = fitted.get(&key) {
                            (*g, *n, None)
                        } else if w > 0.0 && !self.samples.contains_key(&key) {
                            match (k + 1..self.hs.len())
                                .find_map(|k2| fitted.get(&(iv, ih, k2, l)).map(|f| (k2, *f)))
                            {
                                Some((k2, (g, n))) => (g.scaled(hs / self.hs[k2]), n, Some(k2)),
                                None => {
                                    probs.missing.push(key);
                                    continue;
                                }
                            }
                        } else {
                            continue;
                        };
                        let (p, sd) = capsize_probability(&g, self.capsize_angle, ratio, n);
                        conditions.push(ConditionRisk {
                            key,
                            n,
                            gumbel: g,
                            p_capsize: p,
                            p_capsize_sd: sd,
                            scaled_from: from,
                            weight: w,
                        });
                    }
                }
            }
        }
        if !probs.too_few.is_empty() || !probs.missing.is_empty() || !probs.failed.is_empty() {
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

    /// Exceedance probability of a roll angle in the exposure duration, Σ w_c (1 − F_D,c(φ)) [S]
    /// (docs/models/capsize.md).
    pub fn exceedance(&self, risk: &Risk, phi: f64) -> f64 {
        let ratio = self.exposure_h / self.simulation_h;
        risk.conditions
            .iter()
            .map(|c| {
                c.weight * -(-(-(phi - c.gumbel.for_duration(ratio).b) / c.gumbel.a).exp()).exp_m1()
            })
            .sum()
    }
}
