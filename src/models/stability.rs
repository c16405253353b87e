//! Intact stability: the area under a righting-arm curve and the criteria of the 2008 IS Code,
//! Part A, 2.2 (general) and 2.3 (severe wind and rolling, the weather criterion), on a GZ
//! curve given as a function of the heel (docs/models/stability.md).
//!
//! The curve is evaluated at every whole degree and at the criteria's angles, each found by
//! bisection on the curve to 1e-10 rad; the areas are the rule of
//! [`super::quadrature`] over those points (heel in radians), pairs of intervals from the lower
//! limit. The same [`area`] serves the roll simulation's design criteria.

use super::quadrature::integrate;
use super::roll_sim::Pchip;
use super::{ModelError, Quantity};

/// The bisection tolerance on an angle, rad.
pub const ANGLE_TOL: f64 = 1e-10;

/// The area (m·rad) under the points `(heel rad, GZ m)` (heels increasing) from `from` to `to`
/// by the rule of [`super::quadrature`], pairs of intervals from `from`. The ends must be
/// points of the curve (insert them first); points outside [from, to] are not used.
///
/// # Examples
/// ```
/// use seakeep::models::stability::area;
/// // GZ = sin φ from 0 to π/2: area 1
/// let pts: Vec<(f64, f64)> = (0..=90).map(|i| {
///     let x = f64::from(i).to_radians();
///     (x, x.sin())
/// }).collect();
/// assert!((area(&pts, 0.0, std::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-9);
/// ```
pub fn area(points: &[(f64, f64)], from: f64, to: f64) -> f64 {
    let tol = 1e-12;
    let (xs, ys): (Vec<f64>, Vec<f64>) = points
        .iter()
        .filter(|(x, _)| *x >= from - tol && *x <= to + tol)
        .copied()
        .unzip();
    integrate(&xs, &ys)
}

/// A table of the IS Code: (argument, value), linear between the entries and held beyond the
/// first and the last.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CodeTable(pub &'static [(f64, f64)]);

impl CodeTable {
    /// The value at `x`.
    pub fn at(&self, x: f64) -> f64 {
        let t = self.0;
        let (Some(first), Some(last)) = (t.first(), t.last()) else {
            return f64::NAN;
        };
        if x <= first.0 {
            return first.1;
        }
        if x >= last.0 {
            return last.1;
        }
        for w in t.windows(2) {
            if x <= w[1].0 {
                let f = (x - w[0].0) / (w[1].0 - w[0].0);
                return w[0].1 + f * (w[1].1 - w[0].1);
            }
        }
        last.1
    }
}

/// Factor X1 of the roll angle against B/d (IS Code 2008, Part A, 2.3.4, table 2.3.4-1).
pub const X1: CodeTable = CodeTable(&[
    (2.4, 1.00),
    (2.5, 0.98),
    (2.6, 0.96),
    (2.7, 0.95),
    (2.8, 0.93),
    (2.9, 0.91),
    (3.0, 0.90),
    (3.1, 0.88),
    (3.2, 0.86),
    (3.4, 0.82),
    (3.5, 0.80),
]);

/// Factor X2 against C_B (table 2.3.4-2).
pub const X2: CodeTable = CodeTable(&[
    (0.45, 0.75),
    (0.50, 0.82),
    (0.55, 0.89),
    (0.60, 0.95),
    (0.65, 0.97),
    (0.70, 1.00),
]);

/// Factor k against 100 A_k/(L_wl B) (table 2.3.4-3).
pub const K: CodeTable = CodeTable(&[
    (0.0, 1.00),
    (1.0, 0.98),
    (1.5, 0.95),
    (2.0, 0.88),
    (2.5, 0.79),
    (3.0, 0.74),
    (3.5, 0.72),
    (4.0, 0.70),
]);

/// Factor s against the roll period T_r in s (table 2.3.4-4).
pub const S: CodeTable = CodeTable(&[
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.035),
]);

