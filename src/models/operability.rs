//! Operability against mission criteria over speeds, headings and a scatter diagram
//! (docs/WORKBOOKS.md §4), on the closed-form RAOs or an external RAO table.
//!
//! Linearity is exploited throughout: for every (speed, heading, period column) one converged
//! sweep gives the unit-Hs (Hs = 1 m) cross-spectral moments of heave, pitch and roll; every
//! location's responses are quadratic forms of them (only the relative motion needs the wave
//! phase at the point). Linear statistics then scale with Hs, the event rates and the MSI are
//! inverted exactly, and the MII and formula criteria are bisected.

use super::cfe::{Condition, HeadingPart, Ship};
use super::external_rao::{Coverage, ExternalRaos, Motions};
use super::lattice::{axpy, lattice_slots, sweep_columns_at, Column, Swept};
use super::responses::{mii_per_hour, msi_pct, EventRates, Operator, Point, PointMoments};
use super::short_term::Spreading;
use super::waves::{converge, peak, Moments, SeaState, SpectrumShape};
use super::{ModelError, Quantity, Share, G};
use num_complex::Complex64;

/// Where the motions come from.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionSource {
    /// The closed-form RAOs of the ship (docs/models/cfe.md).
    ClosedForm,
    /// An external RAO table (the VBM stays closed-form).
    External(ExternalRaos),
}

/// A response of sheets.md §4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Response {
    /// Heave at the CG, m.
    Heave,
    /// Pitch, rad.
    Pitch,
    /// Roll, rad.
    Roll,
    /// Vertical bending moment amidships, N·m (always the closed form).
    Vbm,
    /// Vertical motion at a location, m.
    VerticalMotion,
    /// Relative motion (ship minus wave) at a location, m.
    RelativeMotion,
    /// Vertical velocity at a location, m/s.
    VerticalVelocity,
    /// Vertical acceleration at a location, m/s².
    VerticalAcc,
    /// Longitudinal acceleration at a location, m/s².
    LongitudinalAcc,
    /// Transverse acceleration at a location, m/s².
    TransverseAcc,
    /// Horizontal acceleration (σ² = σ_x² + σ_y²) at a location, m/s².
    HorizontalAcc,
    /// Lateral force estimator at a location, m/s².
    Lfe,
    /// Slams per hour at a location.
    Slamming,
    /// Deck wetness events per hour at a location.
    DeckWetness,
    /// Emergences per hour at a location.
    Emergence,
    /// Motion sickness incidence at a location, % (2 hours).
    Msi,
    /// Motion-induced interruptions per hour at a location.
    Mii,
}

impl Response {
    /// Every response, in the order of sheets.md §4.
    pub const ALL: [Response; 17] = [
        Response::Heave,
        Response::Pitch,
        Response::Roll,
        Response::VerticalMotion,
        Response::RelativeMotion,
        Response::VerticalVelocity,
        Response::VerticalAcc,
        Response::LongitudinalAcc,
        Response::TransverseAcc,
        Response::HorizontalAcc,
        Response::Lfe,
        Response::Slamming,
        Response::DeckWetness,
        Response::Emergence,
        Response::Msi,
        Response::Mii,
        Response::Vbm,
    ];

    /// The workbook word.
    pub fn word(self) -> &'static str {
        match self {
            Response::Heave => "heave",
            Response::Pitch => "pitch",
            Response::Roll => "roll",
            Response::Vbm => "vbm",
            Response::VerticalMotion => "vertical_motion",
            Response::RelativeMotion => "relative_motion",
            Response::VerticalVelocity => "vertical_velocity",
            Response::VerticalAcc => "vertical_acc",
            Response::LongitudinalAcc => "longitudinal_acc",
            Response::TransverseAcc => "transverse_acc",
            Response::HorizontalAcc => "horizontal_acc",
            Response::Lfe => "lfe",
            Response::Slamming => "slamming",
            Response::DeckWetness => "deck_wetness",
            Response::Emergence => "emergence",
            Response::Msi => "msi",
            Response::Mii => "mii",
        }
    }

    /// True for responses at a location.
    pub fn at_location(self) -> bool {
        !matches!(
            self,
            Response::Heave | Response::Pitch | Response::Roll | Response::Vbm
        )
    }

    /// The statistics valid for this response.
    pub fn statistics(self) -> &'static [Statistic] {
        match self {
            Response::Slamming | Response::DeckWetness | Response::Emergence | Response::Mii => {
                &[Statistic::PerHour]
            }
            Response::Msi => &[Statistic::Pct],
            _ => &[Statistic::Rms, Statistic::Significant, Statistic::Peak],
        }
    }
}

/// A statistic of sheets.md §4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Statistic {
    /// σ.
    Rms,
    /// Significant amplitude 2σ (the mean of the highest third of the Rayleigh amplitudes).
    Significant,
    /// Most probable peak σ √(2 ln N) in the reference period, N = T_ref / Tz of the waves.
    Peak,
    /// Events per hour.
    PerHour,
    /// Percent (MSI).
    Pct,
}

impl Statistic {
    /// The workbook word.
    pub fn word(self) -> &'static str {
        match self {
            Statistic::Rms => "rms",
            Statistic::Significant => "significant",
            Statistic::Peak => "peak",
            Statistic::PerHour => "per_hour",
            Statistic::Pct => "pct",
        }
    }
}

/// What a criterion measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Measure {
    /// A response statistic (SI units) at an optional location index; `reference_period`
    /// (s) is used by `Peak` only.
    Response {
        /// Response.
        response: Response,
        /// Statistic.
        statistic: Statistic,
        /// Location index (responses at a location).
        location: Option<usize>,
        /// T_ref for peaks, s.
        reference_period: f64,
    },
    /// A boolean plugin formula, by index into the caller's formula criteria.
    Formula(usize),
}

/// One criterion: a measure and its limit (SI units; unused for formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criterion {
    /// What is measured.
    pub measure: Measure,
    /// The largest allowed value (≤ passes).
    pub limit: f64,
}

/// A mission: a name and the indices of its criteria.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// Name.
    pub name: String,
    /// Criteria indices.
    pub criteria: Vec<usize>,
}

