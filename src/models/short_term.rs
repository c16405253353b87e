//! Short-term response statistics in one sea state: spectral moments of every response on a
//! converged grid and the most probable peaks in a reference period (spec/waves.md §3–6,
//! spec/responses.md).

use super::cfe::{Condition, Rao, Ship};
use super::responses::{
    mii_per_hour, msi_pct, point_rao, EventRates, Operator, Point, PointMoments, PointRao,
};
use super::waves::{converge, peak, Grid, Moments, PeakBasis, SeaState};
use super::{ModelError, G};

/// Wave spreading (spec/waves.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spreading {
    /// All energy at the mean heading (default).
    LongCrested,
    /// (2/π) cos² θ over ±90°, 13 directions 15° apart.
    Cos2,
}

impl Spreading {
    /// Heading offsets (deg) and weights (summing to 1); zero-weight ends are dropped.
    pub fn directions(&self) -> Vec<(f64, f64)> {
        match self {
            Spreading::LongCrested => vec![(0.0, 1.0)],
            Spreading::Cos2 => {
                let raw: Vec<(f64, f64)> = (0..13)
                    .map(|j| {
                        let th = -90.0 + 15.0 * j as f64;
                        let c = if th.abs() == 90.0 {
                            0.0
                        } else {
                            th.to_radians().cos()
                        };
                        (th, c * c)
                    })
                    .collect();
                let total: f64 = raw.iter().map(|r| r.1).sum();
                raw.into_iter()
                    .filter(|r| r.1 > 0.0)
                    .map(|(t, w)| (t, w / total))
                    .collect()
            }
        }
    }
}

/// Reference period and cycle counting for peaks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakRule {
    /// T_ref, s; 0 = no peaks (RMS only).
    pub reference_period: f64,
    /// Which Tz counts the cycles.
    pub basis: PeakBasis,
}

impl PeakRule {
    /// Most probable peak and expected largest value of a response; `None` when T_ref = 0.
    /// `wave_tz` is the nominal Tz of the sea state.
    pub fn peak(&self, m: &Moments, wave_tz: f64) -> Option<super::waves::Peak> {
        if self.reference_period <= 0.0 {
            return None;
        }
        let sigma = m.sigma();
        if sigma <= 0.0 {
            return Some(super::waves::Peak {
                most_probable: 0.0,
                expected: 0.0,
                clamped: false,
            });
        }
        let tz = match self.basis {
            PeakBasis::Wave => wave_tz,
            PeakBasis::Response => m.tz_response().unwrap_or(wave_tz),
        };
        Some(peak(sigma, self.reference_period / tz))
    }
}

/// Everything the short-term analysis needs.
#[derive(Debug, Clone)]
pub struct ShortTermCase {
    /// The ship.
    pub ship: Ship,
    /// Speed and mean heading.
    pub condition: Condition,
    /// The sea state.
    pub sea: SeaState,
    /// Spreading.
    pub spreading: Spreading,
    /// Horizontal accelerations include the tilt component of gravity.
    pub include_gravity: bool,
    /// The operator for LFE and MII.
    pub operator: Operator,
    /// Points: the selected point first, then any listed locations.
    pub points: Vec<Point>,
}

/// The moments of every response, on the converged grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortTermMoments {
    /// Heave, m.
    pub heave: Moments,
    /// Pitch, rad.
    pub pitch: Moments,
    /// Roll, rad.
    pub roll: Moments,
    /// VBM amidships, N·m.
    pub vbm: Moments,
    /// One entry per point of the case.
    pub points: Vec<PointMoments>,
    /// Simpson point count used.
    pub grid_points: usize,
    /// False when 6401 points did not meet the 0.1 % test.
    pub converged: bool,
    /// The final grid (wave frequencies, rad/s).
    pub grid: Grid,
}