/// The requirements of 2.2 and 2.3.
pub mod limits {
    /// Area 0–30°, m·rad.
    pub const AREA_30: f64 = 0.055;
    /// Area 0–40° (or to φ_f), m·rad.
    pub const AREA_40: f64 = 0.090;
    /// Area 30–40° (or to φ_f), m·rad.
    pub const AREA_30_40: f64 = 0.030;
    /// GZ at 30° or more, m.
    pub const GZ_30: f64 = 0.20;
    /// The angle of maximum GZ, deg.
    pub const GZ_MAX_ANGLE: f64 = 25.0;
    /// The initial GM, m.
    pub const GM: f64 = 0.15;
    /// The steady wind's heel φ_0, deg.
    pub const WIND_HEEL: f64 = 16.0;
    /// φ_0 as a share of the deck-edge angle.
    pub const WIND_HEEL_DECK_EDGE: f64 = 0.8;
    /// The upper limit of area b, deg.
    pub const AREA_B_TO: f64 = 50.0;
}

/// The loading condition's particulars the criteria need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particulars {
    /// Δ, t.
    pub displacement: f64,
    /// GM_eff (free surface corrected), m.
    pub gm: f64,
    /// The draught d, m.
    pub draught: f64,
    /// The waterline breadth B, m.
    pub breadth: f64,
    /// C_B.
    pub cb: f64,
    /// KG_eff, m.
    pub kg: f64,
    /// The angle of deck-edge immersion, deg (`None`: not reached).
    pub deck_edge_deg: Option<f64>,
    /// The downflooding angle φ_f, deg (`None`: none given).
    pub downflooding_deg: Option<f64>,
}

/// The inputs of the weather criterion (2.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    /// A, the lateral projected area above the waterline, m².
    pub area: f64,
    /// Z, from the centre of A to the centre of the underwater lateral area, m.
    pub lever: f64,
    /// P, the wind pressure, Pa.
    pub pressure: f64,
    /// A_k, the total area of the bilge keels, m².
    pub bilge_keel_area: f64,
    /// A sharp bilge (k = 0.7).
    pub sharp_bilge: bool,
    /// L_wl, the waterline length, m.
    pub waterline_length: f64,
}

/// One criterion judged.
#[derive(Debug, Clone, PartialEq)]
pub struct Criterion {
    /// The result key of its value (`is_area_30_m_rad`).
    pub key: &'static str,
    /// The key of its verdict (`is_area_30_ok`).
    pub verdict_key: &'static str,
    /// In words.
    pub what: &'static str,
    /// The value (`None`: not available, the criterion fails).
    pub value: Option<f64>,
    /// The requirement.
    pub required: f64,
    /// True for "at least", false for "at most".
    pub at_least: bool,
    /// The verdict.
    pub pass: bool,
    /// Why it failed without a value, or how it was taken.
    pub note: String,
}

impl Criterion {
    fn judge(
        key: &'static str,
        verdict_key: &'static str,
        what: &'static str,
        value: Option<f64>,
        required: f64,
        at_least: bool,
    ) -> Self {
        let pass = value.is_some_and(|v| {
            if at_least {
                v >= required
            } else {
                v <= required
            }
        });
        Self {
            key,
            verdict_key,
            what,
            value,
            required,
            at_least,
            pass,
            note: String::new(),
        }
    }
    fn with_note(mut self, note: impl Into<String>) -> Self {
        self.note = note.into();
        self
    }
    /// value − requirement, positive when it passes (`None` without a value).
    pub fn margin(&self) -> Option<f64> {
        self.value.map(|v| {
            if self.at_least {
                v - self.required
            } else {
                self.required - v
            }
        })
    }
}

