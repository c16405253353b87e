//! Hydrostatics and righting arms from the hull (docs/models/hydrostatics.md §3–5): the upright
//! hydrostatic particulars over a range of draughts, the balance of a loading condition in heave
//! and trim at any heel in calm water and on a longitudinal wave, the righting arm GZ and the
//! cross-curve lever KN, the angle of deck-edge immersion, cross curves, and the table of GZ in
//! Grim's effective wave that the roll simulation interpolates.
//!
//! Units: m, m², m³, t (displacements, ρ in t/m³); angles in radians inside, the tables in
//! degrees. Trim τ is the tangent of the trim angle, bow down positive.

use super::hull::{Hull, Sums, Waterline};
use super::{ModelError, Quantity};
use rayon::prelude::*;

/// How the balance treats trim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrimMode {
    /// Balanced in heave and trim at every heel and in every wave.
    Free,
    /// The upright trim at every heel and in every wave; balanced in heave only.
    Fixed,
}

/// A static sinusoidal wave along the ship: η(x) = (H/2) cos(2π (x − x_c)/λ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LongWave {
    /// λ, m.
    pub length: f64,
    /// H, m.
    pub height: f64,
    /// x of a crest, m from the AP.
    pub crest_x: f64,
}

impl LongWave {
    /// η(x), m.
    pub fn elevation(&self, x: f64) -> f64 {
        0.5 * self.height * (2.0 * std::f64::consts::PI * (x - self.crest_x) / self.length).cos()
    }
    /// Grim's effective wave of amplitude ζ on a hull of length L (docs/models/hydrostatics.md
    /// §5): λ = L, H = 2|ζ|, the crest at x_ref for ζ ≥ 0, the trough there for ζ < 0.
    pub fn grim(zeta: f64, lpp: f64, x_ref: f64) -> Self {
        Self {
            length: lpp,
            height: 2.0 * zeta.abs(),
            crest_x: if zeta >= 0.0 {
                x_ref
            } else {
                x_ref + lpp / 2.0
            },
        }
    }
}

/// A loading condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loading {
    /// Δ, t.
    pub displacement: f64,
    /// KG, m.
    pub kg: f64,
    /// The free-surface correction FSC, m (KG_eff = KG + FSC).
    pub free_surface: f64,
    /// LCG, m from the AP (`None`: the LCB at Δ on a level keel, so that the ship floats
    /// without trim).
    pub lcg: Option<f64>,
    /// Free or fixed trim.
    pub trim: TrimMode,
}

/// A balanced waterline and the centre of buoyancy under it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Balance {
    /// d, m: the water's height above the keel point at x_ref.
    pub d: f64,
    /// τ, the tangent of the trim angle (bow down positive).
    pub tau: f64,
    /// ∇, m³.
    pub volume: f64,
    /// x_B, m from the AP.
    pub xb: f64,
    /// y_B, m (to port).
    pub yb: f64,
    /// z_B, m above the baseline.
    pub zb: f64,
    /// Newton steps taken.
    pub iterations: u32,
    /// The sums under the balanced waterline.
    pub sums: Sums,
}

/// The righting arm at one heel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Righting {
    /// Heel φ, rad.
    pub heel: f64,
    /// GZ = (z_B − KG_eff) sin φ − y_B cos φ, m.
    pub gz: f64,
    /// KN = z_B sin φ − y_B cos φ, m.
    pub kn: f64,
    /// The balance.
    pub balance: Balance,
}