impl ShortTermCase {
    /// Integrates every response over the sea state on a converged grid (spec/waves.md §3).
    ///
    /// # Errors
    /// A degenerate integration range.
    pub fn moments(&self) -> Result<ShortTermMoments, ModelError> {
        let (lo, hi) = self.sea.integration_range();
        let directions: Vec<(Condition, f64)> = self
            .spreading
            .directions()
            .into_iter()
            .map(|(off, w)| {
                Condition::new(
                    self.condition.speed / super::KNOT,
                    self.condition.heading_deg + off,
                )
                .map(|c| (c, w))
            })
            .collect::<Result<_, _>>()?;
        let (m, n, ok) = converge(lo, hi, |grid| {
            let m = self.integrate(grid, &directions);
            let mut sig = vec![
                m.heave.sigma(),
                m.pitch.sigma(),
                m.roll.sigma(),
                m.vbm.sigma(),
            ];
            for p in &m.points {
                sig.extend(p.sigmas());
            }
            Ok((m, sig))
        })?;
        Ok(ShortTermMoments {
            grid_points: n,
            converged: ok,
            ..m
        })
    }

    fn integrate(&self, grid: &Grid, directions: &[(Condition, f64)]) -> ShortTermMoments {
        let mut out = ShortTermMoments {
            heave: Moments::default(),
            pitch: Moments::default(),
            roll: Moments::default(),
            vbm: Moments::default(),
            points: vec![PointMoments::default(); self.points.len()],
            grid_points: grid.len(),
            converged: true,
            grid: grid.clone(),
        };
        for (cond, dw) in directions {
            for (omega, sw) in grid.omega.iter().zip(&grid.weight) {
                let w = sw * dw * self.sea.density(*omega);
                let r = self.ship.rao(cond, *omega);
                out.heave.add(w, r.omega_e, r.heave.norm_sqr());
                out.pitch.add(w, r.omega_e, r.pitch.norm_sqr());
                out.roll.add(w, r.omega_e, r.roll.norm_sqr());
                out.vbm.add(w, r.omega_e, r.vbm * r.vbm);
                for (p, pm) in self.points.iter().zip(out.points.iter_mut()) {
                    let pr = point_rao(&r, cond, p, self.include_gravity, &self.operator);
                    pm.add(w, r.omega_e, &pr);
                }
            }
        }
        out
    }

    /// RAOs at the mean heading on `grid`, with the point transfer functions of `point`.
    pub fn rao_rows(&self, grid: &Grid, point: &Point) -> Vec<(Rao, PointRao)> {
        grid.omega
            .iter()
            .map(|w| {
                let r = self.ship.rao(&self.condition, *w);
                let p = point_rao(
                    &r,
                    &self.condition,
                    point,
                    self.include_gravity,
                    &self.operator,
                );
                (r, p)
            })
            .collect()
    }
}

/// The statistics reported at one point (spec/sheets.md §1). `None` = not available
/// (a `_max_` key with T_ref = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointStatistics {
    /// Most probable peak vertical motion, m.
    pub vertical_motion_max: Option<f64>,
    /// RMS vertical acceleration, m/s².
    pub acc_vertical_rms: f64,
    /// Peak vertical acceleration, m/s².
    pub acc_vertical_max: Option<f64>,
    /// Peak longitudinal acceleration, m/s².
    pub acc_longitudinal_max: Option<f64>,
    /// Peak transverse acceleration, m/s².
    pub acc_transverse_max: Option<f64>,
    /// Peak horizontal acceleration (σ_h² = σ_x² + σ_y²), m/s².
    pub acc_horizontal_max: Option<f64>,
    /// Peak relative motion, m.
    pub relative_motion_max: Option<f64>,
    /// Peak relative velocity, m/s.
    pub relative_velocity_max: Option<f64>,
    /// Slams per hour.
    pub slams_per_hour: f64,
    /// Slams in the reference period.
    pub slams_in_period: f64,
    /// Deck wetness events per hour.
    pub deck_wetness_per_hour: f64,
    /// Deck wetness events in the reference period.
    pub deck_wetness_in_period: f64,
    /// Emergences per hour.
    pub emergence_per_hour: f64,
    /// MSI, %.
    pub msi_pct: f64,
    /// RMS lateral force estimator, m/s².
    pub lfe_rms: f64,
    /// Motion-induced interruptions per hour.
    pub mii_per_hour: f64,
    /// Expected largest values beside the peaks, in the same order as the `_max` fields.
    pub expected: [Option<f64>; 7],
    /// True when any peak was clamped to σ (N < e^½).
    pub clamped: bool,
}