/// The unit-Hs (Hs = 1 m) moments of one (speed, heading, period column).
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// Heave, pitch, roll (rad) and VBM (N·m) moments.
    pub ship: [Moments; 4],
    /// Every location's moments.
    pub points: Vec<PointMoments>,
    /// Tz of the waves, s (cycle count of the peaks).
    pub wave_tz: f64,
}

/// The state of one sea state: unit moments scaled to Hs.
#[derive(Debug, Clone, Copy)]
pub struct State<'a> {
    /// The unit moments.
    pub unit: &'a Unit,
    /// Hs, m.
    pub hs: f64,
}

/// The sea-state-independent inputs a statistic needs.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    /// Locations.
    pub locations: &'a [Point],
    /// Lpp (slamming threshold), m.
    pub lpp: f64,
    /// The operator (MII).
    pub operator: &'a Operator,
}

impl State<'_> {
    /// The value of a response statistic at this Hs \[S\], SI units (m, rad, m/s, m/s², N·m, per
    /// hour, %): σ ∝ Hs, significant 2σ, peak σ √(2 ln N) (docs/models/waves.md §6), event rates
    /// (docs/models/responses.md §2), MSI (§3), MII (§4). `None` for a location index out of range or
    /// a location response without one.
    pub fn value(
        &self,
        ctx: &Context<'_>,
        response: Response,
        statistic: Statistic,
        location: Option<usize>,
        reference_period: f64,
    ) -> Option<f64> {
        let h2 = self.hs * self.hs;
        let point = |i: Option<usize>| {
            i.and_then(|i| Some((self.unit.points.get(i)?, ctx.locations.get(i)?)))
        };
        let linear = |m: Moments| -> f64 {
            let s = m.sigma() * self.hs;
            match statistic {
                Statistic::Rms => s,
                Statistic::Significant => 2.0 * s,
                Statistic::Peak => {
                    if reference_period > 0.0 {
                        peak(s, reference_period / self.unit.wave_tz).most_probable
                    } else {
                        s
                    }
                }
                Statistic::PerHour | Statistic::Pct => f64::NAN,
            }
        };
        let ship = |i: usize| Some(linear(self.unit.ship[i]));
        match response {
            Response::Heave => ship(0),
            Response::Pitch => ship(1),
            Response::Roll => ship(2),
            Response::Vbm => ship(3),
            _ => {
                let (m, p) = point(location)?;
                let v = match response {
                    Response::VerticalMotion => linear(m.vertical),
                    Response::RelativeMotion => linear(m.relative),
                    Response::VerticalVelocity => linear(velocity(m)),
                    Response::VerticalAcc => linear(m.acc_vertical),
                    Response::LongitudinalAcc => linear(m.acc_longitudinal),
                    Response::TransverseAcc => linear(m.acc_transverse),
                    Response::HorizontalAcc => linear(m.acc_horizontal()),
                    Response::Lfe => linear(m.lfe),
                    Response::Slamming | Response::DeckWetness | Response::Emergence => {
                        let ev = EventRates::new(
                            &m.relative.scaled(h2),
                            &m.relative_velocity.scaled(h2),
                            p,
                            ctx.lpp,
                        );
                        let pr = match response {
                            Response::Slamming => ev.p_slam,
                            Response::DeckWetness => ev.p_wetness,
                            _ => ev.p_emergence,
                        };
                        ev.events(pr, 3600.0)
                    }
                    Response::Msi => msi_pct(&m.acc_vertical.scaled(h2)),
                    Response::Mii => mii_per_hour(&m.x1.scaled(h2), &m.x2.scaled(h2), ctx.operator),
                    Response::Heave | Response::Pitch | Response::Roll | Response::Vbm => f64::NAN,
                };
                Some(v)
            }
        }
    }
}

/// Vertical-velocity moments from the vertical motion and acceleration: m0 = m2(z),
/// m2 = m4(z).
fn velocity(m: &PointMoments) -> Moments {
    Moments {
        m0: m.vertical.m2,
        m2: m.acc_vertical.m0,
    }
}

/// Boolean plugin-formula criteria, evaluated per sea state by the caller.
pub trait FormulaCriteria: Sync {
    /// Whether formula criterion `index` holds at speed `speed_kn`, heading `heading_deg`,
    /// period column `period` (s, of the scatter's kind) and the sea state `state`.
    ///
    /// # Errors
    /// A formula that cannot be evaluated (message for the user).
    fn holds(
        &self,
        index: usize,
        speed_kn: f64,
        heading_deg: f64,
        period: f64,
        state: &State<'_>,
    ) -> Result<bool, String>;
}

/// No formula criteria.
pub struct NoFormulas;

impl FormulaCriteria for NoFormulas {
    fn holds(&self, _: usize, _: f64, _: f64, _: f64, _: &State<'_>) -> Result<bool, String> {
        Ok(true)
    }
}

/// Everything the operability model needs.
#[derive(Debug, Clone)]
pub struct OperabilityCase {
    /// The ship (closed-form motions and always the VBM).
    pub ship: Ship,
    /// Motion source.
    pub motions: MotionSource,
    /// Spectrum shape (γ).
    pub shape: SpectrumShape,
    /// True when the scatter's period columns are Tp (else Tz).
    pub periods_are_tp: bool,
    /// Spreading.
    pub spreading: Spreading,
    /// Horizontal accelerations include the tilt of gravity.
    pub include_gravity: bool,
    /// The operator for LFE and MII.
    pub operator: Operator,
    /// Speeds (kn) and probabilities (summing to 1).
    pub speeds: Vec<Share>,
    /// Headings (deg) and probabilities (summing to 1).
    pub headings: Vec<Share>,
    /// Hs bin centres (m), increasing.
    pub hs: Vec<f64>,
    /// Period bin centres (s), increasing.
    pub periods: Vec<f64>,
    /// p\[hs\]\[period\], summing to 1.
    pub p: Vec<Vec<f64>>,
    /// Locations.
    pub locations: Vec<Point>,
    /// Criteria.
    pub criteria: Vec<Criterion>,
    /// Missions.
    pub missions: Vec<Mission>,
}

/// Bisection tolerance on Hs, m (docs/WORKBOOKS.md §4).
pub const HS_TOLERANCE: f64 = 1e-6;

