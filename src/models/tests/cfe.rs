use super::*;
use crate::models::phase_deg;
use crate::models::test_ships as ships;

fn s175() -> Ship {
    ships::ship([175.0, 25.4, 9.5, 0.572, 0.676, 1.0, 9.5], |_| {})
}

fn with(f: impl FnOnce(&mut ShipParticulars)) -> Ship {
    let mut p = s175().particulars().clone();
    f(&mut p);
    Ship::new(p).unwrap()
}

/// The S175 with each roll model and each Smith factor, pitch stabilisation on (c_p = 0.5).
fn every_roll_model_and_smith_factor() -> Vec<(RollModel, SmithFactor, Ship)> {
    let mut out = Vec::new();
    for model in [RollModel::Full, RollModel::Slope] {
        for smith in [SmithFactor::Full, SmithFactor::Effective] {
            let ship = with(|p| {
                p.roll_model = model;
                p.smith_factor = smith;
                p.pitch_damping = 0.5;
            });
            out.push((model, smith, ship));
        }
    }
    out
}

/// Agreement to 4 significant figures: |a − b| ≤ 0.5 in the 4th digit of b.
fn sig4(a: f64, b: f64) -> bool {
    if b == 0.0 {
        return a.abs() < 5e-5;
    }
    let mag = 10f64.powf(b.abs().log10().floor() - 3.0);
    (a - b).abs() <= 0.5 * mag * 1.0001
}

#[test]
fn s175_head_sea_check_values() {
    // docs/models/cfe.md §5: λ/L, ω, ω_e, |H_heave|, |H_pitch|/k, Φ_M, VBM MN·m/m
    let table = [
        (1.00, 0.5935, 0.8910, 0.0000, 0.2506, 0.02394, 187.3),
        (1.50, 0.4846, 0.6829, 0.9172, 1.3858, 0.01970, 154.1),
        (2.00, 0.4197, 0.5684, 1.0124, 1.2309, 0.01384, 108.3),
    ];
    let ship = s175();
    let v = 0.2 * (G * 175.0).sqrt();
    let cond = Condition::new(v / KNOT, 180.0).unwrap();
    for (ratio, w, we, heave, pk, phi, vbm) in table {
        let omega = (2.0 * PI * G / (ratio * 175.0)).sqrt();
        let r = ship.rao(&cond, omega);
        assert!(sig4(omega, w), "ω {omega} vs {w}");
        assert!(sig4(r.omega_e, we), "ω_e {} vs {we}", r.omega_e);
        assert!(
            sig4(r.heave.norm(), heave),
            "heave {} vs {heave} at λ/L={ratio}",
            r.heave.norm()
        );
        assert!(
            sig4(r.pitch.norm() / r.k, pk),
            "pitch/k {} vs {pk}",
            r.pitch.norm() / r.k
        );
        let phi_m = r.vbm / (RHO * G * 25.4 * 175.0 * 175.0);
        assert!(sig4(phi_m, phi), "Φ_M {phi_m} vs {phi}");
        assert!(sig4(r.vbm / 1e6, vbm), "VBM {} vs {vbm}", r.vbm / 1e6);
    }
}

#[test]
fn intermediate_check_values_oblique_seas() {
    let ship = ships::ship([82.8, 19.2, 6.0, 0.65, 0.8, 1.5, 6.0], |_| {});
    let cond = Condition::new(5.0 / KNOT, 75.0).unwrap();
    let omega = 2.0 * PI / 10.0;
    let t = ship.heave_pitch_terms(&cond, omega);
    let checks = [
        (t.k, 0.040243),
        (t.alpha, 0.917115),
        (t.a, 0.342230),
        (t.kappa, 0.785482),
        (t.f, 0.816566),
        (t.eta, 1.525886),
        (t.big_f, 0.621704),
        (t.big_g, 0.0065572),
        (t.heave(), 0.9487),
        (t.pitch(), 0.010006),
    ];
    for (i, (got, want)) in checks.iter().enumerate() {
        assert!(sig4(*got, *want), "term {i}: {got} vs {want}");
    }
    // The complex form of §2.1 has exactly the printed magnitudes.
    let r = ship.rao(&cond, omega);
    assert!((r.heave.norm() - t.heave()).abs() < 1e-12);
    assert!((r.pitch.norm() - t.pitch()).abs() < 1e-12);
}