/// The upright hydrostatic particulars at one draught, level keel (docs/models/hydrostatics.md
/// §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particulars {
    /// Draught d, m.
    pub draught: f64,
    /// ∇, m³.
    pub volume: f64,
    /// Δ = ρ∇, t.
    pub displacement: f64,
    /// LCB, m from the AP.
    pub lcb: f64,
    /// KB, m.
    pub kb: f64,
    /// A_WP, m².
    pub awp: f64,
    /// LCF, m from the AP.
    pub lcf: f64,
    /// I_T, m⁴.
    pub it: f64,
    /// I_L about the LCF, m⁴.
    pub il: f64,
    /// BM = I_T/∇, m.
    pub bm: f64,
    /// BM_L = I_L/∇, m.
    pub bml: f64,
    /// KM = KB + BM, m.
    pub km: f64,
    /// TPC = ρ A_WP/100, t/cm.
    pub tpc: f64,
    /// MCT1cm = Δ BM_L/(100 L), t·m/cm.
    pub mct1cm: f64,
    /// B = the largest waterline breadth, m.
    pub breadth: f64,
    /// C_B = ∇/(L B d).
    pub cb: f64,
    /// C_WP = A_WP/(L B).
    pub cwp: f64,
    /// C_M = A_M/(B_M d) at x_ref (NaN when the section at x_ref has no waterline).
    pub cm: f64,
    /// C_P = C_B/C_M.
    pub cp: f64,
}

/// Balance tolerances (docs/models/hydrostatics.md §4).
const VOLUME_TOL: f64 = 1e-9;
/// |x_B − LCG| ≤ this × L.
const LCB_TOL: f64 = 1e-7;
/// Newton steps before the balance gives up.
const MAX_ITERATIONS: u32 = 100;
/// Halvings of a Newton step in the line search.
const LINE_SEARCH: u32 = 30;
/// Bisection steps of a draught at fixed trim.
const BISECTIONS: u32 = 200;

/// A hull afloat: its length, x_ref = L/2 and the water density.
#[derive(Debug, Clone, PartialEq)]
pub struct Afloat {
    /// The hull.
    pub hull: Hull,
    /// L = Lpp, m.
    pub lpp: f64,
    /// x_ref = L/2, m.
    pub x_ref: f64,
    /// ρ, t/m³.
    pub rho: f64,
}

impl Afloat {
    /// A hull of length `lpp` in water of density `rho` (t/m³).
    ///
    /// # Errors
    /// A length or density that is not positive.
    pub fn new(hull: Hull, lpp: f64, rho: f64) -> Result<Self, ModelError> {
        super::positive(Quantity::Lpp, lpp)?;
        super::positive(Quantity::WaterDensity, rho)?;
        Ok(Self {
            hull,
            lpp,
            x_ref: lpp / 2.0,
            rho,
        })
    }

    /// The sums under the waterline (φ, d, τ, wave).
    fn sums(&self, sin: f64, cos: f64, d: f64, tau: f64, wave: Option<&LongWave>) -> Sums {
        let eta = wave.map(|w| move |x: f64| w.elevation(x));
        let f: Option<&dyn Fn(f64) -> f64> = eta.as_ref().map(|e| e as &dyn Fn(f64) -> f64);
        self.hull.sums(&Waterline {
            sin,
            cos,
            d,
            tau,
            x_ref: self.x_ref,
            wave: f,
        })
    }

    /// The range of d over which the submerged volume goes from nothing to the whole hull, at
    /// heel (sin, cos), trim τ and in `wave`.
    fn d_bracket(&self, sin: f64, cos: f64, tau: f64, wave: Option<&LongWave>) -> (f64, f64) {
        let (lo, hi) = self.hull.height_range(sin, cos);
        let mut shift_lo = f64::INFINITY;
        let mut shift_hi = f64::NEG_INFINITY;
        for x in self.hull.xs() {
            let s = tau * (x - self.x_ref) + wave.map_or(0.0, |w| w.elevation(x));
            shift_lo = shift_lo.min(s);
            shift_hi = shift_hi.max(s);
        }
        let pad = 1e-9 * (hi - lo).abs().max(1.0);
        (lo - shift_hi - pad, hi - shift_lo + pad)
    }

    /// The upright, level-keel draught at which the hull displaces `volume`.
    ///
    /// # Errors
    /// A volume the hull cannot float (not positive, or at least its closed volume).
    pub fn level_keel_draught(&self, volume: f64) -> Result<f64, ModelError> {
        self.check_volume(volume)?;
        let (d, _) = self.bisect_d(0.0, 1.0, 0.0, None, volume)?;
        Ok(d)
    }

