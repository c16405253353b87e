use super::*;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The shape of γ with its Tz/Tp and T1/Tp checked to 5e-7.
fn shape_with_ratios(gamma: f64, tz_tp: f64, t1_tp: f64) -> SpectrumShape {
    let s = SpectrumShape::new(gamma).unwrap();
    for (got, want) in [(s.tz_over_tp(), tz_tp), (s.t1_over_tp(), t1_tp)] {
        assert!((got - want).abs() < 5e-7, "γ {gamma}: {got} vs {want}");
    }
    s
}

#[test]
fn pm_normalisation_and_period_ratios() {
    let s = shape_with_ratios(1.0, 0.710_371, 0.771_771);
    assert_eq!(s.c_gamma(), 1.0);
}

#[test]
fn jonswap_33_ratios_and_exact_normalisation() {
    let s = shape_with_ratios(3.3, 0.777_399, 0.834_328);
    // docs/models/cfe.md §6: exact C(3.3) = 0.655 760, not 1 − 0.287 ln γ = 0.657 344.
    assert!((s.c_gamma() - 0.655_760).abs() < 5e-7, "{}", s.c_gamma());
}

/// Integrates S over [0, ∞) numerically on a fine grid with the analytic ω⁻⁵ tail.
/// Σ S(ω_i) w_i on a grid.
fn spectral_sum(ss: &SeaState, g: &Grid) -> f64 {
    g.omega
        .iter()
        .zip(&g.weight)
        .map(|(w, c)| ss.density(*w) * c)
        .sum()
}

fn m0_numeric(ss: &SeaState) -> f64 {
    let hi = 30.0 * ss.omega_p();
    let g = Grid::simpson(1e-6, hi, 200_001).unwrap();
    let body = spectral_sum(ss, &g);
    // tail: S ≈ C (5/16) Hs² ωp⁴ ω⁻⁵ → ∫ = C (5/64) Hs² ωp⁴ hi⁻⁴ (exp factor ≈ 1)
    let c = ss.shape().c_gamma();
    body + c * 5.0 / 64.0 * ss.hs().powi(2) * ss.omega_p().powi(4) / hi.powi(4)
}

#[test]
fn m0_is_hs2_over_16_for_several_gammas() {
    for gamma in [1.0, 2.0, 3.3, 7.0] {
        let ss = SeaState::from_tz(3.0, 8.0, SpectrumShape::new(gamma).unwrap()).unwrap();
        let m0 = m0_numeric(&ss);
        assert!(rel(m0, 9.0 / 16.0) < 1e-7, "γ={gamma}: {m0}");
    }
}

#[test]
fn tz_of_the_spectrum_used_equals_the_tz_entered() {
    for gamma in [1.0, 3.3, 5.0] {
        let ss = SeaState::from_tz(2.0, 7.3, SpectrumShape::new(gamma).unwrap()).unwrap();
        let g = Grid::simpson(1e-6, 60.0 * ss.omega_p(), 400_001).unwrap();
        let (mut m0, mut m2) = (0.0, 0.0);
        for (w, c) in g.omega.iter().zip(&g.weight) {
            let s = ss.density(*w) * c;
            m0 += s;
            m2 += s * w * w;
        }
        // m2 tail ∫ C (5/16) Hs² ωp⁴ ω⁻³ = C (5/32) Hs² ωp⁴ hi⁻²
        let hi = 60.0 * ss.omega_p();
        m2 += ss.shape().c_gamma() * 5.0 / 32.0 * 4.0 * ss.omega_p().powi(4) / (hi * hi);
        let tz = 2.0 * PI * (m0 / m2).sqrt();
        assert!(rel(tz, 7.3) < 1e-6, "γ={gamma}: Tz={tz}");
    }
}

#[test]
fn spectrum_regression_values() {
    // docs/models/cfe.md §6, Hs = 3 m, Tp = 10 s.
    let pm = SeaState::from_tp(3.0, 10.0, SpectrumShape::new(1.0).unwrap()).unwrap();
    let js = SeaState::from_tp(3.0, 10.0, SpectrumShape::new(3.3).unwrap()).unwrap();
    let w = [0.4, 0.6, 0.8, 1.2];
    let pm_ref = [2.120772e-2, 1.253755, 0.8313778, 0.1603626];
    let js_ref = [1.390719e-2, 2.169711, 0.5517095, 0.1051593];
    for i in 0..4 {
        assert!(rel(pm.density(w[i]), pm_ref[i]) < 1e-6, "PM at {}", w[i]);
        assert!(rel(js.density(w[i]), js_ref[i]) < 1e-6, "JS at {}", w[i]);
    }
}

#[test]
fn truncated_range_holds_0_99904_of_pm() {
    let ss = SeaState::from_tz(1.0, 6.0, SpectrumShape::new(1.0).unwrap()).unwrap();
    let (lo, hi) = ss.integration_range();
    let g = Grid::simpson(lo, hi, 6401).unwrap();
    let m0 = spectral_sum(&ss, &g);
    assert!((m0 * 16.0 - 0.999_04).abs() < 1e-5, "{}", m0 * 16.0);
}

#[test]
fn encounter_frequency_head_and_following() {
    // head seas at 10 m/s, ω = 0.5: ω_e = 0.5 (1 + 0.5·10/9.81)
    assert!(
        rel(
            encounter_frequency(0.5, 10.0, -1.0),
            0.5 * (1.0 + 5.0 / 9.81)
        ) < 1e-15
    );
    // following seas: zero at ω = g/(V)
    assert!(encounter_frequency(9.81 / 10.0, 10.0, 1.0).abs() < 1e-15);
    assert_eq!(encounter_frequency(0.7, 0.0, 0.3), 0.7);
}

#[test]
fn peak_rule() {
    let p = peak(2.0, 100.0);
    assert!(rel(p.most_probable, 2.0 * (2.0 * 100f64.ln()).sqrt()) < 1e-15);
    assert!(p.expected > p.most_probable);
    let c = peak(2.0, 1.5);
    assert!(c.clamped);
    assert_eq!(c.most_probable, 2.0);
    // exactly at N = e^½ the formula gives σ
    let e = peak(1.0, 0.5f64.exp());
    assert!((e.most_probable - 1.0).abs() < 1e-12);
}

#[test]
fn simpson_is_exact_for_cubics() {
    let g = Grid::simpson(0.0, 2.0, 5).unwrap();
    let v: f64 = g
        .omega
        .iter()
        .zip(&g.weight)
        .map(|(x, w)| x * x * x * w)
        .sum();
    assert!((v - 4.0).abs() < 1e-14);
    assert!(Grid::simpson(0.0, 1.0, 4).is_err());
}

#[test]
fn bad_shape_inputs() {
    assert!(SpectrumShape::new(0.5).is_err());
    assert!(SpectrumShape::new(f64::NAN).is_err());
    let s = SpectrumShape::new(1.0).unwrap();
    assert!(SeaState::from_tz(-1.0, 5.0, s).is_err());
    assert!(SeaState::from_tz(1.0, 0.0, s).is_err());
}

#[test]
fn the_doubling_levels_end_at_the_largest_grid() {
    // 401/801, 801/1601, 1601/3201, 3201/6401: the last fine grid is GRID_MAX.
    assert_eq!((GRID_START - 1) * (1 << (GRID_LEVELS + 1)) + 1, GRID_MAX);
}