/// The limiting Hs of one cell: `None` = unbounded (above 2 × the largest scatter Hs), and
/// the governing criterion index (`None` when unbounded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// Limiting Hs, m.
    pub hs: Option<f64>,
    /// Governing criterion.
    pub governing: Option<usize>,
}

/// The result of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Operability {
    /// Per mission (then "all" last): total operability in [0, 1].
    pub total: Vec<f64>,
    /// \[mission\]\[speed\]\[heading\]: operability given speed and heading.
    pub polar: Vec<Vec<Vec<f64>>>,
    /// \[mission\]\[speed\]: operability given the speed.
    pub by_speed: Vec<Vec<f64>>,
    /// \[mission\]\[speed\]\[heading\]\[period\]: limiting Hs.
    pub limits: Vec<Vec<Vec<Vec<Limit>>>>,
    /// Per criterion: the total operability it alone would allow, in [0, 1] (at least the
    /// operability of every mission it belongs to; \[S\], docs/models/operability.md §3).
    pub by_criterion: Vec<f64>,
    /// \[criterion\]\[speed\]\[heading\]\[period\]: limiting Hs of each criterion alone.
    pub criterion_limits: Vec<Vec<Vec<Vec<Option<f64>>>>>,
    /// Largest Simpson point count and whether every sweep converged.
    pub grid: (usize, bool),
    /// RAO sweeps done (speed × heading × period columns with probability).
    pub sweeps: usize,
    /// Per period column: true when it holds probability and was swept (the limits of the
    /// other columns are not computed and read `None`).
    pub columns: Vec<bool>,
    /// External table frequency coverage (any sweep).
    pub coverage: Coverage,
    /// Formula criteria false in calm water: (criterion, speed, heading, period) indices.
    pub calm_failures: Vec<(usize, usize, usize, usize)>,
}

/// The number of accumulators per frequency: 6 cross terms × 4 powers of ω_e², the wave
/// terms 1, ω_e², ω_e⁴ and the VBM m0, m2.
const NA: usize = 29;

/// Accumulated unit-Hs sums of one grid.
#[derive(Debug, Clone)]
struct Sums {
    a: [f64; NA],
    /// Per location: Σ w S ω_e^{2n} Re(H_z ζ*), n = 0, 1, 2.
    rel: Vec<[f64; 3]>,
}

impl Sums {
    fn new(n: usize) -> Self {
        Self {
            a: [0.0; NA],
            rel: vec![[0.0; 3]; n],
        }
    }
    /// Adds a node's terms (cross terms, then 3 per location) with weight `w`.
    #[inline]
    fn add(&mut self, w: f64, node: &[f64]) {
        for (q, t) in self.a.iter_mut().zip(node) {
            *q += w * t;
        }
        for (q, t) in self.rel.iter_mut().zip(node[NA..].chunks_exact(3)) {
            q[0] += w * t[0];
            q[1] += w * t[1];
            q[2] += w * t[2];
        }
    }
}

/// The cross-spectral matrix entry (i, j) of power n (0..=3 → ω_e^{0,2,4,6}).
fn cross(a: &[f64; NA], n: usize, i: usize, j: usize) -> f64 {
    const IDX: [[usize; 3]; 3] = [[0, 1, 2], [1, 3, 4], [2, 4, 5]];
    a[6 * n + IDX[i][j]]
}

/// c^T A_n c for a real vector c over (heave, pitch, roll).
fn form(a: &[f64; NA], n: usize, c: [f64; 3]) -> f64 {
    bilinear(a, n, c, c)
}

/// x^T A_n y (bilinear form).
fn bilinear(a: &[f64; NA], n: usize, x: [f64; 3], y: [f64; 3]) -> f64 {
    x.iter()
        .enumerate()
        .map(|(i, xi)| {
            y.iter()
                .enumerate()
                .map(|(j, yj)| xi * yj * cross(a, n, i, j))
                .sum::<f64>()
        })
        .sum()
}

impl OperabilityCase {
    /// The unit moments from accumulated sums [V, R, S] (docs/models/responses.md §1 point motions, §2
    /// relative motion, §4 LFE and MII), as quadratic forms of the cross spectra.
    fn unit(&self, s: &Sums, wave_tz: f64) -> Unit {
        let a = &s.a;
        let m = |i: usize| Moments {
            m0: cross(a, 0, i, i),
            m2: cross(a, 1, i, i),
        };
        // heave at the CG: the vertical motion of the CG on the centreline
        let d = self.ship.cg_from_midship();
        let heave = if d == 0.0 {
            m(0)
        } else {
            Moments {
                m0: form(a, 0, [1.0, d, 0.0]),
                m2: form(a, 1, [1.0, d, 0.0]),
            }
        };
        let ship = [
            heave,
            m(1),
            m(2),
            Moments {
                m0: a[27],
                m2: a[28],
            },
        ];
        let lh = self.operator.tipping();
        let points = self
            .locations
            .iter()
            .zip(&s.rel)
            .map(|(p, rel)| {
                let c = [1.0, p.x_m, p.y];
                let z = p.z_rel;
                let vertical = Moments {
                    m0: form(a, 0, c),
                    m2: form(a, 1, c),
                };
                let acc_vertical = Moments {
                    m0: form(a, 2, c),
                    m2: form(a, 3, c),
                };
                // |f|² |H|² with f = g + ω_e² z' (tilt) or ω_e² z' (kinematic).
                let tilt = |i: usize, n: usize, gravity: bool| {
                    let (d0, d1, d2) = (
                        cross(a, n, i, i),
                        cross(a, n + 1, i, i),
                        cross(a, n + 2, i, i),
                    );
                    if gravity {
                        G * G * d0 + 2.0 * G * z * d1 + z * z * d2
                    } else {
                        z * z * d2
                    }
                };
                let tilted = |i: usize, gravity: bool| Moments {
                    m0: tilt(i, 0, gravity),
                    m2: tilt(i, 1, gravity),
                };
                let relative = Moments {
                    m0: vertical.m0 - 2.0 * rel[0] + a[24],
                    m2: vertical.m2 - 2.0 * rel[1] + a[25],
                };
                let relative_velocity = Moments {
                    m0: relative.m2,
                    m2: acc_vertical.m0 - 2.0 * rel[2] + a[26],
                };
                // X1,2 = ∓ g H_φ + ω_e² (l/h H_z ∓ z' H_φ) (docs/models/responses.md §4).
                let x = |sign: f64| {
                    let u = [0.0, 0.0, -sign * G];
                    let v = [lh, lh * p.x_m, lh * p.y - sign * z];
                    Moments {
                        m0: form(a, 0, u) + 2.0 * bilinear(a, 1, u, v) + form(a, 2, v),
                        m2: form(a, 1, u) + 2.0 * bilinear(a, 2, u, v) + form(a, 3, v),
                    }
                };
                PointMoments {
                    vertical,
                    acc_vertical,
                    acc_longitudinal: tilted(1, self.include_gravity),
                    acc_transverse: tilted(2, self.include_gravity),
                    relative,
                    relative_velocity,
                    lfe: tilted(2, true),
                    x1: x(1.0),
                    x2: x(-1.0),
                }
            })
            .collect();
        Unit {
            ship,
            points,
            wave_tz,
        }
    }