#[test]
fn complex_form_matches_printed_magnitudes_everywhere() {
    let ship = s175();
    for kn in [0.0, 10.0, 25.0] {
        for mu in [0.0, 30.0, 60.0, 120.0, 150.0, 180.0] {
            let cond = Condition::new(kn, mu).unwrap();
            for i in 1..60 {
                let omega = 0.05 * i as f64;
                let r = ship.rao(&cond, omega);
                let t = ship.heave_pitch_terms(&cond, omega);
                if t.alpha.abs() < 1e-6 {
                    continue;
                }
                assert!(
                    (r.heave.norm() - t.heave()).abs() < 1e-9 * (1.0 + t.heave()),
                    "{kn} {mu} {omega}"
                );
                assert!(
                    (r.pitch.norm() - t.pitch()).abs() < 1e-9 * (1.0 + t.pitch()),
                    "{kn} {mu} {omega}"
                );
            }
        }
    }
}

#[test]
fn long_wave_limits() {
    let ship = s175();
    for kn in [0.0, 15.0] {
        for mu in [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 300.0] {
            let cond = Condition::new(kn, mu).unwrap();
            let omega = 0.01;
            let r = ship.rao(&cond, omega);
            assert!(
                (r.heave.norm() - 1.0).abs() < 1e-3,
                "heave {mu}: {}",
                r.heave.norm()
            );
            let want = cond.cos_mu.abs();
            assert!(
                (r.pitch.norm() / r.k - want).abs() < 2e-3,
                "pitch/k {mu}: {}",
                r.pitch.norm() / r.k
            );
        }
    }
    // head seas: H_pitch → i k (bow follows the wave slope)
    let cond = Condition::new(0.0, 180.0).unwrap();
    let r = ship.rao(&cond, 0.005);
    assert!(
        (phase_deg(r.pitch) - 90.0).abs() < 0.1,
        "{}",
        phase_deg(r.pitch)
    );
    assert!(phase_deg(r.heave).abs() < 0.1);
}

#[test]
fn roll_phase_limit_is_the_transverse_slope() {
    // Both roll models: long waves in beam seas from starboard give the phase of −i k sin μ.
    for model in [RollModel::Full, RollModel::Slope] {
        let ship = with(|p| {
            p.roll_model = model;
            p.roll_added_damping = 0.1;
        });
        // The full model's fitted damping underflows below about 0.01 rad/s, so its limit is
        // taken at 0.02 rad/s, where the oscillator damping still shifts the phase by < 1°.
        let w = if model == RollModel::Full {
            0.02
        } else {
            0.002
        };
        let cond = Condition::new(0.0, 90.0).unwrap();
        let r = ship.rao(&cond, w);
        assert!(r.roll.norm() > 0.0);
        assert!(
            (phase_deg(r.roll) + 90.0).abs() < 1.0,
            "{model:?}: {}",
            phase_deg(r.roll)
        );
        let cond = Condition::new(0.0, 270.0).unwrap();
        let r = ship.rao(&cond, w);
        assert!(
            (phase_deg(r.roll) - 90.0).abs() < 1.0,
            "{model:?}: {}",
            phase_deg(r.roll)
        );
    }
    // the slope model's amplitude tends to r_e times the wave slope
    let ship = with(|p| {
        p.roll_model = RollModel::Slope;
        p.roll_added_damping = 0.1;
    });
    let cond = Condition::new(0.0, 90.0).unwrap();
    let r = ship.rao(&cond, 0.01);
    assert!((r.roll.norm() / r.k / ship.effective_wave_slope() - 1.0).abs() < 1e-3);
}