/// The weather criterion's quantities (all `None` where a failure mode leaves them
/// undefined).
#[derive(Debug, Clone, PartialEq)]
pub struct Weather {
    /// l_w1 = P A Z/(1000 g Δ), m.
    pub lever_steady: f64,
    /// l_w2 = 1.5 l_w1, m.
    pub lever_gust: f64,
    /// φ_0, deg.
    pub wind_heel_deg: Option<f64>,
    /// φ_1, deg.
    pub roll_back_deg: Option<f64>,
    /// T_r, s.
    pub roll_period: Option<f64>,
    /// The factors X1, X2, k, r, s.
    pub factors: [f64; 5],
    /// φ_c1, deg.
    pub phi_c1_deg: Option<f64>,
    /// φ_2 = min(φ_f, 50°, φ_c2), deg.
    pub phi2_deg: Option<f64>,
    /// Area a, m·rad.
    pub area_a: Option<f64>,
    /// Area b, m·rad.
    pub area_b: Option<f64>,
    /// φ_0 ≤ 16° and ≤ 0.8 × the deck-edge angle.
    pub wind_heel: Criterion,
    /// b ≥ a.
    pub areas: Criterion,
}

/// The criteria of a loading condition on its GZ curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    /// The curve's points (heel rad, GZ m): every whole degree to the range's end and the
    /// criteria's angles.
    pub points: Vec<(f64, f64)>,
    /// The largest GZ on the points, m.
    pub gz_max: f64,
    /// Its heel, deg.
    pub gz_max_angle_deg: f64,
    /// The angle of vanishing stability, deg (`None`: GZ stays positive to the end).
    pub vanishing_deg: Option<f64>,
    /// The angle of loll when GM_eff ≤ 0 (the first heel > 0 with GZ = 0), deg.
    pub loll_deg: Option<f64>,
    /// The criteria of 2.2, in the Code's order.
    pub general: Vec<Criterion>,
    /// The weather criterion (`None`: not evaluated, no windage given).
    pub weather: Option<Weather>,
    /// Every criterion evaluated passes.
    pub ok: bool,
    /// Warnings (the weather criterion's tables used outside their range).
    pub warnings: Vec<String>,
}

/// The points of a curve and a way to add more: every point is the balanced GZ.
struct Curve<'a> {
    gz: &'a mut dyn FnMut(f64) -> Result<f64, ModelError>,
    points: Vec<(f64, f64)>,
}

impl Curve<'_> {
    /// Adds the point at `x` (rad) unless it is there; its GZ.
    fn insert(&mut self, x: f64) -> Result<f64, ModelError> {
        if let Some(p) = self.points.iter().find(|p| (p.0 - x).abs() <= 1e-12) {
            return Ok(p.1);
        }
        let y = (self.gz)(x)?;
        let i = self.points.partition_point(|p| p.0 < x);
        self.points.insert(i, (x, y));
        Ok(y)
    }

    /// The first heel at or after `after` (rad) where GZ − `level` goes from below to at or
    /// above zero (`rising`) or from above to at or below (`!rising`) between two points, by
    /// bisection on the curve to [`ANGLE_TOL`]; the point is added.
    fn cross(&mut self, level: f64, rising: bool, after: f64) -> Result<Option<f64>, ModelError> {
        let side = |y: f64| if rising { y - level } else { level - y };
        let bracket = self
            .points
            .windows(2)
            .find(|w| w[0].0 >= after - 1e-12 && side(w[0].1) < 0.0 && side(w[1].1) >= 0.0)
            .map(|w| (w[0].0, w[1].0));
        let Some((mut lo, mut hi)) = bracket else {
            return Ok(None);
        };
        while hi - lo > ANGLE_TOL {
            let mid = 0.5 * (lo + hi);
            if side((self.gz)(mid)?) >= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let x = 0.5 * (lo + hi);
        self.insert(x)?;
        Ok(Some(x))
    }
}