    fn sigmas(u: &Unit) -> Vec<f64> {
        let mut v: Vec<f64> = u.ship.iter().map(Moments::sigma).collect();
        for p in &u.points {
            v.extend(p.sigmas());
        }
        v
    }

    /// The sea state of a period column at Hs = 1 m.
    fn sea(&self, period: f64) -> Result<SeaState, ModelError> {
        if self.periods_are_tp {
            SeaState::from_tp(1.0, period, self.shape)
        } else {
            SeaState::from_tz(1.0, period, self.shape)
        }
    }

    /// The directions of the spreading at a heading, with the external table of each.
    #[allow(clippy::type_complexity)]
    fn directions(
        &self,
        speed_kn: f64,
        heading_deg: f64,
    ) -> Result<Vec<(Condition, f64, Option<&super::external_rao::RaoTable>)>, ModelError> {
        let mut directions = Vec::new();
        for (off, w) in self.spreading.directions() {
            let cond = Condition::new(speed_kn, heading_deg + off)?;
            let table = match &self.motions {
                MotionSource::ClosedForm => None,
                MotionSource::External(x) => {
                    Some(x.table(speed_kn, heading_deg + off).ok_or_else(|| {
                        ModelError::new(
                            Quantity::Rao,
                            format!(
                                "the RAO table has no rows for speed {speed_kn} kn and heading {}°",
                                (heading_deg + off).rem_euclid(360.0)
                            ),
                        )
                    })?)
                }
            };
            directions.push((cond, w, table));
        }
        Ok(directions)
    }

    /// The motion RAOs the model uses at one speed and heading (the centre direction, before
    /// spreading): per wave frequency ω its encounter frequency ω_e and heave (m/m), pitch
    /// and roll (rad/m) at midship on the centreline, closed-form or from the external table
    /// as interpolated and moved to midship (docs/models/operability.md §3; the closed form of
    /// docs/models/cfe.md, the table of docs/models/external_rao.md).
    ///
    /// # Errors
    /// A degenerate condition, or a heading missing from the external table.
    pub fn raos_used(
        &self,
        speed_kn: f64,
        heading_deg: f64,
        omegas: &[f64],
    ) -> Result<Vec<(f64, Motions)>, ModelError> {
        let cond = Condition::new(speed_kn, heading_deg)?;
        let table = match &self.motions {
            MotionSource::ClosedForm => None,
            MotionSource::External(x) => Some((x, x.table(speed_kn, heading_deg).ok_or_else(|| {
                ModelError::new(
                    Quantity::Rao,
                    format!("the RAO table has no rows for speed {speed_kn} kn and heading {heading_deg}°"),
                )
            })?)),
        };
        let mut coverage = Coverage::default();
        Ok(omegas
            .iter()
            .map(|&w| {
                let r = self.ship.rao(&cond, w);
                match table {
                    Some((x, t)) => (
                        r.omega_e,
                        x.midship(t, w, cond.cos_mu, cond.sin_mu, &mut coverage),
                    ),
                    None => (r.omega_e, [r.heave, r.pitch, r.roll]),
                }
            })
            .collect())
    }

    /// The integrand terms at ω summed over the spreading directions (weights included, S
    /// not): `out` gets the [`NA`] cross terms and then 3 relative-motion terms per location.
    ///
    /// With `kept` (a heading's [`HeadingCache`] and the node's lattice slot), the parts that
    /// do not depend on the speed are taken from it, or computed and kept at the node's first
    /// use; the results are the same to the last bit.
    #[allow(clippy::too_many_arguments)]
    fn node(
        &self,
        directions: &[(Condition, f64, Option<&super::external_rao::RaoTable>)],
        omega: f64,
        coverage: &mut Coverage,
        rel: &mut Vec<[f64; 3]>,
        kept: Option<(&mut HeadingCache, usize)>,
        waves: &mut Vec<(f64, f64)>,
        out: &mut [f64],
    ) {
        out.iter_mut().for_each(|x| *x = 0.0);
        let nl = self.locations.len();
        let kept = kept.map(|(cache, slot)| {
            let row = cache.row(slot, |parts, waves| {
                self.heading_parts(directions, omega, parts, waves)
            });
            (&*cache, row)
        });
        for (d, (cond, dw, table)) in directions.iter().enumerate() {
            let (h, omega_e, vbm) = match (table, &self.motions) {
                (Some(t), MotionSource::External(x)) => {
                    let h = x.midship(t, omega, cond.cos_mu, cond.sin_mu, coverage);
                    let (we, vbm) = self.ship.vbm(cond, omega);
                    (h, we, vbm)
                }
                _ => {
                    let part = kept.and_then(|(c, row)| c.parts[row * directions.len() + d]);
                    let r = match part {
                        Some(p) => self.ship.rao_at_heading(cond, omega, p),
                        None => self.ship.rao(cond, omega),
                    };
                    ([r.heave, r.pitch, r.roll], r.omega_e, r.vbm)
                }
            };
            let phases = match kept {
                Some((c, row)) => {
                    let at = (row * directions.len() + d) * nl;
                    &c.waves[at..at + nl]
                }
                None => {
                    waves.clear();
                    waves.extend(wave_phases(&self.locations, omega * omega / G, cond));
                    waves.as_slice()
                }
            };
            let t = Self::terms(&self.locations, &h, omega_e, vbm, phases, rel);
            let (head, tail) = out.split_at_mut(NA.min(out.len()));
            axpy(head, *dw, &t);
            axpy(tail, *dw, rel.as_flattened());
        }
    }

