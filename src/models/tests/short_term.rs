use super::*;
use crate::models::test_ships as ships;
use crate::models::waves::SpectrumShape;

fn ship() -> Ship {
    ships::ship([88.0, 17.1, 2.7, 0.4, 0.72, 2.0, 6.0], |_| {})
}

/// The moments of the long-crested case.
fn long_crested(hs: f64, tz: f64, kn: f64, mu: f64) -> ShortTermMoments {
    case(hs, tz, kn, mu, Spreading::LongCrested)
        .moments()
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
    let a = long_crested(1.0, 7.0, 20.0, 150.0);
    let b = long_crested(3.0, 7.0, 20.0, 150.0);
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
    let m = long_crested(2.0, 40.0, 0.0, 180.0);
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
    let m = long_crested(2.0, 7.0, 10.0, 90.0);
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
    let a = long_crested(2.0, 7.0, 25.0, 120.0);
    let b = long_crested(2.0, 7.0, 25.0, 240.0);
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
    let lc = long_crested(2.0, 7.0, 10.0, 180.0);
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
    let m = long_crested(2.0, 7.0, 10.0, 150.0);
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

#[test]
fn the_recurrence_integration_equals_the_pointwise_one() {
    let case = case(2.5, 6.5, 38.0, 150.0, Spreading::LongCrested);
    let grid = Grid::simpson(0.3, 5.0, 801).unwrap();
    let coarse = Grid::simpson(0.3, 5.0, 401).unwrap();
    let dirs = vec![(case.condition, 1.0)];
    let (_, fast) = case.integrate_pair(&grid, &coarse, &dirs);
    let slow = case.integrate(&grid, &dirs);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
    for (a, b) in [
        (fast.heave, slow.heave),
        (fast.pitch, slow.pitch),
        (fast.roll, slow.roll),
        (fast.vbm, slow.vbm),
    ] {
        assert!(
            rel(a.m0, b.m0) < 1e-10 && rel(a.m2, b.m2) < 1e-10,
            "{a:?} {b:?}"
        );
    }
    for (a, b) in fast.points.iter().zip(&slow.points) {
        for (x, y) in a.sigmas().iter().zip(b.sigmas()) {
            assert!(rel(*x, y) < 1e-10, "{x} {y}");
        }
    }
}