/// The IS Code's general criteria (2.2) and, with `wind`, the weather criterion (2.3) of a
/// loading condition whose balanced GZ at a heel (rad) is `gz`, evaluated on every whole degree
/// from 0 to max(`heel_max_deg`, 50°) and the criteria's angles.
///
/// # Formula
/// ```text
/// 2.2: A(0–30°) ≥ 0.055, A(0–min(40°, φ_f)) ≥ 0.090, A(30°–min(40°, φ_f)) ≥ 0.030 m·rad,
///      max GZ(φ ≥ 30°) ≥ 0.20 m, φ(GZ_max) ≥ 25°, GM_eff ≥ 0.15 m
/// 2.3: l_w1 = P A Z/(1000 g Δ), l_w2 = 1.5 l_w1, GZ(φ_0) = l_w1: φ_0 ≤ 16°, ≤ 0.8 φ_deck
///      φ_1 = 109 k X1 X2 √(r s) deg, r = 0.73 + 0.6 (KG − d)/d, T_r = 2 C B/√GM,
///      C = 0.373 + 0.023 B/d − 0.043 L_wl/100
///      a = ∫ from φ_0 − φ_1 to φ_c1 of (l_w2 − GZ) dφ  (GZ(−φ) = −GZ(φ)),
///      b = ∫ from φ_c1 to φ_2 = min(φ_f, 50°, φ_c2) of (GZ − l_w2) dφ:  b ≥ a
/// ```
///
/// # Errors
/// Whatever `gz` returns (a heel that does not balance).
pub fn assess(
    gz: &mut dyn FnMut(f64) -> Result<f64, ModelError>,
    ship: &Particulars,
    wind: Option<&Wind>,
    heel_max_deg: f64,
) -> Result<Assessment, ModelError> {
    if !(heel_max_deg.is_finite() && heel_max_deg > 0.0 && heel_max_deg <= 180.0) {
        return Err(ModelError::new(
            Quantity::Heel,
            format!("the largest heel must lie in (0, 180]°, found {heel_max_deg}"),
        ));
    }
    let end_deg = heel_max_deg.max(limits::AREA_B_TO);
    let mut curve = Curve {
        gz,
        points: Vec::new(),
    };
    let n = end_deg.floor() as u32;
    for i in 0..=n {
        curve.insert(f64::from(i).to_radians())?;
    }
    if end_deg > f64::from(n) {
        curve.insert(end_deg.to_radians())?;
    }
    let rad = |d: f64| d.to_radians();
    // loll and vanishing
    let (loll, vanishing) = if ship.gm <= 0.0 {
        let loll = curve.cross(0.0, true, 1e-9)?;
        let van = match loll {
            Some(l) => curve.cross(0.0, false, l + 1e-9)?,
            None => None,
        };
        (loll, van)
    } else {
        (None, curve.cross(0.0, false, 1e-9)?)
    };
    let phi_f = ship.downflooding_deg.filter(|f| f.is_finite() && *f > 0.0);
    for a in [30.0, 40.0]
        .into_iter()
        .chain(phi_f.filter(|f| *f <= end_deg))
    {
        curve.insert(rad(a))?;
    }
    let weather = match wind {
        Some(w) => Some(weather(&mut curve, ship, w, phi_f, end_deg)?),
        None => None,
    };
    let pts = &curve.points;
    let (mut gz_max, mut gz_max_at) = (f64::NEG_INFINITY, 0.0);
    for (x, y) in pts {
        if *y > gz_max {
            gz_max = *y;
            gz_max_at = *x;
        }
    }
    let general = general_criteria(pts, ship, phi_f, gz_max_at);
    let warnings = weather
        .as_ref()
        .map_or_else(Vec::new, |w| table_warnings(ship, w));
    let ok = general.iter().all(|c| c.pass)
        && weather
            .as_ref()
            .is_none_or(|w| w.wind_heel.pass && w.areas.pass);
    Ok(Assessment {
        gz_max,
        gz_max_angle_deg: gz_max_at.to_degrees(),
        vanishing_deg: vanishing.map(f64::to_degrees),
        loll_deg: loll.map(f64::to_degrees),
        general,
        weather,
        ok,
        warnings,
        points: curve.points,
    })
}