    /// The parts of a node that do not depend on the speed, per spreading direction: the
    /// closed-form RAOs' heading part (none for an external table) and per location the sine
    /// and cosine of the wave phase.
    fn heading_parts(
        &self,
        directions: &[(Condition, f64, Option<&super::external_rao::RaoTable>)],
        omega: f64,
        parts: &mut Vec<Option<HeadingPart>>,
        waves: &mut Vec<(f64, f64)>,
    ) {
        let k = omega * omega / G;
        parts.extend(
            directions
                .iter()
                .map(|(cond, _, table)| match (table, &self.motions) {
                    (Some(_), MotionSource::External(_)) => None,
                    _ => Some(self.ship.heading_part(cond, omega)),
                }),
        );
        for (cond, _, _) in directions {
            waves.extend(wave_phases(&self.locations, k, cond));
        }
    }

    /// Converged unit moments of every period column at one speed and heading
    /// (docs/models/waves.md §3), sharing the RAO evaluations between the columns.
    ///
    /// The integrals are taken in u = ln ω on the log-frequency lattice shared by every
    /// column, each over exactly its own [0.2 ω_p, 6 ω_p] ([`sweep_columns_at`],
    /// docs/models/lattice.md): RAOs depend on ω, not on the period, so each lattice node is
    /// evaluated once for all columns.
    /// Returns, per column, the unit moments, the Simpson count used and whether it
    /// converged, and the external table coverage.
    ///
    /// # Errors
    /// A degenerate sea state or condition, or a heading missing from the external table.
    #[allow(clippy::type_complexity)]
    pub fn sweeps(
        &self,
        speed_kn: f64,
        heading_deg: f64,
        periods: &[f64],
    ) -> Result<(Vec<Swept<Unit>>, Coverage), ModelError> {
        let grids = self.lattice(periods)?;
        let mut kept = HeadingCache::new(lattice_slots(&grids));
        self.sweeps_on(speed_kn, heading_deg, &grids, &mut kept)
    }

    /// The lattice column of every period (these do not depend on speed or heading, so
    /// they are built once per run).
    fn lattice(&self, periods: &[f64]) -> Result<Vec<Column>, ModelError> {
        periods
            .iter()
            .map(|t| Ok(Column::new(self.sea(*t)?)))
            .collect()
    }

    /// The sweeps of one speed and heading; `kept` holds what the sweeps of the heading's
    /// other speeds computed already (and gets what this one computes).
    #[allow(clippy::type_complexity)]
    fn sweeps_on(
        &self,
        speed_kn: f64,
        heading_deg: f64,
        grids: &[Column],
        kept: &mut HeadingCache,
    ) -> Result<(Vec<Swept<Unit>>, Coverage), ModelError> {
        let directions = self.directions(speed_kn, heading_deg)?;
        let nl = self.locations.len();
        let mut coverage = Coverage::default();
        let mut rel: Vec<[f64; 3]> = Vec::with_capacity(nl);
        let mut waves = Vec::new();
        let out = sweep_columns_at(
            grids,
            NA + 3 * nl,
            |slot, omega, out| {
                let at = Some((&mut *kept, slot));
                self.node(
                    &directions,
                    omega,
                    &mut coverage,
                    &mut rel,
                    at,
                    &mut waves,
                    out,
                )
            },
            |g, flat| {
                let mut sums = Sums::new(nl);
                sums.add(1.0, flat);
                let u = self.unit(&sums, g.sea().tz());
                let s = Self::sigmas(&u);
                Ok((u, s))
            },
        )?;
        Ok((out, coverage))
    }

    /// Unit moments of one period column by the doubling test on the natural Simpson grid in
    /// ω (docs/models/waves.md §3), evaluating the RAOs for this column alone: the reference for
    /// [`OperabilityCase::sweeps`] (tests and benchmarks).
    ///
    /// # Errors
    /// A degenerate sea state or condition, or a heading missing from the external table.
    pub fn sweep_uniform(
        &self,
        speed_kn: f64,
        heading_deg: f64,
        period: f64,
    ) -> Result<(Unit, usize, bool), ModelError> {
        let sea = self.sea(period)?;
        let (lo, hi) = sea.integration_range();
        let directions = self.directions(speed_kn, heading_deg)?;
        let nl = self.locations.len();
        let mut coverage = Coverage::default();
        let mut rel = Vec::with_capacity(nl);
        let mut node = vec![0.0; NA + 3 * nl];
        let mut waves = Vec::with_capacity(nl);
        converge(lo, hi, |fine, coarse| {
            let (mut c, mut f) = (Sums::new(nl), Sums::new(nl));
            for (i, (omega, wf)) in fine.omega.iter().zip(&fine.weight).enumerate() {
                let (d, w) = (&directions, *omega);
                self.node(d, w, &mut coverage, &mut rel, None, &mut waves, &mut node);
                let s = sea.density(*omega);
                f.add(wf * s, &node);
                if i % 2 == 0 {
                    c.add(coarse.weight[i / 2] * s, &node);
                }
            }
            let (uc, uf) = (self.unit(&c, sea.tz()), self.unit(&f, sea.tz()));
            let (sc, sf) = (Self::sigmas(&uc), Self::sigmas(&uf));
            Ok(((uc, sc), (uf, sf)))
        })
    }

