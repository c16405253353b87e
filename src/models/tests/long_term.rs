use super::*;

/// Two Rayleigh components of one Tz column.
fn two_components() -> Mixture {
    Mixture::new(vec![
        comp(0.6, 80.0, 0.1, (0, 0)),
        comp(0.4, 200.0, 0.08, (0, 1)),
    ])
    .unwrap()
}

fn comp(p: f64, sigma: f64, nu: f64, cell: (usize, usize)) -> Component {
    Component { p, sigma, nu, cell }
}
use crate::models::test_ships as ships;

fn one(sigma: f64, nu: f64) -> Mixture {
    Mixture::new(vec![Component {
        p: 1.0,
        sigma,
        nu,
        cell: (0, 0),
    }])
    .unwrap()
}

#[test]
fn single_component_is_rayleigh_and_pmax_is_hand_computed() {
    let m = one(100.0, 0.1);
    assert_eq!(m.q(0.0), 1.0);
    assert!((m.q(250.0) - (-250.0f64 * 250.0 / 20000.0).exp()).abs() < 1e-15);
    let n = m.peaks(20.0);
    assert!((n - 20.0 * YEAR_S * 0.1).abs() < 1e-6);
    // most probable largest: N Q = 1 → σ √(2 ln N)
    let mp = level(|x| m.q(x), 1.0 / n, 100.0).unwrap();
    assert!((mp / (100.0 * (2.0 * n.ln()).sqrt()) - 1.0).abs() < 1e-12);
    let p_max = 1.0 - (-n * m.q(mp)).exp();
    assert!((p_max - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
}

#[test]
fn q_is_monotone_and_one_at_zero() {
    let mix = Mixture::new(vec![
        comp(0.3, 50.0, 0.12, (0, 0)),
        comp(0.5, 120.0, 0.09, (1, 0)),
        comp(0.2, 300.0, 0.07, (1, 1)),
        comp(0.1, 0.0, 0.0, (2, 1)),
    ])
    .unwrap();
    assert_eq!(mix.components.len(), 3, "σ = 0 contributes no peaks");
    assert!((mix.q(0.0) - 1.0).abs() < 1e-15);
    let mut prev = 1.0;
    for i in 1..200 {
        let q = mix.q(10.0 * i as f64);
        assert!(q < prev && q > 0.0);
        prev = q;
    }
    // shares sum to 1 and share × Q sums to Q
    let cells = mix.by_cell(400.0);
    let s: f64 = cells.iter().map(|c| c.1).sum();
    assert!((s - 1.0).abs() < 1e-12);
}

#[test]
fn doubling_the_years_moves_the_maximum_as_predicted() {
    let mix = two_components();
    let m20 = level(|x| mix.q(x), 1.0 / mix.peaks(20.0), 100.0).unwrap();
    let m40 = level(|x| mix.q(x), 1.0 / mix.peaks(40.0), 100.0).unwrap();
    assert!(m40 > m20);
    // N Q(M_mp) = 1 at 40 years: Q(M_40) = Q(M_20) / 2
    assert!((mix.q(m40) / mix.q(m20) - 0.5).abs() < 1e-9);
    // for one component: M_40² − M_20² = 2 σ² ln 2
    let one = one(150.0, 0.1);
    let a = level(|x| one.q(x), 1.0 / one.peaks(20.0), 100.0).unwrap();
    let b = level(|x| one.q(x), 1.0 / one.peaks(40.0), 100.0).unwrap();
    assert!(((b * b - a * a) / (2.0 * 150.0f64.powi(2) * 2f64.ln()) - 1.0).abs() < 1e-9);
}

#[test]
fn weibull_fit_recovers_exact_weibull_data() {
    for (mc, h) in [(50.0, 1.0), (120.0, 0.8), (30.0, 1.4)] {
        let w = Weibull::fit(
            |m: f64| {
                let q = (-(m / mc).powf(h)).exp();
                (q, -q * h / mc * (m / mc).powf(h - 1.0))
            },
            100.0,
        )
        .unwrap();
        assert!((w.scale / mc - 1.0).abs() < 1e-9, "{w:?}");
        assert!((w.shape / h - 1.0).abs() < 1e-9, "{w:?}");
        assert!(w.residual < 1e-9);
    }
}

#[test]
fn whipping_with_zero_fraction_changes_nothing_and_raises_otherwise() {
    let mix = one(100.0, 0.1);
    for m in [0.0, 100.0, 400.0] {
        assert_eq!(q_whipping(&mix, m, 0.0, 0.7), mix.q(m));
        assert!(q_whipping(&mix, m, 0.3, 0.7) >= mix.q(m));
    }
    // all peaks whipping: σ √(1 + s²)
    assert!(
        (q_whipping(&mix, 300.0, 1.0, 0.5)
            - (-300.0f64.powi(2) / (2.0 * 100.0f64.powi(2) * 1.25)).exp())
        .abs()
            < 1e-15
    );
}

#[test]
fn rule_moments_and_epsilon_by_hand() {
    // S175-like: L 175, B 25.4, C_B 0.572 → C_B' 0.6, C_w = 10.75 − 1.25^1.5
    let cw = 10.75 - 1.25f64.powf(1.5);
    let (hog, sag) = iacs_rule_moments(175.0, 25.4, 0.572).unwrap();
    assert!((hog - 0.19 * cw * 175.0 * 175.0 * 25.4 * 0.6).abs() < 1e-6);
    assert!((sag - 0.11 * cw * 175.0 * 175.0 * 25.4 * 1.3).abs() < 1e-6);
    assert!(iacs_rule_moments(80.0, 12.0, 0.5).is_none());
    assert_eq!(
        iacs_rule_moments(320.0, 40.0, 0.7).map(|x| x.0),
        Some(0.19 * 10.75 * 320.0 * 320.0 * 40.0 * 0.7)
    );
    // ε: r = sag/hog of the rule; at C_B' = 0.6: r = 0.11·1.3/(0.19·0.6)
    let r = 0.11 * 1.3 / (0.19 * 0.6);
    assert!((hog_sag_epsilon(0.5, 0.0) - (r - 1.0) / (r + 1.0)).abs() < 1e-15);
    assert!((sag / hog - r).abs() < 1e-12);
    assert!(hog_sag_epsilon(0.6, 0.2) > hog_sag_epsilon(0.6, 0.0));
}

#[test]
fn bisection_finds_roots_to_full_precision() {
    let r = solve_decreasing(|x| 2.0 - x, 1.0).unwrap();
    assert_eq!(r, 2.0);
    assert!(solve_decreasing(|x| -1.0 - x, 1.0).is_err());
}

/// The speeds of a heading share its lattice sweep: each speed's sums are its own, so a speed
/// swept with others equals its sweep alone on the same grid, bit for bit; where the group
/// refined further (its column waits for every speed), within the doubling test's 0.1 %.
#[test]
fn grouped_speed_sweeps_equal_single_sweeps() {
    let ship = ships::ship([175.0, 25.4, 9.5, 0.572, 0.715, 1.0, 9.5], |p| {
        p.roll_period = 10.0;
    });
    let shape = SpectrumShape::new(1.0).unwrap();
    let mut same_grid = 0;
    for spreading in [Spreading::LongCrested, Spreading::Cos2] {
        let triples: Vec<(f64, f64, f64)> =
            [0.0, 5.0, 20.0].iter().map(|v| (*v, 150.0, 8.5)).collect();
        let many = vbm_unit_moments_many(&ship, &triples, shape, spreading).unwrap();
        for ((v, _, _), m) in triples.iter().zip(&many) {
            let one = vbm_unit_moments(&ship, *v, 150.0, 8.5, shape, spreading).unwrap();
            assert!(m.1 >= one.1, "{v}: the group refines at least as far");
            if one.1 == m.1 {
                same_grid += 1;
                assert_eq!(one.0, m.0, "{v}");
            } else {
                assert!((one.0.sigma() / m.0.sigma() - 1.0).abs() < 2e-3, "{v}");
            }
        }
    }
    assert!(same_grid > 0, "no speed on the grid of its own sweep");
}

/// Several headings and Tz columns in one call give each triple the moments of its own
/// sweep (the grouping by heading and column set changes nothing).
#[test]
fn many_triples_give_each_the_moments_of_its_own_sweep() {
    let ship = ships::ship([175.0, 25.4, 9.5, 0.572, 0.715, 1.0, 9.5], |p| {
        p.roll_period = 10.0;
    });
    let shape = SpectrumShape::new(1.0).unwrap();
    let triples = [
        (10.0, 180.0, 6.5),
        (10.0, 150.0, 8.5),
        (10.0, 180.0, 10.5),
        (10.0, 0.0, 8.5),
        (10.0, 150.0, 6.5),
    ];
    let many = vbm_unit_moments_many(&ship, &triples, shape, Spreading::Cos2).unwrap();
    for ((v, h, t), m) in triples.iter().zip(&many) {
        let one = vbm_unit_moments(&ship, *v, *h, *t, shape, Spreading::Cos2).unwrap();
        assert_eq!(one.1, m.1, "{h} {t}");
        assert_eq!(one.0, m.0, "{h} {t}");
        assert!(m.0.sigma() > 0.0);
    }
}

#[test]
fn slope_is_the_derivative_and_newton_levels_match_illinois() {
    let mix = two_components();
    for m in [10.0, 150.0, 600.0] {
        let h = 1e-4 * m;
        let fd = (mix.q(m + h) - mix.q(m - h)) / (2.0 * h);
        let (q, d) = mix.q_slope(m);
        assert_eq!(q, mix.q(m));
        assert!((d / fd - 1.0).abs() < 1e-6, "{d} {fd}");
    }
    for t in [1e-2, 1e-6, 1e-9] {
        let a = level(|m| mix.q(m), t, 100.0).unwrap();
        let b = level_with_slope(|m| mix.q_slope(m), t, 100.0).unwrap();
        assert!((a / b - 1.0).abs() < 1e-12, "{a} {b}");
    }
}

#[test]
#[allow(clippy::needless_range_loop)]
fn q_table_recurrence_equals_direct_evaluation() {
    let mix = Mixture::new(vec![
        comp(0.6, 80.0, 0.1, (0, 0)),
        comp(0.3, 200.0, 0.08, (0, 1)),
        comp(0.1, 500.0, 0.06, (1, 1)),
    ])
    .unwrap();
    let t = mix.q_table(10.0, 151, &[1.0, 1.2, 0.8]);
    for (j, f) in [1.0, 1.2, 0.8].iter().enumerate() {
        for i in 0..151 {
            let direct = mix.q_scaled(10.0 * i as f64, *f);
            assert!(
                (t[j][i] - direct).abs() <= 1e-11 * direct.max(1e-300),
                "{f} {i}: {} {direct}",
                t[j][i]
            );
        }
    }
}

/// Each level after the first of a chunk is bracketed by 0 and the previous root with no
/// evaluation at either end, started on the line through the two previous points, and ends
/// when a Newton step no longer moves it: about three evaluations a level for a two-component
/// mixture (942 before: one for the bracket, and a bisection of the whole bracket whenever
/// the last Newton step was below one ulp).
#[test]
fn the_weibull_fit_costs_about_three_evaluations_a_level() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let mix = two_components();
    let calls = AtomicUsize::new(0);
    let w = Weibull::fit(
        |m| {
            calls.fetch_add(1, Ordering::Relaxed);
            mix.q_slope(m)
        },
        mix.sigma_max(),
    )
    .unwrap();
    let n = calls.load(Ordering::Relaxed);
    // 8 chunks, each with a first level found from scratch (10 evaluations here)
    assert!(n <= 8 * 10 + 133 * 3, "{n} evaluations for 141 levels");
    // every level solved, on a mixture that is nearly Weibull over 1e-9 … 1e-2
    assert!(w.residual < 0.1, "{w:?}");
}

/// The lattice sweep against a dense uniform Simpson integration of the same integrand
/// (40 001 points over each column's [0.2, 6] ω_p): within the doubling test's 0.1 % in σ,
/// for head, bow-quartering and following seas, long- and short-crested.
#[test]
fn lattice_moments_match_a_dense_uniform_integration() {
    use crate::models::waves::Grid;
    let ship = ships::ship([175.0, 25.4, 9.5, 0.572, 0.715, 1.0, 9.5], |p| {
        p.roll_period = 10.0;
    });
    let shape = SpectrumShape::new(1.0).unwrap();
    for spreading in [Spreading::LongCrested, Spreading::Cos2] {
        for (v, h, tz) in [(16.0, 180.0, 6.5), (10.0, 150.0, 9.5), (5.0, 0.0, 11.5)] {
            let (m, _, ok) = vbm_unit_moments(&ship, v, h, tz, shape, spreading).unwrap();
            assert!(ok);
            let sea = SeaState::from_tz(1.0, tz, shape).unwrap();
            let (lo, hi) = sea.integration_range();
            let grid = Grid::simpson(lo, hi, 40_001).unwrap();
            let (mut m0, mut m2) = (0.0, 0.0);
            for (w, wt) in grid.omega.iter().zip(&grid.weight) {
                for (off, dw) in spreading.directions() {
                    let c = Condition::new(0.0, h + off).unwrap();
                    let b = ship.vbm_base(&c, *w);
                    let (we, f) = ship.vbm_speed_factor(v * crate::models::KNOT, c.cos_mu, *w);
                    let a = wt * sea.density(*w) * dw * b * b * f * f;
                    m0 += a;
                    m2 += a * we * we;
                }
            }
            let dense = Moments { m0, m2 };
            assert!(
                (m.sigma() / dense.sigma() - 1.0).abs() < 1e-3,
                "{v} kn {h}° Tz {tz}: {} vs {}",
                m.sigma(),
                dense.sigma()
            );
            assert!((m.m2 / dense.m2 - 1.0).abs() < 2e-3, "{v} kn {h}° Tz {tz}");
        }
    }
}