/// The 2008 IS Code Part A 2.2 criteria on the points of the curve (docs/models/stability.md
/// §2): the areas to 30° and 40° (or φ_f), 30–40°, GZ at 30° or more, the angle of GZ_max at
/// `gz_max_at` (rad) and GM; with φ_f below 30° the last two areas and GZ fail with a note.
fn general_criteria(
    pts: &[(f64, f64)],
    ship: &Particulars,
    phi_f: Option<f64>,
    gz_max_at: f64,
) -> Vec<Criterion> {
    let rad = |d: f64| d.to_radians();
    let upper_40 = phi_f.map_or(40.0, |f| f.min(40.0));
    let below_30 = phi_f.is_some_and(|f| f < 30.0);
    let gz_30 = pts
        .iter()
        .filter(|(x, _)| *x >= rad(30.0) - 1e-12)
        .map(|p| p.1)
        .fold(f64::NEG_INFINITY, f64::max);
    let note_f = "φ_f < 30°: fails (the Code's angle of flooding below 30°)";
    let mut general = vec![
        Criterion::judge(
            "is_area_30_m_rad",
            "is_area_30_ok",
            "area under GZ 0–30°",
            Some(area(pts, 0.0, rad(30.0))),
            limits::AREA_30,
            true,
        ),
        Criterion::judge(
            "is_area_40_m_rad",
            "is_area_40_ok",
            "area under GZ 0–40° (or to φ_f)",
            Some(area(pts, 0.0, rad(upper_40))),
            limits::AREA_40,
            true,
        ),
    ];
    let a3040 = Criterion::judge(
        "is_area_30_40_m_rad",
        "is_area_30_40_ok",
        "area under GZ 30–40° (or to φ_f)",
        (!below_30).then(|| area(pts, rad(30.0), rad(upper_40))),
        limits::AREA_30_40,
        true,
    );
    let gz30 = Criterion::judge(
        "is_gz_30_m",
        "is_gz_30_ok",
        "GZ at 30° or more",
        (!below_30 && gz_30.is_finite()).then_some(gz_30),
        limits::GZ_30,
        true,
    );
    if below_30 {
        general.push(a3040.with_note(note_f));
        general.push(gz30.with_note(note_f));
    } else {
        general.push(a3040);
        general.push(gz30);
    }
    general.push(Criterion::judge(
        "is_gz_max_angle_deg",
        "is_gz_max_angle_ok",
        "angle of maximum GZ",
        Some(gz_max_at.to_degrees()),
        limits::GZ_MAX_ANGLE,
        true,
    ));
    general.push(Criterion::judge(
        "is_gm_m",
        "is_gm_ok",
        "initial GM (free-surface corrected)",
        Some(ship.gm),
        limits::GM,
        true,
    ));
    general
}

/// Warnings when the ship lies outside the weather criterion's tables (B/d, KG/d, T_r;
/// docs/models/stability.md §3):
/// the Code then lets the Administration accept other methods.
fn table_warnings(ship: &Particulars, w: &Weather) -> Vec<String> {
    let mut warnings = Vec::new();
    if ship.breadth / ship.draught > 3.5 {
        warnings.push(format!("weather criterion: B/d = {:.3} is above the tables' 3.5; the Code lets the Administration accept other methods", ship.breadth / ship.draught));
    }
    let og = ship.kg / ship.draught - 1.0;
    if !(-0.3..=0.5).contains(&og) {
        warnings.push(format!("weather criterion: KG/d − 1 = {og:.3} lies outside the tables' [−0.3, 0.5]; the Code lets the Administration accept other methods"));
    }
    if w.roll_period.is_some_and(|t| t > 20.0) {
        warnings.push(format!("weather criterion: the roll period T_r = {:.2} s is above the tables' 20 s; the Code lets the Administration accept other methods", w.roll_period.unwrap_or(0.0)));
    }
    warnings
}