    /// The integrand terms at one frequency before the weight w·S: the cross terms
    /// ω_e^{2n} Re(h_i h_j*), the wave terms ω_e^{2n}, |VBM|² (× ω_e²) and per location
    /// ω_e^{2n} Re(H_z ζ*) with ζ = e^{−ik(x_m cos μ + y sin μ)}, from `phases` (per location
    /// the sine and cosine of −k(x_m cos μ + y sin μ), [`wave_phases`]).
    #[inline]
    fn terms(
        locations: &[Point],
        h: &[Complex64; 3],
        omega_e: f64,
        vbm: f64,
        phases: &[(f64, f64)],
        rel: &mut Vec<[f64; 3]>,
    ) -> [f64; NA] {
        let we2 = omega_e * omega_e;
        let pw = [1.0, we2, we2 * we2, we2 * we2 * we2];
        let c = [
            h[0].norm_sqr(),
            (h[0] * h[1].conj()).re,
            (h[0] * h[2].conj()).re,
            h[1].norm_sqr(),
            (h[1] * h[2].conj()).re,
            h[2].norm_sqr(),
        ];
        let mut t = [0.0; NA];
        for n in 0..4 {
            for q in 0..6 {
                t[6 * n + q] = pw[n] * c[q];
            }
        }
        t[24] = 1.0;
        t[25] = we2;
        t[26] = we2 * we2;
        t[27] = vbm * vbm;
        t[28] = vbm * vbm * we2;
        rel.clear();
        rel.extend(locations.iter().zip(phases).map(|(p, &(sp, cp))| {
            let hz = h[0] + h[1] * p.x_m + h[2] * p.y;
            let re = (hz * Complex64::new(cp, -sp)).re;
            [re, re * we2, re * we2 * we2]
        }));
        t
    }

    /// The limiting Hs of one criterion in a cell \[S\], `None` = unbounded (docs/WORKBOOKS.md §4):
    /// exact for linear statistics, event rates and MSI; bisection to [`HS_TOLERANCE`] for
    /// MII and formulas. `cap` = 2 × the largest Hs of the scatter.
    ///
    /// # Errors
    /// A formula that cannot be evaluated.
    #[allow(clippy::too_many_arguments)]
    pub fn criterion_limit(
        &self,
        c: &Criterion,
        unit: &Unit,
        cap: f64,
        formulas: &dyn FormulaCriteria,
        cell: (f64, f64, f64),
        calm_failure: &mut bool,
    ) -> Result<Option<f64>, String> {
        let ctx = Context {
            locations: &self.locations,
            lpp: self.ship.particulars().lpp,
            operator: &self.operator,
        };
        let bounded = |h: f64| (h.is_finite() && h <= cap).then_some(h.max(0.0));
        match c.measure {
            Measure::Formula(i) => {
                let f = |hs: f64| formulas.holds(i, cell.0, cell.1, cell.2, &State { unit, hs });
                let r = bisect(f, cap)?;
                if r == Some(0.0) {
                    *calm_failure = true;
                }
                Ok(r)
            }
            Measure::Response {
                response,
                statistic,
                location,
                reference_period,
            } => {
                let state = State { unit, hs: 1.0 };
                match response {
                    Response::Mii => {
                        let f = |hs: f64| -> Result<bool, String> {
                            let v = State { unit, hs }
                                .value(&ctx, response, statistic, location, reference_period)
                                .unwrap_or(f64::NAN);
                            Ok(v <= c.limit)
                        };
                        bisect(f, cap)
                    }
                    Response::Slamming | Response::DeckWetness | Response::Emergence => {
                        Ok(location
                            .and_then(|i| Some((unit.points.get(i)?, self.locations.get(i)?)))
                            .and_then(|(m, p)| {
                                event_limit(response, m, p, ctx.lpp, c.limit).and_then(bounded)
                            }))
                    }
                    Response::Msi => Ok(location
                        .and_then(|i| unit.points.get(i))
                        .and_then(|m| msi_limit(&m.acc_vertical, c.limit).and_then(bounded))),
                    _ => {
                        let v = state
                            .value(&ctx, response, statistic, location, reference_period)
                            .unwrap_or(0.0);
                        Ok(if v > 0.0 { bounded(c.limit / v) } else { None })
                    }
                }
            }
        }
    }

    /// Computes the operability of every mission and of all criteria together
    /// Σ_V Σ_μ Σ_(Hs,T) p(V) p(μ) p(Hs,T) [Hs ≤ Hs_lim(V, μ, T)] \[S\] (docs/WORKBOOKS.md §4).
    ///
    /// # Formula
    /// ```text
    /// operability = Σ_V Σ_μ Σ_(Hs,T) p(V) p(μ) p(Hs,T) [Hs ≤ Hs_lim(V, μ, T)]
    /// ```
    ///
    /// # Errors
    /// A degenerate sea state or condition, a heading missing from the external table, or a
    /// formula that cannot be evaluated.
    pub fn evaluate(&self, formulas: &dyn FormulaCriteria) -> Result<Operability, ModelError> {
        use rayon::prelude::*;
        let (nv, nh, nt) = (self.speeds.len(), self.headings.len(), self.periods.len());
        let cap = 2.0 * self.hs.iter().copied().fold(0.0, f64::max);
        let pairs: Vec<(usize, usize)> =
            (0..nv).flat_map(|v| (0..nh).map(move |h| (v, h))).collect();
        // Columns without probability cannot change the operability and are not swept (in
        // the IACS table they hold only sea states steeper than breaking).
        let columns: Vec<bool> = (0..nt)
            .map(|t| self.p.iter().any(|row| row[t] > 0.0))
            .collect();
        let active: Vec<usize> = (0..nt).filter(|t| columns[*t]).collect();
        let periods: Vec<f64> = active.iter().map(|t| self.periods[*t]).collect();
        let grids = self.lattice(&periods)?;
        // One task per heading, its speeds one after the other: they share what does not
        // depend on the speed ([`HeadingCache`]).
        let slots = lattice_slots(&grids);
        let by_heading: Vec<Vec<PairResult>> = (0..nh)
            .into_par_iter()
            .map(|h| {
                let mut kept = HeadingCache::new(slots);
                (0..nv)
                    .map(|v| self.pair_limits(v, h, &grids, &periods, cap, formulas, &mut kept))
                    .collect()
            })
            .collect();
        let mut by_heading: Vec<std::vec::IntoIter<_>> =
            by_heading.into_iter().map(Vec::into_iter).collect();
        // back in the order of `pairs` (speed-major)
        let swept: Vec<PairResult> = pairs
            .iter()
            .filter_map(|&(_, h)| by_heading[h].next())
            .collect();
        let nc = self.criteria.len();
        let mut criterion_limits = vec![vec![vec![vec![None; nt]; nh]; nv]; nc];
        let mut grid = (0usize, true);
        let mut coverage = Coverage::default();
        let mut calm_failures = Vec::new();
        for (&(v, h), r) in pairs.iter().zip(swept) {
            let (cells, cov) = r?;
            coverage.below |= cov.below;
            coverage.above |= cov.above;
            for (&t, cell) in active.iter().zip(cells) {
                grid = (grid.0.max(cell.grid_points), grid.1 && cell.converged);
                for ci in cell.calm_failures {
                    calm_failures.push((ci, v, h, t));
                }
                for (ci, l) in cell.limits.into_iter().enumerate() {
                    criterion_limits[ci][v][h][t] = l;
                }
            }
        }
        let mut out = Operability {
            total: Vec::new(),
            polar: Vec::new(),
            by_speed: Vec::new(),
            limits: Vec::new(),
            criterion_limits: Vec::new(),
            by_criterion: Vec::new(),
            grid,
            sweeps: pairs.len() * active.len(),
            columns,
            coverage,
            calm_failures,
        };
        self.fill_groups(&mut out, criterion_limits);
        Ok(out)
    }