    fn check_volume(&self, volume: f64) -> Result<(), ModelError> {
        let closed = self.hull.closed_volume();
        if !(volume.is_finite() && volume > 0.0) {
            return Err(ModelError::new(
                Quantity::Displacement,
                format!("must be a positive number, found a volume of {volume} m³"),
            ));
        }
        if volume >= closed {
            return Err(ModelError::new(
                Quantity::Displacement,
                format!(
                    "the hull cannot float it: Δ = {:.1} t needs {volume:.1} m³, and the closed hull holds {closed:.1} m³ (ρ × volume = {:.1} t)",
                    volume * self.rho,
                    closed * self.rho
                ),
            ));
        }
        Ok(())
    }

    /// d at fixed τ with the submerged volume `volume`, by bisection; its sums.
    fn bisect_d(
        &self,
        sin: f64,
        cos: f64,
        tau: f64,
        wave: Option<&LongWave>,
        volume: f64,
    ) -> Result<(f64, Sums), ModelError> {
        let (mut lo, mut hi) = self.d_bracket(sin, cos, tau, wave);
        let mut best = (hi, self.sums(sin, cos, hi, tau, wave));
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (lo + hi);
            let s = self.sums(sin, cos, mid, tau, wave);
            best = (mid, s);
            if (s.volume - volume).abs() <= 1e-14 * volume || hi - lo <= 1e-15 * hi.abs().max(1.0) {
                break;
            }
            if s.volume < volume {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if (best.1.volume - volume).abs() <= VOLUME_TOL * volume {
            Ok(best)
        } else {
            Err(ModelError::new(
                Quantity::Balance,
                format!(
                    "no draught displaces {volume:.3} m³ at heel {:.2}° (the hull holds {:.3} m³)",
                    sin.atan2(cos).to_degrees(),
                    self.hull.closed_volume()
                ),
            ))
        }
    }

    /// The particulars of the upright, level-keel waterline at draught `d`
    /// (docs/models/hydrostatics.md §3).
    ///
    /// # Errors
    /// A draught at which nothing floats (no waterplane).
    pub fn particulars(&self, d: f64) -> Result<Particulars, ModelError> {
        let s = self.sums(0.0, 1.0, d, 0.0, None);
        if !(s.volume > 0.0 && s.c > 0.0 && d > 0.0) {
            return Err(ModelError::new(
                Quantity::Draught,
                format!("no waterplane at the draught {d} m"),
            ));
        }
        let l = self.lpp;
        let v = s.volume;
        let lcf = s.xc / s.c;
        let il = s.x2c - lcf * lcf * s.c;
        let breadth = 2.0 * s.half_breadth;
        let (am, bm_mid) = self.midship(d);
        let cb = v / (l * breadth * d);
        // a midship section under water (no waterline breadth there): no C_M
        let cm = if bm_mid > 0.0 {
            am / (bm_mid * d)
        } else {
            f64::NAN
        };
        let displacement = self.rho * v;
        let kb = s.mz / v;
        let bm = s.it / v;
        let bml = il / v;
        Ok(Particulars {
            draught: d,
            volume: v,
            displacement,
            lcb: s.mx / v,
            kb,
            awp: s.c,
            lcf,
            it: s.it,
            il,
            bm,
            bml,
            km: kb + bm,
            tpc: self.rho * s.c / 100.0,
            mct1cm: displacement * bml / (100.0 * l),
            breadth,
            cb,
            cwp: s.c / (l * breadth),
            cm,
            cp: cb / cm,
        })
    }

    /// The submerged area and waterline breadth of the section at x_ref, upright at `d`, each
    /// linear between the two stations around x_ref.
    fn midship(&self, d: f64) -> (f64, f64) {
        let xs: Vec<f64> = self.hull.xs().collect();
        let at = |i: usize| {
            let s = self.hull.section(i, 0.0, 1.0, d);
            (s.area, 2.0 * s.half_breadth)
        };
        let x = self.x_ref;
        let j = xs.iter().position(|xi| *xi >= x).unwrap_or(xs.len() - 1);
        if j == 0 || xs[j] == x {
            return at(j);
        }
        let (a0, b0) = at(j - 1);
        let (a1, b1) = at(j);
        let f = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
        (a0 + f * (a1 - a0), b0 + f * (b1 - b0))
    }
}

/// A loading condition afloat: the targets of its balance and its upright state.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// The hull afloat.
    pub afloat: Afloat,
    /// The loading.
    pub loading: Loading,
    /// The target volume Δ/ρ, m³.
    pub volume: f64,
    /// LCG, m from the AP (given, or the LCB on a level keel).
    pub lcg: f64,
    /// KG_eff = KG + FSC, m.
    pub kg_eff: f64,
    /// The level-keel draught at Δ, m.
    pub level_draught: f64,
    /// The upright balance (free trim).
    pub upright: Balance,
}

