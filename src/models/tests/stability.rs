//! The IS Code criteria on constructed GZ curves: each criterion flips alone across its
//! limit, the failure modes of the weather criterion, the area function and the weather areas
//! against closed forms.

use super::*;

/// A particulars block that passes every criterion with margin on the curves below.
fn ship() -> Particulars {
    Particulars {
        displacement: 4000.0,
        gm: 1.2,
        draught: 4.6,
        breadth: 14.7,
        cb: 0.47,
        kg: 6.4,
        deck_edge_deg: Some(40.0),
        downflooding_deg: None,
    }
}

fn wind() -> Wind {
    Wind {
        area: 1200.0,
        lever: 7.0,
        pressure: 504.0,
        bilge_keel_area: 20.0,
        sharp_bilge: false,
        waterline_length: 120.0,
    }
}

/// A piecewise-linear GZ curve through knots (deg, m), odd about 0.
fn knots(k: Vec<(f64, f64)>) -> impl FnMut(f64) -> Result<f64, ModelError> {
    move |x: f64| {
        let d = x.to_degrees();
        let (s, d) = if d < 0.0 { (-1.0, -d) } else { (1.0, d) };
        let mut y = k.last().map_or(0.0, |p| p.1);
        for w in k.windows(2) {
            if d <= w[1].0 {
                y = w[0].1 + (d - w[0].0) / (w[1].0 - w[0].0) * (w[1].1 - w[0].1);
                break;
            }
        }
        Ok(s * y)
    }
}

/// Every verdict of an assessment, by verdict key.
fn verdicts(a: &Assessment) -> Vec<(&'static str, bool)> {
    let mut v: Vec<(&'static str, bool)> =
        a.general.iter().map(|c| (c.verdict_key, c.pass)).collect();
    if let Some(w) = &a.weather {
        v.push((w.wind_heel.verdict_key, w.wind_heel.pass));
        v.push((w.areas.verdict_key, w.areas.pass));
    }
    v
}

/// A family of cases in `p`: (curve knots, particulars, wind).
type Family = dyn Fn(f64) -> (Vec<(f64, f64)>, Particulars, Option<Wind>);

fn run(f: &Family, p: f64) -> Assessment {
    let (k, s, w) = f(p);
    let mut gz = knots(k);
    assess(&mut gz, &s, w.as_ref(), 90.0).expect("assesses")
}

/// Finds the flip of `key` in p ∈ [lo, hi] by bisection and checks that on either side of it
/// every other verdict is the same, and that `key` passes on one side only.
fn flips_alone(key: &str, f: &Family, lo: f64, hi: f64) {
    let pass = |p: f64| {
        verdicts(&run(f, p))
            .into_iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| v)
            .unwrap_or_else(|| panic!("no verdict {key}"))
    };
    let (mut a, mut b) = (lo, hi);
    let (pa, pb) = (pass(a), pass(b));
    assert_ne!(pa, pb, "{key} does not flip on [{lo}, {hi}]");
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        if pass(m) == pa {
            a = m;
        } else {
            b = m;
        }
    }
    let (va, vb) = (verdicts(&run(f, a)), verdicts(&run(f, b)));
    for ((ka, x), (_, y)) in va.iter().zip(&vb) {
        if *ka == key {
            assert_ne!(x, y, "{key}");
        } else {
            assert_eq!(x, y, "{key} flips {ka} too at p ≈ {a}");
            assert!(*x, "{ka} must pass beside the flip of {key}");
        }
    }
}

/// The base curve: rises to 0.8 m at 40°, vanishes near 90°.
fn base(scale_below_30: f64, from_30_to_40: f64, above_40: f64) -> Vec<(f64, f64)> {
    vec![
        (0.0, 0.0),
        (10.0, 0.2 * scale_below_30),
        (20.0, 0.42 * scale_below_30),
        (30.0, 0.62),
        (40.0, 0.62 + from_30_to_40),
        (50.0, 0.7 * above_40),
        (60.0, 0.6 * above_40),
        (90.0, -0.1),
    ]
}