/// The weather criterion on the curve (its angles added to the points).
fn weather(
    curve: &mut Curve<'_>,
    ship: &Particulars,
    w: &Wind,
    phi_f: Option<f64>,
    end_deg: f64,
) -> Result<Weather, ModelError> {
    let l1 = w.pressure * w.area * w.lever / (1000.0 * super::G * ship.displacement);
    let l2 = 1.5 * l1;
    let phi0 = curve.cross(l1, true, 0.0)?;
    let RollBack {
        roll_period,
        factors,
        phi1,
    } = roll_back(ship, w);
    let phi_c1 = curve.cross(l2, true, 0.0)?;
    let phi_c2 = match phi_c1 {
        Some(c1) => curve.cross(l2, false, c1 + 1e-9)?,
        None => None,
    };
    let phi2 = {
        let mut p = limits::AREA_B_TO.to_radians().min(end_deg.to_radians());
        if let Some(f) = phi_f {
            p = p.min(f.to_radians());
        }
        if let Some(c2) = phi_c2 {
            p = p.min(c2);
        }
        p
    };
    curve.insert(phi2)?;
    // area a: from φ_0 − φ_1 (the negative side mirrored) to φ_c1
    let area_a = match (phi0, phi1, phi_c1) {
        (Some(p0), Some(p1), Some(c1)) => {
            let start = p0 - p1.to_radians();
            curve.insert(start.abs())?;
            let pts = &curve.points;
            let mut xs = Vec::new();
            let mut ys = Vec::new();
            if start < 0.0 {
                for (x, y) in pts.iter().rev() {
                    if *x > 1e-15 && *x <= -start + 1e-12 {
                        xs.push(-x);
                        ys.push(l2 + y);
                    }
                }
            }
            for (x, y) in pts {
                if *x >= start.max(0.0) - 1e-12 && *x <= c1 + 1e-12 {
                    xs.push(*x);
                    ys.push(l2 - y);
                }
            }
            Some(integrate(&xs, &ys))
        }
        _ => None,
    };
    let area_b = match phi_c1 {
        Some(c1) if phi2 > c1 => {
            let pts: Vec<(f64, f64)> = curve.points.iter().map(|(x, y)| (*x, y - l2)).collect();
            Some(area(&pts, c1, phi2))
        }
        Some(_) => Some(0.0),
        // the gust heels the ship beyond its stability: no area b
        None => Some(0.0),
    };
    let (wind_heel, areas) = weather_verdicts(ship, phi0, phi_c1, area_a, area_b);
    let gm_ok = ship.gm > 0.0;
    Ok(Weather {
        lever_steady: l1,
        lever_gust: l2,
        wind_heel_deg: phi0.map(f64::to_degrees),
        roll_back_deg: phi1,
        roll_period,
        factors,
        phi_c1_deg: phi_c1.map(f64::to_degrees),
        phi2_deg: Some(phi2.to_degrees()),
        area_a: if gm_ok { area_a } else { None },
        area_b: if gm_ok { area_b } else { None },
        wind_heel,
        areas,
    })
}

/// The roll-back angle φ_1 of the weather criterion and what it is made of.
struct RollBack {
    /// The roll period T_r, s (`None` without positive GM).
    roll_period: Option<f64>,
    /// X1, X2, k, r, s.
    factors: [f64; 5],
    /// φ_1, deg (`None` without positive GM).
    phi1: Option<f64>,
}