/// The result of a balance that did not converge.
fn no_balance(heel: f64, wave: Option<&LongWave>, why: &str) -> ModelError {
    let w = match wave {
        None => "in calm water".to_string(),
        Some(w) => format!(
            "on the wave λ {} m, H {} m, crest at x {} m",
            fmt(w.length),
            fmt(w.height),
            fmt(w.crest_x)
        ),
    };
    ModelError::new(
        Quantity::Balance,
        format!(
            "the hull does not balance at heel {}° {w}: {why}",
            fmt(heel.to_degrees())
        ),
    )
}

/// A number for a message: at most four decimals, trailing zeros dropped.
fn fmt(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// The Newton step (Δd, Δτ) on the balance residual `r` = ((V − V_t)/V_t, (M_x − LCG·V)/(V_t·L))
/// from the waterplane sums `s`, `(V_t, LCG, L)` the target; with fixed trim the draught only.
/// `None` where the Jacobian is singular or the waterplane vanishes.
fn newton_step(
    s: &Sums,
    r: (f64, f64),
    (vt, lcg, l): (f64, f64, f64),
    free: bool,
) -> Option<(f64, f64)> {
    if free {
        let j11 = s.c / vt;
        let j12 = s.cx / vt;
        let j21 = (s.xc - lcg * s.c) / (vt * l);
        let j22 = (s.xcx - lcg * s.cx) / (vt * l);
        let det = j11 * j22 - j12 * j21;
        (det.is_finite() && det.abs() > 1e-300 && s.c > 0.0).then(|| {
            (
                -(r.0 * j22 - r.1 * j12) / det,
                -(j11 * r.1 - j21 * r.0) / det,
            )
        })
    } else {
        (s.c > 0.0).then(|| (-r.0 * vt / s.c, 0.0))
    }
}

/// A step scaled down so that no station's waterline moves by more than `reach` (the
/// stations at most `half_length` from the reference).
fn within_reach((dd, dt): (f64, f64), reach: f64, half_length: f64) -> (f64, f64) {
    let scale = (dd.abs() / reach)
        .max(dt.abs() * half_length / reach)
        .max(1.0);
    (dd / scale, dt / scale)
}

impl Condition {
    /// A loading condition of `afloat`: Δ floated (the hull must hold it), LCG resolved, the
    /// upright balance found.
    ///
    /// # Errors
    /// A displacement the hull cannot float, KG or FSC out of range, or no upright balance.
    pub fn new(afloat: Afloat, loading: Loading) -> Result<Self, ModelError> {
        super::positive(Quantity::Displacement, loading.displacement)?;
        super::positive(Quantity::Kg, loading.kg)?;
        if !(loading.free_surface.is_finite() && loading.free_surface >= 0.0) {
            return Err(ModelError::new(
                Quantity::FreeSurface,
                format!("must be ≥ 0, found {}", loading.free_surface),
            ));
        }
        let volume = loading.displacement / afloat.rho;
        let level_draught = afloat.level_keel_draught(volume)?;
        let level = afloat.sums(0.0, 1.0, level_draught, 0.0, None);
        let lcg = match loading.lcg {
            Some(x) if x.is_finite() => x,
            Some(x) => {
                return Err(ModelError::new(
                    Quantity::Lcg,
                    format!("must be a number, found {x}"),
                ))
            }
            None => level.mx / level.volume,
        };
        let (xmin, xmax) = afloat
            .hull
            .xs()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        if !(xmin..=xmax).contains(&lcg) {
            return Err(ModelError::new(
                Quantity::Lcg,
                format!("LCG {lcg} m lies outside the hull's stations [{xmin}, {xmax}] m"),
            ));
        }
        let mut c = Self {
            afloat,
            loading,
            volume,
            lcg,
            kg_eff: loading.kg + loading.free_surface,
            level_draught,
            upright: balance_default(level_draught),
        };
        c.upright = c.solve(0.0, None, TrimMode::Free, (level_draught, 0.0))?;
        Ok(c)
    }

    /// The balance at heel `heel` (rad) in `wave`, starting from `start` (d, τ) (the
    /// neighbouring heel's or level's solution; `None`: the upright one), in the loading's
    /// trim mode (fixed trim: the upright τ).
    ///
    /// # Errors
    /// No balance within 100 Newton steps, naming the heel and the wave.
    pub fn balance(
        &self,
        heel: f64,
        wave: Option<&LongWave>,
        start: Option<(f64, f64)>,
    ) -> Result<Balance, ModelError> {
        let start = start.unwrap_or((self.upright.d, self.upright.tau));
        self.solve(heel, wave, self.loading.trim, start)
    }

    /// [`Condition::balance`] in free trim, whatever the loading's trim mode says.
    ///
    /// # Errors
    /// As [`Condition::balance`].
    pub fn balance_free(
        &self,
        heel: f64,
        wave: Option<&LongWave>,
        start: Option<(f64, f64)>,
    ) -> Result<Balance, ModelError> {
        let start = start.unwrap_or((self.upright.d, self.upright.tau));
        self.solve(heel, wave, TrimMode::Free, start)
    }

    /// The righting arm and KN at heel `heel` (rad) in `wave`, balanced from `start`.
    ///
    /// # Errors
    /// As [`Condition::balance`].
    pub fn righting(
        &self,
        heel: f64,
        wave: Option<&LongWave>,
        start: Option<(f64, f64)>,
    ) -> Result<Righting, ModelError> {
        let b = self.balance(heel, wave, start)?;
        Ok(self.arm(heel, b))
    }

    /// GZ and KN of a balance at heel `heel`.
    pub fn arm(&self, heel: f64, b: Balance) -> Righting {
        let (sin, cos) = heel.sin_cos();
        // `+ 0.0`: upright, a GZ of −0 (rounding) is 0
        Righting {
            heel,
            gz: (b.zb - self.kg_eff) * sin - b.yb * cos + 0.0,
            kn: b.zb * sin - b.yb * cos + 0.0,
            balance: b,
        }
    }

    /// The righting arms at `heels` (rad, in the order given: each balance starts from the
    /// previous one's) in `wave`.
    ///
    /// # Errors
    /// As [`Condition::balance`].
    pub fn curve(
        &self,
        heels: &[f64],
        wave: Option<&LongWave>,
    ) -> Result<Vec<Righting>, ModelError> {
        let mut out: Vec<Righting> = Vec::with_capacity(heels.len());
        let mut start = None;
        for &h in heels {
            let r = self.righting(h, wave, start)?;
            start = Some((r.balance.d, r.balance.tau));
            out.push(r);
        }
        Ok(out)
    }

    /// The table of GZ in Grim's effective wave (docs/models/hydrostatics.md §5): one row per
    /// level ζ (m; ζ = 0 is calm water), one column per heel (rad), computed in parallel over
    /// the levels.
    ///
    /// # Errors
    /// A level at which a heel does not balance.
    pub fn gz_table(&self, zetas: &[f64], heels: &[f64]) -> Result<Vec<Vec<f64>>, ModelError> {
        let (l, xr) = (self.afloat.lpp, self.afloat.x_ref);
        zetas
            .par_iter()
            .map(|&z| {
                let wave = (z != 0.0).then(|| LongWave::grim(z, l, xr));
                self.curve(heels, wave.as_ref())
                    .map(|c| c.into_iter().map(|r| r.gz).collect())
            })
            .collect()
    }

    /// The least heel (deg) at which a deck edge reaches the waterline, in free trim whatever
    /// the trim mode (the criteria's reference), by bisection to 0.01°; `None` when no deck
    /// edge is immersed up to `max_deg`. 0 when a deck edge is under water upright.
    ///
    /// # Errors
    /// As [`Condition::balance`].
    pub fn deck_edge_angle(&self, max_deg: f64) -> Result<Option<f64>, ModelError> {
        let clearance = |heel_deg: f64, start: (f64, f64)| -> Result<(f64, Balance), ModelError> {
            let b = self.balance_free(heel_deg.to_radians(), None, Some(start))?;
            Ok((self.deck_clearance(heel_deg.to_radians(), &b), b))
        };
        let (c0, b0) = clearance(0.0, (self.upright.d, self.upright.tau))?;
        if c0 <= 0.0 {
            return Ok(Some(0.0));
        }
        let mut start = (b0.d, b0.tau);
        let mut prev = 0.0;
        let n = max_deg.floor() as i64;
        let steps = (1..=n)
            .map(|i| i as f64)
            .chain((max_deg > n as f64).then_some(max_deg));
        for h in steps {
            let (c, b) = clearance(h, start)?;
            if c <= 0.0 {
                let (mut lo, mut hi) = (prev, h);
                let mut s = start;
                while hi - lo > 0.005 {
                    let mid = 0.5 * (lo + hi);
                    let (cm, bm) = clearance(mid, s)?;
                    s = (bm.d, bm.tau);
                    if cm <= 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return Ok(Some(0.5 * (lo + hi)));
            }
            start = (b.d, b.tau);
            prev = h;
        }
        Ok(None)
    }

    /// The least height of a deck edge of the immersing (starboard) side above the water at
    /// heel `heel` under the balance `b`, m.
    fn deck_clearance(&self, heel: f64, b: &Balance) -> f64 {
        let (sin, cos) = heel.sin_cos();
        self.afloat
            .hull
            .deck_edges()
            .map(|(x, y, z)| {
                let s = -y * sin + z * cos;
                s - (b.d + b.tau * (x - self.afloat.x_ref))
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Newton on (d, τ) (or on d alone in fixed trim) with a line search, from `start`; a
    /// step that cannot lower the residual bisects d at the current τ instead.
    fn solve(
        &self,
        heel: f64,
        wave: Option<&LongWave>,
        trim: TrimMode,
        start: (f64, f64),
    ) -> Result<Balance, ModelError> {
        let a = &self.afloat;
        let (sin, cos) = heel.sin_cos();
        let (vt, l, lcg) = (self.volume, a.lpp, self.lcg);
        let free = trim == TrimMode::Free;
        let (mut d, mut tau) = match trim {
            TrimMode::Free => start,
            TrimMode::Fixed => (start.0, self.upright.tau),
        };
        let residual = |s: &Sums| -> (f64, f64) {
            let r1 = (s.volume - vt) / vt;
            let r2 = if free {
                (s.mx - lcg * s.volume) / (vt * l)
            } else {
                0.0
            };
            (r1, r2)
        };
        let norm = |r: (f64, f64)| r.0 * r.0 + r.1 * r.1;
        let converged = |s: &Sums| {
            (s.volume - vt).abs() <= VOLUME_TOL * vt
                && (!free || (s.volume > 0.0 && (s.mx / s.volume - lcg).abs() <= LCB_TOL * l))
        };
        let mut s = a.sums(sin, cos, d, tau, wave);
        // a start far from the volume (the neighbouring heel's solution after a jump, or the
        // upright one at a large heel): the draught by bisection first, at the start's trim
        if (s.volume - vt).abs() > 0.1 * vt {
            let (nd, ns) = a
                .bisect_d(sin, cos, tau, wave, vt)
                .map_err(|e| no_balance(heel, wave, &e.message))?;
            (d, s) = (nd, ns);
        }
        // a trust region: no Newton step moves any station's waterline by more than a quarter
        // of the hull's height range at this heel
        let (lo, hi) = a.hull.height_range(sin, cos);
        let reach = 0.25 * (hi - lo).max(1e-9);
        let half_length = a
            .hull
            .xs()
            .map(|x| (x - a.x_ref).abs())
            .fold(0.0, f64::max)
            .max(1e-9);
        let mut polish = 0;
        for iteration in 0..=MAX_ITERATIONS {
            let r = residual(&s);
            if converged(&s) {
                // a few more steps take the balance to rounding, so that it does not depend on
                // where it started
                if polish >= 3 || norm(r) == 0.0 {
                    return Ok(self.balance_of(d, tau, s, iteration));
                }
                polish += 1;
            }
            if iteration == MAX_ITERATIONS {
                break;
            }
            // the Newton step within the trust region, halved until the residual falls
            let step = newton_step(&s, r, (vt, lcg, l), free)
                .map(|step| within_reach(step, reach, half_length));
            let mut moved = false;
            if let Some((dd, dt)) = step {
                let mut lambda = 1.0;
                for _ in 0..LINE_SEARCH {
                    let (nd, nt) = (d + lambda * dd, tau + lambda * dt);
                    if !(nd.is_finite() && nt.is_finite()) {
                        break;
                    }
                    let ns = a.sums(sin, cos, nd, nt, wave);
                    if norm(residual(&ns)) < norm(r) {
                        (d, tau, s) = (nd, nt, ns);
                        moved = true;
                        break;
                    }
                    lambda *= 0.5;
                }
            }
            if !moved {
                if converged(&s) {
                    // at rounding already: nothing lowers the residual further
                    return Ok(self.balance_of(d, tau, s, iteration));
                }
                // no step lowers the residual: the volume by bisection at this trim
                let (nd, ns) = a
                    .bisect_d(sin, cos, tau, wave, vt)
                    .map_err(|e| no_balance(heel, wave, &e.message))?;
                if !free {
                    return Ok(self.balance_of(nd, tau, ns, iteration));
                }
                if nd == d {
                    break;
                }
                (d, s) = (nd, ns);
            }
        }
        Err(no_balance(
            heel,
            wave,
            &format!("no convergence in {MAX_ITERATIONS} Newton steps"),
        ))
    }

    fn balance_of(&self, d: f64, tau: f64, s: Sums, iterations: u32) -> Balance {
        Balance {
            d,
            tau,
            volume: s.volume,
            xb: s.mx / s.volume,
            yb: s.my / s.volume,
            zb: s.mz / s.volume,
            iterations,
            sums: s,
        }
    }
}

/// A placeholder balance before the upright one is found.
fn balance_default(d: f64) -> Balance {
    Balance {
        d,
        tau: 0.0,
        volume: 0.0,
        xb: 0.0,
        yb: 0.0,
        zb: 0.0,
        iterations: 0,
        sums: Sums::default(),
    }
}

/// KN (m) of `afloat` at each displacement (t) and heel (rad), in free trim with LCG = the LCB
/// of the level-keel condition at that displacement (the usual convention of cross curves).
///
/// # Errors
/// A displacement the hull cannot float, or a heel that does not balance.
pub fn cross_curves(
    afloat: &Afloat,
    displacements: &[f64],
    heels: &[f64],
) -> Result<Vec<Vec<f64>>, ModelError> {
    displacements
        .par_iter()
        .map(|&delta| {
            let c = Condition::new(
                afloat.clone(),
                Loading {
                    displacement: delta,
                    // KN does not depend on KG; any positive value balances the same
                    kg: 1.0,
                    free_surface: 0.0,
                    lcg: None,
                    trim: TrimMode::Free,
                },
            )?;
            Ok(c.curve(heels, None)?.into_iter().map(|r| r.kn).collect())
        })
        .collect()
}

#[cfg(test)]
#[path = "tests/hydrostatics.rs"]
mod tests;