impl PointStatistics {
    /// Statistics from the moments at a point.
    pub fn new(
        m: &PointMoments,
        point: &Point,
        rule: &PeakRule,
        wave_tz: f64,
        lpp: f64,
        operator: &Operator,
    ) -> Self {
        let hor = m.acc_horizontal();
        let peaks = [
            rule.peak(&m.vertical, wave_tz),
            rule.peak(&m.acc_vertical, wave_tz),
            rule.peak(&m.acc_longitudinal, wave_tz),
            rule.peak(&m.acc_transverse, wave_tz),
            rule.peak(&hor, wave_tz),
            rule.peak(&m.relative, wave_tz),
            rule.peak(&m.relative_velocity, wave_tz),
        ];
        let mp = |i: usize| peaks[i].map(|p| p.most_probable);
        let ev = EventRates::new(&m.relative, &m.relative_velocity, point, lpp);
        let t = rule.reference_period;
        Self {
            vertical_motion_max: mp(0),
            acc_vertical_rms: m.acc_vertical.sigma(),
            acc_vertical_max: mp(1),
            acc_longitudinal_max: mp(2),
            acc_transverse_max: mp(3),
            acc_horizontal_max: mp(4),
            relative_motion_max: mp(5),
            relative_velocity_max: mp(6),
            slams_per_hour: ev.events(ev.p_slam, 3600.0),
            slams_in_period: ev.events(ev.p_slam, t),
            deck_wetness_per_hour: ev.events(ev.p_wetness, 3600.0),
            deck_wetness_in_period: ev.events(ev.p_wetness, t),
            emergence_per_hour: ev.events(ev.p_emergence, 3600.0),
            msi_pct: msi_pct(&m.acc_vertical),
            lfe_rms: m.lfe.sigma(),
            mii_per_hour: mii_per_hour(&m.x1, &m.x2, operator),
            expected: peaks.map(|p| p.map(|p| p.expected)),
            clamped: peaks.iter().flatten().any(|p| p.clamped),
        }
    }
}