#[test]
fn every_general_criterion_flips_alone_across_its_limit() {
    // area 0–30°: the curve below 30° scaled (area 30–40 and beyond keep their margins)
    flips_alone(
        "is_area_30_ok",
        &|p| {
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.02 * p),
                (20.0, 0.1 * p),
                (30.0, 0.35),
                (40.0, 0.8),
                (50.0, 0.9),
                (90.0, 0.1),
            ];
            (k, ship(), None)
        },
        0.5,
        3.0,
    );
    // area 0–40°: a modest curve to 40° (areas to 30 and 30–40 just pass), a high one after
    flips_alone(
        "is_area_40_ok",
        &|p| {
            // area to 30° just passes (0.057), the 30–40° area crosses 0.09 − 0.057 > 0.03
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.08),
                (20.0, 0.15),
                (30.0, 0.19),
                (35.0, 0.19 * p),
                (40.0, 0.19),
                (41.0, 0.9),
                (50.0, 0.9),
                (90.0, 0.1),
            ];
            (k, ship(), None)
        },
        0.8,
        1.3,
    );
    // area 30–40°
    flips_alone(
        "is_area_30_40_ok",
        &|p| {
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.15),
                (20.0, 0.3),
                (30.0, 0.12),
                (35.0, 0.12 * p),
                (40.0, 0.12),
                (41.0, 0.9),
                (50.0, 0.9),
                (90.0, 0.1),
            ];
            (k, ship(), None)
        },
        0.8,
        3.0,
    );
    // GZ at 30° or more: the curve from 30° on scaled
    flips_alone(
        "is_gz_30_ok",
        &|p| {
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.3),
                (20.0, 0.45),
                (28.0, 0.46),
                (30.0, 0.18 * p),
                (40.0, 0.18 * p),
                (60.0, 0.1),
                (90.0, 0.05),
            ];
            (k, ship(), None)
        },
        0.95,
        1.4,
    );
    // the angle of maximum GZ: the peak moves between 20° and 30°
    flips_alone(
        "is_gz_max_angle_ok",
        &|p| {
            let k = vec![(0.0, 0.0), (10.0, 0.3), (p, 0.8), (45.0, 0.6), (90.0, 0.1)];
            (k, ship(), None)
        },
        20.0,
        30.0,
    );
    // the initial GM
    flips_alone(
        "is_gm_ok",
        &|p| {
            let mut s = ship();
            s.gm = p;
            (base(1.0, 0.2, 1.0), s, None)
        },
        0.05,
        0.3,
    );
}

#[test]
fn each_weather_criterion_flips_alone_across_its_limit() {
    // φ_0 against 16°: the wind area moves the steady heel on a curve steep beyond 16°, so
    // that b stays above a
    flips_alone(
        "weather_wind_heel_ok",
        &|p| {
            let mut w = wind();
            w.area = p;
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.06),
                (16.0, 0.1),
                (20.0, 0.2),
                (30.0, 0.7),
                (40.0, 1.2),
                (50.0, 1.2),
                (90.0, 0.1),
            ];
            (k, ship(), Some(w))
        },
        800.0,
        1500.0,
    );
    // φ_0 against 0.8 × the deck-edge angle (16° out of reach)
    flips_alone(
        "weather_wind_heel_ok",
        &|p| {
            let mut s = ship();
            s.deck_edge_deg = Some(p);
            (base(1.0, 0.2, 1.0), s, Some(wind()))
        },
        5.0,
        19.0,
    );
    // b ≥ a: bilge keels shorten the roll back (k), so area a falls below b
    flips_alone(
        "weather_area_ok",
        &|p| {
            let mut w = wind();
            w.area = 1500.0;
            w.bilge_keel_area = p;
            let k = vec![
                (0.0, 0.0),
                (10.0, 0.2),
                (20.0, 0.3),
                (30.0, 0.35),
                (40.0, 0.4),
                (50.0, 0.35),
                (60.0, 0.3),
                (90.0, -0.1),
            ];
            (k, ship(), Some(w))
        },
        0.0,
        60.0,
    );
}

