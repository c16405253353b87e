use super::*;

#[test]
fn each_range_warns_outside_and_not_inside() {
    // Froude number
    assert!(speed_warning(0.35, 24.0).is_none());
    let w = speed_warning(0.69, 40.0).unwrap();
    assert!(
        w.contains("Froude number Fn 0.690 at 40 kn") && w.contains("[0, 0.4]"),
        "{w}"
    );
    // L/B
    assert!(hull_warnings(100.0, 20.0, 5.0, 0.7, false).is_empty());
    let w = hull_warnings(50.0, 20.0, 5.0, 0.7, false);
    assert!(
        w.len() == 1 && w[0].contains("L/B 2.500") && w[0].contains("[3, ∞)"),
        "{w:?}"
    );
    // B/T
    let w = hull_warnings(88.0, 17.1, 2.7, 0.4, false);
    assert!(
        w.len() == 1 && w[0].contains("B/T 6.333") && w[0].contains("[1, 6]"),
        "{w:?}"
    );
    // C_B of the VBM, only where the VBM is used
    assert!(hull_warnings(100.0, 20.0, 5.0, 0.5, false).is_empty());
    let w = hull_warnings(100.0, 20.0, 5.0, 0.5, true);
    assert!(
        w.len() == 1 && w[0].contains("C_B 0.500") && w[0].contains("[0.6, 1]"),
        "{w:?}"
    );
    // wavelength
    assert!(WAVELENGTH.check(0.5, "").is_none());
    assert!(WAVELENGTH.check(0.2, "").unwrap().contains("λ_p/L 0.200"));
}

#[test]
fn every_range_names_its_source() {
    for r in RANGES {
        assert!(r.source.len() > 20, "{}", r.quantity);
        assert!(r.lo <= r.hi);
    }
}
