use super::*;

#[test]
fn phase_conventions_are_mirror_images() {
    let lead = PhaseConvention::Lead.complex(2.0, 30.0);
    let lag = PhaseConvention::Lag.complex(2.0, -30.0);
    assert!((lead - lag).norm() < 1e-15);
    assert!((lead.arg().to_degrees() - 30.0).abs() < 1e-12);
}

#[test]
fn the_table_is_interpolated_as_complex_numbers() {
    // Halfway between phases +170° and −170° the complex mean points to 180°, not to 0°.
    let a = PhaseConvention::Lead.complex(1.0, 170.0);
    let b = PhaseConvention::Lead.complex(1.0, -170.0);
    let t = RaoTable::new(10.0, 90.0, vec![1.0, 2.0], vec![[a, a, a], [b, b, b]]).unwrap();
    let mut cov = Coverage::default();
    let m = t.at(1.5, &mut cov);
    assert!((m[0].arg().abs().to_degrees() - 180.0).abs() < 1e-9);
    assert!((m[0].norm() - 10f64.to_radians().cos()).abs() < 1e-12);
    assert_eq!(t.at(0.5, &mut cov), [a, a, a]);
    assert!(cov.below && !cov.above);
    assert_eq!(t.at(2.5, &mut cov)[0], Complex64::new(0.0, 0.0));
    assert!(cov.above);
    assert!(RaoTable::new(10.0, 90.0, vec![1.0, 1.0], vec![[a, a, a], [b, b, b]]).is_err());
    assert!(RaoTable::new(10.0, 90.0, vec![2.0, 1.0], vec![[a, a, a], [b, b, b]]).is_err());
}