/// # Formula
///
/// φ_1 = 109 k X1 X2 √(r s) (deg), r = 0.73 + 0.6 (KG − d)/d, T_r = 2 C B / √GM with
/// C = 0.373 + 0.023 B/d − 0.043 L_wl/100; X1(B/d), X2(C_B), k (bilge keels; 0.7 for a sharp
/// bilge) and s(T_r) from the Code's tables (2008 IS Code, Part A, 2.3;
/// docs/models/stability.md §3 \[S\]).
fn roll_back(ship: &Particulars, w: &Wind) -> RollBack {
    let (d, b) = (ship.draught, ship.breadth);
    let x1 = X1.at(b / d);
    let x2 = X2.at(ship.cb);
    let k = if w.sharp_bilge {
        0.7
    } else {
        K.at(100.0 * w.bilge_keel_area / (w.waterline_length * b))
    };
    let r = 0.73 + 0.6 * (ship.kg - d) / d;
    let (roll_period, s, phi1) = if ship.gm > 0.0 {
        let c = 0.373 + 0.023 * b / d - 0.043 * w.waterline_length / 100.0;
        let t = 2.0 * c * b / ship.gm.sqrt();
        let s = S.at(t);
        (
            Some(t),
            s,
            Some(109.0 * k * x1 * x2 * (r * s).max(0.0).sqrt()),
        )
    } else {
        (None, f64::NAN, None)
    };
    RollBack {
        roll_period,
        factors: [x1, x2, k, r, s],
        phi1,
    }
}

/// The weather criterion's two verdicts: the heel under the steady wind (φ_0 ≤ 16° and
/// ≤ 0.8 × the deck-edge angle) and area b ≥ area a, each with why it cannot be judged.
fn weather_verdicts(
    ship: &Particulars,
    phi0: Option<f64>,
    phi_c1: Option<f64>,
    area_a: Option<f64>,
    area_b: Option<f64>,
) -> (Criterion, Criterion) {
    let deck_limit = ship.deck_edge_deg.map_or(limits::WIND_HEEL, |de| {
        limits::WIND_HEEL.min(limits::WIND_HEEL_DECK_EDGE * de)
    });
    let mut wind_heel = Criterion::judge(
        "wind_heel_deg",
        "weather_wind_heel_ok",
        "heel under the steady wind φ_0 (≤ 16° and ≤ 0.8 × deck-edge angle)",
        phi0.map(f64::to_degrees),
        deck_limit,
        false,
    );
    if phi0.is_none() {
        wind_heel = wind_heel.with_note("the steady wind heels the ship beyond its stability");
    }
    let mut areas = Criterion {
        key: "weather_area_b_m_rad",
        verdict_key: "weather_area_ok",
        what: "area b ≥ area a",
        value: area_b,
        required: area_a.unwrap_or(f64::NAN),
        at_least: true,
        pass: matches!((area_a, area_b), (Some(a), Some(b)) if b >= a),
        note: String::new(),
    };
    if ship.gm <= 0.0 {
        areas.note = "negative initial stability: no roll period, no area a".into();
        areas.value = None;
    } else if phi_c1.is_none() {
        areas.note = "the gust lever exceeds GZ_max: no area b".into();
        areas.pass = false;
    } else if phi0.is_none() {
        areas.note = "the steady wind heels the ship beyond its stability".into();
        areas.pass = false;
    }
    (wind_heel, areas)
}

/// The design criteria of a calm-water GZ curve (docs/models/stability.md §6): the simple
/// design rules the roll simulation and its capsize study report beside the simulated roll.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignCriteria {
    /// GZ_max, m.
    pub max: f64,
    /// The heel of GZ_max, deg.
    pub max_angle: f64,
    /// The angle of vanishing stability, deg (`None`: beyond the table).
    pub vanishing: Option<f64>,
    /// Area to 30°, m·rad (`None`: the table ends before).
    pub area_30: Option<f64>,
    /// Area to 40°, m·rad.
    pub area_40: Option<f64>,
    /// Area under the positive GZ, m·rad (`None`: the table ends before GZ vanishes).
    pub area_positive: Option<f64>,
    /// The required area A_req, m·rad.
    pub area_required: f64,
    /// GZ positive up to at least 90° (`None`: not known from the table).
    pub positive_to_90: Option<bool>,
}

impl DesignCriteria {
    /// The area criterion: the area under the positive GZ at least A_req (`None`: the curve
    /// ends before GZ vanishes, so the area is not known).
    pub fn area_ok(&self) -> Option<bool> {
        self.area_positive.map(|a| a >= self.area_required)
    }
}