#[test]
fn the_weather_areas_of_a_sine_curve_are_the_closed_forms() {
    // GZ = G sin φ: φ_c1 = asin(l_w2/G), φ_2 = 50°
    let g = 0.9;
    let s = ship();
    let w = wind();
    let mut gz = |x: f64| Ok(g * x.sin());
    let a = assess(&mut gz, &s, Some(&w), 90.0).expect("assesses");
    let we = a.weather.expect("weather");
    let l2 = we.lever_gust;
    let phi0 = (we.lever_steady / g).asin();
    assert!((we.wind_heel_deg.unwrap_or(0.0) - phi0.to_degrees()).abs() < 1e-7);
    let phis = phi0 - we.roll_back_deg.unwrap_or(0.0).to_radians();
    let c1 = (l2 / g).asin();
    let p2 = 50f64.to_radians();
    let area_a = l2 * (c1 - phis) + g * (c1.cos() - phis.cos());
    let area_b = g * (c1.cos() - p2.cos()) - l2 * (p2 - c1);
    assert!(
        (we.area_a.unwrap_or(0.0) - area_a).abs() < 1e-8,
        "{:?} vs {area_a}",
        we.area_a
    );
    assert!(
        (we.area_b.unwrap_or(0.0) - area_b).abs() < 1e-8,
        "{:?} vs {area_b}",
        we.area_b
    );
    // the general areas: G (1 − cos φ)
    let a30 = a
        .general
        .iter()
        .find(|c| c.key == "is_area_30_m_rad")
        .and_then(|c| c.value);
    assert!((a30.unwrap_or(0.0) - g * (1.0 - 30f64.to_radians().cos())).abs() < 1e-8);
    // the roll back angle by the Code's formula from the tables
    let r = 0.73 + 0.6 * (s.kg - s.draught) / s.draught;
    let c = 0.373 + 0.023 * s.breadth / s.draught - 0.043 * w.waterline_length / 100.0;
    let tr = 2.0 * c * s.breadth / s.gm.sqrt();
    let k = K.at(100.0 * w.bilge_keel_area / (w.waterline_length * s.breadth));
    let phi1 = 109.0 * k * X1.at(s.breadth / s.draught) * X2.at(s.cb) * (r * S.at(tr)).sqrt();
    assert!((we.roll_back_deg.unwrap_or(0.0) - phi1).abs() < 1e-12);
    assert!((we.roll_period.unwrap_or(0.0) - tr).abs() < 1e-12);
}

#[test]
fn the_failure_modes_of_the_weather_criterion() {
    // GM ≤ 0: no roll period, no roll back, no areas; it fails
    let mut s = ship();
    s.gm = -0.1;
    let mut loll = |x: f64| Ok(0.5 * x.sin() * (x.sin() - 0.1));
    let a = assess(&mut loll, &s, Some(&wind()), 90.0).expect("assesses");
    let w = a.weather.as_ref().expect("weather");
    assert!(w.roll_period.is_none() && w.roll_back_deg.is_none());
    assert!(w.area_a.is_none() && w.area_b.is_none() && !w.areas.pass);
    assert!(
        !a.ok
            && a.loll_deg
                .is_some_and(|l| (l - 0.1f64.asin().to_degrees()).abs() < 1e-6)
    );
    // the steady wind beyond the curve's maximum: no φ_0, it fails
    let mut small = |x: f64| Ok(0.02 * x.sin());
    let a = assess(&mut small, &ship(), Some(&wind()), 90.0).expect("assesses");
    let w = a.weather.as_ref().expect("weather");
    assert!(w.wind_heel_deg.is_none() && !w.wind_heel.pass);
    assert!(w.wind_heel.note.contains("beyond its stability"));
    // the gust beyond the maximum (the steady wind within it): φ_c1 none, b = 0, it fails
    let g = 1.2 * wind_lever(&ship(), &wind());
    let mut between = move |x: f64| Ok(g * x.sin());
    let a = assess(&mut between, &ship(), Some(&wind()), 90.0).expect("assesses");
    let w = a.weather.as_ref().expect("weather");
    assert!(w.wind_heel_deg.is_some() && w.phi_c1_deg.is_none());
    assert_eq!(w.area_b, Some(0.0));
    assert!(!w.areas.pass);
}

fn wind_lever(s: &Particulars, w: &Wind) -> f64 {
    w.pressure * w.area * w.lever / (1000.0 * crate::models::G * s.displacement)
}

#[test]
fn a_downflooding_angle_below_30_fails_the_30_40_area_and_the_gz_at_30() {
    let mut s = ship();
    s.downflooding_deg = Some(25.0);
    let mut gz = knots(base(1.0, 0.2, 1.0));
    let a = assess(&mut gz, &s, None, 90.0).expect("assesses");
    for key in ["is_area_30_40_ok", "is_gz_30_ok"] {
        let c = a
            .general
            .iter()
            .find(|c| c.verdict_key == key)
            .expect("criterion");
        assert!(
            !c.pass && c.value.is_none() && c.note.contains("φ_f < 30°"),
            "{key}"
        );
    }
    // the area to 40° stops at φ_f
    let a40 = a
        .general
        .iter()
        .find(|c| c.key == "is_area_40_m_rad")
        .and_then(|c| c.value);
    let a25 = area(&a.points, 0.0, 25f64.to_radians());
    assert!((a40.unwrap_or(0.0) - a25).abs() < 1e-15);
}