    /// The operability of every mission (its criteria together), of all criteria together
    /// (the last group) and of each criterion alone, from the limiting Hs of each criterion
    /// `criterion_limits[criterion][speed][heading][period]`, into `out`.
    fn fill_groups(
        &self,
        out: &mut Operability,
        criterion_limits: Vec<Vec<Vec<Vec<Option<f64>>>>>,
    ) {
        let mut groups: Vec<Vec<usize>> =
            self.missions.iter().map(|m| m.criteria.clone()).collect();
        groups.push((0..self.criteria.len()).collect());
        for g in &groups {
            let group = self.group(g, &criterion_limits);
            out.total.push(group.total);
            out.polar.push(group.polar);
            out.by_speed.push(group.by_speed);
            out.limits.push(group.limits);
        }
        out.by_criterion = (0..self.criteria.len())
            .map(|ci| self.group(&[ci], &criterion_limits).total)
            .collect();
        out.criterion_limits = criterion_limits;
    }

    /// The limiting Hs of every criterion at one (speed, heading) for every swept period,
    /// with the grid used and the criteria false already in calm water.
    #[allow(clippy::too_many_arguments)]
    fn pair_limits(
        &self,
        v: usize,
        h: usize,
        grids: &[Column],
        periods: &[f64],
        cap: f64,
        formulas: &dyn FormulaCriteria,
        kept: &mut HeadingCache,
    ) -> Result<(Vec<PeriodLimits>, Coverage), ModelError> {
        let (speed, heading) = (self.speeds[v].value, self.headings[h].value);
        let (units, cov) = self.sweeps_on(speed, heading, grids, kept)?;
        let mut cells = Vec::with_capacity(periods.len());
        for (swept, period) in units.iter().zip(periods) {
            let unit = &swept.value;
            let mut lims = Vec::with_capacity(self.criteria.len());
            let mut calm = Vec::new();
            for (ci, c) in self.criteria.iter().enumerate() {
                let mut failed = false;
                let l = self
                    .criterion_limit(
                        c,
                        unit,
                        cap,
                        formulas,
                        (speed, heading, *period),
                        &mut failed,
                    )
                    .map_err(|m| ModelError::new(Quantity::Formula, m))?;
                if failed {
                    calm.push(ci);
                }
                lims.push(l);
            }
            cells.push(PeriodLimits {
                limits: lims,
                grid_points: swept.points,
                converged: swept.converged,
                calm_failures: calm,
            });
        }
        Ok((cells, cov))
    }

    /// The operability of one group of criteria (a mission, or all): total, by speed and
    /// heading, by speed, and the limiting Hs with its governing criterion.
    fn group(&self, g: &[usize], criterion_limits: &[Vec<Vec<Vec<Option<f64>>>>]) -> Group {
        let (nv, nh, nt) = (self.speeds.len(), self.headings.len(), self.periods.len());
        let none = Limit {
            hs: None,
            governing: None,
        };
        let mut lim = vec![vec![vec![none; nt]; nh]; nv];
        let mut pol = vec![vec![0.0; nh]; nv];
        let mut bs = vec![0.0; nv];
        // Each share is the operable probability over the probability summed in the same
        // order, so that "always operable" is exactly 1 and "never" exactly 0.
        let (mut tot, mut tot_p) = (0.0, 0.0);
        for v in 0..nv {
            let (mut s_v, mut p_v) = (0.0, 0.0);
            for h in 0..nh {
                for t in 0..nt {
                    let mut best = none;
                    for &ci in g {
                        if let Some(x) = criterion_limits[ci][v][h][t] {
                            if best.hs.is_none_or(|b| x < b) {
                                best = Limit {
                                    hs: Some(x),
                                    governing: Some(ci),
                                };
                            }
                        }
                    }
                    lim[v][h][t] = best;
                }
                pol[v][h] = self.operable_share(&lim[v][h]);
                s_v += self.headings[h].probability * pol[v][h];
                p_v += self.headings[h].probability;
            }
            bs[v] = if p_v > 0.0 { s_v / p_v } else { 0.0 };
            tot += self.speeds[v].probability * bs[v];
            tot_p += self.speeds[v].probability;
        }
        Group {
            total: if tot_p > 0.0 { tot / tot_p } else { 0.0 },
            polar: pol,
            by_speed: bs,
            limits: lim,
        }
    }

    /// The share of the scatter's probability at or below the limiting Hs of each period.
    fn operable_share(&self, lim: &[Limit]) -> f64 {
        let (mut a, mut all) = (0.0, 0.0);
        for (hs, row) in self.hs.iter().zip(&self.p) {
            for (p, l) in row.iter().zip(lim) {
                if *p > 0.0 {
                    all += p;
                    if l.hs.is_none_or(|l| *hs <= l) {
                        a += p;
                    }
                }
            }
        }
        if all > 0.0 {
            a / all
        } else {
            0.0
        }
    }
}

/// The operability of one group of criteria (a mission, or all).
struct Group {
    /// Over every speed, heading and sea state.
    total: f64,
    /// By speed and heading.
    polar: Vec<Vec<f64>>,
    /// By speed.
    by_speed: Vec<f64>,
    /// The limiting Hs with its governing criterion, by speed, heading and period.
    limits: Vec<Vec<Vec<Limit>>>,
}

/// What one swept period gives: the limiting Hs of every criterion, the sweep's grid.
struct PeriodLimits {
    /// The limiting Hs of every criterion (`None`: holds up to the cap).
    limits: Vec<Option<f64>>,
    /// The Simpson point count of the sweep.
    grid_points: usize,
    /// Whether the sweep's doubling test passed.
    converged: bool,
    /// The criteria false already in calm water.
    calm_failures: Vec<usize>,
}