/// The criteria of a calm-water curve (heel in rad) for C_VP: the areas by the rule of the
/// stability criteria ([`area`]) on 0.1° steps of the curve.
///
/// # Formula
/// ```text
/// A_req = 1.00 m·rad (C_VP ≤ 0.55), 0.67 (C_VP ≥ 0.70), linear between
/// ```
///
/// # Examples
/// ```
/// use seakeep::models::roll_sim::Pchip;
/// use seakeep::models::stability::design_criteria;
/// // GZ = 0.5 sin 2φ, tabulated every 5° to 100°: GZ_max 0.5 m at 45°, vanishing at 90°,
/// // the positive area 0.5 m·rad
/// let heel: Vec<f64> = (0..=20).map(|i| (5.0 * f64::from(i)).to_radians()).collect();
/// let gz: Vec<f64> = heel.iter().map(|h| 0.5 * (2.0 * h).sin()).collect();
/// let c = design_criteria(&Pchip::new(heel, gz).unwrap(), 0.70);
/// assert!((c.vanishing.unwrap() - 90.0).abs() < 0.05);
/// assert_eq!(c.area_required, 0.67);
/// assert_eq!(c.area_ok(), Some(false));
/// ```
pub fn design_criteria(calm: &Pchip, c_vp: f64) -> DesignCriteria {
    let end = calm.last_x();
    let step = 0.1f64.to_radians();
    let n = (end / step).floor() as usize;
    let xs: Vec<f64> = (0..=n)
        .map(|i| i as f64 * step)
        .chain((n as f64 * step < end).then_some(end))
        .collect();
    let ys: Vec<f64> = xs.iter().map(|x| calm.eval(*x)).collect();
    let (mut max, mut max_angle) = (f64::NEG_INFINITY, 0.0);
    for (x, y) in xs.iter().zip(&ys) {
        if *y > max {
            max = *y;
            max_angle = x.to_degrees();
        }
    }
    // the first sign change to ≤ 0 after the start
    let vanishing = xs
        .windows(2)
        .zip(ys.windows(2))
        .skip(1)
        .find(|(_, y)| y[0] > 0.0 && y[1] <= 0.0)
        .map(|(x, y)| (x[0] + (x[1] - x[0]) * y[0] / (y[0] - y[1])).to_degrees());
    // the areas by the rule of the stability criteria (§1) on the
    // fine grid's points from the curve's PCHIP, the limits inserted
    let mut points: Vec<(f64, f64)> = xs.iter().copied().zip(ys.iter().copied()).collect();
    for limit in [30f64.to_radians(), 40f64.to_radians()]
        .into_iter()
        .chain(vanishing.map(f64::to_radians))
    {
        if limit <= end + 1e-12 && points.iter().all(|p| (p.0 - limit).abs() > 1e-12) {
            let i = points.partition_point(|p| p.0 < limit);
            points.insert(i, (limit, calm.eval(limit)));
        }
    }
    let area_to = |to_deg: f64| -> Option<f64> {
        let to = to_deg.to_radians();
        (to <= end + 1e-12).then(|| area(&points, 0.0, to))
    };
    let area_required = if c_vp <= 0.55 {
        1.0
    } else if c_vp >= 0.70 {
        0.67
    } else {
        1.0 + (0.67 - 1.0) * (c_vp - 0.55) / 0.15
    };
    let positive_to_90 = match vanishing {
        Some(v) => Some(v >= 90.0),
        None if end >= 90f64.to_radians() - 1e-12 => Some(true),
        None => None,
    };
    DesignCriteria {
        max,
        max_angle,
        area_30: area_to(30.0),
        area_40: area_to(40.0),
        area_positive: vanishing.and_then(area_to),
        vanishing,
        area_required,
        positive_to_90,
    }
}

#[cfg(test)]
#[path = "tests/stability.rs"]
mod tests;
