use super::*;

#[test]
fn msi_fifty_percent_at_0_152_g_and_1_rad_s() {
    let a = 10f64.powf(-0.819);
    assert!((a - 0.1517).abs() < 1e-4);
    assert!((msi_from(a, 1.0) - 50.0).abs() < 1e-9);
    assert!((msi_from(0.152, 1.0) - 50.0).abs() < 0.2);
    // more acceleration, more sickness
    assert!(msi_from(0.3, 1.0) > msi_from(0.2, 1.0));
    // the sensitivity peak is at ω̄ = 1 rad/s
    assert!(msi_from(0.1, 1.0) > msi_from(0.1, 0.6));
    assert!(msi_from(0.1, 1.0) > msi_from(0.1, 1.6));
}

#[test]
fn msi_from_moments_matches_direct_form() {
    let m = Moments { m0: 2.0, m2: 2.0 };
    let a_bar = 0.798 * 2f64.sqrt() / G;
    assert!((msi_pct(&m) - msi_from(a_bar, 1.0)).abs() < 1e-12);
    assert_eq!(msi_pct(&Moments::default()), 0.0);
}

#[test]
fn ochi_threshold_is_12_ft_s_for_520_ft() {
    let l = 520.0 * 0.3048;
    assert!((slam_threshold_velocity(l) - 12.0 * 0.3048).abs() < 0.02);
    assert!((slam_threshold_velocity(l) - 3.66 * (l / 158.5).sqrt()).abs() < 0.01);
}

#[test]
fn event_rates_hand_values() {
    let rel = Moments { m0: 4.0, m2: 0.0 };
    let vel = Moments { m0: 1.0, m2: 0.0 };
    let p = Point::new(100.0, 0.0, 5.0, 100.0, 5.0, 3.0, 4.0).unwrap();
    let r = EventRates::new(&rel, &vel, &p, 100.0);
    assert!((r.nu_r - 1.0 / (2.0 * PI * 2.0)).abs() < 1e-15);
    assert!((r.p_emergence - (-9.0f64 / 8.0).exp()).abs() < 1e-15);
    assert!((r.p_wetness - (-16.0f64 / 8.0).exp()).abs() < 1e-15);
    let v = slam_threshold_velocity(100.0);
    assert!((r.p_slam - (-9.0 / 8.0 - v * v / 2.0).exp()).abs() < 1e-15);
    assert!((r.events(r.p_slam, 3600.0) - 3600.0 * r.nu_r * r.p_slam).abs() < 1e-12);
}

#[test]
fn mii_hand_value() {
    let op = Operator::new(0.25, 1.0).unwrap();
    let m = Moments { m0: 1.0, m2: 4.0 };
    let zero = Moments::default();
    let t = G * 0.25;
    let expect = 3600.0 * (2.0 / (2.0 * PI)) * (-t * t / 2.0).exp();
    assert!((mii_per_hour(&m, &zero, &op) - expect).abs() < 1e-9);
    assert!((mii_per_hour(&m, &m, &op) - 2.0 * expect).abs() < 1e-9);
}
