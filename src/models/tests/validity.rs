use super::*;

#[test]
fn each_range_warns_outside_and_not_inside() {
    // inside every range: no warning
    assert!(speed_warning(0.35, 24.0).is_none());
    assert!(hull_warnings(100.0, 20.0, 5.0, 0.7, true).is_empty());
    assert!(
        hull_warnings(100.0, 20.0, 5.0, 0.5, false).is_empty(),
        "C_B only with the VBM"
    );
    assert!(WAVELENGTH.check(0.5, "").is_none());
    // outside one range each: one warning naming the quantity, the value and the range
    let cases: [(Vec<String>, [&str; 2]); 5] = [
        (
            speed_warning(0.69, 40.0).into_iter().collect(),
            ["Fn 0.690 at 40 kn", "[0, 0.4]"],
        ),
        (
            hull_warnings(50.0, 20.0, 5.0, 0.7, false),
            ["L/B 2.500", "[3, ∞)"],
        ),
        (
            hull_warnings(88.0, 17.1, 2.7, 0.4, false),
            ["B/T 6.333", "[1, 6]"],
        ),
        (
            hull_warnings(100.0, 20.0, 5.0, 0.5, true),
            ["C_B 0.500", "[0.6, 1]"],
        ),
        (
            WAVELENGTH.check(0.2, "").into_iter().collect(),
            ["λ_p/L 0.200", "[0.3, ∞)"],
        ),
    ];
    for (w, want) in cases {
        assert!(
            w.len() == 1 && want.iter().all(|x| w[0].contains(x)),
            "{w:?}"
        );
    }
}

#[test]
fn every_range_names_its_source() {
    for r in RANGES {
        assert!(r.source.len() > 20, "{}", r.quantity);
        assert!(r.bounds.0 <= r.bounds.1);
    }
}