/// Bisection of a criterion that holds at small Hs on [0, cap] to [`HS_TOLERANCE`]
/// (docs/WORKBOOKS.md §4): `None`
/// when it holds at `cap`, `Some(0)` when it fails already at Hs = tolerance, else the largest
/// Hs found to hold.
///
/// # Errors
/// Whatever `holds` returns.
pub fn bisect(
    mut holds: impl FnMut(f64) -> Result<bool, String>,
    cap: f64,
) -> Result<Option<f64>, String> {
    if holds(cap)? {
        return Ok(None);
    }
    let (mut lo, mut hi) = (HS_TOLERANCE, cap);
    if !holds(lo)? {
        return Ok(Some(0.0));
    }
    while hi - lo > HS_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        if holds(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(lo))
}

/// The Hs at which an event rate per hour reaches `limit` \[S\] (docs/models/responses.md §2): the
/// rate 3600 ν_r exp(−a/Hs²) has ν_r independent of Hs, so Hs = √(a / ln(3600 ν_r/limit));
/// `None` when the rate never reaches the limit.
///
/// # Formula
/// ```text
/// rate(Hs) = 3600 ν_r exp(−a/Hs²)  ⇒  Hs_lim = √(a / ln(3600 ν_r / limit))
/// ```
pub fn event_limit(
    response: Response,
    m: &PointMoments,
    p: &Point,
    lpp: f64,
    limit: f64,
) -> Option<f64> {
    let (s_r, s_v) = (m.relative.sigma(), m.relative_velocity.sigma());
    if s_r <= 0.0 {
        return None;
    }
    let nu = s_v / (2.0 * std::f64::consts::PI * s_r);
    let vth = super::responses::slam_threshold_velocity(lpp);
    let a = match response {
        Response::Slamming => {
            if s_v <= 0.0 {
                return None;
            }
            p.local_draught.powi(2) / (2.0 * s_r * s_r) + vth * vth / (2.0 * s_v * s_v)
        }
        Response::DeckWetness => p.freeboard.powi(2) / (2.0 * s_r * s_r),
        _ => p.local_draught.powi(2) / (2.0 * s_r * s_r),
    };
    let top = 3600.0 * nu;
    if !(a.is_finite()) || top <= limit {
        return None;
    }
    if limit <= 0.0 {
        return Some(0.0);
    }
    Some((a / (top / limit).ln()).sqrt())
}

/// The Hs at which the MSI reaches `limit` % \[S\] (docs/models/responses.md §3): ā scales with Hs and
/// ω̄ does not, so log10 Hs = μ_MSI + 0.4 Φ⁻¹(limit/100) − log10 ā₁; `None` for limits of
/// 100 % or more or a zero acceleration.
///
/// # Formula
/// ```text
/// log10 Hs_lim = μ_MSI + 0.4 Φ⁻¹(limit/100) − log10 ā₁
/// ```
pub fn msi_limit(acc_vertical: &Moments, limit_pct: f64) -> Option<f64> {
    use statrs::distribution::{ContinuousCDF, Normal};
    if acc_vertical.m0 <= 0.0 || acc_vertical.m2 <= 0.0 || limit_pct >= 100.0 {
        return None;
    }
    if limit_pct <= 0.0 {
        return Some(0.0);
    }
    let a1 = 0.798 * acc_vertical.m0.sqrt() / G;
    let w_bar = (acc_vertical.m2 / acc_vertical.m0).sqrt();
    let mu = -0.819 + 2.32 * w_bar.log10().powi(2);
    let z = Normal::new(0.0, 1.0).ok()?.inverse_cdf(limit_pct / 100.0);
    Some(10f64.powf(mu + 0.4 * z) / a1)
}

/// The limiting Hs of one (speed, heading) for every swept period, and the external table's
/// coverage ([`OperabilityCase::pair_limits`]).
type PairResult = Result<(Vec<PeriodLimits>, Coverage), ModelError>;

/// What the sweeps of one heading keep per lattice node for the heading's other speeds:
/// per spreading direction the closed-form RAOs' heading part ([`HeadingPart`]) and per
/// location the sine and cosine of the wave phase −k(x cos μ + y sin μ). None of it depends
/// on the speed; with three speeds it saves two of every three `sin_cos` and Smith-factor
/// exponentials of the sweeps.
struct HeadingCache {
    /// Per lattice slot, the node's row (`u32::MAX`: not computed yet).
    index: Vec<u32>,
    /// Per row, one entry per direction.
    parts: Vec<Option<HeadingPart>>,
    /// Per row, per direction, one (sin, cos) per location.
    waves: Vec<(f64, f64)>,
    rows: usize,
}

impl HeadingCache {
    /// An empty cache for sweeps over `slots` lattice slots ([`lattice_slots`]).
    fn new(slots: usize) -> Self {
        Self {
            index: vec![u32::MAX; slots],
            parts: Vec::new(),
            waves: Vec::new(),
            rows: 0,
        }
    }

    /// The row of the node at `slot`, appended by `make` at its first use.
    fn row(
        &mut self,
        slot: usize,
        make: impl FnOnce(&mut Vec<Option<HeadingPart>>, &mut Vec<(f64, f64)>),
    ) -> usize {
        if self.index[slot] == u32::MAX {
            make(&mut self.parts, &mut self.waves);
            self.index[slot] = self.rows as u32;
            self.rows += 1;
        }
        self.index[slot] as usize
    }
}

/// Per location the sine and cosine of the wave phase −k(x cos μ + y sin μ) of the wave
/// elevation at the point, ζ = e^{−ik(x cos μ + y sin μ)} at wave number `k` \[S\]
/// (docs/models/responses.md §2).
fn wave_phases<'a>(
    locations: &'a [Point],
    k: f64,
    cond: &'a Condition,
) -> impl Iterator<Item = (f64, f64)> + 'a {
    locations
        .iter()
        .map(move |p| (-k * (p.x_m * cond.cos_mu + p.y * cond.sin_mu)).sin_cos())
}

#[cfg(test)]
#[path = "tests/operability.rs"]
mod tests;