#[test]
fn the_tables_hold_their_ends_and_interpolate_between() {
    assert_eq!(X1.at(2.0), 1.0);
    assert_eq!(X1.at(4.0), 0.80);
    assert!((X1.at(3.3) - 0.84).abs() < 1e-12);
    assert!((S.at(10.0) - 0.079).abs() < 1e-12);
    assert!((K.at(1.25) - 0.965).abs() < 1e-12);
    assert!((X2.at(0.468) - (0.75 + 0.07 * 18.0 / 50.0)).abs() < 1e-12);
}

#[test]
fn the_vanishing_angle_is_the_first_down_crossing_found_to_1e10_rad() {
    let mut gz = |x: f64| Ok(x.sin() * (1.0 - x / 80f64.to_radians()));
    let a = assess(&mut gz, &ship(), None, 90.0).expect("assesses");
    assert!(
        (a.vanishing_deg.unwrap_or(0.0) - 80.0).abs() < 1e-8,
        "{:?}",
        a.vanishing_deg
    );
}

/// A calm-water curve tabulated every 5° from 0 to `last_deg`, GZ = f(heel in deg), as the
/// roll simulation reads a typed table (PCHIP in the heel in radians).
fn tabulated(last_deg: u32, f: impl Fn(f64) -> f64) -> crate::models::roll_sim::Pchip {
    let heel: Vec<f64> = (0..=last_deg / 5).map(|i| 5.0 * f64::from(i)).collect();
    crate::models::roll_sim::Pchip::new(
        heel.iter().map(|h| h.to_radians()).collect(),
        heel.iter().map(|h| f(*h)).collect(),
    )
    .expect("curve")
}

/// GZ = 0.5 sin 2φ (heel in deg).
fn half_sin_2(h: f64) -> f64 {
    0.5 * (2.0 * h.to_radians()).sin()
}

#[test]
fn the_design_criteria_of_a_sine_curve_are_its_hand_values() {
    // GZ = 0.5 sin 2φ from 0 to 100° in 5° steps: maximum 0.5 at 45°, vanishing at 90°,
    // area to 30° 0.25 (1 − cos 60°) = 0.125, positive area 0.5 m·rad
    let calm = tabulated(100, half_sin_2);
    let g = design_criteria(&calm, 0.625);
    assert!((g.max - 0.5).abs() < 1e-3 && (g.max_angle - 45.0).abs() < 0.2);
    assert!((g.vanishing.expect("vanishes") - 90.0).abs() < 0.05);
    assert!((g.area_30.expect("a30") - 0.125).abs() < 1e-3);
    assert!((g.area_positive.expect("area") - 0.5).abs() < 1e-3);
    // C_VP 0.625 halfway between 0.55 and 0.70
    assert!((g.area_required - 0.835).abs() < 1e-12);
    assert_eq!(g.positive_to_90, Some(true));
}

#[test]
fn the_design_criteria_areas_are_the_stability_kinds_area_function() {
    // the typed curve's areas are the rule of the stability criteria (area)
    // on the curve's 0.1° points with the limit inserted, to the bit
    let calm = tabulated(100, |h| 0.6 * h.to_radians().sin() * (1.0 - h / 120.0));
    let g = design_criteria(&calm, 0.6);
    let step = 0.1f64.to_radians();
    let pts: Vec<(f64, f64)> = (0..=1000)
        .map(|i| f64::from(i) * step)
        .filter(|x| *x <= 100f64.to_radians() + 1e-12)
        .map(|x| (x, calm.eval(x)))
        .collect();
    let a30 = area(&pts, 0.0, 30f64.to_radians());
    assert_eq!(g.area_30, Some(a30));
}

#[test]
fn the_required_area_follows_the_vertical_prismatic_coefficient() {
    // A_req: 1.00 m·rad up to C_VP 0.55, 0.67 from 0.70, linear between
    let calm = tabulated(100, half_sin_2);
    for (c_vp, want) in [
        (0.3, 1.0),
        (0.5, 1.0),
        (0.52, 1.0),
        (0.55, 1.0),
        (0.60, 0.89),
        (0.70, 0.67),
        (0.72, 0.67),
        (0.9, 0.67),
    ] {
        let got = design_criteria(&calm, c_vp).area_required;
        assert!(
            (got - want).abs() < 1e-12,
            "C_VP {c_vp}: {got} against {want}"
        );
    }
    // a curve that ends at 60°, before 90° and before it vanishes: those criteria unknown
    let calm = tabulated(60, half_sin_2);
    let g = design_criteria(&calm, 0.6);
    assert_eq!(
        (g.vanishing, g.area_positive, g.positive_to_90),
        (None, None, None)
    );
    assert!(g.area_40.is_some());
}