/// Converts m/s² to g.
pub fn in_g(a: f64) -> f64 {
    a / G
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::cfe::{RollModel, ShipParticulars, SmithFactor};
    use crate::models::waves::SpectrumShape;

    fn ship() -> Ship {
        Ship::new(ShipParticulars {
            lpp: 88.0,
            breadth: 17.1,
            draught: 2.7,
            block_coefficient: 0.4,
            waterplane_coefficient: 0.72,
            gm: 2.0,
            kg: 6.0,
            roll_period: 0.0,
            roll_split: 0.4,
            roll_added_damping: 1.0,
            pitch_damping: 0.0,
            smith_factor: SmithFactor::Full,
            roll_model: RollModel::Full,
            effective_wave_slope: None,
        })
        .unwrap()
    }

    fn case(hs: f64, tz: f64, kn: f64, mu: f64, spreading: Spreading) -> ShortTermCase {
        let s = ship();
        let p = Point::new(75.0, 3.0, 7.5, 88.0, 6.0, 2.0, 4.8).unwrap();
        ShortTermCase {
            ship: s,
            condition: Condition::new(kn, mu).unwrap(),
            sea: SeaState::from_tz(hs, tz, SpectrumShape::new(1.0).unwrap()).unwrap(),
            spreading,
            include_gravity: false,
            operator: Operator::new(0.25, 1.0).unwrap(),
            points: vec![p],
        }
    }

    #[test]
    fn spreading_weights() {
        let d = Spreading::Cos2.directions();
        assert_eq!(d.len(), 11, "the ±90° ends carry no weight");
        assert!((d.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-15);
        let centre = d.iter().find(|x| x.0 == 0.0).unwrap().1;
        assert!(d.iter().all(|x| x.1 <= centre));
        assert_eq!(Spreading::LongCrested.directions(), vec![(0.0, 1.0)]);
    }

    #[test]
    fn sigma_scales_exactly_with_hs() {
        let a = case(1.0, 7.0, 20.0, 150.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        let b = case(3.0, 7.0, 20.0, 150.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        assert_eq!(a.grid_points, b.grid_points);
        for (x, y) in [
            (a.heave, b.heave),
            (a.pitch, b.pitch),
            (a.roll, b.roll),
            (a.vbm, b.vbm),
        ] {
            assert!((y.sigma() / x.sigma() - 3.0).abs() < 1e-12);
            assert!((y.tz_response().unwrap() - x.tz_response().unwrap()).abs() < 1e-9);
        }
        assert!((b.points[0].relative.sigma() / a.points[0].relative.sigma() - 3.0).abs() < 1e-12);
    }

    #[test]
    fn long_waves_heave_follows_the_sea_and_relative_motion_vanishes() {
        // Tz = 40 s for an 88 m ship: the RAO is ≈ 1 where the energy is.
        let m = case(2.0, 40.0, 0.0, 180.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        let wave_sigma = (0.999_04_f64).sqrt() * 2.0 / 4.0;
        assert!(
            (m.heave.sigma() / wave_sigma - 1.0).abs() < 0.01,
            "{}",
            m.heave.sigma()
        );
        assert!(m.points[0].relative.sigma() < 0.05 * wave_sigma);
    }

    #[test]
    fn beam_seas_have_no_vbm_and_no_vbm_cycles() {
        let m = case(2.0, 7.0, 10.0, 90.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        assert_eq!(m.vbm.sigma(), 0.0);
        assert_eq!(m.vbm.tz_response(), None);
        assert_eq!(m.vbm.nu0(), 0.0);
        let rule = PeakRule {
            reference_period: 300.0,
            basis: PeakBasis::Wave,
        };
        assert_eq!(rule.peak(&m.vbm, 7.0).unwrap().most_probable, 0.0);
        assert!(m.roll.sigma() > 0.0);
    }

    #[test]
    fn heading_mirror_gives_the_same_centreline_amplitudes() {
        let a = case(2.0, 7.0, 25.0, 120.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        let b = case(2.0, 7.0, 25.0, 240.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        for (x, y) in [
            (a.heave, b.heave),
            (a.pitch, b.pitch),
            (a.roll, b.roll),
            (a.vbm, b.vbm),
        ] {
            assert!((x.sigma() - y.sigma()).abs() <= 1e-12 * x.sigma().max(1e-300));
        }
    }

    #[test]
    fn short_crested_seas_spread_roll_into_head_seas() {
        let lc = case(2.0, 7.0, 10.0, 180.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        let sc = case(2.0, 7.0, 10.0, 180.0, Spreading::Cos2)
            .moments()
            .unwrap();
        assert_eq!(lc.roll.sigma(), 0.0);
        assert!(sc.roll.sigma() > 0.0);
        assert!(sc.pitch.sigma() < lc.pitch.sigma());
    }

    #[test]
    fn grid_is_converged() {
        // the reported σ on the chosen grid is within 0.1 % of the doubled grid
        let c = case(2.5, 6.5, 38.0, 150.0, Spreading::LongCrested);
        let m = c.moments().unwrap();
        assert!(m.converged);
        let (lo, hi) = c.sea.integration_range();
        let fine = c.integrate(
            &Grid::simpson(lo, hi, 2 * m.grid_points - 1).unwrap(),
            &[(c.condition, 1.0)],
        );
        for (a, b) in [
            (m.heave, fine.heave),
            (m.roll, fine.roll),
            (
                m.points[0].relative_velocity,
                fine.points[0].relative_velocity,
            ),
        ] {
            assert!((a.sigma() / b.sigma() - 1.0).abs() <= 1e-3);
        }
    }

    #[test]
    fn no_peaks_without_a_reference_period() {
        let m = case(2.0, 7.0, 10.0, 150.0, Spreading::LongCrested)
            .moments()
            .unwrap();
        let rule = PeakRule {
            reference_period: 0.0,
            basis: PeakBasis::Wave,
        };
        assert!(rule.peak(&m.heave, 7.0).is_none());
        let s = PointStatistics::new(
            &m.points[0],
            &ship_point(),
            &rule,
            7.0,
            88.0,
            &Operator::new(0.25, 1.0).unwrap(),
        );
        assert!(s.acc_vertical_max.is_none() && s.relative_motion_max.is_none());
        assert_eq!(s.slams_in_period, 0.0);
        assert!(s.slams_per_hour > 0.0);
        // response basis counts with the response's own period
        let r = PeakRule {
            reference_period: 600.0,
            basis: PeakBasis::Response,
        };
        let p = r.peak(&m.heave, 7.0).unwrap();
        let n = 600.0 / m.heave.tz_response().unwrap();
        assert!((p.most_probable - m.heave.sigma() * (2.0 * n.ln()).sqrt()).abs() < 1e-12);
    }

    fn ship_point() -> Point {
        Point::new(75.0, 3.0, 7.5, 88.0, 6.0, 2.0, 4.8).unwrap()
    }
}