#[test]
fn beam_and_head_sea_properties() {
    let ship = s175();
    let beam = Condition::new(20.0, 90.0).unwrap();
    let head = Condition::new(20.0, 180.0).unwrap();
    for i in 1..100 {
        let omega = 0.05 * i as f64;
        let b = ship.rao(&beam, omega);
        assert_eq!(b.vbm, 0.0);
        assert_eq!(b.pitch.norm(), 0.0);
        assert_eq!(b.omega_e, omega, "no Doppler shift in beam seas");
        let h = ship.rao(&head, omega);
        assert_eq!(h.roll.norm(), 0.0);
    }
}

#[test]
fn heading_symmetry_of_amplitudes() {
    for model in [RollModel::Full, RollModel::Slope] {
        let ship = with(|p| p.roll_model = model);
        for kn in [0.0, 12.0, 30.0] {
            for mu in (0..=180).step_by(15) {
                let a = Condition::new(kn, mu as f64).unwrap();
                let b = Condition::new(kn, 360.0 - mu as f64).unwrap();
                for i in 1..50 {
                    let omega = 0.1 * i as f64;
                    let (ra, rb) = (ship.rao(&a, omega), ship.rao(&b, omega));
                    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + x.abs());
                    assert!(close(ra.heave.norm(), rb.heave.norm()));
                    assert!(close(ra.pitch.norm(), rb.pitch.norm()));
                    assert!(close(ra.roll.norm(), rb.roll.norm()), "{mu} {omega}");
                    // the VBM bracket cancels near its zeros: compare against the moment scale
                    assert!((ra.vbm - rb.vbm).abs() < 1e-9 * 1e9, "{kn} {mu} {omega}");
                }
            }
        }
    }
}

#[test]
fn continuity_across_series_switches() {
    // sinc, the pitch factor and the VBM bracket switch to series at small arguments.
    let ship = s175();
    let l = 175.0;
    // pitch factor switch at |u| = 1e-3: u = c L / 2 = k cosμ L / 2, head seas c = −k
    let cond = Condition::new(0.0, 180.0).unwrap();
    let k_switch = 2e-3 / l;
    let w_switch = (k_switch * G).sqrt();
    let below = ship.rao(&cond, w_switch * (1.0 - 1e-9));
    let above = ship.rao(&cond, w_switch * (1.0 + 1e-9));
    assert!((below.pitch.norm() / above.pitch.norm() - 1.0).abs() < 1e-7);
    assert!((below.heave.norm() / above.heave.norm() - 1.0).abs() < 1e-7);
    // VBM bracket switch at k_e L = 0.2
    let w_vbm = (0.2 / l * G).sqrt();
    let b = ship.rao(&cond, w_vbm * (1.0 - 1e-9));
    let a = ship.rao(&cond, w_vbm * (1.0 + 1e-9));
    assert!((b.vbm / a.vbm - 1.0).abs() < 1e-7, "{} {}", b.vbm, a.vbm);
    // and the VBM behaves like (k_e L)⁴/384 · ... for small k_e L
    // (the series 1 − u²/6 is short of sin(u)/u by u⁴/120 ≈ 8.3e-15 at the switch)
    assert!((crate::models::sinc(0.999e-3) - (0.999e-3f64).sin() / 0.999e-3).abs() < 1e-14);
}

#[test]
fn raos_finite_for_every_speed_heading_and_frequency() {
    for (model, smith, ship) in every_roll_model_and_smith_factor() {
        for kn in 0..=45 {
            for mu in (0..360).step_by(5) {
                let cond = Condition::new(kn as f64, mu as f64).unwrap();
                for i in 0..=99 {
                    let omega = 0.05 + (5.0 - 0.05) * i as f64 / 99.0;
                    let r = ship.rao(&cond, omega);
                    assert!(
                        r.heave.re.is_finite()
                            && r.heave.im.is_finite()
                            && r.pitch.re.is_finite()
                            && r.pitch.im.is_finite()
                            && r.roll.re.is_finite()
                            && r.roll.im.is_finite()
                            && r.vbm.is_finite(),
                        "{model:?} {smith:?} {kn} kn {mu}° ω={omega}"
                    );
                }
                // exactly at ω_e = 0
                if let Some(w0) = cond.zero_encounter_omega() {
                    let r = ship.rao(&cond, w0);
                    assert!(r.roll.norm().is_finite() && r.heave.norm().is_finite());
                }
            }
        }
    }
}

#[test]
fn haskind_complex_moment_matches_published_magnitude() {
    let ship = s175();
    for kn in [0.0, 15.0] {
        for mu in [30.0, 60.0, 90.0, 120.0, 150.0] {
            let cond = Condition::new(kn, mu).unwrap();
            for i in 1..40 {
                let omega = 0.1 * i as f64;
                let r = ship.rao(&cond, omega);
                let we = r.omega_e;
                // reconstruct |M_c| from H_roll and the oscillator
                let wf = we.abs().max(1e-3);
                let ln = wf.ln();
                let m13 = (-1.3 * ln).exp();
                let b44 = 175.0 * (0.4 * ship.fit0.eval(ln, m13) + 0.6 * ship.fit1.eval(ln, m13))
                    + 1.0 * ship.b44_crit;
                let den = num_complex::Complex64::new(
                    ship.c44 * (1.0 - we * we / ship.omega_n.powi(2)),
                    we * b44,
                );
                let m_c = (r.roll * den).norm();
                let want = ship.roll_exciting_moment_magnitude(&cond, omega);
                assert!(
                    (m_c / want - 1.0).abs() < 1e-9,
                    "{kn} {mu} {omega}: {m_c} vs {want}"
                );
            }
        }
    }
}

#[test]
fn smith_switch_leaves_head_seas_unchanged_and_changes_beam_heave() {
    let full = s175();
    let eff = with(|p| p.smith_factor = SmithFactor::Effective);
    let head = Condition::new(10.0, 180.0).unwrap();
    let beam = Condition::new(0.0, 90.0).unwrap();
    for i in 1..40 {
        let w = 0.1 * i as f64;
        assert_eq!(full.rao(&head, w).heave, eff.rao(&head, w).heave);
    }
    // beam-sea heave in short waves: → 0 with full, → ½ with effective (docs/models/cfe.md §1)
    let hf = full.rao(&beam, 4.0).heave.norm();
    let he = eff.rao(&beam, 4.0).heave.norm();
    assert!(hf < 1e-3, "{hf}");
    assert!((he - 0.5).abs() < 0.05, "{he}");
}

#[test]
fn active_pitch_stabilisation_halves_pitch_at_omega_0() {
    let ship = s175();
    let stab = with(|p| p.pitch_damping = 0.5);
    let cond = Condition::new(0.0, 180.0).unwrap();
    let w0 = (0.5 * G / 9.5f64).sqrt();
    let a = ship.rao(&cond, w0).pitch.norm();
    let b = stab.rao(&cond, w0).pitch.norm();
    assert!((b / a - 0.5).abs() < 1e-12);
}

#[test]
fn imo_roll_period_frigate() {
    let t = imo_roll_period(124.5, 14.7, 4.64, 1.224);
    let c: f64 = 0.373 + 0.023 * 14.7 / 4.64 - 0.043 * 1.245;
    assert!((c - 0.39233).abs() < 5e-6);
    assert!((t - 10.43).abs() < 0.005, "{t}");
}

#[test]
fn validation_rejects_bad_particulars() {
    let p = s175().particulars().clone();
    let bad = |f: &dyn Fn(&mut ShipParticulars)| {
        let mut q = p.clone();
        f(&mut q);
        Ship::new(q).is_err()
    };
    assert!(bad(&|q| q.lpp = -1.0));
    assert!(bad(&|q| q.block_coefficient = 1.2));
    assert!(bad(&|q| q.waterplane_coefficient = 0.5));
    assert!(bad(&|q| q.roll_split = 0.7));
    assert!(bad(&|q| q.roll_added_damping = 0.001));
    assert!(bad(&|q| q.pitch_damping = 2.0));
    assert!(bad(&|q| q.gm = f64::NAN));
    assert!(bad(&|q| {
        q.roll_model = RollModel::Slope;
        q.effective_wave_slope = Some(2.0)
    }));
}

#[test]
fn zero_encounter_point_only_in_following_seas_at_speed() {
    assert!(Condition::new(0.0, 0.0)
        .unwrap()
        .zero_encounter_omega()
        .is_none());
    assert!(Condition::new(20.0, 180.0)
        .unwrap()
        .zero_encounter_omega()
        .is_none());
    let w = Condition::new(20.0, 0.0)
        .unwrap()
        .zero_encounter_omega()
        .unwrap();
    assert!((w - G / (20.0 * KNOT)).abs() < 1e-12);
}

#[test]
fn roll_excitation_continuous_across_its_small_c_switch() {
    // the Haskind integral switches to the sinc form below |c L| = 1e-2
    let ship = s175();
    let cond = Condition::new(0.0, 60.0).unwrap();
    let c_switch = 1e-2 / 175.0;
    let w = (c_switch / 0.5 * G).sqrt(); // k cos 60° = c
    let a = ship.rao(&cond, w * (1.0 - 1e-9));
    let b = ship.rao(&cond, w * (1.0 + 1e-9));
    assert!(
        (a.roll.norm() / b.roll.norm() - 1.0).abs() < 1e-6,
        "{} {}",
        a.roll.norm(),
        b.roll.norm()
    );
    assert!((phase_deg(a.roll) - phase_deg(b.roll)).abs() < 1e-6);
}

#[test]
fn vbm_alone_equals_the_vbm_of_the_full_rao() {
    let ship = s175();
    for kn in [0.0, 16.0] {
        for mu in [0.0, 30.0, 90.0, 150.0, 180.0, 300.0] {
            let cond = Condition::new(kn, mu).unwrap();
            for i in 1..80 {
                let w = 0.02 * i as f64;
                let (we, v) = ship.vbm(&cond, w);
                let r = ship.rao(&cond, w);
                assert!((v - r.vbm).abs() <= 1e-9 * r.vbm.max(1.0), "{kn} {mu} {w}");
                assert_eq!(we, r.omega_e);
            }
        }
    }
}

#[test]
fn vbm_base_times_speed_factor_is_the_vbm() {
    let ship = s175();
    for kn in [0.0, 8.0, 20.0] {
        for mu in [0.0, 45.0, 135.0, 180.0, 250.0] {
            let cond = Condition::new(kn, mu).unwrap();
            for i in 1..60 {
                let w = 0.025 * i as f64;
                let (we, v) = ship.vbm(&cond, w);
                let (we2, f) = ship.vbm_speed_factor(cond.speed, cond.cos_mu, w);
                assert_eq!(we, we2);
                let b = ship.vbm_base(&cond, w) * f;
                assert!(
                    (b - v).abs() <= 1e-12 * v.max(1.0),
                    "{kn} {mu} {w}: {b} {v}"
                );
            }
        }
    }
}

#[test]
fn skipping_negligible_radiation_terms_is_continuous() {
    // Where 2kTα² passes ln 1e30 the radiation terms are dropped; the RAOs on both sides of
    // that frequency agree to the change expected from the step in ω alone.
    let ship = s175();
    for (speed, heading) in [(20.0, 180.0), (25.0, 150.0), (10.0, 120.0)] {
        let cond = Condition::new(speed, heading).unwrap();
        let t = ship.particulars().draught;
        let e2 = |w: f64| {
            let a = 1.0 - w * cond.speed * cond.cos_mu / G;
            2.0 * (w * w / G) * t * a * a
        };
        let (mut lo, mut hi) = (0.05, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if e2(mid) > RADIATION_NEGLIGIBLE {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let (a, b) = (ship.rao(&cond, lo), ship.rao(&cond, hi));
        assert!(e2(lo) <= RADIATION_NEGLIGIBLE && e2(hi) > RADIATION_NEGLIGIBLE);
        for (x, y) in [(a.heave, b.heave), (a.pitch, b.pitch)] {
            assert!(
                (x - y).norm() <= 1e-9 * x.norm().max(1e-300),
                "{x} vs {y} at ω = {lo}"
            );
        }
    }
}

#[test]
fn the_de_moivre_shortcut_for_the_default_split_agrees_with_two_sines() {
    // δ = 0.4 gives c x1 = −u/5, and sin, cos of u = cL/2 come from (e^{−i c x1})^5; a split
    // 1e-11 away takes the general path with two sin_cos calls.
    let a = s175();
    let b = with(|p| p.roll_split = 0.4 + 1e-11);
    assert_eq!(a.split_power, Some(5));
    assert_eq!(b.split_power, None);
    let mut checked = 0;
    for speed in [0.0, 12.0, 25.0] {
        for heading in [15.0, 60.0, 90.0, 135.0, 170.0] {
            let cond = Condition::new(speed, heading).unwrap();
            for i in 0..200 {
                let w = 0.05 + 0.025 * i as f64;
                let (x, y) = (a.rao(&cond, w), b.rao(&cond, w));
                for (p, q) in [(x.heave, y.heave), (x.pitch, y.pitch), (x.roll, y.roll)] {
                    // Relative 1e-8, or 1e-12 absolute near the zeros of sin(cL/2), where both
                    // paths carry the rounding of the argument (|u| up to 80 rad here).
                    assert!(
                        (p - q).norm() <= 1e-8 * p.norm() + 1e-12,
                        "{p} vs {q} at {speed} kn, {heading}°, ω {w}"
                    );
                }
                assert!((x.vbm - y.vbm).abs() <= 1e-8 * x.vbm.max(1e-12));
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 3000);
}

#[test]
fn the_recurrence_sweep_equals_the_pointwise_raos() {
    // Uniform grids as the Simpson grids use them, up to 6401 points (100 re-seeds), every
    // roll model and Smith factor, speeds 0–40 kn and headings all round.
    let ships = [
        s175(),
        with(|p| p.roll_model = RollModel::Slope),
        with(|p| p.smith_factor = SmithFactor::Effective),
        with(|p| p.roll_split = 0.3),
    ];
    let mut worst: f64 = 0.0;
    for ship in &ships {
        for speed in [0.0, 15.0, 40.0] {
            for heading in [0.0, 30.0, 90.0, 150.0, 180.0, 250.0] {
                let cond = Condition::new(speed, heading).unwrap();
                for (lo, hi, n) in [(0.1, 3.0, 401), (0.05, 6.0, 6401)] {
                    let h = (hi - lo) / (n - 1) as f64;
                    for (j, r) in ship.rao_sweep(&cond, lo, h, n).enumerate() {
                        let w = lo + h * j as f64;
                        let d = ship.rao(&cond, w);
                        assert_eq!(r.omega, w);
                        for (a, b) in [(r.heave, d.heave), (r.pitch, d.pitch), (r.roll, d.roll)] {
                            let e = (a - b).norm() / (b.norm() + 1e-6);
                            worst = worst.max(e);
                            assert!(e < 1e-10, "{a} vs {b}: {speed} kn {heading}° ω {w}");
                        }
                        // The VBM bracket 1 − cos − (x/4) sin cancels at small x: 1e-9.
                        assert!(
                            (r.vbm - d.vbm).abs() <= 1e-10 * d.vbm + 1e-3,
                            "{} vs {} at {speed} kn {heading}° ω {w}",
                            r.vbm,
                            d.vbm
                        );
                    }
                }
            }
        }
    }
    assert!(
        worst > 0.0,
        "the recurrences differ from sin_cos in the last bits"
    );
}

#[test]
fn the_parts_sweep_equals_the_pointwise_parts() {
    // The parts of both stabilisation settings along a Simpson grid (the availability
    // sweep), against Ship::rao_parts at each ω: every part, with the pitch bell.
    let ships = [
        s175(),
        with(|p| p.roll_model = RollModel::Slope),
        with(|p| p.smith_factor = SmithFactor::Effective),
    ];
    let rel = |a: f64, b: f64| (a - b).abs() / (b.abs() + 1e-6);
    let mut worst: f64 = 0.0;
    for ship in &ships {
        for speed in [0.0, 20.0, 40.0] {
            for heading in [0.0, 45.0, 90.0, 135.0, 180.0, 300.0] {
                let cond = Condition::new(speed, heading).unwrap();
                let (lo, n) = (0.08, 801);
                let h = (2.4 - lo) / (n - 1) as f64;
                let mut count = 0;
                for (j, a) in ship.parts_sweep(&cond, lo, h, n).enumerate() {
                    let b = ship.rao_parts(&cond, lo + h * j as f64);
                    assert_eq!(a.omega, b.omega);
                    assert_eq!(a.pitch_bell, b.pitch_bell);
                    for (x, y) in [
                        (a.heave, b.heave),
                        (a.pitch, b.pitch),
                        (a.roll_moment, b.roll_moment),
                    ] {
                        let e = (x - y).norm() / (y.norm() + 1e-6);
                        worst = worst.max(e);
                        assert!(e < 1e-10, "{x} vs {y}: {speed} kn {heading}° j {j}");
                    }
                    assert!(rel(a.roll_hydro_damping, b.roll_hydro_damping) < 1e-12);
                    assert!(rel(a.roll_restoring, b.roll_restoring) < 1e-12);
                    assert!((a.vbm - b.vbm).abs() <= 1e-10 * b.vbm + 1e-3);
                    count += 1;
                }
                assert_eq!(count, n);
            }
        }
    }
    assert!(
        worst > 0.0,
        "the recurrences differ from sin_cos in the last bits"
    );
}

#[test]
fn quadratic_recurrences_follow_the_direct_values() {
    let mut p = crate::models::QuadraticPhase::of_omega_squared(3.7, 0.2, 0.001);
    let mut e = crate::models::QuadraticExp::of_omega_squared(-0.9, 0.2, 0.001);
    for j in 0..5000 {
        let w: f64 = 0.2 + 0.001 * j as f64;
        let (s, c) = (3.7 * w * w).sin_cos();
        let z = p.next_value();
        assert!((z.re - c).abs() < 1e-11 && (z.im - s).abs() < 1e-11, "{j}");
        let x = e.next_value();
        assert!(
            (x - (-0.9 * w * w).exp()).abs() < 1e-12 * x.max(1e-300) + 1e-300,
            "{j}"
        );
    }
}

#[test]
fn the_heading_part_serves_every_speed_bit_for_bit() {
    // the part of the RAOs kept per heading and frequency for the sweeps of the other speeds
    // (the Smith factor, the phases of c L/2 and c x1) must not depend on the speed: made at
    // one speed, it gives every other speed's RAOs to the last bit
    for (model, smith, ship) in every_roll_model_and_smith_factor() {
        for mu in (0..360).step_by(15) {
            let made_at = Condition::new(0.0, mu as f64).unwrap();
            for kn in [0.0, 12.0, 27.5, 40.0] {
                let cond = Condition::new(kn, mu as f64).unwrap();
                for i in 0..=40 {
                    let omega = 0.1 + 0.09 * i as f64;
                    let part = ship.heading_part(&made_at, omega);
                    assert_eq!(
                        ship.rao_at_heading(&cond, omega, part),
                        ship.rao(&cond, omega),
                        "{model:?} {smith:?} {kn} kn {mu}° ω={omega}"
                    );
                }
            }
        }
    }
}
